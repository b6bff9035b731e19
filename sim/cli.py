"""Command line: ``python -m sim COMMAND`` (experiments, campaign, hypothesis, replay, bench,
make-example, scene-xml)."""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path


def _out_dir() -> Path:
    return Path(os.environ.get("OUT", "out")) / "sim"


def cmd_experiments(a: argparse.Namespace) -> int:
    from sim import experiments
    out = Path(a.out) if a.out else _out_dir() / "experiments"
    t = time.time()
    experiments.run_all(out, plots=not a.no_plots)
    print((out / "outcomes.md").read_text())
    print(f"experiments: {time.time() - t:.1f} s, figures and tables in {out}")
    return 0


def cmd_campaign(a: argparse.Namespace) -> int:
    from sim import campaign
    out = Path(a.out) if a.out else _out_dir() / f"campaign-seed{a.seed}-n{a.cases}.jsonl"
    lo, hi = (float(v) for v in a.duration.split(","))
    laws = a.laws.split(",") if a.laws else None
    corpus_dir = None if a.no_corpus else Path(a.corpus) if a.corpus else None
    kw = {} if corpus_dir is None and not a.no_corpus else {"corpus_dir": corpus_dir}
    summ = campaign.run(out, a.seed, a.cases, laws, a.backend, a.jobs, a.scheduler,
                        duration=(lo, hi), progress=not a.no_progress, **kw)
    print(campaign.table(summ))
    print(f"campaign: {a.cases} cases x {len(summ['laws'])} laws, {summ['wall_time']:.1f} s wall "
          f"({a.backend}, {a.jobs} jobs); results {out}; corpus files written: "
          f"{len(summ['corpus_written'])}")
    return 0


def cmd_hypothesis(a: argparse.Namespace) -> int:
    from sim import hypothesis_fuzz
    laws = a.laws.split(",")
    for law in laws:
        r = hypothesis_fuzz.search(law, a.examples, a.seed, corpus_dir=None if a.no_corpus
                                   else Path(a.corpus) if a.corpus else
                                   hypothesis_fuzz.corpus.DEFAULT_DIR)
        print(json.dumps(r))
    return 0


def cmd_replay(a: argparse.Namespace) -> int:
    from sim import corpus
    files = [Path(f) for f in a.files] or corpus.files()
    bad = 0
    close = 0
    strict = 0
    stamped = 0
    mark = {"exact": "ok  ", "close": "ok~ ", "differs": "DIFF"}
    for f in files:
        want, got, here = corpus.rerun(f)
        m = corpus.match(want, got, here)
        bad += m == "differs"
        close += m == "close"
        strict += here
        if a.stamp and m == "exact" and not here:
            corpus.stamp(f)
            stamped += 1
        print(f"{mark[m]} {f.name}: violations {got['violations']} "
              f"(recorded {want['violations']}), worst {got['worst_onset_speed']:.6f} m/s "
              f"(recorded {want['worst_onset_speed']:.6f})"
              f"{'' if here else ', recorded on another fingerprint'}")
    print(f"{len(files) - bad} passed, {bad} failed; {strict} recorded with this machine's "
          f"fingerprint (must replay bit for bit), {close} passed within "
          f"{corpus.PORTABLE_REL:g} relative (ok~: counts equal, recorded on another CPU or "
          f"without a fingerprint){f'; {stamped} stamped with this one' if a.stamp else ''}")
    return 1 if bad else 0


def cmd_bench(a: argparse.Namespace) -> int:
    from sim import bench
    print(json.dumps(bench.run(a.seconds, a.repeat), indent=1))
    return 0


def cmd_make_example(a: argparse.Namespace) -> int:
    from sim import keypoint_files
    print(keypoint_files.make_example(a.path))
    return 0


def cmd_scene_xml(a: argparse.Namespace) -> int:
    from sim import scene
    print(scene.scene_xml(scene.robot_from_env(), a.persons, 0.05))
    return 0


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m sim", description=__doc__)
    p.add_argument("--robot", metavar="ASSETS:CHAIN:MESHDIR",
                   help="another robot MJCF (its assets and worldbody chain includes and mesh "
                        "folder) instead of the gymnasium-robotics Panda")
    sub = p.add_subparsers(dest="cmd", required=True)
    e = sub.add_parser("experiments", help="the paper's experiments in physics, figures, table")
    e.add_argument("--out")
    e.add_argument("--no-plots", action="store_true")
    e.set_defaults(fn=cmd_experiments)
    c = sub.add_parser("campaign", help="seeded random fuzz campaign over the laws")
    c.add_argument("--seed", type=int, default=0)
    c.add_argument("--cases", type=int, default=100)
    c.add_argument("--jobs", type=int, default=max(1, (os.cpu_count() or 1)))
    c.add_argument("--backend", choices=["local", "dask"], default="local")
    c.add_argument("--scheduler", help="address of a running Dask scheduler")
    c.add_argument("--laws", help="comma-separated subset of the laws")
    c.add_argument("--duration", default="2,4", help="simulated seconds per case: LO,HI")
    c.add_argument("--out", help="JSON Lines file (resumed if it exists)")
    c.add_argument("--corpus", help="where failing cases go (default sim/corpus)")
    c.add_argument("--no-corpus", action="store_true")
    c.add_argument("--no-progress", action="store_true")
    c.set_defaults(fn=cmd_campaign)
    h = sub.add_parser("hypothesis", help="hypothesis-driven search for violations")
    h.add_argument("--laws", default="fused_ssm")
    h.add_argument("--examples", type=int, default=30)
    h.add_argument("--seed", type=int, default=0)
    h.add_argument("--corpus")
    h.add_argument("--no-corpus", action="store_true")
    h.set_defaults(fn=cmd_hypothesis)
    r = sub.add_parser("replay", help="replay corpus files (default: all of sim/corpus)")
    r.add_argument("files", nargs="*")
    r.add_argument("--stamp", action="store_true",
                   help="record this machine's fingerprint in every file that replayed bit for "
                        "bit here and had none (from then on it must replay exactly here)")
    r.set_defaults(fn=cmd_replay)
    b = sub.add_parser("bench", help="simulated seconds per wall second vs bare mj_step")
    b.add_argument("--seconds", type=float, default=10.0)
    b.add_argument("--repeat", type=int, default=3)
    b.set_defaults(fn=cmd_bench)
    m = sub.add_parser("make-example", help="write the example BODY-25 keypoint file")
    m.add_argument("path", nargs="?")
    m.set_defaults(fn=cmd_make_example)
    s = sub.add_parser("scene-xml", help="print the scene MJCF")
    s.add_argument("--persons", type=int, default=1)
    s.set_defaults(fn=cmd_scene_xml)
    a = p.parse_args(argv)
    if a.robot:
        os.environ["PHASEGUARD_SIM_ROBOT"] = a.robot  # read by sim.scene, inherited by workers
    return a.fn(a)


if __name__ == "__main__":
    sys.exit(main())
