/* phaseguard: the braking laws for a single (robot point, keypoint) pair.
 *
 * The pure blends take already-validated numbers; the *_pair functions check their arguments and
 * return the fail-safe gamma = 1 with a status on bad measurements, or a PG_ERR_CFG_* status for
 * bad parameters. "margin" is the keypoint radius plus the sensor uncertainty: it shrinks every
 * distance (conservative). */
#ifndef PHASEGUARD_PG_LAWS_H
#define PHASEGUARD_PG_LAWS_H

#include <stdint.h>

#include "pg_types.h"

/* Impulse Orb ratio u = x_d'^T p / (|p| d) [1/s], with p = xh - x and surface distance
 * d = |p| - margin; Eq. (7) compares it with 0.5/kappa. Contact (d < PG_MIN_DISTANCE while
 * approaching, or |p| < PG_MIN_DISTANCE while moving) gives PG_ORB_RATIO_MAX; moving away gives
 * u <= 0. Arguments must be finite and within the PG_LIMIT_* magnitudes. */
/*@ requires valid: \valid_read(x + (0 .. 2)) && \valid_read(v + (0 .. 2)) &&
                   \valid_read(xh + (0 .. 2));
    requires ranges: pg_pair_ok(x, xh, v, margin);
    exits never: \false;
    assigns errno;
    ensures not_nan: !\is_NaN(\result);
    ensures capped: \le_double(\result, (double)PG_ORB_RATIO_MAX);
    ensures contact: (\eq_double(pg_l_dist2(xh, x), (double)0.0) &&
                      \lt_double((double)0.0, pg_l_dot3(v, v))) ==>
                     pg_same(\result, (double)PG_ORB_RATIO_MAX);
 */
double pg_orb_ratio(const double x[3], const double v[3], const double xh[3], double margin);

/* The Impulse Orb blend of Eq. (7) in its continuous form (DESIGN.md, decision 1):
 * 0 for u < lo, 1 for u >= hi, 0.5 (1 - cos(pi (u - lo) / (hi - lo))) between, with
 * lo = 0.5/kappa_out and hi = 0.5/kappa_in. kappa_in == kappa_out is a step at hi.
 * Requires 0 < kappa_in <= kappa_out (validated). Result in [0, 1]. */
/*@ requires kappa: pg_kappa_ok(kappa_in, kappa_out);
    exits never: \false;
    assigns errno;
    ensures range: pg_unit(\result);
    ensures inner: \le_double(\div_double((double)0.5, kappa_in), u) ==> pg_is_one(\result);
    ensures outer: \lt_double(u, \div_double((double)0.5, kappa_out)) ==> pg_is_zero(\result);
    ensures nan: \is_NaN(u) ==> pg_is_one(\result);
 */
double pg_orb_blend(double u, double kappa_in, double kappa_out);

/* The shaped orb: the gamma in [0, 1] with gamma = pg_orb_blend((1 - gamma) u), found by
 * PG_ORB_FIXED_POINT_STEPS bisection steps; returns the upper end of the final bracket
 * (conservative). Unique because the left side rises with gamma and the right side does not. */
/*@ requires kappa: pg_kappa_ok(kappa_in, kappa_out);
    exits never: \false;
    assigns errno;
    ensures range: pg_unit(\result);
    ensures at_rest: \lt_double(u, \div_double((double)0.5, kappa_out)) ==> pg_is_zero(\result);
 */
double pg_orb_shaped(double u, double kappa_in, double kappa_out);

/* Impulse Orb gamma of one pair, checked. On PG_OK *gamma is the law's value; on a bad
 * measurement *gamma = 1 and the status is PG_ERR_NONFINITE or PG_ERR_RANGE; on a bad
 * parameter *gamma = 1 and PG_ERR_CFG_KAPPA_IN / _KAPPA_OUT / _ORB_SOURCE. */
/*@ requires valid: gamma == \null || \valid(gamma);
    requires valid_in: (x == \null || \valid_read(x + (0 .. 2))) &&
                       (v == \null || \valid_read(v + (0 .. 2))) &&
                       (xh == \null || \valid_read(xh + (0 .. 2)));
    requires sep: gamma == \null || ((x == \null || \separated(gamma, x + (0 .. 2))) &&
                                      (v == \null || \separated(gamma, v + (0 .. 2))) &&
                                      (xh == \null || \separated(gamma, xh + (0 .. 2))));
    exits never: \false;
    assigns *gamma, errno;
    behavior null_out:
      assumes gamma == \null;
      assigns \nothing;
      ensures status: \result == PG_ERR_NULL;
    behavior null_in:
      assumes gamma != \null && (x == \null || v == \null || xh == \null);
      assigns *gamma;
      ensures failsafe: pg_is_one(*gamma);
      ensures status: \result == PG_ERR_NULL;
    behavior bad_param:
      assumes gamma != \null && x != \null && v != \null && xh != \null;
      assumes !pg_kappa_ok(kappa_in, kappa_out) || !(0 <= (int)source < (int)PG_ORB_SOURCE_COUNT);
      assigns *gamma;
      ensures failsafe: pg_is_one(*gamma);
      ensures status: \result == PG_ERR_CFG_KAPPA_IN || \result == PG_ERR_CFG_KAPPA_OUT ||
                      \result == PG_ERR_CFG_ORB_SOURCE;
    behavior nonfinite:
      assumes gamma != \null && x != \null && v != \null && xh != \null;
      assumes pg_kappa_ok(kappa_in, kappa_out) && 0 <= (int)source < (int)PG_ORB_SOURCE_COUNT;
      assumes !pg_pair_finite(x, xh, v, margin);
      assigns *gamma;
      ensures failsafe: pg_is_one(*gamma);
      ensures status: \result == PG_ERR_NONFINITE;
    behavior out_of_range:
      assumes gamma != \null && x != \null && v != \null && xh != \null;
      assumes pg_kappa_ok(kappa_in, kappa_out) && 0 <= (int)source < (int)PG_ORB_SOURCE_COUNT;
      assumes pg_pair_finite(x, xh, v, margin) && !pg_pair_ok(x, xh, v, margin);
      assigns *gamma;
      ensures failsafe: pg_is_one(*gamma);
      ensures status: \result == PG_ERR_RANGE;
    behavior ok:
      assumes gamma != \null && x != \null && v != \null && xh != \null;
      assumes pg_kappa_ok(kappa_in, kappa_out) && 0 <= (int)source < (int)PG_ORB_SOURCE_COUNT;
      assumes pg_pair_ok(x, xh, v, margin);
      ensures status: \result == PG_OK;
      ensures range: pg_unit(*gamma);
      ensures contact: (source == PG_ORB_NOMINAL &&
                        \old(\eq_double(pg_l_dist2(xh, x), (double)0.0) &&
                             \lt_double((double)0.0, pg_l_dot3(v, v)))) ==> pg_is_one(*gamma);
    complete behaviors;
    disjoint behaviors;
 */
PgStatus pg_orb_pair(const double x[3], const double v[3], const double xh[3], double margin,
                     double kappa_in, double kappa_out, PgOrbSource source, double* gamma);

/* Weighted proximity psi = sum_i alpha_i / d_i [1/m] of Eq. (9)-(10) over n_samples window
 * samples, with d_i = max(|samples_i - xh| - margin, PG_MIN_DISTANCE). */
/*@ requires count: 1 <= n_samples <= PG_MAX_SAMPLES;
    requires valid: \valid_read(samples + (0 .. n_samples - 1)) && \valid_read(xh + (0 .. 2)) &&
                    \valid_read(alpha + (0 .. n_samples - 1));
    requires ranges: pg_samples_ok(samples, n_samples) && pg_pair_ok(xh, \null, \null, margin);
    requires weights: \forall integer i; 0 <= i < n_samples ==>
                        pg_in(alpha[i], (double)0.0, (double)1.0e6);
    exits never: \false;
    assigns errno;
    ensures nonneg: \le_double((double)0.0, \result);
 */
double pg_window_psi(const double samples[][3], uint32_t n_samples, const double xh[3],
                     double margin, const double alpha[]);

/* The Prognosis Window blend of Eq. (13): 1 for psi >= psi_in, 0 for psi < psi_out,
 * 0.5 (1 + cos(pi (psi_in - psi) / (psi_in - psi_out))) between; psi_in == psi_out is a step.
 * Requires 0 < psi_out <= psi_in. Result in [0, 1]. */
/*@ assigns errno;
    exits never: \false;
    ensures range: pg_unit(\result);
    ensures inner: \le_double(psi_in, psi) ==> pg_is_one(\result);
    ensures outer: \le_double(psi_out, psi_in) && \lt_double(psi, psi_out) ==> pg_is_zero(\result);
    ensures nan: \is_NaN(psi) ==> pg_is_one(\result);
 */
double pg_window_blend(double psi, double psi_in, double psi_out);

/* Prognosis Window gamma of one pair, checked (n_samples = n + 1 in [2, PG_MAX_SAMPLES]). */
/*@ requires valid: gamma == \null || \valid(gamma);
    requires valid_in: (xh == \null || \valid_read(xh + (0 .. 2))) &&
      (samples == \null || n_samples < 2 || n_samples > PG_MAX_SAMPLES ||
       \valid_read(samples + (0 .. n_samples - 1))) &&
      (alpha == \null || n_samples < 2 || n_samples > PG_MAX_SAMPLES ||
       \valid_read(alpha + (0 .. n_samples - 1)));
    requires sep: gamma == \null || ((xh == \null || \separated(gamma, xh + (0 .. 2))) &&
      (samples == \null || n_samples > PG_MAX_SAMPLES ||
       \separated(gamma, samples + (0 .. n_samples - 1))) &&
      (alpha == \null || n_samples > PG_MAX_SAMPLES ||
       \separated(gamma, alpha + (0 .. n_samples - 1))));
    exits never: \false;
    assigns *gamma, errno;
    behavior null_out:
      assumes gamma == \null;
      assigns \nothing;
      ensures status: \result == PG_ERR_NULL;
    behavior null_in:
      assumes gamma != \null && (samples == \null || xh == \null || alpha == \null);
      assigns *gamma;
      ensures failsafe: pg_is_one(*gamma);
      ensures status: \result == PG_ERR_NULL;
    behavior bad_param:
      assumes gamma != \null && samples != \null && xh != \null && alpha != \null;
      assumes !pg_window_ok(alpha, n_samples, r_in, r_out);
      assigns *gamma;
      ensures failsafe: pg_is_one(*gamma);
      ensures status: PG_ERR_CFG_WINDOW_N <= \result <= PG_ERR_CFG_R_OUT;
    behavior nonfinite:
      assumes gamma != \null && samples != \null && xh != \null && alpha != \null;
      assumes pg_window_ok(alpha, n_samples, r_in, r_out);
      assumes !pg_pair_finite(xh, \null, \null, margin) || !pg_samples_finite(samples, n_samples);
      assigns *gamma;
      ensures failsafe: pg_is_one(*gamma);
      ensures status: \result == PG_ERR_NONFINITE;
    behavior out_of_range:
      assumes gamma != \null && samples != \null && xh != \null && alpha != \null;
      assumes pg_window_ok(alpha, n_samples, r_in, r_out);
      assumes pg_pair_finite(xh, \null, \null, margin) && pg_samples_finite(samples, n_samples);
      assumes !pg_pair_ok(xh, \null, \null, margin) || !pg_samples_ok(samples, n_samples);
      assigns *gamma;
      ensures failsafe: pg_is_one(*gamma);
      ensures status: \result == PG_ERR_RANGE;
    behavior ok:
      assumes gamma != \null && samples != \null && xh != \null && alpha != \null;
      assumes pg_window_ok(alpha, n_samples, r_in, r_out);
      assumes pg_pair_ok(xh, \null, \null, margin) && pg_samples_ok(samples, n_samples);
      ensures status: \result == PG_OK;
      ensures range: pg_unit(*gamma);
    complete behaviors;
    disjoint behaviors;
 */
PgStatus pg_window_pair(const double samples[][3], uint32_t n_samples, const double xh[3],
                        double margin, const double alpha[], double r_in, double r_out,
                        double* gamma);

/* Fusion of Eq. (14) (PG_FUSION_MEAN) or the maximum over laws with non-zero weight
 * (PG_FUSION_MAX). Gammas must be in [0, 1]; weights in [0, 1e6], not both zero. On a bad
 * argument *gamma = 1 and a status names it. */
/*@ requires valid: gamma == \null || \valid(gamma);
    exits never: \false;
    assigns *gamma;
    behavior null_out:
      assumes gamma == \null;
      assigns \nothing;
      ensures status: \result == PG_ERR_NULL;
    behavior bad_param:
      assumes gamma != \null && !pg_fusion_ok(beta_io, beta_pw, fusion);
      ensures failsafe: pg_is_one(*gamma);
      ensures status: \result == PG_ERR_CFG_BETA || \result == PG_ERR_CFG_BETA_ZERO ||
                      \result == PG_ERR_CFG_FUSION;
    behavior nonfinite:
      assumes gamma != \null && pg_fusion_ok(beta_io, beta_pw, fusion);
      assumes !\is_finite(gamma_io) || !\is_finite(gamma_pw);
      ensures failsafe: pg_is_one(*gamma);
      ensures status: \result == PG_ERR_NONFINITE;
    behavior out_of_range:
      assumes gamma != \null && pg_fusion_ok(beta_io, beta_pw, fusion);
      assumes \is_finite(gamma_io) && \is_finite(gamma_pw);
      assumes !pg_unit(gamma_io) || !pg_unit(gamma_pw);
      ensures failsafe: pg_is_one(*gamma);
      ensures status: \result == PG_ERR_RANGE;
    behavior ok:
      assumes gamma != \null && pg_fusion_ok(beta_io, beta_pw, fusion);
      assumes pg_unit(gamma_io) && pg_unit(gamma_pw);
      ensures status: \result == PG_OK;
      ensures range: pg_unit(*gamma);
      ensures io_removed: pg_is_zero(beta_io) ==> pg_same(*gamma, gamma_pw);
      ensures pw_removed: pg_is_zero(beta_pw) ==> pg_same(*gamma, gamma_io);
      ensures max_io: (fusion == PG_FUSION_MAX && \lt_double((double)0.0, beta_io)) ==>
                      \le_double(gamma_io, *gamma);
      ensures max_pw: (fusion == PG_FUSION_MAX && \lt_double((double)0.0, beta_pw)) ==>
                      \le_double(gamma_pw, *gamma);
    complete behaviors;
    disjoint behaviors;
 */
PgStatus pg_fuse(double gamma_io, double gamma_pw, double beta_io, double beta_pw,
                 PgFusion fusion, double* gamma);

/* ISO/TS 15066 speed and separation monitoring: the largest robot speed [m/s] whose protective
 * separation distance S_p(v) = v_h (T_r + v/a) + v T_r + v^2/(2a) + C + Z_d + Z_r does not exceed
 * the surface distance d (Z_d is already subtracted in d). 0 when d is below the constant part.
 * Uses cfg->ssm_*; human_speed is the approach speed v_h in [m/s]. */
/*@ requires valid: \valid_read(cfg);
    requires cfg_ok: pg_baselines_cfg_ok(cfg);
    requires args: pg_mag(distance, (double)1.0e3) && pg_in(human_speed, (double)0.0, (double)1.0e3);
    exits never: \false;
    assigns errno;
    ensures nonneg: \le_double((double)0.0, \result);
 */
double pg_ssm_speed_limit(const PgConfig* cfg, double distance, double human_speed);

/* SSM gamma of one pair: 1 - min(1, v_allowed / |v|), 0 for a robot at rest. cfg must validate. */
/*@ requires valid: gamma == \null || \valid(gamma);
    requires valid_in: (cfg == \null || \valid_read(cfg)) &&
                       (x == \null || \valid_read(x + (0 .. 2))) &&
                       (v == \null || \valid_read(v + (0 .. 2))) &&
                       (xh == \null || \valid_read(xh + (0 .. 2)));
    requires sep: gamma == \null || ((cfg == \null || \separated(gamma, cfg)) &&
                                      (x == \null || \separated(gamma, x + (0 .. 2))) &&
                                      (v == \null || \separated(gamma, v + (0 .. 2))) &&
                                      (xh == \null || \separated(gamma, xh + (0 .. 2))));
    exits never: \false;
    assigns *gamma, errno;
    behavior null_out:
      assumes gamma == \null;
      assigns \nothing;
      ensures status: \result == PG_ERR_NULL;
    behavior null_in:
      assumes gamma != \null && (cfg == \null || x == \null || v == \null || xh == \null);
      assigns *gamma;
      ensures failsafe: pg_is_one(*gamma);
      ensures status: \result == PG_ERR_NULL;
    behavior bad_param:
      assumes gamma != \null && cfg != \null && x != \null && v != \null && xh != \null;
      assumes !pg_valid_config(cfg);
      ensures failsafe: pg_is_one(*gamma);
      ensures status: \result == PG_ERR_CFG_SSM;
    behavior nonfinite:
      assumes gamma != \null && cfg != \null && x != \null && v != \null && xh != \null;
      assumes pg_valid_config(cfg);
      assumes !pg_pair_finite(x, xh, v, margin) || !\is_finite(human_speed);
      ensures failsafe: pg_is_one(*gamma);
      ensures status: \result == PG_ERR_NONFINITE;
    behavior out_of_range:
      assumes gamma != \null && cfg != \null && x != \null && v != \null && xh != \null;
      assumes pg_valid_config(cfg);
      assumes pg_pair_finite(x, xh, v, margin) && \is_finite(human_speed);
      assumes !pg_pair_ok(x, xh, v, margin) ||
              !pg_in(human_speed, (double)0.0, (double)PG_LIMIT_SPEED);
      ensures failsafe: pg_is_one(*gamma);
      ensures status: \result == PG_ERR_RANGE;
    behavior ok:
      assumes gamma != \null && cfg != \null && x != \null && v != \null && xh != \null;
      assumes pg_valid_config(cfg);
      assumes pg_pair_ok(x, xh, v, margin) && pg_in(human_speed, (double)0.0, (double)PG_LIMIT_SPEED);
      ensures status: \result == PG_OK;
      ensures range: pg_unit(*gamma);
    complete behaviors;
    disjoint behaviors;
 */
PgStatus pg_ssm_pair(const PgConfig* cfg, const double x[3], const double v[3],
                     const double xh[3], double margin, double human_speed, double* gamma);

/* Reduced Speed Zone gamma of one pair: 1 - speed_factor when the surface distance is below
 * radius, else 0. */
/*@ requires valid: gamma == \null || \valid(gamma);
    requires valid_in: (x == \null || \valid_read(x + (0 .. 2))) &&
                       (xh == \null || \valid_read(xh + (0 .. 2)));
    requires sep: gamma == \null || ((x == \null || \separated(gamma, x + (0 .. 2))) &&
                                      (xh == \null || \separated(gamma, xh + (0 .. 2))));
    exits never: \false;
    assigns *gamma, errno;
    behavior null_out:
      assumes gamma == \null;
      assigns \nothing;
      ensures status: \result == PG_ERR_NULL;
    behavior null_in:
      assumes gamma != \null && (x == \null || xh == \null);
      assigns *gamma;
      ensures failsafe: pg_is_one(*gamma);
      ensures status: \result == PG_ERR_NULL;
    behavior bad_param:
      assumes gamma != \null && x != \null && xh != \null;
      assumes !pg_rsz_ok(radius, speed_factor);
      ensures failsafe: pg_is_one(*gamma);
      ensures status: \result == PG_ERR_CFG_RSZ;
    behavior nonfinite:
      assumes gamma != \null && x != \null && xh != \null && pg_rsz_ok(radius, speed_factor);
      assumes !pg_pair_finite(x, xh, \null, margin);
      ensures failsafe: pg_is_one(*gamma);
      ensures status: \result == PG_ERR_NONFINITE;
    behavior out_of_range:
      assumes gamma != \null && x != \null && xh != \null && pg_rsz_ok(radius, speed_factor);
      assumes pg_pair_finite(x, xh, \null, margin) && !pg_pair_ok(x, xh, \null, margin);
      ensures failsafe: pg_is_one(*gamma);
      ensures status: \result == PG_ERR_RANGE;
    behavior ok:
      assumes gamma != \null && x != \null && xh != \null && pg_rsz_ok(radius, speed_factor);
      assumes pg_pair_ok(x, xh, \null, margin);
      ensures status: \result == PG_OK;
      ensures range: pg_unit(*gamma);
    complete behaviors;
    disjoint behaviors;
 */
PgStatus pg_rsz_pair(const double x[3], const double xh[3], double margin, double radius,
                     double speed_factor, double* gamma);

#endif /* PHASEGUARD_PG_LAWS_H */
