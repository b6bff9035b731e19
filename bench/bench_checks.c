/* bench/bench_checks.c: pg_step's work outside the laws, by the very functions pg_step calls
 * (kernel/src/pg_step_checks.c: pg_step_ready, which judges the NULL pointers, the
 * configuration, the phase state and the input without writing; pg_step_checks, which writes
 * the fail-safe output and names the fault, only when one is found; then the limiter and the
 * status). The same two branches as the start of pg_step (kernel/src/pg_step.c). */
#include "bench_checks.h"

#include <stddef.h>

#include "pg_internal.h"

PgStatus pg_bench_checks_before(const PgConfig* cfg, const PgInput* in, PgOutput* out)
{
    if ((out == NULL) || (pg_step_ready(cfg, in) == 0)) {
        return pg_step_checks(cfg, in, out);
    }
    return PG_OK;
}

void pg_bench_checks_after(const PgConfig* cfg, const PgInput* in, PgOutput* out)
{
    pg_step_advance(cfg, in, out);
}
