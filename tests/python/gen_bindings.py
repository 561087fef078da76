#!/usr/bin/env python3
"""Print draft ctypes code for what include/windshear.h declares and
python/windshear/_lib.py does not mirror yet: Structure classes, enum
constants and FUNCTIONS entries.  A helper for keeping _lib.py complete
when a header section lands; paste, review, and let test_bindings.py and
test_layout.py (which compiles offsetof checks with the C compiler) judge
the result.

    python3 tests/python/gen_bindings.py
    python3 tests/python/gen_bindings.py ws_gear ws_scenario_spec  # redo
"""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "..", "python"))

import header  # noqa: E402
from windshear import _lib  # noqa: E402

SCALAR = {"double": "c_double", "float": "c_float", "int32_t": "c_int32",
          "ws_status": "c_int32", "uint32_t": "c_uint32", "int": "c_int",
          "size_t": "c_size_t", "char": "c_char", "int64_t": "c_int64",
          "uint64_t": "c_uint64", "uint8_t": "c_uint8"}


def ctext(t, opaque):
    words = [w for w in t.replace("*", " * ").split()
             if w not in ("const", "struct")]
    base = " ".join(w for w in words if w != "*")
    stars = words.count("*")
    if stars == 0:
        if base == "void":
            return "None"
        if base in SCALAR:
            return SCALAR[base]
        return base   # struct by value, callback typedef
    if stars == 1:
        if base == "char":
            return "c_char_p"
        if base == "void" or base in opaque:
            return "_h" if base in opaque else "c_void_p"
        if base == "double":
            return "_pd"
        if base == "float":
            return "_pf"
        if base in SCALAR:
            return "POINTER(%s)" % SCALAR[base]
        return "POINTER(%s)" % base
    if stars == 2 and (base in opaque or base == "void"):
        return "_pp"
    return "POINTER(POINTER(%s))" % base


def main(redo=()):
    opaque = header.opaque_types()
    macros = header.macros()
    out = []
    for name, fields in header.structs().items():
        if name in _lib.STRUCTS and name not in redo:
            continue
        out.append("class %s(Structure):" % name)
        parts = []
        for ftype, fname, dims in fields:
            c = ctext(ftype, opaque)
            if c == "_h":
                c = "c_void_p"
            if c == "_pd":
                c = "POINTER(c_double)"
            for d in reversed(dims):
                n = d if d.isdigit() else str(macros.get(d, d))
                c = "_d3" if (c == "c_double" and n == "3") else \
                    "%s * %s" % (c, n) if " " not in c else \
                    "(%s) * %s" % (c, n)
            parts.append('("%s", %s)' % (fname, c))
        out.append("    _fields_ = [" + ",\n                ".join(parts) +
                   "]\n\n")
    consts = header.enums()
    consts.update(header.macros())
    for n, v in consts.items():
        if not hasattr(_lib, n) and not n.startswith("WS_VERSION"):
            out.append("%s = %d" % (n, v))
    out.append("")
    for name, (ret, params) in header.functions().items():
        if name in _lib.FUNCTIONS:
            continue
        args = ", ".join(ctext(p, opaque) for p, _ in params)
        out.append('    "%s": (%s, [%s]),' % (name, ctext(ret, opaque), args))
    print("\n".join(out))


if __name__ == "__main__":
    main(sys.argv[1:])
