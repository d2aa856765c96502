"""Benchmarks of scripts/sweep: cost per case, parallel efficiency, Ray's overhead, memory.

Used by ``scripts/bench_sweep``. Each figure comes from real sweeps (``run_sweep`` on the
backends ``scripts/sweep`` uses) into temporary directories; the machine is shared, so ratios
measured in one run matter more than absolute times.
"""

from __future__ import annotations

import os
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np

from arc_tvc_sim.core.sweep import load_spec
from arc_tvc_sim.core.sweep_run import PoolBackend, Progress, RayBackend, run_sweep

CONFIGS = '[afs, afs_ac, afs_tvc, afs_tvc_ac]'


def grid_spec(name: str, mus: list[float], speeds: list[float], configs: str = CONFIGS) -> str:
    """A grid spec on the DLC: configurations x friction x speed."""
    return (f'name: {name}\nbase: dlc_140_dry\nconfigs: {configs}\n'
            f'grid:\n  mu: {mus}\n  speed_kmh: {speeds}\n')


def long_spec(name: str, samples: int) -> str:
    """``4 * samples`` short cases (140 km/h, 6.5 s simulated), each car perturbed."""
    return (f'name: {name}\nbase: dlc_140_dry\nconfigs: {CONFIGS}\nmonte_carlo:\n'
            f'  samples: {samples}\n  seed: 1\n  perturb:\n'
            '    plant.vehicle.I_z: {factor: [0.85, 1.15]}\n'
            '    mu_estimate: {factor: [0.8, 1.2]}\n')


def timed_sweep(text: str, name: str, make_backend, quiet: bool = True) -> dict:
    """Run a spec's sweep in a fresh directory; wall time, rows and backend start-up [s]."""
    with tempfile.TemporaryDirectory(prefix='arc-sweep-bench-') as tmp:
        path = Path(tmp) / f'{name}.yaml'
        path.write_text(text)
        sweep = load_spec(path)
        started = {}

        def backend():
            t = time.perf_counter()
            b = make_backend()
            started['s'] = time.perf_counter() - t
            return b

        stream = open(os.devnull, 'w') if quiet else None   # noqa: SIM115
        try:
            run = run_sweep(sweep, Path(tmp) / 'out', backend, log=lambda _: None,
                            progress=Progress(stream) if stream else None)
        finally:
            if stream:
                stream.close()
    rows = list(run.rows.values())
    crashed = sum(r['status'] == 'crashed' for r in rows)
    if crashed:
        raise RuntimeError(f'{name}: {crashed} cases crashed')
    return {'cases': len(rows), 'wall_time_s': run.wall_time_s,
            'backend_start_s': started.get('s', 0.0), 'workers': run.workers, 'rows': rows}


def case_figures(result: dict) -> dict:
    """Cost per case (in the worker) and the throughput of a sweep.

    ``cpu_share`` is the CPU time the cases got over ``workers`` x the run's wall time: 1.0
    when every worker had a core to itself; on a machine shared with other processes, less.
    """
    cost = [r['wall_time_s'] for r in result['rows']]
    cpu = [r['cpu_time_s'] for r in result['rows']]
    run_s = result['wall_time_s'] - result['backend_start_s']
    return {'cases': result['cases'], 'workers': result['workers'],
            'wall_time_s': result['wall_time_s'], 'backend_start_s': result['backend_start_s'],
            'case_mean_s': statistics.fmean(cost), 'case_median_s': statistics.median(cost),
            'case_cpu_mean_s': statistics.fmean(cpu),
            'cpu_share': sum(cpu) / run_s / result['workers'],
            'cases_per_s': result['cases'] / run_s,
            'cases_per_s_per_core': result['cases'] / run_s / result['workers'],
            'load_average': os.getloadavg()[0]}


def run_time(figures: dict) -> float:
    """A sweep's wall time without its backend's start-up [s]."""
    return figures['wall_time_s'] - figures['backend_start_s']


def memory_figures(rows: list[dict], warmup: int = 20, window: int = 50) -> dict:
    """RSS per worker at its start (after ``warmup`` cases) and at its end, and the growth.

    Per worker process (pid), in the order its cases finished (``rows`` is in that order): the
    median RSS of ``window`` cases after the warm-up against the median of its last ``window``
    cases [MB].
    """
    by_pid: dict[int, list[float]] = {}
    for r in rows:
        by_pid.setdefault(r['worker_pid'], []).append(r['worker_rss_mb'])
    out = {}
    for pid, rss in by_pid.items():
        if len(rss) < warmup + 2 * window:
            continue
        early = float(np.median(rss[warmup:warmup + window]))
        late = float(np.median(rss[-window:]))
        out[str(pid)] = {'cases': len(rss), 'rss_early_mb': early, 'rss_late_mb': late,
                         'growth_mb': late - early, 'rss_max_mb': float(max(rss))}
    return out


def pool(workers: int):
    return lambda: PoolBackend(workers)


def ray(workers: int):
    return lambda: RayBackend(None, workers)
