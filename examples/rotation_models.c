/*
 * rotation_models.c -- one takeoff flown with the three air-mass rotation
 * models of ws_sim_config.wind_rotation (doc/theory.md section 6): the
 * comparison table in doc/scenarios.md comes from
 *     make examples && ./build/examples/rotation_models
 *
 * The field is an ANALYTIC Oseguera-Bowles microburst cell (not JAWS data):
 * 16 m/s peak outflow, radius 900 m, centred at X_E = (0, 400) m, with an
 * ambient wind (-2, 3, 0) m/s (the reviewer's chk14 case).  PA-TO takes off
 * from the path origin, path heading -90 deg (ws_path convention); it climbs
 * out through the outflow near the ground, where the crosswind W_Y
 * varies with height (dW_Y/dZ), which the half curl counts as an air-mass
 * roll and the spanwise model does not.  Optional argv[1]: host frame in s
 * (default 0.05).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "windshear.h"

#define DEG (3.14159265358979323846 / 180.0)

static const struct {
    int32_t rotation;
    const char *name;
} MODELS[] = {
    {WS_ROTATION_HALF_CURL, "half-curl (Eq. 2.17, Case A)"},
    {WS_ROTATION_SPANWISE, "spanwise"},
    {WS_ROTATION_NONE, "none (as Case C)"},
};

int main(int argc, char **argv)
{
    ws_microburst_cell c;
    ws_wind *w = NULL;
    ws_error err;
    ws_aircraft ac;
    double amb[3] = {-2.0, 3.0, 0.0};
    double dt = argc > 1 ? atof(argv[1]) : 0.05;
    size_t m;

    ws_microburst_cell_init(&c, WS_MB_OSEGUERA_BOWLES);
    c.center_ned_m[0] = 0.0;
    c.center_ned_m[1] = 400.0;
    c.peak_outflow_mps = 16.0;
    c.radius_m = 900.0;
    if (ws_wind_create_microburst(&c, 1, amb, &w, &err) != WS_OK ||
        ws_aircraft_builtin("PA-TO", &ac, &err) != WS_OK) {
        fprintf(stderr, "rotation_models: %s\n", err.message);
        return 1;
    }
    printf("PA-TO takeoff, Oseguera-Bowles cell 400 m abeam (analytic), "
           "dt %.3g s\n", dt);
    printf("%-30s %-16s %8s %10s %10s %10s\n", "wind_rotation", "outcome",
           "t (s)", "max|phi|", "max|y| m", "end y m");
    for (m = 0; m < sizeof MODELS / sizeof MODELS[0]; m++) {
        ws_scenario_spec sp;
        ws_scenario *sc = NULL;
        ws_scenario_results r;
        const double *T;
        int32_t n, k;
        double phimax = 0.0, ymax = 0.0, yend = 0.0, tend = 0.0;
        ws_status rc;

        ws_scenario_spec_init(&sp, WS_PHASE_TAKEOFF);
        sp.sim.wind_rotation = MODELS[m].rotation;
        sp.dt_s = dt;
        sp.path.x0_m = 0.0;
        sp.path.y0_m = 0.0;
        sp.path.heading_rad = -90.0 * DEG;
        sp.path.z0_m = 20.0;
        rc = ws_scenario_create(&sp, &ac, w, &sc, &err);
        if (rc != WS_OK) {
            fprintf(stderr, "rotation_models: %s\n", err.message);
            ws_wind_free(w);
            return 1;
        }
        rc = ws_scenario_run(sc);
        r.struct_size = (uint32_t)sizeof r;
        if (rc < 0 || ws_scenario_get_results(sc, &r) != WS_OK) {
            fprintf(stderr, "rotation_models: %s\n", ws_scenario_errmsg(sc));
            ws_scenario_free(sc);
            ws_wind_free(w);
            return 1;
        }
        T = ws_scenario_trajectory(sc, 0, &n);
        for (k = 0; T && k < n; k++) {
            const double *row = T + (size_t)k * WS_TRAJ_NCOLS;
            if (fabs(row[WS_TRAJ_PHI]) > phimax)
                phimax = fabs(row[WS_TRAJ_PHI]);
            if (fabs(row[WS_TRAJ_Y_PATH]) > ymax)
                ymax = fabs(row[WS_TRAJ_Y_PATH]);
            yend = row[WS_TRAJ_Y_PATH];
            tend = row[0];
        }
        printf("%-30s %-16s %8.1f %10.1f %10.1f %10.1f\n", MODELS[m].name,
               ws_outcome_name(r.outcome), tend, phimax / DEG, ymax, yend);
        ws_scenario_free(sc);
    }
    ws_wind_free(w);
    return 0;
}
