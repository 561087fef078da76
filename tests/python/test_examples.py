"""examples/python_step.py runs, passes its own constant-wind check, and
its port of examples/legacy_host.c's converted loop (a Python force model
and a Python wind through ctypes) prints what the C program prints."""
import os
import re
import subprocess
import sys

import pytest

import header

EX = os.path.join(header.REPO, "examples", "python_step.py")
C_EX = os.path.join(header.REPO, "build", "examples", "legacy_host")


def run(*args):
    env = dict(os.environ)
    return subprocess.run([sys.executable, EX, *args], env=env,
                          capture_output=True, text=True, timeout=120)


def test_python_step_summary():
    r = run("--seconds", "20")
    assert r.returncode == 0, r.stdout + r.stderr
    assert "track shift" in r.stdout and "status WS_OK" in r.stdout


def test_legacy_port_matches_c_example():
    if not os.path.exists(C_EX):
        subprocess.run(["make", "-C", header.REPO, "examples"],
                       capture_output=True)
    if not os.path.exists(C_EX):
        pytest.skip("build/examples/legacy_host not built")
    c = subprocess.run([C_EX], capture_output=True, text=True, timeout=60)
    py = run("--legacy")
    assert py.returncode == 0, py.stderr
    line = [ln for ln in c.stdout.splitlines() if "libwindshear" in ln]
    assert line, c.stdout
    pattern = re.compile(r"x =\s*(-?\d+) m, h =\s*(-?\d+) m")
    assert pattern.search(line[0]).groups() == \
        pattern.search(py.stdout).groups()


def test_python_approach_example(tmp_path):
    pytest.importorskip("matplotlib")
    from conftest import exported
    if not exported("ws_scenario_create", "ws_jaws_synth"):
        pytest.skip("scenario runner or JAWS-like set not in this build")
    ex = os.path.join(header.REPO, "examples", "python_approach.py")
    out = tmp_path / "ab.png"
    r = subprocess.run([sys.executable, ex, "--out", str(out)],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "severity:" in r.stdout
    assert out.stat().st_size > 10000
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_scenario_from_python_matches_ws_fly_cli():
    # Two front ends of the same library: the C CLI (tools/ws-fly.c) and
    # a ScenarioSpec/Scenario built through the ctypes mirrors must report
    # the same flight.
    import windshear as ws
    from conftest import exported
    cli = os.path.join(header.REPO, "build", "bin", "ws-fly")
    grid = os.path.join(header.REPO, "data", "5AU1847.wsg")
    if not (os.path.exists(cli) and os.path.exists(grid)):
        pytest.skip("build/bin/ws-fly or data/5AU1847.wsg missing")
    if not exported("ws_scenario_create"):
        pytest.skip("no scenario runner")
    out = subprocess.run([cli, "approach", "--wind", grid, "--path", "AB"],
                         capture_output=True, text=True, timeout=120).stdout
    sev = re.search(r"^severity\s+(.+)$", out, re.M).group(1).strip()
    ff = float(re.search(r"F-factor\s+peak ([0-9.]+)", out).group(1))
    thrust_lbf = float(re.search(r"thrust ([0-9.]+) lbf", out).group(1))
    sc = ws.Scenario(ws.ScenarioSpec("approach", path="AB", classify=1),
                     ws.Aircraft.builtin("PA"),
                     ws.Wind.grid(grid, outside="clamp"))
    r = sc.run()
    assert r["severity_name"] == sev
    assert round(r["ffactor_peak"], 3) == ff
    assert ws.from_si(r["trim_thrust_N"], "lbf") == pytest.approx(
        thrust_lbf, abs=0.5)
