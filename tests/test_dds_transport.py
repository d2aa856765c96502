"""The graph's nodes talk over UDP without Fast DDS's shared-memory transport (docs/sil.md)."""

import os
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from procs import stop_process

from arc_tvc_ros.runtime import DDS_PROFILE, dds_env

pytestmark = pytest.mark.ros

# A node with a publisher and a matched subscription, then the shared-memory segments it maps.
PROBE = """
import time
import rclpy
from std_msgs.msg import String
rclpy.init()
node = rclpy.create_node('arc_tvc_dds_probe')
pub = node.create_publisher(String, 'arc_tvc_dds_probe', 10)
sub = node.create_subscription(String, 'arc_tvc_dds_probe', lambda _: None, 10)
deadline = time.monotonic() + 10.0
while pub.get_subscription_count() < 1 and time.monotonic() < deadline:
    rclpy.spin_once(node, timeout_sec=0.1)
assert pub.get_subscription_count() == 1, 'the probe did not match itself'
with open('/proc/self/maps') as maps:
    print(sum('/dev/shm/fastrtps' in line for line in maps))
node.destroy_node()
rclpy.shutdown()
"""


def shm_mappings(env: dict[str, str]) -> int:
    out = subprocess.run([sys.executable, '-c', PROBE], env=env, capture_output=True,
                         text=True, timeout=60, check=True)
    return int(out.stdout.split()[-1])


def default_env(discovery_range: str) -> dict[str, str]:
    """Our environment without any DDS transport setting, under ``discovery_range``."""
    env = {k: v for k, v in os.environ.items()
           if k not in ('FASTRTPS_DEFAULT_PROFILES_FILE', 'FASTDDS_BUILTIN_TRANSPORTS')}
    return {**env, 'ROS_AUTOMATIC_DISCOVERY_RANGE': discovery_range}


def test_dds_env_leaves_no_shared_memory_segment_where_rmw_would_map_one():
    localhost = default_env('LOCALHOST')
    # The control: rmw_fastrtps uses shared memory under LOCALHOST, even when asked for UDP.
    assert shm_mappings(localhost) > 0
    assert shm_mappings({**localhost, 'FASTDDS_BUILTIN_TRANSPORTS': 'UDPv4'}) > 0
    assert shm_mappings({**localhost, **dds_env(localhost)}) == 0
    subnet = default_env('SUBNET')
    assert shm_mappings({**subnet, **dds_env(subnet)}) == 0


def test_a_node_started_without_our_scripts_maps_no_shared_memory_segment():
    """Each node applies dds_env itself at init, however it is started (here: python -m)."""
    proc = subprocess.Popen([sys.executable, '-m', 'arc_tvc_allocator.node', '--ros-args',
                             '-p', 'mode:=realtime'], env=default_env('LOCALHOST'),
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        for line in proc.stdout:   # its start-up gate polls DDS: the participant is up
            if 'waiting for' in line:
                break
        maps = Path(f'/proc/{proc.pid}/maps').read_text()
        assert 'libfastrtps' in maps   # the control: DDS is loaded
        assert '/dev/shm/fastrtps' not in maps
    finally:
        stop_process(proc)


def test_dds_env_keeps_the_users_own_transport_settings():
    assert dds_env({'ROS_AUTOMATIC_DISCOVERY_RANGE': 'LOCALHOST'}) == {
        'FASTRTPS_DEFAULT_PROFILES_FILE': str(DDS_PROFILE),
        'ROS_AUTOMATIC_DISCOVERY_RANGE': 'SYSTEM_DEFAULT'}
    assert dds_env({}) == dds_env({'ROS_AUTOMATIC_DISCOVERY_RANGE': 'LOCALHOST'})
    assert dds_env({'ROS_AUTOMATIC_DISCOVERY_RANGE': 'SUBNET'}) == {
        'FASTDDS_BUILTIN_TRANSPORTS': 'UDPv4'}
    assert dds_env({'FASTRTPS_DEFAULT_PROFILES_FILE': '/my/profile.xml'}) == {}
    assert dds_env({'FASTDDS_BUILTIN_TRANSPORTS': 'SHM'}) == {}


def test_the_profile_is_udp_on_the_loopback_only():
    ns = {'f': 'http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles'}
    root = ET.parse(DDS_PROFILE).getroot()
    types = [t.text for t in root.iterfind('.//f:transport_descriptor/f:type', ns)]
    assert types == ['UDPv4']
    assert root.find('.//f:participant/f:rtps/f:useBuiltinTransports', ns).text == 'false'
    assert [a.text for a in root.iterfind('.//f:interfaceWhiteList/f:address', ns)] == [
        '127.0.0.1']
