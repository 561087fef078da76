/*
 * ws_atmos.c -- 1976 US Standard Atmosphere, troposphere layer.
 * Density enters the force model through qbar; the JAWS field (Denver) is
 * about 1600 m MSL, so the field elevation matters (about 15 % in rho).
 */
#include "ws_internal.h"

/* US Standard Atmosphere 1976, Table I constants. */
#define ISA_T0 288.15          /* K at sea level              */
#define ISA_P0 101325.0        /* Pa                          */
#define ISA_LAPSE -0.0065      /* K per geopotential m, 0-11 km */
#define ISA_R 287.05287        /* J/(kg K), R-star over M0     */
#define ISA_GAMMA 1.4
#define ISA_R0 6356766.0       /* m, effective earth radius for H */

ws_status ws_atmosphere_isa(double alt_msl_m, double *rho, double *temp,
                            double *press, double *sound)
{
    double H, T, p;
    if (!isfinite(alt_msl_m))
        return WS_E_NONFINITE;
    if (alt_msl_m < -500.0 || alt_msl_m > 11000.0)
        return WS_E_RANGE;
    /* geometric -> geopotential altitude */
    H = ISA_R0 * alt_msl_m / (ISA_R0 + alt_msl_m);
    T = ISA_T0 + ISA_LAPSE * H;
    p = ISA_P0 * pow(T / ISA_T0, -WS_G0 / (ISA_R * ISA_LAPSE));
    if (rho)
        *rho = p / (ISA_R * T);
    if (temp)
        *temp = T;
    if (press)
        *press = p;
    if (sound)
        *sound = sqrt(ISA_GAMMA * ISA_R * T);
    return WS_OK;
}

/* ---- the table behind the equations of motion ----------------------- */
#define ISA_TAB_LO -500.0
#define ISA_TAB_DH 50.0

void ws__isa_table_init(ws__isa_table *t)
{
    /* rho = p / (R T) with p = p0 (T/T0)^n, n = -g0 / (R lapse):
     * d rho / dH = rho (n - 1) lapse / T, and dH/dh = R0^2 / (R0 + h)^2. */
    const double n = -WS_G0 / (ISA_R * ISA_LAPSE);
    int i;
    for (i = 0; i < WS_ISA_TAB_N; i++) {
        double h = ISA_TAB_LO + ISA_TAB_DH * i, rho = 0.0, T = 0.0, g;
        ws_atmosphere_isa(h, &rho, &T, NULL, NULL);  /* in range: OK */
        g = ISA_R0 / (ISA_R0 + h);
        t->rho[i] = rho;
        t->drho[i] = rho * (n - 1.0) * ISA_LAPSE / T * g * g;
    }
}

ws_status ws__isa_table_rho(const ws__isa_table *t, double alt_msl_m,
                            double *rho)
{
    double u, s, s2, a, b;
    int i;
    if (!isfinite(alt_msl_m))
        return WS_E_NONFINITE;
    if (alt_msl_m < -500.0 || alt_msl_m > 11000.0)
        return WS_E_RANGE;
    u = (alt_msl_m - ISA_TAB_LO) / ISA_TAB_DH;
    i = (int)u;
    if (i > WS_ISA_TAB_N - 2)
        i = WS_ISA_TAB_N - 2;
    s = u - i;
    s2 = s * s;
    /* cubic Hermite on [i, i+1]: values and slopes (per cell: times DH) */
    a = s2 * (3.0 - 2.0 * s);            /* h01; h00 = 1 - h01 */
    b = s * (1.0 - s) * (1.0 - s);       /* h10 */
    *rho = t->rho[i] + a * (t->rho[i + 1] - t->rho[i])
           + ISA_TAB_DH * (b * t->drho[i] + s2 * (s - 1.0) * t->drho[i + 1]);
    return WS_OK;
}
