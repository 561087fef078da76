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
