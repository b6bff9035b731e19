/* proofs/real/pg_real_rounding.c: the skip tests of the scan (kernel/src/pg_step.c) on IEEE
 * binary64 doubles, rounding included, for WP on the real-number model (make
 * proofs-wp-real-rounding). Never compiled: lemma functions, as in pg_real_skips.c, whose
 * contracts are lemmas over all reals.
 *
 * DOUBLES UNDER A STATED ROUNDING MODEL, NOT WP ON THE FLOAT MODEL. Every double the kernel
 * computes on the way is a variable of its own, and the rounding of each operation is a
 * hypothesis (a `requires`, next to a table of the source lines it models) that IEEE 754
 * binary64 with rounding to nearest guarantees:
 *   rel   |fl(x) - x| <= u |x|, u = 2^-53, x the exact result of the operation on its (double)
 *         operands, for a sum or difference (one that falls below the normal range is exact) and
 *         for a product, quotient or square root whose result is normal (r_rnd; N. J. Higham,
 *         Accuracy and Stability of Numerical Algorithms, 2002, Thm 2.2); where a result may be
 *         subnormal, |fl(x) - x| <= u |x| + 1e-323 (r_rnd_abs; 1e-323 >= 2^-1075);
 *   mono  rounding is monotone and leaves a double as it is: x >= d for a double d gives
 *         fl(x) >= d, x >= 0 gives fl(x) >= 0 (each instance written out where it is used);
 * and each constant such as (1.0 + PG_SLACK) is the double the compiler folds it to, as an exact
 * real (r_c, r_c2, ...). Trusted: that the hypotheses restate their lines of pg_step.c and
 * pg_orb.c (checked by reading, as r_orb_ratio in pg_real_skips.c is), and rel and mono. Inputs
 * are checked: |p_i| <= 200 (so n2 <= 1.3e5), margins in [0, PG_LIMIT_MARGIN = 30].
 *
 * Proved here, each for the kernel's computed doubles (a skipped pair could not have changed the
 * extreme it was tested against, had it been evaluated):
 *   maybe_closer_rounded  maybe_closer returning 0: the pair's rounded surface distance
 *                         fl(fl(sqrt(n2)) - m), and pair_distance's clamp of it, are >= t;
 *   far_rounded           the far2 test: the same distance >= max(reach, orb_reach) (below
 *                         PG_TINY point_reach sets far2 = 1e9, beyond every checked pair);
 *   orb_reach_rounded     a pair at rounded distance >= orb_reach has pg_orb_ratio's rounded
 *                         value (every branch, r_orb_ratio_f) <= the best it was computed for;
 *   orb_sum_rounded, orb_box_rounded
 *                         orb_may_exceed's two tests: a skipped pair's rounded ratio <= best;
 *   window_skip_rounded   scan_window's box test and the seed's: every sample of a skipped
 *                         keypoint is >= the quota away, and its rounded psi (the sum of 65
 *                         rounded terms at most) is < the psi the quota was computed for.
 *   ssm_reach_rounded     a keypoint of the shared SSM constants at computed distance
 *                         >= ssm_reach's computed value has a computed gamma_ssm (through
 *                         pg_ssm_speed_limit's rounded root) <= the best it was computed for;
 *   ssm_limit_monotone_rounded
 *                         pg_ssm_speed_limit's computed limit is monotone in the distance, so
 *                         the gamma at the smallest distance is the largest.
 * Together with pg_real_skips.c (the same tests on exact reals) this is the rounding half of
 * "each law's aggregate is at least its value on every pair" for the orb, the distance laws, the
 * window and the SSM. NOT proved: the scan's bookkeeping that chains these per-pair facts into
 * the extremes on doubles (pg_real_scan.c proves it on exact reals; WP proves on the float model
 * only what pg_step.c's contracts state), and the link between the hypotheses and the source, which is by reading (model_sources.py fails when
 * the code read changes). The window's quotient needs a weight sum far from underflow:
 * alpha_sum_floor derives fl(sum) > 1e-90 from the validator's weight of at least PG_ALPHA_MIN.
 * The same run checks that broken copies are NOT proved (proofs/real/check_broken.py). */

#include "pg_real_common.h"

/*@ // u = 2^-53, binary64's unit roundoff, and the double (1.0 + PG_SLACK), exactly
    logic real r_u = 1.1102230246251565404236316680908203125e-16;
    logic real r_c = 1.0000009999999999177333620536956004798412322998046875;
    // rel: r is x rounded, with relative error at most u
    predicate r_rnd(real r, real x) =
      (x >= 0.0 ==> x - r_u * x <= r <= x + r_u * x) &&
      (x <= 0.0 ==> x + r_u * x <= r <= x - r_u * x);
 */

/* ---- helpers, each a small nonlinear fact ------------------------------------------------- */

/*@ requires a >= 0.0 && b >= 0.0 && a * a > b * b;
    assigns \nothing;
    ensures a > b;
 */
static void sq_gt(double a, double b) {}

/*@ requires a >= 0.0 && b >= 0.0 && a * a <= b * b;
    assigns \nothing;
    ensures a <= b;
 */
static void sq_le(double a, double b) {}

/*@ requires r_rnd(r, x) && x > 0.0;
    assigns \nothing;
    ensures r >= x * (1.0 - r_u) && r > 0.0;
 */
static void rnd_lo(double r, double x) {}

/*@ requires r_rnd(r, x) && x <= 0.0;
    assigns \nothing;
    ensures r <= 0.0;
 */
static void rnd_nonpos(double r, double x) {}

/*@ requires r_rnd(r, x) && r > 0.0;
    assigns \nothing;
    ensures x > 0.0;
 */
static void rnd_pos(double r, double x)
{
    if (x <= 0.0) {
        rnd_nonpos(r, x);
    }
}

/*@ requires r_rnd(r, x) && r <= 0.0;
    assigns \nothing;
    ensures x <= 0.0;
 */
static void rnd_nonpos_back(double r, double x)
{
    if (x > 0.0) {
        rnd_lo(r, x);
    }
}

/* fl(fl(fl(b) * c)^2) < n2 = s^2 for the rounded sum b of base, base >= 1e-150: then
 * fl(sqrt(n2)) > base (the slack c - 1 ~ 1e-6 absorbs the five roundings of ~1.1e-16 each). */
/*@ requires base_rnd: r_rnd(b, base) && b >= 1.0e-150 && b <= 1.0e10;
    requires slack: c == r_c;
    requires w_rnd: r_rnd(w, b * c);
    requires w2_rnd: r_rnd(w2, w * w);
    requires root: s >= 0.0 && s * s == n2 && n2 > w2;
    requires s_rnd: r_rnd(sr, s);
    assigns \nothing;
    ensures sr > base;
 */
static void root_beyond(double base, double b, double c, double w, double w2, double n2, double s,
                        double sr)
{
    rnd_pos(b, base);
    rnd_lo(b, base);
    /*@ assert b_lo: b >= base * (1.0 - r_u); */
    rnd_lo(w, b * c);
    /*@ assert w_lo: w >= (b * r_c) * (1.0 - r_u) && w > 0.0; */
    /*@ assert w_base: w >= base * (1.0 + 0.9e-6); */
    rnd_lo(w2, w * w);
    /*@ assert w2_lo: w2 >= (w * w) * (1.0 - r_u); */
    /*@ assert n2_lo: n2 > (base * (1.0 + 0.8e-6)) * (base * (1.0 + 0.8e-6)); */
    sq_gt(s, base * (1.0 + 0.8e-6));
    /*@ assert s_lo: s > base * (1.0 + 0.8e-6) && s > 0.0; */
    rnd_lo(sr, s);
    /*@ assert sr_lo: sr >= s * (1.0 - r_u); */
}

/* ---- maybe_closer -------------------------------------------------------------------------- *
 *   reach = t + margin;                 R = fl(t + m)
 *   w = reach * (1.0 + PG_SLACK);       W = fl(R r_c)          (used only when R >= PG_TINY)
 *   w * w                               W2 = fl(W W)
 *   may = 0 iff !(reach > 0) || (reach >= PG_TINY && n2 > w * w)
 * and the distance of the pair (pair_distance, and pg_orb_ratio's d = norm_p - margin, norm_p =
 * clamp(sqrt(n2), 0, 1e3) = sqrt(n2) for a checked pair):
 *   sqrt(n2)                            S = fl(s), s = the exact root of n2
 *   sqrt(n2) - margin                   D = fl(S - m)
 *   pg_clamp(., -1e3, 1e3)              pair_distance */
/*@ requires ranges: 0.0 <= m <= 1.0e3 && -1.0e9 <= t <= 1.0e9 && 0.0 <= n2 <= 1.3e5;
    requires reach_rnd: r_rnd(R, t + m);
    requires slack: c == r_c;
    requires w_rnd: R >= 1.0e-150 ==> r_rnd(W, R * c);
    requires w2_rnd: R >= 1.0e-150 ==> r_rnd(W2, W * W);
    requires skipped: R <= 0.0 || (R >= 1.0e-150 && n2 > W2);
    requires root: s >= 0.0 && s * s == n2;
    requires s_rnd: r_rnd(S, s);
    requires d_mono: S - m >= t ==> D >= t;
    assigns \nothing;
    ensures distance: D >= t;
    ensures clamped: r_clamp(D, -1.0e3, 1.0e3) >= t;
 */
static void maybe_closer_rounded(double t, double m, double n2, double R, double c, double W,
                                 double W2, double s, double S, double D)
{
    if (R <= 0.0) {
        rnd_nonpos_back(R, t + m);
        /*@ assert t_le: t <= -m; */
        /*@ assert s_nonneg: S >= 0.0; */
    } else {
        root_beyond(t + m, R, c, W, W2, n2, s, S);
        /*@ assert beyond: S - m > t; */
    }
    /*@ assert s_le: s * s <= 1.3e5 && s <= 361.0; */
    /*@ assert t_cap: t <= 1.0e3; */
}

/* ---- scan_point's far2 ----------------------------------------------------------------------- *
 *   base = pg_max(t.reach, t.orb_reach) + margin_max   B = fl(T + mm), T the double max (a
 *                                                 threshold maybe_closer then tests against)
 *   w = base * (1.0 + PG_SLACK)                   W = fl(B r_c)
 *   t.far2 = w * w                                W2 = fl(W W)          (when B >= PG_TINY)
 *   t.far2 = 1.0e9 if base < PG_TINY              W2 = 1e9 (the squares would leave the range;
 *                                                 for B <= 0 the lemma needs no W2 at all)
 *   the pair is skipped when n2 > far2 (and it has no SSM constants of its own)
 * for a keypoint of margin m <= margin_max = mm. */
/*@ requires ranges: 0.0 <= m <= mm <= 1.0e3 && -1.0e9 <= t <= 1.0e9 && 0.0 <= n2 <= 1.3e5;
    requires base_rnd: r_rnd(B, t + mm);
    requires slack: c == r_c;
    requires w_rnd: B >= 1.0e-150 ==> r_rnd(W, B * c);
    requires w2_rnd: B >= 1.0e-150 ==> r_rnd(W2, W * W);
    requires tiny: (B > 0.0 && B < 1.0e-150) ==> W2 == 1.0e9;
    requires skipped: n2 > W2;
    requires root: s >= 0.0 && s * s == n2;
    requires s_rnd: r_rnd(S, s);
    requires far_mono: S - m >= t ==> D >= t;
    assigns \nothing;
    ensures distance: D >= t;
 */
static void far_rounded(double t, double m, double mm, double n2, double B, double c, double W,
                        double W2, double s, double S, double D)
{
    if (B <= 0.0) {
        rnd_nonpos_back(B, t + mm);
        /*@ assert t_le: t <= -mm; */
        /*@ assert s_nonneg: S >= 0.0; */
    } else if (B < 1.0e-150) {
        /*@ assert no_pair: n2 <= W2; */
    } else {
        root_beyond(t + mm, B, c, W, W2, n2, s, S);
        /*@ assert beyond: S - m > t; */
    }
}

/* ---- point_reach's orb_reach ----------------------------------------------------------------- *
 * A pair whose computed surface distance D is at least orb_reach has a computed orb ratio of at
 * most the best ratio b that orb_reach was computed for (the best only grows, so it is at most
 * the current one too). The doubles, for robot velocity v and offset p = xh - x (p_i the doubles
 * the scan computes, fl(xh_i - x_i)):
 *   pg_norm2(v), sqrt                 vv = fl(fl(fl(v0 v0) + fl(v1 v1)) + fl(v2 v2)), speed = fl(sqrt(vv))
 *   pg_dist2(xh, x), sqrt             n2 likewise from p, S = fl(sqrt(n2)) (= norm_p: S <= 361)
 *   pg_dot3(v, p)                     dot = fl(fl(fl(v0 p0) + fl(v1 p1)) + fl(v2 p2))
 *   pg_dot3(v, p) / norm_p, clamped   A = clamp(fl(dot / S), -1e3, 1e3)
 *   norm_p - margin                   D = fl(S - m)
 *   approach / d, capped              Q = fl(A / D), the ratio min(Q, 1e9) (A > 0, D >= 1e-6)
 *   (speed * (1 + 2e-6)) / best       O = fl(fl(speed c2) / b), orb_reach = clamp(O, 2e-6, 1e9)
 * A product, quotient or square may fall below the normal range here (a component of v or p
 * near 0), so rel carries an absolute term: |fl(x) - x| <= u |x| + 1e-323 (>= 2^-1075, half the
 * smallest subnormal), which holds for every result that does not overflow. orb_reach is computed
 * only for speed >= PG_TINY and b >= PG_TINY (else it is 1e9, which no checked pair reaches, or
 * 0 at rest, where every ratio is 0). */

/*@ logic real r_eta = 1.0e-323;
    logic real r_c2 = 1.0000020000000000575113290324225090444087982177734375;
    // rel with the absolute term, for a product, quotient or square root
    predicate r_rnd_abs(real r, real x) =
      (x >= 0.0 ==> x - r_u * x - r_eta <= r <= x + r_u * x + r_eta) &&
      (x <= 0.0 ==> x + r_u * x - r_eta <= r <= x - r_u * x + r_eta);
    // ax is |x|
    predicate r_is_abs(real ax, real x) = ax >= 0.0 && (ax == x || ax == -x);
    // pg_orb_ratio's branches on its computed doubles (norm_p = S, d = D, approach = A, and
    // Q = fl(A / D), Qr = fl(A / S))
    logic real r_orb_ratio_f(real n2, real S, real A, real D, real Q, real Qr, real vv) =
      (n2 <= 0.0 || S < 1.0e-6) ? (vv > 0.0 ? 1.0e9 : 0.0) :
      (A <= 0.0 ? r_clamp(Qr, -1.0e10, 0.0) : (D < 1.0e-6 ? 1.0e9 : r_min(Q, 1.0e9)));
 */

/*@ requires r_rnd_abs(q, x) && r_is_abs(ax, x);
    assigns \nothing;
    ensures -(ax * (1.0 + r_u) + r_eta) <= q <= ax * (1.0 + r_u) + r_eta;
 */
static void mul_abs(double q, double x, double ax) {}

/* The rounded dot product is at most (sum |v_i| |p_i|) (1 + u)^3 + 3 eta (1 + u)^2. */
/*@ requires r_is_abs(av0, v0) && r_is_abs(av1, v1) && r_is_abs(av2, v2);
    requires r_is_abs(ap0, p0) && r_is_abs(ap1, p1) && r_is_abs(ap2, p2);
    requires q_rnd: r_rnd_abs(q0, v0 * p0) && r_rnd_abs(q1, v1 * p1) && r_rnd_abs(q2, v2 * p2);
    requires sum_rnd: r_rnd(t1, q0 + q1) && r_rnd(dot, t1 + q2);
    assigns \nothing;
    ensures dot <= (av0 * ap0 + av1 * ap1 + av2 * ap2) * ((1.0 + r_u) * (1.0 + r_u) * (1.0 + r_u)) +
                   3.0 * r_eta * ((1.0 + r_u) * (1.0 + r_u));
 */
static void dot_upper(double v0, double v1, double v2, double p0, double p1, double p2,
                      double av0, double av1, double av2, double ap0, double ap1, double ap2,
                      double q0, double q1, double q2, double t1, double dot)
{
    /*@ assert a0: r_is_abs(av0 * ap0, v0 * p0); */
    /*@ assert a1: r_is_abs(av1 * ap1, v1 * p1); */
    /*@ assert a2: r_is_abs(av2 * ap2, v2 * p2); */
    mul_abs(q0, v0 * p0, av0 * ap0);
    mul_abs(q1, v1 * p1, av1 * ap1);
    mul_abs(q2, v2 * p2, av2 * ap2);
    /*@ assert t1_b: -((av0 * ap0 * (1.0 + r_u) + r_eta) + (av1 * ap1 * (1.0 + r_u) + r_eta)) * (1.0 + r_u) <= t1 <=
          ((av0 * ap0 * (1.0 + r_u) + r_eta) + (av1 * ap1 * (1.0 + r_u) + r_eta)) * (1.0 + r_u); */
    /*@ assert dot_b: dot <= (((av0 * ap0 * (1.0 + r_u) + r_eta) + (av1 * ap1 * (1.0 + r_u) + r_eta)) * (1.0 + r_u) +
          (av2 * ap2 * (1.0 + r_u) + r_eta)) * (1.0 + r_u); */
}

/* Cauchy-Schwarz on the magnitudes, from Lagrange's identity. */
/*@ requires a0 >= 0.0 && a1 >= 0.0 && a2 >= 0.0 && b0 >= 0.0 && b1 >= 0.0 && b2 >= 0.0;
    requires na >= 0.0 && na * na == a0 * a0 + a1 * a1 + a2 * a2;
    requires nb >= 0.0 && nb * nb == b0 * b0 + b1 * b1 + b2 * b2;
    assigns \nothing;
    ensures a0 * b0 + a1 * b1 + a2 * b2 <= na * nb;
 */
static void cauchy_schwarz_abs(double a0, double a1, double a2, double b0, double b1, double b2,
                               double na, double nb)
{
    /*@ assert lagrange: (a0 * b0 + a1 * b1 + a2 * b2) * (a0 * b0 + a1 * b1 + a2 * b2) <=
          (a0 * a0 + a1 * a1 + a2 * a2) * (b0 * b0 + b1 * b1 + b2 * b2); */
    /*@ assert prod: (na * nb) * (na * nb) == (na * na) * (nb * nb); */
    /*@ assert sq: (a0 * b0 + a1 * b1 + a2 * b2) * (a0 * b0 + a1 * b1 + a2 * b2) <= (na * nb) * (na * nb); */
    /*@ assert nonneg: a0 * b0 + a1 * b1 + a2 * b2 >= 0.0 && na * nb >= 0.0; */
    sq_le((a0 * b0) + (a1 * b1) + (a2 * b2), na * nb);
}

/* The rounded squared norm is at least (|x|^2 (1 - u) - 3 eta) (1 - u)^2 (every term >= 0). */
/*@ requires sq_rnd: r_rnd_abs(a0, x0 * x0) && r_rnd_abs(a1, x1 * x1) && r_rnd_abs(a2, x2 * x2);
    requires sq_mono: a0 >= 0.0 && a1 >= 0.0 && a2 >= 0.0;
    requires sum_rnd: r_rnd(t1, a0 + a1) && r_rnd(n2, t1 + a2);
    assigns \nothing;
    ensures n2 >= ((x0 * x0 + x1 * x1 + x2 * x2) * (1.0 - r_u) - 3.0 * r_eta) * ((1.0 - r_u) * (1.0 - r_u));
 */
static void norm_lower(double x0, double x1, double x2, double a0, double a1, double a2,
                       double t1, double n2)
{
    /*@ assert t1_lo: t1 >= (a0 + a1) * (1.0 - r_u) && t1 >= 0.0; */
    /*@ assert n2_lo: n2 >= (t1 + a2) * (1.0 - r_u); */
    /*@ assert a_lo: a0 + a1 + a2 >= (x0 * x0 + x1 * x1 + x2 * x2) * (1.0 - r_u) - 3.0 * r_eta; */
}

/* A magnitude whose rounded squared norm has a rounded root r >= lo >= 1e-150 is at most
 * r (1 + 1e-15): the absolute terms are below 1e-320, far under lo^2 >= 1e-300. */
/*@ requires lo >= 1.0e-150 && r >= lo;
    requires nx >= 0.0 && n2 >= (nx * nx * (1.0 - r_u) - 3.0 * r_eta) * ((1.0 - r_u) * (1.0 - r_u));
    requires root: s >= 0.0 && s * s == n2;
    requires r_rnd: r_rnd_abs(r, s);
    assigns \nothing;
    ensures nx <= r * (1.0 + 1.0e-15);
 */
static void norm_from_root(double nx, double n2, double s, double r, double lo)
{
    /*@ assert s_lo: s * (1.0 + r_u) + r_eta >= r && s > 0.0; */
    /*@ assert s_up: r * (1.0 + 1.2e-16) >= s; */
    /*@ assert n2_up: n2 <= (r * (1.0 + 1.2e-16)) * (r * (1.0 + 1.2e-16)); */
    /*@ assert nx_sq: nx * nx <= (r * (1.0 + 1.0e-15)) * (r * (1.0 + 1.0e-15)); */
    sq_le(nx, r * (1.0 + 1.0e-15));
}

/*@ requires r_is_abs(ax, x);
    assigns \nothing;
    ensures ax * ax == x * x;
 */
static void abs_sq(double ax, double x) {}

/*@ requires 0.0 <= a <= c && 0.0 <= b <= d;
    assigns \nothing;
    ensures a * b <= c * d;
 */
static void mul_le(double a, double b, double c, double d) {}

/* A checked offset (|p_i| <= 200) has S = fl(sqrt(n2)) <= 362. */
/*@ requires -200.0 <= p0 <= 200.0 && -200.0 <= p1 <= 200.0 && -200.0 <= p2 <= 200.0;
    requires r_rnd_abs(a0, p0 * p0) && r_rnd_abs(a1, p1 * p1) && r_rnd_abs(a2, p2 * p2);
    requires a0 >= 0.0 && a1 >= 0.0 && a2 >= 0.0 && r_rnd(an, a0 + a1) && r_rnd(n2, an + a2);
    requires s >= 0.0 && s * s == n2 && r_rnd_abs(S, s);
    assigns \nothing;
    ensures n2 <= 1.3e5 && s <= 361.0 && S <= 362.0;
 */
static void offset_cap(double p0, double p1, double p2, double a0, double a1, double a2,
                       double an, double n2, double s, double S)
{
    /*@ assert sq: p0 * p0 <= 4.0e4 && p1 * p1 <= 4.0e4 && p2 * p2 <= 4.0e4; */
    /*@ assert a_up: a0 <= 4.0001e4 && a1 <= 4.0001e4 && a2 <= 4.0001e4; */
    /*@ assert an_up: an <= 8.0003e4; */
    sq_le(s, 361.0);
}

/* orb_reach's quotient: O b >= speed (1 + 1.99e-6) (the slack c2 - 1 = 2e-6 less three
 * roundings). */
/*@ requires speed >= 1.0e-150 && 1.0e-150 <= b <= 1.0e9;
    requires c2 == r_c2 && r_rnd(sc, speed * c2) && r_rnd(O, q) && q * b == sc;
    assigns \nothing;
    ensures O * b >= speed * (1.0 + 1.99e-6);
 */
static void reach_lower(double speed, double b, double c2, double sc, double q, double O)
{
    /*@ assert sc_lo: sc >= speed * c2 * (1.0 - r_u) && sc > 0.0; */
    /*@ assert q_pos: q > 0.0; */
    /*@ assert o_lo: O >= q * (1.0 - r_u); */
    /*@ assert ob: O * b >= sc * (1.0 - r_u); */
}

/* D >= clamp(O, 2e-6, 1e9) and D <= 362 give D >= O. */
/*@ requires orb_reach == r_clamp(O, 2.0e-6, 1.0e9) && D >= orb_reach && D <= 362.0;
    assigns \nothing;
    ensures O <= D && D >= 2.0e-6;
 */
static void reach_clamp(double O, double orb_reach, double D) {}

/* The rounded approach, from the rounded dot product bounded by |v| |p| <= speed S (1 + 1e-15)^2. */
/*@ requires S >= 2.0e-6 && speed >= 1.0e-150;
    requires dot <= e * ((1.0 + r_u) * (1.0 + r_u) * (1.0 + r_u)) + 3.0 * r_eta * ((1.0 + r_u) * (1.0 + r_u));
    requires e <= (speed * (1.0 + 1.0e-15)) * (S * (1.0 + 1.0e-15));
    requires r_rnd_abs(A1, x) && x * S == dot;
    assigns \nothing;
    ensures A1 <= speed * (1.0 + 2.6e-15);
 */
static void approach_upper(double S, double speed, double dot, double e, double x, double A1)
{
    /*@ assert k: (1.0 + 1.0e-15) * (1.0 + 1.0e-15) * ((1.0 + r_u) * (1.0 + r_u) * (1.0 + r_u)) <= 1.0 + 2.4e-15; */
    /*@ assert e_pos: e * ((1.0 + r_u) * (1.0 + r_u) * (1.0 + r_u)) <=
          (speed * S) * ((1.0 + 1.0e-15) * (1.0 + 1.0e-15) * ((1.0 + r_u) * (1.0 + r_u) * (1.0 + r_u))); */
    /*@ assert e_up: e * ((1.0 + r_u) * (1.0 + r_u) * (1.0 + r_u)) <= (speed * S) * (1.0 + 2.4e-15); */
    /*@ assert dot_up: dot <= (speed * S) * (1.0 + 2.4e-15) + 4.0 * r_eta; */
    /*@ assert x_up: x * S <= (speed * (1.0 + 2.4e-15)) * S + 4.0 * r_eta; */
    /*@ assert x_up2: x <= speed * (1.0 + 2.4e-15) + 2.0e-317; */
    /*@ assert tiny: r_eta <= speed * 1.0e-100 && 2.0e-317 <= speed * 1.0e-100; */
}

/* The ratio's quotient: A / D <= b. */
/*@ requires A > 0.0 && A <= A1 && A1 <= speed * (1.0 + 2.6e-15) && speed >= 1.0e-150;
    requires O * b >= speed * (1.0 + 1.99e-6) && 0.0 < b && O <= D && D > 0.0;
    assigns \nothing;
    ensures A / D <= b;
 */
static void ratio_le(double A, double A1, double speed, double O, double b, double D)
{
    /*@ assert ab: A <= O * b; */
    /*@ assert db: O * b <= D * b; */
    /*@ assert adb: A <= b * D; */
}

/* The lemma; np = |p| and nv = |v| exactly. v at rest is not here (orb_reach 0, every ratio 0);
 * neither is orb_reach = 1e9 (best or speed below PG_TINY), which no checked pair's D reaches. */
/*@ requires ranges: m >= 0.0 && -200.0 <= p0 <= 200.0 && -200.0 <= p1 <= 200.0 && -200.0 <= p2 <= 200.0;
    requires r_is_abs(av0, v0) && r_is_abs(av1, v1) && r_is_abs(av2, v2);
    requires r_is_abs(ap0, p0) && r_is_abs(ap1, p1) && r_is_abs(ap2, p2);
    requires norms: np >= 0.0 && np * np == p0 * p0 + p1 * p1 + p2 * p2 &&
                    nv >= 0.0 && nv * nv == v0 * v0 + v1 * v1 + v2 * v2;
    requires dot_rnd: r_rnd_abs(q0, v0 * p0) && r_rnd_abs(q1, v1 * p1) && r_rnd_abs(q2, v2 * p2) &&
                      r_rnd(t1, q0 + q1) && r_rnd(dot, t1 + q2);
    requires n2_rnd: r_rnd_abs(a0, p0 * p0) && r_rnd_abs(a1, p1 * p1) && r_rnd_abs(a2, p2 * p2) &&
                     a0 >= 0.0 && a1 >= 0.0 && a2 >= 0.0 && r_rnd(an, a0 + a1) && r_rnd(n2, an + a2);
    requires vv_rnd: r_rnd_abs(b0, v0 * v0) && r_rnd_abs(b1, v1 * v1) && r_rnd_abs(b2, v2 * v2) &&
                     b0 >= 0.0 && b1 >= 0.0 && b2 >= 0.0 && r_rnd(bn, b0 + b1) && r_rnd(vv, bn + b2);
    requires roots: s >= 0.0 && s * s == n2 && sv >= 0.0 && sv * sv == vv;
    requires s_rnd: r_rnd_abs(S, s) && r_rnd_abs(speed, sv);
    requires tiny: speed >= 1.0e-150 && 1.0e-150 <= b <= 1.0e9;
    requires reach_rnd: c2 == r_c2 && r_rnd(sc, speed * c2) && r_rnd(O, sc / b);
    requires reach: orb_reach == r_clamp(O, 2.0e-6, 1.0e9);
    requires tested: D >= orb_reach;
    requires d_mono: D <= S;
    requires approach_rnd: r_rnd_abs(A1, dot / S) && A == r_clamp(A1, -1.0e3, 1.0e3);
    requires ratio_mono: A / D <= b ==> Q <= b;
    assigns \nothing;
    ensures ratio: r_orb_ratio_f(n2, S, A, D, Q, Qr, vv) <= b;
 */
static void orb_reach_rounded(double v0, double v1, double v2, double p0, double p1, double p2,
                              double av0, double av1, double av2, double ap0, double ap1,
                              double ap2, double np, double nv, double q0, double q1, double q2,
                              double t1, double dot, double a0, double a1, double a2, double an,
                              double n2, double b0, double b1, double b2, double bn, double vv,
                              double s, double sv, double S, double speed, double m, double b,
                              double c2, double sc, double O, double orb_reach, double D,
                              double A1, double A, double Q, double Qr)
{
    dot_upper(v0, v1, v2, p0, p1, p2, av0, av1, av2, ap0, ap1, ap2, q0, q1, q2, t1, dot);
    abs_sq(av0, v0);
    abs_sq(av1, v1);
    abs_sq(av2, v2);
    abs_sq(ap0, p0);
    abs_sq(ap1, p1);
    abs_sq(ap2, p2);
    cauchy_schwarz_abs(av0, av1, av2, ap0, ap1, ap2, nv, np);
    offset_cap(p0, p1, p2, a0, a1, a2, an, n2, s, S);
    reach_clamp(O, orb_reach, D);
    norm_lower(p0, p1, p2, a0, a1, a2, an, n2);
    norm_from_root(np, n2, s, S, 2.0e-6);
    norm_lower(v0, v1, v2, b0, b1, b2, bn, vv);
    norm_from_root(nv, vv, sv, speed, 1.0e-150);
    mul_le(nv, np, speed * (1.0 + 1.0e-15), S * (1.0 + 1.0e-15));
    approach_upper(S, speed, dot, (av0 * ap0) + (av1 * ap1) + (av2 * ap2), dot / S, A1);
    reach_lower(speed, b, c2, sc, sc / b, O);
    /*@ assert not_contact: n2 > 0.0 && S >= 1.0e-6 && D >= 1.0e-6; */
    if (A > 0.0) {
        ratio_le(A, A1, speed, O, b, D);
    }
}

/* ---- orb_may_exceed's first test ------------------------------------------------------------- *
 *   margin * margin                       m2 = fl(m m)
 *   margin + 2.0 * PG_MIN_DISTANCE        cm = fl(m + e2), e2 the double 2e-6
 *   (.) * (1.0 + PG_SLACK)                c = fl(cm r_c)
 *   c * c                                 contact2 = fl(c c); the test needs n2 > contact2
 *   (2.0 + 4.0 * PG_SLACK) * dot          L = fl(c4 dot), c4 the double 2.000004
 *   n2 - margin2                          g = fl(n2 - m2)
 *   best * (.)                            R = fl(best g); skipped when L <= R, for best = 0 or
 *                                         best >= PG_TINY (the test's `trusted`)
 * dot is the double pg_orb_ratio computes from the same v and p (pair_orb passes it), and the
 * ratio's doubles are those of orb_reach_rounded. The real-number argument is orb_sum_bound's
 * (pg_real_skips.c): |p| (|p| - m) >= (n2 - m^2) / 2; rounding costs about 2.5e-8 of the slack
 * 2e-6 here, most of it in fl(S - m), whose operands are up to 361 m while S - m > 2e-6. */

/*@ logic real r_c4 = 2.000004000000000115022658064845018088817596435546875;
    logic real r_e2 = 0.00000199999999999999990949622365177251737122787744738161563873291015625;
    // orb_may_exceed's contact test passed: n2 > fl(fl(fl(m + e2) r_c)^2)
    predicate r_outside_contact_rnd(real m, real e2, real c, real cm, real cc, real contact2,
                                    real n2) =
      e2 == r_e2 && c == r_c && r_rnd(cm, m + e2) && r_rnd(cc, cm * c) &&
      r_rnd(contact2, cc * cc) && n2 > contact2;
    // pg_orb_ratio's doubles from dot and S = fl(sqrt(n2)) (as in orb_reach_rounded), with the
    // signs and the order that rounding keeps
    // the signs the test's two sides keep: fl(0 g) = 0, and fl(c dot) > 0 for dot > 0, c >= 1
    predicate r_test_signs(real best, real rhs, real dot, real lhs) =
      (best == 0.0 ==> rhs == 0.0) && (dot > 0.0 ==> lhs > 0.0);
    predicate r_ratio_rnd(real dot, real m, real s, real S, real D, real A1, real A, real Q,
                          real best) =
      r_rnd_abs(S, s) && r_rnd(D, S - m) && r_rnd_abs(A1, dot / S) &&
      A == r_clamp(A1, -1.0e3, 1.0e3) && (dot <= 0.0 ==> A1 <= 0.0) && (A / D <= best ==> Q <= best);
 */

/* Outside the rounded contact sphere: s - m > 1.9999e-6. */
/*@ requires 0.0 <= m <= 30.0 && e2 == r_e2 && c == r_c;
    requires r_rnd(cm, m + e2) && r_rnd(cc, cm * c) && r_rnd(contact2, cc * cc);
    requires n2 > contact2 && s >= 0.0 && s * s == n2;
    assigns \nothing;
    ensures s - m >= 1.9999e-6;
 */
static void contact_rounded(double m, double e2, double c, double cm, double cc, double contact2,
                            double n2, double s)
{
    /*@ assert cm_lo: cm >= (m + e2) * (1.0 - r_u) && cm > 0.0; */
    /*@ assert cc_lo: cc >= (m + e2) * (1.0 + 0.9e-6) && cc > 0.0; */
    /*@ assert c2_lo: contact2 >= (cc * cc) * (1.0 - r_u); */
    /*@ assert n2_lo: n2 > ((m + e2) * (1.0 + 0.8e-6)) * ((m + e2) * (1.0 + 0.8e-6)); */
    sq_gt(s, (m + e2) * (1.0 + 0.8e-6));
}

/* The rounded n2 - m^2 is within 1e-9 of its exact value outside the contact sphere. */
/*@ requires 0.0 <= m <= 30.0 && s >= 0.0 && s * s == n2 && s - m >= 1.9999e-6;
    requires r_rnd_abs(m2, m * m) && r_rnd(g, n2 - m2);
    assigns \nothing;
    ensures g <= (n2 - m * m) * (1.0 + 1.0e-9) && n2 - m * m >= 3.9e-12;
 */
static void diff_upper(double m, double s, double n2, double m2, double g)
{
    /*@ assert d: n2 - m * m == (s - m) * (s + m); */
    /*@ assert lo: n2 - m * m >= 1.9999e-6 * (2.0 * m + 1.9999e-6); */
    /*@ assert m2_lo: m2 >= m * m * (1.0 - r_u) - r_eta; */
    /*@ assert err: r_u * (m * m) + r_eta <= (n2 - m * m) * 8.4e-10; */
    /*@ assert g_raw: g <= (n2 - m2) * (1.0 + r_u); */
}

/* The rounded surface distance keeps 1 - 2.2e-8 of its exact value (S up to 362, S - m > 2e-6). */
/*@ requires s >= 0.0 && s <= 361.0 && s - m >= 1.9999e-6 && m >= 0.0;
    requires r_rnd_abs(S, s) && r_rnd(D, S - m);
    assigns \nothing;
    ensures D >= (s - m) * (1.0 - 2.2e-8) && D > 0.0;
 */
static void distance_lower(double s, double m, double S, double D)
{
    /*@ assert sm: S - m >= (s - m) - (r_u * s + r_eta); */
    /*@ assert rel: r_u * s + r_eta <= (s - m) * 2.01e-8; */
    /*@ assert sm2: S - m >= (s - m) * (1.0 - 2.01e-8) && S - m > 0.0; */
}

/* A test fl(c4 dot) <= fl(best g) (c4 >= 1) bounds the rounded dot product. */
/*@ requires c4 >= 1.0 && dot > 0.0 && best >= 1.0e-150 && g > 0.0;
    requires r_rnd_abs(L, c4 * dot) && r_rnd_abs(R, best * g) && L <= R;
    assigns \nothing;
    ensures dot * c4 <= best * g * (1.0 + 2.3e-16) + 2.1 * r_eta;
 */
static void dot_from_test(double c4, double dot, double best, double g, double L, double R)
{
    /*@ assert l_lo: L >= c4 * dot * (1.0 - r_u) - r_eta; */
    /*@ assert r_up: R <= best * g * (1.0 + r_u) + r_eta; */
}

/*@ requires s >= 1.9999e-6 && x * s <= y * s + 1.2 * r_eta;
    assigns \nothing;
    ensures x <= y + 1.0e-317;
 */
static void slack_div(double x, double y, double s)
{
    /*@ assert d: (x - y) * s <= 1.2 * r_eta; */
    /*@ assert e: 1.2 * r_eta <= 1.0e-317 * s; */
}

/*@ // the bounds on the ratio's doubles that the tests' lemmas derive, x = dot / S exactly
    predicate r_quot_bounds(real dot, real m, real s, real S, real D, real A1, real A, real x) =
      S >= s * (1.0 - r_u) - r_eta && D >= (s - m) * (1.0 - 2.2e-8) &&
      A > 0.0 && A <= A1 && A1 <= x * (1.0 + r_u) + r_eta && x * S == dot;
 */

/* The ratio's quotient from a bound on the rounded dot product: A / D <= best. */
/*@ requires best >= 1.0e-150 && s >= 1.9999e-6 && s - m >= 1.9999e-6 && m >= 0.0;
    requires dot > 0.0 && dot <= best * (s * (s - m)) * 0.9999992 + 1.0e-300;
    requires quot: r_quot_bounds(dot, m, s, S, D, A1, A, x);
    assigns \nothing;
    ensures A / D <= best;
 */
static void ratio_from_dot(double best, double s, double m, double dot, double S, double D,
                           double A, double A1, double x)
{
    /*@ assert s_lo: S >= s * (1.0 - 2.3e-16) && S > 0.0 && x > 0.0; */
    /*@ assert xs: x * (s * (1.0 - 2.3e-16)) <= dot; */
    /*@ assert xs2: x * s <= (best * (s - m) * 0.9999993) * s + 1.1e-300; */
    /*@ assert x_up: x <= best * (s - m) * 0.9999993 + 1.0e-294; */
    /*@ assert a_up: A <= best * (s - m) * 0.9999994 + 1.0e-293; */
    /*@ assert d_lo: best * D >= best * (s - m) * (1.0 - 2.2e-8); */
    /*@ assert tiny: 1.0e-293 <= best * (s - m) * 1.0e-7; */
    /*@ assert adb: A <= best * D; */
}

/* The ratio's quotient: A / D <= best. */
/*@ requires best >= 1.0e-150 && s > 0.0 && s - m >= 1.9999e-6 && m >= 0.0 && n2 == s * s;
    requires nm >= 3.9e-12 && nm == n2 - m * m && g <= nm * (1.0 + 1.0e-9);
    requires dot > 0.0 && dot * r_c4 <= best * g * (1.0 + 2.3e-16) + 2.1 * r_eta;
    requires quot: r_quot_bounds(dot, m, s, S, D, A1, A, x);
    assigns \nothing;
    ensures A / D <= best;
 */
static void sum_ratio_le(double best, double s, double m, double n2, double nm, double g,
                         double dot, double S, double D, double A, double A1, double x)
{
    /*@ assert half: s * (s - m) >= nm / 2.0; */
    /*@ assert dot_up: dot <= best * nm * (1.0 + 1.01e-9) / r_c4 + 1.1 * r_eta; */
    /*@ assert dot_up2: dot <= best * (s * (s - m)) * (1.0 + 1.01e-9) / 1.000002 + 1.1 * r_eta; */
    /*@ assert dot_up3: dot <= best * (s * (s - m)) * 0.9999992 + 1.0e-300; */
    ratio_from_dot(best, s, m, dot, S, D, A, A1, x);
}

/* The lemma: a pair that the first test skips has a computed ratio of at most best. */
/*@ requires ranges: 0.0 <= m <= 30.0 && 0.0 <= n2 <= 1.3e5 && s >= 0.0 && s * s == n2;
    requires trusted: best == 0.0 || 1.0e-150 <= best <= 1.0e9;
    requires contact_rnd: r_outside_contact_rnd(m, e2, c, cm, cc, contact2, n2);
    requires test_rnd: c4 == r_c4 && r_rnd_abs(m2, m * m) && r_rnd(g, n2 - m2) &&
                       r_rnd_abs(L, c4 * dot) && r_rnd_abs(R, best * g) && L <= R;
    requires signs: r_test_signs(best, R, dot, L);
    requires ratio_rnd: r_ratio_rnd(dot, m, s, S, D, A1, A, Q, best);
    assigns \nothing;
    ensures ratio: r_orb_ratio_f(n2, S, A, D, Q, Qr, vv) <= best;
 */
static void orb_sum_rounded(double m, double n2, double s, double best, double e2, double c,
                            double cm, double cc, double contact2, double c4, double m2,
                            double g, double dot, double L, double R, double S, double D,
                            double A1, double A, double Q, double Qr, double vv)
{
    contact_rounded(m, e2, c, cm, cc, contact2, n2, s);
    /*@ assert s_cap: s <= 361.0; */
    distance_lower(s, m, S, D);
    diff_upper(m, s, n2, m2, g);
    /*@ assert not_contact: n2 > 0.0 && S >= 1.0e-6 && D >= 1.0e-6; */
    if ((A > 0.0) && (best > 0.0)) {
        /*@ assert a1_pos: A1 > 0.0 && dot > 0.0; */
        dot_from_test(c4, dot, best, g, L, R);
        sum_ratio_le(best, s, m, n2, n2 - (m * m), g, dot, S, D, A, A1, dot / S);
    }
    /*@ assert zero_best: best == 0.0 ==> A <= 0.0; */
}

/* ---- orb_may_exceed's second test ------------------------------------------------------------ *
 *   max |p_i|                             a (fabs and max are exact)
 *   n2 * (1.0 - PG_SLACK)                 k1 = fl(n2 c1), c1 the double 1 - 1e-6
 *   PG_SQRT3_UP * a                       ka = fl(K a), K the double 1.7320526
 *   margin * (.)                          mk = fl(m ka)
 *   (.) - (.)                             lo = fl(k1 - mk)
 *   (1.0 + PG_SLACK) * dot                Lc = fl(r_c dot)
 *   best * lo                             Rb = fl(best lo); skipped when lo > 0 and Lc <= Rb
 * after the contact test of the first (n2 > contact2). The real-number argument is
 * orb_box_bound's: |p| <= sqrt(3) max |p_i| and K / sqrt(3) = 1 + 1.04e-6 covers the rounding of
 * n2; the factor 1 + 1e-6 on dot covers fl(S - m) (2.2e-8). */

/*@ logic real r_c1 = 0.99999899999999997124433548378874547779560089111328125;
    logic real r_k = 1.7320526000000000532708099854062311351299285888671875;
 */

/* The rounded n2 of an offset whose largest magnitude is a: s <= 1.732051 a (s >= 2e-6). */
/*@ requires r_is_abs(ap0, p0) && r_is_abs(ap1, p1) && r_is_abs(ap2, p2);
    requires a >= ap0 && a >= ap1 && a >= ap2;
    requires r_rnd_abs(a0, p0 * p0) && r_rnd_abs(a1, p1 * p1) && r_rnd_abs(a2, p2 * p2);
    requires a0 >= 0.0 && a1 >= 0.0 && a2 >= 0.0 && r_rnd(an, a0 + a1) && r_rnd(n2, an + a2);
    requires s >= 1.9999e-6 && s * s == n2;
    assigns \nothing;
    ensures s <= 1.732051 * a && a >= 1.15e-6;
 */
static void box_norm(double p0, double p1, double p2, double ap0, double ap1, double ap2,
                     double a, double a0, double a1, double a2, double an, double n2, double s)
{
    abs_sq(ap0, p0);
    abs_sq(ap1, p1);
    abs_sq(ap2, p2);
    /*@ assert sq: p0 * p0 <= a * a && p1 * p1 <= a * a && p2 * p2 <= a * a; */
    /*@ assert a_up: a0 <= a * a * (1.0 + r_u) + r_eta && a1 <= a * a * (1.0 + r_u) + r_eta &&
                     a2 <= a * a * (1.0 + r_u) + r_eta; */
    /*@ assert n2_up: n2 <= (3.0 * (a * a)) * (1.0 + 4.0e-16) + 4.0 * r_eta; */
    /*@ assert a_lo: a * a >= 1.3e-12; */
    /*@ assert n2_up2: s * s <= (1.732051 * a) * (1.732051 * a); */
    sq_le(s, 1.732051 * a);
}

/* lo <= s (s - m) - 0.9998e-6 n2 + eta, all rounded. */
/*@ requires c1 == r_c1 && k == r_k && m >= 0.0 && a >= 1.15e-6 && s <= 1.732051 * a;
    requires s >= 1.9999e-6 && s * s == n2 && s <= 361.0 && s - m >= 1.9999e-6;
    requires r_rnd(k1, n2 * c1) && r_rnd(ka, k * a) && r_rnd_abs(mk, m * ka) && r_rnd(lo, k1 - mk);
    requires lo > 0.0;
    assigns \nothing;
    ensures lo <= (s * (s - m) - 0.9998e-6 * n2 + 2.0 * r_eta) * (1.0 + r_u);
 */
static void box_lo_upper(double c1, double k, double m, double a, double s, double n2, double k1,
                         double ka, double mk, double lo)
{
    /*@ assert k1_up: k1 <= n2 * (1.0 - 0.9999e-6); */
    /*@ assert ka_lo: ka >= 1.7320525 * a; */
    /*@ assert mk_lo: mk >= m * (1.7320524 * a) - r_eta; */
    /*@ assert ms: m * (1.7320524 * a) >= m * s; */
    /*@ assert diff: k1 - mk <= n2 * (1.0 - 0.9999e-6) - m * s + r_eta; */
    /*@ assert diff_pos: k1 - mk > 0.0; */
    /*@ assert lo_up: lo <= (k1 - mk) * (1.0 + r_u); */
}

/* The ratio's quotient for the second test: A / D <= best. */
/*@ requires best >= 1.0e-150 && s >= 1.9999e-6 && s - m >= 1.9999e-6 && m >= 0.0 && n2 == s * s;
    requires lo <= (s * (s - m) - 0.9998e-6 * n2 + 2.0 * r_eta) * (1.0 + r_u) && lo > 0.0;
    requires dot > 0.0 && dot * r_c <= best * lo * (1.0 + 2.3e-16) + 2.1 * r_eta;
    requires quot: r_quot_bounds(dot, m, s, S, D, A1, A, x);
    assigns \nothing;
    ensures A / D <= best;
 */
static void box_ratio_le(double best, double s, double m, double n2, double lo, double dot,
                         double S, double D, double A, double A1, double x)
{
    /*@ assert lo_up: lo <= (s * (s - m)) * (1.0 + r_u) + 3.0 * r_eta; */
    /*@ assert dot_up: dot * r_c <= best * (s * (s - m)) * (1.0 + 3.4e-16) + 1.0e-300; */
    /*@ assert dot_up2: dot <= best * (s * (s - m)) * 0.9999991 + 1.0e-300; */
    ratio_from_dot(best, s, m, dot, S, D, A, A1, x);
}

/* The lemma: a pair that the second test skips has a computed ratio of at most best. */
/*@ requires ranges: 0.0 <= m <= 30.0 && 0.0 <= n2 <= 1.3e5 && s >= 0.0 && s * s == n2;
    requires trusted: best == 0.0 || 1.0e-150 <= best <= 1.0e9;
    requires r_is_abs(ap0, p0) && r_is_abs(ap1, p1) && r_is_abs(ap2, p2);
    requires box: a >= ap0 && a >= ap1 && a >= ap2;
    requires n2_rnd: r_rnd_abs(a0, p0 * p0) && r_rnd_abs(a1, p1 * p1) && r_rnd_abs(a2, p2 * p2) &&
                     a0 >= 0.0 && a1 >= 0.0 && a2 >= 0.0 && r_rnd(an, a0 + a1) && r_rnd(n2, an + a2);
    requires contact_rnd: r_outside_contact_rnd(m, e2, c, cm, cc, contact2, n2);
    requires lo_rnd: c1 == r_c1 && k == r_k && r_rnd(k1, n2 * c1) && r_rnd(ka, k * a) &&
                     r_rnd_abs(mk, m * ka) && r_rnd(lo, k1 - mk);
    requires test_rnd: r_rnd_abs(Lc, c * dot) && r_rnd_abs(Rb, best * lo) && lo > 0.0 && Lc <= Rb;
    requires signs: r_test_signs(best, Rb, dot, Lc);
    requires ratio_rnd: r_ratio_rnd(dot, m, s, S, D, A1, A, Q, best);
    assigns \nothing;
    ensures ratio: r_orb_ratio_f(n2, S, A, D, Q, Qr, vv) <= best;
 */
static void orb_box_rounded(double p0, double p1, double p2, double ap0, double ap1, double ap2,
                            double a, double a0, double a1, double a2, double an, double m,
                            double n2, double s, double best, double e2, double c, double cm,
                            double cc, double contact2, double c1, double k, double k1,
                            double ka, double mk, double lo, double dot, double Lc, double Rb,
                            double S, double D, double A1, double A, double Q, double Qr,
                            double vv)
{
    contact_rounded(m, e2, c, cm, cc, contact2, n2, s);
    /*@ assert s_cap: s <= 361.0 && s >= 1.9999e-6; */
    distance_lower(s, m, S, D);
    box_norm(p0, p1, p2, ap0, ap1, ap2, a, a0, a1, a2, an, n2, s);
    box_lo_upper(c1, k, m, a, s, n2, k1, ka, mk, lo);
    /*@ assert not_contact: n2 > 0.0 && S >= 1.0e-6 && D >= 1.0e-6; */
    if ((A > 0.0) && (best > 0.0)) {
        /*@ assert a1_pos: A1 > 0.0 && dot > 0.0; */
        dot_from_test(c, dot, best, lo, Lc, Rb);
        box_ratio_le(best, s, m, n2, lo, dot, S, D, A, A1, dot / S);
    }
    /*@ assert zero_best: best == 0.0 ==> A <= 0.0; */
}

/* ---- scan_window's box and seed tests -------------------------------------------------------- *
 * For the window of robot point r and a keypoint h of margin m, every sample i inside the
 * samples' bounding box [lo, hi]:
 *   g2 = the rounded squared gap of xh to the box; each operation is monotone and each gap
 *        component is at most |fl(s_ij - xh_j)|, so g2 <= n2_i, the rounded squared distance
 *        of every sample (mono, applied along both computations: hypothesis box_mono)
 *   alpha_sum (pg_step)                 Sf = fl(...fl(fl(0 + alpha_0) + alpha_1)... + alpha_n)
 *   (alpha_sum * (1 + 2e-6)) / psi      q = fl(fl(Sf c2) / b): b = e.psi (> alpha_sum 1e-9), or
 *                                       b = max(seed_psi, 1e-100) for the seed's (R >= 1e-6 there)
 *   quota + m, squared                  R = fl(q + m), RR = fl(R R)
 *   g2 * (1 - 3e-6)                     gc = fl(g2 c3); skipped when gc >= RR (and R >= PG_TINY)
 *   surface_distance, psi_term          S_i = fl(sqrt(n2_i)), d_i = max(fl(S_i - m), 1e-6),
 *                                       T_i = max(fl(alpha_i / d_i), 0)
 *   pg_window_psi                       P_0 = 0, P_{i+1} = fl(P_i + T_i) (the blocks add their
 *                                       terms in sample order: the same sums)
 * The skipped keypoint's psi P_n is then below b. Sf >= 1e-90 (alpha_sum_floor, from
 * pg_check_window's weight of at least PG_ALPHA_MIN) keeps the sum far from the subnormal range,
 * where the slack 2e-6 of the quotient would not survive its rounding and the seed's floor
 * 1e-100 would not be below every psi. */

/*@ logic real r_c3 = 0.999997000000000024755308913881890475749969482421875;
    // the test passed: fl(g2 c3) >= fl(R R) for R = fl(q + m) >= PG_TINY
    predicate r_box_test_rnd(real c3, real R, real q, real m, real gc, real g2, real RR) =
      c3 == r_c3 && r_rnd(R, q + m) && R >= 1.0e-150 && R <= 1.0e10 &&
      r_rnd(gc, g2 * c3) && r_rnd(RR, R * R) && gc >= RR;
    // each sample's doubles: n2 >= g2 (box_mono), S = fl(sqrt(n2)), D = fl(S - m) (mono at q),
    // d = max(D, 1e-6), the term max(fl(alpha / d), 0)
    predicate r_samples_rnd{L}(double *alpha, double *t, double *n2s, double *ss, double *Ss,
                               double *Ds, double *ds, integer n, real m, real q, real g2) =
      \forall integer k; 0 <= k < n ==>
        n2s[k] >= g2 && ss[k] >= 0.0 && ss[k] * ss[k] == n2s[k] && r_rnd_abs(Ss[k], ss[k]) &&
        (Ss[k] - m >= q ==> Ds[k] >= q) && ds[k] == (Ds[k] < 1.0e-6 ? 1.0e-6 : Ds[k]) &&
        t[k] >= 0.0 && (t[k] == 0.0 || r_rnd_abs(t[k], alpha[k] / ds[k]));
 */

/* The box test's square: S = fl(sqrt(n2)) > q + m for a sample with n2 >= g2. */
/*@ requires c3 == r_c3 && r_rnd(R, x) && R >= 1.0e-150 && R <= 1.0e10;
    requires r_rnd(gc, g2 * c3) && r_rnd(RR, R * R) && gc >= RR;
    requires n2 >= g2 && s >= 0.0 && s * s == n2 && r_rnd_abs(S, s);
    assigns \nothing;
    ensures S > x;
 */
static void root_beyond_box(double c3, double x, double R, double g2, double gc, double RR,
                            double n2, double s, double S)
{
    rnd_pos(R, x);
    /*@ assert x_lo: R <= x * (1.0 + r_u); */
    /*@ assert rr_lo: RR >= (R * R) * (1.0 - r_u); */
    /*@ assert gc_up: gc <= (g2 * c3) * (1.0 + r_u); */
    /*@ assert g2_lo: g2 * c3 >= (R * R) * (1.0 - 2.3e-16); */
    /*@ assert n2_lo: n2 >= (R * (1.0 + 1.4e-6)) * (R * (1.0 + 1.4e-6)); */
    sq_le(R * (1.0 + 1.4e-6), s);
    /*@ assert s_lo: s >= R * (1.0 + 1.4e-6); */
    /*@ assert S_lo: S >= R * (1.0 + 1.39e-6); */
}

/* A term over a distance of at least q: psi_term's max(fl(alpha / d), 0). */
/*@ requires q > 0.0 && d >= q && alpha >= 0.0 && t >= 0.0 && (t == 0.0 || r_rnd_abs(t, alpha / d));
    assigns \nothing;
    ensures t <= (alpha / q) * (1.0 + r_u) + r_eta;
 */
static void term_upper(double q, double d, double alpha, double t)
{
    /*@ assert le: alpha / d <= alpha / q; */
    /*@ assert nonneg: alpha / d >= 0.0; */
}

/* One step of psi's sum: the bound grows by one term and one rounding. */
/*@ requires q > 0.0 && a >= 0.0 && al >= 0.0 && pi >= 0.0 && ti >= 0.0 && i <= 64;
    requires pi <= (a / q) * (1.0 + 2.0 * r_u * (i + 1)) + 2.0 * i * r_eta;
    requires ti <= (al / q) * (1.0 + r_u) + r_eta;
    requires r_rnd(pn, pi + ti);
    assigns \nothing;
    ensures pn >= 0.0;
    ensures pn <= ((a + al) / q) * (1.0 + 2.0 * r_u * (i + 2)) + 2.0 * (i + 1) * r_eta;
 */
static void sum_step(double pi, double ti, double pn, double a, double al, double q, unsigned i)
{
    /*@ assert quot: (a + al) / q == a / q + al / q && a / q >= 0.0 && al / q >= 0.0; */
    /*@ assert s_up: pi + ti <= (a / q + al / q) * (1.0 + 2.0 * r_u * (i + 1)) + (2.0 * i + 1.0) * r_eta; */
    /*@ assert r_up: pn <= (pi + ti) * (1.0 + r_u); */
    /*@ assert k: (1.0 + 2.0 * r_u * (i + 1)) * (1.0 + r_u) <= 1.0 + 2.0 * r_u * (i + 2); */
    /*@ assert e: (2.0 * i + 1.0) * r_eta * (1.0 + r_u) <= 2.0 * (i + 1) * r_eta; */
    /*@ assert x_pos: (a + al) / q >= 0.0; */
    /*@ assert r_up2: pn <= ((a + al) / q) * ((1.0 + 2.0 * r_u * (i + 1)) * (1.0 + r_u)) +
                           (2.0 * i + 1.0) * r_eta * (1.0 + r_u); */
    /*@ assert m: ((a + al) / q) * ((1.0 + 2.0 * r_u * (i + 1)) * (1.0 + r_u)) <=
                  ((a + al) / q) * (1.0 + 2.0 * r_u * (i + 2)); */
}

/* One step of alpha_sum: it keeps 1 - u per addition of its exact value. */
/*@ requires a >= 0.0 && al >= 0.0 && si >= 0.0 && i <= 64;
    requires si >= a * (1.0 - r_u * i) && r_rnd(sn, si + al);
    assigns \nothing;
    ensures sn >= 0.0 && sn >= (a + al) * (1.0 - r_u * (i + 1));
 */
static void add_step(double si, double al, double sn, double a, unsigned i)
{
    /*@ assert lo: sn >= (si + al) * (1.0 - r_u); */
    /*@ assert k: (a * (1.0 - r_u * i) + al) * (1.0 - r_u) >= (a + al) * (1.0 - r_u * (i + 1)); */
}

/* The validator's floor (pg_check_window): a weight of at least PG_ALPHA_MIN, whose double is
 * 1e-6 - 4.5e-23 >= 0.99e-6, keeps the rounded alpha_sum at least 0.99e-6 (1 - u n) > 1e-90. */
/*@ predicate r_alpha_some(double *alpha, integer n) =
      \exists integer j; 0 <= j < n && alpha[j] >= 0.99e-6;
 */
/*@ requires 1 <= n <= 65;
    requires \valid_read(alpha + (0 .. n - 1)) && \valid_read(sq + (0 .. n));
    requires weights: \forall integer k; 0 <= k < n ==> 0.0 <= alpha[k] <= 1.0e6;
    requires some: r_alpha_some(alpha, n);
    requires sums: sq[0] == 0.0 && \forall integer k; 0 <= k < n ==> r_rnd(sq[k + 1], sq[k] + alpha[k]);
    assigns \nothing;
    ensures floor: sq[n] >= 1.0e-90;
 */
static void alpha_sum_floor(const double alpha[], const double sq[], unsigned n)
{
    unsigned i;
    /*@ loop invariant 0 <= i <= n;
        loop invariant sq[i] >= 0.0;
        loop invariant (\exists integer j; 0 <= j < i && alpha[j] >= 0.99e-6) ==>
                       sq[i] >= 0.99e-6 * (1.0 - r_u * i);
        loop assigns i;
        loop variant n - i;
     */
    for (i = 0u; i < n; ++i) {
        /*@ assert lo: sq[i + 1] >= (sq[i] + alpha[i]) * (1.0 - r_u); */
        /*@ assert k: (0.99e-6 * (1.0 - r_u * i)) * (1.0 - r_u) >= 0.99e-6 * (1.0 - r_u * (i + 1)); */
    }
}

/* The rounded sums: P_n (psi) and Q_n (alpha_sum) against the exact sum of the weights out[0]. */
/*@ requires 1 <= n <= 65 && q > 0.0;
    requires \valid_read(alpha + (0 .. n - 1)) && \valid_read(t + (0 .. n - 1)) &&
             \valid_read(p + (0 .. n)) && \valid_read(sq + (0 .. n)) && \valid(out + (0 .. 0));
    requires \separated(out + (0 .. 0), alpha + (0 .. n - 1), t + (0 .. n - 1), p + (0 .. n), sq + (0 .. n));
    requires p[0] == 0.0 && sq[0] == 0.0;
    requires terms: \forall integer k; 0 <= k < n ==> alpha[k] >= 0.0 && t[k] >= 0.0 &&
               t[k] <= (alpha[k] / q) * (1.0 + r_u) + r_eta;
    requires sums: \forall integer k; 0 <= k < n ==>
               r_rnd(p[k + 1], p[k] + t[k]) && r_rnd(sq[k + 1], sq[k] + alpha[k]);
    assigns out[0];
    ensures out[0] >= 0.0;
    ensures psi: p[n] <= (out[0] / q) * (1.0 + 2.0 * r_u * (n + 1)) + 2.0 * n * r_eta;
    ensures alpha_sum: sq[n] >= out[0] * (1.0 - r_u * n);
 */
static void window_sums(const double alpha[], const double t[], const double p[],
                        const double sq[], unsigned n, double q, double out[1])
{
    double a = 0.0;
    unsigned i;
    /*@ loop invariant 0 <= i <= n;
        loop invariant a >= 0.0 && p[i] >= 0.0 && sq[i] >= 0.0;
        loop invariant p[i] <= (a / q) * (1.0 + 2.0 * r_u * (i + 1)) + 2.0 * i * r_eta;
        loop invariant sq[i] >= a * (1.0 - r_u * i);
        loop assigns i, a;
        loop variant n - i;
     */
    for (i = 0u; i < n; ++i) {
        sum_step(p[i], t[i], p[i + 1], a, alpha[i], q, i);
        add_step(sq[i], alpha[i], sq[i + 1], a, i);
        a += alpha[i];
    }
    out[0] = a;
}

/*@ requires x >= 0.0 && k1 <= k2;
    assigns \nothing;
    ensures x * k1 <= x * k2;
 */
static void mul_mono(double x, double k1, double k2) {}

/*@ requires q > 0.0 && x * q <= y * q;
    assigns \nothing;
    ensures x <= y;
 */
static void div_le(double x, double q, double y) {}

/* The quotient's slack covers the sums: P_n < b. */
/*@ requires 1 <= n <= 65 && a >= 0.0 && b >= 1.0e-100 && b <= 1.0e20 && u == r_u;
    requires sf >= 1.0e-90 && sf <= 1.0e8 && sf >= a * (1.0 - r_u * n);
    requires c2 == r_c2 && r_rnd(qn, sf * c2) && r_rnd(q, x) && x * b == qn;
    requires pn <= (a / q) * (1.0 + 2.0 * r_u * (n + 1)) + 2.0 * n * r_eta;
    assigns \nothing;
    ensures q > 0.0 && pn < b;
 */
static void window_final(double a, double sf, double b, double c2, double qn, double x, double q,
                         double pn, unsigned n, double u)
{
    /*@ assert qn_lo: qn >= sf * c2 * (1.0 - r_u) && qn > 0.0; */
    /*@ assert x_pos: x > 0.0 && x >= 1.0e-111; */
    /*@ assert q_lo: q >= x * (1.0 - r_u) && q > 0.0; */
    /*@ assert qb: q * b >= sf * (1.0 + 1.99e-6); */
    mul_mono(a, u * n, 65.0 * u);
    /*@ assert a_up: a * (1.0 - 65.0 * r_u) <= sf; */
    /*@ assert a_up2: a <= sf * (1.0 + 7.3e-15); */
    mul_mono(a, 1.0 + 2.0 * u * (n + 1), 1.0 + 132.0 * u);
    /*@ assert ab: a * (1.0 + 2.0 * r_u * (n + 1)) <= sf * (1.0 + 2.3e-14); */
    quot_mul(a, q);
    /*@ assert aq_q: ((a / q) * (1.0 + 2.0 * r_u * (n + 1))) * q == ((a / q) * q) * (1.0 + 2.0 * r_u * (n + 1)); */
    /*@ assert bq: sf * (1.0 + 2.3e-14) <= (b * (1.0 - 1.9e-6)) * q; */
    div_le((a / q) * (1.0 + 2.0 * u * (n + 1)), q, b * (1.0 - 1.9e-6));
    /*@ assert aq: (a / q) * (1.0 + 2.0 * r_u * (n + 1)) <= b * (1.0 - 1.9e-6); */
    /*@ assert tiny: 2.0 * n * r_eta <= b * 1.0e-7; */
}

/* The quota is positive. */
/*@ requires sf >= 1.0e-90 && 1.0e-100 <= b <= 1.0e20 && c2 == r_c2;
    requires r_rnd(qn, sf * c2) && r_rnd(q, x) && x * b == qn;
    assigns \nothing;
    ensures q > 0.0;
 */
static void window_final_q(double sf, double b, double c2, double qn, double x, double q)
{
    /*@ assert qn_pos: qn > 0.0 && x > 0.0; */
}

/* Every sample of the skipped keypoint is at least q away, and its term at most alpha / q. */
/*@ requires count: 2 <= n <= 65 && 0.0 <= m <= 30.0 && q > 0.0;
    requires \valid_read(alpha + (0 .. n - 1)) && \valid_read(t + (0 .. n - 1)) &&
             \valid_read(n2s + (0 .. n - 1)) && \valid_read(ss + (0 .. n - 1)) &&
             \valid_read(Ss + (0 .. n - 1)) && \valid_read(Ds + (0 .. n - 1)) &&
             \valid_read(ds + (0 .. n - 1));
    requires weights: \forall integer k; 0 <= k < n ==> 0.0 <= alpha[k] <= 1.0e6;
    requires test_rnd: r_box_test_rnd(c3, R, q, m, gc, g2, RR);
    requires samples: r_samples_rnd(alpha, t, n2s, ss, Ss, Ds, ds, n, m, q, g2);
    assigns \nothing;
    ensures far: \forall integer k; 0 <= k < n ==> ds[k] >= q;
    ensures terms: \forall integer k; 0 <= k < n ==>
              alpha[k] >= 0.0 && t[k] >= 0.0 && t[k] <= (alpha[k] / q) * (1.0 + r_u) + r_eta;
 */
static void window_samples(const double alpha[], const double t[], const double n2s[],
                           const double ss[], const double Ss[], const double Ds[],
                           const double ds[], unsigned n, double m, double q, double c3,
                           double R, double g2, double gc, double RR)
{
    unsigned i;
    /*@ loop invariant 0 <= i <= n;
        loop invariant far: \forall integer k; 0 <= k < i ==> ds[k] >= q;
        loop invariant terms: \forall integer k; 0 <= k < i ==>
          alpha[k] >= 0.0 && t[k] >= 0.0 && t[k] <= (alpha[k] / q) * (1.0 + r_u) + r_eta;
        loop assigns i;
        loop variant n - i;
     */
    for (i = 0u; i < n; ++i) {
        root_beyond_box(c3, q + m, R, g2, gc, RR, n2s[i], ss[i], Ss[i]);
        /*@ assert far: Ss[i] - m >= q && Ds[i] >= q && ds[i] >= q; */
        term_upper(q, ds[i], alpha[i], t[i]);
    }
}

/* The lemma: every sample of a keypoint that the box test (or the seed's) skips is at least q
 * away, and its psi P_n is below b. */
/*@ requires count: 2 <= n <= 65 && 0.0 <= m <= 30.0;
    requires \valid_read(alpha + (0 .. n - 1)) && \valid_read(t + (0 .. n - 1)) &&
             \valid_read(p + (0 .. n)) && \valid_read(sq + (0 .. n)) && \valid(out + (0 .. 0)) &&
             \valid_read(n2s + (0 .. n - 1)) && \valid_read(ss + (0 .. n - 1)) &&
             \valid_read(Ss + (0 .. n - 1)) && \valid_read(Ds + (0 .. n - 1)) &&
             \valid_read(ds + (0 .. n - 1));
    requires \separated(out + (0 .. 0), alpha + (0 .. n - 1), t + (0 .. n - 1), p + (0 .. n),
                        sq + (0 .. n), n2s + (0 .. n - 1), ss + (0 .. n - 1), Ss + (0 .. n - 1),
                        Ds + (0 .. n - 1), ds + (0 .. n - 1));
    requires weights: \forall integer k; 0 <= k < n ==> 0.0 <= alpha[k] <= 1.0e6;
    requires alpha_some: r_alpha_some(alpha, n);
    requires alpha_sum: p[0] == 0.0 && sq[0] == 0.0 && sq[n] <= 1.0e8;
    requires unit: u == r_u;
    requires quota_rnd: c2 == r_c2 && 1.0e-100 <= b <= 1.0e20 && r_rnd(qn, sq[n] * c2) &&
                        r_rnd(q, qn / b);
    requires test_rnd: r_box_test_rnd(c3, R, q, m, gc, g2, RR);
    requires samples: r_samples_rnd(alpha, t, n2s, ss, Ss, Ds, ds, n, m, q, g2);
    requires sums: \forall integer k; 0 <= k < n ==>
               r_rnd(p[k + 1], p[k] + t[k]) && r_rnd(sq[k + 1], sq[k] + alpha[k]);
    assigns out[0];
    ensures far: \forall integer k; 0 <= k < n ==> ds[k] >= q;
    ensures psi: p[n] < b;
 */
static void window_skip_rounded(const double alpha[], const double t[], const double p[],
                                const double sq[], const double n2s[], const double ss[],
                                const double Ss[], const double Ds[], const double ds[],
                                unsigned n, double m, double b, double c2, double qn, double q,
                                double c3, double R, double g2, double gc, double RR, double u,
                                double out[1])
{
    alpha_sum_floor(alpha, sq, n);
    quot_mul(qn, b);
    window_final_q(sq[n], b, c2, qn, qn / b, q);
    window_samples(alpha, t, n2s, ss, Ss, Ds, ds, n, m, q, c3, R, g2, gc, RR);
    window_sums(alpha, t, p, sq, n, q, out);
    window_final(out[0], sq[n], b, c2, qn, qn / b, q, p[n], n, u);
}

/* ---- the SSM: ssm_reach and pg_ssm_speed_limit ----------------------------------------------- *
 * ssm_reach (pg_step.c) is the distance beyond which no keypoint of the shared SSM constants can
 * raise gamma_ssm above best; pg_real_skips.c proves it on exact reals. Here on the kernel's
 * doubles: the speed V it is computed for carries E = 1e-9 (a b + a + 701), which absorbs the
 * cancellation in pg_ssm_speed_limit's fl(sqrt(X)) - b (a few roundings of a b + V), and every
 * product and quotient may round below the normal range (r_rnd_abs). */

/*@ requires y > 0.0 && x1 <= x2;
    assigns \nothing;
    ensures x1 / y <= x2 / y;
 */
static void quot_mono(double x1, double y, double x2)
{
    quot_mul(x1, y);
    quot_mul(x2, y);
}

/*@ requires y > 0.0 && q * y == x;
    assigns \nothing;
    ensures x / y == q;
 */
static void quot_as(double x, double y, double q)
{
    quot_mul(x, y);
    /*@ assert e: (x / y) * y == q * y; */
}

/*@ requires y > 0.0 && x >= k * y;
    assigns \nothing;
    ensures x / y >= k;
 */
static void quot_ge(double x, double y, double k)
{
    quot_mul(x, y);
    /*@ assert e: (x / y) * y >= k * y; */
}

/* V = fl(fl(fl(speed om) c) + fl(k9 fl(fl(ab + a) + 701))): at least the needed speed with its
 * slack 1e-6, plus 0.97e-9 (a b + a + 701), whatever rounds below the normal range */
/*@ requires ranges: 0.0 < speed <= 200.0 && 0.0 <= best <= 1.0 && 1.0e-3 <= a <= 1.0e3 &&
                     0.0 <= b <= 1.1e4 && 0.99e-9 <= k9 <= 1.01e-9;
    requires om_rnd: r_rnd(om, 1.0 - best);
    requires p1_rnd: r_rnd_abs(p1, speed * om) && p1 >= 0.0;
    requires p2_rnd: r_rnd_abs(p2, p1 * r_c) && p2 >= 0.0;
    requires ab_rnd: r_rnd_abs(ab, a * b) && ab >= 0.0;
    requires s_rnd: r_rnd(s1, ab + a) && r_rnd(s2, s1 + 701.0);
    requires e_rnd: r_rnd_abs(e, k9 * s2) && r_rnd(v, p2 + e);
    requires unit: u == r_u;
    assigns \nothing;
    ensures lower: v >= speed * (1.0 - best) * (1.0 + 0.999e-6) + 0.97e-9 * (a * b + a + 701.0);
    ensures upper: v <= 250.0 + 1.1e-9 * (a * b);
 */
static void ssm_speed_rounded(double speed, double best, double om, double p1, double p2,
                              double a, double b, double ab, double s1, double s2, double k9,
                              double e, double v, double u)
{
    /*@ assert om_lo: om >= (1.0 - best) * (1.0 - r_u) && om <= (1.0 - best) * (1.0 + r_u); */
    mul_le(speed, (1.0 - best) * (1.0 - u), speed, om);
    /*@ assert p1_lo: p1 >= speed * (1.0 - best) * (1.0 - r_u) * (1.0 - r_u) - r_eta; */
    /*@ assert v0_pos: speed * (1.0 - best) >= 0.0; */
    /*@ assert p1_lo2: p1 >= (speed * (1.0 - best)) * ((1.0 - r_u) * (1.0 - r_u)) - r_eta; */
    /*@ assert p1c: p1 * r_c >= ((speed * (1.0 - best)) * ((1.0 - r_u) * (1.0 - r_u)) - r_eta) * r_c; */
    /*@ assert p2_lo0: p2 >= (p1 * r_c) * (1.0 - r_u) - r_eta; */
    /*@ assert p2_lo1: p2 >= (speed * (1.0 - best)) * (((1.0 - r_u) * (1.0 - r_u)) * r_c * (1.0 - r_u)) - 3.0 * r_eta; */
    /*@ assert k: ((1.0 - r_u) * (1.0 - r_u)) * r_c * (1.0 - r_u) >= 1.0 + 0.9995e-6; */
    mul_mono(speed * (1.0 - best), 1.0 + 0.9995e-6, ((1.0 - u) * (1.0 - u)) * (1.0 + 1.0e-6 - 8.3e-17) * (1.0 - u));
    /*@ assert p2_lo: p2 >= speed * (1.0 - best) * (1.0 + 0.9995e-6) - 3.0 * r_eta; */
    /*@ assert ab_lo: ab >= a * b * (1.0 - r_u) - r_eta; */
    /*@ assert s2_lo: s2 >= (a * b + a + 701.0) * (1.0 - 3.0 * r_u) - r_eta; */
    /*@ assert e_lo: e >= 0.98e-9 * (a * b + a + 701.0); */
    mul_le(speed, 1.0 - best, 200.0, 1.0);
    /*@ assert p2_up: p2 <= 201.0; */
    /*@ assert e_up: e <= 1.02e-9 * (a * b + a + 701.0) + r_eta; */
}

/* ssm_reach's value R = fl(fl(fl(fl(V V) / (2a)) + fl(b V)) + c) (1 + PG_SLACK)) against the
 * protective separation S_p(V) = a w^2 / 2 + a b w + c of V = a w: R >= S_p(V) (1 + 0.999e-6) */
/*@ requires ranges: 1.0e-3 <= a <= 1.0e3 && 0.0 <= b <= 1.1e4 && 0.0 <= c <= 200.0 &&
                     6.0e-7 <= v <= 300.0;
    requires w_def: w * a == v;
    requires vv_rnd: r_rnd_abs(vv, v * v) && vv >= 0.0;
    requires q1_rnd: r_rnd_abs(q1, vv / (2.0 * a)) && q1 >= 0.0;
    requires bv_rnd: r_rnd_abs(bv, b * v) && bv >= 0.0;
    requires t_rnd: r_rnd(t1, q1 + bv) && r_rnd(t2, t1 + c);
    requires r_rnd: r_rnd_abs(r, t2 * r_c);
    requires units: u == r_u && eta == r_eta;
    assigns \nothing;
    ensures reach: r >= (a * w * w / 2.0 + a * b * w + c) * (1.0 + 0.999e-6);
 */
static void ssm_reach_value(double a, double b, double c, double v, double w, double vv,
                            double q1, double bv, double t1, double t2, double r, double u,
                            double eta)
{
    /*@ assert w_pos: w >= 6.0e-10; */
    quot_as(v * v, 2.0 * a, a * w * w / 2.0);
    /*@ assert half: (v * v) / (2.0 * a) == a * w * w / 2.0; */
    /*@ assert vv_lo: vv >= v * v * (1.0 - r_u) - r_eta; */
    /*@ assert vv_w: vv >= ((a * w * w / 2.0) * (1.0 - r_u) - 500.0 * r_eta) * (2.0 * a); */
    quot_ge(vv, 2.0 * a, (a * w * w / 2.0) * (1.0 - u) - 500.0 * eta);
    /*@ assert q1_lo: q1 >= (a * w * w / 2.0) * (1.0 - 2.0 * r_u) - 1.0e3 * r_eta; */
    /*@ assert bv_lo: bv >= a * b * w * (1.0 - r_u) - r_eta; */
    /*@ assert t2_lo: t2 >= (a * w * w / 2.0 + a * b * w + c) * (1.0 - 4.0 * r_u) - 1.1e3 * r_eta; */
    /*@ assert sp_lo: a * w * w / 2.0 >= 1.8e-22; */
    /*@ assert r_lo: r >= t2 * r_c * (1.0 - r_u) - r_eta; */
}

/* pg_ssm_speed_limit at a distance d >= S_p(V) (1 + 0.999e-6), V = a w: the computed limit is at
 * least V less a few roundings of a b + V (the cancellation in fl(sqrt(X)) - b), which the
 * kernel's E = 1e-9 (a b + a + 701) in V absorbs */
/*@ requires ranges: 1.0e-3 <= a <= 1.0e3 && 0.0 <= b <= 1.1e4 && 0.0 <= c <= 200.0 &&
                     v >= 0.97e-9 * (a * b + a + 701.0) && v <= 300.0;
    requires w_def: w * a == v;
    requires far: d >= (a * w * w / 2.0 + a * b * w + c) * (1.0 + 0.999e-6);
    requires sl_rnd: r_rnd(sl, d - c);
    requires bb_rnd: r_rnd_abs(bb, b * b) && bb >= 0.0;
    requires qa_rnd: r_rnd_abs(qa, (2.0 * sl) / a);
    requires x_rnd: r_rnd(x2, bb + qa) && x >= 0.0 && x * x == x2;
    requires rt_rnd: r_rnd_abs(rt, x) && r_rnd(rb, rt - b) && r_rnd_abs(lv, a * rb);
    requires units: u == r_u;
    assigns \nothing;
    ensures branch: sl > 0.0;
    ensures limit: lv >= v * (1.0 - 5.0 * r_u) - 3.0 * r_u * (a * b) - 1.1e3 * r_eta;
 */
static void ssm_limit_rounded(double a, double b, double c, double v, double w, double d,
                              double sl, double bb, double qa, double x2, double x, double rt,
                              double rb, double lv, double u)
{
    /*@ assert w_lo: a * (w - 0.97e-9 * b - 0.97e-9) >= 0.97e-9 * 701.0; */
    /*@ assert w_lo2: w >= 0.97e-9 * b + 0.97e-9 && w > 6.0e-10 && w <= 3.0e5; */
    /*@ assert dc: d - c >= a * (w * w / 2.0 + b * w + 0.999e-6 * (w * w / 2.0)); */
    /*@ assert sl_lo: sl >= a * (w * w / 2.0 + b * w + 0.999e-6 * (w * w / 2.0)) * (1.0 - r_u) && sl > 0.0; */
    quot_ge(2.0 * sl, a, 2.0 * (w * w / 2.0 + b * w + 0.999e-6 * (w * w / 2.0)) * (1.0 - u));
    /*@ assert qa_lo: qa >= 2.0 * (w * w / 2.0 + b * w + 0.999e-6 * (w * w / 2.0)) * ((1.0 - r_u) * (1.0 - r_u)) - r_eta; */
    /*@ assert x2_lo0: x2 >= (b * b + 2.0 * (w * w / 2.0 + b * w + 0.999e-6 * (w * w / 2.0))) * ((1.0 - r_u) * (1.0 - r_u) * (1.0 - r_u)) - 2.0 * r_eta; */
    /*@ assert ident: b * b + 2.0 * (w * w / 2.0 + b * w + 0.999e-6 * (w * w / 2.0)) == (b + w) * (b + w) + 0.999e-6 * (w * w); */
    /*@ assert x2_lo: x2 >= ((b + w) * (b + w)) * ((1.0 - r_u) * (1.0 - r_u) * (1.0 - r_u)); */
    /*@ assert k: (1.0 - 2.0 * r_u) * (1.0 - 2.0 * r_u) <= (1.0 - r_u) * (1.0 - r_u) * (1.0 - r_u); */
    /*@ assert y2: ((b + w) * (1.0 - 2.0 * r_u)) * ((b + w) * (1.0 - 2.0 * r_u)) <= x * x; */
    sq_le((b + w) * (1.0 - 2.0 * u), x);
    /*@ assert rt_lo: rt >= (b + w) * (1.0 - 3.0 * r_u) - r_eta; */
    /*@ assert d_lo: rt - b >= w * (1.0 - 3.0 * r_u) - 3.0 * r_u * b - r_eta && rt - b > 0.0; */
    /*@ assert rb_lo: rb >= (w * (1.0 - 3.0 * r_u) - 3.0 * r_u * b - r_eta) * (1.0 - r_u); */
    mul_le(a, (w * (1.0 - 3.0 * u) - 3.0 * u * b - 1.0e-323) * (1.0 - u), a, rb);
    /*@ assert lv_lo: lv >= (a * w * (1.0 - 3.0 * r_u) - 3.0 * r_u * (a * b) - a * r_eta) * ((1.0 - r_u) * (1.0 - r_u)) - r_eta; */
}

/* The SSM gamma of a limit lv >= speed (1 - best) (1 + 0.998e-6) + 6e-7: the share
 * g = clamp(fl(1 - fl(lv / speed)), 0, 1) is at most best. A quotient that overflows is +inf,
 * whose gamma is 0; rounding is monotone and leaves the double best alone (mono). */
/*@ requires ranges: 0.0 < speed <= 200.0 && 0.0 <= best <= 1.0;
    requires limit: l >= speed * (1.0 - best) * (1.0 + 0.998e-6) + 6.0e-7;
    requires q_rnd: r_rnd_abs(q, l / speed);
    requires g_mono: 1.0 - q <= best ==> g1 <= best;
    assigns \nothing;
    ensures gamma: r_clamp(g1, 0.0, 1.0) <= best;
 */
static void ssm_gamma_rounded(double speed, double best, double l, double q, double g1)
{
    quot_ge(l, speed, (1.0 - best) * (1.0 + 0.998e-6) + 3.0e-9);
    /*@ assert q_lo: q >= ((1.0 - best) * (1.0 + 0.998e-6) + 3.0e-9) * (1.0 - r_u) - r_eta; */
    /*@ assert q_ge: q >= 1.0 - best; */
}

/* The lemma: a keypoint of the shared SSM constants whose computed surface distance d is at
 * least ssm_reach's computed R has a computed gamma_ssm of at most best. The doubles:
 *   ssm_terms(cfg)                      a, b = fl(T_r + fl(v_h / a)), c (the same doubles
 *                                       pg_ssm_speed_limit computes for cfg->ssm_human_speed)
 *   1.0 - best                          om = fl(1 - best)
 *   (speed * om) * (1.0 + PG_SLACK)     p1 = fl(speed om), p2 = fl(p1 r_c)
 *   1.0e-9 * ((a * b) + a + 701.0)      ab = fl(a b), s1 = fl(ab + a), s2 = fl(s1 + 701),
 *                                       e = fl(k9 s2), k9 the double 1e-9 (taken as any
 *                                       value in [0.99e-9, 1.01e-9])
 *   v = p2 + e                          v = fl(p2 + e)
 *   (((v * v) / (2 a)) + (b * v) + c) * (1.0 + PG_SLACK)
 *                                       vv = fl(v v), q1 = fl(vv / 2a), bv = fl(b v),
 *                                       t1 = fl(q1 + bv), t2 = fl(t1 + c), R = fl(t2 r_c)
 *   pg_ssm_speed_limit(cfg, d, v_h)     sl = fl(d - c); for sl > 0: bb = fl(b b),
 *                                       qa = fl(fl(2 sl) / a) (2 sl exact), x2 = fl(bb + qa),
 *                                       rt = fl(sqrt(x2)), rb = fl(rt - b), lv = fl(a rb),
 *                                       the limit max(lv, 0)
 *   pg_clamp(1.0 - (limit / speed), 0, 1)  q = fl(lim / speed), g1 = fl(1 - q)
 * Inputs as checked: a in [1e-3, 1e3], T_r, v_h in [0, 10] (so b <= 1.1e4), c <= 200, a robot
 * speed in (0, 200] (|v_i| <= 100), best in [0, 1]. */
/*@ requires ranges: 0.0 < speed <= 200.0 && 0.0 <= best <= 1.0 && 1.0e-3 <= a <= 1.0e3 &&
                     0.0 <= b <= 1.1e4 && 0.0 <= c <= 200.0 && 0.99e-9 <= k9 <= 1.01e-9;
    requires v_rnd: r_rnd(om, 1.0 - best) && r_rnd_abs(p1, speed * om) && p1 >= 0.0 &&
                    r_rnd_abs(p2, p1 * r_c) && p2 >= 0.0 && r_rnd_abs(ab, a * b) && ab >= 0.0 &&
                    r_rnd(s1, ab + a) && r_rnd(s2, s1 + 701.0) && r_rnd_abs(e, k9 * s2) &&
                    r_rnd(v, p2 + e);
    requires r_rnd: r_rnd_abs(vv, v * v) && vv >= 0.0 && r_rnd_abs(q1, vv / (2.0 * a)) &&
                    q1 >= 0.0 && r_rnd_abs(bv, b * v) && bv >= 0.0 && r_rnd(t1, q1 + bv) &&
                    r_rnd(t2, t1 + c) && r_rnd_abs(R, t2 * r_c);
    requires beyond: d >= R;
    requires l_rnd: r_rnd(sl, d - c) && r_rnd_abs(bb, b * b) && bb >= 0.0 &&
                    r_rnd_abs(qa, (2.0 * sl) / a) && r_rnd(x2, bb + qa) && x >= 0.0 &&
                    x * x == x2 && r_rnd_abs(rt, x) && r_rnd(rb, rt - b) && r_rnd_abs(lv, a * rb);
    requires lim_def: lim == (sl > 0.0 ? (lv > 0.0 ? lv : 0.0) : 0.0);
    requires g_rnd: r_rnd_abs(q, lim / speed) && (1.0 - q <= best ==> g1 <= best);
    requires units: u == r_u && eta == r_eta;
    assigns \nothing;
    ensures gamma: r_clamp(g1, 0.0, 1.0) <= best;
 */
static void ssm_reach_rounded(double speed, double best, double a, double b, double c,
                              double k9, double om, double p1, double p2, double ab, double s1,
                              double s2, double e, double v, double vv, double q1, double bv,
                              double t1, double t2, double R, double d, double sl, double bb,
                              double qa, double x2, double x, double rt, double rb, double lv,
                              double lim, double q, double g1, double u, double eta)
{
    ssm_speed_rounded(speed, best, om, p1, p2, a, b, ab, s1, s2, k9, e, v, u);
    /*@ assert v_up: v <= 300.0; */
    quot_mul(v, a);
    ssm_reach_value(a, b, c, v, v / a, vv, q1, bv, t1, t2, R, u, eta);
    ssm_limit_rounded(a, b, c, v, v / a, d, sl, bb, qa, x2, x, rt, rb, lv, u);
    /*@ assert lim_lo: lim >= v * (1.0 - 5.0 * r_u) - 3.0 * r_u * (a * b) - 1.1e3 * r_eta; */
    /*@ assert lim_need: lim >= speed * (1.0 - best) * (1.0 + 0.998e-6) + 6.0e-7; */
    ssm_gamma_rounded(speed, best, lim, q, g1);
}

/* pg_ssm_speed_limit's computed limit, and the gamma of it, are monotone in the distance: for
 * doubles d1 <= d2 (the doubles of each evaluation as in ssm_reach_rounded, bb shared) the
 * limit at d1 is at most the one at d2, and its gamma at least as large. Each rounding is
 * monotone (mono: x <= y gives fl(x) <= fl(y), each instance written out). */
/*@ requires ranges: 1.0e-3 <= a <= 1.0e3 && 0.0 <= b && speed > 0.0 && d1 <= d2;
    requires sl_mono: d1 - c <= d2 - c ==> sl1 <= sl2;
    requires qa_mono: (2.0 * sl1) / a <= (2.0 * sl2) / a ==> qa1 <= qa2;
    requires x2_mono: bb + qa1 <= bb + qa2 ==> x21 <= x22;
    requires roots: x1 >= 0.0 && x1 * x1 == x21 && x2 >= 0.0 && x2 * x2 == x22;
    requires rt_mono: x1 <= x2 ==> rt1 <= rt2;
    requires rb_mono: rt1 - b <= rt2 - b ==> rb1 <= rb2;
    requires lv_mono: a * rb1 <= a * rb2 ==> lv1 <= lv2;
    requires lim_def: lim1 == (sl1 > 0.0 ? (lv1 > 0.0 ? lv1 : 0.0) : 0.0) &&
                      lim2 == (sl2 > 0.0 ? (lv2 > 0.0 ? lv2 : 0.0) : 0.0);
    requires q_mono: lim1 / speed <= lim2 / speed ==> q1 <= q2;
    requires g_mono: 1.0 - q2 <= 1.0 - q1 ==> g2 <= g1;
    assigns \nothing;
    ensures limit: lim1 <= lim2;
    ensures gamma: r_clamp(g2, 0.0, 1.0) <= r_clamp(g1, 0.0, 1.0);
 */
static void ssm_limit_monotone_rounded(double a, double b, double c, double bb, double speed,
                                       double d1, double sl1, double qa1, double x21, double x1,
                                       double rt1, double rb1, double lv1, double lim1,
                                       double q1, double g1, double d2, double sl2, double qa2,
                                       double x22, double x2, double rt2, double rb2, double lv2,
                                       double lim2, double q2, double g2)
{
    quot_mono(2.0 * sl1, a, 2.0 * sl2);
    if (sl1 > 0.0) {
        /*@ assert x2s: x21 <= x22; */
        sq_le(x1, x2);
        /*@ assert lv: lv1 <= lv2; */
    }
    quot_mono(lim1, speed, lim2);
}
