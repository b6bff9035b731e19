"""Checks that WP does NOT prove a lemma of proofs/real/pg_real_blends.c once its law is broken
on purpose, and records the outcome in the result file of make proofs-wp-real-blends.

A contradiction among the trusted axioms (PgCos, PgQuot) would make every lemma provable, the
broken ones included; so would a lemma that holds whatever the law. Each case replaces a piece
of a logic definition (the blend rising as 1 - cos becomes 1 + cos, falling; the ramp's
normalised argument loses its offset) and runs WP, without the cache, on the lemma the change
falsifies first: it must stay unproved (WP assumes every earlier lemma when it proves a later
one, proved or not, so the run covers the whole file and looks at that lemma). The result
file's "ok" becomes false otherwise.

Usage: check_broken.py --frama-c frama-c --source proofs/real/pg_real_blends.c --out build/frama
                       --result proofs/results/wp_real_blends.json --wp-opts '...'
"""

from __future__ import annotations

import argparse
import json
import re
import shlex
import subprocess
import sys
from pathlib import Path

# (name, text replaced, replacement, lemma that must then stay unproved)
CASES = [
    (
        "blend falling (1 + cos)",
        "0.5 * (1.0 - cos_pi_t(t))",
        "0.5 * (1.0 + cos_pi_t(t))",
        "raw_mono",
    ),
    (
        "ramp argument without its offset",
        "r_cos_blend(r_quot(x - lo, hi - lo))",
        "r_cos_blend(r_quot(x, hi - lo))",
        "ramp_is_blend",
    ),
]
PROVED_RE = re.compile(r"Proved goals:\s+(\d+)\s*/\s*(\d+)")


def run_case(frama_c: str, source: Path, out: Path, wp_opts: list[str], case: tuple) -> dict:
    name, old, new, lemma = case
    text = source.read_text()
    if old not in text:
        return {
            "name": f"broken: {name}",
            "ok": False,
            "lemma": lemma,
            "error": f"the text to break ({old!r}) is not in {source}",
        }
    broken = out / f"broken-{lemma}.c"
    broken.write_text(text.replace(old, new))
    cmd = [frama_c, str(broken), "-wp-model", "Typed+real", *wp_opts, "-wp-cache", "none"]
    log = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True).stdout
    m = PROVED_RE.search(log)
    goal = re.search(rf"Goal typed_real_lemma_{lemma} : (\w+)", log)
    # a goal not proved appears as "[Failed] Goal ..." (every prover tried) or with its status
    failed = re.search(rf"\[(?:Failed|Unknown|Timeout)\] Goal typed_real_lemma_{lemma}\b", log)
    proved = goal is not None and goal.group(1) == "Valid" and failed is None
    return {
        "name": f"broken: {name}",
        "lemma": lemma,
        "lemma_proved": proved,
        "goals_proved": int(m.group(1)) if m else -1,
        "goals_total": int(m.group(2)) if m else -1,
        "ok": m is not None and (goal is not None or failed is not None) and not proved,
        "expect": "lemma not proved",
    }


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--frama-c", default="frama-c")
    ap.add_argument("--source", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--result", required=True)
    ap.add_argument("--wp-opts", required=True)
    args = ap.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    # the cache options are the case's own (none): drop those of the gated run
    opts = shlex.split(args.wp_opts)
    keep: list[str] = []
    skip = 0
    for o in opts:
        if skip:
            skip -= 1
            continue
        if o in ("-wp-cache", "-wp-cache-dir"):
            skip = 1
            continue
        keep.append(o)
    checks = [run_case(args.frama_c, Path(args.source), out, keep, c) for c in CASES]
    result_path = Path(args.result)
    result = json.loads(result_path.read_text())
    result["items"] = [i for i in result["items"] if not i["name"].startswith("broken: ")] + checks
    result["broken_checks"] = len(checks)
    result["ok"] = bool(result["ok"]) and all(c["ok"] for c in checks)
    result_path.write_text(json.dumps(result, indent=2) + "\n")
    for c in checks:
        print(
            f"  {'ok  ' if c['ok'] else 'FAIL'} {c['name']}: {c['lemma']} "
            f"{'proved' if c.get('lemma_proved') else 'not proved'} (expected: not proved); "
            f"{c.get('goals_proved', '?')} / {c.get('goals_total', '?')} goals of the copy"
        )
    return 0 if result["ok"] else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
