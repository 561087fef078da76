/*
 * ws_netcdf.c -- NetCDF interop for gridded winds (compiled only when the
 * build has NetCDF-C: WITH_NETCDF=1 adds -DWS_HAVE_NETCDF=1 and the flags
 * of `pkg-config netcdf`; ws_netcdf_stub.c supplies the same symbols
 * otherwise).
 *
 * Import reads CF-style gridded winds such as the u, v, w on
 * (time, z, y, x) that radar wind retrievals like PyDDA write through
 * Py-ART's write_grid, and export writes the same layout back.  The
 * accepted convention (names, units, missing values, axis order) is
 * specified in doc/netcdf.md; the rules in this file are that document's
 * implementation.  Frames: the file's x, y, z are the site frame of
 * windshear.h (x east, y north, z up, w positive up), the same frame a
 * ws_grid holds, so no sign or axis change happens here; the conversion
 * to F_E (north-east-down) is done once, by the grid wind.
 *
 * NetCDF-C is not thread-safe: these calls must not run concurrently
 * with other NetCDF calls in the process (doc/netcdf.md).  The library
 * keeps no state of its own here.
 */
#include "ws_internal.h"

#include <errno.h>

#include <netcdf.h>

#include <ctype.h>
#include <float.h>
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Even-spacing tolerance for coordinate variables, as a fraction of the
 * spacing: float32 coordinates of a 12 km box carry ~1e-3 m of rounding,
 * well under 1e-4 of any useful spacing (JAWS: 150 m -> 0.015 m). */
#define WS_NC_SPACING_RTOL 1e-4

/* Reflectivity has no "no data" value in a ws_grid; a missing
 * reflectivity means "no echo" and is stored as this floor (dBZ).  Missing
 * WINDS are an error instead (doc/netcdf.md). */
#define WS_NC_DBZ_FLOOR (-30.0)

#define WS_NC_ATT_CAP 256

/* ---- small helpers ------------------------------------------------------ */

static ws_status nc_status(ws_error *err, int nc, ws_status code,
                           const char *what, const char *path)
{
    return ws__error(err, code, "%s: %s: %s", path, what, nc_strerror(nc));
}

/* Case-insensitive equality (units and names from foreign writers vary in
 * case: "dBZ", "DBZ"). */
static int str_ieq(const char *a, const char *b)
{
    while (*a && *b) {
        if (tolower((unsigned char)*a) != tolower((unsigned char)*b))
            return 0;
        a++;
        b++;
    }
    return *a == *b;
}

/* Text attribute into buf, trimmed and NUL-terminated.  Returns 1 if the
 * attribute exists and is text, 0 if absent, -1 if present but not text. */
static int att_text(int ncid, int varid, const char *name, char *buf,
                    size_t cap)
{
    nc_type type;
    size_t len, start = 0;
    char *all;
    buf[0] = '\0';
    if (nc_inq_att(ncid, varid, name, &type, &len) != NC_NOERR)
        return 0;
    if (type == NC_STRING && len == 1) {
        /* NetCDF-4 writers (netCDF4-python, some xarray paths) may store
         * text attributes as one variable-length string. */
        char *str = NULL;
        if (nc_get_att_string(ncid, varid, name, &str) != NC_NOERR)
            return -1;
        len = str ? strlen(str) : 0;
        all = malloc(len + 1);
        if (all && len)
            memcpy(all, str, len);
        nc_free_string(1, &str);
        if (!all)
            return -1;
        all[len] = '\0';
        goto trim;
    }
    if (type != NC_CHAR)
        return -1;
    all = malloc(len + 1); /* nc_get_att_text writes the whole value */
    if (!all)
        return -1;
    if (len > 0 && nc_get_att_text(ncid, varid, name, all) != NC_NOERR) {
        free(all);
        return -1;
    }
    all[len] = '\0';
trim:
    /* Some writers count a trailing NUL in the length. */
    while (len > 0 && (isspace((unsigned char)all[len - 1]) ||
                       all[len - 1] == '\0'))
        all[--len] = '\0';
    while (all[start] && isspace((unsigned char)all[start]))
        start++;
    snprintf(buf, cap, "%s", all + start);
    free(all);
    return 1;
}

static int type_is_numeric(nc_type t)
{
    switch (t) {
    case NC_BYTE: case NC_SHORT: case NC_INT: case NC_FLOAT: case NC_DOUBLE:
    case NC_UBYTE: case NC_USHORT: case NC_UINT: case NC_INT64:
    case NC_UINT64:
        return 1;
    default:
        return 0;
    }
}

/* Largest grid an import accepts: nodes x snapshots per wind component
 * (2^28: 3.2 GB of float32 u, v, w; JAWS grids are 2e5).  Every axis has
 * at least 2 points, so no single axis may exceed a quarter of it. */
#define WS_NC_MAX_VALUES ((size_t)1 << 28)

/* NetCDF's default fill of a type, which marks never-written values
 * (CF 2.5.1; not applied to bytes): 1 and *fill, or 0. */
static int default_fill(nc_type type, double *fill)
{
    switch (type) {
    case NC_SHORT: *fill = NC_FILL_SHORT; return 1;
    case NC_INT: *fill = NC_FILL_INT; return 1;
    case NC_FLOAT: *fill = NC_FILL_FLOAT; return 1;
    case NC_DOUBLE: *fill = NC_FILL_DOUBLE; return 1;
    case NC_USHORT: *fill = NC_FILL_USHORT; return 1;
    case NC_UINT: *fill = NC_FILL_UINT; return 1;
    case NC_INT64: *fill = (double)NC_FILL_INT64; return 1;
    case NC_UINT64: *fill = (double)NC_FILL_UINT64; return 1;
    default: return 0;
    }
}

/* A numeric attribute of lo..hi values: returns the count read into v
 * (v has room for hi), 0 if the attribute is absent, -1 if it is there
 * but unusable (text, or a count outside lo..hi): a packing or masking
 * attribute that cannot be applied must not be ignored in silence. */
#define ATT_MAX 64
static int att_doubles(int ncid, int varid, const char *name, double *v,
                       size_t lo, size_t hi)
{
    nc_type type;
    size_t len;
    double tmp[ATT_MAX];
    if (nc_inq_att(ncid, varid, name, &type, &len) != NC_NOERR)
        return 0;
    if (!type_is_numeric(type) || len < lo || len > hi || len > ATT_MAX)
        return -1;
    if (nc_get_att_double(ncid, varid, name, tmp) != NC_NOERR)
        return -1;
    memcpy(v, tmp, len * sizeof *v);
    return (int)len;
}


/* ---- units ---------------------------------------------------------------
 * Factors to SI for the spellings radar and model writers use (Py-ART:
 * "m", "meters_per_second"; CF/UDUNITS: "m s-1"; some older files: km).
 * Returns 0 for an unknown unit. */
static double units_length(const char *u)
{
    static const char *const m[] = {"m", "meter", "meters", "metre",
                                    "metres"};
    static const char *const km[] = {"km", "kilometer", "kilometers",
                                     "kilometre", "kilometres"};
    size_t i;
    for (i = 0; i < sizeof m / sizeof m[0]; i++)
        if (str_ieq(u, m[i]))
            return 1.0;
    for (i = 0; i < sizeof km / sizeof km[0]; i++)
        if (str_ieq(u, km[i]))
            return 1000.0;
    return 0.0;
}

static double units_speed(const char *u)
{
    static const char *const mps[] = {
        "m/s", "m s-1", "m s**-1", "m s^-1", "m.s-1", "ms-1", "m/sec",
        "meter/second", "meters/second", "metre/second", "metres/second",
        "meter second-1", "meters_per_second", "meter_per_second",
        "metres_per_second", "metre_per_second", "meters per second",
        "meter per second", "metres per second", "metre per second"};
    static const char *const kt[] = {"kt", "kts", "knot", "knots"};
    size_t i;
    for (i = 0; i < sizeof mps / sizeof mps[0]; i++)
        if (str_ieq(u, mps[i]))
            return 1.0;
    for (i = 0; i < sizeof kt / sizeof kt[0]; i++)
        if (str_ieq(u, kt[i]))
            return 1852.0 / 3600.0; /* exact knot, as ws_to_si */
    return 0.0;
}

/* "s", "seconds", "minutes since 1982-08-05 18:45:00", ... .  The epoch
 * after "since" is not kept: ws_grid times have no epoch (windshear.h). */
static double units_time(const char *u)
{
    static const struct { const char *name; double f; } t[] = {
        {"s", 1.0}, {"sec", 1.0}, {"secs", 1.0}, {"second", 1.0},
        {"seconds", 1.0}, {"min", 60.0}, {"mins", 60.0}, {"minute", 60.0},
        {"minutes", 60.0}, {"h", 3600.0}, {"hr", 3600.0}, {"hrs", 3600.0},
        {"hour", 3600.0}, {"hours", 3600.0}, {"d", 86400.0},
        {"day", 86400.0}, {"days", 86400.0}};
    char word[32];
    size_t n = 0, i;
    while (u[n] && !isspace((unsigned char)u[n]) && n < sizeof word - 1) {
        word[n] = u[n];
        n++;
    }
    word[n] = '\0';
    if (u[n] && !isspace((unsigned char)u[n]))
        return 0.0;
    if (u[n]) { /* only "<unit> since <anything>" may follow */
        const char *rest = u + n;
        while (isspace((unsigned char)*rest))
            rest++;
        if (strncmp(rest, "since", 5) != 0 || !isspace((unsigned char)rest[5]))
            return 0.0;
        rest += 5;
        while (isspace((unsigned char)*rest))
            rest++;
        if (!*rest)   /* "since" needs its reference time (CF 4.4) */
            return 0.0;
    }
    for (i = 0; i < sizeof t / sizeof t[0]; i++)
        if (str_ieq(word, t[i].name))
            return t[i].f;
    return 0.0;
}

/* ---- import ---------------------------------------------------------------- */

typedef struct nc_axis {
    char dim[NC_MAX_NAME + 1]; /* dimension (and coordinate variable) name */
    size_t n;
    double origin_m;  /* smallest coordinate, SI */
    double spacing_m; /* > 0 */
    int flip;         /* 1: the file's coordinate decreases */
} nc_axis;

typedef struct nc_source {
    int ncid;
    const char *path;
    ws_error *err;
} nc_source;

/* Variable by name from a list, else by CF standard_name.  -1 if none. */
static int find_var(int ncid, const char *const *names, size_t nnames,
                    const char *std_name)
{
    size_t i;
    int varid, nvars;
    for (i = 0; i < nnames; i++)
        if (nc_inq_varid(ncid, names[i], &varid) == NC_NOERR)
            return varid;
    if (std_name && nc_inq_nvars(ncid, &nvars) == NC_NOERR) {
        char sn[WS_NC_ATT_CAP];
        for (varid = 0; varid < nvars; varid++)
            if (att_text(ncid, varid, "standard_name", sn, sizeof sn) == 1 &&
                strcmp(sn, std_name) == 0)
                return varid;
    }
    return -1;
}

/* Which CF axis a dimension is, from its coordinate variable's "axis",
 * "standard_name" or "positive" attributes, else its name.  '?' unknown. */
static char dim_axis(int ncid, int dimid)
{
    char name[NC_MAX_NAME + 1], att[WS_NC_ATT_CAP];
    int varid;
    if (nc_inq_dimname(ncid, dimid, name) != NC_NOERR)
        return '?';
    if (nc_inq_varid(ncid, name, &varid) == NC_NOERR) {
        if (att_text(ncid, varid, "axis", att, sizeof att) == 1 &&
            strlen(att) == 1)
            return (char)toupper((unsigned char)att[0]);
        if (att_text(ncid, varid, "standard_name", att, sizeof att) == 1) {
            if (!strcmp(att, "projection_x_coordinate"))
                return 'X';
            if (!strcmp(att, "projection_y_coordinate"))
                return 'Y';
            if (!strcmp(att, "projection_z_coordinate") ||
                !strcmp(att, "height") || !strcmp(att, "altitude"))
                return 'Z';
            if (!strcmp(att, "time"))
                return 'T';
        }
        if (att_text(ncid, varid, "positive", att, sizeof att) == 1)
            return 'Z';
    }
    if (str_ieq(name, "x"))
        return 'X';
    if (str_ieq(name, "y"))
        return 'Y';
    if (str_ieq(name, "z") || str_ieq(name, "height") ||
        str_ieq(name, "altitude"))
        return 'Z';
    if (str_ieq(name, "time") || str_ieq(name, "t"))
        return 'T';
    return '?';
}

/* Read, check and describe one spatial coordinate variable. */
static ws_status read_axis(const nc_source *s, int dimid, char want,
                           nc_axis *ax)
{
    int varid, ndims, vdim;
    nc_type type;
    char units[WS_NC_ATT_CAP];
    double *c, f, d, tol;
    size_t i;
    ws_status rc = WS_OK;
    const char *path = s->path;

    nc_inq_dim(s->ncid, dimid, ax->dim, &ax->n);
    if (nc_inq_varid(s->ncid, ax->dim, &varid) != NC_NOERR)
        return ws__error(s->err, WS_E_FORMAT,
                         "%s: dimension '%s' (%c axis) has no coordinate "
                         "variable '%s'", path, ax->dim, want, ax->dim);
    nc_inq_var(s->ncid, varid, NULL, &type, &ndims, NULL, NULL);
    if (ndims != 1 || !type_is_numeric(type))
        return ws__error(s->err, WS_E_FORMAT,
                         "%s: coordinate variable '%s' must be 1-D numeric",
                         path, ax->dim);
    nc_inq_vardimid(s->ncid, varid, &vdim);
    if (vdim != dimid)
        return ws__error(s->err, WS_E_FORMAT,
                         "%s: coordinate variable '%s' is not on dimension "
                         "'%s'", path, ax->dim, ax->dim);
    if (ax->n > WS_NC_MAX_VALUES / 4)   /* before reading the coordinate */
        return ws__error(s->err, WS_E_RANGE, "%s: axis '%s' has %zu points, "
                         "more than the import limit allows", path, ax->dim,
                         ax->n);
    if (ax->n < 2 || ax->n > (size_t)INT32_MAX)
        return ws__error(s->err, WS_E_FORMAT,
                         "%s: %c axis '%s' has %zu points; a grid needs at "
                         "least 2 per axis", path, want, ax->dim, ax->n);
    if (att_text(s->ncid, varid, "units", units, sizeof units) != 1)
        return ws__error(s->err, WS_E_FORMAT,
                         "%s: coordinate variable '%s' has no text 'units' "
                         "attribute (m or km required)", path, ax->dim);
    f = units_length(units);
    if (f == 0.0)
        return ws__error(s->err, WS_E_FORMAT,
                         "%s: coordinate variable '%s' has units \"%s\"; "
                         "expected a length (m or km)", path, ax->dim, units);
    if (want == 'Z' &&
        att_text(s->ncid, varid, "positive", units, sizeof units) == 1 &&
        str_ieq(units, "down"))
        return ws__error(s->err, WS_E_FORMAT,
                         "%s: z coordinate '%s' is positive down; heights "
                         "(positive up) are required", path, ax->dim);

    c = malloc(ax->n * sizeof *c);
    if (!c)
        return ws__error(s->err, WS_E_NOMEM, "%s: out of memory", path);
    {
        int nc = nc_get_var_double(s->ncid, varid, c);
        if (nc != NC_NOERR) {
            rc = nc_status(s->err, nc, WS_E_FORMAT, ax->dim, path);
            goto done;
        }
    }
    for (i = 0; i < ax->n; i++) {
        c[i] *= f;
        if (!isfinite(c[i])) {
            rc = ws__error(s->err, WS_E_NONFINITE,
                           "%s: coordinate %s[%zu] is not finite", path,
                           ax->dim, i);
            goto done;
        }
    }
    /* Mean spacing from the end points; every node must sit on the
     * lattice within the tolerance. */
    d = (c[ax->n - 1] - c[0]) / (double)(ax->n - 1);
    if (!(fabs(d) > 0.0) || !isfinite(d)) {
        rc = ws__error(s->err, WS_E_FORMAT,
                       "%s: coordinate '%s' has zero extent", path, ax->dim);
        goto done;
    }
    tol = WS_NC_SPACING_RTOL * fabs(d);
    for (i = 1; i < ax->n; i++) {
        double expect = c[0] + (double)i * d;
        if (!(fabs(c[i] - expect) <= tol)) {
            rc = ws__error(s->err, WS_E_FORMAT,
                           "%s: coordinate '%s' is not evenly spaced: "
                           "%s[%zu] = %.6g m, a regular grid from %.6g m "
                           "every %.6g m puts it at %.6g m", path, ax->dim,
                           ax->dim, i, c[i], c[0], d, expect);
            goto done;
        }
    }
    ax->flip = d < 0.0;
    ax->spacing_m = fabs(d);
    ax->origin_m = ax->flip ? c[ax->n - 1] : c[0];
    {
        /* our own exports carry the exact spacing: the end-point mean
         * above can be a few ulp off it, which a .wsg -> .nc -> .wsg
         * round trip should not add */
        double sp;
        if (att_doubles(s->ncid, varid, "ws_spacing_m", &sp, 1, 1) == 1 &&
            isfinite(sp) && fabs(sp - fabs(d)) <= tol)
            ax->spacing_m = sp;
    }
done:
    free(c);
    return rc;
}

/* Snapshot times: from the time coordinate of a 4-D file, or a scalar /
 * length-1 "time" variable of a 3-D one (0 if none). */
static ws_status read_times(const nc_source *s, int tdim, size_t nt,
                            double *times)
{
    char name[NC_MAX_NAME + 1], units[WS_NC_ATT_CAP];
    int varid, ndims;
    nc_type type;
    size_t i, len = 1;
    double f;
    int nc;

    if (tdim >= 0) {
        nc_inq_dimname(s->ncid, tdim, name);
    } else {
        strcpy(name, "time");
    }
    if (nc_inq_varid(s->ncid, name, &varid) != NC_NOERR) {
        if (nt > 1)
            return ws__error(s->err, WS_E_FORMAT,
                             "%s: %zu snapshots but no time coordinate "
                             "variable '%s'", s->path, nt, name);
        times[0] = 0.0;
        return WS_OK;
    }
    nc_inq_var(s->ncid, varid, NULL, &type, &ndims, NULL, NULL);
    if (ndims == 1) {
        int vdim;
        nc_inq_vardimid(s->ncid, varid, &vdim);
        nc_inq_dimlen(s->ncid, vdim, &len);
        if (tdim >= 0 && vdim != tdim)
            len = (size_t)-1;   /* a coordinate of another dimension */
    }
    if (!type_is_numeric(type) || ndims > 1 || len != nt)
        return ws__error(s->err, WS_E_FORMAT,
                         "%s: time variable '%s' must be numeric with one "
                         "value per snapshot (%zu)", s->path, name, nt);
    if (att_text(s->ncid, varid, "units", units, sizeof units) != 1)
        return ws__error(s->err, WS_E_FORMAT,
                         "%s: time variable '%s' has no text 'units' "
                         "attribute", s->path, name);
    f = units_time(units);
    if (f == 0.0)
        return ws__error(s->err, WS_E_FORMAT,
                         "%s: time variable '%s' has units \"%s\"; expected "
                         "seconds, minutes, hours or days [since ...]",
                         s->path, name, units);
    nc = nc_get_var_double(s->ncid, varid, times);
    if (nc != NC_NOERR)
        return nc_status(s->err, nc, WS_E_FORMAT, name, s->path);
    {
        /* a missing time is no time: _FillValue, missing_value, or the
         * type's default fill when no _FillValue is given */
        double fill[1], miss[ATT_MAX];
        int nf = att_doubles(s->ncid, varid, "_FillValue", fill, 1, 1);
        int nm = att_doubles(s->ncid, varid, "missing_value", miss, 1,
                             ATT_MAX);
        size_t k;
        if (nf < 0 || nm < 0)
            return ws__error(s->err, WS_E_FORMAT, "%s: time variable '%s' "
                             "has an unusable _FillValue or missing_value",
                             s->path, name);
        if (nf == 0)
            nf = default_fill(type, &fill[0]);
        for (i = 0; i < nt; i++) {
            int bad = nf == 1 && times[i] == fill[0];
            for (k = 0; k < (size_t)nm; k++)
                bad |= times[i] == miss[k];
            if (bad)
                return ws__error(s->err, WS_E_FORMAT, "%s: time[%zu] is "
                                 "missing (a fill value)", s->path, i);
        }
    }
    for (i = 0; i < nt; i++) {
        times[i] *= f;
        if (!isfinite(times[i]))
            return ws__error(s->err, WS_E_NONFINITE,
                             "%s: time[%zu] is not finite", s->path, i);
        if (i > 0 && !(times[i] > times[i - 1]))
            return ws__error(s->err, WS_E_FORMAT,
                             "%s: times are not strictly increasing: "
                             "time[%zu] = %.9g s after time[%zu] = %.9g s",
                             s->path, i, times[i], i - 1, times[i - 1]);
    }
    return WS_OK;
}

/* How one data variable marks missing values and packs its data (CF
 * sections 2.5.1 and 8.1: _FillValue, missing_value, valid_min/max/range,
 * scale_factor, add_offset; all tested on the packed value). */
typedef struct nc_field {
    const char *label;   /* "u", "v", "w", "reflectivity" */
    int varid;
    char name[NC_MAX_NAME + 1];
    double fill;
    int has_fill;
    double missing[64];
    size_t nmissing;
    double vmin, vmax;
    double scale, offset; /* unpacked = packed * scale + offset */
    double to_si;         /* unit factor after unpacking */
} nc_field;

static ws_status bad_att(const nc_source *s, const char *var,
                         const char *att, const char *want)
{
    return ws__error(s->err, WS_E_FORMAT, "%s: variable '%s' has an "
                     "unusable '%s' attribute (want %s)", s->path, var, att,
                     want);
}

static ws_status field_setup(const nc_source *s, int varid,
                             const char *label, int is_dbz, nc_field *fd)
{
    nc_type type;
    char units[WS_NC_ATT_CAP];
    double r[2];
    int n;
    memset(fd, 0, sizeof *fd);
    fd->label = label;
    fd->varid = varid;
    nc_inq_var(s->ncid, varid, fd->name, &type, NULL, NULL, NULL);
    if (!type_is_numeric(type))
        return ws__error(s->err, WS_E_FORMAT,
                         "%s: variable '%s' (%s) is not numeric", s->path,
                         fd->name, label);
    if (att_text(s->ncid, varid, "units", units, sizeof units) != 1)
        return ws__error(s->err, WS_E_FORMAT,
                         "%s: variable '%s' (%s) has no text 'units' "
                         "attribute", s->path, fd->name, label);
    if (is_dbz) {
        fd->to_si = str_ieq(units, "dBZ") ? 1.0 : 0.0;
        if (fd->to_si == 0.0)
            return ws__error(s->err, WS_E_FORMAT,
                             "%s: variable '%s' (reflectivity) has units "
                             "\"%s\"; expected dBZ", s->path, fd->name,
                             units);
    } else {
        fd->to_si = units_speed(units);
        if (fd->to_si == 0.0)
            return ws__error(s->err, WS_E_FORMAT,
                             "%s: variable '%s' (%s) has units \"%s\"; "
                             "expected a speed (m/s, m s-1, "
                             "meters_per_second, knots)", s->path, fd->name,
                             label, units);
    }
    if ((n = att_doubles(s->ncid, varid, "_FillValue", &fd->fill, 1, 1)) < 0)
        return bad_att(s, fd->name, "_FillValue", "one number");
    if (n == 1)
        fd->has_fill = 1;
    else
        fd->has_fill = default_fill(type, &fd->fill);
    if ((n = att_doubles(s->ncid, varid, "missing_value", fd->missing, 1,
                         sizeof fd->missing / sizeof fd->missing[0])) < 0)
        return bad_att(s, fd->name, "missing_value", "1 to 64 numbers");
    fd->nmissing = (size_t)n;
    fd->vmin = -HUGE_VAL;
    fd->vmax = HUGE_VAL;
    if ((n = att_doubles(s->ncid, varid, "valid_range", r, 2, 2)) < 0)
        return bad_att(s, fd->name, "valid_range", "two numbers");
    if (n == 2) {
        fd->vmin = r[0];
        fd->vmax = r[1];
    } else {
        if ((n = att_doubles(s->ncid, varid, "valid_min", r, 1, 1)) < 0)
            return bad_att(s, fd->name, "valid_min", "one number");
        if (n == 1)
            fd->vmin = r[0];
        if ((n = att_doubles(s->ncid, varid, "valid_max", r, 1, 1)) < 0)
            return bad_att(s, fd->name, "valid_max", "one number");
        if (n == 1)
            fd->vmax = r[0];
    }
    fd->scale = 1.0;
    fd->offset = 0.0;
    if (att_doubles(s->ncid, varid, "scale_factor", &fd->scale, 1, 1) < 0)
        return bad_att(s, fd->name, "scale_factor", "one number");
    if (att_doubles(s->ncid, varid, "add_offset", &fd->offset, 1, 1) < 0)
        return bad_att(s, fd->name, "add_offset", "one number");
    if (!isfinite(fd->scale) || !isfinite(fd->offset) || fd->scale == 0.0)
        return ws__error(s->err, WS_E_FORMAT,
                         "%s: variable '%s' has an unusable scale_factor or "
                         "add_offset", s->path, fd->name);
    return WS_OK;
}

static int is_missing(const nc_field *fd, double raw)
{
    size_t i;
    if (isnan(raw))
        return 1; /* NaN is how xarray and Py-ART mask float data */
    if (fd->has_fill && raw == fd->fill)
        return 1;
    for (i = 0; i < fd->nmissing; i++)
        if (raw == fd->missing[i])
            return 1;
    return raw < fd->vmin || raw > fd->vmax;
}

/* Read snapshot it of one field into vals (ws_grid layout, x fastest),
 * converting units and reversing decreasing axes. */
static ws_status read_field(const nc_source *s, const nc_field *fd,
                            const nc_axis ax[3], int rank, size_t it,
                            double *raw, float *vals)
{
    size_t start[4] = {0, 0, 0, 0}, count[4];
    size_t nx = ax[0].n, ny = ax[1].n, nz = ax[2].n;
    size_t ix, iy, iz, nbad = 0, first = 0;
    int k = 0, nc;
    const int is_dbz = !strcmp(fd->label, "reflectivity");

    if (rank == 4) {
        start[0] = it;
        count[k++] = 1;
    }
    count[k++] = nz;
    count[k++] = ny;
    count[k++] = nx;
    nc = nc_get_vara_double(s->ncid, fd->varid, start, count, raw);
    if (nc != NC_NOERR)
        return nc_status(s->err, nc, WS_E_FORMAT, fd->name, s->path);

    for (iz = 0; iz < nz; iz++)
        for (iy = 0; iy < ny; iy++)
            for (ix = 0; ix < nx; ix++) {
                size_t fx = ax[0].flip ? nx - 1 - ix : ix;
                size_t fy = ax[1].flip ? ny - 1 - iy : iy;
                size_t fz = ax[2].flip ? nz - 1 - iz : iz;
                size_t src = fx + nx * (fy + ny * fz);
                double r = raw[src], v;
                if (is_missing(fd, r)) {
                    if (is_dbz) {
                        v = WS_NC_DBZ_FLOOR;
                    } else {
                        if (nbad++ == 0)
                            first = src;
                        continue;
                    }
                } else {
                    v = (r * fd->scale + fd->offset) * fd->to_si;
                    if (!isfinite(v) || fabs(v) > FLT_MAX)
                        return ws__error(
                            s->err, WS_E_NONFINITE,
                            "%s: %s[time=%zu, z=%zu, y=%zu, x=%zu] = %g is "
                            "not a finite float", s->path, fd->name, it,
                            fz, fy, fx, r);
                }
                vals[ix + nx * (iy + ny * iz)] = (float)v;
            }
    if (nbad > 0) {
        size_t fx = first % nx, fy = (first / nx) % ny, fz = first / nx / ny;
        return ws__error(s->err, WS_E_NONFINITE,
                         "%s: %s has %zu missing value(s) in snapshot %zu "
                         "(first at z=%zu, y=%zu, x=%zu: %g); missing winds "
                         "are not filled, fill or crop them first "
                         "(doc/netcdf.md)", s->path, fd->name, nbad, it, fz,
                         fy, fx, raw[first]);
    }
    return WS_OK;
}

static void dims_text(int ncid, const int *dimids, int n, char *buf,
                      size_t cap)
{
    int i;
    size_t used = 0;
    buf[0] = '\0';
    for (i = 0; i < n && used < cap; i++) {
        char name[NC_MAX_NAME + 1] = "?";
        nc_inq_dimname(ncid, dimids[i], name);
        used += (size_t)snprintf(buf + used, cap - used, "%s%s",
                                 i ? ", " : "", name);
    }
}

/* Copy at most cap - 1 bytes and terminate (names are labels: a long
 * title is cut, not an error). */
static void copy_cut(char *dst, size_t cap, const char *src)
{
    size_t n = strlen(src);
    if (n >= cap)
        n = cap - 1;
    memcpy(dst, src, n);
    dst[n] = '\0';
}

/* Grid name: the global "title", else the file's base name. */
static void grid_name(int ncid, const char *path, char *name, size_t cap)
{
    char title[WS_NC_ATT_CAP];
    if (att_text(ncid, NC_GLOBAL, "title", title, sizeof title) == 1 &&
        title[0]) {
        copy_cut(name, cap, title);
    } else {
        const char *base = strrchr(path, '/');
        char *dot;
        copy_cut(name, cap, base ? base + 1 : path);
        dot = strrchr(name, '.');
        if (dot && dot != name)
            *dot = '\0';
    }
}

static ws_status import_open(const nc_source *s, ws_grid **out)
{
    static const char *const u_names[] = {"u", "U"};
    static const char *const v_names[] = {"v", "V"};
    static const char *const w_names[] = {"w", "W"};
    static const char *const z_names[] = {"reflectivity", "DBZ", "dbz",
                                          "corrected_reflectivity"};
    static const char *const labels[4] = {"u", "v", "w", "reflectivity"};
    const char *path = s->path;
    int ncid = s->ncid, varids[4], dimids[4][NC_MAX_VAR_DIMS], rank = 0;
    int nfields = 3, k, i, tdim = -1;
    nc_field fields[4];
    nc_axis ax[3]; /* x, y, z */
    ws_grid_desc d;
    ws_grid *g = NULL;
    double *times = NULL, *raw = NULL;
    float *vals = NULL;
    size_t nt = 1, npts;
    ws_status rc;
    char buf[WS_NC_ATT_CAP];

    varids[0] = find_var(ncid, u_names, 2, "eastward_wind");
    varids[1] = find_var(ncid, v_names, 2, "northward_wind");
    varids[2] = find_var(ncid, w_names, 2, "upward_air_velocity");
    varids[3] = find_var(ncid, z_names, 4, "equivalent_reflectivity_factor");
    for (k = 0; k < 3; k++)
        if (varids[k] < 0)
            return ws__error(s->err, WS_E_FORMAT,
                             "%s: no wind variable '%s' (nor one with "
                             "standard_name %s)", path, labels[k],
                             k == 0 ? "eastward_wind"
                                    : k == 1 ? "northward_wind"
                                             : "upward_air_velocity");
    if (varids[3] >= 0)
        nfields = 4;

    for (k = 0; k < nfields; k++) {
        int nd;
        nc_inq_varndims(ncid, varids[k], &nd);
        if (nd > NC_MAX_VAR_DIMS)
            return ws__error(s->err, WS_E_FORMAT, "%s: too many dims", path);
        nc_inq_vardimid(ncid, varids[k], dimids[k]);
        if (k == 0) {
            rank = nd;
            if (rank != 3 && rank != 4) {
                dims_text(ncid, dimids[0], nd, buf, sizeof buf);
                return ws__error(s->err, WS_E_FORMAT,
                                 "%s: u has dimensions (%s); expected "
                                 "(time, z, y, x) or (z, y, x)", path, buf);
            }
        } else if (nd != rank ||
                   memcmp(dimids[k], dimids[0], (size_t)rank * sizeof(int))) {
            char a[WS_NC_ATT_CAP];
            char nm[NC_MAX_NAME + 1];
            nc_inq_varname(ncid, varids[k], nm);
            dims_text(ncid, dimids[0], rank, a, sizeof a);
            dims_text(ncid, dimids[k], nd, buf, sizeof buf);
            return ws__error(s->err, WS_E_FORMAT,
                             "%s: dimensions mismatch: '%s' is on (%s) but u "
                             "is on (%s)", path, nm, buf, a);
        }
    }

    /* Axis order: (T?, Z, Y, X), x fastest, as Py-ART writes and as the
     * ws_grid layout is.  Transposed files are rejected, not guessed. */
    {
        const char want4[] = "TZYX";
        const char *want = rank == 4 ? want4 : want4 + 1;
        for (i = 0; i < rank; i++) {
            char a = dim_axis(ncid, dimids[0][i]);
            if (a != '?' && a != want[i]) {
                dims_text(ncid, dimids[0], rank, buf, sizeof buf);
                return ws__error(s->err, WS_E_FORMAT,
                                 "%s: u has dimensions (%s), axes in the "
                                 "wrong order; expected (%s) as (%s)", path,
                                 buf, rank == 4 ? "time, z, y, x" : "z, y, x",
                                 want);
            }
        }
    }
    if (rank == 4) {
        tdim = dimids[0][0];
        nc_inq_dimlen(ncid, tdim, &nt);
        if (nt < 1 || nt > (size_t)INT32_MAX)
            return ws__error(s->err, WS_E_FORMAT,
                             "%s: the time dimension has %zu snapshots",
                             path, nt);
    }
    for (k = 0; k < 3; k++) {
        rc = read_axis(s, dimids[0][rank - 1 - k], "XYZ"[k], &ax[k]);
        if (rc != WS_OK)
            return rc;
    }
    npts = ax[0].n * ax[1].n;
    if (npts / ax[1].n != ax[0].n || (npts * ax[2].n) / ax[2].n != npts ||
        npts * ax[2].n > SIZE_MAX / sizeof(double))
        return ws__error(s->err, WS_E_FORMAT, "%s: grid too large", path);
    npts *= ax[2].n;
    /* A NetCDF-4 file of a few hundred kB can declare a grid of 1e9 never
     * written values; cap what an import may allocate (doc/netcdf.md). */
    if (npts > WS_NC_MAX_VALUES || nt > WS_NC_MAX_VALUES / npts)
        return ws__error(s->err, WS_E_RANGE, "%s: %zu nodes x %zu snapshots "
                         "is more than the import limit of %lu values per "
                         "component", path, npts, nt,
                         (unsigned long)WS_NC_MAX_VALUES);

    for (k = 0; k < nfields; k++) {
        rc = field_setup(s, varids[k], labels[k], k == 3, &fields[k]);
        if (rc != WS_OK)
            return rc;
    }

    times = malloc(nt * sizeof *times);
    raw = malloc(npts * sizeof *raw);
    vals = malloc(npts * sizeof *vals);
    if (!times || !raw || !vals) {
        rc = ws__error(s->err, WS_E_NOMEM, "%s: out of memory", path);
        goto done;
    }
    rc = read_times(s, tdim, nt, times);
    if (rc != WS_OK)
        goto done;

    ws_grid_desc_init(&d);
    d.nx = (int32_t)ax[0].n;
    d.ny = (int32_t)ax[1].n;
    d.nz = (int32_t)ax[2].n;
    d.nt = (int32_t)nt;
    for (k = 0; k < 3; k++) {
        d.origin_m[k] = ax[k].origin_m;
        d.spacing_m[k] = ax[k].spacing_m;
    }
    d.has_reflectivity = nfields == 4;
    d.storage = WS_STORE_F32; /* float data stay float unless asked */
    if (att_text(ncid, NC_GLOBAL, "ws_storage", buf, sizeof buf) == 1 &&
        !strcmp(buf, "q16"))
        d.storage = WS_STORE_Q16;
    grid_name(ncid, path, d.name, sizeof d.name);

    rc = ws_grid_create(&d, times, &g, s->err);
    if (rc != WS_OK)
        goto done;
    for (i = 0; i < (int)nt; i++)
        for (k = 0; k < nfields; k++) {
            rc = read_field(s, &fields[k], ax, rank, (size_t)i, raw, vals);
            if (rc != WS_OK)
                goto done;
            rc = ws_grid_set_var(g, k, i, vals);
            if (rc != WS_OK) {
                ws__error(s->err, rc, "%s: storing %s of snapshot %d: %s",
                          path, fields[k].name, i, ws_strerror(rc));
                goto done;
            }
        }
    *out = g;
    g = NULL;
done:
    ws_grid_free(g);
    free(times);
    free(raw);
    free(vals);
    return rc;
}

/* ---- classic formats: the file must be as long as its header says ------ */

/* NetCDF-C reads the classic formats (CDF-1, CDF-2 64-bit offset, CDF-5)
 * through its own I/O layer, which returns zeros, without an error, for
 * bytes past the end of the file: a truncated file would import with
 * silently zeroed values.  The variables' begin offsets are not in
 * NetCDF-C's API, so the header is read here (the NetCDF "classic format
 * specification" and its CDF-5 extension) just far enough to know where
 * the last variable's data end, and a shorter file is refused.
 *
 * The bytes are untrusted: every count is read as an unsigned integer,
 * every size computed in uint64_t with overflow checks, and skipping a
 * name or an attribute's values reads them (so a count larger than the
 * file ends the header at the end of the file, "truncated", instead of
 * an allocation or a seek).  Only the dimension lengths are stored, in an
 * array grown as they are read (each costs at least 8 bytes of header).
 *
 * The file's length is established by reading it to the required end, in
 * 4 KiB pieces into a stack buffer, counting bytes: constant memory for a
 * file of any size, and no fseek/ftell, whose long offsets stop at 2 GiB
 * where long is 32-bit (Windows, 32-bit POSIX without large-file
 * support).  The cost is one sequential read of the data, which the
 * import then reads again through NetCDF-C (mostly from the page cache).
 * An import holds at most 2^28 values per component, a few GB of winds;
 * other variables in the file, which the import skips, are read here
 * too when they lie before the required end. */

typedef enum {
    CDF_OK = 0,
    CDF_SHORT, /* the file ends first: truncated */
    CDF_BAD,   /* inconsistent header */
    CDF_NOMEM,
    CDF_IO
} cdf_rc;

typedef struct cdf_reader {
    FILE *f;
    uint64_t pos;       /* bytes read so far */
    uint64_t need;      /* on CDF_SHORT: the bytes the header requires */
    int in_header;      /* on CDF_SHORT: 1 if the header itself is cut */
    const char *why;    /* on CDF_BAD */
    int nn;             /* bytes of a count / size: 4, or 8 in CDF-5 */
    int version;        /* 1, 2 or 5 */
} cdf_reader;

static cdf_rc cdf_read(cdf_reader *r, unsigned char *b, size_t n)
{
    size_t got = fread(b, 1, n, r->f);
    r->pos += got;
    if (got == n)
        return CDF_OK;
    if (ferror(r->f))
        return CDF_IO;
    r->need = r->pos - got + n;
    return CDF_SHORT;
}

/* Skip n bytes by reading them. */
static cdf_rc cdf_skip(cdf_reader *r, uint64_t n)
{
    unsigned char b[4096];
    uint64_t target = n > UINT64_MAX - r->pos ? UINT64_MAX : r->pos + n;
    while (n > 0) {
        size_t k = n < sizeof b ? (size_t)n : sizeof b;
        cdf_rc rc = cdf_read(r, b, k);
        if (rc != CDF_OK) {
            if (rc == CDF_SHORT)
                r->need = target;
            return rc;
        }
        n -= k;
    }
    return CDF_OK;
}

/* A big-endian unsigned integer of n (4 or 8) bytes. */
static cdf_rc cdf_uint(cdf_reader *r, int n, uint64_t *v)
{
    unsigned char b[8];
    int i;
    cdf_rc rc = cdf_read(r, b, (size_t)n);
    if (rc != CDF_OK)
        return rc;
    *v = 0;
    for (i = 0; i < n; i++)
        *v = (*v << 8) | b[i];
    return CDF_OK;
}

static cdf_rc cdf_bad(cdf_reader *r, const char *why)
{
    r->why = why;
    return CDF_BAD;
}

/* A count or size (NON_NEG): 4 bytes, or a non-negative INT64 in CDF-5. */
static cdf_rc cdf_count(cdf_reader *r, uint64_t *v)
{
    cdf_rc rc = cdf_uint(r, r->nn, v);
    if (rc == CDF_OK && r->nn == 8 && *v > (uint64_t)INT64_MAX)
        return cdf_bad(r, "a negative count");
    return rc;
}

/* Bytes per value of an external type; 0 if not a classic type. */
static unsigned cdf_type_size(const cdf_reader *r, uint64_t t)
{
    static const unsigned char sz[12] = {0, 1, 1, 2, 4, 4, 8,
                                         1, 2, 4, 8, 8};
    if (t < 1 || t > (r->version == 5 ? 11u : 6u))
        return 0;
    return sz[t];
}

/* n rounded up to a multiple of 4; 0 on overflow of a nonzero n. */
static int cdf_pad4(uint64_t n, uint64_t *out)
{
    if (n > UINT64_MAX - 3)
        return 0;
    *out = (n + 3) & ~(uint64_t)3;
    return 1;
}

/* name = nelems namestring, padded to 4 bytes */
static cdf_rc cdf_skip_name(cdf_reader *r)
{
    uint64_t n, p;
    cdf_rc rc = cdf_count(r, &n);
    if (rc != CDF_OK)
        return rc;
    if (!cdf_pad4(n, &p))
        return cdf_bad(r, "a name longer than any file");
    return cdf_skip(r, p);
}

/* A list's tag and count.  NetCDF-C accepts any tag on an empty list
 * (ABSENT is two zeros, but it does not insist), so only a non-empty list
 * must carry its tag. */
static cdf_rc cdf_list(cdf_reader *r, uint64_t want, uint64_t *n)
{
    uint64_t tag;
    cdf_rc rc = cdf_uint(r, 4, &tag);
    if (rc == CDF_OK)
        rc = cdf_count(r, n);
    if (rc == CDF_OK && *n > 0 && tag != want)
        return cdf_bad(r, "a list with the wrong tag");
    return rc;
}

/* att_list: skipped, values and all. */
static cdf_rc cdf_skip_atts(cdf_reader *r)
{
    uint64_t n, i;
    cdf_rc rc = cdf_list(r, 0x0C, &n);
    for (i = 0; rc == CDF_OK && i < n; i++) {
        uint64_t type, len, bytes;
        unsigned sz;
        rc = cdf_skip_name(r);
        if (rc == CDF_OK)
            rc = cdf_uint(r, 4, &type);
        if (rc == CDF_OK)
            rc = cdf_count(r, &len);
        if (rc != CDF_OK)
            break;
        sz = cdf_type_size(r, type);
        if (!sz)
            return cdf_bad(r, "an attribute of an unknown type");
        if (len > UINT64_MAX / sz || !cdf_pad4(len * sz, &bytes))
            return cdf_bad(r, "an attribute longer than any file");
        rc = cdf_skip(r, bytes);
    }
    return rc;
}

/* Parse the header of a classic file open at its first byte and read on
 * to where its data end; *required is that length and *have the bytes
 * read: the file's whole length if it is shorter (CDF_SHORT), else
 * *required (CDF_OK). */
static cdf_rc cdf_check(cdf_reader *r, uint64_t *required, uint64_t *have)
{
    unsigned char magic[4];
    uint64_t numrecs, ndims, nvars, i, *dims = NULL, cap = 0;
    uint64_t end = 0;             /* end of the non-record data */
    uint64_t rec_end = 0;         /* max begin + one record's data */
    uint64_t recsize = 0, last_rec = 0, nrecvars = 0;
    int streaming, offsize;
    cdf_rc rc;

    *required = *have = 0;
    r->in_header = 1;
    rc = cdf_read(r, magic, 4);
    if (rc == CDF_SHORT) /* no signature: no claim to be classic NetCDF */
        rc = cdf_bad(r, "no classic-format signature");
    if (rc != CDF_OK)
        goto out;
    if (memcmp(magic, "CDF", 3) != 0 ||
        (magic[3] != 1 && magic[3] != 2 && magic[3] != 5)) {
        rc = cdf_bad(r, "not a classic-format signature");
        goto out;
    }
    r->version = magic[3];
    r->nn = r->version == 5 ? 8 : 4;
    offsize = r->version == 1 ? 4 : 8;

    /* numrecs: a count, or all ones for "streaming" (records to the end
     * of the file, which then cannot be short by a whole record) */
    rc = cdf_uint(r, r->nn, &numrecs);
    if (rc != CDF_OK)
        goto out;
    streaming = numrecs == (r->nn == 8 ? UINT64_MAX : (uint64_t)0xFFFFFFFFu);
    if (!streaming && r->nn == 8 && numrecs > (uint64_t)INT64_MAX) {
        rc = cdf_bad(r, "a negative record count");
        goto out;
    }

    rc = cdf_list(r, 0x0A, &ndims);
    for (i = 0; rc == CDF_OK && i < ndims; i++) {
        if (i == cap) {
            uint64_t nc = cap ? 2 * cap : 16;
            uint64_t *nd = nc > SIZE_MAX / sizeof *dims
                               ? NULL
                               : realloc(dims, (size_t)nc * sizeof *dims);
            if (!nd) {
                rc = CDF_NOMEM;
                break;
            }
            dims = nd;
            cap = nc;
        }
        rc = cdf_skip_name(r);
        if (rc == CDF_OK)
            rc = cdf_count(r, &dims[i]); /* 0: the record dimension */
    }
    if (rc == CDF_OK)
        rc = cdf_skip_atts(r); /* global attributes */
    if (rc == CDF_OK)
        rc = cdf_list(r, 0x0B, &nvars);
    for (i = 0; rc == CDF_OK && i < nvars; i++) {
        uint64_t rank, j, id, type, vsize, begin, bytes = 1, stop, padded;
        unsigned sz;
        int is_rec = 0;
        rc = cdf_skip_name(r);
        if (rc == CDF_OK)
            rc = cdf_count(r, &rank);
        for (j = 0; rc == CDF_OK && j < rank; j++) {
            rc = cdf_count(r, &id);
            if (rc != CDF_OK)
                break;
            if (id >= ndims)
                rc = cdf_bad(r, "a variable on an undefined dimension");
            else if (dims[id] == 0 && j > 0)
                rc = cdf_bad(r, "the record dimension not first");
            else if (dims[id] == 0)
                is_rec = 1;
            else if (bytes > UINT64_MAX / dims[id])
                rc = cdf_bad(r, "a variable larger than any file");
            else
                bytes *= dims[id];
        }
        if (rc == CDF_OK)
            rc = cdf_skip_atts(r);
        if (rc == CDF_OK)
            rc = cdf_uint(r, 4, &type);
        if (rc == CDF_OK)
            rc = cdf_count(r, &vsize); /* redundant: recomputed */
        if (rc == CDF_OK)
            rc = cdf_uint(r, offsize, &begin);
        if (rc != CDF_OK)
            break;
        (void)vsize;
        sz = cdf_type_size(r, type);
        if (!sz) {
            rc = cdf_bad(r, "a variable of an unknown type");
            break;
        }
        if (bytes > UINT64_MAX / sz) {
            rc = cdf_bad(r, "a variable larger than any file");
            break;
        }
        bytes *= sz;
        if (begin > (uint64_t)INT64_MAX || begin > UINT64_MAX - bytes ||
            !cdf_pad4(bytes, &padded)) {
            rc = cdf_bad(r, "a variable past any file's end");
            break;
        }
        stop = begin + bytes; /* the last value's end; trailing padding
                               * is not data, so not required */
        if (!is_rec) {
            if (stop > end)
                end = stop;
        } else {
            if (recsize > UINT64_MAX - padded) {
                rc = cdf_bad(r, "records larger than any file");
                break;
            }
            recsize += padded;
            last_rec = bytes;
            nrecvars++;
            if (stop > rec_end)
                rec_end = stop;
        }
    }
    if (rc != CDF_OK)
        goto out;

    if (r->pos > end)
        end = r->pos; /* the header itself */
    if (nrecvars > 0 && numrecs > 0 && !streaming) {
        /* A lone record variable's records are not padded (the format's
         * "note on padding"; NetCDF-C packs them whatever the type). */
        if (nrecvars == 1)
            recsize = last_rec;
        if (recsize > 0 && numrecs - 1 > (UINT64_MAX - rec_end) / recsize) {
            rc = cdf_bad(r, "records past any file's end");
            goto out;
        }
        rec_end += (numrecs - 1) * recsize;
        if (rec_end > end)
            end = rec_end;
    }
    *required = end;
    r->in_header = 0;

    /* Count the rest, up to the required end (see above). */
    {
        unsigned char buf[4096];
        while (r->pos < end) {
            uint64_t left = end - r->pos;
            size_t k = left < sizeof buf ? (size_t)left : sizeof buf;
            size_t got = fread(buf, 1, k, r->f);
            r->pos += got;
            if (got < k) {
                rc = ferror(r->f) ? CDF_IO : CDF_SHORT;
                r->need = end;
                break;
            }
        }
    }
out:
    free(dims);
    *have = r->pos;
    if (rc == CDF_SHORT && *required < r->need)
        *required = r->need;
    return rc;
}

/* The length check of a file NetCDF-C opened (opened = 1: every problem
 * is reported), or failed to open (opened = 0: only a truncation is, so
 * that a header cut short says so; anything else returns WS_OK and the
 * caller reports NetCDF-C's error). */
static ws_status classic_check(const char *path, ws_error *err, int opened)
{
    cdf_reader r;
    uint64_t need, have;
    cdf_rc rc;
    FILE *f = fopen(path, "rb");
    if (!f)
        return opened ? ws__error(err, WS_E_IO, "%s: cannot reopen it to "
                                  "check its length", path)
                      : WS_OK;
    memset(&r, 0, sizeof r);
    r.f = f;
    rc = cdf_check(&r, &need, &have);
    fclose(f);
    if (rc == CDF_SHORT)
        return ws__error(err, WS_E_FORMAT, "%s: truncated: the file has %"
                         PRIu64 " bytes, but its NetCDF classic (CDF-%d) "
                         "header requires %s%" PRIu64, path, have,
                         r.version ? r.version : 1,
                         r.in_header ? "at least " : "", need);
    if (!opened)
        return WS_OK;
    switch (rc) {
    case CDF_OK:
        return WS_OK;
    case CDF_BAD:
        return ws__error(err, WS_E_FORMAT, "%s: inconsistent NetCDF classic "
                         "header (%s, before byte %" PRIu64 ")", path,
                         r.why, have);
    case CDF_NOMEM:
        return ws__error(err, WS_E_NOMEM, "%s: out of memory", path);
    default:
        return ws__error(err, WS_E_IO, "%s: read error after %" PRIu64
                         " bytes", path, have);
    }
}

/* 1 if path opens as a local file that starts with a classic-format
 * signature ("CDF" and 1, 2 or 5); 0 otherwise (NetCDF-4, a URL, ...). */
static int has_classic_signature(const char *path)
{
    unsigned char m[4];
    int yes;
    FILE *f = fopen(path, "rb");
    if (!f)
        return 0;
    yes = fread(m, 1, 4, f) == 4 && memcmp(m, "CDF", 3) == 0 &&
          (m[3] == 1 || m[3] == 2 || m[3] == 5);
    fclose(f);
    return yes;
}

/* 1 if ncid is a classic-format file (CDF-1, CDF-2, CDF-5) read from
 * disk by NetCDF-C's own layer (not a DAP server's answer). */
static int is_classic_file(int ncid)
{
    int fmt = 0, fx = 0, mode = 0;
    if (nc_inq_format(ncid, &fmt) != NC_NOERR ||
        nc_inq_format_extended(ncid, &fx, &mode) != NC_NOERR)
        return 0;
    if (fx != NC_FORMATX_NC3 && fx != NC_FORMATX_PNETCDF)
        return 0;
    return fmt == NC_FORMAT_CLASSIC || fmt == NC_FORMAT_64BIT_OFFSET
#ifdef NC_FORMAT_CDF5
           || fmt == NC_FORMAT_CDF5
#endif
        ;
}

ws_status ws_grid_import_netcdf(const char *path, ws_grid **out,
                                ws_error *err)
{
    nc_source s;
    ws_grid *g = NULL;
    ws_status rc;
    int nc, pre;
    if (!out)
        return ws__error(err, WS_E_NULL, "output pointer is NULL");
    *out = NULL;   /* on every failure (doc/api.md, conventions) */
    if (!path)
        return ws__error(err, WS_E_NULL, "path is NULL");
    /* A classic file's header is checked before NetCDF-C parses it:
     * libnetcdf 4.9 trusts the counts in it, and a dimension count of
     * 0x7f000004 in an otherwise valid file crashed nc_open (found by
     * mutating exported files).  The check reads the header the way the
     * format specification says, bounded by the file's real length. */
    pre = has_classic_signature(path);
    if (pre && (rc = classic_check(path, err, 1)) != WS_OK)
        return rc;
    nc = nc_open(path, NC_NOWRITE, &s.ncid);
    if (nc != NC_NOERR) {
        /* A classic header cut short is "truncated", not "not NetCDF". */
        if (nc < 0 && (rc = classic_check(path, err, 0)) != WS_OK)
            return rc;
        /* Positive codes are the system's errno (missing file,
         * permissions); negative ones mean the bytes are not NetCDF. */
        return nc_status(err, nc, nc > 0 ? WS_E_IO : WS_E_FORMAT,
                         "cannot open as NetCDF", path);
    }
    s.path = path;
    s.err = err;
    /* NetCDF-C reads zeros past the end of a classic file: check the
     * length first (above). */
    rc = !pre && is_classic_file(s.ncid) ? classic_check(path, err, 1)
                                         : WS_OK;
    if (rc == WS_OK)
        rc = import_open(&s, &g);
    nc_close(s.ncid);
    if (rc == WS_OK)
        *out = g;
    return rc;
}

/* ---- export ---------------------------------------------------------------- */

/* Writes go to a temporary file beside path that the writer created
 * itself, exclusively (create_tmp: the first free name of "<path>.tmp",
 * "<path>.1.tmp", ... from ws__tmp_create, made with NC_NOCLOBBER, which
 * is O_EXCL), and are renamed over path only when complete, so a failed
 * export leaves any existing file untouched -- a user's own
 * "<path>.tmp" included: it is skipped, never opened or removed. */

#define NCX(call, what)                                                      \
    do {                                                                     \
        int s_ = (call);                                                     \
        if (s_ != NC_NOERR) {                                                \
            rc = nc_status(err, s_, s_ > 0 ? WS_E_IO : WS_E_FORMAT, (what), \
                           path);                                            \
            goto fail;                                                       \
        }                                                                    \
    } while (0)

static int put_text(int ncid, int varid, const char *name, const char *text)
{
    return nc_put_att_text(ncid, varid, name, strlen(text), text);
}

static int def_coord(int ncid, const char *name, int dimid, const char *axis,
                     const char *std_name, const char *long_name,
                     const char *units, int *varid)
{
    int s = nc_def_var(ncid, name, NC_DOUBLE, 1, &dimid, varid);
    if (s == NC_NOERR) s = put_text(ncid, *varid, "units", units);
    if (s == NC_NOERR && axis) s = put_text(ncid, *varid, "axis", axis);
    if (s == NC_NOERR && std_name)
        s = put_text(ncid, *varid, "standard_name", std_name);
    if (s == NC_NOERR) s = put_text(ncid, *varid, "long_name", long_name);
    return s;
}

static int def_field(int ncid, const char *name, const int dims[4],
                     const char *std_name, const char *long_name,
                     const char *units, int *varid)
{
    int s = nc_def_var(ncid, name, NC_FLOAT, 4, dims, varid);
    if (s == NC_NOERR) s = put_text(ncid, *varid, "units", units);
    if (s == NC_NOERR) s = put_text(ncid, *varid, "standard_name", std_name);
    if (s == NC_NOERR) s = put_text(ncid, *varid, "long_name", long_name);
    return s;
}

typedef struct {
    const char *path;
    int ncid;
} nc_create_ctx;

static int create_nc(const char *name, void *vctx, ws_error *err)
{
    nc_create_ctx *c = vctx;
    int s = nc_create(name, NC_NOCLOBBER | NC_64BIT_OFFSET, &c->ncid);
    if (s == NC_NOERR)
        return WS_OK;
    c->ncid = -1;
    /* NC_NOCLOBBER fails on an existing name (EEXIST, NC_EEXIST):
     * somebody made it since the check, try the next name.  Any other
     * failure came after our exclusive create made the file (a full disk
     * failing its first write) or before it (no permission): remove what
     * is ours and stop, rather than leave a file at each of the names. */
    if (s == NC_EEXIST || s == EEXIST)
        return WS__TMP_TAKEN;
    if (ws__file_exists(name))
        remove(name);
    return nc_status(err, s, s > 0 ? WS_E_IO : WS_E_FORMAT, "create",
                     c->path);
}

/* Create a new temporary NetCDF file for path: WS_OK with *ncid open (in
 * define mode) on the file *tmp, which the caller renames or removes;
 * else *ncid = -1, *tmp = NULL and nothing was created. */
static ws_status create_tmp(const char *path, int *ncid, char **tmp,
                            ws_error *err)
{
    nc_create_ctx c;
    ws_status rc;
    c.path = path;
    c.ncid = -1;
    rc = ws__tmp_create(path, create_nc, &c, tmp, err);
    *ncid = rc == WS_OK ? c.ncid : -1;
    return rc;
}

/* Remove what a failed export made.  nc_close, not nc_abort: nc_abort
 * deletes a file still in its first define mode itself, and a remove()
 * after it could then hit a file someone else has just created under that
 * name.  Closed (header written, possibly incomplete), the file is still
 * ours, so it is removed by name.  ours: tmp exists and was created by
 * this call (create_tmp) and not yet renamed or removed (commit_file). */
static void discard_tmp(int ncid, const char *tmp, int ours, int defined)
{
    /* nc_abort alone releases the handle in every state a failure leaves
     * (nc_close then nc_abort, as before, crashed: after a failed
     * nc_enddef on a large grid, nc_close frees the handle's state and
     * nc_abort used it; nc_close alone leaked the descriptor when it
     * failed on a small one).  Before the first nc_enddef succeeded
     * (defined = 0) nc_abort deletes the new file itself; a remove() after
     * that could hit a file someone else has just made under the name, so
     * it runs then only if the file is still there. */
    if (ncid >= 0)
        (void)nc_abort(ncid);
    if (ours && tmp && (defined || ws__file_exists(tmp)))
        remove(tmp);
}

/* Close the finished temporary file and move it over path: a failed
 * write never leaves a partial file at path.  *ncid is closed either way;
 * *ours becomes 0 once tmp is renamed or removed (ws__file_replace). */
static ws_status commit_file(int *ncid, const char *tmp, const char *path,
                             int *ours, ws_error *err)
{
    int s_ = nc_close(*ncid);
    *ncid = -1;
    if (s_ != NC_NOERR)
        return nc_status(err, s_, WS_E_IO, "close", path);
    *ours = 0;
    return ws__file_replace(tmp, path, 1, err);
}

ws_status ws_grid_export_netcdf(const ws_grid *g, const char *path,
                                ws_error *err)
{
    ws_grid_desc d;
    char *tmp = NULL;
    int ncid = -1, dim[4], vx, vy, vz, vt, vf[4], k, it, nfields, ours = 0,
        defined = 0;
    double *coord = NULL;
    float *vals = NULL;
    size_t npts, nmax, i;
    ws_status rc = WS_OK;
    char source[128];

    if (!g || !path)
        return ws__error(err, WS_E_NULL, "grid or path is NULL");
    ws_grid_desc_init(&d);
    rc = ws_grid_get_desc(g, &d);
    if (rc != WS_OK)
        return ws__error(err, rc, "%s: cannot read the grid description",
                         path);
    nfields = d.has_reflectivity ? 4 : 3;
    npts = (size_t)d.nx * (size_t)d.ny * (size_t)d.nz;
    nmax = (size_t)d.nx;
    if ((size_t)d.ny > nmax) nmax = (size_t)d.ny;
    if ((size_t)d.nz > nmax) nmax = (size_t)d.nz;
    if ((size_t)d.nt > nmax) nmax = (size_t)d.nt;
    coord = malloc(nmax * sizeof *coord);
    vals = malloc(npts * sizeof *vals);
    if (!coord || !vals) {
        rc = ws__error(err, WS_E_NOMEM, "%s: out of memory", path);
        goto fail;
    }

    rc = create_tmp(path, &ncid, &tmp, err);
    if (rc != WS_OK)
        goto fail;
    ours = 1;
    NCX(nc_def_dim(ncid, "time", (size_t)d.nt, &dim[0]), "define time");
    NCX(nc_def_dim(ncid, "z", (size_t)d.nz, &dim[1]), "define z");
    NCX(nc_def_dim(ncid, "y", (size_t)d.ny, &dim[2]), "define y");
    NCX(nc_def_dim(ncid, "x", (size_t)d.nx, &dim[3]), "define x");
    /* CF 4.4: a time coordinate (axis T, standard_name time) needs units
     * "<unit> since <reference time>".  A ws_grid has no reference date,
     * so the snapshot times are written as a plain coordinate in seconds
     * and claim no T axis rather than an invented epoch. */
    NCX(def_coord(ncid, "time", dim[0], NULL, NULL,
                  "snapshot time, s, on the producer's clock (a ws_grid "
                  "carries no reference date)",
                  "s", &vt), "define time variable");
    NCX(def_coord(ncid, "z", dim[1], "Z", "height",
                  "height above the site origin (ground), positive up", "m",
                  &vz), "define z variable");
    NCX(put_text(ncid, vz, "positive", "up"), "z positive");
    NCX(def_coord(ncid, "y", dim[2], "Y", "projection_y_coordinate",
                  "y distance north of the site origin", "m", &vy),
        "define y variable");
    NCX(def_coord(ncid, "x", dim[3], "X", "projection_x_coordinate",
                  "x distance east of the site origin", "m", &vx),
        "define x variable");
    /* the exact spacings (the coordinates give them only to rounding) */
    NCX(nc_put_att_double(ncid, vx, "ws_spacing_m", NC_DOUBLE, 1,
                          &d.spacing_m[0]), "x spacing");
    NCX(nc_put_att_double(ncid, vy, "ws_spacing_m", NC_DOUBLE, 1,
                          &d.spacing_m[1]), "y spacing");
    NCX(nc_put_att_double(ncid, vz, "ws_spacing_m", NC_DOUBLE, 1,
                          &d.spacing_m[2]), "z spacing");
    NCX(def_field(ncid, "u", dim, "eastward_wind",
                  "eastward (x) component of wind velocity", "m/s", &vf[0]),
        "define u");
    NCX(def_field(ncid, "v", dim, "northward_wind",
                  "northward (y) component of wind velocity", "m/s", &vf[1]),
        "define v");
    NCX(def_field(ncid, "w", dim, "upward_air_velocity",
                  "vertical component of wind velocity, positive up", "m/s",
                  &vf[2]), "define w");
    if (nfields == 4)
        NCX(def_field(ncid, "reflectivity", dim,
                      "equivalent_reflectivity_factor",
                      "equivalent reflectivity factor", "dBZ", &vf[3]),
            "define reflectivity");
    snprintf(source, sizeof source,
             "libwindshear %s ws_grid_export_netcdf", ws_version_string());
    NCX(put_text(ncid, NC_GLOBAL, "Conventions", "CF-1.8"), "Conventions");
    NCX(put_text(ncid, NC_GLOBAL, "title", d.name), "title");
    NCX(put_text(ncid, NC_GLOBAL, "source", source), "source");
    NCX(put_text(ncid, NC_GLOBAL, "ws_storage",
                 d.storage == WS_STORE_Q16 ? "q16" : "f32"), "ws_storage");
    NCX(put_text(ncid, NC_GLOBAL, "comment",
                 "Site frame east-north-up: x east, y north, z height above "
                 "ground, w positive up (libwindshear doc/netcdf.md)."),
        "comment");
    NCX(nc_enddef(ncid), "end definitions");
    defined = 1;

    for (it = 0; it < d.nt; it++) {
        rc = ws_grid_get_time(g, it, &coord[it]);
        if (rc != WS_OK) {
            ws__error(err, rc, "%s: reading time %d of the grid", path, it);
            goto fail;
        }
    }
    NCX(nc_put_var_double(ncid, vt, coord), "write time");
    for (k = 0; k < 3; k++) {
        int32_t n = k == 0 ? d.nx : k == 1 ? d.ny : d.nz;
        for (i = 0; i < (size_t)n; i++)
            coord[i] = d.origin_m[k] + (double)i * d.spacing_m[k];
        NCX(nc_put_var_double(ncid, k == 0 ? vx : k == 1 ? vy : vz, coord),
            "write coordinates");
    }
    for (it = 0; it < d.nt; it++)
        for (k = 0; k < nfields; k++) {
            size_t start[4] = {0, 0, 0, 0}, count[4];
            start[0] = (size_t)it;
            count[0] = 1;
            count[1] = (size_t)d.nz;
            count[2] = (size_t)d.ny;
            count[3] = (size_t)d.nx;
            rc = ws_grid_get_var(g, k, it, vals);
            if (rc != WS_OK) {
                ws__error(err, rc, "%s: reading variable %d of snapshot %d",
                          path, k, it);
                goto fail;
            }
            NCX(nc_put_vara_float(ncid, vf[k], start, count, vals),
                "write data");
        }
    rc = commit_file(&ncid, tmp, path, &ours, err);
fail:
    if (rc != WS_OK)   /* nothing left behind: no temporary, path as it was */
        discard_tmp(ncid, tmp, ours, defined);
    free(tmp);
    free(coord);
    free(vals);
    return rc;
}

/* ---- tables (trajectory output, for scenarios) ---------------------------- */

ws_status ws__netcdf_write_table(const char *path, int32_t ncols,
                                 const char *const *names,
                                 const char *const *units,
                                 const double *data, int32_t nrows,
                                 const char *title, ws_error *err)
{
    char *tmp = NULL, source[128];
    int ncid = -1, dim, *varids = NULL, ours = 0, defined = 0;
    double *col = NULL;
    int32_t c, r;
    ws_status rc = WS_OK;

    if (!path || !names || (nrows > 0 && !data))
        return ws__error(err, WS_E_NULL, "table path, names or data is NULL");
    if (ncols < 1 || nrows < 0)
        return ws__error(err, WS_E_INVALID,
                         "table needs ncols >= 1 and nrows >= 0 (got %d, %d)",
                         (int)ncols, (int)nrows);
    for (c = 0; c < ncols; c++)
        if (!names[c] || !names[c][0])
            return ws__error(err, WS_E_NULL, "table column %d has no name",
                             (int)c);
    varids = malloc((size_t)ncols * sizeof *varids);
    col = malloc(((size_t)nrows + 1) * sizeof *col);
    if (!varids || !col) {
        rc = ws__error(err, WS_E_NOMEM, "%s: out of memory", path);
        goto fail;
    }
    rc = create_tmp(path, &ncid, &tmp, err);
    if (rc != WS_OK)
        goto fail;
    ours = 1;
    /* Unlimited: a table of zero rows is valid, and tools can append. */
    NCX(nc_def_dim(ncid, "row", NC_UNLIMITED, &dim), "define row");
    for (c = 0; c < ncols; c++) {
        int st = nc_def_var(ncid, names[c], NC_DOUBLE, 1, &dim, &varids[c]);
        if (st == NC_ENAMEINUSE || st == NC_EBADNAME) {
            rc = ws__error(err, WS_E_INVALID,
                           "%s: column name '%s': %s", path, names[c],
                           nc_strerror(st));
            goto fail;
        }
        NCX(st, "define column");
        if (units && units[c])
            NCX(put_text(ncid, varids[c], "units", units[c]), "units");
    }
    snprintf(source, sizeof source, "libwindshear %s", ws_version_string());
    NCX(put_text(ncid, NC_GLOBAL, "Conventions", "CF-1.8"), "Conventions");
    if (title)
        NCX(put_text(ncid, NC_GLOBAL, "title", title), "title");
    NCX(put_text(ncid, NC_GLOBAL, "source", source), "source");
    NCX(nc_enddef(ncid), "end definitions");
    defined = 1;
    for (c = 0; c < ncols && nrows > 0; c++) {
        size_t start = 0, count = (size_t)nrows;
        for (r = 0; r < nrows; r++)
            col[r] = data[(size_t)r * (size_t)ncols + (size_t)c];
        NCX(nc_put_vara_double(ncid, varids[c], &start, &count, col),
            "write column");
    }
    rc = commit_file(&ncid, tmp, path, &ours, err);
fail:
    if (rc != WS_OK)   /* nothing left behind: no temporary, path as it was */
        discard_tmp(ncid, tmp, ours, defined);
    free(tmp);
    free(varids);
    free(col);
    return rc;
}
