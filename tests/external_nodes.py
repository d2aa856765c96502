"""Nodes of a larger AV stack, standing in for it in the graph tests (run as processes).

python external_nodes.py path Y [T]      publish a straight nav_msgs/Path at y = Y (again every
T s, as a replanning stack does)
python external_nodes.py steer DELTA [N]  replace the MPC: steer DELTA, no camber, no yaw
moment, on every MPC tick (silent after N ticks)
python external_nodes.py bad_steer N [S]  beside the MPC: one bad steering command on each of
the first N MPC ticks, cycling through BAD_STEER; ready once S (default 2: the plant and the
recorder) subscribers are matched, and a state publisher: it prints ``arc_tvc: ready
external_bad_steering`` (arc_tvc_ros.topics.READY_LINE; test_graph_stack.wait_external_ready)
python external_nodes.py bad_all N        beside the whole graph: on each of the first N MPC
ticks, one invalid message stamped like that tick's state on each topic the run log is made of
(BAD_ALL), and on the first one a truncated steering payload (TRUNCATED_STEER bytes of a valid
one) that no node can decode; ready (the same line) once every graph node and the recorder
subscribe to what it publishes.

The other two need no such line: the graph's nodes wait for them before they start.
"""

import sys

import rclpy
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Path
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.serialization import serialize_message
from std_msgs.msg import Header

from arc_tvc_core.schedule import period_ns
from arc_tvc_msgs.msg import (
    CamberCommand,
    MpcStatus,
    SteeringCommand,
    VehicleState,
    WheelCommand,
    YawMomentDemand,
)
from arc_tvc_ros import topics as tp
from arc_tvc_ros.convert import stamp_ns, to_stamp
from arc_tvc_ros.qos import DEPTH, path_qos, reliable

MPC_NS = period_ns(50.0)
TRUNCATED_STEER = 24
"""Bytes kept of a serialized SteeringCommand (36): the header's frame_id string is cut."""
BAD_STEER = ('nan', 'beyond_limit', 'wrong_frame', 'future', 'old')
"""Kinds of bad steering commands, in the order BadSteering sends them; the plant must reject
each: delta_f NaN, delta_f 0.9 rad (limit 0.524), frame map, stamp t + 1 s, stamp t - 60 ms."""


class PathPlanner(Node):
    def __init__(self, y: float, period: float = 0.0) -> None:
        super().__init__('external_planner')
        pub = self.create_publisher(Path, tp.PATH, path_qos())
        header = Header(frame_id='map')
        msg = Path(header=header)
        for i in range(-50, 501):
            pose = PoseStamped(header=header)
            pose.pose.position.x = float(i)
            pose.pose.position.y = y
            pose.pose.orientation.w = 1.0
            msg.poses.append(pose)
        pub.publish(msg)
        if period > 0.0:
            self.create_timer(period, lambda: pub.publish(msg))


class SteeringStack(Node):
    def __init__(self, delta: float, ticks: int) -> None:
        super().__init__('external_steering')
        self.delta = delta
        self.ticks = ticks
        self.sent = 0
        self.steer = self.create_publisher(SteeringCommand, tp.STEERING, reliable(DEPTH))
        self.camber = self.create_publisher(CamberCommand, tp.CAMBER, reliable(DEPTH))
        self.mz = self.create_publisher(YawMomentDemand, tp.YAW_MOMENT, reliable(DEPTH))
        self.create_subscription(VehicleState, tp.STATE, self.on_state, reliable(DEPTH))

    def on_state(self, msg: VehicleState) -> None:
        if stamp_ns(msg.header) % MPC_NS or (self.ticks and self.sent >= self.ticks):
            return
        header = Header(stamp=msg.header.stamp, frame_id='base_link')
        self.steer.publish(SteeringCommand(header=header, delta_f=self.delta))
        self.camber.publish(CamberCommand(header=header, gamma_r=0.0))
        self.mz.publish(YawMomentDemand(header=header, delta_mz=0.0, fx_demand=0.0))
        self.sent += 1


class BadSteering(Node):
    def __init__(self, ticks: int, subscribers: int) -> None:
        super().__init__('external_bad_steering')
        self.ticks = ticks
        self.sent = 0
        self.steer = self.create_publisher(SteeringCommand, tp.STEERING, reliable(DEPTH))
        self.state = self.create_subscription(VehicleState, tp.STATE, self.on_state,
                                              reliable(DEPTH))
        # Its first command goes out on the first state: both links must be up before that.
        self.subscribers = subscribers
        self.gate = self.create_timer(0.01, self.announce)

    def announce(self) -> None:
        if (self.steer.get_subscription_count() >= self.subscribers
                and self.state.get_publisher_count() >= 1):
            self.gate.cancel()
            print(f'{tp.READY_LINE} {self.get_name()}', flush=True)

    def on_state(self, msg: VehicleState) -> None:
        t_ns = stamp_ns(msg.header)
        if t_ns % MPC_NS or self.sent >= self.ticks:
            return
        kind = BAD_STEER[self.sent % len(BAD_STEER)]
        # The valid-looking ones steer hard left: the run would show it if one were applied.
        delta, frame, stamp = 0.1, 'base_link', t_ns
        if kind == 'nan':
            delta = float('nan')
        elif kind == 'beyond_limit':
            delta = 0.9
        elif kind == 'wrong_frame':
            frame = 'map'
        elif kind == 'future':
            stamp = t_ns + 1_000_000_000
        else:
            stamp = t_ns - 3 * MPC_NS
        header = Header(stamp=to_stamp(stamp), frame_id=frame)
        self.steer.publish(SteeringCommand(header=header, delta_f=delta))
        self.sent += 1


BAD_ALL = {
    tp.STATE: ('x 1e300', 'vx NaN', 'frame base_link'),
    tp.STEERING: ('delta_f NaN', 'frame map'),
    tp.CAMBER: ('gamma_r 1e300', 'frame map'),
    tp.YAW_MOMENT: ('delta_mz NaN', 'fx_demand inf'),
    tp.WHEEL_COMMAND: ('torque[0] NaN', 'torque[3] 1e300', 'frame map'),
    tp.MPC_STATUS: ('e_y NaN', 'frame base_link'),
}
"""Per topic, the kinds of invalid message BadEverything sends, one per tick in turn."""


class BadEverything(Node):
    def __init__(self, ticks: int) -> None:
        super().__init__('external_bad_everything')
        self.ticks = ticks
        self.sent = 0
        self.last_ns = -1
        types = {tp.STATE: VehicleState, tp.STEERING: SteeringCommand, tp.CAMBER: CamberCommand,
                 tp.YAW_MOMENT: YawMomentDemand, tp.WHEEL_COMMAND: WheelCommand,
                 tp.MPC_STATUS: MpcStatus}
        self.pubs = {t: self.create_publisher(cls, t, reliable(DEPTH)) for t, cls in types.items()}
        state = self.create_subscription(VehicleState, tp.STATE, self.on_state, reliable(DEPTH))
        # Subscribers: the plant, MPC and allocator where they read the topic, and the recorder.
        need = {tp.STATE: 3, tp.STEERING: 2, tp.CAMBER: 2, tp.YAW_MOMENT: 2,
                tp.WHEEL_COMMAND: 2, tp.MPC_STATUS: 1}
        self.need = [(self.pubs[t].get_subscription_count, n) for t, n in need.items()]
        self.need.append((state.get_publisher_count, 1))
        self.gate = self.create_timer(0.01, self.announce)

    def announce(self) -> None:
        if all(count() >= n for count, n in self.need):
            self.gate.cancel()
            print(f'{tp.READY_LINE} {self.get_name()}', flush=True)

    def on_state(self, msg: VehicleState) -> None:
        t_ns = stamp_ns(msg.header)
        if t_ns % MPC_NS or self.sent >= self.ticks or t_ns == self.last_ns:
            return   # (its own bad states come back to it too)
        self.last_ns = t_ns
        if self.sent == 0:
            raw = serialize_message(SteeringCommand(header=Header(
                stamp=msg.header.stamp, frame_id='base_link'), delta_f=0.1))
            self.pubs[tp.STEERING].publish(raw[:TRUNCATED_STEER])
        for topic, kinds in BAD_ALL.items():
            self.pubs[topic].publish(self.bad(topic, kinds[self.sent % len(kinds)], msg))
        self.sent += 1

    @staticmethod
    def bad(topic: str, kind: str, state: VehicleState):
        what, value = kind.split(' ')
        frame = value if what == 'frame' else ('map' if topic in (tp.STATE, tp.MPC_STATUS)
                                                  else 'base_link')
        header = Header(stamp=state.header.stamp, frame_id=frame)
        number = float(value) if what != 'frame' else 0.1
        if topic == tp.STATE:
            out = VehicleState(header=header, x=state.x, y=state.y, psi=state.psi, vx=state.vx,
                               vy=state.vy, r=state.r, beta=state.beta, ax=state.ax,
                               ay=state.ay, omega=state.omega, delta_f=state.delta_f,
                               gamma_r=state.gamma_r, mu_estimate=state.mu_estimate)
        elif topic == tp.STEERING:
            out = SteeringCommand(header=header, delta_f=0.1)
        elif topic == tp.CAMBER:
            out = CamberCommand(header=header, gamma_r=0.01)
        elif topic == tp.YAW_MOMENT:
            out = YawMomentDemand(header=header, delta_mz=100.0, fx_demand=10.0)
        elif topic == tp.WHEEL_COMMAND:
            out = WheelCommand(header=header, torque=[50.0, -50.0, 50.0, -50.0],
                               fx=[0.0] * 4, solver_status='solved')
        else:
            out = MpcStatus(header=header, config='afs_tvc_ac', solver_status='solved',
                            solved=True)
        if what.startswith('torque'):
            out.torque[int(what[7])] = number
        elif what != 'frame':
            setattr(out, what, number)
        return out


def main() -> None:
    rclpy.init()
    kind, value = sys.argv[1], float(sys.argv[2])
    if kind == 'path':
        node = PathPlanner(value, float(sys.argv[3]) if len(sys.argv) > 3 else 0.0)
    elif kind == 'bad_steer':
        node = BadSteering(int(value), int(sys.argv[3]) if len(sys.argv) > 3 else 2)
    elif kind == 'bad_all':
        node = BadEverything(int(value))
    else:
        node = SteeringStack(value, int(sys.argv[3]) if len(sys.argv) > 3 else 0)
    executor = SingleThreadedExecutor()
    executor.add_node(node)
    try:
        executor.spin()
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == '__main__':
    main()
