"""QP backends of both controllers: OSQP (ADMM) and DAQP (dual active set), one interface.

Both solve ``min 1/2 v'Pv + q'v  s.t.  lb <= A v <= ub`` with a diagonal P, set up once; each tick
updates the vectors (and, where the problem needs it, the values of P and A on a fixed sparsity
pattern). Both warm start from the previous solve and are deterministic: OSQP with a fixed
adaptive-rho interval, DAQP by construction (its active set is kept between solves). Only the
solvers' public APIs are used. docs/mpc.md and docs/allocator.md have the measured comparison.
"""

from __future__ import annotations

from dataclasses import dataclass

import daqp
import numpy as np
import osqp
import scipy.sparse as sp

from arc_tvc_core.config import require

# DAQP exit flags (https://darnstrom.github.io/daqp/parameters).
_DAQP_STATUS = {1: 'solved', 2: 'solved', -1: 'primal_infeasible', -2: 'cycling',
                -3: 'unbounded', -4: 'max_iter', -5: 'nonconvex',
                -6: 'overdetermined_initial_active_set'}

DAQP_H_FLOOR = 1e-9
"""DAQP needs P > 0: smaller diagonal entries are raised to this. A zero weight only ever sits
on a variable that its bounds fix (the allocator's residual of an equality), where any weight
gives the same solution."""


@dataclass(frozen=True)
class OsqpSettings:
    """OSQP settings; adaptive rho on a fixed iteration interval keeps runs deterministic."""

    eps_abs: float = 1e-3             # absolute tolerance of the primal and dual residuals
    eps_rel: float = 1e-3             # relative tolerance of the residuals
    max_iter: int = 500               # ADMM iterations per (warm-started) solve
    max_iter_cold: int = 4000         # ADMM iterations of the first solve after a reset
    rho: float = 0.1                  # initial ADMM step size (adapted every interval)
    sigma: float = 1e-6               # ADMM regularization of the primal variables
    alpha: float = 1.6                # ADMM relaxation, in (0, 2)
    adaptive_rho_interval: int = 25   # iterations between rho updates; fixed: deterministic
    check_termination: int = 5        # iterations between termination checks
    scaling: int = 10                 # Ruiz equilibration iterations (0: off)
    polishing: bool = False           # re-solve the active set ADMM found, exactly
    polish_refine_iter: int = 3       # iterative refinement steps of the polish

    def validate(self) -> None:
        for name in ('eps_abs', 'rho', 'sigma'):
            require(getattr(self, name) > 0.0, name, 'must be positive')
        require(self.eps_rel >= 0.0, 'eps_rel', 'must not be negative')
        require(self.max_iter >= 1, 'max_iter', 'must be >= 1')
        require(self.max_iter_cold >= self.max_iter, 'max_iter_cold', 'must be >= max_iter')
        require(0.0 < self.alpha < 2.0, 'alpha', 'must be in (0, 2)')
        # 0 would select OSQP's automatic (time-based) interval: not reproducible.
        require(self.adaptive_rho_interval >= 1, 'adaptive_rho_interval',
                'must be >= 1 (0 selects the time-based, non-deterministic interval)')
        require(self.check_termination >= 1, 'check_termination', 'must be >= 1')
        require(self.scaling >= 0, 'scaling', 'must not be negative')
        require(self.polish_refine_iter >= 0, 'polish_refine_iter', 'must not be negative')


@dataclass(frozen=True)
class DaqpSettings:
    """DAQP settings: primal feasibility tolerance and active-set iteration limits."""

    primal_tol: float = 1e-6          # accepted constraint violation
    iter_limit: int = 200             # active-set changes per (warm-started) solve
    iter_limit_cold: int = 2000       # active-set changes of the first solve after a reset

    def validate(self) -> None:
        require(self.primal_tol > 0.0, 'primal_tol', 'must be positive')
        require(self.iter_limit >= 1, 'iter_limit', 'must be >= 1')
        require(self.iter_limit_cold >= self.iter_limit, 'iter_limit_cold',
                'must be >= iter_limit')


@dataclass(frozen=True)
class QpSolution:
    """One solve.

    Attributes
    ----------
    x : ndarray, shape (nv,)
        Primal solution (meaningful when ``ok``).
    status : str
        'solved', 'solved_inaccurate', 'max_iter', 'primal_infeasible', ... (solver's own
        status in snake case).
    ok : bool
        The solution is usable: solved (or solved inaccurately) and finite.
    iterations : int
        ADMM iterations or active-set changes.
    """

    x: np.ndarray
    status: str
    ok: bool
    iterations: int


def _finite(x: np.ndarray) -> bool:
    return bool(np.isfinite(x).all())


class OsqpQp:
    """OSQP on a fixed sparsity pattern of A.

    Parameters
    ----------
    P_diag : ndarray, shape (nv,)
        Diagonal of P.
    q, lb, ub : ndarray
        Initial vectors (OSQP's cost scaling depends on q at setup).
    A : ndarray, shape (m, nv)
        Dense constraint matrix; only the entries at ``A_idx`` are passed on.
    A_idx : tuple of ndarray
        (rows, cols) of the structural nonzeros of A in CSC order.
    settings : OsqpSettings
    y0 : ndarray, shape (m,), optional
        Dual start of a cold solve (default zero).
    """

    def __init__(self, P_diag: np.ndarray, q: np.ndarray, A: np.ndarray,
                 A_idx: tuple[np.ndarray, np.ndarray], lb: np.ndarray, ub: np.ndarray,
                 settings: OsqpSettings, y0: np.ndarray | None = None) -> None:
        n = P_diag.size
        self._A_idx = A_idx
        self._indptr = np.concatenate([[0], np.cumsum(np.bincount(A_idx[1], minlength=n))])
        self._shape = A.shape
        self._settings = settings
        self._y0 = np.zeros(A.shape[0]) if y0 is None else y0
        o = settings
        self._solver = osqp.OSQP()
        # The whole diagonal is structural (a weight that is zero now may not be later).
        P = sp.csc_matrix((np.asarray(P_diag, dtype=float), np.arange(n), np.arange(n + 1)),
                          shape=(n, n))
        self._solver.setup(P, q, self._csc(A), lb, ub,
                           eps_abs=o.eps_abs, eps_rel=o.eps_rel, max_iter=o.max_iter,
                           rho=o.rho, sigma=o.sigma, alpha=o.alpha, adaptive_rho=1,
                           adaptive_rho_interval=o.adaptive_rho_interval,
                           check_termination=o.check_termination, scaling=o.scaling,
                           polishing=o.polishing, polish_refine_iter=o.polish_refine_iter,
                           warm_starting=True, verbose=False)

    def _csc(self, A: np.ndarray) -> sp.csc_matrix:
        return sp.csc_matrix((A[self._A_idx], self._A_idx[0], self._indptr), shape=self._shape)

    def update(self, P_diag: np.ndarray | None = None, q: np.ndarray | None = None,
               A: np.ndarray | None = None, lb: np.ndarray | None = None,
               ub: np.ndarray | None = None) -> None:
        """New values of any of P's diagonal, q, A (same pattern), lb, ub.

        A change of P or A costs one refactorization of the KKT system.
        """
        kwargs = {}
        if q is not None:
            kwargs['q'] = q
        if lb is not None:
            kwargs['l'] = lb
        if ub is not None:
            kwargs['u'] = ub
        if P_diag is not None:
            kwargs['Px'] = np.ascontiguousarray(P_diag, dtype=float)
        if A is not None:
            kwargs['Ax'] = np.ascontiguousarray(A[self._A_idx])
        self._solver.update(**kwargs)

    def solve(self, cold: bool = False) -> QpSolution:
        """Solve from the previous solution; ``cold``: from (0, y0) with the cold budget."""
        if cold:
            self._solver.warm_start(x=np.zeros(self._shape[1]), y=self._y0)
            self._solver.update_settings(max_iter=self._settings.max_iter_cold)
            res = self._solver.solve(raise_error=False)
            self._solver.update_settings(max_iter=self._settings.max_iter)
        else:
            res = self._solver.solve(raise_error=False)
        val = res.info.status_val
        if val == 1:
            status = 'solved'
        elif val == 2:
            status = 'solved_inaccurate'
        elif val == 7:
            status = 'max_iter'
        else:
            status = str(res.info.status).replace(' ', '_')
        x = np.asarray(res.x)
        return QpSolution(x, status, val in (1, 2) and _finite(x), int(res.info.iter))


class DaqpQp:
    """DAQP on the dense QP (a few tens of variables and rows).

    Parameters as :class:`OsqpQp` (no ``A_idx`` and ``y0``: DAQP works on the dense A and its
    first solve starts from an empty active set). Diagonal entries of P below
    :data:`DAQP_H_FLOOR` are raised to it.
    """

    def __init__(self, P_diag: np.ndarray, q: np.ndarray, A: np.ndarray, lb: np.ndarray,
                 ub: np.ndarray, settings: DaqpSettings) -> None:
        self._settings = settings
        # Own copies, kept alive: DAQP reads these arrays again on every update.
        self._H = np.diag(np.maximum(np.asarray(P_diag, dtype=float), DAQP_H_FLOOR))
        self._H_diag = np.einsum('ii->i', self._H)      # writable view of the diagonal
        self._q, self._A, self._lb, self._ub = (np.array(v, dtype=float, order='C')
                                              for v in (q, A, lb, ub))
        self._model = daqp.Model()
        self._model.setup(self._H, self._q, self._A, self._ub, self._lb,
                          np.zeros(A.shape[0], dtype=np.int32))
        self._model.settings = {'primal_tol': settings.primal_tol,
                                'iter_limit': settings.iter_limit}
        self._limit = settings.iter_limit

    def update(self, P_diag: np.ndarray | None = None, q: np.ndarray | None = None,
               A: np.ndarray | None = None, lb: np.ndarray | None = None,
               ub: np.ndarray | None = None) -> None:
        """New values of any of P's diagonal, q, A, lb, ub (the active set is kept)."""
        kwargs = {}
        if P_diag is not None:
            self._H_diag[:] = np.maximum(P_diag, DAQP_H_FLOOR)
            kwargs['H'] = self._H
        if q is not None:
            self._q[:] = q
            kwargs['f'] = self._q
        if A is not None:
            self._A[:] = A
            kwargs['A'] = self._A
        if ub is not None:
            self._ub[:] = ub
            kwargs['bupper'] = self._ub
        if lb is not None:
            self._lb[:] = lb
            kwargs['blower'] = self._lb
        self._model.update(**kwargs)

    def solve(self, cold: bool = False) -> QpSolution:
        """Solve from the previous active set; ``cold``: with the cold-start budget."""
        s = self._settings
        limit = s.iter_limit_cold if cold else s.iter_limit
        if limit != self._limit:
            self._model.settings = {'iter_limit': limit}
            self._limit = limit
        x, _, exitflag, info = self._model.solve()
        x = np.asarray(x)
        status = _DAQP_STATUS.get(exitflag, f'exitflag_{exitflag}')
        return QpSolution(x, status, exitflag > 0 and _finite(x), int(info['iterations']))
