/*
 * test_path.c -- along-path diagnostics (src/ws_path.c).
 *
 * On a linear, time-varying field W = W0 + G x + D t the point times are
 * checked against an RK4 integration of dt/dl = 1/u (u, the inertial
 * speed at airspeed V, by bisection), and every other quantity against its
 * closed form at the point's time, from the definitions in the header
 * (tailwind, dWx/dX, dWx/dt with the ground speed, N_S, F, the 1 km mean).
 */
#include "test_util.h"

#include <stdlib.h>

#define WS_PI 3.14159265358979323846

typedef struct linfield {
    double w0[3], g[9], d[3];
    double fail_beyond_n; /* callback fails for N > this */
} linfield;

static int lin_fn(void *ud, double t, const double p[3], ws_wind_sample *o)
{
    const linfield *f = ud;
    int i, j;
    if (p[0] > f->fail_beyond_n)
        return 1;
    for (i = 0; i < 3; i++) {
        o->wind_ned_mps[i] = f->w0[i] + f->d[i] * t;
        for (j = 0; j < 3; j++)
            o->wind_ned_mps[i] += f->g[i * 3 + j] * p[j];
        o->dwdt_ned_mps2[i] = f->d[i];
    }
    memcpy(o->grad_ned_ps, f->g, sizeof f->g);
    return 0;
}

static const linfield LIN = {
    {3.0, -2.0, 1.5},
    {0.004, -0.002, 0.001, 0.003, 0.006, -0.002, 0.0015, -0.001, -0.0035},
    {0.01, -0.02, 0.005},
    1e30};

/* Wind of the linear field at (x, t) */
static void lin_wind(const linfield *f, const double x[3], double t,
                     double W[3])
{
    int i, j;
    for (i = 0; i < 3; i++) {
        W[i] = f->w0[i] + f->d[i] * t;
        for (j = 0; j < 3; j++)
            W[i] += f->g[i * 3 + j] * x[j];
    }
}

/* Inertial speed u along the unit path direction e at airspeed V: the root
 * of |u e - W| = V with u > e.W, found by bisection (not the library's
 * closed form). */
static double speed_along(const double e[3], const double W[3], double V)
{
    double lo = e[0] * W[0] + e[1] * W[1] + e[2] * W[2], hi = lo + 2.0 * V;
    int it, i;
    for (it = 0; it < 200; it++) {
        double m = 0.5 * (lo + hi), r2 = 0.0;
        for (i = 0; i < 3; i++)
            r2 += (m * e[i] - W[i]) * (m * e[i] - W[i]);
        if (r2 > V * V)
            hi = m;
        else
            lo = m;
    }
    return 0.5 * (lo + hi);
}

/* Time along the path: dt/dl = 1 / u(x(l), t) integrated by RK4 in the path
 * length l from the start, nsub steps per ds. */
static double path_time(const linfield *f, const double start[3],
                        const double e[3], double ds, double gam, double t0,
                        double V, int k, int nsub)
{
    double t = t0, dl = ds / cos(gam) / nsub;
    int m, i;
    for (m = 0; m < k * nsub; m++) {
        double l = m * dl, kk[4], x[3], W[3];
        int q;
        for (q = 0; q < 4; q++) {
            double lq = l + (q == 0 ? 0.0 : q == 3 ? dl : 0.5 * dl);
            double tq = t + (q == 0 ? 0.0 : q == 3 ? dl * kk[2]
                                                  : 0.5 * dl * kk[q - 1]);
            for (i = 0; i < 3; i++)
                x[i] = start[i] + lq * e[i];
            lin_wind(f, x, tq, W);
            kk[q] = 1.0 / speed_along(e, W, V);
        }
        t += dl / 6.0 * (kk[0] + 2.0 * kk[1] + 2.0 * kk[2] + kk[3]);
    }
    return t;
}

static void test_linear_closed_form(void **state)
{
    linfield f = LIN;
    ws_wind *w;
    ws_path_point pts[201];
    const double start[3] = {-4000.0, 1000.0, -600.0};
    const double psi = 2.49, gam = -3.0 * WS_PI / 180.0, V = 70.0, ds = 25.0;
    const double t0 = 100.0;
    int k, i, j;
    (void)state;
    ws_assert_ok(ws_wind_create_callback(lin_fn, &f, &w, NULL));
    ws_assert_ok(ws_path_diagnostics(w, t0, start, psi, gam, V, ds, 201, pts,
                                     NULL));
    for (k = 0; k < 201; k++) {
        const ws_path_point *p = &pts[k];
        double s = k * ds, h[3] = {cos(psi), sin(psi), 0};
        double e[3] = {cos(gam) * cos(psi), cos(gam) * sin(psi), -sin(gam)};
        double x[3], t, W[3], hgh = 0, hge = 0, hd = 0, agl, wx, u;
        x[0] = start[0] + s * cos(psi);
        x[1] = start[1] + s * sin(psi);
        x[2] = start[2] - s * tan(gam);
        /* flown at the ground speed: dt/dl = 1/u along the path */
        t = path_time(&f, start, e, ds, gam, t0, V, k, 10);
        /* the point's values follow from the wind at its own time */
        lin_wind(&f, x, p->t_s, W);
        u = speed_along(e, W, V);
        for (i = 0; i < 3; i++) {
            for (j = 0; j < 3; j++) {
                hgh += h[i] * f.g[i * 3 + j] * h[j];
                hge += h[i] * f.g[i * 3 + j] * e[j];
            }
            hd += h[i] * f.d[i];
        }
        if (k == 200) /* the wind changes the flight time noticeably */
            assert_true(fabs(t - (t0 + s / cos(gam) / V)) > 1.0);
        agl = -x[2];
        wx = h[0] * W[0] + h[1] * W[1];
        assert_int_equal(p->status, WS_OK);
        ws_assert_near(p->s_m, s, 1e-12, 0);
        /* the library's trapezoid (Heun) steps of 25 m against RK4 at
         * 2.5 m: second order, well under 1 ms over 5 km here */
        ws_assert_near(p->t_s, t, 1e-4, 0);
        for (i = 0; i < 3; i++)
            ws_assert_near(p->pos_ned_m[i], x[i], 1e-9, 0);
        ws_assert_near(p->tailwind_mps, wx, 1e-10, 0);
        ws_assert_near(p->crosswind_mps, -sin(psi) * W[0] + cos(psi) * W[1],
                       1e-10, 0);
        ws_assert_near(p->updraft_mps, -W[2], 1e-10, 0);
        ws_assert_near(p->dwx_dx_ps, hgh, 1e-15, 0);
        ws_assert_near(p->dwx_dt_mps2, hd + u * hge, 1e-12, 0);
        ws_assert_near(p->ns_ps2, W[2] / agl * hgh, 1e-15, 1e-12);
        ws_assert_near(p->f_factor, (hd + u * hge) / 9.80665 + W[2] / V,
                       1e-12, 0);
    }
    /* The centred 1 km mean: the trapezoid over the window of points
     * (clipped at the ends).  F is nearly linear in s here (the ground
     * speed varies by a few m/s along the path), so the mean is close to F
     * at the window's centre too. */
    for (k = 0; k < 201; k++) {
        int lo = k - 20 < 0 ? 0 : k - 20, hi = k + 20 > 200 ? 200 : k + 20;
        double area = 0.0, fmid = 0.5 * (pts[lo].f_factor + pts[hi].f_factor);
        for (j = lo; j < hi; j++)
            area += 0.5 * ds * (pts[j].f_factor + pts[j + 1].f_factor);
        ws_assert_near(pts[k].f_factor_1km, area / ((hi - lo) * ds), 1e-13,
                       0);
        ws_assert_near(pts[k].f_factor_1km, fmid, 2e-4, 0);
        ws_assert_near(pts[k].f_factor_1km_span_m, (hi - lo) * ds, 1e-9, 0);
        if (k >= 20 && k <= 180)
            ws_assert_near(pts[k].f_factor_1km, pts[k].f_factor, 2e-4, 0);
    }
    ws_wind_free(w);
}

/* Signs: a downdraft with a tailwind growing along the track is
 * performance-decreasing (F > 0, N_S > 0); the reverse is negative. */
static void test_signs(void **state)
{
    linfield f;
    ws_wind *w;
    ws_path_point p[3];
    const double start[3] = {0, 0, -300};
    (void)state;
    memset(&f, 0, sizeof f);
    f.fail_beyond_n = 1e30;
    f.g[0] = 0.01;  /* dW_N/dN: tailwind grows flying north */
    f.w0[2] = 5.0;  /* 5 m/s downdraft */
    ws_assert_ok(ws_wind_create_callback(lin_fn, &f, &w, NULL));
    ws_assert_ok(ws_path_diagnostics(w, 0, start, 0.0, 0.0, 70.0, 10.0, 3, p,
                                     NULL));
    /* level path through a 5 m/s downdraft at 70 m/s airspeed: the
     * ground speed is sqrt(70^2 - 5^2) */
    ws_assert_near(p[0].f_factor,
                   0.01 * sqrt(70.0 * 70.0 - 25.0) / 9.80665 + 5.0 / 70.0,
                   1e-14, 0);
    ws_assert_near(p[0].ns_ps2, 5.0 / 300.0 * 0.01, 1e-16, 0);
    assert_true(p[0].f_factor > 0 && p[0].ns_ps2 > 0);
    /* flying south in the same field: dW_N/dN > 0 is a divergence, so the
     * tailwind grows along the track either way (W_N < 0 south of the
     * start is a wind toward the south); h.G.h = 0.01 in both directions
     * and F is the same, > 0 */
    ws_assert_ok(ws_path_diagnostics(w, 0, start, WS_PI, 0.0, 70.0, 10.0, 3,
                                     p, NULL));
    ws_assert_near(p[0].dwx_dx_ps, 0.01, 1e-16, 0); /* h.G.h, sign-free */
    ws_assert_near(p[0].tailwind_mps, 0.0, 1e-12, 0);
    assert_true(p[1].tailwind_mps > 0.0);
    assert_true(p[0].f_factor > 0);
    ws_assert_near(p[0].f_factor,
                   0.01 * sqrt(70.0 * 70.0 - 25.0) / 9.80665 + 5.0 / 70.0,
                   1e-14, 0);
    ws_wind_free(w);
}

/* The 1 km mean has exact window ends when ds does not divide 500 m: the
 * mean of the piecewise-linear F over s_k +- 500 m, computed here by brute
 * force (midpoint rule on the interpolant), and the span 1000 m inside. */
static void test_window_ends(void **state)
{
    static const double dss[3] = {300.0, 600.0, 70.0};
    static const int ns[3] = {20, 10, 80};   /* paths of 5.4-5.7 km */
    linfield f = LIN;
    ws_wind *w;
    ws_path_point p[80];
    const double start[3] = {-4000.0, 1000.0, -600.0};
    int c, k, i;
    (void)state;
    ws_assert_ok(ws_wind_create_callback(lin_fn, &f, &w, NULL));
    for (c = 0; c < 3; c++) {
        const double ds = dss[c];
        const int n = ns[c];
        ws_assert_ok(ws_path_diagnostics(w, 0.0, start, 0.3, 0.0, 70.0, ds,
                                         n, p, NULL));
        for (k = 0; k < n; k++)
            assert_int_equal(p[k].status, WS_OK);
        for (k = 0; k < n; k++) {
            double s0 = k * ds - 500.0, s1 = k * ds + 500.0, sum = 0.0;
            const int M = 20000;
            if (s0 < 0.0)
                s0 = 0.0;
            if (s1 > (n - 1) * ds)
                s1 = (n - 1) * ds;
            for (i = 0; i < M; i++) {
                double s = s0 + (i + 0.5) * (s1 - s0) / M, x = s / ds;
                int j = (int)floor(x);
                if (j > n - 2)
                    j = n - 2;
                sum += p[j].f_factor
                       + (p[j + 1].f_factor - p[j].f_factor) * (x - j);
            }
            ws_assert_near(p[k].f_factor_1km_span_m, s1 - s0, 1e-9, 0);
            ws_assert_near(p[k].f_factor_1km, sum / M, 1e-9, 1e-9);
            if (k * ds >= 500.0 && k * ds <= (n - 1) * ds - 500.0)
                ws_assert_near(p[k].f_factor_1km_span_m, 1000.0, 1e-9, 0);
        }
    }
    ws_wind_free(w);
}

/* A point whose wind query fails: status, NaN values, the mean is clipped
 * there; on ground level N_S is NaN. */
static void test_failed_points(void **state)
{
    linfield f = LIN;
    ws_wind *w;
    ws_path_point p[100];
    const double start[3] = {0, 0, -500};
    int k;
    (void)state;
    f.fail_beyond_n = 1000.0; /* points 0..40 (s <= 1000) succeed */
    ws_assert_ok(ws_wind_create_callback(lin_fn, &f, &w, NULL));
    ws_assert_ok(ws_path_diagnostics(w, 0, start, 0.0, 0.0, 70.0, 25.0, 100,
                                     p, NULL));
    for (k = 0; k < 100; k++) {
        if (k <= 40) {
            assert_int_equal(p[k].status, WS_OK);
            assert_true(isfinite(p[k].f_factor_1km));
        } else {
            assert_int_equal(p[k].status, WS_E_CALLBACK);
            assert_true(isnan(p[k].f_factor));
            assert_true(isnan(p[k].wind.wind_ned_mps[0]));
            assert_true(isnan(p[k].f_factor_1km));
        }
    }
    ws_assert_near(p[40].f_factor_1km_span_m, 500.0, 1e-9, 0);
    ws_assert_near(p[30].f_factor_1km_span_m, 750.0, 1e-9, 0);
    ws_wind_free(w);

    /* level path on the ground: N_S undefined */
    f.fail_beyond_n = 1e30;
    ws_assert_ok(ws_wind_create_callback(lin_fn, &f, &w, NULL));
    {
        const double g0[3] = {0, 0, 0};
        ws_assert_ok(ws_path_diagnostics(w, 0, g0, 1.0, 0.0, 70.0, 25.0, 2,
                                         p, NULL));
        assert_true(isnan(p[0].ns_ps2));
        assert_true(isfinite(p[0].f_factor));
    }
    ws_wind_free(w);
}

/* The clock next to a point without a ground speed (the header's rule):
 * a uniform 10 m/s tailwind, V = 50 m/s (u = 60), level path north with
 * 100 m steps; point 1 fails, so the steps 0-1 and 1-2 use V at point
 * 1's end: t = 100 (1/60 + 1/50)/2 = 1.8333, then 3.6667, then 5.3333. */
static int tail_fail1(void *ud, double t, const double X[3], ws_wind_sample *o)
{
    (void)ud;
    (void)t;
    if (fabs(X[0] - 100.0) < 1e-6)
        return 1;
    memset(o, 0, sizeof *o);
    o->wind_ned_mps[0] = 10.0;
    return 0;
}

static void test_clock_at_failed_point(void **state)
{
    ws_wind *w;
    ws_path_point p[4];
    const double start[3] = {0, 0, -500};
    (void)state;
    ws_assert_ok(ws_wind_create_callback(tail_fail1, NULL, &w, NULL));
    ws_assert_ok(ws_path_diagnostics(w, 0.0, start, 0.0, 0.0, 50.0, 100.0, 4,
                                     p, NULL));
    assert_int_equal(p[1].status, WS_E_CALLBACK);
    ws_assert_near(p[1].t_s, 50.0 * (1.0 / 60.0 + 1.0 / 50.0), 1e-12, 0);
    ws_assert_near(p[2].t_s, 100.0 * (1.0 / 60.0 + 1.0 / 50.0), 1e-12, 0);
    ws_assert_near(p[3].t_s, 100.0 * (1.0 / 60.0 + 1.0 / 50.0) + 100.0 / 60.0,
                   1e-12, 0);
    ws_wind_free(w);
}

/* The ground speed: in a uniform 10 m/s tailwind a level path is flown at
 * 80 m/s over the ground (t_k = s_k / 80, the shear term uses 80 m/s); a
 * headwind stronger than the airspeed cannot be flown: those points get
 * WS_E_RANGE and NaN, and the clock runs on at the still-air rate. */
static void test_ground_speed(void **state)
{
    linfield f;
    ws_wind *w;
    ws_path_point p[5];
    const double start[3] = {0, 0, -300};
    int k;
    (void)state;
    memset(&f, 0, sizeof f);
    f.fail_beyond_n = 1e30;
    f.w0[0] = 10.0; /* from the south: a tailwind flying north */
    f.g[1] = 1e-3;  /* dW_N/dE: no change along a northbound track */
    ws_assert_ok(ws_wind_create_callback(lin_fn, &f, &w, NULL));
    ws_assert_ok(ws_path_diagnostics(w, 5.0, start, 0.0, 0.0, 70.0, 100.0,
                                     5, p, NULL));
    for (k = 0; k < 5; k++) {
        assert_int_equal(p[k].status, WS_OK);
        ws_assert_near(p[k].t_s, 5.0 + 100.0 * k / 80.0, 1e-12, 0);
        ws_assert_near(p[k].tailwind_mps, 10.0, 1e-12, 0);
        ws_assert_near(p[k].dwx_dt_mps2, 0.0, 1e-15, 0);
    }
    ws_wind_free(w);
    /* a shear along the track, 10 m/s headwind: the rate uses 60 m/s */
    memset(&f, 0, sizeof f);
    f.fail_beyond_n = 1e30;
    f.w0[0] = -10.0;
    f.g[0] = 1e-4; /* dW_N/dN, small so W stays ~ -10 m/s */
    ws_assert_ok(ws_wind_create_callback(lin_fn, &f, &w, NULL));
    ws_assert_ok(ws_path_diagnostics(w, 0.0, start, 0.0, 0.0, 70.0, 10.0,
                                     2, p, NULL));
    ws_assert_near(p[0].dwx_dt_mps2, 1e-4 * 60.0, 1e-15, 0);
    ws_wind_free(w);
    /* a uniform 80 m/s headwind: not flyable at 70 m/s */
    memset(&f, 0, sizeof f);
    f.fail_beyond_n = 1e30;
    f.w0[0] = -80.0;
    ws_assert_ok(ws_wind_create_callback(lin_fn, &f, &w, NULL));
    ws_assert_ok(ws_path_diagnostics(w, 0.0, start, 0.0, 0.0, 70.0, 100.0,
                                     3, p, NULL));
    for (k = 0; k < 3; k++) {
        assert_int_equal(p[k].status, WS_E_RANGE);
        assert_true(isnan(p[k].f_factor) && isnan(p[k].tailwind_mps));
        ws_assert_near(p[k].t_s, 100.0 * k / 70.0, 1e-12, 0);
        assert_true(isnan(p[k].f_factor_1km));
    }
    ws_wind_free(w);
}

/* An airspeed of 1e300 m/s is finite and accepted, and overflows the
 * point values: each point is then a failed one (WS_E_NONFINITE, NaN
 * values), never WS_OK with a NaN F-factor as before. */
static void test_overflow_points_fail(void **state)
{
    linfield f = LIN;
    ws_wind *w;
    ws_path_point p[8];
    ws_error err;
    const double s0[3] = {0, 0, -100};
    int k, nfail = 0;
    (void)state;
    ws_assert_ok(ws_wind_create_callback(lin_fn, &f, &w, NULL));
    ws_assert_ok(ws_path_diagnostics(w, 0, s0, 0.3, 0, 1e300, 10, 8, p,
                                     &err));
    for (k = 0; k < 8; k++) {
        nfail += p[k].status != WS_OK;
        if (p[k].status == WS_OK) {
            assert_true(isfinite(p[k].f_factor));
            assert_true(isfinite(p[k].f_factor_1km));
        } else {
            assert_int_equal(p[k].status, WS_E_NONFINITE);
            assert_true(isnan(p[k].f_factor));
        }
    }
    assert_true(nfail > 0);  /* the case does overflow */
    ws_wind_free(w);
}

static void test_errors(void **state)
{
    linfield f = LIN;
    ws_wind *w;
    ws_path_point p[2], keep[2];
    ws_error err;
    const double s0[3] = {0, 0, -100}, sbad[3] = {0, NAN, -100};
    (void)state;
    ws_assert_ok(ws_wind_create_callback(lin_fn, &f, &w, NULL));
    memset(p, 0x33, sizeof p);
    memcpy(keep, p, sizeof p);
    assert_int_equal(ws_path_diagnostics(NULL, 0, s0, 0, 0, 70, 10, 2, p,
                                         &err), WS_E_NULL);
    assert_int_equal(ws_path_diagnostics(w, 0, s0, 0, 0, 70, 10, 2, NULL,
                                         &err), WS_E_NULL);
    assert_int_equal(ws_path_diagnostics(w, 0, sbad, 0, 0, 70, 10, 2, p,
                                         &err), WS_E_NONFINITE);
    assert_int_equal(ws_path_diagnostics(w, 0, s0, 0, 0, 70, 10, 0, p,
                                         &err), WS_E_RANGE);
    assert_int_equal(ws_path_diagnostics(w, 0, s0, 0, 0, 0.0, 10, 2, p,
                                         &err), WS_E_RANGE);
    assert_int_equal(ws_path_diagnostics(w, 0, s0, 0, 0, 70, -1, 2, p,
                                         &err), WS_E_RANGE);
    /* a spacing below 1 mm is refused (500/ds would overflow the 1 km
     * mean's int32_t point count for ds ~ 1e-7 m) */
    assert_int_equal(ws_path_diagnostics(w, 0, s0, 0, 0, 70, 1e-12, 2, p,
                                         &err), WS_E_RANGE);
    assert_non_null(strstr(err.message, "ds"));
    assert_int_equal(ws_path_diagnostics(w, 0, s0, 0, 0, 70, 9.9e-4, 2, p,
                                         &err), WS_E_RANGE);
    assert_int_equal(ws_path_diagnostics(w, 0, s0, 0, 0, 70, INFINITY, 2, p,
                                         &err), WS_E_NONFINITE);
    assert_int_equal(ws_path_diagnostics(w, 0, s0, 0, 1.5, 70, 10, 2, p,
                                         &err), WS_E_RANGE);
    assert_true(strlen(err.message) > 0);
    assert_memory_equal(p, keep, sizeof p);
    /* 1 mm itself is accepted */
    ws_assert_ok(ws_path_diagnostics(w, 0, s0, 0, 0, 70, 1e-3, 2, p, &err));
    ws_assert_near(p[1].s_m, 1e-3, 1e-15, 0);
    ws_wind_free(w);
}

/* Through a microburst's centre at 100 m: the headwind turns to tailwind,
 * F peaks near the centre and is positive there (wind-models.md 8.4:
 * F_1km well above the 0.105 hazard threshold for a strong cell). */
static void test_microburst_path(void **state)
{
    ws_microburst_cell c;
    ws_wind *w;
    ws_path_point p[161];
    const double start[3] = {-4000.0, 0.0, -100.0};
    int k, kmax = 0;
    (void)state;
    ws_microburst_cell_init(&c, WS_MB_OSEGUERA_BOWLES);
    c.peak_outflow_mps = 15.0;
    ws_assert_ok(ws_wind_create_microburst(&c, 1, NULL, &w, NULL));
    ws_assert_ok(ws_path_diagnostics(w, 0, start, 0.0, 0.0, 70.0, 50.0, 161,
                                     p, NULL));
    for (k = 0; k < 161; k++)
        if (p[k].f_factor > p[kmax].f_factor)
            kmax = k;
    assert_true(p[40].tailwind_mps < -5.0);  /* headwind before (s=2 km) */
    assert_true(p[120].tailwind_mps > 5.0);  /* tailwind after (s=6 km) */
    ws_assert_near(p[80].tailwind_mps, 0.0, 1e-9, 0);
    assert_true(abs(kmax - 80) <= 2);
    assert_true(p[80].f_factor_1km > 0.105);
    assert_true(p[80].ns_ps2 > 0.0);
    ws_wind_free(w);
}

/* A smooth along-track wind (W_N = 5 sin(N/700 m), W_D = 2 cos(N/1300 m))
 * with its exact gradients: cheap to sample, F varies on a km scale. */
static int wave_fn(void *ud, double t, const double p[3], ws_wind_sample *o)
{
    (void)ud;
    (void)t;
    memset(o, 0, sizeof *o);
    o->wind_ned_mps[0] = 5.0 * sin(p[0] / 700.0);
    o->grad_ned_ps[0] = 5.0 / 700.0 * cos(p[0] / 700.0);
    o->wind_ned_mps[2] = 2.0 * cos(p[0] / 1300.0);
    o->grad_ned_ps[6] = -2.0 / 1300.0 * sin(p[0] / 1300.0);
    return 0;
}

/* The 1 km mean at point k computed directly: F linear between points,
 * integrated over [s_k - 500, s_k + 500] clipped to the path, in metres. */
static double direct_mean_1km(const ws_path_point *p, int n, int k)
{
    double s0 = p[k].s_m - 500.0, s1 = p[k].s_m + 500.0, area = 0.0;
    int j, j0 = k, j1 = k;
    if (s0 < p[0].s_m)
        s0 = p[0].s_m;
    if (s1 > p[n - 1].s_m)
        s1 = p[n - 1].s_m;
    while (j0 > 0 && p[j0].s_m > s0) /* the segments that can overlap */
        j0--;
    while (j1 < n - 1 && p[j1].s_m < s1)
        j1++;
    for (j = j0; j < j1; j++) {
        double x0 = p[j].s_m, x1 = p[j + 1].s_m, sl, f0, f1;
        if (x1 <= s0 || x0 >= s1)
            continue;
        sl = (p[j + 1].f_factor - p[j].f_factor) / (x1 - x0);
        f0 = p[j].f_factor + sl * ((x0 < s0 ? s0 : x0) - x0);
        f1 = p[j].f_factor + sl * ((x1 > s1 ? s1 : x1) - x0);
        area += 0.5 * ((x1 > s1 ? s1 : x1) - (x0 < s0 ? s0 : x0)) * (f0 + f1);
    }
    return area / (s1 - s0);
}

/* A long input: 200001 points 5 cm apart (10 km, 20000 segments per
 * window side).  The running mean (one pass) equals the direct integral
 * at a subsample of points and at its own peak, and the 1 km peak equals
 * that of the same path sampled every 1 m.  (The earlier per-point window
 * sum took O(n * 1000 m / ds) here, about 8e9 segment terms.) */
static void test_long_input_1km_mean(void **state)
{
    const int n = 200001, nc = 10001;
    const double start[3] = {-2000.0, 300.0, -400.0};
    ws_path_point *p = malloc(sizeof *p * (size_t)n);
    ws_path_point *c = malloc(sizeof *c * (size_t)nc);
    ws_wind *w;
    int k, kmax = 0, cmax = 0;
    (void)state;
    assert_non_null(p);
    assert_non_null(c);
    ws_assert_ok(ws_wind_create_callback(wave_fn, NULL, &w, NULL));
    ws_assert_ok(ws_path_diagnostics(w, 0.0, start, 0.0, 0.0, 70.0, 0.05, n,
                                     p, NULL));
    for (k = 0; k < n; k++) {
        assert_int_equal(p[k].status, WS_OK);
        if (p[k].f_factor_1km > p[kmax].f_factor_1km)
            kmax = k;
    }
    /* an interior peak, with a whole 1 km window */
    assert_true(kmax > 10000 && kmax < n - 10000);
    ws_assert_near(p[kmax].f_factor_1km_span_m, 1000.0, 1e-6, 0);
    ws_assert_near(p[kmax].f_factor_1km, direct_mean_1km(p, n, kmax), 1e-12,
                   0);
    for (k = 0; k < n; k += 1999) {
        double d = direct_mean_1km(p, n, k);
        ws_assert_near(p[k].f_factor_1km, d, 1e-12, 0);
        assert_true(d <= p[kmax].f_factor_1km + 1e-12);
    }
    ws_assert_near(p[n - 1].f_factor_1km, direct_mean_1km(p, n, n - 1),
                   1e-12, 0);
    /* the same path every 1 m: the same peak, up to the sampling */
    ws_assert_ok(ws_path_diagnostics(w, 0.0, start, 0.0, 0.0, 70.0, 1.0, nc,
                                     c, NULL));
    for (k = 0; k < nc; k++)
        if (c[k].f_factor_1km > c[cmax].f_factor_1km)
            cmax = k;
    ws_assert_near(p[kmax].f_factor_1km, c[cmax].f_factor_1km, 1e-7, 0);
    ws_assert_near(p[kmax].s_m, c[cmax].s_m, 2.0, 0);
    ws_wind_free(w);
    free(p);
    free(c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_linear_closed_form),
        cmocka_unit_test(test_signs),
        cmocka_unit_test(test_window_ends),
        cmocka_unit_test(test_failed_points),
        cmocka_unit_test(test_clock_at_failed_point),
        cmocka_unit_test(test_ground_speed),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_overflow_points_fail),
        cmocka_unit_test(test_microburst_path),
        cmocka_unit_test(test_long_input_1km_mean),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
