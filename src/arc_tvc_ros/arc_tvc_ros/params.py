"""Node parameters: typed ROS parameters read once into frozen dataclasses, checked up front.

Every node declares the fields of its parameter dataclass as read-only ROS parameters (with the
field's description), reads them once and validates them strictly (:func:`read_parameters`);
a ``ros2 param set`` on a running node is refused with the reason. The node scripts check their
``--params`` files before the node starts (:func:`check_script_params`).
"""

from __future__ import annotations

import dataclasses
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from rcl_interfaces.msg import ParameterDescriptor
from rclpy.node import Node

from arc_tvc_core.config import ConfigError, from_mapping, parse_yaml, read_yaml, require
from arc_tvc_core.faults import Faults, faults_from_mapping
from arc_tvc_core.schedule import Rates
from arc_tvc_ros.gate import parse_wait_for
from arc_tvc_ros.topics import MODES


def describe(text: str, default):
    """Dataclass field with a default and the ROS parameter description ``text``."""
    if isinstance(default, (list, tuple)):
        return dataclasses.field(default_factory=lambda: tuple(default),
                                 metadata={'description': text})
    return dataclasses.field(default=default, metadata={'description': text})


READ_ONLY = ("read at start-up into the node's frozen parameters; change it in the "
             'parameters file and restart the node')
"""Why a parameter cannot be set on a running node (the ``ros2 param set`` refusal)."""


def read_parameters(node: Node, cls: type):
    """Declare every field of the frozen dataclass ``cls`` as a typed parameter, read them once.

    The parameters are read-only (a set on the running node is refused, naming
    :data:`READ_ONLY`); the descriptions come from the fields' metadata. Types are checked by
    :func:`~arc_tvc_core.config.from_mapping` against the field types (so ``mu:=1`` is the
    number 1.0, ``mu:=wet`` an error), not by rclpy's static typing, so that every invalid
    value raises one :class:`ConfigError` naming the parameter (the node's main() turns it into
    an exit at start-up).
    """
    values = {}
    for f in dataclasses.fields(cls):
        default = f.default if f.default is not dataclasses.MISSING else f.default_factory()
        if isinstance(default, tuple):
            default = list(default)
        text = f.metadata.get('description', '')
        node.declare_parameter(f.name, default, ParameterDescriptor(
            description=text, additional_constraints=READ_ONLY, read_only=True,
            dynamic_typing=True))
        value = node.get_parameter(f.name).value
        if isinstance(value, (list, tuple)) or hasattr(value, 'tolist'):
            value = list(value)
        values[f.name] = value
    return from_mapping(cls, values, f'parameters of node {node.get_fully_qualified_name()}')


FAULTS_TEXT = ('fault schedule: YAML of the faults: mapping of a scenario (docs/faults.md; '
               'empty: none)')
SCHED_PRIORITY_TEXT = ('realtime: SCHED_FIFO priority of every thread, 1-99 (0: the default '
                       'scheduler; needs root, CAP_SYS_NICE or an rtprio limit)')
EXECUTORS = ('events', 'single')
EXECUTOR_TEXT = ("rclpy executor: 'events' (rclpy.experimental.EventsExecutor: about half the "
                 "CPU) or 'single' (SingleThreadedExecutor)")


def parse_faults(text: str) -> Faults:
    """The :class:`~arc_tvc_core.faults.Faults` of a ``faults`` parameter (YAML text).

    graph.py writes it as ``yaml.safe_dump(scenario.faults.to_mapping())``. Raises
    ``ValueError('faults...: <what>')`` for validate(), which names the node.
    """
    try:
        data = parse_yaml(text, 'faults') if text.strip() else {}
    except ConfigError as exc:
        raise ValueError(f'faults: {exc.message}') from exc
    if not isinstance(data, dict):
        raise ValueError(f'faults: expected a YAML mapping, got {text!r}')
    try:
        return faults_from_mapping(data, 'faults')
    except ConfigError as exc:
        raise ValueError(str(exc).removeprefix('faults: ')) from exc


d = describe


@dataclass(frozen=True)
class NodeParams:
    """Parameters every node of the graph shares."""

    mode: str = d('lockstep or realtime', 'lockstep')
    executor: str = d(EXECUTOR_TEXT, 'events')
    autostart: bool = d('configure at start and activate once ready (false: the lifecycle is '
                        'driven from outside, as the graph does)', True)
    wait_for: tuple[str, ...] = d('"topic=node,node": named peers the start gate waits for on '
                                  'a topic, besides every peer it sees (the graph sets them)', ())

    def validate(self) -> None:
        require(self.mode in MODES, 'mode', f'expected one of {list(MODES)}, got {self.mode!r}')
        require(self.executor in EXECUTORS, 'executor',
                f'must be one of {", ".join(EXECUTORS)}')
        parse_wait_for(self.wait_for)


@dataclass(frozen=True)
class LoopParams(NodeParams):
    """Parameters of the periodic nodes (plant, MPC, allocator)."""

    mpc_hz: float = d('MPC rate [Hz] (steer, camber and yaw moment are sent at this rate)', 50.0)
    allocator_hz: float = d('allocator rate = state rate = lockstep tick [Hz]', 100.0)
    vehicle_file: str = d('vehicle.yaml (empty: the shipped one; a run writes its own with '
                          "the scenario's actuator limits)", '')
    stale_periods: float = d('realtime: an input older than this many periods is stale, and one '
                             'that old (by stamp or by its wait in the queue) is not acted on',
                             3.0)
    deadline_factor: float = d('realtime: QoS deadline = factor x period', 2.0)
    sched_priority: int = d(SCHED_PRIORITY_TEXT, 0)
    faults: str = d(FAULTS_TEXT, '')

    def validate(self) -> None:
        super().validate()
        self.rates().validate()
        parse_faults(self.faults)
        for name in ('stale_periods', 'deadline_factor'):
            require(getattr(self, name) > 0.0, name, 'must be positive')
        require(0 <= self.sched_priority <= 99, 'sched_priority', 'must be in [0, 99]')
        require(not self.sched_priority or self.mode == 'realtime', 'sched_priority',
                'realtime mode only')

    def max_age_ns(self, period_s: float) -> int:
        """Realtime: the oldest input of period ``period_s`` [s] a node acts on [ns].

        Lockstep: no limit (0), every input is waited for.
        """
        return 0 if self.mode == 'lockstep' else round(self.stale_periods * period_s * 1e9)

    def rates(self) -> Rates:
        """The loop rates (the plant's own ``plant_hz`` where it has one)."""
        return Rates(plant_hz=getattr(self, 'plant_hz', self.allocator_hz), mpc_hz=self.mpc_hz,
                     allocator_hz=self.allocator_hz)

    @property
    def lockstep(self) -> bool:
        return self.mode == 'lockstep'


def script_args(argv: list[str], sim_time: bool = False) -> list[str]:
    """Arguments for rclpy of a node script: ``--params FILE`` becomes a ROS ``--params-file``.

    Everything else is passed through (``--ros-args -p name:=value -r __ns:=/car1`` ...). With
    ``sim_time`` the node is on the simulation clock (``use_sim_time:=true``) unless the
    arguments say otherwise: a controller stamps and checks everything on the plant's /clock.
    """
    out, params = (['--ros-args', '-p', 'use_sim_time:=true'] if sim_time else []), []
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


ROS_PARAMETERS = frozenset({'use_sim_time'})
"""Parameters every rclpy node has besides its own."""


def _section_applies(key: str, node: str) -> bool:
    # rcl's node-name patterns of a parameters file: name, /ns/name, /** and /**/name, /*.
    last = key.rstrip('/').rsplit('/', 1)[-1]
    return last in (node, '*', '**')


def check_params_file(file: str | Path, node: str, cls: type,
                      overrides: dict | None = None,
                      files: dict[str, Callable[[str], object]] | None = None) -> None:
    """Check a ROS parameters file for ``node`` before the node starts.

    Every section whose name applies to ``node`` must be ``{ros__parameters: {...}}`` whose keys
    are parameters of ``cls`` (the node's parameter dataclass) or :data:`ROS_PARAMETERS`, with
    values of the right type and range, and every ``*_file`` it names must be readable; a
    parameter with a loader in ``files`` (name -> function of the value that loads the file it
    names and raises :class:`ConfigError`) must name a file that loads. Raises
    :class:`ConfigError` naming the file, the key and what was expected (for a file it names:
    that file, its key and what was expected there). ``overrides`` are the values the script
    sets itself (the recorder's ``bag``).
    """
    file = str(file)
    data = read_yaml(file)
    sections = [k for k in data if _section_applies(str(k), node)]
    if not sections:
        raise ConfigError(file, '<file>', f'no section for node {node} (expected a key '
                          f'{node}, /{node} or /**)')
    for key in sections:
        section = data[key]
        if not isinstance(section, dict) or set(section) != {'ros__parameters'}:
            raise ConfigError(file, str(key), 'expected a mapping with the one key '
                              'ros__parameters')
        values = section['ros__parameters']
        prefix = f'{key}.ros__parameters.'
        if not isinstance(values, dict):
            raise ConfigError(file, prefix[:-1], 'expected a mapping of parameter names to '
                              'values')
        own = {k: v for k, v in values.items() if k not in ROS_PARAMETERS}
        params = from_mapping(cls, {**own, **(overrides or {})}, file, prefix)
        for name, value in values.items():
            if name.endswith('_file') and getattr(params, name):
                try:
                    with open(value, 'rb') as f:
                        f.read(1)
                except OSError as exc:
                    raise ConfigError(file, prefix + name,
                                      f'{value}: expected a readable file ({exc.strerror})'
                                      ) from exc
            if name in (files or {}) and getattr(params, name):
                try:
                    files[name](getattr(params, name))
                except ConfigError as exc:
                    raise ConfigError(file, prefix + name, str(exc)) from exc
                except ValueError as exc:   # a check across the file's values
                    raise ConfigError(file, prefix + name, f'{value}: {exc}') from exc


def check_script_params(prog: str, argv: list[str], node: str, cls: type,
                        overrides: dict | None = None,
                        files: dict[str, Callable[[str], object]] | None = None) -> int:
    """:func:`check_params_file` of every ``--params``/``--params-file`` of a node script.

    Returns 0, or prints ``<prog>: <file>: <key>: <expected>`` on stderr and returns 2. A
    ``-r __node:=NAME`` remapping is the node name the sections are matched against.
    """
    params_files = []
    for i, arg in enumerate(argv):
        if arg in ('--params', '--params-file') and i + 1 < len(argv):
            params_files.append(argv[i + 1])
        elif arg.startswith('--params='):
            params_files.append(arg.split('=', 1)[1])
        elif arg.startswith(('__node:=', '__name:=')):
            node = arg.split(':=', 1)[1]
    try:
        for file in params_files:
            check_params_file(file, node, cls, overrides, files)
    except ConfigError as exc:
        print(f'{prog}: {exc}', file=sys.stderr)
        return 2
    return 0
