"""The binding table in windshear/_lib.py against include/windshear.h:
every WS_API function has an entry whose restype and argtypes are what the
header's prototype maps to, every header struct has a mirror with the same
fields in the same order and types, and every enum/status constant the
module defines has the header's value.  These keep the module complete as
new header sections land."""
import ctypes
from ctypes import POINTER

import pytest

import header
from windshear import _lib

SCALARS = {
    "double": ctypes.c_double, "float": ctypes.c_float,
    "int32_t": ctypes.c_int32, "ws_status": ctypes.c_int32,
    "uint32_t": ctypes.c_uint32, "int64_t": ctypes.c_int64,
    "uint64_t": ctypes.c_uint64, "uint8_t": ctypes.c_uint8,
    "int": ctypes.c_int, "size_t": ctypes.c_size_t, "char": ctypes.c_char,
    "void": None,
}


def expected_ctype(ctype_text):
    """The ctypes type a C parameter/return type must be bound as."""
    t = " ".join(w for w in ctype_text.replace("*", " * ").split()
                 if w not in ("const", "struct"))
    base = t.replace("*", "").strip()
    stars = t.count("*")
    opaque = header.opaque_types()
    if stars == 0:
        if base in SCALARS:
            return SCALARS[base]
        if base in _lib.CALLBACKS:
            return _lib.CALLBACKS[base]
        if base in _lib.STRUCTS:
            return _lib.STRUCTS[base]      # by value (none so far)
    if stars == 1:
        if base == "char":
            return ctypes.c_char_p
        if base == "void" or base in opaque:
            return ctypes.c_void_p
        if base in SCALARS:
            return POINTER(SCALARS[base])
        if base in _lib.STRUCTS:
            return POINTER(_lib.STRUCTS[base])
    if stars == 2:
        if base in opaque or base == "void":
            return POINTER(ctypes.c_void_p)
        if base == "char":
            return POINTER(ctypes.c_char_p)
        if base in SCALARS:
            return POINTER(POINTER(SCALARS[base]))
        if base in _lib.STRUCTS:
            return POINTER(POINTER(_lib.STRUCTS[base]))
    raise AssertionError("no ctypes mapping for C type %r: extend "
                         "expected_ctype() and _lib.py" % ctype_text)


def test_header_parses_to_something():
    # The parser must see the core API; a regex regression would make the
    # completeness tests below vacuous.
    f = header.functions()
    assert len(f) >= 40
    for name in ("ws_step", "ws_sim_create", "ws_wind_create_constant",
                 "ws_strerror", "ws_shear_terms_at"):
        assert name in f


def test_every_header_function_has_a_binding():
    declared = set(header.functions())
    bound = set(_lib.FUNCTIONS)
    assert sorted(declared - bound) == [], "header functions without a " \
        "binding in _lib.FUNCTIONS"
    assert sorted(bound - declared) == [], "bindings for functions the " \
        "header does not declare"


@pytest.mark.parametrize("name", sorted(header.functions()))
def test_binding_types_match_prototype(name):
    ret, params = header.functions()[name]
    restype, argtypes = _lib.FUNCTIONS[name]
    assert restype is expected_ctype(ret), "%s return type %s" % (name, ret)
    assert len(argtypes) == len(params), "%s takes %d parameters" % (
        name, len(params))
    for k, ((ptype, pname), got) in enumerate(zip(params, argtypes)):
        exp = expected_ctype(ptype)
        assert got is exp, "%s parameter %d (%s %s): bound %r, header " \
            "maps to %r" % (name, k, ptype, pname, got, exp)


def test_core_functions_are_exported(L):
    # Functions outside the per-helper sections belong to the core and
    # must all be in the library ("the symbol set is the same in every
    # build").  Section functions may lag their declarations on a branch;
    # they are reported, and their tests skip.
    sec_text = "".join(header.sections().values())
    in_sections = set(header.functions(sec_text))
    core = set(header.functions()) - in_sections
    missing_core = sorted(n for n in core if n in L.missing)
    assert missing_core == []
    missing_sec = sorted(n for n in in_sections if n in L.missing)
    if missing_sec:
        pytest.skip("section functions declared but not exported yet: " +
                    ", ".join(missing_sec))


def _same_ctype(a, b):
    if a is b:
        return True
    if hasattr(a, "_length_") and hasattr(b, "_length_"):
        return a._length_ == b._length_ and _same_ctype(a._type_, b._type_)
    return False


@pytest.mark.parametrize("sname", sorted(header.structs()))
def test_struct_mirror_fields_match_header(sname):
    assert sname in _lib.STRUCTS, "no ctypes mirror for %s" % sname
    macros = header.macros()
    hdr = header.structs()[sname]
    mirror = _lib.STRUCTS[sname]._fields_
    assert [f[1] for f in hdr] == [f[0] for f in mirror], sname
    for (ftype, fname, dims), (mname, mtype) in zip(hdr, mirror):
        exp = expected_ctype(ftype)
        for d in reversed(dims):
            exp = exp * (int(d) if d.isdigit() else macros[d])
        assert _same_ctype(mtype, exp), "%s.%s: mirror %r, header %s%s" % (
            sname, fname, mtype, ftype, "".join("[%s]" % d for d in dims))


def test_no_mirror_without_header_struct():
    assert sorted(set(_lib.STRUCTS) - set(header.structs())) == []


def test_status_list_matches_header():
    hdr = header.status_list()
    assert {n: v for n, v, _ in hdr} == _lib.STATUS


def test_strerror_texts_match_header(L):
    for name, value, text in header.status_list():
        assert L.ws_strerror(value).decode() == text, name
    assert L.ws_strerror(-9999).decode() == "unknown status"


def test_enum_constants_match_header():
    hdr = header.enums()
    hdr.update(header.macros())
    hdr.update({n: v for n, v, _ in header.status_list()})
    defined = {n: getattr(_lib, n) for n in dir(_lib)
               if n.startswith("WS_") and isinstance(getattr(_lib, n), int)}
    unknown = sorted(n for n in defined if n not in hdr)
    assert unknown == [], "constants in _lib the header does not define"
    wrong = {n: (v, hdr[n]) for n, v in defined.items() if hdr[n] != v}
    assert wrong == {}
    # and every header enum constant is mirrored
    assert sorted(n for n in hdr if n not in defined and
                  not n.startswith("WS_VERSION")) == []


def test_units_table_covers_enum():
    hdr = {n: v for n, v in header.enums().items()
           if n.startswith("WS_UNIT_")}
    assert sorted(_lib.UNITS.values()) == sorted(hdr.values())
