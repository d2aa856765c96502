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
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from arc_tvc_allocator.core.loads import WheelLoadModel
from arc_tvc_allocator.core.params import AllocatorParams
from arc_tvc_allocator.core.tire_estimate import TireEstimator
from arc_tvc_core.limits import stability_index
from arc_tvc_core.measurement import Measurement
from arc_tvc_core.qp import DaqpQp, OsqpQp
from arc_tvc_core.vehicle import G, VehicleParams, motor_torque_limit

INF = 1e30
"""OSQP's infinity: a row with these bounds is free (the soft form of an equality)."""

_FEASIBILITY_TOL = 1e-9   # normalized units of the equality rows
_DIAG6 = np.arange(6)
_A_PATTERN = np.zeros((8, 6))
_A_PATTERN[_DIAG6, _DIAG6] = 1.0
_A_PATTERN[6, 4] = _A_PATTERN[7, 5] = -1.0
# Fixed sparsity of A (8 x 6) in CSC order: column j < 4 (z_j) has rows j, 6, 7; column 4 (e_F)
# rows 4, 6; column 5 (e_M) rows 5, 7. Updates change values only, never the pattern.
_A_MASK = _A_PATTERN != 0.0
_A_MASK[6:, :4] = True
_A_IDX = np.nonzero(_A_MASK.T)[::-1]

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
    stability_index : float
        Stability index SI of eq. 27 [-].
    mz_achieved : float
        Yaw moment of the longitudinal forces [N*m] (with track and front steer angle).
    fx_achieved : float
        Body-x sum of the longitudinal forces [N].
    saturated : ndarray of bool
        Tire saturation flags: |F_y| >= saturation_utilization * mu F_z (failed wheels never).
    equality_relaxed : bool
        The mode's equalities could not be met inside the bounds; a softer form was solved.
    status : str
        Solver status ('solved', 'max_iter', ...: arc_tvc_core.qp), 'interior' (form III
        solved in closed form, no bound active), 'equal split (no torque vectoring)' or
        'invalid input'.
    solved : bool
        The solver reported an optimal solution.
    fallback : bool
        The QP result was not usable; equal split of F_xd clipped to the bounds was returned.
    iterations : int
        Solver iterations (ADMM or active-set).
    solve_time : float
        Wall time of the whole step [s].
    fz, fy : ndarray
        Vertical load (eq. 10) and lateral force (eq. 9) estimates [N].
    fx_bound : ndarray
        Bound of eq. 28 on |F_x| [N] (0 for a failed motor).
    """

    torque: np.ndarray
    fx: np.ndarray
    mode: int
    stability_index: float
    mz_achieved: float
    fx_achieved: float
    saturated: np.ndarray
    equality_relaxed: bool
    status: str
    solved: bool
    fallback: bool
    iterations: int
    solve_time: float
    fz: np.ndarray = field(repr=False)
    fy: np.ndarray = field(repr=False)
    fx_bound: np.ndarray = field(repr=False)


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
    a_fx, a_mz = _force_rows(delta, positions[:, 0].tolist(), positions[:, 1].tolist())
    return np.array(a_fx), np.array(a_mz)


def _force_rows(delta: float, x: list[float], y: list[float]) -> tuple[list[float], list[float]]:
    """:func:`force_rows` on plain floats (x, y: contact point coordinates per wheel [m])."""
    c, s = math.cos(delta), math.sin(delta)
    c4 = (c, c, 1.0, 1.0)
    s4 = (s, s, 0.0, 0.0)
    return list(c4), [xi * si - yi * ci for xi, yi, si, ci in zip(x, y, s4, c4)]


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
    G_eq : array_like, shape (k, 4), k in (1, 2)
        Equality rows.
    b : array_like, shape (k,)
        Right-hand sides.
    lb, ub : array_like, shape (4,)
        Box bounds, lb <= ub.
    tol : float
        Slack allowed on each support inequality, per unit length of the normal.
    """
    # Plain floats (the allocator passes lists): for a 2 x 4 problem numpy's per-call overhead
    # dominates.
    half = [0.5 * (u - lo) for lo, u in zip(lb, ub)]
    mid = [0.5 * (u + lo) for lo, u in zip(lb, ub)]
    H = [[g * w for g, w in zip(row, half)] for row in G_eq]
    d = [bi - sum(g * c for g, c in zip(row, mid)) for bi, row in zip(b, G_eq)]
    if len(H) == 1:
        return abs(d[0]) <= sum(map(abs, H[0])) + tol
    (x0, x1, x2, x3), (y0, y1, y2, y3) = H
    d0, d1 = d
    for n0, n1 in ((-y0, x0), (-y1, x1), (-y2, x2), (-y3, x3), (1.0, 0.0), (0.0, 1.0)):
        support = (abs(n0 * x0 + n1 * y0) + abs(n0 * x1 + n1 * y1) + abs(n0 * x2 + n1 * y2)
                   + abs(n0 * x3 + n1 * y3))
        if abs(n0 * d0 + n1 * d1) > support + tol * math.hypot(n0, n1):
            return False
    return True


def build_qp(fx_demand: float, delta_mz: float, a_fx: np.ndarray, a_mz: np.ndarray,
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
    fx_demand, delta_mz : float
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
    p_diag, g_f, g_m, lb, ub, form = _qp_terms(fx_demand, delta_mz, a_fx, a_mz, fz, mu,
                                               fx_bound, mode, si, params, vehicle.m,
                                               vehicle.track)
    A = _A_PATTERN.copy()
    A[6, :4] = g_f
    A[7, :4] = g_m
    return np.diag(p_diag), np.zeros(6), A, np.array(lb), np.array(ub), form


def _qp_terms(fx_demand: float, delta_mz: float, a_fx: Sequence[float],
              a_mz: Sequence[float], fz: Sequence[float], mu: float, fx_bound: Sequence[float],
              mode: int, si: float, params: AllocatorParams, m: float, track: float,
              ) -> tuple[list[float], list[float], list[float], list[float], list[float], int]:
    """The numbers of :func:`build_qp` as plain floats (sequences of 4 in, lists out).

    Returns the diagonal of P (6), the rows g_F and g_M (4 each), lb and ub (8) and the form.
    """
    f_n = m * G / 4.0
    f_ref = mu * m * G
    m_ref = 0.5 * f_ref * track
    s_f = f_n / f_ref
    s_m = f_n / m_ref
    g_f = [a * s_f for a in a_fx]
    g_m = [a * s_m for a in a_mz]
    b_f = fx_demand / f_ref
    b_m = delta_mz / m_ref
    z_bound = [f / f_n for f in fx_bound]
    z_low = [-z for z in z_bound]
    form = mode
    if form == 1 and not equalities_feasible((g_f, g_m), (b_f, b_m), z_low, z_bound):
        form = 2
    if form == 2 and not equalities_feasible((g_m,), (b_m,), z_low, z_bound):
        form = 3
    w_w, fz_min = params.w_workload, params.fz_min
    d = [f_n / (mu * max(f, fz_min)) for f in fz]
    p_diag = [w_w * di * di for di in d]
    p_diag.extend(mode_weights(form, si, params))
    # Residual rows free for a soft target; form I fixes both, form II only e_M.
    e_f = INF if form >= 2 else 0.0
    e_m = INF if form >= 3 else 0.0
    return (p_diag, g_f, g_m, z_low + [-e_f, -e_m, b_f, b_m], z_bound + [e_f, e_m, b_f, b_m],
            form)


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
        # Plain-float copies for the per-tick arithmetic (VehicleParams.m is a property).
        self._m, self._track, self._r_w = vehicle.m, vehicle.track, vehicle.r_w
        self._x, self._y = self.positions[:, 0].tolist(), self.positions[:, 1].tolist()
        self._f_n = self._m * G / 4.0
        self._no_failure = np.zeros(4, dtype=bool)
        # QP data of every tick, written in place (the solvers' setup arrays).
        self._A = _A_PATTERN.copy()
        self._lb = np.zeros(8)
        self._ub = np.zeros(8)
        p_diag, _ = self._fill_qp(0.0, 0.0, *_force_rows(0.0, self._x, self._y),
                                  self.load_model.fz_static.tolist(), 1.0,
                                  [vehicle.T_max / vehicle.r_w] * 4, 1, 0.0)
        if params.solver == 'daqp':
            self._qp = DaqpQp(np.array(p_diag), np.zeros(6), self._A, self._lb, self._ub,
                              params.daqp)
        else:
            self._qp = OsqpQp(np.array(p_diag), np.zeros(6), self._A, _A_IDX, self._lb,
                              self._ub, params.osqp)

    def _fill_qp(self, fx_demand: float, delta_mz: float, a_fx: list[float],
                 a_mz: list[float], fz: list[float], mu: float, fx_bound: list[float],
                 mode: int, si: float) -> tuple[list[float], int]:
        """The QP of :func:`build_qp` written into A, lb, ub; returns (diagonal of P, form)."""
        p_diag, g_f, g_m, lb, ub, form = _qp_terms(fx_demand, delta_mz, a_fx, a_mz, fz, mu,
                                                   fx_bound, mode, si, self.params, self._m,
                                                   self._track)
        self._A[6, :4] = g_f
        self._A[7, :4] = g_m
        self._lb[:] = lb
        self._ub[:] = ub
        return p_diag, form

    def bounds(self, fz: Sequence[float], fy: Sequence[float], omega: np.ndarray, mu: float,
               failed: Sequence[bool]) -> np.ndarray:
        """Bound of eq. 28 on |F_x| [N], shape (4,); zero where |F_y| >= mu F_z or failed.

        fz, fy [N] and failed are sequences of 4 (lists or arrays), omega [rad/s] an array.
        """
        v = self.vehicle
        motor = (motor_torque_limit(omega, v.T_max, v.omega_base) / self._r_w).tolist()
        # Plain floats: four elements, where numpy's per-call overhead dominates.
        return np.array([0.0 if out else min(math.sqrt(max((mu * f) * (mu * f) - y * y, 0.0)),
                                              t)
                         for f, y, t, out in zip(fz, fy, motor, failed)])

    def _solve(self, fx_demand: float, delta_mz: float, a_fx: list[float],
               a_mz: list[float], fz: list[float], mu: float, fx_bound: list[float], mode: int,
               si: float) -> tuple[np.ndarray | None, int, str, bool, int]:
        """The mode's QP: (normalized forces or None if unusable, form, status, solved, iter)."""
        p_diag, form = self._fill_qp(fx_demand, delta_mz, a_fx, a_mz, fz, mu, fx_bound, mode,
                                     si)
        lb, ub = self._lb, self._ub
        z = _interior_solution(p_diag, self._A, lb, ub) if form == 3 else None
        if z is not None:
            return z, form, 'interior', True, 0
        self._qp.update(P_diag=np.array(p_diag), A=self._A, lb=lb, ub=ub)
        sol = self._qp.solve()
        z = sol.x[:4]
        return z if sol.ok else None, form, sol.status, sol.status == 'solved', sol.iterations

    def step(self, delta_mz: float, fx_demand: float, state: Measurement,
             failed: np.ndarray | None = None) -> AllocationResult:
        """Allocate F_xd and Delta M_z to the four motors for one control period.

        Parameters
        ----------
        delta_mz : float
            Corrective yaw moment Delta M_z [N*m], CCW positive (0 without torque vectoring).
        fx_demand : float
            Longitudinal force demand along body x [N].
        state : Measurement
            Measured state (the allocator reads vx, vy, r, ax, ay, omega, delta_f, gamma_r and
            mu_estimate).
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
        scalars = (delta_mz, fx_demand, state.vx, state.vy, state.r, state.ax, state.ay,
                   state.delta_f, state.mu_estimate, state.gamma_r)
        if not (all(map(math.isfinite, scalars)) and all(map(math.isfinite, omega.tolist()))):
            zero = np.zeros(4)
            return AllocationResult(zero, zero, 3, 0.0, 0.0, 0.0, np.zeros(4, dtype=bool),
                                    False, 'invalid input', False, True, 0,
                                    time.perf_counter() - t0, zero, zero, zero)
        mu = max(state.mu_estimate, p.mu_min)
        fz = self.load_model.loads(state.ax, state.ay)
        alpha = self.tire.slip_angles(state.vx, state.vy, state.r, state.delta_f)
        fy = self.tire.lateral_forces(alpha, fz, mu, state.gamma_r)
        # Per-wheel arithmetic on plain floats, arrays only where numpy does the work.
        fz_l, fy_l, failed_l = fz.tolist(), fy.tolist(), failed.tolist()
        fx_bound = self.bounds(fz_l, fy_l, omega, mu, failed_l)
        level = p.saturation_utilization * mu
        saturated = [abs(y) >= level * f and not out for f, y, out in zip(fz_l, fy_l, failed_l)]
        si = stability_index(state.vx, state.vy, state.r, mu, p.v_min)
        mode = select_mode(si, any(saturated), p.si_mode2, p.si_mode3)
        a_fx_l, a_mz_l = _force_rows(state.delta_f, self._x, self._y)

        if self.torque_vectoring:
            z, form, status, solved, iterations = self._solve(
                fx_demand, delta_mz, a_fx_l, a_mz_l, fz_l, mu, fx_bound.tolist(), mode, si)
        else:
            z, form, status, solved, iterations = (None, mode,
                                                   'equal split (no torque vectoring)', True, 0)
        a_fx, a_mz = np.array(a_fx_l), np.array(a_mz_l)
        usable = z is not None
        if usable:
            # minimum(maximum()) is np.clip without its Python wrapper (2 us of a 4-vector).
            fx = np.minimum(np.maximum(z * self._f_n, -fx_bound), fx_bound)
        else:
            share = a_fx * ~failed
            fx = np.minimum(np.maximum(np.full(4, fx_demand / max(share.sum(), 1e-9)),
                                       -fx_bound), fx_bound)
        return AllocationResult(
            torque=fx * self._r_w, fx=fx, mode=mode, stability_index=si,
            mz_achieved=float(a_mz @ fx), fx_achieved=float(a_fx @ fx),
            saturated=np.array(saturated, dtype=bool),
            equality_relaxed=form != mode, status=status, solved=solved,
            fallback=not usable and self.torque_vectoring, iterations=int(iterations),
            solve_time=time.perf_counter() - t0,
            fz=fz, fy=fy, fx_bound=fx_bound)


def _interior_solution(p_diag: list[float], A: np.ndarray, lb: np.ndarray,
                       ub: np.ndarray) -> np.ndarray | None:
    """Unconstrained minimizer z of a QP without equalities if it lies inside the bounds.

    With both residuals free it is the optimum: ``(D + G' W G) z = G' W b`` with D the
    diagonal workload weights, G the two rows of g_f, g_m, W their weights and b the demands.
    By the push-through identity ``z = D^-1 G' (I + W G D^-1 G')^-1 W b``: a 2 x 2 solve in
    plain floats (np.linalg.solve of the 4 x 4 form cost a fifth of a mode III step). Solving
    it here also keeps OSQP's polish from printing 'Polishing not needed' on stdout for a QP
    with no active constraint.
    """
    inv_d = [1.0 / p for p in p_diag[:4]]
    w_f, w_m = p_diag[4], p_diag[5]
    g_f, g_m = A[6, :4].tolist(), A[7, :4].tolist()
    b_f, b_m = lb[6], lb[7]
    k_ff = sum(a * a * d for a, d in zip(g_f, inv_d))
    k_fm = sum(a * c * d for a, c, d in zip(g_f, g_m, inv_d))
    k_mm = sum(c * c * d for c, d in zip(g_m, inv_d))
    s_ff, s_fm, s_mf, s_mm = 1.0 + w_f * k_ff, w_f * k_fm, w_m * k_fm, 1.0 + w_m * k_mm
    det = s_ff * s_mm - s_fm * s_mf          # > 0: I + W K with W, K positive semidefinite
    r_f, r_m = w_f * b_f, w_m * b_m
    y_f = (s_mm * r_f - s_fm * r_m) / det
    y_m = (s_ff * r_m - s_mf * r_f) / det
    z = [(a * y_f + c * y_m) * d for a, c, d in zip(g_f, g_m, inv_d)]
    return (np.array(z) if all(abs(zi) < u for zi, u in zip(z, ub[:4].tolist())) else None)
