/* test_status.c -- status strings, versions, units (src/ws_status.c). */
#include "test_util.h"

#include <float.h>

static void test_strerror_every_code(void **st)
{
    (void)st;
    assert_string_equal(ws_strerror(WS_OK), "success");
    assert_string_equal(ws_strerror(WS_E_CHECKSUM), "checksum mismatch");
    assert_string_equal(ws_strerror(12345), "unknown status");
    /* every code in the list has its own text */
#define X_(name, value, text) assert_string_equal(ws_strerror(value), text);
    WS_STATUS_LIST(X_)
#undef X_
}

static void test_version(void **st)
{
    char buf[32];
    (void)st;
    assert_int_equal(ws_version_number(), WS_VERSION_NUMBER);
    snprintf(buf, sizeof buf, "%d.%d.%d", WS_VERSION_MAJOR, WS_VERSION_MINOR,
             WS_VERSION_PATCH);
    assert_string_equal(ws_version_string(), buf);
}

static void test_units(void **st)
{
    (void)st;
    /* exact definitions */
    ws_assert_near(ws_to_si(1.0, WS_UNIT_FT), 0.3048, 0, 1e-15);
    ws_assert_near(ws_to_si(1.0, WS_UNIT_KT), 1852.0 / 3600.0, 0, 1e-15);
    ws_assert_near(ws_to_si(60.0, WS_UNIT_FPM), 0.3048, 0, 1e-15);
    ws_assert_near(ws_to_si(1.0, WS_UNIT_SLUG), 14.593902937206366, 0, 1e-12);
    ws_assert_near(ws_to_si(1.0, WS_UNIT_SLUG_FT3), 515.3788183931961, 0, 1e-12);
    ws_assert_near(ws_to_si(180.0, WS_UNIT_DEG), 3.14159265358979323846, 0, 1e-15);
    ws_assert_near(ws_to_si(1.0, WS_UNIT_LBF_FT), 4.4482216152605 * 0.3048, 0, 1e-15);
    ws_assert_near(ws_to_si(13762.0, WS_UNIT_LBF), 61216.43, 0.01, 0);
    /* round trip for every unit */
    {
        int u;
        for (u = WS_UNIT_FT; u <= WS_UNIT_NMI; u++)
            ws_assert_near(ws_from_si(ws_to_si(123.456, u), u), 123.456, 0, 1e-14);
    }
    assert_true(isnan(ws_to_si(1.0, 999)));
    assert_true(isnan(ws_from_si(1.0, 0)));
}

static void test_features(void **st)
{
    (void)st;
#ifdef WS_HAVE_CVODE
    assert_int_equal(ws_has_feature(WS_FEATURE_CVODE), 1);
#else
    assert_int_equal(ws_has_feature(WS_FEATURE_CVODE), 0);
#endif
    assert_int_equal(ws_has_feature(999), 0);
    /* each AVX2+FMA kernel: compiled in on x86-64 GCC/clang unless
     * WS_NO_AVX2 or WS_NO_SIMD (the field's also not without IEEE double
     * evaluation), and then in use exactly when the CPU has AVX2 and FMA.
     * The conditions are written out here again, not taken from src/. */
    {
        int cpu = 0, grid = 0, turb = 0;
#if defined(__GNUC__) && defined(__x86_64__)
        __builtin_cpu_init();
        cpu = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#endif
#if defined(__GNUC__) && defined(__x86_64__) && defined(__SSE2__) && \
    !defined(WS_NO_AVX2) && !defined(WS_NO_SIMD)
        grid = cpu;
#endif
#if defined(__GNUC__) && defined(__x86_64__) && !defined(WS_NO_AVX2) && \
    !defined(WS_NO_SIMD) && !defined(__FAST_MATH__) && FLT_EVAL_METHOD == 0
        turb = cpu;
#endif
        assert_int_equal(ws_has_feature(WS_FEATURE_AVX2_GRID), grid);
        assert_int_equal(ws_has_feature(WS_FEATURE_AVX2_TURB), turb);
        (void)cpu;
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_strerror_every_code),
        cmocka_unit_test(test_version),
        cmocka_unit_test(test_units),
        cmocka_unit_test(test_features),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
