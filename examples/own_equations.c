/*
 * own_equations.c -- a host that keeps its own equations of motion, its
 * own aero model and its own integrator, and takes only the wind-shear
 * terms from libwindshear (ws_shear_terms_at; doc/api.md section 4).
 *
 * The host is a longitudinal simulator (x-z plane, wings level, heading
 * north) whose state is the AIR-RELATIVE body velocity (u, w), the pitch
 * rate q, the pitch angle theta and the position.  Written for a constant
 * wind, its force equations have no wind in them at all: a constant earth
 * wind only carries the aircraft along.  In a microburst that is wrong
 * (Chang 1985, Ch. II): the wind the aircraft flies through changes, and
 * the equations need its total derivative (Eq. 2.14) and the aero rates
 * relative to the rotating air mass (Eq. 2.17).  Every line marked [WS]
 * is new or changed for that.
 *
 * This is for hosts whose state is the air-relative velocity.  A host that
 * integrates the INERTIAL velocity and forms the air velocity as V - W_B
 * already feels the shear through its aero; it must not add the Wdot and
 * q W terms below (that would count them twice), only the relative rates
 * (q - qw) and, if its aero has alpha-dot terms, an alpha-dot that
 * includes W_B-dot.
 *
 * It flies three flights through the same Oseguera-Bowles microburst:
 *   old  the constant-wind equations with the wind looked up at the
 *        aircraft (at every RK4 stage): the shear moves the track, but the
 *        airspeed and attitude never feel it
 *   new  the same equations with the [WS] terms
 *   ref  the library's own ws_step, with the host's aero as a force model
 * and fails (exit 1) unless new and ref agree to 1e-6 m and 1e-9 m/s.
 *   make examples && ./build/examples/own_equations
 *
 * Conventions: body x forward, z down; NED earth axes (the flight heads
 * north, x = north, h = -Z_E up); theta and q positive nose up; the
 * elevator de positive trailing edge down (nose down: Cmde < 0).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "windshear.h"   /* [WS] */

#define G0 9.80665       /* the library's default gravity, m/s^2 */
#define RHO 1.225        /* the host's air: sea-level density, kg/m^3 */
#define DT 0.02          /* 50 Hz frames */
#define NFRAMES 5500     /* 110 s */
#define CELL_NORTH_M 4500.0

/* ---- the host's aircraft and aero model (unchanged) ------------------ */
typedef struct plane {
    double m, Iyy, S, c;
    double CL0, CLa, CD0, kD, Cm0, Cma, Cmq, Cmde;
} plane;

static const plane P = {60000.0, 5.0e6, 150.0, 4.6,
                        0.35, 5.5, 0.025, 0.045, 0.05, -1.2, -20.0, -1.4};

/* Body-axis force (X forward, Z down) and pitching moment from the air
 * velocity (u, w) and the pitch rate the aero sees; thrust along x. */
static void plane_aero(double u, double w, double q_aero, double de,
                       double thrust, double *X, double *Z, double *M)
{
    double V = sqrt(u * u + w * w), al = atan2(w, u);
    double qS = 0.5 * RHO * V * V * P.S;
    double CL = P.CL0 + P.CLa * al, CD = P.CD0 + P.kD * CL * CL;
    double Cm = P.Cm0 + P.Cma * al + P.Cmde * de +
                P.Cmq * q_aero * P.c / (2.0 * V);
    /* lift is normal to the air velocity, drag along it: in body axes */
    *X = thrust + qS * (CL * w - CD * u) / V;
    *Z = -qS * (CL * u + CD * w) / V;
    *M = qS * P.c * Cm;
}

/* x = {u, w (m/s, air-relative, body axes), q (rad/s), theta (rad),
 * north, up (m)}, with de (rad) and thrust (N) held */
enum { U, W, Q, TH, XN, HU, NS };
typedef struct host {
    double de, thrust;
    const ws_wind *wind;   /* the host's wind lookup, served by the library */
    const ws_sim_config *cfg;  /* [WS] the terms' options (as the ref's) */
    int shear;   /* 0: the old equations, 1: with the [WS] terms.  A real
                    host keeps the [WS] branch only; the flag is here to fly
                    both in one program. */
} host;

static int deriv(const host *h, double t, const double x[NS], double d[NS])
{
    double pos[3] = {x[XN], 0.0, -x[HU]};
    double st = sin(x[TH]), ct = cos(x[TH]);
    double WX = 0.0, WZ = 0.0, WXdot = 0.0, WZdot = 0.0, qw = 0.0; /* [WS] */
    double Wn, Wd, X, Z, M;
    if (h->shear) {                                                 /* [WS] */
        /* [WS] in body axes: W_B (m/s), its total derivative along the
         * flight W_B-dot (m/s^2, Eq. 2.5) and the air mass's pitch rate
         * qw (rad/s, Eq. 2.17), at this state */
        const double V[3] = {x[U], 0.0, x[W]};                      /* [WS] */
        const double eul[3] = {0.0, x[TH], 0.0};                    /* [WS] */
        const double om[3] = {0.0, x[Q], 0.0};                      /* [WS] */
        ws_shear_terms s;                                           /* [WS] */
        if (ws_shear_terms_at(h->wind, h->cfg, t, pos, V, eul, om,  /* [WS] */
                              &s) != WS_OK)                         /* [WS] */
            return -1;                                              /* [WS] */
        WX = s.wind_body_mps[0];                                    /* [WS] */
        WZ = s.wind_body_mps[2];                                    /* [WS] */
        WXdot = s.wind_dot_body_mps2[0];                            /* [WS] */
        WZdot = s.wind_dot_body_mps2[2];                            /* [WS] */
        qw = s.omega_wind_body_radps[1];                            /* [WS] */
        Wn = s.wind.wind_ned_mps[0];                                /* [WS] */
        Wd = s.wind.wind_ned_mps[2];                                /* [WS] */
    } else {                                                        /* [WS] */
        /* the old loop: the wind where the aircraft is (NED, m/s) */
        ws_wind_sample ws;
        if (ws_wind_sample_at(h->wind, t, pos, &ws) != WS_OK)
            return -1;
        Wn = ws.wind_ned_mps[0];
        Wd = ws.wind_ned_mps[2];
    }
    plane_aero(x[U], x[W], x[Q] - qw, h->de, h->thrust, &X, &Z, &M); /* [WS] */
    /* Eq. 2.14: Vdot = F/m + g - omega x (V + W_B) - W_B-dot; the old
     * loop's form is the same with W_B = W_B-dot = 0.  (W_B-dot holds
     * -omega x W_B, the turning of the body axes through the wind, which
     * the q W terms cancel: what is left is the earth-axis change of the
     * wind along the flight, L_BE dW_E/dt, doc/theory.md.) */
    d[U] = X / P.m - G0 * st - x[Q] * (x[W] + WZ) - WXdot;         /* [WS] */
    d[W] = Z / P.m + G0 * ct + x[Q] * (x[U] + WX) - WZdot;         /* [WS] */
    d[Q] = M / P.Iyy;
    d[TH] = x[Q];
    /* position: the air velocity in NED plus the wind, in both loops */
    d[XN] = x[U] * ct + x[W] * st + Wn;
    d[HU] = -(-x[U] * st + x[W] * ct + Wd);
    return 0;
}

/* the host's RK4 */
static int rk4(const host *h, double t, double x[NS])
{
    double k[4][NS], y[NS];
    static const double c[4] = {0.0, 0.5, 0.5, 1.0};
    int s, i;
    for (s = 0; s < 4; s++) {
        for (i = 0; i < NS; i++)
            y[i] = x[i] + (s ? c[s] * DT * k[s - 1][i] : 0.0);
        if (deriv(h, t + c[s] * DT, y, k[s]) != 0)
            return -1;
    }
    for (i = 0; i < NS; i++)
        x[i] += DT / 6.0 * (k[0][i] + 2.0 * k[1][i] + 2.0 * k[2][i] + k[3][i]);
    return 0;
}

/* ---- the reference: ws_step with the host's aero as a force model ---- */
static int plane_force(void *ud, const ws_force_in *in, ws_force_out *out)
{
    const host *h = (const host *)ud;
    const double *V = in->state->vel_air_body_mps;
    double X, Z, M;
    plane_aero(V[0], V[2], in->air->omega_rel_body_radps[1], h->de,
               in->state->thrust_N, &X, &Z, &M);
    memset(out, 0, sizeof *out);
    out->force_body_N[0] = X;
    out->force_body_N[2] = Z;
    out->moment_body_Nm[1] = M;
    return 0;
}

/* a level start at 70 m/s and 300 m, trimmed for still air: alpha and
 * elevator from lift = weight and Cm = 0, thrust = drag (a few
 * fixed-point passes) */
static void start_state(host *h, double x[NS])
{
    double V = 70.0, al = 0.05, qS = 0.5 * RHO * V * V * P.S;
    int k;
    h->thrust = 0.0;
    for (k = 0; k < 20; k++) {   /* wind axes: L + T sin a = mg, T cos a = D */
        double CL = (P.m * G0 - h->thrust * sin(al)) / qS;
        al = (CL - P.CL0) / P.CLa;
        h->thrust = qS * (P.CD0 + P.kD * CL * CL) / cos(al);
    }
    h->de = -(P.Cm0 + P.Cma * al) / P.Cmde;
    x[U] = V * cos(al);
    x[W] = V * sin(al);
    x[Q] = 0.0;
    x[TH] = al;
    x[XN] = 0.0;
    x[HU] = 300.0;
}

/* the larger of a and b, NaN if either is */
static double worse(double a, double b)
{
    return (a > b || a != a) ? a : b;
}

/* one frame of the three flights; a failure names the flight */
static int frame(host *h_old, host *h_new, ws_sim *sim, const ws_controls *u,
                 double t, double x_old[NS], double x_new[NS])
{
    if (rk4(h_old, t, x_old) != 0) {
        fprintf(stderr, "own_equations: old loop failed at t = %.2f s\n", t);
        return -1;
    }
    if (rk4(h_new, t, x_new) != 0) {
        fprintf(stderr, "own_equations: new loop failed at t = %.2f s\n", t);
        return -1;
    }
    if (ws_step(sim, DT, u) != WS_OK) {
        fprintf(stderr, "own_equations: ws_step at t = %.2f s: %s\n", t,
                ws_sim_errmsg(sim));
        return -1;
    }
    return 0;
}

int main(void)
{
    static const char *const name[3] = {
        "old equations, wind looked up", "old equations + [WS] terms",
        "ws_step, same aero"};
    ws_microburst_cell cell;
    ws_wind *wind = NULL;
    ws_aircraft ac;
    ws_sim_config cfg;
    ws_sim *sim = NULL;
    ws_state s;
    ws_controls u;
    ws_error err;
    host h_old, h_new;
    double x_old[NS], x_new[NS], t = 0.0, dpos = 0.0, dvel = 0.0;
    double lo[3] = {1e9, 1e9, 1e9}, t_lo[3] = {0, 0, 0}, v_lo[3] = {0, 0, 0};
    double h[3], v[3];
    int n, i, ok;

    /* the field: a 10 m/s Oseguera-Bowles outflow 4.5 km ahead (at the
     * start a 1.3 m/s headwind changing by 0.02 m/s^2 along the flight:
     * the still-air trim below is close, not exact) */
    ws_microburst_cell_init(&cell, WS_MB_OSEGUERA_BOWLES);
    cell.center_ned_m[0] = CELL_NORTH_M;
    cell.peak_outflow_mps = 10.0;
    if (ws_wind_create_microburst(&cell, 1, NULL, &wind, &err) != WS_OK) {
        fprintf(stderr, "own_equations: %s\n", err.message);
        return 1;
    }
    /* the options: Case A, the host's air and gravity; the terms and the
     * reference sim read the same cfg */
    ws_sim_config_init(&cfg);
    cfg.density_mode = WS_DENSITY_CONSTANT;
    cfg.density_kgpm3 = RHO;
    cfg.gravity_mps2 = G0;
    cfg.max_substep_s = DT;   /* one RK4 step per frame, as the host */
    memset(&h_new, 0, sizeof h_new);
    h_new.wind = wind;
    h_new.cfg = &cfg;
    h_new.shear = 1;
    start_state(&h_new, x_new);
    h_old = h_new;
    h_old.shear = 0;
    memcpy(x_old, x_new, sizeof x_old);

    /* the reference sim: the host's mass, Iyy and aero, thrust held */
    ws_aircraft_generic(&ac);
    ac.mass_kg = P.m;
    ac.Iyy_kgm2 = P.Iyy;
    ac.Izx_kgm2 = 0.0;
    ac.thrust_max_N = 2.0 * h_new.thrust;
    ac.engine_mode = WS_ENGINE_LEVEL;   /* thrust_cmd is in N */
    memset(&s, 0, sizeof s);
    s.vel_air_body_mps[0] = x_new[U];
    s.vel_air_body_mps[2] = x_new[W];
    s.euler_rad[1] = x_new[TH];
    s.pos_ned_m[2] = -x_new[HU];
    s.thrust_N = h_new.thrust;
    memset(&u, 0, sizeof u);
    u.thrust_cmd = h_new.thrust;
    if (ws_sim_create(&cfg, &ac, wind, &sim, &err) != WS_OK) {
        fprintf(stderr, "own_equations: %s\n", err.message);
        return 1;
    }
    if (ws_sim_set_force_model(sim, plane_force, &h_new) != WS_OK ||
        ws_sim_set_state(sim, &s) != WS_OK) {
        fprintf(stderr, "own_equations: %s\n", ws_sim_errmsg(sim));
        return 1;
    }

    for (n = 0; n < NFRAMES; n++) {
        if (frame(&h_old, &h_new, sim, &u, t, x_old, x_new) != 0)
            return 1;
        t += DT;
        ws_sim_get_state(sim, &s);
        h[0] = x_old[HU];
        h[1] = x_new[HU];
        h[2] = -s.pos_ned_m[2];
        v[0] = hypot(x_old[U], x_old[W]);
        v[1] = hypot(x_new[U], x_new[W]);
        v[2] = hypot(s.vel_air_body_mps[0], s.vel_air_body_mps[2]);
        for (i = 0; i < 3; i++)
            if (h[i] < lo[i]) {
                lo[i] = h[i];
                t_lo[i] = t;
                v_lo[i] = v[i];
            }
        /* NaN-propagating maxima (fmax would drop a NaN) */
        dpos = worse(dpos, fabs(s.pos_ned_m[0] - x_new[XN]));
        dpos = worse(dpos, fabs(h[2] - x_new[HU]));
        dvel = worse(dvel, fabs(s.vel_air_body_mps[0] - x_new[U]));
        dvel = worse(dvel, fabs(s.vel_air_body_mps[2] - x_new[W]));
    }
    printf("%.0f s at 70 m/s from 300 m through a 10 m/s microburst "
           "(Oseguera-Bowles,\n%.1f km ahead); lowest point of each "
           "flight:\n", NFRAMES * DT, CELL_NORTH_M / 1000.0);
    for (i = 0; i < 3; i++)
        printf("  %-30s %3.0f m at t = %4.1f s, airspeed %4.1f m/s\n",
               name[i], lo[i], t_lo[i], v_lo[i]);
    ok = dpos < 1e-6 && dvel < 1e-9;   /* false for NaN too */
    printf("host with [WS] terms vs ws_step: largest difference %.1e m, "
           "%.1e m/s: %s\n", dpos, dvel, ok ? "agree" : "DISAGREE");
    ws_sim_free(sim);
    ws_wind_free(wind);
    return ok ? 0 : 1;
}
