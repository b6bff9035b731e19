/* phaseguard: phase progress, Eq. (1)-(2), with a phase-rate limiter (DESIGN.md, decision 7). */
#ifndef PHASEGUARD_PG_PHASE_H
#define PHASEGUARD_PG_PHASE_H

#include "pg_types.h"

/* Returns a phase state at phase phi [0, 1] moving at rate omega [1/s] with zero rate change.
 * Out-of-range arguments are clamped; non-finite ones give 0. */
/*@ assigns \nothing;
    exits never: \false;
    ensures phi: pg_unit(\result.phi);
    ensures omega: pg_in(\result.omega, (double)0.0, (double)PG_LIMIT_PHASE_RATE);
    ensures at_rest: pg_is_zero(\result.omega_rate);
    ensures kept: pg_unit(phi) ==> pg_same(\result.phi, phi);
    ensures zero: pg_is_zero(omega) ==> pg_is_zero(\result.omega);
 */
PgPhase pg_phase_make(double phi, double omega);

/* Checks a phase state: finite, phi in [0, 1], omega in [0, cfg->omega], |omega_rate| within
 * cfg->phase_acc_max. Returns PG_OK or PG_ERR_PHASE_STATE. cfg must validate. */
/*@ requires valid: (cfg == \null || \valid_read(cfg)) && (state == \null || \valid_read(state));
    exits never: \false;
    assigns \nothing;
    behavior null:
      assumes cfg == \null || state == \null;
      ensures status: \result == PG_ERR_NULL;
    behavior checked:
      assumes cfg != \null && state != \null;
      ensures codes: \result == PG_OK || \result == PG_ERR_PHASE_STATE;
      ensures ok: \result == PG_OK <==> pg_phase_ok(cfg, state);
    complete behaviors;
    disjoint behaviors;
 */
PgStatus pg_phase_check(const PgConfig* cfg, const PgPhase* state);

/* Moves the phase rate toward omega_target (clamped to [0, cfg->omega]) with
 * |dOmega_star/dt| <= phase_acc_max and |d^2 Omega_star/dt^2| <= phase_jerk_max, then integrates
 * phi += Omega_star dt with clamping at 1 or wrapping (cfg->phase_mode). On a bad argument the next
 * state is at rest at the old phase (or 0) and a status names the fault: PG_ERR_NULL, the
 * PG_ERR_CFG_* of a bad phase parameter (omega, dt, limiter bounds, phase mode), or
 * PG_ERR_PHASE_STATE. */
/*@ requires valid: next == \null || \valid(next);
    requires valid_in: (cfg == \null || \valid_read(cfg)) && (state == \null || \valid_read(state));
    requires sep: next == \null || ((cfg == \null || \separated(next, cfg)) &&
                                     (state == \null || \separated(next, state)));
    exits never: \false;
    assigns *next, errno;
    behavior null_out:
      assumes next == \null;
      assigns \nothing;
      ensures status: \result == PG_ERR_NULL;
    behavior null_in:
      assumes next != \null && (cfg == \null || state == \null);
      assigns *next;
      ensures status: \result == PG_ERR_NULL;
      ensures at_rest: pg_is_zero(next->phi) && pg_is_zero(next->omega) && pg_is_zero(next->omega_rate);
    behavior bad:
      assumes next != \null && cfg != \null && state != \null;
      assumes !pg_phase_cfg_ok(cfg) || !pg_phase_ok(cfg, state);
      ensures status: \result == PG_ERR_PHASE_STATE ||
                      (PG_ERR_CFG_OMEGA <= \result <= PG_ERR_CFG_PHASE_MODE);
      ensures at_rest: pg_unit(next->phi) && pg_is_zero(next->omega) && pg_is_zero(next->omega_rate);
    behavior ok:
      assumes next != \null && cfg != \null && state != \null;
      assumes pg_phase_cfg_ok(cfg) && pg_phase_ok(cfg, state);
      ensures status: \result == PG_OK;
      ensures phi: pg_unit(next->phi);
      ensures omega: pg_in(next->omega, (double)0.0, cfg->omega);
      ensures rate: \is_finite(next->omega_rate);
    complete behaviors;
    disjoint behaviors;
 */
PgStatus pg_phase_advance(const PgConfig* cfg, const PgPhase* state, double omega_target,
                          PgPhase* next);

#endif /* PHASEGUARD_PG_PHASE_H */
