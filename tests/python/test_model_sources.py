"""The fingerprints of the kernel code that the real-number proofs restate (proofs/real/).

The hypotheses of pg_real_skips.c and pg_real_rounding.c restate kernel lines; model_sources.py
records a fingerprint of each modelled function and constant, so that a change to one of them
fails here until the proofs' tables are re-read against it. Checked: the record matches the
tree; a changed operation in a modelled function is caught and named; a comment is not a change.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "proofs" / "real"))
import model_sources as ms  # noqa: E402


def edited(rel: str, old: str, new: str):
    """A reader of the sources with one replacement in file rel."""
    def read(path: str) -> str:
        text = (ROOT / path).read_text()
        if path == rel:
            assert old in text, old
            text = text.replace(old, new, 1)
        return text
    return read


def test_record_matches_the_sources() -> None:
    now = ms.fingerprints()
    assert all(v is not None for v in now.values()), [k for k, v in now.items() if v is None]
    assert ms.changed(now, json.loads(ms.RECORD.read_text())) == []


def test_a_changed_operation_is_caught() -> None:
    read = edited("kernel/src/pg_step.c", "const double w = reach * (1.0 + PG_SLACK);",
                  "const double w = reach;")
    assert ms.changed(ms.fingerprints(read), ms.fingerprints()) == [
        "kernel/src/pg_step.c:maybe_closer"]


def test_a_changed_constant_is_caught() -> None:
    read = edited("kernel/include/phaseguard/pg_defaults.h", "#define PG_ALPHA_MIN 1.0e-6",
                  "#define PG_ALPHA_MIN 1.0e-60")
    assert ms.changed(ms.fingerprints(read), ms.fingerprints()) == [
        "kernel/include/phaseguard/pg_defaults.h:PG_ALPHA_MIN"]


def test_a_comment_is_not_a_change() -> None:
    read = edited("kernel/src/pg_ssm.c", "    double v = 0.0;\n",
                  "    double v = 0.0; /* a note */\n    // another\n")
    assert ms.changed(ms.fingerprints(read), ms.fingerprints()) == []
