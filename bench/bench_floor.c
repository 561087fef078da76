/*
 * bench_floor.c -- how fast can an RK4 step of these equations be?  The
 * same physics as bench_step's library step (generic transport, Case A,
 * half-curl rotation, built-in stability-derivative model, level engine,
 * the bench_util.h host wind, constant density), hand-fused into one
 * function with every option, check and message taken out.  It is a
 * floor for issue 2's target, not a second library: nothing else uses it.
 *
 * The program first checks the fused derivative against ws_derivatives at
 * a spread of states (every component within 1e-12 of the larger of the
 * two values' scale; it fails otherwise), then times the fused RK4 step
 * and the library's ws_step alternately.  Run: ./build/bench/bench_floor
 */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "windshear.h"

#include "bench_util.h"

typedef struct { double s[3], c[3]; } trig3;

typedef struct floor_model {
    ws_aircraft ac;
    double im, ii[4];       /* 1/m; Izz/D, Izx/D, Ixx/D, 1/Iyy */
    double ce, se, g, rho;  /* thrust direction, gravity, density */
} floor_model;

/* y: u v w p q r phi theta psi X Y Z F_T dF_T (ws_state after time_s);
 * the equation numbers are those of src/ws_eom.c, which this mirrors. */
static int fused_rhs(const floor_model *P, double t, const double *y,
                     const trig3 *tr, const ws_controls *u, double *yd)
{
    const ws_aircraft *ac = &P->ac;
    const ws_aero_coeffs *k = &ac->aero;
    double sph = tr->s[0], cph = tr->c[0], sth = tr->s[1], cth = tr->c[1];
    double sps = tr->s[2], cps = tr->c[2];
    /* Eq. 2.4 */
    double L0 = cth * cps, L1 = cth * sps, L2 = -sth;
    double L3 = sph * sth * cps - cph * sps, L4 = sph * sth * sps + cph * cps;
    double L5 = sph * cth, L6 = cph * sth * cps + sph * sps;
    double L7 = cph * sth * sps - sph * cps, L8 = cph * cth;
    double u0 = y[0], v0 = y[1], w0 = y[2], p = y[3], q = y[4], r = y[5];
    double uw2 = u0 * u0 + w0 * w0, V2 = uw2 + v0 * v0, Vt = sqrt(V2);
    double al = atan(w0 / u0), be = asin(v0 / Vt);
    ws_wind_sample ws;
    const double *W = ws.wind_ned_mps, *G = ws.grad_ned_ps;
    const double *D = ws.dwdt_ned_mps2;
    double X0, X1, X2, E0, E1, E2, LW0, LW1, LW2, on0, on1, on2, pr, qr, rr;
    double qS, ih, cs, bs, inuw, ca, sa, ex, CL, CD, CY, Cl, Cm, Cn, ps, rs;
    double Lf, Df, T, F0, F1, F2, M0, M1, M2, dL, aA0, aA2, mA1, aB1, dl, dn;
    double mB0, mB2, a0, a1, a2, suw, ipv, iuw2, ib, au, aw, by, bx, bz;
    double f0a, f0b, fAa, fAb, fBb, m11, m21, m22, det, ad, bd;
    double I0, I1, I2, h0, h1, h2, icth, qq, cmd, chk = 0.0;
    int i;

    memset(&ws, 0, sizeof ws);
    if (wavy(NULL, t, y + 9, &ws) != 0)
        return 1;
    /* Eq. 2.9, 2.6 */
    X0 = L0 * u0 + L3 * v0 + L6 * w0 + W[0];
    X1 = L1 * u0 + L4 * v0 + L7 * w0 + W[1];
    X2 = L2 * u0 + L5 * v0 + L8 * w0 + W[2];
    E0 = D[0] + (G[0] * X0 + G[1] * X1 + G[2] * X2);
    E1 = D[1] + (G[3] * X0 + G[4] * X1 + G[5] * X2);
    E2 = D[2] + (G[6] * X0 + G[7] * X1 + G[8] * X2);
    LW0 = L0 * E0 + L1 * E1 + L2 * E2;
    LW1 = L3 * E0 + L4 * E1 + L5 * E2;
    LW2 = L6 * E0 + L7 * E1 + L8 * E2;
    /* Eq. 2.16-2.17 */
    on0 = 0.5 * (G[7] - G[5]);
    on1 = 0.5 * (G[2] - G[6]);
    on2 = 0.5 * (G[3] - G[1]);
    pr = p - (L0 * on0 + L1 * on1 + L2 * on2);
    qr = q - (L3 * on0 + L4 * on1 + L5 * on2);
    rr = r - (L6 * on0 + L7 * on1 + L8 * on2);
    /* the built-in model (windshear.h, ws_aero_coeffs) */
    qS = 0.5 * P->rho * V2 * ac->wing_area_m2;
    ih = 0.5 / Vt;
    cs = ac->chord_m * ih;
    bs = ac->span_m * ih;
    suw = sqrt(uw2);
    inuw = 1.0 / suw;
    ca = u0 * inuw;
    sa = w0 * inuw;
    ex = al - k->alpha_star_rad;
    if (ex < 0.0)
        ex = 0.0;
    CL = k->CL0 + k->CLa * al + k->CLa2 * ex * ex + cs * k->CLq * qr
         + k->CLde * u->elevator_rad + k->CLit * u->stabilizer_rad;
    CD = k->CD0 + k->CDa * al + k->CDa2 * al * al
         + k->CDde * fabs(u->elevator_rad);
    ps = pr;
    rs = rr;
    if (k->moment_axes == WS_AXES_STABILITY) {
        ps = pr * ca + rr * sa;
        rs = rr * ca - pr * sa;
    }
    CY = k->CYb * be + bs * (k->CYp * ps + k->CYr * rs)
         + k->CYda * u->aileron_rad + k->CYdr * u->rudder_rad;
    Cl = k->Clb * be + bs * (k->Clp * ps + k->Clr * rs)
         + k->Clda * u->aileron_rad + k->Cldr * u->rudder_rad;
    Cm = k->Cm0 + k->Cma * al + cs * k->Cmq * qr + k->Cmde * u->elevator_rad
         + k->Cmit * u->stabilizer_rad;
    Cn = k->Cnb * be + bs * (k->Cnp * ps + k->Cnr * rs)
         + k->Cnda * u->aileron_rad + k->Cndr * u->rudder_rad;
    Lf = qS * CL;
    Df = qS * CD;
    T = y[12];
    F0 = -Df * ca + Lf * sa + T * P->ce;
    F1 = qS * CY;
    F2 = -Df * sa - Lf * ca - T * P->se;
    M1 = qS * ac->chord_m * Cm + T * P->ce * ac->thrust_z_m;
    dL = qS * cs * k->CLadot;
    mA1 = qS * ac->chord_m * cs * k->Cmadot;
    aB1 = qS * bs * k->CYbdot * P->im;
    dl = qS * ac->span_m * bs * k->Clbdot;
    dn = qS * ac->span_m * bs * k->Cnbdot;
    if (k->moment_axes == WS_AXES_STABILITY) {
        M0 = qS * ac->span_m * (Cl * ca - Cn * sa);
        M2 = qS * ac->span_m * (Cl * sa + Cn * ca);
        mB0 = dl * ca - dn * sa;
        mB2 = dl * sa + dn * ca;
    } else {
        M0 = qS * ac->span_m * Cl;
        M2 = qS * ac->span_m * Cn;
        mB0 = dl;
        mB2 = dn;
    }
    aA0 = dL * sa * P->im;
    aA2 = -dL * ca * P->im;
    /* (a) at zero rates, then Eq. 2.13 solved for alpha-dot, beta-dot */
    a0 = F0 * P->im + L2 * P->g - (q * w0 - r * v0) - LW0;
    a1 = F1 * P->im + L5 * P->g - (r * u0 - p * w0) - LW1;
    a2 = F2 * P->im + L8 * P->g - (p * v0 - q * u0) - LW2;
    ipv = 1.0 / (uw2 * V2 * suw);
    iuw2 = V2 * suw * ipv;
    ib = uw2 * ipv;
    au = u0 * iuw2;
    aw = w0 * iuw2;
    by = uw2 * ib;
    bx = v0 * u0 * ib;
    bz = v0 * w0 * ib;
    f0a = au * a2 - aw * a0;
    f0b = by * a1 - bx * a0 - bz * a2;
    fAa = au * aA2 - aw * aA0;
    fAb = -bx * aA0 - bz * aA2;
    fBb = by * aB1;
    m11 = 1.0 - fAa;
    m21 = -fAb;
    m22 = 1.0 - fBb;
    det = m11 * m22;
    if (!(fabs(det) > 1e-9))
        return 2;
    ad = f0a * m22 / det;
    bd = (m11 * f0b - m21 * f0a) / det;
    /* Eq. 2.10 */
    I0 = ac->Ixx_kgm2 * p - ac->Izx_kgm2 * r;
    I1 = ac->Iyy_kgm2 * q;
    I2 = ac->Izz_kgm2 * r - ac->Izx_kgm2 * p;
    h0 = M0 + mB0 * bd - (q * I2 - r * I1);
    h1 = M1 + mA1 * ad - (r * I0 - p * I2);
    h2 = M2 + mB2 * bd - (p * I1 - q * I0);
    yd[0] = a0 + aA0 * ad;
    yd[1] = a1 + aB1 * bd;
    yd[2] = a2 + aA2 * ad;
    yd[3] = P->ii[0] * h0 + P->ii[1] * h2;
    yd[4] = P->ii[3] * h1;
    yd[5] = P->ii[1] * h0 + P->ii[2] * h2;
    /* Eq. 2.8 */
    icth = 1.0 / cth;
    qq = q * sph + r * cph;
    yd[6] = p + qq * sth * icth;
    yd[7] = q * cph - r * sph;
    yd[8] = qq * icth;
    yd[9] = X0;
    yd[10] = X1;
    yd[11] = X2;
    /* Eq. 4.11, level engine */
    cmd = u->thrust_cmd;
    if (cmd > ac->thrust_max_N)
        cmd = ac->thrust_max_N;
    if (cmd < ac->thrust_min_N)
        cmd = ac->thrust_min_N;
    yd[12] = (cmd - T) / ac->engine_tau_s;
    yd[13] = 0.0;
    for (i = 0; i < 14; i++)   /* the one check kept: finite output */
        chk += yd[i] * 0.0;
    return chk == chk ? 0 : 3;
}

static void trig_of(const double *a, trig3 *tr)
{
    int i;
    for (i = 0; i < 3; i++) {
        tr->s[i] = sin(a[i]);
        tr->c[i] = cos(a[i]);
    }
}

/* the library's stage trigonometry (src/ws_math.c), for |d| <= 1/8 */
static void trig_advance(const trig3 *b, const double *d, trig3 *o)
{
    int i;
    for (i = 0; i < 3; i++) {
        double x = d[i], x2 = x * x;
        double sd = x + x * x2 * (-1.0 / 6.0 + x2 * (1.0 / 120.0 + x2 * (
                        -1.0 / 5040.0 + x2 * (1.0 / 362880.0))));
        double cd = 1.0 + x2 * (-0.5 + x2 * (1.0 / 24.0 + x2 * (-1.0 / 720.0
                        + x2 * (1.0 / 40320.0 + x2 * (-1.0 / 3628800.0)))));
        o->s[i] = b->s[i] * cd + b->c[i] * sd;
        o->c[i] = b->c[i] * cd - b->s[i] * sd;
    }
}

static int fused_step(const floor_model *P, double *t, double *y, double h,
                      const ws_controls *u)
{
    static const double c[4] = {0.0, 0.5, 0.5, 1.0};
    double k[4][14], yt[14];
    trig3 t0, tr;
    int st, j;
    trig_of(y + 6, &t0);
    for (st = 0; st < 4; st++) {
        if (st == 0) {
            memcpy(yt, y, sizeof yt);
            tr = t0;
        } else {
            double d[3];
            for (j = 0; j < 14; j++)
                yt[j] = y[j] + c[st] * h * k[st - 1][j];
            for (j = 0; j < 3; j++)
                d[j] = yt[6 + j] - y[6 + j];
            trig_advance(&t0, d, &tr);
        }
        if (fused_rhs(P, *t + c[st] * h, yt, &tr, u, k[st]) != 0)
            return 1;
    }
    for (j = 0; j < 14; j++)
        y[j] += h / 6.0 * (k[0][j] + 2.0 * k[1][j] + 2.0 * k[2][j] + k[3][j]);
    *t += h;
    return 0;
}

static void pack(const ws_state *x, double *y)
{
    memcpy(y, x->vel_air_body_mps, 3 * sizeof *y);
    memcpy(y + 3, x->omega_body_radps, 3 * sizeof *y);
    memcpy(y + 6, x->euler_rad, 3 * sizeof *y);
    memcpy(y + 9, x->pos_ned_m, 3 * sizeof *y);
    y[12] = x->thrust_N;
    y[13] = x->thrust_rate_Nps;
}

int main(void)
{
    floor_model P;
    ws_sim_config cfg;
    ws_wind *w;
    ws_sim *sim;
    ws_state x0, xd;
    ws_controls u;
    double y0[14], y[14], t = 0.0, tf[31], tl[31], worst = 0.0;
    int r, n, j, bad = 0;
    int N = getenv("WS_BENCH_N") ? atoi(getenv("WS_BENCH_N")) : 20000;
    volatile double sink = 0.0;

    ws_sim_config_init(&cfg);
    cfg.density_mode = WS_DENSITY_CONSTANT;
    ws_aircraft_generic(&P.ac);
    P.im = 1.0 / P.ac.mass_kg;
    {
        double Dt = P.ac.Ixx_kgm2 * P.ac.Izz_kgm2 - P.ac.Izx_kgm2 * P.ac.Izx_kgm2;
        P.ii[0] = P.ac.Izz_kgm2 / Dt;
        P.ii[1] = P.ac.Izx_kgm2 / Dt;
        P.ii[2] = P.ac.Ixx_kgm2 / Dt;
        P.ii[3] = 1.0 / P.ac.Iyy_kgm2;
    }
    P.ce = cos(P.ac.thrust_incidence_rad);
    P.se = sin(P.ac.thrust_incidence_rad);
    P.g = cfg.gravity_mps2;
    P.rho = cfg.density_kgpm3;
    if (ws_wind_create_callback(wavy, NULL, &w, NULL) != WS_OK
        || ws_sim_create(&cfg, &P.ac, w, &sim, NULL) != WS_OK) {
        fprintf(stderr, "bench_floor: set-up failed\n");
        return 1;
    }
    memset(&x0, 0, sizeof x0);
    x0.vel_air_body_mps[0] = 70.0;
    x0.vel_air_body_mps[2] = 8.0;
    x0.euler_rad[1] = 0.05;
    x0.pos_ned_m[2] = -600.0;
    x0.thrust_N = 60000.0;
    memset(&u, 0, sizeof u);
    u.thrust_cmd = 60000.0;

    /* the fused code must be the library's equations: compare xdot at
     * states with every component, rate and control nonzero */
    for (n = 0; n < 200; n++) {
        ws_state xs = x0;
        ws_controls us = u;
        double yd[14], yl[14], ys[14];
        trig3 tr;
        double a = 0.37 * n;
        xs.time_s = 0.5 * n;
        xs.vel_air_body_mps[0] = 60.0 + 20.0 * sin(a);
        xs.vel_air_body_mps[1] = 6.0 * sin(1.3 * a);
        xs.vel_air_body_mps[2] = 5.0 * cos(0.7 * a);
        xs.omega_body_radps[0] = 0.1 * sin(2.1 * a);
        xs.omega_body_radps[1] = 0.05 * cos(1.7 * a);
        xs.omega_body_radps[2] = 0.04 * sin(0.9 * a);
        xs.euler_rad[0] = 0.5 * sin(0.5 * a);
        xs.euler_rad[1] = 0.3 * cos(0.8 * a);
        xs.euler_rad[2] = 3.0 * sin(0.2 * a);
        xs.pos_ned_m[0] = 1000.0 * sin(0.3 * a);
        xs.pos_ned_m[1] = 500.0 * cos(0.4 * a);
        xs.pos_ned_m[2] = -300.0 - 200.0 * sin(0.6 * a);
        xs.thrust_N = 50000.0 + 20000.0 * sin(a);
        us.elevator_rad = -0.05 * cos(a);
        us.aileron_rad = 0.02 * sin(1.1 * a);
        us.rudder_rad = 0.03 * cos(1.9 * a);
        us.stabilizer_rad = 0.01 * sin(0.4 * a);
        us.thrust_cmd = 40000.0 + 30000.0 * cos(a);
        pack(&xs, ys);
        trig_of(ys + 6, &tr);
        if (ws_derivatives(sim, &xs, &us, &xd, NULL) != WS_OK
            || fused_rhs(&P, xs.time_s, ys, &tr, &us, yd) != 0) {
            fprintf(stderr, "bench_floor: check state %d failed\n", n);
            return 1;
        }
        pack(&xd, yl);
        for (j = 0; j < 14; j++) {
            double sc = fabs(yl[j]) > fabs(yd[j]) ? fabs(yl[j]) : fabs(yd[j]);
            double e = fabs(yl[j] - yd[j]) / (sc > 1e-300 ? sc : 1.0);
            if (e > worst)
                worst = e;
        }
    }
    if (!(worst <= 1e-12)) {
        fprintf(stderr, "bench_floor: the fused equations differ from "
                "ws_derivatives by %.3g relative: figures invalid\n", worst);
        return 1;
    }

    pack(&x0, y0);
    for (r = 0; r < 31; r++) {
        double t0 = now_ns();
        for (n = 0; n < N; n++) {
            if (n % 500 == 0) {
                memcpy(y, y0, sizeof y);
                t = 0.0;
            }
            bad += fused_step(&P, &t, y, 0.02, &u);
        }
        tf[r] = (now_ns() - t0) / N;
        sink += y[9];
        t0 = now_ns();
        for (n = 0; n < N; n++) {
            if (n % 500 == 0)
                ws_sim_set_state(sim, &x0);
            if (ws_step(sim, 0.02, &u) != WS_OK)
                bad++;
        }
        tl[r] = (now_ns() - t0) / N;
    }
    qsort(tf, 31, sizeof(double), cmp);
    qsort(tl, 31, sizeof(double), cmp);
    printf("bench_floor: fused equations agree with ws_derivatives to %.1e "
           "(200 states)\n", worst);
    printf("bench_floor: RK4 step, hand-fused, no options or checks: median "
           "%.0f ns\n", tf[15]);
    printf("bench_floor: RK4 ws_step, the library, same physics:      median "
           "%.0f ns (%.2fx)\n", tl[15], tl[15] / tf[15]);
    ws_sim_free(sim);
    ws_wind_free(w);
    if (bad) {
        fprintf(stderr, "bench_floor: %d steps failed: figures invalid\n", bad);
        return 1;
    }
    return sink == 12345.0;
}
