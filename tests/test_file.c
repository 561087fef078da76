/*
 * test_file.c -- src/ws_file.c: the "<path>.tmp" then rename protocol of
 * every writer.  A completed write replaces the file; a failed one
 * leaves the old file and no .tmp behind; a rename that cannot happen is
 * WS_E_IO with the temporary removed.
 */
#include "test_util.h"
#include "ws_internal.h"

#include <stdlib.h>
#include <unistd.h>

static void put(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    assert_int_equal(fclose(f), 0);
}

static int has(const char *path, const char *text)
{
    char buf[64] = {0};
    FILE *f = fopen(path, "r");
    size_t n;
    if (!f)
        return 0;
    n = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    buf[n] = '\0';
    return strcmp(buf, text) == 0;
}

static int exists(const char *path)
{
    FILE *f = fopen(path, "r");
    if (f)
        fclose(f);
    return f != NULL;
}

static void test_replace_protocol(void **state)
{
    char path[64], *tmp;
    ws_error e;
    (void)state;
    snprintf(path, sizeof path, "/tmp/ws_test_file_%ld.txt", (long)getpid());
    tmp = ws__tmp_path(path);
    assert_non_null(tmp);
    assert_int_equal(strlen(tmp), strlen(path) + 4);
    assert_string_equal(tmp + strlen(path), ".tmp");
    put(path, "old");

    /* a failed write: the old file stays, the temporary goes */
    put(tmp, "half");
    assert_int_equal(ws__file_replace(tmp, path, 0, &e), WS_E_IO);
    assert_non_null(strstr(e.message, path));
    assert_true(has(path, "old"));
    assert_false(exists(tmp));

    /* a complete write replaces it */
    put(tmp, "new");
    ws_assert_ok(ws__file_replace(tmp, path, 1, &e));
    assert_true(has(path, "new"));
    assert_false(exists(tmp));

    /* a rename that cannot happen (the target is a directory) */
    put(tmp, "x");
    assert_int_equal(ws__file_replace(tmp, "/", 1, &e), WS_E_IO);
    assert_non_null(strstr(e.message, "cannot replace"));
    assert_false(exists(tmp));

    remove(path);
    free(tmp);
}

/* ws__read_stream: lead bytes first, the rest to the end, growing past a
 * wrong hint; one byte over max is WS_E_RANGE; a directory is WS_E_IO. */
static void test_read_stream(void **state)
{
    char path[64];
    unsigned char pat[10000], lead[100], *buf = NULL;
    size_t len = 0, i;
    FILE *f;
    (void)state;
    for (i = 0; i < sizeof pat; i++)
        pat[i] = (unsigned char)(i * 131u + 7u);
    snprintf(path, sizeof path, "/tmp/ws_test_read_%ld.bin", (long)getpid());
    f = fopen(path, "wb");
    assert_non_null(f);
    assert_int_equal(fwrite(pat, 1, sizeof pat, f), sizeof pat);
    assert_int_equal(fclose(f), 0);
    {
        /* hints below, at and far above the length, with and without a
         * lead; max exactly the length */
        const size_t hints[] = {0, 10, 9999, 10000, 10001, (size_t)-2};
        size_t h, nl;
        for (nl = 0; nl <= 100; nl += 100)
            for (h = 0; h < sizeof hints / sizeof hints[0]; h++) {
                f = fopen(path, "rb");
                assert_non_null(f);
                assert_int_equal(fread(lead, 1, nl, f), nl);
                ws_assert_ok(ws__read_stream(f, lead, nl, sizeof pat,
                                             hints[h], &buf, &len));
                fclose(f);
                assert_int_equal(len, sizeof pat);
                assert_memory_equal(buf, pat, sizeof pat);
                free(buf);
            }
    }
    f = fopen(path, "rb");
    assert_non_null(f);
    buf = (unsigned char *)path;
    assert_int_equal(ws__read_stream(f, NULL, 0, sizeof pat - 1, 100, &buf,
                                     &len), WS_E_RANGE);
    assert_null(buf);
    assert_true(len > sizeof pat - 1);
    fclose(f);
    /* an empty stream is 0 bytes, with a buffer to free */
    f = fopen(path, "wb");
    assert_non_null(f);
    fclose(f);
    f = fopen(path, "rb");
    ws_assert_ok(ws__read_stream(f, NULL, 0, 10, 10, &buf, &len));
    fclose(f);
    assert_int_equal(len, 0);
    assert_non_null(buf);
    free(buf);
    remove(path);
    /* a directory opens on Linux and fails to read */
    f = fopen("/", "rb");
    if (f) {
        buf = (unsigned char *)path;
        assert_int_equal(ws__read_stream(f, NULL, 0, 10, 10, &buf, &len),
                         WS_E_IO);
        assert_null(buf);
        fclose(f);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_replace_protocol),
        cmocka_unit_test(test_read_stream),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
