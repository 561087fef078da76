/*
 * test_scenario.c -- the approach scenario (ws_scenario.c): still air meets
 * the CAT II window, a constant headwind changes the ground speed and not
 * the air-relative approach, step gusts (Fig. 4.10-4.11) settle, a
 * stronger analytic microburst never deviates less, the go-around logic
 * and severity classes, diagnostics, output and error paths.
 */
/* setrlimit / SIGXFSZ for the failed-write test (POSIX, tests only) */
#define _POSIX_C_SOURCE 200809L

#include "test_util.h"

/* where the tests may write files: the build directory (make passes it) */
#ifndef WS_TEST_OUTDIR
#define WS_TEST_OUTDIR "build"
#endif

#include <locale.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/resource.h>

#include "ws_scenario_int.h"

#define FT 0.3048
#define KT (1852.0 / 3600.0)
#define DEG (3.14159265358979323846 / 180.0)

static ws_aircraft pa(void)
{
    ws_aircraft ac;
    ws_error err;
    ws_assert_ok(ws_aircraft_builtin("PA", &ac, &err));
    return ac;
}

/* A path through the F_E origin heading east (theta = 0). */
static void spec_east(ws_scenario_spec *s, double z0_m)
{
    ws_scenario_spec_init(s, WS_PHASE_APPROACH);
    /* 10 Hz frames and 0.05 s RK4 substeps keep valgrind runs short; the
     * transport's fastest mode (roll, 1 s) is well resolved */
    s->dt_s = 0.1;
    s->sim.max_substep_s = 0.05;
    s->path.x0_m = 0.0;
    s->path.y0_m = 0.0;
    s->path.heading_rad = 0.0;
    s->path.z0_m = z0_m;
}

static ws_scenario_results fly(const ws_scenario_spec *s,
                               const ws_wind *w, ws_scenario **keep)
{
    ws_aircraft ac = pa();
    ws_scenario *sc = NULL;
    ws_scenario_results r;
    ws_error err;
    ws_status rc = ws_scenario_create(s, &ac, w, &sc, &err);
    if (rc != WS_OK)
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

static double col(const double *t, int32_t row, int c)
{
    return t[(size_t)row * WS_TRAJ_NCOLS + c];
}

/* Still air from 1968 ft: on the beam at the window, touchdown at the
 * threshold, light, no go-around; diagnostics all zero. */
static void test_still_air(void **state)
{
    ws_scenario_spec s;
    ws_scenario_results r;
    ws_scenario *sc;
    const double *t;
    int32_t n;
    (void)state;
    spec_east(&s, 0.0);
    r = fly(&s, NULL, &sc);
    assert_int_equal(r.outcome, WS_OUTCOME_TOUCHDOWN);
    assert_int_equal(r.window_reached, 1);
    assert_int_equal(r.window_met, 1);
    ws_assert_near(r.dZ100_m, 0.0, 0.3, 0); /* < 1 ft */
    ws_assert_near(r.dU100_mps, 0.0, 0.25, 0);
    ws_assert_near(r.dY100_m, 0.0, 0.3, 0);
    ws_assert_near(r.dV100_mps, 0.0, 0.05, 0);
    assert_int_equal(r.left_cone, 0);
    assert_int_equal(r.severity, WS_SEVERITY_LIGHT);
    assert_int_equal(r.n_flights, 1);
    ws_assert_near(r.end_x_m, 0.0, 10.0, 0);   /* at the threshold */
    ws_assert_near(r.ns_time_ratio1, 0.0, 0, 0);
    ws_assert_near(r.ffactor_peak, 0.0, 1e-12, 0);
    ws_assert_near(r.trim_airspeed_mps, 136.0 * KT, 1e-9, 0);
    /* the flight starts at 1968 ft on the glide slope */
    t = ws_scenario_trajectory(sc, 0, &n);
    assert_non_null(t);
    ws_assert_near(col(t, 0, WS_TRAJ_HEIGHT), 600.0, 1e-9, 0);
    ws_assert_near(col(t, 0, WS_TRAJ_X_PATH), -600.0 / tan(3.0 * DEG), 1e-6,
                   0);
    /* time to touchdown = distance / ground speed (V cos gamma) */
    ws_assert_near(r.end_time_s,
                   600.0 / tan(3.0 * DEG) / (136.0 * KT * cos(3.0 * DEG)),
                   0.0, 0.005);
    assert_null(ws_scenario_trajectory(sc, 1, &n));
    assert_int_equal(n, 0);
    ws_scenario_free(sc);
}

/* A constant 20 kt headwind: the ground speed drops by 20 kt, the airspeed,
 * attitude and thrust stay those of the trim, and the window is met. */
static void test_constant_headwind(void **state)
{
    ws_scenario_spec s;
    ws_scenario_results r0, r1;
    ws_scenario *sc0, *sc1;
    ws_wind *w;
    const double *t0, *t1;
    int32_t n0, n1, k;
    double W[3] = {0.0, -20.0 * KT, 0.0}; /* from the east: headwind */
    double Vh, gs_max = 0.0, gs_min = 1e9;
    (void)state;
    ws_assert_ok(ws_wind_create_constant(W, &w, NULL));
    spec_east(&s, 0.0);
    s.start_height_m = 300.0;
    r0 = fly(&s, NULL, &sc0);
    r1 = fly(&s, w, &sc1);
    assert_int_equal(r1.window_met, 1);
    ws_assert_near(r1.dZ100_m, 0.0, 0.3, 0);
    ws_assert_near(r1.dU100_mps, 0.0, 0.25, 0);
    assert_int_equal(r1.outcome, WS_OUTCOME_TOUCHDOWN);
    t0 = ws_scenario_trajectory(sc0, 0, &n0);
    t1 = ws_scenario_trajectory(sc1, 0, &n1);
    /* slower over the ground: it takes longer */
    assert_true(r1.end_time_s > r0.end_time_s * 1.1);
    for (k = 0; k < n1; k++) {
        double gs = col(t1, k, WS_TRAJ_GROUNDSPEED);
        ws_assert_near(col(t1, k, WS_TRAJ_AIRSPEED), 136.0 * KT, 0.15, 0);
        if (gs > gs_max)
            gs_max = gs;
        if (gs < gs_min)
            gs_min = gs;
    }
    /* horizontal air-relative speed minus the headwind, from the trim */
    Vh = col(t1, 0, WS_TRAJ_GROUNDSPEED) + 20.0 * KT;
    assert_true(Vh > 136.0 * KT * 0.99 && Vh < 136.0 * KT);
    assert_true(gs_max - gs_min < 0.3);
    ws_assert_near(col(t0, 0, WS_TRAJ_GROUNDSPEED) - gs_min, 20.0 * KT, 0.3,
                   0);
    /* the inertial path is the same 3 deg glide slope */
    ws_assert_near(col(t1, n1 / 2, WS_TRAJ_SINK_RATE) /
                       col(t1, n1 / 2, WS_TRAJ_GROUNDSPEED),
                   tan(3.0 * DEG), 0.002, 0);
    ws_scenario_free(sc0);
    ws_scenario_free(sc1);
    ws_wind_free(w);
}

/* Step gusts (Fig. 4.10-4.11): a wind that rises over 0.5 s at t = 20 s
 * and stays (uniform in space; dW/dt reported consistently). */
typedef struct gust {
    double dir_ned[3];
    double amp_mps;
} gust;

static int gust_fn(void *ud, double t, const double pos[3],
                   ws_wind_sample *o)
{
    const gust *g = ud;
    double a = (t - 20.0) / 0.5, f = a <= 0 ? 0 : (a >= 1 ? 1 : a);
    int i;
    (void)pos;
    memset(o, 0, sizeof *o);
    for (i = 0; i < 3; i++) {
        o->wind_ned_mps[i] = g->amp_mps * f * g->dir_ned[i];
        o->dwdt_ned_mps2[i] =
            (a > 0 && a < 1) ? g->amp_mps / 0.5 * g->dir_ned[i] : 0.0;
    }
    return 0;
}

/* The energy-exchange height of a sudden airspeed change dV at V0: with
 * the controls fixed and thrust = drag, Lanchester's phugoid trades the
 * whole kinetic-energy step into height, |(V0 + dV)^2 - V0^2| / (2 g),
 * before the speed returns to V0.  The closed loop must do much better. */
static double exchange_height(double V0, double dV)
{
    return fabs((V0 + dV) * (V0 + dV) - V0 * V0) / (2.0 * 9.80665);
}

/* Step gusts, Fig. 4.10 (20 kt longitudinal) and Fig. 4.11 (12 kt lateral).
 * The figures' curves are not in the text we have (only their captions;
 * seed text around "Figure 4.10"), so the size of the longitudinal
 * response is tied to an independent physical scale instead: the peak
 * glide-slope deviation must be a visible part of the uncontrolled
 * exchange height dH (> 15 %: the step acts) and well below it (< 60 %:
 * the Eq. 4.6/4.9 loops absorb most of it; a broken or reversed loop
 * reaches or exceeds dH).  At 136 kt dH = 79 m for the headwind step and
 * 68 m for the tailwind; we fly 27 m and 31 m (doc/theory-control.md
 * sect. 5: 89 ft and 102 ft). */
static void check_gust(const gust *g, int lateral)
{
    ws_scenario_spec s;
    ws_scenario_results r;
    ws_scenario *sc;
    ws_wind *w;
    const double *t;
    int32_t n, k, k_end;
    double dz_max = 0, y_max = 0, phi_max = 0, dv_late = 0;
    double phi_late = 0, phi_early = 0, rate_max = 0;
    double dz_last = 0, rate_last = 0, t_end;
    const double V0 = 136.0 * KT, settle_s = 30.0;
    ws_assert_ok(ws_wind_create_callback(gust_fn, (void *)g, &w, NULL));
    spec_east(&s, 0.0);
    s.classify = 0;
    r = fly(&s, w, &sc);
    t = ws_scenario_trajectory(sc, 0, &n);
    /* the frames above 100 ft: 0 .. k_end - 1 */
    for (k_end = 0; k_end < n; k_end++)
        if (col(t, k_end, WS_TRAJ_HEIGHT) < 100.0 * FT)
            break;
    assert_true(k_end > 20);
    t_end = col(t, k_end - 1, WS_TRAJ_T);
    assert_true(t_end > 20.0 + 2.0 * settle_s);
    for (k = 0; k < k_end; k++) {
        double tt = col(t, k, WS_TRAJ_T), dz = col(t, k, WS_TRAJ_DZ);
        /* d(dz)/dt by a central difference over +-0.5 s (10 Hz frames) */
        double rate = k >= 5 && k + 5 < n
                          ? (col(t, k + 5, WS_TRAJ_DZ) -
                             col(t, k - 5, WS_TRAJ_DZ)) /
                                (col(t, k + 5, WS_TRAJ_T) -
                                 col(t, k - 5, WS_TRAJ_T))
                          : 0.0;
        if (fabs(dz) > dz_max)
            dz_max = fabs(dz);
        if (fabs(rate) > rate_max)
            rate_max = fabs(rate);
        if (tt >= t_end - settle_s) {
            if (fabs(dz) > dz_last)
                dz_last = fabs(dz);
            if (fabs(rate) > rate_last)
                rate_last = fabs(rate);
        }
        if (fabs(col(t, k, WS_TRAJ_Y_PATH)) > y_max)
            y_max = fabs(col(t, k, WS_TRAJ_Y_PATH));
        if (fabs(col(t, k, WS_TRAJ_PHI)) > phi_max)
            phi_max = fabs(col(t, k, WS_TRAJ_PHI));
        if (tt >= 20.0 && tt < 40.0 &&
            fabs(col(t, k, WS_TRAJ_PHI)) > phi_early)
            phi_early = fabs(col(t, k, WS_TRAJ_PHI));
        if (tt >= 40.0 && tt < 100.0 &&
            fabs(col(t, k, WS_TRAJ_PHI)) > phi_late)
            phi_late = fabs(col(t, k, WS_TRAJ_PHI));
        if (tt > 100.0) { /* 80 s after the step */
            double dv = fabs(col(t, k, WS_TRAJ_AIRSPEED) - V0);
            if (dv > dv_late)
                dv_late = dv;
        }
    }
    /* back on speed */
    assert_true(dv_late < 1.0 * KT);
    assert_true(fabs(r.dZ100_m) < 6.0);
    if (lateral) {
        /* the PA's lateral loop (Table 4.2 gains, rudder Ydot gain CAL) is
         * slow: bounded, the bank transient of the step decays (above
         * 100 ft; near touchdown Ydot_R = -y V_g / d asks for more) */
        assert_true(y_max < 150.0);
        assert_true(phi_max < 15.0 * DEG);
        assert_true(phi_late < phi_early);
    } else {
        /* the longitudinal component of the step changes the airspeed */
        double dH = exchange_height(V0, -g->dir_ned[1] * g->amp_mps);
        print_message("step gust, headwind %+.0f kt: peak |dz| %.1f m "
                      "= %.2f dH (dH %.1f m)\n",
                      -g->dir_ned[1] * g->amp_mps / KT, dz_max, dz_max / dH,
                      dH);
        assert_true(dz_max > 0.15 * dH && dz_max < 0.6 * dH);
        /* settled: over the last 30 s above 100 ft the deviation is below
         * half its peak and changes at under a tenth of its peak rate (the
         * step's phugoid-like swing has died out; what is left is the slow
         * offset the touchdown-aimed reference removes) */
        assert_true(dz_last < 0.5 * dz_max);
        assert_true(rate_last < 0.1 * rate_max);
        assert_true(y_max < 1.0);
        assert_int_equal(r.outcome, WS_OUTCOME_TOUCHDOWN);
    }
    ws_scenario_free(sc);
    ws_wind_free(w);
}

static void test_step_gust_longitudinal(void **state)
{
    gust g = {{0.0, -1.0, 0.0}, 20.0 * KT}; /* 20 kt headwind step */
    gust h = {{0.0, 1.0, 0.0}, 20.0 * KT};  /* and a tailwind step */
    (void)state;
    check_gust(&g, 0);
    check_gust(&h, 0);
}

static void test_step_gust_lateral(void **state)
{
    gust g = {{1.0, 0.0, 0.0}, 12.0 * KT}; /* 12 kt from the south */
    (void)state;
    check_gust(&g, 1);
}

/* An Oseguera-Bowles cell on the path centre; peak outflow scales it. */
static ws_wind *cell(double peak)
{
    ws_microburst_cell c;
    ws_wind *w;
    ws_error err;
    ws_microburst_cell_init(&c, WS_MB_OSEGUERA_BOWLES);
    c.peak_outflow_mps = peak;
    c.radius_m = 800.0;
    if (ws_wind_create_microburst(&c, 1, NULL, &w, &err) != WS_OK)
        fail_msg("microburst: %s", err.message);
    return w;
}

/* A stronger microburst never gives a smaller deviation on the same path,
 * and the strong one triggers the go-around logic. */
static void test_microburst_monotone(void **state)
{
    static const double peaks[] = {1.0, 5.0, 9.0, 14.0};
    double prev_dz = -1.0, prev_F = -1.0;
    int i, left_strong = 0;
    (void)state;
    for (i = 0; i < 4; i++) {
        ws_scenario_spec s;
        ws_scenario_results r;
        ws_wind *w = cell(peaks[i]);
        spec_east(&s, 150.0);
        s.start_height_m = 400.0;
        s.classify = 0;
        ws_scenario *sc;
        r = fly(&s, w, &sc);
        assert_true(r.max_dz_m >= prev_dz);
        assert_true(r.ffactor_peak > prev_F);
        {
            /* the N_S time shares, recounted from the trajectory's N_S
             * column by the header's definition: approach-mode frames from
             * the start up to the window station (glide slope at the window
             * height, s = -h_w / tan(gs)) that are above the window height */
            int32_t n, k, cnt = 0, c1 = 0, c2 = 0;
            const double *t = ws_scenario_trajectory(sc, 0, &n);
            const double s_w = -s.window_height_m / tan(s.glide_slope_rad);
            double nsmax = 0.0;
            for (k = 0; k < n; k++) {
                double ns = fabs(col(t, k, WS_TRAJ_NS));
                if (col(t, k, WS_TRAJ_MODE) != 0.0)
                    break; /* go-around: not counted from here on */
                if (k > 0 && col(t, k - 1, WS_TRAJ_X_PATH) < s_w &&
                    col(t, k, WS_TRAJ_X_PATH) >= s_w)
                    break; /* the window */
                if (col(t, k, WS_TRAJ_HEIGHT) < s.window_height_m)
                    continue;
                cnt++;
                c1 += ns > s.ns_threshold1_ps2;
                c2 += ns > s.ns_threshold2_ps2;
                if (ns > nsmax)
                    nsmax = ns;
            }
            assert_true(cnt > 100);
            ws_assert_near(r.ns_time_ratio1, (double)c1 / cnt, 1e-12, 0);
            ws_assert_near(r.ns_time_ratio2, (double)c2 / cnt, 1e-12, 0);
            ws_assert_near(r.ns_max_abs_ps2, nsmax, 1e-15, 1e-12);
            /* the strongest cell crosses both thresholds for a while */
            if (i == 3)
                assert_true(c2 > 0 && c1 > c2);
        }
        ws_scenario_free(sc);
        assert_true(r.ffactor_1km_peak <= r.ffactor_peak + 1e-12);
        assert_true(r.cell.n_frames > 0);
        {
            /* every RMS field is filled (set field by field) */
            const double c[11] = {
                r.cell.theta_rad,     r.cell.phi_rad,   r.cell.psi_rad,
                r.cell.beta_rad,      r.cell.alpha_rad, r.cell.thrust_ratio,
                r.cell.sink_rate_mps, r.cell.dWx_dx_ps, r.cell.dWx_dz_ps,
                r.cell.dWz_dx_ps,     r.cell.dWz_dz_ps};
            int j;
            for (j = 0; j < 11; j++)
                assert_true(isfinite(c[j]) && c[j] >= 0.0);
            /* a pitch departure and a horizontal shear inside the cell */
            assert_true(r.cell.theta_rad > 0.0 && r.cell.dWx_dx_ps > 0.0);
        }
        if (i == 3)
            left_strong = r.left_cone && r.ga_height_m > 300.0 * FT;
        prev_dz = r.max_dz_m;
        prev_F = r.ffactor_peak;
        ws_wind_free(w);
    }
    assert_int_equal(left_strong, 1);
}

/* Leaving the cone runs the go-around re-run(s); the classes follow. */
static void test_go_around_flow(void **state)
{
    ws_scenario_spec s;
    ws_scenario_results r;
    ws_scenario *sc;
    ws_wind *w = cell(14.0);
    const double *t;
    int32_t n, k, first_ga = -1;
    (void)state;
    spec_east(&s, 150.0);
    s.start_height_m = 400.0;
    r = fly(&s, w, &sc);
    assert_int_equal(r.left_cone, 1);
    assert_true(r.ga_height_m > 100.0 * FT);
    assert_true(r.n_flights >= 2);
    assert_int_not_equal(r.ga15_outcome, WS_OUTCOME_NONE);
    assert_int_equal(r.severity, ws_severity_classify(1, r.ga15_outcome,
                                                      r.ga20_outcome));
    assert_int_not_equal(r.severity, WS_SEVERITY_LIGHT);
    /* the re-run is the primary flight up to the cone exit, then full
     * thrust and a rising pitch reference */
    t = ws_scenario_trajectory(sc, 1, &n);
    assert_non_null(t);
    for (k = 0; k < n; k++)
        if (col(t, k, WS_TRAJ_MODE) == 1.0) {
            first_ga = k;
            break;
        }
    assert_true(first_ga > 0);
    ws_assert_near(col(t, first_ga, WS_TRAJ_T), r.ga_time_s, 1e-9, 0);
    {
        int32_t n0;
        const double *t0 = ws_scenario_trajectory(sc, 0, &n0);
        ws_assert_near(col(t0, first_ga, WS_TRAJ_HEIGHT),
                       col(t, first_ga, WS_TRAJ_HEIGHT), 1e-9, 0);
    }
    assert_true(col(t, first_ga + 100, WS_TRAJ_THRUST) >
                col(t, first_ga, WS_TRAJ_THRUST));
    if (r.ga15_outcome == WS_OUTCOME_GO_AROUND)
        ws_assert_near(col(t, n - 1, WS_TRAJ_HEIGHT), 1000.0 * FT, 5.0, 0);
    ws_scenario_free(sc);
    /* with the go-around in the primary flight, no window is reached */
    s.go_around = 1;
    r = fly(&s, w, NULL);
    assert_int_equal(r.window_reached, 0);
    assert_true(isnan(r.dZ100_m));
    ws_wind_free(w);
}

static void test_csv(void **state)
{
    ws_scenario_spec s;
    ws_scenario *sc;
    ws_error err;
    char line[4096];
    int32_t n, rows = 0;
    FILE *f;
    const char *path = WS_TEST_OUTDIR "/test_scenario_traj.csv";
    (void)state;
    spec_east(&s, 0.0);
    s.start_height_m = 100.0;
    (void)fly(&s, NULL, &sc);
    assert_non_null(ws_scenario_trajectory(sc, 0, &n));
    ws_assert_ok(ws_scenario_write_csv(sc, 0, path, &err));
    f = fopen(path, "r");
    assert_non_null(f);
    assert_non_null(fgets(line, sizeof line, f));
    assert_non_null(strstr(line, "t_s,x_ned_m"));
    assert_non_null(strstr(line, ws_traj_column_name(WS_TRAJ_FFACTOR)));
    while (fgets(line, sizeof line, f))
        rows++;
    fclose(f);
    remove(path);
    assert_int_equal(rows, n);
    assert_int_equal(ws_scenario_write_csv(sc, 2, path, &err),
                     WS_E_INVALID);
    assert_int_equal(ws_scenario_write_csv(sc, 0, "/nonexistent/x.csv",
                                           &err),
                     WS_E_IO);
    {
        ws_status rc = ws_scenario_write_netcdf(sc, 0, path, &err);
        if (ws_has_feature(WS_FEATURE_NETCDF)) {
            ws_assert_ok(rc);
            remove(path);
        } else
            assert_int_equal(rc, WS_E_UNSUPPORTED);
    }
    assert_string_equal(ws_traj_column_name(WS_TRAJ_NCOLS), "");
    ws_scenario_free(sc);
}

/* Every data line of a trajectory CSV has WS_TRAJ_NCOLS fields separated by
 * exactly WS_TRAJ_NCOLS - 1 commas, each a C-locale number equal (to the
 * 10 significant digits written) to the trajectory's value. */
static void check_csv_numbers(const char *path, const double *rows,
                              int32_t n)
{
    char line[4096];
    int32_t i = 0, j;
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    assert_non_null(fgets(line, sizeof line, f));
    while (fgets(line, sizeof line, f)) {
        const char *c = line;
        int commas = 0;
        for (c = line; *c; c++)
            commas += *c == ',';
        assert_int_equal(commas, WS_TRAJ_NCOLS - 1);
        c = line;
        assert_true(i < n);
        for (j = 0; j < WS_TRAJ_NCOLS; j++) {
            char *end;
            double v = strtod(c, &end);
            double want = rows[(size_t)i * WS_TRAJ_NCOLS + j];
            assert_true(end != c);
            assert_true(*end == (j + 1 < WS_TRAJ_NCOLS ? ',' : '\n'));
            if (isnan(want))
                assert_true(isnan(v));
            else
                ws_assert_near(v, want, 1e-300, 1e-9);
            c = end + 1;
        }
        i++;
    }
    fclose(f);
    assert_int_equal(i, n);
}

/* Under a decimal-comma LC_NUMERIC the CSV still uses '.' (skipped where
 * de_DE.UTF-8 is not installed; `locale-gen de_DE.UTF-8` provides it). */
static void test_csv_locale(void **state)
{
    ws_scenario_spec s;
    ws_scenario *sc;
    ws_error err;
    int32_t n;
    const double *rows;
    char probe[16];
    const char *path = WS_TEST_OUTDIR "/test_scenario_locale.csv";
    (void)state;
    if (!setlocale(LC_NUMERIC, "de_DE.UTF-8")) {
        skip();
        return;
    }
    snprintf(probe, sizeof probe, "%.1f", 0.5);
    if (strcmp(probe, "0,5") != 0) { /* locale without a decimal comma */
        setlocale(LC_NUMERIC, "C");
        skip();
        return;
    }
    spec_east(&s, 0.0);
    s.start_height_m = 100.0;
    (void)fly(&s, NULL, &sc);
    rows = ws_scenario_trajectory(sc, 0, &n);
    assert_non_null(rows);
    ws_assert_ok(ws_scenario_write_csv(sc, 0, path, &err));
    setlocale(LC_NUMERIC, "C"); /* read back with the C strtod */
    check_csv_numbers(path, rows, n);
    remove(path);
    ws_scenario_free(sc);
}

/* A write that fails part-way (here: the process's file size limit, which
 * makes write() fail with EFBIG) returns WS_E_IO, leaves no partial file
 * and no temporary, and an existing file at the path is unchanged. */
static void test_csv_failed_write(void **state)
{
    ws_scenario_spec s;
    ws_scenario *sc;
    ws_error err;
    int32_t n;
    long full;
    struct rlimit old, lim;
    char line[64];
    void (*oldsig)(int);
    FILE *f;
    const char *path = WS_TEST_OUTDIR "/test_scenario_fail.csv";
    const char *tmp = WS_TEST_OUTDIR "/test_scenario_fail.csv.tmp";
    ws_status rc;
    (void)state;
    spec_east(&s, 0.0);
    s.start_height_m = 100.0;
    (void)fly(&s, NULL, &sc);
    assert_non_null(ws_scenario_trajectory(sc, 0, &n));
    ws_assert_ok(ws_scenario_write_csv(sc, 0, path, &err));
    f = fopen(path, "r");
    assert_non_null(f);
    fseek(f, 0, SEEK_END);
    full = ftell(f);
    fclose(f);
    assert_true(full > 8192);
    f = fopen(path, "w");
    assert_non_null(f);
    fputs("keep\n", f);
    fclose(f);

    assert_int_equal(getrlimit(RLIMIT_FSIZE, &old), 0);
    lim = old;
    lim.rlim_cur = (rlim_t)(full / 2);
    oldsig = signal(SIGXFSZ, SIG_IGN);
    assert_int_equal(setrlimit(RLIMIT_FSIZE, &lim), 0);
    rc = ws_scenario_write_csv(sc, 0, path, &err);
    assert_int_equal(setrlimit(RLIMIT_FSIZE, &old), 0);
    signal(SIGXFSZ, oldsig);
    assert_int_equal(rc, WS_E_IO);
    assert_non_null(strstr(err.message, path));
    f = fopen(tmp, "r");
    assert_null(f);
    f = fopen(path, "r");
    assert_non_null(f);
    assert_non_null(fgets(line, sizeof line, f));
    assert_string_equal(line, "keep\n");
    assert_null(fgets(line, sizeof line, f));
    fclose(f);
    remove(path);
    ws_scenario_free(sc);
}

static void test_errors(void **state)
{
    ws_scenario_spec s;
    ws_scenario_results r;
    ws_aircraft ac = pa();
    ws_scenario *sc = NULL;
    ws_error err;
    (void)state;
    spec_east(&s, 0.0);
    s.struct_size = 12;
    assert_int_equal(ws_scenario_create(&s, &ac, NULL, &sc, &err),
                     WS_E_VERSION);
    assert_null(sc);
    {
        /* explicit gains: each of the 7 is checked on its own */
        int i;
        for (i = 0; i < 7; i++) {
            double *k[7];
            spec_east(&s, 0.0);
            s.gains_from_table = 0;
            ws_control_gains_init(&s.gains);
            k[0] = &s.gains.kE_zdot;
            k[1] = &s.gains.kE_theta;
            k[2] = &s.gains.kR_ydot;
            k[3] = &s.gains.kR_psi;
            k[4] = &s.gains.kA_ydot;
            k[5] = &s.gains.kA_phi;
            k[6] = &s.gains.kT_xdot;
            *k[i] = NAN;
            assert_int_equal(ws_scenario_create(&s, &ac, NULL, &sc, &err),
                             WS_E_NONFINITE);
            assert_null(sc);
        }
    }
    /* every double of the spec is checked: NaN and Inf alike, with the
     * field's name in the message (these were accepted once) */
    {
        int i;
        double *f[6];
        const char *nm[6] = {"cone_min_height_m", "ga_pitch_rate_radps",
                             "ns_threshold1_ps2", "runway_length_m",
                             "cell_radius_m", "gear.side_speed_ref_mps"};
        for (i = 0; i < 12; i++) {
            spec_east(&s, 0.0);
            f[0] = &s.cone_min_height_m;
            f[1] = &s.ga_pitch_rate_radps;
            f[2] = &s.ns_threshold1_ps2;
            f[3] = &s.runway_length_m;
            f[4] = &s.cell_radius_m;
            f[5] = &s.gear.side_speed_ref_mps;
            *f[i % 6] = i < 6 ? NAN : INFINITY;
            assert_int_equal(ws_scenario_create(&s, &ac, NULL, &sc, &err),
                             WS_E_NONFINITE);
            assert_null(sc);
            assert_non_null(strstr(err.message, nm[i % 6]));
        }
        spec_east(&s, 0.0);
        s.classify = 2;
        assert_int_equal(ws_scenario_create(&s, &ac, NULL, &sc, &err),
                         WS_E_OPTION);
        spec_east(&s, 0.0);
        s.classify = 1;
        s.ga_pitch_rate_radps = 0.0;
        assert_int_equal(ws_scenario_create(&s, &ac, NULL, &sc, &err),
                         WS_E_RANGE);
        /* without go-arounds the go-around rate is unused: accepted, as
         * are zero N_S thresholds (statistics only) */
        s.classify = 0;
        s.go_around = 0;
        s.ns_threshold1_ps2 = 0.0;
        ws_assert_ok(ws_scenario_create(&s, &ac, NULL, &sc, &err));
        ws_scenario_free(sc);
        sc = NULL;
    }
    spec_east(&s, 0.0);
    s.dt_s = 0.0;
    assert_int_equal(ws_scenario_create(&s, &ac, NULL, &sc, &err),
                     WS_E_RANGE);
    /* more frames than WS_SCENARIO_MAX_STEPS: refused at creation (it
     * used to run until the trajectory's allocation failed, after about
     * a gigabyte), with the automatic time limit or a given one */
    spec_east(&s, 0.0);
    s.dt_s = 1e-17;
    assert_int_equal(ws_scenario_create(&s, &ac, NULL, &sc, &err),
                     WS_E_RANGE);
    assert_non_null(strstr(err.message, "WS_SCENARIO_MAX_STEPS"));
    assert_null(sc);
    spec_east(&s, 0.0);
    s.time_limit_s = 1e300;
    assert_int_equal(ws_scenario_create(&s, &ac, NULL, &sc, &err),
                     WS_E_RANGE);
    spec_east(&s, 0.0);   /* exactly at the limit: accepted */
    s.time_limit_s = WS_SCENARIO_MAX_STEPS * s.dt_s;
    ws_assert_ok(ws_scenario_create(&s, &ac, NULL, &sc, &err));
    ws_scenario_free(sc);
    sc = NULL;
    spec_east(&s, 0.0);   /* takeoff too */
    s.phase = WS_PHASE_TAKEOFF;
    s.time_limit_s = 2.0 * WS_SCENARIO_MAX_STEPS * s.dt_s;
    assert_int_equal(ws_scenario_create(&s, &ac, NULL, &sc, &err),
                     WS_E_RANGE);
    assert_non_null(strstr(err.message, "WS_SCENARIO_MAX_STEPS"));
    spec_east(&s, 0.0);
    s.phase = 5;
    assert_int_equal(ws_scenario_create(&s, &ac, NULL, &sc, &err),
                     WS_E_OPTION);
    spec_east(&s, 0.0);
    s.path.z0_m = NAN;
    assert_int_equal(ws_scenario_create(&s, &ac, NULL, &sc, &err),
                     WS_E_NONFINITE);
    spec_east(&s, 0.0);
    strcpy(ac.name, "B747");
    assert_int_equal(ws_scenario_create(&s, &ac, NULL, &sc, &err),
                     WS_E_OPTION);
    assert_non_null(strstr(err.message, "Table 4.2"));
    ac = pa();
    sc = (ws_scenario *)&s;   /* a failure leaves *out NULL */
    assert_int_equal(ws_scenario_create(NULL, &ac, NULL, &sc, &err),
                     WS_E_NULL);
    assert_null(sc);
    /* a grid wind that refuses the start point */
    {
        ws_grid *g;
        ws_wind *w;
        ws_grid_wind_opts o;
        ws_assert_ok(ws_grid_load("data/5AU1847.wsg", &g, &err));
        ws_grid_wind_opts_init(&o);
        o.outside = WS_OUTSIDE_ERROR;
        o.time_clamp = 1;
        ws_assert_ok(ws_wind_create_grid(g, &o, &w, &err));
        ws_assert_ok(ws_path_preset("AB", WS_PHASE_APPROACH, &s.path));
        assert_int_equal(ws_scenario_create(&s, &ac, w, &sc, &err),
                         WS_E_OUTSIDE);
        assert_non_null(strstr(err.message, "start point"));
        ws_wind_free(w);
        ws_grid_free(g);
    }
    /* results before a run, wrong struct size */
    spec_east(&s, 0.0);
    ws_assert_ok(ws_scenario_create(&s, &ac, NULL, &sc, &err));
    r.struct_size = sizeof r;
    assert_int_equal(ws_scenario_get_results(sc, &r), WS_E_INVALID);
    r.struct_size = 8;
    assert_int_equal(ws_scenario_get_results(sc, &r), WS_E_VERSION);
    ws_scenario_free(sc);
    ws_scenario_free(NULL);
}

/* Each out-of-range spec value is refused with WS_E_RANGE and a message
 * naming the field and the value it was given (the takeoff's used to be
 * one "takeoff parameters out of range" for any of eleven fields); the
 * values at the edge of each range are accepted. */
static void test_range_names_field(void **state)
{
    static const struct {
        int phase;
        size_t off;
        double bad;
        const char *want;   /* in the message */
    } cases[] = {
#define F(f) offsetof(ws_scenario_spec, f)
        {WS_PHASE_APPROACH, F(glide_slope_rad), 0.0,
         "spec.glide_slope_rad = 0 deg, outside (0, 10) deg"},
        {WS_PHASE_APPROACH, F(glide_slope_rad), 10.0 * WS_PI / 180.0,
         "glide_slope_rad = 10 deg"},
        {WS_PHASE_APPROACH, F(airspeed_mps), -5.0,
         "spec.airspeed_mps = -5 m/s must be > 0"},
        {WS_PHASE_APPROACH, F(cone_rad), 0.0, "spec.cone_rad"},
        {WS_PHASE_APPROACH, F(window_half_width_m), 0.0,
         "spec.window_half_width_m = 0 m"},
        {WS_PHASE_APPROACH, F(touchdown_short_m), -1.0,
         "spec.touchdown_short_m = -1 m must be >= 0"},
        {WS_PHASE_APPROACH, F(ga_pitch2_rad), 45.0 * WS_PI / 180.0,
         "spec.ga_pitch2_rad = 45 deg, outside (0, 45) deg"},
        {WS_PHASE_APPROACH, F(dt_s), 1.5,
         "spec.dt_s = 1.5 s, outside (0, 1] s"},
        {WS_PHASE_APPROACH, F(start_height_m), 10.0,
         "need spec.start_height_m > window_height_m"},
        {WS_PHASE_TAKEOFF, F(ref_climb_rad), 30.0 * WS_PI / 180.0,
         "spec.ref_climb_rad = 30 deg"},
        {WS_PHASE_TAKEOFF, F(initial_speed_mps), 0.005,
         "spec.initial_speed_mps = 0.005 m/s must be >= 0.01 m/s"},
        {WS_PHASE_TAKEOFF, F(rotate_pitch_gain), -1.0,
         "spec.rotate_pitch_gain = -1 rad/rad"},
        {WS_PHASE_TAKEOFF, F(takeoff_thrust_max_ratio), 1.5,
         "spec.takeoff_thrust_max_ratio = 1.5, outside (0, 1]"},
        {WS_PHASE_TAKEOFF, F(takeoff_runway_m), 0.0,
         "spec.takeoff_runway_m = 0 m must be > 0"},
        {WS_PHASE_TAKEOFF, F(rotate_speed_mps), 1.0,
         "need spec.rotate_speed_mps > initial_speed_mps"},
        {WS_PHASE_TAKEOFF, F(time_limit_s), -1.0, "spec.time_limit_s"},
#undef F
    };
    ws_aircraft ac = pa();
    ws_scenario_spec s;
    ws_scenario *sc = NULL;
    ws_error err;
    size_t k;
    (void)state;
    for (k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        spec_east(&s, 0.0);
        s.phase = cases[k].phase;
        if (s.phase == WS_PHASE_TAKEOFF)
            ws_scenario_spec_init(&s, WS_PHASE_TAKEOFF);
        memcpy((char *)&s + cases[k].off, &cases[k].bad, sizeof(double));
        if (ws_scenario_create(&s, &ac, NULL, &sc, &err) != WS_E_RANGE)
            fail_msg("case %u: not WS_E_RANGE", (unsigned)k);
        assert_null(sc);
        if (!strstr(err.message, cases[k].want))
            fail_msg("case %u: '%s' lacks '%s'", (unsigned)k, err.message,
                     cases[k].want);
    }
    /* the closed edges are inside */
    spec_east(&s, 0.0);
    s.dt_s = 1.0;
    s.touchdown_short_m = 0.0;
    s.time_limit_s = 0.0;
    if (ws_scenario_create(&s, &ac, NULL, &sc, &err) != WS_OK)
        fail_msg("%s", err.message);
    ws_scenario_free(sc);
    sc = NULL;
    spec_east(&s, 0.0);
    s.cell_radius_m = 0.0;
    s.ns_threshold1_ps2 = 0.0;
    s.ns_threshold2_ps2 = 0.0;
    s.cone_min_height_m = 0.0;
    /* an open bound in degrees, compared in radians: one ulp inside */
    s.ga_pitch1_rad = nextafter(45.0 * WS_PI / 180.0, 0.0);
    if (ws_scenario_create(&s, &ac, NULL, &sc, &err) != WS_OK)
        fail_msg("%s", err.message);
    ws_scenario_free(sc);
    sc = NULL;
    /* a glide slope one ulp under 10 deg passes the range check (the trim
     * then finds the descent too steep for the PA: another refusal) */
    spec_east(&s, 0.0);
    s.glide_slope_rad = nextafter(10.0 * WS_PI / 180.0, 0.0);
    assert_int_not_equal(ws_scenario_create(&s, &ac, NULL, &sc, &err),
                         WS_OK);
    assert_non_null(strstr(err.message, "no trim"));
    assert_null(strstr(err.message, "spec.glide_slope_rad"));
    assert_null(sc);
    ws_scenario_spec_init(&s, WS_PHASE_TAKEOFF);
    s.initial_speed_mps = 0.01;
    s.takeoff_thrust_max_ratio = 1.0;
    s.rotate_pitch_gain = 0.0;
    s.ref_climb_rad = nextafter(30.0 * WS_PI / 180.0, 0.0);
    /* and the approach's fields are not read for a takeoff */
    s.glide_slope_rad = 0.0;
    s.airspeed_mps = -1.0;
    s.window_half_width_m = 0.0;
    if (ws_scenario_create(&s, &ac, NULL, &sc, &err) != WS_OK)
        fail_msg("%s", err.message);
    ws_scenario_free(sc);
    sc = NULL;
    /* nor the takeoff's for an approach */
    spec_east(&s, 0.0);
    s.takeoff_thrust_max_ratio = -3.0;
    s.rotate_speed_mps = 0.0;
    ws_assert_ok(ws_scenario_create(&s, &ac, NULL, &sc, &err));
    ws_scenario_free(sc);
}

/* A grid with the ERROR outside policy ends the flight where the track
 * leaves the box: start inside (x = 2 km), threshold outside (13.45 km). */
static void test_left_field(void **state)
{
    ws_scenario_spec s;
    ws_scenario_results r;
    ws_grid *g;
    ws_wind *w;
    ws_grid_wind_opts o;
    ws_error err;
    (void)state;
    ws_assert_ok(ws_grid_load("data/5AU1847.wsg", &g, &err));
    ws_grid_wind_opts_init(&o);
    o.outside = WS_OUTSIDE_ERROR;
    o.time_clamp = 1;
    ws_assert_ok(ws_wind_create_grid(g, &o, &w, &err));
    spec_east(&s, 600.0);
    s.path.x0_m = 2000.0;
    s.path.y0_m = 6000.0;
    s.classify = 0;
    r = fly(&s, w, NULL);
    assert_int_equal(r.outcome, WS_OUTCOME_LEFT_FIELD);
    /* it stopped near the box's east edge, x = 12 km: 1450 m before the
     * threshold */
    ws_assert_near(r.end_x_m, -1450.0, 80.0, 0);
    ws_wind_free(w);
    ws_grid_free(g);
}

static void test_time_limit(void **state)
{
    ws_scenario_spec s;
    ws_scenario_results r;
    (void)state;
    spec_east(&s, 0.0);
    s.time_limit_s = 10.0;
    r = fly(&s, NULL, NULL);
    assert_int_equal(r.outcome, WS_OUTCOME_TIME_LIMIT);
    ws_assert_near(r.end_time_s, 10.0, 0.11, 0);
    assert_int_equal(r.window_reached, 0);
}

/* N_S and F-factor of one frame from a constructed wind sample: track
 * heading north-east, 5 m/s downdraft, tailwind growing 0.01 1/s along
 * the track, a 0.2 m/s^2 local rise of the tailwind. */
static void test_frame_diagnostics(void **state)
{
    ws_scenario sc;
    ws_state x, xd;
    ws_air_data air;
    ws__frame f;
    double c = cos(0.25 * 3.14159265358979), V = 70.0, VE;
    int i, j;
    (void)state;
    memset(&sc, 0, sizeof sc);
    sc.e[0] = c;
    sc.e[1] = c;
    sc.nrm[0] = -c;
    sc.nrm[1] = c;
    memset(&x, 0, sizeof x);
    memset(&xd, 0, sizeof xd);
    memset(&air, 0, sizeof air);
    x.pos_ned_m[2] = -100.0;
    air.airspeed_mps = V;
    air.wind.wind_ned_mps[2] = 5.0;
    /* G = 0.01 e e^T in the horizontal block: dWx/dx along e = 0.01 */
    for (i = 0; i < 2; i++)
        for (j = 0; j < 2; j++)
            air.wind.grad_ned_ps[i * 3 + j] = 0.01 * sc.e[i] * sc.e[j];
    air.wind.dwdt_ned_mps2[0] = 0.2 * c;
    air.wind.dwdt_ned_mps2[1] = 0.2 * c;
    VE = 65.0; /* ground speed along the track */
    xd.pos_ned_m[0] = VE * c;
    xd.pos_ned_m[1] = VE * c;
    xd.pos_ned_m[2] = 3.4;
    ws__scn_frame(&sc, &x, &xd, &air, 9.80665, &f);
    ws_assert_near(f.dwx_dx, 0.01, 1e-15, 0);
    ws_assert_near(f.ns, 5.0 / 100.0 * 0.01, 1e-15, 0);
    /* Wdot_x = 0.2 + 0.01 * 65 (Eq. 2.6), F = Wdot_x / g + W_ZE / V */
    ws_assert_near(f.F, (0.2 + 0.01 * VE) / 9.80665 + 5.0 / V, 1e-12, 0);
    ws_assert_near(f.vg, VE, 1e-12, 0);
    ws_assert_near(f.ydot, 0.0, 1e-12, 0);
    ws_assert_near(f.h, 100.0, 0, 0);
}

/* The 1 km mean of an F rising linearly along the track is F at the
 * window's centre; its largest value sits 500 m from the end. */
static void test_ffactor_1km(void **state)
{
    ws__traj t;
    double row[WS_TRAJ_NCOLS], peak;
    int k;
    (void)state;
    memset(&t, 0, sizeof t);
    memset(row, 0, sizeof row);
    for (k = 0; k <= 300; k++) { /* 0..3000 m every 10 m */
        row[WS_TRAJ_X_PATH] = 10.0 * k;
        row[WS_TRAJ_FFACTOR] = 1e-4 * 10.0 * k;
        ws_assert_ok(ws__scn_push(&t, row));
    }
    ws_assert_ok(ws__scn_ffactor_1km(NULL, &t, &peak));
    ws_assert_near(peak, 1e-4 * 2500.0, 1e-9, 0);
    free(t.rows);
}

/* ws-fly end to end: GH through the bundled grid is light; the CSV has a
 * header and rows; bad usage fails.  g_bin: $(BUILD)/bin from argv[0]. */
static char g_bin[512];

static int file_contains(const char *path, const char *needle)
{
    char buf[8192];
    size_t n;
    FILE *f = fopen(path, "r");
    if (!f)
        return 0;
    n = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    buf[n] = '\0';
    return strstr(buf, needle) != NULL;
}

static void test_cli(void **state)
{
    char cmd[2048], out[600], csv[600];
    (void)state;
    snprintf(out, sizeof out, "%s/../ws_fly_test.out", g_bin);
    snprintf(csv, sizeof csv, "%s/../ws_fly_test.csv", g_bin);
    snprintf(cmd, sizeof cmd,
             "%s/ws-fly approach --aircraft PA --wind data/5AU1847.wsg "
             "--path GH --z0 0ft --csv %s > %s 2>&1",
             g_bin, csv, out);
    assert_int_equal(system(cmd), 0);
    assert_true(file_contains(out, "severity   light"));
    assert_true(file_contains(out, "CAT II     dZ100"));
    assert_true(file_contains(csv, "t_s,x_ned_m,y_ned_m,z_ned_m"));
    snprintf(cmd, sizeof cmd, "%s/ws-fly takeoff --z0 12parsecs > %s 2>&1",
             g_bin, out);
    assert_int_not_equal(system(cmd), 0);
    assert_true(file_contains(out, "bad value '12parsecs'"));
    snprintf(cmd, sizeof cmd, "%s/ws-fly hover > %s 2>&1", g_bin, out);
    assert_int_not_equal(system(cmd), 0);
    remove(out);
    remove(csv);
}

/* Presets follow Tables 5.1-5.2 in the dissertation's frame. */
static void test_presets(void **state)
{
    ws_path p;
    (void)state;
    ws_assert_ok(ws_path_preset("ab", WS_PHASE_APPROACH, &p));
    ws_assert_near(p.x0_m, 5250.0, 1e-9, 0);
    ws_assert_near(p.y0_m, 5850.0, 1e-9, 0);
    ws_assert_near(p.heading_rad, 52.7 * DEG, 1e-12, 0);
    ws_assert_near(p.z0_m, 90.0, 1.5, 0); /* 300 ft [90 m] */
    ws_assert_ok(ws_path_preset("AB", WS_PHASE_TAKEOFF, &p));
    ws_assert_near(p.z0_m, 66.0 * FT, 0.5, 0);
    ws_assert_ok(ws_path_preset("CD", WS_PHASE_APPROACH, &p));
    ws_assert_near(p.heading_rad, 19.9 * DEG, 1e-12, 0);
    ws_assert_ok(ws_path_preset("GH", WS_PHASE_APPROACH, &p));
    ws_assert_near(p.x0_m, 4050.0, 1e-9, 0);
    ws_assert_ok(ws_path_preset("IJ", WS_PHASE_APPROACH, &p));
    ws_assert_near(p.z0_m, 0.0, 0, 0); /* not in Table 5.1 */
    assert_int_equal(ws_path_preset("QQ", WS_PHASE_APPROACH, &p),
                     WS_E_OPTION);
}

/* Turbulence does not enter the trim: the approach trims on the mean wind
 * (ws_wind_sample_mean_at), so a constant wind plus severe MIL turbulence
 * trims exactly as the constant wind alone; the flights then differ.  (The
 * trim used to absorb the gust at the start point: one seed trimmed at
 * theta 0.17 deg and a quarter of the thrust.) */
static void test_trim_ignores_turbulence(void **state)
{
    ws_scenario_spec s;
    ws_scenario_results r0, r1;
    ws_wind *c, *t, *sum;
    const ws_wind *parts[2];
    ws_turb_params tp;
    const double W[3] = {-3.0, 1.0, 0.0};
    (void)state;
    spec_east(&s, 0.0);
    s.start_height_m = 150.0;
    s.classify = 0;
    s.go_around = 0;
    ws_assert_ok(ws_wind_create_constant(W, &c, NULL));
    ws_turb_params_init(&tp);
    tp.use_custom = 1;
    tp.sigma_mps[0] = tp.sigma_mps[1] = tp.sigma_mps[2] = 3.0;
    tp.scale_m[0] = tp.scale_m[1] = tp.scale_m[2] = 300.0;
    tp.seed = 3;
    ws_assert_ok(ws_wind_create_turb_mil(&tp, &t, NULL));
    parts[0] = c;
    parts[1] = t;
    ws_assert_ok(ws_wind_create_sum(parts, 2, &sum, NULL));
    r0 = fly(&s, c, NULL);
    r1 = fly(&s, sum, NULL);
    assert_true(r1.trim_theta_rad == r0.trim_theta_rad);
    assert_true(r1.trim_alpha_rad == r0.trim_alpha_rad);
    assert_true(r1.trim_thrust_N == r0.trim_thrust_N);
    assert_true(r1.trim_stabilizer_rad == r0.trim_stabilizer_rad);
    assert_true(r1.end_x_m != r0.end_x_m);   /* the turbulence was flown */
    ws_wind_free(sum);
    ws_wind_free(t);
    ws_wind_free(c);
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_still_air),
        cmocka_unit_test(test_constant_headwind),
        cmocka_unit_test(test_step_gust_longitudinal),
        cmocka_unit_test(test_step_gust_lateral),
        cmocka_unit_test(test_microburst_monotone),
        cmocka_unit_test(test_go_around_flow),
        cmocka_unit_test(test_csv),
        cmocka_unit_test(test_csv_locale),
        cmocka_unit_test(test_csv_failed_write),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_range_names_field),
        cmocka_unit_test(test_frame_diagnostics),
        cmocka_unit_test(test_ffactor_1km),
        cmocka_unit_test(test_left_field),
        cmocka_unit_test(test_time_limit),
        cmocka_unit_test(test_presets),
        cmocka_unit_test(test_cli),
        cmocka_unit_test(test_trim_ignores_turbulence),
    };
    /* $(BUILD)/tests/test_scenario -> $(BUILD)/bin */
    const char *slash = argc > 0 ? strrchr(argv[0], '/') : NULL;
    if (slash)
        snprintf(g_bin, sizeof g_bin, "%.*s/../bin", (int)(slash - argv[0]),
                 argv[0]);
    else
        snprintf(g_bin, sizeof g_bin, "../bin");
    return cmocka_run_group_tests(tests, NULL, NULL);
}
