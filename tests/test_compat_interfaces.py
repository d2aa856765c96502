"""tf2_msgs and ackermann_msgs are the upstream Jazzy interfaces, wherever they come from.

Where the ROS installation lacks them (the PyPI wheels) ros_ws/compat builds stand-ins; this
checks that whatever is installed has the upstream definitions: the type description hashes
(RIHS01, what DDS and rosbag2 compare) against an independent computation of the upstream
definitions (rosbags' Jazzy type store for tf2_msgs; for ackermann_msgs, rosbags on the
upstream 2.0.2 .msg files, whose hashes are the constants below), and the fields of the
service and the action against the upstream text.
"""

import json
import re
from pathlib import Path

import pytest
from ament_index_python.packages import get_package_share_directory
from rosbags.typesys import Stores, get_typestore

ACKERMANN_RIHS01 = {
    'ackermann_msgs/msg/AckermannDrive':
        'RIHS01_acf287a224a947dd1b0b87d6d76cdb73f497b0237b8fc73be2173b2ebbb82c99',
    'ackermann_msgs/msg/AckermannDriveStamped':
        'RIHS01_48ca7612a08d3bb72744fd98b71b7cf2ea24c6ad50fa4e1aa0bbad963c90d8cf',
}
"""RIHS01 of the upstream ros-drivers/ackermann_msgs 2.0.2 (ros2 branch) messages, computed
with rosbags from the upstream .msg files."""

UPSTREAM_FIELDS = {
    'tf2_msgs/srv/FrameGraph': ['---', 'string frame_yaml'],
    'tf2_msgs/action/LookupTransform': [
        'string target_frame', 'string source_frame', 'builtin_interfaces/Time source_time',
        'builtin_interfaces/Duration timeout', 'builtin_interfaces/Time target_time',
        'string fixed_frame', 'bool advanced', '---', 'geometry_msgs/TransformStamped transform',
        'tf2_msgs/TF2Error error', '---'],
}
"""The fields of the upstream ros2/geometry2 Jazzy service and action, comments dropped."""


def installed_hash(type_name: str) -> str:
    package, kind, name = type_name.split('/')
    share = Path(get_package_share_directory(package))
    description = json.loads((share / kind / f'{name}.json').read_text())
    return description['type_hashes'][0]['hash_string']


def fields(text: str) -> list[str]:
    lines = (re.sub(r'#.*', '', line).strip() for line in text.splitlines())
    return [re.sub(r'\s+', ' ', line) for line in lines if line]


@pytest.mark.parametrize('type_name', ['tf2_msgs/msg/TFMessage', 'tf2_msgs/msg/TF2Error'])
def test_tf2_messages_hash_like_the_jazzy_type_store(type_name):
    assert installed_hash(type_name) == get_typestore(Stores.ROS2_JAZZY).hash_rihs01(type_name)


@pytest.mark.parametrize('type_name', sorted(ACKERMANN_RIHS01))
def test_ackermann_messages_hash_like_the_upstream_definitions(type_name):
    assert installed_hash(type_name) == ACKERMANN_RIHS01[type_name]


@pytest.mark.parametrize('type_name', sorted(UPSTREAM_FIELDS))
def test_tf2_service_and_action_have_the_upstream_fields(type_name):
    package, kind, name = type_name.split('/')
    text = (Path(get_package_share_directory(package)) / kind / f'{name}.{kind}').read_text()
    assert fields(text) == UPSTREAM_FIELDS[type_name]


def test_the_messages_import_and_carry_the_upstream_fields():
    from ackermann_msgs.msg import AckermannDriveStamped
    from tf2_msgs.msg import TFMessage

    assert list(TFMessage.get_fields_and_field_types()) == ['transforms']
    drive = AckermannDriveStamped().drive
    assert list(drive.get_fields_and_field_types()) == [
        'steering_angle', 'steering_angle_velocity', 'speed', 'acceleration', 'jerk']
