"""Runs of scenarios x configurations with KPIs, figures and a report next to the paper's.

Used by ``scripts/simulate`` (one run) and ``scripts/compare`` (the four configurations). A
scenario with faults is also run without them (its nominal twin, ``OUT/<scenario>/nominal/``)
unless the caller opts out, and the report sets the two side by side (docs/faults.md).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from arc_tvc_core.configs import CONFIG_LABELS, CONFIGS
from arc_tvc_core.vehicle import G, load_vehicle
from arc_tvc_plant.core.params import load_plant_params, pack_plant
from arc_tvc_sim.core.harness import RunResult, reference_path, road_friction, run_closed_loop
from arc_tvc_sim.core.kpis import compute_kpis, merge_recorded
from arc_tvc_sim.core.optimal import reference
from arc_tvc_sim.core.report import (
    PAPER_TABLE2,
    figure_allocator,
    figure_faults,
    figure_states,
    figure_tracking,
    improvement,
    nominal_table,
    robustness_lines,
    table2,
    table3,
    write_json,
)
from arc_tvc_sim.core.scenario import Scenario

# Claims of the paper at 140 km/h dry (AFS+TVC+AC against AFS), in %.
PAPER_CLAIMS = {'e_y_rms_m': 32.0, 'e_y_max_m': 27.0, 'delta_f_max_deg': 27.0}


BACKEND_LABELS = {'inprocess': 'In-process closed loop',
                  'ros': 'ROS 2 graph in lockstep (separate processes over DDS)'}


def save_run(result: RunResult, out_dir: Path, backend: str = 'inprocess') -> dict:
    """Write ``kpis.json`` and ``log.npz`` of a run into ``out_dir``; return the KPIs."""
    out_dir.mkdir(parents=True, exist_ok=True)
    kpis = merge_recorded(compute_kpis(result.log, result.scenario, result.config, result.path,
                                       result.scenario.vehicle(load_vehicle())), result.recorded)
    kpis['backend'] = backend
    kpis['wall_time_s'] = result.wall_time
    write_json(out_dir / 'kpis.json', kpis)
    np.savez_compressed(out_dir / 'log.npz', **result.log)
    return kpis


def run_configs(scenario: Scenario, configs: tuple[str, ...], out_dir: Path,
                progress: Callable[[str], None] = print,
                backend: Callable[[Scenario, str, Path], RunResult] | None = None,
                backend_name: str = 'inprocess', label: str = '') -> tuple[dict, dict]:
    """Run ``scenario`` with each configuration; return (kpis, logs) keyed by config.

    ``backend(scenario, config, run_dir)`` runs one case (default: the in-process harness).
    Results go to ``out_dir/<scenario>/[<label>/]<config>/`` (label e.g. 'nominal').
    """
    kpis, logs = {}, {}
    tag = f'{scenario.name}{" " + label if label else ""}'
    for i, config in enumerate(configs):
        start = time.perf_counter()
        run_dir = out_dir / scenario.name / label / config
        if backend is None:
            result = run_closed_loop(scenario, config)
        else:
            result = backend(scenario, config, run_dir)
        kpis[config] = save_run(result, run_dir, backend_name)
        logs[config] = result.log
        k = kpis[config]
        progress(f'[{i + 1}/{len(configs)}] {tag} {CONFIG_LABELS[config]:<11} '
                 f'e_Y rms {k["e_y_rms_m"]:.3f} m, max {k["e_y_max_m"]:.3f} m, '
                 f'beta max {k["beta_max_deg"]:.2f} deg, spin-out {k["spin_out"]}, '
                 f'{time.perf_counter() - start:.2f} s')
    return kpis, logs


def _evidence(scenario: Scenario, kpis: dict, logs: dict) -> list[str]:
    """Physical figures that explain the results: saturation and camber authority."""
    vehicle = scenario.vehicle(load_vehicle())
    road = road_friction(scenario, reference_path(scenario))
    P = pack_plant(load_plant_params())[0]
    lines = []
    for config, log in logs.items():
        lo, hi = scenario.kpi_window_x
        w = (log['x'] >= lo) & (log['x'] <= hi)
        mu = road.along(log['x'][w], log['y'][w], log['psi'][w], P)
        util = np.hypot(log['fx'][w], log['fy'][w]) / (mu * log['fz'][w])
        front = np.max(util[:, :2]) if w.any() else float('nan')
        rear = np.max(util[:, 2:]) if w.any() else float('nan')
        sat = 100.0 * np.mean(np.any(log['saturated'][w], axis=1)) if w.any() else float('nan')
        lines.append(f'- {CONFIG_LABELS[config]}: peak friction use front {front:.2f}, rear '
                     f'{rear:.2f} (|F|/(mu F_z), plant truth, mu under each wheel); allocator '
                     f'saturation flag set on {sat:.0f} % of the window; mode shares I/II/III '
                     + '/'.join(f'{kpis[config]["mode_share_pct"][m]:.0f}' for m in '123')
                     + ' %.')
    kappa = np.max(np.abs(reference_path(scenario).preview(
        np.arange(0.0, 250.0, 0.1)).kappa))
    need = kappa * scenario.speed ** 2 / G
    lines.append(f'- The path itself asks for |a_y| up to v^2 kappa_max = {need:.2f} g at '
                 f'{scenario.speed_kmh:.0f} km/h (kappa_max = {kappa:.4f} 1/m), against a road '
                 f'limit of mu = {scenario.mu:.2f} g: '
                 + ('the reference cannot be followed exactly by any configuration.'
                    if need > scenario.mu else 'within the friction limit.'))
    thrust = vehicle.C_gamma * vehicle.gamma_max
    demand = vehicle.m * G * max(k['a_y_max_g'] for k in kpis.values())
    lines.append(f'- Camber authority: C_gamma * gamma_max = {vehicle.C_gamma:.0f} N/rad x '
                 f'{math.degrees(vehicle.gamma_max):.1f} deg = {thrust:.0f} N of rear lateral '
                 f'force, {100 * thrust / demand:.1f} % of the m a_y = {demand:.0f} N the '
                 'manoeuvre needs at its peak.')
    omega = scenario.speed / vehicle.r_w
    rpm = omega * 30 / math.pi
    lines.append(f'- Yaw moment authority below base speed: {vehicle.mz_max:.0f} N*m; at '
                 f'{scenario.speed_kmh:.0f} km/h the motors run '
                 + (f'above base speed ({rpm:.0f} rpm > {vehicle.omega_base_rpm:.0f} rpm) and '
                    f'give {vehicle.T_max * vehicle.omega_base / omega:.0f} N*m each'
                    if omega > vehicle.omega_base else
                    f'below base speed ({rpm:.0f} rpm <= {vehicle.omega_base_rpm:.0f} rpm) and '
                    f'give their full {vehicle.T_max:.0f} N*m each')
                 + '; the MPC plans with at most that and the moment the friction left by the '
                 'lateral force allows (arc_tvc_mpc.core.mpc.mz_bound; docs/reproduction.md has '
                 'what a yaw moment can give at the friction limit).')
    return lines


def optimum_lines(scenario: Scenario, kpis: dict) -> list[str]:
    """Each configuration's closed-loop e_Y RMS beside its stored optimum, as a table.

    The optimum is the best open-loop tracking of the plant for the scenario and configuration
    (scripts/optimal_tracking, docs/reproduction.md), read from the stored optima; a missing or
    stale one is named with the command that computes it.
    """
    configs = [c for c in CONFIGS if c in kpis]
    paper = scenario.name == 'dlc_140_dry'
    lines = ['| configuration | closed loop e_Y RMS [m] | optimum e_Y RMS [m] | closed loop / '
             'optimum |' + (' paper e_Y RMS [m] |' if paper else ''),
             '|' + ' --- |' * (5 if paper else 4)]
    notes, optima = [], {}
    for c in configs:
        entry, why = reference(scenario, c)
        ours = kpis[c]['e_y_rms_m']
        if entry is None:
            best, ratio = '-', '-'
            notes.append(f'- {CONFIG_LABELS[c]}: {why} (`scripts/optimal_tracking --scenario '
                         f'{scenario.name} --config {c} --store`).')
        else:
            optima[c] = entry['e_y_rms_m']
            best, ratio = f'{optima[c]:.3f}', f'{ours / optima[c]:.2f}'
        row = f'| {CONFIG_LABELS[c]} | {ours:.3f} | {best} | {ratio} |'
        if paper:
            row += f" {PAPER_TABLE2['e_y_rms_m'][CONFIGS.index(c)]:.3f} |"
        lines.append(row)
    lines += [''] + notes
    if 'afs' in optima and 'afs_tvc_ac' in optima:
        gain = improvement('e_y_rms_m', optima['afs'], optima['afs_tvc_ac'])
        closed = improvement('e_y_rms_m', kpis['afs']['e_y_rms_m'],
                             kpis['afs_tvc_ac']['e_y_rms_m'])
        lines.append(f'- What the actuators buy on this car: the optimum of AFS+TVC+AC is '
                     f'{gain:.0f} % below the optimum of AFS; in closed loop the full system is '
                     f'{closed:.0f} % below AFS' + (' (paper: 32 %).' if paper else '.'))
    return lines


def _claims(scenario: Scenario, kpis: dict) -> list[str]:
    """The paper's claims for this scenario, each marked as holding or not in our runs."""
    out = []
    if not all(c in kpis for c in CONFIGS):
        return out
    spin = [CONFIG_LABELS[c] for c in CONFIGS if kpis[c]['spin_out']]
    out.append(f'- No spin-out in any configuration: '
               f'{"holds" if not spin else "does NOT hold (" + ", ".join(spin) + ")"}.')
    if scenario.name == 'dlc_140_dry':
        order = [kpis[c]['e_y_rms_m'] for c in CONFIGS]
        holds = all(a > b for a, b in zip(order, order[1:]))
        out.append('- Ordering of e_Y RMS AFS > AFS+AC > AFS+TVC > AFS+TVC+AC: '
                   f'{"holds" if holds else "does NOT hold"} ('
                   + ' / '.join(f'{v:.3f}' for v in order) + ' m).')
        for key, paper in PAPER_CLAIMS.items():
            ours = improvement(key, kpis['afs'][key], kpis['afs_tvc_ac'][key])
            within = abs(ours - paper) <= paper / 3.0
            out.append(f'- {key}: full system vs AFS {ours:+.0f} % (paper {paper:+.0f} %): '
                       f'{"within a third of the paper" if within else "NOT within a third"}.')
        out.append(f'- a_y max of the full system: {kpis["afs_tvc_ac"]["a_y_max_g"]:.3f} g '
                   '(paper 0.800 g).')
    if scenario.name == 'dlc_60_wet':
        b_afs, b_full = kpis['afs']['beta_max_deg'], kpis['afs_tvc_ac']['beta_max_deg']
        out.append(f'- The full system bounds beta where AFS oscillates: beta max AFS '
                   f'{b_afs:.2f} deg, full {b_full:.2f} deg: '
                   f'{"holds" if b_full < b_afs else "does NOT hold"}.')
    return out


def run_nominal_twins(results: dict[str, tuple[Scenario, dict, dict]], out_dir: Path,
                      progress: Callable[[str], None] = print,
                      backend: Callable[[Scenario, str, Path], RunResult] | None = None,
                      backend_name: str = 'inprocess') -> dict[str, tuple[dict, dict]]:
    """The nominal twin of every scenario with faults in ``results``, same configurations.

    Returns (kpis, logs) keyed by config, per scenario name, for :func:`write_report`.
    """
    out = {}
    for name, (scenario, kpis, _) in results.items():
        if scenario.faults.any:
            out[name] = run_configs(scenario.nominal(), tuple(kpis), out_dir, progress, backend,
                                    backend_name, label='nominal')
    return out


def write_report(out_dir: Path, results: dict[str, tuple[Scenario, dict, dict]],
                 backend: str = 'inprocess',
                 nominal: dict[str, tuple[dict, dict]] | None = None) -> Path:
    """``report.md`` with Tables 2/3, claims, evidence and figures for each scenario.

    ``nominal`` (from :func:`run_nominal_twins`) adds, for each scenario with faults, the fault
    run against the nominal run: a KPI table and a figure.
    """
    fig_dir = out_dir / 'figures'
    fig_dir.mkdir(parents=True, exist_ok=True)
    lines = ['# arc-tvc: reproduction of the paper', '',
             f'{BACKEND_LABELS[backend]} (plant 1 kHz, allocator 100 Hz, MPC 50 Hz). Paper values '
             'are from MATLAB/CarSim; ours from the arc-tvc plant (docs/plant.md). KPIs are '
             'defined in docs/reproduction.md.', '']
    for name, (scenario, kpis, logs) in results.items():
        lines += [f'## {name}: {scenario.description}', '',
                  '### Table 2: tracking and effort', '',
                  table2(kpis, with_paper=name == 'dlc_140_dry'), '',
                  '### Table 3: compute time per step', '',
                  table3(kpis, with_paper=name == 'dlc_140_dry'), '']
        lines += ['### Against the optimal open-loop tracking', '',
                  'The best e_Y RMS the plant allows for this scenario and configuration, with '
                  'full knowledge of the path (scripts/optimal_tracking, docs/reproduction.md).',
                  ''] + optimum_lines(scenario, kpis) + ['']
        claims = _claims(scenario, kpis)
        if claims:
            lines += ["### The paper's claims in our runs", ''] + claims + ['']
        lines += ['### Faults, fallbacks, rejected inputs, solver failures', '']
        lines += robustness_lines(kpis) + ['']
        if nominal is not None and name in nominal:
            nom_kpis, nom_logs = nominal[name]
            lines += ['### Fault run against the nominal run', '',
                      'The same scenario and configuration without its faults '
                      f'(`{name}/nominal/`); change = (fault - nominal) / |nominal|.', '',
                      nominal_table(kpis, nom_kpis), '']
            for config in (c for c in CONFIGS if c in logs and c in nom_logs):
                label = CONFIG_LABELS[config]
                fig = figure_tracking({f'{label} fault': logs[config],
                                       f'{label} nominal': nom_logs[config]},
                                      reference_path(scenario),
                                      fig_dir / f'{name}_{config}_vs_nominal_tracking.png')
                lines += [f'![{label}: fault against nominal, trajectory](figures/{fig.name})',
                          '']
                fig = figure_faults(logs[config], nom_logs[config], kpis[config]['faults'],
                                    fig_dir / f'{name}_{config}_vs_nominal_faults.png',
                                    f'{name}: {label}, fault (solid) against nominal (dashed)')
                lines += [f'![{label}: fault against nominal, actuators](figures/{fig.name})',
                          '']
        lines += ['### Evidence', ''] + _evidence(scenario, kpis, logs) + ['']
        fig = figure_tracking(logs, reference_path(scenario), fig_dir / f'{name}_tracking.png')
        lines += [f'![trajectory and lateral error](figures/{fig.name})', '']
        fig = figure_states(logs, fig_dir / f'{name}_states.png')
        lines += [f'![dynamic states](figures/{fig.name})', '']
        if 'afs_tvc_ac' in logs:
            fig = figure_allocator(logs['afs_tvc_ac'], fig_dir / f'{name}_allocator.png',
                                   f'{name}: allocator internals, AFS+TVC+AC')
            lines += [f'![allocator internals](figures/{fig.name})', '']
    report = out_dir / 'report.md'
    report.write_text('\n'.join(lines))
    return report
