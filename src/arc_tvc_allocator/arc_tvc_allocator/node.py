"""The allocator node: the three-mode QP allocator core behind ROS topics (docs/sil.md).

``lockstep``: steps on every vehicle state, with the yaw-moment demand stamped like that state on
MPC periods (it waits for it) and the latest one in between; publishes the WheelCommand stamped
like the state. ``realtime``: steps on the arrival of each new state with the latest demand. The
schedule is ``arc_tvc_core.schedule``'s; this file converts messages.
"""

from __future__ import annotations

from arc_tvc_allocator.core.allocator import Allocator
from arc_tvc_allocator.core.params import load_allocator_params
from arc_tvc_allocator.node_params import AllocatorNodeParams
from arc_tvc_core.faults import FaultManager
from arc_tvc_core.measurement import Measurement
from arc_tvc_core.schedule import Schedule
from arc_tvc_core.validate import COMMAND_FRAME, yaw_moment_reason
from arc_tvc_core.vehicle import load_vehicle
from arc_tvc_msgs.msg import VehicleState, WheelCommand, YawMomentDemand
from arc_tvc_ros import convert, topics
from arc_tvc_ros.inputs import Input, StateInput
from arc_tvc_ros.lifecycle import GraphNode
from arc_tvc_ros.monitor import wall
from arc_tvc_ros.params import parse_faults
from arc_tvc_ros.runtime import run_node


class AllocatorNode(GraphNode):
    def __init__(self) -> None:
        super().__init__('arc_tvc_allocator', AllocatorNodeParams)
        p = self.p
        self.vehicle = load_vehicle(p.vehicle_file or None)
        self.allocator = Allocator(load_allocator_params(p.allocator_file or None),
                                   self.vehicle, p.torque_vectoring)
        # What the car's fault manager tells the allocator: the failed motors, every step.
        self.fault_manager = FaultManager(parse_faults(p.faults))
        self.schedule = Schedule(p.rates())
        self.step_stamp = convert.to_stamp(0)
        self.state: tuple[int, Measurement] | None = None
        self.demand: tuple[int, float, float] | None = None
        """Latest valid demand: (stamp [ns], delta_mz [N*m], fx_demand [N])."""
        self.done_ns = -1

    def configure(self) -> None:
        p = self.p
        period = 1.0 / p.allocator_hz
        mon = self.monitored(period, lambda: self.step_stamp)
        dl = 0.0 if p.lockstep else p.deadline_factor * period
        mz_dl = 0.0 if p.lockstep else p.deadline_factor / p.mpc_hz
        self.pub = self.output(WheelCommand, topics.WHEEL_COMMAND, dl)
        self.state_sub = self.input(VehicleState, topics.STATE, self._on_state, dl)
        self.input(YawMomentDemand, topics.YAW_MOMENT, self._on_demand, mz_dl)
        self.state_input = StateInput(self, mon, self.schedule.tick_ns, self.vehicle,
                                      self.p.max_age_ns(1.0 / self.p.allocator_hz))
        self.demand_input = Input(mon, topics.YAW_MOMENT, COMMAND_FRAME,
                                  self.schedule.mpc_ns, self.state_input.now,
                                  self.schedule.mpc_ns if self.p.lockstep else 0,
                                  self.p.max_age_ns(1.0 / self.p.mpc_hz))

    def activate(self) -> None:
        if not self.p.lockstep:
            self.monitor.watch(topics.STATE, self.p.stale_periods / self.p.allocator_hz,
                               lambda: self.state_input.wall)
            self.monitor.watch(topics.YAW_MOMENT, self.p.stale_periods / self.p.mpc_hz,
                               lambda: self.demand_input.wall)

    def _on_state(self, msg: VehicleState) -> None:
        if not self.active:
            return
        accepted = self.state_input.accept(msg)
        if accepted is None:
            return
        stamp, m = accepted
        self.state = accepted
        if self.p.lockstep:
            self._try_lockstep()
            return
        stamp, m = self.state = self.newest(self.state_sub, self.state_input.accept, accepted)
        # A state ends its watchdog's fallback (no step) at once, not at the next 1 Hz check.
        self.monitor.set_stale(topics.STATE, False, 0.0)
        if stamp != self.done_ns:
            self.done_ns = stamp
            self._realtime_step(stamp, m)

    def _on_demand(self, msg: YawMomentDemand) -> None:
        if not self.active:
            return
        stamp = self.demand_input.accept(
            msg, yaw_moment_reason(msg.delta_mz, msg.fx_demand, self.vehicle))
        if stamp is None:
            return
        self.demand = (stamp, msg.delta_mz, msg.fx_demand)
        if self.p.lockstep:
            self._try_lockstep()

    def _try_lockstep(self) -> None:
        if self.state is None:
            return
        t_ns, m = self.state
        if t_ns == self.done_ns or not self.schedule.demand_ready(
                t_ns, None if self.demand is None else self.demand[0]):
            return
        self.done_ns = t_ns
        self._step(t_ns, m, self.demand[1], self.demand[2])

    def _realtime_step(self, stamp: int, m: Measurement) -> None:
        # Stepping on arrival, not on a timer of our own, spares the state a wait of up to one
        # period; with no new state there is no step (a command computed on an old state would
        # act on a car that has moved on) and the plant's watchdog takes over.
        age = None if self.demand_input.wall is None else wall() - self.demand_input.wall
        stale = age is None or age > self.p.stale_periods / self.p.mpc_hz
        self.monitor.set_stale(topics.YAW_MOMENT, stale, age)
        # Stale demand: no corrective moment and no drive force (the car coasts).
        mz, fx = (0.0, 0.0) if stale else self.demand[1:]
        self._step(stamp, m, mz, fx)

    def _step(self, stamp: int, m: Measurement, mz: float, fx: float) -> None:
        start = wall()
        failed = self.fault_manager.failed_motors(m.t)
        result = self.allocator.step(mz, fx, m, failed=failed)
        self.step_stamp = convert.to_stamp(stamp)
        if not self.too_late(start, 1.0 / self.p.allocator_hz):
            self.pub.publish(convert.wheel_message(result, mz, fx, failed, stamp))
        self.monitor.record(wall() - start, self.step_stamp)


def main(args: list[str] | None = None) -> None:
    run_node('arc_tvc_allocator', AllocatorNode, args)


if __name__ == '__main__':
    main()
