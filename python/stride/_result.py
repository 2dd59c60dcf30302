"""What a solve returns: a Result (status, figures, multipliers, summary) and its Trajectory."""

import json

import numpy as np


class Trajectory:
    """trajectory.csv in memory: one row per node k = 0..N.

    ``t`` (N+1,), ``q`` and ``qd`` (N+1, dof), ``u`` (N+1, actuated) and ``forces``
    (N+1, 2 * contacts: ft, fn per contact), the controls and forces of interval k on row k and
    the last row repeating the last interval's, as trajectory.csv writes them. Every column is
    also there by its name (``traj["q1"]``, ``traj["fn"]``); ``columns`` lists them in order and
    ``table`` holds them all.
    """

    def __init__(self, columns, table, dof, actuated, contacts):
        self.columns = list(columns)
        self.table = np.asarray(table, dtype=float)
        self.dof, self.actuated, self.contacts = int(dof), int(actuated), int(contacts)
        if self.table.ndim != 2 or self.table.shape[1] != len(self.columns):
            raise ValueError("a trajectory table of shape %s for %d columns"
                             % (self.table.shape, len(self.columns)))
        if len(self.columns) != 1 + 2 * self.dof + self.actuated + 2 * self.contacts:
            raise ValueError("%d columns for %d coordinates, %d controls and %d contacts"
                             % (len(self.columns), self.dof, self.actuated, self.contacts))

    def _block(self, begin, width):
        return self.table[:, begin:begin + width]

    @property
    def t(self):
        return self.table[:, 0]

    @property
    def q(self):
        return self._block(1, self.dof)

    @property
    def qd(self):
        return self._block(1 + self.dof, self.dof)

    @property
    def u(self):
        return self._block(1 + 2 * self.dof, self.actuated)

    @property
    def forces(self):
        return self._block(1 + 2 * self.dof + self.actuated, 2 * self.contacts)

    def __getitem__(self, column):
        try:
            return self.table[:, self.columns.index(column)]
        except ValueError:
            raise KeyError("%r: not a column (the columns: %s)"
                           % (column, ", ".join(self.columns))) from None

    def __contains__(self, column):
        return column in self.columns

    def __len__(self):
        return self.table.shape[0]

    def to_dict(self):
        """Every column by name, e.g. for pandas.DataFrame(traj.to_dict())."""
        return {c: self.table[:, i].copy() for i, c in enumerate(self.columns)}

    def __repr__(self):
        return "<stride.Trajectory %d nodes: %s>" % (len(self), ", ".join(self.columns))


class Result:
    """One run of stride.solve: its answer (the strategy's last solve, or the one it chose).

    ``status`` (``"converged"``, ``"max_iterations"``, ``"interrupted"``, ...), ``converged``,
    ``objective`` (J), ``iterations`` (every stage's), ``violation`` (of the constraints and
    the bounds, recomputed at the point), ``wall_s`` and ``cpu_s`` (every stage's, set-up
    included), ``x``, ``multipliers`` (``lambda``, ``z_lower``, ``z_upper``: what a warm start
    carries on), ``trajectory``, ``summary`` (the answer's summary.json as a dict), ``stages``
    (each solve's line of a strategy's summary), ``config`` (what ran) and ``out`` (where its
    files were written, or None). Results pickle.
    """

    def __init__(self, raw, config):
        answer = raw["answer"]
        self.summary = json.loads(answer["summary"])
        self.stages = list(raw["stages"])
        self.status = answer["status"]
        self.converged = bool(raw["converged"])
        self.objective = float(answer["objective"])
        self.iterations = int(raw["iterations"])
        self.constraint_violation = float(answer["constraint_violation"])
        self.bound_violation = float(answer["bound_violation"])
        self.wall_s = float(raw["wall_s"])
        self.cpu_s = float(raw["cpu_s"])
        self.strategy = raw["strategy"]
        self.backend = raw["backend"]
        self.answer_note = raw["answer_note"]
        self.out = raw["out"]
        self.config = config
        self.x = answer["x"]
        self.multipliers = {k: answer[k] for k in ("lambda", "z_lower", "z_upper")}
        model = self.summary["model"]
        self.trajectory = Trajectory(answer["columns"], answer["table"], model["dof"],
                                     model["actuated"], model["contacts"])
        self._problem_yaml = raw["config"]
        self._path = raw["path"]

    @property
    def violation(self):
        return max(self.constraint_violation, self.bound_violation)

    def _warm(self):
        """The point and multipliers a later solve starts from, with the problem they solve."""
        return {"config": self._problem_yaml, "path": self._path, "x": self.x,
                **self.multipliers}

    def __repr__(self):
        return ("<stride.Result %s: J %.6g, %d iterations, violation %.1e, %.3f s CPU (%s on %s)>"
                % (self.status, self.objective, self.iterations, self.violation, self.cpu_s,
                   self.strategy, self.backend))
