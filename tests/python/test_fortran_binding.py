"""The Fortran module bindings/fortran/windshear.f90 against the header
text, as test_bindings.py does for the ctypes layer (no Fortran compiler
needed; tests/fortran/ checks the compiled layout when gfortran is there):
every bind(C) type mirrors its header struct field by field (same names,
order, interoperable types and array sizes), every bind(C) interface has
the header prototype's name, return type and parameters (names, order,
value/reference and type), the callback interfaces match their typedefs,
every WS_* constant has the header's value, and the calls a host needs
are all bound."""
import os
import re

import pytest

import header

F90 = os.path.join(header.REPO, "bindings", "fortran", "windshear.f90")

# What the module must cover (doc/fortran.md).
REQUIRED_TYPES = {
    "ws_state", "ws_controls", "ws_sim_config", "ws_error", "ws_aircraft",
    "ws_aero_coeffs", "ws_grid_wind_opts", "ws_wind_sample", "ws_air_data",
    "ws_force_in", "ws_force_out", "ws_shear_terms", "ws_turb_mil_scales",
    "ws_turb_params", "ws_turb_info", "ws_turb_field_params",
    "ws_turb_field_info"}
REQUIRED_FUNCS = {
    "ws_version_string", "ws_version_number", "ws_strerror",
    "ws_sim_config_init", "ws_sim_config_case", "ws_aircraft_builtin",
    "ws_aircraft_generic", "ws_aircraft_load", "ws_sim_create",
    "ws_sim_free", "ws_sim_set_state", "ws_sim_get_state", "ws_step",
    "ws_sim_errmsg", "ws_derivatives", "ws_shear_terms_at",
    "ws_wind_create_constant", "ws_wind_create_callback", "ws_wind_free",
    "ws_grid_load", "ws_grid_free", "ws_grid_wind_opts_init",
    "ws_wind_create_grid", "ws_wind_sample_at", "ws_sim_set_force_model",
    "ws_wind_create_sum", "ws_wind_sample_mean_at", "ws_turb_w20_mps",
    "ws_turb_mil_low_altitude", "ws_turb_mil_scales_at",
    "ws_turb_params_init", "ws_wind_create_turb_mil", "ws_turb_get_info",
    "ws_turb_gusts_at", "ws_turb_field_params_init", "ws_turb_field_preset",
    "ws_wind_create_turb_field", "ws_turb_field_get_info",
    "ws_aircraft_parse", "ws_aircraft_format", "ws_aircraft_save"}

SCALAR = {"int32_t": "integer(c_int32_t)", "ws_status": "integer(c_int32_t)",
          "uint32_t": "integer(c_int32_t)",   # struct_size: same size
          "uint64_t": "integer(c_int64_t)",   # seed: same size and bits
          "size_t": "integer(c_size_t)",
          "double": "real(c_double)", "int": "integer(c_int)",
          "char": "character(kind=c_char)"}


# ---------------------------------------------------------------- parsing
def _logical_lines():
    """Statements of the module: comments dropped, '&' continuations
    joined, lower-cased outside string literals."""
    out, cur = [], ""
    with open(F90) as f:
        for raw in f:
            line, quote = "", None
            for ch in raw.rstrip("\n"):
                if quote:
                    line += ch
                    quote = None if ch == quote else quote
                elif ch in "\"'":
                    line += ch
                    quote = ch
                elif ch == "!":
                    break
                else:
                    line += ch.lower()
            line = line.strip()
            if not line:
                continue
            if line.startswith("&"):
                line = line[1:].lstrip()
            if line.endswith("&"):
                cur += line[:-1] + " "
                continue
            out.append(cur + line)
            cur = ""
    return out


def _split_top(text):
    """Split at commas not inside parentheses or brackets."""
    parts, depth, cur = [], 0, ""
    for ch in text:
        if ch in "([":
            depth += 1
        elif ch in ")]":
            depth -= 1
        if ch == "," and depth == 0:
            parts.append(cur.strip())
            cur = ""
        else:
            cur += ch
    if cur.strip():
        parts.append(cur.strip())
    return parts


DECL = re.compile(r"^(integer(?:\([\w]+\))?|real\([\w]+\)|character\([^)]*\)|"
                  r"type\(\w+\))\s*((?:,[^:]*)?)::\s*(.*)$")


def _decl(line):
    """'real(c_double), intent(in) :: a(3), b' ->
    (typespec, {attrs}, [(name, dims or None, init or None)])"""
    m = DECL.match(line)
    if not m:
        return None
    attrs = {a.strip() for a in _split_top(m.group(2).lstrip(","))
             if a.strip()}
    ents = []
    for ent in _split_top(m.group(3)):
        init = None
        if "=" in ent:
            ent, init = (s.strip() for s in ent.split("=", 1))
        me = re.match(r"(\w+)\s*(?:\((.*)\))?$", ent)
        ents.append((me.group(1), me.group(2), init))
    return m.group(1).replace(" ", ""), attrs, ents


def parse():
    lines = _logical_lines()
    params, types, procs = {}, {}, {}
    cur_type = cur_proc = None
    for line in lines:
        if cur_type is not None:
            if line.startswith("end type"):
                cur_type = None
                continue
            d = _decl(line)
            assert d, "unparsed component line: %r" % line
            for name, dims, _ in d[2]:
                types[cur_type].append((d[0], name, dims))
            continue
        if cur_proc is not None:
            if re.match(r"end\s*(function|subroutine)", line):
                cur_proc = None
                continue
            d = _decl(line)
            if d:
                for name, dims, _ in d[2]:
                    procs[cur_proc]["decl"][name] = (d[0], d[1], dims)
            continue
        m = re.match(r"type\s*,\s*bind\(c\)\s*::\s*(\w+)$", line)
        if m:
            cur_type = m.group(1)
            types[cur_type] = []
            continue
        m = re.match(r"(function|subroutine)\s+(\w+)\s*\(([^)]*)\)\s*"
                     r"(?:result\((\w+)\))?\s*(bind\(c(?:\s*,\s*name\s*=\s*"
                     r"\"(\w+)\")?\))?$", line)
        if m:
            kind, name, args, res, bind, cname = m.groups()
            if bind:   # interface bodies and bind(C) callbacks only
                cur_proc = name
                procs[name] = {
                    "kind": kind, "cname": cname,
                    "args": [a.strip() for a in args.split(",") if a.strip()],
                    "result": res, "decl": {}}
            continue
        d = _decl(line)
        if d and "parameter" in d[1]:
            for name, _, init in d[2]:
                params[name] = init
    return params, types, procs


PARAMS, TYPES, PROCS = parse()


def _int_param(name):
    return int(PARAMS[name.lower()])


def _c_dims(dims):
    n = 1
    macros = header.macros()
    for d in dims:
        n *= int(d) if d.isdigit() else macros[d]
    return n


def _f_dims(dims):
    if dims is None:
        return 1
    n = 1
    for d in dims.split(","):
        d = d.strip()
        n *= int(d) if d.isdigit() else _int_param(d)
    return n


def _base(ctype):
    t = " ".join(w for w in ctype.replace("*", " * ").split()
                 if w not in ("const", "struct"))
    return t.replace("*", "").strip(), t.count("*")


# ------------------------------------------------------------------ tests
def test_module_parsed():
    assert REQUIRED_TYPES <= set(TYPES), sorted(REQUIRED_TYPES - set(TYPES))
    bound = {p["cname"] for p in PROCS.values() if p["cname"]}
    assert REQUIRED_FUNCS <= bound, sorted(REQUIRED_FUNCS - bound)


@pytest.mark.parametrize("name", sorted(TYPES))
def test_type_mirrors_header_struct(name):
    structs = header.structs()
    assert name in structs, "%s is not a header struct" % name
    c_fields = structs[name]
    f_fields = TYPES[name]
    assert [f[1] for f in f_fields] == [c[1].lower() for c in c_fields], \
        "field names/order differ from the header"
    for (ftype, fname, fdims), (ctype, cname, cdims) in zip(f_fields,
                                                          c_fields):
        base, stars = _base(ctype)
        if stars:
            want = "type(c_ptr)"
        elif base in SCALAR:
            want = SCALAR[base]
        else:
            want = "type(%s)" % base
        assert ftype == want, "%s.%s: %s, want %s" % (name, cname, ftype,
                                                     want)
        assert _f_dims(fdims) == _c_dims(cdims), \
            "%s.%s: %s elements, header %s" % (name, cname, fdims, cdims)


def _check_params(where, proc, cparams):
    assert proc["args"] == [n.lower() for _, n in cparams], \
        "%s: parameter names/order differ from the header" % where
    opaque = header.opaque_types()
    callbacks = header.callback_typedefs()
    structs = header.structs()
    for ctype, cname in cparams:
        ftype, attrs, dims = proc["decl"][cname.lower()]
        value = "value" in attrs
        intent = next((a for a in attrs if a.startswith("intent")), None)
        const = ctype.startswith("const")
        base, stars = _base(ctype)
        what = "%s(%s: %s)" % (where, cname, ctype)
        if stars == 0 and base in callbacks:
            ok = ftype == "type(c_funptr)" and value
        elif stars == 0:
            ok = ftype == SCALAR[base] and value and dims is None
        elif stars == 1 and (base in opaque or base == "void"):
            ok = ftype == "type(c_ptr)" and value
        elif stars == 2 and base in opaque and "const" in ctype.split("*")[1]:
            ok = (ftype == "type(c_ptr)" and not value and dims == "*"
                  and intent == "intent(in)")      # const ws_wind *const *
        elif stars == 2 and base in opaque:
            ok = (ftype == "type(c_ptr)" and not value and dims is None
                  and intent == "intent(out)")     # constructor handle
        elif stars == 1 and base == "char" and const:
            ok = (ftype == "character(kind=c_char)" and dims == "*"
                  and intent == "intent(in)")
        elif stars == 1 and base == "char":
            # a buffer C writes that may be NULL (ws_aircraft_format's
            # size query): c_loc of a target array, or c_null_ptr
            ok = ftype == "type(c_ptr)" and value
        elif stars == 1 and base in ("size_t", "int32_t"):
            ok = (ftype == SCALAR[base] and not value and dims is None
                  and (intent == "intent(in)") == const)
        elif stars == 1 and base == "double":
            ok = (ftype == "real(c_double)" and not value
                  and dims is not None
                  and (intent == "intent(in)") == const)
        elif stars == 1 and base in structs:
            ok = (ftype == "type(%s)" % base and not value and dims is None
                  and (intent == "intent(in)") == const)
        else:
            ok = False
        assert ok, "%s bound as %s %s %s" % (what, ftype, sorted(attrs),
                                             dims)


def _check_return(where, proc, cret):
    if cret == "void":
        assert proc["kind"] == "subroutine", where
        return
    assert proc["kind"] == "function", where
    ftype = proc["decl"][proc["result"] or ""][0]
    base, stars = _base(cret)
    want = "type(c_ptr)" if stars else SCALAR[base]
    assert ftype == want, "%s returns %s, want %s" % (where, ftype, want)


BOUND = sorted(n for n, p in PROCS.items() if p["cname"]
               and p["cname"] != "strlen")


@pytest.mark.parametrize("name", BOUND)
def test_interface_matches_prototype(name):
    proc = PROCS[name]
    funcs = header.functions()
    assert proc["cname"] in funcs, "%s is not a WS_API function" % \
        proc["cname"]
    assert name == proc["cname"], "Fortran name differs from the C name"
    cret, cparams = funcs[proc["cname"]]
    _check_return(name, proc, cret)
    _check_params(name, proc, cparams)


def _typedefs():
    out = {}
    for m in re.finditer(r"typedef\s+(\w+)\s*\(\s*\*\s*(\w+)\s*\)\s*"
                         r"\(([^)]*)\)\s*;", header.code(), flags=re.S):
        params = [header.parse_param(p) for p in m.group(3).split(",")]
        out[m.group(2)] = (m.group(1), [p for p in params if p])
    return out


@pytest.mark.parametrize("name", ["ws_wind_fn", "ws_force_fn"])
def test_callback_interface_matches_typedef(name):
    cret, cparams = _typedefs()[name]
    proc = PROCS[name]
    _check_return(name, proc, cret)
    # by-reference arguments of a callback: C const -> intent(in), others
    # are what the callback fills (intent(out))
    _check_params(name, proc, cparams)


def test_constants_have_header_values():
    known = dict(header.enums())
    known.update({n: v for n, v, _ in header.status_list()})
    known.update(header.macros())
    for n, _, _ in header.status_list():
        assert n.lower() in PARAMS, "status %s missing" % n
    checked = 0
    for name, init in PARAMS.items():
        if not name.startswith("ws_") or name.startswith("ws_binding_"):
            continue
        upper = name.upper()
        assert upper in known, "%s is not a header constant" % upper
        assert int(init) == known[upper], "%s = %s, header %s" % (
            upper, init, known[upper])
        checked += 1
    assert checked > 40


def test_binding_version_is_the_header_version():
    m = header.macros()
    number = (m["WS_VERSION_MAJOR"] * 10000 + m["WS_VERSION_MINOR"] * 100
              + m["WS_VERSION_PATCH"])
    assert _int_param("WS_BINDING_VERSION_NUMBER") == number
    vs = re.search(r'#define WS_VERSION_STRING "([^"]*)"', header.source())
    assert PARAMS["ws_binding_version_string"] == '"%s"' % vs.group(1)
