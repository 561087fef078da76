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

    for (k = 0; k < n; k++) {
        ws_path_point *p = &out[k];
        const double *G, *W;
        double s = ds_m * (double)k, ge[3], hgh = 0.0, hge = 0.0, hdt = 0.0;
        double agl;
        int i, j;
        memset(p, 0, sizeof *p);
        p->s_m = s;
        p->t_s = t_s + s / (airspeed_mps * cg);
        p->pos_ned_m[0] = start_ned_m[0] + s * cp;
        p->pos_ned_m[1] = start_ned_m[1] + s * sp;
        p->pos_ned_m[2] = start_ned_m[2] - s * tg;
        p->status =
            ws_wind_sample_at(wind, p->t_s, p->pos_ned_m, &p->wind);
        if (p->status != WS_OK) {
            fill_nan(p);
            continue;
        }
        W = p->wind.wind_ned_mps;
        G = p->wind.grad_ned_ps;
        for (i = 0; i < 3; i++) {
            ge[i] = 0.0;
            for (j = 0; j < 3; j++)
                ge[i] += G[i * 3 + j] * e[j];
        }
        for (i = 0; i < 3; i++) {
            double gh = 0.0;
            for (j = 0; j < 3; j++)
                gh += G[i * 3 + j] * h[j];
            hgh += h[i] * gh;
            hge += h[i] * ge[i];
            hdt += h[i] * p->wind.dwdt_ned_mps2[i];
        }
        p->tailwind_mps = h[0] * W[0] + h[1] * W[1];
        p->crosswind_mps = -sp * W[0] + cp * W[1];
        p->updraft_mps = -W[2];
        p->dwx_dx_ps = hgh;
        p->dwx_dt_mps2 = hdt + airspeed_mps * hge;
        agl = -p->pos_ned_m[2];
        /* Chang's N_S = (W_Z / Z)(dW_X/dX), W_Z down-positive, Z height */
        p->ns_ps2 = agl > 0.0 ? W[2] / agl * hgh : nan("");
        /* Bowles: F = (dWx/dt)/g - w_h/V, w_h up-positive */
        p->f_factor = p->dwx_dt_mps2 / WS_G0 - p->updraft_mps / airspeed_mps;
    }

    /* 1 km centred running mean of F: trapezoids between consecutive valid
     * points inside [s_k - 500, s_k + 500]; the window is clipped at the
     * path ends and at failed points (a failed point breaks the run). */
    {
        const double half = 500.0;
        int32_t m = (int32_t)floor(half / ds_m + 1e-9); /* points per side */
        for (k = 0; k < n; k++) {
            ws_path_point *p = &out[k];
            double area = 0.0, span = 0.0;
            int32_t lo, hi, j;
            if (p->status != WS_OK) {
                p->f_factor_1km = nan("");
                p->f_factor_1km_span_m = 0.0;
                continue;
            }
            lo = k;
            while (lo > 0 && k - lo < m && out[lo - 1].status == WS_OK)
                lo--;
            hi = k;
            while (hi < n - 1 && hi - k < m && out[hi + 1].status == WS_OK)
                hi++;
            for (j = lo; j < hi; j++) {
                area += 0.5 * ds_m * (out[j].f_factor + out[j + 1].f_factor);
                span += ds_m;
            }
            p->f_factor_1km = span > 0.0 ? area / span : p->f_factor;
            p->f_factor_1km_span_m = span;
        }
    }
    return WS_OK;
}
