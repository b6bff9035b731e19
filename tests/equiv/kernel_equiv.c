/* tests/equiv/kernel_equiv.c: pg_step of the working tree against pg_step of an earlier revision
 * (built from `git archive BASE kernel`, its pg_* symbols renamed base_pg_*), on seeded random
 * configurations and inputs. Used to show that a change of the kernel's internals (speed work)
 * changes no result: every field of PgOutput must be bit-identical.
 *
 * Oracle: the earlier kernel. Invariant: same status, fault bits, bad field and index, every
 * double bit for bit (gammas, ratios, psi, distances, rates, phase state) and every pair.
 * The generator aims at the corners: keypoints exactly on a robot point or a window sample
 * (contact), inside the margin, duplicated (ties between pairs), on a coarse grid (ties between
 * distances), robots at rest, keypoints with measured speeds above and below the SSM bound, no
 * keypoint at all, every law, fusion, orb source, window lengths 1 .. PG_MAX_WINDOW, and tiny
 * velocities, radii and separations (down to 1e-160 m), where products leave the normal range,
 * and one case in eight with a bad element, count, phase state or parameter (fail-safe paths).
 *
 * Usage: kernel_equiv SEED COUNT. Prints the seed and count, every mismatch (case index and
 * field) and "N passed, N failed". */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "phaseguard/phaseguard.h"

PgStatus base_pg_step(const PgConfig* cfg, const PgInput* in, PgOutput* out);

static uint64_t rng_state;

static uint64_t rng_next(void)
{
    /* xorshift64* */
    rng_state ^= rng_state >> 12;
    rng_state ^= rng_state << 25;
    rng_state ^= rng_state >> 27;
    return rng_state * 2685821657736338717ull;
}

/* uniform in [0, 1) */
static double rnd(void)
{
    return (double)(rng_next() >> 11) * (1.0 / 9007199254740992.0);
}

static uint32_t rnd_u(uint32_t n)
{
    return (uint32_t)(rng_next() % n);
}

static double uniform(double lo, double hi)
{
    return lo + (hi - lo) * rnd();
}

/* a coordinate: often on a 5 cm grid (ties), else continuous */
static double coord(double lo, double hi)
{
    if (rnd_u(3u) == 0u) {
        return 0.05 * (double)(int)(uniform(lo, hi) / 0.05);
    }
    return uniform(lo, hi);
}

static void random_config(PgConfig* c)
{
    uint32_t i;
    double sum = 0.0;
    pg_config_default(c);
    c->kappa_in = uniform(0.05, 1.5);
    c->kappa_out = (rnd_u(5u) == 0u) ? c->kappa_in : c->kappa_in + uniform(0.0, 2.0);
    c->orb_source = (PgOrbSource)rnd_u(2u);
    c->window_n = (rnd_u(4u) == 0u) ? 1u + rnd_u(PG_MAX_WINDOW) : 1u + rnd_u(12u);
    c->window_delta = uniform(0.0, 0.2);
    for (i = 0u; i < PG_MAX_SAMPLES; ++i) {
        c->alpha[i] = 0.0;
    }
    for (i = 0u; i <= c->window_n; ++i) {
        c->alpha[i] = (rnd_u(4u) == 0u) ? 0.0 : (double)rnd_u(5u) + rnd();
        sum += c->alpha[i];
    }
    if (sum <= 0.0) {
        c->alpha[0] = 1.0;
    }
    c->r_in_h = uniform(0.01, 0.2);
    c->r_out_h = (rnd_u(5u) == 0u) ? c->r_in_h : c->r_in_h + uniform(0.0, 0.4);
    c->beta_io = (rnd_u(4u) == 0u) ? 0.0 : uniform(0.1, 2.0);
    c->beta_pw = (c->beta_io <= 0.0 || rnd_u(4u) != 0u) ? uniform(0.1, 2.0) : 0.0;
    c->fusion = (PgFusion)rnd_u(2u);
    c->law = (PgLaw)rnd_u(4u);
    c->ssm_floor = (uint8_t)rnd_u(2u);
    c->ssm_human_speed = (rnd_u(6u) == 0u) ? 0.0 : uniform(0.5, 2.5);
    c->ssm_reaction_time = uniform(0.0, 0.3);
    c->ssm_deceleration = uniform(0.5, 5.0);
    c->ssm_intrusion = (rnd_u(2u) == 0u) ? 0.0 : uniform(0.0, 0.2);
    c->ssm_robot_uncertainty = (rnd_u(2u) == 0u) ? 0.0 : uniform(0.0, 0.05);
    c->rsz_radius = uniform(0.0, 0.6);
    c->rsz_speed_factor = uniform(0.0, 1.0);
    c->sensor_uncertainty = (rnd_u(2u) == 0u) ? 0.0 : uniform(0.0, 0.1);
    c->max_age = uniform(0.05, 0.5);
}

static void random_input(const PgConfig* c, PgInput* in)
{
    uint32_t r;
    uint32_t h;
    uint32_t i;
    uint32_t j;
    const uint32_t sizes[] = {0u, 1u, 2u, 3u, 5u, 8u, 25u, 50u, 127u, 128u};
    pg_input_clear(in);
    in->n_robot = 1u + rnd_u(PG_MAX_ROBOT_POINTS);
    in->n_window_points = rnd_u(in->n_robot + 1u);
    if (in->n_window_points == 0u && c->beta_pw > 0.0 && c->law == PG_LAW_FUSED) {
        in->n_window_points = 1u;
    }
    in->n_human = (rnd_u(2u) == 0u) ? sizes[rnd_u(10u)] : rnd_u(PG_MAX_KEYPOINTS + 1u);
    for (r = 0u; r < in->n_robot; ++r) {
        const int at_rest = (rnd_u(8u) == 0u);
        for (j = 0u; j < 3u; ++j) {
            in->robot_pos[r][j] = coord(-0.8, 0.8);
            in->robot_vel[r][j] = at_rest ? 0.0 : coord(-0.6, 0.6);
        }
        for (i = 0u; i <= c->window_n; ++i) {
            for (j = 0u; j < 3u; ++j) {
                in->window[r][i][j] = in->robot_pos[r][j] + 0.02 * (double)i * in->robot_vel[r][j];
            }
        }
    }
    for (h = 0u; h < in->n_human; ++h) {
        const uint32_t kind = rnd_u(10u);
        const uint32_t rr = rnd_u(in->n_robot);
        for (j = 0u; j < 3u; ++j) {
            in->human_pos[h][j] = coord(-1.0, 1.0);
        }
        if (kind == 0u) {
            /* exactly on a robot point: contact, direction unknown */
            memcpy(in->human_pos[h], in->robot_pos[rr], sizeof(in->human_pos[h]));
        } else if (kind == 1u && h > 0u) {
            /* a duplicate: ties between pairs */
            memcpy(in->human_pos[h], in->human_pos[rnd_u(h)], sizeof(in->human_pos[h]));
        } else if (kind == 2u) {
            /* just around a robot point: inside or near the margin */
            for (j = 0u; j < 3u; ++j) {
                in->human_pos[h][j] = in->robot_pos[rr][j] + uniform(-0.08, 0.08);
            }
        } else if (kind == 3u && rr < in->n_window_points) {
            /* on a window sample */
            memcpy(in->human_pos[h], in->window[rr][rnd_u(c->window_n + 1u)],
                   sizeof(in->human_pos[h]));
        } else {
            /* anywhere */
        }
        in->human_radius[h] = (rnd_u(3u) == 0u) ? 0.0 : uniform(0.0, 0.12);
        in->human_age[h] = uniform(0.0, c->max_age);
        in->human_has_vel[h] = (uint8_t)rnd_u(2u);
        for (j = 0u; j < 3u; ++j) {
            /* speeds both below and above the SSM bound */
            in->human_vel[h][j] = in->human_has_vel[h] ? uniform(-2.0, 2.0) : 0.0;
        }
    }
    /* now and then magnitudes at the edge of the normal range, where bounds must not trust
     * rounding: tiny velocities, radii and distances */
    if (rnd_u(12u) == 0u) {
        const double tiny = 1e-100 * (double)(1u + rnd_u(9u)) * ((rnd_u(2u) == 0u) ? 1e-60 : 1.0);
        const uint32_t what = rnd_u(3u);
        for (r = 0u; r < in->n_robot; ++r) {
            for (j = 0u; j < 3u; ++j) {
                if (what == 0u) {
                    in->robot_vel[r][j] *= tiny;
                }
            }
        }
        for (h = 0u; h < in->n_human; ++h) {
            if (what == 1u) {
                in->human_radius[h] *= tiny;
            } else if (what == 2u && h > 0u) {
                /* keypoints a tiny step from each other and from robot point 0 */
                for (j = 0u; j < 3u; ++j) {
                    in->human_pos[h][j] = in->robot_pos[0][j] + tiny * (double)h * (double)(j + 1u);
                }
            }
        }
    }
    in->phase = pg_phase_make(rnd(), uniform(0.0, c->omega));
}

/* Now and then one bad element, count, phase state or parameter: the fail-safe paths (status,
 * fault bits, first bad element, braking through the limiter) must agree as well. */
static void random_fault(PgConfig* c, PgInput* in)
{
    const double bad[] = {0.0 / 0.0, 1.0 / 0.0, -1.0 / 0.0, 1.0e3, -1.0};
    const double x = bad[rnd_u(5u)];
    const uint32_t r = rnd_u(in->n_robot);
    const uint32_t h = (in->n_human > 0u) ? rnd_u(in->n_human) : 0u;
    const uint32_t j = rnd_u(3u);
    switch (rnd_u(12u)) {
    case 0u: in->robot_pos[r][j] = x; break;
    case 1u: in->robot_vel[r][j] = x; break;
    case 2u: in->window[r][rnd_u(c->window_n + 1u)][j] = x; break;
    case 3u: in->human_pos[h][j] = x; break;
    case 4u: in->human_radius[h] = x; break;
    case 5u: in->human_age[h] = (rnd_u(2u) == 0u) ? x : c->max_age * 2.0; break;
    case 6u: in->human_has_vel[h] = (uint8_t)(2u + rnd_u(3u)); break;
    case 7u: in->human_has_vel[h] = 1u; in->human_vel[h][j] = x; break;
    case 8u: in->n_robot = (rnd_u(2u) == 0u) ? 0u : PG_MAX_ROBOT_POINTS + 1u; break;
    case 9u: in->n_window_points = in->n_robot + 1u; break;
    case 10u: in->phase.omega = c->omega * 2.0 + 1.0; break;
    default: c->kappa_out = c->kappa_in * 0.5; break;
    }
}

static int same_double(double a, double b)
{
    return memcmp(&a, &b, sizeof(double)) == 0;
}

static int same_pair(PgPair a, PgPair b)
{
    return a.robot == b.robot && a.human == b.human;
}

/* Prints the first differing field; 1 when all are equal. */
static int compare(const PgOutput* a, const PgOutput* b, unsigned long k)
{
    const struct {
        const char* name;
        double x;
        double y;
    } d[] = {
        {"gamma_io", a->gamma_io, b->gamma_io},
        {"gamma_pw", a->gamma_pw, b->gamma_pw},
        {"gamma_ssm", a->gamma_ssm, b->gamma_ssm},
        {"gamma_rsz", a->gamma_rsz, b->gamma_rsz},
        {"gamma_fused", a->gamma_fused, b->gamma_fused},
        {"gamma", a->gamma, b->gamma},
        {"orb_ratio", a->orb_ratio, b->orb_ratio},
        {"psi", a->psi, b->psi},
        {"min_distance", a->min_distance, b->min_distance},
        {"omega_target", a->omega_target, b->omega_target},
        {"omega_star", a->omega_star, b->omega_star},
        {"phase.phi", a->phase.phi, b->phase.phi},
        {"phase.omega", a->phase.omega, b->phase.omega},
        {"phase.omega_rate", a->phase.omega_rate, b->phase.omega_rate},
    };
    size_t i;
    if (a->status != b->status || a->faults != b->faults || a->bad_field != b->bad_field ||
        a->bad_index != b->bad_index) {
        printf("case %lu: status %s vs %s\n", k, pg_status_str(a->status), pg_status_str(b->status));
        return 0;
    }
    for (i = 0u; i < sizeof(d) / sizeof(d[0]); ++i) {
        if (!same_double(d[i].x, d[i].y)) {
            printf("case %lu: %s %.17g vs %.17g\n", k, d[i].name, d[i].x, d[i].y);
            return 0;
        }
    }
    if (!same_pair(a->pair_io, b->pair_io) || !same_pair(a->pair_pw, b->pair_pw) ||
        !same_pair(a->pair_ssm, b->pair_ssm) || !same_pair(a->pair_rsz, b->pair_rsz)) {
        printf("case %lu: pairs io (%d,%d)/(%d,%d) pw (%d,%d)/(%d,%d) ssm (%d,%d)/(%d,%d) "
               "rsz (%d,%d)/(%d,%d)\n", k, a->pair_io.robot, a->pair_io.human, b->pair_io.robot,
               b->pair_io.human, a->pair_pw.robot, a->pair_pw.human, b->pair_pw.robot,
               b->pair_pw.human, a->pair_ssm.robot, a->pair_ssm.human, b->pair_ssm.robot,
               b->pair_ssm.human, a->pair_rsz.robot, a->pair_rsz.human, b->pair_rsz.robot,
               b->pair_rsz.human);
        return 0;
    }
    return 1;
}

int main(int argc, char** argv)
{
    static PgConfig cfg;
    static PgInput in;
    static PgOutput now;
    static PgOutput base;
    unsigned long count;
    unsigned long k;
    unsigned long passed = 0u;
    unsigned long failed = 0u;
    unsigned long ok_status = 0u;
    if (argc != 3) {
        printf("usage: kernel_equiv SEED COUNT\n");
        return 2;
    }
    rng_state = (strtoull(argv[1], NULL, 10) * 2u) + 1u; /* odd, never 0; distinct seeds differ */
    count = strtoul(argv[2], NULL, 10);
    printf("kernel_equiv: seed %s, count %lu\n", argv[1], count);
    for (k = 0u; k < count; ++k) {
        random_config(&cfg);
        random_input(&cfg, &in);
        if (rnd_u(8u) == 0u) {
            random_fault(&cfg, &in);
        }
        (void)pg_step(&cfg, &in, &now);
        (void)base_pg_step(&cfg, &in, &base);
        ok_status += (now.status == PG_OK) ? 1u : 0u;
        if (compare(&now, &base, k)) {
            passed += 1u;
        } else {
            failed += 1u;
        }
    }
    printf("kernel_equiv: %lu of %lu cases stepped with PG_OK\n", ok_status, count);
    printf("%lu passed, %lu failed\n", passed, failed);
    return failed == 0u ? 0 : 1;
}
