/*
 * bench_grid.c -- speed of gridded winds (issue 3, item 7).
 *
 *   query  median ns per ws_wind_sample_at (wind + 9 gradients + dW/dt,
 *          with time interpolation between two snapshots) on a synthetic
 *          81 x 81 x 9 x 4 grid (the JAWS grid size), trilinear (target
 *          <= 40 ns) and tricubic; random points and points along a
 *          straight approach path (the access pattern of a flight).
 *   load   median ms to load four 81 x 81 x 9 Q16 single-snapshot files
 *          from a warm page cache (target <= 5 ms); also one nt = 4 file,
 *          and F32.
 *
 * The field is synthetic (smooth analytic, not JAWS data).  Files go to
 * /tmp (or $TMPDIR).  Run: make bench  (or build/bench/bench_grid)
 */
#define _POSIX_C_SOURCE 200809L
#include "windshear.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define NX 81
#define NY 81
#define NZ 9
#define NQ 4096
#define REPS 31

/* Thread CPU time: a busy machine (parallel builds) then stretches the
 * figures less than wall time would; the load figure is CPU time too
 * (warm cache, so the read is a memory copy). */
#ifndef WS_BENCH_CLOCK
#define WS_BENCH_CLOCK CLOCK_THREAD_CPUTIME_ID
#endif

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(WS_BENCH_CLOCK, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Median of n values (sorts v; v[0] is then the minimum). */
static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_d);
    return v[n / 2];
}

/* nt snapshots starting with snapshot `first` of the four (times 0, 120,
 * 300, 420 s). */
static ws_grid *synth(int32_t nt, int32_t first, int32_t storage)
{
    ws_grid_desc d;
    ws_grid *g = NULL;
    double times[4] = {0.0, 120.0, 300.0, 420.0};
    size_t n = (size_t)NX * NY * NZ, k;
    float *u = malloc(n * sizeof *u), *v = malloc(n * sizeof *v),
          *w = malloc(n * sizeof *w);
    int32_t it, ix, iy, iz;
    ws_grid_desc_init(&d);
    d.nx = NX;
    d.ny = NY;
    d.nz = NZ;
    d.nt = nt;
    d.spacing_m[0] = d.spacing_m[1] = 150.0;
    d.spacing_m[2] = 250.0;
    d.storage = storage;
    strcpy(d.name, "bench (synthetic)");
    if (ws_grid_create(&d, times + first, &g, NULL) != WS_OK)
        exit(1);
    for (it = 0; it < nt; it++) {
        for (iz = 0; iz < NZ; iz++)
            for (iy = 0; iy < NY; iy++)
                for (ix = 0; ix < NX; ix++) {
                    double x = ix * 150.0 - 6000.0, y = iy * 150.0 - 6000.0,
                           z = iz * 250.0, r = sqrt(x * x + y * y) + 1.0,
                           a = (1.0 + 0.1 * (it + first)) * 20.0 *
                               exp(-r / 2000.0) *
                               (1.0 - exp(-z / 300.0));
                    k = (size_t)ix + NX * ((size_t)iy + NY * (size_t)iz);
                    u[k] = (float)(a * x / r);
                    v[k] = (float)(a * y / r);
                    w[k] = (float)(-10.0 * exp(-r / 1500.0) * z / 2000.0);
                }
        ws_grid_set_var(g, WS_VAR_U, it, u);
        ws_grid_set_var(g, WS_VAR_V, it, v);
        ws_grid_set_var(g, WS_VAR_W, it, w);
    }
    free(u);
    free(v);
    free(w);
    return g;
}

static double bench_query(const ws_wind *wind, const double (*pos)[3],
                          const double *t, double *sink, double *best)
{
    double per[REPS];
    int r, i;
    ws_wind_sample s;
    for (r = 0; r < REPS; r++) {
        double t0 = now_s();
        for (i = 0; i < NQ; i++) {
            if (ws_wind_sample_at(wind, t[i], pos[i], &s) != WS_OK)
                exit(2);
            *sink += s.grad_ned_ps[4] + s.dwdt_ned_mps2[0];
        }
        per[r] = (now_s() - t0) / NQ * 1e9;
    }
    (void)median(per, REPS); /* sorts */
    *best = per[0];
    return per[REPS / 2];
}

/* Load nfiles (<= 4) files; join > 0 also joins them along time into one
 * grid (what a time-interpolated flight needs). */
static double bench_load(const char *const *paths, int nfiles, int join)
{
    double per[REPS];
    int r, f;
    for (r = 0; r < REPS; r++) {
        ws_grid *g[4] = {NULL, NULL, NULL, NULL}, *all = NULL;
        double t0 = now_s();
        for (f = 0; f < nfiles; f++) {
            ws_error e;
            if (ws_grid_load(paths[f], &g[f], &e) != WS_OK) {
                fprintf(stderr, "load: %s\n", e.message);
                exit(3);
            }
        }
        if (join &&
            ws_grid_join_time((const ws_grid *const *)g, nfiles, &all,
                              NULL) != WS_OK)
            exit(3);
        per[r] = (now_s() - t0) * 1e3;
        ws_grid_free(all);
        for (f = 0; f < nfiles; f++)
            ws_grid_free(g[f]);
    }
    return median(per, REPS);
}

int main(void)
{
    static double pos[NQ][3], path[NQ][3], tq[NQ];
    const char *tmp = getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
    char names[6][512];
    const char *four[4];
    ws_grid *g = synth(4, 0, WS_STORE_Q16), *g1[4];
    unsigned seed = 7;
    double sink = 0.0, ns, best;
    int i, interp, f;

    for (i = 0; i < NQ; i++) {
        int k;
        for (k = 0; k < 3; k++) {
            seed = seed * 1103515245u + 12345u;
            pos[i][k] = (seed >> 8) / 16777216.0;
        }
        /* F_E: north, east in [0, 12 km], down in [-2 km, 0] */
        pos[i][0] *= 12000.0;
        pos[i][1] *= 12000.0;
        pos[i][2] *= -2000.0;
        /* a 3-degree approach, 70 m/s, sampled at 100 Hz */
        path[i][0] = 1000.0 + 0.7 * i * 0.8;
        path[i][1] = 1000.0 + 0.7 * i * 0.6;
        path[i][2] = -(600.0 - 0.7 * i * 0.0524);
        tq[i] = 130.0 + 0.01 * i; /* inside the 2nd snapshot interval */
    }
    printf("bench_grid: synthetic %dx%dx%d grid, 4 snapshots, %d queries x "
           "%d reps, median (and minimum) of the per-rep means, thread CPU "
           "time\n",
           NX, NY, NZ, NQ, REPS);
    for (interp = 0; interp < 2; interp++) {
        ws_grid_wind_opts o;
        ws_wind *w = NULL;
        ws_grid_wind_opts_init(&o);
        o.interp = interp;
        if (ws_wind_create_grid(g, &o, &w, NULL) != WS_OK)
            return 1;
        ns = bench_query(w, (const double(*)[3])pos, tq, &sink, &best);
        printf("  query %-9s random points : %7.1f ns (min %6.1f)  (wind + "
               "9 gradients + dW/dt, time-interpolated)%s\n",
               interp ? "tricubic" : "trilinear", ns, best,
               interp ? "" : "  target <= 40 ns");
        ns = bench_query(w, (const double(*)[3])path, tq, &sink, &best);
        printf("  query %-9s along a path   : %7.1f ns (min %6.1f)\n",
               interp ? "tricubic" : "trilinear", ns, best);
        ws_wind_free(w);
    }

    /* four single-snapshot Q16 files (the four JAWS-like snapshots), one
     * nt = 4 Q16 file, four F32 files */
    for (f = 0; f < 4; f++) {
        g1[f] = synth(1, f, WS_STORE_Q16);
        snprintf(names[f], sizeof names[f], "%s/ws_bench_grid_%d.wsg", tmp,
                 f);
        four[f] = names[f];
        if (ws_grid_save(g1[f], names[f], NULL) != WS_OK)
            return 4;
    }
    snprintf(names[4], sizeof names[4], "%s/ws_bench_grid_nt4.wsg", tmp);
    if (ws_grid_save(g, names[4], NULL) != WS_OK)
        return 4;
    bench_load(four, 4, 0); /* warm the page cache */
    printf("  load  4 files 81x81x9 Q16     : %7.3f ms  target <= 5 ms\n",
           bench_load(four, 4, 0));
    printf("  load  4 files Q16 + join_time : %7.3f ms\n",
           bench_load(four, 4, 1));
    {
        const char *one[1];
        one[0] = names[4];
        printf("  load  1 file  81x81x9x4 Q16   : %7.3f ms\n",
               bench_load(one, 1, 0));
    }
    for (f = 0; f < 4; f++) {
        ws_grid_set_storage(g1[f], WS_STORE_F32);
        if (ws_grid_save(g1[f], names[f], NULL) != WS_OK)
            return 4;
    }
    bench_load(four, 4, 0);
    printf("  load  4 files 81x81x9 F32     : %7.3f ms\n",
           bench_load(four, 4, 0));
    /* the bundled synthetic JAWS-like files, when run from the tree */
    {
        const char *const jaws[4] = {"data/5AU1845.wsg", "data/5AU1847.wsg",
                                     "data/5AU1850.wsg", "data/5AU1852.wsg"};
        FILE *probe = fopen(jaws[0], "rb");
        if (probe) {
            fclose(probe);
            bench_load(jaws, 4, 0);
            printf("  load  data/5AU18xx.wsg (4)    : %7.3f ms  (bundled "
                   "synthetic set)\n",
                   bench_load(jaws, 4, 0));
        }
    }
    for (f = 0; f < 5; f++)
        remove(names[f]);
    for (f = 0; f < 4; f++)
        ws_grid_free(g1[f]);
    ws_grid_free(g);
    return sink == 12345.678 ? 1 : 0; /* keep the results live */
}
