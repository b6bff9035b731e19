/* proofs/real/pg_real_blends.c: the cosine blends of the kernel on the real-number model, for
 * WP (make proofs-wp-real-blends): monotonicity and continuity, which libm's cos contract (a
 * finite result in [-1, 1]) cannot give on the IEEE model. Only ACSL: no C is compiled.
 *
 * NOT FLOAT EVIDENCE. Each logic function below restates a kernel function with real arithmetic:
 * r_cos_blend is pg_cos_blend (kernel/src/pg_math.h), r_orb_blend is pg_orb_blend
 * (kernel/src/pg_orb.c), r_window_blend is pg_window_blend (kernel/src/pg_window.c), branch for
 * branch and clamp for clamp, with the literal PG_PI replaced by pi. The gap to the doubles the
 * kernel computes (the rounding of every operation, of cos and of PG_PI) is measured, not
 * proved, by tests/python/test_real_blends.py.
 *
 * Trusted: the axioms of PgCos, facts of real analysis about cos(pi t) for real t (pi within
 * the stated bounds; cos non-increasing on [0, pi]; |cos a - cos b| <= |a - b| by the mean value
 * theorem with |sin| <= 1; cos 0 = 1, cos pi = -1). cos_pi_t is cos(pi t) by name only: WP's
 * provers here do not reason about cos, so the facts are given about this function. The same
 * run checks that a blend made non-monotone on purpose is NOT proved (proofs/real/broken.py),
 * which a contradiction among the axioms would allow. */

/*@ // the quotient a / w, as a function of its own so that the provers match it as a term
    axiomatic PgQuot {
      logic real r_quot(real a, real w);
      axiom quot_def: \forall real a, w; w != 0.0 ==> r_quot(a, w) == a / w;
    }
    lemma ramp_arg_sub: \forall real x, y, lo, hi; lo < hi ==>
      r_quot(x - lo, hi - lo) - r_quot(y - lo, hi - lo) == r_quot(x - y, hi - lo);
    lemma quot_ge_one: \forall real a, w; w > 0.0 && a >= w ==> r_quot(a, w) >= 1.0;
    lemma quot_neg: \forall real a, w; w > 0.0 && a < 0.0 ==> r_quot(a, w) < 0.0;
    lemma quot_mono: \forall real a, b, w; w > 0.0 && a <= b ==> r_quot(a, w) <= r_quot(b, w);
    lemma ramp_arg_mono: \forall real x, y, lo, hi; lo < hi && x <= y ==>
      r_quot(x - lo, hi - lo) <= r_quot(y - lo, hi - lo);
    lemma ramp_arg_above: \forall real x, lo, hi; lo < hi && x >= hi ==> r_quot(x - lo, hi - lo) >= 1.0;
    lemma ramp_arg_below: \forall real x, lo, hi; lo < hi && x < lo ==> r_quot(x - lo, hi - lo) < 0.0;

    axiomatic PgCos {
      logic real pg_pi;
      logic real cos_pi_t(real t);
      axiom pi_bounds: 3.14159265358979 <= pg_pi <= 3.14159265358980;
      axiom cos_nonincreasing: \forall real s, t; 0.0 <= s <= t <= 1.0 ==>
        cos_pi_t(t) <= cos_pi_t(s);
      axiom cos_lipschitz: \forall real s, t; s <= t ==>
        cos_pi_t(s) - cos_pi_t(t) <= pg_pi * (t - s);
      axiom cos_zero: cos_pi_t(0.0) == 1.0;
      axiom cos_pi: cos_pi_t(1.0) == -1.0;
    }

    logic real r_clamp(real x, real lo, real hi) = x < lo ? lo : (x > hi ? hi : x);
    logic real r_raw(real t) = 0.5 * (1.0 - cos_pi_t(t));

    // pg_cos_blend: tc = clamp(t, 0, 1); tc < 1 ? clamp(0.5 (1 - cos(pi tc)), 0, 1) : 1
    logic real r_cos_blend(real t) =
      r_clamp(t, 0.0, 1.0) < 1.0 ? r_clamp(r_raw(r_clamp(t, 0.0, 1.0)), 0.0, 1.0) : 1.0;

    lemma raw_mono: \forall real s, t; 0.0 <= s <= t <= 1.0 ==> r_raw(s) <= r_raw(t);
    lemma raw_unit: \forall real t; 0.0 <= t <= 1.0 ==> 0.0 <= r_raw(t) <= 1.0;
    lemma raw_one: r_raw(1.0) == 1.0;
    lemma raw_zero: r_raw(0.0) == 0.0;
    lemma cos_blend_is_raw: \forall real t; r_cos_blend(t) == r_raw(r_clamp(t, 0.0, 1.0));
    lemma raw_lipschitz: \forall real s, t; s <= t ==>
      r_raw(t) - r_raw(s) <= (pg_pi / 2.0) * (t - s);
    lemma clamp_lipschitz: \forall real s, t; s <= t ==>
      0.0 <= r_clamp(t, 0.0, 1.0) - r_clamp(s, 0.0, 1.0) <= t - s;
    lemma pi_half_mono: \forall real a, b; a <= b ==> (pg_pi / 2.0) * a <= (pg_pi / 2.0) * b;

    // the cosine blend: in [0, 1], 0 at 0, 1 at 1, non-decreasing, pi/2-Lipschitz (continuous)
    lemma cos_blend_range: \forall real t; 0.0 <= r_cos_blend(t) <= 1.0;
    lemma cos_blend_ends: r_cos_blend(0.0) == 0.0 && r_cos_blend(1.0) == 1.0;
    lemma cos_blend_monotone: \forall real s, t; s <= t ==> r_cos_blend(s) <= r_cos_blend(t);
    lemma cos_blend_lipschitz: \forall real s, t; s <= t ==>
      r_cos_blend(t) - r_cos_blend(s) <= (pg_pi / 2.0) * (t - s);
 
    // a ramp from 0 below lo to 1 from hi on: the shape of both laws' blends
    logic real r_ramp(real x, real lo, real hi) =
      x < lo ? 0.0 : (x < hi ? r_cos_blend(r_quot(x - lo, hi - lo)) : 1.0);

    lemma cos_blend_above: \forall real t; t >= 1.0 ==> r_cos_blend(t) == 1.0;
    lemma cos_blend_below: \forall real t; t <= 0.0 ==> r_cos_blend(t) == 0.0;
    lemma ramp_is_blend: \forall real x, lo, hi; lo < hi ==>
      r_ramp(x, lo, hi) == r_cos_blend(r_quot(x - lo, hi - lo));

    // the ramp: in [0, 1], non-decreasing for lo <= hi (a step at lo == hi), and continuous for
    // lo < hi: (pi/2) / (hi - lo)-Lipschitz
    lemma ramp_range: \forall real x, lo, hi; 0.0 <= r_ramp(x, lo, hi) <= 1.0;
    lemma ramp_monotone_strict: \forall real x, y, lo, hi; lo < hi && x <= y ==>
      r_ramp(x, lo, hi) <= r_ramp(y, lo, hi);
    lemma ramp_monotone_step: \forall real x, y, lo; x <= y ==> r_ramp(x, lo, lo) <= r_ramp(y, lo, lo);
    lemma ramp_monotone: \forall real x, y, lo, hi; lo <= hi && x <= y ==>
      r_ramp(x, lo, hi) <= r_ramp(y, lo, hi);
    lemma ramp_diff: \forall real x, y, lo, hi; lo < hi ==>
      r_ramp(y, lo, hi) - r_ramp(x, lo, hi) ==
      r_cos_blend(r_quot(y - lo, hi - lo)) - r_cos_blend(r_quot(x - lo, hi - lo));
    lemma ramp_blend_lip: \forall real x, y, lo, hi; lo < hi && x <= y ==>
      r_cos_blend(r_quot(y - lo, hi - lo)) - r_cos_blend(r_quot(x - lo, hi - lo)) <=
      (pg_pi / 2.0) * (r_quot(y - lo, hi - lo) - r_quot(x - lo, hi - lo));
    lemma ramp_lipschitz: \forall real x, y, lo, hi; lo < hi && x <= y ==>
      r_ramp(y, lo, hi) - r_ramp(x, lo, hi) <=
      (pg_pi / 2.0) * (r_quot(y - lo, hi - lo) - r_quot(x - lo, hi - lo));

    // pg_orb_blend: hi = 0.5 / kappa_in, lo = 0.5 / kappa_out; u >= hi ? 1 : u < lo ? 0 :
    // (hi - lo >= PG_ORB_WIDTH_MIN ? blend((u - lo) / (hi - lo)) : 1)
    logic real r_orb_blend(real u, real kappa_in, real kappa_out) =
      u >= 0.5 / kappa_in ? 1.0 : (u < 0.5 / kappa_out ? 0.0 :
        (0.5 / kappa_in - 0.5 / kappa_out >= 1.0842021724855044e-19 ?
           r_cos_blend(r_quot(u - 0.5 / kappa_out, 0.5 / kappa_in - 0.5 / kappa_out)) : 1.0));

    lemma orb_thresholds: \forall real kappa_in, kappa_out; 0.0 < kappa_in <= kappa_out ==>
      0.0 < 0.5 / kappa_out <= 0.5 / kappa_in;
    lemma orb_is_ramp: \forall real u, kappa_in, kappa_out; 0.0 < kappa_in <= kappa_out &&
      0.5 / kappa_in - 0.5 / kappa_out >= 1.0842021724855044e-19 ==>
      r_orb_blend(u, kappa_in, kappa_out) == r_ramp(u, 0.5 / kappa_out, 0.5 / kappa_in);

    // the orb's blend for a validated 0 < kappa_in <= kappa_out: in [0, 1], non-decreasing in
    // the ratio u; continuous (Lipschitz) where its width is at least PG_ORB_WIDTH_MIN, which
    // every pair of distinct double kappas in the validated range has (pg_orb.c); for equal
    // kappas it is the step at 0.5 / kappa
    lemma orb_blend_range: \forall real u, kappa_in, kappa_out; 0.0 < kappa_in <= kappa_out ==>
      0.0 <= r_orb_blend(u, kappa_in, kappa_out) <= 1.0;
    lemma orb_blend_monotone: \forall real u, w, kappa_in, kappa_out;
      0.0 < kappa_in <= kappa_out && u <= w ==>
      r_orb_blend(u, kappa_in, kappa_out) <= r_orb_blend(w, kappa_in, kappa_out);
    lemma orb_blend_lipschitz: \forall real u, w, kappa_in, kappa_out; 0.0 < kappa_in <= kappa_out &&
      0.5 / kappa_in - 0.5 / kappa_out >= 1.0842021724855044e-19 && u <= w ==>
      r_orb_blend(w, kappa_in, kappa_out) - r_orb_blend(u, kappa_in, kappa_out) <=
        (pg_pi / 2.0) * (r_quot(w - 0.5 / kappa_out, 0.5 / kappa_in - 0.5 / kappa_out) -
                         r_quot(u - 0.5 / kappa_out, 0.5 / kappa_in - 0.5 / kappa_out));

    // pg_window_blend: lo = min(psi_out, psi_in); psi < lo ? 0 : psi < psi_in ?
    // blend((psi - lo) / (psi_in - lo)) : 1
    logic real r_window_blend(real psi, real psi_in, real psi_out) =
      r_ramp(psi, psi_out < psi_in ? psi_out : psi_in, psi_in);

    // the window's blend: in [0, 1], non-decreasing in psi, continuous for psi_out < psi_in
    // (r_in < r_out)
    lemma window_blend_range: \forall real psi, psi_in, psi_out;
      0.0 <= r_window_blend(psi, psi_in, psi_out) <= 1.0;
    lemma window_blend_monotone: \forall real psi, phi, psi_in, psi_out; psi <= phi ==>
      r_window_blend(psi, psi_in, psi_out) <= r_window_blend(phi, psi_in, psi_out);
    lemma window_blend_lipschitz: \forall real psi, phi, psi_in, psi_out; psi_out < psi_in &&
      psi <= phi ==> r_window_blend(phi, psi_in, psi_out) - r_window_blend(psi, psi_in, psi_out) <=
        (pg_pi / 2.0) * (r_quot(phi - psi_out, psi_in - psi_out) -
                         r_quot(psi - psi_out, psi_in - psi_out));
 */
