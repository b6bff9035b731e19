/* phaseguard: a piecewise-linear path in phase, x_d(phi), for callers without a motion generator.
 * The path is only re-timed by the kernel, never changed. */
#ifndef PHASEGUARD_PG_PATH_H
#define PHASEGUARD_PG_PATH_H

#include <stdint.h>

#include "pg_types.h"

/* Waypoints at strictly increasing phases knot[0] = 0 < ... < knot[n-1] = 1. */
typedef struct {
    uint32_t n;                         /* [-] waypoints used, 2 .. PG_MAX_WAYPOINTS */
    uint8_t cyclic;                     /* [0|1] phase wraps; then point[n-1] must equal point[0] */
    double knot[PG_MAX_WAYPOINTS];      /* [phase] knot phases */
    double point[PG_MAX_WAYPOINTS][3];  /* [m] waypoint positions */
} PgPath;

/* Returns PG_OK or PG_ERR_PATH (count, knots, non-finite or too large points, open cyclic path). */
/*@ requires valid: path == \null || \valid_read(path);
    assigns \nothing;
    exits never: \false;
    ensures codes: \result == PG_OK || \result == PG_ERR_NULL || \result == PG_ERR_PATH;
    ensures null: path == \null ==> \result == PG_ERR_NULL;
    ensures count: \result == PG_OK ==> 2 <= path->n <= PG_MAX_WAYPOINTS && path->cyclic <= 1;
 */
PgStatus pg_path_validate(const PgPath* path);

/* Position x_d(phi) [m] and derivative dx_d/dphi [m/phase] (the segment ahead at a knot) at phi;
 * phi is clamped (open path) or wrapped (cyclic path). Writes zeros and returns a status on error. */
/*@ requires valid: (path == \null || \valid_read(path)) &&
                    (pos == \null || \valid(pos + (0 .. 2))) &&
                    (dpos == \null || \valid(dpos + (0 .. 2)));
    requires sep: pos == \null || dpos == \null || \separated(pos + (0 .. 2), dpos + (0 .. 2));
    requires sep_path: path == \null || ((pos == \null || \separated(path, pos + (0 .. 2))) &&
                                          (dpos == \null || \separated(path, dpos + (0 .. 2))));
    exits never: \false;
    assigns pos[0 .. 2], dpos[0 .. 2], errno;
    ensures codes: \result == PG_OK || \result == PG_ERR_NULL || \result == PG_ERR_PATH;
 */
PgStatus pg_path_eval(const PgPath* path, double phi, double pos[3], double dpos[3]);

/* Window samples x_d(phi + i delta), i = 0..n, with delta = window_delta / n; beyond the end of
 * an open path the samples stay at its last point. */
/*@ requires valid: (path == \null || \valid_read(path)) &&
                    (samples == \null || n > PG_MAX_WINDOW || \valid(samples + (0 .. n)));
    requires sep: path == \null || samples == \null || n > PG_MAX_WINDOW ||
                  \separated(path, samples + (0 .. n));
    assigns samples[0 .. n][0 .. 2], errno;
    exits never: \false;
    ensures codes: \result == PG_OK || \result == PG_ERR_NULL || \result == PG_ERR_PATH;
 */
PgStatus pg_path_window(const PgPath* path, double phi, double window_delta, uint32_t n,
                        double samples[][3]);

/* Writes robot point `robot` of *in from the path at in->phase.phi: position x_d(phi), intended
 * velocity x_d'(phi) cfg->omega and cfg->window_n + 1 window samples (kinematic tracking). */
/*@ requires valid: (path == \null || \valid_read(path)) && (cfg == \null || \valid_read(cfg)) &&
                    (in == \null || \valid(in));
    requires sep: in == \null || ((path == \null || \separated(path, in)) &&
                                   (cfg == \null || \separated(cfg, in)));
    exits never: \false;
    assigns in->robot_pos[robot][0 .. 2], in->robot_vel[robot][0 .. 2],
            in->window[robot][0 .. PG_MAX_WINDOW][0 .. 2], errno;
    ensures codes: \result == PG_OK || \result == PG_ERR_NULL || \result == PG_ERR_PATH;
 */
PgStatus pg_path_fill_point(const PgPath* path, const PgConfig* cfg, uint32_t robot, PgInput* in);

#endif /* PHASEGUARD_PG_PATH_H */
