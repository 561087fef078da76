/*
 * ws_aircraft_file.c -- the plain-text aircraft file (doc/aircraft-format.md):
 * `key = value unit  # comment`, one key per line, every key required
 * exactly once, every dimensional value with its unit (converted to SI
 * with ws_to_si).  The parser is strict: the first defect ends the parse
 * with a status code and a message naming the line.  It is
 * locale-independent and allocates nothing (ws_aircraft_load reads the
 * file into one buffer).
 */
#include "ws_internal.h"

#include <ctype.h>
#include <locale.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define LINE_MAX_ 1024          /* longest accepted line, bytes */
#define FILE_MAX_ (1L << 20)    /* longest accepted file, bytes */

/* What a key's value is. */
enum val_kind { K_FORMAT, K_NAME, K_NUMBER, K_ENGINE, K_AXES };
/* Unit classes of numeric keys. */
enum unit_class {
    U_NONE,       /* dimensionless, no unit allowed */
    U_MASS, U_INERTIA, U_AREA, U_LENGTH, U_ANGLE, U_FORCE, U_TIME,
    U_PER_ANGLE,  /* derivative per radian: /rad or /deg */
    U_PER_ANGLE2  /* per radian squared: /rad^2 or /deg^2 */
};
/* Extra range rule checked with the line number. */
enum range_rule { R_ANY, R_POS, R_NONNEG };

typedef struct key_def {
    const char *key;
    int kind;
    int unit;
    int range;
    size_t offset;  /* of the double (K_NUMBER) in ws_aircraft */
} key_def;

#define AC_(f) offsetof(ws_aircraft, f)
#define AE_(f) (offsetof(ws_aircraft, aero) + offsetof(ws_aero_coeffs, f))

static const key_def KEYS[] = {
    {"format", K_FORMAT, U_NONE, R_ANY, 0},
    {"name", K_NAME, U_NONE, R_ANY, 0},
    {"mass", K_NUMBER, U_MASS, R_POS, AC_(mass_kg)},
    {"Ixx", K_NUMBER, U_INERTIA, R_POS, AC_(Ixx_kgm2)},
    {"Iyy", K_NUMBER, U_INERTIA, R_POS, AC_(Iyy_kgm2)},
    {"Izz", K_NUMBER, U_INERTIA, R_POS, AC_(Izz_kgm2)},
    {"Izx", K_NUMBER, U_INERTIA, R_ANY, AC_(Izx_kgm2)},
    {"wing_area", K_NUMBER, U_AREA, R_POS, AC_(wing_area_m2)},
    {"span", K_NUMBER, U_LENGTH, R_POS, AC_(span_m)},
    {"chord", K_NUMBER, U_LENGTH, R_POS, AC_(chord_m)},
    {"thrust_z", K_NUMBER, U_LENGTH, R_ANY, AC_(thrust_z_m)},
    {"thrust_incidence", K_NUMBER, U_ANGLE, R_ANY, AC_(thrust_incidence_rad)},
    {"thrust_min", K_NUMBER, U_FORCE, R_NONNEG, AC_(thrust_min_N)},
    {"thrust_max", K_NUMBER, U_FORCE, R_NONNEG, AC_(thrust_max_N)},
    {"engine_tau", K_NUMBER, U_TIME, R_POS, AC_(engine_tau_s)},
    {"engine_mode", K_ENGINE, U_NONE, R_ANY, 0},
    {"CL0", K_NUMBER, U_NONE, R_ANY, AE_(CL0)},
    {"CLa", K_NUMBER, U_PER_ANGLE, R_ANY, AE_(CLa)},
    {"CLa2", K_NUMBER, U_PER_ANGLE2, R_ANY, AE_(CLa2)},
    {"alpha_star", K_NUMBER, U_ANGLE, R_ANY, AE_(alpha_star_rad)},
    {"CLadot", K_NUMBER, U_PER_ANGLE, R_ANY, AE_(CLadot)},
    {"CLq", K_NUMBER, U_PER_ANGLE, R_ANY, AE_(CLq)},
    {"CLde", K_NUMBER, U_PER_ANGLE, R_ANY, AE_(CLde)},
    {"CLit", K_NUMBER, U_PER_ANGLE, R_ANY, AE_(CLit)},
    {"CD0", K_NUMBER, U_NONE, R_ANY, AE_(CD0)},
    {"CDa", K_NUMBER, U_PER_ANGLE, R_ANY, AE_(CDa)},
    {"CDa2", K_NUMBER, U_PER_ANGLE2, R_ANY, AE_(CDa2)},
    {"CDde", K_NUMBER, U_PER_ANGLE, R_ANY, AE_(CDde)},
    {"CYb", K_NUMBER, U_PER_ANGLE, R_ANY, AE_(CYb)},
    {"CYp", K_NUMBER, U_PER_ANGLE, R_ANY, AE_(CYp)},
    {"CYr", K_NUMBER, U_PER_ANGLE, R_ANY, AE_(CYr)},
    {"CYbdot", K_NUMBER, U_PER_ANGLE, R_ANY, AE_(CYbdot)},
    {"CYda", K_NUMBER, U_PER_ANGLE, R_ANY, AE_(CYda)},
    {"CYdr", K_NUMBER, U_PER_ANGLE, R_ANY, AE_(CYdr)},
    {"Clb", K_NUMBER, U_PER_ANGLE, R_ANY, AE_(Clb)},
    {"Clp", K_NUMBER, U_PER_ANGLE, R_ANY, AE_(Clp)},
    {"Clr", K_NUMBER, U_PER_ANGLE, R_ANY, AE_(Clr)},
    {"Clbdot", K_NUMBER, U_PER_ANGLE, R_ANY, AE_(Clbdot)},
    {"Clda", K_NUMBER, U_PER_ANGLE, R_ANY, AE_(Clda)},
    {"Cldr", K_NUMBER, U_PER_ANGLE, R_ANY, AE_(Cldr)},
    {"Cm0", K_NUMBER, U_NONE, R_ANY, AE_(Cm0)},
    {"Cma", K_NUMBER, U_PER_ANGLE, R_ANY, AE_(Cma)},
    {"Cmadot", K_NUMBER, U_PER_ANGLE, R_ANY, AE_(Cmadot)},
    {"Cmq", K_NUMBER, U_PER_ANGLE, R_ANY, AE_(Cmq)},
    {"Cmde", K_NUMBER, U_PER_ANGLE, R_ANY, AE_(Cmde)},
    {"Cmit", K_NUMBER, U_PER_ANGLE, R_ANY, AE_(Cmit)},
    {"Cnb", K_NUMBER, U_PER_ANGLE, R_ANY, AE_(Cnb)},
    {"Cnp", K_NUMBER, U_PER_ANGLE, R_ANY, AE_(Cnp)},
    {"Cnr", K_NUMBER, U_PER_ANGLE, R_ANY, AE_(Cnr)},
    {"Cnbdot", K_NUMBER, U_PER_ANGLE, R_ANY, AE_(Cnbdot)},
    {"Cnda", K_NUMBER, U_PER_ANGLE, R_ANY, AE_(Cnda)},
    {"Cndr", K_NUMBER, U_PER_ANGLE, R_ANY, AE_(Cndr)},
    {"moment_axes", K_AXES, U_NONE, R_ANY, 0},
};
#define NKEYS_ (sizeof KEYS / sizeof KEYS[0])

#undef AC_
#undef AE_

/* One accepted unit spelling: its class and its SI factor source. */
typedef struct unit_def {
    const char *text;
    int cls;
    int ws_unit;   /* enum ws_unit, or 0 for an SI unit (factor 1) */
    int inverse;   /* 1: per-unit (divide by the factor), 2: per-unit^2 */
} unit_def;

static const unit_def UNITS[] = {
    {"kg", U_MASS, 0, 0},
    {"lb", U_MASS, WS_UNIT_LB, 0},
    {"slug", U_MASS, WS_UNIT_SLUG, 0},
    {"kg m^2", U_INERTIA, 0, 0},
    {"slug ft^2", U_INERTIA, WS_UNIT_SLUG_FT2, 0},
    {"m^2", U_AREA, 0, 0},
    {"ft^2", U_AREA, WS_UNIT_FT2, 0},
    {"m", U_LENGTH, 0, 0},
    {"ft", U_LENGTH, WS_UNIT_FT, 0},
    {"rad", U_ANGLE, 0, 0},
    {"deg", U_ANGLE, WS_UNIT_DEG, 0},
    {"N", U_FORCE, 0, 0},
    {"lbf", U_FORCE, WS_UNIT_LBF, 0},
    {"s", U_TIME, 0, 0},
    {"/rad", U_PER_ANGLE, 0, 1},
    {"/deg", U_PER_ANGLE, WS_UNIT_DEG, 1},
    {"/rad^2", U_PER_ANGLE2, 0, 2},
    {"/deg^2", U_PER_ANGLE2, WS_UNIT_DEG, 2},
};
#define NUNITS_ (sizeof UNITS / sizeof UNITS[0])

static const char *class_units(int cls)
{
    switch (cls) {
    case U_NONE: return "no unit";
    case U_MASS: return "kg, lb or slug";
    case U_INERTIA: return "'kg m^2' or 'slug ft^2'";
    case U_AREA: return "m^2 or ft^2";
    case U_LENGTH: return "m or ft";
    case U_ANGLE: return "rad or deg";
    case U_FORCE: return "N or lbf";
    case U_TIME: return "s";
    case U_PER_ANGLE: return "/rad or /deg";
    default: return "/rad^2 or /deg^2";
    }
}

typedef struct parser {
    const char *origin;        /* "path" or "<text>" for messages */
    ws_aircraft ac;            /* filled here, copied out on success */
    long seen_line[NKEYS_];    /* 0: not yet; else the defining line */
    long line;                 /* current line number (1-based) */
    int have_format;
    ws_error *err;
} parser;

static ws_status fail(parser *p, ws_status code, const char *fmt, ...)
    WS_PRINTF(3, 4);

/* "origin:line: message" */
static ws_status fail(parser *p, ws_status code, const char *fmt, ...)
{
    char msg[WS_ERRMSG_CAP];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    return ws__error(p->err, code, "%s:%ld: %s", p->origin, p->line, msg);
}

static int is_blank(char c) { return c == ' ' || c == '\t'; }

/* Trim [*b, *e) of blanks. */
static void trim(const char **b, const char **e)
{
    while (*b < *e && is_blank(**b))
        (*b)++;
    while (*e > *b && is_blank((*e)[-1]))
        (*e)--;
}

static int span_eq(const char *b, const char *e, const char *s)
{
    size_t n = strlen(s);
    return (size_t)(e - b) == n && memcmp(b, s, n) == 0;
}

static int span_ieq(const char *b, const char *e, const char *s)
{
    size_t i, n = strlen(s);
    if ((size_t)(e - b) != n)
        return 0;
    for (i = 0; i < n; i++)
        if (tolower((unsigned char)b[i]) != tolower((unsigned char)s[i]))
            return 0;
    return 1;
}

/* Accepts [+-]digits[.digits][(e|E)[+-]digits] (or .digits): the C-locale
 * decimal syntax, without hex, inf or nan.  Returns the end of the number
 * or NULL. */
static const char *scan_number(const char *b, const char *e)
{
    const char *s = b;
    int digits = 0;
    if (s < e && (*s == '+' || *s == '-'))
        s++;
    while (s < e && isdigit((unsigned char)*s)) {
        s++;
        digits++;
    }
    if (s < e && *s == '.') {
        s++;
        while (s < e && isdigit((unsigned char)*s)) {
            s++;
            digits++;
        }
    }
    if (!digits)
        return NULL;
    if (s < e && (*s == 'e' || *s == 'E')) {
        const char *x = s + 1;
        int ed = 0;
        if (x < e && (*x == '+' || *x == '-'))
            x++;
        while (x < e && isdigit((unsigned char)*x)) {
            x++;
            ed++;
        }
        if (!ed)
            return NULL;
        s = x;
    }
    return s;
}

/* strtod on a validated token, independent of LC_NUMERIC: if the host's
 * locale uses another decimal point, '.' is replaced by it (the approach
 * of Lua's l_str2d).  Never calls setlocale. */
static double to_double(const char *b, const char *e)
{
    char buf[LINE_MAX_ + 1];   /* a number may fill a whole line */
    char *end;
    size_t n = (size_t)(e - b);
    double v;
    if (n >= sizeof buf)
        return NAN;
    memcpy(buf, b, n);
    buf[n] = '\0';
    v = strtod(buf, &end);
    if (*end != '\0') {
        const char *dp = localeconv()->decimal_point;
        char *dot = strchr(buf, '.');
        if (dot && dp && dp[0] && !dp[1]) {
            *dot = dp[0];
            v = strtod(buf, &end);
        }
        if (*end != '\0')
            return NAN;
    }
    return v;
}

static ws_status parse_number(parser *p, const key_def *k, const char *b,
                              const char *e)
{
    const char *ne = scan_number(b, e), *ub, *ue;
    char unit[32];
    size_t i, n = 0;
    double v, si;
    const unit_def *u = NULL;

    if (!ne) {
        /* Distinguish "inf"/"nan" (non-finite) from other garbage. */
        const char *t = b, *te = b;
        if (t < e && (*t == '+' || *t == '-'))
            t++;
        te = t;
        while (te < e && isalpha((unsigned char)*te))
            te++;
        if (span_ieq(t, te, "inf") || span_ieq(t, te, "infinity")
            || span_ieq(t, te, "nan"))
            return fail(p, WS_E_NONFINITE, "value of '%s' is not finite",
                        k->key);
        return fail(p, WS_E_FORMAT, "value of '%s' is not a number", k->key);
    }
    if (ne < e && !is_blank(*ne))
        return fail(p, WS_E_FORMAT, "value of '%s': a blank must separate "
                    "the number from its unit", k->key);
    v = to_double(b, ne);
    if (!isfinite(v))
        return fail(p, WS_E_NONFINITE, "value of '%s' is not finite "
                    "(overflow)", k->key);

    /* The unit: the rest, blanks collapsed to single spaces. */
    ub = ne;
    ue = e;
    trim(&ub, &ue);
    for (; ub < ue; ub++) {
        if (is_blank(*ub) && (n == 0 || unit[n - 1] == ' '))
            continue;
        if (n + 1 >= sizeof unit)
            return fail(p, WS_E_FORMAT, "unit of '%s' is too long", k->key);
        unit[n++] = is_blank(*ub) ? ' ' : *ub;
    }
    unit[n] = '\0';

    if (n == 0) {
        if (k->unit != U_NONE)
            return fail(p, WS_E_FORMAT, "'%s' needs a unit (%s)", k->key,
                        class_units(k->unit));
        si = v;
    } else {
        for (i = 0; i < NUNITS_; i++)
            if (strcmp(UNITS[i].text, unit) == 0) {
                u = &UNITS[i];
                break;
            }
        if (!u || u->cls != k->unit)
            return fail(p, WS_E_FORMAT, "bad unit '%s' for '%s' (expected %s)",
                        unit, k->key, class_units(k->unit));
        if (u->ws_unit == 0)
            si = v;
        else if (u->inverse == 0)
            si = ws_to_si(v, u->ws_unit);
        else {
            double f = ws_to_si(1.0, u->ws_unit);
            si = u->inverse == 1 ? v / f : v / (f * f);
        }
        if (!isfinite(si))
            return fail(p, WS_E_NONFINITE, "value of '%s' is not finite in "
                        "SI units", k->key);
    }
    if (k->range == R_POS && !(si > 0.0))
        return fail(p, WS_E_RANGE, "'%s' must be > 0", k->key);
    if (k->range == R_NONNEG && !(si >= 0.0))
        return fail(p, WS_E_RANGE, "'%s' must be >= 0", k->key);
    memcpy((char *)&p->ac + k->offset, &si, sizeof si);
    return WS_OK;
}

static ws_status parse_value(parser *p, const key_def *k, const char *b,
                             const char *e)
{
    size_t i;
    switch (k->kind) {
    case K_FORMAT: {
        /* "ws-aircraft <version>" */
        const char *v = b;
        if ((size_t)(e - b) < 12 || memcmp(b, "ws-aircraft", 11) != 0
            || !is_blank(b[11]))
            return fail(p, WS_E_FORMAT, "format must be 'ws-aircraft 1'");
        v = b + 11;
        while (v < e && is_blank(*v))
            v++;
        if (!span_eq(v, e, "1"))
            return fail(p, WS_E_VERSION, "unsupported aircraft file version "
                        "'%.*s' (this library reads 1)", (int)(e - v), v);
        p->have_format = 1;
        return WS_OK;
    }
    case K_NAME:
        if ((size_t)(e - b) >= sizeof p->ac.name)
            return fail(p, WS_E_FORMAT, "name longer than %u characters",
                        (unsigned)(sizeof p->ac.name - 1));
        for (i = 0; i < (size_t)(e - b); i++)
            if (!isprint((unsigned char)b[i]))
                return fail(p, WS_E_FORMAT, "name has a non-printable "
                            "character");
        memset(p->ac.name, 0, sizeof p->ac.name);
        memcpy(p->ac.name, b, (size_t)(e - b));
        return WS_OK;
    case K_ENGINE:
        if (span_eq(b, e, "rate"))
            p->ac.engine_mode = WS_ENGINE_RATE;
        else if (span_eq(b, e, "level"))
            p->ac.engine_mode = WS_ENGINE_LEVEL;
        else
            return fail(p, WS_E_OPTION, "engine_mode '%.*s' unknown (rate "
                        "or level)", (int)(e - b), b);
        return WS_OK;
    case K_AXES:
        if (span_eq(b, e, "stability"))
            p->ac.aero.moment_axes = WS_AXES_STABILITY;
        else if (span_eq(b, e, "body"))
            p->ac.aero.moment_axes = WS_AXES_BODY;
        else
            return fail(p, WS_E_OPTION, "moment_axes '%.*s' unknown "
                        "(stability or body)", (int)(e - b), b);
        return WS_OK;
    default:
        return parse_number(p, k, b, e);
    }
}

static ws_status parse_line(parser *p, const char *b, size_t len)
{
    const char *e = b + len, *eq, *kb, *ke, *vb, *ve, *c;
    size_t i;

    if (len > 0 && e[-1] == '\n')
        e--;
    if (e > b && e[-1] == '\r')
        e--;
    if ((size_t)(e - b) > LINE_MAX_)
        return fail(p, WS_E_FORMAT, "line longer than %d bytes", LINE_MAX_);
    for (c = b; c < e; c++)
        if ((unsigned char)*c < 0x20 && *c != '\t')
            return fail(p, WS_E_FORMAT, "control character 0x%02x",
                        (unsigned)(unsigned char)*c);
    /* comment */
    c = memchr(b, '#', (size_t)(e - b));
    if (c)
        e = c;
    trim(&b, &e);
    if (b == e)
        return WS_OK;
    eq = memchr(b, '=', (size_t)(e - b));
    if (!eq)
        return fail(p, WS_E_FORMAT, "expected 'key = value'");
    kb = b;
    ke = eq;
    vb = eq + 1;
    ve = e;
    trim(&kb, &ke);
    trim(&vb, &ve);
    if (kb == ke)
        return fail(p, WS_E_FORMAT, "missing key before '='");
    for (i = 0; i < NKEYS_; i++)
        if (span_eq(kb, ke, KEYS[i].key))
            break;
    if (i == NKEYS_)
        return fail(p, WS_E_FORMAT, "unknown key '%.*s'", (int)(ke - kb), kb);
    if (p->seen_line[i])
        return fail(p, WS_E_FORMAT, "duplicate key '%s' (first on line %ld)",
                    KEYS[i].key, p->seen_line[i]);
    if (KEYS[i].kind != K_FORMAT && !p->have_format)
        return fail(p, WS_E_FORMAT, "the first key must be 'format = "
                    "ws-aircraft 1'");
    if (vb == ve)
        return fail(p, WS_E_FORMAT, "missing value for '%s'", KEYS[i].key);
    p->seen_line[i] = p->line;
    return parse_value(p, &KEYS[i], vb, ve);
}

ws_status ws__aircraft_parse_iter(ws__line_fn next, void *ctx,
                                  const char *origin, ws_aircraft *out,
                                  ws_error *err)
{
    parser p;
    const char *line;
    size_t len, i;
    ws_status rc;
    ws_error cerr;

    memset(&p, 0, sizeof p);
    p.origin = origin ? origin : "<text>";
    p.err = err;
    while (next(ctx, &line, &len)) {
        p.line++;
        rc = parse_line(&p, line, len);
        if (rc != WS_OK)
            return rc;
    }
    for (i = 0; i < NKEYS_; i++)
        if (!p.seen_line[i])
            return fail(&p, WS_E_FORMAT, "missing key '%s' (end of file; "
                        "every key is required)", KEYS[i].key);
    rc = ws_aircraft_check(&p.ac, &cerr);
    if (rc != WS_OK)
        return ws__error(err, rc, "%s: %s", p.origin, cerr.message);
    *out = p.ac;
    return WS_OK;
}

/* Line iterator over a memory buffer. */
typedef struct text_iter {
    const char *s, *end;
} text_iter;

static int text_next(void *ctx, const char **line, size_t *len)
{
    text_iter *t = ctx;
    const char *nl;
    if (t->s >= t->end)
        return 0;
    nl = memchr(t->s, '\n', (size_t)(t->end - t->s));
    *line = t->s;
    *len = nl ? (size_t)(nl - t->s) + 1 : (size_t)(t->end - t->s);
    t->s += *len;
    return 1;
}

static ws_status parse_text(const char *text, size_t len, const char *origin,
                            ws_aircraft *out, ws_error *err)
{
    text_iter it;
    if (memchr(text, '\0', len))
        return ws__error(err, WS_E_FORMAT, "%s: NUL byte in aircraft text",
                         origin);
    it.s = text;
    it.end = text + len;
    return ws__aircraft_parse_iter(text_next, &it, origin, out, err);
}

ws_status ws_aircraft_parse(const char *text, size_t len, ws_aircraft *out,
                            ws_error *err)
{
    if (!text || !out)
        return ws__error(err, WS_E_NULL, "ws_aircraft_parse: NULL %s",
                         text ? "out" : "text");
    return parse_text(text, len, "<text>", out, err);
}

ws_status ws_aircraft_load(const char *path, ws_aircraft *out, ws_error *err)
{
    FILE *f;
    unsigned char *buf;
    size_t got;
    ws_status rc;

    if (!path || !out)
        return ws__error(err, WS_E_NULL, "ws_aircraft_load: NULL %s",
                         path ? "out" : "path");
    f = fopen(path, "rb");
    if (!f)
        return ws__error(err, WS_E_IO, "%s: cannot open", path);
    /* to the end of the stream, no ftell (pipes work); a directory reads
     * as an error on Linux */
    rc = ws__read_stream(f, NULL, 0, (size_t)FILE_MAX_, 4096, &buf, &got);
    fclose(f);
    if (rc == WS_E_RANGE)
        return ws__error(err, WS_E_FORMAT, "%s: more than %ld bytes is too "
                         "large for an aircraft file", path, FILE_MAX_);
    if (rc == WS_E_NOMEM)
        return ws__error(err, rc, "%s: out of memory", path);
    if (rc != WS_OK)
        return ws__error(err, rc, "%s: read error (a directory?)", path);
    rc = parse_text((const char *)buf, got, path, out, err);
    free(buf);
    return rc;
}

/* ---- writer ------------------------------------------------------------ */
/* The SI spelling of each unit class: a written file converts with factor
 * 1 on reading, so every double comes back bit for bit (%.17g, with '.'
 * whatever the host's locale: ws__fmt_double). */
static const char *si_unit(int cls)
{
    switch (cls) {
    case U_MASS: return " kg";
    case U_INERTIA: return " kg m^2";
    case U_AREA: return " m^2";
    case U_LENGTH: return " m";
    case U_ANGLE: return " rad";
    case U_FORCE: return " N";
    case U_TIME: return " s";
    case U_PER_ANGLE: return " /rad";
    case U_PER_ANGLE2: return " /rad^2";
    default: return "";
    }
}

/* Longest text: 55 lines of at most 20 (key) + 3 + 24 (number) + 7 (unit)
 * + 1, plus the header comment: 4 KiB is ample, and checked. */
#define WRITE_MAX_ 4096

static ws_status format_text(const ws_aircraft *ac, char *out, size_t *len,
                             ws_error *err)
{
    size_t n = 0, k, nl = strlen(ac->name);
    ws_status rc = ws_aircraft_check(ac, err);
    if (rc != WS_OK)
        return rc;
    for (k = 0; k < nl; k++)
        if (!isprint((unsigned char)ac->name[k]))
            return ws__error(err, WS_E_FORMAT, "aircraft name has a "
                             "non-printable character");
    /* the reader trims blanks around a value and ends it at '#' */
    if (nl == 0 || ac->name[0] == ' ' || ac->name[nl - 1] == ' '
        || strchr(ac->name, '#'))
        return ws__error(err, WS_E_FORMAT, "aircraft name '%s' cannot be "
                         "written: empty, '#' or blanks at an end", ac->name);
#define PUT_(...) do { \
        int m_ = snprintf(out + n, WRITE_MAX_ - n, __VA_ARGS__); \
        if (m_ < 0 || (size_t)m_ >= WRITE_MAX_ - n) \
            return ws__error(err, WS_E_RANGE, "aircraft text too long"); \
        n += (size_t)m_; } while (0)
    PUT_("# libwindshear %s aircraft file (doc/aircraft-format.md), written "
         "by\n# ws_aircraft_format: SI units, 17 significant digits.\n",
         WS_VERSION_STRING);
    for (k = 0; k < NKEYS_; k++) {
        const key_def *d = &KEYS[k];
        char num[40];
        switch (d->kind) {
        case K_FORMAT: PUT_("format = ws-aircraft 1\n"); break;
        case K_NAME: PUT_("name = %s\n", ac->name); break;
        case K_ENGINE:
            PUT_("engine_mode = %s\n",
                 ac->engine_mode == WS_ENGINE_LEVEL ? "level" : "rate");
            break;
        case K_AXES:
            PUT_("moment_axes = %s\n", ac->aero.moment_axes == WS_AXES_BODY
                                           ? "body" : "stability");
            break;
        default: {
            double v;
            memcpy(&v, (const char *)ac + d->offset, sizeof v);
            if (ws__fmt_double(num, sizeof num, 17, v) < 0)
                return ws__error(err, WS_E_RANGE, "%s: number too long",
                                 d->key);
            PUT_("%s = %s%s\n", d->key, num, si_unit(d->unit));
        }
        }
    }
#undef PUT_
    *len = n;
    return WS_OK;
}

ws_status ws_aircraft_format(const ws_aircraft *ac, char *buf, size_t cap,
                             size_t *len_out, ws_error *err)
{
    char text[WRITE_MAX_];
    size_t n = 0;
    ws_status rc;
    if (!ac || !len_out)
        return ws__error(err, WS_E_NULL, "ws_aircraft_format: NULL %s",
                         ac ? "len_out" : "aircraft");
    if ((rc = format_text(ac, text, &n, err)) != WS_OK)
        return rc;
    *len_out = n;
    if (!buf)
        return WS_OK;                     /* a size query */
    if (cap <= n)
        return ws__error(err, WS_E_RANGE, "buffer of %lu bytes too small "
                         "for the %lu bytes and NUL", (unsigned long)cap,
                         (unsigned long)n);
    memcpy(buf, text, n + 1);
    return WS_OK;
}

ws_status ws_aircraft_save(const ws_aircraft *ac, const char *path,
                           ws_error *err)
{
    char text[WRITE_MAX_];
    size_t n = 0;
    ws_status rc;
    if (!ac || !path)
        return ws__error(err, WS_E_NULL, "ws_aircraft_save: NULL %s",
                         ac ? "path" : "aircraft");
    if ((rc = format_text(ac, text, &n, err)) != WS_OK)
        return rc;
    return ws__file_write(path, text, n, err);
}
