"""QP backends of the linear MPC: OSQP (ADMM) and DAQP (dual active set), one interface.

Both solve ``min 1/2 v'Pv + q'v  s.t.  lb <= A v <= ub`` with a diagonal P, set up once; each tick
updates the vectors, and the values of A when the model is re-linearized (same sparsity). Both
warm start from the previous tick and are deterministic: OSQP with a fixed adaptive-rho
interval, DAQP by construction (its active set is kept between solves). See docs/mpc.md for the
measured comparison and the choice of the default.
"""

from __future__ import annotations

from dataclasses import dataclass

import daqp
import numpy as np
import osqp
import scipy.sparse as sp

from arc_tvc_mpc.core.params import DaqpParams, OsqpParams

# DAQP exit flags (https://darnstrom.github.io/daqp/parameters).
_DAQP_STATUS = {1: 'solved', 2: 'solved', -1: 'primal_infeasible', -2: 'cycling',
                -3: 'unbounded', -4: 'max_iter', -5: 'nonconvex',
                -6: 'overdetermined_initial_active_set'}


@dataclass(frozen=True)
class QpSolution:
    """One solve: primal v (nv,), our status string, whether v is usable, iterations."""

    x: np.ndarray
    status: str
    ok: bool
    iterations: int


def osqp_status(info) -> tuple[str, bool]:
    """Map OSQP's status to (our status string, solution usable)."""
    if info.status_val == 1:
        return 'solved', True
    if info.status_val == 2:
        return 'solved_inaccurate', True
    if info.status_val == 7:
        return 'max_iter_fallback', False
    return info.status.replace(' ', '_') + '_fallback', False


def daqp_status(exitflag: int) -> tuple[str, bool]:
    """Map DAQP's exit flag to (our status string, solution usable)."""
    name = _DAQP_STATUS.get(exitflag, f'daqp_exitflag_{exitflag}')
    if exitflag > 0:
        return name, True
    return name + '_fallback', False


class OsqpQp:
    """OSQP on a fixed sparsity pattern of A.

    Parameters
    ----------
    Px : ndarray, shape (nv,)
        Diagonal of P.
    q, lb, ub : ndarray
        Initial vectors (OSQP's cost scaling depends on q at setup).
    A : ndarray, shape (m, nv)
        Dense constraint matrix; only the entries at ``A_idx`` are passed on.
    A_idx : tuple of ndarray
        (rows, cols) of the structural nonzeros of A in CSC order.
    settings : OsqpParams
    y0 : ndarray, shape (m,)
        Dual start of a cold solve.
    """

    def __init__(self, Px: np.ndarray, q: np.ndarray, A: np.ndarray,
                 A_idx: tuple[np.ndarray, np.ndarray], lb: np.ndarray, ub: np.ndarray,
                 settings: OsqpParams, y0: np.ndarray) -> None:
        self._A_idx = A_idx
        self._indptr = np.concatenate([[0], np.cumsum(np.bincount(A_idx[1],
                                                                  minlength=Px.size))])
        self._shape = A.shape
        self._settings = settings
        self._y0 = y0
        o = settings
        self._solver = osqp.OSQP()
        self._solver.setup(sp.diags(Px, format='csc'), q, self._csc(A), lb, ub,
                           eps_abs=o.eps_abs, eps_rel=o.eps_rel, max_iter=o.max_iter,
                           rho=o.rho, alpha=o.alpha, adaptive_rho=1,
                           adaptive_rho_interval=o.adaptive_rho_interval,
                           check_termination=o.check_termination, scaling=o.scaling,
                           polishing=o.polishing, warm_starting=True, verbose=False)

    def _csc(self, A: np.ndarray) -> sp.csc_matrix:
        return sp.csc_matrix((A[self._A_idx], self._A_idx[0], self._indptr), shape=self._shape)

    def update_vectors(self, q: np.ndarray, lb: np.ndarray, ub: np.ndarray) -> None:
        """New q, lb, ub."""
        self._solver.update(q=q, l=lb, u=ub)

    def update_matrix(self, A: np.ndarray) -> None:
        """New values of A (one KKT refactorization)."""
        self._solver.update(Ax=A[self._A_idx])

    def solve(self, cold: bool) -> QpSolution:
        """Solve from the previous solution; ``cold`` (first solve): from (0, y0), cold budget."""
        if cold:
            self._solver.warm_start(x=np.zeros(self._shape[1]), y=self._y0)
            self._solver.update_settings(max_iter=self._settings.max_iter_cold)
            res = self._solver.solve(raise_error=False)
            self._solver.update_settings(max_iter=self._settings.max_iter)
        else:
            res = self._solver.solve(raise_error=False)
        status, ok = osqp_status(res.info)
        return QpSolution(res.x, status, ok, int(res.info.iter))


class DaqpQp:
    """DAQP on the dense QP (31 variables, ~150 rows at the default horizon).

    Parameters as :class:`OsqpQp` (``A_idx`` and ``y0`` are not needed: DAQP works on the dense
    A and its first solve starts from an empty active set).
    """

    def __init__(self, Px: np.ndarray, q: np.ndarray, A: np.ndarray, lb: np.ndarray,
                 ub: np.ndarray, settings: DaqpParams) -> None:
        self._settings = settings
        self._H = np.diag(Px)
        self._sense = np.zeros(A.shape[0], dtype=np.int32)
        self._model = daqp.Model()
        self._setup(q, A, lb, ub)

    def _setup(self, q: np.ndarray, A: np.ndarray, lb: np.ndarray, ub: np.ndarray) -> None:
        # Own copies, kept alive: the model is updated from them in place.
        self._q, self._A, self._lb, self._ub = (np.array(v, dtype=float, order='C')
                                              for v in (q, A, lb, ub))
        self._model.setup(self._H, self._q, self._A, self._ub, self._lb, self._sense)
        self._model.settings = {'primal_tol': self._settings.primal_tol}

    def update_vectors(self, q: np.ndarray, lb: np.ndarray, ub: np.ndarray) -> None:
        """New q, lb, ub (the active set of the previous solve is kept: the warm start)."""
        self._q[:], self._lb[:], self._ub[:] = q, lb, ub
        self._model.update(f=self._q, bupper=self._ub, blower=self._lb)

    def update_matrix(self, A: np.ndarray) -> None:
        """New values of A (DAQP refreshes its factors of the working set)."""
        self._A[:] = A
        self._model.update(A=self._A)

    def solve(self, cold: bool) -> QpSolution:
        """Solve from the previous active set; ``cold`` (first solve): the cold budget."""
        s = self._settings
        self._model.settings = {'iter_limit': s.iter_limit_cold if cold else s.iter_limit}
        x, _, exitflag, info = self._model.solve()
        status, ok = daqp_status(exitflag)
        return QpSolution(np.asarray(x), status, ok, int(info['iterations']))
