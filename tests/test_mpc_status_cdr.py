"""The MPC's status payload, written as CDR by the MPC, is rclpy's serialization of it.

Independent reference: ``rclpy.serialization.serialize_message`` of the same MpcStatus built as
a message object, for random steps whose strings and horizons move every alignment. The two
payloads have the same encapsulation header and length and deserialize to equal messages;
their bytes are not compared, as rclpy leaves alignment padding uninitialized.
"""

from types import SimpleNamespace

import numpy as np
import pytest
from geometry_msgs.msg import PoseStamped
from rclpy.serialization import deserialize_message, serialize_message

from arc_tvc_core.validate import STATE_FRAME
from arc_tvc_msgs.msg import MpcStatus
from arc_tvc_ros import convert

pytestmark = pytest.mark.ros


def random_result(rng: np.random.Generator, n: int) -> SimpleNamespace:
    """An MpcResult's published fields: n predicted states, a status string of random length."""
    return SimpleNamespace(
        status='x' * int(rng.integers(0, 20)), solved=bool(rng.random() < 0.5),
        fallback=bool(rng.random() < 0.5), iterations=int(rng.integers(0, 200)),
        solve_time=rng.random(), slack=rng.random(), beta_bound=rng.random(),
        e_y=rng.normal(), e_psi=rng.normal(), predicted_xy=rng.normal(0.0, 100.0, (n, 2)),
        predicted=rng.normal(size=(n, 6)))


def reference(result: SimpleNamespace, config: str, ns: int) -> MpcStatus:
    """The same status as a message object, field by field of MpcStatus.msg."""
    msg = MpcStatus(config=config, solver_status=result.status, solved=result.solved,
                    fallback=result.fallback, iterations=result.iterations,
                    solve_time=result.solve_time, slack=result.slack,
                    beta_bound=result.beta_bound, e_y=result.e_y, e_psi=result.e_psi,
                    predicted_beta=result.predicted[:, 2].tolist(),
                    predicted_r=result.predicted[:, 3].tolist())
    msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(ns, 10 ** 9)
    msg.header.frame_id = STATE_FRAME
    msg.predicted_path.header = msg.header
    for x, y in result.predicted_xy.tolist():
        pose = PoseStamped(header=msg.header)
        pose.pose.position.x, pose.pose.position.y = x, y
        pose.pose.orientation.w = 1.0
        msg.predicted_path.poses.append(pose)
    return msg


def test_the_status_payload_is_rclpys_serialization_of_the_same_message():
    rng = np.random.default_rng(20261218)
    for trial in range(300):
        n = int(rng.integers(0, 3)) if trial < 30 else int(rng.integers(3, 160))
        result = random_result(rng, n)
        config = 'c' * int(rng.integers(0, 12))
        ns = int(rng.integers(0, 10 ** 12))
        ref = reference(result, config, ns)
        raw = convert.mpc_status_cdr(result, config, ns)
        expected = bytes(serialize_message(ref))
        assert (raw[:4], len(raw)) == (expected[:4], len(expected)), (trial, n)
        assert deserialize_message(raw, MpcStatus) == ref, (trial, n)


def test_the_status_payload_deserializes_to_the_step_it_was_written_from():
    rng = np.random.default_rng(20261219)
    result = random_result(rng, 100)
    msg = deserialize_message(convert.mpc_status_cdr(result, 'afs_tvc_ac', 1_230_000_000),
                              MpcStatus)
    assert (msg.header.stamp.sec, msg.header.stamp.nanosec) == (1, 230_000_000)
    assert msg.config == 'afs_tvc_ac' and msg.iterations == result.iterations
    np.testing.assert_array_equal(np.column_stack(convert.path_points(msg.predicted_path)),
                                  result.predicted_xy)
    np.testing.assert_array_equal(msg.predicted_r, result.predicted[:, 3])
