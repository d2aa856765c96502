"""The MPC node: the linear MPC core behind ROS topics (docs/sil.md).

``lockstep``: steps on every vehicle state whose stamp falls on an MPC period and publishes
steering, camber, yaw-moment demand and status stamped like that state. ``realtime``: steps on
the arrival of the first state one MPC period after the state of its last step. ``outputs``
leaves any of its channels to an outside node; a new reference path from a planner is prepared
in a worker thread and swapped in between two steps. The schedule is
``arc_tvc_core.schedule``'s; this file converts messages.
"""

from __future__ import annotations

import dataclasses
from concurrent.futures import Future, ThreadPoolExecutor

from nav_msgs.msg import Path
from rclpy.clock import Clock, ClockType

from arc_tvc_core.configs import DELTA_F, DELTA_MZ, GAMMA_R
from arc_tvc_core.faults import FaultManager
from arc_tvc_core.path import ReferencePath, dlc_path, read_path_csv
from arc_tvc_core.schedule import CAMBER, STEERING, YAW_MOMENT, Schedule
from arc_tvc_core.validate import Reason
from arc_tvc_core.vehicle import load_vehicle
from arc_tvc_mpc.core.mpc import LinearMpc, PreparedPath
from arc_tvc_mpc.core.params import load_mpc_params
from arc_tvc_mpc.node_params import OUTPUTS, MpcNodeParams
from arc_tvc_msgs.msg import (
    CamberCommand,
    MpcStatus,
    SteeringCommand,
    Trajectory,
    VehicleState,
    YawMomentDemand,
)
from arc_tvc_ros import convert, topics
from arc_tvc_ros.gate import QosMismatches
from arc_tvc_ros.inputs import StateInput
from arc_tvc_ros.lifecycle import GraphNode
from arc_tvc_ros.monitor import wall
from arc_tvc_ros.params import parse_faults
from arc_tvc_ros.qos import path_qos, reliable
from arc_tvc_ros.runtime import run_node

_CHANNEL = {STEERING: DELTA_F, CAMBER: GAMMA_R, YAW_MOMENT: DELTA_MZ}
"""The input of the MPC each of its command channels carries."""


class MpcNode(GraphNode):
    def __init__(self) -> None:
        super().__init__('arc_tvc_mpc', MpcNodeParams)
        p = self.p
        self.vehicle = load_vehicle(p.vehicle_file or None)
        self.params = dataclasses.replace(load_mpc_params(p.mpc_file or None),
                                          Ts=1.0 / p.mpc_hz)
        self.schedule = Schedule(p.rates())
        self.mpc: LinearMpc | None = None
        self.own_path: ReferencePath | None = None
        if p.path != 'topic':
            self.own_path = (dlc_path(speed=p.speed) if p.path == 'dlc'
                             else read_path_csv(p.path, p.speed, key='path'))
            self.mpc = LinearMpc(self.params, self.vehicle, p.config, self.own_path)
        # What the car's fault manager tells the MPC: the stuck camber angle, once.
        self.fault_manager = FaultManager(parse_faults(p.faults))
        # Channels of the configuration left to outside nodes: held at what the car measures.
        self.held = [_CHANNEL[c] for c in OUTPUTS if c not in p.outputs]
        self.stepped_ns: int | None = None
        self.step_stamp = convert.to_stamp(0)
        self._worker = ThreadPoolExecutor(max_workers=1, thread_name_prefix='path')
        self._job: Future | None = None
        self._pending: tuple[bytes, type] | None = None
        self._last_raw = b''

    def configure(self) -> None:
        p = self.p
        period = 1.0 / p.mpc_hz
        mon = self.monitored(period, lambda: self.step_stamp)
        # Models linearized in a step (speeds off the precomputed schedule): each costs ~0.5 ms.
        mon.extra = lambda: ([] if self.mpc is None else
                             [('schedule_misses', f'{self.mpc.schedule_misses}')])
        dl = 0.0 if p.lockstep else p.deadline_factor * period
        self.pubs = {c: self.output(cls, topic, dl) for c, cls, topic in (
            (STEERING, SteeringCommand, topics.STEERING),
            (CAMBER, CamberCommand, topics.CAMBER),
            (YAW_MOMENT, YawMomentDemand, topics.YAW_MOMENT)) if c in p.outputs}
        self.pub_status = self.output(MpcStatus, topics.MPC_STATUS)
        state_dl = 0.0 if p.lockstep else p.deadline_factor / p.allocator_hz
        self.state_sub = self.input(VehicleState, topics.STATE, self._on_state, state_dl)
        self.state_input = StateInput(self, mon, self.schedule.tick_ns, self.vehicle,
                                      self.p.max_age_ns(1.0 / self.p.allocator_hz))
        if p.path == 'topic':
            # Volatile and latched readers: a planner may publish either way.
            for cls, topic in ((Path, topics.PATH), (Trajectory, topics.TRAJECTORY)):
                for latched in (False, True):
                    self.create_subscription(
                        cls, topic, lambda raw, c=cls: self._on_path(raw, c),
                        path_qos() if latched else reliable(1), raw=True,
                        event_callbacks=QosMismatches.paired())
            self.create_timer(0.02, self._take_path, clock=Clock(
                clock_type=ClockType.STEADY_TIME))
        else:
            self.pub_path = self.output(Path, topics.PATH, latched=True)
            self.pub_trajectory = self.output(Trajectory, topics.TRAJECTORY, latched=True)

    start_condition_text = 'its reference path'

    def start_condition(self) -> bool:
        return self.mpc is not None

    def activate(self) -> None:
        if self.own_path is not None:
            self.pub_path.publish(convert.path_message(self.own_path))
            self.pub_trajectory.publish(convert.trajectory_message(self.own_path))
        if not self.p.lockstep:
            self.monitor.watch(topics.STATE, self.p.stale_periods / self.p.allocator_hz,
                               lambda: self.state_input.wall)

    # -- a path from a planner: prepared off the control step ------------------------------

    def _on_path(self, raw: bytes, cls: type) -> None:
        if raw == self._last_raw:       # the same path again (or from the latched reader)
            return
        self._last_raw = raw
        self._pending = (raw, cls)      # only the newest one waits
        self._take_path()

    def _take_path(self) -> None:
        """Swap in a prepared path (between two steps), and start preparing the newest one."""
        if self._job is not None and self._job.done():
            (topic, reason, mpc, prepared), self._job = self._job.result(), None
            if reason:
                # A rejected path leaves the one followed so far (or none: no step yet).
                self.monitor.reject(topic, reason)
            else:
                self.mpc = self.mpc or mpc
                self.mpc.use_path(prepared)
                self.get_logger().info(f'{topic}: following a path of '
                                       f'{prepared.path.length:.1f} m')
        if self._job is None and self._pending is not None:
            raw, cls = self._pending
            self._pending = None
            self._job = self._worker.submit(self._prepare, raw, cls, self.mpc)

    def _prepare(self, raw: bytes, cls: type, mpc: LinearMpc | None
                 ) -> tuple[str, Reason | None, LinearMpc | None, PreparedPath | None]:
        """In the worker: (topic, rejection, the MPC, the path made ready for it)."""
        topic = topics.TRAJECTORY if cls is Trajectory else topics.PATH
        reason, path = convert.path_reference_of_cdr(raw, cls is Trajectory, self.p.speed)
        if reason:
            return topic, reason, None, None
        mpc = mpc or LinearMpc(self.params, self.vehicle, self.p.config, path)
        return topic, None, mpc, mpc.prepare_path(path)

    # -- control ---------------------------------------------------------------------------

    def _on_state(self, msg: VehicleState) -> None:
        if not self.active:
            return
        accepted = self.state_input.accept(msg)
        if accepted is None:
            return
        stamp, m = accepted
        self._take_path()
        if self.p.lockstep:
            # A state published again (the plant's republish) is not stepped on twice.
            if self.schedule.mpc_stamp(stamp) and stamp != self.stepped_ns:
                self.stepped_ns = stamp
                self._step(m, stamp)
            return
        stamp, m = self.newest(self.state_sub, self.state_input.accept, accepted)
        # A state ends its watchdog's fallback (no step) at once, not at the next 1 Hz check.
        self.monitor.set_stale(topics.STATE, False, 0.0)
        if self.schedule.mpc_due(stamp, self.stepped_ns):
            # Stepping on arrival, not on a timer of our own, spares the state a wait of up to
            # one period; with no new state there is no step (a command computed on an old
            # state would act on a car that has moved on).
            self.stepped_ns = stamp
            self._step(m, stamp)

    def _step(self, m, stamp: int) -> None:
        if self.mpc is None:
            self.get_logger().warn('no reference path yet: step skipped',
                                   throttle_duration_sec=1.0)
            return
        start = wall()
        hold = self.fault_manager.camber_hold(m.t, m.gamma_r)
        if hold is not None and GAMMA_R in self.mpc.channels:
            self.mpc.freeze_channel(GAMMA_R, hold)      # the hold survives later paths
        measured = {DELTA_F: m.delta_f, GAMMA_R: m.gamma_r, DELTA_MZ: 0.0}
        for channel in self.held:
            if channel in self.mpc.channels:
                self.mpc.freeze_channel(channel, measured[channel])
        result = self.mpc.step(m)
        self.step_stamp = convert.to_stamp(stamp)
        late = self.too_late(start, 1.0 / self.p.mpc_hz)
        for channel, pub in ({} if late else self.pubs).items():
            if channel == STEERING:
                pub.publish(convert.steering_message(result.delta_f, stamp))
            elif channel == CAMBER:
                pub.publish(convert.camber_message(result.gamma_r, stamp))
            else:
                pub.publish(convert.yaw_moment_message(result.delta_mz, result.fx_demand,
                                                       stamp))
        self.pub_status.publish(convert.mpc_status_cdr(result, self.p.config, stamp))
        self.monitor.record(wall() - start, self.step_stamp)


def main(args: list[str] | None = None) -> None:
    run_node('arc_tvc_mpc', MpcNode, args)


if __name__ == '__main__':
    main()
