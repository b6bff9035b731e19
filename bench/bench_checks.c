/* bench/bench_checks.c: pg_step's work outside the laws, by the very functions pg_step calls
 * (kernel/src/pg_step_checks.c: the fail-safe output, the NULL checks, pg_config_validate,
 * pg_phase_check, pg_input_check; then the limiter). */
#include "bench_checks.h"

#include "pg_internal.h"

PgStatus pg_bench_checks_before(const PgConfig* cfg, const PgInput* in, PgOutput* out)
{
    return pg_step_checks(cfg, in, out);
}

void pg_bench_checks_after(const PgConfig* cfg, const PgInput* in, PgOutput* out)
{
    pg_step_advance(cfg, in, out);
}
