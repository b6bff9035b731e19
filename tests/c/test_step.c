/* Tests of kernel/src/pg_step.c: one control tick over all robot points and keypoints.
 *
 * Oracle: golden ticks of the reference model (step.txt): every output field within 1e-12,
 * statuses, fault fields and decided pairs exactly.
 * Invariants (seeded random): each law's gamma is the maximum of the single-pair laws over all
 * pairs (orb, window, SSM, zone), margins included; the decided pair attains it; the result does
 * not depend on the order of the keypoints; every gamma is in [0, 1] exactly; nobody there gives
 * 0 everywhere; a robot at rest gets gamma_io = 0; pg_step works at the maximum capacities, is
 * deterministic and leaves its input alone; the phase advances by Omega_star dt. Near ties
 * (keypoints duplicated with relative offsets of 1e-16 to 1e-5, where the skip tests' slack and
 * the rounding meet): the orb ratio, the smallest distance and the window proximity equal, bit
 * for bit, the extreme of the single-pair values over every pair, and the decided pair is the
 * first that attains it. */
#include "tc_pg.h"

static PgInput g_in;   /* large: static */
static PgInput g_in2;
static PgInput g_copy;

/* random tick: nr robot points (nw with windows), nh keypoints */
static void random_tick(PgConfig* cfg, PgInput* in, uint32_t nr, uint32_t nw, uint32_t nh)
{
    uint32_t r, h, i;
    pg_config_default(cfg);
    cfg->kappa_in = tc_rng_uniform(0.1, 1.0);
    cfg->kappa_out = cfg->kappa_in * tc_rng_uniform(1.0, 4.0);
    cfg->orb_source = (tc_rng_below(2u) != 0u) ? PG_ORB_SHAPED : PG_ORB_NOMINAL;
    cfg->window_n = 1u + tc_rng_below(8u);
    cfg->window_delta = tc_rng_uniform(0.01, 0.5);
    for (i = 0; i < PG_MAX_SAMPLES; ++i) {
        cfg->alpha[i] = tc_rng_uniform(0.0, 4.0);
    }
    cfg->alpha[0] += 0.5;
    cfg->r_in_h = tc_rng_uniform(0.02, 0.2);
    cfg->r_out_h = cfg->r_in_h * tc_rng_uniform(1.0, 4.0);
    cfg->fusion = (tc_rng_below(2u) != 0u) ? PG_FUSION_MAX : PG_FUSION_MEAN;
    cfg->ssm_floor = (uint8_t)tc_rng_below(2u);
    cfg->sensor_uncertainty = tc_rng_uniform(0.0, 0.03);
    pg_input_clear(in);
    in->n_robot = nr;
    in->n_window_points = nw;
    in->n_human = nh;
    for (r = 0; r < nr; ++r) {
        tc_rng_vec(in->robot_pos[r], -0.5, 0.5);
        tc_rng_vec(in->robot_vel[r], -0.6, 0.6);
        for (i = 0; i <= cfg->window_n; ++i) {
            int j;
            for (j = 0; j < 3; ++j) {
                in->window[r][i][j] = in->robot_pos[r][j] +
                                      (double)i * cfg->window_delta * in->robot_vel[r][j];
            }
        }
    }
    for (h = 0; h < nh; ++h) {
        tc_rng_vec(in->human_pos[h], -0.5, 0.5);
        in->human_radius[h] = tc_rng_uniform(0.0, 0.05);
        in->human_age[h] = tc_rng_uniform(0.0, cfg->max_age);
        in->human_has_vel[h] = (uint8_t)tc_rng_below(2u);
        tc_rng_vec(in->human_vel[h], -2.0, 2.0);
    }
    in->phase = pg_phase_make(tc_rng_uniform(0.0, 1.0), tc_rng_uniform(0.0, cfg->omega));
}

/* The default configuration and one robot point at the origin, windowed, moving along x at
 * speed, with n_human keypoints at the origin (the caller places them). */
static void one_point(PgConfig* cfg, PgInput* in, uint32_t n_human, double speed)
{
    pg_config_default(cfg);
    pg_input_clear(in);
    in->n_robot = 1u;
    in->n_window_points = 1u;
    in->n_human = n_human;
    in->robot_vel[0][0] = speed;
}

static double speed_of(const PgConfig* cfg, const PgInput* in, uint32_t h)
{
    const double* u = in->human_vel[h];
    const double s = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    return (in->human_has_vel[h] == 1u) ? fmax(cfg->ssm_human_speed, s) : cfg->ssm_human_speed;
}

/* every law against the maximum of its single-pair calls */
static void check_aggregate(const PgConfig* cfg, const PgInput* in, const PgOutput* out)
{
    double io = 0.0, pw = 0.0, ssm = 0.0, rsz = 0.0, g;
    uint32_t r, h;
    for (r = 0; r < in->n_robot; ++r) {
        for (h = 0; h < in->n_human; ++h) {
            const double m = in->human_radius[h] + cfg->sensor_uncertainty;
            (void)pg_orb_pair(in->robot_pos[r], in->robot_vel[r], in->human_pos[h], m,
                              cfg->kappa_in, cfg->kappa_out, cfg->orb_source, &g);
            io = fmax(io, g);
            if (r < in->n_window_points) {
                (void)pg_window_pair((const double(*)[3])in->window[r], cfg->window_n + 1u,
                                     in->human_pos[h], m, cfg->alpha, cfg->r_in_h,
                                     cfg->r_out_h, &g);
                pw = fmax(pw, g);
            }
            (void)pg_ssm_pair(cfg, in->robot_pos[r], in->robot_vel[r], in->human_pos[h], m,
                              speed_of(cfg, in, h), &g);
            ssm = fmax(ssm, g);
            (void)pg_rsz_pair(in->robot_pos[r], in->human_pos[h], m, cfg->rsz_radius,
                              cfg->rsz_speed_factor, &g);
            rsz = fmax(rsz, g);
        }
    }
    TC_CLOSE(out->gamma_io, io, "gamma_io = max over pairs");
    TC_CLOSE(out->gamma_pw, pw, "gamma_pw = max over pairs");
    TC_CLOSE(out->gamma_ssm, ssm, "gamma_ssm = max over pairs");
    TC_CLOSE(out->gamma_rsz, rsz, "gamma_rsz = max over pairs");
    /* the decided pair attains the maximum */
    if (in->n_human > 0u && out->pair_io.robot >= 0) {
        const uint32_t pr = (uint32_t)out->pair_io.robot, ph = (uint32_t)out->pair_io.human;
        (void)pg_orb_pair(in->robot_pos[pr], in->robot_vel[pr], in->human_pos[ph],
                          in->human_radius[ph] + cfg->sensor_uncertainty, cfg->kappa_in,
                          cfg->kappa_out, cfg->orb_source, &g);
        TC_CLOSE(g, io, "pair_io attains gamma_io");
    }
    TC_CHECK(in->n_human == 0u || out->pair_io.robot >= 0, "no pair_io with keypoints");
}

static void check_ranges(const PgConfig* cfg, const PgOutput* out)
{
    const double g[] = {out->gamma_io, out->gamma_pw, out->gamma_ssm, out->gamma_rsz,
                        out->gamma_fused, out->gamma};
    size_t i;
    for (i = 0; i < sizeof g / sizeof g[0]; ++i) {
        TC_CHECK(g[i] >= 0.0 && g[i] <= 1.0, "gamma #%u = %.17g outside [0, 1]", (unsigned)i,
                 g[i]);
    }
    TC_CHECK(out->omega_star >= 0.0 && out->omega_star <= cfg->omega, "Omega_star %.17g",
             out->omega_star);
    TC_CHECK(out->phase.phi >= 0.0 && out->phase.phi <= 1.0, "phi %.17g", out->phase.phi);
    TC_CHECK(tc_output_finite(out), "NaN in the output");
}

static void random_ticks(void)
{
    PgConfig cfg;
    PgOutput out, out2;
    const long n = tc_begin_random(71u, 1500, "step random: max over pairs, order, ranges");
    for (tc_state.draw = 0; tc_state.draw < n; ++tc_state.draw) {
        const uint32_t nr = 1u + tc_rng_below(6u);
        const uint32_t nw = 1u + tc_rng_below(nr);
        const uint32_t nh = tc_rng_below(12u);
        uint32_t a, b;
        random_tick(&cfg, &g_in, nr, nw, nh);
        g_copy = g_in;
        TC_CHECK(pg_step(&cfg, &g_in, &out) == PG_OK, "status %s", pg_status_str(out.status));
        TC_CHECK(memcmp(&g_copy, &g_in, sizeof g_in) == 0, "pg_step changed its input");
        check_aggregate(&cfg, &g_in, &out);
        check_ranges(&cfg, &out);
        TC_CLOSE(out.phase.phi, fmin(g_in.phase.phi + out.omega_star * cfg.dt, 1.0),
                 "phi += Omega_star dt");
        TC_CLOSE(out.omega_target, (1.0 - out.gamma) * cfg.omega, "omega_target");
        /* deterministic */
        (void)pg_step(&cfg, &g_in, &out2);
        TC_CHECK(memcmp(&out, &out2, sizeof out) == 0, "two calls differ");
        /* keypoint order does not matter (swap two keypoints) */
        if (nh >= 2u) {
            g_in2 = g_in;
            a = tc_rng_below(nh);
            b = tc_rng_below(nh);
            memcpy(g_in2.human_pos[a], g_in.human_pos[b], sizeof g_in.human_pos[0]);
            memcpy(g_in2.human_pos[b], g_in.human_pos[a], sizeof g_in.human_pos[0]);
            memcpy(g_in2.human_vel[a], g_in.human_vel[b], sizeof g_in.human_vel[0]);
            memcpy(g_in2.human_vel[b], g_in.human_vel[a], sizeof g_in.human_vel[0]);
            g_in2.human_radius[a] = g_in.human_radius[b];
            g_in2.human_radius[b] = g_in.human_radius[a];
            g_in2.human_has_vel[a] = g_in.human_has_vel[b];
            g_in2.human_has_vel[b] = g_in.human_has_vel[a];
            (void)pg_step(&cfg, &g_in2, &out2);
            TC_CLOSE(out2.gamma, out.gamma, "gamma after swapping keypoints");
            TC_CLOSE(out2.gamma_io, out.gamma_io, "gamma_io after swapping keypoints");
            TC_CLOSE(out2.gamma_pw, out.gamma_pw, "gamma_pw after swapping keypoints");
        }
        /* nobody there */
        g_in.n_human = 0u;
        TC_CHECK(pg_step(&cfg, &g_in, &out) == PG_OK && tc_same(out.gamma, 0.0) &&
                     tc_same(out.gamma_io, 0.0) && tc_same(out.gamma_pw, 0.0) &&
                     tc_same(out.gamma_ssm, 0.0) && tc_same(out.gamma_rsz, 0.0) &&
                     tc_same(out.min_distance, 1e9) && out.pair_io.robot < 0,
                 "no keypoints: gamma %.17g", out.gamma);
        /* robot at rest: the orb does not brake */
        g_in.n_human = nh;
        for (a = 0; a < nr; ++a) {
            memset(g_in.robot_vel[a], 0, sizeof g_in.robot_vel[a]);
        }
        TC_CHECK(pg_step(&cfg, &g_in, &out) == PG_OK && tc_same(out.gamma_io, 0.0) &&
                     tc_same(out.gamma_ssm, 0.0),
                 "robot at rest: gamma_io %.17g, gamma_ssm %.17g", out.gamma_io, out.gamma_ssm);
    }
    (void)tc_end();
}

static void capacities_and_guards(void)
{
    PgConfig cfg;
    PgOutput out;
    uint32_t i;
    (void)tc_begin_random(72u, 1, "step at the maximum capacities");
    random_tick(&cfg, &g_in, PG_MAX_ROBOT_POINTS, PG_MAX_ROBOT_POINTS, PG_MAX_KEYPOINTS);
    cfg.window_n = PG_MAX_WINDOW;
    for (i = 0; i < PG_MAX_ROBOT_POINTS; ++i) {
        uint32_t k;
        for (k = 0; k <= PG_MAX_WINDOW; ++k) {
            int j;
            for (j = 0; j < 3; ++j) {
                g_in.window[i][k][j] = g_in.robot_pos[i][j] + 0.01 * (double)k *
                                                                  g_in.robot_vel[i][j];
            }
        }
    }
    TC_CHECK(pg_step(&cfg, &g_in, &out) == PG_OK, "status %s", pg_status_str(out.status));
    check_aggregate(&cfg, &g_in, &out);
    check_ranges(&cfg, &out);
    (void)tc_end();

    tc_begin("step: the fused mean never exceeds 1 (weights that round up)");
    pg_config_default(&cfg);
    cfg.beta_io = 1.9408988134970142; /* beta_io/sum + beta_pw/sum rounds to 1 + 2^-52 */
    cfg.beta_pw = 0.14281719410696558;
    pg_input_clear(&g_in);
    g_in.n_robot = 1u;
    g_in.n_window_points = 1u;
    g_in.n_human = 1u;
    g_in.robot_vel[0][0] = 0.3;
    g_in.human_pos[0][0] = 0.01; /* window and orb both at contact: both laws 1 */
    TC_CHECK(pg_step(&cfg, &g_in, &out) == PG_OK && tc_same(out.gamma_io, 1.0) &&
                 tc_same(out.gamma_pw, 1.0), "setup: both laws 1");
    TC_CHECK(out.gamma_fused <= 1.0 && out.gamma <= 1.0, "gamma_fused %.17g, gamma %.17g",
             out.gamma_fused, out.gamma);
    TC_CHECK(tc_same(out.omega_target, 0.0), "omega_target %.17g", out.omega_target);
    (void)tc_end();

    tc_begin("step: NULL pointers and the fail-safe first write");
    pg_config_default(&cfg);
    memset(&out, 0, sizeof out);
    TC_CHECK(pg_step(NULL, &g_in, &out) == PG_ERR_NULL && tc_same(out.gamma, 1.0) &&
                 tc_same(out.gamma_io, 1.0) && (out.faults & PG_FAULT_NULL) != 0u &&
                 tc_same(out.omega_star, 0.0), "NULL cfg");
    memset(&out, 0, sizeof out);
    TC_CHECK(pg_step(&cfg, NULL, &out) == PG_ERR_NULL && tc_same(out.gamma, 1.0), "NULL input");
    TC_CHECK(pg_step(&cfg, &g_in, NULL) == PG_ERR_NULL, "NULL output");
    g_in.n_robot = 3u;
    pg_input_clear(NULL); /* a no-op, not a crash */
    TC_CHECK(g_in.n_robot == 3u, "pg_input_clear(NULL) touched something");
    pg_input_clear(&g_in);
    TC_CHECK(g_in.n_robot == 0u, "pg_input_clear did not clear");
    (void)tc_end();

    tc_begin("step: law selection");
    {
        static const PgLaw laws[] = {PG_LAW_FUSED, PG_LAW_SSM, PG_LAW_RSZ, PG_LAW_NONE};
        uint32_t l;
        one_point(&cfg, &g_in, 1u, 0.3);
        g_in.human_pos[0][0] = 0.25;
        for (l = 0; l < 4u; ++l) {
            cfg.law = laws[l];
            (void)pg_step(&cfg, &g_in, &out);
            TC_CHECK(tc_same(out.gamma, (l == 0u)   ? out.gamma_fused
                                        : (l == 1u) ? out.gamma_ssm
                                        : (l == 2u) ? out.gamma_rsz
                                                    : 0.0),
                     "law %u drives gamma %.17g", l, out.gamma);
        }
        cfg.law = PG_LAW_FUSED;
        cfg.ssm_floor = 1u;
        (void)pg_step(&cfg, &g_in, &out);
        TC_CHECK(tc_same(out.gamma, fmax(out.gamma_fused, out.gamma_ssm)), "SSM floor");
    }
    (void)tc_end();
}

/* The exact extremes of a tick over every pair, by the single-pair functions: the largest orb
 * ratio (pg_orb_ratio), the smallest surface distance (sqrt(|p|^2) - margin, summed as the scan
 * sums it), the largest window proximity (pg_window_psi), each with the first pair attaining it
 * (robot points in order, then keypoints), and the robot point of the first pair inside the
 * Reduced Speed Zone (-1 if none). */
typedef struct {
    double orb_ratio, min_distance, psi;
    PgPair pair_io, pair_pw;
    int32_t zone_robot;
} TcExtremes;

static TcExtremes plain_extremes(const PgConfig* cfg, const PgInput* in)
{
    TcExtremes e = {-1.0e300, 1.0e300, -1.0, {-1, -1}, {-1, -1}, -1};
    uint32_t r, h;
    for (r = 0; r < in->n_robot; ++r) {
        for (h = 0; h < in->n_human; ++h) {
            const double m = in->human_radius[h] + cfg->sensor_uncertainty;
            const double* x = in->robot_pos[r];
            const double* xh = in->human_pos[h];
            const double p0 = xh[0] - x[0], p1 = xh[1] - x[1], p2 = xh[2] - x[2];
            const double d = sqrt((p0 * p0) + (p1 * p1) + (p2 * p2)) - m;
            const double u = pg_orb_ratio(x, in->robot_vel[r], xh, m);
            if (u > e.orb_ratio) {
                e.orb_ratio = u;
                e.pair_io.robot = (int32_t)r;
                e.pair_io.human = (int32_t)h;
            }
            e.min_distance = fmin(e.min_distance, d);
            if (e.zone_robot < 0 && d < cfg->rsz_radius) {
                e.zone_robot = (int32_t)r;
            }
            if (r < in->n_window_points) {
                const double psi = pg_window_psi((const double(*)[3])in->window[r],
                                                 cfg->window_n + 1u, xh, m, cfg->alpha);
                if (psi > e.psi) {
                    e.psi = psi;
                    e.pair_pw.robot = (int32_t)r;
                    e.pair_pw.human = (int32_t)h;
                }
            }
        }
    }
    return e;
}

/* pg_step against the single-pair laws and a plain scan of the distances: every gamma, the
 * smallest surface distance and the zone's pair */
static void check_plain_scan(const PgConfig* cfg, const PgInput* in, const PgOutput* out)
{
    const TcExtremes e = plain_extremes(cfg, in);
    check_aggregate(cfg, in, out);
    check_ranges(cfg, out);
    TC_CLOSE(out->min_distance, e.min_distance, "min_distance = min over pairs");
    TC_CHECK(out->pair_rsz.robot == e.zone_robot, "pair_rsz robot %d, want %d",
             (int)out->pair_rsz.robot, (int)e.zone_robot);
}

/* a tick of n_robot points at the origin, n_human keypoints at rest, nothing set yet */
static void edge_tick(PgConfig* cfg, PgInput* in, uint32_t nr, uint32_t nh)
{
    pg_config_default(cfg);
    pg_input_clear(in);
    in->n_robot = nr;
    in->n_window_points = 1u;
    in->n_human = nh;
}

/* Ticks at the edges of the pair skipping (the bounds' untrusted ranges, ties, penetration):
 * the result must still be that of the plain scan. */
static void skipping_edges(void)
{
    PgConfig cfg;
    PgOutput out;
    tc_begin("step skipping: a penetrating keypoint makes the distance reach negative");
    edge_tick(&cfg, &g_in, 1u, 2u);
    g_in.robot_vel[0][0] = 0.3;
    g_in.human_pos[0][0] = 0.05; /* 0.45 m inside a 0.5 m body part */
    g_in.human_radius[0] = 0.5;
    g_in.human_pos[1][1] = 0.2; /* a bare keypoint beside the robot point */
    TC_CHECK(pg_step(&cfg, &g_in, &out) == PG_OK, "status %s", pg_status_str(out.status));
    check_plain_scan(&cfg, &g_in, &out);
    TC_CHECK(out.min_distance < -0.4, "penetration not reported: %.17g", out.min_distance);
    (void)tc_end();

    tc_begin("step skipping: a reach below PG_TINY is never trusted");
    edge_tick(&cfg, &g_in, 1u, 2u);
    g_in.human_radius[1] = 1.0e-200; /* both keypoints on the resting robot point */
    TC_CHECK(pg_step(&cfg, &g_in, &out) == PG_OK, "status %s", pg_status_str(out.status));
    check_plain_scan(&cfg, &g_in, &out);
    TC_CHECK(tc_same(out.min_distance, -1.0e-200), "min_distance %.17g", out.min_distance);
    (void)tc_end();

    tc_begin("step skipping: a far2 bound below PG_TINY skips no keypoint");
    edge_tick(&cfg, &g_in, 1u, 3u);
    g_in.human_pos[0][0] = 1.0e-155; /* reach 1e-155 for the resting point: far2 not trusted */
    g_in.human_pos[1][1] = 2.0e-155;
    g_in.human_pos[2][2] = 0.5e-155; /* the closest, after them */
    TC_CHECK(pg_step(&cfg, &g_in, &out) == PG_OK, "status %s", pg_status_str(out.status));
    check_plain_scan(&cfg, &g_in, &out);
    TC_CHECK(out.min_distance > 0.0 && out.min_distance < 0.6e-155, "min_distance %.17g",
             out.min_distance);
    (void)tc_end();

    tc_begin("step skipping: an orb ratio below PG_TINY is never trusted");
    edge_tick(&cfg, &g_in, 2u, 2u);
    g_in.robot_vel[0][0] = 1.0e-160; /* approaching, ratio about 1e-160 */
    g_in.human_pos[0][0] = 1.0;
    g_in.human_pos[1][0] = 0.5; /* closer: the larger ratio, found after the tiny one */
    g_in.robot_pos[1][2] = 0.3;
    g_in.robot_vel[1][0] = 1.0e-200; /* moving, but |v| underflows */
    TC_CHECK(pg_step(&cfg, &g_in, &out) == PG_OK, "status %s", pg_status_str(out.status));
    check_plain_scan(&cfg, &g_in, &out);
    TC_CHECK(out.orb_ratio > 0.0 && out.orb_ratio < 1.0e-150, "orb_ratio %.17g", out.orb_ratio);
    TC_CHECK(out.pair_io.human == 1, "pair_io human %d, want 1", (int)out.pair_io.human);
    (void)tc_end();

    tc_begin("step skipping: a robot point slower than PG_TINY after a fast one");
    edge_tick(&cfg, &g_in, 2u, 1u);
    g_in.robot_vel[0][0] = 0.3;
    g_in.human_pos[0][0] = 0.5;
    g_in.robot_pos[1][0] = 0.6;
    g_in.robot_vel[1][0] = -1.0e-200; /* toward the keypoint, |v| underflows */
    TC_CHECK(pg_step(&cfg, &g_in, &out) == PG_OK, "status %s", pg_status_str(out.status));
    check_plain_scan(&cfg, &g_in, &out);
    TC_CHECK(out.pair_io.robot == 0, "pair_io robot %d, want 0", (int)out.pair_io.robot);
    (void)tc_end();

    tc_begin("step skipping: two keypoints at the same distance (a tie in the SSM distance)");
    edge_tick(&cfg, &g_in, 1u, 2u);
    g_in.robot_vel[0][1] = 2.0; /* along y only: not at rest although v[0] = 0 */
    g_in.human_pos[0][0] = 0.5;
    g_in.human_pos[1][0] = -0.5;
    TC_CHECK(pg_step(&cfg, &g_in, &out) == PG_OK, "status %s", pg_status_str(out.status));
    check_plain_scan(&cfg, &g_in, &out);
    TC_CHECK(out.gamma_ssm > 0.0 && out.pair_ssm.human == 0, "gamma_ssm %.17g, pair %d",
             out.gamma_ssm, (int)out.pair_ssm.human);
    (void)tc_end();

    tc_begin("step skipping: only fast keypoints near a fast robot point, slow deceleration");
    /* the shared constants' reach (v^2 / 2a) is then far beyond 1e3 m, where no keypoint of
     * theirs is: gamma_ssm comes from the fast keypoint alone, as in the plain scan */
    edge_tick(&cfg, &g_in, 1u, 2u);
    cfg.ssm_deceleration = 1.0e-3;
    TC_CHECK(pg_config_validate(&cfg) == PG_OK, "config");
    g_in.robot_vel[0][0] = 60.0;
    g_in.human_pos[0][0] = 8.0;
    g_in.human_has_vel[0] = 1u;
    g_in.human_vel[0][0] = -5.0; /* faster than ssm_human_speed: constants of its own */
    g_in.human_pos[1][0] = -90.0; /* a shared-constants keypoint, 90 m behind */
    TC_CHECK(pg_step(&cfg, &g_in, &out) == PG_OK, "status %s", pg_status_str(out.status));
    check_plain_scan(&cfg, &g_in, &out);
    TC_CHECK(out.gamma_ssm > 0.0 && out.pair_ssm.human >= 0, "gamma_ssm %.17g, pair %d",
             out.gamma_ssm, (int)out.pair_ssm.human);
    (void)tc_end();

    tc_begin("step skipping: a keypoint on a moving robot point, among many, gives gamma_io 1");
    /* the contact of pg_step's contract (proved): |xh - x|^2 = 0 and v.v > 0 on one pair of
     * many; the moving robot points each move along one axis, either way */
    {
        static const double dirs[6][3] = {{-0.3, 0.0, 0.0}, {0.0, 0.3, 0.0}, {0.0, -0.3, 0.0},
                                          {0.0, 0.0, 0.3},  {0.0, 0.0, -0.3}, {0.3, 0.0, 0.0}};
        uint32_t r;
        uint32_t h;
        int j;
        edge_tick(&cfg, &g_in, 6u, 50u);
        for (r = 0; r < 6u; ++r) {
            g_in.robot_pos[r][0] = 0.1 * (double)r;
            g_in.robot_pos[r][2] = 0.4;
            for (j = 0; j < 3; ++j) {
                g_in.robot_vel[r][j] = dirs[r][j];
            }
        }
        for (h = 0; h < 50u; ++h) {
            g_in.human_pos[h][0] = -2.0 + 0.08 * (double)h; /* a row 1 m beside the robot */
            g_in.human_pos[h][1] = 1.0;
            g_in.human_radius[h] = 0.02;
        }
        for (r = 0; r < 6u; ++r) {
            g_in2 = g_in;
            for (j = 0; j < 3; ++j) {
                g_in2.human_pos[40u - r][j] = g_in2.robot_pos[r][j]; /* the contact */
            }
            TC_CHECK(pg_step(&cfg, &g_in2, &out) == PG_OK, "status %s",
                     pg_status_str(out.status));
            check_plain_scan(&cfg, &g_in2, &out);
            TC_CHECK(tc_same(out.orb_ratio, PG_ORB_RATIO_MAX) && tc_same(out.gamma_io, 1.0),
                     "robot point %u: orb_ratio %.17g, gamma_io %.17g", r, out.orb_ratio,
                     out.gamma_io);
        }
        (void)pg_step(&cfg, &g_in, &out);
        TC_CHECK(out.gamma_io < 1.0, "without the contact gamma_io %.17g", out.gamma_io);
    }
    (void)tc_end();
}

/* Keypoints duplicated with tiny relative offsets: every law's extreme then has near ties
 * between a keypoint and its copies, which the scan's skip tests must neither drop nor mistake
 * for a larger value (kernel/src/pg_step.c; on reals proofs/real/pg_real_skips.c). */
static void near_ties(void)
{
    PgConfig cfg;
    PgOutput out;
    const long n = tc_begin_random(79u, 1500, "step near ties: the extremes bit for bit over every pair");
    for (tc_state.draw = 0; tc_state.draw < n; ++tc_state.draw) {
        const uint32_t nr = 1u + tc_rng_below(3u);
        const uint32_t base = 1u + tc_rng_below(6u);
        const uint32_t copies = 1u + tc_rng_below(4u);
        uint32_t h, k;
        TcExtremes e;
        random_tick(&cfg, &g_in, nr, 1u + tc_rng_below(nr), base * (1u + copies));
        for (h = 0; h < base; ++h) {
            for (k = 1; k <= copies; ++k) {
                const uint32_t c = base * k + h;
                /* a relative offset of 10^-16 to 10^-5, either way, in one coordinate (or the
                 * radius); positions and radii stay within their limits */
                const double rel = pow(10.0, -tc_rng_uniform(5.0, 16.0)) *
                                   ((tc_rng_below(2u) != 0u) ? 1.0 : -1.0);
                const uint32_t j = tc_rng_below(4u);
                memcpy(g_in.human_pos[c], g_in.human_pos[h], sizeof g_in.human_pos[h]);
                g_in.human_radius[c] = g_in.human_radius[h];
                g_in.human_age[c] = g_in.human_age[h];
                if (j < 3u) {
                    g_in.human_pos[c][j] += rel * fmax(fabs(g_in.human_pos[h][j]), 1e-3);
                } else {
                    g_in.human_radius[c] = fmax(g_in.human_radius[h] * (1.0 + rel), 0.0);
                }
            }
        }
        TC_CHECK(pg_step(&cfg, &g_in, &out) == PG_OK, "status %s", pg_status_str(out.status));
        e = plain_extremes(&cfg, &g_in);
        TC_CHECK(tc_same(out.orb_ratio, e.orb_ratio) && out.pair_io.robot == e.pair_io.robot &&
                     out.pair_io.human == e.pair_io.human,
                 "orb ratio %.17g at (%d, %d), every pair %.17g at (%d, %d)", out.orb_ratio,
                 (int)out.pair_io.robot, (int)out.pair_io.human, e.orb_ratio,
                 (int)e.pair_io.robot, (int)e.pair_io.human);
        TC_CHECK(tc_same(out.min_distance, e.min_distance), "min distance %.17g, every pair %.17g",
                 out.min_distance, e.min_distance);
        TC_CHECK(tc_same(out.psi, e.psi) && out.pair_pw.robot == e.pair_pw.robot &&
                     out.pair_pw.human == e.pair_pw.human,
                 "psi %.17g at (%d, %d), every pair %.17g at (%d, %d)", out.psi,
                 (int)out.pair_pw.robot, (int)out.pair_pw.human, e.psi, (int)e.pair_pw.robot,
                 (int)e.pair_pw.human);
        check_aggregate(&cfg, &g_in, &out);
    }
    (void)tc_end();
}

/* Beyond 32 keypoints the fast flags span several words (pg_step.c, fast_flag): a fast keypoint
 * of any index keeps its own SSM constants, wherever it sits among the others. */
static void many_keypoints(void)
{
    PgConfig cfg;
    PgOutput out, out2;
    PgOutput ref;
    uint32_t h;
    const long n = tc_begin_random(73u, 300, "step random, 33 to 128 keypoints: max over pairs");
    for (tc_state.draw = 0; tc_state.draw < n; ++tc_state.draw) {
        const uint32_t nr = 1u + tc_rng_below(3u);
        const uint32_t nh = 33u + tc_rng_below(PG_MAX_KEYPOINTS - 32u);
        random_tick(&cfg, &g_in, nr, 1u, nh);
        TC_CHECK(pg_step(&cfg, &g_in, &out) == PG_OK, "status %s", pg_status_str(out.status));
        check_aggregate(&cfg, &g_in, &out);
    }
    (void)tc_end();

    tc_begin("step: one fast keypoint among 40, at index 33 and at index 0");
    one_point(&cfg, &g_in, 40u, 0.5);
    for (h = 0u; h < 40u; ++h) {
        g_in.human_pos[h][0] = 3.0; /* slow and far: the shared constants give no braking */
        g_in.human_pos[h][1] = 0.05 * (double)h;
    }
    g_in.human_pos[33][0] = 1.2;
    g_in.human_pos[33][1] = 0.0;
    g_in.human_has_vel[33] = 1u;
    g_in.human_vel[33][0] = -5.0; /* far above ssm_human_speed: constants of its own */
    TC_CHECK(pg_step(&cfg, &g_in, &ref) == PG_OK && ref.gamma_ssm > 0.0 &&
                 ref.pair_ssm.human == 33,
             "keypoint 33 decides: gamma_ssm %.17g, pair %d", ref.gamma_ssm, ref.pair_ssm.human);
    check_aggregate(&cfg, &g_in, &ref);
    g_in2 = g_in;
    memcpy(g_in2.human_pos[0], g_in.human_pos[33], sizeof g_in.human_pos[0]);
    memcpy(g_in2.human_pos[33], g_in.human_pos[0], sizeof g_in.human_pos[0]);
    memcpy(g_in2.human_vel[0], g_in.human_vel[33], sizeof g_in.human_vel[0]);
    memcpy(g_in2.human_vel[33], g_in.human_vel[0], sizeof g_in.human_vel[0]);
    g_in2.human_has_vel[0] = 1u;
    g_in2.human_has_vel[33] = 0u;
    (void)pg_step(&cfg, &g_in2, &out);
    TC_CHECK(tc_same(out.gamma_ssm, ref.gamma_ssm) && out.pair_ssm.human == 0,
             "at index 0: gamma_ssm %.17g, pair %d", out.gamma_ssm, out.pair_ssm.human);
    g_in.human_has_vel[33] = 0u; /* the same keypoint at the shared speed bound brakes less */
    (void)pg_step(&cfg, &g_in, &out2);
    TC_CHECK(out2.gamma_ssm < ref.gamma_ssm, "without its speed: gamma_ssm %.17g", out2.gamma_ssm);
    (void)tc_end();
}

int main(int argc, char** argv)
{
    tc_state.binary = "test_step";
    (void)tc_run_step_topic(gv_dir(argc, argv), "step");
    capacities_and_guards();
    skipping_edges();
    random_ticks();
    many_keypoints();
    near_ties();
    return tc_summary();
}
