"""Linear MPC of the upper level: front steer, rear camber and corrective yaw moment.

Condensed QP in ``v = [w, eps]``: the blocked moves ``z`` (Delta u normalized by the rate limit
per step) enter whitened, ``z = M w`` with ``2H = L L'`` and ``M = L^-T``, so that the solver
(DAQP or OSQP, core/qp.py) sees an identity Hessian; ``eps`` are the slacks of the soft envelope
(front slip, rear slip, yaw rate, sideslip: one each over the horizon, the sideslip slack last).
The QP is set up once per configuration; each tick updates only its vectors, and the values of A
when the speed has moved by more than ``relin_speed_tol`` from the model's: the model then
switches to the linearization at the nearest point of a speed grid of that spacing, precomputed
around the reference speeds (condensed from the structure of the augmented model,
model.state_prediction). See docs/mpc.md and docs/tuning.md.
"""

from __future__ import annotations

import math
import time
from collections import OrderedDict
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from arc_tvc_core.configs import CHANNELS, CONFIGS, DELTA_MZ, GAMMA_R, INPUTS
from arc_tvc_core.limits import beta_max, beta_max_eq26, yaw_rate_max
from arc_tvc_core.measurement import Measurement
from arc_tvc_core.path import ReferencePath
from arc_tvc_core.qp import DaqpQp, OsqpQp, QpSolution
from arc_tvc_core.vehicle import G, VehicleParams, motor_torque_limit
from arc_tvc_mpc.core.ltv import axle as ltv_axle
from arc_tvc_mpc.core.ltv import predict as ltv_predict
from arc_tvc_mpc.core.ltv import roll_drift, vehicle_vector, whiten
from arc_tvc_mpc.core.model import (
    NX,
    blocking_matrix,
    continuous_model,
    discretize,
    state_prediction,
)
from arc_tvc_mpc.core.params import MpcParams
from arc_tvc_mpc.core.speed import SpeedController

if TYPE_CHECKING:
    import scipy.sparse as sp

_INF = 1e30

SCHEDULE_MAX = 256
"""Most linearizations an MPC keeps (about 0.2 MB each at the default horizon)."""


@dataclass(frozen=True)
class _Whitened:
    """Condensed-QP data of one prediction model (LinearMpc._whiten)."""

    M: np.ndarray
    W: np.ndarray
    G_u: np.ndarray
    c_x: np.ndarray
    A_z: np.ndarray


@dataclass(frozen=True)
class _Linearization:
    """Model and condensed-QP data at one speed ``u`` [m/s] (LinearMpc._linearize)."""

    u: float
    A_d: np.ndarray
    B_d: np.ndarray
    E_d: np.ndarray
    S_x: np.ndarray
    S_u: np.ndarray
    h: np.ndarray
    M: np.ndarray
    W: np.ndarray
    G_u: np.ndarray
    c_x: np.ndarray
    A_z: np.ndarray


@dataclass(frozen=True)
class _LtvModel:
    """The model of one tick linearized along the predicted trajectory (LinearMpc._ltv).

    Phi (Np, 4, 4), Gam (Np, 4, 5) per step (columns delta_f, gamma_r, delta_mz, kappa,
    drift), S_u (4, Np, nz) and the free response free (4, Np) of the condensed prediction,
    and its QP data as in _Linearization.
    """

    u: float
    Phi: np.ndarray
    Gam: np.ndarray
    S_u: np.ndarray
    free: np.ndarray
    M: np.ndarray
    W: np.ndarray
    G_u: np.ndarray
    c_x: np.ndarray
    A_z: np.ndarray


@dataclass(frozen=True)
class PreparedPath:
    """A reference path with the speed models it needs (:meth:`LinearMpc.prepare_path`)."""

    path: ReferencePath
    v_ref: float | None
    models: dict


@dataclass(frozen=True)
class MpcResult:
    """One control step.

    delta_f [rad], gamma_r [rad], delta_mz [N*m] (zero in channels the configuration lacks);
    fx_demand [N]; status, solved, fallback, iterations; solve_time [s] of the whole step;
    slack [rad] of the sideslip bound; beta_bound [rad]; e_y [m], e_psi [rad] now;
    predicted (Np, 4) states [e_y, e_psi, beta, r] at k+1..k+Np; predicted_xy (Np, 2) [m].
    """

    delta_f: float
    gamma_r: float
    delta_mz: float
    fx_demand: float
    status: str
    solved: bool
    fallback: bool
    iterations: int
    solve_time: float
    slack: float
    beta_bound: float
    e_y: float
    e_psi: float
    predicted: np.ndarray
    predicted_xy: np.ndarray


def beta_bound(mode: str, mu: float, vx: float) -> float:
    """Sideslip bound [rad]: ``'eq27'`` atan(0.02 mu g) or ``'eq26'`` atan(0.025 mu g / vx^2)."""
    if mode == 'eq27':
        return beta_max(mu)
    if mode == 'eq26':
        return beta_max_eq26(mu, vx)
    raise ValueError(f'beta_bound: unknown mode {mode!r}')


def mz_bound(vehicle: VehicleParams, u: float, mu: float, a_y: float) -> float:
    """Largest corrective yaw moment [N*m] the four motors and the tires can deliver now.

    The smaller of the motor envelope at the wheel speed ``u / r_w`` (four motors at
    ``+-T_lim``: ``2 track T_lim / r_w``, constant power above base speed) and the friction
    the tires have left for longitudinal force at the measured lateral acceleration ``a_y``:
    the lateral tire forces sum to ``m a_y``; with every tire at the same lateral utilization
    ``a = |a_y| / (mu g)`` the longitudinal forces sum to at most ``mu m g sqrt(1 - a^2)`` and
    their moment is at most ``track / 2`` times that. The measured acceleration, not the
    steady-state ``r u``: in the transients of a lane change ``|r u|`` overstates the lateral
    force by up to a factor of two (the sideslip rate) and would close the bound while the
    tires still have grip to give (docs/mpc.md).

    Parameters
    ----------
    vehicle : VehicleParams
        Track, wheel radius, mass and the motor envelope (T_max, base speed).
    u : float
        Longitudinal speed [m/s].
    mu : float
        Road friction coefficient (> 0).
    a_y : float
        Measured lateral acceleration [m/s^2] (body frame, the inertial sensor's).
    """
    t_lim = motor_torque_limit(abs(u) / vehicle.r_w, vehicle.T_max, vehicle.omega_base)
    motor = 2.0 * vehicle.track * float(t_lim) / vehicle.r_w
    a = min(abs(a_y) / (mu * G), 1.0)
    return min(motor, 0.5 * vehicle.track * mu * vehicle.m * G * math.sqrt(1.0 - a * a))


class LinearMpc:
    """Condensed linear MPC on the path-frame single-track model (eqs. 14-27).

    Parameters
    ----------
    params : MpcParams
    vehicle : VehicleParams
        Model data and the amplitude/rate limits of delta_f and gamma_r; ``mz_max`` bounds
        delta_mz, ``params.mz_rate_max`` its rate.
    config : str
        One of :data:`CONFIGS`; missing actuators are not in the decision vector.
    path : ReferencePath
        Path to follow; its speed profile (if any) is the speed reference.
    v_ref : float, optional
        Constant speed reference [m/s], required when ``path`` has no speed profile.
    """

    def __init__(self, params: MpcParams, vehicle: VehicleParams, config: str,
                 path: ReferencePath, v_ref: float | None = None) -> None:
        if config not in CONFIGS:
            raise ValueError(f'config: expected one of {CONFIGS}, got {config!r}')
        if not path.has_speed and v_ref is None:
            raise ValueError('v_ref: required when the path carries no speed profile')
        self.params = params
        self.vehicle = vehicle
        self.config = config
        self.path = path
        self.channels = CHANNELS[config]
        self._v_ref = v_ref
        self._speed_ctrl = SpeedController(params.speed, vehicle.m, params.Ts)

        p = params
        nu = len(self.channels)
        self.nu = nu
        u_max_all = np.array([vehicle.delta_max, vehicle.gamma_max, vehicle.mz_max])
        rate_all = np.array([vehicle.delta_rate_max, vehicle.gamma_rate_max, p.mz_rate_max])
        ch = list(self.channels)
        self._u_max = u_max_all[ch]
        self._du_max = rate_all[ch] * p.Ts
        nb = len(p.blocks)
        # Index of delta_mz in the decision vector when its bound follows mz_bound(), else None.
        self._mz_k = (self.channels.index(DELTA_MZ)
                      if DELTA_MZ in self.channels and p.mz_limit == 'envelope' else None)
        # Largest normalized move from u_prev to the end of each block (the amplitude rows).
        self._reach = (np.repeat(np.cumsum(p.blocks), nu)
                       * np.tile(self._du_max / self._u_max, nb))
        self._nz = nz = nb * nu
        self._nv = nz + 1
        self._na = NX + nu
        self._T = blocking_matrix(p.blocks, p.Np, nu)

        # Cost (eq. 22 plus r_u) on xi(k+i) = [e_y, e_psi, beta, r, u(k+i-1)]: q_ey, q_epsi on
        # the states (the rows the speed changes) and r_u on the inputs. The inputs follow
        # u(k+i) = u_prev + U_in[i-1] z whatever the speed, so their part of the Hessian is
        # constant, as is the sum over the steps of a block of r_du (Delta u / du_max)^2 =
        # len * r_du * z^2.
        self._sqrt_q = np.sqrt(np.repeat([p.q_ey, p.q_epsi], p.Np))
        q_u = np.asarray(p.r_u)[ch] / self._u_max ** 2
        self._U_in = (np.cumsum(self._T.reshape(p.Np, nu, nz), axis=0)
                      * np.tile(self._du_max, nb))
        QU = self._U_in * q_u[:, None]
        self._H_in = (np.einsum('iuz,iuw->zw', self._U_in, QU)
                      + np.diag(np.concatenate([length * np.asarray(p.r_du)[ch]
                                                for length in p.blocks])))
        self._UQ_sum = QU.sum(axis=0).T                 # (nz, nu): sum_i U_in' Q_u

        # Amplitude rows: u at the end of each block, normalized by u_max (u ramps inside).
        G_amp = np.zeros((nz, nz))
        for j in range(nb):
            for jj in range(j + 1):
                L = p.blocks[jj]
                for c in range(nu):
                    G_amp[j * nu + c, jj * nu + c] = L * self._du_max[c] / self._u_max[c]
        self._G_amp = G_amp

        # Soft envelope rows, one slack each (the sideslip slack last): front and rear slip
        # angle and yaw rate from k+envelope_start on (a constraint window: the first steps are
        # fixed by the measured state and the model lacks the steer lag there, docs/tuning.md),
        # sideslip at k+stride, k+2 stride, ...
        self._env_steps = [np.arange(p.envelope_start - 1, p.Np, p.envelope_stride)] * 3 + [
            np.arange(p.beta_stride - 1, p.Np, p.beta_stride)]
        self._ns = ns = len(self._env_steps)
        self._c_u = np.zeros((ns, nu))          # envelope outputs on the inputs: -delta_f in
        self._c_u[0, 0] = -1.0                  # alpha_f (channel 0 is in every configuration)
        self._Se_in = [self._c_u[j] @ self._U_in[steps] for j, steps in enumerate(self._env_steps)]
        n_env = sum(steps.size for steps in self._env_steps)
        self._nv = nz + ns
        m = 2 * nz + 2 * n_env + ns
        self._m = m
        self._env_rows = []                 # (start of the upper rows, count) per envelope
        A_mask = np.zeros((m, self._nv), dtype=bool)
        A_mask[:2 * nz, :nz] = True
        self._A_dense = np.zeros((m, self._nv))
        row = 2 * nz
        for j, steps in enumerate(self._env_steps):
            n = steps.size
            A_mask[row:row + 2 * n, :nz] = True
            A_mask[row:row + 2 * n, nz + j] = True
            self._A_dense[row:row + n, nz + j] = -1.0
            self._A_dense[row + n:row + 2 * n, nz + j] = 1.0
            self._env_rows.append((row, n))
            row += 2 * n
        A_mask[row:, nz:] = np.eye(ns, dtype=bool)
        self._A_dense[row:, nz:] = np.eye(ns)
        self._A_idx = np.nonzero(A_mask.T)[::-1]   # (rows, cols) in CSC order
        self._P_idx = (np.arange(self._nv), np.arange(self._nv))
        # After whitening (see _linearize) P is constant: identity on w, 2 l2 on each eps.
        self._Px = np.ones(self._nv)
        self._Px[nz:] = 2.0 * p.slack_l2

        # Rows: rate (z), amplitude, per envelope y <= bound + eps and y >= -bound - eps,
        # eps >= 0.
        self._l = np.full(m, -_INF)
        self._u = np.full(m, _INF)
        self._l[:2 * nz] = -1.0
        self._u[:2 * nz] = 1.0
        self._l[m - ns:] = 0.0
        self._q = np.zeros(self._nv)
        self._q[nz:] = p.slack_l1
        # OSQP's cost scaling depends on q at setup: reset() restores these vectors.
        self._qp_vectors0 = (self._q.copy(), self._l.copy(), self._u.copy())

        self._step_s = np.arange(p.Np)
        # Toeplitz matrix of the previewed curvature as a gather: [m, n] -> kappa[n - m], or
        # the zero at index Np above the diagonal.
        m_idx, n_idx = np.indices((p.Np, p.Np))
        self._toeplitz = np.where(n_idx >= m_idx, n_idx - m_idx, p.Np)
        self._kappa_pad = np.zeros(p.Np + 1)
        self._per_block = np.tile(np.arange(nu), nb)     # channel of each entry of z
        # Every envelope row at once: its envelope, predicted step, and the rows of its upper
        # (y <= bound + eps) and lower (y >= -bound - eps) bounds.
        self._env_of = np.concatenate([np.full(st.size, j)
                                       for j, st in enumerate(self._env_steps)])
        self._env_step = np.concatenate(self._env_steps)
        self._env_up = np.concatenate([np.arange(row, row + n) for row, n in self._env_rows])
        self._env_lo = self._env_up + np.repeat([n for _, n in self._env_rows],
                                                [n for _, n in self._env_rows])
        self._Se_in_rows = np.ascontiguousarray(np.concatenate(self._Se_in))
        # Held (stuck) channels: index in the decision vector -> value (freeze_channel).
        self._frozen: dict[int, float] = {}
        self._frozen_z = np.zeros(nz, dtype=bool)
        self.schedule_misses = 0
        """Linearizations computed in :meth:`step` (speeds off the precomputed grid)."""
        self._ltv_mode = p.prediction == 'ltv'
        self._mz_i = self.channels.index(DELTA_MZ) if DELTA_MZ in self.channels else None
        if self._ltv_mode:
            self._veh = vehicle_vector(vehicle)
            self._ch_idx = np.array(self.channels, dtype=np.int64)
            tire = p.tire_slope
            self._tire = tuple(np.array(c, dtype=float) for c in (
                tire.front_num, tire.front_den, tire.rear_num, tire.rear_den))
            # Every tick builds its own model; this one (straight ahead at the start speed)
            # only gives the solver its structure.
            self._traj = None
            self._schedule: OrderedDict[int, _Linearization] = OrderedDict()
            self._use(self._ltv(max(p.u_min, self._start_speed()), np.zeros(NX + nu),
                                np.zeros(p.Np), 1.0))
        else:
            self._build_schedule()
        self.reset()

    # -- model and QP matrices -------------------------------------------------------------

    def _build_schedule(self) -> None:
        """Linearizations on the speed grid ``u0 + k relin_speed_tol`` around the reference.

        ``u0`` is the reference speed at the start of the first path (the grid keeps it for
        later paths, so a speed always maps to the same model). A speed off the precomputed
        grid is linearized when first met and kept (least recently used evicted beyond
        :data:`SCHEDULE_MAX`).
        """
        self._u0 = max(self.params.u_min, self._start_speed())
        self._schedule: OrderedDict[int, _Linearization] = OrderedDict()
        self._add_models(self._grid_models(self.path, self._v_ref))
        self._use(self._schedule[0])

    def _start_speed(self, path: ReferencePath | None = None,
                     v_ref: float | None = None) -> float:
        path = path or self.path
        v_ref = self._v_ref if v_ref is None else v_ref
        return path.preview(0.0).speed.item() if path.has_speed else float(v_ref)

    def _grid_models(self, path: ReferencePath, v_ref: float | None
                     ) -> dict[int, _Linearization]:
        """The grid models the path's reference speeds +- ``schedule_margin`` need and lack.

        At most :data:`SCHEDULE_MAX` points, those nearest the path's starting speed first.
        Reads the controller, changes nothing: safe beside its steps in another thread.
        """
        p = self.params
        ref = path.preview(path.s).speed if path.has_speed else np.array([float(v_ref)])
        h, u0 = p.relin_speed_tol, self._u0
        k_lo = math.floor((max(float(ref.min()) - p.schedule_margin, p.u_min) - u0) / h)
        k_hi = math.ceil((float(ref.max()) + p.schedule_margin - u0) / h)
        k_start = round((max(self._start_speed(path, v_ref), p.u_min) - u0) / h)
        ks = sorted(range(k_lo, k_hi + 1), key=lambda k: abs(k - k_start))[:SCHEDULE_MAX]
        return {k: self._linearize(self._grid_speed(k)) for k in sorted(ks)
                if k not in self._schedule}

    def _add_models(self, models: dict[int, _Linearization]) -> None:
        for k, lin in models.items():
            self._schedule.setdefault(k, lin)
        while len(self._schedule) > SCHEDULE_MAX:
            self._schedule.popitem(last=False)

    def _grid_speed(self, k: int) -> float:
        return max(self._u0 + k * self.params.relin_speed_tol, self.params.u_min)

    def _scheduled(self, u: float) -> _Linearization:
        """The linearization at the grid speed nearest ``u``."""
        k = round((u - self._u0) / self.params.relin_speed_tol)
        lin = self._schedule.get(k)
        if lin is None:
            lin = self._schedule[k] = self._linearize(self._grid_speed(k))
            self.schedule_misses += 1
            if len(self._schedule) > SCHEDULE_MAX:
                self._schedule.popitem(last=False)
        else:
            self._schedule.move_to_end(k)
        return lin

    def _use(self, lin: _Linearization) -> None:
        """Make ``lin`` the model of the prediction and its values the QP's A (not pushed)."""
        self._lin = lin
        self._A_dense[:, :self._nz] = lin.A_z
        self._ds = lin.u * self.params.Ts

    def _linearize(self, u: float) -> _Linearization:
        """Discretize, condense and whiten at speed ``u``."""
        p = self.params
        ch = list(self.channels)
        Np = p.Np
        A, B, E = continuous_model(self.vehicle, u)
        A_d, BE_d = discretize(A, np.column_stack([B[:, ch], E]), p.Ts)
        B_d, E_d = BE_d[:, :-1], BE_d[:, -1]
        S_x, S_u, h = state_prediction(A_d, B_d, E_d, Np, p.blocks)
        S_u *= np.tile(self._du_max, len(p.blocks))          # columns in normalized moves z
        w = self._whiten(u, S_u)
        return _Linearization(u=u, A_d=A_d, B_d=B_d, E_d=E_d,
                              S_x=S_x.reshape(NX * Np, self._na), S_u=S_u, h=h, M=w.M,
                              W=w.W, G_u=w.G_u, c_x=w.c_x, A_z=w.A_z)

    def _whiten(self, u: float, S_u: np.ndarray) -> _Whitened:
        """Cost, whitening and constraint columns of a condensed prediction S_u (4, Np, nz)."""
        # Envelope outputs y = c' xi (eqs. 7-8 for the slip angles, with the steer of the
        # step held in xi): c_x on the states, c_u (delta_f, channel 0) on the inputs.
        c_x = np.zeros((self._ns, NX))
        c_x[0, [2, 3]] = 1.0, self.vehicle.a / u              # alpha_f = beta + a r/u - delta
        c_x[1, [2, 3]] = 1.0, -self.vehicle.b / u             # alpha_r = beta - b r/u
        c_x[2, 3] = 1.0                                       # r
        c_x[3, 2] = 1.0                                       # beta
        M, W, G_u, A_z = whiten(S_u, self._sqrt_q, self._H_in, self._G_amp, self._UQ_sum,
                                c_x, self._env_of, self._env_step, self._env_up, self._env_lo,
                                self._Se_in_rows, self._m)
        return _Whitened(M=M, W=W, G_u=G_u, c_x=c_x, A_z=A_z)

    def _ltv(self, u: float, xi: np.ndarray, kappa: np.ndarray, mu: float) -> _LtvModel:
        """The model of this tick, linearized along the previous plan's prediction.

        The previous tick's predicted states and input plan, shifted by one step (the first
        state replaced by the measured one, the last input held), or the measured state and
        inputs held when there is no plan (after a reset).
        """
        p = self.params
        Np = p.Np
        x0, u_prev = xi[:NX], xi[NX:]
        ub = np.zeros((Np, 3))
        if self._traj is None:
            xb = np.tile(x0, (Np, 1))
            ub[:, self._ch_idx] = u_prev
        else:
            pred, plan = self._traj
            # C order, always: a new array layout would compile predict() again, mid-run.
            xb = np.empty((Np, NX))
            xb[0] = x0
            xb[1:] = pred[1:]
            ub[:-1, self._ch_idx] = plan[1:]
            ub[-1, self._ch_idx] = plan[-1]
        num_f, den_f, num_r, den_r = self._tire
        Phi, Gam, free, S_u = ltv_predict(
            xb, ub, x0, u_prev, kappa, u, self._veh, mu * p.front_capacity, mu,
            num_f, den_f, num_r, den_r, p.tire_slope.x_max, p.Ts, self._ch_idx, self._U_in,
            p.ltv_stride)
        w = self._whiten(u, S_u)
        return _LtvModel(u=u, Phi=Phi, Gam=Gam, S_u=S_u, free=free, M=w.M, W=w.W,
                         G_u=w.G_u, c_x=w.c_x, A_z=w.A_z)

    def _csc(self, data: np.ndarray, idx: tuple[np.ndarray, np.ndarray],
             shape: tuple[int, int]) -> sp.csc_matrix:
        # Imported here: scipy.sparse costs a node 0.3 s and 20 MB, and only the OSQP backend
        # and the analysis of a step's QP need it.
        import scipy.sparse as sp

        rows, cols = idx
        indptr = np.concatenate([[0], np.cumsum(np.bincount(cols, minlength=shape[1]))])
        return sp.csc_matrix((data, rows, indptr), shape=shape)

    def _new_solver(self) -> OsqpQp | DaqpQp:
        if self.params.solver == 'daqp':
            return DaqpQp(self._Px, self._q, self._A_dense, self._l, self._u, self.params.daqp)
        # With an envelope bound inactive the dual of its eps >= 0 is -slack_l1; starting ADMM
        # there saves it from growing a large dual from zero.
        y0 = np.zeros(self._m)
        y0[-self._ns:] = -self.params.slack_l1
        return OsqpQp(self._Px, self._q, self._A_dense, self._A_idx, self._l, self._u,
                      self.params.osqp, y0)

    def _relinearize_needed(self, u: float) -> bool:
        return abs(u - self._lin.u) > self.params.relin_speed_tol

    def _push_matrices(self) -> None:
        self._solver.update(A=self._A_dense)

    def qp_matrices(self) -> tuple[sp.csc_matrix, np.ndarray, sp.csc_matrix, np.ndarray,
                                   np.ndarray]:
        """The QP of the last step: ``min 1/2 v'Pv + q'v  s.t.  l <= A v <= u``.

        Returns P (upper triangle, (nv, nv)), q (nv,), A (m, nv), l (m,), u (m,) with
        ``v = [w, eps]``; the normalized blocked moves are ``z = M w`` (:attr:`whitening`).
        """
        return (self._csc(self._Px.copy(), self._P_idx, (self._nv, self._nv)), self._q.copy(),
                self._csc(self._A_dense[self._A_idx], self._A_idx, (self._m, self._nv)),
                self._l.copy(), self._u.copy())

    @property
    def whitening(self) -> np.ndarray:
        """M, shape (nz, nz): normalized blocked moves z = M w of the QP variables w."""
        return self._lin.M

    # -- run time --------------------------------------------------------------------------

    def set_path(self, path: ReferencePath, v_ref: float | None = None) -> None:
        """Follow a new reference path, keeping the controller's memory.

        The previous inputs and plan, the solver's warm start, the speed controller's integral
        and the held channels carry over: a planner that republishes its path every few hundred
        ms must not restart the steer from zero each time. The projection restarts (a search of
        the whole new path), and the speed models the new path's reference speeds need are
        built now, not in a step (none when its speeds are those of the last path).
        ``set_path(p)`` is ``use_path(prepare_path(p))``; a node that must not stall its steps
        prepares in another thread and swaps the result in between two steps.

        Parameters
        ----------
        path : ReferencePath
            The path to follow from the next step on.
        v_ref : float, optional
            New constant speed reference [m/s] for a path without a speed profile (default:
            the one given before).

        Raises
        ------
        ValueError
            If the path has no speed profile and no ``v_ref`` was ever given.
        """
        self.use_path(self.prepare_path(path, v_ref))

    def prepare_path(self, path: ReferencePath, v_ref: float | None = None) -> PreparedPath:
        """The work a new path needs (its speed models), without changing the controller.

        Safe to call in another thread while :meth:`step` runs; see :meth:`set_path` for the
        parameters and errors.
        """
        if not path.has_speed and v_ref is None and self._v_ref is None:
            raise ValueError('v_ref: required when the path carries no speed profile')
        v_ref = self._v_ref if v_ref is None else v_ref
        models = {} if self._ltv_mode else self._grid_models(path, v_ref)
        return PreparedPath(path, v_ref, models)

    def use_path(self, prepared: PreparedPath) -> None:
        """Follow a path made ready by :meth:`prepare_path` (a swap: no computation)."""
        self.path = prepared.path
        self._v_ref = prepared.v_ref
        self._hint = None
        self._add_models(prepared.models)

    def freeze_channel(self, channel: int, value: float | None) -> None:
        """Hold an input channel at a value (a stuck actuator), or release it.

        The moves of a held channel are bounded to zero and its previous input set to
        ``value``, by updates of the QP vectors only; the other channels keep acting. A hold
        survives :meth:`reset` (it describes the actuator, not the controller's memory).

        Parameters
        ----------
        channel : int
            0 delta_f, 1 gamma_r, 2 delta_mz (the paper's numbering).
        value : float or None
            Held value [rad] or [N*m]; None releases the channel.

        Raises
        ------
        ValueError
            If the configuration has no such channel, or ``value`` is not finite.
        """
        if channel not in self.channels:
            name = INPUTS[channel] if channel in range(len(INPUTS)) else str(channel)
            raise ValueError(f'freeze_channel: configuration {self.config!r} has no channel '
                             f'{channel} ({name})')
        k = self.channels.index(channel)
        if value is None:
            self._frozen.pop(k, None)
        else:
            if not math.isfinite(value):
                raise ValueError(f'freeze_channel: value of channel {channel} must be finite')
            self._frozen[k] = float(value)
            self._u_prev[k] = float(value)
        self._apply_frozen_rate_rows()

    def _apply_frozen_rate_rows(self) -> None:
        """Rate rows: z in [-1, 1], or z = 0 on the moves of the held channels."""
        nz = self._nz
        self._frozen_z[:] = False
        for k in self._frozen:
            self._frozen_z[k::self.nu] = True
        self._l[:nz] = np.where(self._frozen_z, 0.0, -1.0)
        self._u[:nz] = np.where(self._frozen_z, 0.0, 1.0)

    def _hold_frozen(self, plan: np.ndarray) -> None:
        """Write the held values into an input plan (Np, nu) in place."""
        for k, value in self._frozen.items():
            plan[:, k] = value

    def reset(self) -> None:
        """Forget the previous inputs, plan, path position and solver state (not the holds)."""
        self._u_prev = np.zeros(self.nu)
        for k, value in self._frozen.items():
            self._u_prev[k] = value
        self._plan: np.ndarray | None = None
        self._traj: tuple[np.ndarray, np.ndarray] | None = None
        self._hint: int | None = None
        self._d = np.zeros(2)
        self._r_last: tuple[float, float] | None = None   # (t [s], r [rad/s]) of the last step
        self._speed_ctrl.reset()
        for vec, vec0 in zip((self._q, self._l, self._u), self._qp_vectors0):
            vec[:] = vec0
        self._apply_frozen_rate_rows()
        self._solver = self._new_solver()
        self._cold_start()

    def _cold_start(self) -> None:
        """Make the next solve start cold (with the cold-start iteration budget)."""
        self._cold = True

    def step(self, state: Measurement) -> MpcResult:
        """One control period.

        Parameters
        ----------
        state : Measurement
            Measured pose, velocities and the friction estimate (the MPC reads x, y, psi, vx,
            vy, r and mu_estimate).

        Returns
        -------
        MpcResult
        """
        t0 = time.perf_counter()
        p = self.params
        mu = state.mu_estimate
        if not mu > 0.0:
            raise ValueError(f'mu_estimate: must be positive, got {mu!r}')
        u = max(state.vx, p.u_min)
        if self._ltv_mode:
            self._ds = u * p.Ts
        elif self._relinearize_needed(u):
            self._use(self._scheduled(u))
            self._push_matrices()

        proj = self.path.project(state.x, state.y, state.psi, self._hint, p.project_window)
        self._hint = proj.index
        s_mid = proj.s + self._ds * (self._step_s + 0.5)
        s_pred = s_mid + 0.5 * self._ds
        prev = self.path.preview(np.concatenate([[proj.s], s_mid, s_pred]))
        Np = p.Np
        kappa = prev.kappa[1:Np + 1]
        xi = np.concatenate([[proj.e_y, proj.e_psi, math.atan(state.vy / u), state.r],
                             self._u_prev])

        nz = self._nz
        if self._ltv_mode:
            lin = self._ltv(u, xi, kappa, mu)
            self._use(lin)              # its A goes to the solver with the vectors below
            free = lin.free
            if p.disturbance == 'measured':
                free = free + self._disturbance_response(lin, self.disturbance(state))
        else:
            lin = self._lin
            # Free response (no moves) of the states: initial state plus the previewed
            # curvature, sum_{m<=n} h[:, m] kappa[n-m] as one product with the Toeplitz
            # matrix of kappa.
            free = (lin.S_x @ xi).reshape(NX, Np)
            self._kappa_pad[:Np] = kappa
            free += lin.h @ self._kappa_pad[self._toeplitz]
        # q = 2 M' W' (sqrt_q free) + G_u u_prev: of the free e_y, e_psi and of u_prev (einsum:
        # W is above OpenBLAS's threading threshold at Np = 150, see below).
        wf = np.einsum('rz,r->z', lin.W, self._sqrt_q * free[:2].ravel())
        self._q[:nz] = 2.0 * lin.M.T @ wf + lin.G_u @ self._u_prev
        bmax = beta_bound(p.beta_bound, mu, u)
        alpha_max = p.slip_max_per_mu * mu
        bounds = (alpha_max, alpha_max, p.yaw_rate_margin * yaw_rate_max(mu, u, p.u_min), bmax)
        # Free envelope outputs c_x' x + c_u' u_prev at their steps.
        c0 = (np.einsum('ks,sk->k', lin.c_x[self._env_of], free[:, self._env_step])
              + (self._c_u @ self._u_prev)[self._env_of])
        bound = np.array(bounds)[self._env_of]
        self._u[self._env_up] = bound - c0
        self._l[self._env_lo] = -bound - c0
        amp = (self._u_prev / self._u_max)[self._per_block]
        lim = np.ones(self.nu)              # amplitude bounds now, normalized by u_max
        if self._mz_k is not None:
            lim[self._mz_k] = (mz_bound(self.vehicle, u, mu, state.ay)
                               / self._u_max[self._mz_k])
        # A bound that falls faster than the rate limit can follow is met as fast as the rate
        # allows (the hard rows stay feasible).
        lim_rows = np.maximum(lim[self._per_block], np.abs(amp) - self._reach)
        self._l[nz:2 * nz] = -lim_rows - amp
        self._u[nz:2 * nz] = lim_rows - amp
        # A held channel does not move, so its amplitude rows are void (it may sit anywhere).
        self._l[nz:2 * nz][self._frozen_z] = -_INF
        self._u[nz:2 * nz][self._frozen_z] = _INF
        self._solver.update(q=self._q, lb=self._l, ub=self._u,
                            A=self._A_dense if self._ltv_mode else None)
        # The first solve after reset has no plan to fall back on: the cold-start budget.
        res: QpSolution = self._solver.solve(cold=self._cold)
        self._cold = False
        ok = res.ok
        v = res.x
        if ok:
            status = res.status
        elif res.status in ('solved', 'solved_inaccurate'):
            status = 'nonfinite_fallback'
        else:
            status = res.status + '_fallback'

        if ok:
            z = lin.M @ v[:nz]
            z[self._frozen_z] = 0.0        # exactly: the solvers meet z = 0 to their tolerance
            slack = max(float(v[-1]), 0.0)
            du = np.einsum('kz,z->k', self._T, z).reshape(Np, self.nu) * self._du_max
            plan = self._u_prev + np.cumsum(du, axis=0)
            # einsum, not matmul: a (400, 27) BLAS gemv is above OpenBLAS's threading threshold,
            # and waking its threads costs milliseconds on a loaded machine (docs/mpc.md).
            predicted = (free + np.einsum('skz,z->sk', lin.S_u, z)).T
        else:
            plan = self._shifted_plan()
            self._hold_frozen(plan)
            predicted = self._roll(xi, plan, kappa)
            slack = max(float(np.max(np.abs(predicted[self._env_steps[-1], 2]))) - bmax, 0.0)
        # Clip the applied move onto the hard limits (the solvers meet them to a tolerance).
        u_lim = lim_rows[:self.nu] * self._u_max
        u_cmd = np.clip(np.clip(plan[0], self._u_prev - self._du_max,
                                self._u_prev + self._du_max), -u_lim, u_lim)
        for k, value in self._frozen.items():
            u_cmd[k] = value
        plan[0] = u_cmd
        self._plan = plan
        self._u_prev = u_cmd

        self._traj = (predicted, plan)
        psi_p = prev.psi[Np + 1:]
        e_y_p = predicted[:, 0]
        predicted_xy = np.column_stack([prev.x[Np + 1:] - e_y_p * np.sin(psi_p),
                                        prev.y[Np + 1:] + e_y_p * np.cos(psi_p)])
        v_ref = float(prev.speed[0]) if self.path.has_speed else float(self._v_ref)
        fx = self._speed_ctrl.step(v_ref, state.vx)
        out = np.zeros(3)
        out[list(self.channels)] = u_cmd
        return MpcResult(delta_f=float(out[0]), gamma_r=float(out[1]), delta_mz=float(out[2]),
                         fx_demand=fx, status=status, solved=ok, fallback=not ok,
                         iterations=res.iterations,
                         solve_time=time.perf_counter() - t0, slack=slack,
                         beta_bound=bmax, e_y=proj.e_y, e_psi=proj.e_psi,
                         predicted=predicted, predicted_xy=predicted_xy)

    def disturbance(self, state: Measurement) -> np.ndarray:
        """Lateral force [N] and yaw moment [N*m] at the CG that the model misses now.

        The measured lateral acceleration and yaw acceleration (the measured yaw rate
        differenced over the time since the last step) against the model's eq. 9 axle forces
        at the measured sideslip, yaw rate, road-wheel angle and camber, with the yaw moment
        commanded last: ``d_F = m a_y - (F_f + F_r + F_gamma)``, ``d_M = I_z r' - (a F_f - b
        F_r - b F_gamma + delta_mz)``. What neither the tire model nor the allocator's
        delivery accounts for (load transfer, combined slip, a friction other than the
        estimate, a moment the motors could not give) shows here. The yaw moment keeps its
        last value when there is no previous step, or when the step before is not one period
        back (a skipped or repeated measurement). Updates the state of the estimate: call it
        once per step (``step`` does, with ``disturbance: measured``).
        """
        p, veh = self.params, self.vehicle
        u = max(state.vx, p.u_min)
        beta, r = math.atan(state.vy / u), state.r
        num_f, den_f, num_r, den_r = self._tire
        F_f, _ = ltv_axle(beta + veh.a * r / u - state.delta_f, state.mu_estimate
                          * p.front_capacity, veh.C_f, num_f, den_f, p.tire_slope.x_max)
        F_r, _ = ltv_axle(beta - veh.b * r / u, state.mu_estimate, veh.C_r, num_r, den_r,
                          p.tire_slope.x_max)
        F_g = veh.camber_force_gain * state.gamma_r
        self._d[0] = veh.m * state.ay - (F_f + F_r + F_g)
        if self._r_last is not None and abs(state.t - self._r_last[0] - p.Ts) < 0.25 * p.Ts:
            mz = self._u_prev[self._mz_i] if self._mz_i is not None else 0.0
            r_dot = (r - self._r_last[1]) / (state.t - self._r_last[0])
            self._d[1] = veh.I_z * r_dot - (veh.a * F_f - veh.b * F_r - veh.b * F_g + mz)
        self._r_last = (state.t, r)
        return self._d.copy()

    def _disturbance_response(self, lin: _LtvModel, d: np.ndarray) -> np.ndarray:
        """States (4, Np) a constant lateral force and yaw moment d = (F_y, M_z) drive."""
        veh = self.vehicle
        # The force at the CG as the camber's (a rear lateral force) plus the moment it lacks,
        # b F_y, in the yaw-moment column: the columns of Gam the model already has.
        g = (lin.Gam[:, :, GAMMA_R] * (d[0] / veh.camber_force_gain)
             + lin.Gam[:, :, DELTA_MZ] * (d[1] + veh.b * d[0]))
        return roll_drift(lin.Phi, g)

    def _shifted_plan(self) -> np.ndarray:
        """Previous plan advanced one step (last input held); hold u_prev without a plan."""
        if self._plan is None:
            return np.tile(self._u_prev, (self.params.Np, 1))
        return np.vstack([self._plan[1:], self._plan[-1:]])

    def _roll(self, xi: np.ndarray, plan: np.ndarray, kappa: np.ndarray) -> np.ndarray:
        """Predicted states (Np, 4) of the model for an input plan (Np, nu)."""
        lin = self._lin
        x = xi[:NX].copy()
        out = np.empty((self.params.Np, NX))
        ch = list(self.channels)
        for i in range(self.params.Np):
            if self._ltv_mode:
                g = lin.Gam[i]
                x = lin.Phi[i] @ x + g[:, ch] @ plan[i] + g[:, 3] * kappa[i] + g[:, 4]
            else:
                x = lin.A_d @ x + lin.B_d @ plan[i] + lin.E_d * kappa[i]
            out[i] = x
        return out
