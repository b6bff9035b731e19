/* Tests of kernel/src/pg_orb.c: the Impulse Orb ratio, blend, shaped fixed point and pair call.
 *
 * Oracle: the golden vectors of the reference model (tests/data/golden/orb.txt) within 1e-12.
 * Invariants (seeded random): gamma in [0, 1]; NaN/Inf -> 1 with PG_ERR_NONFINITE; the blend is
 * 0 below lo and 1 from hi on and continuous at both; monotone in u; a robot at rest or moving
 * away gets 0; the shaped gamma solves gamma = blend((1 - gamma) u) and never exceeds the
 * nominal one. */
#include "tc_pg.h"

static void golden(const char* dir)
{
    GvFile f;
    int k;
    double x[3], v[3], xh[3], g;
    if (gv_load(&f, dir, "orb") != 0) {
        return;
    }
    for (k = 0; k < f.n_cases; ++k) {
        const GvCase* c = &f.cases[k];
        const double m = gv_num(c, "input.margin", 0);
        const double ki = gv_num(c, "input.kappa_in", 0);
        const double ko = gv_num(c, "input.kappa_out", 0);
        tc_begin("orb/%s", c->name);
        gv_nums(c, "input.x", x, 3);
        gv_nums(c, "input.v", v, 3);
        gv_nums(c, "input.xh", xh, 3);
        if (gv_int(c, "expect.valid", 0) == 1) {
            const double u = pg_orb_ratio(x, v, xh, m);
            TC_CLOSE(u, gv_num(c, "expect.u", 0), "u");
            TC_CLOSE(pg_orb_blend(u, ki, ko), gv_num(c, "expect.blend", 0), "blend");
            TC_CLOSE(pg_orb_shaped(u, ki, ko), gv_num(c, "expect.shaped", 0), "shaped");
        }
        tc_status_is(pg_orb_pair(x, v, xh, m, ki, ko, PG_ORB_NOMINAL, &g), c,
                     "expect.pair_nominal.status");
        TC_CLOSE(g, gv_num(c, "expect.pair_nominal.gamma", 0), "pair nominal gamma");
        tc_status_is(pg_orb_pair(x, v, xh, m, ki, ko, PG_ORB_SHAPED, &g), c,
                     "expect.pair_shaped.status");
        TC_CLOSE(g, gv_num(c, "expect.pair_shaped.gamma", 0), "pair shaped gamma");
        (void)tc_end();
    }
    gv_free(&f);
}

/* blend at and around its ends, for a few kappa pairs */
static void blend_boundaries(void)
{
    static const double kin[] = {0.05, 0.5, 1.0, 7.0};
    static const double ratio[] = {1.0, 1.5, 3.0, 10.0};
    size_t i, j;
    tc_begin("orb blend: 0 below lo, 1 from hi, continuous at both");
    for (i = 0; i < 4; ++i) {
        for (j = 0; j < 4; ++j) {
            const double ki = kin[i], ko = kin[i] * ratio[j];
            const double lo = 0.5 / ko, hi = 0.5 / ki;
            TC_CHECK(tc_same(pg_orb_blend(nextafter(lo, 0.0), ki, ko), 0.0), "below lo not 0");
            TC_CHECK(tc_same(pg_orb_blend(-1.0, ki, ko), 0.0), "negative u not 0");
            TC_CHECK(tc_same(pg_orb_blend(hi, ki, ko), 1.0), "at hi not 1");
            TC_CHECK(tc_same(pg_orb_blend(1e9, ki, ko), 1.0), "contact not 1");
            if (hi > lo) {
                TC_CHECK(pg_orb_blend(lo, ki, ko) <= 1e-12, "jump at lo: %.17g",
                         pg_orb_blend(lo, ki, ko));
                TC_CHECK(pg_orb_blend(nextafter(hi, 0.0), ki, ko) >= 1.0 - 1e-9,
                         "jump at hi: %.17g", pg_orb_blend(nextafter(hi, 0.0), ki, ko));
                TC_CHECK(fabs(pg_orb_blend(0.5 * (lo + hi), ki, ko) - 0.5) <= 1e-12,
                         "midpoint not 0.5");
            }
        }
    }
    /* kappa_in == kappa_out: a step at hi */
    TC_CHECK(tc_same(pg_orb_blend(nextafter(1.0, 0.0), 0.5, 0.5), 0.0), "step below");
    TC_CHECK(tc_same(pg_orb_blend(1.0, 0.5, 0.5), 1.0), "step at");
    TC_CHECK(tc_same(pg_orb_blend(nan(""), 0.5, 1.5), 1.0), "NaN u must brake");
    (void)tc_end();
}

static void random_properties(void)
{
    const long n = tc_begin_random(11u, 4000, "orb random: range, monotone, at rest, shaped");
    for (tc_state.draw = 0; tc_state.draw < n; ++tc_state.draw) {
        double x[3], v[3], xh[3], dir[3];
        const double ki = tc_rng_uniform(0.02, 2.0);
        const double ko = ki * tc_rng_uniform(1.0, 5.0);
        const double margin = tc_rng_uniform(0.0, 0.1);
        double u, u2, g, g2, gs, h, dist;
        int i;
        tc_rng_vec(x, -1.0, 1.0);
        tc_rng_vec(v, -1.0, 1.0);
        tc_rng_vec(xh, -1.0, 1.0);
        u = pg_orb_ratio(x, v, xh, margin);
        g = pg_orb_blend(u, ki, ko);
        TC_CHECK(g >= 0.0 && g <= 1.0, "gamma %.17g outside [0, 1]", g);
        /* monotone in u */
        u2 = u + tc_rng_uniform(0.0, 2.0);
        TC_CHECK(pg_orb_blend(u2, ki, ko) >= g, "blend not monotone at u = %.17g", u);
        /* closer along the same ray brakes at least as much while approaching */
        for (i = 0; i < 3; ++i) {
            dir[i] = x[i] + 0.5 * (xh[i] - x[i]);
        }
        if (pg_orb_ratio(x, v, xh, 0.0) > 0.0) {
            TC_CHECK(pg_orb_ratio(x, v, dir, 0.0) >= pg_orb_ratio(x, v, xh, 0.0) * (1 - 1e-12),
                     "ratio not larger closer along the ray");
        }
        /* at rest: nothing; moving away: nothing */
        {
            const double z[3] = {0.0, 0.0, 0.0};
            double away[3];
            for (i = 0; i < 3; ++i) {
                away[i] = -(xh[i] - x[i]) * tc_rng_uniform(0.01, 2.0);
            }
            TC_CHECK(tc_same(pg_orb_blend(pg_orb_ratio(x, z, xh, margin), ki, ko), 0.0),
                     "robot at rest brakes");
            TC_CHECK(pg_orb_ratio(x, away, xh, margin) <= 0.0, "moving away has u > 0");
            TC_CHECK(tc_same(pg_orb_blend(pg_orb_ratio(x, away, xh, margin), ki, ko), 0.0),
                     "moving away brakes");
        }
        /* shaped: solves its equation, bracketed to full precision, below the nominal */
        gs = pg_orb_shaped(u, ki, ko);
        TC_CHECK(gs >= 0.0 && gs <= g, "shaped %.17g outside [0, nominal %.17g]", gs, g);
        if (gs > 0.0) {
            h = gs - pg_orb_blend((1.0 - gs) * u, ki, ko);
            TC_CHECK(h >= 0.0 && h <= 1e-12 * (1.0 + fabs(u) / (0.5 / ki - 0.5 / ko + 1e-300)),
                     "fixed point residual %.3g", h);
            if (gs > 1e-9) {
                g2 = gs - 1e-9;
                TC_CHECK(g2 - pg_orb_blend((1.0 - g2) * u, ki, ko) < 0.0,
                         "shaped gamma not the smallest root");
            }
        }
        /* stand-off: straight ahead the nominal orb stops at |p| <= 2 kappa_in |v| */
        dist = 2.0 * ki * 0.3;
        {
            const double x0[3] = {0.0, 0.0, 0.0}, vx[3] = {0.3, 0.0, 0.0};
            const double in[3] = {dist * (1.0 - 1e-9), 0.0, 0.0};
            const double out[3] = {dist * (1.0 + 1e-6), 0.0, 0.0};
            TC_CHECK(tc_same(pg_orb_blend(pg_orb_ratio(x0, vx, in, 0.0), ki, ko), 1.0),
                     "not stopped inside the stand-off 2 kappa_in |v|");
            TC_CHECK(pg_orb_blend(pg_orb_ratio(x0, vx, out, 0.0), ki, ko) < 1.0,
                     "stopped outside the stand-off");
        }
    }
    (void)tc_end();
}

static void bad_arguments(void)
{
    const double x[3] = {0.0, 0.0, 0.0}, v[3] = {0.3, 0.0, 0.0}, xh[3] = {0.2, 0.0, 0.0};
    const long n = tc_begin_random(12u, 500, "orb pair: NaN/Inf/range -> gamma 1 and status");
    for (tc_state.draw = 0; tc_state.draw < n; ++tc_state.draw) {
        double a[3][3];
        double g = -7.0;
        const uint32_t which = tc_rng_below(3u), comp = tc_rng_below(3u);
        const double bad[] = {nan(""), TC_INF, -TC_INF, 150.0, -101.0};
        const uint32_t b = tc_rng_below(5u);
        PgStatus st;
        memcpy(a[0], x, sizeof x);
        memcpy(a[1], v, sizeof v);
        memcpy(a[2], xh, sizeof xh);
        a[which][comp] = bad[b];
        st = pg_orb_pair(a[0], a[1], a[2], 0.0, 0.5, 1.5,
                         (tc_rng_below(2u) != 0u) ? PG_ORB_SHAPED : PG_ORB_NOMINAL, &g);
        TC_CHECK(tc_same(g, 1.0), "gamma %.17g on bad input", g);
        TC_CHECK(st == ((b < 3u) ? PG_ERR_NONFINITE : PG_ERR_RANGE), "status %s",
                 pg_status_str(st));
    }
    (void)tc_end();
    tc_begin("orb pair: NULL and bad parameters");
    {
        double g = 0.0;
        TC_CHECK(pg_orb_pair(NULL, v, xh, 0.0, 0.5, 1.5, PG_ORB_NOMINAL, &g) == PG_ERR_NULL,
                 "NULL x");
        TC_CHECK(tc_same(g, 1.0), "NULL x: gamma %g", g);
        TC_CHECK(pg_orb_pair(x, v, xh, 0.0, 0.5, 1.5, PG_ORB_NOMINAL, NULL) == PG_ERR_NULL,
                 "NULL gamma");
        g = 0.0;
        TC_CHECK(pg_orb_pair(x, NULL, xh, 0.0, 0.5, 1.5, PG_ORB_NOMINAL, &g) == PG_ERR_NULL &&
                     tc_same(g, 1.0), "NULL v");
        g = 0.0;
        TC_CHECK(pg_orb_pair(x, v, NULL, 0.0, 0.5, 1.5, PG_ORB_SHAPED, &g) == PG_ERR_NULL &&
                     tc_same(g, 1.0), "NULL xh");
        g = 0.0;
        TC_CHECK(pg_orb_pair(x, v, xh, 0.0, 0.5, 1.5, (PgOrbSource)-1, &g) ==
                     PG_ERR_CFG_ORB_SOURCE && tc_same(g, 1.0), "source -1");
        g = 0.0;
        TC_CHECK(pg_orb_pair(x, v, xh, 0.0, 0.5, 1.5, (PgOrbSource)7, &g) ==
                     PG_ERR_CFG_ORB_SOURCE && tc_same(g, 1.0), "bad source");
        g = 0.0;
        TC_CHECK(pg_orb_pair(x, v, xh, 0.0, 2.0, 1.5, PG_ORB_NOMINAL, &g) ==
                     PG_ERR_CFG_KAPPA_OUT && tc_same(g, 1.0), "kappa_out below kappa_in");
    }
    (void)tc_end();
    /* a contact is inside the inner sphere for every valid kappa: at kappa_in 1e-10 (accepted
     * before PG_KAPPA_MIN) it gave PG_OK with gamma 0.0955 */
    tc_begin("orb pair: smallest kappa_in, contact and below the bound");
    {
        const double at[3] = {0.3, -0.2, 0.5};
        const double moving[3] = {1.0, 0.0, 0.0};
        const double tiny[] = {1.0e-10, 5.0e-10, nextafter(PG_KAPPA_MIN, 0.0), 0.0, -PG_KAPPA_MIN};
        uint32_t i;
        for (i = 0u; i < 2u; ++i) {
            const PgOrbSource src = (i == 0u) ? PG_ORB_NOMINAL : PG_ORB_SHAPED;
            double g = 0.0;
            const PgStatus st = pg_orb_pair(at, moving, at, 0.0, PG_KAPPA_MIN, 1.0e3, src, &g);
            TC_CHECK(st == PG_OK && ((src == PG_ORB_SHAPED) ? (g > 0.99) : tc_same(g, 1.0)),
                     "contact at kappa_in = PG_KAPPA_MIN: %s, gamma %.17g", pg_status_str(st), g);
        }
        for (i = 0u; i < (uint32_t)(sizeof tiny / sizeof tiny[0]); ++i) {
            double g = 0.0;
            TC_CHECK(pg_orb_pair(at, moving, at, 0.0, tiny[i], 1.0e3, PG_ORB_NOMINAL, &g) ==
                         PG_ERR_CFG_KAPPA_IN && tc_same(g, 1.0), "kappa_in %g accepted", tiny[i]);
            g = 0.0;
            TC_CHECK(pg_orb_pair(at, moving, at, 0.0, PG_KAPPA_MIN, tiny[i], PG_ORB_NOMINAL, &g) ==
                         PG_ERR_CFG_KAPPA_OUT && tc_same(g, 1.0), "kappa_out %g accepted",
                     tiny[i]);
        }
    }
    (void)tc_end();
}

int main(int argc, char** argv)
{
    tc_state.binary = "test_orb";
    golden(gv_dir(argc, argv));
    blend_boundaries();
    random_properties();
    bad_arguments();
    return tc_summary();
}
