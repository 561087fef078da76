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
#if defined(__SSE2__) && !defined(WS_NO_SIMD)
#include <emmintrin.h>
#if defined(__GNUC__) && defined(__x86_64__) && !defined(WS_NO_AVX2)
/* AVX2 + FMA code compiled for that target only and chosen at run time
 * (ws_wind_create_grid asks the CPU); the rest of the library stays at the
 * baseline instruction set. */
#include <immintrin.h>
#define WS_GRID_AVX2 1
#endif
#endif

#if defined(__GNUC__)
#define WS_INLINE inline __attribute__((always_inline))
#else
#define WS_INLINE inline
#endif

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
    int32_t use_avx2;    /* the CPU has AVX2 and FMA (WS_GRID_AVX2 builds) */
    int32_t n[3];        /* nodes per axis */
    size_t stride[3];    /* node strides: 1, nx, nx*ny */
    size_t snap;         /* floats per snapshot: 3 * nnode */
    size_t corner[8];    /* float offsets of a cell's 8 corners */
    double lo[3], hi[3]; /* site-frame box, m */
    double h[3], inv_h[3]; /* spacing and 1 / spacing, m and 1/m */
    double amb_enu[3];   /* ambient wind in site ENU, m/s */
    double blend_m, inv_blend;
    double time_offset_s;
    double inv_dt[1];    /* nt - 1 entries (at least 1): 1 / (t_k+1 - t_k) */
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

/* Cell i and local coordinate t in [0, 1] of site coordinate p along axis
 * k, from the clamped fractional index f = (p - lo) / h.  (p - lo) * (1/h)
 * can round just below the integer index of the node plane p lies on,
 * because 1/h is rounded: t is then 1 - ulp in the cell below, and the
 * point is moved to the cell above (t = 0), as doc/theory-grid.md
 * section 2 says, so node values come out exactly.  The node coordinate
 * is lo + i h, as the file format defines it.  The test is one compare on
 * the hot path; the exact check runs only for t within 1e-9 of 1. */
static int32_t grid_cell(const grid_wind *gw, int k, double p, double f,
                         double *t)
{
    int32_t i = (int32_t)f, last = gw->n[k] - 2;
    if (i > last)
        i = last;
    *t = f - (double)i;
    if (*t > 1.0 - 1e-9 && i < last &&
        p >= gw->lo[k] + (double)(i + 1) * gw->h[k]) {
        i++;
        *t = 0.0;
    }
    return i;
}

/* Catmull-Rom along one axis: nodes i-1..i+2, with the missing end node
 * replaced by quadratic extrapolation (f_-1 = 3 f_0 - 3 f_1 + f_2; linear,
 * 2 f_0 - f_1, when the axis has only 2 nodes).  The ghost's weights are
 * folded onto the real nodes, so only stored values are read.  With exact
 * quadratic data the tangents (f_i+1 - f_i-1)/2 are exact, so quadratics
 * are reproduced, and the tangents at interior nodes are shared by the two
 * adjacent cells, so the derivative is continuous (C1).  Cell i and local
 * coordinate t come from grid_cell. */
static void axis_cubic(axis_st *a, int32_t i, double t, int32_t n,
                       size_t stride, double inv_h)
{
    int32_t first, k, j;
    double t2, t3, bv[4], bd[4], v[4] = {0, 0, 0, 0}, d[4] = {0, 0, 0, 0};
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
    /* A window of min(n, 4) real nodes starting at `first` holds every
     * node the stencil touches after folding (some weights may be 0), so
     * the common case has a constant 4-node stencil. */
    a->m = n < 4 ? n : 4;
    first = i - 1 < 0 ? 0 : (i - 1 > n - 4 ? (n < 4 ? 0 : n - 4) : i - 1);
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

#if defined(__SSE2__) && !defined(WS_NO_SIMD)
/* SSE2 (baseline on x86-64) versions of the hot loops work on two lanes at
 * a time: the pair (u, v) and (w, 0), loaded from the interleaved floats.
 * Per lane they perform the scalar code's operations in the same order
 * (intrinsics introduce no FMA contraction).  WS_NO_SIMD selects the
 * portable scalar code everywhere. */
#define WS_GRID_SIMD 1
static WS_INLINE __m128d ld_uv(const float *p)
{
    /* 8 bytes (u, v) through the may_alias __m64 type */
    return _mm_cvtps_pd(_mm_loadl_pi(_mm_setzero_ps(), (const __m64 *)p));
}
static WS_INLINE __m128d ld_w(const float *p)
{
    return _mm_cvtps_pd(_mm_load_ss(p));
}
#define WS_LERP_(x, y, t) _mm_add_pd((x), _mm_mul_pd((t), _mm_sub_pd((y), (x))))

#endif

/* Separable evaluation of the time-blended field.  Every operation is
 * linear in the node values, so the two snapshots are blended per node
 * first (Eq. 4.4: f = f_A + s (f_B - f_A)) and the time derivative
 * (Eq. 4.5: (f_B - f_A) / dt_2) is interpolated like a value.  Then the
 * stencil is applied axis by axis: along x (value, d/dx, d/dt), along y
 * (adds d/dy), along z (adds d/dz).
 * out: [0..2] value u v w, [3..11] G[c*3+a] = d u_c / d x_a (ENU),
 * [12..14] d/dt.  The MX, MY, MZ arguments are compile-time constants in
 * the fast paths below, so the loops unroll. */

static WS_INLINE void eval_sep(const axis_st *sx, const axis_st *sy,
                            const axis_st *sz, const int MX, const int MY,
                            const int MZ, const float *A, const float *B,
                            double s, double idt, double out[15])
{
    double r[15] = {0};
    int ix, iy, iz, c;
    for (iz = 0; iz < MZ; iz++) {
        double yv[3] = {0, 0, 0}, ygx[3] = {0, 0, 0}, ygy[3] = {0, 0, 0},
               yt[3] = {0, 0, 0};
        for (iy = 0; iy < MY; iy++) {
            const size_t row = 3 * (sy->off[iy] + sz->off[iz]);
            double xv[3] = {0, 0, 0}, xg[3] = {0, 0, 0}, xt[3] = {0, 0, 0};
            for (ix = 0; ix < MX; ix++) {
                const float *pa = A + row + 3 * sx->off[ix];
                const float *pb = B + row + 3 * sx->off[ix];
                for (c = 0; c < 3; c++) {
                    const double fa = pa[c], d = (double)pb[c] - fa;
                    const double f = fa + s * d;
                    xv[c] += sx->wv[ix] * f;
                    xg[c] += sx->wd[ix] * f;
                    xt[c] += sx->wv[ix] * d;
                }
            }
            for (c = 0; c < 3; c++) {
                yv[c] += sy->wv[iy] * xv[c];
                ygx[c] += sy->wv[iy] * xg[c];
                ygy[c] += sy->wd[iy] * xv[c];
                yt[c] += sy->wv[iy] * xt[c];
            }
        }
        for (c = 0; c < 3; c++) {
            r[c] += sz->wv[iz] * yv[c];
            r[3 + 3 * c + 0] += sz->wv[iz] * ygx[c];
            r[3 + 3 * c + 1] += sz->wv[iz] * ygy[c];
            r[3 + 3 * c + 2] += sz->wd[iz] * yv[c];
            r[12 + c] += sz->wv[iz] * yt[c];
        }
    }
    for (c = 0; c < 3; c++)
        r[12 + c] *= idt;
    memcpy(out, r, sizeof r);
}

#if defined(__SSE2__) && !defined(WS_NO_SIMD)
/* eval_sep for a 4 x 4 x 4 stencil with SSE2 pairs: (u, v) in one
 * register, (w, 0) in another; same operations per lane as eval_sep. */
static void eval_cubic4(const axis_st st[3], const float *A, const float *B,
                        double s, double idt, double out[15])
{
    const __m128d vs = _mm_set1_pd(s);
    /* r*: value, d/dx, d/dy, d/dz, d/dt; suffix p = (u, v), w = (w, 0) */
    __m128d r0p = _mm_setzero_pd(), r1p = r0p, r2p = r0p, r3p = r0p,
            r4p = r0p, r0w = r0p, r1w = r0p, r2w = r0p, r3w = r0p, r4w = r0p;
    int iy, iz, c;
    double q[2], v[5][3];
    for (iz = 0; iz < 4; iz++) {
        __m128d yvp = _mm_setzero_pd(), ygxp = yvp, ygyp = yvp, ytp = yvp,
                yvw = yvp, ygxw = yvp, ygyw = yvp, ytw = yvp;
        const __m128d wz = _mm_set1_pd(st[2].wv[iz]),
                      dz = _mm_set1_pd(st[2].wd[iz]);
        for (iy = 0; iy < 4; iy++) {
            const float *ra = A + 3 * (st[1].off[iy] + st[2].off[iz]);
            const float *rb = B + 3 * (st[1].off[iy] + st[2].off[iz]);
            const __m128d wy = _mm_set1_pd(st[1].wv[iy]),
                          dy = _mm_set1_pd(st[1].wd[iy]);
            __m128d xvp = _mm_setzero_pd(), xgp = xvp, xtp = xvp, xvw = xvp,
                    xgw = xvp, xtw = xvp;
#define WS_CNODE_(ix)                                                        \
    do {                                                                     \
        const float *pa_ = ra + 3 * st[0].off[ix];                           \
        const float *pb_ = rb + 3 * st[0].off[ix];                           \
        const __m128d wx_ = _mm_set1_pd(st[0].wv[ix]);                       \
        const __m128d dx_ = _mm_set1_pd(st[0].wd[ix]);                       \
        const __m128d ap_ = ld_uv(pa_), aw_ = ld_w(pa_ + 2);                 \
        const __m128d dp_ = _mm_sub_pd(ld_uv(pb_), ap_);                     \
        const __m128d dw_ = _mm_sub_pd(ld_w(pb_ + 2), aw_);                  \
        const __m128d fp_ = _mm_add_pd(ap_, _mm_mul_pd(vs, dp_));            \
        const __m128d fw_ = _mm_add_pd(aw_, _mm_mul_pd(vs, dw_));            \
        xvp = _mm_add_pd(xvp, _mm_mul_pd(wx_, fp_));                         \
        xgp = _mm_add_pd(xgp, _mm_mul_pd(dx_, fp_));                         \
        xtp = _mm_add_pd(xtp, _mm_mul_pd(wx_, dp_));                         \
        xvw = _mm_add_pd(xvw, _mm_mul_pd(wx_, fw_));                         \
        xgw = _mm_add_pd(xgw, _mm_mul_pd(dx_, fw_));                         \
        xtw = _mm_add_pd(xtw, _mm_mul_pd(wx_, dw_));                         \
    } while (0)
            WS_CNODE_(0);
            WS_CNODE_(1);
            WS_CNODE_(2);
            WS_CNODE_(3);
#undef WS_CNODE_
            yvp = _mm_add_pd(yvp, _mm_mul_pd(wy, xvp));
            ygxp = _mm_add_pd(ygxp, _mm_mul_pd(wy, xgp));
            ygyp = _mm_add_pd(ygyp, _mm_mul_pd(dy, xvp));
            ytp = _mm_add_pd(ytp, _mm_mul_pd(wy, xtp));
            yvw = _mm_add_pd(yvw, _mm_mul_pd(wy, xvw));
            ygxw = _mm_add_pd(ygxw, _mm_mul_pd(wy, xgw));
            ygyw = _mm_add_pd(ygyw, _mm_mul_pd(dy, xvw));
            ytw = _mm_add_pd(ytw, _mm_mul_pd(wy, xtw));
        }
        r0p = _mm_add_pd(r0p, _mm_mul_pd(wz, yvp));
        r1p = _mm_add_pd(r1p, _mm_mul_pd(wz, ygxp));
        r2p = _mm_add_pd(r2p, _mm_mul_pd(wz, ygyp));
        r3p = _mm_add_pd(r3p, _mm_mul_pd(dz, yvp));
        r4p = _mm_add_pd(r4p, _mm_mul_pd(wz, ytp));
        r0w = _mm_add_pd(r0w, _mm_mul_pd(wz, yvw));
        r1w = _mm_add_pd(r1w, _mm_mul_pd(wz, ygxw));
        r2w = _mm_add_pd(r2w, _mm_mul_pd(wz, ygyw));
        r3w = _mm_add_pd(r3w, _mm_mul_pd(dz, yvw));
        r4w = _mm_add_pd(r4w, _mm_mul_pd(wz, ytw));
    }
#define WS_UNPACK_(k, rp, rw)                                                \
    do {                                                                     \
        _mm_storeu_pd(q, rp);                                                \
        v[k][0] = q[0];                                                      \
        v[k][1] = q[1];                                                      \
        v[k][2] = _mm_cvtsd_f64(rw);                                         \
    } while (0)
    WS_UNPACK_(0, r0p, r0w);
    WS_UNPACK_(1, r1p, r1w);
    WS_UNPACK_(2, r2p, r2w);
    WS_UNPACK_(3, r3p, r3w);
    WS_UNPACK_(4, r4p, r4w);
#undef WS_UNPACK_
    /* the eval_sep layout: [c], [3 + 3c + axis], [12 + c] */
    for (c = 0; c < 3; c++) {
        out[c] = v[0][c];
        out[3 + 3 * c + 0] = v[1][c];
        out[3 + 3 * c + 1] = v[2][c];
        out[3 + 3 * c + 2] = v[3][c];
        out[12 + c] = v[4][c] * idt;
    }
}
#else
static void eval_cubic4(const axis_st st[3], const float *A, const float *B,
                        double s, double idt, double out[15])
{
    eval_sep(&st[0], &st[1], &st[2], 4, 4, 4, A, B, s, idt, out);
}
#endif

#ifdef WS_GRID_AVX2
/* eval_cubic4 with (u, v, w, next node's u) in one 4-lane register and
 * fused multiply-adds (the fourth lane is discarded). */
__attribute__((target("avx2,fma"))) static void
eval_cubic4_avx2(const axis_st st[3], const float *A, const float *B,
                 double s, double idt, double out[15])
{
    const __m256d vs = _mm256_set1_pd(s);
    __m256d r0 = _mm256_setzero_pd(), r1 = r0, r2 = r0, r3 = r0, r4 = r0;
    double q[5][4];
    int iy, iz, c;
    for (iz = 0; iz < 4; iz++) {
        __m256d yv = _mm256_setzero_pd(), ygx = yv, ygy = yv, yt = yv;
        const __m256d wz = _mm256_set1_pd(st[2].wv[iz]),
                      dz = _mm256_set1_pd(st[2].wd[iz]);
        for (iy = 0; iy < 4; iy++) {
            const float *ra = A + 3 * (st[1].off[iy] + st[2].off[iz]);
            const float *rb = B + 3 * (st[1].off[iy] + st[2].off[iz]);
            const __m256d wy = _mm256_set1_pd(st[1].wv[iy]),
                          dy = _mm256_set1_pd(st[1].wd[iy]);
            __m256d xv = _mm256_setzero_pd(), xg = xv, xt = xv;
#define WS_CNODE4_(ix)                                                       \
    do {                                                                     \
        const __m256d fa_ =                                                  \
            _mm256_cvtps_pd(_mm_loadu_ps(ra + 3 * st[0].off[ix]));           \
        const __m256d d_ = _mm256_sub_pd(                                    \
            _mm256_cvtps_pd(_mm_loadu_ps(rb + 3 * st[0].off[ix])), fa_);     \
        const __m256d f_ = _mm256_fmadd_pd(vs, d_, fa_);                     \
        const __m256d wx_ = _mm256_set1_pd(st[0].wv[ix]);                    \
        xv = _mm256_fmadd_pd(wx_, f_, xv);                                   \
        xg = _mm256_fmadd_pd(_mm256_set1_pd(st[0].wd[ix]), f_, xg);          \
        xt = _mm256_fmadd_pd(wx_, d_, xt);                                   \
    } while (0)
            WS_CNODE4_(0);
            WS_CNODE4_(1);
            WS_CNODE4_(2);
            WS_CNODE4_(3);
#undef WS_CNODE4_
            yv = _mm256_fmadd_pd(wy, xv, yv);
            ygx = _mm256_fmadd_pd(wy, xg, ygx);
            ygy = _mm256_fmadd_pd(dy, xv, ygy);
            yt = _mm256_fmadd_pd(wy, xt, yt);
        }
        r0 = _mm256_fmadd_pd(wz, yv, r0);
        r1 = _mm256_fmadd_pd(wz, ygx, r1);
        r2 = _mm256_fmadd_pd(wz, ygy, r2);
        r3 = _mm256_fmadd_pd(dz, yv, r3);
        r4 = _mm256_fmadd_pd(wz, yt, r4);
    }
    _mm256_storeu_pd(q[0], r0);
    _mm256_storeu_pd(q[1], r1);
    _mm256_storeu_pd(q[2], r2);
    _mm256_storeu_pd(q[3], r3);
    _mm256_storeu_pd(q[4], r4);
    /* the eval_sep layout: [c], [3 + 3c + axis], [12 + c] */
    for (c = 0; c < 3; c++) {
        out[c] = q[0][c];
        out[3 + 3 * c + 0] = q[1][c];
        out[3 + 3 * c + 1] = q[2][c];
        out[3 + 3 * c + 2] = q[3][c];
        out[12 + c] = q[4][c] * idt;
    }
}
#endif

static void eval_any(const axis_st st[3], const float *A, const float *B,
                     double s, double idt, double out[15])
{
    eval_sep(&st[0], &st[1], &st[2], st[0].m, st[1].m, st[2].m, A, B, s,
             idt, out);
}

/* Trilinear (Eq. 4.1) with its exact derivatives, written out for one
 * component: four lerps along x, two along y, one along z.  The d/dx term
 * is the x-difference interpolated over the x-faces with area weights,
 * i.e. Eq. 4.2-4.3; likewise d/dy and d/dz.  a and b point at the
 * component in the cell's (0,0,0) corner node of the two snapshots;
 * corner k = bx + 2 by + 4 bz is at a + co[k].
 * r = {value, d/dx, d/dy, d/dz, d/dt} (site axes). */
static WS_INLINE void tri_one(const size_t co[8], const float *a,
                              const float *b, const double t[3],
                              const double ih[3], double s, double idt,
                              double r[5])
{
    double f0, f1, f2, f3, f4, f5, f6, f7, d0, d1, d2, d3, d4, d5, d6, d7;
    double ex0, ex1, ex2, ex3, c00, c10, c01, c11, h0, h1, c0, c1, g0, g1;
    double d00, d10, d01, d11, e0, e1;
    /* Eq. 4.4 at the corner nodes; d = f_B - f_A for Eq. 4.5 */
#define WS_NODE_(k)                                                          \
    do {                                                                     \
        const double fa_ = a[co[k]];                                         \
        d##k = (double)b[co[k]] - fa_;                                       \
        f##k = fa_ + s * d##k;                                               \
    } while (0)
    WS_NODE_(0);
    WS_NODE_(1);
    WS_NODE_(2);
    WS_NODE_(3);
    WS_NODE_(4);
    WS_NODE_(5);
    WS_NODE_(6);
    WS_NODE_(7);
#undef WS_NODE_
    ex0 = f1 - f0;
    ex1 = f3 - f2;
    ex2 = f5 - f4;
    ex3 = f7 - f6;
    c00 = f0 + t[0] * ex0;
    c10 = f2 + t[0] * ex1;
    c01 = f4 + t[0] * ex2;
    c11 = f6 + t[0] * ex3;
    g0 = ex0 + t[1] * (ex1 - ex0);
    g1 = ex2 + t[1] * (ex3 - ex2);
    h0 = c10 - c00;
    h1 = c11 - c01;
    c0 = c00 + t[1] * h0;
    c1 = c01 + t[1] * h1;
    r[0] = c0 + t[2] * (c1 - c0);
    r[1] = (g0 + t[2] * (g1 - g0)) * ih[0];
    r[2] = (h0 + t[2] * (h1 - h0)) * ih[1];
    r[3] = (c1 - c0) * ih[2];
    /* Eq. 4.5 interpolated trilinearly */
    d00 = d0 + t[0] * (d1 - d0);
    d10 = d2 + t[0] * (d3 - d2);
    d01 = d4 + t[0] * (d5 - d4);
    d11 = d6 + t[0] * (d7 - d6);
    e0 = d00 + t[1] * (d10 - d00);
    e1 = d01 + t[1] * (d11 - d01);
    r[4] = (e0 + t[2] * (e1 - e0)) * idt;
}

/* Same output layout as eval_sep. */
static void eval_trilinear(const size_t co[8], const float *A, const float *B,
                           const double t[3], const double ih[3], double s,
                           double idt, double out[15])
{
    int c;
    for (c = 0; c < 3; c++) {
        double r[5];
        tri_one(co, A + c, B + c, t, ih, s, idt, r);
        out[c] = r[0];
        out[3 + 3 * c + 0] = r[1];
        out[3 + 3 * c + 1] = r[2];
        out[3 + 3 * c + 2] = r[3];
        out[12 + c] = r[4];
    }
}

#if !(defined(__SSE2__) && !defined(WS_NO_SIMD))
/* One site component straight into F_E: component c goes to NED row
 * `row` with sign `sg` (u -> row 1, v -> row 0, w -> row 2 with -1), and
 * the site axes x, y, z are NED columns 1, 0, 2 (z with -1). */
static WS_INLINE void tri_ned(const size_t co[8], const float *a,
                              const float *b, const double t[3],
                              const double ih[3], double s, double idt,
                              int row, double sg, ws_wind_sample *out)
{
    double r[5];
    tri_one(co, a, b, t, ih, s, idt, r);
    out->wind_ned_mps[row] = sg * r[0];
    out->grad_ned_ps[3 * row + 0] = sg * r[2];
    out->grad_ned_ps[3 * row + 1] = sg * r[1];
    out->grad_ned_ps[3 * row + 2] = -sg * r[3];
    out->dwdt_ned_mps2[row] = sg * r[4];
}
#endif

#ifdef WS_GRID_SIMD
/* tri_one on two lanes (see above). */
static WS_INLINE void tri_two(const size_t co[8], const float *a,
                              const float *b, int w_lane, __m128d s,
                              const __m128d t[3], const __m128d ih[3],
                              __m128d idt, __m128d r[5])
{
    __m128d f[8], d[8], ex0, ex1, ex2, ex3, c00, c10, c01, c11, h0, h1, c0,
        c1, g0, g1, e0, e1;
    /* written out (no loop) so that everything stays in registers */
#define WS_NODE2_(k)                                                         \
    do {                                                                     \
        const __m128d fa_ = w_lane ? ld_w(a + co[k]) : ld_uv(a + co[k]);     \
        const __m128d fb_ = w_lane ? ld_w(b + co[k]) : ld_uv(b + co[k]);     \
        d[k] = _mm_sub_pd(fb_, fa_);                                         \
        f[k] = _mm_add_pd(fa_, _mm_mul_pd(s, d[k]));                         \
    } while (0)
    WS_NODE2_(0);
    WS_NODE2_(1);
    WS_NODE2_(2);
    WS_NODE2_(3);
    WS_NODE2_(4);
    WS_NODE2_(5);
    WS_NODE2_(6);
    WS_NODE2_(7);
#undef WS_NODE2_
    ex0 = _mm_sub_pd(f[1], f[0]);
    ex1 = _mm_sub_pd(f[3], f[2]);
    ex2 = _mm_sub_pd(f[5], f[4]);
    ex3 = _mm_sub_pd(f[7], f[6]);
    c00 = _mm_add_pd(f[0], _mm_mul_pd(t[0], ex0));
    c10 = _mm_add_pd(f[2], _mm_mul_pd(t[0], ex1));
    c01 = _mm_add_pd(f[4], _mm_mul_pd(t[0], ex2));
    c11 = _mm_add_pd(f[6], _mm_mul_pd(t[0], ex3));
    g0 = WS_LERP_(ex0, ex1, t[1]);
    g1 = WS_LERP_(ex2, ex3, t[1]);
    h0 = _mm_sub_pd(c10, c00);
    h1 = _mm_sub_pd(c11, c01);
    c0 = _mm_add_pd(c00, _mm_mul_pd(t[1], h0));
    c1 = _mm_add_pd(c01, _mm_mul_pd(t[1], h1));
    r[0] = WS_LERP_(c0, c1, t[2]);
    r[1] = _mm_mul_pd(WS_LERP_(g0, g1, t[2]), ih[0]);
    r[2] = _mm_mul_pd(WS_LERP_(h0, h1, t[2]), ih[1]);
    r[3] = _mm_mul_pd(_mm_sub_pd(c1, c0), ih[2]);
    e0 = WS_LERP_(WS_LERP_(d[0], d[1], t[0]), WS_LERP_(d[2], d[3], t[0]),
                  t[1]);
    e1 = WS_LERP_(WS_LERP_(d[4], d[5], t[0]), WS_LERP_(d[6], d[7], t[0]),
                  t[1]);
    r[4] = _mm_mul_pd(WS_LERP_(e0, e1, t[2]), idt);
}
#undef WS_LERP_
#endif

/* Snapshot bracket of grid time tg (Eq. 4.4): A = snapshot ia, B = ib,
 * weight s of B, idt = 1 / (t_ib - t_ia) (0 for a held snapshot). */
static WS_INLINE ws_status time_bracket(const grid_wind *gw, double tg,
                              const float **A, const float **B, double *s,
                              double *idt)
{
    const ws_grid *g = gw->g;
    const int32_t nt = g->desc.nt;
    int32_t ia, ib;
    *s = 0.0;
    *idt = 0.0;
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
        *idt = gw->inv_dt[ia]; /* 1 / dt_2, precomputed */
        *s = (tg - g->times[ia]) * *idt;
    }
    *A = g->uvw + (size_t)ia * gw->snap;
    *B = g->uvw + (size_t)ib * gw->snap;
    return WS_OK;
}

/* Wind, ENU gradient and dW/dt inside the box (p already in it). */
static ws_status eval_inside(const grid_wind *gw, double tg,
                             const double p[3], double val[3],
                             double grad[9], double dwdt[3])
{
    axis_st st[3];
    int k;
    double s, inv_dt, r[15];
    const float *A, *B;
    ws_status rc = time_bracket(gw, tg, &A, &B, &s, &inv_dt);
    if (rc != WS_OK)
        return rc;
    if (gw->interp == WS_INTERP_TRICUBIC) {
        for (k = 0; k < 3; k++) {
            double f = clamp_index((p[k] - gw->lo[k]) * gw->inv_h[k],
                                   gw->n[k]), t;
            int32_t i = grid_cell(gw, k, p[k], f, &t);
            axis_cubic(&st[k], i, t, gw->n[k], gw->stride[k], gw->inv_h[k]);
        }
        if (st[0].m == 4 && st[1].m == 4 && st[2].m == 4) {
#ifdef WS_GRID_AVX2
            if (gw->use_avx2)
                eval_cubic4_avx2(st, A, B, s, inv_dt, r);
            else
#endif
                eval_cubic4(st, A, B, s, inv_dt, r);
        }
        else
            eval_any(st, A, B, s, inv_dt, r);
    } else {
        double t[3];
        size_t base = 0;
        for (k = 0; k < 3; k++) {
            /* f >= 0 after clamp_index, so the cast is floor */
            double f = clamp_index((p[k] - gw->lo[k]) * gw->inv_h[k],
                                   gw->n[k]);
            int32_t i = grid_cell(gw, k, p[k], f, &t[k]);
            base += (size_t)i * gw->stride[k];
        }
        eval_trilinear(gw->corner, A + 3 * base, B + 3 * base, t, gw->inv_h,
                       s, inv_dt, r);
    }
    memcpy(val, r, 3 * sizeof *val);
    memcpy(grad, r + 3, 9 * sizeof *grad);
    memcpy(dwdt, r + 12, 3 * sizeof *dwdt);
    return WS_OK;
}

#ifdef WS_GRID_AVX2
/* tri_one with all three components in one 4-lane register (u, v, w, and
 * the next node's u, whose results are discarded), fused multiply-adds.
 * Writes the F_E sample directly. */
__attribute__((target("avx2,fma"))) static void
tri_avx2(const size_t co[8], const float *a, const float *b,
         const double t[3], const double ih[3], double s, double idt,
         ws_wind_sample *out)
{
    const __m256d vs = _mm256_set1_pd(s), t0 = _mm256_set1_pd(t[0]),
                  t1 = _mm256_set1_pd(t[1]), t2 = _mm256_set1_pd(t[2]);
    __m256d f[8], d[8], ex0, ex1, ex2, ex3, c00, c10, c01, c11, h0, h1, c0,
        c1, g0, g1, e0, e1, r[5];
    double q[5][4];
    int k;
#define WS_LERP4_(x, y, tt) _mm256_fmadd_pd((tt), _mm256_sub_pd((y), (x)), (x))
#define WS_NODE4_(k)                                                         \
    do {                                                                     \
        const __m256d fa_ = _mm256_cvtps_pd(_mm_loadu_ps(a + co[k]));        \
        const __m256d fb_ = _mm256_cvtps_pd(_mm_loadu_ps(b + co[k]));        \
        d[k] = _mm256_sub_pd(fb_, fa_);                                      \
        f[k] = _mm256_fmadd_pd(vs, d[k], fa_);                               \
    } while (0)
    WS_NODE4_(0);
    WS_NODE4_(1);
    WS_NODE4_(2);
    WS_NODE4_(3);
    WS_NODE4_(4);
    WS_NODE4_(5);
    WS_NODE4_(6);
    WS_NODE4_(7);
#undef WS_NODE4_
    ex0 = _mm256_sub_pd(f[1], f[0]);
    ex1 = _mm256_sub_pd(f[3], f[2]);
    ex2 = _mm256_sub_pd(f[5], f[4]);
    ex3 = _mm256_sub_pd(f[7], f[6]);
    c00 = _mm256_fmadd_pd(t0, ex0, f[0]);
    c10 = _mm256_fmadd_pd(t0, ex1, f[2]);
    c01 = _mm256_fmadd_pd(t0, ex2, f[4]);
    c11 = _mm256_fmadd_pd(t0, ex3, f[6]);
    g0 = WS_LERP4_(ex0, ex1, t1);
    g1 = WS_LERP4_(ex2, ex3, t1);
    h0 = _mm256_sub_pd(c10, c00);
    h1 = _mm256_sub_pd(c11, c01);
    c0 = _mm256_fmadd_pd(t1, h0, c00);
    c1 = _mm256_fmadd_pd(t1, h1, c01);
    r[0] = WS_LERP4_(c0, c1, t2);
    r[1] = _mm256_mul_pd(WS_LERP4_(g0, g1, t2), _mm256_set1_pd(ih[0]));
    r[2] = _mm256_mul_pd(WS_LERP4_(h0, h1, t2), _mm256_set1_pd(ih[1]));
    r[3] = _mm256_mul_pd(_mm256_sub_pd(c1, c0), _mm256_set1_pd(ih[2]));
    e0 = WS_LERP4_(WS_LERP4_(d[0], d[1], t0), WS_LERP4_(d[2], d[3], t0), t1);
    e1 = WS_LERP4_(WS_LERP4_(d[4], d[5], t0), WS_LERP4_(d[6], d[7], t0), t1);
    r[4] = _mm256_mul_pd(WS_LERP4_(e0, e1, t2), _mm256_set1_pd(idt));
#undef WS_LERP4_
    for (k = 0; k < 5; k++)
        _mm256_storeu_pd(q[k], r[k]);
    /* (u, v, w) -> NED rows 1, 0, 2 (w with -1); site x, y, z -> NED
     * columns 1, 0, 2 (z with -1) */
    out->wind_ned_mps[0] = q[0][1];
    out->wind_ned_mps[1] = q[0][0];
    out->wind_ned_mps[2] = -q[0][2];
    out->grad_ned_ps[0] = q[2][1];
    out->grad_ned_ps[1] = q[1][1];
    out->grad_ned_ps[2] = -q[3][1];
    out->grad_ned_ps[3] = q[2][0];
    out->grad_ned_ps[4] = q[1][0];
    out->grad_ned_ps[5] = -q[3][0];
    out->grad_ned_ps[6] = -q[2][2];
    out->grad_ned_ps[7] = -q[1][2];
    out->grad_ned_ps[8] = q[3][2];
    out->dwdt_ned_mps2[0] = q[4][1];
    out->dwdt_ned_mps2[1] = q[4][0];
    out->dwdt_ned_mps2[2] = -q[4][2];
}
#endif

/* The common case, kept short: trilinear, strictly inside the box. */
static ws_status trilinear_inside(const grid_wind *gw, double tg,
                                  const double p[3], ws_wind_sample *out)
{
    double s, idt, t[3];
    const float *A, *B;
    size_t base = 0;
    int k;
    ws_status rc = time_bracket(gw, tg, &A, &B, &s, &idt);
    if (rc != WS_OK)
        return rc;
    for (k = 0; k < 3; k++) {
        /* inside the box f >= 0, so the cast in grid_cell is floor */
        double f = (p[k] - gw->lo[k]) * gw->inv_h[k];
        int32_t i = grid_cell(gw, k, p[k], f, &t[k]);
        base += (size_t)i * gw->stride[k];
    }
    A += 3 * base;
    B += 3 * base;
#ifdef WS_GRID_AVX2
    if (gw->use_avx2) {
        tri_avx2(gw->corner, A, B, t, gw->inv_h, s, idt, out);
        return WS_OK;
    }
#endif
#ifdef WS_GRID_SIMD
    {
        const __m128d vt[3] = {_mm_set1_pd(t[0]), _mm_set1_pd(t[1]),
                               _mm_set1_pd(t[2])};
        const __m128d vih[3] = {_mm_set1_pd(gw->inv_h[0]),
                                _mm_set1_pd(gw->inv_h[1]),
                                _mm_set1_pd(gw->inv_h[2])};
        const __m128d vs = _mm_set1_pd(s), vidt = _mm_set1_pd(idt);
        const __m128d neg = _mm_set1_pd(-0.0);
        __m128d uv[5], w0[5];
        tri_two(gw->corner, A, B, 0, vs, vt, vih, vidt, uv);
        tri_two(gw->corner, A + 2, B + 2, 1, vs, vt, vih, vidt, w0);
        /* lanes: uv = (u, v) -> NED rows 1, 0; w -> row 2 with sign -1;
         * site x, y, z -> NED columns 1, 0, 2 (z with -1).  Halves are
         * stored straight into the sample (storel: lane 0, storeh: 1). */
        w0[0] = _mm_xor_pd(w0[0], neg);
        w0[1] = _mm_xor_pd(w0[1], neg);
        w0[2] = _mm_xor_pd(w0[2], neg);
        w0[4] = _mm_xor_pd(w0[4], neg);
        uv[3] = _mm_xor_pd(uv[3], neg);
        _mm_storeh_pd(&out->wind_ned_mps[0], uv[0]);
        _mm_storel_pd(&out->wind_ned_mps[1], uv[0]);
        _mm_storel_pd(&out->wind_ned_mps[2], w0[0]);
        _mm_storeh_pd(&out->grad_ned_ps[1], uv[1]); /* d/dx */
        _mm_storel_pd(&out->grad_ned_ps[4], uv[1]);
        _mm_storel_pd(&out->grad_ned_ps[7], w0[1]);
        _mm_storeh_pd(&out->grad_ned_ps[0], uv[2]); /* d/dy */
        _mm_storel_pd(&out->grad_ned_ps[3], uv[2]);
        _mm_storel_pd(&out->grad_ned_ps[6], w0[2]);
        _mm_storeh_pd(&out->grad_ned_ps[2], uv[3]); /* -d/dz */
        _mm_storel_pd(&out->grad_ned_ps[5], uv[3]);
        _mm_storel_pd(&out->grad_ned_ps[8], w0[3]);
        _mm_storeh_pd(&out->dwdt_ned_mps2[0], uv[4]); /* d/dt */
        _mm_storel_pd(&out->dwdt_ned_mps2[1], uv[4]);
        _mm_storel_pd(&out->dwdt_ned_mps2[2], w0[4]);
    }
#else
    tri_ned(gw->corner, A + 0, B + 0, t, gw->inv_h, s, idt, 1, 1.0, out);
    tri_ned(gw->corner, A + 1, B + 1, t, gw->inv_h, s, idt, 0, 1.0, out);
    tri_ned(gw->corner, A + 2, B + 2, t, gw->inv_h, s, idt, 2, -1.0, out);
#endif
    return WS_OK;
}

static ws_status grid_sample(const void *impl, double t_s,
                             const double pos_ned[3], ws_wind_sample *out)
{
    const grid_wind *gw = impl;
    /* site ENU position: x east = Y_E, y north = X_E, z up = -Z_E */
    const double p[3] = {pos_ned[1], pos_ned[0], -pos_ned[2]};
    double pc[3], val[3], grad[9], dwdt[3], d2 = 0.0;
    int outside[3], k, i, j, any = 0;
    ws_status rc;

    if (p[2] < 0.0)
        return WS_E_BELOW_GROUND;
    if (gw->interp == WS_INTERP_TRILINEAR && p[0] >= gw->lo[0] &&
        p[0] <= gw->hi[0] && p[1] >= gw->lo[1] && p[1] <= gw->hi[1] &&
        p[2] >= gw->lo[2] && p[2] <= gw->hi[2])
        return trilinear_inside(gw, t_s + gw->time_offset_s, p, out);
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
                /* d can underflow to 0 a subnormal distance outside; then
                 * b = b' = 0 and the point is on the face */
                double db = d > 0.0 ? 6.0 * sb * (1.0 - sb) * gw->inv_blend / d
                                    : 0.0;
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

    /* ENU -> NED (doc/theory-grid.md): W_NED = (v, u, -w), X_NED =
     * (y, x, -z), so G_NED[i][j] = s_i s_j G_ENU[p(i)][p(j)] with
     * p = (1, 0, 2), s = (+, +, -).  grad[c*3+a] = d u_c / d x_a. */
    out->wind_ned_mps[0] = val[1];
    out->wind_ned_mps[1] = val[0];
    out->wind_ned_mps[2] = -val[2];
    out->dwdt_ned_mps2[0] = dwdt[1];
    out->dwdt_ned_mps2[1] = dwdt[0];
    out->dwdt_ned_mps2[2] = -dwdt[2];
    out->grad_ned_ps[0] = grad[4];  /* dv/dy */
    out->grad_ned_ps[1] = grad[3];  /* dv/dx */
    out->grad_ned_ps[2] = -grad[5]; /* -dv/dz */
    out->grad_ned_ps[3] = grad[1];  /* du/dy */
    out->grad_ned_ps[4] = grad[0];  /* du/dx */
    out->grad_ned_ps[5] = -grad[2]; /* -du/dz */
    out->grad_ned_ps[6] = -grad[7]; /* -dw/dy */
    out->grad_ned_ps[7] = -grad[6]; /* -dw/dx */
    out->grad_ned_ps[8] = grad[8];  /* dw/dz */
    return WS_OK;
}

int ws__grid_avx2(void)
{
#ifdef WS_GRID_AVX2
    return ws__cpu_avx2_fma();
#else
    return 0;
#endif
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
    if (!(o.blend_m > 0.0) || !isfinite(1.0 / o.blend_m))
        return ws__error(err, WS_E_RANGE, "blend_m = %g m must be > 0 "
                         "(and not subnormal)", o.blend_m);

    gw = malloc(sizeof *gw + (size_t)(g->desc.nt > 1 ? g->desc.nt - 2 : 0) *
                                 sizeof gw->inv_dt[0]);
    if (!gw)
        return ws__error(err, WS_E_NOMEM, "out of memory");
    gw->g = g;
    gw->use_avx2 = ws__grid_avx2();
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
    for (k = 0; k < 8; k++)
        gw->corner[k] = 3 * ((k & 1 ? gw->stride[0] : 0) +
                             (k & 2 ? gw->stride[1] : 0) +
                             (k & 4 ? gw->stride[2] : 0));
    for (k = 0; k < 3; k++) {
        gw->lo[k] = g->desc.origin_m[k];
        gw->hi[k] = g->desc.origin_m[k] +
                    g->desc.spacing_m[k] * (double)(gw->n[k] - 1);
        gw->h[k] = g->desc.spacing_m[k];
        gw->inv_h[k] = 1.0 / g->desc.spacing_m[k];
    }
    /* F_E ambient (W_XE north, W_YE east, W_ZE down) -> site ENU */
    gw->amb_enu[0] = o.ambient_ned_mps[1];
    gw->amb_enu[1] = o.ambient_ned_mps[0];
    gw->amb_enu[2] = -o.ambient_ned_mps[2];
    gw->blend_m = o.blend_m;
    gw->inv_blend = 1.0 / o.blend_m;
    gw->time_offset_s = o.time_offset_s;
    gw->inv_dt[0] = 0.0;
    for (k = 0; k + 1 < g->desc.nt; k++)
        gw->inv_dt[k] = 1.0 / (g->times[k + 1] - g->times[k]);
    return ws__wind_new("grid", grid_sample, free, gw, out, err);
}
