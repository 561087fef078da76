/*
 * ws_math.c -- the direction cosine matrix L_BE of Eq. 2.4 (corrected form, see
 * doc/theory.md section "Frames").
 */
#include "ws_internal.h"

void ws__trig_of(const double euler_rad[3], ws__trig *tr)
{
    /* written out: the compiler pairs each sin and cos into one sincos */
    double a = euler_rad[0], b = euler_rad[1], c = euler_rad[2];
    tr->s[0] = sin(a);
    tr->c[0] = cos(a);
    tr->s[1] = sin(b);
    tr->c[1] = cos(b);
    tr->s[2] = sin(c);
    tr->c[2] = cos(c);
}

/* Taylor series of sin d and cos d to d^9 and d^10: for |d| <= 1/8 the
 * first omitted terms are below 2.9e-18 (d^11/11!) and 3.1e-20
 * (d^12/12!), far below the rounding of the sums (about 1e-16). */
#define WS_TRIG_STEP_MAX 0.125

void ws__trig_advance(const ws__trig *base, const double euler_rad[3],
                      const double d[3], ws__trig *out)
{
    int i;
    for (i = 0; i < 3; i++) {
        double x = d[i], x2, sd, cd;
        if (!(fabs(x) <= WS_TRIG_STEP_MAX)) {  /* large or NaN: libm */
            out->s[i] = sin(euler_rad[i]);
            out->c[i] = cos(euler_rad[i]);
            continue;
        }
        x2 = x * x;
        sd = x + x * x2 * (-1.0 / 6.0 + x2 * (1.0 / 120.0 + x2 * (-1.0 / 5040.0
                 + x2 * (1.0 / 362880.0))));
        cd = 1.0 + x2 * (-0.5 + x2 * (1.0 / 24.0 + x2 * (-1.0 / 720.0
                 + x2 * (1.0 / 40320.0 + x2 * (-1.0 / 3628800.0)))));
        /* sin(a + d) = sin a cos d + cos a sin d, and likewise cos */
        out->s[i] = base->s[i] * cd + base->c[i] * sd;
        out->c[i] = base->c[i] * cd - base->s[i] * sd;
    }
}

void ws_dcm_body_from_ned(const double euler_rad[3], double L[9])
{
    ws__trig tr;
    if (!euler_rad || !L)   /* nothing to report through: do nothing */
        return;
    ws__trig_of(euler_rad, &tr);
    ws__dcm_from_trig(&tr, L);
}

int ws__cpu_avx2_fma(void)
{
#if defined(__GNUC__) && defined(__x86_64__)
    /* libgcc's cpu model: set once by its constructor, and again here
     * (idempotent) in case the library is used from another constructor */
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
    return 0;
#endif
}
