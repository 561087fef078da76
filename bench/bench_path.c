/*
 * bench_path.c -- ws_path_diagnostics on long inputs: a level path north
 * at 100 m and 70 m/s through the benchmarks' host-callback wind
 * (bench_util.h: sinusoids, 2.5 km wavelength), with the 1 km running
 * mean of F.  Prints the wall time per call (median
 * of 5) and the 1 km peak for 1e3 points at 10 m, 1e4 at 1 m and 1e5 at
 * 1 cm (the last: the whole path is inside one window).
 * Run: make bench, or ./build/bench/bench_path N DS_M [RUNS] for one size.
 */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "windshear.h"

#include "bench_util.h"

#define RUNS_MAX 5

static int run(const ws_wind *w, int n, double ds, int runs)
{
    const double start[3] = {-4000.0, 0.0, -100.0};
    ws_path_point *p = malloc(sizeof *p * (size_t)n);
    double t[RUNS_MAX], peak = -1e300;
    int r, k;
    if (!p)
        return 1;
    for (r = 0; r < runs; r++) {
        double t0 = now_ns();
        if (ws_path_diagnostics(w, 0.0, start, 0.0, 0.0, 70.0, ds, n, p,
                                NULL) != WS_OK) {
            free(p);
            return 1;
        }
        t[r] = (now_ns() - t0) * 1e-9;
    }
    for (k = 0; k < n; k++)
        if (p[k].status == WS_OK && p[k].f_factor_1km > peak)
            peak = p[k].f_factor_1km;
    qsort(t, (size_t)runs, sizeof t[0], cmp);
    printf("ws_path_diagnostics  n = %6d, ds = %5g m: %9.4f s per call "
           "(median of %d); 1 km peak F %.6f\n", n, ds, t[runs / 2], runs,
           peak);
    free(p);
    return 0;
}

int main(int argc, char **argv)
{
    ws_wind *w;
    int rc = 0;
    if (ws_wind_create_callback(wavy, NULL, &w, NULL) != WS_OK)
        return 1;
    if (argc == 3 || argc == 4) {
        int runs = argc == 4 ? atoi(argv[3]) : RUNS_MAX;
        if (runs < 1 || runs > RUNS_MAX || atoi(argv[1]) < 1)
            return 2;
        rc = run(w, atoi(argv[1]), atof(argv[2]), runs);
    } else {
        rc |= run(w, 1000, 10.0, RUNS_MAX);
        rc |= run(w, 10000, 1.0, RUNS_MAX);
        rc |= run(w, 100000, 0.01, RUNS_MAX);
    }
    ws_wind_free(w);
    return rc;
}
