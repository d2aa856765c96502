"""Eq. 9 lateral-force estimate: geometry, signs and the linear limit (the fit: tests/)."""

import math

import numpy as np
import pytest

from arc_tvc_allocator.core.params import load_allocator_params
from arc_tvc_allocator.core.tire_estimate import TireEstimator, slope_correction
from arc_tvc_core.vehicle import load_vehicle

VEHICLE = load_vehicle()
PARAMS = load_allocator_params()
FIT = PARAMS.tire_slope


@pytest.fixture
def estimator():
    return TireEstimator(VEHICLE, FIT, PARAMS.v_min)


def test_slip_angles_follow_the_contact_point_velocities(estimator):
    vx, vy, r, delta = 25.0, 0.4, 0.2, 0.05
    alpha = estimator.slip_angles(vx, vy, r, delta)
    for i, (x, y) in enumerate(VEHICLE.wheel_positions()):
        steer = delta if i < 2 else 0.0
        np.testing.assert_allclose(alpha[i], math.atan((vy + r * x) / (vx - r * y)) - steer)


def test_left_steer_gives_leftward_front_force_iso(estimator):
    alpha = estimator.slip_angles(20.0, 0.0, 0.0, 0.02)
    fy = estimator.lateral_forces(alpha, VEHICLE.static_loads(), 1.0)
    assert alpha[0] < 0.0 and fy[0] > 0.0 and fy[1] > 0.0
    np.testing.assert_array_equal(fy[2:], 0.0)


def test_small_slip_limit_is_the_table_1_axle_stiffness(estimator):
    alpha = np.full(4, 1e-5)
    fy = estimator.lateral_forces(alpha, VEHICLE.static_loads(), 1.0)
    np.testing.assert_allclose(fy[:2].sum(), -VEHICLE.C_f * 1e-5, rtol=1e-4)
    np.testing.assert_allclose(fy[2:].sum(), -VEHICLE.C_r * 1e-5, rtol=1e-4)


def test_camber_thrust_uses_the_signed_iso_gain(estimator):
    fy = estimator.lateral_forces(np.zeros(4), VEHICLE.static_loads(), 1.0, gamma_r=0.05)
    np.testing.assert_allclose(fy[2:].sum(), VEHICLE.camber_force_gain * 0.05)
    assert fy[2] < 0.0


def test_slope_correction_is_one_at_zero_and_even_in_alpha(estimator):
    np.testing.assert_allclose(slope_correction(np.zeros(3), FIT.front_num, FIT.front_den), 1.0)
    fz = VEHICLE.static_loads()
    alpha = np.array([0.1, 0.05, -0.2, 0.3])
    np.testing.assert_allclose(estimator.lateral_forces(-alpha, fz, 0.8),
                               -estimator.lateral_forces(alpha, fz, 0.8))


def test_force_is_held_beyond_the_fitted_range(estimator):
    fz = VEHICLE.static_loads()
    at_end = estimator.lateral_forces(np.full(4, FIT.x_max * 0.6), fz, 0.6)
    beyond = estimator.lateral_forces(np.full(4, 1.2), fz, 0.6)
    np.testing.assert_allclose(beyond, at_end, rtol=1e-12)
    assert np.all(np.abs(at_end) > 0.9 * 0.6 * fz)
