"""Checks that WP does NOT prove a real-number proof of proofs/real/ once it is broken on purpose,
and records the outcome in the result file of make proofs-wp-real-blends / -skips / -scan /
-rounding.

A contradiction among the trusted axioms (PgCos, PgQuot) would make everything provable, the broken
copies included; so would a statement that holds whatever the law or the test. Each case replaces a
piece of the file (the blend rising as 1 - cos becomes 1 + cos, falling; the ramp's argument loses
its offset; the orb's first skip test loses the factor 2 of |p| (|p| - m) >= (n2 - m^2) / 2;
maybe_closer forgets the margin; ssm_reach aims below the speed it must allow; in the rounded model
a slack factor taken as 1 (maybe_closer's, orb_reach's, the window box's), the orb tests' factor 2
or sqrt(3) weakened, the rounded distance not keeping the order of its exact value, far2's margin
not the largest, far2 squared below PG_TINY, the weights' floor as any positive weight, psi's
rounded sum without the growth of its error, ssm_reach's speed without its allowance E, a keypoint a
little inside ssm_reach, the SSM gamma's or root's rounding not monotone; in the scan's bookkeeping
pair_detail's test at reach alone, the at-rest reach for a negative best, far2 without the margin,
an evaluated pair not entering the best, a robot point's scan restarting from the initial extreme,
the window's box without its last sample, the seed's psi taken for another keypoint, the distance
test at the orb's threshold, reach without the zone's radius, a point's gamma_ssm without the shared
constants' limit) and runs WP on the copy (on the falsified lemma function alone where it is one),
without the cache: the goals of the lemma or function the change falsifies first must not all be
proved (WP assumes every earlier lemma and every callee's contract, proved or not, so a later goal
may still be proved from the broken one). The result file's "ok" becomes false otherwise.

Usage: check_broken.py --frama-c frama-c --source proofs/real/pg_real_blends.c --out build/frama
                       --result proofs/results/wp_real_blends.json --wp-opts '...'
       (--wp-opts without cache options: every copy runs with -wp-cache none)
"""

from __future__ import annotations

import argparse
import json
import re
import shlex
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "wp"))
from run_wp import parse_goals  # noqa: E402  (the WP log's goals, as make proofs-wp reads them)

# per source: (name, text replaced, replacement, the goals (name prefix after "typed_real_") of
# which at least one must then stay unproved)
CASES = {
    "pg_real_blends.c": [
        ("blend falling (1 + cos)", "0.5 * (1.0 - cos_pi_t(t))", "0.5 * (1.0 + cos_pi_t(t))",
         "lemma_raw_mono"),
        ("ramp argument without its offset", "r_cos_blend(r_quot(x - lo, hi - lo))",
         "r_cos_blend(r_quot(x, hi - lo))", "lemma_ramp_is_blend"),
    ],
    "pg_real_skips.c": [
        ("orb sum test without the factor 2",
         "requires (2.0 + 4.0 * 1.0e-6) * dot <= best * (n2 - m * m);",
         "requires (1.0 + 4.0 * 1.0e-6) * dot <= best * (n2 - m * m);", "orb_sum_bound_"),
        ("maybe_closer without the margin",
         "(t + m >= 1.0e-150 && n2 > ((t + m) * (1.0 + 1.0e-6)) * ((t + m) * (1.0 + 1.0e-6)))",
         "(t >= 1.0e-150 && n2 > (t * (1.0 + 1.0e-6)) * (t * (1.0 + 1.0e-6)))",
         "maybe_closer_sound_"),
        ("ssm_reach below the needed speed",
         "requires v == speed * (1.0 - best) * (1.0 + 1.0e-6) + e;",
         "requires v == speed * (1.0 - best) * (1.0 - 1.0e-1) + e;", "ssm_reach_sound_"),
    ],
    "pg_real_scan.c": [
        ("pair_detail's test at reach alone (not max(reach, orb_reach))",
         "(m_maybe_closer(r, k, mm, m_max(th.reach, th.orb_reach)) != 0)",
         "(m_maybe_closer(r, k, mm, th.reach) != 0)", "m_pair_detail_"),
        ("point_reach's at-rest reach 0 for a negative best",
         "    if ((rest != 0) && (best >= 0.0)) {", "    if (rest != 0) {", "m_point_reach_"),
        ("far2 without the largest margin", "base = m_max(t.reach, t.orb_reach) + mm;",
         "base = m_max(t.reach, t.orb_reach);", "m_point_reach_"),
        ("an evaluated pair entering only above best + 1", "if (u > b.ratio) {",
         "if (u > b.ratio + 1.0) {", "m_pair_orb_"),
        ("each robot point's scan restarting from the initial extreme",
         "ex = m_scan_point(n_robot, r, n, mm, any_fast, ex);",
         "ex = m_scan_point(n_robot, r, n, mm, any_fast, -2.0 * 1.0e9);", "scan_orb_all_"),
        ("scan_window's box without the last sample", "for (i = 1; i < ns; ++i) {",
         "for (i = 1; i < ns - 1; ++i) {", "m_scan_window_"),
        ("the seed's psi taken for the keypoint after the seed", "if (h != seed) {",
         "if (h != seed + 1) {", "m_scan_window_"),
        ("the distance test at the orb's threshold orb_reach, not the distance's reach",
         "(m_maybe_closer(r, k, mm, th.reach) != 0)) {\n"
         "        const double d = m_pair_distance(r, k);\n        if (d < s.min_distance) {",
         "(m_maybe_closer(r, k, mm, th.orb_reach) != 0)) {\n"
         "        const double d = m_pair_distance(r, k);\n        if (d < s.min_distance) {",
         "m_pair_detail_dist_"),
        ("point_reach without the zone's radius while no pair is inside",
         "    if (in_zone == 0) {\n        t.reach = m_max(t.reach, radius);",
         "    if (in_zone == 2) {\n        t.reach = m_max(t.reach, radius);",
         "m_point_reach_dist_"),
        ("a point's gamma_ssm from its own-constant keypoints alone",
         "        if (ps.common != 0) {\n"
         "            limit = m_min(m_ssm_limit(ps.d_common, CV), limit);",
         "        if (ps.common == 2) {\n"
         "            limit = m_min(m_ssm_limit(ps.d_common, CV), limit);",
         "m_scan_point_ssm_"),
    ],
    "pg_real_rounding.c": [
        ("the slack's factor rounded away (1.0 + PG_SLACK as 1.0)",
         "logic real r_c = 1.0000009999999999177333620536956004798412322998046875;",
         "logic real r_c = 1.0;", "root_beyond_"),
        ("maybe_closer's distance without rounding's monotonicity",
         "requires d_mono: S - m >= t ==> D >= t;",
         "requires d_mono: S - m >= t ==> D >= t - 1.0e-300;", "maybe_closer_rounded_"),
        ("far2 squared below PG_TINY (point_reach without its guard: a subnormal square)",
         "requires tiny: (B > 0.0 && B < 1.0e-150) ==> W2 == 1.0e9;",
         "requires tiny: (B > 0.0 && B < 1.0e-150) ==> "
         "W2 >= (B * c) * (B * c) * (1.0 - r_u) - 1.0e-323;",
         "far_rounded_"),
        ("the weights' floor as any positive weight (pg_check_window before PG_ALPHA_MIN)",
         "\\exists integer j; 0 <= j < n && alpha[j] >= 0.99e-6;",
         "\\exists integer j; 0 <= j < n && alpha[j] > 0.0;",
         "alpha_sum_floor_"),
        ("far2 with the pair's margin above the largest",
         "requires ranges: 0.0 <= m <= mm <= 1.0e3",
         "requires ranges: 0.0 <= mm <= m <= 1.0e3", "far_rounded_"),
        ("orb_reach's slack rounded away (1.0 + 2 PG_SLACK as 1.0)",
         "logic real r_c2 = 1.0000020000000000575113290324225090444087982177734375;",
         "logic real r_c2 = 1.0;", "reach_lower_"),
        ("the orb's first test without the factor 2",
         "logic real r_c4 = 2.000004000000000115022658064845018088817596435546875;",
         "logic real r_c4 = 1.000004000000000115022658064845018088817596435546875;",
         "sum_ratio_le_"),
        ("the orb's second test with sqrt(3) rounded down to 1.73205",
         "logic real r_k = 1.7320526000000000532708099854062311351299285888671875;",
         "logic real r_k = 1.73205;", "box_lo_upper_"),
        ("the window's box test without its slack (1 - 3 PG_SLACK as 1.0)",
         "logic real r_c3 = 0.999997000000000024755308913881890475749969482421875;",
         "logic real r_c3 = 1.0;", "root_beyond_box_"),
        ("ssm_reach's speed without its rounding allowance E = 1e-9 (a b + a + 701)",
         "r_rnd(v, p2 + e)", "r_rnd(v, p2 + 0.0 * e)", "ssm_speed_rounded_"),
        ("a shared-SSM keypoint a little inside ssm_reach (d >= 0.999 R)",
         "requires beyond: d >= R;", "requires beyond: d >= 0.999 * R;", "ssm_reach_rounded_"),
        ("the SSM gamma's last rounding not monotone",
         "requires g_mono: 1.0 - q <= best ==> g1 <= best;",
         "requires g_mono: 1.0 - q <= best ==> g1 <= best + 1.0e-300;", "ssm_gamma_rounded_"),
        ("pg_ssm_speed_limit's rounded root not monotone",
         "requires rt_mono: x1 <= x2 ==> rt1 <= rt2;",
         "requires rt_mono: x2 <= x1 ==> rt1 <= rt2;", "ssm_limit_monotone_rounded_"),
        ("psi's rounded sum without the growth of its error",
         "    ensures pn <= ((a + al) / q) * (1.0 + 2.0 * r_u * (i + 2)) + 2.0 * (i + 1) * r_eta;",
         "    ensures pn <= ((a + al) / q) * (1.0 + 2.0 * r_u * (i + 1)) + 2.0 * (i + 1) * r_eta;",
         "sum_step_"),
    ],
}
PROVED_RE = re.compile(r"Proved goals:\s+(\d+)\s*/\s*(\d+)")


def run_case(frama_c: str, source: Path, out: Path, wp_opts: list[str], case: tuple) -> dict:
    name, old, new, prefix = case
    what = prefix.rstrip("_").removeprefix("lemma_")
    text = source.read_text()
    if old not in text:
        return {"name": f"broken: {name}", "ok": False, "falsified": what,
                "error": f"the text to break ({old!r}) is not in {source}"}
    broken = out / f"broken-{what}.c"
    broken.write_text(text.replace(old, new))
    # the copy lives in out: its includes (pg_real_common.h) are found beside the source
    cmd = [frama_c, str(broken), f"-cpp-extra-args=-I{source.parent}", "-wp-model", "Typed+real",
           *wp_opts, "-wp-cache", "none"]
    if not prefix.startswith("lemma_"):
        # a lemma function: its own goals are the ones to check (its callees' contracts are
        # assumed either way), which keeps each copy's run to seconds
        cmd += ["-wp-fct", what]
    log = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True).stdout
    m = PROVED_RE.search(log)
    goals = {g: v["status"] for g, v in parse_goals(log).items()
             if g.startswith(f"typed_real_{prefix}")}
    all_proved = bool(goals) and all(st == "Valid" for st in goals.values())
    return {"name": f"broken: {name}", "falsified": what, "goals_of_it": len(goals),
            "proved_anyway": all_proved,
            "goals_proved": int(m.group(1)) if m else -1,
            "goals_total": int(m.group(2)) if m else -1,
            "ok": m is not None and bool(goals) and not all_proved,
            "expect": "some goal of it not proved"}


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--frama-c", default="frama-c")
    ap.add_argument("--source", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--result", required=True)
    ap.add_argument("--wp-opts", required=True)
    args = ap.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    opts = shlex.split(args.wp_opts)  # without cache options: a broken copy is never cached
    source = Path(args.source)
    checks = [run_case(args.frama_c, source, out, opts, c) for c in CASES[source.name]]
    result_path = Path(args.result)
    result = json.loads(result_path.read_text())
    result["items"] = [i for i in result["items"] if not i["name"].startswith("broken: ")] + checks
    result["broken_checks"] = len(checks)
    result["ok"] = bool(result["ok"]) and all(c["ok"] for c in checks)
    result_path.write_text(json.dumps(result, indent=2) + "\n")
    for c in checks:
        verdict = "all proved" if c.get("proved_anyway") else "not all proved"
        print(f"  {'ok  ' if c['ok'] else 'FAIL'} {c['name']}: {c['falsified']} {verdict} "
              f"(expected: not all proved); {c.get('goals_proved', '?')} / "
              f"{c.get('goals_total', '?')} goals run")
    return 0 if result["ok"] else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
