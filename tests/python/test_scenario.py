"""SCENARIO section through Python: Table 4.2 gains in SI, the reference
rates and go-around cone against their header formulas, the severity
classes, the autopilot's limits, and (when the scenario runner is in the
build) an approach flown end to end with results and trajectory."""
import math

import numpy as np
import pytest

import windshear as ws
from conftest import needs
from windshear import _lib

pytestmark = needs("ws_control_gains_table42", "ws_autopilot_init")

FT, LBF, DEG = 0.3048, 4.4482216152605, math.pi / 180.0


def test_table42_gains_in_si():
    # Table 4.2, PA landing: -0.003 rad/(ft/s), 0.1, -0.03, -0.1, -0.00003,
    # -0.06, -68.5 (lbf/s)/(ft/s); conversions as the header states.
    g = ws.control_gains("PA")
    assert g.kE_zdot == pytest.approx(-0.003 / FT, rel=1e-14)
    assert g.kE_theta == pytest.approx(0.1)
    assert g.kR_ydot == pytest.approx(-0.03 / FT, rel=1e-14)
    assert g.kA_phi == pytest.approx(-0.06)
    assert g.kT_xdot == pytest.approx(-68.5 * LBF / FT, rel=1e-14)
    assert g.struct_size == ws._lib.ctypes.sizeof(_lib.ws_control_gains)
    d = ws.control_gains()               # default: PA landing
    assert ws.struct_to_dict(d) == pytest.approx(ws.struct_to_dict(g))
    assert ws.control_gains("STOL").kT_xdot == pytest.approx(
        -17.1 * LBF / FT, rel=1e-14)
    with pytest.raises(ws.WindshearError) as e:
        ws.control_gains("EJ", "takeoff")
    assert e.value.code == ws.STATUS["WS_E_OPTION"]


def test_table41_approach_conditions():
    # Table 4.1: PA 136 kt / 3.00 deg, EJ 147 kt / 2.96 deg, STOL 70 kt /
    # 3.00 deg; prefix and case-insensitive like Table 4.2
    kt, deg = 1852.0 / 3600.0, math.pi / 180.0
    assert ws.approach_table41("PA") == pytest.approx((136 * kt, 3 * deg))
    assert ws.approach_table41("ej") == pytest.approx((147 * kt, 2.96 * deg))
    assert ws.approach_table41("STOL") == pytest.approx((70 * kt, 3 * deg))
    assert ws.approach_table41("PA-TO")[0] == pytest.approx(136 * kt)
    with pytest.raises(ws.WindshearError) as e:
        ws.approach_table41("B747")
    assert e.value.code == ws.STATUS["WS_E_OPTION"]


def test_reference_rates_formula():
    z, y = ws.reference_rates(120.0, 15.0, 2400.0, 70.0, 150.0)
    assert z == pytest.approx(120.0 * 70.0 / 2400.0)
    assert y == pytest.approx(-15.0 * 70.0 / 2400.0)
    z, _ = ws.reference_rates(10.0, 0.0, 20.0, 70.0, 150.0)   # d_min
    assert z == pytest.approx(10.0 * 70.0 / 150.0)


def test_outside_cone_geometry():
    gam, cone = 3.0 * DEG, 0.7 * DEG
    d = 5000.0
    on_beam = d * math.tan(gam)
    assert not ws.outside_cone(on_beam, 0.0, d, gam, cone, 30.0)
    assert ws.outside_cone(d * math.tan(gam + 1.0 * DEG), 0.0, d, gam,
                           cone, 30.0)
    assert ws.outside_cone(on_beam, d * math.tan(1.0 * DEG), d, gam, cone,
                           30.0)
    assert not ws.outside_cone(20.0, 500.0, 300.0, gam, cone, 30.0)


def test_severity_classes():
    O = {k: getattr(_lib, "WS_OUTCOME_" + k) for k in
         ("NONE", "GO_AROUND", "GROUND_CONTACT")}
    S = {k: getattr(_lib, "WS_SEVERITY_" + k) for k in
         ("LIGHT", "MODERATE", "MODERATE_20", "SEVERE")}
    assert ws.severity_classify(0, O["NONE"], O["NONE"]) == S["LIGHT"]
    assert ws.severity_classify(1, O["GO_AROUND"], O["NONE"]) == \
        S["MODERATE"]
    assert ws.severity_classify(1, O["GROUND_CONTACT"], O["GO_AROUND"]) == \
        S["MODERATE_20"]
    assert ws.severity_classify(1, O["GROUND_CONTACT"],
                                O["GROUND_CONTACT"]) == S["SEVERE"]
    assert ws.severity_name(S["SEVERE"]) == "severe"
    assert ws.outcome_name(O["GO_AROUND"]) == "go-around"


def test_autopilot_trim_hold_limits_and_errors():
    ac = ws.Aircraft.generic()
    trim = ws.Controls(elevator_rad=-0.02, stabilizer_rad=0.01)
    ap = ws.Autopilot(ac, trim=trim, theta_ref_rad=0.05,
                      airspeed_ref_mps=70.0)
    ci = ws.ControlInput(sink_rate_mps=3.0, sink_rate_ref_mps=3.0,
                         euler_rad=(0.0, 0.05, 0.0), airspeed_mps=70.0,
                         thrust_N=50000.0)
    u = ap.update(ci, 0.05)
    # on the reference: the trim comes back, thrust level unchanged
    assert u.elevator_rad == pytest.approx(-0.02, abs=1e-15)
    assert u.stabilizer_rad == 0.01
    assert u.aileron_rad == 0.0 and u.rudder_rad == 0.0
    if ac.engine_mode == _lib.WS_ENGINE_LEVEL:
        assert u.thrust_cmd == pytest.approx(50000.0)
    # a huge sink-rate error saturates the elevator at a limit
    ci.sink_rate_mps = 200.0
    u = ap.update(ci, 0.05)
    assert u.elevator_rad in (pytest.approx(ap.elevator_min_rad),
                              pytest.approx(ap.elevator_max_rad))
    ci.airspeed_mps = float("nan")
    with pytest.raises(ws.WindshearError) as e:
        ap.update(ci, 0.05)
    assert e.value.code == ws.STATUS["WS_E_NONFINITE"]
    with pytest.raises(ws.WindshearError) as e:
        ap.update(ws.ControlInput(), 0.0)
    assert e.value.code == ws.STATUS["WS_E_RANGE"]


@needs("ws_path_preset")
def test_path_presets():
    ab = ws.path_preset("AB")
    assert ab.struct_size == ws._lib.ctypes.sizeof(_lib.ws_path)
    with pytest.raises(ws.WindshearError):
        ws.path_preset("ZZ")


@needs("ws_scenario_create", "ws_scenario_run", "ws_scenario_spec_init")
def test_still_air_approach_lands_on_the_glide_slope():
    spec = ws.ScenarioSpec("approach", classify=0)
    sc = ws.Scenario(spec, ws.Aircraft.generic(), None)
    r = sc.run()
    assert r["outcome_name"] == "touchdown", (r, sc.errmsg)
    assert abs(r["dZ100_m"]) < 12 * FT and abs(r["dY100_m"]) < 75 * FT
    assert r["trim_residual"] < 1e-6
    tr = sc.trajectory(0)
    assert tr.ndim == 2 and tr.shape[1] == _lib.WS_TRAJ_NCOLS
    cols = sc.columns(0)
    assert set(cols) == set(ws.traj_column_names())
    assert np.all(np.diff(cols[ws.traj_column_names()[0]]) > 0)   # time
    assert sc.trajectory(1) is None


@needs("ws_scenario_create", "ws_jaws_synth")
def test_microburst_approach_results_and_csv(tmp_path):
    # PA along AB through the SYNTHETIC JAWS-like 18:47 snapshot (steady;
    # the analytic field is time-stamped after midnight, the scenario
    # starts at t = 0).
    wind = ws.Grid.jaws_synth("5AU1847").wind(outside="clamp")
    spec = ws.ScenarioSpec("approach", path="AB", classify=1)
    sc = ws.Scenario(spec, ws.Aircraft.builtin("PA"), wind)
    r = sc.run()
    assert r["outcome"] != _lib.WS_OUTCOME_FAILED, sc.errmsg
    assert r["ffactor_peak"] > 0          # the burst is met
    S = {getattr(_lib, n): n for n in dir(_lib)
         if n.startswith("WS_SEVERITY_")}
    assert r["severity"] in S and r["severity"] != _lib.WS_SEVERITY_NONE
    # flights flown follow the classification logic of Ch. V-1
    expect = {_lib.WS_SEVERITY_LIGHT: 1, _lib.WS_SEVERITY_MODERATE: 2,
              _lib.WS_SEVERITY_MODERATE_20: 3, _lib.WS_SEVERITY_SEVERE: 3}
    assert r["n_flights"] == expect[r["severity"]]
    assert r["severity"] == ws.severity_classify(
        r["left_cone"], r["ga15_outcome"], r["ga20_outcome"])
    for k in range(r["n_flights"]):
        assert sc.trajectory(k).shape[1] == _lib.WS_TRAJ_NCOLS
    p = tmp_path / "ab.csv"
    sc.write_csv(p)
    head = p.read_text().splitlines()
    assert head[0].split(",")[0] == ws.traj_column_names()[0]
    assert len(head) - 1 == sc.trajectory(0).shape[0]


@needs("ws_scenario_create")
def test_scenario_create_error_carries_message():
    spec = ws.ScenarioSpec("approach", dt_s=-1.0)
    with pytest.raises(ws.WindshearError) as e:
        ws.Scenario(spec)
    assert e.value.code < 0 and e.value.message
