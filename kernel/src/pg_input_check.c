/* phaseguard: the input check of pg_step(): counts first, then every element in a fixed order. */
#include <stdbool.h>
#include <stddef.h>

#include "pg_internal.h"
#include "pg_math.h"

void pg_fault_record(PgOutput* out, uint32_t field, int32_t index, PgStatus status)
{
    out->faults |= field;
    if (out->status == PG_OK) {
        out->status = status;
        out->bad_field = field;
        out->bad_index = index;
    }
}

/* 1 when a keypoint of this (in-range) age is stale: older than max_age. */
/*@ requires valid: \valid_read(cfg);
    exits never: \false;
    assigns \nothing;
    ensures flag: \result == 0 || \result == 1;
    ensures def: \result == 0 <==> !\lt_double(cfg->max_age, age);
 */
static int keypoint_stale(const PgConfig* cfg, double age)
{
    return (age > cfg->max_age) ? 1 : 0;
}

/* Records a fault for element `index` of `field` when st is not PG_OK. */
/*@ requires valid: \valid(out);
    exits never: \false;
    assigns out->faults, out->status, out->bad_field, out->bad_index;
    ensures ok: out->status == PG_OK ==> (\old(out->status) == PG_OK && st == PG_OK);
    ensures codes: out->status == \old(out->status) || out->status == st;
 */
static void record_if(PgOutput* out, uint32_t field, uint32_t index, PgStatus st)
{
    if (st != PG_OK) {
        pg_fault_record(out, field, (int32_t)index, st);
    }
}

/* True when the counts are within capacity and fit the configured laws. */
/*@ requires valid: \valid_read(cfg) && \valid_read(in);
    exits never: \false;
    assigns \nothing;
    ensures def: \result != 0 <==> pg_counts_ok(cfg, in);
 */
static int counts_ok(const PgConfig* cfg, const PgInput* in)
{
    const bool window_needed = (cfg->law == PG_LAW_FUSED) && (cfg->beta_pw > 0.0);
    int ok = 1;
    if ((in->n_robot < 1u) || (in->n_robot > PG_MAX_ROBOT_POINTS) ||
        (in->n_human > PG_MAX_KEYPOINTS) || (in->n_window_points > in->n_robot)) {
        ok = 0;
    } else if (window_needed && (in->n_window_points < 1u)) {
        ok = 0;
    } else {
        ok = 1;
    }
    return ok;
}

/* pg_check_vec with the common case decided inline: the classifying call (non-finite or out of
 * range) only runs for an element that is bad. Same result as pg_check_vec. */
/*@ requires valid: \valid_read(x + (0 .. 2));
    requires limit_ok: \is_finite(limit) && \le_double((double)0.0, limit);
    exits never: \false;
    assigns \nothing;
    ensures codes: pg_meas_status(\result);
    ensures ok: \result == PG_OK <==> pg_vec_mag(x, limit);
 */
static PgStatus check_vec(const double x[3], double limit)
{
    PgStatus st = PG_OK;
    if (pg_is_bad3(x, limit) != 0) {
        st = pg_check_vec(x, limit);
    }
    return st;
}

/* pg_check_scalar likewise. */
/*@ requires bounds: \is_finite(lo) && \is_finite(hi);
    exits never: \false;
    assigns \nothing;
    ensures codes: pg_meas_status(\result);
    ensures ok: \result == PG_OK <==> pg_in(x, lo, hi);
 */
static PgStatus check_scalar(double x, double lo, double hi)
{
    PgStatus st = PG_OK;
    if (!((x >= lo) && (x <= hi))) {
        st = pg_check_scalar(x, lo, hi);
    }
    return st;
}

/* The check of every robot point and window sample: the status stays PG_OK only if each is
 * within its limit. The counts are read once (the loops' facts then need no memory frame). */
/*@ requires valid: \valid_read(cfg) && \valid_read(in) && \valid(out);
    requires sep: \separated(out, cfg) && \separated(out, in);
    requires counts: pg_counts_ok(cfg, in) && 1 <= cfg->window_n <= PG_MAX_WINDOW;
    exits never: \false;
    assigns out->faults, out->status, out->bad_field, out->bad_index;
    ensures ok: out->status == PG_OK ==>
                (\old(out->status) == PG_OK && pg_robots_ok(in, \old(in->n_robot)) &&
                 pg_windows_ok(in, \old(in->n_window_points), \old(cfg->window_n) + 1));
    ensures codes: out->status == \old(out->status) || pg_meas_status(out->status);
 */
static void check_robot(const PgConfig* cfg, const PgInput* in, PgOutput* out)
{
    const uint32_t n_robot = in->n_robot;
    const uint32_t n_window = in->n_window_points;
    const uint32_t n_samples = cfg->window_n + 1u;
    uint32_t r;
    uint32_t i;
    /* positions, intended velocities, then window samples */
    /*@ loop invariant idx: 0 <= r <= n_robot;
        loop invariant ok: out->status == PG_OK ==> (\at(out->status, Pre) == PG_OK &&
          (\forall integer k; 0 <= k < r ==>
             pg_vec_mag(&in->robot_pos[k][0], (double)PG_LIMIT_POSITION)));
        loop invariant codes: out->status == \at(out->status, Pre) || pg_meas_status(out->status);
        loop assigns r, out->faults, out->status, out->bad_field, out->bad_index;
        loop variant n_robot - r;
     */
    for (r = 0u; r < n_robot; ++r) {
        record_if(out, PG_FAULT_ROBOT_POS, r, check_vec(in->robot_pos[r], PG_LIMIT_POSITION));
    }
    /*@ loop invariant idx: 0 <= r <= n_robot;
        loop invariant ok: out->status == PG_OK ==> (\at(out->status, Pre) == PG_OK &&
          (\forall integer k; 0 <= k < n_robot ==>
             pg_vec_mag(&in->robot_pos[k][0], (double)PG_LIMIT_POSITION)) &&
          (\forall integer k; 0 <= k < r ==>
             pg_vec_mag(&in->robot_vel[k][0], (double)PG_LIMIT_SPEED)));
        loop invariant codes: out->status == \at(out->status, Pre) || pg_meas_status(out->status);
        loop assigns r, out->faults, out->status, out->bad_field, out->bad_index;
        loop variant n_robot - r;
     */
    for (r = 0u; r < n_robot; ++r) {
        record_if(out, PG_FAULT_ROBOT_VEL, r, check_vec(in->robot_vel[r], PG_LIMIT_SPEED));
    }
    /*@ loop invariant idx: 0 <= r <= n_window;
        loop invariant ok: out->status == PG_OK ==> (\at(out->status, Pre) == PG_OK &&
          pg_robots_ok(in, n_robot) && pg_windows_ok(in, r, n_samples));
        loop invariant codes: out->status == \at(out->status, Pre) || pg_meas_status(out->status);
        loop assigns r, i, out->faults, out->status, out->bad_field, out->bad_index;
        loop variant n_window - r;
     */
    for (r = 0u; r < n_window; ++r) {
        PgStatus st = PG_OK;
        /*@ loop invariant idx: 0 <= i <= n_samples;
            loop invariant codes: pg_meas_status(st);
            loop invariant ok: st == PG_OK ==> pg_samples_ok(&in->window[r][0], i);
            loop assigns i, st;
            loop variant n_samples - i;
         */
        for (i = 0u; i < n_samples; ++i) {
            if (pg_is_bad3(in->window[r][i], PG_LIMIT_POSITION) != 0) {
                st = pg_status_worse(st, pg_check_vec(in->window[r][i], PG_LIMIT_POSITION));
            }
        }
        record_if(out, PG_FAULT_WINDOW, r, st);
    }
}

/* The check of every keypoint: the status stays PG_OK only if each is within its limits. */
/*@ requires valid: \valid_read(cfg) && \valid_read(in) && \valid(out);
    requires sep: \separated(out, cfg) && \separated(out, in);
    requires counts: in->n_human <= PG_MAX_KEYPOINTS;
    exits never: \false;
    assigns out->faults, out->status, out->bad_field, out->bad_index;
    ensures ok: out->status == PG_OK ==>
                (\old(out->status) == PG_OK && pg_keypoints_ok(cfg, in, \old(in->n_human)));
    ensures codes: out->status == \old(out->status) || pg_meas_status(out->status) ||
                   out->status == PG_ERR_STALE;
 */
static void check_human(const PgConfig* cfg, const PgInput* in, PgOutput* out)
{
    const uint32_t n_human = in->n_human;
    uint32_t h;
    /* positions, radii, ages (range, then staleness), velocities where measured */
    /*@ loop invariant idx: 0 <= h <= n_human;
        loop invariant ok: out->status == PG_OK ==> (\at(out->status, Pre) == PG_OK &&
          (\forall integer k; 0 <= k < h ==>
             pg_vec_mag(&in->human_pos[k][0], (double)PG_LIMIT_POSITION)));
        loop invariant codes: out->status == \at(out->status, Pre) || pg_meas_status(out->status);
        loop assigns h, out->faults, out->status, out->bad_field, out->bad_index;
        loop variant n_human - h;
     */
    for (h = 0u; h < n_human; ++h) {
        record_if(out, PG_FAULT_HUMAN_POS, h, check_vec(in->human_pos[h], PG_LIMIT_POSITION));
    }
    /*@ loop invariant idx: 0 <= h <= n_human;
        loop invariant ok: out->status == PG_OK ==> (\at(out->status, Pre) == PG_OK &&
          (\forall integer k; 0 <= k < n_human ==>
             pg_vec_mag(&in->human_pos[k][0], (double)PG_LIMIT_POSITION)) &&
          (\forall integer k; 0 <= k < h ==>
             pg_in(in->human_radius[k], (double)0.0, (double)PG_LIMIT_RADIUS)));
        loop invariant codes: out->status == \at(out->status, Pre) || pg_meas_status(out->status);
        loop assigns h, out->faults, out->status, out->bad_field, out->bad_index;
        loop variant n_human - h;
     */
    for (h = 0u; h < n_human; ++h) {
        record_if(out, PG_FAULT_HUMAN_RADIUS, h,
                  check_scalar(in->human_radius[h], 0.0, PG_LIMIT_RADIUS));
    }
    /*@ loop invariant idx: 0 <= h <= n_human;
        loop invariant ok: out->status == PG_OK ==> (\at(out->status, Pre) == PG_OK &&
          (\forall integer k; 0 <= k < n_human ==>
             pg_vec_mag(&in->human_pos[k][0], (double)PG_LIMIT_POSITION) &&
             pg_in(in->human_radius[k], (double)0.0, (double)PG_LIMIT_RADIUS)) &&
          (\forall integer k; 0 <= k < h ==>
             pg_in(in->human_age[k], (double)0.0, (double)PG_LIMIT_AGE) &&
             !\lt_double(cfg->max_age, in->human_age[k])));
        loop invariant codes: out->status == \at(out->status, Pre) || pg_meas_status(out->status) ||
                              out->status == PG_ERR_STALE;
        loop assigns h, out->faults, out->status, out->bad_field, out->bad_index;
        loop variant n_human - h;
     */
    for (h = 0u; h < n_human; ++h) {
        const PgStatus st = check_scalar(in->human_age[h], 0.0, PG_LIMIT_AGE);
        record_if(out, PG_FAULT_HUMAN_AGE, h, st);
        if ((st == PG_OK) && (keypoint_stale(cfg, in->human_age[h]) != 0)) {
            pg_fault_record(out, PG_FAULT_STALE, (int32_t)h, PG_ERR_STALE);
        }
    }
    /*@ loop invariant idx: 0 <= h <= n_human;
        loop invariant ok: out->status == PG_OK ==> (\at(out->status, Pre) == PG_OK &&
          (\forall integer k; 0 <= k < n_human ==>
             pg_vec_mag(&in->human_pos[k][0], (double)PG_LIMIT_POSITION) &&
             pg_in(in->human_radius[k], (double)0.0, (double)PG_LIMIT_RADIUS) &&
             pg_in(in->human_age[k], (double)0.0, (double)PG_LIMIT_AGE) &&
             !\lt_double(cfg->max_age, in->human_age[k])) &&
          (\forall integer k; 0 <= k < h ==> in->human_has_vel[k] <= 1 &&
             (in->human_has_vel[k] == 1 ==>
                pg_vec_mag(&in->human_vel[k][0], (double)PG_LIMIT_SPEED))));
        loop invariant codes: out->status == \at(out->status, Pre) || pg_meas_status(out->status) ||
                              out->status == PG_ERR_STALE;
        loop assigns h, out->faults, out->status, out->bad_field, out->bad_index;
        loop variant n_human - h;
     */
    for (h = 0u; h < n_human; ++h) {
        if (in->human_has_vel[h] > 1u) {
            pg_fault_record(out, PG_FAULT_HUMAN_VEL, (int32_t)h, PG_ERR_RANGE);
        } else if (in->human_has_vel[h] == 1u) {
            record_if(out, PG_FAULT_HUMAN_VEL, h, check_vec(in->human_vel[h], PG_LIMIT_SPEED));
        } else {
            /* no velocity measured: nothing to check */
        }
    }
}

/* 1 when |x| <= limit (0 for NaN and +-Inf, limit being finite): two comparisons rather than
 * fabs(x) <= limit (the same truth value) so that WP needs no libm contract. */
/*@ requires limit_ok: \is_finite(limit) && \le_double((double)0.0, limit);
    exits never: \false;
    assigns \nothing;
    ensures flag: \result == 0 || \result == 1;
    ensures good: \result == 1 ==> pg_mag(x, limit);
 */
static uint32_t mag_good(double x, double limit)
{
    return ((x >= -limit) && (x <= limit)) ? 1u : 0u;
}

/* 1 when no component of x exceeds limit in magnitude (0 for NaN): pg_is_bad3 == 0, decided
 * without the branches of its sum. */
/*@ requires valid: \valid_read(x + (0 .. 2));
    requires limit_ok: \is_finite(limit) && \le_double((double)0.0, limit);
    exits never: \false;
    assigns \nothing;
    ensures flag: \result == 0 || \result == 1;
    ensures good: \result == 1 ==> pg_vec_mag(x, limit);
 */
static uint32_t vec_good(const double x[3], double limit)
{
    return mag_good(x[0], limit) & mag_good(x[1], limit) & mag_good(x[2], limit);
}

/* 1 when keypoint h passes every check of check_human. */
/*@ requires valid: \valid_read(cfg) && \valid_read(in);
    requires index: 0 <= h < PG_MAX_KEYPOINTS;
    exits never: \false;
    assigns \nothing;
    ensures flag: \result == 0 || \result == 1;
    ensures good: \result == 1 ==> pg_keypoint_ok(cfg, in, h);
 */
static uint32_t keypoint_good(const PgConfig* cfg, const PgInput* in, uint32_t h)
{
    const double radius = in->human_radius[h];
    const double age = in->human_age[h];
    const uint8_t has_vel = in->human_has_vel[h];
    uint32_t good = vec_good(in->human_pos[h], PG_LIMIT_POSITION);
    good &= ((radius >= 0.0) && (radius <= PG_LIMIT_RADIUS)) ? 1u : 0u;
    good &= ((age >= 0.0) && (age <= PG_LIMIT_AGE) && (keypoint_stale(cfg, age) == 0)) ? 1u : 0u;
    good &= (has_vel <= 1u) ? 1u : 0u;
    if (has_vel == 1u) {
        good &= vec_good(in->human_vel[h], PG_LIMIT_SPEED);
    }
    return good;
}

/* 1 when every measurement passes every check of check_robot and check_human (counts already
 * checked): the common case is decided in one pass, and only an input with a fault runs the
 * checks that name it. */
/*@ requires valid: \valid_read(cfg) && \valid_read(in);
    requires counts: pg_counts_ok(cfg, in) && 1 <= cfg->window_n <= PG_MAX_WINDOW;
    exits never: \false;
    assigns \nothing;
    ensures flag: \result == 0 || \result == 1;
    ensures good: \result == 1 ==> (pg_robots_ok(in, in->n_robot) &&
                  pg_windows_ok(in, in->n_window_points, cfg->window_n + 1) &&
                  pg_keypoints_ok(cfg, in, in->n_human));
 */
static int all_good(const PgConfig* cfg, const PgInput* in)
{
    uint32_t good = 1u;
    uint32_t r;
    uint32_t h;
    uint32_t i;
    /*@ loop invariant idx: 0 <= r <= in->n_robot;
        loop invariant flag: good == 0 || good == 1;
        loop invariant good: good == 1 ==> pg_robots_ok(in, r);
        loop assigns r, good;
        loop variant in->n_robot - r;
     */
    for (r = 0u; (r < in->n_robot) && (r < PG_MAX_ROBOT_POINTS); ++r) {
        good &= vec_good(in->robot_pos[r], PG_LIMIT_POSITION) & vec_good(in->robot_vel[r], PG_LIMIT_SPEED);
    }
    /*@ loop invariant idx: 0 <= r <= in->n_window_points;
        loop invariant flag: good == 0 || good == 1;
        loop invariant good: good == 1 ==>
          (pg_robots_ok(in, in->n_robot) && pg_windows_ok(in, r, cfg->window_n + 1));
        loop assigns r, i, good;
        loop variant in->n_window_points - r;
     */
    for (r = 0u; (r < in->n_window_points) && (r < PG_MAX_ROBOT_POINTS); ++r) {
        /*@ loop invariant idx: 0 <= i <= cfg->window_n + 1;
            loop invariant flag: good == 0 || good == 1;
            loop invariant good: good == 1 ==>
              (pg_robots_ok(in, in->n_robot) && pg_windows_ok(in, r, cfg->window_n + 1) &&
               pg_samples_ok(&in->window[r][0], i));
            loop assigns i, good;
            loop variant cfg->window_n + 1 - i;
         */
        for (i = 0u; (i <= cfg->window_n) && (i < PG_MAX_SAMPLES); ++i) {
            good &= vec_good(in->window[r][i], PG_LIMIT_POSITION);
        }
    }
    /*@ loop invariant idx: 0 <= h <= in->n_human;
        loop invariant flag: good == 0 || good == 1;
        loop invariant good: good == 1 ==>
          (pg_robots_ok(in, in->n_robot) && pg_windows_ok(in, in->n_window_points, cfg->window_n + 1) &&
           pg_keypoints_ok(cfg, in, h));
        loop assigns h, good;
        loop variant in->n_human - h;
     */
    for (h = 0u; (h < in->n_human) && (h < PG_MAX_KEYPOINTS); ++h) {
        good &= keypoint_good(cfg, in, h);
    }
    return (good == 1u) ? 1 : 0;
}

int pg_input_good(const PgConfig* cfg, const PgInput* in)
{
    int good = 0;
    if ((counts_ok(cfg, in) != 0) && (all_good(cfg, in) != 0)) {
        good = 1;
    }
    return good;
}

void pg_input_check(const PgConfig* cfg, const PgInput* in, PgOutput* out)
{
    /* counts bound every loop below, so they come first and stop the check */
    if (counts_ok(cfg, in) == 0) {
        pg_fault_record(out, PG_FAULT_COUNT, -1, PG_ERR_COUNT);
        return;
    }
    /*@ assert counts: pg_counts_ok(cfg, in); */
    if (all_good(cfg, in) == 0) {
        check_robot(cfg, in, out);
        /*@ assert robots: out->status == PG_OK ==>
              (pg_robots_ok(in, in->n_robot) && pg_windows_ok(in, in->n_window_points, cfg->window_n + 1)); */
        check_human(cfg, in, out);
        /*@ assert counts_kept: pg_counts_ok(cfg, in); */
        /*@ assert keypoints: out->status == PG_OK ==> pg_keypoints_ok(cfg, in, in->n_human); */
        /*@ assert robots_kept: out->status == PG_OK ==>
              (pg_robots_ok(in, in->n_robot) && pg_windows_ok(in, in->n_window_points, cfg->window_n + 1)); */
    }
}
