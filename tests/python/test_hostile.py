"""Hostile input from Python: every case here once crashed, corrupted
memory or silently did something else (an adversarial audit, session 13).
Each must now raise a clear Python exception and leave objects usable, or
behave as documented."""
import copy
import ctypes
import pickle
import threading

import numpy as np
import pytest

import windshear as ws
from windshear import _lib
from conftest import needs

pytestmark = needs("ws_sim_create", "ws_step", "ws_path_diagnostics",
                   "ws_sweep_run", "ws_grid_create")


def state():
    return ws.make_state(vel=(70.0, 0.0, 4.0), euler=(0.0, 0.05, 0.0),
                         pos=(0.0, 0.0, -300.0), thrust=6e4)


# ---- handles: no second owner, no raw pointers, the right kind --------
def test_handles_refuse_copy_and_pickle():
    objs = [ws.Wind.constant([1.0, 0, 0]), ws.Sim(), ws.Grid.jaws_synth()]
    for o in objs:
        for f in (copy.copy, copy.deepcopy, pickle.dumps):
            with pytest.raises(TypeError):
                f(o)
    # still usable after the refusals, and closed exactly once
    assert objs[0].sample(0.0, [0, 0, -100]).wind[0] == 1.0
    for o in objs:
        o.close()
        o.close()


def test_handles_are_not_built_from_raw_pointers():
    with pytest.raises(TypeError):
        ws.Wind(5)
    with pytest.raises(TypeError):
        ws.Grid(5)


def test_wrong_kind_of_handle_is_a_type_error():
    g = ws.Grid.jaws_synth()
    w = ws.Wind.constant([0.0, 0, 0])
    with pytest.raises(TypeError):
        ws.Sim(wind=g)               # used to segfault in the first step
    sim = ws.Sim(state=state())
    with pytest.raises(TypeError):
        sim.set_wind(g)
    with pytest.raises(TypeError):
        ws.Wind.sum(w, g)
    with pytest.raises(TypeError):
        ws.Grid.join_time(g, w)
    with pytest.raises(TypeError):
        ws.Sim(config=ws.Aircraft.generic())
    with pytest.raises(TypeError):
        ws.path_diagnostics(g, 0, (0, 0, -300), 0, -0.05, 70, 10, 5)
    sim.step(0.05)                   # the sim is untouched and flies


# ---- integers: range-checked, never wrapped modulo 2**32 --------------
def test_integers_out_of_int32_are_refused():
    w = ws.Wind.constant([0.0, 0, 0])
    with pytest.raises(ValueError):
        # the array was sized for 1 point, the library told 50: overflow
        ws.path_diagnostics(w, 0, (0, 0, -300), 0, -0.05, 70, 10,
                            -(2 ** 32) + 50)
    g = ws.Grid.jaws_synth("ALL")
    assert g.get_var("u", 1).shape == g.shape
    for bad in (2 ** 32 + 1, -(2 ** 31) - 1):
        with pytest.raises(ValueError):
            g.get_var("u", bad)
    with pytest.raises(ValueError):
        g.get_var("u", 1.9)          # int() used to cut it to 1
    with pytest.raises(ValueError):
        g.get_var(2 ** 32 + 2)       # an enum given as an int
    with pytest.raises(ValueError):
        ws.Grid.create((2 ** 32 + 2, 2, 2), [0.0])
    with pytest.raises(ValueError):
        ws.to_si(1.0, 2 ** 32 + 1)
    with pytest.raises(ValueError):
        ws.trim(ws.Aircraft.generic(), max_iter=2 ** 32)
    assert ws.jaws_snapshot_time(1.0) == ws.jaws_snapshot_time(1)


def test_struct_integer_fields_and_typos():
    cfg = ws.Config()
    with pytest.raises(ValueError):
        cfg.deriv_mode = 2 ** 32     # used to store 0
    with pytest.raises(ValueError):
        ws.Config(density_mode=2 ** 40)
    with pytest.raises(AttributeError):
        cfg.max_substeps_s = 0.001   # typo of max_substep_s: ignored before
    ac = ws.Aircraft.generic()
    with pytest.raises(AttributeError):
        ac.mass = 1000.0             # mass_kg
    assert cfg.deriv_mode == ws.Config().deriv_mode
    cfg.deriv_mode = np.int64(1)     # numpy integers are integers
    assert cfg.deriv_mode == 1


# ---- names and paths --------------------------------------------------
def test_nul_bytes_and_path_types(tmp_path):
    with pytest.raises(ValueError):
        ws.Aircraft.builtin("PA\0junk")
    with pytest.raises(ValueError):
        ws.Grid.load(str(tmp_path / "x.wsg") + "\0.bak")
    with pytest.raises(TypeError):
        ws.Grid.load(None)           # opened a file named "None" before
    g = ws.Grid.jaws_synth()
    p = tmp_path / "g.wsg"
    g.save(p)                        # os.PathLike
    g2 = ws.Grid.load(bytes(p))      # bytes: opened "b'...'" before
    assert g2.shape == g.shape
    with pytest.raises(ValueError):
        g.save(str(p) + "\0.orig")
    assert ws.Aircraft.builtin(b"PA").mass_kg == \
        ws.Aircraft.builtin("PA").mass_kg


def test_aircraft_repr_with_a_name_that_is_not_utf8():
    ac = ws.Aircraft.generic()
    ac.name = b"\xff\xfeX"
    assert "mass_kg" in repr(ac)


# ---- errors -----------------------------------------------------------
def test_windshear_error_pickles():
    with pytest.raises(ws.WindshearError) as ei:
        ws.Aircraft.builtin("no such aircraft")
    e = pickle.loads(pickle.dumps(ei.value))
    assert (e.code, e.message, e.func, str(e)) == \
        (ei.value.code, ei.value.message, ei.value.func, str(ei.value))


def test_keyboard_interrupt_in_a_callback_is_itself():
    def field(t, p):
        raise KeyboardInterrupt
    w = ws.Wind.callback(field)
    with pytest.raises(KeyboardInterrupt):
        w.sample(0.0, [0.0, 0.0, -100.0])
    sim = ws.Sim(wind=w, state=state())
    x0 = sim.get_state()
    with pytest.raises(KeyboardInterrupt):
        sim.step(0.05)
    assert np.array_equal(sim.get_state(), x0)


# ---- shapes -----------------------------------------------------------
def test_wrong_shapes_raise():
    w = ws.Wind.constant([1.0, 2.0, -3.0])
    with pytest.raises(ValueError):
        w.sample(0.0, np.arange(12.0).reshape(3, 4))
    with pytest.raises(ValueError):
        w.sample(0.0, np.zeros((2, 2, 3)))
    sim = ws.Sim(wind=w, state=state())
    x = sim.get_state()
    with pytest.raises(ValueError):
        sim.shear_terms(x[1:])       # read at the wrong offsets before
    assert np.array_equal(sim.shear_terms(x)["wind_body_mps"],
                          sim.shear_terms()["wind_body_mps"])


# ---- force models -----------------------------------------------------
def test_force_model_may_keep_its_arguments():
    # fin/fout are Python-owned and refilled on each call: kept, they are
    # still readable after the run (they used to be views of the library's
    # stack: a crash or garbage), and show the latest call's values
    kept = []

    def model(fin, fout):
        kept.append((fin, fout, fin.t_s, fin.air[0].alpha_rad))
        return ws.builtin_force(fin, fout)

    sim = ws.Sim(state=state())
    sim.set_force_model(model)
    sim.run(5, 0.02)
    assert len(kept) >= 5 * 4        # RK4: four evaluations a step
    last_t, last_alpha = kept[-1][2], kept[-1][3]
    for fin, fout, t, alpha in kept:
        assert fin.t_s == last_t and fin.air[0].alpha_rad == last_alpha
        assert fin.aircraft[0].mass_kg == sim.aircraft.mass_kg
        assert np.isfinite(fout.force_body_N[0])
    sim.set_force_model(None)
    del model
    assert kept[0][0].state[0].vel_air_body_mps[0] > 0   # still alive


def test_force_model_that_reenters_the_sim():
    # a model that evaluates the sim inside its own call gets a second
    # block: the outer call's inputs are not overwritten under it
    sim = ws.Sim(state=state())
    seen = []

    def model(fin, fout):
        t, alpha = fin.t_s, fin.air[0].alpha_rad
        if len(seen) < 1:
            seen.append(None)
            sim.derivatives()        # re-enters this model
        assert (fin.t_s, fin.air[0].alpha_rad) == (t, alpha)
        return ws.builtin_force(fin, fout)

    sim.set_force_model(model)
    sim.step(0.02)


def test_force_model_result_and_type_checked():
    sim = ws.Sim(state=state())
    with pytest.raises(TypeError):
        sim.set_force_model(5)
    sim.step(0.02)                   # still the built-in model
    sim.set_force_model(lambda fin, fout: 2 ** 32)   # "success" before
    x0 = sim.get_state()
    with pytest.raises(ws.WindshearError):
        sim.step(0.02)
    assert np.array_equal(sim.get_state(), x0)


def test_force_model_replaced_while_a_step_is_inside_it():
    # Another thread's set_force_model waits for the step (one thread at
    # a time in the library on a sim); the step's model is never freed
    # under it.
    inside, release = threading.Event(), threading.Event()
    errors = []

    def slow(fin, fout):
        inside.set()
        release.wait(10)
        return ws.builtin_force(fin, fout)

    sim = ws.Sim(state=state())
    sim.set_force_model(slow)

    def run(f):
        try:
            f()
        except Exception as e:       # pragma: no cover - reported below
            errors.append(e)

    a = threading.Thread(target=run, args=(lambda: sim.step(0.02),))
    a.start()
    assert inside.wait(10)
    b = threading.Thread(target=run, args=(lambda: sim.set_force_model(
        lambda fin, fout: ws.builtin_force(fin, fout)),))
    b.start()
    b.join(0.3)
    assert b.is_alive()              # waiting for the step
    del slow
    release.set()
    a.join(10)
    b.join(10)
    assert not a.is_alive() and not b.is_alive() and not errors
    sim.step(0.02)                   # the new model


def test_force_model_replacing_itself_inside_its_call():
    calls = []
    sim = ws.Sim(state=state())

    def second(fin, fout):
        calls.append(2)
        return ws.builtin_force(fin, fout)

    def first(fin, fout):
        calls.append(1)
        sim.set_force_model(second)  # inside its own call: kept alive
        return ws.builtin_force(fin, fout)

    sim.set_force_model(first)
    del first
    sim.step(0.02)
    sim.step(0.02)
    assert calls[0] == 1 and set(calls[1:]) == {2}
    assert sim._retired == []        # dropped when the step ended


# ---- run(shear=True) follows set_wind ---------------------------------
def test_run_shear_follows_set_wind():
    w_old, w_new = ws.Wind.constant([5.0, 0, 0]), ws.Wind.constant([-7.0, 0, 0])
    sim = ws.Sim(None, w_old, None, state())

    def ctl(t, x):
        if t > 0.05 and sim.wind is w_old:
            sim.set_wind(w_new)
        return ws.Controls(thrust_cmd=6e4)

    tr = sim.run(10, 0.02, ctl, shear=True)
    a = tr.air["wind"]["wind_ned_mps"][:, 0]
    s = tr.shear["wind"]["wind_ned_mps"][:, 0]
    assert np.array_equal(a, s)
    assert a[0] == 5.0 and a[-1] == -7.0


# ---- sweeps -----------------------------------------------------------
def test_sweep_checks_its_jobs():
    spec = ws.ScenarioSpec("approach", path="AB", dt_s=0.1)
    with pytest.raises(TypeError):
        ws.sweep([(spec, ws.Controls(), None)])   # read past a Controls
    with pytest.raises(TypeError):
        ws.sweep([(ws.Controls(), None, None)])
    with pytest.raises(TypeError):
        ws.sweep([(spec, None)])
    with pytest.raises(TypeError):
        ws.sweep([(spec, None, ws.Grid.jaws_synth())])
    with pytest.raises(ValueError):
        ws.sweep([(spec, None, None)], threads=2 ** 32)
    assert _lib.ws_aircraft is not None


def test_lookups_raise_instead_of_nan():
    assert np.isfinite(ws.jaws_snapshot_time(3))
    with pytest.raises(ValueError):
        ws.jaws_snapshot_time(7)
    assert ws.turb_w20("moderate") > ws.turb_w20("light")


def test_raw_library_calls_check_their_integers():
    # the low layer too (ctypes reports from_param's error as
    # ArgumentError; the wrappers check first and raise ValueError)
    L = _lib.lib()
    with pytest.raises(ctypes.ArgumentError, match="out of range"):
        L.ws_strerror(2 ** 32 - 3)   # ctypes alone would pass -3
    assert L.ws_strerror(-3) == L.ws_strerror(np.int64(-3))
    with pytest.raises(ctypes.ArgumentError, match="must be an integer"):
        L.ws_strerror("-3")
    with pytest.raises(ValueError):
        ws.turb_w20(9)


def test_keyboard_interrupt_where_the_library_absorbs_the_failure():
    # a scenario whose wind fails ends "failed" (WS_OK), a path point
    # gets a status: Ctrl-C in the callback must still stop the caller
    def field(t, p):
        if t > 1.0:
            raise KeyboardInterrupt
        return np.zeros(3)
    w = ws.Wind.callback(field)
    sc = ws.Scenario(ws.ScenarioSpec("approach", path="AB", dt_s=0.1),
                     ws.Aircraft.builtin("PA"), w)
    with pytest.raises(KeyboardInterrupt):
        sc.run()
    with pytest.raises(KeyboardInterrupt):
        ws.path_diagnostics(w, 2.0, (0, 0, -300), 0, -0.05, 70, 10, 5)
    assert ws.path_diagnostics(w, 0.0, (0, 0, -300), 0, 0, 70, 10, 3) \
        .shape == (3,)


def test_unbound_methods_check_their_handle():
    g = ws.Grid.jaws_synth()
    with pytest.raises(TypeError):
        ws.Wind.time_shift(g, 5.0)   # segfaulted
    with pytest.raises((TypeError, AttributeError)):
        ws.Wind.sample(g, 0.0, [0, 0, -100])
    with pytest.raises((TypeError, AttributeError)):
        ws.Sim.step(g, 0.02)
    with pytest.raises((TypeError, AttributeError)):
        ws.Sim.errmsg.fget(g)


def test_mirror_structs_copy_and_pickle_by_value():
    for o in (ws.Config(case="B"), ws.Controls(0.1, 0, 0, 0, 5e4),
              ws.Aircraft.builtin("PA"), ws.ScenarioSpec("takeoff"),
              ws.TurbParams()):
        for c in (copy.copy(o), copy.deepcopy(o),
                  pickle.loads(pickle.dumps(o))):
            assert type(c) is type(o) and bytes(c) == bytes(o)
            assert c is not o
    with pytest.raises(ValueError):
        pickle.dumps(_lib.ws_force_in())   # pointers: refused, as ctypes


def test_error_pickles_with_its_trajectory():
    sim = ws.Sim(wind=ws.Grid.jaws_synth().wind(outside="error"),
                 state=ws.make_state(vel=(70, 0, 0), pos=(-1e5, 0, -300)))
    with pytest.raises(ws.WindshearError) as ei:
        sim.run(3, 0.05)
    e = pickle.loads(pickle.dumps(ei.value))
    assert np.array_equal(e.trajectory.x, ei.value.trajectory.x)


def test_strings_are_not_integers():
    cfg = ws.Config()
    for bad in ("1", b"1"):
        with pytest.raises(TypeError):
            cfg.deriv_mode = bad
    with pytest.raises(TypeError):
        ws.strerror(" -3 ")
    assert ws.Config(case=b"B").deriv_mode == ws.Config(case="B").deriv_mode
