"""The Python package mirrors C exactly, and its two tiers behave as documented.

Oracle: a tiny C program, generated from the public headers and compiled with ``cc`` into a
temporary directory at test time (against kernel/include and the kernel sources), that prints as
JSON: sizeof and offsetof of every field of PgConfig/PgPhase/PgInput/PgPair/PgOutput/PgPath (the
field list is parsed from the headers, not taken from cffi), the capacities and limits, every
status constant with pg_status_str(), every fault bit with pg_fault_str(), the other enums, the
version and the default configuration.
Invariants: cffi's layout, the numpy views of Kernel, Status/Fault/OrbSource/Fusion/Law/PhaseMode,
Config() and the version equal C's; core calls never raise and return (1.0, status) on a bad
parameter or measurement; the convenience calls raise ConfigError (a ValueError) naming the
argument on a bad parameter and return 1.0 on a bad measurement.
"""

from __future__ import annotations

import inspect
import json
import math
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import phaseguard as pg
import pytest
from phaseguard import (
    Config,
    ConfigError,
    Fault,
    Fusion,
    InputError,
    Kernel,
    Law,
    OrbSource,
    PhaseguardError,
    PhaseMode,
    Status,
    ffi,
    lib,
)

ROOT = Path(__file__).resolve().parents[2]
INCLUDE = ROOT / "kernel" / "include" / "phaseguard"
STRUCTS = ("PgConfig", "PgPhase", "PgInput", "PgPair", "PgOutput", "PgPath")
PY_ENUMS = {"PgOrbSource": (OrbSource, "PG_ORB_"), "PgFusion": (Fusion, "PG_FUSION_"),
            "PgLaw": (Law, "PG_LAW_"), "PgPhaseMode": (PhaseMode, "PG_PHASE_")}
SCALAR_FORMAT = {"double": ("%.17g", "double"), "uint32_t": ("%lu", "unsigned long"),
                 "uint8_t": ("%lu", "unsigned long"), "int32_t": ("%ld", "long")}


# ---- the headers, parsed --------------------------------------------------------------------
def _strip_comments(text: str) -> str:
    return re.sub(r"//[^\n]*", "", re.sub(r"/\*.*?\*/", "", text, flags=re.S))


def _headers() -> str:
    return "\n".join(_strip_comments(p.read_text()) for p in sorted(INCLUDE.glob("*.h")))


def parse_structs(text: str) -> dict[str, list[tuple[str, str, str]]]:
    """{struct: [(type, name, array dims), ...]} of every ``typedef struct {...} Name;``."""
    out = {}
    for body, name in re.findall(r"typedef\s+struct\s*\{(.*?)\}\s*(\w+)\s*;", text, flags=re.S):
        out[name] = re.findall(r"(\w+)\s+(\w+)\s*((?:\[[^\]]*\])*)\s*;", body)
    return out


def parse_enums(text: str) -> dict[str, list[str]]:
    """{enum type: [constant, ...]} of every ``typedef enum {...} Name;``."""
    out = {}
    for body, name in re.findall(r"typedef\s+enum\s*\{(.*?)\}\s*(\w+)\s*;", text, flags=re.S):
        out[name] = [m.group(1) for m in re.finditer(r"(\w+)\s*(?:=[^,]*)?(?:,|$)", body.strip())]
    return out


def parse_defines(text: str, prefix: str) -> list[str]:
    return re.findall(rf"#define\s+({prefix}\w+)\s", text)


# ---- the C program --------------------------------------------------------------------------
def c_program(text: str) -> str:
    structs, enums = parse_structs(text), parse_enums(text)
    lines = ['#include <stdio.h>', '#include <stddef.h>', '#include "phaseguard/phaseguard.h"',
             'static void key(const char* k, int first)',
             '{ printf("%s\\"%s\\": ", first ? "" : ",", k); }',
             "int main(void) {", "PgConfig cfg; unsigned i; int f;", "pg_config_default(&cfg);",
             'printf("{");']

    def obj(name: str, items: list[tuple[str, str, str]], first: bool = False) -> None:
        # items: (key, printf format, C expression)
        lines.append(f'key("{name}", {int(first)}); printf("{{");')
        for k, (label, fmt, expr) in enumerate(items):
            lines.append(f'key("{label}", {int(k == 0)}); printf("{fmt}", {expr});')
        lines.append('printf("}");')

    # layout: [offset, size] of each field, and the struct sizes
    obj("sizeof", [(s, "%lu", f"(unsigned long)sizeof({s})") for s in STRUCTS], first=True)
    for s in STRUCTS:
        obj(f"layout {s}", [(f, "[%lu, %lu]", f"(unsigned long)offsetof({s}, {f}), "
                             f"(unsigned long)sizeof((({s}*)0)->{f})") for _, f, _ in structs[s]])
    # constants
    caps = parse_defines(text, "PG_MAX_")
    obj("capacities", [(c, "%lu", f"(unsigned long){c}") for c in caps])
    guards = ["PG_MIN_DISTANCE", "PG_ORB_RATIO_MAX", "PG_ALPHA_MIN"]
    obj("limits", [(c, "%.17g", f"(double){c}") for c in parse_defines(text, "PG_LIMIT_") + guards])
    obj("statuses", [(c, "[%d, \\\"%s\\\"]", f"(int){c}, pg_status_str({c})")
                     for c in enums["PgStatus"]])
    obj("faults", [(c, "[%lu, \\\"%s\\\"]", f"(unsigned long){c}, pg_fault_str({c})")
                   for c in parse_defines(text, "PG_FAULT_")])
    obj("enums", [(c, "%d", f"(int){c}") for e in PY_ENUMS for c in enums[e]])
    obj("version", [("PG_VERSION_STRING", "\\\"%s\\\"", "PG_VERSION_STRING"),
                    ("pg_version", "\\\"%s\\\"", "pg_version()")])
    # the default configuration: scalars, enums as int, arrays element by element
    lines.append('key("defaults", 0); printf("{");')
    for k, (ctype, f, dims) in enumerate(structs["PgConfig"]):
        fmt, cast = SCALAR_FORMAT.get(ctype, ("%ld", "long"))  # enums
        lines.append(f'key("{f}", {int(k == 0)});')
        if dims:
            lines.append(f'printf("["); for (i = 0; i < sizeof(cfg.{f}) / sizeof(cfg.{f}[0]); '
                         f'++i) {{ printf("%s{fmt}", i ? ", " : "", ({cast})cfg.{f}[i]); }} '
                         f'printf("]");')
        else:
            lines.append(f'printf("{fmt}", ({cast})cfg.{f});')
    lines += ['printf("}");', 'printf("}\\n"); f = 0; return f; }']
    return "\n".join(lines) + "\n"


@pytest.fixture(scope="module")
def c_facts(tmp_path_factory: pytest.TempPathFactory) -> dict:
    cc = shutil.which("cc") or shutil.which("gcc") or shutil.which("clang")
    if cc is None:
        pytest.fail("no C compiler (cc) on PATH: the layout oracle needs one")
    text = _headers()
    tmp = tmp_path_factory.mktemp("layout")
    (tmp / "layout.c").write_text(c_program(text))
    sources = sorted(str(p) for p in (ROOT / "kernel" / "src").glob("*.c"))
    exe = tmp / "layout"
    subprocess.run([cc, "-std=c99", "-O0", "-I", str(ROOT / "kernel" / "include"), "-I",
                    str(ROOT / "kernel" / "src"), str(tmp / "layout.c"), *sources, "-lm", "-o",
                    str(exe)], check=True, capture_output=True, text=True)
    out = subprocess.run([str(exe)], check=True, capture_output=True, text=True).stdout
    facts = json.loads(out)
    facts["parsed"] = {"structs": parse_structs(text), "enums": parse_enums(text)}
    return facts


# ---- layout ---------------------------------------------------------------------------------
@pytest.mark.parametrize("struct", STRUCTS)
def test_struct_layout_matches_c(c_facts: dict, struct: str) -> None:
    assert ffi.sizeof(struct) == c_facts["sizeof"][struct]
    c_layout = c_facts[f"layout {struct}"]
    cffi_fields = dict(ffi.typeof(struct).fields)
    assert set(cffi_fields) == set(c_layout), "cffi declares other fields than the header"
    for name, (offset, size) in c_layout.items():
        assert cffi_fields[name].offset == offset, f"{struct}.{name} offset"
        assert ffi.sizeof(cffi_fields[name].type) == size, f"{struct}.{name} size"


def test_kernel_views_cover_the_c_fields(c_facts: dict) -> None:
    k = Kernel()
    layout = c_facts["layout PgInput"]
    for name in ("robot_pos", "robot_vel", "window", "human_pos", "human_radius", "human_age",
                 "human_vel", "human_has_vel"):
        view = getattr(k, name)
        assert view.nbytes == layout[name][1], name
        assert view.ctypes.data == int(ffi.cast("uintptr_t", k.cdata_in)) + layout[name][0], name
    assert k.window.shape == (k.R, k.S, 3)
    assert k.human_has_vel.dtype == np.uint8


def test_capacities_and_limits_match_c(c_facts: dict) -> None:
    caps, limits = c_facts["capacities"], c_facts["limits"]
    for name, value in caps.items():
        assert getattr(lib, name) == value, name
    assert (Kernel.R, Kernel.S, Kernel.H) == (caps["PG_MAX_ROBOT_POINTS"],
                                              caps["PG_MAX_SAMPLES"], caps["PG_MAX_KEYPOINTS"])
    assert pg.Path.MAX_WAYPOINTS == caps["PG_MAX_WAYPOINTS"]
    for name, value in limits.items():
        assert getattr(lib, name) == value, name


# ---- enums ----------------------------------------------------------------------------------
def test_statuses_match_c(c_facts: dict) -> None:
    statuses = c_facts["statuses"]
    count = statuses.pop("PG_STATUS_COUNT")[0]
    assert len(Status) == count == len(statuses) == lib.PG_STATUS_COUNT
    for name, (value, text) in statuses.items():
        assert text == name, f"pg_status_str({value}) = {text!r}"
        assert Status[name] == value, name
    assert Status.PG_OK == 0
    assert ffi.string(lib.pg_status_str(count)).decode() == "PG_STATUS_UNKNOWN"


def test_faults_match_c(c_facts: dict) -> None:
    faults = dict(c_facts["faults"])
    all_bits = faults.pop("PG_FAULT_ALL")[0]
    assert {f.name for f in Fault} == set(faults)
    combined = 0
    for name, (bit, text) in faults.items():
        assert text == name and Fault[name] == bit, name
        assert bit & (bit - 1) == 0, f"{name} is not one bit"
        combined |= bit
    assert combined == all_bits == lib.PG_FAULT_ALL


def test_python_enums_match_c(c_facts: dict) -> None:
    values = c_facts["enums"]
    for enum_type, (py, prefix) in PY_ENUMS.items():
        names = [c for c in c_facts["parsed"]["enums"][enum_type] if not c.endswith("_COUNT")]
        assert {prefix + m.name for m in py} == set(names), enum_type
        for m in py:
            assert m.value == values[prefix + m.name], prefix + m.name


def test_version_matches_c(c_facts: dict) -> None:
    v = c_facts["version"]
    assert pg.__version__ == v["PG_VERSION_STRING"] == v["pg_version"]
    parts = (lib.PG_VERSION_MAJOR, lib.PG_VERSION_MINOR, lib.PG_VERSION_PATCH)
    assert v["pg_version"] == ".".join(str(p) for p in parts)


# ---- defaults -------------------------------------------------------------------------------
def test_default_config_matches_c(c_facts: dict) -> None:
    defaults = c_facts["defaults"]
    cfg = Config()
    assert set(defaults) == {n for n, _ in ffi.typeof("PgConfig").fields}
    for name, value in defaults.items():
        if name == "alpha":
            assert list(cfg.alpha) == value
        else:
            assert getattr(cfg.cdata, name) == value, name
    d = cfg.to_dict()
    assert d["alpha"] == value_trimmed(defaults)
    assert d["orb_source"] == OrbSource(defaults["orb_source"]).name.lower()
    assert cfg.validate() == Status.PG_OK


def value_trimmed(defaults: dict) -> list[float]:
    return defaults["alpha"][: defaults["window_n"] + 1]


def test_reference_model_mirrors_c_defaults(c_facts: dict) -> None:
    reference = pytest.importorskip("analysis.reference")
    ref = reference.Config()
    for name, value in c_facts["defaults"].items():
        got = getattr(ref, name)
        if isinstance(got, str):  # enums by C name
            got = c_facts["enums"][got]
        if name == "alpha":
            assert list(got) == value
        else:
            assert got == value, name
    # the limits by their names without PG_ (the model never reads PG_LIMIT_PHASE_RATE)
    for name, value in c_facts["limits"].items():
        if name != "PG_LIMIT_PHASE_RATE":
            assert getattr(reference, name.removeprefix("PG_")) == value, name


# ---- two tiers: core never raises, convenience raises ConfigError naming the argument -----
X, V, XH = np.zeros(3), np.array([0.3, 0.0, 0.0]), np.array([0.4, 0.0, 0.0])
SAMPLES = np.array([[0.0, 0.0, 0.0], [0.01, 0.0, 0.0], [0.02, 0.0, 0.0], [0.03, 0.0, 0.0]])
XH_W = np.array([0.1, 0.0, 0.0])
ALPHA = np.array([4.0, 3.0, 2.0, 1.0])

BAD_PARAMETERS = [
    # (convenience call, core call, argument named, status)
    (lambda: pg.impulse_orb(X, V, XH, 0.0, 1.5), "kappa_in", "PG_ERR_CFG_KAPPA_IN"),
    (lambda: pg.impulse_orb(X, V, XH, -0.5, 1.5), "kappa_in", "PG_ERR_CFG_KAPPA_IN"),
    (lambda: pg.impulse_orb(X, V, XH, math.nan, 1.5), "kappa_in", "PG_ERR_CFG_KAPPA_IN"),
    (lambda: pg.impulse_orb(X, V, XH, 0.5, 0.0), "kappa_out", "PG_ERR_CFG_KAPPA_OUT"),
    (lambda: pg.impulse_orb(X, V, XH, 1.5, 0.5), "kappa_out", "PG_ERR_CFG_KAPPA_OUT"),
    (lambda: pg.impulse_orb(X, V, XH, 0.5, 1.5, source="sideways"), "source",
     "PG_ERR_CFG_ORB_SOURCE"),
    (lambda: pg.impulse_orb(X, V, XH, 0.5, 1.5, source=2), "source", "PG_ERR_CFG_ORB_SOURCE"),
    (lambda: pg.impulse_orb(X, V, XH, 0.5, 1.5, source=-1), "source", "PG_ERR_CFG_ORB_SOURCE"),
    (lambda: pg.prognosis_window(SAMPLES, XH_W, ALPHA, 0.0, 0.15), "r_in", "PG_ERR_CFG_R_IN"),
    (lambda: pg.prognosis_window(SAMPLES, XH_W, ALPHA, 0.2, 0.15), "r_out", "PG_ERR_CFG_R_OUT"),
    (lambda: pg.prognosis_window(SAMPLES, XH_W, [4.0, -3.0, 2.0, 1.0], 0.05, 0.15), "alpha",
     "PG_ERR_CFG_ALPHA"),
    (lambda: pg.prognosis_window(SAMPLES, XH_W, np.zeros(4), 0.05, 0.15), "alpha",
     "PG_ERR_CFG_ALPHA"),
    (lambda: pg.prognosis_window(SAMPLES, XH_W, [4.0, math.nan, 2.0, 1.0], 0.05, 0.15), "alpha",
     "PG_ERR_CFG_ALPHA"),
    (lambda: pg.prognosis_window(SAMPLES, XH_W, ALPHA[:3], 0.05, 0.15), "alpha",
     "PG_ERR_CFG_ALPHA"),
    (lambda: pg.prognosis_window(SAMPLES[:1], XH_W, ALPHA[:1], 0.05, 0.15), "samples",
     "PG_ERR_CFG_WINDOW_N"),
    (lambda: pg.fuse(0.2, 0.4, -0.5, 0.5), "beta_io", "PG_ERR_CFG_BETA"),
    (lambda: pg.fuse(0.2, 0.4, 0.5, -0.5), "beta_pw", "PG_ERR_CFG_BETA"),
    (lambda: pg.fuse(0.2, 0.4, 0.5, math.inf), "beta_pw", "PG_ERR_CFG_BETA"),
    (lambda: pg.fuse(0.2, 0.4, 0.0, 0.0), "beta_io/beta_pw", "PG_ERR_CFG_BETA_ZERO"),
    (lambda: pg.fuse(0.2, 0.4, 0.5, 0.5, fusion="min"), "fusion", "PG_ERR_CFG_FUSION"),
    (lambda: pg.fuse(0.2, 0.4, 0.5, 0.5, fusion=5), "fusion", "PG_ERR_CFG_FUSION"),
    (lambda: pg.rsz(X, XH, radius=-1.0), "radius", "PG_ERR_CFG_RSZ"),
    (lambda: pg.rsz(X, XH, speed_factor=1.5), "speed_factor", "PG_ERR_CFG_RSZ"),
    # the raw blends check their kappas (the C functions' precondition)
    (lambda: pg.orb_blend(0.3, 0.0, 1.5), "kappa_in", "PG_ERR_CFG_KAPPA_IN"),
    (lambda: pg.orb_blend(0.3, 1.0e-4, 1.5), "kappa_in", "PG_ERR_CFG_KAPPA_IN"),
    (lambda: pg.orb_blend(0.3, 0.5, math.nan), "kappa_out", "PG_ERR_CFG_KAPPA_OUT"),
    (lambda: pg.orb_shaped(0.3, 1.5, 0.5), "kappa_out", "PG_ERR_CFG_KAPPA_OUT"),
    (lambda: pg.orb_shaped(0.3, math.inf, 2.0), "kappa_in", "PG_ERR_CFG_KAPPA_IN"),
]


@pytest.mark.parametrize("call,argument,status", BAD_PARAMETERS)
def test_convenience_raises_config_error_naming_the_argument(call, argument, status) -> None:
    with pytest.raises(ConfigError) as info:
        call()
    err = info.value
    assert isinstance(err, ValueError) and isinstance(err, PhaseguardError)
    assert err.parameter == argument
    assert err.status == Status[status]
    assert argument in str(err) and status in str(err)


CORE_BAD_PARAMETERS = [
    (lambda: pg.impulse_orb_status(X, V, XH, 0.0, 1.5), "PG_ERR_CFG_KAPPA_IN"),
    (lambda: pg.impulse_orb_status(X, V, XH, 1.5, 0.5), "PG_ERR_CFG_KAPPA_OUT"),
    (lambda: pg.impulse_orb_status(X, V, XH, 0.5, 1.5, source="sideways"),
     "PG_ERR_CFG_ORB_SOURCE"),
    (lambda: pg.impulse_orb_status(X, V, XH, 0.5, 1.5, source=-1), "PG_ERR_CFG_ORB_SOURCE"),
    (lambda: pg.prognosis_window_status(SAMPLES, XH_W, ALPHA, 0.2, 0.15), "PG_ERR_CFG_R_OUT"),
    (lambda: pg.prognosis_window_status(SAMPLES, XH_W, -ALPHA, 0.05, 0.15), "PG_ERR_CFG_ALPHA"),
    (lambda: pg.prognosis_window_status(SAMPLES, XH_W, 1e-7 * ALPHA / ALPHA.max(), 0.05, 0.15),
     "PG_ERR_CFG_ALPHA"),
    (lambda: pg.prognosis_window_status(SAMPLES, XH_W, ALPHA[:2], 0.05, 0.15),
     "PG_ERR_CFG_ALPHA"),
    (lambda: pg.fuse_status(0.2, 0.4, 0.0, 0.0), "PG_ERR_CFG_BETA_ZERO"),
    (lambda: pg.fuse_status(0.2, 0.4, 0.5, 0.5, fusion="min"), "PG_ERR_CFG_FUSION"),
]


@pytest.mark.parametrize("call,status", CORE_BAD_PARAMETERS)
def test_core_tier_returns_failsafe_on_bad_parameters(call, status) -> None:
    gamma, st = call()
    assert (gamma, st) == (1.0, Status[status])


BAD_MEASUREMENTS = [
    # (function, arguments, keyword arguments, status of the core twin)
    ("impulse_orb", ([math.nan, 0, 0], V, XH, 0.5, 1.5), {}, "PG_ERR_NONFINITE"),
    ("impulse_orb", (X, [0.3, math.inf, 0], XH, 0.5, 1.5), {}, "PG_ERR_NONFINITE"),
    ("impulse_orb", (X, V, [101.0, 0, 0], 0.5, 1.5), {}, "PG_ERR_RANGE"),
    ("impulse_orb", (X, [0, 0, -100.5], XH, 0.5, 1.5), {"source": "shaped"}, "PG_ERR_RANGE"),
    ("impulse_orb", (X, V, XH, 0.5, 1.5), {"margin": -0.01}, "PG_ERR_RANGE"),
    ("prognosis_window", (SAMPLES, [0, math.nan, 0], ALPHA, 0.05, 0.15), {},
     "PG_ERR_NONFINITE"),
    ("prognosis_window", (SAMPLES * [[1], [1], [1], [1e4]], XH_W, ALPHA, 0.05, 0.15), {},
     "PG_ERR_RANGE"),
    ("fuse", (math.nan, 0.0, 0.5, 0.5), {}, "PG_ERR_NONFINITE"),
    ("fuse", (0.0, 1.5, 0.5, 0.5), {"fusion": "max"}, "PG_ERR_RANGE"),
]


@pytest.mark.parametrize("function,args,kwargs,status", BAD_MEASUREMENTS)
def test_bad_measurements_return_failsafe_without_raising(function, args, kwargs, status) -> None:
    assert getattr(pg, function)(*args, **kwargs) == 1.0
    assert getattr(pg, function + "_status")(*args, **kwargs) == (1.0, Status[status])


def test_config_errors_name_the_field() -> None:
    with pytest.raises(ConfigError) as info:
        Config(orb_source="sideways")
    assert info.value.parameter == "orb_source"
    with pytest.raises(ConfigError) as info:
        Config(fusion=7)
    assert info.value.parameter == "fusion"
    cfg = Config(kappa_in=-1.0)
    assert cfg.validate() == Status.PG_ERR_CFG_KAPPA_IN
    with pytest.raises(ConfigError) as info:
        cfg.check()
    assert info.value.parameter == "kappa_in"
    with pytest.raises(ConfigError) as info:
        Config(alpha=np.zeros(4)).check()
    assert info.value.parameter == "alpha"
    for n in (-1, 2**40):  # counts that do not fit the C field
        with pytest.raises(ConfigError) as info:
            Config(window_n=n)
        assert info.value.parameter == "window_n"
    with pytest.raises(ConfigError) as info:
        Config(window_n=70).check()
    assert info.value.parameter == "window_n"


def test_kernel_step_never_raises_and_step_checked_does() -> None:
    k = Kernel(Config(r_in_h=0.5, r_out_h=0.1))
    k.set_robot([X], [V], [SAMPLES])
    k.set_humans([XH])
    assert k.step() == Status.PG_ERR_CFG_R_OUT
    assert k.gamma == 1.0 and k.output().faults == Fault.PG_FAULT_CONFIG
    with pytest.raises(ConfigError):
        k.step_checked()
    k = Kernel()
    k.set_robot([X], [V], [SAMPLES])
    k.set_humans([[math.nan, 0.0, 0.0]])
    assert k.step() == Status.PG_ERR_NONFINITE
    with pytest.raises(InputError) as info:
        k.step_checked()
    assert "PG_FAULT_HUMAN_POS" in str(info.value) and info.value.status == Status.PG_ERR_NONFINITE
    k.set_humans([XH])
    out = k.step_checked()
    assert out.status == Status.PG_OK and 0.0 <= out.gamma <= 1.0


@pytest.mark.parametrize("function,names", [
    ("impulse_orb", ["x", "xd_dot", "xh", "kappa_in", "kappa_out"]),
    ("prognosis_window", ["samples", "xh", "alpha", "r_in", "r_out"]),
    ("fuse", ["gamma_io", "gamma_pw", "beta_io", "beta_pw"]),
])
def test_issue_signatures(function, names) -> None:
    """The names and positional arguments the issue asks for; the rest keyword-only."""
    params = inspect.signature(getattr(pg, function)).parameters.values()
    positional = [p.name for p in params if p.kind == p.POSITIONAL_OR_KEYWORD]
    assert positional == names
    assert all(p.kind == p.KEYWORD_ONLY for p in params if p.name not in names)


def test_issue_calls_return_floats() -> None:
    assert isinstance(pg.impulse_orb(X, V, XH, 0.5, 1.5), float)
    assert isinstance(pg.prognosis_window(SAMPLES, XH_W, ALPHA, 0.05, 0.15), float)
    assert isinstance(pg.fuse(0.2, 0.4, 0.5, 0.5), float)
    # samples are (n + 1, 3): any other shape is a programming error, not a measurement
    with pytest.raises(ValueError):
        pg.prognosis_window(SAMPLES.T, XH_W, ALPHA[:3], 0.05, 0.15)
