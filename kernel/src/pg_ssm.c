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

PgStatus pg_ssm_pair(const PgConfig* cfg, const double x[3], const double v[3],
                     const double xh[3], double margin, double human_speed, double* gamma)
{
    PgStatus st = PG_OK;
    double speed;
    if (gamma == NULL) {
        return PG_ERR_NULL;
    }
    *gamma = 1.0;
    if ((cfg == NULL) || (x == NULL) || (v == NULL) || (xh == NULL)) {
        return PG_ERR_NULL;
    }
    if (pg_config_validate(cfg) != PG_OK) {
        return PG_ERR_CFG_SSM;
    }
    st = pg_status_worse(pg_check_pair_args(x, xh, v, margin),
                         pg_check_scalar(human_speed, 0.0, PG_LIMIT_SPEED));
    if (st != PG_OK) {
        return st;
    }
    speed = sqrt(pg_norm2(v));
    /* a robot at rest needs no braking; otherwise the share of speed above the limit */
    if (speed <= 0.0) {
        *gamma = 0.0;
    } else {
        const double d = sqrt(pg_dist2(x, xh)) - margin;
        const double limit = pg_ssm_speed_limit(cfg, d, human_speed);
        *gamma = pg_clamp(1.0 - (limit / speed), 0.0, 1.0);
    }
    return PG_OK;
}

PgStatus pg_rsz_pair(const double x[3], const double xh[3], double margin, double radius,
                     double speed_factor, double* gamma)
{
    PgStatus st = PG_OK;
    if (gamma == NULL) {
        return PG_ERR_NULL;
    }
    *gamma = 1.0;
    if ((x == NULL) || (xh == NULL)) {
        return PG_ERR_NULL;
    }
    st = pg_check_rsz(radius, speed_factor);
    if (st == PG_OK) {
        st = pg_check_pair_args(x, xh, NULL, margin);
    }
    if (st != PG_OK) {
        return st;
    }
    *gamma = 0.0;
    if ((sqrt(pg_dist2(x, xh)) - margin) < radius) {
        /* speed_factor in [0, 1] (checked), so 1 - speed_factor is too: the clamp changes
         * nothing and states the range */
        *gamma = pg_clamp(1.0 - speed_factor, 0.0, 1.0);
    }
    return PG_OK;
}
