/* phaseguard: one control tick over all robot points and keypoints. */
#ifndef PHASEGUARD_PG_STEP_H
#define PHASEGUARD_PG_STEP_H

#include "pg_types.h"

/* Zeroes *in: no robot points, no keypoints, phase at rest at 0. */
/*@ requires valid: in == \null || \valid(in);
    exits never: \false;
    assigns *in;
    behavior null:
      assumes in == \null;
      assigns \nothing;
    behavior cleared:
      assumes in != \null;
      ensures counts: in->n_robot == 0 && in->n_window_points == 0 && in->n_human == 0;
      ensures at_rest: pg_is_zero(in->phase.phi) && pg_is_zero(in->phase.omega) &&
                       pg_is_zero(in->phase.omega_rate);
    complete behaviors;
    disjoint behaviors;
 */
void pg_input_clear(PgInput* in);

/* Evaluates every law over every (robot point, keypoint) pair, fuses them, limits the phase rate
 * and advances the phase. Every field of *out is written on every return. On a bad configuration,
 * input or phase state it writes the fail-safe output (gamma = 1, Omega_star = 0) and returns the
 * status naming the fault with out->faults, out->bad_field and out->bad_index set, braking the
 * phase through the limiter where the configuration and the phase state allow. Reentrant; writes
 * only *out. */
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
      ensures range: pg_unit(out->gamma) && pg_unit(out->gamma_io) && pg_unit(out->gamma_pw) &&
                     pg_unit(out->gamma_ssm) && pg_unit(out->gamma_rsz) &&
                     pg_unit(out->gamma_fused);
      ensures failsafe: \result != PG_OK ==> pg_is_one(out->gamma);
      ensures contact: (cfg->orb_source == PG_ORB_NOMINAL && \old(pg_any_contact(in))) ==>
                       pg_is_one(out->gamma_io);
      ensures omega: pg_in(out->omega_star, (double)0.0, cfg->omega);
      ensures phase: pg_unit(out->phase.phi);
    complete behaviors;
    disjoint behaviors;
 */
PgStatus pg_step(const PgConfig* cfg, const PgInput* in, PgOutput* out);

#endif /* PHASEGUARD_PG_STEP_H */
