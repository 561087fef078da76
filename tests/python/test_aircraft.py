"""AIRCRAFT-DATA section through Python: bundled data, the file parser's
errors, and trim and linear modes checked independently from Python with
ws_derivatives (residuals, flight path, a numerical Jacobian's
eigenvalues)."""
import math
import os

import numpy as np
import pytest

import header
import windshear as ws
from conftest import needs

pytestmark = needs("ws_aircraft_builtin", "ws_trim", "ws_linear_modes")


def test_builtin_pa_matches_appendix_and_file():
    pa = ws.Aircraft.builtin("PA")
    # Dissertation appendix, PA (B727): 141,000 lb
    assert pa.mass_kg == pytest.approx(ws.to_si(141000.0, "lb"), rel=1e-9)
    path = os.path.join(header.REPO, "data", "aircraft", "PA.txt")
    if os.path.exists(path):
        assert bytes(ws.Aircraft.load(path)) == bytes(pa)
        with open(path) as f:
            assert bytes(ws.Aircraft.parse(f.read())) == bytes(pa)
    for name in ("PA-TO", "EJ", "STOL"):
        ac = ws.Aircraft.builtin(name)
        assert ac.mass_kg > 0 and ac.name.decode()
        ac.check()


def test_unknown_and_bad_aircraft_raise_with_message(tmp_path):
    with pytest.raises(ws.WindshearError) as e:
        ws.Aircraft.builtin("B747")
    assert e.value.code == ws.STATUS["WS_E_OPTION"]
    with pytest.raises(ws.WindshearError) as e:
        ws.Aircraft.parse("this is not = an aircraft file\n")
    assert e.value.code < 0 and ":" in e.value.message
    with pytest.raises(ws.WindshearError) as e:
        ws.Aircraft.load(tmp_path / "missing.txt")
    assert e.value.code == ws.STATUS["WS_E_IO"]


@needs("ws_aircraft_format", "ws_aircraft_save")
def test_text_and_save_round_trip(tmp_path):
    ac = ws.Aircraft.builtin("EJ")
    ac.aero.CLq = 1.0 / 3.0
    ac.mass_kg = math.nextafter(ac.mass_kg, math.inf)
    txt = ac.text()
    assert "format = ws-aircraft 1\n" in txt and "mass = " in txt
    assert bytes(ws.Aircraft.parse(txt)) == bytes(ac)
    ac.save(tmp_path / "ej.txt")
    assert bytes(ws.Aircraft.load(tmp_path / "ej.txt")) == bytes(ac)
    bad = ac.copy()
    bad.name = b"a#b"
    with pytest.raises(ws.WindshearError) as e:
        bad.save(tmp_path / "bad.txt")
    assert e.value.code == ws.STATUS["WS_E_FORMAT"]
    assert not (tmp_path / "bad.txt").exists()


def trimmed(ac, **spec):
    # constant density: on a descending path ISA density changes with
    # height, so a point trim would not stay an equilibrium when flown
    cfg = ws.Config(density_mode=ws._lib.WS_DENSITY_CONSTANT,
                    density_kgpm3=1.1)
    tr = ac.trim(cfg, **spec)
    sim = ws.Sim(ac, ws.Wind.constant(spec.get("wind_ned_mps", (0, 0, 0))),
                 cfg, tr.x)
    return tr, sim


@pytest.mark.parametrize("wind", [(0.0, 0.0, 0.0), (-12.0, 5.0, 0.0)])
def test_trim_is_an_equilibrium_on_the_requested_path(wind):
    ac = ws.Aircraft.builtin("PA")
    V, gam, trk = ws.to_si(136.0, "kt"), -3.0 * math.pi / 180, 0.2
    tr, sim = trimmed(ac, airspeed_mps=V, gamma_rad=gam, track_rad=trk,
                      pos_ned_m=(0, 0, -600), wind_ned_mps=wind)
    xdot = sim.derivatives(tr.x, tr.u)
    assert np.abs(xdot[1:7]).max() < 1e-8          # udot..rdot
    assert np.linalg.norm(tr.x[1:4]) == pytest.approx(V, rel=1e-12)
    ve = xdot[10:13]                                # inertial velocity
    assert math.atan2(-ve[2], math.hypot(ve[0], ve[1])) == \
        pytest.approx(gam, abs=1e-10)
    assert math.atan2(ve[1], ve[0]) == pytest.approx(trk, abs=1e-10)
    # and it stays trimmed when flown (10 s)
    traj = sim.run(200, 0.05, tr.u, air=False)
    assert np.ptp(np.linalg.norm(traj.x[:, 1:4], axis=1)) < 1e-6
    assert np.ptp(traj["theta"]) < 1e-7
    assert np.allclose(traj.x[-1, 10:13] - traj.x[0, 10:13],
                       ve * traj.t[-1], rtol=1e-8, atol=1e-6)


def test_trim_error():
    with pytest.raises(ws.WindshearError) as e:
        ws.trim(ws.Aircraft.builtin("PA"), airspeed_mps=-5.0)
    assert e.value.code < 0 and e.value.message


def jacobian(sim, x, u, idx, h=1e-6):
    J = np.empty((len(idx), len(idx)))
    for j, k in enumerate(idx):
        d = np.zeros(15)
        d[k] = h * max(1.0, abs(x[k]))
        fp = sim.derivatives(x + d, u)
        fm = sim.derivatives(x - d, u)
        J[:, j] = (fp - fm)[idx] / (2 * d[k])
    return J


def test_linear_modes_match_python_jacobian_eigenvalues():
    ac = ws.Aircraft.builtin("PA")
    tr, sim = trimmed(ac, airspeed_mps=ws.to_si(136.0, "kt"))
    modes = ws.linear_modes(ac, tr, sim.config)
    names = [m["name"] for m in modes]
    assert "short period" in names and "phugoid" in names
    # longitudinal block u, w, q, theta computed here, independently
    J = jacobian(sim, tr.x, tr.u, [1, 3, 5, 8])
    ev = np.linalg.eigvals(J)
    for name in ("short period", "phugoid"):
        m = modes[names.index(name)]
        lam = complex(m["re"], m["im"])
        assert np.min(np.abs(ev - lam)) < 1e-4 * max(1.0, abs(lam))
        assert m["period_s"] == pytest.approx(2 * math.pi / m["im"])
        assert m["damping_ratio"] == pytest.approx(-m["re"] / abs(lam))
    sp = modes[names.index("short period")]
    ph = modes[names.index("phugoid")]
    assert abs(complex(sp["re"], sp["im"])) > abs(complex(ph["re"], ph["im"]))
