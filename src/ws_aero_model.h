/*
 * ws_aero_model.h -- the built-in stability-derivative force model (the
 * appendix's form, Eq. 2.11) and thrust (Eq. 4.10-4.11 give its level),
 * as an inline function: ws_aero.c wraps it as the public ws_force_builtin,
 * and the equations of motion (ws_eom.c) call it directly, so that on the
 * hot path the compiler keeps the air data and the forces in registers
 * instead of passing them through memory and a function pointer
 * (doc/performance.md).  The model and its axes are documented above
 * ws_aero_coeffs in windshear.h; the axis conversions are derived in
 * doc/theory.md.  Not installed.
 */
#ifndef WS_AERO_MODEL_H
#define WS_AERO_MODEL_H

#include "ws_internal.h"

/* The model at the given air data: V airspeed (m/s), al, be alpha and
 * beta (rad), qbar (Pa), om_rel the body rates relative to the air mass
 * (rad/s, Eq. 2.17), Vb the air-relative body velocity (m/s), T the
 * thrust (N); ce, se the cos and sin of the thrust incidence (a sim
 * precomputes them).  Scalar arguments, so that the equations of motion
 * can call it without building a ws_air_data first. */
static inline void ws__aero_eval(const ws_aircraft *ac, const ws_controls *u,
                                 double V, double al, double be, double qbar,
                                 const double om_rel[3], const double Vb[3],
                                 double T, double ce, double se,
                                 ws_force_out *out)
{
    const ws_aero_coeffs *k = &ac->aero;
    double qS = qbar * ac->wing_area_m2;
    double ih = 0.5 / V, cs = ac->chord_m * ih, bs = ac->span_m * ih;
    double pr = om_rel[0], qr = om_rel[1], rr = om_rel[2];
    double inuw = 1.0 / sqrt(Vb[0] * Vb[0] + Vb[2] * Vb[2]);
    /* cos(alpha), sin(alpha) from (u, w) directly: alpha = atan2(w, u) */
    double ca = Vb[0] * inuw, sa = Vb[2] * inuw, ex, CL, CD, CY, Cl, Cm, Cn;
    double L, D, Y, dL_dad;

    /* every field of out is written below (no memset: hot path) */
    ex = al - k->alpha_star_rad;
    if (ex < 0.0)
        ex = 0.0;
    /* Rate terms use the rates relative to the air mass (Eq. 2.17);
     * alpha-dot and beta-dot terms are returned as sensitivities (they
     * are zero in `a` here) so the library can solve for the rates. */
    CL = k->CL0 + k->CLa * al + k->CLa2 * ex * ex + cs * k->CLq * qr
         + k->CLde * u->elevator_rad + k->CLit * u->stabilizer_rad;
    CD = k->CD0 + k->CDa * al + k->CDa2 * al * al
         + k->CDde * fabs(u->elevator_rad);
    if (k->moment_axes == WS_AXES_STABILITY) {
        /* stability-axis derivatives multiply stability-axis rates:
         * rotate (p, r) by alpha about y like the moments below */
        double pb = pr, rb = rr;
        pr = pb * ca + rb * sa;
        rr = rb * ca - pb * sa;
    }
    CY = k->CYb * be + bs * (k->CYp * pr + k->CYr * rr) + k->CYda * u->aileron_rad
         + k->CYdr * u->rudder_rad;
    Cl = k->Clb * be + bs * (k->Clp * pr + k->Clr * rr) + k->Clda * u->aileron_rad
         + k->Cldr * u->rudder_rad;
    Cm = k->Cm0 + k->Cma * al + cs * k->Cmq * qr + k->Cmde * u->elevator_rad
         + k->Cmit * u->stabilizer_rad;
    Cn = k->Cnb * be + bs * (k->Cnp * pr + k->Cnr * rr) + k->Cnda * u->aileron_rad
         + k->Cndr * u->rudder_rad;

    L = qS * CL;
    D = qS * CD;
    Y = qS * CY;
    /* Stability axes -> body axes: rotate by alpha about y.  D acts along
     * -x_S, L along -z_S, C along +y (the same in both). */
    out->force_body_N[0] = -D * ca + L * sa;
    out->force_body_N[1] = Y;
    out->force_body_N[2] = -D * sa - L * ca;
    out->moment_body_Nm[1] = qS * ac->chord_m * Cm;
    if (k->moment_axes == WS_AXES_STABILITY) {
        out->moment_body_Nm[0] = qS * ac->span_m * (Cl * ca - Cn * sa);
        out->moment_body_Nm[2] = qS * ac->span_m * (Cl * sa + Cn * ca);
    } else {
        out->moment_body_Nm[0] = qS * ac->span_m * Cl;
        out->moment_body_Nm[2] = qS * ac->span_m * Cn;
    }

    /* d/d(alpha-dot): lift and pitching moment */
    dL_dad = qS * cs * k->CLadot;
    out->dforce_dalphadot[0] = dL_dad * sa;
    out->dforce_dalphadot[1] = 0.0;
    out->dforce_dalphadot[2] = -dL_dad * ca;
    out->dmoment_dalphadot[0] = 0.0;
    out->dmoment_dalphadot[1] = qS * ac->chord_m * cs * k->Cmadot;
    out->dmoment_dalphadot[2] = 0.0;
    /* d/d(beta-dot): side force, rolling and yawing moments */
    out->dforce_dbetadot[0] = 0.0;
    out->dforce_dbetadot[1] = qS * bs * k->CYbdot;
    out->dforce_dbetadot[2] = 0.0;
    out->dmoment_dbetadot[1] = 0.0;
    {
        double dl = qS * ac->span_m * bs * k->Clbdot;
        double dn = qS * ac->span_m * bs * k->Cnbdot;
        if (k->moment_axes == WS_AXES_STABILITY) {
            out->dmoment_dbetadot[0] = dl * ca - dn * sa;
            out->dmoment_dbetadot[2] = dl * sa + dn * ca;
        } else {
            out->dmoment_dbetadot[0] = dl;
            out->dmoment_dbetadot[2] = dn;
        }
    }

    /* Reverse or side flow.  The derivatives describe attached flow about
     * a forward airspeed; at brake release in a tailwind or a strong
     * crosswind the air comes from behind or abeam (alpha near 180 deg,
     * where CLa2 alone gives C_L ~ -58).  Below WS_AERO_FADE_MPS of
     * forward airspeed u the model blends, with a smoothstep in u, into a
     * bluff-body drag q S C_D0 along the relative wind with no lift, side
     * force or moments (doc/theory.md section 8).  Never reached in flight,
     * so the hot path pays one comparison. */
    if (Vb[0] < WS_AERO_FADE_MPS) {
        double sf = Vb[0] > 0.0 ? Vb[0] / WS_AERO_FADE_MPS : 0.0;
        double fa = sf * sf * (3.0 - 2.0 * sf), fb = 1.0 - fa;
        double db = qS * k->CD0 / V;
        int i;
        for (i = 0; i < 3; i++) {
            out->force_body_N[i] = fa * out->force_body_N[i] - fb * db * Vb[i];
            out->moment_body_Nm[i] *= fa;
            out->dforce_dalphadot[i] *= fa;
            out->dmoment_dalphadot[i] *= fa;
            out->dforce_dbetadot[i] *= fa;
            out->dmoment_dbetadot[i] *= fa;
        }
    }

    /* Thrust: in the body x-z plane, thrust_incidence above x, its line
     * at body z = thrust_z_m (below the cg is +, nose-up moment). */
    out->force_body_N[0] += T * ce;
    out->force_body_N[2] -= T * se;
    out->moment_body_Nm[1] += T * ce * ac->thrust_z_m;
}

/* The same as a ws_force_fn body: everything from `in`. */
static inline void ws__aero_builtin(const ws_force_in *in, ws_force_out *out,
                                    double ce, double se)
{
    const ws_air_data *a = in->air;
    ws__aero_eval(in->aircraft, in->controls, a->airspeed_mps, a->alpha_rad,
                  a->beta_rad, a->qbar_Pa, a->omega_rel_body_radps,
                  in->state->vel_air_body_mps, in->state->thrust_N, ce, se,
                  out);
}

#endif
