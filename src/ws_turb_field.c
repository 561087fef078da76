/*
 * ws_turb_field.c -- spatial turbulence: a frozen, isotropic, exactly
 * divergence-free random-Fourier-mode velocity field with the von Karman
 * energy spectrum, as a ws_wind with its exact gradient.
 *
 * Its gradients are what the 150 x 150 x 250 m JAWS grid cannot hold
 * (Chang 1985, Ch. V-2 and VI, "twice the gradients" stand-in); through
 * ws_wind they enter the shear terms (grad W) V_E of Eq. 2.6 and the
 * air-mass rotation (1/2) curl W of Eq. 2.15-2.17 like the mean field's.
 * Derivations and normalisation: doc/theory-turbulence.md.
 */
#include "ws_internal.h"

#include <float.h>
#include <stdlib.h>
#include <string.h>

/* The inline sincos rounds with the 1.5 * 2^52 trick, which needs IEEE
 * double evaluation: not under -ffast-math (it folds (x + C) - C) nor with
 * x87 extended evaluation.  There the field uses libm throughout. */
#if defined(__FAST_MATH__) || (defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD != 0)
#define FAST_SINCOS 0
#else
#define FAST_SINCOS 1
#endif

/* AVX2+FMA kernel chosen at run time (x86-64, GCC or clang), as the grid
 * interpolation does; -DWS_NO_AVX2 or -DWS_NO_SIMD keeps the portable code
 * only. */
#if defined(__GNUC__) && defined(__x86_64__) && !defined(WS_NO_AVX2) && \
    !defined(WS_NO_SIMD) && FAST_SINCOS
#define WS_FIELD_AVX2 1
#include <immintrin.h>
#endif

#define FT 0.3048
#define VK_A 1.339
#define MAX_MODES 65536
/* E = VK_C sigma^2 L shape(k) integrates to (3/2) sigma^2 with a = 1.339:
 * with x = a L k, int E dk = VK_C sigma^2 I / a, I = int_0^inf x^4
 * (1 + x^2)^(-17/6) dx = B(5/2, 1/3) / 2 = 1.0325159, so VK_C = 1.5 a / I
 * = (55/9) Gamma(5/6) / (sqrt(pi) Gamma(1/3)) a = 1.9452484682504931.
 * (The exact von Karman a is Gamma(1/3) / (sqrt(pi) Gamma(5/6)) = 1.33899;
 * 1.339 is the MIL-F-8785C rounding.)  Until session 9 this read 1.94548,
 * a quadrature 1.2e-4 high; it enters only spectrum_gain. */
#define VK_C 1.9452484682504931

/* splitmix64-based counter generator (same construction as
 * ws_turb_dryden.c; kept static so each file stays self-contained). */
static uint64_t mix64(uint64_t z)
{
    z += 0x9E3779B97F4A7C15ULL;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

static double u01(uint64_t seed, uint64_t stream, uint64_t index)
{
    uint64_t h = mix64(mix64(seed ^ mix64(stream + 0x5EEDULL)) + index);
    return ((double)(h >> 11) + 1.0) * (1.0 / 9007199254740992.0);
}

/* Modes in blocks of 4 (structure of arrays) so the compiler can keep the
 * four phases of a block in vector registers.  Mode j of block b:
 * wavevector k (rad/m), amplitude vector c = 2 A s (m/s, c.k = 0), phase
 * psi.  Padding modes have c = 0. */
#define BLK 4
typedef struct turb_block {
    double kx[BLK], ky[BLK], kz[BLK];
    double cx[BLK], cy[BLK], cz[BLK];
    double psi[BLK];
} turb_block;

typedef struct turb_field {
    int32_t n;                  /* modes */
    int32_t nblk;               /* blocks */
    int32_t zero;
    int32_t use_avx2;           /* the CPU has AVX2 and FMA (and the build) */
    double advect[3], t0;
    ws_turb_field_info info;
    turb_block *blk;
} turb_field;

static void turb_field_destroy(void *impl)
{
    turb_field *f = impl;
    if (f) {
        free(f->blk);
        free(f);
    }
}

/* sin and cos of th for |th| < 1e6 rad: reduction by n pi/2 (fdlibm's
 * two-part pi/2, exact n * PIO2_HI for |n| < 2^20) and the fdlibm kernel
 * polynomials on [-pi/4, pi/4] (error ~1 ulp).  Branch-free so a block of
 * four vectorises; libm's sin/cos are 3-4 times slower here and this loop
 * is the whole cost of the field (bench/bench_turb.c). */
#define PIO2_HI 1.57079632673412561417e+00
#define PIO2_LO 6.07710050650619224932e-11
#define TWO_OVER_PI 6.36619772367581382433e-01
#define ROUND_MAGIC 6755399441055744.0 /* 1.5 * 2^52 */
static void sincos4(const double th[BLK], double s[BLK], double c[BLK])
{
    int j;
    for (j = 0; j < BLK; j++) {
        double fn = (th[j] * TWO_OVER_PI + ROUND_MAGIC) - ROUND_MAGIC;
        double x = (th[j] - fn * PIO2_HI) - fn * PIO2_LO;
        double z = x * x;
        double ps = x + x * z * (-1.66666666666666324348e-01 +
                    z * (8.33333333332248946124e-03 +
                    z * (-1.98412698298579493134e-04 +
                    z * (2.75573137070700676789e-06 +
                    z * (-2.50507602534068634195e-08 +
                    z * 1.58969099521155010221e-10)))));
        double pc = 1.0 - 0.5 * z + z * z * (4.16666666666666019037e-02 +
                    z * (-1.38888888888741095749e-03 +
                    z * (2.48015872894767294178e-05 +
                    z * (-2.75573143513906633035e-07 +
                    z * (2.08757232129817482790e-09 +
                    z * -1.13596475577881948265e-11)))));
        /* quadrant arithmetic in doubles (vectorises; fn is an exact
         * integer): fn = 2 m + odd, sin th = (-1)^m (odd ? cos x : sin x),
         * cos th = (-1)^m (odd ? -sin x : cos x); parities by round-to-
         * nearest-even of halves */
        double h = (fn * 0.5 + ROUND_MAGIC) - ROUND_MAGIC;
        double odd = fabs(fn - 2.0 * h);
        double m2 = (fn - odd) * 0.5;
        double hm = (m2 * 0.5 + ROUND_MAGIC) - ROUND_MAGIC;
        double sg = 1.0 - 2.0 * fabs(m2 - 2.0 * hm);
        s[j] = sg * (ps + odd * (pc - ps));
        c[j] = sg * (pc - odd * (pc + ps));
    }
}

/* The mode sums at the advected point x: W = sum c cos(th) and
 * dW_i/dx_j = -sum c_i sin(th) k_j, th = k.x + psi.  Portable code (the
 * blocks of four vectorise with SSE2). */
static void field_sums(const turb_field *f, const double x[3], double w[3],
                       double gr[9])
{
    double w0[BLK] = {0}, w1[BLK] = {0}, w2[BLK] = {0};
    double g[9][BLK];
    int32_t b;
    int i, j;
    memset(g, 0, sizeof g);
    for (b = 0; b < f->nblk; b++) {
        const turb_block *m = &f->blk[b];
        double th[BLK], sn[BLK], cs[BLK], asum = 0.0;
        for (j = 0; j < BLK; j++)
            th[j] = m->kx[j] * x[0] + m->ky[j] * x[1] + m->kz[j] * x[2] +
                    m->psi[j];
        for (j = 0; j < BLK; j++)
            asum += fabs(th[j]);
        if (!FAST_SINCOS || !(asum < 1e6)) { /* libm's full reduction */
            for (j = 0; j < BLK; j++) {
                sn[j] = sin(th[j]);
                cs[j] = cos(th[j]);
            }
        } else {
            sincos4(th, sn, cs);
        }
        for (j = 0; j < BLK; j++) {
            double a0 = m->cx[j] * sn[j], a1 = m->cy[j] * sn[j];
            double a2 = m->cz[j] * sn[j];
            w0[j] += m->cx[j] * cs[j];
            w1[j] += m->cy[j] * cs[j];
            w2[j] += m->cz[j] * cs[j];
            g[0][j] -= a0 * m->kx[j];
            g[1][j] -= a0 * m->ky[j];
            g[2][j] -= a0 * m->kz[j];
            g[3][j] -= a1 * m->kx[j];
            g[4][j] -= a1 * m->ky[j];
            g[5][j] -= a1 * m->kz[j];
            g[6][j] -= a2 * m->kx[j];
            g[7][j] -= a2 * m->ky[j];
            g[8][j] -= a2 * m->kz[j];
        }
    }
    w[0] = w[1] = w[2] = 0.0;
    for (i = 0; i < 9; i++)
        gr[i] = 0.0;
    for (j = 0; j < BLK; j++) {
        w[0] += w0[j];
        w[1] += w1[j];
        w[2] += w2[j];
        for (i = 0; i < 9; i++)
            gr[i] += g[i][j];
    }
}

#ifdef WS_FIELD_AVX2
/* {sum a, sum b, sum c, sum d}, each as (x0 + x1) + (x2 + x3) */
__attribute__((target("avx2,fma"))) static inline __m256d
hsum4x4(__m256d a, __m256d b, __m256d c, __m256d d)
{
    __m256d ab = _mm256_hadd_pd(a, b);   /* a01 b01 a23 b23 */
    __m256d cd = _mm256_hadd_pd(c, d);   /* c01 d01 c23 d23 */
    return _mm256_add_pd(_mm256_permute2f128_pd(ab, cd, 0x20),
                         _mm256_permute2f128_pd(ab, cd, 0x31));
}

/* field_sums with one block of four modes per 256-bit register and fused
 * multiply-adds: the same sincos4 (fdlibm kernels, reduction by n pi/2)
 * with vroundpd for the roundings and blends for the quadrant swap, so
 * about a quarter of the instructions.  Results agree with the portable
 * code to rounding (tests/test_turb_field.c). */
__attribute__((target("avx2,fma"))) static void
field_sums_avx2(const turb_field *f, const double x[3], double w[3],
                double gr[9])
{
    const __m256d X0 = _mm256_set1_pd(x[0]), X1 = _mm256_set1_pd(x[1]);
    const __m256d X2 = _mm256_set1_pd(x[2]);
    const __m256d one = _mm256_set1_pd(1.0), half = _mm256_set1_pd(0.5);
    const __m256d two = _mm256_set1_pd(2.0);
    const __m256d absmask = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffffLL));
    const __m256d big = _mm256_set1_pd(1e6);
    __m256d w0 = _mm256_setzero_pd(), w1 = w0, w2 = w0;
    __m256d g0 = w0, g1 = w0, g2 = w0, g3 = w0, g4 = w0, g5 = w0, g6 = w0,
            g7 = w0, g8 = w0;
    int32_t b;
    int i;
    for (b = 0; b < f->nblk; b++) {
        const turb_block *m = &f->blk[b];
        const __m256d kx = _mm256_loadu_pd(m->kx), ky = _mm256_loadu_pd(m->ky);
        const __m256d kz = _mm256_loadu_pd(m->kz);
        const __m256d cx = _mm256_loadu_pd(m->cx), cy = _mm256_loadu_pd(m->cy);
        const __m256d cz = _mm256_loadu_pd(m->cz);
        __m256d th = _mm256_fmadd_pd(kx, X0, _mm256_loadu_pd(m->psi));
        __m256d sn, cs, a0, a1, a2;
        th = _mm256_fmadd_pd(ky, X1, th);
        th = _mm256_fmadd_pd(kz, X2, th);
        if (_mm256_movemask_pd(_mm256_cmp_pd(_mm256_and_pd(th, absmask), big,
                                             _CMP_NLT_UQ))) {
            /* |th| >= 1e6 or NaN somewhere in the block: libm */
            double ths[4], ss[4], cc[4];
            _mm256_storeu_pd(ths, th);
            for (i = 0; i < 4; i++) {
                ss[i] = sin(ths[i]);
                cc[i] = cos(ths[i]);
            }
            sn = _mm256_loadu_pd(ss);
            cs = _mm256_loadu_pd(cc);
        } else {
            const __m256d fn = _mm256_round_pd(
                _mm256_mul_pd(th, _mm256_set1_pd(TWO_OVER_PI)),
                _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
            __m256d xr = _mm256_fnmadd_pd(fn, _mm256_set1_pd(PIO2_HI), th);
            __m256d z, ps, pc, h, odd, oddm, m2, hm, sg;
            xr = _mm256_fnmadd_pd(fn, _mm256_set1_pd(PIO2_LO), xr);
            z = _mm256_mul_pd(xr, xr);
            ps = _mm256_fmadd_pd(z, _mm256_set1_pd(1.58969099521155010221e-10),
                                 _mm256_set1_pd(-2.50507602534068634195e-08));
            ps = _mm256_fmadd_pd(z, ps, _mm256_set1_pd(2.75573137070700676789e-06));
            ps = _mm256_fmadd_pd(z, ps, _mm256_set1_pd(-1.98412698298579493134e-04));
            ps = _mm256_fmadd_pd(z, ps, _mm256_set1_pd(8.33333333332248946124e-03));
            ps = _mm256_fmadd_pd(z, ps, _mm256_set1_pd(-1.66666666666666324348e-01));
            ps = _mm256_fmadd_pd(_mm256_mul_pd(xr, z), ps, xr);
            pc = _mm256_fmadd_pd(z, _mm256_set1_pd(-1.13596475577881948265e-11),
                                 _mm256_set1_pd(2.08757232129817482790e-09));
            pc = _mm256_fmadd_pd(z, pc, _mm256_set1_pd(-2.75573143513906633035e-07));
            pc = _mm256_fmadd_pd(z, pc, _mm256_set1_pd(2.48015872894767294178e-05));
            pc = _mm256_fmadd_pd(z, pc, _mm256_set1_pd(-1.38888888888741095749e-03));
            pc = _mm256_fmadd_pd(z, pc, _mm256_set1_pd(4.16666666666666019037e-02));
            pc = _mm256_fmadd_pd(_mm256_mul_pd(z, z), pc,
                                 _mm256_fnmadd_pd(half, z, one));
            /* fn = 2 m2 + odd: sin th = sg (odd ? cos x : sin x),
             * cos th = sg (odd ? -sin x : cos x), sg = (-1)^m2 */
            h = _mm256_round_pd(_mm256_mul_pd(fn, half),
                                _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
            odd = _mm256_and_pd(_mm256_fnmadd_pd(two, h, fn), absmask);
            oddm = _mm256_cmp_pd(odd, _mm256_setzero_pd(), _CMP_NEQ_OQ);
            m2 = _mm256_mul_pd(_mm256_sub_pd(fn, odd), half);
            hm = _mm256_round_pd(_mm256_mul_pd(m2, half),
                                 _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
            sg = _mm256_fnmadd_pd(two, _mm256_and_pd(
                     _mm256_fnmadd_pd(two, hm, m2), absmask), one);
            sn = _mm256_mul_pd(sg, _mm256_blendv_pd(ps, pc, oddm));
            cs = _mm256_mul_pd(sg, _mm256_blendv_pd(
                     pc, _mm256_sub_pd(_mm256_setzero_pd(), ps), oddm));
        }
        a0 = _mm256_mul_pd(cx, sn);
        a1 = _mm256_mul_pd(cy, sn);
        a2 = _mm256_mul_pd(cz, sn);
        w0 = _mm256_fmadd_pd(cx, cs, w0);
        w1 = _mm256_fmadd_pd(cy, cs, w1);
        w2 = _mm256_fmadd_pd(cz, cs, w2);
        g0 = _mm256_fnmadd_pd(a0, kx, g0);
        g1 = _mm256_fnmadd_pd(a0, ky, g1);
        g2 = _mm256_fnmadd_pd(a0, kz, g2);
        g3 = _mm256_fnmadd_pd(a1, kx, g3);
        g4 = _mm256_fnmadd_pd(a1, ky, g4);
        g5 = _mm256_fnmadd_pd(a1, kz, g5);
        g6 = _mm256_fnmadd_pd(a2, kx, g6);
        g7 = _mm256_fnmadd_pd(a2, ky, g7);
        g8 = _mm256_fnmadd_pd(a2, kz, g8);
    }
    /* The twelve horizontal sums four at a time: hadd pairs neighbours,
     * the lane swap and one add finish (v0 + v1) + (v2 + v3), the same
     * order as hsum4, so results are unchanged; storing each register and
     * adding its four doubles cost about twice the instructions. */
    {
        double r[12];
        _mm256_storeu_pd(r + 0, hsum4x4(w0, w1, w2, g0));
        _mm256_storeu_pd(r + 4, hsum4x4(g1, g2, g3, g4));
        _mm256_storeu_pd(r + 8, hsum4x4(g5, g6, g7, g8));
        memcpy(w, r, 3 * sizeof *w);
        memcpy(gr, r + 3, 9 * sizeof *gr);
    }
}
#endif

static ws_status turb_field_sample(const void *impl, double t,
                                   const double pos[3], ws_wind_sample *out)
{
    const turb_field *f = impl;
    double dt = t - f->t0, x[3];
    int i;
    if (f->zero) {
        memset(out, 0, sizeof *out);
        return WS_OK;
    }
    /* every field of out is written below: the sums, then dW/dt */
    for (i = 0; i < 3; i++)
        x[i] = pos[i] - f->advect[i] * dt;
#ifdef WS_FIELD_AVX2
    if (f->use_avx2)
        field_sums_avx2(f, x, out->wind_ned_mps, out->grad_ned_ps);
    else
#endif
        field_sums(f, x, out->wind_ned_mps, out->grad_ned_ps);
    /* frozen field carried by advect: dW/dt = -(grad W) advect */
    for (i = 0; i < 3; i++) {
        const double *G = out->grad_ned_ps + 3 * i;
        out->dwdt_ned_mps2[i] =
            -(G[0] * f->advect[0] + G[1] * f->advect[1] + G[2] * f->advect[2]);
    }
    return WS_OK;
}

int ws__turb_field_avx2(void)
{
#ifdef WS_FIELD_AVX2
    return ws__cpu_avx2_fma();
#else
    return 0;
#endif
}

ws_status ws__turb_field_use_simd(ws_wind *wind, int on)
{
    turb_field *f;
    if (!wind || wind->sample != turb_field_sample)
        return WS_E_INVALID;
    f = wind->impl;
    f->use_avx2 = on && ws__turb_field_avx2();
    return WS_OK;
}

void ws_turb_field_params_init(ws_turb_field_params *p)
{
    if (!p)
        return;
    memset(p, 0, sizeof *p);
    p->struct_size = (uint32_t)sizeof *p;
    p->n_modes = 128;
    p->seed = 1;
    p->wavelength_min_m = 10.0;
    p->wavelength_max_m = 0.0;
    /* moderate at 300 m cannot fail */
    (void)ws_turb_field_preset(p, WS_TURB_MODERATE, 300.0);
}

ws_status ws_turb_field_preset(ws_turb_field_params *p, int32_t severity,
                               double height_m)
{
    ws_turb_mil_scales sc;
    ws_status rc;
    if (!p)
        return WS_E_NULL;
    rc = ws_turb_mil_scales_at(height_m, severity, WS_TURB_VON_KARMAN, &sc);
    if (rc != WS_OK)
        return rc;
    p->sigma_mps = sqrt((sc.sigma_mps[0] * sc.sigma_mps[0] +
                         sc.sigma_mps[1] * sc.sigma_mps[1] +
                         sc.sigma_mps[2] * sc.sigma_mps[2]) /
                        3.0);
    p->scale_m = sc.scale_m[0];
    return WS_OK;
}

/* Von Karman energy spectrum shape, E(k) / (sigma^2 L) up to the constant
 * (55/9) Gamma(5/6) / (sqrt(pi) Gamma(1/3)) * 1.339 = 1.9452, which the
 * band normalisation makes irrelevant. */
static double vk_shape(double L, double k)
{
    double x2 = (VK_A * L * k) * (VK_A * L * k);
    return x2 * x2 / pow(1.0 + x2, 17.0 / 6.0);
}

ws_status ws_wind_create_turb_field(const ws_turb_field_params *p,
                                    ws_wind **out, ws_error *err)
{
    turb_field *f;
    double lmax, kmin, kmax, dlk, sumE = 0.0, gain, gsum = 0.0;
    int32_t n, N;
    if (!out)
        return ws__error(err, WS_E_NULL, "output pointer is NULL");
    *out = NULL;   /* on every failure (doc/api.md, conventions) */
    if (!p)
        return ws__error(err, WS_E_NULL, "NULL argument");
    if (p->struct_size != sizeof *p)
        return ws__error(err, WS_E_VERSION,
                         "ws_turb_field_params.struct_size %u, expected %u "
                         "(call ws_turb_field_params_init)",
                         (unsigned)p->struct_size, (unsigned)sizeof *p);
    if (!isfinite(p->sigma_mps) || !isfinite(p->scale_m) ||
        !isfinite(p->wavelength_min_m) || !isfinite(p->wavelength_max_m) ||
        !ws__all_finite(p->advect_ned_mps, 3) || !isfinite(p->t0_s))
        return ws__error(err, WS_E_NONFINITE,
                         "turbulence field parameter is not finite");
    if (p->n_modes < 1 || p->n_modes > MAX_MODES)
        return ws__error(err, WS_E_RANGE, "n_modes %d not in 1..%d",
                         (int)p->n_modes, MAX_MODES);
    /* Bounds far outside any atmospheric turbulence, inside which the
     * spectrum and the mode sums stay well within double precision. */
    if (!(p->sigma_mps >= 0.0 && p->sigma_mps <= 1e3) ||
        !(p->scale_m >= 1e-3 && p->scale_m <= 1e7))
        return ws__error(err, WS_E_RANGE,
                         "sigma %g m/s must be in 0 .. 1000 and scale %g m "
                         "in 1 mm .. 1e7 m",
                         p->sigma_mps, p->scale_m);
    if (p->wavelength_max_m < 0.0)
        return ws__error(err, WS_E_RANGE,
                         "wavelength_max_m %g < 0 (0 selects 20 L)",
                         p->wavelength_max_m);
    lmax = p->wavelength_max_m > 0.0 ? p->wavelength_max_m : 20.0 * p->scale_m;
    if (!(p->wavelength_min_m >= 1e-3) || !(lmax > p->wavelength_min_m) ||
        !(lmax <= 1e7))
        return ws__error(err, WS_E_RANGE,
                         "wavelengths %g .. %g m: need 1 mm <= min < max "
                         "<= 1e7 m",
                         p->wavelength_min_m, lmax);
    N = p->n_modes;
    f = calloc(1, sizeof *f);
    if (!f)
        return ws__error(err, WS_E_NOMEM, "out of memory");
    f->nblk = (N + BLK - 1) / BLK;
    f->blk = calloc((size_t)f->nblk, sizeof *f->blk);
    if (!f->blk) {
        turb_field_destroy(f);
        return ws__error(err, WS_E_NOMEM, "out of memory for %d modes",
                         (int)N);
    }
    f->n = N;
    memcpy(f->advect, p->advect_ned_mps, sizeof f->advect);
    f->t0 = p->t0_s;
    kmin = 2.0 * WS_PI / lmax;
    kmax = 2.0 * WS_PI / p->wavelength_min_m;
    dlk = log(kmax / kmin) / (double)N;
    /* shells: k_n at the log-midpoint of [kmin e^{n dlk}, kmin e^{(n+1)dlk}],
     * dk_n = k_n dlk (midpoint rule in ln k) */
    for (n = 0; n < N; n++) {
        double kn = kmin * exp(((double)n + 0.5) * dlk);
        sumE += vk_shape(p->scale_m, kn) * kn * dlk;
    }
    /* realised energy sum_n A_n^2 = (3/2) sigma^2, i.e. sigma^2 per
     * component; A_n^2 = gain E_shape(k_n) dk_n */
    gain = sumE > 0.0 ? 1.5 * p->sigma_mps * p->sigma_mps / sumE : 0.0;
    for (n = 0; n < N; n++) {
        turb_block *m = &f->blk[n / BLK];
        int jj = n % BLK;
        double kv[3], cv[3];
        double kn = kmin * exp(((double)n + 0.5) * dlk);
        double A = sqrt(gain * vk_shape(p->scale_m, kn) * kn * dlk);
        double ct = 2.0 * u01(p->seed, (uint64_t)n, 0) - 1.0; /* cos theta */
        double st = sqrt(fmax(0.0, 1.0 - ct * ct));
        double ph = 2.0 * WS_PI * u01(p->seed, (uint64_t)n, 1);
        double al = 2.0 * WS_PI * u01(p->seed, (uint64_t)n, 2);
        double kh[3], e1[3], e2[3], dot;
        int i;
        kh[0] = st * cos(ph);
        kh[1] = st * sin(ph);
        kh[2] = ct;
        /* e1, e2: orthonormal basis of the plane normal to kh */
        if (fabs(kh[2]) < 0.9) {
            double z[3] = {0.0, 0.0, 1.0};
            ws__cross(kh, z, e1);
        } else {
            double x[3] = {1.0, 0.0, 0.0};
            ws__cross(kh, x, e1);
        }
        dot = sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
        for (i = 0; i < 3; i++)
            e1[i] /= dot;
        ws__cross(kh, e1, e2);
        for (i = 0; i < 3; i++) {
            kv[i] = kn * kh[i];
            cv[i] = 2.0 * A * (cos(al) * e1[i] + sin(al) * e2[i]);
        }
        /* remove the rounding residue of c.k so div W is zero to the
         * rounding of the sample sums */
        dot = (cv[0] * kv[0] + cv[1] * kv[1] + cv[2] * kv[2]) / (kn * kn);
        for (i = 0; i < 3; i++)
            cv[i] -= dot * kv[i];
        m->kx[jj] = kv[0];
        m->ky[jj] = kv[1];
        m->kz[jj] = kv[2];
        m->cx[jj] = cv[0];
        m->cy[jj] = cv[1];
        m->cz[jj] = cv[2];
        m->psi[jj] = 2.0 * WS_PI * u01(p->seed, (uint64_t)n, 3);
        /* mean over space of |grad|_F^2 of this mode: |c|^2 |k|^2 / 2 */
        gsum += 0.5 * (cv[0] * cv[0] + cv[1] * cv[1] + cv[2] * cv[2]) * kn *
                kn;
    }
    f->zero = p->sigma_mps == 0.0;
    f->info.sigma_mps = p->sigma_mps;
    f->info.scale_m = p->scale_m;
    f->info.k_min_radpm = kmin;
    f->info.k_max_radpm = kmax;
    f->info.n_modes = N;
    /* relative to the full von Karman E(k) = C sigma^2 L shape(k); with
     * the normalisation above it is 1 / (the band's share of the energy),
     * independent of sigma */
    f->info.spectrum_gain =
        gain > 0.0 ? gain / (VK_C * p->sigma_mps * p->sigma_mps * p->scale_m)
                   : 0.0;
    f->info.grad_rms_ps = sqrt(gsum / 9.0);
    {
        ws_status rc = ws__wind_new("turbulence-field", turb_field_sample,
                                    turb_field_destroy, f, out, err);
        if (rc == WS_OK) {
            (*out)->zero_mean = 1;   /* its space mean is zero */
            ws__turb_field_use_simd(*out, 1);
        }
        return rc;
    }
}

ws_status ws_turb_field_get_info(const ws_wind *wind, ws_turb_field_info *out)
{
    if (!wind || !out)
        return WS_E_NULL;
    if (wind->sample != turb_field_sample)
        return WS_E_INVALID;
    *out = ((const turb_field *)wind->impl)->info;
    return WS_OK;
}
