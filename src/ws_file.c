/*
 * ws_file.c -- how the library writes files.  Every writer (grid files,
 * NetCDF exports, trajectory CSV and NetCDF) writes to "<path>.tmp" and
 * moves it over path only when every byte is written and the file closed
 * cleanly, so a failed write (disk full, file-size limit, a crash) never
 * leaves a truncated file at path and never destroys the file that was
 * there.  rename() within one directory is atomic on POSIX systems.
 */
#include "ws_internal.h"

#include <locale.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

char *ws__tmp_path(const char *path)
{
    size_t n = strlen(path);
    char *t = malloc(n + 5);
    if (t) {
        memcpy(t, path, n);
        memcpy(t + n, ".tmp", 5);
    }
    return t;
}

ws_status ws__file_replace(const char *tmp, const char *path, int write_ok,
                           ws_error *err)
{
    if (!write_ok) {
        remove(tmp);
        return ws__error(err, WS_E_IO, "error writing '%s'", path);
    }
    if (rename(tmp, path) != 0) {
        remove(tmp);
        return ws__error(err, WS_E_IO, "cannot replace '%s'", path);
    }
    return WS_OK;
}

ws_status ws__file_write(const char *path, const void *buf, size_t size,
                         ws_error *err)
{
    char *tmp = ws__tmp_path(path);
    FILE *f = tmp ? fopen(tmp, "wb") : NULL;
    ws_status rc;
    int bad;
    if (!f) {
        rc = tmp ? ws__error(err, WS_E_IO, "cannot open '%s' for writing",
                             path)
                 : ws__error(err, WS_E_NOMEM, "out of memory");
        free(tmp);
        return rc;
    }
    bad = fwrite(buf, 1, size, f) != size;
    bad |= fclose(f) != 0;
    rc = ws__file_replace(tmp, path, !bad, err);
    free(tmp);
    return rc;
}

int ws__fmt_double(char *buf, size_t cap, int digits, double v)
{
    const char *dp = localeconv()->decimal_point;
    int len = snprintf(buf, cap, "%.*g", digits, v);
    if (len < 0 || (size_t)len >= cap)
        return -1;
    if (dp && dp[0] && strcmp(dp, ".") != 0) {
        char *at = strstr(buf, dp);
        if (at) {
            size_t dl = strlen(dp);
            *at = '.';
            memmove(at + 1, at + dl, strlen(at + dl) + 1);
            len -= (int)(dl - 1);
        }
    }
    return len;
}

ws_status ws__read_stream(FILE *f, const void *lead, size_t nlead,
                          size_t max, size_t hint, unsigned char **out,
                          size_t *len)
{
    /* start at the hint (capped: a header may lie), then double */
    const size_t first_cap = (size_t)1 << 26;
    size_t cap, n = nlead;
    unsigned char *buf;
    *out = NULL;
    *len = 0;
    if (max < nlead)
        max = nlead;
    cap = hint < nlead ? nlead : hint;
    if (cap > first_cap)
        cap = first_cap;
    if (cap > max)
        cap = max;
    cap += 1;  /* room to see one byte past max, or past the hint */
    buf = malloc(cap);
    if (!buf)
        return WS_E_NOMEM;
    if (nlead)
        memcpy(buf, lead, nlead);
    for (;;) {
        size_t got = fread(buf + n, 1, cap - n, f);
        n += got;
        if (n > max) {
            free(buf);
            *len = n;
            return WS_E_RANGE;
        }
        if (n < cap) {  /* a short read: the end, or an error */
            if (ferror(f)) {
                free(buf);
                return WS_E_IO;
            }
            break;
        }
        {
            /* the payload doubles (from 4 KiB); n == cap <= max, so the
             * new payload, at most max, is at least one byte larger */
            size_t p = cap - 1, np = p < 4096 ? 4096 : (p > max / 2 ? max
                                                                : 2 * p);
            size_t nc;
            unsigned char *nb;
            if (np > max)
                np = max;
            nc = np + 1;
            nb = realloc(buf, nc);
            if (!nb) {
                free(buf);
                return WS_E_NOMEM;
            }
            buf = nb;
            cap = nc;
        }
    }
    *out = buf;
    *len = n;
    return WS_OK;
}
