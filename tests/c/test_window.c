/* Tests of kernel/src/pg_window.c: the Prognosis Window proximity psi, its blend and pair call.
 *
 * Oracle: golden vectors of the reference model (window.txt), whose blend is written the paper's
 * way (Eq. 13, 1 + cos(pi (psi_in - psi)/(psi_in - psi_out))), within 1e-12.
 * Invariants (seeded random): gamma in [0, 1]; the whole window inside r_in of a keypoint gives
 * 1, the whole window outside r_out gives 0; the blend is continuous at psi_out and psi_in and
 * monotone; a zero weight removes its sample; NaN/Inf -> 1 with the right status. */
#include "tc_pg.h"

static void golden(const char* dir)
{
    GvFile f;
    int k;
    static double samples[PG_MAX_SAMPLES + 1][3];
    double alpha[PG_MAX_SAMPLES + 1], xh[3], g;
    if (gv_load(&f, dir, "window") != 0) {
        return;
    }
    for (k = 0; k < f.n_cases; ++k) {
        const GvCase* c = &f.cases[k];
        const uint32_t n = (uint32_t)gv_int(c, "input.n_samples", 0);
        const double m = gv_num(c, "input.margin", 0);
        const double r_in = gv_num(c, "input.r_in", 0), r_out = gv_num(c, "input.r_out", 0);
        tc_begin("window/%s", c->name);
        if (!TC_CHECK(n <= PG_MAX_SAMPLES + 1u, "too many samples")) {
            (void)tc_end();
            continue;
        }
        gv_nums(c, "input.samples", &samples[0][0], 3 * (int)n);
        gv_nums(c, "input.alpha", alpha, gv_count(c, "input.alpha"));
        gv_nums(c, "input.xh", xh, 3);
        if (gv_int(c, "expect.valid", 0) == 1) {
            const double psi = pg_window_psi((const double(*)[3])samples, n, xh, m, alpha);
            const double psi_in = gv_num(c, "expect.psi_in", 0);
            const double psi_out = gv_num(c, "expect.psi_out", 0);
            TC_CLOSE(psi, gv_num(c, "expect.psi", 0), "psi");
            TC_CLOSE(pg_window_blend(psi, psi_in, psi_out), gv_num(c, "expect.blend", 0),
                     "blend");
        }
        tc_status_is(pg_window_pair((const double(*)[3])samples, n, xh, m, alpha, r_in, r_out,
                                    &g),
                     c, "expect.pair.status");
        TC_CLOSE(g, gv_num(c, "expect.pair.gamma", 0), "pair gamma");
        (void)tc_end();
    }
    gv_free(&f);
}

/* the paper's form of Eq. (13), to compare with the kernel's cos(pi - x) = -cos(x) form */
static double paper_blend(double psi, double psi_in, double psi_out)
{
    if (psi >= psi_in) {
        return 1.0;
    }
    if (psi < psi_out) {
        return 0.0;
    }
    return 0.5 * (1.0 + cos(3.14159265358979323846 * (psi_in - psi) / (psi_in - psi_out)));
}

/* n samples in random directions around xh at surface distances (minus margin) in [lo, hi) */
static void place_around(double s[][3], uint32_t n, const double xh[3], double margin, double lo,
                         double hi)
{
    uint32_t i;
    int j;
    for (i = 0; i < n; ++i) {
        double dir[3], len;
        const double d = margin + tc_rng_uniform(lo, hi);
        do {
            tc_rng_vec(dir, -1.0, 1.0);
            len = sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
        } while (len < 1e-3);
        for (j = 0; j < 3; ++j) {
            s[i][j] = xh[j] + dir[j] / len * d;
        }
    }
}

static void random_properties(void)
{
    const long n = tc_begin_random(21u, 3000, "window random: spheres, range, monotone, weights");
    for (tc_state.draw = 0; tc_state.draw < n; ++tc_state.draw) {
        double s[PG_MAX_SAMPLES][3], alpha[PG_MAX_SAMPLES], xh[3], g, psi;
        const uint32_t ns = 2u + tc_rng_below(PG_MAX_SAMPLES - 1u);
        const double r_in = tc_rng_uniform(0.01, 0.3);
        const double r_out = r_in * tc_rng_uniform(1.0, 4.0);
        const double margin = tc_rng_uniform(0.0, 0.05);
        uint32_t i;
        double psi_in, psi_out, sum = 0.0;
        tc_rng_vec(xh, -1.0, 1.0);
        for (i = 0; i < ns; ++i) {
            alpha[i] = tc_rng_uniform(0.0, 3.0);
            sum += alpha[i];
        }
        alpha[0] += 0.1;
        sum += 0.1;
        psi_in = sum / r_in;
        psi_out = sum / r_out;
        /* whole window strictly inside r_in (surface distance) */
        place_around(s, ns, xh, margin, 0.0, 0.999 * r_in);
        TC_CHECK(pg_window_pair((const double(*)[3])s, ns, xh, margin, alpha, r_in, r_out, &g) ==
                         PG_OK && tc_same(g, 1.0),
                 "whole window inside r_in: gamma %.17g", g);
        /* whole window outside r_out */
        place_around(s, ns, xh, margin, 1.001 * r_out, 3.0 * r_out);
        TC_CHECK(pg_window_pair((const double(*)[3])s, ns, xh, margin, alpha, r_in, r_out, &g) ==
                         PG_OK && tc_same(g, 0.0),
                 "whole window outside r_out: gamma %.17g", g);
        /* random window: range, the paper's form, monotone in psi */
        for (i = 0; i < ns; ++i) {
            tc_rng_vec(s[i], -1.0, 1.0);
        }
        psi = pg_window_psi((const double(*)[3])s, ns, xh, margin, alpha);
        g = pg_window_blend(psi, psi_in, psi_out);
        TC_CHECK(g >= 0.0 && g <= 1.0, "gamma %.17g outside [0, 1]", g);
        TC_CHECK(fabs(g - paper_blend(psi, psi_in, psi_out)) <= 1e-12,
                 "blend %.17g differs from Eq. (13) %.17g", g, paper_blend(psi, psi_in, psi_out));
        {
            const double t = tc_rng_uniform(psi_out, psi_in);
            const double up = t + tc_rng_uniform(0.0, psi_in - psi_out);
            TC_CHECK(pg_window_blend(up, psi_in, psi_out) >= pg_window_blend(t, psi_in, psi_out),
                     "blend not monotone");
        }
        /* a zero weight removes its sample: moving it anywhere changes nothing */
        alpha[ns - 1u] = 0.0;
        psi = pg_window_psi((const double(*)[3])s, ns, xh, margin, alpha);
        memcpy(s[ns - 1u], xh, sizeof xh);
        TC_CHECK(tc_close(pg_window_psi((const double(*)[3])s, ns, xh, margin, alpha), psi,
                          TC_TOL),
                 "zero-weight sample still counts");
    }
    (void)tc_end();
}

static void boundaries_and_faults(void)
{
    static const double xh[3] = {0.0, 0.0, 0.0};
    double s[4][3] = {{0.0, 0.0, 0.0}, {0.1, 0.0, 0.0}, {0.2, 0.0, 0.0}, {0.3, 0.0, 0.0}};
    const double alpha[4] = {1.0, 1.0, 1.0, 1.0};
    double g = 0.0;
    tc_begin("window blend: ends and continuity");
    TC_CHECK(tc_same(pg_window_blend(4.0, 4.0, 2.0), 1.0), "psi_in not 1");
    TC_CHECK(pg_window_blend(2.0, 4.0, 2.0) <= 1e-15, "jump at psi_out");
    TC_CHECK(tc_same(pg_window_blend(nextafter(2.0, 0.0), 4.0, 2.0), 0.0), "below psi_out");
    TC_CHECK(pg_window_blend(nextafter(4.0, 0.0), 4.0, 2.0) >= 1.0 - 1e-12, "jump at psi_in");
    TC_CHECK(fabs(pg_window_blend(3.0, 4.0, 2.0) - 0.5) <= 1e-15, "midpoint");
    TC_CHECK(pg_window_blend(2.5, 4.0, 2.0) < 0.5, "lower half above 0.5: sign of the blend");
    TC_CHECK(tc_same(pg_window_blend(3.0, 3.0, 3.0), 1.0), "degenerate step at");
    TC_CHECK(tc_same(pg_window_blend(nextafter(3.0, 0.0), 3.0, 3.0), 0.0), "degenerate below");
    TC_CHECK(tc_same(pg_window_blend(nan(""), 4.0, 2.0), 1.0), "NaN psi must brake");
    /* just below psi_in, the blend argument (psi - lo) / (psi_in - lo) rounds to exactly 1
     * ((2 - 2^-53) rounds to 2): the cosine blend's t == 1 end gives 1 */
    TC_CHECK(tc_same(pg_window_blend(nextafter(1.0, 0.0), 1.0, -1.0), 1.0), "blend at t == 1");
    (void)tc_end();
    tc_begin("window pair: bad input -> gamma 1");
    s[2][1] = nan("");
    TC_CHECK(pg_window_pair((const double(*)[3])s, 4u, xh, 0.0, alpha, 0.05, 0.15, &g) ==
                     PG_ERR_NONFINITE && tc_same(g, 1.0), "NaN sample");
    s[2][1] = 101.0;
    g = 0.0;
    TC_CHECK(pg_window_pair((const double(*)[3])s, 4u, xh, 0.0, alpha, 0.05, 0.15, &g) ==
                     PG_ERR_RANGE && tc_same(g, 1.0), "far sample");
    s[2][1] = 0.0;
    g = 0.0;
    TC_CHECK(pg_window_pair((const double(*)[3])s, 1u, xh, 0.0, alpha, 0.05, 0.15, &g) ==
                     PG_ERR_CFG_WINDOW_N && tc_same(g, 1.0), "one sample");
    g = 0.0;
    TC_CHECK(pg_window_pair((const double(*)[3])s, 4u, xh, 0.0, alpha, 0.2, 0.15, &g) ==
                     PG_ERR_CFG_R_OUT && tc_same(g, 1.0), "r_out below r_in");
    TC_CHECK(pg_window_pair(NULL, 4u, xh, 0.0, alpha, 0.05, 0.15, &g) == PG_ERR_NULL &&
                 tc_same(g, 1.0), "NULL samples");
    g = 0.0;
    TC_CHECK(pg_window_pair((const double(*)[3])s, 4u, NULL, 0.0, alpha, 0.05, 0.15, &g) ==
                     PG_ERR_NULL && tc_same(g, 1.0), "NULL keypoint");
    g = 0.0;
    TC_CHECK(pg_window_pair((const double(*)[3])s, 4u, xh, 0.0, NULL, 0.05, 0.15, &g) ==
                     PG_ERR_NULL && tc_same(g, 1.0), "NULL weights");
    TC_CHECK(pg_window_pair((const double(*)[3])s, 4u, xh, 0.0, alpha, 0.05, 0.15, NULL) ==
                 PG_ERR_NULL, "NULL gamma");
    (void)tc_end();
    tc_begin("window psi reads at most PG_MAX_SAMPLES samples");
    {
        /* one sample and weight past the capacity: a close sample with a large weight there
         * would raise psi if it were read */
        static double big[PG_MAX_SAMPLES + 1u][3];
        static double w[PG_MAX_SAMPLES + 1u];
        uint32_t i;
        double want = 0.0;
        for (i = 0; i < PG_MAX_SAMPLES; ++i) {
            big[i][0] = 1.0 + 0.01 * (double)i;
            w[i] = 1.0;
            want += 1.0 / big[i][0];
        }
        big[PG_MAX_SAMPLES][0] = 0.0;
        w[PG_MAX_SAMPLES] = 1.0e6;
        TC_CLOSE(pg_window_psi((const double(*)[3])big, PG_MAX_SAMPLES + 1u, xh, 0.0, w), want,
                 "psi over the capacity");
        TC_CLOSE(pg_window_psi((const double(*)[3])big, PG_MAX_SAMPLES, xh, 0.0, w), want,
                 "psi at the capacity");
        /* the checked pair refuses more samples than the capacity before reading any */
        g = 0.0;
        TC_CHECK(pg_window_pair((const double(*)[3])big, PG_MAX_SAMPLES + 1u, xh, 0.0, w, 0.05,
                                0.15, &g) == PG_ERR_CFG_WINDOW_N && tc_same(g, 1.0),
                 "pair beyond the capacity");
        g = -1.0;
        TC_CHECK(pg_window_pair((const double(*)[3])big, PG_MAX_SAMPLES, xh, 0.0, w, 0.05, 0.15,
                                &g) == PG_OK && g >= 0.0 && g <= 1.0, "pair at the capacity");
    }
    (void)tc_end();
}

int main(int argc, char** argv)
{
    tc_state.binary = "test_window";
    golden(gv_dir(argc, argv));
    boundaries_and_faults();
    random_properties();
    return tc_summary();
}
