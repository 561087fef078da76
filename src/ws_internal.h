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

#endif /* WS_INTERNAL_H */
