/* phaseguard: capacities, input limits and default parameters.
 *
 * Every compile-time capacity and every default value lives here, once. Ranges of the
 * configuration are stated only in pg_config_validate() (pg_config.c); the magnitude limits
 * below are the ones the input check applies to measurements. SI units throughout. */
#ifndef PHASEGUARD_PG_DEFAULTS_H
#define PHASEGUARD_PG_DEFAULTS_H

/* ---- capacities --------------------------------------------------------------------------- */
#define PG_MAX_ROBOT_POINTS 16u   /* robot control points per tick */
#define PG_MAX_WINDOW 64u         /* Prognosis Window intervals n (n + 1 samples) */
#define PG_MAX_SAMPLES (PG_MAX_WINDOW + 1u)
#define PG_MAX_KEYPOINTS 128u     /* human keypoints per tick (all persons together) */
#define PG_MAX_WAYPOINTS 256u     /* waypoints of the piecewise-linear path helper */

/* ---- magnitude limits of measurements (larger is a range fault) ---------------------------- */
#define PG_LIMIT_POSITION 100.0   /* [m] any coordinate of a position */
#define PG_LIMIT_SPEED 100.0      /* [m/s] any component of a velocity */
#define PG_LIMIT_RADIUS 10.0      /* [m] keypoint radius */
#define PG_LIMIT_AGE 1.0e6        /* [s] keypoint age (beyond max_age it is stale) */
#define PG_LIMIT_MARGIN 30.0      /* [m] keypoint radius plus sensor uncertainty */
#define PG_LIMIT_PHASE_RATE 1.0e3 /* [1/s] phase rate and [1/s^2] its derivative in the state */

/* ---- numerical guards ---------------------------------------------------------------------- */
#define PG_MIN_DISTANCE 1.0e-6    /* [m] distances below this count as contact */
#define PG_ORB_RATIO_MAX 1.0e9    /* [1/s] orb ratio assigned to a contact */
#define PG_KAPPA_MIN 1.0e-3       /* [s] smallest kappa: 0.5 / PG_KAPPA_MIN = 500 is below
                                   * PG_ORB_RATIO_MAX, so a contact is inside the inner sphere */
#define PG_ALPHA_MIN 1.0e-6       /* the largest window weight is at least this: the window is
                                   * invariant to scaling the weights, and the scan's skip tests
                                   * need a weight sum far from underflow (>= 1e-90) */
#define PG_ORB_FIXED_POINT_STEPS 64u /* bisection steps of the shaped orb (2^-64 < 1 ulp of 1) */

/* ---- defaults: the paper's Exp. I (orb) and Exp. II-A (window), fused as Exp. III-C ---------- */
#define PG_DEFAULT_KAPPA_IN 0.5          /* [s] r_in,r = 0.15 m at 0.3 m/s (Sec. III-A) */
#define PG_DEFAULT_KAPPA_OUT 1.5         /* [s] r_out,r = 0.45 m at 0.3 m/s */
#define PG_DEFAULT_WINDOW_N 3u           /* Table IV */
#define PG_DEFAULT_WINDOW_DELTA 0.045    /* [phase] Table IV, II-A */
#define PG_DEFAULT_ALPHA_0 4.0           /* Table IV, II-A: alpha = (4, 3, 2, 1) */
#define PG_DEFAULT_ALPHA_1 3.0
#define PG_DEFAULT_ALPHA_2 2.0
#define PG_DEFAULT_ALPHA_3 1.0
#define PG_DEFAULT_R_IN_H 0.05           /* [m] Table IV */
#define PG_DEFAULT_R_OUT_H 0.15          /* [m] Table IV */
#define PG_DEFAULT_BETA_IO 0.5           /* Table V, III-C */
#define PG_DEFAULT_BETA_PW 0.5
#define PG_DEFAULT_RSZ_RADIUS 0.3        /* [m] Sec. III-A Reduced Speed Zone */
#define PG_DEFAULT_RSZ_SPEED_FACTOR (1.0 / 3.0) /* speed kept inside the zone */
#define PG_DEFAULT_SSM_HUMAN_SPEED 1.6   /* [m/s] ISO 13855 body approach speed */
#define PG_DEFAULT_SSM_REACTION_TIME 0.1 /* [s] T_r: sensing + controller reaction */
#define PG_DEFAULT_SSM_DECELERATION 2.0  /* [m/s^2] guaranteed Cartesian braking deceleration */
#define PG_DEFAULT_SSM_INTRUSION 0.0     /* [m] C (ISO 13855 intrusion distance) */
#define PG_DEFAULT_SSM_ROBOT_UNCERTAINTY 0.0 /* [m] Z_r */
#define PG_DEFAULT_SENSOR_UNCERTAINTY 0.0    /* [m] Z_d, also shrinks orb and window distances */
#define PG_DEFAULT_MAX_AGE 0.1           /* [s] keypoints older than this are stale */
#define PG_DEFAULT_OMEGA 0.1             /* [1/s] nominal phase rate (Sec. III-B) */
#define PG_DEFAULT_DT 0.001              /* [s] 1 kHz control period */
#define PG_DEFAULT_PHASE_ACC_MAX 2.0     /* [1/s^2] bound on dOmega_star/dt */
#define PG_DEFAULT_PHASE_JERK_MAX 200.0  /* [1/s^3] bound on d^2 Omega_star/dt^2 */

#endif /* PHASEGUARD_PG_DEFAULTS_H */
