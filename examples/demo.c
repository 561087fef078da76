/*
 * demo.c -- `make demo`: the approach of Chang (1985) Fig. 5.2.  The PA
 * (B727-200 type) is trimmed at 1968 ft on a 3 deg glide slope along path
 * AB, placed so that the glide slope passes the microburst centre at
 * z0 = 300 ft, and flown by the control laws of Eq. 4.6-4.11 through the
 * bundled 5AU1847 grid; the go-around re-runs classify the shear.
 *
 * The grid is SYNTHETIC (JAWS-like, built from documented analytic cells;
 * see data/README.md): the results match the dissertation's in kind, not
 * digit for digit.  Needs only a C compiler and make: RK4, no CVODE, no
 * NetCDF.  Run from the repository root.
 */
#include <stdio.h>

#include "windshear.h"

#define FT 0.3048
#define KT (1852.0 / 3600.0)
#define DEG (3.14159265358979323846 / 180.0)

int main(void)
{
    const char *grid_path = "data/5AU1847.wsg";
    ws_scenario_spec spec;
    ws_scenario_results r;
    ws_grid_wind_opts go;
    ws_aircraft ac;
    ws_error err;
    ws_grid *grid = NULL;
    ws_wind *wind = NULL;
    ws_scenario *sc = NULL;
    double t0 = 0.0;
    int ret = 1;

    err.message[0] = '\0';
    if (ws_aircraft_builtin("PA", &ac, &err) != WS_OK ||
        ws_grid_load(grid_path, &grid, &err) != WS_OK) {
        fprintf(stderr, "demo: %s\n", err.message);
        return 1;
    }
    /* The approach starts 11.4 km before touchdown, outside the 12 km
     * box: hold the edge values there. */
    ws_grid_wind_opts_init(&go);
    go.outside = WS_OUTSIDE_CLAMP;
    go.time_clamp = 1;
    if (ws_grid_get_time(grid, 0, &t0) == WS_OK)
        go.time_offset_s = t0;
    if (ws_wind_create_grid(grid, &go, &wind, &err) != WS_OK)
        goto fail;

    ws_scenario_spec_init(&spec, WS_PHASE_APPROACH);
    if (ws_path_preset("AB", WS_PHASE_APPROACH, &spec.path) != WS_OK)
        goto fail;
    spec.path.z0_m = 300.0 * FT; /* Table 5.1 */
    if (ws_scenario_create(&spec, &ac, wind, &sc, &err) != WS_OK ||
        ws_scenario_run(sc) != WS_OK)
        goto fail;
    r.struct_size = sizeof r;
    if (ws_scenario_get_results(sc, &r) != WS_OK)
        goto fail;

    printf("libwindshear %s demo: PA approach along AB, z0 = 300 ft, "
           "through %s\n(SYNTHETIC JAWS-like grid: compare with Fig. 5.2 "
           "and Table 5.1 in kind only)\n\n",
           ws_version_string(), grid_path);
    printf("trim at 1968 ft      %.0f kt, alpha %.2f deg, i_T %.2f deg, "
           "thrust %.0f lbf\n",
           r.trim_airspeed_mps / KT, r.trim_alpha_rad / DEG,
           r.trim_stabilizer_rad / DEG, r.trim_thrust_N / 4.4482216152605);
    printf("approach outcome     %s (%.0f ft from the threshold, sink "
           "%.1f ft/s)\n",
           ws_outcome_name(r.outcome), r.end_x_m / FT,
           r.end_sink_rate_mps / FT);
    printf("largest deviation    %.0f ft from the glide slope above 100 "
           "ft\n",
           r.max_dz_m / FT);
    if (r.window_reached)
        printf("CAT II window        dZ100 %+.1f ft  dU100 %+.1f kt  dY100 "
               "%+.1f ft  dV100 %+.1f kt  -> %s\n",
               r.dZ100_m / FT, r.dU100_mps / KT, r.dY100_m / FT,
               r.dV100_mps / KT, r.window_met ? "met" : "missed");
    else
        printf("CAT II window        not reached (ground contact first)\n");
    if (r.left_cone)
        printf("go-around            cone left at %.0f ft; 15 deg: %s, "
               "20 deg: %s\n",
               r.ga_height_m / FT,
               r.ga15_outcome == WS_OUTCOME_NONE
                   ? "not flown" : ws_outcome_name(r.ga15_outcome),
               r.ga20_outcome == WS_OUTCOME_NONE
                   ? "not flown" : ws_outcome_name(r.ga20_outcome));
    printf("severity             %s (dissertation, measured JAWS data: "
           "severe)\n",
           ws_severity_name(r.severity));
    printf("N_S time ratios      %.2f (|N_S| > 5e-5), %.2f (> 1e-4)\n",
           r.ns_time_ratio1, r.ns_time_ratio2);
    printf("F-factor             peak %.3f, 1 km mean peak %.3f\n",
           r.ffactor_peak, r.ffactor_1km_peak);
    printf("SD inside the cell   pitch %.2f deg, alpha %.2f deg, roll %.2f "
           "deg, sink %.1f ft/s\n",
           r.cell.theta_rad / DEG, r.cell.alpha_rad / DEG,
           r.cell.phi_rad / DEG, r.cell.sink_rate_mps / FT);
    ret = 0;
    goto done;
fail:
    fprintf(stderr, "demo: %s%s\n", err.message,
            sc ? ws_scenario_errmsg(sc) : "");
done:
    ws_scenario_free(sc);
    ws_wind_free(wind);
    ws_grid_free(grid);
    return ret;
}
