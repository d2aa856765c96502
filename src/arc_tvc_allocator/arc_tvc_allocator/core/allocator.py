"""Three-mode QP torque allocator of the four in-wheel motors (paper section 3.2).

Decision variable: the wheel-frame longitudinal tire forces F_x (4,), order FL, FR, RL, RR,
scaled by F_n = m g / 4 inside the QP. Each tick the allocator

1. estimates the wheel loads (eq. 10), slip angles and lateral forces (eq. 9),
2. bounds every F_x by the friction circle and the motor envelope (eq. 28),
3. picks the mode from the stability index (eq. 27) and the tire saturation flags,
4. solves one QP (DAQP or OSQP, ``params.solver``) in which the force and yaw-moment residuals
   are variables, fixed to zero by their bounds where the mode makes them equalities, and
5. returns T = F_x r_w (eq. 29).

The QP of each mode, the normalization of the weights and every choice the paper leaves open
are in docs/allocator.md.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import daqp
import numpy as np
import osqp
import scipy.sparse as sp

from arc_tvc_allocator.core.loads import WheelLoadModel
from arc_tvc_allocator.core.params import AllocatorParams
from arc_tvc_allocator.core.tire_estimate import TireEstimator
from arc_tvc_plant.core.vehicle import G, VehicleParams, motor_torque_limit

INF = 1e30
"""OSQP's infinity: a row with these bounds is free (the soft form of an equality)."""

_STATUS_SOLVED = osqp.SolverStatus.OSQP_SOLVED
_STATUS_INACCURATE = osqp.SolverStatus.OSQP_SOLVED_INACCURATE
_FEASIBILITY_TOL = 1e-9   # normalized units of the equality rows
# Fixed CSC pattern of A (8 x 6): column j < 4 (z_j) has rows j, 6, 7; column 4 (e_F) rows
# 4, 6; column 5 (e_M) rows 5, 7. Updates change values only, never the sparsity.
_A_ROWS = np.array([0, 6, 7, 1, 6, 7, 2, 6, 7, 3, 6, 7, 4, 6, 5, 7])
_A_INDPTR = np.array([0, 3, 6, 9, 12, 14, 16])
_A_RESIDUAL = np.array([1.0, -1.0, 1.0, -1.0])
_DIAG6 = np.arange(6)
_A_PATTERN = np.zeros((8, 6))
_A_PATTERN[_DIAG6, _DIAG6] = 1.0
_A_PATTERN[6, 4] = _A_PATTERN[7, 5] = -1.0
# DAQP needs H > 0. A zero weight (W_Mz = 0.01 SI at SI = 0) only ever sits on a residual that
# its bounds fix to zero, where any weight gives the same solution.
_H_FLOOR = 1e-9
_DAQP_SOLVED = (1, 2)

@dataclass(frozen=True, eq=False)
class AllocatorState:
    """What the car measures for the allocator (SI units, ISO axes).

    Attributes
    ----------
    vx, vy : float
        Body velocity at the CG [m/s].
    r : float
        Yaw rate [rad/s], CCW positive.
    ax, ay : float
        Body acceleration at the CG [m/s^2], gravity removed.
    delta : float
        Front road-wheel angle [rad], positive = turned left.
    omega : ndarray, shape (4,)
        Wheel speeds [rad/s], order FL, FR, RL, RR.
    mu : float
        Road friction estimate [-].
    gamma_r : float
        Rear camber actuator angle [rad] (CamberCommand sign); 0 without active camber.
    """

    vx: float
    vy: float
    r: float
    ax: float
    ay: float
    delta: float
    omega: np.ndarray
    mu: float
    gamma_r: float = 0.0

    @property
    def beta(self) -> float:
        """Sideslip angle at the CG [rad]."""
        return math.atan2(self.vy, self.vx)


@dataclass(frozen=True, eq=False)
class AllocationResult:
    """One allocation step; arrays of shape (4,) in wheel order FL, FR, RL, RR.

    Attributes
    ----------
    torque : ndarray
        Motor torque commands T = F_x r_w [N*m], positive = driving.
    fx : ndarray
        Longitudinal tire forces, wheel frame [N].
    mode : int
        Mode selected from SI and the saturation flags (1, 2 or 3; 3 for invalid input).
    si : float
        Stability index of eq. 27 [-].
    mz_achieved : float
        Yaw moment of the longitudinal forces [N*m] (with track and front steer angle).
    fx_achieved : float
        Body-x sum of the longitudinal forces [N].
    saturated : ndarray of bool
        Tire saturation flags: |F_y| >= saturation_utilization * mu F_z (failed wheels never).
    equality_relaxed : bool
        The mode's equalities could not be met inside the bounds; a softer form was solved.
    status : str
        Solver status ('solved', OSQP's status text or 'daqp exit flag N'), 'solved (interior)'
        (form III solved in closed form, no bound active) or 'invalid input'.
    solved : bool
        The solver reported an optimal solution.
    fallback : bool
        The QP result was not usable; equal split of F_xd clipped to the bounds was returned.
    iterations : int
        Solver iterations (ADMM or active-set).
    solve_time_s : float
        Wall time of the whole step [s].
    fz, fy : ndarray
        Vertical load (eq. 10) and lateral force (eq. 9) estimates [N].
    fx_bound : ndarray
        Bound of eq. 28 on |F_x| [N] (0 for a failed motor).
    """

    torque: np.ndarray
    fx: np.ndarray
    mode: int
    si: float
    mz_achieved: float
    fx_achieved: float
    saturated: np.ndarray
    equality_relaxed: bool
    status: str
    solved: bool
    fallback: bool
    iterations: int
    solve_time_s: float
    fz: np.ndarray = field(repr=False)
    fy: np.ndarray = field(repr=False)
    fx_bound: np.ndarray = field(repr=False)


def stability_index(vx: float, vy: float, r: float, mu: float, beta_max_coeff: float = 0.02,
                    v_min: float = 1.0) -> float:
    """Phase-plane stability index of eq. 27.

    Parameters
    ----------
    vx, vy : float
        Body velocity at the CG [m/s]; beta = atan2(vy, vx).
    r : float
        Yaw rate [rad/s].
    mu : float
        Road friction estimate [-] (> 0).
    beta_max_coeff : float
        beta_max = atan(beta_max_coeff * mu * g) [s^2/m].
    v_min : float
        Floor on V_x in r_max = mu g / V_x [m/s].

    Returns
    -------
    float
        sqrt((r / r_max)^2 + (beta / beta_max)^2) [-].
    """
    r_max = mu * G / max(vx, v_min)
    beta_max = math.atan(beta_max_coeff * mu * G)
    return math.hypot(r / r_max, math.atan2(vy, vx) / beta_max)


def select_mode(si: float, any_saturated: bool, si_mode2: float = 0.1,
                si_mode3: float = 0.3) -> int:
    """Mode of section 3.2.1: III if SI >= si_mode3 or a tire is saturated, else II/I by SI."""
    if any_saturated or si >= si_mode3:
        return 3
    return 2 if si >= si_mode2 else 1


def mode_weights(mode: int, si: float, params: AllocatorParams) -> tuple[float, float]:
    """Weights (W_Fd, W_Mz) of the normalized residuals in the QP form of ``mode``."""
    if mode == 1:
        return params.w_fd, params.w_mz1_per_si * si
    if mode == 2:
        return params.w_fd, params.w_mz2_per_si * si
    return params.w_fd, params.w_mz3_base + params.w_mz3_per_si2 * si * si


def force_rows(delta: float, positions: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Body-x force and yaw moment per unit wheel-frame F_x, shape (4,) each.

    Front forces act along the steered wheel: body components F_x cos(delta), F_x sin(delta);
    yaw moment Mz = sum_i x_i F_by,i - y_i F_bx,i (CCW positive), the plant's geometry.

    Parameters
    ----------
    delta : float
        Front road-wheel angle [rad] (rear wheels unsteered).
    positions : ndarray, shape (4, 2)
        Wheel contact points (x, y) relative to the CG [m].
    """
    c = np.array([math.cos(delta), math.cos(delta), 1.0, 1.0])
    s = np.array([math.sin(delta), math.sin(delta), 0.0, 0.0])
    return c, positions[:, 0] * s - positions[:, 1] * c


def equalities_feasible(G_eq: np.ndarray, b: np.ndarray, lb: np.ndarray, ub: np.ndarray,
                        tol: float = _FEASIBILITY_TOL) -> bool:
    """Whether G_eq z = b has a solution with lb <= z <= ub.

    The image of the box is a zonotope with center G_eq (lb + ub) / 2 and generators
    h_j = G_eq[:, j] (ub_j - lb_j) / 2: for one row an interval, for two rows a polygon whose
    edge normals are perpendicular to the generators. b lies in it iff it satisfies the support
    inequality |n . (b - center)| <= sum_j |n . h_j| of every edge normal n; the two axes are
    added as normals so that degenerate polygons (a segment, a point) are handled too.

    Parameters
    ----------
    G_eq : ndarray, shape (k, 4), k in (1, 2)
        Equality rows.
    b : ndarray, shape (k,)
        Right-hand sides.
    lb, ub : ndarray, shape (4,)
        Box bounds, lb <= ub.
    tol : float
        Slack allowed on each support inequality, per unit length of the normal.
    """
    # Plain floats: for a 2 x 4 problem numpy's per-call overhead dominates.
    half = (0.5 * (ub - lb)).tolist()
    mid = (0.5 * (ub + lb)).tolist()
    rows = G_eq.tolist()
    H = [[g * w for g, w in zip(row, half)] for row in rows]
    d = [bi - sum(g * c for g, c in zip(row, mid)) for bi, row in zip(b.tolist(), rows)]
    if len(rows) == 1:
        return abs(d[0]) <= sum(map(abs, H[0])) + tol
    h0, h1 = H
    for n0, n1 in [(-y, x) for x, y in zip(h0, h1)] + [(1.0, 0.0), (0.0, 1.0)]:
        support = sum(abs(n0 * x + n1 * y) for x, y in zip(h0, h1))
        if abs(n0 * d[0] + n1 * d[1]) > support + tol * math.hypot(n0, n1):
            return False
    return True


def build_qp(fx_demand: float, mz_demand: float, a_fx: np.ndarray, a_mz: np.ndarray,
             fz: np.ndarray, mu: float, fx_bound: np.ndarray, mode: int, si: float,
             params: AllocatorParams, vehicle: VehicleParams,
             ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, int]:
    """The QP of one step, in x = [z, e_F, e_M] with z = F_x / F_n, F_n = m g / 4.

    minimize 1/2 x' P x  subject to  lb <= A x <= ub, with

    * P = diag(W_w d_1^2 .. W_w d_4^2, W_Fd, W_Mz), d_i = F_n / (mu F_z,i): the tire workload
      sum (F_x,i / (mu F_z,i))^2 and the weighted squared residuals;
    * rows 0-3: the bounds of eq. 28 on z;
    * rows 4, 5: e_F, e_M, fixed to 0 where the form makes them equalities, else free;
    * rows 6, 7: g_F z - e_F = b_F and g_M z - e_M = b_M, the force and yaw-moment residuals
      normalized by mu m g and mu m g T/2.

    The residuals as variables keep P diagonal: a large W_Mz is then a diagonal scale that
    OSQP's equilibration removes, where the condensed form (W_Mz g_M g_M') is ill-conditioned.
    The form solved is the mode's unless its equalities cannot be met inside the bounds: then
    Mode I falls back to Mode II's form (yaw moment kept, force soft) and Mode II to Mode III's
    (both soft), with that form's weights.

    Parameters
    ----------
    fx_demand, mz_demand : float
        F_xd [N] and Delta M_z [N*m].
    a_fx, a_mz : ndarray, shape (4,)
        Rows of :func:`force_rows`.
    fz : ndarray, shape (4,)
        Vertical loads [N].
    mu : float
        Friction estimate [-].
    fx_bound : ndarray, shape (4,)
        Bound on |F_x| [N].
    mode : int
        Mode selected by :func:`select_mode`.
    si : float
        Stability index [-].
    params : AllocatorParams
        Weights and floors.
    vehicle : VehicleParams
        Mass and track (normalization).

    Returns
    -------
    P : ndarray, shape (6, 6)
    q : ndarray, shape (6,)
        Zero (kept for the standard QP form).
    A : ndarray, shape (8, 6)
    lb, ub : ndarray, shape (8,)
    form : int
        QP form solved (>= mode).
    """
    f_n = vehicle.m * G / 4.0
    f_ref = mu * vehicle.m * G
    m_ref = 0.5 * f_ref * vehicle.track
    A = _A_PATTERN.copy()
    A[6, :4] = a_fx * (f_n / f_ref)
    A[7, :4] = a_mz * (f_n / m_ref)
    g = A[6:, :4]
    b = np.array([fx_demand / f_ref, mz_demand / m_ref])
    z_bound = fx_bound / f_n
    form = mode
    if form == 1 and not equalities_feasible(g, b, -z_bound, z_bound):
        form = 2
    if form == 2 and not equalities_feasible(g[1:], b[1:], -z_bound, z_bound):
        form = 3
    d = f_n / (mu * np.maximum(fz, params.fz_min))
    w_f, w_m = mode_weights(form, si, params)
    P = np.diag([*(params.w_workload * d * d).tolist(), w_f, w_m])
    # Residual rows free for a soft target; form I fixes both, form II only e_M.
    lb = np.empty(8)
    ub = np.empty(8)
    ub[:4] = z_bound
    lb[:4] = -z_bound
    ub[4] = INF if form >= 2 else 0.0
    ub[5] = INF if form >= 3 else 0.0
    lb[4:6] = -ub[4:6]
    lb[6:] = ub[6:] = b
    return P, np.zeros(6), A, lb, ub, form


class Allocator:
    """Three-mode QP allocator, built once; :meth:`step` once per control period.

    Parameters
    ----------
    params : AllocatorParams
        Thresholds, weights, solver settings and the k(alpha) fit.
    vehicle : VehicleParams
        Geometry, masses, wheel radius and motor envelope (the plant's own data).
    torque_vectoring : bool
        False for the configurations without TVC: every step returns the equal split of
        F_xd (clipped to the bounds of eq. 28) and only reports mode, SI and bounds.
    """

    def __init__(self, params: AllocatorParams, vehicle: VehicleParams,
                 torque_vectoring: bool = True) -> None:
        self.params = params
        self.vehicle = vehicle
        self.torque_vectoring = torque_vectoring
        self.positions = vehicle.wheel_positions()
        self.load_model = WheelLoadModel(vehicle)
        self.tire = TireEstimator(vehicle, params.tire_slope, params.v_min)
        self._f_n = vehicle.m * G / 4.0
        self._no_failure = np.zeros(4, dtype=bool)
        P, q, A, lb, ub, _ = build_qp(0.0, 0.0, *force_rows(0.0, self.positions),
                                 self.load_model.fz_static, 1.0,
                                 np.full(4, vehicle.T_max / vehicle.r_w), 1, 0.0, params,
                                 vehicle)
        if params.solver == 'daqp':
            # DAQP reads the arrays given to setup again on every update: keep them and
            # update them in place.
            self._dq = (np.diag(np.maximum(P.diagonal(), _H_FLOOR)), q, A, ub, lb)
            self._daqp = daqp.Model()
            self._daqp.setup(*self._dq, np.zeros(8, dtype=np.int32))
            self._daqp.settings = {'primal_tol': params.daqp.primal_tol,
                                   'iter_limit': params.daqp.iter_limit}
        else:
            self._qp = self._new_osqp(P, q, A, lb, ub)

    def _new_osqp(self, P: np.ndarray, q: np.ndarray, A: np.ndarray, lb: np.ndarray,
                  ub: np.ndarray):
        """OSQP set up on the fixed sparsity pattern; returns its extension object."""
        solver = osqp.OSQP()
        s = self.params.osqp
        solver.setup(
            sp.csc_matrix((P.diagonal().copy(), _DIAG6, np.arange(7)), shape=(6, 6)), q,
            sp.csc_matrix((_a_values(A), _A_ROWS, _A_INDPTR), shape=(8, 6)), lb, ub,
            verbose=False, warm_starting=True, eps_abs=s.eps_abs, eps_rel=s.eps_rel,
            max_iter=s.max_iter, rho=s.rho, sigma=s.sigma, alpha=s.alpha, adaptive_rho=True,
            adaptive_rho_interval=s.adaptive_rho_interval, polishing=s.polishing,
            polish_refine_iter=s.polish_refine_iter, scaling=s.scaling,
            check_termination=1)
        # The per-tick calls go to the extension object under the wrapper: the wrapper's
        # update/solve rebuild derivative caches and an info namespace (22 us against 8 us
        # direct, docs/allocator.md). osqp is pinned (requirements), so its layout is fixed.
        return solver._solver

    def bounds(self, fz: np.ndarray, fy: np.ndarray, omega: np.ndarray, mu: float,
               failed: np.ndarray) -> np.ndarray:
        """Bound of eq. 28 on |F_x| [N], shape (4,); zero where |F_y| >= mu F_z or failed."""
        v = self.vehicle
        friction = np.sqrt(np.maximum((mu * fz) ** 2 - fy * fy, 0.0))
        motor = motor_torque_limit(omega, v.T_max, v.omega_base) / v.r_w
        return np.where(failed, 0.0, np.minimum(friction, motor))

    def _solve(self, fx_demand: float, mz_demand: float, a_fx: np.ndarray, a_mz: np.ndarray,
               fz: np.ndarray, mu: float, fx_bound: np.ndarray, mode: int,
               si: float) -> tuple[np.ndarray | None, int, str, bool, int]:
        """The mode's QP: (normalized forces or None if unusable, form, status, solved, iter)."""
        P, q, A, lb, ub, form = build_qp(fx_demand, mz_demand, a_fx, a_mz, fz, mu, fx_bound,
                                         mode, si, self.params, self.vehicle)
        z = _interior_solution(P, A, lb, ub) if form == 3 else None
        if z is not None:
            return z, form, 'solved (interior)', True, 0
        if self.params.solver == 'daqp':
            H, _, A_dq, ub_dq, lb_dq = self._dq
            np.fill_diagonal(H, np.maximum(P.diagonal(), _H_FLOOR))
            A_dq[:], ub_dq[:], lb_dq[:] = A, ub, lb
            self._daqp.update(H=H, A=A_dq, bupper=ub_dq, blower=lb_dq)
            x, _, exitflag, info = self._daqp.solve()
            z = np.asarray(x[:4])
            solved = exitflag in _DAQP_SOLVED and bool(np.all(np.isfinite(z)))
            return (z if solved else None, form,
                    'solved' if solved else f'daqp exit flag {exitflag}', solved,
                    info['iterations'])
        qp = self._qp
        # Contiguous arrays only: the extension reads the raw buffer of a strided view.
        qp.update_data_vec(None, lb, ub)
        qp.update_data_mat(P.diagonal().copy(), None, _a_values(A), None)
        qp.solve()
        info = qp.info
        z = qp.solution.x[:4]
        usable = (info.status_val in (_STATUS_SOLVED, _STATUS_INACCURATE)
                  and bool(np.all(np.isfinite(z))))
        return (z if usable else None, form, info.status, info.status_val == _STATUS_SOLVED,
                info.iter)

    def step(self, mz_demand: float, fx_demand: float, state: AllocatorState,
             failed: np.ndarray | None = None) -> AllocationResult:
        """Allocate F_xd and Delta M_z to the four motors for one control period.

        Parameters
        ----------
        mz_demand : float
            Corrective yaw moment Delta M_z [N*m], CCW positive (0 without torque vectoring).
        fx_demand : float
            Longitudinal force demand along body x [N].
        state : AllocatorState
            Measured state.
        failed : ndarray of bool, shape (4,), optional
            Failed motors, bounded to zero torque.

        Returns
        -------
        AllocationResult
            Never contains NaN; see the class for the fields.
        """
        t0 = time.perf_counter()
        p = self.params
        failed = self._no_failure if failed is None else np.asarray(failed, dtype=bool)
        omega = np.asarray(state.omega, dtype=float)
        scalars = (mz_demand, fx_demand, state.vx, state.vy, state.r, state.ax, state.ay,
                   state.delta, state.mu, state.gamma_r)
        if not (all(map(math.isfinite, scalars)) and np.all(np.isfinite(omega))):
            zero = np.zeros(4)
            return AllocationResult(zero, zero, 3, 0.0, 0.0, 0.0, np.zeros(4, dtype=bool),
                                    False, 'invalid input', False, True, 0,
                                    time.perf_counter() - t0, zero, zero, zero)
        mu = max(state.mu, p.mu_min)
        fz = self.load_model.loads(state.ax, state.ay)
        alpha = self.tire.slip_angles(state.vx, state.vy, state.r, state.delta)
        fy = self.tire.lateral_forces(alpha, fz, mu, state.gamma_r)
        fx_bound = self.bounds(fz, fy, omega, mu, failed)
        saturated = (np.abs(fy) >= p.saturation_utilization * mu * fz) & ~failed
        si = stability_index(state.vx, state.vy, state.r, mu, p.beta_max_coeff, p.v_min)
        mode = select_mode(si, bool(saturated.any()), p.si_mode2, p.si_mode3)
        a_fx, a_mz = force_rows(state.delta, self.positions)

        if self.torque_vectoring:
            z, form, status, solved, iterations = self._solve(fx_demand, mz_demand, a_fx, a_mz,
                                                              fz, mu, fx_bound, mode, si)
        else:
            z, form, status, solved, iterations = (None, mode,
                                                   'equal split (no torque vectoring)', True, 0)
        usable = z is not None
        if usable:
            fx = np.clip(z * self._f_n, -fx_bound, fx_bound)
        else:
            share = a_fx * ~failed
            fx = np.clip(np.full(4, fx_demand / max(share.sum(), 1e-9)), -fx_bound, fx_bound)
        return AllocationResult(
            torque=fx * self.vehicle.r_w, fx=fx, mode=mode, si=si,
            mz_achieved=float(a_mz @ fx), fx_achieved=float(a_fx @ fx), saturated=saturated,
            equality_relaxed=form != mode, status=status, solved=solved,
            fallback=not usable and self.torque_vectoring, iterations=int(iterations),
            solve_time_s=time.perf_counter() - t0,
            fz=fz, fy=fy, fx_bound=fx_bound)


def _interior_solution(P: np.ndarray, A: np.ndarray, lb: np.ndarray,
                       ub: np.ndarray) -> np.ndarray | None:
    """Unconstrained minimizer z of a QP without equalities if it lies inside the bounds.

    With both residuals free it is the optimum (normal equations of the condensed 4x4 form).
    Solving it here also keeps OSQP's polish from printing 'Polishing not needed' on stdout
    for a QP with no active constraint.
    """
    p = np.diag(P)
    g = A[6:, :4]
    gw = g.T * p[4:]
    z = np.linalg.solve(np.diag(p[:4]) + gw @ g, gw @ lb[6:])
    return z if bool(np.all(np.abs(z) < ub[:4])) else None


def _a_values(A: np.ndarray) -> np.ndarray:
    """Values of A in the CSC order of its fixed pattern (_A_ROWS)."""
    return np.concatenate((np.column_stack((np.ones(4), A[6, :4], A[7, :4])).ravel(),
                           _A_RESIDUAL))
