/*
 * test_study.c -- invariants of the Chapter V studies (tools/ws-study.c)
 * checked on an analytic field where the answer is known without the
 * code's own output:
 *   - wagon wheel: for an AXISYMMETRIC microburst in calm air, spokes
 *     through the centre at headings 0, 90, 180, 270 deg are the same
 *     flight rotated, so every window value and cell standard deviation
 *     agrees across spokes (to rounding);
 *   - "twice the gradients" (gradient_scale 2, Fig. 5.22) doubles the
 *     gradients the aircraft meets (their cell SDs, Fig. 5.25) and, since
 *     the aircraft then feels twice the rate of change of the wind
 *     (Eq. 2.6), its airspeed and sink-rate excursions grow.
 *   - the ws-study tool (run as a program, like test_cli): the CSV it writes
 *     is byte-identical at 1 and 2 threads, has one row per flight of the
 *     study with classes from the defined set, and bad usage exits 2.
 * Short flights (start 250 m, dt 0.1 s) keep it fast under valgrind (the
 * tool runs outside valgrind, as a child process).
 */
#define _POSIX_C_SOURCE 200809L

#include "test_util.h"

#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

static char g_tool[512];

#define DEG (3.14159265358979323846 / 180.0)

static ws_wind *axisymmetric_cell(void)
{
    ws_microburst_cell c;
    ws_wind *w = NULL;
    ws_microburst_cell_init(&c, WS_MB_OSEGUERA_BOWLES);
    ws_jaws_ned_from_dissertation(5250.0, 5850.0, c.center_ned_m);
    c.peak_outflow_mps = 10.0;
    c.radius_m = 800.0;
    ws_assert_ok(ws_wind_create_microburst(&c, 1, NULL, &w, NULL));
    return w;
}

static void spoke(ws_sweep_job *j, const ws_aircraft *ac, const ws_wind *w,
                  double heading_deg, double gradient_scale)
{
    ws_sweep_job_init(j, WS_PHASE_APPROACH);
    j->spec.path.x0_m = 5250.0;
    j->spec.path.y0_m = 5850.0;
    j->spec.path.heading_rad = heading_deg * DEG;
    j->spec.path.z0_m = 90.0;
    j->spec.start_height_m = 250.0;
    j->spec.dt_s = 0.1;
    j->spec.classify = 0;
    j->spec.go_around = 0;
    j->spec.sim.gradient_scale = gradient_scale;
    j->aircraft = ac;
    j->wind = w;
}

static void near_rel(double a, double b, const char *what, int k)
{
    if (isnan(a) && isnan(b))
        return;
    if (!(fabs(a - b) <= 1e-7 + 1e-5 * fabs(b)))
        fail_msg("spoke %d: %s = %.12g differs from spoke 0's %.12g", k,
                 what, a, b);
}

static void wagon_wheel_spokes_symmetric(void **state)
{
    ws_aircraft ac;
    ws_wind *w = axisymmetric_cell();
    ws_sweep_job jobs[4];
    ws_scenario_results r[4];
    ws_status s[4];
    int k;
    (void)state;
    ws_assert_ok(ws_aircraft_builtin("PA", &ac, NULL));
    for (k = 0; k < 4; k++)
        spoke(&jobs[k], &ac, w, 90.0 * k, 1.0);
    ws_assert_ok(ws_sweep_run(jobs, 4, 2, NULL, r, s, NULL, NULL));
    for (k = 0; k < 4; k++)
        assert_int_equal(s[k], WS_OK);
    /* the flights did meet the cell */
    assert_true(r[0].cell.n_frames > 100);
    assert_true(r[0].cell.dWx_dx_ps > 1e-4);
    for (k = 1; k < 4; k++) {
        const ws_scenario_results *a = &r[k], *b = &r[0];
        assert_int_equal(a->outcome, b->outcome);
        assert_int_equal(a->window_reached, b->window_reached);
        near_rel(a->dZ100_m, b->dZ100_m, "dZ100", k);
        near_rel(a->dU100_mps, b->dU100_mps, "dU100", k);
        near_rel(a->max_dz_m, b->max_dz_m, "max_dz", k);
        near_rel(a->min_height_m, b->min_height_m, "min_height", k);
        near_rel(a->cell.theta_rad, b->cell.theta_rad, "SD theta", k);
        near_rel(a->cell.alpha_rad, b->cell.alpha_rad, "SD alpha", k);
        near_rel(a->cell.thrust_ratio, b->cell.thrust_ratio, "SD thrust", k);
        near_rel(a->cell.sink_rate_mps, b->cell.sink_rate_mps, "SD sink", k);
        near_rel(a->cell.dWx_dx_ps, b->cell.dWx_dx_ps, "SD dWx/dx", k);
        near_rel(a->cell.dWz_dz_ps, b->cell.dWz_dz_ps, "SD dWz/dz", k);
        near_rel(a->ns_max_abs_ps2, b->ns_max_abs_ps2, "N_S max", k);
        near_rel(a->ffactor_peak, b->ffactor_peak, "F peak", k);
        /* the lateral motion stays zero-ish on every spoke alike: no
         * spoke may roll more than another by more than rounding */
        if (!(fabs(a->cell.phi_rad - b->cell.phi_rad) <= 1e-6))
            fail_msg("spoke %d: SD phi %.3g vs %.3g", k, a->cell.phi_rad,
                     b->cell.phi_rad);
    }
    ws_wind_free(w);
}

static void twice_the_gradients_ordering(void **state)
{
    ws_aircraft ac;
    ws_wind *w = axisymmetric_cell();
    ws_sweep_job jobs[2];
    ws_scenario_results r[2];
    ws_status s[2];
    double ratio;
    (void)state;
    ws_assert_ok(ws_aircraft_builtin("PA", &ac, NULL));
    spoke(&jobs[0], &ac, w, 30.0, 1.0);
    spoke(&jobs[1], &ac, w, 30.0, 2.0);
    ws_assert_ok(ws_sweep_run(jobs, 2, 2, NULL, r, s, NULL, NULL));
    assert_int_equal(s[0], WS_OK);
    assert_int_equal(s[1], WS_OK);
    /* the gradients met are doubled up to the change of the trajectory */
    ratio = r[1].cell.dWx_dx_ps / r[0].cell.dWx_dx_ps;
    if (!(ratio > 1.6 && ratio < 2.4))
        fail_msg("SD dWx/dx ratio twice/once = %.3f", ratio);
    ratio = r[1].cell.dWz_dx_ps / r[0].cell.dWz_dx_ps;
    if (!(ratio > 1.6 && ratio < 2.4))
        fail_msg("SD dWz/dx ratio twice/once = %.3f", ratio);
    /* twice the felt shear: larger excursions from trim */
    assert_true(r[1].cell.sink_rate_mps > r[0].cell.sink_rate_mps);
    assert_true(r[1].cell.alpha_rad > r[0].cell.alpha_rad);
    assert_true(r[1].max_dz_m > r[0].max_dz_m);
    ws_wind_free(w);
}

/* exit status of the tool with args (output discarded) */
static int run_tool(const char *args)
{
    char cmd[2048];
    int st;
    snprintf(cmd, sizeof cmd, "'%s' %s >/dev/null 2>&1", g_tool, args);
    st = system(cmd);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

/* NAME in directories D1 and D2: present and the same bytes; returns
 * D1's copy (NUL-terminated, caller frees). */
static char *same_file_in_both(const char *d1, const char *d2,
                               const char *name)
{
    char p1[128], p2[128];
    size_t n1 = 0, n2 = 0;
    char *a, *b;
    snprintf(p1, sizeof p1, "%s/%s", d1, name);
    snprintf(p2, sizeof p2, "%s/%s", d2, name);
    a = ws_test_slurp(p1, &n1);
    b = ws_test_slurp(p2, &n2);
    assert_non_null(a);
    assert_non_null(b);
    assert_int_equal(n1, n2);
    assert_memory_equal(a, b, n1);
    free(b);
    return a;
}

static void tool_csv_deterministic_and_complete(void **state)
{
    char d1[64], d2[64], args[512];
    char *a, *line;
    int rows = 0;
    static const char *paths[4] = {"AB", "YZ", "CD", "GH"};
    (void)state;
    snprintf(d1, sizeof d1, "/tmp/ws_test_study_%ld_1", (long)getpid());
    snprintf(d2, sizeof d2, "/tmp/ws_test_study_%ld_2", (long)getpid());
    snprintf(args, sizeof args, "-j 1 --dt 0.1 -o %s table51", d1);
    assert_int_equal(run_tool(args), 0);
    snprintf(args, sizeof args, "-j 2 --dt 0.1 -o %s table51", d2);
    assert_int_equal(run_tool(args), 0);
    a = same_file_in_both(d1, d2, "table51.csv");
    /* header + one row per Table 5.1 path, in order, with a defined class */
    line = strtok(a, "\n");
    assert_non_null(line);
    assert_non_null(strstr(line, "severity"));
    while ((line = strtok(NULL, "\n")) != NULL) {
        char want[16];
        assert_true(rows < 4);
        snprintf(want, sizeof want, "table51,%s,", paths[rows]);
        assert_true(strncmp(line, want, strlen(want)) == 0);
        assert_true(strstr(line, ",light,") || strstr(line, ",moderate,") ||
                    strstr(line, ",moderate (20 deg go-around),") ||
                    strstr(line, ",severe,"));
        rows++;
    }
    assert_int_equal(rows, 4);
    free(a);
    /* run.txt: the same bytes at 1 and 2 threads; names the options, the
     * files and the synthetic field */
    a = same_file_in_both(d1, d2, "run.txt");
    assert_non_null(strstr(a, "THE WIND FIELD IS SYNTHETIC"));
    assert_non_null(strstr(a, "\nstudies: table51\n"));
    assert_non_null(strstr(a, "\ndt_s: 0.1\n"));
    {
        char want[96];
        snprintf(want, sizeof want, "\nkernels: grid interpolation %s, "
                 "spatial turbulence %s\n",
                 ws_has_feature(WS_FEATURE_AVX2_GRID) ? "AVX2+FMA" : "baseline",
                 ws_has_feature(WS_FEATURE_AVX2_TURB) ? "AVX2+FMA" : "baseline");
        assert_non_null(strstr(a, want));
    }
    assert_non_null(strstr(a, "5AU1847.wsg "));
    {   /* the hash is of the file's bytes (recomputed here) */
        size_t nb = 0, k;
        unsigned long long h = 14695981039346656037ULL;
        char want[80];
        unsigned char *g = (unsigned char *)ws_test_slurp("data/5AU1847.wsg",
                                                          &nb);
        assert_non_null(g);
        for (k = 0; k < nb; k++) {
            h ^= g[k];
            h *= 1099511628211ULL;
        }
        free(g);
        snprintf(want, sizeof want, "%lu bytes  fnv1a64 %016llx\n",
                 (unsigned long)nb, h);
        assert_non_null(strstr(a, want));
    }
    assert_non_null(strstr(a, "\nflights: 4 flown, 0 failed\n"));
    assert_non_null(strstr(a, "\nfiles: table51.csv table51_traj.csv\n"));
    assert_null(strstr(a, "DIAGNOSTIC"));
    free(a);
    snprintf(args, sizeof args, "rm -rf '%s' '%s'", d1, d2);
    assert_int_equal(system(args), 0);
}

/* A study named twice, or implied twice ("ns" within "cases"), flies
 * once: the flight count is the set's, and run.txt lists each file once
 * (it listed time.csv twice, and flew the flights twice). */
static void tool_study_set_once(void **state)
{
    char d[64], args[512], p[128];
    char *a;
    size_t n = 0;
    (void)state;
    snprintf(d, sizeof d, "/tmp/ws_test_study_set_%ld", (long)getpid());
    snprintf(args, sizeof args, "-j 1 --dt 0.1 -o %s time table51 time", d);
    assert_int_equal(run_tool(args), 0);
    snprintf(p, sizeof p, "%s/run.txt", d);
    a = ws_test_slurp(p, &n);
    assert_non_null(a);
    assert_non_null(strstr(a, "\nstudies: time table51 time\n"));
    assert_non_null(strstr(a, "\nflights: 9 flown, 0 failed\n"));  /* 5 + 4 */
    assert_non_null(strstr(a, "\nfiles: table51.csv table51_traj.csv "
                               "time.csv time_traj.csv\n"));
    free(a);
    snprintf(args, sizeof args, "-j 1 --dt 0.1 -o %s ns cases ns", d);
    assert_int_equal(run_tool(args), 0);
    a = ws_test_slurp(p, &n);
    assert_non_null(a);
    assert_non_null(strstr(a, "\nflights: 220 flown, 0 failed\n"));
    assert_non_null(strstr(a, "\nfiles: ns.csv cases.csv\n"));
    free(a);
    snprintf(args, sizeof args, "rm -rf '%s'", d);
    assert_int_equal(system(args), 0);
}

/* --rotation: half-curl is the default bit for bit; spanwise and none
 * fly differently (table51's SYNTHETIC paths have lateral shear). */
static void tool_rotation_option(void **state)
{
    static const char *const opt[4] = {"", "--rotation half-curl",
                                       "--rotation spanwise",
                                       "--rotation none"};
    char d[4][64], args[512], p[128];
    char *csv[4];
    size_t n[4];
    int k;
    (void)state;
    for (k = 0; k < 4; k++) {
        snprintf(d[k], sizeof d[k], "/tmp/ws_test_study_rot_%ld_%d",
                 (long)getpid(), k);
        snprintf(args, sizeof args, "-j 1 --dt 0.1 %s -o %s table51", opt[k],
                 d[k]);
        assert_int_equal(run_tool(args), 0);
        snprintf(p, sizeof p, "%s/table51.csv", d[k]);
        csv[k] = ws_test_slurp(p, &n[k]);
        assert_non_null(csv[k]);
    }
    assert_true(n[0] == n[1] && memcmp(csv[0], csv[1], n[0]) == 0);
    assert_false(n[0] == n[2] && memcmp(csv[0], csv[2], n[0]) == 0);
    assert_false(n[0] == n[3] && memcmp(csv[0], csv[3], n[0]) == 0);
    assert_false(n[2] == n[3] && memcmp(csv[2], csv[3], n[2]) == 0);
    for (k = 0; k < 4; k++) {
        free(csv[k]);
        snprintf(args, sizeof args, "rm -rf '%s'", d[k]);
        assert_int_equal(system(args), 0);
    }
    assert_int_equal(run_tool("--rotation curl table51"), 2);
    assert_int_equal(run_tool("table51 --rotation"), 2);
}

/* -o DIR is created with its parents (the default build/study is not) */
static void tool_creates_nested_outdir(void **state)
{
    char d[96], args[512], p[160];
    FILE *f;
    (void)state;
    snprintf(d, sizeof d, "/tmp/ws_test_study_nest_%ld", (long)getpid());
    snprintf(args, sizeof args, "-j 1 --dt 0.1 -o %s/a/b table51", d);
    assert_int_equal(run_tool(args), 0);
    snprintf(p, sizeof p, "%s/a/b/table51.csv", d);
    f = fopen(p, "r");
    assert_non_null(f);
    fclose(f);
    snprintf(args, sizeof args, "rm -rf '%s'", d);
    assert_int_equal(system(args), 0);
}

static void tool_usage_errors(void **state)
{
    (void)state;
    /* a month of CPU (--seeds 1000 --dt 1e-4 turb) is refused before
     * anything is loaded or flown, unless --long */
    assert_int_equal(run_tool("--seeds 1000 --dt 1e-4 turb"), 2);
    assert_int_equal(run_tool("--dt 1e-4 full"), 2);
    {   /* --long is an option like the others (a run under the budget is
         * not changed by it) */
        char args[200];
        snprintf(args, sizeof args, "--long -j 1 --dt 0.1 -o "
                 "/tmp/ws_test_study_long_%ld table51", (long)getpid());
        assert_int_equal(run_tool(args), 0);
        snprintf(args, sizeof args, "rm -rf /tmp/ws_test_study_long_%ld",
                 (long)getpid());
        assert_int_equal(system(args), 0);
    }
    assert_int_equal(run_tool(""), 2);
    assert_int_equal(run_tool("-o /tmp nosuchstudy"), 2);
    assert_int_equal(run_tool("--seeds 0 turb"), 2);
    assert_int_equal(run_tool("--bogus all"), 2);
    /* a missing data directory is a clean failure, not a crash */
    assert_int_equal(run_tool("-o /tmp -d /nonexistent table51"), 1);
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(wagon_wheel_spokes_symmetric),
        cmocka_unit_test(twice_the_gradients_ordering),
        cmocka_unit_test(tool_csv_deterministic_and_complete),
        cmocka_unit_test(tool_rotation_option),
        cmocka_unit_test(tool_study_set_once),
        cmocka_unit_test(tool_creates_nested_outdir),
        cmocka_unit_test(tool_usage_errors),
    };
    /* $(BUILD)/tests/test_study -> $(BUILD)/bin/ws-study */
    const char *slash = argc > 0 ? strrchr(argv[0], '/') : NULL;
    if (slash)
        snprintf(g_tool, sizeof g_tool, "%.*s/../bin/ws-study",
                 (int)(slash - argv[0]), argv[0]);
    else
        snprintf(g_tool, sizeof g_tool, "../bin/ws-study");
    if (access(g_tool, X_OK) != 0) {
        fprintf(stderr, "test_study: %s not found (make tools)\n", g_tool);
        return 1;
    }
    return cmocka_run_group_tests(tests, NULL, NULL);
}
