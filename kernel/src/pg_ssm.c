/* phaseguard: baselines: ISO/TS 15066 speed and separation monitoring, Reduced Speed Zone. */
#include "phaseguard/pg_laws.h"

#include <stddef.h>

#include "phaseguard/pg_config.h"
#include "pg_internal.h"
#include "pg_math.h"

double pg_ssm_speed_limit(const PgConfig* cfg, double distance, double human_speed)
{
    const double a = cfg->ssm_deceleration;
    const double t_r = cfg->ssm_reaction_time;
    /* S_p(v) = v^2/(2a) + v (T_r + v_h/a) + (v_h T_r + C + Z_r): solve S_p(v) = d for v >= 0 */
    const double b = t_r + (human_speed / a);
    const double c = (human_speed * t_r) + cfg->ssm_intrusion + cfg->ssm_robot_uncertainty;
    const double slack = distance - c;
    double v = 0.0;
    if (slack > 0.0) {
        v = a * (sqrt((b * b) + ((2.0 * slack) / a)) - b);
    }
    return pg_max(v, 0.0);
}

/* The surface distance dist - margin, within the bound pg_ssm_speed_limit requires. A function
 * of its own (the same operation) so that its proof sees only its arguments. */
/*@ requires dist: pg_in(dist, (double)0.0, (double)1.0e3);
    requires margin: pg_in(margin, (double)0.0, (double)PG_LIMIT_MARGIN);
    exits never: \false;
    assigns \nothing;
    ensures bound: pg_mag(\result, (double)1.0e3);
 */
static double ssm_gap(double dist, double margin)
{
    return dist - margin;
}

/* The SSM gamma for checked arguments. A function of its own (the same operations) so that the
 * proof of pg_ssm_pair's behaviours does not see its square roots and division. */
/*@ requires valid: \valid_read(cfg) && \valid_read(x + (0 .. 2)) && \valid_read(v + (0 .. 2)) &&
                    \valid_read(xh + (0 .. 2));
    requires cfg_ok: pg_valid_config(cfg);
    requires ranges: pg_pair_ok(x, xh, v, margin) &&
                     pg_in(human_speed, (double)0.0, (double)PG_LIMIT_SPEED);
    exits never: \false;
    assigns errno;
    ensures range: pg_unit(\result);
 */
static double ssm_gamma(const PgConfig* cfg, const double x[3], const double v[3],
                        const double xh[3], double margin, double human_speed)
{
    /* for the provers: the facts the calls below need, stated where the context is small */
    /*@ assert facts: pg_baselines_cfg_ok(cfg) &&
                      pg_in(margin, (double)0.0, (double)PG_LIMIT_MARGIN) &&
                      pg_in(human_speed, (double)0.0, (double)1.0e3); */
    const double speed = sqrt(pg_norm2(v));
    double g = 0.0;
    /* a robot at rest needs no braking; otherwise the share of speed above the limit */
    if (speed <= 0.0) {
        g = 0.0;
    } else {
        /* positions within PG_LIMIT_POSITION are at most 200 sqrt(3) < 1e3 apart: the clamp
         * changes nothing and states the bound pg_ssm_speed_limit requires */
        const double d = ssm_gap(pg_clamp(sqrt(pg_dist2(x, xh)), 0.0, 1.0e3), margin);
        const double limit = pg_ssm_speed_limit(cfg, d, human_speed);
        g = pg_clamp(1.0 - (limit / speed), 0.0, 1.0);
    }
    return g;
}

/* The zone's gamma for checked arguments: 1 - speed_factor inside the zone, else 0. A function
 * of its own (the same operations) so that the proof of pg_rsz_pair's behaviours does not see
 * the square root. */
/*@ requires valid: \valid_read(x + (0 .. 2)) && \valid_read(xh + (0 .. 2));
    requires factor: pg_in(speed_factor, (double)0.0, (double)1.0);
    exits never: \false;
    assigns errno;
    ensures range: pg_unit(\result);
 */
static double rsz_gamma(const double x[3], const double xh[3], double margin, double radius,
                        double speed_factor)
{
    double g = 0.0;
    if ((sqrt(pg_dist2(x, xh)) - margin) < radius) {
        /* speed_factor in [0, 1] (checked), so 1 - speed_factor is too: the clamp changes
         * nothing and states the range */
        g = pg_clamp(1.0 - speed_factor, 0.0, 1.0);
    }
    return g;
}

PgStatus pg_ssm_pair(const PgConfig* cfg, const double x[3], const double v[3],
                     const double xh[3], double margin, double human_speed, double* gamma)
{
    PgStatus st = PG_OK;
    if (gamma == NULL) {
        return PG_ERR_NULL;
    }
    /* *gamma (separated from the inputs) is written once per path, after the checks: they then
     * read the inputs as the caller passed them, which is what the behaviours talk about. Every
     * fault gives the fail-safe 1. */
    if ((cfg == NULL) || (x == NULL) || (v == NULL) || (xh == NULL)) {
        *gamma = 1.0;
        return PG_ERR_NULL;
    }
    if (pg_config_validate(cfg) != PG_OK) {
        *gamma = 1.0;
        return PG_ERR_CFG_SSM;
    }
    st = pg_status_worse(pg_check_pair_args(x, xh, v, margin),
                         pg_check_scalar(human_speed, 0.0, PG_LIMIT_SPEED));
    /*@ assert checked: st == PG_OK ==> (pg_pair_finite(x, xh, v, margin) &&
                                         \is_finite(human_speed)); */
    if (st != PG_OK) {
        *gamma = 1.0;
        return st;
    }
    *gamma = ssm_gamma(cfg, x, v, xh, margin, human_speed);
    return PG_OK;
}

PgStatus pg_rsz_pair(const double x[3], const double xh[3], double margin, double radius,
                     double speed_factor, double* gamma)
{
    PgStatus st = PG_OK;
    if (gamma == NULL) {
        return PG_ERR_NULL;
    }
    /* *gamma is written once per path, after the checks (as in pg_ssm_pair) */
    if ((x == NULL) || (xh == NULL)) {
        *gamma = 1.0;
        return PG_ERR_NULL;
    }
    st = pg_check_rsz(radius, speed_factor);
    if (st == PG_OK) {
        st = pg_check_pair_args(x, xh, NULL, margin);
    }
    /*@ assert checked: st == PG_OK ==> pg_pair_finite(x, xh, \null, margin); */
    if (st != PG_OK) {
        *gamma = 1.0;
        return st;
    }
    *gamma = rsz_gamma(x, xh, margin, radius, speed_factor);
    return PG_OK;
}
