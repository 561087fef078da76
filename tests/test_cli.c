/*
 * test_cli.c -- the command line tools (tools/ws-grid.c, ws-fly.c,
 * ws-study.c), run as programs: outputs, messages and exit codes.  The
 * tools are found next to this test, $(BUILD)/bin/ws-grid etc. for
 * $(BUILD)/tests/test_cli (make test-c builds the tools first); the test
 * runs from the repository root (data/, tests/data/).
 *
 * The input grid is made here through the library (linear fields, as in
 * tests/data/pydda_like.cdl), so expected CSV values and ranges come from
 * the formulas.  NetCDF conversions run when the build has NetCDF; the
 * fixture conversion also needs ncgen.
 */
#define _POSIX_C_SOURCE 200809L

#include "test_util.h"

#include <stdlib.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

static char g_tool[1100];
static char g_bin[1024]; /* $(BUILD)/bin, absolute */
static char g_dir[128];
static char g_wsg[256]; /* the linear grid, f32 */

static double lin_u(double x, double y, double z, double t)
{
    return 5 + 0.002 * x - 0.001 * y + 0.004 * z - 0.01 * t;
}
static double lin_v(double x, double y, double z, double t)
{
    return -3 + 0.001 * x + 0.003 * y - 0.002 * z + 0.005 * t;
}
static double lin_w(double x, double y, double z, double t)
{
    return 0.5 - 0.0005 * x + 0.0002 * y - 0.003 * z + 0.001 * t;
}
static double lin_dbz(double x, double y, double z, double t)
{
    return 20 + 0.01 * x + 0.005 * y - 0.02 * z + 0.05 * t;
}
typedef double (*lin_fn)(double, double, double, double);
static const lin_fn LIN[4] = {lin_u, lin_v, lin_w, lin_dbz};

enum { NX = 5, NY = 4, NZ = 3, NT = 2, NPTS = NX * NY * NZ };
static const double X0 = -1000, Y0 = 0, Z0 = 0, DX = 500, DY = 500,
                    DZ = 250, T1 = 120;

/* Output of one run (stdout and stderr together) and its exit status. */
typedef struct run_out {
    char text[65536];
    int status;
} run_out;

static run_out g_out;

/* Run a shell command line; its stdout (the command's redirections
 * decide what reaches it) goes to g_out.text, the rest is drained. */
static int run_sh(const char *cmd)
{
    FILE *p;
    size_t n = 0, got;
    char sink[4096];
    int st;
    p = popen(cmd, "r");
    assert_non_null(p);
    while ((got = fread(g_out.text + n, 1, sizeof g_out.text - 1 - n, p)) > 0)
        n += got;
    while (fread(sink, 1, sizeof sink, p) > 0)
        ;
    g_out.text[n] = '\0';
    st = pclose(p);
    g_out.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    return g_out.status;
}

/* pre (shell commands before, or ""), $(BUILD)/bin/name args, then redir
 * ("2>&1": both streams; "2>&1 >/dev/null": stderr only; ...). */
static int run_tool(const char *pre, const char *name, const char *args,
                    const char *redir)
{
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "%s'%s/%s' %s %s", pre, g_bin, name, args,
             redir);
    return run_sh(cmd);
}

static int run(const char *args)
{
    return run_tool("", "ws-grid", args, "2>&1");
}

/* name args (stdout and stderr together): status and a part of the
 * output (NULL: any). */
static void expect_tool(const char *name, const char *args, int status,
                        const char *part)
{
    int st = run_tool("", name, args, "2>&1");
    if (st != status)
        fail_msg("%s %s: exit %d, expected %d; output:\n%.3000s", name, args,
                 st, status, g_out.text);
    if (part && !strstr(g_out.text, part))
        fail_msg("%s %s: output lacks '%s':\n%.3000s", name, args, part,
                 g_out.text);
}

static void expect_lacks(const char *part)
{
    if (strstr(g_out.text, part))
        fail_msg("output has '%s':\n%.3000s", part, g_out.text);
}

static int exists(const char *path)
{
    struct stat sb;
    return stat(path, &sb) == 0;
}

static void expect_run(const char *args, int status, const char *part)
{
    int st = run(args);
    if (st != status)
        fail_msg("ws-grid %s: exit %d, expected %d; output:\n%s", args, st,
                 status, g_out.text);
    if (part && !strstr(g_out.text, part))
        fail_msg("ws-grid %s: output lacks '%s':\n%s", args, part,
                 g_out.text);
}

/* The value on the line of `info` output that starts with key. */
static const char *info_field(const char *key)
{
    static char line[256];
    const char *p = g_out.text;
    size_t lk = strlen(key);
    while (p && *p) {
        const char *nl = strchr(p, '\n');
        size_t len = nl ? (size_t)(nl - p) : strlen(p);
        if (len > lk && !strncmp(p, key, lk) && p[lk] == ' ') {
            if (len >= sizeof line)
                len = sizeof line - 1;
            memcpy(line, p + lk, len - lk);
            line[len - lk] = '\0';
            return line + strspn(line, " "); /* value, aligned by spaces */
        }
        p = nl ? nl + 1 : NULL;
    }
    fail_msg("info output has no '%s' line:\n%s", key, g_out.text);
    return "";
}

/* Parse the CSV of a slice: check the header, then every row's value
 * against expect(x, y, z) within tol; returns the row count. */
static int check_csv(const char *header, double (*expect)(double, double,
                                                          double),
                     double tol)
{
    const char *p = g_out.text;
    int rows = 0;
    if (strncmp(p, header, strlen(header)) != 0)
        fail_msg("CSV header is not '%s':\n%s", header, p);
    p = strchr(p, '\n');
    while (p && p[1]) {
        double x, y, z, v;
        p++;
        if (sscanf(p, "%lf,%lf,%lf,%lf", &x, &y, &z, &v) != 4)
            fail_msg("bad CSV row: %.60s", p);
        ws_assert_near(v, expect(x, y, z), tol, 0);
        rows++;
        p = strchr(p, '\n');
    }
    return rows;
}

static double t_now; /* snapshot time for the expectations below */
static double e_u(double x, double y, double z) { return lin_u(x, y, z, t_now); }
static double e_w(double x, double y, double z) { return lin_w(x, y, z, t_now); }
static double e_dbz(double x, double y, double z)
{
    return lin_dbz(x, y, z, t_now);
}
static double e_speed(double x, double y, double z)
{
    return hypot(lin_u(x, y, z, t_now), lin_v(x, y, z, t_now));
}

static int make_linear_grid(const char *path)
{
    ws_grid_desc d;
    ws_grid *g = NULL;
    const double times[NT] = {0, T1};
    float vals[NPTS];
    int it, var, ix, iy, iz;
    ws_grid_desc_init(&d);
    d.nx = NX;
    d.ny = NY;
    d.nz = NZ;
    d.nt = NT;
    d.origin_m[0] = X0;
    d.origin_m[1] = Y0;
    d.origin_m[2] = Z0;
    d.spacing_m[0] = DX;
    d.spacing_m[1] = DY;
    d.spacing_m[2] = DZ;
    d.has_reflectivity = 1;
    strcpy(d.name, "linear test grid");
    if (ws_grid_create(&d, times, &g, NULL) != WS_OK)
        return -1;
    for (it = 0; it < NT; it++)
        for (var = 0; var < 4; var++) {
            for (iz = 0; iz < NZ; iz++)
                for (iy = 0; iy < NY; iy++)
                    for (ix = 0; ix < NX; ix++)
                        vals[ix + NX * (iy + NY * iz)] = (float)LIN[var](
                            X0 + ix * DX, Y0 + iy * DY, Z0 + iz * DZ,
                            it * T1);
            ws_grid_set_var(g, var, it, vals);
        }
    it = ws_grid_save(g, path, NULL) == WS_OK ? 0 : -1;
    ws_grid_free(g);
    return it;
}

static int setup(void **state)
{
    (void)state;
    snprintf(g_dir, sizeof g_dir, "/tmp/ws_test_cli_%ld", (long)getpid());
    mkdir(g_dir, 0700);
    snprintf(g_wsg, sizeof g_wsg, "%s/linear.wsg", g_dir);
    return make_linear_grid(g_wsg);
}

static int teardown(void **state)
{
    char cmd[200];
    (void)state;
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", g_dir);
    return system(cmd) == 0 ? 0 : -1;
}

/* ---- tests ---------------------------------------------------------------- */

static void test_usage(void **state)
{
    (void)state;
    expect_run("", 2, "usage: ws-grid");
    expect_run("frobnicate", 2, "unknown command 'frobnicate'");
    expect_run("--help", 0, "slice FILE");
    expect_run("info", 2, "usage:");
    /* help anywhere, but an option's value is not a request for help */
    expect_run("info --help", 0, "slice FILE");
    expect_run("slice nofile.wsg --z 300 -h", 0, "slice FILE");
    expect_run("slice nofile.wsg --var -h --z 300", 2, "(got '-h')");
    expect_run("convert onlyone.wsg", 2, "convert needs IN and OUT");
}

/* A grid's name is the file's bytes: info prints control characters and
 * backslashes escaped, never raw to the terminal. */
static void test_info_name_escaped(void **state)
{
    ws_grid_desc d;
    ws_grid *g = NULL;
    const double t0 = 0.0;
    char path[300], args[400];
    (void)state;
    ws_grid_desc_init(&d);
    d.nx = d.ny = d.nz = 2;
    d.nt = 1;
    d.spacing_m[0] = d.spacing_m[1] = d.spacing_m[2] = 100.0;
    strcpy(d.name, "evil\033[2J\\name\t");
    ws_assert_ok(ws_grid_create(&d, &t0, &g, NULL));
    snprintf(path, sizeof path, "%s/evil.wsg", g_dir);
    ws_assert_ok(ws_grid_save(g, path, NULL));
    ws_grid_free(g);
    snprintf(args, sizeof args, "info '%s'", path);
    expect_run(args, 0, "name       evil\\x1b[2J\\x5cname\\x09\n");
    assert_null(strchr(g_out.text, '\033'));
}

static void test_info(void **state)
{
    char args[400];
    double lo, hi, lo_e = HUGE_VAL, hi_e = -HUGE_VAL;
    int ix, iy, iz, it;
    (void)state;
    snprintf(args, sizeof args, "info '%s'", g_wsg);
    expect_run(args, 0, "checksum ok");
    assert_string_equal(info_field("dims"),
                        "nx 5  ny 4  nz 3  nt 2  (60 nodes)");
    assert_string_equal(info_field("spacing_m"), "dx 500  dy 500  dz 250");
    assert_non_null(strstr(info_field("origin_m"), "x -1000  y 0  z 0"));
    assert_string_equal(info_field("times_s"), "0 120");
    assert_string_equal(info_field("storage"), "f32");
    assert_string_equal(info_field("name"), "linear test grid");
    /* u range: the formula's extremes over the nodes and both times. */
    for (it = 0; it < NT; it++)
        for (iz = 0; iz < NZ; iz++)
            for (iy = 0; iy < NY; iy++)
                for (ix = 0; ix < NX; ix++) {
                    double u = (float)lin_u(X0 + ix * DX, Y0 + iy * DY,
                                            Z0 + iz * DZ, it * T1);
                    if (u < lo_e) lo_e = u;
                    if (u > hi_e) hi_e = u;
                }
    assert_int_equal(sscanf(info_field("u"), "%lf %lf", &lo, &hi), 2);
    ws_assert_near(lo, lo_e, 1e-6, 1e-6);
    ws_assert_near(hi, hi_e, 1e-6, 1e-6);
    expect_run("info /nonexistent/none.wsg", 1, "/nonexistent/none.wsg");
    expect_run("info notagrid.txt", 1, "unknown file type");
    /* A corrupt file: the library's message, exit 1. */
    {
        char buf[100], path[300];
        FILE *in = fopen(g_wsg, "rb"), *out;
        assert_non_null(in);
        assert_int_equal(fread(buf, 1, sizeof buf, in), sizeof buf);
        fclose(in);
        snprintf(path, sizeof path, "%s/short.wsg", g_dir);
        out = fopen(path, "wb");
        assert_non_null(out);
        assert_int_equal(fwrite(buf, 1, sizeof buf, out), sizeof buf);
        fclose(out);
    }
    snprintf(args, sizeof args, "info '%s/short.wsg'", g_dir);
    assert_int_equal(run(args), 1);
    assert_non_null(strstr(g_out.text, "short.wsg"));
}

static void test_slice(void **state)
{
    char args[400];
    (void)state;
    /* Horizontal plane between levels (z = 125 m), snapshot 1. */
    t_now = T1;
    snprintf(args, sizeof args, "slice '%s' --z 125 --time 1 --var u",
             g_wsg);
    expect_run(args, 0, NULL);
    assert_int_equal(check_csv("x_m,y_m,z_m,u_mps\n", e_u, 2e-5), NX * NY);
    /* Vertical plane x = 250 m (between columns), w, snapshot 0. */
    t_now = 0;
    snprintf(args, sizeof args, "slice '%s' --x 250 --var w", g_wsg);
    expect_run(args, 0, NULL);
    assert_int_equal(check_csv("x_m,y_m,z_m,w_mps\n", e_w, 2e-5), NY * NZ);
    /* y = 1500 m (the last plane), reflectivity. */
    snprintf(args, sizeof args, "slice '%s' --y 1500 --var dbz", g_wsg);
    expect_run(args, 0, NULL);
    assert_int_equal(check_csv("x_m,y_m,z_m,dbz\n", e_dbz, 2e-4), NX * NZ);
    /* Default variable: horizontal speed at a node plane (no
     * interpolation, so exact up to float rounding). */
    snprintf(args, sizeof args, "slice '%s' --z 250", g_wsg);
    expect_run(args, 0, NULL);
    assert_int_equal(check_csv("x_m,y_m,z_m,speed_mps\n", e_speed, 2e-5),
                     NX * NY);
    /* Errors. */
    snprintf(args, sizeof args, "slice '%s' --z 600", g_wsg);
    expect_run(args, 1, "outside the grid");
    snprintf(args, sizeof args, "slice '%s' --z -1", g_wsg);
    expect_run(args, 1, "outside the grid");
    snprintf(args, sizeof args, "slice '%s' --z 100 --time 2", g_wsg);
    expect_run(args, 1, "2 snapshot(s)");
    snprintf(args, sizeof args, "slice '%s' --z 100 --var q", g_wsg);
    expect_run(args, 2, "--var needs");
    snprintf(args, sizeof args, "slice '%s'", g_wsg);
    expect_run(args, 2, "one of --x, --y, --z");
    snprintf(args, sizeof args, "slice '%s' --x 0 --z 0", g_wsg);
    expect_run(args, 2, "one of --x, --y, --z");
    snprintf(args, sizeof args, "slice '%s' --z abc", g_wsg);
    expect_run(args, 2, "position in metres");
}

static void test_convert_storage(void **state)
{
    char args[1024], q[300];
    ws_grid *a = NULL, *b = NULL;
    float va[NPTS], vb[NPTS];
    int i;
    double maxerr = 0;
    (void)state;
    snprintf(q, sizeof q, "%s/q16.wsg", g_dir);
    snprintf(args, sizeof args, "convert '%s' '%s' --storage q16", g_wsg, q);
    expect_run(args, 0, NULL);
    snprintf(args, sizeof args, "info '%s'", q);
    expect_run(args, 0, "checksum ok");
    assert_string_equal(info_field("storage"), "q16");
    /* Q16 is lossy within half a quantum of the snapshot's range. */
    ws_assert_ok(ws_grid_load(g_wsg, &a, NULL));
    ws_assert_ok(ws_grid_load(q, &b, NULL));
    ws_assert_ok(ws_grid_get_var(a, WS_VAR_U, 0, va));
    ws_assert_ok(ws_grid_get_var(b, WS_VAR_U, 0, vb));
    for (i = 0; i < NPTS; i++)
        if (fabs(va[i] - vb[i]) > maxerr)
            maxerr = fabs(va[i] - vb[i]);
    assert_true(maxerr <= 0.5 * (9.0 - 1.5) / 65535.0 + 1e-6);
    ws_grid_free(a);
    ws_grid_free(b);
    snprintf(args, sizeof args, "convert '%s' '%s/out.txt'", g_wsg, g_dir);
    expect_run(args, 2, "OUT must end in .wsg or .nc");
    snprintf(args, sizeof args, "convert '%s' '%s/x.wsg' --storage f16",
             g_wsg, g_dir);
    expect_run(args, 2, "--storage needs q16 or f32");
}

static void test_convert_netcdf(void **state)
{
    char args[1024], nc[300], back[300];
    ws_grid *a = NULL, *b = NULL;
    float va[NPTS], vb[NPTS];
    int var, it;
    (void)state;
    snprintf(nc, sizeof nc, "%s/linear.nc", g_dir);
    snprintf(back, sizeof back, "%s/back.wsg", g_dir);
    snprintf(args, sizeof args, "convert '%s' '%s'", g_wsg, nc);
    if (!ws_has_feature(WS_FEATURE_NETCDF)) {
        expect_run(args, 1, "without NetCDF");
        return;
    }
    expect_run(args, 0, NULL);
    snprintf(args, sizeof args, "info '%s'", nc);
    expect_run(args, 0, "format     NetCDF");
    snprintf(args, sizeof args, "convert '%s' '%s'", nc, back);
    expect_run(args, 0, NULL);
    ws_assert_ok(ws_grid_load(g_wsg, &a, NULL));
    ws_assert_ok(ws_grid_load(back, &b, NULL));
    for (it = 0; it < NT; it++)
        for (var = 0; var < 4; var++) {
            ws_assert_ok(ws_grid_get_var(a, var, it, va));
            ws_assert_ok(ws_grid_get_var(b, var, it, vb));
            assert_memory_equal(va, vb, sizeof va);
        }
    ws_grid_free(a);
    ws_grid_free(b);
    /* Slicing reads NetCDF directly too. */
    t_now = 0;
    snprintf(args, sizeof args, "slice '%s' --z 375 --var u", nc);
    expect_run(args, 0, NULL);
    assert_int_equal(check_csv("x_m,y_m,z_m,u_mps\n", e_u, 2e-5), NX * NY);
}

/* The PyDDA-like NetCDF fixture through the CLI (needs ncgen). */
static void test_convert_fixture(void **state)
{
    char args[1024], nc[300];
    (void)state;
    if (!ws_has_feature(WS_FEATURE_NETCDF) ||
        system("command -v ncgen >/dev/null 2>&1") != 0) {
        print_message("no NetCDF or no ncgen: skipping the fixture\n");
        skip();
    }
    snprintf(nc, sizeof nc, "%s/pydda_like.nc", g_dir);
    snprintf(args, sizeof args, "ncgen -o '%s' tests/data/pydda_like.cdl",
             nc);
    assert_int_equal(system(args), 0);
    snprintf(args, sizeof args, "info '%s'", nc);
    expect_run(args, 0, "pydda-like synthetic test grid");
    assert_string_equal(info_field("dims"),
                        "nx 5  ny 4  nz 3  nt 2  (60 nodes)");
    snprintf(args, sizeof args, "convert '%s' '%s/pydda_like.wsg'", nc,
             g_dir);
    expect_run(args, 0, NULL);
}

static void test_synth(void **state)
{
    char args[600];
    (void)state;
    snprintf(args, sizeof args, "synth 5AU1845 '%s/s.wsg'", g_dir);
    expect_run(args, 0, NULL);
    snprintf(args, sizeof args, "info '%s/s.wsg'", g_dir);
    expect_run(args, 0, "SYNTHETIC");
    /* The JAWS grid of the issue: 81 x 81 x 9, 150 x 150 x 250 m. */
    assert_non_null(strstr(info_field("dims"), "nx 81  ny 81  nz 9  nt 1"));
    assert_string_equal(info_field("spacing_m"), "dx 150  dy 150  dz 250");
    snprintf(args, sizeof args, "synth 5AU1845 '%s/s32.wsg' --storage f32",
             g_dir);
    expect_run(args, 0, NULL);
    snprintf(args, sizeof args, "info '%s/s32.wsg'", g_dir);
    expect_run(args, 0, NULL);
    assert_string_equal(info_field("storage"), "f32");
    /* an unknown snapshot is a usage error (it was 1): nothing written */
    snprintf(args, sizeof args, "synth 5AU9999 '%s/bad.wsg'", g_dir);
    expect_run(args, 2, "unknown snapshot '5AU9999'");
    assert_non_null(strstr(g_out.text, "usage: ws-grid"));
    snprintf(args, sizeof args, "%s/bad.wsg", g_dir);
    assert_false(exists(args));
    expect_run("synth 5AU1845", 2, "synth needs SNAPSHOT and OUT.wsg");
}


/* ---- ws-grid: synth's OUT extension, as convert's ------------------------ */

static void test_grid_synth_extension(void **state)
{
    char args[600];
    (void)state;
    snprintf(args, sizeof args, "synth 5AU1845 '%s/out.txt'", g_dir);
    expect_run(args, 2, "OUT must end in .wsg or .nc");
    snprintf(args, sizeof args, "%s/out.txt", g_dir);
    assert_false(exists(args));
}

/* ---- stdout that cannot be written is an error (all three tools) -------- */

static void test_stdout_errors(void **state)
{
    char args[600];
    (void)state;
    /* without /dev/full the redirection itself would fail with 1 */
    if (access("/dev/full", W_OK) != 0)
        skip();
    snprintf(args, sizeof args, "slice '%s' --z 125", g_wsg);
    assert_int_equal(run_tool("", "ws-grid", args, "2>&1 >/dev/full"), 1);
    assert_non_null(strstr(g_out.text, "ws-grid: error writing standard "
                                       "output"));
    assert_int_equal(run_tool("", "ws-grid", "--help", "2>&1 >/dev/full"),
                     1);
    assert_non_null(strstr(g_out.text, "error writing standard output"));
    assert_int_equal(run_tool("", "ws-fly", "takeoff", "2>&1 >/dev/full"), 1);
    assert_non_null(strstr(g_out.text, "ws-fly: error writing standard "
                                       "output"));
    assert_int_equal(run_tool("", "ws-fly", "--help", "2>&1 >/dev/full"), 1);
    assert_non_null(strstr(g_out.text, "error writing standard output"));
    snprintf(args, sizeof args, "-d data -o '%s/so' time", g_dir);
    assert_int_equal(run_tool("", "ws-study", args, "2>&1 >/dev/full"), 1);
    assert_non_null(strstr(g_out.text, "ws-study: error writing standard "
                                       "output"));
    assert_int_equal(run_tool("", "ws-study", "--help", "2>&1 >/dev/full"),
                     1);
    assert_non_null(strstr(g_out.text, "error writing standard output"));
}

/* ---- ws-fly ---------------------------------------------------------------- */

/* Numbers are whole, finite and in range; the message names option and
 * value; status 2. */
static void test_fly_strict_numbers(void **state)
{
    static const char *const bad[][2] = {
        {"approach --gradient-scale abc", "'abc' for --gradient-scale"},
        {"approach --rudder-ydot-scale x", "'x' for --rudder-ydot-scale"},
        {"takeoff --rotate-gain q", "'q' for --rotate-gain"},
        {"takeoff --rotate-gain -1", "'-1' for --rotate-gain"},
        {"takeoff --roll-thrust 1.5", "'1.5' for --roll-thrust"},
        {"approach --dt 0.05s", "'0.05s' for --dt"},
        {"approach --dt 0", "'0' for --dt"},
        {"approach --dt 1e999", "'1e999' for --dt"},
        {"approach --time-limit 10x", "'10x' for --time-limit"},
        {"approach --time-limit -5", "'-5' for --time-limit"},
        {"approach --const 1,2,3x", "'1,2,3x' for --const"},
        {"approach --const 1,2", "'1,2' for --const"},
        {"approach --step-gust 10,0,0junk", "'10,0,0junk' for --step-gust"},
        {"approach --step-gust nan,0,0", "'nan,0,0' for --step-gust"},
        /* winds beyond any measured (1e300 used to fly) */
        {"approach --step-gust 0,388.8,0", "'0,388.8,0' for --step-gust"},
        {"approach --const 0,0,-200.5", "'0,0,-200.5' for --const"},
        {"approach --const 1e300,0,0", "each of size at most 200"},
        /* hung in ws_scenario_create before (the library now copes) */
        {"approach --heading 1e15rad", "'1e15rad' for --heading"},
        {"approach --analytic-time 4294968146",
         "'4294968146' for --analytic-time"},
        {"approach --analytic-time 1860", "'1860' for --analytic-time"},
        {"approach --case AB", "'AB' for --case"},
        {"approach --rotation curl", "'curl' for --rotation"},
        {"approach --z0 300feet", "'300feet' for --z0"},
        {"approach --outside wrap --wind data/5AU1847.wsg",
         "'wrap' for --outside"}};
    size_t k;
    (void)state;
    for (k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        expect_tool("ws-fly", bad[k][0], 2, bad[k][1]);
        assert_non_null(strstr(g_out.text, "ws-fly: bad value"));
        expect_lacks("scenario   "); /* nothing was flown */
    }
    /* good values still fly, the wind limits included */
    /* 200 m/s is parsed (the library then finds no trim in it: 1) */
    expect_tool("ws-fly", "approach --time-limit 1 --const 0,-200,0", 1,
                "too strong to fly the path");
    expect_tool("ws-fly", "approach --time-limit 1 --step-gust "
                "-388.76,0,388.76", 0, "outcome    time limit");
    expect_tool("ws-fly", "approach --dt 0.1 --time-limit 2 "
                "--gradient-scale 2 --const 1,2,0", 0, "outcome    time limit");
    expect_tool("ws-fly", "approach --analytic-time 1850 --time-limit 1", 0,
                "from 18:50 MDT");
    /* --rotation wins over --case's preset wherever it stands */
    expect_tool("ws-fly", "approach --rotation spanwise --case C "
                "--time-limit 1 --const 1,2,0", 0, "rotation   spanwise");
}

static void test_fly_help_anywhere(void **state)
{
    (void)state;
    assert_int_equal(run_tool("", "ws-fly", "approach --z0 100 --help",
                              "2>/dev/null"), 0);
    assert_non_null(strstr(g_out.text, "usage: ws-fly"));
    assert_int_equal(run_tool("", "ws-fly", "takeoff -h", "2>/dev/null"), 0);
    assert_non_null(strstr(g_out.text, "usage: ws-fly"));
    /* an option's value is not a request for help */
    expect_tool("ws-fly", "approach --path -h", 2, "unknown path '-h'");
}

/* Conflicting or ignored options are refused (2), before flying. */
static void test_fly_conflicts(void **state)
{
    static const char *const bad[][2] = {
        {"approach --aircraft EJ --aircraft-file data/aircraft/x.txt",
         "--aircraft and --aircraft-file"},
        {"takeoff --glide 3", "--glide applies to approach only"},
        {"takeoff --airspeed 130kt", "--airspeed applies to approach only"},
        {"takeoff --go-around", "--go-around applies to approach only"},
        {"takeoff --no-classify", "--no-classify applies to approach only"},
        {"approach --roll-thrust 0.8", "--roll-thrust applies to takeoff"},
        {"approach --rotate-speed 120kt", "--rotate-speed applies to takeoff"},
        {"approach --rotate-gain 1", "--rotate-gain applies to takeoff"},
        {"approach --outside ambient", "--outside applies to a --wind grid"},
        {"approach --outside error --const 1,0,0",
         "--outside applies to a --wind grid"},
        /* an output name found bad before flying, not after */
        {"approach --csv ''", "--csv needs a file name"},
        {"approach --netcdf ''", "--netcdf needs a file name"},
        /* a misspelt name is a usage error, like an unknown --path */
        {"approach --aircraft B747", "no built-in aircraft 'B747'"},
        /* values the library refuses are reported as the option's */
        {"approach --airspeed -5", "bad value for --airspeed: "
         "spec.airspeed_mps = -5 m/s must be > 0"},
        {"approach --glide 12deg", "bad value for --glide: "
         "spec.glide_slope_rad = 12 deg, outside (0, 10) deg"},
        {"takeoff --rotate-speed 0.5mps", "bad value for --rotate-speed: "
         "need spec.rotate_speed_mps > initial_speed_mps"}};
    size_t k;
    (void)state;
    for (k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        expect_tool("ws-fly", bad[k][0], 2, bad[k][1]);
        expect_lacks("scenario   ");
    }
    {
        char args[700], out[300];
        snprintf(out, sizeof out, "%s/same.out", g_dir);
        snprintf(args, sizeof args, "approach --csv '%s' --netcdf '%s'", out,
                 out);
        expect_tool("ws-fly", args, 2, "name the same file");
        assert_false(exists(out));
        /* spelt differently: the same directory entry all the same */
        snprintf(args, sizeof args, "approach --csv '%s' --netcdf '%s/./"
                 "same.out'", out, g_dir);
        expect_tool("ws-fly", args, 2, "name the same file");
        assert_false(exists(out));
    }
    /* a file that fails to load is not a usage error */
    expect_tool("ws-fly", "approach --aircraft-file /nonexistent/ac.txt", 1,
                "ws-fly: aircraft: ");
    expect_tool("ws-fly", "approach --outside ambient --wind data/5AU1847.wsg "
                "--time-limit 1", 0, "outcome");
}

/* --turbulence adds MIL Dryden turbulence to the wind: the flight
 * changes, the same seed repeats it bit for bit, another seed does not;
 * bad values are usage errors. */
static void test_fly_turbulence(void **state)
{
    static char a1[sizeof g_out.text], a2[sizeof g_out.text];
    (void)state;
    expect_tool("ws-fly", "approach --no-classify --time-limit 40", 0,
                "outcome");
    memcpy(a1, g_out.text, sizeof a1);
    expect_tool("ws-fly", "approach --no-classify --time-limit 40 "
                "--turbulence moderate --turb-height 1968ft", 0,
                "moderate MIL Dryden turbulence");
    memcpy(a2, g_out.text, sizeof a2);
    assert_true(strstr(a2, "at 1968 ft") != NULL);
    /* the turbulence line aside, the flights differ */
    assert_true(strcmp(strstr(a1, "trim"), strstr(a2, "trim")) != 0);
    expect_tool("ws-fly", "approach --no-classify --time-limit 40 "
                "--turbulence moderate --turb-height 1968ft", 0, "outcome");
    assert_string_equal(g_out.text, a2);
    expect_tool("ws-fly", "approach --no-classify --time-limit 40 "
                "--turbulence moderate --turb-height 1968ft --turb-seed 2",
                0, "seed 2");
    assert_true(strcmp(strstr(g_out.text, "outcome"),
                       strstr(a2, "outcome")) != 0);
    expect_tool("ws-fly", "approach --turbulence wild", 2,
                "want light, moderate or severe");
    expect_tool("ws-fly", "approach --turb-seed 3", 2, "need --turbulence");
    expect_tool("ws-fly", "approach --turbulence light --turb-seed 0.5", 2,
                "--turb-seed");
    expect_tool("ws-fly", "approach --turbulence light --turb-height 30km",
                2, "0 .. 80000 ft");
}

/* A flight that ends "failed" (here gradient terms scaled by 10^300
 * overflow once the analytic field's cell is reached) is an error for
 * scripts: exit 1, with the results still printed and the reason on
 * stderr.  An ordinary outcome (ground contact) is 0. */
static void test_fly_failed_flight_exit(void **state)
{
    (void)state;
    expect_tool("ws-fly", "approach --analytic --gradient-scale 1e300 "
                "--no-classify", 1, "outcome    failed");
    assert_non_null(strstr(g_out.text, "ws-fly: a flight failed: "));
    assert_non_null(strstr(g_out.text, "non-finite"));
    expect_tool("ws-fly", "approach --analytic --gradient-scale 1e300 "
                "--no-classify", 1, "F-factor");   /* results printed */
    expect_tool("ws-fly", "approach --step-gust 20,0,0 --no-classify", 0,
                "outcome    ");
    expect_lacks("outcome    failed");
}

/* A takeoff that never lifts off (time limit, too little thrust) has
 * no liftoff, climb or 1 km F-factor: "none", not NaN printed as a
 * result. */
static void test_fly_no_nan_in_results(void **state)
{
    (void)state;
    expect_tool("ws-fly", "takeoff --time-limit 1", 0,
                "liftoff    none (outcome time limit)");
    expect_lacks("nan");
    assert_non_null(strstr(g_out.text, "climb-out  none"));
    assert_non_null(strstr(g_out.text, "1 km mean peak none"));
    expect_tool("ws-fly", "takeoff --roll-thrust 0.3", 0,
                "liftoff    none (outcome no liftoff)");
    expect_lacks("nan");
    expect_tool("ws-fly", "takeoff", 0, "liftoff    5");   /* ~5400 ft */
    expect_lacks("none");
}

/* The CSV / NetCDF output is checked before the flight; a device node or
 * FIFO there is refused, not replaced. */
static void test_fly_output_checked_first(void **state)
{
    char args[600];
    (void)state;
    snprintf(args, sizeof args, "%s/fifo.csv", g_dir);
    remove(args);
    assert_int_equal(mkfifo(args, 0644), 0);
    snprintf(args, sizeof args, "approach --time-limit 2 --csv "
             "'%s/fifo.csv'", g_dir);
    expect_tool("ws-fly", args, 1, "FIFO");
    snprintf(args, sizeof args, "%s/fifo.csv", g_dir);
    {
        struct stat sb;
        assert_int_equal(lstat(args, &sb), 0);
        assert_true(S_ISFIFO(sb.st_mode));
    }
    remove(args);
    snprintf(args, sizeof args, "approach --wind data/5AU1847.wsg --csv "
             "'%s/no/such/dir/ab.csv'", g_dir);
    expect_tool("ws-fly", args, 1, "cannot write");
    expect_lacks("scenario   ");
    snprintf(args, sizeof args, "approach --csv '%s'", g_dir);
    expect_tool("ws-fly", args, 1, "Is a directory");
    expect_lacks("scenario   ");
    if (ws_has_feature(WS_FEATURE_NETCDF)) {
        snprintf(args, sizeof args, "takeoff --netcdf '%s/no/t.nc'", g_dir);
        expect_tool("ws-fly", args, 1, "cannot write");
        expect_lacks("scenario   ");
    }
    /* and a good one is written, with no .tmp left behind */
    snprintf(args, sizeof args, "approach --time-limit 2 --csv '%s/f.csv'",
             g_dir);
    expect_tool("ws-fly", args, 0, "wrote");
    snprintf(args, sizeof args, "%s/f.csv", g_dir);
    assert_true(exists(args));
    snprintf(args, sizeof args, "%s/f.csv.tmp", g_dir);
    assert_false(exists(args));
}

/* A file of the user's named like the tools' temporaries survives: ws-fly
 * used to create and remove "<csv>.tmp" in its output check, ws-study
 * wrote "<name>.tmp" with "w" (the library's writers were fixed the same
 * way, tests/test_file.c). */
static void test_tools_keep_user_tmp_files(void **state)
{
    char args[600], p[400], q[400];
    (void)state;
    snprintf(p, sizeof p, "%s/mine.csv.tmp", g_dir);
    ws_test_put_text(p, "my notes");
    snprintf(args, sizeof args, "approach --time-limit 2 --csv '%s/mine.csv'",
             g_dir);
    expect_tool("ws-fly", args, 0, "wrote");
    assert_true(ws_test_has_text(p, "my notes"));
    snprintf(q, sizeof q, "%s/mine.csv.1.tmp", g_dir);
    assert_false(exists(q));
    snprintf(q, sizeof q, "%s/mine.csv", g_dir);
    assert_true(exists(q));
    /* ws-study: its table file, and its directory probe */
    snprintf(q, sizeof q, "%s/keep", g_dir);
    mkdir(q, 0700);
    snprintf(p, sizeof p, "%s/keep/time.csv.tmp", g_dir);
    ws_test_put_text(p, "mine too");
    snprintf(q, sizeof q, "%s/keep/.ws-study-probe.tmp", g_dir);
    ws_test_put_text(q, "and this");
    snprintf(args, sizeof args, "-d data -o '%s/keep' time", g_dir);
    expect_tool("ws-study", args, 0, "flights");
    assert_true(ws_test_has_text(p, "mine too"));
    assert_true(ws_test_has_text(q, "and this"));
    snprintf(q, sizeof q, "%s/keep/time.csv", g_dir);
    assert_true(exists(q));
    snprintf(q, sizeof q, "%s/keep/time.csv.1.tmp", g_dir);
    assert_false(exists(q));
}

/* ---- ws-study ---------------------------------------------------------------- */

static void test_study_strict_numbers(void **state)
{
    static const char *const bad[][2] = {
        {"--field-scale abc", "'abc' for --field-scale"},
        {"--w-scale 1q", "'1q' for --w-scale"},
        {"--thrust-scale 0", "'0' for --thrust-scale"},
        {"-j x", "'x' for -j"},
        {"-j -3", "'-3' for -j"},
        {"-j 100000", "'100000' for -j"},
        {"--seeds 2x", "'2x' for --seeds"},
        {"--seeds 0", "'0' for --seeds"},
        {"--dt 1e999", "'1e999' for --dt"},
        {"--dt 12x", "'12x' for --dt"},
        {"--dt 2", "'2' for --dt"}};
    char args[600];
    size_t k;
    (void)state;
    for (k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        snprintf(args, sizeof args, "-d data -o '%s/sn' %s time", g_dir,
                 bad[k][0]);
        expect_tool("ws-study", args, 2, bad[k][1]);
        assert_non_null(strstr(g_out.text, "ws-study: bad value"));
        expect_lacks("flights");
    }
    /* a finite scale whose winds overflow the grid's floats: named, not
     * the empty "grid set: " it was */
    snprintf(args, sizeof args, "-d data -o '%s/sn' --field-scale 1e308 "
             "time", g_dir);
    expect_tool("ws-study", args, 2, "--field-scale 1e+308");
    assert_non_null(strstr(g_out.text, "beyond a float's range"));
    expect_lacks("flights");
    snprintf(args, sizeof args, "%s/sn", g_dir);
    assert_false(exists(args));   /* found before -o was created */
}

/* Failed flights and failed writes make the status 1. */
static void test_study_exit_status(void **state)
{
    char args[600], p[400];
    (void)state;
    /* PA with 1 % of its thrust: no trim, every flight fails */
    snprintf(args, sizeof args, "-d data -o '%s/fail' --thrust-scale 0.01 "
             "table51", g_dir);
    expect_tool("ws-study", args, 1, "(4 failed)");
    assert_non_null(strstr(g_out.text, "4 flight(s) failed"));
    /* a file size limit cuts table51_traj.csv: not written, status 1, no
     * partial file under its name, the small table51.csv complete */
    snprintf(args, sizeof args, "-d data -o '%s/lim' table51", g_dir);
    assert_int_equal(run_tool("trap '' XFSZ; ulimit -f 50; ", "ws-study",
                              args, "2>&1"), 1);
    assert_non_null(strstr(g_out.text, "table51_traj.csv not written"));
    assert_non_null(strstr(g_out.text, "1 output file(s) not written"));
    snprintf(p, sizeof p, "%s/lim/table51_traj.csv", g_dir);
    assert_false(exists(p));
    snprintf(p, sizeof p, "%s/lim/table51_traj.csv.tmp", g_dir);
    assert_false(exists(p));
    snprintf(p, sizeof p, "%s/lim/table51.csv", g_dir);
    assert_true(exists(p));
    /* all well: 0 */
    snprintf(args, sizeof args, "-d data -o '%s/ok' -j 2 time", g_dir);
    expect_tool("ws-study", args, 0, "(0 failed)");
}

static void test_study_names_and_help(void **state)
{
    char args[1200], p[400];
    int k;
    (void)state;
    /* every name is checked first: nothing flown, nothing written */
    snprintf(args, sizeof args, "-d data -o '%s/names' time bogus", g_dir);
    expect_tool("ws-study", args, 2, "unknown study 'bogus'");
    expect_lacks("flights");
    snprintf(p, sizeof p, "%s/names/time.csv", g_dir);
    assert_false(exists(p));
    /* more than 32 studies is an error, not a silent cut */
    snprintf(args, sizeof args, "-d data -o '%s/names'", g_dir);
    for (k = 0; k < 33; k++)
        strcat(args, " time");
    expect_tool("ws-study", args, 2, "more than 32 studies");
    expect_lacks("flights");
    /* a bad option is named */
    expect_tool("ws-study", "--bogus time", 2, "unknown option '--bogus'");
    expect_tool("ws-study", "time -j", 2, "-j needs a value");
    expect_tool("ws-study", "", 2, "no STUDY given");
    /* help on stdout, status 0, anywhere */
    assert_int_equal(run_tool("", "ws-study", "--help", "2>/dev/null"), 0);
    assert_non_null(strstr(g_out.text, "usage: ws-study"));
    assert_int_equal(run_tool("", "ws-study", "time -h", "2>/dev/null"), 0);
    assert_non_null(strstr(g_out.text, "usage: ws-study"));
}

/* -o DIR is created and checked before anything is flown. */
static void test_study_outdir_checked_first(void **state)
{
    char args[1200], cwd[600];
    (void)state;
    snprintf(args, sizeof args, "-d data -o '%s/linear.wsg' time", g_dir);
    expect_tool("ws-study", args, 1, "Not a directory");
    expect_lacks("flights");
    /* parents are made for -o, but not through a file */
    snprintf(args, sizeof args, "-d data -o '%s/linear.wsg/b/c' time",
             g_dir);
    expect_tool("ws-study", args, 1, "cannot create");
    expect_lacks("flights");
    /* the default build/study from a directory without build/: say -o */
    assert_non_null(getcwd(cwd, sizeof cwd));
    snprintf(args, sizeof args, "cd '%s' && ", g_dir);
    {
        char targs[800];
        snprintf(targs, sizeof targs, "-d '%s/data' time", cwd);
        assert_int_equal(run_tool(args, "ws-study", targs, "2>&1"), 1);
    }
    assert_non_null(strstr(g_out.text, "cannot create build/study"));
    assert_non_null(strstr(g_out.text, "give -o DIR"));
    expect_lacks("flights");
}

/* --synth gives the same bytes as the bundled files (Q16 round trip). */
static void test_study_synth_same_bits(void **state)
{
    static const char *const files[] = {"table51.csv", "table51_traj.csv",
                                        "time.csv", "time_traj.csv"};
    char args[600], pa[400], pb[400];
    size_t k;
    (void)state;
    snprintf(args, sizeof args, "-d data -o '%s/files' table51 time", g_dir);
    expect_tool("ws-study", args, 0, NULL);
    snprintf(args, sizeof args, "--synth -o '%s/synth' table51 time", g_dir);
    expect_tool("ws-study", args, 0, NULL);
    for (k = 0; k < sizeof files / sizeof files[0]; k++) {
        size_t na = 0, nb = 0;
        char *a, *b;
        snprintf(pa, sizeof pa, "%s/files/%s", g_dir, files[k]);
        snprintf(pb, sizeof pb, "%s/synth/%s", g_dir, files[k]);
        a = ws_test_slurp(pa, &na);
        b = ws_test_slurp(pb, &nb);
        assert_non_null(a);
        assert_non_null(b);
        if (na != nb || memcmp(a, b, na) != 0)
            fail_msg("%s differs between the files and --synth", files[k]);
        free(a);
        free(b);
    }
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_usage),
        cmocka_unit_test(test_info),
        cmocka_unit_test(test_info_name_escaped),
        cmocka_unit_test(test_slice),
        cmocka_unit_test(test_convert_storage),
        cmocka_unit_test(test_convert_netcdf),
        cmocka_unit_test(test_convert_fixture),
        cmocka_unit_test(test_synth),
        cmocka_unit_test(test_grid_synth_extension),
        cmocka_unit_test(test_stdout_errors),
        cmocka_unit_test(test_fly_strict_numbers),
        cmocka_unit_test(test_fly_help_anywhere),
        cmocka_unit_test(test_fly_conflicts),
        cmocka_unit_test(test_fly_no_nan_in_results),
        cmocka_unit_test(test_fly_turbulence),
        cmocka_unit_test(test_fly_failed_flight_exit),
        cmocka_unit_test(test_fly_output_checked_first),
        cmocka_unit_test(test_tools_keep_user_tmp_files),
        cmocka_unit_test(test_study_strict_numbers),
        cmocka_unit_test(test_study_exit_status),
        cmocka_unit_test(test_study_names_and_help),
        cmocka_unit_test(test_study_outdir_checked_first),
        cmocka_unit_test(test_study_synth_same_bits),
    };
    /* $(BUILD)/tests/test_cli -> $(BUILD)/bin/ws-grid etc., as an
     * absolute path (one test runs a tool from another directory) */
    static const char *const tools[] = {"ws-grid", "ws-fly", "ws-study"};
    const char *slash = argc > 0 ? strrchr(argv[0], '/') : NULL;
    char cwd[480];
    size_t k;
    if (!getcwd(cwd, sizeof cwd)) {
        fprintf(stderr, "test_cli: getcwd failed\n");
        return 1;
    }
    if (slash)
        snprintf(g_bin, sizeof g_bin, "%s%s%.*s/../bin",
                 argv[0][0] == '/' ? "" : cwd, argv[0][0] == '/' ? "" : "/",
                 (int)(slash - argv[0]), argv[0]);
    else
        snprintf(g_bin, sizeof g_bin, "%s/../bin", cwd);
    for (k = 0; k < sizeof tools / sizeof tools[0]; k++) {
        snprintf(g_tool, sizeof g_tool, "%s/%s", g_bin, tools[k]);
        if (access(g_tool, X_OK) != 0) {
            fprintf(stderr, "test_cli: %s not found (make tools)\n", g_tool);
            return 1;
        }
    }
    snprintf(g_tool, sizeof g_tool, "%s/ws-grid", g_bin);
    return cmocka_run_group_tests(tests, setup, teardown);
}
