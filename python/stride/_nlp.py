"""stride.Nlp with triplets and scipy.sparse matrices on top of the compiled evaluations."""

import numpy as np

from . import _core


class Nlp(_core.Nlp):
    __doc__ = _core.Nlp.__doc__

    def jacobian(self, x):
        """(rows, cols, values) of the constraint Jacobian at x (an m x n matrix)."""
        rows, cols = self.jacobian_structure
        return rows, cols, self.jacobian_values(x)

    def hessian(self, x, sigma, lam):
        """(rows, cols, values) of the lower triangle (col <= row) of the Hessian of the
        Lagrangian sigma f + lam^T g at x (an n x n symmetric matrix)."""
        rows, cols = self.hessian_structure
        return rows, cols, self.hessian_values(x, sigma, lam)

    def jacobian_matrix(self, x):
        """The Jacobian at x as a scipy.sparse CSR matrix."""
        import scipy.sparse
        rows, cols, values = self.jacobian(x)
        return scipy.sparse.csr_matrix((values, (rows, cols)), shape=(self.m, self.n))

    def hessian_matrix(self, x, sigma, lam):
        """The whole symmetric Hessian of the Lagrangian at x as a scipy.sparse CSR matrix."""
        import scipy.sparse
        rows, cols, values = self.hessian(x, sigma, lam)
        lower = scipy.sparse.coo_matrix((values, (rows, cols)), shape=(self.n, self.n))
        strictly = scipy.sparse.coo_matrix(
            (np.where(rows != cols, values, 0.0), (cols, rows)), shape=(self.n, self.n))
        return (lower + strictly).tocsr()

    def __repr__(self):
        return "<stride.Nlp %d variables, %d constraints>" % (self.n, self.m)
