/*
 * ws_grid.c -- storage of gridded winds: descriptor validation, creation,
 * per-variable copy in and out.  The file format lives in ws_grid_io.c, the
 * wind made from a grid (interpolation, policies) in ws_grid_interp.c.
 *
 * Grid data are meteorological (site east-north-up, w positive up, m/s);
 * the conversion to F_E (north-east-down) happens only in ws_grid_interp.c.
 */
#include "ws_internal.h"

#include <stdlib.h>
#include <string.h>

void ws_grid_desc_init(ws_grid_desc *d)
{
    if (!d)
        return;
    memset(d, 0, sizeof *d);
    d->struct_size = (uint32_t)sizeof *d;
    d->storage = WS_STORE_F32;
}

ws_status ws__grid_check_desc(const ws_grid_desc *d, size_t *nnode,
                              ws_error *err)
{
    const int32_t n[3] = {d->nx, d->ny, d->nz};
    const char axis[3] = {'x', 'y', 'z'};
    uint64_t nodes = 1, nvar, total;
    int k;

    if (d->struct_size != sizeof *d)
        return ws__error(err, WS_E_VERSION,
                         "ws_grid_desc.struct_size is %u, this library "
                         "expects %u (call ws_grid_desc_init)",
                         (unsigned)d->struct_size, (unsigned)sizeof *d);
    for (k = 0; k < 3; k++) {
        if (n[k] < 2)
            return ws__error(err, WS_E_RANGE,
                             "n%c = %ld: a grid needs at least 2 nodes per "
                             "axis",
                             axis[k], (long)n[k]);
        /* checked before the product: 2^40 nodes times an axis of up
         * to 2^31 would wrap a uint64_t (to 0 for 2^20 x 2^20 x 2^24) */
        if ((uint64_t)n[k] > (((uint64_t)1 << 40) / nodes))
            return ws__error(err, WS_E_RANGE,
                             "grid node count overflows (more than 2^40 "
                             "nodes)");
        nodes *= (uint64_t)n[k];
    }
    if (d->nt < 1)
        return ws__error(err, WS_E_RANGE, "nt = %ld: need at least one "
                         "snapshot", (long)d->nt);
    if (d->has_reflectivity != 0 && d->has_reflectivity != 1)
        return ws__error(err, WS_E_OPTION, "has_reflectivity = %ld, not 0 "
                         "or 1", (long)d->has_reflectivity);
    if (d->storage != WS_STORE_F32 && d->storage != WS_STORE_Q16)
        return ws__error(err, WS_E_OPTION, "storage = %ld is not a "
                         "ws_grid_storage", (long)d->storage);
    if (!ws__all_finite(d->origin_m, 3))
        return ws__error(err, WS_E_NONFINITE, "grid origin is not finite");
    if (!ws__all_finite(d->spacing_m, 3))
        return ws__error(err, WS_E_NONFINITE, "grid spacing is not finite");
    for (k = 0; k < 3; k++)
        if (!(d->spacing_m[k] > 0.0))
            return ws__error(err, WS_E_RANGE,
                             "spacing d%c = %g m must be > 0", axis[k],
                             d->spacing_m[k]);
    /* The extent, the far corner and 1/spacing must be finite too, or
     * box tests and node indices overflow. */
    for (k = 0; k < 3; k++)
        if (!isfinite(d->spacing_m[k] * (n[k] - 1)) ||
            !isfinite(d->origin_m[k] + d->spacing_m[k] * (n[k] - 1)) ||
            !isfinite(1.0 / d->spacing_m[k]))
            return ws__error(err, WS_E_RANGE, "grid extent along %c is not "
                             "finite", axis[k]);
    if (!memchr(d->name, '\0', sizeof d->name))
        return ws__error(err, WS_E_INVALID, "grid name is not "
                         "NUL-terminated within %u bytes",
                         (unsigned)sizeof d->name);
    /* Every array must be addressable with size_t: nodes * nt * 4 floats. */
    nvar = (uint64_t)(3 + d->has_reflectivity);
    total = nodes * (uint64_t)d->nt; /* <= 2^40 * 2^31 < 2^71: check */
    if ((uint64_t)d->nt > (((uint64_t)1 << 62) / nodes) ||
        total > (uint64_t)(SIZE_MAX / (sizeof(float) * nvar)))
        return ws__error(err, WS_E_RANGE,
                         "grid size overflows: %lu nodes x %ld snapshots",
                         (unsigned long)nodes, (long)d->nt);
    *nnode = (size_t)nodes;
    return WS_OK;
}

void ws_grid_free(ws_grid *g)
{
    if (!g)
        return;
    free(g->times);
    free(g->uvw);
    free(g->dbz);
    free(g);
}

ws_status ws__grid_check_times(const double *times_s, int32_t nt,
                                ws_error *err)
{
    int32_t it;
    for (it = 0; it < nt; it++) {
        if (!isfinite(times_s[it]))
            return ws__error(err, WS_E_NONFINITE,
                             "snapshot time %ld is not finite", (long)it);
        if (it > 0 && !(times_s[it] > times_s[it - 1]))
            return ws__error(err, WS_E_RANGE,
                             "snapshot times not strictly increasing: "
                             "t[%ld] = %.17g s after t[%ld] = %.17g s",
                             (long)it, times_s[it], (long)(it - 1),
                             times_s[it - 1]);
        /* Eq. 4.4-4.5 divide by the interval: it and its inverse must be
         * finite (no overflowing or subnormal intervals). */
        if (it > 0 && (!isfinite(times_s[it] - times_s[it - 1]) ||
                       !isfinite(1.0 / (times_s[it] - times_s[it - 1]))))
            return ws__error(err, WS_E_RANGE,
                             "snapshot interval t[%ld] - t[%ld] is not "
                             "representable (overflows or is subnormal)",
                             (long)it, (long)(it - 1));
    }
    return WS_OK;
}

ws_status ws__grid_alloc(const ws_grid_desc *d, const double *times_s,
                         int zero, ws_grid **out, ws_error *err)
{
    ws_grid *g;
    size_t nnode = 0, nt;
    ws_status rc = ws__grid_check_desc(d, &nnode, err);
    if (rc != WS_OK)
        return rc;
    if ((rc = ws__grid_check_times(times_s, d->nt, err)) != WS_OK)
        return rc;
    nt = (size_t)d->nt;
    g = calloc(1, sizeof *g);
    if (!g)
        return ws__error(err, WS_E_NOMEM, "out of memory for grid");
    g->desc = *d;
    g->nnode = nnode;
    g->times = malloc(nt * sizeof *g->times);
    /* the loader overwrites every value, so it skips the zero fill */
    /* One float of padding after the last node: the AVX2 path of
     * ws_grid_interp.c loads 4 floats (u, v, w and the next node's u) per
     * node; the pad keeps the last node's load in bounds. */
    g->uvw = zero ? calloc(nt * nnode * 3 + 1, sizeof *g->uvw)
                  : malloc((nt * nnode * 3 + 1) * sizeof *g->uvw);
    if (d->has_reflectivity)
        g->dbz = zero ? calloc(nt * nnode, sizeof *g->dbz)
                      : malloc(nt * nnode * sizeof *g->dbz);
    if (!g->times || !g->uvw || (d->has_reflectivity && !g->dbz)) {
        ws_grid_free(g);
        return ws__error(err, WS_E_NOMEM,
                         "out of memory for a %lu-node x %lu-snapshot grid",
                         (unsigned long)nnode, (unsigned long)nt);
    }
    memcpy(g->times, times_s, nt * sizeof *g->times);
    g->uvw[nt * nnode * 3] = 0.0f; /* the pad */
    *out = g;
    return WS_OK;
}

ws_status ws_grid_create(const ws_grid_desc *d, const double *times_s,
                         ws_grid **out, ws_error *err)
{
    if (!out)
        return ws__error(err, WS_E_NULL, "output pointer is NULL");
    *out = NULL;
    if (!d || !times_s)
        return ws__error(err, WS_E_NULL, "descriptor or times is NULL");
    return ws__grid_alloc(d, times_s, 1, out, err);
}

/* Common argument checks for get_var/set_var. */
static ws_status check_var(const ws_grid *g, int32_t var, int32_t it)
{
    if (var < WS_VAR_U || var > WS_VAR_DBZ)
        return WS_E_OPTION;
    if (var == WS_VAR_DBZ && !g->dbz)
        return WS_E_INVALID; /* grid has no reflectivity */
    if (it < 0 || it >= g->desc.nt)
        return WS_E_RANGE;
    return WS_OK;
}

ws_status ws_grid_set_var(ws_grid *g, int32_t var, int32_t it,
                          const float *values)
{
    size_t i, n;
    ws_status rc;
    if (!g || !values)
        return WS_E_NULL;
    rc = check_var(g, var, it);
    if (rc != WS_OK)
        return rc;
    n = g->nnode;
    /* Validate everything first: on error nothing changes. */
    for (i = 0; i < n; i++)
        if (!isfinite(values[i]))
            return WS_E_NONFINITE;
    if (var == WS_VAR_DBZ) {
        memcpy(g->dbz + (size_t)it * n, values, n * sizeof *values);
    } else {
        float *dst = g->uvw + (size_t)it * n * 3 + (size_t)var;
        for (i = 0; i < n; i++)
            dst[3 * i] = values[i];
    }
    return WS_OK;
}

ws_status ws_grid_get_var(const ws_grid *g, int32_t var, int32_t it,
                          float *out_values)
{
    size_t i, n;
    ws_status rc;
    if (!g || !out_values)
        return WS_E_NULL;
    rc = check_var(g, var, it);
    if (rc != WS_OK)
        return rc;
    n = g->nnode;
    if (var == WS_VAR_DBZ) {
        memcpy(out_values, g->dbz + (size_t)it * n, n * sizeof *out_values);
    } else {
        const float *src = g->uvw + (size_t)it * n * 3 + (size_t)var;
        for (i = 0; i < n; i++)
            out_values[i] = src[3 * i];
    }
    return WS_OK;
}

ws_status ws_grid_get_desc(const ws_grid *g, ws_grid_desc *out)
{
    if (!g || !out)
        return WS_E_NULL;
    *out = g->desc;
    return WS_OK;
}

ws_status ws_grid_get_time(const ws_grid *g, int32_t it, double *out_time_s)
{
    if (!g || !out_time_s)
        return WS_E_NULL;
    if (it < 0 || it >= g->desc.nt)
        return WS_E_RANGE;
    *out_time_s = g->times[it];
    return WS_OK;
}

ws_status ws_grid_join_time(const ws_grid *const *parts, int32_t n,
                            ws_grid **out, ws_error *err)
{
    const ws_grid *p0;
    ws_grid_desc d;
    double *times;
    ws_grid *g = NULL;
    int32_t k, it, nt = 0, at;
    size_t per;
    ws_status rc;
    if (!out)
        return ws__error(err, WS_E_NULL, "output pointer is NULL");
    *out = NULL;
    if (!parts)
        return ws__error(err, WS_E_NULL, "parts is NULL");
    if (n < 1)
        return ws__error(err, WS_E_RANGE, "need at least one grid, got %ld",
                         (long)n);
    for (k = 0; k < n; k++)
        if (!parts[k])
            return ws__error(err, WS_E_NULL, "part %ld is NULL", (long)k);
    p0 = parts[0];
    for (k = 0; k < n; k++) {
        const ws_grid_desc *a = &p0->desc, *b = &parts[k]->desc;
        if (a->nx != b->nx || a->ny != b->ny || a->nz != b->nz ||
            a->has_reflectivity != b->has_reflectivity ||
            memcmp(a->origin_m, b->origin_m, sizeof a->origin_m) != 0 ||
            memcmp(a->spacing_m, b->spacing_m, sizeof a->spacing_m) != 0)
            return ws__error(err, WS_E_INVALID,
                             "part %ld has a different lattice (dimensions, "
                             "origin, spacing or reflectivity) than part 0",
                             (long)k);
        if (b->nt > INT32_MAX - nt)
            return ws__error(err, WS_E_RANGE, "too many snapshots");
        nt += b->nt;
    }
    times = malloc((size_t)nt * sizeof *times);
    if (!times)
        return ws__error(err, WS_E_NOMEM, "out of memory");
    for (k = 0, at = 0; k < n; k++)
        for (it = 0; it < parts[k]->desc.nt; it++)
            times[at++] = parts[k]->times[it];
    d = p0->desc;
    d.nt = nt;
    rc = ws__grid_alloc(&d, times, 0, &g, err); /* checks the time order */
    free(times);
    if (rc != WS_OK)
        return rc;
    per = p0->nnode;
    for (k = 0, at = 0; k < n; k++) {
        const ws_grid *q = parts[k];
        memcpy(g->uvw + (size_t)at * per * 3, q->uvw,
               (size_t)q->desc.nt * per * 3 * sizeof *g->uvw);
        if (g->dbz)
            memcpy(g->dbz + (size_t)at * per, q->dbz,
                   (size_t)q->desc.nt * per * sizeof *g->dbz);
        at += q->desc.nt;
    }
    *out = g;
    return WS_OK;
}
