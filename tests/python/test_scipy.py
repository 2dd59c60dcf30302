"""The same exact derivatives routed to Python solvers: scipy solves a small PRR from
stride.Nlp, and Ipopt agrees with its answer."""

import numpy as np
import pytest
import scipy.optimize

import stride
from conftest import small_prr


class FreeVariables:
    """The NLP over its free variables: scipy's trust-constr treats a variable whose bounds are
    equal (the fixed start) as an inequality pair, and crawls."""

    def __init__(self, nlp):
        self.nlp = nlp
        self.free = nlp.x_lower < nlp.x_upper
        self.base = np.where(self.free, nlp.x0, nlp.x_lower)

    def full(self, z):
        x = self.base.copy()
        x[self.free] = z
        return x

    def objective(self, z):
        return self.nlp.objective(self.full(z))

    def gradient(self, z):
        return self.nlp.gradient(self.full(z))[self.free]

    def constraints(self, z):
        return self.nlp.constraints(self.full(z))

    def jacobian(self, z):
        return self.nlp.jacobian_matrix(self.full(z))[:, self.free]

    def hessian(self, z, sigma, lam):
        return self.nlp.hessian_matrix(self.full(z), sigma, lam)[self.free][:, self.free]


def test_scipy_trust_constr_solves_the_prr_and_ipopt_agrees_with_its_answer():
    config = small_prr(20)
    nlp = stride.Nlp(config)
    p = FreeVariables(nlp)
    zero = np.zeros(nlp.m)
    result = scipy.optimize.minimize(
        p.objective, nlp.x0[p.free], method="trust-constr", jac=p.gradient,
        hess=lambda z: p.hessian(z, 1.0, zero),
        bounds=scipy.optimize.Bounds(nlp.x_lower[p.free], nlp.x_upper[p.free]),
        constraints=[scipy.optimize.NonlinearConstraint(
            p.constraints, nlp.g_lower, nlp.g_upper, jac=p.jacobian,
            hess=lambda z, v: p.hessian(z, 0.0, v))],
        options={"maxiter": 6000, "gtol": 1e-8, "xtol": 1e-12})
    assert result.status in (1, 2), result.message  # converged by gtol or xtol
    assert result.constr_violation < 1e-8
    # Ipopt, started at scipy's answer, finds the same local optimum there (a small PRR has
    # several: from the naive guess Ipopt finds another, J 0.564 against scipy's 0.401).
    ipopt = stride.solve(config, warm_start=p.full(result.x))
    assert ipopt.converged
    assert ipopt.objective == pytest.approx(result.fun, rel=1e-6)
    assert ipopt.iterations < 60


def test_scipy_slsqp_started_at_ipopts_answer_stays_there():
    config = small_prr(10)
    nlp = stride.Nlp(config)
    ipopt = stride.solve(config, strategy="auto")
    assert ipopt.converged
    p = FreeVariables(nlp)
    equal = nlp.g_lower == nlp.g_upper
    assert equal.all()  # the PRR's constraints are all equalities
    result = scipy.optimize.minimize(
        p.objective, ipopt.x[p.free], jac=p.gradient, method="SLSQP",
        bounds=scipy.optimize.Bounds(nlp.x_lower[p.free], nlp.x_upper[p.free]),
        constraints=[{"type": "eq", "fun": lambda z: p.constraints(z) - nlp.g_lower,
                      "jac": lambda z: p.jacobian(z).toarray()}],
        options={"maxiter": 200, "ftol": 1e-12})
    assert result.success, result.message
    assert result.nit < 10
    assert result.fun == pytest.approx(ipopt.objective, rel=1e-9)
