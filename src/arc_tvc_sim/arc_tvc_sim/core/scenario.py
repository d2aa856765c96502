"""Scenario files: what is driven, how fast, on what road, at which rates.

A scenario (YAML, one per file under ``arc_tvc_sim/data/scenarios/``) names speed, friction,
the controllers' friction estimate, path, duration, rates, initial state, actuator limits and
optionally faults (a motor failure, a stuck camber actuator, a friction step or a
split-friction section: docs/faults.md) and an environment (road grade and bank along ground
X, a wind: docs/plant.md); the actuator configuration is chosen separately. Loading is strict:
unknown keys, wrong types and inconsistent rates are rejected with a message naming the file
and the key.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Literal

from arc_tvc_core.config import ConfigError, from_mapping, read_yaml, require
from arc_tvc_core.faults import Faults, check_mu
from arc_tvc_core.limits import DURATION_MAX_S, STATE_RANGES
from arc_tvc_core.schedule import Rates
from arc_tvc_core.vehicle import VehicleParams
from arc_tvc_plant.core.environment import Environment


@dataclass(frozen=True)
class PathSpec:
    """Reference path: the ISO 3888-1 DLC of eqs. 30-31, or a polyline file (x, y[, v])."""

    type: Literal['dlc', 'polyline'] = 'dlc'   # dlc: eqs. 30-31; polyline: a CSV file
    file: str = ''                  # polyline: CSV with a header row and columns x, y[, v]

    def validate(self) -> None:
        require(self.type != 'polyline' or bool(self.file), 'file',
                'a polyline path needs a CSV file with columns x, y[, v]')


@dataclass(frozen=True)
class Initial:
    """Initial pose [m, m, rad]; the vehicle starts straight at the scenario speed.

    Within the plausible ranges of a measured state (``arc_tvc_core.limits.STATE_RANGES``):
    the controllers would reject the states of a car started beyond them.
    """

    x: float = 0.0                  # m, CG position in map
    y: float = 0.0                  # m
    psi: float = 0.0                # rad, heading

    def validate(self) -> None:
        for name in ('x', 'y', 'psi'):
            bound, unit = STATE_RANGES[name]
            require(abs(getattr(self, name)) <= bound, name, f'must be within +-{bound:g} {unit}')


@dataclass(frozen=True)
class Limits:
    """Actuator limits overriding the vehicle file (rad, rad/s); omitted = vehicle default."""

    delta_max: float | None = None        # rad, front road-wheel angle (null: vehicle file)
    delta_rate_max: float | None = None   # rad/s, front road-wheel rate
    gamma_max: float | None = None        # rad, rear camber angle
    gamma_rate_max: float | None = None   # rad/s, rear camber rate

    def validate(self) -> None:
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            require(value is None or value > 0.0, f.name, 'must be positive')


@dataclass(frozen=True)
class Scenario:
    """One driving scenario; see the module docstring."""

    name: str                       # the file's name without .yaml
    speed_kmh: float                # km/h, initial and reference speed, in (0, 250]
    mu: float                       # road friction [-], in [0.05, 1.5]
    duration: float                 # s, simulated time of the run
    description: str = ''           # one line for reports
    mu_estimate: float | None = None   # friction the controllers are told (null: mu)
    path: PathSpec = field(default_factory=PathSpec)
    rates: Rates = field(default_factory=Rates)
    initial: Initial = field(default_factory=Initial)
    limits: Limits = field(default_factory=Limits)
    kpi_window_x: tuple[float, float] = (50.0, 200.0)   # m, ground X range of the KPIs
    faults: Faults = field(default_factory=Faults)
    environment: Environment = field(default_factory=Environment)

    def validate(self) -> None:
        require(0.0 < self.speed_kmh <= 250.0, 'speed_kmh', 'must be in (0, 250] km/h')
        check_mu(self.mu, 'mu')
        if self.mu_estimate is not None:
            check_mu(self.mu_estimate, 'mu_estimate')
        require(0.0 < self.duration <= DURATION_MAX_S, 'duration',
                f'must be in (0, {DURATION_MAX_S:g}] s')
        lo, hi = self.kpi_window_x
        require(lo < hi, 'kpi_window_x', 'must be [x_start, x_end] with x_start < x_end')
        for i, failure in enumerate(self.faults.motor_failures):
            require(failure.t < self.duration, f'faults.motor_failures[{i}].t',
                    f'must be before the end of the run ({self.duration:g} s)')
        stuck = self.faults.camber_stuck
        require(stuck is None or stuck.t < self.duration, 'faults.camber_stuck.t',
                f'must be before the end of the run ({self.duration:g} s)')

    def nominal(self) -> Scenario:
        """The same scenario without its faults (the reference a fault run is compared with)."""
        return dataclasses.replace(self, faults=Faults())

    @property
    def speed(self) -> float:
        """Scenario speed [m/s]."""
        return self.speed_kmh / 3.6

    @property
    def controller_mu(self) -> float:
        """The friction estimate the controllers get [-]: ``mu_estimate``, default ``mu``.

        The default is the paper's assumption (the controllers know the road's friction); a
        wrong estimate is a study of its own. Friction changes of ``faults`` are never told.
        """
        return self.mu if self.mu_estimate is None else self.mu_estimate

    def vehicle(self, base: VehicleParams) -> VehicleParams:
        """``base`` with this scenario's actuator limit overrides applied."""
        overrides = {f.name: getattr(self.limits, f.name)
                     for f in dataclasses.fields(self.limits)
                     if getattr(self.limits, f.name) is not None}
        return dataclasses.replace(base, **overrides)


def scenario_dir() -> Path:
    """Directory of the shipped scenario files."""
    return Path(str(resources.files('arc_tvc_sim') / 'data' / 'scenarios'))


def scenario_names() -> list[str]:
    """Names of the shipped scenarios."""
    return sorted(p.stem for p in scenario_dir().glob('*.yaml'))


def load_scenario(name_or_path: str | Path) -> Scenario:
    """Load a shipped scenario by name, or any scenario file by path."""
    path = Path(name_or_path)
    if not path.suffix:
        path = scenario_dir() / f'{name_or_path}.yaml'
        if not path.is_file():
            raise ConfigError(str(name_or_path), '<scenario>',
                              f'unknown scenario (known: {", ".join(scenario_names())})')
    scenario = from_mapping(Scenario, read_yaml(path), str(path))
    if scenario.name != path.stem:
        raise ConfigError(str(path), 'name', f'must match the file name ({path.stem!r})')
    return scenario
