"""Per-step timing (``StepTiming`` on ``timing``), watchdogs and the 1 Hz ``/diagnostics``."""

from __future__ import annotations

import time
from collections.abc import Callable

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from std_msgs.msg import Header

from arc_tvc_core.stats import LogHistogram
from arc_tvc_core.validate import Reason, Rejections
from arc_tvc_msgs.msg import StepTiming
from arc_tvc_ros.gate import UNKNOWN_NODE, QosMismatches
from arc_tvc_ros.qos import DEPTH, diagnostics_qos, reliable, timing_qos
from arc_tvc_ros.topics import CHANNELS, DIAGNOSTICS, TIMING


def wall() -> float:
    """Monotonic wall time [s] for compute-time measurements and watchdogs."""
    return time.perf_counter()


class StepMonitor:
    """Compute time per step (StepTiming on ``timing``) and a 1 Hz DiagnosticArray.

    Status: ERROR when an input is stale, WARN on any rejected input (:meth:`reject`), deadline
    miss or compute time over the period, else OK. Statistics cover the whole run so far, in
    constant memory (:class:`LogHistogram`: percentiles within 1 %, max exact).
    """

    def __init__(self, node: Node, period_s: float, stamp: Callable[[], object],
                 mismatches: QosMismatches | None = None) -> None:
        self._node = node
        self._name = node.get_name()
        self.period_s = period_s
        self._stamp = stamp
        self.mismatches = mismatches or QosMismatches(node)
        self._pub = node.create_publisher(StepTiming, TIMING, timing_qos(),
                                          event_callbacks=self.mismatches.publisher(TIMING))
        self._diag = node.create_publisher(DiagnosticArray, DIAGNOSTICS, diagnostics_qos(),
                                           event_callbacks=self.mismatches.publisher(DIAGNOSTICS))
        self.compute = LogHistogram()
        """Compute time per step [s]."""
        self.deadline_misses: dict[str, int] = {}
        self.stale: dict[str, bool] = {}
        self.sources: dict[str, str] = {}
        """Per input, its publishers' node names as last seen (for the stale message)."""
        self._received: set[str] = set()
        self.watchdogs: dict[str, tuple[float, Callable[[], float | None]]] = {}
        """Per input, (stale limit [s], wall time of its last valid message or None): for the
        nodes that step on arrival, whose steps stop with their input (:meth:`watch`)."""
        self._watch_timers: dict[str, object] = {}
        self.overruns = 0
        self.latency = LogHistogram()
        """State-to-actuation latency [s] (the plant, realtime): reported when any."""
        self.rejections = Rejections()
        self.skipped_backlog = 0
        """Valid messages passed over for a newer one after a stall (GraphNode.newest)."""
        self.late_outputs = 0
        """Steps whose output was not sent: it would have left past its age limit."""
        self.extra: Callable[[], list[tuple[str, str]]] | None = None
        """The node's own (key, value) pairs, appended to each /diagnostics."""
        self._step = 0
        self._timer = node.create_timer(1.0, self._periodic, clock=Clock(
            clock_type=ClockType.STEADY_TIME))

    @property
    def publishers(self) -> list:
        return [self._pub, self._diag]

    def record(self, compute_time: float, stamp=None) -> None:
        """Publish the timing record of one step."""
        met = compute_time <= self.period_s
        self.overruns += not met
        self.compute.add(compute_time)
        self._pub.publish(StepTiming(header=self._header(stamp), node=self._name,
                                     step=self._step, compute_time=compute_time,
                                     period=self.period_s, deadline_met=met))
        self._step += 1

    def count_deadline(self, topic: str) -> Callable:
        """QoS deadline event callback counting misses on ``topic``."""
        self.deadline_misses.setdefault(topic, 0)

        def callback(_status) -> None:
            self.deadline_misses[topic] += 1
        return callback

    def publisher(self, cls, topic: str, deadline_s: float = 0.0, depth: int = DEPTH,
                  latched: bool = False):
        """A reliable (lifecycle) publisher offering a QoS deadline (when > 0), misses counted.

        On a lifecycle node it is a managed publisher: silent while the node is inactive.
        ``latched``: transient local keeping the last message only, for late joiners.
        """
        depth = 1 if latched else depth
        events = self.mismatches.publisher(
            topic, deadline=self.count_deadline(topic) if deadline_s > 0.0 else None)
        create = getattr(self._node, 'create_lifecycle_publisher', self._node.create_publisher)
        return create(cls, topic, reliable(depth, deadline_s, latched), event_callbacks=events)

    def subscription(self, cls, topic: str, callback: Callable, deadline_s: float = 0.0,
                     latched: bool = False):
        """A subscription any ordinary publisher matches (reliable, volatile, no deadline).

        The deadline is not requested (a publisher that offers none, the ROS default, would
        never match): the gaps between arrivals are measured against it instead, and each
        period without a message counts as a miss on /diagnostics (``deadline_misses/<topic>``),
        as a QoS deadline event would.
        """
        if deadline_s > 0.0:
            self.deadline_misses.setdefault(topic, 0)
            last = [None]
            inner = callback

            def callback(msg) -> None:
                now = wall()
                if last[0] is not None and now - last[0] > deadline_s:
                    self.deadline_misses[topic] += int((now - last[0]) / deadline_s)
                last[0] = now
                inner(msg)
        return self._node.create_subscription(
            cls, topic, callback, reliable(DEPTH, latched=latched),
            event_callbacks=self.mismatches.subscription(topic))

    def silent_inputs(self, channels: list[str]) -> str:
        """The topics of silent command channels, each with its publishers and last rejection.

        ``channels``: names of ``arc_tvc_core.schedule``'s channels (``topics.CHANNELS``).
        """
        parts = []
        for channel in channels:
            topic = CHANNELS[channel]
            rejected = self.rejections.last.get(topic)
            parts.append(f'{topic} (publishers: {self.source(topic)}'
                         + (f'; every message rejected, the last: {rejected})' if rejected
                            else ')'))
        return ', '.join(parts)

    def source(self, topic: str) -> str:
        """Node names of the publishers of ``topic``, from the DDS graph; remembered once seen.

        A publisher killed with SIGKILL stays in the graph until its lease ends, so the name is
        still found when its input goes stale; the first freshness of an input records it
        earlier (:meth:`set_stale`).
        """
        if topic not in self.sources:
            info = self._node.get_publishers_info_by_topic(self._node.resolve_topic_name(topic))
            # A participant's node names arrive after its endpoints: until then, ask again.
            names = sorted({i.node_name for i in info} - {UNKNOWN_NODE})
            if not names:
                return 'an unnamed node' if info else 'no publisher'
            self.sources[topic] = ', '.join(names)
        return self.sources[topic]

    def set_stale(self, topic: str, stale: bool, age: float | None) -> None:
        """Watchdog state of an input; ``age`` [s] of its last valid message (None: never).

        A change once the input has been received is logged and published on /diagnostics at
        once (not at the next 1 Hz one), so that the bag has the time of each fallback.
        """
        was = self.stale.get(topic, True)   # never received: stale
        self.stale[topic] = stale
        if stale == was or age is None:
            return
        if not stale and topic not in self._received:   # the first message: no fallback ended
            self._received.add(topic)
            self.source(topic)
            return
        if stale:
            self._node.get_logger().error(
                f'{topic} stale ({age:.3f} s since the last from {self.source(topic)}): '
                'safe fallback applied')
        else:
            self._node.get_logger().info(f'{topic} fresh again: fallback ended')
        self.publish_diagnostics()

    def log_error(self, text: str) -> None:
        """Log an error of the node (the monitor's logger is the node's)."""
        self._node.get_logger().error(text)

    def reject(self, topic: str, reason: Reason, log: bool = True) -> None:
        """Count a rejected message on ``topic`` by field and kind; ``log``: warn (1 Hz)."""
        self.rejections.add(topic, reason)
        if log:
            self._node.get_logger().warn(f'{topic}: message rejected ({reason})',
                                         throttle_duration_sec=1.0)

    def watch(self, topic: str, limit_s: float, received: Callable[[], float | None]) -> None:
        """Watch an input: stale once ``limit_s`` [s] pass without a valid message.

        A timer restarted by every valid message (:meth:`fed`) fires ``limit_s`` after the last
        one, so a dead publisher is detected within the limit (3 periods), not at the next
        1 Hz /diagnostics.
        """
        self.watchdogs[topic] = (limit_s, received)
        self._watch_timers[topic] = self._node.create_timer(
            limit_s, lambda: self._check(topic), clock=Clock(clock_type=ClockType.STEADY_TIME))

    def fed(self, topic: str) -> None:
        """A valid message of ``topic`` came: its watchdog starts over."""
        timer = self._watch_timers.get(topic)
        if timer is not None:
            timer.reset()

    def _check(self, topic: str) -> None:
        limit, received = self.watchdogs[topic]
        last = received()
        age = None if last is None else wall() - last
        self.set_stale(topic, age is None or age > limit, age)

    def _header(self, stamp=None) -> Header:
        return Header(stamp=stamp if stamp is not None else self._stamp(), frame_id='')

    def _periodic(self) -> None:
        if not getattr(self._node, 'active', True):
            return      # a managed node reports once it runs (another run's inactive nodes too)
        for topic in self.watchdogs:
            self._check(topic)
        self.publish_diagnostics()

    def publish_diagnostics(self) -> None:
        t = self.compute
        misses = sum(self.deadline_misses.values())
        stale = sorted(k for k, v in self.stale.items() if v)
        if stale:
            level, text = DiagnosticStatus.ERROR, 'stale input: ' + ', '.join(
                f'{k} (from {self.source(k)})' for k in stale)
        elif self.rejections.total:
            level = DiagnosticStatus.WARN
            text = 'rejected input: ' + ', '.join(
                f'{k} ({v})' for k, v in sorted(self.rejections.last.items()))
        elif misses or self.overruns:
            level, text = DiagnosticStatus.WARN, 'deadline misses or compute overruns'
        else:
            level, text = DiagnosticStatus.OK, 'ok'
        values = [('steps', f'{self._step}'), ('period_s', f'{self.period_s:.6f}'),
                  ('compute_p50_s', f'{t.quantile(0.5) if t.count else 0.0:.6f}'),
                  ('compute_p99_s', f'{t.quantile(0.99) if t.count else 0.0:.6f}'),
                  ('compute_max_s', f'{t.max if t.count else 0.0:.6f}'),
                  ('overruns', f'{self.overruns}'),
                  ('deadline_misses', f'{misses}')]
        if (lat := self.latency).count:
            values += [('latency_p50_s', f'{lat.quantile(0.5):.6f}'),
                       ('latency_p99_s', f'{lat.quantile(0.99):.6f}'),
                       ('latency_max_s', f'{lat.max:.6f}'), ('latency_n', f'{lat.count}')]
        values += [(f'deadline_misses/{k}', f'{v}') for k, v in self.deadline_misses.items()]
        values += [(f'stale/{k}', str(v).lower()) for k, v in self.stale.items()]
        values += [(f'source/{k}', v) for k, v in self.sources.items()]
        values += self.rejections.values()
        if self.skipped_backlog:
            values.append(('skipped_backlog', f'{self.skipped_backlog}'))
        if self.late_outputs:
            values.append(('late_outputs', f'{self.late_outputs}'))
        if self.extra is not None:
            values += self.extra()
        status = DiagnosticStatus(level=level, name=self._name, message=text,
                                  hardware_id='arc_tvc',
                                  values=[KeyValue(key=k, value=v) for k, v in values])
        self._diag.publish(DiagnosticArray(header=self._header(), status=[status]))
