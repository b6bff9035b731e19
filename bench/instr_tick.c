/* bench/instr_tick.c: runs pg_step on one case of a scenario file (bench/bench.py) a given number
 * of times, for counting its instructions under callgrind (bench/instr.py, make bench-instr): a
 * figure that does not depend on the load of the machine.
 *
 * Usage: instr_tick SCENARIO_FILE INDEX TICKS   (prints the status and gamma of the last tick) */
#include <stdio.h>
#include <stdlib.h>

#include "phaseguard/phaseguard.h"
#include "bench_cases.h"

int main(int argc, char** argv)
{
    static KernelCtx k;
    FILE* f;
    long index;
    long ticks;
    long i;
    PgStatus st = PG_OK;
    if (argc != 4) {
        fprintf(stderr, "usage: instr_tick SCENARIO_FILE INDEX TICKS\n");
        return 2;
    }
    index = strtol(argv[2], NULL, 10);
    ticks = strtol(argv[3], NULL, 10);
    f = fopen(argv[1], "r");
    if (f == NULL || index < 0 || ticks < 1) {
        fprintf(stderr, "instr_tick: bad arguments\n");
        return 2;
    }
    for (i = 0; i <= index; ++i) {
        if (!pg_bench_read_case(f, &k)) {
            fprintf(stderr, "instr_tick: no case %ld\n", index);
            return 2;
        }
    }
    (void)fclose(f);
    for (i = 0; i < ticks; ++i) {
        st = pg_step(&k.cfg, &k.in, &k.out);
    }
    printf("%s %.17g\n", pg_status_str(st), k.out.gamma);
    return (st == PG_OK) ? 0 : 1;
}
