/* phaseguard: one control tick: check, evaluate every law over every pair, fuse, limit, advance. */
#include "phaseguard/pg_step.h"

#include <stddef.h>

#include "phaseguard/pg_config.h"
#include "phaseguard/pg_laws.h"
#include "phaseguard/pg_phase.h"
#include "pg_internal.h"
#include "pg_math.h"

/* ---- the scan over pairs ---------------------------------------------------------------------
 * Every law needs only an extreme over the pairs: the largest orb ratio and window proximity, the
 * smallest distance and SSM speed limit, the first pair inside the Reduced Speed Zone. A pair
 * whose cheap bound (products and sums only, no square root, no division) shows that it cannot
 * change the running extreme is skipped; every other pair is evaluated with the laws' own
 * functions (pg_orb_ratio, pg_window_psi, pg_ssm_speed_limit), in the same order as a plain scan.
 * The bounds carry a relative slack of about 1e-6, ten orders of magnitude above the rounding
 * they must absorb, so a skipped pair never changes a result: the output is bit-identical to
 * evaluating every pair (tests/equiv/kernel_equiv.c). With nothing to skip (docs/wcet.md) the
 * cost is that of evaluating every pair plus the bounds.
 *
 * The scan's state is passed and returned by value, never through a pointer, and no local of the
 * scan has its address taken: nothing the scan does writes memory until evaluate() writes *out.
 * So the facts about *cfg and *in that pg_step_ready checked hold unchanged throughout, and WP
 * proves each function from them without a frame proof (proofs/README.md). The static functions
 * are inlined by the compiler, so the values are not copied at run time. */

/* Relative slack of the bounds, and the smallest quantity a bound trusts: below it products and
 * squares could leave the normal range, where rounding is no longer relative. */
#define PG_SLACK 1.0e-6
#define PG_TINY 1.0e-150
/* sqrt(3) (1 + 1e-6), rounded up: |p| <= PG_SQRT3_UP max |p_i| */
#define PG_SQRT3_UP 1.7320526

/* Largest value of each law's monotone quantity over the pairs, and who decided it. */
typedef struct {
    double orb_ratio;
    double psi;
    double gamma_ssm;
    double gamma_rsz;
    double min_distance;
    PgPair pair_io;
    PgPair pair_pw;
    PgPair pair_ssm;
    PgPair pair_rsz;
    int32_t ssm_robot;   /* the robot point whose best pair decided gamma_ssm, else -1 */
    double ssm_d_common; /* [m] its smallest distance to a keypoint of the shared constants */
    double ssm_limit;    /* [m/s] its SSM limit (for finding that pair afterwards: ssm_pair) */
    uint32_t near;       /* the keypoint nearest to the robot point scanned last, among the pairs
                          * whose distance was evaluated, else 0 (the seed of its window) */
} PgExtremes;

/* Per tick: bit h % 32 of word h / 32 of the fast flags (fast_flag) is 1 when keypoint h has a
 * measured speed above ssm_human_speed, which gives it SSM constants of its own (the others share
 * one S_p(v)); every word is written before any is read (no table indexed by a count: what a
 * reader sees is always initialised). Bits, not bytes: the flags are cleared on every tick, and
 * gcc cleared 128 bytes of them with a `rep stos`, whose start-up alone was about 9 % of the
 * smallest benchmark case's tick (make bench-instr cannot see it: one instruction). */
#define PG_FLAG_WORDS ((PG_MAX_KEYPOINTS + 31u) / 32u)
typedef struct {
    uint32_t fast[PG_FLAG_WORDS];
    uint32_t any_fast; /* 1 when some fast flag is set */
    double margin_max; /* largest margin */
    uint32_t n;        /* keypoints prepared (in->n_human, at most PG_MAX_KEYPOINTS): the bound
                        * of every loop over keypoints */
} PgKeypoints;

/* A pair's offset p = xh - x, by value. */
typedef struct {
    double c[3];
} PgOffset;

/* The robot point a scan_point runs for. */
typedef struct {
    uint32_t r;
    double speed; /* [m/s] |v| */
    int at_rest;  /* 1 when every component of v is 0 */
} PgPoint;

/* The thresholds of one robot point's scan (point_reach). */
typedef struct {
    double orb_reach; /* [m] beyond this distance no pair beats the best orb ratio */
    double orb_for;   /* the best ratio orb_reach was computed for */
    double reach;     /* [m] beyond this distance a pair changes no distance extreme */
    double far2;      /* [m^2] beyond this squared distance a pair changes nothing */
} PgReach;

/* What the pairs of one robot point may change (pair_detail) while scan_point runs over the
 * keypoints: the extremes a pair decides and the SSM candidate. It is kept small (below the
 * size up to which gcc's scalar replacement keeps a struct in registers at -O2), so that passing
 * it by value copies nothing at run time. */
typedef struct {
    double orb_ratio;    /* the extremes so far (PgExtremes) */
    double min_distance;
    double gamma_rsz;
    PgPair pair_io;
    PgPair pair_rsz;
    double d_common;     /* [m] smallest distance to a keypoint of the shared SSM constants, or
                          * ssm_reach if none is closer: beyond it no pair can raise gamma_ssm */
    double limit_fast;   /* [m/s] smallest SSM limit over keypoints of their own constants */
    double near_d;       /* [m] smallest distance evaluated */
    uint32_t near;       /* its keypoint, else 0 */
    int common;          /* 1 once a keypoint of the shared constants set d_common */
    int seen;            /* 1 once a keypoint gave an SSM candidate */
    int changed;         /* pair_detail: 1 when an extreme that a threshold depends on changed */
} PgPointScan;


/* What the scan keeps true of its state (WP, proofs/README.md). pg_ready: the configuration and
 * input pg_step_ready accepted. pg_pair_at: and (r, h) a pair of it. pg_window_at: and r a
 * windowed robot point of it, n its keypoint count. pg_ex_ok: the extremes'
 * gammas are gammas, the SSM's robot point is one (or -1), and a nearest keypoint is a keypoint
 * (or 0). pg_ps_ok: the same of one robot point's scan, and a shared-constants distance that was
 * set within range. pg_capped: an orb ratio at its cap (what a contact gives, pg_orb_ratio).
 * pg_sq_dist: n2, the squared distance the scan computed for (r, h), is 0 where the logic's
 * squared distance of the pair is 0 (the premise of the contact clauses). */
/*@ predicate pg_ready(PgConfig *c, PgInput *in) = pg_valid_config(c) && pg_input_ok(c, in);
    predicate pg_pair_at(PgConfig *c, PgInput *in, integer r, integer h) =
      pg_ready(c, in) && 0 <= r < in->n_robot && r < PG_MAX_ROBOT_POINTS &&
      0 <= h < in->n_human && h < PG_MAX_KEYPOINTS;
    predicate pg_window_at(PgConfig *c, PgInput *in, integer r, integer n) =
      pg_ready(c, in) && 0 <= r < in->n_window_points && r < PG_MAX_ROBOT_POINTS &&
      n == in->n_human && n <= PG_MAX_KEYPOINTS;
    predicate pg_ex_ok(PgExtremes ex, integer n_robot, integer n) =
      pg_unit(ex.gamma_ssm) && pg_unit(ex.gamma_rsz) && -1 <= ex.ssm_robot < n_robot &&
      (ex.near == 0 || ex.near < n) && \le_double(ex.orb_ratio, (double)PG_ORB_RATIO_MAX);
    predicate pg_ps_ok(PgPointScan ps, integer n) =
      pg_unit(ps.gamma_rsz) && (ps.near == 0 || ps.near < n) &&
      (ps.common != 0 ==> pg_mag(ps.d_common, (double)1.0e3)) &&
      \le_double(ps.orb_ratio, (double)PG_ORB_RATIO_MAX);
    predicate pg_capped(double u) = \eq_double(u, (double)PG_ORB_RATIO_MAX);
    predicate pg_sq_dist(PgInput *in, integer r, integer h, double n2) =
      \eq_double(pg_l_dist2(&in->human_pos[h][0], &in->robot_pos[r][0]), (double)0.0) ==>
      \eq_double(n2, (double)0.0);
 */

/*@ requires fits: robot <= 2147483647 && human <= 2147483647;
    exits never: \false;
    assigns \nothing;
    ensures made: \result.robot == robot && \result.human == human;
 */
static PgPair pair_make(uint32_t robot, uint32_t human)
{
    PgPair p;
    p.robot = (int32_t)robot;
    p.human = (int32_t)human;
    return p;
}

/* The margin of keypoint h: its radius plus the sensor uncertainty. Like every function of the
 * scan that reads a measurement, it takes the checked input whole (pg_ready, which no write of
 * the scan can falsify) and finds the facts it needs about keypoint h itself. */
/*@ requires valid: \valid_read(cfg) && \valid_read(in);
    requires ready: pg_ready(cfg, in);
    requires index: h < in->n_human && h < PG_MAX_KEYPOINTS;
    exits never: \false;
    assigns \nothing;
    ensures range: pg_in(\result, (double)0.0, (double)PG_LIMIT_MARGIN);
 */
static double keypoint_margin(const PgConfig* cfg, const PgInput* in, uint32_t h)
{
    /*@ assert keypoint: pg_keypoint_ok(cfg, in, h); */
    return in->human_radius[h] + cfg->sensor_uncertainty;
}

/* The approach speed v_h of keypoint h: the configured bound, or the measured speed if larger,
 * clamped to the range pg_ssm_speed_limit requires; a checked velocity (components within
 * PG_LIMIT_SPEED) and a valid bound are below it, so the clamp never changes a value. */
/*@ requires valid: \valid_read(cfg) && \valid_read(in) && h < PG_MAX_KEYPOINTS;
    exits never: \false;
    assigns errno;
    ensures range: pg_in(\result, (double)0.0, (double)1.0e3);
 */
static double human_speed(const PgConfig* cfg, const PgInput* in, uint32_t h)
{
    double v = cfg->ssm_human_speed;
    if (in->human_has_vel[h] == 1u) {
        v = pg_max(v, sqrt(pg_norm2(in->human_vel[h])));
    }
    return pg_clamp(v, 0.0, 1.0e3);
}

/* The surface distance |p| - margin of a pair with |p|^2 = n2, clamped to the range
 * pg_ssm_speed_limit requires, which a pair of checked positions (|p| <= 200 sqrt(3) m, margin
 * <= PG_LIMIT_MARGIN) never leaves, so the clamp never changes a value. */
/*@ exits never: \false;
    assigns errno;
    ensures range: pg_mag(\result, (double)1.0e3);
 */
static double pair_distance(double n2, double margin)
{
    return pg_clamp(sqrt(n2) - margin, -1.0e3, 1.0e3);
}

/* v . p, evaluated as pg_dot3 evaluates it */
/*@ requires valid: \valid_read(v + (0 .. 2));
    exits never: \false;
    assigns \nothing;
 */
static double offset_dot(const double v[3], PgOffset p)
{
    return (v[0] * p.c[0]) + (v[1] * p.c[1]) + (v[2] * p.c[2]);
}

/* The bit of keypoint h < PG_MAX_KEYPOINTS in word h / 32 of the fast flags: 1 << (h % 32),
 * written as a right shift, which cannot overflow (WP's unsigned-overflow guard of the left
 * shift is not proved on the +nat model). */
/*@ requires index: h < PG_MAX_KEYPOINTS;
    exits never: \false;
    assigns \nothing;
 */
static uint32_t flag_bit(uint32_t h)
{
    return 0x80000000u >> (31u - (h % 32u));
}

/* The margins and fast flags of the keypoints. */
/*@ requires valid: \valid_read(cfg) && \valid_read(in);
    requires ready: pg_ready(cfg, in);
    exits never: \false;
    assigns errno;
    ensures count: \result.n == in->n_human && \result.n <= PG_MAX_KEYPOINTS;
 */
static PgKeypoints keypoints_prepare(const PgConfig* cfg, const PgInput* in)
{
    PgKeypoints kp = {0}; /* every flag 0, and visibly initialised (Eva) */
    uint32_t h;
    kp.n = (in->n_human <= PG_MAX_KEYPOINTS) ? in->n_human : PG_MAX_KEYPOINTS;
    /*@ loop invariant idx: 0 <= h <= kp.n;
        loop invariant count: kp.n == in->n_human && kp.n <= PG_MAX_KEYPOINTS;
        loop assigns h, kp.margin_max, kp.fast[0 .. PG_FLAG_WORDS - 1], kp.any_fast, errno;
        loop variant kp.n - h;
     */
    for (h = 0u; h < kp.n; ++h) {
        kp.margin_max = pg_max(kp.margin_max, keypoint_margin(cfg, in, h));
        if (human_speed(cfg, in, h) > cfg->ssm_human_speed) {
            kp.fast[h / 32u] |= flag_bit(h);
            kp.any_fast = 1u;
        }
    }
    return kp;
}

/* The fast flag of keypoint h < PG_MAX_KEYPOINTS, bit h % 32 of word h / 32 (keypoints_prepare):
 * 1 or 0. */
/*@ requires index: h < PG_MAX_KEYPOINTS;
    exits never: \false;
    assigns \nothing;
    ensures bit: \result == 0 || \result == 1;
 */
static uint32_t fast_flag(PgKeypoints kp, uint32_t h)
{
    return (((kp.fast[h / 32u] >> (h % 32u)) & 1u) != 0u) ? 1u : 0u;
}

/* |v| (the facts of sqrt stay inside: the callers need none of them) */
/*@ requires valid: \valid_read(v + (0 .. 2));
    exits never: \false;
    assigns errno;
 */
static double point_speed(const double v[3])
{
    return sqrt(pg_norm2(v));
}

/* 1 when every component of v is 0, else 0 */
/*@ requires valid: \valid_read(v + (0 .. 2));
    requires finite: pg_vec_finite(v);
    exits never: \false;
    assigns \nothing;
    ensures moving: \lt_double((double)0.0, pg_l_dot3(v, v)) ==> \result == 0;
 */
static int point_at_rest(const double v[3])
{
    int rest = 0;
    if ((!(v[0] > 0.0)) && (!(v[0] < 0.0)) && (!(v[1] > 0.0)) && (!(v[1] < 0.0)) &&
        (!(v[2] > 0.0)) && (!(v[2] < 0.0))) {
        /*@ assert zero: pg_is_zero(v[0]) && pg_is_zero(v[1]) && pg_is_zero(v[2]); */
        rest = 1;
    }
    return rest;
}

/* 0 when the surface distance fl(sqrt(n2)) - margin is certainly >= t, else 1. Below
 * PG_TINY the squares would leave the normal range, so such a reach is never trusted. */
/*@ exits never: \false;
    assigns \nothing;
    ensures contact: (\eq_double(n2, (double)0.0) && \le_double((double)1.0e-6, t) &&
                      pg_in(margin, (double)0.0, (double)PG_LIMIT_MARGIN)) ==> \result == 1;
 */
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
/*@ exits never: \false;
    assigns \nothing;
    ensures contact: (\eq_double(n2, (double)0.0) &&
                      pg_in(margin, (double)0.0, (double)PG_LIMIT_MARGIN)) ==> \result == 1;
 */
static int orb_may_exceed(PgOffset p, double n2, double dot, double margin, double best)
{
    const double margin2 = margin * margin;
    const double c = (margin + (2.0 * PG_MIN_DISTANCE)) * (1.0 + PG_SLACK);
    const double contact2 = c * c;
    int may = 1;
    /*@ assert square: !\lt_double(contact2, (double)0.0); */
    int trusted = 0;
    if ((!(best > 0.0)) || (best >= PG_TINY)) {
        trusted = 1;
    }
    if ((best >= 0.0) && (trusted != 0) && (n2 > contact2)) {
        if (((2.0 + (4.0 * PG_SLACK)) * dot) <= (best * (n2 - margin2))) {
            may = 0;
        } else {
            const double a = pg_max(pg_max(fabs(p.c[0]), fabs(p.c[1])), fabs(p.c[2]));
            const double lo = (n2 * (1.0 - PG_SLACK)) - (margin * (PG_SQRT3_UP * a));
            if ((lo > 0.0) && (((1.0 + PG_SLACK) * dot) <= (best * lo))) {
                may = 0;
            }
        }
    }
    return may;
}

/* The thresholds of robot point pt's scan from its state ps and its thresholds th: reach for the
 * distance laws (minimum, zone, SSM), orb_reach from the orb ratio being at most |v| / d (beyond
 * |v| (1 + 2e-6) / best no pair beats the best), and far2, the squared distance beyond which a
 * keypoint of margin at most margin_max is certainly beyond both. */
/*@ requires valid: \valid_read(cfg);
    requires moving: pt.at_rest == 0 ==> \le_double((double)1.0e-6, th.orb_reach);
    exits never: \false;
    assigns \nothing;
    ensures moving: pt.at_rest == 0 ==> \le_double((double)1.0e-6, \result.orb_reach);
    ensures far: !\lt_double(\result.far2, (double)0.0);
 */
static PgReach point_reach(const PgConfig* cfg, double margin_max, PgPoint pt, PgPointScan ps,
                           PgReach th)
{
    PgReach t = th;
    double base;
    double w;
    t.reach = ps.min_distance;
    if (ps.pair_rsz.robot < 0) {
        t.reach = pg_max(t.reach, cfg->rsz_radius);
    }
    if (pt.speed > 0.0) {
        t.reach = pg_max(t.reach, ps.d_common);
    }
    if ((pt.at_rest != 0) && (ps.orb_ratio >= 0.0)) {
        /* at rest every ratio is 0 */
        t.orb_reach = 0.0;
    } else if ((!(ps.orb_ratio >= PG_TINY)) || (!(pt.speed >= PG_TINY))) {
        t.orb_reach = 1.0e9;
    } else if ((t.orb_for < ps.orb_ratio) || (t.orb_for > ps.orb_ratio)) {
        t.orb_reach = pg_clamp((pt.speed * (1.0 + (2.0 * PG_SLACK))) / ps.orb_ratio,
                               2.0 * PG_MIN_DISTANCE, 1.0e9);
        /*@ assert moving: \le_double((double)1.0e-6, t.orb_reach); */
        t.orb_for = ps.orb_ratio;
    } else {
        /* the best is unchanged: so is its reach */
    }
    base = pg_max(t.reach, t.orb_reach) + margin_max;
    w = base * (1.0 + PG_SLACK);
    t.far2 = w * w;
    if (base < PG_TINY) {
        /* the square would leave the normal range (as in maybe_closer): skip no checked pair,
         * whose squared distance is at most 3 (2 PG_LIMIT_POSITION)^2 = 1.2e5 (base >= 0: a
         * resting point with a keypoint on it and no margins gives 0, which skips none either) */
        t.far2 = 1.0e9;
    }
    return t;
}

/* The best orb ratio after the pair (r, h): best, or the pair's ratio if larger. */
typedef struct {
    double ratio;
    PgPair pair;
    int changed; /* 1 when the pair's ratio is larger */
} PgOrbBest;

/* (p = xh - x, n2 = |p|^2; the margin is read again, which the compiler merges with
 * pair_detail's reading: nothing is written between them) */
/*@ requires valid: \valid_read(cfg) && \valid_read(in);
    requires pair: pg_pair_at(cfg, in, r, h);
    requires dist: pg_sq_dist(in, r, h, n2);
    requires capped: \le_double(best.ratio, (double)PG_ORB_RATIO_MAX);
    exits never: \false;
    assigns errno;
    ensures capped: \le_double(\result.ratio, (double)PG_ORB_RATIO_MAX);
    ensures grows: \le_double(best.ratio, \result.ratio);
    ensures contact: pg_contact(in, r, h) ==> pg_capped(\result.ratio);
 */
static PgOrbBest pair_orb(const PgConfig* cfg, const PgInput* in, uint32_t r, uint32_t h,
                          PgOffset p, double n2, PgOrbBest best)
{
    const double* x = in->robot_pos[r];
    const double* v = in->robot_vel[r];
    const double* xh = in->human_pos[h];
    const double m = keypoint_margin(cfg, in, h);
    PgOrbBest b = best;
    /*@ assert pair: pg_robot_ok(in, r) && pg_keypoint_ok(cfg, in, h); */
    /*@ assert contact: pg_contact(in, r, h) ==> \eq_double(n2, (double)0.0); */
    b.changed = 0;
    if (orb_may_exceed(p, n2, offset_dot(v, p), m, b.ratio) != 0) {
        const double u = pg_orb_ratio(x, v, xh, m);
        if (u > b.ratio) {
            b.ratio = u;
            b.pair = pair_make(r, h);
            b.changed = 1;
        }
    }
    return b;
}

/* Every law on the pair (pt.r, h) that may change an extreme (p = xh - x, n2 = |p|^2, fast the
 * keypoint's fast flag, reach and orb_reach the scan's thresholds: point_reach renews them after
 * every pair that changes an extreme they depend on, so reach is the largest of the minimum
 * distance, the zone radius while no pair is inside, and d_common for a moving point; a fast
 * keypoint of a moving point, for which d_common does not count, is evaluated whatever the
 * reach); ps.changed says whether such an extreme changed. */
/*@ requires valid: \valid_read(cfg) && \valid_read(in);
    requires pair: pg_pair_at(cfg, in, pt.r, h);
    requires dist: pg_sq_dist(in, pt.r, h, n2);
    requires state: pg_ps_ok(ps, in->n_human);
    exits never: \false;
    assigns errno;
    ensures state: pg_ps_ok(\result, in->n_human);
    ensures kept: pg_capped(ps.orb_ratio) ==> pg_capped(\result.orb_ratio);
    ensures contact: (pg_contact(in, pt.r, h) && pt.at_rest == 0 &&
                      \le_double((double)1.0e-6, orb_reach)) ==> pg_capped(\result.orb_ratio);
 */
static PgPointScan pair_detail(const PgConfig* cfg, const PgInput* in, PgPoint pt, uint32_t h,
                               uint32_t fast, double reach, double orb_reach, PgOffset p,
                               double n2, PgPointScan ps)
{
    PgPointScan s = ps;
    const double m = keypoint_margin(cfg, in, h);
    int ssm_exact = 0;
    s.changed = 0;
    if ((pt.speed > 0.0) && (fast == 1u)) {
        ssm_exact = 1;
    }
    /* the distance is needed where it may set the minimum, enter the zone or the SSM */
    if ((ssm_exact != 0) || (maybe_closer(n2, m, pg_max(reach, orb_reach)) != 0)) {
        /* impulse orb: the blends are monotone, keep the largest ratio, blend once later */
        PgOrbBest ob;
        ob.ratio = s.orb_ratio;
        ob.pair = s.pair_io;
        ob.changed = 0;
        ob = pair_orb(cfg, in, pt.r, h, p, n2, ob);
        s.orb_ratio = ob.ratio;
        s.pair_io = ob.pair;
        s.changed = ob.changed;
    }
    if ((ssm_exact != 0) || (maybe_closer(n2, m, reach) != 0)) {
        const double d = pair_distance(n2, m);
        if (d < s.near_d) {
            s.near_d = d;
            s.near = h;
        }
        if (d < s.min_distance) {
            s.min_distance = d;
            s.changed = 1;
        }
        /* reduced speed zone: the first pair inside */
        if ((d < cfg->rsz_radius) && (s.pair_rsz.robot < 0)) {
            s.gamma_rsz = 1.0 - cfg->rsz_speed_factor;
            s.pair_rsz = pair_make(pt.r, h);
            s.changed = 1;
        }
        /* speed and separation: the smallest speed limit decides (scan_point) */
        if (ssm_exact != 0) {
            s.limit_fast = pg_min(s.limit_fast, pg_ssm_speed_limit(cfg, d, human_speed(cfg, in, h)));
            s.seen = 1;
        } else if ((pt.speed > 0.0) && (d < s.d_common)) {
            s.d_common = d;
            s.common = 1;
            s.seen = 1;
            s.changed = 1;
        } else {
            /* nothing more for this pair */
        }
    }
    return s;
}

/* The shared SSM constants: S_p(v) = v^2 / (2a) + b v + c is the protective separation distance
 * of a keypoint at the configured speed bound (pg_ssm_speed_limit). */
typedef struct {
    double a;
    double b;
    double c;
} PgSsmTerms;

/*@ requires valid: \valid_read(cfg);
    exits never: \false;
    assigns \nothing;
 */
static PgSsmTerms ssm_terms(const PgConfig* cfg)
{
    PgSsmTerms t;
    t.a = cfg->ssm_deceleration;
    t.b = cfg->ssm_reaction_time + (cfg->ssm_human_speed / t.a);
    t.c = (cfg->ssm_human_speed * cfg->ssm_reaction_time) + cfg->ssm_intrusion +
          cfg->ssm_robot_uncertainty;
    return t;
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
/*@ requires valid: \valid_read(cfg);
    exits never: \false;
    assigns \nothing;
 */
static double ssm_reach(const PgConfig* cfg, double speed, double best)
{
    const PgSsmTerms t = ssm_terms(cfg);
    const double v =
        ((speed * (1.0 - best)) * (1.0 + PG_SLACK)) + (1.0e-9 * ((t.a * t.b) + t.a + 701.0));
    return (((v * v) / (2.0 * t.a)) + (t.b * v) + t.c) * (1.0 + PG_SLACK);
}

/* Orb ratio, distance, RSZ and the SSM candidate of robot point r over all keypoints. The loop
 * itself only measures |p|^2: a keypoint beyond far2 (and without SSM constants of its own)
 * changes nothing; the others go to pair_detail, after which the thresholds are renewed.
 * The SSM limit of the shared constants is evaluated only where a keypoint of them set d_common:
 * otherwise d_common is ssm_reach, whose limit cannot raise gamma_ssm (ssm_reach). */
/*@ requires valid: \valid_read(cfg) && \valid_read(in);
    requires ready: pg_ready(cfg, in);
    requires keypoints: kp.n == in->n_human && kp.n <= PG_MAX_KEYPOINTS;
    requires index: r < in->n_robot && r < PG_MAX_ROBOT_POINTS;
    requires state: pg_ex_ok(ex, in->n_robot, in->n_human);
    exits never: \false;
    assigns errno;
    ensures state: pg_ex_ok(\result, in->n_robot, in->n_human);
    ensures kept: pg_capped(ex.orb_ratio) ==> pg_capped(\result.orb_ratio);
    ensures contact: (\exists integer k; 0 <= k < in->n_human && pg_contact(in, r, k)) ==>
                     pg_capped(\result.orb_ratio);
 */
static PgExtremes scan_point(const PgConfig* cfg, const PgInput* in, PgKeypoints kp, uint32_t r,
                             PgExtremes ex)
{
    const double* x = in->robot_pos[r];
    PgExtremes e = ex;
    PgPoint pt;
    PgPointScan ps;
    PgReach th;
    uint32_t own = 0u;
    uint32_t h;
    /*@ assert robot: pg_robot_ok(in, r); */
    pt.r = r;
    pt.speed = point_speed(in->robot_vel[r]);
    pt.at_rest = point_at_rest(in->robot_vel[r]);
    ps.orb_ratio = ex.orb_ratio;
    ps.min_distance = ex.min_distance;
    ps.gamma_rsz = ex.gamma_rsz;
    ps.pair_io = ex.pair_io;
    ps.pair_rsz = ex.pair_rsz;
    ps.d_common = 1.0e9;
    if (pt.speed > 0.0) {
        ps.d_common = ssm_reach(cfg, pt.speed, ex.gamma_ssm);
    }
    ps.common = 0;
    ps.limit_fast = 1.0e9;
    ps.seen = 0;
    ps.near_d = 1.0e9;
    ps.near = 0u;
    ps.changed = 0;
    th.orb_reach = 1.0e9;
    th.orb_for = 0.0;
    th.reach = 0.0;
    th.far2 = 0.0;
    if ((pt.speed > 0.0) && (kp.any_fast != 0u)) {
        own = 1u;
    }
    th = point_reach(cfg, kp.margin_max, pt, ps, th);
    /*@ loop invariant idx: 0 <= h <= kp.n;
        loop invariant state: pg_ps_ok(ps, in->n_human);
        loop invariant moving: pt.at_rest == 0 ==> \le_double((double)1.0e-6, th.orb_reach);
        loop invariant far: !\lt_double(th.far2, (double)0.0);
        loop invariant kept: pg_capped(ex.orb_ratio) ==> pg_capped(ps.orb_ratio);
        loop invariant contact: (\exists integer k; 0 <= k < h && pg_contact(in, r, k)) ==>
                                pg_capped(ps.orb_ratio);
        loop assigns h, ps, th, errno;
        loop variant kp.n - h;
     */
    for (h = 0u; h < kp.n; ++h) {
        const double* xh = in->human_pos[h];
        PgOffset p;
        double n2;
        uint32_t fast;
        p.c[0] = xh[0] - x[0];
        p.c[1] = xh[1] - x[1];
        p.c[2] = xh[2] - x[2];
        n2 = (p.c[0] * p.c[0]) + (p.c[1] * p.c[1]) + (p.c[2] * p.c[2]);
        /* the flag counts only for a moving point (pair_detail), and is 0 without any_fast */
        fast = (own != 0u) ? fast_flag(kp, h) : 0u;
        if ((!(n2 > th.far2)) || (fast != 0u)) {
            ps = pair_detail(cfg, in, pt, h, fast, th.reach, th.orb_reach, p, n2, ps);
            if (ps.changed != 0) {
                th = point_reach(cfg, kp.margin_max, pt, ps, th);
            }
        }
    }
    e.orb_ratio = ps.orb_ratio;
    e.min_distance = ps.min_distance;
    e.gamma_rsz = ps.gamma_rsz;
    e.pair_io = ps.pair_io;
    e.pair_rsz = ps.pair_rsz;
    e.near = ps.near;
    /* the largest share of the intended speed above the allowed one: the limit is monotone in
     * the distance for the shared constants, and the share is monotone in the limit */
    if ((pt.speed > 0.0) && (ps.seen != 0)) {
        /* where no keypoint of the shared constants set d_common it is ssm_reach, whose limit
         * cannot raise gamma_ssm (ssm_reach): only the keypoints of their own constants count */
        double limit = ps.limit_fast;
        if (ps.common != 0) {
            limit = pg_min(pg_ssm_speed_limit(cfg, ps.d_common, cfg->ssm_human_speed), limit);
        }
        const double g = pg_clamp(1.0 - (limit / pt.speed), 0.0, 1.0);
        if (g > e.gamma_ssm) {
            e.gamma_ssm = g;
            e.ssm_robot = (int32_t)r;
            e.ssm_d_common = ps.d_common;
            e.ssm_limit = limit;
        }
    }
    return e;
}

/* The distance within which a pair of the shared constants can give the gamma_ssm of robot
 * point ex.ssm_robot at speed (ssm_pair). */
/*@ requires valid: \valid_read(cfg);
    exits never: \false;
    assigns errno;
 */
static double ssm_pair_reach(const PgConfig* cfg, PgExtremes ex, double speed)
{
    const PgSsmTerms t = ssm_terms(cfg);
    const double delta = 1.0e-9 * (ex.ssm_limit + speed + (t.a * t.b) + 1.0) *
                         sqrt((t.b * t.b) + (700.0 / t.a));
    return pg_max(pg_min(ex.ssm_d_common, 1.0e3), t.c) + delta;
}

/* 1 when the pair (r, h) gives gamma_ssm >= best for robot point r at speed (ssm_pair). */
/*@ requires valid: \valid_read(cfg) && \valid_read(in);
    requires pair: pg_pair_at(cfg, in, r, h);
    exits never: \false;
    assigns errno;
 */
static int ssm_pair_hit(const PgConfig* cfg, const PgInput* in, uint32_t r, uint32_t h,
                        uint32_t fast, double reach, double speed, double best)
{
    int hit = 0;
    double n2;
    double m;
    n2 = pg_dist2(in->robot_pos[r], in->human_pos[h]);
    m = keypoint_margin(cfg, in, h);
    if ((fast == 1u) || (maybe_closer(n2, m, reach) != 0)) {
        const double limit = pg_ssm_speed_limit(cfg, pair_distance(n2, m), human_speed(cfg, in, h));
        const double g = pg_clamp(1.0 - (limit / speed), 0.0, 1.0);
        if (g >= best) {
            hit = 1;
        }
    }
    return hit;
}

/* The first keypoint of the robot point that decided gamma_ssm whose pair gives exactly that
 * gamma. A pair of the shared constants can only do so if its limit is within rounding of the
 * smallest one, so if its distance is within delta of max(d_common, c); delta bounds that
 * rounding over the slope of S_p^-1, which is at least 1 / sqrt(b^2 + 700 / a) for distances
 * below 350 m (positions are within 100 m). Every other pair is evaluated exactly. */
/*@ requires valid: \valid_read(cfg) && \valid_read(in);
    requires ready: pg_ready(cfg, in);
    requires keypoints: kp.n == in->n_human && kp.n <= PG_MAX_KEYPOINTS;
    requires index: 0 <= ex.ssm_robot < in->n_robot && ex.ssm_robot < PG_MAX_ROBOT_POINTS;
    exits never: \false;
    assigns errno;
 */
static PgPair ssm_pair(const PgConfig* cfg, const PgInput* in, PgKeypoints kp, PgExtremes ex)
{
    const uint32_t r = (uint32_t)ex.ssm_robot;
    const double speed = point_speed(in->robot_vel[r]);
    const double reach = ssm_pair_reach(cfg, ex, speed);
    PgPair pair = ex.pair_ssm;
    uint32_t h;
    /*@ loop invariant idx: 0 <= h <= kp.n;
        loop assigns h, pair, errno;
        loop variant kp.n - h;
     */
    for (h = 0u; (h < kp.n) && (pair.robot < 0); ++h) {
        if (ssm_pair_hit(cfg, in, r, h, fast_flag(kp, h), reach, speed, ex.gamma_ssm) != 0) {
            pair = pair_make(r, h);
        }
    }
    return pair;
}

/* Fewer keypoints than this leave a seed nothing to skip that would pay for it. */
#define PG_SEED_MIN_KEYPOINTS 8u

/* With fewer keypoints than this the bounding box and the gap tests cost more than the sums
 * they could skip (make bench-instr: 4 to 7 % fewer instructions per tick for 1 to 3 keypoints,
 * about even for 4, more for 5 and above, whatever the window's length). */
#define PG_BOX_MIN_KEYPOINTS 4u

/* The largest window proximity so far, and its pair. */
typedef struct {
    double psi;
    PgPair pair;
} PgPsiBest;

/* pg_window_psi of the window of robot point r and keypoint h of margin m. */
/*@ requires valid: \valid_read(cfg) && \valid_read(in);
    requires ready: pg_ready(cfg, in);
    requires index: r < in->n_window_points && r < PG_MAX_ROBOT_POINTS && h < in->n_human &&
                    h < PG_MAX_KEYPOINTS;
    requires margin: pg_in(m, (double)0.0, (double)PG_LIMIT_MARGIN);
    exits never: \false;
    assigns errno;
 */
static double window_psi_at(const PgConfig* cfg, const PgInput* in, uint32_t r, uint32_t h,
                            double m)
{
    const uint32_t n_samples = cfg->window_n + 1u;
    /*@ assert window: pg_window_row_ok(in, r, n_samples) && pg_keypoint_ok(cfg, in, h); */
    /*@ assert weights: pg_alpha_ok(&cfg->alpha[0], n_samples); */
    return pg_window_psi(in->window[r], n_samples, in->human_pos[h], m, cfg->alpha);
}

/* Weighted proximity over all keypoints for the window of robot point r. A keypoint at distance
 * g from the samples' bounding box has every sample distance >= g, so psi <= S / (g - m) with
 * S the sum of the weights: if that cannot exceed the best psi, the keypoint is skipped. With
 * at least PG_SEED_MIN_KEYPOINTS keypoints, the keypoint found nearest to robot point r
 * (near, from scan_point) is evaluated first, as a seed, and every keypoint is also tested
 * against the seed's psi. Both tests are strict (their slack puts a skipped keypoint's psi below
 * the psi it is tested against), so a skipped keypoint's psi is below one that some keypoint
 * has: it is neither the largest nor tied with it, and the scan in order keeps the largest psi
 * and the first keypoint with it, as evaluating every keypoint would. The seed never skips
 * itself, and its psi is used again at its turn. For PG_BOX_MIN_KEYPOINTS keypoints or more
 * (window_all for fewer: both give the same psi and pair, bit for bit). */
/*@ requires valid: \valid_read(cfg) && \valid_read(in);
    requires window: pg_window_at(cfg, in, r, n);
    requires near: near == 0 || near < in->n_human;
    exits never: \false;
    assigns errno;
 */
static PgPsiBest scan_window(const PgConfig* cfg, const PgInput* in, uint32_t r, uint32_t n,
                             double alpha_sum, uint32_t near, PgPsiBest best)
{
    PgPsiBest e = best;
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
    /*@ loop invariant idx: 0 <= j <= 3;
        loop assigns j, lo[0 .. 2], hi[0 .. 2];
        loop variant 3 - j;
     */
    for (j = 0u; j < 3u; ++j) {
        lo[j] = in->window[r][0][j];
        hi[j] = in->window[r][0][j];
    }
    /*@ loop invariant idx: 1 <= i <= n_samples;
        loop assigns i, j, lo[0 .. 2], hi[0 .. 2];
        loop variant n_samples - i;
     */
    for (i = 1u; (i < n_samples) && (i < PG_MAX_SAMPLES); ++i) {
        /*@ loop invariant idx: 0 <= j <= 3;
            loop assigns j, lo[0 .. 2], hi[0 .. 2];
            loop variant 3 - j;
         */
        for (j = 0u; j < 3u; ++j) {
            lo[j] = pg_min(lo[j], in->window[r][i][j]);
            hi[j] = pg_max(hi[j], in->window[r][i][j]);
        }
    }
    if (n >= PG_SEED_MIN_KEYPOINTS) {
        seed = near;
        seed_psi = window_psi_at(cfg, in, r, seed, keypoint_margin(cfg, in, seed));
        /* psi >= S / 350 for distances below 350 m: the floor only keeps the quotient finite */
        seed_quota = (alpha_sum * (1.0 + (2.0 * PG_SLACK))) / pg_max(seed_psi, 1.0e-100);
    }
    /*@ loop invariant idx: 0 <= h <= n;
        loop assigns h, j, e, quota, quota_for, errno;
        loop variant n - h;
     */
    for (h = 0u; h < n; ++h) {
        const double* xh = in->human_pos[h];
        const double m = keypoint_margin(cfg, in, h);
        double g2 = 0.0;
        int skip = 0;
        /*@ loop invariant idx: 0 <= j <= 3;
            loop assigns j, g2;
            loop variant 3 - j;
         */
        for (j = 0u; j < 3u; ++j) {
            const double gap = pg_max(pg_max(lo[j] - xh[j], xh[j] - hi[j]), 0.0);
            g2 += gap * gap;
        }
        if (e.psi > (alpha_sum * 1.0e-9)) {
            double reach;
            /* every sample is at least quota away when psi <= S (1 + 2e-6) / quota <= best */
            if (!(quota_for >= e.psi) || !(quota_for <= e.psi)) {
                quota = (alpha_sum * (1.0 + (2.0 * PG_SLACK))) / e.psi;
                quota_for = e.psi;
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
                psi = window_psi_at(cfg, in, r, h, m);
            }
            if (psi > e.psi) {
                e.psi = psi;
                e.pair = pair_make(r, h);
            }
        }
    }
    return e;
}

/* Weighted proximity over all keypoints for the window of robot point r, every keypoint
 * evaluated in order (the largest psi and the first keypoint with it). */
/*@ requires valid: \valid_read(cfg) && \valid_read(in);
    requires window: pg_window_at(cfg, in, r, n);
    exits never: \false;
    assigns errno;
 */
static PgPsiBest window_all(const PgConfig* cfg, const PgInput* in, uint32_t r, uint32_t n,
                            PgPsiBest best)
{
    PgPsiBest e = best;
    uint32_t h;
    /*@ loop invariant idx: 0 <= h <= n;
        loop assigns h, e, errno;
        loop variant n - h;
     */
    for (h = 0u; h < n; ++h) {
        const double psi = window_psi_at(cfg, in, r, h, keypoint_margin(cfg, in, h));
        if (psi > e.psi) {
            e.psi = psi;
            e.pair = pair_make(r, h);
        }
    }
    return e;
}

/* The fused gamma (pg_fuse_checked: the configuration was validated, the laws' gammas are in
 * [0, 1]); a function of its own so that step_laws' proof sees only the range. */
/*@ requires args: pg_fusion_ok(beta_io, beta_pw, fusion) && pg_unit(gamma_io) && pg_unit(gamma_pw);
    exits never: \false;
    assigns \nothing;
    ensures range: pg_unit(\result);
 */
static double fuse_gammas(double gamma_io, double gamma_pw, double beta_io, double beta_pw,
                          PgFusion fusion)
{
    return pg_fuse_checked(gamma_io, gamma_pw, beta_io, beta_pw, fusion);
}

/* The final guard: anything outside [0, 1] (or NaN) brakes fully. */
/*@ exits never: \false;
    assigns \nothing;
    ensures range: pg_unit(\result);
 */
static double final_guard(double gamma)
{
    return ((gamma >= 0.0) && (gamma <= 1.0)) ? gamma : 1.0;
}

/* Writes the laws' part of *out (after every value is computed, so that the provers see the
 * writes apart from the arithmetic). */
/*@ requires valid: \valid(out);
    requires laws: pg_unit(gamma_io) && pg_unit(gamma_pw) && pg_unit(fused);
    requires applied: pg_unit(applied);
    requires baselines: pg_unit(ex.gamma_ssm) && pg_unit(ex.gamma_rsz);
    exits never: \false;
    assigns out->gamma_io, out->gamma_pw, out->gamma_ssm, out->gamma_rsz, out->gamma_fused,
            out->gamma, out->orb_ratio, out->psi, out->min_distance, out->pair_io, out->pair_pw,
            out->pair_ssm, out->pair_rsz;
    ensures range: pg_unit(out->gamma) && pg_unit(out->gamma_io) && pg_unit(out->gamma_pw) &&
                   pg_unit(out->gamma_ssm) && pg_unit(out->gamma_rsz) &&
                   pg_unit(out->gamma_fused);
    ensures io: out->gamma_io == gamma_io;
 */
static void output_laws(double gamma_io, double gamma_pw, double fused, double applied,
                        PgExtremes ex, PgOutput* out)
{
    out->gamma_io = gamma_io;
    out->gamma_pw = gamma_pw;
    out->gamma_ssm = ex.gamma_ssm;
    out->gamma_rsz = ex.gamma_rsz;
    out->gamma_fused = fused;
    out->gamma = applied;
    out->orb_ratio = ex.orb_ratio;
    out->psi = ex.psi;
    out->min_distance = ex.min_distance;
    out->pair_io = ex.pair_io;
    out->pair_pw = ex.pair_pw;
    out->pair_ssm = ex.pair_ssm;
    out->pair_rsz = ex.pair_rsz;
}

/* The law's gammas from the extremes (alpha_sum the sum of the window weights); the fused gamma;
 * the applied gamma. */
/*@ requires valid: \valid_read(cfg) && \valid(out);
    requires sep: \separated(out, cfg);
    requires config: pg_valid_config(cfg);
    requires gammas: pg_unit(ex.gamma_ssm) && pg_unit(ex.gamma_rsz);
    exits never: \false;
    assigns out->gamma_io, out->gamma_pw, out->gamma_ssm, out->gamma_rsz, out->gamma_fused,
            out->gamma, out->orb_ratio, out->psi, out->min_distance, out->pair_io, out->pair_pw,
            out->pair_ssm, out->pair_rsz, errno;
    ensures range: pg_unit(out->gamma) && pg_unit(out->gamma_io) && pg_unit(out->gamma_pw) &&
                   pg_unit(out->gamma_ssm) && pg_unit(out->gamma_rsz) &&
                   pg_unit(out->gamma_fused);
    ensures contact: (pg_capped(ex.orb_ratio) && cfg->orb_source == PG_ORB_NOMINAL) ==>
                     pg_is_one(out->gamma_io);
 */
static void evaluate(const PgConfig* cfg, double alpha_sum, PgExtremes ex, PgOutput* out)
{
    /* the parameters are read first, and *out is written last (fewer facts for the provers) */
    const PgLaw law = cfg->law;
    const uint32_t ssm_floor = cfg->ssm_floor;
    const PgFusion fusion = cfg->fusion;
    const double beta_io = cfg->beta_io;
    const double beta_pw = cfg->beta_pw;
    const double kappa_in = cfg->kappa_in;
    const double kappa_out = cfg->kappa_out;
    const double r_in_h = cfg->r_in_h;
    const double r_out_h = cfg->r_out_h;
    const PgOrbSource orb_source = cfg->orb_source;
    double gamma = 1.0;
    double gamma_io;
    double gamma_pw;
    double fused;
    /*@ assert params: pg_fusion_ok(beta_io, beta_pw, fusion) && pg_kappa_ok(kappa_in, kappa_out); */
    if (orb_source == PG_ORB_SHAPED) {
        gamma_io = pg_orb_shaped(ex.orb_ratio, kappa_in, kappa_out);
    } else {
        gamma_io = pg_orb_blend(ex.orb_ratio, kappa_in, kappa_out);
    }
    /*@ assert contact: (pg_capped(ex.orb_ratio) && orb_source == PG_ORB_NOMINAL) ==>
                        pg_is_one(gamma_io); */
    gamma_pw = pg_window_blend(ex.psi, alpha_sum / r_in_h, alpha_sum / r_out_h);
    fused = fuse_gammas(gamma_io, gamma_pw, beta_io, beta_pw, fusion);
    /* the law that drives the phase */
    if (law == PG_LAW_SSM) {
        gamma = ex.gamma_ssm;
    } else if (law == PG_LAW_RSZ) {
        gamma = ex.gamma_rsz;
    } else if (law == PG_LAW_NONE) {
        gamma = 0.0;
    } else {
        gamma = (ssm_floor == 1u) ? pg_max(fused, ex.gamma_ssm) : fused;
    }
    output_laws(gamma_io, gamma_pw, fused, final_guard(gamma), ex, out);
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
    ensures contact: (\old(pg_any_contact(in)) && cfg->orb_source == PG_ORB_NOMINAL) ==>
                     pg_is_one(out->gamma_io);
 */
static void step_laws(const PgConfig* cfg, const PgInput* in, PgOutput* out)
{
    PgExtremes ex;
    PgKeypoints kp;
    uint32_t near[PG_MAX_ROBOT_POINTS] = {0}; /* per robot point its ex.near */
    double alpha_sum = 0.0;
    uint32_t r;
    /*@ loop invariant idx: 0 <= r <= cfg->window_n + 1;
        loop assigns r, alpha_sum;
        loop variant cfg->window_n + 1 - r;
     */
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
    ex.near = 0u;
    ex.pair_io = pg_pair_none;
    ex.pair_pw = pg_pair_none;
    ex.pair_ssm = pg_pair_none;
    ex.pair_rsz = pg_pair_none;
    ex.ssm_robot = -1;
    ex.ssm_d_common = 1.0e9;
    ex.ssm_limit = 0.0;
    kp = keypoints_prepare(cfg, in);
    /* the counts were checked (pg_step_ready); the second bounds state it locally */
    /*@ loop invariant idx: 0 <= r <= in->n_robot;
        loop invariant state: pg_ex_ok(ex, in->n_robot, in->n_human);
        loop invariant near: \forall integer k; 0 <= k < PG_MAX_ROBOT_POINTS ==>
                               (near[k] == 0 || near[k] < in->n_human);
        loop invariant contact: (\exists integer q, k; 0 <= q < r && 0 <= k < in->n_human &&
                                 pg_contact(in, q, k)) ==> pg_capped(ex.orb_ratio);
        loop assigns r, ex, near[0 .. PG_MAX_ROBOT_POINTS - 1], errno;
        loop variant in->n_robot - r;
     */
    for (r = 0u; (r < in->n_robot) && (r < PG_MAX_ROBOT_POINTS); ++r) {
        ex = scan_point(cfg, in, kp, r, ex);
        near[r] = ex.near;
    }
    if (ex.ssm_robot >= 0) {
        ex.pair_ssm = ssm_pair(cfg, in, kp, ex);
    }
    /*@ loop invariant idx: 0 <= r <= in->n_window_points;
        loop invariant state: pg_ex_ok(ex, in->n_robot, in->n_human);
        loop invariant contact: pg_any_contact(in) ==> pg_capped(ex.orb_ratio);
        loop assigns r, ex, errno;
        loop variant in->n_window_points - r;
     */
    for (r = 0u; (r < in->n_window_points) && (r < PG_MAX_ROBOT_POINTS); ++r) {
        PgPsiBest best;
        best.psi = ex.psi;
        best.pair = ex.pair_pw;
        if (kp.n < PG_BOX_MIN_KEYPOINTS) {
            best = window_all(cfg, in, r, kp.n, best);
        } else {
            best = scan_window(cfg, in, r, kp.n, alpha_sum, near[r], best);
        }
        ex.psi = best.psi;
        ex.pair_pw = best.pair;
    }
    evaluate(cfg, alpha_sum, ex, out);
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
