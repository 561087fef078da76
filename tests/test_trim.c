/*
 * test_trim.c -- ws_trim (src/ws_trim.c): Table 4.1 of Chang (1985)
 * reproduced by the solver for the three built-in aircraft (a calibration
 * regression check), trims off the calibrated point against the lift
 * model's prediction, residuals, the
 * trim being an equilibrium of ws_step, constant-wind trims (headwind,
 * crosswind), the PA takeoff climb-out of Fig. 4.8, and error paths.
 */
#include "test_util.h"

#define FT 0.3048
#define DEG (3.14159265358979323846 / 180.0)
#define LBF 4.4482216152605

static void sl_config(ws_sim_config *cfg)
{
    ws_sim_config_init(cfg);
    cfg->density_mode = WS_DENSITY_CONSTANT;   /* doc/aircraft.md "Density" */
    cfg->density_kgpm3 = 1.225;
}

static ws_status trim_ac(const ws_aircraft *ac, double V, double gamma,
                         int surface, ws_trim_result *tr)
{
    ws_sim_config cfg;
    ws_trim_spec sp;
    sl_config(&cfg);
    ws_trim_spec_init(&sp);
    sp.airspeed_mps = V;
    sp.gamma_rad = gamma;
    sp.trim_surface = surface;
    return ws_trim(ac, &cfg, &sp, tr, NULL);
}

static ws_status trim_named(const char *name, double V, double gamma,
                            int surface, ws_trim_result *tr)
{
    ws_aircraft ac;
    ws_sim_config cfg;
    ws_trim_spec sp;
    ws_error err;
    ws_assert_ok(ws_aircraft_builtin(name, &ac, &err));
    sl_config(&cfg);
    ws_trim_spec_init(&sp);
    sp.airspeed_mps = V;
    sp.gamma_rad = gamma;
    sp.trim_surface = surface;
    return ws_trim(&ac, &cfg, &sp, tr, &err);
}

/* Table 4.1: alpha within 0.1 deg, thrust within 2 %, the trim surface
 * within 0.1 deg, with the appendix airspeeds.
 * CALIBRATION REGRESSION CHECK, not an independent validation: the
 * built-in aircraft's CL0/Cm0/CD0 (and thrust line) were calibrated so that
 * the solver lands on exactly these Table 4.1 values (doc/aircraft.md), so
 * meeting them shows the data and the solver still agree with that
 * calibration.  The residual, kinematic and engine assertions below are
 * independent of it; test_trim_off_calibration checks trims away from the
 * calibrated points. */
static void test_table_4_1(void **state)
{
    static const struct {
        const char *name;
        double V_fts, gam, alpha, surf, T;
        int which;
    } T41[] = {
        {"PA", 230.0, -3.00, 7.20, -5.62, 13762.0, WS_TRIM_STABILIZER},
        {"STOL", 118.0, -3.00, 5.61, -5.49, 2343.0, WS_TRIM_ELEVATOR},
        {"EJ", 248.0, -2.96, 8.28, -6.20, 5147.0, WS_TRIM_STABILIZER},
    };
    size_t i;
    int j;
    (void)state;
    for (i = 0; i < sizeof T41 / sizeof T41[0]; i++) {
        ws_trim_result tr;
        double surf;
        ws_assert_ok(trim_named(T41[i].name, T41[i].V_fts * FT,
                                T41[i].gam * DEG, T41[i].which, &tr));
        surf = T41[i].which == WS_TRIM_STABILIZER ? tr.controls.stabilizer_rad
                                                   : tr.controls.elevator_rad;
        ws_assert_near(tr.alpha_rad / DEG, T41[i].alpha, 0.1, 0);
        ws_assert_near(surf / DEG, T41[i].surf, 0.1, 0);
        ws_assert_near(tr.thrust_N / LBF, T41[i].T, 0, 0.02);
        /* steady straight glide: theta = alpha + gamma, wings level */
        ws_assert_near(tr.theta_rad, tr.alpha_rad + T41[i].gam * DEG, 1e-12, 0);
        ws_assert_near(tr.bank_rad, 0.0, 1e-9, 0);
        assert_true(tr.residual_norm <= 1e-10);
        for (j = 0; j < 6; j++)
            assert_true(fabs(tr.residual[j]) <= 1e-10);
        assert_true(tr.path_residual_mps <= 1e-9);
        assert_true(tr.iterations >= 1 && tr.iterations < 20);
        /* RATE engines: no thrust-rate command, no thrust rate */
        ws_assert_near(tr.controls.thrust_cmd, 0.0, 0, 0);
        ws_assert_near(tr.state.thrust_rate_Nps, 0.0, 0, 0);
    }
}

/* Away from the calibrated Table 4.1 point the trim is not tuned to
 * anything, so there it must follow the aircraft file's lift model.  From
 * the force balance normal to the path, C_L = (W cos g - T sin(alpha + i_T))
 * / (qbar S), and the file's linear lift (below alpha_star, q = 0)
 * C_L = CL0 + CLa alpha + CLde de + CLit i_T, the angle of attack at a new
 * airspeed or weight is predicted from the calibrated trim as
 *   alpha2 = alpha1 + (CL2 - CL1 - CLit (iT2 - iT1) - CLde (de2 - de1)) / CLa
 * with CL1, CL2 computed here from W, V, rho, S (the thrust's small normal
 * component taken from each trim).  Checked at +15 % and -10 % airspeed
 * (-15 % would pass alpha_star = 12 deg, where the file's CLa2 bends the
 * lift curve) and +10 % weight: direction (faster: lower alpha; heavier:
 * higher) and amount (within 0.01 deg of a move of 1.4 to 3.4 deg).  The
 * solver's own reported CL is compared with the balance too. */
static void test_trim_off_calibration(void **state)
{
    static const struct {
        double v_scale, m_scale;
    } C[] = {{1.15, 1.0}, {0.90, 1.0}, {1.0, 1.10}};
    ws_aircraft ac0;
    ws_sim_config cfg;
    ws_trim_spec sp;
    ws_trim_result t1;
    ws_error err;
    const double V1 = 230.0 * FT, gam = -3.0 * DEG, rho = 1.225;
    double CL1;
    size_t i;
    (void)state;
    ws_assert_ok(ws_aircraft_builtin("PA", &ac0, &err));
    sl_config(&cfg);
    ws_trim_spec_init(&sp);
    sp.airspeed_mps = V1;
    sp.gamma_rad = gam;
    sp.trim_surface = WS_TRIM_STABILIZER;
    ws_assert_ok(ws_trim(&ac0, &cfg, &sp, &t1, &err));
    CL1 = (ac0.mass_kg * 9.80665 * cos(gam) -
           t1.thrust_N * sin(t1.alpha_rad + ac0.thrust_incidence_rad)) /
          (0.5 * rho * V1 * V1 * ac0.wing_area_m2);
    ws_assert_near(t1.CL, CL1, 0, 1e-6);
    for (i = 0; i < sizeof C / sizeof C[0]; i++) {
        ws_aircraft ac = ac0;
        ws_trim_result t2;
        double V2 = V1 * C[i].v_scale, CL2, a2, dit, dde;
        ac.mass_kg *= C[i].m_scale;
        sp.airspeed_mps = V2;
        ws_assert_ok(ws_trim(&ac, &cfg, &sp, &t2, &err));
        assert_true(t2.residual_norm <= 1e-10);
        CL2 = (ac.mass_kg * 9.80665 * cos(gam) -
               t2.thrust_N * sin(t2.alpha_rad + ac.thrust_incidence_rad)) /
              (0.5 * rho * V2 * V2 * ac.wing_area_m2);
        dit = t2.controls.stabilizer_rad - t1.controls.stabilizer_rad;
        dde = t2.controls.elevator_rad - t1.controls.elevator_rad;
        a2 = t1.alpha_rad + (CL2 - CL1 - ac.aero.CLit * dit -
                             ac.aero.CLde * dde) / ac.aero.CLa;
        assert_true(t2.alpha_rad < ac.aero.alpha_star_rad); /* linear */
        /* direction: more lift coefficient needed, more alpha */
        assert_true((t2.alpha_rad - t1.alpha_rad) * (CL2 - CL1) > 0.0);
        ws_assert_near(t2.alpha_rad / DEG, a2 / DEG, 0.01, 0);
        ws_assert_near(t2.CL, CL2, 0, 1e-6);
        /* the move is not small compared with the tolerance */
        assert_true(fabs(t2.alpha_rad - t1.alpha_rad) > 0.5 * DEG);
    }
}

/* The solution is an equilibrium of the integrator, not only of the
 * solver's residual: 20 s of RK4 leave the state where it was. */
static void test_trim_is_equilibrium(void **state)
{
    ws_aircraft ac;
    ws_sim_config cfg;
    ws_trim_spec sp;
    ws_trim_result tr;
    ws_sim *sim;
    ws_state x, xd;
    ws_error err;
    int k;
    (void)state;
    ws_assert_ok(ws_aircraft_builtin("PA", &ac, &err));
    sl_config(&cfg);
    ws_trim_spec_init(&sp);
    sp.airspeed_mps = 230.0 * FT;
    sp.pos_ned_m[2] = -600.0;
    ws_assert_ok(ws_trim(&ac, &cfg, &sp, &tr, &err));
    ws_assert_ok(ws_sim_create(&cfg, &ac, NULL, &sim, &err));
    ws_assert_ok(ws_derivatives(sim, &tr.state, &tr.controls, &xd, NULL));
    for (k = 0; k < 3; k++) {
        assert_true(fabs(xd.vel_air_body_mps[k]) < 1e-9);
        assert_true(fabs(xd.omega_body_radps[k]) < 1e-9);
    }
    /* sink rate = V sin 3 deg */
    ws_assert_near(xd.pos_ned_m[2], 230.0 * FT * sin(3.0 * DEG), 1e-9, 0);
    ws_assert_ok(ws_sim_set_state(sim, &tr.state));
    for (k = 0; k < 200; k++)
        ws_assert_ok(ws_step(sim, 0.1, &tr.controls));
    ws_assert_ok(ws_sim_get_state(sim, &x));
    ws_assert_near(atan2(x.vel_air_body_mps[2], x.vel_air_body_mps[0]),
                   tr.alpha_rad, 1e-6, 0);
    ws_assert_near(x.euler_rad[1], tr.theta_rad, 1e-6, 0);
    ws_assert_near(x.vel_air_body_mps[0], tr.state.vel_air_body_mps[0], 1e-5, 0);
    ws_assert_near(x.pos_ned_m[0], 20.0 * 230.0 * FT * cos(3.0 * DEG), 1e-3, 0);
    ws_sim_free(sim);
}

/* A steady uniform wind changes only the path geometry: the trim for an
 * inertial -3 deg path in a headwind equals the still-air trim on the
 * air-relative path angle it implies, and a crosswind gives a crab with
 * wings level and the same alpha. */
static void test_constant_wind(void **state)
{
    ws_aircraft ac;
    ws_sim_config cfg;
    ws_trim_spec sp;
    ws_trim_result hw, still, xw;
    ws_error err;
    double V = 230.0 * FT, g3 = -3.0 * DEG, Wh = 10.0, Ve, ga, vx, vy, crab;
    double L[9], ve[3];
    int i;
    (void)state;
    ws_assert_ok(ws_aircraft_builtin("PA", &ac, &err));
    sl_config(&cfg);

    /* headwind: track north, wind blowing south */
    ws_trim_spec_init(&sp);
    sp.airspeed_mps = V;
    sp.gamma_rad = g3;
    sp.wind_ned_mps[0] = -Wh;
    ws_assert_ok(ws_trim(&ac, &cfg, &sp, &hw, &err));
    /* by hand: V_E = s (cos g, 0, -sin g), |V_E - W| = V */
    {
        double a = 1.0, b = -2.0 * (-Wh * cos(g3)), c = Wh * Wh - V * V;
        Ve = (-b + sqrt(b * b - 4 * a * c)) / 2.0;
    }
    ga = asin(Ve * sin(g3) / V);
    ws_assert_near(hw.air_gamma_rad, ga, 1e-12, 0);
    ws_trim_spec_init(&sp);
    sp.airspeed_mps = V;
    sp.gamma_rad = ga;
    ws_assert_ok(ws_trim(&ac, &cfg, &sp, &still, &err));
    ws_assert_near(hw.alpha_rad, still.alpha_rad, 1e-9, 0);
    ws_assert_near(hw.thrust_N, still.thrust_N, 1e-6, 1e-9);
    ws_assert_near(hw.controls.stabilizer_rad, still.controls.stabilizer_rad,
                   1e-9, 0);
    /* the headwind lowers the ground speed and so the sink rate: the air
     * path is shallower than 3 deg and needs more thrust than still air */
    assert_true(ga > g3 + 0.1 * DEG);
    {
        ws_trim_result s3;
        ws_trim_spec_init(&sp);
        sp.airspeed_mps = V;
        sp.gamma_rad = g3;
        ws_assert_ok(ws_trim(&ac, &cfg, &sp, &s3, &err));
        assert_true(hw.thrust_N > s3.thrust_N + 100.0);
    }

    /* crosswind: track north, 10 m/s wind toward the west */
    ws_trim_spec_init(&sp);
    sp.airspeed_mps = V;
    sp.gamma_rad = g3;
    sp.wind_ned_mps[1] = -Wh;
    ws_assert_ok(ws_trim(&ac, &cfg, &sp, &xw, &err));
    /* air-relative velocity has a +east component of 10 m/s */
    vy = Wh;
    vx = sqrt(V * V * cos(xw.air_gamma_rad) * cos(xw.air_gamma_rad) - vy * vy);
    crab = atan2(vy, vx);
    ws_assert_near(xw.psi_rad, crab, 1e-9, 0);
    ws_assert_near(xw.bank_rad, 0.0, 1e-6, 0);
    assert_true(xw.path_residual_mps < 1e-9);
    /* inertial velocity from the state points north */
    ws_dcm_body_from_ned(xw.state.euler_rad, L);
    for (i = 0; i < 3; i++)
        ve[i] = L[0 + i] * xw.state.vel_air_body_mps[0]
                + L[3 + i] * xw.state.vel_air_body_mps[1]
                + L[6 + i] * xw.state.vel_air_body_mps[2] + sp.wind_ned_mps[i];
    ws_assert_near(ve[1], 0.0, 1e-9, 0);
    ws_assert_near(atan2(-ve[2], ve[0]), g3, 1e-9, 0);
    /* and the air-relative trim is the still-air one on that air path */
    ws_trim_spec_init(&sp);
    sp.airspeed_mps = V;
    sp.gamma_rad = xw.air_gamma_rad;
    ws_assert_ok(ws_trim(&ac, &cfg, &sp, &still, &err));
    ws_assert_near(xw.alpha_rad, still.alpha_rad, 1e-9, 0);
    ws_assert_near(xw.thrust_N, still.thrust_N, 1e-6, 1e-9);
}

/* Trimming the elevator with the stabilizer held at its own trim value
 * finds a zero elevator and the same alpha. */
static void test_surface_choice(void **state)
{
    ws_aircraft ac;
    ws_sim_config cfg;
    ws_trim_spec sp;
    ws_trim_result a, b;
    ws_error err;
    (void)state;
    ws_assert_ok(ws_aircraft_builtin("PA", &ac, &err));
    sl_config(&cfg);
    ws_trim_spec_init(&sp);
    sp.airspeed_mps = 230.0 * FT;
    ws_assert_ok(ws_trim(&ac, &cfg, &sp, &a, &err));
    sp.trim_surface = WS_TRIM_ELEVATOR;
    sp.fixed_surface_rad = a.controls.stabilizer_rad;
    ws_assert_ok(ws_trim(&ac, &cfg, &sp, &b, &err));
    ws_assert_near(b.controls.elevator_rad, 0.0, 1e-9, 0);
    ws_assert_near(b.controls.stabilizer_rad, a.controls.stabilizer_rad, 0, 0);
    ws_assert_near(b.alpha_rad, a.alpha_rad, 1e-9, 0);
}

/* PA-TO: the Fig. 4.8 climb-out (160 kt, 1800 fpm, pitch 10 deg) needs
 * about 75 % of the maximum thrust (Ch. IV-3). */
static void test_takeoff_climb(void **state)
{
    ws_aircraft ac;
    ws_trim_result tr;
    ws_error err;
    double V = 160.0 * 1852.0 / 3600.0, g = asin(1800.0 * FT / 60.0 / V);
    (void)state;
    ws_assert_ok(trim_named("PA-TO", V, g, WS_TRIM_STABILIZER, &tr));
    ws_assert_ok(ws_aircraft_builtin("PA-TO", &ac, &err));
    ws_assert_near(tr.theta_rad / DEG, 10.0, 0.1, 0);
    ws_assert_near(tr.thrust_N / ac.thrust_max_N, 0.75, 0.015, 0);
    ws_assert_near(g / DEG, 6.4, 0.05, 0);
}

/* ISA at sea level is 1.225 kg/m^3: the same trim as the constant
 * density; at the Denver field elevation the thinner air needs a larger
 * alpha. */
static void test_density(void **state)
{
    ws_aircraft ac;
    ws_sim_config cfg;
    ws_trim_spec sp;
    ws_trim_result sl, isa, den;
    ws_error err;
    (void)state;
    ws_assert_ok(ws_aircraft_builtin("PA", &ac, &err));
    sl_config(&cfg);
    ws_trim_spec_init(&sp);
    sp.airspeed_mps = 230.0 * FT;
    ws_assert_ok(ws_trim(&ac, &cfg, &sp, &sl, &err));
    ws_sim_config_init(&cfg);
    cfg.density_mode = WS_DENSITY_ISA;
    ws_assert_ok(ws_trim(&ac, &cfg, &sp, &isa, &err));
    ws_assert_near(isa.rho_kgpm3, 1.225, 1e-3, 0);
    ws_assert_near(isa.alpha_rad, sl.alpha_rad, 1e-4, 0);
    cfg.field_elevation_m = 1609.0;
    ws_assert_ok(ws_trim(&ac, &cfg, &sp, &den, &err));
    assert_true(den.rho_kgpm3 < 1.06 && den.rho_kgpm3 > 1.03);
    assert_true(den.alpha_rad > sl.alpha_rad + 1.0 * DEG);
}

/* The solver converges over the approach and climb envelope of each
 * aircraft, and the thrust needed grows with the path angle and, on the
 * back side of the drag curve at fixed path, as the speed drops. */
static void test_envelope(void **state)
{
    static const struct {
        const char *name;
        double v0, v1;      /* m/s */
        int g0, g1;         /* path angles g0..g1 in 2-deg steps */
        int surf;
    } A[] = {
        {"PA", 62.0, 90.0, -3, 3, WS_TRIM_STABILIZER},
        {"PA-TO", 75.0, 110.0, 0, 4, WS_TRIM_STABILIZER},
        {"EJ", 68.0, 100.0, -3, 3, WS_TRIM_STABILIZER},
        {"STOL", 32.0, 50.0, -3, 3, WS_TRIM_ELEVATOR},
    };
    size_t i;
    int iv, ig;
    (void)state;
    for (i = 0; i < sizeof A / sizeof A[0]; i++) {
        for (iv = 0; iv <= 4; iv++) {
            double V = A[i].v0 + (A[i].v1 - A[i].v0) * iv / 4.0, Tprev = -1.0;
            for (ig = A[i].g0; ig <= A[i].g1; ig++) {
                ws_trim_result tr;
                ws_aircraft ac;
                ws_status rc = trim_named(A[i].name, V, 2.0 * ig * DEG,
                                          A[i].surf, &tr);
                ws_assert_ok(ws_aircraft_builtin(A[i].name, &ac, NULL));
                if (rc == WS_E_RANGE) {
                    /* beyond the engine: the same trim with unlimited
                     * thrust must exist and need more than thrust_max */
                    ac.thrust_max_N = 1e9;
                    rc = trim_ac(&ac, V, 2.0 * ig * DEG, A[i].surf, &tr);
                    assert_int_equal(rc, WS_OK);
                    ws_assert_ok(ws_aircraft_builtin(A[i].name, &ac, NULL));
                    assert_true(tr.thrust_N > ac.thrust_max_N);
                } else if (rc != WS_OK) {
                    fail_msg("%s V %.1f gamma %d deg: %s", A[i].name, V,
                             2 * ig, ws_strerror(rc));
                } else {
                    assert_true(tr.thrust_N <= ac.thrust_max_N);
                }
                assert_true(tr.residual_norm <= 1e-10);
                assert_true(tr.thrust_N > Tprev);
                Tprev = tr.thrust_N;
            }
        }
    }
}

/* WS_ENGINE_LEVEL: the command is the thrust itself. */
static void test_level_engine(void **state)
{
    ws_aircraft ac;
    ws_sim_config cfg;
    ws_trim_spec sp;
    ws_trim_result tr;
    ws_sim *sim;
    ws_state xd;
    ws_error err;
    (void)state;
    ws_aircraft_generic(&ac);
    assert_int_equal(ac.engine_mode, WS_ENGINE_LEVEL);
    sl_config(&cfg);
    ws_trim_spec_init(&sp);
    sp.airspeed_mps = 72.0;
    ws_assert_ok(ws_trim(&ac, &cfg, &sp, &tr, &err));
    ws_assert_near(tr.controls.thrust_cmd, tr.thrust_N, 0, 0);
    ws_assert_ok(ws_sim_create(&cfg, &ac, NULL, &sim, &err));
    ws_assert_ok(ws_derivatives(sim, &tr.state, &tr.controls, &xd, NULL));
    ws_assert_near(xd.thrust_N, 0.0, 1e-9, 0);
    ws_assert_near(xd.thrust_rate_Nps, 0.0, 1e-9, 0);
    ws_sim_free(sim);
}

/* In a uniform wind the five modelling cases of Table 5.3 agree. */
static void test_model_cases(void **state)
{
    ws_aircraft ac;
    ws_sim_config cfg;
    ws_trim_spec sp;
    ws_trim_result ref, tr;
    ws_error err;
    const char *c;
    (void)state;
    ws_assert_ok(ws_aircraft_builtin("EJ", &ac, &err));
    ws_trim_spec_init(&sp);
    sp.airspeed_mps = 248.0 * FT;
    sp.gamma_rad = -2.96 * DEG;
    sp.wind_ned_mps[0] = -7.0;
    sp.wind_ned_mps[1] = 4.0;
    sl_config(&cfg);
    ws_assert_ok(ws_trim(&ac, &cfg, &sp, &ref, &err));
    for (c = "ABCDE"; *c; c++) {
        sl_config(&cfg);
        ws_assert_ok(ws_sim_config_case(&cfg, *c));
        ws_assert_ok(ws_trim(&ac, &cfg, &sp, &tr, &err));
        ws_assert_near(tr.alpha_rad, ref.alpha_rad, 1e-10, 0);
        ws_assert_near(tr.thrust_N, ref.thrust_N, 1e-6, 1e-10);
        ws_assert_near(tr.psi_rad, ref.psi_rad, 1e-10, 0);
    }
}

static void test_errors(void **state)
{
    ws_aircraft ac;
    ws_sim_config cfg;
    ws_trim_spec sp;
    ws_trim_result tr, before;
    ws_error err;
    (void)state;
    ws_assert_ok(ws_aircraft_builtin("STOL", &ac, &err));
    sl_config(&cfg);
    memset(&tr, 0x77, sizeof tr);
    before = tr;
    ws_trim_spec_init(&sp);
    sp.airspeed_mps = 118.0 * FT;
    /* STOL has no movable stabilizer: singular Jacobian */
    assert_int_equal(ws_trim(&ac, &cfg, &sp, &tr, &err), WS_E_NOCONVERGE);
    assert_non_null(strstr(err.message, "trim surface"));
    sp.trim_surface = 7;
    assert_int_equal(ws_trim(&ac, &cfg, &sp, &tr, &err), WS_E_OPTION);
    sp.trim_surface = WS_TRIM_ELEVATOR;
    sp.airspeed_mps = -1.0;
    assert_int_equal(ws_trim(&ac, &cfg, &sp, &tr, &err), WS_E_RANGE);
    sp.airspeed_mps = 36.0;
    sp.wind_ned_mps[1] = 40.0;    /* a 40 m/s crosswind at 36 m/s airspeed */
    assert_int_equal(ws_trim(&ac, &cfg, &sp, &tr, &err), WS_E_RANGE);
    assert_non_null(strstr(err.message, "too strong"));
    sp.wind_ned_mps[1] = 0.0;
    sp.gamma_rad = NAN;
    assert_int_equal(ws_trim(&ac, &cfg, &sp, &tr, &err), WS_E_NONFINITE);
    sp.gamma_rad = -0.05;
    sp.max_iter = 1;
    sp.tol = 1e-300;
    assert_int_equal(ws_trim(&ac, &cfg, &sp, &tr, &err), WS_E_NOCONVERGE);
    assert_non_null(strstr(err.message, "after 1 iterations"));
    /* PA-TO (low drag) cannot descend 6 deg at 75 m/s with thrust >= 0 */
    {
        ws_trim_result t6;
        assert_int_equal(trim_named("PA-TO", 75.0, -6.0 * DEG,
                                    WS_TRIM_STABILIZER, &t6), WS_E_RANGE);
    }
    ws_trim_spec_init(&sp);
    sp.struct_size = 3;
    assert_int_equal(ws_trim(&ac, &cfg, &sp, &tr, &err), WS_E_VERSION);
    assert_int_equal(ws_trim(NULL, &cfg, &sp, &tr, &err), WS_E_NULL);
    ac.mass_kg = -1.0;
    ws_trim_spec_init(&sp);
    assert_int_equal(ws_trim(&ac, &cfg, &sp, &tr, &err), WS_E_RANGE);
    assert_memory_equal(&tr, &before, sizeof tr);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table_4_1),
        cmocka_unit_test(test_trim_off_calibration),
        cmocka_unit_test(test_trim_is_equilibrium),
        cmocka_unit_test(test_constant_wind),
        cmocka_unit_test(test_surface_choice),
        cmocka_unit_test(test_takeoff_climb),
        cmocka_unit_test(test_density),
        cmocka_unit_test(test_envelope),
        cmocka_unit_test(test_level_engine),
        cmocka_unit_test(test_model_cases),
        cmocka_unit_test(test_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
