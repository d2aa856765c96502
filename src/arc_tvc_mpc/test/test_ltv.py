"""The LTV prediction: eq. 9 axle forces, per-step discretization and condensing."""

import dataclasses
import math

import numpy as np
import pytest

from arc_tvc_allocator.core.params import load_allocator_params
from arc_tvc_allocator.core.tire_estimate import TireEstimator
from arc_tvc_core.configs import CONFIGS
from arc_tvc_core.measurement import Measurement
from arc_tvc_core.path import dlc_path
from arc_tvc_mpc.core import ltv
from arc_tvc_mpc.core.model import continuous_model, discretize
from arc_tvc_mpc.core.mpc import LinearMpc
from arc_tvc_tools.linear_sim import LinearBicycle


@pytest.fixture(scope='module')
def ltv_params(params):
    return dataclasses.replace(params, prediction='ltv')


def test_the_mpc_and_the_allocator_see_one_tire(params):
    assert params.tire_slope.__dict__ | {'source': ''} == (
        load_allocator_params().tire_slope.__dict__ | {'source': ''})


def test_axle_force_is_the_allocators_eq9_at_static_load_and_linear_at_small_slip(params,
                                                                                  vehicle):
    fit = params.tire_slope
    estimator = TireEstimator(vehicle, load_allocator_params().tire_slope, 1.0)
    fz = vehicle.static_loads()
    alpha = np.linspace(-0.3, 0.3, 61)
    for mu in (0.85, 0.5):
        F_f, _ = ltv.axle_force(alpha, mu, vehicle.C_f, fit.front_num, fit.front_den, fit.x_max)
        F_r, _ = ltv.axle_force(alpha, mu, vehicle.C_r, fit.rear_num, fit.rear_den, fit.x_max)
        for a, ff, fr in zip(alpha, F_f, F_r):
            wheels = estimator.lateral_forces(np.full(4, a), fz, mu)
            assert ff == pytest.approx(wheels[0] + wheels[1], rel=1e-12, abs=1e-9)
            assert fr == pytest.approx(wheels[2] + wheels[3], rel=1e-12, abs=1e-9)
    small = np.array([-1e-6, 1e-6])
    F, C_t = ltv.axle_force(small, 0.85, vehicle.C_f, fit.front_num, fit.front_den, fit.x_max)
    np.testing.assert_allclose(F, -vehicle.C_f * small, rtol=1e-4)
    np.testing.assert_allclose(C_t, vehicle.C_f, rtol=1e-4)


def test_tangent_stiffness_is_the_slope_of_the_force_floored_at_zero(params, vehicle):
    fit = params.tire_slope
    alpha = np.linspace(-0.35, 0.35, 141) + 1e-4
    h = 1e-7
    F, C_t = ltv.axle_force(alpha, 0.85, vehicle.C_r, fit.rear_num, fit.rear_den, fit.x_max)
    Fp, _ = ltv.axle_force(alpha + h, 0.85, vehicle.C_r, fit.rear_num, fit.rear_den, fit.x_max)
    Fm, _ = ltv.axle_force(alpha - h, 0.85, vehicle.C_r, fit.rear_num, fit.rear_den, fit.x_max)
    slope = -(Fp - Fm) / (2 * h)
    np.testing.assert_allclose(C_t, np.maximum(slope, 0.0), atol=1e-3 * vehicle.C_r)
    assert np.all(C_t[np.abs(alpha) > fit.x_max * 0.85] == 0.0)    # the held plateau


def test_per_step_discretization_is_the_exact_zero_order_hold(vehicle):
    rng = np.random.default_rng(1)
    veh = ltv.vehicle_vector(vehicle)
    A, G = np.empty((4, 4)), np.empty((4, 5))
    Phi, Gam = np.empty((4, 4)), np.empty((4, 5))
    for u in (3.0, 16.7, 38.9, 60.0):
        for _ in range(5):
            ltv.continuous(veh, u, vehicle.C_f * rng.uniform(0.0, 1.0),
                           vehicle.C_r * rng.uniform(0.0, 1.0), rng.normal(0, 3e3),
                           rng.normal(0, 3e3), A, G)
            ltv.zoh(A, G, 0.02, Phi, Gam)
            A_d, G_d = discretize(A, G, 0.02)
            np.testing.assert_allclose(Phi, A_d, rtol=0, atol=1e-6 * np.abs(A_d).max())
            np.testing.assert_allclose(Gam, G_d, rtol=0, atol=1e-6 * np.abs(G_d).max())


def test_ltv_prediction_equals_rolling_its_own_steps_and_the_linear_model_at_small_slip(
        params, vehicle):
    # The condensed prediction is the per-step affine model rolled out; with every slip on the
    # linear part of eq. 9 it is the Table 1 model of the linear MPC.
    rng = np.random.default_rng(2)
    mpc = LinearMpc(dataclasses.replace(params, prediction='ltv', ltv_stride=3), vehicle,
                    'afs_tvc_ac', dlc_path(speed=30.0))
    Np, nz = params.Np, mpc._nz
    xb = np.column_stack([rng.normal(0, 0.3, Np), rng.normal(0, 0.05, Np),
                          rng.normal(0, 0.05, Np), rng.normal(0, 0.3, Np)])
    ub = np.column_stack([rng.normal(0, 0.06, Np), rng.normal(0, 0.05, Np),
                          rng.normal(0, 2e3, Np)])
    x0, u_prev, kappa = xb[0], ub[0], rng.normal(0, 0.01, Np)
    fit = params.tire_slope
    args = (x0, u_prev, kappa, 30.0, ltv.vehicle_vector(vehicle), 0.85, 0.85,
            *(np.array(c, dtype=float) for c in (fit.front_num, fit.front_den, fit.rear_num,
                                                  fit.rear_den)),
            fit.x_max, params.Ts, np.arange(3, dtype=np.int64), mpc._U_in)
    Phi, Gam, free, S = ltv.predict(xb, ub, *args, 3)
    z = rng.normal(size=nz)
    u_plan = u_prev + np.einsum('iuz,z->iu', mpc._U_in, z)
    x = x0.copy()
    for i in range(Np):
        x = Phi[i] @ x + Gam[i, :, :3] @ u_plan[i] + Gam[i, :, 3] * kappa[i] + Gam[i, :, 4]
        np.testing.assert_allclose(free[:, i] + S[:, i] @ z, x, rtol=1e-9, atol=1e-9)
    # Tiny slips everywhere: the linear tire, no drift, the linear model's matrices.
    Phi, Gam, _, _ = ltv.predict(xb * 1e-6, ub * 1e-6, *args, 1)
    lin = mpc._linearize(30.0)
    np.testing.assert_allclose(Phi[7], lin.A_d, atol=1e-6)
    np.testing.assert_allclose(Gam[7, :, :3], lin.B_d, atol=1e-6 * np.abs(lin.B_d).max())
    np.testing.assert_allclose(Gam[7, :, 4], 0.0, atol=1e-6)


@pytest.mark.parametrize('config', CONFIGS)
def test_ltv_closed_loop_on_the_linear_model_follows_the_dlc_at_60_kmh(ltv_params, vehicle,
                                                                       config):
    # At 60 km/h on mu 1 the slips stay small: eq. 9 is the linear tire there, and the MPC
    # tracks its own linear model as the linear MPC does.
    speed = 60.0 / 3.6
    mpc = LinearMpc(ltv_params, vehicle, config, dlc_path(speed=speed))
    sim = LinearBicycle(vehicle, speed, x=-10.0, mu=1.0)
    errors = []
    for _ in range(int(260.0 / (speed * ltv_params.Ts))):
        res = mpc.step(sim.state())
        assert res.solved, res.status
        errors.append(res.e_y)
        sim.advance(np.array([res.delta_f, res.gamma_r, res.delta_mz]), ltv_params.Ts)
    errors = np.array(errors)
    assert math.sqrt(np.mean(errors ** 2)) < 0.05
    assert np.abs(errors).max() < 0.15


def test_ltv_runs_are_deterministic_and_reset_restarts_them(ltv_params, vehicle):
    path = dlc_path(speed=30.0)

    def run(mpc):
        out = []
        for k in range(60):
            res = mpc.step(Measurement(t=0.02 * k, x=20.0 + 0.6 * k, y=0.2, psi=0.01, vx=30.0,
                                       vy=0.1, r=0.02, ax=0.0, ay=0.6, omega=np.full(4, 92.0),
                                       delta_f=0.0, gamma_r=0.0, mu_estimate=0.85))
            out.append((res.delta_f, res.gamma_r, res.delta_mz))
        return np.array(out)

    mpc = LinearMpc(ltv_params, vehicle, 'afs_tvc_ac', path)
    first = run(mpc)
    mpc.reset()
    np.testing.assert_array_equal(run(mpc), first)
    np.testing.assert_array_equal(run(LinearMpc(ltv_params, vehicle, 'afs_tvc_ac', path)),
                                  first)


def _measured(t, beta, r, delta, gamma, ay, u=30.0):
    return Measurement(t=t, x=20.0, y=0.0, psi=0.0, vx=u, vy=u * math.tan(beta), r=r, ax=0.0,
                       ay=ay, omega=np.full(4, 92.0), delta_f=delta, gamma_r=gamma,
                       mu_estimate=0.85)


def test_disturbance_is_the_force_and_moment_the_eq9_model_misses(ltv_params, vehicle):
    # A car whose lateral acceleration and yaw acceleration exceed what eq. 9 gives at its
    # measured slips by a known side force and yaw moment: the estimate is those two, and a
    # measurement that is not one period after the last keeps the yaw moment.
    p, v = ltv_params, vehicle
    fit = p.tire_slope
    u, beta, r, delta, gamma = 30.0, -0.02, 0.3, 0.05, 0.01
    dF, dM = -1234.0, 567.0
    F_f, _ = ltv.axle_force(np.array(beta + v.a * r / u - delta), 0.85 * p.front_capacity,
                            v.C_f, fit.front_num, fit.front_den, fit.x_max)
    F_r, _ = ltv.axle_force(np.array(beta - v.b * r / u), 0.85, v.C_r, fit.rear_num,
                            fit.rear_den, fit.x_max)
    F_g = v.camber_force_gain * gamma
    ay = (float(F_f) + float(F_r) + F_g + dF) / v.m
    r_dot = (v.a * float(F_f) - v.b * float(F_r) - v.b * F_g + dM) / v.I_z
    mpc = LinearMpc(p, v, 'afs_ac', dlc_path(speed=u))
    mpc.disturbance(_measured(1.0, beta, r - r_dot * p.Ts, delta, gamma, ay))
    d = mpc.disturbance(_measured(1.0 + p.Ts, beta, r, delta, gamma, ay))
    np.testing.assert_allclose(d, [dF, dM], rtol=1e-9, atol=1e-6)
    # Two periods later, yaw rate unchanged (differenced it would give r' = 0), 1 m/s^2 more.
    d = mpc.disturbance(_measured(1.0 + 3 * p.Ts, beta, r, delta, gamma, ay + 1.0))
    np.testing.assert_allclose(d, [dF + v.m, dM], rtol=1e-9, atol=1e-6)


def test_a_constant_disturbance_moves_the_prediction_as_rolling_the_model_with_it(ltv_params,
                                                                                  vehicle):
    # roll_drift from zero is the response of the per-step model to a constant input, and
    # the side force enters as a force at the CG: its yaw-moment part is zero.
    rng = np.random.default_rng(5)
    mpc = LinearMpc(ltv_params, vehicle, 'afs', dlc_path(speed=30.0))
    Np = ltv_params.Np
    Phi = np.ascontiguousarray(np.eye(4) + rng.normal(0, 0.01, (Np, 4, 4)))
    g = np.ascontiguousarray(rng.normal(size=(Np, 4)))
    x, out = np.zeros(4), []
    for i in range(Np):
        x = Phi[i] @ x + g[i]
        out.append(x)
    np.testing.assert_allclose(ltv.roll_drift(Phi, g), np.array(out).T, rtol=1e-12)
    # Straight ahead the model is Table 1's: the response to 1 kN at the CG and 500 N*m is
    # the exact zero-order hold of beta' = F / (m u), r' = M / I_z on it.
    mpc.reset()
    res = mpc.step(_measured(0.0, 0.0, 0.0, 0.0, 0.0, 0.0))
    assert res.solved
    resp = mpc._disturbance_response(mpc._lin, np.array([1000.0, 500.0]))
    A, _, _ = continuous_model(vehicle, 30.0)
    g = np.array([0.0, 0.0, 1000.0 / (vehicle.m * 30.0), 500.0 / vehicle.I_z])
    A_d, G_d = discretize(A, g[:, None], ltv_params.Ts)
    x = np.zeros(4)
    for i in range(Np):
        x = A_d @ x + G_d[:, 0]
        np.testing.assert_allclose(resp[:, i], x, rtol=1e-5, atol=1e-9 * np.abs(x).max())


def test_with_the_measured_disturbance_the_closed_loop_on_the_linear_model_still_tracks(
        ltv_params, vehicle):
    # On its own linear model the estimate is only the gap between eq. 9 and Table 1's linear
    # tire at these small slips: it stays a small fraction of the lateral force and the loop
    # follows the 60 km/h DLC as without it.
    speed = 60.0 / 3.6
    params = dataclasses.replace(ltv_params, disturbance='measured')
    mpc = LinearMpc(params, vehicle, 'afs_tvc_ac', dlc_path(speed=speed))
    sim = LinearBicycle(vehicle, speed, x=-10.0, mu=1.0)
    errors, d_F, f_y = [], [], []
    for _ in range(int(260.0 / (speed * params.Ts))):
        state = sim.state()
        res = mpc.step(state)
        assert res.solved, res.status
        errors.append(res.e_y)
        d_F.append(mpc._d[0])
        f_y.append(vehicle.m * state.ay)
        sim.advance(np.array([res.delta_f, res.gamma_r, res.delta_mz]), params.Ts)
    errors = np.array(errors)
    assert math.sqrt(np.mean(errors ** 2)) < 0.05
    assert np.abs(errors).max() < 0.15
    assert np.abs(d_F).max() < 0.05 * np.abs(f_y).max()
