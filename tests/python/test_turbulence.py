"""TURBULENCE section through Python: the MIL-F-8785C low-altitude
formulas, the structure of the along-track gust field (rotation, curl,
gust rates), the spatial field's continuity, reproducibility by seed, and
its variance."""
import math

import numpy as np
import pytest

import windshear as ws
from conftest import needs

pytestmark = needs("ws_wind_create_turb_mil", "ws_wind_create_turb_field")

KT = 1852.0 / 3600.0


def test_w20_and_mil_low_altitude_formulas():
    assert ws.turb_w20("light") == pytest.approx(15 * KT)
    assert ws.turb_w20("moderate") == pytest.approx(30 * KT)
    assert ws.turb_w20("severe") == pytest.approx(45 * KT)
    h = 200.0
    hf = h / 0.3048
    w20 = ws.turb_w20("moderate")
    d = ws.turb_mil_low_altitude(h, w20)
    sw = 0.1 * w20
    su = sw / (0.177 + 0.000823 * hf) ** 0.4
    Lu = hf / (0.177 + 0.000823 * hf) ** 1.2 * 0.3048
    assert d["sigma_mps"] == pytest.approx([su, su, sw], rel=1e-12)
    assert d["scale_m"] == pytest.approx([Lu, Lu, h], rel=1e-12)
    with pytest.raises(ws.WindshearError) as e:
        ws.turb_mil_low_altitude(400.0, w20)      # above 1000 ft
    assert e.value.code == ws.STATUS["WS_E_RANGE"]


def test_mil_scales_at_every_altitude_and_a_custom_field_above_1000_ft():
    FT = 0.3048
    # 2000 ft, severe (1e-5 curve of MIL-F-8785C Fig. 7: 17.6 ft/s at
    # 1750 ft, 23.0 at 3750), von Karman: isotropic, L = 2500 ft
    d = ws.turb_mil_scales_at(2000 * FT, "severe", "von_karman")
    s = 17.6 + (23.0 - 17.6) * 250.0 / 2000.0
    assert d["sigma_mps"] == pytest.approx([s * FT] * 3, rel=1e-12)
    assert d["scale_m"] == pytest.approx([2500 * FT] * 3, rel=1e-12)
    # below 1000 ft it is the low-altitude model
    lo = ws.turb_mil_low_altitude(200.0, ws.turb_w20("light"))
    at = ws.turb_mil_scales_at(200.0, "light")
    assert list(at["sigma_mps"]) == list(lo["sigma_mps"])
    assert list(at["scale_m"]) == list(lo["scale_m"])
    with pytest.raises(ws.WindshearError) as e:
        ws.turb_mil_scales_at(30000.0, "light")   # above 80000 ft
    assert e.value.code == ws.STATUS["WS_E_RANGE"]
    # the recipe for an approach from 1968 ft: custom sigma and L
    d = ws.turb_mil_scales_at(600.0, "moderate")
    w = ws.Wind.turbulence_mil(use_custom=1, sigma_mps=d["sigma_mps"],
                               scale_m=d["scale_m"], seed=3)
    assert w.turb_info()["sigma_mps"] == pytest.approx(d["sigma_mps"],
                                                      rel=1e-12)
    smp = w.sample(0.0, (0.0, 0.0, -600.0))
    assert np.all(np.isfinite(smp[0]))


def test_mil_gusts_rotate_into_earth_axes_with_8785c_rates():
    psi = 0.7
    w = ws.Wind.turbulence_mil(seed=11, track_heading_rad=psi)
    c, s = math.cos(psi), math.sin(psi)
    R = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])   # path -> F_E
    for xi in (0.0, 137.0, 2500.0):
        p = np.array([xi * c, xi * s, -300.0])
        g = w.gusts_at(0.0, p)
        smp = w.sample(0.0, p)
        assert np.allclose(smp.wind, R @ g[:3], rtol=1e-12, atol=1e-12)
        Gp = R.T @ smp.grad @ R                       # gradient, path axes
        half_curl = 0.5 * np.array([Gp[2, 1] - Gp[1, 2], Gp[0, 2] - Gp[2, 0],
                                    Gp[1, 0] - Gp[0, 1]])
        assert np.allclose(half_curl, [g[3], -g[4], -g[5]], atol=1e-12)
        assert abs(np.trace(Gp)) < 1e-12
    info = w.turb_info()
    assert info["n_nodes"] > 0 and np.all(info["band_gain"] >= 1.0)


def test_field_is_divergence_free_with_exact_gradient():
    w = ws.Wind.turbulence_field(severity="moderate", height_m=300.0,
                                 seed=5, n_modes=64)
    rng = np.random.default_rng(0)
    for p in rng.uniform(-3000, 3000, size=(5, 3)):
        s = w.sample(0.0, p)
        assert abs(np.trace(s.grad)) < 1e-12 * (1 + np.abs(s.grad).sum())
        h = 0.01
        G = np.column_stack([(w.sample(0.0, p + h * e).wind -
                              w.sample(0.0, p - h * e).wind) / (2 * h)
                             for e in np.eye(3)])
        assert np.allclose(s.grad, G, rtol=1e-5,
                           atol=1e-6 * np.abs(G).max())


def test_same_seed_same_bits_other_seed_differs():
    pts = np.array([[0, 0, -300.0], [1234.5, -77.0, -250.0]])
    a = ws.Wind.turbulence_field(severity="light", seed=9).sample(0.0, pts)
    b = ws.Wind.turbulence_field(severity="light", seed=9).sample(0.0, pts)
    c = ws.Wind.turbulence_field(severity="light", seed=10).sample(0.0, pts)
    assert np.array_equal(a.wind, b.wind) and np.array_equal(a.grad, b.grad)
    assert not np.array_equal(a.wind, c.wind)


def test_field_variance_is_sigma_squared():
    w = ws.Wind.turbulence_field(severity="moderate", seed=2)
    sigma = w.turb_info()["sigma_mps"]
    rng = np.random.default_rng(1)
    pts = rng.uniform(-2e5, 2e5, size=(3000, 3))
    W = w.sample(0.0, pts).wind
    var = (W ** 2).mean()
    # 3000 points over many integral scales; a random-mode field: 25 %
    assert var == pytest.approx(sigma ** 2, rel=0.25)


def test_info_on_other_winds_is_invalid():
    with pytest.raises(ws.WindshearError) as e:
        ws.Wind.constant([0, 0, 0]).turb_info()
    assert e.value.code == ws.STATUS["WS_E_INVALID"]
    with pytest.raises(ws.WindshearError) as e:
        ws.Wind.constant([0, 0, 0]).gusts_at(0.0, [0, 0, 0])
    assert e.value.code == ws.STATUS["WS_E_INVALID"]


def test_turbulence_in_a_sum_flies():
    mb = ws.Wind.microburst(ws.MicroburstCell("ob", peak_outflow_mps=12.0))
    tb = ws.Wind.turbulence_field(severity="light", seed=3)
    w = ws.Wind.sum(mb, tb)
    x = ws.make_state(vel=(70, 0, 4), euler=(0, 0.06, 0),
                      pos=(-3000, 0, -300), thrust=5e4)
    tr = ws.Sim(wind=w, state=x).run(100, 0.05, ws.Controls(thrust_cmd=5e4))
    assert len(tr) == 101 and np.isfinite(tr.x).all()


def test_mean_sample_leaves_the_turbulence_out():
    mb = ws.Wind.microburst(ws.MicroburstCell("ob", peak_outflow_mps=12.0))
    tb = ws.Wind.turbulence_field(severity="severe", seed=3)
    w = ws.Wind.sum(tb, mb)
    p = np.array([[-900.0, 200.0, -300.0], [100.0, 0.0, -150.0]])
    full, mean, ref = w.sample(0.0, p), w.sample(0.0, p, mean=True), mb.sample(0.0, p)
    assert np.array_equal(mean.wind, ref.wind)
    assert np.array_equal(mean.grad, ref.grad)
    assert np.abs(full.wind - ref.wind).max() > 0.1
    one = tb.sample(1.0, p[0], mean=True)
    assert not np.any(one.wind) and not np.any(one.grad)
