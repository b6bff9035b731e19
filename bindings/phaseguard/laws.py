"""The braking laws for a single (robot point, keypoint) pair.

Bad *measurements* (NaN, Inf, beyond the PG_LIMIT_* magnitudes) return the fail-safe 1.0;
invalid *parameters* raise :class:`ConfigError` (a ``ValueError``) naming the parameter. The
``*_status`` variants are the core tier: they never raise on either and return
``(gamma, Status)``.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from phaseguard._lib import Fusion, OrbSource, Status, ffi, lib
from phaseguard.config import Config, parameter_of
from phaseguard.errors import ConfigError

__all__ = ["impulse_orb", "impulse_orb_status", "prognosis_window", "prognosis_window_status",
           "fuse", "fuse_status", "ssm", "rsz", "orb_ratio", "orb_blend", "orb_shaped",
           "window_psi", "window_blend", "ssm_speed_limit"]


def _vec3(name: str, x: Any) -> Any:
    a = np.ascontiguousarray(x, dtype=np.float64)
    if a.shape != (3,):
        raise ValueError(f"{name} must have shape (3,), got {a.shape}")
    return ffi.from_buffer("double[]", a)


def _samples(samples: Any) -> tuple[Any, int, np.ndarray]:
    s = np.ascontiguousarray(samples, dtype=np.float64)
    if s.ndim != 2 or s.shape[1] != 3:
        raise ValueError(f"samples must have shape (n + 1, 3), got {s.shape}")
    return ffi.cast("double(*)[3]", ffi.from_buffer(s)), s.shape[0], s


def _enum_arg(enum_type: Any, value: Any, invalid: int) -> int:
    """The C value of an enum argument given as the enum, its name or an integer. An unknown name
    or a negative or huge integer becomes ``invalid`` (the C enum's *_COUNT sentinel), so that the
    kernel rejects it with its status: the core tier never raises on a bad parameter."""
    if isinstance(value, str):
        member = enum_type.__members__.get(value.upper())
        return int(member) if member is not None else invalid
    v = int(value)
    return v if 0 <= v < 2**31 else invalid


def _raise_on_parameter(st: Status, values: dict[str, Any], names: dict[str, str]) -> None:
    """Raises ConfigError for a PG_ERR_CFG_* status, naming the caller's own argument:
    ``names`` maps the status name to the argument (or "a/b" for both), ``values`` the arguments
    to their values."""
    if st.name.startswith("PG_ERR_CFG_"):
        name = names.get(st.name, parameter_of(st))
        raise ConfigError(st, name, values.get(name, {k: values.get(k) for k in name.split("/")}))


_ORB_ARGUMENTS = {"PG_ERR_CFG_KAPPA_IN": "kappa_in", "PG_ERR_CFG_KAPPA_OUT": "kappa_out",
                  "PG_ERR_CFG_ORB_SOURCE": "source"}
_WINDOW_ARGUMENTS = {"PG_ERR_CFG_WINDOW_N": "samples", "PG_ERR_CFG_ALPHA": "alpha",
                     "PG_ERR_CFG_R_IN": "r_in", "PG_ERR_CFG_R_OUT": "r_out"}


def impulse_orb_status(x: Any, xd_dot: Any, xh: Any, kappa_in: float, kappa_out: float, *,
                       margin: float = 0.0,
                       source: OrbSource | str = OrbSource.NOMINAL) -> tuple[float, Status]:
    """Impulse Orb gamma and status for robot point x [m] with intended velocity xd_dot [m/s]
    and keypoint xh [m]; kappa [s]; margin [m] shrinks the distance."""
    g = ffi.new("double*")
    st = Status(lib.pg_orb_pair(_vec3("x", x), _vec3("xd_dot", xd_dot), _vec3("xh", xh),
                                float(margin), float(kappa_in), float(kappa_out),
                                _enum_arg(OrbSource, source, lib.PG_ORB_SOURCE_COUNT), g))
    return float(g[0]), st


def impulse_orb(x: Any, xd_dot: Any, xh: Any, kappa_in: float, kappa_out: float, *,
                margin: float = 0.0, source: OrbSource | str = OrbSource.NOMINAL) -> float:
    """Impulse Orb gamma in [0, 1] (continuous form of Eq. (7)); 1.0 on bad measurements."""
    gamma, st = impulse_orb_status(x, xd_dot, xh, kappa_in, kappa_out, margin=margin,
                                   source=source)
    _raise_on_parameter(st, {"kappa_in": kappa_in, "kappa_out": kappa_out, "source": source},
                        _ORB_ARGUMENTS)
    return gamma


def prognosis_window_status(samples: Any, xh: Any, alpha: Any, r_in: float, r_out: float, *,
                            margin: float = 0.0) -> tuple[float, Status]:
    """Prognosis Window gamma and status: samples (n + 1, 3) [m] are x_d(phi + i delta)."""
    ptr, n, _keep = _samples(samples)
    a = np.ascontiguousarray(alpha, dtype=np.float64).ravel()
    if a.size != n:  # one weight per sample, or the kernel would read past alpha
        return 1.0, Status.PG_ERR_CFG_ALPHA
    g = ffi.new("double*")
    st = Status(lib.pg_window_pair(ptr, n, _vec3("xh", xh), float(margin),
                                   ffi.from_buffer("double[]", a), float(r_in), float(r_out), g))
    return float(g[0]), st


def prognosis_window(samples: Any, xh: Any, alpha: Any, r_in: float, r_out: float, *,
                     margin: float = 0.0) -> float:
    """Prognosis Window gamma in [0, 1] (Eq. (8)-(13)); 1.0 on bad measurements."""
    gamma, st = prognosis_window_status(samples, xh, alpha, r_in, r_out, margin=margin)
    _raise_on_parameter(st, {"samples": f"{len(np.asarray(samples))} samples",
                             "alpha": [float(a) for a in np.ravel(alpha)], "r_in": r_in,
                             "r_out": r_out},
                        _WINDOW_ARGUMENTS)
    return gamma


def fuse_status(gamma_io: float, gamma_pw: float, beta_io: float, beta_pw: float, *,
                fusion: Fusion | str = Fusion.MEAN) -> tuple[float, Status]:
    """Fused gamma and status: Eq. (14) (mean) or the maximum of the weighted laws."""
    g = ffi.new("double*")
    st = Status(lib.pg_fuse(float(gamma_io), float(gamma_pw), float(beta_io), float(beta_pw),
                            _enum_arg(Fusion, fusion, lib.PG_FUSION_COUNT), g))
    return float(g[0]), st


def fuse(gamma_io: float, gamma_pw: float, beta_io: float, beta_pw: float, *,
         fusion: Fusion | str = Fusion.MEAN) -> float:
    """Fused gamma in [0, 1]; 1.0 when a gamma is NaN or outside [0, 1]."""
    gamma, st = fuse_status(gamma_io, gamma_pw, beta_io, beta_pw, fusion=fusion)
    bad_beta = "beta_io/beta_pw"
    if st == Status.PG_ERR_CFG_BETA:  # which weight: the kernel's check with the other one valid
        bad_beta = "beta_io" if fuse_status(0.0, 0.0, beta_io, 1.0)[1] == st else "beta_pw"
    _raise_on_parameter(st, {"beta_io": beta_io, "beta_pw": beta_pw, "fusion": fusion},
                        {"PG_ERR_CFG_BETA": bad_beta, "PG_ERR_CFG_BETA_ZERO": "beta_io/beta_pw",
                         "PG_ERR_CFG_FUSION": "fusion"})
    return gamma


def ssm(config: Config, x: Any, v: Any, xh: Any, *, margin: float = 0.0,
        human_speed: float | None = None) -> float:
    """ISO/TS 15066 SSM gamma for one pair with the ``ssm_*`` parameters of ``config``."""
    config.check()
    vh = config.ssm_human_speed if human_speed is None else human_speed
    g = ffi.new("double*")
    lib.pg_ssm_pair(config.cdata, _vec3("x", x), _vec3("v", v), _vec3("xh", xh), float(margin),
                    float(vh), g)
    return float(g[0])


def rsz(x: Any, xh: Any, *, margin: float = 0.0, radius: float = 0.3,
        speed_factor: float = 1.0 / 3.0) -> float:
    """Reduced Speed Zone gamma: 1 - speed_factor inside the zone, else 0."""
    g = ffi.new("double*")
    st = Status(lib.pg_rsz_pair(_vec3("x", x), _vec3("xh", xh), float(margin), float(radius),
                                float(speed_factor), g))
    if st.name.startswith("PG_ERR_CFG_"):
        # which argument is out of range: the kernel's check with a valid speed factor
        probe = lib.pg_rsz_pair(_vec3("x", x), _vec3("xh", xh), 0.0, float(radius), 0.5, g)
        bad = "radius" if Status(probe) == st else "speed_factor"
        _raise_on_parameter(st, {"radius": radius, "speed_factor": speed_factor},
                            {"PG_ERR_CFG_RSZ": bad})
    return float(g[0])


# ---- raw building blocks: measurements unchecked (they must be finite and within the limits);
# ---- the blends' kappas are checked -------------------------------------------------------------
def orb_ratio(x: Any, v: Any, xh: Any, margin: float = 0.0) -> float:
    """u = v^T p / (|p| d) [1/s] (pg_orb_ratio)."""
    return float(lib.pg_orb_ratio(_vec3("x", x), _vec3("v", v), _vec3("xh", xh), float(margin)))


def _check_kappas(kappa_in: float, kappa_out: float) -> None:
    """Raises ConfigError unless the kernel's validator accepts the two kappas (the precondition
    of pg_orb_blend and pg_orb_shaped): checked in a default configuration of its own, so the
    call is reentrant."""
    cfg = ffi.new("PgConfig*")
    lib.pg_config_default(cfg)
    cfg.kappa_in = float(kappa_in)
    cfg.kappa_out = float(kappa_out)
    _raise_on_parameter(Status(lib.pg_config_validate(cfg)),
                        {"kappa_in": kappa_in, "kappa_out": kappa_out}, _ORB_ARGUMENTS)


def orb_blend(u: float, kappa_in: float, kappa_out: float) -> float:
    """Continuous orb blend of u (pg_orb_blend); any u, kappas checked (ConfigError)."""
    _check_kappas(kappa_in, kappa_out)
    return float(lib.pg_orb_blend(float(u), float(kappa_in), float(kappa_out)))


def orb_shaped(u: float, kappa_in: float, kappa_out: float) -> float:
    """Shaped-orb fixed point gamma = blend((1 - gamma) u) (pg_orb_shaped); kappas checked."""
    _check_kappas(kappa_in, kappa_out)
    return float(lib.pg_orb_shaped(float(u), float(kappa_in), float(kappa_out)))


def window_psi(samples: Any, xh: Any, alpha: Any, margin: float = 0.0) -> float:
    """psi = sum alpha_i / d_i [1/m] (pg_window_psi)."""
    ptr, n, _keep = _samples(samples)
    a = np.ascontiguousarray(alpha, dtype=np.float64).ravel()
    if a.size != n:
        raise ValueError("alpha needs one weight per sample")
    return float(lib.pg_window_psi(ptr, n, _vec3("xh", xh), float(margin),
                                   ffi.from_buffer("double[]", a)))


def window_blend(psi: float, psi_in: float, psi_out: float) -> float:
    """Window blend of psi (pg_window_blend)."""
    return float(lib.pg_window_blend(float(psi), float(psi_in), float(psi_out)))


def ssm_speed_limit(config: Config, distance: float, human_speed: float) -> float:
    """Largest robot speed [m/s] whose protective separation fits ``distance`` [m]."""
    return float(lib.pg_ssm_speed_limit(config.cdata, float(distance), float(human_speed)))
