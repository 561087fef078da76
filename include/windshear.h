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
 *   time; different sims may run in different threads.  A ws_wind is
 *   immutable after creation, and a ws_grid must not be changed
 *   (ws_grid_set_var) once a wind uses it; both may then be shared by any
 *   number of sims in any threads (host callbacks inside a ws_wind must then be
 *   thread-safe themselves).  ws_strerror, ws_version_*, ws_to_si and the
 *   pure math helpers are safe from any thread.
 *
 * ERRORS  Every fallible call returns ws_status: 0 success, < 0 error,
 *   > 0 an event that is not an error.  On error nothing observable has
 *   changed and value outputs (states, samples, structs) are untouched.
 *   ws_step is transactional; with CVODE the integrator restarts from the
 *   unchanged state, so later steps may differ from an uninterrupted run
 *   by the CVODE tolerance.  A constructor's handle output (ws_xxx **out)
 *   is set to NULL on every failure, so ws_xxx_free(*out) is always safe.
 *   A sim keeps a message for its last error (ws_sim_errmsg); constructors
 *   fill an optional ws_error.
 *   The library never prints, exits, aborts or longjmps.
 *
 * READING MAP  A host that replaces its equations needs only what lies
 *   outside the "==== BEGIN ... SECTION" / "==== END" banners (about 550
 *   lines with comments): version, status codes, units, wind fields
 *   (constant, callback, sum), atmosphere, aircraft, state, controls and
 *   air data, configuration, the simulation handle (ws_step,
 *   ws_derivatives) and ws_shear_terms_at.  The sections are optional and
 *   self-contained: GRID (gridded winds), ANALYTIC (microbursts, the
 *   JAWS-like set, path diagnostics), TURBULENCE, AIRCRAFT-DATA (files,
 *   trim, modes), SCENARIO (control laws, approach, go-around, takeoff)
 *   and STUDY (parallel sweeps).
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
 * Version.  The Makefile parses WS_VERSION_STRING for the soname.  Before
 * 1.0 a minor version may change the ABI (structs grow; struct_size
 * checks refuse an old layout, and arrays such as ws_sweep_run's out[]
 * must be sized with this header), so the soname is libwindshear.so.0.MINOR.
 * 0.2: ws_scenario_results.roll_max_offset_m; ws_wind_create_time_shift,
 * ws_approach_table41.
 * 0.2.1 (same ABI; one new call, ws_turb_mil_scales_at, MIL-F-8785C
 * turbulence at every altitude): constructors set *out to NULL on every failure;
 * stricter checks (Vicroy c1/c2, microburst, turbulence and field bounds,
 * MIL band gain); a numerically failed go-around leaves the severity
 * NONE; F_1km over exact +-500 m windows; MIL advection along the track
 * only; CVODE reports a failed right-hand side; a NaN reaching the
 * alpha-dot/beta-dot solve is WS_E_NONFINITE (was WS_E_RANGE, "singular").
 * New calls: ws_aircraft_format, ws_aircraft_save (the aircraft file writer),
 * ws_wind_sample_mean_at (a field without its turbulence).  The approach
 * scenario trims on the mean wind (it trimmed on the gust at its start);
 * the built-in model fades to drag below 5 m/s forward airspeed.
 * 0.2.2 (same ABI): wind_rotation = WS_ROTATION_SPANWISE (Etkin's body-axis
 * gust rates) besides Eq. 2.17's half curl; takeoff liftoff is geometric
 * (wheels clear by a margin; a strut rebound is no liftoff); the rate-mode
 * thrust rate no longer winds up on a limit; ws_step refuses t + dt == t;
 * non-finite wind samples and overflowing path points are errors; the
 * autopilot struct is checked on every update; readers need no ftell
 * (pipes, > 2 GiB); writers never touch an existing <path>.tmp; truncated
 * classic NetCDF files are refused.
 * 0.2.3 (same ABI): ws_aircraft_check also refuses an infinite 1/m or
 * inverse inertia and names a non-finite coefficient; ws_scenario_create
 * refuses more than WS_SCENARIO_MAX_STEPS frames per flight (new macro);
 * the built-in model is inlined into the equations (about 15 % faster RK4
 * step, results unchanged bit for bit).
 * 0.2.4 (same ABI): input that used to slip through is refused:
 * ws_grid_create no longer wraps its node count (a SIGFPE); ws_turb_gusts_at
 * and a MIL turbulence sample whose track coordinate overflows are
 * WS_E_NONFINITE (were WS_OK with NaN); ws_shear_terms_at checks its sample
 * and terms (WS_E_NONFINITE); ws_autopilot_update refuses a negative
 * thrust_min_N; a takeoff spec needs initial_speed_mps >= 0.01 m/s; a
 * path heading of 1e15 rad no longer hangs ws_scenario_create; writers
 * refuse a device, FIFO or socket at the target path (WS_E_IO: they used
 * to replace it); NetCDF import checks a classic header before NetCDF-C
 * parses it (a hostile count crashed nc_open), and a NetCDF export that
 * fails on a full disk no longer crashes.
 * 0.2.5 (same ABI): ws_scenario_create names the spec field, its value and
 * its range in every range refusal ("spec.airspeed_mps = -5 m/s must be
 * > 0"; it said "takeoff parameters out of range" for any of eleven
 * fields); the accepted ranges are unchanged.  New feature queries
 * WS_FEATURE_AVX2_GRID and _TURB (is that AVX2+FMA kernel in use on this
 * machine); -DWS_NO_SIMD now also keeps the turbulence field portable.
 * ---------------------------------------------------------------------- */
#define WS_VERSION_MAJOR 0
#define WS_VERSION_MINOR 2
#define WS_VERSION_PATCH 5
#define WS_VERSION_NUMBER \
    (WS_VERSION_MAJOR * 10000 + WS_VERSION_MINOR * 100 + WS_VERSION_PATCH)
#define WS_VERSION_STRING "0.2.5"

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
 * WS_E_UNSUPPORTED; the symbol set is the same in every build.
 * WS_FEATURE_AVX2_GRID, _TURB: 1 if the AVX2+FMA kernel of grid
 * interpolation, or of the spatial turbulence field, is compiled in AND
 * this CPU runs it (each wind picks its kernel when created).  They
 * differ from the baseline code by rounding only, so flights on machines
 * that differ here agree to rounding, not bit for bit.  Compiled in on
 * x86-64 GCC/clang builds unless -DWS_NO_AVX2 or -DWS_NO_SIMD; the field's
 * also not under -ffast-math. */
enum {
    WS_FEATURE_CVODE = 1,
    WS_FEATURE_NETCDF = 2,
    WS_FEATURE_AVX2_GRID = 3,
    WS_FEATURE_AVX2_TURB = 4
};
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
/* The field `base` on a shifted clock: sampled at t it returns base at
 * t + dt_s (wind, gradient and dW/dt; the field's own errors unchanged).
 * For fields on a clock of their own, e.g. ws_jaws_wind_create_analytic
 * (seconds after midnight) flown from sim t = 0.  base is borrowed and
 * must outlive the result; dt_s finite (WS_E_NONFINITE else). */
WS_API ws_status ws_wind_create_time_shift(const ws_wind *base, double dt_s,
                                           ws_wind **out, ws_error *err);
/* Sample a field.  Returns WS_OK or the field's error (e.g. WS_E_OUTSIDE,
 * WS_E_BELOW_GROUND for a grid), WS_E_NONFINITE for a non-finite t or
 * position or a sample that is not finite (a field overflowing at extreme
 * input); *out is untouched on error. */
WS_API ws_status ws_wind_sample_at(const ws_wind *wind, double t_s,
                                   const double pos_ned_m[3],
                                   ws_wind_sample *out);
/* The mean field: the same without its turbulence (the MIL and spatial
 * turbulence kinds, whose mean is zero, count as zero; sums and time
 * shifts are followed into their parts).  What a trim should be given:
 * the scenarios trim on it, so that the gust at the trim point does not
 * become the reference attitude and thrust.  Errors as ws_wind_sample_at. */
WS_API ws_status ws_wind_sample_mean_at(const ws_wind *wind, double t_s,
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
 * (W_XE, W_YE, W_ZE) = (v, u, -w) at the wind-field boundary.  The ground
 * is the site plane z = 0 (h = -Z_E = 0).
 * Array layout everywhere: x fastest, then y, then z:
 *   index = ix + nx * (iy + ny * iz).
 * Node (ix, iy, iz) is at site (origin_m[0] + ix dx, origin_m[1] + iy dy,
 * origin_m[2] + iz dz).  In memory values are float32.
 * A grid must not be modified (set_var) while a wind made from it exists;
 * the wind borrows it.  The file format is specified in doc/file-format.md.
 * Interpolation and boundary policies: doc/theory-grid.md.
 * ---------------------------------------------------------------------- */
typedef struct ws_grid ws_grid;

/* How ws_grid_save writes the values (in memory they are always float32):
 *   F32  IEEE binary32, bit-exact round trip.
 *   Q16  value = offset + scale * q, q uint16 0..65535, offset and scale
 *        (float64) per variable per snapshot, chosen by the writer so that
 *        q = 0 is the minimum and q = 65535 the maximum; round-trip error
 *        <= scale/2 + 2^-24 max|value| (doc/file-format.md). */
enum ws_grid_storage { WS_STORE_F32 = 0, WS_STORE_Q16 = 1 };
/* Variables: u east, v north, w UP (m/s, site ENU); DBZ reflectivity (dBZ). */
enum ws_grid_var { WS_VAR_U = 0, WS_VAR_V = 1, WS_VAR_W = 2, WS_VAR_DBZ = 3 };

typedef struct ws_grid_desc {
    uint32_t struct_size;       /* set by ws_grid_desc_init; must equal
                                   sizeof(ws_grid_desc) (else WS_E_VERSION) */
    int32_t nx, ny, nz;         /* nodes along site x (east), y (north),
                                   z (up); each >= 2                     */
    int32_t nt;                 /* snapshots, >= 1 (1 = steady field)    */
    double origin_m[3];         /* site ENU position (x east, y north,
                                   z up) of node (0, 0, 0), m; finite    */
    double spacing_m[3];        /* dx, dy, dz between nodes, m, > 0      */
    int32_t has_reflectivity;   /* 1 if WS_VAR_DBZ is stored, else 0     */
    int32_t storage;            /* enum ws_grid_storage used by
                                   ws_grid_save / ws_grid_save_buffer;
                                   a loaded grid reports the file's      */
    char name[64];              /* free label, NUL-terminated (stored in
                                   the file)                             */
} ws_grid_desc;

/* Zero everything, set struct_size, storage = WS_STORE_F32.  The caller
 * must then set nx, ny, nz, nt, spacing_m (and origin_m, name, ...). */
WS_API void ws_grid_desc_init(ws_grid_desc *d);
/* A zero-filled grid.  times_s[nt]: snapshot times, strictly increasing,
 * finite (s, any epoch; the wind maps sim time t to t + time_offset_s).
 * Errors: WS_E_NULL, WS_E_VERSION (struct_size), WS_E_RANGE (a dimension
 * < 2, nt < 1, spacing <= 0, times not increasing or an interval whose
 * inverse overflows, extent or size overflow),
 * WS_E_NONFINITE, WS_E_OPTION (storage, has_reflectivity), WS_E_INVALID
 * (name not terminated), WS_E_NOMEM. */
WS_API ws_status ws_grid_create(const ws_grid_desc *d, const double *times_s,
                                ws_grid **out, ws_error *err);
/* Copy one variable of snapshot it (0..nt-1) in or out; values has
 * nx*ny*nz floats in the layout above (site ENU, w up).  set_var rejects
 * non-finite values (WS_E_NONFINITE, nothing changed).  Errors: WS_E_NULL,
 * WS_E_OPTION (unknown var), WS_E_INVALID (DBZ on a grid without it),
 * WS_E_RANGE (it). */
WS_API ws_status ws_grid_set_var(ws_grid *g, int32_t var, int32_t it,
                                 const float *values);
WS_API ws_status ws_grid_get_var(const ws_grid *g, int32_t var, int32_t it,
                                 float *out_values);
/* Full copy of the descriptor (out need not be initialised). */
WS_API ws_status ws_grid_get_desc(const ws_grid *g, ws_grid_desc *out);
/* Time of snapshot it, s (WS_E_RANGE if it is not in 0..nt-1). */
WS_API ws_status ws_grid_get_time(const ws_grid *g, int32_t it,
                                  double *out_time_s);
/* Choose how ws_grid_save writes (WS_E_OPTION for an unknown storage);
 * the in-memory values are not changed. */
WS_API ws_status ws_grid_set_storage(ws_grid *g, int32_t storage);
/* Load from a file or a memory buffer (the buffer is not kept).  One
 * precise error per defect, with a message in err (doc/file-format.md,
 * "Loader errors"): WS_E_FORMAT (short file, bad magic, length disagreeing
 * with the header or the dimensions, unknown flags/storage, name not
 * terminated), WS_E_VERSION, WS_E_CHECKSUM, WS_E_RANGE (a dimension < 2,
 * size overflow, spacing <= 0, times not strictly increasing, bad Q16
 * scale), WS_E_NONFINITE (header, times, scale/offset or values),
 * WS_E_IO, WS_E_NOMEM. */
WS_API ws_status ws_grid_load(const char *path, ws_grid **out, ws_error *err);
WS_API ws_status ws_grid_load_buffer(const void *data, size_t size,
                                     ws_grid **out, ws_error *err);
/* Write g in the format of doc/file-format.md with the descriptor's
 * storage.  ws_grid_save writes a temporary file of its own beside path
 * (the first free name of "<path>.tmp", "<path>.1.tmp", ...; an existing
 * one is never touched) and renames it: on WS_E_IO no partial file is
 * left and an existing file at path is unchanged (as for every file the
 * library writes: doc/api.md, conventions).
 * ws_grid_save_buffer encodes into buf[cap]: *out_size is always set to
 * the file size; buf == NULL only queries it; cap too small is
 * WS_E_RANGE. */
WS_API ws_status ws_grid_save(const ws_grid *g, const char *path,
                              ws_error *err);
WS_API ws_status ws_grid_save_buffer(const ws_grid *g, void *buf, size_t cap,
                                     size_t *out_size, ws_error *err);
WS_API void ws_grid_free(ws_grid *g);           /* NULL is a no-op */
/* Join n >= 1 grids along time into one new grid (e.g. four snapshot
 * files into the nt = 4 grid that Eq. 4.4-4.5 interpolate).  All parts
 * must have the same nx, ny, nz, origin, spacing and has_reflectivity
 * (WS_E_INVALID otherwise), and their times, in the order given, must be
 * strictly increasing (WS_E_RANGE).  Name and storage come from parts[0].
 * The parts are only read. */
WS_API ws_status ws_grid_join_time(const ws_grid *const *parts, int32_t n,
                                   ws_grid **out, ws_error *err);

enum ws_interp_kind {
    WS_INTERP_TRILINEAR = 0, /* Eq. 4.1-4.3: C0 winds; the gradient is the
                                exact derivative of the interpolant (dW/dx
                                constant along x in a cell, bilinear in
                                y and z; discontinuous across faces)    */
    WS_INTERP_TRICUBIC = 1   /* Catmull-Rom per axis (interpolates the
                                nodes, reproduces quadratics): C1 winds,
                                continuous gradients; ~64-node stencil   */
};
enum ws_outside_policy {
    WS_OUTSIDE_ERROR = 0,    /* WS_E_OUTSIDE outside the box             */
    WS_OUTSIDE_CLAMP = 1,    /* the wind at the nearest point of the box;
                                gradient along clamped axes is 0         */
    WS_OUTSIDE_AMBIENT = 2   /* blend from the clamped wind (at the box
                                faces) to ambient_ned_mps at distance
                                blend_m with a C1 smoothstep of the
                                distance to the box; gradients are the
                                exact derivative of the blend            */
};

typedef struct ws_grid_wind_opts {
    uint32_t struct_size;       /* set by ws_grid_wind_opts_init; must equal
                                   sizeof (else WS_E_VERSION)            */
    int32_t interp;             /* enum ws_interp_kind (default TRILINEAR) */
    int32_t outside;            /* enum ws_outside_policy (horizontal, above
                                   the top, and between the ground and a
                                   box bottom above it; below z = 0 is
                                   always WS_E_BELOW_GROUND). Default ERROR */
    int32_t time_clamp;         /* 1: hold the first/last snapshot outside
                                   the time span (dW/dt = 0); 0 (default):
                                   WS_E_RANGE.  Ignored when nt = 1.     */
    double ambient_ned_mps[3];  /* F_E wind far outside the box, m/s
                                   (W_ZE down); default 0                */
    double blend_m;             /* blend distance outside the box, m, > 0
                                   (default 1000)                        */
    double time_offset_s;       /* grid time = t + time_offset_s (T_i of
                                   Eq. 4.4), s; default 0                */
} ws_grid_wind_opts;

WS_API void ws_grid_wind_opts_init(ws_grid_wind_opts *o);
/* A wind field over g (borrowed: g must outlive the wind and not change).
 * opts may be NULL (defaults).  Sampling errors: WS_E_OUTSIDE,
 * WS_E_BELOW_GROUND, WS_E_RANGE (time outside the span, no time_clamp). */
WS_API ws_status ws_wind_create_grid(const ws_grid *g,
                                     const ws_grid_wind_opts *opts,
                                     ws_wind **out, ws_error *err);

/* NetCDF interop (WS_E_UNSUPPORTED without WITH_NETCDF).  NOT thread-safe:
 * NetCDF-C is not, so call these from one thread at a time (see
 * doc/netcdf.md); the grids they return are as shareable as any.  Import reads
 * CF-style u, v, w on (time?, z, y, x) with 1-D coordinate variables. */
WS_API ws_status ws_grid_import_netcdf(const char *path, ws_grid **out,
                                       ws_error *err);
WS_API ws_status ws_grid_export_netcdf(const ws_grid *g, const char *path,
                                       ws_error *err);
/* ==== END GRID SECTION ================================================ */

/* ==== BEGIN ANALYTIC SECTION (analytic microbursts, JAWS-like synthesis,
 *      along-path diagnostics) ========================================= */
/* ------------------------------------------------------------------------
 * Analytic microbursts (doc/theory-wind-models.md).
 *
 * Each cell is an axisymmetric, steady, incompressible downburst written
 * with a Stokes stream function psi = F(r) G(z) (so div W = 0 exactly):
 *   WS_MB_OSEGUERA_BOWLES  Oseguera & Bowles 1988, NASA TM-100632:
 *     u_r = lambda R^2/(2r) (1 - e^{-(r/R)^2}) (e^{-z/z*} - e^{-z/eps})
 *     w   = -lambda e^{-(r/R)^2} [z*(1 - e^{-z/z*}) - eps(1 - e^{-z/eps})]
 *   WS_MB_VICROY  Vicroy 1991, NASA TM-104053:
 *     u_r = (lambda r/2)(e^{c1 z/zm} - e^{c2 z/zm}) e^{(2 - (r/rp)^{2a})/(2a)}
 *     w   = -lambda [(zm/c1)(e^{c1 z/zm} - 1) - (zm/c2)(e^{c2 z/zm} - 1)]
 *           (1 - (r/rp)^{2a}/2) e^{(2 - (r/rp)^{2a})/(2a)}
 * (r, z): distance from the axis and height above the CELL's ground plane,
 * u_r outward, w positive UP in these formulas; the wind handed out is in
 * F_E with W_ZE = -w (down positive).
 *
 * Project extensions, all of which keep div W = 0 exactly (they act on psi
 * or are coordinate maps):
 *   - altitude taper: G(z) -> G(z) exp(-(z/taper_height_m)^2) (0 = off);
 *     bounds the downdraft aloft, which both published models let grow.
 *   - elliptical stretch: u' = a u(x/a, y/b, z), v' = b v(x/a, y/b, z),
 *     w' = w(x/a, y/b, z) in axes along/across axis_azimuth_rad, with
 *     a = stretch_major, b = stretch_minor (1, 1 = axisymmetric).  Along the
 *     major axis the outflow peak moves out by a and grows by a.
 *   - time: the whole cell is multiplied by an envelope A(t) (growth,
 *     plateau, decay; below) and its centre drifts at drift_ned_mps.
 *   - superposition of cells plus a constant ambient wind.
 *
 * Envelope A(t) (dissertation Fig. 1.1: peak about 5 min after the first
 * outflow reaches the surface, peak winds lasting 2-5 min).  If
 * t_end_s > t_start_s:  A = 0 for t <= t_start_s; A = S((t - t_start_s) /
 * (t_peak_s - t_start_s)) up to t_peak_s; A = 1 up to t_decay_s;
 * A = 1 - S((t - t_decay_s)/(t_end_s - t_decay_s)) up to t_end_s; 0 after;
 * S(p) = 3p^2 - 2p^3 (C1).  Required t_start <= t_peak <= t_decay <= t_end.
 * Otherwise (default: all zero) A = 1 at all times.
 * ---------------------------------------------------------------------- */
enum ws_microburst_model {
    WS_MB_OSEGUERA_BOWLES = 1,
    WS_MB_VICROY = 2
};

typedef struct ws_microburst_cell {
    uint32_t struct_size;     /* set by ws_microburst_cell_init           */
    int32_t model;            /* enum ws_microburst_model                  */
    double center_ned_m[3];   /* F_E point of the axis on the cell's ground
                                 plane at t = t_ref_s; [2] is the Z_E of that
                                 plane (0: the F_E origin's level; > 0 puts
                                 the model ground below it).  Model height
                                 z = center_ned_m[2] - Z_E; z < 0 is
                                 WS_E_BELOW_GROUND.                        */
    double peak_outflow_mps;  /* != 0.  Strength: the peak radial outflow of
                                 the published (untapered, unstretched)
                                 model.  OB: lambda = u / (0.319086 R g(z_m));
                                 Vicroy: lambda from TM-104053 eq. A1.
                                 < 0 reverses the flow (an updraft cell with
                                 inflow; still divergence-free).         */
    double radius_m;          /* 1e-3 .. 1e7 m.  OB: R, downdraft radius (the
                                 outflow peaks at r = 1.1209 R); Vicroy: rp,
                                 radius of the peak outflow.              */
    double ob_zstar_m;        /* OB z*: depth scale of the outflow, > eps  */
    double ob_eps_m;          /* OB eps: boundary-layer depth scale, > 0   */
    double vic_zm_m;          /* Vicroy zm: height of peak outflow, > 0    */
    double vic_alpha;         /* Vicroy radial shape exponent, 1..10       */
    double vic_c1, vic_c2;    /* Vicroy vertical shaping constants, < 0,
                                 c1 != c2, and c1 e^c1 = c2 e^c2 within
                                 1 % so that the peak is at zm (default
                                 -0.15, -3.2175; -0.22, -2.75 also)       */
    double taper_height_m;    /* 0 = no altitude taper (published), else
                                 1e-3 .. 1e7 m                            */
    double axis_azimuth_rad;  /* F_E azimuth of the stretch's major axis
                                 (from north toward east)                  */
    double stretch_major;     /* a in 1e-3 .. 1e3 (1 = none)               */
    double stretch_minor;     /* b in 1e-3 .. 1e3 (1 = none)               */
    double drift_ned_mps[2];  /* horizontal motion of the centre, F_E      */
    double t_ref_s;           /* time at which the centre is center_ned_m  */
    double t_start_s, t_peak_s, t_decay_s, t_end_s; /* envelope, s        */
} ws_microburst_cell;

/* Defaults: the given model at the F_E origin, steady, axisymmetric,
 * untapered.  OB: R = 1000 m, z* = 200 m, eps = 30 m; Vicroy: rp = 1000 m,
 * zm = 100 m, alpha = 2, c1 = -0.15, c2 = -3.2175; peak outflow 10 m/s.
 * An unknown model leaves model = 0 (rejected by create). */
WS_API void ws_microburst_cell_init(ws_microburst_cell *cell, int32_t model);

/* A wind field made of n cells (1..64, copied) plus a constant ambient
 * wind (F_E, m/s; NULL = calm).  Gradients and dW/dt are analytic. */
WS_API ws_status ws_wind_create_microburst(const ws_microburst_cell *cells,
                                           int32_t n,
                                           const double ambient_ned_mps[3],
                                           ws_wind **out, ws_error *err);

/* The scale factor lambda (1/s) that peak_outflow_mps gives a cell, and the
 * envelope A(t), dA/dt; for documentation and tests.  Any out may be NULL. */
WS_API ws_status ws_microburst_cell_lambda(const ws_microburst_cell *cell,
                                           double *out_lambda_ps,
                                           ws_error *err);
WS_API ws_status ws_microburst_envelope(const ws_microburst_cell *cell,
                                        double t_s, double *out_a,
                                        double *out_dadt_ps);

/* ------------------------------------------------------------------------
 * SYNTHETIC JAWS-like data set (doc/theory-wind-models.md, data/README.md).
 *
 * The JAWS 5 Aug 1982 multi-Doppler grids are not available; these grids
 * are SYNTHETIC, sampled from documented analytic cells built to show the
 * dissertation's figures.  Grid: 81 x 81 x 9 nodes, 150 x 150 x 250 m,
 * z = 0..2000 m, Q16 storage, name "SYNTHETIC JAWS-like 5AU18xx".  The
 * z = 0 level carries the near-surface outflow with w = 0; the downdraft
 * aloft follows from continuity.  The committed data/ files are exactly
 * what this returns (data/README.md).
 *
 * Frames.  The dissertation measures (x0, y0) from the data set's
 * north-west corner, x east and y SOUTH (the origin is (-7.05, -18.05) km
 * from CP-2 and the centre (-1.8, -23.9) km = (5250, 5850) m; Ch. III,
 * V-1), and path headings theta from +x toward +y, i.e. clockwise seen
 * from above.  Here the site-frame (and F_E) origin IS that corner:
 *   site ENU (x_e, y_n, z) = (x, -y, z);   F_E (X_E, Y_E) = (-y, x);
 *   F_E azimuth of a path  psi = 90 deg + theta.
 * So the grid's node (0, 0, 0) is the south-west corner at site ENU
 * (0, -12000, 0) and the microburst centre is F_E (-5850, 5250).
 * Times are seconds after local midnight MDT (18:45 = 67500 s).
 * ---------------------------------------------------------------------- */
#define WS_JAWS_NSNAP 4
/* snapshot: "5AU1845", "5AU1847", "5AU1850", "5AU1852" (nt = 1) or "ALL"
 * (nt = 4, all four times, for time interpolation, Eq. 4.4-4.5). */
WS_API ws_status ws_jaws_synth(const char *snapshot, ws_grid **out,
                               ws_error *err);
/* Time (s after midnight MDT) of snapshot k = 0..3 (1845, 1847, 1850,
 * 1852); NaN for other k. */
WS_API double ws_jaws_snapshot_time(int32_t k);
/* The analytic field the grids sample (time-varying; its cells are
 * evaluated with the same deterministic arithmetic as the synthesis, about
 * 0.5-1.5 us per query).  Its ground is Z_E = 0 (w = 0 there, as in radar
 * syntheses; below it WS_E_BELOW_GROUND); it is defined everywhere above,
 * also outside the 12 km box. */
WS_API ws_status ws_jaws_wind_create_analytic(ws_wind **out, ws_error *err);
/* Convert the dissertation's (x0, y0) [m from the NW corner, y south] to
 * F_E (X_E, Y_E), and a heading theta (rad from +x toward +y) to the F_E
 * azimuth psi (rad from north toward east). */
WS_API void ws_jaws_ned_from_dissertation(double x_m, double y_m,
                                          double out_ned_m[2]);
WS_API double ws_jaws_azimuth_from_theta(double theta_rad);

/* The intended paths of Tables 5.1-5.2 ("AB", "YZ", "CD", "GH", "IJ",
 * "KL"): the reference point (x0, y0) in F_E, the heading, and z0 of the
 * approach (Table 5.1) and takeoff (Table 5.2) entries (NaN where the
 * table has no entry). */
typedef struct ws_jaws_path {
    char name[4];
    double ref_ned_m[2];      /* F_E (X_E, Y_E) of (x0, y0)            */
    double theta_rad;         /* dissertation heading, from +x to +y   */
    double azimuth_rad;       /* F_E track azimuth = pi/2 + theta      */
    double z0_approach_m;     /* Table 5.1 (NaN if none)               */
    double z0_takeoff_m;      /* Table 5.2 (NaN if none)               */
} ws_jaws_path;
WS_API ws_status ws_jaws_path_get(const char *name, ws_jaws_path *out);

/* ------------------------------------------------------------------------
 * Along-path diagnostics.  Points k = 0..n-1 lie on a straight path from
 * start_ned_m (F_E) with track azimuth heading_rad (from north toward
 * east) and flight-path angle gamma_rad (+ climbing): the point at
 * horizontal distance s_k = k ds_m is start + s_k (cos psi, sin psi,
 * -tan gamma), ds_m >= 1e-3 m.
 * GROUND SPEED: the aircraft flies this INERTIAL path at airspeed
 * V = airspeed_mps, so its inertial speed along e (below) is
 *   u = e . W + sqrt(V^2 - |W|^2 + (e . W)^2)   (|u e - W| = V),
 * about V + W_x on a shallow path.  Point k is reached at t_k, with
 * t_0 = t_s and dt/dl = 1/u along the path length l = s / cos gamma
 * (trapezoidal steps between the points, the wind at the next point
 * sampled at a predicted and then at the corrected time; second-order
 * accurate in ds), and u is the transport speed in dWx/dt.  Where no
 * u > 0 exists (a wind that V cannot overcome along e) the point gets
 * status WS_E_RANGE; a step next to a point without a u uses V for that
 * end.
 * (Field-based look-ahead forms F = (V/g) dWx/dX - w_h/V use V instead:
 * for a frozen field, subtract (u - V)(h . G e)/g.)
 * With h = (cos psi, sin psi, 0) the horizontal track direction and
 * e = (cos g cos psi, cos g sin psi, -sin g) the path direction:
 *   tailwind   W_x = h . W                    (+ tailwind)
 *   dWx/dX     = h . G h   (horizontal along-track derivative, frozen)
 *   dWx/dt     = h . dW/dt + u h . G e   (rate seen by the aircraft)
 *   w_h        = -W_ZE                        (+ up)
 *   N_S        = (W_ZE / h_agl)(dWx/dX)       Chang Ch. V-2, h_agl = -Z_E
 *                (NaN where h_agl <= 0); > 0 for downdraft over an
 *                increasing tailwind.
 *   F          = (dWx/dt)/g - w_h/V           Bowles' F-factor, g = 9.80665,
 *                V the airspeed (wind-models.md sect. 4);
 *                F > 0 is performance-decreasing (increasing tailwind or
 *                downdraft).
 *   F_1km      = mean of F over s_k - 500 m .. s_k + 500 m, F linear
 *                between points (exact window ends for any ds_m), clipped
 *                at the path's ends and at failed points;
 *                f_factor_1km_span_m gives the length used.
 * A point where the wind query fails gets status < 0 and NaN values
 * (t_s and the position are still set); the call itself fails only for
 * bad arguments (then out is untouched).
 * ---------------------------------------------------------------------- */
typedef struct ws_path_point {
    double s_m;                 /* horizontal distance from start        */
    double t_s;                 /* time at the point                     */
    double pos_ned_m[3];        /* F_E                                   */
    ws_wind_sample wind;        /* W, 9 gradients, dW/dt (F_E)           */
    double tailwind_mps;        /* W_x (+ tailwind; headwind = -W_x)     */
    double crosswind_mps;       /* W . (-sin psi, cos psi, 0), + from the
                                   left (toward the right wing)          */
    double updraft_mps;         /* w_h = -W_ZE (+ up)                    */
    double dwx_dx_ps;           /* h . G h                               */
    double dwx_dt_mps2;         /* along-path rate                       */
    double ns_ps2;              /* N_S                                   */
    double f_factor;            /* F                                     */
    double f_factor_1km;        /* 1 km centred running mean of F        */
    double f_factor_1km_span_m; /* path length the mean covers           */
    int32_t status;             /* WS_OK, the wind query's error, or
                                   WS_E_RANGE (not flyable at V) /
                                   WS_E_NONFINITE (values overflow)       */
    int32_t reserved_;
} ws_path_point;

WS_API ws_status ws_path_diagnostics(const ws_wind *wind, double t_s,
                                     const double start_ned_m[3],
                                     double heading_rad, double gamma_rad,
                                     double airspeed_mps, double ds_m,
                                     int32_t n, ws_path_point *out,
                                     ws_error *err);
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
 * non-dimensionalised with the RELATIVE rates (Eq. 2.17; with
 * moment_axes = WS_AXES_STABILITY the lateral rate derivatives multiply
 * the stability-axis rates p_s = p cos a + r sin a, r_s = r cos a - p sin a):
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
 * Below WS_AERO_FADE_MPS of forward airspeed u (reverse or side flow, as
 * at brake release in a tailwind) the aerodynamic part blends, with
 * f = s^2 (3 - 2s), s = clamp(u / WS_AERO_FADE_MPS, 0, 1), into a drag
 * q S CD0 along the relative wind with no lift, side force or moments
 * (doc/theory.md section 8); for u >= WS_AERO_FADE_MPS it is as above.
 * ---------------------------------------------------------------------- */
#define WS_AERO_FADE_MPS 5.0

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
/* WS_OK if every field is finite and in range and 1/m and the inverse
 * inertia a sim derives are finite; else WS_E_RANGE, WS_E_OPTION or
 * WS_E_NONFINITE (a coefficient, named in err) with a description in
 * err. */
WS_API ws_status ws_aircraft_check(const ws_aircraft *ac, ws_error *err);

/* ------------------------------------------------------------------------
 * State, controls, air data.
 * ---------------------------------------------------------------------- */
typedef struct ws_state {
    double time_s;              /* simulation time, s (any epoch; the
                                   wind fields are queried at it)      */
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
    double aileron_rad;         /* delta_a; its moment sign is the data's:
                                   C_l = ... + Clda da                  */
    double rudder_rad;          /* delta_r; sign as the data's Cndr (the
                                   shipped files: + rudder, - yaw)      */
    double stabilizer_rad;      /* i_T, stabilizer incidence, + leading
                                   edge up (nose-down moment for Cmit<0) */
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
    double omega_wind_body_radps[3];/* the air-mass rotation of the
                                   wind_rotation model (L_BE (1/2) curl W
                                   for 1 and for 0), always filled;
                                   Cases C and E do not subtract it     */
    double rho_kgpm3;
    double qbar_Pa;             /* rho V^2 / 2                          */
    double height_m;            /* -Z_E, above the earth-frame origin   */
    double wind_body_mps[3];    /* W_B = L_BE W_E (Eq. 2.3)             */
    double wind_dot_body_mps2[3]; /* total derivative in F_B (Eq. 2.5)  */
    ws_wind_sample wind;        /* the field sample at the cg after the
                                   cfg options (gradient scale, Case D
                                   projection): what the equations used */
} ws_air_data;

/* Host force-and-moment model.  `in` is what the library computed; the
 * model fills `out` with the TOTAL aerodynamic + propulsive force and
 * moment about the cg in body axes (gravity excluded), and, if its forces
 * depend on alpha-dot or beta-dot, their partial derivatives with respect
 * to them (zero otherwise): the library then solves alpha-dot and beta-dot
 * exactly with the accelerations (Eq. 2.13-2.14).  Return 0 on success,
 * non-zero for failure (WS_E_CALLBACK; the step is rolled back).
 * It must be a pure function of `in`: it is called at trial states (4 per
 * RK4 substep, as often as CVODE needs, in steps that fail and are rolled
 * back) and by ws_derivatives and ws_sim_air_data.  Keep filter or lag
 * states of a legacy aero model outside it and update them once per frame.
 * With a host model the library still uses the aircraft's mass, inertias,
 * thrust limits and engine lag (Eq. 4.10-4.11; thrust is an integrated
 * state); geometry and derivatives are validated but only the built-in
 * model reads them. */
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
    double dforce_dbetadot[3];    /* N per rad/s  */
    double dmoment_dbetadot[3];   /* N m per rad/s */
} ws_force_out;

typedef int (*ws_force_fn)(void *user_data, const ws_force_in *in,
                           ws_force_out *out);

/* The built-in model as a ws_force_fn-compatible call (user_data unused;
 * returns 1 for a NULL argument or pointer in `in`, else 0). */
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
/* ws_sim_config.wind_rotation: the air-mass rotation omega_W subtracted
 * from the body rates for the aerodynamics (Eq. 2.15-2.17; doc/theory.md
 * section 6).  Both models give exactly omega for a rigidly rotating
 * wind; they differ for shear (e.g. dW_Y/dZ alone: half-curl roll
 * -dW_Y/dZ/2, spanwise roll 0 at wings level). */
enum ws_wind_rotation {
    WS_ROTATION_NONE = 0,      /* p_rel = p (Cases C, E)                  */
    WS_ROTATION_HALF_CURL = 1, /* Eq. 2.16-2.17: L_BE (1/2) curl W; the
                                  default (Cases A, B, D)                */
    WS_ROTATION_SPANWISE = 2   /* Etkin's equivalent gust rates (the
                                  MIL-F-8785C rotary-gust definition) in
                                  body axes from G_B = L_BE G L_BE^T:
                                  p_W = dw/dy, q_W = -dw/dx, r_W = dv/dx */
};

typedef struct ws_sim_config {
    uint32_t struct_size;       /* set by ws_sim_config_init            */
    int32_t integrator;         /* enum ws_integrator                   */
    double max_substep_s;       /* RK4 substep bound inside one ws_step */
    double cvode_rtol, cvode_atol; /* one atol for every state entry (m,
                                   m/s, rad, N alike): 1e-8 default     */
    int32_t deriv_mode;         /* enum ws_deriv_mode                   */
    int32_t wind_rotation;      /* enum ws_wind_rotation: 1 (default)
                                   Eq. 2.17, L_BE (1/2) curl W; 2 body-
                                   axis spanwise gust rates (dw/dy, -dw/dx,
                                   dv/dx); 0 p_rel = p (Case C, E).  Else
                                   WS_E_OPTION.  Needs gradient_terms = 1:
                                   the rotation is a gradient term      */
    int32_t lateral_gradients;  /* 1; 0 zeroes dW/dY_lat (Case D)       */
    int32_t gradient_terms;     /* 1; 0: Case E, alpha/beta-dot from the
                                   inertial accelerations (Eq. 5.2-5.3),
                                   and no rotation whatever wind_rotation
                                   says                                  */
    double lateral_track_rad;   /* Case D: heading of the track; the
                                   horizontal axis normal to it is "lateral" */
    double gradient_scale;      /* multiplies all 12 wind-gradient terms
                                   in the equations (Fig. 5.22 uses 2);
                                   Case B: the gradient part of its
                                   differenced W_B-dot; Case E: no effect */
    int32_t density_mode;       /* enum ws_density_mode                 */
    int32_t reserved_;
    double field_elevation_m;   /* MSL elevation of the F_E origin      */
    double density_kgpm3;       /* for WS_DENSITY_CONSTANT              */
    double gravity_mps2;        /* 9.80665                              */
} ws_sim_config;

WS_API void ws_sim_config_init(ws_sim_config *cfg);
/* 'A'..'E' (Table 5.3) on top of the current fields; WS_E_OPTION else.
 * Each preset writes wind_rotation (A, B, D: WS_ROTATION_HALF_CURL; C, E:
 * WS_ROTATION_NONE): set WS_ROTATION_SPANWISE after it.
 * 'D' does not touch lateral_track_rad (default 0, a northbound track):
 * set it to the track's heading (the scenarios do). */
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

/* Replace the force model (NULL restores the built-in one).  Resets the
 * integrator history as ws_sim_set_state does, also when the same model is
 * set again. */
WS_API ws_status ws_sim_set_force_model(ws_sim *sim, ws_force_fn fn,
                                        void *user_data);
/* Replace the wind field (borrowed; NULL = still air).  Resets the
 * integrator history, as above. */
WS_API ws_status ws_sim_set_wind(ws_sim *sim, const ws_wind *wind);

/* Set the state (validated: finite, V > 0, |theta| < 90 deg); resets the
 * integrator history (CVODE, Case B differences). */
WS_API ws_status ws_sim_set_state(ws_sim *sim, const ws_state *x);
/* WS_E_INVALID before the first ws_sim_set_state (the sim is const, so
 * ws_sim_errmsg is not updated). */
WS_API ws_status ws_sim_get_state(const ws_sim *sim, ws_state *out);

/* Advance one host frame of dt_s > 0 with the controls held.  RK4 takes
 * ceil(dt/max_substep) equal substeps; CVODE integrates to t + dt.  The
 * thrust is put back inside thrust_min..thrust_max after every substep
 * (and in WS_ENGINE_RATE a thrust rate pointing past the limit is zeroed:
 * it cannot wind up there).
 * Returns WS_OK, or WS_EVENT_GROUND (the step was taken and ends with the
 * cg at or below the F_E origin plane), or an error: WS_E_RANGE (dt not
 * finite and > 0, below the resolution of time_s (t + dt == t), or
 * needing more than 10^6 substeps; airspeed near zero;
 * a frame that would end with |theta| >= 90 deg, where the Euler angles
 * of Eq. 2.8 are singular; rate sensitivities that make the alpha-dot/
 * beta-dot system singular), WS_E_NONFINITE (a force, sensitivity, wind or
 * derivative that is or becomes NaN or Inf), WS_E_CALLBACK, or the wind's
 * error (WS_E_OUTSIDE, WS_E_BELOW_GROUND, ...).
 * Transactional: on any error the state is exactly as before. */
WS_API ws_status ws_step(ws_sim *sim, double dt_s, const ws_controls *u);

/* Air data at the current state (as the force model last saw it, with
 * alpha-dot/beta-dot solved). */
WS_API ws_status ws_sim_air_data(ws_sim *sim, const ws_controls *u,
                                 ws_air_data *out);

/* Pure derivative for hosts with their own integrator: d(state)/dt at
 * (x, u) with this sim's aircraft, wind, force model and options.  The
 * sim's state is not used or changed.  out_xdot->time_s is set to 1.
 * out_air may be NULL.  Case B (WS_DERIV_BACKWARD) is a property of the
 * host step, not of a state: here it uses the differences the last ws_step
 * held (zero before the first one), so a host that never calls ws_step
 * gets Case B only by differencing ws_shear_terms_at itself
 * (doc/theory.md section 10). */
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
 *   gradient-scale options apply.  deriv_mode does not: the terms are
 *   always Case A's; Case B's backward differences are the host's to form
 *   from successive calls (doc/theory.md section 10).
 * ---------------------------------------------------------------------- */
typedef struct ws_shear_terms {
    double wind_body_mps[3];        /* W_X, W_Y, W_Z (Eq. 2.3)          */
    double wind_dot_body_mps2[3];   /* Wdot_X, Wdot_Y, Wdot_Z (Eq. 2.5) */
    double wind_dot_ned_mps2[3];    /* Wdot_XE.. (Eq. 2.6)              */
    double omega_wind_ned_radps[3]; /* (1/2) curl W, F_E (Eq. 2.16); zero
                                       when cfg drops the rotation (C, E),
                                       i.e. what the host must subtract;
                                       WS_ROTATION_SPANWISE: L_BE^T times
                                       the body value below            */
    double omega_wind_body_radps[3];/* L_BE omega_W (Eq. 2.17), ditto;
                                       SPANWISE: (G_B[2][1], -G_B[2][0],
                                       G_B[1][0]), G_B = L_BE G L_BE^T  */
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
/* ws_shear_terms_at: WS_E_NULL, a cfg error, WS_E_NONFINITE for a
 * non-finite input or any non-finite term (a field overflowing at extreme
 * input), or the wind's own error; *out untouched on any error. */

/* Direction cosine matrix L_BE (Eq. 2.4, corrected), row-major: a vector's
 * body components are L_BE times its earth components.  NULL: no-op. */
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

/* MIL-F-8785C / MIL-HDBK-1797 low-altitude (h <= 1000 ft) intensities and
 * scale lengths, in SI.  With h in ft: sigma_w = 0.1 W20,
 * sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4, L_w = h,
 * L_u = L_v = h / (0.177 + 0.000823 h)^1.2 (these are the 8785C lengths;
 * the 1797 form writes the same spectra with L/2 and 2L).  h is clamped
 * below at 10 ft; h < 0 or above 1000 ft (304.8 m) is WS_E_RANGE (use
 * ws_turb_mil_scales_at there).  w20 >= 0. */
typedef struct ws_turb_mil_scales {
    double sigma_mps[3];      /* sigma_u, sigma_v, sigma_w, m/s          */
    double scale_m[3];        /* L_u, L_v, L_w (8785C), m                */
} ws_turb_mil_scales;
WS_API ws_status ws_turb_mil_low_altitude(double height_m, double w20_mps,
                                          ws_turb_mil_scales *out);
/* The same at any height 0 .. 80000 ft, by severity (enum
 * ws_turb_severity) and form (enum ws_turb_form), MIL-F-8785C 3.7.2.1:
 * below 1000 ft the low-altitude model with W20 = 15 / 30 / 45 kt; above
 * 2000 ft isotropic, sigma from the probability-of-exceedance curves of
 * Fig. 7 (light 1e-2, moderate 1e-3, severe 1e-5) and L = 1750 ft
 * (Dryden) or 2500 ft (von Karman); linear in h between 1000 and 2000 ft.
 * For ws_turb_params (use_custom = 1, sigma_mps and scale_m from here) and
 * ws_turb_field_preset.  WS_E_RANGE outside 0 .. 80000 ft, WS_E_OPTION
 * for an unknown severity or form. */
WS_API ws_status ws_turb_mil_scales_at(double height_m, int32_t severity,
                                       int32_t form, ws_turb_mil_scales *out);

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
 * derivatives, all six channels).  The realisation is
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
                                (the classic time-series use).  Caveat:
                                the gust VALUE advances at the nominal
                                airspeed, but the equations (Eq. 2.6) see
                                its rate through grad W . Xdot_E, i.e. at
                                the aircraft's actual along-track ground
                                speed; the two agree only when these are
                                equal.  Prefer CLOCK_TRACK, which is exact */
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
                                   field (TRACK; e.g. the mean wind).
                                   Only its along-track part is used:
                                   the field varies along x_P alone     */
    double airspeed_mps;        /* > 0; the xi rate in the TIME clock
                                   (checked, and used, only there)      */
    double t0_s;                /* time origin                          */
    double period_m;            /* realisation period along xi (65536) */
    double spacing_m;           /* node spacing; 0 = automatic
                                   (min(L_u, L_v, L_w, 3b/pi) / 8, e.g.
                                   4 m at 300 m for a B727).  Gusts
                                   shorter than 2 spacings are not in
                                   the field; an RK4 sim integrates them
                                   to convergence when airspeed *
                                   max_substep_s <= spacing / 3         */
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
     * The u, v, w, p amplitudes are scaled by band_gain (>= 1; up to 1.06
     * with the automatic spacing, von Karman w near the ground) so that
     * the realised variance is the model's sigma^2; the resolved PSD is
     * then band_gain^2 times the model PSD.  A realisation that would need
     * a gain above 1.5 is refused (WS_E_RANGE). */
    double band_gain[4];        /* u, v, w, p                           */
} ws_turb_info;
/* WS_E_INVALID if wind is not a MIL turbulence wind. */
WS_API ws_status ws_turb_get_info(const ws_wind *wind, ws_turb_info *out);

/* The six gusts in PATH axes at (t, pos): out[0..2] = u_g, v_g, w_g (m/s),
 * out[3..5] = p_g, q_g, r_g (rad/s, MIL-F-8785C signs as above).
 * WS_E_INVALID if wind is not a MIL turbulence wind; WS_E_NONFINITE for a
 * non-finite t or position, or one whose track coordinate overflows (out
 * untouched). */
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
 * Only what a grid cannot hold: to keep the FULL spectrum's densities in a
 * band (e.g. wavelength_max = 300 m, twice a 150 m grid spacing), build
 * the band once, read spectrum_gain g (ws_turb_field_get_info), set
 * sigma_mps /= sqrt(g) and build again: the band then holds exactly its
 * share 1/g of the full spectrum's sigma^2.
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
    double scale_m;             /* L, longitudinal integral scale       */
    double wavelength_min_m;    /* (10 m: well below the 150 m grid)    */
    double wavelength_max_m;    /* > wavelength_min_m (0 = 20 L).  L and
                                   the wavelengths must lie in 1 mm ..
                                   1e7 m and sigma in 0 .. 1000 m/s
                                   (else WS_E_RANGE)                    */
    double advect_ned_mps[3];   /* F_E velocity carrying the field (0)  */
    double t0_s;
} ws_turb_field_params;

/* Defaults: 128 modes, seed 1, moderate intensity at 300 m (see preset),
 * wavelengths 10 m .. 20 L, no advection. */
WS_API void ws_turb_field_params_init(ws_turb_field_params *p);
/* Set sigma_mps and scale_m from MIL-F-8785C (von Karman lengths) at
 * height_m for a severity, via ws_turb_mil_scales_at (0 .. 80000 ft):
 * sigma = rms of (sigma_u, sigma_v, sigma_w), L = L_u (at 984 ft the
 * low-altitude model is isotropic to 0.5 %: sigma_u/sigma_w = 1.005,
 * L_u = 1000 ft, L_w = 984 ft; above 2000 ft it is isotropic).  Errors as
 * ws_turb_mil_scales_at; *p unchanged on error. */
WS_API ws_status ws_turb_field_preset(ws_turb_field_params *p,
                                      int32_t severity, double height_m);
WS_API ws_status ws_wind_create_turb_field(const ws_turb_field_params *p,
                                           ws_wind **out, ws_error *err);

typedef struct ws_turb_field_info {
    double sigma_mps, scale_m;
    double k_min_radpm, k_max_radpm;
    int32_t n_modes;
    int32_t reserved_;
    double spectrum_gain;       /* A_n^2 = spectrum_gain E(k_n) dk_n:
                                   1 / (the band's share of the full
                                   von Karman energy)                   */
    double grad_rms_ps;         /* sqrt(mean over space of sum_ij
                                   (dW_i/dX_j)^2 / 9) of this realisation */
} ws_turb_field_info;
WS_API ws_status ws_turb_field_get_info(const ws_wind *wind,
                                        ws_turb_field_info *out);
/* ==== END TURBULENCE SECTION ========================================== */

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
/* Write an aircraft as a file of this format: every key, SI units, 17
 * significant digits, so that loading it gives the same doubles bit for
 * bit (a '.' decimal point whatever the host's locale).  The aircraft must
 * pass ws_aircraft_check, and its name must be non-empty, printable,
 * without '#' and without blanks at either end (WS_E_FORMAT), since the
 * reader would change it.  ws_aircraft_format writes the NUL-terminated
 * text to buf: *len_out = its length without the NUL; buf = NULL is a
 * size query (WS_OK); cap <= length is WS_E_RANGE with *len_out set and
 * buf untouched.  ws_aircraft_save writes path atomically (doc/api.md:
 * a temporary of its own, "<path>.tmp" or the next free "<path>.N.tmp",
 * then renamed); WS_E_IO if it cannot. */
WS_API ws_status ws_aircraft_format(const ws_aircraft *ac, char *buf,
                                    size_t cap, size_t *len_out,
                                    ws_error *err);
WS_API ws_status ws_aircraft_save(const ws_aircraft *ac, const char *path,
                                  ws_error *err);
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
 * tol after max_iter iterations (err says how far) or the Jacobian is
 * singular (e.g. trimming a surface with no pitch power); WS_E_RANGE for
 * a path that cannot be flown (a wind stronger than V across the path, a
 * descent needing negative thrust, a path needing more than thrust_max_N
 * or less than thrust_min_N)
 * or a bad spec value; WS_E_VERSION for
 * a wrong struct_size.  cfg NULL = ws_sim_config_init defaults.  *out is
 * written only on success. */
WS_API ws_status ws_trim(const ws_aircraft *ac, const ws_sim_config *cfg,
                         const ws_trim_spec *spec, ws_trim_result *out,
                         ws_error *err);

/* Linearized modes from a numerical (central-difference) Jacobian of
 * ws_derivatives about a trim, controls fixed and thrust held (the engine
 * states are left out).  States: u w q theta (longitudinal) and v p r phi
 * (lateral), the two 4x4 blocks of the 8x8 Jacobian (coupling between
 * them is zero for a symmetric trim).  Eigenvalues by Hessenberg QR.
 * cfg's deriv_mode is ignored: Case B is linearized as its continuous
 * limit, Case A.  With ISA density the height state is left out too (the
 * phugoid damping then differs by ~15 % at 300 m: doc/trim-and-modes.md).
 * One ws_mode per real root and per complex pair (im > 0 reported),
 * longitudinal first.  Names: "short period", "phugoid" (complex pairs,
 * larger |lambda| is the short period; "short period 1/2" or
 * "phugoid 1/2" when a pair splits into real roots), "dutch roll",
 * "roll", "spiral" (lateral: the complex pair and the faster and slower
 * real roots; "lateral pair" if roll and spiral couple; unusual splits
 * are "longitudinal pair"/"longitudinal real 1", "dutch roll 1", ...).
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
 *      approach/takeoff scenarios, CAT II window) ======================
 * Three layers, each usable alone (derivations in doc/theory-control.md,
 * usage in doc/scenarios.md):
 *   1. ws_autopilot: the automatic control laws of Chang Eq. 4.6-4.11 with
 *      the Table 4.2 gains (SI), engine lag and surface/thrust limits.  A
 *      host computes the guidance inputs (ws_control_input) each frame.
 *   2. ws_path: where a flight goes relative to the microburst centre
 *      (Fig. 5.1, 5.4; Tables 5.1-5.2 presets).
 *   3. ws_scenario: an approach (with the go-around logic and the severity
 *      classification of Ch. V-1) or a takeoff, flown at a fixed host frame
 *      dt with ws_step through any ws_wind; results include the CAT II
 *      window (Fig. 5.8-5.11), N_S time ratios, F-factor and standard
 *      deviations inside the microburst cell (Fig. 5.24-5.25).
 * All structs are plain (no pointers except where stated), start with
 * struct_size and have a *_init function; no callbacks are required.
 * ---------------------------------------------------------------------- */

/* Flight phase: selects the Table 4.2 column and the scenario kind. */
enum ws_phase { WS_PHASE_APPROACH = 0, WS_PHASE_TAKEOFF = 1 };

/* Gains of Eq. 4.6-4.9, SI.  Table 4.2 prints English units; the
 * conversions are in doc/theory-control.md:
 *   rad/(ft/s) -> rad/(m/s): divide by 0.3048;
 *   thrust gain: Table 4.2's "lbf/ft s^-1" is read as a thrust RATE per
 *   unit airspeed error, (lbf/s)/(ft/s) -> (N/s)/(m/s): x 4.4482216/0.3048.
 * Sign convention: the Table 4.2 signs are kept.  They assume elevator
 * +TE down with Cm_de < 0, and aileron/rudder deflections whose positive
 * sense gives a positive rolling/yawing moment; ws_autopilot_init reads
 * the aircraft's Cm_de, Cl_da, Cn_dr and flips the sense of a surface
 * whose data use the opposite convention (sense_* fields). */
typedef struct ws_control_gains {
    uint32_t struct_size;     /* set by ws_control_gains_init            */
    int32_t reserved_;
    double kE_zdot;           /* d(delta_E)/d(Zdot), rad per m/s (Zdot down +) */
    double kE_theta;          /* d(delta_E)/d(theta), rad/rad            */
    double kR_ydot;           /* d(delta_R)/d(Ydot), rad per m/s (Ydot right +) */
    double kR_psi;            /* d(delta_R)/d(psi), rad/rad              */
    double kA_ydot;           /* d(delta_A)/d(Ydot), rad per m/s         */
    double kA_phi;            /* d(delta_A)/d(phi), rad/rad              */
    double kT_xdot;           /* d(delta_T)/d(Xdot), (N/s) per (m/s)     */
} ws_control_gains;

/* PA landing column of Table 4.2 (converted). */
WS_API void ws_control_gains_init(ws_control_gains *g);
/* Table 4.2 column for an aircraft: "PA", "EJ", "STOL" (landing) or "PA"
 * (takeoff, phase WS_PHASE_TAKEOFF).  Matching is on the name's prefix,
 * case-insensitive ("PA-TO" -> PA; "generic" -> PA).  WS_E_OPTION for a
 * name or phase without a column (e.g. EJ takeoff), *out unchanged. */
WS_API ws_status ws_control_gains_table42(const char *aircraft_name,
                                          int32_t phase,
                                          ws_control_gains *out);

/* Table 4.1 approach trim conditions for an aircraft: "PA" 136 kt and
 * 3.00 deg, "EJ" 147 kt and 2.96 deg, "STOL" 70 kt and 3.00 deg (name
 * matched on its prefix, case-insensitive; "generic" -> PA).  Outputs in
 * m/s and rad (either may be NULL); WS_E_OPTION for another name, outputs
 * unchanged. */
WS_API ws_status ws_approach_table41(const char *aircraft_name,
                                     double *airspeed_mps,
                                     double *glide_slope_rad);

/* Pitch/thrust modes of the autopilot. */
enum ws_pitch_mode {
    WS_PITCH_PATH = 0,      /* Eq. 4.6: sink-rate and pitch terms        */
    WS_PITCH_ATTITUDE = 1,  /* Eq. 4.6 without the sink-rate term: the
                               pitch reference moves from the present
                               theta toward theta_cmd (takeoff rotation) */
    WS_PITCH_GO_AROUND = 2  /* Eq. 4.6 with both terms, the pitch reference
                               moving from theta_N toward theta_cmd (the
                               15/20 deg go-around); the host passes the
                               go-around's Zdot_R (0: stop the descent) */
};
enum ws_thrust_mode {
    WS_THRUST_LAW = 0,      /* Eq. 4.9: rate command from airspeed error */
    WS_THRUST_HOLD = 1,     /* delta_T = 0: thrust held (takeoff > 65 kt) */
    WS_THRUST_FULL = 2      /* go to thrust_max_N (go-around)           */
};

/* Control-law state and configuration.  Fill with ws_autopilot_init, then
 * set trim/reference fields (the scenario does this from the trim). */
typedef struct ws_autopilot {
    uint32_t struct_size;     /* set by ws_autopilot_init                */
    int32_t pitch_mode;       /* enum ws_pitch_mode                      */
    int32_t thrust_mode;      /* enum ws_thrust_mode                     */
    int32_t engine_mode;      /* enum ws_engine_mode, from the aircraft   */
    ws_control_gains gains;
    /* trim values delta_EN, delta_AN, delta_RN and i_T (held fixed); the
     * trim's thrust_cmd is ignored (delta_TN = 0 in rate mode). */
    ws_controls trim;
    double theta_ref_rad;     /* theta_N (Eq. 4.6)                        */
    double phi_ref_rad;       /* phi_N (Eq. 4.8)                          */
    double psi_ref_rad;       /* psi_N (Eq. 4.7); psi errors wrap to +-pi */
    double airspeed_ref_mps;  /* Xdot_N, the trimmed airspeed (Eq. 4.9)   */
    double theta_cmd_rad;     /* ATTITUDE / GO_AROUND target              */
    double theta_cmd_rate_radps; /* > 0: the pitch target moves toward
                                    theta_cmd at this rate (3 deg/s)     */
    double elevator_min_rad, elevator_max_rad; /* surface limits         */
    double aileron_max_rad;   /* |delta_A| limit                          */
    double rudder_max_rad;    /* |delta_R| limit                          */
    double thrust_min_N, thrust_max_N; /* from the aircraft              */
    double engine_tau_s;      /* t_c of Eq. 4.9-4.10, from the aircraft   */
    double sense_elevator;    /* +1 or -1 (see ws_control_gains)          */
    double sense_aileron;
    double sense_rudder;
    /* internal state (reset by ws_autopilot_reset) */
    double theta_target_rad;  /* current (rate-limited) pitch target      */
    double thrust_level_cmd_N;/* WS_ENGINE_LEVEL: integrated delta_T     */
    int32_t started;          /* 0 until the first update                 */
    int32_t target_mode;      /* pitch mode the target was last set for   */
} ws_autopilot;

/* Guidance inputs for one frame.  "Path frame": x along the intended
 * track, y to its right, z down; inertial (ground-referenced) rates. */
typedef struct ws_control_input {
    uint32_t struct_size;     /* set by ws_control_input_init            */
    int32_t reserved_;
    double sink_rate_mps;     /* Zdot: inertial, down positive           */
    double sink_rate_ref_mps; /* Zdot_R (ws_reference_rates)             */
    double side_speed_mps;    /* Ydot: inertial, to the right of track   */
    double side_speed_ref_mps;/* Ydot_R                                  */
    double euler_rad[3];      /* phi, theta, psi of the state            */
    double airspeed_mps;      /* Xdot of Eq. 4.9: V relative to the air  */
    double airspeed_dot_mps2; /* Xddot: dV/dt                            */
    double thrust_N;          /* state F_T                               */
    double thrust_rate_Nps;   /* state dF_T/dt                           */
} ws_control_input;

WS_API void ws_control_input_init(ws_control_input *in);
/* Gains from gains (NULL: Table 4.2 for the aircraft's name, approach),
 * limits and engine data from the aircraft, trim and references zero,
 * modes PATH/LAW.  Surface limits: elevator -20..+15 deg, aileron 20 deg,
 * rudder 25 deg (doc/theory-control.md).  WS_E_OPTION if gains is NULL
 * and the name has no Table 4.2 column. */
WS_API ws_status ws_autopilot_init(ws_autopilot *ap, const ws_aircraft *ac,
                                   const ws_control_gains *gains,
                                   ws_error *err);
/* Forget the internal state (pitch target, integrated thrust command). */
WS_API void ws_autopilot_reset(ws_autopilot *ap);
/* One frame of Eq. 4.6-4.9: fills *out (held over the next ws_step of
 * dt_s).  Surfaces are clipped to their limits; the thrust command is
 * bounded so that the lagged engine (Eq. 4.10-4.11) approaches, but does
 * not overshoot, thrust_min_N/thrust_max_N.  Updates the internal state.
 * Errors (ap and *out unchanged): WS_E_NULL; WS_E_VERSION (struct_size);
 * WS_E_RANGE (dt_s not > 0; crossed limits, a negative aileron or rudder
 * limit or thrust_min_N (as ws_aircraft_check), engine_tau_s not
 * > 0, theta_cmd_rate < 0, a sense not +-1); WS_E_NONFINITE (a NaN or Inf
 * input or autopilot field, or a control or internal value that overflows
 * with finite but extreme numbers); WS_E_OPTION (an unknown mode). */
WS_API ws_status ws_autopilot_update(ws_autopilot *ap,
                                     const ws_control_input *in, double dt_s,
                                     ws_controls *out);

/* Reference sink and side speeds toward the touchdown (or, for takeoff,
 * the reference) point: the rates that carry the aircraft from where it is
 * to the point at its present ground speed:
 *   Zdot_R = h V_g / d,  Ydot_R = -y V_g / d,  d = max(dist_to_go, d_min)
 * h height above the point (m), y lateral offset (m, right +), dist_to_go
 * along-track distance still to fly (m), V_g along-track ground speed
 * (m/s), d_min > 0 (m) keeps the rates bounded at the point. */
WS_API void ws_reference_rates(double height_m, double lateral_m,
                               double dist_to_go_m, double ground_speed_mps,
                               double d_min_m, double *out_zdot_ref_mps,
                               double *out_ydot_ref_mps);

/* ---- go-around and severity (Ch. IV-4, V-1) ------------------------ */
/* 1 if the point is outside the cone of half-angle cone_rad about the
 * beam (glide slope gamma_rad down to the touchdown point, localizer along
 * the track) and above min_height_m; 0 otherwise.  Vertical and lateral
 * angles are seen from the touchdown point. */
WS_API int32_t ws_outside_cone(double height_m, double lateral_m,
                               double dist_to_go_m, double gamma_rad,
                               double cone_rad, double min_height_m);

enum ws_outcome {
    WS_OUTCOME_NONE = 0,          /* not flown                            */
    WS_OUTCOME_TOUCHDOWN = 1,     /* on the runway, sink rate acceptable  */
    WS_OUTCOME_GROUND_CONTACT = 2,/* ground short/off the runway, hard, or
                                     during a go-around or climb-out     */
    WS_OUTCOME_GO_AROUND = 3,     /* go-around reached the success height */
    WS_OUTCOME_CLIMB_OUT = 4,     /* takeoff reached the end height       */
    WS_OUTCOME_LEFT_FIELD = 5,    /* wind field reported the aircraft out */
    WS_OUTCOME_TIME_LIMIT = 6,
    WS_OUTCOME_NO_LIFTOFF = 7,    /* takeoff ran off the runway end       */
    WS_OUTCOME_FAILED = 8         /* integrator/field error (see message) */
};
WS_API const char *ws_outcome_name(int32_t outcome); /* static */

enum ws_severity {
    WS_SEVERITY_NONE = 0,         /* not classified (takeoff, or no run)  */
    WS_SEVERITY_LIGHT = 1,        /* never left the 0.7 deg cone          */
    WS_SEVERITY_MODERATE = 2,     /* the 15 deg go-around succeeded       */
    WS_SEVERITY_MODERATE_20 = 3,  /* only the 20 deg re-run succeeded (the
                                     text leaves this case open; reported
                                     apart so hosts can choose)          */
    WS_SEVERITY_SEVERE = 4        /* both go-arounds ended on the ground  */
};
WS_API const char *ws_severity_name(int32_t severity); /* static */
/* Classification from the three facts (Ch. V-1).  ga15/ga20: enum
 * ws_outcome of the go-around flights (NONE if not flown).  A go-around
 * succeeds when it ends in WS_OUTCOME_GO_AROUND, LEFT_FIELD or TIME_LIMIT;
 * TOUCHDOWN (it landed instead of climbing away) and GROUND_CONTACT are
 * failures.  A go-around the decision needs that was not flown (NONE) or
 * failed numerically (FAILED) gives WS_SEVERITY_NONE.  As in the text, the
 * class rests on the cone alone when the flight never left it: such a
 * flight is LIGHT even if it then misses the window or ends in ground
 * contact below 100 ft (where the cone is not checked); the results'
 * outcome and window_met say so separately. */
WS_API int32_t ws_severity_classify(int32_t left_cone, int32_t ga15_outcome,
                                    int32_t ga20_outcome);

/* ---- paths (Fig. 5.1, 5.4; Tables 5.1-5.2) ------------------------- */
/* The point (x0, y0) is where the intended path meets the microburst
 * centre, in the DISSERTATION's horizontal frame (Fig. 5.1, Ch. III):
 * metres from the F_E origin, x EAST and y SOUTH; for the bundled
 * 5AU18xx data that origin is the data set's north-west corner (the
 * convention of the analytic section, ws_jaws_ned_from_dissertation):
 *   F_E (X_E, Y_E) = (-y0, x0).
 * heading: the dissertation's theta, direction of flight measured from +x
 * toward +y (clockwise seen from above); F_E track azimuth
 *   psi = pi/2 + theta (from north toward east).
 * Approach: z0 is the height at which the glide slope passes (x0, y0);
 * the touchdown point is z0/tan(gamma) beyond it.  Takeoff: z0 is the
 * height of the 10 deg reference climb (after a 5000 ft reference ground
 * run) at (x0, y0); negative z0 puts the centre |z0|/tan(10 deg) before
 * the reference liftoff point (Fig. 5.4). */
typedef struct ws_path {
    uint32_t struct_size;     /* set by ws_path_init                     */
    int32_t reserved_;
    double x0_m, y0_m;        /* m, x east, y south (see above)          */
    double z0_m;              /* m, see above                            */
    double heading_rad;       /* theta, from +x toward +y (clockwise)    */
} ws_path;

WS_API void ws_path_init(ws_path *p);   /* AB approach preset */
/* Named preset "AB", "CD", "GH", "YZ", "IJ", "KL" (case-insensitive):
 * x0, y0, heading from Tables 5.1-5.2 (ws_jaws_path_get); z0 from the
 * table of the phase, 0 where that table does not list the path.
 * WS_E_OPTION for other names. */
WS_API ws_status ws_path_preset(const char *name, int32_t phase,
                                ws_path *out);

/* ---- scenarios ------------------------------------------------------ */
/* Ground/gear model for the takeoff roll: three legs (nose on the
 * centreline, two mains) as spring-dampers normal to the runway plane
 * Z_E = 0, rolling friction along the wheel's heading, a saturating
 * cornering force across it.  The takeoff steers the nose wheel toward
 * the centreline while it rolls (doc/theory-control.md section 6). */
typedef struct ws_gear {
    uint32_t struct_size;     /* set by ws_gear_init                     */
    int32_t reserved_;
    double nose_x_m;          /* body x of the nose wheel (+ ahead of cg) */
    double main_x_m;          /* body x of the main wheels (- behind)     */
    double main_track_m;      /* distance between the two main legs, m
                                 (they stand at body y = +-track/2)      */
    double strut_z_m;         /* body z of the wheel contact at zero
                                 compression (+ below cg)                 */
    double stiffness_Npm;     /* total vertical stiffness, N/m            */
    double damping_Nspm;      /* total vertical damping, N s/m            */
    double mu_roll;           /* rolling friction coefficient             */
    double mu_side;           /* cornering force limit / normal force     */
    double side_speed_ref_mps;/* lateral slip speed giving tanh(1) of it
                                 (0: 0.3 m/s)                            */
} ws_gear;
/* B727-sized defaults (doc/theory-control.md); stiffness/damping scale
 * with mass_kg so that the static compression is 0.25 m at zeta 0.7. */
WS_API void ws_gear_init(ws_gear *g, double mass_kg);

/* At most this many host frames per flight (time limit / dt_s): every
 * frame adds a trajectory row of WS_TRAJ_NCOLS doubles, so this is about
 * 1 GB per flight, and a classifying approach keeps up to three flights
 * (the primary and the two go-arounds).  ws_scenario_create refuses more
 * with WS_E_RANGE. */
#define WS_SCENARIO_MAX_STEPS 4000000

typedef struct ws_scenario_spec {
    uint32_t struct_size;     /* set by ws_scenario_spec_init            */
    int32_t phase;            /* enum ws_phase                           */
    ws_path path;
    ws_sim_config sim;        /* integrator, Case A-E, density, ...
                                 spec_init sets WS_DENSITY_CONSTANT at the
                                 ISA density of field_elevation_m, so that
                                 the 1968 ft trim holds down the glide
                                 slope (doc/theory-control.md)           */
    double dt_s;              /* host frame (0.05 s), in (0, 1] s         */
    double time_limit_s;      /* 0: automatic (from the path length); the
                                 limit over dt_s may not exceed
                                 WS_SCENARIO_MAX_STEPS (WS_E_RANGE)       */
    int32_t gains_from_table; /* 1: Table 4.2 by aircraft name; 0: gains  */
    int32_t trim_surface;     /* WS_TRIM_STABILIZER or WS_TRIM_ELEVATOR;
                                 -1: from the aircraft (stabilizer if
                                 Cm_iT != 0, else elevator)               */
    ws_control_gains gains;
    double rudder_ydot_scale; /* multiplies kR_ydot.  < 0: automatic, 0.05
                                 for the PA columns (-0.0015 rad per ft/s,
                                 near the EJ column's -0.002), 1 otherwise.
                                 CAL: the Table 4.2 PA value (-0.03 rad per
                                 ft/s, a heading gain of ~7 rad/rad at 230
                                 ft/s) drives the lightly damped Dutch roll
                                 of the bundled GUESS-quality PA lateral
                                 data unstable (doc/theory-control.md)   */
    /* approach */
    double glide_slope_rad;   /* 3 deg                                    */
    double start_height_m;    /* 600 m (1968 ft), trimmed there          */
    double airspeed_mps;      /* trim airspeed (136 kt for PA)           */
    double touchdown_height_m;/* cg height that counts as ground (0)     */
    double runway_length_m;   /* beyond the threshold (3200 m)           */
    double runway_half_width_m; /* 22.5 m                                 */
    double touchdown_short_m; /* touching down up to this far before the
                                 threshold still counts (60 m; no flare
                                 is modelled)                            */
    double max_touchdown_sink_mps; /* harder is ground contact (20 ft/s:
                                      no flare is modelled, the glide
                                      slope itself sinks at ~12 ft/s)    */
    int32_t classify;         /* 1: fly the go-around re-runs (severity) */
    int32_t go_around;        /* 1: the primary flight also goes around  */
    double cone_rad;          /* 0.7 deg                                  */
    double cone_min_height_m; /* 100 ft                                   */
    double ga_pitch1_rad;     /* 15 deg                                   */
    double ga_pitch2_rad;     /* 20 deg                                   */
    double ga_pitch_rate_radps;  /* 3 deg/s toward the go-around pitch    */
    double ga_success_height_m;  /* 1000 ft: go-around has succeeded      */
    double window_height_m;   /* 100 ft decision height                   */
    double window_half_height_m; /* 12 ft                                 */
    double window_half_width_m;  /* 75 ft                                 */
    double ns_threshold1_ps2; /* 5e-5 s^-2                                */
    double ns_threshold2_ps2; /* 1e-4 s^-2                                */
    double cell_radius_m;     /* 18000 ft: the "microburst cell" for SDs  */
    double ref_dmin_m;        /* d_min of ws_reference_rates (150 m)      */
    /* takeoff */
    ws_gear gear;             /* ws_gear_init with the aircraft's mass if
                                 struct_size == 0 at create time         */
    double ref_ground_run_m;  /* 5000 ft (Fig. 5.4 reference)             */
    double ref_climb_rad;     /* 10 deg (Fig. 5.4 reference)              */
    double initial_speed_mps; /* ground speed at brake release, >= 0.01
                                 m/s: the equations need an air speed
                                 (1 m/s); see ws_scenario_run        */
    double thrust_law_speed_mps; /* thrust law to this airspeed, then held
                                    (65 kt); if the engines are not yet
                                    within 1 % of the roll's limit then
                                    (a headwind), they go on to it      */
    double rotate_speed_mps;  /* rotation starts (airspeed, 115 kt; CAL:
                                 puts the still-air liftoff near the
                                 5000 ft of Ch. IV-3)                    */
    double rotate_pitch_rad;  /* 10 deg                                   */
    double rotate_rate_radps; /* 3 deg/s                                  */
    double rotate_pitch_gain; /* d(delta_E)/d(theta) while a wheel is on the
                                 ground (2.0; project choice: Table 4.2's
                                 0.1 cannot lift the nose of a transport
                                 on its gear; airborne the table gain is
                                 used)                                   */
    double takeoff_thrust_max_ratio; /* thrust limit of the takeoff roll as
                                 a fraction of thrust_max_N (0.75: Ch.
                                 IV-3 "about 75 percent"; the Table 4.2
                                 rate law alone reaches ~100 % by 65 kt) */
    double climb_speed_ref_mps; /* the stabilizer is trimmed for a steady
                                   climb at rotate_pitch and this airspeed
                                   (160 kt, Fig. 4.8)                    */
    double end_height_m;      /* climb-out ends here (1500 ft)            */
    double takeoff_runway_m;  /* runway available from brake release;
                                 beyond it without liftoff: NO_LIFTOFF
                                 (3500 m)                                 */
} ws_scenario_spec;

WS_API void ws_scenario_spec_init(ws_scenario_spec *s, int32_t phase);

/* Standard deviations "from trim" (root mean square of the departure from
 * the trimmed value) over the frames within cell_radius_m of (x0, y0),
 * Fig. 5.24-5.25.  Angles rad, speeds m/s, gradients 1/s in the path
 * frame (x along track, z down). */
typedef struct ws_cell_sd {
    int32_t n_frames;
    int32_t reserved_;
    double theta_rad, phi_rad, psi_rad, beta_rad, alpha_rad;
    double thrust_ratio;      /* (F_T - F_trim) / F_trim                  */
    double sink_rate_mps;     /* Zdot - Zdot_trim                         */
    double dWx_dx_ps, dWx_dz_ps, dWz_dx_ps, dWz_dz_ps;
} ws_cell_sd;

typedef struct ws_scenario_results {
    uint32_t struct_size;     /* caller sets sizeof; checked             */
    int32_t phase;
    int32_t outcome;          /* primary flight, enum ws_outcome          */
    int32_t severity;         /* enum ws_severity (approach, classify=1)  */
    int32_t left_cone;        /* primary flight left the cone above 100 ft */
    int32_t ga15_outcome, ga20_outcome; /* go-around re-runs (or NONE)   */
    int32_t window_reached;   /* primary flight crossed the window plane  */
    int32_t window_met;       /* |dZ100| <= 12 ft and |dY100| <= 75 ft    */
    int32_t n_flights;        /* trajectories stored (1..3)               */
    int32_t reserved_;
    /* trim at the start (approach) or the climb reference (takeoff) */
    double trim_airspeed_mps, trim_alpha_rad, trim_theta_rad, trim_thrust_N;
    double trim_stabilizer_rad, trim_elevator_rad, trim_residual;
    /* CAT II window (Fig. 5.10-5.11, Tables 5.4-5.5), primary flight:
     * dZ height above the glide slope, dU airspeed minus trim airspeed,
     * dY right of the localizer, dV = dY/dt; at the along-track station
     * where the glide slope is at window_height_m (NaN if not reached). */
    double dZ100_m, dU100_mps, dY100_m, dV100_mps;
    double ga_time_s;         /* primary flight's cone exit (NaN if none) */
    double ga_height_m;
    /* N_S = (W_Z/Z) dW_X/dX along the primary flight, over the frames
     * from the start to the window that are above the window height
     * (Z floored at 1 m) */
    double ns_time_ratio1, ns_time_ratio2; /* shares of frames, 0..1      */
    double ns_max_abs_ps2;
    /* F-factor F = Wdot_X/g + W_ZE/V (along-track, W_ZE down +).  With
     * turbulence in the wind the peaks of F and N_S are set by the gust
     * resolution (node spacing, frame rate), not by the shear: use the
     * 1 km mean then (doc/scenarios.md) */
    double ffactor_peak;
    double ffactor_1km_peak;  /* largest mean of F over 1 km of track     */
    ws_cell_sd cell;
    /* end of the primary flight */
    double end_time_s, end_x_m, end_y_m; /* x from the touchdown (approach)
                                            or brake-release point, path
                                            frame */
    double end_height_m, end_sink_rate_mps;
    double min_height_m;      /* approach: lowest height of the flight;
                                 takeoff: lowest height above the runway
                                 (gear at rest) after first passing 50 ft
                                 (NaN if never)                          */
    double max_dz_m;          /* largest |height - glide slope| above the
                                 window (approach)                        */
    /* takeoff */
    double liftoff_distance_m, liftoff_airspeed_mps, liftoff_time_s;
    double thrust_ratio_hold; /* F_T / thrust_max_N when the thrust law
                                 stops (65 kt), or the roll's limit it
                                 then goes on to (see thrust_law_speed)  */
    double climb_angle_rad;   /* inertial flight-path angle, mean of the
                                 last 20 s                                 */
    double climb_rate_mps, climb_airspeed_mps, climb_theta_rad;
    double roll_max_offset_m; /* largest distance of a main wheel from the
                                 centreline on the wheels (takeoff; NaN
                                 for an approach).  Above the spec's
                                 runway_half_width_m the roll left the
                                 side of the runway: reported, not an
                                 outcome                                  */
} ws_scenario_results;

typedef struct ws_scenario ws_scenario;

/* Copies spec and aircraft; wind is borrowed (NULL = still air) and must
 * outlive the scenario.  Trims the aircraft (approach: at the start point
 * in the wind sampled there; takeoff: the climb-out reference) and checks
 * the spec.  Errors: WS_E_NULL, WS_E_VERSION (struct_size), WS_E_RANGE,
 * WS_E_OPTION, the trim's and the wind's errors.  A spec value out of its
 * range is named in err->message as "spec.<field> = <value> ..." (the
 * field's name in ws_scenario_spec), so a host can map it to its input. */
WS_API ws_status ws_scenario_create(const ws_scenario_spec *spec,
                                    const ws_aircraft *aircraft,
                                    const ws_wind *wind, ws_scenario **out,
                                    ws_error *err);
WS_API void ws_scenario_free(ws_scenario *sc);   /* NULL is a no-op */
/* Fly: the primary flight and, for an approach with classify = 1 that
 * left the cone, the 15 deg and (if that ends on the ground) 20 deg
 * go-around re-runs.  WS_OK when the flights ran to an outcome (whatever
 * it is); errors for misuse or memory, and one for a flight that cannot
 * start: WS_E_RANGE for a takeoff whose air speed at brake release is
 * under 1 mm/s (a tailwind equal to initial_speed_mps), with the reason
 * in ws_scenario_errmsg.  May be called again (runs afresh). */
WS_API ws_status ws_scenario_run(ws_scenario *sc);
WS_API ws_status ws_scenario_get_results(const ws_scenario *sc,
                                         ws_scenario_results *out);
/* Trajectory of flight i (0 primary, 1 go-around 15 deg, 2 20 deg):
 * row-major table of *n_rows x WS_TRAJ_NCOLS doubles, owned by the
 * scenario, valid until the next run or free.  NULL if not flown. */
enum ws_traj_col {
    WS_TRAJ_T = 0, WS_TRAJ_X_NED, WS_TRAJ_Y_NED, WS_TRAJ_Z_NED,
    WS_TRAJ_X_PATH,           /* along track from TD / brake release, m   */
    WS_TRAJ_Y_PATH,           /* right of track, m                        */
    WS_TRAJ_HEIGHT,           /* m                                        */
    WS_TRAJ_DZ,               /* height above the reference path, m       */
    WS_TRAJ_AIRSPEED, WS_TRAJ_GROUNDSPEED, WS_TRAJ_SINK_RATE,
    WS_TRAJ_ALPHA, WS_TRAJ_BETA, WS_TRAJ_PHI, WS_TRAJ_THETA, WS_TRAJ_PSI,
    WS_TRAJ_P, WS_TRAJ_Q, WS_TRAJ_R,
    WS_TRAJ_ELEVATOR, WS_TRAJ_AILERON, WS_TRAJ_RUDDER, WS_TRAJ_STABILIZER,
    WS_TRAJ_THRUST, WS_TRAJ_THRUST_CMD,
    WS_TRAJ_WIND_X, WS_TRAJ_WIND_Y, WS_TRAJ_WIND_Z, /* path frame, m/s:
                                    x tailwind +, z down +                */
    WS_TRAJ_FFACTOR, WS_TRAJ_NS,
    WS_TRAJ_MODE,             /* 0 approach or takeoff roll, 1 go-around,
                                 2 takeoff rotation and climb-out         */
    WS_TRAJ_NCOLS
};
WS_API const double *ws_scenario_trajectory(const ws_scenario *sc,
                                            int32_t flight,
                                            int32_t *n_rows);
/* Column name (static; "" if out of range), SI units in doc/scenarios.md */
WS_API const char *ws_traj_column_name(int32_t col);
/* Write flight i as CSV (header line of column names; numbers "%.10g"
 * with '.' as the decimal point whatever LC_NUMERIC is).  The file is
 * written to a temporary of its own ("<path>.tmp" or the next free
 * "<path>.N.tmp"; an existing one is never touched) and renamed: on
 * WS_E_IO no partial file is left and an existing file at path is
 * unchanged.  NetCDF needs a WITH_NETCDF
 * build (WS_E_UNSUPPORTED otherwise) and, like every NetCDF call, one
 * thread at a time (NetCDF-C is not thread-safe). */
WS_API ws_status ws_scenario_write_csv(const ws_scenario *sc, int32_t flight,
                                       const char *path, ws_error *err);
WS_API ws_status ws_scenario_write_netcdf(const ws_scenario *sc,
                                          int32_t flight, const char *path,
                                          ws_error *err);
/* Message for the last failure on this scenario ("" if none). */
WS_API const char *ws_scenario_errmsg(const ws_scenario *sc);
/* ==== END SCENARIO SECTION ============================================ */

/* ==== BEGIN STUDY SECTION (Chapter V studies, parallel sweeps) ========
 * Parallel sweeps: run many independent scenarios (ws_scenario_create +
 * ws_scenario_run + ws_scenario_get_results) on a pool of POSIX threads.
 * Each worker thread makes its own ws_scenario handle per job (one handle
 * per thread at any time, freed before the next job); aircraft and winds
 * are only read (a ws_wind is immutable and thread-shareable, see THREADS
 * above), so several jobs may point at the same ones.  There is no shared
 * mutable state besides the job counter: job i's results depend only on
 * jobs[i], never on the thread count or the order in which the threads
 * take the jobs, so a sweep is bit-for-bit the same with 1 or N threads.
 * The Chapter V studies that use it are the ws-study tool (tools/ws-study.c,
 * doc/validation.md).  The library needs -lpthread (windshear.pc lists it
 * in Libs.private).
 * ---------------------------------------------------------------------- */
typedef struct ws_sweep_job {
    uint32_t struct_size;         /* set by ws_sweep_job_init; must equal
                                     sizeof (else WS_E_VERSION for the job) */
    int32_t reserved_;
    ws_scenario_spec spec;        /* the flight; copied by the worker     */
    const ws_aircraft *aircraft;  /* borrowed, read only; NULL is
                                     WS_E_NULL for this job              */
    const ws_wind *wind;          /* borrowed, immutable; NULL = still air */
    void *user_data;              /* handed to the on_done callback       */
} ws_sweep_job;

/* Zero *job, set struct_size and ws_scenario_spec_init(&job->spec, phase). */
WS_API void ws_sweep_job_init(ws_sweep_job *job, int32_t phase);

/* Optional per-job hook, called in the worker thread right after job
 * `index` ran successfully, while its scenario still exists: the host may
 * read trajectories (ws_scenario_trajectory) or write files.  It must only
 * touch data of this index (it runs concurrently with other jobs' hooks).
 * Return 0; non-zero makes the job's status WS_E_CALLBACK. */
typedef int (*ws_sweep_done_fn)(void *user_data, int32_t index,
                                const ws_scenario *sc,
                                const ws_scenario_results *results);

/* Run jobs[0..n-1] on n_threads threads (<= 0: ws_sweep_default_threads();
 * never more threads than jobs; at most 256).  For every i:
 *   status_out[i]  WS_OK, or the error of ws_scenario_create/run (a bad
 *                  spec, WS_E_NULL aircraft, WS_E_VERSION struct_size,
 *                  WS_E_CALLBACK from on_done); a failing job does not
 *                  disturb the others;
 *   out[i]         the results (struct_size set by the sweep); on a failed
 *                  job zero with struct_size and phase set, outcome NONE
 *                  (except after WS_E_CALLBACK from on_done: the flight
 *                  itself was valid and its results are kept);
 *   job_errors[i]  (array may be NULL) the message of a failed job; for a
 *                  job that ran but one of whose flights ended in
 *                  WS_OUTCOME_FAILED, code 0 and the reason (the
 *                  scenario's message); else code 0 and "".
 * on_done may be NULL.  Returns WS_OK when every job was attempted
 * (whatever their statuses), WS_E_NULL (jobs, out or status_out NULL with
 * n > 0), WS_E_RANGE (n < 0), WS_E_NOMEM (no mutex).  The calling thread
 * is one of the workers; if some threads cannot be started the others take
 * their jobs (same results, slower).  err may be NULL. */
WS_API ws_status ws_sweep_run(const ws_sweep_job *jobs, int32_t n,
                              int32_t n_threads, ws_sweep_done_fn on_done,
                              ws_scenario_results *out, ws_status *status_out,
                              ws_error *job_errors, ws_error *err);

/* Online processors (sysconf), at least 1: the default pool size. */
WS_API int32_t ws_sweep_default_threads(void);
/* ==== END STUDY SECTION =============================================== */

#ifdef __cplusplus
}
#endif
#endif /* WINDSHEAR_H */
