"""Every custom message crosses DDS between two processes with all fields intact."""

import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import rclpy
from procs import stop_process
from rclpy.qos import QoSProfile, ReliabilityPolicy

from rosmsg_fill import differences, fill, message_types

SEED = 20261212


def test_message_package_defines_the_stack_interfaces():
    expected = {'SteeringCommand', 'CamberCommand', 'YawMomentDemand', 'WheelCommand',
                'MpcStatus', 'VehicleState', 'PlantTruth', 'StepTiming'}
    assert expected <= set(message_types())


def test_fill_sets_every_field_differently_from_default():
    rng = np.random.default_rng(SEED)
    for cls in message_types().values():
        msg = fill(cls, rng)
        assert differences(msg, cls()), cls.__name__


@pytest.mark.ros
def test_every_message_type_arrives_intact_from_another_process():
    rng = np.random.default_rng(SEED)
    types = sorted(message_types().items())
    expected = {name: fill(cls, rng) for name, cls in types}
    received = {}
    publisher = subprocess.Popen([sys.executable, str(Path(__file__).with_name(
        'msg_publisher.py')), str(SEED)])
    rclpy.init()
    node = rclpy.create_node('msg_roundtrip_subscriber')
    try:
        qos = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)
        for name, cls in types:
            node.create_subscription(cls, f'/roundtrip/{name}',
                                     lambda msg, n=name: received.setdefault(n, msg), qos)
        deadline = time.monotonic() + 30.0
        while len(received) < len(types) and time.monotonic() < deadline:
            rclpy.spin_once(node, timeout_sec=0.1)
            assert publisher.poll() is None, 'publisher process died'
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
        stop_process(publisher)
    assert sorted(received) == [name for name, _ in types], 'some types never arrived'
    for name, msg in expected.items():
        assert differences(received[name], msg) == [], name
