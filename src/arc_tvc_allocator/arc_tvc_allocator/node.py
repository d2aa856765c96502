"""The allocator node: the three-mode QP allocator core behind ROS topics (docs/sil.md).

``lockstep``: steps on every vehicle state, with the yaw-moment demand stamped like that state on
MPC periods (it waits for it) and the latest one in between; publishes the WheelCommand stamped
like the state. ``realtime``: steps on the arrival of each new state with the latest demand.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from rclpy.event_handler import PublisherEventCallbacks, SubscriptionEventCallbacks
from rclpy.node import Node
from std_msgs.msg import Header

from arc_tvc_allocator.core.allocator import AllocationResult, Allocator, AllocatorState
from arc_tvc_allocator.core.params import load_allocator_params
from arc_tvc_msgs.msg import VehicleState, WheelCommand, YawMomentDemand
from arc_tvc_plant import ros_common as rc
from arc_tvc_plant.core.config import require
from arc_tvc_plant.core.faults import FaultManager
from arc_tvc_plant.core.validate import (
    COMMAND_FRAME,
    STATE_FRAME,
    WHEEL_ANGLE_MAX,
    StampGuard,
    frame_reason,
    state_reason,
    yaw_moment_reason,
)
from arc_tvc_plant.core.vehicle import load_vehicle

d = rc.describe


@dataclass(frozen=True)
class AllocatorNodeParams:
    """ROS parameters of the allocator node (graph.py writes them from the scenario file)."""

    mode: str = d('lockstep or realtime', 'lockstep')
    tick_hz: float = d('allocator rate = lockstep tick [Hz]', 100.0)
    mpc_hz: float = d('rate of the yaw-moment demand [Hz]', 50.0)
    allocator_file: str = d('allocator.yaml (empty: the shipped one)', '')
    vehicle_file: str = d('vehicle.yaml (empty: the shipped one)', '')
    torque_vectoring: bool = d('false for configurations without TVC: equal-split drive', True)
    observers: int = d('extra subscribers (recorders) each output must have before start', 0)
    stale_periods: float = d('realtime: an input older than this many periods is stale', 3.0)
    deadline_factor: float = d('realtime: QoS deadline = factor x period', 2.0)
    sched_priority: int = d(rc.SCHED_PRIORITY_TEXT, 0)
    executor: str = d(rc.EXECUTOR_TEXT, 'events')
    faults: str = d(rc.FAULTS_TEXT, '')

    def validate(self) -> None:
        rc.check_mode(self.mode)
        rc.check_sched_priority(self.sched_priority, self.mode)
        rc.check_executor(self.executor)
        rc.parse_faults(self.faults)
        for name in ('tick_hz', 'mpc_hz', 'stale_periods', 'deadline_factor'):
            require(getattr(self, name) > 0.0, name, 'must be positive')
        ratio = self.tick_hz / self.mpc_hz
        require(abs(ratio - round(ratio)) < 1e-9, 'mpc_hz', 'must divide tick_hz')
        require(self.observers >= 0, 'observers', 'must not be negative')


def allocator_state(msg: VehicleState) -> AllocatorState:
    """What the allocator reads of a VehicleState (as the harness reads a measurement)."""
    return AllocatorState(vx=msg.vx, vy=msg.vy, r=msg.yaw_rate, ax=msg.ax, ay=msg.ay,
                          delta=msg.delta_f, omega=np.array(msg.wheel_speed, dtype=float),
                          mu=msg.mu_estimate, gamma_r=msg.gamma_r)


def wheel_message(header: Header, r: AllocationResult, mz: float, fx: float,
                  failed: np.ndarray) -> WheelCommand:
    """WheelCommand of an allocation; ``mode`` is the selected mode, ``fallback`` the QP flag."""
    return WheelCommand(header=header, torque=r.torque.tolist(), fx=r.fx.tolist(),
                        mode=r.mode, stability_index=r.si, mz_demand=mz,
                        mz_achieved=r.mz_achieved, fx_demand=fx, fx_achieved=r.fx_achieved,
                        saturated=[bool(s) for s in r.saturated],
                        failed=[bool(f) for f in failed],
                        equality_relaxed=bool(r.equality_relaxed), fallback=bool(r.fallback),
                        solver_status=r.status)


class AllocatorNode(Node):
    def __init__(self) -> None:
        super().__init__('arc_tvc_allocator')
        self.p = p = rc.read_parameters(self, AllocatorNodeParams)
        self.vehicle = load_vehicle(p.vehicle_file or None)
        self.allocator = Allocator(load_allocator_params(p.allocator_file or None),
                                   self.vehicle, p.torque_vectoring)
        # What the car's fault manager tells the allocator: the failed motors, every step.
        self.fault_manager = FaultManager(rc.parse_faults(p.faults))
        self.mpc_ns = rc.period_ns(p.mpc_hz)
        self.lockstep = p.mode == 'lockstep'
        period = 1.0 / p.tick_hz
        self.monitor = rc.StepMonitor(self, period, lambda: self.step_stamp)
        self.step_stamp = Header().stamp
        misses = self.monitor.count_deadline
        dl = 0.0 if self.lockstep else p.deadline_factor * period
        self.pub = self.create_publisher(
            WheelCommand, rc.WHEEL_COMMAND, rc.reliable(rc.DEPTH, dl),
            event_callbacks=(PublisherEventCallbacks(deadline=misses(rc.WHEEL_COMMAND))
                             if dl > 0.0 else None))
        mz_dl = 0.0 if self.lockstep else p.deadline_factor / p.mpc_hz
        self.sub_state = self.create_subscription(
            VehicleState, rc.STATE, self._on_state, rc.reliable(rc.DEPTH, dl),
            event_callbacks=(SubscriptionEventCallbacks(deadline=misses(rc.STATE))
                             if dl > 0.0 else None))
        self.sub_mz = self.create_subscription(
            YawMomentDemand, rc.YAW_MOMENT, self._on_demand, rc.reliable(rc.DEPTH, mz_dl),
            event_callbacks=(SubscriptionEventCallbacks(deadline=misses(rc.YAW_MOMENT))
                             if mz_dl > 0.0 else None))
        self.state: VehicleState | None = None
        self.demand: YawMomentDemand | None = None
        self.demand_wall: float | None = None
        self.state_wall: float | None = None
        self.done_ns = -1
        self.state_guard = StampGuard(rc.period_ns(p.tick_hz))
        self.demand_guard = StampGuard(self.mpc_ns)
        self.clock = rc.ControllerClock(self, self.lockstep)
        endpoints = [(self.pub, 1 + p.observers), (self.sub_state, 1), (self.sub_mz, 1)]
        endpoints += [(x, p.observers) for x in self.monitor.publishers]
        self.gate = rc.StartGate(self, endpoints, self._start)

    def _start(self) -> None:
        if not self.lockstep:
            self.monitor.watchdogs[rc.STATE] = (self.p.stale_periods / self.p.tick_hz,
                                                lambda: self.state_wall)
            self.monitor.watchdogs[rc.YAW_MOMENT] = (self.p.stale_periods / self.p.mpc_hz,
                                                     lambda: self.demand_wall)

    def _on_state(self, msg: VehicleState) -> None:
        stamp = rc.stamp_ns(msg.header)
        reason = (state_reason(rc.state_fields(msg), WHEEL_ANGLE_MAX, WHEEL_ANGLE_MAX)
                  or frame_reason(msg.header.frame_id, STATE_FRAME)
                  or self.state_guard.reason(stamp, self.clock.now()))
        if reason:
            self.monitor.reject(rc.STATE, reason)
            return
        self.state_guard.accept(stamp)
        self.clock.observe(stamp)
        self.state = msg
        self.state_wall = rc.wall()
        if self.lockstep:
            self._try_lockstep()
            return
        # A state ends its watchdog's fallback (no step) at once, not at the next 1 Hz check.
        self.monitor.set_stale(rc.STATE, False, 0.0)
        if self.gate.ready and stamp != self.done_ns:
            self.done_ns = stamp
            self._realtime_step(msg)

    def _on_demand(self, msg: YawMomentDemand) -> None:
        stamp = rc.stamp_ns(msg.header)
        reason = (yaw_moment_reason(msg.delta_mz, msg.fx_demand, self.vehicle)
                  or frame_reason(msg.header.frame_id, COMMAND_FRAME)
                  or self.demand_guard.reason(stamp, self.clock.now()))
        if reason:
            self.monitor.reject(rc.YAW_MOMENT, reason)
            return
        self.demand_guard.accept(stamp)
        self.demand = msg
        self.demand_wall = rc.wall()
        if self.lockstep:
            self._try_lockstep()

    def _try_lockstep(self) -> None:
        if self.state is None or self.demand is None:
            return
        t_ns = rc.stamp_ns(self.state.header)
        if t_ns == self.done_ns:
            return
        if t_ns % self.mpc_ns == 0 and rc.stamp_ns(self.demand.header) != t_ns:
            return  # MPC period: wait for the demand computed on this state
        self.done_ns = t_ns
        self._step(self.state, self.demand.delta_mz, self.demand.fx_demand)

    def _realtime_step(self, msg: VehicleState) -> None:
        # Stepping on arrival, not on a timer of our own, spares the state a wait of up to one
        # period; with no new state there is no step (a command computed on an old state would
        # act on a car that has moved on) and the plant's watchdog takes over.
        age = None if self.demand_wall is None else rc.wall() - self.demand_wall
        stale = age is None or age > self.p.stale_periods / self.p.mpc_hz
        self.monitor.set_stale(rc.YAW_MOMENT, stale, age)
        # Stale demand: no corrective moment and no drive force (the car coasts).
        mz, fx = (0.0, 0.0) if stale else (self.demand.delta_mz, self.demand.fx_demand)
        self._step(msg, mz, fx)

    def _step(self, msg: VehicleState, mz: float, fx: float) -> None:
        start = rc.wall()
        failed = self.fault_manager.failed_motors(rc.stamp_ns(msg.header) * 1e-9)
        result = self.allocator.step(mz, fx, allocator_state(msg), failed=failed)
        header = Header(stamp=msg.header.stamp, frame_id='base_link')
        self.step_stamp = msg.header.stamp
        self.pub.publish(wheel_message(header, result, mz, fx, failed))
        self.monitor.record(rc.wall() - start, msg.header.stamp)


def main(args: list[str] | None = None) -> None:
    rc.run_node('arc_tvc_allocator', AllocatorNode, args)


if __name__ == '__main__':
    main()
