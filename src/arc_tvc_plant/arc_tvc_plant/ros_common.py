"""ROS helpers shared by the plant, MPC and allocator nodes (and the recorder).

Topic names and QoS profiles of docs/interfaces.md, typed node parameters read once into
frozen dataclasses, the lockstep tick arithmetic, the start-up gate (every endpoint matched
before the first message) and the per-step timing / diagnostics monitor.
"""

from __future__ import annotations

import dataclasses
import gc
import inspect
import os
import select
import signal
import sys
import time
from collections.abc import Callable, Mapping
from pathlib import Path

import rclpy
import yaml
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rcl_interfaces.msg import ParameterDescriptor
from rclpy.clock import Clock, ClockType
from rclpy.duration import Duration
from rclpy.executors import Executor, ExternalShutdownException, SingleThreadedExecutor
from rclpy.experimental import EventsExecutor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.signals import SignalHandlerOptions
from rclpy.time import Time
from std_msgs.msg import Header

from arc_tvc_msgs.msg import StepTiming
from arc_tvc_plant.core.config import ConfigError, from_mapping, require
from arc_tvc_plant.core.faults import Faults, faults_from_mapping
from arc_tvc_plant.core.stats import LogHistogram
from arc_tvc_plant.core.validate import Reason, Rejections, SimClock

# Topic names (relative ones follow the node namespace), docs/interfaces.md.
CLOCK = '/clock'
STATE = 'vehicle/state'
ODOM = 'vehicle/odom'
STEERING = 'control/steering'
CAMBER = 'control/camber'
YAW_MOMENT = 'control/yaw_moment'
WHEEL_COMMAND = 'control/wheel_command'
MPC_STATUS = 'control/mpc_status'
PATH = 'planning/path'
TIMING = 'timing'
DIAGNOSTICS = '/diagnostics'

MODES = ('lockstep', 'realtime')
READY_LINE = 'arc_tvc: ready'
"""Printed on stdout by a node once every endpoint it needs is matched (graph.py waits on it)."""
START_LINE = 'start'
"""Written to the plant's stdin by graph.py when every node is ready."""
PROGRESS_LINE = 'arc_tvc: progress'
"""Printed on stdout by the plant with the completed fraction, about every 10 % of a run."""
DONE_LINE = 'arc_tvc: done'
"""Printed on stdout by the plant (or replay) when the run is over (or failed: then the
reason follows on the same line)."""


DEPTH = 100
"""History of the state, command, status and clock writers: a reliable writer drops its oldest
unacknowledged sample when the history is full, so it must cover the lag of the slowest reader
(the recorder, when a lockstep run outpaces it for a moment)."""


def reliable(depth: int, deadline_s: float = 0.0, latched: bool = False) -> QoSProfile:
    """Reliable keep-last profile, with a QoS deadline when ``deadline_s > 0``."""
    qos = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=depth,
                     reliability=ReliabilityPolicy.RELIABLE,
                     durability=(DurabilityPolicy.TRANSIENT_LOCAL if latched
                                 else DurabilityPolicy.VOLATILE))
    if deadline_s > 0.0:
        qos.deadline = Duration(nanoseconds=round(deadline_s * 1e9))
    return qos


def clock_qos() -> QoSProfile:
    return reliable(DEPTH)


def timing_qos() -> QoSProfile:
    return reliable(100)


def diagnostics_qos() -> QoSProfile:
    return reliable(10)


def path_qos() -> QoSProfile:
    return reliable(1, latched=True)


# --- parameters -------------------------------------------------------------------------------

def describe(text: str, default):
    """Dataclass field with a default and the ROS parameter description ``text``."""
    if isinstance(default, (list, tuple)):
        return dataclasses.field(default_factory=lambda: tuple(default),
                                 metadata={'description': text})
    return dataclasses.field(default=default, metadata={'description': text})


def read_parameters(node: Node, cls: type):
    """Declare every field of the frozen dataclass ``cls`` as a typed parameter, read them once.

    The descriptions come from the fields' metadata. Types are checked by
    :func:`~arc_tvc_plant.core.config.from_mapping` against the field types (so ``mu:=1`` is
    the number 1.0, ``mu:=wet`` an error), not by rclpy's static typing, so that every invalid
    value raises one :class:`ConfigError` naming the parameter (the node's main() turns it into
    an exit at start-up).
    """
    values = {}
    for f in dataclasses.fields(cls):
        default = f.default if f.default is not dataclasses.MISSING else f.default_factory()
        if isinstance(default, tuple):
            default = list(default)
        node.declare_parameter(f.name, default, ParameterDescriptor(
            description=f.metadata.get('description', ''), dynamic_typing=True))
        value = node.get_parameter(f.name).value
        if isinstance(value, (list, tuple)) or hasattr(value, 'tolist'):
            value = list(value)
        values[f.name] = value
    return from_mapping(cls, values, f'parameters of node {node.get_fully_qualified_name()}')


FAULTS_TEXT = ('fault schedule: YAML of the faults: mapping of a scenario (docs/faults.md; '
               'empty: none)')
"""Description of the ``faults`` parameter of the plant, MPC and allocator nodes."""


def parse_faults(text: str) -> Faults:
    """The :class:`~arc_tvc_plant.core.faults.Faults` of the ``faults`` parameter (YAML text).

    graph.py writes it as ``yaml.safe_dump(scenario.faults.to_mapping())``. Raises
    ``ValueError('faults...: <what>')`` for validate(), which names the node.
    """
    try:
        data = yaml.safe_load(text) if text.strip() else {}
    except yaml.YAMLError as exc:
        raise ValueError(f'faults: invalid YAML ({getattr(exc, "problem", exc)})') from exc
    if not isinstance(data, dict):
        raise ValueError(f'faults: expected a YAML mapping, got {text!r}')
    try:
        return faults_from_mapping(data, 'faults')
    except ConfigError as exc:
        raise ValueError(str(exc).removeprefix('faults: ')) from exc


def check_mode(mode: str) -> None:
    """validate() helper for the ``mode`` parameter."""
    if mode not in MODES:
        raise ValueError(f'mode: expected one of {list(MODES)}, got {mode!r}')


# --- time -------------------------------------------------------------------------------------

def stamp_ns(header) -> int:
    """Header stamp as integer nanoseconds."""
    return header.stamp.sec * 1_000_000_000 + header.stamp.nanosec


def to_stamp(ns: int):
    """builtin_interfaces/Time of integer nanoseconds."""
    return Time(nanoseconds=ns).to_msg()


def period_ns(rate_hz: float) -> int:
    """Period [ns] of a rate (the scenario rates divide 1 s into whole nanoseconds)."""
    return round(1e9 / rate_hz)


def state_fields(msg) -> dict:
    """The VehicleState fields the controllers read, for validate.state_reason."""
    return {'x': msg.x, 'y': msg.y, 'yaw': msg.yaw, 'vx': msg.vx, 'vy': msg.vy,
            'yaw_rate': msg.yaw_rate, 'ax': msg.ax, 'ay': msg.ay,
            'wheel_speed': msg.wheel_speed, 'delta_f': msg.delta_f, 'gamma_r': msg.gamma_r,
            'mu_estimate': msg.mu_estimate}


class ControllerClock:
    """A controller's clock for the stamp rule [ns] (docs/sil.md, "Bad input").

    Lockstep: the node's sim time (/clock from the plant). Realtime: the stamps are the plant's
    simulated time while the node runs on wall time, so the bound of
    :class:`~arc_tvc_plant.core.validate.SimClock` over the accepted states is used.
    """

    def __init__(self, node: Node, lockstep: bool) -> None:
        self._node = node
        self._lockstep = lockstep
        self._sim = SimClock()

    def observe(self, stamp_ns: int) -> None:
        """Record the stamp of an accepted state."""
        self._sim.observe(stamp_ns, time.monotonic_ns())

    def now(self) -> int | None:
        if self._lockstep:
            return self._node.get_clock().now().nanoseconds
        return self._sim.now(time.monotonic_ns())


# --- start-up gate ----------------------------------------------------------------------------

class StartGate:
    """Waits until every listed endpoint is matched, then calls ``on_ready`` once.

    Each entry is (endpoint, minimum count): a publisher counts its subscriptions, a subscription
    its publishers. Matching on both sides before the first message means none is lost.
    ``condition`` must hold too (e.g. a reference path received). Once ready the node prints
    :data:`READY_LINE`; with ``wait_start_line`` it then waits for :data:`START_LINE` on stdin.
    """

    def __init__(self, node: Node, endpoints: list[tuple[object, int]],
                 on_ready: Callable[[], None], wait_start_line: bool = False,
                 condition: Callable[[], bool] = lambda: True) -> None:
        self._node = node
        self._condition = condition
        self._endpoints = endpoints
        self._on_ready = on_ready
        self._wait_line = wait_start_line
        self._announced = False
        self.ready = False
        self._timer = node.create_timer(0.01, self._poll, clock=Clock(
            clock_type=ClockType.STEADY_TIME))

    def missing(self) -> list[str]:
        out = []
        for ep, n in self._endpoints:
            have = (ep.get_subscription_count() if hasattr(ep, 'get_subscription_count')
                    else ep.get_publisher_count())
            if have < n:
                out.append(f'{ep.topic_name} ({have}/{n})')
        return out

    def _poll(self) -> None:
        if not self._announced:
            missing = self.missing()
            if missing or not self._condition():
                self._node.get_logger().info(
                    f'waiting for: {", ".join(missing) or "the start condition"}',
                    throttle_duration_sec=5.0)
                return
            self._announced = True
            print(f'{READY_LINE} {self._node.get_name()}', flush=True)
        if self._wait_line:
            readable, _, _ = select.select([sys.stdin], [], [], 0.0)
            if not readable:
                return
            line = sys.stdin.readline()
            if line.strip() != START_LINE:
                return
        self._timer.cancel()
        self.ready = True
        self._on_ready()


# --- timing and diagnostics -------------------------------------------------------------------

UNKNOWN_NODE = '_NODE_NAME_UNKNOWN_'
"""rmw's node name of an endpoint whose participant has not told its node names yet."""


class StepMonitor:
    """Compute time per step (StepTiming on ``timing``) and a 1 Hz DiagnosticArray.

    Status: ERROR when an input is stale, WARN on any rejected input (:meth:`reject`), deadline
    miss or compute time over the period, else OK. Statistics cover the whole run so far, in
    constant memory (:class:`LogHistogram`: percentiles within 1 %, max exact).
    """

    def __init__(self, node: Node, period_s: float, stamp: Callable[[], object]) -> None:
        self._node = node
        self._name = node.get_name()
        self.period_s = period_s
        self._stamp = stamp
        self._pub = node.create_publisher(StepTiming, TIMING, timing_qos())
        self._diag = node.create_publisher(DiagnosticArray, DIAGNOSTICS, diagnostics_qos())
        self.compute = LogHistogram()
        """Compute time per step [s]."""
        self.deadline_misses: dict[str, int] = {}
        self.stale: dict[str, bool] = {}
        self.sources: dict[str, str] = {}
        """Per input, its publishers' node names as last seen (for the stale message)."""
        self._received: set[str] = set()
        self.watchdogs: dict[str, tuple[float, Callable[[], float | None]]] = {}
        """Per input, (stale limit [s], wall time of its last valid message or None), checked
        before each 1 Hz /diagnostics: for the nodes that step on arrival, whose steps stop
        with their input."""
        self.overruns = 0
        self.latency = LogHistogram()
        """State-to-actuation latency [s] (the plant, realtime): reported when any."""
        self.rejections = Rejections()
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

    def reject(self, topic: str, reason: Reason) -> None:
        """Count a rejected message on ``topic`` by field and kind, and log it."""
        self.rejections.add(topic, reason)
        self._node.get_logger().warn(f'{topic}: message rejected ({reason})',
                                     throttle_duration_sec=1.0)

    def _header(self, stamp=None) -> Header:
        return Header(stamp=stamp if stamp is not None else self._stamp(), frame_id='')

    def _periodic(self) -> None:
        for topic, (limit, received) in self.watchdogs.items():
            last = received()
            age = None if last is None else wall() - last
            self.set_stale(topic, age is None or age > limit, age)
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
        if self.extra is not None:
            values += self.extra()
        status = DiagnosticStatus(level=level, name=self._name, message=text,
                                  hardware_id='arc_tvc',
                                  values=[KeyValue(key=k, value=v) for k, v in values])
        self._diag.publish(DiagnosticArray(header=self._header(), status=[status]))


def warm_logging() -> None:
    """Fill the module-by-file cache of ``inspect``, which rclpy's logger consults on each call.

    rclpy identifies every log call's site with ``inspect.getframeinfo``; its first use in a
    process scans every loaded module (35-55 ms with numba, scipy and the cores loaded). Left
    to the first log line in a step (the plant's first stale-input error), that held the tick
    and with it every watchdog downstream (docs/sil.md, "Faults and crashes").
    """
    inspect.getframeinfo(inspect.currentframe())


def settle_heap() -> None:
    """Move everything built at start-up out of the garbage collector's view.

    A periodic node allocates little per step, but a full collection that walks the start-up
    heap (rclpy, numpy, numba, the cores) pauses it for many periods; ``gc.freeze`` leaves
    only the objects made after start-up to the collector.
    """
    gc.collect()
    gc.freeze()


SCHED_PRIORITY_TEXT = ('realtime: SCHED_FIFO priority of every thread, 1-99 (0: the default '
                       'scheduler; needs root, CAP_SYS_NICE or an rtprio limit)')
"""Description of the ``sched_priority`` parameter of the periodic nodes."""


def check_sched_priority(priority: int, mode: str) -> None:
    """validate() helper: 0-99, realtime only (a lockstep run at full speed would starve)."""
    require(0 <= priority <= 99, 'sched_priority', 'must be in [0, 99]')
    require(not priority or mode == 'realtime', 'sched_priority', 'realtime mode only')


EXECUTORS = ('events', 'single')
EXECUTOR_TEXT = ("rclpy executor: 'events' (rclpy.experimental.EventsExecutor: about half the "
                 "CPU) or 'single' (SingleThreadedExecutor)")
"""Description of the ``executor`` parameter of the periodic nodes."""


def check_executor(kind: str) -> None:
    """validate() helper: one of :data:`EXECUTORS`."""
    require(kind in EXECUTORS, 'executor', f'must be one of {", ".join(EXECUTORS)}')


def make_executor(kind: str) -> Executor:
    """The node's executor, by the ``executor`` parameter (docs/sil.md, "Start-up")."""
    return EventsExecutor() if kind == 'events' else SingleThreadedExecutor()


def set_sched_priority(node: Node, priority: int) -> None:
    """Put every thread of the process (the executor's and the DDS ones) under SCHED_FIFO.

    A runnable node then preempts every ordinary process at once instead of waiting for its
    share of a core. Not permitted: logged, and the node goes on with the default scheduler.
    """
    try:
        for tid in os.listdir('/proc/self/task'):
            os.sched_setscheduler(int(tid), os.SCHED_FIFO, os.sched_param(priority))
    except OSError as exc:
        node.get_logger().warn(f'sched_priority {priority}: SCHED_FIFO not permitted ({exc}); '
                               'default scheduler')


DDS_PROFILE = Path(__file__).resolve().parent / 'data' / 'fastdds.xml'
"""Fast DDS profile of the nodes under ``ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST``: UDP on the
loopback only, discovery by unicast to the loopback peers, no shared-memory transport."""


def dds_env(environ: Mapping[str, str]) -> dict[str, str]:
    """The Fast DDS settings of our nodes, on top of ``environ``: no shared-memory transport.

    With it, a plant publishing its state to a killed MPC sometimes stopped for 1 s, most likely
    on the dead reader's port mutex (docs/sil.md, "Faults and crashes"); a dead UDP peer cannot
    block its senders. rmw_fastrtps adds the shared-memory transport itself under
    ``ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST`` (our default, whatever
    ``FASTDDS_BUILTIN_TRANSPORTS`` says), so there the range goes to ``SYSTEM_DEFAULT`` and
    :data:`DDS_PROFILE` keeps discovery and data on the loopback. Under any other range the
    built-in transports become UDPv4 only. A user's own ``FASTRTPS_DEFAULT_PROFILES_FILE`` or
    ``FASTDDS_BUILTIN_TRANSPORTS`` is left as it is.
    """
    if 'FASTRTPS_DEFAULT_PROFILES_FILE' in environ or 'FASTDDS_BUILTIN_TRANSPORTS' in environ:
        return {}
    if environ.get('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST') == 'LOCALHOST':
        return {'FASTRTPS_DEFAULT_PROFILES_FILE': str(DDS_PROFILE),
                'ROS_AUTOMATIC_DISCOVERY_RANGE': 'SYSTEM_DEFAULT'}
    return {'FASTDDS_BUILTIN_TRANSPORTS': 'UDPv4'}


def init(args: list[str] | None = None, **kwargs) -> None:
    """``rclpy.init`` of every node process, after applying :func:`dds_env`.

    rcl and Fast DDS read those variables at init, so the nodes talk alike however they are
    started (the graph, the node scripts, ``python -m``, ``ros2 run``).
    """
    os.environ.update(dds_env(os.environ))
    rclpy.init(args=args, **kwargs)


class StopSignals:
    """SIGINT and SIGTERM as a flag, with the rclpy context left up.

    rclpy's own handlers shut the context down at once, before a node can finish what a stop
    needs (the recorder's drain, :func:`flush_publishers`). Call after ``rclpy.init`` with
    ``SignalHandlerOptions.NO``. With ``interrupt``, a signal also raises KeyboardInterrupt
    until :meth:`arm` (a node still starting up stops at once); after it, it only sets
    :attr:`requested`.
    """

    def __init__(self, interrupt: bool = False) -> None:
        self.requested = False
        self._interrupt = interrupt
        for sig in (signal.SIGINT, signal.SIGTERM):
            signal.signal(sig, self._on_signal)

    def arm(self) -> None:
        """From now on a signal only sets :attr:`requested`."""
        self._interrupt = False

    def _on_signal(self, *_) -> None:
        self.requested = True
        if self._interrupt:
            raise KeyboardInterrupt


FLUSH_TIMEOUT = 1.0
"""At a stop, how long a node waits at most for its readers to acknowledge what it published
[s] (all its publishers together)."""


def flush_publishers(node: Node, timeout: float = FLUSH_TIMEOUT) -> bool:
    """Wait until every reliable reader has acknowledged the node's messages, or ``timeout``.

    A reliable writer that is destroyed takes its unacknowledged samples with it: a recorder
    that lags (a loaded machine) lost the last 0.9 s of the 100 Hz topics of a lockstep run
    that way. Returns whether everything was acknowledged in time.
    """
    deadline = time.monotonic() + timeout
    for pub in list(node.publishers):
        left = deadline - time.monotonic()
        if left <= 0.0 or not pub.wait_for_all_acked(Duration(nanoseconds=int(left * 1e9))):
            return False
    return True


def run_node(name: str, make_node: Callable[[], Node], args: list[str] | None = None) -> None:
    """The Jazzy ``main()`` of every node: init, build, spin, clean shutdown, exit code.

    A node with a ``done`` flag (plant, replay) spins until it is done, prints ``DONE_LINE``
    with its failure, and unless ``p.exit_when_done`` goes on serving until it is stopped:
    until then every subscriber can still fetch its last messages (a reliable writer that exits
    takes unacknowledged ones with it). SIGINT and SIGTERM stop the spin without shutting the
    context down (rclpy's own handlers would), so that the node can first wait for its readers'
    acknowledgments (:func:`flush_publishers`); before the spin they interrupt at once. Exit
    codes: 0 done or stopped, 1 failed run, 2 invalid parameter.
    """
    init(args, signal_handler_options=SignalHandlerOptions.NO)
    stop = StopSignals(interrupt=True)
    node = None
    code = 0
    try:
        node = make_node()
        warm_logging()
        settle_heap()
        if getattr(node.p, 'sched_priority', 0):
            set_sched_priority(node, node.p.sched_priority)
        executor = make_executor(getattr(node.p, 'executor', 'events'))
        executor.add_node(node)
        stop.arm()
        # spin_once in a loop, not spin(): the EventsExecutor's spin() of rclpy 7.1.6 holds the
        # GIL and runs no callback (docs/sil.md, "Start-up").
        if hasattr(node, 'done'):
            while rclpy.ok() and not stop.requested and not node.done:
                executor.spin_once(timeout_sec=0.1)
            if node.done:
                if node.failure:
                    node.get_logger().error(node.failure)
                    code = 1
                print(f'{DONE_LINE} {node.failure}'.rstrip(), flush=True)
        if not getattr(node.p, 'exit_when_done', False):
            while rclpy.ok() and not stop.requested:
                executor.spin_once(timeout_sec=0.1)
    except ConfigError as exc:
        print(f'{name}: invalid parameter: {exc}', file=sys.stderr)
        code = 2
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        if node is not None:
            if rclpy.ok():
                flush_publishers(node)
            node.destroy_node()
        rclpy.try_shutdown()
    sys.exit(code)


def wall() -> float:
    """Monotonic wall time [s] for compute-time measurements."""
    return time.perf_counter()


def script_args(argv: list[str]) -> list[str]:
    """Arguments for rclpy of a node script: ``--params FILE`` becomes a ROS ``--params-file``.

    Everything else is passed through (``--ros-args -p name:=value -r __ns:=/car1`` ...).
    """
    out, params = [], []
    it = iter(argv)
    for arg in it:
        if arg == '--params':
            params.append(next(it, ''))
        elif arg.startswith('--params='):
            params.append(arg.split('=', 1)[1])
        else:
            out.append(arg)
    if params:
        if '--ros-args' not in out:
            out.append('--ros-args')
        for file in params:
            out += ['--params-file', file]
    return out

