/*
 * test_sweep.c -- ws_sweep_run (src/ws_sweep.c): results independent of
 * the thread count (bit for bit), each job equal to the same scenario run
 * alone, bad jobs reported without disturbing the others, the on_done
 * hook, argument errors.  Flights are short (start at 200 m, dt 0.1 s) to
 * stay fast under valgrind.
 */
#include "test_util.h"

#include <stdlib.h>

#define NJ 4

/* One analytic Oseguera-Bowles cell at the AB reference point (Table 5.1:
 * x0 = 5250 m east, y0 = 5850 m south of the NW corner -> F_E (-5850,
 * 5250)), plus a light ambient wind so that paths differ laterally. */
static ws_wind *make_wind(void)
{
    ws_microburst_cell c;
    ws_wind *w = NULL;
    const double amb[3] = {1.0, 2.0, 0.0};
    ws_microburst_cell_init(&c, WS_MB_OSEGUERA_BOWLES);
    ws_jaws_ned_from_dissertation(5250.0, 5850.0, c.center_ned_m);
    c.peak_outflow_mps = 12.0;
    c.radius_m = 900.0;
    ws_assert_ok(ws_wind_create_microburst(&c, 1, amb, &w, NULL));
    return w;
}

static void short_job(ws_sweep_job *j, const ws_aircraft *ac,
                      const ws_wind *w, double heading_deg, double z0_m)
{
    ws_sweep_job_init(j, WS_PHASE_APPROACH);
    j->spec.path.x0_m = 5250.0;
    j->spec.path.y0_m = 5850.0;
    j->spec.path.heading_rad = heading_deg * 3.14159265358979323846 / 180.0;
    j->spec.path.z0_m = z0_m;
    j->spec.start_height_m = 200.0;
    j->spec.dt_s = 0.1;
    j->spec.classify = 0;
    j->spec.go_around = 0;
    j->aircraft = ac;
    j->wind = w;
}

static void make_jobs(ws_sweep_job *jobs, const ws_aircraft *ac,
                      const ws_wind *w)
{
    int i;
    for (i = 0; i < NJ; i++)
        short_job(&jobs[i], ac, w, 20.0 + 35.0 * i, 40.0 + 30.0 * i);
}

static void one_vs_two_threads_bit_identical(void **state)
{
    ws_aircraft ac;
    ws_wind *w = make_wind();
    ws_sweep_job jobs[NJ];
    ws_scenario_results r1[NJ], r2[NJ];
    ws_status s1[NJ], s2[NJ];
    int i;
    (void)state;
    ws_assert_ok(ws_aircraft_builtin("PA", &ac, NULL));
    make_jobs(jobs, &ac, w);
    memset(r1, 0xAB, sizeof r1); /* padding too: the sweep must zero it */
    memset(r2, 0x5C, sizeof r2);
    ws_assert_ok(ws_sweep_run(jobs, NJ, 1, NULL, r1, s1, NULL, NULL));
    ws_assert_ok(ws_sweep_run(jobs, NJ, 2, NULL, r2, s2, NULL, NULL));
    for (i = 0; i < NJ; i++) {
        assert_int_equal(s1[i], WS_OK);
        assert_int_equal(s2[i], WS_OK);
        assert_int_equal(r1[i].struct_size, sizeof r1[i]);
        assert_int_equal(r1[i].phase, WS_PHASE_APPROACH);
        assert_true(r1[i].outcome != WS_OUTCOME_NONE);
        /* every byte, including the doubles' bit patterns */
        assert_memory_equal(&r1[i], &r2[i], sizeof r1[i]);
    }
    /* the jobs are different flights: results must not all coincide
     * (guards against a sweep that copies one result everywhere) */
    assert_true(memcmp(&r1[0], &r1[1], sizeof r1[0]) != 0);
    /* more threads than jobs is allowed and changes nothing */
    ws_assert_ok(ws_sweep_run(jobs, NJ, 16, NULL, r2, s2, NULL, NULL));
    for (i = 0; i < NJ; i++)
        assert_memory_equal(&r1[i], &r2[i], sizeof r1[i]);
    ws_wind_free(w);
}

/* job i of a sweep equals the same scenario flown alone */
static void job_equals_solo_run(void **state)
{
    ws_aircraft ac;
    ws_wind *w = make_wind();
    ws_sweep_job jobs[2];
    ws_scenario_results r[2], solo;
    ws_status s[2];
    ws_scenario *sc = NULL;
    (void)state;
    ws_assert_ok(ws_aircraft_builtin("PA", &ac, NULL));
    short_job(&jobs[0], &ac, w, 52.7, 60.0);
    short_job(&jobs[1], &ac, w, 200.0, 90.0);
    ws_assert_ok(ws_sweep_run(jobs, 2, 2, NULL, r, s, NULL, NULL));
    assert_int_equal(s[1], WS_OK);
    ws_assert_ok(ws_scenario_create(&jobs[1].spec, &ac, w, &sc, NULL));
    ws_assert_ok(ws_scenario_run(sc));
    memset(&solo, 0, sizeof solo);
    solo.struct_size = sizeof solo;
    ws_assert_ok(ws_scenario_get_results(sc, &solo));
    assert_memory_equal(&solo, &r[1], sizeof solo);
    ws_scenario_free(sc);
    ws_wind_free(w);
}

static void bad_jobs_do_not_disturb_others(void **state)
{
    ws_aircraft ac;
    ws_wind *w = make_wind();
    ws_sweep_job jobs[5];
    ws_scenario_results r[5], ref[5];
    ws_status s[5], sref[5];
    ws_error je[5];
    int i;
    (void)state;
    ws_assert_ok(ws_aircraft_builtin("PA", &ac, NULL));
    for (i = 0; i < 5; i++)
        short_job(&jobs[i], &ac, w, 30.0 * i, 50.0 + 20.0 * i);
    ws_assert_ok(ws_sweep_run(jobs, 5, 1, NULL, ref, sref, NULL, NULL));
    for (i = 0; i < 5; i++)
        assert_int_equal(sref[i], WS_OK);

    jobs[1].spec.dt_s = -0.1;      /* bad spec: the scenario rejects it */
    jobs[2].aircraft = NULL;       /* missing aircraft                  */
    jobs[3].struct_size = 12;      /* not initialised                   */
    ws_assert_ok(ws_sweep_run(jobs, 5, 2, NULL, r, s, je, NULL));
    assert_int_equal(s[0], WS_OK);
    assert_int_equal(s[4], WS_OK);
    assert_true(s[1] < 0);
    assert_int_equal(s[2], WS_E_NULL);
    assert_int_equal(s[3], WS_E_VERSION);
    assert_int_equal(je[0].code, WS_OK);
    assert_string_equal(je[0].message, "");
    for (i = 1; i <= 3; i++) {
        assert_int_equal(je[i].code, s[i]);
        assert_true(strlen(je[i].message) > 0);
        assert_int_equal(r[i].outcome, WS_OUTCOME_NONE);
        assert_int_equal(r[i].struct_size, sizeof r[i]);
    }
    assert_non_null(strstr(je[2].message, "aircraft"));
    /* the good jobs are exactly what they were without the bad ones */
    assert_memory_equal(&r[0], &ref[0], sizeof r[0]);
    assert_memory_equal(&r[4], &ref[4], sizeof r[4]);
    ws_wind_free(w);
}

/* A wind that fails 5 s into the flight: the job runs (status OK), its
 * flight ends in WS_OUTCOME_FAILED, and job_errors keeps the reason. */
static int fails_late(void *ud, double t, const double X[3],
                      ws_wind_sample *o)
{
    (void)ud;
    (void)X;
    memset(o, 0, sizeof *o);
    return t > 5.0;
}

static void failed_flight_keeps_its_reason(void **state)
{
    ws_aircraft ac;
    ws_wind *w = make_wind(), *bad;
    ws_sweep_job jobs[2];
    ws_scenario_results r[2];
    ws_status s[2];
    ws_error je[2];
    (void)state;
    ws_assert_ok(ws_aircraft_builtin("PA", &ac, NULL));
    ws_assert_ok(ws_wind_create_callback(fails_late, NULL, &bad, NULL));
    short_job(&jobs[0], &ac, w, 30.0, 60.0);
    short_job(&jobs[1], &ac, bad, 30.0, 60.0);
    ws_assert_ok(ws_sweep_run(jobs, 2, 2, NULL, r, s, je, NULL));
    assert_int_equal(s[0], WS_OK);
    assert_int_equal(s[1], WS_OK);
    assert_int_equal(r[1].outcome, WS_OUTCOME_FAILED);
    assert_int_equal(je[0].code, WS_OK);
    assert_string_equal(je[0].message, "");
    assert_int_equal(je[1].code, WS_OK);
    if (!strstr(je[1].message, "sweep job 1") ||
        !strstr(je[1].message, "t = "))
        fail_msg("job_errors[1] lacks the reason: '%s'", je[1].message);
    ws_wind_free(bad);
    ws_wind_free(w);
}

typedef struct hook_data {
    int32_t rows;
    double last_height;
    int fail;
} hook_data;

static int hook(void *ud, int32_t index, const ws_scenario *sc,
                const ws_scenario_results *res)
{
    hook_data *h = (hook_data *)ud;
    int32_t n = 0;
    const double *t = ws_scenario_trajectory(sc, 0, &n);
    (void)index;
    (void)res;
    h->rows = n;
    h->last_height = t && n > 0
                         ? t[(size_t)(n - 1) * WS_TRAJ_NCOLS + WS_TRAJ_HEIGHT]
                         : NAN;
    return h->fail;
}

static void on_done_hook(void **state)
{
    ws_aircraft ac;
    ws_wind *w = make_wind();
    ws_sweep_job jobs[3];
    ws_scenario_results r[3];
    ws_status s[3];
    hook_data hd[3];
    int i;
    (void)state;
    ws_assert_ok(ws_aircraft_builtin("PA", &ac, NULL));
    memset(hd, 0, sizeof hd);
    for (i = 0; i < 3; i++) {
        short_job(&jobs[i], &ac, w, 10.0 + 100.0 * i, 60.0);
        jobs[i].user_data = &hd[i];
    }
    hd[1].fail = 1;
    ws_assert_ok(ws_sweep_run(jobs, 3, 2, hook, r, s, NULL, NULL));
    assert_int_equal(s[0], WS_OK);
    assert_int_equal(s[1], WS_E_CALLBACK);
    assert_int_equal(s[2], WS_OK);
    for (i = 0; i < 3; i++) {
        /* the hook ran with the flight's own trajectory: it starts at
         * 200 m and ends far below it */
        assert_true(hd[i].rows > 10);
        assert_true(hd[i].last_height < 150.0);
    }
    /* a failing hook keeps the (valid) results of its flight */
    assert_true(r[1].outcome != WS_OUTCOME_NONE);
    ws_wind_free(w);
}

static void argument_errors(void **state)
{
    ws_sweep_job j;
    ws_scenario_results r;
    ws_status s;
    ws_error e;
    (void)state;
    ws_sweep_job_init(&j, WS_PHASE_APPROACH);
    assert_int_equal(ws_sweep_run(&j, -1, 1, NULL, &r, &s, NULL, &e),
                     WS_E_RANGE);
    assert_int_equal(e.code, WS_E_RANGE);
    assert_int_equal(ws_sweep_run(NULL, 1, 1, NULL, &r, &s, NULL, &e),
                     WS_E_NULL);
    assert_int_equal(ws_sweep_run(&j, 1, 1, NULL, NULL, &s, NULL, NULL),
                     WS_E_NULL);
    assert_int_equal(ws_sweep_run(&j, 1, 1, NULL, &r, NULL, NULL, NULL),
                     WS_E_NULL);
    /* nothing to do is fine, even with NULL arrays */
    ws_assert_ok(ws_sweep_run(NULL, 0, 4, NULL, NULL, NULL, NULL, NULL));
    assert_true(ws_sweep_default_threads() >= 1);
    /* job_init: struct sizes and the phase's spec defaults */
    assert_int_equal(j.struct_size, sizeof j);
    assert_int_equal(j.spec.struct_size, sizeof j.spec);
    assert_null(j.aircraft);
    assert_null(j.wind);
    ws_sweep_job_init(&j, WS_PHASE_TAKEOFF);
    assert_int_equal(j.spec.phase, WS_PHASE_TAKEOFF);
    ws_sweep_job_init(NULL, 0); /* no-op */
}

/* One wind object shared read-only by every thread: the bundled grid plus
 * the spatial turbulence field plus MIL Dryden turbulence, flown with
 * CVODE where the build has it (each sim owns its SUNDIALS context) and
 * RK4 otherwise.  The results must not depend on the thread count, bit
 * for bit.  Under `make tsan` (ThreadSanitizer) this test is the check
 * that the shared winds and the integrators keep no hidden shared state. */
static void shared_composite_wind_threads(void **state)
{
    ws_aircraft ac;
    ws_grid *g = NULL;
    ws_wind *parts[3] = {NULL, NULL, NULL}, *w = NULL;
    ws_grid_wind_opts o;
    ws_turb_field_params fp;
    ws_turb_params mp;
    ws_sweep_job jobs[3];
    ws_scenario_results r1[3], r2[3];
    ws_status s1[3], s2[3];
    ws_error err;
    int i;
    (void)state;
    ws_assert_ok(ws_aircraft_builtin("PA", &ac, NULL));
    ws_assert_ok(ws_grid_load("data/5AU1847.wsg", &g, &err));
    ws_grid_wind_opts_init(&o);
    o.time_clamp = 1;
    ws_assert_ok(ws_wind_create_grid(g, &o, &parts[0], &err));
    ws_turb_field_params_init(&fp);
    fp.n_modes = 16;            /* keeps the test quick under valgrind */
    ws_assert_ok(ws_turb_field_preset(&fp, WS_TURB_MODERATE, 300.0));
    ws_assert_ok(ws_wind_create_turb_field(&fp, &parts[1], &err));
    ws_turb_params_init(&mp);
    mp.seed = 7;
    ws_assert_ok(ws_wind_create_turb_mil(&mp, &parts[2], &err));
    ws_assert_ok(ws_wind_create_sum((const ws_wind *const *)parts, 3, &w,
                                    &err));
    for (i = 0; i < 3; i++) {
        ws_sweep_job_init(&jobs[i], WS_PHASE_APPROACH);
        ws_assert_ok(ws_path_preset("AB", WS_PHASE_APPROACH, &jobs[i].spec.path));
        jobs[i].spec.start_height_m = 120.0 + 30.0 * i;
        jobs[i].spec.dt_s = 0.1;
        jobs[i].spec.classify = 0;
        jobs[i].spec.go_around = 0;
        if (ws_has_feature(WS_FEATURE_CVODE))
            jobs[i].spec.sim.integrator = WS_INTEG_CVODE;
        jobs[i].aircraft = &ac;
        jobs[i].wind = w;
    }
    memset(r1, 0xAB, sizeof r1);
    memset(r2, 0x5C, sizeof r2);
    ws_assert_ok(ws_sweep_run(jobs, 3, 1, NULL, r1, s1, NULL, NULL));
    ws_assert_ok(ws_sweep_run(jobs, 3, 2, NULL, r2, s2, NULL, NULL));
    for (i = 0; i < 3; i++) {
        assert_int_equal(s1[i], WS_OK);
        assert_int_equal(s2[i], WS_OK);
        assert_true(r1[i].outcome != WS_OUTCOME_NONE
                    && r1[i].outcome != WS_OUTCOME_FAILED);
        print_message("job %d: outcome %d, dZ100 %.3f m, dY100 %.3f m\n", i,
                      (int)r1[i].outcome, r1[i].dZ100_m, r1[i].dY100_m);
        assert_memory_equal(&r1[i], &r2[i], sizeof r1[i]);
    }
    assert_true(memcmp(&r1[0], &r1[2], sizeof r1[0]) != 0);
    ws_wind_free(w);
    for (i = 0; i < 3; i++)
        ws_wind_free(parts[i]);
    ws_grid_free(g);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(one_vs_two_threads_bit_identical),
        cmocka_unit_test(job_equals_solo_run),
        cmocka_unit_test(bad_jobs_do_not_disturb_others),
        cmocka_unit_test(failed_flight_keeps_its_reason),
        cmocka_unit_test(on_done_hook),
        cmocka_unit_test(argument_errors),
        cmocka_unit_test(shared_composite_wind_threads),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
