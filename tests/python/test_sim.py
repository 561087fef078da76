"""The simulation handle from Python: reproducibility, the constant-wind
invariance of the air-relative motion, callback winds and force models
through ctypes, the derivative function against ws_step, transactional
errors, and the numpy shapes of what Sim.run returns."""
import math

import numpy as np
import pytest

import windshear as ws
from conftest import needs

pytestmark = needs("ws_sim_create", "ws_step", "ws_derivatives")

DEG = math.pi / 180.0


def start_state(z=-600.0):
    # The same start as tests/test_sim.c: a descending, slightly pitched,
    # slightly rolling-in transport at 600 m.
    return ws.make_state(vel=(69.0, 0.0, 8.0), omega=(0.0, 0.01, 0.0),
                         euler=(0.0, 2.0 * DEG, 0.3), pos=(0.0, 0.0, z),
                         thrust=50000.0)


CONTROLS = ws.Controls(elevator_rad=-2.0 * DEG, aileron_rad=1.0 * DEG,
                       thrust_cmd=50000.0)


def wavy(t, X):
    """A wind varying in space and time with its exact gradient and dW/dt
    (the field of tests/test_sim.c)."""
    k = 2.0 * math.pi / 2500.0
    W = np.array([8.0 * math.sin(k * X[0] + 0.03 * t) + 0.01 * X[2],
                  0.004 * X[0], 4.0 * math.cos(k * X[1])])
    G = np.zeros((3, 3))
    G[0, 0] = 8.0 * k * math.cos(k * X[0] + 0.03 * t)
    G[0, 2] = 0.01
    G[1, 0] = 0.004
    G[2, 1] = -4.0 * k * math.sin(k * X[1])
    D = np.array([0.24 * math.cos(k * X[0] + 0.03 * t), 0.0, 0.0])
    return W, G, D


def fly(wind=None, config=None, n=150, dt=0.02, controls=CONTROLS, **kw):
    sim = ws.Sim(ws.Aircraft.generic(), wind, config, start_state(), **kw)
    return sim, sim.run(n, dt, controls)


def test_run_is_reproducible_bit_for_bit():
    _, a = fly(ws.Wind.callback(wavy))
    _, b = fly(ws.Wind.callback(wavy))
    assert np.array_equal(a.x, b.x)
    assert a.air.tobytes() == b.air.tobytes()


def test_run_shapes_and_fields():
    sim, tr = fly(n=40)
    assert tr.x.shape == (41, 15) and tr.t.shape == (41,)
    assert np.array_equal(tr.t, tr.x[:, 0])
    assert tr.t[-1] == pytest.approx(40 * 0.02, rel=1e-12)
    assert tr.air.shape == (41,)
    assert tr.air["wind"]["grad_ned_ps"].shape == (41, 9)
    assert tr.air["omega_rel_body_radps"].shape == (41, 3)
    assert tr["z"].shape == (41,) and tr["z"][0] == -600.0
    assert np.array_equal(sim.get_state(), tr.x[-1])
    assert tr.status == 0 and tr.event is None
    # air data agree with the state they belong to
    V = np.linalg.norm(tr.x[:, 1:4], axis=1)
    assert np.allclose(tr.air["airspeed_mps"], V, rtol=1e-14)
    assert np.allclose(tr.air["alpha_rad"], np.arctan2(tr["w"], tr["u"]),
                       rtol=1e-14)
    assert np.allclose(tr.air["height_m"], -tr["z"], rtol=0, atol=0)


def test_constant_wind_shifts_ground_track_by_Wt():
    # Constant density: the air-relative motion must not depend on the
    # altitude change a vertical wind adds.
    W = np.array([6.0, -4.0, 1.5])
    cfg = ws.Config(density_mode=ws._lib.WS_DENSITY_CONSTANT,
                    density_kgpm3=1.1)
    _, still = fly(None, cfg, n=500, dt=0.02)
    _, windy = fly(ws.Wind.constant(W), cfg, n=500, dt=0.02)
    air_rel = list(range(1, 10)) + [13, 14]     # u..psi, thrust states
    assert np.allclose(windy.x[:, air_rel], still.x[:, air_rel],
                       rtol=1e-10, atol=1e-10)
    shift = windy.x[:, 10:13] - still.x[:, 10:13]
    assert np.allclose(shift, np.outer(still.t, W), rtol=0, atol=1e-8)
    # the aircraft really manoeuvred (the test is not trivially static)
    assert np.ptp(still["theta"]) > 1e-3 and np.ptp(still["psi"]) > 1e-3


def test_callback_constant_wind_equals_constant_wind_bit_for_bit():
    W = [5.0, 2.0, -1.0]
    _, a = fly(ws.Wind.constant(W))
    _, b = fly(ws.Wind.callback(lambda t, p: (np.array(W), None)))
    assert np.array_equal(a.x, b.x)


def test_python_force_model_through_builtin_is_bit_identical():
    calls = []

    def model(fin, fout):
        calls.append(fin.t_s)
        return ws.builtin_force(fin, fout)

    _, ref = fly(ws.Wind.callback(wavy), n=30)
    sim = ws.Sim(ws.Aircraft.generic(), ws.Wind.callback(wavy), None,
                 start_state())
    sim.set_force_model(model)
    tr = sim.run(30, 0.02, CONTROLS)
    assert np.array_equal(tr.x, ref.x)
    assert len(calls) >= 30 * 4            # RK4: four evaluations a step
    sim.set_force_model(None)              # back to the built-in model
    sim.step(0.02, CONTROLS)


def test_python_force_model_sees_library_air_data():
    seen = {}

    def model(fin, fout):
        a = fin.air[0]
        seen["V"] = a.airspeed_mps
        seen["mass"] = fin.aircraft[0].mass_kg
        seen["de"] = fin.controls[0].elevator_rad
        seen["u"] = fin.state[0].vel_air_body_mps[0]
        return ws.builtin_force(fin, fout)

    sim = ws.Sim(state=start_state())
    sim.set_force_model(model)
    sim.derivatives(controls=CONTROLS)
    assert seen["V"] == pytest.approx(math.hypot(69.0, 8.0), rel=1e-14)
    assert seen["mass"] == sim.aircraft.mass_kg
    assert seen["de"] == CONTROLS.elevator_rad and seen["u"] == 69.0


def test_python_rk4_on_derivatives_matches_ws_step():
    # A host that keeps its own integrator: classic RK4 over
    # ws_derivatives must reproduce ws_step (one substep per step).
    dt = 0.05
    cfg = ws.Config(max_substep_s=dt)
    wind = ws.Wind.callback(wavy)
    sim = ws.Sim(ws.Aircraft.generic(), wind, cfg, start_state())
    x = start_state()
    for _ in range(20):
        k1 = sim.derivatives(x, CONTROLS)
        k2 = sim.derivatives(x + 0.5 * dt * k1, CONTROLS)
        k3 = sim.derivatives(x + 0.5 * dt * k2, CONTROLS)
        k4 = sim.derivatives(x + dt * k3, CONTROLS)
        x = x + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
        sim.step(dt, CONTROLS)
    ref = sim.get_state()
    assert np.allclose(x, ref, rtol=1e-12, atol=1e-12)


def test_derivatives_and_air_data():
    sim = ws.Sim(state=start_state())
    xdot, air = sim.derivatives(controls=CONTROLS, air=True)
    assert xdot.shape == (15,) and xdot[0] == 1.0
    assert air["airspeed_mps"] == pytest.approx(math.hypot(69.0, 8.0))
    assert air["wind"]["grad_ned_ps"].shape == (9,)
    # position rate is the inertial velocity L_BE^T V in still air
    L = ws.dcm_body_from_ned(start_state()[7:10])
    assert np.allclose(xdot[10:13], L.T @ start_state()[1:4], rtol=1e-14)
    ad = sim.air_data(CONTROLS)
    assert ad["alpha_rad"] == pytest.approx(math.atan2(8.0, 69.0), rel=1e-14)


def test_shear_terms_constant_wind():
    W = np.array([4.0, -3.0, 2.0])
    wind = ws.Wind.constant(W)
    sim = ws.Sim(wind=wind, state=start_state())
    st = sim.shear_terms()
    x = start_state()
    L = ws.dcm_body_from_ned(x[7:10])
    assert np.allclose(st["wind_body_mps"], L @ W, rtol=1e-14, atol=1e-14)
    assert np.allclose(st["vel_inertial_ned_mps"], L.T @ x[1:4] + W,
                       rtol=1e-14)
    assert not st["omega_wind_ned_radps"].any()
    assert st["wind"]["grad_ned_ps"].shape == (3, 3)
    # total derivative in body axes of a constant W_E: -omega x W_B
    assert np.allclose(st["wind_dot_body_mps2"],
                       -np.cross(x[4:7], L @ W), atol=1e-14)


def test_shear_terms_linear_field_earth_rate():
    # Eq. 2.6: dW/dt total = G Xdot_E + dW/dt partial
    wind = ws.Wind.callback(wavy)
    x = start_state()
    st = ws.shear_terms(wind, 3.0, x[10:13], x[1:4], x[7:10], x[4:7])
    W, G, D = wavy(3.0, x[10:13])
    Xdot = st["vel_inertial_ned_mps"]
    assert np.allclose(st["wind_dot_ned_mps2"], G @ Xdot + D, rtol=1e-12,
                       atol=1e-14)
    # (1/2) curl W
    curl = np.array([G[2, 1] - G[1, 2], G[0, 2] - G[2, 0], G[1, 0] - G[0, 1]])
    assert np.allclose(st["omega_wind_ned_radps"], 0.5 * curl, atol=1e-15)


# ------------------------------------------------------------ errors
def expect_unchanged(sim, fn, code):
    before = sim.get_state()
    with pytest.raises(ws.WindshearError) as e:
        fn()
    assert e.value.code == ws.STATUS[code], e.value
    assert e.value.message and e.value.message == sim.errmsg
    assert np.array_equal(sim.get_state(), before)
    return e.value


def test_bad_step_raises_with_message_and_leaves_state():
    sim = ws.Sim(state=start_state())
    sim.step(0.02, CONTROLS)
    e = expect_unchanged(sim, lambda: sim.step(0.0, CONTROLS), "WS_E_RANGE")
    assert "dt" in e.message
    expect_unchanged(sim, lambda: sim.step(float("nan"), CONTROLS),
                     "WS_E_RANGE")
    bad_u = ws.Controls(elevator_rad=float("inf"))
    expect_unchanged(sim, lambda: sim.step(0.02, bad_u), "WS_E_NONFINITE")
    sim.step(0.02, CONTROLS)               # still usable
    assert sim.errmsg == ""


def test_bad_state_raises_and_leaves_state():
    sim = ws.Sim(state=start_state())
    x = start_state()
    x[5] = float("nan")
    expect_unchanged(sim, lambda: sim.set_state(x), "WS_E_NONFINITE")
    x = start_state()
    x[8] = 95 * DEG
    e = expect_unchanged(sim, lambda: sim.set_state(x), "WS_E_RANGE")
    assert "pitch" in e.message
    x = start_state()
    x[1:4] = 0.0
    expect_unchanged(sim, lambda: sim.set_state(x), "WS_E_RANGE")
    with pytest.raises(ValueError):
        sim.set_state(np.zeros(14))


def test_failing_callback_wind_rolls_back_the_step():
    state = {"fail": False}

    def flaky(t, p):
        if state["fail"]:
            raise ZeroDivisionError("data gap")
        return wavy(t, p)

    sim = ws.Sim(wind=ws.Wind.callback(flaky), state=start_state())
    sim.step(0.02, CONTROLS)
    before = sim.get_state()
    state["fail"] = True
    with pytest.raises(ws.WindshearError) as e:
        sim.step(0.02, CONTROLS)
    assert e.value.code == ws.STATUS["WS_E_CALLBACK"]
    assert isinstance(e.value.__cause__, ZeroDivisionError)
    assert np.array_equal(sim.get_state(), before)
    state["fail"] = False
    sim.step(0.02, CONTROLS)


def test_failing_force_model_rolls_back_the_step():
    sim = ws.Sim(state=start_state())

    def broken(fin, fout):
        raise ValueError("table lookup out of range")
    sim.set_force_model(broken)
    before = sim.get_state()
    with pytest.raises(ws.WindshearError) as e:
        sim.step(0.02, CONTROLS)
    assert e.value.code == ws.STATUS["WS_E_CALLBACK"]
    assert "table lookup" in str(e.value)
    assert isinstance(e.value.__cause__, ValueError)
    assert np.array_equal(sim.get_state(), before)
    sim.set_force_model(lambda fin, fout: 1)    # plain failure code
    with pytest.raises(ws.WindshearError) as e:
        sim.step(0.02, CONTROLS)
    assert e.value.code == ws.STATUS["WS_E_CALLBACK"]


def test_create_errors():
    ac = ws.Aircraft.generic()
    ac.mass_kg = -1.0
    with pytest.raises(ws.WindshearError) as e:
        ws.Sim(ac)
    assert "mass" in e.value.message
    with pytest.raises(ws.WindshearError) as e:
        ac.check()
    assert e.value.code == ws.STATUS["WS_E_RANGE"]
    cfg = ws.Config()
    cfg.integrator = 7
    with pytest.raises(ws.WindshearError) as e:
        ws.Sim(config=cfg)
    assert e.value.code == ws.STATUS["WS_E_OPTION"]
    assert "integrator" in e.value.message
    with pytest.raises(ws.WindshearError) as e:
        ws.Config(case="Z")
    assert e.value.code == ws.STATUS["WS_E_OPTION"]
    sim = ws.Sim()
    with pytest.raises(ws.WindshearError) as e:
        sim.step(0.02)                        # no state yet
    assert e.value.code == ws.STATUS["WS_E_INVALID"]
    assert "set_state" in e.value.message


def test_case_presets():
    assert ws.Config(case="A").gradient_terms == 1
    assert ws.Config(case="B").deriv_mode == ws._lib.WS_DERIV_BACKWARD
    assert ws.Config(case="C").wind_rotation == 0
    assert ws.Config(case="D").lateral_gradients == 0
    e = ws.Config(case="E")
    assert e.gradient_terms == 0 and e.wind_rotation == 0
    assert ws.Config().wind_rotation == ws._lib.WS_ROTATION_HALF_CURL


def test_rotation_models():
    # only dW_Z/dY = g, level attitude heading north: the spanwise model
    # rolls the air at g, the half curl (Eq. 2.17) at g/2, none at 0
    g = 0.01
    G = np.zeros((3, 3))
    G[2, 1] = g

    def lin(t, X):
        return G @ np.asarray(X), G, np.zeros(3)

    wind = ws.Wind.callback(lin)
    x = start_state()
    x[7:10] = 0.0
    got = {}
    for m in ("NONE", "HALF_CURL", "SPANWISE"):
        cfg = ws.Config(wind_rotation=getattr(ws._lib, "WS_ROTATION_" + m))
        st = ws.shear_terms(wind, 0.0, x[10:13], x[1:4], x[7:10], x[4:7],
                            config=cfg)
        got[m] = np.array(st["omega_wind_body_radps"])
    assert np.array_equal(got["NONE"], [0.0, 0.0, 0.0])
    assert np.array_equal(got["HALF_CURL"], [0.5 * g, 0.0, 0.0])
    assert np.array_equal(got["SPANWISE"], [g, 0.0, 0.0])
    cfg = ws.Config(wind_rotation=3)
    with pytest.raises(ws.WindshearError) as e:
        ws.Sim(config=cfg)
    assert e.value.code == ws.STATUS["WS_E_OPTION"]
    assert "wind_rotation" in e.value.message


def test_ground_event_stops_the_run():
    sim = ws.Sim(state=start_state(z=-5.0))
    tr = sim.run(1000, 0.05, CONTROLS)
    assert tr.status == ws.STATUS["WS_EVENT_GROUND"]
    assert tr.event == "WS_EVENT_GROUND"
    assert len(tr) < 1001 and tr["z"][-1] >= 0.0 > tr["z"][-2]


def test_control_schedule_and_function():
    n = 10
    sched = np.tile([-2.0 * DEG, 1.0 * DEG, 0.0, 0.0, 50000.0], (n, 1))
    _, a = fly(n=n, controls=sched)
    _, b = fly(n=n, controls=lambda t, x: CONTROLS)
    _, c = fly(n=n)
    assert np.array_equal(a.x, c.x) and np.array_equal(b.x, c.x)
    with pytest.raises(ValueError):
        fly(n=n, controls=sched[:5])


@pytest.mark.skipif(not ws.has_feature("cvode"), reason="built without CVODE")
def test_cvode_agrees_with_rk4():
    _, rk = fly(ws.Wind.callback(wavy), n=100, dt=0.05)
    cfg = ws.Config(integrator=ws._lib.WS_INTEG_CVODE, cvode_rtol=1e-10,
                    cvode_atol=1e-10)
    _, cv = fly(ws.Wind.callback(wavy), cfg, n=100, dt=0.05)
    assert np.allclose(cv.x[:, 10:13], rk.x[:, 10:13], rtol=0, atol=1e-3)
    assert np.allclose(cv.x[:, 1:4], rk.x[:, 1:4], rtol=0, atol=1e-5)


def test_wind_can_be_replaced_and_is_kept_alive():
    sim = ws.Sim(wind=ws.Wind.constant([3, 0, 0]), state=start_state())
    sim.step(0.02, CONTROLS)
    sim.set_wind(ws.Wind.callback(wavy))
    assert sim.wind.kind == "callback"
    import gc
    gc.collect()
    sim.run(5, 0.02, CONTROLS)
    sim.set_wind(None)
    sim.step(0.02, CONTROLS)


def test_run_equals_a_manual_step_loop():
    # run() lets the library write into numpy rows directly; it must hold
    # exactly what step + get_state + air_data give one call at a time.
    wind = ws.Wind.callback(wavy)
    _, tr = fly(wind, n=25)
    sim = ws.Sim(ws.Aircraft.generic(), wind, None, start_state())
    xs, alphas, grads = [sim.get_state()], [], []
    ad = sim.air_data(CONTROLS)
    alphas.append(ad["alpha_rad"])
    grads.append(ad["wind"]["grad_ned_ps"])
    for _ in range(25):
        sim.step(0.02, CONTROLS)
        xs.append(sim.get_state())
        ad = sim.air_data(CONTROLS)
        alphas.append(ad["alpha_rad"])
        grads.append(ad["wind"]["grad_ned_ps"])
    assert np.array_equal(np.array(xs), tr.x)
    assert np.array_equal(np.array(alphas), tr.air["alpha_rad"])
    assert np.array_equal(np.array(grads), tr.air["wind"]["grad_ned_ps"])


def test_run_error_keeps_the_flown_part():
    # A grid wind that raises outside its box: the run stops with the
    # library's error and hands back the states flown before it.
    pytest.importorskip("ctypes")
    if "ws_grid_create" in ws._lib.lib().missing:
        pytest.skip("no grid API")
    z = np.zeros((3, 3, 3))
    g = ws.Grid.from_arrays(z, z, z, [0.0], origin_m=(-500, -500, 0),
                            spacing_m=(500, 500, 400))   # +-500 m, 0..800 m
    sim = ws.Sim(wind=g.wind(), state=start_state())     # leaves in ~7 s
    with pytest.raises(ws.WindshearError) as e:
        sim.run(2000, 0.05, CONTROLS)
    assert e.value.code == ws.STATUS["WS_E_OUTSIDE"]
    tr = e.value.trajectory
    assert 1 < len(tr) < 2001
    assert np.array_equal(tr.x[-1], sim.get_state())
    assert tr.air.shape == (len(tr),)
    assert np.isfinite(tr.air["airspeed_mps"][:-1]).all()
    assert 6.0 < tr.t[-1] < 9.0          # 500 m at ~70 m/s, heading 0.3


def test_callback_objects_are_freed_without_cycles():
    import gc
    import weakref
    gc.disable()
    try:
        w = ws.Wind.callback(wavy)
        sim = ws.Sim(wind=w, state=start_state())
        sim.set_force_model(lambda fin, fout: ws.builtin_force(fin, fout))
        rw, rs = weakref.ref(w), weakref.ref(sim)
        del w, sim
        assert rw() is None and rs() is None   # freed by refcount alone
    finally:
        gc.enable()


def test_run_records_derivatives_and_shear_terms():
    wind = ws.Wind.callback(wavy)
    n = 12
    sched = np.tile([-2.0 * DEG, 1.0 * DEG, 0.0, 0.0, 50000.0], (n, 1))
    sched[:, 0] += np.linspace(0, 0.02, n)            # a moving elevator
    sim = ws.Sim(ws.Aircraft.generic(), wind, None, start_state())
    tr = sim.run(n, 0.02, sched, shear=True)
    assert tr.xdot.shape == (n + 1, 15) and (tr.xdot[:, 0] == 1.0).all()
    assert tr.shear.shape == (n + 1,)
    assert tr.shear["wind"]["grad_ned_ps"].shape == (n + 1, 9)
    check = ws.Sim(ws.Aircraft.generic(), wind, None, start_state())
    for k in (0, 5, n):
        u = sched[min(k, n - 1)]                 # controls of the next step
        xd, ad = check.derivatives(tr.x[k], u, air=True)
        assert np.array_equal(tr.xdot[k], xd)
        assert tr.air["alpha_dot_radps"][k] == ad["alpha_dot_radps"]
        st = ws.shear_terms(wind, tr.t[k], tr.x[k, 10:13], tr.x[k, 1:4],
                            tr.x[k, 7:10], tr.x[k, 4:7])
        assert np.array_equal(tr.shear["wind_dot_body_mps2"][k],
                              st["wind_dot_body_mps2"])
        assert np.array_equal(tr.shear["vel_inertial_ned_mps"][k],
                              xd[10:13])
    plain = ws.Sim(ws.Aircraft.generic(), wind, None, start_state()).run(
        n, 0.02, sched, air=False)
    assert plain.xdot is None and plain.air is None and plain.shear is None
    assert np.array_equal(plain.x, tr.x)


def test_callback_error_keeps_the_library_message_and_function_name():
    def bad(t, p):
        raise KeyError("boom")
    sim = ws.Sim(wind=ws.Wind.callback(bad), state=start_state())
    with pytest.raises(ws.WindshearError) as e:
        sim.step(0.02, CONTROLS)
    assert e.value.func == "ws_step"
    assert e.value.code == ws.STATUS["WS_E_CALLBACK"]
    assert isinstance(e.value.__cause__, KeyError)
    assert e.value.message.startswith(sim.errmsg)   # the library's text
    assert "Python wind callback raised KeyError" in e.value.message


def test_stale_callback_exception_is_not_reraised_on_an_unrelated_error():
    # A scenario whose callback wind fails at t > 5 s ends "failed" without
    # an error, leaving the exception behind; a later dt = 0 step on a sim
    # using the same wind is WS_E_RANGE with the library's message only.
    if "ws_scenario_create" in ws._lib.lib().missing:
        pytest.skip("no scenario runner")

    def field(t, pos):
        if t > 5.0:
            raise RuntimeError("no data after 5 s")
        return np.zeros(3)
    w = ws.Wind.callback(field)
    sc = ws.Scenario(ws.ScenarioSpec("approach", path="AB"),
                     ws.Aircraft.builtin("PA"), w)
    assert sc.run()["outcome_name"] == "failed"
    sim = ws.Sim(ws.Aircraft.generic(), w, None, start_state())
    with pytest.raises(ws.WindshearError) as e:
        sim.step(0.0, CONTROLS)
    assert e.value.code == ws.STATUS["WS_E_RANGE"]
    assert e.value.__cause__ is None
    assert e.value.message == sim.errmsg and "dt" in e.value.message
    sim.set_force_model(lambda fin, fout: 1)     # WS_E_CALLBACK, no Python
    with pytest.raises(ws.WindshearError) as e:  # exception behind it
        sim.step(0.02, CONTROLS)
    assert e.value.code == ws.STATUS["WS_E_CALLBACK"]
    assert e.value.__cause__ is None and e.value.message == sim.errmsg


def test_sim_keeps_its_own_copy_of_the_config():
    # ws_sim_create copies cfg; run(shear=True) and shear_terms must use
    # that copy, not the caller's object changed afterwards.
    w = ws.Wind.microburst([ws.MicroburstCell("vicroy", radius_m=800,
                                              peak_outflow_mps=15)])
    x0 = ws.make_state(vel=(70, 0, 4), euler=(0, .05, 0),
                       pos=(-2000, 0, -300), thrust=6e4)
    cfg = ws.Config()
    sim = ws.Sim(ws.Aircraft.generic(), w, cfg, x0)
    cfg.gradient_scale = 2.0
    tr = sim.run(5, 0.05, ws.Controls(thrust_cmd=6e4), shear=True)
    assert np.abs(tr.air["wind_dot_body_mps2"]).max() > 0
    assert np.array_equal(tr.air["wind_dot_body_mps2"],
                          tr.shear["wind_dot_body_mps2"])
    x = sim.get_state()
    _, ad = sim.derivatives(x, ws.Controls(thrust_cmd=6e4), air=True)
    assert np.array_equal(sim.shear_terms(x)["wind_dot_body_mps2"],
                          ad["wind_dot_body_mps2"])
    assert sim.config.gradient_scale == 1.0
    sim.config.gradient_scale = 3.0               # a copy as well
    assert sim.config.gradient_scale == 1.0


def test_run_refuses_bad_step_counts():
    # n = -1 used to allocate a 0-row array that ws_sim_get_state wrote
    # 120 bytes into (a heap overflow, then a segfault); an empty schedule
    # raised IndexError; a fractional n was truncated
    sim, _ = fly(n=1)
    before = sim.get_state().copy()
    for n in (-1, -5, 2.5, float("inf"), float("nan"), True, "3"):
        with pytest.raises(ValueError, match="whole number"):
            sim.run(n, 0.02)
    with pytest.raises(ValueError, match="n >= 1"):
        sim.run(0, 0.02, np.zeros((0, 5)))
    assert np.array_equal(sim.get_state(), before)
    tr = sim.run(0, 0.02)   # zero steps: the current state alone
    assert tr.x.shape == (1, 15) and np.array_equal(tr.x[0], before)
