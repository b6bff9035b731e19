"""Instructions per pg_step tick, counted by callgrind, for the cases of `make bench`: of the
working tree's kernel and, beside it, of revision BASE's. Unlike the timings of bench.py these
counts do not depend on the load of the machine, so they compare two revisions exactly (the cost
of a divide or a cache miss is not in them: they complement the timings, they do not replace them).

    .venv/bin/python bench/instr.py --base HEAD   (make bench-instr BASE=<rev>)

Each case runs pg_step TICKS times under `valgrind --tool=callgrind --toggle-collect=pg_step`
(bench/instr_tick.c): the instructions collected, divided by TICKS, are one tick's, inclusive of
everything pg_step calls. Prints a table; writes out/bench/instr.json.
"""

from __future__ import annotations

import argparse
import io
import json
import re
import shlex
import subprocess
import sys
import tarfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench import ROOT, c_flags, default_cases, write_cases  # noqa: E402


def build_lib(src: Path, build: Path, cc: str, opt: str) -> Path:
    """The kernel of src (a checkout or an extracted revision) as a static library in build."""
    build.mkdir(parents=True, exist_ok=True)
    objs = []
    for c in sorted((src / "kernel" / "src").glob("*.c")):
        o = build / (c.stem + ".o")
        subprocess.run([cc, *c_flags(opt), "-I", str(src / "kernel" / "include"), "-c", str(c),
                        "-o", str(o)], check=True)
        objs.append(str(o))
    lib = build / "libphaseguard.a"
    lib.unlink(missing_ok=True)
    subprocess.run(["ar", "rcs", str(lib), *objs], check=True)
    return lib


def extract(rev: str, dest: Path) -> Path:
    """The kernel/ folder of git revision rev, extracted under dest."""
    data = subprocess.run(["git", "-C", str(ROOT), "archive", rev, "kernel"], check=True,
                          capture_output=True).stdout
    dest.mkdir(parents=True, exist_ok=True)
    with tarfile.open(fileobj=io.BytesIO(data)) as tar:
        tar.extractall(dest, filter="data")
    return dest


def build_driver(lib: Path, include: Path, exe: Path, cc: str, opt: str) -> Path:
    """instr_tick against lib; bound at load (-z now), so that no tick pays for resolving libm."""
    srcs = [ROOT / "bench" / "instr_tick.c", ROOT / "bench" / "bench_cases.c"]
    subprocess.run([cc, *c_flags(opt), "-I", str(include), "-I", str(ROOT / "bench"),
                    *map(str, srcs), str(lib), "-lm", "-Wl,-z,now", "-o", str(exe)], check=True)
    return exe


def count(exe: Path, cases: Path, index: int, ticks: int, work: Path) -> float:
    """Instructions per tick of case index (callgrind, inclusive of pg_step's callees)."""
    out = work / f"callgrind.{exe.name}.{index}"
    res = subprocess.run(["valgrind", "--tool=callgrind", "--toggle-collect=pg_step",
                          f"--callgrind-out-file={out}", str(exe), str(cases), str(index),
                          str(ticks)], capture_output=True, text=True)
    if res.returncode != 0:
        raise SystemExit(f"instr: {exe.name} case {index}: {res.stdout.strip()} "
                         f"{res.stderr.strip()[-400:]}")
    m = re.search(r"Collected : (\d+)", res.stderr)
    if m is None:
        raise SystemExit(f"instr: no callgrind total for {exe.name} case {index}")
    return int(m.group(1)) / ticks


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--build", default="build")
    ap.add_argument("--out", default="out")
    ap.add_argument("--cc", default="cc")
    ap.add_argument("--opt", default="-O2", help="the kernel's PG_OPT")
    ap.add_argument("--base", default="HEAD", help="the revision to compare with")
    ap.add_argument("--ticks", type=int, default=200)
    a = ap.parse_args()
    work = Path(a.build) / "instr"
    out = Path(a.out) / "bench"
    out.mkdir(parents=True, exist_ok=True)
    cases = default_cases()
    scen = work / "cases.txt"
    work.mkdir(parents=True, exist_ok=True)
    write_cases(scen, cases)
    base_rev = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", a.base],
                              check=True, capture_output=True, text=True).stdout.strip()
    base_src = extract(a.base, work / "base-src")
    exes = {
        "tree": build_driver(build_lib(ROOT, work / "tree", a.cc, a.opt),
                             ROOT / "kernel" / "include", work / "instr_tree", a.cc, a.opt),
        "base": build_driver(build_lib(base_src, work / "base", a.cc, a.opt),
                             base_src / "kernel" / "include", work / "instr_base", a.cc, a.opt),
    }
    rows = []
    for i, c in enumerate(cases):
        print(f"instr: case {i + 1} of {len(cases)} (R {c['R']}, H {c['H']}, n {c['n']}, "
              f"W {c['W']}) ...", file=sys.stderr, flush=True)
        tree = count(exes["tree"], scen, i, a.ticks, work)
        base = count(exes["base"], scen, i, a.ticks, work)
        rows.append({"R": c["R"], "H": c["H"], "n": c["n"], "n_window_points": c["W"],
                     "instr_per_tick": round(tree, 1), "base_instr_per_tick": round(base, 1),
                     "ratio": round(tree / base, 4)})
    print(f"instructions per pg_step tick (callgrind, {a.ticks} ticks per case, inclusive): "
          f"working tree against {a.base} ({base_rev}); flags: {a.cc} {shlex.join(c_flags(a.opt))}")
    print("  R    H   n   W |  tree instr  base instr  tree / base")
    for r in rows:
        print(f"{r['R']:3d} {r['H']:4d} {r['n']:3d} {r['n_window_points']:3d} | "
              f"{r['instr_per_tick']:11.1f} {r['base_instr_per_tick']:11.1f} {r['ratio']:12.4f}")
    (out / "instr.json").write_text(json.dumps({"base": a.base, "base_rev": base_rev,
                                                "ticks": a.ticks, "cases": rows}, indent=2) + "\n")
    print(f"wrote {out / 'instr.json'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
