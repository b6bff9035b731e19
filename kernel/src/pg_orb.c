/* phaseguard: the Impulse Orb, Eq. (5)-(7), in its continuous form (DESIGN.md, decision 1). */
#include "phaseguard/pg_laws.h"

#include <stddef.h>

#include "pg_internal.h"
#include "pg_math.h"

double pg_orb_ratio(const double x[3], const double v[3], const double xh[3], double margin)
{
    const double p[3] = {xh[0] - x[0], xh[1] - x[1], xh[2] - x[2]};
    /* |p|^2 by the same operations as the components above */
    const double n2 = pg_dist2(xh, x);
    /* positions within PG_LIMIT_POSITION are at most 200 sqrt(3) < 1e3 apart: the clamp changes
     * nothing and states a finite, non-negative |p| for the provers */
    const double norm_p = pg_clamp(sqrt(n2), 0.0, 1.0e3);
    double u = 0.0;
    /* keypoint on the robot point: direction unknown, any motion counts as approach (n2 == 0
     * gives norm_p == 0 anyway; tested first so that the contact proof needs no sqrt(0) = 0) */
    if ((n2 <= 0.0) || (norm_p < PG_MIN_DISTANCE)) {
        u = (pg_norm2(v) > 0.0) ? PG_ORB_RATIO_MAX : 0.0;
    } else {
        /* speed toward the keypoint, then over the surface distance. |v.p| / |p| <= |v| <=
         * 100 sqrt(3) and |approach| / |p| <= 1.8e8 for |p| >= PG_MIN_DISTANCE: these clamps
         * change nothing either (signed zeros included) and state finite quotients of known
         * sign, which the provers cannot derive for IEEE division */
        const double approach = pg_clamp(pg_dot3(v, p) / norm_p, -1.0e3, 1.0e3);
        const double d = norm_p - margin;
        if (approach <= 0.0) {
            u = pg_clamp(approach / norm_p, -1.0e10, 0.0);
        } else if (d < PG_MIN_DISTANCE) {
            u = PG_ORB_RATIO_MAX;
        } else {
            u = pg_min(approach / d, PG_ORB_RATIO_MAX);
        }
    }
    return u;
}

/* 2^-63: the smallest gap between two doubles >= 2^-11 (0.5 / 1e3 = 5e-4 > 2^-11) */
#define PG_ORB_WIDTH_MIN 1.0842021724855044e-19

double pg_orb_blend(double u, double kappa_in, double kappa_out)
{
    /* validated kappas order the thresholds, lo <= hi (pg_check_kappa checks it) */
    const double hi = 0.5 / kappa_in;
    const double lo = 0.5 / kappa_out;
    double g = 1.0;
    /* inside the inner sphere, outside the outer sphere, between the spheres */
    if (u >= hi) {
        g = 1.0;
    } else if (u < lo) {
        g = 0.0;
    } else {
        /* lo <= u < hi, so hi - lo > 0; and lo >= 0.5/1e3 > 2^-11, so two different such
         * doubles are at least 2^-63 apart: the guard is always true for a validated kappa (it
         * gives Eva a lower bound on the divisor) and brakes otherwise. A NaN u (it fails every
         * comparison) gives a NaN argument, for which pg_cos_blend returns 1. */
        const double width = hi - lo;
        g = (width >= PG_ORB_WIDTH_MIN) ? pg_cos_blend((u - lo) / width) : 1.0;
    }
    return g;
}

double pg_orb_shaped(double u, double kappa_in, double kappa_out)
{
    double lo = 0.0;
    double hi = 1.0;
    uint32_t k;
    /* no braking needed at full speed: gamma = 0 solves the equation */
    if (pg_orb_blend(u, kappa_in, kappa_out) <= 0.0) {
        return 0.0;
    }
    /* bisection on h(g) = g - blend((1 - g) u): h(0) < 0 <= h(1), h increasing */
    /*@ loop invariant idx: 0 <= k <= PG_ORB_FIXED_POINT_STEPS;
        loop invariant bracket: pg_unit(lo) && pg_unit(hi) && \le_double(lo, hi);
        loop assigns k, lo, hi, errno;
        loop variant PG_ORB_FIXED_POINT_STEPS - k;
     */
    for (k = 0u; k < PG_ORB_FIXED_POINT_STEPS; ++k) {
        /* the midpoint of two doubles in [0, 1] lies between them (rounding is monotone): the
         * clamp changes nothing and states it for the provers */
        const double mid = pg_clamp(0.5 * (lo + hi), lo, hi);
        /*@ assert mid: pg_unit(mid) && \le_double(lo, mid) && \le_double(mid, hi); */
        if ((mid - pg_orb_blend((1.0 - mid) * u, kappa_in, kappa_out)) >= 0.0) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    return hi;
}

PgStatus pg_orb_pair(const double x[3], const double v[3], const double xh[3], double margin,
                     double kappa_in, double kappa_out, PgOrbSource source, double* gamma)
{
    PgStatus st = PG_OK;
    double u;
    if (gamma == NULL) {
        return PG_ERR_NULL;
    }
    /* *gamma (separated from the inputs) is written once per path, after the checks: they then
     * read the inputs as the caller passed them, which is what the behaviours talk about. Every
     * fault gives the fail-safe 1. */
    if ((x == NULL) || (v == NULL) || (xh == NULL)) {
        *gamma = 1.0;
        return PG_ERR_NULL;
    }
    /* parameters first, then measurements */
    st = pg_check_kappa(kappa_in, kappa_out);
    if (st != PG_OK) {
        *gamma = 1.0;
        return st;
    }
    if (((int)source < 0) || ((int)source >= (int)PG_ORB_SOURCE_COUNT)) {
        *gamma = 1.0;
        return PG_ERR_CFG_ORB_SOURCE;
    }
    st = pg_check_pair_args(x, xh, v, margin);
    /*@ assert checked: st == PG_OK ==> pg_pair_finite(x, xh, v, margin); */
    if (st != PG_OK) {
        *gamma = 1.0;
        return st;
    }
    u = pg_orb_ratio(x, v, xh, margin);
    /* a contact's ratio is at or above the inner threshold (pg_kappa_ok bounds it) */
    /*@ assert inner: pg_same(u, (double)PG_ORB_RATIO_MAX) ==>
                      \le_double(\div_double((double)0.5, kappa_in), u); */
    *gamma = (source == PG_ORB_SHAPED) ? pg_orb_shaped(u, kappa_in, kappa_out)
                                       : pg_orb_blend(u, kappa_in, kappa_out);
    return PG_OK;
}
