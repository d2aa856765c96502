"""The MPC's path reader on serialized payloads equals rclpy's deserializer, in either endian.

Independent references: rclpy's own deserialization of the same bytes, and payloads written by
rosbags' CDR serializer (big endian too, which rclpy never writes).
"""

import time
from pathlib import Path

import numpy as np
import pytest
from ament_index_python.packages import get_package_share_directory
from nav_msgs.msg import Path as PathMsg
from rclpy.serialization import deserialize_message, serialize_message
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

from arc_tvc_core.path import ReferencePath
from arc_tvc_msgs.msg import Trajectory
from arc_tvc_ros import convert

pytestmark = pytest.mark.ros

SPEED = 30.0


def random_path(rng: np.random.Generator, n: int) -> ReferencePath:
    """A wavy forward path of n points with a random speed profile."""
    x = np.cumsum(rng.uniform(0.2, 2.0, n)) - 50.0
    y = np.cumsum(rng.normal(0.0, 0.05, n))
    return ReferencePath(x, y, rng.uniform(5.0, 40.0, n))


def path_msg(path: ReferencePath, frames: list[str]) -> PathMsg:
    """A nav_msgs/Path of ``path`` whose poses carry the frame ids ``frames`` (cycled)."""
    msg = convert.path_message(path)
    for i, pose in enumerate(msg.poses):
        pose.header.frame_id = frames[i % len(frames)]
    return msg


def assert_same(ours, reference) -> None:
    reason, path = ours
    ref_reason, ref_path = reference
    assert reason == ref_reason
    if ref_path is not None:
        for field in ('x', 'y', 'speed'):
            np.testing.assert_array_equal(getattr(path.preview(path.s), field),
                                          getattr(ref_path.preview(ref_path.s), field))


@pytest.mark.parametrize('seed', range(8))
def test_a_path_read_from_its_bytes_equals_the_deserialized_one(seed):
    rng = np.random.default_rng(seed)
    path = random_path(rng, int(rng.integers(2, 400)))
    # One frame id for all (read at one stride) or of every length mod 8 (pose by pose).
    frames = (['a' * int(rng.integers(0, 9))] if seed % 2 else
              ['map', '', 'odom', 'a' * int(rng.integers(0, 9)), 'base_link_7'])
    raw = serialize_message(path_msg(path, frames))
    assert_same(convert.path_reference_of_cdr(raw, False, SPEED),
                convert.path_reference(deserialize_message(raw, PathMsg), SPEED))


@pytest.mark.parametrize('seed', range(5))
def test_a_trajectory_read_from_its_bytes_equals_the_deserialized_one(seed):
    rng = np.random.default_rng(seed)
    path = random_path(rng, int(rng.integers(2, 400)))
    msg = convert.trajectory_message(path)
    msg.header.frame_id = 'map' + 'x' * int(rng.integers(0, 2))   # shifts the points' alignment
    raw = serialize_message(msg)
    assert_same(convert.path_reference_of_cdr(raw, True, SPEED),
                convert.path_reference(deserialize_message(raw, Trajectory), SPEED))


def test_what_the_path_checks_reject_is_rejected_from_the_bytes_too():
    x = np.array([0.0, 1.0, 1.0, 3.0])
    msg = convert.path_message(ReferencePath(np.array([0.0, 1.0, 2.0, 3.0]), x * 0, x * 0 + 1))
    msg.poses[2].pose.position.x = 1.0                           # a zero-length segment
    raw = serialize_message(msg)
    reason, _ = convert.path_reference_of_cdr(raw, False, SPEED)
    assert reason.kind == 'short_segment' and reason.field == 'poses[2].pose.position'
    msg.poses[2].pose.position.x = 2.0
    msg.header.frame_id = 'odom'
    reason, _ = convert.path_reference_of_cdr(serialize_message(msg), False, SPEED)
    assert reason.kind == 'wrong_frame'


def rosbags_store():
    store = get_typestore(Stores.ROS2_JAZZY)
    share = Path(get_package_share_directory('arc_tvc_msgs')) / 'msg'
    for name in ('TrajectoryPoint', 'Trajectory'):
        store.register(get_types_from_msg((share / f'{name}.msg').read_text(),
                                          f'arc_tvc_msgs/msg/{name}'))
    return store


@pytest.mark.parametrize('little_endian', [True, False])
def test_payloads_written_by_rosbags_read_the_same_in_either_endian(little_endian):
    rng = np.random.default_rng(7)
    store = rosbags_store()
    path = random_path(rng, 50)
    for trajectory, msg in ((False, path_msg(path, ['map', 'odom1'])),
                            (True, convert.trajectory_message(path))):
        raw = serialize_message(msg)
        typename = 'arc_tvc_msgs/msg/Trajectory' if trajectory else 'nav_msgs/msg/Path'
        theirs = bytes(store.serialize_cdr(store.deserialize_cdr(raw, typename), typename,
                                           little_endian=little_endian))
        assert theirs[1] == little_endian     # the encapsulation: CDR_LE 1, CDR_BE 0
        cls = Trajectory if trajectory else PathMsg
        assert_same(convert.path_reference_of_cdr(theirs, trajectory, SPEED),
                    convert.path_reference(deserialize_message(raw, cls), SPEED))


@pytest.mark.parametrize('trajectory', [False, True])
def test_a_truncated_or_garbage_payload_is_rejected_as_undecodable_never_raised(trajectory):
    path = random_path(np.random.default_rng(3), 6)
    msg = convert.trajectory_message(path) if trajectory else path_msg(path, ['map'])
    raw = serialize_message(msg)
    field = 'points' if trajectory else 'poses'
    for cut in range(len(raw)):
        reason, accepted = convert.path_reference_of_cdr(raw[:cut], trajectory, SPEED)
        assert accepted is None and reason.kind in ('undecodable', 'wrong_size'), cut
        assert reason.field == field
    garbage = np.random.default_rng(4).integers(0, 256, (200, 300), dtype=np.uint8)
    for row in garbage:
        raw = bytes([0, 1, 0, 0]) + row.tobytes()
        reason, accepted = convert.path_reference_of_cdr(raw, trajectory, SPEED)
        assert accepted is None and reason is not None


def test_a_10000_pose_path_is_read_without_building_a_python_object_per_pose(capsys):
    """Not a timed check: the figure is printed (docs/interfaces.md quotes it)."""
    n = 10_000
    x = np.linspace(-50.0, 950.0, n)
    path = ReferencePath(x, 2.0 * np.sin(x / 60.0), np.full(n, SPEED))
    raw = serialize_message(convert.path_message(path))
    start = time.perf_counter()
    reason, ours = convert.path_reference_of_cdr(raw, False, SPEED)
    read = time.perf_counter() - start
    start = time.perf_counter()
    reference = convert.path_reference(deserialize_message(raw, PathMsg), SPEED)
    deserialized = time.perf_counter() - start
    assert reason is None
    assert_same((reason, ours), reference)
    with capsys.disabled():
        print(f'\n10,000 poses: read from the bytes in {read * 1e3:.1f} ms, '
              f'deserialized and converted in {deserialized * 1e3:.0f} ms')
