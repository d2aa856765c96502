#!/usr/bin/env python3
"""A planner of your own: a lane change with a speed profile, for the MPC to follow.

An ordinary rclpy node (default settings, the graph's topic names and message types only). It
publishes one ``arc_tvc_msgs/Trajectory`` on ``planning/trajectory``, latched, so a node that
joins later gets it too: a smooth lane change of ``offset`` metres between x = 60 and 120 m,
with the speed ramping from ``v_start`` to ``v_end``. Start the graph following your path, then
this node:

    scripts/run_sil --scenario dlc_60_wet --path topic &
    source scripts/_setup.sh && python examples/planner.py

The MPC follows the latest valid trajectory (a Path of ``nav_msgs`` works too, at the
scenario's speed); the run's KPIs are computed against it.
"""

import math

import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile

from arc_tvc_msgs.msg import Trajectory, TrajectoryPoint


def lane_change(offset: float, v_start: float, v_end: float, x_end: float = 600.0
                ) -> Trajectory:
    """Points every 0.5 m from x = -50 m: y a cosine ramp over x in [60, 120] m."""
    msg = Trajectory()
    msg.header.frame_id = 'map'
    n = int((x_end + 50.0) / 0.5) + 1
    for i in range(n):
        x = -50.0 + 0.5 * i
        u = min(max((x - 60.0) / 60.0, 0.0), 1.0)
        y = 0.5 * offset * (1.0 - math.cos(math.pi * u))
        dy = 0.5 * offset * math.pi / 60.0 * math.sin(math.pi * u) if 0.0 < u < 1.0 else 0.0
        psi = math.atan(dy)
        point = TrajectoryPoint(longitudinal_velocity_mps=v_start + (v_end - v_start) * u)
        point.pose.position.x = x
        point.pose.position.y = y
        point.pose.orientation.z = math.sin(0.5 * psi)
        point.pose.orientation.w = math.cos(0.5 * psi)
        msg.points.append(point)
    return msg


class Planner(Node):
    def __init__(self) -> None:
        super().__init__('my_planner')
        offset = self.declare_parameter('offset', 3.5).value            # m, to the left
        v_start = self.declare_parameter('v_start', 60.0 / 3.6).value  # m/s
        v_end = self.declare_parameter('v_end', 45.0 / 3.6).value      # m/s
        pub = self.create_publisher(Trajectory, 'planning/trajectory', QoSProfile(
            depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL))
        pub.publish(lane_change(offset, v_start, v_end))
        self.get_logger().info(f'published a {offset:g} m lane change, '
                               f'{v_start * 3.6:.0f} -> {v_end * 3.6:.0f} km/h')


def main() -> None:
    rclpy.init()
    node = Planner()
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == '__main__':
    main()
