"""The start-up gate: a node is ready once its endpoints are matched to the right peers.

Readiness never rests on a count of listeners (an outside node that listens must not stand in
for the recorder): an endpoint is ready when every peer the DDS graph shows on its topic is
matched with it (a peer whose QoS cannot match ours, reported by the QoS event, is not waited
for), and the named peers it must wait for (``wait_for``, set by the graph for its own nodes) are
among them. An input needs at least one matched publisher. Matching on the writer's side
before the first message means none is lost (docs/sil.md, "Start-up").
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

from rclpy.clock import Clock, ClockType
from rclpy.event_handler import PublisherEventCallbacks, SubscriptionEventCallbacks
from rclpy.node import Node
from rclpy.publisher import Publisher
from rclpy.qos import QoSPolicyKind

UNKNOWN_NODE = '_NODE_NAME_UNKNOWN_'
"""rmw's node name of an endpoint whose participant has not told its node names yet."""


def parse_wait_for(entries: Sequence[str]) -> dict[str, tuple[str, ...]]:
    """``['topic=node_a,node_b', ...]`` (the ``wait_for`` parameter) as topic -> node names.

    Raises ValueError('wait_for: ...') for an entry without ``=`` or without a topic.
    """
    out = {}
    for entry in entries:
        topic, sep, names = entry.partition('=')
        if not sep or not topic.strip():
            raise ValueError(f'wait_for: expected "topic=node[,node...]", got {entry!r}')
        out[topic.strip()] = tuple(n.strip() for n in names.split(',') if n.strip())
    return out


class QosMismatches:
    """Peers whose QoS cannot match ours, per topic (resolved name), from the QoS events.

    Such a peer (an outside subscriber asking for transient local from a volatile writer, a
    best-effort writer to a reliable reader) never matches: it is warned about once per new
    count, and the start gate does not wait for it.
    """

    def __init__(self, node: Node) -> None:
        self._node = node
        self.count: dict[str, int] = {}

    def publisher(self, topic: str, **events) -> PublisherEventCallbacks:
        """Event callbacks of a publisher on ``topic`` (plus ``events``, e.g. deadline)."""
        return PublisherEventCallbacks(incompatible_qos=self._callback(topic, True), **events)

    def subscription(self, topic: str) -> SubscriptionEventCallbacks:
        """Event callbacks of a subscription on ``topic``."""
        return SubscriptionEventCallbacks(incompatible_qos=self._callback(topic, False))

    @staticmethod
    def paired() -> SubscriptionEventCallbacks:
        """Event callbacks of one of a volatile/latched pair of readers of one topic.

        Each publisher is incompatible with one of the two by design: not warned about.
        """
        return SubscriptionEventCallbacks(incompatible_qos=lambda _info: None)

    def _callback(self, topic: str, readers: bool) -> Callable:
        name = self._node.resolve_topic_name(topic)
        peers = 'subscriber(s) request' if readers else 'publisher(s) offer'
        effect = 'get nothing from this node' if readers else 'are not heard by this node'

        def callback(info) -> None:
            self.count[name] = info.total_count
            self._node.get_logger().warn(
                f'{name}: {info.total_count} {peers} a QoS incompatible with ours (policy '
                f'{QoSPolicyKind(info.last_policy_kind).name}): they {effect} '
                '(docs/interfaces.md, "QoS")')
        return callback


@dataclass
class Endpoint:
    """A publisher or subscription of the node and what its readiness needs."""

    handle: object
    needs_peer: bool
    """An input: it needs at least one publisher."""


class StartGate:
    """Calls ``on_ready`` once every registered endpoint is matched as described above.

    Parameters
    ----------
    node : Node
    endpoints : list of Endpoint
    wait_for : dict
        Topic (as the node names it) -> the peer nodes that must be matched on it.
    on_ready : callable
        Called once, from the node's executor.
    condition : callable
        Must hold too (e.g. the MPC has its reference path).
    mismatches : QosMismatches, optional
        The node's peers with an incompatible QoS (its endpoints' QoS events keep it up to
        date).
    """

    def __init__(self, node: Node, endpoints: list[Endpoint], wait_for: dict[str, tuple[str, ...]],
                 on_ready: Callable[[], None], condition: Callable[[], bool] = lambda: True,
                 mismatches: QosMismatches | None = None) -> None:
        self._node = node
        self._mismatches = mismatches or QosMismatches(node)
        self._endpoints = endpoints
        self._wait_for = {node.resolve_topic_name(t): names for t, names in wait_for.items()}
        self._on_ready = on_ready
        self._condition = condition
        self.ready = False
        self._timer = node.create_timer(0.01, self._poll, clock=Clock(
            clock_type=ClockType.STEADY_TIME))

    def missing(self) -> list[str]:
        """What is not ready yet, one short text per endpoint."""
        out = []
        node = self._node
        for ep in self._endpoints:
            topic = ep.handle.topic_name
            if isinstance(ep.handle, Publisher):
                peers = node.get_subscriptions_info_by_topic(topic)
                matched = ep.handle.get_subscription_count()
            else:
                peers = node.get_publishers_info_by_topic(topic)
                matched = ep.handle.get_publisher_count()
            names = {info.node_name for info in peers}
            absent = [n for n in self._wait_for.get(topic, ()) if n not in names]
            if absent:
                out.append(f'{topic} (waiting for {", ".join(absent)})')
            elif (matched + self._mismatches.count.get(topic, 0) < len(peers)
                  or (ep.needs_peer and not matched)):
                out.append(f'{topic} ({matched} of {len(peers)} peers matched)')
        return out

    def _poll(self) -> None:
        missing = self.missing()
        if missing or not self._condition():
            self._node.get_logger().info(
                f'waiting for: {", ".join(missing) or "the start condition"}',
                throttle_duration_sec=5.0)
            return
        self._timer.cancel()
        self.ready = True
        self._on_ready()

    def cancel(self) -> None:
        self._timer.cancel()
