"""The simulation handle, trajectories, trim and linear modes, and a
thread-pool map for sweeps."""
import ctypes
import threading

import numpy as np

from . import _lib
from ._lib import (STATUS_NAME, ws_state, ws_controls, ws_air_data,
                   ws_shear_terms, ws_error)
from ._core import (_L, STATE_INDEX, NSTATE_ALL, WindshearError, _raise_err,
                    _raise_status, _cb_clear, _cb_store, struct_to_dict,
                    _dtype, _safe_init, _to_cstate, _from_cstate, Controls,
                    _to_ccontrols, Aircraft, Config, _Handle, _enum, _pin,
                    _want, _i32)
from .wind import Wind, _shear_terms_at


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


def _errmsg_of(h):
    """ws_sim_errmsg through a pinned pointer."""
    m = _L().ws_sim_errmsg(h)
    return m.decode("utf-8", "replace") if m else ""


class _ForceBlock(ctypes.Structure):
    """A force model's fin with its own copies of what fin points to."""
    _fields_ = [("fin", _lib.ws_force_in), ("state", ws_state),
                ("controls", ws_controls), ("air", ws_air_data)]


class _FinRaw(ctypes.Structure):
    """ws_force_in with its pointers as plain addresses (ints)."""
    _fields_ = [("t_s", ctypes.c_double), ("state", ctypes.c_void_p),
                ("controls", ctypes.c_void_p), ("air", ctypes.c_void_p),
                ("aircraft", ctypes.c_void_p)]


assert [f[0] for f in _FinRaw._fields_] == \
    [f[0] for f in _lib.ws_force_in._fields_]
assert _ForceBlock.fin.offset == 0
# the force callback with raw addresses: no ctypes pointer objects to
# build on each of the four calls a step
_force_fn_raw = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p,
                                 ctypes.c_void_p, ctypes.c_void_p)
_OFF = (_ForceBlock.state.offset, _ForceBlock.controls.offset,
        _ForceBlock.air.offset)
_SIZE = (ctypes.sizeof(ws_state), ctypes.sizeof(ws_controls),
         ctypes.sizeof(ws_air_data))


class Sim(_Handle):
    """A simulation handle (ws_sim).

    Sim(aircraft=None, wind=None, config=None, state=None)
      aircraft  Aircraft / ws_aircraft (None: the generic transport); copied
      wind      Wind or None (still air); borrowed, kept alive here
      config    Config / ws_sim_config (None: ws_sim_config_init defaults);
                copied, so changing it afterwards does not change the sim
    """

    _free_name = "ws_sim_free"

    def __init__(self, aircraft=None, wind=None, config=None, state=None):
        super().__init__(None)
        _want(aircraft, _lib.ws_aircraft, "aircraft")
        _want(wind, Wind, "wind")
        _want(config, _lib.ws_sim_config, "config")
        self.aircraft = aircraft if aircraft is not None \
            else Aircraft.generic()
        # Our own copy, as ws_sim_create takes one: run(shear=True) and
        # shear_terms pass it to ws_shear_terms_at, and must agree with the
        # sim even if the caller changes its Config afterwards.
        self._config = Config.from_buffer_copy(
            config if config is not None else Config())
        self._wind = wind
        self._force = None
        # One thread at a time in the library on this sim (the header's
        # contract; the C sim is not thread-safe): every call holds the
        # lock, reentrant for callbacks that call the sim.  _depth counts
        # the calls in progress on this thread (the lock's holder), so a
        # force model replaced from inside a call can be kept until the
        # outermost call ends.
        self._lock = threading.RLock()
        self._depth = 0
        self._retired = []   # replaced force thunks, possibly still running
        out = ctypes.c_void_p()
        err = ws_error()
        with _pin(wind) as wh:       # until the sim borrows it
            rc = _L().ws_sim_create(self._config, self.aircraft, wh,
                                    ctypes.byref(out), ctypes.byref(err))
            if rc < 0:
                _raise_err(rc, err, "ws_sim_create")
            self._own(out.value, [wind] if wind is not None else [])
        if state is not None:
            self.set_state(state)

    @property
    def config(self):
        """A copy of the configuration the sim was created with (changing
        it does not change the sim)."""
        return Config.from_buffer_copy(self._config)

    # -- errors
    @property
    def errmsg(self):
        with self._lock, _pin(self, kind=Sim) as h:
            return _errmsg_of(h)

    def _check(self, rc, func, h=None):
        """Raise for rc < 0.  h: the pinned pointer of the call, whose
        message is read through it (the sim may have been closed during
        the call, and the error must not turn into "Sim is closed")."""
        if rc < 0:
            _raise_status(rc, (_errmsg_of(h) if h is not None
                               else self.errmsg) or None, func)
        return rc

    def _call(self, func, *args):
        """func(handle, *args) checked; callbacks may run in it."""
        _cb_clear()
        lock = self._lock
        lock.acquire()
        self._depth += 1
        try:
            with _pin(self, borrowed=(self._wind,), kind=Sim) as h:
                rc = getattr(_L(), func)(h, *args)
                return rc if rc >= 0 else self._check(rc, func, h)
        finally:
            self._depth -= 1
            if self._retired and not self._depth:
                self._retired = []    # no call left that could be in one
            lock.release()

    # -- wind and force model
    @property
    def wind(self):
        return self._wind

    def set_wind(self, wind):
        _want(wind, Wind, "wind")
        with _pin(wind) as wh:       # until the sim borrows it
            self._call("ws_sim_set_wind", wh)
            old, self._wind = self._wind, wind
            # the new wind first: set_wind(sim.wind) must not free it
            self._borrow([wind] if wind is not None else [])
            self._unborrow([old] if old is not None else [])

    def set_force_model(self, fn):
        """fn(fin, fout) with fin a ws_force_in (fin.air[0].alpha_rad,
        fin.state[0], fin.controls[0], fin.aircraft[0]) and fout a
        ws_force_out to fill (body axes, N and N m, gravity excluded);
        return None or 0 for success.  builtin_force(fin, fout) calls the
        library's model.  fn=None restores the built-in model.

        fin and fout live in memory owned by Python, refilled from the
        library before each call (fout is copied back when fn returns): a
        model that keeps them reads the latest call's values, never freed
        memory.  Another thread's set_force_model waits for the sim's call
        in progress (the sim's lock); a model replaced from inside a call
        stays alive until that call ends."""
        if fn is None:
            with self._lock:   # the C swap and the Python one together
                self._call("ws_sim_set_force_model",
                           ctypes.cast(None, _lib.ws_force_fn), None)
                self._retire(None)
            return
        if not callable(fn):
            raise TypeError("a force model is callable fn(fin, fout) or "
                            "None, not %s" % type(fn).__name__)
        # fin and fout are Python-owned copies, not views of the library's
        # stack: a model that keeps them must not read freed memory later.
        # One block per call holds fin and the structs it points to (fin
        # keeps the block alive); the aircraft never changes in a sim, so
        # it is copied once.
        # fin and fout live in Python-owned blocks, one per nesting level
        # (a model that calls the sim re-enters), made once and refilled on
        # each call: a model that keeps them reads the latest call's values
        # later, never the library's freed stack.
        memmove, addressof = ctypes.memmove, ctypes.addressof
        out_size = ctypes.sizeof(_lib.ws_force_out)
        (o_st, o_ct, o_air), (s_st, s_ct, s_air) = _OFF, _SIZE
        blocks, level = [], [0]

        def new_block(src):
            blk = _ForceBlock()
            a = addressof(blk)
            dst = _FinRaw.from_address(a)
            dst.state, dst.controls, dst.air = a + o_st, a + o_ct, a + o_air
            blk.ac = _lib.ws_aircraft()    # the sim's: it never changes
            memmove(addressof(blk.ac), src.aircraft, ctypes.sizeof(blk.ac))
            dst.aircraft = addressof(blk.ac)
            blk.out = _lib.ws_force_out()
            blk.views = (dst, blk.fin, blk.out, a, addressof(blk.out))
            return blk

        def trampoline(user, pin, pout):
            lv = level[0]
            level[0] = lv + 1
            try:
                src = _FinRaw.from_address(pin)
                if lv == len(blocks):
                    blocks.append(new_block(src))
                dst, fin, fout, a, ao = blocks[lv].views
                dst.t_s = src.t_s
                memmove(a + o_st, src.state, s_st)
                memmove(a + o_ct, src.controls, s_ct)
                memmove(a + o_air, src.air, s_air)
                memmove(ao, pout, out_size)
                r = fn(fin, fout)
                rc = 0 if r is None else _i32(r, "the force model's result")
                memmove(pout, ao, out_size)
                return rc
            except BaseException as e:  # never unwind through C
                _cb_store("Python force model", e)
                return 1
            finally:
                level[0] = lv

        raw = _force_fn_raw(trampoline)
        cfn = ctypes.cast(raw, _lib.ws_force_fn)
        # the C swap and the Python one under one hold of the lock: two
        # threads swapping must not leave C with a thunk Python dropped
        with self._lock:
            self._call("ws_sim_set_force_model", cfn, None)
            self._retire((raw, cfn, fn))

    def _retire(self, new):
        """Install new as self._force, with the lock held by the caller
        (set_force_model, around the C swap too): no other thread is in a
        call, so only a call of this thread can be inside the old model
        (it replaced itself, or a callback replaced it); then the old thunk
        is kept until the outermost call ends (_call, run)."""
        old, self._force = self._force, new
        if self._depth > 0 and old is not None:
            self._retired.append(old)

    # -- state
    def set_state(self, x):
        """Set the 15-vector state (validated by the library)."""
        self._call("ws_sim_set_state", _to_cstate(x))

    def get_state(self):
        s = ws_state()
        self._call("ws_sim_get_state", s)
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
        return self._call("ws_step", float(dt_s), _to_ccontrols(controls))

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
        n_in = n
        try:
            n = int(n)
        except (OverflowError, TypeError, ValueError):
            n = -1
        if isinstance(n_in, bool) or n != n_in or n < 0:
            raise ValueError("n = %r steps: a whole number >= 0" % (n_in,))
        if callable(controls) and not isinstance(controls, ws_controls):
            get_u = lambda k, t, x: _to_ccontrols(controls(t, x))  # noqa
        else:
            sched = None
            if controls is not None and not isinstance(
                    controls, (ws_controls, dict)):
                a = np.asarray(controls, dtype=float)
                if a.ndim == 2:
                    if a.shape != (n, 5) or n == 0:
                        raise ValueError("control schedule must be (n, 5) "
                                         "with n >= 1")
                    sched = [_to_ccontrols(r) for r in a]
            if sched is not None:
                get_u = lambda k, t, x: sched[min(k, n - 1)]  # noqa
            else:
                u0 = _to_ccontrols(controls)
                get_u = lambda k, t, x: u0  # noqa
        # the whole run holds the sim's lock (another thread's calls on it
        # wait) and is pinned with its wind (another thread's close()
        # defers the free to its end)
        with self._lock:
            self._depth += 1
            try:
                return self._run_pinned(n, dt_s, get_u, air, stop_on_event,
                                        shear)
            finally:
                self._depth -= 1
                if not self._depth and self._retired:
                    self._retired = []

    def _run_pinned(self, n, dt_s, get_u, air, stop_on_event, shear):
        wind = self._wind
        with _pin(self, borrowed=(wind,), kind=Sim) as h:
            L = _L()
            xs = np.empty((n + 1, NSTATE_ALL))
            xds = np.full((n + 1, NSTATE_ALL), np.nan) if air else None
            adt = _dtype(ws_air_data)
            airs = np.zeros(n + 1, dtype=adt) if air else None
            sdt = _dtype(ws_shear_terms)
            shs = np.zeros(n + 1, dtype=sdt) if shear else None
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
                    self._check(rc, func, h)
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
                    _cb_clear()
                    rc = deriv(h, ws_state.from_address(xa), u,
                               ws_state.from_address(xdbase + k * xsz),
                               ws_air_data.from_address(abase + k * asz))
                    if rc < 0:
                        fail(rc, "ws_derivatives", True)
                if shear:
                    x = xs[k]
                    _cb_clear()
                    # the wind the sim flies now: a controls function may
                    # have called set_wind (the run's own wind is pinned
                    # already; another one is pinned for the call)
                    w = self._wind
                    with _pin(borrowed=(w,) if w is not wind else ()):
                        rc = shear_at(w._cptr if w is not None else None,
                                      self._config, x[0],
                                      ctypes.cast(xa + 10 * dsz, PD),
                                      ctypes.cast(xa + 1 * dsz, PD),
                                      ctypes.cast(xa + 7 * dsz, PD),
                                      ctypes.cast(xa + 4 * dsz, PD),
                                      ws_shear_terms.from_address(
                                          sbase + k * ssz))
                    if rc < 0:
                        fail(rc, "ws_shear_terms_at", True)

            self._check(get_state(h, ws_state.from_address(xbase)),
                        "ws_sim_get_state", h)
            while k < n:
                u = get_u(k, xs[k, 0], xs[k])
                evaluate(k, u)
                _cb_clear()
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
            return Trajectory(xs[:, 0].copy(), xs,
                              airs[:k + 1] if air else None,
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
        self._call("ws_derivatives", xs, u, xdot, ad if air else None)
        d = _from_cstate(xdot)
        return (d, struct_to_dict(ad)) if air else d

    def air_data(self, controls=None):
        """ws_sim_air_data at the current state, as a dict."""
        ad = ws_air_data()
        self._call("ws_sim_air_data", _to_ccontrols(controls), ad)
        return struct_to_dict(ad)

    def shear_terms(self, x=None):
        """ws_shear_terms_at with this sim's wind and config at state x
        (default: the current state)."""
        # a whole state (15 numbers, checked): a slice of one would be
        # read at the wrong offsets
        x = self.get_state() if x is None else _from_cstate(_to_cstate(x))
        wind = self._wind
        with _pin(self, borrowed=(wind,), kind=Sim):   # refuse a closed sim
            return _shear_terms_at(
                wind._cptr if wind is not None else None, x[0],
                x[10:13], x[1:4], x[7:10], x[4:7], self._config)


def builtin_force(fin, fout):
    """The library's built-in force model (ws_force_builtin) from inside a
    Python force model.  Returns its int result."""
    return _L().ws_force_builtin(None, ctypes.byref(fin), ctypes.byref(fout))


TRIM_SURFACES = {"stabilizer": _lib.WS_TRIM_STABILIZER,
                 "elevator": _lib.WS_TRIM_ELEVATOR}


class TrimResult(_lib.ws_trim_result):
    """ws_trim_result; .x is the trimmed state as a 15-vector and .u the
    trimmed Controls."""
    __slots__ = ()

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


def parallel_map(fn, items, workers=None):
    """[fn(item) for item in items] on a thread pool (default: one thread
    per core).  ctypes releases the GIL during library calls, so work done
    in long library calls (Scenario.run) runs in parallel; Sim.run does
    not speed up, its per-step Python loop holds the GIL (doc/python.md,
    Threads: use processes for that).  fn must build its own Sim/Scenario
    (one handle per thread); Wind and Grid objects may be shared.  Results
    keep the order of items; the first exception is re-raised."""
    import os
    from concurrent.futures import ThreadPoolExecutor
    items = list(items)
    workers = workers or os.cpu_count() or 1
    if workers <= 1 or len(items) <= 1:
        return [fn(it) for it in items]
    with ThreadPoolExecutor(max_workers=min(workers, len(items))) as ex:
        return list(ex.map(fn, items))
