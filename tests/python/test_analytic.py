"""Analytic microbursts and the JAWS-like helpers through Python: the
field's invariants (incompressible, axisymmetric, gradient = derivative of
the wind, published peak outflow), and along-path diagnostics against
their definitions in the header."""
import math

import numpy as np
import pytest

import windshear as ws
from conftest import needs

pytestmark = needs("ws_microburst_cell_init", "ws_wind_create_microburst")


def fd_grad(w, t, p, h=0.02):
    G = np.empty((3, 3))
    for j in range(3):
        e = np.zeros(3)
        e[j] = h
        G[:, j] = (w.sample(t, p + e).wind - w.sample(t, p - e).wind) / (2 * h)
    return G


@pytest.mark.parametrize("model", ["oseguera_bowles", "vicroy"])
def test_microburst_divergence_free_and_gradient_is_derivative(model):
    c = ws.MicroburstCell(model, peak_outflow_mps=18.0, radius_m=900.0,
                          center_ned_m=(500.0, -300.0, 0.0))
    w = ws.Wind.microburst(c)
    for p in ([500.0, 200.0, -80.0], [1500.0, -900.0, -250.0],
              [-400.0, 100.0, -30.0]):
        p = np.array(p)
        s = w.sample(0.0, p)
        assert abs(np.trace(s.grad)) < 1e-12 * (1 + np.abs(s.grad).max())
        G = fd_grad(w, 0.0, p)
        assert np.allclose(s.grad, G, rtol=1e-5,
                           atol=1e-6 * np.abs(G).max())


def test_microburst_axisymmetric_and_downdraft_at_centre():
    c = ws.MicroburstCell("ob", peak_outflow_mps=15.0, radius_m=1000.0)
    w = ws.Wind.microburst(c)
    r, z = 1300.0, -60.0
    north = w.sample(0.0, [r, 0.0, z]).wind
    east = w.sample(0.0, [0.0, r, z]).wind
    sw = w.sample(0.0, [-r / math.sqrt(2), -r / math.sqrt(2), z]).wind
    assert north[0] > 0 and north[1] == pytest.approx(0.0, abs=1e-12)
    assert east[1] == pytest.approx(north[0], rel=1e-12)
    assert math.hypot(sw[0], sw[1]) == pytest.approx(north[0], rel=1e-12)
    assert sw[0] < 0 and sw[1] < 0                     # outward
    centre = w.sample(0.0, [0.0, 0.0, -300.0]).wind
    assert centre[2] > 0                               # W_ZE > 0: down


@pytest.mark.parametrize("model", ["oseguera_bowles", "vicroy"])
def test_peak_outflow_matches_requested(model):
    U = 20.0
    c = ws.MicroburstCell(model, peak_outflow_mps=U, radius_m=1000.0)
    w = ws.Wind.microburst(c)
    rs = np.linspace(200.0, 3000.0, 141)
    zs = np.linspace(2.0, 400.0, 200)
    best = 0.0
    for z in zs:
        s = w.sample(0.0, np.column_stack([rs, np.zeros_like(rs),
                                           np.full_like(rs, -z)]))
        best = max(best, s.wind[:, 0].max())
    assert best == pytest.approx(U, rel=5e-3)


def test_ambient_adds_and_envelope_scales():
    c = ws.MicroburstCell("ob", peak_outflow_mps=10.0, t_start_s=0.0,
                          t_peak_s=100.0, t_decay_s=200.0, t_end_s=300.0)
    assert c.envelope(-5.0) == (0.0, 0.0)
    a, da = c.envelope(50.0)
    assert a == pytest.approx(0.5) and da > 0       # S(1/2) = 1/2
    assert c.envelope(150.0)[0] == 1.0
    w0 = ws.Wind.microburst(c)
    w1 = ws.Wind.microburst([c], ambient_ned_mps=(3.0, -1.0, 0.0))
    p = [1200.0, 0.0, -50.0]
    d = w1.sample(50.0, p).wind - w0.sample(50.0, p).wind
    assert np.allclose(d, [3.0, -1.0, 0.0], atol=1e-12)
    full = ws.MicroburstCell("ob", peak_outflow_mps=10.0)
    wf = ws.Wind.microburst(full)
    assert np.allclose(w0.sample(50.0, p).wind, 0.5 * wf.sample(0, p).wind,
                       rtol=1e-12, atol=1e-14)
    assert c.lambda_ps > 0


def test_bad_cell_raises_with_message():
    c = ws.MicroburstCell("ob", radius_m=-5.0)
    with pytest.raises(ws.WindshearError) as e:
        ws.Wind.microburst(c)
    assert e.value.code < 0 and e.value.message
    with pytest.raises(ValueError):
        ws.MicroburstCell("no-such-model")
    with pytest.raises(AttributeError):
        ws.MicroburstCell("ob", radius=3.0)


@needs("ws_path_diagnostics")
def test_path_diagnostics_follow_their_definitions():
    c = ws.MicroburstCell("ob", peak_outflow_mps=15.0, radius_m=1000.0)
    w = ws.Wind.microburst(c)
    V, psi, gam = 70.0, math.radians(30.0), math.radians(-2.0)
    start = np.array([-3000.0 * math.cos(psi), -3000.0 * math.sin(psi),
                      -300.0])
    d = ws.path_diagnostics(w, 0.0, start, psi, gam, V, 50.0, 121)
    assert d.shape == (121,)
    assert d["wind"]["grad_ned_ps"].shape == (121, 9)
    assert (d["status"] == 0).all()
    h = np.array([math.cos(psi), math.sin(psi), 0.0])
    for k in (0, 40, 60, 100):
        W = d["wind"]["wind_ned_mps"][k]
        G = d["wind"]["grad_ned_ps"][k].reshape(3, 3)
        assert d["s_m"][k] == pytest.approx(50.0 * k)
        assert np.allclose(d["pos_ned_m"][k],
                           start + 50.0 * k * np.array(
                               [h[0], h[1], -math.tan(gam)]), atol=1e-9)
        assert d["tailwind_mps"][k] == pytest.approx(h @ W, abs=1e-12)
        assert d["updraft_mps"][k] == pytest.approx(-W[2], abs=1e-15)
        assert d["dwx_dx_ps"][k] == pytest.approx(h @ G @ h, abs=1e-15)
        f = d["dwx_dt_mps2"][k] / 9.80665 - d["updraft_mps"][k] / V
        assert d["f_factor"][k] == pytest.approx(f, rel=1e-12, abs=1e-15)
    # through the core: tailwind rises across the burst (head- to tailwind)
    assert d["tailwind_mps"][0] < 0 < d["tailwind_mps"][-1]
    assert d["f_factor"].max() > 0


@needs("ws_jaws_ned_from_dissertation", "ws_jaws_azimuth_from_theta")
def test_jaws_frame_helpers():
    # header: F_E (X_E, Y_E) = (-y, x); psi = 90 deg + theta
    assert ws.jaws_ned_from_dissertation(5250.0, 5850.0).tolist() == \
        [-5850.0, 5250.0]
    assert ws.jaws_azimuth_from_theta(0.0) == pytest.approx(math.pi / 2)


@needs("ws_jaws_snapshot_time", "ws_jaws_path_get")
def test_jaws_times_and_paths():
    assert ws.jaws_snapshot_time(0) == 18 * 3600 + 45 * 60
    assert ws.jaws_snapshot_time(3) == 18 * 3600 + 52 * 60
    with pytest.raises(ValueError):      # the C call's NaN
        ws.jaws_snapshot_time(4)
    p = ws.jaws_path("AB")
    assert p["name"] == "AB"
    assert p["azimuth_rad"] == pytest.approx(math.pi / 2 + p["theta_rad"])
    with pytest.raises(ws.WindshearError):
        ws.jaws_path("QQ")


@needs("ws_jaws_synth")
def test_jaws_synth_grid():
    g = ws.Grid.jaws_synth("5AU1847")
    d = g.desc
    assert (d["nx"], d["ny"], d["nz"], d["nt"]) == (81, 81, 9, 1)
    assert d["spacing_m"].tolist() == [150.0, 150.0, 250.0]
    assert "SYNTHETIC" in d["name"]
    assert g.get_var("w").shape == (9, 81, 81)
    assert g.get_var("w").min() < -3.0          # a downdraft (w up < 0)
    with pytest.raises(ws.WindshearError):
        ws.Grid.jaws_synth("5AU9999")
