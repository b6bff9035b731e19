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
static int keypoint_stale(const PgConfig* cfg, double age)
{
    return (age > cfg->max_age) ? 1 : 0;
}

/* Records a fault for element `index` of `field` when st is not PG_OK. */
static void record_if(PgOutput* out, uint32_t field, uint32_t index, PgStatus st)
{
    if (st != PG_OK) {
        pg_fault_record(out, field, (int32_t)index, st);
    }
}

/* True when the counts are within capacity and fit the configured laws. */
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
static PgStatus check_vec(const double x[3], double limit)
{
    PgStatus st = PG_OK;
    if (pg_is_bad3(x, limit) != 0) {
        st = pg_check_vec(x, limit);
    }
    return st;
}

/* pg_check_scalar likewise. */
static PgStatus check_scalar(double x, double lo, double hi)
{
    PgStatus st = PG_OK;
    if (!((x >= lo) && (x <= hi))) {
        st = pg_check_scalar(x, lo, hi);
    }
    return st;
}

static void check_robot(const PgConfig* cfg, const PgInput* in, PgOutput* out)
{
    uint32_t r;
    uint32_t i;
    /* positions, intended velocities, then window samples */
    for (r = 0u; r < in->n_robot; ++r) {
        record_if(out, PG_FAULT_ROBOT_POS, r, check_vec(in->robot_pos[r], PG_LIMIT_POSITION));
    }
    for (r = 0u; r < in->n_robot; ++r) {
        record_if(out, PG_FAULT_ROBOT_VEL, r, check_vec(in->robot_vel[r], PG_LIMIT_SPEED));
    }
    for (r = 0u; r < in->n_window_points; ++r) {
        PgStatus st = PG_OK;
        for (i = 0u; i <= cfg->window_n; ++i) {
            if (pg_is_bad3(in->window[r][i], PG_LIMIT_POSITION) != 0) {
                st = pg_status_worse(st, pg_check_vec(in->window[r][i], PG_LIMIT_POSITION));
            }
        }
        record_if(out, PG_FAULT_WINDOW, r, st);
    }
}

static void check_human(const PgConfig* cfg, const PgInput* in, PgOutput* out)
{
    uint32_t h;
    /* positions, radii, ages (range, then staleness), velocities where measured */
    for (h = 0u; h < in->n_human; ++h) {
        record_if(out, PG_FAULT_HUMAN_POS, h, check_vec(in->human_pos[h], PG_LIMIT_POSITION));
    }
    for (h = 0u; h < in->n_human; ++h) {
        record_if(out, PG_FAULT_HUMAN_RADIUS, h,
                  check_scalar(in->human_radius[h], 0.0, PG_LIMIT_RADIUS));
    }
    for (h = 0u; h < in->n_human; ++h) {
        const PgStatus st = check_scalar(in->human_age[h], 0.0, PG_LIMIT_AGE);
        record_if(out, PG_FAULT_HUMAN_AGE, h, st);
        if ((st == PG_OK) && (keypoint_stale(cfg, in->human_age[h]) != 0)) {
            pg_fault_record(out, PG_FAULT_STALE, (int32_t)h, PG_ERR_STALE);
        }
    }
    for (h = 0u; h < in->n_human; ++h) {
        if (in->human_has_vel[h] > 1u) {
            pg_fault_record(out, PG_FAULT_HUMAN_VEL, (int32_t)h, PG_ERR_RANGE);
        } else if (in->human_has_vel[h] == 1u) {
            record_if(out, PG_FAULT_HUMAN_VEL, h, check_vec(in->human_vel[h], PG_LIMIT_SPEED));
        } else {
            /* no velocity measured: nothing to check */
        }
    }
}

/* 1 when no component of x exceeds limit in magnitude (0 for NaN): pg_is_bad3 == 0, decided
 * with |x_i| <= limit, the same truth value for every double including NaN, +-0 and +-Inf. */
static uint32_t vec_good(const double x[3], double limit)
{
    uint32_t good = 0u;
    if ((fabs(x[0]) <= limit) && (fabs(x[1]) <= limit) && (fabs(x[2]) <= limit)) {
        good = 1u;
    }
    return good;
}

/* 1 when every measurement passes every check of check_robot and check_human (counts already
 * checked): the common case is decided in one pass, and only an input with a fault runs the
 * checks that name it. */
static int all_good(const PgConfig* cfg, const PgInput* in)
{
    uint32_t good = 1u;
    uint32_t r;
    uint32_t h;
    uint32_t i;
    for (r = 0u; (r < in->n_robot) && (r < PG_MAX_ROBOT_POINTS); ++r) {
        good &= vec_good(in->robot_pos[r], PG_LIMIT_POSITION) & vec_good(in->robot_vel[r], PG_LIMIT_SPEED);
    }
    for (r = 0u; (r < in->n_window_points) && (r < PG_MAX_ROBOT_POINTS); ++r) {
        for (i = 0u; (i <= cfg->window_n) && (i < PG_MAX_SAMPLES); ++i) {
            good &= vec_good(in->window[r][i], PG_LIMIT_POSITION);
        }
    }
    for (h = 0u; (h < in->n_human) && (h < PG_MAX_KEYPOINTS); ++h) {
        const double radius = in->human_radius[h];
        const double age = in->human_age[h];
        const uint8_t has_vel = in->human_has_vel[h];
        good &= vec_good(in->human_pos[h], PG_LIMIT_POSITION);
        good &= ((radius >= 0.0) && (radius <= PG_LIMIT_RADIUS)) ? 1u : 0u;
        good &= ((age >= 0.0) && (age <= PG_LIMIT_AGE) && (keypoint_stale(cfg, age) == 0)) ? 1u : 0u;
        good &= (has_vel <= 1u) ? 1u : 0u;
        if (has_vel == 1u) {
            good &= vec_good(in->human_vel[h], PG_LIMIT_SPEED);
        }
    }
    return (good == 1u) ? 1 : 0;
}

void pg_input_check(const PgConfig* cfg, const PgInput* in, PgOutput* out)
{
    /* counts bound every loop below, so they come first and stop the check */
    if (counts_ok(cfg, in) == 0) {
        pg_fault_record(out, PG_FAULT_COUNT, -1, PG_ERR_COUNT);
        return;
    }
    if (all_good(cfg, in) == 0) {
        check_robot(cfg, in, out);
        check_human(cfg, in, out);
    }
}
