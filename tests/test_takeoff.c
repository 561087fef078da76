/*
 * test_takeoff.c -- the takeoff scenario (ws_takeoff.c): the still-air
 * figures of Ch. IV-3 / Fig. 4.8 within 10 %, the gear model (static
 * loads, rolling friction), the Fig. 5.4 geometry, a headwind shortens the
 * roll and a tailwind (air from behind at brake release) lengthens it, and
 * error paths, including a wind that fails at the first evaluation.
 */
#include "test_util.h"

#include "ws_scenario_int.h"

#define FT 0.3048
#define KT (1852.0 / 3600.0)
#define DEG (3.14159265358979323846 / 180.0)

static ws_aircraft pa_to(void)
{
    ws_aircraft ac;
    ws_error err;
    ws_assert_ok(ws_aircraft_builtin("PA-TO", &ac, &err));
    return ac;
}

static ws_scenario_results takeoff(const ws_scenario_spec *s,
                                   const ws_wind *w, ws_scenario **keep)
{
    ws_aircraft ac = pa_to();
    ws_scenario *sc = NULL;
    ws_scenario_results r;
    ws_error err;
    if (ws_scenario_create(s, &ac, w, &sc, &err) != WS_OK)
        fail_msg("create: %s", err.message);
    ws_assert_ok(ws_scenario_run(sc));
    r.struct_size = sizeof r;
    ws_assert_ok(ws_scenario_get_results(sc, &r));
    if (keep)
        *keep = sc;
    else
        ws_scenario_free(sc);
    return r;
}

/* Ch. IV-3: liftoff near 5000 ft; climb-out converging to about 10 deg
 * pitch, a 6.4 deg path, 1800 fpm and 160 kt; thrust about 75 %. */
static void test_still_air_figures(void **state)
{
    ws_scenario_spec s;
    ws_scenario_results r;
    ws_scenario *sc;
    const double *t;
    int32_t n, k;
    double ymax = 0.0;
    (void)state;
    ws_scenario_spec_init(&s, WS_PHASE_TAKEOFF);
    r = takeoff(&s, NULL, &sc);
    assert_int_equal(r.outcome, WS_OUTCOME_CLIMB_OUT);
    ws_assert_near(r.liftoff_distance_m, 5000.0 * FT, 0, 0.10);
    ws_assert_near(r.climb_angle_rad, 6.4 * DEG, 0, 0.10);
    ws_assert_near(r.climb_rate_mps, 1800.0 * FT / 60.0, 0, 0.10);
    ws_assert_near(r.climb_airspeed_mps, 160.0 * KT, 0, 0.10);
    ws_assert_near(r.climb_theta_rad, 10.0 * DEG, 0, 0.10);
    ws_assert_near(r.thrust_ratio_hold, 0.75, 0.01, 0);
    /* lifts off after rotation began, at a flying speed */
    assert_true(r.liftoff_airspeed_mps > s.rotate_speed_mps);
    t = ws_scenario_trajectory(sc, 0, &n);
    for (k = 0; k < n; k++) {
        const double *row = t + (size_t)k * WS_TRAJ_NCOLS;
        if (fabs(row[WS_TRAJ_Y_PATH]) > ymax)
            ymax = fabs(row[WS_TRAJ_Y_PATH]);
        /* the thrust never exceeds the 75 % roll limit */
        assert_true(row[WS_TRAJ_THRUST] <=
                    0.75 * pa_to().thrust_max_N * 1.001);
    }
    assert_true(ymax < 1.0);
    /* the pitch never overshoots 10 deg by more than 2 deg */
    for (k = 0; k < n; k++)
        assert_true(t[(size_t)k * WS_TRAJ_NCOLS + WS_TRAJ_THETA] <
                    12.0 * DEG);
    ws_scenario_free(sc);
}

/* Fig. 5.4: brake release 5000 ft + z0/tan(10 deg) before the centre
 * (AB, z0 = 66 ft: the centre is about 375 ft past the reference liftoff
 * point, as the text says). */
static void test_geometry(void **state)
{
    ws_scenario_spec s;
    ws_aircraft ac = pa_to();
    ws_scenario *sc;
    ws_error err;
    double c[2], d;
    (void)state;
    ws_scenario_spec_init(&s, WS_PHASE_TAKEOFF);
    ws_assert_ok(ws_path_preset("AB", WS_PHASE_TAKEOFF, &s.path));
    s.path.z0_m = 66.0 * FT;
    ws_assert_ok(ws_scenario_create(&s, &ac, NULL, &sc, &err));
    ws_jaws_ned_from_dissertation(s.path.x0_m, s.path.y0_m, c);
    d = hypot(sc->origin[0] - c[0], sc->origin[1] - c[1]);
    ws_assert_near(d - 5000.0 * FT, 375.0 * FT, 2.0 * FT, 0);
    /* along the heading: the centre lies ahead */
    assert_true((c[0] - sc->origin[0]) * sc->e[0] +
                    (c[1] - sc->origin[1]) * sc->e[1] >
                0.0);
    ws_scenario_free(sc);
    s.path.z0_m = -164.0 * FT; /* centre on the runway, before liftoff */
    ws_assert_ok(ws_scenario_create(&s, &ac, NULL, &sc, &err));
    d = hypot(sc->origin[0] - c[0], sc->origin[1] - c[1]);
    ws_assert_near(5000.0 * FT - d, 164.0 * FT / tan(10.0 * DEG), 1.0, 0);
    ws_scenario_free(sc);
}

/* At rest the legs carry the weight, shared by moment balance. */
static void test_gear_static(void **state)
{
    ws_aircraft ac = pa_to();
    ws_gear g;
    ws_state x;
    double W0[3] = {0, 0, 0}, nose, mainl, h;
    (void)state;
    ws_gear_init(&g, ac.mass_kg);
    h = g.strut_z_m - ac.mass_kg * WS_G0 / g.stiffness_Npm;
    memset(&x, 0, sizeof x);
    x.pos_ned_m[2] = -h;
    x.vel_air_body_mps[0] = 1e-9;
    ws__gear_loads(&g, &x, W0, &nose, &mainl);
    ws_assert_near(nose + mainl, ac.mass_kg * WS_G0, 0, 1e-9);
    ws_assert_near(nose * g.nose_x_m + mainl * g.main_x_m, 0.0,
                   1e-6 * ac.mass_kg * WS_G0, 0);
    /* lifted 0.3 m: the static compression is 0.25 m, no load */
    x.pos_ned_m[2] = -h - 0.3;
    ws__gear_loads(&g, &x, W0, &nose, &mainl);
    ws_assert_near(nose + mainl, 0.0, 0, 0);
}

/* Rolling with idle thrust: decelerates at about mu g. */
static void test_rolling_friction(void **state)
{
    ws_aircraft ac = pa_to();
    ws_sim_config cfg;
    ws_sim *sim;
    ws_gear g;
    ws_state x;
    ws_controls u;
    ws_error err;
    double v0 = 10.0, h;
    int k;
    (void)state;
    ws_sim_config_init(&cfg);
    ws_gear_init(&g, ac.mass_kg);
    ws_assert_ok(ws_sim_create(&cfg, &ac, NULL, &sim, &err));
    {
        static ws__gear_ctx gc;   /* outlives the sim in this test */
        gc.gear = &g;
        gc.nose_steer_rad = 0.0;
        ws_assert_ok(ws_sim_set_force_model(sim, ws__gear_force, &gc));
    }
    h = g.strut_z_m - ac.mass_kg * WS_G0 / g.stiffness_Npm;
    memset(&x, 0, sizeof x);
    memset(&u, 0, sizeof u);
    x.pos_ned_m[2] = -h;
    x.vel_air_body_mps[0] = v0;
    ws_assert_ok(ws_sim_set_state(sim, &x));
    for (k = 0; k < 40; k++)
        ws_assert_ok(ws_step(sim, 0.05, &u));
    ws_assert_ok(ws_sim_get_state(sim, &x));
    /* 2 s of rolling friction on the normal load m g - L, plus drag, at
     * the mean speed (about v0 - 0.2 m/s): at 10 m/s the drag adds about
     * 4 % to mu g and the lift takes about 1 % off it */
    {
        double rho = 0.0, V = v0 - 0.2, qS, dv_exp;
        ws_assert_ok(ws_atmosphere_isa(h, &rho, NULL, NULL, NULL));
        qS = 0.5 * rho * V * V * ac.wing_area_m2;
        dv_exp = 2.0 * (g.mu_roll * (WS_G0 - qS * ac.aero.CL0 / ac.mass_kg)
                        + qS * ac.aero.CD0 / ac.mass_kg);
        print_message("dv %.4f m/s, expected %.4f, mu g alone %.4f\n",
                      v0 - x.vel_air_body_mps[0], dv_exp,
                      2.0 * g.mu_roll * WS_G0);
        ws_assert_near(v0 - x.vel_air_body_mps[0], dv_exp, 0, 0.01);
    }
    ws_assert_near(-x.pos_ned_m[2], h, 0.01, 0); /* still on the gear */
    ws_sim_free(sim);
}

/* A headwind shortens the ground roll (Ch. V-1, Fig. 5.6). */
static void test_headwind_shorter_roll(void **state)
{
    ws_scenario_spec s;
    ws_scenario_results r0, r1;
    ws_wind *w;
    double e[3];
    (void)state;
    ws_scenario_spec_init(&s, WS_PHASE_TAKEOFF);
    s.end_height_m = 100.0 * FT;
    r0 = takeoff(&s, NULL, NULL);
    /* 10 kt against the AB heading: track azimuth pi/2 + theta */
    e[0] = -10.0 * KT * cos(0.5 * 3.14159265358979 + s.path.heading_rad);
    e[1] = -10.0 * KT * sin(0.5 * 3.14159265358979 + s.path.heading_rad);
    e[2] = 0.0;
    ws_assert_ok(ws_wind_create_constant(e, &w, NULL));
    r1 = takeoff(&s, w, NULL);
    assert_int_equal(r1.outcome, WS_OUTCOME_CLIMB_OUT);
    assert_true(r1.liftoff_distance_m < 0.9 * r0.liftoff_distance_m);
    /* the liftoff airspeed is set by the aircraft, not the wind */
    ws_assert_near(r1.liftoff_airspeed_mps, r0.liftoff_airspeed_mps, 0,
                   0.03);
    ws_wind_free(w);
}

/* A strong headwind shortens the roll further: 65 kt of airspeed come
 * before the engines have spooled up, and then they go on to the roll's
 * 75 % (they used to be frozen at 19-47 %, and 20 m/s of headwind ended on
 * the ground).  Liftoff distance falls monotonically with the headwind. */
static void test_strong_headwind(void **state)
{
    ws_scenario_spec s;
    ws_scenario_results r[4];
    ws_aircraft ac = pa_to();
    int k;
    (void)state;
    ws_scenario_spec_init(&s, WS_PHASE_TAKEOFF);
    s.end_height_m = 100.0 * FT;
    for (k = 0; k < 4; k++) {
        double hw = 10.0 * k, e[3];
        ws_wind *w;
        e[0] = -hw * cos(0.5 * 3.14159265358979 + s.path.heading_rad);
        e[1] = -hw * sin(0.5 * 3.14159265358979 + s.path.heading_rad);
        e[2] = 0.0;
        ws_assert_ok(ws_wind_create_constant(e, &w, NULL));
        r[k] = takeoff(&s, w, NULL);
        ws_wind_free(w);
        assert_int_equal(r[k].outcome, WS_OUTCOME_CLIMB_OUT);
        /* held at (or sent on to) the roll's limit */
        ws_assert_near(r[k].thrust_ratio_hold,
                       (ac.thrust_min_N + s.takeoff_thrust_max_ratio *
                        (ac.thrust_max_N - ac.thrust_min_N)) / ac.thrust_max_N,
                       0.01, 0);
        if (k > 0)
            assert_true(r[k].liftoff_distance_m <
                        0.85 * r[k - 1].liftoff_distance_m);
    }
}

/* All wheels off the runway is liftoff, also before the rotation speed:
 * a rotation speed the aircraft never reaches on the wheels still gives a
 * liftoff (with its distance and speed) and a climb-out. */
static void test_liftoff_before_rotation(void **state)
{
    ws_scenario_spec s;
    ws_scenario_results r;
    (void)state;
    ws_scenario_spec_init(&s, WS_PHASE_TAKEOFF);
    s.end_height_m = 100.0 * FT;
    s.rotate_speed_mps = 250.0 * KT;
    s.takeoff_runway_m = 20000.0;
    r = takeoff(&s, NULL, NULL);
    assert_true(isfinite(r.liftoff_distance_m));
    assert_true(r.liftoff_airspeed_mps < 250.0 * KT);
    assert_true(r.liftoff_airspeed_mps > 140.0 * KT);
    assert_int_equal(r.outcome, WS_OUTCOME_CLIMB_OUT);
}

/* The roll's largest main-wheel offset from the centreline: in still air
 * the aircraft stays on it, so the offset is half the main-gear track; a
 * steady 15 m/s (29 kt) crosswind pushes it further, and the nose-wheel
 * steering keeps it on the 45 m runway (5 m off; without it: 167 m). */
static void test_roll_offset(void **state)
{
    ws_scenario_spec s;
    ws_scenario_results r0, r1, r2;
    ws_aircraft ac = pa_to();
    ws_gear g;
    ws_wind *w;
    double e[3];
    (void)state;
    ws_scenario_spec_init(&s, WS_PHASE_TAKEOFF);
    s.end_height_m = 100.0 * FT;
    ws_gear_init(&g, ac.mass_kg);
    r0 = takeoff(&s, NULL, NULL);
    ws_assert_near(r0.roll_max_offset_m, 0.5 * g.main_track_m, 0.05, 0);
    /* crosswind: normal to the track azimuth pi/2 + theta */
    e[0] = -15.0 * sin(0.5 * 3.14159265358979 + s.path.heading_rad);
    e[1] = 15.0 * cos(0.5 * 3.14159265358979 + s.path.heading_rad);
    e[2] = 0.0;
    ws_assert_ok(ws_wind_create_constant(e, &w, NULL));
    r1 = takeoff(&s, w, NULL);
    ws_wind_free(w);
    assert_true(r1.roll_max_offset_m > r0.roll_max_offset_m + 1.0);
    assert_true(r1.roll_max_offset_m < s.runway_half_width_m);
    assert_true(isfinite(r1.liftoff_distance_m));
    /* the same wind from the other side: a steering sign error would put
     * one side on the runway and the other off it */
    e[0] = -e[0];
    e[1] = -e[1];
    ws_assert_ok(ws_wind_create_constant(e, &w, NULL));
    r2 = takeoff(&s, w, NULL);
    ws_wind_free(w);
    ws_assert_near(r2.roll_max_offset_m, r1.roll_max_offset_m, 0, 0.01);
    ws_assert_near(r2.end_y_m, -r1.end_y_m, 0.5, 0);
}

/* A weak engine is a result, not an error: the climb-out reference trim
 * (which sets the stabilizer only; its thrust is never flown) may need
 * more than thrust_max, and the takeoff still flies and reports. */
static void test_weak_engine_still_flies(void **state)
{
    ws_scenario_spec s;
    ws_aircraft ac = pa_to();
    ws_scenario *sc = NULL;
    ws_scenario_results r;
    ws_error err;
    (void)state;
    ac.thrust_max_N *= 0.6;
    ws_scenario_spec_init(&s, WS_PHASE_TAKEOFF);
    s.end_height_m = 100.0 * FT;
    if (ws_scenario_create(&s, &ac, NULL, &sc, &err) != WS_OK)
        fail_msg("create: %s", err.message);
    ws_assert_ok(ws_scenario_run(sc));
    r.struct_size = sizeof r;
    ws_assert_ok(ws_scenario_get_results(sc, &r));
    /* 60 % of the engine: 45 % of the PA-TO's thrust on the roll cannot
     * reach the rotation speed within the 3500 m runway */
    assert_int_equal(r.outcome, WS_OUTCOME_NO_LIFTOFF);
    assert_true(isnan(r.liftoff_distance_m));
    ws_scenario_free(sc);
    /* 80 %: it flies, with a longer roll than the full engine's */
    ac = pa_to();
    ac.thrust_max_N *= 0.8;
    if (ws_scenario_create(&s, &ac, NULL, &sc, &err) != WS_OK)
        fail_msg("create: %s", err.message);
    ws_assert_ok(ws_scenario_run(sc));
    ws_assert_ok(ws_scenario_get_results(sc, &r));
    assert_int_equal(r.outcome, WS_OUTCOME_CLIMB_OUT);
    assert_true(r.liftoff_distance_m > 5357.0 * FT * 1.1);
    ws_scenario_free(sc);
}

static void test_errors(void **state)
{
    ws_scenario_spec s;
    ws_aircraft ac = pa_to();
    ws_scenario *sc = NULL;
    ws_error err;
    (void)state;
    ws_scenario_spec_init(&s, WS_PHASE_TAKEOFF);
    s.rotate_speed_mps = 0.5;
    assert_int_equal(ws_scenario_create(&s, &ac, NULL, &sc, &err),
                     WS_E_RANGE);
    ws_scenario_spec_init(&s, WS_PHASE_TAKEOFF);
    s.gear.struct_size = 3;
    assert_int_equal(ws_scenario_create(&s, &ac, NULL, &sc, &err),
                     WS_E_VERSION);
    ws_scenario_spec_init(&s, WS_PHASE_TAKEOFF);
    ws_gear_init(&s.gear, ac.mass_kg);
    s.gear.stiffness_Npm = -1.0;
    assert_int_equal(ws_scenario_create(&s, &ac, NULL, &sc, &err),
                     WS_E_RANGE);
    /* the header's sign convention, and a strut the weight cannot bottom */
    ws_scenario_spec_init(&s, WS_PHASE_TAKEOFF);
    ws_gear_init(&s.gear, ac.mass_kg);
    s.gear.main_x_m = 1.0;
    assert_int_equal(ws_scenario_create(&s, &ac, NULL, &sc, &err),
                     WS_E_RANGE);
    ws_scenario_spec_init(&s, WS_PHASE_TAKEOFF);
    ws_gear_init(&s.gear, ac.mass_kg);
    s.gear.nose_x_m = -0.5;
    assert_int_equal(ws_scenario_create(&s, &ac, NULL, &sc, &err),
                     WS_E_RANGE);
    ws_scenario_spec_init(&s, WS_PHASE_TAKEOFF);
    ws_gear_init(&s.gear, ac.mass_kg);
    s.gear.stiffness_Npm = 1e5;
    assert_int_equal(ws_scenario_create(&s, &ac, NULL, &sc, &err),
                     WS_E_RANGE);
    assert_non_null(strstr(err.message, "soft"));
    ws_scenario_spec_init(&s, WS_PHASE_TAKEOFF);
    s.takeoff_thrust_max_ratio = 1.5;
    assert_int_equal(ws_scenario_create(&s, &ac, NULL, &sc, &err),
                     WS_E_RANGE);
    /* the EJ has no Table 4.2 takeoff column */
    ws_scenario_spec_init(&s, WS_PHASE_TAKEOFF);
    ws_assert_ok(ws_aircraft_builtin("EJ", &ac, &err));
    assert_int_equal(ws_scenario_create(&s, &ac, NULL, &sc, &err),
                     WS_E_OPTION);
    assert_null(sc);
}

/* A tailwind at brake release stronger than the 1 m/s initial speed puts
 * the air behind the aircraft (alpha = 180 deg).  The built-in model fades
 * to a drag there (doc/theory.md s. 8); before that, 24 m/s of tailwind
 * "lifted off" at 2 ft and 39 kt and hit the ground.  A tailwind lengthens
 * the roll, monotonically, and the liftoff airspeed stays the aircraft's. */
static void test_tailwind_start(void **state)
{
    ws_scenario_spec s;
    ws_scenario_results r[4];
    static const double tail[4] = {0.0, 5.0, 12.0, 24.0};
    int k;
    (void)state;
    ws_scenario_spec_init(&s, WS_PHASE_TAKEOFF);
    s.end_height_m = 100.0 * FT;
    for (k = 0; k < 4; k++) {
        double e[3];
        ws_wind *w;
        e[0] = tail[k] * cos(0.5 * 3.14159265358979 + s.path.heading_rad);
        e[1] = tail[k] * sin(0.5 * 3.14159265358979 + s.path.heading_rad);
        e[2] = 0.0;
        ws_assert_ok(ws_wind_create_constant(e, &w, NULL));
        r[k] = takeoff(&s, w, NULL);
        ws_wind_free(w);
        print_message("tailwind %4.1f m/s: liftoff %.0f ft at %.1f kt\n",
                      tail[k], r[k].liftoff_distance_m / FT,
                      r[k].liftoff_airspeed_mps / KT);
        assert_int_equal(r[k].outcome, WS_OUTCOME_CLIMB_OUT);
        assert_true(isfinite(r[k].thrust_ratio_hold));
        ws_assert_near(r[k].liftoff_airspeed_mps, r[0].liftoff_airspeed_mps,
                       0, 0.01);
        if (k > 0)
            assert_true(r[k].liftoff_distance_m >
                        1.05 * r[k - 1].liftoff_distance_m);
    }
}

/* The wind fails from its second call on: brake release is sampled, the
 * first evaluation of the roll fails.  The flight is "failed" and ends
 * where it started; its end figures are defined (they were uninitialised). */
static int fails_after_first(void *ud, double t, const double p[3],
                             ws_wind_sample *o)
{
    int *calls = ud;
    (void)t; (void)p;
    memset(o, 0, sizeof *o);
    return ++*calls > 1;
}

static void test_first_evaluation_fails(void **state)
{
    ws_scenario_spec s;
    ws_scenario_results r;
    ws_scenario *sc = NULL;
    ws_wind *w;
    int calls = 0;
    (void)state;
    ws_scenario_spec_init(&s, WS_PHASE_TAKEOFF);
    ws_assert_ok(ws_wind_create_callback(fails_after_first, &calls, &w, NULL));
    {
        ws_aircraft ac = pa_to();
        ws_error err;
        ws_assert_ok(ws_scenario_create(&s, &ac, w, &sc, &err));
    }
    calls = 0;
    ws_assert_ok(ws_scenario_run(sc));
    r.struct_size = sizeof r;
    ws_assert_ok(ws_scenario_get_results(sc, &r));
    assert_int_equal(r.outcome, WS_OUTCOME_FAILED);
    assert_true(calls >= 2);
    assert_true(r.end_x_m == 0.0 && r.end_y_m == 0.0);
    assert_true(r.end_height_m == 0.0 && r.end_sink_rate_mps == 0.0);
    assert_non_null(strstr(ws_scenario_errmsg(sc), "t = 0.00 s"));
    ws_scenario_free(sc);
    ws_wind_free(w);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_still_air_figures),
        cmocka_unit_test(test_geometry),
        cmocka_unit_test(test_gear_static),
        cmocka_unit_test(test_rolling_friction),
        cmocka_unit_test(test_headwind_shorter_roll),
        cmocka_unit_test(test_strong_headwind),
        cmocka_unit_test(test_liftoff_before_rotation),
        cmocka_unit_test(test_weak_engine_still_flies),
        cmocka_unit_test(test_roll_offset),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_tailwind_start),
        cmocka_unit_test(test_first_evaluation_fails),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
