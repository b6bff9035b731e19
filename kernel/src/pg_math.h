/* phaseguard internal: small inline helpers shared by the kernel sources (not installed). */
#ifndef PHASEGUARD_PG_MATH_H
#define PHASEGUARD_PG_MATH_H

#include <float.h>
#include <math.h>

#define PG_PI 3.14159265358979323846

/* True when x is NaN, infinite or |x| > limit (NaN fails every comparison). Written as two
 * comparisons rather than fabs(x) <= limit (the same truth value for every x, NaN included, when
 * limit >= 0) so that Eva narrows x and WP needs no libm contract for non-finite arguments. */
/*@ requires limit_ok: \is_finite(limit) && \le_double((double)0.0, limit);
    assigns \nothing;
    exits never: \false;
    ensures flag: \result == 0 || \result == 1;
    ensures def: \result == 0 <==> pg_mag(x, limit);
 */
static inline int pg_is_bad(double x, double limit)
{
    return ((x >= -limit) && (x <= limit)) ? 0 : 1;
}

/* True when any of the three components is bad. */
/*@ requires valid: \valid_read(x + (0 .. 2));
    requires limit_ok: \is_finite(limit) && \le_double((double)0.0, limit);
    assigns \nothing;
    exits never: \false;
    ensures flag: \result == 0 || \result == 1;
    ensures def: \result == 0 <==> pg_vec_mag(x, limit);
 */
static inline int pg_is_bad3(const double x[3], double limit)
{
    return ((pg_is_bad(x[0], limit) + pg_is_bad(x[1], limit) + pg_is_bad(x[2], limit)) != 0) ? 1 : 0;
}

/* True when x is finite (used only to tell PG_ERR_NONFINITE from PG_ERR_RANGE); the same truth
 * value as fabs(x) <= DBL_MAX. */
/*@ assigns \nothing;
    exits never: \false;
    ensures flag: \result == 0 || \result == 1;
    ensures def: \result == 1 <==> \is_finite(x);
 */
static inline int pg_is_finite(double x)
{
    return ((x >= -DBL_MAX) && (x <= DBL_MAX)) ? 1 : 0;
}

/*@ requires valid: \valid_read(x + (0 .. 2));
    assigns \nothing;
    exits never: \false;
    ensures flag: \result == 0 || \result == 1;
    ensures def: \result == 1 <==> pg_vec_finite(x);
 */
static inline int pg_is_finite3(const double x[3])
{
    return (pg_is_finite(x[0]) + pg_is_finite(x[1]) + pg_is_finite(x[2]) == 3) ? 1 : 0;
}

/* Squared norm |a|^2: the same operations in the same order as pg_dot3(a, a), on local copies so
 * that Eva sees each product as a square (never negative). */
/*@ requires valid: \valid_read(a + (0 .. 2));
    assigns \nothing;
    exits never: \false;
    ensures def: pg_same(\result, pg_l_dot3(a, a));
 */
static inline double pg_norm2(const double a[3])
{
    const double x = a[0];
    const double y = a[1];
    const double z = a[2];
    return (x * x) + (y * y) + (z * z);
}

/* a . b. For a == b (pg_dot3(p, p)) the same sum as pg_norm2, which computes it with the same
 * operations in the same order (so the result is bit-identical) but as squares, so that Eva
 * (non-relational) sees that it is never negative. The assertions split the proof of def per
 * branch (proved on its own, the merged goal times out). */
/*@ requires valid: \valid_read(a + (0 .. 2)) && \valid_read(b + (0 .. 2));
    assigns \nothing;
    exits never: \false;
    ensures def: pg_same(\result, pg_l_dot3(a, b));
 */
static inline double pg_dot3(const double a[3], const double b[3])
{
    double r;
    if (a == b) {
        r = pg_norm2(a);
        /*@ assert same: pg_same(r, pg_l_dot3(a, b)); */
    } else {
        r = (a[0] * b[0]) + (a[1] * b[1]) + (a[2] * b[2]);
        /*@ assert other: pg_same(r, pg_l_dot3(a, b)); */
    }
    return r;
}

/* Squared distance |a - b|^2. */
/*@ requires valid: \valid_read(a + (0 .. 2)) && \valid_read(b + (0 .. 2));
    assigns \nothing;
    exits never: \false;
    ensures def: pg_same(\result, pg_l_dist2(a, b));
 */
static inline double pg_dist2(const double a[3], const double b[3])
{
    const double dx = a[0] - b[0];
    const double dy = a[1] - b[1];
    const double dz = a[2] - b[2];
    return (dx * dx) + (dy * dy) + (dz * dz);
}

/*@ assigns \nothing;
    exits never: \false;
    ensures lt: \lt_double(a, b) ==> pg_same(\result, a);
    ensures ge: !\lt_double(a, b) ==> pg_same(\result, b);
 */
static inline double pg_min(double a, double b)
{
    return (a < b) ? a : b;
}

/*@ assigns \nothing;
    exits never: \false;
    ensures gt: \lt_double(b, a) ==> pg_same(\result, a);
    ensures le: !\lt_double(b, a) ==> pg_same(\result, b);
    ensures floor: \is_NaN(b) || \le_double(b, \result);
 */
static inline double pg_max(double a, double b)
{
    return (a > b) ? a : b;
}

/* Clamps x to [lo, hi]; NaN maps to hi (the conservative end for gammas). */
/*@ requires bounds: \is_finite(lo) && \is_finite(hi) && \le_double(lo, hi);
    assigns \nothing;
    exits never: \false;
    ensures range: pg_in(\result, lo, hi);
    ensures inside: pg_in(x, lo, hi) ==> pg_same(\result, x);
    ensures below: \lt_double(x, lo) ==> pg_same(\result, lo);
    ensures above_or_nan: (\lt_double(hi, x) || \is_NaN(x)) ==> pg_same(\result, hi);
 */
static inline double pg_clamp(double x, double lo, double hi)
{
    double r = hi;
    if (x < lo) {
        r = lo;
    } else if (x <= hi) {
        r = x;
    } else {
        /* above hi, or NaN (fails both comparisons): r stays hi */
    }
    return r;
}

/* The rising cosine blend 0.5 (1 - cos(pi t)) for t in [0, 1], clamped to [0, 1]. The callers'
 * t = (x - lo) / (hi - lo) with lo <= x < hi is in [0, 1] already (IEEE rounding is monotone), so
 * clamping t first changes no result; it lets the provers see a finite cosine argument without
 * that monotonicity argument (which they cannot do on doubles). NaN still gives 1.
 * The clamped t == 1 (t >= 1 or NaN) returns 1 without calling cos: the formula gives
 * 0.5 (1 - cos(fl(pi))) = 1 exactly there (glibc's cos(3.141592653589793) is -1.0, the double
 * nearest to the true cosine), so the result is the same, and the proof of the NaN clause needs
 * nothing from libm's cos contract, which bounds the cosine to [-1, 1] and no more. */
/*@ assigns errno;
    exits never: \false;
    ensures range: pg_unit(\result);
    ensures nan: \is_NaN(t) ==> pg_is_one(\result);
 */
static inline double pg_cos_blend(double t)
{
    const double tc = pg_clamp(t, 0.0, 1.0);
    double g = 1.0;
    if (tc < 1.0) {
        g = pg_clamp(0.5 * (1.0 - cos(PG_PI * tc)), 0.0, 1.0);
    }
    return g;
}

#endif /* PHASEGUARD_PG_MATH_H */
