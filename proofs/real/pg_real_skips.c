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
 *                      best, psi < best.
 * Not here: ssm_reach (the SSM limit's root of S_p(v) = d) and ssm_pair_reach; and the scan's
 * bookkeeping (every evaluated pair enters the extreme, the extremes only grow, a threshold
 * computed for an earlier extreme is only more conservative), which WP proves on doubles only
 * in the parts stated in pg_step.c's contracts. The same run checks that broken copies of the
 * tests are NOT proved (proofs/real/check_broken.py). */

/* pg_orb_ratio on reals: norm_p = clamp(|p|, 0, 1e3), approach = clamp(dot / norm_p, -1e3, 1e3),
 * contact (n2 <= 0 or norm_p < 1e-6) -> 1e9 if moving else 0; receding -> clamp(approach /
 * norm_p, -1e10, 0); d = norm_p - m < 1e-6 -> 1e9; else min(approach / d, 1e9). r_norm: np is
 * |p|, at most 1e3 (checked positions are within 200 sqrt(3) m of each other). */
/*@ logic real r_clamp(real x, real lo, real hi) = x < lo ? lo : (x > hi ? hi : x);
    logic real r_min(real a, real b) = a < b ? a : b;
    logic real r_approach(real np, real dot) = r_clamp(dot / r_clamp(np, 0.0, 1.0e3), -1.0e3, 1.0e3);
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
