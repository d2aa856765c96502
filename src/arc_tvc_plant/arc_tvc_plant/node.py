"""The plant node: the vehicle simulator core behind ROS topics (docs/sil.md).

The plant owns the simulation clock: it publishes ``/clock`` and stamps everything with it.
``lockstep``: publishes the clock, state and truth of tick k, waits for the commands of tick k,
integrates one tick, repeats; a silent input fails the run naming its publisher. ``realtime``:
holds the car at its initial state until every input is live, then integrates on a wall timer
with the latest commands held, falling back to a safe input when a command goes stale. The
tick protocol is ``core.loop``'s, the schedule and the fallback policy
``arc_tvc_core.schedule``'s; this file converts messages.
"""

from __future__ import annotations

import numpy as np
from ackermann_msgs.msg import AckermannDriveStamped
from builtin_interfaces.msg import Time
from nav_msgs.msg import Odometry
from rclpy.clock import Clock, ClockType
from rosgraph_msgs.msg import Clock as ClockMsg
from tf2_msgs.msg import TFMessage

from arc_tvc_core.schedule import CAMBER, STEERING, WHEEL_COMMAND, FallbackPolicy
from arc_tvc_core.validate import COMMAND_FRAME, camber_reason, steering_reason, torque_reason
from arc_tvc_msgs.msg import CamberCommand, PlantTruth, SteeringCommand, VehicleState, WheelCommand
from arc_tvc_plant.core.loop import PlantLoop, Wait
from arc_tvc_plant.environment_input import EnvironmentInput
from arc_tvc_plant.node_params import PlantNodeParams, plant_of
from arc_tvc_ros import convert, topics
from arc_tvc_ros.inputs import Input
from arc_tvc_ros.lifecycle import GraphNode
from arc_tvc_ros.monitor import wall
from arc_tvc_ros.runtime import run_node


class PlantNode(GraphNode):
    def __init__(self) -> None:
        super().__init__('arc_tvc_plant', PlantNodeParams)
        p = self.p
        if not p.lockstep:
            # A throwaway plant takes the numba compilation or cache load of the first step
            # (up to 0.5 s) before the start, not in the first tick.
            warm = plant_of(p)
            warm.step(np.zeros(6))
            warm.measure(p.mu_estimate)
            warm.truth()
        self.loop = PlantLoop(plant_of(p), p.rates(), FallbackPolicy(p.stale_periods,
                                                                     p.fallback_hold),
                              p.duration, p.lockstep, p.timeout, p.republish,
                              p.record_lead if p.lockstep else 0)
        self.done = False
        self.failure = ''
        self.sent: dict[int, float] = {}
        """Realtime: wall time each state was published, by stamp, until its wheel command."""
        self.wall = Clock(clock_type=ClockType.STEADY_TIME)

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
        vehicle = self.loop.plant.params.vehicle
        # The plant's clock is its simulated time k * tick in both modes (docs/sil.md).
        # Lockstep: each command on its channel's ticks, else the run would depend on arrivals.
        # Realtime: a command older than stale_periods of its channel is never applied.
        self.checks = {topic: Input(mon, topic, COMMAND_FRAME,
                                    round(self.loop.inputs.periods[channel] * 1e9), self._now_ns,
                                    round(self.loop.inputs.periods[channel] * 1e9)
                                    if p.lockstep else 0,
                                    p.max_age_ns(self.loop.inputs.periods[channel]))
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
                       deadline(self.loop.inputs.periods[channel]),
                       required=topic in (topics.CAMBER, topics.WHEEL_COMMAND))
        self.environment = EnvironmentInput(self, self.loop, p.duration,
                                            lambda env: plant_of(p, env))
        if self.loop.record_lead:
            self.input(Time, topics.RECORDED, self._on_recorded, latched=True)

    start_condition_text = 'a publisher on control/steering or control/ackermann'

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
        return self.loop.stamp_ns

    def _publish_state(self) -> None:
        t_ns = self._now_ns()
        m = self.loop.plant.measure(self.p.mu_estimate)
        if not self.p.lockstep:
            self.sent[t_ns] = wall()
            self.sent.pop(t_ns - 100 * self.loop.schedule.tick_ns, None)   # its command lost
        self.pub_clock.publish(ClockMsg(clock=convert.to_stamp(t_ns)))
        self.pub_state.publish(convert.state_message(m, t_ns))
        self.pub_odom.publish(convert.odometry_message(m, t_ns))
        self.pub_tf.publish(convert.tf_message(m, t_ns))

    def _on_command(self, topic: str, channel: str, msg, value, check) -> None:
        if not self.active:
            return
        v = value(msg)
        stamp = self.checks[topic].accept(msg, check(v))
        if stamp is None:
            return
        received = self.checks[topic].wall
        self.loop.inputs.accept(channel, stamp, v, received)
        if channel == WHEEL_COMMAND and stamp in self.sent:
            # State-to-actuation latency: the state's publication to its wheel command's arrival.
            self.monitor.latency.add(received - self.sent.pop(stamp))
        if self.p.lockstep:
            self._try_advance()

    def _step(self, u: np.ndarray, start: float) -> None:
        # The truth carries the commands the plant applies, so it goes out once u is known.
        self.pub_truth.publish(convert.truth_message(self.loop.plant.truth(u), self._now_ns()))
        self.loop.integrate(u)
        if not self.p.lockstep:
            self._publish_state()
        self.monitor.record(wall() - start)
        done = self.loop.progress()
        if done is not None:
            # About every 10 % of the run: graph.py and the tests follow the run.
            print(f'{topics.PROGRESS_LINE} {done:.3f}', flush=True)

    def _finish(self, failure: str = '') -> None:
        # The final /diagnostics of the run: a lockstep run may end between two 1 Hz ones.
        self.failure = failure
        self.monitor.publish_diagnostics()
        self.done = True

    # -- lockstep ----------------------------------------------------------------------------

    def _begin_tick(self) -> None:
        if self.loop.begin(wall()):
            self._publish_state()

    def _on_recorded(self, msg: Time) -> None:
        if self.active and not self.done and self.loop.recorded(convert.time_ns(msg)):
            self._publish_state()

    def _try_advance(self) -> None:
        u = None if self.done else self.loop.ready_input()
        if u is None:
            return
        self._step(u, wall())
        if self.loop.finished:
            self.pub_clock.publish(ClockMsg(clock=convert.to_stamp(self._now_ns())))
            self._finish()
        else:
            self._begin_tick()

    def _check_timeout(self) -> None:
        if self.done:
            return
        wait = self.loop.check_wait(wall())
        tick = f'lockstep tick {self.loop.k} (t = {self._now_ns() * 1e-9:.3f} s)'
        if wait is Wait.TIME_OUT and not self.loop.state_out:
            self._finish(f'{tick}: the recorder ({topics.RECORDED}) did not record the wheel '
                         f'command of tick {self.loop.k - self.loop.record_lead} within '
                         f'{self.p.timeout:g} s (record_lead {self.loop.record_lead})')
        elif wait is Wait.TIME_OUT:
            self._finish(f'{tick}: no {self.monitor.silent_inputs(self.loop.missing())} within '
                         f'{self.p.timeout:g} s')
        elif wait is Wait.REPUBLISH:
            self._publish_state()

    # -- realtime ----------------------------------------------------------------------------

    def _realtime_tick(self) -> None:
        start = wall()
        if self.loop.holding:
            # Held at the initial state (time stands still) until every input is live.
            silent = self.loop.silent()
            if silent:
                self._publish_state()
                if self.loop.hold_expired(start):
                    self.rt_timer.cancel()
                    self._finish(f'realtime: the car held at its initial state for '
                                 f'{self.p.timeout:g} s: no valid '
                                 f'{self.monitor.silent_inputs(silent)}')
                return
            self.get_logger().info('every input live: the run starts')
        u, stale = self.loop.inputs.realtime_input(start)
        for channel, (is_stale, age) in stale.items():
            self.monitor.set_stale(topics.CHANNELS[channel], is_stale, age)
        self._step(u, start)
        if self.loop.finished:
            self.rt_timer.cancel()
            self._finish()


def main(args: list[str] | None = None) -> None:
    run_node('arc_tvc_plant', PlantNode, args)


if __name__ == '__main__':
    main()
