/*
 * legacy_host.c -- a constant-wind simulator loop of the old kind, and the
 * same loop converted to libwindshear.
 *
 * The host keeps its own aircraft model (here: a crude lift/drag/pitch
 * model in `host_aero`), its own frame loop and its own outputs.  Every
 * line that is new or changed for libwindshear is marked  [WS]  below (in
 * new_loop, that is every line without a counterpart in old_loop):
 *   - the wind is a field queried at the aircraft (not one constant vector)
 *   - the equations of motion and the integrator are the library's (Eq. 2.14
 *     with the total wind derivative, Eq. 2.17 relative rates)
 *   - the host's aero model becomes a force callback that receives air data
 *   - the state is in SI and F_E is north-east-DOWN: height is -Z
 * It prints three flights: the old loop in its constant headwind, the old
 * loop in the same shear as the new one (the shear only moves its track:
 * its equations have no wind derivative), and the new loop.  Run:
 *   make examples && ./build/examples/legacy_host
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "windshear.h"   /* [WS] */

#define DEG (3.14159265358979323846 / 180.0)

/* ---- the host's own aircraft model (unchanged by the conversion) ----- */
typedef struct host_aircraft {
    double mass, S, cbar, Iyy;
    double CL0, CLa, CD0, k, Cm0, Cma, Cmq, Cmde;
    double thrust;
} host_aircraft;

static const host_aircraft HOST_AC = {
    64000.0, 145.0, 4.57, 6.1e6,
    0.71, 6.09, 0.155, 0.05, 0.0754, -0.6, -17.0, -1.2,
    62000.0};

/* Lift, drag, pitching moment from airspeed, alpha, relative pitch rate. */
static void host_aero(const host_aircraft *a, double rho, double V,
                      double alpha, double q_rel, double de, double *X,
                      double *Z, double *M)
{
    double qS = 0.5 * rho * V * V * a->S;
    double CL = a->CL0 + a->CLa * alpha;
    double CD = a->CD0 + a->k * CL * CL;
    double Cm = a->Cm0 + a->Cma * alpha + a->Cmq * q_rel * a->cbar / (2 * V)
                + a->Cmde * de;
    *X = -qS * CD * cos(alpha) + qS * CL * sin(alpha) + a->thrust;
    *Z = -qS * CD * sin(alpha) - qS * CL * cos(alpha);
    *M = qS * a->cbar * Cm;
}

/* [WS] the host's aero wrapped as a libwindshear force model: the library
 * hands it airspeed, alpha and the pitch rate RELATIVE to the air mass. */
static int host_force(void *ud, const ws_force_in *in, ws_force_out *out)
{
    const host_aircraft *a = (const host_aircraft *)ud;
    double X, Z, M;
    host_aero(a, in->air->rho_kgpm3, in->air->airspeed_mps, in->air->alpha_rad,
              in->air->omega_rel_body_radps[1], in->controls->elevator_rad,
              &X, &Z, &M);
    memset(out, 0, sizeof *out);
    out->force_body_N[0] = X;
    out->force_body_N[2] = Z;
    out->moment_body_Nm[1] = M;
    return 0;
}

/* [WS] A wind that varies along the track: a 20 m/s headwind-to-tailwind
 * reversal over 3 km at 600 m height (host-side model, for the demo), as
 * a libwindshear wind callback: the wind and its gradient at X (F_E). */
static int host_wind(void *ud, double t, const double X[3], ws_wind_sample *o)
{
    double L = 3000.0, x = X[0] - 2000.0;
    (void)ud;
    (void)t;
    memset(o, 0, sizeof *o);
    o->wind_ned_mps[0] = 10.0 * tanh(x / (0.5 * L)); /* toward N (from S) */
    o->grad_ned_ps[0] = 10.0 / (0.5 * L) / pow(cosh(x / (0.5 * L)), 2);
    return 0;
}

/* ---- BEFORE: the old constant-wind loop (longitudinal, Euler method) -- */
/* shear = 0: its one constant wind.  shear = 1: for the comparison only,
 * the along-track wind of host_wind at the aircraft, which a loop of this
 * kind can only add to its track (it has no term for the wind's change). */
static void old_loop(int shear, double *final_x, double *final_h)
{
    const host_aircraft *a = &HOST_AC;
    double u = 72.0, w = 72.0 * tan(4.0 * DEG), q = 0.0, theta = 4.0 * DEG;
    double x = 0.0, h = 600.0, dt = 0.02, t, Wx = -10.0; /* one constant wind */
    for (t = 0.0; t < 60.0; t += dt) {
        double V = sqrt(u * u + w * w), alpha = atan2(w, u), X, Z, M;
        host_aero(a, 1.10, V, alpha, q, -1.0 * DEG, &X, &Z, &M);
        /* constant-wind equations: no wind derivative anywhere */
        double ud = X / a->mass - 9.80665 * sin(theta) - q * w;
        double wd = Z / a->mass + 9.80665 * cos(theta) + q * u;
        double qd = M / a->Iyy;
        if (shear)
            Wx = 10.0 * tanh((x - 2000.0) / 1500.0);   /* as host_wind */
        u += ud * dt; w += wd * dt; q += qd * dt; theta += q * dt;
        x += (u * cos(theta) + w * sin(theta) + Wx) * dt;
        h += (u * sin(theta) - w * cos(theta)) * dt;
    }
    *final_x = x;
    *final_h = h;
}

/* ---- AFTER: the same loop on libwindshear --------------------------- */
static int new_loop(double *final_x, double *final_h)
{
    ws_sim_config cfg;                              /* [WS] */
    ws_aircraft ac;                                 /* [WS] */
    ws_wind *wind = NULL;                           /* [WS] */
    ws_sim *sim = NULL;                             /* [WS] */
    ws_state x;                                     /* [WS] */
    ws_controls u;                                  /* [WS] */
    ws_error err;                                   /* [WS] */
    double t;
    int rc;                                         /* [WS] */

    ws_sim_config_init(&cfg);                       /* [WS] RK4, Case A */
    cfg.density_mode = WS_DENSITY_CONSTANT;         /* [WS] as the old host */
    cfg.density_kgpm3 = 1.10;                       /* [WS] */
    ws_aircraft_generic(&ac);                       /* [WS] mass, inertia */
    ac.mass_kg = HOST_AC.mass;                      /* [WS] */
    ac.Iyy_kgm2 = HOST_AC.Iyy;                      /* [WS] */
    rc = ws_wind_create_callback(host_wind, NULL, &wind, &err);   /* [WS] */
    if (rc == WS_OK)
        rc = ws_sim_create(&cfg, &ac, wind, &sim, &err);          /* [WS] */
    if (rc != WS_OK) {                              /* [WS] */
        fprintf(stderr, "libwindshear: %s\n", err.message);     /* [WS] */
        ws_wind_free(wind);                         /* [WS] */
        return 1;                                   /* [WS] */
    }                                               /* [WS] */
    ws_sim_set_force_model(sim, host_force, (void *)&HOST_AC);  /* [WS] */

    memset(&x, 0, sizeof x);                        /* [WS] SI state */
    x.vel_air_body_mps[0] = 72.0;                   /* [WS] */
    x.vel_air_body_mps[2] = 72.0 * tan(4.0 * DEG);  /* [WS] */
    x.euler_rad[1] = 4.0 * DEG;                     /* [WS] */
    x.pos_ned_m[2] = -600.0;                        /* [WS] NED: up is -Z */
    x.thrust_N = HOST_AC.thrust;                    /* [WS] */
    memset(&u, 0, sizeof u);                        /* [WS] */
    u.elevator_rad = -1.0 * DEG;                    /* [WS] */
    u.thrust_cmd = HOST_AC.thrust;                  /* [WS] */
    ws_sim_set_state(sim, &x);                      /* [WS] */
    /* [WS] 3000 frames, as the old loop; the 1e-9 guards the float sum of
     * 0.02 s against ending just below 60 (here it ends just above) */
    for (t = 0.0; t < 60.0 - 1e-9; t += 0.02) {
        rc = ws_step(sim, 0.02, &u);               /* [WS] replaces the EOM */
        if (rc != WS_OK) {                          /* [WS] */
            fprintf(stderr, "step at t=%.2f: %s\n", t,          /* [WS] */
                    ws_sim_errmsg(sim));
            break;                                  /* [WS] */
        }                                           /* [WS] */
    }
    ws_sim_get_state(sim, &x);                      /* [WS] */
    *final_x = x.pos_ned_m[0];                      /* [WS] */
    *final_h = -x.pos_ned_m[2];                     /* [WS] height is -Z */
    ws_sim_free(sim);                               /* [WS] */
    ws_wind_free(wind);                             /* [WS] */
    return rc < 0;                                  /* [WS] */
}

int main(void)
{
    double xo, ho, xs, hs, xn, hn;
    old_loop(0, &xo, &ho);
    old_loop(1, &xs, &hs);
    if (new_loop(&xn, &hn) != 0)
        return 1;
    printf("old constant-wind loop (10 m/s headwind): x = %7.0f m, h = %5.0f m\n",
           xo, ho);
    printf("old loop, the shear only in its track:     x = %7.0f m, h = %5.0f m\n",
           xs, hs);
    printf("libwindshear, headwind -> tailwind shear:  x = %7.0f m, h = %5.0f m\n",
           xn, hn);
    printf("(the same shear costs height only in the library's equations: the\n"
           " old loop has no term for the wind's change, so it cannot show it)\n");
    return 0;
}
