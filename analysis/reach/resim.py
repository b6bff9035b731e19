"""Re-simulation of one closed-loop trajectory at the kernel's rate through the compiled kernel:
the true values of every search result come from here.

Per tick t = k dt: the kernel gets the robot's actual position, the nominal intended velocity
x_d'(phi) Omega, the window x_d(phi + i delta), and the latest delivered camera frame (position +
error, radius, age); its new phase gives the reference x_d(phi); the robot follows it through a
first-order lag (time constant ``robot_lag``) and then the Cartesian jerk, acceleration and speed
limits (saturation is flagged: the paper's paths never reach the Panda's limits).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from analysis.reach.cases import Scenario
from analysis.reach.human import Motion, frame_time
from analysis.reach.model import SystemModel


@dataclass
class Trajectory:
    t: np.ndarray
    phi: np.ndarray
    omega: np.ndarray      # Omega_star after the tick [1/s]
    gamma: np.ndarray
    xr: np.ndarray         # (K, 2) robot position at tick time
    xh: np.ndarray         # (K, 2) true human position at tick time
    d: np.ndarray          # true surface distance |x_r - x_h| - radius [m]
    speed: np.ndarray      # robot speed [m/s]
    saturated: bool
    inputs: dict[str, np.ndarray] = field(default_factory=dict)  # kernel inputs, if recorded
    outputs: dict[str, np.ndarray] = field(default_factory=dict)

    def metrics(self, rest_speed: float = 1e-4) -> dict[str, Any]:
        """Closest approach, contact, speed at contact, rest separation."""
        k_min = int(np.argmin(self.d))
        contact = bool(self.d[k_min] <= 0.0)
        k_c = int(np.argmax(self.d <= 0.0)) if contact else -1
        at_rest = bool(self.speed[-1] < rest_speed and self.omega[-1] <= 0.0)
        return {
            "d_min": float(self.d[k_min]), "t_min": float(self.t[k_min]),
            "speed_at_d_min": float(self.speed[k_min]),
            "contact": contact, "t_contact": float(self.t[k_c]) if contact else None,
            "speed_at_contact": float(self.speed[k_c]) if contact else 0.0,
            "phi_contact": float(self.phi[k_c]) if contact else None,
            "d_final": float(self.d[-1]), "speed_final": float(self.speed[-1]),
            "at_rest": at_rest,
            # separation at rest; 0 if the robot touched the human while moving
            "d_rest": 0.0 if (contact and self.speed[k_c] > rest_speed) else
            (float(self.d[-1]) if at_rest else None),
            "saturated": self.saturated,
        }


def _path_fns(sc: Scenario) -> tuple[Any, Any]:
    """x_d(phi) and x_d'(phi) of the scenario's path as plain-float functions (per-tick cost)."""
    path = sc.path
    if path.kind == "straight":
        length = float(path.length)
        return (lambda phi: (length * phi, 0.0)), (lambda phi: (length, 0.0))
    amp, w = float(path.amplitude), 2.0 * math.pi
    return (lambda phi: (amp * math.cos(w * phi) - amp, 0.0)), \
        (lambda phi: (-w * amp * math.sin(w * phi), 0.0))


def _clip2(x: float, y: float, limit: float) -> tuple[float, float]:
    n = math.hypot(x, y)
    return (x, y) if n <= limit else (x * (limit / n), y * (limit / n))


def simulate(cfg: Any, sc: Scenario, model: SystemModel, motion: Motion,
             err: tuple[float, float] = (0.0, 0.0), horizon: float | None = None,
             record: bool = False, kernel: Any = None, stop_at_contact: bool = False,
             settle_after: float | None = None) -> Trajectory:
    """Runs the closed loop for ``horizon`` seconds through the kernel (phaseguard.Kernel).

    Early exits that leave every metric unchanged: ``stop_at_contact`` ends the run at the
    first contact (the contact objective reads only the speed there); ``settle_after`` (the
    time from which the human is at rest) ends it once, after that time, the kernel holds
    gamma = 1 with Omega_star = 0 and the robot is at rest: nothing changes any more (the
    kernel sees the same inputs each tick), so the last state stands for the horizon's end."""
    import phaseguard as pg

    dt = float(cfg.dt)
    omega = float(cfg.omega)
    n = int(cfg.window_n)
    delta = float(cfg.window_delta) / n
    K = int(round((model.horizon if horizon is None else horizon) / dt))
    k = pg.Kernel(cfg) if kernel is None else kernel
    k.config = cfg
    k.n_robot, k.n_window_points, k.n_human = 1, 1, 1
    cin, cout = k.cdata_in, k.cdata_out
    rp, rv, hp, win = cin.robot_pos[0], cin.robot_vel[0], cin.human_pos[0], cin.window[0]
    rp[2] = rv[2] = hp[2] = 0.0
    for j in range(n + 1):
        win[j][2] = 0.0
    cin.human_radius[0] = model.human_radius
    cin.human_has_vel[0] = 0
    k.phase = (sc.phi0, omega, 0.0)
    cdata_cfg = cfg.cdata
    pg_step = pg.lib.pg_step
    xd, vd = _path_fns(sc)
    lag = max(model.robot_lag, 0.0)
    c = dt / (lag + dt)
    jmax, amax, vmax = model.robot_jerk_max, model.robot_acc_max, model.robot_speed_max
    rate, lat, rho = model.sensing_rate, model.sensing_latency, model.human_radius
    # steady motion at t = 0: the robot trails the reference by the lag
    xr, yr = xd(sc.phi0 - omega * lag)
    vx, vy = vd(sc.phi0)
    vx, vy = vx * omega, vy * omega
    p1, p0, pm = xd(sc.phi0 + omega * dt), xd(sc.phi0), xd(sc.phi0 - omega * dt)
    ax, ay = (p1[0] - 2 * p0[0] + pm[0]) / dt ** 2, (p1[1] - 2 * p0[1] + pm[1]) / dt ** 2
    knots = motion.knots()
    T, PHI, OM, GA, D, SP = ([0.0] * K for _ in range(6))
    XR, XH = [(0.0, 0.0)] * K, [(0.0, 0.0)] * K
    rec_keys = ("gamma_io", "gamma_pw", "gamma_ssm", "gamma_fused", "orb_ratio", "psi")
    ins: dict[str, list] = {"robot_pos": [], "robot_vel": [], "window": [], "human_pos": []}
    outs: dict[str, list] = {key: [] for key in rec_keys + ("gamma",)}
    saturated = False
    phi = sc.phi0
    ok = int(pg.Status.PG_OK)
    kk = K
    for i in range(K):
        t = i * dt
        tc = frame_time(t, rate, lat)
        hx, hy = motion.at(tc, knots)
        hp[0] = float(hx) + err[0]
        hp[1] = float(hy) + err[1]
        cin.human_age[0] = t - tc
        rp[0], rp[1] = xr, yr
        ux, uy = vd(phi)
        rv[0], rv[1] = ux * omega, uy * omega
        for j in range(n + 1):
            wx, wy = xd(phi + j * delta)
            win[j][0], win[j][1] = wx, wy
        st = pg_step(cdata_cfg, cin, cout)
        if st != ok:
            raise RuntimeError(f"kernel fault {pg.Status(st).name} at t = {t}")
        g = cout.gamma
        if record:
            ins["robot_pos"].append(k.robot_pos[0].copy())
            ins["robot_vel"].append(k.robot_vel[0].copy())
            ins["window"].append(k.window[0, : n + 1].copy())
            ins["human_pos"].append(k.human_pos[0].copy())
            o = k.output()
            for key in rec_keys:
                outs[key].append(getattr(o, key))
            outs["gamma"].append(g)
        cin.phase = cout.phase
        phi_new = cout.phase.phi
        tx, ty = motion.at(t, knots)
        tx, ty = float(tx), float(ty)
        XR[i], XH[i] = (xr, yr), (tx, ty)
        T[i], PHI[i], OM[i], GA[i] = t, phi_new, cout.omega_star, g
        d = math.hypot(xr - tx, yr - ty) - rho
        sp = math.hypot(vx, vy)
        D[i], SP[i] = d, sp
        if stop_at_contact and d <= 0.0:
            kk = i + 1
            break
        if settle_after is not None and t >= settle_after and g >= 1.0 and \
                cout.omega_star <= 0.0 and cout.phase.omega_rate == 0.0 and sp < 1e-9:
            kk = i + 1
            break
        # robot: first-order lag toward the new reference, then jerk/acc/speed limits
        rx, ry = xd(phi_new)
        nvx, nvy = c * (rx - xr) / dt, c * (ry - yr) / dt
        jx, jy = _clip2(((nvx - vx) / dt - ax) / dt, ((nvy - vy) / dt - ay) / dt, jmax)
        lax, lay = _clip2(ax + jx * dt, ay + jy * dt, amax)
        lvx, lvy = _clip2(vx + lax * dt, vy + lay * dt, vmax)
        saturated |= max(abs(lvx - nvx), abs(lvy - nvy)) > 1e-9
        ax, ay = (lvx - vx) / dt, (lvy - vy) / dt
        vx, vy = lvx, lvy
        xr, yr = xr + vx * dt, yr + vy * dt
        phi = phi_new
    traj = Trajectory(np.array(T[:kk]), np.array(PHI[:kk]), np.array(OM[:kk]),
                      np.array(GA[:kk]), np.array(XR[:kk]), np.array(XH[:kk]), np.array(D[:kk]),
                      np.array(SP[:kk]), saturated)
    if record:
        traj.inputs = {key: np.array(v) for key, v in ins.items()}
        traj.outputs = {key: np.array(v) for key, v in outs.items()}
    return traj
