"""Eq. 10 wheel loads: static equilibrium and the plant's loads in steady cornering."""

import numpy as np

from arc_tvc_allocator.core.loads import WheelLoadModel
from arc_tvc_core.vehicle import G, load_vehicle

VEHICLE = load_vehicle()
MODEL = WheelLoadModel(VEHICLE)


def test_zero_acceleration_gives_static_loads():
    np.testing.assert_allclose(MODEL.loads(0.0, 0.0), VEHICLE.static_loads())


def test_loads_balance_force_and_moments_of_the_inertial_force():
    rng = np.random.default_rng(10)
    positions = VEHICLE.wheel_positions()
    m, h = VEHICLE.m, VEHICLE.h_cg
    model = WheelLoadModel(VEHICLE)
    for ax, ay in rng.uniform([-4.0, -6.0], [4.0, 6.0], size=(50, 2)):
        fz = model.loads(ax, ay)
        assert np.all(fz > 0.0)   # no wheel lifts in this range
        np.testing.assert_allclose(fz.sum(), m * G, rtol=1e-12)
        # Moments about the CG of the loads equal those of the ground forces m*a at depth h.
        np.testing.assert_allclose(positions[:, 0] @ fz, -m * ax * h, atol=1e-8)
        np.testing.assert_allclose(positions[:, 1] @ fz, -m * ay * h, atol=1e-8)


def test_left_turn_and_acceleration_load_the_right_and_rear_wheels():
    fz0 = VEHICLE.static_loads()
    dfz = MODEL.loads(2.0, 3.0) - fz0
    assert dfz[1] > dfz[0] and dfz[3] > dfz[2]
    assert dfz[2] + dfz[3] > 0.0 > dfz[0] + dfz[1]


def test_lifted_wheel_carries_zero_not_negative_load():
    fz = MODEL.loads(0.0, 2.0 * G)
    assert fz[0] == 0.0 and fz[2] == 0.0
    assert np.all(fz[[1, 3]] > 0.0)
