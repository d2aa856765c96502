"""The live view: a Foxglove WebSocket server on the graph's topics and its scene, rviz markers.

A node beside the graph (docs/live.md). It listens to every topic of the graph
(:data:`arc_tvc_ros.topics.TYPES`) with best-effort readers, relays each message as received
(raw CDR, ``ros2msg`` schemas: what the recorder writes; in batches, ``relay_hz`` times a
second, rather than woken by each) on a Foxglove WebSocket server, and
draws the scene (:class:`arc_tvc_sim.scene.SceneFeed`) on the scene channels
(:data:`arc_tvc_sim.scene.CHANNELS`) and as rviz markers on ``viz/scene`` and ``viz/course``.
Every message is logged at its stamp and the server's time is the newest ``/clock`` or state
heard (the simulation clock), so a client sees the run on simulation time, in lockstep and in
realtime alike.

It never holds the graph up: no node waits for it at start-up (it is in no one's
``wait_for``), no writer waits for its best-effort readers or resends to them, and the server
keeps at most ``backlog`` messages per client, dropping a slow client's oldest (a stalled client
loses data, the node does not block). It runs at a lower priority (``nice``) than the graph's
nodes, and hears, converts and draws only what a client or an rviz display subscribes to (its
readers come and go with the subscriptions).
"""

from __future__ import annotations

import os
import socket
import threading
from collections import Counter
from dataclasses import dataclass

import foxglove
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from visualization_msgs.msg import MarkerArray

from arc_tvc_core.config import ConfigError, require
from arc_tvc_core.vehicle import load_vehicle
from arc_tvc_ros import topics as tp
from arc_tvc_ros.convert import (
    CdrReader,
    marker_array,
    path_reference_of_cdr,
    prediction_of_cdr,
)
from arc_tvc_ros.lifecycle import GraphNode
from arc_tvc_ros.params import NodeParams
from arc_tvc_ros.params import describe as d
from arc_tvc_ros.qos import markers_qos, path_qos, viewer_qos
from arc_tvc_ros.runtime import run_node
from arc_tvc_sim.core.scenario import Scenario
from arc_tvc_sim.core.scene import course_cones
from arc_tvc_sim.recorder import LATCHED, message_definitions, msg_class, stamp_of
from arc_tvc_sim.scene import (
    CAR,
    CHANNELS,
    COURSE,
    LIVE_SERIES_HZ,
    PREDICTION,
    SCENE_HZ,
    SOURCES,
    SceneChannels,
    SceneFeed,
)

NAME = 'arc_tvc_live'
HOST = '127.0.0.1'
DEFAULT_PORT = 8765
COURSES = ('iso3888', 'none')
RELAY_HZ = 25.0
"""Default rate of the relay [Hz of wall time]: a viewer's frame rate. Woken by each message
(450 a second for the layout's channels), the executor's dispatch and the thread switches cost
the live view about a third of its CPU (docs/history/live-view.md)."""


@dataclass(frozen=True)
class LiveParams(NodeParams):
    """ROS parameters of the live view."""

    port: int = d('WebSocket port on 127.0.0.1 (0: a free one, printed with the address)',
                  DEFAULT_PORT)
    course: str = d("the course drawn: 'iso3888' (the ISO 3888-1 cones of the DLC) or 'none'",
                    'iso3888')
    scene_hz: float = d('rate of the car and the prediction in the scene and the markers [Hz of '
                        'simulated time]', SCENE_HZ)
    series_hz: float = d('rate of the plotted series [Hz of simulated time]',
                         LIVE_SERIES_HZ)
    relay_hz: float = d('rate at which the readers are emptied and what they hold is relayed and '
                        'drawn [Hz of wall time]: one wake-up per period, not one per message',
                        RELAY_HZ)
    backlog: int = d('messages the server keeps per client; a client that falls behind loses '
                     'the oldest', 1024)
    markers: bool = d('publish the scene as rviz markers on viz/scene and viz/course', True)
    nice: int = d('niceness added to the process (0-19): on a busy machine the graph runs '
                  'first', 10)

    def validate(self) -> None:
        super().validate()
        require(0 <= self.port <= 65535, 'port', 'must be in [0, 65535]')
        require(self.course in COURSES, 'course',
                f'expected one of {list(COURSES)}, got {self.course!r}')
        for name in ('scene_hz', 'series_hz', 'relay_hz'):
            require(0.0 < getattr(self, name) <= 1000.0, name, 'must be in (0, 1000] Hz')
        require(self.backlog >= 1, 'backlog', 'must be >= 1')
        require(0 <= self.nice <= 19, 'nice', 'must be in [0, 19]')


def port_in_use(port: int, host: str = HOST) -> str:
    """'' if a server can listen on ``host:port``, else why not (one line naming the port)."""
    if port == 0:
        return ''
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
        try:
            sock.bind((host, port))
        except OSError as exc:
            return f'port {port} on {host} is not free ({exc.strerror})'
    return ''


class _Listener(foxglove.ServerListener):
    """What the clients subscribe to, counted per channel topic.

    Called on the server's threads: it only counts under a lock and sets flags, which the
    node's timer reads.
    """

    def __init__(self) -> None:
        self.lock = threading.Lock()
        self.subscribers: Counter = Counter()
        self.changed = threading.Event()
        self.resend = threading.Event()
        """A client subscribed to the course: it is sent again."""

    def on_subscribe(self, client, channel) -> None:
        with self.lock:
            self.subscribers[channel.topic] += 1
        self.changed.set()
        if channel.topic == CHANNELS[COURSE]:
            self.resend.set()

    def on_unsubscribe(self, client, channel) -> None:
        with self.lock:
            self.subscribers[channel.topic] -= 1
        self.changed.set()

    def topics(self) -> set[str]:
        with self.lock:
            return {topic for topic, n in self.subscribers.items() if n > 0}


CLOCKS = (tp.CLOCK, tp.STATE)
"""Topics whose stamps are the plant's time, the server's."""
ALWAYS = (tp.PATH, tp.TRAJECTORY)
"""Topics the live view always hears: the path of the course and of e_y."""


class LiveNode(GraphNode):
    """The live view (see the module): its server starts at construction.

    From configure on, its readers follow what the clients and rviz subscribe to.
    """

    def __init__(self) -> None:
        super().__init__(NAME, LiveParams)
        p = self.p
        if p.nice:
            os.nice(p.nice)
        self.feed = SceneFeed(load_vehicle(),
                              course_cones() if p.course == 'iso3888' else None, p.scene_hz,
                              p.series_hz)
        self.fox = foxglove.Context()
        defs = message_definitions(list(tp.TYPES.values()))
        self.classes = {t: msg_class(n) for t, n in tp.TYPES.items()}
        self.cdr = {t: CdrReader(self.classes[t]) for t in (tp.STATE, tp.TRUTH, tp.WHEEL_COMMAND)}
        """The scene's frequent sources, read straight from their payloads."""
        self.raw = {t: foxglove.Channel(
            self.resolve_topic_name(t), message_encoding='cdr', context=self.fox,
            schema=foxglove.Schema(name=n, encoding='ros2msg', data=defs[n].encode()))
            for t, n in tp.TYPES.items()}
        self.scene = SceneChannels(self.fox)
        self.listener = _Listener()
        self.readers: dict[str, list] = {}
        """Topic -> its readers, only while a client or an rviz display needs the topic."""
        self.reader_node = Node(f'{NAME}_readers', namespace=self.get_namespace(),
                                use_global_arguments=False, start_parameter_services=False,
                                enable_rosout=False)
        """The readers' node, in no executor: :meth:`_drain` takes what they hold."""
        self._latest: dict[str, bytes] = {}
        self.undecodable: Counter = Counter()
        self.clock_ns = 0
        try:
            self.server = foxglove.start_server(
                name='arc_tvc', host=HOST, port=p.port, context=self.fox,
                capabilities=[foxglove.Capability.Time], message_backlog_size=p.backlog,
                server_listener=self.listener)
        except RuntimeError as exc:
            raise ConfigError(f'parameters of node {self.get_fully_qualified_name()}', 'port',
                              f'{p.port} on {HOST}: {exc}') from exc
        self.pub_scene = self.pub_course = None
        self.rviz = False
        """An rviz display subscribes to viz/scene (refreshed every 0.1 s)."""
        print(f'{tp.LIVE_LINE} ws://{HOST}:{self.server.port}', flush=True)

    def configure(self) -> None:
        if self.p.markers:
            self.pub_scene = self.create_lifecycle_publisher(MarkerArray, tp.VIZ_SCENE,
                                                             markers_qos())
            self.pub_course = self.create_lifecycle_publisher(MarkerArray, tp.VIZ_COURSE,
                                                              path_qos())
        self._follow()
        steady = Clock(clock_type=ClockType.STEADY_TIME)
        self.create_timer(0.1, self._poll, clock=steady)
        self.create_timer(1.0 / self.p.relay_hz, self._drain, clock=steady)

    def needed(self) -> set[str]:
        """The graph's topics someone needs now.

        The clients' raw channels, the sources of their scene channels and, while rviz listens,
        those of the car and the prediction; and :data:`ALWAYS`.
        """
        wanted = self.listener.topics()
        topics = set(ALWAYS) | {t for t, ch in self.raw.items() if ch.topic() in wanted}
        for topic, keys in SOURCES.items():
            if any(CHANNELS[k] in wanted for k in keys) or (
                    self.rviz and {CAR, PREDICTION} & set(keys)):
                topics.add(topic)
        return topics

    def _follow(self) -> None:
        """Subscribe to the topics needed, leave those no longer needed.

        Every reader is best effort (no writer waits for it); the latched path has a reliable,
        transient-local one too, which gets what was published before it joined. They belong to
        :attr:`reader_node`, which no executor spins: :meth:`_drain` empties them.
        """
        needed = self.needed()
        for topic in set(self.readers) - needed:
            for sub in self.readers.pop(topic):
                self.reader_node.destroy_subscription(sub)
        for topic in needed - set(self.readers):
            qos_list = [viewer_qos()] + ([path_qos()] if topic in LATCHED else [])
            self.readers[topic] = [
                self.reader_node.create_subscription(
                    self.classes[topic], self.resolve_topic_name(topic), _never, qos, raw=True)
                for qos in qos_list]

    def _drain(self) -> None:
        """Relay and draw what the readers received since the last call, in stamp order.

        A reader keeps its last ``viewer_qos`` depth (100) messages: a live view starved for
        longer than that loses the oldest, as a slow client does.
        """
        batch = []
        for topic, subs in self.readers.items():
            tf = topic == tp.TF
            for sub in subs:
                take = sub.handle.take_message
                while (taken := take(sub.msg_type, True)) is not None:
                    raw = taken[0]
                    batch.append((stamp_of(raw, tf), topic, raw))
        if batch:
            self.relay(batch)

    def relay(self, batch: list[tuple[int, str, bytes]]) -> None:
        """Relay and draw messages (stamp [ns], topic, payload), in stamp order.

        Everything is drawn first and then logged in one burst, so that the server's threads,
        woken by one message, find more of them queued: their wake-ups went from 715 to 515 a
        second for the 350 messages a second that a client of the layout gets
        (docs/history/live-view.md).
        """
        batch.sort(key=_first)
        newest = max((t for t, topic, _ in batch if topic in CLOCKS), default=0)
        if newest > self.clock_ns:   # the plant's time, once per batch
            self.clock_ns = newest
            self.server.broadcast_time(newest)
        out: list[tuple] = []
        for t, topic, raw in batch:
            self._on_raw(topic, raw, t, out)
        for log, message, t in out:
            log(message, log_time=t)

    def activate(self) -> None:
        if self.pub_course is not None:
            self.pub_course.publish(marker_array([self.feed.course]))

    def _rviz(self) -> bool:
        return self.pub_scene is not None and self.pub_scene.get_subscription_count() > 0

    def _on_raw(self, topic: str, raw: bytes, t: int, out: list[tuple]) -> None:
        """Draw one message of ``topic`` stamped ``t`` [ns]; append what to log to ``out``.

        Each item is (a channel's log, the message, its log time).
        """
        if topic in LATCHED:
            if self._latest.get(topic) == raw:
                return      # the other reader had it already
            self._latest[topic] = raw
        channel = self.raw[topic]
        if channel.has_sinks():
            out.append((channel.log, raw, t))
        wanted = tuple(k for k in self.feed.outputs(topic, t)
                       if k == COURSE or self.scene.has_sinks(k)
                       or (k in (CAR, PREDICTION) and self.rviz))
        if not wanted:
            return
        try:
            if topic == tp.MPC_STATUS:
                msg = prediction_of_cdr(raw)
            elif topic in self.cdr:
                msg = self.cdr[topic](raw)
            else:   # a path
                msg = path_reference_of_cdr(raw, topic == tp.TRAJECTORY, 0.0)
                if msg[0] is not None and msg[0].kind == 'undecodable':
                    raise ValueError(msg[0])
        except Exception:   # noqa: BLE001  (a foreign, undecodable payload: relayed, not drawn)
            self.undecodable[topic] += 1
            self.get_logger().warn(f'{topic}: undecodable message, not drawn',
                                   throttle_duration_sec=5.0)
            return
        if topic == tp.MPC_STATUS:
            outputs = self.feed.prediction(*msg)
        elif topic in self.cdr:
            outputs = self.feed.step(topic, msg, wanted)
        else:
            outputs = self.feed.reference(topic, t, *msg)
        for key, payload in outputs:
            if self.scene.has_sinks(key):
                out.append((self.scene.channels[key].log, self.scene.message(key, payload), t))
            if key in (CAR, PREDICTION) and self.rviz:
                self.pub_scene.publish(marker_array([payload]))
            elif key == COURSE and self.pub_course is not None:
                self.pub_course.publish(marker_array([payload]))

    def _poll(self) -> None:
        listener = self.listener
        rviz = self._rviz()
        if listener.changed.is_set() or rviz != self.rviz:
            listener.changed.clear()
            self.rviz = rviz
            self._follow()
        if listener.resend.is_set():   # a client subscribed to the course: it is sent once
            listener.resend.clear()
            self.scene.log(COURSE, self.feed.course, max(self.clock_ns,
                                                         self.feed.course.stamp_ns))

    def destroy_node(self) -> None:
        self.server.stop()
        self.reader_node.destroy_node()
        super().destroy_node()


def _never(msg) -> None:   # the readers' node is in no executor
    raise AssertionError('a reader of the live view was spun')


def _first(item: tuple) -> int:
    return item[0]


def live_parameters(scenario: Scenario, mode: str, port: int = DEFAULT_PORT) -> dict[str, dict]:
    """The live view's entry of a graph's parameters (``arc_tvc_sim.graph.Graph`` starts it).

    Its course is the scenario's (the cones on the DLC only); no node of the graph waits for
    it, and it waits for none.
    """
    return {NAME: {'ros__parameters': {
        'mode': mode, 'autostart': False, 'port': port,
        'course': 'iso3888' if scenario.path.type == 'dlc' else 'none'}}}


def main(args: list[str] | None = None) -> None:
    run_node(NAME, LiveNode, args)


if __name__ == '__main__':
    main()
