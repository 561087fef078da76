/*
 * fuzz_netcdf_classic.c -- libFuzzer target for the classic NetCDF header
 * reader of the importer's length check (cdf_check in src/ws_netcdf.c,
 * included here to reach the static function).  Any input must give a
 * clean status, never a crash, leak or sanitizer report, and the lengths
 * must agree with the input: CDF_OK only if the input holds the required
 * bytes, CDF_SHORT only if it does not, and then with its exact length.
 *
 * Needs NetCDF-C (the included file calls it elsewhere):
 *   make fuzz-run-netcdf FUZZ_SECONDS=60   (tests/fuzz/Makefile.inc)
 * seeded with the test fixture as CDF-1, CDF-2 and CDF-5 (ncgen -k).
 */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>

#include "../../src/ws_netcdf.c"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    cdf_reader r;
    uint64_t need = 0, have = 0;
    cdf_rc rc;
    /* fmemopen of 0 bytes fails on older C libraries: skip the empty
     * input (tests/test_netcdf.c covers the empty file) */
    FILE *f = size ? fmemopen((void *)data, size, "rb") : NULL;
    if (!f)
        return 0;
    memset(&r, 0, sizeof r);
    r.f = f;
    rc = cdf_check(&r, &need, &have);
    fclose(f);
    switch (rc) {
    case CDF_OK:
        if (have != need || need > size)
            __builtin_trap();
        break;
    case CDF_SHORT:
        if (have != size || need <= have)
            __builtin_trap();
        break;
    case CDF_BAD:
        if (!r.why)
            __builtin_trap();
        break;
    case CDF_NOMEM:
        break;
    default: /* CDF_IO cannot happen on a memory stream */
        __builtin_trap();
    }
    return 0;
}
