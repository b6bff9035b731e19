/* proofs/acsl/pg_logic.h: ACSL logic definitions used by the contracts on the kernel prototypes.
 *
 * Frama-C reads this file before every kernel source (proofs/frama.mk passes it with
 * `-include`); C compilers never see it, and it holds nothing but ACSL comments. Every
 * comparison is on IEEE doubles (\le_double, \lt_double, \eq_double): under the float model
 * (`-wp-model Typed+float`) NaN compares false and +-Inf are values, exactly as in C. */
#ifndef PHASEGUARD_PG_LOGIC_H
#define PHASEGUARD_PG_LOGIC_H

/* errno: the libm functions the kernel calls (sqrt, cos, floor, ceil) may assign it */
#include <errno.h>

/* The libm functions the kernel calls return to their caller: Frama-C's libc gives them no exits
 * clause, so WP would otherwise consider an exit path at every call. These declarations add
 * `exits \false` to the libc contracts (Frama-C merges the contracts of a function's
 * declarations): part of the trusted base (proofs/README.md). */
#include <math.h>
/*@ exits never: \false; */
extern double sqrt(double x);
/*@ exits never: \false; */
extern double cos(double x);
/*@ exits never: \false; */
extern double floor(double x);
/*@ exits never: \false; */
extern double ceil(double x);
/*@ exits never: \false; */
extern double fabs(double x);

/* the types and constants the predicates below talk about (pg_types.h holds no ACSL) */
#include "phaseguard/pg_types.h"

/*@
  // lo <= x <= hi as doubles (false for NaN; with finite bounds, x is finite)
  predicate pg_in(double x, double lo, double hi) = \le_double(lo, x) && \le_double(x, hi);

  // lo < x <= hi as doubles
  predicate pg_in_open(double x, double lo, double hi) = \lt_double(lo, x) && \le_double(x, hi);

  // x and y are the same double up to the sign of zero (NaN is the same as NaN); the contracts
  // use it instead of ==, which ACSL reads as an equality of real numbers
  predicate pg_same(double x, double y) = \eq_double(x, y) || (\is_NaN(x) && \is_NaN(y));
  predicate pg_is_one(double x) = \eq_double(x, (double)1.0);
  predicate pg_is_zero(double x) = \eq_double(x, (double)0.0);

  // a gamma: 0 <= x <= 1 (so never NaN)
  predicate pg_unit(double x) = pg_in(x, (double)0.0, (double)1.0);

  // |x| <= lim for a finite lim >= 0 (false for NaN and +-Inf)
  predicate pg_mag(double x, double lim) = pg_in(x, \neg_double(lim), lim);

  // every component of a 3-vector within a magnitude
  predicate pg_vec_mag(double *v, double lim) =
    pg_mag(v[0], lim) && pg_mag(v[1], lim) && pg_mag(v[2], lim);

  // every component of a 3-vector finite
  predicate pg_vec_finite(double *v) =
    \is_finite(v[0]) && \is_finite(v[1]) && \is_finite(v[2]);

  predicate pg_valid_vec(double *v) = \valid_read(v + (0 .. 2));

  // a double between finite bounds is finite (proved, and used by the provers as a hint)
  lemma pg_in_finite: \forall double x, lo, hi;
    \is_finite(lo) ==> \is_finite(hi) ==> pg_in(x, lo, hi) ==> \is_finite(x);
  lemma pg_in_open_finite: \forall double x, lo, hi;
    \is_finite(lo) ==> \is_finite(hi) ==> pg_in_open(x, lo, hi) ==> \is_finite(x);
  lemma pg_mag_finite: \forall double x, lim;
    \is_finite(lim) ==> pg_mag(x, lim) ==> \is_finite(x);
  // the constant gammas 0 and 1 are in [0, 1] (a hint: the provers do not always evaluate the
  // float comparison of two constants inside a larger goal)
  lemma pg_unit_zero: pg_unit((double)0.0);
  lemma pg_unit_one: pg_unit((double)1.0);
  lemma pg_vec_mag_finite{L}: \forall double *v, double lim;
    \is_finite(lim) ==> pg_vec_mag(v, lim) ==> pg_vec_finite(v);

  // a . b exactly as pg_dot3 evaluates it: ((a0 b0 + a1 b1) + a2 b2), each step rounded
  logic double pg_l_dot3(double *a, double *b) =
    \add_double(\add_double(\mul_double(a[0], b[0]), \mul_double(a[1], b[1])),
                \mul_double(a[2], b[2]));

  // |a - b|^2 exactly as pg_dist2 evaluates it
  logic double pg_l_sq(double d) = \mul_double(d, d);
  logic double pg_l_dist2(double *a, double *b) =
    \add_double(\add_double(pg_l_sq(\sub_double(a[0], b[0])), pg_l_sq(\sub_double(a[1], b[1]))),
                pg_l_sq(\sub_double(a[2], b[2])));
*/

/*@
  // ---- configuration: exactly the ranges pg_config_validate() states --------------------------
  // the orb's thresholds lo = 0.5/kout <= hi = 0.5/kin <= PG_ORB_RATIO_MAX, as computed
  predicate pg_orb_thresholds_ok(double kin, double kout) =
    \le_double(\div_double((double)0.5, kout), \div_double((double)0.5, kin)) &&
    \le_double(\div_double((double)0.5, kin), (double)PG_ORB_RATIO_MAX);

  predicate pg_kappa_ok(double kin, double kout) =
    pg_in(kin, (double)PG_KAPPA_MIN, (double)1.0e3) &&
    pg_in(kout, (double)PG_KAPPA_MIN, (double)1.0e3) && \le_double(kin, kout) &&
    pg_orb_thresholds_ok(kin, kout);

  // some weight alpha_i, i < n, is at least PG_ALPHA_MIN
  predicate pg_alpha_some(double *alpha, integer n) =
    \exists integer i; 0 <= i < n && \le_double((double)PG_ALPHA_MIN, alpha[i]);

  predicate pg_alpha_ok(double *alpha, integer n) =
    (\forall integer i; 0 <= i < n ==> pg_in(alpha[i], (double)0.0, (double)1.0e6)) &&
    pg_alpha_some(alpha, n);

  predicate pg_window_ok(double *alpha, integer n, double r_in, double r_out) =
    2 <= n <= PG_MAX_SAMPLES && pg_alpha_ok(alpha, n) &&
    pg_in(r_in, (double)PG_MIN_DISTANCE, (double)100.0) &&
    pg_in(r_out, (double)PG_MIN_DISTANCE, (double)100.0) && \le_double(r_in, r_out);

  predicate pg_fusion_ok(double bio, double bpw, PgFusion fusion) =
    pg_in(bio, (double)0.0, (double)1.0e6) && pg_in(bpw, (double)0.0, (double)1.0e6) &&
    \lt_double((double)0.0, \add_double(bio, bpw)) && 0 <= (int)fusion < (int)PG_FUSION_COUNT;

  predicate pg_rsz_ok(double radius, double factor) =
    pg_in(radius, (double)0.0, (double)100.0) && pg_in(factor, (double)0.0, (double)1.0);

  predicate pg_laws_cfg_ok(PgConfig *c) =
    pg_kappa_ok(c->kappa_in, c->kappa_out) &&
    0 <= (int)c->orb_source < (int)PG_ORB_SOURCE_COUNT &&
    1 <= c->window_n <= PG_MAX_WINDOW &&
    pg_in(c->window_delta, (double)0.0, (double)1.0) &&
    pg_window_ok(&c->alpha[0], c->window_n + 1, c->r_in_h, c->r_out_h) &&
    pg_fusion_ok(c->beta_io, c->beta_pw, c->fusion) &&
    0 <= (int)c->law < (int)PG_LAW_COUNT && c->ssm_floor <= 1;

  predicate pg_baselines_cfg_ok(PgConfig *c) =
    pg_in(c->ssm_human_speed, (double)0.0, (double)10.0) &&
    pg_in(c->ssm_reaction_time, (double)0.0, (double)10.0) &&
    pg_in(c->ssm_deceleration, (double)1.0e-3, (double)1.0e3) &&
    pg_in(c->ssm_intrusion, (double)0.0, (double)10.0) &&
    pg_in(c->ssm_robot_uncertainty, (double)0.0, (double)10.0) &&
    pg_rsz_ok(c->rsz_radius, c->rsz_speed_factor) &&
    pg_in(c->max_age, (double)0.0, (double)1.0e3) &&
    pg_in(c->sensor_uncertainty, (double)0.0, (double)10.0);

  predicate pg_phase_cfg_ok(PgConfig *c) =
    pg_in(c->omega, (double)0.0, (double)1.0e3) &&
    pg_in(c->dt, (double)1.0e-6, (double)1.0) &&
    pg_in_open(c->phase_acc_max, (double)0.0, (double)1.0e9) &&
    pg_in_open(c->phase_jerk_max, (double)0.0, (double)1.0e9) &&
    0 <= (int)c->phase_mode < (int)PG_PHASE_MODE_COUNT;

  // what pg_config_validate() accepts
  predicate pg_valid_config(PgConfig *c) =
    pg_laws_cfg_ok(c) && pg_baselines_cfg_ok(c) && pg_phase_cfg_ok(c);

  // ---- phase state ------------------------------------------------------------------------------
  // what pg_phase_check() accepts for a valid configuration
  predicate pg_phase_ok(PgConfig *c, PgPhase *s) =
    pg_in(s->phi, (double)0.0, (double)1.0) && pg_in(s->omega, (double)0.0, c->omega) &&
    pg_mag(s->omega_rate, c->phase_acc_max);

  // ---- arguments of the single-pair laws (as pg_check_pair_args sees them) ---------------------
  predicate pg_pair_finite(double *a, double *b, double *c, double margin) =
    pg_vec_finite(a) && (b != \null ==> pg_vec_finite(b)) && (c != \null ==> pg_vec_finite(c)) &&
    \is_finite(margin);

  predicate pg_pair_ok(double *a, double *b, double *c, double margin) =
    pg_vec_mag(a, (double)PG_LIMIT_POSITION) &&
    (b != \null ==> pg_vec_mag(b, (double)PG_LIMIT_POSITION)) &&
    (c != \null ==> pg_vec_mag(c, (double)PG_LIMIT_SPEED)) &&
    pg_in(margin, (double)0.0, (double)PG_LIMIT_MARGIN);

  lemma pg_pair_ok_finite{L}: \forall double *a, *b, *c, double margin;
    pg_pair_ok(a, b, c, margin) ==> pg_pair_finite(a, b, c, margin);

  // window samples 0 .. n-1 within the position limit / finite
  predicate pg_samples_ok(double (*s)[3], integer n) =
    \forall integer i; 0 <= i < n ==> pg_vec_mag(&s[i][0], (double)PG_LIMIT_POSITION);
  predicate pg_samples_finite(double (*s)[3], integer n) =
    \forall integer i; 0 <= i < n ==> pg_vec_finite(&s[i][0]);

  // ---- input: what pg_input_check() accepts for a valid configuration -------------------------
  // counts within capacity and fitting the configured laws
  predicate pg_counts_ok(PgConfig *c, PgInput *in) =
    1 <= in->n_robot <= PG_MAX_ROBOT_POINTS && in->n_human <= PG_MAX_KEYPOINTS &&
    in->n_window_points <= in->n_robot &&
    ((c->law == PG_LAW_FUSED && \lt_double((double)0.0, c->beta_pw)) ==> 1 <= in->n_window_points);

  // robot point r: position and intended velocity within their limits
  predicate pg_robot_ok(PgInput *in, integer r) =
    pg_vec_mag(&in->robot_pos[r][0], (double)PG_LIMIT_POSITION) &&
    pg_vec_mag(&in->robot_vel[r][0], (double)PG_LIMIT_SPEED);

  // the window samples 0 .. n - 1 of robot point r (the count is an argument, not read from
  // the configuration, so that a write elsewhere leaves the predicate's memory untouched)
  predicate pg_window_row_ok(PgInput *in, integer r, integer n) =
    pg_samples_ok(&in->window[r][0], n);

  // keypoint h: position, radius, age (not stale) and, where measured, velocity
  // keypoint h on robot point r (|xh - x|^2 computed as 0) while the robot point moves
  // (v.v > 0): the contact of pg_orb_ratio's contract, for a pair of a tick's input
  predicate pg_contact(PgInput *in, integer r, integer h) =
    \eq_double(pg_l_dist2(&in->human_pos[h][0], &in->robot_pos[r][0]), (double)0.0) &&
    \lt_double((double)0.0, pg_l_dot3(&in->robot_vel[r][0], &in->robot_vel[r][0]));

  // some pair of the input in contact
  predicate pg_any_contact(PgInput *in) =
    \exists integer r, h; 0 <= r < in->n_robot && 0 <= h < in->n_human && pg_contact(in, r, h);

  predicate pg_keypoint_ok(PgConfig *c, PgInput *in, integer h) =
    pg_vec_mag(&in->human_pos[h][0], (double)PG_LIMIT_POSITION) &&
    pg_in(in->human_radius[h], (double)0.0, (double)PG_LIMIT_RADIUS) &&
    pg_in(in->human_age[h], (double)0.0, (double)PG_LIMIT_AGE) &&
    !\lt_double(c->max_age, in->human_age[h]) &&
    in->human_has_vel[h] <= 1 &&
    (in->human_has_vel[h] == 1 ==> pg_vec_mag(&in->human_vel[h][0], (double)PG_LIMIT_SPEED));

  predicate pg_robots_ok(PgInput *in, integer n) =
    \forall integer r; 0 <= r < n ==> pg_robot_ok(in, r);
  predicate pg_windows_ok(PgInput *in, integer rows, integer n) =
    \forall integer r; 0 <= r < rows ==> pg_window_row_ok(in, r, n);
  predicate pg_keypoints_ok(PgConfig *c, PgInput *in, integer n) =
    \forall integer h; 0 <= h < n ==> pg_keypoint_ok(c, in, h);

  predicate pg_input_ok(PgConfig *c, PgInput *in) =
    pg_counts_ok(c, in) && pg_robots_ok(in, in->n_robot) &&
    pg_windows_ok(in, in->n_window_points, c->window_n + 1) && pg_keypoints_ok(c, in, in->n_human);

  // a measurement status
  predicate pg_meas_status(integer st) =
    st == PG_OK || st == PG_ERR_NONFINITE || st == PG_ERR_RANGE;
*/

#endif /* PHASEGUARD_PG_LOGIC_H */
