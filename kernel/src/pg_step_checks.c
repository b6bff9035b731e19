/* phaseguard: the parts of one tick around the laws, shared by pg_step and the benchmark that
 * times the CasADi-generated laws with exactly this work (bench/bench_checks.h): the fail-safe
 * output, the checks with their early returns, and the phase advance at the end. */
#include <stddef.h>

#include "phaseguard/pg_config.h"
#include "phaseguard/pg_phase.h"
#include "pg_internal.h"

const PgPair pg_pair_none = {-1, -1};

/* The conservative output every public entry writes first: gamma = 1 for every law, at rest. */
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
    PgStatus st = PG_OK;
    if (out == NULL) {
        return PG_ERR_NULL;
    }
    output_failsafe(out);
    if ((cfg == NULL) || (in == NULL)) {
        pg_fault_record(out, PG_FAULT_NULL, -1, PG_ERR_NULL);
        return out->status;
    }
    /* configuration, then phase state: without them the limiter cannot run, so stop at once */
    st = pg_config_validate(cfg);
    if (st != PG_OK) {
        pg_fault_record(out, PG_FAULT_CONFIG, -1, st);
        out->phase = pg_phase_make(in->phase.phi, 0.0);
        return out->status;
    }
    if (pg_phase_check(cfg, &in->phase) != PG_OK) {
        pg_fault_record(out, PG_FAULT_PHASE, -1, PG_ERR_PHASE_STATE);
        out->phase = pg_phase_make(in->phase.phi, 0.0);
        return out->status;
    }
    /* measurements: a fault brakes through the limiter with gamma = 1 */
    pg_input_check(cfg, in, out);
    if (out->status != PG_OK) {
        out->phase = pg_phase_advance_valid(cfg, &in->phase, 0.0);
        out->omega_star = out->phase.omega;
        return out->status;
    }
    return PG_OK;
}

void pg_step_advance(const PgConfig* cfg, const PgInput* in, PgOutput* out)
{
    out->omega_target = (1.0 - out->gamma) * cfg->omega;
    out->phase = pg_phase_advance_valid(cfg, &in->phase, out->omega_target);
    out->omega_star = out->phase.omega;
}
