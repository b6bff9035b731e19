/* Curated declarations for cffi (bindings/phaseguard/_build.py). Capacities, enum values and
 * struct layouts are read from the real headers at build time ("..."), never retyped: a field or
 * function that drifts from kernel/include/phaseguard/ breaks the build. */

#define PG_MAX_ROBOT_POINTS ...
#define PG_MAX_WINDOW ...
#define PG_MAX_SAMPLES ...
#define PG_MAX_KEYPOINTS ...
#define PG_MAX_WAYPOINTS ...
static const double PG_LIMIT_POSITION;
static const double PG_LIMIT_SPEED;
static const double PG_LIMIT_RADIUS;
static const double PG_LIMIT_MARGIN;
static const double PG_LIMIT_AGE;
static const double PG_LIMIT_PHASE_RATE;
static const double PG_MIN_DISTANCE;
static const double PG_ORB_RATIO_MAX;
static const double PG_ALPHA_MIN;
#define PG_ORB_FIXED_POINT_STEPS ...
#define PG_FAULT_ALL ...
#define PG_VERSION_MAJOR ...
#define PG_VERSION_MINOR ...
#define PG_VERSION_PATCH ...

typedef enum { PG_OK, PG_STATUS_COUNT, ... } PgStatus;
typedef enum { PG_ORB_NOMINAL, PG_ORB_SHAPED, PG_ORB_SOURCE_COUNT, ... } PgOrbSource;
typedef enum { PG_FUSION_MEAN, PG_FUSION_MAX, PG_FUSION_COUNT, ... } PgFusion;
typedef enum { PG_LAW_FUSED, PG_LAW_SSM, PG_LAW_RSZ, PG_LAW_NONE, PG_LAW_COUNT, ... } PgLaw;
typedef enum { PG_PHASE_CLAMP, PG_PHASE_WRAP, PG_PHASE_MODE_COUNT, ... } PgPhaseMode;

typedef struct {
    double kappa_in;
    double kappa_out;
    PgOrbSource orb_source;
    uint32_t window_n;
    double window_delta;
    double alpha[...];
    double r_in_h;
    double r_out_h;
    double beta_io;
    double beta_pw;
    PgFusion fusion;
    PgLaw law;
    uint8_t ssm_floor;
    double ssm_human_speed;
    double ssm_reaction_time;
    double ssm_deceleration;
    double ssm_intrusion;
    double ssm_robot_uncertainty;
    double rsz_radius;
    double rsz_speed_factor;
    double sensor_uncertainty;
    double max_age;
    double omega;
    double dt;
    double phase_acc_max;
    double phase_jerk_max;
    PgPhaseMode phase_mode;
    ...;
} PgConfig;

typedef struct {
    double phi;
    double omega;
    double omega_rate;
    ...;
} PgPhase;

typedef struct {
    uint32_t n_robot;
    uint32_t n_window_points;
    uint32_t n_human;
    double robot_pos[...][3];
    double robot_vel[...][3];
    double window[...][65][3]; /* 65 = PG_MAX_SAMPLES: cffi cannot read an inner dimension; a
                                  mismatch with the header fails the build */
    double human_pos[...][3];
    double human_radius[...];
    double human_age[...];
    double human_vel[...][3];
    uint8_t human_has_vel[...];
    PgPhase phase;
    ...;
} PgInput;

typedef struct {
    int32_t robot;
    int32_t human;
    ...;
} PgPair;

typedef struct {
    PgStatus status;
    uint32_t faults;
    uint32_t bad_field;
    int32_t bad_index;
    double gamma_io;
    double gamma_pw;
    double gamma_ssm;
    double gamma_rsz;
    double gamma_fused;
    double gamma;
    double orb_ratio;
    double psi;
    double min_distance;
    double omega_target;
    double omega_star;
    PgPhase phase;
    PgPair pair_io;
    PgPair pair_pw;
    PgPair pair_ssm;
    PgPair pair_rsz;
    ...;
} PgOutput;

typedef struct {
    uint32_t n;
    uint8_t cyclic;
    double knot[...];
    double point[...][3];
    ...;
} PgPath;

const char* pg_status_str(PgStatus status);
const char* pg_fault_str(uint32_t fault_bit);
const char* pg_version(void);
const char* pg_build_info(void);

void pg_config_default(PgConfig* cfg);
PgStatus pg_config_validate(const PgConfig* cfg);

double pg_orb_ratio(const double x[3], const double v[3], const double xh[3], double margin);
double pg_orb_blend(double u, double kappa_in, double kappa_out);
double pg_orb_shaped(double u, double kappa_in, double kappa_out);
PgStatus pg_orb_pair(const double x[3], const double v[3], const double xh[3], double margin,
                     double kappa_in, double kappa_out, PgOrbSource source, double* gamma);
double pg_window_psi(const double samples[][3], uint32_t n_samples, const double xh[3],
                     double margin, const double alpha[]);
double pg_window_blend(double psi, double psi_in, double psi_out);
PgStatus pg_window_pair(const double samples[][3], uint32_t n_samples, const double xh[3],
                        double margin, const double alpha[], double r_in, double r_out,
                        double* gamma);
PgStatus pg_fuse(double gamma_io, double gamma_pw, double beta_io, double beta_pw,
                 PgFusion fusion, double* gamma);
double pg_ssm_speed_limit(const PgConfig* cfg, double distance, double human_speed);
PgStatus pg_ssm_pair(const PgConfig* cfg, const double x[3], const double v[3],
                     const double xh[3], double margin, double human_speed, double* gamma);
PgStatus pg_rsz_pair(const double x[3], const double xh[3], double margin, double radius,
                     double speed_factor, double* gamma);

PgPhase pg_phase_make(double phi, double omega);
PgStatus pg_phase_check(const PgConfig* cfg, const PgPhase* state);
PgStatus pg_phase_advance(const PgConfig* cfg, const PgPhase* state, double omega_target,
                          PgPhase* next);

PgStatus pg_path_validate(const PgPath* path);
PgStatus pg_path_eval(const PgPath* path, double phi, double pos[3], double dpos[3]);
PgStatus pg_path_window(const PgPath* path, double phi, double window_delta, uint32_t n,
                        double samples[][3]);
PgStatus pg_path_fill_point(const PgPath* path, const PgConfig* cfg, uint32_t robot, PgInput* in);

void pg_input_clear(PgInput* in);
PgStatus pg_step(const PgConfig* cfg, const PgInput* in, PgOutput* out);
