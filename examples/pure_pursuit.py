#!/usr/bin/env python3
"""A lateral controller of your own in place of the MPC's steering: pure pursuit.

An ordinary rclpy node, written as any ROS 2 user writes one: default QoS, the simulation
clock (``use_sim_time``), the graph's topic names and message types, nothing else of
arc-tvc. Start the graph with the steering channel left to you, then this node:

    scripts/run_sil --scenario dlc_60_wet --external steering &
    source scripts/_setup.sh && python examples/pure_pursuit.py

It follows the reference path the MPC publishes (``planning/path``, latched) and answers every
state on the MPC's ticks (stamps that are multiples of ``period``) with a
``SteeringCommand`` stamped like that state: in lockstep the plant waits for exactly those.
The MPC keeps camber and yaw moment, the allocator the wheel torques.
"""

import math

import numpy as np
import rclpy
from nav_msgs.msg import Path
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, QoSProfile

from arc_tvc_msgs.msg import SteeringCommand, VehicleState


class PurePursuit(Node):
    def __init__(self) -> None:
        super().__init__('pure_pursuit', parameter_overrides=[
            Parameter('use_sim_time', value=True)])
        self.wheelbase = self.declare_parameter('wheelbase', 2.78).value     # m
        self.lookahead_time = self.declare_parameter('lookahead_time', 0.6).value   # s
        self.min_lookahead = self.declare_parameter('min_lookahead', 6.0).value    # m
        self.delta_max = self.declare_parameter('delta_max', 0.5).value     # rad
        self.period_ns = round(self.declare_parameter('period', 0.02).value * 1e9)
        self.path: np.ndarray | None = None
        self.pub = self.create_publisher(SteeringCommand, 'control/steering', 10)
        self.create_subscription(Path, 'planning/path', self.on_path,
                                 QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL))
        self.create_subscription(VehicleState, 'vehicle/state', self.on_state, 10)

    def on_path(self, msg: Path) -> None:
        self.path = np.array([(p.pose.position.x, p.pose.position.y) for p in msg.poses])
        self.get_logger().info(f'following a path of {len(self.path)} poses')

    def on_state(self, s: VehicleState) -> None:
        stamp_ns = s.header.stamp.sec * 1_000_000_000 + s.header.stamp.nanosec
        if self.path is None or stamp_ns % self.period_ns:
            return
        # The path point one lookahead distance ahead of the nearest one.
        d = np.hypot(self.path[:, 0] - s.x, self.path[:, 1] - s.y)
        i = int(np.argmin(d))
        ahead = np.cumsum(np.r_[0.0, np.hypot(*np.diff(self.path[i:], axis=0).T)])
        lookahead = max(self.min_lookahead, self.lookahead_time * s.vx)
        j = i + min(int(np.searchsorted(ahead, lookahead)), len(ahead) - 1)
        dx, dy = self.path[j, 0] - s.x, self.path[j, 1] - s.y
        alpha = math.atan2(dy, dx) - s.psi
        delta = math.atan2(2.0 * self.wheelbase * math.sin(alpha), math.hypot(dx, dy))
        cmd = SteeringCommand(delta_f=max(-self.delta_max, min(self.delta_max, delta)))
        cmd.header.stamp = s.header.stamp
        cmd.header.frame_id = 'base_link'
        self.pub.publish(cmd)


def main() -> None:
    rclpy.init()
    node = PurePursuit()
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == '__main__':
    main()
