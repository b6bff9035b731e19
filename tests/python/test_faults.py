"""pg_step fail-safe: every fault class gives gamma = 1 and names itself exactly.

Oracle: docs/semantics.md section 6 (check order, statuses, fault bits, the first bad element,
the phase after a fault), restated below as a table per fault class; the reference model's
check_input is compared separately in test_reference.py.
Invariants, for a valid random tick and configuration with one injected fault (or two):
- status, fault bits, bad_field and bad_index are those of the class (the first in check order
  when there are two; both bits set);
- every gamma is 1, no output field is NaN, and omega_target = 0;
- configuration and phase-state faults leave the phase at rest at the old phase; measurement and
  count faults brake it through the limiter (the limiter's own next state toward 0);
- stale keypoints (max_age < age <= 1e6) give PG_ERR_STALE naming the first stale keypoint;
- NULL pointers give PG_ERR_NULL; any garbage whatsoever still gives gamma in [0, 1], never NaN.
Broken variants: SanitizingLaws (NaN/Inf/range hidden), StaleDropped (stale keypoints dropped),
ClampedCounts (counts clamped to the capacities), DefaultsOnBadConfig (default configuration
instead of a bad one).
Random: Hypothesis (see conftest.py).
"""

from __future__ import annotations

import dataclasses
import math

import broken
import numpy as np
from hypothesis import given
from hypothesis import strategies as st
from impls import KERNEL, Tick
from phaseguard import Config, Fault, Kernel, Status, ffi, lib
from support import bad_float, caught, configs, finite, holds, prop_settings, ticks

GAMMAS = ("gamma_io", "gamma_pw", "gamma_ssm", "gamma_rsz", "gamma_fused", "gamma")
# fields in check order (docs/semantics.md 6.5); ages and staleness share the keypoint loop
ORDER = ["PG_FAULT_ROBOT_POS", "PG_FAULT_ROBOT_VEL", "PG_FAULT_WINDOW", "PG_FAULT_HUMAN_POS",
         "PG_FAULT_HUMAN_RADIUS", "PG_FAULT_HUMAN_AGE", "PG_FAULT_HUMAN_VEL"]
LIMITS = {"PG_FAULT_ROBOT_POS": 100.0, "PG_FAULT_ROBOT_VEL": 100.0, "PG_FAULT_WINDOW": 100.0,
          "PG_FAULT_HUMAN_POS": 100.0, "PG_FAULT_HUMAN_VEL": 100.0}


@st.composite
def bad_value(draw, lo: float, hi: float) -> tuple[float, str]:
    """A value outside [lo, hi] and its status: NaN/Inf, or finite beyond the range."""
    if draw(st.booleans()):
        return draw(bad_float), "PG_ERR_NONFINITE"
    if draw(st.booleans()):  # below lo (and never -0.0 for lo = 0, which is in range)
        below = math.nextafter(lo, -math.inf) if lo != 0.0 else -5e-324
        return draw(st.floats(-1e300, below)), "PG_ERR_RANGE"
    return draw(st.floats(hi, 1e300, exclude_min=True)), "PG_ERR_RANGE"


@st.composite
def injection(draw, cfg: Config, tick: Tick, field: str) -> tuple[Tick, str, int]:
    """The tick with one bad element in ``field``; (tick, status, index) expected."""
    t = tick.copy()
    nr, nw, nh = t.counts()
    c = draw(st.integers(0, 2))
    if field in ("PG_FAULT_ROBOT_POS", "PG_FAULT_ROBOT_VEL", "PG_FAULT_WINDOW"):
        lim = LIMITS[field]
        value, status = draw(bad_value(-lim, lim))
        i = draw(st.integers(0, (nw if field == "PG_FAULT_WINDOW" else nr) - 1))
        if field == "PG_FAULT_ROBOT_POS":
            t.robot_pos[i, c] = value
        elif field == "PG_FAULT_ROBOT_VEL":
            t.robot_vel[i, c] = value
        else:
            t.window[i, draw(st.integers(0, cfg.window_n)), c] = value
        return t, status, i
    h = draw(st.integers(0, nh - 1))
    if field == "PG_FAULT_HUMAN_POS":
        value, status = draw(bad_value(-100.0, 100.0))
        t.human_pos[h, c] = value
    elif field == "PG_FAULT_HUMAN_RADIUS":
        t.human_radius[h], status = draw(bad_value(0.0, 10.0))
    elif field == "PG_FAULT_HUMAN_AGE":
        t.human_age[h], status = draw(bad_value(0.0, 1.0e6))
    elif field == "PG_FAULT_STALE":
        t.human_age[h], status = draw(st.floats(cfg.max_age, 1.0e6, exclude_min=True)), \
            "PG_ERR_STALE"
    elif draw(st.booleans()):  # PG_FAULT_HUMAN_VEL: a flag that is not 0 or 1
        t.human_has_vel[h], status = draw(st.integers(2, 255)), "PG_ERR_RANGE"
    else:  # ... or a bad measured velocity
        value, status = draw(bad_value(-100.0, 100.0))
        t.human_has_vel[h], t.human_vel[h, c] = 1, value
    return t, status, h


def _assert_failsafe(out, what: str) -> None:
    for g in GAMMAS:
        assert getattr(out, g) == 1.0, f"{what}: {g} = {getattr(out, g)}"
    for k, v in dataclasses.asdict(out).items():
        if isinstance(v, float):
            assert not math.isnan(v), f"{what}: {k} is NaN"
    assert out.omega_target == 0.0, f"{what}: omega_target {out.omega_target}"


def _braked(cfg: Config, tick: Tick) -> tuple[float, float, float]:
    """The limiter's next state toward 0 from the tick's phase (the kernel's own limiter)."""
    return KERNEL.phase_advance(cfg, tick.phase, 0.0)[1]


def check_measurement_faults(impl) -> None:
    fields = st.sampled_from(ORDER + ["PG_FAULT_STALE"])

    @prop_settings(impl)
    # an age fault and a stale age on the same keypoint would overwrite each other: not both
    @given(data=st.data(), fields=st.lists(fields, min_size=1, max_size=2, unique=True).filter(
        lambda f: not {"PG_FAULT_HUMAN_AGE", "PG_FAULT_STALE"} <= set(f)))
    def prop(data, fields):
        cfg = data.draw(configs(law=None))
        tick = data.draw(ticks(cfg))
        phi, om = data.draw(finite(0.0, 1.0)), data.draw(finite(0.0, cfg.omega))
        tick.phase = (phi, om, 0.0)
        expected = []
        for f in fields:
            tick, status, index = data.draw(injection(cfg, tick, f))
            expected.append((f, status, index))
        out = impl.step(cfg, tick)
        # the first in check order; ages and staleness by keypoint index
        rank = {f: ORDER.index(f if f != "PG_FAULT_STALE" else "PG_FAULT_HUMAN_AGE")
                for f in fields}
        first = min(expected, key=lambda e: (rank[e[0]], e[2] if rank[e[0]] == 5 else 0))
        what = f"faults {expected}"
        assert out.status == Status[first[1]], f"{what}: status {out.status.name}"
        assert out.bad_field == Fault[first[0]], f"{what}: bad_field {out.bad_field!r}"
        assert out.bad_index == first[2], f"{what}: bad_index {out.bad_index}"
        assert out.faults == sum(Fault[f] for f in fields), f"{what}: faults {out.faults!r}"
        _assert_failsafe(out, what)
        assert (out.phi, out.omega_star) == _braked(cfg, tick)[:2], f"{what}: phase not braked"

    prop()


def check_stale(impl) -> None:
    @prop_settings(impl)
    @given(data=st.data(), max_age=st.sampled_from([0.0, 0.05, 0.1]) | finite(0.0, 10.0))
    def prop(data, max_age):
        cfg = data.draw(configs(law=None))
        cfg.max_age = max_age
        tick = data.draw(ticks(cfg))
        nh = len(tick.human_pos)
        stale = data.draw(st.lists(st.integers(0, nh - 1), min_size=1, unique=True))
        for h in stale:
            tick.human_age[h] = data.draw(st.floats(max_age, 1.0e6, exclude_min=True))
        out = impl.step(cfg, tick)
        assert out.status == Status.PG_ERR_STALE, f"stale {stale}: {out.status.name}"
        assert (out.faults, out.bad_field, out.bad_index) == (
            Fault.PG_FAULT_STALE, Fault.PG_FAULT_STALE, min(stale)), f"stale {stale}"
        _assert_failsafe(out, f"stale {stale}")

    prop()


def check_count_faults(impl) -> None:
    @prop_settings(impl)
    @given(data=st.data(), kind=st.sampled_from(["no robot", "robots", "humans", "windows",
                                                 "no window"]))
    def prop(data, kind):
        cfg = data.draw(configs(law="fused"))
        tick = data.draw(ticks(cfg))
        nr = len(tick.robot_pos)
        if kind == "no robot":
            tick.n_robot = 0
        elif kind == "robots":
            tick.n_robot = data.draw(st.integers(lib.PG_MAX_ROBOT_POINTS + 1, 2**32 - 1))
        elif kind == "humans":
            tick.n_human = data.draw(st.integers(lib.PG_MAX_KEYPOINTS + 1, 2**32 - 1))
        elif kind == "windows":
            tick.n_window_points = data.draw(st.integers(nr + 1, 2**32 - 1))
        else:  # the fused law uses the window but no point carries one
            cfg.beta_pw = data.draw(finite(0.01, 1.0))
            tick.n_window_points = 0
        out = impl.step(cfg, tick)
        what = f"count fault {kind} {tick.counts()}"
        assert out.status == Status.PG_ERR_COUNT, f"{what}: {out.status.name}"
        assert (out.faults, out.bad_field, out.bad_index) == (
            Fault.PG_FAULT_COUNT, Fault.PG_FAULT_COUNT, -1), what
        _assert_failsafe(out, what)
        assert (out.phi, out.omega_star) == _braked(cfg, tick)[:2], f"{what}: phase not braked"

    prop()


# (field, bad value, status): one parameter out of its range at a time
BAD_CONFIG = [("kappa_in", 0.0, "KAPPA_IN"), ("kappa_in", math.nan, "KAPPA_IN"),
              ("kappa_in", 5e-4, "KAPPA_IN"),
              ("kappa_out", -1.0, "KAPPA_OUT"), ("orb_source", 2, "ORB_SOURCE"),
              ("window_n", 0, "WINDOW_N"), ("window_n", 65, "WINDOW_N"),
              ("window_delta", 1.5, "WINDOW_DELTA"), ("r_in_h", 0.0, "R_IN"),
              ("r_out_h", 0.0, "R_OUT"), ("beta_io", -1.0, "BETA"),
              ("beta_pw", math.inf, "BETA"), ("fusion", 9, "FUSION"), ("law", 4, "LAW"),
              ("ssm_floor", 2, "LAW"), ("ssm_deceleration", 0.0, "SSM"),
              ("rsz_speed_factor", 1.5, "RSZ"), ("max_age", -1.0, "MAX_AGE"),
              ("sensor_uncertainty", 11.0, "UNCERTAINTY"), ("omega", -0.1, "OMEGA"),
              ("dt", 0.0, "DT"), ("phase_acc_max", 0.0, "LIMITER"),
              ("phase_jerk_max", math.nan, "LIMITER"), ("phase_mode", 2, "PHASE_MODE")]


def check_config_and_phase_faults(impl) -> None:
    @prop_settings(impl)
    @given(data=st.data(), which=st.one_of(st.sampled_from(BAD_CONFIG), st.sampled_from(
        ["phi", "omega", "rate"])))
    def prop(data, which):
        cfg = data.draw(configs(law=None))
        tick = data.draw(ticks(cfg))
        phi = data.draw(finite(0.0, 1.0))
        tick.phase = (phi, data.draw(finite(0.0, cfg.omega)), 0.0)
        if isinstance(which, tuple):
            field, value, status = which
            setattr(cfg.cdata, field, value)  # the raw C field: enums too
            want = (Status["PG_ERR_CFG_" + status], Fault.PG_FAULT_CONFIG)
        else:
            bad, _ = data.draw(bad_value(0.0, 1.0)) if which == "phi" else (None, None)
            if which == "phi":
                tick.phase = (bad, 0.0, 0.0)
            elif which == "omega":
                tick.phase = (phi, data.draw(st.floats(cfg.omega, 1e300, exclude_min=True) |
                                             st.floats(-1e300, -5e-324)), 0.0)
            else:
                acc = cfg.phase_acc_max
                tick.phase = (phi, 0.0, data.draw(st.floats(acc, 1e300, exclude_min=True)))
            want = (Status.PG_ERR_PHASE_STATE, Fault.PG_FAULT_PHASE)
        out = impl.step(cfg, tick)
        what = f"{which}"
        assert (out.status, out.faults, out.bad_field, out.bad_index) == (*want, want[1], -1), \
            f"{what}: {out.status.name}, {out.faults!r}, {out.bad_index}"
        _assert_failsafe(out, what)
        old = tick.phase[0]
        rest = min(max(old, 0.0), 1.0) if math.isfinite(old) else 0.0
        assert (out.phi, out.omega_star) == (rest, 0.0), f"{what}: not at rest at {rest}"

    prop()


def test_measurement_faults_kernel():
    holds(check_measurement_faults, KERNEL)


def test_measurement_faults_catch_sanitizer():
    caught(check_measurement_faults, broken.SanitizingLaws())


def test_stale_kernel():
    holds(check_stale, KERNEL)


def test_stale_catches_dropped_keypoints():
    caught(check_stale, broken.StaleDropped())


def test_count_faults_kernel():
    holds(check_count_faults, KERNEL)


def test_count_faults_catch_clamped_counts():
    caught(check_count_faults, broken.ClampedCounts())


def test_config_and_phase_faults_kernel():
    holds(check_config_and_phase_faults, KERNEL)


def test_config_and_phase_faults_catch_defaults_fallback():
    caught(check_config_and_phase_faults, broken.DefaultsOnBadConfig())


def test_null_pointers():
    cfg, k = Config(), Kernel()
    out = ffi.new("PgOutput*")
    for c, i in ((ffi.NULL, k.cdata_in), (cfg.cdata, ffi.NULL), (ffi.NULL, ffi.NULL)):
        assert lib.pg_step(c, i, out) == Status.PG_ERR_NULL
        assert (out.faults, out.bad_field, out.bad_index) == (Fault.PG_FAULT_NULL,) * 2 + (-1,)
        assert out.gamma == out.gamma_io == out.gamma_pw == 1.0 and out.omega_star == 0.0
    assert lib.pg_step(cfg.cdata, k.cdata_in, ffi.NULL) == Status.PG_ERR_NULL


def test_garbage_input_still_in_range(rng, count):
    """A fuzz smoke test, no property check: random bytes in every PgInput field (and in the
    counts) still give gamma in [0, 1] and no NaN."""
    k = Kernel(Config(orb_source="shaped", ssm_floor=True))
    raw = np.frombuffer(ffi.buffer(k.cdata_in), dtype=np.uint8)
    for _ in range(count):
        raw[:] = rng.integers(0, 256, raw.size, dtype=np.uint8)
        if rng.random() < 0.5:  # valid counts, so that the element checks run
            k.n_robot, k.n_window_points, k.n_human = 3, 2, 5
        st_ = k.step()
        out = k.output()
        assert 0.0 <= out.gamma <= 1.0 and (st_ == Status.PG_OK or out.gamma == 1.0)
        assert not any(math.isnan(v) for v in dataclasses.asdict(out).values()
                       if isinstance(v, float))
