/*
 * windshear.h -- libwindshear public API (the reference documentation).
 *
 * libwindshear flies an aircraft through a wind field that varies in space
 * and time with the equations of motion of Chang (1985), "Investigation of
 * the Dynamic Response of Aircraft to Microburst (JAWS) Wind Shear",
 * Ch. II: the force equations carry the total derivative of the wind
 * following the aircraft (Eq. 2.2, 2.5-2.6) and the aerodynamic rates are
 * taken relative to the rotating air mass (Eq. 2.15-2.17).
 *
 * CONVENTIONS (everywhere in this header, unless a field says otherwise)
 *   Units    SI: m, s, kg, N, rad.  ws_to_si()/ws_from_si() convert the
 *            English units of the literature.
 *   Earth    F_E: flat, non-rotating, inertial, North-East-Down.  X_E north,
 *            Y_E east, Z_E down; altitude h = -Z_E.  Its origin is the "site"
 *            origin (for gridded winds the origin of the grid's site frame).
 *   Body     F_B: x forward, y right wing, z down.  Euler angles 3-2-1
 *            (psi, theta, phi) rotate F_E into F_B.
 *   Wind     W: velocity of the air mass relative to F_E.  Given in F_E
 *            (W_ZE positive DOWN: a downdraft has W_ZE > 0).  Meteorological
 *            data (east-north-up, w up) are converted once, at the wind-field
 *            boundary.
 *   Air-relative velocity  V = V_E - W (Eq. 2.1); (u, v, w) are its body
 *            components and are the integrated state, as in the dissertation.
 *
 * THREADS  No global mutable state.  A ws_sim is used by one thread at a
 *   time; different sims may run in different threads.  A ws_wind or
 *   ws_grid is immutable after creation and may be shared by any number of
 *   sims in any threads (host callbacks inside a ws_wind must then be
 *   thread-safe themselves).  ws_strerror, ws_version_*, ws_to_si and the
 *   pure math helpers are safe from any thread.
 *
 * ERRORS  Every fallible call returns ws_status: 0 success, < 0 error,
 *   > 0 an event that is not an error.  On error nothing observable has
 *   changed (ws_step is transactional).  A sim keeps a message for its last
 *   error (ws_sim_errmsg); constructors fill an optional ws_error.
 *   The library never prints, exits, aborts or longjmps.
 *
 * Since: 0.1
 */
#ifndef WINDSHEAR_H
#define WINDSHEAR_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(__GNUC__) && __GNUC__ >= 4
#define WS_API __attribute__((visibility("default")))
#else
#define WS_API
#endif

/* ------------------------------------------------------------------------
 * Version.  The Makefile parses WS_VERSION_STRING for the soname.
 * ---------------------------------------------------------------------- */
#define WS_VERSION_MAJOR 0
#define WS_VERSION_MINOR 1
#define WS_VERSION_PATCH 0
#define WS_VERSION_NUMBER \
    (WS_VERSION_MAJOR * 10000 + WS_VERSION_MINOR * 100 + WS_VERSION_PATCH)
#define WS_VERSION_STRING "0.1.0"

WS_API int32_t ws_version_number(void);       /* == WS_VERSION_NUMBER */
WS_API const char *ws_version_string(void);   /* static, never NULL */

/* ------------------------------------------------------------------------
 * Status codes.  One X-macro list feeds the enum and ws_strerror().
 * ---------------------------------------------------------------------- */
#define WS_STATUS_LIST(X)                                                   \
    X(WS_OK, 0, "success")                                                  \
    X(WS_EVENT_GROUND, 1, "aircraft reached the ground")                    \
    X(WS_EVENT_LEFT_FIELD, 2, "aircraft left the wind field")               \
    X(WS_E_INVALID, -1, "invalid argument")                                 \
    X(WS_E_NOMEM, -2, "memory allocation failed")                           \
    X(WS_E_NULL, -3, "required pointer is NULL")                            \
    X(WS_E_UNSUPPORTED, -4, "feature not compiled into this build")         \
    X(WS_E_IO, -5, "file could not be opened, read or written")             \
    X(WS_E_FORMAT, -6, "file contents are malformed")                       \
    X(WS_E_RANGE, -7, "value outside its valid domain")                     \
    X(WS_E_NONFINITE, -8, "non-finite value (NaN or Inf)")                  \
    X(WS_E_SOLVER, -9, "integrator failed")                                 \
    X(WS_E_CALLBACK, -10, "host callback reported failure")                 \
    X(WS_E_NOCONVERGE, -11, "iteration did not converge")                   \
    X(WS_E_OPTION, -12, "unknown option or enumeration value")              \
    X(WS_E_OUTSIDE, -13, "position outside the wind field")                 \
    X(WS_E_BELOW_GROUND, -14, "position below the ground")                  \
    X(WS_E_CHECKSUM, -15, "checksum mismatch")                              \
    X(WS_E_VERSION, -16, "unsupported format or struct version")

enum ws_status_code {
#define WS_STATUS_ENUM_(name, value, text) name = value,
    WS_STATUS_LIST(WS_STATUS_ENUM_)
#undef WS_STATUS_ENUM_
    WS_STATUS_END_ = 2
};
typedef int32_t ws_status;

/* Static English text for a code; "unknown status" for unknown codes. */
WS_API const char *ws_strerror(ws_status code);

/* Detail for constructors and loaders that fail before a handle exists.
 * Pass NULL where the detail is not wanted.  Plain bytes: ctypes mirrors it
 * as (c_int32, c_char * 256). */
#define WS_ERRMSG_CAP 256
typedef struct ws_error {
    ws_status code;
    char message[WS_ERRMSG_CAP]; /* NUL-terminated */
} ws_error;

/* Build features: 1 if compiled in.  Calls into a missing feature return
 * WS_E_UNSUPPORTED; the symbol set is the same in every build. */
enum { WS_FEATURE_CVODE = 1, WS_FEATURE_NETCDF = 2 };
WS_API int32_t ws_has_feature(int32_t feature);

/* ------------------------------------------------------------------------
 * Units.  ws_to_si(value, unit) converts a value in `unit` to SI;
 * ws_from_si the reverse.  Exact definitions: ft = 0.3048 m,
 * kt = 1852/3600 m/s, lbf = 4.4482216152605 N, lb = 0.45359237 kg,
 * slug = lbf s^2/ft, deg = pi/180 rad.  An unknown unit returns NaN.
 * ---------------------------------------------------------------------- */
enum ws_unit {
    WS_UNIT_FT = 1,      /* ft -> m */
    WS_UNIT_FT_S,        /* ft/s -> m/s */
    WS_UNIT_KT,          /* knot -> m/s */
    WS_UNIT_FPM,         /* ft/min -> m/s */
    WS_UNIT_LBF,         /* pound-force -> N */
    WS_UNIT_LB,          /* pound-mass -> kg */
    WS_UNIT_SLUG,        /* slug -> kg */
    WS_UNIT_SLUG_FT2,    /* slug ft^2 -> kg m^2 */
    WS_UNIT_FT2,         /* ft^2 -> m^2 */
    WS_UNIT_SLUG_FT3,    /* slug/ft^3 -> kg/m^3 */
    WS_UNIT_DEG,         /* degree -> rad */
    WS_UNIT_LBF_FT,      /* lbf ft -> N m */
    WS_UNIT_NMI          /* nautical mile -> m */
};
WS_API double ws_to_si(double value, int32_t unit);
WS_API double ws_from_si(double value_si, int32_t unit);

/* ------------------------------------------------------------------------
 * Wind fields.
 *
 * Every wind field reaches the equations through one query: at time t and
 * earth position X_E it returns the earth-axis wind W_E, its 3x3 spatial
 * gradient and its partial time derivative (Eq. 2.6 needs all three).
 * ---------------------------------------------------------------------- */
typedef struct ws_wind_sample {
    double wind_ned_mps[3];   /* W_XE, W_YE, W_ZE; F_E; Z positive down   */
    double grad_ned_ps[9];    /* row-major G[i*3+j] = dW_i/dX_j, F_E, 1/s */
    double dwdt_ned_mps2[3];  /* partial dW/dt at fixed position, m/s^2  */
} ws_wind_sample;

/* Host wind callback.  Must fill *out completely and return 0, or return
 * non-zero for failure (reported as WS_E_CALLBACK).  pos_ned_m is F_E. */
typedef int (*ws_wind_fn)(void *user_data, double t_s,
                          const double pos_ned_m[3], ws_wind_sample *out);

typedef struct ws_wind ws_wind;  /* opaque, immutable after creation */

/* Uniform, steady wind (gradient and dW/dt zero).  wind_ned_mps in F_E. */
WS_API ws_status ws_wind_create_constant(const double wind_ned_mps[3],
                                         ws_wind **out, ws_error *err);
/* Wind from a host callback.  user_data is borrowed. */
WS_API ws_status ws_wind_create_callback(ws_wind_fn fn, void *user_data,
                                         ws_wind **out, ws_error *err);
/* Sum of n fields (superposition; gradients and dW/dt add).  The parts are
 * borrowed and must outlive the sum. */
WS_API ws_status ws_wind_create_sum(const ws_wind *const *parts, int32_t n,
                                    ws_wind **out, ws_error *err);
/* Sample a field.  Returns WS_OK or the field's error (e.g. WS_E_OUTSIDE,
 * WS_E_BELOW_GROUND for a grid); *out is untouched on error. */
WS_API ws_status ws_wind_sample_at(const ws_wind *wind, double t_s,
                                   const double pos_ned_m[3],
                                   ws_wind_sample *out);
/* Short static description of the field kind ("constant", "grid", ...). */
WS_API const char *ws_wind_kind(const ws_wind *wind);
WS_API void ws_wind_free(ws_wind *wind);        /* NULL is a no-op */

/* ==== BEGIN GRID SECTION (gridded winds: ws_grid) ======================
 * A ws_grid holds nt snapshots of u, v, w (and optionally reflectivity) on
 * a regular nx x ny x nz lattice.  Grid data are METEOROLOGICAL: site frame
 * east-north-up, x east, y north, z up, w positive UP, m/s; reflectivity in
 * dBZ.  The site frame shares its origin with F_E: a grid node at site
 * (x, y, z) is at F_E (X_E, Y_E, Z_E) = (y, x, -z), and the wind becomes
 * (W_XE, W_YE, W_ZE) = (v, u, -w) at the wind-field boundary.
 * Array layout everywhere: x fastest, then y, then z:
 *   index = ix + nx * (iy + ny * iz).
 * A grid is immutable once a wind is made from it; the wind borrows it.
 * The file format is specified in doc/file-format.md.
 * ---------------------------------------------------------------------- */
typedef struct ws_grid ws_grid;

enum ws_grid_storage { WS_STORE_F32 = 0, WS_STORE_Q16 = 1 };
enum ws_grid_var { WS_VAR_U = 0, WS_VAR_V = 1, WS_VAR_W = 2, WS_VAR_DBZ = 3 };

typedef struct ws_grid_desc {
    uint32_t struct_size;       /* set by ws_grid_desc_init             */
    int32_t nx, ny, nz, nt;     /* nodes per axis (>= 2 each), snapshots */
    double origin_m[3];         /* site ENU position of node (0, 0, 0)   */
    double spacing_m[3];        /* dx, dy, dz > 0                        */
    int32_t has_reflectivity;   /* 1 if WS_VAR_DBZ is stored             */
    int32_t storage;            /* enum ws_grid_storage (for saving)     */
    char name[64];              /* label, NUL-terminated                 */
} ws_grid_desc;

WS_API void ws_grid_desc_init(ws_grid_desc *d);
/* A zero-filled grid; times_s[nt] strictly increasing (s, any epoch). */
WS_API ws_status ws_grid_create(const ws_grid_desc *d, const double *times_s,
                                ws_grid **out, ws_error *err);
/* Copy one variable of snapshot it in (values: nx*ny*nz floats). */
WS_API ws_status ws_grid_set_var(ws_grid *g, int32_t var, int32_t it,
                                 const float *values);
WS_API ws_status ws_grid_get_var(const ws_grid *g, int32_t var, int32_t it,
                                 float *out_values);
WS_API ws_status ws_grid_get_desc(const ws_grid *g, ws_grid_desc *out);
WS_API ws_status ws_grid_get_time(const ws_grid *g, int32_t it,
                                  double *out_time_s);
/* Load from a file or a memory buffer; one precise error per defect. */
WS_API ws_status ws_grid_load(const char *path, ws_grid **out, ws_error *err);
WS_API ws_status ws_grid_load_buffer(const void *data, size_t size,
                                     ws_grid **out, ws_error *err);
WS_API ws_status ws_grid_save(const ws_grid *g, const char *path,
                              ws_error *err);
WS_API void ws_grid_free(ws_grid *g);           /* NULL is a no-op */

enum ws_interp_kind {
    WS_INTERP_TRILINEAR = 0, /* Eq. 4.1-4.3: C0 winds, gradients constant
                                per cell (exact derivative of the interpolant) */
    WS_INTERP_TRICUBIC = 1   /* C1 winds, continuous gradients           */
};
enum ws_outside_policy {
    WS_OUTSIDE_ERROR = 0,    /* WS_E_OUTSIDE outside the box             */
    WS_OUTSIDE_CLAMP = 1,    /* the nearest point of the box             */
    WS_OUTSIDE_AMBIENT = 2   /* blend to ambient_ned_mps over blend_m    */
};

typedef struct ws_grid_wind_opts {
    uint32_t struct_size;       /* set by ws_grid_wind_opts_init        */
    int32_t interp;             /* enum ws_interp_kind                   */
    int32_t outside;            /* enum ws_outside_policy (horizontal and
                                   above the top; below z = 0 is always
                                   WS_E_BELOW_GROUND)                   */
    int32_t time_clamp;         /* 1: hold the first/last snapshot outside
                                   the time span; 0: WS_E_RANGE          */
    double ambient_ned_mps[3];  /* F_E wind far outside the box          */
    double blend_m;             /* blend distance outside the box (> 0)  */
    double time_offset_s;       /* grid time = t + time_offset_s (T_i of
                                   Eq. 4.4)                              */
} ws_grid_wind_opts;

WS_API void ws_grid_wind_opts_init(ws_grid_wind_opts *o);
/* A wind field over g (borrowed: g must outlive the wind). */
WS_API ws_status ws_wind_create_grid(const ws_grid *g,
                                     const ws_grid_wind_opts *opts,
                                     ws_wind **out, ws_error *err);

/* NetCDF interop (WS_E_UNSUPPORTED without WITH_NETCDF).  Import reads
 * CF-style u, v, w on (time?, z, y, x) with 1-D coordinate variables. */
WS_API ws_status ws_grid_import_netcdf(const char *path, ws_grid **out,
                                       ws_error *err);
WS_API ws_status ws_grid_export_netcdf(const ws_grid *g, const char *path,
                                       ws_error *err);
/* ==== END GRID SECTION ================================================ */

/* ==== BEGIN ANALYTIC SECTION (analytic microbursts, JAWS-like synthesis,
 *      along-path diagnostics) ========================================= */
/* ==== END ANALYTIC SECTION ============================================ */

/* ------------------------------------------------------------------------
 * Atmosphere.  1976 US Standard Atmosphere, troposphere (0..11 km
 * geopotential).  alt_msl_m is geometric altitude above mean sea level.
 * Any out pointer may be NULL.  WS_E_RANGE outside -500..11000 m.
 * ---------------------------------------------------------------------- */
WS_API ws_status ws_atmosphere_isa(double alt_msl_m, double *out_rho_kgpm3,
                                   double *out_temp_K, double *out_press_Pa,
                                   double *out_sound_mps);

/* ------------------------------------------------------------------------
 * Aircraft.  A plain struct the host fills (or a loader fills, later).
 * The library copies it at ws_sim_create.
 *
 * Built-in aerodynamic model (the appendix's stability-derivative form,
 * Eq. 2.11), with qbar = rho V^2 / 2, alpha and beta per Eq. 2.12, rates
 * non-dimensionalised with the RELATIVE rates (Eq. 2.17):
 *   C_L = CL0 + CLa a + CLa2 max(0, a - alpha_star)^2
 *         + (c/2V)(CLadot adot + CLq q_rel) + CLde de + CLit iT
 *   C_D = CD0 + CDa a + CDa2 a^2 + CDde |de|
 *   C_Y = CYb b + (b_w/2V)(CYp p_rel + CYr r_rel + CYbdot bdot)
 *         + CYda da + CYdr dr
 *   C_l = Clb b + (b_w/2V)(Clp p_rel + Clr r_rel + Clbdot bdot)
 *         + Clda da + Cldr dr
 *   C_m = Cm0 + Cma a + (c/2V)(Cmadot adot + Cmq q_rel) + Cmde de + Cmit iT
 *   C_n = Cnb b + (b_w/2V)(Cnp p_rel + Cnr r_rel + Cnbdot bdot)
 *         + Cnda da + Cndr dr
 * D, C(=Y), L act in stability axes (D along -x_S, L along -z_S, C along
 * +y); moments in stability or body axes as `moment_axes` says.  Thrust
 * acts in the body x-z plane at `thrust_incidence_rad` above the x axis,
 * its line at body z = thrust_z_m (positive BELOW the cg, giving a nose-up
 * moment T*thrust_z_m; the dissertation's L_T is -thrust_z_m).
 * ---------------------------------------------------------------------- */
enum ws_axes { WS_AXES_STABILITY = 0, WS_AXES_BODY = 1 };

enum ws_engine_mode {
    /* Chang Eq. 4.10-4.11: the command is a thrust RATE (N/s) delta_T; the
     * thrust rate follows it with lag t_c: d(Fdot)/dt = (dT - Fdot)/t_c,
     * dF/dt = Fdot. */
    WS_ENGINE_RATE = 0,
    /* The command is a thrust LEVEL (N); dF/dt = (cmd - F)/t_c.  The
     * thrust_rate state is then kept equal to zero. */
    WS_ENGINE_LEVEL = 1
};

typedef struct ws_aero_coeffs {
    /* lift (per rad; rates per non-dimensional rate) */
    double CL0, CLa, CLa2, alpha_star_rad, CLadot, CLq, CLde, CLit;
    /* drag */
    double CD0, CDa, CDa2, CDde;
    /* side force */
    double CYb, CYp, CYr, CYbdot, CYda, CYdr;
    /* rolling moment */
    double Clb, Clp, Clr, Clbdot, Clda, Cldr;
    /* pitching moment */
    double Cm0, Cma, Cmadot, Cmq, Cmde, Cmit;
    /* yawing moment */
    double Cnb, Cnp, Cnr, Cnbdot, Cnda, Cndr;
    int32_t moment_axes;      /* enum ws_axes, for C_l and C_n */
    int32_t reserved_;
} ws_aero_coeffs;

typedef struct ws_aircraft {
    char name[32];            /* NUL-terminated label */
    double mass_kg;
    double Ixx_kgm2, Iyy_kgm2, Izz_kgm2;
    double Izx_kgm2;          /* product of inertia I_ZX of Eq. 2.10 */
    double wing_area_m2, span_m, chord_m;
    double thrust_z_m;        /* body z of the thrust line, + below cg */
    double thrust_incidence_rad;
    double thrust_min_N, thrust_max_N;  /* engine limits (all engines) */
    double engine_tau_s;      /* t_c of Eq. 4.10 (> 0) */
    int32_t engine_mode;      /* enum ws_engine_mode */
    int32_t reserved_;
    ws_aero_coeffs aero;
} ws_aircraft;

/* Fill *ac with the generic test transport (a B727-sized airliner in the
 * landing configuration from public data; see doc/theory.md).  It is meant
 * for tests and examples; the calibrated aircraft come with their data
 * files. */
WS_API void ws_aircraft_generic(ws_aircraft *ac);
/* WS_OK if every field is finite and in range, else WS_E_RANGE/WS_E_OPTION
 * with a description in err. */
WS_API ws_status ws_aircraft_check(const ws_aircraft *ac, ws_error *err);

/* ------------------------------------------------------------------------
 * State, controls, air data.
 * ---------------------------------------------------------------------- */
typedef struct ws_state {
    double time_s;
    double vel_air_body_mps[3]; /* u, v, w: V relative to the air, F_B */
    double omega_body_radps[3]; /* p, q, r: inertial body rates, F_B    */
    double euler_rad[3];        /* phi, theta, psi (3-2-1), F_E -> F_B  */
    double pos_ned_m[3];        /* X_E, Y_E, Z_E of the cg, F_E         */
    double thrust_N;            /* F_T, total thrust (Eq. 4.11)         */
    double thrust_rate_Nps;     /* dF_T/dt (Eq. 4.10)                   */
} ws_state;

#define WS_NSTATE 14            /* integrated scalars after time_s */

typedef struct ws_controls {
    double elevator_rad;        /* delta_e, + trailing edge down        */
    double aileron_rad;         /* delta_a, + gives + roll moment (data) */
    double rudder_rad;          /* delta_r                              */
    double stabilizer_rad;      /* i_T, stabilizer incidence            */
    double thrust_cmd;          /* N/s (WS_ENGINE_RATE) or N (LEVEL)    */
} ws_controls;                  /* held constant over one ws_step      */

/* What the library computes for the force model at one evaluation. */
typedef struct ws_air_data {
    double airspeed_mps;        /* V = |(u, v, w)|                      */
    double alpha_rad;           /* Eq. 2.12a  atan2(w, u)               */
    double beta_rad;            /* Eq. 2.12b  asin(v / V)               */
    double alpha_dot_radps;     /* Eq. 2.13, solved with the forces     */
    double beta_dot_radps;
    double omega_rel_body_radps[3]; /* p, q, r relative to the air (2.17) */
    double omega_wind_body_radps[3];/* L_BE * (1/2) curl W              */
    double rho_kgpm3;
    double qbar_Pa;             /* rho V^2 / 2                          */
    double height_m;            /* -Z_E, above the earth-frame origin   */
    double wind_body_mps[3];    /* W_B = L_BE W_E (Eq. 2.3)             */
    double wind_dot_body_mps2[3]; /* total derivative in F_B (Eq. 2.5)  */
    ws_wind_sample wind;        /* the field sample at the cg           */
} ws_air_data;

/* Host force-and-moment model.  `in` is what the library computed; the
 * model fills `out` with the TOTAL aerodynamic + propulsive force and
 * moment about the cg in body axes (gravity excluded), and, if its forces
 * depend on alpha-dot or beta-dot, their partial derivatives with respect
 * to them (zero otherwise): the library then solves alpha-dot and beta-dot
 * exactly with the accelerations (Eq. 2.13-2.14).  Return 0 on success,
 * non-zero for failure (WS_E_CALLBACK; the step is rolled back). */
typedef struct ws_force_in {
    double t_s;
    const ws_state *state;
    const ws_controls *controls;
    const ws_air_data *air;     /* alpha_dot_radps/beta_dot_radps are 0 here */
    const ws_aircraft *aircraft;
} ws_force_in;

typedef struct ws_force_out {
    double force_body_N[3];
    double moment_body_Nm[3];
    double dforce_dalphadot[3];   /* N per rad/s  */
    double dmoment_dalphadot[3];  /* N m per rad/s */
    double dforce_dbetadot[3];
    double dmoment_dbetadot[3];
} ws_force_out;

typedef int (*ws_force_fn)(void *user_data, const ws_force_in *in,
                           ws_force_out *out);

/* The built-in model as a ws_force_fn-compatible call (user_data unused). */
WS_API int ws_force_builtin(void *user_data, const ws_force_in *in,
                            ws_force_out *out);

/* ------------------------------------------------------------------------
 * Simulation configuration.  Initialise with ws_sim_config_init, then
 * change fields.  The five modelling cases of the dissertation (Table 5.3)
 * are presets: ws_sim_config_case(cfg, 'A'..'E').
 * ---------------------------------------------------------------------- */
enum ws_integrator { WS_INTEG_RK4 = 0, WS_INTEG_CVODE = 1 };
enum ws_deriv_mode {
    WS_DERIV_EXACT = 0,   /* Case A: Eq. 2.6 from interpolated gradients,
                             alpha-dot/beta-dot solved exactly (2.13-2.14) */
    WS_DERIV_BACKWARD = 1 /* Case B: Eq. 5.1, backward differences over the
                             last host step for W_B-dot, alpha-dot, beta-dot */
};
enum ws_density_mode { WS_DENSITY_ISA = 0, WS_DENSITY_CONSTANT = 1 };

typedef struct ws_sim_config {
    uint32_t struct_size;       /* set by ws_sim_config_init            */
    int32_t integrator;         /* enum ws_integrator                   */
    double max_substep_s;       /* RK4 substep bound inside one ws_step */
    double cvode_rtol, cvode_atol;
    int32_t deriv_mode;         /* enum ws_deriv_mode                   */
    int32_t wind_rotation;      /* 1: Eq. 2.17; 0: p_rel = p (Case C, E) */
    int32_t lateral_gradients;  /* 1; 0 zeroes dW/dY_lat (Case D)       */
    int32_t gradient_terms;     /* 1; 0: Case E, alpha/beta-dot from the
                                   inertial accelerations (Eq. 5.2-5.3) */
    double lateral_track_rad;   /* Case D: heading of the track; the
                                   horizontal axis normal to it is "lateral" */
    double gradient_scale;      /* multiplies all 12 wind-gradient terms
                                   in the equations (Fig. 5.22 uses 2)  */
    int32_t density_mode;       /* enum ws_density_mode                 */
    int32_t reserved_;
    double field_elevation_m;   /* MSL elevation of the F_E origin      */
    double density_kgpm3;       /* for WS_DENSITY_CONSTANT              */
    double gravity_mps2;        /* 9.80665                              */
} ws_sim_config;

WS_API void ws_sim_config_init(ws_sim_config *cfg);
/* 'A'..'E' (Table 5.3) on top of the current fields; WS_E_OPTION else. */
WS_API ws_status ws_sim_config_case(ws_sim_config *cfg, char model_case);

/* ------------------------------------------------------------------------
 * The simulation handle.
 *   create -> set_state -> (ws_step)* -> free
 * ---------------------------------------------------------------------- */
typedef struct ws_sim ws_sim;

/* cfg and aircraft are copied.  wind is borrowed (NULL = still air) and
 * must outlive the sim.  integrator = WS_INTEG_CVODE in a build without
 * CVODE returns WS_E_UNSUPPORTED. */
WS_API ws_status ws_sim_create(const ws_sim_config *cfg,
                               const ws_aircraft *aircraft,
                               const ws_wind *wind, ws_sim **out,
                               ws_error *err);
WS_API void ws_sim_free(ws_sim *sim);           /* NULL is a no-op */

/* Replace the force model (NULL restores the built-in one). */
WS_API ws_status ws_sim_set_force_model(ws_sim *sim, ws_force_fn fn,
                                        void *user_data);
/* Replace the wind field (borrowed; NULL = still air). */
WS_API ws_status ws_sim_set_wind(ws_sim *sim, const ws_wind *wind);

/* Set the state (validated: finite, V > 0, |theta| < 90 deg); resets the
 * integrator history (CVODE, Case B differences). */
WS_API ws_status ws_sim_set_state(ws_sim *sim, const ws_state *x);
WS_API ws_status ws_sim_get_state(const ws_sim *sim, ws_state *out);

/* Advance one host frame of dt_s > 0 with the controls held.  RK4 takes
 * ceil(dt/max_substep) equal substeps; CVODE integrates to t + dt.
 * Transactional: on any error the state is exactly as before. */
WS_API ws_status ws_step(ws_sim *sim, double dt_s, const ws_controls *u);

/* Air data at the current state (as the force model last saw it, with
 * alpha-dot/beta-dot solved). */
WS_API ws_status ws_sim_air_data(ws_sim *sim, const ws_controls *u,
                                 ws_air_data *out);

/* Pure derivative for hosts with their own integrator: d(state)/dt at
 * (x, u) with this sim's aircraft, wind, force model and options.  The
 * sim's state is not used or changed (Case B uses the history of the last
 * ws_step).  out_xdot->time_s is set to 1.  out_air may be NULL. */
WS_API ws_status ws_derivatives(ws_sim *sim, const ws_state *x,
                                const ws_controls *u, ws_state *out_xdot,
                                ws_air_data *out_air);

/* Message for the last error on this sim ("" if none).  Valid until the
 * next call on the sim. */
WS_API const char *ws_sim_errmsg(const ws_sim *sim);

/* ------------------------------------------------------------------------
 * Wind-shear terms only, for hosts that keep their own equations.
 *   Given the aircraft's kinematic state, returns what must be added to a
 *   constant-wind simulator: W_B (Eq. 2.3), its total derivative in body
 *   axes W_B-dot (Eq. 2.5-2.6, with L_BE-dot W_E = -omega x W_B), the
 *   earth-axis total derivative (Eq. 2.6) and the air-mass rotation
 *   (Eq. 2.15-2.17).  The air-relative force equations then read
 *     udot = X/m - g sin(theta) - Wdot_X - [q(w+W_Z) - r(v+W_Y)]  (2.14)
 *   and the aerodynamic rates are omega - omega_wind_body.
 *   cfg may be NULL (Case A defaults); its rotation, lateral-gradient and
 *   gradient-scale options apply.
 * ---------------------------------------------------------------------- */
typedef struct ws_shear_terms {
    double wind_body_mps[3];        /* W_X, W_Y, W_Z (Eq. 2.3)          */
    double wind_dot_body_mps2[3];   /* Wdot_X, Wdot_Y, Wdot_Z (Eq. 2.5) */
    double wind_dot_ned_mps2[3];    /* Wdot_XE.. (Eq. 2.6)              */
    double omega_wind_ned_radps[3]; /* (1/2) curl W, F_E (Eq. 2.16)     */
    double omega_wind_body_radps[3];/* L_BE omega_W (Eq. 2.17)          */
    double vel_inertial_ned_mps[3]; /* Xdot_E.. (Eq. 2.9)               */
    ws_wind_sample wind;            /* after the cfg options            */
} ws_shear_terms;

WS_API ws_status ws_shear_terms_at(const ws_wind *wind,
                                   const ws_sim_config *cfg, double t_s,
                                   const double pos_ned_m[3],
                                   const double vel_air_body_mps[3],
                                   const double euler_rad[3],
                                   const double omega_body_radps[3],
                                   ws_shear_terms *out);

/* Direction cosine matrix L_BE (Eq. 2.4, corrected), row-major: a vector's
 * body components are L_BE times its earth components. */
WS_API void ws_dcm_body_from_ned(const double euler_rad[3], double out[9]);

/* ==== BEGIN TURBULENCE SECTION (Dryden / von Karman, spatial field) ====
 * Two kinds of turbulence, both delivered as ordinary ws_wind fields, so
 * they reach the equations only through the wind sample: their gradients
 * enter the shear terms of Eq. 2.6 and their rotation (1/2 curl W,
 * Eq. 2.15-2.17) is subtracted from the body rates in the aerodynamics,
 * exactly like the mean field's.  Add one to any field with
 * ws_wind_create_sum().  Derivations: doc/theory-turbulence.md.
 *
 * Both are pure functions of (t, position) built once at creation from a
 * seed (own counter-based generator, no global state), so they are
 * reproducible, thread-shareable and independent of the host frame rate:
 * the same (t, position) gives the same bits whatever the step size.
 *
 * Severity (MIL-F-8785C, 3.7.3.4, low altitude): W20, the wind speed at
 * 20 ft, is 15 / 30 / 45 kt for light / moderate / severe.
 * ---------------------------------------------------------------------- */
enum ws_turb_severity {
    WS_TURB_NONE = 0,
    WS_TURB_LIGHT = 1,       /* W20 = 15 kt */
    WS_TURB_MODERATE = 2,    /* W20 = 30 kt */
    WS_TURB_SEVERE = 3       /* W20 = 45 kt */
};
/* W20 in m/s for a severity (0 for NONE); NaN for an unknown value. */
WS_API double ws_turb_w20_mps(int32_t severity);

/* MIL-F-8785C / MIL-HDBK-1797 low-altitude (h < 1000 ft) intensities and
 * scale lengths, in SI.  With h in ft: sigma_w = 0.1 W20,
 * sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4, L_w = h,
 * L_u = L_v = h / (0.177 + 0.000823 h)^1.2 (these are the 8785C lengths;
 * the 1797 form writes the same spectra with L/2 and 2L).  h is clamped
 * below at 10 ft; h above 1000 ft (304.8 m) is WS_E_RANGE (the medium /
 * high altitude exceedance tables are not implemented).  w20 >= 0. */
typedef struct ws_turb_mil_scales {
    double sigma_mps[3];      /* sigma_u, sigma_v, sigma_w, m/s          */
    double scale_m[3];        /* L_u, L_v, L_w (8785C), m                */
} ws_turb_mil_scales;
WS_API ws_status ws_turb_mil_low_altitude(double height_m, double w20_mps,
                                          ws_turb_mil_scales *out);

/* ---- time-domain (along-track) MIL-F-8785C turbulence -----------------
 * The classic simulator model: gust velocities u_g, v_g, w_g and gust
 * rates p_g, q_g, r_g with the MIL-F-8785C spectra, in PATH axes
 *   x_P along the track (horizontal, heading track_heading_rad from north
 *   toward east), y_P to the right (horizontal), z_P down.
 * The gusts are a frozen random function of the along-track coordinate
 *   xi = x_P . (X_E - track_origin - advect * (t - t0))   (TRACK clock)
 *   xi = airspeed * (t - t0)                              (TIME clock)
 * synthesised on a node grid along xi (spectral synthesis with the model
 * PSD: exact Dryden and EXACT von Karman spectra, no rational
 * approximation) and interpolated (C1 cubic Hermite with the exact node
 * derivatives for u, v, w; linear for p, q, r).  The realisation is
 * periodic in xi with period period_m.
 *
 * MIL-F-8785C conventions for the rates (spatial, Taylor frozen field):
 *   p_g = dw_g/dy (span-averaged), q_g = dw_g/dx, r_g = -dv_g/dx
 *   (q_g, r_g through the 4b/pi and 3b/pi span/tail lags of 8785C).
 * The wind sample is, in F_E, the rotation by the track heading of
 *   W_P = (u_g, v_g, w_g),
 *   grad W_P = | du   dv + 2 r_g   dw - 2 q_g |   (d = dW_P/dxi, exact
 *              | dv   0           -p_g        |    derivative of the
 *              | dw   p_g         -du         |    interpolant)
 *   partial dW/dt = -(grad W) advect (TRACK), 0 (TIME: Taylor).
 * so that (1/2) curl W_P = (p_g, -q_g, -r_g): p_rel = p - p_g,
 * q_rel = q + q_g, r_rel = r + r_g in path axes (the kinematics of a gust
 * gradient across wing and tail), the along-track column of the gradient
 * is exactly dW/dxi (so Eq. 2.6 reproduces the gust rate the aircraft
 * meets when it flies along the track), and div W = 0.
 * ---------------------------------------------------------------------- */
enum ws_turb_form {
    WS_TURB_DRYDEN = 0,      /* MIL-F-8785C Dryden spectra              */
    WS_TURB_VON_KARMAN = 1   /* MIL-F-8785C von Karman spectra (u, v, w);
                                p, q, r as in the Dryden form (8785C)   */
};
enum ws_turb_clock {
    WS_TURB_CLOCK_TRACK = 0, /* xi from the position along the track
                                (frozen field; the encounter frequency
                                follows the aircraft's actual speed)    */
    WS_TURB_CLOCK_TIME = 1   /* xi = airspeed * (t - t0), position ignored
                                (the classic time-series use)           */
};

typedef struct ws_turb_params {
    uint32_t struct_size;       /* set by ws_turb_params_init           */
    int32_t form;               /* enum ws_turb_form                    */
    int32_t clock;              /* enum ws_turb_clock                   */
    int32_t use_custom;         /* 1: sigma_mps/scale_m below are used
                                   instead of height_m and w20_mps      */
    uint64_t seed;              /* realisation; same seed, same field   */
    double height_m;            /* reference height AGL for the MIL
                                   scales (fixed for the whole field)   */
    double w20_mps;             /* wind at 20 ft (ws_turb_w20_mps()),
                                   sigma_w = 0.1 W20; 0 = no turbulence */
    double sigma_mps[3];        /* custom sigma_u, sigma_v, sigma_w >= 0 */
    double scale_m[3];          /* custom L_u, L_v, L_w > 0 (8785C)     */
    double intensity_scale;     /* multiplies every sigma (1); 0 gives
                                   a field that is exactly zero         */
    double span_m;              /* wing span b > 0 (p, q, r filters)    */
    double track_heading_rad;   /* heading of x_P, from north to east   */
    double track_origin_ned_m[3]; /* F_E point where xi = 0 (TRACK)     */
    double advect_ned_mps[3];   /* F_E velocity that carries the frozen
                                   field (TRACK; e.g. the mean wind)    */
    double airspeed_mps;        /* > 0; the xi rate in the TIME clock   */
    double t0_s;                /* time origin                          */
    double period_m;            /* realisation period along xi (65536) */
    double spacing_m;           /* node spacing; 0 = automatic
                                   (min(L_u, L_v, L_w, 3b/pi) / 16)     */
} ws_turb_params;

/* Defaults: Dryden, TRACK clock, seed 1, height 300 m (984 ft, the
 * dissertation's wagon-wheel height), w20 = moderate (30 kt), span 32.9 m
 * (B727), heading 0, origin 0, advect 0, airspeed 70 m/s, period 65536 m,
 * automatic spacing, intensity_scale 1. */
WS_API void ws_turb_params_init(ws_turb_params *p);
/* Build the field.  WS_E_RANGE / WS_E_OPTION / WS_E_NONFINITE /
 * WS_E_VERSION for bad parameters (more than 2^21 nodes is WS_E_RANGE). */
WS_API ws_status ws_wind_create_turb_mil(const ws_turb_params *p,
                                         ws_wind **out, ws_error *err);

/* What a MIL turbulence wind was built with. */
typedef struct ws_turb_info {
    double sigma_mps[3];        /* sigma_u, sigma_v, sigma_w after scaling */
    double scale_m[3];          /* L_u, L_v, L_w                        */
    double sigma_p_radps;       /* rms of p_g (model)                   */
    double sigma_q_radps;       /* rms of q_g, r_g of the realised      */
    double sigma_r_radps;       /*   spectrum (band-limited)            */
    double spacing_m;           /* node spacing                         */
    double period_m;            /* realisation period                   */
    int32_t n_nodes;
    int32_t reserved_;
    /* The node grid resolves wavenumbers 2 pi/period .. pi/spacing only.
     * The u, v, w, p amplitudes are scaled by band_gain (>= 1, typically
     * < 1.05) so that the realised variance is the model's sigma^2; the
     * resolved PSD is then band_gain^2 times the model PSD. */
    double band_gain[4];        /* u, v, w, p                           */
} ws_turb_info;
/* WS_E_INVALID if wind is not a MIL turbulence wind. */
WS_API ws_status ws_turb_get_info(const ws_wind *wind, ws_turb_info *out);

/* The six gusts in PATH axes at (t, pos): out[0..2] = u_g, v_g, w_g (m/s),
 * out[3..5] = p_g, q_g, r_g (rad/s, MIL-F-8785C signs as above).
 * WS_E_INVALID if wind is not a MIL turbulence wind. */
WS_API ws_status ws_turb_gusts_at(const ws_wind *wind, double t_s,
                                  const double pos_ned_m[3],
                                  double out_gusts[6]);

/* ---- spatial turbulence field -----------------------------------------
 * A frozen, isotropic, homogeneous, exactly divergence-free 3-D velocity
 * field with the von Karman energy spectrum
 *   E(k) ~ sigma^2 L (1.339 L k)^4 / (1 + (1.339 L k)^2)^(17/6)
 * (whose 1-D longitudinal and transverse spectra are the MIL-F-8785C von
 * Karman Phi_u, Phi_v), built as a sum of n_modes random Fourier modes
 *   W(x) = sum_n 2 A_n s_n cos(k_n . (x - advect (t - t0)) + psi_n),
 *   s_n . k_n = 0 (so div W = 0 exactly), |k_n| log-spaced over
 *   [2 pi / wavelength_max, 2 pi / wavelength_min], directions uniform on
 *   the sphere, A_n^2 = E(|k_n|) dk_n scaled so that the realised field's
 *   variance per component is sigma^2 (exactly, summed over the three
 *   components, in the infinite-domain mean).
 * There is no k = 0 mode: averaged over space the field adds nothing.
 * The sample is exact: wind, its analytic gradient, and partial dW/dt =
 * -(grad W) advect.  F_E throughout.  Isotropic, so sigma and L are single
 * numbers; note that the gradient rms grows like wavelength_min^(-2/3):
 * state the cut-off with any result.
 * ---------------------------------------------------------------------- */
typedef struct ws_turb_field_params {
    uint32_t struct_size;       /* set by ws_turb_field_params_init     */
    int32_t n_modes;            /* 1 .. 65536 (128)                     */
    uint64_t seed;
    double sigma_mps;           /* rms of each component >= 0 (0: the
                                   field is exactly zero)               */
    double scale_m;             /* L > 0, longitudinal integral scale   */
    double wavelength_min_m;    /* > 0 (10 m: well below the 150 m grid) */
    double wavelength_max_m;    /* > wavelength_min_m (0 = 20 L)        */
    double advect_ned_mps[3];   /* F_E velocity carrying the field (0)  */
    double t0_s;
} ws_turb_field_params;

/* Defaults: 128 modes, seed 1, moderate intensity at 300 m (see preset),
 * wavelengths 10 m .. 20 L, no advection. */
WS_API void ws_turb_field_params_init(ws_turb_field_params *p);
/* Set sigma_mps and scale_m from MIL-F-8785C low altitude at height_m for
 * a severity: sigma = rms of (sigma_u, sigma_v, sigma_w), L = L_u (at
 * 984 ft the low-altitude model is isotropic to 0.5 %: sigma_u/sigma_w =
 * 1.005, L_u = 1000 ft, L_w = 984 ft).  Errors as ws_turb_mil_low_altitude,
 * WS_E_OPTION for an unknown severity; *p unchanged on error. */
WS_API ws_status ws_turb_field_preset(ws_turb_field_params *p,
                                      int32_t severity, double height_m);
WS_API ws_status ws_wind_create_turb_field(const ws_turb_field_params *p,
                                           ws_wind **out, ws_error *err);

typedef struct ws_turb_field_info {
    double sigma_mps, scale_m;
    double k_min_radpm, k_max_radpm;
    int32_t n_modes;
    int32_t reserved_;
    double spectrum_gain;       /* A_n^2 = spectrum_gain E(k_n) dk_n     */
    double grad_rms_ps;         /* sqrt(mean over space of sum_ij
                                   (dW_i/dX_j)^2 / 9) of this realisation */
} ws_turb_field_info;
WS_API ws_status ws_turb_field_get_info(const ws_wind *wind,
                                        ws_turb_field_info *out);
/* ==== END TURBULENCE SECTION ========================================== */

/* ==== BEGIN AIRCRAFT-DATA SECTION (aircraft files, trim, modes) ========
 * ==== END AIRCRAFT-DATA SECTION ======================================= */

/* ==== BEGIN SCENARIO SECTION (control laws, go-around, takeoff,
 *      approach/takeoff scenarios, CAT II window) ====================== */
/* ==== END SCENARIO SECTION ============================================ */

/* ==== BEGIN STUDY SECTION (Chapter V studies, parallel sweeps) ========
 * ==== END STUDY SECTION =============================================== */

#ifdef __cplusplus
}
#endif
#endif /* WINDSHEAR_H */
