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
 * ==== END TURBULENCE SECTION ========================================== */

/* ==== BEGIN AIRCRAFT-DATA SECTION (aircraft files, trim, modes) ========
 * Aircraft files are plain text, one `key = value unit  # comment` a line,
 * every key of ws_aircraft required exactly once, units converted to SI
 * (format: doc/aircraft-format.md; the bundled data and their sources:
 * doc/aircraft.md).  Errors: WS_E_IO (open/read), WS_E_FORMAT (syntax,
 * unknown, duplicate or missing key, bad or missing unit), WS_E_NONFINITE,
 * WS_E_RANGE, WS_E_OPTION (bad engine_mode/moment_axes), WS_E_VERSION
 * (format line); err->message is "origin:line: what".  *out is written
 * only on success.
 * ---------------------------------------------------------------------- */
/* Load a plain-text aircraft file (format in doc/aircraft-format.md). */
WS_API ws_status ws_aircraft_load(const char *path, ws_aircraft *out,
                                  ws_error *err);
/* The same from memory (len bytes, need not be NUL-terminated). */
WS_API ws_status ws_aircraft_parse(const char *text, size_t len,
                                   ws_aircraft *out, ws_error *err);
/* Built-in copies of data/aircraft/<name>.txt, compiled in: "PA" (B727-200
 * landing, flaps 30), "PA-TO" (takeoff and climb-out), "EJ" (JetStar,
 * flaps 50), "STOL" (Twin Otter, flaps 40).  Identical to the files (the
 * embedded text is the file's; a test checks).  Unknown name: WS_E_OPTION.
 * Sign conventions of the bundled data: elevator and stabilizer + trailing
 * edge down (Cm_de < 0); aileron + gives + rolling moment (right wing
 * down); rudder + trailing edge left (Cn_dr < 0). */
WS_API ws_status ws_aircraft_builtin(const char *name, ws_aircraft *out,
                                     ws_error *err);

/* Trim: steady, straight, wings-level flight with zero sideslip relative
 * to the air (crabbed in a crosswind) on a given inertial flight path, in
 * zero or constant wind, solved by Newton's method on the full nonlinear
 * equations (ws_derivatives of a sim made with cfg and a constant wind).
 * Unknowns: alpha, bank about the air-relative velocity, thrust, the trim
 * surface, aileron, rudder; residuals: udot vdot wdot pdot qdot rdot.
 * The air-relative path is found from the inertial one: V_E = s d,
 * |V_E - W| = V, d the unit vector of (gamma, track).  Body rates are zero. */
enum ws_trim_surface { WS_TRIM_STABILIZER = 0, WS_TRIM_ELEVATOR = 1 };

typedef struct ws_trim_spec {
    uint32_t struct_size;      /* set by ws_trim_spec_init              */
    double airspeed_mps;       /* V relative to the air, > 0            */
    double gamma_rad;          /* flight-path angle of the INERTIAL
                                  velocity, + climb (glide slope -3 deg =
                                  -0.05236); |gamma| < 60 deg            */
    double track_rad;          /* heading of the ground track, from north
                                  toward east (= psi in still air)      */
    double pos_ned_m[3];       /* F_E position of the cg (density via the
                                  sim config; ISA uses -Z_E)            */
    double wind_ned_mps[3];    /* constant wind during trim, F_E, + down */
    int32_t trim_surface;      /* enum ws_trim_surface: the one solved;
                                  the other is held at fixed_surface_rad */
    double fixed_surface_rad;  /* default 0                             */
    int32_t max_iter;          /* Newton iterations (default 50)        */
    double tol;                /* on residual_norm (default 1e-10)      */
} ws_trim_spec;

/* Defaults: 70 m/s, gamma -3 deg, track 0, origin, still air,
 * WS_TRIM_STABILIZER, fixed surface 0, max_iter 50, tol 1e-10. */
WS_API void ws_trim_spec_init(ws_trim_spec *s);

typedef struct ws_trim_result {
    ws_state state;            /* trimmed state at t = 0 (thrust_rate 0) */
    ws_controls controls;      /* trimmed controls; thrust_cmd consistent
                                  with engine_mode: 0 N/s for RATE, the
                                  thrust (N) for LEVEL                  */
    double alpha_rad, theta_rad, thrust_N;
    double residual[6];        /* udot vdot wdot (m/s^2), pdot qdot rdot
                                  (rad/s^2) at the solution             */
    double residual_norm;      /* sqrt(sum residual^2) (mixed units, as
                                  the Newton solver sees them)          */
    int32_t iterations;        /* Newton iterations used                */
    int32_t reserved_;
    /* appended fields */
    double path_residual_mps;  /* |Xdot_E - V_E,spec| from ws_derivatives:
                                  the kinematics reproduce the path      */
    double bank_rad;           /* phi of the solution (0 for a symmetric
                                  aircraft)                             */
    double psi_rad;            /* heading (crab angle = psi - track)     */
    double air_gamma_rad;      /* air-relative flight-path angle         */
    double rho_kgpm3;          /* density at the trim point             */
    double CL, CD;             /* stability-axis lift and drag
                                  coefficients at the solution           */
    double wind_ned_mps[3];    /* the spec's constant wind (F_E), used by
                                  ws_linear_modes                        */
} ws_trim_result;

/* WS_OK with *out filled; WS_E_NOCONVERGE if the residual stays above
 * tol after max_iter iterations (err says how far); WS_E_INVALID/RANGE
 * for a bad spec (e.g. a wind stronger than V along the path).  *out is
 * written only on success. */
WS_API ws_status ws_trim(const ws_aircraft *ac, const ws_sim_config *cfg,
                         const ws_trim_spec *spec, ws_trim_result *out,
                         ws_error *err);

/* Linearized modes from a numerical (central-difference) Jacobian of
 * ws_derivatives about a trim, controls fixed and thrust held (the engine
 * states are left out).  States: u w q theta (longitudinal) and v p r phi
 * (lateral), the two 4x4 blocks of the 8x8 Jacobian (coupling between
 * them is zero for a symmetric trim).  Eigenvalues by Hessenberg QR.
 * One ws_mode per real root and per complex pair (im > 0 reported),
 * longitudinal first.  Names: "short period", "phugoid" (complex pairs,
 * larger |lambda| is the short period; "short period 1/2" or
 * "phugoid 1/2" when a pair splits into real roots), "dutch roll",
 * "roll", "spiral" (lateral: the complex pair and the faster and slower
 * real roots; "lateral pair" if roll and spiral couple).
 * period_s = 2 pi/im (0 for a real root); t_half_s = ln 2 / (-re):
 * time to half amplitude, NEGATIVE for an unstable mode (|t| is the time
 * to double), INFINITY if re = 0; damping_ratio = -re/|lambda|.
 * cap is the capacity of modes[]; *n_out the number written (at most 8).
 * WS_E_RANGE if cap is too small for all of them. */
typedef struct ws_mode {
    char name[24];
    double re, im;             /* eigenvalue, 1/s                       */
    double period_s, t_half_s, damping_ratio;
} ws_mode;

WS_API ws_status ws_linear_modes(const ws_aircraft *ac,
                                 const ws_sim_config *cfg,
                                 const ws_trim_result *trim, ws_mode *modes,
                                 int32_t cap, int32_t *n_out, ws_error *err);
/* ==== END AIRCRAFT-DATA SECTION ======================================= */

/* ==== BEGIN SCENARIO SECTION (control laws, go-around, takeoff,
 *      approach/takeoff scenarios, CAT II window) ====================== */
/* ==== END SCENARIO SECTION ============================================ */

/* ==== BEGIN STUDY SECTION (Chapter V studies, parallel sweeps) ========
 * ==== END STUDY SECTION =============================================== */

#ifdef __cplusplus
}
#endif
#endif /* WINDSHEAR_H */
