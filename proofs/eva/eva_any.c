/* proofs/eva/eva_any.c: Eva harness (b): every public entry point with any bit pattern in every
 * measurement: every double may be any finite value, +-0, +-Inf or any NaN; counts, flags and
 * enums any value of their type (Frama_C_make_unknown). The configuration of pg_step is any one
 * within the validator's ranges (a bad one ends the tick before any law, see eva_valid.c and the
 * WP contract of pg_config_validate); the single-pair laws and pg_fuse get any bytes in their
 * parameters too. Eva must find no alarm and prove every assertion of eva_checks.h. */
#include "eva_checks.h"


static void step(void)
{
    PgStatus st;
    any_valid_config(&cfg);
    ANY_BYTES(in);
    st = pg_step(&cfg, &in, &out);
    check_step(&out, 1.0e3);
    /* the reported distances and ratios are finite on every fault path here; a tick that passes
     * pg_input_check has every measurement within its limit and its counts within capacity,
     * which is harness (a)'s domain, where check_report_finite is proved (Eva cannot carry
     * pg_input_check's verdict over the arrays back to the cells the scan reads) */
    if (st != PG_OK) {
        check_report_finite(&out);
    }
    /* a configuration with any bytes: only the fail-safe gamma can be asserted here */
    ANY_BYTES(cfg);
    (void)pg_step(&cfg, &in, &out);
    /*@ assert gamma_range_any_cfg: 0.0 <= out.gamma <= 1.0; */
}

static void laws(void)
{
    double g = 0.0;
    uint32_t n;
    PgOrbSource src;
    PgFusion fusion;
    any_vec(x);
    any_vec(v);
    any_vec(xh);
    ANY_BYTES(samples);
    ANY_BYTES(alpha);
    ANY_BYTES(n);
    ANY_BYTES(src);
    ANY_BYTES(fusion);
    (void)pg_orb_pair(x, v, xh, any_double(), any_double(), any_double(), src, &g);
    /*@ assert orb_pair_gamma: 0.0 <= g <= 1.0; */
    (void)pg_window_pair((const double(*)[3])samples, n, xh, any_double(), alpha, any_double(),
                         any_double(), &g);
    /*@ assert window_pair_gamma: 0.0 <= g <= 1.0; */
    g = pg_window_blend(any_double(), any_double(), any_double());
    /*@ assert window_blend_gamma: 0.0 <= g <= 1.0; */
    (void)pg_fuse(any_double(), any_double(), any_double(), any_double(), fusion, &g);
    /*@ assert fuse_gamma: 0.0 <= g <= 1.0; */
    ANY_BYTES(cfg);
    (void)pg_ssm_pair(&cfg, x, v, xh, any_double(), any_double(), &g);
    /*@ assert ssm_pair_gamma: 0.0 <= g <= 1.0; */
    (void)pg_rsz_pair(x, xh, any_double(), any_double(), any_double(), &g);
    /*@ assert rsz_pair_gamma: 0.0 <= g <= 1.0; */
}

static void phase(void)
{
    PgPhase s;
    PgPhase next;
    any_valid_config(&cfg);
    ANY_BYTES(s);
    (void)pg_phase_check(&cfg, &s);
    (void)pg_phase_advance(&cfg, &s, any_double(), &next);
    check_phase(&next, 1.0e3);
    next = pg_phase_make(any_double(), any_double());
    check_phase(&next, PG_LIMIT_PHASE_RATE);
    ANY_BYTES(cfg);
    (void)pg_phase_advance(&cfg, &s, any_double(), &next);
}

static void path_helpers(void)
{
    double pos[3];
    double dpos[3];
    uint32_t n;
    ANY_BYTES(path);
    ANY_BYTES(n);
    (void)pg_path_validate(&path);
    (void)pg_path_eval(&path, any_double(), pos, dpos);
    (void)pg_path_window(&path, any_double(), any_double(), n, samples);
    ANY_BYTES(cfg);
    ANY_BYTES(in);
    ANY_BYTES(n);
    (void)pg_path_fill_point(&path, &cfg, n, &in);
}

/* NULL pointers wherever the contracts allow them: the guards run and the fail-safe gamma is 1 */
static void nulls(void)
{
    double g = 0.0;
    double pos[3];
    double dpos[3];
    PgPhase s;
    PgPhase next;
    any_valid_config(&cfg);
    ANY_BYTES(s);
    (void)pg_step(NULL, &in, &out);
    /*@ assert null_step_cfg: out.gamma == 1.0; */
    (void)pg_step(&cfg, NULL, &out);
    /*@ assert null_step_in: out.gamma == 1.0; */
    (void)pg_step(&cfg, &in, NULL);
    (void)pg_orb_pair(NULL, v, xh, 0.0, 1.0, 1.0, PG_ORB_SHAPED, &g);
    /*@ assert null_orb: g == 1.0; */
    (void)pg_orb_pair(x, v, xh, 0.0, 1.0, 1.0, PG_ORB_SHAPED, NULL);
    g = 0.0;
    (void)pg_window_pair(NULL, 2u, xh, 0.0, alpha, 1.0, 1.0, &g);
    /*@ assert null_window: g == 1.0; */
    (void)pg_window_pair((const double(*)[3])samples, 2u, xh, 0.0, alpha, 1.0, 1.0, NULL);
    (void)pg_fuse(0.0, 0.0, 1.0, 1.0, PG_FUSION_MAX, NULL);
    g = 0.0;
    (void)pg_ssm_pair(NULL, x, v, xh, 0.0, 0.0, &g);
    /*@ assert null_ssm: g == 1.0; */
    (void)pg_ssm_pair(&cfg, x, v, xh, 0.0, 0.0, NULL);
    g = 0.0;
    (void)pg_rsz_pair(NULL, xh, 0.0, 1.0, 0.5, &g);
    /*@ assert null_rsz: g == 1.0; */
    (void)pg_rsz_pair(x, xh, 0.0, 1.0, 0.5, NULL);
    (void)pg_config_validate(NULL);
    (void)pg_phase_check(NULL, &s);
    (void)pg_phase_check(&cfg, NULL);
    (void)pg_phase_advance(NULL, &s, 0.0, &next);
    (void)pg_phase_advance(&cfg, &s, 0.0, NULL);
    (void)pg_path_validate(NULL);
    (void)pg_path_eval(NULL, 0.0, pos, dpos);
    (void)pg_path_eval(&path, 0.0, NULL, dpos);
    (void)pg_path_window(&path, 0.0, 0.0, 1u, NULL);
    (void)pg_path_fill_point(NULL, &cfg, 0u, &in);
    (void)pg_path_fill_point(&path, NULL, 0u, &in);
    (void)pg_path_fill_point(&path, &cfg, 0u, NULL);
    pg_input_clear(NULL);
}

int main(void)
{
    step();
    nulls();
    laws();
    phase();
    path_helpers();
    ANY_BYTES(c);
    (void)pg_config_validate(&c);
    {
        PgStatus st;
        uint32_t bit;
        ANY_BYTES(st);
        ANY_BYTES(bit);
        (void)pg_status_str(st);
        (void)pg_fault_str(bit);
    }
    return 0;
}
