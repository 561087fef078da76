/*
 * ws_path.c -- wind diagnostics sampled along an intended straight path:
 * wind, gradients, along-track components, Chang's wind-shear parameter
 * N_S (Ch. V-2, Figs. 5.17-5.18) and Bowles' F-factor with its 1 km mean
 * (wind-models.md sect. 4).  Definitions and signs: header, ANALYTIC
 * SECTION; derivation in doc/theory-wind-models.md.
 *
 * The frame is F_E (NED) throughout: h = (cos psi, sin psi, 0) is the
 * horizontal track direction, e = (cos g cos psi, cos g sin psi, -sin g)
 * the path direction.
 */
#include "ws_internal.h"

#include <stdlib.h>
#include <string.h>

#define WS__PATH_DS_MIN_M 1e-3 /* smallest accepted sample spacing (m) */

static void fill_nan(ws_path_point *p)
{
    double nanv = nan("");
    int i;
    for (i = 0; i < 3; i++) {
        p->wind.wind_ned_mps[i] = nanv;
        p->wind.dwdt_ned_mps2[i] = nanv;
    }
    for (i = 0; i < 9; i++)
        p->wind.grad_ned_ps[i] = nanv;
    p->tailwind_mps = nanv;
    p->crosswind_mps = nanv;
    p->updraft_mps = nanv;
    p->dwx_dx_ps = nanv;
    p->dwx_dt_mps2 = nanv;
    p->ns_ps2 = nanv;
    p->f_factor = nanv;
}

/* Inertial speed u along the path direction e (unit) of an aircraft with
 * airspeed V in the wind W: the air-relative velocity u e - W has length
 * V, so u = e.W + sqrt(V^2 - |W|^2 + (e.W)^2) (the larger root: flying
 * forward through the air).  0 if no positive root exists (a wind that V
 * cannot overcome along e). */
static int ground_speed(const double W[3], const double e[3], double V,
                        double *u)
{
    double ew = e[0] * W[0] + e[1] * W[1] + e[2] * W[2];
    double ww = W[0] * W[0] + W[1] * W[1] + W[2] * W[2];
    double disc = V * V - ww + ew * ew;
    if (!(disc >= 0.0))
        return 0;
    *u = ew + sqrt(disc);
    return *u > 0.0;
}

/* The diagnostics of one sampled point (definitions: header), moving at
 * the inertial speed u along e with airspeed V. */
static void point_values(ws_path_point *p, const double h[3],
                         const double e[3], double cp, double sp, double V,
                         double u)
{
    const double *W = p->wind.wind_ned_mps, *G = p->wind.grad_ned_ps;
    double hgh = 0.0, hge = 0.0, hdt = 0.0, agl;
    int i, j;
    for (i = 0; i < 3; i++) {
        double gh = 0.0, ge = 0.0;
        for (j = 0; j < 3; j++) {
            gh += G[i * 3 + j] * h[j];
            ge += G[i * 3 + j] * e[j];
        }
        hgh += h[i] * gh;
        hge += h[i] * ge;
        hdt += h[i] * p->wind.dwdt_ned_mps2[i];
    }
    p->tailwind_mps = h[0] * W[0] + h[1] * W[1];
    p->crosswind_mps = -sp * W[0] + cp * W[1];
    p->updraft_mps = -W[2];
    p->dwx_dx_ps = hgh;
    /* the rate seen by the aircraft: local change plus transport at the
     * inertial velocity u e (wind-models.md sect. 4, V_g dWx/dx) */
    p->dwx_dt_mps2 = hdt + u * hge;
    agl = -p->pos_ned_m[2];
    /* Chang's N_S = (W_Z / Z)(dW_X/dX), W_Z down-positive, Z height */
    p->ns_ps2 = agl > 0.0 ? W[2] / agl * hgh : nan("");
    /* Bowles: F = (dWx/dt)/g - w_h/V, w_h up-positive, V the airspeed */
    p->f_factor = p->dwx_dt_mps2 / WS_G0 - p->updraft_mps / V;
}

/* Neumaier's compensated sum: *s + *c is the running total. */
static void ksum(double *s, double *c, double x)
{
    double t = *s + x;
    if (fabs(*s) >= fabs(x))
        *c += (*s - t) + x;
    else
        *c += (x - t) + *s;
    *s = t;
}

/* Integral of F, linear on the segment from point j to j+1, over the
 * part t0..t1 (0 <= t0 <= t1 <= 1, in segment units). */
static double seg_part(const ws_path_point *out, int32_t j, double t0,
                       double t1)
{
    double df = out[j + 1].f_factor - out[j].f_factor;
    double f0 = out[j].f_factor + df * t0, f1 = out[j].f_factor + df * t1;
    return 0.5 * (t1 - t0) * (f0 + f1);
}

ws_status ws_path_diagnostics(const ws_wind *wind, double t_s,
                              const double start_ned_m[3], double heading_rad,
                              double gamma_rad, double airspeed_mps,
                              double ds_m, int32_t n, ws_path_point *out,
                              ws_error *err)
{
    double cp, sp, cg, sg, tg, h[3], e[3];
    int32_t k;
    if (!wind || !start_ned_m || !out)
        return ws__error(err, WS_E_NULL, "NULL wind, start or output");
    if (!isfinite(t_s) || !ws__all_finite(start_ned_m, 3) ||
        !isfinite(heading_rad) || !isfinite(gamma_rad) ||
        !isfinite(airspeed_mps) || !isfinite(ds_m))
        return ws__error(err, WS_E_NONFINITE, "non-finite path argument");
    if (n < 1)
        return ws__error(err, WS_E_RANGE, "point count %d < 1", (int)n);
    if (!(airspeed_mps > 0.0))
        return ws__error(err, WS_E_RANGE, "airspeed (%g) must be > 0",
                         airspeed_mps);
    /* The 1 km mean counts 500/ds points per side in an int32_t; a spacing
     * below 1 mm is no meaningful sampling and would overflow that count. */
    if (!(ds_m >= WS__PATH_DS_MIN_M))
        return ws__error(err, WS_E_RANGE, "ds (%g m) must be >= %g m", ds_m,
                         WS__PATH_DS_MIN_M);
    if (!(fabs(gamma_rad) < 80.0 * WS_PI / 180.0))
        return ws__error(err, WS_E_RANGE, "|gamma| must be < 80 deg");

    cp = cos(heading_rad);
    sp = sin(heading_rad);
    cg = cos(gamma_rad);
    sg = sin(gamma_rad);
    tg = sg / cg;
    h[0] = cp;
    h[1] = sp;
    h[2] = 0.0;
    e[0] = cg * cp;
    e[1] = cg * sp;
    e[2] = -sg;

    {
        /* Point k is reached at t_k; the segment k -> k+1 (path length
         * ds / cos g) is flown at the inertial speed u, so
         * dt = (ds / cos g) * mean(1/u) (trapezoid, Heun): predicted with
         * u_k, the wind at k+1 sampled at the prediction, corrected with
         * that u, and sampled again at the corrected time, so every
         * point's wind is the one at its own t_k. */
        const double dl = ds_m / cg; /* path length per step */
        double tk = t_s, inv_u_prev = 1.0 / airspeed_mps;
        int have_prev = 0;
        for (k = 0; k < n; k++) {
            ws_path_point *p = &out[k];
            double s = ds_m * (double)k, u = 0.0;
            memset(p, 0, sizeof *p);
            p->s_m = s;
            p->pos_ned_m[0] = start_ned_m[0] + s * cp;
            p->pos_ned_m[1] = start_ned_m[1] + s * sp;
            p->pos_ned_m[2] = start_ned_m[2] - s * tg;
            if (k > 0) {
                /* still-air rate where the previous point had none */
                double inv0 = have_prev ? inv_u_prev : 1.0 / airspeed_mps;
                double tp = tk + dl * inv0, u1;
                ws_wind_sample w1;
                if (ws_wind_sample_at(wind, tp, p->pos_ned_m, &w1) ==
                        WS_OK &&
                    ground_speed(w1.wind_ned_mps, e, airspeed_mps, &u1))
                    tk += dl * 0.5 * (inv0 + 1.0 / u1);
                else /* no u at k: V for this end (the header's rule) */
                    tk += dl * 0.5 * (inv0 + 1.0 / airspeed_mps);
            }
            p->t_s = tk;
            p->status =
                ws_wind_sample_at(wind, p->t_s, p->pos_ned_m, &p->wind);
            if (p->status == WS_OK &&
                !ground_speed(p->wind.wind_ned_mps, e, airspeed_mps, &u))
                p->status = WS_E_RANGE; /* not flyable at V along e */
            if (p->status != WS_OK) {
                fill_nan(p);
                have_prev = 0;
                continue;
            }
            point_values(p, h, e, cp, sp, airspeed_mps, u);
            /* extreme but finite input (an airspeed of 1e300 m/s) can
             * overflow here: a failed point, not an OK one full of NaN */
            if (!isfinite(u) || !isfinite(p->f_factor)
                || !isfinite(p->dwx_dt_mps2) || !isfinite(p->dwx_dx_ps)
                || isinf(p->ns_ps2) || !isfinite(p->t_s)) {
                p->status = WS_E_NONFINITE;
                fill_nan(p);
                have_prev = 0;
                continue;
            }
            have_prev = 1;
            inv_u_prev = 1.0 / u;
        }
    }

    /* 1 km centred running mean of F: the integral of F, linear between
     * consecutive points, over exactly [s_k - 500, s_k + 500] divided by
     * its length.  The window is clipped at the path ends and at failed
     * points (a failed point breaks the run).  Exact ends matter when ds
     * does not divide 500 m: with whole points only, ds = 600 m would
     * "average" over nothing.
     *
     * O(n): both window ends move forward with k, so the whole segments
     * inside the window are a running sum (a segment enters once and
     * leaves once, compensated summation keeps the adds and removals from
     * drifting), plus the two partial segments at the ends. */
    {
        const double half = 500.0;
        /* segments per side that can reach the window's ends */
        int32_t m = (int32_t)ceil(half / ds_m - 1e-9);
        int32_t rs = 0, re = -1; /* current run of OK points [rs, re] */
        int32_t ja = 0, jb = 0;  /* whole segments summed: [ja, jb)    */
        double sum = 0.0, comp = 0.0;
        for (k = 0; k < n; k++) {
            ws_path_point *p = &out[k];
            double area, span, a, b, ca, fb;
            int32_t lo, hi, fa_k, fb_k;
            if (p->status != WS_OK) {
                p->f_factor_1km = nan("");
                p->f_factor_1km_span_m = 0.0;
                continue;
            }
            if (k > re) { /* first point of a new run */
                rs = k;
                re = k;
                while (re < n - 1 && out[re + 1].status == WS_OK)
                    re++;
                ja = jb = k;
                sum = comp = 0.0;
            }
            lo = k - rs < m ? rs : k - m;
            hi = re - k < m ? re : k + m;
            /* window in segment units relative to point k, clipped */
            a = -half / ds_m;
            b = half / ds_m;
            if (a < (double)(lo - k))
                a = (double)(lo - k);
            if (b > (double)(hi - k))
                b = (double)(hi - k);
            /* whole segments j (point j to j+1) with a <= j-k, j+1-k <= b */
            ca = ceil(a);
            fb = floor(b);
            fa_k = k + (int32_t)ca;
            fb_k = k + (int32_t)fb;
            for (; jb < fb_k; jb++)
                ksum(&sum, &comp,
                     0.5 * (out[jb].f_factor + out[jb + 1].f_factor));
            for (; ja < fa_k; ja++)
                ksum(&sum, &comp,
                     -0.5 * (out[ja].f_factor + out[ja + 1].f_factor));
            area = sum + comp;
            /* the partial segments at the two ends (a <= 0 <= b, so they
             * are distinct and lie within [lo, hi]) */
            if (ca > a)
                area += seg_part(out, k + (int32_t)ca - 1, a - (ca - 1.0),
                                 1.0);
            if (b > fb)
                area += seg_part(out, k + (int32_t)fb, 0.0, b - fb);
            span = (b - a) * ds_m;
            p->f_factor_1km = span > 0.0 ? area * ds_m / span : p->f_factor;
            p->f_factor_1km_span_m = span;
        }
    }
    return WS_OK;
}
