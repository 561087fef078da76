/*
 * test_grid.c -- grid storage (src/ws_grid.c): descriptor validation,
 * create, set/get of variables, layout, NULL arguments, struct_size.
 */
#include "test_util.h"

#include <stdlib.h>

static void small_desc(ws_grid_desc *d)
{
    ws_grid_desc_init(d);
    d->nx = 4;
    d->ny = 3;
    d->nz = 2;
    d->nt = 2;
    d->origin_m[0] = -100.0;
    d->origin_m[1] = 50.0;
    d->spacing_m[0] = 10.0;
    d->spacing_m[1] = 20.0;
    d->spacing_m[2] = 30.0;
}

static const double T2[2] = {10.0, 130.0};

static void test_desc_init(void **state)
{
    ws_grid_desc d;
    (void)state;
    memset(&d, 0x5A, sizeof d);
    ws_grid_desc_init(&d);
    assert_int_equal(d.struct_size, sizeof d);
    assert_int_equal(d.nx, 0);
    assert_int_equal(d.storage, WS_STORE_F32);
    assert_int_equal(d.has_reflectivity, 0);
    assert_int_equal(d.name[0], '\0');
    ws_grid_desc_init(NULL); /* no crash */
}

static void test_create_and_layout(void **state)
{
    ws_grid_desc d, got;
    ws_grid *g = NULL;
    float vals[24], back[24];
    double t;
    int i;
    (void)state;
    small_desc(&d);
    strcpy(d.name, "unit");
    ws_assert_ok(ws_grid_create(&d, T2, &g, NULL));
    assert_non_null(g);
    ws_assert_ok(ws_grid_get_desc(g, &got));
    assert_memory_equal(&got, &d, sizeof d);
    ws_assert_ok(ws_grid_get_time(g, 1, &t));
    assert_true(t == 130.0);
    assert_int_equal(ws_grid_get_time(g, 2, &t), WS_E_RANGE);
    assert_int_equal(ws_grid_get_time(g, -1, &t), WS_E_RANGE);
    /* zero-filled */
    ws_assert_ok(ws_grid_get_var(g, WS_VAR_W, 1, back));
    for (i = 0; i < 24; i++)
        assert_true(back[i] == 0.0f);
    /* each variable and snapshot is its own array */
    for (i = 0; i < 24; i++)
        vals[i] = (float)i + 0.25f;
    ws_assert_ok(ws_grid_set_var(g, WS_VAR_V, 1, vals));
    ws_assert_ok(ws_grid_get_var(g, WS_VAR_V, 1, back));
    assert_memory_equal(vals, back, sizeof vals);
    ws_assert_ok(ws_grid_get_var(g, WS_VAR_U, 1, back));
    for (i = 0; i < 24; i++)
        assert_true(back[i] == 0.0f);
    ws_assert_ok(ws_grid_get_var(g, WS_VAR_V, 0, back));
    for (i = 0; i < 24; i++)
        assert_true(back[i] == 0.0f);
    ws_grid_free(g);
    ws_grid_free(NULL);
}

static void test_layout_x_fastest(void **state)
{
    /* index = ix + nx (iy + ny iz): a grid whose u equals its site x
     * coordinate must interpolate to u = x (east) everywhere. */
    ws_grid_desc d;
    ws_grid *g = NULL;
    ws_wind *w = NULL;
    float u[24];
    int ix, iy, iz;
    double pos[3];
    ws_wind_sample s;
    (void)state;
    small_desc(&d);
    d.nt = 1;
    ws_assert_ok(ws_grid_create(&d, T2, &g, NULL));
    for (iz = 0; iz < 2; iz++)
        for (iy = 0; iy < 3; iy++)
            for (ix = 0; ix < 4; ix++)
                u[ix + 4 * (iy + 3 * iz)] = (float)(d.origin_m[0] + 10.0 * ix);
    ws_assert_ok(ws_grid_set_var(g, WS_VAR_U, 0, u));
    ws_assert_ok(ws_wind_create_grid(g, NULL, &w, NULL));
    pos[0] = 75.0;  /* north: site y */
    pos[1] = -87.0; /* east: site x */
    pos[2] = -12.0; /* 12 m up */
    ws_assert_ok(ws_wind_sample_at(w, 0.0, pos, &s));
    ws_assert_near(s.wind_ned_mps[1], -87.0, 1e-9, 0);
    ws_assert_near(s.grad_ned_ps[1 * 3 + 1], 1.0, 1e-12, 0); /* dWE/dYE */
    ws_wind_free(w);
    ws_grid_free(g);
}

static void expect_create(const ws_grid_desc *d, const double *t,
                          ws_status want)
{
    ws_grid *g = (ws_grid *)0x1;
    ws_error e;
    memset(&e, 0, sizeof e);
    assert_int_equal(ws_grid_create(d, t, &g, &e), want);
    assert_null(g);
    assert_int_equal(e.code, want);
    assert_true(strlen(e.message) > 0);
}

static void test_create_errors(void **state)
{
    ws_grid_desc d;
    const double bad_t[2] = {10.0, 10.0};
    const double nan_t[2] = {0.0, NAN};
    ws_grid *g = NULL;
    (void)state;
    small_desc(&d);
    expect_create(&d, bad_t, WS_E_RANGE);
    expect_create(&d, nan_t, WS_E_NONFINITE);
    {
        const double tiny_dt[2] = {0.0, 5e-324}, huge_dt[2] = {-1e308, 1e308};
        expect_create(&d, tiny_dt, WS_E_RANGE); /* 1/dt overflows */
        expect_create(&d, huge_dt, WS_E_RANGE); /* dt overflows */
    }
    d.nx = 1;
    expect_create(&d, T2, WS_E_RANGE);
    small_desc(&d);
    d.nz = -5;
    expect_create(&d, T2, WS_E_RANGE);
    small_desc(&d);
    d.nt = 0;
    expect_create(&d, T2, WS_E_RANGE);
    small_desc(&d);
    d.spacing_m[1] = 0.0;
    expect_create(&d, T2, WS_E_RANGE);
    small_desc(&d);
    d.spacing_m[2] = -1.0;
    expect_create(&d, T2, WS_E_RANGE);
    small_desc(&d);
    d.spacing_m[0] = INFINITY;
    expect_create(&d, T2, WS_E_NONFINITE);
    small_desc(&d);
    d.origin_m[2] = NAN;
    expect_create(&d, T2, WS_E_NONFINITE);
    small_desc(&d);
    d.origin_m[0] = 1e308;
    d.spacing_m[0] = 1e308;
    expect_create(&d, T2, WS_E_RANGE); /* far corner overflows */
    small_desc(&d);
    d.nx = d.ny = d.nz = 1 << 20; /* 2^60 nodes */
    expect_create(&d, T2, WS_E_RANGE);
    small_desc(&d);
    d.nx = d.ny = 1 << 20;
    d.nz = 1 << 24; /* exactly 2^64: a product taken first wraps to 0 */
    d.nt = 1;
    expect_create(&d, T2, WS_E_RANGE);
    small_desc(&d);
    d.nx = d.ny = 1 << 20;
    d.nz = 2; /* 2^41 nodes: one past the limit, after two axes at it */
    expect_create(&d, T2, WS_E_RANGE);
    small_desc(&d);
    d.nx = d.ny = 1 << 15;
    d.nz = 1 << 9; /* 2^39 nodes, then x 2^31 snapshots overflows */
    d.nt = INT32_MAX;
    expect_create(&d, T2, WS_E_RANGE);
    small_desc(&d);
    d.storage = 7;
    expect_create(&d, T2, WS_E_OPTION);
    small_desc(&d);
    d.has_reflectivity = 2;
    expect_create(&d, T2, WS_E_OPTION);
    small_desc(&d);
    memset(d.name, 'x', sizeof d.name);
    expect_create(&d, T2, WS_E_INVALID);
    small_desc(&d);
    d.struct_size = 12;
    expect_create(&d, T2, WS_E_VERSION);
    small_desc(&d);
    expect_create(NULL, T2, WS_E_NULL);
    expect_create(&d, NULL, WS_E_NULL);
    assert_int_equal(ws_grid_create(&d, T2, NULL, NULL), WS_E_NULL);
    /* err may be NULL */
    d.nx = 0;
    assert_int_equal(ws_grid_create(&d, T2, &g, NULL), WS_E_RANGE);
    assert_null(g);
}

static void test_var_errors(void **state)
{
    ws_grid_desc d;
    ws_grid *g = NULL;
    float v[24], back[24];
    ws_grid_desc got;
    double t;
    int i;
    (void)state;
    small_desc(&d);
    ws_assert_ok(ws_grid_create(&d, T2, &g, NULL));
    for (i = 0; i < 24; i++)
        v[i] = 1.0f;
    ws_assert_ok(ws_grid_set_var(g, WS_VAR_U, 0, v));
    assert_int_equal(ws_grid_set_var(g, 4, 0, v), WS_E_OPTION);
    assert_int_equal(ws_grid_set_var(g, -1, 0, v), WS_E_OPTION);
    assert_int_equal(ws_grid_set_var(g, WS_VAR_DBZ, 0, v), WS_E_INVALID);
    assert_int_equal(ws_grid_get_var(g, WS_VAR_DBZ, 0, back), WS_E_INVALID);
    assert_int_equal(ws_grid_set_var(g, WS_VAR_U, 2, v), WS_E_RANGE);
    assert_int_equal(ws_grid_get_var(g, WS_VAR_U, -1, back), WS_E_RANGE);
    assert_int_equal(ws_grid_set_var(NULL, WS_VAR_U, 0, v), WS_E_NULL);
    assert_int_equal(ws_grid_set_var(g, WS_VAR_U, 0, NULL), WS_E_NULL);
    assert_int_equal(ws_grid_get_var(NULL, WS_VAR_U, 0, back), WS_E_NULL);
    assert_int_equal(ws_grid_get_var(g, WS_VAR_U, 0, NULL), WS_E_NULL);
    assert_int_equal(ws_grid_get_desc(NULL, &got), WS_E_NULL);
    assert_int_equal(ws_grid_get_desc(g, NULL), WS_E_NULL);
    assert_int_equal(ws_grid_get_time(NULL, 0, &t), WS_E_NULL);
    assert_int_equal(ws_grid_get_time(g, 0, NULL), WS_E_NULL);
    assert_int_equal(ws_grid_set_storage(g, 2), WS_E_OPTION);
    assert_int_equal(ws_grid_set_storage(NULL, 0), WS_E_NULL);
    ws_assert_ok(ws_grid_set_storage(g, WS_STORE_Q16));
    ws_assert_ok(ws_grid_get_desc(g, &got));
    assert_int_equal(got.storage, WS_STORE_Q16);
    /* a non-finite value anywhere rejects the whole array, unchanged */
    v[0] = 5.0f;
    v[23] = NAN;
    assert_int_equal(ws_grid_set_var(g, WS_VAR_U, 0, v), WS_E_NONFINITE);
    v[23] = -INFINITY;
    assert_int_equal(ws_grid_set_var(g, WS_VAR_U, 0, v), WS_E_NONFINITE);
    ws_assert_ok(ws_grid_get_var(g, WS_VAR_U, 0, back));
    for (i = 0; i < 24; i++)
        assert_true(back[i] == 1.0f);
    ws_grid_free(g);
}

static void test_reflectivity(void **state)
{
    ws_grid_desc d;
    ws_grid *g = NULL;
    float v[24], back[24];
    int i;
    (void)state;
    small_desc(&d);
    d.has_reflectivity = 1;
    ws_assert_ok(ws_grid_create(&d, T2, &g, NULL));
    for (i = 0; i < 24; i++)
        v[i] = 40.0f - (float)i;
    ws_assert_ok(ws_grid_set_var(g, WS_VAR_DBZ, 1, v));
    ws_assert_ok(ws_grid_get_var(g, WS_VAR_DBZ, 1, back));
    assert_memory_equal(v, back, sizeof v);
    ws_assert_ok(ws_grid_get_var(g, WS_VAR_W, 1, back));
    assert_true(back[5] == 0.0f); /* dbz does not alias w */
    ws_grid_free(g);
}

/* Grid with nt snapshots at times t0, t0 + 60, ...; every value of
 * variable var in snapshot it is tag + 10 var + it. */
static ws_grid *tagged(int32_t nt, double t0, float tag, int dbz)
{
    ws_grid_desc d;
    ws_grid *g = NULL;
    double t[3];
    float v[24];
    int32_t it, var, i;
    small_desc(&d);
    d.nt = nt;
    d.has_reflectivity = dbz;
    for (it = 0; it < nt; it++)
        t[it] = t0 + 60.0 * it;
    ws_assert_ok(ws_grid_create(&d, t, &g, NULL));
    for (it = 0; it < nt; it++)
        for (var = 0; var < 3 + dbz; var++) {
            for (i = 0; i < 24; i++)
                v[i] = tag + 10.0f * (float)var + (float)it;
            ws_assert_ok(ws_grid_set_var(g, var, it, v));
        }
    return g;
}

static void test_join_time(void **state)
{
    ws_grid *a = tagged(1, 0.0, 100.0f, 1), *b = tagged(2, 120.0, 200.0f, 1),
            *c = tagged(1, 300.0, 300.0f, 1), *j = NULL;
    const ws_grid *parts[3];
    const float want_tag[4] = {100, 200, 201, 300};
    const double want_t[4] = {0, 120, 180, 300};
    ws_grid_desc d;
    float v[24];
    double t;
    int32_t it, var;
    ws_error e;
    (void)state;
    parts[0] = a;
    parts[1] = b;
    parts[2] = c;
    ws_assert_ok(ws_grid_join_time(parts, 3, &j, &e));
    ws_assert_ok(ws_grid_get_desc(j, &d));
    assert_int_equal(d.nt, 4);
    assert_int_equal(d.has_reflectivity, 1);
    for (it = 0; it < 4; it++) {
        ws_assert_ok(ws_grid_get_time(j, it, &t));
        assert_true(t == want_t[it]);
        for (var = 0; var < 4; var++) {
            ws_assert_ok(ws_grid_get_var(j, var, it, v));
            assert_true(v[0] == want_tag[it] + 10.0f * (float)var);
            assert_true(v[23] == want_tag[it] + 10.0f * (float)var);
        }
    }
    ws_grid_free(j);
    /* out of order */
    parts[0] = b;
    parts[1] = a;
    j = (ws_grid *)0x1;
    assert_int_equal(ws_grid_join_time(parts, 2, &j, &e), WS_E_RANGE);
    assert_null(j);
    /* different lattice */
    {
        ws_grid *other = tagged(1, 500.0, 0.0f, 0);
        parts[0] = a;
        parts[1] = other;
        assert_int_equal(ws_grid_join_time(parts, 2, &j, &e), WS_E_INVALID);
        ws_grid_free(other);
    }
    parts[1] = NULL;
    assert_int_equal(ws_grid_join_time(parts, 2, &j, &e), WS_E_NULL);
    assert_int_equal(ws_grid_join_time(NULL, 2, &j, &e), WS_E_NULL);
    assert_int_equal(ws_grid_join_time(parts, 0, &j, &e), WS_E_RANGE);
    assert_int_equal(ws_grid_join_time(parts, 1, NULL, &e), WS_E_NULL);
    /* one part is a copy */
    ws_assert_ok(ws_grid_join_time(parts, 1, &j, &e));
    ws_assert_ok(ws_grid_get_var(j, WS_VAR_DBZ, 0, v));
    assert_true(v[7] == 130.0f);
    ws_grid_free(j);
    ws_grid_free(a);
    ws_grid_free(b);
    ws_grid_free(c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_desc_init),
        cmocka_unit_test(test_create_and_layout),
        cmocka_unit_test(test_layout_x_fastest),
        cmocka_unit_test(test_create_errors),
        cmocka_unit_test(test_var_errors),
        cmocka_unit_test(test_reflectivity),
        cmocka_unit_test(test_join_time),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
