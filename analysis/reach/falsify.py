"""The structured falsifier: a cheap grid of human motions, each run through the compiled kernel,
whose best members seed ipopt (analysis/reach/search.py).

Every candidate lives in the search's own decision space (start position, sensing error,
piecewise-constant accelerations on the problem's segment grid) and respects the model by
construction: |v| <= 0.98 v_h, |a| <= 0.98 a_h, start in the scenario's box and outside every
zone (d(0) >= d_start). The geometries:

- ``contact``: the human rushes at (almost) v_h along a straight line onto the robot's nominal
  position at the end of the horizon, shifted by ``b`` along the path, from the approach angle
  theta (0: head-on from ahead, 90: from the side, above 90: from behind the robot's side);
  the sensing error points back along the approach (the human is seen farther away).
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
Candidate = tuple[np.ndarray, np.ndarray, np.ndarray, str]  # x0, err, acc (nh, 2), tag


def _speeds(nh: int, n_move: int, seg: float, v_cap: float, a_cap: float, stop: bool
            ) -> np.ndarray:
    """Speed at the nh + 1 segment knots: at rest, then n_move segments of motion that ramp up at
    a_cap to v_cap (and, with stop, back down to rest at the last knot)."""
    v = np.zeros(nh + 1)
    first = nh - n_move
    for i in range(first + 1, nh + 1):
        v[i] = min(v_cap, v[i - 1] + a_cap * seg)
    if stop:
        for i in range(nh, first, -1):
            v[i] = min(v[i], (nh - i) * a_cap * seg)
        v[nh] = 0.0
    return v


def _travel(v: np.ndarray, seg: float) -> float:
    """Distance covered with piecewise-linear speed between the knots."""
    return float(np.sum(0.5 * (v[1:] + v[:-1]) * seg))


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
              extra: int) -> Iterator[Candidate]:
    """The human moving along -e onto aim at t_move: the latest admissible start (fewest moving
    segments), and that one with ``extra`` more segments."""
    mdl, nh, seg = pr.model, pr.nh, pr.seg
    v_cap, a_cap = 0.98 * mdl.human_speed, 0.98 * mdl.human_acc
    first = next((n for n in range(2, nh + 1)
                  if _ok_start(pr, aim + _travel(_speeds(nh, n, seg, v_cap, a_cap, stop), seg)
                               * e)), None)
    if first is None:
        return
    err = mdl.sensing_error * 0.99 * e
    for n_move in (first, first + extra):
        if n_move > nh:
            continue
        v = _speeds(nh, n_move, seg, v_cap, a_cap, stop)
        x0 = aim + _travel(v, seg) * e
        if _ok_start(pr, x0):
            yield x0, err, np.outer(np.diff(v) / seg, -e), f"{tag} n={n_move}"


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
                                f"static d={d:.3f} lat={lateral:.2f} err={err[0]:+.3f}"))
        return out
    angles = FULL_ANGLES if full else (ANGLES if pr.objective == "contact" else MOVING_ANGLES)
    offsets = (FULL_AIM if full else AIM) if pr.objective == "contact" else LEADS
    p_t, tang, nrm = _frame(pr, pr.t_move)
    for th in angles:
        c, s = math.cos(math.radians(th)), math.sin(math.radians(th))
        e = c * tang + s * nrm
        for b in offsets:
            aim = p_t + b * tang
            out.extend(_approach(pr, aim, e, pr.objective == "moving",
                                 f"{pr.objective} theta={th:.0f} b={b:+.3f}", 2))
    return out
