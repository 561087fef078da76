/* test_wind.c -- the wind interface (src/ws_wind.c): constant, callback,
 * sum, time shift, the mean field (turbulence left out); errors leave
 * outputs untouched. */
#include "test_util.h"

static int lin(void *ud, double t, const double X[3], ws_wind_sample *o)
{
    const double *a = (const double *)ud;
    int i, j;
    for (i = 0; i < 3; i++) {
        o->wind_ned_mps[i] = a[i] * t;
        o->dwdt_ned_mps2[i] = a[i];
        for (j = 0; j < 3; j++) {
            o->grad_ned_ps[i * 3 + j] = 0.001 * (i + 1) * (j + 2);
            o->wind_ned_mps[i] += o->grad_ned_ps[i * 3 + j] * X[j];
        }
    }
    return 0;
}

static int bad(void *ud, double t, const double X[3], ws_wind_sample *o)
{
    (void)X;
    memset(o, 0, sizeof *o);
    if (ud) {               /* returns NaN */
        o->grad_ned_ps[4] = NAN;
        return 0;
    }
    return t > 1.0;         /* fails after 1 s */
}

static void constant_and_callback(void **st)
{
    const double W[3] = {3.0, -4.0, 1.0}, a[3] = {0.1, 0.2, -0.3};
    const double X[3] = {100.0, 200.0, -300.0};
    ws_wind *c, *f, *s, *b1, *b2;
    const ws_wind *parts[2];
    ws_wind_sample o, keep;
    int i;
    (void)st;
    ws_assert_ok(ws_wind_create_constant(W, &c, NULL));
    assert_string_equal(ws_wind_kind(c), "constant");
    ws_assert_ok(ws_wind_sample_at(c, 5.0, X, &o));
    for (i = 0; i < 3; i++) {
        ws_assert_near(o.wind_ned_mps[i], W[i], 0, 0);
        ws_assert_near(o.dwdt_ned_mps2[i], 0.0, 0, 0);
    }
    for (i = 0; i < 9; i++)
        ws_assert_near(o.grad_ned_ps[i], 0.0, 0, 0);
    ws_assert_ok(ws_wind_create_callback(lin, (void *)a, &f, NULL));
    parts[0] = c;
    parts[1] = f;
    ws_assert_ok(ws_wind_create_sum(parts, 2, &s, NULL));
    assert_string_equal(ws_wind_kind(s), "sum");
    ws_assert_ok(ws_wind_sample_at(s, 2.0, X, &o));
    for (i = 0; i < 3; i++) {
        double e = W[i] + a[i] * 2.0;
        int j;
        for (j = 0; j < 3; j++)
            e += 0.001 * (i + 1) * (j + 2) * X[j];
        ws_assert_near(o.wind_ned_mps[i], e, 1e-12, 0);
        ws_assert_near(o.dwdt_ned_mps2[i], a[i], 0, 0);
    }
    ws_assert_near(o.grad_ned_ps[5], 0.001 * 2 * 4, 1e-18, 0);

    /* failures: code returned, output untouched */
    ws_assert_ok(ws_wind_create_callback(bad, NULL, &b1, NULL));
    ws_assert_ok(ws_wind_create_callback(bad, (void *)1, &b2, NULL));
    keep = o;
    assert_int_equal(ws_wind_sample_at(b1, 2.0, X, &o), WS_E_CALLBACK);
    assert_memory_equal(&o, &keep, sizeof o);
    assert_int_equal(ws_wind_sample_at(b2, 0.0, X, &o), WS_E_NONFINITE);
    assert_memory_equal(&o, &keep, sizeof o);
    parts[1] = b1;
    ws_wind_free(s);
    ws_assert_ok(ws_wind_create_sum(parts, 2, &s, NULL));
    assert_int_equal(ws_wind_sample_at(s, 2.0, X, &o), WS_E_CALLBACK);
    assert_memory_equal(&o, &keep, sizeof o);
    ws_wind_free(s);
    ws_wind_free(b1);
    ws_wind_free(b2);
    ws_wind_free(f);
    ws_wind_free(c);
}

/* A time-shifted field is the base at t + dt (values, gradient, dW/dt
 * alike), keeps the base's own errors (a grid's or an analytic field's
 * below-ground is not turned into a callback failure) and refuses a
 * non-finite shift. */
static void time_shift(void **st)
{
    const double a[3] = {0.5, -0.2, 0.1}, X[3] = {100.0, -50.0, -300.0};
    ws_wind *base, *sh, *jaws, *jsh;
    ws_wind_sample s0, s1;
    ws_error err;
    int i;
    (void)st;
    ws_assert_ok(ws_wind_create_callback(lin, (void *)a, &base, NULL));
    ws_assert_ok(ws_wind_create_time_shift(base, 250.0, &sh, &err));
    assert_string_equal(ws_wind_kind(sh), "time-shift");
    ws_assert_ok(ws_wind_sample_at(base, 262.5, X, &s0));
    ws_assert_ok(ws_wind_sample_at(sh, 12.5, X, &s1));
    assert_memory_equal(&s0, &s1, sizeof s0);
    for (i = 0; i < 3; i++)
        ws_assert_near(s1.dwdt_ned_mps2[i], a[i], 0, 0);
    ws_assert_ok(ws_jaws_wind_create_analytic(&jaws, NULL));
    ws_assert_ok(ws_wind_create_time_shift(jaws, 67620.0, &jsh, NULL));
    {
        const double below[3] = {0.0, 0.0, 5.0};
        assert_int_equal(ws_wind_sample_at(jsh, 0.0, below, &s1),
                         WS_E_BELOW_GROUND);
    }
    ws_wind_free(jsh);
    ws_wind_free(jaws);
    ws_wind_free(sh);
    /* a failed constructor leaves *out NULL (doc/api.md, conventions) */
    assert_int_equal(ws_wind_create_time_shift(base, NAN, &sh, &err),
                     WS_E_NONFINITE);
    assert_null(sh);
    sh = base;
    assert_int_equal(ws_wind_create_time_shift(NULL, 1.0, &sh, &err),
                     WS_E_NULL);
    assert_null(sh);
    ws_wind_free(base);
}

static void argument_errors(void **st)
{
    const double W[3] = {0, 0, 0}, Wn[3] = {0, NAN, 0}, X[3] = {0, 0, 0};
    ws_wind *w = (ws_wind *)&w;
    const ws_wind *parts[1] = {NULL};
    ws_error err;
    ws_wind_sample o;
    (void)st;
    /* each failure leaves *out NULL (doc/api.md, conventions) */
    ws_expect_null_out(w, ws_wind_create_constant(Wn, &w, &err),
                       WS_E_NONFINITE);
    ws_expect_null_out(w, ws_wind_create_constant(NULL, &w, &err), WS_E_NULL);
    ws_expect_null_out(w, ws_wind_create_callback(NULL, NULL, &w, &err),
                       WS_E_NULL);
    ws_expect_null_out(w, ws_wind_create_sum(parts, 1, &w, &err), WS_E_NULL);
    ws_expect_null_out(w, ws_wind_create_sum(parts, 0, &w, &err), WS_E_RANGE);
    ws_expect_null_out(w, ws_wind_create_sum(NULL, 1, &w, &err), WS_E_NULL);
    assert_int_equal(ws_wind_sample_at(NULL, 0.0, X, &o), WS_E_NULL);
    ws_assert_ok(ws_wind_create_constant(W, &w, &err));
    assert_int_equal(ws_wind_sample_at(w, 0.0, NULL, &o), WS_E_NULL);
    ws_wind_free(w);
    ws_wind_free(NULL);
}

static int nan_grad_fn(void *ud, double t, const double pos[3],
                       ws_wind_sample *out)
{
    (void)ud;
    (void)t;
    (void)pos;
    memset(out, 0, sizeof *out);
    out->grad_ned_ps[4] = NAN;
    return 0;
}

/* A field that overflows at extreme but finite input gives
 * WS_E_NONFINITE with *out untouched, not WS_OK full of NaN: the spatial
 * turbulence advected at 10 m/s at t = 1.7e308 s (its phase is -inf), and
 * a host callback returning a NaN gradient.  Before, both were WS_OK. */
static void overflowing_sample_is_an_error(void **st)
{
    ws_turb_field_params tp;
    ws_wind *w, *cb;
    ws_wind_sample o, keep;
    const double X[3] = {100.0, 50.0, -300.0};
    (void)st;
    ws_turb_field_params_init(&tp);
    tp.advect_ned_mps[0] = 10.0;
    ws_assert_ok(ws_wind_create_turb_field(&tp, &w, NULL));
    ws_assert_ok(ws_wind_sample_at(w, 0.0, X, &o));
    memset(&o, 0x5A, sizeof o);
    keep = o;
    assert_int_equal(ws_wind_sample_at(w, 1.7e308, X, &o), WS_E_NONFINITE);
    assert_memory_equal(&o, &keep, sizeof o);
    ws_assert_ok(ws_wind_create_callback(nan_grad_fn, NULL, &cb, NULL));
    assert_int_equal(ws_wind_sample_at(cb, 0.0, X, &o), WS_E_NONFINITE);
    assert_int_equal(ws_wind_sample_mean_at(cb, 0.0, X, &o), WS_E_NONFINITE);
    assert_memory_equal(&o, &keep, sizeof o);
    ws_wind_free(cb);
    ws_wind_free(w);
}

static void expect_same_sample(const ws_wind_sample *a, const ws_wind_sample *b)
{
    int i;
    for (i = 0; i < 3; i++) {
        assert_true(a->wind_ned_mps[i] == b->wind_ned_mps[i]);
        assert_true(a->dwdt_ned_mps2[i] == b->dwdt_ned_mps2[i]);
    }
    for (i = 0; i < 9; i++)
        assert_true(a->grad_ned_ps[i] == b->grad_ned_ps[i]);
}

/* ws_wind_sample_mean_at: turbulence (MIL and the spatial field) counts as
 * zero, through sums and time shifts; other kinds are themselves. */
static void mean_field(void **st)
{
    const double a[3] = {0.5, -0.2, 0.1}, p[3] = {120.0, -40.0, -300.0};
    ws_wind *base, *mil, *fld, *sum, *shift, *outer;
    const ws_wind *parts[3];
    ws_turb_params mp;
    ws_turb_field_params fp;
    ws_wind_sample full, mean, ref, keep;
    double d2 = 0.0;
    int i;
    (void)st;
    ws_assert_ok(ws_wind_create_callback(lin, (void *)a, &base, NULL));
    ws_turb_params_init(&mp);
    ws_assert_ok(ws_wind_create_turb_mil(&mp, &mil, NULL));
    ws_turb_field_params_init(&fp);
    fp.n_modes = 16;
    ws_assert_ok(ws_wind_create_turb_field(&fp, &fld, NULL));
    parts[0] = mil;        /* turbulence first: the sum's start part */
    parts[1] = base;
    parts[2] = fld;
    ws_assert_ok(ws_wind_create_sum(parts, 3, &sum, NULL));
    ws_assert_ok(ws_wind_sample_at(base, 2.0, p, &ref));
    ws_assert_ok(ws_wind_sample_at(sum, 2.0, p, &full));
    ws_assert_ok(ws_wind_sample_mean_at(sum, 2.0, p, &mean));
    expect_same_sample(&mean, &ref);
    for (i = 0; i < 3; i++)   /* the turbulence is there in the full field */
        d2 += pow(full.wind_ned_mps[i] - ref.wind_ned_mps[i], 2);
    assert_true(d2 > 1e-4);
    /* turbulence alone: zero; a plain kind: itself */
    ws_assert_ok(ws_wind_sample_mean_at(mil, 2.0, p, &mean));
    for (i = 0; i < 9; i++)
        assert_true(mean.grad_ned_ps[i] == 0.0);
    for (i = 0; i < 3; i++)
        assert_true(mean.wind_ned_mps[i] == 0.0 && mean.dwdt_ned_mps2[i] == 0.0);
    ws_assert_ok(ws_wind_sample_mean_at(base, 2.0, p, &mean));
    expect_same_sample(&mean, &ref);
    /* a time shift of a sum inside a sum: base at t + 5 */
    ws_assert_ok(ws_wind_create_time_shift(sum, 5.0, &shift, NULL));
    parts[0] = shift;
    parts[1] = fld;
    ws_assert_ok(ws_wind_create_sum(parts, 2, &outer, NULL));
    ws_assert_ok(ws_wind_sample_at(base, 7.0, p, &ref));
    ws_assert_ok(ws_wind_sample_mean_at(outer, 2.0, p, &mean));
    expect_same_sample(&mean, &ref);
    /* errors as ws_wind_sample_at, *out untouched */
    memset(&keep, 0x3C, sizeof keep);
    mean = keep;
    assert_int_equal(ws_wind_sample_mean_at(NULL, 0.0, p, &mean), WS_E_NULL);
    assert_int_equal(ws_wind_sample_mean_at(sum, NAN, p, &mean),
                     WS_E_NONFINITE);
    assert_memory_equal(&mean, &keep, sizeof keep);
    ws_wind_free(outer);
    ws_wind_free(shift);
    ws_wind_free(sum);
    ws_wind_free(fld);
    ws_wind_free(mil);
    ws_wind_free(base);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(constant_and_callback),
        cmocka_unit_test(argument_errors),
        cmocka_unit_test(time_shift),
        cmocka_unit_test(mean_field),
        cmocka_unit_test(overflowing_sample_is_an_error),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
