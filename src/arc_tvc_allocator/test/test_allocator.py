"""Three-mode QP allocator: modes, bounds, analytic and independent-solver references."""

import dataclasses
import math

import clarabel
import numpy as np
import pytest
import scipy.sparse as sp
from scipy.optimize import linprog

from arc_tvc_allocator.core.allocator import (
    INF,
    Allocator,
    _interior_solution,
    build_qp,
    equalities_feasible,
    force_rows,
    select_mode,
)
from arc_tvc_allocator.core.loads import WheelLoadModel
from arc_tvc_allocator.core.params import load_allocator_params
from arc_tvc_core.limits import stability_index
from arc_tvc_core.measurement import Measurement
from arc_tvc_core.vehicle import G, load_vehicle, motor_torque_limit

VEHICLE = load_vehicle()
PARAMS = load_allocator_params()
F_N = VEHICLE.m * G / 4.0


def make_state(vx=25.0, beta=0.0, r=0.0, ax=0.0, ay=None, delta=0.0, mu=1.0, gamma_r=0.0,
               omega=None):
    """A consistent measured state: ay defaults to the steady-turn value vx * r."""
    ay = vx * r if ay is None else ay
    omega = np.full(4, vx / VEHICLE.r_w) if omega is None else omega
    return measurement(vx=vx, vy=vx * math.tan(beta), r=r, ax=ax, ay=ay, delta_f=delta,
                       omega=omega, mu_estimate=mu, gamma_r=gamma_r)


def measurement(**fields) -> Measurement:
    """A measurement with the pose at the origin (the allocator does not read it)."""
    return Measurement(t=0.0, x=0.0, y=0.0, psi=0.0, **fields)


def r_for_si(si, vx=25.0, mu=1.0):
    """Yaw rate giving stability index ``si`` at zero sideslip (eq. 27)."""
    return si * mu * G / vx


SOLVERS = ('daqp', 'osqp')


@pytest.fixture(params=SOLVERS)
def allocator(request):
    return Allocator(dataclasses.replace(PARAMS, solver=request.param), VEHICLE)


def test_stability_index_follows_eq_27():
    vx, vy, r, mu = 30.0, 1.2, 0.12, 0.8
    expected = math.hypot(r / (mu * G / vx), math.atan2(vy, vx) / math.atan(0.02 * mu * G))
    assert stability_index(vx, vy, r, mu, PARAMS.v_min) == pytest.approx(expected, rel=1e-14)


@pytest.mark.parametrize('si, saturated, mode', [
    (0.0, False, 1), (0.0999, False, 1), (0.1, False, 2), (0.2999, False, 2), (0.3, False, 3),
    (2.0, False, 3), (0.0, True, 3), (0.2, True, 3)])
def test_mode_selection_follows_the_thresholds(si, saturated, mode):
    assert select_mode(si, saturated, PARAMS.si_mode2, PARAMS.si_mode3) == mode


@pytest.mark.parametrize('si, mode', [(0.05, 1), (0.15, 2), (0.25, 2), (0.35, 3)])
def test_allocator_reports_the_mode_of_its_stability_index(allocator, si, mode):
    r = r_for_si(si)
    res = allocator.step(300.0, 500.0, make_state(r=r, delta=0.02))
    assert res.stability_index == pytest.approx(si, rel=1e-12)
    assert not res.saturated.any()
    assert res.mode == mode and not res.equality_relaxed and res.solved


def test_mode_1_meets_equalities_and_equals_the_weighted_least_norm_solution(allocator):
    state = make_state(r=r_for_si(0.04), ax=0.5, delta=0.03, mu=0.9)
    mz, fx = 900.0, 1500.0
    res = allocator.step(mz, fx, state)
    assert res.mode == 1 and res.solved and not res.equality_relaxed
    a_fx, a_mz = force_rows(state.delta_f, VEHICLE.wheel_positions())
    assert abs(a_fx @ res.fx - fx) <= 1e-6 and abs(a_mz @ res.fx - mz) <= 1e-6
    # min sum (F_x,i / (mu F_z,i))^2 s.t. A F_x = b: F_x = C A' (A C A')^-1 b, C = (mu F_z)^2.
    c2 = np.diag((state.mu_estimate * WheelLoadModel(VEHICLE).loads(state.ax, state.ay)) ** 2)
    A = np.vstack((a_fx, a_mz))
    expected = c2 @ A.T @ np.linalg.solve(A @ c2 @ A.T, [fx, mz])
    assert np.all(np.abs(expected) < res.fx_bound)   # no bound active: the analytic case
    np.testing.assert_allclose(res.fx, expected, rtol=1e-9, atol=1e-6)
    np.testing.assert_allclose(res.torque, res.fx * VEHICLE.r_w)


def random_case(rng):
    mu = rng.uniform(0.2, 1.2)
    vx = rng.uniform(0.5, 60.0)
    state = measurement(
        vx=vx, vy=rng.normal(0.0, 0.05) * vx, r=rng.normal(0.0, 0.3), ax=rng.uniform(-1, 1) * mu
        * G, ay=rng.uniform(-1.2, 1.2) * mu * G, delta_f=rng.uniform(-0.3, 0.3),
        omega=vx / VEHICLE.r_w * rng.uniform(0.9, 1.1, 4), mu_estimate=mu,
        gamma_r=rng.uniform(-0.08, 0.08))
    failed = rng.random(4) < 0.1
    return rng.normal(0.0, 4000.0), rng.normal(0.0, 6000.0), state, failed


def test_every_solution_respects_every_bound_over_random_states(allocator):
    rng = np.random.default_rng(5)
    modes = set()
    for _ in range(400):
        mz, fx, state, failed = random_case(rng)
        res = allocator.step(mz, fx, state, failed)
        modes.add((res.mode, res.equality_relaxed))
        arrays = (res.torque, res.fx, res.fz, res.fy, res.fx_bound)
        assert all(np.all(np.isfinite(a)) for a in arrays)
        assert math.isfinite(res.stability_index) and math.isfinite(res.mz_achieved)
        assert not res.fallback
        # Eq. 28 recomputed from the reported estimates.
        mu = max(state.mu_estimate, PARAMS.mu_min)
        friction = np.sqrt(np.maximum((mu * res.fz) ** 2 - res.fy ** 2, 0.0))
        motor = motor_torque_limit(state.omega, VEHICLE.T_max, VEHICLE.omega_base)
        bound = np.where(failed, 0.0, np.minimum(friction, motor / VEHICLE.r_w))
        np.testing.assert_allclose(res.fx_bound, bound, rtol=1e-12)
        assert np.all(np.abs(res.fx) <= bound)
        assert np.all(np.abs(res.torque) <= motor * (1 + 1e-12))
        assert np.all(res.torque[failed] == 0.0)
    assert {m for m, _ in modes} == {1, 2, 3} and (1, True) in modes


def solve_independently(P, q, A, lb, ub):
    """The same QP with Clarabel (interior point): equality rows as a zero cone."""
    eq = (lb == ub)
    rows_eq = A[eq]
    finite_u = ~eq & (ub < INF)
    finite_l = ~eq & (lb > -INF)
    A_c = np.vstack((rows_eq, A[finite_u], -A[finite_l]))
    b_c = np.concatenate((lb[eq], ub[finite_u], -lb[finite_l]))
    cones = [clarabel.ZeroConeT(int(eq.sum())), clarabel.NonnegativeConeT(
        int(finite_u.sum() + finite_l.sum()))]
    settings = clarabel.DefaultSettings()
    settings.verbose = False
    settings.tol_gap_abs = settings.tol_gap_rel = settings.tol_feas = 1e-10
    solver = clarabel.DefaultSolver(sp.csc_matrix(np.triu(P)), q, sp.csc_matrix(A_c), b_c, cones,
                                    settings)
    sol = solver.solve()
    assert str(sol.status) == 'Solved'
    return np.array(sol.x)


@pytest.mark.parametrize('si, mz, fx, relaxed', [
    (0.05, 800.0, 1000.0, False),     # Mode I
    (0.2, -1500.0, 3000.0, False),    # Mode II
    (0.5, 2500.0, -2000.0, False),    # Mode III
    (0.05, 800.0, 30000.0, True),     # Mode I, force beyond the motors: Mode II form
    (0.2, 15000.0, 0.0, True),        # Mode II, yaw moment beyond reach: Mode III form
])
def test_an_independent_solver_agrees_in_each_mode(allocator, si, mz, fx, relaxed):
    state = make_state(r=r_for_si(si), ax=0.3, delta=0.04, mu=0.9)
    res = allocator.step(mz, fx, state)
    assert res.solved and res.equality_relaxed == relaxed
    a_fx, a_mz = force_rows(state.delta_f, VEHICLE.wheel_positions())
    P, q, A, lb, ub, form = build_qp(fx, mz, a_fx, a_mz, res.fz, state.mu_estimate, res.fx_bound,
                                     res.mode, res.stability_index, PARAMS, VEHICLE)
    assert (form != res.mode) == relaxed
    z = solve_independently(P, q, A, lb, ub)[:4]
    np.testing.assert_allclose(res.fx, z * F_N, atol=0.05)


def test_interior_solution_solves_the_normal_equations_or_reports_a_bound_hit():
    rng = np.random.default_rng(3)
    for k in range(200):
        p = np.concatenate([rng.uniform(1e-4, 2.0, 4), rng.uniform(0.0, 100.0, 2)])
        if k % 10 == 0:
            p[5] = 0.0                      # no yaw-moment weight at SI = 0 in mode I weights
        A = np.zeros((8, 6))
        A[6:, :4] = rng.uniform(-1.5, 1.5, (2, 4))
        lb = np.zeros(8)
        lb[6:] = rng.uniform(-1.0, 1.0, 2)
        ub = np.full(8, INF)
        G_w = A[6:, :4].T * p[4:]
        expected = np.linalg.solve(np.diag(p[:4]) + G_w @ A[6:, :4], G_w @ lb[6:])
        ub[:4] = np.abs(expected) + 1e-3
        np.testing.assert_allclose(_interior_solution(p.tolist(), A, lb, ub), expected,
                                   rtol=1e-9, atol=1e-12)
        ub[int(np.argmax(np.abs(expected)))] = 0.999 * np.abs(expected).max()
        assert _interior_solution(p.tolist(), A, lb, ub) is None


def test_infeasible_force_equality_keeps_the_yaw_moment(allocator):
    res = allocator.step(600.0, 30000.0, make_state(r=r_for_si(0.05)))
    assert res.mode == 1 and res.equality_relaxed and res.solved
    assert abs(res.mz_achieved - 600.0) <= 1e-6
    assert res.fx_achieved < 30000.0
    np.testing.assert_allclose(np.abs(res.fx).max(), res.fx_bound.max())


def test_failed_wheel_gets_zero_torque_and_the_others_make_the_yaw_moment(allocator):
    failed = np.array([True, False, False, False])
    res = allocator.step(1200.0, 800.0, make_state(r=r_for_si(0.05), delta=0.02), failed)
    assert res.torque[0] == 0.0 and res.fx_bound[0] == 0.0
    assert res.mode == 1 and not res.equality_relaxed
    assert abs(res.mz_achieved - 1200.0) <= 1e-6 and abs(res.fx_achieved - 800.0) <= 1e-6


def test_failed_wheel_beyond_reach_others_give_what_their_bounds_allow(allocator):
    failed = np.array([False, True, False, False])
    state = make_state(r=r_for_si(0.05))
    res = allocator.step(-8000.0, 0.0, state, failed)
    assert res.torque[1] == 0.0 and res.equality_relaxed
    # Largest clockwise moment of the three others within their bounds (LP).
    a_fx, a_mz = force_rows(state.delta_f, VEHICLE.wheel_positions())
    bounds = [(-b, b) for b in res.fx_bound]
    lp = linprog(a_mz, bounds=bounds)
    assert lp.status == 0 and lp.fun > -8000.0
    assert res.mz_achieved <= 0.95 * lp.fun < 0.0


def test_lateral_force_beyond_friction_gives_zero_bound_and_mode_3(allocator):
    # 15 deg sideslip on ice, rear camber thrust adding to the rear slip force: every slip
    # angle far past the peak, rear |F_y| beyond mu F_z.
    state = make_state(vx=15.0, beta=0.26, r=0.3, ay=2.0, mu=0.2, gamma_r=0.08)
    res = allocator.step(500.0, 500.0, state)
    assert np.all(np.abs(res.fy) >= 0.95 * 0.2 * res.fz)
    assert res.mode == 3 and res.saturated.all()
    assert np.all(np.abs(res.fy[2:]) > 0.2 * res.fz[2:])
    np.testing.assert_array_equal(res.fx_bound[2:], 0.0)
    np.testing.assert_array_equal(res.fx[2:], 0.0)
    assert np.all(res.fx_bound[:2] > 0.0) and np.all(np.abs(res.fx) <= res.fx_bound)


def test_zero_yaw_moment_demand_gives_a_yaw_neutral_symmetric_drive(allocator):
    res = allocator.step(0.0, 2000.0, make_state(vx=20.0))
    assert res.mode == 1
    assert abs(res.mz_achieved) <= 1e-6 and abs(res.fx_achieved - 2000.0) <= 1e-6
    np.testing.assert_allclose(res.fx[0], res.fx[1], rtol=1e-9)
    np.testing.assert_allclose(res.fx[2], res.fx[3], rtol=1e-9)


def test_yaw_moment_uses_track_and_steered_front_forces(allocator):
    delta = 0.25
    res = allocator.step(1000.0, 1000.0, make_state(vx=10.0, delta=delta))
    pos = VEHICLE.wheel_positions()
    steer = np.array([delta, delta, 0.0, 0.0])
    f_bx, f_by = res.fx * np.cos(steer), res.fx * np.sin(steer)
    assert res.mz_achieved == pytest.approx(pos[:, 0] @ f_by - pos[:, 1] @ f_bx, abs=1e-9)
    assert res.fx_achieved == pytest.approx(f_bx.sum(), abs=1e-9)


def test_non_finite_input_returns_the_zero_fallback(allocator):
    res = allocator.step(float('nan'), 100.0, make_state())
    assert res.fallback and not res.solved and res.status == 'invalid input'
    np.testing.assert_array_equal(res.torque, 0.0)


@pytest.mark.parametrize('solver', SOLVERS)
def test_solver_failure_falls_back_to_the_clipped_equal_split(solver):
    osqp = dataclasses.replace(PARAMS.osqp, max_iter=1, polishing=False)
    daqp = dataclasses.replace(PARAMS.daqp, iter_limit=1)
    allocator = Allocator(dataclasses.replace(PARAMS, solver=solver, osqp=osqp, daqp=daqp),
                          VEHICLE)
    res = allocator.step(2000.0, 40000.0, make_state(r=r_for_si(0.5)))
    assert res.fallback and not res.solved
    np.testing.assert_allclose(res.fx, res.fx_bound)   # 10 kN per wheel, clipped


@pytest.mark.parametrize('solver', SOLVERS)
def test_repeated_sequences_give_identical_results(solver):
    rng = np.random.default_rng(3)
    cases = [random_case(rng) for _ in range(50)]
    runs = []
    for _ in range(2):
        allocator = Allocator(dataclasses.replace(PARAMS, solver=solver), VEHICLE)
        runs.append(np.array([allocator.step(*case).fx for case in cases]))
    np.testing.assert_array_equal(runs[0], runs[1])


def test_feasibility_check_matches_a_linear_program():
    rng = np.random.default_rng(8)
    for _ in range(200):
        G_eq = rng.normal(size=(2, 4))
        ub = rng.uniform(0.0, 1.0, 4) * (rng.random(4) > 0.2)
        b = rng.normal(0.0, 1.5, 2)
        lp = linprog(np.zeros(4), A_eq=G_eq, b_eq=b, bounds=list(zip(-ub, ub)))
        assert equalities_feasible(G_eq, b, -ub, ub) == (lp.status == 0)


def test_without_torque_vectoring_the_drive_force_is_split_equally():
    vehicle = load_vehicle()
    plain = Allocator(load_allocator_params(), vehicle, torque_vectoring=False)
    res = plain.step(800.0, 1200.0, make_state(r=r_for_si(0.5), delta=0.0))
    np.testing.assert_allclose(res.fx, np.full(4, 300.0), rtol=1e-12)
    np.testing.assert_allclose(res.mz_achieved, 0.0, atol=1e-9)
    assert res.mode == 3 and not res.fallback
