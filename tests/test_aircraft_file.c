/*
 * test_aircraft_file.c -- the aircraft file parser (src/ws_aircraft_file.c)
 * and the built-in copies (src/ws_aircraft_builtin.c): built-in text ==
 * data/aircraft/NAME.txt byte for byte, unit conversions, and one precise
 * error (code and line) per kind of defect; the writer
 * (ws_aircraft_format / ws_aircraft_save): every double back bit for bit,
 * in any locale, and its refusals.
 */
#include "test_util.h"
#include "ws_internal.h"

#include <locale.h>
#include <stdlib.h>
#include <unistd.h>

#ifndef WS_TEST_OUTDIR
#define WS_TEST_OUTDIR "build"
#endif

static const char *const NAMES[] = {"PA", "PA-TO", "EJ", "STOL"};

static char *read_file(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    char *buf;
    long n;
    assert_non_null(f);
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    fseek(f, 0, SEEK_SET);
    buf = malloc((size_t)n + 1);
    assert_non_null(buf);
    assert_int_equal(fread(buf, 1, (size_t)n, f), (size_t)n);
    fclose(f);
    buf[n] = '\0';
    *len = (size_t)n;
    return buf;
}

/* The built-in text joined into one malloc'd string. */
static char *builtin_text(const char *name, size_t *len)
{
    size_t n = 0, i, tot = 0;
    const char *const *lines = ws__aircraft_builtin_lines(name, &n);
    char *buf;
    assert_non_null(lines);
    for (i = 0; i < n; i++)
        tot += strlen(lines[i]);
    buf = malloc(tot + 1);
    assert_non_null(buf);
    tot = 0;
    for (i = 0; i < n; i++) {
        memcpy(buf + tot, lines[i], strlen(lines[i]));
        tot += strlen(lines[i]);
    }
    buf[tot] = '\0';
    *len = tot;
    return buf;
}

static void test_builtin_equals_file(void **state)
{
    size_t i;
    (void)state;
    for (i = 0; i < sizeof NAMES / sizeof NAMES[0]; i++) {
        char path[128];
        size_t nf, nb;
        char *ft, *bt;
        ws_aircraft a, b;
        ws_error err;
        snprintf(path, sizeof path, "data/aircraft/%s.txt", NAMES[i]);
        ft = read_file(path, &nf);
        bt = builtin_text(NAMES[i], &nb);
        if (nf != nb || memcmp(ft, bt, nf) != 0)
            fail_msg("%s differs from the built-in copy: rerun "
                     "tools/gen_builtin_aircraft.py", path);
        memset(&a, 0xA5, sizeof a);
        memset(&b, 0x5A, sizeof b);
        ws_assert_ok(ws_aircraft_load(path, &a, &err));
        ws_assert_ok(ws_aircraft_builtin(NAMES[i], &b, &err));
        assert_string_equal(a.name, NAMES[i]);
        assert_memory_equal(&a, &b, sizeof a);
        ws_assert_ok(ws_aircraft_check(&a, &err));
        free(ft);
        free(bt);
    }
}

/* Numbers of the appendix, converted by hand from the exact unit
 * definitions (not by the code under test). */
static void test_units_converted(void **state)
{
    ws_aircraft pa, ej;
    ws_error err;
    const double lb = 0.45359237, slugft2 = 14.59390293720636 * 0.3048 * 0.3048;
    (void)state;
    ws_assert_ok(ws_aircraft_builtin("PA", &pa, &err));
    ws_assert_near(pa.mass_kg, 141000.0 * lb, 0, 1e-14);
    ws_assert_near(pa.Iyy_kgm2, 4.5e6 * slugft2, 0, 1e-12);
    ws_assert_near(pa.wing_area_m2, 1560.0 * 0.09290304, 0, 1e-14);
    ws_assert_near(pa.span_m, 108.0 * 0.3048, 0, 1e-14);
    ws_assert_near(pa.thrust_max_N, 44560.0 * 4.4482216152605, 0, 1e-14);
    ws_assert_near(pa.thrust_incidence_rad, 2.0 * WS_PI / 180.0, 0, 1e-14);
    ws_assert_near(pa.aero.alpha_star_rad, 12.0 * WS_PI / 180.0, 0, 1e-14);
    ws_assert_near(pa.aero.CLa, 6.087677, 0, 1e-15);
    ws_assert_near(pa.engine_tau_s, 1.5, 0, 0);
    assert_int_equal(pa.engine_mode, WS_ENGINE_RATE);
    assert_int_equal(pa.aero.moment_axes, WS_AXES_BODY);
    ws_assert_ok(ws_aircraft_builtin("EJ", &ej, &err));
    /* L_T = 1.98 ft with a nose-down moment: thrust line above the cg */
    ws_assert_near(ej.thrust_z_m, -1.98 * 0.3048, 0, 1e-14);
    ws_assert_near(ej.Izx_kgm2, 5061.0 * slugft2, 0, 1e-12);
}

/* ---- a mutable copy of the PA text, line by line -------------------- */

/* PA text with the line starting with `key` (followed by blank or '=')
 * replaced by `repl` (NULL: dropped; repl may hold several lines).  Sets
 * *lineno to the replaced line's number. */
static char *pa_with(const char *key, const char *repl, long *lineno)
{
    size_t n = 0, i, cap = 1 << 16, len = 0, kl = strlen(key);
    const char *const *lines = ws__aircraft_builtin_lines("PA", &n);
    char *buf = malloc(cap);
    int found = 0;
    assert_non_null(buf);
    for (i = 0; i < n; i++) {
        const char *ln = lines[i];
        if (!found && strncmp(ln, key, kl) == 0
            && (ln[kl] == ' ' || ln[kl] == '=')) {
            found = 1;
            if (lineno)
                *lineno = (long)i + 1;
            if (repl) {
                memcpy(buf + len, repl, strlen(repl));
                len += strlen(repl);
            }
            continue;
        }
        memcpy(buf + len, ln, strlen(ln));
        len += strlen(ln);
    }
    if (!found)
        fail_msg("key %s not in PA.txt", key);
    buf[len] = '\0';
    return buf;
}

/* Parse text; expect `code` and "<text>:<line>:" plus `needle` in the
 * message; *out must be untouched. */
static void expect_error(const char *text, ws_status code, long line,
                         const char *needle)
{
    ws_aircraft out, before;
    ws_error err;
    char where[32];
    memset(&out, 0x3C, sizeof out);
    before = out;
    memset(&err, 0, sizeof err);
    assert_int_equal(ws_aircraft_parse(text, strlen(text), &out, &err), code);
    assert_int_equal(err.code, code);
    if (line > 0) {
        snprintf(where, sizeof where, "<text>:%ld:", line);
        if (!strstr(err.message, where))
            fail_msg("message '%s' lacks '%s'", err.message, where);
    }
    if (needle && !strstr(err.message, needle))
        fail_msg("message '%s' lacks '%s'", err.message, needle);
    assert_memory_equal(&out, &before, sizeof out);
}

static void test_error_unknown_key(void **state)
{
    long ln = 0;
    char *t = pa_with("CLq", "CLq = 0 /rad\nCLqq = 1 /rad\n", &ln);
    (void)state;
    expect_error(t, WS_E_FORMAT, ln + 1, "unknown key 'CLqq'");
    free(t);
}

static void test_error_missing_key(void **state)
{
    long ln = 0;
    char *t = pa_with("Cmq", NULL, &ln);
    size_t n = 0;
    (void)state;
    ws__aircraft_builtin_lines("PA", &n);
    /* reported at the last line (end of file) */
    expect_error(t, WS_E_FORMAT, (long)n - 1, "missing key 'Cmq'");
    free(t);
}

static void test_error_bad_unit(void **state)
{
    long ln = 0;
    char *t;
    (void)state;
    t = pa_with("mass", "mass = 141000 kt\n", &ln);
    expect_error(t, WS_E_FORMAT, ln, "bad unit 'kt' for 'mass'");
    free(t);
    t = pa_with("mass", "mass = 141000\n", &ln);
    expect_error(t, WS_E_FORMAT, ln, "'mass' needs a unit");
    free(t);
    t = pa_with("CL0", "CL0 = 0.7 /rad\n", &ln);
    expect_error(t, WS_E_FORMAT, ln, "bad unit '/rad' for 'CL0'");
    free(t);
    t = pa_with("CLa2", "CLa2 = -9 /rad\n", &ln);
    expect_error(t, WS_E_FORMAT, ln, "expected /rad^2 or /deg^2");
    free(t);
    t = pa_with("span", "span = 108ft\n", &ln);
    expect_error(t, WS_E_FORMAT, ln, "blank must separate");
    free(t);
}

static void test_error_nonfinite(void **state)
{
    long ln = 0;
    char *t;
    (void)state;
    t = pa_with("CLa", "CLa = nan /rad\n", &ln);
    expect_error(t, WS_E_NONFINITE, ln, "'CLa' is not finite");
    free(t);
    t = pa_with("CLa", "CLa = -Inf /rad\n", &ln);
    expect_error(t, WS_E_NONFINITE, ln, "'CLa' is not finite");
    free(t);
    t = pa_with("Iyy", "Iyy = 1.5e308 slug ft^2\n", &ln);
    expect_error(t, WS_E_NONFINITE, ln, "'Iyy' is not finite in SI");
    free(t);
    t = pa_with("CLa", "CLa = 1e999 /rad\n", &ln);
    expect_error(t, WS_E_NONFINITE, ln, "overflow");
    free(t);
    t = pa_with("CLa", "CLa = 0x1p3 /rad\n", &ln);
    expect_error(t, WS_E_FORMAT, ln, "blank must separate");
    free(t);
    t = pa_with("CLa", "CLa = six /rad\n", &ln);
    expect_error(t, WS_E_FORMAT, ln, "not a number");
    free(t);
}

static void test_error_duplicate(void **state)
{
    long ln = 0;
    char *t = pa_with("CLa", "CLa = 6 /rad\nCLa = 5 /rad\n", &ln);
    char first[64];
    (void)state;
    snprintf(first, sizeof first, "duplicate key 'CLa' (first on line %ld)",
             ln);
    expect_error(t, WS_E_FORMAT, ln + 1, first);
    free(t);
}

static void test_error_range_option_version(void **state)
{
    long ln = 0;
    char *t;
    (void)state;
    t = pa_with("mass", "mass = -5 lb\n", &ln);
    expect_error(t, WS_E_RANGE, ln, "'mass' must be > 0");
    free(t);
    t = pa_with("engine_tau", "engine_tau = 0 s\n", &ln);
    expect_error(t, WS_E_RANGE, ln, "'engine_tau' must be > 0");
    free(t);
    t = pa_with("engine_mode", "engine_mode = turbo\n", &ln);
    expect_error(t, WS_E_OPTION, ln, "engine_mode 'turbo'");
    free(t);
    t = pa_with("moment_axes", "moment_axes = wind\n", &ln);
    expect_error(t, WS_E_OPTION, ln, "moment_axes 'wind'");
    free(t);
    t = pa_with("format", "format = ws-aircraft 2\n", &ln);
    expect_error(t, WS_E_VERSION, ln, "version '2'");
    free(t);
    t = pa_with("format", "format = something\n", &ln);
    expect_error(t, WS_E_FORMAT, ln, "ws-aircraft 1");
    free(t);
    /* a key before the format line */
    t = pa_with("format", "name = X\n", &ln);
    expect_error(t, WS_E_FORMAT, ln, "first key must be 'format");
    free(t);
    /* no '=' */
    t = pa_with("span", "span 108 ft\n", &ln);
    expect_error(t, WS_E_FORMAT, ln, "expected 'key = value'");
    free(t);
    t = pa_with("span", "span =   # nothing\n", &ln);
    expect_error(t, WS_E_FORMAT, ln, "missing value for 'span'");
    free(t);
    /* whole-aircraft check: Izx^2 >= Ixx Izz */
    t = pa_with("Izx", "Izx = 3e6 slug ft^2\n", &ln);
    expect_error(t, WS_E_RANGE, 0, "Izx");
    free(t);
    /* thrust limits */
    t = pa_with("thrust_min", "thrust_min = 50000 lbf\n", &ln);
    expect_error(t, WS_E_RANGE, 0, "thrust limits");
    free(t);
    t = pa_with("name", "name = 0123456789012345678901234567890123\n", &ln);
    expect_error(t, WS_E_FORMAT, ln, "name longer");
    free(t);
}

static void test_error_bytes(void **state)
{
    ws_aircraft out;
    ws_error err;
    long ln = 0;
    char *t = pa_with("span", "span = 108 ft\n", &ln);
    size_t n = strlen(t);
    (void)state;
    t[5] = '\0';   /* a NUL inside the text */
    assert_int_equal(ws_aircraft_parse(t, n, &out, &err), WS_E_FORMAT);
    assert_non_null(strstr(err.message, "NUL"));
    free(t);
    t = pa_with("span", "span = 108 \001ft\n", &ln);
    expect_error(t, WS_E_FORMAT, ln, "control character");
    free(t);
}

static void test_accepted_variants(void **state)
{
    ws_aircraft ref, a;
    ws_error err;
    long ln = 0;
    char *t, *crlf;
    size_t i, j, n;
    (void)state;
    ws_assert_ok(ws_aircraft_builtin("PA", &ref, &err));
    /* per-degree derivatives, extra blanks, tabs, unit in SI */
    t = pa_with("CLa", "  CLa\t=\t0.10625 \t /deg   # per degree\n", &ln);
    ws_assert_ok(ws_aircraft_parse(t, strlen(t), &a, &err));
    ws_assert_near(a.aero.CLa, 0.10625 * 180.0 / WS_PI, 0, 1e-14);
    free(t);
    t = pa_with("CDa2", "CDa2 = 0.001 /deg^2\n", &ln);
    ws_assert_ok(ws_aircraft_parse(t, strlen(t), &a, &err));
    ws_assert_near(a.aero.CDa2, 0.001 * pow(180.0 / WS_PI, 2), 0, 1e-14);
    free(t);
    t = pa_with("mass", "mass = 63956.52417 kg\n", &ln);
    ws_assert_ok(ws_aircraft_parse(t, strlen(t), &a, &err));
    ws_assert_near(a.mass_kg, 63956.52417, 0, 0);
    free(t);
    {
        /* a long but finite number (100 digits; the line limit is 1024
         * bytes) is a number, and the trailing-dot and leading-dot forms
         * are too */
        char line[160];
        snprintf(line, sizeof line, "mass = 63500.%095d kg\n", 0);
        t = pa_with("mass", line, &ln);
        ws_assert_ok(ws_aircraft_parse(t, strlen(t), &a, &err));
        ws_assert_near(a.mass_kg, 63500.0, 0, 0);
        free(t);
        t = pa_with("mass", "mass = 63500. kg\n", &ln);
        ws_assert_ok(ws_aircraft_parse(t, strlen(t), &a, &err));
        ws_assert_near(a.mass_kg, 63500.0, 0, 0);
        free(t);
        t = pa_with("mass", "mass = .635E5 kg\n", &ln);
        ws_assert_ok(ws_aircraft_parse(t, strlen(t), &a, &err));
        ws_assert_near(a.mass_kg, 63500.0, 0, 0);
        free(t);
    }
    /* CRLF line endings and no final newline give the same aircraft */
    t = pa_with("span", "span = 108 ft\n", &ln);
    n = strlen(t);
    crlf = malloc(2 * n + 1);
    for (i = j = 0; i < n; i++) {
        if (t[i] == '\n')
            crlf[j++] = '\r';
        crlf[j++] = t[i];
    }
    crlf[j] = '\0';
    ws_assert_ok(ws_aircraft_parse(crlf, j - 2, &a, &err));
    assert_memory_equal(&a, &ref, sizeof a);
    free(crlf);
    free(t);
}

static void test_api_errors(void **state)
{
    ws_aircraft a;
    ws_error err;
    (void)state;
    assert_int_equal(ws_aircraft_load("data/aircraft/none.txt", &a, &err),
                     WS_E_IO);
    assert_non_null(strstr(err.message, "none.txt"));
    assert_int_equal(ws_aircraft_load("data/aircraft", &a, &err), WS_E_IO);
    assert_int_equal(ws_aircraft_builtin("B747", &a, &err), WS_E_OPTION);
    assert_non_null(strstr(err.message, "PA, PA-TO, EJ, STOL"));
    assert_int_equal(ws_aircraft_builtin(NULL, &a, &err), WS_E_NULL);
    assert_int_equal(ws_aircraft_parse(NULL, 0, &a, &err), WS_E_NULL);
    assert_int_equal(ws_aircraft_load(NULL, &a, NULL), WS_E_NULL);
    /* empty text: the first missing key is reported */
    assert_int_equal(ws_aircraft_parse("", 0, &a, &err), WS_E_FORMAT);
    assert_non_null(strstr(err.message, "missing key 'format'"));
}

/* ws_aircraft_load reads to the end of the stream (no ftell): a pipe
 * loads like the file, and the 1 MiB limit is counted on the bytes read.
 * Before, a pipe was "cannot determine the size". */
static void test_load_stream(void **state)
{
    ws_aircraft ac, a, b;
    ws_error err;
    char text[4096], path[64], src[64];
    size_t n = 0;
    int fds[2];
    FILE *f;
    (void)state;
    ws_assert_ok(ws_aircraft_builtin("EJ", &ac, &err));
    ws_assert_ok(ws_aircraft_format(&ac, text, sizeof text, &n, &err));
    ws_assert_ok(ws_aircraft_parse(text, n, &a, &err));
    /* a pipe the test fills first (the text fits its buffer); skipped
     * where there is no /proc */
    f = fopen("/proc/self/fd/0", "rb");
    if (f && pipe(fds) == 0) {
        fclose(f);
        assert_int_equal(write(fds[1], text, n), (long)n);
        close(fds[1]);
        snprintf(src, sizeof src, "/proc/self/fd/%d", fds[0]);
        memset(&b, 0x5A, sizeof b);
        if (ws_aircraft_load(src, &b, &err) != WS_OK)
            fail_msg("pipe: %s", err.message);
        close(fds[0]);
        assert_memory_equal(&a, &b, sizeof b);
    } else {
        if (f)
            fclose(f);
        print_message("no /proc/self/fd: pipe part skipped\n");
    }
    /* the size limit: 1 MiB is read (and then rejected by the parser for
     * its content), one byte more is "too large" and *out is unchanged */
    snprintf(path, sizeof path, "/tmp/ws_test_ac_big_%ld.txt",
             (long)getpid());
    {
        long k;
        f = fopen(path, "wb");
        assert_non_null(f);
        for (k = 0; k < (1L << 20); k++)
            fputc(k % 64 == 63 ? '\n' : '#', f);
        assert_int_equal(fclose(f), 0);
    }
    memcpy(&b, &a, sizeof b);
    assert_int_equal(ws_aircraft_load(path, &b, &err), WS_E_FORMAT);
    assert_null(strstr(err.message, "too large"));
    assert_non_null(strstr(err.message, "missing key"));
    f = fopen(path, "ab");
    assert_non_null(f);
    fputc('#', f);
    assert_int_equal(fclose(f), 0);
    assert_int_equal(ws_aircraft_load(path, &b, &err), WS_E_FORMAT);
    assert_non_null(strstr(err.message, "too large"));
    assert_non_null(strstr(err.message, path));
    assert_memory_equal(&a, &b, sizeof b);
    remove(path);
}

/* format -> parse gives the same struct, every byte (the parser zeroes
 * the name's tail, as the built-ins and ws_aircraft_generic have it) */
static void round_trip(const ws_aircraft *ac)
{
    size_t n = 0, n2 = 0;
    char *text;
    ws_aircraft back;
    ws_error err;
    ws_assert_ok(ws_aircraft_format(ac, NULL, 0, &n, &err));   /* size */
    assert_true(n > 1000 && n < 4096);
    text = malloc(n + 1);
    assert_non_null(text);
    ws_assert_ok(ws_aircraft_format(ac, text, n + 1, &n2, &err));
    assert_int_equal(n2, n);
    assert_int_equal(strlen(text), n);
    memset(&back, 0x5A, sizeof back);
    if (ws_aircraft_parse(text, n, &back, &err) != WS_OK)
        fail_msg("written text does not parse: %s\n%s", err.message, text);
    assert_memory_equal(ac, &back, sizeof back);
    free(text);
}

static void test_write_round_trip(void **state)
{
    ws_aircraft ac, back;
    ws_error err;
    const char *path = WS_TEST_OUTDIR "/test_aircraft_write.txt";
    size_t i;
    (void)state;
    for (i = 0; i < sizeof NAMES / sizeof NAMES[0]; i++) {
        ws_assert_ok(ws_aircraft_builtin(NAMES[i], &ac, &err));
        round_trip(&ac);
    }
    ws_aircraft_generic(&ac);
    round_trip(&ac);
    /* doubles that %.10g or a careless writer would change */
    ws_assert_ok(ws_aircraft_builtin("PA", &ac, &err));
    ac.mass_kg = nextafter(ac.mass_kg, 1e9);
    ac.Izx_kgm2 = -0.0;
    ac.thrust_z_m = 1e-310;                  /* subnormal */
    ac.aero.CL0 = 0.1;                       /* not exact in binary */
    ac.aero.Cm0 = -1.0 / 3.0;
    ac.aero.CLa2 = 4.9406564584124654e-324;  /* the least double */
    ac.aero.Cnr = -1.7976931348623157e308;   /* the largest */
    ac.aero.alpha_star_rad = nextafter(0.2, 0.0);
    strcpy(ac.name, "my jet (v2), 1/2-scale");
    round_trip(&ac);
    /* a sweep of random doubles through one coefficient, and the file */
    {
        uint64_t r = 0x9E3779B97F4A7C15u;
        int k;
        for (k = 0; k < 200; k++) {
            double v;
            r ^= r << 13; r ^= r >> 7; r ^= r << 17;
            memcpy(&v, &r, sizeof v);
            if (!isfinite(v))
                continue;
            ac.aero.Clp = v;
            round_trip(&ac);
        }
    }
    remove(path);
    ws_assert_ok(ws_aircraft_save(&ac, path, &err));
    ws_assert_ok(ws_aircraft_load(path, &back, &err));
    assert_memory_equal(&ac, &back, sizeof back);
    {
        FILE *f = fopen(WS_TEST_OUTDIR "/test_aircraft_write.txt.tmp", "rb");
        assert_null(f);   /* written via <path>.tmp, renamed */
    }
    remove(path);
}

/* A host that set a decimal-comma LC_NUMERIC still gets '.' in the file,
 * and the file still reads back exactly (the reader is locale-free). */
static void test_write_locale(void **state)
{
    ws_aircraft ac, back;
    ws_error err;
    char text[4096], probe[16];
    size_t n = 0;
    (void)state;
    if (!setlocale(LC_NUMERIC, "de_DE.UTF-8")) {
        skip();
        return;
    }
    snprintf(probe, sizeof probe, "%.1f", 0.5);
    if (strcmp(probe, "0,5") != 0) {
        setlocale(LC_NUMERIC, "C");
        skip();
        return;
    }
    ws_assert_ok(ws_aircraft_builtin("EJ", &ac, &err));
    ac.aero.CL0 = 0.123456789012345678;
    ws_assert_ok(ws_aircraft_format(&ac, text, sizeof text, &n, &err));
    ws_assert_ok(ws_aircraft_parse(text, n, &back, &err));
    setlocale(LC_NUMERIC, "C");
    {
        const char *l;   /* no decimal comma on any key line */
        for (l = text; *l; l = strchr(l, '\n') + 1) {
            const char *c = strchr(l, ',');
            if (*l != '#' && c && c < strchr(l, '\n'))
                fail_msg("comma in '%.60s'", l);
        }
    }
    assert_non_null(strstr(text, "CL0 = 0.12345678901234568\n"));
    assert_memory_equal(&ac, &back, sizeof back);
}

static void test_write_errors(void **state)
{
    ws_aircraft ac, bad;
    ws_error err;
    char buf[64], *text;
    size_t n = 7, need = 0;
    const char *path = WS_TEST_OUTDIR "/test_aircraft_keep.txt";
    (void)state;
    ws_assert_ok(ws_aircraft_builtin("STOL", &ac, &err));
    assert_int_equal(ws_aircraft_format(NULL, NULL, 0, &n, &err), WS_E_NULL);
    assert_int_equal(ws_aircraft_format(&ac, NULL, 0, NULL, &err), WS_E_NULL);
    assert_int_equal(ws_aircraft_save(NULL, path, &err), WS_E_NULL);
    assert_int_equal(ws_aircraft_save(&ac, NULL, &err), WS_E_NULL);
    assert_int_equal(n, 7);
    /* too small: WS_E_RANGE, the size reported, buf untouched */
    memset(buf, 'x', sizeof buf);
    assert_int_equal(ws_aircraft_format(&ac, buf, sizeof buf, &need, &err),
                     WS_E_RANGE);
    assert_true(need > sizeof buf);
    assert_non_null(strstr(err.message, "too small"));
    assert_int_equal(buf[0], 'x');
    assert_int_equal(buf[sizeof buf - 1], 'x');
    text = malloc(need + 1);
    assert_non_null(text);
    memset(text, 'x', need + 1);
    assert_int_equal(ws_aircraft_format(&ac, text, need, &n, &err),
                     WS_E_RANGE);          /* no room for the NUL */
    assert_int_equal(text[0], 'x');
    ws_assert_ok(ws_aircraft_format(&ac, text, need + 1, &n, &err));
    assert_int_equal(text[need], '\0');
    free(text);
    /* an aircraft ws_aircraft_check refuses: its code, nothing written */
    ws_assert_ok(ws_aircraft_save(&ac, path, &err));
    bad = ac;
    bad.mass_kg = -1.0;
    n = 7;
    assert_int_equal(ws_aircraft_format(&bad, NULL, 0, &n, &err),
                     ws_aircraft_check(&bad, NULL));
    assert_int_equal(n, 7);
    assert_int_not_equal(ws_aircraft_save(&bad, path, &err), WS_OK);
    {
        ws_aircraft back;
        ws_assert_ok(ws_aircraft_load(path, &back, &err));
        assert_memory_equal(&back, &ac, sizeof ac);   /* old file kept */
    }
    /* names the reader would change */
    {
        static const char *const names[] = {"", " lead", "trail\t", "a#b",
                                            "tab\there\x01"};
        size_t i;
        for (i = 0; i < sizeof names / sizeof names[0]; i++) {
            bad = ac;
            memset(bad.name, 0, sizeof bad.name);
            strcpy(bad.name, names[i]);
            if (ws_aircraft_check(&bad, NULL) != WS_OK)
                continue;    /* refused earlier, by the check */
            assert_int_equal(ws_aircraft_format(&bad, NULL, 0, &n, &err),
                             WS_E_FORMAT);
            assert_non_null(strstr(err.message, "name"));
        }
    }
    /* an unwritable place: WS_E_IO naming the path */
    assert_int_equal(ws_aircraft_save(&ac, WS_TEST_OUTDIR "/no/such/dir/a.txt",
                                      &err), WS_E_IO);
    assert_non_null(strstr(err.message, "no/such/dir"));
    remove(path);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_builtin_equals_file),
        cmocka_unit_test(test_units_converted),
        cmocka_unit_test(test_error_unknown_key),
        cmocka_unit_test(test_error_missing_key),
        cmocka_unit_test(test_error_bad_unit),
        cmocka_unit_test(test_error_nonfinite),
        cmocka_unit_test(test_error_duplicate),
        cmocka_unit_test(test_error_range_option_version),
        cmocka_unit_test(test_error_bytes),
        cmocka_unit_test(test_accepted_variants),
        cmocka_unit_test(test_api_errors),
        cmocka_unit_test(test_load_stream),
        cmocka_unit_test(test_write_round_trip),
        cmocka_unit_test(test_write_locale),
        cmocka_unit_test(test_write_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
