/*
 * ws_wind.c -- the one wind interface the equations see (Eq. 2.6 needs the
 * wind, its spatial gradient and its partial time derivative), and the
 * simplest kinds: constant, host callback, superposition.  Gridded and
 * analytic kinds live in their own files and build on ws__wind_new.
 */
#include "ws_internal.h"

#include <stdlib.h>
#include <string.h>

ws_status ws__wind_new(const char *kind, ws__wind_sample_fn sample,
                       ws__wind_destroy_fn destroy, void *impl, ws_wind **out,
                       ws_error *err)
{
    ws_wind *w;
    if (!out) {
        if (destroy)
            destroy(impl);
        return ws__error(err, WS_E_NULL, "output pointer is NULL");
    }
    *out = NULL;
    w = malloc(sizeof *w);
    if (!w) {
        if (destroy)
            destroy(impl);
        return ws__error(err, WS_E_NOMEM, "out of memory for wind '%s'",
                         kind);
    }
    w->kind = kind;
    w->sample = sample;
    w->destroy = destroy;
    w->impl = impl;
    w->zero_mean = 0;
    *out = w;
    return WS_OK;
}

void ws_wind_free(ws_wind *wind)
{
    if (!wind)
        return;
    if (wind->destroy)
        wind->destroy(wind->impl);
    free(wind);
}

const char *ws_wind_kind(const ws_wind *wind)
{
    return wind ? wind->kind : "none";
}

static ws_status mean_into(const ws_wind *w, double t, const double pos[3],
                           ws_wind_sample *out);

/* The public sampling calls: arguments checked, *out untouched on error. */
static ws_status sample_checked(const ws_wind *wind, double t_s,
                                const double pos_ned_m[3],
                                ws_wind_sample *out, int mean)
{
    ws_wind_sample s;
    ws_status rc;
    if (!wind || !pos_ned_m || !out)
        return WS_E_NULL;
    if (!isfinite(t_s) || !ws__all_finite(pos_ned_m, 3))
        return WS_E_NONFINITE;
    rc = mean ? mean_into(wind, t_s, pos_ned_m, &s)
              : wind->sample(wind->impl, t_s, pos_ned_m, &s);
    if (rc != WS_OK)
        return rc;
    /* A field can overflow inside itself at extreme but finite input
     * (turbulence phases at t = 1e308, advection of 1e300 m/s): such a
     * sample is an error, never a WS_OK full of NaN.  The equations check
     * their own derivatives instead (ws_eom.c), so only the public calls
     * pay for this. */
    if (!ws__all_finite(s.wind_ned_mps, 3) || !ws__all_finite(s.grad_ned_ps, 9)
        || !ws__all_finite(s.dwdt_ned_mps2, 3))
        return WS_E_NONFINITE;
    *out = s;
    return WS_OK;
}

ws_status ws_wind_sample_at(const ws_wind *wind, double t_s,
                            const double pos_ned_m[3], ws_wind_sample *out)
{
    return sample_checked(wind, t_s, pos_ned_m, out, 0);
}

ws_status ws_wind_sample_mean_at(const ws_wind *wind, double t_s,
                                 const double pos_ned_m[3],
                                 ws_wind_sample *out)
{
    return sample_checked(wind, t_s, pos_ned_m, out, 1);
}

/* ---- constant ------------------------------------------------------- */
static ws_status constant_sample(const void *impl, double t_s,
                                 const double pos[3], ws_wind_sample *out)
{
    (void)t_s;
    (void)pos;
    memset(out, 0, sizeof *out);
    memcpy(out->wind_ned_mps, impl, 3 * sizeof(double));
    return WS_OK;
}

ws_status ws_wind_create_constant(const double wind_ned_mps[3], ws_wind **out,
                                  ws_error *err)
{
    double *w;
    if (!out)
        return ws__error(err, WS_E_NULL, "output pointer is NULL");
    *out = NULL;   /* on every failure (doc/api.md, conventions) */
    if (!wind_ned_mps)
        return ws__error(err, WS_E_NULL, "NULL argument");
    if (!ws__all_finite(wind_ned_mps, 3))
        return ws__error(err, WS_E_NONFINITE, "wind is not finite");
    w = malloc(3 * sizeof *w);
    if (!w)
        return ws__error(err, WS_E_NOMEM, "out of memory");
    memcpy(w, wind_ned_mps, 3 * sizeof *w);
    return ws__wind_new("constant", constant_sample, free, w, out, err);
}

/* ---- host callback -------------------------------------------------- */
typedef struct callback_wind {
    ws_wind_fn fn;
    void *user;
} callback_wind;

static ws_status callback_sample(const void *impl, double t_s,
                                 const double pos[3], ws_wind_sample *out)
{
    const callback_wind *c = impl;
    /* straight into out (partly written on failure: ws_internal.h) */
    memset(out, 0, sizeof *out);
    if (c->fn(c->user, t_s, pos, out) != 0)
        return WS_E_CALLBACK;
    if (!ws__all_finite(out->wind_ned_mps, 3) ||
        !ws__all_finite(out->grad_ned_ps, 9) ||
        !ws__all_finite(out->dwdt_ned_mps2, 3))
        return WS_E_NONFINITE;
    return WS_OK;
}

ws_status ws_wind_create_callback(ws_wind_fn fn, void *user_data,
                                  ws_wind **out, ws_error *err)
{
    callback_wind *c;
    if (!out)
        return ws__error(err, WS_E_NULL, "output pointer is NULL");
    *out = NULL;   /* on every failure (doc/api.md, conventions) */
    if (!fn)
        return ws__error(err, WS_E_NULL, "NULL callback or output");
    c = malloc(sizeof *c);
    if (!c)
        return ws__error(err, WS_E_NOMEM, "out of memory");
    c->fn = fn;
    c->user = user_data;
    return ws__wind_new("callback", callback_sample, free, c, out, err);
}

/* ---- superposition -------------------------------------------------- */
typedef struct sum_wind {
    int32_t n;
    const ws_wind *parts[1]; /* n entries (struct hack via over-allocation) */
} sum_wind;

static void add_sample(ws_wind_sample *restrict acc,
                       const ws_wind_sample *restrict part)
{
    int i;
    for (i = 0; i < 3; i++)
        acc->wind_ned_mps[i] += part->wind_ned_mps[i];
    for (i = 0; i < 9; i++)
        acc->grad_ned_ps[i] += part->grad_ned_ps[i];
    for (i = 0; i < 3; i++)
        acc->dwdt_ned_mps2[i] += part->dwdt_ned_mps2[i];
}

static ws_status sum_sample(const void *impl, double t_s, const double pos[3],
                            ws_wind_sample *out)
{
    const sum_wind *s = impl;
    ws_wind_sample part;
    int32_t k;
    /* the first part starts the sum in out itself (n >= 1 by creation;
     * out may be left partly written on failure, see ws_internal.h) */
    {
        ws_status rc = s->parts[0]->sample(s->parts[0]->impl, t_s, pos, out);
        if (rc != WS_OK)
            return rc;
    }
    for (k = 1; k < s->n; k++) {
        ws_status rc = s->parts[k]->sample(s->parts[k]->impl, t_s, pos, &part);
        if (rc != WS_OK)
            return rc;
        add_sample(out, &part);
    }
    return WS_OK;
}

ws_status ws_wind_create_sum(const ws_wind *const *parts, int32_t n,
                             ws_wind **out, ws_error *err)
{
    sum_wind *s;
    int32_t k;
    if (!out)
        return ws__error(err, WS_E_NULL, "output pointer is NULL");
    *out = NULL;   /* on every failure (doc/api.md, conventions) */
    if (!parts)
        return ws__error(err, WS_E_NULL, "NULL argument");
    if (n < 1 || n > 1024)
        return ws__error(err, WS_E_RANGE, "part count %d not in 1..1024",
                         (int)n);
    for (k = 0; k < n; k++)
        if (!parts[k])
            return ws__error(err, WS_E_NULL, "part %d is NULL", (int)k);
    s = malloc(sizeof *s + (size_t)n * sizeof s->parts[0]);
    if (!s)
        return ws__error(err, WS_E_NOMEM, "out of memory");
    s->n = n;
    for (k = 0; k < n; k++)
        s->parts[k] = parts[k];
    return ws__wind_new("sum", sum_sample, free, s, out, err);
}

/* ---- time shift ------------------------------------------------------ */
typedef struct shift_wind {
    const ws_wind *base;
    double dt_s;
} shift_wind;

static ws_status shift_sample(const void *impl, double t_s, const double pos[3],
                              ws_wind_sample *out)
{
    const shift_wind *s = impl;
    double t = t_s + s->dt_s;
    if (!isfinite(t))
        return WS_E_NONFINITE;
    return s->base->sample(s->base->impl, t, pos, out);
}

ws_status ws_wind_create_time_shift(const ws_wind *base, double dt_s,
                                    ws_wind **out, ws_error *err)
{
    shift_wind *s;
    if (!out)
        return ws__error(err, WS_E_NULL, "output pointer is NULL");
    *out = NULL;   /* on every failure (doc/api.md, conventions) */
    if (!base)
        return ws__error(err, WS_E_NULL, "NULL argument");
    if (!isfinite(dt_s))
        return ws__error(err, WS_E_NONFINITE, "time shift %g s is not finite",
                         dt_s);
    s = malloc(sizeof *s);
    if (!s)
        return ws__error(err, WS_E_NOMEM, "out of memory");
    s->base = base;
    s->dt_s = dt_s;
    return ws__wind_new("time-shift", shift_sample, free, s, out, err);
}

/* ---- the mean wind -------------------------------------------------- */
/* The field without its turbulence: a zero-mean kind gives zero, a sum
 * the sum of its parts' means, a time shift its base's mean at the
 * shifted time, every other kind itself.  What a trim should see: a
 * trim on the full field would absorb the gust at the trim point into
 * the reference attitude, thrust and sink rate. */
static ws_status mean_into(const ws_wind *w, double t, const double pos[3],
                           ws_wind_sample *out)
{
    if (w->zero_mean) {
        memset(out, 0, sizeof *out);
        return WS_OK;
    }
    if (w->sample == sum_sample) {
        const sum_wind *s = w->impl;
        ws_wind_sample part;
        int32_t k;
        ws_status rc = mean_into(s->parts[0], t, pos, out);
        for (k = 1; k < s->n && rc == WS_OK; k++)
            if ((rc = mean_into(s->parts[k], t, pos, &part)) == WS_OK)
                add_sample(out, &part);
        return rc;
    }
    if (w->sample == shift_sample) {
        const shift_wind *s = w->impl;
        double ts = t + s->dt_s;
        if (!isfinite(ts))
            return WS_E_NONFINITE;
        return mean_into(s->base, ts, pos, out);
    }
    return w->sample(w->impl, t, pos, out);
}
