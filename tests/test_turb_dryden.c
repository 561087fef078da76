/*
 * test_turb_dryden.c -- MIL-F-8785C time-domain (along-track) turbulence.
 *
 * The expected spectra below are written out from MIL-F-8785C here, not
 * taken from the library, and every statistical tolerance is derived from
 * the number of independent spectral samples (stated at each check).
 */
#include "test_util.h"

#include <stdlib.h>

#define FT 0.3048
#define KT (1852.0 / 3600.0)
#define PI 3.14159265358979323846

/* ---- independent model: one-sided spatial PSDs, rad/m --------------- */
static double psd_model(int form, int ch, const ws_turb_info *in, double b,
                        double om)
{
    double su = in->sigma_mps[0], sv = in->sigma_mps[1], sw = in->sigma_mps[2];
    double Lu = in->scale_m[0], Lv = in->scale_m[1], Lw = in->scale_m[2];
    double x, pw, pv;
    if (form == WS_TURB_DRYDEN) {
        x = Lw * om;
        pw = sw * sw * Lw / PI * (1 + 3 * x * x) / ((1 + x * x) * (1 + x * x));
        x = Lv * om;
        pv = sv * sv * Lv / PI * (1 + 3 * x * x) / ((1 + x * x) * (1 + x * x));
    } else {
        x = 1.339 * Lw * om;
        pw = sw * sw * Lw / PI * (1 + 8.0 / 3.0 * x * x) /
             pow(1 + x * x, 11.0 / 6.0);
        x = 1.339 * Lv * om;
        pv = sv * sv * Lv / PI * (1 + 8.0 / 3.0 * x * x) /
             pow(1 + x * x, 11.0 / 6.0);
    }
    switch (ch) {
    case 0:
        if (form == WS_TURB_DRYDEN)
            return su * su * 2 * Lu / PI / (1 + Lu * Lu * om * om);
        x = 1.339 * Lu * om;
        return su * su * 2 * Lu / PI / pow(1 + x * x, 5.0 / 6.0);
    case 1: return pv;
    case 2: return pw;
    case 3: {
        double c = 4 * b / PI;
        return sw * sw / Lw * 0.8 * pow(PI * Lw / (4 * b), 1.0 / 3.0) /
               (1 + c * c * om * om);
    }
    case 4: {
        double c = 4 * b / PI;
        return om * om / (1 + c * c * om * om) * pw;
    }
    default: {
        double c = 3 * b / PI;
        return om * om / (1 + c * c * om * om) * pv;
    }
    }
}

/* small radix-2 FFT (forward, n <= 1024), for the Welch estimate */
static void fft(double *re, double *im, int n)
{
    static double twr[512], twi[512]; /* test-local tables */
    static int tn = 0;
    int i, j = 0, len;
    if (tn != n) {
        for (i = 0; i < n / 2; i++) {
            twr[i] = cos(-2 * PI * i / n);
            twi[i] = sin(-2 * PI * i / n);
        }
        tn = n;
    }
    for (i = 1; i < n; i++) {
        int bit = n >> 1;
        for (; j & bit; bit >>= 1)
            j ^= bit;
        j ^= bit;
        if (i < j) {
            double t = re[i]; re[i] = re[j]; re[j] = t;
            t = im[i]; im[i] = im[j]; im[j] = t;
        }
    }
    for (len = 2; len <= n; len <<= 1) {
        int step = n / len;
        for (i = 0; i < n; i += len) {
            int k;
            for (k = 0; k < len / 2; k++) {
                double wr = twr[k * step], wi = twi[k * step];
                double xr = re[i + k + len / 2] * wr - im[i + k + len / 2] * wi;
                double xi = re[i + k + len / 2] * wi + im[i + k + len / 2] * wr;
                re[i + k + len / 2] = re[i + k] - xr;
                im[i + k + len / 2] = im[i + k] - xi;
                re[i + k] += xr;
                im[i + k] += xi;
            }
        }
    }
}

static void base_params(ws_turb_params *p, int form, uint64_t seed)
{
    ws_turb_params_init(p);
    p->form = form;
    p->seed = seed;
    p->height_m = 150 * FT;       /* L_w = 45.7 m, L_u = 194 m */
    p->w20_mps = ws_turb_w20_mps(WS_TURB_MODERATE);
    p->span_m = 20.0;
    p->period_m = 16384.0;        /* short, for valgrind */
    p->spacing_m = 2.0;           /* 8192 nodes */
    p->track_heading_rad = 0.7;
    p->clock = WS_TURB_CLOCK_TIME;
    p->airspeed_mps = 64.0;
}

/* ---- MIL scales ---------------------------------------------------- */
static void test_mil_scales(void **st)
{
    ws_turb_mil_scales s, s10;
    (void)st;
    ws_assert_near(ws_turb_w20_mps(WS_TURB_LIGHT), 15 * KT, 0, 1e-15);
    ws_assert_near(ws_turb_w20_mps(WS_TURB_SEVERE), 45 * KT, 0, 1e-15);
    assert_true(ws_turb_w20_mps(WS_TURB_NONE) == 0.0);
    assert_true(isnan(ws_turb_w20_mps(7)));
    /* At 1000 ft the low-altitude model meets the medium-altitude one:
     * isotropic, L = 1000 ft (0.177 + 0.823 = 1). */
    ws_assert_ok(ws_turb_mil_low_altitude(1000 * FT, 10.0, &s));
    ws_assert_near(s.sigma_mps[2], 1.0, 0, 1e-14);
    ws_assert_near(s.sigma_mps[0], 1.0, 0, 1e-14);
    ws_assert_near(s.scale_m[0], 1000 * FT, 0, 1e-12);
    ws_assert_near(s.scale_m[2], 1000 * FT, 0, 1e-12);
    /* At 100 ft: f = 0.2593, sigma_u/sigma_w = 0.2593^-0.4 = 1.71585,
     * L_u = 100 ft * 0.2593^-1.2 = 505.17 ft (evaluated separately) */
    ws_assert_ok(ws_turb_mil_low_altitude(100 * FT, 10.0, &s));
    ws_assert_near(s.sigma_mps[0] / s.sigma_mps[2], 1.71585, 1e-5, 0);
    ws_assert_near(s.sigma_mps[1], s.sigma_mps[0], 0, 1e-15);
    ws_assert_near(s.scale_m[0] / FT, 505.169, 1e-3, 0);
    ws_assert_near(s.scale_m[2] / FT, 100.0, 1e-9, 0);
    /* clamped at 10 ft */
    ws_assert_ok(ws_turb_mil_low_altitude(1.0, 10.0, &s));
    ws_assert_ok(ws_turb_mil_low_altitude(10 * FT, 10.0, &s10));
    assert_memory_equal(&s, &s10, sizeof s);
    assert_int_equal(ws_turb_mil_low_altitude(1001 * FT, 10, &s), WS_E_RANGE);
    assert_int_equal(ws_turb_mil_low_altitude(100, -1, &s), WS_E_RANGE);
    assert_int_equal(ws_turb_mil_low_altitude(NAN, 1, &s), WS_E_NONFINITE);
    assert_int_equal(ws_turb_mil_low_altitude(100, 1, NULL), WS_E_NULL);
}

/* All altitudes (MIL-F-8785C 3.7.2.1).  The Fig. 7 values used here are
 * read off the table directly: light (1e-2) 6.9 ft/s at 1750 ft, 7.4 at
 * 3750, 2.7 at 25000 and 0.4 at 35000; severe (1e-5) 17.6 and 23.0 at
 * 1750 and 3750, 5.1 at 80000. */
static void test_mil_scales_all_altitudes(void **st)
{
    ws_turb_mil_scales s, lo;
    const double light2000 = 6.9 + (7.4 - 6.9) * 250.0 / 2000.0;
    const double severe2000 = 17.6 + (23.0 - 17.6) * 250.0 / 2000.0;
    int c;
    (void)st;
    /* at or below 1000 ft: the low-altitude model, bit for bit */
    ws_assert_ok(ws_turb_mil_scales_at(300.0, WS_TURB_MODERATE,
                                       WS_TURB_DRYDEN, &s));
    ws_assert_ok(ws_turb_mil_low_altitude(300.0, 30 * KT, &lo));
    assert_memory_equal(&s, &lo, sizeof s);
    /* 2000 ft: isotropic, Fig. 7, L 1750 ft (Dryden) / 2500 ft (von K.) */
    ws_assert_ok(ws_turb_mil_scales_at(2000 * FT, WS_TURB_LIGHT,
                                       WS_TURB_DRYDEN, &s));
    for (c = 0; c < 3; c++) {
        ws_assert_near(s.sigma_mps[c] / FT, light2000, 1e-12, 0);
        ws_assert_near(s.scale_m[c] / FT, 1750.0, 1e-9, 0);
    }
    ws_assert_ok(ws_turb_mil_scales_at(2000 * FT, WS_TURB_SEVERE,
                                       WS_TURB_VON_KARMAN, &s));
    ws_assert_near(s.sigma_mps[0] / FT, severe2000, 1e-12, 0);
    ws_assert_near(s.scale_m[2] / FT, 2500.0, 1e-9, 0);
    /* 1500 ft: half way between the 1000 ft low-altitude values
     * (isotropic there, sigma = 0.1 W20, L = 1000 ft) and the 2000 ft ones */
    ws_assert_ok(ws_turb_mil_scales_at(1500 * FT, WS_TURB_LIGHT,
                                       WS_TURB_DRYDEN, &s));
    for (c = 0; c < 3; c++) {
        ws_assert_near(s.sigma_mps[c],
                       0.5 * (0.1 * 15 * KT + light2000 * FT), 1e-12, 0);
        ws_assert_near(s.scale_m[c] / FT, 0.5 * (1000.0 + 1750.0), 1e-9, 0);
    }
    /* moderate (1e-3): 10.1 ft/s at 7500 ft, 8.0 at 15000; light at a
     * table altitude, 3750 ft: 7.4 */
    ws_assert_ok(ws_turb_mil_scales_at(10000 * FT, WS_TURB_MODERATE,
                                       WS_TURB_DRYDEN, &s));
    ws_assert_near(s.sigma_mps[0] / FT, 10.1 - 2.1 * 2500.0 / 7500.0, 1e-12,
                   0);
    ws_assert_ok(ws_turb_mil_scales_at(3750 * FT, WS_TURB_LIGHT,
                                       WS_TURB_DRYDEN, &s));
    ws_assert_near(s.sigma_mps[0] / FT, 7.4, 1e-12, 0);
    /* high up: the curve between its altitudes, 0 for NONE */
    ws_assert_ok(ws_turb_mil_scales_at(30000 * FT, WS_TURB_LIGHT,
                                       WS_TURB_DRYDEN, &s));
    ws_assert_near(s.sigma_mps[1] / FT, 0.5 * (2.7 + 0.4), 1e-12, 0);
    ws_assert_ok(ws_turb_mil_scales_at(80000 * FT, WS_TURB_SEVERE,
                                       WS_TURB_DRYDEN, &s));
    ws_assert_near(s.sigma_mps[2] / FT, 5.1, 1e-12, 0);
    ws_assert_ok(ws_turb_mil_scales_at(5000 * FT, WS_TURB_NONE,
                                       WS_TURB_DRYDEN, &s));
    assert_true(s.sigma_mps[0] == 0.0 && s.scale_m[0] > 0.0);
    /* errors */
    assert_int_equal(ws_turb_mil_scales_at(80001 * FT, WS_TURB_LIGHT,
                                           WS_TURB_DRYDEN, &s), WS_E_RANGE);
    assert_int_equal(ws_turb_mil_scales_at(-1.0, WS_TURB_LIGHT,
                                           WS_TURB_DRYDEN, &s), WS_E_RANGE);
    assert_int_equal(ws_turb_mil_scales_at(100.0, 4, WS_TURB_DRYDEN, &s),
                     WS_E_OPTION);
    assert_int_equal(ws_turb_mil_scales_at(100.0, WS_TURB_LIGHT, 5, &s),
                     WS_E_OPTION);
    assert_int_equal(ws_turb_mil_scales_at(NAN, WS_TURB_LIGHT,
                                           WS_TURB_DRYDEN, &s),
                     WS_E_NONFINITE);
    assert_int_equal(ws_turb_mil_scales_at(100.0, WS_TURB_LIGHT,
                                           WS_TURB_DRYDEN, NULL), WS_E_NULL);
}

/* ---- errors ---------------------------------------------------------- */
static void test_errors(void **st)
{
    ws_turb_params p;
    ws_wind *w = NULL;
    ws_error e;
    double g[6], pos[3] = {0, 0, 0};
    ws_wind *c;
    double zero[3] = {0, 0, 0};
    ws_turb_info info;
    (void)st;
    ws_expect_null_out(w, ws_wind_create_turb_mil(NULL, &w, &e), WS_E_NULL);
    ws_turb_params_init(&p);
    p.struct_size = 3;
    ws_expect_null_out(w, ws_wind_create_turb_mil(&p, &w, &e), WS_E_VERSION);
    ws_turb_params_init(&p);
    p.form = 9;
    ws_expect_null_out(w, ws_wind_create_turb_mil(&p, &w, &e), WS_E_OPTION);
    ws_turb_params_init(&p);
    p.period_m = 1.0;   /* a 1 m realisation misses the spectrum */
    ws_expect_null_out(w, ws_wind_create_turb_mil(&p, &w, &e), WS_E_RANGE);
    assert_non_null(strstr(e.message, "band gain"));
    ws_turb_params_init(&p);
    p.spacing_m = 1e6;  /* 1000 km nodes: the band holds almost nothing */
    ws_expect_null_out(w, ws_wind_create_turb_mil(&p, &w, &e), WS_E_RANGE);
    ws_turb_params_init(&p);
    p.use_custom = 1;   /* sigma^2 overflows */
    p.sigma_mps[0] = p.sigma_mps[1] = p.sigma_mps[2] = 1e200;
    p.scale_m[0] = p.scale_m[1] = p.scale_m[2] = 300.0;
    ws_expect_null_out(w, ws_wind_create_turb_mil(&p, &w, &e), WS_E_RANGE);
    ws_turb_params_init(&p);
    p.height_m = -5.0;  /* below the ground */
    ws_expect_null_out(w, ws_wind_create_turb_mil(&p, &w, &e), WS_E_RANGE);
    ws_turb_params_init(&p);
    p.use_custom = 2;   /* a 0/1 flag */
    ws_expect_null_out(w, ws_wind_create_turb_mil(&p, &w, &e), WS_E_OPTION);
    ws_turb_params_init(&p);
    p.height_m = 400.0;
    ws_expect_null_out(w, ws_wind_create_turb_mil(&p, &w, &e), WS_E_RANGE);
    assert_true(strstr(e.message, "low-altitude") != NULL);
    ws_turb_params_init(&p);
    p.span_m = 0.0;
    ws_expect_null_out(w, ws_wind_create_turb_mil(&p, &w, &e), WS_E_RANGE);
    ws_turb_params_init(&p);
    p.airspeed_mps = NAN;
    ws_expect_null_out(w, ws_wind_create_turb_mil(&p, &w, &e), WS_E_NONFINITE);
    ws_turb_params_init(&p);
    p.spacing_m = 1e-3; /* 65536 m / 1 mm: too many nodes */
    ws_expect_null_out(w, ws_wind_create_turb_mil(&p, &w, &e), WS_E_RANGE);
    ws_turb_params_init(&p);
    p.use_custom = 1; /* absurdly short scales: automatic spacing underflows */
    p.sigma_mps[0] = p.sigma_mps[1] = p.sigma_mps[2] = 1.0;
    p.scale_m[0] = p.scale_m[1] = p.scale_m[2] = 1e-320;
    ws_expect_null_out(w, ws_wind_create_turb_mil(&p, &w, &e), WS_E_RANGE);
    ws_turb_params_init(&p);
    p.use_custom = 1; /* scales left at 0 */
    ws_expect_null_out(w, ws_wind_create_turb_mil(&p, &w, &e), WS_E_RANGE);
    /* not a MIL wind */
    ws_assert_ok(ws_wind_create_constant(zero, &c, NULL));
    assert_int_equal(ws_turb_gusts_at(c, 0, pos, g), WS_E_INVALID);
    assert_int_equal(ws_turb_get_info(c, &info), WS_E_INVALID);
    ws_wind_free(c);
    /* finite t and speed whose track coordinate overflows (1e300 m/s x
     * 1e10 s): an error from every entry point, out untouched, and no NaN
     * reaching the integer index (UBSan's float-cast-overflow) */
    {
        ws_wind *w2;
        ws_wind_sample ws, ws0;
        ws_shear_terms sh, sh0;
        double g0[6], far[3] = {0.0, 0.0, -300.0};
        const double v[3] = {70.0, 0.0, 0.0}, z3[3] = {0.0, 0.0, 0.0};
        ws_turb_params_init(&p);
        p.clock = WS_TURB_CLOCK_TIME;
        p.airspeed_mps = 1e300;
        ws_assert_ok(ws_wind_create_turb_mil(&p, &w2, NULL));
        memset(g, 0x5a, sizeof g);
        memcpy(g0, g, sizeof g);
        memset(&ws, 0x5a, sizeof ws);
        ws0 = ws;
        memset(&sh, 0x5a, sizeof sh);
        sh0 = sh;
        assert_int_equal(ws_turb_gusts_at(w2, 1e10, far, g), WS_E_NONFINITE);
        assert_memory_equal(g, g0, sizeof g);
        assert_int_equal(ws_wind_sample_at(w2, 1e10, far, &ws),
                         WS_E_NONFINITE);
        assert_memory_equal(&ws, &ws0, sizeof ws);
        assert_int_equal(ws_shear_terms_at(w2, NULL, 1e10, far, v, z3, z3,
                                           &sh), WS_E_NONFINITE);
        assert_memory_equal(&sh, &sh0, sizeof sh);
        /* and at a sane time the same wind samples */
        ws_assert_ok(ws_turb_gusts_at(w2, 0.0, far, g));
        ws_wind_free(w2);
    }
}

/* ---- exactness: zero intensity, seeds, frame rates ------------------- */
static void test_zero_intensity(void **st)
{
    ws_turb_params p;
    ws_wind *w;
    int i, j;
    (void)st;
    for (j = 0; j < 2; j++) {
        base_params(&p, WS_TURB_VON_KARMAN, 5);
        p.clock = WS_TURB_CLOCK_TRACK;
        if (j == 0)
            p.intensity_scale = 0.0;
        else
            p.w20_mps = 0.0;
        ws_assert_ok(ws_wind_create_turb_mil(&p, &w, NULL));
        for (i = 0; i < 50; i++) {
            double pos[3] = {37.1 * i, -3.0 * i, -100.0};
            ws_wind_sample s;
            int k;
            ws_assert_ok(ws_wind_sample_at(w, 0.3 * i, pos, &s));
            for (k = 0; k < 3; k++) {
                assert_true(s.wind_ned_mps[k] == 0.0);
                assert_true(s.dwdt_ned_mps2[k] == 0.0);
            }
            for (k = 0; k < 9; k++)
                assert_true(s.grad_ned_ps[k] == 0.0);
        }
        ws_wind_free(w);
    }
}

static void sample_series(const ws_wind *w, int n, double t0, double dt,
                          ws_wind_sample *out)
{
    int i;
    double pos[3] = {0, 0, 0};
    for (i = 0; i < n; i++)
        ws_assert_ok(ws_wind_sample_at(w, t0 + dt * i, pos, &out[i]));
}

static void test_seed_and_frame_rate(void **st)
{
    ws_turb_params p;
    ws_wind *a, *b, *c;
    ws_wind_sample *s50, *s20, *sb, *sc;
    int i, n50 = 2000, n20 = 800, differ = 0;
    double v50 = 0, v20 = 0;
    (void)st;
    base_params(&p, WS_TURB_DRYDEN, 11);
    ws_assert_ok(ws_wind_create_turb_mil(&p, &a, NULL));
    ws_assert_ok(ws_wind_create_turb_mil(&p, &b, NULL)); /* same seed */
    p.seed = 12;
    ws_assert_ok(ws_wind_create_turb_mil(&p, &c, NULL));
    s50 = malloc(sizeof *s50 * n50);
    s20 = malloc(sizeof *s20 * n20);
    sb = malloc(sizeof *sb * n50);
    sc = malloc(sizeof *sc * n50);
    /* 40 s of flight at 50 Hz and at 20 Hz */
    sample_series(a, n50, 0.0, 1.0 / 50, s50);
    sample_series(a, n20, 0.0, 1.0 / 20, s20);
    sample_series(b, n50, 0.0, 1.0 / 50, sb);
    sample_series(c, n50, 0.0, 1.0 / 50, sc);
    /* same seed, separately built: identical bits */
    assert_memory_equal(s50, sb, sizeof *s50 * n50);
    for (i = 0; i < n50; i++)
        differ += s50[i].wind_ned_mps[2] != sc[i].wind_ned_mps[2];
    assert_true(differ > n50 - 5);
    /* shared instants t = k/10 s: bit-identical whatever the host rate
     * (the sample is a pure function of t; t computed identically) */
    for (i = 0; i < n20; i += 2) {
        double t20 = 0.0 + (1.0 / 20) * i;
        int j = (int)(t20 * 50 + 0.5);
        double t50 = 0.0 + (1.0 / 50) * j;
        if (t20 == t50)
            assert_memory_equal(&s20[i], &s50[j], sizeof s20[i]);
        else { /* different rounding of t: equal to the rounding */
            int k;
            for (k = 0; k < 3; k++)
                ws_assert_near(s20[i].wind_ned_mps[k], s50[j].wind_ned_mps[k],
                               1e-9, 0);
        }
    }
    /* statistics agree: the same continuous function sampled at two
     * rates; over 40 s (2560 m, ~56 L_w) the mean squares of w agree to
     * the quadrature error of a smooth function (< 2 %) */
    for (i = 0; i < n50; i++)
        v50 += s50[i].wind_ned_mps[2] * s50[i].wind_ned_mps[2];
    for (i = 0; i < n20; i++)
        v20 += s20[i].wind_ned_mps[2] * s20[i].wind_ned_mps[2];
    v50 /= n50;
    v20 /= n20;
    ws_assert_near(v20, v50, 0, 0.02);
    free(s50);
    free(s20);
    free(sb);
    free(sc);
    ws_wind_free(a);
    ws_wind_free(b);
    ws_wind_free(c);
}

/* ---- the gradient carries the MIL rates into Eq. 2.6 / 2.17 ---------- */
static void test_gradient_model(void **st)
{
    ws_turb_params p;
    ws_wind *w, *wx;
    ws_turb_info info;
    int i;
    double psi = 0.7, ex[3], ey[3], ez[3] = {0, 0, 1};
    (void)st;
    base_params(&p, WS_TURB_VON_KARMAN, 3);
    p.clock = WS_TURB_CLOCK_TRACK;
    p.track_heading_rad = psi;
    p.track_origin_ned_m[0] = 100.0;
    p.advect_ned_mps[0] = 3.0 * cos(psi); /* along-track advection */
    p.advect_ned_mps[1] = 3.0 * sin(psi);
    ws_assert_ok(ws_wind_create_turb_mil(&p, &w, NULL));
    /* the same plus 10 m/s across the track and 2 m/s up: the field varies
     * along the track only, so neither part may add a rate */
    p.advect_ned_mps[0] += -10.0 * sin(psi);
    p.advect_ned_mps[1] += 10.0 * cos(psi);
    p.advect_ned_mps[2] = -2.0;
    ws_assert_ok(ws_wind_create_turb_mil(&p, &wx, NULL));
    ws_assert_ok(ws_turb_get_info(w, &info));
    ex[0] = cos(psi); ex[1] = sin(psi); ex[2] = 0;
    ey[0] = -sin(psi); ey[1] = cos(psi); ey[2] = 0;
    for (i = 0; i < 200; i++) {
        double pos[3] = {13.7 * i - 400.0, 5.1 * i, -60.0}, t = 0.37 * i;
        double g[6], om[3], omP[3], WP[3], div, h = 1e-5;
        double pp[3], pm[3];
        ws_wind_sample s, sp, sm;
        const double *G;
        int k;
        ws_assert_ok(ws_wind_sample_at(w, t, pos, &s));
        ws_assert_ok(ws_turb_gusts_at(w, t, pos, g));
        G = s.grad_ned_ps;
        /* wind = rotation of (u_g, v_g, w_g) by the heading */
        for (k = 0; k < 3; k++)
            WP[k] = k == 0 ? ex[0] * s.wind_ned_mps[0] + ex[1] * s.wind_ned_mps[1]
                  : k == 1 ? ey[0] * s.wind_ned_mps[0] + ey[1] * s.wind_ned_mps[1]
                           : s.wind_ned_mps[2];
        for (k = 0; k < 3; k++)
            ws_assert_near(WP[k], g[k], 1e-12, 0);
        /* (1/2) curl W (Eq. 2.16, F_E) in path axes = (p_g, -q_g, -r_g) */
        om[0] = 0.5 * (G[7] - G[5]);
        om[1] = 0.5 * (G[2] - G[6]);
        om[2] = 0.5 * (G[3] - G[1]);
        omP[0] = ex[0] * om[0] + ex[1] * om[1] + ex[2] * om[2];
        omP[1] = ey[0] * om[0] + ey[1] * om[1] + ey[2] * om[2];
        omP[2] = ez[2] * om[2];
        ws_assert_near(omP[0], g[3], 1e-14, 0);
        ws_assert_near(omP[1], -g[4], 1e-14, 0);
        ws_assert_near(omP[2], -g[5], 1e-14, 0);
        div = G[0] + G[4] + G[8];
        ws_assert_near(div, 0.0, 1e-15, 0);
        /* along-track column of the gradient = central difference of the
         * wind along the track (the frozen-field consistency) */
        for (k = 0; k < 3; k++) {
            pp[k] = pos[k] + h * ex[k];
            pm[k] = pos[k] - h * ex[k];
        }
        ws_assert_ok(ws_wind_sample_at(w, t, pp, &sp));
        ws_assert_ok(ws_wind_sample_at(w, t, pm, &sm));
        for (k = 0; k < 3; k++) {
            double fd = (sp.wind_ned_mps[k] - sm.wind_ned_mps[k]) / (2 * h);
            double an = G[k * 3] * ex[0] + G[k * 3 + 1] * ex[1];
            /* h = 1e-5 m: the Hermite interpolant's f'' jumps at nodes,
             * which costs at most h |jump| / 2 ~ 5e-6 /s */
            ws_assert_near(an, fd, 1e-5, 1e-5);
        }
        /* partial dW/dt = central difference in time (advection) */
        ws_assert_ok(ws_wind_sample_at(w, t + h, pos, &sp));
        ws_assert_ok(ws_wind_sample_at(w, t - h, pos, &sm));
        for (k = 0; k < 3; k++) {
            double fd = (sp.wind_ned_mps[k] - sm.wind_ned_mps[k]) / (2 * h);
            ws_assert_near(s.dwdt_ned_mps2[k], fd, 1e-5, 1e-5);
        }
        /* with cross-track and vertical advection: the same wind and
         * the same rate (was off by -G times the extra advection) */
        {
            ws_wind_sample sx;
            ws_assert_ok(ws_wind_sample_at(wx, t, pos, &sx));
            ws_assert_ok(ws_wind_sample_at(wx, t + h, pos, &sp));
            ws_assert_ok(ws_wind_sample_at(wx, t - h, pos, &sm));
            for (k = 0; k < 3; k++) {
                double fd = (sp.wind_ned_mps[k] - sm.wind_ned_mps[k]) /
                            (2 * h);
                ws_assert_near(sx.wind_ned_mps[k], s.wind_ned_mps[k], 1e-12,
                               0);
                ws_assert_near(sx.dwdt_ned_mps2[k], fd, 1e-5, 1e-5);
                ws_assert_near(sx.dwdt_ned_mps2[k], s.dwdt_ned_mps2[k],
                               1e-12, 1e-12);
            }
        }
    }
    ws_wind_free(w);
    ws_wind_free(wx);
}

static void test_clock_equivalence(void **st)
{
    ws_turb_params p;
    ws_wind *wt, *wx;
    int i;
    (void)st;
    /* an aircraft flying the track at the nominal speed sees the same
     * gusts in the TIME and TRACK clocks */
    base_params(&p, WS_TURB_DRYDEN, 21);
    ws_assert_ok(ws_wind_create_turb_mil(&p, &wt, NULL));
    p.clock = WS_TURB_CLOCK_TRACK;
    ws_assert_ok(ws_wind_create_turb_mil(&p, &wx, NULL));
    for (i = 0; i < 300; i++) {
        double t = 0.05 * i, d = p.airspeed_mps * t;
        double pos[3] = {d * cos(p.track_heading_rad),
                         d * sin(p.track_heading_rad), -45.0};
        double a[6], b[6];
        int k;
        ws_assert_ok(ws_turb_gusts_at(wt, t, pos, a));
        ws_assert_ok(ws_turb_gusts_at(wx, t, pos, b));
        for (k = 0; k < 6; k++)
            ws_assert_near(a[k], b[k], 1e-9, 1e-9);
    }
    ws_wind_free(wt);
    ws_wind_free(wx);
}

/* ---- spectra and variances ------------------------------------------ */
/* Welch estimate (Hann, no overlap, segments of M samples) of the six
 * gust channels, pooled over NSEED seeds, each sampled at 50 Hz over one
 * full period, compared band by band with the MIL-F-8785C PSDs. */
#define NSEED 4
#define M 512
static void check_spectra(int form)
{
    ws_turb_params p;
    double fs = 50.0, V = 64.0, dxi = V / fs;
    int nper = (int)(16384.0 / dxi); /* samples per period: 12800 */
    int nseg = nper / M, ch, s, j;
    double *acc = calloc(6 * (M / 2), sizeof *acc);
    double *x = malloc(sizeof *x * 6 * nper);
    double var_sum[3] = {0, 0, 0}, wsum2 = 0, sig2[3] = {0, 0, 0};
    double relsd[3] = {0, 0, 0}, hann[M];
    ws_turb_info info;
    for (j = 0; j < M; j++) {
        hann[j] = 0.5 - 0.5 * cos(2 * PI * j / M);
        wsum2 += hann[j] * hann[j];
    }
    for (s = 0; s < NSEED; s++) {
        ws_wind *w;
        int i;
        base_params(&p, form, 100 + s);
        ws_assert_ok(ws_wind_create_turb_mil(&p, &w, NULL));
        ws_assert_ok(ws_turb_get_info(w, &info));
        for (i = 0; i < nper; i++) {
            double pos[3] = {0, 0, 0}, g[6];
            ws_assert_ok(ws_turb_gusts_at(w, i / fs, pos, g));
            for (ch = 0; ch < 6; ch++)
                x[ch * nper + i] = g[ch];
        }
        for (ch = 0; ch < 3; ch++) {
            double v = 0;
            for (i = 0; i < nper; i++)
                v += x[ch * nper + i] * x[ch * nper + i];
            var_sum[ch] += v / nper;
        }
        for (ch = 0; ch < 6; ch++) {
            int g;
            for (g = 0; g < nseg; g++) {
                double re[M], im[M];
                for (j = 0; j < M; j++) {
                    re[j] = hann[j] * x[ch * nper + g * M + j];
                    im[j] = 0;
                }
                fft(re, im, M);
                /* one-sided PSD per rad/m: 2 |X|^2 dxi / (2 pi sum w^2) */
                for (j = 1; j < M / 2; j++)
                    acc[ch * (M / 2) + j] += 2 * (re[j] * re[j] + im[j] * im[j]) *
                                            dxi / (2 * PI * wsum2);
            }
        }
        ws_wind_free(w);
    }
    /* Variance over one full period: E = sigma^2 (band_gain makes the
     * realised expectation the model's); its relative standard deviation
     * is sqrt(sum A_k^4)/sum A_k^2 over the period's spectral lines
     * (each line's power is exponential, variance = mean^2), computed here
     * from the model; pooled over NSEED seeds, tolerance 4 sd. */
    for (ch = 0; ch < 3; ch++) {
        double s2 = 0, s4 = 0, dom = 2 * PI / 16384.0;
        int k;
        for (k = 1; k < 4096; k++) {
            double a2 = psd_model(form, ch, &info, p.span_m, k * dom) * dom;
            s2 += a2;
            s4 += a2 * a2;
        }
        relsd[ch] = sqrt(s4) / s2 / sqrt((double)NSEED);
        sig2[ch] = info.sigma_mps[ch] * info.sigma_mps[ch];
        ws_assert_near(var_sum[ch] / NSEED, sig2[ch], 0, 4 * relsd[ch]);
    }
    /* sigma_w = 0.1 W20 and the 8785C ratio at 150 ft */
    ws_assert_near(info.sigma_mps[2], 0.1 * 30 * KT, 0, 1e-12);
    for (ch = 0; ch < 4; ch++) {
        assert_true(info.band_gain[ch] >= 1.0);
        assert_true(info.band_gain[ch] < 1.06);
    }
    /* Bands of 8 bins from bin 2 up to Omega = 0.4 rad/m (where the node
     * interpolation and host aliasing stay < 2 %).  Each bin of
     * a Hann-windowed segment is a chi^2_2 / 2 variable; Hann makes
     * neighbours correlated, so count 8 bins as 4 independent: the band
     * mean over K = nseg * NSEED segments has relative sd
     * 1 / sqrt(4 K).  Tolerance: 4 sd plus 3 % for the band-gain/Hann
     * leakage bias. */
    {
        int K = nseg * NSEED;
        double sd = 1.0 / sqrt(4.0 * K), tol = 4 * sd + 0.03;
        double dom = 2 * PI / (M * dxi), rmin = 1e9, rmax = 0.0;
        for (ch = 0; ch < 6; ch++) {
            double ommax = 0.4;
            int j0;
            for (j0 = 2; (j0 + 8) * dom <= ommax; j0 += 8) {
                double est = 0, mod = 0, gain = 1.0;
                if (ch < 4)
                    gain = info.band_gain[ch] * info.band_gain[ch];
                else
                    gain = info.band_gain[ch == 4 ? 2 : 1] *
                           info.band_gain[ch == 4 ? 2 : 1];
                for (j = j0; j < j0 + 8; j++) {
                    est += acc[ch * (M / 2) + j] / K;
                    mod += gain * psd_model(form, ch, &info, p.span_m, j * dom);
                }
                if (fabs(est / mod - 1) > tol)
                    fail_msg("form %d channel %d band at %.4f rad/m: "
                             "Welch/model = %.4f (tol %.3f)",
                             form, ch, j0 * dom, est / mod, tol);
                rmin = fmin(rmin, est / mod);
                rmax = fmax(rmax, est / mod);
            }
        }
        /* doc/theory-turbulence.md quotes this range */
        print_message("%s: Welch/model band ratios %.3f .. %.3f\n",
                      form == WS_TURB_DRYDEN ? "Dryden" : "von Karman", rmin,
                      rmax);
    }
    free(acc);
    free(x);
}

static void test_spectra_dryden(void **st)
{
    (void)st;
    check_spectra(WS_TURB_DRYDEN);
}

static void test_spectra_von_karman(void **st)
{
    (void)st;
    check_spectra(WS_TURB_VON_KARMAN);
}

static void test_heading(void **st)
{
    ws_turb_params p;
    ws_wind *w;
    double pos[3] = {0, 0, 0}, g[6];
    ws_wind_sample s;
    (void)st;
    base_params(&p, WS_TURB_DRYDEN, 9);
    p.track_heading_rad = PI / 2; /* track due east: u_g is W_YE */
    ws_assert_ok(ws_wind_create_turb_mil(&p, &w, NULL));
    ws_assert_ok(ws_wind_sample_at(w, 3.3, pos, &s));
    ws_assert_ok(ws_turb_gusts_at(w, 3.3, pos, g));
    ws_assert_near(s.wind_ned_mps[1], g[0], 1e-12, 0);
    ws_assert_near(s.wind_ned_mps[0], -g[1], 1e-12, 0);
    ws_assert_near(s.wind_ned_mps[2], g[2], 0, 0);
    ws_wind_free(w);
}


/* ---- through the simulator ------------------------------------------ */
static void fly(const ws_wind *w, int nstep, ws_state *out)
{
    ws_sim_config cfg;
    ws_aircraft ac;
    ws_sim *sim;
    ws_state x0;
    ws_controls u;
    int i;
    ws_sim_config_init(&cfg);
    ws_aircraft_generic(&ac);
    ws_assert_ok(ws_sim_create(&cfg, &ac, w, &sim, NULL));
    memset(&x0, 0, sizeof x0);
    x0.vel_air_body_mps[0] = 70.0;
    x0.vel_air_body_mps[2] = 5.0;
    x0.euler_rad[1] = 0.03;
    x0.euler_rad[2] = 0.7; /* along the turbulence track */
    x0.pos_ned_m[2] = -300.0;
    x0.thrust_N = 50000.0;
    memset(&u, 0, sizeof u);
    u.thrust_cmd = 50000.0;
    ws_assert_ok(ws_sim_set_state(sim, &x0));
    for (i = 0; i < nstep; i++) {
        ws_status rc = ws_step(sim, 0.05, &u);
        if (rc != WS_OK)
            fail_msg("ws_step %d: %s", i, ws_sim_errmsg(sim));
    }
    ws_assert_ok(ws_sim_get_state(sim, out));
    ws_sim_free(sim);
}

static void test_flights(void **st)
{
    ws_turb_params p;
    double mean[3] = {-6.0, 2.5, 0.8};
    ws_wind *c, *t0, *ta, *tb, *tc, *s0, *sa, *sb, *sc;
    const ws_wind *parts[2];
    ws_state x_ref, x0, xa, xb, xc;
    (void)st;
    ws_assert_ok(ws_wind_create_constant(mean, &c, NULL));
    base_params(&p, WS_TURB_VON_KARMAN, 77);
    p.clock = WS_TURB_CLOCK_TRACK;
    ws_assert_ok(ws_wind_create_turb_mil(&p, &ta, NULL));
    ws_assert_ok(ws_wind_create_turb_mil(&p, &tb, NULL));
    p.seed = 78;
    ws_assert_ok(ws_wind_create_turb_mil(&p, &tc, NULL));
    p.intensity_scale = 0.0;
    ws_assert_ok(ws_wind_create_turb_mil(&p, &t0, NULL));
    parts[0] = c;
    parts[1] = t0;
    ws_assert_ok(ws_wind_create_sum(parts, 2, &s0, NULL));
    parts[1] = ta;
    ws_assert_ok(ws_wind_create_sum(parts, 2, &sa, NULL));
    parts[1] = tb;
    ws_assert_ok(ws_wind_create_sum(parts, 2, &sb, NULL));
    parts[1] = tc;
    ws_assert_ok(ws_wind_create_sum(parts, 2, &sc, NULL));
    fly(c, 100, &x_ref);
    fly(s0, 100, &x0);
    fly(sa, 100, &xa);
    fly(sb, 100, &xb);
    fly(sc, 100, &xc);
    /* zero intensity changes nothing, bit for bit */
    assert_memory_equal(&x_ref, &x0, sizeof x0);
    /* same seed, same flight; another seed, another flight */
    assert_memory_equal(&xa, &xb, sizeof xa);
    assert_true(memcmp(&xa, &xc, sizeof xa) != 0);
    assert_true(memcmp(&xa, &x_ref, sizeof xa) != 0);
    ws_wind_free(sa);
    ws_wind_free(sb);
    ws_wind_free(sc);
    ws_wind_free(s0);
    ws_wind_free(ta);
    ws_wind_free(tb);
    ws_wind_free(tc);
    ws_wind_free(t0);
    ws_wind_free(c);
}

/* The gust rates reach the aerodynamics as the air-mass rotation of
 * Eq. 2.17: omega_rel = omega - L_BE R_P (p_g, -q_g, -r_g). */
static void test_rates_in_air_data(void **st)
{
    ws_turb_params p;
    ws_wind *w;
    ws_sim_config cfg;
    ws_aircraft ac;
    ws_sim *sim;
    ws_state x;
    ws_controls u;
    ws_air_data ad;
    double g[6], omP[3], omE[3], L[9], omB[3];
    double psi = 0.7;
    int k;
    (void)st;
    base_params(&p, WS_TURB_DRYDEN, 5);
    p.clock = WS_TURB_CLOCK_TRACK;
    p.intensity_scale = 3.0; /* large rates, so the check is sharp */
    ws_assert_ok(ws_wind_create_turb_mil(&p, &w, NULL));
    ws_sim_config_init(&cfg);
    ws_aircraft_generic(&ac);
    ws_assert_ok(ws_sim_create(&cfg, &ac, w, &sim, NULL));
    memset(&x, 0, sizeof x);
    x.vel_air_body_mps[0] = 70.0;
    x.omega_body_radps[0] = 0.01;
    x.omega_body_radps[1] = -0.02;
    x.omega_body_radps[2] = 0.005;
    x.euler_rad[0] = 0.1;
    x.euler_rad[1] = 0.05;
    x.euler_rad[2] = 0.4;
    x.pos_ned_m[0] = 500.0;
    x.pos_ned_m[1] = 200.0;
    x.pos_ned_m[2] = -300.0;
    x.thrust_N = 50000.0;
    memset(&u, 0, sizeof u);
    ws_assert_ok(ws_sim_set_state(sim, &x));
    ws_assert_ok(ws_sim_air_data(sim, &u, &ad));
    ws_assert_ok(ws_turb_gusts_at(w, 0.0, x.pos_ned_m, g));
    omP[0] = g[3];
    omP[1] = -g[4];
    omP[2] = -g[5];
    omE[0] = cos(psi) * omP[0] - sin(psi) * omP[1];
    omE[1] = sin(psi) * omP[0] + cos(psi) * omP[1];
    omE[2] = omP[2];
    ws_dcm_body_from_ned(x.euler_rad, L);
    for (k = 0; k < 3; k++)
        omB[k] = L[3 * k] * omE[0] + L[3 * k + 1] * omE[1] + L[3 * k + 2] * omE[2];
    assert_true(fabs(omB[0]) + fabs(omB[1]) + fabs(omB[2]) > 1e-4);
    for (k = 0; k < 3; k++) {
        ws_assert_near(ad.omega_wind_body_radps[k], omB[k], 1e-14, 1e-12);
        ws_assert_near(ad.omega_rel_body_radps[k],
                       x.omega_body_radps[k] - omB[k], 1e-14, 1e-12);
    }
    ws_sim_free(sim);
    ws_wind_free(w);
}

/* Under WS_ROTATION_SPANWISE the encoded path-axis gradient (section 1.6
 * of doc/theory-turbulence.md) reads, for a body aligned with the path,
 * p_W = G_zy = p_g exactly, and q_W = -G_zx = -dw/dxi, r_W = G_yx =
 * dv/dxi: the along-track column d, not the span-filtered q_g, r_g. */
static void test_spanwise_reading_of_mil_gradient(void **st)
{
    ws_turb_params p;
    ws_wind *w;
    ws_sim_config cfg;
    ws_shear_terms sh;
    ws_wind_sample smp;
    double g[6], xe[3], gx[3], d[3];
    double psi = 0.7, pos[3] = {500.0, 200.0, -300.0};
    double e[3] = {0.0, 0.0, 0.7}, V[3] = {70.0, 0.0, 0.0}, om[3] = {0, 0, 0};
    double dq = 0.0, dr = 0.0;
    int j, k, n = 0;
    (void)st;
    base_params(&p, WS_TURB_DRYDEN, 5);
    p.clock = WS_TURB_CLOCK_TRACK;
    p.intensity_scale = 3.0;
    ws_assert_ok(ws_wind_create_turb_mil(&p, &w, NULL));
    ws_sim_config_init(&cfg);
    cfg.wind_rotation = WS_ROTATION_SPANWISE;
    xe[0] = cos(psi);
    xe[1] = sin(psi);
    xe[2] = 0.0;
    for (k = 0; k < 40; k++, pos[0] += 37.0 * cos(psi), pos[1] += 37.0 * sin(psi)) {
        ws_assert_ok(ws_shear_terms_at(w, &cfg, 0.0, pos, V, e, om, &sh));
        ws_assert_ok(ws_turb_gusts_at(w, 0.0, pos, g));
        ws_assert_ok(ws_wind_sample_at(w, 0.0, pos, &smp));
        /* d = R^T (grad W_E) x_P: the along-track column in path axes */
        for (j = 0; j < 3; j++)
            gx[j] = smp.grad_ned_ps[j * 3] * xe[0] + smp.grad_ned_ps[j * 3 + 1] * xe[1];
        d[0] = cos(psi) * gx[0] + sin(psi) * gx[1];
        d[1] = -sin(psi) * gx[0] + cos(psi) * gx[1];
        d[2] = gx[2];
        ws_assert_near(sh.omega_wind_body_radps[0], g[3], 1e-15, 1e-12);
        ws_assert_near(sh.omega_wind_body_radps[1], -d[2], 1e-15, 1e-12);
        ws_assert_near(sh.omega_wind_body_radps[2], d[1], 1e-15, 1e-12);
        dq = fmax(dq, fabs(sh.omega_wind_body_radps[1] + g[4]));
        dr = fmax(dr, fabs(sh.omega_wind_body_radps[2] + g[5]));
        n++;
    }
    print_message("SPANWISE on the MIL gradient, %d points: max |q_W - (-q_g)| "
                  "%.2e, max |r_W - (-r_g)| %.2e rad/s\n", n, dq, dr);
    /* the unfiltered along-track derivatives are not the MIL q_g, r_g */
    assert_true(dq > 1e-6 && dr > 1e-6);
    ws_wind_free(w);
}

/* Host frame rate: the same turbulent flight flown by a 50 Hz and a 20 Hz
 * host.  With max_substep_s = 0.01 both hosts take the same RK4 substeps
 * (2 per 0.02 s frame, 5 per 0.05 s frame), and since the turbulence is a
 * pure function of (t, X) the two flights coincide at the shared instants
 * to the rounding of t (a stepped shaping filter, drawing its noise once
 * per host frame, could not pass this).  The turbulence-induced deviation
 * from the flight without turbulence is compared so the check is sharp. */
static void fly_rate(const ws_wind *w, double dt, double substep, int n_out,
                     double every, double *out)
{
    ws_sim_config cfg;
    ws_aircraft ac;
    ws_sim *sim;
    ws_state x0, x;
    ws_controls u;
    int i, k = 0, per = (int)(every / dt + 0.5);
    ws_sim_config_init(&cfg);
    cfg.max_substep_s = substep;
    ws_aircraft_generic(&ac);
    ws_assert_ok(ws_sim_create(&cfg, &ac, w, &sim, NULL));
    memset(&x0, 0, sizeof x0);
    x0.vel_air_body_mps[0] = 70.0;
    x0.vel_air_body_mps[2] = 5.0;
    x0.euler_rad[1] = 0.07;
    x0.euler_rad[2] = 0.7;
    x0.pos_ned_m[2] = -300.0;
    x0.thrust_N = 50000.0;
    memset(&u, 0, sizeof u);
    u.thrust_cmd = 50000.0;
    ws_assert_ok(ws_sim_set_state(sim, &x0));
    for (i = 1; k < n_out; i++) {
        ws_assert_ok(ws_step(sim, dt, &u));
        if (i % per == 0) {
            ws_assert_ok(ws_sim_get_state(sim, &x));
            out[4 * k + 0] = x.vel_air_body_mps[2];
            out[4 * k + 1] = x.omega_body_radps[0];
            out[4 * k + 2] = x.omega_body_radps[1];
            out[4 * k + 3] = x.pos_ned_m[2];
            k++;
        }
    }
    ws_sim_free(sim);
}

static void test_flight_frame_rate(void **st)
{
    enum { NOUT = 30 }; /* 6 s, compared every 0.2 s */
    const double SUB = 0.01;
    ws_turb_params p;
    ws_wind *t, *c, *sum;
    const ws_wind *parts[2];
    double zero[3] = {0, 0, 0};
    double a50[4 * NOUT], a20[4 * NOUT], b50[4 * NOUT], b20[4 * NOUT];
    int ch, k;
    (void)st;
    base_params(&p, WS_TURB_DRYDEN, 17);
    p.clock = WS_TURB_CLOCK_TRACK;
    p.spacing_m = 1.0;
    ws_assert_ok(ws_wind_create_turb_mil(&p, &t, NULL));
    ws_assert_ok(ws_wind_create_constant(zero, &c, NULL));
    parts[0] = c;
    parts[1] = t;
    ws_assert_ok(ws_wind_create_sum(parts, 2, &sum, NULL));
    fly_rate(sum, 0.02, SUB, NOUT, 0.2, a50);
    fly_rate(sum, 0.05, SUB, NOUT, 0.2, a20);
    fly_rate(c, 0.02, SUB, NOUT, 0.2, b50);
    fly_rate(c, 0.05, SUB, NOUT, 0.2, b20);
    for (ch = 0; ch < 4; ch++) {
        double d2 = 0, e2 = 0;
        for (k = 0; k < NOUT; k++) {
            double d50 = a50[4 * k + ch] - b50[4 * k + ch];
            double d20 = a20[4 * k + ch] - b20[4 * k + ch];
            d2 += d50 * d50;
            e2 += (d50 - d20) * (d50 - d20);
        }
        /* a real response (not a trivially zero one), reproduced by the
         * other host rate to ~1e-9 of itself */
        assert_true(sqrt(d2 / NOUT) > (ch == 2 ? 1e-4 : 1e-2));
        if (!(sqrt(e2) <= 1e-9 * sqrt(d2)))
            fail_msg("channel %d: rms deviation %.3g, 50/20 Hz mismatch %.3g",
                     ch, sqrt(d2 / NOUT), sqrt(e2 / NOUT));
    }
    ws_wind_free(sum);
    ws_wind_free(c);
    ws_wind_free(t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_mil_scales),
        cmocka_unit_test(test_mil_scales_all_altitudes),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_zero_intensity),
        cmocka_unit_test(test_seed_and_frame_rate),
        cmocka_unit_test(test_gradient_model),
        cmocka_unit_test(test_clock_equivalence),
        cmocka_unit_test(test_heading),
        cmocka_unit_test(test_spectra_dryden),
        cmocka_unit_test(test_spectra_von_karman),
        cmocka_unit_test(test_flights),
        cmocka_unit_test(test_rates_in_air_data),
        cmocka_unit_test(test_spanwise_reading_of_mil_gradient),
        cmocka_unit_test(test_flight_frame_rate),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
