/*
 * ws-fly -- fly the approach or takeoff scenario of Chang (1985) Ch. V
 * through a wind field and print the results (CAT II window, severity,
 * N_S time ratios, F-factor, cell standard deviations; takeoff figures).
 *
 *   ws-fly approach --aircraft PA --wind data/5AU1847.wsg --path AB \
 *          --z0 300ft --csv ab.csv
 *   ws-fly takeoff --aircraft PA-TO --path AB --z0 66ft
 *
 * Values take a unit suffix: m, ft (lengths), kt, mps, fpm (speeds),
 * deg, rad (angles); lengths default to m, speeds to m/s, angles to deg.
 * Exit status: 0 if the flights ran (whatever the outcome), 1 on errors,
 * 2 on usage errors.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "windshear.h"

#define FT 0.3048
#define KT (1852.0 / 3600.0)
#define DEG (3.14159265358979323846 / 180.0)

/* --step-gust: the wind of Fig. 4.10-4.11, uniform, rising linearly over
 * 0.5 s at t = 20 s and then held (dW/dt reported during the rise). */
typedef struct step_gust {
    double w[3];
} step_gust;

static int step_gust_fn(void *ud, double t, const double pos[3],
                        ws_wind_sample *o)
{
    const step_gust *g = ud;
    double a = (t - 20.0) / 0.5, f = a <= 0.0 ? 0.0 : (a >= 1.0 ? 1.0 : a);
    int i;
    (void)pos;
    memset(o, 0, sizeof *o);
    for (i = 0; i < 3; i++) {
        o->wind_ned_mps[i] = f * g->w[i];
        o->dwdt_ned_mps2[i] = (a > 0.0 && a < 1.0) ? g->w[i] / 0.5 : 0.0;
    }
    return 0;
}

/* the Table 4.2 PA column, whose rudder Ydot gain the library scales by
 * 0.05 automatically (WS_SCENARIO rudder_ydot_scale < 0) */
static int is_pa_column(const char *n)
{
    static const char g[] = "generic";
    int i;
    if ((n[0] == 'P' || n[0] == 'p') && (n[1] == 'A' || n[1] == 'a'))
        return 1;
    for (i = 0; g[i]; i++)  /* "generic" gets the PA column too */
        if (n[i] != g[i] && n[i] != g[i] - 32)
            return 0;
    return 1;
}

static void usage(FILE *f)
{
    fputs(
        "usage: ws-fly approach|takeoff [options]\n"
        "  --aircraft NAME      built-in aircraft: PA (default approach), "
        "PA-TO (default\n"
        "                       takeoff), EJ, STOL\n"
        "  --aircraft-file F    plain-text aircraft file instead\n"
        "  --gains-from NAME    Table 4.2 gains of PA, EJ or STOL (default: "
        "by the\n"
        "                       aircraft's name; needed for other names)\n"
        "  --wind F.wsg         gridded wind (default: still air)\n"
        "  --analytic           the analytic field behind the SYNTHETIC "
        "JAWS-like grids,\n"
        "                       flown from 18:47 MDT (as 5AU1847.wsg)\n"
        "  --analytic-time HHMM start time in that field (e.g. 1850; its "
        "cells live\n"
        "                       around the 18:45-18:52 snapshots)\n"
        "  --const N,E,D        constant wind, m/s, F_E (down +)\n"
        "  --step-gust X,Y,Z    kt, path frame (tailwind +, toward the "
        "right +, down +):\n"
        "                       a wind step at t = 20 s (Fig. 4.10-4.11)\n"
        "  --outside P          grid outside policy: clamp (default), "
        "ambient, error\n"
        "  --path NAME          preset AB CD GH YZ IJ KL (Tables 5.1-5.2; "
        "default AB)\n"
        "  --x0 L --y0 L        path centre point (dissertation frame: x "
        "east, y south)\n"
        "  --heading A          path heading theta (from +x toward +y)\n"
        "  --z0 L               height of the reference path at the "
        "centre\n"
        "  --airspeed V         approach trim airspeed (default: Table 4.1, "
        "PA 136kt,\n"
        "                       EJ 147kt, STOL 70kt; else 136kt)\n"
        "  --glide A            glide slope (default: Table 4.1, EJ 2.96deg, "
        "else 3deg)\n"
        "  --dt S               host frame, s (default 0.05)\n"
        "  --time-limit S       s (default: automatic)\n"
        "  --case A..E          equations case (Table 5.3; default A)\n"
        "  --gradient-scale K   multiply the wind-gradient terms "
        "(Fig. 5.22)\n"
        "  --isa                ISA density (default: constant, the "
        "field's)\n"
        "  --rudder-ydot-scale K  multiply Table 4.2's rudder Ydot gain "
        "(default auto)\n"
        "  --roll-thrust R      takeoff roll thrust limit, fraction of max "
        "(default 0.75)\n"
        "  --rotate-speed V     takeoff rotation airspeed (default 115kt)\n"
        "  --rotate-gain K      pitch gain on the gear, rad/rad (default "
        "2)\n"
        "  --no-classify        do not fly the go-around re-runs\n"
        "  --go-around          the primary flight also goes around\n"
        "  --csv F              trajectory CSV (go-around re-runs: F with "
        "_ga15/_ga20)\n"
        "  --netcdf F           trajectory NetCDF (WITH_NETCDF builds)\n"
        "Lengths L, speeds V and angles A take a unit: 300m 984ft 1km, "
        "70mps 136kt\n"
        "600fpm, 3deg 0.05rad; a bare number is m, m/s or deg.  One wind "
        "source at most.\n",
        f);
}

/* value with optional unit suffix; kind 'L' length, 'V' speed, 'A' angle */
static int parse_value(const char *s, int kind, double *out)
{
    char *end;
    double v = strtod(s, &end);
    if (end == s || !isfinite(v))
        return -1;
    if (*end == '\0') {
        *out = kind == 'A' ? v * DEG : v;
        return 0;
    }
    if (kind == 'L' && !strcmp(end, "m"))
        *out = v;
    else if (kind == 'L' && !strcmp(end, "ft"))
        *out = v * FT;
    else if (kind == 'L' && !strcmp(end, "km"))
        *out = v * 1000.0;
    else if (kind == 'V' && !strcmp(end, "kt"))
        *out = v * KT;
    else if (kind == 'V' && (!strcmp(end, "mps") || !strcmp(end, "m/s")))
        *out = v;
    else if (kind == 'V' && !strcmp(end, "fpm"))
        *out = v * FT / 60.0;
    else if (kind == 'A' && !strcmp(end, "deg"))
        *out = v * DEG;
    else if (kind == 'A' && !strcmp(end, "rad"))
        *out = v;
    else
        return -1;
    return 0;
}

static void suffixed(const char *path, const char *suffix, char *out,
                     size_t cap)
{
    const char *dot = strrchr(path, '.');
    const char *slash = strrchr(path, '/');
    if (dot && (!slash || dot > slash))
        snprintf(out, cap, "%.*s%s%s", (int)(dot - path), path, suffix, dot);
    else
        snprintf(out, cap, "%s%s", path, suffix);
}

static void print_results(const ws_scenario_results *r,
                          const ws_scenario_spec *sp, const char *acname,
                          const char *windname)
{
    printf("scenario   %s, aircraft %s, wind %s\n",
           r->phase == WS_PHASE_APPROACH ? "approach" : "takeoff", acname,
           windname);
    printf("path       x0 %.0f m, y0 %.0f m, heading %.1f deg, z0 %.0f ft\n",
           sp->path.x0_m, sp->path.y0_m, sp->path.heading_rad / DEG,
           sp->path.z0_m / FT);
    printf("trim       V %.1f kt, alpha %.2f deg, theta %.2f deg, thrust "
           "%.0f lbf, i_T %.2f deg, delta_E %.2f deg (residual %.1e)\n",
           r->trim_airspeed_mps / KT, r->trim_alpha_rad / DEG,
           r->trim_theta_rad / DEG, r->trim_thrust_N / 4.4482216152605,
           r->trim_stabilizer_rad / DEG, r->trim_elevator_rad / DEG,
           r->trim_residual);
    printf("outcome    %s at t = %.1f s, x = %.0f ft, y = %.0f ft, height "
           "%.0f ft, sink %.1f ft/s\n",
           ws_outcome_name(r->outcome), r->end_time_s, r->end_x_m / FT,
           r->end_y_m / FT, r->end_height_m / FT,
           r->end_sink_rate_mps / FT);
    if (r->phase == WS_PHASE_APPROACH) {
        if (r->window_reached)
            printf("CAT II     dZ100 %+.1f ft, dU100 %+.1f kt, dY100 %+.1f "
                   "ft, dV100 %+.1f kt: window %s\n",
                   r->dZ100_m / FT, r->dU100_mps / KT, r->dY100_m / FT,
                   r->dV100_mps / KT, r->window_met ? "MET" : "MISSED");
        else
            printf("CAT II     window not reached\n");
        printf("max |dz|   %.0f ft above the window; min height %.0f ft\n",
               r->max_dz_m / FT, r->min_height_m / FT);
        if (r->left_cone)
            printf("cone       left the 0.7 deg cone at t = %.1f s, "
                   "height %.0f ft\n",
                   r->ga_time_s, r->ga_height_m / FT);
        else
            printf("cone       stayed inside the 0.7 deg cone\n");
        printf("go-around  15 deg: %s; 20 deg: %s\n",
               r->ga15_outcome == WS_OUTCOME_NONE
                   ? "not flown" : ws_outcome_name(r->ga15_outcome),
               r->ga20_outcome == WS_OUTCOME_NONE
                   ? "not flown" : ws_outcome_name(r->ga20_outcome));
        printf("severity   %s\n", ws_severity_name(r->severity));
        printf("N_S        time ratio |N_S| > 5e-5: %.3f, > 1e-4: %.3f; "
               "max %.2e s^-2\n",
               r->ns_time_ratio1, r->ns_time_ratio2, r->ns_max_abs_ps2);
    } else {
        printf("liftoff    %.0f ft from brake release at %.1f kt (t = "
               "%.1f s); thrust held at %.0f %% of max\n",
               r->liftoff_distance_m / FT, r->liftoff_airspeed_mps / KT,
               r->liftoff_time_s, 100.0 * r->thrust_ratio_hold);
        printf("climb-out  %.2f deg, %.0f fpm, %.1f kt, pitch %.2f deg "
               "(last 20 s)\n",
               r->climb_angle_rad / DEG, r->climb_rate_mps / FT * 60.0,
               r->climb_airspeed_mps / KT, r->climb_theta_rad / DEG);
        printf("min height %.0f ft after first passing 50 ft\n",
               r->min_height_m / FT);
        printf("roll       main wheels up to %.0f ft from the centreline "
               "(runway half-width %.0f ft)%s\n",
               r->roll_max_offset_m / FT, sp->runway_half_width_m / FT,
               r->roll_max_offset_m > sp->runway_half_width_m
                   ? ": OFF THE SIDE OF THE RUNWAY" : "");
    }
    printf("F-factor   peak %.3f, 1 km mean peak %.3f\n", r->ffactor_peak,
           r->ffactor_1km_peak);
    if (r->cell.n_frames > 0)
        printf("cell SD    (%d frames) theta %.2f, phi %.2f, psi %.2f, beta "
               "%.2f, alpha %.2f deg; thrust ratio %.3f; sink %.1f ft/s; "
               "dWx/dx %.4f, dWx/dz %.4f, dWz/dx %.4f, dWz/dz %.4f 1/s\n",
               r->cell.n_frames, r->cell.theta_rad / DEG,
               r->cell.phi_rad / DEG, r->cell.psi_rad / DEG,
               r->cell.beta_rad / DEG, r->cell.alpha_rad / DEG,
               r->cell.thrust_ratio, r->cell.sink_rate_mps / FT,
               r->cell.dWx_dx_ps, r->cell.dWx_dz_ps, r->cell.dWz_dx_ps,
               r->cell.dWz_dz_ps);
}

int main(int argc, char **argv)
{
    ws_scenario_spec sp;
    ws_scenario_results r;
    ws_aircraft ac;
    ws_error err;
    ws_grid *grid = NULL;
    ws_wind *wind = NULL;
    ws_scenario *sc = NULL;
    const char *acname = NULL, *acfile = NULL, *windfile = NULL;
    const char *csv = NULL, *nc = NULL, *pathname = "AB";
    const char *windname = "still air";
    int phase, i, analytic = 0, have_const = 0, outside = WS_OUTSIDE_CLAMP;
    int have_gust = 0, have_airspeed = 0, have_glide = 0;
    const char *gains_from = NULL;
    double analytic_t0 = 18.0 * 3600.0 + 47.0 * 60.0;
    ws_wind *analytic_base = NULL;
    step_gust gust;
    int have_x0 = 0, have_y0 = 0, have_heading = 0, have_z0 = 0, ret = 1;
    double cw[3] = {0, 0, 0}, x0 = 0, y0 = 0, heading = 0, z0 = 0, v;
    ws_status rc;

    if (argc < 2 || !strcmp(argv[1], "-h") || !strcmp(argv[1], "--help")) {
        usage(argc < 2 ? stderr : stdout);
        return argc < 2 ? 2 : 0;
    }
    if (!strcmp(argv[1], "approach"))
        phase = WS_PHASE_APPROACH;
    else if (!strcmp(argv[1], "takeoff"))
        phase = WS_PHASE_TAKEOFF;
    else {
        fprintf(stderr, "ws-fly: unknown scenario '%s'\n", argv[1]);
        usage(stderr);
        return 2;
    }
    ws_scenario_spec_init(&sp, phase);
    for (i = 2; i < argc; i++) {
        const char *o = argv[i];
        const char *a = i + 1 < argc ? argv[i + 1] : NULL;
#define NEED()                                                               \
    do {                                                                     \
        if (!a) {                                                            \
            fprintf(stderr, "ws-fly: %s needs a value\n", o);                \
            return 2;                                                        \
        }                                                                    \
        i++;                                                                 \
    } while (0)
#define VAL(kind, dst)                                                       \
    do {                                                                     \
        NEED();                                                              \
        if (parse_value(a, kind, &(dst)) != 0) {                             \
            fprintf(stderr, "ws-fly: bad value '%s' for %s\n", a, o);        \
            return 2;                                                        \
        }                                                                    \
    } while (0)
        if (!strcmp(o, "--aircraft")) {
            NEED();
            acname = a;
        } else if (!strcmp(o, "--aircraft-file")) {
            NEED();
            acfile = a;
        } else if (!strcmp(o, "--wind")) {
            NEED();
            windfile = a;
        } else if (!strcmp(o, "--analytic")) {
            analytic = 1;
        } else if (!strcmp(o, "--analytic-time")) {
            int hhmm;
            char *end;
            NEED();
            hhmm = (int)strtol(a, &end, 10);
            if (end == a || *end || hhmm < 0 || hhmm > 2359 || hhmm % 100 > 59) {
                fprintf(stderr, "ws-fly: --analytic-time wants HHMM\n");
                return 2;
            }
            analytic = 1;
            analytic_t0 = (hhmm / 100) * 3600.0 + (hhmm % 100) * 60.0;
        } else if (!strcmp(o, "--gains-from")) {
            NEED();
            gains_from = a;
        } else if (!strcmp(o, "--const")) {
            NEED();
            if (sscanf(a, "%lf,%lf,%lf", &cw[0], &cw[1], &cw[2]) != 3) {
                fprintf(stderr, "ws-fly: --const wants N,E,D\n");
                return 2;
            }
            have_const = 1;
        } else if (!strcmp(o, "--step-gust")) {
            NEED();
            if (sscanf(a, "%lf,%lf,%lf", &gust.w[0], &gust.w[1],
                       &gust.w[2]) != 3) {
                fprintf(stderr, "ws-fly: --step-gust wants X,Y,Z (kt)\n");
                return 2;
            }
            gust.w[0] *= KT;
            gust.w[1] *= KT;
            gust.w[2] *= KT;
            have_gust = 1;
        } else if (!strcmp(o, "--outside")) {
            NEED();
            if (!strcmp(a, "clamp"))
                outside = WS_OUTSIDE_CLAMP;
            else if (!strcmp(a, "ambient"))
                outside = WS_OUTSIDE_AMBIENT;
            else if (!strcmp(a, "error"))
                outside = WS_OUTSIDE_ERROR;
            else {
                fprintf(stderr, "ws-fly: unknown outside policy '%s'\n", a);
                return 2;
            }
        } else if (!strcmp(o, "--path")) {
            NEED();
            pathname = a;
        } else if (!strcmp(o, "--x0")) {
            VAL('L', x0);
            have_x0 = 1;
        } else if (!strcmp(o, "--y0")) {
            VAL('L', y0);
            have_y0 = 1;
        } else if (!strcmp(o, "--heading")) {
            VAL('A', heading);
            have_heading = 1;
        } else if (!strcmp(o, "--z0")) {
            VAL('L', z0);
            have_z0 = 1;
        } else if (!strcmp(o, "--airspeed")) {
            VAL('V', sp.airspeed_mps);
            have_airspeed = 1;
        } else if (!strcmp(o, "--glide")) {
            VAL('A', sp.glide_slope_rad);
            have_glide = 1;
        } else if (!strcmp(o, "--dt")) {
            NEED();
            sp.dt_s = atof(a);
        } else if (!strcmp(o, "--time-limit")) {
            NEED();
            sp.time_limit_s = atof(a);
        } else if (!strcmp(o, "--case")) {
            NEED();
            if (ws_sim_config_case(&sp.sim, a[0]) != WS_OK || a[1]) {
                fprintf(stderr, "ws-fly: case must be A..E\n");
                return 2;
            }
        } else if (!strcmp(o, "--gradient-scale")) {
            NEED();
            sp.sim.gradient_scale = atof(a);
        } else if (!strcmp(o, "--isa")) {
            sp.sim.density_mode = WS_DENSITY_ISA;
        } else if (!strcmp(o, "--rudder-ydot-scale")) {
            NEED();
            sp.rudder_ydot_scale = atof(a);
        } else if (!strcmp(o, "--roll-thrust")) {
            NEED();
            sp.takeoff_thrust_max_ratio = atof(a);
        } else if (!strcmp(o, "--rotate-gain")) {
            NEED();
            sp.rotate_pitch_gain = atof(a);
        } else if (!strcmp(o, "--rotate-speed")) {
            VAL('V', sp.rotate_speed_mps);
        } else if (!strcmp(o, "--no-classify")) {
            sp.classify = 0;
        } else if (!strcmp(o, "--go-around")) {
            sp.go_around = 1;
        } else if (!strcmp(o, "--csv")) {
            NEED();
            csv = a;
        } else if (!strcmp(o, "--netcdf")) {
            NEED();
            nc = a;
        } else {
            fprintf(stderr, "ws-fly: unknown option '%s'\n", o);
            usage(stderr);
            return 2;
        }
#undef VAL
#undef NEED
    }
    (void)v;

    if (ws_path_preset(pathname, phase, &sp.path) != WS_OK) {
        fprintf(stderr, "ws-fly: unknown path '%s'\n", pathname);
        return 2;
    }
    if (have_x0)
        sp.path.x0_m = x0;
    if (have_y0)
        sp.path.y0_m = y0;
    if (have_heading)
        sp.path.heading_rad = heading;
    if (have_z0)
        sp.path.z0_m = z0;

    if (!!windfile + analytic + have_const + have_gust > 1) {
        fprintf(stderr, "ws-fly: give one wind source at most (--wind, "
                "--analytic, --const, --step-gust)\n");
        return 2;
    }
    if (!acname)
        acname = phase == WS_PHASE_TAKEOFF ? "PA-TO" : "PA";
    rc = acfile ? ws_aircraft_load(acfile, &ac, &err)
                : ws_aircraft_builtin(acname, &ac, &err);
    if (rc != WS_OK) {
        fprintf(stderr, "ws-fly: aircraft: %s\n", err.message);
        return 1;
    }
    if (phase == WS_PHASE_APPROACH) {
        /* Table 4.1 trim of this aircraft (or of the gains' aircraft) */
        double V, g;
        if (ws_approach_table41(ac.name, &V, &g) == WS_OK ||
            (gains_from && ws_approach_table41(gains_from, &V, &g) == WS_OK)) {
            if (!have_airspeed)
                sp.airspeed_mps = V;
            if (!have_glide)
                sp.glide_slope_rad = g;
        }
    }
    if (gains_from) {
        if (ws_control_gains_table42(gains_from, phase, &sp.gains) != WS_OK) {
            fprintf(stderr, "ws-fly: Table 4.2 has no %s gains for '%s' "
                    "(PA, EJ, STOL landing; PA takeoff)\n",
                    phase == WS_PHASE_TAKEOFF ? "takeoff" : "landing",
                    gains_from);
            return 2;
        }
        sp.gains_from_table = 0;
        /* the PA column is used with its calibrated rudder scale */
        if (sp.rudder_ydot_scale < 0.0 && is_pa_column(gains_from))
            sp.rudder_ydot_scale = 0.05;
    }
    if (windfile) {
        ws_grid_wind_opts go;
        double t0 = 0.0;
        if ((rc = ws_grid_load(windfile, &grid, &err)) != WS_OK) {
            fprintf(stderr, "ws-fly: %s\n", err.message);
            return 1;
        }
        ws_grid_wind_opts_init(&go);
        go.outside = outside;
        go.time_clamp = 1;
        if (ws_grid_get_time(grid, 0, &t0) == WS_OK)
            go.time_offset_s = t0; /* sim t = 0 is the first snapshot */
        if ((rc = ws_wind_create_grid(grid, &go, &wind, &err)) != WS_OK) {
            fprintf(stderr, "ws-fly: %s\n", err.message);
            goto done;
        }
        windname = windfile;
    } else if (analytic) {
        static char aname[80];
        if ((rc = ws_jaws_wind_create_analytic(&analytic_base, &err)) !=
            WS_OK) {
            fprintf(stderr, "ws-fly: %s\n", err.message);
            return 1;
        }
        /* the field's clock is seconds after midnight MDT; the flight
         * starts at sim t = 0 at the chosen time (18:47 by default) */
        if ((rc = ws_wind_create_time_shift(analytic_base, analytic_t0, &wind,
                                            &err)) != WS_OK) {
            fprintf(stderr, "ws-fly: %s\n", err.message);
            goto done;
        }
        snprintf(aname, sizeof aname, "analytic JAWS-like field "
                 "(SYNTHETIC) from %02d:%02d MDT",
                 (int)(analytic_t0 / 3600.0),
                 (int)(fmod(analytic_t0, 3600.0) / 60.0));
        windname = aname;
    } else if (have_gust) {
        /* path frame -> F_E: track azimuth psi = pi/2 + theta */
        double psi = 0.5 * 3.14159265358979323846 + sp.path.heading_rad;
        double gx = gust.w[0], gy = gust.w[1];
        gust.w[0] = gx * cos(psi) - gy * sin(psi);
        gust.w[1] = gx * sin(psi) + gy * cos(psi);
        if ((rc = ws_wind_create_callback(step_gust_fn, &gust, &wind,
                                          &err)) != WS_OK) {
            fprintf(stderr, "ws-fly: %s\n", err.message);
            return 1;
        }
        windname = "step gust at t = 20 s";
    } else if (have_const) {
        if ((rc = ws_wind_create_constant(cw, &wind, &err)) != WS_OK) {
            fprintf(stderr, "ws-fly: %s\n", err.message);
            return 1;
        }
        windname = "constant";
    }
    if ((rc = ws_scenario_create(&sp, &ac, wind, &sc, &err)) != WS_OK) {
        fprintf(stderr, "ws-fly: %s\n", err.message);
        if (rc == WS_E_OPTION && !gains_from && strstr(err.message, "4.2"))
            fprintf(stderr, "ws-fly: fly it with another aircraft's Table "
                    "4.2 gains: --gains-from PA|EJ|STOL\n");
        goto done;
    }
    if ((rc = ws_scenario_run(sc)) != WS_OK) {
        fprintf(stderr, "ws-fly: run: %s\n", ws_scenario_errmsg(sc));
        goto done;
    }
    r.struct_size = sizeof r;
    if ((rc = ws_scenario_get_results(sc, &r)) != WS_OK) {
        fprintf(stderr, "ws-fly: results: %s\n", ws_strerror(rc));
        goto done;
    }
    print_results(&r, &sp, ac.name, windname);
    {
        /* lateral excursion of the primary flight above the window */
        int32_t n, k;
        const double *t = ws_scenario_trajectory(sc, 0, &n);
        double ymax = 0.0, phimax = 0.0;
        for (k = 0; t && k < n; k++) {
            const double *row = t + (size_t)k * WS_TRAJ_NCOLS;
            if (row[WS_TRAJ_HEIGHT] < sp.window_height_m &&
                r.phase == WS_PHASE_APPROACH)
                break;
            if (fabs(row[WS_TRAJ_Y_PATH]) > ymax)
                ymax = fabs(row[WS_TRAJ_Y_PATH]);
            if (fabs(row[WS_TRAJ_PHI]) > phimax)
                phimax = fabs(row[WS_TRAJ_PHI]);
        }
        printf("lateral    max |y| %.0f ft, max |bank| %.1f deg%s\n",
               ymax / FT, phimax / DEG,
               r.phase == WS_PHASE_APPROACH ? " (above the window)" : "");
    }
    if (ws_scenario_errmsg(sc)[0])
        printf("note       %s\n", ws_scenario_errmsg(sc));
    ret = 0;
    for (i = 0; i < r.n_flights && (csv || nc); i++) {
        static const char *const sfx[3] = {"", "_ga15", "_ga20"};
        char path[1024];
        if (!ws_scenario_trajectory(sc, i, NULL))
            continue;
        if (csv) {
            suffixed(csv, sfx[i], path, sizeof path);
            if (ws_scenario_write_csv(sc, i, path, &err) != WS_OK) {
                fprintf(stderr, "ws-fly: %s\n", err.message);
                ret = 1;
            } else
                printf("wrote      %s\n", path);
        }
        if (nc) {
            suffixed(nc, sfx[i], path, sizeof path);
            if (ws_scenario_write_netcdf(sc, i, path, &err) != WS_OK) {
                fprintf(stderr, "ws-fly: %s\n", err.message);
                ret = 1;
            } else
                printf("wrote      %s\n", path);
        }
    }
done:
    ws_scenario_free(sc);
    ws_wind_free(wind);
    ws_wind_free(analytic_base);
    ws_grid_free(grid);
    return ret;
}
