"""The MPC node: the linear MPC core behind ROS topics (docs/sil.md).

``lockstep``: steps on every vehicle state whose stamp falls on an MPC period and publishes
steering, camber, yaw-moment demand and status stamped like that state. ``realtime``: steps on
the arrival of the first state one MPC period after the state of its last step.
"""

from __future__ import annotations

import csv
import dataclasses
import math
from dataclasses import dataclass

import numpy as np
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Path
from rclpy.event_handler import PublisherEventCallbacks, SubscriptionEventCallbacks
from rclpy.node import Node
from std_msgs.msg import Header

from arc_tvc_mpc.core.mpc import CONFIGS, LinearMpc, MpcResult, MpcState
from arc_tvc_mpc.core.params import load_mpc_params
from arc_tvc_mpc.core.reference import ReferencePath, dlc_path
from arc_tvc_msgs.msg import (
    CamberCommand,
    MpcStatus,
    SteeringCommand,
    VehicleState,
    YawMomentDemand,
)
from arc_tvc_plant import ros_common as rc
from arc_tvc_plant.core.config import ConfigError, require
from arc_tvc_plant.core.faults import FaultManager
from arc_tvc_plant.core.validate import (
    PATH_FRAME,
    STATE_FRAME,
    StampGuard,
    frame_reason,
    path_reason,
    state_reason,
)
from arc_tvc_plant.core.vehicle import load_vehicle

d = rc.describe

CAMBER = 1
"""Input channel of the rear camber (LinearMpc.freeze_channel numbering)."""


@dataclass(frozen=True)
class MpcNodeParams:
    """ROS parameters of the MPC node (graph.py writes them from the scenario file)."""

    mode: str = d('lockstep or realtime', 'lockstep')
    config: str = d('actuator configuration: afs, afs_ac, afs_tvc or afs_tvc_ac', 'afs_tvc_ac')
    speed: float = d('reference speed [m/s] stored on the path', 140.0 / 3.6)
    path: str = d('reference: "dlc", "topic" (planning/path) or a CSV file x,y[,v]', 'dlc')
    mpc_hz: float = d('MPC rate [Hz]', 50.0)
    tick_hz: float = d('state rate = lockstep tick [Hz]', 100.0)
    mpc_file: str = d('mpc.yaml (empty: the shipped one)', '')
    vehicle_file: str = d('vehicle.yaml (empty: the shipped one)', '')
    delta_max: float = d('steer limit override [rad] (0: vehicle file)', 0.0)
    delta_rate_max: float = d('steer rate limit override [rad/s] (0: vehicle file)', 0.0)
    gamma_max: float = d('camber limit override [rad] (0: vehicle file)', 0.0)
    gamma_rate_max: float = d('camber rate limit override [rad/s] (0: vehicle file)', 0.0)
    observers: int = d('extra subscribers (recorders) each output must have before start', 0)
    stale_periods: float = d('realtime: a state older than this many periods is stale', 3.0)
    deadline_factor: float = d('realtime: QoS deadline = factor x period', 2.0)
    sched_priority: int = d(rc.SCHED_PRIORITY_TEXT, 0)
    executor: str = d(rc.EXECUTOR_TEXT, 'events')
    faults: str = d(rc.FAULTS_TEXT, '')

    def validate(self) -> None:
        rc.check_mode(self.mode)
        rc.check_sched_priority(self.sched_priority, self.mode)
        rc.check_executor(self.executor)
        rc.parse_faults(self.faults)
        require(self.config in CONFIGS, 'config', f'expected one of {list(CONFIGS)}')
        require(self.speed > 0.0, 'speed', 'must be positive')
        for name in ('mpc_hz', 'tick_hz', 'stale_periods', 'deadline_factor'):
            require(getattr(self, name) > 0.0, name, 'must be positive')
        ratio = self.tick_hz / self.mpc_hz
        require(abs(ratio - round(ratio)) < 1e-9, 'mpc_hz', 'must divide tick_hz')
        for name in ('delta_max', 'delta_rate_max', 'gamma_max', 'gamma_rate_max'):
            require(getattr(self, name) >= 0.0, name, 'must not be negative')
        require(self.observers >= 0, 'observers', 'must not be negative')


def read_path_file(file: str, speed: float) -> ReferencePath:
    """Polyline CSV with columns x, y[, v] (v default: ``speed``)."""
    try:
        with open(file) as handle:
            rows = list(csv.DictReader(handle))
        x = np.array([float(r['x']) for r in rows])
        y = np.array([float(r['y']) for r in rows])
        v = (np.array([float(r['v']) for r in rows]) if rows and 'v' in rows[0]
             else np.full(len(x), speed))
    except (OSError, KeyError, ValueError) as exc:
        raise ConfigError(file, 'path', f'cannot read a polyline x,y[,v] ({exc})') from exc
    return ReferencePath(x, y, v)


def path_message(path: ReferencePath, header: Header) -> Path:
    """nav_msgs/Path of the reference points (map frame)."""
    s = path.s
    prev = path.preview(s)
    msg = Path(header=header)
    for x, y, psi in zip(prev.x, prev.y, prev.psi):
        pose = PoseStamped(header=header)
        pose.pose.position.x = float(x)
        pose.pose.position.y = float(y)
        pose.pose.orientation.z = math.sin(0.5 * psi)
        pose.pose.orientation.w = math.cos(0.5 * psi)
        msg.poses.append(pose)
    return msg


class MpcNode(Node):
    def __init__(self) -> None:
        super().__init__('arc_tvc_mpc')
        self.p = p = rc.read_parameters(self, MpcNodeParams)
        vehicle = load_vehicle(p.vehicle_file or None)
        overrides = {name: getattr(p, name) for name in ('delta_max', 'delta_rate_max',
                                                          'gamma_max', 'gamma_rate_max')
                     if getattr(p, name) > 0.0}
        self.vehicle = dataclasses.replace(vehicle, **overrides)
        self.params = dataclasses.replace(load_mpc_params(p.mpc_file or None),
                                          Ts=1.0 / p.mpc_hz)
        self.tick_ns = rc.period_ns(p.tick_hz)
        self.mpc_ns = rc.period_ns(p.mpc_hz)
        self.mpc: LinearMpc | None = None
        # What the car's fault manager tells the MPC: the stuck camber angle, once.
        self.fault_manager = FaultManager(rc.parse_faults(p.faults))
        self.lockstep = p.mode == 'lockstep'
        period = 1.0 / p.mpc_hz
        self.monitor = rc.StepMonitor(self, period, self._stamp)
        # Models linearized in a step (speeds off the precomputed schedule): each costs ~0.5 ms.
        self.monitor.extra = lambda: ([] if self.mpc is None else
                                      [('schedule_misses', f'{self.mpc.schedule_misses}')])
        misses = self.monitor.count_deadline
        dl = 0.0 if self.lockstep else p.deadline_factor * period

        def pub(cls, topic, deadline=dl):
            ev = (PublisherEventCallbacks(deadline=misses(topic)) if deadline > 0.0
                  else None)
            return self.create_publisher(cls, topic, rc.reliable(rc.DEPTH, deadline),
                                         event_callbacks=ev)

        self.pub_steer = pub(SteeringCommand, rc.STEERING)
        self.pub_camber = pub(CamberCommand, rc.CAMBER)
        self.pub_mz = pub(YawMomentDemand, rc.YAW_MOMENT)
        self.pub_status = pub(MpcStatus, rc.MPC_STATUS, 0.0)
        state_dl = 0.0 if self.lockstep else p.deadline_factor / p.tick_hz
        self.sub_state = self.create_subscription(
            VehicleState, rc.STATE, self._on_state, rc.reliable(rc.DEPTH, state_dl),
            event_callbacks=(SubscriptionEventCallbacks(deadline=misses(rc.STATE))
                             if state_dl > 0.0 else None))
        self.latest_wall: float | None = None
        self.stepped_ns: int | None = None
        self.state_guard = StampGuard(self.tick_ns)
        self.clock = rc.ControllerClock(self, self.lockstep)
        self.step_header = Header(frame_id='map')
        self._predicted = Path()
        endpoints = [(self.pub_steer, 1 + p.observers), (self.pub_camber, 1 + p.observers),
                     (self.pub_mz, 1 + p.observers), (self.pub_status, p.observers),
                     (self.sub_state, 1)]
        endpoints += [(x, p.observers) for x in self.monitor.publishers]
        if p.path == 'topic':
            self.create_subscription(Path, rc.PATH, self._on_path, rc.path_qos())
        else:
            path = (dlc_path(speed=p.speed) if p.path == 'dlc'
                    else read_path_file(p.path, p.speed))
            self._set_path(path)
            self.pub_path = self.create_publisher(Path, rc.PATH, rc.path_qos())
            self.pub_path.publish(path_message(path, Header(frame_id='map')))
        self.gate = rc.StartGate(self, endpoints, self._start,
                                 condition=lambda: self.mpc is not None)

    def _stamp(self):
        return self.step_header.stamp

    def _set_path(self, path: ReferencePath) -> None:
        # A new path keeps the MPC's inputs, warm start and models (a replanner sends many).
        if self.mpc is not None:
            self.mpc.set_path(path)
            return
        self.mpc = LinearMpc(self.params, self.vehicle, self.p.config, path)

    def _on_path(self, msg: Path) -> None:
        # A rejected path leaves the one followed so far (or none: no step before a valid one).
        x = np.array([pose.pose.position.x for pose in msg.poses])
        y = np.array([pose.pose.position.y for pose in msg.poses])
        reason = path_reason(x, y) or frame_reason(msg.header.frame_id, PATH_FRAME)
        if reason:
            self.monitor.reject(rc.PATH, reason)
            return
        path = ReferencePath(x, y, np.full(len(x), self.p.speed))
        self._set_path(path)
        self.get_logger().info(f'{rc.PATH}: following a path of {path.length:.1f} m')

    def _start(self) -> None:
        if not self.lockstep:
            self.monitor.watchdogs[rc.STATE] = (self.p.stale_periods / self.p.tick_hz,
                                                lambda: self.latest_wall)

    def _on_state(self, msg: VehicleState) -> None:
        stamp = rc.stamp_ns(msg.header)
        reason = (state_reason(rc.state_fields(msg), self.vehicle.delta_max,
                               self.vehicle.gamma_max)
                  or frame_reason(msg.header.frame_id, STATE_FRAME)
                  or self.state_guard.reason(stamp, self.clock.now()))
        if reason:
            self.monitor.reject(rc.STATE, reason)
            return
        self.state_guard.accept(stamp)
        self.clock.observe(stamp)
        self.latest_wall = rc.wall()
        if self.lockstep:
            if stamp % self.mpc_ns == 0:
                self._step(msg)
            return
        # A state ends its watchdog's fallback (no step) at once, not at the next 1 Hz check.
        self.monitor.set_stale(rc.STATE, False, 0.0)
        if self.gate.ready and (self.stepped_ns is None
                                  or stamp - self.stepped_ns >= self.mpc_ns - self.tick_ns // 2):
            # Stepping on arrival, not on a timer of our own, spares the state a wait of up to
            # one period; with no new state there is no step (a command computed on an old
            # state would act on a car that has moved on).
            self.stepped_ns = stamp
            self._step(msg)

    def _step(self, msg: VehicleState) -> None:
        if self.mpc is None:
            self.get_logger().warn('no reference path yet: step skipped',
                                   throttle_duration_sec=1.0)
            return
        start = rc.wall()
        hold = self.fault_manager.camber_hold(rc.stamp_ns(msg.header) * 1e-9, msg.gamma_r)
        if hold is not None and CAMBER in self.mpc.channels:
            self.mpc.freeze_channel(CAMBER, hold)      # the hold survives later paths
        state = MpcState(x=msg.x, y=msg.y, psi=msg.yaw, vx=msg.vx, vy=msg.vy, r=msg.yaw_rate)
        result = self.mpc.step(state, mu=msg.mu_estimate)
        header = Header(stamp=msg.header.stamp, frame_id='base_link')
        self.step_header = header
        self.pub_steer.publish(SteeringCommand(header=header, delta_f=result.delta_f))
        self.pub_camber.publish(CamberCommand(header=header, gamma_r=result.gamma_r))
        self.pub_mz.publish(YawMomentDemand(header=header, delta_mz=result.delta_mz,
                                            fx_demand=result.fx_demand))
        self.pub_status.publish(self._status(result, msg.header.stamp))
        self.monitor.record(rc.wall() - start, msg.header.stamp)

    def _status(self, r: MpcResult, stamp) -> MpcStatus:
        header = Header(stamp=stamp, frame_id='map')
        # One Path object reused: building 50 PoseStamped per step cost ~0.5 ms.
        path = self._predicted
        if len(path.poses) != len(r.predicted_xy):
            path.poses = [PoseStamped() for _ in r.predicted_xy]
            for pose in path.poses:
                pose.pose.orientation.w = 1.0
        path.header = header
        for pose, (x, y) in zip(path.poses, r.predicted_xy.tolist()):
            pose.header = header
            pose.pose.position.x = x
            pose.pose.position.y = y
        return MpcStatus(header=header, config=self.p.config, solver_status=r.status,
                         solved=r.solved, fallback=r.fallback, iterations=r.iterations,
                         solve_time=r.solve_time_s, slack=r.slack, beta_bound=r.beta_bound,
                         e_y=r.e_y, e_psi=r.e_psi, predicted_path=path,
                         predicted_beta=r.predicted[:, 2].tolist(),
                         predicted_yaw_rate=r.predicted[:, 3].tolist())


def main(args: list[str] | None = None) -> None:
    rc.run_node('arc_tvc_mpc', MpcNode, args)


if __name__ == '__main__':
    main()
