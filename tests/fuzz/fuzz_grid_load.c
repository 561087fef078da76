/*
 * fuzz_grid_load.c -- libFuzzer target for the grid loader.
 *
 * Each input is loaded twice: as given (reaching the length, magic,
 * version and checksum checks), and "repaired" -- the header's file_size
 * set to the input length and the trailing CRC-32 recomputed -- so that
 * mutations reach every check behind the checksum.  A grid that loads is
 * then exercised: re-encoded and reloaded (must succeed; F32 re-encoding
 * must be idempotent) and sampled with both interpolants and every outside
 * policy (must not crash or read out of bounds; values are not checked,
 * since fuzzed grids may hold extreme numbers).
 *
 * Build and run: make fuzz FUZZ_SECONDS=60   (tests/fuzz/Makefile.inc)
 */
#include "windshear.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static uint32_t crc32_bitwise(const unsigned char *p, size_t n)
{
    uint32_t c = 0xFFFFFFFFu;
    size_t i;
    int k;
    for (i = 0; i < n; i++) {
        c ^= p[i];
        for (k = 0; k < 8; k++)
            c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    }
    return c ^ 0xFFFFFFFFu;
}

static void put_le(unsigned char *p, uint64_t v, int n)
{
    int k;
    for (k = 0; k < n; k++)
        p[k] = (unsigned char)(v >> (8 * k));
}

static void exercise(const ws_grid *g)
{
    ws_grid_desc d;
    ws_grid_wind_opts o;
    size_t n = 0, n2 = 0;
    unsigned char *b, *b2;
    ws_grid *h = NULL;
    int interp, outside, k;
    double t0 = 0.0;

    if (ws_grid_get_desc(g, &d) != WS_OK)
        abort();
    if (ws_grid_save_buffer(g, NULL, 0, &n, NULL) != WS_OK)
        abort();
    b = malloc(n);
    if (!b)
        return;
    if (ws_grid_save_buffer(g, b, n, &n, NULL) != WS_OK)
        abort();
    if (ws_grid_load_buffer(b, n, &h, NULL) != WS_OK)
        abort(); /* the writer's output must always load */
    if (d.storage == WS_STORE_F32) {
        if (ws_grid_save_buffer(h, NULL, 0, &n2, NULL) != WS_OK || n2 != n)
            abort();
        b2 = malloc(n2);
        if (b2) {
            if (ws_grid_save_buffer(h, b2, n2, &n2, NULL) != WS_OK ||
                memcmp(b, b2, n) != 0)
                abort();
            free(b2);
        }
    }
    ws_grid_free(h);
    free(b);

    /* joining a grid with itself repeats its times: must be refused;
     * a join of one part is a copy */
    {
        const ws_grid *pair[2];
        ws_grid *j = NULL;
        pair[0] = g;
        pair[1] = g;
        if (ws_grid_join_time(pair, 2, &j, NULL) == WS_OK || j != NULL)
            abort();
        if (ws_grid_join_time(pair, 1, &j, NULL) != WS_OK)
            abort();
        ws_grid_free(j);
    }

    ws_grid_get_time(g, 0, &t0);
    for (interp = 0; interp < 2; interp++)
        for (outside = 0; outside < 3; outside++) {
            ws_wind *w = NULL;
            ws_grid_wind_opts_init(&o);
            o.interp = interp;
            o.outside = outside;
            o.time_clamp = 1;
            if (ws_wind_create_grid(g, &o, &w, NULL) != WS_OK)
                abort();
            for (k = 0; k < 8; k++) {
                /* corners of the box, the centre and points outside */
                double f[3] = {(k & 1) ? 1.0 : 0.0, (k & 2) ? 1.0 : 0.0,
                               (k & 4) ? 1.0 : 0.0}, enu[3], ned[3];
                ws_wind_sample s;
                int a;
                for (a = 0; a < 3; a++) {
                    double ext = d.spacing_m[a] *
                                 ((a == 0 ? d.nx : a == 1 ? d.ny : d.nz) - 1);
                    if (k == 7)
                        f[a] = 0.37;
                    if (k == 6)
                        f[a] = a == 2 ? -0.1 : 1.3;
                    enu[a] = d.origin_m[a] + f[a] * ext;
                }
                ned[0] = enu[1];
                ned[1] = enu[0];
                ned[2] = -enu[2];
                ws_wind_sample_at(w, t0 + 0.5 * k, ned, &s);
            }
            ws_wind_free(w);
        }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    ws_grid *g = NULL;
    ws_error e;
    unsigned char *fixed;

    if (ws_grid_load_buffer(data, size, &g, &e) == WS_OK) {
        exercise(g);
        ws_grid_free(g);
    } else if (g != NULL) {
        abort(); /* no handle on error */
    }
    if (size < 164)
        return 0;
    fixed = malloc(size);
    if (!fixed)
        return 0;
    memcpy(fixed, data, size);
    put_le(fixed + 152, (uint64_t)size, 8);
    put_le(fixed + size - 4, crc32_bitwise(fixed, size - 4), 4);
    g = NULL;
    if (ws_grid_load_buffer(fixed, size, &g, &e) == WS_OK) {
        exercise(g);
        ws_grid_free(g);
    } else if (g != NULL) {
        abort();
    }
    free(fixed);
    return 0;
}
