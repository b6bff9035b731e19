"""The kernel code that the real-number proofs of proofs/real/ restate, and a fingerprint of it.

pg_real_blends.c, pg_real_skips.c, pg_real_scan.c and pg_real_rounding.c restate kernel lines as
definitions or hypotheses (a table next to each lemma, or the code restated); that they match is
checked by reading. This check makes the reading stick: it keeps a SHA-256 of each modelled function
and constant, comments and layout left out, in model_sources.json, and fails when one changes,
naming it. Then re-read the tables of the proofs against the new code, mend them, re-run `make
proofs-wp-real-blends proofs-wp-real-skips proofs-wp-real-scan proofs-wp-real-rounding`, and record
the new fingerprints with --update.

Usage: model_sources.py --check     exit 1 and list what changed, or was not found
       model_sources.py --update    rewrite model_sources.json from the sources
"""

from __future__ import annotations

import argparse
import hashlib
import json
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
RECORD = Path(__file__).resolve().parent / "model_sources.json"

# per source: the functions whose computed doubles the proofs restate
FUNCTIONS = {
    "kernel/src/pg_step.c": ["pair_distance", "offset_dot", "point_speed", "point_at_rest",
                             "maybe_closer", "orb_may_exceed", "point_reach", "pair_orb",
                             "pair_detail", "ssm_terms",
                             "ssm_reach", "scan_point", "scan_window", "window_all", "step_laws"],
    "kernel/src/pg_orb.c": ["pg_orb_ratio", "pg_orb_blend"],
    "kernel/src/pg_ssm.c": ["pg_ssm_speed_limit"],
    "kernel/src/pg_window.c": ["surface_distance", "psi_term", "sample_term", "psi_block",
                               "pg_window_psi", "pg_window_blend"],
    "kernel/src/pg_config.c": ["pg_check_window"],
    "kernel/src/pg_math.h": ["pg_norm2", "pg_dot3", "pg_dist2", "pg_min", "pg_max", "pg_clamp",
                             "pg_cos_blend"],
}
# per source: the constants folded into the proofs' exact doubles
DEFINES = {
    "kernel/src/pg_step.c": ["PG_SLACK", "PG_TINY", "PG_SQRT3_UP"],
    "kernel/include/phaseguard/pg_defaults.h": ["PG_MIN_DISTANCE", "PG_ALPHA_MIN",
                                                "PG_LIMIT_POSITION", "PG_LIMIT_SPEED",
                                                "PG_LIMIT_MARGIN"],
}
COMMENT_RE = re.compile(r"/\*.*?\*/|//[^\n]*", re.S)


def normalized(code: str) -> str:
    """The code without comments (ACSL annotations included) and with single spaces."""
    return " ".join(COMMENT_RE.sub(" ", code).split())


def function_text(source: str, name: str) -> str | None:
    """The definition of function name (its head and braced body), or None."""
    head = re.search(rf"^[A-Za-z][\w \t\*]*\b{re.escape(name)}\([^;{{]*?\)\s*\{{", source,
                     re.M | re.S)
    if head is None:
        return None
    depth = 0
    for i in range(head.end() - 1, len(source)):
        depth += {"{": 1, "}": -1}.get(source[i], 0)
        if depth == 0:
            break
    return source[head.start():i + 1]


def define_text(source: str, name: str) -> str | None:
    m = re.search(rf"^#define {re.escape(name)}\b[^\n]*", source, re.M)
    return m.group(0) if m else None


def fingerprints(read=lambda rel: (ROOT / rel).read_text()) -> dict[str, str | None]:
    """{"file:name": sha256 of the normalized text, or None when it is not found}."""
    out: dict[str, str | None] = {}
    for kinds, extract in ((FUNCTIONS, function_text), (DEFINES, define_text)):
        for rel, names in kinds.items():
            source = read(rel)
            for name in names:
                text = extract(source, name)
                out[f"{rel}:{name}"] = (None if text is None else
                                        hashlib.sha256(normalized(text).encode()).hexdigest())
    return out


def changed(now: dict[str, str | None], recorded: dict[str, str]) -> list[str]:
    """The names whose code is missing, new to the record, or differs from it."""
    return sorted(k for k in set(now) | set(recorded)
                  if now.get(k) is None or recorded.get(k) != now.get(k))


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    mode = ap.add_mutually_exclusive_group(required=True)
    mode.add_argument("--check", action="store_true")
    mode.add_argument("--update", action="store_true")
    args = ap.parse_args(argv)
    now = fingerprints()
    missing = sorted(k for k, v in now.items() if v is None)
    if missing:
        print("model-sources: not found in the sources: " + ", ".join(missing))
        return 1
    if args.update:
        RECORD.write_text(json.dumps(now, indent=1, sort_keys=True) + "\n")
        print(f"model-sources: {len(now)} fingerprints written to {RECORD.relative_to(ROOT)}")
        return 0
    diff = changed(now, json.loads(RECORD.read_text()))
    for k in diff:
        print(f"model-sources: CHANGED {k}: re-read the tables of proofs/real/ against it, "
              "re-run the real-number proofs, then model_sources.py --update")
    if not diff:
        print(f"model-sources: the {len(now)} kernel functions and constants the real-number "
              "proofs restate are unchanged")
    return 1 if diff else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
