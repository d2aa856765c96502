"""The allocator's estimators (eq. 9 lateral forces, eq. 10 loads) against the plant itself.

Cross-package: the controllers' packages never import the simulator, so these live here.
"""

import math

import numpy as np
import pytest

from arc_tvc_allocator.core.loads import WheelLoadModel
from arc_tvc_allocator.core.params import load_allocator_params
from arc_tvc_allocator.core.tire_estimate import TireEstimator
from arc_tvc_core.vehicle import G, load_vehicle
from arc_tvc_plant.core.params import load_plant_params
from arc_tvc_plant.core.plant import Plant
from arc_tvc_plant.core.tire import load_tire, tire_forces

VEHICLE = load_vehicle()
PARAMS = load_allocator_params()
FIT = PARAMS.tire_slope


@pytest.fixture
def estimator():
    return TireEstimator(VEHICLE, FIT, PARAMS.v_min)


@pytest.mark.parametrize('axle, mu', [('front', 1.0), ('rear', 1.0), ('front', 0.5),
                                      ('rear', 0.5)])
def test_fit_error_against_the_plant_tire_is_within_4_percent_up_to_the_peak(
        estimator, axle, mu):
    """The paper's claim for eq. 9 (<= 4 % up to ~1 g), on the shipped coefficients."""
    wheel = 0 if axle == 'front' else 2
    fz = VEHICLE.static_loads()[wheel]
    alpha = np.linspace(math.radians(0.25), FIT.x_max * mu, 200)
    _, fy_plant = tire_forces(load_tire(axle=axle), fz, 0.0, alpha, 0.0, mu)
    loads = np.full(4, fz)
    fy_est = np.array([estimator.lateral_forces(np.full(4, a), loads, mu)[wheel]
                       for a in alpha])
    upto_peak = np.arange(alpha.size) <= np.argmax(np.abs(fy_plant))
    rel = np.abs(fy_est - fy_plant)[upto_peak] / np.abs(fy_plant[upto_peak])
    assert rel.max() <= 0.04


@pytest.mark.parametrize('delta', [0.02, 0.04])
def test_loads_match_the_plant_in_steady_cornering(delta):
    """Steady circle at 20 m/s: eq. 10 from the measured accelerations vs the plant's loads.

    The plant's roll model adds the sprung mass's gravity moment m_s g h_s sin(phi), which
    eq. 10 (no roll angle) leaves out; on one axle at most it shifts a wheel's load by
    m_s g h_s sin(phi) / T. Everything else (sum, pitch transfer) must agree.
    """
    params = load_plant_params()
    plant = Plant(params, mu=1.0)
    plant.reset(20.0)
    torque = np.zeros(4)
    for k in range(4000):
        if k % 10 == 0:   # speed hold: equal torques, proportional to the speed error
            torque = np.full(4, 40.0 + 150.0 * (20.0 - plant.measure().vx))
        plant.step(np.concatenate(([delta, 0.0], torque)))
    meas, truth = plant.measure(), plant.truth()
    fz = WheelLoadModel(VEHICLE).loads(meas.ax, meas.ay)
    assert meas.ay > 2.0
    x = VEHICLE.wheel_positions()[:, 0]
    np.testing.assert_allclose(fz.sum(), truth.fz.sum(), rtol=1e-9)
    np.testing.assert_allclose(x @ fz, x @ truth.fz, atol=1.0)
    roll_gravity = VEHICLE.m_sprung * G * params.h_s * abs(np.sin(truth.roll)) / VEHICLE.track
    np.testing.assert_array_less(np.abs(fz - truth.fz), roll_gravity)
