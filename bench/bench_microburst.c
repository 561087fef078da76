/*
 * bench_microburst.c -- ns per analytic microburst query (wind + 9
 * gradients + dW/dt through ws_wind_sample_at), median of 15 runs over
 * 4096 fixed pseudo-random points: within 3 km of a single cell's centre
 * (every query a full evaluation), or over the whole JAWS box for the
 * 13-cell SYNTHETIC JAWS-like field (deterministic exp; far cells skipped).  Figures go in doc/performance.md.
 *
 *   make bench   (or build/bench/bench_microburst)
 */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "windshear.h"

#define NPTS 4096
#define REPS 15

static double now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double box[NPTS][4];   /* the JAWS box */
static double near[NPTS][4];  /* within 3 km of the cell centre */
static double (*pts)[4] = box;

static double bench(const char *label, const ws_wind *w)
{
    double runs[REPS], sink = 0.0;
    int r, k;
    ws_wind_sample s;
    for (r = 0; r < REPS; r++) {
        double t0 = now_ns();
        for (k = 0; k < NPTS; k++) {
            if (ws_wind_sample_at(w, pts[k][3], pts[k], &s) != WS_OK) {
                fprintf(stderr, "query failed\n");
                exit(1);
            }
            sink += s.wind_ned_mps[0] + s.grad_ned_ps[4] + s.dwdt_ned_mps2[2];
        }
        runs[r] = (now_ns() - t0) / NPTS;
    }
    qsort(runs, REPS, sizeof runs[0], cmp);
    printf("bench_microburst: %-44s median %7.1f ns/query (min %.1f)%s\n",
           label, runs[REPS / 2], runs[0], sink == 12345.678 ? "!" : "");
    return runs[REPS / 2];
}

int main(void)
{
    ws_microburst_cell c[2];
    ws_wind *w;
    uint64_t s = 12345;
    int k, m;
    for (k = 0; k < NPTS; k++) {
        for (m = 0; m < 4; m++) {
            s = s * UINT64_C(6364136223846793005) + UINT64_C(1442695040888963407);
            box[k][m] = (double)(s >> 11) / 9007199254740992.0;
        }
        /* the JAWS box: N -12..0 km, E 0..12 km, 0..2 km up; t in 1845-1852 */
        near[k][0] = -5850.0 + 6000.0 * (box[k][0] - 0.5);
        near[k][1] = 5250.0 + 6000.0 * (box[k][1] - 0.5);
        near[k][2] = -2000.0 * box[k][2];
        near[k][3] = 67500.0 + 420.0 * box[k][3];
        box[k][0] = -12000.0 * box[k][0];
        box[k][1] = 12000.0 * box[k][1];
        box[k][2] = -2000.0 * box[k][2];
        box[k][3] = near[k][3];
    }
    pts = near; /* every query a full evaluation (no far-field cut-off) */
    for (m = WS_MB_OSEGUERA_BOWLES; m <= WS_MB_VICROY; m++) {
        ws_microburst_cell_init(&c[0], m);
        c[0].center_ned_m[0] = -5850.0;
        c[0].center_ned_m[1] = 5250.0;
        if (ws_wind_create_microburst(c, 1, NULL, &w, NULL) != WS_OK)
            return 1;
        bench(m == 1 ? "Oseguera-Bowles, 1 cell, published form"
                     : "Vicroy, 1 cell, published form", w);
        ws_wind_free(w);
        c[0].taper_height_m = 1200.0;
        c[0].stretch_major = 1.35;
        c[0].stretch_minor = 1 / 1.35;
        c[0].axis_azimuth_rad = 2.356;
        c[0].drift_ned_mps[0] = 0.5;
        c[0].t_ref_s = 67620; /* centre at its place at 18:47 */
        c[0].t_start_s = 67260;
        c[0].t_peak_s = 67620;
        c[0].t_decay_s = 67800;
        c[0].t_end_s = 68400;
        if (ws_wind_create_microburst(c, 1, NULL, &w, NULL) != WS_OK)
            return 1;
        bench(m == 1 ? "Oseguera-Bowles, 1 cell, all extensions"
                     : "Vicroy, 1 cell, all extensions", w);
        ws_wind_free(w);
    }
    pts = box;
    if (ws_jaws_wind_create_analytic(&w, NULL) != WS_OK)
        return 1;
    bench("SYNTHETIC JAWS-like analytic field (13 cells)", w);
    ws_wind_free(w);
    return 0;
}
