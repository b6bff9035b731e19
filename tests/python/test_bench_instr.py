"""bench/instr.py (make bench-instr): the instruction count of a tick is deterministic (the same
for any number of ticks), covers pg_step's callees, and separates two kernels that differ."""

from __future__ import annotations

import shutil
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "bench"))

import instr  # noqa: E402

from bench import SEED, scenario, write_cases  # noqa: E402

pytestmark = pytest.mark.skipif(shutil.which("valgrind") is None, reason="valgrind not installed")


@pytest.fixture(scope="module")
def setup(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path, Path]:
    work = tmp_path_factory.mktemp("instr")
    cases = work / "cases.txt"
    write_cases(cases, [scenario(1, 2, 3, 1, SEED), scenario(8, 50, 10, 1, SEED)])
    lib = instr.build_lib(ROOT, work / "lib", "cc", "-O2")
    exe = instr.build_driver(lib, ROOT / "kernel" / "include", work / "instr_tree", "cc", "-O2")
    return work, cases, exe


def test_count_per_tick_is_deterministic(setup: tuple[Path, Path, Path]) -> None:
    work, cases, exe = setup
    few = instr.count(exe, cases, 0, 4, work)
    many = instr.count(exe, cases, 0, 16, work)
    assert abs(few - many) < 0.001 * many
    assert 1000 < many < 10000


def test_count_grows_with_the_case(setup: tuple[Path, Path, Path]) -> None:
    work, cases, exe = setup
    assert instr.count(exe, cases, 1, 4, work) > 5 * instr.count(exe, cases, 0, 4, work)


def test_a_slower_kernel_counts_more(setup: tuple[Path, Path, Path], tmp_path: Path) -> None:
    """A copy of the kernel whose pg_step validates the configuration twice per tick."""
    work, cases, exe = setup
    shutil.copytree(ROOT / "kernel", tmp_path / "kernel")
    step = tmp_path / "kernel" / "src" / "pg_step.c"
    text = step.read_text()
    marker = "    step_laws(cfg, in, out);\n"
    assert marker in text
    step.write_text(text.replace(marker, "    (void)pg_config_validate(cfg);\n" + marker))
    lib = instr.build_lib(tmp_path, tmp_path / "lib", "cc", "-O2")
    slow = instr.build_driver(lib, tmp_path / "kernel" / "include", tmp_path / "instr_slow",
                              "cc", "-O2")
    assert instr.count(slow, cases, 0, 4, work) > instr.count(exe, cases, 0, 4, work) + 50
