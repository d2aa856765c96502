"""Scenario sweeps: spec files, grids, Monte-Carlo perturbations, the envelope search, verdicts.

A sweep spec (YAML, docs/envelope.md) names a base scenario, the configurations, a grid of any
scenario or parameter key, optional Monte-Carlo perturbations with a seed, an optional envelope
search over speed and the pass criteria. :func:`load_spec` reads it strictly and builds every
case of its first phase, so a malformed spec is one :class:`~arc_tvc_core.config.ConfigError`
line naming the spec's key before anything runs. A :class:`Case` carries everything a run
needs (scenario, plant, controller and allocator parameters, built and checked), and
:func:`run_case` turns it into KPIs on any backend: it is the one function the process pool and
Ray execute.

Keys (``grid``, ``monte_carlo.perturb``), dotted:

- a scenario key (``speed_kmh``, ``mu``, ``mu_estimate``, ``initial.y``, ``rates.mpc_hz``,
  ``limits.delta_max``, ``environment.wind_x``, ...): the scenario of the case;
- ``vehicle.<field>``: the car (Table 1 data, motor and actuator limits), plant and controllers
  alike;
- ``plant.vehicle.<field>``: the plant's car only; the controllers keep the nominal data (a
  model error, e.g. the true mass or yaw inertia);
- ``plant.chassis.<field>``, ``plant.actuators.<field>`` (lags), ``plant.slip_limiter.<field>``:
  the plant file; ``plant.tire.<scaling>`` (``LMUY``, ``LKY``, ...): that MF 6.1 scaling factor
  of both axles;
- ``mpc.<field>``, ``allocator.<field>``: the controllers' parameter files.

A grid axis is a list of values, or ``{factor: [...]}``: factors on the case's value of the key
(for ``mu_estimate``: on the controllers' estimate, by default the road's ``mu``). A
perturbation draws, per sample, a uniform ``factor: [lb, ub]`` on the case's value or a uniform
``value: [lb, ub]``. Sample i of every grid point and configuration draws from the generator
seeded with ``[seed, i]``: the configurations are compared on the same perturbed cars.

A case whose speed differs from the base scenario's drives the same distance
(``keep_distance``): its duration is the base duration times base speed / speed.
"""

from __future__ import annotations

import copy
import dataclasses
import hashlib
import json
import math
import os
import resource
import socket
import time
import traceback
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from arc_tvc_allocator.core.params import AllocatorParams, default_allocator_file
from arc_tvc_core.config import ConfigError, from_mapping, read_yaml, require
from arc_tvc_core.configs import CONFIGS, check_config
from arc_tvc_core.vehicle import VehicleParams, default_vehicle_file
from arc_tvc_mpc.core.params import MpcParams, default_mpc_file
from arc_tvc_plant.core.params import (
    PlantFile,
    PlantParams,
    default_plant_file,
    make_plant_params,
)
from arc_tvc_plant.core.tire import MF61Scaling, TireFile, default_tire_file
from arc_tvc_sim.core.harness import build_stack, check_scenario, run_closed_loop
from arc_tvc_sim.core.kpis import compute_kpis, verdict
from arc_tvc_sim.core.scenario import Scenario, load_scenario, scenario_dir

SPEED_KEY = 'speed_kmh'
PARAMETER_ROOTS = ('vehicle', 'plant', 'mpc', 'allocator')
"""First components of the keys that are not scenario keys (module docstring)."""
PLANT_SECTIONS = ('vehicle', 'chassis', 'actuators', 'slip_limiter', 'tire')
CRITERIA = ('stable', 'course_passed')
"""The two boundaries of an envelope: stable (no spin-out, sideslip within its bound) and course
passed (no cone, every gate), judged by ``arc_tvc_sim.core.kpis.verdict``."""


# -- the spec file -----------------------------------------------------------------------------

@dataclass(frozen=True)
class Perturbation:
    """One Monte-Carlo perturbation: a uniform factor on the case's value, or a uniform value."""

    factor: tuple[float, float] | None = None   # [lb, ub], uniform factor on the case's value
    value: tuple[float, float] | None = None    # [lb, ub], uniform value

    def validate(self) -> None:
        require((self.factor is None) != (self.value is None), 'factor',
                'give exactly one of factor: [lb, ub] and value: [lb, ub]')
        lb, ub = self.factor if self.factor is not None else self.value
        require(lb <= ub, 'factor' if self.factor is not None else 'value',
                'must be [lb, ub] with lb <= ub')
        require(self.factor is None or lb > 0.0, 'factor', 'must be positive')


@dataclass(frozen=True)
class MonteCarlo:
    """Perturbed samples of every grid point (the truth the controllers do not know)."""

    samples: int = 0                # samples per grid point and configuration (0: none)
    seed: int = 0                   # sample i draws from numpy's generator seeded [seed, i]
    perturb: dict[str, Perturbation] = field(default_factory=dict)   # key: its perturbation

    def validate(self) -> None:
        require(0 <= self.samples <= 100000, 'samples', 'must be in [0, 100000]')
        require(self.seed >= 0, 'seed', 'must not be negative')
        require(self.samples == 0 or bool(self.perturb), 'perturb',
                'samples need at least one perturbed key')
        require(not self.perturb or self.samples > 0, 'samples',
                'must be positive when keys are perturbed')


@dataclass(frozen=True)
class EnvelopeSearch:
    """The highest stable and course-passing speed per configuration and grid point.

    A coarse grid from ``speed_kmh[0]`` to ``speed_kmh[1]`` every ``step_kmh``, extended
    downwards by ``step_kmh`` until every configuration passes (not below ``min_speed_kmh``),
    then bisection of every bracket between a passing and a failing speed to
    ``resolution_kmh``.
    """

    speed_kmh: tuple[float, float] = (40.0, 250.0)   # km/h, range of the coarse grid
    step_kmh: float = 10.0          # km/h, coarse grid step
    resolution_kmh: float = 1.0     # km/h, width of the refined brackets
    min_speed_kmh: float = 10.0     # km/h, the lowest speed the grid is extended down to

    def validate(self) -> None:
        lb, ub = self.speed_kmh
        require(0.0 < lb < ub <= 250.0, 'speed_kmh', 'must be [lb, ub] with 0 < lb < ub <= 250')
        require(self.step_kmh > 0.0, 'step_kmh', 'must be positive')
        require(0.0 < self.resolution_kmh <= self.step_kmh, 'resolution_kmh',
                'must be positive and at most step_kmh')
        require(0.0 < self.min_speed_kmh <= lb, 'min_speed_kmh',
                'must be positive and at most speed_kmh[0]')

    def coarse(self) -> list[float]:
        """The coarse grid [km/h], both ends included."""
        lb, ub = self.speed_kmh
        n = int(math.floor((ub - lb) / self.step_kmh + 1e-9))
        speeds = [round(lb + i * self.step_kmh, 6) for i in range(n + 1)]
        return speeds if speeds[-1] >= ub - 1e-9 else [*speeds, ub]


@dataclass(frozen=True)
class Criteria:
    """Pass criteria, as ``arc_tvc_sim.core.kpis.verdict`` applies them."""

    sideslip_bound_deg: float | None = None   # deg, |beta| bound of a stable run (null: eq. 27)
    max_cones: int = 0              # cones a run may touch and pass the course (ISO: none)
    solver_fallback_fails: bool = True   # a run that used a QP fallback passes neither

    def validate(self) -> None:
        require(self.sideslip_bound_deg is None or 0.0 < self.sideslip_bound_deg <= 90.0,
                'sideslip_bound_deg', 'must be in (0, 90] deg or null')
        require(self.max_cones >= 0, 'max_cones', 'must not be negative')


@dataclass(frozen=True)
class SweepSpec:
    """A sweep spec file (docs/envelope.md)."""

    name: str                       # the sweep's name (the file's name without .yaml)
    base: str                       # base scenario: shipped name or file (relative to the spec)
    description: str = ''           # one line for the report
    configs: tuple[str, ...] = CONFIGS   # actuator configurations
    grid: dict[str, Any] = field(default_factory=dict)   # key: list of values or {factor: [...]}
    monte_carlo: MonteCarlo = field(default_factory=MonteCarlo)
    envelope: EnvelopeSearch | None = None   # speed search (null: the grid only)
    criteria: Criteria = field(default_factory=Criteria)
    keep_distance: bool = True      # another speed drives the base's distance (scales duration)

    def validate(self) -> None:
        require(bool(self.configs), 'configs', 'must name at least one configuration')
        for i, config in enumerate(self.configs):
            require(config in CONFIGS, f'configs[{i}]',
                    f'unknown configuration {config!r} (known: {", ".join(CONFIGS)})')
        require(len(set(self.configs)) == len(self.configs), 'configs', 'must not repeat')
        require(self.envelope is None or SPEED_KEY not in self.grid, f'grid.{SPEED_KEY}',
                'is searched by envelope: remove it from the grid')


# -- keys ----------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Inputs:
    """Everything a run needs, built and checked: what :func:`run_case` gets."""

    scenario: Scenario
    plant: PlantParams              # the truth: the plant's car, chassis, actuators and tires
    controller_vehicle: VehicleParams   # the car as the controllers know it
    mpc: MpcParams
    allocator: AllocatorParams


@dataclass(frozen=True)
class BaseFiles:
    """The raw mappings of the base scenario and of every parameter file a key can change."""

    scenario: dict
    vehicle: dict
    plant: dict
    tire: dict
    mpc: dict
    allocator: dict
    sources: dict[str, str]


def read_base(base: str, spec_dir: Path) -> BaseFiles:
    """Read the base scenario (a shipped name, or a file relative to ``spec_dir``) and files."""
    path = Path(base)
    if path.suffix:
        path = path if path.is_absolute() else spec_dir / path
    else:
        path = scenario_dir() / f'{base}.yaml'
        load_scenario(base)   # an unknown name: the list of known ones
    load_scenario(path)       # the base itself must be a valid scenario
    files = {'scenario': path, 'vehicle': default_vehicle_file(), 'plant': default_plant_file(),
             'tire': default_tire_file(), 'mpc': default_mpc_file(),
             'allocator': default_allocator_file()}
    return BaseFiles(**{k: read_yaml(p) for k, p in files.items()},
                     sources={k: str(p) for k, p in files.items()})


def key_target(key: str) -> tuple[str, tuple[str, ...]]:
    """(target, path) of a key: the raw mapping it changes and the path inside it.

    Targets: scenario, vehicle (the car), plant_vehicle, plant, tire (both axles' scaling),
    mpc, allocator. Raises ValueError with the reason for a malformed key.
    """
    parts = tuple(key.split('.'))
    if not all(parts):
        raise ValueError('expected a dotted key (e.g. mu, limits.delta_max, plant.vehicle.I_z)')
    root = parts[0]
    if root not in PARAMETER_ROOTS:
        return 'scenario', parts
    if len(parts) < 2:
        raise ValueError(f'{root}: expected {root}.<field>')
    if root != 'plant':
        return root, parts[1:]
    section = parts[1]
    if section not in PLANT_SECTIONS or len(parts) < 3:
        raise ValueError(f'expected plant.<{"|".join(PLANT_SECTIONS)}>.<field>')
    if section == 'vehicle':
        return 'plant_vehicle', parts[2:]
    if section == 'tire':
        names = [f.name for f in dataclasses.fields(MF61Scaling)]
        if len(parts) != 3 or parts[2] not in names:
            raise ValueError(f'expected plant.tire.<MF 6.1 scaling factor> ({", ".join(names)})')
        return 'tire', parts[2:]
    return 'plant', parts[1:]


def _set(mapping: dict, path: tuple[str, ...], value: Any) -> None:
    node = mapping
    for part in path[:-1]:
        child = node.get(part)
        if child is None:
            child = node[part] = {}
        if not isinstance(child, dict):
            raise ValueError(f'{part} is not a mapping in the base file')
        node = child
    node[path[-1]] = value


def _get(obj: Any, path: tuple[str, ...]) -> Any:
    for part in path:
        obj = obj.get(part) if isinstance(obj, dict) else getattr(obj, part, None)
    return obj


@dataclass(frozen=True)
class Assignment:
    """One key set on a case: ``value``, or ``factor`` times the case's value before it."""

    key: str
    origin: str                     # the spec's key that asked for it (for errors)
    value: Any = None
    factor: float | None = None


class Builder:
    """Builds :class:`Inputs` from the base files and assignments (objects cached by content)."""

    def __init__(self, base: BaseFiles, source: str, keep_distance: bool = True) -> None:
        self.base = base
        self.source = source
        self.keep_distance = keep_distance
        self._cache: dict[str, Any] = {}

    def build(self, assignments: Iterable[Assignment]) -> tuple[Inputs, dict[str, Any]]:
        """Inputs of a case and the values its keys took (factors resolved), in order.

        Raises
        ------
        ConfigError
            Naming the spec's key (``grid.<key>``, ``monte_carlo.perturb.<key>``,
            ``envelope.speed_kmh``), what was expected and the value.
        """
        raw = {t: copy.deepcopy(getattr(self.base, t)) for t in
               ('scenario', 'vehicle', 'plant', 'tire', 'mpc', 'allocator')}
        raw['plant_vehicle'] = {}
        values: dict[str, Any] = {}
        origins: dict[str, dict[str, str]] = {}
        for a in assignments:
            try:
                target, path = key_target(a.key)
            except ValueError as exc:
                raise ConfigError(self.source, a.origin, str(exc)) from None
            if a.factor is not None:
                value = self._scaled(self._objects(raw, origins), target, path, a)
            elif target == 'tire':
                value = {'scaling_front': a.value, 'scaling_rear': a.value}
            else:
                value = a.value
            self._assign(raw, target, path, value, a)
            origins.setdefault(target, {})['.'.join(path)] = a.origin
            values[a.key] = value['scaling_front'] if target == 'tire' else value
        if SPEED_KEY in values and 'duration' not in values and self.keep_distance:
            base = self.base.scenario
            raw['scenario']['duration'] = (float(base['duration']) * float(base[SPEED_KEY])
                                           / float(values[SPEED_KEY]))
            origins.setdefault('scenario', {})['duration'] = origins['scenario'][SPEED_KEY]
        return self._objects(raw, origins), values

    def _assign(self, raw: dict, target: str, path: tuple[str, ...], value: Any,
                a: Assignment) -> None:
        try:
            if target == 'tire':
                for axle in ('scaling_front', 'scaling_rear'):
                    _set(raw['tire'], (axle, *path), value[axle])
            else:
                _set(raw[target], path, value)
        except ValueError as exc:
            raise ConfigError(self.source, a.origin, str(exc)) from None

    def _scaled(self, objects: Inputs, target: str, path: tuple[str, ...],
                a: Assignment) -> Any:
        if target == 'tire':
            return {axle: float(_get(tire.scaling, path)) * a.factor for axle, tire in
                    (('scaling_front', objects.plant.tire_front),
                     ('scaling_rear', objects.plant.tire_rear))}
        if target == 'scenario' and path == ('mu_estimate',):
            return objects.scenario.controller_mu * a.factor
        obj = {'scenario': objects.scenario, 'vehicle': objects.controller_vehicle,
               'plant_vehicle': objects.plant.vehicle, 'plant': objects.plant,
               'mpc': objects.mpc, 'allocator': objects.allocator}[target]
        current = _get(obj, path)
        if isinstance(current, bool) or not isinstance(current, (int, float)):
            raise ConfigError(self.source, a.origin,
                              f'a factor needs a numeric key (value: {current!r})')
        return float(current) * a.factor

    def _objects(self, raw: dict, origins: dict[str, dict[str, str]]) -> Inputs:
        def make(target: str, cls: type, data: dict, source: str):
            text = json.dumps(data, sort_keys=True, default=str)
            key = f'{target}:{text}'
            if key not in self._cache:
                try:
                    self._cache[key] = from_mapping(cls, data, source)
                except ConfigError as exc:
                    raise self._error(exc, target, origins) from None
            return self._cache[key]

        src = self.base.sources
        car = make('vehicle', VehicleParams, raw['vehicle'], src['vehicle'])
        plant_vehicle = make('plant_vehicle', VehicleParams,
                             {**raw['vehicle'], **raw['plant_vehicle']}, src['vehicle'])
        plant_file = make('plant', PlantFile, raw['plant'], src['plant'])
        tire = make('tire', TireFile, raw['tire'], src['tire'])
        try:
            plant = make_plant_params(plant_file, plant_vehicle, tire)
        except ValueError as exc:
            raise ConfigError(self.source, ', '.join(sorted(
                {o for t in ('plant', 'plant_vehicle', 'vehicle', 'tire')
                 for o in origins.get(t, {}).values()})) or 'base', str(exc)) from None
        scenario = make('scenario', Scenario, raw['scenario'], src['scenario'])
        mpc = make('mpc', MpcParams, raw['mpc'], src['mpc'])
        allocator = make('allocator', AllocatorParams, raw['allocator'], src['allocator'])
        return Inputs(scenario, plant, car, mpc, allocator)

    def _error(self, exc: ConfigError, target: str,
               origins: dict[str, dict[str, str]]) -> ConfigError:
        """``exc`` of a base file restated for the spec: the key of the spec that caused it."""
        own = origins.get(target, {})
        if target == 'plant_vehicle':
            own = {**origins.get('vehicle', {}), **own}
        if target == 'tire':
            own = {f'{axle}.{k}': v for k, v in own.items()
                   for axle in ('scaling_front', 'scaling_rear')}
        if exc.key in own:
            origin = own[exc.key]
            message = exc.message if origin.endswith(exc.key) else f'{exc.key} {exc.message}'
            return ConfigError(self.source, origin, message)
        keys = ', '.join(sorted(set(own.values()))) or 'base'
        inner = f'{exc.key}: {exc.message}' if exc.key else exc.message
        return ConfigError(self.source, keys, f'{inner} (in {exc.source})')


# -- cases ---------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Case:
    """One closed-loop run of a sweep: what is driven and with which truth.

    ``values``: the keys the spec set and the values they took (the grid point, the speed of
    the envelope search, the sampled perturbations); ``sample``: the Monte-Carlo sample (-1:
    nominal); ``group``: the envelope group (everything but the speed); ``case_id``: a hash of
    base, configuration and values, the case's directory name.
    """

    case_id: str
    config: str
    values: tuple[tuple[str, Any], ...]
    sample: int
    phase: str
    inputs: Inputs
    point: tuple[Assignment, ...] = ()   # the grid point's assignments (for the next speeds)

    @property
    def params(self) -> dict[str, Any]:
        """The case's keys and values, speed and friction always included."""
        s = self.inputs.scenario
        return {SPEED_KEY: s.speed_kmh, 'mu': s.mu, 'mu_estimate': s.controller_mu,
                **dict(self.values)}

    @property
    def group(self) -> tuple:
        """The envelope group: configuration, sample and every value but the speed."""
        return (self.config, self.sample,
                tuple((k, v) for k, v in self.values if k != SPEED_KEY and k not in
                      self.perturbed_keys))

    @property
    def perturbed_keys(self) -> tuple[str, ...]:
        return tuple(k for k, _ in self.values if k.startswith('~'))


def case_id(base: str, config: str, values: Mapping[str, Any], sample: int) -> str:
    """Content hash of a case: equal cases of two phases or two runs are one directory."""
    text = json.dumps({'base': base, 'config': config, 'values': values, 'sample': sample},
                      sort_keys=True, default=repr)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


@dataclass(frozen=True)
class Sweep:
    """A loaded spec: the spec, where it came from and the builder of its cases."""

    spec: SweepSpec
    path: Path
    text: str
    builder: Builder

    @property
    def base_name(self) -> str:
        return str(self.builder.base.scenario.get('name', self.spec.base))

    def grid_points(self) -> list[tuple[Assignment, ...]]:
        """Every combination of the grid's axes, in the spec's order (last axis fastest)."""
        axes = []
        for key, spec in self.spec.grid.items():
            origin = f'grid.{key}'
            if isinstance(spec, dict):
                axes.append([Assignment(key, origin, factor=float(f)) for f in spec['factor']])
            else:
                axes.append([Assignment(key, origin, value=v) for v in spec])
        points: list[tuple[Assignment, ...]] = [()]
        for axis in axes:
            points = [(*p, a) for p in points for a in axis]
        return points

    def draws(self, sample: int) -> tuple[Assignment, ...]:
        """The perturbations of Monte-Carlo sample ``sample`` (-1: none)."""
        mc = self.spec.monte_carlo
        if sample < 0:
            return ()
        rng = np.random.default_rng([mc.seed, sample])
        out = []
        for key in sorted(mc.perturb):
            p = mc.perturb[key]
            lb, ub = p.factor if p.factor is not None else p.value
            x = float(rng.uniform(lb, ub))
            origin = f'monte_carlo.perturb.{key}'
            out.append(Assignment(key, origin, factor=x) if p.factor is not None
                       else Assignment(key, origin, value=x))
        return tuple(out)

    def samples(self) -> list[int]:
        n = self.spec.monte_carlo.samples
        return list(range(n)) if n else [-1]

    def make_case(self, config: str, point: tuple[Assignment, ...], sample: int,
                  phase: str, speed_kmh: float | None = None,
                  speed_origin: str = 'envelope.speed_kmh') -> Case:
        """Build and check one case (raises ConfigError naming the spec key)."""
        assignments = list(point)
        if speed_kmh is not None:
            assignments.insert(0, Assignment(SPEED_KEY, speed_origin, value=float(speed_kmh)))
        draws = self.draws(sample)
        inputs, values = self.builder.build([*assignments, *draws])
        shown = {a.key: values[a.key] for a in assignments}
        shown.update({f'~{a.key}': values[a.key] for a in draws})
        items = tuple(shown.items())
        return Case(case_id(self.base_name, config, shown, sample), config, items, sample,
                    phase, inputs, tuple(point))

    def first_cases(self) -> list[Case]:
        """The cases of the first phase: the grid (with the coarse envelope speeds)."""
        env = self.spec.envelope
        speeds = env.coarse() if env is not None else [None]
        phase = 'coarse' if env is not None else 'grid'
        return [self.make_case(c, p, s, phase, v) for p in self.grid_points()
                for v in speeds for s in self.samples() for c in self.spec.configs]


def sweep_dir() -> Path:
    """Directory of the shipped sweep specs."""
    return Path(str(resources.files('arc_tvc_sim') / 'data' / 'sweeps'))


def spec_file(name_or_path: str | Path) -> Path:
    """A shipped spec by name, or any spec file by path (ConfigError for an unknown name)."""
    path = Path(name_or_path)
    if path.suffix or path.exists():
        return path
    shipped = sweep_dir() / f'{name_or_path}.yaml'
    if not shipped.is_file():
        known = ', '.join(sorted(p.stem for p in sweep_dir().glob('*.yaml')))
        raise ConfigError(str(name_or_path), '<spec>', f'unknown sweep spec (shipped: {known})')
    return shipped


def _check_grid(grid: dict[str, Any], source: str) -> None:
    for key, spec in grid.items():
        origin = f'grid.{key}'
        try:
            key_target(key)
        except ValueError as exc:
            raise ConfigError(source, origin, str(exc)) from None
        if isinstance(spec, dict):
            factors = spec.get('factor')
            if set(spec) != {'factor'} or not isinstance(factors, list) or not factors or any(
                    isinstance(f, bool) or not isinstance(f, (int, float))
                    or not math.isfinite(f) or f <= 0.0 for f in factors):
                raise ConfigError(source, origin, 'expected a list of values or {factor: '
                                  '[positive numbers]}')
        elif not isinstance(spec, list) or not spec or any(
                isinstance(v, (dict, list)) or v is None for v in spec):
            raise ConfigError(source, origin,
                              f'expected a non-empty list of values, got {spec!r:.60}')
        elif len({json.dumps(v) for v in spec}) != len(spec):
            raise ConfigError(source, origin, 'must not repeat a value')


def load_spec(path: str | Path) -> Sweep:
    """Read a sweep spec strictly and check every case of its first phase.

    The envelope search's lowest speed (``min_speed_kmh``) is checked too, so no later phase
    can meet a value the spec did not allow. Raises ConfigError (one line: file, key, what was
    expected).
    """
    path = Path(path)
    data = read_yaml(path)
    source = str(path)
    spec = from_mapping(SweepSpec, data, source)
    if spec.name != path.stem:
        raise ConfigError(source, 'name', f'must match the file name ({path.stem!r})')
    for key in spec.monte_carlo.perturb:
        try:
            key_target(key)
        except ValueError as exc:
            raise ConfigError(source, f'monte_carlo.perturb.{key}', str(exc)) from None
        if key in spec.grid or key == SPEED_KEY:
            raise ConfigError(source, f'monte_carlo.perturb.{key}',
                              'is a grid axis or the envelope speed: perturb another key')
    _check_grid(spec.grid, source)
    try:
        base = read_base(spec.base, path.parent)
    except ConfigError as exc:
        raise ConfigError(source, 'base', str(exc)) from None
    builder = Builder(base, source, spec.keep_distance)
    sweep = Sweep(spec, path, path.read_text(encoding='utf-8'), builder)
    cases = sweep.first_cases()
    env = spec.envelope
    if env is not None:
        for point in sweep.grid_points():
            sweep.make_case(spec.configs[0], point, sweep.samples()[0], 'check',
                            env.min_speed_kmh, 'envelope.min_speed_kmh')
    _check_cases(cases, source)
    return sweep


def _check_cases(cases: list[Case], source: str) -> None:
    seen = set()
    for case in cases:
        s = case.inputs.scenario
        key = (s.path, s.faults)
        if key in seen:
            continue
        seen.add(key)
        try:
            check_scenario(s)
        except ConfigError as exc:
            raise ConfigError(source, 'base', str(exc)) from None
        except OSError as exc:
            raise ConfigError(source, 'base', f'path file: {exc}') from None


# -- the case function -------------------------------------------------------------------------

def _rss_mb() -> float:
    """Resident set size of this process [MB] (Linux /proc; NaN elsewhere)."""
    try:
        pages = int(Path('/proc/self/statm').read_text().split()[1])
    except (OSError, IndexError, ValueError):
        return float('nan')
    return pages * os.sysconf('SC_PAGE_SIZE') / 1e6


def run_case(case: Case) -> dict:
    """Run one case and return its KPIs, or its traceback if it raised: every backend calls it.

    Returns a dict with ``case_id``, ``status`` (``completed`` or ``crashed``), ``kpis`` (the
    keys of ``compute_kpis``; None when crashed), ``traceback`` ('' when completed),
    ``wall_time_s``, ``cpu_time_s`` (this process's CPU time of the case: below the wall time
    when other processes share the cores) and ``worker`` (host, pid, RSS now and peak [MB]
    after the run).
    """
    start, cpu_start = time.perf_counter(), time.process_time()
    kpis, trace = None, ''
    try:
        i = case.inputs
        check_config(case.config)
        stack = build_stack(i.scenario, case.config, plant_params=i.plant, mpc_params=i.mpc,
                            allocator_params=i.allocator,
                            controller_vehicle=i.controller_vehicle)
        result = run_closed_loop(i.scenario, case.config, stack=stack)
        kpis = compute_kpis(result.log, i.scenario, case.config, result.path,
                            i.scenario.vehicle(i.controller_vehicle))
        kpis.pop('git_revision')   # the sweep's: its workers may run a shipped copy
    except Exception:  # noqa: BLE001 - a crashed case is a result of the sweep
        trace = traceback.format_exc()
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1e3
    return {'case_id': case.case_id, 'status': 'crashed' if trace else 'completed',
            'kpis': kpis, 'traceback': trace, 'wall_time_s': time.perf_counter() - start,
            'cpu_time_s': time.process_time() - cpu_start,
            'worker': {'host': socket.gethostname(), 'pid': os.getpid(), 'rss_mb': _rss_mb(),
                       'peak_rss_mb': peak}}


# -- the envelope search -----------------------------------------------------------------------

def _brackets(tested: dict[float, bool]) -> dict[str, tuple[float | None, float | None]]:
    """The two boundaries of one group's pass/fail results by speed.

    ``highest``: (highest passing speed, the lowest failing speed above it; None if it passed
    at the top); ``contiguous``: (the highest speed up to which every tested speed passed, the
    failing speed above it), (None, lowest) when the lowest speed fails. Equal when the
    results are monotonic in speed.
    """
    speeds = sorted(tested)
    passed = [v for v in speeds if tested[v]]
    failed = [v for v in speeds if not tested[v]]
    if passed:
        top = passed[-1]
        above = [v for v in failed if v > top]
        highest = (top, above[0] if above else None)
    else:
        highest = (None, speeds[0] if speeds else None)
    if failed:
        first = failed[0]
        below = [v for v in passed if v < first]
        contiguous = (below[-1] if below else None, first)
    else:
        contiguous = (speeds[-1] if speeds else None, None)
    return {'highest': highest, 'contiguous': contiguous}


def _midpoint(lo: float, hi: float, resolution: float) -> float:
    steps = math.floor((hi - lo) / resolution / 2.0 + 1e-9)
    return round(lo + max(1, steps) * resolution, 6)


def next_speeds(search: EnvelopeSearch, outcomes: Mapping[tuple, Mapping[float, dict]],
                configs: tuple[str, ...]) -> tuple[str, dict[tuple, list[float]]]:
    """The speeds the envelope search runs next, per group (empty when it is done).

    Parameters
    ----------
    search : EnvelopeSearch
        The spec's envelope.
    outcomes : mapping
        Per group (:attr:`Case.group`), per tested speed, the verdict (``stable``,
        ``course_passed``; a crashed case fails both).
    configs : tuple of str
        The sweep's configurations: the grid is extended downwards until all of them pass.

    Returns
    -------
    phase : str
        ``'extend'`` or ``'bisect'``.
    speeds : dict
        Group -> speeds [km/h] to run. First the downward extension, for every point where a
        configuration fails at the lowest speed; once there is none, the midpoints of every
        bracket of either criterion wider than ``resolution_kmh``. Empty when done.
    """
    extend: dict[tuple, list[float]] = {}
    points: dict[tuple, list[tuple]] = {}
    for group in outcomes:
        points.setdefault(group[1:], []).append(group)
    for groups in points.values():
        lowest = min(min(outcomes[g]) for g in groups)
        if lowest <= search.min_speed_kmh + 1e-9:
            continue
        at = [outcomes[g].get(lowest) for g in groups]
        complete = len(groups) == len(configs) and all(a is not None for a in at)
        if complete and all(a['stable'] and a['course_passed'] for a in at):
            continue
        lower = round(max(search.min_speed_kmh, lowest - search.step_kmh), 6)
        for g in groups:
            extend[g] = [lower]
    if extend:
        return 'extend', extend
    out: dict[tuple, list[float]] = {}
    for group, tested in outcomes.items():
        wanted = set()
        for criterion in CRITERIA:
            flags = {v: bool(r[criterion]) for v, r in tested.items()}
            for lo, hi in _brackets(flags).values():
                if lo is not None and hi is not None and hi - lo > search.resolution_kmh + 1e-9:
                    wanted.add(_midpoint(lo, hi, search.resolution_kmh))
        wanted -= set(tested)
        if wanted:
            out[group] = sorted(wanted)
    return 'bisect', out


def boundaries(outcomes: Mapping[tuple, Mapping[float, dict]]) -> list[dict]:
    """The envelope of every group and criterion, from the outcomes of a finished search.

    One dict per (group, criterion): ``group``, ``criterion``; ``v_max`` / ``v_max_fail``: the
    highest passing speed and the failing speed above it (None: passed at the top / never
    passed); ``v_contiguous`` / ``v_contiguous_fail``: every tested speed up to it passed;
    ``monotonic``: the two agree; ``pattern``: P/F/C (crashed) per tested speed, ascending;
    ``speeds``: the tested speeds.
    """
    rows = []
    for group, tested in outcomes.items():
        speeds = sorted(tested)
        for criterion in CRITERIA:
            flags = {v: bool(tested[v][criterion]) for v in speeds}
            b = _brackets(flags)
            pattern = ''.join('C' if tested[v].get('crashed') else ('P' if flags[v] else 'F')
                              for v in speeds)
            rows.append({'group': group, 'criterion': criterion,
                         'v_max': b['highest'][0], 'v_max_fail': b['highest'][1],
                         'v_contiguous': b['contiguous'][0],
                         'v_contiguous_fail': b['contiguous'][1],
                         'monotonic': b['highest'] == b['contiguous'],
                         'pattern': pattern, 'speeds': speeds})
    return rows


# -- results ---------------------------------------------------------------------------------

KPI_COLUMNS = ('e_y_rms_m', 'e_y_max_m', 'e_psi_rms_rad', 'e_psi_max_rad', 'a_y_max_g',
               'beta_max_deg', 'beta_run_max_deg', 'beta_bound_deg', 'delta_f_max_deg',
               'control_effort', 'spin_out', 'cones_hit', 'gates_passed', 'finite',
               'sideslip_slack_active_pct', 'duration_s')
"""The scalar KPIs of a case in the results table (all of them are in its kpis.json)."""
TIMING_COLUMNS = ('wall_time_s', 'cpu_time_s', 'worker_host', 'worker_pid', 'worker_rss_mb',
                  'worker_peak_rss_mb', 'mpc_mean_ms', 'allocator_mean_ms')
"""Columns that depend on the machine and the moment, not on the case: every other column of
two runs of one sweep on any backends is equal."""


def result_row(case: Case, result: dict, criteria: Criteria) -> dict:
    """One row of the results table: parameters, KPIs, verdict, failure reason, timing."""
    row: dict[str, Any] = {'case_id': case.case_id, 'status': result['status'],
                           'phase': case.phase, 'config': case.config, 'sample': case.sample}
    row.update(case.params)
    k = result['kpis']
    if k is None:
        row.update({c: None for c in KPI_COLUMNS})
        row.update({'solver_failures_mpc': None, 'solver_failures_allocator': None,
                    'stable': False, 'course_passed': False, 'passed': False,
                    'reason': 'crashed', 'reasons': 'crashed',
                    'mpc_mean_ms': None, 'allocator_mean_ms': None})
    else:
        v = verdict(k, sideslip_bound_deg=criteria.sideslip_bound_deg,
                    max_cones=criteria.max_cones,
                    solver_fallback_fails=criteria.solver_fallback_fails)
        row.update({c: k[c] for c in KPI_COLUMNS})
        row.update({'solver_failures_mpc': k['solver_failures']['mpc'],
                    'solver_failures_allocator': k['solver_failures']['allocator'],
                    'stable': v['stable'], 'course_passed': v['course_passed'],
                    'passed': v['passed'], 'reason': v['reason'],
                    'reasons': ';'.join(v['reasons']),
                    'mpc_mean_ms': k['exec_time']['mpc']['mean_ms'],
                    'allocator_mean_ms': k['exec_time']['allocator']['mean_ms']})
    w = result['worker']
    # .get: a case finished before the CPU time was recorded has none
    row.update({'wall_time_s': result['wall_time_s'],
                'cpu_time_s': result.get('cpu_time_s', float('nan')),
                'worker_host': w['host'],
                'worker_pid': w['pid'], 'worker_rss_mb': w['rss_mb'],
                'worker_peak_rss_mb': w['peak_rss_mb']})
    return row


def outcomes_of(cases: Iterable[Case], rows: Mapping[str, dict]) -> dict[tuple, dict]:
    """Per envelope group, per speed: the verdict of every finished case."""
    out: dict[tuple, dict] = {}
    for case in cases:
        row = rows.get(case.case_id)
        if row is None:
            continue
        out.setdefault(case.group, {})[case.inputs.scenario.speed_kmh] = {
            'stable': row['stable'], 'course_passed': row['course_passed'],
            'crashed': row['status'] == 'crashed'}
    return out
