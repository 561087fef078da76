/*
 * ws_eom.c -- the right-hand side of the 6-DOF equations in a wind that
 * varies in space and time (Chang 1985, Ch. II), with the modelling options
 * of Table 5.3.  The derivation of every step is in doc/theory.md; the
 * equation numbers below are the dissertation's.
 *
 * Frames: F_E north-east-down (inertial), F_B body x fwd / y right / z down.
 * State: air-relative body velocity V = (u, v, w) (Eq. 2.1), inertial body
 * rates omega = (p, q, r), Euler angles (phi, theta, psi), F_E position,
 * thrust F_T and its rate.
 *
 * The force equation used here is the dissertation's Eq. 2.2/2.14 written
 * with d(L_BE)/dt = -[omega x] L_BE (doc/theory.md section 3):
 *
 *     F_B/m + L_BE g_E = Vdot + omega x V + L_BE Wdot_E              (a)
 *
 * which is Eq. 2.14 term by term once W_B-dot = L_BE Wdot_E - omega x W_B
 * (Eq. 2.5) is substituted.  Wdot_E is the total derivative of the earth
 * wind following the aircraft (Eq. 2.6): dW/dt + (grad W) Xdot_E.
 */
#include "ws_sim.h"
#include "ws_aero_model.h"

#include <string.h>

ws_status ws__wind_effective(const ws_wind *wind, const ws_sim_config *cfg,
                             double t, const double pos[3],
                             ws_wind_sample *out, ws_error *err)
{
    ws_wind_sample *s = out;  /* sampled in place: every caller's out is
                                 a local it drops on error */
    ws_status rc;
    int i;

    if (!wind) {
        memset(out, 0, sizeof *out);
        return WS_OK;
    }
    rc = ws__wind_sample_into(wind, t, pos, s);
    if (rc != WS_OK)
        return ws__error(err, rc,
                         "wind field at t=%.3f s, X_E=(%.1f, %.1f, %.1f) m: %s",
                         t, pos[0], pos[1], pos[2], ws_strerror(rc));
    if (cfg && !cfg->lateral_gradients) {
        /* Case D: no variation across the track.  n is the horizontal unit
         * normal to the track; G <- G (I - n n^T) removes dW/dn and keeps
         * the along-track and vertical derivatives. */
        double n[3], gn[3];
        n[0] = -sin(cfg->lateral_track_rad);
        n[1] = cos(cfg->lateral_track_rad);
        n[2] = 0.0;
        for (i = 0; i < 3; i++)
            gn[i] = s->grad_ned_ps[i * 3 + 0] * n[0]
                    + s->grad_ned_ps[i * 3 + 1] * n[1];
        for (i = 0; i < 3; i++) {
            s->grad_ned_ps[i * 3 + 0] -= gn[i] * n[0];
            s->grad_ned_ps[i * 3 + 1] -= gn[i] * n[1];
        }
    }
    if (cfg && cfg->gradient_scale != 1.0 && cfg->gradient_terms) {
        /* Fig. 5.22's "twice the gradients": every wind-gradient term of
         * the equations, i.e. the 9 spatial terms and the 3 time terms.
         * Case E has none (its translation is the exact inertial route of
         * Eq. 5.2), so there the scale changes nothing. */
        for (i = 0; i < 9; i++)
            s->grad_ned_ps[i] *= cfg->gradient_scale;
        for (i = 0; i < 3; i++)
            s->dwdt_ned_mps2[i] *= cfg->gradient_scale;
    }
    return WS_OK;
}

/* Inline in the equations of motion (the struct then lives in registers);
 * ws__shear_kinematics below is the same for ws_shear_terms_at. */
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
static inline void shear_kinematics(const double L[9], const ws_wind_sample *w,
                                    const double V[3], const double om[3],
                                    int rotation, ws__shear *out)
{
    const double *G = w->grad_ned_ps;
    double tmp[3];
    int i;
    /* Eq. 2.3: W_B = L_BE W_E.  Eq. 2.9: Xdot_E = L_BE^T V + W_E. */
    ws__mat3_vec(L, w->wind_ned_mps, out->wind_body);
    ws__mat3t_vec(L, V, out->vel_inertial_ned);
    for (i = 0; i < 3; i++)
        out->vel_inertial_ned[i] += w->wind_ned_mps[i];
    /* Eq. 2.6: total derivative of W_E following the aircraft. */
    ws__mat3_vec(G, out->vel_inertial_ned, tmp);
    for (i = 0; i < 3; i++)
        out->wind_dot_ned[i] = w->dwdt_ned_mps2[i] + tmp[i];
    ws__mat3_vec(L, out->wind_dot_ned, out->l_wind_dot);
    /* Eq. 2.5: W_B-dot = L_BE Wdot_E + Ldot_BE W_E = L_BE Wdot_E - om x W_B */
    ws__cross(om, out->wind_body, tmp);
    for (i = 0; i < 3; i++)
        out->wind_dot_body[i] = out->l_wind_dot[i] - tmp[i];
    if (rotation == WS_ROTATION_SPANWISE) {
        /* Etkin's equivalent gust rates in body axes (doc/theory.md
         * section 6): with G_B = L_BE G L_BE^T, G_B[i][j] = l_i . G l_j
         * for the rows l_i of L_BE, and
         *   p_W = dw/dy = G_B[2][1], q_W = -dw/dx = -G_B[2][0],
         *   r_W = dv/dx = G_B[1][0].
         * For a rigid rotation G = [omega x], G_B = [L omega x] and these
         * are exactly L_BE omega, like the half curl. */
        double g0[3], g1[3];
        ws__mat3_vec(G, L + 0, g0);   /* G l_0 */
        ws__mat3_vec(G, L + 3, g1);   /* G l_1 */
        out->omega_wind_body[0] = L[6] * g1[0] + L[7] * g1[1] + L[8] * g1[2];
        out->omega_wind_body[1] = -(L[6] * g0[0] + L[7] * g0[1]
                                    + L[8] * g0[2]);
        out->omega_wind_body[2] = L[3] * g0[0] + L[4] * g0[1] + L[5] * g0[2];
        ws__mat3t_vec(L, out->omega_wind_body, out->omega_wind_ned);
        return;
    }
    /* Eq. 2.16: omega_W = (1/2) curl W in F_E from G[i][j] = dW_i/dX_j;
     * Eq. 2.17 takes it to body axes.  (Also for WS_ROTATION_NONE, where
     * the air data still report it.) */
    out->omega_wind_ned[0] = 0.5 * (G[2 * 3 + 1] - G[1 * 3 + 2]);
    out->omega_wind_ned[1] = 0.5 * (G[0 * 3 + 2] - G[2 * 3 + 0]);
    out->omega_wind_ned[2] = 0.5 * (G[1 * 3 + 0] - G[0 * 3 + 1]);
    ws__mat3_vec(L, out->omega_wind_ned, out->omega_wind_body);
}

void ws__shear_kinematics(const double L[9], const ws_wind_sample *w,
                          const double V[3], const double om[3],
                          int rotation, ws__shear *out)
{
    shear_kinematics(L, w, V, om, rotation, out);
}

/* Eq. 2.13 (and 5.3, with the corrected u^2 + w^2) as linear functionals
 * of an acceleration a = (ax, ay, az):
 *   alpha_dot = (u az - w ax) / (u^2 + w^2)
 *   beta_dot  = (ay (u^2 + w^2) - v (u ax + w az)) / (V^2 sqrt(u^2 + w^2))
 * The coefficients depend on V only; they are computed once per
 * evaluation and applied to three accelerations. */
typedef struct rate_fn {
    double au, aw;          /* alpha_dot = au az - aw ax              */
    double by, bx, bz;      /* beta_dot  = by ay - bx ax - bz az      */
} rate_fn;

static void rate_fn_init(const double V[3], double uw2, double V2,
                         rate_fn *r)
{
    /* one division for 1/uw2 and 1/(V^2 sqrt(uw2)) */
    double suw = sqrt(uw2), ip = 1.0 / (uw2 * V2 * suw);
    double iuw2 = V2 * suw * ip, ib = uw2 * ip;
    r->au = V[0] * iuw2;
    r->aw = V[2] * iuw2;
    r->by = uw2 * ib;
    r->bx = V[1] * V[0] * ib;
    r->bz = V[1] * V[2] * ib;
}

static void rates_from_accel(const rate_fn *r, const double a[3],
                             double *adot, double *bdot)
{
    *adot = r->au * a[2] - r->aw * a[0];
    *bdot = r->by * a[1] - r->bx * a[0] - r->bz * a[2];
}

static double air_density(const ws__eom *e, double height_m, ws_status *rc)
{
    const ws_sim_config *cfg = e->cfg;
    double rho = 0.0;
    if (cfg->density_mode == WS_DENSITY_CONSTANT)
        return cfg->density_kgpm3;
    *rc = ws__isa_table_rho(e->isa, cfg->field_elevation_m + height_m, &rho);
    return rho;
}

ws_status ws__eom_eval(const ws__eom *e, double t, const ws_state *x,
                       const ws_controls *u, ws_state *xdot,
                       ws_air_data *air_out, ws_error *err)
{
    ws__trig tr;
    ws__trig_of(x->euler_rad, &tr);
    return ws__eom_eval_trig(e, t, x, &tr, u, xdot, air_out, err);
}

/* The air data the force model and ws_derivatives see, from the locals
 * of one evaluation (only built for a host force model or an air_out). */
static void fill_air(ws_air_data *ad, double Vt, double al, double be,
                     double adot, double bdot, const double om_rel[3],
                     const ws__shear *sk, double rho, double qbar,
                     double height, const ws_wind_sample *w)
{
    ad->airspeed_mps = Vt;
    ad->alpha_rad = al;
    ad->beta_rad = be;
    ad->alpha_dot_radps = adot;
    ad->beta_dot_radps = bdot;
    memcpy(ad->omega_rel_body_radps, om_rel, 3 * sizeof(double));
    memcpy(ad->omega_wind_body_radps, sk->omega_wind_body, 3 * sizeof(double));
    ad->rho_kgpm3 = rho;
    ad->qbar_Pa = qbar;
    ad->height_m = height;
    memcpy(ad->wind_body_mps, sk->wind_body, 3 * sizeof(double));
    memcpy(ad->wind_dot_body_mps2, sk->wind_dot_body, 3 * sizeof(double));
    ad->wind = *w;
}

ws_status ws__eom_eval_trig(const ws__eom *e, double t, const ws_state *x,
                            const ws__trig *tr, const ws_controls *u,
                            ws_state *xdot, ws_air_data *air_out,
                            ws_error *err)
{
    const ws_sim_config *cfg = e->cfg;
    const ws_aircraft *ac = e->ac;
    const double *V = x->vel_air_body_mps;
    const double *om = x->omega_body_radps;
    double L[9], VEb[3], gB[3], tmp[3], a0[3], aA[3], aB[3], om_rel[3];
    const double *WB, *VE, *LWdot;
    ws__shear sk;
    double adot, bdot, uw2, V2, Vt, al, be, height, rho, qbar;
    ws_wind_sample wsmp;
    ws_force_out fo;
    ws_status rc = WS_OK;
    double im = e->inv_mass;
    rate_fn rf;
    int i;

    /* The air data are locals (a ws_air_data is only built for a host
     * force model or an air_out).  The wind is sampled first, as it
     * always was: which error a call reports when several checks fail
     * (a grid's WS_E_OUTSIDE against an altitude outside the density
     * table) is part of the contract the scenarios rely on.  The library
     * calls (the wind, atan, asin, the density) then come before the
     * equations proper, while few values are live: x86-64 keeps no
     * floating-point register across a call. */
    rc = ws__wind_effective(e->wind, cfg, t, x->pos_ned_m, &wsmp, err);
    if (rc != WS_OK)
        return rc;

    /* Eq. 2.12 */
    uw2 = V[0] * V[0] + V[2] * V[2];
    V2 = uw2 + V[1] * V[1];
    Vt = sqrt(V2);
    if (!(Vt > 1e-3) || !(uw2 > 0.0))
        return ws__error(err, WS_E_RANGE,
                         "airspeed %.3g m/s too small for alpha and beta", Vt);
    /* atan(w/u) is atan2(w, u) for u > 0 and about half the cost */
    al = V[0] > 0.0 ? atan(V[2] / V[0]) : atan2(V[2], V[0]);
    be = asin(V[1] / Vt);
    height = -x->pos_ned_m[2];
    rho = air_density(e, height, &rc);
    if (rc != WS_OK)
        return ws__error(err, rc, "altitude %.1f m MSL outside the standard "
                         "atmosphere table", cfg->field_elevation_m + height);
    qbar = 0.5 * rho * V2;

    ws__dcm_from_trig(tr, L);
    shear_kinematics(L, &wsmp, V, om, cfg->wind_rotation, &sk);
    WB = sk.wind_body;
    VE = sk.vel_inertial_ned;
    LWdot = sk.l_wind_dot;

    /* Eq. 2.15-2.17: the aerodynamic rates are relative to the rotating
     * air mass (half curl or spanwise, by wind_rotation).  Cases C and E
     * drop the rotation. */
    {
        int rot = cfg->wind_rotation != WS_ROTATION_NONE && cfg->gradient_terms;
        for (i = 0; i < 3; i++)
            om_rel[i] = rot ? om[i] - sk.omega_wind_body[i] : om[i];
    }

    /* Forces with alpha-dot = beta-dot = 0 plus their (linear) sensitivity
     * to the rates: the rates can then be solved exactly (Case A). */
    if (e->force == ws__force_builtin_pre) {
        /* the built-in model, inlined: it writes every field of fo */
        ws__aero_eval(ac, u, Vt, al, be, qbar, om_rel, V, x->thrust_N,
                      e->thrust_dir[0], e->thrust_dir[1], &fo);
    } else {
        /* the force model sees zero rates (ws_force_in); solved below */
        ws_air_data ad;
        ws_force_in fin;
        fill_air(&ad, Vt, al, be, 0.0, 0.0, om_rel, &sk, rho, qbar, height,
                 &wsmp);
        fin.t_s = t;
        fin.state = x;
        fin.controls = u;
        fin.air = &ad;
        fin.aircraft = ac;
        memset(&fo, 0, sizeof fo);
        if (e->force(e->force_ud, &fin, &fo) != 0)
            return ws__error(err, WS_E_CALLBACK,
                             "force model reported failure at t=%.3f s", t);
    }
    /* A non-finite force or sensitivity reaches xdot, which is checked
     * at the end: one check on the hot path instead of two. */

    /* gravity in body axes: L_BE (0, 0, g), the third column of L_BE */
    gB[0] = L[2] * cfg->gravity_mps2;
    gB[1] = L[5] * cfg->gravity_mps2;
    gB[2] = L[8] * cfg->gravity_mps2;

    /* a0: the acceleration the rates are computed from, at zero rates.
     * Case A/B/C/D: Vdot of (a).  Case E: the inertial body acceleration
     * d(V_E_B)/dt of Eq. 5.2, which carries no wind derivative. */
    if (cfg->gradient_terms) {
        ws__cross(om, V, tmp);
        for (i = 0; i < 3; i++)
            a0[i] = fo.force_body_N[i] * im + gB[i] - tmp[i] - LWdot[i];
    } else {
        for (i = 0; i < 3; i++)
            VEb[i] = V[i] + WB[i];
        ws__cross(om, VEb, tmp);
        for (i = 0; i < 3; i++)
            a0[i] = fo.force_body_N[i] * im + gB[i] - tmp[i];
    }
    for (i = 0; i < 3; i++) {
        aA[i] = fo.dforce_dalphadot[i] * im;
        aB[i] = fo.dforce_dbetadot[i] * im;
    }

    if (cfg->deriv_mode == WS_DERIV_BACKWARD) {
        /* Case B (Eq. 5.1): alpha-dot, beta-dot and W_B-dot are backward
         * differences over the last host step, held over this one. */
        adot = e->held_alpha_dot;
        bdot = e->held_beta_dot;
    } else {
        /* Solve  r = f(a0) + f(aA) adot + f(aB) bdot  for r = (adot, bdot). */
        double f0a, f0b, fAa, fAb, fBa, fBb, m11, m12, m21, m22, det, idet;
        rate_fn_init(V, uw2, V2, &rf);
        rates_from_accel(&rf, a0, &f0a, &f0b);
        rates_from_accel(&rf, aA, &fAa, &fAb);
        rates_from_accel(&rf, aB, &fBa, &fBb);
        m11 = 1.0 - fAa;
        m12 = -fBa;
        m21 = -fAb;
        m22 = 1.0 - fBb;
        det = m11 * m22 - m12 * m21;
        if (!(fabs(det) > 1e-9)) {
            if (isnan(det))  /* not singular: a force or wind overflowed */
                return ws__error(err, WS_E_NONFINITE,
                                 "non-finite force, sensitivity or wind at "
                                 "t=%.3f s (alpha-dot/beta-dot solve)", t);
            return ws__error(err, WS_E_RANGE,
                             "alpha-dot/beta-dot system singular (det %.3g): "
                             "force sensitivity to the rates too large", det);
        }
        idet = 1.0 / det;
        adot = (f0a * m22 - m12 * f0b) * idet;
        bdot = (m11 * f0b - m21 * f0a) * idet;
    }

    {
        double M[3], Ixx = ac->Ixx_kgm2, Iyy = ac->Iyy_kgm2;
        double Izz = ac->Izz_kgm2, Izx = ac->Izx_kgm2, Iom[3], h[3], rhs[3];
        double p = om[0], q = om[1], r = om[2];
        for (i = 0; i < 3; i++)
            M[i] = fo.moment_body_Nm[i] + fo.dmoment_dalphadot[i] * adot
                   + fo.dmoment_dbetadot[i] * bdot;
        /* Translation: (a), i.e. a0 plus the rate terms, or with Case B's
         * held W_B-dot in Eq. 2.14, or Case E's Eq. 5.2 */
        if (cfg->deriv_mode == WS_DERIV_BACKWARD || !cfg->gradient_terms) {
            double F[3];
            for (i = 0; i < 3; i++)
                F[i] = fo.force_body_N[i] + fo.dforce_dalphadot[i] * adot
                       + fo.dforce_dbetadot[i] * bdot;
            if (cfg->deriv_mode == WS_DERIV_BACKWARD) {
                for (i = 0; i < 3; i++)
                    VEb[i] = V[i] + WB[i];
                ws__cross(om, VEb, tmp);
                for (i = 0; i < 3; i++)
                    xdot->vel_air_body_mps[i] =
                        F[i] * im + gB[i] - tmp[i] - e->held_wbdot[i];
            } else {
                ws__cross(om, V, tmp);
                for (i = 0; i < 3; i++)
                    xdot->vel_air_body_mps[i] =
                        F[i] * im + gB[i] - tmp[i] - LWdot[i];
            }
        } else {
            for (i = 0; i < 3; i++)
                xdot->vel_air_body_mps[i] = a0[i] + aA[i] * adot + aB[i] * bdot;
        }

        /* Eq. 2.10: I omega-dot = M - omega x (I omega), with
         * I = [Ixx 0 -Izx; 0 Iyy 0; -Izx 0 Izz]; e->inv_inertia holds
         * Izz/det, Izx/det, Ixx/det, 1/Iyy with det = Ixx Izz - Izx^2. */
        Iom[0] = Ixx * p - Izx * r;
        Iom[1] = Iyy * q;
        Iom[2] = Izz * r - Izx * p;
        ws__cross(om, Iom, h);
        for (i = 0; i < 3; i++)
            rhs[i] = M[i] - h[i];
        xdot->omega_body_radps[0] = e->inv_inertia[0] * rhs[0]
                                    + e->inv_inertia[1] * rhs[2];
        xdot->omega_body_radps[1] = e->inv_inertia[3] * rhs[1];
        xdot->omega_body_radps[2] = e->inv_inertia[1] * rhs[0]
                                    + e->inv_inertia[2] * rhs[2];
    }

    /* Eq. 2.8: Euler kinematics (3-2-1), from the same sines and cosines
     * as L_BE. */
    {
        double sph = tr->s[0], cph = tr->c[0], icth = 1.0 / tr->c[1];
        double qr = om[1] * sph + om[2] * cph;
        xdot->euler_rad[0] = om[0] + qr * tr->s[1] * icth;
        xdot->euler_rad[1] = om[1] * cph - om[2] * sph;
        xdot->euler_rad[2] = qr * icth;
    }
    /* Eq. 2.9 (third row corrected). */
    memcpy(xdot->pos_ned_m, VE, 3 * sizeof(double));

    /* Eq. 4.10-4.11: engine lag, with the thrust held inside its limits. */
    if (ac->engine_mode == WS_ENGINE_LEVEL) {
        double cmd = u->thrust_cmd;
        if (cmd > ac->thrust_max_N) cmd = ac->thrust_max_N;
        if (cmd < ac->thrust_min_N) cmd = ac->thrust_min_N;
        xdot->thrust_N = (cmd - x->thrust_N) / ac->engine_tau_s;
        xdot->thrust_rate_Nps = 0.0;
    } else {
        /* At a limit the thrust cannot move outward, so neither may its
         * rate state: Fdot_T is taken as zero there, and the lag may only
         * bring it back inward.  Without the second clamp the rate wound
         * up (about +60 kN/s reported while F_T sat at its maximum) and a
         * reversed command waited t_c ln 2 before the thrust moved. */
        double fd = x->thrust_rate_Nps;
        double fdd = (u->thrust_cmd - x->thrust_rate_Nps) / ac->engine_tau_s;
        if (x->thrust_N >= ac->thrust_max_N) {
            if (fd > 0.0)
                fd = 0.0;
            if (fdd > 0.0)
                fdd = 0.0;
        } else if (x->thrust_N <= ac->thrust_min_N) {
            if (fd < 0.0)
                fd = 0.0;
            if (fdd < 0.0)
                fdd = 0.0;
        }
        xdot->thrust_N = fd;
        xdot->thrust_rate_Nps = fdd;
    }
    xdot->time_s = 1.0;

    if (!ws__all_finite(xdot->vel_air_body_mps, 3)
        || !ws__all_finite(xdot->omega_body_radps, 3)
        || !ws__all_finite(xdot->euler_rad, 3)
        || !ws__all_finite(xdot->pos_ned_m, 3)
        || !isfinite(xdot->thrust_N) || !isfinite(xdot->thrust_rate_Nps))
        return ws__error(err, WS_E_NONFINITE,
                         "non-finite state derivative at t=%.3f s (a force "
                         "model or wind returned NaN or Inf)", t);
    if (air_out)
        fill_air(air_out, Vt, al, be, adot, bdot, om_rel, &sk, rho, qbar,
                 height, &wsmp);
    return WS_OK;
}
