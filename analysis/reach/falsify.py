"""The structured falsifier: a cheap grid of human motions, each run through the compiled kernel,
whose best members seed ipopt (analysis/reach/search.py).

Every candidate lives in the search's own decision space (start position, sensing error,
piecewise-constant accelerations on the problem's segment grid) and respects the model by
construction: |v| <= 0.98 v_h, |a| <= 0.98 a_h, start in the scenario's box and outside every
zone (d(0) >= d_start). The geometries:

- ``contact``: the human rushes at (almost) v_h along a straight line onto the robot's nominal
  position at the contact time t_c, shifted by ``b`` along the path, from the approach angle
  theta (0: head-on from ahead, 90: from the side, above 90: from behind the robot's side);
  the sensing error points back along the approach (the human is seen farther away), and the
  human keeps its speed after t_c. t_c is the end of the horizon and, where the path's nominal
  speed is higher earlier on (the cosine path: its peak is at the start phase 0.25 and it has
  fallen to 54 % by T = 1.6 s), also earlier times on a grid of half a segment (reach-full: a
  quarter), the admissible ones of highest nominal speed first (``contact_times``): an unseen
  entry touches at (almost) the nominal speed there. On a straight path at constant speed an
  earlier contact is a time shift of one at T (robot in steady motion, human at rest before it
  moves), so only T is tried.
- ``moving``: the same approach, but the human comes to rest at t_move a lead ``l`` ahead of
  the robot's nominal position there.
- ``static``: the human stands on the path (lateral offset 0 or one radius), at several
  distances beyond d_start, seen up to E farther away.

The side and behind-side angles are what finds the orb's blind spot (side entry: the orb's ratio
v.p/|p|^2 stays small when p is almost at right angles to v); head-on is what finds the laws'
latency-limited reaction; tests/python/test_reach.py pins the side-entry witness.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from analysis.reach.search import Problem

# approach angles [deg] (0 head-on, 90 side, > 90 from behind the robot's side) and aim offsets
# along the path [m] (negative: behind the robot's nominal position)
ANGLES = (0.0, 45.0, 90.0, 120.0, 150.0)
AIM = (-0.03, 0.0, 0.02)
LEADS = (0.05, 0.1, 0.15, 0.22, 0.3)
MOVING_ANGLES = (0.0, 90.0, 135.0)
STATIC_SPOTS = 3
FULL_ANGLES = (0.0, 20.0, 45.0, 70.0, 90.0, 100.0, 110.0, 120.0, 135.0, 150.0, 165.0)
FULL_AIM = (-0.05, -0.03, -0.015, 0.0, 0.01, 0.02, 0.04)
# earlier contact times tried per approach (besides T), the admissible ones of highest nominal
# speed first, on a grid of 1/CONTACT_STEPS segment
EARLY_KNOTS = 2
FULL_EARLY_KNOTS = 4
CONTACT_STEPS = 2
FULL_CONTACT_STEPS = 4
# x0, err, acc (nh, 2), tag, the aimed contact time t_c [s] (T for the other objectives)
Candidate = tuple[np.ndarray, np.ndarray, np.ndarray, str, float]


def _speeds(nh: int, n_move: int, seg: float, v_cap: float, a_cap: float, stop: bool,
            end: int | None = None) -> np.ndarray:
    """Speed at the nh + 1 segment knots: at rest, then n_move segments of motion up to knot
    ``end`` (default nh) that ramp up at a_cap to v_cap (and, with stop, back down to rest at the
    last knot); after ``end`` the speed is held."""
    end = nh if end is None else end
    v = np.zeros(nh + 1)
    first = end - n_move
    for i in range(first + 1, end + 1):
        v[i] = min(v_cap, v[i - 1] + a_cap * seg)
    if stop:
        for i in range(end, first, -1):
            v[i] = min(v[i], (end - i) * a_cap * seg)
        v[end] = 0.0
    v[end + 1:] = v[end]
    return v


def _travel(v: np.ndarray, seg: float, t_end: float | None = None) -> float:
    """Distance covered with piecewise-linear speed between the knots (up to time t_end)."""
    if t_end is None:
        return float(np.sum(0.5 * (v[1:] + v[:-1]) * seg))
    i = min(int(math.floor(t_end / seg + 1e-9)), len(v) - 1)
    full = float(np.sum(0.5 * (v[1:i + 1] + v[:i]) * seg))
    tau = t_end - i * seg
    if tau <= 1e-12 or i >= len(v) - 1:
        return full + v[i] * max(tau, 0.0)
    return full + v[i] * tau + 0.5 * (v[i + 1] - v[i]) / seg * tau * tau


def nominal_speed(pr: Problem, t: float) -> float:
    """The robot's nominal (unbraked) Cartesian speed at time t [m/s]."""
    dx, dy = pr.sc.path.dpos(pr.sc.phi0 + pr.cfg.omega * t)
    return float(pr.cfg.omega * math.hypot(float(dx), float(dy)))


def contact_times(pr: Problem, steps: int) -> list[float]:
    """The times before the horizon's end, on a grid of seg / steps from two segments on, at
    which the nominal speed is higher than at T, the fastest first (ties: the earlier first);
    empty on a path at constant speed."""
    v_end = nominal_speed(pr, pr.t_move)
    ts = [i * pr.seg / steps for i in range(2 * steps, pr.nh * steps)]
    ts = [t for t in ts if nominal_speed(pr, t) > v_end * (1.0 + 1e-6)]
    return sorted(ts, key=lambda t: (-round(nominal_speed(pr, t), 12), t))


def _frame(pr: Problem, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The robot's nominal (unbraked) position at t, the path's unit tangent and normal there
    (the normal toward the side of the path the scenario's box reaches farther into)."""
    phi = pr.sc.phi0 + pr.cfg.omega * t
    x, y = pr.sc.path.pos(phi)
    dx, dy = pr.sc.path.dpos(phi)
    tang = np.array([float(dx), float(dy)])
    tang /= max(float(np.linalg.norm(tang)), 1e-12)
    nrm = np.array([-tang[1], tang[0]])
    (_, _), (ylo, yhi) = pr.sc.box
    if abs(yhi) < abs(ylo):
        nrm = -nrm
    return np.array([float(x), float(y)]), tang, nrm


def _ok_start(pr: Problem, x0: np.ndarray) -> bool:
    (bx, by) = pr.sc.box
    inside = bx[0] <= x0[0] <= bx[1] and by[0] <= x0[1] <= by[1]
    d0 = float(np.linalg.norm(x0 - pr.s0[3:5])) - pr.model.human_radius
    return bool(inside and d0 >= pr.dstart + 1e-6)


def _approach(pr: Problem, aim: np.ndarray, e: np.ndarray, stop: bool, tag: str,
              extra: int, t_c: float | None = None) -> Iterator[Candidate]:
    """The human moving along -e onto aim at time t_c (default t_move), its motion ending at the
    knot at or after t_c: the latest admissible start (fewest moving segments), and that one with
    ``extra`` more segments."""
    mdl, nh, seg = pr.model, pr.nh, pr.seg
    t_c = pr.t_move if t_c is None else t_c
    end = min(nh, int(math.ceil(t_c / seg - 1e-9)))
    v_cap, a_cap = 0.98 * mdl.human_speed, 0.98 * mdl.human_acc

    def start(n: int) -> np.ndarray:
        return aim + _travel(_speeds(nh, n, seg, v_cap, a_cap, stop, end), seg, t_c) * e

    first = next((n for n in range(2, end + 1) if _ok_start(pr, start(n))), None)
    if first is None:
        return
    err = mdl.sensing_error * 0.99 * e
    for n_move in (first, first + extra):
        if n_move > end:
            continue
        v = _speeds(nh, n_move, seg, v_cap, a_cap, stop, end)
        x0 = start(n_move)
        if _ok_start(pr, x0):
            yield x0, err, np.outer(np.diff(v) / seg, -e), f"{tag} n={n_move}", t_c


def candidates(pr: Problem, full: bool = False) -> list[Candidate]:
    """The structured grid of one problem (deterministic)."""
    out: list[Candidate] = []
    m, E = pr.model.human_radius, pr.model.sensing_error
    if pr.objective == "static":
        p0, tang, nrm = _frame(pr, 0.0)
        lo = pr.dstart + m + 1e-3
        (bx, _) = pr.sc.box
        # distances along the path from the robot's start (straight paths: the path line)
        d_hi = min(lo + 0.15, float(np.dot(np.array([bx[1], 0.0]) - pr.s0[3:5], tang)) - 1e-3)
        spots = np.linspace(lo, max(lo, d_hi), (3 * STATIC_SPOTS) if full else STATIC_SPOTS)
        for d in spots:
            for lateral in (0.0, m):
                x0 = pr.s0[3:5] + d * tang + lateral * nrm
                if not _ok_start(pr, x0):
                    continue
                for err in (0.99 * E * tang, np.zeros(2)):
                    out.append((x0, err, np.zeros((0, 2)),
                                f"static d={d:.3f} lat={lateral:.2f} err={err[0]:+.3f}", pr.T))
        return out
    angles = FULL_ANGLES if full else (ANGLES if pr.objective == "contact" else MOVING_ANGLES)
    offsets = (FULL_AIM if full else AIM) if pr.objective == "contact" else LEADS
    # contact: the horizon's end, then the earlier times of highest nominal speed
    times = [pr.t_move]
    if pr.objective == "contact":
        times += contact_times(pr, FULL_CONTACT_STEPS if full else CONTACT_STEPS)
    n_early = FULL_EARLY_KNOTS if full else EARLY_KNOTS
    frames = [_frame(pr, t) for t in times]
    for th in angles:
        c, s = math.cos(math.radians(th)), math.sin(math.radians(th))
        for b in offsets:
            picked = 0
            for i, t_c in enumerate(times):
                if i and picked >= n_early:
                    break
                p_t, tang, nrm = frames[i]
                e = c * tang + s * nrm
                tc = f" tc={t_c:.3f}" if i else ""
                got = list(_approach(pr, p_t + b * tang, e, pr.objective == "moving",
                                     f"{pr.objective} theta={th:.0f} b={b:+.3f}{tc}", 2, t_c))
                out.extend(got)
                picked += bool(got) and i > 0
    return out
