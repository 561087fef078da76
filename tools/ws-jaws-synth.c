/*
 * ws-jaws-synth -- write the SYNTHETIC JAWS-like grids (ws_jaws_synth +
 * ws_grid_save, the same call path as `ws-grid synth`) into a directory.
 *
 *   build/bin/ws-jaws-synth [DIR]      (default DIR = data)
 *
 * writes DIR/5AU1845.wsg, 5AU1847.wsg, 5AU1850.wsg, 5AU1852.wsg (one
 * snapshot each) and DIR/jaws_synthetic_4snap.wsg (all four, nt = 4),
 * Q16 storage.  See data/README.md.
 */
#include <stdio.h>
#include <string.h>

#include "windshear.h"

static int write_one(const char *dir, const char *snap, const char *file)
{
    char path[1024];
    ws_grid *g = NULL;
    ws_error err;
    ws_status rc;
    memset(&err, 0, sizeof err);
    if (snprintf(path, sizeof path, "%s/%s", dir, file) >= (int)sizeof path) {
        fprintf(stderr, "ws-jaws-synth: path too long\n");
        return 1;
    }
    rc = ws_jaws_synth(snap, &g, &err);
    if (rc == WS_OK)
        rc = ws_grid_save(g, path, &err);
    ws_grid_free(g);
    if (rc != WS_OK) {
        fprintf(stderr, "ws-jaws-synth: %s: %s (%s)\n", path,
                ws_strerror(rc), err.message);
        return 1;
    }
    printf("wrote %s (SYNTHETIC JAWS-like %s)\n", path, snap);
    return 0;
}

int main(int argc, char **argv)
{
    const char *dir = argc > 1 ? argv[1] : "data";
    static const char *const snaps[] = {"5AU1845", "5AU1847", "5AU1850",
                                        "5AU1852"};
    char file[64];
    int k, fail = 0;
    if (argc > 2 || (argc == 2 && argv[1][0] == '-')) {
        fprintf(stderr, "usage: ws-jaws-synth [DIR]\n");
        return 2;
    }
    for (k = 0; k < 4; k++) {
        snprintf(file, sizeof file, "%s.wsg", snaps[k]);
        fail |= write_one(dir, snaps[k], file);
    }
    fail |= write_one(dir, "ALL", "jaws_synthetic_4snap.wsg");
    return fail;
}
