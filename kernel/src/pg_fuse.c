/* phaseguard: fusion of the two laws, Eq. (14), and the conservative maximum. */
#include "phaseguard/pg_laws.h"

#include <stddef.h>

#include "pg_internal.h"
#include "pg_math.h"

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
    if (fusion == PG_FUSION_MAX) {
        /* a zero weight removes its law */
        const double g_io = (beta_io > 0.0) ? gamma_io : 0.0;
        const double g_pw = (beta_pw > 0.0) ? gamma_pw : 0.0;
        /* in [0, 1] already (both are): the clamp changes nothing and states the range */
        *gamma = pg_clamp(pg_max(g_io, g_pw), 0.0, 1.0);
    } else {
        /* normalise the weights first: beta * gamma can underflow for a tiny (even subnormal)
         * weight and drop its law, while beta / (beta_io + beta_pw) cannot (a lone law gets 1) */
        const double sum = beta_io + beta_pw;
        const double w_io = beta_io / sum;
        const double w_pw = beta_pw / sum;
        *gamma = pg_clamp((w_io * gamma_io) + (w_pw * gamma_pw), 0.0, 1.0);
    }
    return PG_OK;
}
