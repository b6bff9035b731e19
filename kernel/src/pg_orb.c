/* phaseguard: the Impulse Orb, Eq. (5)-(7), in its continuous form (DESIGN.md, decision 1). */
#include "phaseguard/pg_laws.h"

#include <stddef.h>

#include "pg_internal.h"
#include "pg_math.h"

double pg_orb_ratio(const double x[3], const double v[3], const double xh[3], double margin)
{
    const double p[3] = {xh[0] - x[0], xh[1] - x[1], xh[2] - x[2]};
    const double norm_p = sqrt(pg_norm2(p));
    double u = 0.0;
    /* keypoint on the robot point: direction unknown, any motion counts as approach */
    if (norm_p < PG_MIN_DISTANCE) {
        u = (pg_norm2(v) > 0.0) ? PG_ORB_RATIO_MAX : 0.0;
    } else {
        /* speed toward the keypoint, then over the surface distance */
        const double approach = pg_dot3(v, p) / norm_p;
        const double d = norm_p - margin;
        if (approach <= 0.0) {
            u = approach / norm_p;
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
    const double hi = 0.5 / kappa_in;
    /* kappa_in <= kappa_out gives 0.5/kappa_out <= hi (rounding is monotone): the pg_min changes
     * nothing and states lo <= hi for the provers */
    const double lo = pg_min(0.5 / kappa_out, hi);
    double g = 0.0;
    /* outside the outer sphere, between the spheres, inside the inner sphere; NaN brakes */
    if (u < lo) {
        g = 0.0;
    } else if (u < hi) {
        /* here lo <= u < hi, so hi - lo > 0; and lo >= 0.5/1e3 > 2^-11, so two different such
         * doubles are at least 2^-63 apart: the guard is always true for a validated kappa (it
         * gives Eva a lower bound on the divisor) and brakes otherwise */
        const double width = hi - lo;
        g = (width >= PG_ORB_WIDTH_MIN) ? pg_cos_blend((u - lo) / width) : 1.0;
    } else {
        /* u >= hi, or NaN (fails both comparisons) */
        g = 1.0;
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
    *gamma = (source == PG_ORB_SHAPED) ? pg_orb_shaped(u, kappa_in, kappa_out)
                                       : pg_orb_blend(u, kappa_in, kappa_out);
    return PG_OK;
}
