/* phaseguard: configuration defaults and the validator (the one place ranges are stated). */
#include "phaseguard/pg_config.h"

#include <stddef.h>

#include "pg_internal.h"

void pg_config_default(PgConfig* cfg)
{
    uint32_t i;
    if (cfg == NULL) {
        return;
    }
    /* impulse orb */
    cfg->kappa_in = PG_DEFAULT_KAPPA_IN;
    cfg->kappa_out = PG_DEFAULT_KAPPA_OUT;
    cfg->orb_source = PG_ORB_NOMINAL;
    /* prognosis window */
    cfg->window_n = PG_DEFAULT_WINDOW_N;
    cfg->window_delta = PG_DEFAULT_WINDOW_DELTA;
    cfg->r_in_h = PG_DEFAULT_R_IN_H;
    cfg->r_out_h = PG_DEFAULT_R_OUT_H;
    /* fusion */
    cfg->beta_io = PG_DEFAULT_BETA_IO;
    cfg->beta_pw = PG_DEFAULT_BETA_PW;
    cfg->fusion = PG_FUSION_MEAN;
    cfg->law = PG_LAW_FUSED;
    cfg->ssm_floor = 0u;
    /* speed and separation monitoring */
    cfg->ssm_human_speed = PG_DEFAULT_SSM_HUMAN_SPEED;
    cfg->ssm_reaction_time = PG_DEFAULT_SSM_REACTION_TIME;
    cfg->ssm_deceleration = PG_DEFAULT_SSM_DECELERATION;
    cfg->ssm_intrusion = PG_DEFAULT_SSM_INTRUSION;
    cfg->ssm_robot_uncertainty = PG_DEFAULT_SSM_ROBOT_UNCERTAINTY;
    /* reduced speed zone */
    cfg->rsz_radius = PG_DEFAULT_RSZ_RADIUS;
    cfg->rsz_speed_factor = PG_DEFAULT_RSZ_SPEED_FACTOR;
    /* keypoints */
    cfg->sensor_uncertainty = PG_DEFAULT_SENSOR_UNCERTAINTY;
    cfg->max_age = PG_DEFAULT_MAX_AGE;
    /* phase */
    cfg->omega = PG_DEFAULT_OMEGA;
    cfg->dt = PG_DEFAULT_DT;
    cfg->phase_acc_max = PG_DEFAULT_PHASE_ACC_MAX;
    cfg->phase_jerk_max = PG_DEFAULT_PHASE_JERK_MAX;
    cfg->phase_mode = PG_PHASE_CLAMP;
    /* prognosis window weights, last: the default ones, then the zero tail, whose loop
     * invariant is then the postcondition (the same stores as zeroing all first) */
    cfg->alpha[0] = PG_DEFAULT_ALPHA_0;
    cfg->alpha[1] = PG_DEFAULT_ALPHA_1;
    cfg->alpha[2] = PG_DEFAULT_ALPHA_2;
    cfg->alpha[3] = PG_DEFAULT_ALPHA_3;
    /*@ loop invariant idx: 4 <= i <= PG_MAX_SAMPLES;
        loop invariant zero: \forall integer j; 4 <= j < i ==> pg_is_zero(cfg->alpha[j]);
        loop assigns i, cfg->alpha[4 .. PG_MAX_SAMPLES - 1];
        loop variant PG_MAX_SAMPLES - i;
     */
    for (i = 4u; i < PG_MAX_SAMPLES; ++i) {
        cfg->alpha[i] = 0.0;
    }
}

/* True when lo <= x <= hi (false for NaN). */
/*@ assigns \nothing;
    exits never: \false;
    ensures flag: \result == 0 || \result == 1;
    ensures def: \result == 1 <==> pg_in(x, lo, hi);
 */
static int in_range(double x, double lo, double hi)
{
    return ((x >= lo) && (x <= hi)) ? 1 : 0;
}

/* True when lo < x <= hi (false for NaN). */
/*@ assigns \nothing;
    exits never: \false;
    ensures flag: \result == 0 || \result == 1;
    ensures def: \result == 1 <==> pg_in_open(x, lo, hi);
 */
static int in_range_open(double x, double lo, double hi)
{
    return ((x > lo) && (x <= hi)) ? 1 : 0;
}

/* True when the enum value e is one of 0 .. count - 1. */
/*@ assigns \nothing;
    exits never: \false;
    ensures flag: \result == 0 || \result == 1;
    ensures def: \result == 1 <==> 0 <= e < count;
 */
static int enum_ok(int e, int count)
{
    return ((e >= 0) && (e < count)) ? 1 : 0;
}

/* True when the orb's thresholds are ordered as the law needs them: lo = 0.5/kappa_out <=
 * hi = 0.5/kappa_in <= PG_ORB_RATIO_MAX (a contact's ratio). For validated kappas,
 * PG_KAPPA_MIN <= kappa_in <= kappa_out, this always holds (IEEE division is correctly rounded,
 * hence monotone, and 0.5 / PG_KAPPA_MIN = 500): it is checked rather than assumed so that the
 * proofs of the orb (inner, outer and contact clauses) need no rounding-monotonicity lemma, which
 * cvc5 and z3 do not decide on doubles. Defensive: never false after the range checks. */
/*@ requires ranges: pg_in(kappa_in, (double)PG_KAPPA_MIN, (double)1.0e3) &&
                     pg_in(kappa_out, (double)PG_KAPPA_MIN, (double)1.0e3);
    exits never: \false;
    assigns \nothing;
    ensures flag: \result == 0 || \result == 1;
    ensures def: \result == 1 <==> pg_orb_thresholds_ok(kappa_in, kappa_out);
 */
static int orb_thresholds_ok(double kappa_in, double kappa_out)
{
    const double hi = 0.5 / kappa_in;
    return (((0.5 / kappa_out) <= hi) && (hi <= PG_ORB_RATIO_MAX)) ? 1 : 0;
}

PgStatus pg_check_kappa(double kappa_in, double kappa_out)
{
    PgStatus st = PG_OK;
    if (in_range(kappa_in, PG_KAPPA_MIN, 1.0e3) == 0) {
        st = PG_ERR_CFG_KAPPA_IN;
    } else if ((in_range(kappa_out, PG_KAPPA_MIN, 1.0e3) == 0) || (kappa_out < kappa_in)) {
        st = PG_ERR_CFG_KAPPA_OUT;
    } else if (orb_thresholds_ok(kappa_in, kappa_out) == 0) {
        st = PG_ERR_CFG_KAPPA_OUT;
    } else {
        st = PG_OK;
    }
    return st;
}

PgStatus pg_check_window(const double alpha[], uint32_t n_samples, double r_in, double r_out)
{
    PgStatus st = PG_OK;
    int some = 0;
    uint32_t i;
    if ((n_samples < 2u) || (n_samples > PG_MAX_SAMPLES)) {
        return PG_ERR_CFG_WINDOW_N;
    }
    /* weights alpha_0 .. alpha_n: each in [0, 1e6], one at least PG_ALPHA_MIN */
    /*@ loop invariant idx: 0 <= i <= n_samples;
        loop invariant codes: st == PG_OK || st == PG_ERR_CFG_ALPHA;
        loop invariant each: st == PG_OK <==>
          (\forall integer j; 0 <= j < i ==> pg_in(alpha[j], (double)0.0, (double)1.0e6));
        loop invariant some: some != 0 <==> pg_alpha_some(alpha, i);
        loop assigns i, st, some;
        loop variant n_samples - i;
     */
    for (i = 0u; i < n_samples; ++i) {
        if (in_range(alpha[i], 0.0, 1.0e6) == 0) {
            st = PG_ERR_CFG_ALPHA;
        }
        if (alpha[i] >= PG_ALPHA_MIN) {
            some = 1;
        }
    }
    if ((st == PG_OK) && (some == 0)) {
        st = PG_ERR_CFG_ALPHA;
    }
    if (st != PG_OK) {
        return st;
    }
    /* radii: inner at least the contact distance, outer not below inner */
    if (in_range(r_in, PG_MIN_DISTANCE, 100.0) == 0) {
        st = PG_ERR_CFG_R_IN;
    } else if ((in_range(r_out, PG_MIN_DISTANCE, 100.0) == 0) || (r_out < r_in)) {
        st = PG_ERR_CFG_R_OUT;
    } else {
        st = PG_OK;
    }
    return st;
}

PgStatus pg_check_fusion(double beta_io, double beta_pw, PgFusion fusion)
{
    PgStatus st = PG_OK;
    if ((in_range(beta_io, 0.0, 1.0e6) == 0) || (in_range(beta_pw, 0.0, 1.0e6) == 0)) {
        st = PG_ERR_CFG_BETA;
    } else if ((beta_io + beta_pw) <= 0.0) {
        st = PG_ERR_CFG_BETA_ZERO;
    } else if (enum_ok((int)fusion, (int)PG_FUSION_COUNT) == 0) {
        st = PG_ERR_CFG_FUSION;
    } else {
        st = PG_OK;
    }
    return st;
}

PgStatus pg_check_rsz(double radius, double speed_factor)
{
    return ((in_range(radius, 0.0, 100.0) != 0) && (in_range(speed_factor, 0.0, 1.0) != 0))
               ? PG_OK
               : PG_ERR_CFG_RSZ;
}

/*@ requires valid: \valid_read(cfg);
    exits never: \false;
    assigns \nothing;
    ensures names: \result == PG_OK || (PG_ERR_CFG_KAPPA_IN <= \result <= PG_ERR_CFG_LAW);
    ensures ok: \result == PG_OK <==> pg_laws_cfg_ok(cfg);
 */
static PgStatus validate_laws(const PgConfig* cfg)
{
    PgStatus st = pg_check_kappa(cfg->kappa_in, cfg->kappa_out);
    if (st != PG_OK) {
        return st;
    }
    if (enum_ok((int)cfg->orb_source, (int)PG_ORB_SOURCE_COUNT) == 0) {
        return PG_ERR_CFG_ORB_SOURCE;
    }
    if ((cfg->window_n < 1u) || (cfg->window_n > PG_MAX_WINDOW)) {
        return PG_ERR_CFG_WINDOW_N;
    }
    if (in_range(cfg->window_delta, 0.0, 1.0) == 0) {
        return PG_ERR_CFG_WINDOW_DELTA;
    }
    st = pg_check_window(cfg->alpha, cfg->window_n + 1u, cfg->r_in_h, cfg->r_out_h);
    if (st != PG_OK) {
        return st;
    }
    st = pg_check_fusion(cfg->beta_io, cfg->beta_pw, cfg->fusion);
    if (st != PG_OK) {
        return st;
    }
    if ((enum_ok((int)cfg->law, (int)PG_LAW_COUNT) == 0) || (cfg->ssm_floor > 1u)) {
        st = PG_ERR_CFG_LAW;
    }
    return st;
}

/*@ requires valid: \valid_read(cfg);
    exits never: \false;
    assigns \nothing;
    ensures names: \result == PG_OK || (PG_ERR_CFG_SSM <= \result <= PG_ERR_CFG_UNCERTAINTY);
    ensures ok: \result == PG_OK <==> pg_baselines_cfg_ok(cfg);
 */
static PgStatus validate_baselines(const PgConfig* cfg)
{
    PgStatus st = PG_OK;
    if ((in_range(cfg->ssm_human_speed, 0.0, 10.0) == 0) ||
        (in_range(cfg->ssm_reaction_time, 0.0, 10.0) == 0) ||
        (in_range(cfg->ssm_deceleration, 1.0e-3, 1.0e3) == 0) ||
        (in_range(cfg->ssm_intrusion, 0.0, 10.0) == 0) ||
        (in_range(cfg->ssm_robot_uncertainty, 0.0, 10.0) == 0)) {
        st = PG_ERR_CFG_SSM;
    } else if (pg_check_rsz(cfg->rsz_radius, cfg->rsz_speed_factor) != PG_OK) {
        st = PG_ERR_CFG_RSZ;
    } else if (in_range(cfg->max_age, 0.0, 1.0e3) == 0) {
        st = PG_ERR_CFG_MAX_AGE;
    } else if (in_range(cfg->sensor_uncertainty, 0.0, 10.0) == 0) {
        st = PG_ERR_CFG_UNCERTAINTY;
    } else {
        st = PG_OK;
    }
    return st;
}

PgStatus pg_check_phase_config(const PgConfig* cfg)
{
    PgStatus st = PG_OK;
    if (in_range(cfg->omega, 0.0, 1.0e3) == 0) {
        st = PG_ERR_CFG_OMEGA;
    } else if (in_range(cfg->dt, 1.0e-6, 1.0) == 0) {
        st = PG_ERR_CFG_DT;
    } else if ((in_range_open(cfg->phase_acc_max, 0.0, 1.0e9) == 0) ||
               (in_range_open(cfg->phase_jerk_max, 0.0, 1.0e9) == 0)) {
        st = PG_ERR_CFG_LIMITER;
    } else if (enum_ok((int)cfg->phase_mode, (int)PG_PHASE_MODE_COUNT) == 0) {
        st = PG_ERR_CFG_PHASE_MODE;
    } else {
        st = PG_OK;
    }
    return st;
}

PgStatus pg_config_validate(const PgConfig* cfg)
{
    PgStatus st = PG_ERR_NULL;
    if (cfg != NULL) {
        /* groups in a fixed order: the first bad parameter is the one reported */
        st = validate_laws(cfg);
        if (st == PG_OK) {
            st = validate_baselines(cfg);
        }
        if (st == PG_OK) {
            st = pg_check_phase_config(cfg);
        }
    }
    return st;
}
