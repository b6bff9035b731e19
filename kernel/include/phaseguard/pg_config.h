/* phaseguard: configuration defaults and validation. */
#ifndef PHASEGUARD_PG_CONFIG_H
#define PHASEGUARD_PG_CONFIG_H

#include "pg_types.h"

/* Fills *cfg with the defaults of pg_defaults.h: the paper's Exp. I orb, Exp. II-A window, fused
 * by the weighted mean with equal weights (Exp. III-C), no SSM floor, 1 kHz, clamped phase.
 * Does nothing when cfg is NULL. */
/*@ requires valid: cfg == \null || \valid(cfg);
    exits never: \false;
    assigns *cfg;
    behavior null:
      assumes cfg == \null;
      assigns \nothing;
    behavior ok:
      assumes cfg != \null;
      assigns *cfg;
      ensures paper_orb: pg_same(cfg->kappa_in, (double)PG_DEFAULT_KAPPA_IN) && pg_same(cfg->kappa_out, (double)PG_DEFAULT_KAPPA_OUT);
      ensures alpha_tail: \forall integer j; 4 <= j < PG_MAX_SAMPLES ==> pg_is_zero(cfg->alpha[j]);
    complete behaviors;
    disjoint behaviors;
 */
void pg_config_default(PgConfig* cfg);

/* Checks every parameter against its range (the one place ranges are stated) and returns PG_OK
 * or the status naming the first bad parameter (PG_ERR_CFG_*), PG_ERR_NULL for NULL. */
/*@ requires valid: cfg == \null || \valid_read(cfg);
    exits never: \false;
    assigns \nothing;
    behavior null:
      assumes cfg == \null;
      ensures status: \result == PG_ERR_NULL;
    behavior checked:
      assumes cfg != \null;
      ensures ok: \result == PG_OK <==> pg_valid_config(cfg);
      ensures names: \result != PG_OK ==> PG_ERR_CFG_KAPPA_IN <= \result <= PG_ERR_CFG_PHASE_MODE;
    complete behaviors;
    disjoint behaviors;
 */
PgStatus pg_config_validate(const PgConfig* cfg);

#endif /* PHASEGUARD_PG_CONFIG_H */
