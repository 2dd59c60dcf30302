"""stride from Python: trajectory optimization through contact.

    import stride
    config = stride.Config.from_yaml("examples/prr-reference.yaml")
    result = stride.solve(config.set("problem.N", 100), strategy="two-stage")
    result.status, result.objective, result.trajectory.q

``Config`` (a run configuration, checked by stride's key table), ``solve`` (a configuration
solved by its strategy on its backend; a Result), ``Nlp`` (the transcribed problem with its exact
sparse derivatives, for solvers of your own). The GIL is released while stride computes: Python
threads solve in parallel. docs/python.md has the whole interface.
"""

import json
import os
import tempfile

from . import _core
from ._errors import ConfigError, EvaluationError, SolveInterrupted
from ._nlp import Nlp
from ._result import Result, Trajectory
from . import mpc

Config = _core.Config
__version__ = _core.__version__

__all__ = ["Config", "ConfigError", "EvaluationError", "Nlp", "Result", "SolveInterrupted",
           "compare", "mpc", "study",
           "Trajectory", "solve"]


def _as_config(config):
    if isinstance(config, Config):
        return config
    if isinstance(config, (str, os.PathLike)):
        return Config.from_yaml(os.fspath(config))
    if isinstance(config, dict):
        return Config(config)
    raise TypeError("config: a stride.Config, a path to a YAML file or a dict, not %s"
                    % type(config).__name__)


def solve(config, strategy=None, backend=None, warm_start=None, out=None, callback=None,
          pictures=True):
    """Solves a configuration and returns its Result.

    config      a stride.Config, a YAML file's path, or a dict
    strategy    strategy.type for this solve: "single", "two-stage", "continuation", "auto",
                "race" (default: the configuration's)
    backend     solver.backend for this solve: "ipopt", "slsqp", "ceres" (default: the
                configuration's)
    warm_start  an earlier Result (its point and multipliers: single, two-stage and
                continuation start from both, auto and race from the point); a point of
                this configuration's NLP (an array of Nlp(config).n values, e.g. another
                solver's answer), or a dict of it and its multipliers (x, lambda, z_lower,
                z_upper); or a trajectory.csv's path
    out         a directory to write the run's files into, as `stride solve --out` does
                (None: nothing is written)
    callback    called after every iteration with a dict (iteration, objective,
                primal_infeasibility, dual_infeasibility, mu, ...; under race also
                `entrant`, 0 or 1, from its two threads); returning False stops the solve
                there (status "interrupted")
    pictures    with out: draw trajectory.png and frames.png

    A solver's failure is a Result (its status says which); a bad configuration raises
    ConfigError. Ctrl-C stops the solver at its next iteration and raises SolveInterrupted (a
    KeyboardInterrupt) whose ``result`` holds the last iterate.
    """
    config = _as_config(config)
    changes = {}
    if strategy is not None:
        changes["strategy.type"] = strategy
    if backend is not None:
        changes["solver.backend"] = backend
    warm = None
    if isinstance(warm_start, (str, os.PathLike)):
        changes["warm_start"] = os.path.abspath(os.fspath(warm_start))
    if changes:
        config = config.with_(changes)
    if isinstance(warm_start, Result):
        warm = warm_start._warm()
    elif isinstance(warm_start, dict):
        unknown = set(warm_start) - {"x", "lambda", "z_lower", "z_upper"}
        if unknown:
            raise ValueError("warm_start: keys x, lambda, z_lower, z_upper, not %s"
                             % ", ".join(sorted(unknown)))
        warm = {"config": config.to_yaml(), "path": config.path, **warm_start}
    elif warm_start is not None and not isinstance(warm_start, (str, os.PathLike)):
        if not hasattr(warm_start, "__len__"):
            raise TypeError("warm_start: a stride.Result, a point (an array of Nlp(config).n "
                            "values), a dict of it and its multipliers, or a trajectory.csv's "
                            "path, not %s" % type(warm_start).__name__)
        warm = {"config": config.to_yaml(), "path": config.path, "x": warm_start}
    raw = _core._solve(config, warm, None if out is None else os.fspath(out), pictures,
                       callback)
    result = Result(raw, config)
    error = raw["error"]
    if error is not None:
        if isinstance(error, KeyboardInterrupt):
            raise SolveInterrupted(result) from error
        error.result = result
        raise error
    return result


def study(grid, out=None, jobs=1, sets=None, repeat=1):
    """Runs a study grid (a grid file's path, as `stride study --grid`, or the same as a dict)
    and returns its cells' rows (study.json's), a list of dicts. `out`: where its report and
    every solve's directory are written (None: a temporary directory, removed afterwards).
    `jobs` solves at a time, in this process (the results are the same whatever `jobs` is);
    `sets`: overrides of every cell's problem ({key: value} or ["key=value"]). Ctrl-C stops the
    running solves; nothing is written then and KeyboardInterrupt is raised."""
    text = isinstance(grid, dict)
    source = _core._yaml_flow(grid, "") if text else os.fspath(grid)
    if out is None:
        with tempfile.TemporaryDirectory(prefix="stride-study-") as scratch:
            return study(grid, os.path.join(scratch, "study"), jobs, sets, repeat)
    rows, interrupted = _core._study(source, text, os.fspath(out), jobs, _sets(sets), repeat)
    if interrupted:
        raise KeyboardInterrupt("stride.study interrupted; %s not written" % os.fspath(out))
    return [json.loads(r) for r in rows]


def compare(suite, out=None, sets=None):
    """Runs a comparison suite (a suite file's path, as `stride compare --suite`, or the same as
    a dict, its model files relative to the current directory) and returns its rows
    (compare.json's: model, N, instance, start, solver, status, verdict, iterations, cpu_s,
    objective, ...), a list of dicts that pandas.DataFrame takes. With `out`, the report
    (compare.md, .csv, .json, profile.csv) is written there."""
    text = isinstance(suite, dict)
    source = _core._yaml_flow(suite, "") if text else os.fspath(suite)
    rows = _core._compare(source, text, None if out is None else os.fspath(out), _sets(sets))
    return [json.loads(r) for r in rows]


def _sets(sets):
    if sets is None:
        return []
    if isinstance(sets, dict):
        return ["%s=%s" % (k, _core._yaml_flow(v, k)) for k, v in sets.items()]
    return [str(s) for s in sets]
