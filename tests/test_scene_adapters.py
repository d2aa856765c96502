"""The scene's adapters: rviz markers, Foxglove's SceneUpdate, the feed of messages, the file.

Foxglove's messages are decoded with protobuf from the schema the SDK gives, and the scene file
is read with the mcap reader: neither goes through the code that wrote them.
"""

import json
import math
from pathlib import Path

import numpy as np
import pytest
from foxglove.messages import FrameTransforms, SceneUpdate
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
from rclpy.serialization import deserialize_message, serialize_message
from visualization_msgs.msg import Marker

from arc_tvc_core.measurement import Measurement
from arc_tvc_core.path import dlc_path
from arc_tvc_core.vehicle import load_vehicle
from arc_tvc_msgs.msg import MpcStatus, PlantTruth, StepTiming, VehicleState, WheelCommand
from arc_tvc_ros import convert
from arc_tvc_ros import topics as tp
from arc_tvc_sim.bag import BagWriter
from arc_tvc_sim.core import scene
from arc_tvc_sim.core.kpis import path_errors
from arc_tvc_sim.live_layout import LAYOUT_FILE, layout_text
from arc_tvc_sim.recorder import message_definitions, type_hash
from arc_tvc_sim.scene import (
    CHANNELS,
    SOURCES,
    SceneFeed,
    frame_transforms,
    scene_update,
    series_schema,
    write_scene,
)
from arc_tvc_tools.live_client import protobuf_decoder

from rosmsg_fill import fill

ROOT = Path(__file__).resolve().parents[1]
GEOMETRY = scene.CarGeometry.of(load_vehicle())
DLC = dlc_path()


def state(k: int, speed: float = 16.7) -> Measurement:
    """A car on the DLC at tick k (10 ms), steering and cambering a little."""
    x = 40.0 + speed * 0.01 * k
    p = DLC.preview(DLC.project(x, 0.0, 0.0).s)
    return Measurement(t=0.01 * k, x=float(p.x), y=float(p.y) + 0.2, psi=float(p.psi),
                       vx=speed, vy=0.1, r=0.05, ax=0.0, ay=1.0, omega=np.full(4, 50.0),
                       delta_f=0.01 * math.sin(k / 10), gamma_r=0.02, mu_estimate=0.5)


def decode_scene(payload: bytes):
    return protobuf_decoder('foxglove.SceneUpdate', SceneUpdate.get_schema().data)(payload)


def test_markers_are_the_entities_primitives():
    m = state(3)
    car = scene.car(m, GEOMETRY, 30_000_000)
    markers = convert.marker_array([car]).markers
    assert [mk.type for mk in markers] == [Marker.CUBE] + [Marker.CYLINDER] * 4
    assert [mk.id for mk in markers] == list(range(5)) and {mk.ns for mk in markers} == {'car'}
    wheels = car.solids[1]
    for mk, p, q in zip(markers[1:], wheels.position, wheels.orientation):
        got = mk.pose
        np.testing.assert_allclose([got.position.x, got.position.y, got.position.z], p)
        np.testing.assert_allclose([got.orientation.x, got.orientation.y, got.orientation.z,
                                    got.orientation.w], q)
        assert convert.stamp_ns(mk.header) == 30_000_000 and mk.header.frame_id == 'map'
    course = scene.course_entity(dlc_path(), scene.course_cones(), 0)
    markers = convert.marker_array([course]).markers
    n = len(scene.course_cones())
    assert [mk.type for mk in markers] == [Marker.CYLINDER] * n + [Marker.LINE_STRIP]
    line = course.lines[0].points
    assert len(markers[-1].points) == len(line)
    assert markers[-1].points[-1].x == pytest.approx(line[-1, 0])


def test_a_scene_update_decodes_to_the_entitys_primitives():
    m = state(4)
    car = scene.car(m, GEOMETRY, 40_000_000)
    update = decode_scene(scene_update(car).encode())
    (entity,) = update.entities
    assert entity.id == 'car' and entity.frame_id == 'map'
    assert entity.timestamp.seconds * 10 ** 9 + entity.timestamp.nanos == 40_000_000
    body = car.solids[0]
    (cube,) = entity.cubes
    np.testing.assert_allclose([cube.pose.position.x, cube.pose.position.y, cube.size.x],
                               [body.position[0, 0], body.position[0, 1], body.size[0, 0]])
    assert len(entity.cylinders) == 4
    assert all(c.top_scale == 1.0 for c in entity.cylinders)
    cones = decode_scene(scene_update(scene.course_entity(None, scene.course_cones(), 0))
                         .encode()).entities[0]
    assert len(cones.cylinders) == len(scene.course_cones())
    assert all(c.top_scale == 0.0 and c.bottom_scale == 1.0 for c in cones.cylinders)


def test_the_prediction_read_from_the_cdr_is_the_deserialized_one():
    rng = np.random.default_rng(20261218)
    for _ in range(100):
        # Random strings everywhere shift every alignment; up to 30 predicted poses.
        msg = fill(MpcStatus, rng, seq_len=int(rng.integers(0, 31)))
        if rng.random() < 0.5:   # one frame_id for all, as the MPC sends: read at one stride
            frame = msg.predicted_path.header.frame_id
            for pose in msg.predicted_path.poses:
                pose.header.frame_id = frame
        raw = serialize_message(msg)
        stamp, xy = convert.prediction_of_cdr(raw)
        ref = deserialize_message(raw, MpcStatus)
        assert stamp == convert.stamp_ns(ref.header)
        np.testing.assert_array_equal(xy.reshape(-1, 2), np.column_stack(
            convert.path_points(ref.predicted_path)).reshape(-1, 2))
    with pytest.raises(ValueError, match='truncated'):
        convert.prediction_of_cdr(raw[:len(raw) // 2])


@pytest.mark.parametrize('cls', [VehicleState, PlantTruth, WheelCommand, StepTiming])
def test_the_cdr_reader_reads_what_rclpy_deserializes(cls):
    rng = np.random.default_rng(20261219)
    reader = convert.CdrReader(cls)
    for _ in range(50):
        raw = serialize_message(fill(cls, rng))
        got, ref = reader(raw), deserialize_message(raw, cls)
        assert (got.header.stamp.sec, got.header.stamp.nanosec, got.header.frame_id) == (
            ref.header.stamp.sec, ref.header.stamp.nanosec, ref.header.frame_id)
        for name in list(cls.get_fields_and_field_types())[1:]:
            a, b = getattr(got, name), getattr(ref, name)
            assert (list(a) == list(b)) if isinstance(a, tuple) else a == b, name
    with pytest.raises(ValueError, match='truncated'):
        reader(raw[:len(raw) // 2])
    with pytest.raises(ValueError, match='not read'):
        convert.CdrReader(MpcStatus)


def test_frame_transforms_are_map_to_base_link():
    m = state(5)
    msg = frame_transforms(50_000_000, *scene.base_link(m))
    tf = protobuf_decoder('foxglove.FrameTransforms', FrameTransforms.get_schema().data)(
        msg.encode()).transforms[0]
    assert (tf.parent_frame_id, tf.child_frame_id) == ('map', 'base_link')
    assert (tf.translation.x, tf.translation.y) == (m.x, m.y)
    assert 2.0 * math.atan2(tf.rotation.z, tf.rotation.w) == pytest.approx(m.psi)


def test_the_feed_draws_the_car_and_the_series_at_their_rates():
    feed = SceneFeed(load_vehicle(), scene.course_cones(), scene_hz=25.0, series_hz=50.0)
    assert [feed.outputs(tp.STATE, 10_000_000 * k) for k in range(5)] == [
        ('car', 'transforms', 'vehicle'), (), ('vehicle',), (), ('car', 'transforms', 'vehicle')]
    assert [feed.outputs(tp.MPC_STATUS, 20_000_000 * k) for k in range(3)] == [
        ('prediction',), (), ('prediction',)]
    assert feed.outputs(tp.PATH, 123) == ('course',)


def test_the_feed_draws_the_car_of_a_state_and_its_errors_to_the_path():
    feed = SceneFeed(load_vehicle(), scene.course_cones(), scene_hz=50.0, series_hz=100.0)
    (course,) = feed.step(tp.PATH, convert.path_message(dlc_path()))
    assert course[0] == 'course' and len(course[1].lines) == 1
    out = [feed.step(tp.STATE, convert.state_message(state(k), 10_000_000 * k))
           for k in range(4)]
    assert [[key for key, _ in o] for o in out] == [['car', 'transforms', 'vehicle'],
                                                    ['vehicle']] * 2
    e_y = path_errors(dlc_path(), *np.array([[state(k).x, state(k).y, state(k).psi]
                                             for k in range(4)]).T)[0]
    np.testing.assert_allclose([o[-1][1]['e_y'] for o in out], e_y)


def test_a_bad_path_or_pose_is_drawn_as_nothing_and_counted():
    feed = SceneFeed(load_vehicle(), None)
    path = convert.path_message(dlc_path())
    path.poses[5].pose.position.x = math.nan
    assert feed.step(tp.PATH, path) == []
    bad = convert.state_message(state(0), 0)
    bad.x = math.nan
    assert [key for key, _ in feed.step(tp.STATE, bad)] == ['vehicle']
    assert feed.skipped == {tp.PATH: 1, tp.STATE: 1}


def write_bag(bag_dir: Path, n: int) -> list[Measurement]:
    """A bag as the recorder writes it: the DLC path, n states and MPC statuses (every 2nd)."""
    topics = {tp.PATH: 'nav_msgs/msg/Path', tp.STATE: 'arc_tvc_msgs/msg/VehicleState',
              tp.MPC_STATUS: 'arc_tvc_msgs/msg/MpcStatus'}
    defs = message_definitions(list(topics.values()))
    bag = BagWriter(bag_dir, 4096, {'scenario': 'dlc_60_wet', 'config': 'afs_tvc_ac',
                                    'mode': 'lockstep', 'reference': 'scenario'})
    cid = {t: bag.add_topic('/' + t, n_, defs[n_], [], type_hash(n_))
           for t, n_ in topics.items()}
    bag.write(cid[tp.PATH], 0, serialize_message(convert.path_message(dlc_path())))
    states = [state(k) for k in range(n)]
    for k, m in enumerate(states):
        bag.write(cid[tp.STATE], 10_000_000 * k,
                  serialize_message(convert.state_message(m, 10_000_000 * k)))
        if k % 2 == 0:
            status = MpcStatus(header=convert.header(10_000_000 * k, 'map'))
            status.predicted_path = convert.path_message(dlc_path())
            status.predicted_path.poses = status.predicted_path.poses[400:416]
            status.predicted_beta = status.predicted_r = [0.0] * 16
            bag.write(cid[tp.MPC_STATUS], 10_000_000 * k, serialize_message(status))
    bag.close()
    return states


def test_the_scene_file_of_a_bag_has_the_car_of_each_state_at_its_log_time(tmp_path):
    states = write_bag(tmp_path / 'bag', 100)
    result = write_scene(tmp_path / 'bag', tmp_path / 'scene.mcap')
    # The car and the prediction at 25 Hz: every fourth state, every second MPC status; the
    # series at 50 Hz.
    assert result['messages'] == {'course': 2, 'car': 25, 'transforms': 25, 'vehicle': 50,
                                  'prediction': 25}
    got: dict[str, list] = {}
    with (tmp_path / 'scene.mcap').open('rb') as f:
        for schema, channel, message in make_reader(f).iter_messages(log_time_order=True):
            got.setdefault(channel.topic, []).append((schema, message))
    cars = got[CHANNELS['car']]
    assert [msg.log_time for _, msg in cars] == [10_000_000 * k for k in range(0, 100, 4)]
    decode = protobuf_decoder(cars[0][0].name, cars[0][0].data)
    for (_, msg), m in zip(cars, states[::4]):
        entity = decode(msg.data).entities[0]
        wheels = scene.car(m, GEOMETRY, 0).solids[1].position
        np.testing.assert_allclose([[c.pose.position.x, c.pose.position.y]
                                    for c in entity.cylinders], wheels[:, :2])
    courses = got[CHANNELS['course']]
    first = decode(courses[0][1].data).entities[0]
    assert len(first.cylinders) == len(scene.course_cones()) and not first.lines
    assert len(decode(courses[1][1].data).entities[0].lines) == 1
    schema, _ = got[CHANNELS['vehicle']][0]
    assert (schema.encoding, schema.name) == ('ros2msg', 'arc_tvc_scene/msg/VehicleSeries')
    decode = DecoderFactory().decoder_for('cdr', schema)
    series = [decode(msg.data) for _, msg in got[CHANNELS['vehicle']]]
    assert [s.t for s in series] == pytest.approx([m.t for m in states[::2]])
    e_y = path_errors(DLC, *np.array([[m.x, m.y, m.psi] for m in states[::2]]).T)[0]
    np.testing.assert_allclose([s.e_y for s in series], e_y)


def test_the_committed_layout_is_the_generated_one():
    assert (ROOT / LAYOUT_FILE).read_text() == layout_text()
    data = json.loads(layout_text())
    named = set()

    def ids(tree):
        if isinstance(tree, str):
            named.add(tree)
        else:
            ids(tree['first'])
            ids(tree['second'])
    ids(data['layout'])
    assert named == set(data['configById'])
    # Every plotted value is a field of a series the live view and the scene file serve.
    series = {CHANNELS[key]: fields for key, fields in scene.SERIES.items()}
    plotted = [p['value'] for c in data['configById'].values() for p in c.get('paths', [])]
    assert len(plotted) == 13
    for value in plotted:
        topic, _, name = value.partition('.')
        assert name in series[topic], value
    assert data['configById']['Table!state']['topicPath'] == '/vehicle/state'


def test_the_docs_channel_table_lists_the_scene_channels_and_their_sources():
    from test_docs_tables import code, table_with
    rows = table_with((ROOT / 'docs' / 'live.md').read_text(), 'channel', 'encoding, schema')
    listed = {code(r['channel']): r for r in rows[1:]}   # the first row: the graph's topics
    assert set(listed) == set(CHANNELS.values())
    for key, channel in CHANNELS.items():
        sources = {t for t, keys in SOURCES.items() if key in keys}
        assert all(f'`{t}`' in listed[channel]['from'] for t in sources), channel
        if key in scene.SERIES:
            assert series_schema(key).name in listed[channel]['encoding, schema']
