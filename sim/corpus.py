"""The corpus of failing cases: one replayable JSON file per (scenario, law) whose run had a
violation (a robot-induced contact faster than v_safe). Replaying a file reruns the scenario
under its law and compares the outcome with the recorded one."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

from sim import scenarios

KIND = "phaseguard-sim-case"
DEFAULT_DIR = Path(__file__).resolve().parent / "corpus"
OUTCOME_KEYS = ("violations", "contacts", "worst_onset_speed", "worst_induced_speed",
                "max_contact_speed",
                "min_separation", "halts", "done", "progress")


def outcome(metrics: dict[str, Any]) -> dict[str, Any]:
    return {k: metrics[k] for k in OUTCOME_KEYS}


def write(directory: Path, scenario: dict[str, Any], law: str, metrics: dict[str, Any],
          source: str) -> Path:
    directory.mkdir(parents=True, exist_ok=True)
    sid = scenarios.scenario_id(scenario)
    path = directory / f"{law}-seed{scenario['seed']}-{sid[:8]}.json"
    doc = {"kind": KIND, "version": 1, "source": source, "law": law, "scenario": scenario,
           "outcome": outcome(metrics)}
    path.write_text(json.dumps(doc, indent=1, sort_keys=True) + "\n")
    return path


def load(path: Path) -> dict[str, Any]:
    doc = json.loads(Path(path).read_text())
    if doc.get("kind") != KIND:
        raise ValueError(f"{path}: not a {KIND} file")
    return doc


def files(directory: Path = DEFAULT_DIR) -> list[Path]:
    return sorted(Path(directory).glob("*.json"))


def same(a: Any, b: Any, rel: float = 1e-9) -> bool:
    if isinstance(a, float) or isinstance(b, float):
        return math.isclose(float(a), float(b), rel_tol=rel, abs_tol=1e-12)
    return a == b


# On a CPU other than the recording's, numpy's SIMD functions and OpenBLAS's kernels can differ in
# the last bit, and a contact amplifies that (seen: 2 of 212 cases, worst speeds 2e-6 and 4e-3
# apart, counts equal): counts must then match exactly, speeds and distances within this.
PORTABLE_REL = 1e-2


def match(want: dict[str, Any], got: dict[str, Any]) -> str:
    """'exact' (every value within 1e-9), 'close' (counts equal, floats within PORTABLE_REL) or
    'differs'."""
    if all(same(want[k], got[k]) for k in OUTCOME_KEYS):
        return "exact"
    if all(same(want[k], got[k], rel=PORTABLE_REL) for k in OUTCOME_KEYS):
        return "close"
    return "differs"


def rerun(path: Path) -> tuple[dict[str, Any], dict[str, Any]]:
    """(recorded outcome, replayed outcome) of a corpus file."""
    doc = load(path)
    return doc["outcome"], outcome(scenarios.run(doc["scenario"], doc["law"])["metrics"])


def replay(path: Path) -> tuple[bool, dict[str, Any], dict[str, Any]]:
    """(outcome reproduced, bit for bit or within PORTABLE_REL; recorded; replayed)."""
    want, got = rerun(path)
    return match(want, got) != "differs", want, got
