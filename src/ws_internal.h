/*
 * ws_internal.h -- declarations shared between the library's source files.
 * Not installed.  Internal cross-file names are ws__<module>_<verb>.
 */
#ifndef WS_INTERNAL_H
#define WS_INTERNAL_H

#include "windshear.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>

#define WS_PI 3.14159265358979323846
#define WS_G0 9.80665

#if defined(__GNUC__) && __GNUC__ >= 4
#define WS_HIDDEN __attribute__((visibility("hidden")))
#else
#define WS_HIDDEN
#endif

#if defined(__GNUC__)
#define WS_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define WS_PRINTF(a, b)
#endif

/* ---- errors (ws_status.c) ------------------------------------------- */
/* Fill err (may be NULL) with code and a formatted message; returns code. */
WS_HIDDEN ws_status ws__error(ws_error *err, ws_status code, const char *fmt,
                              ...) WS_PRINTF(3, 4);
WS_HIDDEN ws_status ws__verror(ws_error *err, ws_status code, const char *fmt,
                               va_list ap);
/* 1 if all n values are finite.  x * 0 is 0 for finite x and NaN for
 * NaN or Inf, so one sum tells; inline because it guards the hot path,
 * and four partial sums so the additions do not wait on each other. */
static inline int ws__all_finite(const double *v, int n)
{
    double a0 = 0.0, a1 = 0.0, a2 = 0.0, a3 = 0.0;
    int i;
    for (i = 0; i + 4 <= n; i += 4) {
        a0 += v[i] * 0.0;
        a1 += v[i + 1] * 0.0;
        a2 += v[i + 2] * 0.0;
        a3 += v[i + 3] * 0.0;
    }
    for (; i < n; i++)
        a0 += v[i] * 0.0;
    a0 += a1 + (a2 + a3);
    return a0 == a0;
}

/* ---- wind fields (ws_wind.c) ---------------------------------------- */
/* A wind kind supplies a sample function and a destructor for its private
 * data.  sample returns WS_OK or a negative ws_status; on failure it may
 * leave *out partly written, so every caller samples into a local that it
 * drops then (the public ws_wind_sample_at copies only a good sample out):
 * writing in place saves a 120-byte copy per sample on the hot path.  It
 * must be pure (no mutation of impl): a ws_wind is shared between
 * threads. */
typedef ws_status (*ws__wind_sample_fn)(const void *impl, double t_s,
                                        const double pos_ned_m[3],
                                        ws_wind_sample *out);
typedef void (*ws__wind_destroy_fn)(void *impl);

struct ws_wind {
    const char *kind;            /* static string */
    ws__wind_sample_fn sample;
    ws__wind_destroy_fn destroy; /* may be NULL */
    void *impl;
    int zero_mean;               /* 1: turbulence, whose mean is zero:
                                    ws_wind_sample_mean_at leaves it out */
};

/* ws_wind_sample_at without its copy: out may be partly written on
 * failure.  For the equations of motion, which sample into locals; inline,
 * since they call it at every evaluation. */
static inline ws_status ws__wind_sample_into(const ws_wind *wind, double t_s,
                                             const double pos_ned_m[3],
                                             ws_wind_sample *out)
{
    if (!isfinite(t_s) || !ws__all_finite(pos_ned_m, 3))
        return WS_E_NONFINITE;
    return wind->sample(wind->impl, t_s, pos_ned_m, out);
}

/* Allocate a ws_wind around impl (ownership of impl passes to the wind,
 * also on failure, where destroy(impl) is called). */
WS_HIDDEN ws_status ws__wind_new(const char *kind, ws__wind_sample_fn sample,
                                 ws__wind_destroy_fn destroy, void *impl,
                                 ws_wind **out, ws_error *err);

/* ---- writing files (ws_file.c) ------------------------------------- */
/* Writers write a temporary file beside path, one they created
 * exclusively (ws__tmp_create: the first free name of "<path>.tmp",
 * "<path>.1.tmp", ... "<path>.<WS__TMP_TRIES-1>.tmp"; a name that exists
 * is skipped, never touched), then ws__file_replace: a failed write
 * leaves path as it was and every other file too. */
#define WS__TMP_TRIES 100
/* Candidate k of those names, malloc'd (NULL: no memory): k = 0
 * "<path>.tmp", k >= 1 "<path>.<k>.tmp".  ws__tmp_path is candidate 0. */
WS_HIDDEN char *ws__tmp_name(const char *path, int k);
WS_HIDDEN char *ws__tmp_path(const char *path);
/* 1 if name exists as anything (a dangling symlink too, where lstat is
 * available), without opening it. */
WS_HIDDEN int ws__file_exists(const char *name);
/* Create name exclusively (failing if it exists); ctx is the caller's.
 * Returns WS_OK (created), WS__TMP_TAKEN (it exists: try the next name)
 * or a negative ws_status, err already set (no other name would help). */
#define WS__TMP_TAKEN 1
typedef int (*ws__tmp_create_fn)(const char *name, void *ctx,
                                 ws_error *err);
/* Try the names in turn, skipping existing ones, until create makes one:
 * WS_OK with *tmp the malloc'd name created (the caller renames or
 * removes it and frees the string); else *tmp = NULL and WS_E_NOMEM,
 * create's error, or WS_E_IO naming path when every name is taken. */
WS_HIDDEN ws_status ws__tmp_create(const char *path, ws__tmp_create_fn create,
                                   void *ctx, char **tmp, ws_error *err);
/* ws__tmp_create with fopen(name, mode); mode must create exclusively
 * ("wbx", "wx").  WS_OK: *fp open on the new file *tmp.  Else *fp and
 * *tmp NULL and WS_E_IO "cannot open '<path>' for writing", WS_E_NOMEM. */
WS_HIDDEN ws_status ws__tmp_fopen(const char *path, const char *mode,
                                  FILE **fp, char **tmp, ws_error *err);
/* write_ok: rename tmp over path (WS_E_IO if that fails); else remove tmp
 * and return WS_E_IO "error writing".  tmp is removed on every failure;
 * it must be a temporary the caller created (ws__tmp_create). */
WS_HIDDEN ws_status ws__file_replace(const char *tmp, const char *path,
                                     int write_ok, ws_error *err);
/* The whole of buf (size bytes) to path that way: ws__tmp_fopen, then
 * ws__file_replace.  WS_E_IO (cannot open, short write), WS_E_NOMEM. */
WS_HIDDEN ws_status ws__file_write(const char *path, const void *buf,
                                   size_t size, ws_error *err);
/* Read stream f to its end into a malloc'd buffer (*out, *len bytes; the
 * caller frees it), the nlead bytes at lead (already read from f) first.
 * hint: the expected total, where a header declares one (the first
 * allocation; capped, and the buffer doubles beyond it).  No fseek/ftell:
 * works for files over 2 GiB where long is 32-bit, and for pipes.
 * WS_E_RANGE: more than max bytes in all (*len is then a count past max,
 * not the file's length); WS_E_IO: a read error (ferror: a directory reads
 * as one on Linux); WS_E_NOMEM.  *out is NULL on every failure. */
WS_HIDDEN ws_status ws__read_stream(FILE *f, const void *lead, size_t nlead,
                                    size_t max, size_t hint,
                                    unsigned char **out, size_t *len);
/* "%.<digits>g" of v into buf with '.' as the decimal point whatever the
 * host's LC_NUMERIC: the locale's decimal point string, possibly several
 * bytes, is replaced by '.' (%g never groups digits, so the point is the
 * only locale-dependent part; the readers are locale-free too).  Never
 * calls setlocale.  Returns the length, or -1 if it does not fit. */
WS_HIDDEN int ws__fmt_double(char *buf, size_t cap, int digits, double v);

/* An angle brought into [-pi, pi] (headings, heading errors).  The
 * loops are for the usual case (a step or two, bit-identical to before);
 * a large angle goes through remainder() first, since subtracting 2 pi
 * from 1e15 changes nothing and the loop would never end. */
static inline double ws__wrap_pi(double a)
{
    if (!(fabs(a) < 64.0 * WS_PI))
        a = remainder(a, 2.0 * WS_PI); /* NaN for Inf: the loops end */
    while (a > WS_PI)
        a -= 2.0 * WS_PI;
    while (a < -WS_PI)
        a += 2.0 * WS_PI;
    return a;
}

/* ---- small linear algebra ------------------------------------------ */
/* Row-major 3x3 helpers.  Inline: the equations of motion call them a
 * dozen times per evaluation (they were 11 % of an RK4 step as calls).
 * out may alias v (the results are formed before they are stored). */
static inline void ws__mat3_vec(const double m[9], const double v[3],
                                double out[3])
{
    double a = m[0] * v[0] + m[1] * v[1] + m[2] * v[2];
    double b = m[3] * v[0] + m[4] * v[1] + m[5] * v[2];
    double c = m[6] * v[0] + m[7] * v[1] + m[8] * v[2];
    out[0] = a;
    out[1] = b;
    out[2] = c;
}

/* out = m^T v */
static inline void ws__mat3t_vec(const double m[9], const double v[3],
                                 double out[3])
{
    double a = m[0] * v[0] + m[3] * v[1] + m[6] * v[2];
    double b = m[1] * v[0] + m[4] * v[1] + m[7] * v[2];
    double c = m[2] * v[0] + m[5] * v[1] + m[8] * v[2];
    out[0] = a;
    out[1] = b;
    out[2] = c;
}

/* out = a x b (out may alias a or b) */
static inline void ws__cross(const double a[3], const double b[3],
                             double out[3])
{
    double x = a[1] * b[2] - a[2] * b[1];
    double y = a[2] * b[0] - a[0] * b[2];
    double z = a[0] * b[1] - a[1] * b[0];
    out[0] = x;
    out[1] = y;
    out[2] = z;
}

/* ---- attitude (ws_math.c) ------------------------------------------- */
/* Sines and cosines of the Euler angles (phi, theta, psi): what L_BE
 * (Eq. 2.4) and the Euler kinematics (Eq. 2.8) are made of. */
typedef struct ws__trig {
    double s[3], c[3];
} ws__trig;

WS_HIDDEN void ws__trig_of(const double euler_rad[3], ws__trig *tr);
/* The trig of euler_rad = (base angles) + d from base's, by the angle-sum
 * formulas and a Taylor series of d: an RK4 stage moves the angles by a
 * small d, and this costs a fraction of three sin/cos calls.  An element
 * with |d| > 1/8 rad (or NaN) falls back to sin/cos of euler_rad. */
WS_HIDDEN void ws__trig_advance(const ws__trig *base,
                                const double euler_rad[3], const double d[3],
                                ws__trig *out);
/* L_BE from the sines and cosines (inline: every evaluation builds it).
 * Eq. 2.4 with the scan's row 3, column 2 corrected to
 * c(ph)s(th)s(ps) - s(ph)c(ps). */
static inline void ws__dcm_from_trig(const ws__trig *tr, double L[9])
{
    double sph = tr->s[0], cph = tr->c[0];
    double sth = tr->s[1], cth = tr->c[1];
    double sps = tr->s[2], cps = tr->c[2];
    L[0] = cth * cps;
    L[1] = cth * sps;
    L[2] = -sth;
    L[3] = sph * sth * cps - cph * sps;
    L[4] = sph * sth * sps + cph * cps;
    L[5] = sph * cth;
    L[6] = cph * sth * cps + sph * sps;
    L[7] = cph * sth * sps - sph * cps;
    L[8] = cph * cth;
}

/* ---- standard atmosphere (ws_atmos.c) ------------------------------ */
/* Density of ws_atmosphere_isa tabulated every 50 m from -500 to 11000 m
 * MSL, with its exact derivative, for cubic Hermite interpolation: the
 * equations of motion read density at every evaluation and pow() was a
 * tenth of one.  Relative error 5.4e-13 at most, tested < 1e-12
 * (tests/test_atmos.c; doc/theory.md section 6). */
#define WS_ISA_TAB_N 231
typedef struct ws__isa_table {
    double rho[WS_ISA_TAB_N];      /* kg/m^3 at -500 + 50 i m MSL */
    double drho[WS_ISA_TAB_N];     /* d rho / d h, kg/m^4         */
} ws__isa_table;

WS_HIDDEN void ws__isa_table_init(ws__isa_table *t);
/* WS_E_NONFINITE or WS_E_RANGE (outside -500 .. 11000 m) as
 * ws_atmosphere_isa; *rho untouched then. */
WS_HIDDEN ws_status ws__isa_table_rho(const ws__isa_table *t,
                                      double alt_msl_m, double *rho);

/* ---- gridded winds (ws_grid.c, ws_grid_io.c, ws_grid_interp.c) ------ */
/* In memory every snapshot is float32 (Q16 files are dequantised on load).
 * u, v, w are interleaved per node so that one interpolation touches few
 * cache lines: uvw[((size_t)it * nnode + node) * 3 + c], c = 0 u, 1 v, 2 w
 * (site ENU, w up, m/s), node = ix + nx * (iy + ny * iz).  dbz is
 * [it * nnode + node] or NULL when the grid has no reflectivity. */
struct ws_grid {
    ws_grid_desc desc;
    size_t nnode;  /* nx * ny * nz */
    double *times; /* nt snapshot times, s, strictly increasing */
    float *uvw;    /* nt * nnode * 3, plus one pad float (= 0) */
    float *dbz;    /* nt * nnode, or NULL */
};

/* Validate a descriptor (struct_size, dims >= 2, nt >= 1, finite origin,
 * spacing > 0, name NUL-terminated, enums) and compute nnode with overflow
 * checks.  Used by ws_grid_create and the loader. */
WS_HIDDEN ws_status ws__grid_check_desc(const ws_grid_desc *d, size_t *nnode,
                                        ws_error *err);
/* Snapshot times, checked snapshot by snapshot: t[k] finite, greater
 * than t[k-1], and the interval and its inverse finite (Eq. 4.4-4.5 divide
 * by it).  The first defect is reported.  Used by ws__grid_alloc and the
 * loader (which must report it before the Q16 parameters). */
WS_HIDDEN ws_status ws__grid_check_times(const double *times_s, int32_t nt,
                                         ws_error *err);
/* Allocate a grid for a descriptor (checked here) and times (checked with
 * ws__grid_check_times); values are zero-filled if zero != 0, else left
 * for the caller to fill. */
WS_HIDDEN ws_status ws__grid_alloc(const ws_grid_desc *d,
                                   const double *times_s, int zero,
                                   ws_grid **out, ws_error *err);
/* CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320, init and final
 * xor 0xFFFFFFFF) of n bytes: the grid file checksum. */
WS_HIDDEN uint32_t ws__crc32(const void *data, size_t n);

/* ---- analytic microbursts (ws_microburst.c; used by ws_jaws.c) -------
 * A prepared cell: everything derived from a ws_microburst_cell once.
 * det != 0 selects the deterministic exp/log below instead of libm, so the
 * synthetic data set is bit-for-bit reproducible on any IEEE-754 machine
 * (basic operations only, round to nearest, no x87 excess precision). */
typedef struct ws__mb_cell {
    int32_t model;
    double cn, ce, zg;          /* centre N, E at t_ref; ground Z_E      */
    double vn, ve, t_ref;       /* drift, F_E m/s                        */
    double ca, sa;              /* major axis unit vector (N, E)         */
    double sa_, sb_;            /* stretch a, b                          */
    double lambda;              /* 1/s                                   */
    double r2inv;               /* 1 / R^2 (OB) or 1 / rp^2 (Vicroy)     */
    double zs, eps;             /* OB z*, eps                            */
    double zm, alpha, c1, c2;   /* Vicroy                                */
    double cut_sigma;           /* Vicroy: (r/rp)^2 beyond which the cell
                                   is below 1e-35 of its scale: skipped */
    double zt2inv;              /* 1 / taper^2, 0 = no taper             */
    double gsub;                /* subtracted from G(z) (ws__mb_raise_ground) */
    double zfloor;              /* largest Z_E accepted (the ground)     */
    int32_t has_env;
    double t0, t1, t2, t3;      /* envelope times                        */
} ws__mb_cell;

WS_HIDDEN ws_status ws__mb_prepare(const ws_microburst_cell *c, int det,
                                   ws__mb_cell *out, ws_error *err);
/* Add the cell's wind, gradient and dW/dt at (t, pos) to *acc.  Returns
 * WS_OK or WS_E_BELOW_GROUND (acc untouched). */
WS_HIDDEN ws_status ws__mb_add(const ws__mb_cell *c, int det, double t_s,
                               const double pos_ned_m[3],
                               ws_wind_sample *acc);
/* Put the cell's ground at F_E Z_E = ground_ned_z above its model
 * ground (ground_ned_z < zg): G(z) -> G(z) - G(z_g), a constant change of
 * the stream function, so continuity stays exact, the horizontal wind is
 * unchanged and w = 0 on the new ground; queries below it are
 * WS_E_BELOW_GROUND.  Used by the JAWS-like synthesis: radar syntheses
 * put the lowest-scan outflow at z = 0 and integrate w up from w = 0. */
WS_HIDDEN void ws__mb_raise_ground(ws__mb_cell *c, int det,
                                   double ground_ned_z);
WS_HIDDEN double ws__det_exp(double x);
WS_HIDDEN double ws__det_log(double x);
/* A microburst wind over prepared cells (copied). */
WS_HIDDEN ws_status ws__mb_wind_new(const ws__mb_cell *cells, int32_t n,
                                    const double ambient_ned_mps[3], int det,
                                    ws_wind **out, ws_error *err);

/* ---- NetCDF tables (ws_netcdf.c; ws_netcdf_stub.c without NetCDF) ---
 * Write a table of nrows x ncols doubles (row-major: data[r * ncols + c])
 * as a NetCDF file: one unlimited dimension "row", one double variable
 * per column named names[c] (a valid NetCDF name; duplicates are
 * WS_E_INVALID) with a "units" attribute units[c] (units, or any units[c],
 * may be NULL), global attributes Conventions, title (if not NULL) and
 * source.  Written to an exclusive temporary (ws__tmp_create) and
 * renamed, so a failed write leaves path and every other file untouched.
 * WS_E_UNSUPPORTED in a build without NetCDF.  For trajectory output of
 * the scenarios. */
WS_HIDDEN ws_status ws__netcdf_write_table(const char *path, int32_t ncols,
                                           const char *const *names,
                                           const char *const *units,
                                           const double *data /* row-major nrows x ncols */,
                                           int32_t nrows, const char *title,
                                           ws_error *err);

/* ---- aircraft files, trim, modes (helper A: ws_aircraft_file.c,
 *      ws_aircraft_builtin.c, ws_trim.c, ws_modes.c) ------------------- */
/* Line source for the aircraft-file parser: sets *line and *len (the line may
 * end in '\n') and returns 1, or returns 0 at the end. */
typedef int (*ws__line_fn)(void *ctx, const char **line, size_t *len);
/* Parse an aircraft file given line by line; origin names it in messages.
 * *out is written only on success. */
WS_HIDDEN ws_status ws__aircraft_parse_iter(ws__line_fn next, void *ctx,
                                            const char *origin,
                                            ws_aircraft *out, ws_error *err);
/* The embedded text of a built-in aircraft (lines with their '\n'), or
 * NULL for an unknown name. */
WS_HIDDEN const char *const *ws__aircraft_builtin_lines(const char *name,
                                                        size_t *n_lines);
/* Eigenvalues of a real n x n matrix (row-major, n <= WS__EIG_NMAX; a is
 * overwritten) by balancing, Hessenberg reduction and shifted QR.
 * Returns 0, or -1 if n is out of range or QR did not converge. */
#define WS__EIG_NMAX 16
WS_HIDDEN int ws__eig_real(int n, double *a, double *wr, double *wi);

/* ---- AVX2+FMA kernels ------------------------------------------------ */
/* 1 if the kernel is compiled in and this CPU runs it (asked anew on each
 * call: no cached state); the grid wind and the spatial field choose it
 * when they are created (ws_grid_interp.c, ws_turb_field.c). */
WS_HIDDEN int ws__grid_avx2(void);
WS_HIDDEN int ws__turb_field_avx2(void);
/* the CPU has AVX2 and FMA (GCC/clang on x86-64; else 0), ws_math.c */
WS_HIDDEN int ws__cpu_avx2_fma(void);

/* ---- spatial turbulence (ws_turb_field.c) --------------------------- */
/* Tests only: use the AVX2 kernel (on = 1, if the CPU has it; the default)
 * or the portable one.  Not to be called while the wind is sampled. */
WS_HIDDEN ws_status ws__turb_field_use_simd(ws_wind *wind, int on);

/* ---- names (ws_control.c) ------------------------------------------ */
/* 1 if name starts with prefix, ASCII case-insensitive: the aircraft-name
 * matching of Table 4.2 ("pa-to" and "PA" are the PA). */
WS_HIDDEN int ws__prefix_ci(const char *name, const char *prefix);

/* ---- trim (ws_trim.c) ----------------------------------------------- */
/* ws_trim; any_thrust = 1 also accepts a trim outside the engine's
 * thrust_min..thrust_max.  For reference trims whose thrust is never
 * flown (the takeoff's stabilizer setting for the climb-out). */
WS_HIDDEN ws_status ws__trim(const ws_aircraft *ac, const ws_sim_config *cfg,
                             const ws_trim_spec *spec, ws_trim_result *out,
                             ws_error *err, int any_thrust);

/* ---- sims (ws_sim.c) ------------------------------------------------ */
/* The force model's own parameters changed between steps (e.g. the
 * takeoff's nose-wheel steering): CVODE's history is stale, Case B's is
 * not.  NULL is a no-op. */
WS_HIDDEN void ws__sim_force_changed(ws_sim *s);

#endif /* WS_INTERNAL_H */
