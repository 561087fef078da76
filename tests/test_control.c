/*
 * test_control.c -- the control laws of Eq. 4.6-4.11 (ws_control.c):
 * Table 4.2 conversions, the sense of every term, limits, the engine-lag
 * limiter, reference rates, the go-around cone and the severity classes.
 */
#include "test_util.h"

#define FT 0.3048
#define LBF 4.4482216152605
#define DEG (3.14159265358979323846 / 180.0)

static void ap_for(const char *name, ws_autopilot *ap, ws_aircraft *ac)
{
    ws_error err;
    ws_assert_ok(ws_aircraft_builtin(name, ac, &err));
    ws_assert_ok(ws_autopilot_init(ap, ac, NULL, &err));
}

static ws_control_input trimmed_input(const ws_autopilot *ap)
{
    ws_control_input in;
    ws_control_input_init(&in);
    in.sink_rate_mps = 3.6;
    in.sink_rate_ref_mps = 3.6;
    in.euler_rad[0] = ap->phi_ref_rad;
    in.euler_rad[1] = ap->theta_ref_rad;
    in.euler_rad[2] = ap->psi_ref_rad;
    in.airspeed_mps = ap->airspeed_ref_mps;
    in.thrust_N = 60000.0;
    return in;
}

/* Table 4.2 in English units -> SI by independent arithmetic. */
static void test_table42_conversion(void **state)
{
    ws_control_gains g;
    (void)state;
    ws_assert_ok(ws_control_gains_table42("PA", WS_PHASE_APPROACH, &g));
    assert_int_equal(g.struct_size, sizeof g);
    /* -0.003 rad per ft/s: 1 m/s is 3.2808 ft/s */
    ws_assert_near(g.kE_zdot, -0.003 * (1.0 / FT), 1e-12, 0);
    ws_assert_near(g.kE_theta, 0.1, 1e-15, 0);
    ws_assert_near(g.kR_ydot, -0.03 / FT, 1e-12, 0);
    ws_assert_near(g.kR_psi, -0.1, 1e-15, 0);
    ws_assert_near(g.kA_ydot, -0.00003 / FT, 1e-15, 0);
    ws_assert_near(g.kA_phi, -0.06, 1e-15, 0);
    /* -68.5 (lbf/s)/(ft/s) is about -1000 (N/s)/(m/s) */
    ws_assert_near(g.kT_xdot, -68.5 * LBF / FT, 1e-9, 0);
    ws_assert_near(g.kT_xdot, -999.7, 0.1, 0);
    ws_assert_ok(ws_control_gains_table42("stol", WS_PHASE_APPROACH, &g));
    ws_assert_near(g.kE_theta, 0.2, 1e-15, 0);
    ws_assert_near(g.kT_xdot, ws_to_si(-17.1, WS_UNIT_LBF) /
                                  ws_to_si(1.0, WS_UNIT_FT_S), 1e-9, 0);
    ws_assert_ok(ws_control_gains_table42("EJ", WS_PHASE_APPROACH, &g));
    ws_assert_near(g.kR_psi, -0.006, 1e-15, 0);
    ws_assert_ok(ws_control_gains_table42("PA-TO", WS_PHASE_TAKEOFF, &g));
    ws_assert_near(g.kT_xdot, -30.8 * LBF / FT, 1e-9, 0);
    /* the default is the PA landing column */
    {
        ws_control_gains d;
        ws_control_gains_init(&d);
        ws_assert_ok(ws_control_gains_table42("PA", WS_PHASE_APPROACH, &g));
        assert_memory_equal(&d, &g, sizeof g);
    }
}

static void test_table42_errors(void **state)
{
    ws_control_gains g;
    (void)state;
    memset(&g, 0x5a, sizeof g);
    assert_int_equal(ws_control_gains_table42("EJ", WS_PHASE_TAKEOFF, &g),
                     WS_E_OPTION);
    assert_int_equal(ws_control_gains_table42("B747", WS_PHASE_APPROACH, &g),
                     WS_E_OPTION);
    assert_int_equal(ws_control_gains_table42("PA", 7, &g), WS_E_OPTION);
    assert_int_equal(ws_control_gains_table42(NULL, 0, &g), WS_E_NULL);
    assert_int_equal(g.struct_size, 0x5a5a5a5au); /* unchanged */
}

/* At the references every term vanishes: the trim controls come out. */
static void test_trim_is_fixed_point(void **state)
{
    ws_autopilot ap;
    ws_aircraft ac;
    ws_control_input in;
    ws_controls u;
    (void)state;
    ap_for("PA", &ap, &ac);
    ap.trim.elevator_rad = 0.01;
    ap.trim.stabilizer_rad = -5.6 * DEG;
    ap.theta_ref_rad = 4.0 * DEG;
    ap.psi_ref_rad = 0.3;
    ap.airspeed_ref_mps = 70.0;
    in = trimmed_input(&ap);
    ws_assert_ok(ws_autopilot_update(&ap, &in, 0.05, &u));
    ws_assert_near(u.elevator_rad, 0.01, 1e-15, 0);
    ws_assert_near(u.aileron_rad, 0.0, 1e-15, 0);
    ws_assert_near(u.rudder_rad, 0.0, 1e-15, 0);
    ws_assert_near(u.stabilizer_rad, -5.6 * DEG, 1e-15, 0);
    ws_assert_near(u.thrust_cmd, 0.0, 1e-9, 0); /* delta_TN = 0 */
}

/* Each term pushes the way the physics needs (bundled PA: Cm_de < 0,
 * Cl_da > 0, Cn_dr < 0). */
static void test_senses(void **state)
{
    ws_autopilot ap;
    ws_aircraft ac;
    ws_control_input in;
    ws_controls u;
    (void)state;
    ap_for("PA", &ap, &ac);
    ap.airspeed_ref_mps = 70.0;
    assert_true(ac.aero.Cmde < 0.0 && ac.aero.Clda > 0.0 &&
                ac.aero.Cndr < 0.0);

    /* sinking 1 m/s too fast: nose-up elevator, Cm_de * de > 0 */
    in = trimmed_input(&ap);
    in.sink_rate_mps += 1.0;
    ws_assert_ok(ws_autopilot_update(&ap, &in, 0.05, &u));
    assert_true(ac.aero.Cmde * u.elevator_rad > 0.0);
    ws_assert_near(u.elevator_rad, -0.003 / FT, 1e-12, 0);

    /* pitched 1 deg above theta_N: nose-down */
    in = trimmed_input(&ap);
    in.euler_rad[1] += 1.0 * DEG;
    ws_assert_ok(ws_autopilot_update(&ap, &in, 0.05, &u));
    assert_true(ac.aero.Cmde * u.elevator_rad < 0.0);

    /* drifting right: roll left (Cl < 0) and yaw left (Cn < 0) */
    in = trimmed_input(&ap);
    in.side_speed_mps = 1.0;
    ws_assert_ok(ws_autopilot_update(&ap, &in, 0.05, &u));
    assert_true(ac.aero.Clda * u.aileron_rad < 0.0);
    assert_true(ac.aero.Cndr * u.rudder_rad < 0.0);

    /* banked right: roll back left */
    in = trimmed_input(&ap);
    in.euler_rad[0] = 5.0 * DEG;
    ws_assert_ok(ws_autopilot_update(&ap, &in, 0.05, &u));
    assert_true(ac.aero.Clda * u.aileron_rad < 0.0);
    ws_assert_near(fabs(u.aileron_rad), 0.06 * 5.0 * DEG, 1e-12, 0);

    /* heading right of psi_N (across +-pi): yaw back left */
    in = trimmed_input(&ap);
    ap.psi_ref_rad = 3.1;
    in.euler_rad[2] = -3.1; /* 0.083 rad to the right of 3.1 */
    ws_assert_ok(ws_autopilot_update(&ap, &in, 0.05, &u));
    assert_true(ac.aero.Cndr * u.rudder_rad < 0.0);
    ws_assert_near(fabs(u.rudder_rad), 0.1 * (2.0 * 3.14159265358979 - 6.2),
                   1e-9, 0);

    /* slow by 1 m/s: thrust rate up by |kT| (N/s) */
    in = trimmed_input(&ap);
    in.airspeed_mps -= 1.0;
    ws_assert_ok(ws_autopilot_update(&ap, &in, 0.05, &u));
    ws_assert_near(u.thrust_cmd, 68.5 * LBF / FT, 1e-6, 0);
    /* the lead term t_c * Xddot of Eq. 4.9 */
    in = trimmed_input(&ap);
    in.airspeed_dot_mps2 = 0.5;
    ws_assert_ok(ws_autopilot_update(&ap, &in, 0.05, &u));
    ws_assert_near(u.thrust_cmd, -68.5 * LBF / FT * ac.engine_tau_s * 0.5,
                   1e-6, 0);
}

/* A surface convention opposite to Table 4.2's flips the command. */
static void test_sense_flip(void **state)
{
    ws_autopilot a, b;
    ws_aircraft ac, ac2;
    ws_control_input in;
    ws_controls ua, ub;
    (void)state;
    ap_for("PA", &a, &ac);
    ac2 = ac;
    ac2.aero.Cmde = -ac.aero.Cmde;
    ac2.aero.Clda = -ac.aero.Clda;
    ac2.aero.Cndr = -ac.aero.Cndr;
    ws_assert_ok(ws_autopilot_init(&b, &ac2, NULL, NULL));
    in = trimmed_input(&a);
    in.sink_rate_mps += 0.7;
    in.side_speed_mps = 0.4;
    in.euler_rad[0] = 0.02;
    ws_assert_ok(ws_autopilot_update(&a, &in, 0.05, &ua));
    ws_assert_ok(ws_autopilot_update(&b, &in, 0.05, &ub));
    ws_assert_near(ub.elevator_rad, -ua.elevator_rad, 1e-15, 0);
    ws_assert_near(ub.aileron_rad, -ua.aileron_rad, 1e-15, 0);
    ws_assert_near(ub.rudder_rad, -ua.rudder_rad, 1e-15, 0);
}

static void test_surface_limits(void **state)
{
    ws_autopilot ap;
    ws_aircraft ac;
    ws_control_input in;
    ws_controls u;
    (void)state;
    ap_for("PA", &ap, &ac);
    in = trimmed_input(&ap);
    in.sink_rate_mps = 200.0;
    in.side_speed_mps = 500.0;
    ws_assert_ok(ws_autopilot_update(&ap, &in, 0.05, &u));
    ws_assert_near(u.elevator_rad, ap.elevator_min_rad, 0, 0);
    ws_assert_near(fabs(u.rudder_rad), ap.rudder_max_rad, 0, 0);
    in.sink_rate_mps = -200.0;
    in.side_speed_mps = -5000.0;
    ws_assert_ok(ws_autopilot_update(&ap, &in, 0.05, &u));
    ws_assert_near(u.elevator_rad, ap.elevator_max_rad, 0, 0);
    ws_assert_near(fabs(u.aileron_rad), ap.aileron_max_rad, 0, 0);
}

/* Integrate the engine of Eq. 4.10-4.11 with the full-thrust command: it
 * must approach thrust_max from below without overshoot (double root of
 * tc^2 s^2 + 2 tc s + 1), and the law must never push past the limit. */
static void test_full_thrust_no_overshoot(void **state)
{
    ws_autopilot ap;
    ws_aircraft ac;
    ws_control_input in;
    ws_controls u;
    double F = 60000.0, Fd = 0.0, dt = 0.01, tc, Fmax, peak = 0.0;
    int k;
    (void)state;
    ap_for("PA", &ap, &ac);
    assert_int_equal(ac.engine_mode, WS_ENGINE_RATE);
    tc = ac.engine_tau_s;
    Fmax = ac.thrust_max_N;
    ap.thrust_mode = WS_THRUST_FULL;
    in = trimmed_input(&ap);
    for (k = 0; k < (int)(12.0 * tc / dt); k++) {
        in.thrust_N = F;
        in.thrust_rate_Nps = Fd;
        ws_assert_ok(ws_autopilot_update(&ap, &in, dt, &u));
        /* exact step of Fdot' = (cmd - Fdot)/tc with cmd held, then F */
        {
            double e = exp(-dt / tc), Fd1 = u.thrust_cmd + (Fd - u.thrust_cmd) * e;
            F += u.thrust_cmd * dt + (Fd - u.thrust_cmd) * tc * (1.0 - e);
            Fd = Fd1;
        }
        if (F > peak)
            peak = F;
    }
    assert_true(peak <= Fmax * (1.0 + 1e-3));
    ws_assert_near(F, Fmax, 0.0, 0.01); /* within 1 % after 12 tc */
    /* and the speed law, asked for far more, is held back the same way */
    ap.thrust_mode = WS_THRUST_LAW;
    in.airspeed_mps = 0.0;
    in.thrust_N = Fmax;
    in.thrust_rate_Nps = 0.0;
    ws_assert_ok(ws_autopilot_update(&ap, &in, dt, &u));
    ws_assert_near(u.thrust_cmd, 0.0, 1e-9, 0);
}

/* Level-mode engines get the integral of the rate law. */
static void test_level_engine(void **state)
{
    ws_autopilot ap;
    ws_aircraft ac;
    ws_control_input in;
    ws_controls u;
    (void)state;
    ws_aircraft_generic(&ac);
    assert_int_equal(ac.engine_mode, WS_ENGINE_LEVEL);
    ws_assert_ok(ws_autopilot_init(&ap, &ac, NULL, NULL));
    ap.airspeed_ref_mps = 70.0;
    in = trimmed_input(&ap);
    in.thrust_N = 50000.0;
    in.airspeed_mps = 69.0; /* 1 m/s slow */
    ws_assert_ok(ws_autopilot_update(&ap, &in, 0.1, &u));
    ws_assert_near(u.thrust_cmd, 50000.0 + 0.1 * 68.5 * LBF / FT, 1e-6, 0);
    ap.thrust_mode = WS_THRUST_FULL;
    ws_assert_ok(ws_autopilot_update(&ap, &in, 0.1, &u));
    ws_assert_near(u.thrust_cmd, ac.thrust_max_N, 0, 0);
}

/* The go-around pitch reference ramps from theta_N at the set rate. */
static void test_pitch_ramp(void **state)
{
    ws_autopilot ap;
    ws_aircraft ac;
    ws_control_input in;
    ws_controls u;
    int k;
    (void)state;
    ap_for("PA", &ap, &ac);
    ap.theta_ref_rad = 4.0 * DEG;
    in = trimmed_input(&ap);
    ap.pitch_mode = WS_PITCH_GO_AROUND;
    ap.theta_cmd_rad = 15.0 * DEG;
    ap.theta_cmd_rate_radps = 3.0 * DEG;
    for (k = 0; k < 20; k++) /* 2 s */
        ws_assert_ok(ws_autopilot_update(&ap, &in, 0.1, &u));
    ws_assert_near(ap.theta_target_rad, 10.0 * DEG, 1e-12, 0);
    for (k = 0; k < 40; k++)
        ws_assert_ok(ws_autopilot_update(&ap, &in, 0.1, &u));
    ws_assert_near(ap.theta_target_rad, 15.0 * DEG, 1e-12, 0);
    /* theta 11 deg below the target: nose-up, and sinking adds to it */
    {
        double de0 = u.elevator_rad;
        in.sink_rate_mps += 2.0;
        ws_assert_ok(ws_autopilot_update(&ap, &in, 0.1, &u));
        assert_true(ac.aero.Cmde * de0 > 0.0);
        assert_true(u.elevator_rad < de0);
    }
}

static void test_autopilot_errors(void **state)
{
    ws_autopilot ap;
    ws_aircraft ac;
    ws_control_input in;
    ws_controls u;
    ws_control_gains g;
    ws_error err;
    (void)state;
    ap_for("PA", &ap, &ac);
    in = trimmed_input(&ap);
    assert_int_equal(ws_autopilot_update(&ap, &in, 0.0, &u), WS_E_RANGE);
    assert_int_equal(ws_autopilot_update(NULL, &in, 0.1, &u), WS_E_NULL);
    in.airspeed_mps = NAN;
    assert_int_equal(ws_autopilot_update(&ap, &in, 0.1, &u), WS_E_NONFINITE);
    in = trimmed_input(&ap);
    ap.pitch_mode = 9;
    assert_int_equal(ws_autopilot_update(&ap, &in, 0.1, &u), WS_E_OPTION);
    in.struct_size = 3;
    assert_int_equal(ws_autopilot_update(&ap, &in, 0.1, &u), WS_E_VERSION);
    strcpy(ac.name, "B747");
    assert_int_equal(ws_autopilot_init(&ap, &ac, NULL, &err), WS_E_OPTION);
    assert_non_null(strstr(err.message, "B747"));
    ws_control_gains_init(&g);
    g.struct_size = 1;
    assert_int_equal(ws_autopilot_init(&ap, &ac, &g, &err), WS_E_VERSION);
    ws_control_gains_init(&g);
    ac.engine_tau_s = 0.0;
    assert_int_equal(ws_autopilot_init(&ap, &ac, &g, &err), WS_E_RANGE);
}

/* Every one of the 7 gains and the 11 input values is checked, each named
 * field on its own (the checks copy the fields instead of walking a
 * pointer across the struct, so each must be listed). */
static void test_each_field_checked(void **state)
{
    ws_autopilot ap, keep;
    ws_aircraft ac;
    ws_control_input in;
    ws_controls u;
    ws_control_gains g;
    ws_error err;
    size_t i;
    (void)state;
    ap_for("PA", &ap, &ac);
    for (i = 0; i < 7; i++) {
        double *k[7];
        ws_control_gains_init(&g);
        k[0] = &g.kE_zdot;
        k[1] = &g.kE_theta;
        k[2] = &g.kR_ydot;
        k[3] = &g.kR_psi;
        k[4] = &g.kA_ydot;
        k[5] = &g.kA_phi;
        k[6] = &g.kT_xdot;
        *k[i] = NAN;
        assert_int_equal(ws_autopilot_init(&ap, &ac, &g, &err),
                         WS_E_NONFINITE);
        *k[i] = INFINITY;
        assert_int_equal(ws_autopilot_init(&ap, &ac, &g, &err),
                         WS_E_NONFINITE);
    }
    ap_for("PA", &ap, &ac);
    for (i = 0; i < 11; i++) {
        double *v[11];
        in = trimmed_input(&ap);
        v[0] = &in.sink_rate_mps;
        v[1] = &in.sink_rate_ref_mps;
        v[2] = &in.side_speed_mps;
        v[3] = &in.side_speed_ref_mps;
        v[4] = &in.euler_rad[0];
        v[5] = &in.euler_rad[1];
        v[6] = &in.euler_rad[2];
        v[7] = &in.airspeed_mps;
        v[8] = &in.airspeed_dot_mps2;
        v[9] = &in.thrust_N;
        v[10] = &in.thrust_rate_Nps;
        *v[i] = NAN;
        keep = ap;
        assert_int_equal(ws_autopilot_update(&ap, &in, 0.1, &u),
                         WS_E_NONFINITE);
        assert_memory_equal(&ap, &keep, sizeof ap);
    }
    in = trimmed_input(&ap);
    ws_assert_ok(ws_autopilot_update(&ap, &in, 0.1, &u));
}

/* Every number of the (host-editable) autopilot struct is checked by
 * ws_autopilot_update: a NaN in any of its 30 doubles is WS_E_NONFINITE,
 * crossed or negative limits, a non-positive engine lag, a negative pitch
 * rate or a sense other than +-1 are WS_E_RANGE, an unknown engine mode is
 * WS_E_OPTION; the autopilot and the output are unchanged.  Before, a NaN
 * gain gave WS_OK with NaN controls and crossed elevator limits were used. */
static void test_autopilot_fields_checked(void **state)
{
    ws_autopilot ap, base, keep;
    ws_aircraft ac;
    ws_control_input in;
    ws_controls u, ukeep;
    size_t i;
    (void)state;
    ap_for("PA", &base, &ac);
    in = trimmed_input(&base);
    for (i = 0; i < 30; i++) {
        double *f[30];
        ap = base;
        f[0] = &ap.gains.kE_zdot;  f[1] = &ap.gains.kE_theta;
        f[2] = &ap.gains.kR_ydot;  f[3] = &ap.gains.kR_psi;
        f[4] = &ap.gains.kA_ydot;  f[5] = &ap.gains.kA_phi;
        f[6] = &ap.gains.kT_xdot;  f[7] = &ap.trim.elevator_rad;
        f[8] = &ap.trim.aileron_rad;  f[9] = &ap.trim.rudder_rad;
        f[10] = &ap.trim.stabilizer_rad;  f[11] = &ap.trim.thrust_cmd;
        f[12] = &ap.theta_ref_rad;  f[13] = &ap.phi_ref_rad;
        f[14] = &ap.psi_ref_rad;  f[15] = &ap.airspeed_ref_mps;
        f[16] = &ap.theta_cmd_rad;  f[17] = &ap.theta_cmd_rate_radps;
        f[18] = &ap.elevator_min_rad;  f[19] = &ap.elevator_max_rad;
        f[20] = &ap.aileron_max_rad;  f[21] = &ap.rudder_max_rad;
        f[22] = &ap.thrust_min_N;  f[23] = &ap.thrust_max_N;
        f[24] = &ap.engine_tau_s;  f[25] = &ap.sense_elevator;
        f[26] = &ap.sense_aileron;  f[27] = &ap.sense_rudder;
        f[28] = &ap.theta_target_rad;  f[29] = &ap.thrust_level_cmd_N;
        *f[i] = NAN;
        keep = ap;
        memset(&u, 0x5A, sizeof u);
        ukeep = u;
        if (ws_autopilot_update(&ap, &in, 0.1, &u) != WS_E_NONFINITE)
            fail_msg("field %zu: NaN not refused", i);
        assert_memory_equal(&ap, &keep, sizeof ap);
        assert_memory_equal(&u, &ukeep, sizeof u);
    }
    {
        /* each ordering or sign rule on its own */
        int k;
        for (k = 0; k < 10; k++) {
            ap = base;
            switch (k) {
            case 0: ap.elevator_min_rad = ap.elevator_max_rad + 0.01; break;
            case 1: ap.aileron_max_rad = -0.1; break;
            case 2: ap.rudder_max_rad = -0.1; break;
            case 3: ap.thrust_min_N = ap.thrust_max_N + 1.0; break;
            case 4: ap.engine_tau_s = 0.0; break;
            case 5: ap.theta_cmd_rate_radps = -0.05; break;
            case 6: ap.sense_elevator = 0.5; break;
            case 7: ap.sense_aileron = 0.0; break;
            case 8: ap.thrust_min_N = -1e6; break;
            default: ap.sense_rudder = 2.0; break;
            }
            keep = ap;
            if (ws_autopilot_update(&ap, &in, 0.1, &u) != WS_E_RANGE)
                fail_msg("rule %d not enforced", k);
            assert_memory_equal(&ap, &keep, sizeof ap);
        }
    }
    ap = base;
    ap.engine_mode = 7;
    assert_int_equal(ws_autopilot_update(&ap, &in, 0.1, &u), WS_E_OPTION);
    /* equal elevator limits (a locked surface) are allowed */
    ap = base;
    ap.elevator_min_rad = ap.elevator_max_rad = 0.0;
    ws_assert_ok(ws_autopilot_update(&ap, &in, 0.1, &u));
    ws_assert_near(u.elevator_rad, 0.0, 0, 0);
}

/* Finite but extreme numbers can overflow inside the laws: the outputs are
 * checked too, and then the autopilot and *out stay as they were (gains
 * of 1e308 against opposite sink and pitch errors gave NaN elevator, a lag
 * of 1e-320 s with full thrust an infinite command, both with WS_OK). */
static void test_autopilot_outputs_checked(void **state)
{
    ws_autopilot base, ap, keep;
    ws_aircraft ac;
    ws_control_input in;
    ws_controls u, ukeep;
    int k, nonfinite = 0;
    (void)state;
    ap_for("PA", &base, &ac);
    for (k = 0; k < 2; k++) {
        ap = base;
        ap.gains.kE_zdot = ap.gains.kE_theta = 1e308;
        in = trimmed_input(&ap);
        in.sink_rate_mps += 10.0;
        in.euler_rad[1] += k ? 10.0 : -10.0;  /* rad: both terms overflow */
        keep = ap;
        memset(&u, 0x5A, sizeof u);
        ukeep = u;
        if (ws_autopilot_update(&ap, &in, 0.1, &u) == WS_OK) {
            assert_true(isfinite(u.elevator_rad));
        } else {
            nonfinite++;
            assert_memory_equal(&ap, &keep, sizeof ap);
            assert_memory_equal(&u, &ukeep, sizeof u);
        }
    }
    assert_int_equal(nonfinite, 1);  /* the combination where inf - inf */
    ap = base;
    ap.thrust_mode = WS_THRUST_FULL;
    ap.engine_tau_s = 1e-320;
    in = trimmed_input(&ap);
    keep = ap;
    assert_int_equal(ws_autopilot_update(&ap, &in, 0.1, &u), WS_E_NONFINITE);
    assert_memory_equal(&ap, &keep, sizeof ap);
}

/* On the beam the reference sink is the glide slope's; off it, the rate
 * that reaches the touchdown point. */
static void test_reference_rates(void **state)
{
    double zr, yr, d = 3000.0, vg = 65.0, g = 3.0 * DEG;
    (void)state;
    ws_reference_rates(d * tan(g), 0.0, d, vg, 150.0, &zr, &yr);
    ws_assert_near(zr, vg * tan(g), 1e-12, 0);
    ws_assert_near(yr, 0.0, 0, 0);
    /* 40 m right of the centreline: come back left, arriving at TD */
    ws_reference_rates(100.0, 40.0, d, vg, 150.0, &zr, &yr);
    ws_assert_near(yr * (d / vg), -40.0, 1e-9, 0);
    ws_assert_near(zr * (d / vg), 100.0, 1e-9, 0);
    /* bounded at and past the point */
    ws_reference_rates(10.0, 5.0, -20.0, vg, 150.0, &zr, &yr);
    ws_assert_near(zr, 10.0 * vg / 150.0, 1e-12, 0);
    ws_assert_near(yr, -5.0 * vg / 150.0, 1e-12, 0);
}

static void test_cone(void **state)
{
    const double g = 3.0 * DEG, c = 0.7 * DEG, hmin = 100.0 * FT;
    double d = 2000.0, hb = d * tan(g);
    (void)state;
    assert_int_equal(ws_outside_cone(hb, 0.0, d, g, c, hmin), 0);
    /* 0.69 deg above / below: inside; 0.71 deg: outside */
    assert_int_equal(ws_outside_cone(d * tan(g + 0.69 * DEG), 0, d, g, c,
                                     hmin), 0);
    assert_int_equal(ws_outside_cone(d * tan(g + 0.71 * DEG), 0, d, g, c,
                                     hmin), 1);
    assert_int_equal(ws_outside_cone(d * tan(g - 0.71 * DEG), 0, d, g, c,
                                     hmin), 1);
    /* localizer */
    assert_int_equal(ws_outside_cone(hb, d * tan(0.69 * DEG), d, g, c, hmin),
                     0);
    assert_int_equal(ws_outside_cone(hb, -d * tan(0.71 * DEG), d, g, c,
                                     hmin), 1);
    /* below 100 ft the criterion is not applied */
    assert_int_equal(ws_outside_cone(25.0, 200.0, 500.0, g, c, hmin), 0);
    /* airborne above 100 ft past the touchdown point */
    assert_int_equal(ws_outside_cone(60.0, 0.0, -10.0, g, c, hmin), 1);
}

static void test_severity(void **state)
{
    (void)state;
    assert_int_equal(ws_severity_classify(0, WS_OUTCOME_NONE,
                                          WS_OUTCOME_NONE),
                     WS_SEVERITY_LIGHT);
    assert_int_equal(ws_severity_classify(1, WS_OUTCOME_GO_AROUND,
                                          WS_OUTCOME_NONE),
                     WS_SEVERITY_MODERATE);
    assert_int_equal(ws_severity_classify(1, WS_OUTCOME_TIME_LIMIT,
                                          WS_OUTCOME_NONE),
                     WS_SEVERITY_MODERATE);
    assert_int_equal(ws_severity_classify(1, WS_OUTCOME_GROUND_CONTACT,
                                          WS_OUTCOME_GO_AROUND),
                     WS_SEVERITY_MODERATE_20);
    assert_int_equal(ws_severity_classify(1, WS_OUTCOME_GROUND_CONTACT,
                                          WS_OUTCOME_GROUND_CONTACT),
                     WS_SEVERITY_SEVERE);
    /* landing instead of going around is not a go-around */
    assert_int_equal(ws_severity_classify(1, WS_OUTCOME_TOUCHDOWN,
                                          WS_OUTCOME_GROUND_CONTACT),
                     WS_SEVERITY_SEVERE);
    /* a go-around that failed numerically decides nothing */
    assert_int_equal(ws_severity_classify(1, WS_OUTCOME_TOUCHDOWN,
                                          WS_OUTCOME_FAILED),
                     WS_SEVERITY_NONE);
    assert_int_equal(ws_severity_classify(1, WS_OUTCOME_FAILED,
                                          WS_OUTCOME_GO_AROUND),
                     WS_SEVERITY_NONE);
    assert_int_equal(ws_severity_classify(1, WS_OUTCOME_FAILED,
                                          WS_OUTCOME_FAILED),
                     WS_SEVERITY_NONE);
    assert_int_equal(ws_severity_classify(1, WS_OUTCOME_NONE,
                                          WS_OUTCOME_NONE),
                     WS_SEVERITY_NONE);
    assert_string_equal(ws_severity_name(WS_SEVERITY_SEVERE), "severe");
    assert_string_equal(ws_outcome_name(WS_OUTCOME_TOUCHDOWN), "touchdown");
    assert_string_equal(ws_outcome_name(99), "unknown");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table42_conversion),
        cmocka_unit_test(test_table42_errors),
        cmocka_unit_test(test_trim_is_fixed_point),
        cmocka_unit_test(test_senses),
        cmocka_unit_test(test_sense_flip),
        cmocka_unit_test(test_surface_limits),
        cmocka_unit_test(test_full_thrust_no_overshoot),
        cmocka_unit_test(test_level_engine),
        cmocka_unit_test(test_pitch_ramp),
        cmocka_unit_test(test_autopilot_errors),
        cmocka_unit_test(test_each_field_checked),
        cmocka_unit_test(test_autopilot_fields_checked),
        cmocka_unit_test(test_autopilot_outputs_checked),
        cmocka_unit_test(test_reference_rates),
        cmocka_unit_test(test_cone),
        cmocka_unit_test(test_severity),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
