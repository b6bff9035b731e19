/* proofs/real/pg_real_scan.c: the scan's bookkeeping for the orb ratio on the real-number model,
 * for WP (make proofs-wp-real-scan). Never compiled. It includes pg_real_skips.c, whose lemma
 * functions (proved by make proofs-wp-real-skips) are called here as lemmas; WP proves only the
 * functions of this file (-wp-fct).
 *
 * NOT FLOAT EVIDENCE. The model restates, on exact reals, the orb part of the kernel's scan
 * (kernel/src/pg_step.c): maybe_closer, orb_may_exceed, point_reach's orb_reach and far2,
 * pair_orb, the orb part of pair_detail, scan_point's loop and step_laws' loop over the robot
 * points, test for test and branch for branch. What the model leaves free is what the orb's
 * bookkeeping must not depend on: the distance threshold reach (any value, renewed with any value
 * whenever point_reach runs), whether a distance extreme changed after a pair (OTHER: point_reach
 * then runs), the keypoints' fast flags and any_fast. The pair quantities are those of
 * pg_real_skips.c (n2 = |p|^2 for p = xh - x, np = |p| <= 1e3, dot = v.p, vv = v.v, the margin
 * m in [0, mm] with mm the largest), and the pair's ratio is r_orb_ratio, pg_orb_ratio on reals.
 *
 * Proved here: after the scan, the extreme orb ratio is at least the ratio of every pair (every
 * robot point, every keypoint), whatever the pairs the thresholds skipped (scan_orb_all), and at
 * least the extreme it started from. The steps: a pair beyond far2 is beyond orb_reach
 * (far_sound), a pair maybe_closer skips is at least max(reach, orb_reach) away
 * (maybe_closer_sound), a pair at orb_reach or beyond has a ratio at most the best orb_reach was
 * computed for (orb_reach_sound; at rest every ratio is 0, rest_ratio), a pair orb_may_exceed
 * skips has a ratio at most the best (orb_sum_bound, orb_box_bound), an evaluated pair enters the
 * best, the best only grows, and a threshold computed for an earlier best stays valid
 * (reach_valid is monotone in the best).
 *
 * The gap to doubles: each skip test on the kernel's doubles is proved in
 * pg_real_rounding.c (rounding stated as a hypothesis); the composition here is on exact reals,
 * and make kernel-equiv tests the composed result on doubles (every output bit-identical to
 * evaluating every pair). */

#include "pg_real_skips.c"

/* the model's capacities (the kernel's: PG_MAX_ROBOT_POINTS, PG_MAX_KEYPOINTS) */
#define NR 16
#define NK 64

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
 * PG_MIN_DISTANCE, PG_TINY, PG_SQRT3_UP. */
double K_SLACK, K_MIND, K_TINY, K_SQRT3;
/*@ predicate consts_ok = K_SLACK == 1.0e-6 && K_MIND == 1.0e-6 && K_TINY == 1.0e-150 &&
                          K_SQRT3 == 1.7320526;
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

/* ---- the loops --------------------------------------------------------------------------------- */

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
