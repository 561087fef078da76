/*
 * ws_internal.h -- declarations shared between the library's source files.
 * Not installed.  Internal cross-file names are ws__<module>_<verb>.
 */
#ifndef WS_INTERNAL_H
#define WS_INTERNAL_H

#include "windshear.h"

#include <math.h>
#include <stdarg.h>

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
WS_HIDDEN int ws__all_finite(const double *v, int n);

/* ---- wind fields (ws_wind.c) ---------------------------------------- */
/* A wind kind supplies a sample function and a destructor for its private
 * data.  sample returns WS_OK or a negative ws_status and must not change
 * *out on failure.  It must be pure (no mutation of impl): a ws_wind is
 * shared between threads. */
typedef ws_status (*ws__wind_sample_fn)(const void *impl, double t_s,
                                        const double pos_ned_m[3],
                                        ws_wind_sample *out);
typedef void (*ws__wind_destroy_fn)(void *impl);

struct ws_wind {
    const char *kind;            /* static string */
    ws__wind_sample_fn sample;
    ws__wind_destroy_fn destroy; /* may be NULL */
    void *impl;
};

/* Allocate a ws_wind around impl (ownership of impl passes to the wind,
 * also on failure, where destroy(impl) is called). */
WS_HIDDEN ws_status ws__wind_new(const char *kind, ws__wind_sample_fn sample,
                                 ws__wind_destroy_fn destroy, void *impl,
                                 ws_wind **out, ws_error *err);

/* ---- small linear algebra (ws_math.c) ------------------------------- */
WS_HIDDEN void ws__mat3_vec(const double m[9], const double v[3],
                            double out[3]);
WS_HIDDEN void ws__mat3t_vec(const double m[9], const double v[3],
                             double out[3]);
WS_HIDDEN void ws__cross(const double a[3], const double b[3],
                         double out[3]);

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
    double zt2inv;              /* 1 / taper^2, 0 = no taper             */
    int32_t has_env;
    double t0, t1, t2, t3;      /* envelope times                        */
} ws__mb_cell;

WS_HIDDEN ws_status ws__mb_prepare(const ws_microburst_cell *c, int det,
                                   ws__mb_cell *out, ws_error *err);
/* Add the cell's wind, gradient and dW/dt at (t, pos) to *acc.  Returns
 * WS_OK or WS_E_BELOW_GROUND (acc then partly updated: use a scratch). */
WS_HIDDEN ws_status ws__mb_add(const ws__mb_cell *c, int det, double t_s,
                               const double pos_ned_m[3],
                               ws_wind_sample *acc);
WS_HIDDEN double ws__det_exp(double x);
WS_HIDDEN double ws__det_log(double x);
/* A microburst wind over prepared cells (copied). */
WS_HIDDEN ws_status ws__mb_wind_new(const ws__mb_cell *cells, int32_t n,
                                    const double ambient_ned_mps[3], int det,
                                    ws_wind **out, ws_error *err);

#endif /* WS_INTERNAL_H */
