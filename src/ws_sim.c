/*
 * ws_sim.c -- the simulation handle: configuration, state, the stepping
 * API (fixed-step RK4 here, CVODE in ws_cvode.c) and the wind-shear terms
 * for hosts that keep their own equations.
 *
 * ws_step is transactional: it integrates into a copy and commits only a
 * finite, successful result, so a failed frame leaves the host's state
 * exactly as it was.
 */
#include "ws_sim.h"

#include <stdlib.h>
#include <string.h>

void ws_sim_config_init(ws_sim_config *cfg)
{
    if (!cfg)
        return;
    memset(cfg, 0, sizeof *cfg);
    cfg->struct_size = (uint32_t)sizeof *cfg;
    cfg->integrator = WS_INTEG_RK4;
    cfg->max_substep_s = 0.02;
    cfg->cvode_rtol = 1e-8;
    cfg->cvode_atol = 1e-8;
    cfg->deriv_mode = WS_DERIV_EXACT;
    cfg->wind_rotation = WS_ROTATION_HALF_CURL;
    cfg->lateral_gradients = 1;
    cfg->gradient_terms = 1;
    cfg->lateral_track_rad = 0.0;
    cfg->gradient_scale = 1.0;
    cfg->density_mode = WS_DENSITY_ISA;
    cfg->field_elevation_m = 0.0;
    cfg->density_kgpm3 = 1.225;
    cfg->gravity_mps2 = WS_G0;
}

ws_status ws_sim_config_case(ws_sim_config *cfg, char c)
{
    if (!cfg)
        return WS_E_NULL;
    switch (c) {
    case 'A': case 'a':   /* reference: everything exact */
        cfg->deriv_mode = WS_DERIV_EXACT;
        cfg->wind_rotation = WS_ROTATION_HALF_CURL;
        cfg->lateral_gradients = 1;
        cfg->gradient_terms = 1;
        break;
    case 'B': case 'b':   /* backward differences (Eq. 5.1) */
        cfg->deriv_mode = WS_DERIV_BACKWARD;
        cfg->wind_rotation = WS_ROTATION_HALF_CURL;
        cfg->lateral_gradients = 1;
        cfg->gradient_terms = 1;
        break;
    case 'C': case 'c':   /* no rotation of the wind field */
        cfg->deriv_mode = WS_DERIV_EXACT;
        cfg->wind_rotation = WS_ROTATION_NONE;
        cfg->lateral_gradients = 1;
        cfg->gradient_terms = 1;
        break;
    case 'D': case 'd':   /* two-dimensional field: no lateral gradients */
        cfg->deriv_mode = WS_DERIV_EXACT;
        cfg->wind_rotation = WS_ROTATION_HALF_CURL;
        cfg->lateral_gradients = 0;
        cfg->gradient_terms = 1;
        break;
    case 'E': case 'e':   /* uncorrected simulator (Eq. 5.2-5.3) */
        cfg->deriv_mode = WS_DERIV_EXACT;
        cfg->wind_rotation = WS_ROTATION_NONE;
        cfg->lateral_gradients = 1;
        cfg->gradient_terms = 0;
        break;
    default:
        return WS_E_OPTION;
    }
    return WS_OK;
}

static ws_status check_config(const ws_sim_config *c, ws_error *err)
{
    double num[9];
    if (c->struct_size != sizeof *c)
        return ws__error(err, WS_E_VERSION, "ws_sim_config.struct_size %u != "
                         "%u: call ws_sim_config_init", (unsigned)c->struct_size,
                         (unsigned)sizeof *c);
    if (c->integrator != WS_INTEG_RK4 && c->integrator != WS_INTEG_CVODE)
        return ws__error(err, WS_E_OPTION, "unknown integrator %d",
                         (int)c->integrator);
    if (c->deriv_mode != WS_DERIV_EXACT && c->deriv_mode != WS_DERIV_BACKWARD)
        return ws__error(err, WS_E_OPTION, "unknown deriv_mode %d",
                         (int)c->deriv_mode);
    if (c->density_mode != WS_DENSITY_ISA && c->density_mode != WS_DENSITY_CONSTANT)
        return ws__error(err, WS_E_OPTION, "unknown density_mode %d",
                         (int)c->density_mode);
    if (c->wind_rotation != WS_ROTATION_NONE
        && c->wind_rotation != WS_ROTATION_HALF_CURL
        && c->wind_rotation != WS_ROTATION_SPANWISE)
        return ws__error(err, WS_E_OPTION, "unknown wind_rotation %d (0 none, "
                         "1 half curl, 2 spanwise)", (int)c->wind_rotation);
    if ((c->lateral_gradients & ~1) || (c->gradient_terms & ~1))
        return ws__error(err, WS_E_OPTION, "lateral_gradients and "
                         "gradient_terms must be 0 or 1");
    num[0] = c->max_substep_s;
    num[1] = c->cvode_rtol;
    num[2] = c->cvode_atol;
    num[3] = c->lateral_track_rad;
    num[4] = c->gradient_scale;
    num[5] = c->field_elevation_m;
    num[6] = c->density_kgpm3;
    num[7] = c->gravity_mps2;
    num[8] = 0.0;
    if (!ws__all_finite(num, 9))
        return ws__error(err, WS_E_NONFINITE, "ws_sim_config has a non-finite "
                         "field");
    if (!(c->max_substep_s > 0.0) || !(c->cvode_rtol > 0.0)
        || !(c->cvode_atol > 0.0) || !(c->density_kgpm3 > 0.0)
        || !(c->gravity_mps2 >= 0.0))
        return ws__error(err, WS_E_RANGE, "ws_sim_config: max_substep_s, "
                         "cvode tolerances and density must be > 0, gravity >= 0");
    if (c->integrator == WS_INTEG_CVODE && !ws_has_feature(WS_FEATURE_CVODE))
        return ws__error(err, WS_E_UNSUPPORTED, "this build has no CVODE "
                         "(rebuild with WITH_CVODE=1 and libsundials-dev)");
    return WS_OK;
}

#ifndef WS_HAVE_CVODE
/* Built without SUNDIALS: ws_sim_create refuses WS_INTEG_CVODE before
 * these are reached. */
ws_status ws__cvode_new(ws_sim *sim, ws__cvode **out, ws_error *err)
{
    (void)sim;
    *out = NULL;
    return ws__error(err, WS_E_UNSUPPORTED, "built without CVODE");
}
void ws__cvode_free(ws__cvode *cv) { (void)cv; }
ws_status ws__cvode_advance(ws_sim *sim, double dt, const ws_controls *u,
                            ws_state *x_out, ws_error *err)
{
    (void)sim; (void)dt; (void)u; (void)x_out;
    return ws__error(err, WS_E_UNSUPPORTED, "built without CVODE");
}
void ws__cvode_reset(ws__cvode *cv) { (void)cv; }
#endif

ws_status ws_sim_create(const ws_sim_config *cfg, const ws_aircraft *ac,
                        const ws_wind *wind, ws_sim **out, ws_error *err)
{
    ws_sim *s;
    ws_status rc;
    if (!out)
        return ws__error(err, WS_E_NULL, "out is NULL");
    *out = NULL;
    if (!cfg || !ac)
        return ws__error(err, WS_E_NULL, "config or aircraft is NULL");
    if ((rc = check_config(cfg, err)) != WS_OK)
        return rc;
    if ((rc = ws_aircraft_check(ac, err)) != WS_OK)
        return rc;
    s = (ws_sim *)calloc(1, sizeof *s);
    if (!s)
        return ws__error(err, WS_E_NOMEM, "cannot allocate a ws_sim");
    s->cfg = *cfg;
    s->ac = *ac;
    s->ac.name[sizeof s->ac.name - 1] = '\0';
    s->eom.cfg = &s->cfg;   /* the equations read the sim's own copies */
    s->eom.ac = &s->ac;
    s->eom.wind = wind;
    s->eom.thrust_dir[0] = cos(s->ac.thrust_incidence_rad);
    s->eom.thrust_dir[1] = sin(s->ac.thrust_incidence_rad);
    {
        /* per-aircraft constants of the hot path (ws_aircraft_check has
         * ensured m > 0 and a positive definite inertia) */
        const ws_aircraft *a = &s->ac;
        double D = a->Ixx_kgm2 * a->Izz_kgm2 - a->Izx_kgm2 * a->Izx_kgm2;
        s->eom.inv_mass = 1.0 / a->mass_kg;
        s->eom.inv_inertia[0] = a->Izz_kgm2 / D;
        s->eom.inv_inertia[1] = a->Izx_kgm2 / D;
        s->eom.inv_inertia[2] = a->Ixx_kgm2 / D;
        s->eom.inv_inertia[3] = 1.0 / a->Iyy_kgm2;
    }
    s->eom.force = ws__force_builtin_pre;
    s->eom.force_ud = s->eom.thrust_dir;
    ws__isa_table_init(&s->isa);
    s->eom.isa = &s->isa;
    if (cfg->integrator == WS_INTEG_CVODE) {
        rc = ws__cvode_new(s, &s->cv, err);
        if (rc != WS_OK) {
            free(s);
            return rc;
        }
    }
    *out = s;
    return WS_OK;
}

void ws_sim_free(ws_sim *s)
{
    if (!s)
        return;
    ws__cvode_free(s->cv);
    free(s);
}

static ws_status fail(ws_sim *s, ws_status code, const char *msg)
{
    return ws__error(&s->last, code, "%s", msg);
}

/* Forget the integration history: Case B starts again from zero held
 * derivatives (which ws_derivatives sees too, not a previous flight's),
 * and CVODE restarts from the state. */
static void history_reset(ws_sim *s)
{
    s->hist_valid = 0;
    memset(s->eom.held_wbdot, 0, sizeof s->eom.held_wbdot);
    s->eom.held_alpha_dot = 0.0;
    s->eom.held_beta_dot = 0.0;
    if (s->cv)
        ws__cvode_reset(s->cv);
}

ws_status ws_sim_set_force_model(ws_sim *s, ws_force_fn fn, void *ud)
{
    if (!s)
        return WS_E_NULL;
    s->eom.force = fn ? fn : ws__force_builtin_pre;
    s->eom.force_ud = fn ? ud : (void *)s->eom.thrust_dir;
    history_reset(s);
    return WS_OK;
}

void ws__sim_force_changed(ws_sim *s)
{
    if (s && s->cv)
        ws__cvode_reset(s->cv);
}

ws_status ws_sim_set_wind(ws_sim *s, const ws_wind *wind)
{
    if (!s)
        return WS_E_NULL;
    s->eom.wind = wind;
    history_reset(s);
    return WS_OK;
}

static ws_status check_state(const ws_state *x, ws_error *err)
{
    double y[WS_NSTATE], V;
    ws__state_pack(x, y);
    if (!isfinite(x->time_s) || !ws__all_finite(y, WS_NSTATE))
        return ws__error(err, WS_E_NONFINITE, "state has a NaN or Inf field");
    V = sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]);
    if (!(V > 1e-3) || !(y[0] * y[0] + y[2] * y[2] > 0.0))
        return ws__error(err, WS_E_RANGE, "state airspeed %.3g m/s: alpha and "
                         "beta need V > 0 and (u, w) != 0", V);
    if (!(fabs(x->euler_rad[1]) < 0.5 * WS_PI - 1e-6))
        return ws__error(err, WS_E_RANGE, "pitch angle %.6g rad at the Euler "
                         "singularity (|theta| must be < 90 deg)",
                         x->euler_rad[1]);
    if (x->thrust_N < 0.0)
        return ws__error(err, WS_E_RANGE, "thrust %g N negative", x->thrust_N);
    return WS_OK;
}

static ws_status check_controls(const ws_controls *u, ws_error *err)
{
    double c[5];
    c[0] = u->elevator_rad;
    c[1] = u->aileron_rad;
    c[2] = u->rudder_rad;
    c[3] = u->stabilizer_rad;
    c[4] = u->thrust_cmd;
    if (!ws__all_finite(c, 5))
        return ws__error(err, WS_E_NONFINITE, "controls have a NaN or Inf field");
    return WS_OK;
}

ws_status ws_sim_set_state(ws_sim *s, const ws_state *x)
{
    ws_status rc;
    if (!s)
        return WS_E_NULL;
    if (!x)
        return fail(s, WS_E_NULL, "state is NULL");
    if ((rc = check_state(x, &s->last)) != WS_OK)
        return rc;
    s->x = *x;
    s->have_state = 1;
    history_reset(s);
    return WS_OK;
}

ws_status ws_sim_get_state(const ws_sim *s, ws_state *out)
{
    if (!s || !out)
        return WS_E_NULL;
    if (!s->have_state)   /* const sim: no message can be stored */
        return WS_E_INVALID;
    *out = s->x;
    return WS_OK;
}

const char *ws_sim_errmsg(const ws_sim *s)
{
    if (!s)
        return "sim is NULL";
    return s->last.code == WS_OK ? "" : s->last.message;
}

/* Case B: the derivatives held over the coming step are backward
 * differences between the start of this step and the start of the last
 * (Eq. 5.1).  The history is only committed when the step succeeds. */
static ws_status backward_prepare(ws_sim *s, ws__eom *e, double *wb,
                                  double *al, double *be)
{
    double L[9], V;
    ws_wind_sample w;
    ws_status rc;
    const ws_state *x = &s->x;
    int i;
    rc = ws__wind_effective(e->wind, &s->cfg, x->time_s, x->pos_ned_m, &w,
                            &s->last);
    if (rc != WS_OK)
        return rc;
    ws_dcm_body_from_ned(x->euler_rad, L);
    ws__mat3_vec(L, w.wind_ned_mps, wb);
    V = sqrt(x->vel_air_body_mps[0] * x->vel_air_body_mps[0]
             + x->vel_air_body_mps[1] * x->vel_air_body_mps[1]
             + x->vel_air_body_mps[2] * x->vel_air_body_mps[2]);
    *al = atan2(x->vel_air_body_mps[2], x->vel_air_body_mps[0]);
    *be = asin(x->vel_air_body_mps[1] / V);
    if (s->hist_valid && x->time_s > s->hist_t) {
        double dt = x->time_s - s->hist_t, sc = s->cfg.gradient_scale;
        for (i = 0; i < 3; i++)
            e->held_wbdot[i] = (wb[i] - s->hist_wb[i]) / dt;
        if (sc != 1.0) {
            /* The difference approximates W_B-dot = L_BE Wdot_E - om x W_B
             * (Eq. 2.5); only L_BE Wdot_E carries the gradient terms, so
             * the scale applies to it: s (dW_B/dt + om x W_B) - om x W_B,
             * with om and W_B at the start of this step. */
            double c[3];
            ws__cross(x->omega_body_radps, wb, c);
            for (i = 0; i < 3; i++)
                e->held_wbdot[i] = sc * e->held_wbdot[i] + (sc - 1.0) * c[i];
        }
        e->held_alpha_dot = (*al - s->hist_alpha) / dt;
        e->held_beta_dot = (*be - s->hist_beta) / dt;
    } else {
        memset(e->held_wbdot, 0, sizeof e->held_wbdot);
        e->held_alpha_dot = 0.0;
        e->held_beta_dot = 0.0;
    }
    return WS_OK;
}

#define WS_RK4_MAX_SUBSTEPS 1000000

/* F_T back on a limit it passed; a rate state (thrust_rate_Nps) that still
 * points outward is zeroed with it, since F_T cannot move that way (the
 * equations hold it there, ws_eom.c).  Level mode keeps the rate 0. */
static void clamp_thrust(const ws_aircraft *ac, ws_state *y)
{
    if (y->thrust_N >= ac->thrust_max_N) {
        y->thrust_N = ac->thrust_max_N;
        if (y->thrust_rate_Nps > 0.0)
            y->thrust_rate_Nps = 0.0;
    } else if (y->thrust_N <= ac->thrust_min_N) {
        y->thrust_N = ac->thrust_min_N;
        if (y->thrust_rate_Nps < 0.0)
            y->thrust_rate_Nps = 0.0;
    }
}

/* out = a + c k over the WS_NSTATE integrated members (not time_s).  The
 * stages work on ws_state itself, member by member: packing each stage
 * into a double[14] and back cost two 14-double copies per evaluation. */
static void state_axpy(ws_state *out, const ws_state *a, double c,
                       const ws_state *k)
{
    int i;
    for (i = 0; i < 3; i++) {
        out->vel_air_body_mps[i] = a->vel_air_body_mps[i]
                                   + c * k->vel_air_body_mps[i];
        out->omega_body_radps[i] = a->omega_body_radps[i]
                                   + c * k->omega_body_radps[i];
        out->euler_rad[i] = a->euler_rad[i] + c * k->euler_rad[i];
        out->pos_ned_m[i] = a->pos_ned_m[i] + c * k->pos_ned_m[i];
    }
    out->thrust_N = a->thrust_N + c * k->thrust_N;
    out->thrust_rate_Nps = a->thrust_rate_Nps + c * k->thrust_rate_Nps;
}

/* y += c (k0 + 2 k1 + 2 k2 + k3), the RK4 combination */
#define WS_RK4_SUM(m) (k[0].m + 2.0 * k[1].m + 2.0 * k[2].m + k[3].m)
static void state_rk4_update(ws_state *y, double c, const ws_state k[4])
{
    int i;
    for (i = 0; i < 3; i++) {
        y->vel_air_body_mps[i] += c * WS_RK4_SUM(vel_air_body_mps[i]);
        y->omega_body_radps[i] += c * WS_RK4_SUM(omega_body_radps[i]);
        y->euler_rad[i] += c * WS_RK4_SUM(euler_rad[i]);
        y->pos_ned_m[i] += c * WS_RK4_SUM(pos_ned_m[i]);
    }
    y->thrust_N += c * WS_RK4_SUM(thrust_N);
    y->thrust_rate_Nps += c * WS_RK4_SUM(thrust_rate_Nps);
}
#undef WS_RK4_SUM

static ws_status rk4_advance(ws_sim *s, const ws__eom *e, double dt,
                             const ws_controls *u, ws_state *xo)
{
    ws_state y, xs, k[4];
    double h, t0;
    ws_status rc;
    int n, i, j, st;

    {
        /* in double first: dt / max_substep can exceed INT_MAX */
        double nd = ceil(dt / s->cfg.max_substep_s - 1e-9);
        if (!(nd <= WS_RK4_MAX_SUBSTEPS))
            return ws__error(&s->last, WS_E_RANGE, "dt %g s needs %.3g RK4 "
                             "substeps of at most %g s (limit %d per step)",
                             dt, nd, s->cfg.max_substep_s, WS_RK4_MAX_SUBSTEPS);
        n = nd < 1.0 ? 1 : (int)nd;
    }
    h = dt / n;
    y = s->x;
    t0 = s->x.time_s;
    for (i = 0; i < n; i++) {
        double t = t0 + i * h;
        static const double c[4] = {0.0, 0.5, 0.5, 1.0};
        ws__trig tr0, tr;
        for (st = 0; st < 4; st++) {
            if (st == 0) {
                xs = y;
                ws__trig_of(y.euler_rad, &tr0);
                tr = tr0;
            } else {
                double d[3];
                state_axpy(&xs, &y, c[st] * h, &k[st - 1]);
                /* the stage moves the Euler angles by d: sin and cos of
                 * the moved angles from tr0 (the hot path's trig) */
                for (j = 0; j < 3; j++)
                    d[j] = xs.euler_rad[j] - y.euler_rad[j];
                ws__trig_advance(&tr0, xs.euler_rad, d, &tr);
            }
            xs.time_s = t + c[st] * h;
            rc = ws__eom_eval_trig(e, xs.time_s, &xs, &tr, u, &k[st], NULL,
                                   &s->last);
            if (rc != WS_OK)
                return rc;
        }
        state_rk4_update(&y, h / 6.0, k);
        /* The thrust limits are a constraint, not part of the smooth ODE:
         * a substep may carry F_T past them; put it back on the limit. */
        clamp_thrust(&s->ac, &y);
    }
    /* t0 + dt exactly, not a sum of substeps, so host clocks agree. */
    y.time_s = t0 + dt;
    *xo = y;
    return WS_OK;
}

ws_status ws_step(ws_sim *s, double dt, const ws_controls *u)
{
    ws_state xn;
    ws__eom e;
    const ws__eom *ep;
    double wb[3] = {0, 0, 0}, al = 0.0, be = 0.0;
    ws_status rc;

    if (!s)
        return WS_E_NULL;
    ep = &s->eom;
    if (!u)
        return fail(s, WS_E_NULL, "controls are NULL");
    if (!s->have_state)
        return fail(s, WS_E_INVALID, "no state: call ws_sim_set_state first");
    if (!(isfinite(dt) && dt > 0.0))
        return ws__error(&s->last, WS_E_RANGE, "dt = %g s must be finite and > 0",
                         dt);
    /* A dt below the resolution of time_s (t + dt == t, e.g. 0.05 s at
     * t = 1e17 s) would move the aircraft without moving its clock, and a
     * host loop "while (t < T)" would never end. */
    if (!(s->x.time_s + dt > s->x.time_s))
        return ws__error(&s->last, WS_E_RANGE, "dt = %g s is below the "
                         "resolution of time_s = %g s (t + dt == t)", dt,
                         s->x.time_s);
    if ((rc = check_controls(u, &s->last)) != WS_OK)
        return rc;
    /* Case B holds new derivatives over this step: they go into a copy of
     * the equations' context, committed only when the step succeeds (no
     * copy otherwise: it is a tenth of an RK4 step's memory traffic). */
    if (s->cfg.deriv_mode == WS_DERIV_BACKWARD) {
        e = s->eom;
        if ((rc = backward_prepare(s, &e, wb, &al, &be)) != WS_OK)
            return rc;
        ep = &e;
    }
    if (s->cv) {
        ws__eom saved = s->eom;
        if (ep == &e)
            s->eom = e;  /* CVODE's right-hand side reads the held values */
        rc = ws__cvode_advance(s, dt, u, &xn, &s->last);
        if (rc == WS_OK) {
            double ft = xn.thrust_N, fd = xn.thrust_rate_Nps;
            if ((ft >= s->ac.thrust_max_N && fd > 0.0)
                || (ft <= s->ac.thrust_min_N && fd < 0.0)
                || ft > s->ac.thrust_max_N || ft < s->ac.thrust_min_N) {
                clamp_thrust(&s->ac, &xn);
                ws__cvode_reset(s->cv);  /* its history holds the old value */
            }
            rc = check_state(&xn, &s->last);
        }
        if (rc != WS_OK) {
            s->eom = saved;
            ws__cvode_reset(s->cv);
            return rc;
        }
    } else {
        rc = rk4_advance(s, ep, dt, u, &xn);
        if (rc == WS_OK)
            rc = check_state(&xn, &s->last);
        if (rc != WS_OK)
            return rc;
        if (ep == &e)
            s->eom = e;
    }
    if (s->cfg.deriv_mode == WS_DERIV_BACKWARD) {
        s->hist_valid = 1;
        s->hist_t = s->x.time_s;
        memcpy(s->hist_wb, wb, sizeof wb);
        s->hist_alpha = al;
        s->hist_beta = be;
    }
    s->x = xn;
    s->last.code = WS_OK;
    s->last.message[0] = '\0';
    if (xn.pos_ned_m[2] >= 0.0)
        return WS_EVENT_GROUND;
    return WS_OK;
}

ws_status ws_derivatives(ws_sim *s, const ws_state *x, const ws_controls *u,
                         ws_state *xdot, ws_air_data *air)
{
    ws_state xd;
    ws_air_data ad;
    ws_status rc;
    if (!s)
        return WS_E_NULL;
    if (!x || !u || !xdot)
        return fail(s, WS_E_NULL, "state, controls or output is NULL");
    if ((rc = check_state(x, &s->last)) != WS_OK)
        return rc;
    if ((rc = check_controls(u, &s->last)) != WS_OK)
        return rc;
    rc = ws__eom_eval(&s->eom, x->time_s, x, u, &xd, &ad, &s->last);
    if (rc != WS_OK)
        return rc;
    *xdot = xd;
    if (air)
        *air = ad;
    return WS_OK;
}

ws_status ws_sim_air_data(ws_sim *s, const ws_controls *u, ws_air_data *out)
{
    ws_state xd;
    if (!s)
        return WS_E_NULL;
    if (!s->have_state)
        return fail(s, WS_E_INVALID, "no state: call ws_sim_set_state first");
    return ws_derivatives(s, &s->x, u, &xd, out);
}

ws_status ws_shear_terms_at(const ws_wind *wind, const ws_sim_config *cfg,
                            double t, const double pos[3],
                            const double vel_air_body[3],
                            const double euler[3], const double om[3],
                            ws_shear_terms *out)
{
    ws_sim_config def;
    ws_shear_terms r;
    ws__shear sk;
    double L[9], in[13];
    ws_status rc;
    int i, rot;

    if (!pos || !vel_air_body || !euler || !om || !out)
        return WS_E_NULL;
    if (!cfg) {
        ws_sim_config_init(&def);
        cfg = &def;
    } else if ((rc = check_config(cfg, NULL)) != WS_OK) {
        return rc;
    }
    for (i = 0; i < 3; i++) {
        in[i] = pos[i];
        in[3 + i] = vel_air_body[i];
        in[6 + i] = euler[i];
        in[9 + i] = om[i];
    }
    in[12] = t;
    if (!ws__all_finite(in, 13))
        return WS_E_NONFINITE;
    memset(&r, 0, sizeof r);
    rc = ws__wind_effective(wind, cfg, t, pos, &r.wind, NULL);
    if (rc != WS_OK)
        return rc;
    ws_dcm_body_from_ned(euler, L);
    ws__shear_kinematics(L, &r.wind, vel_air_body, om, cfg->wind_rotation,
                         &sk);
    /* what the host must subtract: nothing when cfg drops the rotation */
    rot = cfg->wind_rotation != WS_ROTATION_NONE && cfg->gradient_terms;
    for (i = 0; i < 3; i++) {
        r.wind_body_mps[i] = sk.wind_body[i];
        r.wind_dot_body_mps2[i] = sk.wind_dot_body[i];
        r.wind_dot_ned_mps2[i] = sk.wind_dot_ned[i];
        r.vel_inertial_ned_mps[i] = sk.vel_inertial_ned[i];
        r.omega_wind_ned_radps[i] = rot ? sk.omega_wind_ned[i] : 0.0;
        r.omega_wind_body_radps[i] = rot ? sk.omega_wind_body[i] : 0.0;
    }
    /* The internal sample skips the public calls' finiteness check (the
     * equations check their derivatives instead), so check here: a field
     * that overflows at extreme but finite input, or a finite gradient
     * too large for the products, is an error, not WS_OK full of NaN. */
    if (!ws__all_finite(r.wind.wind_ned_mps, 3) ||
        !ws__all_finite(r.wind.grad_ned_ps, 9) ||
        !ws__all_finite(r.wind.dwdt_ned_mps2, 3) ||
        !ws__all_finite(r.wind_body_mps, 3) ||
        !ws__all_finite(r.wind_dot_body_mps2, 3) ||
        !ws__all_finite(r.wind_dot_ned_mps2, 3) ||
        !ws__all_finite(r.omega_wind_ned_radps, 3) ||
        !ws__all_finite(r.omega_wind_body_radps, 3) ||
        !ws__all_finite(r.vel_inertial_ned_mps, 3))
        return WS_E_NONFINITE;
    *out = r;
    return WS_OK;
}
