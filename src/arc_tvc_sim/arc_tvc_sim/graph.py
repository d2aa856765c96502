"""The SIL graph as separate processes: plant, MPC, allocator and the recorder (docs/sil.md).

:func:`node_parameters` turns a scenario and a configuration into the ROS parameters of every
node (written to one ``--params-file``), with the named peers each node's start gate waits for.
:class:`Graph` starts the processes, drives their lifecycles over the standard services
(configure every node, wait until every one reports its gate satisfied, activate them, the
plant last), follows the plant's progress and stops every process cleanly at the end, on a
failure, on the death of a node and on SIGINT/SIGTERM (docs/sil.md, "Faults and crashes").
"""

from __future__ import annotations

import contextlib
import ctypes
import dataclasses
import os
import signal
import subprocess
import sys
import threading
import time
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import rclpy
import yaml
from lifecycle_msgs.msg import Transition
from lifecycle_msgs.srv import ChangeState
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.signals import SignalHandlerOptions

from arc_tvc_core.configs import check_config, torque_vectoring
from arc_tvc_core.schedule import CAMBER, COMMANDS, STEERING, WHEEL_COMMAND, YAW_MOMENT
from arc_tvc_core.vehicle import load_vehicle
from arc_tvc_ros import topics as tp
from arc_tvc_ros.runtime import dds_env
from arc_tvc_ros.topics import (
    DISCOVERY_WAIT_S,
    DONE_LINE,
    PROGRESS_LINE,
    READY_LINE,
    WAITING_LINE,
)
from arc_tvc_sim.core.harness import reference_path, road_friction
from arc_tvc_sim.core.scenario import Scenario

NODES = {'arc_tvc_recorder': 'arc_tvc_sim.recorder', 'arc_tvc_mpc': 'arc_tvc_mpc.node',
         'arc_tvc_allocator': 'arc_tvc_allocator.node', 'arc_tvc_plant': 'arc_tvc_plant.node',
         'arc_tvc_replay': 'arc_tvc_sim.replay', 'arc_tvc_live': 'arc_tvc_sim.live'}
"""Node name -> module run with ``python -m``, in start order."""
DRIVERS = ('arc_tvc_plant', 'arc_tvc_replay')
"""The node that paces a run (activated last; its end ends the run)."""

_MONITORED = (tp.TIMING, tp.DIAGNOSTICS)
_PLANT_OUT = (tp.CLOCK, tp.STATE, tp.TRUTH, tp.ODOM, tp.TF)
PUBLISHES = {
    'arc_tvc_plant': _PLANT_OUT + _MONITORED,
    'arc_tvc_replay': _PLANT_OUT + _MONITORED,
    'arc_tvc_mpc': (tp.STEERING, tp.CAMBER, tp.YAW_MOMENT, tp.MPC_STATUS) + _MONITORED,
    'arc_tvc_allocator': (tp.WHEEL_COMMAND,) + _MONITORED,
    'arc_tvc_recorder': (),
    'arc_tvc_live': (tp.VIZ_SCENE, tp.VIZ_COURSE),
}
"""What each node of the graph publishes (the latched reference path aside: late readers get
it anyway)."""
SUBSCRIBES = {
    'arc_tvc_plant': (tp.STEERING, tp.CAMBER, tp.WHEEL_COMMAND),
    'arc_tvc_replay': (tp.STEERING, tp.CAMBER, tp.WHEEL_COMMAND),
    'arc_tvc_mpc': (tp.CLOCK, tp.STATE),
    'arc_tvc_allocator': (tp.CLOCK, tp.STATE, tp.YAW_MOMENT),
    'arc_tvc_recorder': tuple(tp.TYPES),
    'arc_tvc_live': (),   # it hears every topic, best effort, and no node waits for it
}
"""What each node of the graph subscribes to (``/clock``: the nodes on simulation time)."""

RECORD_LEAD = 8
"""Lockstep ticks the plant may run ahead of the recorder: under the keep-last-10 history of a
default-QoS publisher of one message per tick (an outside wheel command), with room for one
message in flight."""

EXTERNAL = COMMANDS
"""The command channels a run can leave to outside nodes (``run_sil --external``)."""


RT_PRIORITIES = {'arc_tvc_plant': 80, 'arc_tvc_allocator': 80, 'arc_tvc_mpc': 70}
"""SCHED_FIFO priorities of the nodes in realtime mode (:func:`node_parameters`): the plant and
the allocator, in series on the state-to-actuation path, above the MPC (its output is needed a
period later); the recorder keeps the default scheduler. A node not permitted SCHED_FIFO warns
and runs with the default scheduler."""

FAULT_GRACE = 2.0
"""Realtime: after a node died, the others run this long [s, wall] before the run is stopped,
so that their watchdogs' fallbacks act and their /diagnostics (1 Hz) report it into the bag."""


PR_SET_PDEATHSIG = 1
"""prctl(2) option: the signal the kernel sends a process when its parent dies."""
_LIBC = ctypes.CDLL(None, use_errno=True)


def _die_with_parent(parent: int) -> Callable[[], None]:
    """``preexec_fn`` of a node: SIGTERM when the process that started it dies (Linux).

    The nodes run in their own sessions (a Ctrl-C of the terminal goes to the graph, which
    stops them in order), so without this a graph killed by SIGKILL would leave them running.
    SIGTERM stops a node as SIGINT does (the recorder closes its bag). The signal follows the
    *thread* that forked the child: start a graph from the thread that outlives its run.
    """
    def preexec() -> None:
        _LIBC.prctl(PR_SET_PDEATHSIG, signal.SIGTERM)
        if os.getppid() != parent:   # the parent died before the prctl
            os._exit(1)
    return preexec


class GraphError(RuntimeError):
    """A node failed to start, died, or the lockstep run timed out.

    ``reason`` is the one-line cause (the message adds the tail of the node's log), ``node``
    the node that died or stopped the run ('' when unknown).
    """

    def __init__(self, reason: str, node: str = '', detail: str = '') -> None:
        super().__init__(f'{reason}:\n{detail}' if detail else reason)
        self.reason = reason
        self.node = node


class Interrupted(KeyboardInterrupt):
    """The run was stopped by SIGINT or SIGTERM; ``code`` is the exit code 128 + signal."""

    def __init__(self, signum: int) -> None:
        super().__init__(signal.Signals(signum).name)
        self.code = 128 + signum


def raise_on_signals() -> None:
    """Turn SIGINT and SIGTERM into :class:`Interrupted` (call from the main thread).

    So every node is stopped and the bag closed on either (Python's default SIGTERM exits at
    once, leaving the nodes, which run in their own sessions, behind).
    """
    def handler(signum, _frame):
        raise Interrupted(signum)
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, handler)


def exit_text(code: int) -> str:
    """How a process ended, from its return code."""
    if code < 0:
        return f'killed by {signal.Signals(-code).name}'
    return f'exited with code {code}'


VEHICLE_FILE = 'vehicle.yaml'
"""The run's vehicle file in its directory when the scenario overrides actuator limits."""


def node_parameters(scenario: Scenario, config: str, mode: str = 'lockstep',
                    bag: Path | None = None, timeout: float = 10.0,
                    out_dir: Path | None = None, external: tuple[str, ...] = (),
                    path_topic: bool = False) -> dict[str, dict]:
    """ROS parameters of every node for ``scenario`` and ``config`` (params-file layout).

    With ``bag`` (a directory that must not exist) the recorder runs. The scenario's faults go
    to the plant, the MPC and the allocator as one YAML string (``faults``), with the split line
    of a split-mu section for the plant (the path's centreline, as
    :func:`~arc_tvc_sim.core.harness.road_friction` gives the in-process plant); its
    environment goes to the plant only, as one YAML string (``environment``). A scenario that
    overrides actuator limits gets its vehicle file written to ``out_dir/vehicle.yaml``
    (``out_dir`` default: the bag's parent), read by every node. ``external`` channels
    (:data:`EXTERNAL`) are left to outside publishers: the MPC does not publish them, and
    without ``wheel_command`` no allocator runs; with ``path_topic`` the MPC follows a path an
    outside planner publishes. Every node waits for its named peers in the graph
    (``wait_for``), never for a count of listeners. In realtime every node but the recorder
    gets its :data:`RT_PRIORITIES` ``sched_priority``.
    """
    check_config(config)
    unknown = sorted(set(external) - set(EXTERNAL))
    if unknown:
        raise ValueError(f'external: unknown channel {unknown[0]!r} (known: '
                         f'{", ".join(EXTERNAL)})')
    r = scenario.rates
    path = ('topic' if path_topic else 'dlc' if scenario.path.type == 'dlc'
            else scenario.path.file)
    common = {'mode': mode, 'use_sim_time': True, 'autostart': False,
              'faults': yaml.safe_dump(scenario.faults.to_mapping()) if scenario.faults.any
              else '', 'mpc_hz': r.mpc_hz, 'allocator_hz': r.allocator_hz,
              'vehicle_file': _vehicle_file(scenario, out_dir or (bag.parent if bag else None))}
    plant = {**common, 'use_sim_time': False, 'speed': scenario.speed, 'mu': scenario.mu,
             'mu_estimate': scenario.controller_mu, 'x0': scenario.initial.x,
             'y0': scenario.initial.y, 'psi0': scenario.initial.psi,
             'duration': scenario.duration, 'plant_hz': r.plant_hz, 'timeout': timeout,
             'republish': 0.0, 'exit_when_done': False,
             'environment': yaml.safe_dump(scenario.environment.to_mapping())
             if scenario.environment.any else ''}
    mpc = {**common, 'config': config, 'speed': scenario.speed, 'path': path,
           'outputs': [c for c in (STEERING, CAMBER, YAW_MOMENT) if c not in external]}
    params = {'arc_tvc_plant': plant, 'arc_tvc_mpc': mpc}
    if WHEEL_COMMAND not in external:
        params['arc_tvc_allocator'] = {**common, 'torque_vectoring': torque_vectoring(config)}
    if scenario.faults.split_mu is not None:
        road = road_friction(scenario, reference_path(scenario))
        plant.update(split_line_x=road.line_x.tolist(), split_line_y=road.line_y.tolist())
    if mode == 'realtime':
        for name, priority in RT_PRIORITIES.items():
            if name in params:
                params[name]['sched_priority'] = priority
    if bag is not None:
        if mode == 'lockstep':
            plant['record_lead'] = RECORD_LEAD
        params['arc_tvc_recorder'] = {'use_sim_time': True, 'autostart': False, 'mode': mode,
                                      'bag': str(bag), 'scenario': scenario.name,
                                      'config': config,
                                      'reference': 'topic' if path_topic else 'scenario'}
    return _with_peers(params, external)


def without(params: dict[str, dict], *names: str) -> dict[str, dict]:
    """The graph of ``params`` without the nodes ``names`` (outside nodes take their place).

    The other nodes' named peers are worked out again: none waits for a node that is not there.
    """
    kept = {n: dict(p['ros__parameters']) for n, p in params.items() if n not in names}
    if 'arc_tvc_recorder' in names and 'arc_tvc_plant' in kept:
        kept['arc_tvc_plant']['record_lead'] = 0        # nothing to wait for
    return _with_peers(kept)


def _with_peers(params: dict[str, dict], external: tuple[str, ...] = ()) -> dict[str, dict]:
    """Each node's ``wait_for``: its peers in the graph on every topic it shares with them."""
    nodes = list(params)
    left_out = {tp.CHANNELS[c] for c in external}
    publishes = {n: set(PUBLISHES[n]) - left_out for n in nodes}
    subscribes = {n: set(SUBSCRIBES[n]) for n in nodes}
    if params.get('arc_tvc_plant', {}).get('record_lead') and 'arc_tvc_recorder' in params:
        publishes['arc_tvc_recorder'].add(tp.RECORDED)
        subscribes['arc_tvc_plant'].add(tp.RECORDED)
    if params.get('arc_tvc_replay', {}).get('mode') == 'realtime':
        subscribes['arc_tvc_replay'] = set()    # it paces itself: the commands only in lockstep
    for n in nodes:
        entries = []
        for topic in sorted(publishes[n]):
            peers = [m for m in nodes if m != n and topic in subscribes[m]]
            if peers:
                entries.append(f'{topic}={",".join(peers)}')
        for topic in sorted(subscribes[n]):
            peers = [m for m in nodes if m != n and topic in publishes[m]]
            if peers:
                entries.append(f'{topic}={",".join(peers)}')
        params[n]['wait_for'] = entries
    return {name: {'ros__parameters': p} for name, p in params.items()}


def _vehicle_file(scenario: Scenario, out_dir: Path | None) -> str:
    """'' (the shipped vehicle file), or the run's vehicle file with the scenario's limits."""
    base = load_vehicle()
    vehicle = scenario.vehicle(base)
    if vehicle == base:
        return ''
    if out_dir is None:
        raise ValueError(f'{scenario.name}: a scenario with actuator limits needs out_dir '
                         'for its vehicle file')
    out_dir.mkdir(parents=True, exist_ok=True)
    file = out_dir / VEHICLE_FILE
    file.write_text(yaml.safe_dump(dataclasses.asdict(vehicle), sort_keys=False))
    return str(file)


def replay_parameters(scenario: Scenario, config: str, bag: Path, out_bag: Path | None,
                      timeout: float = 10.0, mode: str = 'lockstep') -> dict[str, dict]:
    """Parameters of a replay of ``bag`` instead of the plant.

    The recorded states (with /clock, /tf, truth and odometry: what the plant published) go
    into fresh MPC and allocator nodes, in ``mode``: ``lockstep`` tick by tick, ``realtime``
    with the recorded spacing. With ``out_bag`` a recorder writes what they send.
    """
    params = {name: p['ros__parameters'] for name, p in
              node_parameters(scenario, config, mode, out_bag, timeout).items()}
    del params['arc_tvc_plant']
    params['arc_tvc_replay'] = {'bag': str(bag), 'mode': mode, 'autostart': False,
                                'use_sim_time': False, 'mpc_hz': scenario.rates.mpc_hz,
                                'timeout': timeout, 'exit_when_done': False,
                                'topics': [t for t in _PLANT_OUT if t != tp.CLOCK]}
    return _with_peers(params)


@dataclass
class _Child:
    name: str
    proc: subprocess.Popen
    ready: threading.Event
    log: Path
    done: threading.Event
    failure: str = ''
    waiting: str = ''
    """What its start gate last said it was waiting for."""


CLIENT_PREFIX = 'arc_tvc_graph_'
"""Name prefix of a run's lifecycle client node; its start time and pid follow."""
TWIN_GRACE = 10.0
"""A node bearing one of ours for this long [s], with no younger run to account for it, fails
the run: a run that joined later fails by itself within seconds and its nodes go, though
discovery may show its lifecycle client seconds after its nodes on a loaded machine."""


class LifecycleClient:
    """Calls the nodes' lifecycle services (``<node>/change_state``) from the graph's process.

    Its own rclpy context on the nodes' domain and DDS settings, no signal handlers (the
    graph's process has its own).

    Parameters
    ----------
    env : dict
        The nodes' environment (ROS_DOMAIN_ID).
    check : callable
        Called while waiting; raises to abort (a node died).
    """

    def __init__(self, env: dict[str, str], check: Callable[[], None]) -> None:
        os.environ.update(dds_env(os.environ))
        self._check = check
        self._context = Context()
        rclpy.init(context=self._context, domain_id=int(env.get('ROS_DOMAIN_ID', '0') or 0),
                   signal_handler_options=SignalHandlerOptions.NO)
        self._start = time.time_ns()
        self._node = rclpy.create_node(f'{CLIENT_PREFIX}{self._start}_{os.getpid()}',
                                       context=self._context, start_parameter_services=False)
        self._executor = SingleThreadedExecutor(context=self._context)
        self._executor.add_node(self._node)
        self._clients = {}

    def change(self, node: str, transition: int, deadline: float) -> None:
        """Ask ``node`` for a lifecycle ``transition``.

        Raises GraphError if it refuses, or does not answer before ``deadline`` [s, monotonic].
        """
        label = {Transition.TRANSITION_CONFIGURE: 'configure',
                 Transition.TRANSITION_ACTIVATE: 'activate'}.get(transition, str(transition))
        client = self._clients.get(node) or self._clients.setdefault(
            node, self._node.create_client(ChangeState, f'/{node}/change_state'))
        while not client.service_is_ready():
            self._wait(deadline, f'{node} offered no lifecycle service', node)
        future = client.call_async(ChangeState.Request(transition=Transition(id=transition)))
        while not future.done():
            self._wait(deadline, f'{node} did not {label} in time', node)
        if not future.result().success:
            raise GraphError(f'{node} refused to {label}', node)

    def others(self, names: list[str]) -> tuple[int, int, list[str]]:
        """Other runs on the domain: (how many started before this one, how many after, twins).

        ``twins``: those of ``names`` that more than one node on the domain bears. Each run's
        client is named ``arc_tvc_graph_<start ns>_<pid>``: the start orders them.
        """
        found = self._node.get_node_names_and_namespaces()
        count = Counter(name for name, ns in found if ns == '/')
        mine = self._start
        starts = [int(name.split('_')[3]) for name in count
                  if name.startswith(CLIENT_PREFIX) and name != self._node.get_name()
                  and name.count('_') == 4 and name.split('_')[3].isdigit()]
        return (sum(start < mine for start in starts), sum(start >= mine for start in starts),
                sorted(n for n in names if count[n] > 1))

    def spin(self, seconds: float) -> None:
        """Run the client's callbacks for up to ``seconds``."""
        self._executor.spin_once(timeout_sec=seconds)

    def _wait(self, deadline: float, reason: str, node: str) -> None:
        self._check()
        if time.monotonic() > deadline:
            raise GraphError(reason, node)
        self._executor.spin_once(timeout_sec=0.02)

    def close(self) -> None:
        self._executor.shutdown()
        self._node.destroy_node()
        self._context.try_shutdown()


class Graph:
    """The running processes of one SIL run; use as a context manager.

    Parameters
    ----------
    params : dict
        :func:`node_parameters` output; its keys say which nodes run.
    out_dir : Path
        Gets ``params.yaml`` and ``logs/<node>.log``; the recorder writes ``bag/`` there.
    extra_args : dict, optional
        Extra ROS arguments per node name (e.g. ``['-p', 'bag:=...']``).
    progress : callable, optional
        Called with the completed fraction reported by the plant.
    env : dict, optional
        Environment variables of the processes on top of ours (e.g. ``ROS_DOMAIN_ID``).
    discovery_wait : float
        The run starts no earlier than this [s] after the nodes joined the domain (their
        lifecycle services answered), so that listeners that were there before are matched
        (:data:`arc_tvc_ros.topics.DISCOVERY_WAIT_S`); 0: as soon as every endpoint is matched.
    """

    def __init__(self, params: dict[str, dict], out_dir: Path,
                 extra_args: dict[str, list[str]] | None = None,
                 progress: Callable[[float], None] | None = None,
                 env: dict[str, str] | None = None,
                 discovery_wait: float = DISCOVERY_WAIT_S) -> None:
        self.params = params
        self.discovery_wait = discovery_wait
        self._joined = 0.0
        self.out_dir = Path(out_dir)
        self.extra_args = extra_args or {}
        self.progress = progress
        self.env = {**os.environ, **(env or {})}
        self.realtime = any(p['ros__parameters'].get('mode') == 'realtime'
                            for p in params.values())
        self.children: dict[str, _Child] = {}
        self.lifecycle: LifecycleClient | None = None
        self._alone_at = 0.0
        self._twins_since: float | None = None

    def __enter__(self) -> Graph:
        self.out_dir.mkdir(parents=True, exist_ok=True)
        (self.out_dir / 'logs').mkdir(exist_ok=True)
        params_file = self.out_dir / 'params.yaml'
        # Lists in flow style: a split line has thousands of samples.
        params_file.write_text(yaml.safe_dump(self.params, sort_keys=False,
                                              default_flow_style=None))
        for name, module in NODES.items():
            if name not in self.params:
                continue
            cmd = [sys.executable, '-u', '-m', module, '--ros-args', '-r', f'__node:={name}',
                   '--params-file', str(params_file), *self.extra_args.get(name, [])]
            log = self.out_dir / 'logs' / f'{name}.log'
            proc = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                                    stderr=subprocess.STDOUT, text=True, bufsize=1,
                                    start_new_session=True, env=self.env,
                                    preexec_fn=_die_with_parent(os.getpid()))
            child = _Child(name, proc, threading.Event(), log, threading.Event())
            threading.Thread(target=self._pump, args=(child,), daemon=True).start()
            self.children[name] = child
        # After the forks: a process with DDS threads running must not fork.
        self.lifecycle = LifecycleClient(self.env, self._alive)
        return self

    def _alive(self) -> None:
        """Raise GraphError if a node has died (called while waiting on a node)."""
        for child in self.children.values():
            if child.proc.poll() is not None:
                raise GraphError(f'{child.name} {exit_text(child.proc.returncode)} before '
                                 'the run started', child.name, self._tail(child.name))
        self._alone()

    def _alone(self, now_or_never: bool = False) -> None:
        """Raise GraphError if this run shares its domain with another one.

        Checked every 0.5 s at most (``now_or_never``: now). The run that started later fails
        at once; the earlier one carries on: the other's nodes never got past configure, so
        they sent it nothing. Nodes bearing our names with no other run's client (started by
        hand) fail the run after :data:`TWIN_GRACE`.
        """
        now = time.monotonic()
        if self.lifecycle is None or (now < self._alone_at and not now_or_never):
            return
        self._alone_at = now + 0.5
        older, younger, twins = self.lifecycle.others(list(self.children))
        if not twins or younger:
            self._twins_since = None
        elif self._twins_since is None:
            self._twins_since = now
        if older or (self._twins_since is not None and now - self._twins_since >= TWIN_GRACE):
            domain = self.env.get('ROS_DOMAIN_ID') or '0'
            what = ('another arc-tvc run started earlier on it' if older
                    else f'nodes named {", ".join(twins)} run there besides ours')
            raise GraphError(f'ROS_DOMAIN_ID={domain} is shared: {what}; two runs on one '
                             "domain would take each other's messages: give each run its own "
                             'ROS_DOMAIN_ID')

    def _shared_domain(self, refused_by: str) -> None:
        """Raise the shared-domain error if that is why ``refused_by`` refused a transition.

        It is if another run's client appears within 3 s, or ``refused_by``'s name is borne
        twice.
        """
        until = time.monotonic() + 3.0
        while time.monotonic() < until:
            self._alone(now_or_never=True)
            time.sleep(0.1)
        if refused_by in self.lifecycle.others(list(self.children))[2]:
            self._twins_since = time.monotonic() - TWIN_GRACE
            self._alone(now_or_never=True)

    def _pump(self, child: _Child) -> None:
        with child.log.open('w') as log:
            for line in child.proc.stdout:
                log.write(line)
                log.flush()
                if line.startswith(READY_LINE):
                    child.ready.set()
                elif WAITING_LINE in line:
                    child.waiting = line.split(WAITING_LINE, 1)[1].strip()
                elif line.startswith(DONE_LINE):
                    child.failure = line[len(DONE_LINE):].strip()
                    child.done.set()
                elif line.startswith(PROGRESS_LINE) and self.progress is not None:
                    self.progress(float(line.split()[-1]))

    def _tail(self, name: str, lines: int = 15) -> str:
        text = self.children[name].log.read_text() if self.children[name].log.exists() else ''
        return '\n'.join(text.splitlines()[-lines:])

    def wait_ready(self, timeout: float = 60.0) -> float:
        """Configure every node, block until each one's start gate is satisfied.

        Returns the wall time it took [s].
        """
        start = time.monotonic()
        self._alone(now_or_never=True)
        for name in self.children:
            try:
                self.lifecycle.change(name, Transition.TRANSITION_CONFIGURE, start + timeout)
            except GraphError:
                # Refused: most likely by a node of an earlier run on this domain (already
                # configured), whose lifecycle client discovery shows up to seconds after
                # its nodes on a loaded machine: name the shared domain if it is that.
                self._shared_domain(name)
                raise
        self._joined = time.monotonic()     # every node's participant is on the domain
        for child in self.children.values():
            while not child.ready.wait(0.05):
                self._alive()
                if time.monotonic() - start > timeout:
                    lacking = f' (waiting for: {child.waiting})' if child.waiting else ''
                    raise GraphError(f'{child.name} not ready within {timeout:g} s{lacking}',
                                     child.name, self._tail(child.name))
        return time.monotonic() - start

    def run(self, timeout: float = 3600.0) -> float:
        """Start the driver (plant or replay), wait for it to finish; return the wall time [s].

        Raises :class:`GraphError` when the driver reports a failure or a node dies: at once in
        lockstep (the plant would wait for the dead node), after :data:`FAULT_GRACE` (or at the
        end of the run, if sooner) in realtime.
        """
        plant = next(self.children[n] for n in DRIVERS if n in self.children)
        # Every participant on the domain has announced itself since our nodes joined it; each
        # node's activation waits for the peers so found to match (GraphNode._await_matches).
        while time.monotonic() < self._joined + self.discovery_wait:
            self._alive()
            self.lifecycle.spin(0.05)
        self._alone(now_or_never=True)    # nothing runs before this
        order = sorted(self.children, key=lambda n: (n in DRIVERS, n != 'arc_tvc_recorder'))
        for name in order:   # the recorder first, the driver last
            self.lifecycle.change(name, Transition.TRANSITION_ACTIVATE, time.monotonic() + 30.0)
        start = time.monotonic()
        fault: GraphError | None = None
        fault_at = 0.0
        while not plant.done.wait(0.01):
            self._alone()
            now = time.monotonic()
            if fault is None:
                dead = next((c for c in self.children.values() if c.proc.poll() is not None),
                            None)
                if dead is not None:
                    fault = GraphError(
                        f'{dead.name} {exit_text(dead.proc.returncode)} at {now - start:.2f} s '
                        'of the run', dead.name, self._tail(dead.name))
                    fault_at = now
            if fault is not None and (not self.realtime or now - fault_at >= FAULT_GRACE):
                raise fault
            if now - start > timeout:
                raise GraphError(f'run not finished within {timeout:g} s')
        if fault is not None:
            raise fault
        wall = time.monotonic() - start
        if plant.failure:
            raise GraphError(f'{plant.name}: {plant.failure}', plant.name)
        return wall

    def stop(self, drain: float = 0.3, timeout: float = 10.0) -> None:
        """After ``drain`` s, SIGINT every process (the recorder last), then wait for them.

        The drain lets the recorder take the last messages while their writers still exist.
        """
        order = sorted(self.children.values(), key=lambda c: c.name == 'arc_tvc_recorder')
        if self.lifecycle is not None:
            self.lifecycle.close()
            self.lifecycle = None
        try:
            if any(c.proc.poll() is None for c in order):
                time.sleep(drain)
        finally:   # a second Ctrl-C during the drain still stops every process
            for child in order:
                if child.proc.poll() is None:
                    # SIGCONT: a stopped (hung) node takes its SIGINT too.
                    with contextlib.suppress(ProcessLookupError):
                        os.killpg(child.proc.pid, signal.SIGINT)
                        os.killpg(child.proc.pid, signal.SIGCONT)
            deadline = time.monotonic() + timeout
            for child in order:
                try:
                    child.proc.wait(max(0.1, deadline - time.monotonic()))
                except (subprocess.TimeoutExpired, KeyboardInterrupt):
                    with contextlib.suppress(ProcessLookupError):
                        os.killpg(child.proc.pid, signal.SIGKILL)
                    child.proc.wait()

    def __exit__(self, *exc) -> None:
        self.stop()


def run_graph(params: dict[str, dict], out_dir: Path, env: dict[str, str] | None = None
              ) -> float:
    """Start the graph of ``params``, run it to the end, stop it; return the run wall time."""
    with Graph(params, out_dir, env=env) as graph:
        graph.wait_ready()
        return graph.run()
