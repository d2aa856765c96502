"""Faults in the plant: a failed motor gives no torque, stuck camber holds, friction per wheel."""

import math

import numpy as np
import pytest

from arc_tvc_core.faults import CamberStuck, Faults, MotorFailure, MuStep, SplitMu
from arc_tvc_plant.core.params import load_plant_params
from arc_tvc_plant.core.plant import Plant
from arc_tvc_plant.core.road import RoadFriction
from arc_tvc_plant.core.tire import tire_forces

DRIVE = np.array([0.0, 0.0, 80.0, 80.0, 80.0, 80.0])


@pytest.fixture(scope='module')
def params():
    return load_plant_params()


def test_a_failed_motor_gives_exactly_zero_torque_from_its_time_on(params):
    plant = Plant(params, mu=0.85)
    plant.reset(20.0)
    plant.set_faults(Faults(motor_failures=(MotorFailure('rl', 0.05),)))
    torques = []
    for _ in range(200):
        plant.step(DRIVE)
        torques.append((plant.t, plant.truth().torque))
    before = np.array([tq for t, tq in torques if t < 0.05 - 1e-9])
    after = np.array([tq for t, tq in torques if t >= 0.05 - 1e-9])
    assert np.all(before[-1] > 10.0)            # the motor lag had built torque up
    assert np.all(after[:, 2] == 0.0)
    assert np.all(after[-1, [0, 1, 3]] > 50.0)
    np.testing.assert_array_equal(plant.failed_motors, [False, False, True, False])


def test_a_stuck_camber_actuator_holds_its_angle_whatever_the_command(params):
    plant = Plant(params, mu=0.85)
    plant.reset(20.0)
    plant.set_faults(Faults(camber_stuck=CamberStuck(0.1)))
    u = np.zeros(6)
    angles = []
    for k in range(300):
        u[1] = 0.05 * math.sin(k * 1e-3 * 20.0)    # a command that keeps moving
        plant.step(u)
        angles.append((plant.t, plant.measure().gamma_r))
    held = plant.camber_hold
    assert held is not None and abs(held) > 1e-3
    after = np.array([g for t, g in angles if t >= 0.1 - 1e-9])
    assert len(after) == 201 and np.all(after == held)


def test_reset_restarts_the_fault_schedule(params):
    plant = Plant(params, mu=0.85)
    plant.set_faults(Faults(motor_failures=(MotorFailure('fl', 0.01),),
                            camber_stuck=CamberStuck(0.01)))
    plant.reset(20.0)
    for _ in range(20):
        plant.step(DRIVE)
    assert plant.failed_motors[0] and plant.camber_hold is not None
    plant.reset(20.0)
    assert not plant.failed_motors.any() and plant.camber_hold is None
    plant.step(DRIVE)
    assert plant.truth().torque[0] > 0.0


def test_friction_follows_each_contact_point_over_a_step_and_a_split_line(params):
    v = params.vehicle
    faults = Faults(mu_step=MuStep(x=100.0, mu=0.4),
                    split_mu=SplitMu(x=(200.0, 300.0), mu_left=0.9, mu_right=0.2))
    line_x = np.array([150.0, 350.0])
    road = RoadFriction(0.85, faults, line_x, np.array([1.0, 1.0]))
    plant = Plant(params, mu=0.85)
    plant.set_road(road)
    # Front axle past the step, rear axle not yet.
    plant.reset(20.0, x0=100.0 - v.a / 2.0)
    np.testing.assert_array_equal(plant.mu, [0.4, 0.4, 0.85, 0.85])
    # Inside the split section on the line Y = 1: left wheels above it, right wheels below.
    plant.reset(20.0, x0=250.0, y0=1.0)
    np.testing.assert_array_equal(plant.mu, [0.9, 0.2, 0.9, 0.2])
    # Heading 90 deg left: the left wheels are behind (-x), the right ones ahead; all sit at
    # Y = 1 + a or 1 - b, so the front pair is left of the line and the rear pair right.
    plant.reset(20.0, x0=250.0, y0=1.0, psi0=math.pi / 2)
    np.testing.assert_array_equal(plant.mu, [0.9, 0.9, 0.2, 0.2])
    # Past the section the step's friction holds again.
    plant.reset(20.0, x0=310.0, y0=1.0)
    np.testing.assert_array_equal(plant.mu, [0.4, 0.4, 0.4, 0.4])


def test_per_wheel_friction_reaches_the_magic_formula_of_each_tire(params):
    faults = Faults(split_mu=SplitMu(x=(0.0, 400.0), mu_left=0.85, mu_right=0.3))
    plant = Plant(params, mu=0.85)
    plant.set_road(RoadFriction(0.85, faults, np.array([-10.0, 410.0]), np.zeros(2)))
    plant.reset(20.0, x0=50.0)
    for _ in range(400):                         # a left turn: slip angles on every wheel
        plant.step(np.array([0.04, 0.0, 0.0, 0.0, 0.0, 0.0]))
    truth, mu = plant.truth(), plant.mu
    np.testing.assert_array_equal(mu, [0.85, 0.3, 0.85, 0.3])
    for i, tire in enumerate((params.tire_front, params.tire_front, params.tire_rear,
                              params.tire_rear)):
        args = (truth.fz[i], truth.kappa[i], truth.alpha[i], truth.camber[i])
        fx, fy = tire_forces(tire, *args, mu[i])
        np.testing.assert_allclose([truth.fx[i], truth.fy[i]], [fx, fy], rtol=1e-12, atol=1e-9)
        if mu[i] < 0.85:                         # the same slip on the high-mu road: more force
            assert abs(tire_forces(tire, *args, 0.85)[1]) > 1.2 * abs(fy)


def test_a_split_section_needs_a_forward_split_line_over_it():
    faults = Faults(split_mu=SplitMu(x=(0.0, 100.0), mu_left=0.85, mu_right=0.3))
    with pytest.raises(ValueError, match='split line'):
        RoadFriction(0.85, faults)
    with pytest.raises(ValueError, match='X increasing'):
        RoadFriction(0.85, faults, np.array([0.0, 50.0]), np.zeros(2))
    with pytest.raises(ValueError, match='X increasing'):
        RoadFriction(0.85, faults, np.array([100.0, 0.0]), np.zeros(2))
