"""Parameter synthesis from the closed-form bounds of analysis/reach/bounds.py.

For a robot speed v on a straight path (|x_d'| = L), the limiter of the configuration, the
system model (latency, frame rate, error, lag, human speed) and the ISO/TS 15066 hand speed,
find the smallest kappa_in, r_in,h and window length Delta for which the head-on bound gives
tier 1: the robot at rest before contact (margin >= 0), and tier 2: robot speed at contact below
the permissible transient speed; and the SSM parameters whose premises the model meets.
kappa_out and r_out,h do not enter the bounds (only the full-stop region does): their smallest
admissible values equal kappa_in and r_in,h; the paper's ratio 3 is reported alongside.
"""

from __future__ import annotations

from typing import Any

from analysis.reach import bounds
from analysis.reach.cases import Path2, Scenario, make_config
from analysis.reach.model import SystemModel, iso_transient_speed


def _smallest(ok: Any, lo: float, hi: float, iters: int = 30) -> float | None:
    """Smallest x in [lo, hi] with ok(x) (ok monotone: false below, true above)."""
    if not ok(hi):
        return None
    if ok(lo):
        return lo
    for _ in range(iters):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if ok(mid) else (mid, hi)
    return hi


def synthesise(name: str, law_cfg: dict[str, Any], v: float, L: float, model: SystemModel
               ) -> dict[str, Any]:
    """Smallest safe parameters for one setting (speed v [m/s] on a straight path of |x_d'| = L)."""
    sc = Scenario(name, Path2("straight", length=L), 0.0, ((0, 1), (0, 1)))
    omega = v / L
    v_iso = iso_transient_speed(model.robot_mass)

    def cfg_with(**kw: Any) -> Any:
        import phaseguard as pg
        c = make_config("fused_max", "default", omega)
        d = c.to_dict()
        d.update(law_cfg)
        d.update(kw)
        return pg.Config.from_dict(d)

    def margin(law: str, **kw: Any) -> float:
        r = bounds.headon_moving_bound(law, cfg_with(**kw), sc, model)
        return -1.0 if r["margin"] is None else r["margin"]

    def vcontact(law: str, **kw: Any) -> float:
        r = bounds.headon_moving_bound(law, cfg_with(**kw), sc, model)
        return r["v_contact_max"] if r["v_contact_max"] is not None else v

    out: dict[str, Any] = {"setting": name, "v": v, "path_dpos": L, "v_iso_hand": v_iso,
                           "robot_mass": model.robot_mass}
    base = cfg_with()
    for tier, test in (("tier1", lambda law, **kw: margin(law, **kw) >= 0.0),
                       ("tier2", lambda law, **kw: vcontact(law, **kw) <= v_iso)):
        if tier == "tier2" and v <= v_iso:
            out[tier] = {"note": f"holds for any parameters: v = {v:.3f} m/s <= v_iso = "
                                 f"{v_iso:.3f} m/s"}
            continue
        k_in = _smallest(lambda k, t=test: t("orb_nominal", kappa_in=k, kappa_out=3 * k), 1e-3,
                         50.0)
        r_in = _smallest(lambda r, t=test: t("window", r_in_h=r, r_out_h=3 * r), 1e-3, 5.0)
        delta = _smallest(lambda d, t=test: t("window", window_delta=d), 1e-3, 1.0)
        out[tier] = {"kappa_in": k_in, "kappa_out_min": k_in,
                     "kappa_out_paper_ratio": None if k_in is None else 3 * k_in,
                     "r_in_h": r_in, "r_out_h_min": r_in,
                     "window_delta": delta,
                     "window_delta_note": f"with r_in_h = {base.r_in_h}, alpha as given"}
    # any path: sample 0 alone (alpha_0 / d_0) must trigger by the required distance
    br = bounds.braking(base, sc, model)
    T_L = model.worst_age + base.dt
    need = model.human_speed * (T_L + br["T_b"]) + br["s_b"]
    n = int(base.window_n)
    a = list(base.alpha[: n + 1])
    out["tier1"]["r_in_h_any_path"] = (need + v * model.robot_lag + model.sensing_error) \
        * sum(a) / a[0] if a[0] > 0 else None
    out["required_trigger_distance"] = need
    c = bounds.ssm_conditions(base, sc, model)

    def ssm_halts(tr: float) -> bool:
        cfg = cfg_with(law="ssm", ssm_reaction_time=tr, ssm_human_speed=model.human_speed)
        return bool(bounds.any_geometry_bound("ssm", cfg, sc, model)["halts"])

    out["ssm"] = {"ssm_reaction_time_min": c["T_r_needed"], "ssm_deceleration_max":
                  c["a_available"], "ssm_human_speed_min": model.human_speed,
                  "sensor_uncertainty_plus_intrusion_min": model.sensing_error,
                  # the proved any-geometry bound (bounds.any_geometry_bound): at rest before
                  # contact from any direction, with v_h,cfg = the model's human speed
                  "ssm_reaction_time_any_geometry": _smallest(ssm_halts, 1e-3, 5.0)}
    return out


def paper_settings(model: SystemModel) -> list[dict[str, Any]]:
    """Exp. I (straight 1 m at 0.3 m/s) and Exp. II/III (cosine path, peak 0.7 pi 0.1 m/s, taken
    as a straight line of |x_d'| = 0.7 pi at its fastest point: an approximation)."""
    import math

    from analysis.reach.cases import PARAM_SETS
    return [synthesise("Exp. I (straight, 0.3 m/s)", {}, 0.3, 1.0, model),
            synthesise("Exp. II-A/III (cosine, peak speed)", PARAM_SETS["II-A"],
                       0.7 * math.pi * 0.1, 0.7 * math.pi, model)]
