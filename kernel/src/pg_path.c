/* phaseguard: piecewise-linear path in phase, x_d(phi), its derivative and window samples. */
#include "phaseguard/pg_path.h"

#include <stddef.h>

#include "phaseguard/pg_config.h"

#include "pg_internal.h"
#include "pg_math.h"

PgStatus pg_path_validate(const PgPath* path)
{
    uint32_t k;
    if (path == NULL) {
        return PG_ERR_NULL;
    }
    if ((path->n < 2u) || (path->n > PG_MAX_WAYPOINTS) || (path->cyclic > 1u)) {
        return PG_ERR_PATH;
    }
    /* knots from 0 to 1, strictly increasing; points finite and bounded */
    if ((!(fabs(path->knot[0]) <= 0.0)) || (!(fabs(path->knot[path->n - 1u] - 1.0) <= 0.0))) {
        return PG_ERR_PATH;
    }
    /*@ loop invariant idx: 0 <= k <= path->n;
        loop assigns k;
        loop variant path->n - k;
     */
    for (k = 0u; k < path->n; ++k) {
        if (pg_check_vec(path->point[k], PG_LIMIT_POSITION) != PG_OK) {
            return PG_ERR_PATH;
        }
        if ((k > 0u) && (!(path->knot[k] > path->knot[k - 1u]))) {
            return PG_ERR_PATH;
        }
    }
    /* a cyclic path must close on itself */
    if ((path->cyclic == 1u) && (pg_dist2(path->point[0], path->point[path->n - 1u]) > 0.0)) {
        return PG_ERR_PATH;
    }
    return PG_OK;
}

/* phi mapped into [0, 1]: wrapped for a cyclic path, clamped otherwise. */
/*@ requires valid: \valid_read(path);
    assigns \nothing;
    exits never: \false;
    ensures range: pg_unit(\result);
 */
static double path_phase(const PgPath* path, double phi)
{
    double p = phi;
    if (path->cyclic == 1u) {
        p = phi - floor(phi);
    }
    return pg_clamp(p, 0.0, 1.0);
}

/* Halvings of the binary search: hi - lo starts at n - 1 <= PG_MAX_WAYPOINTS - 1 = 255 and is at
 * most ceil((hi - lo) / 2) after each, so 8 end it; one more is a margin. */
#define PG_PATH_SEARCH_STEPS 9u

/* Index k of the segment [knot[k], knot[k+1]) holding p (the last one for p = 1): binary search.
 * lo < hi <= n - 1 <= 255 throughout, so mid = (lo + hi) / 2 cannot wrap, equals
 * lo + (hi - lo) / 2, and is at most (254 + 255) / 2 = 254: each bound is evident from the
 * values alone (no relation between lo and hi is needed to see mid < 255 and k + 1 <= 255). */
/*@ requires valid: \valid_read(path);
    requires count: 2 <= path->n <= PG_MAX_WAYPOINTS;
    assigns \nothing;
    exits never: \false;
    ensures segment: 0 <= \result <= path->n - 2;
 */
static uint32_t path_segment(const PgPath* path, double p)
{
    uint32_t lo = 0u;
    uint32_t hi = path->n - 1u;
    uint32_t steps;
    /*@ loop invariant count: 0 <= steps <= PG_PATH_SEARCH_STEPS;
        loop invariant order: 0 <= lo < hi <= path->n - 1;
        loop assigns steps, lo, hi;
        loop unroll PG_PATH_SEARCH_STEPS;
        loop variant PG_PATH_SEARCH_STEPS - steps;
     */
    for (steps = 0u; (steps < PG_PATH_SEARCH_STEPS) && ((hi - lo) > 1u); ++steps) {
        const uint32_t mid = (lo + hi) / 2u;
        if (path->knot[mid] <= p) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    return lo;
}

/* pos = a + t (b - a) and dpos = (b - a) / span, component by component. */
/*@ requires valid: \valid_read(a + (0 .. 2)) && \valid_read(b + (0 .. 2)) &&
                    \valid(pos + (0 .. 2)) && \valid(dpos + (0 .. 2));
    requires sep: \separated(pos + (0 .. 2), dpos + (0 .. 2)) &&
                  \separated(a + (0 .. 2), pos + (0 .. 2), dpos + (0 .. 2)) &&
                  \separated(b + (0 .. 2), pos + (0 .. 2), dpos + (0 .. 2));
    assigns pos[0 .. 2], dpos[0 .. 2];
    exits never: \false;
 */
static void path_lerp(const double a[3], const double b[3], double t, double span, double pos[3],
                      double dpos[3])
{
    uint32_t j;
    /*@ loop invariant idx: 0 <= j <= 3;
        loop assigns j, pos[0 .. 2], dpos[0 .. 2];
        loop variant 3 - j;
     */
    for (j = 0u; j < 3u; ++j) {
        const double delta = b[j] - a[j];
        pos[j] = a[j] + (t * delta);
        dpos[j] = delta / span;
    }
}

/* x_d(phi) and dx_d/dphi for a path that passed pg_path_validate (only its count matters to the
 * memory accesses: the segment index k satisfies k + 1 <= n - 1). */
/*@ requires valid: \valid_read(path) && \valid(pos + (0 .. 2)) && \valid(dpos + (0 .. 2));
    requires count: 2 <= path->n <= PG_MAX_WAYPOINTS;
    requires sep: \separated(pos + (0 .. 2), dpos + (0 .. 2)) &&
                  \separated(path, pos + (0 .. 2)) && \separated(path, dpos + (0 .. 2));
    assigns pos[0 .. 2], dpos[0 .. 2];
    exits never: \false;
 */
static void eval_unchecked(const PgPath* path, double phi, double pos[3], double dpos[3])
{
    const double p = path_phase(path, phi);
    const uint32_t k = path_segment(path, p);
    /*@ assert rows: \valid_read(&path->point[k][0] + (0 .. 2)) &&
                     \valid_read(&path->point[k + 1][0] + (0 .. 2)); */
    const double span = path->knot[k + 1u] - path->knot[k];
    const double t = pg_clamp((p - path->knot[k]) / span, 0.0, 1.0);
    path_lerp(path->point[k], path->point[k + 1u], t, span, pos, dpos);
}

PgStatus pg_path_eval(const PgPath* path, double phi, double pos[3], double dpos[3])
{
    const PgStatus st = pg_path_validate(path);
    uint32_t j;
    if ((pos == NULL) || (dpos == NULL)) {
        return PG_ERR_NULL;
    }
    /*@ loop invariant idx: 0 <= j <= 3;
        loop assigns j, pos[0 .. 2], dpos[0 .. 2];
        loop variant 3 - j;
     */
    for (j = 0u; j < 3u; ++j) {
        pos[j] = 0.0;
        dpos[j] = 0.0;
    }
    if (st != PG_OK) {
        return st;
    }
    if (pg_is_finite(phi) == 0) {
        return PG_ERR_PATH;
    }
    eval_unchecked(path, pg_clamp(phi, -PG_LIMIT_PHASE_RATE, PG_LIMIT_PHASE_RATE), pos, dpos);
    return PG_OK;
}

PgStatus pg_path_window(const PgPath* path, double phi, double window_delta, uint32_t n,
                        double samples[][3])
{
    PgStatus st = pg_path_validate(path);
    double unused[3];
    uint32_t i;
    if (samples == NULL) {
        return PG_ERR_NULL;
    }
    if ((st == PG_OK) && ((n < 1u) || (n > PG_MAX_WINDOW) || (pg_is_finite(phi) == 0) ||
                          (!(window_delta >= 0.0)) || (!(window_delta <= 1.0)))) {
        st = PG_ERR_PATH;
    }
    if (st != PG_OK) {
        return st;
    }
    /* samples at phi + i delta; eval clamps an open path at its end */
    /*@ loop invariant idx: 0 <= i <= n + 1;
        loop assigns i, samples[0 .. n][0 .. 2], unused[0 .. 2];
        loop variant n + 1 - i;
     */
    for (i = 0u; i <= n; ++i) {
        const double p = pg_clamp(phi, 0.0, 1.0) + ((window_delta * (double)i) / (double)n);
        eval_unchecked(path, p, samples[i], unused);
    }
    return PG_OK;
}

/* pg_path_window into a full window row of PG_MAX_SAMPLES samples (n <= PG_MAX_WINDOW): states
 * the write as the whole row, the form of pg_path_fill_point's assigns clause. */
/*@ requires valid: \valid_read(path) && \valid(window + (0 .. PG_MAX_WINDOW));
    requires count: 1 <= n <= PG_MAX_WINDOW;
    requires sep: \separated(path, window + (0 .. PG_MAX_WINDOW));
    assigns window[0 .. PG_MAX_WINDOW][0 .. 2], errno;
    exits never: \false;
    ensures codes: \result == PG_OK || \result == PG_ERR_NULL || \result == PG_ERR_PATH;
 */
static PgStatus path_fill_window(const PgPath* path, double phi, double window_delta, uint32_t n,
                                 double window[][3])
{
    return pg_path_window(path, phi, window_delta, n, window);
}

/* Intended velocity x_d'(phi) Omega from the derivative dpos; at the end of an open path the
 * robot rests. */
/*@ requires valid: \valid_read(dpos + (0 .. 2)) && \valid(vel + (0 .. 2));
    requires sep: \separated(dpos + (0 .. 2), vel + (0 .. 2));
    exits never: \false;
    assigns vel[0 .. 2];
 */
static void path_velocity(uint8_t cyclic, double phi, double omega, const double dpos[3],
                          double vel[3])
{
    uint32_t j;
    /*@ loop invariant idx: 0 <= j <= 3;
        loop assigns j, vel[0 .. 2];
        loop variant 3 - j;
     */
    for (j = 0u; j < 3u; ++j) {
        vel[j] = ((cyclic == 0u) && (phi >= 1.0)) ? 0.0 : (dpos[j] * omega);
    }
}

PgStatus pg_path_fill_point(const PgPath* path, const PgConfig* cfg, uint32_t robot, PgInput* in)
{
    PgStatus st = PG_OK;
    double dpos[3];
    if ((path == NULL) || (cfg == NULL) || (in == NULL)) {
        return PG_ERR_NULL;
    }
    if ((robot >= PG_MAX_ROBOT_POINTS) || (pg_config_validate(cfg) != PG_OK)) {
        return PG_ERR_PATH;
    }
    /*@ assert window_n: 1 <= cfg->window_n <= PG_MAX_WINDOW; */
    st = pg_path_eval(path, in->phase.phi, in->robot_pos[robot], dpos);
    if (st == PG_OK) {
        st = path_fill_window(path, in->phase.phi, cfg->window_delta, cfg->window_n,
                              in->window[robot]);
    }
    /* intended velocity x_d'(phi) Omega; at the end of an open path the robot rests */
    path_velocity(path->cyclic, in->phase.phi, cfg->omega, dpos, in->robot_vel[robot]);
    return st;
}
