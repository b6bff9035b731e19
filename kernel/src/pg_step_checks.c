/* phaseguard: the parts of one tick around the laws, shared by pg_step and the benchmark that
 * times the CasADi-generated laws with exactly this work (bench/bench_checks.h): the checks
 * (pg_step_ready, which writes nothing, and pg_step_checks, which writes the fail-safe output and
 * names the fault), and the status and phase advance at the end. */
#include <stddef.h>

#include "phaseguard/pg_config.h"
#include "phaseguard/pg_phase.h"
#include "pg_internal.h"

const PgPair pg_pair_none = {-1, -1};

/* The conservative output of a tick with a fault: gamma = 1 for every law, at rest. */
/*@ requires valid: \valid(out);
    exits never: \false;
    assigns *out;
    ensures status: out->status == PG_OK;
    ensures failsafe: pg_is_one(out->gamma) && pg_is_one(out->gamma_io) &&
                      pg_is_one(out->gamma_pw) && pg_is_one(out->gamma_ssm) &&
                      pg_is_one(out->gamma_rsz) && pg_is_one(out->gamma_fused);
    ensures at_rest: pg_is_zero(out->omega_star) && pg_unit(out->phase.phi);
 */
static void output_failsafe(PgOutput* out)
{
    out->status = PG_OK;
    out->faults = 0u;
    out->bad_field = 0u;
    out->bad_index = -1;
    out->gamma_io = 1.0;
    out->gamma_pw = 1.0;
    out->gamma_ssm = 1.0;
    out->gamma_rsz = 1.0;
    out->gamma_fused = 1.0;
    out->gamma = 1.0;
    out->orb_ratio = 0.0;
    out->psi = 0.0;
    out->min_distance = 0.0;
    out->omega_target = 0.0;
    out->omega_star = 0.0;
    out->phase = pg_phase_make(0.0, 0.0);
    out->pair_io = pg_pair_none;
    out->pair_pw = pg_pair_none;
    out->pair_ssm = pg_pair_none;
    out->pair_rsz = pg_pair_none;
}

PgStatus pg_step_checks(const PgConfig* cfg, const PgInput* in, PgOutput* out)
{
    PgStatus cfg_st = PG_ERR_NULL;
    PgStatus phase_st = PG_ERR_NULL;
    if (out == NULL) {
        return PG_ERR_NULL;
    }
    /* configuration, then phase state, judged before *out is written (they read only *cfg and
     * *in): without them the limiter cannot run, so a fault in either stops at once */
    if ((cfg != NULL) && (in != NULL)) {
        cfg_st = pg_config_validate(cfg);
        if (cfg_st == PG_OK) {
            phase_st = pg_phase_check(cfg, &in->phase);
        }
    }
    output_failsafe(out);
    if ((cfg == NULL) || (in == NULL)) {
        pg_fault_record(out, PG_FAULT_NULL, -1, PG_ERR_NULL);
        return out->status;
    }
    if (cfg_st != PG_OK) {
        pg_fault_record(out, PG_FAULT_CONFIG, -1, cfg_st);
        out->phase = pg_phase_make(in->phase.phi, 0.0);
        return out->status;
    }
    if (phase_st != PG_OK) {
        pg_fault_record(out, PG_FAULT_PHASE, -1, PG_ERR_PHASE_STATE);
        out->phase = pg_phase_make(in->phase.phi, 0.0);
        return out->status;
    }
    /*@ assert limiter_ready: pg_phase_cfg_ok(cfg) && pg_phase_ok(cfg, &in->phase); */
    /* measurements: a fault brakes through the limiter with gamma = 1 */
    pg_input_check(cfg, in, out);
    /*@ assert limiter_kept: pg_phase_cfg_ok(cfg) && pg_phase_ok(cfg, &in->phase); */
    if (out->status != PG_OK) {
        const PgPhase next = pg_phase_advance_valid(cfg, &in->phase, 0.0);
        out->phase = next;
        out->omega_star = next.omega;
        return out->status;
    }
    /*@ assert at_rest: pg_in(out->omega_star, (double)0.0, cfg->omega) && pg_unit(out->phase.phi); */
    return PG_OK;
}

int pg_step_ready(const PgConfig* cfg, const PgInput* in)
{
    int ready = 0;
    if ((cfg != NULL) && (in != NULL) && (pg_config_validate(cfg) == PG_OK) &&
        (pg_phase_check(cfg, &in->phase) == PG_OK) && (pg_input_good(cfg, in) != 0)) {
        ready = 1;
    }
    return ready;
}

void pg_step_advance(const PgConfig* cfg, const PgInput* in, PgOutput* out)
{
    const double omega_target = (1.0 - out->gamma) * cfg->omega;
    const PgPhase next = pg_phase_advance_valid(cfg, &in->phase, omega_target);
    out->status = PG_OK;
    out->faults = 0u;
    out->bad_field = 0u;
    out->bad_index = -1;
    out->omega_target = omega_target;
    out->phase = next;
    out->omega_star = next.omega;
}
