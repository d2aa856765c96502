"""The time-series log of a closed-loop run: one row per lockstep tick.

The in-process harness and the bag reader both fill it with :func:`record_row` (the bag reader
from the messages, through the conversion layer), so the KPI and report code reads one format
whichever backend ran. Column names are the quantities' names everywhere (docs/interfaces.md).
The command columns ``delta_f_cmd``, ``gamma_r_cmd`` and ``torque_cmd`` are the plant's input
over the tick as the plant took it (its truth), never a message the plant may have rejected.
Columns (name: per-row shape, unit):
"""

from __future__ import annotations

import numpy as np

COLUMNS: dict[str, tuple[tuple[int, ...], str]] = {
    # measured (VehicleState)
    't': ((), 's'), 'x': ((), 'm'), 'y': ((), 'm'), 'psi': ((), 'rad'),
    'vx': ((), 'm/s'), 'vy': ((), 'm/s'), 'r': ((), 'rad/s'), 'beta': ((), 'rad'),
    'ax': ((), 'm/s^2'), 'ay': ((), 'm/s^2'), 'omega': ((4,), 'rad/s'),
    'delta_f': ((), 'rad'), 'gamma_r': ((), 'rad'), 'mu_estimate': ((), '-'),
    # the plant's input over the tick (PlantTruth: the commands it applied)
    'delta_f_cmd': ((), 'rad'), 'gamma_r_cmd': ((), 'rad'), 'torque_cmd': ((4,), 'N*m'),
    # upper level (held between MPC ticks)
    'delta_mz': ((), 'N*m'),
    'fx_demand': ((), 'N'), 'e_y_mpc': ((), 'm'), 'e_psi_mpc': ((), 'rad'),
    'mpc_slack': ((), 'rad'), 'mpc_fallback': ((), 'bool'),
    'mpc_time': ((), 's'),                 # NaN on ticks without an MPC step
    # lower level
    'fx_alloc': ((4,), 'N'), 'mode': ((), '-'),
    'stability_index': ((), '-'),
    'mz_achieved': ((), 'N*m'), 'saturated': ((4,), 'bool'), 'alloc_fallback': ((), 'bool'),
    'equality_relaxed': ((), 'bool'), 'alloc_time': ((), 's'),
    # plant truth (logging only)
    'fx': ((4,), 'N'), 'fy': ((4,), 'N'), 'mz': ((4,), 'N*m'), 'fz': ((4,), 'N'),
    'alpha': ((4,), 'rad'),
    'kappa': ((4,), '-'), 'camber': ((4,), 'rad'), 'roll': ((), 'rad'),
    'motor_torque': ((4,), 'N*m'),
}


def empty_log(n: int) -> dict[str, np.ndarray]:
    """Preallocated log of ``n`` rows (NaN-filled floats, False-filled flags)."""
    out = {}
    for name, (shape, unit) in COLUMNS.items():
        if unit == 'bool':
            out[name] = np.zeros((n, *shape), dtype=bool)
        else:
            out[name] = np.full((n, *shape), np.nan)
    return out


def truncate(log: dict[str, np.ndarray], n: int) -> dict[str, np.ndarray]:
    """The first ``n`` rows of every column."""
    return {k: v[:n] for k, v in log.items()}


MEASURED_COLUMNS = ('t', 'x', 'y', 'psi', 'vx', 'vy', 'r', 'ax', 'ay', 'delta_f', 'gamma_r',
             'mu_estimate')
TRUTH_COLUMNS = ('fx', 'fy', 'mz', 'fz', 'alpha', 'kappa', 'camber', 'roll')


def record_row(log: dict[str, np.ndarray], k: int, m, truth, upper, lower,
               mpc_ran: bool) -> None:
    """Write row ``k`` of a run into ``log``.

    Parameters
    ----------
    log : dict of ndarray
        The log (:func:`empty_log`).
    k : int
        Row (tick).
    m : arc_tvc_core.measurement.Measurement
        The measurement of the tick.
    truth : arc_tvc_core.measurement.PlantTruth
        The plant's truth at the same instant, with the input it takes over the tick
        (``delta_cmd``, ``gamma_cmd``, ``torque_cmd``: the command columns).
    upper : MpcResult or arc_tvc_ros.convert.UpperLevel
        The MPC step in force (held between MPC ticks): ``delta_mz``, ``fx_demand``, ``e_y``,
        ``e_psi``, ``slack``, ``fallback``, ``solve_time``.
    lower : AllocationResult or arc_tvc_ros.convert.LowerLevel
        The allocator step of the tick: ``fx``, ``mode``, ``stability_index``,
        ``mz_achieved``, ``saturated``, ``fallback``, ``equality_relaxed``, ``solve_time``.
    mpc_ran : bool
        Whether the MPC stepped at this tick (``mpc_time`` is NaN on the others).
    """
    record_plant(log, k, m, truth)
    log['delta_mz'][k] = upper.delta_mz
    log['fx_demand'][k] = upper.fx_demand
    log['e_y_mpc'][k] = upper.e_y
    log['e_psi_mpc'][k] = upper.e_psi
    log['mpc_slack'][k] = upper.slack
    log['mpc_fallback'][k] = upper.fallback
    if mpc_ran:
        log['mpc_time'][k] = upper.solve_time
    log['fx_alloc'][k] = lower.fx
    log['mode'][k] = lower.mode
    log['stability_index'][k] = lower.stability_index
    log['mz_achieved'][k] = lower.mz_achieved
    log['saturated'][k] = lower.saturated
    log['alloc_fallback'][k] = lower.fallback
    log['equality_relaxed'][k] = lower.equality_relaxed
    log['alloc_time'][k] = lower.solve_time


def record_plant(log: dict[str, np.ndarray], k: int, m, truth) -> None:
    """Write the plant's columns of row ``k``.

    The measurement, the truth and the commands it applies over the tick (the parameters of
    :func:`record_row`); the controllers' columns are left as they are.
    """
    for name in MEASURED_COLUMNS:
        log[name][k] = getattr(m, name)
    log['beta'][k] = m.beta
    log['omega'][k] = m.omega
    log['delta_f_cmd'][k] = truth.delta_cmd
    log['gamma_r_cmd'][k] = truth.gamma_cmd
    log['torque_cmd'][k] = truth.torque_cmd
    for name in TRUTH_COLUMNS:
        log[name][k] = getattr(truth, name)
    log['motor_torque'][k] = truth.torque
