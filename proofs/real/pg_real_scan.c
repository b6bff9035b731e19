/* proofs/real/pg_real_scan.c: the scan's bookkeeping on the real-number model, for WP (make
 * proofs-wp-real-scan): the four extremes step_laws aggregates (the orb ratio, the window's psi,
 * the distances with the Reduced Speed Zone, the SSM gamma) are each at least every pair's. Never
 * compiled. It includes pg_real_skips.c, whose lemma functions (proved by make
 * proofs-wp-real-skips) are called here as lemmas; WP proves only the functions of this file
 * (-wp-fct).
 *
 * NOT FLOAT EVIDENCE. The model restates, on exact reals, the kernel's scan (kernel/src/pg_step.c,
 * kernel/src/pg_window.c): maybe_closer, orb_may_exceed, point_reach, pair_orb, pair_detail,
 * pair_distance, scan_point's loop, scan_window, window_all, ssm_reach and step_laws' loops over
 * the robot points, test for test and branch for branch, one part per extreme. The pair
 * quantities are those of pg_real_skips.c (n2 = |p|^2 for p = xh - x, np = |p| <= 1e3, dot = v.p,
 * vv = v.v, the margin m in [0, mm] with mm the largest). What each part leaves free is what its
 * extreme must not depend on: the other extremes' thresholds and changes (renewed with any value
 * whenever point_reach runs), the keypoints' fast flags and any_fast (the SSM part ties a flag to
 * the keypoint's speed: without it the speed is the configured one).
 *
 * Proved here, whatever the pairs the thresholds skipped, and from any extreme the scan started
 * with (which stays a bound):
 *  - scan_orb_all: the extreme orb ratio is at least every pair's r_orb_ratio (pg_orb_ratio on
 *    reals). A pair beyond far2 is beyond orb_reach (far_sound), one maybe_closer skips is at
 *    least max(reach, orb_reach) away (maybe_closer_sound), one at orb_reach or beyond has a
 *    ratio at most the best orb_reach was computed for (orb_reach_sound; at rest every ratio is
 *    0), one orb_may_exceed skips has a ratio at most the best (orb_sum_bound, orb_box_bound); an
 *    evaluated pair enters the best, and a threshold stays valid for a larger best.
 *  - window_psi_all: the extreme psi is at least every (windowed robot point, keypoint)'s psi,
 *    the sum of pg_window_psi's terms in sample order, through window_all below box_min keypoints
 *    and scan_window (the samples' box, the seed, the quota test: window_skip_sound) above.
 *  - scan_dist_all: the minimum distance is at most every pair's clamped surface distance, and
 *    the zone flag is set if some pair is inside the radius (reach stays at least the minimum,
 *    and the radius while no pair is inside).
 *  - scan_ssm_all: the extreme gamma_ssm is at least every pair's gamma from pg_ssm_pair with the
 *    keypoint's speed (the shared constants' limit at d_common, own constants per pair; a keypoint
 *    at ssm_reach or beyond has a gamma at most the best: ssm_reach_sound, ssm_monotone).
 *
 * Trusted here, beyond pg_real_skips.c's axioms: m_sqrt, a function without body whose contract
 * is the real square root (pg_ssm_speed_limit's sqrt on reals).
 *
 * The gap to doubles: each skip test on the kernel's doubles is proved in pg_real_rounding.c
 * (rounding stated as a hypothesis); the composition here is on exact reals, and make
 * kernel-equiv tests the composed result on doubles (every output bit-identical to evaluating
 * every pair). */

#include "pg_real_skips.c"

/* the model's capacities (the kernel's: PG_MAX_ROBOT_POINTS, PG_MAX_KEYPOINTS, PG_MAX_SAMPLES) */
#define NR 16
#define NK 128
#define NS 65

/* per robot point r: velocity, |v|^2, |v|, at-rest flag; per pair (r, k): offset, n2, |p|, v.p;
 * per keypoint: margin and fast flag; the scan's free choices: reach values and OTHER flags */
double V0[NR], V1[NR], V2[NR], VV[NR], SPEED[NR];
double P0[NR][NK], P1[NR][NK], P2[NR][NK], N2[NR][NK], NP[NR][NK], DOT[NR][NK];
double M[NK];
unsigned FAST[NK];
unsigned OTHER[NR][NK];
double REACH[NR][NK + 1];

/* The kernel's constants, as the exact decimals of the source (pg_real_skips.c's convention; a
 * decimal literal in C code would be rounded to a double, even on this model): PG_SLACK,
 * PG_MIN_DISTANCE, PG_TINY, PG_SQRT3_UP, scan_window's 1e-9 and 1e-100, ssm_reach's 1e-9. */
double K_SLACK, K_MIND, K_TINY, K_SQRT3, K_PSI_ON, K_PSI_MIN, K_SSM_E;
/*@ predicate consts_ok = K_SLACK == 1.0e-6 && K_MIND == 1.0e-6 && K_TINY == 1.0e-150 &&
                          K_SQRT3 == 1.7320526 && K_PSI_ON == 1.0e-9 && K_PSI_MIN == 1.0e-100 &&
                          K_SSM_E == 1.0e-9;
 */

/*@ predicate point_ok(integer r) =
      VV[r] == V0[r] * V0[r] + V1[r] * V1[r] + V2[r] * V2[r] &&
      SPEED[r] >= 0.0 && SPEED[r] * SPEED[r] == VV[r];
    predicate pair_ok(integer r, integer k, real mm) =
      r_norm(N2[r][k], NP[r][k]) &&
      N2[r][k] == P0[r][k] * P0[r][k] + P1[r][k] * P1[r][k] + P2[r][k] * P2[r][k] &&
      DOT[r][k] == V0[r] * P0[r][k] + V1[r] * P1[r][k] + V2[r] * P2[r][k] &&
      0.0 <= M[k] <= mm;
    predicate scan_ok(integer n_robot, integer n, real mm) =
      0 <= n_robot <= NR && 0 <= n <= NK &&
      (\forall integer r; 0 <= r < n_robot ==> point_ok(r)) &&
      (\forall integer r, k; 0 <= r < n_robot && 0 <= k < n ==> pair_ok(r, k, mm));
    logic real ratio(integer r, integer k) =
      r_orb_ratio(N2[r][k], NP[r][k], DOT[r][k], M[k], VV[r]);
    predicate at_rest(integer r) = V0[r] == 0.0 && V1[r] == 0.0 && V2[r] == 0.0;
 */

/* the thresholds of one robot point's scan (PgReach) */
typedef struct {
    double orb_reach;
    double orb_for;
    double reach;
    double far2;
} Reach;

/* orb_reach is valid for the best B: beyond it no pair of robot point r beats B. It is 1e9
 * (beyond every pair), 0 at rest with B >= 0 (every ratio 0), or point_reach's quotient for a
 * best F <= B it was computed for. far2 is point_reach's square of max(reach, orb_reach) + mm,
 * or 1e9. */
/*@ predicate reach_valid(integer r, real orb_reach, real orb_for, real best) =
      orb_reach == 1.0e9 ||
      (at_rest(r) && best >= 0.0 && orb_reach == 0.0) ||
      (SPEED[r] >= 1.0e-150 && 1.0e-150 <= orb_for <= best &&
       orb_reach == r_clamp((SPEED[r] * (1.0 + 2.0 * 1.0e-6)) / orb_for, 2.0e-6, 1.0e9));
    predicate far_valid(Reach t, real mm) =
      t.far2 == 1.0e9 ||
      t.far2 == ((r_max(t.reach, t.orb_reach) + mm) * (1.0 + 1.0e-6)) *
                ((r_max(t.reach, t.orb_reach) + mm) * (1.0 + 1.0e-6));
 */

/* ---- the kernel's helpers (pg_math.h, point_at_rest) ---------------------------------------- */

/*@ assigns \nothing;
    ensures \result == (x < 0.0 ? -x : x);
 */
static double m_fabs(double x)
{
    return (x < 0.0) ? -x : x;
}

/*@ assigns \nothing;
    ensures \result == r_max(a, b);
 */
static double m_max(double a, double b)
{
    return (a > b) ? a : b;
}

/*@ assigns \nothing;
    ensures \result == r_min(a, b);
 */
static double m_min(double a, double b)
{
    return (a < b) ? a : b;
}

/*@ assigns \nothing;
    ensures \result == r_clamp(x, lo, hi);
 */
static double m_clamp(double x, double lo, double hi)
{
    double c = hi;
    if (x < lo) {
        c = lo;
    } else if (x <= hi) {
        c = x;
    }
    return c;
}

/* point_at_rest: 1 when every component of v is 0 */
/*@ assigns \nothing;
    ensures rest: \result != 0 <==> at_rest(r);
 */
static int m_point_at_rest(int r)
{
    int rest = 0;
    if ((!(V0[r] > 0.0)) && (!(V0[r] < 0.0)) && (!(V1[r] > 0.0)) && (!(V1[r] < 0.0)) &&
        (!(V2[r] > 0.0)) && (!(V2[r] < 0.0))) {
        rest = 1;
    }
    return rest;
}


/* ---- the per-pair facts ---------------------------------------------------------------------- */

/* at rest (v = 0, so v.p = 0 and |v|^2 = 0) every ratio is 0 */
/*@ requires point_ok(r) && pair_ok(r, k, mm) && at_rest(r);
    assigns \nothing;
    ensures ratio(r, k) <= 0.0;
 */
static void rest_ratio(int r, int k, double mm)
{
    /*@ assert zero: DOT[r][k] == 0.0 && VV[r] == 0.0; */
}

/* a pair at surface distance >= orb_reach, valid for best, has a ratio <= best */
/*@ requires point_ok(r) && pair_ok(r, k, mm);
    requires reach_valid(r, orb_reach, orb_for, best);
    requires NP[r][k] - M[k] >= orb_reach;
    assigns \nothing;
    ensures ratio(r, k) <= best;
 */
static void reach_bound(int r, int k, double mm, double orb_reach, double orb_for, double best)
{
    if (orb_reach == 1.0e9) {
        /*@ assert beyond_every_pair: \false; */
    } else if (orb_reach == 0.0) {
        /* the quotient is at least 2e-6: so the point is at rest */
        rest_ratio(r, k, mm);
    } else {
        orb_reach_sound(V0[r], V1[r], V2[r], P0[r][k], P1[r][k], P2[r][k], N2[r][k], NP[r][k],
                        DOT[r][k], VV[r], SPEED[r], M[k], orb_for, orb_reach);
    }
}

/* a pair beyond far2 is beyond orb_reach (far_sound; far2 = 1e9 is beyond every pair) */
/*@ requires point_ok(r) && pair_ok(r, k, mm);
    requires reach_valid(r, th.orb_reach, th.orb_for, best) && far_valid(th, mm);
    requires N2[r][k] > th.far2;
    assigns \nothing;
    ensures ratio(r, k) <= best;
 */
static void far_skip(int r, int k, double mm, Reach th, double best)
{
    if (th.far2 == 1.0e9) {
        /*@ assert beyond_every_pair: \false; */
    } else {
        far_sound(N2[r][k], NP[r][k], M[k], mm, m_max(th.reach, th.orb_reach));
        reach_bound(r, k, mm, th.orb_reach, th.orb_for, best);
    }
}

/* a larger best keeps a threshold valid */
/*@ requires reach_valid(r, orb_reach, orb_for, best) && best <= best2;
    assigns \nothing;
    ensures reach_valid(r, orb_reach, orb_for, best2);
 */
static void reach_valid_mono(int r, double orb_reach, double orb_for, double best, double best2) {}

/* ---- the restated tests ---------------------------------------------------------------------- */

/* maybe_closer: 0 when the surface distance is certainly >= t */
/*@ requires consts: consts_ok;
    requires pair_ok(r, k, mm);
    assigns \nothing;
    ensures skip: \result == 0 ==> NP[r][k] - M[k] >= t;
 */
static int m_maybe_closer(int r, int k, double mm, double t)
{
    const double n2 = N2[r][k];
    const double margin = M[k];
    const double reach = t + margin;
    const double w = reach * (1.0 + K_SLACK);
    int may = 0;
    if ((reach > 0.0) && ((reach < K_TINY) || (!(n2 > (w * w))))) {
        may = 1;
    } else {
        maybe_closer_sound(n2, NP[r][k], margin, t);
    }
    return may;
}

/* orb_may_exceed: 0 when the pair's ratio is certainly <= best */
/*@ requires consts: consts_ok;
    requires point_ok(r) && pair_ok(r, k, mm);
    assigns \nothing;
    ensures skip: \result == 0 ==> ratio(r, k) <= best;
 */
static int m_orb_may_exceed(int r, int k, double mm, double best)
{
    const double n2 = N2[r][k];
    const double dot = DOT[r][k];
    const double margin = M[k];
    const double margin2 = margin * margin;
    const double c = (margin + (2.0 * K_MIND)) * (1.0 + K_SLACK);
    const double contact2 = c * c;
    int may = 1;
    int trusted = 0;
    if ((!(best > 0.0)) || (best >= K_TINY)) {
        trusted = 1;
    }
    if ((best >= 0.0) && (trusted != 0) && (n2 > contact2)) {
        if (((2.0 + (4.0 * K_SLACK)) * dot) <= (best * (n2 - margin2))) {
            may = 0;
            orb_sum_bound(n2, NP[r][k], dot, margin, best, VV[r]);
        } else {
            const double a = m_max(m_max(m_fabs(P0[r][k]), m_fabs(P1[r][k])), m_fabs(P2[r][k]));
            const double lo = (n2 * (1.0 - K_SLACK)) - (margin * (K_SQRT3 * a));
            if ((lo > 0.0) && (((1.0 + K_SLACK) * dot) <= (best * lo))) {
                may = 0;
                orb_box_bound(P0[r][k], P1[r][k], P2[r][k], n2, NP[r][k], a, dot, margin, best,
                              VV[r]);
            }
        }
    }
    return may;
}

/* point_reach, its orb part: orb_reach renewed for the best, far2 from max(reach, orb_reach) */
/*@ requires consts: consts_ok;
    requires point_ok(r) && (rest != 0 <==> at_rest(r));
    requires reach_valid(r, th.orb_reach, th.orb_for, best);
    assigns \nothing;
    ensures orb: reach_valid(r, \result.orb_reach, \result.orb_for, best);
    ensures far: far_valid(\result, mm);
 */
static Reach m_point_reach(int r, double mm, int rest, double best, double reach, Reach th)
{
    Reach t = th;
    double base;
    double w;
    t.reach = reach;
    if ((rest != 0) && (best >= 0.0)) {
        t.orb_reach = 0.0;
    } else if ((!(best >= K_TINY)) || (!(SPEED[r] >= K_TINY))) {
        t.orb_reach = 1.0e9;
    } else if ((t.orb_for < best) || (t.orb_for > best)) {
        t.orb_reach = m_clamp((SPEED[r] * (1.0 + (2.0 * K_SLACK))) / best, 2.0 * K_MIND, 1.0e9);
        t.orb_for = best;
    } else {
        /* the best is unchanged: so is its reach */
    }
    base = m_max(t.reach, t.orb_reach) + mm;
    w = base * (1.0 + K_SLACK);
    t.far2 = w * w;
    if (base < K_TINY) {
        t.far2 = 1.0e9;
    }
    return t;
}

/* pg_orb_ratio on the pair's quantities (what r_orb_ratio defines) */
/*@ requires consts: consts_ok;
    assigns \nothing;
    ensures \result == ratio(r, k);
 */
static double m_orb_ratio(int r, int k)
{
    const double n2 = N2[r][k];
    const double norm_p = m_clamp(NP[r][k], 0.0, 1.0e3);
    double u = 0.0;
    if ((n2 <= 0.0) || (norm_p < K_MIND)) {
        u = (VV[r] > 0.0) ? 1.0e9 : 0.0;
    } else {
        const double approach = m_clamp(DOT[r][k] / norm_p, -1.0e3, 1.0e3);
        const double d = norm_p - M[k];
        if (approach <= 0.0) {
            u = m_clamp(approach / norm_p, -1.0e10, 0.0);
        } else if (d < K_MIND) {
            u = 1.0e9;
        } else {
            u = (approach / d < 1.0e9) ? approach / d : 1.0e9;
        }
    }
    return u;
}

/* pair_orb: the pair's ratio enters the best unless orb_may_exceed rules it out */
typedef struct {
    double ratio;
    int changed;
} OrbBest;

/*@ requires consts: consts_ok;
    requires point_ok(r) && pair_ok(r, k, mm);
    assigns \nothing;
    ensures grows: best <= \result.ratio;
    ensures pair: ratio(r, k) <= \result.ratio;
    ensures same: \result.changed == 0 ==> \result.ratio == best;
 */
static OrbBest m_pair_orb(int r, int k, double mm, double best)
{
    OrbBest b;
    b.ratio = best;
    b.changed = 0;
    if (m_orb_may_exceed(r, k, mm, b.ratio) != 0) {
        const double u = m_orb_ratio(r, k);
        if (u > b.ratio) {
            b.ratio = u;
            b.changed = 1;
        }
    }
    return b;
}

/* pair_detail, its orb part: the orb test of the pair unless maybe_closer rules the pair out at
 * max(reach, orb_reach); exact: the keypoint's fast flag for a moving point (ssm_exact) */
/*@ requires consts: consts_ok;
    requires point_ok(r) && pair_ok(r, k, mm);
    requires reach_valid(r, th.orb_reach, th.orb_for, best);
    assigns \nothing;
    ensures grows: best <= \result.ratio;
    ensures pair: ratio(r, k) <= \result.ratio;
    ensures same: \result.changed == 0 ==> \result.ratio == best;
 */
static OrbBest m_pair_detail(int r, int k, double mm, int exact, Reach th, double best)
{
    OrbBest ob;
    ob.ratio = best;
    ob.changed = 0;
    if ((exact != 0) || (m_maybe_closer(r, k, mm, m_max(th.reach, th.orb_reach)) != 0)) {
        ob = m_pair_orb(r, k, mm, best);
    } else {
        reach_bound(r, k, mm, th.orb_reach, th.orb_for, best);
    }
    return ob;
}

/* ---- the loops ------------------------------------------------------------------------------ */

/* scan_point, its orb part: robot point r over the keypoints 0 .. n - 1 from the best ex; own:
 * the point moves and some keypoint is fast (pair_detail then evaluates a fast keypoint whatever
 * the thresholds) */
/*@ requires consts: consts_ok;
    requires scan_ok(n_robot, n, mm) && 0 <= r < n_robot;
    assigns \nothing;
    ensures grows: ex <= \result;
    ensures every_pair: \forall integer k; 0 <= k < n ==> ratio(r, k) <= \result;
 */
static double m_scan_point(int n_robot, int r, int n, double mm, unsigned any_fast, double ex)
{
    const int rest = m_point_at_rest(r);
    double best = ex;
    unsigned own = 0u;
    Reach th;
    int h;
    th.orb_reach = 1.0e9;
    th.orb_for = 0.0;
    th.reach = 0.0;
    th.far2 = 0.0;
    if ((SPEED[r] > 0.0) && (any_fast != 0u)) {
        own = 1u;
    }
    th = m_point_reach(r, mm, rest, best, REACH[r][0], th);
    /*@ loop invariant idx: 0 <= h <= n;
        loop invariant grows: ex <= best;
        loop invariant orb: reach_valid(r, th.orb_reach, th.orb_for, best);
        loop invariant far: far_valid(th, mm);
        loop invariant every_pair: \forall integer k; 0 <= k < h ==> ratio(r, k) <= best;
        loop assigns h, best, th;
        loop variant n - h;
     */
    for (h = 0; h < n; ++h) {
        const unsigned fast = (own != 0u) ? FAST[h] : 0u;
        /*@ assert pair: pair_ok(r, h, mm); */
        if ((!(N2[r][h] > th.far2)) || (fast != 0u)) {
            const int exact = ((SPEED[r] > 0.0) && (fast == 1u)) ? 1 : 0;
            const OrbBest ob = m_pair_detail(r, h, mm, exact, th, best);
            const double before = best;
            best = ob.ratio;
            reach_valid_mono(r, th.orb_reach, th.orb_for, before, best);
            if ((ob.changed != 0) || (OTHER[r][h] != 0u)) {
                th = m_point_reach(r, mm, rest, best, REACH[r][h + 1], th);
            }
        } else {
            far_skip(r, h, mm, th, best);
        }
    }
    return best;
}

/* step_laws' loop over the robot points, its orb part: the extreme from -2 PG_ORB_RATIO_MAX (0
 * without keypoints) */
/*@ requires consts: consts_ok;
    requires scan_ok(n_robot, n, mm);
    assigns \nothing;
    ensures every_pair: \forall integer r, k; 0 <= r < n_robot && 0 <= k < n ==>
                        ratio(r, k) <= \result;
 */
static double scan_orb_all(int n_robot, int n, double mm, unsigned any_fast)
{
    double ex = 0.0;
    int r;
    if (n > 0) {
        ex = -2.0 * 1.0e9;
    }
    /*@ loop invariant idx: 0 <= r <= n_robot;
        loop invariant every_pair: \forall integer q, k; 0 <= q < r && 0 <= k < n ==>
                                   ratio(q, k) <= ex;
        loop assigns r, ex;
        loop variant n_robot - r;
     */
    for (r = 0; r < n_robot; ++r) {
        ex = m_scan_point(n_robot, r, n, mm, any_fast, ex);
    }
    return ex;
}

/* ---- the window: scan_window and window_all ----------------------------------------------------
 * Per windowed robot point r: its samples WS[r][i] (i < ns), their distances DS[r][i][h] to
 * keypoint h (DS >= 0, DS^2 = |s_i - xh|^2, at most 1e3: checked positions), the weights A[i] >= 0
 * with exact sum S >= 1e-6 (pg_check_window: some weight >= PG_ALPHA_MIN), and psi(r, h) the sum
 * of pg_window_psi's terms max(A[i] / max(DS - m, 1e-6), 0) in sample order. */
double WS[NR][NS][3];
double XH[NK][3];
double DS[NR][NS][NK];
double A[NS];
unsigned NEAR[NR];

/*@ logic real term(integer r, integer i, integer h) =
      r_max(A[i] / r_max(DS[r][i][h] - M[h], 1.0e-6), 0.0);
    logic real psi_upto(integer r, integer h, integer k) =
      k <= 0 ? 0.0 : psi_upto(r, h, k - 1) + term(r, k - 1, h);
    logic real s_upto(integer k) = k <= 0 ? 0.0 : s_upto(k - 1) + A[k - 1];
    predicate sample_ok(integer r, integer i, integer h) =
      DS[r][i][h] >= 0.0 && DS[r][i][h] <= 1.0e3 &&
      DS[r][i][h] * DS[r][i][h] ==
        (WS[r][i][0] - XH[h][0]) * (WS[r][i][0] - XH[h][0]) +
        (WS[r][i][1] - XH[h][1]) * (WS[r][i][1] - XH[h][1]) +
        (WS[r][i][2] - XH[h][2]) * (WS[r][i][2] - XH[h][2]);
    predicate window_ok(integer nw, integer ns, integer n, real s) =
      0 <= nw <= NR && 1 <= ns <= NS && 0 <= n <= NK &&
      (\forall integer i; 0 <= i < ns ==> A[i] >= 0.0) && s == s_upto(ns) && s >= 1.0e-6 &&
      (\forall integer h; 0 <= h < n ==> M[h] >= 0.0) &&
      (\forall integer r, i, h; 0 <= r < nw && 0 <= i < ns && 0 <= h < n ==> sample_ok(r, i, h));
    // the box [lo, hi] holds every sample of r
    predicate in_box(integer r, integer ns, real lo0, real lo1, real lo2, real hi0, real hi1,
                     real hi2) =
      \forall integer i; 0 <= i < ns ==>
        lo0 <= WS[r][i][0] <= hi0 && lo1 <= WS[r][i][1] <= hi1 && lo2 <= WS[r][i][2] <= hi2;
    logic real gsq(real lo, real hi, real x) = r_gap(lo, hi, x) * r_gap(lo, hi, x);
 */

/* pg_window_psi on the model: the terms added in sample order */
/*@ requires consts: consts_ok;
    requires window_ok(nw, ns, n, s) && 0 <= r < nw && 0 <= h < n;
    assigns \nothing;
    ensures \result == psi_upto(r, h, ns);
 */
static double m_window_psi(int nw, int ns, int n, double s, int r, int h)
{
    double psi = 0.0;
    int i;
    /*@ loop invariant idx: 0 <= i <= ns;
        loop invariant sum: psi == psi_upto(r, h, i);
        loop assigns i, psi;
        loop variant ns - i;
     */
    for (i = 0; i < ns; ++i) {
        psi += m_max(A[i] / m_max(DS[r][i][h] - M[h], K_MIND), 0.0);
    }
    return psi;
}

/* every keypoint's psi is at least S / 1e3 (every term is at least A[i] / 1e3) */
/*@ requires consts: consts_ok;
    requires window_ok(nw, ns, n, s) && 0 <= r < nw && 0 <= h < n;
    assigns \nothing;
    ensures psi_upto(r, h, ns) >= s / 1.0e3;
 */
static void psi_floor(int nw, int ns, int n, double s, int r, int h)
{
    int i;
    /*@ loop invariant idx: 0 <= i <= ns;
        loop invariant low: psi_upto(r, h, i) >= s_upto(i) / 1.0e3;
        loop assigns i;
        loop variant ns - i;
     */
    for (i = 0; i < ns; ++i) {
        /*@ assert ok: sample_ok(r, i, h) && A[i] >= 0.0 && M[h] >= 0.0; */
        quot_den_mono(A[i], m_max(DS[r][i][h] - M[h], K_MIND), 1.0e3);
    }
}

/* a keypoint whose squared gap g2 to the box passes the test for quota has psi <= S / quota:
 * every sample is at least quota away (window_sample_sound), so every term is at most
 * A[i] / quota */
/*@ requires consts: consts_ok;
    requires window_ok(nw, ns, n, s) && 0 <= r < nw && 0 <= h < n;
    requires in_box(r, ns, lo0, lo1, lo2, hi0, hi1, hi2);
    requires g2 == gsq(lo0, hi0, XH[h][0]) + gsq(lo1, hi1, XH[h][1]) + gsq(lo2, hi2, XH[h][2]);
    requires quota > 0.0 && g2 * (1.0 - 3.0 * 1.0e-6) >= (quota + M[h]) * (quota + M[h]);
    assigns \nothing;
    ensures psi_upto(r, h, ns) <= s / quota;
 */
static void box_bound(int nw, int ns, int n, double s, int r, int h, double lo0, double lo1,
                      double lo2, double hi0, double hi1, double hi2, double g2, double quota)
{
    double psi = 0.0;
    double sum = 0.0;
    int i;
    /*@ loop invariant idx: 0 <= i <= ns;
        loop invariant sums: psi == psi_upto(r, h, i) && sum == s_upto(i);
        loop invariant bound: sum >= 0.0 && psi <= sum / quota;
        loop assigns i, psi, sum;
        loop variant ns - i;
     */
    for (i = 0; i < ns; ++i) {
        const double d = m_max(DS[r][i][h] - M[h], K_MIND);
        /*@ assert ok: sample_ok(r, i, h) && A[i] >= 0.0 && M[h] >= 0.0; */
        window_sample_sound(WS[r][i][0], WS[r][i][1], WS[r][i][2], XH[h][0], XH[h][1], XH[h][2],
                            lo0, lo1, lo2, hi0, hi1, hi2, g2, DS[r][i][h], M[h], quota);
        quot_nonneg(A[i], d);
        quot_den_mono(A[i], quota, d);
        quot_add(psi, sum, A[i], quota);
        psi += m_max(A[i] / d, 0.0);
        sum += A[i];
    }
}

/* the box test for quota = S (1 + 2e-6) / best: a keypoint it skips has psi < best */
/*@ requires consts: consts_ok;
    requires window_ok(nw, ns, n, s) && 0 <= r < nw && 0 <= h < n;
    requires in_box(r, ns, lo0, lo1, lo2, hi0, hi1, hi2);
    requires g2 == gsq(lo0, hi0, XH[h][0]) + gsq(lo1, hi1, XH[h][1]) + gsq(lo2, hi2, XH[h][2]);
    requires best > 0.0 && quota == (s * (1.0 + 2.0 * K_SLACK)) / best;
    requires g2 * (1.0 - 3.0 * 1.0e-6) >= (quota + M[h]) * (quota + M[h]);
    assigns \nothing;
    ensures psi_upto(r, h, ns) < best;
 */
static void box_skip(int nw, int ns, int n, double s, int r, int h, double lo0, double lo1,
                     double lo2, double hi0, double hi1, double hi2, double g2, double quota,
                     double best)
{
    quot_scaled(s, best);
    box_bound(nw, ns, n, s, r, h, lo0, lo1, lo2, hi0, hi1, hi2, g2, quota);
    window_skip_sound(s, best, quota, m_window_psi(nw, ns, n, s, r, h));
}

/* scan_window's squared gap of keypoint h to the box [lo, hi] */
/*@ requires \valid_read(lo + (0 .. 2)) && \valid_read(hi + (0 .. 2)) && 0 <= h < NK;
    assigns \nothing;
    ensures \result == gsq(lo[0], hi[0], XH[h][0]) + gsq(lo[1], hi[1], XH[h][1]) +
                       gsq(lo[2], hi[2], XH[h][2]);
 */
static double m_gap2(const double lo[3], const double hi[3], int h)
{
    double g2 = 0.0;
    int j;
    /*@ loop invariant idx: 0 <= j <= 3;
        loop invariant sum: (j == 0 && g2 == 0.0) ||
                            (j == 1 && g2 == gsq(lo[0], hi[0], XH[h][0])) ||
                            (j == 2 && g2 == gsq(lo[0], hi[0], XH[h][0]) +
                                             gsq(lo[1], hi[1], XH[h][1])) ||
                            (j == 3 && g2 == gsq(lo[0], hi[0], XH[h][0]) +
                                             gsq(lo[1], hi[1], XH[h][1]) +
                                             gsq(lo[2], hi[2], XH[h][2]));
        loop assigns j, g2;
        loop variant 3 - j;
     */
    for (j = 0; j < 3; ++j) {
        const double gap = m_max(m_max(lo[j] - XH[h][j], XH[h][j] - hi[j]), 0.0);
        g2 += gap * gap;
    }
    return g2;
}

/* scan_window: the samples' box, the seed (the keypoint nearest to r, for n >= seed_min), and
 * every keypoint tested against the quota of the best psi and against the seed's */
/*@ requires consts: consts_ok;
    requires window_ok(nw, ns, n, s) && 0 <= r < nw;
    requires seeds: seed_min >= 1 && 0 <= near && (near == 0 || near < n);
    assigns \nothing;
    ensures grows: best <= \result;
    ensures every_keypoint: \forall integer k; 0 <= k < n ==> psi_upto(r, k, ns) <= \result;
 */
static double m_scan_window(int nw, int ns, int n, double s, int r, int seed_min, int near,
                            double best)
{
    double e = best;
    double lo[3];
    double hi[3];
    double quota = 0.0;
    double quota_for = -1.0;
    double seed_psi = 0.0;
    double seed_quota = 0.0;
    int seed = NK;
    int h;
    int i;
    int j;
    /*@ loop invariant idx: 0 <= j <= 3;
        loop invariant first: \forall integer j2; 0 <= j2 < j ==>
                              lo[j2] == WS[r][0][j2] && hi[j2] == WS[r][0][j2];
        loop assigns j, lo[0 .. 2], hi[0 .. 2];
        loop variant 3 - j;
     */
    for (j = 0; j < 3; ++j) {
        lo[j] = WS[r][0][j];
        hi[j] = WS[r][0][j];
    }
    /*@ loop invariant idx: 1 <= i <= ns;
        loop invariant box: \forall integer j2, i2; 0 <= j2 < 3 && 0 <= i2 < i ==>
                            lo[j2] <= WS[r][i2][j2] <= hi[j2];
        loop assigns i, j, lo[0 .. 2], hi[0 .. 2];
        loop variant ns - i;
     */
    for (i = 1; i < ns; ++i) {
        /*@ loop invariant idx: 0 <= j <= 3;
            loop invariant box: \forall integer j2, i2; 0 <= j2 < 3 && 0 <= i2 < i ==>
                                lo[j2] <= WS[r][i2][j2] <= hi[j2];
            loop invariant this: \forall integer j2; 0 <= j2 < j ==>
                                 lo[j2] <= WS[r][i][j2] <= hi[j2];
            loop assigns j, lo[0 .. 2], hi[0 .. 2];
            loop variant 3 - j;
         */
        for (j = 0; j < 3; ++j) {
            lo[j] = m_min(lo[j], WS[r][i][j]);
            hi[j] = m_max(hi[j], WS[r][i][j]);
        }
    }
    /*@ assert box: in_box(r, ns, lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]); */
    if (n >= seed_min) {
        seed = near;
        seed_psi = m_window_psi(nw, ns, n, s, r, seed);
        psi_floor(nw, ns, n, s, r, seed);
        seed_quota = (s * (1.0 + (2.0 * K_SLACK))) / m_max(seed_psi, K_PSI_MIN);
    }
    /*@ loop invariant idx: 0 <= h <= n;
        loop invariant grows: best <= e;
        loop invariant quota: quota_for == -1.0 ||
                              (quota_for > 0.0 && quota == (s * (1.0 + 2.0 * K_SLACK)) / quota_for);
        loop invariant seed: seed == NK ||
                             (0 <= seed < n && seed_psi == psi_upto(r, seed, ns) &&
                              seed_psi >= s / 1.0e3 &&
                              seed_quota == (s * (1.0 + 2.0 * K_SLACK)) / seed_psi);
        loop invariant every_keypoint: \forall integer k; 0 <= k < h ==>
                                       (psi_upto(r, k, ns) <= e ||
                                        (seed != NK && psi_upto(r, k, ns) < seed_psi));
        loop assigns h, e, quota, quota_for;
        loop variant n - h;
     */
    for (h = 0; h < n; ++h) {
        const double m = M[h];
        const double g2 = m_gap2(lo, hi, h);
        int skip = 0;
        if (e > (s * K_PSI_ON)) {
            double reach;
            if ((!(quota_for >= e)) || (!(quota_for <= e))) {
                quota = (s * (1.0 + (2.0 * K_SLACK))) / e;
                quota_for = e;
            }
            /*@ assert e_pos: e > 0.0; */
            /*@ assert e_quota: quota == (s * (1.0 + 2.0 * K_SLACK)) / e; */
            reach = quota + m;
            if ((reach >= K_TINY) && ((g2 * (1.0 - (3.0 * K_SLACK))) >= (reach * reach))) {
                skip = 1;
                box_skip(nw, ns, n, s, r, h, lo[0], lo[1], lo[2], hi[0], hi[1], hi[2], g2, quota,
                         e);
            }
        }
        if ((seed < NK) &&
            ((g2 * (1.0 - (3.0 * K_SLACK))) >= ((seed_quota + m) * (seed_quota + m)))) {
            skip = 1;
            box_skip(nw, ns, n, s, r, h, lo[0], lo[1], lo[2], hi[0], hi[1], hi[2], g2, seed_quota,
                     seed_psi);
        }
        if (skip == 0) {
            double psi = seed_psi;
            if (h != seed) {
                psi = m_window_psi(nw, ns, n, s, r, h);
            }
            if (psi > e) {
                e = psi;
            }
        }
    }
    /* the seed's psi is its own, so the seed was not skipped by its own test: it entered e */
    /*@ assert seed_in: seed != NK ==> psi_upto(r, seed, ns) <= e; */
    return e;
}

/* window_all: every keypoint evaluated */
/*@ requires consts: consts_ok;
    requires window_ok(nw, ns, n, s) && 0 <= r < nw;
    assigns \nothing;
    ensures grows: best <= \result;
    ensures every_keypoint: \forall integer k; 0 <= k < n ==> psi_upto(r, k, ns) <= \result;
 */
static double m_window_all(int nw, int ns, int n, double s, int r, double best)
{
    double e = best;
    int h;
    /*@ loop invariant idx: 0 <= h <= n;
        loop invariant grows: best <= e;
        loop invariant every_keypoint: \forall integer k; 0 <= k < h ==> psi_upto(r, k, ns) <= e;
        loop assigns h, e;
        loop variant n - h;
     */
    for (h = 0; h < n; ++h) {
        const double psi = m_window_psi(nw, ns, n, s, r, h);
        if (psi > e) {
            e = psi;
        }
    }
    return e;
}

/* step_laws' loop over the windowed robot points: the extreme psi from 0, window_all below
 * box_min keypoints, scan_window (seeded by NEAR[r], scan_point's nearest keypoint) above */
/*@ requires consts: consts_ok;
    requires window_ok(nw, ns, n, s);
    requires seeds: seed_min >= 1 &&
                    \forall integer r; 0 <= r < nw ==> (NEAR[r] == 0 || NEAR[r] < n);
    assigns \nothing;
    ensures every_pair: \forall integer r, k; 0 <= r < nw && 0 <= k < n ==>
                        psi_upto(r, k, ns) <= \result;
 */
static double window_psi_all(int nw, int ns, int n, double s, int box_min, int seed_min)
{
    double ex = 0.0;
    int r;
    /*@ loop invariant idx: 0 <= r <= nw;
        loop invariant every_pair: \forall integer q, k; 0 <= q < r && 0 <= k < n ==>
                                   psi_upto(q, k, ns) <= ex;
        loop assigns r, ex;
        loop variant nw - r;
     */
    for (r = 0; r < nw; ++r) {
        if (n < box_min) {
            ex = m_window_all(nw, ns, n, s, r, ex);
        } else {
            ex = m_scan_window(nw, ns, n, s, r, seed_min, (int)NEAR[r], ex);
        }
    }
    return ex;
}

/* ---- the distances: the minimum and the zone ----------------------------------------------------
 * The same loop of scan_point for the distance extremes: the smallest surface distance
 * (pair_distance: clamp(|p| - m, -1e3, 1e3)) and the Reduced Speed Zone's first pair inside
 * radius R. Left free here: orb_reach (ORB_REACH, renewed with any value; far2 is from
 * max(reach, orb_reach)), an orb change (OTHER: point_reach then runs) and d_common (D_COMMON,
 * any value: it only enlarges reach for a moving point). */
double ORB_REACH[NR][NK + 1];
double D_COMMON[NR][NK + 1];

/*@ logic real dist(integer r, integer k) = r_clamp(NP[r][k] - M[k], -1.0e3, 1.0e3);
    // reach is valid for the extremes: at least the minimum, and the radius while no pair is in
    predicate dist_valid(Reach t, real md, integer in_zone, real radius) =
      t.reach >= md && (in_zone == 0 ==> t.reach >= radius);
 */

/* point_reach, its distance part: reach from the minimum, the zone while no pair is inside, and
 * d_common for a moving point; far2 from max(reach, orb_reach) */
/*@ requires consts: consts_ok;
    requires point_ok(r);
    assigns \nothing;
    ensures reach: dist_valid(\result, md, in_zone, radius);
    ensures common: SPEED[r] > 0.0 ==> \result.reach >= d_common;
    ensures far: far_valid(\result, mm);
 */
static Reach m_point_reach_dist(int r, double mm, double md, int in_zone, double radius,
                                double d_common, double orb_reach, Reach th)
{
    Reach t = th;
    double base;
    double w;
    t.reach = md;
    if (in_zone == 0) {
        t.reach = m_max(t.reach, radius);
    }
    if (SPEED[r] > 0.0) {
        t.reach = m_max(t.reach, d_common);
    }
    t.orb_reach = orb_reach;
    base = m_max(t.reach, t.orb_reach) + mm;
    w = base * (1.0 + K_SLACK);
    t.far2 = w * w;
    if (base < K_TINY) {
        t.far2 = 1.0e9;
    }
    return t;
}

/* pair_distance: the clamped surface distance */
/*@ assigns \nothing;
    ensures \result == dist(r, k);
 */
static double m_pair_distance(int r, int k)
{
    return m_clamp(NP[r][k] - M[k], -1.0e3, 1.0e3);
}

/* a pair beyond far2 is beyond reach (far_sound; |p| - m <= 1e3, so the clamp keeps it) */
/*@ requires point_ok(r) && pair_ok(r, k, mm);
    requires far_valid(th, mm) && N2[r][k] > th.far2;
    assigns \nothing;
    ensures dist(r, k) >= th.reach;
 */
static void far_skip_dist(int r, int k, double mm, Reach th)
{
    if (th.far2 == 1.0e9) {
        /*@ assert beyond_every_pair: \false; */
    } else {
        far_sound(N2[r][k], NP[r][k], M[k], mm, m_max(th.reach, th.orb_reach));
    }
}

/* the distance extremes of one robot point's scan (in PgPointScan) */
typedef struct {
    double min_distance;
    int in_zone; /* pair_rsz set: some pair inside the zone */
    int changed;
} DistBest;

/* pair_detail, its distance part: the pair's distance unless maybe_closer rules it out at reach */
/*@ requires consts: consts_ok;
    requires point_ok(r) && pair_ok(r, k, mm);
    requires dist_valid(th, b.min_distance, b.in_zone, radius);
    assigns \nothing;
    ensures less: \result.min_distance <= b.min_distance;
    ensures kept: b.in_zone != 0 ==> \result.in_zone != 0;
    ensures pair: dist(r, k) >= \result.min_distance;
    ensures zone: \result.in_zone == 0 ==> dist(r, k) >= radius;
    ensures same: \result.changed == 0 ==>
                  (\result.min_distance == b.min_distance && \result.in_zone == b.in_zone);
 */
static DistBest m_pair_detail_dist(int r, int k, double mm, int exact, double radius, Reach th,
                                   DistBest b)
{
    DistBest s = b;
    s.changed = 0;
    if ((exact != 0) || (m_maybe_closer(r, k, mm, th.reach) != 0)) {
        const double d = m_pair_distance(r, k);
        if (d < s.min_distance) {
            s.min_distance = d;
            s.changed = 1;
        }
        if ((d < radius) && (s.in_zone == 0)) {
            s.in_zone = 1;
            s.changed = 1;
        }
    }
    return s;
}

/* scan_point, its distance part */
/*@ requires consts: consts_ok;
    requires scan_ok(n_robot, n, mm) && 0 <= r < n_robot;
    assigns \nothing;
    ensures less: \result.min_distance <= ex.min_distance;
    ensures kept: ex.in_zone != 0 ==> \result.in_zone != 0;
    ensures every_pair: \forall integer k; 0 <= k < n ==>
                        (dist(r, k) >= \result.min_distance &&
                         (\result.in_zone == 0 ==> dist(r, k) >= radius));
 */
static DistBest m_scan_point_dist(int n_robot, int r, int n, double mm, double radius,
                                  unsigned any_fast, DistBest ex)
{
    DistBest ps = ex;
    unsigned own = 0u;
    Reach th;
    int h;
    ps.changed = 0;
    th.orb_reach = 1.0e9;
    th.orb_for = 0.0;
    th.reach = 0.0;
    th.far2 = 0.0;
    if ((SPEED[r] > 0.0) && (any_fast != 0u)) {
        own = 1u;
    }
    th = m_point_reach_dist(r, mm, ps.min_distance, ps.in_zone, radius, D_COMMON[r][0],
                            ORB_REACH[r][0], th);
    /*@ loop invariant idx: 0 <= h <= n;
        loop invariant less: ps.min_distance <= ex.min_distance;
        loop invariant kept: ex.in_zone != 0 ==> ps.in_zone != 0;
        loop invariant reach: dist_valid(th, ps.min_distance, ps.in_zone, radius);
        loop invariant far: far_valid(th, mm);
        loop invariant every_pair: \forall integer k; 0 <= k < h ==>
                                   (dist(r, k) >= ps.min_distance &&
                                    (ps.in_zone == 0 ==> dist(r, k) >= radius));
        loop assigns h, ps, th;
        loop variant n - h;
     */
    for (h = 0; h < n; ++h) {
        const unsigned fast = (own != 0u) ? FAST[h] : 0u;
        /*@ assert pair: pair_ok(r, h, mm); */
        if ((!(N2[r][h] > th.far2)) || (fast != 0u)) {
            const int exact = ((SPEED[r] > 0.0) && (fast == 1u)) ? 1 : 0;
            ps = m_pair_detail_dist(r, h, mm, exact, radius, th, ps);
            if ((ps.changed != 0) || (OTHER[r][h] != 0u)) {
                th = m_point_reach_dist(r, mm, ps.min_distance, ps.in_zone, radius,
                                        D_COMMON[r][h + 1], ORB_REACH[r][h + 1], th);
            }
        } else {
            far_skip_dist(r, h, mm, th);
        }
    }
    return ps;
}

/* step_laws' loop over the robot points, its distance part: from 1e9 and no pair in the zone */
/*@ requires consts: consts_ok;
    requires scan_ok(n_robot, n, mm);
    assigns \nothing;
    ensures every_pair: \forall integer r, k; 0 <= r < n_robot && 0 <= k < n ==>
                        (dist(r, k) >= \result.min_distance &&
                         (\result.in_zone == 0 ==> dist(r, k) >= radius));
 */
static DistBest scan_dist_all(int n_robot, int n, double mm, double radius, unsigned any_fast)
{
    DistBest ex;
    int r;
    ex.min_distance = 1.0e9;
    ex.in_zone = 0;
    ex.changed = 0;
    /*@ loop invariant idx: 0 <= r <= n_robot;
        loop invariant every_pair: \forall integer q, k; 0 <= q < r && 0 <= k < n ==>
                                   (dist(q, k) >= ex.min_distance &&
                                    (ex.in_zone == 0 ==> dist(q, k) >= radius));
        loop assigns r, ex;
        loop variant n_robot - r;
     */
    for (r = 0; r < n_robot; ++r) {
        ex = m_scan_point_dist(n_robot, r, n, mm, radius, any_fast, ex);
    }
    return ex;
}

/* ---- the SSM: gamma_ssm ------------------------------------------------------------------------
 * The configuration's SSM terms (deceleration a, reaction time, the configured human speed,
 * intrusion, robot uncertainty) and per keypoint the speed HS[k] the kernel uses (human_speed:
 * the configured one, or the measured one if larger, which sets the fast flag; so a keypoint
 * without the flag has the configured speed). pg_ssm_speed_limit's root is the real square root
 * (m_sqrt: a function without body, its contract the definition of the root: trusted). Left
 * free: the minimum distance and the zone's state (MD, IN_ZONE: point_reach takes any), orb_reach
 * and the orb's changes (ORB_REACH, OTHER). */
double CA, CT, CV, CC, CZ;
double HS[NK];
double MD[NR][NK + 1];
int IN_ZONE[NR][NK + 1];

/*@ predicate ssm_cfg_ok = 0.0 < CA && 0.0 <= CT && 0.0 <= CV && 0.0 <= CC && 0.0 <= CZ;
    predicate speeds_ok(integer n, integer any_fast) =
      \forall integer k; 0 <= k < n ==>
        HS[k] >= CV && (FAST[k] == 0 || FAST[k] == 1) && (FAST[k] == 0 ==> HS[k] == CV) &&
        (FAST[k] == 1 ==> any_fast != 0);
    logic real b_of(real hv) = CT + hv / CA;
    logic real c_of(real hv) = hv * CT + CC + CZ;
    logic real root(real a, real b, real c, real d) =
      d - c > 0.0 ? \sqrt(b * b + (2.0 * (d - c)) / a) : 0.0;
    logic real lim(real a, real b, real c, real d) = r_ssm_limit(a, b, c, d, root(a, b, c, d));
    // the pair's SSM limit and gamma (pg_ssm_pair with the keypoint's speed)
    logic real lim_pair(integer r, integer k) = lim(CA, b_of(HS[k]), c_of(HS[k]), dist(r, k));
    logic real lim_common(real d) = lim(CA, b_of(CV), c_of(CV), d);
    logic real v_of(real speed, real best) =
      speed * (1.0 - best) * (1.0 + 1.0e-6) +
      1.0e-9 * (CA * b_of(CV) + CA + 701.0);
    logic real gamma_of(real speed, real limit) =
      speed > 0.0 ? r_clamp(1.0 - limit / speed, 0.0, 1.0) : 0.0;
    logic real gssm(integer r, integer k) = gamma_of(SPEED[r], lim_pair(r, k));
 */

/* the real square root (trusted: the contract is its definition) */
/*@ requires x >= 0.0;
    assigns \nothing;
    ensures \result == \sqrt(x) && \result >= 0.0 && \result * \result == x;
 */
static double m_sqrt(double x);

/* root is a root: r >= 0, and r^2 = b^2 + 2 (d - c) / a where d > c */
/*@ requires a > 0.0;
    assigns \nothing;
    ensures r_ssm_root(a, b, c, d, root(a, b, c, d));
 */
static void root_ok(double a, double b, double c, double d)
{
    if ((d - c) > 0.0) {
        quot_nonneg(2.0 * (d - c), a);
        sq_nonneg(b);
        const double rt = m_sqrt((b * b) + ((2.0 * (d - c)) / a));
        /*@ assert rt: rt == root(a, b, c, d) && rt >= 0.0 &&
                       rt * rt == b * b + (2.0 * (d - c)) / a; */
    }
}

/* pg_ssm_speed_limit for the configuration and speed hv */
/*@ requires ssm_cfg_ok && hv >= 0.0;
    assigns \nothing;
    ensures \result == lim(CA, b_of(hv), c_of(hv), d);
 */
static double m_ssm_limit(double d, double hv)
{
    const double a = CA;
    const double t_r = CT;
    const double b = t_r + (hv / a);
    const double c = (hv * t_r) + CC + CZ;
    const double slack = d - c;
    double v = 0.0;
    double rt = 0.0; /* the root, named for the proof */
    if (slack > 0.0) {
        quot_nonneg(2.0 * slack, a);
        sq_nonneg(b);
        rt = m_sqrt((b * b) + ((2.0 * slack) / a));
        v = a * (rt - b);
    }
    /*@ assert root: rt == root(CA, b_of(hv), c_of(hv), d); */
    /*@ assert v: v == (d - c_of(hv) > 0.0 ? CA * (rt - b_of(hv)) : 0.0); */
    return m_max(v, 0.0);
}

/* ssm_reach(speed, best): V = speed (1 - best) (1 + 1e-6) + 1e-9 (a b + a + 701),
 * S_p(V) (1 + 1e-6), with the shared terms b = T_r + v_h / a, c = v_h T_r + C + Z_r (ssm_terms) */
/*@ requires consts: consts_ok;
    assigns \nothing;
    ensures \result == r_sp(CA, b_of(CV), c_of(CV), v_of(speed, best)) * (1.0 + 1.0e-6);
 */
static double m_ssm_reach(double speed, double best)
{
    const double a = CA;
    const double b = CT + (CV / a);
    const double c = (CV * CT) + CC + CZ;
    const double v = ((speed * (1.0 - best)) * (1.0 + K_SLACK)) + (K_SSM_E * ((a * b) + a + 701.0));
    return (((v * v) / (2.0 * a)) + (b * v) + c) * (1.0 + K_SLACK);
}

/* a larger limit gives a gamma no larger */
/*@ requires speed > 0.0 && l1 <= l2;
    assigns \nothing;
    ensures gamma_of(speed, l2) <= gamma_of(speed, l1);
 */
static void gamma_mono(double speed, double l1, double l2)
{
    quot_num_mono(l1, l2, speed);
}

/* what one robot point's scan keeps for the SSM (in PgPointScan) */
typedef struct {
    double d_common;
    double limit_fast;
    int common;
    int seen;
} SsmScan;

/* pair_detail, its SSM part: a keypoint of its own constants (exact) gives its limit; one of
 * the shared constants its distance, if it is below d_common */
/*@ requires consts: consts_ok;
    requires ssm_cfg_ok && point_ok(r) && pair_ok(r, k, mm) && HS[k] >= 0.0;
    requires moving: SPEED[r] > 0.0 ==> th.reach >= b.d_common;
    assigns \nothing;
    ensures less: \result.d_common <= b.d_common && \result.limit_fast <= b.limit_fast;
    ensures kept: (b.common != 0 ==> \result.common != 0) && (b.seen != 0 ==> \result.seen != 0);
    ensures same: \result.common == 0 ==> \result.d_common == b.d_common;
    ensures seen: \result.common != 0 ==> (b.common != 0 || \result.seen != 0);
    ensures exact: exact != 0 ==> (lim_pair(r, k) >= \result.limit_fast && \result.seen != 0);
    ensures shared: (exact == 0 && SPEED[r] > 0.0) ==> dist(r, k) >= \result.d_common;
 */
static SsmScan m_pair_detail_ssm(int r, int k, double mm, int exact, Reach th, SsmScan b)
{
    SsmScan s = b;
    if ((exact != 0) || (m_maybe_closer(r, k, mm, th.reach) != 0)) {
        const double d = m_pair_distance(r, k);
        if (exact != 0) {
            s.limit_fast = m_min(s.limit_fast, m_ssm_limit(d, HS[k]));
            s.seen = 1;
        } else if ((SPEED[r] > 0.0) && (d < s.d_common)) {
            s.d_common = d;
            s.common = 1;
            s.seen = 1;
        } else {
            /* nothing more for this pair */
        }
    }
    return s;
}

/* the root as a value (for the lemmas' arguments) */
/*@ requires a > 0.0;
    assigns \nothing;
    ensures \result == root(a, b, c, d);
 */
static double m_root(double a, double b, double c, double d)
{
    double rt = 0.0;
    if ((d - c) > 0.0) {
        quot_nonneg(2.0 * (d - c), a);
        sq_nonneg(b);
        rt = m_sqrt((b * b) + ((2.0 * (d - c)) / a));
    }
    return rt;
}

/* after the loop: a keypoint of the shared constants is at least d_common away; its gamma is at
 * most the point's (d_common set: the limit at d_common, monotone in the distance) or at most the
 * extreme the point started from (d_common is ssm_reach's) */
/*@ requires consts: consts_ok;
    requires ssm_cfg_ok && point_ok(r) && pair_ok(r, k, mm) && SPEED[r] > 0.0;
    requires 0.0 <= best <= 1.0 && HS[k] == CV;
    requires dist(r, k) >= dc;
    requires set: common != 0 ==> limit <= lim_common(dc);
    requires unset: common == 0 ==>
                    dc == r_sp(CA, b_of(CV), c_of(CV), v_of(SPEED[r], best)) * (1.0 + 1.0e-6);
    assigns \nothing;
    ensures common != 0 ==> gssm(r, k) <= gamma_of(SPEED[r], limit);
    ensures common == 0 ==> gssm(r, k) <= best;
 */
static void shared_le(int r, int k, double mm, double best, double dc, int common, double limit)
{
    const double a = CA;
    const double b = CT + (CV / a);
    const double c = (CV * CT) + CC + CZ;
    const double d = m_pair_distance(r, k);
    quot_nonneg(CV, a);
    /*@ assert b: b == b_of(CV) && b >= 0.0; */
    /*@ assert prod: CV * CT >= 0.0; */
    /*@ assert c: c == c_of(CV) && c >= 0.0; */
    /*@ assert lim: lim_pair(r, k) == r_ssm_limit(a, b, c, d, root(a, b, c, d)); */
    root_ok(a, b, c, d);
    if (common != 0) {
        root_ok(a, b, c, dc);
        ssm_monotone(a, b, c, dc, m_root(a, b, c, dc), d, m_root(a, b, c, d));
        gamma_mono(SPEED[r], limit, m_ssm_limit(d, CV));
    } else {
        const double e = K_SSM_E * ((a * b) + a + 701.0);
        const double v = ((SPEED[r] * (1.0 - best)) * (1.0 + K_SLACK)) + e;
        const double sp = ((v * v) / (2.0 * a)) + (b * v) + c;
        /*@ assert e: e >= 0.0 && v == v_of(SPEED[r], best) && sp == r_sp(a, b, c, v); */
        root_ok(a, b, c, sp);
        ssm_reach_sound(a, b, c, e, SPEED[r], best, v, d, m_root(a, b, c, d), m_root(a, b, c, sp));
    }
}

/* scan_point, its SSM part: d_common from ssm_reach for a moving point, then the loop, then the
 * point's gamma from the smallest limit; and, for the proof only, a loop over the keypoints
 * that states each one's gamma below the result */
/*@ requires consts: consts_ok;
    requires ssm_cfg_ok && scan_ok(n_robot, n, mm) && 0 <= r < n_robot && speeds_ok(n, any_fast);
    requires 0.0 <= ex <= 1.0;
    assigns \nothing;
    ensures range: ex <= \result <= 1.0;
    ensures every_pair: \forall integer k; 0 <= k < n ==> gssm(r, k) <= \result;
 */
static double m_scan_point_ssm(int n_robot, int r, int n, double mm, unsigned any_fast,
                               double ex)
{
    double e = ex;
    unsigned own = 0u;
    SsmScan ps;
    Reach th;
    int h;
    int k;
    ps.d_common = 1.0e9;
    if (SPEED[r] > 0.0) {
        ps.d_common = m_ssm_reach(SPEED[r], ex);
    }
    ps.common = 0;
    ps.limit_fast = 1.0e9;
    ps.seen = 0;
    th.orb_reach = 1.0e9;
    th.orb_for = 0.0;
    th.reach = 0.0;
    th.far2 = 0.0;
    if ((SPEED[r] > 0.0) && (any_fast != 0u)) {
        own = 1u;
    }
    th = m_point_reach_dist(r, mm, MD[r][0], IN_ZONE[r][0], 0.0, ps.d_common, ORB_REACH[r][0],
                            th);
    /*@ loop invariant idx: 0 <= h <= n;
        loop invariant reach: SPEED[r] > 0.0 ==> th.reach >= ps.d_common;
        loop invariant far: far_valid(th, mm);
        loop invariant unset: ps.common == 0 ==>
                              ps.d_common == (SPEED[r] > 0.0 ?
                                r_sp(CA, b_of(CV), c_of(CV), v_of(SPEED[r], ex)) * (1.0 + 1.0e-6) :
                                1.0e9);
        loop invariant seen: ps.common != 0 ==> ps.seen != 0;
        loop invariant exact: \forall integer q; 0 <= q < h ==> (FAST[q] == 1 && SPEED[r] > 0.0) ==>
                              (lim_pair(r, q) >= ps.limit_fast && ps.seen != 0);
        loop invariant shared: \forall integer q; 0 <= q < h ==>
                               (FAST[q] == 0 && SPEED[r] > 0.0) ==> dist(r, q) >= ps.d_common;
        loop assigns h, ps, th;
        loop variant n - h;
     */
    for (h = 0; h < n; ++h) {
        const unsigned fast = (own != 0u) ? FAST[h] : 0u;
        /*@ assert pair: pair_ok(r, h, mm) && HS[h] >= CV && HS[h] >= 0.0; */
        if ((!(N2[r][h] > th.far2)) || (fast != 0u)) {
            const int exact = ((SPEED[r] > 0.0) && (fast == 1u)) ? 1 : 0;
            ps = m_pair_detail_ssm(r, h, mm, exact, th, ps);
            if (OTHER[r][h] != 0u) {
                th = m_point_reach_dist(r, mm, MD[r][h + 1], IN_ZONE[r][h + 1], 0.0, ps.d_common,
                                        ORB_REACH[r][h + 1], th);
            }
        } else {
            far_skip_dist(r, h, mm, th);
        }
    }
    if ((SPEED[r] > 0.0) && (ps.seen != 0)) {
        double limit = ps.limit_fast;
        double g;
        if (ps.common != 0) {
            limit = m_min(m_ssm_limit(ps.d_common, CV), limit);
        }
        g = m_clamp(1.0 - (limit / SPEED[r]), 0.0, 1.0);
        /*@ assert g: g == gamma_of(SPEED[r], limit); */
        /* proof only: every keypoint's gamma is at most g or ex */
        /*@ loop invariant idx: 0 <= k <= n;
            loop invariant every: \forall integer q; 0 <= q < k ==>
                                  (gssm(r, q) <= g || gssm(r, q) <= ex);
            loop assigns k;
            loop variant n - k;
         */
        for (k = 0; k < n; ++k) {
            if (FAST[k] == 1u) {
                gamma_mono(SPEED[r], limit, m_ssm_limit(m_pair_distance(r, k), HS[k]));
            } else {
                shared_le(r, k, mm, ex, ps.d_common, ps.common, limit);
            }
        }
        if (g > e) {
            e = g;
        }
    } else if (SPEED[r] > 0.0) {
        /* proof only: nothing set d_common, and no keypoint has constants of its own */
        /*@ loop invariant idx: 0 <= k <= n;
            loop invariant every: \forall integer q; 0 <= q < k ==> gssm(r, q) <= ex;
            loop assigns k;
            loop variant n - k;
         */
        for (k = 0; k < n; ++k) {
            shared_le(r, k, mm, ex, ps.d_common, ps.common, 0.0);
        }
    }
    return e;
}

/* step_laws' loop over the robot points, its SSM part: from 0 */
/*@ requires consts: consts_ok;
    requires ssm_cfg_ok && scan_ok(n_robot, n, mm) && speeds_ok(n, any_fast);
    assigns \nothing;
    ensures every_pair: \forall integer r, k; 0 <= r < n_robot && 0 <= k < n ==>
                        gssm(r, k) <= \result;
 */
static double scan_ssm_all(int n_robot, int n, double mm, unsigned any_fast)
{
    double ex = 0.0;
    int r;
    /*@ loop invariant idx: 0 <= r <= n_robot;
        loop invariant range: 0.0 <= ex <= 1.0;
        loop invariant every_pair: \forall integer q, k; 0 <= q < r && 0 <= k < n ==>
                                   gssm(q, k) <= ex;
        loop assigns r, ex;
        loop variant n_robot - r;
     */
    for (r = 0; r < n_robot; ++r) {
        ex = m_scan_point_ssm(n_robot, r, n, mm, any_fast, ex);
    }
    return ex;
}
