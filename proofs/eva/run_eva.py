"""Runs Frama-C/Eva over every harness proofs/eva/eva_*.c and writes proofs/results/eva.json.

For each harness, one Frama-C session analyses the kernel sources with the harness's main():
  - Eva with -warn-special-float none: the IEEE-754 semantics of C Annex F, so that NaN and
    +-Inf are values an input may hold; an alarm is then undefined behaviour (invalid memory
    access, uninitialised read, integer overflow, invalid shift, float-to-int conversion out of
    range, ...). The harness assertions (eva_checks.h) state the output properties: every gamma
    in [0, 1], Omega_star in [0, Omega], the phase in [0, 1], every reported number finite.
  - then -report-csv: the status of every property. Rows whose kind is an Eva alarm and whose
    status is not Valid are the open alarms; harness assertions must be Valid.
  - then metrics -metrics-eva-cover: the statements Eva found reachable per function; what it
    found unreachable under the harness (defensive code) is listed per function.
A third, informative pass of the validated-domain harness keeps -warn-special-float
non-finite and lists each operation where Eva cannot exclude an intermediate infinity or NaN
(it does not gate: the final guards make the outputs of these operations harmless, and the
other pass shows the outputs in range).

"ok" is true only when every open alarm and every unproved harness assertion is listed with its
reason in proofs/eva/known_alarms.json (PG_PROOFS_STRICT=1: only when there are none), and no
kernel ACSL property is Invalid. Eva reduces its states by the kernel's ACSL properties it cannot
establish (relational postconditions, loop invariants, call-site preconditions): each is listed
per harness as a hypothesis of the result (WP's to prove). The passes are independent Frama-C
sessions; --jobs (PG_EVA_JOBS) of them run at once.
"""

from __future__ import annotations

import argparse
import csv
import datetime as dt
import json
import os
import re
import shlex
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent
# property kinds that are ACSL annotations (not Eva alarms)
ACSL_KINDS = ("precondition", "postcondition", "assigns clause", "from clause", "user assertion",
              "loop invariant", "loop variant", "loop assigns", "termination clause",
              "exits clause", "complete behaviors", "disjoint behaviors", "user check",
              "lemma", "axiom", "check", "behavior", "reachability", "instance of")
HARNESSES = {
    "eva_valid.c": "(a) the whole validated domain: configuration within the validator's ranges, "
                   "counts within capacity, every measurement within its magnitude limit",
    "eva_any.c": "(b) any bit pattern (NaN, +-Inf, any finite value) in every measurement, "
                 "count, flag and enum; pg_step's configuration within the validator's ranges "
                 "(and, for the fail-safe gamma only, any bytes)",
}


STRICT = os.environ.get("PG_PROOFS_STRICT", "") == "1"
_known_path = HERE / "known_alarms.json"
KNOWN = {k: v for k, v in (json.loads(_known_path.read_text()).items()
                           if _known_path.exists() else []) if not k.startswith("_")}


def is_alarm(kind: str) -> bool:
    k = kind.lower()
    return not any(k.startswith(a) for a in ACSL_KINDS)


def run(cmd: list[str], log: Path) -> tuple[int, str, float]:
    t0 = time.monotonic()
    with log.open("w") as logf:  # streamed, so that a long run can be watched
        proc = subprocess.run(cmd, stdout=logf, stderr=subprocess.STDOUT, text=True, cwd=ROOT)
    return proc.returncode, log.read_text(), time.monotonic() - t0


def coverage(text: str) -> list[dict]:
    """'f: 4 stmts out of 10 (40.0%)' lines of -metrics-eva-cover."""
    rows = []
    for m in re.finditer(r"^\s+(\w+): (\d+) stmts out of (\d+) \(([\d.]+)%\)", text, re.M):
        rows.append({"function": m.group(1), "reached": int(m.group(2)),
                     "total": int(m.group(3))})
    return rows


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--frama-c", default="frama-c")
    ap.add_argument("--out", required=True)
    ap.add_argument("--result", required=True)
    ap.add_argument("--cpp", required=True)
    ap.add_argument("--sources", nargs="+", required=True)
    ap.add_argument("--eva-opts", default="-eva-precision 1 -eva-split-return auto "
                    "-eva-warn-undefined-pointer-comparison none")
    ap.add_argument("--wp-opts", default="")
    ap.add_argument("--jobs", type=int, default=int(os.environ.get("PG_EVA_JOBS", "1") or "1"),
                    help="Frama-C sessions run at once (PG_EVA_JOBS; one per core)")
    ap.add_argument("--no-informative", action="store_true",
                    help="skip the informative -warn-special-float non-finite pass")
    args = ap.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    version = subprocess.run([args.frama_c, "-version"], stdout=subprocess.PIPE,
                             text=True).stdout.strip()
    kernel = [s for s in args.sources]
    commands = []
    t_all = time.monotonic()
    passes = [(h, "none") for h in HARNESSES]
    if not args.no_informative:
        passes.append(("eva_valid.c", "non-finite"))

    def command(harness: str, special: str) -> tuple[str, list[str], Path]:
        name = harness[:-2] + ("" if special == "none" else "-strict")
        csv_path = out / f"{name}.csv"
        # paths relative to the repository root (the run's working directory)
        cmd = ([args.frama_c] + shlex.split(args.cpp) + kernel + [f"proofs/eva/{harness}"]
               + ["-eva"] + shlex.split(args.eva_opts) + ["-warn-special-float", special]
               + ["-then", "-report-csv", str(csv_path)]
               + ["-then", "-metrics", "-metrics-eva-cover"])
        return name, cmd, csv_path

    def one(pass_: tuple[str, str]) -> tuple[int, str, float]:
        name, cmd, csv_path = command(*pass_)
        if csv_path.exists():
            csv_path.unlink()
        return run(cmd, out / f"{name}.log")

    # independent Frama-C sessions: --jobs of them at a time (one per core)
    with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        runs = list(pool.map(one, passes))
    items = []
    for (harness, special), (rc, text, secs) in zip(passes, runs, strict=True):
        name, cmd, csv_path = command(harness, special)
        commands.append(" ".join(shlex.quote(c) for c in cmd))
        alarms, asserts, hyps = [], [], []
        if csv_path.exists():
            with csv_path.open() as f:
                for row in csv.DictReader(f, delimiter="\t"):
                    where = f"{row['file']}:{row['line']}"
                    if "FRAMAC_SHARE" in row["directory"]:
                        continue
                    if is_alarm(row["property kind"]):
                        if row["status"] != "Valid":
                            alarms.append({"where": where, "function": row["function"],
                                           "kind": row["property kind"],
                                           "property": row["property"],
                                           "status": row["status"]})
                    elif row["property kind"] == "user assertion" and "proofs/eva" in \
                            (row["directory"] + "/" + row["file"]):
                        asserts.append({"where": where, "property": row["property"],
                                        "status": row["status"]})
                    elif "proofs/eva" not in (row["directory"] + "/" + row["file"]) and \
                            row["status"] in ("Unknown", "Invalid"):
                        # a kernel contract, loop annotation or call-site precondition Eva
                        # could not establish: Eva reduces its states by it (a hypothesis of
                        # this result; WP's to prove, see wp.json)
                        hyps.append({"where": where, "function": row["function"],
                                     "kind": row["property kind"],
                                     "property": row["property"][:160],
                                     "status": row["status"]})
        for a in alarms:
            key = f"{harness[:-2]}|{a['where']}|{a['property']}"
            a["key"] = key
            a["reason"] = KNOWN.get(key, "")
        cov = coverage(text)
        dead = [c for c in cov if c["reached"] < c["total"]]
        unproved = [a for a in asserts if a["status"] != "Valid"]
        for a in unproved:
            a["key"] = f"{harness[:-2]}|{a['where']}|{a['property']}"
            a["reason"] = KNOWN.get(a["key"], "")
        gating = special == "none"
        item = {
            "name": name,
            "harness": f"proofs/eva/{harness}",
            "domain": HARNESSES[harness],
            "warn_special_float": special,
            "gating": gating,
            "frama_c_exit": rc,
            "time_s": round(secs, 1),
            "alarms": len(alarms),
            "alarm_list": alarms,
            "assertions_valid": len(asserts) - len(unproved),
            "assertions_total": len(asserts),
            "assertions_unproved": unproved,
            "functions_with_unreached_statements": dead,
            "hypotheses": len(hyps),
            "hypotheses_invalid": sum(1 for h in hyps if h["status"] == "Invalid"),
            "hypothesis_list": hyps,
            "ok": (rc == 0 and len(asserts) > 0 and
                   not any(h["status"] == "Invalid" for h in hyps) and
                   all(a["reason"] for a in alarms) and all(u.get("reason") for u in unproved)
                   and not (STRICT and (alarms or unproved))) if gating else True,
        }
        if not gating:
            item["note"] = ("informative: operations where Eva cannot exclude an intermediate "
                            "+-Inf/NaN on the validated domain; not an undefined behaviour")
        items.append(item)
        print(f"eva {name}: {len(alarms)} alarms, {len(asserts) - len(unproved)}/{len(asserts)} "
              f"harness assertions valid, {secs:.0f} s{'' if gating else ' (informative)'}")
        for a in alarms:
            print(f"  ALARM {a['where']} {a['function']}: {a['kind']}: {a['property']}")
        for a in unproved:
            print(f"  UNPROVED {a['where']}: {a['property']} ({a['status']})")
    gate = [i for i in items if i["gating"]]
    ok = all(i["ok"] for i in gate)
    # statements unreached even under harness (b) (any bit pattern in every input) are dead
    # defensive code: no input reaches them (coverage can only say the tests did not)
    any_item = next((i for i in gate if i["harness"].endswith("eva_any.c")), None)
    dead_any = [dict(c, unreached=c["total"] - c["reached"])
                for c in (any_item["functions_with_unreached_statements"] if any_item else [])]
    result = {
        "tool": "frama-c-eva",
        "version": version,
        "generated": dt.datetime.now(dt.UTC).isoformat(timespec="seconds"),
        "command": " ;; ".join(commands),
        "model": "Eva abstract interpretation, IEEE-754 doubles (C Annex F), libc/libm "
                 "contracts of Frama-C 25",
        "ok": ok,
        "summary": {"harnesses": len(gate),
                    "alarms": sum(i["alarms"] for i in gate),
                    "alarms_without_reason": sum(1 for i in gate for a in i["alarm_list"]
                                                 if not a["reason"]),
                    "assertions_valid": sum(i["assertions_valid"] for i in gate),
                    "assertions_total": sum(i["assertions_total"] for i in gate),
                    "hypotheses_kernel_acsl_unproved_by_eva": sum(i["hypotheses"] for i in gate),
                    "nonfinite_candidates_informative": sum(i["alarms"] for i in items
                                                            if not i["gating"]),
                    "wall_time_s": round(time.monotonic() - t_all, 1)},
        "hypotheses_note": ("Eva reduces its states by every ACSL property it evaluates, proved "
                            "or not: the kernel contracts, loop invariants and call-site "
                            "preconditions it could not establish (hypothesis_list per harness; "
                            "mostly relational ones, e.g. kappa_in <= kappa_out, or the ok <=> "
                            "valid postconditions of the validators) are hypotheses of this "
                            "result, for WP to prove (wp.json); an Invalid one fails the gate"),
        "dead_defensive_code": {
            "note": ("functions with statements Eva found unreachable under harness (b), any bit "
                     "pattern in every input: defensive code no input of the harness reaches "
                     "(harness (b) also passes NULL wherever a contract allows it); per "
                     "function, from -metrics-eva-cover (counts, not the statements); harness "
                     "(a) lists more: code reached only by invalid input"),
            "functions": dead_any},
        "items": items,
    }
    Path(args.result).write_text(json.dumps(result, indent=2) + "\n")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
