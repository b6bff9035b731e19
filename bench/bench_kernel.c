/* bench/bench_kernel.c: ns per kernel evaluation (pg_step), per CasADi-generated evaluation of the
 * same laws (alone, and together with the work pg_step does besides the laws), and the machine's
 * floor (a scalar divide loop and a b/sqrt(a) loop), all measured in this one process, with their
 * batches interleaved, so that their ratios are meaningful on a shared, noisy machine.
 *
 * Usage: bench_kernel SCENARIO_FILE
 * The scenario file (written by bench/bench.py) holds cases: "R H n W" (robot points, keypoints,
 * window intervals, windowed robot points), then the robot positions (R x 3), intended velocities
 * (R x 3), window samples (W x (n + 1) x 3), keypoint positions (H x 3), radii (H) and ages (H).
 * Prints one JSON object per line: the floor figures, then one per case.
 *
 * Timing: the thread's CPU time (CLOCK_THREAD_CPUTIME_ID), so that time spent descheduled on a
 * shared, overloaded machine is not counted; a batch of calls is sized to take about 2 ms. Per
 * case every entry (the two floor loops, pg_step, pg_step's checks and limiter alone, the CasADi
 * code alone and with those checks) is timed in PG_BENCH_REPEATS rounds, one batch of each entry
 * per round, the order rotating from round to round, so that all entries see the same load. The
 * best (minimum) and the median ns per call over the rounds are reported; the minimum is the
 * figure the ratios use: noise (cache and core sharing) only ever adds time. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "phaseguard/phaseguard.h"
#include "bench_casadi.h"
#include "bench_cases.h"
#include "bench_checks.h"

#define PG_BENCH_REPEATS 21
#define PG_BENCH_FLOOR_N 512u
#define PG_BENCH_MAX_ITEMS 8u

/* the scalar loops of the floor, in their own translation unit (bench_floor.c) */
double pg_bench_div_loop(const double* a, const double* b, uint32_t n);
double pg_bench_sqrtdiv_loop(const double* a, const double* b, uint32_t n);

static volatile double pg_bench_sink;

static double now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

static int cmp_double(const void* a, const void* b)
{
    const double x = *(const double*)a;
    const double y = *(const double*)b;
    return (x < y) ? -1 : ((x > y) ? 1 : 0);
}

/* Times the n entries of items with interleaved batches (see the head of this file). */
static void time_group(const BenchItem* items, uint32_t n, Timing* t)
{
    static double samples[PG_BENCH_MAX_ITEMS][PG_BENCH_REPEATS];
    uint32_t calls[PG_BENCH_MAX_ITEMS];
    uint32_t j;
    int k;
    for (j = 0u; j < n; ++j) {
        /* size a batch to about 2 ms */
        calls[j] = 1u;
        for (;;) {
            const double t0 = now_ns();
            items[j].fn(items[j].ctx, calls[j]);
            if ((now_ns() - t0) > 2.0e6 || calls[j] > (1u << 28)) {
                break;
            }
            calls[j] *= 2u;
        }
    }
    for (k = 0; k < PG_BENCH_REPEATS; ++k) {
        uint32_t m;
        for (m = 0u; m < n; ++m) {
            const uint32_t e = (m + (uint32_t)k) % n;
            const double t0 = now_ns();
            items[e].fn(items[e].ctx, calls[e]);
            samples[e][k] = (now_ns() - t0) / (double)calls[e];
        }
    }
    for (j = 0u; j < n; ++j) {
        qsort(samples[j], PG_BENCH_REPEATS, sizeof(double), cmp_double);
        t[j].best = samples[j][0];
        t[j].median = samples[j][PG_BENCH_REPEATS / 2];
    }
}

/* ---- floor ---------------------------------------------------------------------------------- */
typedef double (*FloorLoop)(const double* a, const double* b, uint32_t n);

typedef struct {
    FloorLoop loop;
    double a[PG_BENCH_FLOOR_N];
    double b[PG_BENCH_FLOOR_N];
} FloorCtx;

static void run_floor(void* ctx, uint32_t calls)
{
    FloorCtx* f = (FloorCtx*)ctx;
    uint32_t c;
    double acc = 0.0;
    for (c = 0u; c < calls; ++c) {
        acc += f->loop(f->a, f->b, PG_BENCH_FLOOR_N);
    }
    pg_bench_sink = acc;
}

/* ---- kernel --------------------------------------------------------------------------------- */

static void run_step(void* ctx, uint32_t calls)
{
    KernelCtx* k = (KernelCtx*)ctx;
    uint32_t c;
    double acc = 0.0;
    for (c = 0u; c < calls; ++c) {
        (void)pg_step(&k->cfg, &k->in, &k->out);
        acc += k->out.gamma;
    }
    pg_bench_sink = acc;
}

/* The work pg_step does besides the laws, alone (bench_checks.c: the fail-safe output, the
 * configuration, phase and input checks, then the limiter for pg_step's gamma): what the
 * CasADi-generated function does not do. */
static void run_checks(void* ctx, uint32_t calls)
{
    KernelCtx* k = (KernelCtx*)ctx;
    static PgOutput out;
    uint32_t c;
    double acc = 0.0;
    for (c = 0u; c < calls; ++c) {
        if (pg_bench_checks_before(&k->cfg, &k->in, &out) == PG_OK) {
            out.gamma = k->out.gamma;
            pg_bench_checks_after(&k->cfg, &k->in, &out);
        }
        acc += out.phase.omega;
    }
    pg_bench_sink = acc;
}

static void print_timing(const char* name, Timing t)
{
    printf("\"%s_ns\": %.3f, \"%s_ns_median\": %.3f", name, t.best, name, t.median);
}

/* per call of a floor loop -> per element */
static Timing per_element(Timing t)
{
    t.best /= (double)PG_BENCH_FLOOR_N;
    t.median /= (double)PG_BENCH_FLOOR_N;
    return t;
}

int main(int argc, char** argv)
{
    static FloorCtx floor_div;
    static FloorCtx floor_sqrtdiv;
    static KernelCtx kernel_ctx;
    FILE* f;
    uint32_t i;
    BenchItem items[PG_BENCH_MAX_ITEMS];
    Timing t[PG_BENCH_MAX_ITEMS];
    if (argc != 2) {
        fprintf(stderr, "usage: bench_kernel SCENARIO_FILE\n");
        return 2;
    }
    f = fopen(argv[1], "r");
    if (f == NULL) {
        fprintf(stderr, "bench_kernel: cannot open %s\n", argv[1]);
        return 2;
    }
    /* floor: distances and weights of the magnitudes the kernel sees */
    for (i = 0u; i < PG_BENCH_FLOOR_N; ++i) {
        floor_div.a[i] = 0.25 + 0.001 * (double)i;
        floor_div.b[i] = 1.0 + 0.002 * (double)i;
    }
    floor_sqrtdiv = floor_div;
    floor_div.loop = pg_bench_div_loop;
    floor_sqrtdiv.loop = pg_bench_sqrtdiv_loop;
    items[0].name = "div";
    items[0].fn = run_floor;
    items[0].ctx = &floor_div;
    items[1].name = "sqrtdiv";
    items[1].fn = run_floor;
    items[1].ctx = &floor_sqrtdiv;
    /* the floor alone, before the cases (the header line); each case measures it again */
    time_group(items, 2u, t);
    printf("{\"kind\": \"floor\", ");
    print_timing("div", per_element(t[0]));
    printf(", ");
    print_timing("sqrtdiv", per_element(t[1]));
    printf(", \"casadi\": %d, \"build\": \"%s\"}\n", pg_bench_casadi_available(),
           pg_build_info());
    while (pg_bench_read_case(f, &kernel_ctx)) {
        const PgInput* in = &kernel_ctx.in;
        uint32_t n = 2u;
        uint32_t j;
        PgStatus st;
        st = pg_step(&kernel_ctx.cfg, in, &kernel_ctx.out);
        if (st != PG_OK) {
            fprintf(stderr, "bench_kernel: pg_step: %s\n", pg_status_str(st));
            return 1;
        }
        items[n].name = "pg_step";
        items[n].fn = run_step;
        items[n].ctx = &kernel_ctx;
        ++n;
        items[n].name = "checks";
        items[n].fn = run_checks;
        items[n].ctx = &kernel_ctx;
        ++n;
        n += pg_bench_casadi_prepare(&kernel_ctx.cfg, in, &items[n]);
        time_group(items, n, t);
        printf("{\"kind\": \"case\", \"R\": %u, \"H\": %u, \"n\": %u, \"W\": %u, ",
               (unsigned)in->n_robot, (unsigned)in->n_human, (unsigned)kernel_ctx.cfg.window_n,
               (unsigned)in->n_window_points);
        print_timing("div", per_element(t[0]));
        printf(", ");
        print_timing("sqrtdiv", per_element(t[1]));
        for (j = 2u; j < n; ++j) {
            printf(", ");
            print_timing(items[j].name, t[j]);
        }
        printf(", \"gamma_io\": %.17g, \"gamma_pw\": %.17g, \"gamma_ssm\": %.17g, "
               "\"gamma_rsz\": %.17g, \"gamma\": %.17g, \"orb_ratio\": %.17g, \"psi\": %.17g, "
               "\"phi\": %.17g, \"omega\": %.17g",
               kernel_ctx.out.gamma_io, kernel_ctx.out.gamma_pw, kernel_ctx.out.gamma_ssm,
               kernel_ctx.out.gamma_rsz, kernel_ctx.out.gamma, kernel_ctx.out.orb_ratio,
               kernel_ctx.out.psi, kernel_ctx.out.phase.phi, kernel_ctx.out.phase.omega);
        pg_bench_casadi_print();
        printf("}\n");
        fflush(stdout);
    }
    fclose(f);
    return 0;
}
