/*
 * ws_grid_interp.c -- the wind field made from a ws_grid (Chang 1985,
 * Ch. IV-2).
 *
 *   space   trilinear (Eq. 4.1, volume weights) with gradients that are the
 *           exact derivative of the trilinear interpolant, which is what
 *           the face-difference scheme of Eq. 4.2-4.3 computes; or a
 *           tricubic Catmull-Rom interpolant (C1, interpolating) whose
 *           gradients are its exact derivatives.
 *   time    linear between the bracketing snapshots (Eq. 4.4) with
 *           dW/dt = (W_B - W_A) / dt_2 (Eq. 4.5), the exact time
 *           derivative of that interpolant.
 *   outside error, clamp, or a C1 blend to an ambient wind; below the
 *           ground (site z < 0) is always WS_E_BELOW_GROUND.
 *
 * Everything is computed in the grid's site frame (ENU, w up) and turned
 * into F_E (NED) once, at the end (see doc/theory-grid.md):
 *   W_NED = (v, u, -w),  G_NED[i][j] = s_i s_j G_ENU[p(i)][p(j)],
 *   p = (1, 0, 2), s = (+1, +1, -1).
 */
#include "ws_internal.h"

#include <stdlib.h>
#include <string.h>

void ws_grid_wind_opts_init(ws_grid_wind_opts *o)
{
    if (!o)
        return;
    memset(o, 0, sizeof *o);
    o->struct_size = (uint32_t)sizeof *o;
    o->interp = WS_INTERP_TRILINEAR;
    o->outside = WS_OUTSIDE_ERROR;
    o->time_clamp = 0;
    o->blend_m = 1000.0;
    o->time_offset_s = 0.0;
}

typedef struct grid_wind {
    const ws_grid *g;
    int32_t interp, outside, time_clamp;
    int32_t n[3];        /* nodes per axis */
    size_t stride[3];    /* node strides: 1, nx, nx*ny */
    size_t snap;         /* floats per snapshot: 3 * nnode */
    double lo[3], hi[3]; /* site-frame box, m */
    double inv_h[3];     /* 1 / spacing, 1/m */
    double amb_enu[3];   /* ambient wind in site ENU, m/s */
    double blend_m, inv_blend;
    double time_offset_s;
} grid_wind;

/* One axis of an interpolation stencil: up to 4 nodes with value weights
 * and derivative weights (the latter already divided by the spacing). */
typedef struct axis_st {
    int m;
    size_t off[4]; /* node index * stride */
    double wv[4], wd[4];
} axis_st;

/* The fractional node index f of a point inside the box is in [0, n-1]
 * up to rounding; clamp it (NaN -> 0) so the integer cast is always
 * defined, whatever the grid's numbers. */
static double clamp_index(double f, int32_t n)
{
    if (!(f >= 0.0))
        return 0.0;
    return f > (double)(n - 1) ? (double)(n - 1) : f;
}

/* Linear along one axis (Eq. 4.1 factorises into one per axis). */
static void axis_linear(axis_st *a, double f, int32_t n, size_t stride,
                        double inv_h)
{
    int32_t i;
    double t;
    f = clamp_index(f, n);
    i = (int32_t)floor(f);
    if (i < 0)
        i = 0;
    if (i > n - 2)
        i = n - 2;
    t = f - (double)i;
    a->m = 2;
    a->off[0] = (size_t)i * stride;
    a->off[1] = (size_t)(i + 1) * stride;
    a->wv[0] = 1.0 - t;
    a->wv[1] = t;
    a->wd[0] = -inv_h;
    a->wd[1] = inv_h;
}

/* Catmull-Rom along one axis: nodes i-1..i+2, with the missing end node
 * replaced by quadratic extrapolation (f_-1 = 3 f_0 - 3 f_1 + f_2; linear,
 * 2 f_0 - f_1, when the axis has only 2 nodes).  The ghost's weights are
 * folded onto the real nodes, so only stored values are read.  With exact
 * quadratic data the tangents (f_i+1 - f_i-1)/2 are exact, so quadratics
 * are reproduced, and the tangents at interior nodes are shared by the two
 * adjacent cells, so the derivative is continuous (C1). */
static void axis_cubic(axis_st *a, double f, int32_t n, size_t stride,
                       double inv_h)
{
    int32_t i, first, k, j;
    double t, t2, t3, bv[4], bd[4], v[4] = {0, 0, 0, 0}, d[4] = {0, 0, 0, 0};
    f = clamp_index(f, n);
    i = (int32_t)floor(f);
    if (i < 0)
        i = 0;
    if (i > n - 2)
        i = n - 2;
    t = f - (double)i;
    t2 = t * t;
    t3 = t2 * t;
    /* weights of nodes i-1, i, i+1, i+2 and their t-derivatives */
    bv[0] = 0.5 * (-t3 + 2.0 * t2 - t);
    bv[1] = 0.5 * (3.0 * t3 - 5.0 * t2 + 2.0);
    bv[2] = 0.5 * (-3.0 * t3 + 4.0 * t2 + t);
    bv[3] = 0.5 * (t3 - t2);
    bd[0] = 0.5 * (-3.0 * t2 + 4.0 * t - 1.0);
    bd[1] = 0.5 * (9.0 * t2 - 10.0 * t);
    bd[2] = 0.5 * (-9.0 * t2 + 8.0 * t + 1.0);
    bd[3] = 0.5 * (3.0 * t2 - 2.0 * t);
    first = i - 1 < 0 ? 0 : i - 1;
    a->m = (i + 2 > n - 1 ? n - 1 : i + 2) - first + 1;
    for (k = 0; k < 4; k++) {
        int32_t node = i - 1 + k;
        if (node >= 0 && node < n) {
            v[node - first] += bv[k];
            d[node - first] += bd[k];
        } else {
            /* ghost below (node = -1) or above (node = n) */
            int32_t e0 = node < 0 ? 0 : n - 1, dir = node < 0 ? 1 : -1;
            if (n >= 3) {
                const double c[3] = {3.0, -3.0, 1.0};
                for (j = 0; j < 3; j++) {
                    v[e0 + dir * j - first] += c[j] * bv[k];
                    d[e0 + dir * j - first] += c[j] * bd[k];
                }
            } else {
                v[e0 - first] += 2.0 * bv[k];
                d[e0 - first] += 2.0 * bd[k];
                v[e0 + dir - first] -= bv[k];
                d[e0 + dir - first] -= bd[k];
            }
        }
    }
    for (k = 0; k < a->m; k++) {
        a->off[k] = (size_t)(first + k) * stride;
        a->wv[k] = v[k];
        a->wd[k] = d[k] * inv_h;
    }
}

/* Value and ENU gradient (G[c*3+a] = d u_c / d x_a) of one snapshot. */
static void eval_snapshot(const float *snap, const axis_st st[3],
                          double val[3], double grad[9])
{
    double acc[12] = {0};
    int ix, iy, iz, c;
    for (iz = 0; iz < st[2].m; iz++) {
        for (iy = 0; iy < st[1].m; iy++) {
            const double wyz = st[1].wv[iy] * st[2].wv[iz];
            const double dyz = st[1].wd[iy] * st[2].wv[iz];
            const double ydz = st[1].wv[iy] * st[2].wd[iz];
            const float *row = snap + 3 * (st[1].off[iy] + st[2].off[iz]);
            for (ix = 0; ix < st[0].m; ix++) {
                const float *p = row + 3 * st[0].off[ix];
                const double w = st[0].wv[ix] * wyz;
                const double gx = st[0].wd[ix] * wyz;
                const double gy = st[0].wv[ix] * dyz;
                const double gz = st[0].wv[ix] * ydz;
                for (c = 0; c < 3; c++) {
                    const double f = (double)p[c];
                    acc[c] += w * f;
                    acc[3 + 3 * c + 0] += gx * f;
                    acc[3 + 3 * c + 1] += gy * f;
                    acc[3 + 3 * c + 2] += gz * f;
                }
            }
        }
    }
    memcpy(val, acc, 3 * sizeof *val);
    memcpy(grad, acc + 3, 9 * sizeof *grad);
}

/* Wind, ENU gradient and dW/dt inside the box (p_enu already in it). */
static ws_status eval_inside(const grid_wind *gw, double tg,
                             const double p[3], double val[3],
                             double grad[9], double dwdt[3])
{
    const ws_grid *g = gw->g;
    const int32_t nt = g->desc.nt;
    axis_st st[3];
    int k;
    int32_t ia, ib;
    double s = 0.0, inv_dt = 0.0;

    for (k = 0; k < 3; k++) {
        double f = (p[k] - gw->lo[k]) * gw->inv_h[k];
        if (gw->interp == WS_INTERP_TRICUBIC)
            axis_cubic(&st[k], f, gw->n[k], gw->stride[k], gw->inv_h[k]);
        else
            axis_linear(&st[k], f, gw->n[k], gw->stride[k], gw->inv_h[k]);
    }

    /* Time bracket (Eq. 4.4): t_ia <= tg <= t_ib. */
    if (nt == 1) {
        ia = ib = 0; /* one snapshot: a steady field */
    } else if (tg < g->times[0] || tg > g->times[nt - 1]) {
        if (!gw->time_clamp)
            return WS_E_RANGE;
        ia = ib = tg < g->times[0] ? 0 : nt - 1;
    } else {
        int32_t lo = 0, hi = nt - 1; /* times[lo] <= tg <= times[hi] */
        while (hi - lo > 1) {
            int32_t mid = lo + (hi - lo) / 2;
            if (g->times[mid] <= tg)
                lo = mid;
            else
                hi = mid;
        }
        ia = lo;
        ib = hi;
        inv_dt = 1.0 / (g->times[ib] - g->times[ia]);
        s = (tg - g->times[ia]) * inv_dt;
    }

    eval_snapshot(g->uvw + (size_t)ia * gw->snap, st, val, grad);
    if (ib == ia) {
        dwdt[0] = dwdt[1] = dwdt[2] = 0.0;
    } else {
        double vb[3], gb[9];
        eval_snapshot(g->uvw + (size_t)ib * gw->snap, st, vb, gb);
        for (k = 0; k < 3; k++) {
            dwdt[k] = (vb[k] - val[k]) * inv_dt; /* Eq. 4.5 */
            val[k] += s * (vb[k] - val[k]);      /* Eq. 4.4 */
        }
        for (k = 0; k < 9; k++)
            grad[k] += s * (gb[k] - grad[k]);
    }
    return WS_OK;
}

static ws_status grid_sample(const void *impl, double t_s,
                             const double pos_ned[3], ws_wind_sample *out)
{
    const grid_wind *gw = impl;
    /* site ENU position: x east = Y_E, y north = X_E, z up = -Z_E */
    const double p[3] = {pos_ned[1], pos_ned[0], -pos_ned[2]};
    static const int perm[3] = {1, 0, 2};
    static const double sgn[3] = {1.0, 1.0, -1.0};
    double pc[3], val[3], grad[9], dwdt[3], d2 = 0.0;
    int outside[3], k, i, j, any = 0;
    ws_status rc;

    if (p[2] < 0.0)
        return WS_E_BELOW_GROUND;
    for (k = 0; k < 3; k++) {
        pc[k] = p[k] < gw->lo[k] ? gw->lo[k]
                                 : (p[k] > gw->hi[k] ? gw->hi[k] : p[k]);
        outside[k] = pc[k] != p[k];
        any |= outside[k];
        d2 += (p[k] - pc[k]) * (p[k] - pc[k]);
    }
    if (any && gw->outside == WS_OUTSIDE_ERROR)
        return WS_E_OUTSIDE;

    rc = eval_inside(gw, t_s + gw->time_offset_s, pc, val, grad, dwdt);
    if (rc != WS_OK)
        return rc;

    if (any) {
        /* Clamped field W(pc(p)): constant along each clamped axis, so its
         * derivative there is zero. */
        for (k = 0; k < 3; k++)
            if (outside[k])
                grad[0 * 3 + k] = grad[1 * 3 + k] = grad[2 * 3 + k] = 0.0;
        if (gw->outside == WS_OUTSIDE_AMBIENT) {
            /* W = (1-b) W(pc) + b W_amb with b = smoothstep(d / blend_m):
             * b and db/dd vanish at d = 0, so W is continuous across the
             * box faces, and at d = blend_m, so it joins the ambient wind
             * with continuous gradient.  grad b = b'(d) (p - pc) / d. */
            double d = sqrt(d2), sb = d * gw->inv_blend;
            if (sb >= 1.0) {
                for (k = 0; k < 3; k++) {
                    val[k] = gw->amb_enu[k];
                    dwdt[k] = 0.0;
                }
                for (k = 0; k < 9; k++)
                    grad[k] = 0.0;
            } else {
                double b = sb * sb * (3.0 - 2.0 * sb);
                double db = 6.0 * sb * (1.0 - sb) * gw->inv_blend / d;
                for (i = 0; i < 3; i++) {
                    double diff = gw->amb_enu[i] - val[i];
                    for (j = 0; j < 3; j++)
                        grad[3 * i + j] = (1.0 - b) * grad[3 * i + j] +
                                          diff * db * (p[j] - pc[j]);
                    val[i] += b * diff;
                    dwdt[i] *= 1.0 - b;
                }
            }
        }
    }

    /* ENU -> NED (doc/theory-grid.md). */
    for (i = 0; i < 3; i++) {
        out->wind_ned_mps[i] = sgn[i] * val[perm[i]];
        out->dwdt_ned_mps2[i] = sgn[i] * dwdt[perm[i]];
        for (j = 0; j < 3; j++)
            out->grad_ned_ps[3 * i + j] =
                sgn[i] * sgn[j] * grad[3 * perm[i] + perm[j]];
    }
    return WS_OK;
}

ws_status ws_wind_create_grid(const ws_grid *g, const ws_grid_wind_opts *opts,
                              ws_wind **out, ws_error *err)
{
    ws_grid_wind_opts o;
    grid_wind *gw;
    int k;
    if (!out)
        return ws__error(err, WS_E_NULL, "output pointer is NULL");
    *out = NULL;
    if (!g)
        return ws__error(err, WS_E_NULL, "grid is NULL");
    if (opts) {
        if (opts->struct_size != sizeof *opts)
            return ws__error(err, WS_E_VERSION,
                             "ws_grid_wind_opts.struct_size is %u, expected "
                             "%u (call ws_grid_wind_opts_init)",
                             (unsigned)opts->struct_size,
                             (unsigned)sizeof *opts);
        o = *opts;
    } else {
        ws_grid_wind_opts_init(&o);
    }
    if (o.interp != WS_INTERP_TRILINEAR && o.interp != WS_INTERP_TRICUBIC)
        return ws__error(err, WS_E_OPTION, "interp = %ld is not a "
                         "ws_interp_kind", (long)o.interp);
    if (o.outside < WS_OUTSIDE_ERROR || o.outside > WS_OUTSIDE_AMBIENT)
        return ws__error(err, WS_E_OPTION, "outside = %ld is not a "
                         "ws_outside_policy", (long)o.outside);
    if (o.time_clamp != 0 && o.time_clamp != 1)
        return ws__error(err, WS_E_OPTION, "time_clamp = %ld, not 0 or 1",
                         (long)o.time_clamp);
    if (!ws__all_finite(o.ambient_ned_mps, 3) || !isfinite(o.blend_m) ||
        !isfinite(o.time_offset_s))
        return ws__error(err, WS_E_NONFINITE,
                         "ambient wind, blend_m or time_offset_s is not "
                         "finite");
    if (!(o.blend_m > 0.0))
        return ws__error(err, WS_E_RANGE, "blend_m = %g m must be > 0",
                         o.blend_m);

    gw = malloc(sizeof *gw);
    if (!gw)
        return ws__error(err, WS_E_NOMEM, "out of memory");
    gw->g = g;
    gw->interp = o.interp;
    gw->outside = o.outside;
    gw->time_clamp = o.time_clamp;
    gw->n[0] = g->desc.nx;
    gw->n[1] = g->desc.ny;
    gw->n[2] = g->desc.nz;
    gw->stride[0] = 1;
    gw->stride[1] = (size_t)g->desc.nx;
    gw->stride[2] = (size_t)g->desc.nx * (size_t)g->desc.ny;
    gw->snap = 3 * g->nnode;
    for (k = 0; k < 3; k++) {
        gw->lo[k] = g->desc.origin_m[k];
        gw->hi[k] = g->desc.origin_m[k] +
                    g->desc.spacing_m[k] * (double)(gw->n[k] - 1);
        gw->inv_h[k] = 1.0 / g->desc.spacing_m[k];
    }
    /* F_E ambient (W_XE north, W_YE east, W_ZE down) -> site ENU */
    gw->amb_enu[0] = o.ambient_ned_mps[1];
    gw->amb_enu[1] = o.ambient_ned_mps[0];
    gw->amb_enu[2] = -o.ambient_ned_mps[2];
    gw->blend_m = o.blend_m;
    gw->inv_blend = 1.0 / o.blend_m;
    gw->time_offset_s = o.time_offset_s;
    return ws__wind_new("grid", grid_sample, free, gw, out, err);
}
