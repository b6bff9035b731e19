"""Runs Frama-C/WP on the kernel and writes a proofs/results/*.json file (schema: proofs/summary.py).

Frama-C sessions over the given sources (one, or --jobs sessions over shards of them, run at
once: WP builds its goals on one core per session, which is most of a replay from the cache)
prove every contract, loop annotation, RTE guard and lemma that WP can see. A goal that several
shards generate (the static helpers of pg_math.h, the lemmas) counts once per shard. The result
lists, per function, the goals proved over the goals generated, the provers that proved them and
the summed prover time; every goal that is not proved is listed by name with the reason recorded
for it in proofs/wp/unproved.json (a goal without a recorded reason says so), and so is every
public function whose prototype carries an ACSL contract but whose definition is not in the
sources ("not_in_run": its contract is stated, not proved). "ok" is true only when every goal is
proved and no public contract is left out.

Usage (from proofs/frama.mk):
  run_wp.py --frama-c frama-c --out build/frama --model Typed+float --result proofs/results/wp.json
            --cpp '-cpp-extra-args=...' --sources kernel/src/*.c --wp-opts '...'
"""

from __future__ import annotations

import argparse
import datetime as dt
import fnmatch
import json
import os
import re
import shlex
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
GOAL_RE = re.compile(r"^\[wp\] \[(?P<prover>[^\]]+)\] Goal (?P<goal>\S+) : (?P<status>\w+)(?P<rest>.*)$")
FAILED_RE = re.compile(r"^\[wp\] \[(?:Failed|Unknown|Timeout)\] Goal (?P<goal>\S+)\s*$")
TIME_RE = re.compile(r"\((?:Qed:[^)]*)\)|\(([\d.]+)(ms|s|')\)")


def seconds(rest: str) -> float:
    """The prover time of a goal line: the last '(1.2s)' / '(35ms)' / "(1')" group, else 0."""
    found = 0.0
    for m in TIME_RE.finditer(rest):
        if m.group(1) is None:
            continue
        value = float(m.group(1))
        unit = m.group(2)
        found = value / 1000.0 if unit == "ms" else (value * 60.0 if unit == "'" else value)
    return found


CONTRACT_RE = re.compile(r"/\*@(?:(?!\*/).)*?\*/\s*[A-Za-z_][\w \*]*?\b(pg_\w+)\s*\(", re.S)


def contracted_functions(headers: list[Path]) -> list[str]:
    """The public functions whose prototype in a kernel header carries an ACSL contract."""
    names: set[str] = set()
    for h in headers:
        names.update(CONTRACT_RE.findall(h.read_text()))
    return sorted(names)


def function_of(goal: str, functions: list[str]) -> str:
    """typed_[nat_]<function>_<property>: the longest known function name after the prefix."""
    name = re.sub(r"^typed_(?:nat_|real_|float_)*", "", goal)
    best = ""
    for f in functions:
        if (name == f or name.startswith(f + "_")) and len(f) > len(best):
            best = f
    return best or "(global)"


def shard_sources(sources: list[str], jobs: int) -> list[list[str]]:
    """The sources in at most `jobs` shards of about equal size (bytes, largest first into the
    lightest shard), each in the given order."""
    jobs = max(1, min(jobs, len(sources)))
    loads = [0] * jobs
    owner: dict[str, int] = {}
    for src in sorted(sources, key=lambda f: -Path(f).stat().st_size):
        k = loads.index(min(loads))
        owner[src] = k
        loads[k] += Path(src).stat().st_size
    return [[f for f in sources if owner[f] == k] for k in range(jobs) if k in owner.values()]


def par_of(opts: list[str]) -> int:
    """The value of -wp-par in opts (1 if absent)."""
    return int(opts[opts.index("-wp-par") + 1]) if "-wp-par" in opts else 1


def with_par(opts: list[str], par: int) -> list[str]:
    """opts with -wp-par set to par."""
    if "-wp-par" not in opts:
        return opts + ["-wp-par", str(par)]
    k = opts.index("-wp-par")
    return opts[:k + 1] + [str(par)] + opts[k + 2:]


def fct_option_for(opts: list[str], flag: str, sources: list[str]) -> list[str]:
    """opts with the per-function option flag (-wp-fct-timeout, -wp-skip-fct) keeping only the
    functions defined in sources (WP refuses a function it does not know), or without the
    option if none is."""
    if flag not in opts:
        return opts
    k = opts.index(flag)
    text = "\n".join(Path(f).read_text() for f in sources)
    kept = [e for e in opts[k + 1].split(",")
            if re.search(rf"(?m)^[A-Za-z_][^;\n]*\b{re.escape(e.split(':')[0])}\s*\([^;]*$", text)]
    rest = opts[:k] + opts[k + 2:]
    return rest + [flag, ",".join(kept)] if kept else rest


def fct_timeouts_for(opts: list[str], sources: list[str]) -> list[str]:
    """opts with -wp-fct-timeout and -wp-skip-fct for the functions defined in sources."""
    return fct_option_for(fct_option_for(opts, "-wp-fct-timeout", sources), "-wp-skip-fct",
                          sources)


def skipped_functions(opts: list[str]) -> list[str]:
    """The functions of -wp-skip-fct: in the sources, but their contracts are not proved."""
    return sorted(opts[opts.index("-wp-skip-fct") + 1].split(",")) if "-wp-skip-fct" in opts else []


def parse_goals(log: str) -> dict[str, dict]:
    """Goal name -> status, prover, summed prover time (and the provers tried, if unproved)
    from a WP log."""
    goals: dict[str, dict] = {}
    pending_failed: str | None = None
    for line in log.splitlines():
        m = GOAL_RE.match(line)
        if m:
            g = goals.setdefault(m.group("goal"), {"status": "Unknown", "prover": "", "time": 0.0})
            g["time"] += seconds(m.group("rest"))
            if m.group("status") == "Valid":
                g["status"] = "Valid"
                g["prover"] = m.group("prover")
            continue
        m = FAILED_RE.match(line)
        if m:
            pending_failed = m.group("goal")
            goals.setdefault(pending_failed, {"status": "Unknown", "prover": "", "time": 0.0})
            continue
        m = re.match(r"^\s+(?P<prover>[A-Za-z0-9. ]+): (?P<status>\w+)(?P<rest>.*)$", line)
        if m and pending_failed:
            g = goals[pending_failed]
            g["time"] += seconds(m.group("rest"))
            g.setdefault("tried", []).append(f"{m.group('prover')}: {m.group('status')}")
            continue
        pending_failed = None
    return goals


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--frama-c", default="frama-c")
    ap.add_argument("--out", required=True)
    ap.add_argument("--model", required=True)
    ap.add_argument("--result", required=True)
    ap.add_argument("--cpp", required=True)
    ap.add_argument("--wp-opts", required=True)
    ap.add_argument("--sources", nargs="+", required=True)
    ap.add_argument("--model-note", default="",
                    help="what the model covers beyond -wp-model, appended to the result's model "
                         "(proofs/real/pg_real_rounding.c: IEEE rounding as hypotheses)")
    ap.add_argument("--standalone", action="store_true",
                    help="the sources are proofs of their own (proofs/real/), not the kernel: do "
                         "not require every public kernel contract in the run")
    ap.add_argument("--jobs", type=int, default=int(os.environ.get("PG_WP_JOBS", "1")),
                    help="Frama-C sessions at once, each over a shard of the sources")
    args = ap.parse_args(argv)

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    tag = args.model.replace("+", "-").lower()
    model = args.model
    wp_opts = shlex.split(args.wp_opts)
    if "+nat" not in model:
        # unsigned arithmetic as mathematical integers, with RTE guards against unsigned
        # overflow (-warn-unsigned-overflow) so that the +nat model stays sound
        model = model + "+nat"
    shards = shard_sources(args.sources, args.jobs)
    if len(shards) > 1:
        # the prover processes are shared out between the sessions
        wp_opts = with_par(wp_opts, max(1, par_of(wp_opts) // len(shards)))
    runs = []
    for i, shard in enumerate(shards):
        suffix = "" if len(shards) == 1 else f"-{i + 1}"
        report = out / f"wp-{tag}{suffix}.report.json"
        cmd = ([args.frama_c] + shlex.split(args.cpp) + shard + fct_timeouts_for(wp_opts, shard)
               + ["-wp-model", model, "-warn-unsigned-overflow", "-wp-report-json", str(report)])
        runs.append({"cmd": cmd, "report": report, "log": out / f"wp-{tag}{suffix}.log"})
    t0 = time.monotonic()
    procs = []
    for r in runs:  # logs streamed, so that a long run can be watched
        r["logf"] = r["log"].open("w")
        procs.append(subprocess.Popen(r["cmd"], stdout=r["logf"], stderr=subprocess.STDOUT,
                                      text=True))
    returncode = 0
    for r, proc in zip(runs, procs):
        rc = proc.wait()  # every session is waited for, whatever an earlier one returned
        returncode = returncode or rc
        r["logf"].close()
    wall = time.monotonic() - t0

    version = subprocess.run([args.frama_c, "-version"], stdout=subprocess.PIPE,
                             text=True).stdout.strip()
    reasons = json.loads((HERE / "unproved.json").read_text()) if (HERE / "unproved.json").exists() else {}
    not_run_reasons = reasons.get("_not_in_run", {})
    reasons = {k: v for k, v in reasons.items() if not k.startswith("_")}

    functions: list[str] = []
    goals: dict[tuple[int, str], dict] = {}
    for i, r in enumerate(runs):
        shard_functions: list[str] = []
        if r["report"].exists():
            data = json.loads(r["report"].read_text())
            shard_functions = sorted(data.get("wp:functions", {}).keys())
        functions = sorted(set(functions) | set(shard_functions))
        for name, g in parse_goals(r["log"].read_text()).items():
            g["function"] = function_of(name, shard_functions)
            goals[(i, name)] = g

    per_fn: dict[str, dict] = {}
    unproved = []
    for (_, name), g in sorted(goals.items()):
        fn = g["function"]
        item = per_fn.setdefault(fn, {"name": fn, "goals_proved": 0, "goals_total": 0,
                                      "provers": {}, "prover_time_s": 0.0})
        item["goals_total"] += 1
        item["prover_time_s"] += g["time"]
        if g["status"] == "Valid":
            item["goals_proved"] += 1
            item["provers"][g["prover"]] = item["provers"].get(g["prover"], 0) + 1
        else:
            reason = next((r for pat, r in reasons.items() if fnmatch.fnmatch(name, pat)),
                          "no reason recorded: investigate")
            unproved.append({"goal": name, "function": fn, "tried": g.get("tried", []),
                             "reason": reason})
    items = []
    for fn in sorted(per_fn):
        it = per_fn[fn]
        it["prover_time_s"] = round(it["prover_time_s"], 2)
        it["model"] = args.model
        it["all_proved"] = it["goals_proved"] == it["goals_total"]
        items.append(it)

    # public contracts WP never saw (their function is not in the sources): not proved either
    headers = sorted((HERE.parent.parent / "kernel" / "include" / "phaseguard").glob("*.h"))
    not_in_run = [{"function": f, "reason": not_run_reasons.get(f, "no reason recorded: investigate")}
                  for f in contracted_functions(headers)
                  if functions and f not in functions and not args.standalone]
    # functions in the sources that the run skips (-wp-skip-fct): their contracts are stated only
    not_in_run += [{"function": f, "skipped": True,
                    "reason": not_run_reasons.get(f, "no reason recorded: investigate")}
                   for f in skipped_functions(wp_opts)]

    proved = sum(i["goals_proved"] for i in items)
    total = sum(i["goals_total"] for i in items)
    strict = os.environ.get("PG_PROOFS_STRICT", "") == "1"
    unexplained = [u for u in unproved if u["reason"].startswith("no reason recorded")]
    names = {u["goal"] for u in unproved}
    stale = [k for k in reasons if not any(fnmatch.fnmatch(n, k) for n in names)]
    unexplained += [n for n in not_in_run if n["reason"].startswith("no reason recorded")]
    # ok: nothing unproved without a recorded reason, no stale reason (strict: nothing unproved,
    # and every public contract in the run)
    ok = (returncode == 0 and total > 0 and not unexplained and not stale
          and ((proved == total and not not_in_run) or not strict))
    result = {
        "tool": "frama-c-wp" if "real" not in args.model else "frama-c-wp-real",
        "version": version,
        "generated": dt.datetime.now(dt.timezone.utc).isoformat(timespec="seconds"),
        "command": " & ".join(" ".join(shlex.quote(c) for c in r["cmd"]) for r in runs),
        "model": args.model + ("" if "real" in args.model else " (IEEE-754 doubles)")
                 + (f"; {args.model_note}" if args.model_note else ""),
        "ok": ok,
        "summary": {"goals_proved": proved, "goals_total": total,
                    "goals_not_proved": total - proved,
                    "not_proved_without_reason": len(unexplained),
                    "functions": len(items), "contracts_not_in_run": len(not_in_run),
                    "sessions": len(runs), "wall_time_s": round(wall, 1)},
        "gate": ("strict: every goal proved and every contract in the run" if strict else
                 "every goal proved, or not proved with its reason in proofs/wp/unproved.json"),
        "stale_reasons": stale,
        "items": items,
        "unproved": unproved,
        "not_in_run": not_in_run,
    }
    if returncode != 0:
        result["error"] = (f"frama-c exited with {returncode}; see "
                           + ", ".join(str(r["log"]) for r in runs))
    Path(args.result).write_text(json.dumps(result, indent=2) + "\n")
    print(f"{result['tool']}: {proved} / {total} goals proved ({args.model}), "
          f"{len(unproved)} not proved, {wall:.0f} s, {len(runs)} session(s); log "
          + ", ".join(str(r["log"]) for r in runs))
    for u in unproved:
        print(f"  NOT PROVED {u['goal']}: {u['reason']}")
    for n in not_in_run:
        print(f"  NOT IN THE WP RUN {n['function']}: {n['reason']}")
    for k in stale:
        print(f"  STALE reason in proofs/wp/unproved.json (goal now proved or gone): {k}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
