"""libwindshear from Python: a ctypes layer with numpy arrays in and out.

    import windshear as ws
    wind = ws.Wind.constant([5.0, 0.0, 0.0])      # F_E (NED), m/s
    sim = ws.Sim(ws.Aircraft.generic(), wind)
    sim.set_state(ws.make_state(vel=(70, 0, 4), euler=(0, 0.05, 0),
                                pos=(0, 0, -300), thrust=6e4))
    traj = sim.run(100, 0.05, ws.Controls(thrust_cmd=6e4))
    traj.x.shape, traj["x"], traj.air["alpha_rad"]

Units are SI and frames are those of include/windshear.h (F_E north-east-
down, F_B forward-right-down).  Every library error becomes a
WindshearError carrying the status code, its name and the library's
message (ws_error.message for constructors, ws_sim_errmsg for a sim).
The low-level mirrors and bindings are in windshear._lib.

States are float64 arrays of 15 numbers in ws_state's memory order:
t, u, v, w, p, q, r, phi, theta, psi, x, y, z, thrust, thrust_rate
(STATE_NAMES, STATE_INDEX).
"""
import ctypes
import weakref
from collections import namedtuple

import numpy as np

from . import _lib
from ._lib import (STATUS, STATUS_NAME, STATE_NAMES, WS_NSTATE, UNITS,
                   ws_state, ws_controls, ws_air_data, ws_wind_sample,
                   ws_shear_terms, ws_error)

__all__ = [
    "WindshearError", "version", "version_number", "strerror",
    "has_feature", "to_si", "from_si", "isa", "dcm_body_from_ned",
    "Wind", "WindSample", "Grid", "Aircraft", "Config", "Controls", "Sim",
    "Trajectory", "MicroburstCell", "jaws_snapshot_time",
    "jaws_ned_from_dissertation", "jaws_azimuth_from_theta", "jaws_path",
    "path_diagnostics", "builtin_force", "control_gains", "ControlInput",
    "Autopilot", "reference_rates", "outside_cone", "outcome_name",
    "severity_name", "severity_classify", "path_preset", "ScenarioSpec",
    "Scenario", "traj_column_names", "TrimResult", "trim", "linear_modes",
    "parallel_map", "sweep", "sweep_default_threads", "turb_w20", "turb_mil_low_altitude", "TurbParams",
    "TurbFieldParams",
    "make_state", "state_dict", "shear_terms", "STATE_NAMES",
    "STATE_INDEX", "STATUS", "UNITS", "struct_to_dict",
]

__version__ = "0.1.0"   # = WS_VERSION_STRING of the header it binds

STATE_INDEX = {n: i for i, n in enumerate(STATE_NAMES)}
NSTATE_ALL = WS_NSTATE + 1  # with time


def _L():
    return _lib.lib()


# ------------------------------------------------------------- errors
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


def _msg_from_err(err):
    m = err.message.decode("utf-8", "replace")
    return m or None


def _raise_err(rc, err, func):
    raise WindshearError(rc, _msg_from_err(err), func)


def strerror(code):
    """Static English text of a status code."""
    return _L().ws_strerror(int(code)).decode()


def version():
    return _L().ws_version_string().decode()


def version_number():
    return int(_L().ws_version_number())


_FEATURES = {"cvode": _lib.WS_FEATURE_CVODE, "netcdf": _lib.WS_FEATURE_NETCDF}


def has_feature(name):
    """True if the build has 'cvode' or 'netcdf' (or an int feature id)."""
    f = _FEATURES[name.lower()] if isinstance(name, str) else int(name)
    return bool(_L().ws_has_feature(f))


# -------------------------------------------------------------- units
def _unit(unit):
    if isinstance(unit, str):
        try:
            return UNITS[unit]
        except KeyError:
            raise ValueError("unknown unit %r (known: %s)" %
                             (unit, ", ".join(UNITS))) from None
    return int(unit)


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


# ------------------------------------------------------ small helpers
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


# -------------------------------------------------------------- state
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


# ------------------------------------------------------------- aircraft
class Aircraft(_lib.ws_aircraft):
    """ws_aircraft (SI) with helpers.  Fields as in the header:
    ac.mass_kg, ac.aero.CLa, ..."""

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
        return cls._filled("ws_aircraft_builtin", name.encode())

    @classmethod
    def load(cls, path):
        """An aircraft file (doc/aircraft-format.md)."""
        return cls._filled("ws_aircraft_load", str(path).encode())

    @classmethod
    def parse(cls, text):
        """Aircraft-file text (str or bytes)."""
        b = text.encode() if isinstance(text, str) else bytes(text)
        return cls._filled("ws_aircraft_parse", b, len(b))

    def trim(self, config=None, **spec):
        """ws_trim for this aircraft; see windshear.trim."""
        return trim(self, config, **spec)

    def check(self):
        """Raise WindshearError if ws_aircraft_check rejects it."""
        err = ws_error()
        rc = _L().ws_aircraft_check(self, ctypes.byref(err))
        if rc < 0:
            _raise_err(rc, err, "ws_aircraft_check")
        return self

    def copy(self):
        c = type(self)()
        ctypes.memmove(ctypes.addressof(c), ctypes.addressof(self),
                       ctypes.sizeof(c))
        return c

    def to_dict(self):
        return struct_to_dict(self)

    def __repr__(self):
        return "Aircraft(%r, mass_kg=%g)" % (self.name.decode(),
                                             self.mass_kg)


class Config(_lib.ws_sim_config):
    """ws_sim_config initialised by ws_sim_config_init.

    Config(case='B', max_substep_s=0.01, ...): the case preset (Table 5.3)
    is applied first, then the keyword fields."""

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
        c = case.encode() if isinstance(case, str) else bytes([case])
        if len(c) != 1:
            raise ValueError("model case is one letter 'A'..'E'")
        rc = _L().ws_sim_config_case(self, c)
        if rc < 0:
            raise WindshearError(rc, "model case %r is not one of A-E" %
                                 case, "ws_sim_config_case")
        return self

    def to_dict(self):
        return struct_to_dict(self)


# ---------------------------------------------------------------- winds
WindSample = namedtuple("WindSample", "wind grad dwdt")
WindSample.__doc__ = """wind (..., 3) F_E m/s; grad (..., 3, 3) with
grad[i, j] = dW_i/dX_j (1/s); dwdt (..., 3) partial dW/dt (m/s^2)."""


def _sample_to_tuple(s):
    return WindSample(_arr(s.wind_ned_mps), _arr(s.grad_ned_ps).reshape(3, 3),
                      _arr(s.dwdt_ned_mps2))


class _Handle:
    """Owns one library handle; frees it once (close() or GC)."""

    _free_name = None

    def __init__(self, ptr):
        self._ptr = ptr

    @property
    def handle(self):
        if self._ptr is None:
            raise ValueError("%s is closed" % type(self).__name__)
        return self._ptr

    def close(self):
        p, self._ptr = getattr(self, "_ptr", None), None
        if p:
            getattr(_L(), self._free_name)(p)

    def __del__(self):
        try:
            self.close()
        except Exception:
            pass

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


class Wind(_Handle):
    """A wind field (ws_wind).  Build with Wind.constant, Wind.callback,
    Wind.sum, Grid.wind, or the analytic constructors.  Objects the field
    borrows (grid, parts, the Python callback) are kept alive by it."""

    _free_name = "ws_wind_free"

    def __init__(self, ptr, keep=()):
        super().__init__(ptr)
        self._keep = list(keep)
        self._cb_error = None

    @staticmethod
    def _create(func_name, *args, keep=()):
        out = ctypes.c_void_p()
        err = ws_error()
        rc = getattr(_L(), func_name)(*args, ctypes.byref(out),
                                      ctypes.byref(err))
        if rc < 0:
            _raise_err(rc, err, func_name)
        return Wind(out.value, keep)

    @classmethod
    def constant(cls, wind_ned_mps):
        """Uniform steady wind, F_E (NED) m/s: W_ZE > 0 is a downdraft."""
        return cls._create("ws_wind_create_constant",
                           _dvec(wind_ned_mps, 3, "wind_ned_mps"))

    @classmethod
    def callback(cls, fn):
        """A field computed by fn(t_s, pos_ned_m) in Python.

        fn returns wind (3,), or (wind, grad) or (wind, grad, dwdt) with
        grad (3, 3) or (9,) row-major dW_i/dX_j; missing parts are zero.
        An exception in fn makes the library see a callback failure
        (WS_E_CALLBACK); the wrapper then re-raises the Python exception
        from the call that triggered it.
        """
        holder = {}

        def trampoline(user, t, pos, out):
            try:
                p = np.array(pos[:3])
                r = fn(t, p)
                if isinstance(r, tuple) and len(r) in (2, 3) and \
                        np.ndim(r[0]) == 1:
                    parts = list(r) + [None] * (3 - len(r))
                else:
                    parts = [r, None, None]
                w = np.asarray(parts[0], dtype=float).reshape(3)
                g = np.zeros(9) if parts[1] is None else \
                    np.asarray(parts[1], dtype=float).reshape(9)
                d = np.zeros(3) if parts[2] is None else \
                    np.asarray(parts[2], dtype=float).reshape(3)
                o = out[0]
                o.wind_ned_mps[:] = w.tolist()
                o.grad_ned_ps[:] = g.tolist()
                o.dwdt_ned_mps2[:] = d.tolist()
                return 0
            except BaseException as e:  # never unwind through C
                ref = holder.get("wind")
                w_obj = ref() if ref is not None else None
                if w_obj is not None:
                    w_obj._cb_error = e
                return 1

        cfn = _lib.ws_wind_fn(trampoline)
        w = cls._create("ws_wind_create_callback", cfn, None, keep=(cfn, fn))
        holder["wind"] = weakref.ref(w)   # no reference cycle
        return w

    @classmethod
    def sum(cls, *parts):
        """Superposition of fields (gradients and dW/dt add)."""
        if len(parts) == 1 and isinstance(parts[0], (list, tuple)):
            parts = tuple(parts[0])
        arr = (ctypes.c_void_p * len(parts))(*[p.handle for p in parts])
        return cls._create("ws_wind_create_sum", arr, len(parts),
                           keep=parts)

    @property
    def kind(self):
        return _L().ws_wind_kind(self.handle).decode()

    def _reraise_callback(self, rc, func):
        """Re-raise a Python exception captured in any callback field this
        wind reaches (itself or its parts)."""
        stack = [self]
        while stack:
            w = stack.pop()
            e, w._cb_error = w._cb_error, None
            if e is not None:
                raise WindshearError(rc, "Python wind callback raised %s: %s"
                                     % (type(e).__name__, e), func) from e
            stack.extend(k for k in w._keep if isinstance(k, Wind))

    def sample(self, t_s, pos_ned_m):
        """Sample at time t_s and F_E position(s).

        pos_ned_m (3,) gives a WindSample of (3,), (3, 3), (3,) arrays;
        (n, 3) positions (t_s scalar or (n,)) give (n, 3), (n, 3, 3), (n, 3).
        """
        pos = np.asarray(pos_ned_m, dtype=float)
        if pos.ndim == 1:
            return self._sample1(float(t_s), pos)
        pos = np.ascontiguousarray(pos, dtype=np.float64).reshape(-1, 3)
        n = pos.shape[0]
        ts = np.broadcast_to(np.asarray(t_s, dtype=float), (n,))
        out = np.empty(n, dtype=_dtype(ws_wind_sample))
        fn, h = _L().ws_wind_sample_at, self.handle
        PD = ctypes.POINTER(ctypes.c_double)
        pbase, obase = pos.ctypes.data, out.ctypes.data
        osz = ctypes.sizeof(ws_wind_sample)
        for k in range(n):
            # the library writes each sample straight into its row
            rc = fn(h, float(ts[k]), ctypes.cast(pbase + 24 * k, PD),
                    ws_wind_sample.from_address(obase + k * osz))
            if rc < 0:
                self._reraise_callback(rc, "ws_wind_sample_at")
                p = pos[k]
                raise WindshearError(rc, "%s at point %d: t = %g s, pos_ned"
                                     " = (%g, %g, %g) m" % (
                                         strerror(rc), k, ts[k], p[0], p[1],
                                         p[2]), "ws_wind_sample_at")
        return WindSample(out["wind_ned_mps"].copy(),
                          out["grad_ned_ps"].reshape(n, 3, 3).copy(),
                          out["dwdt_ned_mps2"].copy())

    def _sample1(self, t, p):
        s = ws_wind_sample()
        rc = _L().ws_wind_sample_at(self.handle, t, _dvec(p, 3, "pos_ned_m"),
                                    ctypes.byref(s))
        if rc < 0:
            self._reraise_callback(rc, "ws_wind_sample_at")
            raise WindshearError(rc, "%s at t = %g s, pos_ned = (%g, %g, %g)"
                                 " m" % (strerror(rc), t, p[0], p[1], p[2]),
                                 "ws_wind_sample_at")
        return _sample_to_tuple(s)

    def __repr__(self):
        return "Wind(%s)" % (self.kind if self._ptr else "closed")


def shear_terms(wind, t_s, pos_ned_m, vel_air_body_mps, euler_rad,
                omega_body_radps, config=None):
    """ws_shear_terms_at: the wind-shear terms for a host with its own
    equations.  Returns a dict of numpy arrays (field names of
    ws_shear_terms; 'wind' is a dict of the sample after the options)."""
    out = ws_shear_terms()
    whandle = wind.handle if wind is not None else None
    rc = _L().ws_shear_terms_at(
        whandle, config, float(t_s), _dvec(pos_ned_m, 3, "pos_ned_m"),
        _dvec(vel_air_body_mps, 3, "vel_air_body_mps"),
        _dvec(euler_rad, 3, "euler_rad"),
        _dvec(omega_body_radps, 3, "omega_body_radps"), ctypes.byref(out))
    if rc < 0:
        if wind is not None:
            wind._reraise_callback(rc, "ws_shear_terms_at")
        raise WindshearError(rc, None, "ws_shear_terms_at")
    d = struct_to_dict(out)
    g = d["wind"]["grad_ned_ps"]
    d["wind"]["grad_ned_ps"] = g.reshape(3, 3)
    return d


# ---------------------------------------------------------------- grid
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
    return int(v)


class Grid(_Handle):
    """A gridded wind (ws_grid): nt snapshots of u, v, w (+ dBZ) in the
    METEOROLOGICAL site frame (x east, y north, z up, w positive up).
    Arrays are (nz, ny, nx), x fastest, as the library stores them."""

    _free_name = "ws_grid_free"

    @staticmethod
    def _load(func, *args):
        out = ctypes.c_void_p()
        err = ws_error()
        rc = getattr(_L(), func)(*args, ctypes.byref(out), ctypes.byref(err))
        if rc < 0:
            _raise_err(rc, err, func)
        return Grid(out.value)

    @classmethod
    def load(cls, path):
        return cls._load("ws_grid_load", str(path).encode())

    @classmethod
    def load_buffer(cls, data):
        data = bytes(data)
        buf = ctypes.create_string_buffer(data, len(data))
        return cls._load("ws_grid_load_buffer", buf, len(data))

    @classmethod
    def join_time(cls, *parts):
        """One grid with the snapshots of parts (same lattice, increasing
        times), e.g. the four 5AU18xx files for time interpolation."""
        if len(parts) == 1 and isinstance(parts[0], (list, tuple)):
            parts = tuple(parts[0])
        arr = (ctypes.c_void_p * len(parts))(*[p.handle for p in parts])
        return cls._load("ws_grid_join_time", arr, len(parts))

    @classmethod
    def import_netcdf(cls, path):
        return cls._load("ws_grid_import_netcdf", str(path).encode())

    @classmethod
    def create(cls, shape, times_s, origin_m=(0, 0, 0),
               spacing_m=(1, 1, 1), has_reflectivity=False, storage="f32",
               name=""):
        """A zero grid.  shape = (nx, ny, nz) node counts; times_s (nt,)."""
        d = _safe_init(_lib.ws_grid_desc(), "ws_grid_desc_init")
        d.nx, d.ny, d.nz = (int(n) for n in shape)
        times = np.atleast_1d(np.asarray(times_s, dtype=float))
        d.nt = times.size
        d.origin_m[:] = [float(v) for v in origin_m]
        d.spacing_m[:] = [float(v) for v in spacing_m]
        d.has_reflectivity = 1 if has_reflectivity else 0
        d.storage = _enum(STORAGE, storage, "storage")
        d.name = name.encode()[:63]
        return cls._load("ws_grid_create", ctypes.byref(d),
                         _dvec(times, times.size, "times_s"))

    @classmethod
    def from_arrays(cls, u, v, w, times_s=(0.0,), origin_m=(0, 0, 0),
                    spacing_m=(1, 1, 1), dbz=None, storage="f32", name=""):
        """A grid from arrays (nt, nz, ny, nx) or (nz, ny, nx) if nt = 1."""
        arrs = [np.asarray(a, dtype=np.float32) for a in (u, v, w)]
        if arrs[0].ndim == 3:
            arrs = [a[None] for a in arrs]
        if dbz is not None:
            dbz = np.asarray(dbz, dtype=np.float32)
            if dbz.ndim == 3:
                dbz = dbz[None]
        nt, nz, ny, nx = arrs[0].shape
        g = cls.create((nx, ny, nz), times_s, origin_m, spacing_m,
                       dbz is not None, storage, name)
        try:
            for it in range(nt):
                for var, a in zip("uvw", arrs):
                    g.set_var(var, it, a[it])
                if dbz is not None:
                    g.set_var("dbz", it, dbz[it])
        except Exception:
            g.close()
            raise
        return g

    @property
    def desc(self):
        """Descriptor as a dict (nx, ny, nz, nt, origin_m, spacing_m, ...)."""
        d = _safe_init(_lib.ws_grid_desc(), "ws_grid_desc_init")
        rc = _L().ws_grid_get_desc(self.handle, d)
        if rc < 0:
            raise WindshearError(rc, None, "ws_grid_get_desc")
        out = struct_to_dict(d)
        out.pop("struct_size", None)
        return out

    @property
    def shape(self):
        """(nz, ny, nx): the shape of get_var's arrays."""
        d = self.desc
        return d["nz"], d["ny"], d["nx"]

    @property
    def times(self):
        nt = self.desc["nt"]
        out = np.empty(nt)
        t = ctypes.c_double()
        for it in range(nt):
            rc = _L().ws_grid_get_time(self.handle, it, ctypes.byref(t))
            if rc < 0:
                raise WindshearError(rc, None, "ws_grid_get_time")
            out[it] = t.value
        return out

    def axes(self):
        """Site ENU node coordinates (x (nx,), y (ny,), z (nz,)) in m."""
        d = self.desc
        return tuple(d["origin_m"][k] + d["spacing_m"][k] *
                     np.arange(d[n]) for k, n in enumerate(("nx", "ny", "nz")))

    def get_var(self, var, it=0):
        """Variable 'u', 'v', 'w' or 'dbz' of snapshot it: float32
        (nz, ny, nx); m/s, ENU (w up) or dBZ."""
        out = np.empty(self.shape, dtype=np.float32)
        rc = _L().ws_grid_get_var(
            self.handle, _enum(GRID_VARS, var, "grid variable"), int(it),
            out.ctypes.data_as(ctypes.POINTER(ctypes.c_float)))
        if rc < 0:
            raise WindshearError(rc, "get_var(%r, %d): %s" %
                                 (var, it, strerror(rc)), "ws_grid_get_var")
        return out

    def set_var(self, var, it, values):
        a = np.ascontiguousarray(values, dtype=np.float32)
        if a.shape != self.shape:
            raise ValueError("values must have shape %s (nz, ny, nx), got %s"
                             % (self.shape, a.shape))
        rc = _L().ws_grid_set_var(
            self.handle, _enum(GRID_VARS, var, "grid variable"), int(it),
            a.ctypes.data_as(ctypes.POINTER(ctypes.c_float)))
        if rc < 0:
            raise WindshearError(rc, "set_var(%r, %d): %s" %
                                 (var, it, strerror(rc)), "ws_grid_set_var")

    def set_storage(self, storage):
        """'f32' or 'q16': how save/save_buffer write the values."""
        rc = _L().ws_grid_set_storage(self.handle,
                                      _enum(STORAGE, storage, "storage"))
        if rc < 0:
            raise WindshearError(rc, "storage %r: %s" % (storage,
                                                         strerror(rc)),
                                 "ws_grid_set_storage")

    def save_buffer(self):
        """The file image (bytes) that save() would write."""
        size = ctypes.c_size_t()
        err = ws_error()
        rc = _L().ws_grid_save_buffer(self.handle, None, 0,
                                      ctypes.byref(size), ctypes.byref(err))
        if rc < 0:
            _raise_err(rc, err, "ws_grid_save_buffer")
        buf = ctypes.create_string_buffer(size.value)
        rc = _L().ws_grid_save_buffer(self.handle, buf, size.value,
                                      ctypes.byref(size), ctypes.byref(err))
        if rc < 0:
            _raise_err(rc, err, "ws_grid_save_buffer")
        return buf.raw[:size.value]

    @classmethod
    def jaws_synth(cls, snapshot="5AU1847"):
        """The SYNTHETIC JAWS-like grid ("5AU1845", "5AU1847", "5AU1850",
        "5AU1852", or "ALL" for the four-snapshot time series)."""
        return cls._load("ws_jaws_synth", snapshot.encode())

    def save(self, path):
        err = ws_error()
        rc = _L().ws_grid_save(self.handle, str(path).encode(),
                               ctypes.byref(err))
        if rc < 0:
            _raise_err(rc, err, "ws_grid_save")

    def export_netcdf(self, path):
        err = ws_error()
        rc = _L().ws_grid_export_netcdf(self.handle, str(path).encode(),
                                        ctypes.byref(err))
        if rc < 0:
            _raise_err(rc, err, "ws_grid_export_netcdf")

    def wind(self, interp=None, outside=None, time_clamp=None,
             ambient_ned_mps=None, blend_m=None, time_offset_s=None):
        """A Wind over this grid (keeps the grid alive).  Options left at
        None keep ws_grid_wind_opts_init's defaults (trilinear, error
        outside, no time clamp, calm ambient, 1000 m blend, no offset).
        interp 'trilinear'|'tricubic'; outside 'error'|'clamp'|'ambient'."""
        o = _safe_init(_lib.ws_grid_wind_opts(), "ws_grid_wind_opts_init")
        if interp is not None:
            o.interp = _enum(INTERP, interp, "interpolation")
        if outside is not None:
            o.outside = _enum(OUTSIDE, outside, "outside policy")
        if time_clamp is not None:
            o.time_clamp = 1 if time_clamp else 0
        if ambient_ned_mps is not None:
            o.ambient_ned_mps[:] = [float(v) for v in ambient_ned_mps]
        if blend_m is not None:
            o.blend_m = float(blend_m)
        if time_offset_s is not None:
            o.time_offset_s = float(time_offset_s)
        return Wind._create("ws_wind_create_grid", self.handle,
                            ctypes.byref(o), keep=(self,))

    def __repr__(self):
        if not self._ptr:
            return "Grid(closed)"
        d = self.desc
        return "Grid(%r, nx=%d, ny=%d, nz=%d, nt=%d)" % (
            d["name"], d["nx"], d["ny"], d["nz"], d["nt"])


# ------------------------------------------------------------- analytic
MB_MODELS = {"oseguera_bowles": _lib.WS_MB_OSEGUERA_BOWLES,
             "ob": _lib.WS_MB_OSEGUERA_BOWLES, "vicroy": _lib.WS_MB_VICROY}


class MicroburstCell(_lib.ws_microburst_cell):
    """ws_microburst_cell from ws_microburst_cell_init(model), then the
    keyword fields: MicroburstCell('vicroy', radius_m=800,
    peak_outflow_mps=15, center_ned_m=(0, 2000, 0))."""

    def __init__(self, model="oseguera_bowles", **fields):
        super().__init__()
        _safe_init(self, "ws_microburst_cell_init",
                   _enum(MB_MODELS, model, "microburst model"))
        for k, v in fields.items():
            if k not in dict(self._fields_):
                raise AttributeError("ws_microburst_cell has no field %r" % k)
            cur = getattr(self, k)
            if isinstance(cur, ctypes.Array):
                cur[:] = [float(x) for x in v]
            else:
                setattr(self, k, v)

    @property
    def lambda_ps(self):
        """The model's scale factor lambda (1/s) for peak_outflow_mps."""
        lam = ctypes.c_double()
        err = ws_error()
        rc = _L().ws_microburst_cell_lambda(self, ctypes.byref(lam),
                                            ctypes.byref(err))
        if rc < 0:
            _raise_err(rc, err, "ws_microburst_cell_lambda")
        return lam.value

    def envelope(self, t_s):
        """(A(t), dA/dt) of the time envelope."""
        a, da = ctypes.c_double(), ctypes.c_double()
        rc = _L().ws_microburst_envelope(self, float(t_s), ctypes.byref(a),
                                         ctypes.byref(da))
        if rc < 0:
            raise WindshearError(rc, None, "ws_microburst_envelope")
        return a.value, da.value

    def to_dict(self):
        return struct_to_dict(self)


def _microburst(cls, cells, ambient_ned_mps=None):
    """Wind.microburst(cells, ambient_ned_mps=None): analytic cells (1..64,
    copied) plus a constant ambient wind (F_E)."""
    if isinstance(cells, _lib.ws_microburst_cell):
        cells = [cells]
    arr = (_lib.ws_microburst_cell * len(cells))(*cells)
    amb = None if ambient_ned_mps is None else \
        _dvec(ambient_ned_mps, 3, "ambient_ned_mps")
    return cls._create("ws_wind_create_microburst", arr, len(cells), amb)


def _jaws_analytic(cls):
    """The time-varying analytic field the SYNTHETIC JAWS-like grids
    sample."""
    return cls._create("ws_jaws_wind_create_analytic")


def _wind_grid(cls, grid, **opts):
    """Wind.grid(grid_or_path, **opts): a gridded wind from a Grid or a
    grid file (loaded and kept alive by the wind); opts as Grid.wind."""
    g = grid if isinstance(grid, Grid) else Grid.load(grid)
    return g.wind(**opts)


Wind.grid = classmethod(_wind_grid)
Wind.microburst = classmethod(_microburst)
Wind.jaws_analytic = classmethod(_jaws_analytic)


def jaws_snapshot_time(k):
    """Seconds after midnight MDT of snapshot k = 0..3."""
    return _L().ws_jaws_snapshot_time(int(k))


def jaws_ned_from_dissertation(x_m, y_m):
    """Dissertation (x0, y0) (m from the NW corner, y south) -> F_E (N, E)."""
    out = (ctypes.c_double * 2)()
    _L().ws_jaws_ned_from_dissertation(float(x_m), float(y_m), out)
    return np.array(out[:])


def jaws_azimuth_from_theta(theta_rad):
    return _L().ws_jaws_azimuth_from_theta(float(theta_rad))


def jaws_path(name):
    """Intended path of Tables 5.1-5.2 ("AB", "CD", ...) as a dict."""
    p = _lib.ws_jaws_path()
    rc = _L().ws_jaws_path_get(name.encode(), p)
    if rc < 0:
        raise WindshearError(rc, "no JAWS path named %r" % name,
                             "ws_jaws_path_get")
    return struct_to_dict(p)


def path_diagnostics(wind, t_s, start_ned_m, heading_rad, gamma_rad,
                     airspeed_mps, ds_m, n):
    """ws_path_diagnostics: n points along a straight path, as a numpy
    structured array with ws_path_point's fields (out['f_factor'],
    out['wind']['wind_ned_mps'] (n, 3), out['status'], ...)."""
    n = int(n)
    pts = (_lib.ws_path_point * max(n, 1))()
    err = ws_error()
    rc = _L().ws_path_diagnostics(
        wind.handle, float(t_s), _dvec(start_ned_m, 3, "start_ned_m"),
        float(heading_rad), float(gamma_rad), float(airspeed_mps),
        float(ds_m), n, pts, ctypes.byref(err))
    if rc < 0:
        wind._reraise_callback(rc, "ws_path_diagnostics")
        _raise_err(rc, err, "ws_path_diagnostics")
    return np.frombuffer(bytes(pts), dtype=_dtype(_lib.ws_path_point))[:n] \
        .copy()


# ----------------------------------------------------------- simulation
class Trajectory:
    """What Sim.run returns.

    t      (n,) s
    x      (n, 15) states in ws_state order (x[:, 0] == t)
    xdot   (n, 15) d(state)/dt at each state with the controls held over
           the step that follows it (ws_derivatives; xdot[:, 0] == 1);
           None when run(..., air=False)
    air    (n,) structured array with ws_air_data's fields at each state
           (air['alpha_rad'], air['wind']['wind_ned_mps'] (n, 3), ...);
           None when run(..., air=False)
    shear  (n,) structured array of ws_shear_terms at each state
           (run(..., shear=True); else None)
    status the last ws_step status (0, or a WS_EVENT_* that ended the run)
    traj['u'], traj['z'], ... give state columns by STATE_NAMES.
    """

    def __init__(self, t, x, air, status, xdot=None, shear=None):
        self.t, self.x, self.air, self.status = t, x, air, status
        self.xdot, self.shear = xdot, shear

    def __getitem__(self, name):
        return self.x[:, STATE_INDEX[name]]

    def __len__(self):
        return self.x.shape[0]

    @property
    def event(self):
        return STATUS_NAME.get(self.status) if self.status > 0 else None

    def __repr__(self):
        return "Trajectory(%d states, t = %g..%g s, status %s)" % (
            len(self), self.t[0], self.t[-1],
            STATUS_NAME.get(self.status, self.status))


class Sim(_Handle):
    """A simulation handle (ws_sim).

    Sim(aircraft=None, wind=None, config=None, state=None)
      aircraft  Aircraft / ws_aircraft (None: the generic transport); copied
      wind      Wind or None (still air); borrowed, kept alive here
      config    Config / ws_sim_config (None: ws_sim_config_init defaults)
    """

    _free_name = "ws_sim_free"

    def __init__(self, aircraft=None, wind=None, config=None, state=None):
        super().__init__(None)
        self.aircraft = aircraft if aircraft is not None \
            else Aircraft.generic()
        self.config = config if config is not None else Config()
        self._wind = wind
        self._force = None
        out = ctypes.c_void_p()
        err = ws_error()
        rc = _L().ws_sim_create(self.config, self.aircraft,
                                wind.handle if wind is not None else None,
                                ctypes.byref(out), ctypes.byref(err))
        if rc < 0:
            _raise_err(rc, err, "ws_sim_create")
        self._ptr = out.value
        if state is not None:
            self.set_state(state)

    # -- errors
    @property
    def errmsg(self):
        m = _L().ws_sim_errmsg(self.handle)
        return m.decode("utf-8", "replace") if m else ""

    def _check(self, rc, func):
        if rc < 0:
            msg = self.errmsg or None
            if self._wind is not None:
                self._wind._reraise_callback(rc, func + ": " + (msg or ""))
            e, self._force_error = getattr(self, "_force_error", None), None
            if e is not None:
                raise WindshearError(rc, "%s (Python force model raised %s:"
                                     " %s)" % (msg or strerror(rc),
                                               type(e).__name__, e),
                                     func) from e
            raise WindshearError(rc, msg, func)
        return rc

    # -- wind and force model
    @property
    def wind(self):
        return self._wind

    def set_wind(self, wind):
        self._check(_L().ws_sim_set_wind(
            self.handle, wind.handle if wind is not None else None),
            "ws_sim_set_wind")
        self._wind = wind

    def set_force_model(self, fn):
        """fn(fin, fout) with fin a ws_force_in (fin.air[0].alpha_rad,
        fin.state[0], fin.controls[0], fin.aircraft[0]) and fout a
        ws_force_out to fill (body axes, N and N m, gravity excluded);
        return None or 0 for success.  builtin_force(fin, fout) calls the
        library's model.  fn=None restores the built-in model."""
        if fn is None:
            self._check(_L().ws_sim_set_force_model(
                self.handle, ctypes.cast(None, _lib.ws_force_fn), None),
                "ws_sim_set_force_model")
            self._force = None
            return

        me = weakref.ref(self)   # no Sim <-> callback reference cycle

        def trampoline(user, fin, fout):
            try:
                r = fn(fin[0], fout[0])
                return 0 if r is None else int(r)
            except BaseException as e:  # never unwind through C
                sim = me()
                if sim is not None:
                    sim._force_error = e
                return 1

        cfn = _lib.ws_force_fn(trampoline)
        self._check(_L().ws_sim_set_force_model(self.handle, cfn, None),
                    "ws_sim_set_force_model")
        self._force = (cfn, fn)

    # -- state
    def set_state(self, x):
        """Set the 15-vector state (validated by the library)."""
        self._check(_L().ws_sim_set_state(self.handle, _to_cstate(x)),
                    "ws_sim_set_state")

    def get_state(self):
        s = ws_state()
        self._check(_L().ws_sim_get_state(self.handle, s),
                    "ws_sim_get_state")
        return _from_cstate(s)

    state = property(get_state, set_state)

    @property
    def time(self):
        return float(self.get_state()[0])

    # -- stepping
    def step(self, dt_s, controls=None):
        """One ws_step of dt_s.  Returns 0 or a positive event code
        (WS_EVENT_GROUND, ...); raises WindshearError on error (the state
        is then unchanged)."""
        u = _to_ccontrols(controls)
        return self._check(_L().ws_step(self.handle, float(dt_s), u),
                           "ws_step")

    def run(self, n, dt_s, controls=None, air=True, stop_on_event=True,
            shear=False):
        """n steps of dt_s.  controls: None, one set (Controls, dict, 5
        numbers), an (n, 5) schedule, or a function f(t, x) -> controls
        called before each step.  Returns a Trajectory of the n + 1
        states (fewer if an event stopped the run) with, for air=True,
        the derivatives and air data at each state (one ws_derivatives
        call per state, with the controls of the step that follows; the
        last state uses the last controls) and, for shear=True, the
        ws_shear_terms_at record at each state.  If a call fails (e.g.
        WS_E_OUTSIDE when a grid wind is left), the WindshearError has a
        .trajectory attribute with the states flown so far (its last state
        is the sim's state; if only its evaluation failed, that row of
        .air/.xdot/.shear is NaN)."""
        n = int(n)
        if callable(controls) and not isinstance(controls, ws_controls):
            get_u = lambda k, t, x: _to_ccontrols(controls(t, x))  # noqa
        else:
            sched = None
            if controls is not None and not isinstance(
                    controls, (ws_controls, dict)):
                a = np.asarray(controls, dtype=float)
                if a.ndim == 2:
                    if a.shape != (n, 5):
                        raise ValueError("control schedule must be (n, 5)")
                    sched = [_to_ccontrols(r) for r in a]
            if sched is not None:
                get_u = lambda k, t, x: sched[min(k, n - 1)]  # noqa
            else:
                u0 = _to_ccontrols(controls)
                get_u = lambda k, t, x: u0  # noqa
        L = _L()
        h = self.handle
        xs = np.empty((n + 1, NSTATE_ALL))
        xds = np.full((n + 1, NSTATE_ALL), np.nan) if air else None
        adt = _dtype(ws_air_data)
        airs = np.zeros(n + 1, dtype=adt) if air else None
        sdt = _dtype(ws_shear_terms)
        shs = np.zeros(n + 1, dtype=sdt) if shear else None
        whandle = self._wind.handle if self._wind is not None else None
        # The library writes straight into the numpy rows (same layout as
        # the mirrors: ws_state is 15 doubles, the structured arrays have
        # the mirrors' dtypes).
        xsz = ctypes.sizeof(ws_state)
        xbase = xs.ctypes.data
        xdbase = xds.ctypes.data if air else 0
        abase = airs.ctypes.data if air else 0
        asz = ctypes.sizeof(ws_air_data)
        sbase = shs.ctypes.data if shear else 0
        ssz = ctypes.sizeof(ws_shear_terms)
        dsz = ctypes.sizeof(ctypes.c_double)
        PD = ctypes.POINTER(ctypes.c_double)
        step, get_state, deriv = L.ws_step, L.ws_sim_get_state, \
            L.ws_derivatives
        shear_at = L.ws_shear_terms_at
        dt = float(dt_s)
        status = 0
        k = 0

        def fail(rc, func, nan_row=False):
            if nan_row:
                for arr in (airs, shs):
                    if arr is not None:
                        arr[k:k + 1].view(np.float64)[:] = np.nan
            try:
                self._check(rc, func)
            except WindshearError as e:
                e.trajectory = Trajectory(
                    xs[:k + 1, 0].copy(), xs[:k + 1],
                    airs[:k + 1] if air else None, rc,
                    xds[:k + 1] if air else None,
                    shs[:k + 1] if shear else None)
                raise

        def evaluate(k, u):
            xa = xbase + k * xsz
            if air:
                rc = deriv(h, ws_state.from_address(xa), u,
                           ws_state.from_address(xdbase + k * xsz),
                           ws_air_data.from_address(abase + k * asz))
                if rc < 0:
                    fail(rc, "ws_derivatives", True)
            if shear:
                x = xs[k]
                rc = shear_at(whandle, self.config, x[0],
                              ctypes.cast(xa + 10 * dsz, PD),
                              ctypes.cast(xa + 1 * dsz, PD),
                              ctypes.cast(xa + 7 * dsz, PD),
                              ctypes.cast(xa + 4 * dsz, PD),
                              ws_shear_terms.from_address(sbase + k * ssz))
                if rc < 0:
                    if self._wind is not None:
                        self._wind._reraise_callback(rc, "ws_shear_terms_at")
                    fail(rc, "ws_shear_terms_at", True)

        self._check(get_state(h, ws_state.from_address(xbase)),
                    "ws_sim_get_state")
        while k < n:
            u = get_u(k, xs[k, 0], xs[k])
            evaluate(k, u)
            status = step(h, dt, u)
            if status < 0:
                fail(status, "ws_step")
            k += 1
            get_state(h, ws_state.from_address(xbase + k * xsz))
            if status > 0 and stop_on_event:
                break
        if k == n or (status > 0 and stop_on_event):
            # the last state: evaluated with the controls that would come
            # next (the schedule's last row, or f(t, x))
            evaluate(k, get_u(k, xs[k, 0], xs[k]))
        xs = xs[:k + 1]
        return Trajectory(xs[:, 0].copy(), xs, airs[:k + 1] if air else None,
                          status, xds[:k + 1] if air else None,
                          shs[:k + 1] if shear else None)

    # -- evaluation
    def derivatives(self, x=None, controls=None, air=False):
        """d(state)/dt at (x, controls) (x defaults to the current state).
        Returns the 15-vector xdot (xdot[0] == 1), and the air data dict
        too when air=True."""
        xs = _to_cstate(self.get_state() if x is None else x)
        u = _to_ccontrols(controls)
        xdot = ws_state()
        ad = ws_air_data()
        self._check(_L().ws_derivatives(self.handle, xs, u, xdot,
                                        ad if air else None),
                    "ws_derivatives")
        d = _from_cstate(xdot)
        return (d, struct_to_dict(ad)) if air else d

    def air_data(self, controls=None):
        """ws_sim_air_data at the current state, as a dict."""
        ad = ws_air_data()
        self._check(_L().ws_sim_air_data(self.handle,
                                         _to_ccontrols(controls), ad),
                    "ws_sim_air_data")
        return struct_to_dict(ad)

    def shear_terms(self, x=None):
        """ws_shear_terms_at with this sim's wind and config at state x
        (default: the current state)."""
        x = self.get_state() if x is None else np.asarray(x, dtype=float)
        return shear_terms(self._wind, x[0], x[10:13], x[1:4], x[7:10],
                           x[4:7], self.config)


def builtin_force(fin, fout):
    """The library's built-in force model (ws_force_builtin) from inside a
    Python force model.  Returns its int result."""
    return _L().ws_force_builtin(None, ctypes.byref(fin), ctypes.byref(fout))


# ------------------------------------------------------------ trim, modes
TRIM_SURFACES = {"stabilizer": _lib.WS_TRIM_STABILIZER,
                 "elevator": _lib.WS_TRIM_ELEVATOR}


class TrimResult(_lib.ws_trim_result):
    """ws_trim_result; .x is the trimmed state as a 15-vector and .u the
    trimmed Controls."""

    @property
    def x(self):
        return _from_cstate(self.state)

    @property
    def u(self):
        c = Controls()
        ctypes.memmove(ctypes.addressof(c), ctypes.addressof(self.controls),
                       ctypes.sizeof(c))
        return c

    def to_dict(self):
        return struct_to_dict(self)


def trim(aircraft, config=None, airspeed_mps=None, gamma_rad=None,
         track_rad=None, pos_ned_m=None, wind_ned_mps=None,
         trim_surface=None, fixed_surface_rad=None, max_iter=None, tol=None):
    """Steady straight flight on an inertial path (ws_trim).  Arguments
    left at None keep ws_trim_spec_init's defaults (70 m/s, -3 deg, track
    0, origin, still air, stabilizer).  trim_surface 'stabilizer' or
    'elevator'.  Returns a TrimResult; raises WS_E_NOCONVERGE etc."""
    sp = _safe_init(_lib.ws_trim_spec(), "ws_trim_spec_init")
    for k, v in (("airspeed_mps", airspeed_mps), ("gamma_rad", gamma_rad),
                 ("track_rad", track_rad),
                 ("fixed_surface_rad", fixed_surface_rad),
                 ("max_iter", max_iter), ("tol", tol)):
        if v is not None:
            setattr(sp, k, v)
    if pos_ned_m is not None:
        sp.pos_ned_m[:] = [float(v) for v in pos_ned_m]
    if wind_ned_mps is not None:
        sp.wind_ned_mps[:] = [float(v) for v in wind_ned_mps]
    if trim_surface is not None:
        sp.trim_surface = _enum(TRIM_SURFACES, trim_surface, "trim surface")
    cfg = config if config is not None else Config()
    out = TrimResult()
    err = ws_error()
    rc = _L().ws_trim(aircraft, cfg, sp, out, ctypes.byref(err))
    if rc < 0:
        _raise_err(rc, err, "ws_trim")
    return out


def linear_modes(aircraft, trim_result, config=None):
    """Modes of the linearised motion about a trim (ws_linear_modes): a
    list of dicts (name, re, im, period_s, t_half_s, damping_ratio)."""
    cap = 16
    modes = (_lib.ws_mode * cap)()
    n = ctypes.c_int32()
    err = ws_error()
    cfg = config if config is not None else Config()
    rc = _L().ws_linear_modes(aircraft, cfg, trim_result, modes, cap,
                              ctypes.byref(n), ctypes.byref(err))
    if rc < 0:
        _raise_err(rc, err, "ws_linear_modes")
    return [struct_to_dict(modes[i]) for i in range(n.value)]


# ------------------------------------------------------------ turbulence
TURB_SEVERITY = {"none": _lib.WS_TURB_NONE, "light": _lib.WS_TURB_LIGHT,
                 "moderate": _lib.WS_TURB_MODERATE,
                 "severe": _lib.WS_TURB_SEVERE}
TURB_FORMS = {"dryden": _lib.WS_TURB_DRYDEN,
              "von_karman": _lib.WS_TURB_VON_KARMAN}
TURB_CLOCKS = {"track": _lib.WS_TURB_CLOCK_TRACK,
               "time": _lib.WS_TURB_CLOCK_TIME}


def turb_w20(severity):
    """W20 (m/s) of a MIL-F-8785C severity ('light', 'moderate', ...)."""
    return _L().ws_turb_w20_mps(_enum(TURB_SEVERITY, severity, "severity"))


def turb_mil_low_altitude(height_m, w20_mps):
    """MIL-F-8785C low-altitude sigma (3,) and L (3,) as a dict."""
    out = _lib.ws_turb_mil_scales()
    rc = _L().ws_turb_mil_low_altitude(float(height_m), float(w20_mps), out)
    if rc < 0:
        raise WindshearError(rc, "height %g m, W20 %g m/s: %s" % (
            height_m, w20_mps, strerror(rc)), "ws_turb_mil_low_altitude")
    return struct_to_dict(out)


class TurbParams(_lib.ws_turb_params):
    """ws_turb_params (ws_turb_params_init) + keyword fields; form and
    clock also accept 'dryden'/'von_karman' and 'track'/'time'."""

    def __init__(self, **fields):
        super().__init__()
        _safe_init(self, "ws_turb_params_init")
        if "form" in fields:
            fields["form"] = _enum(TURB_FORMS, fields["form"], "form")
        if "clock" in fields:
            fields["clock"] = _enum(TURB_CLOCKS, fields["clock"], "clock")
        _set_fields(self, fields, "ws_turb_params")


class TurbFieldParams(_lib.ws_turb_field_params):
    """ws_turb_field_params; severity+height_m apply ws_turb_field_preset
    before the keyword fields."""

    def __init__(self, severity=None, height_m=300.0, **fields):
        super().__init__()
        _safe_init(self, "ws_turb_field_params_init")
        if severity is not None:
            rc = _L().ws_turb_field_preset(
                self, _enum(TURB_SEVERITY, severity, "severity"),
                float(height_m))
            if rc < 0:
                raise WindshearError(rc, "turbulence preset %r at %g m: %s"
                                     % (severity, height_m, strerror(rc)),
                                     "ws_turb_field_preset")
        _set_fields(self, fields, "ws_turb_field_params")


def _turb_mil(cls, params=None, **fields):
    """Wind.turbulence_mil(params=None, **fields): MIL-F-8785C
    along-track turbulence (Dryden or von Karman)."""
    p = params if params is not None else TurbParams(**fields)
    w = cls._create("ws_wind_create_turb_mil", p)
    w._turb = "mil"
    return w


def _turb_field(cls, params=None, **fields):
    """Wind.turbulence_field(params=None, severity=None, height_m=300,
    **fields): frozen divergence-free von Karman field."""
    p = params if params is not None else TurbFieldParams(**fields)
    w = cls._create("ws_wind_create_turb_field", p)
    w._turb = "field"
    return w


def _turb_info(self):
    """ws_turb_get_info / ws_turb_field_get_info as a dict."""
    if getattr(self, "_turb", None) == "field":
        out, fn = _lib.ws_turb_field_info(), "ws_turb_field_get_info"
    else:
        out, fn = _lib.ws_turb_info(), "ws_turb_get_info"
    rc = getattr(_L(), fn)(self.handle, out)
    if rc < 0:
        raise WindshearError(rc, "%s wind has no turbulence info" %
                             self.kind, fn)
    return struct_to_dict(out)


def _gusts_at(self, t_s, pos_ned_m):
    """MIL turbulence gusts in path axes: (u_g, v_g, w_g, p_g, q_g, r_g)."""
    out = (ctypes.c_double * 6)()
    rc = _L().ws_turb_gusts_at(self.handle, float(t_s),
                               _dvec(pos_ned_m, 3, "pos_ned_m"), out)
    if rc < 0:
        raise WindshearError(rc, "%s wind: %s" % (self.kind, strerror(rc)),
                             "ws_turb_gusts_at")
    return _arr(out)


Wind.turbulence_mil = classmethod(_turb_mil)
Wind.turbulence_field = classmethod(_turb_field)
Wind.turb_info = _turb_info
Wind.gusts_at = _gusts_at


# ------------------------------------------------------ control, scenario
PHASES = {"approach": _lib.WS_PHASE_APPROACH, "takeoff": _lib.WS_PHASE_TAKEOFF}
OUTCOMES = {v: k for k, v in vars(_lib).items()
            if k.startswith("WS_OUTCOME_")}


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


def control_gains(aircraft_name=None, phase="approach"):
    """Table 4.2 gains (SI) as a ws_control_gains: for an aircraft name
    ("PA", "EJ", "STOL"; prefix match) and phase, or the PA landing
    column when aircraft_name is None."""
    g = _safe_init(_lib.ws_control_gains(), "ws_control_gains_init")
    if aircraft_name is None:
        return g
    rc = _L().ws_control_gains_table42(aircraft_name.encode(),
                                       _enum(PHASES, phase, "phase"), g)
    if rc < 0:
        raise WindshearError(rc, "no Table 4.2 column for %r (%s)" %
                             (aircraft_name, phase),
                             "ws_control_gains_table42")
    return g


class ControlInput(_lib.ws_control_input):
    """ws_control_input (ws_control_input_init) with keyword fields."""

    def __init__(self, **fields):
        super().__init__()
        _safe_init(self, "ws_control_input_init")
        _set_fields(self, fields, "ws_control_input")


class Autopilot(_lib.ws_autopilot):
    """The control laws of Eq. 4.6-4.9 (ws_autopilot).

    Autopilot(aircraft=None, gains=None, **fields): gains None takes the
    Table 4.2 column for the aircraft's name; fields (trim, theta_ref_rad,
    airspeed_ref_mps, ...) are set after ws_autopilot_init."""

    def __init__(self, aircraft=None, gains=None, **fields):
        super().__init__()
        ac = aircraft if aircraft is not None else Aircraft.generic()
        err = ws_error()
        rc = _scratch_call(self, "ws_autopilot_init", ac, gains,
                           ctypes.byref(err))
        if rc < 0:
            _raise_err(rc, err, "ws_autopilot_init")
        _set_fields(self, fields, "ws_autopilot")

    def reset(self):
        _L().ws_autopilot_reset(self)

    def update(self, control_input, dt_s):
        """One frame: returns the Controls to hold over the next step."""
        out = Controls()
        rc = _L().ws_autopilot_update(self, control_input, float(dt_s), out)
        if rc < 0:
            raise WindshearError(rc, None, "ws_autopilot_update")
        return out


def reference_rates(height_m, lateral_m, dist_to_go_m, ground_speed_mps,
                    d_min_m):
    """(Zdot_R, Ydot_R) toward the touchdown point (m/s)."""
    z, y = ctypes.c_double(), ctypes.c_double()
    _L().ws_reference_rates(float(height_m), float(lateral_m),
                            float(dist_to_go_m), float(ground_speed_mps),
                            float(d_min_m), ctypes.byref(z),
                            ctypes.byref(y))
    return z.value, y.value


def outside_cone(height_m, lateral_m, dist_to_go_m, gamma_rad, cone_rad,
                 min_height_m):
    return bool(_L().ws_outside_cone(float(height_m), float(lateral_m),
                                     float(dist_to_go_m), float(gamma_rad),
                                     float(cone_rad), float(min_height_m)))


def outcome_name(outcome):
    return _L().ws_outcome_name(int(outcome)).decode()


def severity_name(severity):
    return _L().ws_severity_name(int(severity)).decode()


def severity_classify(left_cone, ga15_outcome, ga20_outcome):
    return int(_L().ws_severity_classify(int(left_cone), int(ga15_outcome),
                                         int(ga20_outcome)))


def path_preset(name, phase="approach"):
    """ws_path of a Table 5.1-5.2 path ("AB", "CD", ...)."""
    p = _safe_init(_lib.ws_path(), "ws_path_init")
    rc = _L().ws_path_preset(name.encode(), _enum(PHASES, phase, "phase"), p)
    if rc < 0:
        raise WindshearError(rc, "no path preset %r" % name,
                             "ws_path_preset")
    return p


class ScenarioSpec(_lib.ws_scenario_spec):
    """ws_scenario_spec from ws_scenario_spec_init(phase), then fields:
    ScenarioSpec('approach', path='CD', dt_s=0.05, classify=1).
    path may be a preset name or a ws_path; sim a Config."""

    def __init__(self, phase="approach", path=None, **fields):
        super().__init__()
        ph = _enum(PHASES, phase, "phase")
        _safe_init(self, "ws_scenario_spec_init", ph)
        if path is not None:
            self.path = path_preset(path, ph) if isinstance(path, str) \
                else path
        _set_fields(self, fields, "ws_scenario_spec")


def traj_column_names():
    return [_L().ws_traj_column_name(i).decode()
            for i in range(_lib.WS_TRAJ_NCOLS)]


class Scenario(_Handle):
    """An approach or takeoff (ws_scenario) flown by the library's control
    laws: Scenario(spec, aircraft=None, wind=None); run(); results (dict);
    trajectory(flight) -> (n, WS_TRAJ_NCOLS) array; columns(flight) ->
    dict of named columns."""

    _free_name = "ws_scenario_free"

    def __init__(self, spec=None, aircraft=None, wind=None):
        super().__init__(None)
        self.spec = spec if spec is not None else ScenarioSpec()
        self.aircraft = aircraft if aircraft is not None \
            else Aircraft.generic()
        self._wind = wind
        out = ctypes.c_void_p()
        err = ws_error()
        rc = _L().ws_scenario_create(
            self.spec, self.aircraft,
            wind.handle if wind is not None else None, ctypes.byref(out),
            ctypes.byref(err))
        if rc < 0:
            if wind is not None:
                wind._reraise_callback(rc, "ws_scenario_create")
            _raise_err(rc, err, "ws_scenario_create")
        self._ptr = out.value

    @property
    def errmsg(self):
        m = _L().ws_scenario_errmsg(self.handle)
        return m.decode("utf-8", "replace") if m else ""

    def _check(self, rc, func):
        if rc < 0:
            if self._wind is not None:
                self._wind._reraise_callback(rc, func)
            raise WindshearError(rc, self.errmsg or None, func)
        return rc

    def run(self):
        """Fly (primary flight, and go-around re-runs when classifying).
        Returns the results dict."""
        self._check(_L().ws_scenario_run(self.handle), "ws_scenario_run")
        return self.results

    @property
    def results(self):
        r = _lib.ws_scenario_results()
        r.struct_size = ctypes.sizeof(r)
        self._check(_L().ws_scenario_get_results(self.handle, r),
                    "ws_scenario_get_results")
        d = struct_to_dict(r)
        d.pop("struct_size", None)
        d["outcome_name"] = outcome_name(r.outcome)
        d["severity_name"] = severity_name(r.severity)
        return d

    def trajectory(self, flight=0):
        """Flight 0 (primary), 1 (15 deg go-around) or 2 (20 deg): a copy
        of the (n, WS_TRAJ_NCOLS) table, or None if not flown."""
        n = ctypes.c_int32()
        p = _L().ws_scenario_trajectory(self.handle, int(flight),
                                        ctypes.byref(n))
        if not p:
            return None
        return np.ctypeslib.as_array(p, shape=(n.value, _lib.WS_TRAJ_NCOLS)
                                     ).copy()

    def columns(self, flight=0):
        """The trajectory as {column name: (n,) array}."""
        t = self.trajectory(flight)
        if t is None:
            return None
        return {name: t[:, i] for i, name in enumerate(traj_column_names())}

    def write_csv(self, path, flight=0):
        err = ws_error()
        rc = _L().ws_scenario_write_csv(self.handle, int(flight),
                                        str(path).encode(), ctypes.byref(err))
        if rc < 0:
            _raise_err(rc, err, "ws_scenario_write_csv")

    def write_netcdf(self, path, flight=0):
        err = ws_error()
        rc = _L().ws_scenario_write_netcdf(self.handle, int(flight),
                                           str(path).encode(),
                                           ctypes.byref(err))
        if rc < 0:
            _raise_err(rc, err, "ws_scenario_write_netcdf")


# ------------------------------------------------------------- parallel
def parallel_map(fn, items, workers=None):
    """[fn(item) for item in items] on a thread pool (default: one thread
    per core).  ctypes releases the GIL during library calls, so work that
    is mostly inside the library (Sim.run on C winds, Scenario.run) runs
    in parallel.  fn must build its own Sim/Scenario (one handle per
    thread); Wind and Grid objects may be shared.  Results keep the order
    of items; the first exception is re-raised."""
    import os
    from concurrent.futures import ThreadPoolExecutor
    items = list(items)
    workers = workers or os.cpu_count() or 1
    if workers <= 1 or len(items) <= 1:
        return [fn(it) for it in items]
    with ThreadPoolExecutor(max_workers=min(workers, len(items))) as ex:
        return list(ex.map(fn, items))


# ---------------------------------------------------------- C sweeps
class _BorrowedScenario(Scenario):
    """A scenario handle owned by the library (valid only inside a sweep's
    on_done hook); never freed from Python."""

    def __init__(self, ptr):   # noqa: skip Scenario.__init__
        _Handle.__init__(self, ptr)
        self._wind = None

    def close(self):
        self._ptr = None


def sweep_default_threads():
    """Online processors: the default thread count of sweep()."""
    return int(_L().ws_sweep_default_threads())


def sweep(jobs, threads=0, on_done=None):
    """Run many scenarios on the library's POSIX thread pool (ws_sweep_run).

    jobs: a list of (spec, aircraft, wind) tuples (spec a ScenarioSpec or
    ws_scenario_spec; aircraft an Aircraft; wind a Wind or None).
    threads <= 0: ws_sweep_default_threads().  on_done(index, scenario,
    results) is called in the worker thread after each successful job,
    while its scenario exists (scenario.trajectory(k), .columns(k) work
    there); an exception in it makes that job WS_E_CALLBACK.
    Returns a list of dicts, one per job: the results (as Scenario.results)
    plus 'status' and 'error' (the job's message, "" if it ran)."""
    jobs = list(jobs)
    n = len(jobs)
    arr = (_lib.ws_sweep_job * max(n, 1))()
    keep = []
    for i, (spec, ac, wind) in enumerate(jobs):
        ph = spec.phase
        _L().ws_sweep_job_init(arr[i], ph)
        if arr[i].struct_size != ctypes.sizeof(_lib.ws_sweep_job):
            raise WindshearError(STATUS["WS_E_VERSION"], "ws_sweep_job_init "
                                 "wrote struct_size %d, mirror has %d" % (
                                     arr[i].struct_size,
                                     ctypes.sizeof(_lib.ws_sweep_job)),
                                 "ws_sweep_job_init")
        ctypes.memmove(ctypes.addressof(arr[i].spec), ctypes.addressof(spec),
                       ctypes.sizeof(_lib.ws_scenario_spec))
        arr[i].aircraft = ctypes.cast(ctypes.pointer(ac),
                                      ctypes.POINTER(_lib.ws_aircraft))
        arr[i].wind = wind.handle if wind is not None else None
        keep.append((spec, ac, wind))
    out = (_lib.ws_scenario_results * max(n, 1))()
    status = (ctypes.c_int32 * max(n, 1))()
    job_err = (ws_error * max(n, 1))()
    err = ws_error()
    hook = ctypes.cast(None, _lib.ws_sweep_done_fn)
    errors = {}
    if on_done is not None:
        def trampoline(user, index, sc, res):
            try:
                r = struct_to_dict(res[0])
                r["outcome_name"] = outcome_name(res[0].outcome)
                r["severity_name"] = severity_name(res[0].severity)
                on_done(int(index), _BorrowedScenario(sc), r)
                return 0
            except BaseException as e:  # never unwind through C
                errors[int(index)] = e
                return 1
        hook = _lib.ws_sweep_done_fn(trampoline)
    rc = _L().ws_sweep_run(arr, n, int(threads), hook, out, status, job_err,
                           ctypes.byref(err))
    if rc < 0:
        _raise_err(rc, err, "ws_sweep_run")
    res = []
    for i in range(n):
        d = struct_to_dict(out[i])
        d.pop("struct_size", None)
        d["outcome_name"] = outcome_name(out[i].outcome)
        d["severity_name"] = severity_name(out[i].severity)
        d["status"] = int(status[i])
        msg = job_err[i].message.decode("utf-8", "replace")
        if i in errors:
            e = errors[i]
            msg = "on_done raised %s: %s" % (type(e).__name__, e)
        d["error"] = msg
        res.append(d)
    del keep
    return res
