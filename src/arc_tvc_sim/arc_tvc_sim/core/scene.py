"""The 3D scene of a run: the car, the ISO 3888-1 course, the reference and predicted paths.

One geometry for every viewer (docs/live.md): the live view's Foxglove scene channels and its
rviz markers (:func:`arc_tvc_ros.convert.marker_array`), and the scene file of a recorded run
(``scripts/scene``). Every entity is in ``map`` (ISO 8855, z up); primitives follow the
convention Foxglove's ``SceneUpdate`` and rviz's markers share: a box or a cylinder is centred
on its position, a cylinder's axis is its local z, its size is (diameter x, diameter y,
height).

The car is drawn from what the car measures (:class:`~arc_tvc_core.measurement.Measurement`):
its body oriented by the heading, its front wheels turned by ``delta_f`` and its rear wheels
inclined by ``gamma_r`` (a rotation about the body's x axis, tops toward -y when positive:
docs/interfaces.md). The course is the one the KPIs check (:func:`arc_tvc_sim.core.iso3888.course`
for the footprint's width), on the DLC only, as there. The series are the plotted values of
one message each, so that a viewer needs no message of another topic to draw them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from arc_tvc_core.measurement import Measurement
from arc_tvc_core.path import Projection, ReferencePath
from arc_tvc_core.vehicle import WHEELS, G, VehicleParams
from arc_tvc_sim.core.iso3888 import Footprint, course

BODY_HEIGHT = 1.45
"""Roof height of the body above the road [m] (a D-class sedan's; Table 1 gives none)."""
BODY_CLEARANCE = 0.15
"""Height of the body's floor above the road [m]."""
WHEEL_WIDTH = 0.225
"""Tire width [m] (a 225 tire of the class)."""
CONE_HEIGHT = 0.5
"""Height of a course cone [m]; ISO 3888-1 prescribes positions, not cones."""
CONE_BASE = 0.3
"""Base diameter of a course cone [m]."""
PATH_SPACING = 0.5
"""Spacing of the drawn reference path's points [m]."""
LINE_Z = 0.02
"""Height of the drawn paths above the road [m] (above the ground grid)."""

BODY_COLOR = (0.15, 0.35, 0.75, 0.6)
WHEEL_COLOR = (0.1, 0.1, 0.1, 1.0)
CONE_COLOR = (1.0, 0.45, 0.0, 1.0)
REFERENCE_COLOR = (1.0, 1.0, 1.0, 0.8)
PREDICTION_COLOR = (0.1, 0.85, 0.3, 1.0)
REFERENCE_WIDTH = 0.08
PREDICTION_WIDTH = 0.12

CAR_ID, COURSE_ID, PREDICTION_ID = 'car', 'course', 'prediction'
"""Ids of the scene's entities."""


@dataclass(frozen=True, eq=False)
class Solids:
    """``n`` primitives of one shape and color.

    Attributes
    ----------
    shape : str
        ``'box'``, ``'cylinder'`` or ``'cone'`` (a cylinder whose top is a point).
    position : ndarray, shape (n, 3)
        Centres [m] in ``map``.
    orientation : ndarray, shape (n, 4)
        Unit quaternions x, y, z, w (map <- primitive).
    size : ndarray, shape (n, 3)
        Box edges, or cylinder diameters x, y and height [m].
    color : tuple
        RGBA in [0, 1].
    """

    shape: str
    position: np.ndarray
    orientation: np.ndarray
    size: np.ndarray
    color: tuple[float, float, float, float]


@dataclass(frozen=True, eq=False)
class Polyline:
    """A line strip through ``points`` (shape (n, 3), [m] in ``map``), ``width`` [m] wide."""

    points: np.ndarray
    width: float
    color: tuple[float, float, float, float]


@dataclass(frozen=True, eq=False)
class Entity:
    """One object of the scene at ``stamp_ns`` [ns, simulation time]; ``id`` names it.

    A viewer replaces the entity of the same id with each new one.
    """

    id: str
    stamp_ns: int
    solids: tuple[Solids, ...] = ()
    lines: tuple[Polyline, ...] = ()


@dataclass(frozen=True)
class CarGeometry:
    """Where the car's body and wheels are relative to the CG (``base_link``) [m].

    Attributes
    ----------
    wheel_xy : tuple of (x, y)
        Wheel centres in the order FL, FR, RL, RR (the vehicle's axle positions and track).
    r_w : float
        Wheel radius.
    footprint : Footprint
        The body's plan-view rectangle (the one the cone check uses).
    """

    wheel_xy: tuple[tuple[float, float], ...]
    r_w: float
    footprint: Footprint

    @classmethod
    def of(cls, vehicle: VehicleParams, footprint: Footprint | None = None) -> CarGeometry:
        xy = tuple((float(x), float(y)) for x, y in vehicle.wheel_positions())
        return cls(xy, vehicle.r_w, footprint or Footprint())


def yaw_roll_quaternion(yaw: np.ndarray | float, roll: np.ndarray | float) -> np.ndarray:
    """Quaternions x, y, z, w of ``Rz(yaw) @ Rx(roll)`` [rad], shape (..., 4)."""
    yaw, roll = np.broadcast_arrays(np.asarray(yaw, dtype=float), np.asarray(roll, dtype=float))
    cz, sz = np.cos(0.5 * yaw), np.sin(0.5 * yaw)
    cx, sx = np.cos(0.5 * roll), np.sin(0.5 * roll)
    return np.stack([cz * sx, sz * sx, sz * cx, cz * cx], axis=-1)


def base_link(m: Measurement) -> tuple[np.ndarray, np.ndarray]:
    """The transform ``map`` -> ``base_link`` of a measurement (the CG, heading only).

    Returns translation (3,) [m] and rotation (4,) x, y, z, w, as the plant's ``/tf``.
    """
    return np.array([m.x, m.y, 0.0]), yaw_roll_quaternion(m.psi, 0.0)


def car(m: Measurement, geometry: CarGeometry, stamp_ns: int) -> Entity:
    """The car at measurement ``m``: body box, front wheels steered, rear wheels cambered."""
    fp = geometry.footprint
    c, s = math.cos(m.psi), math.sin(m.psi)
    # The body box's centre is off the CG: its overhangs differ.
    dx = 0.5 * (fp.to_front - fp.to_rear)
    body = Solids('box', np.array([[m.x + c * dx, m.y + s * dx,
                                    0.5 * (BODY_CLEARANCE + BODY_HEIGHT)]]),
                  yaw_roll_quaternion(m.psi, 0.0)[None, :],
                  np.array([[fp.to_front + fp.to_rear, fp.width,
                             BODY_HEIGHT - BODY_CLEARANCE]]), BODY_COLOR)
    xy = np.array(geometry.wheel_xy)
    position = np.column_stack([m.x + c * xy[:, 0] - s * xy[:, 1],
                                m.y + s * xy[:, 0] + c * xy[:, 1],
                                np.full(len(xy), geometry.r_w)])
    steer = np.array([m.delta_f, m.delta_f, 0.0, 0.0])
    camber = np.array([0.0, 0.0, m.gamma_r, m.gamma_r])
    # A cylinder's axis is its z: a quarter turn about x lays it along the axle (-y).
    orientation = yaw_roll_quaternion(m.psi + steer, camber + 0.5 * math.pi)
    size = np.tile([2.0 * geometry.r_w, 2.0 * geometry.r_w, WHEEL_WIDTH], (len(xy), 1))
    wheels = Solids('cylinder', position, orientation, size, WHEEL_COLOR)
    return Entity(CAR_ID, stamp_ns, (body, wheels))


def course_cones(footprint: Footprint | None = None) -> np.ndarray:
    """The ISO 3888-1 cones (x, y) [m], shape (n, 2), for the footprint's width."""
    return course((footprint or Footprint()).width)[0]


def course_entity(path: ReferencePath | None, cones: np.ndarray | None,
                  stamp_ns: int) -> Entity:
    """The course: its cones (shape (n, 2) or None) and the reference path (or None)."""
    solids, lines = (), ()
    if cones is not None and len(cones):
        n = len(cones)
        solids = (Solids('cone', np.column_stack([cones, np.full(n, 0.5 * CONE_HEIGHT)]),
                         np.tile([0.0, 0.0, 0.0, 1.0], (n, 1)),
                         np.tile([CONE_BASE, CONE_BASE, CONE_HEIGHT], (n, 1)), CONE_COLOR),)
    if path is not None:
        s = np.append(np.arange(0.0, path.length, PATH_SPACING), path.length)
        p = path.preview(s)
        lines = (Polyline(np.column_stack([p.x, p.y, np.full(len(s), LINE_Z)]),
                          REFERENCE_WIDTH, REFERENCE_COLOR),)
    return Entity(COURSE_ID, stamp_ns, solids, lines)


def prediction(xy: np.ndarray, stamp_ns: int) -> Entity:
    """The MPC's predicted path (positions (n, 2) [m] in ``map``) as a line."""
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    lines = (Polyline(np.column_stack([xy, np.full(len(xy), LINE_Z)]), PREDICTION_WIDTH,
                      PREDICTION_COLOR),) if len(xy) >= 2 else ()
    return Entity(PREDICTION_ID, stamp_ns, (), lines)


class Tracking:
    """The lateral and heading errors of successive measurements against one path.

    The projection of each measurement starts from the last one's segment
    (:meth:`ReferencePath.project`'s ``hint``), as the KPIs' ``path_errors`` does.
    """

    def __init__(self, path: ReferencePath) -> None:
        self.path = path
        self._hint: int | None = None

    def project(self, m: Measurement) -> Projection:
        # A car moves well under a metre between two samples: a 10 m window holds the foot
        # point (project searches the whole path when it falls on the window's edge).
        p = self.path.project(m.x, m.y, m.psi, hint=self._hint, window=10.0)
        self._hint = p.index
        return p


SERIES = {
    'vehicle': {
        't': 'stamp [s]', 'e_y': 'lateral error to the reference path [m], left positive',
        'e_psi_deg': 'heading error [deg]', 'beta_deg': 'sideslip [deg]',
        'delta_f_deg': 'front road-wheel angle, measured [deg]',
        'gamma_r_deg': 'rear camber, measured [deg]', 'speed_kmh': 'speed [km/h]',
        'r_deg_s': 'yaw rate [deg/s]', 'ay_g': 'lateral acceleration [g]'},
    'allocator': {
        't': 'stamp [s]', 'delta_mz': 'yaw moment demanded [N m]',
        'mz_achieved': 'yaw moment achieved [N m]', 'fx_demand': 'force demanded [N]',
        'fx_achieved': 'force achieved [N]',
        **{f'torque_{w}': f'{w.upper()} torque commanded [N m]' for w in WHEELS},
        'mode': 'allocator mode (1-3)', 'stability_index': 'stability index [-]'},
    'actuators': {
        't': 'stamp [s]', 'delta_cmd_deg': 'steer command the plant took [deg]',
        'gamma_cmd_deg': 'camber command the plant took [deg]',
        **{f'torque_{w}': f'{w.upper()} motor torque, actual [N m]' for w in WHEELS},
        'roll_deg': 'body roll [deg]'},
}
"""The plotted series: per series, field -> what it is [unit], in this order. ``vehicle`` from
each state, ``allocator`` from each wheel command, ``actuators`` from each plant truth. Every
field is a float64; NaN where there is no value (a viewer's plot leaves a gap)."""


def vehicle_series(m: Measurement, projection: Projection | None) -> dict[str, float]:
    """The ``vehicle`` series of a measurement (errors NaN without a reference path)."""
    e_y, e_psi = (math.nan, math.nan) if projection is None else (projection.e_y,
                                                                   projection.e_psi)
    return {'t': m.t, 'e_y': e_y, 'e_psi_deg': math.degrees(e_psi),
            'beta_deg': math.degrees(m.beta), 'delta_f_deg': math.degrees(m.delta_f),
            'gamma_r_deg': math.degrees(m.gamma_r), 'speed_kmh': 3.6 * math.hypot(m.vx, m.vy),
            'r_deg_s': math.degrees(m.r), 'ay_g': m.ay / G}


def allocator_series(t: float, delta_mz: float, mz_achieved: float, fx_demand: float,
                     fx_achieved: float, torque: np.ndarray, mode: int,
                     stability_index: float) -> dict[str, float]:
    """The ``allocator`` series of one allocation (torques shape (4,) [N m])."""
    out = {'t': t, 'delta_mz': delta_mz, 'mz_achieved': mz_achieved, 'fx_demand': fx_demand,
           'fx_achieved': fx_achieved}
    out.update({f'torque_{w}': float(v) for w, v in zip(WHEELS, torque)})
    out.update(mode=float(mode), stability_index=stability_index)
    return out


def actuator_series(t: float, delta_cmd: float, gamma_cmd: float, torque,
                    roll: float) -> dict[str, float]:
    """The ``actuators`` series of the plant's truth (``arc_tvc_msgs/PlantTruth`` fields).

    ``delta_cmd``, ``gamma_cmd`` [rad]: the commands the plant took; ``torque`` (4,) [N m]: the
    motors' actual torque; ``roll`` [rad].
    """
    out = {'t': t, 'delta_cmd_deg': math.degrees(delta_cmd),
           'gamma_cmd_deg': math.degrees(gamma_cmd)}
    out.update({f'torque_{w}': float(v) for w, v in zip(WHEELS, torque)})
    out['roll_deg'] = math.degrees(roll)
    return out
