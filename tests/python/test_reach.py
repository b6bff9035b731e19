"""Reachability analysis (analysis/reach): CasADi vs kernel, known closed-form answers, a weakened
law reported unsafe, determinism for a seed, the limiter's stopping bound, the default search's
side-entry witness against the orb (and that it needs the structured side starts), the proved
any-geometry bound against the kernel's braking and against the search."""

from __future__ import annotations

import casadi as ca
import numpy as np
import phaseguard as pg
import pytest

from analysis import casadi_laws as cl
from analysis.reach import bounds, cases, falsify, resim, search
from analysis.reach.human import Motion
from analysis.reach.model import SystemModel

SMALL = search.Settings(nodes=15, segments=6, horizon_static=1.0, horizon_moving=1.2,
                        horizon_contact=1.2, starts=1, max_iter=25, max_cpu=10.0)
IDEAL = SystemModel(robot_lag=0.0, sensing_error=0.0, human_radius=0.0)


@pytest.fixture
def step_orb(monkeypatch: pytest.MonkeyPatch) -> str:
    """kappa_in = kappa_out: gamma steps 0 -> 1 on the inner sphere."""
    monkeypatch.setitem(cases.PARAM_SETS, "step", {"kappa_in": 0.5, "kappa_out": 0.5})
    return "step"


@pytest.mark.parametrize("law,pset,scen", [("fused_ssm", "III-C", "cosine"),
                                           ("orb_shaped", "I", "straight")])
def test_casadi_matches_kernel_on_closed_loop(law: str, pset: str, scen: str) -> None:
    sc = cases.SCENARIOS[scen]
    cfg = cases.make_config(law, pset, sc.omega())
    mo = Motion((sc.guesses[0][0] + 0.3, 0.03), ((-6.0, -0.5), (0.0, 0.0), (3.0, 0.2)), 0.2)
    tr = resim.simulate(cfg, sc, SystemModel(), mo, (0.005, -0.005), horizon=1.5, record=True)
    n = cfg.window_n
    f = cl.aggregate_function(1, 1, n, cfg).map(len(tr.t))
    ins = tr.inputs
    res = f(ins["robot_pos"].T, ins["robot_vel"].T,
            np.concatenate([ins["window"][k].T for k in range(len(tr.t))], axis=1),
            ins["human_pos"].T, np.full((1, len(tr.t)), SystemModel().human_radius),
            np.zeros((1, len(tr.t))))
    gamma = np.array(res[0]).ravel()
    assert np.ptp(tr.outputs["gamma"]) > 0.1  # the trajectory exercises the laws
    np.testing.assert_allclose(gamma, tr.outputs["gamma"], rtol=0, atol=1e-12)
    for name in ("gamma_io", "gamma_pw", "gamma_ssm"):
        got = np.array(res[cl.OUTPUT_NAMES.index(name)]).ravel()
        np.testing.assert_allclose(got, tr.outputs[name], rtol=0, atol=1e-12)


def test_codegen_compiles(tmp_path) -> None:
    f = cl.aggregate_function(2, 3, 3, pg.Config(orb_source="shaped"))
    cg = ca.CodeGenerator("pg_agg.c")
    cg.add(f)
    cg.generate(str(tmp_path) + "/")
    assert (tmp_path / "pg_agg.c").stat().st_size > 1000


def test_static_headon_rest_at_stand_off(step_orb: str) -> None:
    """Ideal tracking, static point human straight ahead, constant speed: the robot rests at
    2 kappa_in v minus the limiter's jerk-limited stopping travel."""
    pr = search.Problem("orb_nominal", step_orb, "straight", "static", IDEAL, SMALL)
    r = pr.run(seed=0)
    v, k_in, om, length = 0.3, 0.5, pr.cfg.omega, pr.sc.path.length
    a, j, dt = pr.cfg.phase_acc_max, pr.cfg.phase_jerk_max, pr.cfg.dt
    stop = length * 0.5 * om * (om / a + a / j)  # exact jerk-limited stop, zero initial rate
    found = r["value"]
    assert r["best"]["at_rest"] and not r["best"]["contact"]
    assert 2 * k_in * v - stop - 3 * dt * v - 1e-4 <= found <= 2 * k_in * v - stop + 1e-3
    b = bounds.static_bound("orb_nominal", pr.cfg, pr.sc, IDEAL)
    assert b["d_rest_min"] <= found  # the proved bound holds ...
    assert found - b["d_rest_min"] < 0.01  # ... and is tight


def test_weakened_law_is_reported_unsafe(monkeypatch: pytest.MonkeyPatch) -> None:
    """gamma capped at 0.5: the mean with a window that never fires (r_in,h = r_out,h = 1 mm)."""
    monkeypatch.setitem(cases.PARAM_SETS, "capped", {"beta_io": 1.0, "beta_pw": 1.0,
                                                     "kappa_in": 0.25, "kappa_out": 0.75,
                                                     "r_in_h": 1e-3, "r_out_h": 1e-3})
    pr = search.Problem("fused_mean", "capped", "straight", "static", IDEAL,
                        search.Settings(**{**SMALL.__dict__, "horizon_static": 5.0}))
    r = pr.run(seed=0)
    b_ = r["best"]
    # unsafe: it hits the static human while moving, or passes within 3 cm at half speed (a point
    # human of radius 0 is touched only on a tick exactly on it)
    assert (b_["contact"] and b_["speed_at_contact"] > 0.1) or \
        (b_["d_min"] < 0.03 and b_["speed_at_d_min"] > 0.1)
    assert r["value"] < 0.03
    b = bounds.static_bound("fused_mean", pr.cfg, pr.sc, IDEAL)
    assert b["d_rest_min"] is None or b["d_rest_min"] <= 0.0
    # the unweakened orb on the same problem is safe
    ok = search.Problem("orb_nominal", "fig3", "straight", "static", IDEAL,
                        search.Settings(**{**SMALL.__dict__, "horizon_static": 4.0})).run(0)
    assert not ok["best"]["contact"] and ok["value"] > 0.1


def test_deterministic_for_a_seed() -> None:
    runs = [search.Problem("orb_nominal", "I", "tangential", "contact", SystemModel(),
                           SMALL).run(seed=3) for _ in range(2)]
    np.testing.assert_array_equal(runs[0]["_w"], runs[1]["_w"])
    assert runs[0]["value"] == runs[1]["value"]


@pytest.mark.parametrize("omega,rate", [(0.3, 0.0), (0.3, -2.0), (0.2, 2.0), (0.01, 2.0),
                                        (0.05, -1.0)])
def test_limiter_stop_bound_holds_for_the_kernel(omega: float, rate: float) -> None:
    cfg = pg.Config(omega=0.3, law="none")
    s_bound, t_bound = bounds.limiter_stop(omega, 0.3, cfg.phase_acc_max, cfg.phase_jerk_max,
                                           cfg.dt)
    st = pg.ffi.new("PgPhase*")
    nxt = pg.ffi.new("PgPhase*")
    st.phi, st.omega, st.omega_rate = 0.0, omega, rate
    t = 0.0
    while st.omega > 0.0:
        assert pg.lib.pg_phase_advance(cfg.cdata, st, 0.0, nxt) == 0
        st[0] = nxt[0]
        t += cfg.dt
        assert t < 10.0
    assert st.phi <= s_bound and t <= t_bound


def test_parameter_sweep_bound_grows_with_the_stand_off():
    """The proved rest separation rises with kappa_in (orb) and r_in_h (window) and matches the
    static bound of the paper's own parameters at kappa_in = 0.5 s."""
    from analysis.reach import run
    from analysis.reach.model import SystemModel

    rows = {r["parameter"]: r for r in run.parameter_sweep(SystemModel())}
    for name in ("kappa_in", "r_in_h"):
        d = np.array(rows[name]["d_rest_min"], dtype=float)
        finite = d[np.isfinite(d)]
        assert finite.size >= 10 and np.all(np.diff(finite) > 0)
    k = rows["kappa_in"]
    at_paper = k["d_rest_min"][int(np.argmin(np.abs(np.array(k["values"]) - 0.5)))]
    assert 0.2 < at_paper < 0.3  # 2 kappa_in v = 0.3 m minus the limiter's braking travel


def test_default_search_finds_the_orbs_side_entry_contact() -> None:
    """Oracle: a human entering from the side of the straight path is unseen by the orb
    (v.p <= 0 at right angles and behind), so the nominal orb with the paper's Fig. 3 parameters
    touches at (almost) its nominal 0.3 m/s; the default search must find it, and the proved
    bound (the nominal speed: no bound below it exists) must hold."""
    pr = search.Problem("orb_nominal", "fig3", "tangential", "contact", SystemModel(),
                        search.DEFAULT)
    r = pr.run(seed=0)
    assert r["best"]["contact"] and r["best"]["speed_at_contact"] >= 0.29
    assert "theta=" in r["best_tag"] and float(r["best_tag"].split("theta=")[1].split()[0]) >= 90
    b = bounds.contact_bound("orb_nominal", pr.cfg, pr.sc, SystemModel())
    assert b["v_contact_max"] == pytest.approx(0.3) and not b["halts"]
    assert r["best"]["speed_at_contact"] <= b["v_contact_max"] + 1e-9
    for run in r["ipopt_runs"]:  # converged is reported as ipopt says, never upgraded
        assert run["converged"] == (run["status"] in search.CONVERGED)


def test_side_entry_needs_the_structured_side_starts(monkeypatch: pytest.MonkeyPatch) -> None:
    """Test of the test above: with only head-on and oblique-from-ahead starts the search misses
    the side-entry contact of the Exp. I orb (so the side starts are what finds it; with Fig. 3's
    smaller orb an oblique rush from ahead already touches at full speed)."""
    monkeypatch.setattr(falsify, "ANGLES", (0.0, 45.0))
    r = search.Problem("orb_nominal", "I", "tangential", "contact", SystemModel(),
                       search.DEFAULT).run(seed=0)
    assert r["best"]["speed_at_contact"] < 0.29


@pytest.mark.parametrize("omega,rate", [(0.15, 0.0), (0.15, 2.0), (0.15, -2.0), (0.05, 2.0),
                                        (0.1, 0.5)])
def test_robot_envelope_bounds_the_kernels_braking(omega: float, rate: float) -> None:
    """The any-geometry bound's premise: after a stop command from any admissible phase state,
    the kernel's limiter with the robot's first-order lag stays below robot_envelope."""
    sc = cases.SCENARIOS["tangential"]
    model = SystemModel()
    cfg = cases.make_config("ssm", "default", sc.omega())
    t_env, g = bounds.robot_envelope(cfg, sc, model)
    st, nxt = pg.ffi.new("PgPhase*"), pg.ffi.new("PgPhase*")
    st.phi, st.omega, st.omega_rate = 0.1, omega, rate
    length, dt, tau = sc.path.length, cfg.dt, model.robot_lag
    v_robot = sc.speed()  # the robot's speed before the command (at most the nominal one)
    for i in range(1, 400):
        assert pg.lib.pg_phase_advance(cfg.cdata, st, 0.0, nxt) == 0
        st[0] = nxt[0]
        v_robot += (st.omega * length - v_robot) * dt / (tau + dt)
        assert v_robot <= np.interp(i * dt, t_env, g) + 1e-9


def test_ssm_with_synthesised_reaction_time_is_never_touched() -> None:
    """The SSM with T_r from the any-geometry synthesis (v_h,cfg = 2 m/s) is proved to be at rest
    before any contact from any direction; the default contact search must agree (the human may
    still walk into the halted robot: contact at speed 0)."""
    from analysis.reach import synthesis

    model = SystemModel()
    sc = cases.SCENARIOS["tangential"]
    syn = synthesis.synthesise("t", {}, sc.speed(), sc.path.length, model)
    tr = syn["ssm"]["ssm_reaction_time_any_geometry"]
    cases_ps = {"ssm_reaction_time": tr * 1.001, "ssm_human_speed": model.human_speed}
    with pytest.MonkeyPatch.context() as mp:
        mp.setitem(cases.PARAM_SETS, "synth", cases_ps)
        pr = search.Problem("ssm", "synth", "tangential", "contact", model, search.DEFAULT)
        assert bounds.contact_bound("ssm", pr.cfg, pr.sc, model)["halts"]
        r = pr.run(seed=0)
    assert r["best"]["speed_at_contact"] < bounds.REST_SPEED


def _cosine_nominal_speed(t: float) -> float:
    """The cosine path's nominal speed omega |x_d'| at time t from the start phase 0.25."""
    sc = cases.SCENARIOS["cosine"]
    return sc.omega() * 2.0 * np.pi * sc.path.amplitude * abs(
        np.sin(2.0 * np.pi * (sc.phi0 + sc.omega() * t)))


# The window (Table IV II-A) does not see a 2 m/s hand that enters from the side in time (see
# run.SIDE_ENTRY_NOTE), so such a contact comes at (almost) the nominal speed where it happens.
# On the cosine path that speed is 0.22 m/s at the start phase and falls to 0.118 m/s at
# T = 1.6 s. The earliest side entry from d_start = 0.31 m (ramp at 9.8 m/s^2 to 1.96 m/s: 0.2 s
# and 0.196 m, then cruise) touches at 0.26 s, on the falsifier's knots at 0.27 or 0.40 s,
# where the nominal speed is >= 0.213 m/s; 0.2 m/s is reached only by a contact before 0.685 s,
# never by one aimed at the horizon's end (the search without earlier knots found 0.122 m/s).
COSINE_EARLY = 0.2  # [m/s]


def test_cosine_search_finds_the_early_fast_contact() -> None:
    pr = search.Problem("window", "II-A", "cosine", "contact", SystemModel(), search.DEFAULT)
    r = pr.run(seed=0)
    b = r["best"]
    assert _cosine_nominal_speed(pr.T) < 0.12 and _cosine_nominal_speed(0.685) < COSINE_EARLY
    assert b["contact"] and b["speed_at_contact"] >= COSINE_EARLY
    assert b["t_contact"] < 0.685
    # re-simulated in the kernel: the reported value is the kernel's speed at the first contact
    m, _ = pr.resimulate(r["_w"])
    assert m["speed_at_contact"] == b["speed_at_contact"]
    bound = bounds.contact_bound("window", pr.cfg, pr.sc, SystemModel())
    assert b["speed_at_contact"] <= bound["v_contact_max"] + 1e-9


def test_cosine_early_contact_needs_the_earlier_knots(monkeypatch: pytest.MonkeyPatch) -> None:
    """Test of the test above: aimed only at the horizon's end, the search stays below it."""
    monkeypatch.setattr(falsify, "EARLY_KNOTS", 0)
    r = search.Problem("window", "II-A", "cosine", "contact", SystemModel(),
                       search.DEFAULT).run(seed=0)
    assert r["best"]["speed_at_contact"] < COSINE_EARLY
