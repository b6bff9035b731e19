"""`make reach`: worst-case search per law, parameter set, scenario and objective; proved bounds
and the check that no search result beats them; parameter synthesis; table, JSON and plots.

    python -m analysis.reach.run [--full] [--out DIR] [--jobs N] [--seed S] [--only LAW/PSET]

Progress on stderr, summary on stdout, JSON in DIR/reach.json, PNGs in DIR.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np
import phaseguard as pg

from analysis.reach import bounds, cases, plots, search, synthesis
from analysis.reach.model import SystemModel

# the default run: the problems that decide each question
QUICK = [("straight", "static"), ("straight", "moving"), ("tangential", "contact"),
         ("cosine", "contact")]
FULL = [(s, o) for s in cases.SCENARIOS for o in search.OBJECTIVES]


def _solve(job: tuple[str, str, str, str, SystemModel, search.Settings, int]) -> dict[str, Any]:
    law, pset, scen, obj, model, settings, seed = job
    return search.Problem(law, pset, scen, obj, model, settings).run(seed)


def bound_for(r: dict[str, Any], model: SystemModel) -> tuple[float | None, str]:
    """The proved bound that the search result r is checked against."""
    sc = cases.SCENARIOS[r["scenario"]]
    cfg = cases.make_config(r["law"], r["pset"], sc.omega())
    if r["objective"] == "contact":
        b = bounds.contact_bound(r["law"], cfg, sc, model)
        return b["v_contact_max"], b["kind"]
    if r["objective"] == "static" and sc.path.kind == "straight":
        b = bounds.static_bound(r["law"], cfg, sc, model)
        return b["d_rest_min"], b["why"]
    if r["objective"] == "moving":
        b = bounds.any_geometry_bound(r["law"], cfg, sc, model)
        if b["halts"]:
            return 0.0, b["kind"] + " (no contact: d_rest >= 0)"
    return None, "no closed form"


def geometry(r: dict[str, Any]) -> str:
    """Where the worst case came from: the scenario and the approach of its human motion."""
    tag = r.get("best_tag", "")
    if r["objective"] == "static":
        return f"{r['scenario']}: human standing on the path (head-on)"
    th = None
    if "theta=" in tag:
        th = float(tag.split("theta=")[1].split()[0])
    else:  # an ipopt point from a random start: the angle of the human's last velocity
        acc = np.array(r["best"]["acc"])
        vel = acc.sum(axis=0)
        if np.linalg.norm(vel) > 1e-9:
            th = float(np.degrees(np.arctan2(abs(vel[1]), -vel[0])))
    what = "unknown" if th is None else ("head-on" if th < 20 else "oblique from ahead"
                                         if th < 70 else "side entry" if th <= 100 else
                                         "side entry from behind")
    verb = "touches the robot" if r["objective"] == "contact" else "walks in and stops"
    out = f"{r['scenario']}: {verb}, {what}" + ("" if th is None else f" (theta {th:.0f} deg)")
    where = contact_point(r)
    if where:
        out += (f" at t = {where['t']:.3f} s, phi = {where['phi']:.3f} (nominal speed there "
                f"{where['nominal_speed']:.4f} m/s)")
    return out


def contact_point(r: dict[str, Any]) -> dict[str, float] | None:
    """Where along the path the worst contact happened: time, phase and the path's nominal
    speed omega |x_d'(phi)| there (None: no contact)."""
    b = r["best"]
    if r["objective"] != "contact" or not b.get("contact") or b.get("phi_contact") is None:
        return None
    sc = cases.SCENARIOS[r["scenario"]]
    dx, dy = sc.path.dpos(b["phi_contact"])
    return {"t": b["t_contact"], "phi": b["phi_contact"],
            "nominal_speed": float(sc.omega() * np.hypot(float(dx), float(dy)))}


def check(r: dict[str, Any], model: SystemModel) -> dict[str, Any]:
    bound, kind = bound_for(r, model)
    if r["objective"] == "contact":
        found = r["best"]["speed_at_contact"]
        ok = bound is None or found <= bound + 1e-9
        unit = "robot speed at contact [m/s]"
    else:
        found = r["value"]
        ok = bound is None or found >= bound - 1e-9
        unit = "separation at rest [m]"
    return {"bound": bound, "bound_kind": kind, "found": found, "bound_ok": bool(ok),
            "unit": unit}


def speed_sweep(model: SystemModel) -> list[dict[str, Any]]:
    sc0 = cases.SCENARIOS["straight"]
    speeds = np.linspace(0.05, 1.0, 20)
    rows = []
    for law, pset in cases.CASES:
        if law in ("ssm", "orb_shaped"):
            continue
        d_rest, margin = [], []
        for v in speeds:
            cfg = cases.make_config(law, pset, v / sc0.path.length)
            sc = cases.Scenario("sweep", sc0.path, sc0.phi0, sc0.box)
            sc = _with_speed(sc, v)
            b = bounds.static_bound(law, cfg, sc, model)
            h = bounds.headon_moving_bound(law, cfg, sc, model)
            d_rest.append(np.nan if b["d_rest_min"] is None else b["d_rest_min"])
            margin.append(np.nan if h["margin"] is None else h["margin"])
        rows.append({"label": f"{law}/{pset}", "speeds": speeds.tolist(), "d_rest_min": d_rest,
                     "margin": margin})
    return rows


# the parameters each law's stand-off depends on, swept with the paper's outer/inner ratio of 3
PARAMETER_SWEEPS = (
    ("orb_nominal", "I", "kappa_in", np.linspace(0.1, 1.5, 15),
     lambda k: {"kappa_in": k, "kappa_out": 3.0 * k}),
    ("window", "II-A", "r_in_h", np.linspace(0.02, 0.6, 15),
     lambda r: {"r_in_h": r, "r_out_h": 3.0 * r}),
    ("window", "II-A", "window_delta", np.linspace(0.01, 0.3, 15),
     lambda d: {"window_delta": d}),
)


def parameter_sweep(model: SystemModel) -> list[dict[str, Any]]:
    """Proved rest separation (static head-on human, straight path at Exp. I speed) against each
    law's main parameter: the curve the synthesis reads its smallest safe value from."""
    sc0 = cases.SCENARIOS["straight"]
    omega = cases.STRAIGHT_SPEED / sc0.path.length
    rows = []
    for law, pset, name, values, change in PARAMETER_SWEEPS:
        d_rest = []
        for value in values:
            cfg = pg.Config.from_dict({**cases.config_dict(law, pset, omega),
                                       **change(float(value))}).check()
            b = bounds.static_bound(law, cfg, sc0, model)
            d_rest.append(np.nan if b["d_rest_min"] is None else b["d_rest_min"])
        rows.append({"label": f"{law}/{pset}", "parameter": name, "values": values.tolist(),
                     "d_rest_min": d_rest})
    return rows


def _with_speed(sc: cases.Scenario, v: float) -> cases.Scenario:
    class _S(cases.Scenario):
        def omega(self) -> float:  # noqa: D102
            return v / self.path.length
    return _S(sc.name, sc.path, sc.phi0, sc.box)


SIDE_ENTRY_NOTE = (
    "side entry: the orb, window and fused laws (without the SSM floor) have no bound below "
    "the nominal speed for a human who enters from the side: the orb's ratio v.p/|p|^2 is <= 0 "
    "at right angles and behind, and the window's full stop (sample 0 within "
    "alpha_0 r_in,h / sum alpha) comes later than the sensing latency lets a 2 m/s hand "
    "travel. The witnesses below (found by search, re-simulated) touch at that speed.")


def _fmt(x: float | None, nd: int = 4) -> str:
    return "-" if x is None else f"{x:.{nd}f}"


def print_tables(results: list[dict[str, Any]], synth: list[dict[str, Any]]) -> None:
    """The worst-case table (found vs proved), the side-entry witnesses, the synthesis."""
    print("worst cases: 'found' = found by search (lower bound on the worst case, kernel "
          "re-simulation); 'bound' = proved bound (real-number model, analysis/reach/bounds.py)")
    print(f"{'law/pset':18} {'objective':8} {'found':>8} {'bound':>8} {'holds':5} "
          f"{'ipopt':9} {'source':10} geometry of the worst case / bound kind")
    for r in results:
        conv = "converged" if r["ipopt_converged"] else "no"
        src = "ipopt" if r["source"].startswith("ipopt") else "falsifier"
        print(f"{r['law'] + '/' + r['pset']:18} {r['objective']:8} {r['found']:8.4f} "
              f"{_fmt(r['bound']):>8} {'yes' if r['bound_ok'] else 'NO':5} {conv:9} "
              f"{src:10} {r['geometry']}")
        print(f"{'':72} bound: {r['bound_kind']}")
    print("\nunits: static/moving: separation at rest [m] (0: touched while moving); contact: "
          "robot speed at the first contact [m/s]")
    print("\n" + SIDE_ENTRY_NOTE)
    for r in results:
        if r["objective"] == "contact" and r["law"] not in ("ssm", "fused_ssm"):
            print(f"  {r['law'] + '/' + r['pset']:18} {r['scenario']:10} witness "
                  f"{r['found']:.4f} m/s of nominal {r['speed']:.4f} m/s "
                  f"({100 * r['found'] / r['speed']:.0f} %), {r['geometry']}")
    print("\nparameter synthesis (tier 1: at rest before contact; head-on bound for kappa, "
          "r_in_h, Delta; any-path window bound; SSM: premises and the any-geometry bound)")
    for s in synth:
        t1, ssm = s["tier1"], s["ssm"]
        print(f"  {s['setting']}:")
        print(f"    kappa_in >= {_fmt(t1['kappa_in'], 3)} s (kappa_out >= kappa_in; paper ratio 3: "
              f"{_fmt(t1['kappa_out_paper_ratio'], 3)} s), r_in_h >= {_fmt(t1['r_in_h'], 3)} m "
              f"(any path: {_fmt(t1['r_in_h_any_path'], 3)} m), Delta >= "
              f"{_fmt(t1['window_delta'], 3)}")
        print(f"    SSM: v_h >= {ssm['ssm_human_speed_min']} m/s, a <= "
              f"{ssm['ssm_deceleration_max']:.2f} m/s^2, C + Z_d >= "
              f"{ssm['sensor_uncertainty_plus_intrusion_min']} m, T_r >= "
              f"{ssm['ssm_reaction_time_min']:.4f} s (ISO premises), T_r >= "
              f"{_fmt(ssm['ssm_reaction_time_any_geometry'])} s (proved halt, any geometry)")
        print(f"    tier 2: {s['tier2'].get('note', s['tier2'])}")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--full", action="store_true",
                    help="every scenario x objective, finer falsifier grid, 6 ipopt starts")
    ap.add_argument("--out", default="out/reach")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--only", default="", help="LAW/PSET, e.g. orb_nominal/I")
    args = ap.parse_args(argv)
    from tqdm import tqdm

    t0 = time.perf_counter()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    model = SystemModel()
    settings = search.Settings(starts=4, random_starts=2, full_grid=True, max_iter=300,
                               max_cpu=30.0) if args.full else \
        search.DEFAULT
    todo = [c for c in cases.CASES if not args.only or "/".join(c) == args.only]
    jobs = [(law, pset, s, o, model, settings, args.seed) for law, pset in todo
            for s, o in (FULL if args.full else QUICK)]
    results = []
    with ProcessPoolExecutor(max_workers=max(1, args.jobs)) as ex:
        for r in tqdm(ex.map(_solve, jobs), total=len(jobs), file=sys.stderr, desc="search"):
            r.update(check(r, model))
            r["geometry"] = geometry(r)
            r["contact_point"] = contact_point(r)
            results.append(r)
    stages = {"search": time.perf_counter() - t0}
    t1 = time.perf_counter()
    synth = synthesis.paper_settings(model)
    stages["synthesis"] = time.perf_counter() - t1
    t1 = time.perf_counter()
    sweep = speed_sweep(model)
    psweep = parameter_sweep(model)
    stages["sweeps"] = time.perf_counter() - t1
    t1 = time.perf_counter()
    # plots
    for obj in ("static", "moving", "contact"):
        sel = [r for r in results if r["objective"] == obj]
        if sel:
            plots.worst_cases(sel, out / f"worst_{obj}.png")
    plots.separation_vs_speed(sweep, out / "bound_vs_speed.png")
    plots.separation_vs_parameter(psweep, out / "bound_vs_parameters.png")
    worst = sorted([r for r in results if r["objective"] == "contact"],
                   key=lambda r: -r["found"])[:3]
    for i, r in enumerate(worst):
        pr = search.Problem(r["law"], r["pset"], r["scenario"], r["objective"], model, settings)
        _, traj = pr.resimulate(r["_w"])
        plots.trajectory(traj, f"{r['law']}/{r['pset']} {r['scenario']}: "
                         f"{r['found']:.3f} m/s at contact", out / f"worst_traj_{i}.png")
    for r in results:
        r["w"] = [float(x) for x in r.pop("_w")]
    stages["plots"] = time.perf_counter() - t1
    print_tables(results, synth)
    elapsed = time.perf_counter() - t0
    doc = {"model": model.to_dict(), "settings": settings.__dict__, "seed": args.seed,
           "full": args.full, "results": results, "synthesis": synth, "speed_sweep": sweep,
           "all_bounds_hold": all(r["bound_ok"] for r in results),
           "time_search_s": stages["search"], "time_total_s": elapsed, "time_stages_s": stages,
           "jobs": args.jobs, "load_average": list(os.getloadavg()),
           "search_cpu_s": {k: sum(r[f"time_{k}"] for r in results)
                            for k in ("falsify", "build", "ipopt")},
           "labels": {"found": "found by search (a lower bound on the worst case): the worst "
                               "of the falsifier grid and the ipopt points, re-simulated "
                               "through the kernel; 'source' says which, 'ipopt_converged' "
                               "whether ipopt reached a local optimum of the surrogate",
                      "bound": "closed form, proved in the real-number model under the "
                               "assumptions of analysis/reach/bounds.py"}}
    (out / "reach.json").write_text(json.dumps(doc, indent=1, default=float))
    cpu = doc["search_cpu_s"]
    print("\nrun time [s, wall]: " + ", ".join(f"{k} {v:.1f}" for k, v in stages.items())
          + f", total {elapsed:.1f} (jobs {args.jobs}, load average at the end "
          + " ".join(f"{x:.2f}" for x in os.getloadavg()) + "); search CPU: "
          + ", ".join(f"{k} {v:.1f}" for k, v in cpu.items()))
    print(f"wrote {out / 'reach.json'}")
    return 0 if doc["all_bounds_hold"] else 1


if __name__ == "__main__":
    sys.exit(main())
