"""The plant node's ROS parameters and the plant core they build (docs/parameters.md)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from arc_tvc_core.config import require
from arc_tvc_core.faults import check_mu
from arc_tvc_core.limits import DURATION_MAX_S
from arc_tvc_plant.core.environment import Environment, environment_from_text
from arc_tvc_plant.core.params import load_plant_params
from arc_tvc_plant.core.plant import Plant, build_plant
from arc_tvc_plant.core.road import RoadFriction
from arc_tvc_ros.params import LoopParams, parse_faults
from arc_tvc_ros.params import describe as d


@dataclass(frozen=True)
class PlantNodeParams(LoopParams):
    """ROS parameters of the plant node (graph.py writes them from the scenario file)."""

    speed: float = d('initial (straight-running) speed [m/s]', 140.0 / 3.6)
    mu: float = d('road friction [-]', 0.85)
    mu_estimate: float = d('friction estimate published with the state [-] (a run: the '
                           "scenario's mu_estimate, default its mu)", 0.85)
    x0: float = d('initial x [m]', 0.0)
    y0: float = d('initial y [m]', 0.0)
    psi0: float = d('initial heading [rad]', 0.0)
    duration: float = d('run length [s] (0 = endless)', 6.5)
    plant_hz: float = d('integration rate [Hz]', 1000.0)
    plant_file: str = d('plant.yaml (empty: the shipped one)', '')
    tire_file: str = d('tire file (empty: the shipped one)', '')
    timeout: float = d('wall time [s] to wait for a command before failing (lockstep: for the '
                       "commands of every tick; realtime: for every input's first valid one "
                       'while the car is held)', 10.0)
    republish: float = d("lockstep: while waiting for a tick's commands, publish its state "
                         'again after this long [s, wall] (a node that joined late gets it; '
                         '0: never)', 1.0)
    exit_when_done: bool = d('exit at the end of the run (else spin until stopped)', True)
    fallback_hold: float = d('realtime: stale steer is held this long [s], then zeroed', 0.5)
    environment: str = d('road grade, bank and wind: YAML of the environment: mapping of a '
                         'scenario (docs/plant.md; empty: level road, still air)', '')
    split_line_x: tuple[float, ...] = d('split_mu: ground X of the split line, increasing [m]',
                                        ())
    split_line_y: tuple[float, ...] = d('split_mu: ground Y of the split line [m]', ())

    def validate(self) -> None:
        super().validate()
        self.road()
        self.environment_spec()
        require(self.speed > 0.0, 'speed', 'must be positive')
        check_mu(self.mu, 'mu')
        check_mu(self.mu_estimate, 'mu_estimate')
        require(0.0 <= self.duration <= DURATION_MAX_S, 'duration',
                f'must be in [0, {DURATION_MAX_S:g}] s (0: endless)')
        require(self.timeout > 0.0, 'timeout', 'must be positive')
        require(self.republish >= 0.0, 'republish', 'must not be negative')
        require(self.fallback_hold >= 0.0, 'fallback_hold', 'must not be negative')

    def road(self) -> RoadFriction | None:
        """The road friction map of ``faults`` (None: uniform ``mu``); ValueError if invalid."""
        faults = parse_faults(self.faults)
        if not faults.road_changes:
            return None
        line = (np.array(self.split_line_x), np.array(self.split_line_y)) if (
            faults.split_mu is not None and self.split_line_x) else (None, None)
        try:
            return RoadFriction(self.mu, faults, *line)
        except ValueError as exc:
            raise ValueError(f'split_line_x: {str(exc).partition(": ")[2]}') from exc

    def environment_spec(self) -> Environment:
        """The :class:`Environment` of ``environment``; ValueError naming the key if invalid."""
        return environment_from_text(self.environment)


def plant_of(p: PlantNodeParams) -> Plant:
    """The plant core of these parameters."""
    params = load_plant_params(p.plant_file or None, vehicle_path=p.vehicle_file or None,
                               tire_path=p.tire_file or None)
    return build_plant(params, 1.0 / p.plant_hz, p.mu, p.speed, (p.x0, p.y0, p.psi0),
                       parse_faults(p.faults), p.road(), p.environment_spec())
