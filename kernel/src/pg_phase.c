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

/* The largest rate (toward the target) from which the rate can still fall to zero in steps of
 * s = j dt and land exactly on the target. With q = |e| / (s dt) and k the fewest steps with
 * k (k + 1) / 2 >= q, the rates r, r - s, ..., r - (k - 1) s cover |e| for
 * r = s (q / k + (k - 1) / 2); after one step the same formula gives r - s, so following it needs
 * exactly one jerk step per tick. Capped by the acceleration bound. */
/*@ requires params: pg_in_open(acc_max, (double)0.0, (double)1.0e9) &&
                     pg_in_open(jerk_max, (double)0.0, (double)1.0e9) &&
                     pg_in(dt, (double)1.0e-6, (double)1.0);
    requires error: pg_mag(error, (double)2.0e3);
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
            /* q is capped at 1e300 so that 1 + 8q stays finite: with |e| <= 1e3 the cap only
             * acts for j dt^2 < 1e-297, where |e| / (j dt^2) used to overflow to +Inf and the
             * formula below gave NaN (Inf / Inf); the cap changes no other result */
            const double q = pg_min(fabs(error) / scale, 1.0e300);
            const double k = pg_max(ceil(0.5 * (sqrt(1.0 + (8.0 * q)) - 1.0)), 1.0);
            magnitude = pg_min(acc_max, step * ((q / k) + (0.5 * (k - 1.0))));
        } else {
            /* on target the formula gives 0 (q = 0, k = 1): its square root is skipped */
            magnitude = 0.0;
        }
    }
    return (error >= 0.0) ? magnitude : -magnitude;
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
    /* a bad target brakes */
    target = (pg_is_finite(omega_target) != 0) ? pg_clamp(omega_target, 0.0, cfg->omega) : 0.0;
    error = target - state->omega;
    jerk_step = cfg->phase_jerk_max * cfg->dt;
    /* jerk-limited move of the rate toward the approach rate, within the acceleration bound */
    rate = approach_rate(error, cfg->phase_acc_max, cfg->phase_jerk_max, cfg->dt);
    rate = state->omega_rate + pg_clamp(rate - state->omega_rate, -jerk_step, jerk_step);
    rate = pg_clamp(rate, -cfg->phase_acc_max, cfg->phase_acc_max);
    omega = state->omega + (rate * cfg->dt);
    /* Omega_star never leaves [0, Omega]; at a bound the rate actually used is kept, so the next
     * tick takes it to zero within one jerk step */
    if ((omega < 0.0) || (omega > cfg->omega)) {
        omega = pg_clamp(omega, 0.0, cfg->omega);
        rate = (omega - state->omega) / cfg->dt;
    }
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
    *next = pg_phase_make(0.0, 0.0);
    if ((cfg == NULL) || (state == NULL)) {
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
