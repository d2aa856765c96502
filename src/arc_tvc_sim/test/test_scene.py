"""The scene core: the car's body and wheels, the course, the paths and the plotted series."""

import math

import numpy as np
import pytest

from arc_tvc_core.measurement import Measurement
from arc_tvc_core.path import ReferencePath, dlc_path
from arc_tvc_core.vehicle import load_vehicle
from arc_tvc_sim.core import scene
from arc_tvc_sim.core.iso3888 import Footprint, course


def rot_z(a: float) -> np.ndarray:
    return np.array([[math.cos(a), -math.sin(a), 0.0], [math.sin(a), math.cos(a), 0.0],
                     [0.0, 0.0, 1.0]])


def rot_x(a: float) -> np.ndarray:
    return np.array([[1.0, 0.0, 0.0], [0.0, math.cos(a), -math.sin(a)],
                     [0.0, math.sin(a), math.cos(a)]])


def matrix(q: np.ndarray) -> np.ndarray:
    """Rotation matrix of a unit quaternion x, y, z, w (the textbook formula)."""
    x, y, z, w = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def measurement(**kw) -> Measurement:
    base = dict(t=1.23, x=80.0, y=1.2, psi=0.3, vx=38.0, vy=0.9, r=0.2, ax=0.1, ay=6.5,
                omega=np.full(4, 117.0), delta_f=0.05, gamma_r=0.04, mu_estimate=0.85)
    return Measurement(**{**base, **kw})


@pytest.mark.parametrize('yaw, roll', [(0.0, 0.0), (0.3, -0.2), (-2.9, 1.7), (3.1, 0.04)])
def test_yaw_roll_quaternion_is_rz_times_rx(yaw, roll):
    q = scene.yaw_roll_quaternion(yaw, roll)
    assert np.linalg.norm(q) == pytest.approx(1.0)
    np.testing.assert_allclose(matrix(q), rot_z(yaw) @ rot_x(roll), atol=1e-12)


def test_the_body_is_the_footprint_oriented_by_the_heading():
    m = measurement()
    fp = Footprint()
    body = scene.car(m, scene.CarGeometry.of(load_vehicle()), 7).solids[0]
    assert body.shape == 'box'
    np.testing.assert_allclose(body.size[0, :2], [fp.to_front + fp.to_rear, fp.width])
    r = matrix(body.orientation[0])
    np.testing.assert_allclose(r @ [1.0, 0.0, 0.0], [math.cos(0.3), math.sin(0.3), 0.0],
                               atol=1e-12)
    # The front and rear faces lie to_front ahead of and to_rear behind the CG.
    centre, half = body.position[0], 0.5 * body.size[0, 0]
    ahead = r @ [1.0, 0.0, 0.0]
    np.testing.assert_allclose(centre[:2] + half * ahead[:2] - [m.x, m.y],
                               fp.to_front * ahead[:2], atol=1e-12)
    np.testing.assert_allclose(centre[:2] - half * ahead[:2] - [m.x, m.y],
                               -fp.to_rear * ahead[:2], atol=1e-12)


def test_wheels_stand_at_the_axles_steered_in_front_and_cambered_behind():
    vehicle = load_vehicle()
    m = measurement()
    wheels = scene.car(m, scene.CarGeometry.of(vehicle), 7).solids[1]
    assert wheels.shape == 'cylinder'
    body_x = np.array([math.cos(m.psi), math.sin(m.psi), 0.0])
    body_y = np.array([-math.sin(m.psi), math.cos(m.psi), 0.0])
    for i, (x, y) in enumerate(vehicle.wheel_positions()):
        np.testing.assert_allclose(wheels.position[i], [m.x, m.y, 0.0] + x * body_x + y * body_y
                                   + [0.0, 0.0, vehicle.r_w], atol=1e-12)
        r = matrix(wheels.orientation[i])
        axle, up = r @ [0.0, 0.0, 1.0], r @ [0.0, 1.0, 0.0]
        steer = m.delta_f if i < 2 else 0.0
        rolling = rot_z(m.psi + steer) @ [1.0, 0.0, 0.0]
        assert axle @ rolling == pytest.approx(0.0, abs=1e-12)   # the wheel rolls that way
        camber = m.gamma_r if i >= 2 else 0.0
        # Positive camber: the wheel's top toward -y of the body (docs/interfaces.md).
        assert up @ body_y == pytest.approx(-math.sin(camber), abs=1e-12)
        assert up[2] == pytest.approx(math.cos(camber), abs=1e-12)
    np.testing.assert_allclose(wheels.size[:, :2], 2.0 * vehicle.r_w)


def test_the_course_has_the_kpis_cones_and_the_reference_path():
    path = dlc_path(speed=38.9)
    entity = scene.course_entity(path, scene.course_cones(), 0)
    cones = entity.solids[0]
    assert cones.shape == 'cone'
    np.testing.assert_array_equal(cones.position[:, :2], course(Footprint().width)[0])
    line = entity.lines[0].points
    assert line[0, 0] == pytest.approx(-50.0) and line[-1, 0] == pytest.approx(420.0)
    step = np.hypot(*np.diff(line[:, :2], axis=0).T)
    assert step.max() <= scene.PATH_SPACING + 1e-9
    # Every drawn point lies on the path.
    e_y = [path.project(x, y, 0.0).e_y for x, y in line[::50, :2]]
    np.testing.assert_allclose(e_y, 0.0, atol=1e-3)


def test_a_course_without_cones_or_path_is_empty():
    entity = scene.course_entity(None, None, 0)
    assert entity.solids == () and entity.lines == ()


def test_the_prediction_is_a_line_through_the_predicted_positions():
    xy = np.column_stack([np.linspace(0.0, 30.0, 16), np.linspace(0.0, 1.0, 16)])
    line = scene.prediction(xy, 20_000_000).lines[0]
    np.testing.assert_array_equal(line.points[:, :2], xy)
    assert scene.prediction(xy[:1], 0).lines == ()


def test_vehicle_series_against_a_straight_path():
    path = ReferencePath(np.array([0.0, 500.0]), np.array([0.0, 0.0]))
    track = scene.Tracking(path)
    m = measurement(x=10.0, y=0.7, psi=0.1)
    series = scene.vehicle_series(m, track.project(m))
    assert series['e_y'] == pytest.approx(0.7)          # left of the path: positive
    assert series['e_psi_deg'] == pytest.approx(math.degrees(0.1))
    assert series['beta_deg'] == pytest.approx(math.degrees(math.atan2(0.9, 38.0)))
    assert series['speed_kmh'] == pytest.approx(3.6 * math.hypot(38.0, 0.9))
    assert list(series) == list(scene.SERIES['vehicle'])


def test_series_have_their_fields_in_order_and_nan_without_a_path():
    series = scene.vehicle_series(measurement(), None)
    assert math.isnan(series['e_y']) and math.isnan(series['e_psi_deg'])
    alloc = scene.allocator_series(0.0, 10.0, 1.0, 0.0, 0.0, np.arange(4.0), 2, 0.5)
    assert list(alloc) == list(scene.SERIES['allocator'])
    assert alloc['mode'] == 2.0 and alloc['torque_rr'] == 3.0
