/* bench/bench_checks.c: pg_step's work outside the laws, line for line as kernel/src/pg_step.c
 * does it (output_failsafe, the NULL checks, pg_config_validate, pg_phase_check,
 * pg_input_check; then the limiter), with the kernel's own functions. Compiled with the
 * kernel's flags. Keep it in step with pg_step. */
#include "bench_checks.h"

#include <stddef.h>

#include "pg_internal.h"

static const PgPair pair_none = {-1, -1};

/* pg_step's output_failsafe */
static void failsafe(PgOutput* out)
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
    out->pair_io = pair_none;
    out->pair_pw = pair_none;
    out->pair_ssm = pair_none;
    out->pair_rsz = pair_none;
}

PgStatus pg_bench_checks_before(const PgConfig* cfg, const PgInput* in, PgOutput* out)
{
    PgStatus st = PG_OK;
    if (out == NULL) {
        return PG_ERR_NULL;
    }
    failsafe(out);
    if ((cfg == NULL) || (in == NULL)) {
        pg_fault_record(out, PG_FAULT_NULL, -1, PG_ERR_NULL);
        return out->status;
    }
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
    pg_input_check(cfg, in, out);
    if (out->status != PG_OK) {
        out->phase = pg_phase_advance_valid(cfg, &in->phase, 0.0);
        out->omega_star = out->phase.omega;
        return out->status;
    }
    return PG_OK;
}

void pg_bench_checks_after(const PgConfig* cfg, const PgInput* in, PgOutput* out)
{
    out->omega_target = (1.0 - out->gamma) * cfg->omega;
    out->phase = pg_phase_advance_valid(cfg, &in->phase, out->omega_target);
    out->omega_star = out->phase.omega;
}
