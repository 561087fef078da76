"""Handle lifetimes: close() (or the end of a `with` block) on a handle
that another live handle borrows (a grid under its wind, a wind under a
sim, a scenario or a sum) makes the Python object unusable at once but
frees the library object only when the last borrower is freed.  Before,
the library object was freed at once and the borrower crashed the
process; those reproducers run in a subprocess so that a regression
fails one test instead of killing the runner."""
import gc
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import windshear as ws
from conftest import REPO, needs
from windshear import _lib

pytestmark = needs("ws_sim_create", "ws_wind_create_grid", "ws_jaws_synth",
                   "ws_wind_create_sum")

X0 = "ws.make_state(vel=(70, 0, 4), euler=(0, .05, 0), pos=(0, 0, -300), " \
    "thrust=6e4)"

# Each snippet used a freed library object before the fix (SIGSEGV).
CRASHERS = {
    "grid_closed_under_its_wind": """
        g = ws.Grid.jaws_synth("5AU1847")
        w = g.wind(outside="clamp")
        g.close()
        print(repr(g), w.sample(0.0, [-5850, 5250, -300]).wind[1])
        """,
    "wind_closed_by_with_under_a_sim": """
        with ws.Wind.constant([5, 0, 0]) as w:
            sim = ws.Sim(ws.Aircraft.generic(), w, None, %s)
        sim.step(0.05, ws.Controls(thrust_cmd=6e4))
        print(repr(w), sim.air_data()["wind"]["wind_ned_mps"][0])
        """ % X0,
    "wind_closed_under_a_scenario": """
        w = ws.Grid.jaws_synth("5AU1847").wind(outside="clamp")
        sc = ws.Scenario(ws.ScenarioSpec(path="AB", time_limit_s=5.0),
                         ws.Aircraft.builtin("PA"), w)
        w.close()
        print(repr(w), sc.run()["outcome_name"])
        """,
    "part_closed_under_a_sum": """
        a = ws.Wind.constant([1, 0, 0])
        s = ws.Wind.sum(a, ws.Wind.constant([0, 2, 0]))
        a.close()
        print(repr(a), s.sample(0.0, [0, 0, -10]).wind[0])
        """,
    # A call in flight pins its handles: closing one from inside the call
    # (a callback here; another thread in practice) used to free the sim
    # or wind under the running library code.
    "sim_closed_inside_its_own_run": """
        box = []
        def fn(t, p):
            if t > 0.1 and box:
                box.pop().close()
            return [2.0, 0.0, 0.0]
        sim = ws.Sim(ws.Aircraft.generic(), ws.Wind.callback(fn), None, %s)
        box.append(sim)
        tr = sim.run(10, 0.05, ws.Controls(thrust_cmd=6e4))
        try:
            sim.step(0.05)
        except ValueError as e:
            print("(closed)", len(tr), e)
        """ % X0,
    "wind_closed_inside_its_own_sample": """
        box = []
        def fn(t, p):
            if t > 2.5 and box:
                box.pop().close()
            return [t, 0.0, 0.0]
        w = ws.Wind.callback(fn)
        box.append(w)
        s = w.sample(np.arange(6.0), np.zeros((6, 3)))
        print(repr(w), s.wind[:, 0].tolist())
        """,
    "sim_closed_by_another_thread_while_running": """
        import threading
        sim = ws.Sim(ws.Aircraft.generic(),
                     ws.Grid.jaws_synth("5AU1847").wind(outside="clamp"),
                     None, %s)
        runs = []
        def fly():
            try:
                while True:
                    runs.append(len(sim.run(20, 0.05,
                                            ws.Controls(thrust_cmd=6e4))))
                    sim.set_state(%s)
            except ValueError:
                pass
        th = threading.Thread(target=fly)
        th.start()
        while not runs:
            pass
        sim.close()
        th.join()
        print("(closed)", len(runs) > 0)
        """ % (X0, X0),
    # The sim's wind is pinned with the sim (review of session 12): a
    # callback that replaces the wind and closes the old one used to free
    # it under ws_shear_terms_at, or under its own sum_sample.
    "wind_replaced_and_closed_inside_a_run_with_shear": """
        w1 = ws.Wind.callback(lambda t, p: [2.0, 0.0, 0.0])
        w2 = ws.Wind.constant([1.0, 0.0, 0.0])
        sim = ws.Sim(ws.Aircraft.generic(), w1, None, %s)
        done = []
        def ctl(t, x):
            if t > 0.1 and not done:
                done.append(1)
                sim.set_wind(w2)
                w1.close()
            return ws.Controls(thrust_cmd=6e4)
        tr = sim.run(10, 0.05, ctl, shear=True)
        print(repr(w1), len(tr))
        """ % X0,
    "sum_replaced_and_closed_by_its_own_part": """
        box = []
        def fn(t, p):
            if t > 0.1 and box:
                sim, S, w2 = box.pop()
                sim.set_wind(w2)
                S.close()
            return [2.0, 0.0, 0.0]
        S = ws.Wind.sum(ws.Wind.callback(fn), ws.Wind.constant([0, 1, 0]))
        w2 = ws.Wind.constant([1.0, 0.0, 0.0])
        sim = ws.Sim(ws.Aircraft.generic(), S, None, %s)
        box.append((sim, S, w2))
        tr = sim.run(10, 0.05, ws.Controls(thrust_cmd=6e4))
        print(repr(S), len(tr))
        """ % X0,
    # a sweep's borrowed scenario read from another thread while on_done
    # returns: the library frees it then, so the trampoline waits for the
    # call in flight
    "borrowed_scenario_read_by_another_thread": """
        import sys, threading
        sys.setswitchinterval(1e-6)
        pa = ws.Aircraft.builtin("PA")
        jobs = [(ws.ScenarioSpec(path="AB", time_limit_s=20.0), pa, None)] * 4
        readers = []
        def reader(sc):
            try:
                while True:
                    sc.trajectory(0)
            except ValueError:
                pass
        def hook(i, sc, res):
            th = threading.Thread(target=reader, args=(sc,))
            readers.append(th)
            th.start()
            sc.trajectory(0)
        for k in range(10):
            ws.sweep(jobs, 1, on_done=hook)
        for th in readers:
            th.join()
        print("(closed)", len(readers))
        """,
}


@pytest.mark.parametrize("name", sorted(CRASHERS))
def test_closing_a_borrowed_handle_does_not_crash(name):
    env = dict(os.environ, PYTHONPATH=os.path.join(REPO, "python"))
    code = "import numpy as np\nimport windshear as ws\n" + \
        textwrap.dedent(CRASHERS[name])
    p = subprocess.run([sys.executable, "-c", code], env=env,
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, (p.returncode, p.stderr[-2000:])
    assert "(closed)" in p.stdout


@pytest.fixture
def frees(monkeypatch):
    """Record every ws_*_free call (name) and still free."""
    # objects of earlier tests in reference cycles (a callback that refers
    # to its sim) are collected first, not in the middle of this test
    gc.collect()
    L = _lib.lib()
    log = []
    for name in ("ws_grid_free", "ws_wind_free", "ws_sim_free",
                 "ws_scenario_free"):
        real = getattr(L, name)

        def spy(p, _real=real, _name=name):
            log.append(_name)
            return _real(p)
        monkeypatch.setattr(L, name, spy)
    return log


def test_close_defers_the_free_until_the_last_borrower_is_freed(frees):
    g = ws.Grid.jaws_synth("5AU1847")
    w = g.wind(outside="clamp")
    sim = ws.Sim(ws.Aircraft.generic(), w, None,
                 ws.make_state(vel=(70, 0, 4), euler=(0, .05, 0),
                               pos=(-5850, 5250, -300), thrust=6e4))
    g.close()
    w.close()
    assert frees == []                 # both still used by the sim
    with pytest.raises(ValueError, match="Grid is closed"):
        g.desc
    with pytest.raises(ValueError, match="Wind is closed"):
        w.sample(0.0, [0, 0, -300])
    assert "closed" in repr(g) and "closed" in repr(w)
    sim.run(5, 0.05, ws.Controls(thrust_cmd=6e4), shear=True)
    assert np.isfinite(sim.shear_terms()["wind_dot_body_mps2"]).all()
    sim.close()                        # the sim, then what it borrowed
    assert frees == ["ws_sim_free", "ws_wind_free", "ws_grid_free"]
    g.close()
    w.close()                          # idempotent: nothing freed twice
    del sim, w, g
    assert frees == ["ws_sim_free", "ws_wind_free", "ws_grid_free"]


def test_an_open_borrowed_handle_is_freed_with_its_python_object(frees):
    g = ws.Grid.jaws_synth("5AU1847")
    w = g.wind()
    w.close()
    assert frees == ["ws_wind_free"]   # nothing borrows the wind
    g.close()
    assert frees == ["ws_wind_free", "ws_grid_free"]
    w2 = ws.Wind.constant([1, 0, 0])
    s = ws.Wind.sum(w2, ws.Wind.constant([0, 1, 0]))
    w2.close()
    assert frees.count("ws_wind_free") == 1
    del s                              # refcount: the sum and its parts
    assert frees.count("ws_wind_free") == 4


def test_close_during_a_call_frees_at_its_end(frees):
    """A handle closed while a call on it runs is freed when the call
    returns, not under it (the callback closes the sim mid-run)."""
    seen = []

    def fn(t, p):
        if t > 0.1 and sim is not None and not sim.closed:
            sim.close()
            seen.append(list(frees))   # nothing freed yet: run() pins it
        return [0.0, 0.0, 0.0]

    sim = None
    sim = ws.Sim(ws.Aircraft.generic(), ws.Wind.callback(fn), None,
                 ws.make_state(vel=(70, 0, 4), euler=(0, .05, 0),
                               pos=(0, 0, -300), thrust=6e4))
    tr = sim.run(10, 0.05, ws.Controls(thrust_cmd=6e4))
    assert len(tr) == 11               # the run finished
    assert seen == [[]]
    assert frees == ["ws_sim_free"]    # (its wind is open: not freed)
    with pytest.raises(ValueError, match="Sim is closed"):
        sim.step(0.05)


def test_an_error_in_a_call_that_closed_its_sim_is_the_error():
    """A wind callback that closes the sim and then fails: run() raises the
    callback's error with the trajectory so far, not "Sim is closed" (the
    message is read through the call's pinned pointer)."""
    box = []

    def fn(t, p):
        if t > 0.1:
            if box:
                box.pop().close()
            raise RuntimeError("field failed")
        return [2.0, 0.0, 0.0]

    sim = ws.Sim(ws.Aircraft.generic(), ws.Wind.callback(fn), None,
                 ws.make_state(vel=(70, 0, 4), euler=(0, .05, 0),
                               pos=(0, 0, -300), thrust=6e4))
    box.append(sim)
    with pytest.raises(ws.WindshearError) as ei:
        sim.run(10, 0.05, ws.Controls(thrust_cmd=6e4))
    assert "field failed" in str(ei.value)
    assert len(ei.value.trajectory) >= 2
    assert sim.closed


def test_set_wind_releases_a_closed_wind(frees):
    w1 = ws.Wind.constant([3, 0, 0])
    sim = ws.Sim(wind=w1, state=ws.make_state(vel=(70, 0, 4),
                                              pos=(0, 0, -300)))
    w1.close()
    assert frees == []
    sim.set_wind(ws.Wind.constant([0, 0, 0]))
    assert frees == ["ws_wind_free"]   # the sim no longer uses w1
    with pytest.raises(ValueError, match="closed"):
        sim.set_wind(w1)
