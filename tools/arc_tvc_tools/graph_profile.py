"""Where a tick's time goes: every node process sampled by py-spy during one run.

``scripts/profile_graph`` prints, per node, its CPU time over the run (psutil), the share of
py-spy's samples in which the process was busy, and the functions with the largest inclusive
and own shares. The graph is the measured configuration (recorder, validation and monitoring
on); py-spy attaches to each node once every endpoint has matched, so start-up is excluded.
"""

from __future__ import annotations

import collections
import contextlib
import shutil
import signal
import subprocess
import tempfile
import time
from pathlib import Path

import psutil

from arc_tvc_sim.core.scenario import load_scenario
from arc_tvc_sim.graph import Graph, node_parameters


def _parse_raw(path: Path) -> list[tuple[list[str], int]]:
    """py-spy's ``raw`` (collapsed stacks) output: (frames root first, sample count)."""
    stacks = []
    for line in path.read_text().splitlines():
        stack, _, count = line.rpartition(' ')
        if stack:
            stacks.append((stack.split(';'), int(count)))
    return stacks


def _short(frame: str) -> str:
    # 'function (path/to/module.py:line)' -> 'function (module.py)': one entry per function.
    name, _, where = frame.partition(' (')
    file = where.rsplit(':', 1)[0].rsplit('/', 1)[-1]
    return f'{name} ({file})'


def summarize(stacks: list[tuple[list[str], int]], top: int = 12) -> dict:
    """Samples in all, and the ``top`` functions by inclusive and by own samples."""
    total = sum(n for _, n in stacks)
    inclusive: collections.Counter = collections.Counter()
    own: collections.Counter = collections.Counter()
    for frames, n in stacks:
        names = [_short(f) for f in frames if not f.startswith('process ')
                 and not f.startswith('thread ')]
        for name in set(names):
            inclusive[name] += n
        if names:
            own[names[-1]] += n
    share = (lambda c: [(k, v / total) for k, v in c.most_common(top)]) if total else list
    return {'samples': total, 'inclusive': share(inclusive), 'own': share(own)}


def peak_rss_mb(pid: int) -> float:
    """A process's peak resident set so far [MB] (``VmHWM``: every peak, not a sample's)."""
    for line in Path(f'/proc/{pid}/status').read_text().splitlines():
        if line.startswith('VmHWM:'):
            return int(line.split()[1]) / 1024
    return float('nan')


def profile_graph(scenario_name: str = 'dlc_140_dry', config: str = 'afs_tvc_ac',
                  rate: int = 200, native: bool = False, top: int = 12,
                  nodes: tuple[str, ...] = (), mode: str = 'lockstep') -> dict:
    """One run with the recorder (``mode`` lockstep or realtime), every node under py-spy.

    Returns the start-up (every endpoint matched) and run wall times [s], the real-time factor,
    and per node its peak RSS [MB], its CPU seconds until then (``startup_cpu_s``), over the
    run and per tick, and
    :func:`summarize` of its samples (``rate`` 0: no py-spy, the CPU figures of an unperturbed
    run; ``nodes``: only those sampled, the others run free).
    """
    spy = shutil.which('py-spy')
    if spy is None and rate:
        raise RuntimeError('py-spy is not installed (pip install py-spy)')
    scenario = load_scenario(scenario_name)
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        params = node_parameters(scenario, config, mode, tmp / 'run' / 'bag')
        with Graph(params, tmp / 'run') as graph:
            startup = graph.wait_ready()
            procs = {n: psutil.Process(c.proc.pid) for n, c in graph.children.items()}
            startup_cpu = {n: sum(p.cpu_times()[:2]) for n, p in procs.items()}
            spies = {}
            for name, child in graph.children.items() if rate else ():
                if nodes and name not in nodes:
                    continue
                cmd = [spy, 'record', '--pid', str(child.proc.pid), '--rate', str(rate),
                       '--format', 'raw', '--output', str(tmp / f'{name}.txt'), '--threads']
                # Native frames need the process paused for each sample.
                cmd.append('--native' if native else '--nonblocking')
                spies[name] = subprocess.Popen(cmd, stdout=subprocess.DEVNULL,
                                               stderr=subprocess.DEVNULL)
            time.sleep(1.0)     # py-spy attached
            cpu0 = {n: sum(p.cpu_times()[:2]) for n, p in procs.items()}
            wall = graph.run()
            cpu = {n: sum(p.cpu_times()[:2]) - cpu0[n] for n, p in procs.items()}
            peak = {n: peak_rss_mb(p.pid) for n, p in procs.items()}
            for proc in spies.values():
                proc.send_signal(signal.SIGINT)
            for proc in spies.values():
                with contextlib.suppress(subprocess.TimeoutExpired):
                    proc.wait(10.0)
        figures = {}
        for name in procs:
            out = tmp / f'{name}.txt'
            stacks = _parse_raw(out) if out.exists() else []
            ticks = round(scenario.duration * params['arc_tvc_plant']['ros__parameters']
                          ['allocator_hz'])
            figures[name] = {'cpu_s': cpu[name], 'cpu_per_tick_ms': 1e3 * cpu[name] / ticks,
                             'peak_rss_mb': peak[name], 'startup_cpu_s': startup_cpu[name],
                             **summarize(stacks, top)}
    return {'scenario': scenario_name, 'config': config, 'startup_s': startup, 'wall_s': wall,
            'real_time_factor': scenario.duration / wall, 'nodes': figures}
