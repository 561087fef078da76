/*
 * ws_status.c -- status text, version, build features, error helpers and
 * unit conversions.  Nothing here has state.
 */
#include "ws_internal.h"

#include <stdio.h>
#include <string.h>

const char *ws_strerror(ws_status code)
{
    switch (code) {
#define WS_STATUS_CASE_(name, value, text) \
    case value:                            \
        return text;
        WS_STATUS_LIST(WS_STATUS_CASE_)
#undef WS_STATUS_CASE_
    default:
        return "unknown status";
    }
}

int32_t ws_version_number(void) { return WS_VERSION_NUMBER; }
const char *ws_version_string(void) { return WS_VERSION_STRING; }

int32_t ws_has_feature(int32_t feature)
{
    switch (feature) {
    case WS_FEATURE_CVODE:
#ifdef WS_HAVE_CVODE
        return 1;
#else
        return 0;
#endif
    case WS_FEATURE_NETCDF:
#ifdef WS_HAVE_NETCDF
        return 1;
#else
        return 0;
#endif
    case WS_FEATURE_AVX2_GRID:
        return ws__grid_avx2();
    case WS_FEATURE_AVX2_TURB:
        return ws__turb_field_avx2();
    default:
        return 0;
    }
}

ws_status ws__verror(ws_error *err, ws_status code, const char *fmt,
                     va_list ap)
{
    if (err) {
        err->code = code;
        /* vsnprintf formats into our buffer; it prints nothing. */
        vsnprintf(err->message, sizeof err->message, fmt, ap);
    }
    return code;
}

ws_status ws__error(ws_error *err, ws_status code, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    ws__verror(err, code, fmt, ap);
    va_end(ap);
    return code;
}

/* SI value of one unit of `unit`; 0 for unknown units. */
static double unit_factor(int32_t unit)
{
    const double ft = 0.3048, lbf = 4.4482216152605;
    switch (unit) {
    case WS_UNIT_FT: return ft;
    case WS_UNIT_FT_S: return ft;
    case WS_UNIT_KT: return 1852.0 / 3600.0;
    case WS_UNIT_FPM: return ft / 60.0;
    case WS_UNIT_LBF: return lbf;
    case WS_UNIT_LB: return 0.45359237;
    case WS_UNIT_SLUG: return lbf / ft;               /* lbf s^2 / ft */
    case WS_UNIT_SLUG_FT2: return lbf * ft;          /* slug ft^2    */
    case WS_UNIT_FT2: return ft * ft;
    case WS_UNIT_SLUG_FT3: return lbf / (ft * ft * ft * ft);
    case WS_UNIT_DEG: return WS_PI / 180.0;
    case WS_UNIT_LBF_FT: return lbf * ft;
    case WS_UNIT_NMI: return 1852.0;
    default: return 0.0;
    }
}

double ws_to_si(double value, int32_t unit)
{
    double f = unit_factor(unit);
    return f == 0.0 ? NAN : value * f;
}

double ws_from_si(double value_si, int32_t unit)
{
    double f = unit_factor(unit);
    return f == 0.0 ? NAN : value_si / f;
}
