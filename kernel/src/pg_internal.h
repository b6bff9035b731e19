/* phaseguard internal: parameter checks shared by pg_config_validate() and the single-pair laws,
 * so that each range is stated once (pg_config.c). Not installed. */
#ifndef PHASEGUARD_PG_INTERNAL_H
#define PHASEGUARD_PG_INTERNAL_H

#include <stdint.h>

#include "phaseguard/pg_types.h"

/* PG_OK, PG_ERR_CFG_KAPPA_IN or PG_ERR_CFG_KAPPA_OUT. */
/*@ assigns \nothing;
    exits never: \false;
    ensures codes: \result == PG_OK || \result == PG_ERR_CFG_KAPPA_IN ||
                   \result == PG_ERR_CFG_KAPPA_OUT;
    ensures ok: \result == PG_OK <==> pg_kappa_ok(kappa_in, kappa_out);
 */
PgStatus pg_check_kappa(double kappa_in, double kappa_out);

/* PG_OK, PG_ERR_CFG_ALPHA, PG_ERR_CFG_R_IN or PG_ERR_CFG_R_OUT for n_samples weights. */
/*@ requires valid: 2 <= n_samples <= PG_MAX_SAMPLES ==> \valid_read(alpha + (0 .. n_samples - 1));
    exits never: \false;
    assigns \nothing;
    ensures codes: \result == PG_OK || \result == PG_ERR_CFG_WINDOW_N ||
                   \result == PG_ERR_CFG_ALPHA || \result == PG_ERR_CFG_R_IN ||
                   \result == PG_ERR_CFG_R_OUT;
    ensures ok: \result == PG_OK <==> pg_window_ok(alpha, n_samples, r_in, r_out);
 */
PgStatus pg_check_window(const double alpha[], uint32_t n_samples, double r_in, double r_out);

/* PG_OK, PG_ERR_CFG_BETA, PG_ERR_CFG_BETA_ZERO or PG_ERR_CFG_FUSION. */
/*@ assigns \nothing;
    exits never: \false;
    ensures codes: \result == PG_OK || \result == PG_ERR_CFG_BETA ||
                   \result == PG_ERR_CFG_BETA_ZERO || \result == PG_ERR_CFG_FUSION;
    ensures ok: \result == PG_OK <==> pg_fusion_ok(beta_io, beta_pw, fusion);
 */
PgStatus pg_check_fusion(double beta_io, double beta_pw, PgFusion fusion);

/* pg_fuse's value for checked arguments (pg_fuse.c), without the checks: pg_step calls it after
 * pg_config_validate and the laws, which give what it requires. */
/*@ requires args: pg_fusion_ok(beta_io, beta_pw, fusion) && pg_unit(gamma_io) && pg_unit(gamma_pw);
    exits never: \false;
    assigns \nothing;
    ensures range: pg_unit(\result);
    ensures io_removed: pg_is_zero(beta_io) ==> pg_same(\result, gamma_pw);
    ensures pw_removed: pg_is_zero(beta_pw) ==> pg_same(\result, gamma_io);
    ensures max_io: (fusion == PG_FUSION_MAX && \lt_double((double)0.0, beta_io)) ==>
                    \le_double(gamma_io, \result);
    ensures max_pw: (fusion == PG_FUSION_MAX && \lt_double((double)0.0, beta_pw)) ==>
                    \le_double(gamma_pw, \result);
 */
double pg_fuse_checked(double gamma_io, double gamma_pw, double beta_io, double beta_pw,
                       PgFusion fusion);

/* PG_OK or PG_ERR_CFG_RSZ. */
/*@ assigns \nothing;
    exits never: \false;
    ensures codes: \result == PG_OK || \result == PG_ERR_CFG_RSZ;
    ensures ok: \result == PG_OK <==> pg_rsz_ok(radius, speed_factor);
 */
PgStatus pg_check_rsz(double radius, double speed_factor);

/* The phase parameters of *cfg (omega, dt, limiter bounds, phase mode): PG_OK, PG_ERR_CFG_OMEGA,
 * PG_ERR_CFG_DT, PG_ERR_CFG_LIMITER or PG_ERR_CFG_PHASE_MODE. */
/*@ requires valid: \valid_read(cfg);
    exits never: \false;
    assigns \nothing;
    ensures codes: \result == PG_OK || \result == PG_ERR_CFG_OMEGA || \result == PG_ERR_CFG_DT ||
                   \result == PG_ERR_CFG_LIMITER || \result == PG_ERR_CFG_PHASE_MODE;
    ensures ok: \result == PG_OK <==> pg_phase_cfg_ok(cfg);
 */
PgStatus pg_check_phase_config(const PgConfig* cfg);

/* Measurement checks (pg_check.c): PG_OK, PG_ERR_NONFINITE or PG_ERR_RANGE. */
/*@ requires bounds: \is_finite(lo) && \is_finite(hi);
    exits never: \false;
    assigns \nothing;
    ensures codes: pg_meas_status(\result);
    ensures nonfinite: \result == PG_ERR_NONFINITE <==> !\is_finite(x);
    ensures ok: \result == PG_OK <==> pg_in(x, lo, hi);
 */
PgStatus pg_check_scalar(double x, double lo, double hi);

/*@ requires valid: \valid_read(x + (0 .. 2));
    requires limit_ok: \is_finite(limit) && \le_double((double)0.0, limit);
    exits never: \false;
    assigns \nothing;
    ensures codes: pg_meas_status(\result);
    ensures nonfinite: \result == PG_ERR_NONFINITE <==> !pg_vec_finite(x);
    ensures ok: \result == PG_OK <==> pg_vec_mag(x, limit);
 */
PgStatus pg_check_vec(const double x[3], double limit);

/* Checks the arguments of a single-pair law: a and b positions, c a velocity (b, c may be NULL),
 * margin in [0, PG_LIMIT_MARGIN]. Non-finite wins over range. */
/*@ requires valid_a: \valid_read(a + (0 .. 2));
    requires valid_b: b == \null || \valid_read(b + (0 .. 2));
    requires valid_c: c == \null || \valid_read(c + (0 .. 2));
    exits never: \false;
    assigns \nothing;
    ensures codes: pg_meas_status(\result);
    ensures nonfinite: \result == PG_ERR_NONFINITE <==>
      (!pg_vec_finite(a) || (b != \null && !pg_vec_finite(b)) ||
       (c != \null && !pg_vec_finite(c)) || !\is_finite(margin));
    ensures ok: \result == PG_OK <==>
      (pg_vec_mag(a, (double)PG_LIMIT_POSITION) &&
       (b != \null ==> pg_vec_mag(b, (double)PG_LIMIT_POSITION)) &&
       (c != \null ==> pg_vec_mag(c, (double)PG_LIMIT_SPEED)) &&
       pg_in(margin, (double)0.0, (double)PG_LIMIT_MARGIN));
 */
PgStatus pg_check_pair_args(const double a[3], const double b[3], const double c[3],
                            double margin);

/* The more severe of two measurement statuses (PG_ERR_NONFINITE over PG_ERR_RANGE over PG_OK). */
/*@ assigns \nothing;
    exits never: \false;
    ensures nonfinite: (a == PG_ERR_NONFINITE || b == PG_ERR_NONFINITE) ==>
                       \result == PG_ERR_NONFINITE;
    ensures first_ok: (a != PG_ERR_NONFINITE && b != PG_ERR_NONFINITE && a == PG_OK) ==>
                      \result == b;
    ensures first_bad: (a != PG_ERR_NONFINITE && b != PG_ERR_NONFINITE && a != PG_OK) ==>
                       \result == a;
 */
PgStatus pg_status_worse(PgStatus a, PgStatus b);

/* Records a fault in *out: sets the fault bit, and the status, field and index if it is the
 * first fault. */
/*@ requires valid: \valid(out);
    requires bad: status != PG_OK;
    exits never: \false;
    assigns out->faults, out->status, out->bad_field, out->bad_index;
    ensures first: \old(out->status) == PG_OK ==> out->status == status;
    ensures kept: \old(out->status) != PG_OK ==> out->status == \old(out->status);
 */
void pg_fault_record(PgOutput* out, uint32_t field, int32_t index, PgStatus status);

/* The pair of a law no pair decided: no robot point, no keypoint (pg_step_checks.c). */
extern const PgPair pg_pair_none;

/* pg_phase_advance for a configuration and state already checked (pg_step): the next state. */
/*@ requires valid: \valid_read(cfg) && \valid_read(state);
    requires checked: pg_phase_cfg_ok(cfg) && pg_phase_ok(cfg, state);
    exits never: \false;
    assigns errno;
    ensures phi: pg_unit(\result.phi);
    ensures omega: pg_in(\result.omega, (double)0.0, cfg->omega);
    ensures rate: \is_finite(\result.omega_rate);
 */
PgPhase pg_phase_advance_valid(const PgConfig* cfg, const PgPhase* state, double omega_target);

/* 1 when the counts and every measurement of *in pass pg_input_check for cfg (valid): the same
 * checks, judged without naming a fault and without writing anything. */
/*@ requires valid: \valid_read(cfg) && \valid_read(in);
    requires window: 1 <= cfg->window_n <= PG_MAX_WINDOW;
    exits never: \false;
    assigns \nothing;
    ensures flag: \result == 0 || \result == 1;
    ensures good: \result == 1 ==> pg_input_ok(cfg, in);
 */
int pg_input_good(const PgConfig* cfg, const PgInput* in);

/* Checks counts and every measurement of *in against cfg (valid); records faults in *out. */
/*@ requires valid: \valid_read(cfg) && \valid_read(in) && \valid(out);
    requires sep: \separated(out, cfg) && \separated(out, in);
    requires window: 1 <= cfg->window_n <= PG_MAX_WINDOW;
    requires clean: out->status == PG_OK;
    exits never: \false;
    assigns out->faults, out->status, out->bad_field, out->bad_index;
    ensures codes: out->status == PG_OK || out->status == PG_ERR_COUNT ||
                   pg_meas_status(out->status) || out->status == PG_ERR_STALE;
    ensures ok: out->status == PG_OK ==> pg_input_ok(cfg, in);
 */
void pg_input_check(const PgConfig* cfg, const PgInput* in, PgOutput* out);

/* 1 when pg_step's laws may run: cfg and in not NULL, the configuration valid, the phase state
 * and every measurement within range (pg_step_checks.c). Writes nothing. */
/*@ requires valid_in: (cfg == \null || \valid_read(cfg)) && (in == \null || \valid_read(in));
    exits never: \false;
    assigns \nothing;
    ensures flag: \result == 0 || \result == 1;
    ensures ready: \result == 1 ==> (cfg != \null && in != \null && pg_valid_config(cfg) &&
                                     pg_phase_ok(cfg, &in->phase) && pg_input_ok(cfg, in));
 */
int pg_step_ready(const PgConfig* cfg, const PgInput* in);

/* pg_step's fault path (pg_step_checks.c): judges the configuration and the phase state, writes
 * the fail-safe output, then names the first fault of the NULL pointers, the configuration, the
 * phase state and the input, in that order (docs/semantics.md section 6). The fault's status,
 * with *out complete (the fail-safe output and, where the limiter can run, the braking phase);
 * PG_OK, with the fail-safe output, if it finds none. */
/*@ requires valid: out == \null || \valid(out);
    requires valid_in: (cfg == \null || \valid_read(cfg)) && (in == \null || \valid_read(in));
    requires sep: out == \null || ((cfg == \null || \separated(out, cfg)) &&
                                    (in == \null || \separated(out, in)));
    exits never: \false;
    assigns *out, errno;
    behavior null_out:
      assumes out == \null;
      assigns \nothing;
      ensures status: \result == PG_ERR_NULL;
    behavior null_in:
      assumes out != \null && (cfg == \null || in == \null);
      ensures status: \result == PG_ERR_NULL && out->status == PG_ERR_NULL;
      ensures failsafe: pg_is_one(out->gamma) && pg_is_zero(out->omega_star);
    behavior bad_config:
      assumes out != \null && cfg != \null && in != \null && !pg_valid_config(cfg);
      ensures status: \result == out->status &&
                      PG_ERR_CFG_KAPPA_IN <= \result <= PG_ERR_CFG_PHASE_MODE;
      ensures failsafe: pg_is_one(out->gamma) && pg_is_zero(out->omega_star);
    behavior bad_phase:
      assumes out != \null && cfg != \null && in != \null && pg_valid_config(cfg);
      assumes !pg_phase_ok(cfg, &in->phase);
      ensures status: \result == PG_ERR_PHASE_STATE && out->status == PG_ERR_PHASE_STATE;
      ensures failsafe: pg_is_one(out->gamma) && pg_is_zero(out->omega_star);
    behavior checked:
      assumes out != \null && cfg != \null && in != \null && pg_valid_config(cfg);
      assumes pg_phase_ok(cfg, &in->phase);
      ensures status: \result == out->status;
      ensures failsafe: pg_is_one(out->gamma) && pg_is_one(out->gamma_io) &&
                        pg_is_one(out->gamma_pw) && pg_is_one(out->gamma_ssm) &&
                        pg_is_one(out->gamma_rsz) && pg_is_one(out->gamma_fused);
      ensures input: \result == PG_OK ==> pg_input_ok(cfg, in);
      ensures braked: pg_in(out->omega_star, (double)0.0, cfg->omega) && pg_unit(out->phase.phi);
    complete behaviors;
    disjoint behaviors;
 */
PgStatus pg_step_checks(const PgConfig* cfg, const PgInput* in, PgOutput* out);

/* pg_step after the laws (out->gamma set, everything checked): the status of a tick without a
 * fault, the target rate, the limited phase advance and Omega*. */
/*@ requires valid: \valid_read(cfg) && \valid_read(in) && \valid(out);
    requires sep: \separated(out, cfg) && \separated(out, in);
    requires checked: pg_phase_cfg_ok(cfg) && pg_phase_ok(cfg, &in->phase);
    exits never: \false;
    assigns out->status, out->faults, out->bad_field, out->bad_index, out->omega_target,
            out->phase, out->omega_star, errno;
    ensures status: out->status == PG_OK;
    ensures omega: pg_in(out->omega_star, (double)0.0, cfg->omega);
    ensures phase: pg_unit(out->phase.phi);
 */
void pg_step_advance(const PgConfig* cfg, const PgInput* in, PgOutput* out);

#endif /* PHASEGUARD_PG_INTERNAL_H */
