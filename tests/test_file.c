/*
 * test_file.c -- src/ws_file.c: the "<path>.tmp" then rename protocol of
 * every writer.  A completed write replaces the file; a failed one
 * leaves the old file and no .tmp behind; a rename that cannot happen is
 * WS_E_IO with the temporary removed.  The temporary is one the writer
 * created itself, exclusively: a user's own "<path>.tmp" (or any other
 * name already taken) is skipped and never written, renamed or removed,
 * by each of the five writers, on success and on failure.
 */
#define _POSIX_C_SOURCE 200809L
#include "test_util.h"
#include "ws_internal.h"

#include <dirent.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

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
    ws_test_put_text(path, "old");

    /* a failed write: the old file stays, the temporary goes */
    ws_test_put_text(tmp, "half");
    assert_int_equal(ws__file_replace(tmp, path, 0, &e), WS_E_IO);
    assert_non_null(strstr(e.message, path));
    assert_true(ws_test_has_text(path, "old"));
    assert_false(exists(tmp));

    /* a complete write replaces it */
    ws_test_put_text(tmp, "new");
    ws_assert_ok(ws__file_replace(tmp, path, 1, &e));
    assert_true(ws_test_has_text(path, "new"));
    assert_false(exists(tmp));

    /* a rename that cannot happen (the target is a directory) */
    ws_test_put_text(tmp, "x");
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

/* ---- exclusive temporaries ------------------------------------------- */

#define USER_TEXT "PRECIOUS USER DATA\n"

/* The names in dir, but "." and "..", sorted, joined by '|' into out. */
static void list_dir(const char *dir, char *out, size_t cap)
{
    char names[128][64];
    int n = 0, i, j;
    struct dirent *de;
    DIR *d = opendir(dir);
    assert_non_null(d);
    while ((de = readdir(d)) != NULL) {
        if (strcmp(de->d_name, ".") == 0 || strcmp(de->d_name, "..") == 0)
            continue;
        assert_true(n < 128);
        assert_true(strlen(de->d_name) < sizeof names[0]);
        strcpy(names[n++], de->d_name);
    }
    closedir(d);
    for (i = 1; i < n; i++)   /* insertion sort */
        for (j = i; j > 0 && strcmp(names[j - 1], names[j]) > 0; j--) {
            char t[64];
            strcpy(t, names[j]);
            strcpy(names[j], names[j - 1]);
            strcpy(names[j - 1], t);
        }
    out[0] = '\0';
    for (i = 0; i < n; i++) {
        assert_true(strlen(out) + strlen(names[i]) + 2 < cap);
        if (i)
            strcat(out, "|");
        strcat(out, names[i]);
    }
}

static void assert_dir_is(const char *dir, const char *expected)
{
    char got[2048];
    list_dir(dir, got, sizeof got);
    assert_string_equal(got, expected);
}

static void make_dir(char *dir, size_t cap, const char *tag)
{
    snprintf(dir, cap, "/tmp/ws_test_file_%s_XXXXXX", tag);
    assert_non_null(mkdtemp(dir));
}

static void remove_dir(const char *dir)
{
    char p[512];
    struct dirent *de;
    DIR *d = opendir(dir);
    assert_non_null(d);
    while ((de = readdir(d)) != NULL) {
        if (strcmp(de->d_name, ".") == 0 || strcmp(de->d_name, "..") == 0)
            continue;
        snprintf(p, sizeof p, "%s/%s", dir, de->d_name);
        if (remove(p) != 0)
            rmdir(p);
    }
    closedir(d);
    assert_int_equal(rmdir(dir), 0);
}

/* The helper: "<path>.tmp", then "<path>.1.tmp", ... skipping every name
 * that exists (a dangling symlink too: it is not followed), each
 * pre-existing file left as it was; with every name taken it is WS_E_IO
 * naming path, and nothing is created. */
static void test_tmp_names_exclusive(void **state)
{
    char dir[64], path[128], name[160], expect[64];
    char *tmp = NULL;
    FILE *fp = NULL;
    ws_error e;
    int k;
    (void)state;
    make_dir(dir, sizeof dir, "names");
    snprintf(path, sizeof path, "%s/out", dir);
    tmp = ws__tmp_name(path, 0);
    assert_non_null(tmp);
    snprintf(name, sizeof name, "%s.tmp", path);
    assert_string_equal(tmp, name);
    free(tmp);
    tmp = ws__tmp_name(path, 7);
    assert_non_null(tmp);
    snprintf(name, sizeof name, "%s.7.tmp", path);
    assert_string_equal(tmp, name);
    free(tmp);

    snprintf(name, sizeof name, "%s.tmp", path);
    ws_test_put_text(name, USER_TEXT);
    snprintf(name, sizeof name, "%s.1.tmp", path);
    assert_int_equal(symlink("target", name), 0);   /* dangling */
    ws_assert_ok(ws__tmp_fopen(path, "wbx", &fp, &tmp, &e));
    assert_non_null(fp);
    snprintf(name, sizeof name, "%s.2.tmp", path);
    assert_string_equal(tmp, name);
    assert_true(fputs("mine", fp) >= 0);
    assert_int_equal(fclose(fp), 0);
    snprintf(name, sizeof name, "%s.tmp", path);
    assert_true(ws_test_has_text(name, USER_TEXT));
    assert_dir_is(dir, "out.1.tmp|out.2.tmp|out.tmp");   /* no "target" */
    assert_int_equal(remove(tmp), 0);
    free(tmp);

    /* every name taken: WS_E_IO, nothing created or changed */
    for (k = 1; k < WS__TMP_TRIES; k++) {
        if (k == 1)
            continue;   /* the symlink */
        snprintf(name, sizeof name, "%s.%d.tmp", path, k);
        ws_test_put_text(name, USER_TEXT);
    }
    fp = (FILE *)&fp;
    tmp = (char *)&tmp;
    assert_int_equal(ws__tmp_fopen(path, "wbx", &fp, &tmp, &e), WS_E_IO);
    assert_null(fp);
    assert_null(tmp);
    assert_non_null(strstr(e.message, path));
    for (k = 0; k < WS__TMP_TRIES; k++) {
        if (k == 1)
            continue;
        if (k)
            snprintf(name, sizeof name, "%s.%d.tmp", path, k);
        else
            snprintf(name, sizeof name, "%s.tmp", path);
        assert_true(ws_test_has_text(name, USER_TEXT));
    }
    {
        /* exactly the WS__TMP_TRIES names: no "out", no "target", no
         * name past the bound */
        char got[4096];
        const char *c;
        int n = 1;
        list_dir(dir, got, sizeof got);
        for (c = got; *c; c++)
            n += *c == '|';
        assert_int_equal(n, WS__TMP_TRIES);
        assert_null(strstr(got, "target"));
        snprintf(expect, sizeof expect, "out.%d.tmp", WS__TMP_TRIES);
        assert_null(strstr(got, expect));
    }
    remove_dir(dir);
}

/* The five writers, on shared inputs. */
static ws_grid *g_grid;
static ws_aircraft g_ac;
static ws_scenario *g_sc;

static int writers_setup(void **state)
{
    ws_scenario_spec sp;
    (void)state;
    if (ws_jaws_synth("5AU1845", &g_grid, NULL) != WS_OK)
        return -1;
    if (ws_aircraft_builtin("PA", &g_ac, NULL) != WS_OK)
        return -1;
    ws_scenario_spec_init(&sp, 0);
    sp.time_limit_s = 2;
    if (ws_scenario_create(&sp, &g_ac, NULL, &g_sc, NULL) != WS_OK)
        return -1;
    ws_scenario_run(g_sc);
    return 0;
}

static int writers_teardown(void **state)
{
    (void)state;
    ws_scenario_free(g_sc);
    ws_grid_free(g_grid);
    return 0;
}

static ws_status w_grid(const char *p, ws_error *e)
{
    return ws_grid_save(g_grid, p, e);
}
static ws_status w_aircraft(const char *p, ws_error *e)
{
    return ws_aircraft_save(&g_ac, p, e);
}
static ws_status w_grid_nc(const char *p, ws_error *e)
{
    return ws_grid_export_netcdf(g_grid, p, e);
}
static ws_status w_csv(const char *p, ws_error *e)
{
    return ws_scenario_write_csv(g_sc, 0, p, e);
}
static ws_status w_traj_nc(const char *p, ws_error *e)
{
    return ws_scenario_write_netcdf(g_sc, 0, p, e);
}

/* A user's "<path>.tmp" survives a successful save (the new file at path
 * the same bytes as one written to a clean directory) and a failed one
 * (path a directory: WS_E_IO naming path), and no temporary is left
 * after either. */
static void check_writer(ws_status (*w)(const char *, ws_error *),
                         const char *tag)
{
    char clean[64], dir[64], ref[128], path[128], tmp[160];
    char *want, *got;
    size_t nwant = 0, ngot = 0;
    ws_error e;
    make_dir(clean, sizeof clean, tag);
    snprintf(ref, sizeof ref, "%s/out", clean);
    ws_assert_ok(w(ref, &e));
    assert_dir_is(clean, "out");
    want = ws_test_slurp(ref, &nwant);
    assert_non_null(want);
    assert_true(nwant > 0);

    make_dir(dir, sizeof dir, tag);
    snprintf(path, sizeof path, "%s/out", dir);
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    ws_test_put_text(tmp, USER_TEXT);
    ws_assert_ok(w(path, &e));
    assert_true(ws_test_has_text(tmp, USER_TEXT));
    got = ws_test_slurp(path, &ngot);
    assert_non_null(got);
    assert_int_equal(ngot, nwant);
    assert_memory_equal(got, want, nwant);
    free(got);
    assert_dir_is(dir, "out|out.tmp");

    /* again over the file just written: replaced, the .tmp kept */
    ws_assert_ok(w(path, &e));
    assert_true(ws_test_has_text(tmp, USER_TEXT));
    assert_dir_is(dir, "out|out.tmp");

    /* a failed save: path is a directory */
    assert_int_equal(remove(path), 0);
    assert_int_equal(mkdir(path, 0755), 0);
    e.message[0] = '\0';
    assert_int_equal(w(path, &e), WS_E_IO);
    assert_non_null(strstr(e.message, path));
    assert_true(ws_test_has_text(tmp, USER_TEXT));
    assert_dir_is(dir, "out|out.tmp");
    assert_dir_is(path, "");

    /* path a FIFO (a device node alike): refused before any temporary
     * is made, the FIFO still there (the rename used to replace it; as
     * root that replaced /dev/null) */
    assert_int_equal(rmdir(path), 0);
    assert_int_equal(mkfifo(path, 0644), 0);
    e.message[0] = '\0';
    assert_int_equal(w(path, &e), WS_E_IO);
    assert_non_null(strstr(e.message, "FIFO"));
    {
        struct stat sb;
        assert_int_equal(lstat(path, &sb), 0);
        assert_true(S_ISFIFO(sb.st_mode));
    }
    assert_true(ws_test_has_text(tmp, USER_TEXT));
    assert_dir_is(dir, "out|out.tmp");
    assert_int_equal(remove(path), 0);

    free(want);
    remove_dir(dir);
    remove_dir(clean);
}

static void test_grid_save_keeps_user_tmp(void **state)
{
    (void)state;
    check_writer(w_grid, "grid");
}

static void test_aircraft_save_keeps_user_tmp(void **state)
{
    (void)state;
    check_writer(w_aircraft, "ac");
}

static void test_write_csv_keeps_user_tmp(void **state)
{
    (void)state;
    check_writer(w_csv, "csv");
}

static void test_export_netcdf_keeps_user_tmp(void **state)
{
    (void)state;
    if (!ws_has_feature(WS_FEATURE_NETCDF))
        skip();
    check_writer(w_grid_nc, "gnc");
}

static void test_write_netcdf_keeps_user_tmp(void **state)
{
    (void)state;
    if (!ws_has_feature(WS_FEATURE_NETCDF))
        skip();
    check_writer(w_traj_nc, "tnc");
}

/* A NetCDF write that fails while defining (a duplicate column name:
 * WS_E_INVALID after the temporary was created) removes its own
 * temporary and nothing else. */
static void test_netcdf_define_failure_keeps_user_tmp(void **state)
{
    static const char *const names[] = {"a", "a"};
    const double data[2] = {1.0, 2.0};
    char dir[64], path[128], tmp[160];
    ws_error e;
    (void)state;
    if (!ws_has_feature(WS_FEATURE_NETCDF))
        skip();
    make_dir(dir, sizeof dir, "ncdef");
    snprintf(path, sizeof path, "%s/out", dir);
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    ws_test_put_text(tmp, USER_TEXT);
    assert_int_equal(ws__netcdf_write_table(path, 2, names, NULL, data, 1,
                                            NULL, &e), WS_E_INVALID);
    assert_true(ws_test_has_text(tmp, USER_TEXT));
    assert_dir_is(dir, "out.tmp");
    remove_dir(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_replace_protocol),
        cmocka_unit_test(test_read_stream),
        cmocka_unit_test(test_tmp_names_exclusive),
    };
    const struct CMUnitTest writers[] = {
        cmocka_unit_test(test_grid_save_keeps_user_tmp),
        cmocka_unit_test(test_aircraft_save_keeps_user_tmp),
        cmocka_unit_test(test_write_csv_keeps_user_tmp),
        cmocka_unit_test(test_export_netcdf_keeps_user_tmp),
        cmocka_unit_test(test_write_netcdf_keeps_user_tmp),
        cmocka_unit_test(test_netcdf_define_failure_keeps_user_tmp),
    };
    int fails = cmocka_run_group_tests(tests, NULL, NULL);
    return fails + cmocka_run_group_tests(writers, writers_setup,
                                          writers_teardown);
}
