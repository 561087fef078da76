/*
 * test_path.c -- along-path diagnostics (src/ws_path.c).
 *
 * On a linear, time-varying field W = W0 + G x + D t every quantity has a
 * closed form, computed here independently from the definitions in the
 * header (tailwind, dWx/dX, dWx/dt, N_S, F, the 1 km mean).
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
        double x[3], t, W[3], hgh = 0, hge = 0, hd = 0, agl, wx;
        x[0] = start[0] + s * cos(psi);
        x[1] = start[1] + s * sin(psi);
        x[2] = start[2] - s * tan(gam);
        t = t0 + s / cos(gam) / V; /* path length over speed */
        for (i = 0; i < 3; i++) {
            W[i] = f.w0[i] + f.d[i] * t;
            for (j = 0; j < 3; j++) {
                W[i] += f.g[i * 3 + j] * x[j];
                hgh += h[i] * f.g[i * 3 + j] * h[j];
                hge += h[i] * f.g[i * 3 + j] * e[j];
            }
            hd += h[i] * f.d[i];
        }
        agl = -x[2];
        wx = h[0] * W[0] + h[1] * W[1];
        assert_int_equal(p->status, WS_OK);
        ws_assert_near(p->s_m, s, 1e-12, 0);
        ws_assert_near(p->t_s, t, 1e-9, 0);
        for (i = 0; i < 3; i++)
            ws_assert_near(p->pos_ned_m[i], x[i], 1e-9, 0);
        ws_assert_near(p->tailwind_mps, wx, 1e-10, 0);
        ws_assert_near(p->crosswind_mps, -sin(psi) * W[0] + cos(psi) * W[1],
                       1e-10, 0);
        ws_assert_near(p->updraft_mps, -W[2], 1e-10, 0);
        ws_assert_near(p->dwx_dx_ps, hgh, 1e-15, 0);
        ws_assert_near(p->dwx_dt_mps2, hd + V * hge, 1e-13, 0);
        ws_assert_near(p->ns_ps2, W[2] / agl * hgh, 1e-15, 1e-12);
        ws_assert_near(p->f_factor, (hd + V * hge) / 9.80665 + W[2] / V,
                       1e-13, 0);
    }
    /* F is linear in s here (dWx/dt constant, w linear), so the centred
     * 1 km trapezoidal mean equals F at the window's centre: at interior
     * points F(s_k) itself, near the ends F at the clipped window's middle */
    for (k = 0; k < 201; k++) {
        int lo = k - 20 < 0 ? 0 : k - 20, hi = k + 20 > 200 ? 200 : k + 20;
        double fmid = 0.5 * (pts[lo].f_factor + pts[hi].f_factor);
        ws_assert_near(pts[k].f_factor_1km, fmid, 1e-13, 0);
        ws_assert_near(pts[k].f_factor_1km_span_m, (hi - lo) * ds, 1e-9, 0);
        if (k >= 20 && k <= 180)
            ws_assert_near(pts[k].f_factor_1km, pts[k].f_factor, 1e-13, 0);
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
    ws_assert_near(p[0].f_factor, 0.01 * 70.0 / 9.80665 + 5.0 / 70.0, 1e-14,
                   0);
    ws_assert_near(p[0].ns_ps2, 5.0 / 300.0 * 0.01, 1e-16, 0);
    assert_true(p[0].f_factor > 0 && p[0].ns_ps2 > 0);
    /* flying south the same field is a growing headwind: F < 0 from shear */
    ws_assert_ok(ws_path_diagnostics(w, 0, start, WS_PI, 0.0, 70.0, 10.0, 3,
                                     p, NULL));
    ws_assert_near(p[0].dwx_dx_ps, 0.01, 1e-16, 0); /* h.G.h, sign-free */
    ws_assert_near(p[0].tailwind_mps, 0.0, 1e-12, 0);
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

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_linear_closed_form),
        cmocka_unit_test(test_signs),
        cmocka_unit_test(test_failed_points),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_microburst_path),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
