"""Shared pieces of the windshear package: errors, units, numpy and
ctypes helpers, the state vector, controls, aircraft and configuration,
and the handle base class."""
import ctypes
import os
import threading

import numpy as np

from . import _lib
from ._lib import (STATUS, STATUS_NAME, STATE_NAMES, WS_NSTATE, UNITS,
                   ws_state, ws_controls, ws_error, check_int)


__version__ = "0.2.5"   # = WS_VERSION_STRING of the header it binds

STATE_INDEX = {n: i for i, n in enumerate(STATE_NAMES)}
NSTATE_ALL = WS_NSTATE + 1  # with time


def _L():
    return _lib.lib()


class WindshearError(Exception):
    """A libwindshear call failed.

    code     the ws_status value (negative)
    name     its enum name, e.g. "WS_E_RANGE"
    message  the library's detail message (or ws_strerror text)
    """

    def __init__(self, code, message=None, func=None):
        self.code = int(code)
        self.name = STATUS_NAME.get(self.code, "WS_E_?%d" % self.code)
        self.message = message or strerror(self.code)
        self.func = func
        where = "%s: " % func if func else ""
        super().__init__("%s%s (%s, %d)" % (where, self.message, self.name,
                                            self.code))

    def __reduce__(self):
        # pickled with its own arguments and attributes (a
        # ProcessPoolExecutor worker's error reaches the parent as itself,
        # .trajectory included, not as BrokenProcessPool)
        return (type(self), (self.code, self.message, self.func),
                self.__dict__)


def _i32(v, what):
    """An int32_t argument: integral and in range, else TypeError or
    ValueError (ctypes would wrap 2**32 + 1 to 1, int() cut 1.9 to 1)."""
    return check_int(v, what=what)


def _want(obj, cls, what, none_ok=True):
    """obj if it is a cls (or None when none_ok), else TypeError: a Grid
    passed where a Wind is wanted would reach the library as the wrong
    kind of object."""
    if obj is None and none_ok:
        return obj
    if not isinstance(obj, cls):
        raise TypeError("%s must be a %s%s, not %s" % (
            what, cls.__name__, " or None" if none_ok else "",
            type(obj).__name__))
    return obj


def _cstr(s, what):
    """A name for the library (str or bytes) as NUL-free bytes."""
    if isinstance(s, str):
        b = s.encode()
    elif isinstance(s, (bytes, bytearray)):
        b = bytes(s)
    else:
        raise TypeError("%s must be str or bytes, not %s" %
                        (what, type(s).__name__))
    if b"\0" in b:
        raise ValueError("%s contains a NUL character: %r" % (what, s))
    return b


def _cpath(p, what="path"):
    """A file path (str, bytes or os.PathLike) as NUL-free bytes in the
    file system's encoding (os.fsencode: any name the OS can hold)."""
    if p is None:
        raise TypeError("%s must be a path, not None" % what)
    try:
        b = os.fsencode(os.fspath(p))
    except TypeError:
        raise TypeError("%s must be str, bytes or os.PathLike, not %s" %
                        (what, type(p).__name__)) from None
    if b"\0" in b:
        raise ValueError("%s contains a NUL character: %r" % (what, p))
    return b


def _msg_from_err(err):
    m = err.message.decode("utf-8", "replace")
    return m or None


# A Python callback (wind field, force model) must not raise through C:
# its trampoline stores the exception here and returns failure.  The slot
# is per thread because ctypes runs a callback in the thread that made the
# C call and a Wind may be shared by sims in several threads.  Every
# wrapper of a C call that can run callbacks clears it first, and the
# exception is attached only when that call returns WS_E_CALLBACK, so it
# never becomes the cause of a later, unrelated error.
_callback = threading.local()


def _cb_clear():
    _callback.error = None


def _cb_store(what, exc):
    _callback.error = (what, exc)


def _cb_check_interrupt():
    """After a call that may absorb a callback's failure (a scenario
    that ends "failed", a per-point status of path_diagnostics): a Ctrl-C
    or sys.exit() a callback of this thread raised is raised now, as
    itself, whatever the call returned."""
    stored = getattr(_callback, "error", None)
    if stored is not None and not isinstance(stored[1], Exception):
        _callback.error = None
        raise stored[1]


def _raise_status(rc, message, func):
    """Raise WindshearError(rc, message, func); for WS_E_CALLBACK with the
    exception a Python callback of this thread left (its __cause__, its
    text after the library's message).  A KeyboardInterrupt or SystemExit
    a callback raised is raised as itself, whatever rc: the library has
    unwound cleanly, and a study loop's `except WindshearError` must not
    swallow Ctrl-C."""
    _cb_check_interrupt()
    stored = getattr(_callback, "error", None)
    _callback.error = None
    if rc == STATUS["WS_E_CALLBACK"] and stored is not None:
        what, e = stored
        raise WindshearError(rc, "%s (%s raised %s: %s)" % (
            message or strerror(rc), what, type(e).__name__, e), func) from e
    raise WindshearError(rc, message, func)


def _raise_err(rc, err, func):
    _raise_status(rc, _msg_from_err(err), func)


# NetCDF-C is not thread-safe (see the header) and ctypes releases the GIL
# during a call, so every NetCDF entry point of the package runs under
# this lock.  Hosts that call NetCDF themselves (e.g. netCDF4-python) from
# other threads can hold it too.
NETCDF_LOCK = threading.Lock()


def strerror(code):
    """Static English text of a status code."""
    return _L().ws_strerror(_i32(code, "status code")).decode()


def version():
    return _L().ws_version_string().decode()


def version_number():
    return int(_L().ws_version_number())


_FEATURES = {"cvode": _lib.WS_FEATURE_CVODE, "netcdf": _lib.WS_FEATURE_NETCDF,
             "avx2_grid": _lib.WS_FEATURE_AVX2_GRID,
             "avx2_turb": _lib.WS_FEATURE_AVX2_TURB}


def has_feature(name):
    """True if the build has 'cvode' or 'netcdf'; 'avx2_grid', 'avx2_turb':
    if that AVX2+FMA kernel runs on this CPU (results then agree with other
    machines' to rounding, not bit for bit); or an int feature id."""
    f = _FEATURES[name.lower()] if isinstance(name, str) \
        else _i32(name, "feature")
    return bool(_L().ws_has_feature(f))


def _unit(unit):
    if isinstance(unit, str):
        try:
            return UNITS[unit]
        except KeyError:
            raise ValueError("unknown unit %r (known: %s)" %
                             (unit, ", ".join(UNITS))) from None
    return _i32(unit, "unit")


def to_si(value, unit):
    """value in `unit` ('ft', 'kt', 'deg', ... see UNITS) to SI.

    Works on scalars and arrays.  The library's conversion is
    value * factor, so multiplying by ws_to_si(1, unit) is bit-identical.
    """
    f = _L().ws_to_si(1.0, _unit(unit))
    if np.isnan(f):
        raise ValueError("unit %r unknown to the library" % (unit,))
    out = np.asarray(value, dtype=float) * f
    return float(out) if out.ndim == 0 else out


def from_si(value_si, unit):
    """SI value to `unit` (the library divides by the same factor)."""
    f = _L().ws_to_si(1.0, _unit(unit))
    if np.isnan(f):
        raise ValueError("unit %r unknown to the library" % (unit,))
    out = np.asarray(value_si, dtype=float) / f
    return float(out) if out.ndim == 0 else out


def _dvec(values, n, what):
    a = np.ascontiguousarray(values, dtype=np.float64).reshape(-1)
    if a.size != n:
        raise ValueError("%s needs %d numbers, got %d" % (what, n, a.size))
    return (ctypes.c_double * n)(*a)


def _arr(carray):
    return np.array(carray[:], dtype=np.float64)


def struct_to_dict(s):
    """Recursively turn a ctypes Structure into a dict of floats, ints,
    numpy arrays (for fixed arrays) and nested dicts.  Pointers and
    reserved_ fields are left out."""
    out = {}
    for name, ctype in s._fields_:
        if name.endswith("reserved_"):
            continue
        v = getattr(s, name)
        if isinstance(v, ctypes.Structure):
            out[name] = struct_to_dict(v)
        elif isinstance(v, ctypes.Array):
            if ctype._type_ is ctypes.c_char:
                out[name] = v.value.decode("utf-8", "replace")
            else:
                out[name] = np.array(v[:])
        elif isinstance(v, bytes):
            out[name] = v.decode("utf-8", "replace")
        elif isinstance(v, (int, float)):
            out[name] = v
    return out


def _dtype(cstruct):
    """numpy dtype with ws_* struct layout (numpy reads ctypes structs,
    padding included; the library writes into arrays of it directly)."""
    dt = np.dtype(cstruct)
    if dt.itemsize != ctypes.sizeof(cstruct):
        raise TypeError("numpy dtype of %s has itemsize %d != sizeof %d" %
                        (cstruct.__name__, dt.itemsize,
                         ctypes.sizeof(cstruct)))
    return dt


def _mirror_of(obj):
    """The _lib mirror class an object's class derives from."""
    for c in type(obj).__mro__:
        if _lib.STRUCTS.get(c.__name__) is c:
            return c
    raise TypeError("%r is not a libwindshear struct" % type(obj))


def _scratch_call(obj, fname, *args):
    """Call fname(ptr, *args) where ptr points to a scratch buffer larger
    than obj's mirror, check the struct_size the library wrote, copy the
    result into obj.  If the library's struct grew (header newer than these
    mirrors) it then cannot write past obj: the mismatch is raised as
    WS_E_VERSION instead.  Returns the call's result."""
    size = ctypes.sizeof(obj)
    scratch = ctypes.create_string_buffer(size + 4096)
    rc = getattr(_L(), fname)(ctypes.cast(scratch,
                                          ctypes.POINTER(_mirror_of(obj))),
                              *args)
    if rc is None or rc >= 0:
        got = ctypes.c_uint32.from_buffer(scratch).value
        if got != size:
            raise WindshearError(STATUS["WS_E_VERSION"],
                                 "%s wrote struct_size %d but the Python "
                                 "mirror %s has %d bytes: bindings and "
                                 "library differ" % (fname, got,
                                                     type(obj).__name__,
                                                     size), fname)
        ctypes.memmove(ctypes.addressof(obj), scratch, size)
    return rc


def _safe_init(obj, init_name, *args):
    """A struct_size-writing *_init function through _scratch_call."""
    _scratch_call(obj, init_name, *args)
    return obj


def isa(alt_msl_m):
    """1976 US Standard Atmosphere at geometric altitude (m MSL).
    Returns (rho kg/m^3, T K, p Pa, a m/s)."""
    rho, T, p, a = (ctypes.c_double() for _ in range(4))
    rc = _L().ws_atmosphere_isa(float(alt_msl_m), ctypes.byref(rho),
                                ctypes.byref(T), ctypes.byref(p),
                                ctypes.byref(a))
    if rc < 0:
        raise WindshearError(rc, "altitude %g m outside the ISA range" %
                             alt_msl_m, "ws_atmosphere_isa")
    return rho.value, T.value, p.value, a.value


def dcm_body_from_ned(euler_rad):
    """L_BE (3x3): body components = L_BE @ earth components."""
    out = (ctypes.c_double * 9)()
    _L().ws_dcm_body_from_ned(_dvec(euler_rad, 3, "euler_rad"), out)
    return _arr(out).reshape(3, 3)


def make_state(t=0.0, vel=(0.0, 0.0, 0.0), omega=(0.0, 0.0, 0.0),
               euler=(0.0, 0.0, 0.0), pos=(0.0, 0.0, 0.0), thrust=0.0,
               thrust_rate=0.0):
    """A 15-vector in ws_state order from named parts (SI, F_B/F_E)."""
    x = np.empty(NSTATE_ALL)
    x[0] = t
    x[1:4] = vel
    x[4:7] = omega
    x[7:10] = euler
    x[10:13] = pos
    x[13] = thrust
    x[14] = thrust_rate
    return x


def state_dict(x):
    """Named view of a 15-vector (or of an (n, 15) history: columns)."""
    x = np.asarray(x, dtype=float)
    return {n: x[..., i] for i, n in enumerate(STATE_NAMES)}


def _to_cstate(x):
    if isinstance(x, ws_state):
        return x
    a = np.ascontiguousarray(x, dtype=np.float64).reshape(-1)
    if a.size != NSTATE_ALL:
        raise ValueError("a state has %d numbers (t + %d), got %d" %
                         (NSTATE_ALL, WS_NSTATE, a.size))
    s = ws_state()
    ctypes.memmove(ctypes.byref(s), a.ctypes.data, ctypes.sizeof(s))
    return s


def _from_cstate(s):
    return np.frombuffer(bytes(s), dtype=np.float64).copy()


class Controls(ws_controls):
    """ws_controls with keyword construction:
    Controls(elevator_rad=0, aileron_rad=0, rudder_rad=0,
             stabilizer_rad=0, thrust_cmd=0)."""
    __slots__ = ()

    def __init__(self, elevator_rad=0.0, aileron_rad=0.0, rudder_rad=0.0,
                 stabilizer_rad=0.0, thrust_cmd=0.0):
        super().__init__(elevator_rad, aileron_rad, rudder_rad,
                         stabilizer_rad, thrust_cmd)

    def __repr__(self):
        return "Controls(%s)" % ", ".join(
            "%s=%g" % (n, getattr(self, n)) for n, _ in self._fields_)


def _to_ccontrols(u):
    if u is None:
        return ws_controls()
    if isinstance(u, ws_controls):
        return u
    if isinstance(u, dict):
        return Controls(**u)
    a = np.asarray(u, dtype=float).reshape(-1)
    if a.size != 5:
        raise ValueError("controls need 5 numbers (de, da, dr, iT, "
                         "thrust_cmd), got %d" % a.size)
    return Controls(*a)


class Aircraft(_lib.ws_aircraft):
    """ws_aircraft (SI) with helpers.  Fields as in the header:
    ac.mass_kg, ac.aero.CLa, ..."""
    __slots__ = ()

    @classmethod
    def generic(cls):
        """The library's generic test transport (ws_aircraft_generic)."""
        ac = cls()
        _L().ws_aircraft_generic(ac)
        return ac

    @classmethod
    def _filled(cls, fname, *args):
        ac = cls()
        err = ws_error()
        rc = getattr(_L(), fname)(*args, ac, ctypes.byref(err))
        if rc < 0:
            _raise_err(rc, err, fname)
        return ac

    @classmethod
    def builtin(cls, name):
        """A bundled aircraft: "PA", "PA-TO", "EJ", "STOL"."""
        return cls._filled("ws_aircraft_builtin", _cstr(name, "aircraft name"))

    @classmethod
    def load(cls, path):
        """An aircraft file (doc/aircraft-format.md)."""
        return cls._filled("ws_aircraft_load", _cpath(path))

    @classmethod
    def parse(cls, text):
        """Aircraft-file text (str or bytes)."""
        b = text.encode() if isinstance(text, str) else bytes(text)
        return cls._filled("ws_aircraft_parse", b, len(b))

    def trim(self, config=None, **spec):
        """ws_trim for this aircraft; see windshear.trim."""
        from .sim import trim   # sim imports this module
        return trim(self, config, **spec)

    def check(self):
        """Raise WindshearError if ws_aircraft_check rejects it."""
        err = ws_error()
        rc = _L().ws_aircraft_check(self, ctypes.byref(err))
        if rc < 0:
            _raise_err(rc, err, "ws_aircraft_check")
        return self

    def text(self):
        """The aircraft as aircraft-file text (ws_aircraft_format: every
        key, SI units, 17 digits; Aircraft.parse gives it back bit for
        bit)."""
        err = ws_error()
        n = ctypes.c_size_t(0)
        rc = _L().ws_aircraft_format(self, None, 0, ctypes.byref(n),
                                     ctypes.byref(err))
        if rc < 0:
            _raise_err(rc, err, "ws_aircraft_format")
        buf = ctypes.create_string_buffer(n.value + 1)
        rc = _L().ws_aircraft_format(self, buf, n.value + 1, ctypes.byref(n),
                                     ctypes.byref(err))
        if rc < 0:
            _raise_err(rc, err, "ws_aircraft_format")
        return buf.value.decode()

    def save(self, path):
        """Write an aircraft file atomically (ws_aircraft_save)."""
        err = ws_error()
        rc = _L().ws_aircraft_save(self, _cpath(path), ctypes.byref(err))
        if rc < 0:
            _raise_err(rc, err, "ws_aircraft_save")
        return self

    def copy(self):
        c = type(self)()
        ctypes.memmove(ctypes.addressof(c), ctypes.addressof(self),
                       ctypes.sizeof(c))
        return c

    def to_dict(self):
        return struct_to_dict(self)

    def __repr__(self):
        return "Aircraft(%r, mass_kg=%g)" % (
            self.name.decode("utf-8", "replace"), self.mass_kg)


class Config(_lib.ws_sim_config):
    """ws_sim_config initialised by ws_sim_config_init.

    Config(case='B', max_substep_s=0.01, ...): the case preset (Table 5.3)
    is applied first, then the keyword fields."""
    __slots__ = ()

    def __init__(self, case=None, **fields):
        super().__init__()
        _safe_init(self, "ws_sim_config_init")
        if case is not None:
            self.set_case(case)
        for k, v in fields.items():
            if k not in dict(self._fields_):
                raise AttributeError("ws_sim_config has no field %r" % k)
            setattr(self, k, v)

    def set_case(self, case):
        c = _cstr(case, "model case") \
            if isinstance(case, (str, bytes, bytearray)) \
            else bytes([check_int(case, 0, 255, "model case")])
        if len(c) != 1:
            raise ValueError("model case is one letter 'A'..'E'")
        rc = _L().ws_sim_config_case(self, c)
        if rc < 0:
            raise WindshearError(rc, "model case %r is not one of A-E" %
                                 case, "ws_sim_config_case")
        return self

    def to_dict(self):
        return struct_to_dict(self)


# Handle bookkeeping is shared between threads (one Wind under sims in
# several threads; __del__ runs in whichever thread collects), and __del__
# may run while this thread already holds the lock: hence an RLock.
_HANDLES = threading.RLock()


class _Handle:
    """Owns one library handle.

    close() (or the end of a `with` block, or GC) makes the Python object
    unusable at once.  The library object is freed then too, unless other
    live handles still borrow it (a Sim or Scenario its Wind, a grid wind
    its Grid, a sum its parts): then it is freed when the last of them is,
    so closing early can never leave the library a dangling pointer."""

    _free_name = None

    def __init__(self, ptr=None, borrows=()):
        self._ptr = None       # the library object, until it is freed
        self._open = True      # False after close(): Python refuses it
        self._users = 0        # live handles whose objects borrow this one
        self._borrowed = []    # the handles this one's object borrows
        if ptr:
            self._own(ptr, borrows)

    def _own(self, ptr, borrows=()):
        """Take ownership of ptr, a library object that borrows the
        library objects of the handles in borrows."""
        with _HANDLES:
            self._ptr = ptr
            self._borrow(borrows)

    def _borrow(self, handles):
        with _HANDLES:
            for h in handles:
                h._users += 1
                self._borrowed.append(h)

    def _unborrow(self, handles):
        with _HANDLES:
            for h in handles:
                self._borrowed.remove(h)
                h._users -= 1
                if not h._open and h._users == 0:
                    h._free()

    def _free(self):
        # With _HANDLES held.  This object first, then what it borrowed.
        p, self._ptr = self._ptr, None
        if p and self._free_name:
            getattr(_L(), self._free_name)(p)
        self._unborrow(list(self._borrowed))

    def _closed_message(self):
        return "%s is closed" % type(self).__name__

    @property
    def handle(self):
        if not self._open or self._ptr is None:
            raise ValueError(self._closed_message())
        return self._ptr

    @property
    def _cptr(self):
        """The library pointer for a handle that borrows this one: valid
        as long as that borrower lives, even after close() here."""
        if self._ptr is None:
            raise ValueError(self._closed_message())
        return self._ptr

    @property
    def closed(self):
        return not self._open

    def close(self):
        """Refuse further use; free the library object now, or when the
        last handle that borrows it is freed."""
        with _HANDLES:
            if not getattr(self, "_open", False):
                return
            self._open = False
            if self._users == 0:
                self._free()

    def __del__(self):
        try:
            self.close()
        except Exception:
            pass

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    # A copy would be a second owner of the same library object (a double
    # free, or a use after free once one copy is closed): refused.  Share
    # the object itself, or build another.
    def __copy__(self):
        raise TypeError("%s cannot be copied: share it, or create another"
                        % type(self).__name__)

    def __deepcopy__(self, memo):
        self.__copy__()

    def __reduce_ex__(self, protocol):
        raise TypeError("%s cannot be pickled: it owns a library object; "
                        "rebuild it in the other process" %
                        type(self).__name__)


class _pin:
    """with _pin(h) as p, or with _pin(a, b, ...) as (pa, pb, ...): the
    library pointers of the handles (None for a None handle), valid to the
    end of the block even if another thread closes a handle meanwhile.  A
    call in flight counts as one more borrower, so close() defers the free
    to the block's end, as it does for a borrowing handle; a handle
    already closed raises ValueError before anything is pinned.  Every
    call that passes a handle's pointer to the library runs inside one.

    borrowed=(...): handles the call reaches through the pinned ones (a
    sim's wind), pinned too but allowed to be closed from Python already:
    a sim flies on after its Wind was closed, and set_wind plus close()
    from a callback inside the call must not free the wind under it."""

    __slots__ = ("_all", "_borrowed")

    def __init__(self, *handles, borrowed=(), kind=None):
        # kind: the class the first handle must be (a method's self: an
        # unbound call such as Wind.time_shift(grid, 5.0) would hand the
        # library a grid as a wind)
        if kind is not None and not isinstance(handles[0], kind):
            raise TypeError("%s method called on a %s" %
                            (kind.__name__, type(handles[0]).__name__))
        self._all = handles
        self._borrowed = borrowed

    # Written for speed (a Sim.step is about 2 us of Python in all): no
    # generators, one lock round trip each way.
    def __enter__(self):
        hs = self._all
        with _HANDLES:
            for h in hs:
                if h is not None and (not h._open or h._ptr is None):
                    raise ValueError(h._closed_message())
            for h in hs:
                if h is not None:
                    h._users += 1
            for h in self._borrowed:   # alive while the pinned ones are
                if h is not None:
                    h._users += 1
        if len(hs) == 1:
            h = hs[0]
            return None if h is None else h._ptr
        return tuple([None if h is None else h._ptr for h in hs])

    def __exit__(self, et, ev, tb):
        with _HANDLES:
            for h in self._all + tuple(self._borrowed):
                if h is not None:
                    h._users -= 1
                    if h._users == 0 and not h._open:
                        h._free()
        return False


GRID_VARS = {"u": _lib.WS_VAR_U, "v": _lib.WS_VAR_V, "w": _lib.WS_VAR_W,
             "dbz": _lib.WS_VAR_DBZ}


INTERP = {"trilinear": _lib.WS_INTERP_TRILINEAR,
          "tricubic": _lib.WS_INTERP_TRICUBIC}


OUTSIDE = {"error": _lib.WS_OUTSIDE_ERROR, "clamp": _lib.WS_OUTSIDE_CLAMP,
           "ambient": _lib.WS_OUTSIDE_AMBIENT}


STORAGE = {"f32": _lib.WS_STORE_F32, "q16": _lib.WS_STORE_Q16}


def _enum(table, v, what):
    if isinstance(v, str):
        try:
            return table[v.lower()]
        except KeyError:
            raise ValueError("unknown %s %r (known: %s)" %
                             (what, v, ", ".join(table))) from None
    return _i32(v, what)


def _struct_init(obj, init_name, *args):
    getattr(_L(), init_name)(obj, *args)
    return obj


def _set_fields(obj, fields, what):
    names = dict(obj._fields_)
    for k, v in fields.items():
        if k not in names:
            raise AttributeError("%s has no field %r" % (what, k))
        cur = getattr(obj, k)
        if isinstance(cur, ctypes.Array):
            cur[:] = [float(x) for x in v]
        else:
            setattr(obj, k, v)
