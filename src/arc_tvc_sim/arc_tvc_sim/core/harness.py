"""In-process closed loop: plant core + MPC core + allocator core at their own rates.

The schedule is the one the ROS graph runs in lockstep (``arc_tvc_core.schedule``: docs/sil.md),
so the two can be compared number for number. One lockstep tick is one allocator period; at tick
k (t_k = k * T_alloc):

1. the plant is measured at t_k;
2. on MPC ticks the MPC steps on that measurement (its outputs are held);
3. the allocator steps on the same measurement with the held yaw-moment and force demand;
4. the plant integrates ``steps_per_tick`` steps with steer, camber and torques held.

A scenario's faults (docs/faults.md) act in the plant at their times; the controllers learn of
the actuator faults through a :class:`~arc_tvc_core.faults.FaultManager` (the MPC before
its step, the allocator on each tick) and get the scenario's friction estimate
(``Scenario.controller_mu``). Its environment (grade, bank, wind) acts in the plant only.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from arc_tvc_allocator.core.allocator import AllocationResult, Allocator
from arc_tvc_allocator.core.params import AllocatorParams, load_allocator_params
from arc_tvc_core.config import ConfigError
from arc_tvc_core.configs import GAMMA_R, check_config, torque_vectoring
from arc_tvc_core.faults import FaultManager
from arc_tvc_core.path import ReferencePath, dlc_path, read_path_csv
from arc_tvc_core.schedule import Schedule
from arc_tvc_mpc.core.mpc import LinearMpc, MpcResult
from arc_tvc_mpc.core.params import MpcParams, load_mpc_params
from arc_tvc_plant.core.params import PlantParams, load_plant_params
from arc_tvc_plant.core.plant import Plant, build_plant
from arc_tvc_plant.core.road import RoadFriction
from arc_tvc_sim.core.log import empty_log, record_row
from arc_tvc_sim.core.scenario import Scenario


@dataclass(frozen=True)
class Stack:
    """The objects of one closed loop, built from a scenario and a configuration."""

    scenario: Scenario
    config: str
    path: ReferencePath
    plant: Plant
    mpc: LinearMpc
    allocator: Allocator


@dataclass(frozen=True)
class RunResult:
    """A finished run: its log (arc_tvc_sim.core.log format) and wall time [s].

    ``recorded``: what a recorded run's bag adds to its KPIs (``arc_tvc_sim.sil.recorded_kpis``;
    empty in process).
    """

    scenario: Scenario
    config: str
    log: dict[str, np.ndarray]
    wall_time: float
    path: ReferencePath
    recorded: dict = dataclasses.field(default_factory=dict)


def reference_path(scenario: Scenario, base_dir: Path | None = None) -> ReferencePath:
    """The scenario's reference path with the scenario speed (or the file's speed column)."""
    if scenario.path.type == 'dlc':
        return dlc_path(speed=scenario.speed)
    file = Path(scenario.path.file)
    if not file.is_absolute() and base_dir is not None:
        file = base_dir / file
    return read_path_csv(file, scenario.speed)


def road_friction(scenario: Scenario, path: ReferencePath) -> RoadFriction:
    """The scenario's road: its ``mu``, mu step and split section (split line: the path)."""
    split = scenario.faults.split_mu
    if split is None:
        return RoadFriction(scenario.mu, scenario.faults)
    ref = path.preview(path.s)
    # The centreline over the section, with a margin so that its samples cover both ends.
    keep = (ref.x >= split.x[0] - 5.0) & (ref.x <= split.x[1] + 5.0)
    line_x, line_y = ref.x[keep], ref.y[keep]
    try:
        return RoadFriction(scenario.mu, scenario.faults, line_x, line_y)
    except ValueError as exc:
        raise ConfigError(scenario.name, 'faults.split_mu.x',
                          'the path must run forward in X over the section (the split line '
                          'is its centreline)') from exc


def check_scenario(scenario: Scenario) -> None:
    """Raise ConfigError if a run of ``scenario`` cannot be built (path file, split line).

    The commands call it after loading, so that they fail before anything runs.
    """
    road_friction(scenario, reference_path(scenario))


def build_stack(scenario: Scenario, config: str, *, plant_params: PlantParams | None = None,
                mpc_params: MpcParams | None = None,
                allocator_params: AllocatorParams | None = None) -> Stack:
    """Build plant, MPC and allocator for ``scenario`` and ``config`` (shipped defaults)."""
    check_config(config)
    plant_params = plant_params or load_plant_params()
    vehicle = scenario.vehicle(plant_params.vehicle)
    plant_params = dataclasses.replace(plant_params, vehicle=vehicle)
    mpc_params = dataclasses.replace(mpc_params or load_mpc_params(),
                                     Ts=1.0 / scenario.rates.mpc_hz)
    path = reference_path(scenario)
    init = scenario.initial
    plant = build_plant(plant_params, 1.0 / scenario.rates.plant_hz, scenario.mu, scenario.speed,
                        (init.x, init.y, init.psi), scenario.faults,
                        road_friction(scenario, path) if scenario.faults.road_changes else None,
                        scenario.environment)
    mpc = LinearMpc(mpc_params, vehicle, config, path)
    allocator = Allocator(allocator_params or load_allocator_params(), vehicle,
                          torque_vectoring=torque_vectoring(config))
    return Stack(scenario, config, path, plant, mpc, allocator)


def plant_input(cmd: MpcResult, alloc: AllocationResult) -> np.ndarray:
    """Plant input u (6,) = [delta_cmd, gamma_cmd, T_fl, T_fr, T_rl, T_rr]."""
    return np.array([cmd.delta_f, cmd.gamma_r, *alloc.torque])


def run_closed_loop(scenario: Scenario, config: str, *, stack: Stack | None = None,
                    progress: Callable[[float], None] | None = None) -> RunResult:
    """Run ``scenario`` with ``config`` to its end and return the log.

    Parameters
    ----------
    scenario, config
        What to drive and with which actuators.
    stack : Stack, optional
        Prebuilt objects (e.g. with tuned parameters); default :func:`build_stack`.
    progress : callable, optional
        Called with the completed fraction (0..1) about every 10 % of the run.
    """
    stack = stack or build_stack(scenario, config)
    rates = scenario.rates
    schedule = Schedule(rates)
    n_ticks = rates.n_ticks(scenario.duration)
    log = empty_log(n_ticks)
    plant, mpc, allocator = stack.plant, stack.mpc, stack.allocator
    faults = FaultManager(scenario.faults)
    mu_estimate = scenario.controller_mu
    cmd = None
    start = time.perf_counter()
    for k in range(n_ticks):
        m = plant.measure(mu_estimate)
        mpc_ran = schedule.mpc_tick(k)
        if mpc_ran:
            hold = faults.camber_hold(m.t, m.gamma_r)
            if hold is not None and GAMMA_R in mpc.channels:
                mpc.freeze_channel(GAMMA_R, hold)
            cmd = mpc.step(m)
        alloc = allocator.step(cmd.delta_mz, cmd.fx_demand, m,
                               failed=faults.failed_motors(m.t))
        u = plant_input(cmd, alloc)
        record_row(log, k, m, plant.truth(u), cmd, alloc, mpc_ran)
        for _ in range(rates.steps_per_tick):
            plant.step(u)
        if progress is not None and (k + 1) % max(1, n_ticks // 10) == 0:
            progress((k + 1) / n_ticks)
    return RunResult(scenario, config, log, time.perf_counter() - start, stack.path)
