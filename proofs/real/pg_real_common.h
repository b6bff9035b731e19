/* proofs/real/pg_real_common.h: what the lemma-function proofs pg_real_skips.c and
 * pg_real_rounding.c share (included by both; never compiled). */
#ifndef PG_REAL_COMMON_H
#define PG_REAL_COMMON_H

/*@ logic real r_clamp(real x, real lo, real hi) = x < lo ? lo : (x > hi ? hi : x);
    logic real r_min(real a, real b) = a < b ? a : b;
 */

/* a quotient times its divisor (the provers do not find it from the definition directly) */
/*@ requires a > 0.0;
    assigns \nothing;
    ensures (v / a) * a == v;
 */
static void quot_mul(double v, double a) {}

#endif
