/*
 * ws_grid_io.c -- the binary grid file format, version 1 (specified byte
 * by byte in doc/file-format.md): writer, loader, CRC-32.
 *
 * All multi-byte fields are little-endian and are assembled byte by byte,
 * so the code is independent of the host's byte order and alignment; the
 * host is assumed to use IEEE 754 binary32/binary64 for float/double.
 *
 * The loader trusts nothing: every length is checked before the bytes are
 * touched, sizes are computed in uint64_t with overflow checks, and each
 * defect has its own error code and message.
 */
#include "ws_internal.h"

#include <float.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define WSG_VERSION 1u
#define WSG_HEADER 160u /* bytes before the snapshot times */
#define WSG_CRC 4u      /* trailing CRC-32 */
#define WSG_FLAG_DBZ 1u
#define WSG_QMAX 65535.0

static const unsigned char WSG_MAGIC[8] = {0x89, 'W',  'S',  'G',
                                           '\r', '\n', 0x1A, '\n'};

/* ---- CRC-32 (IEEE 802.3, reflected 0xEDB88320), slicing by 8 ---------- */
uint32_t ws__crc32(const void *data, size_t n)
{
    /* The table is built per call (2048 entries, a few microseconds) so
     * that the library keeps no global state. */
    uint32_t tab[8][256];
    const unsigned char *p = data;
    uint32_t crc = 0xFFFFFFFFu;
    int i, k;
    for (i = 0; i < 256; i++) {
        uint32_t c = (uint32_t)i;
        for (k = 0; k < 8; k++)
            c = (c & 1u) ? (c >> 1) ^ 0xEDB88320u : c >> 1;
        tab[0][i] = c;
    }
    for (i = 0; i < 256; i++)
        for (k = 1; k < 8; k++)
            tab[k][i] = (tab[k - 1][i] >> 8) ^ tab[0][tab[k - 1][i] & 0xFFu];
    while (n >= 8) {
        uint32_t a = crc ^ ((uint32_t)p[0] | (uint32_t)p[1] << 8 |
                            (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24);
        crc = tab[7][a & 0xFFu] ^ tab[6][(a >> 8) & 0xFFu] ^
              tab[5][(a >> 16) & 0xFFu] ^ tab[4][a >> 24] ^ tab[3][p[4]] ^
              tab[2][p[5]] ^ tab[1][p[6]] ^ tab[0][p[7]];
        p += 8;
        n -= 8;
    }
    while (n--)
        crc = (crc >> 8) ^ tab[0][(crc ^ *p++) & 0xFFu];
    return crc ^ 0xFFFFFFFFu;
}

/* ---- little-endian helpers -------------------------------------------- */
static uint32_t rd_u32(const unsigned char *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 |
           (uint32_t)p[3] << 24;
}
static uint64_t rd_u64(const unsigned char *p)
{
    return (uint64_t)rd_u32(p) | (uint64_t)rd_u32(p + 4) << 32;
}
static double rd_f64(const unsigned char *p)
{
    uint64_t u = rd_u64(p);
    double d;
    memcpy(&d, &u, sizeof d);
    return d;
}
static float rd_f32(const unsigned char *p)
{
    uint32_t u = rd_u32(p);
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}
static void wr_u32(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)(v & 0xFFu);
    p[1] = (unsigned char)((v >> 8) & 0xFFu);
    p[2] = (unsigned char)((v >> 16) & 0xFFu);
    p[3] = (unsigned char)(v >> 24);
}
static void wr_u64(unsigned char *p, uint64_t v)
{
    wr_u32(p, (uint32_t)(v & 0xFFFFFFFFu));
    wr_u32(p + 4, (uint32_t)(v >> 32));
}
static void wr_f64(unsigned char *p, double d)
{
    uint64_t u;
    memcpy(&u, &d, sizeof u);
    wr_u64(p, u);
}
static void wr_f32(unsigned char *p, float f)
{
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    wr_u32(p, u);
}

/* Bytes of a file with these dimensions; 0 if it would overflow 2^62.
 * Every factor is < 2^32, so each product is checked before it is made. */
static uint64_t file_bytes(uint64_t nx, uint64_t ny, uint64_t nz,
                           uint64_t nt, uint64_t nvar, uint64_t storage)
{
    const uint64_t lim = (uint64_t)1 << 62;
    uint64_t nodes, vals, data, params, times;
    if (nx > lim / ny)
        return 0;
    nodes = nx * ny;
    if (nodes > lim / nz)
        return 0;
    nodes *= nz;
    if (nodes > lim / nt)
        return 0;
    vals = nodes * nt;
    if (vals > lim / (nvar * 4))
        return 0;
    data = vals * nvar * (storage == WS_STORE_Q16 ? 2u : 4u);
    times = 8 * nt;
    params = storage == WS_STORE_Q16 ? 16 * nt * nvar : 0;
    if (data > lim - times - params - WSG_HEADER - WSG_CRC)
        return 0;
    return WSG_HEADER + times + params + data + WSG_CRC;
}

/* ---- writer ------------------------------------------------------------ */
static const float *var_ptr(const ws_grid *g, int var, int32_t it,
                            size_t *stride)
{
    if (var == WS_VAR_DBZ) {
        *stride = 1;
        return g->dbz + (size_t)it * g->nnode;
    }
    *stride = 3;
    return g->uvw + (size_t)it * g->nnode * 3 + (size_t)var;
}

/* Q16 parameters covering [min, max] of one variable exactly at the ends:
 * offset = min (q = 0), offset + 65535 scale = max (q = 65535). */
static void q16_params(const float *v, size_t stride, size_t n,
                       double *offset, double *scale)
{
    double lo = v[0], hi = v[0];
    size_t i;
    for (i = 1; i < n; i++) {
        double x = v[i * stride];
        if (x < lo)
            lo = x;
        if (x > hi)
            hi = x;
    }
    *offset = lo;
    *scale = (hi - lo) / WSG_QMAX;
    /* Rounding may put offset + 65535 scale a hair above the maximum (and
     * beyond FLT_MAX when the maximum is FLT_MAX); step the scale down so
     * that every decoded value stays inside [min, max]. */
    while (*scale > 0.0 && lo + WSG_QMAX * *scale > hi)
        *scale = nextafter(*scale, 0.0);
}

ws_status ws_grid_save_buffer(const ws_grid *g, void *buf, size_t cap,
                              size_t *out_size, ws_error *err)
{
    const ws_grid_desc *d;
    int nvar, var;
    uint64_t total;
    unsigned char *p, *q;
    int32_t it;
    size_t i, n;
    if (!g || !out_size)
        return ws__error(err, WS_E_NULL, "grid or out_size is NULL");
    d = &g->desc;
    nvar = 3 + (g->dbz != NULL);
    total = file_bytes((uint64_t)d->nx, (uint64_t)d->ny, (uint64_t)d->nz,
                       (uint64_t)d->nt, (uint64_t)nvar, (uint64_t)d->storage);
    if (total == 0 || total > (uint64_t)SIZE_MAX)
        return ws__error(err, WS_E_RANGE, "grid too large to encode");
    *out_size = (size_t)total;
    if (!buf)
        return WS_OK;
    if (cap < (size_t)total)
        return ws__error(err, WS_E_RANGE,
                         "buffer of %lu bytes, the file needs %lu",
                         (unsigned long)cap, (unsigned long)total);
    p = buf;
    memset(p, 0, WSG_HEADER);
    memcpy(p, WSG_MAGIC, 8);
    wr_u32(p + 8, WSG_VERSION);
    wr_u32(p + 12, g->dbz ? WSG_FLAG_DBZ : 0u);
    wr_u32(p + 16, (uint32_t)d->storage);
    wr_u32(p + 20, (uint32_t)d->nx);
    wr_u32(p + 24, (uint32_t)d->ny);
    wr_u32(p + 28, (uint32_t)d->nz);
    wr_u32(p + 32, (uint32_t)d->nt);
    for (i = 0; i < 3; i++) {
        wr_f64(p + 40 + 8 * i, d->origin_m[i]);
        wr_f64(p + 64 + 8 * i, d->spacing_m[i]);
    }
    /* name: up to the first NUL, zero padded (the rest was zeroed) */
    memcpy(p + 88, d->name, strlen(d->name));
    wr_u64(p + 152, total);
    q = p + WSG_HEADER;
    for (it = 0; it < d->nt; it++, q += 8)
        wr_f64(q, g->times[it]);
    n = g->nnode;
    if (d->storage == WS_STORE_Q16) {
        unsigned char *prm = q;
        q += 16 * (size_t)d->nt * (size_t)nvar;
        for (it = 0; it < d->nt; it++)
            for (var = 0; var < nvar; var++) {
                size_t st;
                const float *v = var_ptr(g, var, it, &st);
                double off, sc, inv;
                q16_params(v, st, n, &off, &sc);
                wr_f64(prm, off);
                wr_f64(prm + 8, sc);
                prm += 16;
                inv = sc > 0.0 ? 1.0 / sc : 0.0;
                for (i = 0; i < n; i++, q += 2) {
                    double r = floor(((double)v[i * st] - off) * inv + 0.5);
                    uint32_t u = r < 0.0 ? 0u
                                 : r > WSG_QMAX ? 65535u
                                                : (uint32_t)r;
                    q[0] = (unsigned char)(u & 0xFFu);
                    q[1] = (unsigned char)(u >> 8);
                }
            }
    } else {
        for (it = 0; it < d->nt; it++)
            for (var = 0; var < nvar; var++) {
                size_t st;
                const float *v = var_ptr(g, var, it, &st);
                for (i = 0; i < n; i++, q += 4)
                    wr_f32(q, v[i * st]);
            }
    }
    wr_u32(q, ws__crc32(p, (size_t)total - WSG_CRC));
    return WS_OK;
}

ws_status ws_grid_save(const ws_grid *g, const char *path, ws_error *err)
{
    size_t size = 0;
    void *buf;
    ws_status rc;
    if (!g || !path)
        return ws__error(err, WS_E_NULL, "grid or path is NULL");
    rc = ws_grid_save_buffer(g, NULL, 0, &size, err);
    if (rc != WS_OK)
        return rc;
    buf = malloc(size);
    if (!buf)
        return ws__error(err, WS_E_NOMEM, "out of memory (%lu bytes)",
                         (unsigned long)size);
    rc = ws_grid_save_buffer(g, buf, size, &size, err);
    if (rc != WS_OK) {
        free(buf);
        return rc;
    }
    /* a temporary of its own, renamed over path when complete (ws_file.c) */
    rc = ws__file_write(path, buf, size, err);
    free(buf);
    return rc;
}

ws_status ws_grid_set_storage(ws_grid *g, int32_t storage)
{
    if (!g)
        return WS_E_NULL;
    if (storage != WS_STORE_F32 && storage != WS_STORE_Q16)
        return WS_E_OPTION;
    g->desc.storage = storage;
    return WS_OK;
}

/* ---- loader ------------------------------------------------------------ */
static const char *const VAR_NAME[4] = {"u", "v", "w", "dbz"};

/* Magic and version: the first 12 bytes (at least that many at p).
 * ws_grid_load runs this on the header before it reads the rest of a
 * possibly huge file that is not a grid. */
static ws_status check_magic(const unsigned char *p, ws_error *err)
{
    uint32_t version;
    if (memcmp(p, WSG_MAGIC, 8) != 0)
        return ws__error(err, WS_E_FORMAT,
                         "bad magic: not a libwindshear grid file");
    version = rd_u32(p + 8);
    if (version != WSG_VERSION)
        return ws__error(err, WS_E_VERSION,
                         "grid file version %lu, this library reads "
                         "version %u",
                         (unsigned long)version, WSG_VERSION);
    return WS_OK;
}

static ws_status length_mismatch(uint64_t size, uint64_t declared,
                                 ws_error *err)
{
    return ws__error(err, WS_E_FORMAT,
                     "length %llu bytes but the header says %llu "
                     "(truncated or trailing data)",
                     (unsigned long long)size, (unsigned long long)declared);
}

/* Checks 2-5 of doc/file-format.md section 3, which need only the first
 * WSG_HEADER bytes (at p) and the total length. */
static ws_status check_lead(const unsigned char *p, uint64_t size,
                            ws_error *err)
{
    uint64_t declared;
    ws_status rc;
    if (size < WSG_HEADER + WSG_CRC)
        return ws__error(err, WS_E_FORMAT,
                         "short file: %llu bytes, a grid file has at least "
                         "%u",
                         (unsigned long long)size, WSG_HEADER + WSG_CRC);
    if ((rc = check_magic(p, err)) != WS_OK)
        return rc;
    declared = rd_u64(p + 152);
    if (declared != size)
        return length_mismatch(size, declared, err);
    return WS_OK;
}

ws_status ws_grid_load_buffer(const void *data, size_t size, ws_grid **out,
                              ws_error *err)
{
    const unsigned char *p = data, *q, *prm = NULL;
    const char axis[3] = {'x', 'y', 'z'};
    uint32_t flags, storage, dims[4], stored_crc, crc;
    uint64_t expect;
    ws_grid_desc d;
    double *times;
    ws_grid *g = NULL;
    int nvar, var, k;
    int32_t it;
    size_t i, n;
    ws_status rc;

    if (!out)
        return ws__error(err, WS_E_NULL, "output pointer is NULL");
    *out = NULL;
    if (!data)
        return ws__error(err, WS_E_NULL, "data is NULL");
    if ((rc = check_lead(p, (uint64_t)size, err)) != WS_OK)
        return rc;
    stored_crc = rd_u32(p + size - WSG_CRC);
    crc = ws__crc32(p, size - WSG_CRC);
    if (crc != stored_crc)
        return ws__error(err, WS_E_CHECKSUM,
                         "CRC-32 mismatch: stored 0x%08lx, computed "
                         "0x%08lx",
                         (unsigned long)stored_crc, (unsigned long)crc);

    /* From here the bytes are as written; what remains are files that a
     * buggy or foreign writer produced consistently. */
    flags = rd_u32(p + 12);
    storage = rd_u32(p + 16);
    if (flags & ~WSG_FLAG_DBZ)
        return ws__error(err, WS_E_FORMAT, "unknown flag bits 0x%08lx",
                         (unsigned long)(flags & ~WSG_FLAG_DBZ));
    if (storage != WS_STORE_F32 && storage != WS_STORE_Q16)
        return ws__error(err, WS_E_FORMAT, "unknown storage code %lu",
                         (unsigned long)storage);
    if (rd_u32(p + 36) != 0)
        return ws__error(err, WS_E_FORMAT, "reserved header field is not "
                         "zero");
    for (k = 0; k < 4; k++) {
        dims[k] = rd_u32(p + 20 + 4 * k);
        if (dims[k] > (uint32_t)INT32_MAX)
            return ws__error(err, WS_E_RANGE,
                             "dimension %c = %lu exceeds 2^31 - 1",
                             "xyzt"[k], (unsigned long)dims[k]);
        if (dims[k] < (k < 3 ? 2u : 1u))
            return ws__error(err, WS_E_RANGE,
                             k < 3 ? "n%c = %lu: a grid needs at least 2 "
                                     "nodes per axis"
                                   : "n%c = %lu: a grid needs at least one "
                                     "snapshot",
                             "xyzt"[k], (unsigned long)dims[k]);
    }
    nvar = 3 + (int)(flags & WSG_FLAG_DBZ);
    expect = file_bytes(dims[0], dims[1], dims[2], dims[3], (uint64_t)nvar,
                        storage);
    if (expect == 0)
        return ws__error(err, WS_E_RANGE,
                         "dimensions %lu x %lu x %lu x %lu overflow the "
                         "size computation",
                         (unsigned long)dims[0], (unsigned long)dims[1],
                         (unsigned long)dims[2], (unsigned long)dims[3]);
    if (expect != (uint64_t)size)
        return ws__error(err, WS_E_FORMAT,
                         "dimensions %lu x %lu x %lu x %lu need %llu bytes, "
                         "the file has %lu",
                         (unsigned long)dims[0], (unsigned long)dims[1],
                         (unsigned long)dims[2], (unsigned long)dims[3],
                         (unsigned long long)expect, (unsigned long)size);

    ws_grid_desc_init(&d);
    d.nx = (int32_t)dims[0];
    d.ny = (int32_t)dims[1];
    d.nz = (int32_t)dims[2];
    d.nt = (int32_t)dims[3];
    d.has_reflectivity = (int32_t)(flags & WSG_FLAG_DBZ);
    d.storage = (int32_t)storage;
    for (k = 0; k < 3; k++) {
        d.origin_m[k] = rd_f64(p + 40 + 8 * k);
        d.spacing_m[k] = rd_f64(p + 64 + 8 * k);
    }
    for (k = 0; k < 3; k++)
        if (!isfinite(d.origin_m[k]))
            return ws__error(err, WS_E_NONFINITE, "origin %c is not finite",
                             axis[k]);
    for (k = 0; k < 3; k++) {
        if (!isfinite(d.spacing_m[k]))
            return ws__error(err, WS_E_NONFINITE,
                             "spacing d%c is not finite", axis[k]);
        if (!(d.spacing_m[k] > 0.0))
            return ws__error(err, WS_E_RANGE,
                             "spacing d%c = %g m must be > 0", axis[k],
                             d.spacing_m[k]);
    }
    if (!memchr(p + 88, '\0', sizeof d.name))
        return ws__error(err, WS_E_FORMAT,
                         "grid name is not NUL-terminated within 64 bytes");
    memcpy(d.name, p + 88, sizeof d.name);

    /* times: copied to an aligned array first (the grid takes a copy) */
    q = p + WSG_HEADER;
    times = malloc((size_t)d.nt * sizeof *times);
    if (!times)
        return ws__error(err, WS_E_NOMEM, "out of memory");
    for (it = 0; it < d.nt; it++, q += 8)
        times[it] = rd_f64(q);
    if ((rc = ws__grid_check_times(times, d.nt, err)) != WS_OK) {
        free(times);
        return rc;
    }
    if (storage == WS_STORE_Q16) {
        prm = q;
        for (i = 0; i < (size_t)d.nt * (size_t)nvar; i++) {
            double off = rd_f64(prm + 16 * i), sc = rd_f64(prm + 16 * i + 8);
            const char *vn = VAR_NAME[i % (size_t)nvar];
            long its = (long)(i / (size_t)nvar);
            if (!isfinite(off) || !isfinite(sc)) {
                free(times);
                return ws__error(err, WS_E_NONFINITE,
                                 "Q16 offset or scale of %s, snapshot %ld "
                                 "is not finite",
                                 vn, its);
            }
            if (sc < 0.0 || fabs(off) > FLT_MAX ||
                fabs(off + WSG_QMAX * sc) > FLT_MAX) {
                free(times);
                return ws__error(err, WS_E_RANGE,
                                 "Q16 scale %g / offset %g of %s, snapshot "
                                 "%ld: negative scale or values beyond "
                                 "float range",
                                 sc, off, vn, its);
            }
        }
        q += 16 * (size_t)d.nt * (size_t)nvar;
    }

    rc = ws__grid_alloc(&d, times, 0, &g, err);
    free(times);
    if (rc != WS_OK)
        return rc;
    n = g->nnode;
    for (it = 0; it < d.nt; it++)
        for (var = 0; var < nvar; var++) {
            size_t st;
            float *v = (float *)var_ptr(g, var, it, &st);
            if (storage == WS_STORE_Q16) {
                double off = rd_f64(prm), sc = rd_f64(prm + 8);
                prm += 16;
                for (i = 0; i < n; i++, q += 2)
                    v[i * st] = (float)(off + sc * (double)((unsigned)q[0] |
                                                            (unsigned)q[1]
                                                                << 8));
            } else {
                for (i = 0; i < n; i++, q += 4) {
                    float x = rd_f32(q);
                    if (!isfinite(x)) {
                        ws_grid_free(g);
                        return ws__error(err, WS_E_NONFINITE,
                                         "%s of snapshot %ld at node %lu "
                                         "is not finite",
                                         VAR_NAME[var], (long)it,
                                         (unsigned long)i);
                    }
                    v[i * st] = x;
                }
            }
        }
    *out = g;
    return WS_OK;
}

ws_status ws_grid_load(const char *path, ws_grid **out, ws_error *err)
{
    FILE *f;
    unsigned char hdr[WSG_HEADER], *buf = NULL;
    size_t nh, got = 0;
    ws_status rc;
    if (!out)
        return ws__error(err, WS_E_NULL, "output pointer is NULL");
    *out = NULL;
    if (!path)
        return ws__error(err, WS_E_NULL, "path is NULL");
    f = fopen(path, "rb");
    if (!f)
        return ws__error(err, WS_E_IO, "cannot open '%s'", path);
    /* The header first: magic, version and the declared length, so a large
     * file that is not a grid is refused without being read.  The rest is
     * read to the end of the stream (ws__read_stream: no ftell, so no
     * 2 GiB limit where long is 32-bit, and pipes work); one byte more
     * than declared is trailing data. */
    nh = fread(hdr, 1, sizeof hdr, f);
    if (ferror(f)) {
        fclose(f);
        return ws__error(err, WS_E_IO, "cannot read '%s' (a directory?)",
                         path);
    }
    if (nh < sizeof hdr)
        rc = check_lead(hdr, nh, err);  /* the whole file: "short" */
    else
        rc = check_magic(hdr, err);
    if (rc == WS_OK) {
        uint64_t declared = rd_u64(hdr + 152);
        size_t max = declared > (uint64_t)SIZE_MAX - 1
                         ? SIZE_MAX - 1 : (size_t)declared;
        rc = ws__read_stream(f, hdr, nh, max, max, &buf, &got);
        /* (the file name is put in front of these below) */
        if (rc == WS_E_IO)
            rc = ws__error(err, rc, "read error");
        else if (rc == WS_E_NOMEM)
            rc = ws__error(err, rc, "out of memory");
        else if (rc == WS_E_RANGE && declared < WSG_HEADER + WSG_CRC)
            rc = ws__error(err, WS_E_FORMAT,
                           "the header says %llu bytes, less than a grid "
                           "file's minimum %u", (unsigned long long)declared,
                           WSG_HEADER + WSG_CRC);
        else if (rc == WS_E_RANGE)
            rc = ws__error(err, WS_E_FORMAT,
                           "more than the %llu bytes the header says "
                           "(trailing data)", (unsigned long long)declared);
        else if (got != declared)
            rc = check_lead(buf, got, err);  /* short, or truncated */
        else
            rc = ws_grid_load_buffer(buf, got, out, err);
        free(buf);
    }
    fclose(f);
    if (rc != WS_OK && err) {
        /* prefix the file name to the loader's message */
        char msg[2 * WS_ERRMSG_CAP + 8];
        size_t lp = strlen(path), lm = strlen(err->message);
        if (lp > WS_ERRMSG_CAP)
            lp = WS_ERRMSG_CAP;
        memcpy(msg, path, lp);
        memcpy(msg + lp, ": ", 2);
        memcpy(msg + lp + 2, err->message, lm + 1);
        lm = strlen(msg);
        if (lm >= sizeof err->message)
            lm = sizeof err->message - 1;
        memcpy(err->message, msg, lm);
        err->message[lm] = '\0';
    }
    return rc;
}
