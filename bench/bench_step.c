/*
 * bench_step.c -- median ns per RK4 ws_step (one RK4 step of 4 derivative
 * evaluations) and per ws_derivatives call, generic aircraft, an analytic
 * wind with all gradients and dW/dt (a host callback: smooth sinusoids).
 * Target (issue 2): <= 500 ns per RK4 step.  Run: make bench
 */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "windshear.h"

#include "bench_util.h"

int main(void)
{
    ws_sim_config cfg;
    ws_aircraft ac;
    ws_wind *w;
    ws_sim *sim;
    ws_state x0, x, xd;
    ws_controls u;
    double step[31], der[31], wnd[31];
    int r, n, N = getenv("WS_BENCH_N") ? atoi(getenv("WS_BENCH_N")) : 20000;
    volatile double sink = 0.0;
    long bad = 0;

    ws_sim_config_init(&cfg);
    ws_aircraft_generic(&ac);
    ws_wind_create_callback(wavy, NULL, &w, NULL);
    ws_sim_create(&cfg, &ac, w, &sim, NULL);
    memset(&x0, 0, sizeof x0);
    x0.vel_air_body_mps[0] = 70.0;
    x0.vel_air_body_mps[2] = 8.0;
    x0.euler_rad[1] = 0.05;
    x0.pos_ned_m[2] = -600.0;
    x0.thrust_N = 60000.0;
    memset(&u, 0, sizeof u);
    u.thrust_cmd = 60000.0;
  for (int variant = 0; variant < 2; variant++) {
    if (variant == 1) {
        /* the same with a constant density: no pow() per evaluation */
        ws_sim_free(sim);
        cfg.density_mode = WS_DENSITY_CONSTANT;
        ws_sim_create(&cfg, &ac, w, &sim, NULL);
    }
    for (r = 0; r < 31; r++) {
        double t0;
        ws_sim_set_state(sim, &x0);
        t0 = now_ns();
        /* 10 s flights (500 steps) from the same start: every step must
         * succeed, or a failing (cheap) step would flatter the figure */
        for (n = 0; n < N; n++) {
            if (n % 500 == 0)
                ws_sim_set_state(sim, &x0);
            if (ws_step(sim, 0.02, &u) != WS_OK)  /* one RK4 step */
                bad++;
        }
        step[r] = (now_ns() - t0) / N;
        ws_sim_get_state(sim, &x);
        sink += x.pos_ned_m[0];
        t0 = now_ns();
        for (n = 0; n < N; n++) {
            x0.time_s = n * 1e-4;
            ws_derivatives(sim, &x0, &u, &xd, NULL);
            sink += xd.vel_air_body_mps[0];
        }
        der[r] = (now_ns() - t0) / N;
        t0 = now_ns();
        for (n = 0; n < N; n++) {
            ws_wind_sample ws_;
            double p[3] = {n * 0.1, 0.0, -600.0};
            ws_wind_sample_at(w, n * 1e-3, p, &ws_);
            sink += ws_.grad_ned_ps[0];
        }
        wnd[r] = (now_ns() - t0) / N;
    }
    x0.time_s = 0.0;
    if (variant == 1) {
        qsort(step, 31, sizeof(double), cmp);
        qsort(der, 31, sizeof(double), cmp);
        printf("bench_step: with WS_DENSITY_CONSTANT: RK4 ws_step median %.0f ns, "
               "ws_derivatives median %.0f ns\n", step[15], der[15]);
        break;
    }
    qsort(step, 31, sizeof(double), cmp);
    qsort(der, 31, sizeof(double), cmp);
    qsort(wnd, 31, sizeof(double), cmp);
    printf("bench_step: RK4 ws_step (1 substep, 4 evaluations): median %.0f ns "
           "(target <= 500)\n", step[15]);
    printf("bench_step: ws_derivatives:                        median %.0f ns\n",
           der[15]);
    printf("bench_step: of which the wind callback (1 sample):  median %.0f ns "
           "(4 per RK4 step)\n", wnd[15]);
  }
    ws_sim_free(sim);
    ws_wind_free(w);
    if (bad) {
        fprintf(stderr, "bench_step: %ld steps failed: figures invalid\n", bad);
        return 1;
    }
    return sink == 12345.0;
}
