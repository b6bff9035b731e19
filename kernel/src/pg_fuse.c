/* phaseguard: fusion of the two laws, Eq. (14), and the conservative maximum. */
#include "phaseguard/pg_laws.h"

#include <stddef.h>

#include "pg_internal.h"
#include "pg_math.h"

/* A normalised weight beta / sum. Functions of their own (inlined by the compiler, the same
 * operations) so that each proof sees only its own arguments: the provers decide IEEE quotients
 * only in a small context. */
/*@ requires beta: pg_in(beta, (double)0.0, (double)1.0e6);
    requires sum: pg_in_open(sum, (double)0.0, (double)2.0e6);
    exits never: \false;
    assigns \nothing;
    ensures zero: pg_is_zero(beta) ==> pg_is_zero(\result);
    ensures one: \eq_double(beta, sum) ==> pg_is_one(\result);
 */
static double fuse_weight(double beta, double sum)
{
    return beta / sum;
}

/* The weighted mean of Eq. (14) for checked weights and gammas in [0, 1]. */
/*@ requires weights: pg_in(beta_io, (double)0.0, (double)1.0e6) &&
                      pg_in(beta_pw, (double)0.0, (double)1.0e6) &&
                      \lt_double((double)0.0, \add_double(beta_io, beta_pw));
    requires gammas: pg_unit(gamma_io) && pg_unit(gamma_pw);
    exits never: \false;
    assigns \nothing;
    ensures range: pg_unit(\result);
    ensures io_removed: pg_is_zero(beta_io) ==> pg_same(\result, gamma_pw);
    ensures pw_removed: pg_is_zero(beta_pw) ==> pg_same(\result, gamma_io);
 */
static double fuse_mean(double gamma_io, double gamma_pw, double beta_io, double beta_pw)
{
    /* normalise the weights first: beta * gamma can underflow for a tiny (even subnormal)
     * weight and drop its law, while beta / (beta_io + beta_pw) cannot (a lone law gets 1) */
    const double sum = beta_io + beta_pw;
    const double w_io = fuse_weight(beta_io, sum);
    const double w_pw = fuse_weight(beta_pw, sum);
    return pg_clamp((w_io * gamma_io) + (w_pw * gamma_pw), 0.0, 1.0);
}

double pg_fuse_checked(double gamma_io, double gamma_pw, double beta_io, double beta_pw,
                       PgFusion fusion)
{
    double g;
    if (fusion == PG_FUSION_MAX) {
        /* a zero weight removes its law */
        const double g_io = (beta_io > 0.0) ? gamma_io : 0.0;
        const double g_pw = (beta_pw > 0.0) ? gamma_pw : 0.0;
        /* in [0, 1] already (both are): the clamp changes nothing and states the range */
        g = pg_clamp(pg_max(g_io, g_pw), 0.0, 1.0);
    } else {
        g = fuse_mean(gamma_io, gamma_pw, beta_io, beta_pw);
    }
    return g;
}

PgStatus pg_fuse(double gamma_io, double gamma_pw, double beta_io, double beta_pw,
                 PgFusion fusion, double* gamma)
{
    PgStatus st = PG_OK;
    if (gamma == NULL) {
        return PG_ERR_NULL;
    }
    *gamma = 1.0;
    st = pg_check_fusion(beta_io, beta_pw, fusion);
    if (st != PG_OK) {
        return st;
    }
    /* the gammas are measurements of the laws: outside [0, 1] is a fault */
    if ((pg_is_finite(gamma_io) == 0) || (pg_is_finite(gamma_pw) == 0)) {
        return PG_ERR_NONFINITE;
    }
    if ((gamma_io < 0.0) || (gamma_io > 1.0) || (gamma_pw < 0.0) || (gamma_pw > 1.0)) {
        return PG_ERR_RANGE;
    }
    *gamma = pg_fuse_checked(gamma_io, gamma_pw, beta_io, beta_pw, fusion);
    return PG_OK;
}
