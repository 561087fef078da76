"""STUDY section through Python: ws_sweep_run over scenario jobs gives
what single Scenario runs give, the same with 1 or 2 threads, per-job
errors with messages, and a Python on_done hook that can read the
trajectory while the job's scenario exists."""
import os

import numpy as np
import pytest

import header
import windshear as ws
from conftest import needs

pytestmark = needs("ws_sweep_run", "ws_sweep_job_init", "ws_scenario_create")

GRID = os.path.join(header.REPO, "data", "5AU1847.wsg")


@pytest.fixture(scope="module")
def setup():
    if not os.path.exists(GRID):
        pytest.skip("data/5AU1847.wsg missing")
    return ws.Aircraft.builtin("PA"), ws.Wind.grid(GRID, outside="clamp")


def jobs_for(pa, wind, paths=("AB", "CD", "KL")):
    return [(ws.ScenarioSpec("approach", path=p, classify=1), pa, wind)
            for p in paths]


def test_sweep_matches_single_runs_and_thread_count(setup):
    pa, wind = setup
    jobs = jobs_for(pa, wind)
    trajs = {}
    r2 = ws.sweep(jobs, 2, on_done=lambda i, sc, res: trajs.__setitem__(
        i, sc.trajectory(0)))
    r1 = ws.sweep(jobs, 1)
    assert ws.sweep_default_threads() >= 1
    for i, (spec, ac, w) in enumerate(jobs):
        sc = ws.Scenario(spec, ac, w)
        single = sc.run()
        for r in (r1[i], r2[i]):
            assert r["status"] == 0 and r["error"] == ""
            assert r["severity"] == single["severity"]
            assert r["ffactor_peak"] == single["ffactor_peak"]
            assert r["end_time_s"] == single["end_time_s"]
        assert np.array_equal(trajs[i], sc.trajectory(0))


def test_sweep_job_errors_are_per_job(setup):
    pa, wind = setup
    bad = pa.copy()
    bad.mass_kg = -1.0
    jobs = jobs_for(pa, wind, ("AB", "CD"))
    jobs.insert(1, (ws.ScenarioSpec("approach", path="AB"), bad, wind))
    r = ws.sweep(jobs, 2)
    assert r[0]["status"] == 0 and r[2]["status"] == 0
    assert r[1]["status"] < 0 and "mass" in r[1]["error"]
    assert r[1]["outcome_name"] == "none"


def test_sweep_hook_exception_fails_only_its_job(setup):
    pa, wind = setup

    def hook(i, sc, res):
        if i == 1:
            raise KeyError("no such column")
    r = ws.sweep(jobs_for(pa, wind), 2, on_done=hook)
    assert [x["status"] for x in r] == [0, ws.STATUS["WS_E_CALLBACK"], 0]
    assert "KeyError" in r[1]["error"]
