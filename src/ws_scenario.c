/*
 * ws_scenario.c -- the approach scenario of Chang (1985) Ch. V-1 (Fig. 5.1):
 * trim at 1968 ft on the glide slope, the control laws of Eq. 4.6-4.11
 * (ws_control.c) at a fixed host frame through any wind field, the
 * go-around logic and severity classes, and the results of Ch. V-2: the
 * CAT II window (Fig. 5.8-5.11), N_S time ratios (Fig. 5.17-5.18), the
 * F-factor, and standard deviations inside the microburst cell
 * (Fig. 5.24-5.25).  Shared pieces (handle, trajectories, output) are
 * here too; the takeoff lives in ws_takeoff.c.
 */
#include "ws_scenario_int.h"

#include <ctype.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define FT 0.3048
#define KT (1852.0 / 3600.0)
#define DEG (WS_PI / 180.0)

/* ---- specs ----------------------------------------------------------- */
void ws_path_init(ws_path *p)
{
    if (!p)
        return;
    memset(p, 0, sizeof *p);
    p->struct_size = (uint32_t)sizeof *p;
    (void)ws_path_preset("AB", WS_PHASE_APPROACH, p);
}

ws_status ws_path_preset(const char *name, int32_t phase, ws_path *out)
{
    ws_jaws_path jp;
    double z0;
    if (!name || !out)
        return WS_E_NULL;
    if (phase != WS_PHASE_APPROACH && phase != WS_PHASE_TAKEOFF)
        return WS_E_OPTION;
    {
        char up[4] = {0, 0, 0, 0};
        size_t i;
        for (i = 0; i < 3 && name[i]; i++)
            up[i] = (char)toupper((unsigned char)name[i]);
        if (name[i] != '\0' || ws_jaws_path_get(up, &jp) != WS_OK)
            return WS_E_OPTION;
    }
    memset(out, 0, sizeof *out);
    out->struct_size = (uint32_t)sizeof *out;
    /* back from F_E (X_E, Y_E) = (-y, x) to the dissertation's frame */
    out->x0_m = jp.ref_ned_m[1];
    out->y0_m = -jp.ref_ned_m[0];
    out->heading_rad = jp.theta_rad;
    z0 = phase == WS_PHASE_APPROACH ? jp.z0_approach_m : jp.z0_takeoff_m;
    out->z0_m = isfinite(z0) ? z0 : 0.0;
    return WS_OK;
}

void ws_gear_init(ws_gear *g, double mass_kg)
{
    double m, wn, k;
    if (!g)
        return;
    memset(g, 0, sizeof *g);
    g->struct_size = (uint32_t)sizeof *g;
    /* B727-200 layout (GUESS, from public airport-planning drawings):
     * wheelbase about 16.2 m (53 ft), mains about 1.5 m aft of the cg. */
    g->nose_x_m = 14.7;
    g->main_x_m = -1.5;
    g->main_track_m = 5.72;     /* B727 main gear track, 18.8 ft */
    g->strut_z_m = 3.0;
    m = mass_kg > 0.0 ? mass_kg : 76658.0;
    /* static compression 0.25 m: k = m g / 0.25; zeta 0.7 */
    k = m * WS_G0 / 0.25;
    wn = sqrt(k / m);
    g->stiffness_Npm = k;
    g->damping_Nspm = 2.0 * 0.7 * m * wn;
    g->mu_roll = 0.02;          /* dry concrete rolling, textbook value */
    g->mu_side = 0.5;
    g->side_speed_ref_mps = 0.3;
}

void ws_scenario_spec_init(ws_scenario_spec *s, int32_t phase)
{
    if (!s)
        return;
    memset(s, 0, sizeof *s);
    s->struct_size = (uint32_t)sizeof *s;
    s->phase = phase;
    ws_path_init(&s->path);
    if (phase == WS_PHASE_TAKEOFF)
        (void)ws_path_preset("AB", WS_PHASE_TAKEOFF, &s->path);
    ws_sim_config_init(&s->sim);
    /* The laws of Eq. 4.6-4.9 are proportional in pitch: with ISA density
     * the 1968 ft trim drifts (about +60 ft at the window in still air),
     * so the scenarios fly at one density, as the trim table does. */
    s->sim.density_mode = WS_DENSITY_CONSTANT;
    if (ws_atmosphere_isa(s->sim.field_elevation_m, &s->sim.density_kgpm3,
                          NULL, NULL, NULL) != WS_OK)
        s->sim.density_kgpm3 = 1.225;
    s->dt_s = 0.05;
    s->time_limit_s = 0.0;
    s->gains_from_table = 1;
    s->trim_surface = -1;
    ws_control_gains_init(&s->gains);
    s->rudder_ydot_scale = -1.0;
    s->glide_slope_rad = 3.0 * DEG;
    s->start_height_m = 600.0;          /* 1968 ft */
    s->airspeed_mps = 136.0 * KT;       /* Table 4.1, PA */
    s->touchdown_height_m = 0.0;
    s->runway_length_m = 3200.0;
    s->runway_half_width_m = 22.5;
    s->touchdown_short_m = 60.0;
    s->max_touchdown_sink_mps = 20.0 * FT;
    s->classify = 1;
    s->go_around = 0;
    s->cone_rad = 0.7 * DEG;
    s->cone_min_height_m = 100.0 * FT;
    s->ga_pitch1_rad = 15.0 * DEG;
    s->ga_pitch2_rad = 20.0 * DEG;
    s->ga_pitch_rate_radps = 3.0 * DEG;
    s->ga_success_height_m = 1000.0 * FT;
    s->window_height_m = 100.0 * FT;
    s->window_half_height_m = 12.0 * FT;
    s->window_half_width_m = 75.0 * FT;
    s->ns_threshold1_ps2 = 5e-5;
    s->ns_threshold2_ps2 = 1e-4;
    s->cell_radius_m = 18000.0 * FT;
    s->ref_dmin_m = 150.0;
    /* gear: struct_size 0 = defaults scaled to the aircraft at create */
    s->ref_ground_run_m = 5000.0 * FT;
    s->ref_climb_rad = 10.0 * DEG;
    s->initial_speed_mps = 1.0;
    s->thrust_law_speed_mps = 65.0 * KT;
    s->rotate_speed_mps = 115.0 * KT;
    s->rotate_pitch_rad = 10.0 * DEG;
    s->rotate_rate_radps = 3.0 * DEG;
    s->climb_speed_ref_mps = 160.0 * KT;
    s->rotate_pitch_gain = 2.0;
    s->takeoff_thrust_max_ratio = 0.75;
    s->end_height_m = 1500.0 * FT;
    s->takeoff_runway_m = 3500.0;
}

/* ---- small helpers --------------------------------------------------- */
void ws__scn_fail(ws_scenario *sc, const char *fmt, ...)
{
    va_list ap;
    ws_error e;
    va_start(ap, fmt);
    (void)ws__verror(&e, WS_E_INVALID, fmt, ap);
    va_end(ap);
    memcpy(sc->errmsg, e.message, sizeof sc->errmsg);
}

ws_status ws__scn_start(ws_scenario *sc, ws_sim *sim, const ws_state *x,
                        ws_autopilot *ap)
{
    ws_error err;
    ws_status rc;
    if ((rc = ws_sim_set_state(sim, x)) != WS_OK) {
        ws__scn_fail(sc, "initial state: %s", ws_sim_errmsg(sim));
        return rc;
    }
    if ((rc = ws_autopilot_init(ap, &sc->ac, &sc->gains, &err)) != WS_OK) {
        ws__scn_fail(sc, "autopilot: %s", err.message);
        return rc;
    }
    return WS_OK;
}

ws_status ws__scn_push(ws__traj *t, const double *row)
{
    if (t->n == t->cap) {
        int32_t nc = t->cap ? 2 * t->cap : 1024;
        double *p = realloc(t->rows, (size_t)nc * WS_TRAJ_NCOLS *
                                         sizeof(double));
        if (!p)
            return WS_E_NOMEM;
        t->rows = p;
        t->cap = nc;
    }
    memcpy(t->rows + (size_t)t->n * WS_TRAJ_NCOLS, row,
           WS_TRAJ_NCOLS * sizeof(double));
    t->n++;
    return WS_OK;
}


/* All 7 gains finite, field by field (a pointer walk from kE_zdot across
 * the struct's members would be undefined behaviour). */
static int gains_finite(const ws_control_gains *g)
{
    const double k[7] = {g->kE_zdot, g->kR_ydot, g->kR_psi, g->kA_ydot,
                         g->kA_phi,  g->kT_xdot, g->kE_theta};
    return ws__all_finite(k, 7);
}
static void traj_clear(ws__traj *t)
{
    free(t->rows);
    t->rows = NULL;
    t->n = t->cap = 0;
}

void ws__scn_frame(const ws_scenario *sc, const ws_state *x,
                   const ws_state *xdot, const ws_air_data *air, double g,
                   ws__frame *f)
{
    const double *G = air->wind.grad_ned_ps;
    const double *W = air->wind.wind_ned_mps;
    const double *e = sc->e, *n = sc->nrm;
    double rel[2], wdot[3], rc[2];
    int i;
    memset(f, 0, sizeof *f);
    /* the core's position rate is the inertial velocity (Eq. 2.9) */
    memcpy(f->VE, xdot->pos_ned_m, sizeof f->VE);
    rel[0] = x->pos_ned_m[0] - sc->origin[0];
    rel[1] = x->pos_ned_m[1] - sc->origin[1];
    f->s = rel[0] * e[0] + rel[1] * e[1];
    f->y = rel[0] * n[0] + rel[1] * n[1];
    f->h = -x->pos_ned_m[2];
    f->d = -f->s;
    f->vg = f->VE[0] * e[0] + f->VE[1] * e[1];
    f->ydot = f->VE[0] * n[0] + f->VE[1] * n[1];
    f->zdot = f->VE[2];
    f->V = air->airspeed_mps;
    f->Vdot = (x->vel_air_body_mps[0] * xdot->vel_air_body_mps[0] +
               x->vel_air_body_mps[1] * xdot->vel_air_body_mps[1] +
               x->vel_air_body_mps[2] * xdot->vel_air_body_mps[2]) /
              (f->V > 0.0 ? f->V : 1.0);
    f->wind_path[0] = W[0] * e[0] + W[1] * e[1];
    f->wind_path[1] = W[0] * n[0] + W[1] * n[1];
    f->wind_path[2] = W[2];
    /* total derivative of the earth-axis wind following the aircraft,
     * Eq. 2.6: dW/dt + (grad W) V_E */
    for (i = 0; i < 3; i++)
        wdot[i] = air->wind.dwdt_ned_mps2[i] + G[i * 3 + 0] * f->VE[0] +
                  G[i * 3 + 1] * f->VE[1] + G[i * 3 + 2] * f->VE[2];
    /* F = Wdot_x/g - w_h/V with w_h = -W_ZE (Bowles) */
    f->F = (wdot[0] * e[0] + wdot[1] * e[1]) / g +
           W[2] / (f->V > 1.0 ? f->V : 1.0);
    /* path-frame gradients: x along track, z down */
    f->dwx_dx = e[0] * (G[0] * e[0] + G[1] * e[1]) +
                e[1] * (G[3] * e[0] + G[4] * e[1]);
    f->dwx_dz = e[0] * G[2] + e[1] * G[5];
    f->dwz_dx = G[6] * e[0] + G[7] * e[1];
    f->dwz_dz = G[8];
    /* N_S = (W_Z / Z) dW_X/dX, Ch. V-2 (Z floored at 1 m) */
    f->ns = W[2] / (f->h > 1.0 ? f->h : 1.0) * f->dwx_dx;
    rc[0] = x->pos_ned_m[0] - sc->center[0];
    rc[1] = x->pos_ned_m[1] - sc->center[1];
    f->rcenter = sqrt(rc[0] * rc[0] + rc[1] * rc[1]);
}

void ws__scn_fill_row(const ws_state *x, const ws_air_data *air,
                      const ws__frame *f, const ws_controls *u, double dz,
                      int mode, double *row)
{
    row[WS_TRAJ_T] = x->time_s;
    row[WS_TRAJ_X_NED] = x->pos_ned_m[0];
    row[WS_TRAJ_Y_NED] = x->pos_ned_m[1];
    row[WS_TRAJ_Z_NED] = x->pos_ned_m[2];
    row[WS_TRAJ_X_PATH] = f->s;
    row[WS_TRAJ_Y_PATH] = f->y;
    row[WS_TRAJ_HEIGHT] = f->h;
    row[WS_TRAJ_DZ] = dz;
    row[WS_TRAJ_AIRSPEED] = f->V;
    row[WS_TRAJ_GROUNDSPEED] = sqrt(f->VE[0] * f->VE[0] +
                                    f->VE[1] * f->VE[1]);
    row[WS_TRAJ_SINK_RATE] = f->zdot;
    row[WS_TRAJ_ALPHA] = air->alpha_rad;
    row[WS_TRAJ_BETA] = air->beta_rad;
    row[WS_TRAJ_PHI] = x->euler_rad[0];
    row[WS_TRAJ_THETA] = x->euler_rad[1];
    row[WS_TRAJ_PSI] = x->euler_rad[2];
    row[WS_TRAJ_P] = x->omega_body_radps[0];
    row[WS_TRAJ_Q] = x->omega_body_radps[1];
    row[WS_TRAJ_R] = x->omega_body_radps[2];
    row[WS_TRAJ_ELEVATOR] = u->elevator_rad;
    row[WS_TRAJ_AILERON] = u->aileron_rad;
    row[WS_TRAJ_RUDDER] = u->rudder_rad;
    row[WS_TRAJ_STABILIZER] = u->stabilizer_rad;
    row[WS_TRAJ_THRUST] = x->thrust_N;
    row[WS_TRAJ_THRUST_CMD] = u->thrust_cmd;
    row[WS_TRAJ_WIND_X] = f->wind_path[0];
    row[WS_TRAJ_WIND_Y] = f->wind_path[1];
    row[WS_TRAJ_WIND_Z] = f->wind_path[2];
    row[WS_TRAJ_FFACTOR] = f->F;
    row[WS_TRAJ_NS] = f->ns;
    row[WS_TRAJ_MODE] = (double)mode;
}

/* Largest mean of F over 1 km of track (centred windows lying wholly on
 * the flown track; the whole track's mean if it is shorter than 1 km;
 * trapezoidal in the along-track distance, which must increase). */
ws_status ws__scn_ffactor_1km(ws_scenario *sc, const ws__traj *t,
                              double *out_peak)
{
    double *cum, best = NAN;
    int32_t k, lo = 0, hi = 0, n = t->n;
    const double *r = t->rows;
#define S_(i) r[(size_t)(i) * WS_TRAJ_NCOLS + WS_TRAJ_X_PATH]
#define F_(i) r[(size_t)(i) * WS_TRAJ_NCOLS + WS_TRAJ_FFACTOR]
    *out_peak = NAN;
    if (n < 2)
        return WS_OK;
    cum = malloc((size_t)n * sizeof *cum);
    if (!cum) {  /* an error, not a quietly missing figure */
        if (sc)
            ws__scn_fail(sc, "out of memory for the 1 km F-factor mean");
        return WS_E_NOMEM;
    }
    cum[0] = 0.0;
    for (k = 1; k < n; k++) {
        double ds = S_(k) - S_(k - 1);
        cum[k] = cum[k - 1] + (ds > 0.0 ? 0.5 * (F_(k) + F_(k - 1)) * ds
                                        : 0.0);
    }
    for (k = 0; k < n; k++) {
        double a = S_(k) - 500.0, b = S_(k) + 500.0, ia, ib, span;
        while (lo < n - 1 && S_(lo + 1) <= a)
            lo++;
        while (hi < n - 1 && S_(hi) < b)
            hi++;
        if (a < S_(0))
            a = S_(0);
        if (b > S_(n - 1))
            b = S_(n - 1);
        /* integral from S_(0) to a and to b by linear interpolation */
        {
            int32_t i = lo;
            double ds;
            while (i < n - 1 && S_(i + 1) < a)
                i++;
            ds = (i < n - 1) ? S_(i + 1) - S_(i) : 0.0;
            ia = cum[i] + (ds > 0.0 ? (cum[i + 1] - cum[i]) *
                                          (a - S_(i)) / ds
                                    : 0.0);
            i = hi > 0 ? hi - 1 : 0;
            while (i > 0 && S_(i) > b)
                i--;
            ds = (i < n - 1) ? S_(i + 1) - S_(i) : 0.0;
            ib = cum[i] + (ds > 0.0 ? (cum[i + 1] - cum[i]) *
                                          ((b < S_(i + 1) ? b : S_(i + 1)) -
                                           S_(i)) / ds
                                    : 0.0);
        }
        span = b - a;
        if (span > 999.0 || (S_(n - 1) - S_(0) < 1000.0 && span > 1.0)) {
            double m = (ib - ia) / span;
            if (isnan(best) || m > best)
                best = m;
        }
    }
#undef S_
#undef F_
    free(cum);
    *out_peak = best;
    return WS_OK;
}

/* ---- create / free --------------------------------------------------- */
/* Every double of the spec and of its gear, by name, for one finiteness
 * check: a NaN that slips through changes results without a word (a NaN
 * cone_min_height, for one, turned "moderate" into "light"). */
#define SPEC_D(f) {offsetof(ws_scenario_spec, f), #f}
static const struct spec_field {
    size_t off;
    const char *name;
} spec_doubles[] = {
    SPEC_D(dt_s), SPEC_D(time_limit_s), SPEC_D(rudder_ydot_scale),
    SPEC_D(glide_slope_rad), SPEC_D(start_height_m), SPEC_D(airspeed_mps),
    SPEC_D(touchdown_height_m), SPEC_D(runway_length_m),
    SPEC_D(runway_half_width_m), SPEC_D(touchdown_short_m),
    SPEC_D(max_touchdown_sink_mps), SPEC_D(cone_rad),
    SPEC_D(cone_min_height_m), SPEC_D(ga_pitch1_rad), SPEC_D(ga_pitch2_rad),
    SPEC_D(ga_pitch_rate_radps), SPEC_D(ga_success_height_m),
    SPEC_D(window_height_m), SPEC_D(window_half_height_m),
    SPEC_D(window_half_width_m), SPEC_D(ns_threshold1_ps2),
    SPEC_D(ns_threshold2_ps2), SPEC_D(cell_radius_m), SPEC_D(ref_dmin_m),
    SPEC_D(ref_ground_run_m), SPEC_D(ref_climb_rad),
    SPEC_D(initial_speed_mps), SPEC_D(thrust_law_speed_mps),
    SPEC_D(rotate_speed_mps), SPEC_D(rotate_pitch_rad),
    SPEC_D(rotate_rate_radps), SPEC_D(rotate_pitch_gain),
    SPEC_D(takeoff_thrust_max_ratio), SPEC_D(climb_speed_ref_mps),
    SPEC_D(end_height_m), SPEC_D(takeoff_runway_m),
    SPEC_D(gear.nose_x_m), SPEC_D(gear.main_x_m), SPEC_D(gear.main_track_m),
    SPEC_D(gear.strut_z_m), SPEC_D(gear.stiffness_Npm),
    SPEC_D(gear.damping_Nspm), SPEC_D(gear.mu_roll), SPEC_D(gear.mu_side),
    SPEC_D(gear.side_speed_ref_mps),
};
#undef SPEC_D

/* The range of each spec double the scenarios read, by phase (-1: both),
 * with the unit its message shows it in (angles in degrees): a bad value
 * is refused by name, so a host (or ws-fly) can tell which of its inputs
 * it was.  lo < v (lo_open) or lo <= v; v < hi (hi_open) or v <= hi. */
#define SPEC_R(f, ph, lo, lo_open, hi, hi_open, unit)                        \
    {offsetof(ws_scenario_spec, f), #f, ph, lo, hi, lo_open, hi_open, unit}
#define A_ WS_PHASE_APPROACH
#define T_ WS_PHASE_TAKEOFF
static const struct spec_range {
    size_t off;
    const char *name;
    int phase;
    double lo, hi;
    unsigned char lo_open, hi_open;
    const char *unit;   /* "deg": the field is in rad, shown in deg */
} spec_ranges[] = {
    SPEC_R(dt_s, -1, 0.0, 1, 1.0, 0, "s"),
    SPEC_R(time_limit_s, -1, 0.0, 0, HUGE_VAL, 1, "s"),
    SPEC_R(glide_slope_rad, A_, 0.0, 1, 10.0, 1, "deg"),
    SPEC_R(airspeed_mps, A_, 0.0, 1, HUGE_VAL, 1, "m/s"),
    SPEC_R(cone_rad, A_, 0.0, 1, HUGE_VAL, 1, "deg"),
    SPEC_R(ga_success_height_m, A_, 0.0, 1, HUGE_VAL, 1, "m"),
    SPEC_R(ref_dmin_m, A_, 0.0, 1, HUGE_VAL, 1, "m"),
    SPEC_R(cell_radius_m, A_, 0.0, 0, HUGE_VAL, 1, "m"),
    SPEC_R(window_half_height_m, A_, 0.0, 1, HUGE_VAL, 1, "m"),
    SPEC_R(window_half_width_m, A_, 0.0, 1, HUGE_VAL, 1, "m"),
    SPEC_R(runway_length_m, A_, 0.0, 1, HUGE_VAL, 1, "m"),
    SPEC_R(runway_half_width_m, A_, 0.0, 1, HUGE_VAL, 1, "m"),
    SPEC_R(max_touchdown_sink_mps, A_, 0.0, 1, HUGE_VAL, 1, "m/s"),
    SPEC_R(touchdown_short_m, A_, 0.0, 0, HUGE_VAL, 1, "m"),
    SPEC_R(cone_min_height_m, A_, 0.0, 0, HUGE_VAL, 1, "m"),
    SPEC_R(ga_pitch_rate_radps, A_, 0.0, 1, HUGE_VAL, 1, "rad/s"),
    SPEC_R(ns_threshold1_ps2, A_, 0.0, 0, HUGE_VAL, 1, "s^-2"),
    SPEC_R(ns_threshold2_ps2, A_, 0.0, 0, HUGE_VAL, 1, "s^-2"),
    SPEC_R(ga_pitch1_rad, A_, 0.0, 1, 45.0, 1, "deg"),
    SPEC_R(ga_pitch2_rad, A_, 0.0, 1, 45.0, 1, "deg"),
    SPEC_R(ref_climb_rad, T_, 0.0, 1, 30.0, 1, "deg"),
    SPEC_R(ref_ground_run_m, T_, 0.0, 1, HUGE_VAL, 1, "m"),
    SPEC_R(initial_speed_mps, T_, 0.01, 0, HUGE_VAL, 1, "m/s"),
    SPEC_R(thrust_law_speed_mps, T_, 0.0, 1, HUGE_VAL, 1, "m/s"),
    SPEC_R(rotate_pitch_rad, T_, 0.0, 1, 30.0, 1, "deg"),
    SPEC_R(rotate_rate_radps, T_, 0.0, 1, HUGE_VAL, 1, "rad/s"),
    SPEC_R(end_height_m, T_, 0.0, 1, HUGE_VAL, 1, "m"),
    SPEC_R(climb_speed_ref_mps, T_, 0.0, 1, HUGE_VAL, 1, "m/s"),
    SPEC_R(rotate_pitch_gain, T_, 0.0, 0, HUGE_VAL, 1, "rad/rad"),
    SPEC_R(takeoff_thrust_max_ratio, T_, 0.0, 1, 1.0, 0, ""),
    SPEC_R(takeoff_runway_m, T_, 0.0, 1, HUGE_VAL, 1, "m"),
};
#undef A_
#undef T_
#undef SPEC_R

/* in radians for an angle, as the limits were always compared (30 deg
 * converted and back is not 30) */
static int in_range(const struct spec_range *r, double v)
{
    double f = strcmp(r->unit, "deg") ? 1.0 : DEG;
    double lo = r->lo * f, hi = r->hi == HUGE_VAL ? HUGE_VAL : r->hi * f;
    return (r->lo_open ? v > lo : v >= lo) && (r->hi_open ? v < hi : v <= hi);
}

/* "spec.glide_slope_rad = 12 deg, outside (0, 10) deg" */
static ws_status range_error(ws_error *err, const struct spec_range *r,
                             double v)
{
    int deg = !strcmp(r->unit, "deg");
    double x = deg ? v / DEG : v;
    if (r->hi == HUGE_VAL)
        return ws__error(err, WS_E_RANGE,
                         "spec.%s = %g%s%s must be %s %g%s%s", r->name, x,
                         r->unit[0] ? " " : "", r->unit,
                         r->lo_open ? ">" : ">=", r->lo,
                         r->unit[0] && r->lo != 0.0 ? " " : "",
                         r->lo != 0.0 ? r->unit : "");
    return ws__error(err, WS_E_RANGE,
                     "spec.%s = %g%s%s, outside %c%g, %g%c%s%s", r->name, x,
                     r->unit[0] ? " " : "", r->unit, r->lo_open ? '(' : '[',
                     r->lo, r->hi, r->hi_open ? ')' : ']',
                     r->unit[0] ? " " : "", r->unit);
}

static ws_status check_spec(const ws_scenario_spec *s, ws_error *err)
{
    size_t k;
    if (s->struct_size != sizeof *s)
        return ws__error(err, WS_E_VERSION,
                         "ws_scenario_spec.struct_size is %u, expected %u "
                         "(call ws_scenario_spec_init)",
                         (unsigned)s->struct_size, (unsigned)sizeof *s);
    if (s->phase != WS_PHASE_APPROACH && s->phase != WS_PHASE_TAKEOFF)
        return ws__error(err, WS_E_OPTION, "phase %d is not a ws_phase",
                         (int)s->phase);
    if (s->path.struct_size != sizeof s->path)
        return ws__error(err, WS_E_VERSION,
                         "ws_path.struct_size mismatch (ws_path_init)");
    for (k = 0; k < sizeof spec_doubles / sizeof spec_doubles[0]; k++) {
        double v;
        memcpy(&v, (const char *)s + spec_doubles[k].off, sizeof v);
        if (!isfinite(v))
            return ws__error(err, WS_E_NONFINITE, "spec.%s is %g",
                             spec_doubles[k].name, v);
    }
    if ((s->classify != 0 && s->classify != 1) ||
        (s->go_around != 0 && s->go_around != 1) ||
        (s->gains_from_table != 0 && s->gains_from_table != 1))
        return ws__error(err, WS_E_OPTION, "classify, go_around and "
                         "gains_from_table are 0 or 1 (%d, %d, %d)",
                         (int)s->classify, (int)s->go_around,
                         (int)s->gains_from_table);
    if (!isfinite(s->path.x0_m) || !isfinite(s->path.y0_m) ||
        !isfinite(s->path.z0_m) || !isfinite(s->path.heading_rad))
        return ws__error(err, WS_E_NONFINITE, "non-finite path");
    for (k = 0; k < sizeof spec_ranges / sizeof spec_ranges[0]; k++) {
        const struct spec_range *r = &spec_ranges[k];
        double v;
        if (r->phase >= 0 && r->phase != (int)s->phase)
            continue;
        if (r->off == offsetof(ws_scenario_spec, ga_pitch_rate_radps) &&
            !s->classify && !s->go_around)
            continue;   /* only the go-around flights use it */
        memcpy(&v, (const char *)s + r->off, sizeof v);
        if (!in_range(r, v))
            return range_error(err, r, v);
    }
    if (s->phase == WS_PHASE_APPROACH) {
        if (!(s->start_height_m > s->window_height_m) ||
            !(s->window_height_m > s->touchdown_height_m))
            return ws__error(err, WS_E_RANGE,
                             "need spec.start_height_m > window_height_m > "
                             "touchdown_height_m (%g, %g, %g m)",
                             s->start_height_m, s->window_height_m,
                             s->touchdown_height_m);
    } else {
        if (!(s->rotate_speed_mps > s->initial_speed_mps))
            return ws__error(err, WS_E_RANGE,
                             "need spec.rotate_speed_mps > "
                             "initial_speed_mps (%g, %g m/s)",
                             s->rotate_speed_mps, s->initial_speed_mps);
        if (s->gear.struct_size != 0 && s->gear.struct_size != sizeof s->gear)
            return ws__error(err, WS_E_VERSION,
                             "ws_gear.struct_size mismatch (ws_gear_init)");
    }
    if (s->trim_surface != -1 && s->trim_surface != WS_TRIM_STABILIZER &&
        s->trim_surface != WS_TRIM_ELEVATOR)
        return ws__error(err, WS_E_OPTION, "trim_surface %d unknown",
                         (int)s->trim_surface);
    return WS_OK;
}

static ws_status approach_prepare(ws_scenario *sc, ws_error *err)
{
    const ws_scenario_spec *s = &sc->spec;
    double tg = tan(s->glide_slope_rad), dtd, w[3] = {0.0, 0.0, 0.0};
    ws_trim_spec ts;
    ws_trim_result tr;
    ws_status rc;
    /* Fig. 5.1: touchdown z0/tan(gamma) beyond the centre; the start is on
     * the glide slope at start_height */
    dtd = s->path.z0_m / tg;
    sc->origin[0] = sc->center[0] + sc->e[0] * dtd;
    sc->origin[1] = sc->center[1] + sc->e[1] * dtd;
    sc->start[0] = sc->origin[0] - sc->e[0] * s->start_height_m / tg;
    sc->start[1] = sc->origin[1] - sc->e[1] * s->start_height_m / tg;
    sc->start[2] = -s->start_height_m;
    if (sc->wind) {
        ws_wind_sample ws;
        /* the trim sees the mean wind: turbulence parts left out, so the
         * gust at the start point does not become the reference attitude,
         * thrust and sink rate (the flight starts from the trim's
         * air-relative state and meets the gust at once) */
        rc = ws_wind_sample_mean_at(sc->wind, 0.0, sc->start, &ws);
        if (rc != WS_OK)
            return ws__error(err, rc,
                             "wind at the start point (%.0f, %.0f, %.0f) m "
                             "F_E: %s (a grid needs an outside policy other "
                             "than ERROR when the start lies outside it)",
                             sc->start[0], sc->start[1], sc->start[2],
                             ws_strerror(rc));
        memcpy(w, ws.wind_ned_mps, sizeof w);
    }
    ws_trim_spec_init(&ts);
    ts.airspeed_mps = s->airspeed_mps;
    ts.gamma_rad = -s->glide_slope_rad;
    ts.track_rad = sc->psi_track;
    memcpy(ts.pos_ned_m, sc->start, sizeof ts.pos_ned_m);
    memcpy(ts.wind_ned_mps, w, sizeof w);
    ts.trim_surface = sc->trim_surface;
    rc = ws_trim(&sc->ac, &s->sim, &ts, &tr, err);
    if (rc != WS_OK)
        return rc;
    sc->trim = tr;
    {
        double L[9], VE[3];
        ws_dcm_body_from_ned(tr.state.euler_rad, L);
        ws__mat3t_vec(L, tr.state.vel_air_body_mps, VE);
        sc->zdot_trim = VE[2] + w[2];
    }
    if (s->time_limit_s > 0.0)
        sc->time_limit_s = s->time_limit_s;
    else
        sc->time_limit_s = (s->start_height_m / tg + s->runway_length_m) /
                               s->airspeed_mps * 1.5 + 60.0;
    return WS_OK;
}

ws_status ws_scenario_create(const ws_scenario_spec *spec,
                             const ws_aircraft *aircraft, const ws_wind *wind,
                             ws_scenario **out, ws_error *err)
{
    ws_scenario *sc;
    ws_status rc;
    if (!out)
        return ws__error(err, WS_E_NULL, "output pointer is NULL");
    *out = NULL;   /* on every failure (doc/api.md, conventions) */
    if (!spec || !aircraft)
        return ws__error(err, WS_E_NULL, "spec or aircraft is NULL");
    if ((rc = check_spec(spec, err)) != WS_OK)
        return rc;
    if ((rc = ws_aircraft_check(aircraft, err)) != WS_OK)
        return rc;
    sc = calloc(1, sizeof *sc);
    if (!sc)
        return ws__error(err, WS_E_NOMEM, "out of memory for the scenario");
    sc->spec = *spec;
    sc->ac = *aircraft;
    sc->wind = wind;
    if (spec->gains_from_table) {
        if (ws_control_gains_table42(aircraft->name, spec->phase,
                                     &sc->gains) != WS_OK) {
            free(sc);
            return ws__error(err, WS_E_OPTION,
                             "Table 4.2 has no %s gains for aircraft "
                             "'%.31s' (set gains_from_table = 0 and gains)",
                             spec->phase == WS_PHASE_TAKEOFF ? "takeoff"
                                                             : "landing",
                             aircraft->name);
        }
    } else {
        if (spec->gains.struct_size != sizeof spec->gains) {
            free(sc);
            return ws__error(err, WS_E_VERSION,
                             "spec.gains not initialised "
                             "(ws_control_gains_init)");
        }
        if (!gains_finite(&spec->gains)) {
            free(sc);
            return ws__error(err, WS_E_NONFINITE,
                             "spec.gains has a NaN or Inf gain");
        }
        sc->gains = spec->gains;
    }
    {
        double k = spec->rudder_ydot_scale;
        if (k < 0.0)
            k = (spec->gains_from_table &&
                 (ws__prefix_ci(aircraft->name, "PA") ||
                  ws__prefix_ci(aircraft->name, "generic")))
                    ? 0.05
                    : 1.0;
        sc->gains.kR_ydot *= k;
    }
    if (spec->trim_surface == -1)
        sc->trim_surface = aircraft->aero.Cmit != 0.0 ? WS_TRIM_STABILIZER
                                                      : WS_TRIM_ELEVATOR;
    else
        sc->trim_surface = spec->trim_surface;
    /* geometry: (x0, y0) x east, y south -> F_E (-y0, x0); the track
     * azimuth psi = pi/2 + theta */
    sc->center[0] = -spec->path.y0_m;
    sc->center[1] = spec->path.x0_m;
    sc->psi_track = ws__wrap_pi(0.5 * WS_PI + spec->path.heading_rad);
    sc->e[0] = cos(sc->psi_track);
    sc->e[1] = sin(sc->psi_track);
    sc->nrm[0] = -sc->e[1];
    sc->nrm[1] = sc->e[0];
    /* Case D zeroes the gradient across THIS path (Table 5.3: the
     * runway-frame dW/dY_E), so the sim needs the track azimuth. */
    sc->spec.sim.lateral_track_rad = sc->psi_track;
    if (spec->phase == WS_PHASE_APPROACH)
        rc = approach_prepare(sc, err);
    else
        rc = ws__takeoff_prepare(sc, err);
    if (rc == WS_OK && !(sc->time_limit_s / spec->dt_s
                         <= WS_SCENARIO_MAX_STEPS))
        /* A trajectory row per frame: refuse here what no memory holds,
         * rather than grow to a gigabyte and then fail with WS_E_NOMEM
         * (dt_s = 1e-17 s did), or step for ever (time_limit_s = 1e300). */
        rc = ws__error(err, WS_E_RANGE, "time limit %g s at dt_s = %g s is "
                       "%.3g frames per flight, more than "
                       "WS_SCENARIO_MAX_STEPS (%d)", sc->time_limit_s,
                       spec->dt_s, sc->time_limit_s / spec->dt_s,
                       WS_SCENARIO_MAX_STEPS);
    if (rc != WS_OK) {
        free(sc);
        return rc;
    }
    *out = sc;
    return WS_OK;
}

void ws_scenario_free(ws_scenario *sc)
{
    int i;
    if (!sc)
        return;
    for (i = 0; i < WS__NFLIGHT; i++)
        traj_clear(&sc->traj[i]);
    free(sc);
}

const char *ws_scenario_errmsg(const ws_scenario *sc)
{
    return sc ? sc->errmsg : "";
}

/* ---- the approach flight --------------------------------------------- */
typedef struct cell_acc {
    int32_t n;
    double s[11];
} cell_acc;

typedef struct approach_run {
    int primary;              /* flight 0: window, N_S, cell statistics */
    double ga_pitch;          /* > 0: go around at the cone exit */
    int32_t outcome;
    int left_cone;
    double ga_time, ga_height;
    int window_reached;
    double dZ, dU, dY, dV;
    int32_t ns_n, ns_n1, ns_n2;
    double ns_max;
    double F_peak;
    cell_acc cell;
    double end_t, end_s, end_y, end_h, end_sink, min_h, max_dz;
} approach_run;

static void set_end(approach_run *ar, double t, double s, double y,
                    double h, double sink)
{
    ar->end_t = t;
    ar->end_s = s;
    ar->end_y = y;
    ar->end_h = h;
    ar->end_sink = sink;
}

/* The outcome of reaching the ground at (s, y) with sink rate zdot. */
static int32_t ground_outcome(const ws_scenario *sc, int ga_mode, double s,
                              double y, double zdot)
{
    const ws_scenario_spec *p = &sc->spec;
    if (!ga_mode && s >= -p->touchdown_short_m &&
        s <= p->runway_length_m && fabs(y) <= p->runway_half_width_m &&
        zdot <= p->max_touchdown_sink_mps)
        return WS_OUTCOME_TOUCHDOWN;
    return WS_OUTCOME_GROUND_CONTACT;
}

static ws_status fly_approach(ws_scenario *sc, int flight, approach_run *ar)
{
    const ws_scenario_spec *p = &sc->spec;
    const double g = p->sim.gravity_mps2 > 0.0 ? p->sim.gravity_mps2 : WS_G0;
    const double tg = tan(p->glide_slope_rad);
    const double s_window = -p->window_height_m / tg;
    ws__traj *traj = &sc->traj[flight];
    ws_sim *sim = NULL;
    ws_autopilot ap;
    ws_controls u;
    ws_state x, xd;
    ws_air_data air;
    ws_control_input in;
    ws__frame f, fprev;
    double row[WS_TRAJ_NCOLS];
    int ga_mode = 0, have_prev = 0, window_done = 0;
    ws_status rc;
    ws_error err;

    ar->outcome = WS_OUTCOME_FAILED;
    ar->ga_time = ar->ga_height = NAN;
    ar->dZ = ar->dU = ar->dY = ar->dV = NAN;
    ar->ns_max = 0.0;
    ar->F_peak = NAN;
    ar->min_h = INFINITY;
    ar->max_dz = 0.0;
    memset(&fprev, 0, sizeof fprev);

    rc = ws_sim_create(&p->sim, &sc->ac, sc->wind, &sim, &err);
    if (rc != WS_OK) {
        ws__scn_fail(sc, "sim: %s", err.message);
        return rc;
    }
    x = sc->trim.state;
    x.time_s = 0.0;
    memcpy(x.pos_ned_m, sc->start, sizeof x.pos_ned_m);
    x.thrust_rate_Nps = 0.0;
    if ((rc = ws__scn_start(sc, sim, &x, &ap)) != WS_OK) {
        ws_sim_free(sim);
        return rc;
    }
    ap.trim = sc->trim.controls;
    ap.theta_ref_rad = sc->trim.theta_rad;
    ap.phi_ref_rad = sc->trim.state.euler_rad[0];
    ap.psi_ref_rad = sc->trim.state.euler_rad[2];
    ap.airspeed_ref_mps = p->airspeed_mps;
    u = sc->trim.controls;
    ws_control_input_init(&in);

    for (;;) {
        double dz, zr, yr;
        if ((rc = ws_sim_get_state(sim, &x)) != WS_OK)
            break;
        rc = ws_derivatives(sim, &x, &u, &xd, &air);
        if (rc != WS_OK) {
            ar->outcome = (rc == WS_E_OUTSIDE) ? WS_OUTCOME_LEFT_FIELD
                          : (rc == WS_E_BELOW_GROUND)
                              ? ground_outcome(sc, ga_mode, fprev.s,
                                               fprev.y, fprev.zdot)
                              : WS_OUTCOME_FAILED;
            if (ar->outcome == WS_OUTCOME_FAILED)
                ws__scn_fail(sc, "t = %.2f s: %s", x.time_s,
                             ws_sim_errmsg(sim));
            set_end(ar, x.time_s, fprev.s, fprev.y, fprev.h, fprev.zdot);
            rc = WS_OK;
            break;
        }
        ws__scn_frame(sc, &x, &xd, &air, g, &f);
        dz = f.h - f.d * tg;

        /* ---- guidance and mode logic -------------------------------- */
        if (!ga_mode && ws_outside_cone(f.h, f.y, f.d, p->glide_slope_rad,
                                        p->cone_rad, p->cone_min_height_m)) {
            if (!ar->left_cone) {
                ar->left_cone = 1;
                ar->ga_time = x.time_s;
                ar->ga_height = f.h;
            }
            if (ar->ga_pitch > 0.0) {
                /* Ch. IV-4: full thrust and the go-around pitch */
                ga_mode = 1;
                ap.pitch_mode = WS_PITCH_GO_AROUND;
                ap.theta_cmd_rad = ar->ga_pitch;
                ap.theta_cmd_rate_radps = p->ga_pitch_rate_radps;
                ap.thrust_mode = WS_THRUST_FULL;
            }
        }
        if (!ga_mode)
            ws_reference_rates(f.h, f.y, f.d, f.vg, p->ref_dmin_m, &zr, &yr);
        else {
            zr = 0.0; /* go around: stop the descent */
            yr = 0.0; /* hold the track */
        }
        in.sink_rate_mps = f.zdot;
        in.sink_rate_ref_mps = zr;
        in.side_speed_mps = f.ydot;
        in.side_speed_ref_mps = yr;
        memcpy(in.euler_rad, x.euler_rad, sizeof in.euler_rad);
        in.airspeed_mps = f.V;
        in.airspeed_dot_mps2 = f.Vdot;
        in.thrust_N = x.thrust_N;
        in.thrust_rate_Nps = x.thrust_rate_Nps;
        if ((rc = ws_autopilot_update(&ap, &in, p->dt_s, &u)) != WS_OK) {
            ws__scn_fail(sc, "autopilot update failed at t = %.2f s",
                         x.time_s);
            break;
        }

        /* ---- record ------------------------------------------------- */
        ws__scn_fill_row(&x, &air, &f, &u, dz, ga_mode, row);
        if ((rc = ws__scn_push(traj, row)) != WS_OK) {
            ws__scn_fail(sc, "out of memory for the trajectory");
            break;
        }
        if (f.h < ar->min_h)
            ar->min_h = f.h;
        if (isnan(ar->F_peak) || f.F > ar->F_peak)
            ar->F_peak = f.F;
        if (ar->primary) {
            if (!window_done && !ga_mode) {
                if (have_prev && fprev.s < s_window && f.s >= s_window) {
                    /* interpolate to the window plane */
                    double a = (s_window - fprev.s) / (f.s - fprev.s);
                    double dzp = fprev.h - fprev.d * tg;
                    ar->window_reached = 1;
                    ar->dZ = dzp + a * (dz - dzp);
                    ar->dU = fprev.V + a * (f.V - fprev.V) - p->airspeed_mps;
                    ar->dY = fprev.y + a * (f.y - fprev.y);
                    ar->dV = fprev.ydot + a * (f.ydot - fprev.ydot);
                    window_done = 1;
                } else if (f.h >= p->window_height_m) {
                    ar->ns_n++;
                    if (fabs(f.ns) > p->ns_threshold1_ps2)
                        ar->ns_n1++;
                    if (fabs(f.ns) > p->ns_threshold2_ps2)
                        ar->ns_n2++;
                    if (fabs(f.ns) > ar->ns_max)
                        ar->ns_max = fabs(f.ns);
                    if (!ga_mode && fabs(dz) > ar->max_dz)
                        ar->max_dz = fabs(dz);
                }
            }
            if (f.rcenter <= p->cell_radius_m) {
                double v[11];
                int i;
                v[0] = x.euler_rad[1] - sc->trim.theta_rad;
                v[1] = x.euler_rad[0] - sc->trim.state.euler_rad[0];
                v[2] = ws__wrap_pi(x.euler_rad[2] - sc->trim.state.euler_rad[2]);
                v[3] = air.beta_rad;
                v[4] = air.alpha_rad - sc->trim.alpha_rad;
                v[5] = (x.thrust_N - sc->trim.thrust_N) /
                       (sc->trim.thrust_N > 0.0 ? sc->trim.thrust_N : 1.0);
                v[6] = f.zdot - sc->zdot_trim;
                v[7] = f.dwx_dx;
                v[8] = f.dwx_dz;
                v[9] = f.dwz_dx;
                v[10] = f.dwz_dz;
                for (i = 0; i < 11; i++)
                    ar->cell.s[i] += v[i] * v[i];
                ar->cell.n++;
            }
        }
        fprev = f;
        have_prev = 1;

        /* ---- end conditions before the step ------------------------- */
        if (f.h <= p->touchdown_height_m) {
            ar->outcome = ground_outcome(sc, ga_mode, f.s, f.y, f.zdot);
            set_end(ar, x.time_s, f.s, f.y, f.h, f.zdot);
            break;
        }
        if (ga_mode && f.h >= p->ga_success_height_m) {
            ar->outcome = WS_OUTCOME_GO_AROUND;
            set_end(ar, x.time_s, f.s, f.y, f.h, f.zdot);
            break;
        }
        if (x.time_s >= sc->time_limit_s) {
            ar->outcome = WS_OUTCOME_TIME_LIMIT;
            set_end(ar, x.time_s, f.s, f.y, f.h, f.zdot);
            break;
        }

        /* ---- step --------------------------------------------------- */
        rc = ws_step(sim, p->dt_s, &u);
        if (rc == WS_OK)
            continue;
        if (rc == WS_EVENT_GROUND) {
            ws_state xn;
            double a, sg, yg;
            (void)ws_sim_get_state(sim, &xn);
            /* interpolate the crossing of touchdown_height */
            a = (f.h - p->touchdown_height_m) /
                (f.h + xn.pos_ned_m[2] > 0.0 ? f.h + xn.pos_ned_m[2] : 1.0);
            sg = f.s + a * f.vg * p->dt_s;
            yg = f.y + a * f.ydot * p->dt_s;
            ar->outcome = ground_outcome(sc, ga_mode, sg, yg, f.zdot);
            set_end(ar, x.time_s + a * p->dt_s, sg, yg,
                    p->touchdown_height_m, f.zdot);
            rc = WS_OK;
            break;
        }
        if (rc == WS_EVENT_LEFT_FIELD || rc == WS_E_OUTSIDE) {
            ar->outcome = WS_OUTCOME_LEFT_FIELD;
            set_end(ar, x.time_s, f.s, f.y, f.h, f.zdot);
            rc = WS_OK;
            break;
        }
        if (rc == WS_E_BELOW_GROUND) {
            /* a substep went below the field's ground: extrapolate */
            double tt = f.zdot > 0.0 ? (f.h - p->touchdown_height_m) / f.zdot
                                     : 0.0;
            if (tt > p->dt_s)
                tt = p->dt_s;
            ar->outcome = ground_outcome(sc, ga_mode, f.s + f.vg * tt,
                                         f.y + f.ydot * tt, f.zdot);
            set_end(ar, x.time_s + tt, f.s + f.vg * tt, f.y + f.ydot * tt,
                    p->touchdown_height_m, f.zdot);
            rc = WS_OK;
            break;
        }
        ar->outcome = WS_OUTCOME_FAILED;
        ws__scn_fail(sc, "ws_step at t = %.2f s: %s", x.time_s,
                     ws_sim_errmsg(sim));
        set_end(ar, x.time_s, f.s, f.y, f.h, f.zdot);
        rc = WS_OK;
        break;
    }
    ws_sim_free(sim);
    return rc;
}

/* ---- running and results --------------------------------------------- */
static void fill_trim_results(const ws_scenario *sc, ws_scenario_results *r)
{
    r->trim_airspeed_mps = sc->spec.phase == WS_PHASE_APPROACH
                               ? sc->spec.airspeed_mps
                               : sqrt(sc->trim.state.vel_air_body_mps[0] *
                                          sc->trim.state.vel_air_body_mps[0] +
                                      sc->trim.state.vel_air_body_mps[2] *
                                          sc->trim.state.vel_air_body_mps[2]);
    r->trim_alpha_rad = sc->trim.alpha_rad;
    r->trim_theta_rad = sc->trim.theta_rad;
    r->trim_thrust_N = sc->trim.thrust_N;
    r->trim_stabilizer_rad = sc->trim.controls.stabilizer_rad;
    r->trim_elevator_rad = sc->trim.controls.elevator_rad;
    r->trim_residual = sc->trim.residual_norm;
}

static void results_reset(ws_scenario_results *r, int32_t phase)
{
    memset(r, 0, sizeof *r);
    r->struct_size = (uint32_t)sizeof *r;
    r->phase = phase;
    r->dZ100_m = r->dU100_mps = r->dY100_m = r->dV100_mps = NAN;
    r->ga_time_s = r->ga_height_m = NAN;
    r->ffactor_peak = r->ffactor_1km_peak = NAN;
    r->liftoff_distance_m = r->liftoff_airspeed_mps = NAN;
    r->liftoff_time_s = r->thrust_ratio_hold = NAN;
    r->climb_angle_rad = r->climb_rate_mps = NAN;
    r->climb_airspeed_mps = r->climb_theta_rad = NAN;
    r->roll_max_offset_m = NAN;
}


/* The 11 RMS values, in the order the frame loop accumulates them (v[0..10]
 * there), into the named fields: per field, not by walking a pointer from
 * theta_rad across the struct (undefined behaviour). */
static void set_cell_sd(ws_cell_sd *c, const double d[11])
{
    c->theta_rad = d[0];
    c->phi_rad = d[1];
    c->psi_rad = d[2];
    c->beta_rad = d[3];
    c->alpha_rad = d[4];
    c->thrust_ratio = d[5];
    c->sink_rate_mps = d[6];
    c->dWx_dx_ps = d[7];
    c->dWx_dz_ps = d[8];
    c->dWz_dx_ps = d[9];
    c->dWz_dz_ps = d[10];
}
static ws_status run_approach(ws_scenario *sc)
{
    const ws_scenario_spec *p = &sc->spec;
    ws_scenario_results *r = &sc->res;
    approach_run ar;
    ws_status rc;
    int i;

    memset(&ar, 0, sizeof ar);
    ar.primary = 1;
    ar.ga_pitch = p->go_around ? p->ga_pitch1_rad : 0.0;
    if ((rc = fly_approach(sc, 0, &ar)) != WS_OK)
        return rc;
    sc->outcome[0] = ar.outcome;
    r->n_flights = 1;
    r->outcome = ar.outcome;
    r->left_cone = ar.left_cone;
    r->ga_time_s = ar.ga_time;
    r->ga_height_m = ar.ga_height;
    r->window_reached = ar.window_reached;
    if (ar.window_reached) {
        r->dZ100_m = ar.dZ;
        r->dU100_mps = ar.dU;
        r->dY100_m = ar.dY;
        r->dV100_mps = ar.dV;
        r->window_met = fabs(ar.dZ) <= p->window_half_height_m &&
                        fabs(ar.dY) <= p->window_half_width_m;
    }
    r->ns_time_ratio1 = ar.ns_n ? (double)ar.ns_n1 / ar.ns_n : 0.0;
    r->ns_time_ratio2 = ar.ns_n ? (double)ar.ns_n2 / ar.ns_n : 0.0;
    r->ns_max_abs_ps2 = ar.ns_max;
    r->ffactor_peak = ar.F_peak;
    if ((rc = ws__scn_ffactor_1km(sc, &sc->traj[0], &r->ffactor_1km_peak))
        != WS_OK)
        return rc;
    r->cell.n_frames = ar.cell.n;
    {
        double d[11];
        for (i = 0; i < 11; i++)
            d[i] = ar.cell.n > 0 ? sqrt(ar.cell.s[i] / ar.cell.n) : NAN;
        set_cell_sd(&r->cell, d);
    }
    r->end_time_s = ar.end_t;
    r->end_x_m = ar.end_s;
    r->end_y_m = ar.end_y;
    r->end_height_m = ar.end_h;
    r->end_sink_rate_mps = ar.end_sink;
    r->min_height_m = ar.min_h;
    r->max_dz_m = ar.max_dz;
    r->ga15_outcome = r->ga20_outcome = WS_OUTCOME_NONE;
    if (p->go_around && ar.left_cone)
        r->ga15_outcome = ar.outcome;

    /* Ch. V-1: the 15 deg go-around re-run, then 20 deg if that ends on
     * the ground.  The flights are identical up to the cone exit. */
    if (p->classify && ar.left_cone) {
        if (!p->go_around) {
            approach_run g;
            memset(&g, 0, sizeof g);
            g.ga_pitch = p->ga_pitch1_rad;
            if ((rc = fly_approach(sc, 1, &g)) != WS_OK)
                return rc;
            r->ga15_outcome = sc->outcome[1] = g.outcome;
            r->n_flights = 2;
        }
        /* the 20 deg re-run decides only after a 15 deg failure on the
         * ground; a numerically failed one leaves the class open
         * (ws_severity_classify) */
        if (r->ga15_outcome == WS_OUTCOME_GROUND_CONTACT ||
            r->ga15_outcome == WS_OUTCOME_TOUCHDOWN) {
            approach_run g;
            memset(&g, 0, sizeof g);
            g.ga_pitch = p->ga_pitch2_rad;
            if ((rc = fly_approach(sc, 2, &g)) != WS_OK)
                return rc;
            r->ga20_outcome = sc->outcome[2] = g.outcome;
            r->n_flights = 3;
        }
    }
    r->severity = (p->classify || !ar.left_cone)
                      ? ws_severity_classify(ar.left_cone, r->ga15_outcome,
                                             r->ga20_outcome)
                      : WS_SEVERITY_NONE;
    return WS_OK;
}

ws_status ws_scenario_run(ws_scenario *sc)
{
    ws_status rc;
    int i;
    if (!sc)
        return WS_E_NULL;
    for (i = 0; i < WS__NFLIGHT; i++) {
        traj_clear(&sc->traj[i]);
        sc->outcome[i] = WS_OUTCOME_NONE;
    }
    sc->errmsg[0] = '\0';
    sc->have_results = 0;
    results_reset(&sc->res, sc->spec.phase);
    fill_trim_results(sc, &sc->res);
    if (sc->spec.phase == WS_PHASE_APPROACH)
        rc = run_approach(sc);
    else
        rc = ws__takeoff_fly(sc);
    if (rc == WS_OK)
        sc->have_results = 1;
    return rc;
}

ws_status ws_scenario_get_results(const ws_scenario *sc,
                                  ws_scenario_results *out)
{
    if (!sc || !out)
        return WS_E_NULL;
    if (out->struct_size != sizeof *out)
        return WS_E_VERSION;
    if (!sc->have_results)
        return WS_E_INVALID;
    *out = sc->res;
    return WS_OK;
}

const double *ws_scenario_trajectory(const ws_scenario *sc, int32_t flight,
                                     int32_t *n_rows)
{
    if (n_rows)
        *n_rows = 0;
    if (!sc || flight < 0 || flight >= WS__NFLIGHT || !sc->traj[flight].n)
        return NULL;
    if (n_rows)
        *n_rows = sc->traj[flight].n;
    return sc->traj[flight].rows;
}

static const char *const COLS[WS_TRAJ_NCOLS] = {
    "t_s", "x_ned_m", "y_ned_m", "z_ned_m", "x_path_m", "y_path_m",
    "height_m", "dz_m", "airspeed_mps", "groundspeed_mps", "sink_rate_mps",
    "alpha_rad", "beta_rad", "phi_rad", "theta_rad", "psi_rad", "p_radps",
    "q_radps", "r_radps", "elevator_rad", "aileron_rad", "rudder_rad",
    "stabilizer_rad", "thrust_N", "thrust_cmd", "wind_x_mps", "wind_y_mps",
    "wind_z_mps", "ffactor", "ns_ps2", "mode"};

static const char *const UNITS[WS_TRAJ_NCOLS] = {
    "s", "m", "m", "m", "m", "m", "m", "m", "m/s", "m/s", "m/s", "rad",
    "rad", "rad", "rad", "rad", "rad/s", "rad/s", "rad/s", "rad", "rad",
    "rad", "rad", "N", "N or N/s", "m/s", "m/s", "m/s", "1", "s-2", "1"};

const char *ws_traj_column_name(int32_t col)
{
    if (col < 0 || col >= WS_TRAJ_NCOLS)
        return "";
    return COLS[col];
}

static ws_status check_flight(const ws_scenario *sc, int32_t flight,
                              const char *path, ws_error *err)
{
    if (!sc || !path)
        return ws__error(err, WS_E_NULL, "scenario or path is NULL");
    if (flight < 0 || flight >= WS__NFLIGHT)
        return ws__error(err, WS_E_RANGE, "flight %d outside 0..%d",
                         (int)flight, WS__NFLIGHT - 1);
    if (!sc->traj[flight].n)
        return ws__error(err, WS_E_INVALID, "flight %d was not flown",
                         (int)flight);
    return WS_OK;
}

/* Written to a temporary file of its own beside path (ws__tmp_fopen: the
 * first free name of "<path>.tmp", "<path>.1.tmp", ...; an existing one
 * is never touched) and renamed over path only when every byte was
 * written and the file closed cleanly: a failed write (disk full, file
 * size limit) removes the partial file and leaves an existing path
 * untouched, as ws_grid_export_netcdf does. */
ws_status ws_scenario_write_csv(const ws_scenario *sc, int32_t flight,
                                const char *path, ws_error *err)
{
    FILE *fp;
    int32_t i, j;
    int bad = 0;
    char *tmp;
    ws_status rc = check_flight(sc, flight, path, err);
    const ws__traj *t;
    if (rc != WS_OK)
        return rc;
    t = &sc->traj[flight];
    /* a temporary of our own, created exclusively (ws_file.c) */
    rc = ws__tmp_fopen(path, "wx", &fp, &tmp, err);
    if (rc != WS_OK)
        return rc;
    for (j = 0; j < WS_TRAJ_NCOLS && !bad; j++) {
        size_t cl = strlen(COLS[j]);
        bad |= fwrite(COLS[j], 1, cl, fp) != cl;
        bad |= fputc(j + 1 < WS_TRAJ_NCOLS ? ',' : '\n', fp) == EOF;
    }
    for (i = 0; i < t->n && !bad; i++) {
        const double *row = t->rows + (size_t)i * WS_TRAJ_NCOLS;
        for (j = 0; j < WS_TRAJ_NCOLS && !bad; j++) {
            char buf[40];
            int len = ws__fmt_double(buf, sizeof buf - 1, 10, row[j]);
            if (len < 0) {
                bad = 1;
                break;
            }
            buf[len++] = j + 1 < WS_TRAJ_NCOLS ? ',' : '\n';
            bad |= fwrite(buf, 1, (size_t)len, fp) != (size_t)len;
        }
    }
    bad |= ferror(fp) != 0;
    bad |= fclose(fp) != 0;
    rc = ws__file_replace(tmp, path, !bad, err);
    free(tmp);
    return rc;
}

ws_status ws_scenario_write_netcdf(const ws_scenario *sc, int32_t flight,
                                   const char *path, ws_error *err)
{
    ws_status rc = check_flight(sc, flight, path, err);
    if (rc != WS_OK)
        return rc;
    return ws__netcdf_write_table(path, WS_TRAJ_NCOLS, COLS, UNITS,
                                  sc->traj[flight].rows, sc->traj[flight].n,
                                  sc->spec.phase == WS_PHASE_APPROACH
                                      ? "libwindshear approach trajectory"
                                      : "libwindshear takeoff trajectory",
                                  err);
}
