"""The laws, the paper's parameter sets and the scenario geometries of the worst-case search."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

# ---- the paper's parameter sets (overrides of pg_config_default) --------------------------------
PARAM_SETS: dict[str, dict[str, Any]] = {
    # kernel defaults: Exp. I orb, Exp. II-A window, Exp. III-C fusion
    "default": {},
    # Sec. III-A: r_in,r = 0.15 m, r_out,r = 0.45 m at 0.3 m/s
    "I": {"kappa_in": 0.5, "kappa_out": 1.5},
    # Fig. 3: r_in,r = 0.075 m, r_out,r = 0.225 m (at 0.3 m/s)
    "fig3": {"kappa_in": 0.25, "kappa_out": 0.75},
    # Table IV
    "II-A": {"window_delta": 0.045, "window_n": 3, "alpha": [4, 3, 2, 1], "r_in_h": 0.05,
             "r_out_h": 0.15},
    "II-B": {"window_delta": 0.045, "window_n": 3, "alpha": [1, 2, 3, 4], "r_in_h": 0.05,
             "r_out_h": 0.15},
    "II-C": {"window_delta": 0.45, "window_n": 3, "alpha": [4, 3, 2, 1], "r_in_h": 0.05,
             "r_out_h": 0.15},
    # Table V (with the Exp. I orb and the Exp. II-A window)
    "III-A": {"beta_io": 1.0, "beta_pw": 0.0},
    "III-B": {"beta_io": 0.0, "beta_pw": 1.0},
    "III-C": {"beta_io": 0.5, "beta_pw": 0.5},
}

# ---- the laws (overrides applied after the parameter set) ---------------------------------------
LAWS: dict[str, dict[str, Any]] = {
    "orb_nominal": {"law": "fused", "beta_io": 1.0, "beta_pw": 0.0, "orb_source": "nominal"},
    "orb_shaped": {"law": "fused", "beta_io": 1.0, "beta_pw": 0.0, "orb_source": "shaped"},
    "window": {"law": "fused", "beta_io": 0.0, "beta_pw": 1.0},
    "fused_mean": {"law": "fused", "fusion": "mean"},
    "fused_max": {"law": "fused", "fusion": "max"},
    "ssm": {"law": "ssm"},
    "fused_ssm": {"law": "fused", "fusion": "mean", "ssm_floor": True},
}

# (law, parameter set) pairs searched. Table V's III-A and III-B under the mean are the orb alone
# (orb_nominal/I) and the window alone (window/II-A): searched once, under those names.
CASES: list[tuple[str, str]] = [
    ("orb_nominal", "I"), ("orb_nominal", "fig3"), ("orb_shaped", "I"),
    ("window", "II-A"), ("window", "II-B"), ("window", "II-C"),
    ("fused_mean", "III-C"), ("fused_max", "III-C"), ("ssm", "default"), ("fused_ssm", "III-C"),
]
ALIASES = {("fused_mean", "III-A"): ("orb_nominal", "I"),
           ("fused_mean", "III-B"): ("window", "II-A")}

# [m/s] Exp. I: along x at up to 0.3 m/s. The straight path is 2 m long (Exp. I: 1 m) so that a
# human who starts outside every zone can still stand on it; in Cartesian terms the limiter's
# bounds there are 2 L = 4 m/s^2 and 400 m/s^3, and the window's length Delta L is doubled.
STRAIGHT_SPEED = 0.3
COSINE_OMEGA = 0.1    # [1/s] Exp. II/III: x_d = 0.35 cos(2 pi phi) - 0.35


def config_dict(law: str, pset: str, omega: float) -> dict[str, Any]:
    """The kernel configuration (a dict for phaseguard.Config.from_dict) of a case."""
    d: dict[str, Any] = {}
    d.update(PARAM_SETS[pset])
    d.update(LAWS[law])
    d["omega"] = omega
    return d


def make_config(law: str, pset: str, omega: float) -> Any:
    import phaseguard as pg
    return pg.Config.from_dict(config_dict(law, pset, omega)).check()


# ---- paths (written once for numpy and CasADi: `m` is the module) --------------------------------
@dataclass(frozen=True)
class Path2:
    """A planar path x_d(phi) (z = 0) with its derivative, for numpy (m=np) or CasADi (m=ca)."""

    kind: str              # "straight" or "cosine"
    length: float = 1.0    # straight: [m] along +x from the origin
    amplitude: float = 0.35  # cosine: x_d = A cos(2 pi phi) - A

    def pos(self, phi: Any, m: Any = np) -> tuple[Any, Any]:
        if self.kind == "straight":
            return self.length * phi, 0.0 * phi
        return self.amplitude * m.cos(2.0 * np.pi * phi) - self.amplitude, 0.0 * phi

    def dpos(self, phi: Any, m: Any = np) -> tuple[Any, Any]:
        if self.kind == "straight":
            return self.length + 0.0 * phi, 0.0 * phi
        return -2.0 * np.pi * self.amplitude * m.sin(2.0 * np.pi * phi), 0.0 * phi

    @property
    def dpos_max(self) -> float:
        """max |x_d'| [m/phase]."""
        return self.length if self.kind == "straight" else 2.0 * np.pi * self.amplitude

    @property
    def dpos_min_moving(self) -> float:
        """min |x_d'| where the path is traversed at constant direction (straight only)."""
        return self.length if self.kind == "straight" else 0.0


@dataclass(frozen=True)
class Scenario:
    """Path, start phase, nominal rate and the box of the human's start position."""

    name: str
    path: Path2
    phi0: float
    box: tuple[tuple[float, float], tuple[float, float]]  # ((x_lo, x_hi), (y_lo, y_hi))
    guesses: tuple[tuple[float, float], ...] = field(default=())  # human start guesses
    wrap: bool = False

    def omega(self) -> float:
        return STRAIGHT_SPEED / self.path.length if self.path.kind == "straight" else COSINE_OMEGA

    def speed(self) -> float:
        """Peak nominal Cartesian speed [m/s]."""
        return self.omega() * self.path.dpos_max


SCENARIOS: dict[str, Scenario] = {
    # the path runs straight at the human
    "straight": Scenario("straight", Path2("straight", 2.0), 0.025, ((0.2, 1.9), (-0.3, 0.3)),
                         guesses=((1.2, 0.0), (0.9, 0.02), (1.5, -0.05))),
    # the robot passes beside the human (who may step toward the path)
    "tangential": Scenario("tangential", Path2("straight", 2.0), 0.025,
                           ((0.0, 1.9), (0.06, 1.2)),
                           guesses=((0.8, 0.12), (1.0, 0.3), (0.6, 0.5))),
    # the paper's cyclic path x_d = 0.35 cos(2 pi phi) - 0.35, hand near the far end (Fig. 9)
    # (the box reaches 1 m beside the path so that the human can come from any side, and far
    # enough along it for the window of Table IV's II-C, which reaches 1.2 m)
    "cosine": Scenario("cosine", Path2("cosine"), 0.25, ((-2.0, 1.0), (-1.0, 1.0)),
                       guesses=((-0.75, 0.0), (-0.6, 0.05), (-1.0, -0.02)), wrap=True),
}
