/*
 * test_scenario_cases.c -- the modelling cases of Table 5.3 inside a
 * scenario.  Case D ("no lateral gradients") must zero the gradient
 * ACROSS the flown track.  For an axisymmetric cell centred on the path
 * the across-track derivatives on the path are, by symmetry, only
 * dW_n/dn = W_r/r (and its pairings with V_E, which points along the
 * track), so Case D must fly almost exactly like Case A -- on any
 * heading.  Zeroing the gradient along a fixed earth axis instead (the
 * defect this guards against) removes along-track shear on paths that
 * are not aligned with that axis and changes the flight.
 */
#include "test_util.h"

#define DEG (3.14159265358979323846 / 180.0)
#define FT 0.3048

static ws_scenario_results fly(double theta_rad, char model_case,
                               const ws_wind *w)
{
    ws_aircraft ac;
    ws_scenario_spec s;
    ws_scenario *sc = NULL;
    ws_scenario_results r;
    ws_error err;
    ws_assert_ok(ws_aircraft_builtin("PA", &ac, &err));
    ws_scenario_spec_init(&s, WS_PHASE_APPROACH);
    s.dt_s = 0.1;
    s.sim.max_substep_s = 0.05;
    s.classify = 0;
    s.path.x0_m = 0.0;
    s.path.y0_m = 0.0;
    s.path.heading_rad = theta_rad;
    s.path.z0_m = 600.0 * FT;        /* cell crossed at 600 ft */
    ws_assert_ok(ws_sim_config_case(&s.sim, model_case));
    if (ws_scenario_create(&s, &ac, w, &sc, &err) != WS_OK)
        fail_msg("create: %s", err.message);
    ws_assert_ok(ws_scenario_run(sc));
    r.struct_size = sizeof r;
    ws_assert_ok(ws_scenario_get_results(sc, &r));
    ws_scenario_free(sc);
    return r;
}

static void case_d_follows_the_track(void **st)
{
    ws_microburst_cell cell;
    ws_wind *w;
    const double amb[3] = {0, 0, 0};
    const double thetas[2] = {0.0, 52.7 * DEG};   /* east, and path AB's */
    int k;
    (void)st;
    ws_microburst_cell_init(&cell, WS_MB_OSEGUERA_BOWLES);
    cell.center_ned_m[0] = 0.0;      /* path reference point (x0, y0) */
    cell.center_ned_m[1] = 0.0;
    cell.peak_outflow_mps = 12.0;
    cell.radius_m = 800.0;
    ws_assert_ok(ws_wind_create_microburst(&cell, 1, amb, &w, NULL));
    for (k = 0; k < 2; k++) {
        ws_scenario_results a = fly(thetas[k], 'A', w);
        ws_scenario_results d = fly(thetas[k], 'D', w);
        print_message("theta %.1f deg: A max dz %.2f m dY100 %.2f m | D max dz %.2f m dY100 %.2f m\n",
                      thetas[k] / DEG, a.max_dz_m, a.dY100_m, d.max_dz_m, d.dY100_m);
        /* the microburst matters ... */
        assert_true(a.max_dz_m > 10.0);
        /* ... and Case D flies like Case A on this symmetric cell */
        ws_assert_near(d.max_dz_m, a.max_dz_m, 0.5, 0.02);
        ws_assert_near(d.min_height_m, a.min_height_m, 0.5, 0.0);
        if (a.window_reached && d.window_reached) {
            ws_assert_near(d.dZ100_m, a.dZ100_m, 0.5, 0.0);
            ws_assert_near(d.dY100_m, a.dY100_m, 0.5, 0.0);
        }
    }
    ws_wind_free(w);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(case_d_follows_the_track),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
