"""The evidence steps: which command each subcommand runs, in quick and in full mode.

Each step is a subprocess in the repository root (a python module or a make target of another
part), with its outputs under ``--out``. Outputs are removed before a step runs, so that nothing
left from an earlier run can pass for this one. ``plan()`` lists the steps of a subcommand.
"""

from __future__ import annotations

import shutil
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from analysis.report import runner


@dataclass
class Context:
    """What every step needs: settings, folders, mode, seed and jobs."""

    settings: dict[str, Any]
    root: Path
    out: Path
    full: bool = False
    seed: int | None = None
    jobs: int = 1
    python: str = sys.executable

    @property
    def config_file(self) -> Path:
        return self.out / "config.toml"


@dataclass
class Step:
    name: str
    command: list[str]
    timeout_s: float
    outputs: list[Path] = field(default_factory=list)  # removed before the run
    note: str = ""
    skip: str = ""  # non-empty: not run, with this reason


def _make(ctx: Context, target: str, *extra: str) -> list[str]:
    return ["make", "--no-print-directory", f"-j{max(1, ctx.jobs)}", target, f"OUT={ctx.out}",
            f"PY={ctx.python}", *extra]


def build(ctx: Context) -> Step:
    return Step("build", _make(ctx, "lib"), 600.0,
                note="kernel library and its forbidden-symbol check")


def demo(ctx: Context) -> Step:
    s = ctx.settings["demo"]
    cmd = [ctx.python, "-m", "analysis.demo", "--out", str(ctx.out / "demo")]
    if s["only"]:
        cmd += ["--only", s["only"]]
    return Step("demo", cmd, s["timeout_s"], [ctx.out / "demo"],
                note="the demo replays the paper's own scenario parameters; [kernel] does not "
                     "apply to it")


def sim_experiments(ctx: Context) -> Step:
    s = ctx.settings["demo"]
    return Step("sim-experiments", [ctx.python, "-m", "sim", "experiments", "--out",
                                    str(ctx.out / "sim-experiments")],
                s["timeout_s"], [ctx.out / "sim-experiments"],
                skip="" if s["physics"] else "[demo] physics = false",
                note="the paper's experiments on the simulated Panda (MuJoCo), the paper's "
                     "parameters")


def tests_python(ctx: Context) -> Step:
    """make test-py (tests/python less the files other targets run) -> <out>/junit/pytest.xml."""
    s = ctx.settings["tests"]
    junit = ctx.out / "junit" / "pytest.xml"
    # -vv undoes the target's -q and pyproject's -q, so that the log keeps conftest's
    # seed/count/profile header
    flags = ["-vv"] + (["-n", str(ctx.jobs)] if ctx.jobs > 1 else [])
    if ctx.seed is not None:
        flags += ["--pg-seed", str(ctx.seed)]
    if ctx.full:
        flags += ["--hypothesis-profile", "dev"]
    flags += list(s["pytest_args"])
    skip = "" if s["py_target"] else "[tests] py_target is empty"
    return Step("tests-py", _make(ctx, s["py_target"], "PYTEST_FLAGS=" + " ".join(flags)),
                s["timeout_s"], [junit], skip=skip, note=f"make {s['py_target']}")


def tests_more(ctx: Context) -> list[Step]:
    """The other parts' test targets: [tests] targets, plus full_targets with --full."""
    s = ctx.settings["tests"]
    targets = list(s["targets"]) + (list(s["full_targets"]) if ctx.full else [])
    return [Step("tests-" + t.removeprefix("test-"), _make(ctx, t), s["timeout_s"],
                 note=f"make {t}") for t in targets]


def tests_c(ctx: Context) -> list[Step]:
    """One step per C test target: test-c -> tests-c, test-c-san -> tests-c-san, ..."""
    s = ctx.settings["tests"]
    return [Step("tests-" + t.removeprefix("test-"), _make(ctx, t), s["timeout_s"],
                 note=f"make {t}") for t in s["c_targets"]]


def proofs(ctx: Context, force: bool = False) -> Step:
    s = ctx.settings["proofs"]
    rerun = force or ctx.full or s["rerun_in_quick"]
    return Step("proofs", _make(ctx, s["target"]), s["timeout_s"],
                note="re-runs the proofs; results are written to proofs/results/",
                skip="" if rerun else "quick mode: the committed proofs/results/*.json are "
                                      "reported as committed, not re-run")


def reach(ctx: Context) -> Step:
    s = ctx.settings["reach"]
    cmd = [ctx.python, "-m", "analysis.reach.run", "--out", str(ctx.out / "reach"),
           "--jobs", str(ctx.jobs), "--seed", str(s["seed"] if ctx.seed is None else ctx.seed)]
    if ctx.full:
        cmd.append("--full")
    return Step("reach", cmd, s["full_timeout_s"] if ctx.full else s["timeout_s"],
                [ctx.out / "reach"],
                note="analyses the paper's parameter sets (analysis/reach/cases.py); [kernel] "
                     "does not apply to it")


def fuzz(ctx: Context) -> Step:
    s = ctx.settings["fuzz"]
    cases = s["full_cases"] if ctx.full else s["cases"]
    seed = s["seed"] if ctx.seed is None else ctx.seed
    # failing cases go to a corpus under --out: the evidence run never writes into sim/corpus
    cmd = [ctx.python, "-m", "sim", "campaign", "--out", str(ctx.out / "fuzz" / "campaign.jsonl"),
           "--seed", str(seed), "--cases", str(cases), "--jobs", str(ctx.jobs),
           "--corpus", str(ctx.out / "fuzz" / "corpus")]
    return Step("fuzz", cmd, s["full_timeout_s"] if ctx.full else s["timeout_s"],
                [ctx.out / "fuzz"],
                note=f"{cases} seeded random cases (seeds {seed} .. {seed + cases - 1}) under "
                     "every law; the scenarios draw their own parameters, [kernel] does not "
                     "apply")


def fuzz_corpus(ctx: Context) -> Step:
    return Step("fuzz-corpus", [ctx.python, "-m", "sim", "replay"],
                ctx.settings["fuzz"]["timeout_s"],
                note="replays the corpus of failing cases in sim/corpus: bit for bit where a "
                     "file records this machine's floating-point fingerprint "
                     "(sim/cpu_fingerprint.py), counts equal and values within 1 % elsewhere")


def bench(ctx: Context) -> Step:
    s = ctx.settings["bench"]
    return Step("bench", _make(ctx, s["target"]), s["timeout_s"], [ctx.out / "bench"])


def wcet(ctx: Context) -> Step:
    return Step("wcet", _make(ctx, ctx.settings["bench"]["wcet_target"]),
                ctx.settings["bench"]["timeout_s"], note="worst-case timing test")


# subcommand -> its steps, in order; `evidence` runs them all, then the report
PLANS = {
    "demo": [demo, sim_experiments],
    "proofs": [lambda ctx: proofs(ctx, force=True)],
    "reach": [reach],
    "fuzz": [fuzz, fuzz_corpus],
    "bench": [bench, wcet],
    "test": [build, tests_c, tests_python, tests_more],
    "evidence": [build, demo, sim_experiments, proofs, reach, fuzz, fuzz_corpus, bench, wcet,
                 tests_c, tests_python, tests_more],
}


def plan(command: str, ctx: Context) -> list[Step]:
    steps: list[Step] = []
    for make in PLANS[command]:
        made = make(ctx)
        steps += made if isinstance(made, list) else [made]
    return steps


def execute(step: Step, ctx: Context) -> runner.StepRecord:
    """Runs one step (or records why it was skipped)."""
    if step.skip:
        runner.say(f"{step.name}: skipped ({step.skip})")
        return runner.record(ctx.out, runner.StepRecord(step.name, step.command, "skipped",
                                                        note=step.skip))
    for p in step.outputs:
        if p.is_dir():
            shutil.rmtree(p)
        elif p.exists():
            p.unlink()
    rec = runner.run(step.name, step.command, ctx.out, ctx.root, step.timeout_s, note=step.note)
    log = (ctx.out / rec.log).read_text(errors="replace") if rec.log else ""
    if rec.status == "failed" and "No rule to make target" in log:
        rec.status = "unavailable"
        rec.note = "this part's make target does not exist (yet)"
    elif rec.status == "failed" and "-m" in step.command and _no_module(step, log):
        rec.status = "unavailable"
        rec.note = "this part's python entry point does not exist (yet)"
    return runner.record(ctx.out, rec)


def _no_module(step: Step, log: str) -> bool:
    """True if python could not find the step's module itself (not an import inside it)."""
    module = step.command[step.command.index("-m") + 1]
    parts = module.split(".")
    names = {".".join(parts[:i]) for i in range(1, len(parts) + 1)} | {f"{module}.__main__"}
    return any(f"No module named {n}\n" in log or f"No module named {n};" in log or
               f"No module named '{n}'" in log for n in names)
