/*
 * ws_trim.c -- trim: steady straight flight on a given inertial flight
 * path in zero or constant wind, by Newton's method on the full nonlinear
 * equations of motion (ws_derivatives: Eq. 2.8-2.14 with the built-in
 * force model), as Chang does for the EJ and STOL "by solving force and
 * moment equations" (Ch. IV-3) and we also do for the PA.
 *
 * Formulation (derivation in doc/trim-and-modes.md):
 *   1. Path.  The inertial velocity is V_E = s d with d the unit vector of
 *      (gamma, track) in F_E; the air-relative velocity V_A = V_E - W must
 *      have |V_A| = V, so s solves s^2 - 2 s (d.W) + |W|^2 - V^2 = 0
 *      (larger root).  V_A gives the air-relative path angle gamma_a and
 *      heading chi_a.
 *   2. Attitude.  Zero sideslip: the body axes are the wind axes
 *      (chi_a, gamma_a, bank mu about V_A; 3-2-1) pitched up by alpha, so
 *      L_BE = R_y(alpha) L_WE(mu, gamma_a, chi_a), and the Euler angles are
 *      read off L_BE (Eq. 2.4).  Body rates are zero (straight flight).
 *   3. Newton on x = (alpha, mu, thrust, trim surface, aileron, rudder)
 *      with residuals (udot, vdot, wdot, pdot, qdot, rdot) from
 *      ws_derivatives; central-difference Jacobian, step halving when the
 *      residual norm grows.
 * In a uniform, steady wind the air-relative equations are those of still
 * air (W_B-dot = -omega x W_B cancels the W_B terms of Eq. 2.14), so the
 * wind changes only the path geometry of step 1: the aircraft crabs.
 */
#include "ws_internal.h"

#include <string.h>

#define NX_ 6

void ws_trim_spec_init(ws_trim_spec *s)
{
    if (!s)
        return;
    memset(s, 0, sizeof *s);
    s->struct_size = (uint32_t)sizeof *s;
    s->airspeed_mps = 70.0;
    s->gamma_rad = -3.0 * WS_PI / 180.0;
    s->track_rad = 0.0;
    s->trim_surface = WS_TRIM_STABILIZER;
    s->fixed_surface_rad = 0.0;
    s->max_iter = 50;
    s->tol = 1e-10;
}

typedef struct trim_ctx {
    const ws_aircraft *ac;
    const ws_trim_spec *spec;
    ws_sim *sim;
    double V, gamma_a, chi_a;     /* air-relative path */
    double ve_ned[3];             /* inertial velocity of the spec path */
} trim_ctx;

/* State and controls for unknowns x. */
static void build(const trim_ctx *c, const double x[NX_], ws_state *st,
                  ws_controls *u)
{
    double LW[9], L[9], e[3], ca = cos(x[0]), sa = sin(x[0]);
    int j;
    e[0] = x[1];
    e[1] = c->gamma_a;
    e[2] = c->chi_a;
    ws_dcm_body_from_ned(e, LW);  /* wind axes from F_E */
    /* L_BE = R_y(alpha) L_WE with R_y = [[ca,0,-sa],[0,1,0],[sa,0,ca]] */
    for (j = 0; j < 3; j++) {
        L[j] = ca * LW[j] - sa * LW[6 + j];
        L[3 + j] = LW[3 + j];
        L[6 + j] = sa * LW[j] + ca * LW[6 + j];
    }
    memset(st, 0, sizeof *st);
    st->vel_air_body_mps[0] = c->V * ca;
    st->vel_air_body_mps[2] = c->V * sa;
    st->euler_rad[0] = atan2(L[5], L[8]);
    st->euler_rad[1] = -asin(L[2] > 1.0 ? 1.0 : (L[2] < -1.0 ? -1.0 : L[2]));
    st->euler_rad[2] = atan2(L[1], L[0]);
    for (j = 0; j < 3; j++)
        st->pos_ned_m[j] = c->spec->pos_ned_m[j];
    st->thrust_N = x[2];
    memset(u, 0, sizeof *u);
    if (c->spec->trim_surface == WS_TRIM_STABILIZER) {
        u->stabilizer_rad = x[3];
        u->elevator_rad = c->spec->fixed_surface_rad;
    } else {
        u->elevator_rad = x[3];
        u->stabilizer_rad = c->spec->fixed_surface_rad;
    }
    u->aileron_rad = x[4];
    u->rudder_rad = x[5];
    u->thrust_cmd = c->ac->engine_mode == WS_ENGINE_LEVEL ? x[2] : 0.0;
}

static ws_status resid(const trim_ctx *c, const double x[NX_], double r[NX_],
                       ws_state *xd_out, ws_air_data *air)
{
    ws_state st, xd;
    ws_controls u;
    ws_status rc;
    int j;
    /* The thrust may not go negative (ws_derivatives refuses it); the
     * Newton steps keep it >= 0, but a finite-difference probe at T = 0
     * must stay valid too. */
    build(c, x, &st, &u);
    if (st.thrust_N < 0.0)
        st.thrust_N = 0.0;
    rc = ws_derivatives(c->sim, &st, &u, &xd, air);
    if (rc != WS_OK)
        return rc;
    for (j = 0; j < 3; j++) {
        r[j] = xd.vel_air_body_mps[j];
        r[3 + j] = xd.omega_body_radps[j];
    }
    if (xd_out)
        *xd_out = xd;
    return ws__all_finite(r, NX_) ? WS_OK : WS_E_NONFINITE;
}

static double norm(const double *v, int n)
{
    double s = 0.0;
    int i;
    for (i = 0; i < n; i++)
        s += v[i] * v[i];
    return sqrt(s);
}

/* Solve A dx = b (A n x n row-major, destroyed) by Gaussian elimination
 * with partial pivoting.  Returns the column of a vanishing pivot, or -1. */
static int solve(double *A, double *b, int n)
{
    int i, j, k, p;
    double amax = 0.0;
    for (i = 0; i < n * n; i++)
        if (fabs(A[i]) > amax)
            amax = fabs(A[i]);
    for (k = 0; k < n; k++) {
        p = k;
        for (i = k + 1; i < n; i++)
            if (fabs(A[i * n + k]) > fabs(A[p * n + k]))
                p = i;
        if (!(fabs(A[p * n + k]) > 1e-13 * amax))
            return k;
        if (p != k) {
            for (j = 0; j < n; j++) {
                double t = A[k * n + j];
                A[k * n + j] = A[p * n + j];
                A[p * n + j] = t;
            }
            {
                double t = b[k];
                b[k] = b[p];
                b[p] = t;
            }
        }
        for (i = k + 1; i < n; i++) {
            double f = A[i * n + k] / A[k * n + k];
            for (j = k; j < n; j++)
                A[i * n + j] -= f * A[k * n + j];
            b[i] -= f * b[k];
        }
    }
    for (k = n - 1; k >= 0; k--) {
        double s = b[k];
        for (j = k + 1; j < n; j++)
            s -= A[k * n + j] * b[j];
        b[k] = s / A[k * n + k];
    }
    return -1;
}

static const char *const UNKNOWN_NAME[NX_] = {
    "alpha", "bank", "thrust", "trim surface", "aileron", "rudder"};

static ws_status check_spec(const ws_trim_spec *s, ws_error *err)
{
    double v[11];
    int i;
    if (s->struct_size != sizeof *s)
        return ws__error(err, WS_E_VERSION, "ws_trim_spec.struct_size %u != "
                         "%u: call ws_trim_spec_init", (unsigned)s->struct_size,
                         (unsigned)sizeof *s);
    v[0] = s->airspeed_mps;
    v[1] = s->gamma_rad;
    v[2] = s->track_rad;
    v[3] = s->fixed_surface_rad;
    v[4] = s->tol;
    for (i = 0; i < 3; i++) {
        v[5 + i] = s->pos_ned_m[i];
        v[8 + i] = s->wind_ned_mps[i];
    }
    if (!ws__all_finite(v, 11))
        return ws__error(err, WS_E_NONFINITE, "ws_trim_spec has a non-finite "
                         "field");
    if (!(s->airspeed_mps > 0.0))
        return ws__error(err, WS_E_RANGE, "trim airspeed %g m/s must be > 0",
                         s->airspeed_mps);
    if (!(fabs(s->gamma_rad) < WS_PI / 3.0))
        return ws__error(err, WS_E_RANGE, "trim flight-path angle %g rad "
                         "outside +-60 deg", s->gamma_rad);
    if (s->trim_surface != WS_TRIM_STABILIZER
        && s->trim_surface != WS_TRIM_ELEVATOR)
        return ws__error(err, WS_E_OPTION, "trim_surface %d unknown",
                         (int)s->trim_surface);
    if (s->max_iter < 1 || !(s->tol > 0.0))
        return ws__error(err, WS_E_RANGE, "trim max_iter %d and tol %g must "
                         "be > 0", (int)s->max_iter, s->tol);
    return WS_OK;
}

/* Step 1: the air-relative path for the spec's inertial path and wind. */
static ws_status air_path(trim_ctx *c, ws_error *err)
{
    const ws_trim_spec *s = c->spec;
    double d[3], va[3], dw = 0.0, ww = 0.0, disc, sp;
    int i;
    d[0] = cos(s->gamma_rad) * cos(s->track_rad);
    d[1] = cos(s->gamma_rad) * sin(s->track_rad);
    d[2] = -sin(s->gamma_rad);
    for (i = 0; i < 3; i++) {
        dw += d[i] * s->wind_ned_mps[i];
        ww += s->wind_ned_mps[i] * s->wind_ned_mps[i];
    }
    disc = dw * dw - ww + s->airspeed_mps * s->airspeed_mps;
    sp = disc >= 0.0 ? dw + sqrt(disc) : -1.0;
    if (!(sp > 0.0))
        return ws__error(err, WS_E_RANGE, "no trim: the wind (%.3g m/s) is "
                         "too strong to fly the path at %.3g m/s airspeed",
                         sqrt(ww), s->airspeed_mps);
    for (i = 0; i < 3; i++) {
        c->ve_ned[i] = sp * d[i];
        va[i] = c->ve_ned[i] - s->wind_ned_mps[i];
    }
    c->V = s->airspeed_mps;
    c->gamma_a = asin(-va[2] / c->V);
    c->chi_a = atan2(va[1], va[0]);
    return WS_OK;
}

/* A starting point from the linear lift, drag and pitch models. */
static void initial_guess(const trim_ctx *c, double rho, double g,
                          double x[NX_])
{
    const ws_aircraft *ac = c->ac;
    const ws_aero_coeffs *k = &ac->aero;
    double qS = 0.5 * rho * c->V * c->V * ac->wing_area_m2;
    double W = ac->mass_kg * g, de, it, a, CL, CD, T, ctl = 0.0, dmom = 0.0;
    int stab = c->spec->trim_surface == WS_TRIM_STABILIZER;
    de = stab ? c->spec->fixed_surface_rad : 0.0;
    it = stab ? 0.0 : c->spec->fixed_surface_rad;
    CL = W * cos(c->gamma_a) / qS;
    a = k->CLa > 0.1 ? (CL - k->CL0 - k->CLde * de - k->CLit * it) / k->CLa
                     : 0.05;
    if (a > 0.3)
        a = 0.3;
    if (a < -0.2)
        a = -0.2;
    CD = k->CD0 + k->CDa * a + k->CDa2 * a * a;
    T = qS * CD + W * sin(c->gamma_a);
    if (T < 0.0)
        T = 0.0;
    dmom = stab ? k->Cmit : k->Cmde;
    if (fabs(dmom) > 1e-9)
        ctl = -(k->Cm0 + k->Cma * a + (stab ? k->Cmde * de : k->Cmit * it)
                + T * cos(ac->thrust_incidence_rad) * ac->thrust_z_m
                      / (qS * ac->chord_m)) / dmom;
    if (ctl > 0.5)
        ctl = 0.5;
    if (ctl < -0.5)
        ctl = -0.5;
    x[0] = a;
    x[1] = 0.0;
    x[2] = T;
    x[3] = ctl;
    x[4] = 0.0;
    x[5] = 0.0;
}

static ws_status newton(trim_ctx *c, double x[NX_], double r[NX_],
                        int32_t *iters, ws_error *err)
{
    const ws_trim_spec *s = c->spec;
    double J[NX_ * NX_], dx[NX_], xt[NX_], rp[NX_], rm[NX_], rt[NX_];
    double h[NX_], nr, nt = 0.0, lam;
    double Tscale = c->ac->mass_kg * 9.80665;
    int it, j, i, piv;
    ws_status rc;

    if ((rc = resid(c, x, r, NULL, NULL)) != WS_OK)
        return ws__error(err, rc, "trim: the equations failed at the "
                         "starting point (%s)", ws_strerror(rc));
    nr = norm(r, NX_);
    for (it = 0; it < s->max_iter && !(nr <= s->tol); it++) {
        h[0] = h[1] = h[3] = h[4] = h[5] = 1e-6;
        h[2] = 1e-6 * Tscale;
        for (j = 0; j < NX_; j++) {
            memcpy(xt, x, sizeof xt);
            xt[j] = x[j] + h[j];
            if ((rc = resid(c, xt, rp, NULL, NULL)) != WS_OK)
                return ws__error(err, rc, "trim: equations failed (%s)",
                                 ws_strerror(rc));
            xt[j] = x[j] - h[j];
            if ((rc = resid(c, xt, rm, NULL, NULL)) != WS_OK)
                return ws__error(err, rc, "trim: equations failed (%s)",
                                 ws_strerror(rc));
            for (i = 0; i < NX_; i++)
                J[i * NX_ + j] = (rp[i] - rm[i]) / (2.0 * h[j]);
        }
        for (i = 0; i < NX_; i++)
            dx[i] = -r[i];
        piv = solve(J, dx, NX_);
        if (piv >= 0)
            return ws__error(err, WS_E_NOCONVERGE, "trim: singular Jacobian "
                             "(no control over the %s unknown; e.g. a trim "
                             "surface with zero pitch power)", UNKNOWN_NAME[piv]);
        /* Damped step: limit the angle changes, keep the thrust >= 0,
         * halve while the residual grows. */
        lam = 1.0;
        for (j = 0; j < NX_; j++)
            if (j != 2 && fabs(dx[j]) * lam > 0.2)
                lam = 0.2 / fabs(dx[j]);
        for (i = 0; i < 30; i++, lam *= 0.5) {
            for (j = 0; j < NX_; j++)
                xt[j] = x[j] + lam * dx[j];
            if (xt[2] < 0.0)
                continue;
            if (resid(c, xt, rt, NULL, NULL) != WS_OK)
                continue;
            nt = norm(rt, NX_);
            if (nt < nr || i == 29)
                break;
        }
        if (i == 30)
            return ws__error(err, WS_E_NOCONVERGE, "trim: no acceptable "
                             "Newton step after %d iterations (residual "
                             "%.3g; the thrust would go negative?)", it, nr);
        memcpy(x, xt, sizeof xt);
        memcpy(r, rt, sizeof rt);
        nr = nt;
    }
    *iters = it;
    if (!(nr <= s->tol))
        return ws__error(err, WS_E_NOCONVERGE, "trim: residual %.3g still "
                         "above tol %.3g after %d iterations", nr, s->tol,
                         (int)s->max_iter);
    return WS_OK;
}

ws_status ws_trim(const ws_aircraft *ac, const ws_sim_config *cfg,
                  const ws_trim_spec *spec, ws_trim_result *out,
                  ws_error *err)
{
    return ws__trim(ac, cfg, spec, out, err, 0);
}

ws_status ws__trim(const ws_aircraft *ac, const ws_sim_config *cfg,
                   const ws_trim_spec *spec, ws_trim_result *out,
                   ws_error *err, int any_thrust)
{
    trim_ctx c;
    ws_wind *wind = NULL;
    ws_sim_config defcfg;
    ws_trim_result res;
    ws_state st, xd;
    ws_controls u;
    ws_air_data air;
    double x[NX_], r[NX_], g, d;
    const ws_aero_coeffs *k;
    int32_t iters = 0;
    ws_status rc;
    int i;

    if (!ac || !spec || !out)
        return ws__error(err, WS_E_NULL, "ws_trim: NULL aircraft, spec or "
                         "result");
    if ((rc = ws_aircraft_check(ac, err)) != WS_OK)
        return rc;
    if ((rc = check_spec(spec, err)) != WS_OK)
        return rc;
    if (!cfg) {
        ws_sim_config_init(&defcfg);
        cfg = &defcfg;
    }
    memset(&c, 0, sizeof c);
    c.ac = ac;
    c.spec = spec;
    if ((rc = air_path(&c, err)) != WS_OK)
        return rc;
    if ((rc = ws_wind_create_constant(spec->wind_ned_mps, &wind, err)) != WS_OK)
        return rc;
    if ((rc = ws_sim_create(cfg, ac, wind, &c.sim, err)) != WS_OK) {
        ws_wind_free(wind);
        return rc;
    }
    g = cfg->gravity_mps2;

    /* density at the trim point, for the starting guess */
    memset(x, 0, sizeof x);
    x[2] = 0.0;
    if ((rc = resid(&c, x, r, NULL, &air)) != WS_OK) {
        const char *m = ws_sim_errmsg(c.sim);
        rc = ws__error(err, rc, "trim: %s", m[0] ? m : ws_strerror(rc));
        goto done;
    }
    initial_guess(&c, air.rho_kgpm3, g > 0.0 ? g : WS_G0, x);
    if ((rc = newton(&c, x, r, &iters, err)) != WS_OK) {
        /* Stuck at zero thrust: the path is too steep for the drag. */
        if (rc == WS_E_NOCONVERGE && x[2] <= 1e-3 * ac->mass_kg * WS_G0)
            rc = ws__error(err, WS_E_RANGE, "no trim: the path needs "
                           "negative thrust (descent too steep for the drag "
                           "at %.3g m/s)", spec->airspeed_mps);
        goto done;
    }

    /* Result, with the kinematics checked against the requested path. */
    memset(&res, 0, sizeof res);
    build(&c, x, &st, &u);
    if ((rc = resid(&c, x, r, &xd, &air)) != WS_OK) {
        const char *m = ws_sim_errmsg(c.sim);
        rc = ws__error(err, rc, "trim: %s", m[0] ? m : ws_strerror(rc));
        goto done;
    }
    /* A trim the engine cannot give is no trim: flying it would start
     * the aircraft off its own limits (the thrust is clamped at once). */
    if (!any_thrust && x[2] > ac->thrust_max_N * (1.0 + 1e-9)) {
        rc = ws__error(err, WS_E_RANGE, "no trim: the path needs %.0f N of "
                       "thrust, above thrust_max %.0f N (airspeed %.3g m/s, "
                       "path angle %.2f deg)", x[2], ac->thrust_max_N,
                       spec->airspeed_mps, spec->gamma_rad * 180.0 / WS_PI);
        goto done;
    }
    if (!any_thrust && x[2] < ac->thrust_min_N * (1.0 - 1e-9)) {
        rc = ws__error(err, WS_E_RANGE, "no trim: the path needs %.0f N of "
                       "thrust, below thrust_min %.0f N (descent too steep "
                       "for idle at %.3g m/s)", x[2], ac->thrust_min_N,
                       spec->airspeed_mps);
        goto done;
    }
    res.state = st;
    res.controls = u;
    res.alpha_rad = x[0];
    res.theta_rad = st.euler_rad[1];
    res.thrust_N = x[2];
    for (i = 0; i < NX_; i++)
        res.residual[i] = r[i];
    res.residual_norm = norm(r, NX_);
    res.iterations = iters;
    d = 0.0;
    for (i = 0; i < 3; i++) {
        double e = xd.pos_ned_m[i] - c.ve_ned[i];
        d += e * e;
        res.wind_ned_mps[i] = spec->wind_ned_mps[i];
    }
    res.path_residual_mps = sqrt(d);
    res.bank_rad = st.euler_rad[0];
    res.psi_rad = st.euler_rad[2];
    res.air_gamma_rad = c.gamma_a;
    res.rho_kgpm3 = air.rho_kgpm3;
    k = &ac->aero;
    {
        double ex = x[0] - k->alpha_star_rad;
        if (ex < 0.0)
            ex = 0.0;
        res.CL = k->CL0 + k->CLa * x[0] + k->CLa2 * ex * ex
                 + k->CLde * u.elevator_rad + k->CLit * u.stabilizer_rad;
        res.CD = k->CD0 + k->CDa * x[0] + k->CDa2 * x[0] * x[0]
                 + k->CDde * fabs(u.elevator_rad);
    }
    *out = res;
    rc = WS_OK;
done:
    ws_sim_free(c.sim);
    ws_wind_free(wind);
    return rc;
}
