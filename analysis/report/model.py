"""The evidence document: requirements judged against artefacts, the trace in both directions,
the failures and gaps first. ``build()`` returns the dict written as evidence.json and rendered
as report.html; nothing in it is computed by the renderers.
"""

from __future__ import annotations

import fnmatch
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from analysis.report import checks, collect, params
from analysis.report.checks import FAIL, MISSING, PASS

SCHEMA = "phaseguard-evidence/1"
ORDER = {FAIL: 0, MISSING: 1, PASS: 2}


def judge(ev: dict[str, Any], a: collect.Artefact | None,
          settings: dict[str, Any]) -> checks.Outcome:
    """One piece of evidence against its artefact."""
    if a is None:
        return checks.Outcome(MISSING, f"unknown artefact {ev.get('artefact')!r}")
    if a.state == "malformed":
        return checks.Outcome(FAIL, a.reason)
    if a.state != "present":
        return checks.Outcome(MISSING, a.reason)
    rec = a.step_record or {}
    if a.format == "step":
        ok = rec.get("status") == "ok"
        why = "" if ok else f" (exit {rec.get('returncode')}; {rec.get('log')})"
        return checks.Outcome(PASS if ok else FAIL,
                              f"step {a.step} ended {rec.get('status')} in {rec.get('seconds')} s"
                              + why)
    if a.format == "proof-result":
        want = ev.get("model", "")
        if want and want.lower() not in str(a.data.get("model", "")).lower():
            return checks.Outcome(FAIL, f"{a.path} is on the model {a.data.get('model')!r}, "
                                  f"not {want!r}: not evidence for this claim")
        return checks.judge_proof(a.data, list(ev.get("select", [])))
    if a.format == "junit":
        return checks.judge_junit(a.data, list(ev.get("select", [])))
    if a.format == "log" and rec.get("status") != "ok":
        return checks.Outcome(FAIL, f"step {a.step} ended {rec.get('status')} "
                              f"(exit {rec.get('returncode')}; {rec.get('log')})")
    out = checks.judge_json(a.data, list(ev.get("expect", [])), settings)
    if rec.get("status") not in (None, "ok") and out.status == PASS:
        return checks.Outcome(FAIL, f"step {a.step} ended {rec['status']}, so its output is not "
                              f"evidence ({rec.get('log')}); {out.detail}", out.observed)
    return out


def changed_kernel(settings: dict[str, Any]) -> list[str]:
    """The [kernel] parameters that differ from the built-in default (the paper's)."""
    return [p["name"] for p in params.table({"kernel": settings["kernel"]}, Path("."))
            if not p["is_default"]]


def _requirements(reqs: dict[str, Any], arts: dict[str, collect.Artefact],
                  settings: dict[str, Any]) -> list[dict[str, Any]]:
    values = {**settings.get("robot", {}), **settings["kernel"]}
    changed = changed_kernel(settings)
    out = []
    for r in reqs["requirement"]:
        evidence = []
        for ev in r.get("evidence", []):
            a = arts.get(ev["artefact"])
            if ev.get("default_only") and changed:
                # the part analyses the paper's parameter sets, not this configuration
                o = checks.Outcome(MISSING, f"{ev['artefact']} covers the default (paper's) "
                                   f"parameters only; [kernel] differs in {', '.join(changed)}")
            else:
                o = judge(ev, a, settings)
            evidence.append({"method": ev["method"], "artefact": ev["artefact"],
                             "artefact_title": a.title if a else ev["artefact"],
                             "path": a.path if a else "", "origin": a.origin if a else "",
                             "claim": ev.get("claim", ""), "select": ev.get("select", []),
                             "expect": ev.get("expect", []), "status": o.status,
                             "default_only": bool(ev.get("default_only")),
                             "detail": o.detail, "observed": o.observed})
        statuses = [e["status"] for e in evidence] or [MISSING]
        status = min(statuses, key=ORDER.__getitem__)
        out.append({"id": r["id"], "title": r["title"],
                    "statement": " ".join(r["statement"].split()),
                    "laws": r.get("laws", []),
                    "parameters": {p: values.get(p, "(not a parameter)")
                                   for p in r.get("parameters", [])},
                    "status": status, "evidence": evidence,
                    "reasons": [f"{e['method']} / {e['artefact']}: {e['status']}: {e['detail']}"
                                for e in evidence if e["status"] != PASS]})
    return out


def _artefacts(arts: dict[str, collect.Artefact],
               reqs: list[dict[str, Any]]) -> list[dict[str, Any]]:
    rows = []
    for a in arts.values():
        used = [(r["id"], e["status"]) for r in reqs for e in r["evidence"]
                if e["artefact"] == a.id]
        rows.append({"id": a.id, "title": a.title, "format": a.format, "step": a.step,
                     "path": a.path, "state": a.state, "origin": a.origin, "reason": a.reason,
                     "sha256": a.sha256, "copy": a.extra.get("copy", ""),
                     "requirements": [u[0] for u in used],
                     "results": {rid: st for rid, st in used},
                     "ok": _artefact_ok(a)})
    return rows


def _artefact_ok(a: collect.Artefact) -> bool | None:
    """The artefact's own verdict where it states one (proof results, JUnit totals, steps)."""
    if a.state != "present":
        return None
    if a.format == "proof-result":
        return a.data.get("ok") is True and all(checks.item_ok(i) for i in a.data["items"])
    if a.format == "junit":
        return a.data["failures"] == 0 and a.data["errors"] == 0
    rec = a.step_record or {}
    if a.format in ("step", "log"):
        return rec.get("status") == "ok"
    return rec.get("status") == "ok"


def _other_failures(arts: dict[str, collect.Artefact], reqs: list[dict[str, Any]],
                    records: dict[str, dict[str, Any]]) -> list[str]:
    """Failures no requirement accounts for: failed steps, tests, proof results nobody cites."""
    out = []
    cited = {e["artefact"] for r in reqs for e in r["evidence"]}
    for a in arts.values():
        if a.id not in cited and _artefact_ok(a) is False:
            out.append(f"{a.id} ({a.path}) is not ok and no requirement cites it")
    for name, rec in records.items():
        if rec["status"] in ("failed", "timeout", "error"):
            out.append(f"step {name} ended {rec['status']} (exit {rec.get('returncode')}; "
                       f"log {rec.get('log')}){': ' + rec['note'] if rec.get('note') else ''}")
    for a in arts.values():
        if a.format != "junit" or a.state != "present":
            continue
        patterns = [p for r in reqs for e in r["evidence"] if e["artefact"] == a.id
                    for p in e["select"]]
        for c in a.data["cases"]:
            if c["outcome"] in ("failed", "error") and not any(
                    fnmatch.fnmatchcase(c["name"], p) for p in patterns):
                out.append(f"test {c['name']} ({a.path}) {c['outcome']} and no requirement "
                           f"selects it: {c['message'][:120]}")
    return out


def _id_order(r: dict[str, Any]) -> tuple[int, str, int]:
    """SR-, then VO-, then VAL- requirements, each by number."""
    prefix, _, num = r["id"].partition("-")
    rank = {"SR": 0, "VO": 1, "VAL": 2}.get(prefix, 3)
    return rank, prefix, int(num) if num.isdigit() else 0


def build(*, settings: dict[str, Any], root: Path, out: Path, records: dict[str, dict[str, Any]],
          mode: str, argv: list[str], provenance: dict[str, Any],
          requirements: dict[str, Any] | None = None) -> dict[str, Any]:
    """The whole evidence document."""
    reqs_data = requirements or collect.load_requirements()
    arts = collect.collect(reqs_data, out, root, settings, records)
    collect.snapshot(arts, out)
    reqs = sorted(_requirements(reqs_data, arts, settings), key=_id_order)
    counts = {s: sum(r["status"] == s for r in reqs) for s in (PASS, FAIL, MISSING)}
    others = _other_failures(arts, reqs, records)
    verdict = "FAIL" if counts[FAIL] or others else "INCOMPLETE" if counts[MISSING] else "PASS"
    attention = sorted((r for r in reqs if r["status"] != PASS),
                       key=lambda r: (ORDER[r["status"]], r["id"]))
    return {
        "schema": SCHEMA,
        "generated": datetime.now(UTC).isoformat(timespec="seconds"),
        "mode": mode,
        "command": argv,
        "verdict": verdict,
        "summary": {"requirements": len(reqs), **counts, "other_failures": len(others)},
        "attention": [{"id": r["id"], "title": r["title"], "status": r["status"],
                       "reasons": r["reasons"]} for r in attention],
        "other_failures": others,
        "config": settings,
        "parameters": params.table(settings, root),
        "requirements": reqs,
        "artefacts": _artefacts(arts, reqs),
        "steps": list(records.values()),
        "data": {a.id: a.data for a in arts.values() if a.state in ("present", "stale")
                 and a.format != "step"},
        "figures": figures(out, records),
        "provenance": provenance,
    }


# the folders (under --out) whose PNG figures the report embeds, by the step that writes them
FIGURE_DIRS = {"demo": "demo", "sim-experiments": "sim-experiments", "reach": "reach",
               "fuzz": "fuzz", "bench": "bench"}


def figures(out: Path, records: dict[str, dict[str, Any]]) -> list[dict[str, str]]:
    """PNG figures written by the steps of this report (their folders are emptied before)."""
    rows = []
    for step, folder in FIGURE_DIRS.items():
        rec = records.get(step)
        if rec is None or rec["status"] in ("skipped", "unavailable"):
            continue
        for f in sorted((out / folder).rglob("*.png")):
            rows.append({"section": step, "path": str(f.relative_to(out)),
                         "title": f.stem.replace("_", " ")})
    return rows
