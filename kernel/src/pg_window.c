/* phaseguard: the Prognosis Window, Eq. (8)-(13). */
#include "phaseguard/pg_laws.h"

#include <stddef.h>

#include "pg_internal.h"
#include "pg_math.h"

/* The surface distance of window sample s from the keypoint xh, floored at contact. A function
 * of its own so that the proof of pg_window_psi's sum sees only its floor, not the square root. */
/*@ requires valid: \valid_read(s + (0 .. 2)) && \valid_read(xh + (0 .. 2));
    exits never: \false;
    assigns errno;
    ensures floor: \le_double((double)PG_MIN_DISTANCE, \result);
 */
static double surface_distance(const double s[3], const double xh[3], double margin)
{
    return pg_max(sqrt(pg_dist2(s, xh)) - margin, PG_MIN_DISTANCE);
}

/* One term alpha_i / d_i of psi. A weight in [0, 1e6] (required) over d >= PG_MIN_DISTANCE is
 * >= 0 already: the pg_max changes nothing and states it for the provers, which cannot show the
 * sign of an IEEE quotient (cvc5 and z3 time out on w >= 0, d >= 1e-3 ==> w / d >= 0). A function
 * of its own so that the proof of the sum sees only the sign, not the division. */
/*@ assigns \nothing;
    exits never: \false;
    ensures nonneg: \le_double((double)0.0, \result);
 */
static double psi_term(double w, double d)
{
    return pg_max(w / d, 0.0);
}

/* Sample s's term of psi: its weight w over its surface distance from xh. */
/*@ requires valid: \valid_read(s + (0 .. 2)) && \valid_read(xh + (0 .. 2));
    exits never: \false;
    assigns errno;
    ensures nonneg: \le_double((double)0.0, \result);
 */
static double sample_term(const double s[3], const double xh[3], double margin, double w)
{
    return psi_term(w, surface_distance(s, xh, margin));
}

/* Samples per block of pg_window_psi. A block's terms are computed by a loop of fixed count, which
 * gcc -O2 -fno-math-errno vectorises (two square roots and two divisions per instruction on
 * SSE2), and then added to psi one by one in sample order, so psi is bit for bit the plain sum. */
#define PG_PSI_BLOCK 8u

/* psi plus the terms of the PG_PSI_BLOCK samples from samples[0], in sample order. */
/*@ requires valid: \valid_read(samples + (0 .. PG_PSI_BLOCK - 1)) && \valid_read(xh + (0 .. 2)) &&
                    \valid_read(alpha + (0 .. PG_PSI_BLOCK - 1));
    requires nonneg: \le_double((double)0.0, psi);
    exits never: \false;
    assigns errno;
    ensures nonneg: \le_double((double)0.0, \result);
 */
static double psi_block(const double samples[][3], const double xh[3], double margin,
                        const double alpha[], double psi)
{
    double term[PG_PSI_BLOCK];
    double sum = psi;
    uint32_t j;
    /*@ loop invariant idx: 0 <= j <= PG_PSI_BLOCK;
        loop invariant nonneg: \forall integer k; 0 <= k < j ==> \le_double((double)0.0, term[k]);
        loop assigns j, term[0 .. PG_PSI_BLOCK - 1], errno;
        loop variant PG_PSI_BLOCK - j;
     */
    for (j = 0u; j < PG_PSI_BLOCK; ++j) {
        term[j] = sample_term(samples[j], xh, margin, alpha[j]);
    }
    /*@ loop invariant idx: 0 <= j <= PG_PSI_BLOCK;
        loop invariant nonneg: \le_double((double)0.0, sum);
        loop assigns j, sum;
        loop variant PG_PSI_BLOCK - j;
     */
    for (j = 0u; j < PG_PSI_BLOCK; ++j) {
        sum += term[j];
    }
    return sum;
}

double pg_window_psi(const double samples[][3], uint32_t n_samples, const double xh[3],
                     double margin, const double alpha[])
{
    const uint32_t n = (n_samples < PG_MAX_SAMPLES) ? n_samples : PG_MAX_SAMPLES;
    const uint32_t blocks = n / PG_PSI_BLOCK;
    double psi = 0.0;
    uint32_t b;
    uint32_t i;
    /* psi = sum of alpha_i over the surface distance of sample i, floored at contact: the whole
     * blocks first, then the samples after them */
    /*@ loop invariant idx: 0 <= b <= blocks;
        loop invariant nonneg: \le_double((double)0.0, psi);
        loop assigns b, psi, errno;
        loop variant blocks - b;
     */
    for (b = 0u; b < blocks; ++b) {
        psi = psi_block(&samples[b * PG_PSI_BLOCK], xh, margin, &alpha[b * PG_PSI_BLOCK], psi);
    }
    /* the tail runs to n; its condition states n's clamp again because cppcheck 2.10 takes
     * i < n there for always false (knownConditionTrueFalse, a false positive), and a count of
     * tail samples instead loses Eva's bound on the index */
    /*@ loop invariant idx: blocks * PG_PSI_BLOCK <= i <= n;
        loop invariant nonneg: \le_double((double)0.0, psi);
        loop assigns i, psi, errno;
        loop variant n - i;
     */
    for (i = blocks * PG_PSI_BLOCK; (i < n_samples) && (i < PG_MAX_SAMPLES); ++i) {
        psi += sample_term(samples[i], xh, margin, alpha[i]);
    }
    return psi;
}

double pg_window_blend(double psi, double psi_in, double psi_out)
{
    /* psi_out <= psi_in for r_in <= r_out (rounding is monotone): the pg_min changes nothing and
     * states the order for the provers */
    const double lo = pg_min(psi_out, psi_in);
    double g = 1.0;
    /* whole window outside the outer spheres, between the spheres, inside the inner ones */
    if (psi < lo) {
        g = 0.0;
    } else if (psi < psi_in) {
        /* lo <= psi < psi_in, so the width is positive */
        g = pg_cos_blend((psi - lo) / (psi_in - lo));
    } else {
        /* psi >= psi_in, or NaN (fails both comparisons): brake */
        g = 1.0;
    }
    return g;
}

/* The window's gamma for checked arguments. A function of its own (the same operations) so that
 * the proof of pg_window_pair's behaviours does not see the divisions. */
/*@ requires count: 2 <= n_samples <= PG_MAX_SAMPLES;
    requires valid: \valid_read(samples + (0 .. n_samples - 1)) && \valid_read(xh + (0 .. 2)) &&
                    \valid_read(alpha + (0 .. n_samples - 1));
    requires ranges: pg_samples_ok(samples, n_samples) && pg_pair_ok(xh, \null, \null, margin);
    requires weights: \forall integer i; 0 <= i < n_samples ==>
                        pg_in(alpha[i], (double)0.0, (double)1.0e6);
    exits never: \false;
    assigns errno;
    ensures range: pg_unit(\result);
 */
static double window_gamma(const double samples[][3], uint32_t n_samples, const double xh[3],
                           double margin, const double alpha[], double alpha_sum, double r_in,
                           double r_out)
{
    return pg_window_blend(pg_window_psi(samples, n_samples, xh, margin, alpha),
                           alpha_sum / r_in, alpha_sum / r_out);
}

PgStatus pg_window_pair(const double samples[][3], uint32_t n_samples, const double xh[3],
                        double margin, const double alpha[], double r_in, double r_out,
                        double* gamma)
{
    PgStatus st = PG_OK;
    double alpha_sum = 0.0;
    uint32_t i;
    if (gamma == NULL) {
        return PG_ERR_NULL;
    }
    /* *gamma (separated from the inputs) is written once per path, after the checks: they then
     * read the inputs as the caller passed them, which is what the behaviours talk about. Every
     * fault gives the fail-safe 1. */
    if ((samples == NULL) || (xh == NULL) || (alpha == NULL)) {
        *gamma = 1.0;
        return PG_ERR_NULL;
    }
    /* parameters first (this also bounds n_samples), then measurements */
    st = pg_check_window(alpha, n_samples, r_in, r_out);
    if (st != PG_OK) {
        *gamma = 1.0;
        return st;
    }
    st = pg_check_pair_args(xh, NULL, NULL, margin);
    /*@ loop invariant idx: 0 <= i <= n_samples;
        loop invariant codes: pg_meas_status(st);
        loop invariant nonfinite: st == PG_ERR_NONFINITE <==>
          (!pg_pair_finite(xh, \null, \null, margin) || !pg_samples_finite(samples, i));
        loop invariant ok: st == PG_OK <==>
          (pg_pair_ok(xh, \null, \null, margin) && pg_samples_ok(samples, i));
        loop invariant sum_sign: \le_double((double)0.0, alpha_sum);
        loop assigns i, st, alpha_sum;
        loop variant n_samples - i;
     */
    for (i = 0u; (i < n_samples) && (i < PG_MAX_SAMPLES); ++i) {
        st = pg_status_worse(st, pg_check_vec(samples[i], PG_LIMIT_POSITION));
        alpha_sum += alpha[i];
    }
    if (st != PG_OK) {
        *gamma = 1.0;
        return st;
    }
    *gamma = window_gamma(samples, n_samples, xh, margin, alpha, alpha_sum, r_in, r_out);
    return PG_OK;
}
