"""The process side of every node: DDS settings, signals, scheduling and the Jazzy ``main()``."""

from __future__ import annotations

import gc
import inspect
import os
import signal
import sys
import time
from collections.abc import Callable, Mapping
from pathlib import Path

import rclpy
from rclpy.duration import Duration
from rclpy.executors import Executor, ExternalShutdownException, SingleThreadedExecutor
from rclpy.experimental import EventsExecutor
from rclpy.node import Node
from rclpy.signals import SignalHandlerOptions

from arc_tvc_core.config import ConfigError
from arc_tvc_ros.topics import DONE_LINE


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
        if node.p.autostart:
            node.trigger_configure()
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
