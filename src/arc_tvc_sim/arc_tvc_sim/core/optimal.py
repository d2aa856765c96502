"""Optimal open-loop tracking: the smallest e_Y RMS the plant allows for a scenario and config.

The yardstick of every tracking figure (``scripts/optimal_tracking``, docs/reproduction.md):
command profiles optimized on the nonlinear plant itself with full knowledge of the path,

    minimize   mean of e_y^2 over the 100 Hz samples from the KPI window's start to the run's
               end (kpis.py's e_y; the window and the tail after it, so that nothing after
               the window's end can be traded for the window)
    subject to the actuators' amplitude and rate limits (those the MPC obeys), the motor
               envelope, and |beta| <= the MPC's sideslip bound atan(0.02 mu g) all run long,

started from the closed loop's own commands and replayed through the plant (the Plant object,
bit for bit the optimizer's rollouts) to be scored by :func:`~arc_tvc_sim.core.kpis.
compute_kpis` over the KPI window. What is optimized, per tick of the lockstep schedule
(docs/sil.md):

* ``delta_f`` and (AC) ``gamma_r`` commands, one value per MPC period as the MPC sends them;
* with TVC, three torque patterns of zero net drive: the front and the rear left/right
  differentials and a front/rear shift, i.e. every distribution of the four wheel torques the
  allocator may choose, within the motor envelope at each wheel's speed. The optimum is thereby
  what any yaw-moment demand through any allocator could reach at best.

The net drive is not a tracking actuator in any configuration: every rollout runs the MPC's
own speed controller (its PI on the measured speed, every MPC period) and the allocator's equal
split of F_xd onto the four wheels (:mod:`arc_tvc_sim.core.rollout`), so the speed is held as
in the closed loop, the same law on the same reference, whatever the MPC's tuning: neither side
gains by running slower or by modulating the drive (pitch load transfer), and the optimum
depends on the plant, the scenario and the speed controller only.

Parametrization: the start's commands plus piecewise-linear corrections with knots every
``knot_spacing_m`` of travel, refined in levels (continuation, coarse to fine); each level
folds its result into the base. The start (the MPC's commands) is thus reproduced exactly at
zero correction, and the optimizer never returns anything worse than it (monotone steps).

Solver: Levenberg-Marquardt on the Gauss-Newton model of the residuals ``e_y / sqrt(n)``, each
step a convex QP (Clarabel) with the linear input limits as hard rows and the sideslip bound
linearized with L1-penalized slacks (an exact penalty: the merit function is
``f + rho sum max(0, |beta| - beta_max)``). The Jacobian is by forward differences, one plant
run per knot, each started from the stored state where its knot's support begins
(:func:`~arc_tvc_plant.core.kernels.simulate_perturbed`).
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import time
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

import clarabel
import numpy as np
import scipy.sparse as sp

from arc_tvc_core.limits import beta_max
from arc_tvc_core.vehicle import motor_torque_limit
from arc_tvc_plant.core.dynamics import IX_OMEGA, IX_PSI, IX_VX, IX_VY, IX_X, IX_Y
from arc_tvc_plant.core.kernels import N_ENV
from arc_tvc_plant.core.params import pack_plant
from arc_tvc_sim.core.harness import Stack, build_stack, run_closed_loop
from arc_tvc_sim.core.kpis import compute_kpis, path_errors, rms
from arc_tvc_sim.core.log import empty_log, record_plant
from arc_tvc_sim.core.rollout import N_DRIVE, simulate, simulate_perturbed
from arc_tvc_sim.core.scenario import Scenario

_OUT_IX = np.array([IX_X, IX_Y, IX_PSI, IX_VX, IX_VY], dtype=np.int64)
_O_X, _O_Y, _O_PSI, _O_VX, _O_VY = range(5)


@dataclass(frozen=True)
class OptimalSettings:
    """Settings of :func:`optimize` (docs/reproduction.md, "Optimal tracking").

    Attributes
    ----------
    knot_spacing_m : tuple of float
        Knot spacing [m of travel at the scenario speed] of each level, coarse to fine.
    max_iter : int
        Gauss-Newton iterations per level.
    rtol : float
        A level ends after ``patience`` accepted steps in a row that each lower the merit by
        less than this fraction (or a step that cannot be accepted).
    patience : int
        See ``rtol``.
    rho : float
        Penalty per tick and rad of a sideslip-bound violation, in the objective's units (m^2).
    """

    knot_spacing_m: tuple[float, ...] = (8.0, 4.0, 2.0)
    max_iter: int = 40
    rtol: float = 1e-3
    patience: int = 3
    rho: float = 1.0

    def validate(self) -> None:
        if not self.knot_spacing_m or any(not (h > 0.0) for h in self.knot_spacing_m):
            raise ValueError('knot_spacing_m: need positive spacings')
        if self.max_iter < 1:
            raise ValueError('max_iter: must be >= 1')
        if self.patience < 1:
            raise ValueError('patience: must be >= 1')


@dataclass(frozen=True)
class Channel:
    """One optimized command pattern: its direction in the plant input, hold and limits.

    ``weights`` (6,) maps the channel's value onto ``[delta_cmd, gamma_cmd, T_fl..T_rr]``;
    ``hold`` is the number of ticks one value is held; ``amplitude``/``rate`` the limits
    [unit, unit/s] (None for the torque patterns, bounded by the motor envelope of each wheel);
    ``scale`` the unit of the normalized variable (and 1e4 times its finite-difference step).
    """

    name: str
    weights: np.ndarray
    hold: int
    amplitude: float | None
    rate: float | None
    scale: float


def channels(config: str, vehicle, ticks_per_mpc: int) -> list[Channel]:
    """The optimized channels of ``config`` (module docstring)."""
    def w(*values: float) -> np.ndarray:
        return np.array(values, dtype=float)
    out = [Channel('delta_f', w(1, 0, 0, 0, 0, 0), ticks_per_mpc, vehicle.delta_max,
                   vehicle.delta_rate_max, 0.05)]
    if config in ('afs_ac', 'afs_tvc_ac'):
        out.append(Channel('gamma_r', w(0, 1, 0, 0, 0, 0), ticks_per_mpc, vehicle.gamma_max,
                           vehicle.gamma_rate_max, 0.05))
    if config in ('afs_tvc', 'afs_tvc_ac'):
        # Right wheel forward, left back: a CCW (positive) yaw moment; front/rear shift.
        out += [Channel('torque_front_diff', w(0, 0, -1, 1, 0, 0), 1, None, None, 100.0),
                Channel('torque_rear_diff', w(0, 0, 0, 0, -1, 1), 1, None, None, 100.0),
                Channel('torque_front_rear_shift', w(0, 0, 1, 1, -1, -1), 1, None, None,
                        100.0)]
    return out


@dataclass
class _Problem:
    """Everything a rollout needs, built once per scenario and configuration."""

    stack: Stack
    x0: np.ndarray
    P: np.ndarray
    TP: np.ndarray
    mu: np.ndarray
    env: np.ndarray              # flat, windless road (the kernels' environment vector)
    dt: float
    steps: int
    n: int
    x_start: float               # objective from here (the KPI window's start) to the end
    drive: np.ndarray            # speed controller and equal split (rollout.D_*)
    v_ref_x: np.ndarray          # reference speed against x
    v_ref_v: np.ndarray
    beta_max: float
    t_lim: Callable[[np.ndarray], np.ndarray]
    tick: float


@dataclass
class _Eval:
    """A rollout: base inputs, applied inputs, states, errors, objective and merit."""

    U: np.ndarray                # commands without the drive (what the corrections act on)
    U_applied: np.ndarray        # what the plant received
    X: np.ndarray
    D: np.ndarray                # speed controller state per tick
    e_y: np.ndarray
    index: np.ndarray
    span: np.ndarray             # ticks of the objective
    f: float
    g_b: np.ndarray              # |beta| - beta_max at ticks 1..n-1 (<= 0 required)
    merit: float

    @property
    def rms(self) -> float:
        return math.sqrt(self.f)


@dataclass
class OptimalResult:
    """Result of :func:`optimize`.

    ``commands`` (n, 6) are the optimized commands per tick without the speed controller's
    drive (what the optimizer varies; a start for another run), ``U`` the plant inputs per
    tick with it (what the plant received); ``log`` their replay through the plant (log format,
    controller columns NaN) and ``kpis`` its KPIs; ``start_kpis``/``start_log`` the same for the
    start (the closed loop when started from the MPC); ``history`` one dict per iteration
    (level, knot spacing, iteration, objective RMS, merit, sideslip violation, lambda,
    parameters, time); ``tail_rms`` the e_y RMS from the window's end to the run's end [m].
    """

    scenario: Scenario
    config: str
    commands: np.ndarray
    U: np.ndarray
    log: dict[str, np.ndarray]
    kpis: dict
    start_kpis: dict
    start_log: dict[str, np.ndarray]
    history: list[dict] = field(default_factory=list)
    tail_rms: float = float('nan')
    wall_time_s: float = float('nan')


def plant_inputs(log: dict[str, np.ndarray]) -> np.ndarray:
    """Plant inputs per tick (n, 6) of a logged run: the commands the plant received."""
    return np.column_stack([log['delta_f_cmd'], log['gamma_r_cmd'], log['torque_cmd']])


def _problem(scenario: Scenario, config: str) -> _Problem:
    if scenario.faults.any:
        raise ValueError(f'{scenario.name}: optimal tracking needs a scenario without faults '
                         '(the optimized commands replace the controllers that react to them)')
    if scenario.environment.any:
        raise ValueError(f'{scenario.name}: optimal tracking needs a flat road without wind '
                         '(environment)')
    stack = build_stack(scenario, config)
    plant = stack.plant
    P, TP = pack_plant(plant.params)
    rates = scenario.rates
    ref = stack.path.preview(stack.path.s)
    if np.any(np.diff(ref.x) <= 0.0):
        raise ValueError(f'{scenario.name}: optimal tracking needs a path that runs forward in '
                         'x (the reference speed is looked up by x)')
    vehicle = plant.params.vehicle
    speed = stack.mpc.params.speed
    drive = np.zeros(N_DRIVE)
    drive[:] = (speed.kp, speed.ki, speed.ax_max, speed.integral_max, vehicle.m,
                stack.mpc.params.Ts, rates.ticks_per_mpc, vehicle.r_w)
    return _Problem(
        stack=stack, x0=plant.state, P=P, TP=TP, mu=plant.mu, env=np.zeros(N_ENV),
        dt=plant.dt,
        steps=rates.steps_per_tick, n=round(scenario.duration * rates.allocator_hz),
        x_start=scenario.kpi_window_x[0], drive=drive, v_ref_x=ref.x, v_ref_v=ref.speed,
        beta_max=beta_max(scenario.controller_mu),
        t_lim=lambda omega: motor_torque_limit(omega, vehicle.T_max, vehicle.omega_base),
        tick=1.0 / rates.allocator_hz)


def drive_torque(stack: Stack, log: dict[str, np.ndarray]) -> np.ndarray:
    """Per-wheel torque [N*m] (n,) of the equal split of a closed loop's logged F_xd."""
    r_w = stack.plant.params.vehicle.r_w
    return log['fx_demand'] / (2.0 * np.cos(log['delta_f']) + 2.0) * r_w


def _evaluate(pb: _Problem, U: np.ndarray, settings: OptimalSettings,
              hint: np.ndarray | None = None) -> _Eval:
    X, Ua, D = simulate(pb.x0, U, pb.steps, pb.P, pb.TP, pb.mu, pb.env, pb.dt, pb.drive,
                        pb.v_ref_x, pb.v_ref_v)
    Xl = X[:pb.n]                       # the log's rows: the state measured at each tick
    path = pb.stack.path
    if hint is None:
        hint = _hints(path, Xl[:, IX_X], Xl[:, IX_Y])
    e_y, index = path.lateral_errors(Xl[:, IX_X], Xl[:, IX_Y], hint)
    span = np.flatnonzero(Xl[:, IX_X] >= pb.x_start)
    if span.size == 0:
        raise ValueError('the run never reaches the KPI window')
    f = float(np.mean(e_y[span] ** 2))
    g_b = np.abs(np.arctan2(Xl[1:, IX_VY], Xl[1:, IX_VX])) - pb.beta_max
    merit = f + settings.rho * np.maximum(g_b, 0.0).sum()
    return _Eval(U=U, U_applied=Ua, X=X, D=D, e_y=e_y, index=index, span=span, f=f, g_b=g_b,
                 merit=float(merit))


def _hints(path, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Segment indices of a run's positions by the sequential projection (kpis.path_errors)."""
    out = np.empty(x.size, dtype=np.int64)
    hint = None
    for i in range(x.size):
        hint = path.project(float(x[i]), float(y[i]), 0.0, hint=hint).index
        out[i] = hint
    return out


@dataclass
class _Basis:
    """Piecewise-linear corrections of every channel on one knot grid."""

    chans: list[Channel]
    knots: np.ndarray            # knot times [s]
    B: list[sp.csr_matrix]       # per channel: (n_samples, n_knots) hat values at the samples
    n_k: int

    @property
    def n_p(self) -> int:
        return self.n_k * len(self.chans)

    def tick_matrix(self, c: int, n: int) -> sp.csr_matrix:
        """Channel c's correction per tick (n, n_k): each sample held over its ticks."""
        return self.B[c][np.arange(n) // self.chans[c].hold]

    def inputs(self, U: np.ndarray, p: np.ndarray) -> np.ndarray:
        """U plus the corrections of the normalized parameters p (n_p,)."""
        out = U.copy()
        n = U.shape[0]
        for c, ch in enumerate(self.chans):
            corr = self.tick_matrix(c, n) @ (p[c * self.n_k:(c + 1) * self.n_k] * ch.scale)
            out += corr[:, None] * ch.weights[None, :]
        return out


def _basis(chans: list[Channel], n: int, tick: float, h: float) -> _Basis:
    knots = np.arange(0.0, n * tick + h, h)
    B = []
    for ch in chans:
        t_s = np.arange(-(-n // ch.hold)) * ch.hold * tick
        B.append(sp.csr_matrix(np.maximum(1.0 - np.abs(t_s[:, None] - knots[None, :]) / h,
                                          0.0)))
    return _Basis(chans, knots, B, knots.size)


def _jacobian(pb: _Problem, ev: _Eval, basis: _Basis) -> tuple[np.ndarray, np.ndarray]:
    """Forward-difference Jacobians of e_y (objective span) and |beta| (ticks 1..n-1) on p."""
    n = pb.n
    k_end = n - 1
    starts, lengths, vals, weights = [], [], [], []
    for c, ch in enumerate(basis.chans):
        T = basis.tick_matrix(c, n).tocsc()
        for j in range(basis.n_k):
            col = T[:, j]
            keep = col.indices < k_end      # an input at tick k moves the states k+1..
            ticks, data = col.indices[keep], col.data[keep]
            if ticks.size == 0:
                starts.append(k_end)
                vals.append(np.zeros(0))
            else:
                s0 = int(ticks.min())
                dense = np.zeros(int(ticks.max()) - s0 + 1)
                dense[ticks - s0] = data
                starts.append(s0)
                vals.append(dense * 1e-4 * ch.scale)
            lengths.append(vals[-1].size)
            weights.append(ch.weights)
    values = np.zeros((len(vals), max(1, max(lengths))))
    for j, v in enumerate(vals):
        values[j, :v.size] = v
    S = simulate_perturbed(ev.X, ev.D, ev.U, pb.steps, pb.P, pb.TP, pb.mu, pb.env, pb.dt, pb.drive,
                           pb.v_ref_x, pb.v_ref_v, np.array(starts, dtype=np.int64),
                           np.array(weights), values, np.array(lengths, dtype=np.int64), k_end,
                           _OUT_IX)
    h = 1e-4                            # the step in normalized units of p
    w = ev.span
    e_y, _ = pb.stack.path.lateral_errors(S[:, w, _O_X], S[:, w, _O_Y], ev.index[w],
                                          halfwidth=2)
    J_e = ((e_y - ev.e_y[w]) / h).T
    beta = np.abs(np.arctan2(S[:, 1:, _O_VY], S[:, 1:, _O_VX]))
    J_b = ((beta - (ev.g_b + pb.beta_max)) / h).T
    return J_e, J_b


def _input_rows(pb: _Problem, ev: _Eval, basis: _Basis) -> tuple[sp.csr_matrix, np.ndarray]:
    """Linear rows A d <= b of the amplitude, rate and motor-envelope limits on a step d."""
    n, n_k = pb.n, basis.n_k
    rows, rhs = [], []

    def place(c: int, M: sp.spmatrix) -> sp.csr_matrix:
        blocks = [sp.csr_matrix((M.shape[0], n_k))] * len(basis.chans)
        blocks[c] = M
        return sp.hstack(blocks).tocsr()

    def nonzero_rows(M: sp.spmatrix) -> np.ndarray:
        return np.asarray(abs(M).sum(axis=1)).ravel() > 0

    U = ev.U_applied
    for c, ch in enumerate(basis.chans):
        if ch.amplitude is None:
            continue
        u = U[::ch.hold, int(np.argmax(ch.weights))]
        B = (basis.B[c] * ch.scale).tocsr()
        keep = nonzero_rows(B)
        rows += [place(c, B[keep]), place(c, -B[keep])]
        rhs += [ch.amplitude - u[keep], ch.amplitude + u[keep]]
        # Rate per held value, from a zero command before the run (the MPC's u_prev).
        D = sp.eye(B.shape[0], format='csr') - sp.eye(B.shape[0], k=-1, format='csr')
        DB = (D @ B).tocsr()
        du = np.diff(np.concatenate([[0.0], u]))
        keep = nonzero_rows(DB)
        lim = ch.rate * ch.hold * pb.tick
        rows += [place(c, DB[keep]), place(c, -DB[keep])]
        rhs += [lim - du[keep], lim + du[keep]]
    t_lim = pb.t_lim(ev.X[:n, IX_OMEGA:IX_OMEGA + 4])
    for wheel in range(4):
        terms = [place(c, basis.tick_matrix(c, n) * (ch.scale * ch.weights[2 + wheel]))
                 for c, ch in enumerate(basis.chans) if ch.weights[2 + wheel] != 0.0]
        if not terms:
            continue
        M = sum(terms[1:], terms[0]).tocsr()
        keep = nonzero_rows(M)
        u = U[keep, 2 + wheel]
        rows += [M[keep], -M[keep]]
        rhs += [t_lim[keep, wheel] - u, t_lim[keep, wheel] + u]
    if not rows:
        return sp.csr_matrix((0, basis.n_p)), np.zeros(0)
    # d = 0 stays feasible: a base beyond a limit (the plant clips it: the drive on top of a
    # torque at the envelope, a rounding of the MPC's rate clip) is not made worse.
    return sp.vstack(rows).tocsr(), np.maximum(np.concatenate(rhs), 0.0)


def _solve_step(J: np.ndarray, r: np.ndarray, G: np.ndarray, g: np.ndarray, A_in: sp.csr_matrix,
                b_in: np.ndarray, lam: float, rho: float) -> np.ndarray | None:
    """Minimize ||r + J d||^2 + lam ||D d||^2 + rho sum(s)  s.t.  g + G d <= s, s >= 0, A d <= b.

    D^2 = diag(J'J) (Marquardt's scaling) with a floor. Returns d, or None if not solved.
    """
    n_p = J.shape[1]
    n_g = G.shape[0]
    JTJ = J.T @ J
    diag = np.diag(JTJ).copy()
    diag = np.maximum(diag, 1e-6 * max(float(diag.max()), 1e-12))
    H = 2.0 * (JTJ + lam * np.diag(diag))
    P = sp.block_diag([sp.csc_matrix(np.triu(H)), sp.csc_matrix((n_g, n_g))], format='csc')
    q = np.concatenate([2.0 * J.T @ r, np.full(n_g, rho)])
    A = sp.vstack([
        sp.hstack([sp.csr_matrix(G), -sp.eye(n_g)]),
        sp.hstack([sp.csr_matrix((n_g, n_p)), -sp.eye(n_g)]),
        sp.hstack([A_in, sp.csr_matrix((A_in.shape[0], n_g))]),
    ]).tocsc()
    b = np.concatenate([-g, np.zeros(n_g), b_in])
    settings = clarabel.DefaultSettings()
    settings.verbose = False
    sol = clarabel.DefaultSolver(P, q, A, b, [clarabel.NonnegativeConeT(A.shape[0])],
                                 settings).solve()
    if str(sol.status) not in ('Solved', 'AlmostSolved'):
        return None
    return np.asarray(sol.x)[:n_p]


def _merit_model(J: np.ndarray, r: np.ndarray, G: np.ndarray, g: np.ndarray, d: np.ndarray,
                 rho: float) -> float:
    return float(np.sum((r + J @ d) ** 2) + rho * np.maximum(g + G @ d, 0.0).sum())


def _history_row(level: int, h_m: float, it: int, ev: _Eval, lam: float, n_p: int,
                 accepted: bool, t0: float, ratio: float = float('nan')) -> dict:
    return {'level': level, 'knot_spacing_m': h_m, 'iteration': it, 'objective_rms_m': ev.rms,
            'ratio': ratio,
            'merit': ev.merit, 'beta_violation_max_deg': math.degrees(max(float(ev.g_b.max()),
                                                                           0.0)),
            'lambda': lam, 'parameters': n_p, 'accepted': accepted,
            'time_s': time.perf_counter() - t0}


def _level(pb: _Problem, ev: _Eval, basis: _Basis, settings: OptimalSettings, level: int,
           h_m: float, history: list[dict], progress: Callable[[str], None],
           t0: float) -> _Eval:
    """Levenberg-Marquardt on one knot grid from ``ev``; returns the best rollout."""
    lam = 1e-3
    rho = settings.rho
    near_beta = math.radians(2.0)       # sideslip rows within 2 deg of the bound enter the QP
    small = 0
    for it in range(1, settings.max_iter + 1):
        J_e, J_b = _jacobian(pb, ev, basis)
        scale = 1.0 / math.sqrt(ev.span.size)
        r = ev.e_y[ev.span] * scale
        J = J_e * scale
        near = ev.g_b > -near_beta
        G, g = J_b[near], ev.g_b[near]
        A_in, b_in = _input_rows(pb, ev, basis)
        accepted = False
        ratio = float('nan')
        for _ in range(12):
            d = _solve_step(J, r, G, g, A_in, b_in, lam, rho)
            if d is None:
                lam *= 4.0
                continue
            pred = (_merit_model(J, r, G, g, np.zeros_like(d), rho)
                    - _merit_model(J, r, G, g, d, rho))
            if pred <= 1e-12 * ev.merit:
                break
            cand = _evaluate(pb, basis.inputs(ev.U, d), settings, ev.index)
            ratio = (ev.merit - cand.merit) / pred
            if ratio > 1e-3:
                gain = (ev.merit - cand.merit) / ev.merit
                if ratio > 0.75:
                    cand = _extrapolate(pb, ev, cand, d, basis, A_in, b_in, settings)
                    gain = (ev.merit - cand.merit) / ev.merit
                ev = cand
                lam *= 0.3 if ratio > 0.75 else (1.0 if ratio > 0.25 else 2.0)
                accepted = True
                break
            lam *= 4.0
        history.append(_history_row(level, h_m, it, ev, lam, basis.n_p, accepted, t0, ratio))
        progress(f'  level {level} ({h_m:g} m knots, {basis.n_p} parameters) iteration {it}: '
                 f'objective RMS {ev.rms:.4f} m, merit {ev.merit:.6f}, lambda {lam:.2g}, '
                 f'{time.perf_counter() - t0:.0f} s')
        if not accepted:
            break
        small = small + 1 if gain < settings.rtol else 0
        if small >= settings.patience:
            break
    return ev


def _extrapolate(pb: _Problem, ev: _Eval, cand: _Eval, d: np.ndarray, basis: _Basis,
                 A_in: sp.csr_matrix, b_in: np.ndarray, settings: OptimalSettings) -> _Eval:
    """Longer steps along an accepted, well-predicted step while they are feasible and better.

    Gauss-Newton on these large residuals converges linearly: its model predicts the step it
    takes well but stops short. A rollout costs a few hundredths of what a Jacobian does.
    """
    for factor in (2.0, 4.0, 8.0):
        if np.any(A_in @ (factor * d) > b_in + 1e-12):
            break
        longer = _evaluate(pb, basis.inputs(ev.U, factor * d), settings, ev.index)
        if longer.merit >= cand.merit:
            break
        cand = longer
    return cand


def replay(stack: Stack, U: np.ndarray) -> dict[str, np.ndarray]:
    """Run the plant of ``stack`` with the inputs U (n, 6) per tick; the log of that run.

    The Plant object itself (measure, truth, ``steps_per_tick`` steps per tick), as the harness
    drives it; controller columns stay NaN (there is no controller).
    """
    plant = stack.plant
    scenario = stack.scenario
    plant.reset(scenario.speed, scenario.initial.x, scenario.initial.y, scenario.initial.psi)
    n = U.shape[0]
    log = empty_log(n)
    for k in range(n):
        m = plant.measure(scenario.controller_mu)
        record_plant(log, k, m, plant.truth(U[k]))
        for _ in range(scenario.rates.steps_per_tick):
            plant.step(U[k])
    log['mode'][:] = 0.0
    return log


def score(stack: Stack, log: dict[str, np.ndarray]) -> dict:
    """compute_kpis of an open-loop log (no controller: its timing KPIs are NaN)."""
    with warnings.catch_warnings():
        warnings.simplefilter('ignore', RuntimeWarning)    # means over no MPC step
        return compute_kpis(log, stack.scenario, stack.config, stack.path,
                            stack.plant.params.vehicle)


def tail_rms(stack: Stack, log: dict[str, np.ndarray]) -> float:
    """e_y RMS [m] from the KPI window's end to the run's end."""
    e_y, _ = path_errors(stack.path, log['x'], log['y'], log['psi'])
    return rms(e_y[log['x'] > stack.scenario.kpi_window_x[1]])


def optimize(scenario: Scenario, config: str, settings: OptimalSettings | None = None,
             start: np.ndarray | None = None,
             progress: Callable[[str], None] = print) -> OptimalResult:
    """Optimal open-loop tracking of ``scenario`` with ``config`` (module docstring).

    Parameters
    ----------
    scenario : Scenario
        Without faults, on a path that runs forward in x.
    config : str
        Actuator configuration.
    settings : OptimalSettings, optional
        Knot levels, iterations, stopping rule (default :class:`OptimalSettings`).
    start : ndarray, shape (n, 6), optional
        Commands per tick to start from, without the drive (:attr:`OptimalResult.commands`
        of an earlier run); default the closed loop's commands (its torques less the equal
        split of its F_xd).
    progress : callable
        Receives one line per iteration.

    Returns
    -------
    OptimalResult
    """
    settings = settings or OptimalSettings()
    settings.validate()
    t0 = time.perf_counter()
    pb = _problem(scenario, config)
    if start is None:
        closed = run_closed_loop(scenario, config).log
        U0 = plant_inputs(closed)
        U0[:, 2:] -= drive_torque(pb.stack, closed)[:, None]
    else:
        U0 = np.array(start, dtype=float)
    if U0.shape != (pb.n, 6) or not np.all(np.isfinite(U0)):
        raise ValueError(f'start: expected finite commands of shape ({pb.n}, 6)')
    ev = _evaluate(pb, U0, settings)
    start_U = ev.U_applied
    progress(f'{scenario.name} {config}: start objective RMS {ev.rms:.4f} m '
             f'(merit {ev.merit:.6f})')
    history = [_history_row(0, float('nan'), 0, ev, float('nan'), 0, True, t0)]
    chans = channels(config, pb.stack.plant.params.vehicle, scenario.rates.ticks_per_mpc)
    for level, h_m in enumerate(settings.knot_spacing_m, start=1):
        basis = _basis(chans, pb.n, pb.tick, h_m / scenario.speed)
        ev = _level(pb, ev, basis, settings, level, h_m, history, progress, t0)
    stack = pb.stack
    log = replay(stack, ev.U_applied)
    start_log = replay(stack, start_U)
    return OptimalResult(scenario=scenario, config=config, commands=ev.U, U=ev.U_applied,
                         log=log, kpis=score(stack, log), start_kpis=score(stack, start_log),
                         start_log=start_log, history=history, tail_rms=tail_rms(stack, log),
                         wall_time_s=time.perf_counter() - t0)


# -- the stored optimum of each shipped scenario and configuration -----------------------------

REFERENCE_FILE = 'optimal.json'
"""Index of the stored optima in :func:`reference_dir` (written by ``--store``)."""


def reference_dir() -> Path:
    """Directory of the stored optima shipped with the package (data/optimal/)."""
    return Path(str(resources.files('arc_tvc_sim') / 'data' / 'optimal'))


def fingerprint(scenario: Scenario, config: str) -> str:
    """Hash of everything an optimum depends on: plant, path, scenario, speed controller.

    The plant as the rollouts see it (packed, with the scenario's limits), the path's points and
    speeds, the scenario's fields (its description aside), the configuration and the speed
    controller's parameters and period. A stored optimum whose fingerprint differs from the
    current one is stale.
    """
    stack = build_stack(scenario, config)
    P, TP = pack_plant(stack.plant.params)
    ref = stack.path.preview(stack.path.s)
    h = hashlib.sha256()
    for arr in (P, TP, ref.x, ref.y, ref.speed):
        h.update(np.ascontiguousarray(arr, dtype=np.float64).tobytes())
    h.update(repr(dataclasses.replace(scenario, description='')).encode())
    h.update(repr((config, stack.mpc.params.speed, stack.mpc.params.Ts)).encode())
    return h.hexdigest()[:16]


def read_references(directory: Path | None = None) -> dict:
    """The stored optima: {scenario: {config: entry}} (empty if none are stored)."""
    path = (directory or reference_dir()) / REFERENCE_FILE
    if not path.is_file():
        return {}
    return json.loads(path.read_text())['optima']


def reference(scenario: Scenario, config: str,
              directory: Path | None = None) -> tuple[dict | None, str]:
    """The stored optimum of ``scenario`` and ``config`` if it is current, and a note why not.

    Returns (entry, '') for a current entry, (None, reason) for a missing or stale one.
    """
    entry = read_references(directory).get(scenario.name, {}).get(config)
    if entry is None:
        return None, 'no stored optimum'
    if entry['fingerprint'] != fingerprint(scenario, config):
        return None, ('stored optimum is stale (plant, path, scenario or speed controller '
                      'changed since it was computed)')
    return entry, ''


def store(result: OptimalResult, command: str, directory: Path | None = None) -> Path:
    """Write ``result`` into the stored optima: its entry in the index and its commands file."""
    directory = directory or reference_dir()
    directory.mkdir(parents=True, exist_ok=True)
    name = f'{result.scenario.name}__{result.config}.npz'
    np.savez_compressed(directory / name, U=result.U, commands=result.commands)
    path = directory / REFERENCE_FILE
    data = (json.loads(path.read_text()) if path.is_file() else
            {'about': 'Optimal open-loop tracking per scenario and configuration, written by '
                      'scripts/optimal_tracking --store; docs/reproduction.md',
             'optima': {}})
    k = result.kpis
    data['optima'].setdefault(result.scenario.name, {})[result.config] = {
        'e_y_rms_m': k['e_y_rms_m'], 'e_y_max_m': k['e_y_max_m'],
        'beta_max_deg': k['beta_max_deg'], 'a_y_max_g': k['a_y_max_g'],
        'delta_f_max_deg': k['delta_f_max_deg'], 'spin_out': k['spin_out'],
        'tail_rms_m': result.tail_rms,
        'start_e_y_rms_m': result.start_kpis['e_y_rms_m'],
        'fingerprint': fingerprint(result.scenario, result.config),
        'git_revision': k['git_revision'], 'command': command,
        'wall_time_s': result.wall_time_s, 'commands_file': name}
    path.write_text(json.dumps(data, indent=2, sort_keys=True) + '\n')
    return path


def stored_inputs(scenario: Scenario, config: str,
                  directory: Path | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(plant inputs U, commands without the drive) of a stored optimum, both (n, 6)."""
    entry = read_references(directory).get(scenario.name, {}).get(config)
    if entry is None:
        raise ValueError(f'no stored optimum for {scenario.name} {config}')
    with np.load((directory or reference_dir()) / entry['commands_file']) as data:
        return data['U'], data['commands']
