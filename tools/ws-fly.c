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
 * Other numbers are taken whole (no trailing characters), finite and within
 * the option's range; anything else is a usage error naming the option.
 * Exit status: 0 if the flights ran and every output was written, whatever
 * the flights' outcome (ground contact, left the field, ...) except
 * "failed"; 1 on errors, including a flight (primary or go-around re-run)
 * that ended "failed" (the integrator or the wind field gave up: the
 * results and trajectories are still printed and written) and a failed
 * write to stdout or to an output file; 2 on usage errors (bad values,
 * unknown, conflicting or phase-foreign options, an unknown built-in
 * aircraft, a value the library's scenario check refuses for an option).
 */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "windshear.h"
#define WS_TOOL_NAME "ws-fly"
#include "ws_tool_file.h"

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
        "  --aircraft-file F    plain-text aircraft file instead (not with "
        "--aircraft)\n"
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
        "  --const N,E,D        constant wind, m/s, F_E (down +), each "
        "at most 200\n"
        "  --step-gust X,Y,Z    kt, path frame (tailwind +, toward the "
        "right +, down +):\n"
        "                       a wind step at t = 20 s (Fig. 4.10-4.11), "
        "each at most\n"
        "                       200 m/s (388.77 kt)\n"
        "  --turbulence SEV     add MIL-F-8785C Dryden turbulence (light, "
        "moderate,\n"
        "                       severe) along the path to the wind\n"
        "  --turb-height L      height whose MIL sigma and L it takes "
        "(default 300m,\n"
        "                       984 ft; ws_turb_mil_scales_at, any height)\n"
        "  --turb-seed N        realisation, 1..2^31 (default 1)\n"
        "  --outside P          grid outside policy: clamp (default), "
        "ambient, error\n"
        "                       (with --wind only)\n"
        "  --path NAME          preset AB CD GH YZ IJ KL (Tables 5.1-5.2; "
        "default AB)\n"
        "  --x0 L --y0 L        path centre point (dissertation frame: x "
        "east, y south)\n"
        "  --heading A          path heading theta (from +x toward +y),\n"
        "                       at most 720 deg either way\n"
        "  --z0 L               height of the reference path at the "
        "centre\n"
        "  --airspeed V         (approach) trim airspeed (default: Table 4.1, "
        "PA 136kt,\n"
        "                       EJ 147kt, STOL 70kt; else 136kt)\n"
        "  --glide A            (approach) glide slope (default: Table 4.1, "
        "EJ 2.96deg,\n"
        "                       else 3deg)\n"
        "  --dt S               host frame, s, in (0, 1] (default 0.05)\n"
        "  --time-limit S       s, >= 0 (default 0: automatic)\n"
        "  --case A..E          equations case (Table 5.3; default A)\n"
        "  --rotation M         air-mass rotation in the aerodynamic rates: "
        "half-curl\n"
        "                       (Eq. 2.17), spanwise (body-axis gust rates "
        "dw/dy,\n"
        "                       -dw/dx, dv/dx) or none; overrides --case's "
        "(A, B, D\n"
        "                       half-curl; C, E none), wherever it stands\n"
        "  --gradient-scale K   multiply the wind-gradient terms "
        "(Fig. 5.22)\n"
        "  --isa                ISA density with height (default: constant,\n"
        "                       the ISA density at the field, 0 m: 1.225 "
        "kg/m^3)\n"
        "  --rudder-ydot-scale K  multiply Table 4.2's rudder Ydot gain "
        "(default auto)\n"
        "  --roll-thrust R      (takeoff) roll thrust limit, fraction of max "
        "in (0, 1]\n"
        "                       (default 0.75)\n"
        "  --rotate-speed V     (takeoff) rotation airspeed (default 115kt)\n"
        "  --rotate-gain K      (takeoff) pitch gain on the gear, rad/rad, "
        ">= 0\n"
        "                       (default 2)\n"
        "  --no-classify        (approach) do not fly the go-around re-runs\n"
        "  --go-around          (approach) the primary flight also goes "
        "around\n"
        "  --csv F              trajectory CSV (go-around re-runs: F with "
        "_ga15/_ga20)\n"
        "  --netcdf F           trajectory NetCDF (WITH_NETCDF builds)\n"
        "Lengths L, speeds V and angles A take a unit: 300m 984ft 1km, "
        "70mps 136kt\n"
        "600fpm, 3deg 0.05rad; a bare number is m, m/s or deg.  One wind "
        "source at most.\n"
        "(approach) and (takeoff) options are refused with the other "
        "scenario.\n"
        "  -h, --help           this text (anywhere on the command line)\n",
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

/* ---- command line ----------------------------------------------------- */
enum { ANY_PHASE = 0, APPROACH_ONLY = 1, TAKEOFF_ONLY = 2 };
typedef struct optdef {
    const char *name;
    int has_arg;
    int only;          /* ANY_PHASE, APPROACH_ONLY or TAKEOFF_ONLY */
} optdef;

/* Every option, whether it takes a value, and the scenario it applies to
 * (the "(approach)" / "(takeoff)" marks of the usage text). */
static const optdef OPTS[] = {
    {"--aircraft", 1, ANY_PHASE},        {"--aircraft-file", 1, ANY_PHASE},
    {"--gains-from", 1, ANY_PHASE},      {"--wind", 1, ANY_PHASE},
    {"--analytic", 0, ANY_PHASE},        {"--analytic-time", 1, ANY_PHASE},
    {"--const", 1, ANY_PHASE},           {"--step-gust", 1, ANY_PHASE},
    {"--outside", 1, ANY_PHASE},         {"--path", 1, ANY_PHASE},
    {"--turbulence", 1, ANY_PHASE},      {"--turb-height", 1, ANY_PHASE},
    {"--turb-seed", 1, ANY_PHASE},
    {"--x0", 1, ANY_PHASE},              {"--y0", 1, ANY_PHASE},
    {"--heading", 1, ANY_PHASE},         {"--z0", 1, ANY_PHASE},
    {"--airspeed", 1, APPROACH_ONLY},    {"--glide", 1, APPROACH_ONLY},
    {"--dt", 1, ANY_PHASE},              {"--time-limit", 1, ANY_PHASE},
    {"--case", 1, ANY_PHASE},            {"--gradient-scale", 1, ANY_PHASE},
    {"--rotation", 1, ANY_PHASE},
    {"--isa", 0, ANY_PHASE},             {"--rudder-ydot-scale", 1, ANY_PHASE},
    {"--roll-thrust", 1, TAKEOFF_ONLY},  {"--rotate-speed", 1, TAKEOFF_ONLY},
    {"--rotate-gain", 1, TAKEOFF_ONLY},  {"--no-classify", 0, APPROACH_ONLY},
    {"--go-around", 0, APPROACH_ONLY},   {"--csv", 1, ANY_PHASE},
    {"--netcdf", 1, ANY_PHASE}};

static const optdef *find_opt(const char *name)
{
    size_t k;
    for (k = 0; k < sizeof OPTS / sizeof OPTS[0]; k++)
        if (!strcmp(OPTS[k].name, name))
            return &OPTS[k];
    return NULL;
}

static int is_help(const char *a)
{
    return !strcmp(a, "-h") || !strcmp(a, "--help");
}

/* The usage error of a bad value: names the option and the value. */
static int bad_value(const char *opt, const char *val, const char *want)
{
    fprintf(stderr, "ws-fly: bad value '%s' for %s: %s\n", val, opt, want);
    return 2;
}

/* A whole, finite number (strtod; nothing may follow it). */
static int parse_number(const char *s, double *out)
{
    char *end;
    double v = strtod(s, &end);
    if (end == s || *end != '\0' || !isfinite(v))
        return -1;
    *out = v;
    return 0;
}

/* A number within [lo, hi] ((lo, hi] with lo_open); 0, or the usage
 * error's status 2 after the message (want: the accepted range, in
 * words). */
static int number_opt(const char *opt, const char *s, double lo, double hi,
                      int lo_open, const char *want, double *out)
{
    double v;
    if (parse_number(s, &v) != 0 || v < lo || v > hi || (lo_open && v == lo))
        return bad_value(opt, s, want);
    *out = v;
    return 0;
}

/* A wind component's size limit, m/s: above the strongest surface wind
 * measured (113 m/s) and the aircraft's own speeds, so a bigger one is a
 * typing slip, not a study (1e300 used to fly, to nonsense). */
#define WIND_MAX_MPS 200.0

/* N,E,D: three whole finite numbers separated by commas, each of size at
 * most lim. */
static int parse_triple(const char *s, double lim, double v[3])
{
    const char *p = s;
    char *end;
    int k;
    for (k = 0; k < 3; k++) {
        v[k] = strtod(p, &end);
        if (end == p || !(fabs(v[k]) <= lim))
            return -1;
        if (*end != (k < 2 ? ',' : '\0'))
            return -1;
        p = end + 1;
    }
    return 0;
}

/* The option that sets a spec field, for the library's range messages
 * ("spec.airspeed_mps = -5 m/s must be > 0"): a value the library
 * refuses is the user's usage error, reported as the option's. */
static const char *option_of_message(const char *msg)
{
    static const char *const map[][2] = {
        {"spec.airspeed_mps", "--airspeed"},
        {"spec.glide_slope_rad", "--glide"},
        {"spec.rotate_speed_mps", "--rotate-speed"},
        {"spec.dt_s", "--dt"},
        {"spec.time_limit_s", "--time-limit"},
        {"spec.rotate_pitch_gain", "--rotate-gain"},
        {"spec.takeoff_thrust_max_ratio", "--roll-thrust"}};
    size_t k;
    for (k = 0; k < sizeof map / sizeof map[0]; k++) {
        const char *p = strstr(msg, map[k][0]);
        size_t n = strlen(map[k][0]);
        /* the whole name: spec.dt_s is not a prefix of another field */
        if (p && (p[n] == ' ' || p[n] == '\0'))
            return map[k][1];
    }
    return NULL;
}

/* Do paths a and b name the same directory entry (out and ./out, or a
 * symlinked directory)?  The same base name in the same directory, found
 * by the directory's device and inode; a directory that cannot be stat-ed
 * compares by its spelling (check_output then refuses it anyway). */
static int same_entry(const char *a, const char *b)
{
    const char *sa = strrchr(a, '/'), *sb = strrchr(b, '/');
    const char *ba = sa ? sa + 1 : a, *bb = sb ? sb + 1 : b;
    char da[1100], db[1100];
    struct stat x, y;
    if (strcmp(ba, bb) != 0)
        return 0;
    if (strlen(a) >= sizeof da || strlen(b) >= sizeof db)
        return !strcmp(a, b);
    snprintf(da, sizeof da, "%.*s", sa ? (int)(sa - a) + 1 : 1,
             sa ? a : ".");
    snprintf(db, sizeof db, "%.*s", sb ? (int)(sb - b) + 1 : 1,
             sb ? b : ".");
    if (stat(da, &x) == 0 && stat(db, &y) == 0)
        return x.st_dev == y.st_dev && x.st_ino == y.st_ino;
    return !strcmp(a, b);
}

/* Can the output be written?  The library writes a temporary next to
 * path and renames it over path, so create (and remove) one now, before
 * any flying, and refuse a path that is a directory. */
static int check_output(const char *path)
{
    char tmp[1100];
    struct stat st;
    FILE *fp;
    if (strlen(path) > 1000) {
        fprintf(stderr, "ws-fly: output path too long: %.40s...\n", path);
        return -1;
    }
    if (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) {
        fprintf(stderr, "ws-fly: cannot write %s: %s\n", path,
                strerror(EISDIR));
        return -1;
    }
    if (!(fp = create_excl(path, tmp, sizeof tmp))) {
        fprintf(stderr, "ws-fly: cannot write %s: %s\n", tmp,
                strerror(errno));
        return -1;
    }
    fclose(fp);
    remove(tmp);
    return 0;
}

/* stdout was written in full (a full disk, a closed pipe, /dev/full). */
static int stdout_ok(void)
{
    if (fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(stderr, "ws-fly: error writing standard output\n");
        return 0;
    }
    return 1;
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

/* v printed with fmt, or "none" when it is not finite: a takeoff that
 * never lifted off has no liftoff distance, a flight under 1 km no 1 km
 * F-factor mean, and NaN must not be printed as if it were a result. */
static const char *num(char *buf, size_t cap, const char *fmt, double v)
{
    if (!isfinite(v))
        return "none";
    snprintf(buf, cap, fmt, v);
    return buf;
}

/* turbulent: the instantaneous F and N_S peaks are set by how finely the
 * gusts are resolved (the Dryden gust slope has no finite variance), not
 * by the shear; the 1 km mean F is the hazard index then */
static void print_results(const ws_scenario_results *r,
                          const ws_scenario_spec *sp, const char *acname,
                          const char *windname, int turbulent)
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
        char b1[48], b2[32], b3[32], b4[32];
        const char *held = isfinite(r->thrust_ratio_hold)
            ? num(b1, sizeof b1, "thrust held at %.0f %% of max",
                  100.0 * r->thrust_ratio_hold)
            : "thrust not yet held";
        if (isfinite(r->liftoff_distance_m))
            printf("liftoff    %.0f ft from brake release at %.1f kt (t = "
                   "%.1f s); %s\n",
                   r->liftoff_distance_m / FT, r->liftoff_airspeed_mps / KT,
                   r->liftoff_time_s, held);
        else
            printf("liftoff    none (outcome %s); %s\n",
                   ws_outcome_name(r->outcome), held);
        if (isfinite(r->climb_angle_rad))
            printf("climb-out  %s deg, %s fpm, %s kt, pitch %s deg "
                   "(last 20 s)\n",
                   num(b1, sizeof b1, "%.2f", r->climb_angle_rad / DEG),
                   num(b2, sizeof b2, "%.0f",
                       r->climb_rate_mps / FT * 60.0),
                   num(b3, sizeof b3, "%.1f", r->climb_airspeed_mps / KT),
                   num(b4, sizeof b4, "%.2f", r->climb_theta_rad / DEG));
        else
            printf("climb-out  none\n");
        printf("min height %s\n",
               isfinite(r->min_height_m)
                   ? num(b1, sizeof b1, "%.0f ft after first passing 50 ft",
                         r->min_height_m / FT)
                   : "none (never above 50 ft)");
        printf("roll       main wheels up to %.0f ft from the centreline "
               "(runway half-width %.0f ft)%s\n",
               r->roll_max_offset_m / FT, sp->runway_half_width_m / FT,
               r->roll_max_offset_m > sp->runway_half_width_m
                   ? ": OFF THE SIDE OF THE RUNWAY" : "");
    }
    {
        char b1[32], b2[48];
        printf("F-factor   peak %s, 1 km mean peak %s%s\n",
               num(b1, sizeof b1, "%.3f", r->ffactor_peak),
               isfinite(r->ffactor_1km_peak)
                   ? num(b2, sizeof b2, "%.3f", r->ffactor_1km_peak)
                   : "none (under 1 km flown)",
               turbulent ? " (with turbulence the peak and N_S depend on "
               "the gust resolution: read the 1 km mean)" : "");
    }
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
    int have_gust = 0, have_airspeed = 0, have_glide = 0, have_outside = 0;
    int rotation = -1;   /* --rotation: enum ws_wind_rotation, -1 unset */
    const char *gains_from = NULL;
    double analytic_t0 = 18.0 * 3600.0 + 47.0 * 60.0;
    ws_wind *analytic_base = NULL;
    ws_wind *turb = NULL, *base = NULL;  /* --turbulence: wind = base + turb */
    int turb_sev = WS_TURB_NONE, have_turb_opt = 0;
    double turb_height = 300.0, turb_seed = 1.0;
    step_gust gust;
    int have_x0 = 0, have_y0 = 0, have_heading = 0, have_z0 = 0, ret = 1;
    double cw[3] = {0, 0, 0}, x0 = 0, y0 = 0, heading = 0, z0 = 0;
    ws_status rc;

    /* -h/--help anywhere (but not as an option's value) */
    for (i = 1; i < argc; i++) {
        const optdef *d = find_opt(argv[i]);
        if (is_help(argv[i])) {
            usage(stdout);
            return stdout_ok() ? 0 : 1;
        }
        if (d && d->has_arg)
            i++;
    }
    if (argc < 2) {
        usage(stderr);
        return 2;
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
        const optdef *d = find_opt(o);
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
        if (parse_value(a, kind, &(dst)) != 0)                               \
            return bad_value(o, a, kind == 'L' ? "want a length (m, ft, km)" \
                             : kind == 'V' ? "want a speed (mps, kt, fpm)"   \
                                           : "want an angle (deg, rad)");    \
    } while (0)
#define NUM(lo, hi, lo_open, want, dst)                                      \
    do {                                                                     \
        NEED();                                                              \
        if (number_opt(o, a, lo, hi, lo_open, want, &(dst)) != 0)            \
            return 2;                                                        \
    } while (0)
        if (!d) {
            fprintf(stderr, "ws-fly: unknown option '%s'\n", o);
            usage(stderr);
            return 2;
        }
        if ((d->only == APPROACH_ONLY && phase != WS_PHASE_APPROACH) ||
            (d->only == TAKEOFF_ONLY && phase != WS_PHASE_TAKEOFF)) {
            fprintf(stderr, "ws-fly: %s applies to %s only, not to %s\n", o,
                    d->only == APPROACH_ONLY ? "approach" : "takeoff",
                    argv[1]);
            return 2;
        }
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
            long hhmm;
            char *end;
            NEED();
            errno = 0;
            hhmm = strtol(a, &end, 10);
            if (end == a || *end || errno || hhmm < 0 || hhmm > 2359 ||
                hhmm % 100 > 59)
                return bad_value(o, a, "want HHMM, 0000..2359");
            analytic = 1;
            analytic_t0 = (double)(hhmm / 100) * 3600.0 +
                          (double)(hhmm % 100) * 60.0;
        } else if (!strcmp(o, "--gains-from")) {
            NEED();
            gains_from = a;
        } else if (!strcmp(o, "--const")) {
            NEED();
            if (parse_triple(a, WIND_MAX_MPS, cw) != 0)
                return bad_value(o, a, "want N,E,D, three numbers (m/s), "
                                 "each of size at most 200");
            have_const = 1;
        } else if (!strcmp(o, "--step-gust")) {
            NEED();
            /* the limit in m/s, as --const's (200 m/s is 388.77 kt) */
            if (parse_triple(a, HUGE_VAL, gust.w) != 0 ||
                !(fabs(gust.w[0] * KT) <= WIND_MAX_MPS) ||
                !(fabs(gust.w[1] * KT) <= WIND_MAX_MPS) ||
                !(fabs(gust.w[2] * KT) <= WIND_MAX_MPS))
                return bad_value(o, a, "want X,Y,Z, three numbers (kt), "
                                 "each of size at most 200 m/s (388.77 kt)");
            gust.w[0] *= KT;
            gust.w[1] *= KT;
            gust.w[2] *= KT;
            have_gust = 1;
        } else if (!strcmp(o, "--turbulence")) {
            NEED();
            if (!strcmp(a, "light"))
                turb_sev = WS_TURB_LIGHT;
            else if (!strcmp(a, "moderate"))
                turb_sev = WS_TURB_MODERATE;
            else if (!strcmp(a, "severe"))
                turb_sev = WS_TURB_SEVERE;
            else
                return bad_value(o, a, "want light, moderate or severe");
        } else if (!strcmp(o, "--turb-height")) {
            VAL('L', turb_height);
            have_turb_opt = 1;
        } else if (!strcmp(o, "--turb-seed")) {
            NUM(1.0, 2147483648.0, 0, "want a whole number 1..2^31",
                turb_seed);
            if (turb_seed != floor(turb_seed))
                return bad_value(o, a, "want a whole number 1..2^31");
            have_turb_opt = 1;
        } else if (!strcmp(o, "--outside")) {
            NEED();
            have_outside = 1;
            if (!strcmp(a, "clamp"))
                outside = WS_OUTSIDE_CLAMP;
            else if (!strcmp(a, "ambient"))
                outside = WS_OUTSIDE_AMBIENT;
            else if (!strcmp(a, "error"))
                outside = WS_OUTSIDE_ERROR;
            else
                return bad_value(o, a, "want clamp, ambient or error");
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
            if (!(fabs(heading) <= 4.0 * 3.14159265358979323846))
                return bad_value(o, a, "an angle of at most 720 deg "
                                 "either way");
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
            NUM(0.0, 1.0, 1, "want seconds in (0, 1]", sp.dt_s);
        } else if (!strcmp(o, "--time-limit")) {
            NUM(0.0, HUGE_VAL, 0, "want seconds >= 0 (0: automatic)",
                sp.time_limit_s);
        } else if (!strcmp(o, "--case")) {
            NEED();
            if (!a[0] || a[1] || ws_sim_config_case(&sp.sim, a[0]) != WS_OK)
                return bad_value(o, a, "want A, B, C, D or E");
        } else if (!strcmp(o, "--rotation")) {
            NEED();
            if (!strcmp(a, "half-curl"))
                rotation = WS_ROTATION_HALF_CURL;
            else if (!strcmp(a, "spanwise"))
                rotation = WS_ROTATION_SPANWISE;
            else if (!strcmp(a, "none"))
                rotation = WS_ROTATION_NONE;
            else
                return bad_value(o, a, "want half-curl, spanwise or none");
        } else if (!strcmp(o, "--gradient-scale")) {
            NUM(-HUGE_VAL, HUGE_VAL, 0, "want a finite number",
                sp.sim.gradient_scale);
        } else if (!strcmp(o, "--isa")) {
            sp.sim.density_mode = WS_DENSITY_ISA;
        } else if (!strcmp(o, "--rudder-ydot-scale")) {
            NUM(-HUGE_VAL, HUGE_VAL, 0, "want a finite number",
                sp.rudder_ydot_scale);
        } else if (!strcmp(o, "--roll-thrust")) {
            NUM(0.0, 1.0, 1, "want a fraction of the maximum in (0, 1]",
                sp.takeoff_thrust_max_ratio);
        } else if (!strcmp(o, "--rotate-gain")) {
            NUM(0.0, HUGE_VAL, 0, "want a number >= 0 (rad/rad)",
                sp.rotate_pitch_gain);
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
        }
#undef NUM
#undef VAL
#undef NEED
    }
    if (rotation >= 0) /* after the loop: --case does not undo it */
        sp.sim.wind_rotation = rotation;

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
    if (acname && acfile) {
        fprintf(stderr, "ws-fly: --aircraft and --aircraft-file exclude "
                "each other (give one)\n");
        return 2;
    }
    if (have_outside && !windfile) {
        fprintf(stderr, "ws-fly: --outside applies to a --wind grid only\n");
        return 2;
    }
    if (have_turb_opt && turb_sev == WS_TURB_NONE) {
        fprintf(stderr, "ws-fly: --turb-height and --turb-seed need "
                "--turbulence\n");
        return 2;
    }
    if ((csv && !csv[0]) || (nc && !nc[0])) {
        fprintf(stderr, "ws-fly: %s needs a file name, not an empty "
                "string\n", csv && !csv[0] ? "--csv" : "--netcdf");
        return 2;
    }
    if (csv && nc && same_entry(csv, nc)) {
        fprintf(stderr, "ws-fly: --csv '%s' and --netcdf '%s' name the same "
                "file (one would replace the other)\n", csv, nc);
        return 2;
    }
    /* outputs: found unwritable now, not after the flights */
    if (nc && !ws_has_feature(WS_FEATURE_NETCDF)) {
        fprintf(stderr, "ws-fly: --netcdf: this build has no NetCDF "
                "(WITH_NETCDF)\n");
        return 1;
    }
    if ((csv && check_output(csv) != 0) || (nc && check_output(nc) != 0))
        return 1;
    if (!acname)
        acname = phase == WS_PHASE_TAKEOFF ? "PA-TO" : "PA";
    rc = acfile ? ws_aircraft_load(acfile, &ac, &err)
                : ws_aircraft_builtin(acname, &ac, &err);
    if (rc != WS_OK) {
        fprintf(stderr, "ws-fly: aircraft: %s\n", err.message);
        /* a misspelt --aircraft is a usage error; a bad file is not */
        return acfile ? 1 : 2;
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
    if (turb_sev != WS_TURB_NONE) {
        /* MIL-F-8785C Dryden along the path (TRACK clock: a frozen field
         * the aircraft flies through), sigma and L of turb_height, added
         * to the wind: its gradients enter Eq. 2.6 and 2.17 */
        static char tname[200];
        static const char *const sevname[4] = {"", "light", "moderate",
                                                "severe"};
        ws_turb_params tp;
        ws_turb_mil_scales ms;
        const ws_wind *parts[2];
        int np = 0;
        if ((rc = ws_turb_mil_scales_at(turb_height, turb_sev, WS_TURB_DRYDEN,
                                        &ms)) != WS_OK) {
            fprintf(stderr, "ws-fly: --turb-height %g m: %s (0 .. 80000 ft)\n",
                    turb_height, ws_strerror(rc));
            ret = 2;
            goto done;
        }
        ws_turb_params_init(&tp);
        tp.use_custom = 1;
        memcpy(tp.sigma_mps, ms.sigma_mps, sizeof tp.sigma_mps);
        memcpy(tp.scale_m, ms.scale_m, sizeof tp.scale_m);
        tp.seed = (uint64_t)turb_seed;
        tp.span_m = ac.span_m;
        tp.track_heading_rad = 0.5 * 3.14159265358979323846 +
                               sp.path.heading_rad;
        if ((rc = ws_wind_create_turb_mil(&tp, &turb, &err)) != WS_OK) {
            fprintf(stderr, "ws-fly: turbulence: %s\n", err.message);
            goto done;
        }
        if (wind)
            parts[np++] = wind;
        parts[np++] = turb;
        base = wind;
        wind = NULL;
        if ((rc = ws_wind_create_sum(parts, np, &wind, &err)) != WS_OK) {
            fprintf(stderr, "ws-fly: turbulence: %s\n", err.message);
            goto done;
        }
        snprintf(tname, sizeof tname, "%s + %s MIL Dryden turbulence "
                 "(sigma_w %.2f m/s, L_w %.0f ft at %.0f ft, seed %.0f)",
                 windname, sevname[turb_sev], ms.sigma_mps[2],
                 ms.scale_m[2] / FT, turb_height / FT, turb_seed);
        windname = tname;
    }
    if ((rc = ws_scenario_create(&sp, &ac, wind, &sc, &err)) != WS_OK) {
        const char *opt = rc == WS_E_RANGE ? option_of_message(err.message)
                                           : NULL;
        if (opt) {
            fprintf(stderr, "ws-fly: bad value for %s: %s\n", opt,
                    err.message);
            ret = 2;
            goto done;
        }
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
    print_results(&r, &sp, ac.name, windname, turb_sev != WS_TURB_NONE);
    if (rotation >= 0)
        printf("rotation   %s (--rotation)\n",
               sp.sim.wind_rotation == WS_ROTATION_SPANWISE ? "spanwise"
               : sp.sim.wind_rotation == WS_ROTATION_NONE   ? "none"
                                                            : "half-curl");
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
    if (r.outcome == WS_OUTCOME_FAILED || r.ga15_outcome == WS_OUTCOME_FAILED
        || r.ga20_outcome == WS_OUTCOME_FAILED) {
        /* a numerical failure is not a result: scripts must see it */
        fprintf(stderr, "ws-fly: a flight failed: %s\n",
                ws_scenario_errmsg(sc));
        ret = 1;
    }
done:
    if (!stdout_ok())
        ret = 1;
    ws_scenario_free(sc);
    ws_wind_free(wind);   /* the sum first: it borrows base and turb */
    ws_wind_free(base);
    ws_wind_free(turb);
    ws_wind_free(analytic_base);
    ws_grid_free(grid);
    return ret;
}
