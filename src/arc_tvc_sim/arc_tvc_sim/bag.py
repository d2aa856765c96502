"""The recorded topics of the SIL graph, and a bag read back into the run log format.

:data:`TOPICS` lists every topic the recorder writes with its type; :func:`read_messages` yields
the decoded messages of a rosbag2-layout MCAP bag (rosbags, from the definitions embedded in
the bag); :func:`read_bag` takes in one pass what the log, the faults and the gaps of a run
need; :func:`bag_to_log` rebuilds the columns of :mod:`arc_tvc_sim.core.log`, one row per
recorded vehicle state, so that KPIs and reports read a bag like an in-process run.

Every reader skips a message that does not decode as its topic's type (a truncated or foreign
payload another node published) and counts it per topic (``undecodable``). The bag does not
say who published a message (the recorder's raw subscriptions get the payload only), so the
counts are per topic, not per publisher.
"""

from __future__ import annotations

import math
import os
import shutil
from collections import Counter
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml
from mcap.records import Channel, Message, Schema
from mcap.stream_reader import StreamReader
from mcap.writer import CompressionType, Writer
from rosbags.highlevel import AnyReader

from arc_tvc_core.path import ReferencePath
from arc_tvc_core.schedule import Rates
from arc_tvc_core.validate import COMMAND_FRAME, STATE_FRAME, measurement_reason
from arc_tvc_ros import convert
from arc_tvc_ros import topics as tp
from arc_tvc_ros.topics import absolute
from arc_tvc_sim.core import gaps
from arc_tvc_sim.core.log import empty_log, record_row, truncate

TOPICS = tp.TYPES
"""Recorded topic (relative names under the graph namespace) -> message type."""


def read_metadata(bag_dir: str | Path) -> dict:
    """The ``rosbag2_bagfile_information`` block of a bag's metadata.yaml."""
    data = yaml.safe_load((Path(bag_dir) / 'metadata.yaml').read_text())
    return data['rosbag2_bagfile_information']


def _decoded(reader: AnyReader, conn, raw: bytes, undecodable: Counter | None):
    """The message of ``raw``, or None (counted under the topic) when it does not decode."""
    try:
        return reader.deserialize(raw, conn.msgtype)
    except Exception:   # noqa: BLE001  (short or long payload, bad string, bad encapsulation)
        if undecodable is not None:
            undecodable[conn.topic] += 1
        return None


def read_messages(bag_dir: str | Path, topics: list[str] | None = None,
                  undecodable: Counter | None = None) -> Iterator[tuple[str, int, object]]:
    """(topic, log time [ns], decoded message) of a bag in log-time order.

    Messages of one log time come in the order they were recorded (the bag's file order). A
    message that does not decode is skipped and counted in ``undecodable[topic]``.
    """
    with AnyReader([Path(bag_dir)]) as reader:
        conns = [c for c in reader.connections if topics is None or c.topic in topics]
        for conn, t, raw in reader.messages(connections=conns):
            msg = _decoded(reader, conn, raw, undecodable)
            if msg is not None:
                yield conn.topic, t, msg


def followed_path(bag_dir: str | Path, speed: float) -> ReferencePath | None:
    """The last valid path recorded on ``planning/path`` or ``planning/trajectory``.

    What an MPC with ``path: topic`` followed at the end of the run
    (:func:`arc_tvc_ros.convert.path_reference`; a Path's poses at ``speed`` [m/s]); None if the
    bag holds none.
    """
    names = [absolute(tp.PATH), absolute(tp.TRAJECTORY)]
    path = None
    for _, _, msg in read_messages(bag_dir, names):
        reason, candidate = convert.path_reference(msg, speed)
        if reason is None:
            path = candidate
    return path


def raw_messages(bag_dir: str | Path, topics: list[str],
                 undecodable: Counter | None = None) -> list[tuple[int, str, bytes]]:
    """(log time [ns], topic, payload) of the decodable messages of ``topics`` (absolute names).

    For republishing a bag byte for byte (replay): the undecodable ones are skipped and counted.
    """
    with AnyReader([Path(bag_dir)]) as reader:
        conns = [c for c in reader.connections if c.topic in topics]
        return [(t, conn.topic, bytes(raw))
                for conn, t, raw in reader.messages(connections=conns)
                if _decoded(reader, conn, raw, undecodable) is not None]


def qos_dict(qos) -> dict:
    """One offered QoS profile (rclpy ``QoSProfile``) as rosbag2 Jazzy (version 9) writes it."""
    def duration(d) -> dict:
        ns = d.nanoseconds
        return {'sec': ns // 1_000_000_000, 'nsec': ns % 1_000_000_000}
    return {'history': qos.history.name.lower(), 'depth': qos.depth,
            'reliability': qos.reliability.name.lower(),
            'durability': qos.durability.name.lower(), 'deadline': duration(qos.deadline),
            'lifespan': duration(qos.lifespan), 'liveliness': qos.liveliness.name.lower(),
            'liveliness_lease_duration': duration(qos.liveliness_lease_duration),
            'avoid_ros_namespace_conventions': qos.avoid_ros_namespace_conventions}


class BagWriter:
    """A bag as rosbag2 Jazzy's MCAP storage writes it: ``dir/metadata.yaml``, ``dir/<file>``.

    Version 9 metadata. A topic is added with its message definition (ros2msg schema,
    dependencies included), its type description hash (RIHS01) and the QoS profiles its
    publishers offered; the MCAP channel carries them as rosbag2 does
    (``offered_qos_profiles``, ``topic_type_hash``), and
    the file ends with rosbag2's ``rosbag2`` metadata record. ``file_name`` defaults to
    ``<dir name>.mcap``; ``dir`` must not exist. A chunk is on disk once it is closed (at
    ``chunk_size`` bytes or :meth:`flush`): what a killed writer leaves is read back up to its
    last closed chunk by :func:`recover`.
    """

    def __init__(self, bag_dir: Path, chunk_size: int, custom: dict[str, str],
                 file_name: str | None = None) -> None:
        bag_dir.mkdir(parents=True)
        self.dir = bag_dir
        self.file_name = file_name or f'{bag_dir.name}.mcap'
        self._stream = (bag_dir / self.file_name).open('wb')
        self._writer = Writer(self._stream, chunk_size=chunk_size,
                              compression=CompressionType.ZSTD)
        self._writer.start(profile='ros2', library='arc_tvc_recorder')
        self._custom = custom
        self._schemas: dict[str, int] = {}
        self.topics: dict[int, tuple[str, str, list[dict], str]] = {}
        """Channel id -> (topic, type, offered QoS profiles, type description hash)."""
        self.counts: dict[int, int] = {}
        self.t_min = 2 ** 63 - 1
        self.t_max = 0
        self.write_metadata()

    def add_topic(self, topic: str, type_name: str, msgdef: str, qos: list[dict],
                  type_hash: str) -> int:
        """Register a topic; returns its channel id."""
        if type_name not in self._schemas:
            self._schemas[type_name] = self._writer.register_schema(
                name=type_name, encoding='ros2msg', data=msgdef.encode())
        cid = self._writer.register_channel(
            topic=topic, message_encoding='cdr', schema_id=self._schemas[type_name],
            metadata={'offered_qos_profiles': qos_text(qos), 'topic_type_hash': type_hash})
        self.topics[cid] = (topic, type_name, qos, type_hash)
        self.counts[cid] = 0
        return cid

    def write(self, cid: int, t_ns: int, data: bytes) -> None:
        self._writer.add_message(channel_id=cid, log_time=t_ns, data=data, publish_time=t_ns,
                                 sequence=self.counts[cid])
        self.counts[cid] += 1
        self.t_min = min(self.t_min, t_ns)
        self.t_max = max(self.t_max, t_ns)

    def flush(self) -> None:
        self._writer.flush()

    def close(self) -> None:
        self._writer.add_metadata('rosbag2', {'serialized_metadata': yaml.safe_dump(
            self.metadata(), sort_keys=False)})
        self._writer.finish()
        self._stream.close()
        self.write_metadata()

    def metadata(self) -> dict:
        """The bag's ``rosbag2_bagfile_information`` (rosbag2 Jazzy, version 9)."""
        count = sum(self.counts.values())
        start = self.t_min if count else 0
        duration = self.t_max - self.t_min if count else 0
        return {
            'version': 9, 'storage_identifier': 'mcap',
            'duration': {'nanoseconds': duration},
            'starting_time': {'nanoseconds_since_epoch': start},
            'message_count': count,
            'topics_with_message_count': [
                {'topic_metadata': {'name': topic, 'type': type_name,
                                    'serialization_format': 'cdr',
                                    'offered_qos_profiles': qos,
                                    'type_description_hash': type_hash},
                 'message_count': self.counts[cid]}
                for cid, (topic, type_name, qos, type_hash) in self.topics.items()],
            'compression_format': '', 'compression_mode': '',
            'relative_file_paths': [self.file_name],
            'files': [{'path': self.file_name,
                       'starting_time': {'nanoseconds_since_epoch': start},
                       'duration': {'nanoseconds': duration}, 'message_count': count}],
            'custom_data': self._custom, 'ros_distro': 'jazzy'}

    def write_metadata(self) -> None:
        tmp = self.dir / 'metadata.yaml.tmp'
        tmp.write_text(yaml.safe_dump({'rosbag2_bagfile_information': self.metadata()},
                                      sort_keys=False))
        tmp.replace(self.dir / 'metadata.yaml')


def qos_text(qos: list[dict]) -> str:
    """The MCAP channel's ``offered_qos_profiles``: the profiles as a YAML text (rosbag2)."""
    return yaml.safe_dump(qos, sort_keys=False) if qos else ''


MCAP_MAGIC = b'\x89MCAP0\r\n'
"""First and last 8 bytes of a finished MCAP file."""
TRUNCATED_SUFFIX = '.truncated'
""":func:`recover` keeps the original file as ``<name>.mcap.truncated``."""


def mcap_file(bag_dir: str | Path) -> Path:
    """The MCAP file of a bag (its metadata's first relative file path)."""
    return Path(bag_dir) / read_metadata(bag_dir)['relative_file_paths'][0]


def is_finished(bag_dir: str | Path) -> bool:
    """Whether the bag's MCAP file was closed by its writer (summary and footer written)."""
    path = mcap_file(bag_dir)
    size = path.stat().st_size
    if size < 2 * len(MCAP_MAGIC):
        return False
    with path.open('rb') as f:
        f.seek(size - len(MCAP_MAGIC))
        return f.read() == MCAP_MAGIC


def _records_until_torn(stream) -> Iterator[object]:
    """Records of an MCAP stream, up to where it is torn (a writer killed mid-chunk).

    The stream reader yields the records of a chunk only once the whole chunk is read, so a
    torn chunk yields none; any error reading the next record marks the torn tail.
    """
    records = StreamReader(stream, skip_magic=False).records
    while True:
        try:
            yield next(records)
        except StopIteration:
            return
        except Exception:   # noqa: BLE001  (EOF, short read, bad zstd frame, bad record)
            return


def recover(bag_dir: str | Path, chunk_size: int = 262144) -> dict[str, int]:
    """Rewrite a bag whose writer died (SIGKILL, crash) as a finished, readable bag.

    Every message of the closed chunks is copied in order into a new MCAP file with summary and
    footer, and ``metadata.yaml`` is rewritten with the counts (its ``custom_data`` kept, plus
    ``recovered_from``). The original file is kept beside it as ``<name>.mcap.truncated``.
    Returns ``messages`` (kept) and ``truncated_bytes`` (size of the original file).
    """
    bag_dir = Path(bag_dir)
    meta = read_metadata(bag_dir)
    original = mcap_file(bag_dir)
    name = original.name
    tmp = bag_dir.parent / f'.{bag_dir.name}.recovering'
    if tmp.exists():
        shutil.rmtree(tmp)
    custom = dict(meta.get('custom_data') or {})
    custom['recovered_from'] = name + TRUNCATED_SUFFIX
    out = BagWriter(tmp, chunk_size, custom, file_name=name)
    schemas: dict[int, Schema] = {}
    channels: dict[int, int] = {}
    n = 0
    with original.open('rb') as stream:
        for record in _records_until_torn(stream):
            if isinstance(record, Schema):
                schemas[record.id] = record
            elif isinstance(record, Channel) and record.schema_id in schemas:
                schema = schemas[record.schema_id]
                qos = yaml.safe_load(record.metadata.get('offered_qos_profiles', '')) or []
                channels[record.id] = out.add_topic(
                    record.topic, schema.name, schema.data.decode(), qos,
                    record.metadata.get('topic_type_hash', ''))
            elif isinstance(record, Message) and record.channel_id in channels:
                out.write(channels[record.channel_id], record.log_time, record.data)
                n += 1
    out.close()
    os.replace(original, original.with_name(name + TRUNCATED_SUFFIX))
    os.replace(tmp / name, original)
    os.replace(tmp / 'metadata.yaml', bag_dir / 'metadata.yaml')
    tmp.rmdir()
    return {'messages': n, 'truncated_bytes': (bag_dir / (name + TRUNCATED_SUFFIX)).stat().st_size}


LOG_TOPICS = (tp.STATE, tp.TRUTH, tp.WHEEL_COMMAND, tp.YAW_MOMENT, tp.MPC_STATUS)
"""The topics the run log (and so the KPIs) is made of; a gap in one fails a run (sil.py)."""
TICK_TOPICS = (tp.STATE, tp.TRUTH, tp.ODOM, tp.WHEEL_COMMAND)
"""Periodic topics at the tick rate (the allocator's rate)..."""
MPC_TOPICS = (tp.STEERING, tp.CAMBER, tp.YAW_MOMENT, tp.MPC_STATUS)
"""... and at the MPC's rate."""


@dataclass
class Recording:
    """What the readers of a bag take from it (:func:`read_bag`); topics are relative names.

    ``candidates``: per :data:`LOG_TOPICS` topic, per header stamp [ns], its messages in
    recorded order (another node may have published on the graph's topics). ``stamps``: header
    stamps of every periodic topic. ``steps``: per node, the step counters and periods [s] of
    its /timing. ``alloc_time``: the allocator's compute time per step stamp. ``diagnostics``:
    (log time, node, key/values) of every /diagnostics status. ``undecodable``: messages
    skipped per topic.
    """

    meta: dict
    candidates: dict[str, dict[int, list]] = field(
        default_factory=lambda: {t: {} for t in LOG_TOPICS})
    stamps: dict[str, list[int]] = field(
        default_factory=lambda: {t: [] for t in (*TICK_TOPICS, *MPC_TOPICS)})
    steps: dict[str, list[tuple[int, float]]] = field(default_factory=dict)
    alloc_time: dict[int, float] = field(default_factory=dict)
    diagnostics: list[tuple[int, str, dict[str, str]]] = field(default_factory=list)
    t_end: int = 0
    undecodable: Counter = field(default_factory=Counter)


def read_bag(bag_dir: str | Path, namespace: str = '/') -> Recording:
    """Read a recorded run in one pass (see :class:`Recording`)."""
    name = {absolute(t, namespace): t for t in TOPICS}
    rec = Recording(read_metadata(bag_dir).get('custom_data') or {})
    undecodable: Counter = Counter()
    for topic, t, msg in read_messages(bag_dir, undecodable=undecodable):
        rec.t_end = max(rec.t_end, t)
        rel = name.get(topic)
        if rel == tp.DIAGNOSTICS:
            for status in msg.status:
                rec.diagnostics.append((t, status.name.removeprefix('arc_tvc_'),
                                        {kv.key: kv.value for kv in status.values}))
            continue
        if rel == tp.TIMING:
            rec.steps.setdefault(msg.node, []).append((msg.step, msg.period))
            if msg.node == 'arc_tvc_allocator':
                rec.alloc_time[convert.stamp_ns(msg.header)] = msg.compute_time
            continue
        if rel not in rec.stamps:    # not periodic on the tick grid (clock, path, tf, ...)
            continue
        stamp = convert.stamp_ns(msg.header)
        rec.stamps[rel].append(stamp)
        if rel in rec.candidates:
            rec.candidates[rel].setdefault(stamp, []).append(msg)
    rec.undecodable = Counter({name.get(t, t): n for t, n in undecodable.items()})
    return rec


def _finite(*values) -> bool:
    return all(math.isfinite(v) for v in np.ravel(np.asarray(values, dtype=float)))


def usable(topic: str, msg) -> bool:
    """Whether a node of the graph could have used ``msg`` as a sample of ``topic``.

    Its topic's frame and finite values (a state also within the plausible ranges of
    :func:`arc_tvc_core.validate.measurement_reason`, actuator limits aside): the rules the
    nodes apply to their inputs, without the ones that need their clock or the run's vehicle.
    """
    frame = msg.header.frame_id
    if topic == tp.STATE:
        return frame == STATE_FRAME and measurement_reason(
            convert.measurement(msg), math.inf, math.inf) is None
    if topic == tp.TRUTH:
        return frame == COMMAND_FRAME and _finite(msg.delta_cmd, msg.gamma_cmd, *msg.torque_cmd)
    if topic == tp.WHEEL_COMMAND:
        return frame == COMMAND_FRAME and len(msg.torque) == 4 and _finite(
            *msg.torque, *msg.fx, msg.stability_index, msg.mz_achieved, msg.delta_mz,
            msg.fx_demand)
    if topic == tp.YAW_MOMENT:
        return frame == COMMAND_FRAME and _finite(msg.delta_mz, msg.fx_demand)
    if topic == tp.MPC_STATUS:
        return frame == STATE_FRAME and _finite(msg.e_y, msg.e_psi, msg.slack, msg.solve_time)
    raise ValueError(f'no rule for {topic}')


def pick(topic: str, messages: list, used=None, or_first: bool = False):
    """The message of one stamp a consumer used, among those recorded (in recorded order).

    The first for which ``used(msg)`` holds (the consumer reports what it used), else the first
    :func:`usable` one, else the first one if ``or_first`` (the plant's own states and truth:
    a diverged plant's NaN is the result), else None.
    """
    if used is not None:
        for msg in messages:
            if used(msg):
                return msg
    for msg in messages:
        if usable(topic, msg):
            return msg
    return messages[0] if or_first and messages else None


def _has(fields: tuple[str, ...], values: list):
    """Predicate: a message whose ``fields`` (flattened, in order) equal ``values`` exactly."""
    def used(msg) -> bool:
        return [v for f in fields for v in np.ravel(getattr(msg, f))] == list(values)
    return used


def run_log(rec: Recording) -> dict[str, np.ndarray]:
    """The run log of a :class:`Recording` (see :func:`bag_to_log`)."""
    cand = rec.candidates
    stamps = sorted(t for t in cand[tp.STATE] if t in cand[tp.TRUTH])
    log = empty_log(len(stamps))
    held: dict[str, object] = {}
    n = 0
    for t in stamps:
        state = pick(tp.STATE, cand[tp.STATE][t], or_first=True)
        truth = pick(tp.TRUTH, cand[tp.TRUTH][t], or_first=True)
        wheel = pick(tp.WHEEL_COMMAND, cand[tp.WHEEL_COMMAND].get(t, []),
                     _has(('torque',), list(truth.torque_cmd)))
        if wheel is not None:
            held[tp.WHEEL_COMMAND] = wheel
        served = held.get(tp.WHEEL_COMMAND)
        demand = pick(tp.YAW_MOMENT, cand[tp.YAW_MOMENT].get(t, []),
                      None if served is None else
                      _has(('delta_mz', 'fx_demand'), [served.delta_mz, served.fx_demand]))
        if demand is not None:
            held[tp.YAW_MOMENT] = demand
        status = pick(tp.MPC_STATUS, cand[tp.MPC_STATUS].get(t, []))
        if status is not None:
            held[tp.MPC_STATUS] = status
        if len(held) < 3:
            # Lockstep: the run stopped before this tick was commanded. Realtime: the first
            # states precede the first commands.
            if n:
                break
            continue
        record_row(log, n, convert.measurement(state), convert.truth(truth),
                   convert.upper_level(held[tp.YAW_MOMENT], held[tp.MPC_STATUS]),
                   convert.lower_level(held[tp.WHEEL_COMMAND], rec.alloc_time.get(t, np.nan)),
                   mpc_ran=status is not None)
        n += 1
    return truncate(log, n)


def bag_to_log(bag_dir: str | Path, namespace: str = '/') -> dict[str, np.ndarray]:
    """The run log (arc_tvc_sim.core.log columns) of a recorded lockstep or realtime run.

    Rows are the recorded vehicle states with the plant's truth of the same stamp, in stamp
    order, from the first one the allocator and the MPC had stepped for; the allocator's and
    the MPC's outputs are held from the latest one stamped at or before the row (``mpc_time``
    only on the rows the MPC stepped). In lockstep every row has its own, as in the harness.

    The log holds what the nodes used, whatever else was published on their topics: the
    command columns are the plant's input as its truth reports it; among several messages of
    one stamp (:func:`pick`), the WheelCommand whose torques the plant applied, the
    YawMomentDemand the allocator's WheelCommand says it served, the first usable MpcStatus,
    and the first usable state and truth (the first one when none is: a diverged plant).
    """
    return run_log(read_bag(bag_dir, namespace))


def run_faults(rec: Recording) -> dict[str, dict]:
    """Rejected inputs and watchdog fallbacks of a :class:`Recording` (see :func:`bag_faults`)."""
    last: dict[str, dict[str, str]] = {}
    since: dict[str, int] = {}
    fresh: set[str] = set()
    fallbacks: dict[str, dict] = {}

    def episode(level: str, start: int, end: int) -> None:
        entry = fallbacks.setdefault(level, {'count': 0, 'time_s': 0.0})
        entry['count'] += 1
        entry['time_s'] += (end - start) * 1e-9

    for t, node, values in rec.diagnostics:
        last[node] = values
        for key, value in values.items():
            if key.startswith('stale/'):
                level = f'{node}:stale {key[6:]}'
                if value == 'false':
                    fresh.add(level)
                    if level in since:
                        episode(level, since.pop(level), t)
                elif level in fresh:
                    since.setdefault(level, t)
    for level, start in since.items():
        episode(level, start, rec.t_end)
    rejected = {}
    for node, values in last.items():
        counts = {}
        for key, value in values.items():
            # rejected/<topic> (a total) and rejected/<topic>/<field>:<kind>; topics hold
            # slashes, fields dots.
            topic, _, reason = key.removeprefix('rejected/').rpartition('/')
            if key.startswith('rejected/') and topic in TOPICS:
                counts[f'{topic}.{reason}'] = int(value)
        if counts:
            rejected[node] = counts
    return {'rejected_inputs': rejected, 'fallbacks': fallbacks}


def bag_faults(bag_dir: str | Path) -> dict[str, dict]:
    """Rejected inputs and watchdog fallbacks of a recorded run, from its /diagnostics.

    ``rejected_inputs``: per node that rejected any (``plant``, ``mpc``, ``allocator``),
    ``'<topic>.<field>:<kind>'`` -> messages rejected (kinds:
    :data:`arc_tvc_core.validate.KINDS`), from its last /diagnostics
    (``rejected/<topic>/<field>:<kind>``).
    ``fallbacks``: per ``'<node>:stale <topic>'``, ``{'count', 'time_s'}`` of the watchdog's
    fallback for that input (realtime): an episode lasts from a /diagnostics with
    ``stale/<topic>: true`` (published at once on each change) to the next ``false``, or to
    the end of the bag, in log time (the receive time in realtime). An input is stale until
    its first message, which is start-up, not a fallback: episodes count once it was fresh.
    """
    return run_faults(read_bag(bag_dir))


def timing_key(node: str) -> str:
    """The ``data_gaps`` key of a node's /timing step counter."""
    return f'{tp.TIMING} ({node})'


def data_gaps(rec: Recording, rates: Rates, lockstep: bool,
              duration: float | None = None) -> dict[str, dict]:
    """Gaps of every periodic topic of a :class:`Recording` (:mod:`arc_tvc_sim.core.gaps`).

    Per topic with a gap, :func:`arc_tvc_sim.core.gaps.summary`; the /timing step counters
    under :func:`timing_key`. ``duration`` [s] (a completed run) is where every topic was due
    to end: a missing tail is a gap too. Stamps off the tick grid are no node's of the graph
    and are ignored.
    """
    tick = rates.tick_ns
    n = rates.n_ticks(duration) if duration else 0
    out = {}
    for topic, stamps in rec.stamps.items():
        period = rates.mpc_ns if topic in MPC_TOPICS else tick
        grid = period if lockstep else tick
        tolerance = 0 if lockstep or topic not in MPC_TOPICS else tick
        last = (n - 1) * tick // period * period if n else None
        found = gaps.stamp_gaps((t for t in stamps if t % grid == 0), period, tolerance, last)
        if found:
            out[topic] = gaps.summary(found)
    for node, steps in rec.steps.items():
        period_s = steps[0][1]
        found = gaps.sequence_gaps((k for k, _ in steps), round(period_s * 1e9))
        if found:
            out[timing_key(node)] = gaps.summary(found)
    return out


WALL_TIME_TOPICS = (tp.TIMING, tp.DIAGNOSTICS)
"""Topics whose payloads carry wall-clock compute times (never equal between two runs)."""


def payloads(bag_dir: str | Path, namespace: str = '/',
             undecodable: Counter | None = None) -> dict[str, list[bytes]]:
    """Serialized payloads of every topic in recorded order; MpcStatus with solve_time zeroed.

    ``solve_time`` is the only wall-clock field of the deterministic topics; it is cleared so
    that the payloads of two runs compare byte for byte. Undecodable payloads are skipped and
    counted in ``undecodable[topic]``.
    """
    out: dict[str, list[bytes]] = {}
    name = {absolute(t, namespace): t for t in TOPICS}
    with AnyReader([Path(bag_dir)]) as reader:
        for conn, _, raw in reader.messages():
            rel = name.get(conn.topic, conn.topic)
            msg = _decoded(reader, conn, raw, undecodable)
            if msg is None:
                continue
            if rel == tp.MPC_STATUS:
                msg.solve_time = 0.0
                raw = reader.typestore.serialize_cdr(msg, conn.msgtype)
            out.setdefault(rel, []).append(bytes(raw))
    return out


def stamp_of(raw: bytes, tf: bool) -> int:
    """The stamp [ns] a recorded CDR payload begins with.

    Every recorded type starts with a builtin_interfaces/Time (its header stamp, or the clock)
    after the 4-byte encapsulation: int32 sec, uint32 nanosec, little endian as Fast DDS writes
    it. A tf2_msgs/TFMessage starts with its sequence length: its first transform's stamp (0
    when it has none).
    """
    if tf:
        if len(raw) < 16 or not int.from_bytes(raw[4:8], 'little'):
            return 0
        raw = raw[4:]
    return (int.from_bytes(raw[4:8], 'little', signed=True) * 1_000_000_000
            + int.from_bytes(raw[8:12], 'little'))


def compare_payloads(a: dict[str, list[bytes]], b: dict[str, list[bytes]],
                     topics: list[str]) -> dict[str, str]:
    """Per topic (relative names, as :data:`TOPICS`): 'identical', or how they differ."""
    out = {}
    for topic in topics:
        x, y = a.get(topic, []), b.get(topic, [])
        if not x and not y:
            out[topic] = 'recorded in neither'
        elif x == y:
            out[topic] = 'identical'
        elif len(x) != len(y):
            out[topic] = f'{len(x)} vs {len(y)} messages'
        else:
            first = next(i for i, (p, q) in enumerate(zip(x, y)) if p != q)
            out[topic] = f'message {first} of {len(x)} differs'
    return out


def compare_by_stamp(a: dict[str, list[bytes]], b: dict[str, list[bytes]],
                     topics: list[str]) -> dict[str, str]:
    """Per topic: how many of ``a``'s stamps ``b`` has, and how many of those are identical.

    For runs whose messages need not be one to one (realtime): each stamp's first message is
    compared with the other run's first of the same stamp.
    """
    out = {}
    for topic in topics:
        x, y = ({}, {})
        for payloads_, by_stamp in ((a.get(topic, []), x), (b.get(topic, []), y)):
            for raw in payloads_:
                by_stamp.setdefault(stamp_of(raw, topic == tp.TF), raw)
        common = sorted(set(x) & set(y))
        same = sum(x[t] == y[t] for t in common)
        out[topic] = (f'{len(common)} of {len(x)} recorded stamps rerun, {same} of them '
                      'identical' if x else 'not recorded')
    return out
