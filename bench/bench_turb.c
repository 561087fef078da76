/*
 * bench_turb.c -- cost of turbulence: median ns per wind sample of each
 * turbulence kind, and median ns per RK4 ws_step (one substep, 4
 * derivative evaluations) on a constant wind and on an analytic wind, with
 * and without turbulence summed on (ws_wind_create_sum).
 * Target (issue 6): turbulence adds under half the cost of a step.
 * Run: make bench   (WS_BENCH_N sets the repetitions per timing run)
 */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "windshear.h"

#define RUNS 15

static int wavy(void *ud, double t, const double X[3], ws_wind_sample *o)
{
    const double k = 2.0 * 3.14159265358979323846 / 2500.0;
    (void)ud;
    o->wind_ned_mps[0] = 8.0 * sin(k * X[0] + 0.03 * t) + 0.01 * X[2];
    o->wind_ned_mps[1] = 0.004 * X[0];
    o->wind_ned_mps[2] = 4.0 * cos(k * X[1]);
    memset(o->grad_ned_ps, 0, sizeof o->grad_ned_ps);
    o->grad_ned_ps[0] = 8.0 * k * cos(k * X[0] + 0.03 * t);
    o->grad_ned_ps[2] = 0.01;
    o->grad_ned_ps[3] = 0.004;
    o->grad_ned_ps[7] = -4.0 * k * sin(k * X[1]);
    o->dwdt_ned_mps2[0] = 0.24 * cos(k * X[0] + 0.03 * t);
    o->dwdt_ned_mps2[1] = 0.0;
    o->dwdt_ned_mps2[2] = 0.0;
    return 0;
}

static double now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e9 + ts.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static volatile double sink;

static double bench_sample(const ws_wind *w, int N)
{
    double t[RUNS];
    int r, n;
    for (r = 0; r < RUNS; r++) {
        double t0 = now_ns();
        for (n = 0; n < N; n++) {
            double pos[3] = {70.0 * 0.005 * n, 0.3 * n, -300.0};
            ws_wind_sample s;
            ws_wind_sample_at(w, 0.005 * n, pos, &s);
            sink += s.wind_ned_mps[0] + s.grad_ned_ps[5];
        }
        t[r] = (now_ns() - t0) / N;
    }
    qsort(t, RUNS, sizeof t[0], cmp);
    return t[RUNS / 2];
}

static double bench_step(const ws_wind *w, int N)
{
    ws_sim_config cfg;
    ws_aircraft ac;
    ws_sim *sim;
    ws_state x0, x;
    ws_controls u;
    double t[RUNS];
    int r, n;
    ws_sim_config_init(&cfg);
    ws_aircraft_generic(&ac);
    if (ws_sim_create(&cfg, &ac, w, &sim, NULL) != WS_OK)
        return NAN;
    memset(&x0, 0, sizeof x0);
    x0.vel_air_body_mps[0] = 70.0;
    x0.vel_air_body_mps[2] = 8.0;
    x0.euler_rad[1] = 0.05;
    x0.pos_ned_m[2] = -300.0;
    x0.thrust_N = 60000.0;
    memset(&u, 0, sizeof u);
    u.thrust_cmd = 60000.0;
    for (r = 0; r < RUNS; r++) {
        double t0;
        ws_sim_set_state(sim, &x0);
        t0 = now_ns();
        for (n = 0; n < N; n++)
            ws_step(sim, 0.02, &u); /* max_substep 0.02: one RK4 step */
        t[r] = (now_ns() - t0) / N;
        ws_sim_get_state(sim, &x);
        sink += x.pos_ned_m[0];
    }
    ws_sim_free(sim);
    qsort(t, RUNS, sizeof t[0], cmp);
    return t[RUNS / 2];
}

int main(void)
{
    int N = getenv("WS_BENCH_N") ? atoi(getenv("WS_BENCH_N")) : 20000;
    double zero[3] = {-5.0, 2.0, 0.0};
    ws_wind *cst, *ana, *dry, *vk, *fld[5], *sum;
    const ws_wind *parts[2];
    ws_turb_params tp;
    ws_turb_field_params fp;
    int modes[5] = {16, 32, 64, 128, 256}, i, b;
    double base[2], with;

    ws_wind_create_constant(zero, &cst, NULL);
    ws_wind_create_callback(wavy, NULL, &ana, NULL);
    ws_turb_params_init(&tp); /* moderate, 300 m, Dryden, TRACK clock */
    ws_wind_create_turb_mil(&tp, &dry, NULL);
    tp.form = WS_TURB_VON_KARMAN;
    ws_wind_create_turb_mil(&tp, &vk, NULL);
    for (i = 0; i < 5; i++) {
        ws_turb_field_params_init(&fp);
        fp.n_modes = modes[i];
        ws_wind_create_turb_field(&fp, &fld[i], NULL);
    }

    printf("bench_turb: ns per wind sample (median of %d runs of %d)\n",
           RUNS, N);
    printf("  constant                          %7.1f\n", bench_sample(cst, N));
    printf("  analytic (callback)               %7.1f\n", bench_sample(ana, N));
    printf("  MIL Dryden (along-track)          %7.1f\n", bench_sample(dry, N));
    printf("  MIL von Karman (along-track)      %7.1f\n", bench_sample(vk, N));
    for (i = 0; i < 5; i++)
        printf("  spatial field, %3d modes          %7.1f\n", modes[i],
               bench_sample(fld[i], N / 4));

    printf("bench_turb: ns per RK4 ws_step (1 substep = 4 wind samples)\n");
    for (b = 0; b < 2; b++) {
        const ws_wind *mean = b == 0 ? cst : ana;
        const char *name = b == 0 ? "constant" : "analytic";
        base[b] = bench_step(mean, N);
        printf("  %-8s alone                      %7.0f\n", name, base[b]);
        parts[0] = mean;
        parts[1] = dry;
        ws_wind_create_sum(parts, 2, &sum, NULL);
        with = bench_step(sum, N);
        printf("  %-8s + MIL Dryden               %7.0f  (adds %3.0f %%, "
               "target < 50 %%)\n", name, with, 100 * (with - base[b]) / base[b]);
        ws_wind_free(sum);
        for (i = 0; i < 5; i++) {
            parts[1] = fld[i];
            ws_wind_create_sum(parts, 2, &sum, NULL);
            with = bench_step(sum, N / 4);
            printf("  %-8s + field %3d modes          %7.0f  (adds %4.0f %%)\n",
                   name, modes[i], with, 100 * (with - base[b]) / base[b]);
            ws_wind_free(sum);
        }
    }
    for (i = 0; i < 5; i++)
        ws_wind_free(fld[i]);
    ws_wind_free(vk);
    ws_wind_free(dry);
    ws_wind_free(ana);
    ws_wind_free(cst);
    return sink == 12345.0;
}
