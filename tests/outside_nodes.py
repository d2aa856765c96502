#!/usr/bin/env python3
"""Nodes of an outside AV stack, written against arc-tvc's public interface only.

Each is an ordinary rclpy node: the message types of ``arc_tvc_msgs`` and the standard ones,
topic names as strings, the ROS default QoS (reliable, volatile, keep last 10) unless a test
asks for another, and ``use_sim_time`` where docs/interfaces.md says so. Nothing of arc-tvc's
Python packages is imported. Run as a separate process by tests/test_outside_interface.py:

    python tests/outside_nodes.py command steering --stamp state --record FILE
    python tests/outside_nodes.py command steering --bad --record FILE
    python tests/outside_nodes.py listen --record FILE [--durability transient_local]
    python tests/outside_nodes.py path --offset 1.0
    python tests/outside_nodes.py environment --grade 0.05 --wind -5 [--bad]

Every node writes one JSON line per message it published or received to ``--record`` (flushed,
so a test can read it while the node runs) and prints ``outside: up <name>`` once its endpoints
exist.
"""

from __future__ import annotations

import argparse
import json
import sys
import time

import rclpy
from ackermann_msgs.msg import AckermannDriveStamped
from builtin_interfaces.msg import Time
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Path
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.serialization import serialize_message
from rosgraph_msgs.msg import Clock
from std_msgs.msg import Header

from arc_tvc_msgs.msg import (
    CamberCommand,
    Environment,
    SteeringCommand,
    VehicleState,
    WheelCommand,
    YawMomentDemand,
)

DEFAULT_DEPTH = 10
"""The ROS default profile's history: what a user's node gets when it passes 10."""

CHANNELS = {
    # channel: (topic, message type, period of its ticks [ns], docs/interfaces.md "Topics")
    'steering': ('control/steering', SteeringCommand, 20_000_000),
    'ackermann': ('control/ackermann', AckermannDriveStamped, 20_000_000),
    'camber': ('control/camber', CamberCommand, 20_000_000),
    'yaw_moment': ('control/yaw_moment', YawMomentDemand, 20_000_000),
    'wheel_command': ('control/wheel_command', WheelCommand, 10_000_000),
}


# Each command rises with time, so that every tick's value is its own and the tick a value
# was computed for can be read back from it.

def steer(t: float) -> float:
    """Front road-wheel angle [rad] an outside lateral controller commands at time ``t`` [s]."""
    return 0.002 + 0.01 * t


def camber(t: float) -> float:
    """Rear camber [rad] commanded at ``t`` [s], inside gamma_max (0.0873 rad) for 5 s."""
    return -0.01 + 0.02 * t


def yaw_moment(t: float) -> tuple[float, float]:
    """Corrective yaw moment [N*m] and longitudinal force demand [N] at ``t`` [s]."""
    return 50.0 + 300.0 * t, 200.0


def wheel_torque(t: float) -> list[float]:
    """Motor torques [N*m] FL, FR, RL, RR at ``t`` [s], each wheel its own, inside T_max."""
    return [w + 10.0 * t for w in (20.0, 30.0, 40.0, 50.0)]


def value(channel: str, t: float) -> list[float]:
    """The command values of ``channel`` at ``t`` [s], as a list (the record's ``value``)."""
    if channel in ('steering', 'ackermann'):
        return [steer(t)]
    if channel == 'camber':
        return [camber(t)]
    if channel == 'yaw_moment':
        return list(yaw_moment(t))
    return wheel_torque(t)


BAD = ('nonfinite', 'out_of_range', 'wrong_frame', None)
"""What is wrong with the steering message sent before the good one on MPC tick k: BAD[k % 4]
(docs/sil.md, "Bad input"); on tick 1 a truncated payload is sent besides."""


def stamp_ns(stamp: Time) -> int:
    return stamp.sec * 1_000_000_000 + stamp.nanosec


def qos(depth: int, durability: str) -> QoSProfile:
    return QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=depth,
                      reliability=ReliabilityPolicy.RELIABLE,
                      durability=(DurabilityPolicy.TRANSIENT_LOCAL
                                  if durability == 'transient_local'
                                  else DurabilityPolicy.VOLATILE))


class Recorder:
    """JSON lines, flushed per line."""

    def __init__(self, path: str | None) -> None:
        self.file = open(path, 'a', encoding='utf-8') if path else None

    def write(self, **row) -> None:
        if self.file is not None:
            self.file.write(json.dumps(row) + '\n')
            self.file.flush()


class CommandNode(Node):
    """Answers every state on its channel's ticks with a command of ``value(channel, t)``.

    ``stamp``: ``state`` stamps the command with the state's stamp, ``now`` with the node's
    clock (``use_sim_time``: /clock), ``wall`` with the node's clock without ``use_sim_time``
    (wall time: the documented mistake); ``silent`` publishes nothing (a node whose publisher
    exists but that has not sent yet). ``bad`` (steering): before each tick's command a bad one
    of the same stamp (:data:`BAD`), as a buggy controller would send.
    """

    def __init__(self, channel: str, stamp: str, record: Recorder, bad: bool = False) -> None:
        super().__init__(f'outside_{channel}', parameter_overrides=[
            Parameter('use_sim_time', value=stamp != 'wall')])
        self.channel, self.stamp, self.record, self.bad = channel, stamp, record, bad
        topic, msg_type, self.period_ns = CHANNELS[channel]
        self.msg_type = msg_type
        self.pub = self.create_publisher(msg_type, topic, DEFAULT_DEPTH)
        if stamp != 'silent':
            self.create_subscription(VehicleState, 'vehicle/state', self.on_state,
                                     DEFAULT_DEPTH)

    def on_state(self, state: VehicleState) -> None:
        t_ns = stamp_ns(state.header.stamp)
        if t_ns % self.period_ns:
            return
        values = value(self.channel, t_ns * 1e-9)
        msg = self.msg_type()
        if self.stamp == 'state':
            msg.header.stamp = state.header.stamp
        else:
            msg.header.stamp = self.get_clock().now().to_msg()
        msg.header.frame_id = 'base_link'
        if self.channel == 'steering':
            msg.delta_f = values[0]
        elif self.channel == 'ackermann':
            msg.drive.steering_angle = values[0]
            msg.drive.speed = state.vx
        elif self.channel == 'camber':
            msg.gamma_r = values[0]
        elif self.channel == 'yaw_moment':
            msg.delta_mz, msg.fx_demand = values
        else:
            msg.torque = values
        if self.bad:
            self.send_bad(msg, t_ns // self.period_ns)
        self.pub.publish(msg)
        self.record.write(state_ns=t_ns, stamp_ns=stamp_ns(msg.header.stamp), value=values)

    def send_bad(self, good: SteeringCommand, k: int) -> None:
        """The bad messages of MPC tick ``k``, each recorded with what is wrong with it."""
        if k == 1:
            payload = serialize_message(good)
            self.pub.publish(payload[:len(payload) // 2])
            self.record.write(state_ns=stamp_ns(good.header.stamp), bad='truncated')
        kind = BAD[k % len(BAD)]
        if kind is None:
            return
        bad = SteeringCommand(header=Header(stamp=good.header.stamp,
                                            frame_id=good.header.frame_id),
                              delta_f=good.delta_f)
        if kind == 'nonfinite':
            bad.delta_f = float('nan')
        elif kind == 'out_of_range':
            bad.delta_f = 1.0   # rad: beyond the 30 deg steer limit
        else:
            bad.header.frame_id = 'odom'
        self.pub.publish(bad)
        self.record.write(state_ns=stamp_ns(good.header.stamp), bad=kind, value=[bad.delta_f])


class ListenNode(Node):
    """Records every ``vehicle/state`` (and ``/clock``) it receives, with the wall receive time."""

    def __init__(self, depth: int, durability: str, clock: bool, record: Recorder) -> None:
        super().__init__('outside_listener', parameter_overrides=[
            Parameter('use_sim_time', value=True)])
        self.record = record
        self.create_subscription(VehicleState, 'vehicle/state', self.on_state,
                                 qos(depth, durability))
        if clock:
            self.create_subscription(Clock, '/clock', self.on_clock, qos(depth, 'volatile'))

    def on_state(self, s: VehicleState) -> None:
        self.record.write(topic='vehicle/state', stamp_ns=stamp_ns(s.header.stamp),
                          wall=time.time(), x=s.x, y=s.y, psi=s.psi, vx=s.vx,
                          now_ns=self.get_clock().now().nanoseconds)

    def on_clock(self, c: Clock) -> None:
        self.record.write(topic='/clock', stamp_ns=stamp_ns(c.clock), wall=time.time())


class PathNode(Node):
    """Publishes the line y = ``offset`` as a ``nav_msgs/Path`` at 2 Hz.

    Poses every 0.5 m from x = -50 to 600 m in ``map``. Default QoS (volatile, keep last 10),
    as a planner that replans periodically does: the MPC takes the first message after it
    matched.
    """

    def __init__(self, offset: float) -> None:
        super().__init__('outside_path')
        self.msg = Path(header=Header(frame_id='map'))
        for i in range(1301):
            pose = PoseStamped(header=self.msg.header)
            pose.pose.position.x = -50.0 + 0.5 * i
            pose.pose.position.y = offset
            pose.pose.orientation.w = 1.0
            self.msg.poses.append(pose)
        self.pub = self.create_publisher(Path, 'planning/path', DEFAULT_DEPTH)
        self.create_timer(0.5, lambda: self.pub.publish(self.msg))


class EnvironmentNode(Node):
    """Publishes one ``arc_tvc_msgs/Environment`` latched, stamped 0.

    A constant grade and a wind along X; ``bad``: first the same with a NaN grade (it must be
    refused, naming the field).
    """

    def __init__(self, grade: float, wind: float, bad: bool, record: Recorder) -> None:
        super().__init__('outside_environment')
        self.pub = self.create_publisher(Environment, 'environment', qos(2, 'transient_local'))
        for value in ([float('nan')] if bad else []) + [grade]:
            msg = Environment(header=Header(frame_id='map'), grade_x=[0.0], grade=[value])
            msg.wind.x = wind
            self.pub.publish(msg)
            record.write(grade=value, wind=wind)


def main(argv: list[str]) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest='node', required=True)
    command = sub.add_parser('command')
    command.add_argument('channel', choices=sorted(CHANNELS))
    command.add_argument('--stamp', choices=['state', 'now', 'wall', 'silent'], default='state')
    command.add_argument('--bad', action='store_true')
    command.add_argument('--record')
    listen = sub.add_parser('listen')
    listen.add_argument('--depth', type=int, default=DEFAULT_DEPTH)
    listen.add_argument('--durability', choices=['volatile', 'transient_local'],
                        default='volatile')
    listen.add_argument('--clock', action='store_true')
    listen.add_argument('--record')
    path = sub.add_parser('path')
    path.add_argument('--offset', type=float, required=True)
    path.add_argument('--record', help='unused: a planner receives nothing')
    environment = sub.add_parser('environment')
    environment.add_argument('--grade', type=float, required=True)
    environment.add_argument('--wind', type=float, default=0.0)
    environment.add_argument('--bad', action='store_true')
    environment.add_argument('--record')
    args = parser.parse_args(argv)

    rclpy.init()
    record = Recorder(args.record)
    if args.node == 'command':
        node = CommandNode(args.channel, args.stamp, record, args.bad)
    elif args.node == 'listen':
        node = ListenNode(args.depth, args.durability, args.clock, record)
    elif args.node == 'environment':
        node = EnvironmentNode(args.grade, args.wind, args.bad, record)
    else:
        node = PathNode(args.offset)
    print(f'outside: up {node.get_name()}', flush=True)
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == '__main__':
    main(sys.argv[1:])
