"""The linear MPC: QP correctness, limits, soft sideslip bound, closed loop on its own model."""

import dataclasses
import math

import clarabel
import numpy as np
import pytest
import scipy.sparse as sp

from arc_tvc_core.configs import CONFIGS
from arc_tvc_core.measurement import Measurement
from arc_tvc_core.path import ReferencePath, dlc_path
from arc_tvc_core.vehicle import G
from arc_tvc_mpc.core.model import (
    blocking_matrix,
    continuous_model,
    discretize,
)
from arc_tvc_mpc.core.mpc import LinearMpc, beta_bound, mz_bound
from arc_tvc_tools.linear_sim import LinearBicycle
from arc_tvc_tools.oracles import augment, prediction_matrices

SOLVERS = ('osqp', 'daqp')


@pytest.fixture(scope='module')
def params(params):
    """The shipped parameters with the speed-scheduled LTI prediction (eqs. 14-21).

    The tests here check that prediction against independent condensing; the QP around it is
    the same for the LTV prediction (test_ltv.py).
    """
    return dataclasses.replace(params, prediction='linear')


def meas(x: float, y: float, psi: float, vx: float, vy: float, r: float,
         mu: float = 1.0) -> Measurement:
    """A measurement of the pose and velocities the MPC reads (the rest at rest)."""
    return Measurement(t=0.0, x=x, y=y, psi=psi, vx=vx, vy=vy, r=r, ax=0.0, ay=vx * r,
                       omega=np.full(4, vx / 0.325), delta_f=0.0, gamma_r=0.0, mu_estimate=mu)


def with_solver(params, solver):
    return dataclasses.replace(params, solver=solver)


def straight(speed):
    x = np.linspace(-100.0, 900.0, 1001)
    return ReferencePath(x, np.zeros_like(x), np.full_like(x, speed))


def tight(params):
    return dataclasses.replace(
        params, osqp=dataclasses.replace(params.osqp, eps_abs=1e-10, eps_rel=1e-10,
                                         max_iter=100000, max_iter_cold=100000, polishing=True),
        daqp=dataclasses.replace(params.daqp, primal_tol=1e-10))


def solve_clarabel(P, q, A, lb, ub):
    """Same QP with an interior-point solver: lb <= Av <= ub as two nonnegative cones."""
    up, lo = ub < 1e20, lb > -1e20
    Ac = sp.vstack([A[up], -A[lo]]).tocsc()
    b = np.concatenate([ub[up], -lb[lo]])
    settings = clarabel.DefaultSettings()
    settings.verbose = False
    solver = clarabel.DefaultSolver(sp.triu(P).tocsc(), q, Ac, b,
                                    [clarabel.NonnegativeConeT(b.size)], settings)
    sol = solver.solve()
    z = np.array(sol.z)
    y = np.zeros(ub.size)                  # multipliers of the rows of A
    y[up] += z[:up.sum()]
    y[lo] -= z[up.sum():]
    return str(sol.status), np.array(sol.x), y


@pytest.mark.parametrize('solver', SOLVERS)
def test_unconstrained_first_move_equals_minus_H_inverse_f(params, vehicle, solver):
    u = 20.0
    for config in CONFIGS:
        mpc = LinearMpc(tight(with_solver(params, solver)), vehicle, config, straight(u))
        state = meas(x=0.0, y=0.15, psi=-0.01, vx=u, vy=0.05, r=0.01)
        res = mpc.step(state)
        # Independent condensing of eq. 23: H = Su' Q Su + R, f = Su' Q Sx xi (kappa = 0).
        ch = list(mpc.channels)
        nu, p = len(ch), mpc.params
        rate = np.array([vehicle.delta_rate_max, vehicle.gamma_rate_max, p.mz_rate_max])[ch]
        umax = np.array([vehicle.delta_max, vehicle.gamma_max, vehicle.mz_max])[ch]
        du_max = rate * p.Ts
        A, B, E = continuous_model(vehicle, u)
        A_d, B_d = discretize(A, B[:, ch], p.Ts)
        A_aug, B_aug = augment(A_d, B_d)
        T = blocking_matrix(p.blocks, p.Np, nu)
        S_x, S_u, _ = prediction_matrices(A_aug, B_aug, np.zeros(4 + nu), p.Np, T)
        S_u = S_u * np.tile(du_max, len(p.blocks))
        Q = np.diag(np.tile(np.r_[p.q_ey, p.q_epsi, 0, 0, np.array(p.r_u)[ch] / umax ** 2],
                            p.Np))
        R = np.diag(np.concatenate([L * np.array(p.r_du)[ch] for L in p.blocks]))
        H = S_u.T @ Q @ S_u + R
        xi = np.r_[0.15, -0.01, math.atan(0.05 / u), 0.01, np.zeros(nu)]
        f = S_u.T @ Q @ S_x @ xi
        z = -np.linalg.solve(H, f)
        assert np.all(np.abs(z) < 0.9), 'the rate limits must stay inactive'
        assert np.all(np.abs(res.predicted[:, 2]) < res.beta_bound)
        first = np.array([res.delta_f, res.gamma_r, res.delta_mz])[ch] / du_max
        np.testing.assert_allclose(first, z[:nu], atol=1e-6)


def test_tight_rate_limit_is_respected_exactly(params, vehicle):
    rate = 0.05
    veh = dataclasses.replace(vehicle, delta_rate_max=rate)
    mpc = LinearMpc(params, veh, 'afs', straight(20.0))
    prev, moves = 0.0, []
    for k in range(20):
        res = mpc.step(meas(x=20.0 * k * 0.02, y=1.5, psi=0.0, vx=20.0, vy=0.0, r=0.0))
        moves.append(res.delta_f - prev)
        prev = res.delta_f
    moves = np.abs(moves)
    assert np.all(moves <= rate * params.Ts + 1e-15)         # exactly: the move is clipped
    np.testing.assert_allclose(moves[:5], rate * params.Ts, rtol=1e-3)   # and it binds


@pytest.mark.parametrize('solver', SOLVERS)
def test_solver_agrees_with_clarabel_on_the_same_qp(params, vehicle, solver):
    rng = np.random.default_rng(11)
    u = 30.0
    for config in CONFIGS:
        mpc = LinearMpc(with_solver(params, solver), vehicle, config, dlc_path(speed=u))
        for _ in range(3):
            state = meas(x=rng.uniform(60.0, 140.0), y=rng.uniform(-1.0, 4.5),
                         psi=rng.uniform(-0.1, 0.1), vx=u, vy=rng.uniform(-1.0, 1.0),
                         r=rng.uniform(-0.2, 0.2), mu=0.3)
            mpc.reset()
            res = mpc.step(state)
            assert res.solved
            P, q, A, lb, up = mpc.qp_matrices()
            status, v, _ = solve_clarabel(P, q, A, lb, up)
            assert status == 'Solved'
            z_ref = mpc.whitening @ v[:mpc.whitening.shape[0]]
            ch = list(mpc.channels)
            du_max = np.array([vehicle.delta_rate_max, vehicle.gamma_rate_max,
                               params.mz_rate_max])[ch] * params.Ts
            first = np.array([res.delta_f, res.gamma_r, res.delta_mz])[ch] / du_max
            # The QP is flat along the redundant actuator mixes. OSQP stops at eps 1e-3 on the
            # residuals: the first normalized move agrees to 10 % of a rate step (q_ey 10 makes
            # the mixes' weights small next to tracking; 5 % at q_ey 3). DAQP solves
            # its active set exactly; Clarabel's own gap tolerance (1e-8) leaves ~1e-4 there
            # and ~1e-6 rad on a slack.
            atol = {'osqp': (1e-1, 1e-3), 'daqp': (1e-3, 1e-5)}[solver]
            np.testing.assert_allclose(first, np.clip(z_ref[:len(ch)], -1, 1), atol=atol[0])
            np.testing.assert_allclose(res.slack, max(v[-1], 0.0), atol=atol[1])


def closed_loop(params, vehicle, config, u, path, mu=0.85, distance=230.0):
    mpc = LinearMpc(params, vehicle, config, path)
    sim = LinearBicycle(vehicle, u, x=-20.0, mu=mu)
    log = []
    for _ in range(int(distance / (u * params.Ts))):
        res = mpc.step(sim.state())
        U = np.array([res.delta_f, res.gamma_r, res.delta_mz])
        log.append((res.e_y, *U, res.solved))
        sim.advance(U, params.Ts)
    return np.array(log)


@pytest.mark.parametrize('config', CONFIGS)
def test_closed_loop_on_the_linear_model_follows_the_dlc_at_60_kmh(params, vehicle, config):
    u = 60.0 / 3.6
    log = closed_loop(params, vehicle, config, u, dlc_path(speed=u))
    e_y, delta, gamma, mz, solved = log.T
    assert np.all(solved == 1.0)
    assert np.sqrt(np.mean(e_y ** 2)) < 0.03
    assert np.max(np.abs(e_y)) < 0.1
    assert np.max(np.abs(delta)) > 0.01
    has_ac, has_tvc = config in ('afs_ac', 'afs_tvc_ac'), config in ('afs_tvc', 'afs_tvc_ac')
    assert (np.max(np.abs(gamma)) > 1e-4) == has_ac
    assert (np.max(np.abs(mz)) > 10.0) == has_tvc
    if not has_ac:
        np.testing.assert_array_equal(gamma, 0.0)
    if not has_tvc:
        np.testing.assert_array_equal(mz, 0.0)


def test_each_configuration_solves_its_own_smaller_qp(params, vehicle):
    path = straight(20.0)
    sizes = {c: LinearMpc(params, vehicle, c, path).qp_matrices()[0].shape[0] for c in CONFIGS}
    nb = len(params.blocks)
    # Moves plus four envelope slacks (front slip, rear slip, yaw rate, sideslip).
    assert sizes == {'afs': nb + 4, 'afs_ac': 2 * nb + 4, 'afs_tvc': 2 * nb + 4,
                     'afs_tvc_ac': 3 * nb + 4}


def test_sideslip_slack_is_bounded_by_the_multipliers_of_the_hard_bound(params, vehicle):
    rng = np.random.default_rng(5)
    u, mu = 28.0, 0.3
    bmax = math.atan(0.02 * mu * G)
    path = straight(u)
    mpc = LinearMpc(params, vehicle, 'afs_tvc_ac', path)
    free = LinearMpc(params, vehicle, 'afs_tvc_ac', path)
    steps = np.arange(params.beta_stride - 1, params.Np, params.beta_stride)
    row, n = mpc._env_rows[-1]
    binding = exact = feasible = 0
    for _ in range(25):
        state = meas(x=0.0, y=rng.uniform(-3.0, 3.0), psi=rng.uniform(-0.1, 0.1), vx=u,
                     vy=u * rng.uniform(-0.6, 0.6) * bmax, r=rng.uniform(-0.15, 0.15), mu=mu)
        mpc.reset()
        free.reset()
        res = mpc.step(state)
        assert res.solved and res.beta_bound == pytest.approx(bmax)
        P, q, A, lb, up = mpc.qp_matrices()
        up[-1] = 0.0                       # eps_beta <= 0: the hard-bounded QP
        status, _, y = solve_clarabel(P, q, A, lb, up)
        if status != 'Solved':
            continue
        feasible += 1
        # The optimal-value function p(e) of the bound relaxed by e is convex with p'(0) =
        # -sum|lambda|, so the slack of l1 e + l2 e^2 obeys l1 + 2 l2 e <= sum|lambda|.
        lam = np.abs(y[row:row + 2 * n]).sum()
        e_max = max(lam - params.slack_l1, 0.0) / (2.0 * params.slack_l2)
        exact += e_max == 0.0
        unbounded = dataclasses.replace(state, mu_estimate=1000.0)
        binding += np.max(np.abs(free.step(unbounded).predicted[steps, 2])) > bmax + 1e-3
        # Within OSQP's primal tolerance eps_abs + eps_rel * |A v| (a few 1e-3 rad).
        assert res.slack <= e_max + 3e-3
        assert np.max(np.abs(res.predicted[steps, 2])) <= bmax + res.slack + 3e-3
    assert feasible >= 20 and binding >= 3 and exact >= 3


def test_sideslip_bound_beyond_reach_uses_the_slack_and_stays_solved(params, vehicle):
    u, mu = 28.0, 0.3
    bmax = beta_bound('eq27', mu, u)
    mpc = LinearMpc(params, vehicle, 'afs', straight(u))
    res = mpc.step(meas(x=0.0, y=0.0, psi=0.0, vx=u, vy=u * math.tan(4.0 * bmax), r=0.0,
                        mu=mu))
    steps = np.arange(params.beta_stride - 1, params.Np, params.beta_stride)
    assert res.solved and res.slack > 0.2 * bmax
    # The slack is what the bound is exceeded by (to OSQP's tolerance).
    assert np.max(np.abs(res.predicted[steps, 2])) == pytest.approx(bmax + res.slack, abs=3e-3)
    assert np.all(np.isfinite(res.predicted))


def envelope(mpc, res, u):
    """Predicted front slip, rear slip and yaw rate at the envelope rows of a step."""
    p, veh = mpc.params, mpc.vehicle
    steps = np.arange(p.envelope_start - 1, p.Np, p.envelope_stride)
    beta, r = res.predicted[steps, 2], res.predicted[steps, 3]
    return (beta + veh.a * r / u - mpc._plan[steps, 0], beta - veh.b * r / u, r)


def test_slip_and_yaw_rate_envelopes_bound_the_plan_they_would_otherwise_exceed(params,
                                                                               vehicle):
    u, mu = 28.0, 0.5
    # Bounds from k+12 on a 2 s horizon: the step's excess shows inside the window.
    params = dataclasses.replace(params, slip_max_per_mu=0.085, yaw_rate_margin=1.0, Np=100,
                                 blocks=(1, 1, 2, 3, 5, 8, 10, 15, 20), envelope_start=12)
    loose = dataclasses.replace(params, slip_max_per_mu=100.0, yaw_rate_margin=100.0)
    state = meas(x=0.0, y=3.0, psi=0.0, vx=u, vy=0.0, r=0.0, mu=mu)
    bounds = (params.slip_max_per_mu * mu,) * 2 + (mu * G / u,)
    free = LinearMpc(loose, vehicle, 'afs', straight(u))
    bounded = LinearMpc(params, vehicle, 'afs', straight(u))
    res_free, res = free.step(state), bounded.step(state)
    assert res_free.solved and res.solved
    # The 3 m step asks for two to five times what mu allows; the soft bounds (l1 = 10,
    # l2 = 1e5) trade a small excess against the 3 m error, not a large one.
    for y_free, y, b in zip(envelope(free, res_free, u), envelope(bounded, res, u), bounds):
        assert np.max(np.abs(y_free)) > 2.0 * b
        assert np.max(np.abs(y)) < 1.15 * b


def test_beta_bound_eq26_is_near_zero_at_speed_and_eq27_is_not():
    assert beta_bound('eq26', 0.85, 140 / 3.6) < 2e-4
    assert beta_bound('eq27', 0.85, 140 / 3.6) == pytest.approx(math.atan(0.02 * 0.85 * G))


@pytest.mark.parametrize('solver', SOLVERS)
def test_solver_failure_applies_the_shifted_previous_plan(params, vehicle, solver):
    # One iteration per tick, the cold-start budget for the first solve.
    p = with_solver(params, solver)
    p = dataclasses.replace(p, osqp=dataclasses.replace(p.osqp, max_iter=1, check_termination=1),
                            daqp=dataclasses.replace(p.daqp, iter_limit=1))
    mpc = LinearMpc(p, vehicle, 'afs_tvc_ac', straight(20.0))
    state = meas(x=0.0, y=1.0, psi=0.0, vx=20.0, vy=0.0, r=0.0)
    assert mpc.step(state).solved
    plan = mpc._plan.copy()
    res = mpc.step(dataclasses.replace(state, y=-2.0))
    assert res.fallback and not res.solved and res.status == 'max_iter_fallback'
    # The shifted plan, clipped onto the rate limits around the input applied before.
    du_max = np.array([vehicle.delta_rate_max, vehicle.gamma_rate_max,
                       params.mz_rate_max]) * params.Ts
    np.testing.assert_allclose([res.delta_f, res.gamma_r, res.delta_mz],
                               np.clip(plan[1], plan[0] - du_max, plan[0] + du_max))
    assert np.all(np.isfinite(res.predicted)) and np.all(np.isfinite(res.predicted_xy))


@pytest.mark.parametrize('solver', SOLVERS)
def test_first_step_failure_holds_zero_inputs(params, vehicle, solver):
    p = dataclasses.replace(
        with_solver(params, solver),
        osqp=dataclasses.replace(params.osqp, max_iter=1, max_iter_cold=1, check_termination=1),
        daqp=dataclasses.replace(params.daqp, iter_limit=1, iter_limit_cold=1))
    res = LinearMpc(p, vehicle, 'afs', straight(20.0)).step(
        meas(x=0.0, y=2.0, psi=0.0, vx=20.0, vy=0.0, r=0.0))
    assert res.fallback and res.delta_f == 0.0


@pytest.mark.parametrize('solver', SOLVERS)
def test_runs_are_deterministic_and_reset_restarts_them(params, vehicle, solver):
    params = with_solver(params, solver)
    u = 25.0
    path = dlc_path(speed=u)

    def run(mpc):
        sim = LinearBicycle(vehicle, u, x=60.0)
        out = []
        for _ in range(60):
            res = mpc.step(sim.state())
            out.append([res.delta_f, res.gamma_r, res.delta_mz, res.fx_demand, res.iterations])
            sim.advance(np.array(out[-1][:3]), params.Ts)
        return np.array(out)

    mpc = LinearMpc(params, vehicle, 'afs_tvc_ac', path)
    first = run(mpc)
    mpc.reset()
    np.testing.assert_array_equal(run(mpc), first)
    np.testing.assert_array_equal(run(LinearMpc(params, vehicle, 'afs_tvc_ac', path)), first)


def test_speed_change_relinearizes_and_still_tracks(params, vehicle):
    mpc = LinearMpc(params, vehicle, 'afs_tvc_ac', straight(30.0))
    for k, vx in enumerate(np.linspace(20.0, 30.0, 40)):
        res = mpc.step(meas(x=float(k), y=0.3, psi=0.0, vx=float(vx), vy=0.0, r=0.0))
        assert res.solved
    assert mpc._lin.u == pytest.approx(30.0, abs=params.relin_speed_tol)
    assert res.delta_f < 0.0 and res.fx_demand > 0.0


def test_speed_schedule_switches_to_the_nearest_grid_model_equal_to_a_fresh_one(params,
                                                                                 vehicle):
    mpc = LinearMpc(params, vehicle, 'afs_tvc_ac', straight(30.0))
    h = params.relin_speed_tol
    grid = np.array([lin.u for lin in mpc._schedule.values()])
    np.testing.assert_allclose(np.diff(grid), h, rtol=1e-12)
    margin = params.schedule_margin
    assert grid.min() <= 30.0 - margin and grid.max() >= 30.0 + margin
    # Within the tolerance the model stays; beyond it, the grid point nearest the speed.
    for vx, u_lin in ((30.0 - 0.9 * h, 30.0), (30.0 - 1.7 * h, 30.0 - 2 * h),
                      (30.0 + 3.4 * h, 30.0 + 3 * h)):
        mpc.step(meas(x=0.0, y=0.0, psi=0.0, vx=vx, vy=0.0, r=0.0))
        assert mpc._lin.u == pytest.approx(u_lin, abs=1e-9)
    fresh = LinearMpc(params, vehicle, 'afs_tvc_ac', straight(30.0 + 3 * h))
    np.testing.assert_allclose(mpc._A_dense, fresh._A_dense, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(mpc._lin.W, fresh._lin.W, rtol=1e-9, atol=1e-12)
    assert mpc.schedule_misses == 0


def test_speed_off_the_precomputed_grid_is_linearized_once_and_kept(params, vehicle):
    mpc = LinearMpc(params, vehicle, 'afs', straight(30.1))
    n = len(mpc._schedule)
    vx = 30.1 + params.schedule_margin + 10.0
    for k in range(3):
        mpc.step(meas(x=float(k), y=0.0, psi=0.0, vx=vx, vy=0.0, r=0.0))
    assert mpc.schedule_misses == 1 and len(mpc._schedule) == n + 1
    assert mpc._lin.u == pytest.approx(vx, abs=params.relin_speed_tol / 2)
    # Below u_min: the grid point nearest u_min, never a model speed below it.
    mpc.step(meas(x=3.0, y=0.0, psi=0.0, vx=0.5, vy=0.0, r=0.0))
    assert params.u_min <= mpc._lin.u <= params.u_min + params.relin_speed_tol / 2 + 1e-9


def test_new_path_keeps_inputs_warm_start_and_models(params, vehicle):
    path = dlc_path(speed=30.0)

    def run(mpc, steps, swap_at=None):
        sim = LinearBicycle(vehicle, 30.0, x=-10.0)
        out = []
        for k in range(steps):
            if k == swap_at:
                models = dict(mpc._schedule)
                mpc.set_path(dlc_path(speed=30.0))          # a replanner's identical path
                assert all(mpc._schedule[k] is lin for k, lin in models.items())
                assert len(mpc._schedule) == len(models)
            res = mpc.step(sim.state())
            out.append([res.delta_f, res.gamma_r, res.delta_mz, res.fx_demand])
            sim.advance(np.array(out[-1][:3]), params.Ts)
        return np.array(out)

    steps = 150                                            # into the first lane change
    np.testing.assert_array_equal(run(LinearMpc(params, vehicle, 'afs_tvc_ac', path), steps,
                                      swap_at=100),
                                  run(LinearMpc(params, vehicle, 'afs_tvc_ac', path), steps))


def test_new_path_at_another_speed_builds_its_models_on_the_same_grid(params, vehicle):
    mpc = LinearMpc(params, vehicle, 'afs', straight(30.1))
    grid0 = {k: lin.u for k, lin in mpc._schedule.items()}
    mpc.set_path(straight(20.0))
    assert mpc.schedule_misses == 0
    for k, u in grid0.items():
        assert mpc._schedule[k].u == u
    speeds = np.array([lin.u for lin in mpc._schedule.values()])
    assert speeds.min() <= 20.0 - params.schedule_margin
    np.testing.assert_allclose((speeds - 30.1) / params.relin_speed_tol,
                               np.round((speeds - 30.1) / params.relin_speed_tol), atol=1e-9)
    res = mpc.step(meas(x=0.0, y=0.2, psi=0.0, vx=20.0, vy=0.0, r=0.0))
    assert res.solved and mpc.schedule_misses == 0
    assert abs(mpc._lin.u - 20.0) <= params.relin_speed_tol / 2 + 1e-9
    x = np.linspace(0.0, 100.0, 101)
    with pytest.raises(ValueError, match='v_ref'):
        mpc.set_path(ReferencePath(x, np.zeros_like(x)))


def test_predicted_xy_lies_on_the_offset_path(params, vehicle):
    mpc = LinearMpc(params, vehicle, 'afs', straight(20.0))
    res = mpc.step(meas(x=5.0, y=0.4, psi=0.0, vx=20.0, vy=0.0, r=0.0))
    np.testing.assert_allclose(res.predicted_xy[:, 1], res.predicted[:, 0], atol=1e-12)
    np.testing.assert_allclose(res.predicted_xy[:, 0], 5.0 + 20.0 * params.Ts
                               * np.arange(1, params.Np + 1), atol=1e-9)


def test_bad_arguments_are_rejected(params, vehicle):
    with pytest.raises(ValueError, match='config'):
        LinearMpc(params, vehicle, 'afs_rws', straight(20.0))
    no_speed = ReferencePath(np.array([0.0, 100.0]), np.zeros(2))
    with pytest.raises(ValueError, match='v_ref'):
        LinearMpc(params, vehicle, 'afs', no_speed)
    res = LinearMpc(params, vehicle, 'afs', no_speed, v_ref=20.0).step(
        meas(x=0.0, y=0.0, psi=0.0, vx=19.0, vy=0.0, r=0.0))
    assert res.fx_demand > 0.0


@pytest.mark.parametrize('solver', SOLVERS)
def test_frozen_channel_stays_at_its_value_and_the_others_still_act(params, vehicle, solver):
    u = 60.0 / 3.6
    mpc = LinearMpc(with_solver(params, solver), vehicle, 'afs_tvc_ac', dlc_path(speed=u))
    sim = LinearBicycle(vehicle, u, x=-20.0, mu=0.85)
    held = 0.3 * vehicle.gamma_max
    log = []
    for k in range(int(230.0 / (u * params.Ts))):
        if k == 100:
            mpc.freeze_channel(1, held)
        if k == 300:
            mpc.freeze_channel(1, None)
        res = mpc.step(sim.state())
        U = np.array([res.delta_f, res.gamma_r, res.delta_mz])
        log.append(U)
        sim.advance(U, params.Ts)
    log = np.array(log)
    np.testing.assert_array_equal(log[100:300, 1], held)
    assert np.ptp(log[100:300, 0]) > 0.01 and np.ptp(log[100:300, 2]) > 10.0
    assert np.ptp(log[300:, 1]) > 1e-4                      # released, it acts again


def test_frozen_channel_survives_reset_and_absent_channels_are_rejected(params, vehicle):
    mpc = LinearMpc(params, vehicle, 'afs_tvc_ac', straight(20.0))
    mpc.freeze_channel(0, 0.01)
    mpc.reset()
    res = mpc.step(meas(x=0.0, y=1.0, psi=0.0, vx=20.0, vy=0.0, r=0.0))
    assert res.solved and res.delta_f == 0.01 and res.delta_mz != 0.0
    with pytest.raises(ValueError, match='channel 1 \\(gamma_r\\)'):
        LinearMpc(params, vehicle, 'afs_tvc', straight(20.0)).freeze_channel(1, 0.0)
    with pytest.raises(ValueError, match='channel 2 \\(delta_mz\\)'):
        LinearMpc(params, vehicle, 'afs', straight(20.0)).freeze_channel(2, None)


def test_mz_bound_is_the_motor_envelope_or_the_friction_the_tires_have_left(vehicle):
    veh = vehicle
    # Below base speed, straight ahead: four motors at +-T_max on the half track.
    assert mz_bound(veh, 20.0, 0.85, 0.0) == pytest.approx(2.0 * veh.track * veh.T_max / veh.r_w)
    # Above base speed the motors run at constant power: T = T_max omega_base / omega.
    u = 140.0 / 3.6
    torque = veh.T_max * (veh.omega_base_rpm * math.pi / 30.0) / (u / veh.r_w)
    assert mz_bound(veh, u, 0.85, 0.0) == pytest.approx(2.0 * veh.track * torque / veh.r_w)
    # Cornering at 0.8 mu g: sqrt(1 - 0.8^2) = 0.6 of mu m g is left for F_x, lever track / 2.
    mu = 0.5
    assert mz_bound(veh, u, mu, 0.8 * mu * G) == pytest.approx(
        0.5 * veh.track * mu * veh.m * G * 0.6)
    # At (and beyond) the friction limit the drive has no yaw moment left.
    assert mz_bound(veh, u, mu, -1.2 * mu * G) == 0.0


@pytest.mark.parametrize('solver', SOLVERS)
def test_yaw_moment_stays_within_what_motors_and_tires_can_deliver(params, vehicle, solver):
    u, mu = 140.0 / 3.6, 0.85
    p = dataclasses.replace(with_solver(params, solver), mz_limit='envelope')
    du_max = p.mz_rate_max * p.Ts

    def run(mpc, r, steps, x0=0.0):
        out = []
        for k in range(steps):
            res = mpc.step(meas(x=x0 + u * k * p.Ts, y=2.0, psi=0.0, vx=u, vy=0.0, r=r, mu=mu))
            assert res.solved
            out.append(abs(res.delta_mz))
        return np.array(out)

    # A 2 m offset asks for more yaw moment than the motors have above base speed ...
    free = run(LinearMpc(dataclasses.replace(p, mz_limit='constant'), vehicle, 'afs_tvc',
                         straight(u)), 0.0, 30)
    motors = mz_bound(vehicle, u, mu, 0.0)
    assert free.max() > 1.15 * motors
    # ... and never more than they have when the MPC knows it.
    mpc = LinearMpc(p, vehicle, 'afs_tvc', straight(u))
    mz = run(mpc, 0.0, 30)
    assert np.all(mz <= motors * (1.0 + 1e-12))
    # Near the friction limit the bound drops below the moment held: it falls at the rate limit.
    r = 0.99 * mu * G / u
    low = mz_bound(vehicle, u, mu, u * r)      # meas(): a_y = u r, the steady state
    mz_low = run(mpc, r, 6, x0=30 * u * p.Ts)
    prev = np.concatenate([[mz[-1]], mz_low[:-1]])
    assert np.all(mz_low <= np.maximum(low, prev - du_max) * (1.0 + 1e-12))
    assert mz_low[-1] <= low * (1.0 + 1e-12) < mz[-1]


def test_yaw_moment_bound_follows_the_measured_lateral_acceleration_not_r_u(params, vehicle):
    # In a lane change's transient the yaw rate exceeds a_y / u (the sideslip turns back): the
    # tires still carry only m a_y, so the moment the drive has left follows a_y.
    u, mu = 140.0 / 3.6, 0.85
    p = dataclasses.replace(params, mz_limit='envelope')
    mpc = LinearMpc(p, vehicle, 'afs_tvc', straight(u))
    r = 1.5 * mu * G / u
    out = []
    for k in range(40):
        state = dataclasses.replace(meas(x=u * k * p.Ts, y=2.0, psi=0.0, vx=u, vy=0.0, r=r,
                                         mu=mu), ay=0.3 * mu * G)
        res = mpc.step(state)
        assert res.solved
        out.append(abs(res.delta_mz))
    bound = mz_bound(vehicle, u, mu, 0.3 * mu * G)
    assert bound > 0.9 * mz_bound(vehicle, u, mu, 0.0)
    assert max(out) <= bound * (1.0 + 1e-12)
    assert max(out) > 0.5 * bound      # not closed, as |r u| > mu g would have it
