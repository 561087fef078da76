"""Control laws, paths, approach/takeoff scenarios and the library's
parallel scenario sweeps."""
import ctypes
import threading
import time

import numpy as np

from . import _lib
from ._lib import (STATUS, ws_error)
from ._core import (_L, WindshearError, _raise_err, _raise_status,
                    _cb_clear, _cb_check_interrupt, struct_to_dict,
                    _scratch_call, _safe_init,
                    Controls, Aircraft, _Handle, _enum, _set_fields,
                    NETCDF_LOCK, _pin, _want, _i32, _cstr, _cpath)
from .wind import Wind


PHASES = {"approach": _lib.WS_PHASE_APPROACH, "takeoff": _lib.WS_PHASE_TAKEOFF}


OUTCOMES = {v: k for k, v in vars(_lib).items()
            if k.startswith("WS_OUTCOME_")}


def approach_table41(aircraft_name):
    """Table 4.1 approach trim of an aircraft ("PA", "EJ", "STOL"; prefix
    match): (airspeed m/s, glide slope rad)."""
    v, g = ctypes.c_double(), ctypes.c_double()
    rc = _L().ws_approach_table41(_cstr(aircraft_name, "aircraft name"),
                                  ctypes.byref(v),
                                  ctypes.byref(g))
    if rc < 0:
        raise WindshearError(rc, "no Table 4.1 row for %r" % aircraft_name,
                             "ws_approach_table41")
    return v.value, g.value


def control_gains(aircraft_name=None, phase="approach"):
    """Table 4.2 gains (SI) as a ws_control_gains: for an aircraft name
    ("PA", "EJ", "STOL"; prefix match) and phase, or the PA landing
    column when aircraft_name is None."""
    g = _safe_init(_lib.ws_control_gains(), "ws_control_gains_init")
    if aircraft_name is None:
        return g
    rc = _L().ws_control_gains_table42(_cstr(aircraft_name, "aircraft name"),
                                       _enum(PHASES, phase, "phase"), g)
    if rc < 0:
        raise WindshearError(rc, "no Table 4.2 column for %r (%s)" %
                             (aircraft_name, phase),
                             "ws_control_gains_table42")
    return g


class ControlInput(_lib.ws_control_input):
    """ws_control_input (ws_control_input_init) with keyword fields."""
    __slots__ = ()

    def __init__(self, **fields):
        super().__init__()
        _safe_init(self, "ws_control_input_init")
        _set_fields(self, fields, "ws_control_input")


class Autopilot(_lib.ws_autopilot):
    """The control laws of Eq. 4.6-4.9 (ws_autopilot).

    Autopilot(aircraft=None, gains=None, **fields): gains None takes the
    Table 4.2 column for the aircraft's name; fields (trim, theta_ref_rad,
    airspeed_ref_mps, ...) are set after ws_autopilot_init."""
    __slots__ = ()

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
    return _L().ws_outcome_name(_i32(outcome, "outcome")).decode()


def severity_name(severity):
    return _L().ws_severity_name(_i32(severity, "severity")).decode()


def severity_classify(left_cone, ga15_outcome, ga20_outcome):
    return int(_L().ws_severity_classify(_i32(left_cone, "left_cone"),
                                         _i32(ga15_outcome, "ga15_outcome"),
                                         _i32(ga20_outcome, "ga20_outcome")))


def path_preset(name, phase="approach"):
    """ws_path of a Table 5.1-5.2 path ("AB", "CD", ...)."""
    p = _safe_init(_lib.ws_path(), "ws_path_init")
    rc = _L().ws_path_preset(_cstr(name, "path name"),
                             _enum(PHASES, phase, "phase"), p)
    if rc < 0:
        raise WindshearError(rc, "no path preset %r" % name,
                             "ws_path_preset")
    return p


class ScenarioSpec(_lib.ws_scenario_spec):
    """ws_scenario_spec from ws_scenario_spec_init(phase), then fields:
    ScenarioSpec('approach', path='CD', dt_s=0.05, classify=1).
    path may be a preset name or a ws_path; sim a Config."""
    __slots__ = ()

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


def _errmsg_of(h):
    """ws_scenario_errmsg through a pinned pointer."""
    m = _L().ws_scenario_errmsg(h)
    return m.decode("utf-8", "replace") if m else ""


class Scenario(_Handle):
    """An approach or takeoff (ws_scenario) flown by the library's control
    laws: Scenario(spec, aircraft=None, wind=None); run(); results (dict);
    trajectory(flight) -> (n, WS_TRAJ_NCOLS) array; columns(flight) ->
    dict of named columns."""

    _free_name = "ws_scenario_free"

    def __init__(self, spec=None, aircraft=None, wind=None):
        super().__init__(None)
        # one thread at a time in the library on a scenario (its run
        # writes the tables the accessors read): reentrant, for callbacks
        self._lock = threading.RLock()
        _want(spec, _lib.ws_scenario_spec, "spec")
        _want(aircraft, _lib.ws_aircraft, "aircraft")
        _want(wind, Wind, "wind")
        self.spec = spec if spec is not None else ScenarioSpec()
        self.aircraft = aircraft if aircraft is not None \
            else Aircraft.generic()
        self._wind = wind
        out = ctypes.c_void_p()
        err = ws_error()
        _cb_clear()                  # the trim samples the wind
        with _pin(wind) as wh:       # until the scenario borrows it
            rc = _L().ws_scenario_create(self.spec, self.aircraft, wh,
                                         ctypes.byref(out), ctypes.byref(err))
            if rc < 0:
                _raise_err(rc, err, "ws_scenario_create")
            self._own(out.value, [wind] if wind is not None else [])
        _cb_check_interrupt()

    @property
    def errmsg(self):
        with self._lock, _pin(self, kind=Scenario) as h:
            return _errmsg_of(h)

    def _check(self, rc, func, h=None):
        """Raise for rc < 0, with the message read through h, the call's
        pinned pointer (the scenario may have been closed meanwhile)."""
        if rc < 0:
            _raise_status(rc, (_errmsg_of(h) if h is not None
                               else self.errmsg) or None, func)
        return rc

    def run(self):
        """Fly (primary flight, and go-around re-runs when classifying).
        Returns the results dict."""
        _cb_clear()
        with self._lock, _pin(self, kind=Scenario) as h:
            self._check(_L().ws_scenario_run(h), "ws_scenario_run", h)
        # a flight whose wind callback raised ends "failed" (WS_OK): a
        # Ctrl-C there must still stop the caller
        _cb_check_interrupt()
        return self.results

    @property
    def results(self):
        r = _lib.ws_scenario_results()
        r.struct_size = ctypes.sizeof(r)
        with self._lock, _pin(self, kind=Scenario) as h:
            self._check(_L().ws_scenario_get_results(h, r),
                        "ws_scenario_get_results", h)
        d = struct_to_dict(r)
        d.pop("struct_size", None)
        d["outcome_name"] = outcome_name(r.outcome)
        d["severity_name"] = severity_name(r.severity)
        return d

    def trajectory(self, flight=0):
        """Flight 0 (primary), 1 (15 deg go-around) or 2 (20 deg): a copy
        of the (n, WS_TRAJ_NCOLS) table, or None if not flown."""
        n = ctypes.c_int32()
        # the table is the scenario's memory
        with self._lock, _pin(self, kind=Scenario) as h:
            p = _L().ws_scenario_trajectory(h, _i32(flight, "flight"),
                                            ctypes.byref(n))
            if not p:
                return None
            return np.ctypeslib.as_array(
                p, shape=(n.value, _lib.WS_TRAJ_NCOLS)).copy()

    def columns(self, flight=0):
        """The trajectory as {column name: (n,) array}."""
        t = self.trajectory(flight)
        if t is None:
            return None
        return {name: t[:, i] for i, name in enumerate(traj_column_names())}

    def write_csv(self, path, flight=0):
        err = ws_error()
        with self._lock, _pin(self, kind=Scenario) as h:
            rc = _L().ws_scenario_write_csv(h, _i32(flight, "flight"),
                                            _cpath(path),
                                            ctypes.byref(err))
        if rc < 0:
            _raise_err(rc, err, "ws_scenario_write_csv")

    def write_netcdf(self, path, flight=0):
        err = ws_error()
        with self._lock, NETCDF_LOCK, _pin(self, kind=Scenario) as h:
            rc = _L().ws_scenario_write_netcdf(h, _i32(flight, "flight"),
                                               _cpath(path),
                                               ctypes.byref(err))
        if rc < 0:
            _raise_err(rc, err, "ws_scenario_write_netcdf")


class _BorrowedScenario(Scenario):
    """A scenario handle owned by the library (valid only inside a sweep's
    on_done hook); never freed from Python.  sweep() closes it when on_done
    returns, because the library frees the scenario then."""

    _free_name = None

    def __init__(self, ptr):   # noqa: skip Scenario.__init__
        _Handle.__init__(self, ptr)
        self._wind = None
        self._lock = threading.RLock()

    def _closed_message(self):
        return ("the scenario passed to a sweep's on_done is valid only "
                "inside on_done (the library frees it when on_done returns):"
                " copy what you need there, e.g. scenario.trajectory(0)")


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
    there, and only there: once on_done returns the scenario raises
    ValueError); an exception in it makes that job WS_E_CALLBACK.
    Returns a list of dicts, one per job: the results (as Scenario.results)
    plus 'status' and 'error' (the job's message, "" if it ran)."""
    jobs = list(jobs)
    n = len(jobs)
    checked = []
    for i, job in enumerate(jobs):
        # the library reads these through raw pointers: the wrong kind of
        # struct or handle would be read past its end
        try:
            spec, ac, wind = job
        except (TypeError, ValueError):
            raise TypeError("job %d: a (spec, aircraft, wind) tuple, not %r"
                            % (i, job)) from None
        _want(spec, _lib.ws_scenario_spec, "job %d's spec" % i, False)
        _want(ac, _lib.ws_aircraft, "job %d's aircraft" % i)
        _want(wind, Wind, "job %d's wind" % i)
        checked.append((spec, ac if ac is not None else Aircraft.generic(),
                        wind))
    jobs = checked
    # The winds stay pinned from before their pointers are read until the
    # library's threads are done with them, even if another thread closes
    # one meanwhile.
    with _pin(*[w for _, _, w in jobs if w is not None]):
        return _sweep_pinned(jobs, n, threads, on_done)


def _sweep_pinned(jobs, n, threads, on_done):
    arr = (_lib.ws_sweep_job * max(n, 1))()
    keep = []
    for i, (spec, ac, wind) in enumerate(jobs):
        # through the scratch buffer like every struct_size *_init: a
        # grown library struct gives WS_E_VERSION instead of being written
        # over the next job
        job = _safe_init(_lib.ws_sweep_job(), "ws_sweep_job_init",
                         spec.phase)
        ctypes.memmove(ctypes.addressof(job.spec), ctypes.addressof(spec),
                       ctypes.sizeof(_lib.ws_scenario_spec))
        job.aircraft = ctypes.cast(ctypes.pointer(ac),
                                   ctypes.POINTER(_lib.ws_aircraft))
        job.wind = wind._ptr if wind is not None else None   # pinned
        arr[i] = job
        keep.append((spec, ac, wind))
    # The library strides out[] by its own sizeof(ws_scenario_results):
    # room for a struct up to twice the mirror's lets the struct_size
    # check below report a grown one instead of it being written past the
    # array (the header asks for arrays sized with this header).
    rsize = ctypes.sizeof(_lib.ws_scenario_results)
    out_buf = ctypes.create_string_buffer(2 * rsize * max(n, 1))
    out = (_lib.ws_scenario_results * max(n, 1)).from_buffer(out_buf)
    status = (ctypes.c_int32 * max(n, 1))()
    job_err = (ws_error * max(n, 1))()
    err = ws_error()
    hook = ctypes.cast(None, _lib.ws_sweep_done_fn)
    errors = {}
    if on_done is not None:
        def trampoline(user, index, sc, res):
            borrowed = None
            try:
                r = struct_to_dict(res[0])
                r["outcome_name"] = outcome_name(res[0].outcome)
                r["severity_name"] = severity_name(res[0].severity)
                borrowed = _BorrowedScenario(sc)
                on_done(int(index), borrowed, r)
                return 0
            except BaseException as e:  # never unwind through C
                errors[int(index)] = e
                return 1
            finally:
                # the library frees sc after this returns: a reference
                # kept by on_done must raise, not read freed memory, and
                # a call another thread has in flight on it must end
                # first (a pin cannot defer a free the library makes)
                if borrowed is not None:
                    borrowed.close()
                    while borrowed._users:
                        time.sleep(1e-4)
        hook = _lib.ws_sweep_done_fn(trampoline)
    _cb_clear()
    rc = _L().ws_sweep_run(arr, n, _i32(threads, "threads"), hook, out, status,
                           job_err, ctypes.byref(err))
    if rc < 0:
        _raise_err(rc, err, "ws_sweep_run")
    for i in range(n):
        if out[i].struct_size != rsize:
            raise WindshearError(STATUS["WS_E_VERSION"], "ws_sweep_run wrote "
                                 "ws_scenario_results with struct_size %d "
                                 "but the Python mirror has %d bytes: "
                                 "bindings and library differ" % (
                                     out[i].struct_size, rsize),
                                 "ws_sweep_run")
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
