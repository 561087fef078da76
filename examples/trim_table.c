/*
 * trim_table.c -- trims the built-in aircraft on the Table 4.1 approach
 * paths (Chang 1985) and prints the trim next to the published values, the
 * linearized modes, and the Table 5.6 phugoid decay time against the
 * eigenvalue-derived one.  The numbers in doc/trim-and-modes.md come from
 *     make examples && ./build/examples/trim_table
 * Density: constant sea-level 1.225 kg/m^3 (doc/aircraft.md, "Density");
 * pass an altitude in m as argv[1] to trim at ISA density there instead
 * (e.g. 1609 for Denver/JAWS).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "windshear.h"

#define FT 0.3048
#define DEG (3.14159265358979323846 / 180.0)
#define LBF 4.4482216152605

typedef struct row {
    const char *name;
    double V_fts, gamma_deg, alpha_deg, surface_deg, T_lbf, T56_s, LD56;
    int surface;                         /* enum ws_trim_surface */
} row;

/* Table 4.1 (V from the appendix in ft/s), Table 5.6 T and L/D. */
static const row ROWS[] = {
    {"PA", 230.0, -3.00, 7.20, -5.62, 13762.0, 70.0, 9.784, WS_TRIM_STABILIZER},
    {"STOL", 118.0, -3.00, 5.61, -5.49, 2343.0, 11.4, 3.1, WS_TRIM_ELEVATOR},
    {"EJ", 248.0, -2.96, 8.28, -6.20, 5147.0, 28.5, 3.691, WS_TRIM_STABILIZER},
};

int main(int argc, char **argv)
{
    ws_sim_config cfg;
    size_t i;
    int j;
    double g = 9.80665;

    ws_sim_config_init(&cfg);
    if (argc > 1) {
        cfg.density_mode = WS_DENSITY_ISA;
        cfg.field_elevation_m = atof(argv[1]);
    } else {
        cfg.density_mode = WS_DENSITY_CONSTANT;
        cfg.density_kgpm3 = 1.225;
    }
    printf("# density: %s\n", argc > 1 ? "ISA at the given field elevation"
                                       : "constant 1.225 kg/m^3");
    printf("%-5s %7s %6s | %8s %8s | %9s %9s | %9s %9s %6s | %5s %8s %4s\n",
           "type", "V kt", "gam", "alpha", "(T4.1)", "surface", "(T4.1)",
           "T lbf", "(T4.1)", "dT%", "iter", "resid", "L/D");
    for (i = 0; i < sizeof ROWS / sizeof ROWS[0]; i++) {
        const row *r = &ROWS[i];
        ws_aircraft ac;
        ws_trim_spec sp;
        ws_trim_result tr;
        ws_error err;
        double surf;
        if (ws_aircraft_builtin(r->name, &ac, &err) != WS_OK) {
            fprintf(stderr, "%s\n", err.message);
            return 1;
        }
        ws_trim_spec_init(&sp);
        sp.airspeed_mps = r->V_fts * FT;
        sp.gamma_rad = r->gamma_deg * DEG;
        sp.trim_surface = r->surface;
        if (ws_trim(&ac, &cfg, &sp, &tr, &err) != WS_OK) {
            fprintf(stderr, "%s: %s\n", r->name, err.message);
            return 1;
        }
        surf = r->surface == WS_TRIM_STABILIZER ? tr.controls.stabilizer_rad
                                                 : tr.controls.elevator_rad;
        printf("%-5s %7.2f %6.2f | %8.3f %8.2f | %9.3f %9.2f | %9.1f %9.0f "
               "%+6.2f | %5d %8.1e %4.2f\n",
               r->name, sp.airspeed_mps / (1852.0 / 3600.0), r->gamma_deg,
               tr.alpha_rad / DEG, r->alpha_deg, surf / DEG, r->surface_deg,
               tr.thrust_N / LBF, r->T_lbf,
               100.0 * (tr.thrust_N / LBF / r->T_lbf - 1.0), (int)tr.iterations,
               tr.residual_norm, tr.CL / tr.CD);
    }

    printf("\n# linearized modes (fixed controls and thrust)\n");
    printf("%-5s %-15s %10s %10s %9s %9s %7s\n", "type", "mode", "re 1/s",
           "im 1/s", "period s", "t_half s", "zeta");
    for (i = 0; i < sizeof ROWS / sizeof ROWS[0]; i++) {
        const row *r = &ROWS[i];
        ws_aircraft ac;
        ws_trim_spec sp;
        ws_trim_result tr;
        ws_mode m[8];
        int32_t n = 0;
        ws_error err;
        ws_aircraft_builtin(r->name, &ac, &err);
        ws_trim_spec_init(&sp);
        sp.airspeed_mps = r->V_fts * FT;
        sp.gamma_rad = r->gamma_deg * DEG;
        sp.trim_surface = r->surface;
        if (ws_trim(&ac, &cfg, &sp, &tr, &err) != WS_OK
            || ws_linear_modes(&ac, &cfg, &tr, m, 8, &n, &err) != WS_OK) {
            fprintf(stderr, "%s: %s\n", r->name, err.message);
            return 1;
        }
        for (j = 0; j < n; j++)
            printf("%-5s %-15s %10.5f %10.5f %9.2f %9.2f %7.3f\n", r->name,
                   m[j].name, m[j].re, m[j].im, m[j].period_s, m[j].t_half_s,
                   m[j].damping_ratio);
        /* Table 5.6: T = (V0/g)(CL/CD); 1/e time of the phugoid = -1/re */
        for (j = 0; j < n; j++)
            if (m[j].name[0] == 'p' && m[j].im > 0.0)
                printf("%-5s Table 5.6 T: published %.1f s (L/D %.3f); "
                       "(V/g)(CL/CD) at our trim %.1f s (L/D %.3f); "
                       "eigenvalue 1/e time %.1f s\n",
                       r->name, r->T56_s, r->LD56,
                       sp.airspeed_mps / g * tr.CL / tr.CD, tr.CL / tr.CD,
                       -1.0 / m[j].re);
    }

    /* PA-TO: the steady climb-out of Fig. 4.8 (160 kt, 1800 fpm). */
    {
        ws_aircraft ac;
        ws_trim_spec sp;
        ws_trim_result tr;
        ws_mode m[8];
        int32_t n = 0;
        ws_error err;
        ws_aircraft_builtin("PA-TO", &ac, &err);
        ws_trim_spec_init(&sp);
        sp.airspeed_mps = 160.0 * 1852.0 / 3600.0;
        sp.gamma_rad = asin(1800.0 * FT / 60.0 / sp.airspeed_mps);
        if (ws_trim(&ac, &cfg, &sp, &tr, &err) != WS_OK
            || ws_linear_modes(&ac, &cfg, &tr, m, 8, &n, &err) != WS_OK) {
            fprintf(stderr, "PA-TO: %s\n", err.message);
            return 1;
        }
        printf("\n# PA-TO climb-out (Fig. 4.8: 160 kt, 1800 fpm, pitch 10 "
               "deg, ~75 %% thrust)\n");
        printf("gamma %.3f deg  theta %.3f deg  alpha %.3f deg  stabilizer "
               "%.3f deg  thrust %.1f lbf = %.4f of max  resid %.1e\n",
               sp.gamma_rad / DEG, tr.theta_rad / DEG, tr.alpha_rad / DEG,
               tr.controls.stabilizer_rad / DEG, tr.thrust_N / LBF,
               tr.thrust_N / ac.thrust_max_N, tr.residual_norm);
        for (j = 0; j < n; j++)
            printf("%-5s %-15s %10.5f %10.5f %9.2f %9.2f %7.3f\n", "PA-TO",
                   m[j].name, m[j].re, m[j].im, m[j].period_s, m[j].t_half_s,
                   m[j].damping_ratio);
    }

    /* Lanchester limit: constant CD and (ideally) constant alpha.  A PA
     * airframe with CL0 0.2, CLa 60, CD 0.05 in level flight at 100 m/s;
     * the pitch stiffness decides how constant alpha stays. */
    printf("\n# Lanchester limit (PA mass/geometry, CLa 60, CD 0.05, level, "
           "100 m/s)\n");
    printf("%8s %8s | %9s %9s | %9s %9s\n", "Cma", "Cmq", "|lam| 1/s",
           "sqrt2 g/V", "1/e s", "(V/g)L/D");
    {
        static const double CMA[3] = {-30.0, -300.0, -1000.0};
        for (i = 0; i < 3; i++) {
            ws_aircraft ac;
            ws_trim_spec sp;
            ws_trim_result tr;
            ws_mode m[8];
            int32_t n = 0;
            ws_error err;
            ws_aircraft_builtin("PA", &ac, &err);
            ac.thrust_incidence_rad = 0.0;
            {
                ws_aero_coeffs z = {0};
                ac.aero = z;
            }
            ac.aero.CL0 = 0.2;
            ac.aero.CLa = 60.0;
            ac.aero.CD0 = 0.05;
            ac.aero.Cma = CMA[i];
            ac.aero.Cmq = -20.0;
            ac.aero.Cmit = -3.0;
            ac.aero.CYb = -1.0;
            ac.aero.Clp = -0.5;
            ac.aero.Cnb = 0.1;
            ac.aero.Cnr = -0.2;
            ac.aero.Clda = 0.1;
            ac.aero.Cndr = -0.1;
            ac.aero.moment_axes = WS_AXES_BODY;
            ws_trim_spec_init(&sp);
            sp.airspeed_mps = 100.0;
            sp.gamma_rad = 0.0;
            if (ws_trim(&ac, &cfg, &sp, &tr, &err) != WS_OK
                || ws_linear_modes(&ac, &cfg, &tr, m, 8, &n, &err) != WS_OK) {
                fprintf(stderr, "lanchester: %s\n", err.message);
                return 1;
            }
            for (j = 0; j < n; j++)
                if (m[j].name[0] == 'p' && m[j].im > 0.0)
                    printf("%8.0f %8.0f | %9.5f %9.5f | %9.1f %9.1f\n",
                           CMA[i], -20.0, hypot(m[j].re, m[j].im),
                           sqrt(2.0) * g / 100.0, -1.0 / m[j].re,
                           100.0 / g * tr.CL / tr.CD);
        }
    }
    return 0;
}
