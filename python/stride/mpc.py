"""stride.mpc: the controller a robot's loop calls, and the simulated plant stride mpc drives.

    config = stride.Config.from_yaml("examples/hopper-mpc.yaml")
    controller = stride.mpc.Controller(config)
    controller.prepare()                      # the offline plan, every horizon recorded
    plant = stride.mpc.Plant(config)          # or your own simulator
    t, period = 0.0, config.to_dict()["mpc"]["control_period"]
    while t < T:
        log = controller.step(t, plant.q, plant.qd)   # re-plan from the measurement
        ...                                           # apply controller.command(t, q, qd)

A step's plan takes over at its log's ``applied_at`` (mpc.delay); ``command`` returns the
plan in force (with the joint feedback when given the state) and how long to hold it.
"""

import json
import os
import tempfile

import numpy as np

from . import _core
from ._core import Controller, Plant

__all__ = ["Controller", "Plant", "run"]


def _columns(path):
    """A CSV stride wrote, as {column: numpy array} (numbers; a text column as strings)."""
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.genfromtxt(path, delimiter=",", skip_header=1, dtype=None, encoding="utf-8",
                         ndmin=1)
    if data.dtype.names is None:  # every column a number: a plain array
        data = data.reshape(-1, len(header))
        return {name: data[:, i] for i, name in enumerate(header)}
    return {name: np.atleast_1d(data[field]) for name, field in zip(header, data.dtype.names)}


def run(config, out=None, pictures=True):
    """Runs `stride mpc`'s experiment on a configuration (its problem is the task, its mpc
    section the controller and the plant): the offline plan, the closed loop on the simulated
    plant, the open-loop baselines. Returns a dict: ``summary`` (summary.json: each loop's
    verdict, the steps' times), ``closed_loop`` and ``steps`` (closed_loop.csv and steps.csv
    as {column: numpy array}) and ``out``. With `out` the files are written there, as
    `stride mpc --out` writes them; without, in a temporary directory, removed afterwards.
    Ctrl-C stops the experiment and raises KeyboardInterrupt; nothing is written then."""
    from . import _as_config
    config = _as_config(config)
    if out is None:
        with tempfile.TemporaryDirectory(prefix="stride-mpc-") as scratch:
            result = run(config, os.path.join(scratch, "mpc"), pictures=False)
            result["out"] = None
            return result
    out = os.fspath(out)
    summary, interrupted = _core._mpc_run(config, out, pictures)
    if interrupted:
        raise KeyboardInterrupt("stride.mpc.run interrupted; %s not written" % out)
    result = {"summary": json.loads(summary), "out": out}
    for name in ("closed_loop", "steps"):
        path = os.path.join(out, name + ".csv")
        result[name] = _columns(path) if os.path.exists(path) else {}
    return result
