"""Road grade, bank and wind against closed-form steady states; strict loading."""

import math

import numpy as np
import pytest
import yaml

from arc_tvc_core.config import ConfigError
from arc_tvc_core.vehicle import G
from arc_tvc_plant.core import dynamics as dyn
from arc_tvc_plant.core.environment import (
    Environment,
    EnvironmentUpdates,
    RoadProfile,
    environment_from_mapping,
    environment_from_text,
    environment_update,
)
from arc_tvc_plant.core.params import load_plant_params
from arc_tvc_plant.core.plant import Plant

SPEED = 20.0


@pytest.fixture(scope='module')
def params():
    return load_plant_params()


def _hold(params, environment, seconds=8.0, psi0=0.0, hold_yaw=False):
    """Hold SPEED with a PI controller on the four motors (and r = 0 by steering, if asked)."""
    plant = Plant(params, mu=0.85)
    plant.set_environment(environment)
    plant.reset(SPEED, psi0=psi0)
    speed_int = yaw_int = 0.0
    u = np.zeros(6)
    for _ in range(round(seconds / plant.dt)):
        m = plant.measure()
        speed_int += (SPEED - m.vx) * plant.dt
        drive = 300.0 * (SPEED - m.vx) + 600.0 * speed_int
        yaw_int -= m.r * plant.dt
        u[:] = (-0.5 * m.r + 2.0 * yaw_int if hold_yaw else 0.0, 0.0, drive, drive, drive, drive)
        plant.step(u)
    return plant


def _drive_force(plant):
    """Total drive force at the wheels [N]: sum of motor torques / r_w (steady wheels)."""
    return plant.truth().torque.sum() / plant.params.vehicle.r_w


@pytest.fixture(scope='module')
def level(params):
    return _hold(params, Environment())


def test_holding_speed_uphill_needs_m_g_sin_theta_more_drive_force(params, level):
    theta = 0.06
    plant = _hold(params, Environment(grade=RoadProfile(angle=(theta,))))
    m = params.vehicle.m
    assert plant.measure().vx == pytest.approx(SPEED, abs=1e-3)
    # Rolling resistance follows the normal load m g cos(theta).
    extra = m * G * math.sin(theta) + params.f_rr * m * G * (math.cos(theta) - 1.0)
    assert _drive_force(plant) - _drive_force(level) == pytest.approx(extra, rel=1e-3)
    # The accelerometer reads the grade; the wheels carry the normal component of the weight.
    assert plant.measure().ax == pytest.approx(G * math.sin(theta), rel=1e-3)
    assert plant.truth().fz.sum() == pytest.approx(m * G * math.cos(theta), rel=1e-9)


def test_a_headwind_adds_drag_on_the_air_speed(params, level):
    w = 10.0
    plant = _hold(params, Environment(wind=(-w, 0.0)))   # car drives toward +X
    c = params.chassis
    extra = 0.5 * c.rho_air * c.CdA * ((SPEED + w) ** 2 - SPEED ** 2)
    assert _drive_force(plant) - _drive_force(level) == pytest.approx(extra, rel=1e-3)


def test_wind_and_slopes_are_in_ground_axes(params, level):
    """Heading +Y (psi = 90 deg): a wind toward -Y is a headwind, a +Y-rising bank a climb."""
    c, m = params.chassis, params.vehicle.m
    plant = _hold(params, Environment(wind=(0.0, -10.0)), psi0=math.pi / 2)
    extra = 0.5 * c.rho_air * c.CdA * ((SPEED + 10.0) ** 2 - SPEED ** 2)
    assert _drive_force(plant) - _drive_force(level) == pytest.approx(extra, rel=1e-3)
    phi = 0.04
    plant = _hold(params, Environment(bank=RoadProfile(angle=(phi,))), psi0=math.pi / 2)
    extra = m * G * math.sin(phi) + params.f_rr * m * G * (math.cos(phi) - 1.0)
    assert _drive_force(plant) - _drive_force(level) == pytest.approx(extra, rel=1e-3)


def test_straight_running_on_a_bank_needs_a_side_force_of_m_g_sin_phi(params):
    phi = 0.05   # the +Y (left) side higher: gravity pulls the car to the right
    plant = _hold(params, Environment(bank=RoadProfile(angle=(phi,))), hold_yaw=True)
    m = params.vehicle.m
    meas, truth = plant.measure(), plant.truth()
    assert abs(meas.r) < 1e-6
    fy_body = (math.cos(meas.delta_f) * truth.fy[:2].sum()
               + math.sin(meas.delta_f) * truth.fx[:2].sum() + truth.fy[2:].sum())
    assert fy_body == pytest.approx(m * G * math.sin(phi), rel=1e-3)
    assert meas.delta_f > 0.0   # steered uphill (left)
    assert meas.ay == pytest.approx(G * math.sin(phi), rel=1e-3)
    assert truth.fz.sum() == pytest.approx(m * G * math.cos(phi), rel=1e-9)
    # The side force at the ground loads the low (right) side, as a left turn of that a_y would.
    assert truth.fz[1] > truth.fz[0] and truth.fz[3] > truth.fz[2]


def test_grade_and_bank_are_read_under_the_cg_along_ground_x(params):
    """At reset (no slip, no drive), dv_x/dt = g_x - (drag + rolling resistance) / m exactly."""
    env = Environment(grade=RoadProfile(x=(10.0, 30.0, 60.0), angle=(0.0, 0.08, -0.04)),
                      bank=RoadProfile(x=(0.0, 100.0), angle=(0.0, 0.1)))
    plant = Plant(params)
    plant.set_environment(env)
    c, m = params.chassis, params.vehicle.m
    for x0 in (0.0, 20.0, 45.0, 80.0):
        plant.reset(SPEED, x0=x0)
        theta = float(np.interp(x0, (10.0, 30.0, 60.0), (0.0, 0.08, -0.04)))
        phi = float(np.interp(x0, (0.0, 100.0), (0.0, 0.1)))
        p, q = math.tan(theta), math.tan(phi)
        g_x = -G * p / math.sqrt(1.0 + p * p)
        g_n = G / math.sqrt(1.0 + p * p + q * q)
        dvx = dyn.f(0.0, plant.state, np.zeros(6), params, 0.85, env)[dyn.IX_VX]
        drag = 0.5 * c.rho_air * c.CdA * SPEED ** 2 + params.f_rr * m * g_n
        assert dvx == pytest.approx(g_x - drag / m, rel=1e-9), x0
        assert plant.truth().fz.sum() == pytest.approx(m * g_n, rel=1e-9), x0
        # The plant steps with the same profile value (the derivative changes little in 1 ms).
        plant.step(np.zeros(6))
        assert (plant.state[dyn.IX_VX] - SPEED) / plant.dt == pytest.approx(dvx, rel=1e-3), x0


def test_a_level_road_in_still_air_changes_nothing(params):
    rng = np.random.default_rng(3)
    U = rng.uniform(-1.0, 1.0, (300, 6)) * np.array([0.05, 0.05, 300, 300, 300, 300])
    states = []
    for env in (None, Environment(grade=RoadProfile(x=(0.0, 50.0), angle=(0.0, 0.0)))):
        plant = Plant(params)
        plant.set_environment(env)
        plant.reset(25.0)
        for u in U:
            plant.step(u)
        states.append(plant.state)
    np.testing.assert_array_equal(states[0], states[1])


def test_environment_mapping_round_trips_and_the_text_parameter_reads_it():
    env = Environment(grade=RoadProfile(x=(0.0, 100.0), angle=(0.0, 0.05)),
                      bank=RoadProfile(angle=(-0.02,)), wind=(-5.0, 2.0))
    assert environment_from_mapping(env.to_mapping(), 'test') == env
    assert environment_from_text(yaml.safe_dump(env.to_mapping())) == env
    assert environment_from_text('') == Environment()
    assert env.any and env.varying
    assert not Environment().any


@pytest.mark.parametrize('data, key', [
    ({'grade': {'x': [0.0, 0.0], 'angle': [0.0, 0.1]}}, 'environment.grade.x'),
    ({'grade': {'x': [0.0], 'angle': [0.0, 0.1]}}, 'environment.grade.x'),
    ({'bank': {'angle': [0.5]}}, 'environment.bank.angle'),
    ({'wind': [100.0, 0.0]}, 'environment.wind'),
    ({'wind': [1.0]}, 'environment.wind'),
    ({'grade': 0.05}, 'environment.grade'),
    ({'slope': {'angle': [0.1]}}, 'environment.slope'),
    ({'grade': {'angle': [float('nan')]}}, 'environment.grade.angle[0]'),
])
def test_bad_environment_is_rejected_naming_the_key(data, key):
    with pytest.raises(ConfigError, match=key.replace('[', r'\[').replace(']', r'\]')):
        environment_from_mapping(data, 'test')


def test_bad_environment_text_is_a_value_error_naming_the_key():
    with pytest.raises(ValueError, match='environment: invalid YAML'):
        environment_from_text('grade: [')
    with pytest.raises(ValueError, match='wind'):
        environment_from_text('wind: [100.0, 0.0]')


def test_an_environment_message_reads_as_the_scenario_mapping_of_the_same_values():
    env = Environment(grade=RoadProfile(x=(0.0, 100.0), angle=(0.0, 0.05)),
                      bank=RoadProfile(angle=(-0.02,)), wind=(-5.0, 2.0))
    assert environment_update([0.0, 100.0], [0.0, 0.05], [0.0], [-0.02],
                              [-5.0, 2.0, 0.0]) == env
    assert environment_update([], [], [], [], [0.0, 0.0, 0.0]) == Environment()


@pytest.mark.parametrize('fields, field, kind', [
    (([0.0, 0.0], [0.0, 0.1], [], [], [0, 0, 0]), 'grade_x', 'out_of_range'),
    (([0.0], [0.0, 0.1], [], [], [0, 0, 0]), 'grade_x', 'wrong_size'),
    (([], [], [0.0], [], [0, 0, 0]), 'bank', 'wrong_size'),
    (([], [], [0.0], [0.5], [0, 0, 0]), 'bank', 'out_of_range'),
    (([], [], [], [0.5], [0, 0, 0]), 'bank_x', 'wrong_size'),
    (([], [float('nan')], [], [], [0, 0, 0]), 'grade', 'nonfinite'),
    (([], [], [], [], [0, float('inf'), 0]), 'wind', 'nonfinite'),
    (([], [], [], [], [100.0, 0, 0]), 'wind', 'out_of_range'),
    (([], [], [], [], [1.0, 0, 2.0]), 'wind.z', 'out_of_range'),
])
def test_a_bad_environment_message_is_refused_naming_its_field(fields, field, kind):
    reason = environment_update(*fields)
    assert not isinstance(reason, Environment)
    assert (reason.field, reason.kind) == (field, kind)
    assert str(reason).startswith(f'{field}: ')


def test_an_environment_applies_from_its_stamp_the_newest_one_reached_wins():
    updates = EnvironmentUpdates()
    a, b, c = (Environment(wind=(w, 0.0)) for w in (1.0, 2.0, 3.0))
    updates.add(0, a)
    updates.add(50, b)
    updates.add(60, c)
    assert updates.due(0) == a and updates.due(0) is None
    assert updates.due(40) is None
    assert updates.due(70) == c          # b was overtaken before a tick reached it
    assert updates.due(1000) is None
