"""Reports: Tables 2 and 3 beside the paper's values, and the figures 6-8 of the paper.

Works on logs of any backend (arc_tvc_sim.core.log format) and on their KPI dictionaries. For
runs with faults (docs/faults.md): what was injected, the fallbacks, rejected inputs and solver
failures, and the fault run against the nominal run of the same scenario and configuration.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import matplotlib

matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from arc_tvc_core.configs import CONFIG_LABELS, CONFIGS  # noqa: E402
from arc_tvc_core.vehicle import WHEELS, G  # noqa: E402
from arc_tvc_sim.core import gaps  # noqa: E402

# Paper Table 2 (140 km/h DLC, mu = 0.85), per configuration in CONFIGS order.
PAPER_TABLE2 = {
    'e_y_rms_m': (0.352, 0.328, 0.275, 0.239),
    'e_y_max_m': (0.946, 0.907, 0.853, 0.687),
    'e_psi_rms_rad': (0.038, 0.038, 0.055, 0.053),
    'e_psi_max_rad': (0.110, 0.107, 0.152, 0.147),
    'a_y_max_g': (0.679, 0.718, 0.758, 0.800),
    'beta_max_deg': (2.78, 3.00, 7.81, 7.18),
    'delta_f_max_deg': (1.85, 1.74, 1.32, 1.34),
    'control_effort': (4.1e-10, 137.6e-10, 56.1e-10, 652.9e-10),
}
# Paper Table 3 (MATLAB on the authors' hardware): mean and peak time per step [ms], % of step.
PAPER_TABLE3 = {
    'mean_ms': (4.3, 3.9, 6.4, 5.7), 'mean_pct_of_period': (15, 14, 23, 21),
    'max_ms': (16.8, 15.3, 28.9, 20.4), 'max_pct_of_period': (61, 56, 105, 74),
}
KPI_ROWS = [('e_y_rms_m', 'e_Y RMS [m]', '{:.3f}'), ('e_y_max_m', 'e_Y max [m]', '{:.3f}'),
            ('e_psi_rms_rad', 'e_psi RMS [rad]', '{:.3f}'),
            ('e_psi_max_rad', 'e_psi max [rad]', '{:.3f}'),
            ('a_y_max_g', 'a_y max [g]', '{:.3f}'), ('beta_max_deg', 'beta max [deg]', '{:.2f}'),
            ('delta_f_max_deg', 'delta_f max [deg]', '{:.2f}'),
            ('control_effort', 'CE eq. 32 [s]', '{:.4g}'),
            ('spin_out', 'spin-out', '{}'), ('cones_hit', 'cones hit', '{}')]
# Lower is better for these KPIs; improvement = (AFS - X) / AFS, as the paper's last column.
LOWER_IS_BETTER = {'e_y_rms_m', 'e_y_max_m', 'e_psi_rms_rad', 'e_psi_max_rad', 'beta_max_deg',
                   'delta_f_max_deg', 'control_effort', 'cones_hit'}


def improvement(kpi: str, base: float, value: float) -> float:
    """Relative improvement [%] of ``value`` against the AFS ``base`` (paper's sign)."""
    if not (math.isfinite(base) and base != 0.0):
        return float('nan')
    change = (value - base) / abs(base) * 100.0
    return -change if kpi in LOWER_IS_BETTER else change


def table2(kpis: dict[str, dict], with_paper: bool) -> str:
    """Markdown Table 2 for the configurations in ``kpis`` (keyed by config)."""
    configs = [c for c in CONFIGS if c in kpis]
    head = ['KPI'] + [CONFIG_LABELS[c] for c in configs]
    if 'afs' in kpis and 'afs_tvc_ac' in kpis:
        head.append('improvement full vs AFS')
    if with_paper:
        head += [f'paper {CONFIG_LABELS[c]}' for c in configs] + ['paper improvement']
    lines = ['| ' + ' | '.join(head) + ' |', '|' + ' --- |' * len(head)]
    for key, label, fmt in KPI_ROWS:
        row = [label] + [fmt.format(kpis[c][key]) for c in configs]
        if 'afs' in kpis and 'afs_tvc_ac' in kpis:
            base = kpis['afs'][key]
            if isinstance(base, bool) or not isinstance(base, (int, float)):
                row.append('-')
            else:
                row.append(f"{improvement(key, kpis['afs'][key], kpis['afs_tvc_ac'][key]):+.0f} %")
        if with_paper:
            paper = PAPER_TABLE2.get(key)
            if paper is None:
                row += ['no' if key == 'spin_out' else '-'] * len(configs) + ['-']
            else:
                row += [f'{paper[CONFIGS.index(c)]:.4g}' for c in configs]
                row.append(f'{improvement(key, paper[0], paper[3]):+.0f} %')
        lines.append('| ' + ' | '.join(row) + ' |')
    return '\n'.join(lines)


def table3(kpis: dict[str, dict], with_paper: bool) -> str:
    """Markdown Table 3: compute time per step of both levels (ours) and the paper's."""
    configs = [c for c in CONFIGS if c in kpis]
    head = ['level', 'figure'] + [CONFIG_LABELS[c] for c in configs]
    lines = ['| ' + ' | '.join(head) + ' |', '|' + ' --- |' * len(head)]
    for level in ('mpc', 'allocator'):
        for key, label, fmt in (('mean_ms', 'mean [ms]', '{:.3f}'),
                                ('p99_ms', 'p99 [ms]', '{:.3f}'),
                                ('max_ms', 'max [ms]', '{:.3f}'),
                                ('mean_pct_of_period', 'mean [% of period]', '{:.1f}'),
                                ('max_pct_of_period', 'max [% of period]', '{:.1f}')):
            lines.append('| ' + ' | '.join(
                [level, label] + [fmt.format(kpis[c]['exec_time'][level][key])
                                  for c in configs]) + ' |')
    if with_paper:
        for key, label in (('mean_ms', 'mean [ms]'), ('max_ms', 'max [ms]'),
                           ('mean_pct_of_period', 'mean [% of step]'),
                           ('max_pct_of_period', 'max [% of step]')):
            lines.append('| ' + ' | '.join(
                ['paper (MATLAB, other hardware)', label] +
                [f'{PAPER_TABLE3[key][CONFIGS.index(c)]:g}' for c in configs]) + ' |')
    return '\n'.join(lines)


def describe_fault(event: dict) -> str:
    """One line for an entry of the ``faults`` KPI."""
    when = 'never reached' if event['t_s'] is None else f"t = {event['t_s']:.2f} s"
    told = 'controllers told' if event['told_controllers'] else 'controllers not told'
    kind = event['type']
    if kind == 'motor_failure':
        what = f"{event['wheel'].upper()} in-wheel motor fails (zero torque)"
    elif kind == 'camber_stuck':
        angle = event['angle_rad']
        what = ('rear camber actuator stuck' if angle is None else
                f'rear camber actuator stuck at {math.degrees(angle):.3f} deg')
    elif kind == 'mu_step':
        what = f"mu step to {event['mu']:g} from x = {event['x_m']:g} m"
    else:
        lo, hi = event['x_m']
        what = (f"split mu {event['mu_left']:g} left / {event['mu_right']:g} right of the path "
                f'for x in [{lo:g}, {hi:g}] m')
        if event['t_end_s'] is not None:
            when += f" to {event['t_end_s']:.2f} s"
    return f'{what}: {when} ({told})'


def robustness_lines(kpis: dict[str, dict]) -> list[str]:
    """Markdown list: faults, fallbacks, rejected inputs, solver failures, what a bag lacks.

    What a recorded run's bag lacks: undecodable messages and data gaps (when there are any).
    """
    configs = [c for c in CONFIGS if c in kpis]
    first = kpis[configs[0]]
    lines = ['- Faults injected:' + (' none' if not first['faults'] else '')]
    lines += [f'  - {describe_fault(e)}' for e in first['faults']]
    for c in configs:
        k = kpis[c]
        fb = ', '.join(f"{level} {v['count']} x, {v['time_s']:.2f} s"
                       for level, v in k['fallbacks'].items())
        sf = ', '.join(f'{level} {n}' for level, n in k['solver_failures'].items())
        rejected = ('none' if not k['rejected_inputs'] else '; '.join(
            f'{node}: ' + ', '.join(f'{reason} {n}' for reason, n in reasons.items())
            for node, reasons in k['rejected_inputs'].items()))
        lines.append(f'- {CONFIG_LABELS[c]}: fallbacks {fb}; solver failures {sf}; rejected '
                     f'inputs {rejected}.')
        undecodable = k.get('undecodable_messages') or {}
        if undecodable:
            lines.append('  - undecodable messages skipped (no node used them): ' + ', '.join(
                f'{topic} {n}' for topic, n in undecodable.items()) + '.')
        lines += [f'  - data gap: {gaps.describe(topic, entry)}.'
                  for topic, entry in (k.get('data_gaps') or {}).items()]
    return lines


def nominal_table(fault: dict[str, dict], nominal: dict[str, dict]) -> str:
    """Markdown table: each KPI of the fault run, of the nominal run and the change, per config."""
    configs = [c for c in CONFIGS if c in fault and c in nominal]
    head = ['KPI'] + [f'{CONFIG_LABELS[c]} {run}' for c in configs
                      for run in ('fault', 'nominal', 'change')]
    lines = ['| ' + ' | '.join(head) + ' |', '|' + ' --- |' * len(head)]
    for key, label, fmt in KPI_ROWS:
        row = [label]
        for c in configs:
            a, b = fault[c][key], nominal[c][key]
            row += [fmt.format(a), fmt.format(b)]
            numeric = all(isinstance(v, (int, float)) and not isinstance(v, bool)
                          for v in (a, b))
            row.append(f'{(a - b) / abs(b) * 100.0:+.0f} %' if numeric and b else '-')
        lines.append('| ' + ' | '.join(row) + ' |')
    return '\n'.join(lines)


def figure_faults(fault: dict, nominal: dict, events: list[dict], out: Path,
                  label: str) -> Path:
    """Fault run (solid) against the nominal run (dashed).

    Panels: motor torques, yaw moment, camber, sideslip; dotted vertical lines at the fault
    times.
    """
    fig, axes = plt.subplots(4, 1, figsize=(9, 10), sharex=True)
    colors = plt.rcParams['axes.prop_cycle'].by_key()['color']
    for i, name in enumerate(WHEELS):
        axes[0].plot(fault['t'], fault['motor_torque'][:, i], color=colors[i],
                     label=f'{name.upper()} fault')
        axes[0].plot(nominal['t'], nominal['motor_torque'][:, i], '--', color=colors[i],
                     lw=0.8, label=f'{name.upper()} nominal')
    _style(axes[0], 'motor torque [N*m]')
    axes[1].plot(fault['t'], fault['delta_mz'], color=colors[0], label='demanded, fault')
    axes[1].plot(fault['t'], fault['mz_achieved'], color=colors[1], label='achieved, fault')
    axes[1].plot(nominal['t'], nominal['mz_achieved'], '--', color=colors[1], lw=0.8,
                 label='achieved, nominal')
    _style(axes[1], 'yaw moment [N*m]')
    for ax, key, ylabel in ((axes[2], 'gamma_r', 'rear camber gamma_r [deg]'),
                            (axes[3], 'beta', 'sideslip beta [deg]')):
        ax.plot(fault['t'], np.degrees(fault[key]), label='fault')
        ax.plot(nominal['t'], np.degrees(nominal[key]), '--', lw=0.8, label='nominal')
        _style(ax, ylabel)
    for event in events:
        for ax in axes:
            if event['t_s'] is not None:
                ax.axvline(event['t_s'], color='k', ls=':', lw=1.0)
    return _save_time_series(fig, axes, label, out, dict(fontsize=7, ncol=2))


def _save(fig, out: Path) -> Path:
    """Write ``fig`` to ``out`` (PNG) and free it."""
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def _save_time_series(fig, axes, label: str, out: Path, legend: dict) -> Path:
    """A column of time plots: a legend on each, time below the last, the title above."""
    for ax in axes:
        ax.legend(loc='upper right', **legend)
    axes[-1].set_xlabel('t [s]')
    axes[0].set_title(label)
    return _save(fig, out)


def _style(ax, ylabel: str) -> None:
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.3)


def figure_tracking(runs: dict, path, out: Path) -> Path:
    """Fig. 6: trajectories against the reference and lateral error, per configuration.

    ``runs`` maps a configuration (or any other label) to its log.
    """
    from arc_tvc_sim.core.kpis import path_errors

    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    ref = path.preview(path.s)
    ax1.plot(ref.x, ref.y, 'k--', lw=1.2, label='reference')
    for config, log in runs.items():
        ax1.plot(log['x'], log['y'], label=CONFIG_LABELS.get(config, config))
        e_y, _ = path_errors(path, log['x'], log['y'], log['psi'])
        ax2.plot(log['x'], e_y, label=CONFIG_LABELS.get(config, config))
    _style(ax1, 'Y [m]')
    _style(ax2, 'lateral error e_Y [m]')
    ax2.set_xlabel('X [m]')
    ax1.set_xlim(0.0, 250.0)
    ax1.legend(fontsize=8)
    return _save(fig, out)


def figure_states(runs: dict, out: Path) -> Path:
    """Fig. 7: beta, r, a_y, delta_f, gamma_r and wheel torques over time."""
    fig, axes = plt.subplots(3, 2, figsize=(10, 8), sharex=True)
    panels = [('beta', 'sideslip beta [deg]', np.degrees),
              ('r', 'yaw rate r [deg/s]', np.degrees),
              ('ay', 'a_y [g]', lambda v: v / G),
              ('delta_f', 'front steer delta_f [deg]', np.degrees),
              ('gamma_r', 'rear camber gamma_r [deg]', np.degrees)]
    for ax, (key, label, conv) in zip(axes.flat, panels):
        for config, log in runs.items():
            ax.plot(log['t'], conv(log[key]), label=CONFIG_LABELS[config])
        _style(ax, label)
    ax = axes.flat[5]
    for config, log in runs.items():
        tq = log['torque_cmd']
        ax.plot(log['t'], (tq[:, 1] + tq[:, 3]) - (tq[:, 0] + tq[:, 2]),
                label=CONFIG_LABELS[config])
    _style(ax, 'torque right - left [N*m]')
    axes.flat[0].legend(fontsize=8)
    for ax in axes[-1]:
        ax.set_xlabel('t [s]')
    return _save(fig, out)


def figure_allocator(log: dict, out: Path, label: str) -> Path:
    """Fig. 8: camber command vs actual, yaw moment demanded vs achieved, forces, modes."""
    fig, axes = plt.subplots(4, 1, figsize=(9, 9), sharex=True)
    t = log['t']
    axes[0].plot(t, np.degrees(log['delta_f']), label='delta_f actual')
    axes[0].plot(t, np.degrees(log['delta_f_cmd']), '--', label='delta_f command')
    _style(axes[0], 'steer [deg]')
    axes[1].plot(t, np.degrees(log['gamma_r_cmd']), '--', label='command')
    axes[1].plot(t, np.degrees(log['gamma_r']), label='actual')
    _style(axes[1], 'rear camber [deg]')
    axes[2].plot(t, log['delta_mz'], '--', label='demanded dMz')
    axes[2].plot(t, log['mz_achieved'], label='achieved')
    _style(axes[2], 'yaw moment [N*m]')
    for i, name in enumerate(('FL', 'FR', 'RL', 'RR')):
        axes[3].plot(t, log['fx_alloc'][:, i], label=f'F_x {name}')
    _style(axes[3], 'wheel force [N]')
    ax_mode = axes[3].twinx()
    ax_mode.step(t, log['mode'], 'k', where='post', lw=0.8, alpha=0.6)
    ax_mode.set_ylabel('mode')
    ax_mode.set_yticks([1, 2, 3])
    return _save_time_series(fig, axes, label, out, dict(fontsize=8))


def write_json(path: Path, data: dict) -> None:
    """Write ``data`` as indented JSON (NaN written as null)."""
    def clean(v):
        if isinstance(v, dict):
            return {k: clean(x) for k, x in v.items()}
        if isinstance(v, float) and not math.isfinite(v):
            return None
        return v
    path.write_text(json.dumps(clean(data), indent=2) + '\n')


def figure_commands(runs: dict, out: Path, title: str) -> Path:
    """Commands of runs against each other: steer, camber, wheel torques, torque difference.

    ``runs`` maps a label to its log (solid for the first, dashed for the second, ...).
    """
    fig, axes = plt.subplots(4, 1, figsize=(9, 10), sharex=True)
    colors = plt.rcParams['axes.prop_cycle'].by_key()['color']
    styles = ['-', '--', ':', '-.']
    for j, (label, log) in enumerate(runs.items()):
        ls = styles[j % len(styles)]
        t = log['t']
        axes[0].plot(t, np.degrees(log['delta_f_cmd']), ls, color=colors[0], label=label)
        axes[1].plot(t, np.degrees(log['gamma_r_cmd']), ls, color=colors[1], label=label)
        for i, name in enumerate(WHEELS):
            axes[2].plot(t, log['torque_cmd'][:, i], ls, color=colors[2 + i], lw=1.0,
                         label=f'{name.upper()} {label}')
        tq = log['torque_cmd']
        axes[3].plot(t, (tq[:, 1] + tq[:, 3]) - (tq[:, 0] + tq[:, 2]), ls, color=colors[6],
                     label=label)
    _style(axes[0], 'steer command [deg]')
    _style(axes[1], 'camber command [deg]')
    _style(axes[2], 'wheel torque command [N*m]')
    _style(axes[3], 'torque right - left [N*m]')
    for ax in axes:
        ax.legend(fontsize=7, loc='upper right', ncol=2)
    axes[-1].set_xlabel('t [s]')
    axes[0].set_title(title)
    return _save(fig, out)


def figure_convergence(history: list[dict], out: Path, title: str) -> Path:
    """Objective RMS per iteration of an optimization (one colour per knot level)."""
    fig, ax = plt.subplots(figsize=(8, 4))
    levels = sorted({h['level'] for h in history})
    x = np.arange(len(history))
    rms_ = np.array([h['objective_rms_m'] for h in history])
    lvl = np.array([h['level'] for h in history])
    for level in levels:
        keep = lvl == level
        label = ('start' if level == 0 else
                 f"level {level}: {history[int(np.argmax(keep))]['knot_spacing_m']:g} m knots")
        ax.plot(x[keep], rms_[keep], 'o-', ms=3, label=label)
    _style(ax, 'objective RMS [m]')
    ax.set_xlabel('iteration (all levels)')
    ax.set_title(title)
    ax.legend(fontsize=8)
    return _save(fig, out)
