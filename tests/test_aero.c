/* test_aero.c -- the built-in force model (src/ws_aero.c) and aircraft
 * validation (src/ws_aircraft.c): coefficients, axes, thrust line. */
#include "test_util.h"

#define DEG (3.14159265358979323846 / 180.0)

static void eval(const ws_aircraft *ac, double alpha, double beta, double V,
                 const double om_rel[3], const ws_controls *u, double T,
                 ws_force_out *fo, ws_air_data *ad)
{
    ws_state x;
    ws_force_in in;
    memset(&x, 0, sizeof x);
    memset(ad, 0, sizeof *ad);
    x.vel_air_body_mps[0] = V * cos(alpha) * cos(beta);
    x.vel_air_body_mps[1] = V * sin(beta);
    x.vel_air_body_mps[2] = V * sin(alpha) * cos(beta);
    x.thrust_N = T;
    ad->airspeed_mps = V;
    ad->alpha_rad = alpha;
    ad->beta_rad = beta;
    memcpy(ad->omega_rel_body_radps, om_rel, 3 * sizeof(double));
    ad->rho_kgpm3 = 1.0;
    ad->qbar_Pa = 0.5 * V * V;
    in.t_s = 0.0;
    in.state = &x;
    in.controls = u;
    in.air = ad;
    in.aircraft = ac;
    assert_int_equal(ws_force_builtin(NULL, &in, fo), 0);
}

static void longitudinal_forces(void **st)
{
    ws_aircraft ac;
    ws_controls u;
    ws_force_out fo;
    ws_air_data ad;
    const double z[3] = {0, 0, 0};
    double a = 5.0 * DEG, V = 70.0, qS, CL, CD, L, D;
    (void)st;
    ws_aircraft_generic(&ac);
    memset(&u, 0, sizeof u);
    u.elevator_rad = -2.0 * DEG;
    u.stabilizer_rad = 1.0 * DEG;
    eval(&ac, a, 0.0, V, z, &u, 0.0, &fo, &ad);
    qS = 0.5 * V * V * ac.wing_area_m2;
    CL = ac.aero.CL0 + ac.aero.CLa * a + ac.aero.CLde * u.elevator_rad
         + ac.aero.CLit * u.stabilizer_rad;                /* a < alpha* */
    CD = ac.aero.CD0 + ac.aero.CDa * a + ac.aero.CDa2 * a * a
         + ac.aero.CDde * fabs(u.elevator_rad);
    L = qS * CL;
    D = qS * CD;
    /* lift perpendicular to V, drag along -V: project back */
    ws_assert_near(-fo.force_body_N[0] * cos(a) - fo.force_body_N[2] * sin(a), D, 1e-6, 1e-12);
    ws_assert_near(fo.force_body_N[0] * sin(a) - fo.force_body_N[2] * cos(a), L, 1e-6, 1e-12);
    ws_assert_near(fo.moment_body_Nm[1],
                   qS * ac.chord_m * (ac.aero.Cm0 + ac.aero.Cma * a + ac.aero.Cmde * u.elevator_rad
                                      + ac.aero.Cmit * u.stabilizer_rad), 1e-6, 1e-12);
    /* symmetric flight: no side force, roll or yaw */
    ws_assert_near(fo.force_body_N[1], 0.0, 0, 0);
    ws_assert_near(fo.moment_body_Nm[0], 0.0, 0, 0);
    ws_assert_near(fo.moment_body_Nm[2], 0.0, 0, 0);
    /* lift break above alpha*: CLa2 (alpha - alpha*)^2 */
    {
        double a2 = ac.aero.alpha_star_rad + 2.0 * DEG, CL2;
        ws_force_out f2;
        memset(&u, 0, sizeof u);
        eval(&ac, a2, 0.0, V, z, &u, 0.0, &f2, &ad);
        CL2 = ac.aero.CL0 + ac.aero.CLa * a2 + ac.aero.CLa2 * pow(2.0 * DEG, 2);
        ws_assert_near(f2.force_body_N[0] * sin(a2) - f2.force_body_N[2] * cos(a2),
                       qS * CL2, 1e-6, 1e-12);
    }
}

static void rates_and_sensitivities(void **st)
{
    ws_aircraft ac;
    ws_controls u;
    ws_force_out f0, f1;
    ws_air_data ad;
    const double z[3] = {0, 0, 0}, q[3] = {0, 0.05, 0};
    double a = 4.0 * DEG, V = 80.0, qS;
    (void)st;
    ws_aircraft_generic(&ac);
    memset(&u, 0, sizeof u);
    eval(&ac, a, 0.0, V, z, &u, 0.0, &f0, &ad);
    eval(&ac, a, 0.0, V, q, &u, 0.0, &f1, &ad);
    qS = 0.5 * V * V * ac.wing_area_m2;
    /* q_rel enters through (c/2V) Cmq and CLq */
    ws_assert_near(f1.moment_body_Nm[1] - f0.moment_body_Nm[1],
                   qS * ac.chord_m * ac.aero.Cmq * 0.05 * ac.chord_m / (2 * V), 1e-6, 1e-10);
    /* alpha-dot sensitivity: lift (c/2V) CLadot, rotated like lift */
    ws_assert_near(f0.dmoment_dalphadot[1],
                   qS * ac.chord_m * ac.aero.Cmadot * ac.chord_m / (2 * V), 1e-9, 1e-12);
    ws_assert_near(f0.dforce_dalphadot[0], qS * ac.chord_m / (2 * V) * ac.aero.CLadot * sin(a), 1e-9, 1e-12);
    ws_assert_near(f0.dforce_dalphadot[2], -qS * ac.chord_m / (2 * V) * ac.aero.CLadot * cos(a), 1e-9, 1e-12);
}

static void lateral_axes_and_thrust(void **st)
{
    ws_aircraft ac;
    ws_controls u;
    ws_force_out fs, fb;
    ws_air_data ad;
    const double z[3] = {0, 0, 0};
    double a = 6.0 * DEG, b = 3.0 * DEG, V = 70.0, qS, Cl, Cn;
    (void)st;
    ws_aircraft_generic(&ac);
    memset(&u, 0, sizeof u);
    eval(&ac, a, b, V, z, &u, 0.0, &fs, &ad);
    ac.aero.moment_axes = WS_AXES_BODY;
    eval(&ac, a, b, V, z, &u, 0.0, &fb, &ad);
    qS = 0.5 * V * V * ac.wing_area_m2;
    Cl = ac.aero.Clb * b;
    Cn = ac.aero.Cnb * b;
    ws_assert_near(fb.moment_body_Nm[0], qS * ac.span_m * Cl, 1e-6, 1e-12);
    ws_assert_near(fb.moment_body_Nm[2], qS * ac.span_m * Cn, 1e-6, 1e-12);
    /* stability-axis moments rotated by alpha into body axes */
    ws_assert_near(fs.moment_body_Nm[0], qS * ac.span_m * (Cl * cos(a) - Cn * sin(a)), 1e-6, 1e-12);
    ws_assert_near(fs.moment_body_Nm[2], qS * ac.span_m * (Cl * sin(a) + Cn * cos(a)), 1e-6, 1e-12);
    ws_assert_near(fs.force_body_N[1], qS * ac.aero.CYb * b, 1e-6, 1e-12);
    /* thrust: along x tilted up by the incidence, line below cg -> nose up */
    {
        ws_force_out ft, f0;
        ws_aircraft_generic(&ac);
        eval(&ac, a, 0.0, V, z, &u, 0.0, &f0, &ad);
        eval(&ac, a, 0.0, V, z, &u, 50000.0, &ft, &ad);
        ws_assert_near(ft.force_body_N[0] - f0.force_body_N[0],
                       50000.0 * cos(ac.thrust_incidence_rad), 1e-6, 1e-12);
        ws_assert_near(ft.force_body_N[2] - f0.force_body_N[2],
                       -50000.0 * sin(ac.thrust_incidence_rad), 1e-6, 1e-12);
        assert_true(ac.thrust_z_m > 0.0);
        ws_assert_near(ft.moment_body_Nm[1] - f0.moment_body_Nm[1],
                       50000.0 * cos(ac.thrust_incidence_rad) * ac.thrust_z_m, 1e-6, 1e-12);
    }
}

/* Stability-axis derivatives multiply stability-axis rates: a pure body
 * roll rate p at alpha is p cos(a) of roll and -p sin(a) of yaw there. */
static void stability_axis_rates(void **st)
{
    ws_aircraft ac;
    ws_controls u;
    ws_force_out f;
    ws_air_data ad;
    const double pb[3] = {0.1, 0.0, 0.0};
    double a = 8.0 * DEG, V = 70.0, qS, bs, ps, rs, Cl, Cn;
    (void)st;
    ws_aircraft_generic(&ac);
    assert_int_equal(ac.aero.moment_axes, WS_AXES_STABILITY);
    memset(&u, 0, sizeof u);
    eval(&ac, a, 0.0, V, pb, &u, 0.0, &f, &ad);
    qS = 0.5 * V * V * ac.wing_area_m2;
    bs = ac.span_m / (2 * V);
    ps = 0.1 * cos(a);
    rs = -0.1 * sin(a);
    Cl = bs * (ac.aero.Clp * ps + ac.aero.Clr * rs);
    Cn = bs * (ac.aero.Cnp * ps + ac.aero.Cnr * rs);
    ws_assert_near(f.moment_body_Nm[0], qS * ac.span_m * (Cl * cos(a) - Cn * sin(a)), 1e-6, 1e-12);
    ws_assert_near(f.moment_body_Nm[2], qS * ac.span_m * (Cl * sin(a) + Cn * cos(a)), 1e-6, 1e-12);
    ws_assert_near(f.force_body_N[1], qS * bs * (ac.aero.CYp * ps + ac.aero.CYr * rs), 1e-6, 1e-12);
}

static void aircraft_check(void **st)
{
    ws_aircraft ac;
    ws_error err;
    (void)st;
    ws_aircraft_generic(&ac);
    ws_assert_ok(ws_aircraft_check(&ac, &err));
    ac.Izx_kgm2 = 1e9;
    assert_int_equal(ws_aircraft_check(&ac, &err), WS_E_RANGE);
    assert_non_null(strstr(err.message, "Izx"));
    ws_aircraft_generic(&ac);
    ac.thrust_min_N = 2.0 * ac.thrust_max_N;
    assert_int_equal(ws_aircraft_check(&ac, &err), WS_E_RANGE);
    ws_aircraft_generic(&ac);
    ac.aero.moment_axes = 5;
    assert_int_equal(ws_aircraft_check(&ac, &err), WS_E_OPTION);
    ws_aircraft_generic(&ac);
    ac.chord_m = 0.0;
    assert_int_equal(ws_aircraft_check(&ac, &err), WS_E_RANGE);
    ws_aircraft_generic(&ac);
    ac.aero.CL0 = INFINITY;
    assert_int_equal(ws_aircraft_check(&ac, &err), WS_E_NONFINITE);
    ws_aircraft_generic(&ac);
    ac.aero.Cndr = NAN;   /* the last coefficient is checked too */
    assert_int_equal(ws_aircraft_check(&ac, &err), WS_E_NONFINITE);
    assert_non_null(strstr(err.message, "Cndr"));   /* named */
    ws_aircraft_generic(&ac);
    ac.aero.CLq = -INFINITY;
    assert_int_equal(ws_aircraft_check(&ac, &err), WS_E_NONFINITE);
    assert_non_null(strstr(err.message, "CLq"));
    assert_int_equal(ws_aircraft_check(NULL, &err), WS_E_NULL);
    /* finite and positive, but a sim's derived constants would not be:
     * 1/m overflows, or the inertia determinant does (its inverse would
     * then be a silent zero angular acceleration) */
    ws_aircraft_generic(&ac);
    ac.mass_kg = 1e-310;
    assert_int_equal(ws_aircraft_check(&ac, &err), WS_E_RANGE);
    assert_non_null(strstr(err.message, "mass"));
    ws_aircraft_generic(&ac);
    ac.Ixx_kgm2 = 1e200;
    ac.Izz_kgm2 = 1e200;
    assert_int_equal(ws_aircraft_check(&ac, &err), WS_E_RANGE);
    assert_non_null(strstr(err.message, "inertia"));
    ws_aircraft_generic(&ac);
    ac.Iyy_kgm2 = 1e-310;
    assert_int_equal(ws_aircraft_check(&ac, &err), WS_E_RANGE);
    ws_aircraft_generic(&ac);   /* large but fine */
    ac.mass_kg = 1e30;
    ac.Ixx_kgm2 = ac.Izz_kgm2 = ac.Iyy_kgm2 = 1e100;
    ws_assert_ok(ws_aircraft_check(&ac, &err));
}

/* Below WS_AERO_FADE_MPS of forward airspeed u the model blends (smoothstep
 * in u) into a drag q S CD0 along the relative wind: doc/theory.md s. 8.
 * At alpha = beta = 0 and zero controls the attached-flow forces are
 * X = -qS CD0, Z = -qS CL0, M = qS c Cm0, so every case has a closed form. */
static void reverse_flow_fades_to_drag(void **st)
{
    ws_aircraft ac;
    ws_controls u;
    ws_force_out fo;
    ws_air_data ad;
    const double z[3] = {0, 0, 0};
    double qS, V;
    int i;
    (void)st;
    ws_aircraft_generic(&ac);
    memset(&u, 0, sizeof u);
    /* air from behind and below (a tailwind at brake release): pure drag
     * along the relative wind, which pushes the aircraft forward */
    V = 4.0;
    eval(&ac, 170.0 * DEG, 0.0, V, z, &u, 0.0, &fo, &ad);
    qS = 0.5 * V * V * ac.wing_area_m2;
    for (i = 0; i < 3; i++) {
        double vb[3] = {V * cos(170.0 * DEG), 0.0, V * sin(170.0 * DEG)};
        ws_assert_near(fo.force_body_N[i], -qS * ac.aero.CD0 * vb[i] / V,
                       1e-9, 1e-12);
        ws_assert_near(fo.moment_body_Nm[i], 0.0, 0, 0);
        ws_assert_near(fo.dforce_dalphadot[i], 0.0, 0, 0);
        ws_assert_near(fo.dmoment_dbetadot[i], 0.0, 0, 0);
    }
    assert_true(fo.force_body_N[0] > 0.0);
    /* halfway, u = 2.5 m/s: s = 0.5, f = 0.5 */
    V = 0.5 * WS_AERO_FADE_MPS;
    eval(&ac, 0.0, 0.0, V, z, &u, 0.0, &fo, &ad);
    qS = 0.5 * V * V * ac.wing_area_m2;
    ws_assert_near(fo.force_body_N[0], -qS * ac.aero.CD0, 1e-9, 1e-12);
    ws_assert_near(fo.force_body_N[2], -0.5 * qS * ac.aero.CL0, 1e-9, 1e-12);
    ws_assert_near(fo.moment_body_Nm[1], 0.5 * qS * ac.chord_m * ac.aero.Cm0,
                   1e-9, 1e-12);
    /* at and above the fade speed: the attached-flow model, exactly */
    V = WS_AERO_FADE_MPS;
    eval(&ac, 0.0, 0.0, V, z, &u, 0.0, &fo, &ad);
    qS = 0.5 * V * V * ac.wing_area_m2;
    assert_true(fo.force_body_N[2] == -qS * ac.aero.CL0);
    assert_true(fo.force_body_N[0] == -qS * ac.aero.CD0);
    /* and thrust is never faded: 1000 N at u = 0.5 m/s all arrive */
    {
        ws_force_out f0, f1;
        eval(&ac, 0.0, 0.0, 0.5, z, &u, 0.0, &f0, &ad);
        eval(&ac, 0.0, 0.0, 0.5, z, &u, 1000.0, &f1, &ad);
        ws_assert_near(f1.force_body_N[0] - f0.force_body_N[0],
                       1000.0 * cos(ac.thrust_incidence_rad), 1e-9, 1e-12);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(longitudinal_forces),
        cmocka_unit_test(rates_and_sensitivities),
        cmocka_unit_test(lateral_axes_and_thrust),
        cmocka_unit_test(stability_axis_rates),
        cmocka_unit_test(aircraft_check),
        cmocka_unit_test(reverse_flow_fades_to_drag),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
