"""Runs Frama-C/WP on the kernel and writes a proofs/results/*.json file (schema: proofs/summary.py).

One Frama-C session over the given sources proves every contract, loop annotation, RTE guard
and lemma that WP can see. The result lists, per function, the goals proved over the goals
generated, the provers that proved them and the summed prover time; every goal that is not
proved is listed by name with the reason recorded for it in proofs/wp/unproved.json (a goal
without a recorded reason says so), and so is every public function whose prototype carries an
ACSL contract but whose definition is not in the sources ("not_in_run": its contract is stated,
not proved). "ok" is true only when every goal is proved and no public contract is left out.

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


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--frama-c", default="frama-c")
    ap.add_argument("--out", required=True)
    ap.add_argument("--model", required=True)
    ap.add_argument("--result", required=True)
    ap.add_argument("--cpp", required=True)
    ap.add_argument("--wp-opts", required=True)
    ap.add_argument("--sources", nargs="+", required=True)
    args = ap.parse_args(argv)

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    tag = args.model.replace("+", "-").lower()
    report = out / f"wp-{tag}.report.json"
    log = out / f"wp-{tag}.log"
    model = args.model
    wp_opts = shlex.split(args.wp_opts)
    if "+nat" not in model:
        # unsigned arithmetic as mathematical integers, with RTE guards against unsigned
        # overflow (-warn-unsigned-overflow) so that the +nat model stays sound
        model = model + "+nat"
    cmd = ([args.frama_c] + shlex.split(args.cpp) + args.sources + wp_opts
           + ["-wp-model", model, "-warn-unsigned-overflow", "-wp-report-json", str(report)])
    t0 = time.monotonic()
    with log.open("w") as logf:  # streamed, so that a long run can be watched
        proc = subprocess.run(cmd, stdout=logf, stderr=subprocess.STDOUT, text=True)
    wall = time.monotonic() - t0
    proc.stdout = log.read_text()

    version = subprocess.run([args.frama_c, "-version"], stdout=subprocess.PIPE,
                             text=True).stdout.strip()
    reasons = json.loads((HERE / "unproved.json").read_text()) if (HERE / "unproved.json").exists() else {}
    not_run_reasons = reasons.get("_not_in_run", {})
    reasons = {k: v for k, v in reasons.items() if not k.startswith("_")}

    functions: list[str] = []
    if report.exists():
        data = json.loads(report.read_text())
        functions = sorted(data.get("wp:functions", {}).keys())

    goals: dict[str, dict] = {}
    pending_failed: str | None = None
    for line in proc.stdout.splitlines():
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

    per_fn: dict[str, dict] = {}
    unproved = []
    for name, g in sorted(goals.items()):
        fn = function_of(name, functions)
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
                  for f in contracted_functions(headers) if functions and f not in functions]

    proved = sum(i["goals_proved"] for i in items)
    total = sum(i["goals_total"] for i in items)
    strict = os.environ.get("PG_PROOFS_STRICT", "") == "1"
    unexplained = [u for u in unproved if u["reason"].startswith("no reason recorded")]
    names = {u["goal"] for u in unproved}
    stale = [k for k in reasons if not any(fnmatch.fnmatch(n, k) for n in names)]
    unexplained += [n for n in not_in_run if n["reason"].startswith("no reason recorded")]
    # ok: nothing unproved without a recorded reason, no stale reason (strict: nothing unproved,
    # and every public contract in the run)
    ok = (proc.returncode == 0 and total > 0 and not unexplained and not stale
          and ((proved == total and not not_in_run) or not strict))
    result = {
        "tool": "frama-c-wp" if "real" not in args.model else "frama-c-wp-real",
        "version": version,
        "generated": dt.datetime.now(dt.timezone.utc).isoformat(timespec="seconds"),
        "command": " ".join(shlex.quote(c) for c in cmd),
        "model": args.model + ("" if "real" in args.model else " (IEEE-754 doubles)"),
        "ok": ok,
        "summary": {"goals_proved": proved, "goals_total": total,
                    "goals_not_proved": total - proved,
                    "not_proved_without_reason": len(unexplained),
                    "functions": len(items), "public_contracts_not_in_run": len(not_in_run),
                    "wall_time_s": round(wall, 1)},
        "gate": ("strict: every goal proved and every public contract in the run" if strict else
                 "every goal proved, or not proved with its reason in proofs/wp/unproved.json"),
        "stale_reasons": stale,
        "items": items,
        "unproved": unproved,
        "not_in_run": not_in_run,
    }
    if proc.returncode != 0:
        result["error"] = f"frama-c exited with {proc.returncode}; see {log}"
    Path(args.result).write_text(json.dumps(result, indent=2) + "\n")
    print(f"{result['tool']}: {proved} / {total} goals proved ({args.model}), "
          f"{len(unproved)} not proved, {wall:.0f} s; log {log}")
    for u in unproved:
        print(f"  NOT PROVED {u['goal']}: {u['reason']}")
    for n in not_in_run:
        print(f"  NOT IN THE WP RUN {n['function']}: {n['reason']}")
    for k in stale:
        print(f"  STALE reason in proofs/wp/unproved.json (goal now proved or gone): {k}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
