"""The floor of one lockstep hop: an empty rclpy round trip between two processes.

Two processes with the nodes' DDS settings (:func:`arc_tvc_ros.runtime.init`) and executor
(rclpy's ``EventsExecutor``, as ``run_node`` spins it): a pinger publishes a
``VehicleState`` (the graph's largest per-tick message) on a reliable topic, an echo process
publishes it straight back from its callback, the pinger waits for it and sends the next one.
Nothing else runs in either process, so half the round trip is the least one hop of the graph
(publish, DDS, take, deserialize, callback) can cost on this machine.

    python -m arc_tvc_tools.ros_floor [--n 2000]      # prints the figures as JSON
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

PING, PONG = 'floor/ping', 'floor/pong'


def _node(name: str, echo: bool, n: int) -> None:
    import rclpy
    from rclpy.experimental import EventsExecutor

    from arc_tvc_msgs.msg import VehicleState
    from arc_tvc_ros.qos import reliable
    from arc_tvc_ros.runtime import init

    init()
    node = rclpy.create_node(name)
    qos = reliable(10)
    executor = EventsExecutor()
    executor.add_node(node)
    if echo:
        pub = node.create_publisher(VehicleState, PONG, qos)
        node.create_subscription(VehicleState, PING, pub.publish, qos)
        while rclpy.ok():
            executor.spin_once(timeout_sec=0.1)
        return
    pub = node.create_publisher(VehicleState, PING, qos)
    got = []
    node.create_subscription(VehicleState, PONG, lambda m: got.append(time.perf_counter()), qos)
    msg = VehicleState()
    deadline = time.monotonic() + 30.0
    while (pub.get_subscription_count() == 0 or node.count_publishers(PONG) == 0) and (
            time.monotonic() < deadline):
        executor.spin_once(timeout_sec=0.05)
    trips = []
    for i in range(n + 100):           # the first 100 are warm-up
        got.clear()
        t0 = time.perf_counter()
        pub.publish(msg)
        while not got:
            executor.spin_once(timeout_sec=1.0)
            if time.perf_counter() - t0 > 5.0:
                raise RuntimeError('floor: no echo within 5 s')
        if i >= 100:
            trips.append(got[0] - t0)
    ms = 1e3 * np.array(trips)
    print(json.dumps({'n': n, 'round_trip_p50_ms': float(np.percentile(ms, 50)),
                      'round_trip_p99_ms': float(np.percentile(ms, 99)),
                      'hop_p50_ms': float(np.percentile(ms, 50)) / 2.0}), flush=True)


def round_trip(n: int = 2000) -> dict:
    """Empty rclpy round trip between two processes: p50 / p99 [ms] and half of p50 (a hop)."""
    tools = str(Path(__file__).resolve().parents[1])
    env = {**os.environ, 'PYTHONPATH': os.pathsep.join(
        [tools, *filter(None, [os.environ.get('PYTHONPATH')])])}
    cmd = [sys.executable, '-m', 'arc_tvc_tools.ros_floor']
    echo = subprocess.Popen([*cmd, '--echo'], env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True)
    try:
        out = subprocess.run([*cmd, '--n', str(n)], env=env, capture_output=True, text=True,
                             timeout=120.0, check=False)
    finally:
        echo.terminate()
        echo.wait(10.0)
    if out.returncode:
        raise RuntimeError(f'floor: the pinger failed: {out.stderr.strip()[-500:]}')
    return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--n', type=int, default=2000, help='round trips measured')
    parser.add_argument('--echo', action='store_true', help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.echo:
        _node('arc_tvc_floor_echo', True, 0)
    else:
        _node('arc_tvc_floor_ping', False, args.n)


if __name__ == '__main__':
    main()
