/* bench/bench_cases.h: one benchmark case (configuration, input, output) and its reader, shared
 * by bench_kernel.c (timings) and instr_tick.c (instruction counts). */
#ifndef PHASEGUARD_BENCH_CASES_H
#define PHASEGUARD_BENCH_CASES_H

#include <stdio.h>

#include "phaseguard/phaseguard.h"

typedef struct {
    PgConfig cfg;
    PgInput in;
    PgOutput out;
} KernelCtx;

/* Reads the next case of a scenario file (bench/bench.py: "R H n W", then the robot positions
 * and intended velocities, W windows of n + 1 samples, keypoint positions, radii and ages) into
 * k; the configuration is the default with window_n = n and weights n + 1, n, ..., 1.
 * 1 on success, 0 at the end of the file or on a malformed or out-of-capacity case. */
int pg_bench_read_case(FILE* f, KernelCtx* k);

#endif
