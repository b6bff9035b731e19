"""The corpus of failing cases: one replayable JSON file per (scenario, law) whose run had a
violation (a robot-induced contact faster than v_safe). Replaying a file reruns the scenario
under its law and compares the outcome with the recorded one: bit for bit where the file's
floating-point fingerprint (sim/cpu_fingerprint.py) is this machine's, within PORTABLE_REL where
it is another's or the file has none."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

from sim import cpu_fingerprint, scenarios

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
           "outcome": outcome(metrics), "fingerprint": cpu_fingerprint.current()}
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


def match(want: dict[str, Any], got: dict[str, Any], same_cpu: bool = False) -> str:
    """'exact' (every value within 1e-9), 'close' (counts equal, floats within PORTABLE_REL: a
    pass only when the recording's fingerprint is not this machine's) or 'differs'."""
    if all(same(want[k], got[k]) for k in OUTCOME_KEYS):
        return "exact"
    if not same_cpu and all(same(want[k], got[k], rel=PORTABLE_REL) for k in OUTCOME_KEYS):
        return "close"
    return "differs"


def same_cpu(doc: dict[str, Any]) -> bool:
    """True when the file was recorded (or stamped) with this machine's fingerprint."""
    return doc.get("fingerprint") == cpu_fingerprint.current()


def rerun(path: Path) -> tuple[dict[str, Any], dict[str, Any], bool]:
    """(recorded outcome, replayed outcome, recorded with this machine's fingerprint)."""
    doc = load(path)
    got = outcome(scenarios.run(doc["scenario"], doc["law"])["metrics"])
    return doc["outcome"], got, same_cpu(doc)


def replay(path: Path) -> tuple[bool, dict[str, Any], dict[str, Any]]:
    """(outcome reproduced: bit for bit on the recording's fingerprint, else within
    PORTABLE_REL; recorded; replayed)."""
    want, got, here = rerun(path)
    return match(want, got, here) != "differs", want, got


def stamp(path: Path) -> None:
    """Records this machine's fingerprint in the file (only after it replayed bit for bit here:
    from then on a replay here must be exact)."""
    doc = load(path)
    doc["fingerprint"] = cpu_fingerprint.current()
    Path(path).write_text(json.dumps(doc, indent=1, sort_keys=True) + "\n")
