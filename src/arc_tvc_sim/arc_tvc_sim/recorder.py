"""The recorder node: every topic of the graph into a bag as rosbag2 Jazzy writes it.

``BAG/metadata.yaml`` (version 9) + ``BAG/BAG.mcap`` with the message definitions embedded
(ros2msg schemas, CDR payloads as received), the type description hashes and the QoS profiles
the topic's publishers offered, so ``ros2 bag``, Foxglove, rosbags and the mcap readers open it
and ``ros2 bag play`` offers the recorded QoS. A topic's channel is created with its first
message (when its publishers are known, as rosbag2 does). Chunks close at ``chunk_size`` bytes
and at least every ``flush_period`` s of wall time, so a crash loses at most about that much.
Log time: the message's header stamp in lockstep (sim time, so a bag's contents do not depend
on the machine's speed), the receive time otherwise.
"""

from __future__ import annotations

import json
import sys
import time
from dataclasses import dataclass
from importlib import import_module
from pathlib import Path

import rclpy
from ament_index_python.packages import get_package_share_directory
from builtin_interfaces.msg import Time
from rclpy.clock import Clock, ClockType
from rclpy.executors import ExternalShutdownException
from rclpy.signals import SignalHandlerOptions
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

from arc_tvc_core.config import ConfigError, require
from arc_tvc_ros import topics as tp
from arc_tvc_ros.convert import to_stamp
from arc_tvc_ros.gate import Endpoint, QosMismatches
from arc_tvc_ros.lifecycle import GraphNode
from arc_tvc_ros.params import NodeParams
from arc_tvc_ros.params import describe as d
from arc_tvc_ros.qos import reliable
from arc_tvc_ros.runtime import StopSignals, init, make_executor, settle_heap, warm_logging
from arc_tvc_sim.bag import TOPICS, BagWriter, qos_dict, stamp_of

LATCHED = (tp.PATH, tp.TRAJECTORY, tp.ENVIRONMENT)
"""Topics an outside node may publish latched (transient local): planners, the environment."""

READER_DEPTH = 10000
"""History of the recorder's readers: a sample in the reader history is acknowledged to the
writer at once, whatever the executor's backlog, so none is lost while the recorder catches up
with a lockstep run that outpaces it."""
DRAIN_IDLE = 0.3
"""On SIGINT/SIGTERM the recorder keeps taking messages until none came for this long [s]..."""
DRAIN_MAX = 3.0
"""... or for this long at most [s]: a node outside the graph (a planner republishing its path)
never goes quiet, and the graph SIGKILLs a recorder still running after 10 s (a bag without
its summary)."""


REFERENCES = ('scenario', 'topic')


@dataclass(frozen=True)
class RecorderParams(NodeParams):
    """ROS parameters of the recorder node.

    ``mode`` lockstep: log time = header stamp; realtime: the receive time.
    """

    bag: str = d('output bag directory (must not exist)', '')
    scenario: str = d('scenario name, stored in the bag metadata', '')
    config: str = d('actuator configuration, stored in the bag metadata', '')
    reference: str = d("the path the KPIs are computed against, stored in the bag metadata: "
                       "'scenario' (its DLC or file) or 'topic' (the last valid one recorded on "
                       'planning/path or planning/trajectory)', 'scenario')
    chunk_size: int = d('MCAP chunk size [bytes]', 262144)
    flush_period: float = d('close the open chunk at least this often [s, wall]', 1.0)

    def validate(self) -> None:
        super().validate()
        require(bool(self.bag), 'bag', 'an output directory is required')
        require(not Path(self.bag).exists(), 'bag', f'{self.bag} exists already')
        require(self.reference in REFERENCES, 'reference',
                f'expected one of {list(REFERENCES)}, got {self.reference!r}')
        require(self.chunk_size >= 1024, 'chunk_size', 'must be >= 1024 bytes')
        require(self.flush_period > 0.0, 'flush_period', 'must be positive')


def msg_class(type_name: str):
    """The rclpy message class of 'pkg/msg/Name'."""
    pkg, _, name = type_name.split('/')
    return getattr(import_module(f'{pkg}.msg'), name)


def message_definitions(types: list[str]) -> dict[str, str]:
    """ros2msg definition text (with dependencies, rosbag2 layout) of each type.

    From rosbags' Jazzy type store, plus the installed definitions of the packages it lacks
    (ours, and those ros_ws/compat may provide).
    """
    store = get_typestore(Stores.ROS2_JAZZY)
    custom = {}
    for package in sorted({t.split('/')[0] for t in types if t not in store.types}):
        share = Path(get_package_share_directory(package)) / 'msg'
        for file in sorted(share.glob('*.msg')):
            custom.update(get_types_from_msg(file.read_text(), f'{package}/msg/{file.stem}'))
    store.register(custom)
    return {t: store.generate_msgdef(t, ros_version=2)[0] for t in types}


def type_hash(type_name: str) -> str:
    """The RIHS01 type description hash of an installed message type (rosidl's)."""
    package, kind, name = type_name.split('/')
    description = Path(get_package_share_directory(package)) / kind / f'{name}.json'
    return json.loads(description.read_text())['type_hashes'][0]['hash_string']


class RecorderNode(GraphNode):
    def __init__(self) -> None:
        super().__init__('arc_tvc_recorder', RecorderParams)
        p = self.p
        self.lockstep = p.mode == 'lockstep'
        self.defs = message_definitions(list(TOPICS.values()))
        self.bag = BagWriter(Path(p.bag), p.chunk_size,
                             {'scenario': p.scenario, 'config': p.config, 'mode': p.mode,
                              'reference': p.reference})
        self.channels: dict[str, int] = {}
        self.last_clock = 0
        self.received = 0

    def configure(self) -> None:
        for topic, type_name in TOPICS.items():
            sub = self.create_subscription(
                msg_class(type_name), topic,
                lambda raw, t=topic: self._on_message(t, raw), reliable(READER_DEPTH),
                raw=True, event_callbacks=(QosMismatches.paired() if topic in LATCHED
                                           else self.qos_mismatches.subscription(topic)))
            self._endpoints.append(Endpoint(sub, needs_peer=False))
        # A latched topic's publisher may have published before the recorder joined: a latched
        # reader gets that from its history (a volatile one matches every publisher, a latched
        # one only latched publishers). What both readers receive is written once.
        self._latched_seen: dict[tuple[bool, bytes], int] = {}
        for topic in LATCHED:
            self.create_subscription(
                msg_class(TOPICS[topic]), topic,
                lambda raw, t=topic: self._on_message(t, raw, latched=True),
                reliable(READER_DEPTH, latched=True),
                raw=True, event_callbacks=QosMismatches.paired())
        # Lockstep flow control: the plant waits for this (docs/interfaces.md, "Bags").
        self.pub_recorded = None
        if self.lockstep:
            self.pub_recorded = self.create_publisher(Time, tp.RECORDED,
                                                      reliable(1, latched=True))
            self._endpoints.append(Endpoint(self.pub_recorded, needs_peer=False))
        self.create_timer(self.p.flush_period, self.bag.flush,
                          clock=Clock(clock_type=ClockType.STEADY_TIME))

    def _channel(self, topic: str) -> int:
        """The topic's channel, created now with the QoS its publishers offer."""
        name = self.resolve_topic_name(topic)
        qos = [qos_dict(info.qos_profile) for info in self.get_publishers_info_by_topic(name)]
        type_name = TOPICS[topic]
        cid = self.bag.add_topic(name, type_name, self.defs[type_name], qos,
                                 type_hash(type_name))
        self.channels[topic] = cid
        return cid

    def _on_message(self, topic: str, raw: bytes, latched: bool = False) -> None:
        # From configure on (not only once active): a latched path that came at once is kept.
        if topic in LATCHED:
            raw = bytes(raw)
            n = self._latched_seen.get((latched, raw), 0) + 1
            self._latched_seen[(latched, raw)] = n
            if n <= self._latched_seen.get((not latched, raw), 0):
                return          # the other reader had this publication already
        self.received += 1
        cid = self.channels.get(topic)
        if cid is None:
            cid = self._channel(topic)
        if self.lockstep:
            t = stamp_of(raw, topic == tp.TF)
            if topic == tp.CLOCK:
                self.last_clock = t
            elif t == 0:
                t = self.last_clock
        else:
            t = time.time_ns()
        self.bag.write(cid, t, raw)
        if topic == tp.WHEEL_COMMAND and self.pub_recorded is not None:
            self.pub_recorded.publish(to_stamp(t))


def main(args: list[str] | None = None) -> None:
    # The backlog of messages already received by DDS is written before the bag closes.
    init(args, signal_handler_options=SignalHandlerOptions.NO)
    stop = StopSignals()
    node = None
    code = 0
    try:
        node = RecorderNode()
        if node.p.autostart:
            node.trigger_configure()
        warm_logging()      # its first log call would scan every module (run_node does too)
        settle_heap()
        executor = make_executor(node.p.executor)
        executor.add_node(node)
        while not stop.requested:
            executor.spin_once(timeout_sec=0.1)
        idle_since = drain_start = time.monotonic()
        while (time.monotonic() - idle_since < DRAIN_IDLE
               and time.monotonic() - drain_start < DRAIN_MAX):
            before = node.received
            executor.spin_once(timeout_sec=0.05)
            if node.received != before:
                idle_since = time.monotonic()
    except ConfigError as exc:
        print(f'arc_tvc_recorder: invalid parameter: {exc}', file=sys.stderr)
        code = 2
    except ExternalShutdownException:
        pass
    finally:
        if node is not None:
            node.bag.close()
            node.destroy_node()
        rclpy.try_shutdown()
    sys.exit(code)


if __name__ == '__main__':
    main()
