/* phaseguard: status codes and fault bits.
 *
 * What went wrong (status, fault bits, first bad element) is kept apart from what the robot
 * must do (gamma): every non-OK status comes with gamma = 1. */
#ifndef PHASEGUARD_PG_STATUS_H
#define PHASEGUARD_PG_STATUS_H

#include <stdint.h>

/* One status per cause; configuration errors name the parameter. */
typedef enum {
    PG_OK = 0,
    PG_ERR_NULL,            /* a required pointer is NULL */
    /* configuration (pg_config_validate and the single-pair laws) */
    PG_ERR_CFG_KAPPA_IN,    /* kappa_in not finite or not in [PG_KAPPA_MIN, 1e3] s */
    PG_ERR_CFG_KAPPA_OUT,   /* kappa_out not finite, not in [PG_KAPPA_MIN, 1e3] s, or < kappa_in */
    PG_ERR_CFG_ORB_SOURCE,  /* orb_source not a PgOrbSource */
    PG_ERR_CFG_WINDOW_N,    /* window_n not in [1, PG_MAX_WINDOW] */
    PG_ERR_CFG_WINDOW_DELTA,/* window_delta not in [0, 1] */
    PG_ERR_CFG_ALPHA,       /* an alpha_i < 0, not finite or > 1e6, or none >= PG_ALPHA_MIN */
    PG_ERR_CFG_R_IN,        /* r_in_h not in [PG_MIN_DISTANCE, 100] m */
    PG_ERR_CFG_R_OUT,       /* r_out_h not in (0, 100] m or below r_in_h */
    PG_ERR_CFG_BETA,        /* beta_io or beta_pw negative, not finite, or above 1e6 */
    PG_ERR_CFG_BETA_ZERO,   /* beta_io and beta_pw both zero */
    PG_ERR_CFG_FUSION,      /* fusion not a PgFusion */
    PG_ERR_CFG_LAW,         /* law not a PgLaw */
    PG_ERR_CFG_SSM,         /* an SSM parameter out of range */
    PG_ERR_CFG_RSZ,         /* rsz_radius or rsz_speed_factor out of range */
    PG_ERR_CFG_MAX_AGE,     /* max_age not in [0, 1e3] s */
    PG_ERR_CFG_UNCERTAINTY, /* sensor_uncertainty not in [0, 10] m */
    PG_ERR_CFG_OMEGA,       /* omega not in [0, 1e3] 1/s */
    PG_ERR_CFG_DT,          /* dt not in [1e-6, 1] s */
    PG_ERR_CFG_LIMITER,     /* phase_acc_max or phase_jerk_max not in (0, 1e9] */
    PG_ERR_CFG_PHASE_MODE,  /* phase_mode not a PgPhaseMode */
    /* input (pg_step and the single-pair laws) */
    PG_ERR_COUNT,           /* a count is zero where one is needed, or above its capacity */
    PG_ERR_NONFINITE,       /* a measurement is NaN or infinite */
    PG_ERR_RANGE,           /* a measurement is finite but beyond its magnitude limit */
    PG_ERR_STALE,           /* a keypoint is older than max_age */
    PG_ERR_PHASE_STATE,     /* the phase state handed in is not finite or out of range */
    PG_ERR_PATH,            /* a path helper argument is invalid */
    PG_STATUS_COUNT         /* sentinel: number of statuses */
} PgStatus;

/* Fault bits of PgOutput.faults: which field held a bad element (several may be set). */
#define PG_FAULT_COUNT 0x0001u
#define PG_FAULT_ROBOT_POS 0x0002u
#define PG_FAULT_ROBOT_VEL 0x0004u
#define PG_FAULT_WINDOW 0x0008u
#define PG_FAULT_HUMAN_POS 0x0010u
#define PG_FAULT_HUMAN_RADIUS 0x0020u
#define PG_FAULT_HUMAN_AGE 0x0040u
#define PG_FAULT_HUMAN_VEL 0x0080u
#define PG_FAULT_STALE 0x0100u
#define PG_FAULT_PHASE 0x0200u
#define PG_FAULT_CONFIG 0x0400u
#define PG_FAULT_NULL 0x0800u
#define PG_FAULT_ALL 0x0FFFu

/* Returns a static, NUL-terminated name of a status ("PG_OK", ...); "PG_STATUS_UNKNOWN" for
 * values outside [0, PG_STATUS_COUNT). */
/*@ assigns \nothing;
    exits never: \false;
    ensures named: \result != \null;
 */
const char* pg_status_str(PgStatus status);

/* Returns the static name of one fault bit ("PG_FAULT_WINDOW", ...), or "PG_FAULT_NONE" for 0
 * and "PG_FAULT_UNKNOWN" for anything that is not exactly one known bit. */
/*@ assigns \nothing;
    exits never: \false;
    ensures named: \result != \null;
 */
const char* pg_fault_str(uint32_t fault_bit);

#endif /* PHASEGUARD_PG_STATUS_H */
