"""What decides the last bits of a simulation run on this machine besides its inputs: the CPU's
model and SIMD features (numpy and OpenBLAS dispatch on them at run time), numpy's version and the
SIMD targets it dispatches to, OpenBLAS's kernel, MuJoCo's version. Two runs of a scenario with
the same fingerprint give the same floats; with different ones they may differ in the last bits,
which a contact can amplify (sim/corpus.py)."""

from __future__ import annotations

import ctypes
import platform
from pathlib import Path
from typing import Any

import numpy as np


def _cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def _numpy_simd() -> tuple[list[str], list[str]]:
    """(CPU features numpy sees as enabled, its dispatch targets among them): both follow
    NPY_DISABLE_CPU_FEATURES."""
    try:
        from numpy._core import _multiarray_umath as m
    except ImportError:  # numpy < 2
        from numpy.core import _multiarray_umath as m  # type: ignore[no-redef]
    features = {k for k, v in m.__cpu_features__.items() if v}
    dispatch = [t for t in getattr(m, "__cpu_dispatch__", []) if t in features]
    return sorted(features), dispatch


def _openblas_core() -> str | None:
    """The kernel OpenBLAS chose for this CPU (it follows OPENBLAS_CORETYPE), if numpy's bundled
    OpenBLAS is found."""
    libs = Path(np.__file__).resolve().parent.parent / "numpy.libs"
    for lib in sorted(libs.glob("lib*openblas*.so*")):
        try:
            dll = ctypes.CDLL(str(lib))
        except OSError:
            continue
        for name in ("scipy_openblas_get_corename64_", "scipy_openblas_get_corename",
                     "openblas_get_corename64_", "openblas_get_corename"):
            fn = getattr(dll, name, None)
            if fn is not None:
                fn.restype = ctypes.c_char_p
                return fn().decode()
    return None


def current() -> dict[str, Any]:
    """This process's fingerprint (JSON-ready; equal dicts mean the same floating point)."""
    import mujoco
    features, dispatch = _numpy_simd()
    return {"machine": platform.machine(), "cpu": _cpu_model(), "cpu_features": features,
            "numpy": np.__version__, "numpy_dispatch": dispatch,
            "openblas_core": _openblas_core(), "mujoco": mujoco.__version__}
