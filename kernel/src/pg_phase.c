/* phaseguard: phase progress, Eq. (1)-(2), and the jerk-limited phase-rate limiter. */
#include "phaseguard/pg_phase.h"

#include <stddef.h>

#include "pg_internal.h"
#include "pg_math.h"

PgPhase pg_phase_make(double phi, double omega)
{
    PgPhase s;
    s.phi = (pg_is_finite(phi) != 0) ? pg_clamp(phi, 0.0, 1.0) : 0.0;
    s.omega = (pg_is_finite(omega) != 0) ? pg_clamp(omega, 0.0, PG_LIMIT_PHASE_RATE) : 0.0;
    s.omega_rate = 0.0;
    return s;
}

PgStatus pg_phase_check(const PgConfig* cfg, const PgPhase* state)
{
    PgStatus st = PG_OK;
    if ((cfg == NULL) || (state == NULL)) {
        st = PG_ERR_NULL;
    } else if ((!(state->phi >= 0.0)) || (!(state->phi <= 1.0)) ||
               (!(state->omega >= 0.0)) || (!(state->omega <= cfg->omega)) ||
               (!(state->omega_rate >= -cfg->phase_acc_max)) ||
               (!(state->omega_rate <= cfg->phase_acc_max))) {
        st = PG_ERR_PHASE_STATE;
    } else {
        st = PG_OK;
    }
    return st;
}

/* The magnitude s (q / k + (k - 1) / 2) of approach_rate below, for error != 0 and
 * scale = s dt > 0. It is >= 0 (q >= 0, k >= 1, s > 0) and finite; approach_rate caps it with
 * acc_max. A function of its own so that the proof of approach_rate's bound sees only its result,
 * not the square root, ceiling and divisions. */
/*@ assigns errno;
    exits never: \false;
 */
static double approach_formula(double error, double scale, double step)
{
    /* q is capped at 1e300 so that 1 + 8q stays finite: with |e| <= 1e3 the cap only acts for
     * j dt^2 < 1e-297, where |e| / (j dt^2) used to overflow to +Inf and the formula below gave
     * NaN (Inf / Inf); the cap changes no other result */
    const double q = pg_min(fabs(error) / scale, 1.0e300);
    const double k = pg_max(ceil(0.5 * (sqrt(1.0 + (8.0 * q)) - 1.0)), 1.0);
    return step * ((q / k) + (0.5 * (k - 1.0)));
}

/* The largest rate (toward the target) from which the rate can still fall to zero in steps of
 * s = j dt and land exactly on the target. With q = |e| / (s dt) and k the fewest steps with
 * k (k + 1) / 2 >= q, the rates r, r - s, ..., r - (k - 1) s cover |e| for
 * r = s (q / k + (k - 1) / 2); after one step the same formula gives r - s, so following it needs
 * exactly one jerk step per tick. Capped by the acceleration bound. */
/*@ requires params: pg_in_open(acc_max, (double)0.0, (double)1.0e9) &&
                     pg_in_open(jerk_max, (double)0.0, (double)1.0e9) &&
                     pg_in(dt, (double)1.0e-6, (double)1.0);
    requires error: pg_mag(error, (double)2.0e3);
    exits never: \false;
    assigns errno;
    ensures bounded: pg_mag(\result, acc_max) || \is_NaN(\result);
 */
static double approach_rate(double error, double acc_max, double jerk_max, double dt)
{
    const double step = jerk_max * dt;
    const double scale = step * dt;
    double magnitude = acc_max;
    /* j dt^2 can underflow to 0 for a tiny (valid) jerk bound: then the rate can hardly change
     * and the bound is the answer; otherwise the formula above */
    if (scale > 0.0) {
        if ((error < 0.0) || (error > 0.0)) {
            /* the formula is >= 0 and finite: pg_clamp(., 0, acc_max) gives what
             * pg_min(acc_max, .) gives, and states the range for the provers */
            magnitude = pg_clamp(approach_formula(error, scale, step), 0.0, acc_max);
        } else {
            /* on target the formula gives 0 (q = 0, k = 1): its square root is skipped */
            magnitude = 0.0;
        }
    }
    return (error >= 0.0) ? magnitude : -magnitude;
}

/* The largest change of the rate in one tick, j dt: finite and >= 0 for a checked configuration.
 * A function of its own (inlined by the compiler, the same operation) so that its proof sees
 * only its arguments. */
/*@ requires jerk: pg_in_open(jerk, (double)0.0, (double)1.0e9);
    requires dt: pg_in(dt, (double)1.0e-6, (double)1.0);
    exits never: \false;
    assigns \nothing;
    ensures range: pg_in(\result, (double)0.0, (double)1.0e9);
 */
static double jerk_per_tick(double jerk, double dt)
{
    return jerk * dt;
}

/* Omega_star + rate dt: finite for the ranges of a checked state and configuration. A function of
 * its own (inlined by the compiler, the same operations) so that its proof sees only them. */
/*@ requires omega: pg_in(omega, (double)0.0, (double)1.0e3);
    requires rate: pg_mag(rate, (double)1.0e9);
    requires dt: pg_in(dt, (double)1.0e-6, (double)1.0);
    exits never: \false;
    assigns \nothing;
    ensures finite: \is_finite(\result);
 */
static double integrate_rate(double omega, double rate, double dt)
{
    return omega + (rate * dt);
}

/* The rate actually used when Omega_star was clamped: (omega - omega_old) / dt, finite for
 * rates in [0, 1e3] and dt >= 1e-6 (proved with a longer prover time, proofs/frama.mk). */
/*@ requires omega: pg_in(omega, (double)0.0, (double)1.0e3);
    requires old: pg_in(omega_old, (double)0.0, (double)1.0e3);
    requires dt: pg_in(dt, (double)1.0e-6, (double)1.0);
    exits never: \false;
    assigns \nothing;
    ensures finite: \is_finite(\result);
 */
static double rate_used(double omega, double omega_old, double dt)
{
    return (omega - omega_old) / dt;
}

PgPhase pg_phase_advance_valid(const PgConfig* cfg, const PgPhase* state, double omega_target)
{
    PgPhase next;
    double target;
    double error;
    double rate;
    double omega;
    double phi;
    double jerk_step;
    /* for the provers: the ranges of the precondition the steps below need, stated at the start
     * (where the context is small) */
    /*@ assert cfg_ranges: pg_in(cfg->omega, (double)0.0, (double)1.0e3) &&
          pg_in(cfg->dt, (double)1.0e-6, (double)1.0) &&
          pg_in_open(cfg->phase_acc_max, (double)0.0, (double)1.0e9) &&
          pg_in_open(cfg->phase_jerk_max, (double)0.0, (double)1.0e9); */
    /*@ assert state_ranges: pg_in(state->omega, (double)0.0, cfg->omega) &&
          pg_in(state->omega, (double)0.0, (double)1.0e3) &&
          pg_mag(state->omega_rate, cfg->phase_acc_max); */
    /* a bad target brakes */
    target = (pg_is_finite(omega_target) != 0) ? pg_clamp(omega_target, 0.0, cfg->omega) : 0.0;
    error = target - state->omega;
    jerk_step = jerk_per_tick(cfg->phase_jerk_max, cfg->dt);
    /* jerk-limited move of the rate toward the approach rate, within the acceleration bound */
    rate = approach_rate(error, cfg->phase_acc_max, cfg->phase_jerk_max, cfg->dt);
    rate = state->omega_rate + pg_clamp(rate - state->omega_rate, -jerk_step, jerk_step);
    rate = pg_clamp(rate, -cfg->phase_acc_max, cfg->phase_acc_max);
    omega = integrate_rate(state->omega, rate, cfg->dt);
    /* Omega_star never leaves [0, Omega]; at a bound the rate actually used is kept, so the next
     * tick takes it to zero within one jerk step */
    if ((omega < 0.0) || (omega > cfg->omega)) {
        omega = pg_clamp(omega, 0.0, cfg->omega);
        rate = rate_used(omega, state->omega, cfg->dt);
    } else {
        /* within [0, Omega] already (and finite: integrate_rate) */
        /*@ assert kept: pg_in(omega, (double)0.0, cfg->omega); */
    }
    /* for the provers: the postconditions on omega and the rate, before the phase part */
    /*@ assert omega_range: pg_in(omega, (double)0.0, cfg->omega); */
    /*@ assert rate_finite: \is_finite(rate); */
    /* integrate the phase: clamp at the end, or wrap for cyclic tasks */
    phi = state->phi + (omega * cfg->dt);
    if (cfg->phase_mode == PG_PHASE_WRAP) {
        phi = (phi >= 1.0) ? (phi - floor(phi)) : phi;
    } else {
        phi = pg_min(phi, 1.0);
    }
    next.phi = pg_clamp(phi, 0.0, 1.0);
    next.omega = omega;
    next.omega_rate = rate;
    return next;
}

PgStatus pg_phase_advance(const PgConfig* cfg, const PgPhase* state, double omega_target,
                          PgPhase* next)
{
    PgStatus st = PG_OK;
    if (next == NULL) {
        return PG_ERR_NULL;
    }
    /* *next is written once per path, after the checks: they then read the state and the
     * configuration as the caller passed them (next is separated from both), which is what the
     * contract's behaviours talk about */
    if ((cfg == NULL) || (state == NULL)) {
        *next = pg_phase_make(0.0, 0.0);
        return PG_ERR_NULL;
    }
    /* the limiter divides by dt and jerk_max: its parameters first */
    st = pg_check_phase_config(cfg);
    if (st == PG_OK) {
        st = pg_phase_check(cfg, state);
    }
    if (st != PG_OK) {
        /* bad parameter or state: at rest where it was, if that is a phase at all */
        *next = pg_phase_make(state->phi, 0.0);
        return st;
    }
    *next = pg_phase_advance_valid(cfg, state, omega_target);
    return PG_OK;
}
