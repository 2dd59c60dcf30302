"""stride.Nlp from Python: the sizes, the bounds, and the exact derivatives against central
finite differences at random points (fixed seeds), the patterns included."""

import pickle
import re

import numpy as np
import pytest

import stride
from conftest import small_prr


@pytest.fixture(scope="module")
def nlp():
    return stride.Nlp(small_prr(6))


def random_point(nlp, seed):
    rng = np.random.default_rng(seed)
    lo = np.maximum(nlp.x_lower, nlp.x0 - 1.0)
    hi = np.minimum(nlp.x_upper, nlp.x0 + 1.0)
    return lo + (hi - lo) * rng.random(nlp.n)


def test_sizes_bounds_and_the_naive_guess(nlp):
    assert nlp.n > 0 and nlp.m > 0
    for a, size in ((nlp.x0, nlp.n), (nlp.x_lower, nlp.n), (nlp.x_upper, nlp.n),
                    (nlp.g_lower, nlp.m), (nlp.g_upper, nlp.m)):
        assert a.shape == (size,)
        assert not a.flags.writeable
    assert np.all(nlp.x_lower <= nlp.x0) and np.all(nlp.x0 <= nlp.x_upper)
    assert nlp.variable_name(0).startswith("q1")
    with pytest.raises(IndexError):
        nlp.constraint_name(nlp.m)


def test_the_patterns_have_no_duplicates_and_the_hessian_is_a_lower_triangle(nlp):
    rows, cols = nlp.jacobian_structure
    assert len(set(zip(rows.tolist(), cols.tolist()))) == len(rows)
    assert rows.max() < nlp.m and cols.max() < nlp.n
    rows, cols = nlp.hessian_structure
    assert len(set(zip(rows.tolist(), cols.tolist()))) == len(rows)
    assert np.all(cols <= rows)


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_the_gradient_and_the_jacobian_match_central_differences(nlp, seed):
    x = random_point(nlp, seed)
    eps = 1e-6
    J = nlp.jacobian_matrix(x).toarray()
    g = nlp.gradient(x)
    fd_J = np.empty((nlp.m, nlp.n))
    fd_g = np.empty(nlp.n)
    for i in range(nlp.n):
        e = np.zeros(nlp.n)
        e[i] = eps
        fd_J[:, i] = (nlp.constraints(x + e) - nlp.constraints(x - e)) / (2 * eps)
        fd_g[i] = (nlp.objective(x + e) - nlp.objective(x - e)) / (2 * eps)
    scale = max(1.0, np.abs(fd_J).max())
    assert np.abs(J - fd_J).max() <= 1e-6 * scale
    assert np.abs(g - fd_g).max() <= 1e-6 * max(1.0, np.abs(fd_g).max())
    # Nothing missing: every entry the differences see is in the pattern.
    rows, cols = nlp.jacobian_structure
    inside = np.zeros((nlp.m, nlp.n), dtype=bool)
    inside[rows, cols] = True
    assert not np.any((np.abs(fd_J) > 1e-7 * scale) & ~inside)


@pytest.mark.parametrize("seed", [4, 5])
def test_the_hessian_of_the_lagrangian_matches_central_differences(nlp, seed):
    x = random_point(nlp, seed)
    rng = np.random.default_rng(100 + seed)
    lam = rng.standard_normal(nlp.m)
    sigma = 0.7
    H = nlp.hessian_matrix(x, sigma, lam).toarray()
    assert np.allclose(H, H.T)
    eps = 1e-5

    def grad_lagrangian(z):
        return sigma * nlp.gradient(z) + nlp.jacobian_matrix(z).T @ lam

    fd = np.empty((nlp.n, nlp.n))
    for i in range(nlp.n):
        e = np.zeros(nlp.n)
        e[i] = eps
        fd[:, i] = (grad_lagrangian(x + e) - grad_lagrangian(x - e)) / (2 * eps)
    fd = 0.5 * (fd + fd.T)
    scale = max(1.0, np.abs(fd).max())
    assert np.abs(H - fd).max() <= 1e-5 * scale
    rows, cols = nlp.hessian_structure
    inside = np.zeros((nlp.n, nlp.n), dtype=bool)
    inside[rows, cols] = True
    inside |= inside.T
    assert not np.any((np.abs(fd) > 1e-6 * scale) & ~inside)


def test_the_objective_is_the_solvers(solved):
    nlp = stride.Nlp(solved.config)
    assert nlp.objective(solved.x) == pytest.approx(solved.objective, rel=1e-12)
    g = nlp.constraints(solved.x)
    assert np.all(g >= nlp.g_lower - 1e-6) and np.all(g <= nlp.g_upper + 1e-6)


def test_a_point_of_the_wrong_size_is_refused_naming_the_sizes(nlp):
    with pytest.raises(ValueError, match="this NLP has %d" % nlp.n):
        nlp.objective(np.zeros(nlp.n + 1))
    with pytest.raises(ValueError, match="lam"):
        nlp.hessian(nlp.x0, 1.0, np.zeros(3))
    with pytest.raises(ValueError):
        nlp.gradient(np.zeros((2, nlp.n)))


def test_a_nan_is_an_evaluation_error_naming_where(nlp):
    x = np.array(nlp.x0)
    x[4] = np.nan
    for evaluate in (nlp.objective, nlp.gradient, nlp.constraints, nlp.jacobian_values,
                     lambda z: nlp.hessian_values(z, 1.0, np.zeros(nlp.m))):
        with pytest.raises(stride.EvaluationError, match=r"x\[4\] = nan \(%s\)"
                           % re.escape(nlp.variable_name(4))):
            evaluate(x)


def test_an_nlp_pickles_as_its_configuration(nlp):
    again = pickle.loads(pickle.dumps(nlp))
    assert isinstance(again, stride.Nlp)
    assert again.n == nlp.n and again.m == nlp.m
    x = random_point(nlp, 9)
    assert again.objective(x) == nlp.objective(x)
