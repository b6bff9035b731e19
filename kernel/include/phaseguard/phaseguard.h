/* phaseguard: human-aware phase-progress control for collaborative robots.
 *
 * Umbrella header. The kernel implements the Impulse Orb and Prognosis Window braking laws of
 * Zardykhan et al., "Collision Preventing Phase-Progress Control for Velocity Adaptation in
 * Human-Robot Collaboration", with the continuous orb blend (the printed Eq. (4)/(7) is
 * discontinuous), a shaped-orb fixed point, mean/max fusion, an ISO/TS 15066 SSM floor, the
 * Reduced Speed Zone baseline and a jerk-limited phase-rate limiter. C99, no heap, no stdio. */
#ifndef PHASEGUARD_PHASEGUARD_H
#define PHASEGUARD_PHASEGUARD_H

#include "pg_config.h"
#include "pg_defaults.h"
#include "pg_laws.h"
#include "pg_path.h"
#include "pg_phase.h"
#include "pg_status.h"
#include "pg_step.h"
#include "pg_types.h"

#define PG_VERSION_MAJOR 0
#define PG_VERSION_MINOR 1
#define PG_VERSION_PATCH 0
#define PG_VERSION_STRING "0.1.0" /* kept equal to MAJOR.MINOR.PATCH by a test */

/* Returns the kernel version, "MAJOR.MINOR.PATCH". */
/*@ assigns \nothing;
    exits never: \false;
    ensures named: \result != \null;
 */
const char* pg_version(void);

/* Returns the compiler and flags the kernel was built with (static string). */
/*@ assigns \nothing;
    exits never: \false;
    ensures named: \result != \null;
 */
const char* pg_build_info(void);

#endif /* PHASEGUARD_PHASEGUARD_H */
