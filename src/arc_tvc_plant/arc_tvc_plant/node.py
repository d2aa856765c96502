"""The plant node: the vehicle simulator core behind ROS topics (docs/sil.md).

The plant owns the simulation clock: it publishes ``/clock`` and stamps everything with it.
``lockstep``: publishes the clock, state and truth of tick k, waits for the commands of tick k,
integrates one tick, repeats; a silent input fails the run naming its publisher. ``realtime``:
holds the car at its initial state until every input is live, then integrates on a wall timer
with the latest commands held, falling back to a safe input when a command goes stale. The
schedule and the fallback policy are ``arc_tvc_core.schedule``'s; this file converts messages.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from ackermann_msgs.msg import AckermannDriveStamped
from nav_msgs.msg import Odometry
from rclpy.clock import Clock, ClockType
from rosgraph_msgs.msg import Clock as ClockMsg
from tf2_msgs.msg import TFMessage

from arc_tvc_core.config import require
from arc_tvc_core.faults import check_mu
from arc_tvc_core.limits import DURATION_MAX_S
from arc_tvc_core.schedule import (
    CAMBER,
    STEERING,
    WHEEL_COMMAND,
    FallbackPolicy,
    PlantInputs,
    Schedule,
)
from arc_tvc_core.validate import COMMAND_FRAME, camber_reason, steering_reason, torque_reason
from arc_tvc_msgs.msg import CamberCommand, PlantTruth, SteeringCommand, VehicleState, WheelCommand
from arc_tvc_plant.core.environment import Environment, environment_from_text
from arc_tvc_plant.core.params import load_plant_params
from arc_tvc_plant.core.plant import Plant, build_plant
from arc_tvc_plant.core.road import RoadFriction
from arc_tvc_ros import convert, topics
from arc_tvc_ros.inputs import Input
from arc_tvc_ros.lifecycle import GraphNode
from arc_tvc_ros.monitor import wall
from arc_tvc_ros.params import LoopParams, parse_faults
from arc_tvc_ros.params import describe as d
from arc_tvc_ros.runtime import run_node


@dataclass(frozen=True)
class PlantNodeParams(LoopParams):
    """ROS parameters of the plant node (graph.py writes them from the scenario file)."""

    speed: float = d('initial (straight-running) speed [m/s]', 140.0 / 3.6)
    mu: float = d('road friction [-]', 0.85)
    mu_estimate: float = d('friction estimate published with the state [-] (a run: the '
                           "scenario's mu_estimate, default its mu)", 0.85)
    x0: float = d('initial x [m]', 0.0)
    y0: float = d('initial y [m]', 0.0)
    psi0: float = d('initial heading [rad]', 0.0)
    duration: float = d('run length [s] (0 = endless)', 6.5)
    plant_hz: float = d('integration rate [Hz]', 1000.0)
    plant_file: str = d('plant.yaml (empty: the shipped one)', '')
    tire_file: str = d('tire file (empty: the shipped one)', '')
    timeout: float = d('wall time [s] to wait for a command before failing (lockstep: for the '
                       "commands of every tick; realtime: for every input's first valid one "
                       'while the car is held)', 10.0)
    republish: float = d("lockstep: while waiting for a tick's commands, publish its state "
                         'again after this long [s, wall] (a node that joined late gets it; '
                         '0: never)', 1.0)
    exit_when_done: bool = d('exit at the end of the run (else spin until stopped)', True)
    fallback_hold: float = d('realtime: stale steer is held this long [s], then zeroed', 0.5)
    environment: str = d('road grade, bank and wind: YAML of the environment: mapping of a '
                         'scenario (docs/plant.md; empty: level road, still air)', '')
    split_line_x: tuple[float, ...] = d('split_mu: ground X of the split line, increasing [m]',
                                        ())
    split_line_y: tuple[float, ...] = d('split_mu: ground Y of the split line [m]', ())

    def validate(self) -> None:
        super().validate()
        self.road()
        self.environment_spec()
        require(self.speed > 0.0, 'speed', 'must be positive')
        check_mu(self.mu, 'mu')
        check_mu(self.mu_estimate, 'mu_estimate')
        require(0.0 <= self.duration <= DURATION_MAX_S, 'duration',
                f'must be in [0, {DURATION_MAX_S:g}] s (0: endless)')
        require(self.timeout > 0.0, 'timeout', 'must be positive')
        require(self.republish >= 0.0, 'republish', 'must not be negative')
        require(self.fallback_hold >= 0.0, 'fallback_hold', 'must not be negative')

    def road(self) -> RoadFriction | None:
        """The road friction map of ``faults`` (None: uniform ``mu``); ValueError if invalid."""
        faults = parse_faults(self.faults)
        if not faults.road_changes:
            return None
        line = (np.array(self.split_line_x), np.array(self.split_line_y)) if (
            faults.split_mu is not None and self.split_line_x) else (None, None)
        try:
            return RoadFriction(self.mu, faults, *line)
        except ValueError as exc:
            raise ValueError(f'split_line_x: {str(exc).partition(": ")[2]}') from exc

    def environment_spec(self) -> Environment:
        """The :class:`Environment` of ``environment``; ValueError naming the key if invalid."""
        return environment_from_text(self.environment)


def plant_of(p: PlantNodeParams) -> Plant:
    """The plant core of these parameters."""
    params = load_plant_params(p.plant_file or None, vehicle_path=p.vehicle_file or None,
                               tire_path=p.tire_file or None)
    return build_plant(params, 1.0 / p.plant_hz, p.mu, p.speed, (p.x0, p.y0, p.psi0),
                       parse_faults(p.faults), p.road(), p.environment_spec())


class PlantNode(GraphNode):
    def __init__(self) -> None:
        super().__init__('arc_tvc_plant', PlantNodeParams)
        p = self.p
        self.plant = plant_of(p)
        if not p.lockstep:
            # A throwaway plant takes the numba compilation or cache load of the first step
            # (up to 0.5 s) before the start, not in the first tick.
            warm = plant_of(p)
            warm.step(np.zeros(6))
            warm.measure(p.mu_estimate)
            warm.truth()
        self.schedule = Schedule(p.rates())
        self.inputs = PlantInputs(self.schedule, FallbackPolicy(p.stale_periods,
                                                                p.fallback_hold))
        self.n_ticks = p.rates().n_ticks(p.duration)
        self.done = False
        self.failure = ''
        self.k = 0
        self.holding = not p.lockstep
        """Realtime: the car is held at its initial state until every input is live."""
        self.sent: dict[int, float] = {}
        """Realtime: wall time each state was published, by stamp, until its wheel command."""
        self.wall = Clock(clock_type=ClockType.STEADY_TIME)
        self._wait_since = self._sent_since = 0.0

    def configure(self) -> None:
        p = self.p
        tick_s = 1.0 / p.allocator_hz
        mon = self.monitored(tick_s, lambda: convert.to_stamp(self._now_ns()))

        def deadline(period: float) -> float:
            return 0.0 if p.lockstep else p.deadline_factor * period

        self.pub_clock = self.output(ClockMsg, topics.CLOCK)
        self.pub_state = self.output(VehicleState, topics.STATE, deadline(tick_s))
        self.pub_truth = self.output(PlantTruth, topics.TRUTH)
        self.pub_odom = self.output(Odometry, topics.ODOM, deadline(tick_s))
        self.pub_tf = self.output(TFMessage, topics.TF)
        vehicle = self.plant.params.vehicle
        # The plant's clock is its simulated time k * tick in both modes (docs/sil.md).
        # Lockstep: each command on its channel's ticks, else the run would depend on arrivals.
        # Realtime: a command older than stale_periods of its channel is never applied.
        self.checks = {topic: Input(mon, topic, COMMAND_FRAME,
                                    round(self.inputs.periods[channel] * 1e9), self._now_ns,
                                    round(self.inputs.periods[channel] * 1e9)
                                    if p.lockstep else 0,
                                    p.max_age_ns(self.inputs.periods[channel]))
                       for channel, topic in ((STEERING, topics.STEERING),
                                              (STEERING, topics.ACKERMANN),
                                              (CAMBER, topics.CAMBER),
                                              (WHEEL_COMMAND, topics.WHEEL_COMMAND))}
        # Per topic: message type, its channel, the applied value, the value's rejection reason.
        for topic, cls, channel, value, check in (
                (topics.STEERING, SteeringCommand, STEERING, convert.steering_value,
                 lambda v: steering_reason(v, vehicle)),
                (topics.ACKERMANN, AckermannDriveStamped, STEERING, convert.ackermann_value,
                 lambda v: steering_reason(v, vehicle)),
                (topics.CAMBER, CamberCommand, CAMBER, convert.camber_value,
                 lambda v: camber_reason(v, vehicle)),
                (topics.WHEEL_COMMAND, WheelCommand, WHEEL_COMMAND, convert.torque_value,
                 lambda v: torque_reason(v, vehicle))):
            self.input(cls, topic,
                       lambda msg, t=topic, c=channel, f=value, r=check:
                       self._on_command(t, c, msg, f, r),
                       deadline(self.inputs.periods[channel]),
                       required=topic in (topics.CAMBER, topics.WHEEL_COMMAND))

    def start_condition(self) -> bool:
        # Steering may come as a SteeringCommand or an AckermannDriveStamped.
        return any(self.count_publishers(self.resolve_topic_name(t))
                   for t in (topics.STEERING, topics.ACKERMANN))

    def activate(self) -> None:
        if self.p.lockstep:
            self._begin_tick()
            self.create_timer(0.1, self._check_timeout, clock=self.wall)
        else:
            self.rt_timer = self.create_timer(1.0 / self.p.allocator_hz, self._realtime_tick,
                                              clock=self.wall)

    # -- common ------------------------------------------------------------------------------

    def _now_ns(self) -> int:
        return self.schedule.stamp(self.k)

    def _publish_state(self) -> None:
        t_ns = self._now_ns()
        m = self.plant.measure(self.p.mu_estimate)
        if not self.p.lockstep:
            self.sent[t_ns] = wall()
            self.sent.pop(t_ns - 100 * self.schedule.tick_ns, None)   # its command never came
        self.pub_clock.publish(ClockMsg(clock=convert.to_stamp(t_ns)))
        self.pub_state.publish(convert.state_message(m, t_ns))
        self.pub_odom.publish(convert.odometry_message(m, t_ns))
        self.pub_tf.publish(convert.tf_message(m, t_ns))

    def _publish_truth(self, u: np.ndarray) -> None:
        # Once the tick's input is known: the truth carries the commands the plant applies.
        t_ns = self._now_ns()
        self.pub_truth.publish(convert.truth_message(self.plant.truth(u), t_ns))

    def _on_command(self, topic: str, channel: str, msg, value, check) -> None:
        if not self.active:
            return
        v = value(msg)
        stamp = self.checks[topic].accept(msg, check(v))
        if stamp is None:
            return
        received = self.checks[topic].wall
        self.inputs.accept(channel, stamp, v, received)
        if channel == WHEEL_COMMAND and stamp in self.sent:
            # State-to-actuation latency: the state's publication to its wheel command's arrival.
            self.monitor.latency.add(received - self.sent.pop(stamp))
        if self.p.lockstep:
            self._try_advance()

    def _silent(self, channels: list[str]) -> str:
        """The topics of silent input channels, each with its publishers and last rejection."""
        parts = []
        for channel in channels:
            topic = topics.CHANNELS[channel]
            rejected = self.monitor.rejections.last.get(topic)
            parts.append(f'{topic} (publishers: {self.monitor.source(topic)}'
                         + (f'; every message rejected, the last: {rejected})' if rejected
                            else ')'))
        return ', '.join(parts)

    def _progress(self) -> None:
        # About every 10 % of the run, in both modes: graph.py and the tests follow the run.
        n = self.n_ticks
        if n and self.k % max(1, n // 10) == 0:
            print(f'{topics.PROGRESS_LINE} {self.k / n:.3f}', flush=True)

    def _finish(self) -> None:
        # The final /diagnostics of the run: a lockstep run may end between two 1 Hz ones.
        self.monitor.publish_diagnostics()
        self.done = True

    def _integrate(self, u: np.ndarray) -> None:
        for _ in range(self.schedule.rates.steps_per_tick):
            self.plant.step(u)
        self.k += 1

    # -- lockstep ----------------------------------------------------------------------------

    def _begin_tick(self) -> None:
        self._publish_state()
        self._wait_since = self._sent_since = wall()

    def _try_advance(self) -> None:
        if self.done or not self.inputs.complete(self.k):
            return
        u = self.inputs.input()
        self._publish_truth(u)
        start = wall()
        self._integrate(u)
        self.monitor.record(wall() - start)
        self._progress()
        if self.n_ticks and self.k >= self.n_ticks:
            self.pub_clock.publish(ClockMsg(clock=convert.to_stamp(self._now_ns())))
            self._finish()
            return
        self._begin_tick()

    def _check_timeout(self) -> None:
        if self.done:
            return
        now = wall()
        if now - self._wait_since >= self.p.timeout:
            self.failure = (f'lockstep tick {self.k} (t = {self._now_ns() * 1e-9:.3f} s): no '
                            f'{self._silent(self.inputs.missing(self.k))} within '
                            f'{self.p.timeout:g} s')
            self._finish()
        elif self.p.republish and now - self._sent_since >= self.p.republish:
            self._publish_state()
            self._sent_since = now

    # -- realtime ----------------------------------------------------------------------------

    def _hold_timeout(self, silent: list[str], now: float) -> None:
        if not self._wait_since:
            self._wait_since = now
        if now - self._wait_since >= self.p.timeout:
            self.failure = (f'realtime: the car held at its initial state for '
                            f'{self.p.timeout:g} s: no valid {self._silent(silent)}')
            self.rt_timer.cancel()
            self._finish()

    def _realtime_tick(self) -> None:
        start = wall()
        if self.holding:
            # Held at the initial state (time stands still) until every input is live.
            silent = [c for c, entry in self.inputs.latest.items() if entry is None]
            if silent:
                self._publish_state()
                self._hold_timeout(silent, start)
                return
            self.holding = False
            self.get_logger().info('every input live: the run starts')
        u, stale = self.inputs.realtime_input(start)
        for channel, (is_stale, age) in stale.items():
            self.monitor.set_stale(topics.CHANNELS[channel], is_stale, age)
        self._publish_truth(u)
        self._integrate(u)
        self._publish_state()
        self.monitor.record(wall() - start)
        self._progress()
        if self.n_ticks and self.k >= self.n_ticks:
            self.rt_timer.cancel()
            self._finish()


def main(args: list[str] | None = None) -> None:
    run_node('arc_tvc_plant', PlantNode, args)


if __name__ == '__main__':
    main()
