/* phaseguard: one control tick: check, evaluate every law over every pair, fuse, limit, advance. */
#include "phaseguard/pg_step.h"

#include <stddef.h>

#include "phaseguard/pg_config.h"
#include "phaseguard/pg_laws.h"
#include "phaseguard/pg_phase.h"
#include "pg_internal.h"
#include "pg_math.h"

/* Largest value of each law's monotone quantity over the pairs, and who decided it. */
typedef struct {
    double orb_ratio;
    double psi;
    double gamma_ssm;
    double gamma_rsz;
    double min_distance;
    uint32_t near[PG_MAX_ROBOT_POINTS]; /* per robot point the keypoint nearest to it among the
                                         * pairs whose distance was evaluated, else 0 */
    PgPair pair_io;
    PgPair pair_pw;
    PgPair pair_ssm;
    PgPair pair_rsz;
} PgExtremes;

static PgPair pair_make(uint32_t robot, uint32_t human)
{
    PgPair p;
    p.robot = (int32_t)robot;
    p.human = (int32_t)human;
    return p;
}

/* ---- the scan over pairs ---------------------------------------------------------------------
 * Every law needs only an extreme over the pairs: the largest orb ratio and window proximity, the
 * smallest distance and SSM speed limit, the first pair inside the Reduced Speed Zone. A pair
 * whose cheap bound (products and sums only, no square root, no division) shows that it cannot
 * change the running extreme is skipped; every other pair is evaluated with the laws' own
 * functions (pg_orb_ratio, pg_window_psi, pg_ssm_speed_limit), in the same order as a plain scan.
 * The bounds carry a relative slack of about 1e-6, ten orders of magnitude above the rounding
 * they must absorb, so a skipped pair never changes a result: the output is bit-identical to
 * evaluating every pair (tests/equiv/kernel_equiv.c). With nothing to skip (docs/wcet.md) the
 * cost is that of evaluating every pair plus the bounds. */

/* Relative slack of the bounds, and the smallest quantity a bound trusts: below it products and
 * squares could leave the normal range, where rounding is no longer relative. */
#define PG_SLACK 1.0e-6
#define PG_TINY 1.0e-150
/* sqrt(3) (1 + 1e-6), rounded up: |p| <= PG_SQRT3_UP max |p_i| */
#define PG_SQRT3_UP 1.7320526

/* Per tick: fast bit h = 1 when keypoint h has a measured speed above ssm_human_speed, which
 * gives it SSM constants of its own (the others share one S_p(v)); every bit is written before
 * any is read, and the margins and speeds are recomputed where needed (no table indexed by a
 * count: what a reader sees is always initialised). */
#define PG_FAST_WORDS ((PG_MAX_KEYPOINTS + 31u) / 32u)
typedef struct {
    uint32_t fast[PG_FAST_WORDS];
    uint32_t any_fast; /* 1 when some fast bit is set */
    double margin_max; /* largest margin */
    uint32_t n;        /* keypoints prepared (in->n_human, at most PG_MAX_KEYPOINTS): the bound
                        * of every loop over keypoints */
} PgKeypoints;

/* The SSM extreme so far: the robot point whose best pair decided gamma_ssm, and its smallest
 * distance to a keypoint of the shared constants (for finding that pair afterwards). */
typedef struct {
    int32_t robot;
    double d_common;
    double limit;
} PgSsmBest;

/* The margin of keypoint h: its radius plus the sensor uncertainty. */
static double keypoint_margin(const PgConfig* cfg, const PgInput* in, uint32_t h)
{
    return in->human_radius[h] + cfg->sensor_uncertainty;
}

/* The approach speed v_h of keypoint h: the configured bound, or the measured speed if larger.
 * The measured speed is clamped to the range pg_ssm_speed_limit requires; a checked velocity
 * (components within PG_LIMIT_SPEED) is below it, so the clamp never changes a value. */
static double human_speed(const PgConfig* cfg, const PgInput* in, uint32_t h)
{
    double v = cfg->ssm_human_speed;
    if (in->human_has_vel[h] == 1u) {
        const double measured = pg_clamp(sqrt(pg_norm2(in->human_vel[h])), 0.0, 1.0e3);
        v = pg_max(v, measured);
    }
    return v;
}

/* The surface distance |p| - margin of a pair with |p|^2 = n2, within the bound
 * pg_ssm_speed_limit requires: |p| is clamped to [0, 1e3], which a pair of checked positions
 * (|p| <= 200 sqrt(3) m) never reaches, so the clamp never changes a value. */
static double pair_distance(double n2, double margin)
{
    const double dist = pg_clamp(sqrt(n2), 0.0, 1.0e3);
    return dist - margin;
}

/* 1 when keypoint h (< PG_MAX_KEYPOINTS) is fast. */
static uint32_t keypoint_fast(const PgKeypoints* kp, uint32_t h)
{
    return (kp->fast[h / 32u] >> (h % 32u)) & 1u;
}

static void keypoints_prepare(const PgConfig* cfg, const PgInput* in, PgKeypoints* kp)
{
    uint32_t h;
    uint32_t w;
    kp->margin_max = 0.0;
    kp->any_fast = 0u;
    for (w = 0u; w < PG_FAST_WORDS; ++w) {
        kp->fast[w] = 0u;
    }
    kp->n = (in->n_human <= PG_MAX_KEYPOINTS) ? in->n_human : PG_MAX_KEYPOINTS;
    for (h = 0u; h < kp->n; ++h) {
        kp->margin_max = pg_max(kp->margin_max, keypoint_margin(cfg, in, h));
        if (human_speed(cfg, in, h) > cfg->ssm_human_speed) {
            kp->fast[h / 32u] |= (1u << (h % 32u));
            kp->any_fast = 1u;
        }
    }
}

/* 0 when the surface distance fl(sqrt(n2)) - margin is certainly >= t, else 1. Below
 * PG_TINY the squares would leave the normal range, so such a reach is never trusted. */
static int maybe_closer(double n2, double margin, double t)
{
    const double reach = t + margin;
    const double w = reach * (1.0 + PG_SLACK);
    int may = 0;
    if ((reach > 0.0) && ((reach < PG_TINY) || (!(n2 > (w * w))))) {
        may = 1;
    }
    return may;
}

/* 0 when pg_orb_ratio of the pair p = xh - x (|p|^2 = n2, v.p = dot) certainly does not exceed
 * best >= 0, else 1. Outside the sphere n2 > contact2 = ((m + 2 PG_MIN_DISTANCE) (1 + 1e-6))^2 the
 * pair is no contact, moving away gives a ratio <= 0, and approaching the ratio
 * dot / (|p| (|p| - m)) is at most dot / L for any L <= |p| (|p| - m) = n2 - m |p|:
 * L = (n2 - m^2) / 2 since m |p| <= (n2 + m^2) / 2, which one comparison checks for both
 * directions (the branch rarely mispredicts), and, tighter far from the keypoint,
 * L = n2 (1 - 1e-6) - m N with N = sqrt(3) (1 + 1e-6) max |p_i| >= |p|. */
static int orb_may_exceed(const double p[3], double n2, double dot, double margin, double best)
{
    const double margin2 = margin * margin;
    const double c = (margin + (2.0 * PG_MIN_DISTANCE)) * (1.0 + PG_SLACK);
    const double contact2 = c * c;
    int may = 1;
    int trusted = 0;
    if ((!(best > 0.0)) || (best >= PG_TINY)) {
        trusted = 1;
    }
    if ((best >= 0.0) && (trusted != 0) && (n2 > contact2)) {
        if (((2.0 + (4.0 * PG_SLACK)) * dot) <= (best * (n2 - margin2))) {
            may = 0;
        } else {
            const double a = pg_max(pg_max(fabs(p[0]), fabs(p[1])), fabs(p[2]));
            const double lo = (n2 * (1.0 - PG_SLACK)) - (margin * (PG_SQRT3_UP * a));
            if ((lo > 0.0) && (((1.0 + PG_SLACK) * dot) <= (best * lo))) {
                may = 0;
            }
        }
    }
    return may;
}

/* What scan_point keeps for one robot point while it runs over the keypoints. */
typedef struct {
    uint32_t r;
    const double* x;
    const double* v;
    double speed;      /* [m/s] |v| */
    int at_rest;       /* 1 when every component of v is 0 */
    double d_common;   /* [m] smallest distance to a keypoint of the shared SSM constants, or
                        * ssm_reach if none is closer: beyond it no pair can raise gamma_ssm */
    int common;        /* 1 once a keypoint of the shared constants set d_common */
    double limit_fast; /* [m/s] smallest SSM limit over keypoints of their own constants */
    double orb_reach;  /* [m] beyond this distance no pair beats the best orb ratio */
    double orb_for;    /* the best ratio orb_reach was computed for */
    double reach;      /* [m] beyond this distance a pair changes no distance extreme */
    double far2;       /* [m^2] beyond this squared distance a pair changes nothing */
    int seen;          /* 1 once a keypoint gave an SSM candidate */
    double near_d;     /* [m] smallest distance evaluated */
    uint32_t near;     /* its keypoint, else 0 */
} PgPointScan;

/* The thresholds of ps from the extremes so far: reach for the distance laws (minimum, zone,
 * SSM), orb_reach from the orb ratio being at most |v| / d (beyond |v| (1 + 2e-6) / best no
 * pair beats the best), and far2, the squared distance beyond which a keypoint of margin at most
 * margin_max is certainly beyond both. */
static void point_reach(const PgConfig* cfg, const PgExtremes* ex, double margin_max,
                        PgPointScan* ps)
{
    double w;
    ps->reach = ex->min_distance;
    if (ex->pair_rsz.robot < 0) {
        ps->reach = pg_max(ps->reach, cfg->rsz_radius);
    }
    if (ps->speed > 0.0) {
        ps->reach = pg_max(ps->reach, ps->d_common);
    }
    if ((ps->at_rest != 0) && (ex->orb_ratio >= 0.0)) {
        /* at rest every ratio is 0 */
        ps->orb_reach = 0.0;
    } else if ((!(ex->orb_ratio >= PG_TINY)) || (!(ps->speed >= PG_TINY))) {
        ps->orb_reach = 1.0e9;
    } else if ((ps->orb_for < ex->orb_ratio) || (ps->orb_for > ex->orb_ratio)) {
        ps->orb_reach = pg_clamp((ps->speed * (1.0 + (2.0 * PG_SLACK))) / ex->orb_ratio,
                                 2.0 * PG_MIN_DISTANCE, 1.0e9);
        ps->orb_for = ex->orb_ratio;
    } else {
        /* the best is unchanged: so is its reach */
    }
    w = (pg_max(ps->reach, ps->orb_reach) + margin_max) * (1.0 + PG_SLACK);
    ps->far2 = w * w;
}

/* Every law on the pair (ps->r, h) that may change an extreme (p = xh - x, n2 = |p|^2); returns
 * 1 when an extreme that a threshold of ps depends on changed. */
static int pair_detail(const PgConfig* cfg, const PgInput* in, const PgKeypoints* kp,
                        uint32_t h, const double p[3], double n2, PgPointScan* ps, PgExtremes* ex)
{
    const double* xh = in->human_pos[h];
    const double m = keypoint_margin(cfg, in, h);
    const uint32_t fast = keypoint_fast(kp, h);
    int ssm_exact = 0;
    int changed = 0;
    double reach = ex->min_distance;
    if ((ps->speed > 0.0) && (fast == 1u)) {
        ssm_exact = 1;
    }
    /* the distance is needed where it may set the minimum, enter the zone or the SSM */
    if (ex->pair_rsz.robot < 0) {
        reach = pg_max(reach, cfg->rsz_radius);
    }
    if ((ps->speed > 0.0) && (fast == 0u)) {
        reach = pg_max(reach, ps->d_common);
    }
    if ((ssm_exact != 0) || (maybe_closer(n2, m, pg_max(reach, ps->orb_reach)) != 0)) {
        /* impulse orb: the blends are monotone, keep the largest ratio, blend once later */
        if (orb_may_exceed(p, n2, pg_dot3(ps->v, p), m, ex->orb_ratio) != 0) {
            const double u = pg_orb_ratio(ps->x, ps->v, xh, m);
            if (u > ex->orb_ratio) {
                ex->orb_ratio = u;
                ex->pair_io = pair_make(ps->r, h);
                changed = 1;
            }
        }
    }
    if ((ssm_exact != 0) || (maybe_closer(n2, m, reach) != 0)) {
        const double d = pair_distance(n2, m);
        if (d < ps->near_d) {
            ps->near_d = d;
            ps->near = h;
        }
        if (d < ex->min_distance) {
            ex->min_distance = d;
            changed = 1;
        }
        /* reduced speed zone: the first pair inside */
        if ((d < cfg->rsz_radius) && (ex->pair_rsz.robot < 0)) {
            ex->gamma_rsz = 1.0 - cfg->rsz_speed_factor;
            ex->pair_rsz = pair_make(ps->r, h);
            changed = 1;
        }
        /* speed and separation: the smallest speed limit decides (scan_point) */
        if (ssm_exact != 0) {
            ps->limit_fast = pg_min(ps->limit_fast, pg_ssm_speed_limit(cfg, d, human_speed(cfg, in, h)));
            ps->seen = 1;
        } else if ((ps->speed > 0.0) && (d < ps->d_common)) {
            ps->d_common = d;
            ps->common = 1;
            ps->seen = 1;
            changed = 1;
        } else {
            /* nothing more for this pair */
        }
    }
    return changed;
}

/* The distance beyond which no keypoint of the shared SSM constants can raise gamma_ssm above
 * best in [0, 1] for a robot point moving at speed > 0. A pair raises it only if its computed
 * limit is below speed (1 - best) (1 + 4 eps); its exact limit L(d), the root of
 * S_p(v) = v^2 / (2a) + b v + c = d, is at least V = speed (1 - best) (1 + 1e-6) + E for
 * d >= S_p(V), and the computed limit differs from L(d) by at most 4 eps (a b + a + 700) for
 * distances below 350 m (positions are within 100 m) plus eps L(d): E = 1e-9 (a b + a + 701)
 * absorbs that many times over. S_p(V) has nonnegative terms (relative rounding below 5 eps),
 * so (1 + 1e-6) S_p(V) computed is at least S_p(V). pg_ssm_speed_limit computed is monotone in
 * the distance, so a larger distance gives a limit at least as large. */
static double ssm_reach(const PgConfig* cfg, double speed, double best)
{
    const double a = cfg->ssm_deceleration;
    const double b = cfg->ssm_reaction_time + (cfg->ssm_human_speed / a);
    const double c =
        (cfg->ssm_human_speed * cfg->ssm_reaction_time) + cfg->ssm_intrusion + cfg->ssm_robot_uncertainty;
    const double v = ((speed * (1.0 - best)) * (1.0 + PG_SLACK)) + (1.0e-9 * ((a * b) + a + 701.0));
    return (((v * v) / (2.0 * a)) + (b * v) + c) * (1.0 + PG_SLACK);
}

/* Orb ratio, distance, RSZ and the SSM candidate of robot point r over all keypoints. The loop
 * itself only measures |p|^2: a keypoint beyond far2 (and without SSM constants of its own)
 * changes nothing; the others go to pair_detail, after which the thresholds are renewed.
 * The SSM limit of the shared constants is evaluated only where a keypoint of them set d_common:
 * otherwise d_common is ssm_reach, whose limit cannot raise gamma_ssm (ssm_reach). */
static void scan_point(const PgConfig* cfg, const PgInput* in, const PgKeypoints* kp, uint32_t r,
                       PgExtremes* ex, PgSsmBest* sb)
{
    PgPointScan ps;
    uint32_t own = 0u;
    uint32_t h;
    ps.r = r;
    ps.x = in->robot_pos[r];
    ps.v = in->robot_vel[r];
    ps.speed = sqrt(pg_norm2(ps.v));
    ps.at_rest = 0;
    if ((!(fabs(ps.v[0]) > 0.0)) && (!(fabs(ps.v[1]) > 0.0)) && (!(fabs(ps.v[2]) > 0.0))) {
        ps.at_rest = 1;
    }
    ps.d_common = 1.0e9;
    ps.common = 0;
    if (ps.speed > 0.0) {
        ps.d_common = ssm_reach(cfg, ps.speed, ex->gamma_ssm);
    }
    ps.limit_fast = 1.0e9;
    ps.orb_reach = 1.0e9;
    ps.orb_for = 0.0;
    ps.seen = 0;
    ps.near_d = 1.0e9;
    ps.near = 0u;
    if ((ps.speed > 0.0) && (kp->any_fast != 0u)) {
        own = 1u;
    }
    point_reach(cfg, ex, kp->margin_max, &ps);
    for (h = 0u; h < kp->n; ++h) {
        const double* xh = in->human_pos[h];
        const double p[3] = {xh[0] - ps.x[0], xh[1] - ps.x[1], xh[2] - ps.x[2]};
        const double n2 = pg_dot3(p, p);
        if ((!(n2 > ps.far2)) || ((own != 0u) && (keypoint_fast(kp, h) != 0u))) {
            if (pair_detail(cfg, in, kp, h, p, n2, &ps, ex) != 0) {
                point_reach(cfg, ex, kp->margin_max, &ps);
            }
        }
    }
    ex->near[r] = ps.near;
    /* the largest share of the intended speed above the allowed one: the limit is monotone in
     * the distance for the shared constants, and the share is monotone in the limit */
    if ((ps.speed > 0.0) && (ps.seen != 0)) {
        /* where no keypoint of the shared constants set d_common it is ssm_reach, whose limit
         * cannot raise gamma_ssm (ssm_reach): only the keypoints of their own constants count */
        double limit = ps.limit_fast;
        if (ps.common != 0) {
            limit = pg_min(pg_ssm_speed_limit(cfg, ps.d_common, cfg->ssm_human_speed), limit);
        }
        const double g = pg_clamp(1.0 - (limit / ps.speed), 0.0, 1.0);
        if (g > ex->gamma_ssm) {
            ex->gamma_ssm = g;
            sb->robot = (int32_t)r;
            sb->d_common = ps.d_common;
            sb->limit = limit;
        }
    }
}

/* The first keypoint of the robot point that decided gamma_ssm whose pair gives exactly that
 * gamma. A pair of the shared constants can only do so if its limit is within rounding of the
 * smallest one, so if its distance is within delta of max(d_common, c); delta bounds that
 * rounding over the slope of S_p^-1, which is at least 1 / sqrt(b^2 + 700 / a) for distances
 * below 350 m (positions are within 100 m). Every other pair is evaluated exactly. */
static void ssm_pair(const PgConfig* cfg, const PgInput* in, const PgKeypoints* kp,
                     const PgSsmBest* sb, PgExtremes* ex)
{
    const uint32_t r = (uint32_t)sb->robot;
    const double* x = in->robot_pos[r];
    const double speed = sqrt(pg_norm2(in->robot_vel[r]));
    const double a = cfg->ssm_deceleration;
    const double b = cfg->ssm_reaction_time + (cfg->ssm_human_speed / a);
    const double c =
        (cfg->ssm_human_speed * cfg->ssm_reaction_time) + cfg->ssm_intrusion + cfg->ssm_robot_uncertainty;
    const double delta =
        1.0e-9 * (sb->limit + speed + (a * b) + 1.0) * sqrt((b * b) + (700.0 / a));
    const double reach = pg_max(pg_min(sb->d_common, 1.0e3), c) + delta;
    uint32_t h;
    for (h = 0u; (h < kp->n) && (ex->pair_ssm.robot < 0); ++h) {
        const double n2 = pg_dist2(x, in->human_pos[h]);
        const double m = keypoint_margin(cfg, in, h);
        if ((keypoint_fast(kp, h) == 1u) || (maybe_closer(n2, m, reach) != 0)) {
            const double limit = pg_ssm_speed_limit(cfg, pair_distance(n2, m), human_speed(cfg, in, h));
            const double g = pg_clamp(1.0 - (limit / speed), 0.0, 1.0);
            if (g >= ex->gamma_ssm) {
                ex->pair_ssm = pair_make(r, h);
            }
        }
    }
}

/* Fewer keypoints than this leave a seed nothing to skip that would pay for it. */
#define PG_SEED_MIN_KEYPOINTS 8u

/* Weighted proximity over all keypoints for the window of robot point r. A keypoint at distance
 * g from the samples' bounding box has every sample distance >= g, so psi <= S / (g - m) with
 * S the sum of the weights: if that cannot exceed the best psi, the keypoint is skipped. With
 * at least PG_SEED_MIN_KEYPOINTS keypoints, the keypoint found nearest to robot point r
 * (ex->near[r]) is evaluated first, as a seed, and every keypoint is also tested against the
 * seed's psi. Both tests are strict (their slack puts a skipped keypoint's psi below the psi it
 * is tested against), so a skipped keypoint's psi is below one that some keypoint has: it is
 * neither the largest nor tied with it, and the scan in order keeps the largest psi and the
 * first keypoint with it, as evaluating every keypoint would. The seed never skips itself, and
 * its psi is used again at its turn. */
static void scan_window(const PgConfig* cfg, const PgInput* in, const PgKeypoints* kp, uint32_t r,
                        double alpha_sum, PgExtremes* ex)
{
    const uint32_t n_samples = cfg->window_n + 1u;
    double lo[3];
    double hi[3];
    double quota = 0.0;
    double quota_for = -1.0;
    double seed_psi = 0.0;
    double seed_quota = 0.0;
    uint32_t seed = PG_MAX_KEYPOINTS;
    uint32_t h;
    uint32_t i;
    uint32_t j;
    /* bounding box of the samples */
    for (j = 0u; j < 3u; ++j) {
        lo[j] = in->window[r][0][j];
        hi[j] = in->window[r][0][j];
    }
    for (i = 1u; (i < n_samples) && (i < PG_MAX_SAMPLES); ++i) {
        for (j = 0u; j < 3u; ++j) {
            lo[j] = pg_min(lo[j], in->window[r][i][j]);
            hi[j] = pg_max(hi[j], in->window[r][i][j]);
        }
    }
    if (kp->n >= PG_SEED_MIN_KEYPOINTS) {
        seed = ex->near[r];
        seed_psi = pg_window_psi(in->window[r], n_samples, in->human_pos[seed],
                                 keypoint_margin(cfg, in, seed), cfg->alpha);
        /* psi >= S / 350 for distances below 350 m: the floor only keeps the quotient finite */
        seed_quota = (alpha_sum * (1.0 + (2.0 * PG_SLACK))) / pg_max(seed_psi, 1.0e-100);
    }
    for (h = 0u; h < kp->n; ++h) {
        const double* xh = in->human_pos[h];
        const double m = keypoint_margin(cfg, in, h);
        double g2 = 0.0;
        int skip = 0;
        for (j = 0u; j < 3u; ++j) {
            const double gap = pg_max(pg_max(lo[j] - xh[j], xh[j] - hi[j]), 0.0);
            g2 += gap * gap;
        }
        if (ex->psi > (alpha_sum * 1.0e-9)) {
            double reach;
            /* every sample is at least quota away when psi <= S (1 + 2e-6) / quota <= best */
            if (!(quota_for >= ex->psi) || !(quota_for <= ex->psi)) {
                quota = (alpha_sum * (1.0 + (2.0 * PG_SLACK))) / ex->psi;
                quota_for = ex->psi;
            }
            reach = quota + m;
            if ((reach >= PG_TINY) && ((g2 * (1.0 - (3.0 * PG_SLACK))) >= (reach * reach))) {
                skip = 1;
            }
        }
        /* the same test against the seed's psi (seed_quota >= PG_MIN_DISTANCE: no tiny reach) */
        if ((seed < PG_MAX_KEYPOINTS) &&
            ((g2 * (1.0 - (3.0 * PG_SLACK))) >= ((seed_quota + m) * (seed_quota + m)))) {
            skip = 1;
        }
        if (skip == 0) {
            double psi = seed_psi;
            if (h != seed) {
                psi = pg_window_psi(in->window[r], n_samples, xh, m, cfg->alpha);
            }
            if (psi > ex->psi) {
                ex->psi = psi;
                ex->pair_pw = pair_make(r, h);
            }
        }
    }
}

/* The law's gammas from the extremes; the fused gamma; the applied gamma. */
static void evaluate(const PgConfig* cfg, const PgExtremes* ex, PgOutput* out)
{
    double alpha_sum = 0.0;
    double fused = 1.0;
    double gamma = 1.0;
    uint32_t i;
    for (i = 0u; i <= cfg->window_n; ++i) {
        alpha_sum += cfg->alpha[i];
    }
    out->gamma_io = (cfg->orb_source == PG_ORB_SHAPED)
                        ? pg_orb_shaped(ex->orb_ratio, cfg->kappa_in, cfg->kappa_out)
                        : pg_orb_blend(ex->orb_ratio, cfg->kappa_in, cfg->kappa_out);
    out->gamma_pw = pg_window_blend(ex->psi, alpha_sum / cfg->r_in_h, alpha_sum / cfg->r_out_h);
    out->gamma_ssm = ex->gamma_ssm;
    out->gamma_rsz = ex->gamma_rsz;
    (void)pg_fuse(out->gamma_io, out->gamma_pw, cfg->beta_io, cfg->beta_pw, cfg->fusion, &fused);
    out->gamma_fused = fused;
    /* the law that drives the phase */
    if (cfg->law == PG_LAW_SSM) {
        gamma = out->gamma_ssm;
    } else if (cfg->law == PG_LAW_RSZ) {
        gamma = out->gamma_rsz;
    } else if (cfg->law == PG_LAW_NONE) {
        gamma = 0.0;
    } else {
        gamma = (cfg->ssm_floor == 1u) ? pg_max(fused, out->gamma_ssm) : fused;
    }
    /* final guard: anything outside [0, 1] (or NaN) brakes fully */
    out->gamma = ((gamma >= 0.0) && (gamma <= 1.0)) ? gamma : 1.0;
    out->orb_ratio = ex->orb_ratio;
    out->psi = ex->psi;
    out->min_distance = ex->min_distance;
    out->pair_io = ex->pair_io;
    out->pair_pw = ex->pair_pw;
    out->pair_ssm = ex->pair_ssm;
    out->pair_rsz = ex->pair_rsz;
}

/* Every law over every pair, fused: every field of *out but the status and the phase. */
/*@ requires valid: \valid_read(cfg) && \valid_read(in) && \valid(out);
    requires sep: \separated(out, cfg) && \separated(out, in);
    requires checked: pg_valid_config(cfg) && pg_input_ok(cfg, in);
    exits never: \false;
    assigns out->gamma_io, out->gamma_pw, out->gamma_ssm, out->gamma_rsz, out->gamma_fused,
            out->gamma, out->orb_ratio, out->psi, out->min_distance, out->pair_io, out->pair_pw,
            out->pair_ssm, out->pair_rsz, errno;
    ensures range: pg_unit(out->gamma) && pg_unit(out->gamma_io) && pg_unit(out->gamma_pw) &&
                   pg_unit(out->gamma_ssm) && pg_unit(out->gamma_rsz) &&
                   pg_unit(out->gamma_fused);
 */
static void step_laws(const PgConfig* cfg, const PgInput* in, PgOutput* out)
{
    PgExtremes ex;
    PgKeypoints kp;
    PgSsmBest sb;
    double alpha_sum = 0.0;
    uint32_t r;
    for (r = 0u; r <= cfg->window_n; ++r) {
        alpha_sum += cfg->alpha[r];
    }
    ex.orb_ratio = 0.0;
    if (in->n_human > 0u) {
        ex.orb_ratio = -2.0 * PG_ORB_RATIO_MAX;
    }
    ex.psi = 0.0;
    ex.gamma_ssm = 0.0;
    ex.gamma_rsz = 0.0;
    ex.min_distance = 1.0e9;
    for (r = 0u; r < PG_MAX_ROBOT_POINTS; ++r) {
        ex.near[r] = 0u;
    }
    ex.pair_io = pg_pair_none;
    ex.pair_pw = pg_pair_none;
    ex.pair_ssm = pg_pair_none;
    ex.pair_rsz = pg_pair_none;
    keypoints_prepare(cfg, in, &kp);
    sb.robot = -1;
    sb.d_common = 1.0e9;
    sb.limit = 0.0;
    /* the counts were checked (pg_step_ready); the second bounds state it locally */
    for (r = 0u; (r < in->n_robot) && (r < PG_MAX_ROBOT_POINTS); ++r) {
        scan_point(cfg, in, &kp, r, &ex, &sb);
    }
    if (sb.robot >= 0) {
        ssm_pair(cfg, in, &kp, &sb, &ex);
    }
    for (r = 0u; (r < in->n_window_points) && (r < PG_MAX_ROBOT_POINTS); ++r) {
        scan_window(cfg, in, &kp, r, alpha_sum, &ex);
    }
    evaluate(cfg, &ex, out);
}

/* A tick whose checks all pass writes nothing before the laws: the fail-safe output and the
 * fault are written only on the way out of pg_step_checks. */
PgStatus pg_step(const PgConfig* cfg, const PgInput* in, PgOutput* out)
{
    if (out == NULL) {
        return PG_ERR_NULL;
    }
    if (pg_step_ready(cfg, in) == 0) {
        return pg_step_checks(cfg, in, out);
    }
    step_laws(cfg, in, out);
    /* phase progress with the limited rate */
    pg_step_advance(cfg, in, out);
    return PG_OK;
}
