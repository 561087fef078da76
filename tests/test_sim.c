/* test_sim.c -- the stepping API (src/ws_sim.c, src/ws_cvode.c): RK4
 * order, transactional errors, CVODE agreement, events. */
#define _POSIX_C_SOURCE 200809L   /* dup, dup2, fileno */

#include "test_util.h"

#include <unistd.h>

#define DEG (3.14159265358979323846 / 180.0)

static int wavy(void *ud, double t, const double X[3], ws_wind_sample *o)
{
    const double k = 2.0 * 3.14159265358979323846 / 2500.0;
    int *fail_after = (int *)ud;
    memset(o, 0, sizeof *o);
    if (fail_after && t > *fail_after)
        return 1;
    o->wind_ned_mps[0] = 8.0 * sin(k * X[0] + 0.03 * t) + 0.01 * X[2];
    o->wind_ned_mps[1] = 0.004 * X[0];
    o->wind_ned_mps[2] = 4.0 * cos(k * X[1]);
    o->grad_ned_ps[0] = 8.0 * k * cos(k * X[0] + 0.03 * t);
    o->grad_ned_ps[2] = 0.01;
    o->grad_ned_ps[3] = 0.004;
    o->grad_ned_ps[7] = -4.0 * k * sin(k * X[1]);
    o->dwdt_ned_mps2[0] = 0.24 * cos(k * X[0] + 0.03 * t);
    return 0;
}

static void start(ws_state *x, ws_controls *u)
{
    memset(x, 0, sizeof *x);
    memset(u, 0, sizeof *u);
    x->vel_air_body_mps[0] = 69.0;
    x->vel_air_body_mps[2] = 8.0;
    x->euler_rad[1] = 2.0 * DEG;
    x->euler_rad[2] = 0.3;
    x->omega_body_radps[1] = 0.01;
    x->pos_ned_m[2] = -600.0;
    x->thrust_N = 50000.0;
    u->elevator_rad = -2.0 * DEG;
    u->aileron_rad = 1.0 * DEG;
    u->thrust_cmd = 50000.0;
}

static ws_sim *make(ws_sim_config *cfg, const ws_wind *w)
{
    ws_aircraft ac;
    ws_sim *s = NULL;
    ws_error err;
    ws_aircraft_generic(&ac);
    if (ws_sim_create(cfg, &ac, w, &s, &err) != WS_OK)
        fail_msg("ws_sim_create: %s", err.message);
    return s;
}

static void fly(ws_sim *s, double T, double dt, ws_state *out)
{
    ws_state x;
    ws_controls u;
    int n, N = (int)(T / dt + 0.5);
    start(&x, &u);
    ws_assert_ok(ws_sim_set_state(s, &x));
    for (n = 0; n < N; n++)
        ws_assert_ok(ws_step(s, dt, &u));
    ws_assert_ok(ws_sim_get_state(s, out));
}

static double state_dist(const ws_state *a, const ws_state *b)
{
    double s = 0;
    int i;
    for (i = 0; i < 3; i++) {
        s += pow(a->pos_ned_m[i] - b->pos_ned_m[i], 2);
        s += pow(100 * (a->vel_air_body_mps[i] - b->vel_air_body_mps[i]), 2);
    }
    return sqrt(s);
}

static void rk4_fourth_order(void **st)
{
    ws_sim_config cfg;
    ws_wind *w;
    ws_sim *s;
    ws_state ref, x1, x2, x3;
    double e1, e2, e3;
    (void)st;
    ws_assert_ok(ws_wind_create_callback(wavy, NULL, &w, NULL));
    ws_sim_config_init(&cfg);
    cfg.max_substep_s = 10.0;   /* one RK4 step per ws_step */
    s = make(&cfg, w);
    fly(s, 20.0, 0.0025, &ref);
    fly(s, 20.0, 0.1, &x1);
    fly(s, 20.0, 0.05, &x2);
    fly(s, 20.0, 0.025, &x3);
    e1 = state_dist(&x1, &ref);
    e2 = state_dist(&x2, &ref);
    e3 = state_dist(&x3, &ref);
    print_message("RK4 errors %.3e %.3e %.3e ratios %.2f %.2f\n", e1, e2, e3,
                  e1 / e2, e2 / e3);
    assert_true(e1 / e2 > 12.0 && e1 / e2 < 20.0);
    assert_true(e2 / e3 > 13.0 && e2 / e3 < 19.0);
    /* substeps inside one frame give the same answer as many frames */
    cfg.max_substep_s = 0.025;
    ws_sim_free(s);
    s = make(&cfg, w);
    fly(s, 20.0, 0.1, &x1);
    ws_assert_near(state_dist(&x1, &x3), 0.0, 1e-9, 0);
    ws_sim_free(s);
    ws_wind_free(w);
}

static void bad_inputs_leave_state(void **st)
{
    ws_sim_config cfg;
    ws_sim *s;
    ws_state x, before, after, bad;
    ws_controls u, ub;
    ws_aircraft ac;
    ws_error err;
    ws_wind *w;
    int fail_after = 1;
    (void)st;
    ws_sim_config_init(&cfg);
    s = make(&cfg, NULL);
    start(&x, &u);
    ws_assert_ok(ws_sim_set_state(s, &x));
    ws_assert_ok(ws_step(s, 0.05, &u));
    ws_assert_ok(ws_sim_get_state(s, &before));
#define UNCHANGED()                                                         \
    do {                                                                    \
        ws_assert_ok(ws_sim_get_state(s, &after));                          \
        assert_memory_equal(&before, &after, sizeof before);                \
        assert_true(ws_sim_errmsg(s)[0] != '\0');                           \
    } while (0)
    bad = before;
    bad.vel_air_body_mps[1] = NAN;
    assert_int_equal(ws_sim_set_state(s, &bad), WS_E_NONFINITE);
    UNCHANGED();
    bad = before;
    bad.pos_ned_m[0] = INFINITY;
    assert_int_equal(ws_sim_set_state(s, &bad), WS_E_NONFINITE);
    UNCHANGED();
    bad = before;
    bad.euler_rad[1] = 0.5 * 3.14159265358979323846;
    assert_int_equal(ws_sim_set_state(s, &bad), WS_E_RANGE);
    UNCHANGED();
    bad = before;
    memset(bad.vel_air_body_mps, 0, sizeof bad.vel_air_body_mps);
    assert_int_equal(ws_sim_set_state(s, &bad), WS_E_RANGE);
    UNCHANGED();
    assert_int_equal(ws_step(s, 0.0, &u), WS_E_RANGE);
    UNCHANGED();
    assert_int_equal(ws_step(s, -0.01, &u), WS_E_RANGE);
    UNCHANGED();
    assert_int_equal(ws_step(s, NAN, &u), WS_E_RANGE);
    UNCHANGED();
    ub = u;
    ub.elevator_rad = NAN;
    assert_int_equal(ws_step(s, 0.05, &ub), WS_E_NONFINITE);
    UNCHANGED();
    assert_int_equal(ws_step(s, 0.05, NULL), WS_E_NULL);
    UNCHANGED();
    assert_int_equal(ws_sim_set_state(s, NULL), WS_E_NULL);
    UNCHANGED();
    assert_int_equal(ws_step(NULL, 0.05, &u), WS_E_NULL);
    assert_int_equal(ws_derivatives(s, &bad, &u, &after, NULL), WS_E_RANGE);
    /* a wind callback that fails in the middle of a frame (t > 1 s) */
    ws_assert_ok(ws_wind_create_callback(wavy, &fail_after, &w, NULL));
    ws_assert_ok(ws_sim_set_wind(s, w));
    before.time_s = 0.98;
    ws_assert_ok(ws_sim_set_state(s, &before));
    assert_int_equal(ws_step(s, 0.05, &u), WS_E_CALLBACK);
    UNCHANGED();
    assert_non_null(strstr(ws_sim_errmsg(s), "wind"));
    ws_sim_free(s);
    ws_wind_free(w);

    /* constructor errors */
    ws_aircraft_generic(&ac);
    ws_sim_config_init(&cfg);
    cfg.integrator = 7;
    assert_int_equal(ws_sim_create(&cfg, &ac, NULL, &s, &err), WS_E_OPTION);
    assert_null(s);
    assert_non_null(strstr(err.message, "integrator"));
    ws_sim_config_init(&cfg);
    cfg.struct_size = 8;
    assert_int_equal(ws_sim_create(&cfg, &ac, NULL, &s, &err), WS_E_VERSION);
    ws_sim_config_init(&cfg);
    cfg.deriv_mode = 3;
    assert_int_equal(ws_sim_create(&cfg, &ac, NULL, &s, &err), WS_E_OPTION);
    ws_sim_config_init(&cfg);
    cfg.max_substep_s = 0.0;
    assert_int_equal(ws_sim_create(&cfg, &ac, NULL, &s, &err), WS_E_RANGE);
    ws_sim_config_init(&cfg);
    cfg.gradient_scale = NAN;
    assert_int_equal(ws_sim_create(&cfg, &ac, NULL, &s, &err), WS_E_NONFINITE);
    ws_sim_config_init(&cfg);
    ac.mass_kg = -1.0;
    assert_int_equal(ws_sim_create(&cfg, &ac, NULL, &s, &err), WS_E_RANGE);
    assert_non_null(strstr(err.message, "mass_kg"));
    ws_aircraft_generic(&ac);
    ac.engine_mode = 9;
    assert_int_equal(ws_sim_create(&cfg, &ac, NULL, &s, &err), WS_E_OPTION);
    ws_aircraft_generic(&ac);
    ac.aero.Cmq = NAN;
    assert_int_equal(ws_aircraft_check(&ac, &err), WS_E_NONFINITE);
    assert_int_equal(ws_sim_create(NULL, &ac, NULL, &s, &err), WS_E_NULL);
    assert_int_equal(ws_sim_create(&cfg, &ac, NULL, NULL, &err), WS_E_NULL);
    ws_sim_free(NULL);
}

static int failing_force(void *ud, const ws_force_in *in, ws_force_out *out)
{
    (void)ud; (void)in; (void)out;
    return 1;
}

static int nan_force(void *ud, const ws_force_in *in, ws_force_out *out)
{
    (void)ud; (void)in;
    memset(out, 0, sizeof *out);
    out->dmoment_dbetadot[2] = NAN;   /* even an unused sensitivity */
    return 0;
}

/* a NaN in a force sensitivity makes the alpha-dot/beta-dot system NaN:
 * that is a non-finite force, not a singular system */
static int nan_force_sensitivity(void *ud, const ws_force_in *in,
                                 ws_force_out *out)
{
    (void)ud; (void)in;
    memset(out, 0, sizeof *out);
    out->dforce_dalphadot[2] = NAN;
    return 0;
}

static void force_model_and_ground(void **st)
{
    ws_sim_config cfg;
    ws_sim *s;
    ws_state x, y;
    ws_controls u;
    int n, rc = WS_OK;
    (void)st;
    ws_sim_config_init(&cfg);
    s = make(&cfg, NULL);
    start(&x, &u);
    ws_assert_ok(ws_sim_set_state(s, &x));
    ws_assert_ok(ws_sim_set_force_model(s, failing_force, NULL));
    assert_int_equal(ws_step(s, 0.05, &u), WS_E_CALLBACK);
    ws_assert_ok(ws_sim_get_state(s, &y));
    assert_memory_equal(&x, &y, sizeof x);
    ws_assert_ok(ws_sim_set_force_model(s, nan_force, NULL));
    assert_int_equal(ws_step(s, 0.05, &u), WS_E_NONFINITE);
    ws_assert_ok(ws_sim_get_state(s, &y));
    assert_memory_equal(&x, &y, sizeof x);
    ws_assert_ok(ws_sim_set_force_model(s, nan_force_sensitivity, NULL));
    assert_int_equal(ws_step(s, 0.05, &u), WS_E_NONFINITE);
    assert_non_null(strstr(ws_sim_errmsg(s), "non-finite"));
    ws_assert_ok(ws_sim_get_state(s, &y));
    assert_memory_equal(&x, &y, sizeof x);
    ws_assert_ok(ws_sim_set_force_model(s, NULL, NULL));   /* built-in again */
    /* idle thrust and nose down: it reaches the ground and says so */
    u.thrust_cmd = 0.0;
    u.elevator_rad = 5.0 * DEG;
    x.pos_ned_m[2] = -30.0;
    ws_assert_ok(ws_sim_set_state(s, &x));
    for (n = 0; n < 2000 && rc == WS_OK; n++)
        rc = ws_step(s, 0.05, &u);
    assert_int_equal(rc, WS_EVENT_GROUND);
    ws_assert_ok(ws_sim_get_state(s, &y));
    assert_true(y.pos_ned_m[2] >= 0.0);
    ws_sim_free(s);
}

/* The force model is promised alpha-dot = beta-dot = 0 in its input (the
 * library solves them afterwards from the sensitivities).  Wraps the
 * built-in model and counts the evaluations that broke the promise. */
static int zero_rates_force(void *ud, const ws_force_in *in, ws_force_out *out)
{
    int *bad = ud;
    if (in->air->alpha_dot_radps != 0.0 || in->air->beta_dot_radps != 0.0)
        (*bad)++;
    return ws_force_builtin(NULL, in, out);
}

static void force_model_sees_zero_rates(void **st)
{
    ws_sim_config cfg;
    ws_sim *s;
    ws_state x;
    ws_controls u;
    ws_air_data ad;
    ws_state xd;
    int n, bad = 0;
    (void)st;
    ws_sim_config_init(&cfg);
    s = make(&cfg, NULL);
    start(&x, &u);
    u.elevator_rad = -3.0 * DEG;   /* pitching: alpha-dot is not zero */
    ws_assert_ok(ws_sim_set_state(s, &x));
    ws_assert_ok(ws_sim_set_force_model(s, zero_rates_force, &bad));
    for (n = 0; n < 50; n++)
        ws_assert_ok(ws_step(s, 0.02, &u));
    ws_assert_ok(ws_sim_get_state(s, &x));
    ws_assert_ok(ws_derivatives(s, &x, &u, &xd, &ad));
    assert_true(fabs(ad.alpha_dot_radps) > 1e-4);  /* solved and reported */
    assert_int_equal(bad, 0);
    ws_sim_free(s);
}

static void engine_lag(void **st)
{
    ws_sim_config cfg;
    ws_sim *s;
    ws_aircraft ac;
    ws_state x, y;
    ws_controls u;
    int n;
    (void)st;
    ws_sim_config_init(&cfg);
    ws_aircraft_generic(&ac);
    ac.engine_mode = WS_ENGINE_LEVEL;
    ac.engine_tau_s = 2.0;
    ws_assert_ok(ws_sim_create(&cfg, &ac, NULL, &s, NULL));
    start(&x, &u);
    x.thrust_N = 40000.0;
    u.thrust_cmd = 80000.0;
    ws_assert_ok(ws_sim_set_state(s, &x));
    for (n = 0; n < 40; n++)   /* 2 s = one time constant */
        ws_assert_ok(ws_step(s, 0.05, &u));
    ws_assert_ok(ws_sim_get_state(s, &y));
    ws_assert_near(y.thrust_N, 80000.0 - 40000.0 * exp(-1.0), 1e-3, 0);
    ws_sim_free(s);
    /* Eq. 4.10-4.11: a rate command; thrust rate lags it, thrust integrates */
    ac.engine_mode = WS_ENGINE_RATE;
    ac.engine_tau_s = 1.0;
    ws_assert_ok(ws_sim_create(&cfg, &ac, NULL, &s, NULL));
    x.thrust_N = 40000.0;
    x.thrust_rate_Nps = 0.0;
    u.thrust_cmd = 1000.0;   /* N/s */
    ws_assert_ok(ws_sim_set_state(s, &x));
    for (n = 0; n < 60; n++)   /* 3 s */
        ws_assert_ok(ws_step(s, 0.05, &u));
    ws_assert_ok(ws_sim_get_state(s, &y));
    ws_assert_near(y.thrust_rate_Nps, 1000.0 * (1.0 - exp(-3.0)), 1e-6, 0);
    /* F = 40000 + 1000 (t - tau (1 - e^{-t/tau})) */
    ws_assert_near(y.thrust_N, 40000.0 + 1000.0 * (3.0 - (1.0 - exp(-3.0))), 1e-5, 0);
    ws_sim_free(s);
}

static void cvode_agrees_with_rk4(void **st)
{
    ws_sim_config cfg;
    ws_wind *w;
    ws_sim *a, *b;
    ws_state xa, xb;
    ws_aircraft ac;
    ws_error err;
    (void)st;
    ws_assert_ok(ws_wind_create_callback(wavy, NULL, &w, NULL));
    ws_sim_config_init(&cfg);
    cfg.max_substep_s = 0.01;
    a = make(&cfg, w);
    cfg.integrator = WS_INTEG_CVODE;
    ws_aircraft_generic(&ac);
    if (!ws_has_feature(WS_FEATURE_CVODE)) {
        assert_int_equal(ws_sim_create(&cfg, &ac, w, &b, &err), WS_E_UNSUPPORTED);
        ws_sim_free(a);
        ws_wind_free(w);
        skip();
    }
    cfg.cvode_rtol = 1e-10;
    cfg.cvode_atol = 1e-10;
    b = make(&cfg, w);
    fly(a, 30.0, 0.05, &xa);
    fly(b, 30.0, 0.05, &xb);
    print_message("RK4 vs CVODE after 30 s: %.3e\n", state_dist(&xa, &xb));
    /* doc/theory.md quotes this figure (2e-7 at the time of writing) */
    assert_true(state_dist(&xa, &xb) < 1e-6);
    assert_true(fabs(xa.time_s - xb.time_s) < 1e-12);
    ws_sim_free(a);
    ws_sim_free(b);
    ws_wind_free(w);
}

/* CVODE never prints.  A state at a huge time makes CVODE warn that
 * t + h = t; SUNDIALS 6 gives the warning to the error handler, 7 to its
 * logger, which printed it on stdout before ws_cvode.c turned it off.
 * stdout and stderr go to a temporary file while the sim steps. */
static void cvode_never_prints(void **st)
{
    ws_sim_config cfg;
    ws_sim *s;
    ws_state x;
    ws_controls u;
    ws_status rc[3];
    FILE *f;
    int out, errfd, n;
    long len;
    (void)st;
    if (!ws_has_feature(WS_FEATURE_CVODE))
        skip();
    ws_sim_config_init(&cfg);
    cfg.integrator = WS_INTEG_CVODE;
    cfg.cvode_rtol = 1e-12;
    cfg.cvode_atol = 1e-12;
    s = make(&cfg, NULL);
    start(&x, &u);
    x.time_s = 1e14;
    ws_assert_ok(ws_sim_set_state(s, &x));
    f = tmpfile();
    assert_non_null(f);
    fflush(stdout);
    fflush(stderr);
    out = dup(1);
    errfd = dup(2);
    assert_true(out >= 0 && errfd >= 0);
    assert_true(dup2(fileno(f), 1) >= 0 && dup2(fileno(f), 2) >= 0);
    for (n = 0; n < 3; n++)
        rc[n] = ws_step(s, 0.05, &u);
    fflush(stdout);
    fflush(stderr);
    assert_true(dup2(out, 1) >= 0 && dup2(errfd, 2) >= 0);
    close(out);
    close(errfd);
    for (n = 0; n < 3; n++)
        ws_assert_ok(rc[n]);
    assert_int_equal(fseek(f, 0, SEEK_END), 0);
    len = ftell(f);
    if (len != 0) {
        char buf[300];
        size_t k;
        rewind(f);
        k = fread(buf, 1, sizeof buf - 1, f);
        buf[k] = '\0';
        fclose(f);
        fail_msg("CVODE printed %ld bytes: %s", len, buf);
    }
    fclose(f);
    ws_sim_free(s);
}

/* A wind that fails by POSITION (beyond X_E = 0, like the edge of a grid)
 * fails the step with its code and leaves the state as it was, with RK4
 * and with CVODE (CVODE used to shrink its step to nothing there and
 * return success with a garbage position). */
static int north_edge(void *ud, double t, const double X[3], ws_wind_sample *o)
{
    (void)ud;
    (void)t;
    memset(o, 0, sizeof *o);
    return X[0] > 0.0;
}

static void position_failure_is_an_error(void **st)
{
    ws_sim_config cfg;
    ws_wind *w;
    int integ;
    (void)st;
    ws_assert_ok(ws_wind_create_callback(north_edge, NULL, &w, NULL));
    for (integ = 0; integ < 2; integ++) {
        ws_sim *s;
        ws_state x, before, after;
        ws_controls u;
        ws_status rc = WS_OK;
        int n;
        ws_sim_config_init(&cfg);
        if (integ == 1) {
            if (!ws_has_feature(WS_FEATURE_CVODE))
                break;
            cfg.integrator = WS_INTEG_CVODE;
        }
        s = make(&cfg, w);
        start(&x, &u);
        x.euler_rad[2] = 0.0;          /* fly north, into the edge */
        x.pos_ned_m[0] = -30.0;
        ws_assert_ok(ws_sim_set_state(s, &x));
        for (n = 0; n < 40 && rc == WS_OK; n++) {
            ws_assert_ok(ws_sim_get_state(s, &before));
            rc = ws_step(s, 0.05, &u);
        }
        assert_int_equal(rc, WS_E_CALLBACK);
        ws_assert_ok(ws_sim_get_state(s, &after));
        assert_memory_equal(&before, &after, sizeof before);
        assert_true(after.pos_ned_m[0] < 0.0 && after.pos_ned_m[0] > -5.0);
        /* and it stays an error, with the state held */
        assert_int_equal(ws_step(s, 0.05, &u), WS_E_CALLBACK);
        ws_assert_ok(ws_sim_get_state(s, &after));
        assert_memory_equal(&before, &after, sizeof before);
        ws_sim_free(s);
    }
    ws_wind_free(w);
}

/* Thrust limits: a rate command driving F_T below its minimum must stop
 * at the limit (not leave a state every later step rejects). */
static void thrust_stays_within_limits(void **st)
{
    ws_sim_config cfg;
    ws_aircraft ac;
    ws_sim *s;
    ws_state x, y;
    ws_controls u;
    int n;
    (void)st;
    ws_sim_config_init(&cfg);
    ws_aircraft_generic(&ac);
    ac.engine_mode = WS_ENGINE_RATE;
    ac.thrust_min_N = 0.0;
    ws_assert_ok(ws_sim_create(&cfg, &ac, NULL, &s, NULL));
    start(&x, &u);
    x.thrust_N = 100.0;
    x.thrust_rate_Nps = -5000.0;
    u.thrust_cmd = -5000.0;
    ws_assert_ok(ws_sim_set_state(s, &x));
    for (n = 0; n < 20; n++)
        ws_assert_ok(ws_step(s, 0.05, &u));
    ws_assert_ok(ws_sim_get_state(s, &y));
    ws_assert_near(y.thrust_N, ac.thrust_min_N, 0, 0);
    /* and the upper limit */
    x.thrust_N = ac.thrust_max_N - 100.0;
    x.thrust_rate_Nps = 5000.0;
    u.thrust_cmd = 5000.0;
    ws_assert_ok(ws_sim_set_state(s, &x));
    for (n = 0; n < 20; n++)
        ws_assert_ok(ws_step(s, 0.05, &u));
    ws_assert_ok(ws_sim_get_state(s, &y));
    ws_assert_near(y.thrust_N, ac.thrust_max_N, 0, 0);
    ws_sim_free(s);
}

/* Rate mode at a limit: the rate state does not wind up.  Held at the
 * maximum with delta_T = +5000 N/s, Fdot_T stays 0 (it wound up toward
 * +5000); reversed to -5000 N/s, the thrust leaves the limit at once on
 * the closed form of Eq. 4.10-4.11 from rest, F = Fmax - 5000 (t - t_c
 * (1 - exp(-t/t_c))), where the wound-up rate held it for t_c ln 2.
 * Both integrators; the lower limit mirrors it. */
static void thrust_rate_does_not_wind_up(void **st)
{
    ws_sim_config cfg;
    ws_aircraft ac;
    ws_sim *s;
    ws_state x, y;
    ws_controls u;
    int n, integ, lim;
    (void)st;
    for (integ = 0; integ < 2; integ++)
        for (lim = 0; lim < 2; lim++) {
            double sg = lim ? -1.0 : 1.0, tau, t = 0.5, want, F0;
            ws_sim_config_init(&cfg);
            if (integ) {
                if (!ws_has_feature(WS_FEATURE_CVODE))
                    continue;
                cfg.integrator = WS_INTEG_CVODE;
            }
            ws_aircraft_generic(&ac);
            ac.engine_mode = WS_ENGINE_RATE;
            ac.thrust_min_N = 20000.0;
            tau = ac.engine_tau_s;
            ws_assert_ok(ws_sim_create(&cfg, &ac, NULL, &s, NULL));
            start(&x, &u);
            F0 = lim ? ac.thrust_min_N : ac.thrust_max_N;
            x.thrust_N = F0 - sg * 100.0;
            x.thrust_rate_Nps = sg * 5000.0;
            u.thrust_cmd = sg * 5000.0;
            ws_assert_ok(ws_sim_set_state(s, &x));
            for (n = 0; n < 20; n++)
                ws_assert_ok(ws_step(s, 0.05, &u));
            ws_assert_ok(ws_sim_get_state(s, &y));
            ws_assert_near(y.thrust_N, F0, 0, 0);
            ws_assert_near(y.thrust_rate_Nps, 0.0, 0, 0);
            u.thrust_cmd = -sg * 5000.0;
            for (n = 0; n < 10; n++)
                ws_assert_ok(ws_step(s, 0.05, &u));
            ws_assert_ok(ws_sim_get_state(s, &y));
            want = F0 - sg * 5000.0 * (t - tau * (1.0 - exp(-t / tau)));
            /* RK4 on the smooth law from rest: rounding; CVODE: its
             * tolerance on a 500 N change */
            ws_assert_near(y.thrust_N, want, integ ? 0.5 : 1e-6, 0);
            ws_assert_near(y.thrust_rate_Nps,
                           -sg * 5000.0 * (1.0 - exp(-t / tau)),
                           integ ? 5.0 : 1e-6, 0);
            ws_sim_free(s);
        }
}

/* A dt lost in the clock's resolution (t + dt == t) is WS_E_RANGE with
 * the state unchanged: RK4 used to move the aircraft and keep time_s, so
 * a host's "while (t < T)" never ended; CVODE failed with a solver
 * message.  Just above the resolution the step goes ahead. */
static void dt_below_time_resolution(void **st)
{
    ws_sim_config cfg;
    ws_sim *s;
    ws_state x, y;
    ws_controls u;
    int integ;
    (void)st;
    for (integ = 0; integ < 2; integ++) {
        ws_sim_config_init(&cfg);
        if (integ) {
            if (!ws_has_feature(WS_FEATURE_CVODE))
                continue;
            cfg.integrator = WS_INTEG_CVODE;
        }
        s = make(&cfg, NULL);
        start(&x, &u);
        x.time_s = 1e17;   /* spacing of doubles there: 16 s */
        ws_assert_ok(ws_sim_set_state(s, &x));
        assert_int_equal(ws_step(s, 0.05, &u), WS_E_RANGE);
        ws_assert_ok(ws_sim_get_state(s, &y));
        assert_memory_equal(&x, &y, sizeof x);
        assert_non_null(strstr(ws_sim_errmsg(s), "resolution"));
        if (!integ) {
            ws_assert_ok(ws_step(s, 16.0, &u));
            ws_assert_ok(ws_sim_get_state(s, &y));
            assert_true(y.time_s > x.time_s);
        }
        ws_sim_free(s);
    }
}

/* dt / max_substep beyond the substep cap is an error, not an overflow. */
static void substep_count_bounded(void **st)
{
    ws_sim_config cfg;
    ws_sim *s;
    ws_state x, y;
    ws_controls u;
    (void)st;
    ws_sim_config_init(&cfg);
    cfg.max_substep_s = 1e-12;
    s = make(&cfg, NULL);
    start(&x, &u);
    ws_assert_ok(ws_sim_set_state(s, &x));
    assert_int_equal(ws_step(s, 0.05, &u), WS_E_RANGE);
    ws_assert_ok(ws_sim_get_state(s, &y));
    assert_memory_equal(&x, &y, sizeof x);
    assert_non_null(strstr(ws_sim_errmsg(s), "substeps"));
    ws_sim_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(rk4_fourth_order),
        cmocka_unit_test(bad_inputs_leave_state),
        cmocka_unit_test(force_model_and_ground),
        cmocka_unit_test(force_model_sees_zero_rates),
        cmocka_unit_test(engine_lag),
        cmocka_unit_test(cvode_agrees_with_rk4),
        cmocka_unit_test(cvode_never_prints),
        cmocka_unit_test(position_failure_is_an_error),
        cmocka_unit_test(thrust_stays_within_limits),
        cmocka_unit_test(substep_count_bounded),
        cmocka_unit_test(thrust_rate_does_not_wind_up),
        cmocka_unit_test(dt_below_time_resolution),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
