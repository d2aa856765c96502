#!/usr/bin/env python3
"""Listen to a run from outside: the car's pose and speed, on the simulation clock.

An ordinary rclpy node; with ``use_sim_time`` its clock is the plant's ``/clock``, so the
stamps of ``vehicle/state`` read as times of the run in lockstep and realtime alike. It keeps
a history of 1000 (a lockstep run goes several times faster than real time) and prints one line
per simulated second and a count at the end (Ctrl-C):

    source scripts/_setup.sh && python examples/listener.py &
    scripts/run_sil
"""

import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from rclpy.parameter import Parameter

from arc_tvc_msgs.msg import VehicleState


class Listener(Node):
    def __init__(self) -> None:
        super().__init__('my_listener', parameter_overrides=[
            Parameter('use_sim_time', value=True)])
        self.count = 0
        self.create_subscription(VehicleState, 'vehicle/state', self.on_state, 1000)

    def on_state(self, s: VehicleState) -> None:
        self.count += 1
        if s.header.stamp.nanosec == 0:
            self.get_logger().info(f't = {s.header.stamp.sec} s: x {s.x:7.1f} m, '
                                   f'y {s.y:5.2f} m, {s.vx * 3.6:5.1f} km/h')


def main() -> None:
    rclpy.init()
    node = Listener()
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        print(f'{node.count} states received', flush=True)
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == '__main__':
    main()
