"""The report's result sections, one per method: proofs, MISRA, coverage, tests, fuzz,
reachability, benchmark, the paper's experiments. Each shows the artefact's own figures and
says MISSING, with the reason, where the artefact is not there.
"""

from __future__ import annotations

import re
import subprocess
from pathlib import Path
from typing import Any

from analysis.report.checks import item_ok
from analysis.report.html import badge, esc, generic, image, kv, table

PROOF_KEYS = ("tool", "version", "generated", "model", "command", "ok")


def _art(doc: dict[str, Any], aid: str) -> dict[str, Any] | None:
    return next((a for a in doc["artefacts"] if a["id"] == aid), None)


def _missing(a: dict[str, Any] | None, what: str) -> str:
    why = a["reason"] if a else "no such artefact is defined"
    return f'<p>{badge("MISSING")} {esc(what)}: {esc(why)}</p>'


def _origin(a: dict[str, Any]) -> str:
    state = "" if a["state"] == "present" else f' {badge(a["state"].upper())} {esc(a["reason"])}'
    return (f'<p class="note"><code>{esc(a["path"])}</code> &mdash; {esc(a["origin"])}{state}'
            f'; sha256 <span class="mono">{esc(a["sha256"][:16])}</span></p>')


def _figures(doc: dict[str, Any], out: Path, section: str) -> str:
    return "".join(image(out / f["path"], f["title"]) for f in doc["figures"]
                   if f["section"] == section)


def _proof_file(doc: dict[str, Any], a: dict[str, Any]) -> str:
    data = doc["data"].get(a["id"])
    if data is None:
        return f"<h3>{esc(a['title'])}</h3>" + _missing(a, a["path"])
    ok = data.get("ok") is True and all(item_ok(i) for i in data.get("items", []))
    head = {k: data.get(k) for k in PROOF_KEYS if k in data}
    extra = {k: v for k, v in data.items() if k not in (*PROOF_KEYS, "summary", "items")}
    items = sorted(data.get("items", []), key=item_ok)
    model = str(data.get("model", "")).lower()
    warn = ""
    if "rounding stated as a hypothesis" in model:
        warn = ("<p><b>Real-number model with each operation's IEEE-754 rounding stated as a "
                "hypothesis: evidence about doubles under that rounding model (its hypotheses "
                "restate the kernel's lines by hand), not WP on the float model.</b></p>")
    elif "real" in model:
        warn = ("<p><b>Real-number model: rounding is ignored. This is not evidence about the "
                "floating-point kernel.</b></p>")
    return (f"<h3>{esc(data.get('tool', a['id']))} {badge('PASS' if ok else 'FAIL')}</h3>"
            + _origin(a) + warn + kv(head) + "<h4>summary</h4>" + kv(data.get("summary", {}))
            + (generic(extra, 1) if extra else "")
            + f"<h4>items ({len(items)}; not ok first)</h4>" + generic(items, 1))


def proofs(doc: dict[str, Any], out: Path) -> str:
    arts = [a for a in doc["artefacts"] if a["format"] == "proof-result" and a["id"] != "misra"
            and a["id"] != "coverage"]
    return ('<h2 id="proofs">Proofs and static analysis</h2><p class="note">Frama-C Eva/WP '
            "(goals, provers, times, model, trusted base, alarms as each result file states "
            "them), compiler analyzers, stack usage.</p>"
            + "".join(_proof_file(doc, a) for a in arts))


def _deviations(root_text: str) -> list[list[str]]:
    rows = []
    for line in root_text.splitlines():
        m = re.match(r"^\|\s*(D\d+)\s*\|(.*)\|\s*$", line)
        if m:
            rows.append([m.group(1)] + [c.strip() for c in m.group(2).split("|")])
    return rows


def misra(doc: dict[str, Any], out: Path, root: Path) -> str:
    a = _art(doc, "misra")
    head = '<h2 id="misra">MISRA C:2012 findings and deviations</h2>'
    if a is None or doc["data"].get("misra") is None:
        return head + _missing(a, "MISRA result")
    data = doc["data"]["misra"]
    findings = [i for i in data.get("items", []) if "rule" in i and not i.get("deviation")]
    others = [i for i in data.get("items", []) if "rule" not in i]
    per_dev: dict[str, int] = {}
    for i in data.get("items", []):
        if i.get("deviation"):
            per_dev[i["deviation"]] = per_dev.get(i["deviation"], 0) + 1
    try:
        devs = _deviations((root / "proofs" / "misra-deviations.md").read_text())
    except OSError:
        devs = []
    dev_rows = [[esc(d[0]), esc(d[1]), esc(d[2]), esc(per_dev.get(d[0], 0)),
                 esc(d[-1][:400])] for d in devs]
    return (head + _origin(a) + kv(data.get("summary", {}))
            + f"<h3>Findings without a deviation ({len(findings)})</h3>"
            + (generic(findings, 1) if findings else "<p>none</p>")
            + (f"<h3>Deviation rows and self-tests ({len(others)})</h3>" + generic(others, 1)
               if others else "")
            + "<h3>Deviations (proofs/misra-deviations.md)</h3>"
            + (table(["id", "rule", "category", "findings covered", "reason"], dev_rows)
               if dev_rows else "<p>no deviation table found</p>"))


def coverage(doc: dict[str, Any], out: Path) -> str:
    a = _art(doc, "coverage")
    head = '<h2 id="coverage">Coverage (lines, branches, MC/DC)</h2>'
    if a is None or doc["data"].get("coverage") is None:
        return head + _missing(a, "coverage result")
    return head + _proof_file(doc, a)


def tests(doc: dict[str, Any], out: Path) -> str:
    parts = ['<h2 id="tests">Tests and property tests</h2>']
    for a in (x for x in doc["artefacts"] if x["format"] in ("junit", "step")
              and x["step"].startswith("tests")):
        parts.append(f"<h3>{esc(a['title'])}</h3>")
        data = doc["data"].get(a["id"])
        if a["state"] != "present":
            parts.append(_missing(a, a["title"]))
            continue
        parts.append(_origin(a))
        if data is None:  # a step without its own report: its exit status
            rec = next((s for s in doc["steps"] if s["name"] == a["step"]), {})
            parts.append(kv({"status": rec.get("status"), "exit": rec.get("returncode"),
                             "seconds": rec.get("seconds"), "log": rec.get("log")}))
            continue
        totals = {k: data[k] for k in ("tests", "passed", "failures", "errors", "skipped", "time")}
        parts.append(kv({**totals, **data.get("properties", {})}))
        bad = [c for c in data["cases"] if c["outcome"] in ("failed", "error")]
        if bad:
            parts.append("<h4>failed</h4>" + table(
                ["test", "outcome", "message"],
                [[esc(c["name"]), badge("FAIL"), esc(c["message"])] for c in bad]))
        by_module: dict[str, list[int]] = {}
        for c in data["cases"]:
            m = c["name"].split("::")[0]
            row = by_module.setdefault(m, [0, 0, 0, 0])
            row[0] += 1
            row[{"passed": 1, "skipped": 3}.get(c["outcome"], 2)] += 1
        parts.append("<h4>by module</h4>" + table(
            ["module", "tests", "passed", "failed", "skipped"],
            [[esc(m), *map(esc, r)] for m, r in sorted(by_module.items())]))
    rec = next((s for s in doc["steps"] if s["name"] == "tests-py"), None)
    if rec:
        parts.append(f'<p class="note">pytest command: <code>{esc(" ".join(rec["command"]))}'
                     f"</code>; seed, cases per random test and Hypothesis profile as the run "
                     f"printed them: <code>{esc(_seed_line(out, rec))}</code></p>")
    return "".join(parts)


def _seed_line(out: Path, rec: dict[str, Any]) -> str:
    """The 'phaseguard: PG_TEST_SEED=... PG_TEST_COUNT=... profile=...' header of the pytest log."""
    try:
        text = (out / rec["log"]).read_text(errors="replace") if rec.get("log") else ""
    except OSError:
        text = ""
    m = re.search(r"PG_TEST_SEED=\S+ PG_TEST_COUNT=\S+ profile=\S+", text)
    return m.group(0) if m else "not printed in the log (see tests/python/conftest.py)"


def _json_section(doc: dict[str, Any], out: Path, aid: str, sid: str, title: str,
                  intro: str) -> str:
    a = _art(doc, aid)
    head = f'<h2 id="{sid}">{esc(title)}</h2><p class="note">{esc(intro)}</p>'
    if a is None or doc["data"].get(aid) is None:
        return head + _missing(a, title) + _figures(doc, out, sid)
    return head + _origin(a) + generic(doc["data"][aid]) + _figures(doc, out, sid)


FUZZ_COLS = ["cases", "cases_with_contact", "contacts", "cases_violating", "worst_contact_speed",
             "min_separation", "median_min_separation", "median_time_ratio", "halts",
             "deadlocks", "unneeded_braking", "cases_with_faults"]
BASELINES = {"rsz": "baseline (paper's RSZ)", "none": "unmodulated reference"}


def _git_tracked(root: Path, folder: str) -> set[str]:
    try:
        p = subprocess.run(["git", "ls-files", "--", folder], cwd=root, capture_output=True,
                           text=True, timeout=20)
    except (OSError, subprocess.TimeoutExpired):
        return set()
    return {Path(line).name for line in p.stdout.splitlines()}


def fuzz(doc: dict[str, Any], out: Path, root: Path) -> str:
    data = doc["data"].get("fuzz")
    if not isinstance(data, dict) or "laws" not in data:
        return _json_section(doc, out, "fuzz", "fuzz", "Simulation fuzzing", "cases, seeds, "
                             "contacts, worst contact speed, minimum separation, corpus")
    a = _art(doc, "fuzz")
    rec = next((s for s in doc["steps"] if s["name"] == "fuzz"), {})
    rows = [[esc(law) + (f'<br><span class="note">{esc(BASELINES[law])}</span>'
                         if law in BASELINES else ""), *(esc(v.get(c)) for c in FUZZ_COLS)]
            for law, v in data["laws"].items()]
    corpus = sorted((root / "sim" / "corpus").glob("*.json"))
    tracked = _git_tracked(root, "sim/corpus")
    written = data.get("corpus_written", [])
    head = {"cases and seeds": rec.get("note", ""), "v_safe [m/s]": data.get("v_safe"),
            "wall time [s]": data.get("wall_time"), "backend": data.get("backend"),
            "jobs": data.get("jobs"), "failing cases written to the run's corpus": len(written),
            "corpus replayed (sim/corpus)": f"{len(corpus)} files, "
                                            f"{sum(f.name in tracked for f in corpus)} committed"}
    return ('<h2 id="fuzz">Simulation fuzzing</h2><p class="note">MuJoCo harness (sim/): '
            "seeded random scenarios under every law; a violation is a robot-induced contact "
            "faster than v_safe. Speeds in m/s, separations in m.</p>"
            + _origin(a) + kv(head) + table(["law", *FUZZ_COLS], rows, "wide")
            + (("<h4>corpus files written by this run</h4><ul>" + "".join(
                f"<li><code>{esc(Path(w).name)}</code></li>" for w in written[:30]) + "</ul>")
               if written else "")
            + _figures(doc, out, "fuzz"))


def reach(doc: dict[str, Any], out: Path) -> str:
    data = doc["data"].get("reach")
    if not isinstance(data, dict) or "results" not in data:
        return _json_section(doc, out, "reach", "reach", "Reachability",
                             "worst cases, bounds and synthesised parameters (CasADi)")
    a = _art(doc, "reach")
    head = {k: data.get(k) for k in ("seed", "full", "all_bounds_hold", "time_search_s",
                                     "time_total_s")}
    cols = ["law", "pset", "scenario", "objective", "found", "bound", "bound_kind", "bound_ok",
            "contact", "unit"]
    rows = [[esc(r.get(c)) if c != "contact" else esc(r.get("best", {}).get("contact"))
             for c in cols] for r in data["results"]]
    synth = []
    for sy in data.get("synthesis", []):
        t1 = sy.get("tier1", {})
        synth.append([esc(sy.get("setting")), esc(t1.get("kappa_in")), esc(t1.get("r_in_h")),
                      esc(t1.get("r_in_h_any_path")), esc(t1.get("window_delta")),
                      esc(sy.get("ssm", {})), esc(sy.get("tier2")), esc(sy.get("v_iso_hand"))])
    labels = "".join(f"<li><b>{esc(k)}</b>: {esc(v)}</li>"
                     for k, v in data.get("labels", {}).items())
    return ('<h2 id="reach">Reachability: worst cases, bounds, synthesised parameters</h2>'
            '<p class="note">CasADi worst-case search re-simulated through the kernel, against '
            "closed-form bounds (analysis/reach); it analyses the paper's parameter sets "
            "(analysis/reach/cases.py), not the [kernel] table.</p>"
            + _origin(a) + kv(head) + "<h3>System model</h3>" + kv(data.get("model", {}))
            + f"<ul>{labels}</ul><h3>Worst cases found and proved bounds</h3>"
            + table(cols, rows, "wide")
            + "<h3>Synthesised parameters (smallest safe, tier 1: at rest before contact)</h3>"
            + table(["setting", "kappa_in [s]", "r_in_h [m]", "r_in_h any path [m]",
                     "window_delta", "SSM premises", "tier 2", "v_iso hand [m/s]"], synth)
            + _figures(doc, out, "reach"))


BENCH_COLS = ["R", "H", "n", "n_window_points", "pg_step_ns", "pg_step_ns_median", "floor_ns",
              "ratio_floor", "numpy_ns", "speedup_numpy", "casadi_ns", "speedup_casadi",
              "casadi_checked_ns", "speedup_casadi_checked"]


def bench(doc: dict[str, Any], out: Path) -> str:
    data = doc["data"].get("bench")
    if not isinstance(data, dict) or "cases" not in data:
        return _json_section(doc, out, "bench", "bench", "Benchmark",
                             "step times against the Panda's user budget") + _wcet(doc)
    a = _art(doc, "bench")
    budget = doc["config"].get("robot", {}).get("user_budget_us")
    wcet = _wcet(doc)
    rows = [[esc(c.get(k)) for k in BENCH_COLS] for c in data["cases"]]
    head = {k: data.get(k) for k in ("generated_by", "machine", "python", "build", "casadi")}
    head["Panda user budget [us]"] = budget
    return ('<h2 id="bench">Benchmark</h2><p class="note">ns per pg_step (best batch and '
            "median) at sizes (robot points R, keypoints H, window intervals n, windowed points "
            "W), against the machine's floor, the numpy reference model and CasADi-generated C "
            "(casadi: the generated laws alone; casadi_checked: the same laws between pg_step's "
            "own checks and limiter, the like-for-like comparison). "
            "Measurements on this machine, not a worst-case execution time bound.</p>"
            + _origin(a) + kv(head) + table(BENCH_COLS, rows, "wide")
            + "<h3>Floor and binding overhead</h3>" + kv({**data.get("floor", {}),
                                                          **data.get("binding", {})})
            + wcet + _figures(doc, out, "bench"))


def _wcet(doc: dict[str, Any]) -> str:
    a = _art(doc, "wcet")
    head = ("<h3>Worst-case input at full capacity (make test-wcet)</h3><p class=\"note\">the "
            "tick no pruning helps (docs/wcet.md); times per call in us on this shared machine "
            "(p99 and max include preemption by other processes)</p>")
    data = doc["data"].get("wcet")
    if a is None or not isinstance(data, dict):
        return head + _missing(a, "make test-wcet")
    cols = list(data["rows"][0]) if data.get("rows") else []
    return head + _origin(a) + table(cols, [[esc(r.get(c)) for c in cols] for r in data["rows"]])


def experiments(doc: dict[str, Any], out: Path) -> str:
    a = _art(doc, "demo")
    head = ('<h2 id="experiments">The paper\'s experiments reproduced</h2><p class="note">'
            "Kinematic replays through the compiled kernel (analysis/demo); the scenarios use "
            "the paper's own parameters.</p>")
    data = doc["data"].get("demo")
    if a is None or data is None:
        return head + _missing(a, "demo.json") + _physics(doc, out)
    cols = ["scenario", "law", "completion_time_s", "time_ratio", "halted", "halt_separation_m",
            "min_separation_m", "speed_at_min_separation_mps", "deadlock", "paper"]
    rows = [[esc(r.get(c)) for c in cols] for r in data.get("runs", [])]
    choices = "".join(f"<h4>Exp. {esc(k)}</h4><ul>" + "".join(f"<li>{esc(c)}</li>" for c in v)
                      + "</ul>" for k, v in data.get("choices", {}).items())
    return (head + _origin(a) + table(cols, rows) + "<h3>Choices where the paper is silent</h3>"
            + choices + _figures(doc, out, "demo") + _physics(doc, out))


PHYSICS_COLS = ["name", "stopped", "stop_s", "stop_gap", "t_done", "min_separation", "contacts",
                "max_contact_speed", "gamma_max", "paper", "matches_paper"]


def _physics(doc: dict[str, Any], out: Path) -> str:
    a = _art(doc, "sim-experiments")
    head = ("<h3>On the simulated Panda (MuJoCo: impedance control, sensing model)</h3>"
            '<p class="note">python -m sim experiments; distances in m, speeds in m/s.</p>')
    data = doc["data"].get("sim-experiments")
    if a is None or not isinstance(data, list):
        return head + _missing(a, "sim-experiments/outcomes.json")
    rows = [[esc(r.get(c)) for c in PHYSICS_COLS] for r in data]
    return head + _origin(a) + table(PHYSICS_COLS, rows) + _figures(doc, out, "sim-experiments")


def render_all(doc: dict[str, Any], out: Path, root: Path) -> str:
    return "".join([proofs(doc, out), misra(doc, out, root), coverage(doc, out), tests(doc, out),
                    fuzz(doc, out, root), reach(doc, out), bench(doc, out), experiments(doc, out)])
