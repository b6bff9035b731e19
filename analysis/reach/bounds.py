"""Closed-form (proved) bounds of the real-number closed-loop model.

Assumptions, stated once: real numbers (no rounding); the kernel's laws and limiter as in
docs/semantics.md; one robot point on a straight path traversed at nominal speed v = |x_d'| Omega
(the straight scenarios); the robot trails its reference by at most v tau (first-order lag tau,
Panda limits not reached: re-simulation flags it otherwise); one keypoint of radius m whose sensed
position is off by at most E and at most T_L = latency + one frame old; the human within a lateral
offset l <= m of the path line ahead ('head-on'). The trigger distances below are found from
monotone lower bounds of the laws' quantities by scanning a 1-D function (not by search), and
every bound checks that the stop command persists over the whole braking travel.

- Limiter: from any admissible state (rate up to +a), Omega_star reaches 0 within
  T_b = a/j + T_stop(V) + 3 dt, over at most V a/j + S_stop(V) + 3 dt V of phase, where
  V = min(Omega, Omega_star + a^2/(2j)) and (V, a, j) give the jerk-limited stop
  S_stop = V/2 (V/a + a/j) if V >= a^2/j, else V sqrt(V/j).
- Static human: d_rest >= D_trig - s_b - v tau - v dt.
- Human moving head-on at <= v_h: contact-free if D_trig - v_h (T_L + T_b) - s_b - v tau - v dt > 0;
  otherwise the robot's speed at contact is at most the braking profile's speed when the gap
  closes first (``headon_contact_speed``).
- Any geometry, any direction of approach, any path with x_d' != 0 on the horizon
  (``any_geometry_bound``): a law whose full stop depends on distance only has an isotropic
  trigger D_trig on the true surface distance D (the kernel's distance is at most
  D + v_h T_L + E - Z_d, and the window's sample 0 is at most v tau from the robot):
    SSM (alone or as the floor): gamma_ssm = 1 iff d <= v_h,cfg T_r + C + Z_r, so
      D_trig = v_h,cfg T_r + C + Z_r + Z_d - v_h T_L - E;
    window: psi >= alpha_0 / d_0 >= psi_in iff d_0 <= alpha_0 r_in,h / sum alpha, so
      D_trig = alpha_0 r_in,h / sum alpha + Z_d - v tau - v_h T_L - E;
    fused max: the window's; fused mean with both weights: none (the orb has none); orb: none.
  Proof: D(0) >= d_start > D_trig. Let t* be the first contact (D = 0) and t_e < t* the last
  time with D = D_trig; on [t_e, t*] D <= D_trig, so every tick commands gamma = 1. From any
  admissible state the reference speed then stays below the envelope f (full speed for
  a/j + 3 dt, then the jerk-limited stop; the limiter's bound) and the robot's speed, a
  first-order lag of it, below g = lag(f) with g(0) = v. |dD/dt| <= v_h + |v_robot|, so
  D(t_e + s) >= D_trig - v_h s - int_0^s g. Contact needs s >= s* (the first root), and the
  robot's speed at contact is at most g(s*) (g does not increase). No trigger or D_trig <= 0:
  the bound is the nominal peak speed v.
- Orb against a human who comes from the side: no bound below the nominal speed exists (the
  ratio v.p / |p|^2 is <= 0 at right angles and behind; the search's side-entry witness
  touches at the nominal speed, re-simulated through the kernel).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from analysis.reach.cases import Scenario
from analysis.reach.model import SystemModel


# ---- the limiter --------------------------------------------------------------------------------
def limiter_stop(omega_now: float, omega_max: float, a: float, j: float, dt: float
                 ) -> tuple[float, float]:
    """(phase travel, time) until Omega_star = 0 from Omega_star = omega_now, any rate <= a."""
    V = min(omega_max, omega_now + a * a / (2.0 * j))
    t0 = a / j
    if V >= a * a / j:
        t1 = V / a + a / j
        s1 = 0.5 * V * (V / a + a / j)
    else:
        t1 = 2.0 * math.sqrt(V / j)
        s1 = V * math.sqrt(V / j)
    return V * t0 + s1 + 3.0 * dt * V, t0 + t1 + 3.0 * dt


def braking(cfg: Any, sc: Scenario, model: SystemModel) -> dict[str, float]:
    """Cartesian stopping travel s_b (reference + lag + one tick) and time T_b at full speed."""
    om = float(cfg.omega)
    s_phi, t_b = limiter_stop(om, om, cfg.phase_acc_max, cfg.phase_jerk_max, cfg.dt)
    v = om * sc.path.dpos_max
    s_b = s_phi * sc.path.dpos_max + v * model.robot_lag + v * cfg.dt
    return {"v": v, "s_b": s_b, "T_b": t_b + model.robot_lag}


def braking_profile(cfg: Any, sc: Scenario, model: SystemModel, t_max: float = 3.0
                    ) -> tuple[np.ndarray, np.ndarray]:
    """An upper envelope of the robot's speed after a stop command: full speed for the dead time
    (a/j + 3 dt + tau, from the worst initial rate), then the jerk-limited stop."""
    a, j = cfg.phase_acc_max, cfg.phase_jerk_max
    L = sc.path.dpos_max
    V = float(cfg.omega)
    t = np.arange(0.0, t_max, 1e-4)
    dead = a / j + 3.0 * cfg.dt + model.robot_lag
    tt = t - dead
    tr = min(a / j, math.sqrt(V / j))
    om = np.where(tt <= 0, V, 0.0)
    ramp = (tt > 0) & (tt <= tr)
    om = np.where(ramp, V - 0.5 * j * tt ** 2, om)
    v1 = V - 0.5 * j * tr ** 2
    a_peak = j * tr
    t_c = max(0.0, (v1 - 0.5 * j * tr ** 2) / a_peak) if tr >= a / j else 0.0
    lin = (tt > tr) & (tt <= tr + t_c)
    om = np.where(lin, v1 - a_peak * (tt - tr), om)
    v2 = v1 - a_peak * t_c
    tail = tt > tr + t_c
    t3 = tt - tr - t_c
    om = np.where(tail, np.maximum(v2 - a_peak * t3 + 0.5 * j * t3 ** 2, 0.0), om)
    om = np.where(tail & (t3 > a_peak / j), 0.0, om)
    return t, np.clip(om, 0.0, V) * L


# ---- trigger distances (head-on, static frame) ---------------------------------------------
def _first_crossing(lower: Any, level: float, d_hi: float, step: float = 1e-4) -> float | None:
    """Largest D in [0, d_hi] with lower(D) >= level (lower takes arrays): a scan down on a
    `step` grid, refined by bisection between the last grid point below and the first above."""
    D = np.arange(d_hi, 0.0, -step)
    ok = lower(D) >= level
    if not ok.any():
        return None
    i = int(np.argmax(ok))
    if i == 0:
        return float(D[0])
    lo, hi = float(D[i]), float(D[i - 1])
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if lower(np.array([mid]))[0] >= level else (lo, mid)
    return lo


def _u_lower(cfg: Any, v: float, m: float, E: float, lateral: float) -> Any:
    """Lower bound of the sensed orb ratio at axis surface distance D (arrays)."""
    def f(D: np.ndarray) -> np.ndarray:
        X = D + m
        p_max = np.hypot(X + E, lateral + E)
        den = p_max * (p_max - m)
        ok = (den > 0) & (X > E)
        return np.where(ok, v * (X - E) / np.where(ok, den, 1.0), 0.0)
    return f


def _psi_lower(cfg: Any, L: float, m: float, E: float, lateral: float) -> Any:
    """Lower bound of the sensed window psi at axis surface distance D (arrays)."""
    n = int(cfg.window_n)
    alpha = np.asarray(cfg.alpha[: n + 1], dtype=float)
    step = cfg.window_delta / n * L

    def f(D: np.ndarray) -> np.ndarray:
        X = D[:, None] + m - step * np.arange(n + 1)[None, :]
        dist = np.hypot(np.abs(X) + E, lateral + E) - m
        return np.sum(alpha / np.maximum(dist, 1e-6), axis=1)
    return f


def orb_trigger(cfg: Any, v: float, m: float, E: float, lateral: float) -> float | None:
    """Surface distance (along the axis) at which gamma_io = 1 is guaranteed, head-on."""
    return _first_crossing(_u_lower(cfg, v, m, E, lateral), 0.5 / cfg.kappa_in,
                           2.0 * cfg.kappa_in * v + 0.2)


def window_trigger(cfg: Any, L: float, m: float, E: float, lateral: float) -> float | None:
    """Surface distance at which gamma_pw = 1 is guaranteed, head-on on a straight path."""
    n = int(cfg.window_n)
    psi_in = float(np.sum(cfg.alpha[: n + 1])) / cfg.r_in_h
    return _first_crossing(_psi_lower(cfg, L, m, E, lateral), psi_in,
                           cfg.r_in_h + cfg.window_delta * L + 0.2)


def window_trigger_any_path(cfg: Any, model: SystemModel, v: float) -> float:
    """Any path: sample 0 alone gives psi >= alpha_0 / d_0, with d_0 <= d + v tau + E."""
    n = int(cfg.window_n)
    alpha = np.asarray(cfg.alpha[: n + 1], dtype=float)
    return float(alpha[0] * cfg.r_in_h / alpha.sum() - v * model.robot_lag
                 - model.sensing_error)


def law_trigger(law: str, cfg: Any, sc: Scenario, model: SystemModel) -> float | None:
    """The guaranteed full-stop distance of a law (head-on, straight path); None: never."""
    v = sc.omega() * sc.path.dpos_max
    m, E, lat = model.human_radius, model.sensing_error, model.human_radius
    d_io = orb_trigger(cfg, v, m, E, lat) if cfg.beta_io > 0 else None
    d_pw = window_trigger(cfg, sc.path.dpos_max, m, E, lat) if cfg.beta_pw > 0 else None
    if law in ("orb_nominal",):
        return d_io
    if law == "orb_shaped":
        return None  # never exactly 1 away from contact
    if law == "window":
        return d_pw
    both = [d for d in (d_io, d_pw)]
    if law in ("fused_mean", "fused_ssm"):
        used = [d for d, b in ((d_io, cfg.beta_io), (d_pw, cfg.beta_pw)) if b > 0]
        return None if any(d is None for d in used) else min(used)
    if law == "fused_max":
        got = [d for d in both if d is not None]
        return max(got) if got else None
    return None


def _persists(law: str, cfg: Any, sc: Scenario, model: SystemModel, D: float, s: float) -> bool:
    """The lower bounds stay at the stop level on [D - s, D] (checked on a 0.1 mm grid)."""
    v = sc.omega() * sc.path.dpos_max
    m, E, lat = model.human_radius, model.sensing_error, model.human_radius
    grid = np.arange(max(D - s, 0.0), D, 1e-4)
    if grid.size == 0:
        return True
    io = _u_lower(cfg, v, m, E, lat)(grid) >= 0.5 / cfg.kappa_in if cfg.beta_io > 0 else None
    n = int(cfg.window_n)
    psi_in = float(np.sum(cfg.alpha[: n + 1])) / cfg.r_in_h
    pw = _psi_lower(cfg, sc.path.dpos_max, m, E, lat)(grid) >= psi_in if cfg.beta_pw > 0 \
        else None
    if law == "orb_nominal":
        return bool(io.all())
    if law == "window":
        return bool(pw.all())
    used = [x for x in (io, pw) if x is not None]
    if law == "fused_max":
        return bool(np.logical_or.reduce(used).all())
    return bool(np.logical_and.reduce(used).all())


def static_bound(law: str, cfg: Any, sc: Scenario, model: SystemModel) -> dict[str, Any]:
    """Proved lower bound on the separation at rest for a static head-on human (straight path)."""
    if sc.path.kind != "straight" or law == "ssm":
        return {"d_rest_min": None, "why": "no closed form for this law/path"}
    D = law_trigger(law, cfg, sc, model)
    br = braking(cfg, sc, model)
    if D is None:
        return {"d_rest_min": None, "why": "the law never commands a full stop", **br}
    if not _persists(law, cfg, sc, model, D, br["s_b"]):
        return {"d_rest_min": None, "why": "stop command may lapse while braking", **br}
    return {"d_rest_min": D - br["s_b"], "D_trig": D, "why": "D_trig - s_b", **br}


def headon_moving_bound(law: str, cfg: Any, sc: Scenario, model: SystemModel,
                        human_speed: float | None = None) -> dict[str, Any]:
    """Human approaching head-on at <= v_h: contact-free margin and contact-speed bound."""
    vh = model.human_speed if human_speed is None else human_speed
    if law == "ssm" or sc.path.kind != "straight":
        return {"margin": None, "v_contact_max": None}
    D = law_trigger(law, cfg, sc, model)
    br = braking(cfg, sc, model)
    if D is None:
        return {"margin": None, "v_contact_max": br["v"], **br}
    T_L = model.worst_age + cfg.dt
    D0 = D - vh * T_L
    margin = D0 - vh * br["T_b"] - br["s_b"]
    return {"margin": margin, "D_trig": D, "v_contact_max": headon_contact_speed(cfg, sc, model,
                                                                                 D0, vh), **br}


def headon_contact_speed(cfg: Any, sc: Scenario, model: SystemModel, D0: float, vh: float
                         ) -> float:
    """Robot speed when a gap D0 (at the stop command) first closes: human at vh, robot on the
    braking envelope. 0 if it never closes."""
    if D0 <= 0.0:
        return float(sc.omega() * sc.path.dpos_max)
    t, v = braking_profile(cfg, sc, model)
    travel = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(t))])
    gap = D0 - vh * t - travel
    if not (gap <= 0).any():
        return 0.0
    return float(v[int(np.argmax(gap <= 0))])


def ssm_conditions(cfg: Any, sc: Scenario, model: SystemModel) -> dict[str, Any]:
    """Do the SSM parameters cover the model? (the ISO argument's premises)"""
    T_L = model.worst_age + cfg.dt
    need_tr = T_L + cfg.phase_acc_max / cfg.phase_jerk_max + model.robot_lag + 3 * cfg.dt
    a_avail = cfg.phase_acc_max * sc.path.dpos_min_moving
    ok = {"reaction_time": cfg.ssm_reaction_time >= need_tr,
          "deceleration": cfg.ssm_deceleration <= a_avail,
          "human_speed": cfg.ssm_human_speed >= model.human_speed,
          "uncertainty": cfg.sensor_uncertainty + cfg.ssm_intrusion >= model.sensing_error}
    return {"holds": all(ok.values()), "premises": ok, "T_r_needed": need_tr,
            "a_available": a_avail}


def isotropic_trigger(law: str, cfg: Any, sc: Scenario, model: SystemModel
                      ) -> tuple[float | None, str]:
    """The true surface distance below which the law commands gamma = 1 whatever the direction
    of approach (None: the law has no such trigger), and which part of the law gives it."""
    T_L = model.worst_age + cfg.dt
    vh, E, Zd = model.human_speed, model.sensing_error, cfg.sensor_uncertainty
    v = sc.speed()
    trig: list[tuple[float, str]] = []
    if law == "ssm" or (law == "fused_ssm" and cfg.ssm_floor):
        c = cfg.ssm_human_speed * cfg.ssm_reaction_time + cfg.ssm_intrusion + \
            cfg.ssm_robot_uncertainty
        trig.append((c + Zd - vh * T_L - E, "SSM full stop"))
    window_alone = law == "window" or (law == "fused_max" and cfg.beta_pw > 0) or \
        (law in ("fused_mean", "fused_ssm") and cfg.beta_io == 0 and cfg.beta_pw > 0)
    if window_alone:
        n = int(cfg.window_n)
        alpha = np.asarray(cfg.alpha[: n + 1], dtype=float)
        if alpha[0] > 0:
            trig.append((float(alpha[0] * cfg.r_in_h / alpha.sum()) + Zd - v * model.robot_lag
                         - vh * T_L - E, "window sample 0"))
    if not trig:
        return None, "the orb has no distance-only full stop (it sees nothing at right angles)"
    return max(trig)


def robot_envelope(cfg: Any, sc: Scenario, model: SystemModel, t_max: float = 3.0
                   ) -> tuple[np.ndarray, np.ndarray]:
    """Upper bound of the robot's speed after a stop command from any admissible state: the
    reference's envelope (no lag) passed through the first-order lag, starting at v."""
    t, f = braking_profile(cfg, sc, model.with_(robot_lag=0.0), t_max)
    tau = model.robot_lag
    if tau <= 0.0:
        return t, f
    h = float(t[1] - t[0])
    k = 1.0 - math.exp(-h / tau)
    g = np.empty_like(f)
    g[0] = sc.speed()
    stop = int(np.argmax(f <= 0.0)) if (f <= 0.0).any() else len(f) - 1
    for i in range(1, stop + 1):  # f does not increase: f at the step's start bounds it above
        g[i] = g[i - 1] + (f[i - 1] - g[i - 1]) * k
    # f = 0 from here on: the lag's exponential decay
    g[stop + 1:] = g[stop] * (1.0 - k) ** np.arange(1, len(f) - stop)
    return t, g


REST_SPEED = 1e-4  # [m/s] below this the robot counts as at rest (as in the re-simulation)


def any_geometry_bound(law: str, cfg: Any, sc: Scenario, model: SystemModel) -> dict[str, Any]:
    """Proved upper bound on the robot's speed at contact for any geometry and any direction of
    approach (the module docstring's proof); the nominal peak speed where no trigger exists."""
    v = sc.speed()
    D, why = isotropic_trigger(law, cfg, sc, model)
    if D is None or D <= 0.0:
        note = why if D is None else f"{why} comes too late: D_trig = {D:.4f} m <= 0"
        return {"v_contact_max": v, "D_trig": D, "halts": False, "margin": None,
                "kind": f"none below nominal speed: {note}"}
    t, g = robot_envelope(cfg, sc, model)
    h = float(t[1] - t[0])
    travel = np.concatenate([[0.0], np.cumsum(g[:-1] * h)])  # upper sum: g does not increase
    gap = D - model.human_speed * t - travel
    k_rest = int(np.argmax(g < REST_SPEED)) if (g < REST_SPEED).any() else len(g) - 1
    margin = float(gap[k_rest])
    if not (gap <= 0).any():
        vc = 0.0
    else:
        vc = float(g[int(np.argmax(gap <= 0))])
    return {"v_contact_max": vc if vc >= REST_SPEED else 0.0, "D_trig": D, "margin": margin,
            "halts": vc < REST_SPEED,
            "kind": f"any geometry, {why} at D_trig = {D:.4f} m"
                    + ("; at rest before contact" if vc < REST_SPEED else "")}


def contact_bound(law: str, cfg: Any, sc: Scenario, model: SystemModel) -> dict[str, Any]:
    """Upper bound on the robot's speed at contact for any admissible human motion."""
    b = any_geometry_bound(law, cfg, sc, model)
    if law in ("ssm", "fused_ssm"):
        b.update(ssm_conditions(cfg, sc, model))
    return b
