"""The evidence report: built from fixture artefacts plus one real small demo run.

Oracle: the fixture artefacts this file writes (so the expected verdict of every requirement is
known), and what Chromium and pdftoppm draw of the report.
Invariants:
- good artefacts give PASS for the requirements they cover, an unproved WP goal or a fuzz
  contact gives FAIL, and an artefact that is not there gives MISSING; failures and gaps are
  listed first (the page opens with a red verdict and the "Needs attention" table);
- proof results that were not re-run are labelled "not re-run in this report";
- report.html is self-contained (no external references) and Chromium draws it non-blank;
- report.pdf has pages that pdftoppm renders non-blank, the first one showing the verdict.
The fixtures are written into a temporary folder (never into the repository) and the proof
results come from the configuration's [proofs] results folder.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from datetime import UTC, datetime
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

ROOT = Path(__file__).resolve().parents[2]
CLI = [sys.executable, "-m", "phaseguard.cli"]
needs_chromium = pytest.mark.skipif(shutil.which("chromium") is None, reason="no chromium")
needs_poppler = pytest.mark.skipif(shutil.which("pdftoppm") is None, reason="no poppler-utils")


def phaseguard(*args: str, timeout: float = 300) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    return subprocess.run([*CLI, *args], cwd=ROOT, capture_output=True, text=True,
                          timeout=timeout, env=env)


# ---- fixtures ------------------------------------------------------------------------------

def _proof(tool: str, items: list[dict], **summary) -> dict:
    ok = all(i["ok"] for i in items)
    now = datetime.now(UTC).isoformat(timespec="seconds")  # newer than the kernel: not stale
    return {"tool": tool, "version": "fixture", "generated": now,
            "command": "fixture", "model": "Typed+float", "ok": ok, "summary": summary,
            "items": items}


def write_proofs(folder: Path, unproved: bool) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    goals = [{"name": f"pg_{f}", "ok": True, "goals": 10, "proved": 10, "prover": "cvc5"}
             for f in ("orb_pair", "window_pair", "fuse", "phase_advance", "config_validate")]
    if unproved:
        goals[0] = {**goals[0], "ok": False, "proved": 9, "unproved": ["range"]}
    files = {
        "wp": _proof("frama-c-wp", goals, goals_total=50, goals_proved=49 if unproved else 50),
        "eva": _proof("frama-c-eva", [{"name": "pg_step", "ok": True, "alarms": 0}], alarms=0),
        "misra": _proof("cppcheck-misra", [], findings=0, deviations=0),
        "analyzer": _proof("gcc-fanalyzer", [{"name": "pg_step.c", "ok": True}], reports=0),
        "scan-build": _proof("clang-scan-build", [{"name": "pg_step.c", "ok": True}], reports=0),
        "stack": _proof("gcc-stack-usage", [{"name": "pg_step", "ok": True}], worst_case_bytes=400),
        "fuzz": _proof("libfuzzer", [{"name": "campaign", "ok": True}], executions=1000),
        "coverage": _proof("llvm-cov", [{"name": "pg_orb.c", "ok": True, "mcdc": 100.0}],
                           lines=100.0, branches=100.0, mcdc=100.0),
    }
    for name, data in files.items():
        (folder / f"{name}.json").write_text(json.dumps(data))


def _record(name: str, status: str = "ok", log: str = "") -> dict:
    return {"name": name, "command": ["fixture", name], "status": status,
            "returncode": 0 if status == "ok" else 1, "seconds": 0.1,
            "started": "2000-01-01T00:00:00+00:00", "log": log, "note": "fixture", "outputs": []}


def _junit_cases() -> list[str]:
    """One passing test per select pattern of the requirements (the pattern's '*' filled in)."""
    import tomllib

    reqs = tomllib.loads((ROOT / "analysis" / "report" / "requirements.toml").read_text())
    names = set()
    for r in reqs["requirement"]:
        for e in r.get("evidence", []):
            if e["artefact"] == "pytest":
                names |= {p.replace("*", "x") for p in e.get("select", [])}
    return sorted(names)


def write_junit(path: Path, failing: str = "") -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    cases = []
    for n in _junit_cases():
        module, _, name = n.partition("::")
        fail = '<failure message="fixture failure">x</failure>' if n == failing else ""
        cases.append(f'<testcase classname="tests.python.{module}" name="{name}" time="0.01">'
                     f"{fail}</testcase>")
    path.write_text('<?xml version="1.0"?><testsuites><testsuite name="pytest" tests="'
                    f'{len(cases)}">{"".join(cases)}</testsuite></testsuites>')


def _reach() -> dict:
    """reach.json in the shape of analysis/reach/run.py: one case per law the requirements cite."""
    rows = []
    for law, pset in (("orb_nominal", "I"), ("window", "II-A"), ("fused_mean", "III-C")):
        for objective, found in (("static", 0.2), ("moving", 0.1), ("contact", 0.0)):
            rows.append({"law": law, "pset": pset, "scenario": "straight",
                         "objective": objective, "found": found, "bound": 0.1 if objective
                         == "static" else 0.3, "bound_ok": True, "best": {"contact": False}})
    return {"results": rows, "all_bounds_hold": True,
            "synthesis": [{"setting": "fixture", "v_iso_hand": 1.4, "tier1": {}}]}


def _fuzz(contact: bool) -> dict:
    laws = ("orb_nominal", "orb_shaped", "window", "fused_mean", "fused_max", "ssm",
            "fused_ssm", "rsz", "none")
    per = {law: {"cases": 40, "cases_with_contact": 0, "contacts": 0, "cases_violating": 0,
                 "worst_contact_speed": 0.0, "min_separation": 0.04} for law in laws}
    if contact:  # one robot-induced contact at 0.21 m/s under the mean fusion
        per["fused_mean"].update(cases_with_contact=1, contacts=1, cases_violating=1,
                                 worst_contact_speed=0.21, min_separation=-0.01)
    return {"laws": per, "v_safe": 0.05, "wall_time": 1.0, "corpus_written": []}


def write_out(out: Path, demo: Path, *, contact: bool, unproved: bool) -> Path:
    """A complete --out folder of fixture artefacts (plus the real demo), and its config."""
    if out.exists():
        shutil.rmtree(out)
    shutil.copytree(demo, out / "demo")
    write_junit(out / "junit" / "pytest.xml")
    for rel, data in {
        "reach/reach.json": _reach(),
        "fuzz/campaign.summary.json": _fuzz(contact),
        "bench/bench.json": {"cases": [{"R": 1, "H": 2, "n": 3, "pg_step_ns": 400.0,
                                        "pg_step_ns_median": 420.0}]},
    }.items():
        (out / rel).parent.mkdir(parents=True, exist_ok=True)
        (out / rel).write_text(json.dumps(data))
    records = {n: _record(n) for n in ("build", "demo", "sim-experiments", "tests-c",
                                       "tests-c-san", "tests-c-valgrind", "tests-py", "tests-reach",
                                       "reach", "fuzz", "fuzz-corpus", "bench", "wcet")}
    records["proofs"] = _record("proofs", "skipped")
    records["wcet"] = _record("wcet", log="logs/wcet.log")
    (out / "logs").mkdir(parents=True, exist_ok=True)
    full = 694.5 if contact else 250.0  # [us] the full-capacity tick, over budget when failing
    (out / "logs" / "wcet.log").write_text("".join(
        f"wcet: 16 robot points x 128 keypoints, window n = 64 on {w} points (1 samples), "
        f"shaped orb: pg_step best {t:.1f} us, median {t:.1f} us, p99 {t:.1f} us, max {t:.1f} "
        "us over 2000 calls\n" for w, t in ((16, full), (1, 109.2))))
    (out / "steps.json").write_text(json.dumps(records))
    proofs = out.parent / f"{out.name}-proofs"
    write_proofs(proofs, unproved)
    cfg = out.parent / f"{out.name}.toml"
    cfg.write_text(f'[proofs]\nresults = "{proofs.as_posix()}"\n\n[demo]\nonly = "I"\n'
                   "physics = false\n")
    return cfg


@pytest.fixture(scope="module")
def demo_run(tmp_path_factory) -> Path:
    """One real, small run of the demo through `phaseguard demo` (Exp. I only)."""
    base = tmp_path_factory.mktemp("demo")
    cfg = base / "small.toml"
    cfg.write_text('[demo]\nonly = "I"\nphysics = false\n')
    p = phaseguard("demo", "--config", str(cfg), "--out", str(base / "out"))
    assert p.returncode == 0, p.stderr[-2000:]
    summary = json.loads(p.stdout)
    assert [(st["name"], st["status"]) for st in summary["steps"]] == [
        ("demo", "ok"), ("sim-experiments", "skipped")]
    assert (base / "out" / "demo" / "demo.json").exists()
    return base / "out" / "demo"


def _report(base: Path, demo: Path, *, bad: bool) -> tuple[Path, dict, subprocess.CompletedProcess]:
    """`phaseguard report` over a fixture folder: bad = an unproved goal and a fuzz contact."""
    out = base / "out"
    cfg = write_out(out, demo, contact=bad, unproved=bad)
    p = phaseguard("report", "--config", str(cfg), "--out", str(out))
    return out, json.loads((out / "evidence.json").read_text()), p


@pytest.fixture(scope="module")
def failing(tmp_path_factory, demo_run) -> tuple[Path, dict, subprocess.CompletedProcess]:
    return _report(tmp_path_factory.mktemp("failing"), demo_run, bad=True)


@pytest.fixture(scope="module")
def passing(tmp_path_factory, demo_run) -> tuple[Path, dict, subprocess.CompletedProcess]:
    return _report(tmp_path_factory.mktemp("passing"), demo_run, bad=False)


def _status(doc: dict) -> dict[str, str]:
    return {r["id"]: r["status"] for r in doc["requirements"]}


# ---- verdicts ------------------------------------------------------------------------------

def test_failing_evidence_is_reported_failed_first(failing):
    out, doc, p = failing
    assert p.returncode == 1, p.stderr[-2000:]
    assert json.loads(p.stdout)["verdict"] == "FAIL" == doc["verdict"]
    st = _status(doc)
    assert st["SR-01"] == "FAIL"      # the unproved WP goal of pg_orb_pair
    assert st["SR-11"] == "FAIL"      # the fuzz contact under the mean fusion
    assert st["SR-19"] == "FAIL" and st["SR-12"] == "PASS"  # 694.5 us at full capacity
    first = doc["attention"][0]
    assert first["status"] == "FAIL"
    assert any("pg_orb_pair" in r for a in doc["attention"] for r in a["reasons"])
    assert any("laws.fused_mean.cases_violating == 0" in r
               for a in doc["attention"] for r in a["reasons"])


def test_passing_evidence_passes_and_missing_is_missing(passing):
    out, doc, p = passing
    st = _status(doc)
    assert st["SR-01"] == "PASS" and st["SR-11"] == "PASS" and st["SR-12"] == "PASS"
    assert st["SR-19"] == "PASS"
    # the demo ran Exp. I only: what needs Exp. II is missing, not passed or failed
    assert st["SR-07"] == "MISSING"
    assert doc["verdict"] == "INCOMPLETE" and p.returncode == 3
    assert all(a["status"] == "MISSING" for a in doc["attention"])


def test_reused_proofs_are_labelled_not_rerun(passing):
    _, doc, _ = passing
    wp = next(a for a in doc["artefacts"] if a["id"] == "wp")
    assert "not re-run in this report" in wp["origin"]
    demo = next(a for a in doc["artefacts"] if a["id"] == "demo")
    assert demo["origin"].startswith("produced in this report")


def test_every_artefact_traces_back_to_requirements(passing):
    _, doc, _ = passing
    cited = {e["artefact"] for r in doc["requirements"] for e in r["evidence"]}
    for a in doc["artefacts"]:
        assert sorted(set(a["requirements"])) == sorted(
            {r["id"] for r in doc["requirements"] for e in r["evidence"]
             if e["artefact"] == a["id"]})
        assert (a["id"] in cited) == bool(a["requirements"])


def test_junit_of_the_report(failing):
    out, doc, _ = failing
    import xml.etree.ElementTree as ET

    reqs = ET.parse(out / "junit" / "requirements.xml").getroot()
    failed = {c.get("name").split()[0] for c in reqs.iter("testcase")
              if c.find("failure") is not None}
    assert {"SR-01", "SR-11"} <= failed
    assert (out / "junit" / "steps.xml").exists()


# ---- the page and the PDF ------------------------------------------------------------------

def test_html_is_self_contained(failing):
    out, _, _ = failing
    text = (out / "report.html").read_text()
    assert "data:image/png;base64," in text          # the demo's figures, embedded
    for ref in ("src=\"http", "href=\"http", "src=\"file:", "<link ", "<script src"):
        assert ref not in text
    assert text.index('id="attention"') < text.index('id="summary"')


def _pixels(png: Path) -> np.ndarray:
    return np.asarray(Image.open(png).convert("RGB"), dtype=np.int16)


@needs_chromium
def test_chromium_draws_the_failed_verdict_on_top(failing, tmp_path):
    from analysis.report.render_pdf import screenshot

    out, _, _ = failing
    png = screenshot(out / "report.html", tmp_path / "shot.png", width=1200, height=1600)
    px = _pixels(png)
    assert px.shape[0] >= 1000 and px.shape[1] >= 1000
    non_white = (px.sum(axis=2) < 720).mean()
    assert non_white > 0.03, f"page nearly blank ({non_white:.3%} non-white)"
    assert px.std() > 20
    # the verdict box: the report's FAIL red (#b3261e) within the top 300 pixel rows
    red = (abs(px[:300, :, 0] - 0xB3) < 30) & (px[:300, :, 1] < 80) & (px[:300, :, 2] < 80)
    assert red.sum() > 2000, "no red FAIL verdict at the top of the page"


@needs_chromium
def test_chromium_draws_no_red_for_passing_only(passing, tmp_path):
    from analysis.report.render_pdf import screenshot

    out, _, _ = passing
    px = _pixels(screenshot(out / "report.html", tmp_path / "shot.png", 1200, 1000))
    red = (abs(px[:300, :, 0] - 0xB3) < 30) & (px[:300, :, 1] < 80) & (px[:300, :, 2] < 80)
    amber = (abs(px[:300, :, 0] - 0xB2) < 30) & (abs(px[:300, :, 1] - 0x6A) < 30) & \
        (px[:300, :, 2] < 60)
    assert red.sum() < 200 and amber.sum() > 2000  # INCOMPLETE is amber, not red


@needs_poppler
def test_pdf_pages_render(failing, tmp_path):
    out, _, _ = failing
    pdf = out / "report.pdf"
    assert pdf.exists() and pdf.read_bytes()[:5] == b"%PDF-"
    info = subprocess.run(["pdfinfo", str(pdf)], capture_output=True, text=True).stdout
    pages = int(next(ln.split()[-1] for ln in info.splitlines() if ln.startswith("Pages:")))
    assert pages >= 3
    subprocess.run(["pdftoppm", "-r", "40", "-png", "-f", "1", "-l", "3", str(pdf),
                    str(tmp_path / "page")], check=True, timeout=120)
    shots = sorted(tmp_path.glob("page-*.png"))
    assert len(shots) == 3
    for s in shots:
        px = _pixels(s)
        assert (px.sum(axis=2) < 720).mean() > 0.01, f"{s.name} is blank"
    text = subprocess.run(["pdftotext", "-f", "1", "-l", "1", str(pdf), "-"],
                          capture_output=True, text=True).stdout
    assert "FAIL" in text and "SR-01" in text and "Needs attention" in text


# ---- the command line ----------------------------------------------------------------------

def test_version_prints_build_info():
    import phaseguard

    p = phaseguard_cli("--version")
    assert p.returncode == 0 and p.stdout.strip() == phaseguard.build_info()


def phaseguard_cli(*args: str) -> subprocess.CompletedProcess:
    return phaseguard(*args, timeout=60)


@pytest.mark.parametrize("text, key", [
    ("[kernel]\nkappa_inn = 1.0\n", "kernel.kappa_inn"),
    ("[kernel]\nkappa_in = -1.0\n", "kernel.kappa_in"),
    ("[kernel]\nfusion = \"median\"\n", "kernel.fusion"),
    ("[kernel]\nwindow_n = \"three\"\n", "kernel.window_n"),
    ("[fuzz]\ncases = 1.5\n", "fuzz.cases"),
    ("[fuz]\ncases = 1\n", "fuz"),
    ("[kernel\n", ""),
])
def test_bad_configuration_names_the_key(tmp_path, text, key):
    cfg = tmp_path / "bad.toml"
    cfg.write_text(text)
    p = phaseguard_cli("report", "--config", str(cfg), "--out", str(tmp_path / "out"))
    assert p.returncode == 2
    err = json.loads(p.stdout)
    assert err["key"] == key
    if key:
        assert key in p.stderr
    assert not (tmp_path / "out").exists()


def test_default_config_file_is_the_kernel_default():
    import phaseguard

    from analysis.report import settings

    d = settings.load_default()
    assert phaseguard.Config.from_dict(d["kernel"]).to_dict() == phaseguard.Config().to_dict()
    assert set(d["kernel"]) == set(phaseguard.Config().to_dict())


def test_usage_errors_exit_2(tmp_path):
    assert phaseguard_cli().returncode == 2
    assert phaseguard_cli("nonsense").returncode == 2
    assert phaseguard_cli("report", "--jobs", "0", "--out", str(tmp_path)).returncode == 2


def test_a_selected_wp_function_with_an_unproved_goal_fails():
    """judge_proof on a WP result: a function item with all_proved false fails the selection
    that names it (WP items carry all_proved, not ok), and passes once it is proved."""
    from analysis.report.checks import FAIL, PASS, judge_proof

    def wp(all_proved: bool) -> dict:
        return {"ok": False, "summary": {},
                "items": [{"name": "pg_config_validate", "goals_proved": 15 if all_proved else 14,
                           "goals_total": 15, "all_proved": all_proved},
                          {"name": "pg_orb_ratio", "goals_proved": 3, "goals_total": 3,
                           "all_proved": True}]}

    broken = judge_proof(wp(False), ["*config*"])
    assert broken.status == FAIL and "pg_config_validate" in broken.detail
    assert judge_proof(wp(True), ["*config*"]).status == PASS


@pytest.mark.parametrize("model, says, never", [
    ("Typed+real", "rounding is ignored", "stated as a hypothesis"),
    ("Typed+real; every operation's IEEE-754 binary64 rounding stated as a hypothesis (rel, mono)",
     "rounding stated as a hypothesis", "rounding is ignored"),
    ("Typed+float (IEEE-754 doubles)", None, "Real-number model"),
])
def test_proof_section_names_the_model(model: str, says: str | None, never: str) -> None:
    """A real-number proof is labelled as such; one whose rounding is modelled says so instead."""
    from analysis.report import sections
    art = {"id": "wp-x", "title": "t", "path": "x.json", "origin": "o", "state": "present",
           "sha256": "0" * 64}
    doc = {"data": {"wp-x": {"tool": "frama-c-wp-real", "model": model, "ok": True,
                             "summary": {}, "items": []}}}
    html = sections._proof_file(doc, art)
    if says:
        assert says in html
    assert never not in html
