"""The replay node: publishes the messages of a bag again (docs/sil.md).

``lockstep`` (the regression test of controller changes): stands in for the plant. It publishes
the recorded state of tick k (and /clock), waits for the commands stamped for tick k from the
controller nodes under test, then goes on; the commands they send can be compared with the
recorded ones. ``realtime``: publishes the chosen topics with their recorded spacing divided by
``rate``, the recorded /clock with them (or, from a bag without one, /clock from the states'
stamps), so realtime controllers on simulation time run on a recorded realtime run. Every
topic is offered with the QoS its publishers offered when it was recorded; payloads are
republished byte for byte.
"""

from __future__ import annotations

import time
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

import yaml
from rclpy.clock import Clock, ClockType
from rclpy.duration import Duration
from rclpy.qos import (
    DurabilityPolicy,
    HistoryPolicy,
    LivelinessPolicy,
    QoSProfile,
    ReliabilityPolicy,
)
from rosgraph_msgs.msg import Clock as ClockMsg

from arc_tvc_core.config import require
from arc_tvc_core.schedule import period_ns
from arc_tvc_ros import topics as tp
from arc_tvc_ros.convert import stamp_ns, to_stamp
from arc_tvc_ros.gate import Endpoint
from arc_tvc_ros.lifecycle import GraphNode
from arc_tvc_ros.params import NodeParams
from arc_tvc_ros.params import describe as d
from arc_tvc_ros.qos import DEPTH, reliable
from arc_tvc_ros.runtime import run_node
from arc_tvc_sim.bag import TOPICS, raw_messages, read_metadata, stamp_of
from arc_tvc_sim.recorder import msg_class


def recorded_qos(bag_dir: Path) -> dict[str, QoSProfile]:
    """The first QoS profile each topic's publishers offered when the bag was recorded."""
    out = {}
    for entry in read_metadata(bag_dir).get('topics_with_message_count', []):
        meta = entry['topic_metadata']
        profiles = meta.get('offered_qos_profiles') or []
        if isinstance(profiles, str):       # an older layout: the profiles as a YAML text
            profiles = yaml.safe_load(profiles) or []
        if profiles:
            out[meta['name']] = qos_profile(profiles[0])
    return out


def qos_profile(d: dict) -> QoSProfile:
    """An rclpy QoSProfile of a profile as the bag's metadata holds it (names or numbers).

    DDS discovery does not carry a writer's history and depth, so a recording has them as
    unknown and 0 (rosbag2's too): the replay then keeps the last :data:`DEPTH`, as our own
    writers do.
    """
    def policy(enum, value):
        return enum(value) if isinstance(value, int) else enum[value.upper()]

    def duration(t: dict) -> Duration:
        return Duration(seconds=t['sec'], nanoseconds=t['nsec'])

    history = policy(HistoryPolicy, d['history'])
    if history not in (HistoryPolicy.KEEP_LAST, HistoryPolicy.KEEP_ALL):
        history = HistoryPolicy.KEEP_LAST
    return QoSProfile(history=history, depth=d['depth'] or DEPTH,
                      reliability=policy(ReliabilityPolicy, d['reliability']),
                      durability=policy(DurabilityPolicy, d['durability']),
                      deadline=duration(d['deadline']), lifespan=duration(d['lifespan']),
                      liveliness=policy(LivelinessPolicy, d['liveliness']),
                      liveliness_lease_duration=duration(d['liveliness_lease_duration']))


PLANT_OUTPUTS = (tp.STATE, tp.TRUTH, tp.ODOM, tp.TF)
"""What the replay publishes by default in lockstep: what the plant would."""


@dataclass(frozen=True)
class ReplayParams(NodeParams):
    """ROS parameters of the replay node.

    ``mode`` lockstep: stand in for the plant; realtime: the recorded timing.
    """

    bag: str = d('bag directory to replay', '')
    topics: tuple[str, ...] = d('topics to publish (empty: what the plant publishes in '
                                'lockstep, every recorded topic in realtime)', ('',))
    rate: float = d('realtime: playback speed factor', 1.0)
    mpc_hz: float = d('lockstep: MPC rate [Hz] (steer and camber awaited on its ticks)', 50.0)
    timeout: float = d('lockstep: wall time [s] to wait for the commands of a tick', 10.0)
    exit_when_done: bool = d('exit at the end of the replay (else spin until stopped)', True)

    def validate(self) -> None:
        super().validate()
        require(bool(self.bag) and (Path(self.bag) / 'metadata.yaml').is_file(), 'bag',
                f'{self.bag!r} is not a bag directory')
        for name in ('rate', 'mpc_hz', 'timeout'):
            require(getattr(self, name) > 0.0, name, 'must be positive')
        unknown = sorted({t for t in self.topics if t} - set(TOPICS))
        require(not unknown, 'topics', f'unknown topic {unknown[:1]} (known: '
                f'{", ".join(TOPICS)})')


class ReplayNode(GraphNode):
    def __init__(self) -> None:
        super().__init__('arc_tvc_replay', ReplayParams)
        p = self.p
        self.lockstep = p.mode == 'lockstep'
        chosen = [t for t in p.topics if t] or (list(PLANT_OUTPUTS) if self.lockstep
                                                else list(TOPICS))
        # The bag's messages in log-time order: (log time, topic, raw payload); one that does
        # not decode (another node's garbage) is not republished.
        names = {tp.absolute(t): t for t in chosen}
        undecodable: Counter = Counter()
        self.messages = [(t, names[topic], raw)
                         for t, topic, raw in raw_messages(p.bag, list(names), undecodable)]
        if undecodable:
            skipped = ', '.join(f'{topic} {n}' for topic, n in undecodable.items())
            self.get_logger().warning(f'undecodable messages in the bag, not replayed: {skipped}')
        self.chosen = sorted(set(chosen) - {tp.CLOCK})
        # A bag without /clock (lockstep, or chosen without it) gets one from the stamps.
        self.own_clock = self.lockstep or tp.CLOCK not in {t for _, t, _ in self.messages}
        self.i = 0
        self.done = False
        self.failure = ''
        self.wall = Clock(clock_type=ClockType.STEADY_TIME)
        if self.lockstep:
            groups: dict[int, list[tuple[str, bytes]]] = {}
            for _, topic, raw in self.messages:
                groups.setdefault(stamp_of(raw, topic == tp.TF), []).append((topic, raw))
            self.ticks = [(t, sorted(g, key=lambda m: m[0] != tp.STATE))
                          for t, g in sorted(groups.items())
                          if any(topic == tp.STATE for topic, _ in g)]
            self.mpc_ns = period_ns(p.mpc_hz)
            self.latest: dict[str, int] = {}

    def configure(self) -> None:
        self.monitored(1.0, lambda: to_stamp(0))
        offered = recorded_qos(Path(self.p.bag))
        self.pubs = {}
        for topic in [*self.chosen, tp.CLOCK]:
            qos = offered.get(self.resolve_topic_name(topic), reliable(DEPTH))
            create = self.create_lifecycle_publisher
            self.pubs[topic] = create(msg_class(TOPICS[topic]), topic, qos)
            self._endpoints.append(Endpoint(self.pubs[topic], needs_peer=False))
        if self.lockstep:
            for topic in (tp.STEERING, tp.CAMBER, tp.WHEEL_COMMAND):
                self.input(msg_class(TOPICS[topic]), topic,
                           lambda msg, t=topic: self._on_command(t, msg))

    def activate(self) -> None:
        self.started = time.monotonic()
        if self.lockstep:
            self._publish_tick()
            self.create_timer(0.1, self._check_timeout, clock=self.wall)
        else:
            self.t0 = self.messages[0][0] if self.messages else 0
            self.clock_ns = -1
            self.rt_timer = self.create_timer(0.001, self._realtime, clock=self.wall)

    # -- lockstep: one recorded state per tick, then wait for the commands -------------------

    def _publish_tick(self) -> None:
        """Publish the messages stamped like the next recorded state (the state first)."""
        self.waiting_since = time.monotonic()
        if self.i >= len(self.ticks):
            # As the plant does: a last /clock one tick on, once the final tick is commanded.
            step = self.ticks[-1][0] - self.ticks[-2][0] if len(self.ticks) > 1 else 0
            self.pubs[tp.CLOCK].publish(ClockMsg(clock=to_stamp(self.t_ns + step)))
            self.done = True
            return
        self.t_ns, group = self.ticks[self.i]
        self.i += 1
        self.pubs[tp.CLOCK].publish(ClockMsg(clock=to_stamp(self.t_ns)))
        for topic, raw in group:
            self.pubs[topic].publish(raw)

    def _needed(self) -> list[str]:
        if self.t_ns % self.mpc_ns == 0:
            return [tp.STEERING, tp.CAMBER, tp.WHEEL_COMMAND]
        return [tp.WHEEL_COMMAND]

    def _on_command(self, topic: str, msg) -> None:
        self.latest[topic] = stamp_ns(msg.header)
        if self.done or not self.active:
            return
        if all(self.latest.get(t) == self.t_ns for t in self._needed()):
            self._publish_tick()

    def _check_timeout(self) -> None:
        if not self.done and time.monotonic() - self.waiting_since > self.p.timeout:
            silent = [t for t in self._needed() if self.latest.get(t) != self.t_ns]
            self.failure = (f'replay at t = {self.t_ns * 1e-9:.3f} s: no {", ".join(silent)} '
                            f'within {self.p.timeout:g} s')
            self.done = True

    # -- realtime: recorded spacing / rate ---------------------------------------------------

    def _realtime(self) -> None:
        elapsed = (time.monotonic() - self.started) * self.p.rate
        while self.i < len(self.messages):
            t, topic, raw = self.messages[self.i]
            if (t - self.t0) * 1e-9 > elapsed:
                break
            if self.own_clock and topic == tp.STATE:
                stamp = stamp_of(raw, False)
                if stamp != self.clock_ns:
                    self.clock_ns = stamp
                    self.pubs[tp.CLOCK].publish(ClockMsg(clock=to_stamp(stamp)))
            self.pubs[topic].publish(raw)
            self.i += 1
        if self.i >= len(self.messages):
            self.rt_timer.cancel()
            self.done = True


def main(args: list[str] | None = None) -> None:
    run_node('arc_tvc_replay', ReplayNode, args)


if __name__ == '__main__':
    main()
