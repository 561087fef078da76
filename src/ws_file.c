/*
 * ws_file.c -- how the library writes files.  Every writer (grid files,
 * aircraft files, NetCDF exports, trajectory CSV and NetCDF) writes to a
 * temporary file beside path and moves it over path only when every byte
 * is written and the file closed cleanly, so a failed write (disk full,
 * file-size limit, a crash) never leaves a truncated file at path and
 * never destroys the file that was there.  rename() within one directory
 * is atomic on POSIX systems, hence the same directory.
 *
 * The temporary is always one the writer created itself, exclusively:
 * the first of "<path>.tmp", "<path>.1.tmp", ... "<path>.<N-1>.tmp"
 * (N = WS__TMP_TRIES) that does not exist, created with O_EXCL (fopen
 * mode "x", nc_create NC_NOCLOBBER).  A name already taken -- a user's
 * own "<path>.tmp", a symlink, another writer's temporary -- is skipped
 * and never opened, truncated, renamed or removed.  Only the name
 * created is renamed over path or, on failure, removed.
 */
#define _POSIX_C_SOURCE 200809L   /* lstat, where there is one */

#include "ws_internal.h"

#include <errno.h>
#include <locale.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#if defined(__unix__) || defined(__unix) || \
    (defined(__APPLE__) && defined(__MACH__))
#include <sys/stat.h>
#define WS_HAVE_LSTAT 1
#endif

char *ws__tmp_path(const char *path)
{
    return ws__tmp_name(path, 0);
}

char *ws__tmp_name(const char *path, int k)
{
    size_t n = strlen(path), cap = n + 24;   /* ".<int>.tmp" and NUL */
    char *t = malloc(cap);
    if (t) {
        if (k == 0)
            snprintf(t, cap, "%s.tmp", path);
        else
            snprintf(t, cap, "%s.%d.tmp", path, k);
    }
    return t;
}

int ws__file_exists(const char *name)
{
#ifdef WS_HAVE_LSTAT
    /* lstat: a dangling symlink exists too, and a FIFO is not opened
     * (an fopen "rb" of one would wait for a writer) */
    struct stat st;
    return lstat(name, &st) == 0;
#else
    FILE *f = fopen(name, "rb");
    if (f)
        fclose(f);
    return f != NULL;
#endif
}

ws_status ws__tmp_create(const char *path, ws__tmp_create_fn create,
                         void *ctx, char **tmp, ws_error *err)
{
    int k;
    *tmp = NULL;
#ifdef WS_HAVE_LSTAT
    {
        /* The rename would replace whatever is at path: a device node,
         * a FIFO or a socket there is refused before anything is written
         * (as root, a --csv /dev/null used to replace the system's
         * /dev/null with a regular file).  A symlink is replaced, not
         * followed (documented); a directory fails at the rename. */
        struct stat sb;
        if (lstat(path, &sb) == 0 && !S_ISREG(sb.st_mode) &&
            !S_ISLNK(sb.st_mode) && !S_ISDIR(sb.st_mode))
            return ws__error(err, WS_E_IO,
                             "'%s' is a device, FIFO or socket, not a "
                             "regular file: not replaced (write to a file "
                             "path)", path);
    }
#endif
    for (k = 0; k < WS__TMP_TRIES; k++) {
        char *name = ws__tmp_name(path, k);
        int r;
        if (!name)
            return ws__error(err, WS_E_NOMEM, "%s: out of memory", path);
        if (ws__file_exists(name)) {   /* somebody's: not ours to touch */
            free(name);
            continue;
        }
        r = create(name, ctx, err);
        if (r == WS_OK) {
            *tmp = name;
            return WS_OK;
        }
        free(name);
        if (r != WS__TMP_TAKEN)   /* a failure no other name would fix */
            return (ws_status)r;
        /* taken between the check and the creation: the next name */
    }
    return ws__error(err, WS_E_IO,
                     "cannot open '%s' for writing: the temporary names "
                     "'%s.tmp' to '%s.%d.tmp' all exist", path, path,
                     path, WS__TMP_TRIES - 1);
}

typedef struct {
    const char *path, *mode;
    FILE *fp;
} fopen_ctx;

/* fopen with mode "...x": C11 libcs (glibc, musl, current BSDs and
 * macOS, the Windows UCRT) create the file with O_EXCL, failing if the
 * name exists in any form (a dangling symlink too, which is not
 * followed).  A C99 libc without "x" either ignores it, making this a plain "wb" that
 * truncates -- then the ws__file_exists check just before still keeps
 * every name that already existed safe, and only a file created in the
 * instant between the check and the open could be clobbered -- or it
 * rejects the mode, and every write fails with WS_E_IO, touching
 * nothing. */
static int create_stdio(const char *name, void *vctx, ws_error *err)
{
    fopen_ctx *c = vctx;
    errno = 0;
    c->fp = fopen(name, c->mode);
    if (c->fp)
        return WS_OK;
#ifdef EEXIST
    if (errno == EEXIST)   /* created since the check: not ours */
        return WS__TMP_TAKEN;
#endif
    if (ws__file_exists(name))
        return WS__TMP_TAKEN;
    return ws__error(err, WS_E_IO, "cannot open '%s' for writing",
                     c->path);
}

ws_status ws__tmp_fopen(const char *path, const char *mode, FILE **fp,
                        char **tmp, ws_error *err)
{
    fopen_ctx c;
    ws_status rc;
    c.path = path;
    c.mode = mode;
    c.fp = NULL;
    rc = ws__tmp_create(path, create_stdio, &c, tmp, err);
    *fp = rc == WS_OK ? c.fp : NULL;
    return rc;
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
    char *tmp;
    FILE *f;
    ws_status rc = ws__tmp_fopen(path, "wbx", &f, &tmp, err);
    int bad;
    if (rc != WS_OK)
        return rc;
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
    /* start at the hint, capped at 1 MiB (a header may lie: 200 bytes
     * that claim 2^40 must not cost more than that), then double */
    const size_t first_cap = (size_t)1 << 20;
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
