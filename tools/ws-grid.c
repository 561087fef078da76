/*
 * ws-grid -- inspect, make, convert and slice gridded winds.  A small CLI
 * over the public libwindshear API only (windshear.h); see doc/ws-grid.md.
 *
 *   ws-grid info FILE
 *   ws-grid synth SNAPSHOT OUT.wsg [--storage q16|f32]
 *   ws-grid convert IN OUT [--storage q16|f32]
 *   ws-grid slice FILE (--z M | --y M | --x M) [--time I]
 *                 [--var u|v|w|speed|dbz]
 *
 * Files are told apart by extension: .wsg is the library's binary format
 * (doc/file-format.md), .nc NetCDF (doc/netcdf.md).  Exit status: 0 on
 * success, 1 when the library reports an error (its message is printed)
 * or stdout could not be written, 2 for a usage error (including an OUT
 * of synth or convert that is neither .wsg nor .nc, and an unknown
 * snapshot name).  -h or --help anywhere prints the usage.
 */
#define _POSIX_C_SOURCE 200809L

#include "windshear.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define EXIT_USAGE 2

static const char USAGE[] =
    "usage: ws-grid COMMAND ARGS\n"
    "  info FILE                          dimensions, spacing, origin, times,\n"
    "                                     value ranges, storage, checksum\n"
    "  synth SNAPSHOT OUT.wsg [--storage q16|f32]\n"
    "                                     write a SYNTHETIC JAWS-like grid\n"
    "                                     (5AU1845 5AU1847 5AU1850 5AU1852 ALL)\n"
    "  convert IN OUT [--storage q16|f32] .wsg <-> .nc, by extension\n"
    "  slice FILE (--z M | --y M | --x M) [--time I] [--var u|v|w|speed|dbz]\n"
    "                                     CSV of the plane z = M (or y, x = M),\n"
    "                                     linear between grid planes\n"
    "FILE types: .wsg (libwindshear binary grid), .nc (NetCDF, CF layout).\n"
    "Site frame east-north-up: x east, y north, z up, w positive up; m, m/s.\n";

static int usage_error(const char *fmt, const char *arg)
{
    fprintf(stderr, "ws-grid: ");
    fprintf(stderr, fmt, arg);
    fprintf(stderr, "\n%s", USAGE);
    return EXIT_USAGE;
}

/* The library's message, prefixed with what failed unless the message
 * already names it (the loaders put the path in). */
static int lib_error(const char *what, ws_status rc, const ws_error *e)
{
    const char *msg = e && e->message[0] ? e->message : ws_strerror(rc);
    if (strstr(msg, what))
        fprintf(stderr, "ws-grid: %s (%s)\n", msg, ws_strerror(rc));
    else
        fprintf(stderr, "ws-grid: %s: %s (%s)\n", what, msg,
                ws_strerror(rc));
    return EXIT_FAILURE;
}

enum file_kind { KIND_UNKNOWN, KIND_WSG, KIND_NC };

static enum file_kind kind_of(const char *path)
{
    const char *dot = strrchr(path, '.');
    const char *slash = strrchr(path, '/');
    if (!dot || (slash && dot < slash))
        return KIND_UNKNOWN;
    if (!strcmp(dot, ".wsg"))
        return KIND_WSG;
    if (!strcmp(dot, ".nc") || !strcmp(dot, ".nc4") || !strcmp(dot, ".cdf"))
        return KIND_NC;
    return KIND_UNKNOWN;
}

/* Load by extension; prints the library's message on failure. */
static int open_grid(const char *path, ws_grid **g)
{
    ws_error e;
    ws_status rc;
    memset(&e, 0, sizeof e);
    switch (kind_of(path)) {
    case KIND_WSG: rc = ws_grid_load(path, g, &e); break;
    case KIND_NC: rc = ws_grid_import_netcdf(path, g, &e); break;
    default:
        fprintf(stderr, "ws-grid: %s: unknown file type (use .wsg or .nc)\n",
                path);
        return EXIT_FAILURE;
    }
    return rc == WS_OK ? 0 : lib_error(path, rc, &e);
}

static int write_grid(const ws_grid *g, const char *path)
{
    ws_error e;
    ws_status rc;
    memset(&e, 0, sizeof e);
    switch (kind_of(path)) {
    case KIND_WSG: rc = ws_grid_save(g, path, &e); break;
    case KIND_NC: rc = ws_grid_export_netcdf(g, path, &e); break;
    default:
        fprintf(stderr, "ws-grid: %s: unknown file type (use .wsg or .nc)\n",
                path);
        return EXIT_FAILURE;
    }
    return rc == WS_OK ? 0 : lib_error(path, rc, &e);
}

static int parse_storage(const char *s, int32_t *out)
{
    if (!strcmp(s, "q16"))
        *out = WS_STORE_Q16;
    else if (!strcmp(s, "f32"))
        *out = WS_STORE_F32;
    else
        return -1;
    return 0;
}

static int parse_double(const char *s, double *out)
{
    char *end;
    double v = strtod(s, &end);
    if (end == s || *end != '\0' || !isfinite(v))
        return -1;
    *out = v;
    return 0;
}

static int parse_index(const char *s, int32_t *out)
{
    char *end;
    long v = strtol(s, &end, 10);
    if (end == s || *end != '\0' || v < 0 || v > INT32_MAX)
        return -1;
    *out = (int32_t)v;
    return 0;
}

/* ---- info ---------------------------------------------------------------- */

/* The grid's name as printable ASCII: a name is the file's own bytes, and
 * a control character or escape sequence in it must not reach the
 * terminal (each such byte, and a backslash, is written as \xNN). */
static void print_name(const char *name)
{
    const unsigned char *p = (const unsigned char *)name;
    for (; *p; p++) {
        if (*p >= 0x20 && *p < 0x7f && *p != '\\')
            putchar(*p);
        else
            printf("\\x%02x", (unsigned)*p);
    }
}

static int cmd_info(int argc, char **argv)
{
    static const char *const var_names[4] = {"u", "v", "w", "dbz"};
    static const char *const var_units[4] = {"m/s", "m/s", "m/s", "dBZ"};
    ws_grid *g = NULL;
    ws_grid_desc d;
    float *a = NULL, *b = NULL;
    size_t n, i;
    int32_t it, var, nvar;
    double t, smin = HUGE_VAL, smax = -HUGE_VAL;
    int rc;

    if (argc != 1)
        return usage_error("info takes one FILE%s", "");
    if ((rc = open_grid(argv[0], &g)) != 0)
        return rc;
    ws_grid_get_desc(g, &d);
    n = (size_t)d.nx * (size_t)d.ny * (size_t)d.nz;
    nvar = d.has_reflectivity ? 4 : 3;
    printf("file       %s\n", argv[0]);
    if (kind_of(argv[0]) == KIND_WSG)
        printf("format     wsg, checksum ok (CRC-32 verified on load)\n");
    else
        printf("format     NetCDF (no checksum; CF layout, doc/netcdf.md)\n");
    fputs("name       ", stdout);
    print_name(d.name);
    putchar('\n');
    printf("storage    %s\n", d.storage == WS_STORE_Q16 ? "q16" : "f32");
    printf("dims       nx %d  ny %d  nz %d  nt %d  (%zu nodes)\n", (int)d.nx,
           (int)d.ny, (int)d.nz, (int)d.nt, n);
    printf("spacing_m  dx %g  dy %g  dz %g\n", d.spacing_m[0], d.spacing_m[1],
           d.spacing_m[2]);
    printf("origin_m   x %g  y %g  z %g  (site ENU of node 0,0,0)\n",
           d.origin_m[0], d.origin_m[1], d.origin_m[2]);
    printf("extent_m   x %g..%g  y %g..%g  z %g..%g\n", d.origin_m[0],
           d.origin_m[0] + d.spacing_m[0] * (d.nx - 1), d.origin_m[1],
           d.origin_m[1] + d.spacing_m[1] * (d.ny - 1), d.origin_m[2],
           d.origin_m[2] + d.spacing_m[2] * (d.nz - 1));
    printf("times_s   ");
    for (it = 0; it < d.nt; it++) {
        ws_grid_get_time(g, it, &t);
        printf(" %.9g", t);
    }
    printf("\n");
    printf("variable   min            max            (all snapshots)\n");
    a = malloc(n * sizeof *a);
    b = malloc(n * sizeof *b);
    if (!a || !b) {
        fprintf(stderr, "ws-grid: out of memory\n");
        rc = EXIT_FAILURE;
        goto done;
    }
    for (var = 0; var < nvar; var++) {
        double lo = HUGE_VAL, hi = -HUGE_VAL;
        for (it = 0; it < d.nt; it++) {
            ws_grid_get_var(g, var, it, a);
            for (i = 0; i < n; i++) {
                if (a[i] < lo) lo = a[i];
                if (a[i] > hi) hi = a[i];
            }
        }
        printf("%-10s %-14.7g %-14.7g %s\n", var_names[var], lo, hi,
               var_units[var]);
    }
    for (it = 0; it < d.nt; it++) {
        ws_grid_get_var(g, WS_VAR_U, it, a);
        ws_grid_get_var(g, WS_VAR_V, it, b);
        for (i = 0; i < n; i++) {
            double s = hypot(a[i], b[i]);
            if (s < smin) smin = s;
            if (s > smax) smax = s;
        }
    }
    printf("%-10s %-14.7g %-14.7g %s (horizontal)\n", "speed", smin, smax,
           "m/s");
    rc = 0;
done:
    free(a);
    free(b);
    ws_grid_free(g);
    return rc;
}

/* ---- synth / convert ------------------------------------------------------ */

static int cmd_synth(int argc, char **argv)
{
    const char *snap = NULL, *out = NULL;
    int32_t storage = -1;
    int k, rc;
    for (k = 0; k < argc; k++) {
        if (!strcmp(argv[k], "--storage")) {
            if (++k >= argc || parse_storage(argv[k], &storage) != 0)
                return usage_error("--storage needs q16 or f32%s", "");
        } else if (!snap) {
            snap = argv[k];
        } else if (!out) {
            out = argv[k];
        } else {
            return usage_error("synth: unexpected argument '%s'", argv[k]);
        }
    }
    if (!snap || !out)
        return usage_error("synth needs SNAPSHOT and OUT.wsg%s", "");
    if (kind_of(out) == KIND_UNKNOWN) /* as convert: a usage error */
        return usage_error("%s: OUT must end in .wsg or .nc", out);
    {
        ws_grid *g = NULL;
        ws_error e;
        ws_status st;
        memset(&e, 0, sizeof e);
        st = ws_jaws_synth(snap, &g, &e);
        if (st == WS_E_OPTION)   /* a misspelt name: the user's, not ours */
            return usage_error("%s", e.message);
        if (st != WS_OK)
            return lib_error(snap, st, &e);
        if (storage >= 0)
            ws_grid_set_storage(g, storage);
        rc = write_grid(g, out);
        ws_grid_free(g);
        return rc;
    }
}

static int cmd_convert(int argc, char **argv)
{
    const char *in = NULL, *out = NULL;
    int32_t storage = -1;
    ws_grid *g = NULL;
    int k, rc;
    for (k = 0; k < argc; k++) {
        if (!strcmp(argv[k], "--storage")) {
            if (++k >= argc || parse_storage(argv[k], &storage) != 0)
                return usage_error("--storage needs q16 or f32%s", "");
        } else if (!in) {
            in = argv[k];
        } else if (!out) {
            out = argv[k];
        } else {
            return usage_error("convert: unexpected argument '%s'", argv[k]);
        }
    }
    if (!in || !out)
        return usage_error("convert needs IN and OUT%s", "");
    if (kind_of(out) == KIND_UNKNOWN)
        return usage_error("%s: OUT must end in .wsg or .nc", out);
    if ((rc = open_grid(in, &g)) != 0)
        return rc;
    if (storage >= 0)
        ws_grid_set_storage(g, storage);
    rc = write_grid(g, out);
    ws_grid_free(g);
    return rc;
}

/* ---- slice ------------------------------------------------------------------ */

enum slice_var { SV_U, SV_V, SV_W, SV_SPEED, SV_DBZ };

/* Plane position -> lower index and weight along one axis; -1 outside. */
static int plane_at(double pos, double origin, double spacing, int32_t n,
                    int32_t *i0, double *f)
{
    double s = (pos - origin) / spacing;
    /* Accept the end planes despite rounding of pos (1e-9 of a cell). */
    if (s < -1e-9 || s > (double)(n - 1) + 1e-9)
        return -1;
    if (s < 0) s = 0;
    if (s > n - 1) s = n - 1;
    *i0 = (int32_t)floor(s);
    if (*i0 >= n - 1)
        *i0 = n - 2;
    *f = s - *i0;
    return 0;
}

static int cmd_slice(int argc, char **argv)
{
    static const char *const header[5] = {"u_mps", "v_mps", "w_mps",
                                          "speed_mps", "dbz"};
    const char *path = NULL;
    int axis = -1; /* 0 x, 1 y, 2 z: the axis held fixed */
    double pos = 0, f = 0;
    int32_t it = 0, i0 = 0, n[3];
    enum slice_var sv = SV_SPEED;
    ws_grid *g = NULL;
    ws_grid_desc d;
    float *vals[4] = {NULL, NULL, NULL, NULL};
    size_t nn;
    int k, rc = 0, nvar;

    for (k = 0; k < argc; k++) {
        const char *a = argv[k];
        if (!strcmp(a, "--x") || !strcmp(a, "--y") || !strcmp(a, "--z")) {
            if (axis >= 0)
                return usage_error("slice takes one of --x, --y, --z%s", "");
            axis = a[2] - 'x';
            if (++k >= argc || parse_double(argv[k], &pos) != 0)
                return usage_error("%s needs a position in metres", a);
        } else if (!strcmp(a, "--time")) {
            if (++k >= argc || parse_index(argv[k], &it) != 0)
                return usage_error("--time needs a snapshot index >= 0%s",
                                   "");
        } else if (!strcmp(a, "--var")) {
            const char *v = ++k < argc ? argv[k] : "";
            if (!strcmp(v, "u")) sv = SV_U;
            else if (!strcmp(v, "v")) sv = SV_V;
            else if (!strcmp(v, "w")) sv = SV_W;
            else if (!strcmp(v, "speed")) sv = SV_SPEED;
            else if (!strcmp(v, "dbz")) sv = SV_DBZ;
            else
                return usage_error("--var needs u, v, w, speed or dbz (got "
                                   "'%s')", v);
        } else if (!path && a[0] != '-') {
            path = a;
        } else {
            return usage_error("slice: unexpected argument '%s'", a);
        }
    }
    if (!path || axis < 0)
        return usage_error("slice needs FILE and one of --x, --y, --z%s", "");
    if ((rc = open_grid(path, &g)) != 0)
        return rc;
    ws_grid_get_desc(g, &d);
    n[0] = d.nx;
    n[1] = d.ny;
    n[2] = d.nz;
    nvar = d.has_reflectivity ? 4 : 3;
    if (it >= d.nt) {
        fprintf(stderr, "ws-grid: --time %d: the grid has %d snapshot(s)\n",
                (int)it, (int)d.nt);
        rc = EXIT_FAILURE;
        goto done;
    }
    if (sv == SV_DBZ && !d.has_reflectivity) {
        fprintf(stderr, "ws-grid: %s has no reflectivity\n", path);
        rc = EXIT_FAILURE;
        goto done;
    }
    if (plane_at(pos, d.origin_m[axis], d.spacing_m[axis], n[axis], &i0,
                 &f) != 0) {
        fprintf(stderr, "ws-grid: %c = %g m is outside the grid (%g..%g m)\n",
                'x' + axis, pos, d.origin_m[axis],
                d.origin_m[axis] + d.spacing_m[axis] * (n[axis] - 1));
        rc = EXIT_FAILURE;
        goto done;
    }
    nn = (size_t)d.nx * (size_t)d.ny * (size_t)d.nz;
    for (k = 0; k < nvar; k++) {
        vals[k] = malloc(nn * sizeof *vals[k]);
        if (!vals[k]) {
            fprintf(stderr, "ws-grid: out of memory\n");
            rc = EXIT_FAILURE;
            goto done;
        }
        ws_grid_get_var(g, k, it, vals[k]);
    }

    printf("x_m,y_m,z_m,%s\n", header[sv]);
    {
        /* The two free axes, slow then fast: z-slices run y then x,
         * vertical slices run z then the horizontal axis. */
        int slow = axis == 2 ? 1 : 2, fast = axis == 0 ? 1 : 0;
        int32_t a, b;
        for (a = 0; a < n[slow]; a++)
            for (b = 0; b < n[fast]; b++) {
                int32_t idx[3];
                double p[3], c[4] = {0, 0, 0, 0}, out;
                int j;
                idx[slow] = a;
                idx[fast] = b;
                for (j = 0; j < 2; j++) {
                    size_t node;
                    double wgt = j == 0 ? 1.0 - f : f;
                    idx[axis] = i0 + j;
                    node = (size_t)idx[0] +
                           (size_t)d.nx *
                               ((size_t)idx[1] + (size_t)d.ny * (size_t)idx[2]);
                    for (k = 0; k < nvar; k++)
                        c[k] += wgt * vals[k][node];
                }
                for (j = 0; j < 3; j++)
                    p[j] = d.origin_m[j] + d.spacing_m[j] * idx[j];
                p[axis] = pos;
                /* speed: horizontal |(u, v)| of the interpolated wind */
                out = sv == SV_SPEED ? hypot(c[0], c[1])
                      : sv == SV_DBZ ? c[3]
                                     : c[sv];
                printf("%.9g,%.9g,%.9g,%.7g\n", p[0], p[1], p[2], out);
            }
    }
done:
    for (k = 0; k < 4; k++)
        free(vals[k]);
    ws_grid_free(g);
    return rc;
}

static int is_help(const char *a)
{
    return !strcmp(a, "-h") || !strcmp(a, "--help");
}

/* An option that takes the next argument as its value (so that a value is
 * never taken for -h). */
static int takes_value(const char *a)
{
    static const char *const v[] = {"--storage", "--z", "--y", "--x",
                                    "--time", "--var"};
    size_t k;
    for (k = 0; k < sizeof v / sizeof v[0]; k++)
        if (!strcmp(a, v[k]))
            return 1;
    return 0;
}

static int run_command(int argc, char **argv)
{
    int k;
    if (argc < 2)
        return usage_error("missing COMMAND%s", "");
    /* -h/--help anywhere (ws-grid info --help), as in ws-fly */
    for (k = 1; k < argc; k++) {
        if (is_help(argv[k]) || (k == 1 && !strcmp(argv[k], "help"))) {
            fputs(USAGE, stdout);
            return 0;
        }
        if (takes_value(argv[k]))
            k++;
    }
    if (!strcmp(argv[1], "info"))
        return cmd_info(argc - 2, argv + 2);
    if (!strcmp(argv[1], "synth"))
        return cmd_synth(argc - 2, argv + 2);
    if (!strcmp(argv[1], "convert"))
        return cmd_convert(argc - 2, argv + 2);
    if (!strcmp(argv[1], "slice"))
        return cmd_slice(argc - 2, argv + 2);
    return usage_error("unknown command '%s'", argv[1]);
}

int main(int argc, char **argv)
{
    int rc = run_command(argc, argv);
    /* info, slice and help print on stdout: a full disk, a closed pipe or
     * /dev/full must not pass for success */
    if (fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(stderr, "ws-grid: error writing standard output\n");
        if (rc == 0)
            rc = EXIT_FAILURE;
    }
    return rc;
}
