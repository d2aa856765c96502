"""In-process benchmarks of every layer, each beside a baseline measured in the same run.

Used by ``scripts/bench`` (all figures, ``bench.json``) and by the per-layer scripts
``scripts/bench_plant``, ``scripts/bench_mpc`` and ``scripts/bench_allocator``. Every function
returns plain dicts of floats (times in ms) so the figures can be printed and stored alike.
Warm-up steps are excluded; callers take medians over repetitions.
"""

from __future__ import annotations

import dataclasses
import gc
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np
import osqp
import scipy.sparse as sp

from arc_tvc_allocator.core.allocator import Allocator, build_qp, force_rows
from arc_tvc_allocator.core.params import load_allocator_params
from arc_tvc_core.measurement import Measurement
from arc_tvc_core.path import dlc_lateral, dlc_path
from arc_tvc_core.vehicle import VehicleParams, load_vehicle
from arc_tvc_mpc.core.mpc import LinearMpc
from arc_tvc_mpc.core.params import MpcParams, load_mpc_params
from arc_tvc_plant.core import dynamics
from arc_tvc_plant.core.params import load_plant_params
from arc_tvc_plant.core.plant import Plant
from arc_tvc_sim.core.harness import build_stack, run_closed_loop
from arc_tvc_sim.core.scenario import load_scenario
from arc_tvc_tools.linear_sim import LinearBicycle


def stats_ms(seconds: np.ndarray | list[float]) -> dict[str, float]:
    """p50, p99, max and mean [ms] of step times given in seconds."""
    t = np.asarray(seconds, dtype=float) * 1e3
    return {'p50_ms': float(np.percentile(t, 50)), 'p99_ms': float(np.percentile(t, 99)),
            'max_ms': float(t.max()), 'mean_ms': float(t.mean()), 'n': int(t.size)}


# -- upper level -----------------------------------------------------------------------------

class RelinMpc(LinearMpc):
    """Re-linearizes at the measured speed at every step (no schedule; values of A pushed)."""

    def _relinearize_needed(self, u: float) -> bool:
        return True

    def _scheduled(self, u: float):
        return self._linearize(u)


class NaiveMpc(RelinMpc):
    """Rebuilds the whole QP and a fresh OSQP solver at every step (the naive baseline).

    Always OSQP (the first backend), whatever the shipped backend: the baseline stays
    the same when the tuned controller changes its solver.
    """

    def __init__(self, params: MpcParams, *args, **kwargs) -> None:
        super().__init__(dataclasses.replace(params, solver='osqp'), *args, **kwargs)

    def _push_matrices(self) -> None:
        self._solver = self._new_solver()
        self._cold_start()


def _mpc_params(horizon_factor: int = 1, solver: str | None = None) -> MpcParams:
    """Shipped MPC parameters, horizon and blocks scaled, optionally another QP backend."""
    params = load_mpc_params()
    if solver is not None:
        params = dataclasses.replace(params, solver=solver)
    if horizon_factor != 1:
        params = dataclasses.replace(params, Np=params.Np * horizon_factor,
                                     blocks=tuple(b * horizon_factor for b in params.blocks))
    return params


def mpc_step_times(config: str, variant: type[LinearMpc] = LinearMpc, horizon_factor: int = 1,
                   speed_kmh: float = 140.0, mu: float = 0.85, skip: int = 10,
                   length: float = 260.0, solver: str | None = None) -> dict[str, float]:
    """Per-step time of the MPC over a DLC, closed loop on its own linear model.

    At constant speed: the controller never re-linearizes (see :func:`closed_loop_step_times`
    for the loop with the plant, where it does).

    Parameters
    ----------
    config : str
        Actuator configuration.
    variant : type
        :class:`LinearMpc`, :class:`RelinMpc` or :class:`NaiveMpc`.
    horizon_factor : int
        Prediction horizon and move blocks scaled by this factor.
    speed_kmh, mu : float
        Manoeuvre speed [km/h] and road friction.
    skip : int
        First steps excluded from the statistics.
    length : float
        Distance driven [m].
    solver : str, optional
        QP backend ('osqp' or 'daqp'); default the shipped one.
    """
    params = _mpc_params(horizon_factor, solver)
    vehicle = load_vehicle()
    speed = speed_kmh / 3.6
    mpc = variant(params, vehicle, config, dlc_path(speed=speed))
    sim = LinearBicycle(vehicle, speed, x=-10.0, mu=mu)
    times, fallbacks = [], 0
    for _ in range(int(length / (speed * params.Ts))):
        res = mpc.step(sim.state())
        times.append(res.solve_time)
        fallbacks += res.fallback
        sim.advance(np.array([res.delta_f, res.gamma_r, res.delta_mz]), params.Ts)
    out = stats_ms(times[skip:])
    out['fallbacks'] = fallbacks
    out['period_ms'] = params.Ts * 1e3
    out['max_pct_of_period'] = out['max_ms'] / out['period_ms'] * 100.0
    return out


def closed_loop_step_times(config: str = 'afs_tvc_ac', scenario: str = 'dlc_140_dry',
                           solver: str | None = None, skip: int = 10) -> dict[str, dict]:
    """Per-step times of MPC and allocator in the in-process closed loop with the plant.

    The honest figure: the nonlinear plant slows down in the manoeuvre, so the MPC switches
    models on its speed grid (``relin_speed_tol``) and the QPs meet the states the plant
    produces. Wall
    times are the controllers' own ``solve_time`` as the harness logs them (mpc_time,
    alloc_time); beside them the thread CPU time of each ``step`` call, which a busy machine's
    preemption does not inflate. The first ``skip`` MPC steps (and the allocator ticks over
    them) are excluded.

    Returns
    -------
    dict
        ``mpc`` and ``allocator``: :func:`stats_ms` of the wall time (``mpc`` with
        ``fallbacks`` and ``schedule_misses``, the models linearized during the run);
        ``mpc_cpu``, ``allocator_cpu``: of the CPU time; ``mpc_qp``: of the wall time of the
        bare QP in each MPC step (the solver's update and solve of the same problem, the
        step's floor); ``loop``: wall time [s] and real-time factor of the run.
    """
    sc = load_scenario(scenario)
    stack = build_stack(sc, config, mpc_params=_mpc_params(solver=solver))
    cpu = {'mpc': [], 'allocator': []}
    for name, obj in (('mpc', stack.mpc), ('allocator', stack.allocator)):
        obj.step = _cpu_timed(obj.step, cpu[name])
    qp = _time_qp(stack.mpc)
    result = run_closed_loop(sc, config, stack=stack)
    log = result.log
    ran = np.flatnonzero(np.isfinite(log['mpc_time']))
    mpc = stats_ms(log['mpc_time'][ran[skip:]])
    mpc['fallbacks'] = int(np.sum(log['mpc_fallback'][ran]))
    mpc['schedule_misses'] = stack.mpc.schedule_misses
    mpc['period_ms'] = stack.mpc.params.Ts * 1e3
    mpc['max_pct_of_period'] = mpc['max_ms'] / mpc['period_ms'] * 100.0
    return {'mpc': mpc, 'allocator': stats_ms(log['alloc_time'][ran[skip]:]),
            'mpc_cpu': stats_ms(cpu['mpc'][skip:]), 'mpc_qp': stats_ms(qp[skip:]),
            'allocator_cpu': stats_ms(cpu['allocator'][ran[skip]:]),
            'loop': {'wall_s': result.wall_time, 'sim_s': sc.duration,
                     'real_time_factor': sc.duration / result.wall_time}}


def _time_qp(mpc) -> list[float]:
    """Wall time [s] of the QP solver's update and solve calls, summed per ``mpc.step``.

    Wraps the MPC's solver, and every solver it builds later (a reset builds a new one).
    """
    times: list[float] = []
    acc = [0.0]

    def timed(call):
        def wrapper(*args, **kwargs):
            t0 = time.perf_counter()
            out = call(*args, **kwargs)
            acc[0] += time.perf_counter() - t0
            return out
        return wrapper

    def wrap(solver):
        solver.update, solver.solve = timed(solver.update), timed(solver.solve)
        return solver

    make = mpc._new_solver
    mpc._new_solver = lambda: wrap(make())
    wrap(mpc._solver)
    step = mpc.step

    def stepped(*args, **kwargs):
        acc[0] = 0.0
        out = step(*args, **kwargs)
        times.append(acc[0])
        return out
    mpc.step = stepped
    return times


def _cpu_timed(step, times: list[float]):
    """``step`` wrapped to append its thread CPU time [s] to ``times`` on every call."""
    def timed(*args, **kwargs):
        t0 = time.thread_time()
        out = step(*args, **kwargs)
        times.append(time.thread_time() - t0)
        return out
    return timed


# -- lower level -----------------------------------------------------------------------------

ALLOC_DT = 0.01


def dlc_states(vehicle: VehicleParams, speed: float, mu: float, yaw_gain: float = 1.0,
               ) -> list[tuple[float, float, Measurement]]:
    """A repeatable allocator input sequence: (delta_mz, fx_demand, state) per 10 ms tick.

    Quasi-steady kinematics of a car on the DLC path at constant ``speed`` [m/s]: yaw rate
    V kappa, lateral acceleration V^2 kappa, steady sideslip and steer of the linear bicycle
    model (Table 1), a yaw-moment demand ``yaw_gain`` I_z r_dot and a drag-holding force demand.
    Not a simulation; the same sequence on every machine.
    """
    v = vehicle
    t = np.arange(0.0, 200.0 / speed, ALLOC_DT)
    X = speed * t
    Y, _ = dlc_lateral(X)
    dY = np.gradient(Y, X)
    kappa = np.gradient(dY, X) / (1.0 + dY ** 2) ** 1.5
    r = speed * kappa
    ay = speed ** 2 * kappa
    r_dot = np.gradient(r, t)
    beta = kappa * (v.b - v.m * v.a * speed ** 2 / (v.C_r * v.l))
    k_us = v.m / v.l * (v.b / v.C_f - v.a / v.C_r)
    delta = kappa * v.l + k_us * ay
    fx_demand = 0.5 * 1.2 * 0.62 * speed ** 2
    omega = np.full(4, speed / v.r_w)
    return [(yaw_gain * v.I_z * r_dot[k], fx_demand,
             Measurement(t=t[k], x=X[k], y=Y[k], psi=0.0, vx=speed * np.cos(beta[k]),
                         vy=speed * np.sin(beta[k]), r=r[k], ax=0.0, ay=ay[k], omega=omega,
                         delta_f=delta[k], gamma_r=0.0, mu_estimate=mu))
            for k in range(t.size)]


def allocator_sequence() -> list[tuple[float, float, Measurement]]:
    """The paper's two DLC cases: 140 km/h on mu 0.85 and 60 km/h on mu 0.5 (all modes occur)."""
    vehicle = load_vehicle()
    return (dlc_states(vehicle, 140.0 / 3.6, 0.85, 1.0)
            + dlc_states(vehicle, 60.0 / 3.6, 0.5, 3.0))


def allocator_step_times(repeats: int = 20, baseline: bool = False,
                         solver: str | None = None) -> dict[str, dict]:
    """Per-step time of the allocator per mode (and over all steps).

    With ``baseline`` each step builds the same QP and solves it with a new OSQP instance
    (setup + solve every step, no warm start): the rebuild-every-step baseline. ``solver``
    selects the allocator's QP backend ('daqp' or 'osqp'; default the shipped one).
    """
    vehicle = load_vehicle()
    params = load_allocator_params()
    if solver is not None:
        params = dataclasses.replace(params, solver=solver)
    allocator = Allocator(params, vehicle)
    sequence = allocator_sequence()
    times, modes = [], []
    gc.disable()
    try:
        for _ in range(repeats):
            for mz, fx, state in sequence:
                t0 = time.perf_counter()
                res = allocator.step(mz, fx, state)
                if baseline:
                    _solve_fresh(allocator, mz, fx, state, res)
                times.append(time.perf_counter() - t0)
                modes.append(res.mode)
    finally:
        gc.enable()
    times, modes = np.array(times), np.array(modes)
    out = {str(m): stats_ms(times[modes == m]) for m in (1, 2, 3) if np.any(modes == m)}
    out['all'] = stats_ms(times)
    return out


def _solve_fresh(allocator: Allocator, mz: float, fx: float, state: Measurement,
                 res) -> None:
    """The step's QP set up from scratch in a new OSQP solver (baseline work only)."""
    a_fx, a_mz = force_rows(state.delta_f, allocator.positions)
    P, q, A, lb, ub, _ = build_qp(fx, mz, a_fx, a_mz, res.fz, max(state.mu_estimate, 0.05),
                                  res.fx_bound, res.mode, res.stability_index, allocator.params,
                                  allocator.vehicle)
    solver = osqp.OSQP()
    solver.setup(sp.csc_matrix(np.triu(P)), q, sp.csc_matrix(A), lb, ub, verbose=False,
                 polishing=False)
    solver.solve(raise_error=False)


# -- plant and closed loop -------------------------------------------------------------------

def plant_cost(reps: int = 7) -> dict[str, float]:
    """Wall time per simulated second at 1 kHz [ms] (median of ``reps``) and real-time factor.

    ``step_ms``: the Plant.step loop as the SIL node drives it; ``full_ms``: with measure()
    and truth() every step; ``jit_ms``: the all-numba simulate() loop.
    """
    params = load_plant_params()
    plant = Plant(params, dt=1e-3)
    rng = np.random.default_rng(0)
    U = rng.uniform(-1.0, 1.0, (1000, 6)) * np.array([0.02, 0.02, 200, 200, 200, 200])
    P, TP = dynamics.pack_plant(params)
    mu = np.full(4, 0.85)
    env = np.zeros(dynamics.N_ENV)

    def loop_step() -> None:
        for u in U:
            plant.step(u)

    def loop_full() -> None:
        for u in U:
            plant.step(u)
            plant.measure()
            plant.truth()

    def loop_jit() -> None:
        dynamics.simulate(plant.state, U, P, TP, mu, env, 1e-3)

    out = {}
    for name, fn in (('step_ms', loop_step), ('full_ms', loop_full), ('jit_ms', loop_jit)):
        plant.reset(25.0)
        fn()   # warm-up (compilation, caches)
        times = []
        for _ in range(reps):
            plant.reset(25.0)
            t0 = time.perf_counter()
            fn()
            times.append(time.perf_counter() - t0)
        out[name] = statistics.median(times) * 1e3
    out['real_time_factor'] = 1e3 / out['step_ms']
    return out


_START = """
import time
t0 = time.perf_counter()
import numpy as np
from arc_tvc_plant.core.params import load_plant_params
from arc_tvc_plant.core.plant import Plant
p = Plant(load_plant_params())
p.reset(20.0)
p.step(np.zeros(6))
p.measure(); p.truth()
print(time.perf_counter() - t0)
"""


def plant_startup() -> dict[str, float]:
    """Start-up time [s] of a process using the plant: cold numba cache and warm cache."""
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache, PYTHONPATH=os.pathsep.join(sys.path))
        runs = [float(subprocess.run([sys.executable, '-c', _START], env=env, check=True,
                                     capture_output=True, text=True).stdout.strip())
                for _ in range(2)]
    return {'cold_s': runs[0], 'warm_s': runs[1]}


def closed_loop_rtf(scenario: str = 'dlc_140_dry', config: str = 'afs_tvc_ac',
                    reps: int = 3) -> dict[str, float]:
    """Real-time factor of the in-process closed loop (median of ``reps`` runs)."""
    sc = load_scenario(scenario)
    walls = [run_closed_loop(sc, config).wall_time for _ in range(reps)]
    wall = statistics.median(walls)
    return {'wall_s': wall, 'sim_s': sc.duration, 'real_time_factor': sc.duration / wall}
