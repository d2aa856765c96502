"""The scene of a run from the graph's messages, for the live view and for a recorded bag.

:class:`SceneFeed` turns the messages of the graph's topics into the scene
(:mod:`arc_tvc_sim.core.scene`): the car of each state, the MPC's predicted path, the course
with the reference path, ``map`` -> ``base_link``, and the plotted series. The live view
(:mod:`arc_tvc_sim.live`) feeds it what DDS delivers, :func:`write_scene` what a bag holds; both
log its outputs on the Foxglove channels of :class:`SceneChannels` (Foxglove's own schemas
``SceneUpdate`` and ``FrameTransforms``; the series as CDR with a ``ros2msg`` schema), and the
live view also publishes them as rviz markers (:func:`arc_tvc_ros.convert.marker_array`).
:mod:`arc_tvc_sim.live_layout` is the Foxglove layout that shows them (docs/live.md).
"""

from __future__ import annotations

import math
import struct
from collections import Counter
from pathlib import Path

import foxglove
import numpy as np
from foxglove.channels import FrameTransformsChannel, SceneUpdateChannel
from foxglove.mcap import MCAPWriteOptions
from foxglove.messages import (
    Color,
    CubePrimitive,
    CylinderPrimitive,
    FrameTransform,
    FrameTransforms,
    LinePrimitive,
    LinePrimitiveLineType,
    Point3,
    Pose,
    Quaternion,
    SceneEntity,
    SceneUpdate,
    Timestamp,
    Vector3,
)

from arc_tvc_core.path import ReferencePath
from arc_tvc_core.validate import COMMAND_FRAME, STATE_FRAME
from arc_tvc_core.vehicle import VehicleParams, load_vehicle
from arc_tvc_ros import convert
from arc_tvc_ros import topics as tp
from arc_tvc_ros.topics import absolute
from arc_tvc_sim.bag import read_messages, read_metadata
from arc_tvc_sim.core import scene
from arc_tvc_sim.core.scenario import Scenario, load_scenario

SCENE_HZ = 25.0
"""Default rate of the car and the prediction [Hz of simulated time]: every fourth state, every
second MPC step."""
SERIES_HZ = 50.0
"""Default rate of the plotted series in a scene file [Hz of simulated time]: every second
tick."""
LIVE_SERIES_HZ = 25.0
"""Default rate of the plotted series in the live view [Hz of simulated time]: every fourth
tick: at 50 Hz, logging the series took a sixth of the live view's time and the live view more
than its 10 % of one core (docs/live.md, "Speed")."""

CAR, PREDICTION, COURSE = scene.CAR_ID, scene.PREDICTION_ID, scene.COURSE_ID
TRANSFORMS = 'transforms'
SERIES = tuple(scene.SERIES)
"""The outputs of the feed besides the entities: the transform and the series."""

CHANNELS = {CAR: '/scene/car', PREDICTION: '/scene/prediction', COURSE: '/scene/course',
            TRANSFORMS: '/scene/transforms',
            **{key: f'/scene/plot/{key}' for key in SERIES}}
"""Output of the feed -> its Foxglove channel (docs/live.md, "Channels")."""

SOURCES = {tp.STATE: (CAR, TRANSFORMS, 'vehicle'), tp.MPC_STATUS: (PREDICTION,),
           tp.PATH: (COURSE,), tp.TRAJECTORY: (COURSE,), tp.WHEEL_COMMAND: ('allocator',),
           tp.TRUTH: ('actuators',)}
"""Topic -> the outputs its messages give."""


def course_of(scenario_path_type: str):
    """The cones of a scenario's course: ISO 3888-1's on the DLC, none on another path.

    The rule of the KPIs (:func:`arc_tvc_sim.core.kpis.compute_kpis`).
    """
    return scene.course_cones() if scenario_path_type == 'dlc' else None


class SceneFeed:
    """The scene's outputs of each message of the graph.

    Parameters
    ----------
    vehicle : VehicleParams
        The car's geometry (axles, track, wheel radius).
    cones : ndarray, shape (n, 2), or None
        The course's cones (:func:`course_of`).
    scene_hz, series_hz : float
        The car and the prediction are drawn for the states and MPC steps whose stamps are
        multiples of ``1 / scene_hz``, the series for the messages whose stamps are multiples
        of ``1 / series_hz`` (simulation time: the same ones in every run and in the bag).
    """

    def __init__(self, vehicle: VehicleParams, cones: np.ndarray | None,
                 scene_hz: float = SCENE_HZ, series_hz: float = SERIES_HZ) -> None:
        self.geometry = scene.CarGeometry.of(vehicle)
        self.cones = cones
        self.scene_ns = round(1e9 / scene_hz)
        self.series_ns = round(1e9 / series_hz)
        self.path: ReferencePath | None = None
        self._tracking: scene.Tracking | None = None
        self.course = scene.course_entity(None, cones, 0)
        """The latest course (cones, and the reference path once one arrived)."""
        self.skipped: Counter = Counter()
        """Messages drawn nothing of, per topic: a pose, a path or a prediction not usable."""

    def outputs(self, topic: str, stamp_ns: int) -> tuple[str, ...]:
        """What a message of ``topic`` stamped ``stamp_ns`` gives."""
        keys = SOURCES.get(topic, ())
        if topic in (tp.PATH, tp.TRAJECTORY):
            return keys
        scene_due, series_due = not stamp_ns % self.scene_ns, not stamp_ns % self.series_ns
        return tuple(k for k in keys if (series_due if k in scene.SERIES else scene_due))

    def step(self, topic: str, msg, wanted: tuple[str, ...] | None = None
             ) -> list[tuple[str, object]]:
        """The outputs of one message (those of ``wanted`` only, default all it gives).

        Returns (output, payload) pairs: a :class:`~arc_tvc_sim.core.scene.Entity` for the car,
        the prediction and the course, ``(stamp_ns, translation, rotation)`` for the
        transform, a dict for a series (:data:`arc_tvc_sim.core.scene.SERIES`).
        """
        stamp = convert.stamp_ns(msg.header)
        wanted = self.outputs(topic, stamp) if wanted is None else wanted
        if not wanted:
            return []
        out: list[tuple[str, object]] = []
        if topic == tp.STATE:
            m = convert.measurement(msg)
            if CAR in wanted or TRANSFORMS in wanted:
                if all(math.isfinite(v) for v in (m.x, m.y, m.psi, m.delta_f, m.gamma_r)):
                    if CAR in wanted:
                        out.append((CAR, scene.car(m, self.geometry, stamp)))
                    if TRANSFORMS in wanted:
                        out.append((TRANSFORMS, (stamp, *scene.base_link(m))))
                else:
                    self.skipped[topic] += 1
            if 'vehicle' in wanted:
                ok = self._tracking is not None and math.isfinite(m.x + m.y + m.psi)
                out.append(('vehicle', scene.vehicle_series(
                    m, self._tracking.project(m) if ok else None)))
        elif topic == tp.MPC_STATUS:
            x, y = convert.path_points(msg.predicted_path)
            out += self.prediction(stamp, np.column_stack([x, y]))
        elif topic in (tp.PATH, tp.TRAJECTORY):
            out += self.reference(topic, stamp, *convert.path_reference(msg, 0.0))
        elif topic == tp.WHEEL_COMMAND:
            out.append(('allocator', scene.allocator_series(
                stamp * 1e-9, msg.delta_mz, msg.mz_achieved, msg.fx_demand, msg.fx_achieved,
                np.array(msg.torque, dtype=float), msg.mode, msg.stability_index)))
        elif topic == tp.TRUTH:
            out.append(('actuators', scene.actuator_series(
                stamp * 1e-9, msg.delta_cmd, msg.gamma_cmd, msg.motor_torque, msg.roll)))
        return out

    def reference(self, topic: str, stamp_ns: int, reason, path: ReferencePath | None
                  ) -> list[tuple[str, object]]:
        """The output of a reference path of ``topic`` stamped ``stamp_ns``: the course.

        ``reason, path`` as :func:`arc_tvc_ros.convert.path_reference` returns them; :meth:`step`
        of a path comes here, the live view calls it with the path read from the payload
        (:func:`arc_tvc_ros.convert.path_reference_of_cdr`).
        """
        if reason is not None:
            self.skipped[topic] += 1
            return []
        self.path, self._tracking = path, scene.Tracking(path)
        self.course = scene.course_entity(path, self.cones, stamp_ns)
        return [(COURSE, self.course)]

    def prediction(self, stamp_ns: int, xy: np.ndarray) -> list[tuple[str, object]]:
        """The output of an MPC prediction (positions (n, 2) [m]) stamped ``stamp_ns``.

        :meth:`step` of an ``MpcStatus`` comes here; the live view calls it with the positions
        read from the payload (:func:`arc_tvc_ros.convert.prediction_of_cdr`).
        """
        if not np.all(np.isfinite(xy)):
            self.skipped[tp.MPC_STATUS] += 1
            return []
        return [(PREDICTION, scene.prediction(xy, stamp_ns))]


# --- Foxglove -----------------------------------------------------------------------------------

def _timestamp(ns: int) -> Timestamp:
    return Timestamp(sec=ns // 1_000_000_000, nsec=ns % 1_000_000_000)


def _color(rgba) -> Color:
    r, g, b, a = (float(c) for c in rgba)
    return Color(r=r, g=g, b=b, a=a)


def _pose(p, q) -> Pose:
    return Pose(position=Vector3(x=p[0], y=p[1], z=p[2]),
                orientation=Quaternion(x=q[0], y=q[1], z=q[2], w=q[3]))


def scene_update(entity: scene.Entity) -> SceneUpdate:
    """Foxglove ``SceneUpdate`` of one entity, in ``map``; a cone is a cylinder with no top."""
    cubes, cylinders, lines = [], [], []
    for solids in entity.solids:
        color = _color(solids.color)
        for p, q, s in zip(solids.position.tolist(), solids.orientation.tolist(),
                           solids.size.tolist()):
            size = Vector3(x=s[0], y=s[1], z=s[2])
            if solids.shape == 'box':
                cubes.append(CubePrimitive(pose=_pose(p, q), size=size, color=color))
            else:
                top = 0.0 if solids.shape == 'cone' else 1.0
                cylinders.append(CylinderPrimitive(pose=_pose(p, q), size=size,
                                                   bottom_scale=1.0, top_scale=top,
                                                   color=color))
    for line in entity.lines:
        lines.append(LinePrimitive(
            type=LinePrimitiveLineType.LineStrip, pose=_pose((0.0, 0.0, 0.0), (0, 0, 0, 1.0)),
            thickness=float(line.width), points=[Point3(x=x, y=y, z=z) for x, y, z in
                                                 line.points.tolist()],
            color=_color(line.color)))
    return SceneUpdate(entities=[SceneEntity(
        timestamp=_timestamp(entity.stamp_ns), frame_id=STATE_FRAME, id=entity.id,
        cubes=cubes, cylinders=cylinders, lines=lines)])


def frame_transforms(stamp_ns: int, translation: np.ndarray,
                     rotation: np.ndarray) -> FrameTransforms:
    """Foxglove ``FrameTransforms`` of ``map`` -> ``base_link``."""
    t, q = translation.tolist(), rotation.tolist()
    return FrameTransforms(transforms=[FrameTransform(
        timestamp=_timestamp(stamp_ns), parent_frame_id=STATE_FRAME,
        child_frame_id=COMMAND_FRAME, translation=Vector3(x=t[0], y=t[1], z=t[2]),
        rotation=Quaternion(x=q[0], y=q[1], z=q[2], w=q[3]))])


CDR_LE = b'\x00\x01\x00\x00'
"""CDR encapsulation header (little endian), which every CDR payload begins with."""


def series_schema(key: str) -> foxglove.Schema:
    """The ``ros2msg`` schema of a series channel: its fields, float64 each, commented."""
    name = f'arc_tvc_scene/msg/{key.capitalize()}Series'
    text = ''.join(f'float64 {field}  # {what}\n' for field, what in scene.SERIES[key].items())
    return foxglove.Schema(name=name, encoding='ros2msg', data=text.encode())


def series_cdr(key: str, values: dict[str, float]) -> bytes:
    """One series sample as CDR (the fields of :data:`arc_tvc_sim.core.scene.SERIES` in order).

    A struct of float64 only: the encapsulation header, then the values, 8-byte aligned from
    the start of the data.
    """
    fields = scene.SERIES[key]
    return CDR_LE + struct.pack(f'<{len(fields)}d', *(values[f] for f in fields))


class SceneChannels:
    """The scene's Foxglove channels (:data:`CHANNELS`) in one SDK context.

    The context's sinks (a WebSocket server, an MCAP file) get what :meth:`log` logs.
    """

    def __init__(self, context: foxglove.Context) -> None:
        self.channels = {CAR: SceneUpdateChannel(CHANNELS[CAR], context=context),
                         PREDICTION: SceneUpdateChannel(CHANNELS[PREDICTION], context=context),
                         COURSE: SceneUpdateChannel(CHANNELS[COURSE], context=context),
                         TRANSFORMS: FrameTransformsChannel(CHANNELS[TRANSFORMS],
                                                            context=context)}
        for key in SERIES:
            self.channels[key] = foxglove.Channel(CHANNELS[key], message_encoding='cdr',
                                                  schema=series_schema(key), context=context)

    def has_sinks(self, key: str) -> bool:
        return self.channels[key].has_sinks()

    def message(self, key: str, payload):
        """One output of :meth:`SceneFeed.step` as its channel's message."""
        if key in (CAR, PREDICTION, COURSE):
            return scene_update(payload)
        if key == TRANSFORMS:
            return frame_transforms(*payload)
        return series_cdr(key, payload)

    def log(self, key: str, payload, log_time: int) -> None:
        """Log one output of :meth:`SceneFeed.step` at ``log_time`` [ns]."""
        self.channels[key].log(self.message(key, payload), log_time=log_time)


SCENE_FILE = 'scene.mcap'
"""The scene of a run, beside its bag: ``DIR/scene.mcap`` for ``DIR/bag``."""


def scene_file(bag_dir: Path) -> Path:
    """Where :func:`write_scene` puts the scene of ``bag_dir`` by default."""
    return Path(bag_dir).resolve().parent / SCENE_FILE


def write_scene(bag_dir: Path, out: Path, overwrite: bool = False,
                scenario: Scenario | None = None, scene_hz: float = SCENE_HZ,
                series_hz: float = SERIES_HZ) -> dict:
    """Write the scene of a recorded run into the MCAP file ``out``.

    The bag's messages go through one :class:`SceneFeed` in log-time order, and each output is
    logged at the log time of its message, so that the file plays beside the bag (Foxglove
    opens both at once and merges them). The course's cones are those of ``scenario`` (default:
    the one the bag's metadata names). Returns the message count per channel, ``undecodable``
    and ``skipped`` per topic.
    """
    bag_dir, out = Path(bag_dir), Path(out)
    meta = read_metadata(bag_dir).get('custom_data') or {}
    scenario = scenario or load_scenario(meta['scenario'])
    feed = SceneFeed(load_vehicle(), course_of(scenario.path.type), scene_hz, series_hz)
    context = foxglove.Context()
    counts: Counter = Counter()
    undecodable: Counter = Counter()
    names = {absolute(t): t for t in SOURCES}
    with foxglove.open_mcap(out, allow_overwrite=overwrite, context=context,
                            writer_options=MCAPWriteOptions(profile='')) as writer:
        writer.write_metadata('arc_tvc_scene', {'bag': str(bag_dir.resolve()),
                                                'scenario': str(meta.get('scenario', '')),
                                                'config': str(meta.get('config', ''))})
        channels = SceneChannels(context)
        first = True
        for topic, t, msg in read_messages(bag_dir, list(names), undecodable):
            if first:   # the cones, before the path of the run (if any) replaces them
                channels.log(COURSE, feed.course, t)
                counts[COURSE] += 1
                first = False
            for key, payload in feed.step(names[topic], msg):
                channels.log(key, payload, t)
                counts[key] += 1
    return {'messages': dict(counts), 'undecodable': dict(undecodable),
            'skipped': dict(feed.skipped)}
