#!/usr/bin/env python3
"""Write the grid-loader seed corpus: small valid and corrupt grid files.

This is a second, independent implementation of the file format of
doc/file-format.md (version 1), written from the document rather than from
src/ws_grid_io.c.  tests/test_grid_io.c loads every file and checks the
status listed in corpus/MANIFEST, so the C loader and this writer must agree
with the specification and with each other.

    python3 tests/fuzz/make_corpus.py        # rewrites tests/fuzz/corpus/

Only the standard library is used; the output is deterministic.
"""
import math
import os
import struct
import zlib

MAGIC = b"\x89WSG\r\n\x1a\n"
HEADER = 160

# ws_status codes (include/windshear.h)
OK, E_RANGE, E_FORMAT, E_NONFINITE, E_CHECKSUM, E_VERSION = 0, -7, -6, -8, -15, -16


def header(nx, ny, nz, nt, storage, flags, origin, spacing, name, size,
           version=1, reserved=0):
    h = bytearray(MAGIC)
    # 8 version, 12 flags, 16 storage, 20 nx, 24 ny, 28 nz, 32 nt,
    # 36 reserved
    h += struct.pack("<8I", version, flags, storage, nx, ny, nz, nt, reserved)
    h += struct.pack("<3d", *origin)         # 40
    h += struct.pack("<3d", *spacing)        # 64
    nb = name if isinstance(name, bytes) else name.encode()
    h += nb + b"\0" * (64 - len(nb))         # 88
    h += struct.pack("<Q", size)             # 152
    assert len(h) == HEADER, len(h)
    return h


def grid_file(nx=2, ny=2, nz=2, nt=1, storage=0, dbz=False,
              origin=(0.0, 0.0, 0.0), spacing=(150.0, 150.0, 250.0),
              times=None, name="seed", values=None, params=None,
              fix_size=True, version=1, reserved=0, flags=None, raw_dims=None):
    """Build a file.  values[it][var] is a list of nnode numbers (for Q16,
    the integers q); params[it][var] = (offset, scale) for Q16."""
    nvar = 4 if dbz else 3
    nnode = nx * ny * nz
    if times is None:
        times = [120.0 * i for i in range(nt)]
    if values is None:
        values = [[[(k * 7 + v * 3 + it) % 11 - 5.0 if storage == 0
                    else (k * 4099 + v * 977 + it * 31) % 65536
                    for k in range(nnode)] for v in range(nvar)]
                  for it in range(nt)]
    if storage == 1 and params is None:
        params = [[(-10.0 + v, 20.0 / 65535) for v in range(nvar)]
                  for it in range(nt)]
    body = bytearray()
    for t in times:
        body += struct.pack("<d", t)
    if storage == 1:
        for it in range(nt):
            for v in range(nvar):
                body += struct.pack("<2d", *params[it][v])
    for it in range(nt):
        for v in range(nvar):
            fmt = "<%d%s" % (len(values[it][v]), "f" if storage == 0 else "H")
            body += struct.pack(fmt, *values[it][v])
    size = HEADER + len(body) + 4
    dx, dy, dz, dt = raw_dims if raw_dims else (nx, ny, nz, nt)
    h = header(dx, dy, dz, dt, storage,
               (1 if dbz else 0) if flags is None else flags,
               origin, spacing, name, size, version, reserved)
    data = bytes(h + body)
    return data + struct.pack("<I", zlib.crc32(data) & 0xFFFFFFFF)


def recrc(b):
    """Recompute the trailing CRC after an edit (a consistent bad file)."""
    b = bytes(b[:-4])
    return b + struct.pack("<I", zlib.crc32(b) & 0xFFFFFFFF)


def put(b, off, fmt, *vals):
    b = bytearray(b)
    struct.pack_into(fmt, b, off, *vals)
    return recrc(b)


def with_size(b, size):
    """Set the header's file_size field and recompute the CRC."""
    return put(b, 152, "<Q", size)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    out = os.path.join(here, "corpus")
    os.makedirs(out, exist_ok=True)
    files = []

    def add(name, data, code):
        files.append((name, data, code))

    base = grid_file()
    q16 = grid_file(nx=3, ny=2, nz=2, nt=2, storage=1, dbz=True,
                    origin=(-150.0, 300.0, 0.0), name="q16 with dbz")
    add("ok_f32_min.wsg", base, OK)
    add("ok_q16_dbz_nt2.wsg", q16, OK)
    add("ok_f32_3x3x3x3.wsg",
        grid_file(nx=3, ny=3, nz=3, nt=3, spacing=(10.0, 20.0, 30.0),
                  times=[-5.0, 0.0, 1e6], name="x" * 63), OK)
    add("ok_q16_const.wsg",
        grid_file(storage=1, params=[[(4.0, 0.0), (0.0, 0.0), (-1.5, 0.0)]]),
        OK)
    add("ok_f32_dbz.wsg", grid_file(dbz=True, origin=(-1e4, -2e4, 50.0)), OK)

    add("short_empty.wsg", b"", E_FORMAT)
    add("short_header.wsg", base[:100], E_FORMAT)
    add("short_163.wsg", base[:163], E_FORMAT)
    add("bad_magic.wsg", b"\x89WSG\r\n\x1a\x0a"[:7] + b"X" + base[8:],
        E_FORMAT)
    add("bad_magic_text.wsg", b"u,v,w\n" + b"0" * 200, E_FORMAT)
    add("bad_version_2.wsg", put(base, 8, "<I", 2), E_VERSION)
    add("bad_version_0.wsg", put(base, 8, "<I", 0), E_VERSION)
    add("length_truncated.wsg", base[:-10], E_FORMAT)
    add("length_trailing.wsg", base + b"\0\0\0\0", E_FORMAT)
    add("length_huge.wsg", put(base, 152, "<Q", 2**64 - 1), E_FORMAT)
    flip = bytearray(base)
    flip[HEADER + 9] ^= 0x10
    add("checksum_data.wsg", bytes(flip), E_CHECKSUM)
    flip = bytearray(q16)
    flip[-1] ^= 0x80
    add("checksum_crc.wsg", bytes(flip), E_CHECKSUM)
    flip = bytearray(base)
    flip[21] ^= 0x01  # nx 2 -> 3, CRC not updated
    add("checksum_header.wsg", bytes(flip), E_CHECKSUM)
    add("flags_unknown.wsg", put(base, 12, "<I", 6), E_FORMAT)
    add("storage_unknown.wsg", put(base, 16, "<I", 2), E_FORMAT)
    add("reserved_nonzero.wsg", put(base, 36, "<I", 1), E_FORMAT)
    add("dims_nx1.wsg", put(base, 20, "<I", 1), E_RANGE)
    add("dims_nz0.wsg", put(base, 28, "<I", 0), E_RANGE)
    add("dims_nt0.wsg", put(base, 32, "<I", 0), E_RANGE)
    add("dims_ny_2e31.wsg", put(base, 24, "<I", 2**31), E_RANGE)
    b = bytearray(base)
    struct.pack_into("<4I", b, 20, 2**31 - 1, 2**31 - 1, 2**31 - 1,
                     2**31 - 1)
    add("dims_overflow.wsg", recrc(b), E_RANGE)
    b = bytearray(base)
    struct.pack_into("<4I", b, 20, 2**21, 2**21, 2**20, 1)  # 2^62 nodes
    add("dims_overflow_nodes.wsg", recrc(b), E_RANGE)
    add("dims_disagree.wsg", put(base, 20, "<I", 3), E_FORMAT)
    add("dims_disagree_nt.wsg", put(q16, 32, "<I", 3), E_FORMAT)
    add("dims_disagree_flag.wsg", put(base, 12, "<I", 1), E_FORMAT)
    add("dims_disagree_storage.wsg", put(q16, 16, "<I", 0), E_FORMAT)
    add("origin_nan.wsg", put(base, 48, "<d", math.nan), E_NONFINITE)
    add("origin_inf.wsg", put(base, 56, "<d", -math.inf), E_NONFINITE)
    add("spacing_inf.wsg", put(base, 64, "<d", math.inf), E_NONFINITE)
    add("spacing_nan.wsg", put(base, 80, "<d", math.nan), E_NONFINITE)
    add("spacing_zero.wsg", put(base, 72, "<d", 0.0), E_RANGE)
    add("spacing_negative.wsg", put(base, 80, "<d", -250.0), E_RANGE)
    add("extent_overflow.wsg",
        put(put(base, 40, "<d", 1.7e308), 64, "<d", 1.7e308), E_RANGE)
    b = bytearray(base)
    b[88:152] = b"n" * 64
    add("name_unterminated.wsg", recrc(b), E_FORMAT)
    add("time_nan.wsg", put(q16, HEADER + 8, "<d", math.nan), E_NONFINITE)
    add("time_inf.wsg", put(base, HEADER, "<d", math.inf), E_NONFINITE)
    add("times_equal.wsg", put(q16, HEADER + 8, "<d", 0.0), E_RANGE)
    add("times_decreasing.wsg", put(q16, HEADER + 8, "<d", -60.0), E_RANGE)
    add("times_interval_subnormal.wsg", put(q16, HEADER + 8, "<d", 5e-324),
        E_RANGE)
    add("times_interval_overflow.wsg",
        put(put(q16, HEADER, "<d", -1.7e308), HEADER + 8, "<d", 1.7e308),
        E_RANGE)
    prm = HEADER + 16  # q16: nt = 2 times, then (offset, scale) pairs
    add("q16_scale_nan.wsg", put(q16, prm + 8, "<d", math.nan), E_NONFINITE)
    add("q16_offset_inf.wsg", put(q16, prm + 16 * 5, "<d", math.inf),
        E_NONFINITE)
    add("q16_scale_negative.wsg", put(q16, prm + 16 * 7 + 8, "<d", -1e-3),
        E_RANGE)
    add("q16_beyond_float.wsg",
        put(put(q16, prm + 16 * 2, "<d", 3e38), prm + 16 * 2 + 8, "<d",
            1e36), E_RANGE)
    add("q16_offset_huge.wsg", put(q16, prm, "<d", -1e39), E_RANGE)
    add("value_nan.wsg", put(base, HEADER + 8 + 4 * 13, "<f", math.nan),
        E_NONFINITE)
    add("value_inf_last.wsg", put(base, len(base) - 8, "<f", math.inf),
        E_NONFINITE)

    manifest = ["# file expected-ws_status (written by make_corpus.py)"]
    for name, data, code in files:
        with open(os.path.join(out, name), "wb") as f:
            f.write(data)
        manifest.append("%s %d" % (name, code))
    with open(os.path.join(out, "MANIFEST"), "w") as f:
        f.write("\n".join(manifest) + "\n")
    print("wrote %d files to %s" % (len(files), out))


if __name__ == "__main__":
    main()
