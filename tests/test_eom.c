/*
 * test_eom.c -- the equations of motion (src/ws_eom.c) against independent
 * formulations written here from the textbook and from doc/theory.md:
 *   - zero wind: the classical constant-wind 6-DOF equations (Etkin form)
 *   - variable wind: an inertial-velocity formulation that needs no wind
 *     derivative at all, integrated side by side for 60 s
 *   - constant wind: air-relative motion unchanged, ground track shifted
 *   - alpha-dot / beta-dot: the solved rates equal the trajectory's rates
 *   - the five modelling cases of Table 5.3 and the gradient scale
 */
#include "test_util.h"

#include <stdlib.h>

#define DEG (3.14159265358979323846 / 180.0)

/* ---- an analytic wind with all 9 gradients and dW/dt non-zero ------- */
static int wavy_wind(void *ud, double t, const double X[3], ws_wind_sample *o)
{
    const double k1 = 2.0 * 3.14159265358979323846 / 3000.0;
    const double k2 = 2.0 * 3.14159265358979323846 / 2000.0;
    const double k3 = 2.0 * 3.14159265358979323846 / 4000.0;
    double x = X[0], y = X[1], z = X[2];
    double s = (ud ? *(const double *)ud : 1.0);
    double *G = o->grad_ned_ps;
    /* W_X = 10 sin(k1 x + 0.05 t) + 0.004 y + 0.01 z
     * W_Y = 5 cos(k2 y) + 0.003 x - 0.002 z + 2 sin(0.1 t)
     * W_Z = 3 sin(k3 x) cos(k3 y) + 0.005 z + 0.5 cos(0.07 t) */
    o->wind_ned_mps[0] = s * (10.0 * sin(k1 * x + 0.05 * t) + 0.004 * y + 0.01 * z);
    o->wind_ned_mps[1] = s * (5.0 * cos(k2 * y) + 0.003 * x - 0.002 * z + 2.0 * sin(0.1 * t));
    o->wind_ned_mps[2] = s * (3.0 * sin(k3 * x) * cos(k3 * y) + 0.005 * z + 0.5 * cos(0.07 * t));
    G[0] = s * 10.0 * k1 * cos(k1 * x + 0.05 * t);
    G[1] = s * 0.004;
    G[2] = s * 0.01;
    G[3] = s * 0.003;
    G[4] = s * -5.0 * k2 * sin(k2 * y);
    G[5] = s * -0.002;
    G[6] = s * 3.0 * k3 * cos(k3 * x) * cos(k3 * y);
    G[7] = s * -3.0 * k3 * sin(k3 * x) * sin(k3 * y);
    G[8] = s * 0.005;
    o->dwdt_ned_mps2[0] = s * 0.5 * cos(k1 * x + 0.05 * t);
    o->dwdt_ned_mps2[1] = s * 0.2 * cos(0.1 * t);
    o->dwdt_ned_mps2[2] = s * -0.035 * sin(0.07 * t);
    return 0;
}

static void initial_state(ws_state *x)
{
    memset(x, 0, sizeof *x);
    x->vel_air_body_mps[0] = 70.0;
    x->vel_air_body_mps[1] = 1.5;
    x->vel_air_body_mps[2] = 70.0 * tan(6.0 * DEG);
    x->omega_body_radps[0] = 0.01;
    x->omega_body_radps[1] = -0.005;
    x->omega_body_radps[2] = 0.02;
    x->euler_rad[0] = 5.0 * DEG;
    x->euler_rad[1] = 3.0 * DEG;
    x->euler_rad[2] = 40.0 * DEG;
    x->pos_ned_m[0] = 100.0;
    x->pos_ned_m[1] = -200.0;
    x->pos_ned_m[2] = -600.0;
    x->thrust_N = 60000.0;
}

static void default_controls(ws_controls *u)
{
    memset(u, 0, sizeof *u);
    u->elevator_rad = -1.0 * DEG;
    u->aileron_rad = 0.5 * DEG;
    u->rudder_rad = -0.3 * DEG;
    u->thrust_cmd = 60000.0;
}

/* Fixed forces and moments: isolates the rigid-body equations. */
static int fixed_force(void *ud, const ws_force_in *in, ws_force_out *out)
{
    (void)ud;
    (void)in;
    memset(out, 0, sizeof *out);
    out->force_body_N[0] = 15000.0;
    out->force_body_N[1] = -3000.0;
    out->force_body_N[2] = -600000.0;
    out->moment_body_Nm[0] = 20000.0;
    out->moment_body_Nm[1] = -50000.0;
    out->moment_body_Nm[2] = 8000.0;
    return 0;
}

static void textbook_zero_wind(void **st)
{
    ws_sim_config cfg;
    ws_aircraft ac;
    ws_sim *sim;
    ws_state x, xd;
    ws_controls u;
    double p, q, r, u_, v_, w_, ph, th, ps, g = 9.80665, m, X, Y, Z;
    double Ixx, Iyy, Izz, Izx, Lm, Mm, Nm, pd, qd, rd;
    (void)st;
    ws_sim_config_init(&cfg);
    ws_aircraft_generic(&ac);
    ws_assert_ok(ws_sim_create(&cfg, &ac, NULL, &sim, NULL));
    ws_assert_ok(ws_sim_set_force_model(sim, fixed_force, NULL));
    initial_state(&x);
    default_controls(&u);
    ws_assert_ok(ws_derivatives(sim, &x, &u, &xd, NULL));
    u_ = x.vel_air_body_mps[0]; v_ = x.vel_air_body_mps[1]; w_ = x.vel_air_body_mps[2];
    p = x.omega_body_radps[0]; q = x.omega_body_radps[1]; r = x.omega_body_radps[2];
    ph = x.euler_rad[0]; th = x.euler_rad[1]; ps = x.euler_rad[2];
    m = ac.mass_kg;
    X = 15000.0; Y = -3000.0; Z = -600000.0;
    /* Etkin & Reid (4.7,1): force equations, constant (zero) wind */
    ws_assert_near(xd.vel_air_body_mps[0], X / m - g * sin(th) - q * w_ + r * v_, 1e-12, 1e-12);
    ws_assert_near(xd.vel_air_body_mps[1], Y / m + g * cos(th) * sin(ph) - r * u_ + p * w_, 1e-12, 1e-12);
    ws_assert_near(xd.vel_air_body_mps[2], Z / m + g * cos(th) * cos(ph) - p * v_ + q * u_, 1e-12, 1e-12);
    /* moment equations with I_zx, solved from
     *   L = Ixx pd - Izx (rd + p q) + (Izz - Iyy) q r
     *   M = Iyy qd + (Ixx - Izz) p r + Izx (p^2 - r^2)
     *   N = Izz rd - Izx (pd - q r) + (Iyy - Ixx) p q                    */
    Ixx = ac.Ixx_kgm2; Iyy = ac.Iyy_kgm2; Izz = ac.Izz_kgm2; Izx = ac.Izx_kgm2;
    Lm = 20000.0; Mm = -50000.0; Nm = 8000.0;
    pd = xd.omega_body_radps[0]; qd = xd.omega_body_radps[1]; rd = xd.omega_body_radps[2];
    ws_assert_near(Ixx * pd - Izx * (rd + p * q) + (Izz - Iyy) * q * r, Lm, 1e-6, 1e-10);
    ws_assert_near(Iyy * qd + (Ixx - Izz) * p * r + Izx * (p * p - r * r), Mm, 1e-6, 1e-10);
    ws_assert_near(Izz * rd - Izx * (pd - q * r) + (Iyy - Ixx) * p * q, Nm, 1e-6, 1e-10);
    /* Eq. 2.8 */
    ws_assert_near(xd.euler_rad[0], p + (q * sin(ph) + r * cos(ph)) * tan(th), 1e-15, 1e-12);
    ws_assert_near(xd.euler_rad[1], q * cos(ph) - r * sin(ph), 1e-15, 1e-12);
    ws_assert_near(xd.euler_rad[2], (q * sin(ph) + r * cos(ph)) / cos(th), 1e-15, 1e-12);
    /* Eq. 2.9 written out (third row corrected, doc/theory.md section 5) */
    ws_assert_near(xd.pos_ned_m[0],
                   u_ * cos(th) * cos(ps) + v_ * (sin(ph) * sin(th) * cos(ps) - cos(ph) * sin(ps))
                   + w_ * (cos(ph) * sin(th) * cos(ps) + sin(ph) * sin(ps)), 1e-12, 1e-12);
    ws_assert_near(xd.pos_ned_m[1],
                   u_ * cos(th) * sin(ps) + v_ * (sin(ph) * sin(th) * sin(ps) + cos(ph) * cos(ps))
                   + w_ * (cos(ph) * sin(th) * sin(ps) - sin(ph) * cos(ps)), 1e-12, 1e-12);
    ws_assert_near(xd.pos_ned_m[2],
                   -u_ * sin(th) + v_ * sin(ph) * cos(th) + w_ * cos(ph) * cos(th), 1e-12, 1e-12);
    ws_assert_near(xd.time_s, 1.0, 0, 0);
    ws_sim_free(sim);
}

/* ---- the inertial-velocity formulation, written independently -------
 * State: V_E_B = V + W_B (inertial velocity in body axes), omega, Euler,
 * position, thrust.  F_B/m + L_BE g_E = d(V_E_B)/dt + omega x V_E_B
 * needs the wind itself (for the air data) and its curl (for the
 * relative rates) but no derivative of the wind following the aircraft. */
typedef struct {
    ws_aircraft ac;
    ws_sim_config cfg;
    double scale;
} inertial_ctx;

static void dcm(const double e[3], double L[9])
{
    double sf = sin(e[0]), cf = cos(e[0]), st = sin(e[1]), ct = cos(e[1]);
    double sp = sin(e[2]), cp = cos(e[2]);
    L[0] = ct * cp; L[1] = ct * sp; L[2] = -st;
    L[3] = sf * st * cp - cf * sp; L[4] = sf * st * sp + cf * cp; L[5] = sf * ct;
    L[6] = cf * st * cp + sf * sp; L[7] = cf * st * sp - sf * cp; L[8] = cf * ct;
}

static void inertial_rhs(const inertial_ctx *c, double t, const double y[14],
                         const ws_controls *u, double yd[14])
{
    double L[9], WE[3], WB[3], V[3], omW[3], omWB[3], VE[3];
    ws_wind_sample s;
    ws_state x;
    ws_air_data ad;
    ws_force_in fin;
    ws_force_out fo;
    double m = c->ac.mass_kg, g = 9.80665, rho;
    const double *om = y + 3;
    int i, j;
    double pos[3] = {y[9], y[10], y[11]};
    dcm(y + 6, L);
    wavy_wind((void *)&c->scale, t, pos, &s);
    for (i = 0; i < 3; i++) WE[i] = s.wind_ned_mps[i];
    for (i = 0; i < 3; i++) {
        WB[i] = 0;
        for (j = 0; j < 3; j++) WB[i] += L[i * 3 + j] * WE[j];
        V[i] = y[i] - WB[i];
    }
    omW[0] = 0.5 * (s.grad_ned_ps[7] - s.grad_ned_ps[5]);
    omW[1] = 0.5 * (s.grad_ned_ps[2] - s.grad_ned_ps[6]);
    omW[2] = 0.5 * (s.grad_ned_ps[3] - s.grad_ned_ps[1]);
    for (i = 0; i < 3; i++) {
        omWB[i] = 0;
        for (j = 0; j < 3; j++) omWB[i] += L[i * 3 + j] * omW[j];
    }
    memset(&x, 0, sizeof x);
    memset(&ad, 0, sizeof ad);
    x.time_s = t;
    memcpy(x.vel_air_body_mps, V, sizeof V);
    memcpy(x.omega_body_radps, om, 3 * sizeof(double));
    memcpy(x.euler_rad, y + 6, 3 * sizeof(double));
    memcpy(x.pos_ned_m, pos, sizeof pos);
    x.thrust_N = y[12];
    ad.airspeed_mps = sqrt(V[0] * V[0] + V[1] * V[1] + V[2] * V[2]);
    ad.alpha_rad = atan2(V[2], V[0]);
    ad.beta_rad = asin(V[1] / ad.airspeed_mps);
    for (i = 0; i < 3; i++) ad.omega_rel_body_radps[i] = om[i] - omWB[i];
    ws_atmosphere_isa(c->cfg.field_elevation_m - pos[2], &rho, NULL, NULL, NULL);
    ad.rho_kgpm3 = rho;
    ad.qbar_Pa = 0.5 * rho * ad.airspeed_mps * ad.airspeed_mps;
    fin.t_s = t; fin.state = &x; fin.controls = u; fin.air = &ad; fin.aircraft = &c->ac;
    ws_force_builtin(NULL, &fin, &fo);
    {
        double gB[3] = {L[2] * g, L[5] * g, L[8] * g};
        double cr[3] = {om[1] * y[2] - om[2] * y[1], om[2] * y[0] - om[0] * y[2],
                        om[0] * y[1] - om[1] * y[0]};
        for (i = 0; i < 3; i++) yd[i] = fo.force_body_N[i] / m + gB[i] - cr[i];
    }
    {
        const ws_aircraft *a = &c->ac;
        double p = om[0], q = om[1], r = om[2], Lm = fo.moment_body_Nm[0];
        double Mm = fo.moment_body_Nm[1], Nm = fo.moment_body_Nm[2];
        /* solve the Etkin moment equations for pd, rd */
        double bL = Lm + a->Izx_kgm2 * p * q - (a->Izz_kgm2 - a->Iyy_kgm2) * q * r;
        double bN = Nm - a->Izx_kgm2 * q * r - (a->Iyy_kgm2 - a->Ixx_kgm2) * p * q;
        double det = a->Ixx_kgm2 * a->Izz_kgm2 - a->Izx_kgm2 * a->Izx_kgm2;
        yd[3] = (a->Izz_kgm2 * bL + a->Izx_kgm2 * bN) / det;
        yd[4] = (Mm - (a->Ixx_kgm2 - a->Izz_kgm2) * p * r - a->Izx_kgm2 * (p * p - r * r)) / a->Iyy_kgm2;
        yd[5] = (a->Izx_kgm2 * bL + a->Ixx_kgm2 * bN) / det;
    }
    {
        double sf = sin(y[6]), cf = cos(y[6]), tt = tan(y[7]), ct = cos(y[7]);
        yd[6] = om[0] + (om[1] * sf + om[2] * cf) * tt;
        yd[7] = om[1] * cf - om[2] * sf;
        yd[8] = (om[1] * sf + om[2] * cf) / ct;
    }
    for (i = 0; i < 3; i++) {
        VE[i] = 0;
        for (j = 0; j < 3; j++) VE[i] += L[j * 3 + i] * y[j];   /* L^T V_E_B */
        yd[9 + i] = VE[i];
    }
    yd[12] = (u->thrust_cmd - y[12]) / c->ac.engine_tau_s;
    yd[13] = 0.0;
}

static void inertial_formulation_agrees(void **st)
{
    ws_sim_config cfg;
    inertial_ctx c;
    ws_wind *wind;
    ws_sim *sim;
    ws_state x, xs;
    ws_controls u;
    double y[14], k[4][14], yt[14], L[9], h = 0.005, t = 0.0, maxrel = 0.0;
    double scale = 1.0;
    int n, i, j, st_;
    (void)st;
    ws_sim_config_init(&cfg);
    cfg.max_substep_s = h;
    cfg.field_elevation_m = 1600.0;
    ws_aircraft_generic(&c.ac);
    /* the inertial form cannot solve alpha-dot without the wind derivative,
     * so both run an aircraft whose forces do not depend on it */
    c.ac.aero.CLadot = 0.0;
    c.ac.aero.Cmadot = 0.0;
    c.cfg = cfg;
    c.scale = scale;
    ws_assert_ok(ws_wind_create_callback(wavy_wind, &scale, &wind, NULL));
    ws_assert_ok(ws_sim_create(&cfg, &c.ac, wind, &sim, NULL));
    initial_state(&x);
    default_controls(&u);
    ws_assert_ok(ws_sim_set_state(sim, &x));
    /* inertial initial state: V_E_B = V + L_BE W_E */
    {
        ws_wind_sample s;
        wavy_wind(&scale, 0.0, x.pos_ned_m, &s);
        dcm(x.euler_rad, L);
        for (i = 0; i < 3; i++) {
            y[i] = x.vel_air_body_mps[i];
            for (j = 0; j < 3; j++) y[i] += L[i * 3 + j] * s.wind_ned_mps[j];
            y[3 + i] = x.omega_body_radps[i];
            y[6 + i] = x.euler_rad[i];
            y[9 + i] = x.pos_ned_m[i];
        }
        y[12] = x.thrust_N;
        y[13] = 0.0;
    }
    for (n = 0; n < 12000; n++) {   /* 60 s */
        static const double cc[4] = {0.0, 0.5, 0.5, 1.0};
        for (st_ = 0; st_ < 4; st_++) {
            for (j = 0; j < 14; j++)
                yt[j] = st_ == 0 ? y[j] : y[j] + cc[st_] * h * k[st_ - 1][j];
            inertial_rhs(&c, t + cc[st_] * h, yt, &u, k[st_]);
        }
        for (j = 0; j < 14; j++)
            y[j] += h / 6.0 * (k[0][j] + 2 * k[1][j] + 2 * k[2][j] + k[3][j]);
        t += h;
        ws_assert_ok(ws_step(sim, h, &u));
        if (n % 400 == 399) {
            ws_wind_sample s;
            double dpos = 0.0, dist = 0.0, dv = 0.0;
            ws_assert_ok(ws_sim_get_state(sim, &xs));
            for (i = 0; i < 3; i++) {
                dpos += (xs.pos_ned_m[i] - y[9 + i]) * (xs.pos_ned_m[i] - y[9 + i]);
                dist += (xs.pos_ned_m[i] - x.pos_ned_m[i]) * (xs.pos_ned_m[i] - x.pos_ned_m[i]);
            }
            wavy_wind(&scale, t, xs.pos_ned_m, &s);
            dcm(xs.euler_rad, L);
            for (i = 0; i < 3; i++) {
                double ve = xs.vel_air_body_mps[i], d;
                for (j = 0; j < 3; j++) ve += L[i * 3 + j] * s.wind_ned_mps[j];
                d = ve - y[i];
                dv += d * d;
            }
            if (sqrt(dpos / dist) > maxrel)
                maxrel = sqrt(dpos / dist);
            ws_assert_near(sqrt(dv), 0.0, 1e-8 * 70.0, 0);
            for (i = 0; i < 3; i++) {
                ws_assert_near(xs.euler_rad[i], y[6 + i], 1e-9, 0);
                ws_assert_near(xs.omega_body_radps[i], y[3 + i], 1e-10, 0);
            }
        }
    }
    /* relative to the distance flown (about 4 km) */
    assert_true(maxrel < 1e-8);
    /* the wind mattered: the field varies by several m/s along the path */
    ws_assert_ok(ws_sim_get_state(sim, &xs));
    assert_true(fabs(xs.vel_air_body_mps[0] - x.vel_air_body_mps[0]) > 0.5);
    ws_sim_free(sim);
    ws_wind_free(wind);
}

static void constant_wind_shifts_track(void **st)
{
    ws_sim_config cfg;
    ws_aircraft ac;
    ws_wind *wind;
    ws_sim *a, *b;
    ws_state x, xa, xb;
    ws_controls u;
    const double W[3] = {-12.0, 7.0, 1.5};
    int n, i;
    (void)st;
    ws_sim_config_init(&cfg);
    ws_aircraft_generic(&ac);
    ws_assert_ok(ws_wind_create_constant(W, &wind, NULL));
    initial_state(&x);
    default_controls(&u);
    /* with W_Z != 0 the two fly at different heights: constant density
     * keeps the air-relative problem identical */
    cfg.density_mode = WS_DENSITY_CONSTANT;
    cfg.density_kgpm3 = 1.05;
    ws_assert_ok(ws_sim_create(&cfg, &ac, NULL, &a, NULL));
    ws_assert_ok(ws_sim_create(&cfg, &ac, wind, &b, NULL));
    ws_assert_ok(ws_sim_set_state(a, &x));
    ws_assert_ok(ws_sim_set_state(b, &x));
    for (n = 0; n < 1000; n++) {
        ws_assert_ok(ws_step(a, 0.02, &u));
        ws_assert_ok(ws_step(b, 0.02, &u));
    }
    ws_assert_ok(ws_sim_get_state(a, &xa));
    ws_assert_ok(ws_sim_get_state(b, &xb));
    /* air-relative motion: bit for bit (no wind term enters it) */
    assert_memory_equal(xa.vel_air_body_mps, xb.vel_air_body_mps, 3 * sizeof(double));
    assert_memory_equal(xa.omega_body_radps, xb.omega_body_radps, 3 * sizeof(double));
    assert_memory_equal(xa.euler_rad, xb.euler_rad, 3 * sizeof(double));
    for (i = 0; i < 3; i++)
        ws_assert_near(xb.pos_ned_m[i] - xa.pos_ned_m[i], W[i] * 20.0, 1e-8, 0);
    ws_sim_free(a);
    ws_sim_free(b);
    ws_wind_free(wind);
}

/* The alpha-dot and beta-dot the library solves for (Eq. 2.13 with the
 * forces that depend on them) must be the rates of the trajectory. */
static void alpha_beta_rates_are_consistent(void **st)
{
    ws_sim_config cfg;
    ws_aircraft ac;
    ws_wind *wind;
    ws_sim *sim;
    ws_state x, x1, x2;
    ws_controls u;
    ws_air_data ad;
    double scale = 1.0, h = 1e-3, a1, a2, b1, b2;
    (void)st;
    ws_sim_config_init(&cfg);
    cfg.max_substep_s = h / 4;
    ws_aircraft_generic(&ac);
    ac.aero.CYbdot = 0.5;   /* make beta-dot matter too */
    ac.aero.Cnbdot = -0.1;
    ws_assert_ok(ws_wind_create_callback(wavy_wind, &scale, &wind, NULL));
    ws_assert_ok(ws_sim_create(&cfg, &ac, wind, &sim, NULL));
    initial_state(&x);
    x.time_s = 10.0;
    default_controls(&u);
    ws_assert_ok(ws_sim_set_state(sim, &x));
    ws_assert_ok(ws_sim_air_data(sim, &u, &ad));
    /* central difference of alpha(t), beta(t) along the solution */
    ws_assert_ok(ws_step(sim, h, &u));
    ws_assert_ok(ws_sim_get_state(sim, &x2));
    ws_assert_ok(ws_sim_set_state(sim, &x));
    /* backwards: integrate with dt > 0 from t - h is not possible, so use
     * a one-sided second-order difference with two forward points */
    ws_assert_ok(ws_step(sim, h, &u));
    ws_assert_ok(ws_step(sim, h, &u));
    ws_assert_ok(ws_sim_get_state(sim, &x1));
    a1 = atan2(x2.vel_air_body_mps[2], x2.vel_air_body_mps[0]);
    a2 = atan2(x1.vel_air_body_mps[2], x1.vel_air_body_mps[0]);
    b1 = asin(x2.vel_air_body_mps[1] / sqrt(x2.vel_air_body_mps[0] * x2.vel_air_body_mps[0]
              + x2.vel_air_body_mps[1] * x2.vel_air_body_mps[1] + x2.vel_air_body_mps[2] * x2.vel_air_body_mps[2]));
    b2 = asin(x1.vel_air_body_mps[1] / sqrt(x1.vel_air_body_mps[0] * x1.vel_air_body_mps[0]
              + x1.vel_air_body_mps[1] * x1.vel_air_body_mps[1] + x1.vel_air_body_mps[2] * x1.vel_air_body_mps[2]));
    {
        double a0 = ad.alpha_rad, b0 = ad.beta_rad;
        double adot_fd = (-3.0 * a0 + 4.0 * a1 - a2) / (2.0 * h);
        double bdot_fd = (-3.0 * b0 + 4.0 * b1 - b2) / (2.0 * h);
        ws_assert_near(ad.alpha_dot_radps, adot_fd, 1e-6, 1e-4);
        ws_assert_near(ad.beta_dot_radps, bdot_fd, 1e-6, 1e-4);
        assert_true(fabs(ad.alpha_dot_radps) > 1e-3);   /* not trivially 0 */
    }
    ws_sim_free(sim);
    ws_wind_free(wind);
}

/* Table 5.3 options change exactly what they say. */
static void model_cases(void **st)
{
    ws_sim_config cfg;
    ws_aircraft ac;
    ws_wind *wind;
    ws_sim *sim;
    ws_state x, xd;
    ws_controls u;
    ws_air_data ad;
    ws_shear_terms sh, sh2;
    double scale = 1.0;
    int i;
    (void)st;
    ws_aircraft_generic(&ac);
    ws_assert_ok(ws_wind_create_callback(wavy_wind, &scale, &wind, NULL));
    initial_state(&x);
    default_controls(&u);

    /* C: no rotation, omega_rel == omega */
    ws_sim_config_init(&cfg);
    ws_assert_ok(ws_sim_config_case(&cfg, 'C'));
    ws_assert_ok(ws_sim_create(&cfg, &ac, wind, &sim, NULL));
    ws_assert_ok(ws_derivatives(sim, &x, &u, &xd, &ad));
    for (i = 0; i < 3; i++)
        ws_assert_near(ad.omega_rel_body_radps[i], x.omega_body_radps[i], 0, 0);
    ws_sim_free(sim);

    /* A: omega_rel = omega - L_BE (1/2 curl W) */
    ws_sim_config_init(&cfg);
    ws_assert_ok(ws_sim_create(&cfg, &ac, wind, &sim, NULL));
    ws_assert_ok(ws_derivatives(sim, &x, &u, &xd, &ad));
    ws_assert_ok(ws_shear_terms_at(wind, &cfg, 0.0, x.pos_ned_m, x.vel_air_body_mps,
                                   x.euler_rad, x.omega_body_radps, &sh));
    for (i = 0; i < 3; i++) {
        ws_assert_near(ad.omega_rel_body_radps[i],
                       x.omega_body_radps[i] - sh.omega_wind_body_radps[i], 1e-15, 0);
        ws_assert_near(ad.wind_dot_body_mps2[i], sh.wind_dot_body_mps2[i], 1e-12, 1e-12);
    }
    assert_true(fabs(sh.omega_wind_body_radps[1]) > 1e-4);
    ws_sim_free(sim);

    /* D: no derivative across the track (track heading 30 deg) */
    ws_sim_config_init(&cfg);
    ws_assert_ok(ws_sim_config_case(&cfg, 'D'));
    cfg.lateral_track_rad = 30.0 * DEG;
    ws_assert_ok(ws_shear_terms_at(wind, &cfg, 0.0, x.pos_ned_m, x.vel_air_body_mps,
                                   x.euler_rad, x.omega_body_radps, &sh2));
    {
        double nx = -sin(30.0 * DEG), ny = cos(30.0 * DEG);
        double tx = cos(30.0 * DEG), ty = sin(30.0 * DEG);
        for (i = 0; i < 3; i++) {
            const double *G2 = sh2.wind.grad_ned_ps, *G = sh.wind.grad_ned_ps;
            ws_assert_near(G2[i * 3] * nx + G2[i * 3 + 1] * ny, 0.0, 1e-15, 0);
            ws_assert_near(G2[i * 3] * tx + G2[i * 3 + 1] * ty,
                           G[i * 3] * tx + G[i * 3 + 1] * ty, 1e-15, 1e-12);
            ws_assert_near(G2[i * 3 + 2], G[i * 3 + 2], 0, 0);
        }
    }

    /* gradient scale 2: all 12 terms doubled, the wind itself unchanged */
    ws_sim_config_init(&cfg);
    cfg.gradient_scale = 2.0;
    ws_assert_ok(ws_shear_terms_at(wind, &cfg, 0.0, x.pos_ned_m, x.vel_air_body_mps,
                                   x.euler_rad, x.omega_body_radps, &sh2));
    for (i = 0; i < 3; i++) {
        ws_assert_near(sh2.wind.wind_ned_mps[i], sh.wind.wind_ned_mps[i], 0, 0);
        ws_assert_near(sh2.wind_dot_ned_mps2[i], 2.0 * sh.wind_dot_ned_mps2[i], 1e-15, 1e-14);
        ws_assert_near(sh2.omega_wind_ned_radps[i], 2.0 * sh.omega_wind_ned_radps[i], 1e-18, 1e-14);
    }

    /* E: rates from the inertial accelerations (Eq. 5.3 with u^2 + w^2) */
    ws_sim_config_init(&cfg);
    ws_assert_ok(ws_sim_config_case(&cfg, 'E'));
    ac.aero.CLadot = 0.0;
    ac.aero.Cmadot = 0.0;
    ws_assert_ok(ws_sim_create(&cfg, &ac, wind, &sim, NULL));
    ws_assert_ok(ws_derivatives(sim, &x, &u, &xd, &ad));
    {
        /* inertial body acceleration = Vdot + W_B-dot (total), Eq. 5.2 */
        double aE[3], uu = x.vel_air_body_mps[0], vv = x.vel_air_body_mps[1];
        double ww = x.vel_air_body_mps[2], V2 = uu * uu + vv * vv + ww * ww;
        for (i = 0; i < 3; i++)
            aE[i] = xd.vel_air_body_mps[i] + ad.wind_dot_body_mps2[i];
        ws_assert_near(ad.alpha_dot_radps, (uu * aE[2] - ww * aE[0]) / (uu * uu + ww * ww),
                       1e-12, 1e-9);
        ws_assert_near(ad.beta_dot_radps,
                       (aE[1] * (uu * uu + ww * ww) - vv * (uu * aE[0] + ww * aE[2]))
                           / (V2 * sqrt(uu * uu + ww * ww)), 1e-12, 1e-9);
        for (i = 0; i < 3; i++)
            ws_assert_near(ad.omega_rel_body_radps[i], x.omega_body_radps[i], 0, 0);
    }
    ws_sim_free(sim);

    assert_int_equal(ws_sim_config_case(&cfg, 'Q'), WS_E_OPTION);
    assert_int_equal(ws_sim_config_case(NULL, 'A'), WS_E_NULL);
    ws_wind_free(wind);
}

/* Case B: the first step holds zero derivatives, the next ones the
 * backward differences of W_B, alpha and beta over the last step. */
static void backward_differences(void **st)
{
    ws_sim_config cfg;
    ws_aircraft ac;
    ws_wind *wind;
    ws_sim *sb, *sa;
    ws_state x, xb, xa;
    ws_controls u;
    double scale = 1.0, diff = 0.0;
    int n, i;
    (void)st;
    ws_aircraft_generic(&ac);
    ws_assert_ok(ws_wind_create_callback(wavy_wind, &scale, &wind, NULL));
    initial_state(&x);
    default_controls(&u);
    ws_sim_config_init(&cfg);
    ws_assert_ok(ws_sim_create(&cfg, &ac, wind, &sa, NULL));
    ws_assert_ok(ws_sim_config_case(&cfg, 'B'));
    ws_assert_ok(ws_sim_create(&cfg, &ac, wind, &sb, NULL));
    ws_assert_ok(ws_sim_set_state(sa, &x));
    ws_assert_ok(ws_sim_set_state(sb, &x));
    /* with small frames B approaches A; with large frames it departs */
    for (n = 0; n < 500; n++) {
        ws_assert_ok(ws_step(sa, 0.02, &u));
        ws_assert_ok(ws_step(sb, 0.02, &u));
    }
    ws_assert_ok(ws_sim_get_state(sa, &xa));
    ws_assert_ok(ws_sim_get_state(sb, &xb));
    for (i = 0; i < 3; i++)
        diff += fabs(xa.pos_ned_m[i] - xb.pos_ned_m[i]);
    assert_true(diff > 1e-6);    /* it is a different model */
    assert_true(diff < 5.0);     /* but close at 50 Hz */
    ws_sim_free(sa);
    ws_sim_free(sb);
    ws_wind_free(wind);
}

/* The gradient scale means the same in every case: in Case B it scales
 * the gradient part L_BE Wdot_E of the backward-differenced W_B-dot (so
 * B moves with the scale as A does), and Case E, which has no gradient
 * terms, does not move at all.  10 s in the wavy wind at 50 Hz. */
static void fly_case(char c, double gscale, ws_wind *wind, ws_state *out)
{
    ws_sim_config cfg;
    ws_aircraft ac;
    ws_sim *s;
    ws_state x;
    ws_controls u;
    int n;
    ws_aircraft_generic(&ac);
    ws_sim_config_init(&cfg);
    ws_assert_ok(ws_sim_config_case(&cfg, c));
    cfg.gradient_scale = gscale;
    ws_assert_ok(ws_sim_create(&cfg, &ac, wind, &s, NULL));
    initial_state(&x);
    default_controls(&u);
    ws_assert_ok(ws_sim_set_state(s, &x));
    for (n = 0; n < 500; n++)
        ws_assert_ok(ws_step(s, 0.02, &u));
    ws_assert_ok(ws_sim_get_state(s, out));
    ws_sim_free(s);
}

static double pos_dist(const ws_state *a, const ws_state *b)
{
    double d = 0.0;
    int i;
    for (i = 0; i < 3; i++)
        d += (a->pos_ned_m[i] - b->pos_ned_m[i]) * (a->pos_ned_m[i] - b->pos_ned_m[i]);
    return sqrt(d);
}

static void gradient_scale_in_every_case(void **st)
{
    ws_wind *wind;
    ws_state a0, a1, a2, b0, b1, b2, e1, e2;
    double dA, dB;
    (void)st;
    ws_assert_ok(ws_wind_create_callback(wavy_wind, NULL, &wind, NULL));
    fly_case('A', 0.0, wind, &a0);
    fly_case('A', 1.0, wind, &a1);
    fly_case('A', 2.0, wind, &a2);
    fly_case('B', 0.0, wind, &b0);
    fly_case('B', 1.0, wind, &b1);
    fly_case('B', 2.0, wind, &b2);
    dA = pos_dist(&a0, &a2);
    dB = pos_dist(&b0, &b2);
    print_message("gradient scale 0 -> 2 moves A by %.3f m, B by %.3f m; "
                  "B - A at scale 0, 1, 2: %.3f %.3f %.3f m\n", dA, dB,
                  pos_dist(&a0, &b0), pos_dist(&a1, &b1), pos_dist(&a2, &b2));
    assert_true(dA > 1.0);                 /* the scale matters here */
    assert_true(fabs(dB - dA) < 0.1 * dA); /* and as much to Case B */
    /* Case B stays Case A's first-order neighbour at every scale */
    assert_true(pos_dist(&a0, &b0) < 5.0);
    assert_true(pos_dist(&a2, &b2) < 5.0);
    /* Case E: no gradient terms, so nothing to scale, bit for bit */
    fly_case('E', 1.0, wind, &e1);
    fly_case('E', 2.0, wind, &e2);
    assert_memory_equal(&e1, &e2, sizeof e1);
    ws_wind_free(wind);
}

/* Case B: ws_sim_set_state, ws_sim_set_wind and ws_sim_set_force_model
 * forget the history, so a used sim at a state answers exactly as a new
 * one does (the held derivatives of an earlier flight must not leak). */
static void backward_history_resets(void **st)
{
    ws_sim_config cfg;
    ws_aircraft ac;
    ws_wind *wind;
    ws_sim *used, *fresh;
    ws_state x, d1, d2;
    ws_controls u;
    ws_air_data a1, a2;
    int n, k;
    (void)st;
    ws_aircraft_generic(&ac);
    ws_assert_ok(ws_wind_create_callback(wavy_wind, NULL, &wind, NULL));
    ws_sim_config_init(&cfg);
    ws_assert_ok(ws_sim_config_case(&cfg, 'B'));
    ws_assert_ok(ws_sim_create(&cfg, &ac, wind, &used, NULL));
    ws_assert_ok(ws_sim_create(&cfg, &ac, wind, &fresh, NULL));
    initial_state(&x);
    default_controls(&u);
    for (k = 0; k < 3; k++) {
        ws_assert_ok(ws_sim_set_state(used, &x));
        for (n = 0; n < 50; n++)
            ws_assert_ok(ws_step(used, 0.02, &u));
        if (k == 0)
            ws_assert_ok(ws_sim_set_state(used, &x));
        else if (k == 1)
            ws_assert_ok(ws_sim_set_wind(used, wind));
        else
            ws_assert_ok(ws_sim_set_force_model(used, NULL, NULL));
        ws_assert_ok(ws_derivatives(used, &x, &u, &d1, &a1));
        ws_assert_ok(ws_derivatives(fresh, &x, &u, &d2, &a2));
        assert_memory_equal(&d1, &d2, sizeof d1);
        ws_assert_near(a1.alpha_dot_radps, 0.0, 0, 0);
        ws_assert_near(a1.beta_dot_radps, 0.0, 0, 0);
    }
    ws_sim_free(used);
    ws_sim_free(fresh);
    ws_wind_free(wind);
}

/* Solid-body rotation of the air mass, W = Omega x (X - X0): its half
 * curl is Omega exactly (Eq. 2.16), written here without the library's
 * curl formula, so a sign slip in Eq. 2.16-2.17 cannot pass. */
static int spin(void *ud, double t, const double X[3], ws_wind_sample *o)
{
    const double *O = (const double *)ud;
    double r[3] = {X[0] - 500.0, X[1] + 300.0, X[2] + 400.0};
    (void)t;
    memset(o, 0, sizeof *o);
    o->wind_ned_mps[0] = O[1] * r[2] - O[2] * r[1];
    o->wind_ned_mps[1] = O[2] * r[0] - O[0] * r[2];
    o->wind_ned_mps[2] = O[0] * r[1] - O[1] * r[0];
    /* d(Omega x r)/dr = [Omega x] */
    o->grad_ned_ps[1] = -O[2]; o->grad_ned_ps[2] = O[1];
    o->grad_ned_ps[3] = O[2];  o->grad_ned_ps[5] = -O[0];
    o->grad_ned_ps[6] = -O[1]; o->grad_ned_ps[7] = O[0];
    return 0;
}

static void solid_body_rotation(void **st)
{
    const double Om[3] = {0.003, -0.002, 0.005};
    ws_wind *wind;
    ws_sim_config cfg;
    ws_aircraft ac;
    ws_sim *sim;
    ws_state x, xd;
    ws_controls u;
    ws_air_data ad;
    ws_shear_terms sh;
    double L[9];
    int i, j;
    (void)st;
    ws_assert_ok(ws_wind_create_callback(spin, (void *)Om, &wind, NULL));
    initial_state(&x);
    default_controls(&u);
    ws_assert_ok(ws_shear_terms_at(wind, NULL, 0.0, x.pos_ned_m, x.vel_air_body_mps,
                                   x.euler_rad, x.omega_body_radps, &sh));
    for (i = 0; i < 3; i++)
        ws_assert_near(sh.omega_wind_ned_radps[i], Om[i], 1e-18, 1e-14);
    /* the aircraft's relative rates: omega - L_BE Omega */
    ws_sim_config_init(&cfg);
    ws_aircraft_generic(&ac);
    ws_assert_ok(ws_sim_create(&cfg, &ac, wind, &sim, NULL));
    ws_assert_ok(ws_derivatives(sim, &x, &u, &xd, &ad));
    ws_dcm_body_from_ned(x.euler_rad, L);
    for (i = 0; i < 3; i++) {
        double ob = 0.0;
        for (j = 0; j < 3; j++)
            ob += L[i * 3 + j] * Om[j];
        ws_assert_near(ad.omega_rel_body_radps[i], x.omega_body_radps[i] - ob, 1e-15, 1e-12);
    }
    ws_sim_free(sim);
    ws_wind_free(wind);
}

/* Case B: after two steps the held derivatives are the Eq. 5.1 backward
 * differences of W_B, alpha and beta between the two step starts. */
static void backward_held_values(void **st)
{
    ws_sim_config cfg;
    ws_aircraft ac;
    ws_wind *wind;
    ws_sim *sim;
    ws_state x, x1, xd;
    ws_controls u;
    ws_air_data a0, a1, ab;
    double scale = 1.0, dt = 0.05, L[9];
    int i;
    (void)st;
    ws_aircraft_generic(&ac);
    ws_assert_ok(ws_wind_create_callback(wavy_wind, &scale, &wind, NULL));
    initial_state(&x);
    default_controls(&u);
    ws_sim_config_init(&cfg);
    ws_assert_ok(ws_sim_config_case(&cfg, 'B'));
    ws_assert_ok(ws_sim_create(&cfg, &ac, wind, &sim, NULL));
    ws_assert_ok(ws_sim_set_state(sim, &x));
    /* first step after set_state: zero held derivatives */
    ws_assert_ok(ws_sim_air_data(sim, &u, &a0));
    ws_assert_ok(ws_step(sim, dt, &u));
    ws_assert_ok(ws_derivatives(sim, &x, &u, &xd, &ab));
    ws_assert_near(ab.alpha_dot_radps, 0.0, 0, 0);
    ws_assert_near(ab.beta_dot_radps, 0.0, 0, 0);
    ws_assert_ok(ws_sim_get_state(sim, &x1));
    ws_assert_ok(ws_sim_air_data(sim, &u, &a1));
    ws_assert_ok(ws_step(sim, dt, &u));
    /* now held = (value at t1 - value at t0) / dt */
    ws_assert_ok(ws_derivatives(sim, &x1, &u, &xd, &ab));
    ws_assert_near(ab.alpha_dot_radps, (a1.alpha_rad - a0.alpha_rad) / dt, 1e-15, 1e-12);
    ws_assert_near(ab.beta_dot_radps, (a1.beta_rad - a0.beta_rad) / dt, 1e-15, 1e-12);
    /* translation uses Eq. 2.14 with the held W_B-dot */
    {
        double WBdot[3], VEb[3], cr[3], F[3];
        ws_force_in fin;
        ws_force_out fo;
        const double *V = x1.vel_air_body_mps, *om = x1.omega_body_radps;
        for (i = 0; i < 3; i++)
            WBdot[i] = (a1.wind_body_mps[i] - a0.wind_body_mps[i]) / dt;
        for (i = 0; i < 3; i++)
            VEb[i] = V[i] + a1.wind_body_mps[i];
        cr[0] = om[1] * VEb[2] - om[2] * VEb[1];
        cr[1] = om[2] * VEb[0] - om[0] * VEb[2];
        cr[2] = om[0] * VEb[1] - om[1] * VEb[0];
        fin.t_s = x1.time_s; fin.state = &x1; fin.controls = &u; fin.air = &ab;
        fin.aircraft = &ac;
        ws_force_builtin(NULL, &fin, &fo);
        ws_dcm_body_from_ned(x1.euler_rad, L);
        for (i = 0; i < 3; i++) {
            F[i] = fo.force_body_N[i] + fo.dforce_dalphadot[i] * ab.alpha_dot_radps
                   + fo.dforce_dbetadot[i] * ab.beta_dot_radps;
            ws_assert_near(xd.vel_air_body_mps[i],
                           F[i] / ac.mass_kg + L[i * 3 + 2] * 9.80665 - cr[i] - WBdot[i],
                           1e-10, 1e-10);
        }
    }
    ws_sim_free(sim);
    ws_wind_free(wind);
}

/* ---- a host that keeps its own equations (doc/api.md 4, theory.md 10) --
 * The host integrates the air-relative equations itself (its own RK4,
 * its own alpha-dot/beta-dot solve, the built-in forces as "its" aero)
 * and takes only the wind-shear terms from ws_shear_terms_at.  In Case A
 * it must reproduce ws_step to rounding; in Case B too, when it forms the
 * backward differences of W_B, alpha and beta between frame starts and
 * holds them over the frame, as theory.md section 10 says. */
typedef struct own_host {
    const ws_wind *wind;
    const ws_sim_config *cfg;
    const ws_aircraft *ac;
    int case_b;
    double wbdot[3], adot, bdot;   /* held (Case B) */
} own_host;

static void own_cross(const double a[3], const double b[3], double c[3])
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

/* alpha-dot and beta-dot of an acceleration a (Eq. 2.13) */
static void own_rates(const double V[3], const double a[3], double *ad,
                      double *bd)
{
    double uw2 = V[0] * V[0] + V[2] * V[2], V2 = uw2 + V[1] * V[1];
    *ad = (V[0] * a[2] - V[2] * a[0]) / uw2;
    *bd = (a[1] * uw2 - V[1] * (V[0] * a[0] + V[2] * a[2])) /
          (V2 * sqrt(uw2));
}

static void own_deriv(const own_host *h, const ws_state *x,
                      const ws_controls *u, ws_state *xd)
{
    const double *V = x->vel_air_body_mps, *om = x->omega_body_radps;
    const ws_aircraft *ac = h->ac;
    ws_shear_terms s;
    ws_air_data ad;
    ws_force_in fin;
    ws_force_out fo;
    double L[9], g[3], c[3], VW[3], a0[3], aA[3], aB[3], M[3], Iom[3], hh[3];
    double f0a, f0b, fAa, fAb, fBa, fBb, adot, bdot, det, D, p, q, r;
    double sph, cph, tth, cth;
    int i;
    ws_assert_ok(ws_shear_terms_at(h->wind, h->cfg, x->time_s, x->pos_ned_m,
                                   V, x->euler_rad, om, &s));
    ws_dcm_body_from_ned(x->euler_rad, L);
    memset(&ad, 0, sizeof ad);
    ad.airspeed_mps = sqrt(V[0] * V[0] + V[1] * V[1] + V[2] * V[2]);
    ad.alpha_rad = atan2(V[2], V[0]);
    ad.beta_rad = asin(V[1] / ad.airspeed_mps);
    for (i = 0; i < 3; i++) {
        ad.omega_rel_body_radps[i] = om[i] - s.omega_wind_body_radps[i];
        ad.omega_wind_body_radps[i] = s.omega_wind_body_radps[i];
        ad.wind_body_mps[i] = s.wind_body_mps[i];
        ad.wind_dot_body_mps2[i] = s.wind_dot_body_mps2[i];
    }
    ad.rho_kgpm3 = h->cfg->density_kgpm3;
    ad.qbar_Pa = 0.5 * ad.rho_kgpm3 * ad.airspeed_mps * ad.airspeed_mps;
    ad.height_m = -x->pos_ned_m[2];
    ad.wind = s.wind;
    fin.t_s = x->time_s;
    fin.state = x;
    fin.controls = u;
    fin.air = &ad;
    fin.aircraft = ac;
    assert_int_equal(ws_force_builtin(NULL, &fin, &fo), 0);
    /* Eq. 2.14: Vdot = F/m + L g - omega x (V + W_B) - W_B-dot */
    for (i = 0; i < 3; i++) {
        g[i] = L[i * 3 + 2] * h->cfg->gravity_mps2;
        VW[i] = V[i] + s.wind_body_mps[i];
    }
    own_cross(om, VW, c);
    for (i = 0; i < 3; i++) {
        a0[i] = fo.force_body_N[i] / ac->mass_kg + g[i] - c[i] -
                (h->case_b ? h->wbdot[i] : s.wind_dot_body_mps2[i]);
        aA[i] = fo.dforce_dalphadot[i] / ac->mass_kg;
        aB[i] = fo.dforce_dbetadot[i] / ac->mass_kg;
    }
    if (h->case_b) {
        adot = h->adot;
        bdot = h->bdot;
    } else {   /* r = f(a0) + f(aA) adot + f(aB) bdot, solved */
        own_rates(V, a0, &f0a, &f0b);
        own_rates(V, aA, &fAa, &fAb);
        own_rates(V, aB, &fBa, &fBb);
        det = (1.0 - fAa) * (1.0 - fBb) - fBa * fAb;
        adot = (f0a * (1.0 - fBb) + fBa * f0b) / det;
        bdot = ((1.0 - fAa) * f0b + fAb * f0a) / det;
    }
    for (i = 0; i < 3; i++) {
        xd->vel_air_body_mps[i] = a0[i] + aA[i] * adot + aB[i] * bdot;
        M[i] = fo.moment_body_Nm[i] + fo.dmoment_dalphadot[i] * adot +
               fo.dmoment_dbetadot[i] * bdot;
    }
    /* Eq. 2.10 with I_zx */
    p = om[0];
    q = om[1];
    r = om[2];
    Iom[0] = ac->Ixx_kgm2 * p - ac->Izx_kgm2 * r;
    Iom[1] = ac->Iyy_kgm2 * q;
    Iom[2] = ac->Izz_kgm2 * r - ac->Izx_kgm2 * p;
    own_cross(om, Iom, hh);
    D = ac->Ixx_kgm2 * ac->Izz_kgm2 - ac->Izx_kgm2 * ac->Izx_kgm2;
    xd->omega_body_radps[0] = (ac->Izz_kgm2 * (M[0] - hh[0]) +
                               ac->Izx_kgm2 * (M[2] - hh[2])) / D;
    xd->omega_body_radps[1] = (M[1] - hh[1]) / ac->Iyy_kgm2;
    xd->omega_body_radps[2] = (ac->Izx_kgm2 * (M[0] - hh[0]) +
                               ac->Ixx_kgm2 * (M[2] - hh[2])) / D;
    /* Eq. 2.8, 2.9 */
    sph = sin(x->euler_rad[0]);
    cph = cos(x->euler_rad[0]);
    tth = tan(x->euler_rad[1]);
    cth = cos(x->euler_rad[1]);
    xd->euler_rad[0] = p + (q * sph + r * cph) * tth;
    xd->euler_rad[1] = q * cph - r * sph;
    xd->euler_rad[2] = (q * sph + r * cph) / cth;
    for (i = 0; i < 3; i++)
        xd->pos_ned_m[i] = s.vel_inertial_ned_mps[i];
    xd->thrust_N = (fmin(fmax(u->thrust_cmd, ac->thrust_min_N),
                         ac->thrust_max_N) - x->thrust_N) / ac->engine_tau_s;
    xd->thrust_rate_Nps = 0.0;
    xd->time_s = 1.0;
}

/* the state as a vector: time first, as ws_derivatives documents */
static void own_rk4(const own_host *h, ws_state *x, double dt,
                    const ws_controls *u)
{
    double y[1 + WS_NSTATE], k[4][1 + WS_NSTATE], yt[1 + WS_NSTATE];
    static const double cs[4] = {0.0, 0.5, 0.5, 1.0};
    ws_state xs, xd;
    int st, j;
    assert_int_equal(sizeof *x, sizeof y);
    memcpy(y, x, sizeof y);
    for (st = 0; st < 4; st++) {
        for (j = 0; j < 1 + WS_NSTATE; j++)
            yt[j] = y[j] + (st ? cs[st] * dt * k[st - 1][j] : 0.0);
        memcpy(&xs, yt, sizeof xs);
        own_deriv(h, &xs, u, &xd);
        memcpy(k[st], &xd, sizeof xd);
    }
    for (j = 0; j < 1 + WS_NSTATE; j++)
        y[j] += dt / 6.0 * (k[0][j] + 2.0 * k[1][j] + 2.0 * k[2][j] + k[3][j]);
    memcpy(x, y, sizeof y);
}

static void own_equations_on_shear_terms(void **st)
{
    static const double dts[5] = {0.02, 0.05, 0.03, 0.02, 0.04};
    ws_sim_config cfg;
    ws_aircraft ac;
    ws_wind *wind;
    ws_controls u;
    double scale = 1.0;
    int kase;
    (void)st;
    ws_aircraft_generic(&ac);
    ws_assert_ok(ws_wind_create_callback(wavy_wind, &scale, &wind, NULL));
    default_controls(&u);
    for (kase = 0; kase < 2; kase++) {
        ws_sim *sim;
        ws_state xh, xl;
        own_host h;
        double prev_wb[3] = {0, 0, 0}, prev_al = 0.0, prev_be = 0.0;
        double prev_t = 0.0, dpos = 0.0, dvel = 0.0;
        int n, i, j, have = 0;
        ws_sim_config_init(&cfg);
        ws_assert_ok(ws_sim_config_case(&cfg, kase ? 'B' : 'A'));
        cfg.density_mode = WS_DENSITY_CONSTANT;   /* the host's own air */
        ws_assert_ok(ws_sim_create(&cfg, &ac, wind, &sim, NULL));
        initial_state(&xh);
        ws_assert_ok(ws_sim_set_state(sim, &xh));
        memset(&h, 0, sizeof h);
        h.wind = wind;
        h.cfg = &cfg;
        h.ac = &ac;
        h.case_b = kase;
        for (n = 0; n < 400; n++) {
            double dt = dts[n % 5];
            int sub = (int)ceil(dt / cfg.max_substep_s - 1e-9);
            if (kase) {
                /* theory.md 10: differences between frame starts, held
                 * over the frame (zero on the first frame) */
                ws_shear_terms s;
                const double *V = xh.vel_air_body_mps;
                double al = atan2(V[2], V[0]);
                double be = asin(V[1] / sqrt(V[0] * V[0] + V[1] * V[1] +
                                             V[2] * V[2]));
                ws_assert_ok(ws_shear_terms_at(wind, &cfg, xh.time_s,
                                               xh.pos_ned_m, V, xh.euler_rad,
                                               xh.omega_body_radps, &s));
                if (have) {
                    double d = xh.time_s - prev_t;
                    for (j = 0; j < 3; j++)
                        h.wbdot[j] = (s.wind_body_mps[j] - prev_wb[j]) / d;
                    h.adot = (al - prev_al) / d;
                    h.bdot = (be - prev_be) / d;
                }
                memcpy(prev_wb, s.wind_body_mps, sizeof prev_wb);
                prev_al = al;
                prev_be = be;
                prev_t = xh.time_s;
                have = 1;
            }
            ws_assert_ok(ws_step(sim, dt, &u));
            for (i = 0; i < sub; i++)
                own_rk4(&h, &xh, dt / sub, &u);
            ws_assert_ok(ws_sim_get_state(sim, &xl));
            for (j = 0; j < 3; j++) {
                dpos = fmax(dpos, fabs(xl.pos_ned_m[j] - xh.pos_ned_m[j]));
                dvel = fmax(dvel, fabs(xl.vel_air_body_mps[j] -
                                       xh.vel_air_body_mps[j]));
            }
        }
        print_message("host's own equations, Case %c, %.1f s: max |dX| %.2e m, "
                      "max |dV| %.2e m/s\n", kase ? 'B' : 'A', xl.time_s,
                      dpos, dvel);
        assert_true(dpos < 1e-8);
        assert_true(dvel < 1e-9);
        ws_sim_free(sim);
    }
    ws_wind_free(wind);
}

/* ---- the two air-mass rotation models (ws_sim_config.wind_rotation) --
 * A linear wind W = G X with a constant gradient G (ud: double[9],
 * row-major G[i][j] = dW_i/dX_j) and dW/dt = 0. */
static int linear_wind(void *ud, double t, const double X[3], ws_wind_sample *o)
{
    const double *G = ud;
    int i;
    (void)t;
    memset(o, 0, sizeof *o);
    for (i = 0; i < 3; i++)
        o->wind_ned_mps[i] = G[i * 3] * X[0] + G[i * 3 + 1] * X[1] + G[i * 3 + 2] * X[2];
    memcpy(o->grad_ned_ps, G, 9 * sizeof(double));
    return 0;
}

/* omega_wind_body (from ws_shear_terms_at) and omega_rel (through a sim's
 * ws_derivatives) for one rotation model at attitude e. */
static void rotation_of(const double G[9], int32_t model, const double e[3],
                        double omB[3], double omN[3], double rel[3],
                        ws_state *xo)
{
    ws_wind *wind;
    ws_sim_config cfg;
    ws_aircraft ac;
    ws_sim *sim;
    ws_state x, xd;
    ws_controls u;
    ws_air_data ad;
    ws_shear_terms sh;
    int i;
    ws_assert_ok(ws_wind_create_callback(linear_wind, (void *)G, &wind, NULL));
    initial_state(&x);
    memcpy(x.euler_rad, e, sizeof x.euler_rad);
    default_controls(&u);
    ws_sim_config_init(&cfg);
    cfg.wind_rotation = model;
    ws_assert_ok(ws_shear_terms_at(wind, &cfg, 0.0, x.pos_ned_m, x.vel_air_body_mps,
                                   x.euler_rad, x.omega_body_radps, &sh));
    ws_aircraft_generic(&ac);
    ws_assert_ok(ws_sim_create(&cfg, &ac, wind, &sim, NULL));
    ws_assert_ok(ws_derivatives(sim, &x, &u, &xd, &ad));
    for (i = 0; i < 3; i++) {
        omB[i] = sh.omega_wind_body_radps[i];
        omN[i] = sh.omega_wind_ned_radps[i];
        rel[i] = ad.omega_rel_body_radps[i];
        /* the sim subtracts what ws_shear_terms_at reports */
        ws_assert_near(rel[i], x.omega_body_radps[i] - omB[i], 1e-15, 0);
        if (model != WS_ROTATION_NONE)
            ws_assert_near(ad.omega_wind_body_radps[i], omB[i], 0, 0);
    }
    *xo = x;
    ws_sim_free(sim);
    ws_wind_free(wind);
}

/* A rigid rotation v = Omega x r (G = [Omega x], antisymmetric): both
 * models give L_BE Omega at any attitude. */
static void rotation_models_agree_on_rigid_rotation(void **st)
{
    const double Om[3] = {0.004, -0.003, 0.006};
    const double G[9] = {0.0, -Om[2], Om[1],
                         Om[2], 0.0, -Om[0],
                         -Om[1], Om[0], 0.0};
    const double e[3] = {25.0 * DEG, -12.0 * DEG, 130.0 * DEG};
    double hb[3], hn[3], hr[3], sb[3], sn[3], sr[3], L[9];
    ws_state x;
    int i;
    (void)st;
    rotation_of(G, WS_ROTATION_HALF_CURL, e, hb, hn, hr, &x);
    rotation_of(G, WS_ROTATION_SPANWISE, e, sb, sn, sr, &x);
    ws_dcm_body_from_ned(e, L);
    for (i = 0; i < 3; i++) {
        double ob = L[i * 3] * Om[0] + L[i * 3 + 1] * Om[1] + L[i * 3 + 2] * Om[2];
        ws_assert_near(hn[i], Om[i], 1e-18, 1e-14);
        ws_assert_near(sn[i], Om[i], 1e-18, 1e-14);
        ws_assert_near(hb[i], ob, 1e-18, 1e-14);
        ws_assert_near(sb[i], hb[i], 1e-18, 1e-14);
        ws_assert_near(sr[i], hr[i], 1e-17, 1e-14);
    }
}

/* Only dW_Y/dZ = s (a crosswind growing with depth).  With the rows
 * l_i of L_BE, G = s e_Y e_Z^T gives G_B = s (L e_Y)(L e_Z)^T, i.e.
 * G_B[i][j] = s L[i][1] L[j][2], so
 *   SPANWISE:  p = s L21 L12, q = -s L21 L02, r = s L11 L02
 *   HALF_CURL: omega_W = (-s/2, 0, 0) in F_E, L_BE times it:
 *              (p, q, r) = -s/2 (L00, L10, L20)
 * with L02 = -st, L12 = sf ct, L00 = ct cp, L10 = sf st cp - cf sp,
 * L11 = sf st sp + cf cp, L20 = cf st cp + sf sp, L21 = cf st sp - sf cp.
 * Wings level (phi = 0): L12 = 0 and the spanwise roll is exactly 0. */
static void crosswind_vertical_shear_is_no_spanwise_roll(void **st)
{
    const double s = 0.02;
    const double G[9] = {0, 0, 0, 0, 0, s, 0, 0, 0};
    static const double att[2][3] = {{0.0, 8.0 * DEG, 70.0 * DEG},
                                     {20.0 * DEG, 8.0 * DEG, 70.0 * DEG}};
    double hb[3], hn[3], hr[3], sb[3], sn[3], sr[3];
    ws_state x;
    int k;
    (void)st;
    for (k = 0; k < 2; k++) {
        const double *e = att[k];
        double sf = sin(e[0]), cf = cos(e[0]), sth = sin(e[1]), cth = cos(e[1]);
        double sp = sin(e[2]), cp = cos(e[2]);
        double L00 = cth * cp, L02 = -sth, L10 = sf * sth * cp - cf * sp;
        double L11 = sf * sth * sp + cf * cp, L12 = sf * cth;
        double L20 = cf * sth * cp + sf * sp, L21 = cf * sth * sp - sf * cp;
        rotation_of(G, WS_ROTATION_HALF_CURL, e, hb, hn, hr, &x);
        rotation_of(G, WS_ROTATION_SPANWISE, e, sb, sn, sr, &x);
        ws_assert_near(hn[0], -0.5 * s, 0, 0);
        ws_assert_near(hb[0], -0.5 * s * L00, 1e-18, 1e-14);
        ws_assert_near(hb[1], -0.5 * s * L10, 1e-18, 1e-14);
        ws_assert_near(hb[2], -0.5 * s * L20, 1e-18, 1e-14);
        ws_assert_near(sb[0], s * L21 * L12, 1e-18, 1e-14);
        ws_assert_near(sb[1], -s * L21 * L02, 1e-18, 1e-14);
        ws_assert_near(sb[2], s * L11 * L02, 1e-18, 1e-14);
        if (k == 0) {
            /* wings level: no air-mass roll at all under SPANWISE, and the
             * aerodynamics see the inertial p; the half curl rolls it at
             * -s/2 ct cp (-0.17 s here) */
            ws_assert_near(sb[0], 0.0, 0, 0);
            ws_assert_near(sr[0], x.omega_body_radps[0], 0, 0);
            assert_true(hb[0] < -0.15 * s);
        }
    }
}

/* Only dW_Z/dY = g (the downdraft varies along the span), level attitude
 * heading north: SPANWISE rolls the air at g, the half curl at g/2. */
static void spanwise_gradient_of_vertical_wind(void **st)
{
    const double g = 0.01;
    const double G[9] = {0, 0, 0, 0, 0, 0, 0, g, 0};
    const double e[3] = {0.0, 0.0, 0.0};
    double hb[3], hn[3], hr[3], sb[3], sn[3], sr[3], nb[3], nn[3], nr[3];
    ws_state x;
    int i;
    (void)st;
    rotation_of(G, WS_ROTATION_HALF_CURL, e, hb, hn, hr, &x);
    rotation_of(G, WS_ROTATION_SPANWISE, e, sb, sn, sr, &x);
    rotation_of(G, WS_ROTATION_NONE, e, nb, nn, nr, &x);
    ws_assert_near(hb[0], 0.5 * g, 0, 0);
    ws_assert_near(sb[0], g, 0, 0);
    ws_assert_near(sn[0], g, 0, 0);
    for (i = 1; i < 3; i++) {
        ws_assert_near(hb[i], 0.0, 0, 0);
        ws_assert_near(sb[i], 0.0, 0, 0);
    }
    ws_assert_near(sr[0], x.omega_body_radps[0] - g, 0, 0);
    /* NONE: nothing to subtract, omega_rel = omega */
    for (i = 0; i < 3; i++) {
        ws_assert_near(nb[i], 0.0, 0, 0);
        ws_assert_near(nn[i], 0.0, 0, 0);
        ws_assert_near(nr[i], x.omega_body_radps[i], 0, 0);
    }
}

/* Chang's half curl stays the default and the Table 5.3 presets keep it;
 * only 0, 1, 2 are accepted. */
static void rotation_option_values(void **st)
{
    const double G[9] = {0};
    ws_sim_config cfg;
    ws_aircraft ac;
    ws_wind *wind;
    ws_sim *sim = NULL;
    ws_error err;
    ws_shear_terms sh;
    ws_state x;
    static const int32_t bad[] = {3, -1, 4, 0x10001};
    size_t k;
    (void)st;
    ws_sim_config_init(&cfg);
    assert_int_equal(cfg.wind_rotation, WS_ROTATION_HALF_CURL);
    assert_int_equal(WS_ROTATION_HALF_CURL, 1);
    assert_int_equal(WS_ROTATION_NONE, 0);
    assert_int_equal(WS_ROTATION_SPANWISE, 2);
    ws_assert_ok(ws_sim_config_case(&cfg, 'C'));
    assert_int_equal(cfg.wind_rotation, WS_ROTATION_NONE);
    ws_assert_ok(ws_sim_config_case(&cfg, 'D'));
    assert_int_equal(cfg.wind_rotation, WS_ROTATION_HALF_CURL);
    ws_aircraft_generic(&ac);
    ws_assert_ok(ws_wind_create_callback(linear_wind, (void *)G, &wind, NULL));
    initial_state(&x);
    for (k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        ws_sim_config_init(&cfg);
        cfg.wind_rotation = bad[k];
        sim = NULL;
        assert_int_equal(ws_sim_create(&cfg, &ac, wind, &sim, &err), WS_E_OPTION);
        assert_null(sim);
        assert_non_null(strstr(err.message, "wind_rotation"));
        assert_int_equal(ws_shear_terms_at(wind, &cfg, 0.0, x.pos_ned_m,
                                           x.vel_air_body_mps, x.euler_rad,
                                           x.omega_body_radps, &sh),
                         WS_E_OPTION);
    }
    ws_sim_config_init(&cfg);
    cfg.wind_rotation = WS_ROTATION_SPANWISE;
    ws_assert_ok(ws_sim_create(&cfg, &ac, wind, &sim, &err));
    ws_sim_free(sim);
    ws_wind_free(wind);
}

/* A wind callback that counts its calls and fails. */
static int failing_wind(void *ud, double t, const double X[3],
                        ws_wind_sample *o)
{
    (void)t;
    (void)X;
    (void)o;
    ++*(int *)ud;
    return 1;
}

/* When several checks fail, the wind's error wins, as it always did: the
 * wind is sampled before the airspeed and density checks (the scenarios
 * map a grid's WS_E_OUTSIDE to an outcome).  Session 12 briefly had the
 * density first: 20 km up with a failing wind gave WS_E_RANGE, and the
 * wind was never called. */
static void wind_error_comes_first(void **st)
{
    ws_sim_config cfg;
    ws_aircraft ac;
    ws_wind *wind;
    ws_sim *sim;
    ws_state x, xd;
    ws_controls u;
    int calls = 0;
    (void)st;
    ws_sim_config_init(&cfg);
    ws_aircraft_generic(&ac);
    ws_assert_ok(ws_wind_create_callback(failing_wind, &calls, &wind, NULL));
    ws_assert_ok(ws_sim_create(&cfg, &ac, wind, &sim, NULL));
    initial_state(&x);
    default_controls(&u);
    x.pos_ned_m[2] = -20000.0;            /* above the ISA table */
    assert_int_equal(ws_derivatives(sim, &x, &u, &xd, NULL), WS_E_CALLBACK);
    assert_int_equal(calls, 1);
    ws_sim_free(sim);
    ws_wind_free(wind);
}

/* A finite wind whose gradient is too large for the products: the
 * shear terms overflow.  ws_shear_terms_at says so instead of WS_OK with
 * Inf; ws_derivatives already refuses it (its derivative check). */
static int huge_gradient(void *ud, double t, const double X[3],
                         ws_wind_sample *o)
{
    (void)ud;
    (void)t;
    (void)X;
    memset(o, 0, sizeof *o);
    o->grad_ned_ps[0] = 1e307; /* dWx/dX, times u = 70 m/s: Inf */
    return 0;
}

static void shear_terms_refuse_overflow(void **st)
{
    ws_wind *wind;
    ws_state x;
    ws_shear_terms sh, sh0;
    (void)st;
    ws_assert_ok(ws_wind_create_callback(huge_gradient, NULL, &wind, NULL));
    initial_state(&x);
    memset(&sh, 0x5a, sizeof sh);
    sh0 = sh;
    assert_int_equal(ws_shear_terms_at(wind, NULL, 0.0, x.pos_ned_m,
                                       x.vel_air_body_mps, x.euler_rad,
                                       x.omega_body_radps, &sh),
                     WS_E_NONFINITE);
    assert_memory_equal(&sh, &sh0, sizeof sh);
    ws_wind_free(wind);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(textbook_zero_wind),
        cmocka_unit_test(inertial_formulation_agrees),
        cmocka_unit_test(constant_wind_shifts_track),
        cmocka_unit_test(alpha_beta_rates_are_consistent),
        cmocka_unit_test(model_cases),
        cmocka_unit_test(backward_differences),
        cmocka_unit_test(solid_body_rotation),
        cmocka_unit_test(backward_held_values),
        cmocka_unit_test(gradient_scale_in_every_case),
        cmocka_unit_test(backward_history_resets),
        cmocka_unit_test(own_equations_on_shear_terms),
        cmocka_unit_test(rotation_models_agree_on_rigid_rotation),
        cmocka_unit_test(crosswind_vertical_shear_is_no_spanwise_roll),
        cmocka_unit_test(spanwise_gradient_of_vertical_wind),
        cmocka_unit_test(rotation_option_values),
        cmocka_unit_test(wind_error_comes_first),
        cmocka_unit_test(shear_terms_refuse_overflow),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
