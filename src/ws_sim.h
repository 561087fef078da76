/*
 * ws_sim.h -- the simulation handle and the equations of motion, shared by
 * ws_eom.c (the right-hand side), ws_sim.c (handle, RK4, stepping API) and
 * the optional ws_cvode.c backend.  Not installed.
 */
#ifndef WS_SIM_H
#define WS_SIM_H

#include "ws_internal.h"

#include <string.h>

/* Everything one right-hand-side evaluation needs besides (t, x, u). */
typedef struct ws__eom {
    const ws_sim_config *cfg;
    const ws_aircraft *ac;
    const ws_wind *wind;          /* NULL = still air */
    ws_force_fn force;
    void *force_ud;
    const ws__isa_table *isa;     /* the sim's density table (ws_atmos.c) */
    double thrust_dir[2];         /* cos, sin of the thrust incidence */
    double inv_mass;              /* 1 / m, 1/kg                      */
    double inv_inertia[4];        /* Izz/D, Izx/D, Ixx/D, 1/Iyy with
                                     D = Ixx Izz - Izx^2 (Eq. 2.10)   */
    /* Case B (WS_DERIV_BACKWARD): derivatives held over one host step. */
    double held_wbdot[3];         /* W_B-dot, body axes, m/s^2 */
    double held_alpha_dot, held_beta_dot;
} ws__eom;

/* d(state)/dt at (t, x, u) (Eq. 2.8-2.10, 2.13-2.14, 4.10-4.11).
 * xdot->time_s = 1.  air may be NULL.  err receives the reason. */
WS_HIDDEN ws_status ws__eom_eval(const ws__eom *e, double t,
                                 const ws_state *x, const ws_controls *u,
                                 ws_state *xdot, ws_air_data *air,
                                 ws_error *err);
/* The same with the sines and cosines of x->euler_rad given (RK4 stages
 * advance them cheaply: ws__trig_advance). */
WS_HIDDEN ws_status ws__eom_eval_trig(const ws__eom *e, double t,
                                      const ws_state *x, const ws__trig *tr,
                                      const ws_controls *u, ws_state *xdot,
                                      ws_air_data *air, ws_error *err);

/* The wind at the cg after the configuration options (lateral gradients
 * zeroed, gradient scale): what the equations see.  wind NULL = zeros.
 * On error *out may be partly written (callers pass locals). */
WS_HIDDEN ws_status ws__wind_effective(const ws_wind *wind,
                                       const ws_sim_config *cfg, double t,
                                       const double pos_ned_m[3],
                                       ws_wind_sample *out, ws_error *err);

/* ws_force_builtin with the thrust direction precomputed: user data is
 * a double[2] {cos, sin} of the incidence (the sim's thrust_dir).  The
 * hot path of a sim on the built-in model; results are identical. */
WS_HIDDEN int ws__force_builtin_pre(void *thrust_dir, const ws_force_in *in,
                                    ws_force_out *out);

/* The wind-shear kinematics shared by the equations of motion and
 * ws_shear_terms_at (Eq. 2.3, 2.5, 2.6, 2.9, 2.16, 2.17).  rotation is
 * ws_sim_config.wind_rotation: WS_ROTATION_SPANWISE selects the body-axis
 * gust rates for omega_wind_*, anything else the half curl. */
typedef struct ws__shear {
    double wind_body[3];         /* W_B = L_BE W_E                        */
    double vel_inertial_ned[3];  /* Xdot_E = L_BE^T V + W_E               */
    double wind_dot_ned[3];      /* Wdot_E = dW/dt + G Xdot_E             */
    double l_wind_dot[3];        /* L_BE Wdot_E                           */
    double wind_dot_body[3];     /* W_B-dot = L_BE Wdot_E - omega x W_B   */
    double omega_wind_ned[3];    /* (1/2) curl W; SPANWISE: L_BE^T body   */
    double omega_wind_body[3];   /* L_BE (1/2) curl W; SPANWISE: the body-
                                    axis gust rates (dw/dy, -dw/dx, dv/dx) */
} ws__shear;

WS_HIDDEN void ws__shear_kinematics(const double L[9],
                                    const ws_wind_sample *w,
                                    const double V[3], const double om[3],
                                    int rotation, ws__shear *out);

/* Pack/unpack the WS_NSTATE integrated scalars (time excluded), for
 * CVODE's vectors and the state checks (RK4 works on ws_state itself). */
static inline void ws__state_pack(const ws_state *x, double y[WS_NSTATE])
{
    memcpy(y + 0, x->vel_air_body_mps, 3 * sizeof(double));
    memcpy(y + 3, x->omega_body_radps, 3 * sizeof(double));
    memcpy(y + 6, x->euler_rad, 3 * sizeof(double));
    memcpy(y + 9, x->pos_ned_m, 3 * sizeof(double));
    y[12] = x->thrust_N;
    y[13] = x->thrust_rate_Nps;
}

static inline void ws__state_unpack(const double y[WS_NSTATE], double t,
                                    ws_state *x)
{
    x->time_s = t;
    memcpy(x->vel_air_body_mps, y + 0, 3 * sizeof(double));
    memcpy(x->omega_body_radps, y + 3, 3 * sizeof(double));
    memcpy(x->euler_rad, y + 6, 3 * sizeof(double));
    memcpy(x->pos_ned_m, y + 9, 3 * sizeof(double));
    x->thrust_N = y[12];
    x->thrust_rate_Nps = y[13];
}

typedef struct ws__cvode ws__cvode;   /* ws_cvode.c, opaque */

struct ws_sim {
    ws_sim_config cfg;
    ws_aircraft ac;
    ws__eom eom;                  /* points into cfg, ac, isa */
    ws__isa_table isa;
    ws_state x;
    int have_state;
    /* Case B history: values at the start of the previous step. */
    int hist_valid;
    double hist_t, hist_wb[3], hist_alpha, hist_beta;
    ws__cvode *cv;                /* NULL unless integrator == CVODE */
    ws_error last;                /* message for ws_sim_errmsg */
};

/* CVODE backend (ws_cvode.c; stubs when built without it). */
WS_HIDDEN ws_status ws__cvode_new(ws_sim *sim, ws__cvode **out,
                                  ws_error *err);
WS_HIDDEN void ws__cvode_free(ws__cvode *cv);
/* Integrate sim->x over dt with u held; writes the result into *x_out and
 * leaves sim->x untouched (the caller commits). */
WS_HIDDEN ws_status ws__cvode_advance(ws_sim *sim, double dt,
                                      const ws_controls *u, ws_state *x_out,
                                      ws_error *err);
/* The state was set from outside: CVODE must restart from it. */
WS_HIDDEN void ws__cvode_reset(ws__cvode *cv);

#endif
