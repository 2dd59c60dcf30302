"""stride.study, stride.compare and stride.mpc from Python: the rows the commands write, as
dicts; the controller's step API driven by a Python loop."""

import json

import numpy as np
import pytest

import stride


def test_a_study_returns_its_cells_and_writes_its_report(tmp_path):
    grid = tmp_path / "grid.yaml"
    grid.write_text("base: {N: 20}\nslopes: [0.02, 0.05]\n")
    out = tmp_path / "study"
    rows = stride.study(grid, out, jobs=2)
    assert len(rows) == 2
    assert {r["slope"] for r in rows} == {0.02, 0.05}
    assert all(r["status"] == "converged" for r in rows)
    written = json.loads((out / "study.json").read_text())
    assert [c["id"] for c in written["cells"]] == [r["id"] for r in rows]
    # The same rows whatever the number of jobs.
    again = stride.study({"base": {"N": 20}, "slopes": [0.02, 0.05]}, jobs=1)  # no out: a scratch
    assert [(r["id"], r["objective"]) for r in again] == [(r["id"], r["objective"]) for r in rows]


def test_a_study_refuses_a_bad_grid_naming_the_key(tmp_path):
    grid = tmp_path / "grid.yaml"
    grid.write_text("base: {N: 20}\nslopez: [0.0]\n")
    with pytest.raises(stride.ConfigError, match="slopez"):
        stride.study(grid, tmp_path / "out")
    assert not (tmp_path / "out").exists()


def test_compare_returns_rows_for_pandas(tmp_path):
    suite = tmp_path / "suite.yaml"
    suite.write_text("models: {prr: {}}\nN: [10]\nstarts: [naive]\n"
                     "ensemble: {instances: 1}\nsolvers: [ipopt, slsqp]\ntime_limit: 30\n")
    out = tmp_path / "compare"
    rows = stride.compare(suite, out=out)
    assert [r["solver"] for r in rows] == ["ipopt", "slsqp"]
    ipopt = rows[0]
    assert ipopt["model"] == "prr" and ipopt["N"] == 10
    assert {"status", "verdict", "iterations", "cpu_s", "objective"} <= set(ipopt)
    assert (out / "compare.json").is_file()
    as_dict = {"models": {"prr": {}}, "N": [10], "starts": ["naive"],
               "ensemble": {"instances": 1}, "solvers": ["ipopt"], "time_limit": 30}
    assert stride.compare(as_dict)[0]["objective"] == ipopt["objective"]


def test_the_controller_is_driven_by_a_python_loop():
    config = stride.Config({
        "problem": {"N": 100, "T": 1.0, "distance": 0.5},
        "mpc": {"control_period": 0.05, "horizon": 0.5, "intervals": 10,
                "max_iterations": 20, "delay": "none", "max_step_seconds": 10}})
    controller = stride.mpc.Controller(config)
    with pytest.raises(ValueError, match="prepare"):
        controller.step(0.0, np.zeros(3), np.zeros(3))
    plan = controller.prepare()
    assert plan["converged"] and controller.prepared
    plant = stride.mpc.Plant(config)
    t, period, steps = 0.0, 0.05, []
    while t < 1.0 - 1e-9:
        if controller.replans_at(t):
            steps.append(controller.step(t, plant.q, plant.qd))
        # Hold each command until it ends, the feedback around the plan at every 5 ms.
        end = t + period
        while t < end - 1e-12:
            u, _ = controller.command(t, plant.q, plant.qd)
            plant.advance(u, 0.005)
            t += 0.005
    assert len(steps) >= 15
    assert all(s["used"] for s in steps)
    assert plant.q[0] == pytest.approx(0.5, abs=0.02)  # it travelled the task's distance
    with pytest.raises(ValueError, match="q: 2 values"):
        controller.step(0.5, np.zeros(2), np.zeros(3))


def test_the_controller_refuses_a_bad_mpc_section_naming_the_key():
    with pytest.raises(stride.ConfigError) as e:
        stride.mpc.Controller(stride.Config({"problem": {"N": 40, "T": 1.0},
                                             "mpc": {"control_period": 2.0}}))
    assert e.value.key.startswith("mpc.")


def test_the_mpc_experiment_runs_from_python(tmp_path):
    config = stride.Config({
        "problem": {"N": 100, "T": 1.0, "distance": 0.5},
        "mpc": {"control_period": 0.05, "horizon": 0.5, "intervals": 10,
                "max_iterations": 20, "delay": "none", "max_step_seconds": 10}})
    out = tmp_path / "mpc"
    result = stride.mpc.run(config, out=out, pictures=False)
    loop = result["summary"]["closed_loop"]
    assert loop["ran"] and loop["plant_ok"]
    assert loop["time_reached"] == pytest.approx(1.0)
    assert (out / "summary.json").is_file()
    t = result["closed_loop"]["t"]
    assert t[0] == 0 and t[-1] == pytest.approx(1.0)
    assert len(result["steps"]["t"]) == result["summary"]["steps"]["count"]
    scratch = stride.mpc.run(config)  # no out: nothing left behind
    assert scratch["out"] is None
    assert scratch["summary"]["closed_loop"]["final_error"] == loop["final_error"]
