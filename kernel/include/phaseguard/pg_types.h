/* phaseguard: configuration, input, output and phase-state structs.
 *
 * All storage is owned by the caller; capacities are fixed at compile time (pg_defaults.h) and
 * each array comes with a runtime count that pg_step() checks before any loop.
 * Flags are uint8_t holding 0 or 1 (checked), not bool, so that any byte pattern a fuzzer or a
 * foreign caller writes is a defined value that the check can reject. */
#ifndef PHASEGUARD_PG_TYPES_H
#define PHASEGUARD_PG_TYPES_H

#include <stdint.h>

#include "pg_defaults.h"
#include "pg_status.h"

/* Which velocity sizes the Impulse Orb (DESIGN.md, decision 2). */
typedef enum {
    PG_ORB_NOMINAL = 0, /* unmodulated intended velocity x_d'(phi) Omega: halts at a stand-off */
    PG_ORB_SHAPED = 1,  /* modulated velocity (1 - gamma) x_d'(phi) Omega, solved as a fixed point */
    PG_ORB_SOURCE_COUNT
} PgOrbSource;

/* How gamma_io and gamma_pw are fused (DESIGN.md, decision 3). */
typedef enum {
    PG_FUSION_MEAN = 0, /* the paper's Eq. (14): weighted mean */
    PG_FUSION_MAX = 1,  /* conservative: maximum over the laws with non-zero weight */
    PG_FUSION_COUNT
} PgFusion;

/* Which law drives the phase. Every law is always evaluated and reported; this picks gamma. */
typedef enum {
    PG_LAW_FUSED = 0, /* Impulse Orb and Prognosis Window fused (then the optional SSM floor) */
    PG_LAW_SSM = 1,   /* ISO/TS 15066 speed and separation monitoring alone */
    PG_LAW_RSZ = 2,   /* the paper's baseline: Reduced Speed Zone */
    PG_LAW_NONE = 3,  /* no modulation (gamma = 0 unless an input is bad): reference runs only */
    PG_LAW_COUNT
} PgLaw;

/* What happens at the end of the phase interval [0, 1]. */
typedef enum {
    PG_PHASE_CLAMP = 0, /* phi stops at 1 */
    PG_PHASE_WRAP = 1,  /* cyclic task: phi wraps to [0, 1) */
    PG_PHASE_MODE_COUNT
} PgPhaseMode;

/* Parameters of all laws. Fill with pg_config_default(), change fields, check with
 * pg_config_validate(): pg_step() rejects a configuration that does not validate. */
typedef struct {
    /* Impulse Orb, Eq. (5)-(7) */
    double kappa_in;              /* [s] inner-sphere radius per unit intended speed, in
                                   * [PG_KAPPA_MIN, 1e3] */
    double kappa_out;             /* [s] outer-sphere radius per unit intended speed, in
                                   * [kappa_in, 1e3] */
    PgOrbSource orb_source;       /* which velocity sizes the orb */
    /* Prognosis Window, Eq. (8)-(13) */
    uint32_t window_n;            /* [-] number of window intervals n (n + 1 samples) */
    double window_delta;          /* [phase] window length Delta; delta = Delta / n */
    double alpha[PG_MAX_SAMPLES]; /* [-] proximity weights alpha_0 .. alpha_n (window_n + 1) */
    double r_in_h;                /* [m] inner sphere around a keypoint */
    double r_out_h;               /* [m] outer sphere around a keypoint */
    /* fusion, Eq. (14) */
    double beta_io;               /* [-] priority of the Impulse Orb */
    double beta_pw;               /* [-] priority of the Prognosis Window */
    PgFusion fusion;              /* mean (paper) or max */
    PgLaw law;                    /* which law drives the phase */
    uint8_t ssm_floor;            /* [0|1] with PG_LAW_FUSED: gamma = max(gamma_fused, gamma_ssm) */
    /* ISO/TS 15066 speed and separation monitoring */
    double ssm_human_speed;       /* [m/s] v_h, lower bound on the human approach speed */
    double ssm_reaction_time;     /* [s] T_r, sensing and control reaction time */
    double ssm_deceleration;      /* [m/s^2] a, guaranteed braking deceleration (T_s = v / a) */
    double ssm_intrusion;         /* [m] C, intrusion distance */
    double ssm_robot_uncertainty; /* [m] Z_r, robot position uncertainty */
    /* Reduced Speed Zone baseline */
    double rsz_radius;            /* [m] zone radius around each robot point */
    double rsz_speed_factor;      /* [-] fraction of the speed kept inside the zone */
    /* keypoints */
    double sensor_uncertainty;    /* [m] Z_d, subtracted from every distance of every law */
    double max_age;               /* [s] a keypoint older than this is stale: gamma = 1 */
    /* phase progress, Eq. (1)-(2), and the phase-rate limiter */
    double omega;                 /* [1/s] nominal phase rate Omega */
    double dt;                    /* [s] control period */
    double phase_acc_max;         /* [1/s^2] bound on |dOmega_star/dt| */
    double phase_jerk_max;        /* [1/s^3] bound on |d^2 Omega_star/dt^2| */
    PgPhaseMode phase_mode;       /* clamp at 1 or wrap */
} PgConfig;

/* Phase state carried from one tick to the next (out->phase becomes the next in->phase). */
typedef struct {
    double phi;        /* [phase] current phase in [0, 1] */
    double omega;      /* [1/s] current modulated phase rate Omega_star, in [0, omega] */
    double omega_rate; /* [1/s^2] current dOmega_star/dt */
} PgPhase;

/* One tick's measurements and robot intent. */
typedef struct {
    uint32_t n_robot;         /* [-] robot control points used, 1 .. PG_MAX_ROBOT_POINTS */
    uint32_t n_window_points; /* [-] the first n_window_points robot points carry window samples */
    uint32_t n_human;         /* [-] human keypoints used, 0 .. PG_MAX_KEYPOINTS */
    double robot_pos[PG_MAX_ROBOT_POINTS][3]; /* [m] control point positions x */
    double robot_vel[PG_MAX_ROBOT_POINTS][3]; /* [m/s] intended velocities x_d'(phi) Omega */
    double window[PG_MAX_ROBOT_POINTS][PG_MAX_SAMPLES][3]; /* [m] x_d(phi + i delta), i = 0..n */
    double human_pos[PG_MAX_KEYPOINTS][3];    /* [m] keypoint positions x_h */
    double human_radius[PG_MAX_KEYPOINTS];    /* [m] body-part radius around each keypoint */
    double human_age[PG_MAX_KEYPOINTS];       /* [s] time since each keypoint was measured */
    double human_vel[PG_MAX_KEYPOINTS][3];    /* [m/s] keypoint velocity, if human_has_vel */
    uint8_t human_has_vel[PG_MAX_KEYPOINTS];  /* [0|1] human_vel holds a measurement */
    PgPhase phase;                            /* phase state before this tick */
} PgInput;

/* The (robot point, keypoint) pair that decided a law; -1 where none did. */
typedef struct {
    int32_t robot;
    int32_t human;
} PgPair;

/* One tick's result. gamma is what the robot must do; the rest explains it. */
typedef struct {
    PgStatus status;      /* PG_OK, or the first fault found */
    uint32_t faults;      /* PG_FAULT_* bits of every faulty field */
    uint32_t bad_field;   /* the PG_FAULT_* bit of the first fault, 0 if none */
    int32_t bad_index;    /* index of the first bad element in that field, -1 if none */
    double gamma_io;      /* [-] Impulse Orb braking, max over pairs */
    double gamma_pw;      /* [-] Prognosis Window braking, max over pairs */
    double gamma_ssm;     /* [-] speed-and-separation braking, max over pairs */
    double gamma_rsz;     /* [-] Reduced Speed Zone braking */
    double gamma_fused;   /* [-] fusion of gamma_io and gamma_pw */
    double gamma;         /* [-] braking applied: 1 on any fault */
    double orb_ratio;     /* [1/s] largest x_d'^T p / (|p| d) over pairs (before shaping) */
    double psi;           /* [1/m] largest weighted proximity psi over pairs */
    double min_distance;  /* [m] smallest robot-point-to-keypoint surface distance, 1e9 if none */
    double omega_target;  /* [1/s] (1 - gamma) Omega, before the limiter */
    double omega_star;    /* [1/s] limited phase rate Omega_star, in [0, Omega] */
    PgPhase phase;        /* phase state after this tick */
    PgPair pair_io;       /* pair that decided gamma_io */
    PgPair pair_pw;       /* pair that decided gamma_pw */
    PgPair pair_ssm;      /* pair that decided gamma_ssm */
    PgPair pair_rsz;      /* pair that decided gamma_rsz */
} PgOutput;

#endif /* PHASEGUARD_PG_TYPES_H */
