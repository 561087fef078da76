/*
 * fuzz_aircraft_parse.c -- libFuzzer target for the aircraft-file parser
 * (ws_aircraft_parse).  Any input must give WS_OK or a clean error with a
 * NUL-terminated message, never a crash, leak or sanitizer report; on
 * success the aircraft passes ws_aircraft_check.  Build, e.g.:
 *   clang -g -O1 -fsanitize=fuzzer,address,undefined -std=c99 -Iinclude \
 *       -Isrc tests/fuzz/fuzz_aircraft_parse.c src/ws_*.c -o fuzz_ac -lm
 * (without the optional src/ws_cvode.c and src/ws_netcdf.c), seeded with
 * data/aircraft/.
 */
#include <stdint.h>
#include <string.h>

#include "windshear.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    ws_aircraft ac;
    ws_error err;
    ws_status rc;
    memset(&err, 0, sizeof err);
    rc = ws_aircraft_parse((const char *)data, size, &ac, &err);
    if (rc == WS_OK) {
        if (ws_aircraft_check(&ac, NULL) != WS_OK)
            __builtin_trap();
    } else if (memchr(err.message, '\0', sizeof err.message) == NULL
               || err.code != rc) {
        __builtin_trap();
    }
    return 0;
}
