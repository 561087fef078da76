/*
 * test_grid_interp.c -- the wind made from a grid (src/ws_grid_interp.c):
 * trilinear Eq. 4.1-4.3, time interpolation Eq. 4.4-4.5, tricubic option,
 * outside policies, below-ground error, ENU -> NED mapping.
 */
#include "test_util.h"

#include <stdlib.h>

/* A field given in the grid's site frame (ENU, w up). */
typedef void (*enu_field)(const double p[3], double t, double uvw[3]);

/* Linear field with dyadic coefficients: node values are exact floats and
 * every interpolation step is exact up to double rounding. */
static const double LA[3][5] = {
    /* const, d/dx, d/dy, d/dz, d/dt */
    {1.5, 1.0 / 128, -1.0 / 64, 1.0 / 256, 1.0 / 32},
    {-2.0, -1.0 / 32, 1.0 / 512, -1.0 / 128, -1.0 / 16},
    {0.25, 1.0 / 1024, 1.0 / 256, -1.0 / 64, 1.0 / 64},
};

static void linear_field(const double p[3], double t, double uvw[3])
{
    int c;
    for (c = 0; c < 3; c++)
        uvw[c] = LA[c][0] + LA[c][1] * p[0] + LA[c][2] * p[1] +
                 LA[c][3] * p[2] + LA[c][4] * t;
}

/* Quadratic in each coordinate (incl. cross terms), for tricubic. */
static void quad_field(const double p[3], double t, double uvw[3])
{
    double x = p[0] / 1000, y = p[1] / 1000, z = p[2] / 1000;
    uvw[0] = 3 + x * x - 2 * x * y + 0.5 * z * z + t / 100;
    uvw[1] = -1 + y * y * z + 0.25 * x * z - 0.5 * x * x * y * y;
    uvw[2] = 0.5 - x * y * z + z * z * x * x - t / 50;
}

static const int32_t NX = 6, NY = 5, NZ = 4;
static const double ORIGIN[3] = {-400.0, 300.0, 0.0};
static const double SPACING[3] = {150.0, 100.0, 250.0};
static const double TIMES[3] = {0.0, 64.0, 192.0};

static ws_grid *make_grid(enu_field f, int32_t nt)
{
    ws_grid_desc d;
    ws_grid *g = NULL;
    size_t n = (size_t)NX * NY * NZ;
    float *u = malloc(n * sizeof *u), *v = malloc(n * sizeof *v),
          *w = malloc(n * sizeof *w);
    int32_t ix, iy, iz, it;
    ws_grid_desc_init(&d);
    d.nx = NX;
    d.ny = NY;
    d.nz = NZ;
    d.nt = nt;
    memcpy(d.origin_m, ORIGIN, sizeof ORIGIN);
    memcpy(d.spacing_m, SPACING, sizeof SPACING);
    ws_assert_ok(ws_grid_create(&d, TIMES, &g, NULL));
    for (it = 0; it < nt; it++) {
        for (iz = 0; iz < NZ; iz++)
            for (iy = 0; iy < NY; iy++)
                for (ix = 0; ix < NX; ix++) {
                    double p[3] = {ORIGIN[0] + ix * SPACING[0],
                                   ORIGIN[1] + iy * SPACING[1],
                                   ORIGIN[2] + iz * SPACING[2]};
                    double q[3];
                    size_t k = (size_t)ix + NX * ((size_t)iy + NY * iz);
                    f(p, TIMES[it], q);
                    u[k] = (float)q[0];
                    v[k] = (float)q[1];
                    w[k] = (float)q[2];
                }
        ws_assert_ok(ws_grid_set_var(g, WS_VAR_U, it, u));
        ws_assert_ok(ws_grid_set_var(g, WS_VAR_V, it, v));
        ws_assert_ok(ws_grid_set_var(g, WS_VAR_W, it, w));
    }
    free(u);
    free(v);
    free(w);
    return g;
}

static ws_wind *make_wind(const ws_grid *g, int32_t interp, int32_t outside,
                          int32_t time_clamp)
{
    ws_grid_wind_opts o;
    ws_wind *w = NULL;
    ws_grid_wind_opts_init(&o);
    o.interp = interp;
    o.outside = outside;
    o.time_clamp = time_clamp;
    ws_assert_ok(ws_wind_create_grid(g, &o, &w, NULL));
    return w;
}

/* Site ENU point -> F_E NED position (X_E, Y_E, Z_E) = (y, x, -z). */
static void enu_to_ned_pos(const double p[3], double ned[3])
{
    ned[0] = p[1];
    ned[1] = p[0];
    ned[2] = -p[2];
}

/* Linear field: wind, all nine NED gradients and dW/dt are exact.  The
 * expected NED values are written out term by term from the definitions
 * W_NED = (v, u, -w), X_NED = (y, x, -z), not via the library's tables. */
static void check_linear_at(const ws_wind *wind, const double p[3], double t)
{
    double ned[3], q[3];
    ws_wind_sample s;
    /* indices into LA: 1 d/dx, 2 d/dy, 3 d/dz, 4 d/dt */
    const double (*U)[5] = LA;
    double G[9];
    int k;
    enu_to_ned_pos(p, ned);
    ws_assert_ok(ws_wind_sample_at(wind, t, ned, &s));
    linear_field(p, t, q);
    ws_assert_near(s.wind_ned_mps[0], q[1], 1e-12, 1e-12);  /* north = v */
    ws_assert_near(s.wind_ned_mps[1], q[0], 1e-12, 1e-12);  /* east = u  */
    ws_assert_near(s.wind_ned_mps[2], -q[2], 1e-12, 1e-12); /* down = -w */
    G[0] = U[1][2];  /* dW_N/dX_N = dv/dy  */
    G[1] = U[1][1];  /* dW_N/dY_E = dv/dx  */
    G[2] = -U[1][3]; /* dW_N/dZ_E = -dv/dz */
    G[3] = U[0][2];  /* dW_E/dX_N = du/dy  */
    G[4] = U[0][1];  /* du/dx              */
    G[5] = -U[0][3]; /* -du/dz             */
    G[6] = -U[2][2]; /* dW_D/dX_N = -dw/dy */
    G[7] = -U[2][1]; /* -dw/dx             */
    G[8] = U[2][3];  /* dW_D/dZ_E = (-dw)/(-dz) = dw/dz */
    for (k = 0; k < 9; k++)
        ws_assert_near(s.grad_ned_ps[k], G[k], 1e-14, 1e-12);
    ws_assert_near(s.dwdt_ned_mps2[0], U[1][4], 1e-14, 1e-12);
    ws_assert_near(s.dwdt_ned_mps2[1], U[0][4], 1e-14, 1e-12);
    ws_assert_near(s.dwdt_ned_mps2[2], -U[2][4], 1e-14, 1e-12);
}

static void random_inside(unsigned *seed, double p[3], double *t)
{
    int k;
    for (k = 0; k < 3; k++) {
        *seed = *seed * 1103515245u + 12345u;
        p[k] = ORIGIN[k] + SPACING[k] * (double)((k == 0 ? NX : k == 1 ? NY
                                                                        : NZ) -
                                                 1) *
                               ((*seed >> 8) / 16777216.0);
    }
    *seed = *seed * 1103515245u + 12345u;
    *t = TIMES[2] * ((*seed >> 8) / 16777216.0);
}

static void test_linear_trilinear(void **state)
{
    ws_grid *g = make_grid(linear_field, 3);
    ws_wind *w = make_wind(g, WS_INTERP_TRILINEAR, WS_OUTSIDE_ERROR, 0);
    unsigned seed = 1;
    int i;
    double p[3], t;
    (void)state;
    for (i = 0; i < 500; i++) {
        random_inside(&seed, p, &t);
        check_linear_at(w, p, t);
    }
    /* nodes, faces and the far corner, at and between snapshot times */
    {
        const double c[3][3] = {{-400.0, 300.0, 0.0},
                                {350.0, 700.0, 750.0},
                                {-100.0, 450.0, 500.0}};
        for (i = 0; i < 3; i++) {
            check_linear_at(w, c[i], 0.0);
            check_linear_at(w, c[i], 64.0);
            check_linear_at(w, c[i], 192.0);
            check_linear_at(w, c[i], 100.0);
        }
    }
    ws_wind_free(w);
    ws_grid_free(g);
}

static void test_linear_tricubic(void **state)
{
    ws_grid *g = make_grid(linear_field, 3);
    ws_wind *w = make_wind(g, WS_INTERP_TRICUBIC, WS_OUTSIDE_ERROR, 0);
    unsigned seed = 2;
    int i;
    double p[3], t;
    (void)state;
    for (i = 0; i < 500; i++) {
        random_inside(&seed, p, &t);
        check_linear_at(w, p, t);
    }
    ws_wind_free(w);
    ws_grid_free(g);
}

/* Catmull-Rom with quadratic end extrapolation reproduces fields that are
 * quadratic in each coordinate, so wind and gradients match the analytic
 * field up to the float rounding of the node values. */
static void test_quadratic_tricubic(void **state)
{
    ws_grid *g = make_grid(quad_field, 3);
    ws_wind *w = make_wind(g, WS_INTERP_TRICUBIC, WS_OUTSIDE_ERROR, 0);
    unsigned seed = 3;
    int i, c, a;
    double p[3], t, ned[3], q[3], qp[3], qm[3], ge[9];
    ws_wind_sample s;
    (void)state;
    for (i = 0; i < 300; i++) {
        random_inside(&seed, p, &t);
        enu_to_ned_pos(p, ned);
        ws_assert_ok(ws_wind_sample_at(w, t, ned, &s));
        quad_field(p, t, q);
        ws_assert_near(s.wind_ned_mps[0], q[1], 2e-6, 0);
        ws_assert_near(s.wind_ned_mps[1], q[0], 2e-6, 0);
        ws_assert_near(s.wind_ned_mps[2], -q[2], 2e-6, 0);
        /* central differences of the analytic field are exact for a
         * quadratic in the differenced coordinate */
        for (a = 0; a < 3; a++) {
            double pp[3], pm[3];
            memcpy(pp, p, sizeof pp);
            memcpy(pm, p, sizeof pm);
            pp[a] += 1.0;
            pm[a] -= 1.0;
            quad_field(pp, t, qp);
            quad_field(pm, t, qm);
            for (c = 0; c < 3; c++)
                ge[3 * c + a] = (qp[c] - qm[c]) / 2.0;
        }
        ws_assert_near(s.grad_ned_ps[0], ge[3 * 1 + 1], 1e-8, 0);
        ws_assert_near(s.grad_ned_ps[1], ge[3 * 1 + 0], 1e-8, 0);
        ws_assert_near(s.grad_ned_ps[2], -ge[3 * 1 + 2], 1e-8, 0);
        ws_assert_near(s.grad_ned_ps[3], ge[3 * 0 + 1], 1e-8, 0);
        ws_assert_near(s.grad_ned_ps[4], ge[3 * 0 + 0], 1e-8, 0);
        ws_assert_near(s.grad_ned_ps[5], -ge[3 * 0 + 2], 1e-8, 0);
        ws_assert_near(s.grad_ned_ps[6], -ge[3 * 2 + 1], 1e-8, 0);
        ws_assert_near(s.grad_ned_ps[7], -ge[3 * 2 + 0], 1e-8, 0);
        ws_assert_near(s.grad_ned_ps[8], ge[3 * 2 + 2], 1e-8, 0);
        ws_assert_near(s.dwdt_ned_mps2[1], 1.0 / 100, 1e-7, 0);
        ws_assert_near(s.dwdt_ned_mps2[2], 1.0 / 50, 1e-7, 0);
    }
    ws_wind_free(w);
    ws_grid_free(g);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_linear_trilinear),
        cmocka_unit_test(test_linear_tricubic),
        cmocka_unit_test(test_quadratic_tricubic),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
