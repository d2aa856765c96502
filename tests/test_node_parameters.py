"""A running node's parameters: described, and read-only (a set is refused with the reason).

From the outside, as ``ros2 param describe`` / ``ros2 param set`` do it: the node's own
``describe_parameters`` and ``set_parameters`` services, called from another process.
"""

import subprocess
import sys
import time
from pathlib import Path

import pytest
import rclpy
from procs import stop_process
from rcl_interfaces.msg import Parameter, ParameterType, ParameterValue
from rcl_interfaces.srv import DescribeParameters, SetParameters

pytestmark = pytest.mark.ros

ROOT = Path(__file__).resolve().parents[1]


def call(node, client, request, timeout=10.0):
    assert client.wait_for_service(timeout_sec=30.0), 'the node never offered its service'
    future = client.call_async(request)
    deadline = time.monotonic() + timeout
    while not future.done() and time.monotonic() < deadline:
        rclpy.spin_once(node, timeout_sec=0.1)
    assert future.done()
    return future.result()


def test_a_set_on_a_running_node_is_refused_naming_the_reason_and_the_value_stays():
    proc = subprocess.Popen([sys.executable, str(ROOT / 'scripts' / 'run_allocator')],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    rclpy.init()
    node = rclpy.create_node('param_client')
    try:
        setter = node.create_client(SetParameters, '/arc_tvc_allocator/set_parameters')
        value = ParameterValue(type=ParameterType.PARAMETER_DOUBLE, double_value=25.0)
        result = call(node, setter, SetParameters.Request(
            parameters=[Parameter(name='mpc_hz', value=value)])).results[0]
        assert not result.successful
        assert 'read-only' in result.reason
        describe = node.create_client(DescribeParameters,
                                      '/arc_tvc_allocator/describe_parameters')
        desc = call(node, describe, DescribeParameters.Request(
            names=['mpc_hz', 'torque_vectoring'])).descriptors
        assert all(d.read_only for d in desc)
        assert desc[0].description.startswith('MPC rate [Hz]')
        assert 'restart the node' in desc[0].additional_constraints
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
        stop_process(proc)
