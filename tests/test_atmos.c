/* test_atmos.c -- 1976 US Standard Atmosphere (src/ws_atmos.c) against
 * the published tables (NOAA-S/T 76-1562, Table I). */
#include "test_util.h"

#include <stdlib.h>
#include "ws_internal.h" /* ws__isa_table_* (the equations' density) */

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

/* The cubic Hermite table the equations of motion read: within 1e-12
 * relative of the closed form everywhere (bound 5e-13 from the fourth
 * derivative, doc/theory.md "Air density"), exact at the nodes, and the
 * same errors outside the troposphere. */
static void test_density_table(void **st)
{
    ws__isa_table *t = malloc(sizeof *t);
    double h, rho, ref, worst = 0.0, h_worst = 0.0;
    (void)st;
    assert_non_null(t);
    ws__isa_table_init(t);
    for (h = -500.0; h <= 11000.0; h += 0.7373) {
        ws_assert_ok(ws__isa_table_rho(t, h, &rho));
        ws_assert_ok(ws_atmosphere_isa(h, &ref, NULL, NULL, NULL));
        if (fabs(rho / ref - 1.0) > worst) {
            worst = fabs(rho / ref - 1.0);
            h_worst = h;
        }
    }
    assert_true(worst < 1e-12);
    assert_true(worst > 0.0);   /* it is an interpolation, not the formula */
    print_message("density table: worst relative error %.3e at %.0f m\n",
                  worst, h_worst);
    ws_assert_ok(ws__isa_table_rho(t, 11000.0, &rho));
    ws_assert_ok(ws_atmosphere_isa(11000.0, &ref, NULL, NULL, NULL));
    ws_assert_near(rho, ref, 0, 1e-15);
    ws_assert_ok(ws__isa_table_rho(t, 1600.0, &rho));  /* a node */
    ws_assert_ok(ws_atmosphere_isa(1600.0, &ref, NULL, NULL, NULL));
    ws_assert_near(rho, ref, 0, 1e-15);
    rho = -1.0;
    assert_int_equal(ws__isa_table_rho(t, 11000.5, &rho), WS_E_RANGE);
    assert_int_equal(ws__isa_table_rho(t, -500.5, &rho), WS_E_RANGE);
    assert_int_equal(ws__isa_table_rho(t, NAN, &rho), WS_E_NONFINITE);
    assert_int_equal(ws__isa_table_rho(t, INFINITY, &rho), WS_E_NONFINITE);
    ws_assert_near(rho, -1.0, 0, 0);
    free(t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table_values),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_density_table),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
