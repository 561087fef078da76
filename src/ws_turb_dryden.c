/*
 * ws_turb_dryden.c -- MIL-F-8785C / MIL-HDBK-1797 low-altitude turbulence
 * (Dryden and von Karman) as a ws_wind: linear gusts u_g, v_g, w_g and
 * gust rates p_g, q_g, r_g along a straight track.
 *
 * Why a frozen function of the along-track coordinate instead of shaping
 * filters stepped by the host: a ws_wind is an immutable, pure function of
 * (t, position) shared between threads, and a stepped filter depends on the
 * host's step size.  Here the whole realisation is synthesised once, at
 * creation, on a fixed node grid in xi (metres along the track) from the
 * model PSDs (Taylor's frozen-field hypothesis, the same hypothesis under
 * which the MIL time-domain filters H(s) are derived from the spatial
 * spectra Phi(Omega) with omega = V Omega).  Any host rate, and any RK4
 * substep, samples the same continuous function.  The derivation of the
 * gradient that carries p_g, q_g, r_g into Eq. 2.6 and Eq. 2.17 is in
 * doc/theory-turbulence.md.
 *
 * Units inside: SI (the MIL length formulas are evaluated in ft).
 */
#include "ws_internal.h"

#include <stdlib.h>
#include <string.h>

#define FT 0.3048
#define KT (1852.0 / 3600.0)
#define VK_A 1.339           /* von Karman constant of MIL-F-8785C       */
#define MAX_LOG2_NODES 21

/* ---- counter-based random numbers (shared pattern with the field) --- */
/* splitmix64 finaliser: a bijective 64-bit mixer (Steele et al. 2014).
 * A deviate is a pure function of (seed, stream, index): no state, no
 * ordering dependence. */
static uint64_t mix64(uint64_t z)
{
    z += 0x9E3779B97F4A7C15ULL;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

static double u01(uint64_t seed, uint64_t stream, uint64_t index)
{
    uint64_t h = mix64(mix64(seed ^ mix64(stream)) + index);
    /* (0, 1]: 53 random bits, never 0 so log() in Box-Muller is finite */
    return ((double)(h >> 11) + 1.0) * (1.0 / 9007199254740992.0);
}

/* Two independent N(0,1) deviates (Box-Muller). */
static void normal2(uint64_t seed, uint64_t stream, uint64_t k, double *g1,
                    double *g2)
{
    double r = sqrt(-2.0 * log(u01(seed, stream, 2 * k)));
    double th = 2.0 * WS_PI * u01(seed, stream, 2 * k + 1);
    *g1 = r * cos(th);
    *g2 = r * sin(th);
}

/* ---- radix-2 complex FFT, x_n = sum_k X_k exp(+2 pi i k n / N) ------ */
static void fft_inverse(double *re, double *im, size_t n, const double *cs,
                        const double *sn)
{
    size_t i, j, len;
    for (i = 1, j = 0; i < n; i++) { /* bit reversal */
        size_t bit = n >> 1;
        for (; j & bit; bit >>= 1)
            j ^= bit;
        j ^= bit;
        if (i < j) {
            double t = re[i];
            re[i] = re[j];
            re[j] = t;
            t = im[i];
            im[i] = im[j];
            im[j] = t;
        }
    }
    for (len = 2; len <= n; len <<= 1) {
        size_t half = len >> 1, step = n / len, s;
        for (s = 0; s < n; s += len) {
            size_t m;
            for (m = 0; m < half; m++) {
                double wr = cs[m * step], wi = sn[m * step];
                size_t a = s + m, b = a + half;
                double xr = re[b] * wr - im[b] * wi;
                double xi = re[b] * wi + im[b] * wr;
                re[b] = re[a] - xr;
                im[b] = im[a] - xi;
                re[a] += xr;
                im[a] += xi;
            }
        }
    }
}

/* ---- MIL-F-8785C low altitude ------------------------------------- */
double ws_turb_w20_mps(int32_t severity)
{
    switch (severity) {
    case WS_TURB_NONE: return 0.0;
    case WS_TURB_LIGHT: return 15.0 * KT;
    case WS_TURB_MODERATE: return 30.0 * KT;
    case WS_TURB_SEVERE: return 45.0 * KT;
    default: return NAN;
    }
}

ws_status ws_turb_mil_low_altitude(double height_m, double w20_mps,
                                   ws_turb_mil_scales *out)
{
    double h, f;
    if (!out)
        return WS_E_NULL;
    if (!isfinite(height_m) || !isfinite(w20_mps))
        return WS_E_NONFINITE;
    if (w20_mps < 0.0 || height_m < 0.0 || height_m > 1000.0 * FT)
        return WS_E_RANGE;
    h = height_m / FT;
    if (h < 10.0)
        h = 10.0; /* MIL-F-8785C lower limit (JSBSim clips the same) */
    f = 0.177 + 0.000823 * h;
    out->sigma_mps[2] = 0.1 * w20_mps;
    out->sigma_mps[0] = out->sigma_mps[1] = out->sigma_mps[2] / pow(f, 0.4);
    out->scale_m[2] = h * FT;
    out->scale_m[0] = out->scale_m[1] = h / pow(f, 1.2) * FT;
    return WS_OK;
}

/* MIL-F-8785C Fig. 7 (p. 49): rms intensity, ft/s, against altitude, ft,
 * for the probability-of-exceedance curves of 3.7.2.1's light (1e-2),
 * moderate (1e-3) and severe (1e-5) turbulence: rows 3, 4 and 6 of the
 * seven curves as transcribed in JSBSim (src/models/atmosphere/
 * FGWinds.cpp), linear between the altitudes. */
#define POE_N 12
static const double POE_H_FT[POE_N] = {500.0,   1750.0,  3750.0,  7500.0,
                                       15000.0, 25000.0, 35000.0, 45000.0,
                                       55000.0, 65000.0, 75000.0, 80000.0};
static const double POE_SIGMA_FPS[3][POE_N] = {
    {6.6, 6.9, 7.4, 6.7, 4.6, 2.7, 0.4, 0.0, 0.0, 0.0, 0.0, 0.0},
    {8.6, 9.6, 10.6, 10.1, 8.0, 6.6, 5.0, 4.2, 2.7, 0.0, 0.0, 0.0},
    {15.6, 17.6, 23.0, 23.6, 22.1, 20.0, 16.0, 15.1, 12.1, 7.9, 6.2, 5.1}};

/* Medium/high altitude (h_ft >= 2000): isotropic, sigma from Fig. 7, and
 * L_u = L_v = L_w = 1750 ft (Dryden) or 2500 ft (von Karman), the 8785C
 * lengths (3.7.2.1). */
static void mil_high_altitude(double h_ft, int32_t severity, int32_t form,
                              ws_turb_mil_scales *out)
{
    double s = 0.0, L = (form == WS_TURB_DRYDEN ? 1750.0 : 2500.0) * FT;
    int c, k;
    if (severity != WS_TURB_NONE) {
        const double *row = POE_SIGMA_FPS[severity - 1];
        for (k = 0; k + 2 < POE_N && h_ft > POE_H_FT[k + 1]; k++)
            ;
        s = row[k] + (row[k + 1] - row[k]) * (h_ft - POE_H_FT[k]) /
                         (POE_H_FT[k + 1] - POE_H_FT[k]);
        s *= FT;
    }
    for (c = 0; c < 3; c++) {
        out->sigma_mps[c] = s;
        out->scale_m[c] = L;
    }
}

ws_status ws_turb_mil_scales_at(double height_m, int32_t severity,
                                int32_t form, ws_turb_mil_scales *out)
{
    ws_turb_mil_scales lo, hi;
    double h, f;
    int c;
    if (!out)
        return WS_E_NULL;
    if (!isfinite(height_m))
        return WS_E_NONFINITE;
    if (severity < WS_TURB_NONE || severity > WS_TURB_SEVERE ||
        (form != WS_TURB_DRYDEN && form != WS_TURB_VON_KARMAN))
        return WS_E_OPTION;
    h = height_m / FT;
    if (h < 0.0 || h > POE_H_FT[POE_N - 1])
        return WS_E_RANGE;
    if (h <= 1000.0)
        return ws_turb_mil_low_altitude(height_m, ws_turb_w20_mps(severity),
                                        out);
    mil_high_altitude(h > 2000.0 ? h : 2000.0, severity, form, &hi);
    if (h >= 2000.0) {
        *out = hi;
        return WS_OK;
    }
    /* 1000-2000 ft: linear between the two models' values at the ends
     * (3.7.2.1); at 1000 ft the low-altitude model is isotropic (the
     * factor 0.177 + 0.000823 h is 1) */
    (void)ws_turb_mil_low_altitude(1000.0 * FT, ws_turb_w20_mps(severity),
                                   &lo);
    f = (h - 1000.0) / 1000.0;
    for (c = 0; c < 3; c++) {
        out->sigma_mps[c] = lo.sigma_mps[c] +
                            f * (hi.sigma_mps[c] - lo.sigma_mps[c]);
        out->scale_m[c] = lo.scale_m[c] + f * (hi.scale_m[c] - lo.scale_m[c]);
    }
    return WS_OK;
}

/* One-sided MIL-F-8785C spatial PSDs, Omega in rad/m, variance =
 * integral over Omega >= 0.  chan 0 = u (longitudinal), 1 = v, 2 = w
 * (transverse), 3 = p. */
/* Largest accepted band gain: the realised PSD is gain^2 times the
 * model's inside the band (doc/theory-turbulence.md); 1.5 is 2.25x. */
#define WS_TURB_MAX_GAIN 1.5
static const char *const CH_NAME[4] = {"u", "v", "w", "p"};

static double mil_psd(int form, int chan, double sigma, double L, double b,
                      double om)
{
    double x;
    if (chan == 3) { /* p_g, MIL-F-8785C (same for both forms) */
        double c = 4.0 * b / WS_PI;
        return sigma * sigma / L * 0.8 * pow(WS_PI * L / (4.0 * b), 1.0 / 3.0) /
               (1.0 + c * c * om * om);
    }
    if (form == WS_TURB_DRYDEN) {
        x = L * om;
        if (chan == 0)
            return sigma * sigma * 2.0 * L / WS_PI / (1.0 + x * x);
        return sigma * sigma * L / WS_PI * (1.0 + 3.0 * x * x) /
               ((1.0 + x * x) * (1.0 + x * x));
    }
    x = VK_A * L * om;
    if (chan == 0)
        return sigma * sigma * 2.0 * L / WS_PI / pow(1.0 + x * x, 5.0 / 6.0);
    return sigma * sigma * L / WS_PI * (1.0 + 8.0 / 3.0 * x * x) /
           pow(1.0 + x * x, 11.0 / 6.0);
}

/* ---- the wind ------------------------------------------------------ */
/* per node: u, v, w, p, q, r, then their xi-derivatives (per m): all six
 * are C1 cubic Hermite interpolants of exact spectral node values */
enum { N_CH = 6, N_VAL = 12 };

typedef struct turb_mil {
    int32_t clock;
    int32_t zero;                 /* exactly zero field */
    size_t n;                     /* nodes, power of two */
    double dx, inv_dx;
    double cpsi, spsi;            /* track heading */
    double origin[3], advect[3];
    double airspeed, t0;
    ws_turb_info info;
    double *node;                 /* n * N_VAL */
} turb_mil;

static const char turb_mil_kind[] = "turbulence-mil";

static void turb_mil_destroy(void *impl)
{
    turb_mil *m = impl;
    if (m) {
        free(m->node);
        free(m);
    }
}

/* Along-track coordinate for (t, pos). */
static double turb_xi(const turb_mil *m, double t, const double pos[3])
{
    if (m->clock == WS_TURB_CLOCK_TIME)
        return m->airspeed * (t - m->t0);
    {
        double dt = t - m->t0;
        double dxn = pos[0] - m->origin[0] - m->advect[0] * dt;
        double dxe = pos[1] - m->origin[1] - m->advect[1] * dt;
        return m->cpsi * dxn + m->spsi * dxe;
    }
}

/* Gusts (path axes) and along-track derivatives d[3] at xi.  0, or -1
 * when xi is not finite (t or the position far enough out that the
 * track coordinate overflows): nothing written then. */
static int turb_eval(const turb_mil *m, double xi, double g[6], double d[3])
{
    double s = xi * m->inv_dx;
    int64_t is;
    if (!isfinite(s))
        return -1; /* fmod would give NaN, and NaN has no int64_t */
    if (!(fabs(s) < 4.0e18)) /* keep the integer conversion defined */
        s = fmod(s, (double)m->n);
    is = (int64_t)s; /* floor without a libm call */
    double fl, f;
    size_t i0, i1;
    const double *a, *b;
    double h00, h10, h01, h11, e00, e10, e11;
    int c;
    /* n is a power of two: the periodic index is the low bits of the
     * two's-complement integer (|s| < 2^62 for any sane xi) */
    if ((double)is > s)
        is -= 1;
    fl = (double)is;
    f = s - fl;
    i0 = (size_t)((uint64_t)is & (uint64_t)(m->n - 1));
    i1 = (i0 + 1) & (m->n - 1);
    a = m->node + i0 * N_VAL;
    b = m->node + i1 * N_VAL;
    /* cubic Hermite with node derivatives: C1, its derivative is the
     * along-track gradient (consistent with the values) */
    h00 = (1.0 + 2.0 * f) * (1.0 - f) * (1.0 - f);
    h10 = f * (1.0 - f) * (1.0 - f);
    h01 = f * f * (3.0 - 2.0 * f);
    h11 = f * f * (f - 1.0);
    e00 = 6.0 * f * (f - 1.0) * m->inv_dx; /* d h00 / dxi = -d h01 / dxi */
    e10 = 1.0 - 4.0 * f + 3.0 * f * f;
    e11 = 3.0 * f * f - 2.0 * f;
    for (c = 0; c < N_CH; c++)
        g[c] = h00 * a[c] + h01 * b[c] +
               m->dx * (h10 * a[N_CH + c] + h11 * b[N_CH + c]);
    for (c = 0; c < 3; c++)
        d[c] = e00 * (a[c] - b[c]) + e10 * a[N_CH + c] + e11 * b[N_CH + c];
    return 0;
}

static ws_status turb_mil_sample(const void *impl, double t,
                                 const double pos[3], ws_wind_sample *out)
{
    const turb_mil *m = impl;
    double g[6], d[3], G[9];
    double c = m->cpsi, sn = m->spsi, *E = out->grad_ned_ps;
    double h00, h01, h10, h11;
    int i;
    memset(out, 0, sizeof *out);
    if (m->zero)
        return WS_OK;
    if (turb_eval(m, turb_xi(m, t, pos), g, d) != 0)
        return WS_E_NONFINITE;
    /* path-axis gradient: half curl = (p_g, -q_g, -r_g), column x = d,
     * trace 0 (doc/theory-turbulence.md, "gradient") */
    G[0] = d[0];
    G[1] = d[1] + 2.0 * g[5];
    G[2] = d[2] - 2.0 * g[4];
    G[3] = d[1];
    G[4] = 0.0;
    G[5] = -g[3];
    G[6] = d[2];
    G[7] = g[3];
    G[8] = -d[0];
    /* F_E = R * path with R = [c -s 0; s c 0; 0 0 1] (heading psi):
     * W_E = R W_P, grad_E = R G R^T, written out for the 2x2 block */
    out->wind_ned_mps[0] = c * g[0] - sn * g[1];
    out->wind_ned_mps[1] = sn * g[0] + c * g[1];
    out->wind_ned_mps[2] = g[2];
    /* horizontal block: R2 H R2^T via T = R2 H first */
    h00 = c * G[0] - sn * G[3];
    h01 = c * G[1] - sn * G[4];
    h10 = sn * G[0] + c * G[3];
    h11 = sn * G[1] + c * G[4];
    E[0] = h00 * c - h01 * sn;
    E[1] = h00 * sn + h01 * c;
    E[3] = h10 * c - h11 * sn;
    E[4] = h10 * sn + h11 * c;
    E[2] = c * G[2] - sn * G[5];
    E[5] = sn * G[2] + c * G[5];
    E[6] = G[6] * c - G[7] * sn;
    E[7] = G[6] * sn + G[7] * c;
    E[8] = G[8];
    if (m->clock == WS_TURB_CLOCK_TRACK) {
        /* frozen field carried by advect: dW/dt = -(grad W) advect */
        double v[3];
        ws__mat3_vec(out->grad_ned_ps, m->advect, v);
        for (i = 0; i < 3; i++)
            out->dwdt_ned_mps2[i] = -v[i];
    }
    /* TIME clock: partial dW/dt = 0, the Taylor reading; the along-track
     * gradient times the ground speed carries the rate of change. */
    return WS_OK;
}

void ws_turb_params_init(ws_turb_params *p)
{
    if (!p)
        return;
    memset(p, 0, sizeof *p);
    p->struct_size = (uint32_t)sizeof *p;
    p->form = WS_TURB_DRYDEN;
    p->clock = WS_TURB_CLOCK_TRACK;
    p->seed = 1;
    p->height_m = 300.0;
    p->w20_mps = 30.0 * KT;
    p->intensity_scale = 1.0;
    p->span_m = 108.0 * FT; /* B727 */
    p->airspeed_mps = 70.0;
    p->period_m = 65536.0;
}

static ws_status check_params(const ws_turb_params *p, ws_error *err)
{
    int i;
    if (p->struct_size != sizeof *p)
        return ws__error(err, WS_E_VERSION,
                         "ws_turb_params.struct_size %u, expected %u "
                         "(call ws_turb_params_init)",
                         (unsigned)p->struct_size, (unsigned)sizeof *p);
    if (p->form != WS_TURB_DRYDEN && p->form != WS_TURB_VON_KARMAN)
        return ws__error(err, WS_E_OPTION, "unknown turbulence form %d",
                         (int)p->form);
    if (p->clock != WS_TURB_CLOCK_TRACK && p->clock != WS_TURB_CLOCK_TIME)
        return ws__error(err, WS_E_OPTION, "unknown turbulence clock %d",
                         (int)p->clock);
    if (p->use_custom != 0 && p->use_custom != 1)
        return ws__error(err, WS_E_OPTION, "use_custom = %ld, not 0 or 1",
                         (long)p->use_custom);
    if (!isfinite(p->height_m) || !isfinite(p->w20_mps) ||
        !ws__all_finite(p->sigma_mps, 3) || !ws__all_finite(p->scale_m, 3) ||
        !isfinite(p->intensity_scale) || !isfinite(p->span_m) ||
        !isfinite(p->track_heading_rad) ||
        !ws__all_finite(p->track_origin_ned_m, 3) ||
        !ws__all_finite(p->advect_ned_mps, 3) || !isfinite(p->airspeed_mps) ||
        !isfinite(p->t0_s) || !isfinite(p->period_m) ||
        !isfinite(p->spacing_m))
        return ws__error(err, WS_E_NONFINITE,
                         "turbulence parameter is not finite");
    if (p->intensity_scale < 0.0)
        return ws__error(err, WS_E_RANGE, "intensity_scale %g < 0",
                         p->intensity_scale);
    if (!(p->span_m > 0.0))
        return ws__error(err, WS_E_RANGE, "span_m %g must be > 0",
                         p->span_m);
    if (p->clock == WS_TURB_CLOCK_TIME && !(p->airspeed_mps > 0.0))
        return ws__error(err, WS_E_RANGE, "airspeed_mps %g must be > 0",
                         p->airspeed_mps);
    if (!(p->period_m > 0.0) || p->spacing_m < 0.0)
        return ws__error(err, WS_E_RANGE,
                         "period_m %g must be > 0 and spacing_m %g >= 0",
                         p->period_m, p->spacing_m);
    if (p->use_custom) {
        for (i = 0; i < 3; i++)
            if (p->sigma_mps[i] < 0.0 || !(p->scale_m[i] > 0.0))
                return ws__error(err, WS_E_RANGE,
                                 "custom sigma[%d] %g must be >= 0 and "
                                 "scale[%d] %g > 0",
                                 i, p->sigma_mps[i], i, p->scale_m[i]);
    } else {
        if (p->w20_mps < 0.0)
            return ws__error(err, WS_E_RANGE, "w20_mps %g < 0", p->w20_mps);
        if (p->height_m > 1000.0 * FT)
            return ws__error(err, WS_E_RANGE,
                             "height %g m above the MIL-F-8785C low-altitude "
                             "band (304.8 m), where W20 does not set the "
                             "intensity: use ws_turb_mil_scales_at (by "
                             "severity) with use_custom",
                             p->height_m);
    }
    return WS_OK;
}

/* Fill node column `col` (stride N_VAL) with the real part of
 * sum_k X_k exp(2 pi i k n / N); re/im are overwritten. */
static void synth(turb_mil *m, double *re, double *im, const double *cs,
                  const double *sn, int col)
{
    size_t i;
    fft_inverse(re, im, m->n, cs, sn);
    for (i = 0; i < m->n; i++)
        m->node[i * N_VAL + col] = re[i];
}

ws_status ws_wind_create_turb_mil(const ws_turb_params *p, ws_wind **out,
                                  ws_error *err)
{
    ws_turb_mil_scales sc;
    turb_mil *m;
    double lmin, dx, P, dom, b, sigp;
    double *re = NULL, *im = NULL, *cs = NULL, *sn = NULL;
    double *zr[N_CH] = {NULL, NULL, NULL, NULL, NULL, NULL};
    double *zi[N_CH] = {NULL, NULL, NULL, NULL, NULL, NULL};
    double var_q = 0.0, var_r = 0.0;
    size_t n, k, half;
    int c, log2n;
    ws_status rc;

    if (!out)
        return ws__error(err, WS_E_NULL, "output pointer is NULL");
    *out = NULL;   /* on every failure (doc/api.md, conventions) */
    if (!p)
        return ws__error(err, WS_E_NULL, "NULL argument");
    rc = check_params(p, err);
    if (rc != WS_OK)
        return rc;
    if (p->use_custom) {
        memcpy(sc.sigma_mps, p->sigma_mps, sizeof sc.sigma_mps);
        memcpy(sc.scale_m, p->scale_m, sizeof sc.scale_m);
    } else {
        rc = ws_turb_mil_low_altitude(p->height_m, p->w20_mps, &sc);
        if (rc != WS_OK)
            return ws__error(err, rc, "bad MIL-F-8785C height or W20");
    }
    for (c = 0; c < 3; c++)
        sc.sigma_mps[c] *= p->intensity_scale;

    b = p->span_m;
    lmin = 3.0 * b / WS_PI;
    for (c = 0; c < 3; c++)
        if (sc.scale_m[c] < lmin)
            lmin = sc.scale_m[c];
    P = p->period_m;
    /* L/8: resolves the spectra to within 1-2 % of their variance, and an
     * RK4 host with V max_substep <= dx / 3 integrates the gusts to
     * convergence (doc/theory-turbulence.md, "integration step") */
    dx = p->spacing_m > 0.0 ? p->spacing_m : lmin / 8.0;
    if (!(dx > 0.0) || !(P / dx < 1e12)) /* keep the log2 below defined */
        return ws__error(err, WS_E_RANGE,
                         "period %g m / spacing %g m: too many nodes", P, dx);
    if (p->spacing_m > 0.0) { /* honour the request: spacing <= dx */
        for (log2n = 4; log2n <= MAX_LOG2_NODES; log2n++)
            if (ldexp(1.0, log2n) * dx >= P)
                break;
    } else { /* automatic: the power of two nearest in log to P / dx */
        log2n = (int)floor(log2(P / dx) + 0.5);
        if (log2n < 4)
            log2n = 4;
    }
    if (log2n > MAX_LOG2_NODES)
        return ws__error(err, WS_E_RANGE,
                         "period %g m / spacing %g m needs more than 2^%d "
                         "nodes; shorten period_m or raise spacing_m",
                         P, dx, MAX_LOG2_NODES);
    n = (size_t)1 << log2n;
    dx = P / (double)n;
    dom = 2.0 * WS_PI / P;
    half = n / 2;

    m = calloc(1, sizeof *m);
    if (!m)
        return ws__error(err, WS_E_NOMEM, "out of memory");
    m->clock = p->clock;
    m->n = n;
    m->dx = dx;
    m->inv_dx = 1.0 / dx;
    m->cpsi = cos(p->track_heading_rad);
    m->spsi = sin(p->track_heading_rad);
    memcpy(m->origin, p->track_origin_ned_m, sizeof m->origin);
    {
        /* The field varies along x_P only, so only advect's along-track
         * part moves it: keep that part, and dW/dt = -(grad W) advect
         * below is then the exact partial derivative (a cross-track or
         * vertical part would add a rate the field does not have). */
        double a = m->cpsi * p->advect_ned_mps[0]
                   + m->spsi * p->advect_ned_mps[1];
        m->advect[0] = a * m->cpsi;
        m->advect[1] = a * m->spsi;
        m->advect[2] = 0.0;
    }
    m->airspeed = p->airspeed_mps;
    m->t0 = p->t0_s;
    memcpy(m->info.sigma_mps, sc.sigma_mps, sizeof sc.sigma_mps);
    memcpy(m->info.scale_m, sc.scale_m, sizeof sc.scale_m);
    m->info.spacing_m = dx;
    m->info.period_m = P;
    m->info.n_nodes = (int32_t)n;
    /* sigma_p^2 = integral of Phi_p: (sigma_w^2 / L_w) 0.8
     * (pi L_w / 4b)^(1/3) (pi / 2) (pi / 4b) */
    sigp = sc.sigma_mps[2] *
           sqrt(0.8 * pow(WS_PI * sc.scale_m[2] / (4.0 * b), 1.0 / 3.0) *
                WS_PI * WS_PI / (8.0 * b * sc.scale_m[2]));
    m->info.sigma_p_radps = sigp;
    m->zero = sc.sigma_mps[0] == 0.0 && sc.sigma_mps[1] == 0.0 &&
              sc.sigma_mps[2] == 0.0;

    m->node = calloc(n * N_VAL, sizeof *m->node);
    re = malloc(n * sizeof *re);
    im = malloc(n * sizeof *im);
    cs = malloc(half * sizeof *cs);
    sn = malloc(half * sizeof *sn);
    for (c = 0; c < N_CH; c++) {
        zr[c] = calloc(half, sizeof *zr[c]);
        zi[c] = calloc(half, sizeof *zi[c]);
    }
    for (c = 0; c < N_CH; c++)
        if (!zr[c] || !zi[c])
            break;
    if (!m->node || !re || !im || !cs || !sn || c < N_CH) {
        rc = ws__error(err, WS_E_NOMEM, "out of memory for %lu nodes",
                       (unsigned long)n);
        goto done;
    }
    for (k = 0; k < half; k++) {
        double a = 2.0 * WS_PI * (double)k / (double)n;
        cs[k] = cos(a);
        sn[k] = sin(a);
    }

    /* Spectral amplitudes: x(xi) = sum_k A_k (g1 cos + g2 sin)(Om_k xi)
     * = Re sum_k A_k (g1 - i g2) e^{i Om_k xi}, A_k^2 = Phi(Om_k) dOm,
     * for k = 1 .. n/2 - 1; the 4 channels use independent streams. */
    for (c = 0; c < 4 && !m->zero; c++) {
        /* p_g's PSD is written with sigma_w, L_w; its variance is sigp^2 */
        double sig = c < 3 ? sc.sigma_mps[c] : sc.sigma_mps[2];
        double L = c < 3 ? sc.scale_m[c] : sc.scale_m[2];
        double target = c < 3 ? sig * sig : sigp * sigp;
        double sum = 0.0, gain;
        for (k = 1; k < half; k++) {
            double A2 = mil_psd(p->form, c, sig, L, b, dom * (double)k) * dom;
            zr[c][k] = A2; /* temporarily the variance */
            sum += A2;
        }
        /* band gain: realised variance = model variance sig^2 */
        gain = sum > 0.0 ? sqrt(target / sum) : 0.0;
        /* A period or spacing so coarse that the band misses much of the
         * spectrum, or sigmas and scales so extreme that the sums
         * overflow, would give a field far from the model (or NaN):
         * refused rather than returned as if it were MIL-F-8785C. */
        if (!isfinite(target) || !isfinite(sum)) {
            rc = ws__error(err, WS_E_RANGE,
                           "sigma %g m/s and scale %g m of %s overflow the "
                           "spectrum in double precision",
                           sig, L, CH_NAME[c]);
            goto done;
        }
        if (!isfinite(gain) || gain > WS_TURB_MAX_GAIN) {
            rc = ws__error(err, WS_E_RANGE,
                           "the %g m x %lu-node realisation resolves too "
                           "little of the %s spectrum (band gain %g > %g): "
                           "lengthen period_m or shorten spacing_m",
                           P, (unsigned long)n, CH_NAME[c], gain,
                           WS_TURB_MAX_GAIN);
            goto done;
        }
        m->info.band_gain[c] = gain;
        for (k = 1; k < half; k++) {
            double g1, g2, A = gain * sqrt(zr[c][k]);
            normal2(p->seed, (uint64_t)c + 1, (uint64_t)k, &g1, &g2);
            zr[c][k] = A * g1;
            zi[c][k] = -A * g2;
        }
    }

    if (!m->zero) {
        /* q_g = dw/dx through 1/(1 + (4b/pi) s'), r_g = -dv/dx through
         * 1/(1 + (3b/pi) s'), s' = i Om (MIL-F-8785C forms in space):
         * their coefficients go to zr/zi[4], [5] */
        for (c = 0; c < 2; c++) {
            int src = c == 0 ? 2 : 1; /* w for q, v for r */
            double tau = (c == 0 ? 4.0 : 3.0) * b / WS_PI;
            double sgn = c == 0 ? 1.0 : -1.0;
            double g2 = m->info.band_gain[src] * m->info.band_gain[src];
            double var = 0.0;
            for (k = 1; k < half; k++) {
                double om = dom * (double)k;
                /* H = sgn i om / (1 + i om tau) */
                double den = 1.0 + om * om * tau * tau;
                double hr = sgn * om * om * tau / den, hi = sgn * om / den;
                zr[4 + c][k] = hr * zr[src][k] - hi * zi[src][k];
                zi[4 + c][k] = hr * zi[src][k] + hi * zr[src][k];
                var += (hr * hr + hi * hi) * g2 *
                       mil_psd(p->form, src, sc.sigma_mps[src],
                               sc.scale_m[src], b, om) * dom;
            }
            if (c == 0)
                var_q = var;
            else
                var_r = var;
        }
        /* values and exact xi-derivatives (multiply by i Om) */
        for (c = 0; c < N_CH; c++) {
            memset(re, 0, n * sizeof *re);
            memset(im, 0, n * sizeof *im);
            memcpy(re, zr[c], half * sizeof *re);
            memcpy(im, zi[c], half * sizeof *im);
            synth(m, re, im, cs, sn, c);
            memset(re, 0, n * sizeof *re);
            memset(im, 0, n * sizeof *im);
            for (k = 1; k < half; k++) {
                double om = dom * (double)k;
                re[k] = -om * zi[c][k];
                im[k] = om * zr[c][k];
            }
            synth(m, re, im, cs, sn, N_CH + c);
        }
    }
    m->info.sigma_q_radps = sqrt(var_q);
    m->info.sigma_r_radps = sqrt(var_r);
    rc = WS_OK;
done:
    free(re);
    free(im);
    free(cs);
    free(sn);
    for (c = 0; c < N_CH; c++) {
        free(zr[c]);
        free(zi[c]);
    }
    if (rc != WS_OK) {
        turb_mil_destroy(m);
        return rc;
    }
    if ((rc = ws__wind_new(turb_mil_kind, turb_mil_sample, turb_mil_destroy,
                           m, out, err)) == WS_OK)
        (*out)->zero_mean = 1;   /* a zero-mean random process */
    return rc;
}

static const turb_mil *as_mil(const ws_wind *w)
{
    if (!w || w->sample != turb_mil_sample)
        return NULL;
    return w->impl;
}

ws_status ws_turb_get_info(const ws_wind *wind, ws_turb_info *out)
{
    const turb_mil *m;
    if (!wind || !out)
        return WS_E_NULL;
    m = as_mil(wind);
    if (!m)
        return WS_E_INVALID;
    *out = m->info;
    return WS_OK;
}

ws_status ws_turb_gusts_at(const ws_wind *wind, double t_s,
                           const double pos_ned_m[3], double out_gusts[6])
{
    const turb_mil *m;
    double g[6], d[3];
    if (!wind || !pos_ned_m || !out_gusts)
        return WS_E_NULL;
    m = as_mil(wind);
    if (!m)
        return WS_E_INVALID;
    if (!isfinite(t_s) || !ws__all_finite(pos_ned_m, 3))
        return WS_E_NONFINITE;
    if (m->zero) {
        memset(out_gusts, 0, 6 * sizeof *out_gusts);
        return WS_OK;
    }
    if (turb_eval(m, turb_xi(m, t_s, pos_ned_m), g, d) != 0 ||
        !ws__all_finite(g, 6))
        return WS_E_NONFINITE;
    memcpy(out_gusts, g, sizeof g);
    return WS_OK;
}
