/*
 * grid_smooth_flight.c -- what the smooth (tricubic) grid interpolant
 * changes, compared with trilinear (Eq. 4.1-4.5), on the SYNTHETIC
 * JAWS-like grid (ws_jaws_synth "ALL": 81 x 81 x 9 x 4 snapshots, sampled
 * from documented analytic cells -- not the JAWS measurements).
 *
 * Part 1, the field: at random points in the lowest 1 km, the error of
 * each interpolant against the analytic field the grid was sampled from
 * (wind, the nine gradients, dW/dt).
 *
 * Part 2, a flight: the generic transport, trimmed in still air on a
 * 3 deg glide slope at 70 m/s, flies path AB (heading 52.7 deg, through
 * the centre at 300 ft, Table 5.1) with the controls held (open loop, so
 * that the comparison is not masked by a control law), starting 5 km
 * before the centre at the 1847 snapshot time, for 75 s (it is then still
 * about 100 m up, past the airspeed minimum, so no run ends in a failed
 * step at the ground).  Flown in the analytic field and in the grid with
 * each interpolant, with RK4 (0.02 s frames) and, if built in, CVODE
 * (rtol 1e-8 and 1e-6, the library's default atol, 0.5 s frames so that
 * the integrator rather than the frame sets its steps); the wind-field
 * evaluations are counted through a callback wrapper, and each flight's
 * CPU time (best of 5, clock()) is printed.
 *
 *   make examples && ./build/examples/grid_smooth_flight
 *
 * Numbers from this program are recorded in doc/theory-grid.md.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "windshear.h"

#define DEG (3.14159265358979323846 / 180.0)
#define NREC 4600 /* 90 s at 0.02 s, with margin */
#define T_END 75.0 /* s: ends well above the ground in every run */

typedef struct counted {
    const ws_wind *inner;
    double t_offset_s; /* sim time 0 = this grid time */
    long calls;
} counted;

static int counted_fn(void *ud, double t, const double X[3],
                      ws_wind_sample *out)
{
    counted *c = ud;
    c->calls++;
    return ws_wind_sample_at(c->inner, t + c->t_offset_s, X, out) != WS_OK;
}

typedef struct track {
    int n;
    double t[NREC], h[NREC], v[NREC], x[NREC];
    double hmin, vmin;
    double cpu_ms; /* best of 5 runs, clock() */
    long calls;
    int ended_low;
} track;

/* Still-air trim on the glide slope: alpha, elevator, thrust such that
 * udot = wdot = qdot = 0 (Newton, finite-difference Jacobian). */
static int trim(ws_sim *sim, double V, double gamma, double psi,
                ws_state *x, ws_controls *u)
{
    double p[3] = {2.0 * DEG, 0.0, 40000.0}; /* alpha, elevator, thrust */
    int it, i, j;
    for (it = 0; it < 30; it++) {
        double r[3], J[9], dp[3], det, inv[9];
        for (j = -1; j < 3; j++) {
            double q[3] = {p[0], p[1], p[2]}, rr[3];
            ws_state xd;
            ws_state xs;
            ws_controls us;
            const double h[3] = {1e-6, 1e-6, 1.0};
            if (j >= 0)
                q[j] += h[j];
            memset(&xs, 0, sizeof xs);
            memset(&us, 0, sizeof us);
            xs.vel_air_body_mps[0] = V * cos(q[0]);
            xs.vel_air_body_mps[2] = V * sin(q[0]);
            xs.euler_rad[1] = q[0] + gamma;
            xs.euler_rad[2] = psi;
            xs.pos_ned_m[2] = -500.0;
            xs.thrust_N = q[2];
            us.elevator_rad = q[1];
            us.thrust_cmd = q[2];
            if (ws_derivatives(sim, &xs, &us, &xd, NULL) != WS_OK)
                return 1;
            rr[0] = xd.vel_air_body_mps[0];
            rr[1] = xd.vel_air_body_mps[2];
            rr[2] = xd.omega_body_radps[1];
            for (i = 0; i < 3; i++) {
                if (j < 0)
                    r[i] = rr[i];
                else
                    J[3 * i + j] = (rr[i] - r[i]) / h[j];
            }
            if (j < 0 && fabs(r[0]) + fabs(r[1]) + fabs(r[2]) < 1e-10)
                goto done;
        }
        det = J[0] * (J[4] * J[8] - J[5] * J[7]) -
              J[1] * (J[3] * J[8] - J[5] * J[6]) +
              J[2] * (J[3] * J[7] - J[4] * J[6]);
        if (fabs(det) < 1e-300)
            return 1;
        inv[0] = (J[4] * J[8] - J[5] * J[7]) / det;
        inv[1] = (J[2] * J[7] - J[1] * J[8]) / det;
        inv[2] = (J[1] * J[5] - J[2] * J[4]) / det;
        inv[3] = (J[5] * J[6] - J[3] * J[8]) / det;
        inv[4] = (J[0] * J[8] - J[2] * J[6]) / det;
        inv[5] = (J[2] * J[3] - J[0] * J[5]) / det;
        inv[6] = (J[3] * J[7] - J[4] * J[6]) / det;
        inv[7] = (J[1] * J[6] - J[0] * J[7]) / det;
        inv[8] = (J[0] * J[4] - J[1] * J[3]) / det;
        for (i = 0; i < 3; i++) {
            dp[i] = inv[3 * i] * r[0] + inv[3 * i + 1] * r[1] +
                    inv[3 * i + 2] * r[2];
            p[i] -= dp[i];
        }
    }
    return 1;
done:
    memset(x, 0, sizeof *x);
    memset(u, 0, sizeof *u);
    x->vel_air_body_mps[0] = V * cos(p[0]);
    x->vel_air_body_mps[2] = V * sin(p[0]);
    x->euler_rad[1] = p[0] + gamma;
    x->euler_rad[2] = psi;
    x->thrust_N = p[2];
    u->elevator_rad = p[1];
    u->thrust_cmd = p[2];
    return 0;
}

static int fly(const ws_aircraft *ac, int integrator, double rtol,
               double frame_s, counted *wind_ctx, const ws_state *x0,
               const ws_controls *u, track *tr)
{
    ws_sim_config cfg;
    ws_wind *w = NULL;
    ws_sim *sim = NULL;
    ws_error err;
    ws_state x;
    int n;
    ws_sim_config_init(&cfg);
    cfg.integrator = integrator;
    if (rtol > 0.0)
        cfg.cvode_rtol = rtol;
    cfg.field_elevation_m = 1600.0; /* Denver, the JAWS site */
    wind_ctx->calls = 0;
    if (ws_wind_create_callback(counted_fn, wind_ctx, &w, &err) != WS_OK ||
        ws_sim_create(&cfg, ac, w, &sim, &err) != WS_OK) {
        fprintf(stderr, "grid_smooth_flight: %s\n", err.message);
        ws_wind_free(w);
        return 1;
    }
    if (ws_sim_set_state(sim, x0) != WS_OK)
        return 1;
    tr->hmin = 1e9;
    tr->vmin = 1e9;
    tr->ended_low = 0;
    for (n = 0; n < NREC; n++) {
        ws_air_data ad;
        ws_sim_get_state(sim, &x);
        ws_sim_air_data(sim, u, &ad);
        tr->t[n] = x.time_s;
        tr->h[n] = -x.pos_ned_m[2];
        tr->v[n] = ad.airspeed_mps;
        tr->x[n] = x.pos_ned_m[0];
        if (tr->h[n] < tr->hmin)
            tr->hmin = tr->h[n];
        if (tr->v[n] < tr->vmin)
            tr->vmin = tr->v[n];
        if (tr->h[n] < 5.0) {
            tr->ended_low = 1;
            n++;
            break;
        }
        if (x.time_s >= T_END - 1e-9 || ws_step(sim, frame_s, u) != WS_OK) {
            n++;
            break;
        }
    }
    tr->n = n;
    tr->calls = wind_ctx->calls;
    ws_sim_free(sim);
    ws_wind_free(w);
    return 0;
}

/* Largest |a - b| of height and airspeed over the common frames. */
static void diff(const track *a, const track *b, double *dh, double *dv)
{
    int n = a->n < b->n ? a->n : b->n, i;
    *dh = *dv = 0.0;
    for (i = 0; i < n; i++) {
        if (fabs(a->h[i] - b->h[i]) > *dh)
            *dh = fabs(a->h[i] - b->h[i]);
        if (fabs(a->v[i] - b->v[i]) > *dv)
            *dv = fabs(a->v[i] - b->v[i]);
    }
}

static void field_errors(const ws_wind *truth, const ws_wind *w[2], double t0)
{
    unsigned seed = 2024;
    double ew[2] = {0, 0}, eg[2] = {0, 0}, et[2] = {0, 0}, gmax = 0,
           wmax[2] = {0, 0}, gm[2] = {0, 0};
    int i, k, m, n = 20000;
    for (i = 0; i < n; i++) {
        double X[3], r[3];
        ws_wind_sample sa, s;
        for (k = 0; k < 3; k++) {
            seed = seed * 1103515245u + 12345u;
            r[k] = (seed >> 8) / 16777216.0;
        }
        /* F_E: the 12 x 12 km box is X_E in [-12000, 0], Y_E in [0, 12000] */
        X[0] = -12000.0 * r[0];
        X[1] = 12000.0 * r[1];
        X[2] = -1000.0 * r[2];
        if (ws_wind_sample_at(truth, t0 + 30.0, X, &sa) != WS_OK)
            continue;
        for (k = 0; k < 9; k++)
            gmax = fmax(gmax, fabs(sa.grad_ned_ps[k]));
        for (m = 0; m < 2; m++) {
            if (ws_wind_sample_at(w[m], t0 + 30.0, X, &s) != WS_OK)
                continue;
            for (k = 0; k < 3; k++) {
                double d = s.wind_ned_mps[k] - sa.wind_ned_mps[k];
                ew[m] += d * d;
                wmax[m] = fmax(wmax[m], fabs(d));
                d = s.dwdt_ned_mps2[k] - sa.dwdt_ned_mps2[k];
                et[m] += d * d;
            }
            for (k = 0; k < 9; k++) {
                double d = s.grad_ned_ps[k] - sa.grad_ned_ps[k];
                eg[m] += d * d;
                gm[m] = fmax(gm[m], fabs(d));
            }
        }
    }
    printf("field error vs the analytic cells, %d random points, z 0..1 km, "
           "t = 1847 + 30 s:\n", n);
    printf("  (largest analytic gradient term at these points %.4f 1/s)\n",
           gmax);
    for (m = 0; m < 2; m++)
        printf("  %-9s  wind rms %.4f max %.4f m/s | gradient rms %.2e "
               "max %.2e 1/s | dW/dt rms %.2e m/s^2\n",
               m ? "tricubic" : "trilinear", sqrt(ew[m] / (3.0 * n)),
               wmax[m], sqrt(eg[m] / (9.0 * n)), gm[m],
               sqrt(et[m] / (3.0 * n)));
}

int main(void)
{
    ws_grid *g = NULL;
    ws_wind *truth = NULL, *gw[2] = {NULL, NULL};
    ws_aircraft ac;
    ws_jaws_path ab;
    ws_error err;
    ws_sim_config cfg;
    ws_sim *still = NULL;
    ws_state x0;
    ws_controls u;
    static track tr[3][3];
    const double rtols[3] = {0.0, 1e-8, 1e-6};
    counted ctx[3];
    const double V = 70.0, gamma = -3.0 * DEG, before = 5000.0;
    double t0, dh, dv;
    int m, integ, ninteg;
    const char *const names[3] = {"analytic", "trilinear", "tricubic"};

    if (ws_jaws_synth("ALL", &g, &err) != WS_OK ||
        ws_jaws_wind_create_analytic(&truth, &err) != WS_OK) {
        fprintf(stderr, "grid_smooth_flight: %s\n", err.message);
        return 1;
    }
    for (m = 0; m < 2; m++) {
        ws_grid_wind_opts o;
        ws_grid_wind_opts_init(&o);
        o.interp = m ? WS_INTERP_TRICUBIC : WS_INTERP_TRILINEAR;
        o.outside = WS_OUTSIDE_CLAMP;
        o.time_clamp = 1;
        if (ws_wind_create_grid(g, &o, &gw[m], &err) != WS_OK) {
            fprintf(stderr, "grid_smooth_flight: %s\n", err.message);
            return 1;
        }
    }
    t0 = ws_jaws_snapshot_time(1);
    printf("grid_smooth_flight: SYNTHETIC JAWS-like grid (not JAWS data)\n");
    field_errors(truth, (const ws_wind **)gw, t0);

    /* trim in still air */
    ws_aircraft_generic(&ac);
    ws_jaws_path_get("AB", &ab);
    ws_sim_config_init(&cfg);
    cfg.field_elevation_m = 1600.0;
    if (ws_sim_create(&cfg, &ac, NULL, &still, &err) != WS_OK ||
        trim(still, V, gamma, ab.azimuth_rad, &x0, &u)) {
        fprintf(stderr, "grid_smooth_flight: trim failed\n");
        return 1;
    }
    ws_sim_free(still);
    /* start `before` m ahead of the centre crossing, on the glide slope */
    x0.pos_ned_m[0] = ab.ref_ned_m[0] - before * cos(ab.azimuth_rad);
    x0.pos_ned_m[1] = ab.ref_ned_m[1] - before * sin(ab.azimuth_rad);
    x0.pos_ned_m[2] = -(ab.z0_approach_m + before * tan(-gamma));
    printf("flight: path AB, start %.0f m before the centre at h = %.0f m, "
           "V = %.0f m/s, trim alpha %.2f deg, thrust %.0f N, open loop\n",
           before, -x0.pos_ned_m[2], V,
           (x0.euler_rad[1] - gamma) / DEG, x0.thrust_N);

    ninteg = ws_has_feature(WS_FEATURE_CVODE) ? 3 : 1;
    ctx[0].inner = truth;
    ctx[1].inner = gw[0];
    ctx[2].inner = gw[1];
    for (m = 0; m < 3; m++)
        ctx[m].t_offset_s = t0;
    for (integ = 0; integ < ninteg; integ++) {
        if (integ)
            printf("CVODE (rtol %g, 0.5 s frames):\n", rtols[integ]);
        else
            printf("RK4 (0.02 s):\n");
        for (m = 0; m < 3; m++) {
            int rep;
            double best = 1e30;
            for (rep = 0; rep < 5; rep++) {
                clock_t c0 = clock();
                if (fly(&ac, integ ? WS_INTEG_CVODE : WS_INTEG_RK4,
                        rtols[integ], integ ? 0.5 : 0.02, &ctx[m], &x0, &u,
                        &tr[m][integ]))
                    return 1;
                best = fmin(best, 1e3 * (double)(clock() - c0) /
                                      CLOCKS_PER_SEC);
            }
            tr[m][integ].cpu_ms = best;
            printf("  %-9s  %5.1f s  min h %6.1f m  min V %5.2f m/s  wind "
                   "evaluations %7ld  cpu %6.2f ms%s\n",
                   names[m], tr[m][integ].t[tr[m][integ].n - 1],
                   tr[m][integ].hmin, tr[m][integ].vmin, tr[m][integ].calls,
                   tr[m][integ].cpu_ms,
                   tr[m][integ].ended_low ? "  (reached 5 m)" : "");
        }
        for (m = 1; m < 3; m++) {
            diff(&tr[m][integ], &tr[0][integ], &dh, &dv);
            printf("  %-9s vs analytic: max |dh| %.3f m, max |dV| %.4f m/s\n",
                   names[m], dh, dv);
        }
        diff(&tr[1][integ], &tr[2][integ], &dh, &dv);
        printf("  trilinear vs tricubic: max |dh| %.3f m, max |dV| %.4f m/s\n",
               dh, dv);
    }
    ws_wind_free(gw[0]);
    ws_wind_free(gw[1]);
    ws_wind_free(truth);
    ws_grid_free(g);
    return 0;
}
