"""Independent reference model of the phaseguard kernel, in numpy.

Written from the paper (shared/paper/phase-progress-control.md) and docs/semantics.md only, never
from kernel/src: agreement between the two is evidence, not an echo. It computes exactly what
docs/semantics.md specifies, section by section:

=====================  ==================================================================
semantics.md           functions here
=====================  ==================================================================
1. Impulse Orb         :func:`orb_ratio`, :func:`orb_blend`, :func:`orb_shaped`,
                       :func:`orb_blend_printed` (the discontinuous erratum, for contrast)
2. Prognosis Window    :func:`window_psi`, :func:`window_bounds`, :func:`window_blend`
3. Fusion              :func:`fuse`, :func:`applied_gamma`
4. Baselines           :func:`ssm_speed_limit`, :func:`ssm_gamma`, :func:`rsz_gamma`
5. Phase + limiter     :func:`phase_advance`, :func:`phase_check`, :func:`phase_trajectory`
6. Faults              :func:`config_validate`, :func:`check_input`
one tick               :func:`step` (all laws over all pairs, fusion, limiter, faults)
path helper            :class:`Path` (``validate``, ``eval``, ``window``, ``fill_point``)
=====================  ==================================================================

Conventions. SI units. Positions and velocities are arrays whose last axis has length 3; the
pair laws broadcast over every leading axis, so ``orb_ratio(x[:, None], v[:, None], xh[None])``
gives the (robot, keypoint) matrix. Scalars come back as numpy floats or arrays. Statuses and
fault bits are named by their C spelling (``"PG_ERR_RANGE"``, ``"PG_FAULT_WINDOW"``).
The configuration is a :class:`Config` dataclass whose fields and defaults mirror ``PgConfig``
and ``pg_defaults.h``; an input is an :class:`Input` dataclass mirroring ``PgInput`` (arrays hold
only the used rows).

Where docs/semantics.md leaves a detail open the choice made here is marked "choice:" in a
docstring; the golden vectors (analysis/golden.py) pin each such choice against the kernel.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

__all__ = [
    "MIN_DISTANCE", "ORB_RATIO_MAX", "NO_DISTANCE", "LIMIT_POSITION", "LIMIT_SPEED",
    "LIMIT_RADIUS", "LIMIT_AGE", "MAX_ROBOT_POINTS", "MAX_WINDOW", "MAX_SAMPLES",
    "MAX_KEYPOINTS", "MAX_WAYPOINTS", "STATUSES", "FAULT_BITS", "ORB_SOURCES", "FUSIONS", "LAWS",
    "PHASE_MODES", "Config", "Input", "Phase", "Output",
    "orb_ratio", "orb_blend", "orb_blend_printed", "orb_shaped", "window_psi", "window_bounds",
    "window_blend", "fuse", "applied_gamma", "ssm_speed_limit", "ssm_gamma", "rsz_gamma",
    "orb_pair", "window_pair", "ssm_pair", "rsz_pair", "LIMIT_MARGIN",
    "config_validate", "phase_check", "phase_advance", "phase_trajectory", "check_input", "step",
    "Path",
]

# ---- constants (docs/semantics.md "Notation", pg_defaults.h) --------------------------------
MIN_DISTANCE = 1.0e-6      # [m] distances below this count as contact
ORB_RATIO_MAX = 1.0e9      # [1/s] orb ratio of a contact
KAPPA_MIN = 1.0e-3         # [s] smallest kappa_in, kappa_out (0.5 / KAPPA_MIN < ORB_RATIO_MAX)
ALPHA_MIN = 1.0e-6         # the largest window weight is at least this
NO_DISTANCE = 1.0e9        # [m] min_distance reported when there is no keypoint
LIMIT_POSITION = 100.0     # [m] |coordinate| of any position
LIMIT_SPEED = 100.0        # [m/s] |component| of any velocity
LIMIT_RADIUS = 10.0        # [m] keypoint radius
LIMIT_AGE = 1.0e6          # [s] keypoint age
MAX_ROBOT_POINTS = 16
MAX_WINDOW = 64
MAX_SAMPLES = MAX_WINDOW + 1
MAX_KEYPOINTS = 128
MAX_WAYPOINTS = 256

# the C enum PgStatus, in order (value = index)
STATUSES = (
    "PG_OK", "PG_ERR_NULL",
    "PG_ERR_CFG_KAPPA_IN", "PG_ERR_CFG_KAPPA_OUT", "PG_ERR_CFG_ORB_SOURCE", "PG_ERR_CFG_WINDOW_N",
    "PG_ERR_CFG_WINDOW_DELTA", "PG_ERR_CFG_ALPHA", "PG_ERR_CFG_R_IN", "PG_ERR_CFG_R_OUT",
    "PG_ERR_CFG_BETA", "PG_ERR_CFG_BETA_ZERO", "PG_ERR_CFG_FUSION", "PG_ERR_CFG_LAW",
    "PG_ERR_CFG_SSM", "PG_ERR_CFG_RSZ", "PG_ERR_CFG_MAX_AGE", "PG_ERR_CFG_UNCERTAINTY",
    "PG_ERR_CFG_OMEGA", "PG_ERR_CFG_DT", "PG_ERR_CFG_LIMITER", "PG_ERR_CFG_PHASE_MODE",
    "PG_ERR_COUNT", "PG_ERR_NONFINITE", "PG_ERR_RANGE", "PG_ERR_STALE", "PG_ERR_PHASE_STATE",
    "PG_ERR_PATH",
)
# PG_FAULT_* bits of PgOutput.faults
FAULT_BITS = {
    "PG_FAULT_COUNT": 0x0001, "PG_FAULT_ROBOT_POS": 0x0002, "PG_FAULT_ROBOT_VEL": 0x0004,
    "PG_FAULT_WINDOW": 0x0008, "PG_FAULT_HUMAN_POS": 0x0010, "PG_FAULT_HUMAN_RADIUS": 0x0020,
    "PG_FAULT_HUMAN_AGE": 0x0040, "PG_FAULT_HUMAN_VEL": 0x0080, "PG_FAULT_STALE": 0x0100,
    "PG_FAULT_PHASE": 0x0200, "PG_FAULT_CONFIG": 0x0400, "PG_FAULT_NULL": 0x0800,
}
ORB_SOURCES = ("PG_ORB_NOMINAL", "PG_ORB_SHAPED")
FUSIONS = ("PG_FUSION_MEAN", "PG_FUSION_MAX")
LAWS = ("PG_LAW_FUSED", "PG_LAW_SSM", "PG_LAW_RSZ", "PG_LAW_NONE")
PHASE_MODES = ("PG_PHASE_CLAMP", "PG_PHASE_WRAP")


def _arr(x: Any) -> np.ndarray:
    return np.asarray(x, dtype=np.float64)


_LIBM_COS = np.frompyfunc(math.cos, 1, 1)


def _cos(x: Any) -> np.ndarray:
    """cos of every element by the C library's cos (the one the kernel calls), not numpy's: numpy
    dispatches float64 cos to SIMD code on CPUs with AVX-512, whose last bit differs from libm's,
    and the golden vectors must regenerate bit for bit on any x86-64 machine."""
    return np.asarray(_LIBM_COS(x), dtype=np.float64)


def _dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Dot product over the last axis, summed x + y + z in that order."""
    return a[..., 0] * b[..., 0] + a[..., 1] * b[..., 1] + a[..., 2] * b[..., 2]


def _norm(a: np.ndarray) -> np.ndarray:
    return np.sqrt(_dot(a, a))


# =============================================================================================
# 1. Impulse Orb
# =============================================================================================
def orb_ratio(x: Any, v: Any, xh: Any, margin: Any = 0.0) -> np.ndarray:
    """Orb ratio u [1/s] of robot point x [m] with intended velocity v [m/s] and keypoint xh [m].

    With p = xh - x, c = v.p/|p| and surface distance d = |p| - margin:
    contact |p| < MIN_DISTANCE gives ORB_RATIO_MAX if the robot moves (v.v > 0) else 0;
    c <= 0 (moving away or sideways) gives c/|p| <= 0; d < MIN_DISTANCE while approaching gives
    ORB_RATIO_MAX; otherwise min(c/d, ORB_RATIO_MAX). With margin 0 this is Eq. (7)'s
    x_d'^T p_h / |p_h|^2. Broadcasts over leading axes.
    """
    x, v, xh, margin = _arr(x), _arr(v), _arr(xh), _arr(margin)
    p = xh - x
    n = _norm(p)
    vv = _dot(v, v)
    with np.errstate(divide="ignore", invalid="ignore"):
        c = _dot(v, p) / n
        d = n - margin
        away = c / n
        ahead = np.minimum(c / d, ORB_RATIO_MAX)
    u = np.where(c <= 0.0, away, np.where(d < MIN_DISTANCE, ORB_RATIO_MAX, ahead))
    u = np.where(n < MIN_DISTANCE, np.where(vv > 0.0, ORB_RATIO_MAX, 0.0), u)
    return u


def orb_blend(u: Any, kappa_in: float, kappa_out: float) -> np.ndarray:
    """Continuous Impulse Orb blend (semantics.md 1, the erratum of Eq. (7)).

    lo = 0.5/kappa_out, hi = 0.5/kappa_in: 1 for u >= hi, 0 for u < lo, and
    0.5 (1 - cos(pi (u - lo)/(hi - lo))) between. kappa_in == kappa_out is a step at hi.
    """
    u = _arr(u)
    lo, hi = 0.5 / kappa_out, 0.5 / kappa_in
    if hi > lo:
        mid = 0.5 * (1.0 - _cos(np.pi * (u - lo) / (hi - lo)))
    else:
        mid = np.zeros_like(u)
    return np.where(u >= hi, 1.0, np.where(u < lo, 0.0, mid))


def orb_blend_printed(u: Any, kappa_in: float, kappa_out: float) -> np.ndarray:
    """Eq. (7) exactly as printed (numerator 0.5 u - 1/kappa_out): discontinuous at both
    spheres. Not what the kernel computes; kept to show the erratum (and as a mutant oracle)."""
    u = _arr(u)
    lo, hi = 0.5 / kappa_out, 0.5 / kappa_in
    den = 1.0 / kappa_in - 1.0 / kappa_out
    with np.errstate(divide="ignore", invalid="ignore"):
        mid = 0.5 * (1.0 - _cos(np.pi * (0.5 * u - 1.0 / kappa_out) / den))
    return np.where(u >= hi, 1.0, np.where(u < lo, 0.0, mid))


def orb_shaped(u: Any, kappa_in: float, kappa_out: float) -> np.ndarray:
    """Shaped orb: the unique gamma in [0, 1] with gamma = orb_blend((1 - gamma) u).

    Solved by bisection of g(gamma) = gamma - blend((1 - gamma) u), which rises strictly with
    gamma (g(0) <= 0 <= g(1)), run until the bracket stops shrinking (full double precision),
    returning the upper end (conservative). blend(u) <= 0 gives exactly 0. Vectorised.
    """
    u = _arr(u)
    lo = np.zeros_like(u)
    hi = np.ones_like(u)
    # the bracket [lo, hi] keeps g(lo) < 0 <= g(hi); 60 halvings reach 2^-60 and then the
    # midpoint equals an end point: stop when nothing moves any more (at most ~1075 halvings)
    for _ in range(1100):
        mid = 0.5 * (lo + hi)
        g = mid - orb_blend((1.0 - mid) * u, kappa_in, kappa_out)
        up = g >= 0.0
        new_hi = np.where(up, mid, hi)
        new_lo = np.where(up, lo, mid)
        if np.array_equal(new_hi, hi) and np.array_equal(new_lo, lo):
            break
        lo, hi = new_lo, new_hi
    return np.where(orb_blend(u, kappa_in, kappa_out) <= 0.0, 0.0, hi)


# =============================================================================================
# 2. Prognosis Window
# =============================================================================================
def window_psi(samples: Any, xh: Any, alpha: Any, margin: Any = 0.0) -> np.ndarray:
    """Weighted proximity psi = sum_i alpha_i / d_i [1/m], Eq. (9)-(10), with
    d_i = max(|samples_i - xh| - margin, MIN_DISTANCE).

    samples: (..., n + 1, 3); xh: (..., 3) broadcast against samples[..., 0, :]; alpha: (n + 1,).
    The sum runs i = 0..n in order.
    """
    s, xh, a, margin = _arr(samples), _arr(xh), _arr(alpha), _arr(margin)
    d = np.maximum(_norm(s - xh[..., None, :]) - margin[..., None], MIN_DISTANCE)
    terms = a / d
    total = terms[..., 0]
    for i in range(1, terms.shape[-1]):
        total = total + terms[..., i]
    return total


def window_bounds(alpha: Any, r_in: float, r_out: float) -> tuple[float, float]:
    """(psi_in, psi_out) of Eq. (11)-(12): sum(alpha)/r_in and sum(alpha)/r_out [1/m]."""
    a = _arr(alpha)
    total = 0.0
    for ai in a:
        total += float(ai)
    return total / r_in, total / r_out


def window_blend(psi: Any, psi_in: float, psi_out: float) -> np.ndarray:
    """The Prognosis Window blend of Eq. (13), written the paper's way:
    1 for psi >= psi_in, 0.5 (1 + cos(pi (psi_in - psi)/(psi_in - psi_out))) for
    psi_out <= psi < psi_in, 0 below psi_out (psi_in == psi_out is a step)."""
    psi = _arr(psi)
    if psi_in > psi_out:
        mid = 0.5 * (1.0 + _cos(np.pi * (psi_in - psi) / (psi_in - psi_out)))
    else:
        mid = np.zeros_like(psi)
    return np.where(psi >= psi_in, 1.0, np.where(psi < psi_out, 0.0, mid))


# =============================================================================================
# 3. Fusion and the applied gamma
# =============================================================================================
def fuse(gamma_io: float, gamma_pw: float, beta_io: float, beta_pw: float,
         fusion: str = "PG_FUSION_MEAN") -> tuple[float, str]:
    """Eq. (14) (``PG_FUSION_MEAN``), evaluated as w_io gamma_io + w_pw gamma_pw with
    w = beta / (beta_io + beta_pw), or the maximum of the laws with non-zero weight
    (``PG_FUSION_MAX``). Returns (gamma, status).

    choice (argument checks of the single-call pg_fuse, order): fusion mode, weights finite in
    [0, 1e6] (PG_ERR_CFG_BETA), not both zero (PG_ERR_CFG_BETA_ZERO), then gammas finite
    (PG_ERR_NONFINITE) and in [0, 1] (PG_ERR_RANGE). Any error gives gamma = 1.
    """
    if fusion not in FUSIONS:
        return 1.0, "PG_ERR_CFG_FUSION"
    for b in (beta_io, beta_pw):
        if not math.isfinite(b) or b < 0.0 or b > 1.0e6:
            return 1.0, "PG_ERR_CFG_BETA"
    if beta_io == 0.0 and beta_pw == 0.0:
        return 1.0, "PG_ERR_CFG_BETA_ZERO"
    for g in (gamma_io, gamma_pw):
        if not math.isfinite(g):
            return 1.0, "PG_ERR_NONFINITE"
        if g < 0.0 or g > 1.0:
            return 1.0, "PG_ERR_RANGE"
    if fusion == "PG_FUSION_MEAN":
        # weights normalised first: a tiny (even subnormal) weight cannot underflow its law away
        total = beta_io + beta_pw
        return (beta_io / total) * gamma_io + (beta_pw / total) * gamma_pw, "PG_OK"
    return max(gamma_io if beta_io > 0.0 else 0.0, gamma_pw if beta_pw > 0.0 else 0.0), "PG_OK"


def applied_gamma(law: str, gamma_fused: float, gamma_ssm: float, gamma_rsz: float,
                  ssm_floor: int) -> float:
    """The gamma that drives the phase (semantics.md 3), with the final guard (outside [0, 1]
    or NaN gives 1)."""
    if law == "PG_LAW_FUSED":
        g = max(gamma_fused, gamma_ssm) if ssm_floor else gamma_fused
    elif law == "PG_LAW_SSM":
        g = gamma_ssm
    elif law == "PG_LAW_RSZ":
        g = gamma_rsz
    else:
        g = 0.0
    if not (0.0 <= g <= 1.0):  # also NaN
        g = 1.0
    return float(g)


# =============================================================================================
# 4. Baselines
# =============================================================================================
def ssm_speed_limit(distance: Any, human_speed: Any, reaction_time: float, deceleration: float,
                    intrusion: float = 0.0, robot_uncertainty: float = 0.0) -> np.ndarray:
    """ISO/TS 15066 allowed robot speed [m/s]: the v >= 0 with S_p(v) = distance, where
    S_p(v) = v_h (T_r + v/a) + v T_r + v^2/(2a) + C + Z_r; 0 when distance <= C + v_h T_r + Z_r.
    v = a (sqrt(b^2 + 2 (d - c)/a) - b) with b = T_r + v_h/a, c = v_h T_r + C + Z_r."""
    d, vh = _arr(distance), _arr(human_speed)
    a = deceleration
    b = reaction_time + vh / a
    c = vh * reaction_time + intrusion + robot_uncertainty
    with np.errstate(invalid="ignore"):
        v = a * (np.sqrt(b * b + 2.0 * (d - c) / a) - b)
    return np.where(d > c, v, 0.0)


def ssm_gamma(x: Any, v: Any, xh: Any, margin: Any, human_speed: Any, cfg: Config) -> np.ndarray:
    """SSM gamma of pairs: clamp(1 - v_allowed/|v|, 0, 1), 0 for a robot at rest; the distance is
    the surface distance |x - xh| - margin. Broadcasts."""
    x, v, xh = _arr(x), _arr(v), _arr(xh)
    d = _norm(x - xh) - _arr(margin)
    s = _norm(v)
    va = ssm_speed_limit(d, human_speed, cfg.ssm_reaction_time, cfg.ssm_deceleration,
                         cfg.ssm_intrusion, cfg.ssm_robot_uncertainty)
    with np.errstate(divide="ignore", invalid="ignore"):
        g = np.clip(1.0 - va / s, 0.0, 1.0)
    return np.where(s > 0.0, g, 0.0)


def rsz_gamma(x: Any, xh: Any, margin: Any, radius: float, speed_factor: float) -> np.ndarray:
    """Reduced Speed Zone gamma of pairs: 1 - speed_factor when |x - xh| - margin < radius."""
    d = _norm(_arr(x) - _arr(xh)) - _arr(margin)
    return np.where(d < radius, 1.0 - speed_factor, 0.0)


# ---- checked single-pair laws (pg_*_pair): parameters first, then measurements ------------
LIMIT_MARGIN = 30.0  # [m] keypoint radius plus sensor uncertainty


def _measure(values: Sequence[tuple[Any, float]], nonnegative: Sequence[float] = ()) -> str:
    """Status of a single-pair call's measurements: any NaN/Inf is PG_ERR_NONFINITE (before any
    range fault), any |component| beyond its limit or a negative value among `nonnegative`
    (margins, speeds) PG_ERR_RANGE."""
    if any(not np.all(np.isfinite(_arr(a))) for a, _ in values):
        return "PG_ERR_NONFINITE"
    if any(np.any(np.abs(_arr(a)) > lim) for a, lim in values) or any(
            x < 0.0 for x in nonnegative):
        return "PG_ERR_RANGE"
    return "PG_OK"


def orb_pair(x: Any, v: Any, xh: Any, margin: float, kappa_in: float, kappa_out: float,
             source: str = "PG_ORB_NOMINAL") -> tuple[float, str]:
    """Checked Impulse Orb gamma of one pair (pg_orb_pair): (gamma, status), gamma 1 on error.
    Parameters as in :func:`config_validate`; margin in [0, LIMIT_MARGIN]."""
    c = Config(kappa_in=kappa_in, kappa_out=kappa_out, orb_source=source)
    st = config_validate(c)
    if st in ("PG_ERR_CFG_KAPPA_IN", "PG_ERR_CFG_KAPPA_OUT", "PG_ERR_CFG_ORB_SOURCE"):
        return 1.0, st
    st = _measure([(x, LIMIT_POSITION), (v, LIMIT_SPEED), (xh, LIMIT_POSITION),
                   (margin, LIMIT_MARGIN)], (margin,))
    if st != "PG_OK":
        return 1.0, st
    u = orb_ratio(x, v, xh, margin)
    f = orb_shaped if source == "PG_ORB_SHAPED" else orb_blend
    return float(f(u, kappa_in, kappa_out)), "PG_OK"


def window_pair(samples: Any, xh: Any, margin: float, alpha: Any, r_in: float,
                r_out: float) -> tuple[float, str]:
    """Checked Prognosis Window gamma of one pair (pg_window_pair): n + 1 = len(samples) in
    [2, MAX_SAMPLES] (else PG_ERR_CFG_WINDOW_N), then alpha, r_in, r_out, then measurements."""
    s = _arr(samples).reshape(-1, 3)
    if not 2 <= len(s) <= MAX_SAMPLES:
        return 1.0, "PG_ERR_CFG_WINDOW_N"
    c = Config(window_n=len(s) - 1, alpha=[float(a) for a in _arr(alpha).ravel()],
               r_in_h=r_in, r_out_h=r_out)
    st = config_validate(c)
    if st in ("PG_ERR_CFG_ALPHA", "PG_ERR_CFG_R_IN", "PG_ERR_CFG_R_OUT"):
        return 1.0, st
    st = _measure([(s, LIMIT_POSITION), (xh, LIMIT_POSITION), (margin, LIMIT_MARGIN)],
                  (margin,))
    if st != "PG_OK":
        return 1.0, st
    a = c.used_alpha()
    psi_in, psi_out = window_bounds(a, r_in, r_out)
    return float(window_blend(window_psi(s, xh, a, margin), psi_in, psi_out)), "PG_OK"


def ssm_pair(cfg: Config, x: Any, v: Any, xh: Any, margin: float,
             human_speed: float) -> tuple[float, str]:
    """Checked SSM gamma of one pair (pg_ssm_pair): the configuration must validate; human_speed
    in [0, LIMIT_SPEED]; margin in [0, LIMIT_MARGIN]."""
    st = config_validate(cfg)
    if st != "PG_OK":
        return 1.0, st
    st = _measure([(x, LIMIT_POSITION), (v, LIMIT_SPEED), (xh, LIMIT_POSITION),
                   (margin, LIMIT_MARGIN), (human_speed, LIMIT_SPEED)], (margin, human_speed))
    if st != "PG_OK":
        return 1.0, st
    return float(ssm_gamma(x, v, xh, margin, human_speed, cfg)), "PG_OK"


def rsz_pair(x: Any, xh: Any, margin: float, radius: float,
             speed_factor: float) -> tuple[float, str]:
    """Checked Reduced Speed Zone gamma of one pair (pg_rsz_pair)."""
    st = config_validate(Config(rsz_radius=radius, rsz_speed_factor=speed_factor))
    if st == "PG_ERR_CFG_RSZ":
        return 1.0, st
    st = _measure([(x, LIMIT_POSITION), (xh, LIMIT_POSITION), (margin, LIMIT_MARGIN)],
                  (margin,))
    if st != "PG_OK":
        return 1.0, st
    return float(rsz_gamma(x, xh, margin, radius, speed_factor)), "PG_OK"


# =============================================================================================
# configuration
# =============================================================================================
def _default_alpha() -> list[float]:
    return [4.0, 3.0, 2.0, 1.0] + [0.0] * (MAX_SAMPLES - 4)


@dataclass
class Config:
    """Mirror of ``PgConfig``; defaults are those of ``pg_config_default()`` (pg_defaults.h).
    Enums are held by their C names. ``alpha`` holds all MAX_SAMPLES slots (only the first
    window_n + 1 are used)."""

    kappa_in: float = 0.5
    kappa_out: float = 1.5
    orb_source: str = "PG_ORB_NOMINAL"
    window_n: int = 3
    window_delta: float = 0.045
    alpha: list[float] = field(default_factory=_default_alpha)
    r_in_h: float = 0.05
    r_out_h: float = 0.15
    beta_io: float = 0.5
    beta_pw: float = 0.5
    fusion: str = "PG_FUSION_MEAN"
    law: str = "PG_LAW_FUSED"
    ssm_floor: int = 0
    ssm_human_speed: float = 1.6
    ssm_reaction_time: float = 0.1
    ssm_deceleration: float = 2.0
    ssm_intrusion: float = 0.0
    ssm_robot_uncertainty: float = 0.0
    rsz_radius: float = 0.3
    rsz_speed_factor: float = 1.0 / 3.0
    sensor_uncertainty: float = 0.0
    max_age: float = 0.1
    omega: float = 0.1
    dt: float = 0.001
    phase_acc_max: float = 2.0
    phase_jerk_max: float = 200.0
    phase_mode: str = "PG_PHASE_CLAMP"

    def used_alpha(self) -> np.ndarray:
        """alpha_0 .. alpha_n."""
        return _arr(self.alpha[: self.window_n + 1])

    def replace(self, **changes: Any) -> Config:
        """A copy with some fields changed."""
        changes.setdefault("alpha", list(self.alpha))
        return dataclasses.replace(self, **changes)

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)


def _in_range(x: float, lo: float, hi: float, lo_open: bool = False) -> bool:
    """x finite and in [lo, hi] (or (lo, hi])."""
    if not math.isfinite(x):
        return False
    return (x > lo if lo_open else x >= lo) and x <= hi


def config_validate(cfg: Config) -> str:
    """The status naming the first bad parameter, or ``"PG_OK"`` (semantics.md 6.2).

    Parameters are checked in the order of the PG_ERR_CFG_* statuses, with the ranges stated in
    pg_status.h, except r_in_h in [MIN_DISTANCE, 100] m: window distances are floored at
    MIN_DISTANCE, so a smaller r_in_h would put psi_in out of reach and the window could never
    stop the robot. choice (semantics.md does not state them; these are the ranges the kernel's
    validator states): ssm_human_speed in [0, 10] m/s, ssm_reaction_time in [0, 10] s,
    ssm_deceleration in [1e-3, 1e3] m/s^2, ssm_intrusion and ssm_robot_uncertainty in [0, 10] m;
    rsz_radius in [0, 100] m and rsz_speed_factor in [0, 1]; ssm_floor other than 0/1 is
    PG_ERR_CFG_LAW.
    """
    if not _in_range(cfg.kappa_in, KAPPA_MIN, 1e3):
        return "PG_ERR_CFG_KAPPA_IN"
    if not _in_range(cfg.kappa_out, KAPPA_MIN, 1e3) or cfg.kappa_out < cfg.kappa_in:
        return "PG_ERR_CFG_KAPPA_OUT"
    if cfg.orb_source not in ORB_SOURCES:
        return "PG_ERR_CFG_ORB_SOURCE"
    if not (1 <= cfg.window_n <= MAX_WINDOW):
        return "PG_ERR_CFG_WINDOW_N"
    if not _in_range(cfg.window_delta, 0.0, 1.0):
        return "PG_ERR_CFG_WINDOW_DELTA"
    a = cfg.alpha[: cfg.window_n + 1]
    if any(not _in_range(ai, 0.0, 1e6) for ai in a) or not any(ai >= ALPHA_MIN for ai in a):
        return "PG_ERR_CFG_ALPHA"
    if not _in_range(cfg.r_in_h, MIN_DISTANCE, 100.0):
        return "PG_ERR_CFG_R_IN"
    if not _in_range(cfg.r_out_h, 0.0, 100.0, lo_open=True) or cfg.r_out_h < cfg.r_in_h:
        return "PG_ERR_CFG_R_OUT"
    if not (_in_range(cfg.beta_io, 0.0, 1e6) and _in_range(cfg.beta_pw, 0.0, 1e6)):
        return "PG_ERR_CFG_BETA"
    if cfg.beta_io == 0.0 and cfg.beta_pw == 0.0:
        return "PG_ERR_CFG_BETA_ZERO"
    if cfg.fusion not in FUSIONS:
        return "PG_ERR_CFG_FUSION"
    if cfg.law not in LAWS or cfg.ssm_floor not in (0, 1):
        return "PG_ERR_CFG_LAW"
    if not (_in_range(cfg.ssm_human_speed, 0.0, 10.0)
            and _in_range(cfg.ssm_reaction_time, 0.0, 10.0)
            and _in_range(cfg.ssm_deceleration, 1e-3, 1e3)
            and _in_range(cfg.ssm_intrusion, 0.0, 10.0)
            and _in_range(cfg.ssm_robot_uncertainty, 0.0, 10.0)):
        return "PG_ERR_CFG_SSM"
    if not (_in_range(cfg.rsz_radius, 0.0, 100.0) and _in_range(cfg.rsz_speed_factor, 0.0, 1.0)):
        return "PG_ERR_CFG_RSZ"
    if not _in_range(cfg.max_age, 0.0, 1e3):
        return "PG_ERR_CFG_MAX_AGE"
    if not _in_range(cfg.sensor_uncertainty, 0.0, 10.0):
        return "PG_ERR_CFG_UNCERTAINTY"
    if not _in_range(cfg.omega, 0.0, 1e3):
        return "PG_ERR_CFG_OMEGA"
    if not _in_range(cfg.dt, 1e-6, 1.0):
        return "PG_ERR_CFG_DT"
    if not (_in_range(cfg.phase_acc_max, 0.0, 1e9, lo_open=True)
            and _in_range(cfg.phase_jerk_max, 0.0, 1e9, lo_open=True)):
        return "PG_ERR_CFG_LIMITER"
    if cfg.phase_mode not in PHASE_MODES:
        return "PG_ERR_CFG_PHASE_MODE"
    return "PG_OK"


# =============================================================================================
# 5. Phase progress and the limiter
# =============================================================================================
@dataclass(frozen=True)
class Phase:
    """Mirror of ``PgPhase``: phi [phase], omega = Omega_star [1/s], omega_rate [1/s^2]."""

    phi: float = 0.0
    omega: float = 0.0
    omega_rate: float = 0.0


def phase_check(cfg: Config, state: Phase) -> str:
    """``"PG_OK"`` or ``"PG_ERR_PHASE_STATE"``: finite, phi in [0, 1], Omega_s in [0, Omega],
    |Omega_s'| <= phase_acc_max."""
    ok = (_in_range(state.phi, 0.0, 1.0) and _in_range(state.omega, 0.0, cfg.omega)
          and math.isfinite(state.omega_rate) and abs(state.omega_rate) <= cfg.phase_acc_max)
    return "PG_OK" if ok else "PG_ERR_PHASE_STATE"


def _limiter_rate(e: float, rate: float, acc: float, jerk: float, dt: float) -> float:
    """The limiter's new rate (semantics.md 5): the largest rate that can still land on the
    target, approached within one jerk step, bounded by acc."""
    s = jerk * dt
    q = abs(e) / (s * dt)
    k = max(math.ceil((math.sqrt(1.0 + 8.0 * q) - 1.0) / 2.0), 1)
    sign = 1.0 if e > 0.0 else (-1.0 if e < 0.0 else 0.0)
    r_star = sign * min(acc, s * (q / k + (k - 1) / 2.0))
    step_ = min(max(r_star - rate, -s), s)
    return min(max(rate + step_, -acc), acc)


def phase_advance(cfg: Config, state: Phase, omega_target: float) -> Phase:
    """One tick of the limiter and the integrator (pg_phase_advance, valid arguments).

    The target is clamped to [0, Omega] (NaN or infinite counts as 0: a bad target brakes);
    the rate moves with
    |dOmega/dt| <= acc and |d2Omega/dt2| <= jerk; Omega_s is clamped to [0, Omega] (the rate
    then recomputed); phi += Omega_s dt, clamped at 1 or wrapped to [0, 1).
    """
    t = min(max(omega_target, 0.0), cfg.omega) if math.isfinite(omega_target) else 0.0
    e = t - state.omega
    rate = _limiter_rate(e, state.omega_rate, cfg.phase_acc_max, cfg.phase_jerk_max, cfg.dt)
    om = state.omega + rate * cfg.dt
    if om < 0.0 or om > cfg.omega:
        om = min(max(om, 0.0), cfg.omega)
        rate = (om - state.omega) / cfg.dt
    phi = state.phi + om * cfg.dt
    if cfg.phase_mode == "PG_PHASE_WRAP":
        phi = phi - math.floor(phi)
    else:
        phi = min(phi, 1.0)
    return Phase(phi, om, rate)


def phase_trajectory(cfg: Config, state: Phase, targets: Sequence[float]) -> list[Phase]:
    """The states after each tick of a sequence of omega targets [1/s]."""
    out = []
    for t in targets:
        state = phase_advance(cfg, state, float(t))
        out.append(state)
    return out


# =============================================================================================
# 6. Faults and one tick
# =============================================================================================
@dataclass
class Input:
    """Mirror of ``PgInput``. Arrays hold the used rows (counts may exceed them only in a count
    fault, after which nothing else is read). window: (n_window_points, window_n + 1, 3)."""

    robot_pos: np.ndarray
    robot_vel: np.ndarray
    window: np.ndarray
    human_pos: np.ndarray
    human_radius: np.ndarray
    human_age: np.ndarray
    human_vel: np.ndarray
    human_has_vel: np.ndarray
    phase: Phase = Phase()
    n_robot: int | None = None
    n_window_points: int | None = None
    n_human: int | None = None

    def __post_init__(self) -> None:
        self.robot_pos = _arr(self.robot_pos).reshape(-1, 3)
        self.robot_vel = _arr(self.robot_vel).reshape(-1, 3)
        self.human_pos = _arr(self.human_pos).reshape(-1, 3)
        nh = len(self.human_pos)
        w = _arr(self.window)
        self.window = w.reshape(-1, w.shape[-2], 3) if w.ndim >= 2 and w.size else \
            np.zeros((0, 1, 3))
        self.human_radius = np.broadcast_to(_arr(self.human_radius), (nh,)).copy()
        self.human_age = np.broadcast_to(_arr(self.human_age), (nh,)).copy()
        hv = _arr(self.human_vel)
        self.human_vel = np.zeros((nh, 3)) if hv.size == 0 else hv.reshape(nh, 3)
        self.human_has_vel = np.broadcast_to(np.asarray(self.human_has_vel, dtype=np.int64),
                                             (nh,)).copy()
        if self.n_robot is None:
            self.n_robot = len(self.robot_pos)
        if self.n_window_points is None:
            self.n_window_points = len(self.window)
        if self.n_human is None:
            self.n_human = nh


@dataclass
class Output:
    """Mirror of ``PgOutput``: status and fault fields by C name, all gammas, the explanation and
    the phase state after the tick. Pairs are (robot, keypoint), (-1, -1) where none decided."""

    status: str = "PG_OK"
    faults: int = 0
    bad_field: int = 0
    bad_index: int = -1
    gamma_io: float = 1.0
    gamma_pw: float = 1.0
    gamma_ssm: float = 1.0
    gamma_rsz: float = 1.0
    gamma_fused: float = 1.0
    gamma: float = 1.0
    orb_ratio: float = 0.0
    psi: float = 0.0
    min_distance: float = NO_DISTANCE
    omega_target: float = 0.0
    omega_star: float = 0.0
    phase: Phase = Phase()
    pair_io: tuple[int, int] = (-1, -1)
    pair_pw: tuple[int, int] = (-1, -1)
    pair_ssm: tuple[int, int] = (-1, -1)
    pair_rsz: tuple[int, int] = (-1, -1)

    def fault_names(self) -> list[str]:
        return [k for k, b in FAULT_BITS.items() if self.faults & b]


def _count_ok(cfg: Config, inp: Input) -> bool:
    nr, nw, nh = inp.n_robot, inp.n_window_points, inp.n_human
    assert nr is not None and nw is not None and nh is not None
    if not (1 <= nr <= MAX_ROBOT_POINTS) or not (0 <= nh <= MAX_KEYPOINTS) or nw > nr or nw < 0:
        return False
    # choice: "the fused law uses the window" means law == PG_LAW_FUSED and beta_pw > 0
    return not (cfg.law == "PG_LAW_FUSED" and cfg.beta_pw > 0.0 and nw < 1)


def _classify(value: np.ndarray, limit: float) -> str:
    """``"PG_OK"``, ``"PG_ERR_NONFINITE"`` (NaN/Inf anywhere, checked first) or
    ``"PG_ERR_RANGE"`` (|component| > limit) for one element."""
    if not np.all(np.isfinite(value)):
        return "PG_ERR_NONFINITE"
    if np.any(np.abs(value) > limit):
        return "PG_ERR_RANGE"
    return "PG_OK"


def check_input(cfg: Config, inp: Input) -> tuple[str, int, int, int]:
    """Measurement checks of semantics.md 6.5 (counts assumed valid): returns
    (status, fault bits, bad_field bit, bad_index) of the first bad element, or
    ("PG_OK", 0, 0, -1).

    Element order: robot positions, intended velocities, window samples (index = robot point),
    keypoint positions, radii ([0, 10] m), ages ([0, 1e6] s; then age > max_age is stale),
    human_has_vel (0 or 1, a fault of PG_FAULT_HUMAN_VEL) and the velocities of keypoints that
    have one. choice: within a field, elements are visited by index and the first bad element of
    the first bad field is reported; an element that is both out of [0, 1e6] and stale reports
    the range fault; radii and ages below zero are range faults.
    """
    faults = 0
    first: tuple[str, int, int] | None = None

    def note(bit: str, index: int, status: str) -> None:
        nonlocal faults, first
        faults |= FAULT_BITS[bit]
        if first is None:
            first = (status, FAULT_BITS[bit], index)

    nr, nw, nh = int(inp.n_robot or 0), int(inp.n_window_points or 0), int(inp.n_human or 0)
    vector_fields = (("PG_FAULT_ROBOT_POS", inp.robot_pos[:nr], LIMIT_POSITION),
                     ("PG_FAULT_ROBOT_VEL", inp.robot_vel[:nr], LIMIT_SPEED),
                     ("PG_FAULT_WINDOW", inp.window[:nw, : cfg.window_n + 1], LIMIT_POSITION),
                     ("PG_FAULT_HUMAN_POS", inp.human_pos[:nh], LIMIT_POSITION))
    for bit, rows, limit in vector_fields:
        for i, row in enumerate(rows):
            st = _classify(row, limit)
            if st != "PG_OK":
                note(bit, i, st)
    for h in range(nh):
        rho = inp.human_radius[h]
        st = "PG_ERR_NONFINITE" if not math.isfinite(rho) else (
            "PG_ERR_RANGE" if not 0.0 <= rho <= LIMIT_RADIUS else "PG_OK")
        if st != "PG_OK":
            note("PG_FAULT_HUMAN_RADIUS", h, st)
    for h in range(nh):
        age = inp.human_age[h]
        if not math.isfinite(age):
            note("PG_FAULT_HUMAN_AGE", h, "PG_ERR_NONFINITE")
        elif not 0.0 <= age <= LIMIT_AGE:
            note("PG_FAULT_HUMAN_AGE", h, "PG_ERR_RANGE")
        elif age > cfg.max_age:
            note("PG_FAULT_STALE", h, "PG_ERR_STALE")
    for h in range(nh):
        flag = int(inp.human_has_vel[h])
        if flag not in (0, 1):
            note("PG_FAULT_HUMAN_VEL", h, "PG_ERR_RANGE")
        elif flag == 1:
            st = _classify(inp.human_vel[h], LIMIT_SPEED)
            if st != "PG_OK":
                note("PG_FAULT_HUMAN_VEL", h, st)
    if first is None:
        return "PG_OK", 0, 0, -1
    return first[0], faults, first[1], first[2]


def _argmax_first(m: np.ndarray) -> tuple[int, int]:
    """(row, column) of the first maximum in row-major order (robot-major)."""
    flat = int(np.argmax(m))
    return divmod(flat, m.shape[1])  # type: ignore[return-value]


def _failsafe_phase(state: Phase) -> Phase:
    """At rest at the old phase (clamped to [0, 1]; non-finite gives 0)."""
    phi = state.phi if math.isfinite(state.phi) else 0.0
    return Phase(min(max(phi, 0.0), 1.0), 0.0, 0.0)


def step(cfg: Config, inp: Input) -> Output:
    """One control tick (pg_step): every law over every (robot point, keypoint) pair, fusion,
    the applied gamma, the limiter and the phase; or the fail-safe output naming the fault.

    Laws, with margin m_h = radius_h + sensor_uncertainty:
    gamma_io = blend or shaped fixed point of u_max = max over pairs of orb_ratio;
    gamma_pw = window_blend(psi_max), psi over the first n_window_points robot points;
    gamma_ssm = max of pair gammas with v_h = max(ssm_human_speed, |u_h|) where measured;
    gamma_rsz = 1 - rsz_speed_factor if any pair is inside the zone;
    min_distance = smallest |x_r - x_h| - m_h.
    choice (pairs, "the pair that decided a law; -1 where none did"): pair_io is the first
    (robot-major) pair with the largest u and pair_pw the first with the largest psi, even when
    the law gives 0; pair_ssm is the first pair with the largest pair gamma, (-1, -1) when
    gamma_ssm = 0; pair_rsz is the first pair inside the zone, (-1, -1) when none is; all
    (-1, -1) with no keypoint (and pair_pw without window points).
    With no keypoint every gamma is 0, orb_ratio = psi = 0, min_distance = NO_DISTANCE.
    On faults (semantics.md 6): every gamma 1, orb_ratio = psi = 0, min_distance = 0 (choice:
    conservative), pairs (-1, -1); config fault or phase-state fault -> at rest at the old phase
    (clamped to [0, 1], NaN -> 0); count or measurement fault -> the phase brakes through the
    limiter toward 0.
    """
    out = Output(min_distance=0.0)  # the fail-safe output: every gamma 1, distance 0
    st = config_validate(cfg)
    if st != "PG_OK":
        out.status, out.faults, out.bad_field = st, FAULT_BITS["PG_FAULT_CONFIG"], \
            FAULT_BITS["PG_FAULT_CONFIG"]
        out.phase = _failsafe_phase(inp.phase)
        return out
    if phase_check(cfg, inp.phase) != "PG_OK":
        out.status, out.faults, out.bad_field = "PG_ERR_PHASE_STATE", FAULT_BITS[
            "PG_FAULT_PHASE"], FAULT_BITS["PG_FAULT_PHASE"]
        out.phase = _failsafe_phase(inp.phase)
        return out

    def brake(o: Output) -> Output:
        o.phase = phase_advance(cfg, inp.phase, 0.0)
        o.omega_star = o.phase.omega
        return o

    if not _count_ok(cfg, inp):
        out.status, out.faults, out.bad_field = "PG_ERR_COUNT", FAULT_BITS["PG_FAULT_COUNT"], \
            FAULT_BITS["PG_FAULT_COUNT"]
        return brake(out)
    st, faults, bad_field, bad_index = check_input(cfg, inp)
    if st != "PG_OK":
        out.status, out.faults, out.bad_field, out.bad_index = st, faults, bad_field, bad_index
        return brake(out)

    nr, nw, nh = int(inp.n_robot or 0), int(inp.n_window_points or 0), int(inp.n_human or 0)
    x = inp.robot_pos[:nr]
    v = inp.robot_vel[:nr]
    xh = inp.human_pos[:nh]
    margin = inp.human_radius[:nh] + cfg.sensor_uncertainty
    out.status = "PG_OK"
    out.min_distance = NO_DISTANCE
    if nh == 0:
        out.gamma_io = out.gamma_pw = out.gamma_ssm = out.gamma_rsz = out.gamma_fused = 0.0
    else:
        # Impulse Orb over all pairs
        u = orb_ratio(x[:, None], v[:, None], xh[None], margin[None])
        out.pair_io = _argmax_first(u)
        out.orb_ratio = float(u[out.pair_io])
        if cfg.orb_source == "PG_ORB_SHAPED":
            out.gamma_io = float(orb_shaped(out.orb_ratio, cfg.kappa_in, cfg.kappa_out))
        else:
            out.gamma_io = float(orb_blend(out.orb_ratio, cfg.kappa_in, cfg.kappa_out))
        # Prognosis Window over the points that carry samples
        if nw > 0:
            alpha = cfg.used_alpha()
            samples = inp.window[:nw, : cfg.window_n + 1]
            psi = window_psi(samples[:, None], xh[None], alpha, margin[None])
            out.pair_pw = _argmax_first(psi)
            out.psi = float(psi[out.pair_pw])
            psi_in, psi_out = window_bounds(alpha, cfg.r_in_h, cfg.r_out_h)
            out.gamma_pw = float(window_blend(out.psi, psi_in, psi_out))
        else:
            out.gamma_pw = 0.0
        # speed and separation monitoring
        vh = np.full(nh, cfg.ssm_human_speed)
        meas = inp.human_has_vel[:nh] == 1
        vh[meas] = np.maximum(cfg.ssm_human_speed, _norm(inp.human_vel[:nh][meas]))
        gs = ssm_gamma(x[:, None], v[:, None], xh[None], margin[None], vh[None], cfg)
        out.gamma_ssm = float(gs.max())
        if out.gamma_ssm > 0.0:
            out.pair_ssm = _argmax_first(gs)
        # distances and the Reduced Speed Zone
        dist = _norm(x[:, None] - xh[None]) - margin[None]
        out.min_distance = float(dist.min())
        inside = dist < cfg.rsz_radius
        if inside.any():
            out.pair_rsz = _argmax_first(inside.astype(np.int64))
        out.gamma_rsz = float(rsz_gamma(x[:, None], xh[None], margin[None], cfg.rsz_radius,
                                        cfg.rsz_speed_factor).max())
        out.gamma_fused = fuse(out.gamma_io, out.gamma_pw, cfg.beta_io, cfg.beta_pw,
                               cfg.fusion)[0]
    out.gamma = applied_gamma(cfg.law, out.gamma_fused, out.gamma_ssm, out.gamma_rsz,
                              cfg.ssm_floor)
    out.omega_target = (1.0 - out.gamma) * cfg.omega
    out.phase = phase_advance(cfg, inp.phase, out.omega_target)
    out.omega_star = out.phase.omega
    return out


# =============================================================================================
# path helper
# =============================================================================================
class Path:
    """Piecewise-linear x_d(phi) through waypoints (n, 3) [m] at knots 0 = k_0 < ... < k_{n-1}
    = 1; cyclic paths wrap phi and must be closed (last point == first point)."""

    def __init__(self, points: Any, knots: Any = None, cyclic: bool = False) -> None:
        self.points = _arr(points).reshape(-1, 3)
        n = len(self.points)
        self.knots = np.linspace(0.0, 1.0, n) if knots is None else _arr(knots).ravel()
        self.cyclic = cyclic

    def validate(self) -> str:
        """``"PG_OK"`` or ``"PG_ERR_PATH"``: 2..MAX_WAYPOINTS points, knots finite, strictly
        increasing from exactly 0 to exactly 1, points finite with |coordinate| <= 100 m, a cyclic
        path closed."""
        n = len(self.points)
        k = self.knots
        ok = (2 <= n <= MAX_WAYPOINTS and len(k) == n and bool(np.all(np.isfinite(k)))
              and k[0] == 0.0 and k[-1] == 1.0 and bool(np.all(np.diff(k) > 0.0))
              and _classify(self.points, LIMIT_POSITION) == "PG_OK")
        if ok and self.cyclic:
            ok = bool(np.array_equal(self.points[0], self.points[-1]))
        return "PG_OK" if ok else "PG_ERR_PATH"

    def _phase(self, phi: float) -> float:
        if self.cyclic:
            return phi - math.floor(phi)
        return min(max(phi, 0.0), 1.0)

    def eval(self, phi: float) -> tuple[np.ndarray, np.ndarray]:
        """(x_d(phi) [m], dx_d/dphi [m/phase]); at a knot the derivative is the segment ahead's
        (the last segment's at phi = 1). phi is clamped (open) or wrapped (cyclic).
        choice: the position is p_j + (phi - k_j)/(k_{j+1} - k_j) (p_{j+1} - p_j)."""
        t = self._phase(phi)
        k = self.knots
        j = int(np.searchsorted(k, t, side="right")) - 1
        j = min(max(j, 0), len(k) - 2)
        h = k[j + 1] - k[j]
        seg = self.points[j + 1] - self.points[j]
        pos = self.points[j] + ((t - k[j]) / h) * seg
        return pos, seg / h

    def window(self, phi: float, window_delta: float, n: int) -> np.ndarray:
        """Samples x_d(phi + i delta), i = 0..n, delta = window_delta/n, shape (n + 1, 3);
        an open path holds its last point beyond phi = 1."""
        delta = window_delta / n
        return np.array([self.eval(phi + i * delta)[0] for i in range(n + 1)])

    def fill_point(self, cfg: Config, phi: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(position x_d(phi), intended velocity x_d'(phi) Omega, window samples) of one robot
        point tracking the path kinematically; at the end of an open path (phi >= 1) the phase
        no longer progresses, so the intended velocity is 0."""
        pos, dpos = self.eval(phi)
        vel = np.zeros(3) if (not self.cyclic and phi >= 1.0) else dpos * cfg.omega
        return pos, vel, self.window(phi, cfg.window_delta, cfg.window_n)
