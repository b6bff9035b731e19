/* bench/bench_cases.c: the reader of bench/bench.py's scenario files (bench_cases.h). */
#include "bench_cases.h"

#include <stdint.h>

static int read_doubles(FILE* f, double* x, uint32_t n)
{
    uint32_t i;
    for (i = 0u; i < n; ++i) {
        if (fscanf(f, "%lf", &x[i]) != 1) {
            return 0;
        }
    }
    return 1;
}

int pg_bench_read_case(FILE* f, KernelCtx* k)
{
    unsigned r_n, h_n, w_n, win;
    uint32_t r;
    uint32_t i;
    if (fscanf(f, "%u %u %u %u", &r_n, &h_n, &w_n, &win) != 4) {
        return 0;
    }
    if (r_n < 1u || r_n > PG_MAX_ROBOT_POINTS || h_n > PG_MAX_KEYPOINTS || w_n < 1u ||
        w_n > PG_MAX_WINDOW || win > r_n) {
        fprintf(stderr, "bench: case out of capacity\n");
        return 0;
    }
    pg_config_default(&k->cfg);
    k->cfg.window_n = w_n;
    for (i = 0u; i <= w_n; ++i) {
        k->cfg.alpha[i] = (double)(w_n + 1u - i);
    }
    pg_input_clear(&k->in);
    k->in.n_robot = r_n;
    k->in.n_human = h_n;
    k->in.n_window_points = win;
    k->in.phase.phi = 0.5;
    k->in.phase.omega = k->cfg.omega;
    if (!read_doubles(f, &k->in.robot_pos[0][0], 3u * r_n) ||
        !read_doubles(f, &k->in.robot_vel[0][0], 3u * r_n)) {
        return 0;
    }
    for (r = 0u; r < win; ++r) {
        if (!read_doubles(f, &k->in.window[r][0][0], 3u * (w_n + 1u))) {
            return 0;
        }
    }
    return read_doubles(f, &k->in.human_pos[0][0], 3u * h_n) &&
           read_doubles(f, k->in.human_radius, h_n) && read_doubles(f, k->in.human_age, h_n);
}
