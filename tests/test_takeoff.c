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
    /* the equations need an air speed at brake release */
    ws_scenario_spec_init(&s, WS_PHASE_TAKEOFF);
    s.initial_speed_mps = 1e-300;
    assert_int_equal(ws_scenario_create(&s, &ac, NULL, &sc, &err),
                     WS_E_RANGE);
    ws_scenario_spec_init(&s, WS_PHASE_TAKEOFF);
    s.initial_speed_mps = 0.005;
    assert_int_equal(ws_scenario_create(&s, &ac, NULL, &sc, &err),
                     WS_E_RANGE);
    /* ... which a tailwind equal to the ground speed takes away: run
     * says so (the header's one non-misuse error) */
    {
        ws_wind *w;
        double e[3];
        ws_scenario_spec_init(&s, WS_PHASE_TAKEOFF);
        /* along the runway, as in test_tailwind_start below */
        e[0] = s.initial_speed_mps *
               cos(0.5 * 3.14159265358979 + s.path.heading_rad);
        e[1] = s.initial_speed_mps *
               sin(0.5 * 3.14159265358979 + s.path.heading_rad);
        e[2] = 0.0;
        ws_assert_ok(ws_wind_create_constant(e, &w, NULL));
        if (ws_scenario_create(&s, &ac, w, &sc, &err) != WS_OK)
            fail_msg("create: %s", err.message);
        assert_int_equal(ws_scenario_run(sc), WS_E_RANGE);
        assert_non_null(strstr(ws_scenario_errmsg(sc), "airspeed"));
        ws_scenario_free(sc);
        sc = NULL;
        ws_wind_free(w);
    }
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

/* ---- liftoff: geometric, confirmed by a margin, independent of dt ---- */

/* A strut still compressed and extending fast has no normal force (the
 * damper cancels the spring) but its wheel is on the runway: no liftoff.
 * The force-based test of the past took such a frame for one. */
static void test_strut_rebound_not_liftoff(void **state)
{
    ws_aircraft ac = pa_to();
    ws_gear g;
    ws_state x;
    ws__liftoff lo;
    double W0[3] = {0, 0, 0}, nose, mainl, h, ds;
    (void)state;
    ws_gear_init(&g, ac.mass_kg);
    ds = ac.mass_kg * WS_G0 / g.stiffness_Npm;
    h = g.strut_z_m - ds;
    memset(&x, 0, sizeof x);
    x.vel_air_body_mps[0] = 60.0;
    /* 5 cm compressed, rising at 2 m/s: k c + c v < 0 on every leg */
    x.pos_ned_m[2] = -(g.strut_z_m - 0.05);
    x.vel_air_body_mps[2] = -2.0;
    ws__gear_loads(&g, &x, W0, &nose, &mainl);
    assert_true(nose == 0.0 && mainl == 0.0);
    ws_assert_near(ws__gear_compression(&g, &x), 0.05, 1e-12, 0);
    ws__liftoff_init(&lo, ds, 0.05 * ds, 0.5);
    assert_int_equal(ws__liftoff_update(&lo, 0.0, 0.0, 60.0, 0.2),
                     WS__LO_EV_NONE);
    assert_int_equal(ws__liftoff_update(&lo, 0.1, 6.0, 60.0,
                                        ws__gear_compression(&g, &x)),
                     WS__LO_EV_NONE);
    assert_int_equal(lo.state, WS__LO_ON_WHEELS);
    /* at rest on the gear the compression is the static one */
    x.pos_ned_m[2] = -h;
    x.vel_air_body_mps[2] = 0.0;
    ws_assert_near(ws__gear_compression(&g, &x), ds, 1e-12, 0);
    /* pitched up 10 deg with the nose 3 m up: the mains are the lowest */
    x.euler_rad[1] = 10.0 * DEG;
    x.pos_ned_m[2] = -(g.strut_z_m * cos(10.0 * DEG) -
                       g.main_x_m * sin(10.0 * DEG)) - 0.1;
    ws_assert_near(ws__gear_compression(&g, &x), -0.1, 1e-12, 0);
}

/* The detector on made-up compressions: the clearance interpolated within
 * the frame, a graze kept, a hop discarded, the margin confirming, a wheel
 * back on the runway after that a contact. */
static void test_liftoff_detector(void **state)
{
    ws__liftoff lo;
    (void)state;
    ws__liftoff_init(&lo, 0.25, 0.0125, 0.5);
    assert_int_equal(ws__liftoff_update(&lo, 1.0, 100.0, 70.0, 0.01),
                     WS__LO_EV_NONE);
    /* clear: the crossing halfway through the frame */
    assert_int_equal(ws__liftoff_update(&lo, 1.1, 107.0, 70.2, -0.01),
                     WS__LO_EV_CLEARED);
    ws_assert_near(lo.t, 1.05, 1e-12, 0);
    ws_assert_near(lo.s, 103.5, 1e-9, 0);
    ws_assert_near(lo.V, 70.1, 1e-12, 0);
    /* a hop: back on the runway 2 cm deep */
    assert_int_equal(ws__liftoff_update(&lo, 1.2, 114.0, 70.3, 0.02),
                     WS__LO_EV_HOP);
    assert_int_equal(lo.state, WS__LO_ON_WHEELS);
    assert_int_equal(lo.n_hops, 1);
    assert_true(isnan(lo.s));
    /* clear again at t = 1.3 exactly */
    assert_int_equal(ws__liftoff_update(&lo, 1.3, 121.0, 70.4, 0.0),
                     WS__LO_EV_CLEARED);
    ws_assert_near(lo.t, 1.3, 1e-12, 0);
    /* a graze: 2 mm for 0.2 s, the clearance goes on */
    assert_int_equal(ws__liftoff_update(&lo, 1.4, 128.0, 70.5, 0.002),
                     WS__LO_EV_NONE);
    assert_int_equal(ws__liftoff_update(&lo, 1.5, 135.0, 70.6, 0.002),
                     WS__LO_EV_NONE);
    assert_int_equal(ws__liftoff_update(&lo, 1.6, 142.0, 70.7, -0.1),
                     WS__LO_EV_NONE);
    assert_int_equal(lo.state, WS__LO_CLEAR);
    /* the lowest wheel at the margin: liftoff where the clearance began */
    assert_int_equal(ws__liftoff_update(&lo, 1.7, 149.0, 70.8, -0.25),
                     WS__LO_EV_LIFTOFF);
    ws_assert_near(lo.t, 1.3, 1e-12, 0);
    ws_assert_near(lo.s, 121.0, 1e-12, 0);
    assert_int_equal(ws__liftoff_update(&lo, 1.8, 156.0, 70.9, -0.01),
                     WS__LO_EV_NONE);
    assert_int_equal(ws__liftoff_update(&lo, 1.9, 163.0, 71.0, 0.001),
                     WS__LO_EV_CONTACT);
    /* a shallow contact that lasts beyond graze_s is a hop too */
    ws__liftoff_init(&lo, 0.25, 0.0125, 0.5);
    ws__liftoff_update(&lo, 0.0, 0.0, 70.0, 0.01);
    ws__liftoff_update(&lo, 0.1, 7.0, 70.0, -0.001);
    assert_int_equal(ws__liftoff_update(&lo, 0.2, 14.0, 70.0, 0.001),
                     WS__LO_EV_NONE);
    assert_int_equal(ws__liftoff_update(&lo, 0.6, 42.0, 70.0, 0.001),
                     WS__LO_EV_NONE);
    assert_int_equal(ws__liftoff_update(&lo, 0.7, 49.0, 70.0, 0.001),
                     WS__LO_EV_HOP);
}

/* The reviewer's case: PA-TO on GH through the synthetic 4-snapshot grid
 * (time clamp, 60 s after its first snapshot), Cases A, C and E of Table
 * 5.3, host frames 0.1 to 0.01 s.  Before the geometric liftoff a frame in
 * a strut rebound (N = 0, strut compressed) counted as the liftoff and the
 * next frame's contact ended Case C as a ground contact at 0.05-0.02 s,
 * Case E at 0.05 and 0.04 s.  Now every flight climbs out.  On GH the
 * aircraft rolls on one main wheel for about 4 s with lift close to the
 * weight before that wheel leaves, a near-tangency that turns the
 * trajectory's first-order change with the frame (millimetres at the
 * wheel) into up to 0.45 s of liftoff time (doc/theory-control.md,
 * section 6): the bound asserted, 0.6 s and 45 m. */
static void test_liftoff_dt_sweep(void **state)
{
    static const double dts[] = {0.1, 0.05, 0.04, 0.025, 0.02, 0.01};
    static const char cases[] = "ACE";
    ws_grid *g;
    ws_wind *w;
    ws_grid_wind_opts o;
    ws_error err;
    double t1;
    int c, k;
    (void)state;
    ws_assert_ok(ws_grid_load("data/jaws_synthetic_4snap.wsg", &g, &err));
    ws_assert_ok(ws_grid_get_time(g, 0, &t1));
    ws_grid_wind_opts_init(&o);
    o.outside = WS_OUTSIDE_CLAMP;
    o.time_clamp = 1;
    o.time_offset_s = t1 + 60.0;
    ws_assert_ok(ws_wind_create_grid(g, &o, &w, &err));
    for (c = 0; cases[c]; c++) {
        double smin = HUGE_VAL, smax = -HUGE_VAL;
        double tmin = HUGE_VAL, tmax = -HUGE_VAL;
        for (k = 0; k < 6; k++) {
            ws_scenario_spec s;
            ws_scenario_results r;
            ws_scenario_spec_init(&s, WS_PHASE_TAKEOFF);
            ws_assert_ok(ws_sim_config_case(&s.sim, cases[c]));
            s.dt_s = dts[k];
            ws_assert_ok(ws_path_preset("GH", WS_PHASE_TAKEOFF, &s.path));
            r = takeoff(&s, w, NULL);
            print_message("case %c dt %.3f: %s, liftoff %.1f m at %.2f s\n",
                          cases[c], dts[k], ws_outcome_name(r.outcome),
                          r.liftoff_distance_m, r.liftoff_time_s);
            assert_int_equal(r.outcome, WS_OUTCOME_CLIMB_OUT);
            assert_true(isfinite(r.liftoff_distance_m));
            if (r.liftoff_distance_m < smin) smin = r.liftoff_distance_m;
            if (r.liftoff_distance_m > smax) smax = r.liftoff_distance_m;
            if (r.liftoff_time_s < tmin) tmin = r.liftoff_time_s;
            if (r.liftoff_time_s > tmax) tmax = r.liftoff_time_s;
        }
        assert_true(tmax - tmin < 0.6);
        assert_true(smax - smin < 45.0);
    }
    ws_wind_free(w);
    ws_grid_free(g);
}

/* Still air, host frames 0.1 to 0.01 s: one outcome, and the liftoff
 * distance (interpolated within the frame) spreads by less than the
 * 7 m covered in one 0.1 s frame at the liftoff speed; from 0.05 s down
 * by less than 3 m. */
static void test_liftoff_dt_still_air(void **state)
{
    static const double dts[] = {0.1, 0.05, 0.04, 0.025, 0.02, 0.01};
    double smin = HUGE_VAL, smax = -HUGE_VAL, s05 = NAN, vlo = NAN;
    int k;
    (void)state;
    for (k = 0; k < 6; k++) {
        ws_scenario_spec s;
        ws_scenario_results r;
        ws_scenario_spec_init(&s, WS_PHASE_TAKEOFF);
        s.dt_s = dts[k];
        r = takeoff(&s, NULL, NULL);
        print_message("still air dt %.3f: liftoff %.2f m at %.3f s\n",
                      dts[k], r.liftoff_distance_m, r.liftoff_time_s);
        assert_int_equal(r.outcome, WS_OUTCOME_CLIMB_OUT);
        if (r.liftoff_distance_m < smin) smin = r.liftoff_distance_m;
        if (r.liftoff_distance_m > smax) smax = r.liftoff_distance_m;
        if (k == 0)
            vlo = r.liftoff_airspeed_mps;
        if (k == 1)
            s05 = r.liftoff_distance_m;
        if (k >= 1)
            assert_true(fabs(r.liftoff_distance_m - s05) < 3.0);
    }
    assert_true(smax - smin < vlo * 0.1);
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
        cmocka_unit_test(test_strut_rebound_not_liftoff),
        cmocka_unit_test(test_liftoff_detector),
        cmocka_unit_test(test_liftoff_dt_sweep),
        cmocka_unit_test(test_liftoff_dt_still_air),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
