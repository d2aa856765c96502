"""The live view beside a lockstep run: what Foxglove clients and rviz see; it changes nothing.

Clients speak the protocol themselves (``foxglove.sdk.v1`` over ``websockets``,
tools/arc_tvc_tools/live_client.py) and decode from what the server advertises only; the rviz
side is an rclpy subscriber in this process. The recorded run is the reference.
"""

import math
import os
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
import rclpy
import yaml
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.signals import SignalHandlerOptions
from test_graph_stack import DETERMINISTIC
from visualization_msgs.msg import Marker, MarkerArray

from arc_tvc_core.vehicle import load_vehicle
from arc_tvc_ros import convert
from arc_tvc_ros import topics as tp
from arc_tvc_ros.qos import markers_qos, path_qos
from arc_tvc_ros.runtime import dds_env
from arc_tvc_sim.bag import compare_payloads, payloads, read_messages
from arc_tvc_sim.core.iso3888 import Footprint
from arc_tvc_sim.core.scenario import load_scenario, scenario_dir
from arc_tvc_sim.core.scene import course_cones
from arc_tvc_sim.graph import Graph, node_parameters, run_graph
from arc_tvc_sim.live import live_parameters
from arc_tvc_sim.scene import CHANNELS, SCENE_HZ
from arc_tvc_tools.live_client import LiveClient, live_url

ROOT = Path(__file__).resolve().parents[1]
CONFIG = 'afs_tvc_ac'
DURATION = 3.0
ODOM = '/vehicle/odom'
LATER = (ODOM, '/timing', '/diagnostics')
"""Channels the first clients do not subscribe to (the live view does not hear them yet)."""


def short_scenario(tmp_path: Path) -> Path:
    """dlc_60_wet cut to DURATION seconds: the DLC's course, 300 ticks."""
    data = yaml.safe_load((scenario_dir() / 'dlc_60_wet.yaml').read_text())
    data.update(name='short_live', duration=DURATION)
    path = tmp_path / 'short_live.yaml'
    path.write_text(yaml.safe_dump(data))
    return path


class MarkerListener:
    """rviz's side: the two marker topics, in this process (its own context and thread)."""

    def __init__(self) -> None:
        os.environ.update(dds_env(os.environ))
        self.context = Context()
        rclpy.init(context=self.context, signal_handler_options=SignalHandlerOptions.NO,
                   domain_id=int(os.environ['ROS_DOMAIN_ID']))
        self.node = rclpy.create_node('rviz_stand_in', context=self.context)
        self.scene: list[MarkerArray] = []
        self.course: list[MarkerArray] = []
        self.node.create_subscription(MarkerArray, tp.VIZ_SCENE, self.scene.append,
                                      markers_qos())
        self.node.create_subscription(MarkerArray, tp.VIZ_COURSE, self.course.append,
                                      path_qos())
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._spin, daemon=True)
        self._thread.start()

    def _spin(self) -> None:
        while not self._stop.is_set():
            self.executor.spin_once(timeout_sec=0.05)

    def close(self) -> None:
        self._stop.set()
        self._thread.join(5.0)
        self.executor.shutdown()
        self.node.destroy_node()
        self.context.try_shutdown()


@pytest.fixture(scope='module')
def runs(tmp_path_factory):
    """The same short lockstep run without the live view, and with it and four clients.

    From before the start: a client reading every channel but three (``LATER``), a stalled one
    on the same channels (subscribed, never reading), and one on ``/vehicle/odom`` only that
    leaves at 50 % of the run; at 30 % a fourth subscribes to all but ``/vehicle/odom``. So the
    live view starts its readers of ``timing`` and ``/diagnostics`` mid-run and ends its reader
    of ``vehicle/odom`` mid-run. rviz's stand-in subscribes to the markers before the start.
    """
    tmp = tmp_path_factory.mktemp('live')
    scenario = load_scenario(short_scenario(tmp))
    run_graph(node_parameters(scenario, CONFIG, bag=tmp / 'plain' / 'bag'), tmp / 'plain')
    params = node_parameters(scenario, CONFIG, bag=tmp / 'live' / 'bag')
    params.update(live_parameters(scenario, 'lockstep', 0))
    clients: dict[str, LiveClient] = {}
    url = ['']
    left = threading.Event()

    def progress(fraction: float) -> None:
        # On the graph's log thread: a client starting or leaving must not hold it up.
        if fraction >= 0.3 and 'late' not in clients:
            clients['late'] = LiveClient(url[0], wanted=lambda t: t != ODOM)
            threading.Thread(target=clients['late'].start, daemon=True).start()
        if fraction >= 0.5 and not left.is_set():
            left.set()
            threading.Thread(target=clients['left'].stop, daemon=True).start()

    markers = MarkerListener()
    try:
        with Graph(params, tmp / 'live', progress=progress) as graph:
            graph.wait_ready()
            url[0] = live_url(tmp / 'live')
            clients['reader'] = LiveClient(url[0], wanted=lambda t: t not in LATER).start()
            clients['stalled'] = LiveClient(url[0], wanted=lambda t: t not in LATER,
                                            stall=True).start()
            clients['left'] = LiveClient(url[0], wanted=lambda t: t == ODOM).start()
            deadline = time.monotonic() + 10.0
            while markers.node.count_publishers(tp.VIZ_COURSE) == 0 and \
                    time.monotonic() < deadline:
                time.sleep(0.05)
            graph.run()
            time.sleep(1.0)   # the reader takes what is still on its way
        for client in clients.values():
            client.stop()
    finally:
        markers.close()
    return tmp / 'plain' / 'bag', tmp / 'live' / 'bag', clients, markers


def recorded_states(bag: Path) -> dict[int, object]:
    return {convert.stamp_ns(m.header): m for _, _, m in read_messages(bag, ['/vehicle/state'])}


def test_a_lockstep_run_records_the_same_with_the_live_view_and_its_clients(runs):
    plain, live, clients, _ = runs
    assert clients['reader'].error is None and clients['stalled'].error is None
    a, b = payloads(plain), payloads(live)
    assert compare_payloads(a, b, DETERMINISTIC) == {t: 'identical' for t in DETERMINISTIC}
    assert len(a[tp.STATE]) == round(DURATION * 100)


def test_a_client_decodes_the_state_channel_as_recorded(runs):
    _, live, clients, _ = runs
    reader = clients['reader']
    assert reader.channels['/vehicle/state']['encoding'] == 'cdr'
    assert reader.channels['/vehicle/state']['schemaEncoding'] == 'ros2msg'
    decode = reader.decoder('/vehicle/state')
    states = recorded_states(live)
    got = reader.messages['/vehicle/state']
    # Best-effort readers on a loaded machine may lose some; most arrive.
    assert len(got) >= len(states) // 2
    for log_time, payload in got:
        msg = decode(payload)
        stamp = msg.header.stamp.sec * 10 ** 9 + msg.header.stamp.nanosec
        assert log_time == stamp
        ref = states[stamp]
        assert [msg.x, msg.y, msg.psi, msg.vx, msg.delta_f] == [ref.x, ref.y, ref.psi, ref.vx,
                                                                 ref.delta_f]
    # The server's time: the plant's, up to the end time of the last /clock.
    assert reader.times and max(reader.times) == round(DURATION * 1e9)


def test_the_scene_car_stands_where_the_recorded_state_says_at_the_same_stamp(runs):
    _, live, clients, _ = runs
    reader = clients['reader']
    states = recorded_states(live)
    fp, vehicle = Footprint(), load_vehicle()
    cars = reader.messages[CHANNELS['car']]
    assert reader.channels[CHANNELS['car']]['schemaName'] == 'foxglove.SceneUpdate'
    assert len(cars) >= len(states) // 8   # every fourth state, most of them arriving
    decode = reader.decoder(CHANNELS['car'])
    for log_time, payload in cars:
        (entity,) = decode(payload).entities
        stamp = entity.timestamp.seconds * 10 ** 9 + entity.timestamp.nanos
        assert stamp == log_time and stamp % round(1e9 / SCENE_HZ) == 0
        m = states[stamp]
        (body,) = entity.cubes
        q = body.pose.orientation
        assert 2.0 * math.atan2(q.z, q.w) == pytest.approx(m.psi, abs=1e-12)
        dx = 0.5 * (fp.to_front - fp.to_rear)
        assert body.pose.position.x == pytest.approx(m.x + dx * math.cos(m.psi), abs=1e-9)
        assert body.pose.position.y == pytest.approx(m.y + dx * math.sin(m.psi), abs=1e-9)
        front_left = entity.cylinders[0].pose
        x, y = vehicle.wheel_positions()[0]
        assert front_left.position.x == pytest.approx(
            m.x + x * math.cos(m.psi) - y * math.sin(m.psi), abs=1e-9)
    transforms = reader.messages[CHANNELS['transforms']]
    decode = reader.decoder(CHANNELS['transforms'])
    for _, payload in transforms:
        (tf,) = decode(payload).transforms
        m = states[tf.timestamp.seconds * 10 ** 9 + tf.timestamp.nanos]
        assert (tf.translation.x, tf.translation.y) == (m.x, m.y)


def test_the_series_and_the_prediction_arrive_decodable(runs):
    _, _, clients, _ = runs
    reader = clients['reader']
    series = [reader.decoder(CHANNELS['allocator'])(p)
              for _, p in reader.messages[CHANNELS['allocator']]]
    assert series and all(s.mode in (1.0, 2.0, 3.0) for s in series)
    (prediction,) = reader.decoder(CHANNELS['prediction'])(
        reader.messages[CHANNELS['prediction']][-1][1]).entities
    assert len(prediction.lines[0].points) >= 2


def test_clients_that_join_late_leave_early_or_stall(runs):
    _, live, clients, _ = runs
    states = len(recorded_states(live))
    left = clients['left']
    assert left.error is None and 0 < left.counts[ODOM] < states
    assert set(left.counts) == {ODOM}
    late = clients['late']
    assert late.error is None
    (course,) = late.decoder(CHANNELS['course'])(
        late.messages[CHANNELS['course']][0][1]).entities
    assert len(course.cylinders) == len(course_cones())
    assert len(course.lines) == 1   # the reference path had arrived
    assert 0 < late.counts['/vehicle/state'] < states
    assert late.counts['/timing'] > 0 and ODOM not in late.counts
    # The stalled one read nothing once subscribed (before the start): the server kept what it
    # could for it and dropped the rest, and the run went on (the payloads are the same).
    assert clients['stalled'].error is None and clients['stalled'].counts['/vehicle/state'] == 0


def test_rviz_gets_the_car_and_the_latched_course_as_markers(runs):
    _, live, _, markers = runs
    assert markers.course, 'no course on viz/course'
    cones = [mk for mk in markers.course[-1].markers if mk.type == Marker.CYLINDER]
    assert len(cones) == len(course_cones())
    states = recorded_states(live)
    bodies = [mk for array in markers.scene for mk in array.markers
              if mk.ns == 'car' and mk.type == Marker.CUBE]
    assert bodies
    for mk in bodies:
        m = states[convert.stamp_ns(mk.header)]
        assert 2.0 * math.atan2(mk.pose.orientation.z, mk.pose.orientation.w) == \
            pytest.approx(m.psi, abs=1e-12)


def test_scripts_scene_writes_the_scene_beside_the_bag(runs):
    _, live, _, _ = runs
    scenario = ['--scenario', str(live.parents[1] / 'short_live.yaml')]
    proc = subprocess.run([sys.executable, str(ROOT / 'scripts' / 'scene'), str(live),
                           *scenario], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert (live.parent / 'scene.mcap').is_file()
    assert f'car {round(DURATION * SCENE_HZ)}' in proc.stdout
    again = subprocess.run([sys.executable, str(ROOT / 'scripts' / 'scene'), str(live),
                            *scenario], capture_output=True, text=True, timeout=120)
    assert again.returncode == 2 and 'exists already' in again.stderr


@pytest.fixture
def busy_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
        sock.bind(('127.0.0.1', 0))
        sock.listen()
        yield sock.getsockname()[1]


@pytest.mark.parametrize('command', ['run_sil', 'live'])
def test_a_port_in_use_is_one_line_naming_it_and_nothing_starts(busy_port, tmp_path, command):
    args = (['--live', str(busy_port), '--out', str(tmp_path / 'run')] if command == 'run_sil'
            else ['--port', str(busy_port)])
    proc = subprocess.run([sys.executable, str(ROOT / 'scripts' / command), *args],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and str(busy_port) in lines[0], proc.stderr
    assert not (tmp_path / 'run').exists()
    assert proc.stdout == ''
