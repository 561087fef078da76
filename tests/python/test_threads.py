"""One Sim per thread (the header's threading contract): ctypes releases
the GIL in library calls, so threads interleave freely; each thread's
result must be bit-identical to the same flight run serially, with the
C wind field shared between the threads."""
import threading

import numpy as np

import windshear as ws
from conftest import needs

pytestmark = needs("ws_sim_create", "ws_step", "ws_wind_create_microburst")


def flight(wind, k, out=None):
    x = ws.make_state(vel=(68.0 + k, 0.0, 5.0), euler=(0.0, 0.05, 0.1 * k),
                      pos=(-2000.0, 300.0 * k, -400.0), thrust=5e4)
    sim = ws.Sim(ws.Aircraft.generic(), wind, None, x)
    tr = sim.run(400, 0.02, ws.Controls(thrust_cmd=5e4), air=False)
    if out is not None:
        out[k] = tr.x
    return tr.x


def test_threads_match_serial():
    wind = ws.Wind.microburst(ws.MicroburstCell("ob", peak_outflow_mps=15.0))
    serial = [flight(wind, k) for k in range(4)]
    out = {}
    ths = [threading.Thread(target=flight, args=(wind, k, out))
           for k in range(4)]
    for t in ths:
        t.start()
    for t in ths:
        t.join()
    for k in range(4):
        assert np.array_equal(out[k], serial[k])


@needs("ws_scenario_create", "ws_jaws_synth")
def test_parallel_map_scenarios_match_serial():
    grid = ws.Grid.jaws_synth("5AU1847")
    wind = grid.wind(outside="clamp")          # shared, immutable
    pa = ws.Aircraft.builtin("PA")

    def one(path):
        sc = ws.Scenario(ws.ScenarioSpec("approach", path=path, classify=1),
                         pa, wind)
        r = sc.run()
        return r["severity"], r["n_flights"], sc.trajectory(0)

    paths = ["AB", "CD", "GH", "KL"]
    serial = [one(p) for p in paths]
    par = ws.parallel_map(one, paths, workers=4)
    for a, b in zip(serial, par):
        assert a[:2] == b[:2] and np.array_equal(a[2], b[2])


def test_parallel_map_order_and_errors():
    assert ws.parallel_map(lambda k: k * k, range(7), workers=3) == \
        [k * k for k in range(7)]
    import pytest

    def bad(k):
        if k == 2:
            raise ValueError("item 2")
        return k
    with pytest.raises(ValueError):
        ws.parallel_map(bad, range(4), workers=2)
