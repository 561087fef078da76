/* test_atmos.c -- 1976 US Standard Atmosphere (src/ws_atmos.c) against
 * the published tables (NOAA-S/T 76-1562, Table I). */
#include "test_util.h"

static void test_table_values(void **st)
{
    double rho, T, p, a;
    (void)st;
    ws_assert_ok(ws_atmosphere_isa(0.0, &rho, &T, &p, &a));
    ws_assert_near(rho, 1.2250, 0, 1e-4);
    ws_assert_near(T, 288.15, 1e-9, 0);
    ws_assert_near(p, 101325.0, 1e-6, 0);
    ws_assert_near(a, 340.294, 0.001, 0);
    ws_assert_ok(ws_atmosphere_isa(1000.0, &rho, &T, &p, NULL));
    ws_assert_near(rho, 1.1117, 0, 1e-4);
    ws_assert_near(T, 281.651, 0.001, 0);
    ws_assert_near(p, 89876.0, 1.0, 0);
    /* the JAWS field (Denver, ~1600 m) lies between these two rows */
    ws_assert_ok(ws_atmosphere_isa(1500.0, &rho, NULL, NULL, NULL));
    ws_assert_near(rho, 1.0581, 0, 1e-4);
    ws_assert_ok(ws_atmosphere_isa(2000.0, &rho, NULL, NULL, NULL));
    ws_assert_near(rho, 1.0066, 0, 1e-4);
    ws_assert_ok(ws_atmosphere_isa(11000.0, &rho, &T, NULL, NULL));
    ws_assert_near(T, 216.774, 0.001, 0);   /* 11 km geometric */
    ws_assert_near(rho, 0.36480, 0, 2e-4);
}

static void test_errors(void **st)
{
    double rho = -1.0;
    (void)st;
    assert_int_equal(ws_atmosphere_isa(12000.0, &rho, NULL, NULL, NULL), WS_E_RANGE);
    assert_int_equal(ws_atmosphere_isa(-600.0, &rho, NULL, NULL, NULL), WS_E_RANGE);
    assert_int_equal(ws_atmosphere_isa(NAN, &rho, NULL, NULL, NULL), WS_E_NONFINITE);
    ws_assert_near(rho, -1.0, 0, 0);   /* untouched */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table_values),
        cmocka_unit_test(test_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
