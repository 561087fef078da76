/*
 * ws_math.c -- 3-vector and 3x3 helpers (row-major matrices) and the
 * direction cosine matrix L_BE of Eq. 2.4 (corrected form, see
 * doc/theory.md section "Frames").
 */
#include "ws_internal.h"

void ws__mat3_vec(const double m[9], const double v[3], double out[3])
{
    double a = m[0] * v[0] + m[1] * v[1] + m[2] * v[2];
    double b = m[3] * v[0] + m[4] * v[1] + m[5] * v[2];
    double c = m[6] * v[0] + m[7] * v[1] + m[8] * v[2];
    out[0] = a;
    out[1] = b;
    out[2] = c;
}

void ws__mat3t_vec(const double m[9], const double v[3], double out[3])
{
    double a = m[0] * v[0] + m[3] * v[1] + m[6] * v[2];
    double b = m[1] * v[0] + m[4] * v[1] + m[7] * v[2];
    double c = m[2] * v[0] + m[5] * v[1] + m[8] * v[2];
    out[0] = a;
    out[1] = b;
    out[2] = c;
}

void ws__cross(const double a[3], const double b[3], double out[3])
{
    double x = a[1] * b[2] - a[2] * b[1];
    double y = a[2] * b[0] - a[0] * b[2];
    double z = a[0] * b[1] - a[1] * b[0];
    out[0] = x;
    out[1] = y;
    out[2] = z;
}

/* Eq. 2.4 with the scan's row 3, column 2 corrected to
 * c(ph)s(th)s(ps) - s(ph)c(ps). */
void ws_dcm_body_from_ned(const double euler_rad[3], double L[9])
{
    double sph = sin(euler_rad[0]), cph = cos(euler_rad[0]);
    double sth = sin(euler_rad[1]), cth = cos(euler_rad[1]);
    double sps = sin(euler_rad[2]), cps = cos(euler_rad[2]);
    L[0] = cth * cps;
    L[1] = cth * sps;
    L[2] = -sth;
    L[3] = sph * sth * cps - cph * sps;
    L[4] = sph * sth * sps + cph * cps;
    L[5] = sph * cth;
    L[6] = cph * sth * cps + sph * sps;
    L[7] = cph * sth * sps - sph * cps;
    L[8] = cph * cth;
}
