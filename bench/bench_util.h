/*
 * bench_util.h -- what the benchmark programs share: the analytic wind
 * they fly through (a host callback with all the terms Eq. 2.6 needs),
 * a monotonic clock and the comparison for medians.  Include once per
 * program, after <math.h>, <string.h>, <time.h> and windshear.h, with
 * _POSIX_C_SOURCE defined for clock_gettime.
 */
#ifndef WS_BENCH_UTIL_H
#define WS_BENCH_UTIL_H

/* Sinusoids in space and time: wind, 4 non-zero gradient terms, dW/dt. */
static int wavy(void *ud, double t, const double X[3], ws_wind_sample *o)
{
    const double k = 2.0 * 3.14159265358979323846 / 2500.0;
    /* each sine and cosine once, as a host would write it */
    double ax = k * X[0] + 0.03 * t, sx = sin(ax), cx = cos(ax);
    double sy = sin(k * X[1]), cy = cos(k * X[1]);
    (void)ud;
    o->wind_ned_mps[0] = 8.0 * sx + 0.01 * X[2];
    o->wind_ned_mps[1] = 0.004 * X[0];
    o->wind_ned_mps[2] = 4.0 * cy;
    memset(o->grad_ned_ps, 0, sizeof o->grad_ned_ps);
    o->grad_ned_ps[0] = 8.0 * k * cx;
    o->grad_ned_ps[2] = 0.01;
    o->grad_ned_ps[3] = 0.004;
    o->grad_ned_ps[7] = -4.0 * k * sy;
    o->dwdt_ned_mps2[0] = 0.24 * cx;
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

#endif
