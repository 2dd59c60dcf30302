"""Shared fixtures of the Python tests: small PRR problems, solved once per session."""

import os
import pathlib

import pytest

import stride

EXAMPLES = pathlib.Path(os.environ.get(
    "STRIDE_EXAMPLES", pathlib.Path(__file__).resolve().parents[2] / "examples"))


@pytest.fixture(scope="session")
def examples():
    return EXAMPLES


def small_prr(N=20, **changes):
    """The paper's PRR problem on a coarse grid: solved in a fraction of a second."""
    config = stride.Config().set("problem.N", N)
    return config.with_(changes) if changes else config


@pytest.fixture(scope="session")
def solved():
    """The PRR at N = 40, solved from the naive guess."""
    return stride.solve(small_prr(40))
