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
    float *uvw;    /* nt * nnode * 3 */
    float *dbz;    /* nt * nnode, or NULL */
};

/* Validate a descriptor (struct_size, dims >= 2, nt >= 1, finite origin,
 * spacing > 0, name NUL-terminated, enums) and compute nnode with overflow
 * checks.  Used by ws_grid_create and the loader. */
WS_HIDDEN ws_status ws__grid_check_desc(const ws_grid_desc *d, size_t *nnode,
                                        ws_error *err);
/* Allocate a zero-filled grid for a checked descriptor and times (times
 * are validated: finite, strictly increasing). */
WS_HIDDEN ws_status ws__grid_alloc(const ws_grid_desc *d,
                                   const double *times_s, ws_grid **out,
                                   ws_error *err);
/* CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320, init and final
 * xor 0xFFFFFFFF) of n bytes: the grid file checksum. */
WS_HIDDEN uint32_t ws__crc32(const void *data, size_t n);

#endif /* WS_INTERNAL_H */
