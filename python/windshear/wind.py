"""Wind fields: constant, Python callback, sum, analytic microbursts and
the JAWS-like helpers, turbulence, shear terms and path diagnostics."""
import ctypes
from collections import namedtuple

import numpy as np

from . import _lib
from ._lib import ws_wind_sample, ws_shear_terms, ws_error
from ._core import (WindshearError, _Handle, _L, _arr, _dtype, _dvec, _enum,
                    _pin, _raise_err, _raise_status, _cb_clear, _cb_store,
                    _cb_check_interrupt,
                    _safe_init, _set_fields, strerror, struct_to_dict,
                    _i32, _cstr, _want)


WindSample = namedtuple("WindSample", "wind grad dwdt")


WindSample.__doc__ = """wind (..., 3) F_E m/s; grad (..., 3, 3) with
grad[i, j] = dW_i/dX_j (1/s); dwdt (..., 3) partial dW/dt (m/s^2)."""


def _sample_to_tuple(s):
    return WindSample(_arr(s.wind_ned_mps), _arr(s.grad_ned_ps).reshape(3, 3),
                      _arr(s.dwdt_ned_mps2))


class Wind(_Handle):
    """A wind field (ws_wind).  Build with Wind.constant, Wind.callback,
    Wind.sum, Grid.wind, or the analytic constructors.  Objects the field
    borrows (grid, parts, the Python callback) are kept alive by it, and
    a borrowed Grid or Wind closed early is freed only after this field."""

    _free_name = "ws_wind_free"

    def __init__(self, *args, **kwargs):
        raise TypeError("build a Wind with Wind.constant, Wind.callback, "
                        "Wind.sum, Grid.wind or an analytic constructor")

    @classmethod
    def _from_ptr(cls, ptr, keep=()):
        # the only way in: a pointer the library just returned
        w = cls.__new__(cls)
        _Handle.__init__(w, ptr, [k for k in keep if isinstance(k, _Handle)])
        w._keep = list(keep)
        return w

    @staticmethod
    def _create(func_name, *args, keep=()):
        out = ctypes.c_void_p()
        err = ws_error()
        rc = getattr(_L(), func_name)(*args, ctypes.byref(out),
                                      ctypes.byref(err))
        if rc < 0:
            _raise_err(rc, err, func_name)
        return Wind._from_ptr(out.value, keep)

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
        (WS_E_CALLBACK); the wrapper of the call that then fails with
        WS_E_CALLBACK raises WindshearError from the Python exception.
        """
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
                _cb_store("Python wind callback", e)
                return 1

        cfn = _lib.ws_wind_fn(trampoline)
        return cls._create("ws_wind_create_callback", cfn, None,
                           keep=(cfn, fn))

    @classmethod
    def sum(cls, *parts):
        """Superposition of fields (gradients and dW/dt add)."""
        if len(parts) == 1 and isinstance(parts[0], (list, tuple)):
            parts = tuple(parts[0])
        for p in parts:
            _want(p, Wind, "a part of Wind.sum", none_ok=False)
        with _pin(*parts):
            arr = (ctypes.c_void_p * len(parts))(*[p._ptr for p in parts])
            return cls._create("ws_wind_create_sum", arr, len(parts),
                               keep=parts)

    def time_shift(self, dt_s):
        """This field on a shifted clock: sampled at t, it gives self at
        t + dt_s (e.g. Wind.jaws_analytic(), whose clock is seconds after
        midnight MDT, flown from t = 0 at 18:47: time_shift(67620))."""
        with _pin(self, kind=Wind) as h:
            return Wind._create("ws_wind_create_time_shift", h,
                                float(dt_s), keep=(self,))

    @property
    def kind(self):
        with _pin(self, kind=Wind) as h:
            return _L().ws_wind_kind(h).decode()

    def sample(self, t_s, pos_ned_m, mean=False):
        """Sample at time t_s and F_E position(s).

        pos_ned_m (3,) gives a WindSample of (3,), (3, 3), (3,) arrays;
        (n, 3) positions (t_s scalar or (n,)) give (n, 3), (n, 3, 3), (n, 3).
        mean=True: the field without its turbulence parts
        (ws_wind_sample_mean_at), what a trim should see.
        """
        fname = "ws_wind_sample_mean_at" if mean else "ws_wind_sample_at"
        pos = np.asarray(pos_ned_m, dtype=float)
        if pos.ndim == 1:
            return self._sample1(float(t_s), pos, fname)
        if pos.ndim != 2 or pos.shape[1] != 3:
            raise ValueError("pos_ned_m must be (3,) or (n, 3), got shape "
                             "%s" % (pos.shape,))
        pos = np.ascontiguousarray(pos, dtype=np.float64)
        n = pos.shape[0]
        ts = np.broadcast_to(np.asarray(t_s, dtype=float), (n,))
        out = np.empty(n, dtype=_dtype(ws_wind_sample))
        fn = getattr(_L(), fname)
        PD = ctypes.POINTER(ctypes.c_double)
        pbase, obase = pos.ctypes.data, out.ctypes.data
        osz = ctypes.sizeof(ws_wind_sample)
        with _pin(self, kind=Wind) as h:
            for k in range(n):
                # the library writes each sample straight into its row
                _cb_clear()
                rc = fn(h, float(ts[k]), ctypes.cast(pbase + 24 * k, PD),
                        ws_wind_sample.from_address(obase + k * osz))
                if rc < 0:
                    p = pos[k]
                    _raise_status(rc, "%s at point %d: t = %g s, pos_ned = "
                                  "(%g, %g, %g) m" % (strerror(rc), k, ts[k],
                                                      p[0], p[1], p[2]),
                                  fname)
        return WindSample(out["wind_ned_mps"].copy(),
                          out["grad_ned_ps"].reshape(n, 3, 3).copy(),
                          out["dwdt_ned_mps2"].copy())

    def _sample1(self, t, p, fname):
        s = ws_wind_sample()
        _cb_clear()
        with _pin(self, kind=Wind) as h:
            rc = getattr(_L(), fname)(h, t, _dvec(p, 3, "pos_ned_m"),
                                      ctypes.byref(s))
        if rc < 0:
            _raise_status(rc, "%s at t = %g s, pos_ned = (%g, %g, %g) m" %
                          (strerror(rc), t, p[0], p[1], p[2]), fname)
        return _sample_to_tuple(s)

    def __repr__(self):
        return "Wind(%s)" % ("closed" if self.closed else self.kind)


def shear_terms(wind, t_s, pos_ned_m, vel_air_body_mps, euler_rad,
                omega_body_radps, config=None):
    """ws_shear_terms_at: the wind-shear terms for a host with its own
    equations.  Returns a dict of numpy arrays (field names of
    ws_shear_terms; 'wind' is a dict of the sample after the options)."""
    _want(wind, Wind, "wind")
    with _pin(wind) as wh:
        return _shear_terms_at(wh, t_s, pos_ned_m, vel_air_body_mps,
                               euler_rad, omega_body_radps, config)


def _shear_terms_at(whandle, t_s, pos_ned_m, vel_air_body_mps, euler_rad,
                    omega_body_radps, config):
    # shear_terms on a library pointer (a Sim passes its wind's, which it
    # may still use after the Wind was closed from Python)
    out = ws_shear_terms()
    _cb_clear()
    rc = _L().ws_shear_terms_at(
        whandle, config, float(t_s), _dvec(pos_ned_m, 3, "pos_ned_m"),
        _dvec(vel_air_body_mps, 3, "vel_air_body_mps"),
        _dvec(euler_rad, 3, "euler_rad"),
        _dvec(omega_body_radps, 3, "omega_body_radps"), ctypes.byref(out))
    if rc < 0:
        _raise_status(rc, None, "ws_shear_terms_at")
    d = struct_to_dict(out)
    g = d["wind"]["grad_ned_ps"]
    d["wind"]["grad_ned_ps"] = g.reshape(3, 3)
    return d


MB_MODELS = {"oseguera_bowles": _lib.WS_MB_OSEGUERA_BOWLES,
             "ob": _lib.WS_MB_OSEGUERA_BOWLES, "vicroy": _lib.WS_MB_VICROY}


class MicroburstCell(_lib.ws_microburst_cell):
    """ws_microburst_cell from ws_microburst_cell_init(model), then the
    keyword fields: MicroburstCell('vicroy', radius_m=800,
    peak_outflow_mps=15, center_ned_m=(0, 2000, 0))."""
    __slots__ = ()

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


Wind.microburst = classmethod(_microburst)


Wind.jaws_analytic = classmethod(_jaws_analytic)


def jaws_snapshot_time(k):
    """Seconds after midnight MDT of snapshot k = 0..3 (ValueError for
    another k; the C call returns NaN)."""
    t = _L().ws_jaws_snapshot_time(_i32(k, "snapshot index"))
    if t != t:
        raise ValueError("no JAWS snapshot %r (0..3)" % (k,))
    return t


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
    rc = _L().ws_jaws_path_get(_cstr(name, "path name"), p)
    if rc < 0:
        raise WindshearError(rc, "no JAWS path named %r" % name,
                             "ws_jaws_path_get")
    return struct_to_dict(p)


def path_diagnostics(wind, t_s, start_ned_m, heading_rad, gamma_rad,
                     airspeed_mps, ds_m, n):
    """ws_path_diagnostics: n points along a straight path, as a numpy
    structured array with ws_path_point's fields (out['f_factor'],
    out['wind']['wind_ned_mps'] (n, 3), out['status'], ...)."""
    # checked here, before the array is sized: ctypes would wrap an n
    # beyond int32 to another number than the array holds
    n = _i32(n, "n")
    _want(wind, Wind, "wind", none_ok=False)
    pts = (_lib.ws_path_point * max(n, 1))()
    err = ws_error()
    _cb_clear()
    with _pin(wind) as wh:
        rc = _L().ws_path_diagnostics(
            wh, float(t_s), _dvec(start_ned_m, 3, "start_ned_m"),
            float(heading_rad), float(gamma_rad), float(airspeed_mps),
            float(ds_m), n, pts, ctypes.byref(err))
    if rc < 0:
        _raise_err(rc, err, "ws_path_diagnostics")
    _cb_check_interrupt()   # a point's callback failure is its status
    return np.frombuffer(bytes(pts), dtype=_dtype(_lib.ws_path_point))[:n] \
        .copy()


TURB_SEVERITY = {"none": _lib.WS_TURB_NONE, "light": _lib.WS_TURB_LIGHT,
                 "moderate": _lib.WS_TURB_MODERATE,
                 "severe": _lib.WS_TURB_SEVERE}


TURB_FORMS = {"dryden": _lib.WS_TURB_DRYDEN,
              "von_karman": _lib.WS_TURB_VON_KARMAN}


TURB_CLOCKS = {"track": _lib.WS_TURB_CLOCK_TRACK,
               "time": _lib.WS_TURB_CLOCK_TIME}


def turb_w20(severity):
    """W20 (m/s) of a MIL-F-8785C severity ('light', 'moderate', ...;
    ValueError for an unknown one, for which the C call returns NaN)."""
    w = _L().ws_turb_w20_mps(_enum(TURB_SEVERITY, severity, "severity"))
    if w != w:
        raise ValueError("no MIL-F-8785C severity %r" % (severity,))
    return w


def turb_mil_low_altitude(height_m, w20_mps):
    """MIL-F-8785C low-altitude sigma (3,) and L (3,) as a dict."""
    out = _lib.ws_turb_mil_scales()
    rc = _L().ws_turb_mil_low_altitude(float(height_m), float(w20_mps), out)
    if rc < 0:
        raise WindshearError(rc, "height %g m, W20 %g m/s: %s" % (
            height_m, w20_mps, strerror(rc)), "ws_turb_mil_low_altitude")
    return struct_to_dict(out)


def turb_mil_scales_at(height_m, severity, form="dryden"):
    """MIL-F-8785C sigma (3,) and L (3,) as a dict at any height 0 .. 80000
    ft (24384 m), by severity ('light', 'moderate', 'severe') and form
    ('dryden' or 'von_karman'); ws_turb_mil_scales_at.  Use with
    TurbParams(use_custom=1, sigma_mps=..., scale_m=...) above 1000 ft."""
    out = _lib.ws_turb_mil_scales()
    rc = _L().ws_turb_mil_scales_at(
        float(height_m), _enum(TURB_SEVERITY, severity, "severity"),
        _enum(TURB_FORMS, form, "form"), out)
    if rc < 0:
        raise WindshearError(rc, "height %g m: %s" % (height_m, strerror(rc)),
                             "ws_turb_mil_scales_at")
    return struct_to_dict(out)


class TurbParams(_lib.ws_turb_params):
    """ws_turb_params (ws_turb_params_init) + keyword fields; form and
    clock also accept 'dryden'/'von_karman' and 'track'/'time'."""
    __slots__ = ()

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
    __slots__ = ()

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
    with _pin(self, kind=Wind) as h:
        rc = getattr(_L(), fn)(h, out)
    if rc < 0:
        raise WindshearError(rc, "%s wind has no turbulence info" %
                             self.kind, fn)
    return struct_to_dict(out)


def _gusts_at(self, t_s, pos_ned_m):
    """MIL turbulence gusts in path axes: (u_g, v_g, w_g, p_g, q_g, r_g)."""
    out = (ctypes.c_double * 6)()
    with _pin(self, kind=Wind) as h:
        rc = _L().ws_turb_gusts_at(h, float(t_s),
                                   _dvec(pos_ned_m, 3, "pos_ned_m"), out)
    if rc < 0:
        raise WindshearError(rc, "%s wind: %s" % (self.kind, strerror(rc)),
                             "ws_turb_gusts_at")
    return _arr(out)


Wind.turbulence_mil = classmethod(_turb_mil)


Wind.turbulence_field = classmethod(_turb_field)


Wind.turb_info = _turb_info


Wind.gusts_at = _gusts_at
