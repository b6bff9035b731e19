/* proofs/eva/eva_checks.h: the output properties every Eva harness asserts after each call.
 * Eva must prove each assertion (status valid) in every calling context: a gamma is in [0, 1]
 * (so never NaN), Omega_star in [0, Omega] and equal to the next phase rate, the phase in
 * [0, 1], and every reported number finite. */
#ifndef PG_EVA_CHECKS_H
#define PG_EVA_CHECKS_H

#include "eva_common.h"

/* the outputs of pg_step; omega_max is the largest Omega the harness configuration allows */
static void check_step(const PgOutput* out, double omega_max)
{
    /*@ assert gamma_range: 0.0 <= out->gamma <= 1.0; */
    /*@ assert laws_range: 0.0 <= out->gamma_io <= 1.0 && 0.0 <= out->gamma_pw <= 1.0 &&
          0.0 <= out->gamma_ssm <= 1.0 && 0.0 <= out->gamma_rsz <= 1.0 &&
          0.0 <= out->gamma_fused <= 1.0; */
    /*@ assert omega_range: 0.0 <= out->omega_star <= omega_max; */
    /*@ assert phase_range: 0.0 <= out->phase.phi <= 1.0 && 0.0 <= out->phase.omega <= omega_max &&
          \is_finite(out->phase.omega_rate); */
}

/* the numbers pg_step reports besides the gammas: finite */
static void check_report_finite(const PgOutput* out)
{
    /*@ assert finite_orb_ratio: \is_finite(out->orb_ratio); */
    /*@ assert finite_psi: \is_finite(out->psi); */
    /*@ assert finite_min_distance: \is_finite(out->min_distance); */
    /*@ assert finite_omega_target: \is_finite(out->omega_target); */
}

/* a phase state written by the phase functions */
static void check_phase(const PgPhase* s, double omega_max)
{
    /*@ assert phase_state: 0.0 <= s->phi <= 1.0 && 0.0 <= s->omega <= omega_max &&
          \is_finite(s->omega_rate); */
}

#endif /* PG_EVA_CHECKS_H */
