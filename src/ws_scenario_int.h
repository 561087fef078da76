/*
 * ws_scenario_int.h -- the scenario handle, shared by ws_scenario.c
 * (approach, results, output) and ws_takeoff.c (takeoff, gear model).
 * Not installed.
 */
#ifndef WS_SCENARIO_INT_H
#define WS_SCENARIO_INT_H

#include "ws_internal.h"

#define WS__NFLIGHT 3

typedef struct ws__traj {
    double *rows;             /* n x WS_TRAJ_NCOLS, row-major */
    int32_t n, cap;
} ws__traj;

/* What one frame's state means in the path frame. */
typedef struct ws__frame {
    double VE[3];             /* inertial velocity, F_E */
    double s, y, h, d;        /* along track from origin, right, height,
                                 distance to go to the origin (approach) */
    double vg, zdot, ydot;    /* along-track ground speed, sink, side rate */
    double V, Vdot;           /* airspeed and its rate */
    double wind_path[3];      /* tailwind +, from the left +, down + */
    double F, ns;             /* F-factor, N_S */
    double dwx_dx, dwx_dz, dwz_dx, dwz_dz; /* path frame, z down */
    double rcenter;           /* horizontal distance from (x0, y0) */
} ws__frame;

struct ws_scenario {
    ws_scenario_spec spec;
    ws_aircraft ac;
    const ws_wind *wind;
    ws_control_gains gains;
    ws_trim_result trim;
    int32_t trim_surface;
    /* geometry in F_E */
    double e[2], nrm[2];      /* along-track and right unit vectors */
    double psi_track;
    double origin[2];         /* touchdown point / brake-release point */
    double center[2];         /* (x0, y0) */
    double start[3];          /* approach start point */
    double zdot_trim;         /* inertial sink rate of the trim */
    double time_limit_s;
    ws__traj traj[WS__NFLIGHT];
    int32_t outcome[WS__NFLIGHT];
    ws_scenario_results res;
    int32_t have_results;
    char errmsg[WS_ERRMSG_CAP];
};

/* ws_scenario.c */
WS_HIDDEN void ws__scn_frame(const ws_scenario *sc, const ws_state *x,
                             const ws_state *xdot, const ws_air_data *air,
                             double g, ws__frame *f);
WS_HIDDEN ws_status ws__scn_push(ws__traj *t, const double *row);
WS_HIDDEN void ws__scn_fill_row(const ws_state *x, const ws_air_data *air,
                                const ws__frame *f, const ws_controls *u,
                                double dz, int mode, double *row);
WS_HIDDEN void ws__scn_fail(ws_scenario *sc, const char *fmt, ...)
    WS_PRINTF(2, 3);
/* Set a flight's initial state and initialise its autopilot from the
 * scenario's aircraft and gains; on failure the scenario's message says
 * which (the caller frees the sim). */
WS_HIDDEN ws_status ws__scn_start(ws_scenario *sc, ws_sim *sim,
                                  const ws_state *x, ws_autopilot *ap);
/* WS_E_NOMEM (with sc's message set, sc may be NULL) if its buffer
 * cannot be had. */
WS_HIDDEN ws_status ws__scn_ffactor_1km(ws_scenario *sc, const ws__traj *t,
                                        double *out_peak);

/* ws_takeoff.c */
WS_HIDDEN ws_status ws__takeoff_prepare(ws_scenario *sc, ws_error *err);
WS_HIDDEN ws_status ws__takeoff_fly(ws_scenario *sc);
/* Gear forces (spring-damper legs, friction) added to the built-in model;
 * user_data is a const ws__gear_ctx *: the gear and the nose-wheel
 * steering angle the takeoff's ground law sets each frame. */
typedef struct ws__gear_ctx {
    const ws_gear *gear;
    double nose_steer_rad;   /* + turns the nose wheel to the right */
} ws__gear_ctx;
WS_HIDDEN int ws__gear_force(void *user_data, const ws_force_in *in,
                             ws_force_out *out);
/* Normal force of the two legs at a state (N, >= 0), for liftoff tests. */
WS_HIDDEN void ws__gear_loads(const ws_gear *g, const ws_state *x,
                              const double wind_ned_mps[3], double *nose_N,
                              double *main_N);
/* The largest strut compression of the three legs at a state, m: > 0
 * while a wheel is on the runway, <= 0 once every wheel is clear of it
 * (minus the lowest wheel's height above the runway). */
WS_HIDDEN double ws__gear_compression(const ws_gear *g, const ws_state *x);

/* Liftoff detector (doc/theory-control.md section 6): geometric, from the
 * largest strut compression of each host frame.  The wheels clear when it
 * goes <= 0 (the crossing is interpolated within the frame); the
 * clearance becomes the liftoff once the lowest wheel is clear_m above
 * the runway.  A wheel back on the runway before that is a hop of the
 * roll (not a liftoff, not a ground contact) and the clearance is over,
 * unless it is a graze: shallower than touch_m and over within graze_s.
 * After the liftoff any compression > 0 is a ground contact. */
enum {
    WS__LO_ON_WHEELS = 0,     /* a wheel on the runway, no liftoff yet   */
    WS__LO_CLEAR = 1,         /* every wheel clear, by less than clear_m */
    WS__LO_AIRBORNE = 2       /* the liftoff is confirmed                */
};
enum {
    WS__LO_EV_NONE = 0,
    WS__LO_EV_CLEARED,        /* this frame: the wheels cleared          */
    WS__LO_EV_HOP,            /* a clearance ended on the runway early   */
    WS__LO_EV_LIFTOFF,        /* the lowest wheel reached clear_m        */
    WS__LO_EV_CONTACT         /* a wheel on the runway after the liftoff */
};
typedef struct ws__liftoff {
    double clear_m;           /* height of the lowest wheel that confirms */
    double touch_m, graze_s;  /* a contact shallower and shorter than
                                 these, while clear, is a graze          */
    int32_t state;            /* WS__LO_*                                */
    int32_t n_hops;           /* clearances that ended early             */
    int32_t have_prev, grazing;
    double graze_t;           /* where the present graze began           */
    double prev_t, prev_s, prev_V, prev_c;
    double t, s, V;           /* where the current clearance began       */
} ws__liftoff;
WS_HIDDEN void ws__liftoff_init(ws__liftoff *d, double clear_m,
                                double touch_m, double graze_s);
/* One frame: time, distance along the track, airspeed, the largest strut
 * compression.  Returns a WS__LO_EV_*. */
WS_HIDDEN int ws__liftoff_update(ws__liftoff *d, double t, double s,
                                 double V, double comp_m);

#endif
