/*
 * bench_turb.c -- cost of turbulence: median ns per wind sample of each
 * turbulence kind, and median ns per RK4 ws_step (one substep, 4
 * derivative evaluations) on a constant wind and on an analytic wind, with
 * and without turbulence summed on (ws_wind_create_sum).
 * Target (issue 6): turbulence adds under half the cost of a step.
 * Run: make bench   (WS_BENCH_N sets the repetitions per timing run)
 *
 * Load-independent cross-check (instruction counts):
 *   valgrind --tool=callgrind --callgrind-out-file=/dev/null \
 *       build/bench/bench_turb steps KIND N
 * runs N RK4 steps of one configuration and nothing else; KIND is one of
 * constant or grid (the synthetic JAWS-like 1850 grid, trilinear), alone
 * or followed by +zero, +mil, +field16/32/64/128 (e.g. grid+mil).
 * (Ir(N2) - Ir(N1)) / (N2 - N1) is the instruction count per step.
 */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <stdint.h>

#include "windshear.h"

#define RUNS 21

#include "bench_util.h"

static volatile double sink;
static long failed_steps;   /* bench program only: not library state */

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

static ws_sim *make_sim(const ws_wind *w, ws_state *x0, ws_controls *u)
{
    ws_sim_config cfg;
    ws_aircraft ac;
    ws_sim *sim;
    ws_sim_config_init(&cfg);
    ws_aircraft_generic(&ac);
    if (ws_sim_create(&cfg, &ac, w, &sim, NULL) != WS_OK)
        return NULL;
    memset(x0, 0, sizeof *x0);
    x0->vel_air_body_mps[0] = 70.0;
    x0->vel_air_body_mps[2] = 8.0;
    x0->euler_rad[1] = 0.05;
    x0->pos_ned_m[0] = -5850.0; /* the synthetic JAWS-like centre (grid) */
    x0->pos_ned_m[1] = 5250.0;
    x0->pos_ned_m[2] = -300.0;
    x0->thrust_N = 60000.0;
    memset(u, 0, sizeof *u);
    u->thrust_cmd = 60000.0;
    return sim;
}

static double time_steps(ws_sim *sim, const ws_state *x0,
                         const ws_controls *u, int N)
{
    ws_state x;
    double t0;
    int n;
    ws_sim_set_state(sim, x0);
    t0 = now_ns();
    /* 10 s flights from the same start: a failing step (below ground,
     * outside the grid) is cheap and would flatter the figure */
    for (n = 0; n < N; n++) {
        if (n % 500 == 499)
            ws_sim_set_state(sim, x0);
        if (ws_step(sim, 0.02, u) != WS_OK) /* one RK4 step */
            failed_steps++;
    }
    t0 = (now_ns() - t0) / N;
    ws_sim_get_state(sim, &x);
    sink += x.pos_ned_m[0];
    return t0;
}

/* Median ns per step of the base wind and of base + turbulence, timed in
 * alternation (A B A B ...) so that load drift on a shared machine hits
 * both alike. */
static void bench_pair(const ws_wind *base, const ws_wind *with, int N,
                       double *t_base, double *t_with, double *min_base,
                       double *min_with)
{
    ws_state xa, xb;
    ws_controls ua, ub;
    ws_sim *a = make_sim(base, &xa, &ua), *b = make_sim(with, &xb, &ub);
    double ta[RUNS], tb[RUNS];
    int r;
    for (r = 0; r < RUNS; r++) {
        ta[r] = time_steps(a, &xa, &ua, N);
        tb[r] = time_steps(b, &xb, &ub, N);
    }
    qsort(ta, RUNS, sizeof ta[0], cmp);
    qsort(tb, RUNS, sizeof tb[0], cmp);
    *t_base = ta[RUNS / 2];
    *t_with = tb[RUNS / 2];
    *min_base = ta[0];
    *min_with = tb[0];
    ws_sim_free(a);
    ws_sim_free(b);
}

/* Context for doc/theory-turbulence.md: what the presets give (not timed). */
static void print_presets(void)
{
    static const char *sev[4] = {"none", "light", "moderate", "severe"};
    double lmins[4] = {10.0, 30.0, 75.0, 150.0};
    int s, f, i;
    printf("bench_turb: MIL-F-8785C along-track presets at 300 m (984 ft), "
           "b = 32.9 m\n");
    for (f = 0; f < 2; f++)
        for (s = 1; s <= 3; s++) {
            ws_turb_params tp;
            ws_turb_info in;
            ws_wind *w;
            ws_turb_params_init(&tp);
            tp.form = f;
            tp.w20_mps = ws_turb_w20_mps(s);
            if (ws_wind_create_turb_mil(&tp, &w, NULL) != WS_OK)
                continue;
            ws_turb_get_info(w, &in);
            printf("  %-10s %-8s sigma u,v,w %.3f %.3f %.3f m/s  L %.0f %.0f "
                   "%.0f m  sigma p,q,r %.4f %.4f %.4f rad/s  gain %.3f %.3f "
                   "%.3f %.3f  nodes %d dx %.3f m\n",
                   f ? "vonKarman" : "Dryden", sev[s], in.sigma_mps[0],
                   in.sigma_mps[1], in.sigma_mps[2], in.scale_m[0],
                   in.scale_m[1], in.scale_m[2], in.sigma_p_radps,
                   in.sigma_q_radps, in.sigma_r_radps, in.band_gain[0],
                   in.band_gain[1], in.band_gain[2], in.band_gain[3],
                   (int)in.n_nodes, in.spacing_m);
            ws_wind_free(w);
        }
    printf("bench_turb: spatial field presets at 300 m, 128 modes, lambda_max "
           "20 L: rms of one gradient term (1/s)\n");
    printf("  severity   sigma   L      lmin=10m  30m      75m      150m\n");
    for (s = 1; s <= 3; s++) {
        ws_turb_field_params fp;
        ws_turb_field_params_init(&fp);
        ws_turb_field_preset(&fp, s, 300.0);
        printf("  %-9s %6.3f %6.1f", sev[s], fp.sigma_mps, fp.scale_m);
        for (i = 0; i < 4; i++) {
            ws_turb_field_info in;
            ws_wind *w;
            fp.wavelength_min_m = lmins[i];
            if (ws_wind_create_turb_field(&fp, &w, NULL) != WS_OK)
                continue;
            ws_turb_field_get_info(w, &in);
            printf("  %.4f", in.grad_rms_ps);
            ws_wind_free(w);
        }
        printf("\n");
    }
    printf("bench_turb: sub-grid part only (full-spectrum densities in "
           "lambda_min .. 300 m = twice the 150 m grid spacing: sigma /= "
           "sqrt(spectrum_gain)), 128 modes\n");
    printf("  severity   lmin   sigma_band  grad_rms (1/s)\n");
    for (s = 1; s <= 3; s++)
        for (i = 0; i < 2; i++) {
            ws_turb_field_params fp;
            ws_turb_field_info in;
            ws_wind *w;
            ws_turb_field_params_init(&fp);
            ws_turb_field_preset(&fp, s, 300.0);
            fp.wavelength_min_m = lmins[i];
            fp.wavelength_max_m = 300.0;
            if (ws_wind_create_turb_field(&fp, &w, NULL) != WS_OK)
                continue;
            ws_turb_field_get_info(w, &in);
            ws_wind_free(w);
            fp.sigma_mps /= sqrt(in.spectrum_gain);
            if (ws_wind_create_turb_field(&fp, &w, NULL) != WS_OK)
                continue;
            ws_turb_field_get_info(w, &in);
            printf("  %-9s %5.0f   %7.3f     %.4f\n", sev[s], lmins[i],
                   in.sigma_mps, in.grad_rms_ps);
            ws_wind_free(w);
        }
}

/* The synthetic JAWS-like 1850 grid as a trilinear, clamped wind. */
static ws_wind *make_grid_wind(ws_grid **g)
{
    ws_grid_wind_opts o;
    ws_wind *w = NULL;
    if (ws_jaws_synth("5AU1850", g, NULL) != WS_OK)
        return NULL;
    ws_grid_wind_opts_init(&o);
    o.outside = WS_OUTSIDE_CLAMP;
    o.time_clamp = 1;
    if (ws_wind_create_grid(*g, &o, &w, NULL) != WS_OK)
        return NULL;
    return w;
}

static int steps_only(const char *kind, int N)
{
    double mean[3] = {-5.0, 2.0, 0.0}, nothing[3] = {0.0, 0.0, 0.0};
    ws_wind *cst, *extra = NULL, *sum = NULL;
    const ws_wind *parts[2];
    ws_state x0;
    ws_controls u;
    ws_sim *sim;
    ws_turb_params tp;
    ws_turb_field_params fp;
    ws_grid *g = NULL;
    if (strncmp(kind, "grid", 4) == 0) {
        cst = make_grid_wind(&g);
        if (!cst)
            return 3;
        kind += 4; /* "grid+mil" -> "+mil" handled as "constant+mil" */
    } else if (strncmp(kind, "constant", 8) == 0) {
        ws_wind_create_constant(mean, &cst, NULL);
        kind += 8;
    } else {
        fprintf(stderr, "unknown kind %s\n", kind);
        return 2;
    }
    if (strcmp(kind, "+zero") == 0) {
        ws_wind_create_constant(nothing, &extra, NULL);
    } else if (strcmp(kind, "+mil") == 0) {
        ws_turb_params_init(&tp);
        ws_wind_create_turb_mil(&tp, &extra, NULL);
    } else if (strncmp(kind, "+field", 6) == 0) {
        ws_turb_field_params_init(&fp);
        fp.n_modes = atoi(kind + 6);
        ws_wind_create_turb_field(&fp, &extra, NULL);
    } else if (kind[0] != '\0') {
        fprintf(stderr, "unknown kind %s\n", kind);
        return 2;
    }
    if (extra) {
        parts[0] = cst;
        parts[1] = extra;
        ws_wind_create_sum(parts, 2, &sum, NULL);
    }
    sim = make_sim(sum ? sum : cst, &x0, &u);
    time_steps(sim, &x0, &u, N);
    ws_sim_free(sim);
    ws_wind_free(sum);
    ws_wind_free(extra);
    ws_wind_free(cst);
    ws_grid_free(g);
    return 0;
}

int main(int argc, char **argv)
{
    int N = getenv("WS_BENCH_N") ? atoi(getenv("WS_BENCH_N")) : 20000;
    double zero[3] = {-5.0, 2.0, 0.0};
    ws_wind *cst, *ana, *grd, *dry, *vk, *fld[5], *sum, *zc;
    ws_grid *grid = NULL;
    double nothing[3] = {0.0, 0.0, 0.0};
    const ws_wind *parts[2];
    ws_turb_params tp;
    ws_turb_field_params fp;
    int modes[5] = {16, 32, 64, 128, 256}, i, b;
    double base[3], with;

    if (argc == 4 && strcmp(argv[1], "steps") == 0)
        return steps_only(argv[2], atoi(argv[3]));
    print_presets();
    ws_wind_create_constant(zero, &cst, NULL);
    ws_wind_create_callback(wavy, NULL, &ana, NULL);
    ws_wind_create_constant(nothing, &zc, NULL); /* sum overhead only */
    grd = make_grid_wind(&grid);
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

    printf("bench_turb: ns per RK4 ws_step (1 substep = 4 wind samples), "
           "base and base + turbulence timed alternately; median (min) of "
           "%d runs; 'adds' from the medians (from the minima)\n", RUNS);
    for (b = 0; b < 3; b++) {
        const ws_wind *mean = b == 0 ? cst : b == 1 ? ana : grd;
        const char *name = b == 0 ? "constant" : b == 1 ? "analytic" : "grid";
        if (!mean)
            continue;
        parts[0] = mean;
        for (i = -2; i < 5; i++) {
            double mb, mw;
            char label[40];
            parts[1] = i == -2 ? zc : i == -1 ? dry : fld[i];
            ws_wind_create_sum(parts, 2, &sum, NULL);
            bench_pair(mean, sum, i < 0 ? N : N / 4, &base[b], &with, &mb,
                       &mw);
            if (i == -2)
                sprintf(label, "+ zero constant");
            else if (i == -1)
                sprintf(label, "+ MIL Dryden");
            else
                sprintf(label, "+ field %3d modes", modes[i]);
            printf("  %-8s %6.0f (%6.0f)  %-18s %7.0f (%7.0f)  adds %5.0f %% "
                   "(%5.0f %%)%s\n", name, base[b], mb, label, with, mw,
                   100 * (with - base[b]) / base[b], 100 * (mw - mb) / mb,
                   i == -1 ? "  target < 50 %" : "");
            ws_wind_free(sum);
        }
    }
    for (i = 0; i < 5; i++)
        ws_wind_free(fld[i]);
    ws_wind_free(vk);
    ws_wind_free(dry);
    ws_wind_free(ana);
    ws_wind_free(cst);
    ws_wind_free(zc);
    ws_wind_free(grd);
    ws_grid_free(grid);
    if (failed_steps) {
        fprintf(stderr, "bench_turb: %ld steps failed: step figures invalid\n",
                failed_steps);
        return 1;
    }
    return sink == 12345.0;
}
