/* proofs/real/pg_real_skips.c: the soundness of the scan's skip tests (kernel/src/pg_step.c) on
 * the real-number model, for WP (make proofs-wp-real-skips). Never compiled: the functions are
 * lemma functions. Each one's contract is a lemma over all reals (a double is a real number on
 * the Typed+real model); its body instantiates the lemmas it rests on by calling them, which
 * keeps every goal free of quantifiers, where cvc5 and z3 decide the nonlinear arithmetic.
 *
 * NOT FLOAT EVIDENCE. The quantities are those the scan computes, taken as exact reals: n2 =
 * |p|^2 for the offset p = xh - x, np = |p| (np >= 0, np^2 = n2), dot = v.p, vv = v.v, m the
 * keypoint's margin, best the running extreme; the slack constants are the decimal values of
 * the source (1e-6 exactly; the kernel uses their doubles). r_orb_ratio restates pg_orb_ratio
 * (kernel/src/pg_orb.c) branch for branch and clamp for clamp. What the slack must absorb in
 * doubles (relative rounding of about 1e-16 per operation against 1e-6) is argued in pg_step.c's
 * comments and tested (make kernel-equiv: every output bit-identical to evaluating every pair),
 * not proved.
 *
 * Proved here (each skip test, if it skips a pair, leaves that pair unable to change the extreme
 * it was tested against):
 *   orb_sum_bound      orb_may_exceed's first test: 2 (1 + 2e-6) dot <= best (n2 - m^2) outside
 *                      the contact sphere gives a ratio <= best (|p| (|p| - m) >= (n2 - m^2) / 2);
 *   orb_box_bound      its second test, with a = max |p_i|: |p| <= 1.7320526 a, and
 *                      (1 + 1e-6) dot <= best (n2 (1 - 1e-6) - m 1.7320526 a) gives ratio <= best;
 *   maybe_closer_sound maybe_closer returning 0 (t + m <= 0, or n2 > ((t + m)(1 + 1e-6))^2 with
 *                      t + m >= 1e-150): the surface distance |p| - m, and pair_distance's clamp
 *                      of it, are >= t;
 *   orb_reach_sound    point_reach's orb_reach = clamp(|v| (1 + 2e-6) / best, 2e-6, 1e9): a pair
 *                      at surface distance >= orb_reach has ratio <= best (Cauchy-Schwarz,
 *                      v.p <= |v| |p|, proved from Lagrange's identity);
 *   far_sound          scan_point's far2 test: n2 > ((T + mm)(1 + 1e-6))^2 with the margin
 *                      m <= mm gives |p| - m > T, for T = max(reach, orb_reach);
 *   window_sample_sound, psi_sum_sound, window_skip_sound
 *                      scan_window's box test: a keypoint at squared gap g2 from the samples'
 *                      bounding box with g2 (1 - 3e-6) >= (quota + m)^2 has every sample's
 *                      surface distance >= quota; then psi = sum alpha_i / d_i <= S / quota
 *                      (the sum, by a loop over the samples) and, for quota = S (1 + 2e-6) /
 *                      best, psi < best;
 *   ssm_reach_sound    ssm_reach: for V = speed (1 - best) (1 + 1e-6) + E (E >= 0) a pair of the
 *                      shared SSM constants at surface distance d >= S_p(V) (1 + 1e-6) has an SSM
 *                      limit L(d) >= L(S_p(V)) = V (the root, and L non-decreasing:
 *                      ssm_at_sp, ssm_monotone), so its gamma_ssm is <= best; ssm_monotone is
 *                      also why the scan keeps only the smallest such distance (d_common).
 * Not here: ssm_pair_reach (it only finds which pair to report for gamma_ssm); and the scan's
 * bookkeeping (every evaluated pair enters the extreme, the extremes only grow, a threshold
 * computed for an earlier extreme is only more conservative), which pg_real_scan.c proves on
 * exact reals from these lemmas. The same run checks that broken copies of the tests are NOT
 * proved (proofs/real/check_broken.py). */

#include "pg_real_common.h"

/* pg_orb_ratio on reals: norm_p = clamp(|p|, 0, 1e3), approach = clamp(dot / norm_p, -1e3, 1e3),
 * contact (n2 <= 0 or norm_p < 1e-6) -> 1e9 if moving else 0; receding -> clamp(approach /
 * norm_p, -1e10, 0); d = norm_p - m < 1e-6 -> 1e9; else min(approach / d, 1e9). r_norm: np is
 * |p|, at most 1e3 (checked positions are within 200 sqrt(3) m of each other). */
/*@ logic real r_approach(real np, real dot) = r_clamp(dot / r_clamp(np, 0.0, 1.0e3), -1.0e3, 1.0e3);
    logic real r_orb_ratio(real n2, real np, real dot, real m, real vv) =
      (n2 <= 0.0 || r_clamp(np, 0.0, 1.0e3) < 1.0e-6) ? (vv > 0.0 ? 1.0e9 : 0.0) :
      (r_approach(np, dot) <= 0.0 ?
         r_clamp(r_approach(np, dot) / r_clamp(np, 0.0, 1.0e3), -1.0e10, 0.0) :
       (r_clamp(np, 0.0, 1.0e3) - m < 1.0e-6 ? 1.0e9 :
         r_min(r_approach(np, dot) / (r_clamp(np, 0.0, 1.0e3) - m), 1.0e9)));
    predicate r_norm(real n2, real np) = np >= 0.0 && np * np == n2 && np <= 1.0e3;
    predicate r_outside_contact(real n2, real m) =
      n2 > ((m + 2.0 * 1.0e-6) * (1.0 + 1.0e-6)) * ((m + 2.0 * 1.0e-6) * (1.0 + 1.0e-6));
 */

/* ---- quotients and the orb ratio; orb_may_exceed, first test ------------------------------ */

/*@ requires r_norm(n2, np) && 0.0 <= m && r_outside_contact(n2, m);
    assigns \nothing;
    ensures np - m >= 2.0e-6 && np > 0.0 && np * (np - m) > 0.0;
 */
static void contact_out(double n2, double np, double m) {}

/*@ requires w > 0.0 && a <= k * w;
    assigns \nothing;
    ensures a / w <= k;
 */
static void quot_le(double a, double w, double k) {}

/*@ requires w > 0.0 && a <= b;
    assigns \nothing;
    ensures a / w <= b / w;
 */
static void quot_num_mono(double a, double b, double w) {}

/*@ requires b > 0.0 && c > 0.0;
    assigns \nothing;
    ensures (a / b) / c == a / (b * c);
 */
static void quot_quot(double a, double b, double c) {}

/*@ requires 0.0 < np <= 1.0e3;
    assigns \nothing;
    ensures dot > 0.0 ==> 0.0 < r_approach(np, dot) <= dot / np;
    ensures dot <= 0.0 ==> r_approach(np, dot) <= 0.0;
 */
static void approach_bounds(double np, double dot) {}

/*@ requires r_norm(n2, np) && 0.0 <= m && np - m >= 2.0e-6;
    assigns \nothing;
    ensures dot > 0.0 ==> r_orb_ratio(n2, np, dot, m, vv) <= r_approach(np, dot) / (np - m);
    ensures dot <= 0.0 ==> r_orb_ratio(n2, np, dot, m, vv) <= 0.0;
 */
static void ratio_cases(double n2, double np, double dot, double m, double vv)
{
    approach_bounds(np, dot);
}

/*@ requires r_norm(n2, np) && 0.0 <= m && np - m >= 2.0e-6;
    assigns \nothing;
    ensures r_orb_ratio(n2, np, dot, m, vv) <= (dot <= 0.0 ? 0.0 : dot / (np * (np - m)));
 */
static void ratio_far(double n2, double np, double dot, double m, double vv)
{
    ratio_cases(n2, np, dot, m, vv);
    approach_bounds(np, dot);
    if (dot > 0.0) {
        double ap = dot / np;
        if (ap > 1.0e3) {
            ap = 1.0e3;
        }
        /*@ assert ap: ap == r_approach(np, dot); */
        quot_num_mono(ap, dot / np, np - m);
        quot_quot(dot, np, np - m);
    }
}

/*@ requires r_norm(n2, np) && 0.0 <= m && best >= 0.0 && r_outside_contact(n2, m);
    requires (2.0 + 4.0 * 1.0e-6) * dot <= best * (n2 - m * m);
    assigns \nothing;
    ensures r_orb_ratio(n2, np, dot, m, vv) <= best;
 */
static void orb_sum_bound(double n2, double np, double dot, double m, double best, double vv)
{
    contact_out(n2, np, m);
    /*@ assert am_gm: 2.0 * (np * (np - m)) >= np * np - m * m; */
    /*@ assert prod: dot > 0.0 ==> dot <= best * (np * (np - m)); */
    if (dot > 0.0) {
        quot_le(dot, np * (np - m), best);
    }
    ratio_far(n2, np, dot, m, vv);
}

/* ---- orb_may_exceed, second test ---------------------------------------------------------- */
/*@ requires np >= 0.0 && np * np == p0 * p0 + p1 * p1 + p2 * p2;
    requires -a <= p0 <= a && -a <= p1 <= a && -a <= p2 <= a;
    assigns \nothing;
    ensures np <= 1.7320526 * a;
 */
static void norm_box(double p0, double p1, double p2, double np, double a)
{
    /*@ assert three: np * np <= 3.0 * (a * a); */
    /*@ assert sq: np * np <= (1.7320526 * a) * (1.7320526 * a); */
}

/*@ requires r_norm(n2, np) && 0.0 <= m && best >= 0.0 && r_outside_contact(n2, m);
    requires n2 == p0 * p0 + p1 * p1 + p2 * p2;
    requires -a <= p0 <= a && -a <= p1 <= a && -a <= p2 <= a;
    requires n2 * (1.0 - 1.0e-6) - m * (1.7320526 * a) > 0.0;
    requires (1.0 + 1.0e-6) * dot <= best * (n2 * (1.0 - 1.0e-6) - m * (1.7320526 * a));
    assigns \nothing;
    ensures r_orb_ratio(n2, np, dot, m, vv) <= best;
 */
static void orb_box_bound(double p0, double p1, double p2, double n2, double np, double a,
                          double dot, double m, double best, double vv)
{
    contact_out(n2, np, m);
    norm_box(p0, p1, p2, np, a);
    /*@ assert m_np: m * np <= m * (1.7320526 * a); */
    /*@ assert lo_le: n2 * (1.0 - 1.0e-6) - m * (1.7320526 * a) <= np * (np - m); */
    /*@ assert prod: dot > 0.0 ==> dot <= best * (np * (np - m)); */
    if (dot > 0.0) {
        quot_le(dot, np * (np - m), best);
    }
    ratio_far(n2, np, dot, m, vv);
}

/* ---- maybe_closer ---------------------------------------------------------------------------- */
/*@ requires r_norm(n2, np) && m >= 0.0;
    requires t + m <= 0.0 ||
             (t + m >= 1.0e-150 && n2 > ((t + m) * (1.0 + 1.0e-6)) * ((t + m) * (1.0 + 1.0e-6)));
    assigns \nothing;
    ensures np - m >= t && r_clamp(np - m, -1.0e3, 1.0e3) >= t;
 */
static void maybe_closer_sound(double n2, double np, double m, double t)
{
    /*@ assert w: t + m > 0.0 ==> np > (t + m) * (1.0 + 1.0e-6); */
}

/* ---- point_reach's orb_reach -------------------------------------------------------------- */
/*@ requires a == c && b == d;
    assigns \nothing;
    ensures a * b == c * d;
 */
static void mul_eq(double a, double b, double c, double d) {}

/*@ requires vv == v0 * v0 + v1 * v1 + v2 * v2 && n2 == p0 * p0 + p1 * p1 + p2 * p2;
    requires dot == v0 * p0 + v1 * p1 + v2 * p2;
    requires speed >= 0.0 && speed * speed == vv && np >= 0.0 && np * np == n2;
    assigns \nothing;
    ensures dot <= speed * np;
 */
static void cauchy_schwarz(double v0, double v1, double v2, double p0, double p1, double p2,
                           double vv, double n2, double dot, double speed, double np)
{
    /*@ assert lagrange: (v0 * p0 + v1 * p1 + v2 * p2) * (v0 * p0 + v1 * p1 + v2 * p2) <=
          (v0 * v0 + v1 * v1 + v2 * v2) * (p0 * p0 + p1 * p1 + p2 * p2); */
    mul_eq(speed * speed, np * np, vv, n2);
    mul_eq(vv, n2, (v0 * v0) + (v1 * v1) + (v2 * v2), (p0 * p0) + (p1 * p1) + (p2 * p2));
    /*@ assert factors: (speed * speed) * (np * np) ==
          (v0 * v0 + v1 * v1 + v2 * v2) * (p0 * p0 + p1 * p1 + p2 * p2); */
    /*@ assert prod: (speed * np) * (speed * np) == (speed * speed) * (np * np); */
    /*@ assert sq: dot * dot <= (speed * np) * (speed * np); */
}

/*@ requires a >= 0.0 && 0.0 < b <= c;
    assigns \nothing;
    ensures a / c <= a / b;
 */
static void quot_den_mono(double a, double b, double c) {}

/*@ requires b > 0.0;
    assigns \nothing;
    ensures (a * b) / b == a;
 */
static void quot_self(double a, double b) {}

/*@ requires a > 0.0 && b > 0.0;
    assigns \nothing;
    ensures (a * (1.0 + 2.0 * 1.0e-6)) / b > 0.0;
    ensures a / ((a * (1.0 + 2.0 * 1.0e-6)) / b) <= b;
    ensures a / ((a * (1.0 + 2.0 * 1.0e-6)) / b) <= b / (1.0 + 2.0 * 1.0e-6);
 */
static void quot_scaled(double a, double b) {}

/*@ requires speed >= 1.0e-150 && best >= 1.0e-150;
    requires reach == r_clamp((speed * (1.0 + 2.0 * 1.0e-6)) / best, 2.0e-6, 1.0e9);
    requires reach <= 1.0e3;
    assigns \nothing;
    ensures speed / reach <= best;
 */
static void reach_quot(double speed, double best, double reach)
{
    quot_scaled(speed, best);
    /*@ assert above: reach >= (speed * (1.0 + 2.0 * 1.0e-6)) / best; */
    /*@ assert mono: speed / reach <= speed / ((speed * (1.0 + 2.0 * 1.0e-6)) / best); */
}

/*@ requires r_norm(n2, np) && n2 == p0 * p0 + p1 * p1 + p2 * p2;
    requires dot == v0 * p0 + v1 * p1 + v2 * p2 && vv == v0 * v0 + v1 * v1 + v2 * v2;
    requires speed >= 1.0e-150 && speed * speed == vv;
    requires m >= 0.0 && best >= 1.0e-150;
    requires reach == r_clamp((speed * (1.0 + 2.0 * 1.0e-6)) / best, 2.0e-6, 1.0e9);
    requires np - m >= reach;
    assigns \nothing;
    ensures r_orb_ratio(n2, np, dot, m, vv) <= best;
 */
static void orb_reach_sound(double v0, double v1, double v2, double p0, double p1, double p2,
                            double n2, double np, double dot, double vv, double speed, double m,
                            double best, double reach)
{
    /*@ assert reach_lo: reach >= 2.0e-6 && reach <= 1.0e3; */
    ratio_far(n2, np, dot, m, vv);
    if (dot > 0.0) {
        cauchy_schwarz(v0, v1, v2, p0, p1, p2, vv, n2, dot, speed, np);
        /*@ assert np_pos: np > 0.0 && np - m > 0.0 && np * (np - m) > 0.0; */
        quot_num_mono(dot, speed * np, np * (np - m));
        quot_quot(speed * np, np, np - m);
        quot_self(speed, np);
        quot_den_mono(speed, reach, np - m);
        reach_quot(speed, best, reach);
    }
}

/* ---- scan_point's far2 ------------------------------------------------------------------------ */
/*@ requires np >= 0.0 && np * np == n2 && 0.0 <= m <= mm;
    requires n2 > ((t + mm) * (1.0 + 1.0e-6)) * ((t + mm) * (1.0 + 1.0e-6));
    assigns \nothing;
    ensures np - m > t;
 */
static void far_sound(double n2, double np, double m, double mm, double t)
{
    /*@ assert w: t + mm >= 0.0 ==> np > (t + mm) * (1.0 + 1.0e-6); */
}

/* ---- scan_window's box and seed tests --------------------------------------------------------- */
/*@ requires w > 0.0 && psi <= s / w;
    assigns \nothing;
    ensures psi + a / w <= (s + a) / w;
 */
static void quot_add(double psi, double s, double a, double w) {}

/*@ logic real r_max(real a, real b) = a < b ? b : a;
    logic real r_gap(real lo, real hi, real x) = r_max(r_max(lo - x, x - hi), 0.0);
 */

/*@ requires lo <= s <= hi;
    assigns \nothing;
    ensures 0.0 <= r_gap(lo, hi, x) && r_gap(lo, hi, x) * r_gap(lo, hi, x) <= (s - x) * (s - x);
 */
static void gap_le(double lo, double hi, double s, double x) {}

/*@ requires lo0 <= s0 <= hi0 && lo1 <= s1 <= hi1 && lo2 <= s2 <= hi2;
    requires g2 == r_gap(lo0, hi0, x0) * r_gap(lo0, hi0, x0) + r_gap(lo1, hi1, x1) * r_gap(lo1, hi1, x1) +
                   r_gap(lo2, hi2, x2) * r_gap(lo2, hi2, x2);
    requires ds >= 0.0 && ds * ds == (s0 - x0) * (s0 - x0) + (s1 - x1) * (s1 - x1) + (s2 - x2) * (s2 - x2);
    requires m >= 0.0 && quota > 0.0;
    requires g2 * (1.0 - 3.0 * 1.0e-6) >= (quota + m) * (quota + m);
    assigns \nothing;
    ensures ds - m >= quota && r_max(ds - m, 1.0e-6) >= quota;
 */
static void window_sample_sound(double s0, double s1, double s2, double x0, double x1, double x2,
                                double lo0, double lo1, double lo2, double hi0, double hi1,
                                double hi2, double g2, double ds, double m, double quota)
{
    gap_le(lo0, hi0, s0, x0);
    gap_le(lo1, hi1, s1, x1);
    gap_le(lo2, hi2, s2, x2);
    /*@ assert g2_le: g2 <= ds * ds; */
    /*@ assert reach_le: (quota + m) * (quota + m) <= ds * ds; */
}

/*@ requires n <= 64;
    requires \valid_read(alpha + (0 .. n - 1)) && \valid_read(d + (0 .. n - 1)) && \valid(out + (0 .. 1));
    requires \separated(out + (0 .. 1), alpha + (0 .. n - 1), d + (0 .. n - 1));
    requires quota > 0.0;
    requires \forall integer i; 0 <= i < n ==> alpha[i] >= 0.0 && d[i] >= quota;
    assigns out[0 .. 1];
    ensures out[1] >= 0.0 && out[0] <= out[1] / quota;
 */
static void psi_sum_sound(const double alpha[], const double d[], unsigned n, double quota,
                          double out[2])
{
    double psi = 0.0;
    double s = 0.0;
    unsigned i;
    /*@ loop invariant 0 <= i <= n;
        loop invariant s >= 0.0 && psi <= s / quota;
        loop assigns i, psi, s;
        loop variant n - i;
     */
    for (i = 0u; i < n; ++i) {
        quot_den_mono(alpha[i], quota, d[i]);
        quot_add(psi, s, alpha[i], quota);
        psi += alpha[i] / d[i];
        s += alpha[i];
    }
    out[0] = psi;
    out[1] = s;
}

/*@ requires s > 0.0 && best > 0.0;
    requires quota == (s * (1.0 + 2.0 * 1.0e-6)) / best;
    requires psi <= s / quota;
    assigns \nothing;
    ensures psi < best;
 */
static void window_skip_sound(double s, double best, double quota, double psi)
{
    quot_scaled(s, best);
    /*@ assert strict: best / (1.0 + 2.0 * 1.0e-6) < best; */
    /*@ assert le: s / quota <= best / (1.0 + 2.0 * 1.0e-6); */
}

/* ---- the SSM: ssm_reach and the smallest distance of the shared constants ------------------- */

/* pg_ssm_speed_limit on reals, with r = sqrt(b^2 + 2 (d - c) / a) given (r >= 0, r^2 = ...):
 * L(d) = max(d - c > 0 ? a (r - b) : 0, 0), the speed v >= 0 whose protective separation
 * S_p(v) = v^2 / (2a) + b v + c is d; b = T_r + v_h / a, c = v_h T_r + C + Z_r. */
/*@ logic real r_ssm_limit(real a, real b, real c, real d, real r) =
      r_max(d - c > 0.0 ? a * (r - b) : 0.0, 0.0);
    predicate r_ssm_root(real a, real b, real c, real d, real r) =
      r >= 0.0 && (d - c > 0.0 ==> r * r == b * b + (2.0 * (d - c)) / a);
    logic real r_sp(real a, real b, real c, real v) = (v * v) / (2.0 * a) + b * v + c;
 */

/*@ requires x >= 0.0 && y > 0.0;
    assigns \nothing;
    ensures x / y >= 0.0;
 */
static void quot_nonneg(double x, double y) {}

/*@ assigns \nothing;
    ensures x * x >= 0.0;
 */
static void sq_nonneg(double x) {}

/*@ requires a > 0.0 && x * a == y * a;
    assigns \nothing;
    ensures x == y;
 */
static void mul_cancel(double x, double y, double a) {}

/* field identities, from the quotient's definition (the provers do not find them directly) */
/*@ requires a > 0.0;
    assigns \nothing;
    ensures (2.0 * (b * v)) / a == 2.0 * b * (v / a);
 */
static void quot_cross(double b, double v, double a)
{
    quot_mul(v, a);
    quot_mul(2.0 * (b * v), a);
    /*@ assert e: ((2.0 * (b * v)) / a) * a == (2.0 * b * (v / a)) * a; */
    mul_cancel((2.0 * (b * v)) / a, 2.0 * b * (v / a), a);
}

/*@ requires a > 0.0;
    assigns \nothing;
    ensures (2.0 * ((v * v) / (2.0 * a))) / a == (v / a) * (v / a);
 */
static void quot_sq_half(double v, double a)
{
    quot_mul(v, a);
    quot_mul(v * v, 2.0 * a);
    quot_mul(2.0 * ((v * v) / (2.0 * a)), a);
    /*@ assert e1: ((2.0 * ((v * v) / (2.0 * a))) / a) * (a * a) ==
                   (((2.0 * ((v * v) / (2.0 * a))) / a) * a) * a; */
    /*@ assert e2: (((2.0 * ((v * v) / (2.0 * a))) / a) * a) * a == (2.0 * ((v * v) / (2.0 * a))) * a; */
    /*@ assert e3: (2.0 * ((v * v) / (2.0 * a))) * a == v * v; */
    /*@ assert e4: ((v / a) * (v / a)) * (a * a) == ((v / a) * a) * ((v / a) * a); */
    mul_eq((v / a) * a, (v / a) * a, v, v);
    /*@ assert e5: ((v / a) * a) * ((v / a) * a) == v * v; */
    mul_cancel((2.0 * ((v * v) / (2.0 * a))) / a, (v / a) * (v / a), a * a);
}

/*@ requires a > 0.0 && b >= 0.0 && v >= 0.0;
    assigns \nothing;
    ensures b * b + (2.0 * (r_sp(a, b, c, v) - c)) / a == (b + v / a) * (b + v / a);
 */
static void sp_square(double a, double b, double c, double v)
{
    /*@ assert lin: r_sp(a, b, c, v) - c == (v * v) / (2.0 * a) + b * v; */
    /*@ assert split: (2.0 * ((v * v) / (2.0 * a) + b * v)) / a ==
                      (2.0 * ((v * v) / (2.0 * a))) / a + (2.0 * (b * v)) / a; */
    quot_sq_half(v, a);
    quot_cross(b, v, a);
}

/*@ requires x >= 0.0 && y >= 0.0 && x * x == y * y;
    assigns \nothing;
    ensures x == y;
 */
static void sq_eq(double x, double y)
{
    /*@ assert le: x <= y; */
    /*@ assert ge: y <= x; */
}

/*@ requires a > 0.0 && b >= 0.0 && v >= 0.0;
    requires r_ssm_root(a, b, c, r_sp(a, b, c, v), r);
    assigns \nothing;
    ensures v > 0.0 ==> r_ssm_limit(a, b, c, r_sp(a, b, c, v), r) == v;
 */
static void ssm_at_sp(double a, double b, double c, double v, double r)
{
    if (v > 0.0) {
        /*@ assert above: r_sp(a, b, c, v) - c > 0.0; */
        sp_square(a, b, c, v);
        /*@ assert sq: r * r == (b + v / a) * (b + v / a); */
        sq_eq(r, b + v / a);
        /*@ assert lim: a * (r - b) == v; */
    }
}

/*@ requires a > 0.0 && b >= 0.0;
    requires d1 <= d2 && r_ssm_root(a, b, c, d1, r1) && r_ssm_root(a, b, c, d2, r2);
    assigns \nothing;
    ensures r_ssm_limit(a, b, c, d1, r1) <= r_ssm_limit(a, b, c, d2, r2);
 */
static void ssm_monotone(double a, double b, double c, double d1, double r1, double d2, double r2)
{
    /*@ assert sq: d1 - c > 0.0 ==> r1 * r1 <= r2 * r2; */
    /*@ assert r: d1 - c > 0.0 ==> r1 <= r2; */
    /*@ assert b_le: d2 - c > 0.0 ==> r2 >= b; */
}

/*@ requires speed > 0.0 && 0.0 <= best <= 1.0 && limit >= speed * (1.0 - best);
    assigns \nothing;
    ensures r_clamp(1.0 - limit / speed, 0.0, 1.0) <= best;
 */
static void ssm_gamma_le(double speed, double best, double limit)
{
    quot_le(speed * (1.0 - best), speed, 1.0 - best);
    /*@ assert q: limit / speed >= (speed * (1.0 - best)) / speed; */
    quot_self(1.0 - best, speed);
}

/* ssm_reach: V = speed (1 - best) (1 + 1e-6) + E with E >= 0 (the kernel's 1e-9 (a b + a + 701)
 * for rounding) and R = S_p(V) (1 + 1e-6). A pair of the shared constants at surface distance
 * d >= R has L(d) >= L(S_p(V)) = V >= speed (1 - best): its gamma_ssm is <= best. */
/*@ requires a > 0.0 && b >= 0.0 && c >= 0.0 && e >= 0.0;
    requires speed > 0.0 && 0.0 <= best <= 1.0;
    requires v == speed * (1.0 - best) * (1.0 + 1.0e-6) + e;
    requires d >= r_sp(a, b, c, v) * (1.0 + 1.0e-6);
    requires r_ssm_root(a, b, c, d, r) && r_ssm_root(a, b, c, r_sp(a, b, c, v), rv);
    assigns \nothing;
    ensures r_clamp(1.0 - r_ssm_limit(a, b, c, d, r) / speed, 0.0, 1.0) <= best;
 */
static void ssm_reach_sound(double a, double b, double c, double e, double speed, double best,
                            double v, double d, double r, double rv)
{
    const double sp = ((v * v) / (2.0 * a)) + (b * v) + c;
    double lim = 0.0;
    /*@ assert sp: sp == r_sp(a, b, c, v); */
    sq_nonneg(v);
    quot_nonneg(v * v, 2.0 * a);
    /*@ assert sp_nonneg: r_sp(a, b, c, v) >= 0.0; */
    /*@ assert d_ge: d >= r_sp(a, b, c, v); */
    /*@ assert v_ge: v >= speed * (1.0 - best); */
    ssm_at_sp(a, b, c, v, rv);
    ssm_monotone(a, b, c, sp, rv, d, r);
    if ((d - c) > 0.0) {
        lim = a * (r - b);
    }
    if (lim < 0.0) {
        lim = 0.0;
    }
    /*@ assert lim_def: lim == r_ssm_limit(a, b, c, d, r); */
    /*@ assert lim: lim >= v; */
    ssm_gamma_le(speed, best, lim);
}
