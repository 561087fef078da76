/*
 * test_grid_io.c -- the grid file format (src/ws_grid_io.c,
 * doc/file-format.md): byte layout, CRC-32, round trips (F32 bit-exact,
 * Q16 within the documented bound), every loader error, and the fuzz seed
 * corpus (tests/fuzz/corpus, written by the independent Python writer
 * tests/fuzz/make_corpus.py) as a regression test.
 */
#define _POSIX_C_SOURCE 200809L
#include "test_util.h"

#include <dirent.h>
#include <float.h>
#include <limits.h>
#include <stdlib.h>
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#define CORPUS "tests/fuzz/corpus"

/* Bitwise CRC-32 straight from the specification (reflected 0xEDB88320,
 * init and final xor 0xFFFFFFFF), independent of the library's. */
static uint32_t crc32_ref(const unsigned char *p, size_t n)
{
    uint32_t c = 0xFFFFFFFFu;
    size_t i;
    int k;
    for (i = 0; i < n; i++) {
        c ^= p[i];
        for (k = 0; k < 8; k++)
            c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    }
    return c ^ 0xFFFFFFFFu;
}

static uint32_t le32(const unsigned char *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 |
           (uint32_t)p[3] << 24;
}
static uint64_t le64(const unsigned char *p)
{
    return (uint64_t)le32(p) | (uint64_t)le32(p + 4) << 32;
}
static double led(const unsigned char *p)
{
    uint64_t u = le64(p);
    double d;
    memcpy(&d, &u, sizeof d);
    return d;
}
static void put32(unsigned char *p, uint32_t v)
{
    int k;
    for (k = 0; k < 4; k++)
        p[k] = (unsigned char)(v >> (8 * k));
}
static void putd(unsigned char *p, double d)
{
    uint64_t u;
    int k;
    memcpy(&u, &d, sizeof u);
    for (k = 0; k < 8; k++)
        p[k] = (unsigned char)(u >> (8 * k));
}
static void fix_crc(unsigned char *b, size_t n)
{
    put32(b + n - 4, crc32_ref(b, n - 4));
}

static unsigned rng_state = 12345u;
static double urand(void)
{
    rng_state = rng_state * 1664525u + 1013904223u;
    return (rng_state >> 8) / 16777216.0;
}

/* A 5 x 4 x 3 grid, nt snapshots, random values of varied magnitude. */
static ws_grid *random_grid(int32_t nt, int dbz, int32_t storage)
{
    ws_grid_desc d;
    ws_grid *g = NULL;
    double times[4] = {-30.0, 90.0, 91.5, 400.0};
    float v[60];
    int32_t it, var, i;
    ws_grid_desc_init(&d);
    d.nx = 5;
    d.ny = 4;
    d.nz = 3;
    d.nt = nt;
    d.origin_m[0] = -1234.5;
    d.origin_m[1] = 678.25;
    d.origin_m[2] = 10.0;
    d.spacing_m[0] = 150.0;
    d.spacing_m[1] = 149.9;
    d.spacing_m[2] = 250.0;
    d.has_reflectivity = dbz;
    d.storage = storage;
    strcpy(d.name, "round trip");
    ws_assert_ok(ws_grid_create(&d, times, &g, NULL));
    for (it = 0; it < nt; it++)
        for (var = 0; var < 3 + dbz; var++) {
            double mag = var == 0 ? 1e-3 : var == 1 ? 30.0 : 1e4;
            for (i = 0; i < 60; i++)
                v[i] = (float)(mag * (2.0 * urand() - 1.0) + var);
            ws_assert_ok(ws_grid_set_var(g, var, it, v));
        }
    return g;
}

static unsigned char *encode(const ws_grid *g, size_t *n)
{
    unsigned char *b;
    ws_assert_ok(ws_grid_save_buffer(g, NULL, 0, n, NULL));
    b = malloc(*n);
    ws_assert_ok(ws_grid_save_buffer(g, b, *n, n, NULL));
    return b;
}

static void test_crc_reference(void **state)
{
    (void)state;
    /* the CRC-32 check value of the specification */
    assert_int_equal(crc32_ref((const unsigned char *)"123456789", 9),
                     0xCBF43926u);
}

/* The writer's bytes are where doc/file-format.md says. */
static void test_byte_layout(void **state)
{
    ws_grid *g = random_grid(2, 1, WS_STORE_Q16);
    size_t n;
    unsigned char *b = encode(g, &n);
    const unsigned char magic[8] = {0x89, 'W', 'S', 'G', 13, 10, 0x1A, 10};
    size_t nnode = 60, nvar = 4;
    (void)state;
    assert_int_equal(n, 160 + 8 * 2 + 16 * 2 * nvar + 2 * 2 * nvar * nnode +
                            4);
    assert_memory_equal(b, magic, 8);
    assert_int_equal(le32(b + 8), 1);       /* version */
    assert_int_equal(le32(b + 12), 1);      /* flags: reflectivity */
    assert_int_equal(le32(b + 16), 1);      /* storage Q16 */
    assert_int_equal(le32(b + 20), 5);      /* nx */
    assert_int_equal(le32(b + 24), 4);      /* ny */
    assert_int_equal(le32(b + 28), 3);      /* nz */
    assert_int_equal(le32(b + 32), 2);      /* nt */
    assert_int_equal(le32(b + 36), 0);      /* reserved */
    assert_true(led(b + 40) == -1234.5);    /* origin x */
    assert_true(led(b + 56) == 10.0);       /* origin z */
    assert_true(led(b + 72) == 149.9);      /* spacing y */
    assert_string_equal((const char *)b + 88, "round trip");
    assert_int_equal(b[88 + 63], 0);
    assert_true(le64(b + 152) == (uint64_t)n);
    assert_true(led(b + 160) == -30.0);
    assert_true(led(b + 168) == 90.0);
    /* Q16 offset of u, snapshot 0 = the minimum of u */
    {
        float u[60];
        double mn = 1e30;
        int i;
        ws_assert_ok(ws_grid_get_var(g, WS_VAR_U, 0, u));
        for (i = 0; i < 60; i++)
            mn = u[i] < mn ? u[i] : mn;
        assert_true(led(b + 176) == mn);
    }
    assert_int_equal(le32(b + n - 4), crc32_ref(b, n - 4));
    free(b);
    ws_grid_free(g);
}

static void test_roundtrip_f32(void **state)
{
    ws_grid *g = random_grid(3, 1, WS_STORE_F32), *h = NULL;
    ws_grid_desc dg, dh;
    size_t n;
    unsigned char *b = encode(g, &n);
    float a[60], c[60];
    int32_t it, var;
    double ta, tb;
    (void)state;
    ws_assert_ok(ws_grid_load_buffer(b, n, &h, NULL));
    ws_assert_ok(ws_grid_get_desc(g, &dg));
    ws_assert_ok(ws_grid_get_desc(h, &dh));
    assert_memory_equal(&dg, &dh, sizeof dg);
    for (it = 0; it < 3; it++) {
        ws_assert_ok(ws_grid_get_time(g, it, &ta));
        ws_assert_ok(ws_grid_get_time(h, it, &tb));
        assert_true(ta == tb);
        for (var = 0; var < 4; var++) {
            ws_assert_ok(ws_grid_get_var(g, var, it, a));
            ws_assert_ok(ws_grid_get_var(h, var, it, c));
            assert_memory_equal(a, c, sizeof a); /* bit-exact */
        }
    }
    free(b);
    ws_grid_free(h);
    ws_grid_free(g);
}

static void test_roundtrip_file(void **state)
{
    ws_grid *g = random_grid(2, 0, WS_STORE_F32), *h = NULL;
    char path[64];
    float a[60], c[60];
    ws_error e;
    (void)state;
    snprintf(path, sizeof path, "/tmp/ws_test_grid_io_%ld.wsg",
             (long)getpid());
    ws_assert_ok(ws_grid_save(g, path, &e));
    ws_assert_ok(ws_grid_load(path, &h, &e));
    ws_assert_ok(ws_grid_get_var(g, WS_VAR_W, 1, a));
    ws_assert_ok(ws_grid_get_var(h, WS_VAR_W, 1, c));
    assert_memory_equal(a, c, sizeof a);
    remove(path);
    ws_grid_free(h);
    ws_grid_free(g);
}

/* Q16: |x - decoded| <= scale/2 + 2^-24 max|x| per variable and snapshot,
 * scale = (max - min) / 65535; the minimum is exact. */
static void test_roundtrip_q16_bound(void **state)
{
    ws_grid *g = random_grid(3, 1, WS_STORE_Q16), *h = NULL;
    size_t n;
    unsigned char *b = encode(g, &n);
    float a[60], c[60];
    int32_t it, var, i;
    (void)state;
    ws_assert_ok(ws_grid_load_buffer(b, n, &h, NULL));
    for (it = 0; it < 3; it++)
        for (var = 0; var < 4; var++) {
            double mn = 1e300, mx = -1e300, scale, bound, worst = 0;
            ws_assert_ok(ws_grid_get_var(g, var, it, a));
            ws_assert_ok(ws_grid_get_var(h, var, it, c));
            for (i = 0; i < 60; i++) {
                mn = a[i] < mn ? a[i] : mn;
                mx = a[i] > mx ? a[i] : mx;
            }
            scale = (mx - mn) / 65535.0;
            bound = scale / 2 + ldexp(fmax(fabs(mn), fabs(mx)), -24);
            for (i = 0; i < 60; i++) {
                double err = fabs((double)a[i] - (double)c[i]);
                worst = err > worst ? err : worst;
                if (a[i] == mn)
                    assert_true(c[i] == a[i]);
            }
            if (!(worst <= bound))
                fail_msg("var %d it %d: error %g > bound %g", (int)var,
                         (int)it, worst, bound);
            /* and the quantisation is really 16-bit, not exact */
            if (var == 2)
                assert_true(worst > scale / 100);
        }
    free(b);
    ws_grid_free(h);
    ws_grid_free(g);
}

static void test_q16_constant_exact(void **state)
{
    ws_grid *g = random_grid(1, 0, WS_STORE_Q16), *h = NULL;
    float v[60], c[60];
    size_t n;
    unsigned char *b;
    int i;
    (void)state;
    for (i = 0; i < 60; i++)
        v[i] = -7.125f;
    ws_assert_ok(ws_grid_set_var(g, WS_VAR_V, 0, v));
    b = encode(g, &n);
    ws_assert_ok(ws_grid_load_buffer(b, n, &h, NULL));
    ws_assert_ok(ws_grid_get_var(h, WS_VAR_V, 0, c));
    assert_memory_equal(v, c, sizeof v);
    free(b);
    ws_grid_free(h);
    ws_grid_free(g);
}

/* Edit an encoded F32 grid (3 snapshots + dbz), fix the CRC, expect code. */
typedef void (*edit_fn)(unsigned char *b, size_t *n);

static void expect_load(const unsigned char *b, size_t n, ws_status want,
                        const char *what)
{
    ws_grid *h = (ws_grid *)0x1;
    ws_error e;
    ws_status rc;
    memset(&e, 0, sizeof e);
    rc = ws_grid_load_buffer(b, n, &h, &e);
    if (rc != want)
        fail_msg("%s: got %d (%s: %s), want %d", what, (int)rc,
                 ws_strerror(rc), e.message, (int)want);
    if (rc == WS_OK) {
        ws_grid_free(h);
        return;
    }
    assert_null(h);
    assert_int_equal(e.code, want);
    assert_true(strlen(e.message) > 10);
}

/* The same bytes through ws_grid_load from a file and from a pipe: the
 * file loader reads the stream to its end (no ftell), so a pipe loads like
 * a file and the size checks give the buffer loader's codes.  Before, a
 * pipe could not be sized ("cannot determine the size"). */
static void expect_load_stream(const unsigned char *b, size_t n,
                               ws_status want, const char *what,
                               const char *needle)
{
    char path[64];
    FILE *f;
    int k;
    snprintf(path, sizeof path, "/tmp/ws_test_grid_stream_%ld.wsg",
             (long)getpid());
    f = fopen(path, "wb");
    assert_non_null(f);
    assert_int_equal(fwrite(b, 1, n, f), n);
    assert_int_equal(fclose(f), 0);
    for (k = 0; k < 2; k++) {
        char src[64];
        int fds[2] = {-1, -1};
        ws_grid *h = (ws_grid *)0x1;
        ws_error e;
        ws_status rc;
        if (k == 0) {
            snprintf(src, sizeof src, "%s", path);
        } else {
            /* a pipe the test fills first: the grid fits its buffer */
            FILE *probe;
            if (n > 4096 || pipe(fds) != 0)
                break;
            snprintf(src, sizeof src, "/proc/self/fd/%d", fds[0]);
            probe = fopen("/proc/self/fd/0", "rb");
            if (!probe) { /* no /proc here: the pipe part is skipped */
                close(fds[0]);
                close(fds[1]);
                break;
            }
            fclose(probe);
            assert_int_equal(write(fds[1], b, n), (long)n);
            close(fds[1]);
        }
        memset(&e, 0, sizeof e);
        rc = ws_grid_load(src, &h, &e);
        if (fds[0] >= 0)
            close(fds[0]);
        if (rc != want)
            fail_msg("%s (%s): got %d (%s: %s), want %d", what,
                     k ? "pipe" : "file", (int)rc, ws_strerror(rc),
                     e.message, (int)want);
        if (rc == WS_OK) {
            ws_grid_free(h);
            continue;
        }
        assert_null(h);
        assert_non_null(strstr(e.message, src));
        if (!strstr(e.message, needle))
            fail_msg("%s (%s): '%s' lacks '%s'", what, k ? "pipe" : "file",
                     e.message, needle);
    }
    remove(path);
}

static void test_corrupt_via_file_and_pipe(void **state)
{
    ws_grid *g = random_grid(1, 0, WS_STORE_Q16);
    size_t n, i;
    unsigned char *b0 = encode(g, &n), *b = malloc(n + 16);
    (void)state;
    assert_true(n <= 4096);  /* the pipe part needs it */
    memcpy(b, b0, n);
    expect_load_stream(b, n, WS_OK, "pristine", "");
    for (i = 0; i < 164; i += 41)
        expect_load_stream(b, i, WS_E_FORMAT, "short", "short");
    b[3] = 'X';
    expect_load_stream(b, n, WS_E_FORMAT, "magic", "magic");
    memcpy(b, b0, n);
    put32(b + 8, 7);
    expect_load_stream(b, n, WS_E_VERSION, "version", "version");
    memcpy(b, b0, n);
    expect_load_stream(b, n - 1, WS_E_FORMAT, "truncated", "truncated");
    expect_load_stream(b, 200 < n ? 200 : n - 1, WS_E_FORMAT, "truncated",
                       "truncated");
    memset(b + n, 0, 16);
    expect_load_stream(b, n + 1, WS_E_FORMAT, "trailing", "trailing");
    expect_load_stream(b, n + 16, WS_E_FORMAT, "trailing", "trailing");
    /* a CRC error still comes from the buffer loader */
    b[n - 10] ^= 1;
    expect_load_stream(b, n, WS_E_CHECKSUM, "crc", "CRC-32");
    free(b);
    free(b0);
    ws_grid_free(g);
}

static void test_corrupt_in_c(void **state)
{
    ws_grid *g = random_grid(3, 1, WS_STORE_F32);
    size_t n, i;
    unsigned char *b0 = encode(g, &n), *b = malloc(n + 16);
    (void)state;
#define FRESH() memcpy(b, b0, n)
    FRESH();
    expect_load(b, n, WS_OK, "pristine");
    for (i = 0; i < 164; i += 20)
        expect_load(b, i, WS_E_FORMAT, "short");
    FRESH();
    b[3] = 'X';
    expect_load(b, n, WS_E_FORMAT, "magic");
    FRESH();
    put32(b + 8, 7);
    fix_crc(b, n);
    expect_load(b, n, WS_E_VERSION, "version");
    FRESH();
    expect_load(b, n - 1, WS_E_FORMAT, "truncated");
    memset(b + n, 0, 16);
    expect_load(b, n + 16, WS_E_FORMAT, "trailing");
    /* every single-bit flip anywhere is caught (mostly by the CRC) */
    for (i = 0; i < n; i += 7) {
        FRESH();
        b[i] ^= (unsigned char)(1u << (i % 8));
        {
            ws_grid *h = NULL;
            assert_true(ws_grid_load_buffer(b, n, &h, NULL) != WS_OK);
            assert_null(h);
        }
    }
    FRESH();
    b[200] ^= 4;
    expect_load(b, n, WS_E_CHECKSUM, "flip");
    FRESH();
    put32(b + 28, 2); /* nz 3 -> 2, consistent CRC: sizes disagree */
    fix_crc(b, n);
    expect_load(b, n, WS_E_FORMAT, "dims");
    FRESH();
    put32(b + 20, 1);
    fix_crc(b, n);
    expect_load(b, n, WS_E_RANGE, "nx = 1");
    FRESH();
    put32(b + 20, 0xFFFFFFFFu);
    fix_crc(b, n);
    expect_load(b, n, WS_E_RANGE, "nx huge");
    FRESH();
    putd(b + 64, 0.0);
    fix_crc(b, n);
    expect_load(b, n, WS_E_RANGE, "dx = 0");
    FRESH();
    putd(b + 48, NAN);
    fix_crc(b, n);
    expect_load(b, n, WS_E_NONFINITE, "origin");
    FRESH();
    putd(b + 160 + 16, 90.0); /* t2 = t1 */
    fix_crc(b, n);
    expect_load(b, n, WS_E_RANGE, "times");
    FRESH();
    put32(b + n - 8, 0x7FC00000u); /* last dbz value NaN */
    fix_crc(b, n);
    expect_load(b, n, WS_E_NONFINITE, "value");
#undef FRESH
    free(b);
    free(b0);
    ws_grid_free(g);
    /* the order of rows 17a and 19 (doc/file-format.md section 3): an
     * overflowing snapshot interval is reported before a bad Q16 scale */
    {
        ws_grid *q = random_grid(2, 0, WS_STORE_Q16), *h = NULL;
        unsigned char *bq = encode(q, &n);
        ws_error e;
        putd(bq + 160, -1.7e308);
        putd(bq + 168, 1.7e308);      /* t1 - t0 overflows */
        putd(bq + 176 + 8, -1.0);     /* scale of u, snapshot 0 */
        fix_crc(bq, n);
        assert_int_equal(ws_grid_load_buffer(bq, n, &h, &e), WS_E_RANGE);
        if (!strstr(e.message, "interval"))
            fail_msg("expected the interval error first, got '%s'",
                     e.message);
        assert_null(h);
        free(bq);
        ws_grid_free(q);
    }
}

static void test_null_and_io(void **state)
{
    ws_grid *g = random_grid(1, 0, WS_STORE_F32), *h = NULL;
    ws_error e;
    size_t n = 0;
    unsigned char small[10];
    (void)state;
    assert_int_equal(ws_grid_load_buffer(NULL, 10, &h, &e), WS_E_NULL);
    assert_int_equal(ws_grid_load_buffer(small, 10, NULL, &e), WS_E_NULL);
    assert_int_equal(ws_grid_load(NULL, &h, &e), WS_E_NULL);
    assert_int_equal(ws_grid_load("x", NULL, &e), WS_E_NULL);
    h = (ws_grid *)&e;   /* a failure sets *out NULL */
    assert_int_equal(ws_grid_load("/nonexistent/grid.wsg", &h, &e), WS_E_IO);
    assert_non_null(strstr(e.message, "/nonexistent/grid.wsg"));
    assert_null(h);
    /* a directory is an I/O error, not a huge allocation */
    h = (ws_grid *)&e;
    assert_int_equal(ws_grid_load("data", &h, &e), WS_E_IO);
    assert_null(h);
    assert_int_equal(ws_grid_save(NULL, "x", &e), WS_E_NULL);
    assert_int_equal(ws_grid_save(g, NULL, &e), WS_E_NULL);
    assert_int_equal(ws_grid_save(g, "/nonexistent/dir/g.wsg", &e), WS_E_IO);
    assert_int_equal(ws_grid_save_buffer(g, NULL, 0, NULL, &e), WS_E_NULL);
    assert_int_equal(ws_grid_save_buffer(NULL, NULL, 0, &n, &e), WS_E_NULL);
    ws_assert_ok(ws_grid_save_buffer(g, NULL, 0, &n, &e));
    assert_int_equal(n, 160 + 8 + 3 * 60 * 4 + 4);
    assert_int_equal(ws_grid_save_buffer(g, small, sizeof small, &n, &e),
                     WS_E_RANGE);
    /* a loader error via a file carries the file name */
    {
        char path[64];
        FILE *f;
        snprintf(path, sizeof path, "/tmp/ws_test_grid_bad_%ld.wsg",
                 (long)getpid());
        f = fopen(path, "wb");
        assert_non_null(f);
        fputs("not a grid", f);
        fclose(f);
        assert_int_equal(ws_grid_load(path, &h, &e), WS_E_FORMAT);
        assert_non_null(strstr(e.message, path));
        assert_non_null(strstr(e.message, "short"));
        remove(path);
    }
    /* A huge file that is not a grid is refused from its header, before
     * it is read: a sparse 1 TiB file of zeros gives "bad magic", where
     * reading it whole first ended in WS_E_NOMEM. */
    {
        char path[64];
        FILE *f;
        int made = 0;
        struct rlimit fl;
        snprintf(path, sizeof path, "/tmp/ws_test_grid_huge_%ld.wsg",
                 (long)getpid());
        f = fopen(path, "wb");
        assert_non_null(f);
        /* ftruncate makes a sparse file without writing; only where the
         * size limit allows it (a limit would raise SIGXFSZ) and off_t
         * can hold it */
#if LONG_MAX > 2147483647L
        if (getrlimit(RLIMIT_FSIZE, &fl) == 0 && fl.rlim_cur == RLIM_INFINITY
            && sizeof(off_t) >= 8)
            made = ftruncate(fileno(f), (off_t)1 << 40) == 0;
#else
        (void)fl;
#endif
        made = (fclose(f) == 0) && made;
        if (made) {
            h = (ws_grid *)&e;
            assert_int_equal(ws_grid_load(path, &h, &e), WS_E_FORMAT);
            assert_null(h);
            assert_non_null(strstr(e.message, "bad magic"));
            assert_non_null(strstr(e.message, path));
        } else {
            print_message("no sparse 1 TiB file here: part skipped\n");
        }
        remove(path);
    }
    ws_grid_free(g);
}

/* ws_grid_save is atomic: with a file-size limit below the new file's
 * size the save fails with WS_E_IO and the grid already at path still
 * loads, unchanged (it used to be cut to the limit), with no .tmp left. */
static void test_save_is_atomic(void **state)
{
    ws_grid *small = random_grid(1, 0, WS_STORE_F32);
    ws_grid *big = random_grid(4, 1, WS_STORE_F32), *back = NULL;
    char path[64], tmp[80];
    struct rlimit old, lim;
    void (*prev)(int);
    ws_error e;
    ws_status rc;
    size_t n_small = 0, n_big = 0;
    FILE *f;
    (void)state;
    ws_assert_ok(ws_grid_save_buffer(small, NULL, 0, &n_small, NULL));
    ws_assert_ok(ws_grid_save_buffer(big, NULL, 0, &n_big, NULL));
    assert_true(n_big > n_small + 100);
    snprintf(path, sizeof path, "/tmp/ws_test_grid_atomic_%ld.wsg",
             (long)getpid());
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    ws_assert_ok(ws_grid_save(small, path, &e));
    if (getrlimit(RLIMIT_FSIZE, &old) != 0) {
        remove(path);
        skip();
    }
    lim = old;
    lim.rlim_cur = (rlim_t)(n_small + 16);
    prev = signal(SIGXFSZ, SIG_IGN);  /* a write past the limit fails */
    if (setrlimit(RLIMIT_FSIZE, &lim) != 0) {
        signal(SIGXFSZ, prev);
        remove(path);
        skip();
    }
    rc = ws_grid_save(big, path, &e);
    setrlimit(RLIMIT_FSIZE, &old);
    signal(SIGXFSZ, prev);
    assert_int_equal(rc, WS_E_IO);
    ws_assert_ok(ws_grid_load(path, &back, &e));
    {
        ws_grid_desc d;
        ws_grid_desc_init(&d);
        ws_assert_ok(ws_grid_get_desc(back, &d));
        assert_int_equal(d.nt, 1);      /* the small grid, whole */
    }
    f = fopen(tmp, "rb");
    assert_null(f);
    ws_grid_free(back);
    remove(path);
    ws_grid_free(small);
    ws_grid_free(big);
}

static unsigned char *read_all(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    unsigned char *b;
    long len;
    if (!f)
        fail_msg("cannot open %s", path);
    fseek(f, 0, SEEK_END);
    len = ftell(f);
    fseek(f, 0, SEEK_SET);
    b = malloc((size_t)len + 1);
    *n = fread(b, 1, (size_t)len, f);
    fclose(f);
    return b;
}

/* Every corpus file through load_buffer and load: the status that the
 * independent writer says the file must produce. */
static void test_corpus_manifest(void **state)
{
    FILE *m = fopen(CORPUS "/MANIFEST", "r");
    char line[256], name[200], path[300];
    int code, count = 0, ok_files = 0;
    (void)state;
    assert_non_null(m);
    while (fgets(line, sizeof line, m)) {
        size_t n;
        unsigned char *b;
        ws_grid *h = NULL;
        ws_error e;
        ws_status rc;
        if (line[0] == '#' || sscanf(line, "%199s %d", name, &code) != 2)
            continue;
        snprintf(path, sizeof path, "%s/%s", CORPUS, name);
        b = read_all(path, &n);
        rc = ws_grid_load_buffer(b, n, &h, &e);
        if (rc != code)
            fail_msg("%s: load_buffer gave %d (%s), manifest says %d", name,
                     (int)rc, rc ? e.message : "ok", code);
        if (rc == WS_OK) {
            /* canonical: re-encoding a valid file gives the same bytes
             * (Q16 files carry the Python writer's own scales, so only
             * F32 is compared) */
            ws_grid_desc d;
            ws_assert_ok(ws_grid_get_desc(h, &d));
            if (d.storage == WS_STORE_F32) {
                size_t n2;
                unsigned char *b2 = encode(h, &n2);
                assert_int_equal(n2, n);
                assert_memory_equal(b2, b, n);
                free(b2);
            }
            ws_grid_free(h);
            ok_files++;
        }
        rc = ws_grid_load(path, &h, &e);
        assert_int_equal(rc, code);
        ws_grid_free(h);
        free(b);
        count++;
    }
    fclose(m);
    assert_true(count >= 40);
    assert_true(ok_files >= 4);
}

/* Any other file in the corpus (e.g. saved fuzzer findings) must load or
 * fail cleanly. */
static void test_corpus_all_files(void **state)
{
    DIR *dir = opendir(CORPUS);
    struct dirent *ent;
    char path[600];
    int count = 0;
    (void)state;
    assert_non_null(dir);
    while ((ent = readdir(dir)) != NULL) {
        size_t n;
        unsigned char *b;
        ws_grid *h = NULL;
        ws_status rc;
        if (ent->d_name[0] == '.')
            continue;
        snprintf(path, sizeof path, "%s/%s", CORPUS, ent->d_name);
        b = read_all(path, &n);
        rc = ws_grid_load_buffer(b, n, &h, NULL);
        assert_true(rc == WS_OK || rc < 0);
        assert_true((rc == WS_OK) == (h != NULL));
        ws_grid_free(h);
        free(b);
        count++;
    }
    closedir(dir);
    assert_true(count >= 40);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_crc_reference),
        cmocka_unit_test(test_byte_layout),
        cmocka_unit_test(test_roundtrip_f32),
        cmocka_unit_test(test_roundtrip_file),
        cmocka_unit_test(test_roundtrip_q16_bound),
        cmocka_unit_test(test_q16_constant_exact),
        cmocka_unit_test(test_corrupt_in_c),
        cmocka_unit_test(test_corrupt_via_file_and_pipe),
        cmocka_unit_test(test_null_and_io),
        cmocka_unit_test(test_save_is_atomic),
        cmocka_unit_test(test_corpus_manifest),
        cmocka_unit_test(test_corpus_all_files),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
