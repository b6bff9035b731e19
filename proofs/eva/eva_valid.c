/* proofs/eva/eva_valid.c: Eva harness (a): every public entry point over the whole validated
 * domain. The configuration is anywhere inside the ranges pg_config_validate() accepts (the
 * relational conditions are left to the validator); counts are within capacity; every
 * measurement is anywhere within its magnitude limit; the phase state is within its bounds.
 * Eva must find no alarm and prove every assertion of eva_checks.h. */
#include "eva_checks.h"
#include "pg_internal.h"

/* a gamma written by a single-pair law, fusion or blend */
static void check_gamma(double g)
{
    /*@ assert gamma_unit: 0.0 <= g <= 1.0; */
}

static void step(void)
{
    any_valid_config(&cfg);
    any_valid_input(&in);
    (void)pg_step(&cfg, &in, &out);
    check_step(&out, 1.0e3);
    check_report_finite(&out);
    pg_input_clear(&in);
}

static void laws(void)
{
    double g = 0.0;
    double u;
    double kin = any_in(0x1p-1074, 1.0e3);
    double kout = any_in(0x1p-1074, 1.0e3);
    double margin = any_in(0.0, PG_LIMIT_MARGIN);
    uint32_t n = (uint32_t)Frama_C_interval(2, (int)PG_MAX_SAMPLES);
    uint32_t i;
    any_vec_in(x, PG_LIMIT_POSITION);
    any_vec_in(v, PG_LIMIT_SPEED);
    any_vec_in(xh, PG_LIMIT_POSITION);
    for (i = 0u; i < PG_MAX_SAMPLES; ++i) {
        any_vec_in(samples[i], PG_LIMIT_POSITION);
        alpha[i] = any_in(0.0, 1.0e6);
    }
    (void)pg_orb_pair(x, v, xh, margin, kin, kout, (PgOrbSource)Frama_C_interval(0, 1), &g);
    check_gamma(g);
    if (pg_check_kappa(kin, kout) == PG_OK) {
        u = pg_orb_ratio(x, v, xh, margin);
        /*@ assert ratio_finite: \is_finite(u) && u <= PG_ORB_RATIO_MAX; */
        check_gamma(pg_orb_blend(u, kin, kout));
        check_gamma(pg_orb_shaped(u, kin, kout));
    }
    (void)pg_window_pair((const double(*)[3])samples, n, xh, margin, alpha,
                         any_in(PG_MIN_DISTANCE, 100.0), any_in(PG_MIN_DISTANCE, 100.0), &g);
    check_gamma(g);
    check_gamma(pg_window_blend(any_in(0.0, 1.0e300), any_in(0.0, 1.0e300), any_in(0.0, 1.0e300)));
    (void)pg_fuse(any_in(0.0, 1.0), any_in(0.0, 1.0), any_in(0.0, 1.0e6), any_in(0.0, 1.0e6),
                  (PgFusion)Frama_C_interval(0, 1), &g);
    check_gamma(g);
    any_valid_config(&cfg);
    (void)pg_ssm_pair(&cfg, x, v, xh, margin, any_in(0.0, PG_LIMIT_SPEED), &g);
    check_gamma(g);
    (void)pg_rsz_pair(x, xh, margin, any_in(0.0, 100.0), any_in(0.0, 1.0), &g);
    check_gamma(g);
}

static void phase(void)
{
    PgPhase s;
    PgPhase next;
    any_valid_config(&cfg);
    s.phi = any_in(0.0, 1.0);
    s.omega = any_in(0.0, 1.0e3);
    s.omega_rate = any_in(-1.0e9, 1.0e9);
    check_phase(&s, 1.0e3);
    (void)pg_phase_check(&cfg, &s);
    (void)pg_phase_advance(&cfg, &s, any_in(-1.0e3, 2.0e3), &next);
    check_phase(&next, 1.0e3);
    next = pg_phase_make(any_in(-2.0, 2.0), any_in(-1.0e4, 1.0e4));
    check_phase(&next, PG_LIMIT_PHASE_RATE);
}

static void config(void)
{
    pg_config_default(&c);
    (void)pg_config_validate(&c);
    any_valid_config(&c);
    (void)pg_config_validate(&c);
}

static void path_helpers(void)
{
    double pos[3];
    double dpos[3];
    uint32_t k;
    path.n = (uint32_t)Frama_C_interval(2, (int)PG_MAX_WAYPOINTS);
    path.cyclic = (uint8_t)Frama_C_interval(0, 1);
    for (k = 0u; k < PG_MAX_WAYPOINTS; ++k) {
        path.knot[k] = any_in(0.0, 1.0);
        any_vec_in(path.point[k], PG_LIMIT_POSITION);
    }
    (void)pg_path_validate(&path);
    (void)pg_path_eval(&path, any_in(-1.0e3, 1.0e3), pos, dpos);
    (void)pg_path_window(&path, any_in(-1.0e3, 1.0e3), any_in(0.0, 1.0),
                         (uint32_t)Frama_C_interval(1, (int)PG_MAX_WINDOW), samples);
    any_valid_config(&cfg);
    in.phase.phi = any_in(0.0, 1.0);
    (void)pg_path_fill_point(&path, &cfg, (uint32_t)Frama_C_interval(0, 15), &in);
}

int main(void)
{
    step();
    laws();
    phase();
    config();
    path_helpers();
    (void)pg_status_str((PgStatus)Frama_C_interval(-5, 40));
    (void)pg_fault_str((uint32_t)Frama_C_interval(0, 0x2000));
    (void)pg_version();
    (void)pg_build_info();
    return 0;
}
