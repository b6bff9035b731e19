/* bench/bench_checks.h: the work pg_step does besides the laws, done by the very kernel
 * functions pg_step calls (kernel/src/pg_step_checks.c), so that the CasADi-generated laws can be
 * timed together with exactly that work (bench_casadi_gen.c) and the work can be timed alone
 * (bench_kernel.c). They are the kernel's internal functions (kernel/src/pg_internal.h); the
 * bench links the static library. */
#ifndef PHASEGUARD_BENCH_CHECKS_H
#define PHASEGUARD_BENCH_CHECKS_H

#include "phaseguard/phaseguard.h"

/* Before the laws: the NULL checks, pg_config_validate, pg_phase_check and the input check, and
 * on a fault the fail-safe output naming it, with pg_step's early returns. Returns PG_OK when the
 * laws are to run. */
PgStatus pg_bench_checks_before(const PgConfig* cfg, const PgInput* in, PgOutput* out);

/* After the laws (out->gamma set): the status, the phase-rate limiter and the phase, as pg_step
 * ends. */
void pg_bench_checks_after(const PgConfig* cfg, const PgInput* in, PgOutput* out);

#endif
