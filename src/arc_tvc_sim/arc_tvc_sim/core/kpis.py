"""KPIs of a run (paper Tables 2 and 3, eq. 32) from its logged time series.

One module for every backend: the in-process harness and the bag reader both produce the log
format of :mod:`arc_tvc_sim.core.log`. Definitions (docs/reproduction.md):

- Path errors ``e_y``, ``e_psi`` are recomputed from the logged pose against the reference path,
  over the scenario's KPI window in x.
- ``a_y_max_g``, ``beta_max_deg``, ``delta_f_max_deg`` use the measured (actual) values.
- ``control_effort`` is eq. 32 integrated over the window with the *commands* held per tick (zero-
  order hold, so the rectangle rule is exact), normalized by delta_max, gamma_max and T_max of
  the vehicle file. The commands are the plant's input as it took them (the log's command
  columns: its truth).
- ``spin_out``: |beta| > 15 deg or |e_psi| > 45 deg at any time of the run.
- ``cones_hit``: ISO 3888-1 cones touched by the vehicle footprint; ``gates_passed``: gated
  sections (of 3) the footprint stayed inside (:mod:`.iso3888`); both None (null) on paths
  other than the DLC.
- ``faults``: what the scenario injected and when (:func:`fault_events`); ``fallbacks``: per
  controller, how often it entered its fallback and for how long (:func:`fallbacks`);
  ``rejected_inputs``: rejected input messages per node and reason, ``undecodable_messages``:
  recorded messages per topic that do not decode, ``data_gaps``: per topic, the stretches of
  recorded data missing (:mod:`.gaps`); all {} here (the in-process harness has no messages; a
  bag fills them, docs/faults.md).
"""

from __future__ import annotations

import math
import subprocess
from pathlib import Path

import numpy as np

from arc_tvc_core.path import ReferencePath
from arc_tvc_core.vehicle import G, VehicleParams
from arc_tvc_sim.core.iso3888 import Footprint, cones_hit, gates_passed
from arc_tvc_sim.core.scenario import Scenario

SPIN_BETA_DEG = 15.0
SPIN_HEADING_DEG = 45.0


def rms(x: np.ndarray) -> float:
    """Root mean square of a sample sequence."""
    x = np.asarray(x, dtype=float)
    return float(np.sqrt(np.mean(x ** 2))) if x.size else float('nan')


def abs_max(x: np.ndarray) -> float:
    """Largest magnitude of a sample sequence."""
    x = np.asarray(x, dtype=float)
    return float(np.max(np.abs(x))) if x.size else float('nan')


def path_errors(path: ReferencePath, x: np.ndarray, y: np.ndarray,
                psi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Lateral [m] and heading [rad] errors of poses against ``path``, shape (n,) each."""
    e_y = np.empty(len(x))
    e_psi = np.empty(len(x))
    hint = None
    for i in range(len(x)):
        p = path.project(float(x[i]), float(y[i]), float(psi[i]), hint=hint)
        e_y[i], e_psi[i], hint = p.e_y, p.e_psi, p.index
    return e_y, e_psi


def control_effort(delta: np.ndarray, gamma: np.ndarray, torque: np.ndarray, dt: float,
                   delta_max: float, gamma_max: float, T_max: float) -> float:
    """Eq. 32: integral of normalized squared inputs over the samples [s].

    Parameters
    ----------
    delta, gamma : ndarray, shape (n,)
        Front steer and rear camber commands [rad], held for ``dt`` each.
    torque : ndarray, shape (n, 4)
        Motor torque commands [N*m].
    dt : float
        Sample period [s].
    delta_max, gamma_max, T_max : float
        Normalization limits [rad, rad, N*m].
    """
    integrand = ((delta / delta_max) ** 2 + (gamma / gamma_max) ** 2
                 + 0.25 * np.sum((torque / T_max) ** 2, axis=1))
    return float(np.sum(integrand) * dt)


def exec_time(times: np.ndarray, period: float) -> dict[str, float]:
    """Mean, p99 and max compute time [ms] and as % of ``period`` [s] (NaN samples skipped)."""
    t = np.asarray(times, dtype=float)
    t = t[np.isfinite(t)]
    if not t.size:
        return {k: float('nan') for k in ('mean_ms', 'p99_ms', 'max_ms', 'mean_pct_of_period',
                                          'max_pct_of_period')}
    return {'mean_ms': float(t.mean() * 1e3), 'p99_ms': float(np.percentile(t, 99) * 1e3),
            'max_ms': float(t.max() * 1e3), 'mean_pct_of_period': float(t.mean() / period * 100),
            'max_pct_of_period': float(t.max() / period * 100)}


def _first_time(t: np.ndarray, reached: np.ndarray) -> float | None:
    """Time of the first tick where ``reached`` holds, or None."""
    idx = np.flatnonzero(reached)
    return float(t[idx[0]]) if idx.size else None


def fault_events(log: dict[str, np.ndarray], scenario: Scenario,
                 vehicle: VehicleParams) -> list[dict]:
    """What the scenario injected and when, one dict per event (the ``faults`` KPI).

    Keys: ``type``; ``t_s`` (actuator faults: the scheduled time; friction changes: the first
    tick at which the front axle reaches the change, None if never); ``told_controllers``
    (actuator faults are reported by the fault manager, friction changes are not); and per type
    ``wheel``, ``angle_rad`` (the held camber angle, measured at ``t_s``), ``x_m``, ``mu`` or
    ``mu_left``/``mu_right`` and ``t_end_s`` (rear axle past the split section).
    """
    faults = scenario.faults
    t = log['t']
    front = log['x'] + vehicle.a * np.cos(log['psi'])
    rear = log['x'] - vehicle.b * np.cos(log['psi'])
    out = [{'type': 'motor_failure', 'wheel': f.wheel, 't_s': f.t, 'told_controllers': True}
           for f in faults.motor_failures]
    if faults.camber_stuck is not None:
        t_f = faults.camber_stuck.t
        at = np.flatnonzero(t >= t_f - 1e-9)
        out.append({'type': 'camber_stuck', 't_s': t_f,
                    'angle_rad': float(log['gamma_r'][at[0]]) if at.size else None,
                    'told_controllers': True})
    if faults.mu_step is not None:
        step = faults.mu_step
        out.append({'type': 'mu_step', 'x_m': step.x, 'mu': step.mu,
                    't_s': _first_time(t, front >= step.x), 'told_controllers': False})
    if faults.split_mu is not None:
        split = faults.split_mu
        out.append({'type': 'split_mu', 'x_m': list(split.x), 'mu_left': split.mu_left,
                    'mu_right': split.mu_right, 't_s': _first_time(t, front >= split.x[0]),
                    't_end_s': _first_time(t, rear > split.x[1]), 'told_controllers': False})
    return out


def fallbacks(log: dict[str, np.ndarray], dt: float) -> dict[str, dict[str, float]]:
    """Per controller: how often it entered its fallback and for how long.

    ``count`` is the number of entries into the fallback, ``time_s`` the total time its
    fallback output was applied; ``dt`` is the tick [s]. The MPC's fallback is its shifted
    previous plan, the allocator's the equal split inside the bounds (docs/mpc.md,
    docs/allocator.md); both flags are held per tick in the log.
    """
    out = {}
    for level, column in (('mpc', 'mpc_fallback'), ('allocator', 'alloc_fallback')):
        flag = np.asarray(log[column], dtype=bool)
        entries = int(np.sum(flag[1:] & ~flag[:-1]) + (flag[0] if flag.size else 0))
        out[level] = {'count': entries, 'time_s': float(np.sum(flag) * dt)}
    return out


def git_revision(root: Path | None = None) -> str:
    """Short git revision of the source tree ('+dirty' when modified), or 'unknown'."""
    root = root or Path(__file__).resolve().parents[4]
    try:
        rev = subprocess.run(['git', 'rev-parse', '--short', 'HEAD'], cwd=root, text=True,
                             capture_output=True, check=True).stdout.strip()
        dirty = subprocess.run(['git', 'status', '--porcelain', '--untracked-files=no'],
                               cwd=root, text=True, capture_output=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return 'unknown'
    return rev + ('+dirty' if dirty.strip() else '')


def compute_kpis(log: dict[str, np.ndarray], scenario: Scenario, config: str,
                 path: ReferencePath, vehicle: VehicleParams,
                 footprint: Footprint | None = None) -> dict:
    """The KPI dictionary of one run (the keys of ``kpis.json``).

    Parameters
    ----------
    log : dict of ndarray
        Run log (arc_tvc_sim.core.log format), one row per tick.
    scenario, config
        What was driven, with which actuators.
    path : ReferencePath
        The reference path of the run.
    vehicle : VehicleParams
        Normalization limits of eq. 32 (delta_max, gamma_max, T_max).
    footprint : Footprint, optional
        Vehicle footprint for the cone check (default: the D-class sedan of docs).
    """
    dt = 1.0 / scenario.rates.allocator_hz
    e_y, e_psi = path_errors(path, log['x'], log['y'], log['psi'])
    lo, hi = scenario.kpi_window_x
    w = (log['x'] >= lo) & (log['x'] <= hi)
    footprint = footprint or Footprint()
    # The ISO 3888-1 course is laid along the DLC of eqs. 30-31; other paths have no cones.
    on_dlc = scenario.path.type == 'dlc'
    hits = cones_hit(log['x'], log['y'], log['psi'], footprint) if on_dlc else None
    spin = bool(np.any(np.abs(log['beta']) > math.radians(SPIN_BETA_DEG))
                or np.any(np.abs(e_psi) > math.radians(SPIN_HEADING_DEG)))
    finite = all(np.all(np.isfinite(log[k])) for k in ('x', 'y', 'psi', 'vx', 'vy', 'r'))
    return {
        'scenario': scenario.name,
        'config': config,
        'git_revision': git_revision(),
        'e_y_rms_m': rms(e_y[w]),
        'e_y_max_m': abs_max(e_y[w]),
        'e_psi_rms_rad': rms(e_psi[w]),
        'e_psi_max_rad': abs_max(e_psi[w]),
        'a_y_max_g': abs_max(log['ay'][w]) / G,
        'beta_max_deg': math.degrees(abs_max(log['beta'][w])),
        'delta_f_max_deg': math.degrees(abs_max(log['delta_f'][w])),
        'control_effort': control_effort(log['delta_f_cmd'][w], log['gamma_r_cmd'][w],
                                         log['torque_cmd'][w], dt, vehicle.delta_max,
                                         vehicle.gamma_max, vehicle.T_max),
        'control_effort_limits': {'delta_max_rad': vehicle.delta_max,
                                  'gamma_max_rad': vehicle.gamma_max,
                                  'T_max_Nm': vehicle.T_max},
        'spin_out': spin,
        'cones_hit': int(hits.sum()) if on_dlc else None,
        'gates_passed': (sum(gates_passed(log['x'], log['y'], log['psi'], footprint))
                         if on_dlc else None),
        'finite': bool(finite),
        'exec_time': {
            'mpc': exec_time(log['mpc_time'], 1.0 / scenario.rates.mpc_hz),
            'allocator': exec_time(log['alloc_time'], 1.0 / scenario.rates.allocator_hz),
        },
        'solver_failures': {'mpc': int(np.sum(log['mpc_fallback'] &
                                              np.isfinite(log['mpc_time']))),
                            'allocator': int(np.sum(log['alloc_fallback']))},
        'fallbacks': fallbacks(log, dt),
        'faults': fault_events(log, scenario, vehicle),
        'rejected_inputs': {},
        'undecodable_messages': {},
        'data_gaps': {},
        'sideslip_slack_active_pct': float(
            100.0 * np.mean(log['mpc_slack'][np.isfinite(log['mpc_time'])] > 1e-6)),
        'mode_share_pct': {str(m): float(100.0 * np.mean(log['mode'] == m)) for m in (1, 2, 3)},
        'duration_s': float(log['t'][-1] + dt) if len(log['t']) else 0.0,
    }


def merge_recorded(kpis: dict, recorded: dict) -> dict:
    """``kpis`` with what a recorded run's bag adds (``arc_tvc_sim.sil.recorded_kpis``).

    Its keys replace those of the log's KPIs, but for ``fallbacks``, which gets the watchdogs'
    episodes beside the controllers' own.
    """
    fallbacks = {**kpis.get('fallbacks', {}), **recorded.get('fallbacks', {})}
    return {**kpis, **recorded, 'fallbacks': fallbacks}
