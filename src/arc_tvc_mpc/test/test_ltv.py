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
from arc_tvc_mpc.core.model import discretize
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
