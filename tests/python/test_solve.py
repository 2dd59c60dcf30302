"""stride.solve: a Result with the status, the figures, the trajectory as numpy arrays and the
multipliers; a warm start that carries the duals; files only where asked; progress, stopping
and Ctrl-C."""

import json
import os
import pickle
import signal

import numpy as np
import pytest

import stride
from conftest import small_prr


def test_a_result_has_the_status_the_figures_and_the_summary(solved):
    r = solved
    assert r.status == "converged" and r.converged
    assert r.iterations > 10
    assert r.violation < 1e-6
    assert r.cpu_s > 0 and r.wall_s > 0
    s = r.summary
    assert s["status"] == "converged"
    assert s["objective"] == r.objective
    assert s["n_variables"] == r.x.size
    assert s["kkt"]["passed"]
    assert s["parameters"]["N"] == 40
    assert r.out is None


def test_the_trajectory_is_numpy_by_column_and_by_block(solved):
    tr = solved.trajectory
    assert len(tr) == 41
    assert tr.columns[:4] == ["t", "q1", "q2", "q3"]
    assert tr.t[0] == 0 and tr.t[-1] == pytest.approx(6.0)
    assert tr.q.shape == (41, 3) and tr.qd.shape == (41, 3)
    assert tr.u.shape == (41, 2) and tr.forces.shape == (41, 2)
    assert np.array_equal(tr["q1"], tr.q[:, 0])
    assert np.array_equal(tr["fn"], tr.forces[:, 1])
    assert tr.q[-1, 0] == pytest.approx(3.0, abs=1e-6)  # it travels 3 m
    with pytest.raises(KeyError, match="q9"):
        tr["q9"]
    assert set(tr.to_dict()) == set(tr.columns)


def test_the_multipliers_fit_the_problem(solved):
    nlp = stride.Nlp(solved.config)
    m = solved.multipliers
    assert m["lambda"].shape == (nlp.m,)
    assert m["z_lower"].shape == (nlp.n,) and m["z_upper"].shape == (nlp.n,)


def test_a_warm_start_with_the_duals_takes_fewer_iterations_than_a_cold_solve(solved):
    again = stride.solve(solved.config, warm_start=solved)
    assert again.converged
    assert again.iterations < solved.iterations / 5
    assert again.objective == pytest.approx(solved.objective, rel=1e-6)
    # The same problem moved a little: still far fewer than from the naive guess.
    moved = solved.config.with_({"problem.slope": 0.01})
    cold = stride.solve(moved)
    warm = stride.solve(moved, warm_start=solved)
    assert warm.converged and cold.converged
    assert warm.iterations < cold.iterations


def test_a_warm_start_onto_another_grid_and_into_a_strategy(solved):
    finer = stride.solve(solved.config.with_({"problem.N": 60}), warm_start=solved)
    assert finer.converged and finer.trajectory.q.shape == (61, 3)
    by_auto = stride.solve(solved.config, strategy="auto", warm_start=solved)
    assert by_auto.converged and by_auto.strategy == "auto"


def test_a_trajectory_file_is_a_warm_start_too(solved, tmp_path):
    out = tmp_path / "first"
    first = stride.solve(solved.config, out=out, pictures=False)
    again = stride.solve(solved.config, warm_start=out / "trajectory.csv")
    assert again.converged and again.iterations < first.iterations


def test_strategy_and_backend_are_chosen_per_solve():
    r = stride.solve(small_prr(20), strategy="two-stage")
    assert r.strategy == "two-stage" and len(r.stages) == 2
    assert [s["label"] for s in r.stages] == ["stage1", "stage2"]
    s = stride.solve(small_prr(10), backend="slsqp")
    assert s.backend == "slsqp" and s.summary["backend"] == "slsqp"
    with pytest.raises(stride.ConfigError) as e:
        stride.solve(small_prr(10), strategy="fastest")
    assert e.value.key == "strategy.type"


def test_out_writes_what_stride_solve_writes_and_nothing_without_it(tmp_path):
    out = tmp_path / "run"
    r = stride.solve(small_prr(20), out=out, pictures=False)
    assert r.out == str(out)
    for f in ("config.yaml", "summary.json", "trajectory.csv", "skeleton.csv"):
        assert (out / f).is_file()
    written = json.loads((out / "summary.json").read_text())
    assert written["objective"] == r.objective
    assert written["iterations"] == r.summary["iterations"]
    # A directory stride did not write is not replaced.
    foreign = tmp_path / "mine"
    foreign.mkdir()
    (foreign / "notes.txt").write_text("keep")
    with pytest.raises(stride.ConfigError) as e:
        stride.solve(small_prr(10), out=foreign)
    assert e.value.key == "--out"
    assert (foreign / "notes.txt").read_text() == "keep"


def test_the_callback_sees_every_iteration_and_can_stop_the_solve():
    seen = []

    def progress(info):
        seen.append(info)
        return info["iteration"] < 5

    r = stride.solve(small_prr(40), callback=progress)
    assert r.status == "interrupted" and not r.converged
    assert [i["iteration"] for i in seen] == list(range(0, 6))
    assert {"objective", "primal_infeasibility", "mu"} <= set(seen[0])
    assert r.trajectory.q.shape == (41, 3)  # the last iterate


def test_an_exception_in_the_callback_stops_the_solve_and_is_raised_with_the_result():
    def progress(info):
        if info["iteration"] == 3:
            raise RuntimeError("enough")

    with pytest.raises(RuntimeError, match="enough") as e:
        stride.solve(small_prr(40), callback=progress)
    assert e.value.result.status == "interrupted"


def test_ctrl_c_raises_keyboard_interrupt_with_the_last_iterate():
    def progress(info):
        if info["iteration"] == 4:
            os.kill(os.getpid(), signal.SIGINT)  # as Ctrl-C does

    with pytest.raises(KeyboardInterrupt) as e:
        stride.solve(small_prr(40), callback=progress)
    assert isinstance(e.value, stride.SolveInterrupted)
    r = e.value.result
    assert r.status == "interrupted"
    # Python looks at its signals every 20 ms while the solver runs: a few iterations later.
    assert 4 <= r.summary["iterations"] < 100
    assert r.x.size == r.summary["n_variables"]


def test_a_solver_failure_is_a_result_not_an_exception():
    r = stride.solve(small_prr(40).with_({"solver.ipopt.max_iter": 3}))
    assert r.status == "max_iterations" and not r.converged
    assert r.iterations == 3


def test_results_pickle_with_their_arrays(solved):
    again = pickle.loads(pickle.dumps(solved))
    assert again.objective == solved.objective and again.status == solved.status
    assert np.array_equal(again.trajectory.table, solved.trajectory.table)
    assert np.array_equal(again.multipliers["lambda"], solved.multipliers["lambda"])
    assert again.config == solved.config
    warm = stride.solve(again.config, warm_start=again)
    assert warm.iterations < solved.iterations / 5


def test_a_races_entrants_report_to_the_callback():
    seen = set()
    r = stride.solve(small_prr(20), strategy="race", callback=lambda i: seen.add(i["entrant"]))
    assert r.converged
    assert seen == {0, 1}


def test_a_callback_stops_only_by_returning_false():
    calls = []
    r = stride.solve(small_prr(20), callback=lambda i: calls.append(i) or "")  # "" is not False
    assert r.converged and len(calls) > r.iterations  # (restoration iterations call it too)


def test_a_warm_start_of_the_wrong_size_is_refused_naming_it(solved):
    with pytest.raises(ValueError, match="lambda holds 3 values"):
        stride.solve(solved.config, warm_start={"x": solved.x, "lambda": np.zeros(3)})
    with pytest.raises(ValueError, match="x holds"):
        stride.solve(solved.config, warm_start=np.zeros(5))
