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
