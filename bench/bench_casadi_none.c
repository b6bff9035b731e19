/* bench/bench_casadi_none.c: linked instead of bench_casadi_gen.c when no CasADi code was
 * generated (casadi or analysis/casadi_laws.py missing): the benchmark reports the kernel only. */
#include "bench_casadi.h"

int pg_bench_casadi_available(void)
{
    return 0;
}

uint32_t pg_bench_casadi_prepare(const PgConfig* cfg, const PgInput* in, BenchItem* items)
{
    (void)cfg;
    (void)in;
    (void)items;
    return 0u;
}

void pg_bench_casadi_print(void)
{
}
