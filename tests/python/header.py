"""A small parser for include/windshear.h, enough to check the ctypes
bindings against the header text: WS_API prototypes, struct bodies, enums
and the status list.  It relies on the header's plain style (one
declaration per statement, no nested function-pointer parameters: those
go through typedefs such as ws_wind_fn)."""
import os
import re

REPO = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", ".."))
HEADER = os.path.join(REPO, "include", "windshear.h")


def _strip(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    text = re.sub(r"//[^\n]*", " ", text)
    # drop preprocessor lines (with continuations)
    text = re.sub(r"^\s*#(?:[^\n]*\\\n)*[^\n]*", " ", text, flags=re.M)
    return text


def source():
    with open(HEADER) as f:
        return f.read()


def code():
    return _strip(source())


def sections():
    """{section name: text between its BEGIN/END markers}."""
    out = {}
    for m in re.finditer(r"==== BEGIN (\S+) SECTION(.*?)==== END \1 SECTION",
                         source(), flags=re.S):
        out[m.group(1)] = m.group(2)
    return out


def _norm_type(t):
    t = re.sub(r"\s+", " ", t).strip()
    t = re.sub(r"\s*\*\s*", "*", t)
    return t


def parse_param(p):
    """'const double pos_ned_m[3]' -> ('const double*', 'pos_ned_m')."""
    p = p.strip()
    if p == "void" or not p:
        return None
    m = re.match(r"(.*?)(\w+)\s*((?:\[[^\]]*\])*)$", p, flags=re.S)
    typ, name, arr = m.group(1), m.group(2), m.group(3)
    typ = _norm_type(typ)
    if arr:  # array parameter decays to a pointer
        typ = typ + "*"
    return typ, name


def functions(text=None):
    """{name: (return type, [(param type, param name), ...])}."""
    text = _strip(text) if text is not None else code()
    out = {}
    for m in re.finditer(r"WS_API\s+([^;(]*?)\b(ws_\w+)\s*\(([^)]*)\)\s*;",
                         text, flags=re.S):
        ret = _norm_type(m.group(1))
        params = [parse_param(p) for p in m.group(3).split(",")]
        out[m.group(2)] = (ret, [p for p in params if p is not None])
    return out


def structs():
    """{name: [(field type, field name, array dims tuple), ...]} for every
    `typedef struct NAME { ... } NAME;` in the header."""
    out = {}
    for m in re.finditer(r"typedef\s+struct\s+(\w+)\s*\{(.*?)\}\s*(\w+)\s*;",
                         code(), flags=re.S):
        fields = []
        for decl in m.group(2).split(";"):
            decl = " ".join(decl.split())
            if not decl:
                continue
            mt = re.match(r"((?:const\s+)?(?:struct\s+)?\w+(?:\s+\w+)*?)\s+"
                          r"([*\w\[\], ]+)$", decl)
            base = mt.group(1)
            for d in mt.group(2).split(","):
                d = d.strip()
                md = re.match(r"(\**)\s*(\w+)((?:\[\w+\])*)$", d)
                stars, name, dims = md.groups()
                dims = tuple(re.findall(r"\[(\w+)\]", dims))
                fields.append((_norm_type(base + stars), name, dims))
        out[m.group(1)] = fields
    return out


def opaque_types():
    """Names declared `typedef struct X X;` without a body."""
    return set(re.findall(r"typedef\s+struct\s+(\w+)\s+\1\s*;", code()))


def callback_typedefs():
    return set(re.findall(r"typedef\s+[^;]*?\(\s*\*\s*(\w+)\s*\)", code()))


def status_list():
    """[(name, value, text)] from WS_STATUS_LIST."""
    src = source()
    m = re.search(r"#define WS_STATUS_LIST\(X\)(.*?)\n\s*\n", src, flags=re.S)
    return [(n, int(v), t) for n, v, t in re.findall(
        r"X\((\w+),\s*(-?\d+),\s*\"([^\"]*)\"\)", m.group(1))]


def enums():
    """{constant name: value} for every enum with explicit or implicit
    values in the header (skips the X-macro status enum)."""
    out = {}
    for m in re.finditer(r"\benum\s*\w*\s*\{([^}]*)\}", code()):
        body = m.group(1)
        if "WS_STATUS_ENUM_" in body or "WS_STATUS_LIST" in body:
            continue
        val = -1
        for item in body.split(","):
            item = item.strip()
            if not item:
                continue
            if "=" in item:
                name, expr = (s.strip() for s in item.split("=", 1))
                try:
                    val = int(eval(expr, {}, dict(out)))  # small int exprs
                except Exception:
                    continue
            else:
                name = item
                val += 1
            out[name] = val
    return out


def macros():
    """{name: int} for simple integer #defines."""
    pat = r"^#define\s+(WS_\w+)\s+(-?\d+)\s*(?:/\*.*?\*/)?\s*$"
    return {n: int(v) for n, v in re.findall(pat, source(), flags=re.M)}
