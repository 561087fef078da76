/* test_math.c -- L_BE (Eq. 2.4, corrected) and its kinematics. */
#include "test_util.h"
#include "ws_internal.h" /* ws__trig_advance (RK4 stages) */

#include <stdlib.h>

#define DEG (3.14159265358979323846 / 180.0)

static void check_orthonormal(const double L[9], double tol)
{
    int i, j, k;
    double det;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            double s = 0;
            for (k = 0; k < 3; k++)
                s += L[i * 3 + k] * L[j * 3 + k];
            ws_assert_near(s, i == j ? 1.0 : 0.0, tol, 0);
        }
    det = L[0] * (L[4] * L[8] - L[5] * L[7]) - L[1] * (L[3] * L[8] - L[5] * L[6])
          + L[2] * (L[3] * L[7] - L[4] * L[6]);
    ws_assert_near(det, 1.0, tol, 0);
}

static void dcm_orthonormal_and_composed(void **st)
{
    double e[3], L[9];
    int n;
    (void)st;
    srand(7);
    for (n = 0; n < 1000; n++) {
        double Rx[9], Ry[9], Rz[9], T[9], M[9];
        int i, j, k;
        e[0] = (rand() / (double)RAND_MAX - 0.5) * 2 * 3.14159;
        e[1] = (rand() / (double)RAND_MAX - 0.5) * 3.1;
        e[2] = (rand() / (double)RAND_MAX - 0.5) * 2 * 3.14159;
        ws_dcm_body_from_ned(e, L);
        check_orthonormal(L, 1e-14);
        /* L_BE = R_x(phi) R_y(theta) R_z(psi), each a frame rotation */
        memset(Rx, 0, sizeof Rx); memset(Ry, 0, sizeof Ry); memset(Rz, 0, sizeof Rz);
        Rx[0] = 1; Rx[4] = cos(e[0]); Rx[5] = sin(e[0]); Rx[7] = -sin(e[0]); Rx[8] = cos(e[0]);
        Ry[4] = 1; Ry[0] = cos(e[1]); Ry[2] = -sin(e[1]); Ry[6] = sin(e[1]); Ry[8] = cos(e[1]);
        Rz[8] = 1; Rz[0] = cos(e[2]); Rz[1] = sin(e[2]); Rz[3] = -sin(e[2]); Rz[4] = cos(e[2]);
        for (i = 0; i < 3; i++) for (j = 0; j < 3; j++) {
            T[i * 3 + j] = 0;
            for (k = 0; k < 3; k++) T[i * 3 + j] += Ry[i * 3 + k] * Rz[k * 3 + j];
        }
        for (i = 0; i < 3; i++) for (j = 0; j < 3; j++) {
            M[i * 3 + j] = 0;
            for (k = 0; k < 3; k++) M[i * 3 + j] += Rx[i * 3 + k] * T[k * 3 + j];
        }
        for (i = 0; i < 9; i++)
            ws_assert_near(L[i], M[i], 1e-15, 0);
    }
    /* heading 90 deg: north in F_E is -y in F_B */
    e[0] = 0; e[1] = 0; e[2] = 90 * DEG;
    ws_dcm_body_from_ned(e, L);
    ws_assert_near(L[3], -1.0, 1e-15, 0);
}

/* Along a tumbling flight, L_BE(euler(t)) from the integrated Euler
 * angles (Eq. 2.8) equals the DCM integrated directly with
 * dL/dt = -[omega x] L and stays orthonormal. */
static int no_force(void *ud, const ws_force_in *in, ws_force_out *out)
{
    (void)ud; (void)in;
    memset(out, 0, sizeof *out);
    out->moment_body_Nm[0] = 3.0e5;
    out->moment_body_Nm[1] = 1.0e5;
    out->moment_body_Nm[2] = -2.0e5;
    return 0;
}

static void dcm_kinematics(void **st)
{
    ws_sim_config cfg;
    ws_aircraft ac;
    ws_sim *sim;
    ws_state x, xs;
    ws_controls u;
    double L[9], D[9], h = 0.001;
    int n, i, j, k;
    (void)st;
    ws_sim_config_init(&cfg);
    cfg.gravity_mps2 = 0.0;
    cfg.density_mode = WS_DENSITY_CONSTANT;
    cfg.max_substep_s = h;
    ws_aircraft_generic(&ac);
    ws_assert_ok(ws_sim_create(&cfg, &ac, NULL, &sim, NULL));
    ws_assert_ok(ws_sim_set_force_model(sim, no_force, NULL));
    memset(&x, 0, sizeof x);
    memset(&u, 0, sizeof u);
    x.vel_air_body_mps[0] = 60.0;
    x.omega_body_radps[0] = 0.2;
    x.omega_body_radps[1] = 0.05;
    x.omega_body_radps[2] = -0.1;
    x.euler_rad[1] = 0.1;
    x.euler_rad[2] = 1.0;
    x.pos_ned_m[2] = -500.0;
    ws_assert_ok(ws_sim_set_state(sim, &x));
    ws_dcm_body_from_ned(x.euler_rad, D);
    for (n = 0; n < 3000; n++) {
        double om[3], Dn[9], K[9];
        ws_assert_ok(ws_sim_get_state(sim, &xs));
        memcpy(om, xs.omega_body_radps, sizeof om);
        ws_assert_ok(ws_step(sim, h, &u));
        /* midpoint in omega, first order rotation exponential (Rodrigues) */
        {
            ws_state x2;
            double w[3], th, c, s, a;
            ws_sim_get_state(sim, &x2);
            for (i = 0; i < 3; i++) w[i] = 0.5 * (om[i] + x2.omega_body_radps[i]) * h;
            th = sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
            c = cos(th); s = sin(th) / th; a = (1 - c) / (th * th);
            /* R = exp(-[w x]) */
            K[0] = 0; K[1] = -w[2]; K[2] = w[1];
            K[3] = w[2]; K[4] = 0; K[5] = -w[0];
            K[6] = -w[1]; K[7] = w[0]; K[8] = 0;
            for (i = 0; i < 3; i++) for (j = 0; j < 3; j++) {
                double KK = 0;
                for (k = 0; k < 3; k++) KK += K[i * 3 + k] * K[k * 3 + j];
                Dn[i * 3 + j] = (i == j) - s * K[i * 3 + j] + a * KK;
            }
        }
        {
            double T[9];
            for (i = 0; i < 3; i++) for (j = 0; j < 3; j++) {
                T[i * 3 + j] = 0;
                for (k = 0; k < 3; k++) T[i * 3 + j] += Dn[i * 3 + k] * D[k * 3 + j];
            }
            memcpy(D, T, sizeof T);
        }
    }
    ws_assert_ok(ws_sim_get_state(sim, &xs));
    ws_dcm_body_from_ned(xs.euler_rad, L);
    check_orthonormal(L, 1e-13);
    for (i = 0; i < 9; i++)
        ws_assert_near(L[i], D[i], 2e-5, 0);
    /* it really rotated */
    assert_true(fabs(xs.euler_rad[0] - x.euler_rad[0]) > 0.3);
    ws_sim_free(sim);
}

/* The RK4 stages' sines and cosines from the angle-sum formulas: as
 * accurate as libm's sin/cos of the moved angle (a few 1e-16), exactly
 * libm's beyond the series' range, and L_BE from them orthonormal. */
static void trig_advance_matches_libm(void **st)
{
    int n, i;
    double worst = 0.0;
    (void)st;
    srand(11);
    for (n = 0; n < 20000; n++) {
        double a[3], d[3], e[3], L[9];
        ws__trig t0, t1;
        for (i = 0; i < 3; i++) {
            a[i] = (rand() / (double)RAND_MAX - 0.5) * 40.0;  /* many turns */
            d[i] = (rand() / (double)RAND_MAX - 0.5) * (n % 2 ? 0.25 : 0.6);
            e[i] = a[i] + d[i];
        }
        ws__trig_of(a, &t0);
        ws__trig_advance(&t0, e, d, &t1);
        for (i = 0; i < 3; i++) {
            double es = fabs(t1.s[i] - sin(e[i])), ec = fabs(t1.c[i] - cos(e[i]));
            if (fabs(d[i]) > 0.125) {
                /* the fallback is libm itself */
                ws_assert_near(t1.s[i], sin(e[i]), 0, 0);
                ws_assert_near(t1.c[i], cos(e[i]), 0, 0);
            }
            if (es > worst) worst = es;
            if (ec > worst) worst = ec;
        }
        ws__dcm_from_trig(&t1, L);
        check_orthonormal(L, 2e-15);
    }
    /* e = a + d is rounded, so 1 ulp of |a| <= 20 (3.6e-15) bounds it */
    assert_true(worst < 4e-15);
    {
        double a[3] = {0.1, 0.2, 0.3}, d[3] = {NAN, 0.0, 0.01}, e[3];
        ws__trig t0, t1;
        for (i = 0; i < 3; i++)
            e[i] = a[i] + (i == 0 ? 0.05 : d[i]);
        ws__trig_of(a, &t0);
        ws__trig_advance(&t0, e, d, &t1);
        ws_assert_near(t1.s[0], sin(e[0]), 0, 0);  /* NaN step: libm */
        ws_assert_near(t1.s[1], t0.s[1], 0, 0);    /* zero step: as is */
        ws_assert_near(t1.c[1], t0.c[1], 0, 0);
    }
}

/* ws__wrap_pi: [-pi, pi] for any input, in bounded time.  It used to
 * subtract 2 pi in a loop, which never ends once 2 pi is below the
 * angle's precision (ws-fly --heading 1e15rad hung in
 * ws_scenario_create); small angles keep the loop's exact result. */
static double loop_wrap(double a)
{
    while (a > WS_PI)
        a -= 2.0 * WS_PI;
    while (a < -WS_PI)
        a += 2.0 * WS_PI;
    return a;
}

static void wrap_pi_any_angle(void **state)
{
    static const double big[] = {1e15, -1e15, 1e300, -1.7e308, 4e18,
                                 64.0 * WS_PI, -64.0 * WS_PI};
    double a;
    size_t k;
    (void)state;
    for (a = -60.0 * WS_PI; a <= 60.0 * WS_PI; a += 0.37)
        assert_true(ws__wrap_pi(a) == loop_wrap(a));
    for (k = 0; k < sizeof big / sizeof big[0]; k++) {
        double w = ws__wrap_pi(big[k]);
        assert_true(w >= -WS_PI && w <= WS_PI);
    }
    assert_true(isnan(ws__wrap_pi(INFINITY)));
    assert_true(isnan(ws__wrap_pi(NAN)));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(dcm_orthonormal_and_composed),
        cmocka_unit_test(dcm_kinematics),
        cmocka_unit_test(trig_advance_matches_libm),
        cmocka_unit_test(wrap_pi_any_angle),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
