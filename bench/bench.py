"""Benchmark of the kernel: ns per pg_step at several sizes, beside the numpy reference model, the
CasADi-generated C of the same laws (alone, and with the work pg_step does besides the laws) and
the machine's floor, printed as ratios; plus the Python binding's per-call overhead. Figures, not
timed tests: nothing here passes or fails on speed.

    .venv/bin/python bench/bench.py --build build --out out   (make bench)

Sizes are (robot points R, keypoints H, window intervals n). The floor is

    floor = R H t_div + W H (n + 1) t_sqrtdiv

with t_div the time of one scalar divide and t_sqrtdiv of one b / sqrt(a), both measured in the
same process as pg_step (bench/bench_floor.c): one divide per (robot point, keypoint) pair for
the orb, one square root and one divide per window sample. The main table windows one robot point
(W = 1, n_window_points = 1), as the floor's formula counts the window for one point; a second
table windows every robot point (W = R). The CasADi code is generated from
analysis/casadi_laws.aggregate_function(R, H, n, cfg) and compiled with the kernel's flags into
the same process as pg_step. It computes the laws only, with the configuration folded into
constants; so two CasADi figures are printed: the laws alone (raw), and the laws between the work
pg_step does besides them, done with the kernel's own functions in pg_step's order
(bench/bench_checks.c: pg_step_ready, which judges the configuration, the phase state and the
input without writing, the fail-safe output only on a fault, then pg_step_advance's limiter and
status), on the same data (like for like). That work alone is printed too.
The numpy reference (analysis/reference.step) and the binding run in this Python process.

Every timing is thread CPU time (time spent descheduled on the shared machine is not counted).
Per case the floor loops, pg_step, the checks alone and both CasADi paths are timed in 21 rounds
of one ~2 ms batch each, interleaved (bench/bench_kernel.c), so that all see the same load; the
best batch is the figure (noise only adds time), medians are in the JSON.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import shlex
import subprocess
import sys
import time
import timeit
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bindings"))

SIZES = [(1, 2, 3), (1, 25, 10), (8, 50, 10), (8, 50, 50)]
SEED = 20240607


def scenario(nr: int, nh: int, n: int, nw: int, seed: int) -> dict[str, np.ndarray]:
    """nr control points along an arm moving at about 0.3 m/s, their window along the motion,
    nh keypoints of people standing 0.15 .. 1.2 m away: a mix of every branch of every law."""
    rng = np.random.default_rng(seed + 1000 * nr + 10 * nh + n)
    pos = np.zeros((nr, 3))
    pos[:, 0] = np.linspace(0.30, 0.55, nr)
    pos[:, 2] = np.linspace(0.35, 0.90, nr)
    vel = np.array([0.3, 0.05, 0.0]) + rng.normal(0.0, 0.05, (nr, 3))
    steps = np.linspace(0.0, 0.15, n + 1)[None, :, None]
    window = pos[:nw, None, :] + steps * (vel[:nw, None, :] / np.linalg.norm(vel[:nw, None, :],
                                                                          axis=-1, keepdims=True))
    human = rng.uniform([0.75, -0.6, 0.0], [1.6, 0.6, 1.7], (nh, 3))
    radius = rng.uniform(0.03, 0.08, nh)
    age = rng.uniform(0.0, 0.05, nh)
    return {"R": nr, "H": nh, "n": n, "W": nw, "robot_pos": pos, "robot_vel": vel, "window": window,
            "human_pos": human, "human_radius": radius, "human_age": age}


def default_cases() -> list[dict[str, Any]]:
    """The benchmark's cases: every size with the window on one robot point (W = 1), then the
    sizes with more than one robot point windowed on all of them (W = R)."""
    one = [scenario(nr, nh, n, 1, SEED) for nr, nh, n in SIZES]
    every = [scenario(nr, nh, n, nr, SEED) for nr, nh, n in SIZES if nr > 1]
    return one + every


def write_cases(path: Path, cases: list[dict[str, Any]]) -> None:
    lines = []
    for c in cases:
        lines.append(f"{c['R']} {c['H']} {c['n']} {c['W']}")
        for k in ("robot_pos", "robot_vel", "window", "human_pos", "human_radius", "human_age"):
            lines.append(" ".join(repr(float(x)) for x in np.asarray(c[k]).ravel()))
    path.write_text("\n".join(lines) + "\n")


def kernel_config(n: int) -> Any:
    """The configuration every implementation uses: defaults, window_n = n, alpha = n+1 .. 1
    (as bench_kernel.c sets it)."""
    import phaseguard
    return phaseguard.Config(window_n=n, alpha=[float(n + 1 - i) for i in range(n + 1)])


# larger aggregate functions make single C functions of many megabytes that gcc -O2 needs
# minutes and gigabytes to compile; such cases are reported without a CasADi figure
CASADI_MAX_TERMS = 6000


def casadi_terms(c: dict[str, Any]) -> int:
    """Pair terms plus window-sample terms of a case: what the generated code's size grows with."""
    return c["R"] * c["H"] + c["W"] * c["H"] * (c["n"] + 1)


def casadi_sources(cases: list[dict[str, Any]], outdir: Path, cc: str,
                   flags: list[str]) -> tuple[list[Path], str]:
    """Generates C for the aggregate function of every case small enough (one file each), compiles
    each with the kernel's flags (in parallel, reusing objects whose source did not change), and
    writes the glue bench_kernel calls. Returns the objects and glue (empty when none) and a note
    on what was left out."""
    try:
        import casadi as ca

        from analysis import casadi_laws
    except ImportError as e:  # the comparison is skipped, and the report says why
        return [], f"casadi or analysis/casadi_laws.py not importable: {e}"
    outdir.mkdir(parents=True, exist_ok=True)
    entries, skipped, jobs, objs = [], [], [], []
    for c in cases:
        if casadi_terms(c) > CASADI_MAX_TERMS:
            skipped.append(f"({c['R']}, {c['H']}, {c['n']}, W={c['W']})")
            continue
        name = f"pgc_{c['R']}_{c['H']}_{c['n']}_{c['W']}"
        f = casadi_laws.aggregate_function(c["R"], c["H"], c["n"], kernel_config(c["n"]),
                                           n_window_points=c["W"], name=name)
        tmp = outdir / "new"
        tmp.mkdir(exist_ok=True)
        cg = ca.CodeGenerator(f"{name}.c", {"with_header": True, "casadi_int": "long long int"})
        cg.add(f)
        cg.generate(str(tmp) + os.sep)
        src, obj = outdir / f"{name}.c", outdir / f"{name}.o"
        new_src = (tmp / f"{name}.c").read_text()
        fresh = not (src.exists() and obj.exists() and src.read_text() == new_src)
        for ext in (".c", ".h"):
            (tmp / f"{name}{ext}").replace(outdir / f"{name}{ext}")
        if fresh:
            jobs.append([cc, *flags, "-c", str(src), "-o", str(obj)])
        entries.append((c, name))
        objs.append(obj)
    running: list[subprocess.Popen[bytes]] = []
    for cmd in jobs:  # two at a time: the machine has two cores
        while len(running) >= 2:
            running.pop(0).wait()
        running.append(subprocess.Popen(cmd))
    for p in running:
        if p.wait() != 0:
            raise RuntimeError("compiling the CasADi-generated code failed")
    note = ("" if not skipped else
            f"CasADi not generated for {', '.join(skipped)}: more than {CASADI_MAX_TERMS} terms, "
            "gcc -O2 takes minutes and gigabytes on the generated function")
    if not entries:
        return [], note or "no case"
    names = ", ".join(f'"{n}"' for n in casadi_laws.OUTPUT_NAMES)
    rows = "\n".join(f"    {{{c['R']}u, {c['H']}u, {c['n']}u, {c['W']}u, {n}, {n}_work}},"
                     for c, n in entries)
    includes = "\n".join(f'#include "{n}.h"' for _, n in entries)
    # the generated outputs carry the names of PgOutput's fields (gamma, gamma_io, ..., psi)
    res_out = "\n".join(f"    c.res_out[{j}] = &c.pout.{k};"
                         for j, k in enumerate(casadi_laws.OUTPUT_NAMES))
    glue = GLUE.replace("@ROWS@", rows).replace("@NAMES@", names).replace(
        "@NOUT@", str(len(casadi_laws.OUTPUT_NAMES))).replace("@INCLUDES@", includes).replace(
        "@RES_OUT@", res_out)
    (outdir / "bench_casadi_gen.c").write_text(glue)
    return [*objs, outdir / "bench_casadi_gen.c"], note


GLUE = r"""/* generated by bench/bench.py, do not edit: prepares the CasADi-generated aggregate
 * function of a bench case for timing, alone ("casadi") and with the work pg_step does besides
 * the laws ("casadi_checked": bench_checks.h, the kernel's own checks and limiter), and prints the
 * outputs of both. */
#include <stdio.h>
#include <stdlib.h>

#include "bench_casadi.h"
#include "bench_checks.h"
@INCLUDES@

typedef int (*Eval)(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w,
                    int mem);
typedef int (*Work)(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);
typedef struct { unsigned R, H, n, W; Eval eval; Work work; } Entry;
static const Entry table[] = {
@ROWS@
};
static const char* const names[] = {@NAMES@};
#define NOUT @NOUT@

typedef struct {
    Eval eval;
    const casadi_real* arg[6];
    casadi_real* res[NOUT];     /* the laws alone: into out */
    casadi_real* res_out[NOUT]; /* with the checks: into the PgOutput fields of the same names */
    casadi_int* iw;
    casadi_real* w;
    casadi_real out[NOUT];
    const PgConfig* cfg;
    const PgInput* in;
    PgOutput pout;
    int found;
} Ctx;

static Ctx c;
static volatile double sink;

/* the generated laws alone, on arguments prepared once */
static void run(void* p, uint32_t calls)
{
    Ctx* x = (Ctx*)p;
    uint32_t k;
    double acc = 0.0;
    for (k = 0u; k < calls; ++k) {
        x->eval(x->arg, x->res, x->iw, x->w, 0);
        acc += x->out[0];
    }
    sink = acc;
}

/* the same evaluation between the work pg_step does before and after its laws (the fail-safe
 * output, the configuration, phase and input checks; the limiter), on the same case */
static void run_checked(void* p, uint32_t calls)
{
    Ctx* x = (Ctx*)p;
    uint32_t k;
    double acc = 0.0;
    for (k = 0u; k < calls; ++k) {
        if (pg_bench_checks_before(x->cfg, x->in, &x->pout) == PG_OK) {
            x->eval(x->arg, x->res_out, x->iw, x->w, 0);
            pg_bench_checks_after(x->cfg, x->in, &x->pout);
        }
        acc += x->pout.gamma;
    }
    sink = acc;
}

int pg_bench_casadi_available(void)
{
    return 1;
}

uint32_t pg_bench_casadi_prepare(const PgConfig* cfg, const PgInput* in, BenchItem* items)
{
    static casadi_real robot_pos[3 * PG_MAX_ROBOT_POINTS], robot_vel[3 * PG_MAX_ROBOT_POINTS];
    static casadi_real window[3 * PG_MAX_ROBOT_POINTS * PG_MAX_SAMPLES];
    static casadi_real human_pos[3 * PG_MAX_KEYPOINTS], radius[PG_MAX_KEYPOINTS];
    static casadi_real speed[PG_MAX_KEYPOINTS];
    const unsigned n = cfg->window_n;
    casadi_int sz_arg, sz_res, sz_iw, sz_w;
    unsigned e, r, i, j, h;
    c.found = 0;
    for (e = 0u; e < sizeof(table) / sizeof(table[0]); ++e) {
        if (table[e].R == in->n_robot && table[e].H == in->n_human && table[e].n == n &&
            table[e].W == in->n_window_points) {
            break;
        }
    }
    if (e == sizeof(table) / sizeof(table[0])) {
        return 0u;
    }
    /* the generated function's layout: 3 x R column-major, window column r (n + 1) + i */
    for (r = 0u; r < in->n_robot; ++r) {
        for (j = 0u; j < 3u; ++j) {
            robot_pos[3u * r + j] = in->robot_pos[r][j];
            robot_vel[3u * r + j] = in->robot_vel[r][j];
        }
    }
    for (r = 0u; r < in->n_window_points; ++r) {
        for (i = 0u; i <= n; ++i) {
            for (j = 0u; j < 3u; ++j) {
                window[3u * (r * (n + 1u) + i) + j] = in->window[r][i][j];
            }
        }
    }
    for (h = 0u; h < in->n_human; ++h) {
        for (j = 0u; j < 3u; ++j) {
            human_pos[3u * h + j] = in->human_pos[h][j];
        }
        radius[h] = in->human_radius[h];
        speed[h] = 0.0; /* no measured velocity in the bench cases */
    }
    table[e].work(&sz_arg, &sz_res, &sz_iw, &sz_w);
    free(c.iw);
    free(c.w);
    c.iw = (casadi_int*)calloc((size_t)sz_iw + 1u, sizeof(casadi_int));
    c.w = (casadi_real*)calloc((size_t)sz_w + 1u, sizeof(casadi_real));
    c.eval = table[e].eval;
    c.arg[0] = robot_pos;
    c.arg[1] = robot_vel;
    c.arg[2] = window;
    c.arg[3] = human_pos;
    c.arg[4] = radius;
    c.arg[5] = speed;
    for (j = 0u; j < NOUT; ++j) {
        c.res[j] = &c.out[j];
    }
@RES_OUT@
    c.cfg = cfg;
    c.in = in;
    c.found = 1;
    items[0].name = "casadi";
    items[0].fn = run;
    items[0].ctx = &c;
    items[1].name = "casadi_checked";
    items[1].fn = run_checked;
    items[1].ctx = &c;
    return 2u;
}

void pg_bench_casadi_print(void)
{
    unsigned j;
    if (c.found == 0) {
        return;
    }
    for (j = 0u; j < NOUT; ++j) {
        printf(", \"casadi_%s\": %.17g", names[j], c.out[j]);
    }
    printf(", \"casadi_checked_status\": %d, \"casadi_checked_gamma\": %.17g, "
           "\"casadi_checked_phi\": %.17g, \"casadi_checked_omega\": %.17g", (int)c.pout.status,
           c.pout.gamma, c.pout.phase.phi, c.pout.phase.omega);
}
"""


def c_flags(opt: str) -> list[str]:
    """The kernel's code-generation flags (kernel/kernel.mk: PG_OPT, kernel/fp-flags, -std=c99)."""
    fp = (ROOT / "kernel" / "fp-flags").read_text().split()
    return shlex.split(opt) + fp + ["-std=c99", "-D_POSIX_C_SOURCE=199309L"]


def build_bench(build: Path, lib: Path, casadi: list[Path], cc: str, opt: str) -> Path:
    """Compiles bench_kernel with the kernel's flags (and the generated code, if any)."""
    exe = build / "bench" / "bench_kernel"
    exe.parent.mkdir(parents=True, exist_ok=True)
    flags = c_flags(opt)
    srcs = [ROOT / "bench" / "bench_kernel.c", ROOT / "bench" / "bench_cases.c",
            ROOT / "bench" / "bench_floor.c", ROOT / "bench" / "bench_checks.c"]
    # kernel/src for pg_internal.h: bench_checks.c calls pg_step's internal checks and limiter
    inc = ["-I", str(ROOT / "kernel" / "include"), "-I", str(ROOT / "kernel" / "src"),
           "-I", str(ROOT / "bench")]
    if casadi:
        srcs += casadi
        inc += ["-I", str(casadi[0].parent)]
    else:
        srcs.append(ROOT / "bench" / "bench_casadi_none.c")
    cmd = [cc, *flags, *inc, *map(str, srcs), str(lib), "-lm", "-o", str(exe)]
    subprocess.run(cmd, check=True)
    return exe


def numpy_ns(c: dict[str, Any], repeats: int = 7) -> tuple[float, Any]:
    """ns per analysis.reference.step on the case (the whole tick, as pg_step)."""
    from analysis import reference as ref
    n = c["n"]
    cfg = ref.Config(window_n=n, alpha=[float(n + 1 - i) for i in range(n + 1)] +
                     [0.0] * (ref.MAX_SAMPLES - n - 1))
    inp = ref.Input(robot_pos=c["robot_pos"], robot_vel=c["robot_vel"], window=c["window"],
                    human_pos=c["human_pos"], human_radius=c["human_radius"],
                    human_age=c["human_age"], human_vel=np.zeros((c["H"], 3)),
                    human_has_vel=np.zeros(c["H"], dtype=np.int64),
                    phase=ref.Phase(0.5, cfg.omega, 0.0))
    out = ref.step(cfg, inp)
    timer = timeit.Timer(lambda: ref.step(cfg, inp), timer=time.thread_time)
    number = max(1, int(0.05 / max(timer.timeit(1), 1e-7)))
    best = min(timer.repeat(repeats, number)) / number
    return best * 1e9, out


def build_loop(build: Path, lib: Path, cc: str, opt: str) -> Path:
    """bench_loop.c as a shared library over the kernel, for timing pg_step from Python's side."""
    so = build / "bench" / "libpgbenchloop.so"
    cmd = [cc, *c_flags(opt), "-fPIC", "-shared", "-I", str(ROOT / "kernel" / "include"),
           str(ROOT / "bench" / "bench_loop.c"), str(lib), "-lm", "-o", str(so)]
    subprocess.run(cmd, check=True)
    return so


def binding_ns(c: dict[str, Any], loop_so: Path, repeats: int = 15) -> dict[str, float]:
    """ns per call from Python with preallocated buffers, against pg_step looped in C on the same
    buffers in the same process (batches interleaved, best of each): Kernel.step() (returns a
    Status) and the raw cffi call lib.pg_step(cfg, in, out)."""
    import cffi
    import phaseguard
    from phaseguard import ffi, lib
    k = phaseguard.Kernel(kernel_config(c["n"]))
    k.set_robot(c["robot_pos"], c["robot_vel"], c["window"])
    k.set_humans(c["human_pos"], c["human_radius"], c["human_age"])
    k.phase = (0.5, k.config.omega, 0.0)
    if k.step() != phaseguard.Status.PG_OK:
        raise RuntimeError("binding: the bench case does not step")
    cfgp, inp, outp = k.config.cdata, k.cdata_in, k.cdata_out
    loop_ffi = cffi.FFI()
    loop_ffi.cdef("int pg_bench_loop(void* cfg, void* in, void* out, int64_t calls);")
    loop = loop_ffi.dlopen(str(loop_so))
    args = [loop_ffi.cast("void*", int(ffi.cast("uintptr_t", p))) for p in (cfgp, inp, outp)]
    step = lib.pg_step
    fns = {"kernel_step": k.step, "raw_cffi": lambda: step(cfgp, inp, outp)}
    number = 20000
    best = {name: math.inf for name in (*fns, "c_loop")}
    for _ in range(repeats):
        for name, fn in fns.items():
            best[name] = min(best[name], timeit.timeit(fn, number=number,
                                                       timer=time.thread_time) / number)
        t = time.thread_time()
        loop.pg_bench_loop(*args, number)
        best["c_loop"] = min(best["c_loop"], (time.thread_time() - t) / number)
    return {name: v * 1e9 for name, v in best.items()}


def run_c(exe: Path, scen: Path) -> tuple[dict[str, Any], list[dict[str, Any]]]:
    lines = subprocess.run([str(exe), str(scen)], check=True, capture_output=True,
                           text=True).stdout.splitlines()
    rows = [json.loads(x) for x in lines if x.strip()]
    return rows[0], rows[1:]


def fmt_ratio(x: float | None) -> str:
    return "-" if x is None or not math.isfinite(x) else f"{x:.2f}"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--build", default="build")
    ap.add_argument("--out", default="out")
    ap.add_argument("--cc", default=os.environ.get("CC", "cc"))
    ap.add_argument("--opt", default="-O2", help="the kernel's PG_OPT")
    ap.add_argument("--lib", default=None, help="the kernel's static library")
    a = ap.parse_args()
    build, out = Path(a.build), Path(a.out) / "bench"
    out.mkdir(parents=True, exist_ok=True)
    lib = Path(a.lib) if a.lib else build / "lib" / "libphaseguard.a"

    cases = default_cases()
    one = [c for c in cases if c["W"] == 1]
    scen = out / "cases.txt"
    write_cases(scen, cases)
    casadi, casadi_note = casadi_sources(cases, build / "bench" / "casadi", a.cc,
                                         c_flags(a.opt) + ["-I", str(ROOT / "bench")])
    exe = build_bench(build, lib, casadi, a.cc, a.opt)
    floor, rows = run_c(exe, scen)
    t_div, t_sqrtdiv = floor["div_ns"], floor["sqrtdiv_ns"]

    results = []
    for c, row in zip(cases, rows, strict=True):
        nr, nh, n, nw = c["R"], c["H"], c["n"], c["W"]
        # the floor measured in this case's own interleaved rounds, beside pg_step
        fl = nr * nh * row["div_ns"] + nw * nh * (n + 1) * row["sqrtdiv_ns"]
        ref_ns, ref_out = numpy_ns(c)
        ns = row["pg_step_ns"]
        cas = row.get("casadi_ns")
        cas_chk = row.get("casadi_checked_ns")
        agree = {k: abs(row[k] - getattr(ref_out, k)) for k in
                 ("gamma_io", "gamma_pw", "gamma_ssm", "gamma_rsz", "gamma", "orb_ratio", "psi")}
        cas_agree = ({k: abs(row[k] - row[f"casadi_{k}"]) for k in
                      ("gamma_io", "gamma_pw", "gamma_ssm", "gamma_rsz", "gamma")}
                     if cas is not None else None)
        # the checked CasADi path ran the checks (status PG_OK), its own laws and pg_step's
        # limiter: with the same gamma it must reach pg_step's phase exactly
        chk_same = (None if cas_chk is None else
                    row["casadi_checked_status"] == 0
                    and row["casadi_checked_gamma"] == row["gamma"]
                    and row["casadi_checked_phi"] == row["phi"]
                    and row["casadi_checked_omega"] == row["omega"])
        results.append({"R": nr, "H": nh, "n": n, "n_window_points": nw, "pg_step_ns": ns,
                        "pg_step_ns_median": row["pg_step_ns_median"], "floor_ns": fl,
                        "floor_t_div_ns": row["div_ns"], "floor_t_sqrtdiv_ns": row["sqrtdiv_ns"],
                        "floor_ns_median": nr * nh * row["div_ns_median"] +
                        nw * nh * (n + 1) * row["sqrtdiv_ns_median"],
                        "checks_and_limiter_ns": row["checks_ns"],
                        "checks_and_limiter_ns_median": row["checks_ns_median"],
                        "ratio_floor": ns / fl, "numpy_ns": ref_ns, "speedup_numpy": ref_ns / ns,
                        "casadi_ns": cas, "casadi_ns_median": row.get("casadi_ns_median"),
                        "speedup_casadi": (cas / ns) if cas else None,
                        "casadi_checked_ns": cas_chk,
                        "casadi_checked_ns_median": row.get("casadi_checked_ns_median"),
                        "speedup_casadi_checked": (cas_chk / ns) if cas_chk else None,
                        "casadi_checked_same_gamma_and_phase": chk_same,
                        "abs_diff_vs_numpy": agree, "abs_diff_vs_casadi": cas_agree})

    small = next(c for c in one if (c["R"], c["H"], c["n"]) == SIZES[0])
    b = binding_ns(small, build_loop(build, lib, a.cc, a.opt))
    c_small = b["c_loop"]
    binding = {"case": list(SIZES[0]), "pg_step_ns_c_same_process": c_small,
               "kernel_step_ns": b["kernel_step"], "raw_cffi_ns": b["raw_cffi"],
               "overhead_kernel_step_ns": b["kernel_step"] - c_small,
               "overhead_raw_cffi_ns": b["raw_cffi"] - c_small}

    def table(title: str, rs: list[dict[str, Any]]) -> None:
        print(title)
        print(f"{'R':>3} {'H':>4} {'n':>3} {'W':>3} | {'pg_step ns':>10} {'floor ns':>9} "
              f"{'/floor':>6} | {'numpy ns':>10} {'x numpy':>8} | {'CasADi ns':>10} "
              f"{'x CasADi':>8} | {'checked ns':>10} {'x checked':>9} | {'checks ns':>9}")
        for r in rs:
            print(f"{r['R']:>3} {r['H']:>4} {r['n']:>3} {r['n_window_points']:>3} | "
                  f"{r['pg_step_ns']:>10.0f} {r['floor_ns']:>9.0f} {r['ratio_floor']:>6.2f} | "
                  f"{r['numpy_ns']:>10.0f} {r['speedup_numpy']:>8.1f} | "
                  f"{(r['casadi_ns'] or float('nan')):>10.0f} "
                  f"{fmt_ratio(r['speedup_casadi']):>8} | "
                  f"{(r['casadi_checked_ns'] or float('nan')):>10.0f} "
                  f"{fmt_ratio(r['speedup_casadi_checked']):>9} | "
                  f"{r['checks_and_limiter_ns']:>9.0f}")

    print(f"phaseguard bench: {floor['build']}")
    divs = [r["floor_t_div_ns"] for r in results]
    sqrtdivs = [r["floor_t_sqrtdiv_ns"] for r in results]
    print(f"floor (same process): t_div = {t_div:.3f} ns, t_sqrtdiv = {t_sqrtdiv:.3f} ns before "
          f"the cases, {min(divs):.3f}-{max(divs):.3f} and {min(sqrtdivs):.3f}-{max(sqrtdivs):.3f}"
          " ns in the cases' own rounds (the ratios use those); "
          "floor = R H t_div + W H (n + 1) t_sqrtdiv")
    print("columns: pg_step ns = one pg_step call (checks, laws, fusion, limiter); /floor = "
          "pg_step / floor; x numpy = analysis.reference.step / pg_step; x CasADi = CasADi "
          "laws alone / pg_step (raw: the CasADi function does no checks and no limiter); "
          "checked ns = the CasADi laws between the work pg_step does besides its laws "
          "(pg_step_ready's judgement of the configuration, phase state and input; then "
          "pg_step_advance's limiter: bench/bench_checks.c), x checked = that / pg_step "
          "(like for like); checks ns = that work alone. All ns are the best of 21 batches, "
          "interleaved per case.")
    table("\nwindow on one robot point (n_window_points = W = 1, as the floor formula counts it):",
          [r for r in results if r["n_window_points"] == 1])
    table("\nwindow on every robot point (W = R):",
          [r for r in results if r["n_window_points"] == r["R"] and r["R"] > 1])
    print("(random scenes: pg_step skips pairs that cannot change an extreme, bit-identically;"
          " with nothing to skip see make test-wcet and docs/wcet.md)")
    if casadi_note:
        print(f"\n{casadi_note}")
    chk = [r["casadi_checked_same_gamma_and_phase"] for r in results
           if r["casadi_checked_same_gamma_and_phase"] is not None]
    if chk:
        print(f"checked CasADi path: status PG_OK, and gamma and next phase equal to pg_step's, "
              f"in {sum(chk)} of {len(chk)} cases")
    worst = max(max(r["abs_diff_vs_numpy"].values()) for r in results)
    print(f"\nlargest |pg_step - numpy reference| over the reported values: {worst:.3g}")
    diffs = [max(r["abs_diff_vs_casadi"].values()) for r in results if r["abs_diff_vs_casadi"]]
    if diffs:
        worst_c = max(diffs)
        print(f"largest |pg_step - CasADi| over the gammas: {worst_c:.3g}")
    print(f"\nPython binding, case {tuple(SIZES[0])}, preallocated buffers: Kernel.step() "
          f"{b['kernel_step']:.0f} ns, raw lib.pg_step {b['raw_cffi']:.0f} ns, pg_step looped "
          f"in C in the same process {c_small:.0f} ns -> overhead "
          f"{binding['overhead_kernel_step_ns']:.0f} ns (Kernel.step) / "
          f"{binding['overhead_raw_cffi_ns']:.0f} ns (raw cffi) per call")
    load = os.getloadavg()
    print(f"load average during the run: {load[0]:.1f} {load[1]:.1f} {load[2]:.1f} on "
          f"{os.cpu_count()} CPUs (a shared machine: ratios are measured in one process)")
    doc = {"generated_by": "bench/bench.py",
           "machine": platform.processor() or platform.machine(),
           "loadavg": list(os.getloadavg()), "cpus": os.cpu_count(),
           "python": platform.python_version(), "build": floor["build"],
           "floor": {"t_div_ns": t_div, "t_sqrtdiv_ns": t_sqrtdiv,
                     "t_div_ns_median": floor["div_ns_median"],
                     "t_sqrtdiv_ns_median": floor["sqrtdiv_ns_median"],
                     "formula": "R*H*t_div + W*H*(n+1)*t_sqrtdiv",
                     "note": "measured before the cases; each case's floor_ns uses the t_div and "
                             "t_sqrtdiv of its own interleaved rounds (floor_t_div_ns, "
                             "floor_t_sqrtdiv_ns)"},
           "casadi": casadi_note or "generated for every case",
           "cases": results, "binding": binding}
    (out / "bench.json").write_text(json.dumps(doc, indent=1) + "\n")
    print(f"\nwrote {out / 'bench.json'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
