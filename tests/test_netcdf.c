/*
 * test_netcdf.c -- NetCDF import/export (src/ws_netcdf.c) and, in a build
 * without NetCDF, the WS_E_UNSUPPORTED stubs (src/ws_netcdf_stub.c).
 *
 * The fixture tests/data/pydda_like.cdl is a small grid in PyDDA's layout
 * whose fields are linear in position and time (formulas in its header and
 * in lin_* below), so every expected value here comes from the formula,
 * not from the code.  `ncgen -o` turns it, or a copy with one line edited,
 * into the .nc each test reads.  The tests skip (with a message) only when
 * ncgen is missing.
 */
#define _POSIX_C_SOURCE 200809L

#include "test_util.h"
#include "ws_internal.h" /* ws__netcdf_write_table */

#include <dirent.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#define FIXTURE "tests/data/pydda_like.cdl"

static char g_dir[128];
static char *g_cdl;                /* fixture text */
static const char *g_ncgen_kind = ""; /* "-4": NetCDF-4 (HDF5) output */

/* ---- the fixture's fields (site ENU m, t s; see pydda_like.cdl) ------ */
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

/* ---- helpers ------------------------------------------------------------ */

static int have_ncgen(void)
{
    return system("command -v ncgen >/dev/null 2>&1") == 0;
}

static char *read_text(const char *path)
{
    FILE *f = fopen(path, "rb");
    long n;
    char *s;
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    fseek(f, 0, SEEK_SET);
    s = malloc((size_t)n + 1);
    if (s && fread(s, 1, (size_t)n, f) != (size_t)n) {
        free(s);
        s = NULL;
    }
    if (s)
        s[n] = '\0';
    fclose(f);
    return s;
}

/* Replace every occurrence of from by to; fails the test if there is none
 * (an edit that silently misses would make an error test pass for the
 * wrong reason). */
static char *replace_all(char *s, const char *from, const char *to)
{
    size_t lf = strlen(from), lt = strlen(to), n = 0, len;
    const char *p;
    char *out, *q;
    for (p = s; (p = strstr(p, from)) != NULL; p += lf)
        n++;
    if (n == 0)
        fail_msg("fixture edit: '%s' not found in %s", from, FIXTURE);
    len = strlen(s) + n * lt - n * lf;
    out = malloc(len + 1);
    assert_non_null(out);
    for (p = s, q = out;;) {
        const char *hit = strstr(p, from);
        if (!hit) {
            strcpy(q, p);
            break;
        }
        memcpy(q, p, (size_t)(hit - p));
        q += hit - p;
        memcpy(q, to, lt);
        q += lt;
        p = hit + lf;
    }
    free(s);
    return out;
}

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    assert_int_equal(fputs(text, f) >= 0, 1);
    fclose(f);
}

/* ncgen the fixture with edits (from, to pairs, NULL-terminated) into
 * g_dir/<name>.nc; returns the path in buf. */
static const char *make_nc(char *buf, size_t cap, const char *name, ...)
{
    char cdl[256], cmd[600];
    char *text = malloc(strlen(g_cdl) + 1);
    const char *from;
    va_list ap;
    assert_non_null(text);
    strcpy(text, g_cdl);
    va_start(ap, name);
    while ((from = va_arg(ap, const char *)) != NULL) {
        const char *to = va_arg(ap, const char *);
        text = replace_all(text, from, to);
    }
    va_end(ap);
    snprintf(cdl, sizeof cdl, "%s/%s.cdl", g_dir, name);
    snprintf(buf, cap, "%s/%s.nc", g_dir, name);
    write_text(cdl, text);
    free(text);
    snprintf(cmd, sizeof cmd, "ncgen %s -o '%s' '%s'", g_ncgen_kind, buf,
             cdl);
    if (system(cmd) != 0)
        fail_msg("ncgen failed on %s", cdl);
    return buf;
}

static void expect_error(const char *path, ws_status code, const char *part)
{
    ws_grid *g = (ws_grid *)&g_dir; /* sentinel: a failure sets it NULL */
    ws_error e;
    ws_status rc;
    memset(&e, 0, sizeof e);
    rc = ws_grid_import_netcdf(path, &g, &e);
    if (rc != code)
        fail_msg("%s: got %d (%s) '%s', expected %d", path, (int)rc,
                 ws_strerror(rc), e.message, (int)code);
    assert_int_equal(e.code, code);
    assert_null(g);
    if (!strstr(e.message, part))
        fail_msg("message '%s' lacks '%s'", e.message, part);
}

static int setup(void **state)
{
    (void)state;
    snprintf(g_dir, sizeof g_dir, "/tmp/ws_test_netcdf_%ld", (long)getpid());
    mkdir(g_dir, 0700);
    g_cdl = read_text(FIXTURE);
    return g_cdl ? 0 : -1;
}

static int teardown(void **state)
{
    char cmd[200];
    (void)state;
    free(g_cdl);
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", g_dir);
    return system(cmd) == 0 ? 0 : -1;
}

#define NEED_NCGEN()                                                         \
    do {                                                                     \
        if (!have_ncgen()) {                                                 \
            print_message("ncgen not found (apt-get install netcdf-bin): "  \
                          "skipping\n");                                     \
            skip();                                                          \
        }                                                                    \
    } while (0)

/* Every node of every snapshot equals the formula at that node, with the
 * file's y axis optionally reversed (node at y holds f(y_src(y))). */
static void check_nodes(const ws_grid *g, int flip_y, double ufac)
{
    float vals[NPTS];
    int var, it, ix, iy, iz;
    for (it = 0; it < NT; it++)
        for (var = 0; var < 4; var++) {
            ws_assert_ok(ws_grid_get_var(g, var, it, vals));
            for (iz = 0; iz < NZ; iz++)
                for (iy = 0; iy < NY; iy++)
                    for (ix = 0; ix < NX; ix++) {
                        double x = X0 + ix * DX, y = Y0 + iy * DY,
                               z = Z0 + iz * DZ;
                        double ysrc = flip_y ? Y0 + (NY - 1 - iy) * DY : y;
                        double e = LIN[var](x, ysrc, z, it * T1);
                        if (var == 0)
                            e *= ufac;
                        ws_assert_near(vals[ix + NX * (iy + NY * iz)], e,
                                       2e-6, 1e-6);
                    }
        }
}

static void check_desc(const ws_grid *g)
{
    ws_grid_desc d;
    double t;
    ws_grid_desc_init(&d);
    ws_assert_ok(ws_grid_get_desc(g, &d));
    assert_int_equal(d.nx, NX);
    assert_int_equal(d.ny, NY);
    assert_int_equal(d.nz, NZ);
    assert_int_equal(d.nt, NT);
    ws_assert_near(d.origin_m[0], X0, 1e-9, 0);
    ws_assert_near(d.origin_m[1], Y0, 1e-9, 0);
    ws_assert_near(d.origin_m[2], Z0, 1e-9, 0);
    ws_assert_near(d.spacing_m[0], DX, 1e-9, 0);
    ws_assert_near(d.spacing_m[1], DY, 1e-9, 0);
    ws_assert_near(d.spacing_m[2], DZ, 1e-9, 0);
    assert_int_equal(d.has_reflectivity, 1);
    ws_assert_ok(ws_grid_get_time(g, 0, &t));
    ws_assert_near(t, 0, 0, 0);
    ws_assert_ok(ws_grid_get_time(g, 1, &t));
    ws_assert_near(t, T1, 0, 0);
}

/* ---- import ----------------------------------------------------------- */

static void test_import_fixture(void **state)
{
    char p[256];
    ws_grid *g = NULL;
    ws_grid_desc d;
    ws_error e;
    (void)state;
    NEED_NCGEN();
    make_nc(p, sizeof p, "plain", NULL);
    ws_assert_ok(ws_grid_import_netcdf(p, &g, &e));
    check_desc(g);
    ws_grid_desc_init(&d);
    ws_assert_ok(ws_grid_get_desc(g, &d));
    assert_string_equal(d.name, "pydda-like synthetic test grid");
    assert_int_equal(d.storage, WS_STORE_F32);
    check_nodes(g, 0, 1.0);
    ws_grid_free(g);
}

/* Between nodes, through the grid wind: a linear field is reproduced
 * exactly by trilinear + linear-in-time interpolation (Eq. 4.1-4.5), and
 * the F_E mapping of windshear.h holds: (W_XE, W_YE, W_ZE) = (v, u, -w) at
 * (X_E, Y_E, Z_E) = (y, x, -z). */
static void test_import_mapping_between_nodes(void **state)
{
    char p[256];
    ws_grid *g = NULL;
    ws_wind *wind = NULL;
    ws_grid_wind_opts o;
    ws_wind_sample s;
    const double x = -250, y = 700, z = 125, t = 60;
    const double pos[3] = {y, x, -z};
    /* dW_i/dX_j in F_E from the formulas' coefficients (see header). */
    const double grad[9] = {0.003,  0.001,  0.002,   /* v: y, x, -z */
                            -0.001, 0.002,  -0.004,  /* u */
                            -0.0002, 0.0005, -0.003}; /* -w */
    int i;
    (void)state;
    NEED_NCGEN();
    make_nc(p, sizeof p, "between", NULL);
    ws_assert_ok(ws_grid_import_netcdf(p, &g, NULL));
    ws_grid_wind_opts_init(&o);
    ws_assert_ok(ws_wind_create_grid(g, &o, &wind, NULL));
    ws_assert_ok(ws_wind_sample_at(wind, t, pos, &s));
    ws_assert_near(s.wind_ned_mps[0], lin_v(x, y, z, t), 1e-5, 0);
    ws_assert_near(s.wind_ned_mps[1], lin_u(x, y, z, t), 1e-5, 0);
    ws_assert_near(s.wind_ned_mps[2], -lin_w(x, y, z, t), 1e-5, 0);
    for (i = 0; i < 9; i++)
        ws_assert_near(s.grad_ned_ps[i], grad[i], 1e-7, 0);
    ws_assert_near(s.dwdt_ned_mps2[0], 0.005, 1e-7, 0);
    ws_assert_near(s.dwdt_ned_mps2[1], -0.01, 1e-7, 0);
    ws_assert_near(s.dwdt_ned_mps2[2], -0.001, 1e-7, 0);
    ws_wind_free(wind);
    ws_grid_free(g);
}

static void test_import_units_converted(void **state)
{
    char p[256];
    ws_grid *g = NULL;
    (void)state;
    NEED_NCGEN();
    /* x in km with the same positions: the grid must come out identical. */
    make_nc(p, sizeof p, "km", "x:units = \"m\"", "x:units = \"km\"",
            "x = -1000, -500, 0, 500, 1000 ;", "x = -1, -0.5, 0, 0.5, 1 ;",
            NULL);
    ws_assert_ok(ws_grid_import_netcdf(p, &g, NULL));
    check_desc(g);
    check_nodes(g, 0, 1.0);
    ws_grid_free(g);
    /* u in knots: values scale by exactly 1852/3600. */
    make_nc(p, sizeof p, "knots", "u:units = \"meters_per_second\"",
            "u:units = \"knots\"", NULL);
    ws_assert_ok(ws_grid_import_netcdf(p, &g, NULL));
    check_nodes(g, 0, 1852.0 / 3600.0);
    ws_grid_free(g);
}

static void test_import_decreasing_axis_reversed(void **state)
{
    char p[256];
    ws_grid *g = NULL;
    (void)state;
    NEED_NCGEN();
    make_nc(p, sizeof p, "ydown", "y = 0, 500, 1000, 1500 ;",
            "y = 1500, 1000, 500, 0 ;", NULL);
    ws_assert_ok(ws_grid_import_netcdf(p, &g, NULL));
    check_desc(g); /* origin is still the smallest y, spacing > 0 */
    check_nodes(g, 1, 1.0);
    ws_grid_free(g);
}

/* xarray and netCDF4-python write NetCDF-4 (HDF5) files by default, and
 * may store text attributes as NC_STRING. */
static void test_import_netcdf4_string_attributes(void **state)
{
    char p[256];
    ws_grid *g = NULL;
    (void)state;
    NEED_NCGEN();
    g_ncgen_kind = "-4";
    make_nc(p, sizeof p, "nc4", "\t\tu:units = \"meters_per_second\" ;",
            "\t\tstring u:units = \"meters_per_second\" ;",
            "\t\tx:units = \"m\" ;", "\t\tstring x:units = \"m\" ;",
            ":title = \"pydda-like", "string :title = \"pydda-like", NULL);
    g_ncgen_kind = "";
    ws_assert_ok(ws_grid_import_netcdf(p, &g, NULL));
    check_desc(g);
    check_nodes(g, 0, 1.0);
    {
        ws_grid_desc d;
        ws_assert_ok(ws_grid_get_desc(g, &d));
        assert_string_equal(d.name, "pydda-like synthetic test grid");
    }
    ws_grid_free(g);
}

/* Missing reflectivity means "no echo": the documented floor, -30 dBZ. */
static void test_import_missing_reflectivity_floor(void **state)
{
    char p[256];
    ws_grid *g = NULL;
    float vals[NPTS];
    (void)state;
    NEED_NCGEN();
    make_nc(p, sizeof p, "dbzfill",
            "// reflectivity: time=0 s, z=0 m, rows y=0..1500 m, columns "
            "x=-1000..1000 m\n  10,",
            "// edited\n  _,", NULL);
    ws_assert_ok(ws_grid_import_netcdf(p, &g, NULL));
    ws_assert_ok(ws_grid_get_var(g, WS_VAR_DBZ, 0, vals));
    ws_assert_near(vals[0], -30.0, 0, 0);
    ws_assert_near(vals[1], lin_dbz(X0 + DX, Y0, Z0, 0), 1e-5, 0);
    ws_grid_free(g);
}

/* A 3-D file (z, y, x) without a time dimension is one snapshot at t = 0
 * (here with a scalar time variable in minutes: t = 2 min = 120 s). */
static void test_import_3d(void **state)
{
    static const char cdl[] =
        "netcdf flat {\n"
        "dimensions:\n z = 2 ; y = 2 ; x = 3 ;\n"
        "variables:\n"
        " double time ; time:units = \"minutes since 2000-01-01\" ;\n"
        " double x(x) ; x:units = \"m\" ;\n"
        " double y(y) ; y:units = \"m\" ;\n"
        " double z(z) ; z:units = \"m\" ;\n"
        " float u(z, y, x) ; u:units = \"m s-1\" ;\n"
        " float v(z, y, x) ; v:units = \"m/s\" ;\n"
        " float w(z, y, x) ; w:units = \"m/s\" ;\n"
        "data:\n time = 2 ;\n x = 10, 20, 30 ;\n y = 5, 15 ;\n z = 0, 100 ;\n"
        " u = 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11 ;\n"
        " v = 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0 ;\n"
        " w = -1, -1, -1, -1, -1, -1, 1, 1, 1, 1, 1, 1 ;\n}\n";
    char c[256], p[256], cmd[600];
    ws_grid *g = NULL;
    ws_grid_desc d;
    float vals[12];
    double t;
    int i;
    (void)state;
    NEED_NCGEN();
    snprintf(c, sizeof c, "%s/flat.cdl", g_dir);
    snprintf(p, sizeof p, "%s/flat.nc", g_dir);
    write_text(c, cdl);
    snprintf(cmd, sizeof cmd, "ncgen -o '%s' '%s'", p, c);
    assert_int_equal(system(cmd), 0);
    ws_assert_ok(ws_grid_import_netcdf(p, &g, NULL));
    ws_grid_desc_init(&d);
    ws_assert_ok(ws_grid_get_desc(g, &d));
    assert_int_equal(d.nx, 3);
    assert_int_equal(d.ny, 2);
    assert_int_equal(d.nz, 2);
    assert_int_equal(d.nt, 1);
    assert_int_equal(d.has_reflectivity, 0);
    ws_assert_near(d.origin_m[0], 10, 0, 0);
    ws_assert_near(d.origin_m[1], 5, 0, 0);
    ws_assert_near(d.spacing_m[2], 100, 0, 0);
    assert_string_equal(d.name, "flat"); /* no title: the file name */
    ws_assert_ok(ws_grid_get_time(g, 0, &t));
    ws_assert_near(t, 120, 0, 0);
    ws_assert_ok(ws_grid_get_var(g, WS_VAR_U, 0, vals));
    for (i = 0; i < 12; i++) /* file order (z, y, x) is the grid layout */
        ws_assert_near(vals[i], i, 0, 0);
    ws_assert_ok(ws_grid_get_var(g, WS_VAR_W, 0, vals));
    ws_assert_near(vals[5], -1, 0, 0);
    ws_assert_near(vals[6], 1, 0, 0);
    ws_grid_free(g);
}

/* ---- import errors: each defect, its code and message ----------------- */

static void test_import_errors(void **state)
{
    char p[256];
    (void)state;
    NEED_NCGEN();
    expect_error(make_nc(p, sizeof p, "no_w", "float w(", "float ww(",
                         "\t\tw:", "\t\tww:", "\n w =\n", "\n ww =\n", NULL),
                 WS_E_FORMAT, "no wind variable 'w'");
    expect_error(make_nc(p, sizeof p, "uneven",
                         "x = -1000, -500, 0, 500, 1000 ;",
                         "x = -1000, -500, 0, 600, 1000 ;", NULL),
                 WS_E_FORMAT, "not evenly spaced");
    expect_error(make_nc(p, sizeof p, "u_kelvin",
                         "u:units = \"meters_per_second\"",
                         "u:units = \"K\"", NULL),
                 WS_E_FORMAT, "units \"K\"");
    expect_error(make_nc(p, sizeof p, "z_hpa", "z:units = \"m\"",
                         "z:units = \"hPa\"", NULL),
                 WS_E_FORMAT, "expected a length");
    expect_error(make_nc(p, sizeof p, "no_units",
                         "\t\tv:units = \"meters_per_second\" ;\n", "", NULL),
                 WS_E_FORMAT, "no text 'units'");
    expect_error(make_nc(p, sizeof p, "w_inf",
                         "// w: time=0 s, z=0 m, rows y=0..1500 m, columns "
                         "x=-1000..1000 m\n  1,",
                         "// edited\n  Infinity,", NULL),
                 WS_E_NONFINITE, "not a finite float");
    expect_error(make_nc(p, sizeof p, "w_fill",
                         "// w: time=0 s, z=0 m, rows y=0..1500 m, columns "
                         "x=-1000..1000 m\n  1,",
                         "// edited\n  _,", NULL),
                 WS_E_NONFINITE, "w has 1 missing value(s) in snapshot 0");
    expect_error(make_nc(p, sizeof p, "w_nan",
                         "// w: time=120 s, z=500 m, rows y=0..1500 m, "
                         "columns x=-1000..1000 m\n  -0.38,",
                         "// edited\n  NaN,", NULL),
                 WS_E_NONFINITE, "missing value(s) in snapshot 1");
    expect_error(make_nc(p, sizeof p, "v_dims", "float v(time, z, y, x) ;",
                         "float v(time, z, x, y) ;", NULL),
                 WS_E_FORMAT, "dimensions mismatch");
    expect_error(make_nc(p, sizeof p, "transposed", "(time, z, y, x) ;",
                         "(time, z, x, y) ;", NULL),
                 WS_E_FORMAT, "wrong order");
    expect_error(make_nc(p, sizeof p, "no_xcoord", "float x(x) ;",
                         "float xc(x) ;", "\t\tx:", "\t\txc:", " x = -1000",
                         " xc = -1000", NULL),
                 WS_E_FORMAT, "no coordinate variable 'x'");
    expect_error(make_nc(p, sizeof p, "time_back", "time = 0, 120 ;",
                         "time = 120, 0 ;", NULL),
                 WS_E_FORMAT, "not strictly increasing");
    expect_error(make_nc(p, sizeof p, "z_down", "z:positive = \"up\"",
                         "z:positive = \"down\"", NULL),
                 WS_E_FORMAT, "positive down");
    /* attributes that say how to read the data, in a shape or type that
     * cannot be applied: refused, not ignored */
    expect_error(make_nc(p, sizeof p, "scale_text",
                         "u:units = \"meters_per_second\" ;",
                         "u:units = \"meters_per_second\" ;\n"
                         "\t\tu:scale_factor = \"0.01\" ;", NULL),
                 WS_E_FORMAT, "'scale_factor'");
    expect_error(make_nc(p, sizeof p, "scale_two",
                         "u:units = \"meters_per_second\" ;",
                         "u:units = \"meters_per_second\" ;\n"
                         "\t\tu:scale_factor = 0.5, 2.0 ;", NULL),
                 WS_E_FORMAT, "'scale_factor'");
    expect_error(make_nc(p, sizeof p, "range_three",
                         "u:units = \"meters_per_second\" ;",
                         "u:units = \"meters_per_second\" ;\n"
                         "\t\tu:valid_range = -50.f, 0.f, 50.f ;", NULL),
                 WS_E_FORMAT, "'valid_range'");
    /* a long missing_value list is used in full: its 9th value (3, the
     * first u) marks u[0] missing */
    expect_error(make_nc(p, sizeof p, "missing_9",
                         "u:units = \"meters_per_second\" ;",
                         "u:units = \"meters_per_second\" ;\n"
                         "\t\tu:missing_value = 101.f, 102.f, 103.f, 104.f, "
                         "105.f, 106.f, 107.f, 108.f, 3.f ;", NULL),
                 WS_E_NONFINITE, "first at z=0, y=0, x=0: 3");
    /* time: a fill value, another dimension, "since" without an epoch */
    expect_error(make_nc(p, sizeof p, "time_fill", "time = 0, 120 ;",
                         "time = 0, _ ;", NULL),
                 WS_E_FORMAT, "time[1] is missing");
    expect_error(make_nc(p, sizeof p, "time_dim", "double time(time) ;",
                         "double time(nradar) ;", NULL),
                 WS_E_FORMAT, "one value per snapshot");
    expect_error(make_nc(p, sizeof p, "time_noepoch",
                         "\"seconds since 1982-08-05T18:45:00Z\"",
                         "\"seconds since \"", NULL),
                 WS_E_FORMAT, "time variable 'time' has units");
    /* Not NetCDF at all, and no file at all. */
    expect_error(FIXTURE, WS_E_FORMAT, "cannot open as NetCDF");
    expect_error("/nonexistent/dir/none.nc", WS_E_IO, "none.nc");
}

/* A NetCDF-4 file of a few hundred kB that declares 20000 x 20000 x 2
 * never-written values: refused before any allocation for them. */
static void test_import_too_large(void **state)
{
    char cdl[256], nc[256], cmd[600];
    FILE *f;
    int i;
    (void)state;
    NEED_NCGEN();
    snprintf(cdl, sizeof cdl, "%s/big.cdl", g_dir);
    snprintf(nc, sizeof nc, "%s/big.nc", g_dir);
    f = fopen(cdl, "w");
    assert_non_null(f);
    fputs("netcdf big {\ndimensions:\n time = 1 ; z = 2 ; y = 20000 ; "
          "x = 20000 ;\nvariables:\n double time(time) ; time:units = "
          "\"s\" ;\n float x(x) ; x:units = \"m\" ;\n float y(y) ; "
          "y:units = \"m\" ;\n float z(z) ; z:units = \"m\" ; "
          "z:positive = \"up\" ;\n float u(time, z, y, x) ; u:units = "
          "\"m/s\" ;\n float v(time, z, y, x) ; v:units = \"m/s\" ;\n"
          " float w(time, z, y, x) ; w:units = \"m/s\" ;\ndata:\n "
          "time = 0 ;\n z = 0, 100 ;\n x = 0", f);
    for (i = 1; i < 20000; i++)
        fprintf(f, ", %d", i * 10);
    fputs(" ;\n y = 0", f);
    for (i = 1; i < 20000; i++)
        fprintf(f, ", %d", i * 10);
    fputs(" ;\n}\n", f);
    fclose(f);
    snprintf(cmd, sizeof cmd, "ncgen -4 -o '%s' '%s'", nc, cdl);
    if (system(cmd) != 0)
        fail_msg("ncgen failed on %s", cdl);
    expect_error(nc, WS_E_RANGE, "import limit");
    /* one axis alone too long: refused before its coordinate is read
     * (an unwritten 1e8-point x would be 800 MB of reading) */
    f = fopen(cdl, "w");
    assert_non_null(f);
    fputs("netcdf big1 {\ndimensions:\n time = 1 ; z = 2 ; y = 2 ; "
          "x = 100000000 ;\nvariables:\n float x(x) ; x:units = \"m\" ;\n"
          " float y(y) ; y:units = \"m\" ;\n float z(z) ; z:units = \"m\" ;"
          "\n float u(time, z, y, x) ; u:units = \"m/s\" ;\n float v(time, "
          "z, y, x) ; v:units = \"m/s\" ;\n float w(time, z, y, x) ; "
          "w:units = \"m/s\" ;\ndata:\n y = 0, 1 ;\n z = 0, 1 ;\n}\n", f);
    fclose(f);
    if (system(cmd) != 0)
        fail_msg("ncgen failed on %s", cdl);
    expect_error(nc, WS_E_RANGE, "axis 'x'");
}

/* ---- truncated classic files ---------------------------------------------
 * NetCDF-C reads zeros past the end of a classic file (CDF-1, CDF-2,
 * CDF-5) without an error, so the importer checks the length the header
 * requires.  Every cut of a file, from 0 bytes to one byte short, must be
 * refused; from the 4-byte signature on, as "truncated" with the file's
 * length. */

static unsigned char *read_bytes(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    unsigned char *b = NULL;
    size_t cap = 0, n = 0, got;
    assert_non_null(f);
    do {
        if (n == cap) {
            cap = cap ? 2 * cap : 4096;
            b = realloc(b, cap);
            assert_non_null(b);
        }
        got = fread(b + n, 1, cap - n, f);
        n += got;
    } while (got > 0);
    fclose(f);
    *len = n;
    return b;
}

static void write_bytes(const char *path, const unsigned char *b, size_t n)
{
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    assert_int_equal(fwrite(b, 1, n, f), n);
    assert_int_equal(fclose(f), 0);
}

/* Every cut of path, 0 .. full length - 1 bytes, is refused. */
static void expect_all_cuts_refused(const char *path)
{
    char cut[256], part[64];
    size_t len, n;
    unsigned char *b = read_bytes(path, &len);
    assert_true(len > 4);
    snprintf(cut, sizeof cut, "%s/cut.nc", g_dir);
    write_bytes(cut, b, len);
    free(b);
    for (n = len; n-- > 0;) { /* shorter and shorter: one truncate each */
        assert_int_equal(truncate(cut, (off_t)n), 0);
        snprintf(part, sizeof part, "truncated: the file has %zu bytes", n);
        expect_error(cut, WS_E_FORMAT, n >= 4 ? part : "");
    }
}

/* The CDF version byte of a file (1, 2 or 5). */
static int cdf_version(const char *path)
{
    size_t len;
    unsigned char *b = read_bytes(path, &len);
    int v = len >= 4 && !memcmp(b, "CDF", 3) ? b[3] : -1;
    free(b);
    return v;
}

static void expect_same_grid(const ws_grid *a, const char *path)
{
    ws_grid *b = NULL;
    float va[NPTS], vb[NPTS];
    int var, it;
    ws_assert_ok(ws_grid_import_netcdf(path, &b, NULL));
    check_desc(b);
    for (it = 0; it < NT; it++)
        for (var = 0; var < 4; var++) {
            ws_assert_ok(ws_grid_get_var(a, var, it, va));
            ws_assert_ok(ws_grid_get_var(b, var, it, vb));
            assert_memory_equal(va, vb, sizeof va);
        }
    ws_grid_free(b);
}

/* The fixture imported (*a, the caller frees it) and exported again to
 * q = <dir>/<tag>_out.nc, the library's own classic file. */
static void exported_fixture(const char *tag, ws_grid **a, char *q,
                             size_t cap)
{
    char p[256], in[32];
    snprintf(in, sizeof in, "%s_in", tag);
    make_nc(p, sizeof p, in, NULL);
    ws_assert_ok(ws_grid_import_netcdf(p, a, NULL));
    snprintf(q, cap, "%s/%s_out.nc", g_dir, tag);
    ws_assert_ok(ws_grid_export_netcdf(*a, q, NULL));
}

/* The exporter's 64-bit-offset file, and classic and CDF-5 copies of it
 * (nccopy -k): every cut refused, the full file and one with trailing
 * bytes imported unchanged. */
static void test_import_truncated_exported(void **state)
{
    static const struct { const char *kind; int version; } kinds[] = {
        {NULL, 2}, {"classic", 1}, {"cdf5", 5}};
    char q[256], r[256], cmd[700];
    ws_grid *a = NULL;
    size_t k;
    (void)state;
    NEED_NCGEN();
    exported_fixture("tr", &a, q, sizeof q);
    for (k = 0; k < sizeof kinds / sizeof kinds[0]; k++) {
        size_t len;
        unsigned char *b;
        if (kinds[k].kind) {
            snprintf(r, sizeof r, "%s/tr_%s.nc", g_dir, kinds[k].kind);
            snprintf(cmd, sizeof cmd, "nccopy -k %s '%s' '%s'",
                     kinds[k].kind, q, r);
            if (system(cmd) != 0)
                fail_msg("%s failed", cmd);
        } else {
            snprintf(r, sizeof r, "%s", q);
        }
        assert_int_equal(cdf_version(r), kinds[k].version);
        expect_same_grid(a, r);
        expect_all_cuts_refused(r);
        /* Trailing bytes are accepted, as NetCDF-C accepts them: the data
         * the header describes are all there (doc/netcdf.md). */
        b = read_bytes(r, &len);
        b = realloc(b, len + 1000);
        assert_non_null(b);
        memset(b + len, 0xA5, 1000);
        snprintf(cmd, sizeof cmd, "%s/tr_long.nc", g_dir);
        write_bytes(cmd, b, len + 1000);
        free(b);
        expect_same_grid(a, cmd);
    }
    ws_grid_free(a);
}

/* A huge count in a classic header (the dimension count of an exported
 * file set to 0x7f000004, the mutation that crashed nc_open in libnetcdf
 * 4.9) is refused by the library's own header check, which runs before
 * NetCDF-C parses the file. */
static void test_import_hostile_counts(void **state)
{
    static const size_t at[] = {12, 13};   /* ndims: tag at 8, count 12 */
    char q[256], r[256];
    ws_grid *a = NULL, *g = NULL;
    ws_error e;
    size_t len, k;
    unsigned char *b;
    (void)state;
    NEED_NCGEN();
    exported_fixture("hc", &a, q, sizeof q);
    ws_grid_free(a);
    b = read_bytes(q, &len);
    assert_true(len > 16 && b[0] == 'C' && b[1] == 'D' && b[2] == 'F');
    for (k = 0; k < sizeof at / sizeof at[0]; k++) {
        unsigned char keep = b[at[k]];
        b[at[k]] = 0x7f;
        snprintf(r, sizeof r, "%s/hc_%u.nc", g_dir, (unsigned)at[k]);
        write_bytes(r, b, len);
        b[at[k]] = keep;
        e.message[0] = '\0';
        assert_int_equal(ws_grid_import_netcdf(r, &g, &e), WS_E_FORMAT);
        assert_null(g);
        assert_non_null(strstr(e.message, r));
    }
    free(b);
}

/* Open file descriptors of this process (-1 where /proc is missing). */
static int count_fds(void)
{
    DIR *d = opendir("/proc/self/fd");
    struct dirent *de;
    int n = 0;
    if (!d)
        return -1;
    while ((de = readdir(d)) != NULL)
        n++;
    closedir(d);
    return n;
}

/* An export that runs out of room (a file-size limit of half what it
 * needs, as a full disk) is an error with nothing left behind and no
 * descriptor kept.  With a grid of this size (the bundled 5AU1847, 355 KB
 * as .wsg) nc_enddef fails and the old nc_close-then-nc_abort crashed;
 * with the small fixture, nc_close alone (a first fix) leaked the
 * descriptor.  In a child process, since the limit is per process. */
static void test_export_out_of_room(void **state)
{
    static const char *const src[] = {"data/5AU1847.wsg", NULL};
    size_t k;
    (void)state;
    NEED_NCGEN();
    for (k = 0; k < 2; k++) {
        char q[256], p[300];
        ws_grid *a = NULL;
        pid_t pid;
        int st;
        long limit;
        struct stat sb;
        if (src[k]) {
            ws_assert_ok(ws_grid_load(src[k], &a, NULL));
            snprintf(q, sizeof q, "%s/oor_big.nc", g_dir);
            ws_assert_ok(ws_grid_export_netcdf(a, q, NULL));
        } else {
            exported_fixture("oor", &a, q, sizeof q);
        }
        assert_int_equal(stat(q, &sb), 0);
        limit = (long)sb.st_size / 2;
        assert_int_equal(remove(q), 0);
        fflush(NULL);
        pid = fork();
        assert_true(pid >= 0);
        if (pid == 0) {
            struct rlimit rl;
            int i, fd0;
            signal(SIGXFSZ, SIG_IGN);   /* EFBIG instead of the signal */
            rl.rlim_cur = rl.rlim_max = (rlim_t)limit;
            if (setrlimit(RLIMIT_FSIZE, &rl) != 0)
                _exit(3);
            fd0 = count_fds();
            for (i = 0; i < 5; i++) {
                ws_status rc = ws_grid_export_netcdf(a, q, NULL);
                if (rc != WS_E_IO && rc != WS_E_FORMAT)
                    _exit(10 - (int)rc);
            }
            _exit(count_fds() == fd0 ? 0 : 5);
        }
        assert_int_equal(waitpid(pid, &st, 0), pid);
        if (!WIFEXITED(st))
            fail_msg("the export of %s died of signal %d",
                     src[k] ? src[k] : "the fixture", WTERMSIG(st));
        if (WEXITSTATUS(st) == 5)
            fail_msg("failed exports leaked file descriptors");
        assert_int_equal(WEXITSTATUS(st), 0);
        assert_true(stat(q, &sb) != 0);   /* no file, no temporary */
        snprintf(p, sizeof p, "%s.tmp", q);
        assert_true(stat(p, &sb) != 0);
        snprintf(p, sizeof p, "%s.1.tmp", q);
        assert_true(stat(p, &sb) != 0);
        ws_grid_free(a);
    }
}

/* Record variables (an UNLIMITED time, classic format from ncgen): the
 * records end where numrecs x the record size says. */
static void test_import_truncated_records(void **state)
{
    char p[256];
    ws_grid *g = NULL;
    (void)state;
    NEED_NCGEN();
    make_nc(p, sizeof p, "tr_rec", "\ttime = 2 ;",
            "\ttime = UNLIMITED ; // (2 currently)", NULL);
    assert_int_equal(cdf_version(p), 1);
    ws_assert_ok(ws_grid_import_netcdf(p, &g, NULL));
    check_desc(g);
    check_nodes(g, 0, 1.0);
    ws_grid_free(g);
    expect_all_cuts_refused(p);
}

/* A lone record variable of bytes: its records are packed, 3 bytes apart,
 * not padded to 4 (the format's "note on padding").  The full file is no
 * grid but is not truncated either; one byte less is. */
static void test_import_truncated_packed_records(void **state)
{
    static const char cdl[] =
        "netcdf packed {\n"
        "dimensions:\n t = UNLIMITED ; n = 3 ;\n"
        "variables:\n byte b(t, n) ; short s(n) ;\n"
        "data:\n s = 1, 2, 3 ;\n b = 1, 2, 3, 4, 5, 6, 7, 8, 9 ;\n}\n";
    char c[256], p[256], cmd[600];
    (void)state;
    NEED_NCGEN();
    snprintf(c, sizeof c, "%s/packed.cdl", g_dir);
    snprintf(p, sizeof p, "%s/packed.nc", g_dir);
    write_text(c, cdl);
    snprintf(cmd, sizeof cmd, "ncgen -o '%s' '%s'", p, c);
    assert_int_equal(system(cmd), 0);
    expect_error(p, WS_E_FORMAT, "no wind variable 'u'");
    expect_all_cuts_refused(p);
    snprintf(cmd, sizeof cmd, "ncgen -k cdf5 -o '%s' '%s'", p, c);
    assert_int_equal(system(cmd), 0);
    assert_int_equal(cdf_version(p), 5);
    expect_error(p, WS_E_FORMAT, "no wind variable 'u'");
    expect_all_cuts_refused(p);
}

/* .wsg -> .nc -> .wsg keeps the spacing bit for bit, also where the
 * end-point mean of the written coordinates is a few ulp off it. */
static void test_export_spacing_exact(void **state)
{
    char q[256];
    ws_grid_desc d, e;
    ws_grid *a, *b;
    (void)state;
    ws_grid_desc_init(&d);
    d.nx = 7;
    d.ny = 3;
    d.nz = 5;
    d.nt = 1;
    d.spacing_m[0] = 0.1;
    d.spacing_m[1] = 2.0 / 3.0;
    d.spacing_m[2] = 3.7;
    d.origin_m[0] = 0.3;
    {
        const double t0 = 0.0;
        ws_assert_ok(ws_grid_create(&d, &t0, &a, NULL));
    }
    snprintf(q, sizeof q, "%s/spacing.nc", g_dir);
    ws_assert_ok(ws_grid_export_netcdf(a, q, NULL));
    ws_assert_ok(ws_grid_import_netcdf(q, &b, NULL));
    ws_grid_desc_init(&e);
    ws_assert_ok(ws_grid_get_desc(b, &e));
    assert_memory_equal(d.spacing_m, e.spacing_m, sizeof d.spacing_m);
    assert_memory_equal(d.origin_m, e.origin_m, sizeof d.origin_m);
    ws_grid_free(a);
    ws_grid_free(b);
}

static void test_import_null(void **state)
{
    ws_grid *g = NULL;
    ws_error e;
    (void)state;
    assert_int_equal(ws_grid_import_netcdf(NULL, &g, &e), WS_E_NULL);
    assert_int_equal(ws_grid_import_netcdf("x.nc", NULL, &e), WS_E_NULL);
    assert_int_equal(ws_grid_export_netcdf(NULL, "x.nc", &e), WS_E_NULL);
    assert_null(g);
}

/* ---- export ------------------------------------------------------------- */

static int file_contains(const char *cmd, const char *part)
{
    FILE *f = popen(cmd, "r");
    char line[512];
    int found = 0;
    if (!f)
        return 0;
    while (fgets(line, sizeof line, f))
        if (strstr(line, part))
            found = 1;
    pclose(f);
    return found;
}

/* The numbers ncdump prints for variable name (" name = v, v, ... ;"),
 * up to cap; returns how many. */
static int ncdump_values(const char *cmd, const char *name, double *v,
                         int cap)
{
    FILE *f = popen(cmd, "r");
    char line[4096], head[64];
    int n = 0, in_data = 0, done = 0;
    assert_non_null(f);
    snprintf(head, sizeof head, " %s =", name);
    while (fgets(line, sizeof line, f)) {
        char *p = line;
        if (done)
            continue;
        if (!in_data) {
            if (strncmp(line, head, strlen(head)) != 0)
                continue;
            in_data = 1;
            p = line + strlen(head);
        }
        for (;;) {
            char *end;
            double x;
            while (*p == ' ' || *p == ',' || *p == '\t' || *p == '\n')
                p++;
            if (*p == ';' || *p == '\0') {
                done = *p == ';';
                break;
            }
            x = strtod(p, &end);
            if (end == p)
                break;
            if (n < cap)
                v[n] = x;
            n++;
            p = end;
        }
    }
    pclose(f);
    return n;
}

static void test_export_round_trip(void **state)
{
    char p[256], q[256], cmd[600];
    ws_grid *a = NULL, *b = NULL;
    ws_grid_desc da, db;
    float va[NPTS], vb[NPTS];
    int var, it;
    static const char *const attrs[] = {
        ":Conventions = \"CF-1.8\"", ":source = \"libwindshear",
        ":title = \"pydda-like synthetic test grid\"",
        "u:units = \"m/s\"", "u:standard_name = \"eastward_wind\"",
        "w:standard_name = \"upward_air_velocity\"", "x:axis = \"X\"",
        "z:positive = \"up\"", "z:units = \"m\"",
        "reflectivity:units = \"dBZ\"", "float u(time, z, y, x)"};
    size_t i;
    (void)state;
    NEED_NCGEN();
    make_nc(p, sizeof p, "rt_in", NULL);
    snprintf(q, sizeof q, "%s/rt_out.nc", g_dir);
    ws_assert_ok(ws_grid_import_netcdf(p, &a, NULL));
    ws_assert_ok(ws_grid_export_netcdf(a, q, NULL));
    ws_assert_ok(ws_grid_import_netcdf(q, &b, NULL));
    check_desc(b);
    ws_grid_desc_init(&da);
    ws_grid_desc_init(&db);
    ws_assert_ok(ws_grid_get_desc(a, &da));
    ws_assert_ok(ws_grid_get_desc(b, &db));
    assert_string_equal(da.name, db.name);
    assert_int_equal(da.storage, db.storage);
    for (it = 0; it < NT; it++)
        for (var = 0; var < 4; var++) {
            ws_assert_ok(ws_grid_get_var(a, var, it, va));
            ws_assert_ok(ws_grid_get_var(b, var, it, vb));
            assert_memory_equal(va, vb, sizeof va); /* float in, float out */
        }
    /* The CF metadata a reader relies on. */
    for (i = 0; i < sizeof attrs / sizeof attrs[0]; i++) {
        snprintf(cmd, sizeof cmd, "ncdump -h '%s'", q);
        if (!file_contains(cmd, attrs[i]))
            fail_msg("ncdump -h %s lacks %s", q, attrs[i]);
    }
    /* ... and none it must not: a CF time coordinate (axis T or
     * standard_name time) needs "since <date>", which a grid cannot give */
    snprintf(cmd, sizeof cmd, "ncdump -h '%s'", q);
    if (file_contains(cmd, "time:axis") || file_contains(cmd, "time:standard_name"))
        fail_msg("%s claims a CF time coordinate without a reference date", q);
    /* The data as another reader sees them: ncdump's values of u and x,
     * in file order (time, z, y, x), against the formula. */
    {
        double vals[NT * NPTS], xs[NX];
        int ix, iy, iz;
        snprintf(cmd, sizeof cmd, "ncdump -v u '%s'", q);
        assert_int_equal(ncdump_values(cmd, "u", vals, NT * NPTS),
                         NT * NPTS);
        snprintf(cmd, sizeof cmd, "ncdump -v x '%s'", q);
        assert_int_equal(ncdump_values(cmd, "x", xs, NX), NX);
        for (ix = 0; ix < NX; ix++)
            ws_assert_near(xs[ix], X0 + ix * DX, 0, 0);
        for (it = 0; it < NT; it++)
            for (iz = 0; iz < NZ; iz++)
                for (iy = 0; iy < NY; iy++)
                    for (ix = 0; ix < NX; ix++)
                        ws_assert_near(
                            vals[ix + NX * (iy + NY * (iz + NZ * it))],
                            lin_u(X0 + ix * DX, Y0 + iy * DY, Z0 + iz * DZ,
                                  it * T1),
                            2e-6, 1e-6);
    }
    ws_grid_free(a);
    ws_grid_free(b);
}

/* A Q16 grid keeps its storage through NetCDF (global ws_storage). */
static void test_export_keeps_storage(void **state)
{
    ws_grid_desc d;
    ws_grid *g = NULL, *h = NULL;
    const double times[1] = {42.0};
    float vals[2 * 2 * 2], back[8];
    char q[256];
    int i;
    (void)state;
    ws_grid_desc_init(&d);
    d.nx = d.ny = d.nz = 2;
    d.nt = 1;
    d.spacing_m[0] = d.spacing_m[1] = 150;
    d.spacing_m[2] = 250;
    d.origin_m[2] = 0;
    d.storage = WS_STORE_Q16;
    strcpy(d.name, "q16 grid");
    ws_assert_ok(ws_grid_create(&d, times, &g, NULL));
    for (i = 0; i < 8; i++)
        vals[i] = (float)(i - 3) * 0.5f;
    ws_assert_ok(ws_grid_set_var(g, WS_VAR_V, 0, vals));
    snprintf(q, sizeof q, "%s/q16.nc", g_dir);
    ws_assert_ok(ws_grid_export_netcdf(g, q, NULL));
    ws_assert_ok(ws_grid_import_netcdf(q, &h, NULL));
    ws_grid_desc_init(&d);
    ws_assert_ok(ws_grid_get_desc(h, &d));
    assert_int_equal(d.storage, WS_STORE_Q16);
    assert_int_equal(d.has_reflectivity, 0);
    assert_string_equal(d.name, "q16 grid");
    ws_assert_ok(ws_grid_get_var(h, WS_VAR_V, 0, back));
    assert_memory_equal(vals, back, sizeof vals);
    ws_grid_free(g);
    ws_grid_free(h);
}

static void test_export_errors(void **state)
{
    char p[256];
    ws_grid *g = NULL;
    ws_error e;
    (void)state;
    NEED_NCGEN();
    make_nc(p, sizeof p, "exp_err", NULL);
    ws_assert_ok(ws_grid_import_netcdf(p, &g, NULL));
    assert_int_equal(ws_grid_export_netcdf(g, "/nonexistent/dir/out.nc", &e),
                     WS_E_IO);
    assert_non_null(strstr(e.message, "out.nc"));
    assert_int_equal(ws_grid_export_netcdf(g, NULL, &e), WS_E_NULL);
    ws_grid_free(g);
}

/* ---- table writer (trajectory output) ------------------------------------ */

static void test_table(void **state)
{
    const char *names[3] = {"t", "h", "V"};
    const char *units[3] = {"s", "m", NULL};
    const double data[4 * 3] = {0, 300, 70, 0.5, 299.5, 70.25,
                                1, 298.75, 70.5, 1.5, 297.5, 70.75};
    const char *dup[2] = {"t", "t"};
    char q[256], cmd[600];
    ws_error e;
    (void)state;
    snprintf(q, sizeof q, "%s/table.nc", g_dir);
    ws_assert_ok(ws__netcdf_write_table(q, 3, names, units, data, 4,
                                        "trajectory", &e));
    snprintf(cmd, sizeof cmd, "ncdump '%s'", q);
    assert_true(file_contains(cmd, "row = UNLIMITED ; // (4 currently)"));
    assert_true(file_contains(cmd, "t = 0, 0.5, 1, 1.5 ;"));
    assert_true(file_contains(cmd, "h = 300, 299.5, 298.75, 297.5 ;"));
    assert_true(file_contains(cmd, "V = 70, 70.25, 70.5, 70.75 ;"));
    assert_true(file_contains(cmd, "h:units = \"m\""));
    assert_true(file_contains(cmd, ":title = \"trajectory\""));
    assert_false(file_contains(cmd, "V:units"));
    ws_assert_ok(ws__netcdf_write_table(q, 3, names, NULL, NULL, 0, NULL,
                                        &e));
    assert_int_equal(ws__netcdf_write_table(q, 2, dup, NULL, data, 4, NULL,
                                            &e),
                     WS_E_INVALID);
    assert_non_null(strstr(e.message, "'t'"));
    /* The failed write left the previous (empty) table in place. */
    assert_true(file_contains(cmd, "row = UNLIMITED ; // (0 currently)"));
    assert_int_equal(ws__netcdf_write_table(q, 0, names, NULL, data, 4, NULL,
                                            &e),
                     WS_E_INVALID);
    assert_int_equal(ws__netcdf_write_table(q, 3, names, NULL, NULL, 4, NULL,
                                            &e),
                     WS_E_NULL);
    assert_int_equal(ws__netcdf_write_table("/nonexistent/t.nc", 3, names,
                                            NULL, data, 4, NULL, &e),
                     WS_E_IO);
}

/* ---- a build without NetCDF ------------------------------------------------ */

static void test_unsupported(void **state)
{
    ws_grid *g = NULL;
    ws_error e;
    const char *names[1] = {"t"};
    const double data[1] = {0};
    (void)state;
    assert_int_equal(ws_has_feature(WS_FEATURE_NETCDF), 0);
    assert_int_equal(ws_grid_import_netcdf("x.nc", &g, &e),
                     WS_E_UNSUPPORTED);
    assert_int_equal(e.code, WS_E_UNSUPPORTED);
    assert_non_null(strstr(e.message, "WITH_NETCDF=1"));
    assert_null(g);
    assert_int_equal(ws_grid_export_netcdf(NULL, "x.nc", &e),
                     WS_E_UNSUPPORTED);
    assert_int_equal(ws__netcdf_write_table("x.nc", 1, names, NULL, data, 1,
                                            NULL, &e),
                     WS_E_UNSUPPORTED);
}

int main(void)
{
    const struct CMUnitTest with[] = {
        cmocka_unit_test(test_import_fixture),
        cmocka_unit_test(test_import_mapping_between_nodes),
        cmocka_unit_test(test_import_units_converted),
        cmocka_unit_test(test_import_decreasing_axis_reversed),
        cmocka_unit_test(test_import_netcdf4_string_attributes),
        cmocka_unit_test(test_import_missing_reflectivity_floor),
        cmocka_unit_test(test_import_3d),
        cmocka_unit_test(test_import_errors),
        cmocka_unit_test(test_import_null),
        cmocka_unit_test(test_import_too_large),
        cmocka_unit_test(test_import_truncated_exported),
        cmocka_unit_test(test_import_truncated_records),
        cmocka_unit_test(test_import_hostile_counts),
        cmocka_unit_test(test_export_out_of_room),
        cmocka_unit_test(test_import_truncated_packed_records),
        cmocka_unit_test(test_export_spacing_exact),
        cmocka_unit_test(test_export_round_trip),
        cmocka_unit_test(test_export_keeps_storage),
        cmocka_unit_test(test_export_errors),
        cmocka_unit_test(test_table),
    };
    const struct CMUnitTest without[] = {
        cmocka_unit_test(test_unsupported),
    };
    if (!ws_has_feature(WS_FEATURE_NETCDF))
        return cmocka_run_group_tests(without, NULL, NULL);
    return cmocka_run_group_tests(with, setup, teardown);
}
