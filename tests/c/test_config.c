/* Tests of kernel/src/pg_config.c: defaults and the validator.
 *
 * Oracle: golden cases of the reference model (config.txt): every parameter at bad and boundary
 * values, the status naming it.
 * Invariants: the defaults are the PG_DEFAULT_* values and validate; for every parameter a NaN,
 * an infinity and an out-of-range value each give the status that names that parameter (and
 * only that one: every other field stays valid); the first bad parameter is the one named. */
#include <stddef.h>

#include "tc_pg.h"

static void golden(const char* dir)
{
    GvFile f;
    int k;
    PgConfig cfg;
    if (gv_load(&f, dir, "config") != 0) {
        return;
    }
    for (k = 0; k < f.n_cases; ++k) {
        const GvCase* c = &f.cases[k];
        tc_begin("config/%s", c->name);
        pg_config_default(&cfg);
        tc_config_from(&cfg, c, "config.");
        tc_status_is(pg_config_validate(&cfg), c, "expect.status");
        (void)tc_end();
    }
    gv_free(&f);
}

static void defaults(void)
{
    PgConfig cfg;
    uint32_t i;
    tc_begin("config defaults are PG_DEFAULT_* and validate");
    memset(&cfg, 0xFF, sizeof cfg);
    pg_config_default(&cfg);
    TC_CHECK(pg_config_validate(&cfg) == PG_OK, "defaults do not validate");
    TC_CHECK(tc_same(cfg.kappa_in, PG_DEFAULT_KAPPA_IN) &&
                 tc_same(cfg.kappa_out, PG_DEFAULT_KAPPA_OUT) &&
                 cfg.window_n == PG_DEFAULT_WINDOW_N &&
                 tc_same(cfg.window_delta, PG_DEFAULT_WINDOW_DELTA) &&
                 tc_same(cfg.r_in_h, PG_DEFAULT_R_IN_H) &&
                 tc_same(cfg.r_out_h, PG_DEFAULT_R_OUT_H) &&
                 tc_same(cfg.beta_io, PG_DEFAULT_BETA_IO) &&
                 tc_same(cfg.beta_pw, PG_DEFAULT_BETA_PW) &&
                 tc_same(cfg.rsz_radius, PG_DEFAULT_RSZ_RADIUS) &&
                 tc_same(cfg.rsz_speed_factor, PG_DEFAULT_RSZ_SPEED_FACTOR) &&
                 tc_same(cfg.ssm_human_speed, PG_DEFAULT_SSM_HUMAN_SPEED) &&
                 tc_same(cfg.ssm_reaction_time, PG_DEFAULT_SSM_REACTION_TIME) &&
                 tc_same(cfg.ssm_deceleration, PG_DEFAULT_SSM_DECELERATION) &&
                 tc_same(cfg.ssm_intrusion, PG_DEFAULT_SSM_INTRUSION) &&
                 tc_same(cfg.ssm_robot_uncertainty, PG_DEFAULT_SSM_ROBOT_UNCERTAINTY) &&
                 tc_same(cfg.sensor_uncertainty, PG_DEFAULT_SENSOR_UNCERTAINTY) &&
                 tc_same(cfg.max_age, PG_DEFAULT_MAX_AGE) && tc_same(cfg.omega, PG_DEFAULT_OMEGA) &&
                 tc_same(cfg.dt, PG_DEFAULT_DT) &&
                 tc_same(cfg.phase_acc_max, PG_DEFAULT_PHASE_ACC_MAX) &&
                 tc_same(cfg.phase_jerk_max, PG_DEFAULT_PHASE_JERK_MAX),
             "a default differs from pg_defaults.h");
    TC_CHECK(cfg.orb_source == PG_ORB_NOMINAL && cfg.fusion == PG_FUSION_MEAN &&
                 cfg.law == PG_LAW_FUSED && cfg.ssm_floor == 0u &&
                 cfg.phase_mode == PG_PHASE_CLAMP, "default enums");
    TC_CHECK(tc_same(cfg.alpha[0], PG_DEFAULT_ALPHA_0) &&
                 tc_same(cfg.alpha[1], PG_DEFAULT_ALPHA_1) &&
                 tc_same(cfg.alpha[2], PG_DEFAULT_ALPHA_2) &&
                 tc_same(cfg.alpha[3], PG_DEFAULT_ALPHA_3), "default alpha");
    for (i = 4u; i < PG_MAX_SAMPLES; ++i) {
        TC_CHECK(tc_same(cfg.alpha[i], 0.0), "alpha[%u] not cleared", i);
    }
    pg_config_default(NULL);
    TC_CHECK(pg_config_validate(NULL) == PG_ERR_NULL, "NULL config");
    (void)tc_end();
}

typedef struct {
    const char* name;
    size_t offset;       /* of a double field in PgConfig */
    double out_of_range; /* a finite value beyond the range */
    PgStatus status;
} TcParam;

#define TC_PARAM(field, bad, st) {#field, offsetof(PgConfig, field), (bad), (st)}

static void each_parameter(void)
{
    static const TcParam params[] = {
        TC_PARAM(kappa_in, 0.0, PG_ERR_CFG_KAPPA_IN),
        TC_PARAM(kappa_in, 9.99e-4, PG_ERR_CFG_KAPPA_IN),
        TC_PARAM(kappa_out, 0.1, PG_ERR_CFG_KAPPA_OUT),
        TC_PARAM(window_delta, 1.5, PG_ERR_CFG_WINDOW_DELTA),
        TC_PARAM(r_in_h, 0.0, PG_ERR_CFG_R_IN),
        TC_PARAM(r_out_h, 0.01, PG_ERR_CFG_R_OUT),
        TC_PARAM(beta_io, -1.0, PG_ERR_CFG_BETA),
        TC_PARAM(beta_pw, 2e6, PG_ERR_CFG_BETA),
        TC_PARAM(ssm_human_speed, -0.5, PG_ERR_CFG_SSM),
        TC_PARAM(ssm_reaction_time, -0.1, PG_ERR_CFG_SSM),
        TC_PARAM(ssm_deceleration, 0.0, PG_ERR_CFG_SSM),
        TC_PARAM(ssm_intrusion, -0.1, PG_ERR_CFG_SSM),
        TC_PARAM(ssm_robot_uncertainty, -0.1, PG_ERR_CFG_SSM),
        TC_PARAM(rsz_radius, -0.1, PG_ERR_CFG_RSZ),
        TC_PARAM(rsz_speed_factor, 1.5, PG_ERR_CFG_RSZ),
        TC_PARAM(max_age, -1.0, PG_ERR_CFG_MAX_AGE),
        TC_PARAM(sensor_uncertainty, -0.01, PG_ERR_CFG_UNCERTAINTY),
        TC_PARAM(omega, -0.1, PG_ERR_CFG_OMEGA),
        TC_PARAM(dt, 0.0, PG_ERR_CFG_DT),
        TC_PARAM(phase_acc_max, 0.0, PG_ERR_CFG_LIMITER),
        TC_PARAM(phase_jerk_max, -1.0, PG_ERR_CFG_LIMITER),
    };
    PgConfig cfg;
    size_t i, j;
    const double bad[3] = {nan(""), TC_INF, -TC_INF};
    tc_begin("config validator names each bad parameter");
    for (i = 0; i < sizeof params / sizeof params[0]; ++i) {
        for (j = 0; j < 4u; ++j) {
            double* field;
            PgStatus st;
            pg_config_default(&cfg);
            field = (double*)((char*)&cfg + params[i].offset);
            *field = (j < 3u) ? bad[j] : params[i].out_of_range;
            st = pg_config_validate(&cfg);
            TC_CHECK(st == params[i].status, "%s = %g: got %s, want %s", params[i].name, *field,
                     pg_status_str(st), pg_status_str(params[i].status));
        }
    }
    /* the integer and enum fields */
    pg_config_default(&cfg);
    cfg.window_n = 0u;
    TC_CHECK(pg_config_validate(&cfg) == PG_ERR_CFG_WINDOW_N, "window_n = 0");
    cfg.window_n = PG_MAX_WINDOW + 1u;
    TC_CHECK(pg_config_validate(&cfg) == PG_ERR_CFG_WINDOW_N, "window_n too large");
    pg_config_default(&cfg);
    cfg.alpha[2] = -1.0;
    TC_CHECK(pg_config_validate(&cfg) == PG_ERR_CFG_ALPHA, "negative alpha");
    /* the largest weight must be at least PG_ALPHA_MIN; a weight beyond window_n is not read */
    for (j = 0u; j <= cfg.window_n; ++j) {
        cfg.alpha[j] = 0.9 * PG_ALPHA_MIN;
    }
    cfg.alpha[cfg.window_n + 1u] = 1.0;
    TC_CHECK(pg_config_validate(&cfg) == PG_ERR_CFG_ALPHA, "every weight below PG_ALPHA_MIN");
    cfg.alpha[cfg.window_n] = PG_ALPHA_MIN;
    TC_CHECK(pg_config_validate(&cfg) == PG_OK, "one weight at PG_ALPHA_MIN");
    pg_config_default(&cfg);
    cfg.beta_io = 0.0;
    cfg.beta_pw = 0.0;
    TC_CHECK(pg_config_validate(&cfg) == PG_ERR_CFG_BETA_ZERO, "both weights zero");
    pg_config_default(&cfg);
    cfg.orb_source = PG_ORB_SOURCE_COUNT;
    TC_CHECK(pg_config_validate(&cfg) == PG_ERR_CFG_ORB_SOURCE, "orb_source");
    pg_config_default(&cfg);
    cfg.fusion = PG_FUSION_COUNT;
    TC_CHECK(pg_config_validate(&cfg) == PG_ERR_CFG_FUSION, "fusion");
    pg_config_default(&cfg);
    cfg.law = PG_LAW_COUNT;
    TC_CHECK(pg_config_validate(&cfg) == PG_ERR_CFG_LAW, "law");
    pg_config_default(&cfg);
    cfg.ssm_floor = 2u;
    TC_CHECK(pg_config_validate(&cfg) == PG_ERR_CFG_LAW, "ssm_floor");
    pg_config_default(&cfg);
    cfg.phase_mode = PG_PHASE_MODE_COUNT;
    TC_CHECK(pg_config_validate(&cfg) == PG_ERR_CFG_PHASE_MODE, "phase_mode");
    /* an enum below its first constant (a cast from a bad integer) is as bad as one past it */
    pg_config_default(&cfg);
    cfg.orb_source = (PgOrbSource)-1;
    TC_CHECK(pg_config_validate(&cfg) == PG_ERR_CFG_ORB_SOURCE, "orb_source -1");
    pg_config_default(&cfg);
    cfg.fusion = (PgFusion)-1;
    TC_CHECK(pg_config_validate(&cfg) == PG_ERR_CFG_FUSION, "fusion -1");
    pg_config_default(&cfg);
    cfg.law = (PgLaw)-1;
    TC_CHECK(pg_config_validate(&cfg) == PG_ERR_CFG_LAW, "law -1");
    pg_config_default(&cfg);
    cfg.phase_mode = (PgPhaseMode)-1;
    TC_CHECK(pg_config_validate(&cfg) == PG_ERR_CFG_PHASE_MODE, "phase_mode -1");
    /* the first bad parameter is named */
    pg_config_default(&cfg);
    cfg.dt = 0.0;
    cfg.kappa_in = -1.0;
    TC_CHECK(pg_config_validate(&cfg) == PG_ERR_CFG_KAPPA_IN, "first of two");
    (void)tc_end();
}

int main(int argc, char** argv)
{
    tc_state.binary = "test_config";
    golden(gv_dir(argc, argv));
    defaults();
    each_parameter();
    return tc_summary();
}
