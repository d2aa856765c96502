"""Speed figures of the ROS graph (``scripts/bench``, ``scripts/bench_sil``).

The lockstep real-time factor, and a realtime run's latency, deadline misses, CPU and memory.
"""

from __future__ import annotations

import os
import statistics
import tempfile
import threading
import time
from pathlib import Path

import numpy as np
import psutil

from arc_tvc_sim.bag import read_messages
from arc_tvc_sim.core.scenario import load_scenario
from arc_tvc_sim.graph import RT_PRIORITIES, Graph, node_parameters
from arc_tvc_sim.live import live_parameters
from arc_tvc_sim.live_layout import layout_topics
from arc_tvc_sim.sil import run_sil
from arc_tvc_tools.live_client import LiveClient, live_url


def lockstep_rtf(scenario_name: str, config: str, record: bool, reps: int = 3) -> dict:
    """Wall time [s] (median of ``reps``, start-up excluded) and real-time factor in lockstep.

    With the start-up, from starting the processes until every endpoint is matched
    (``startup_s``, median) [s].
    """
    sim = load_scenario(scenario_name).duration
    with tempfile.TemporaryDirectory() as tmp:
        runs = [run_sil(scenario_name, config, 'lockstep', Path(tmp) / str(i), record,
                        show=lambda _: None) for i in range(reps)]
    walls = [r['run_wall_s'] for r in runs]
    wall = statistics.median(walls)
    return {'wall_s': wall, 'min_s': min(walls), 'max_s': max(walls), 'sim_s': sim,
            'real_time_factor': sim / wall,
            'startup_s': statistics.median(r['startup_s'] for r in runs)}


def realtime_figures(duration: float = 60.0, config: str = 'afs_tvc_ac',
                     sample_period: float = 0.5, fifo: bool = False, live: str = '') -> dict:
    """A realtime run of ``duration`` s on a gentle weave at 60 km/h, and its figures.

    Returns per node CPU % of one core and peak RSS [MB] (psutil, sampled every
    ``sample_period`` s); deadline misses per topic during the run (from each node's last
    /diagnostics published up to the plant's last state: ``deadline_misses_window_s`` from the
    first state), and with those after it (``deadline_misses_with_stop``: the controllers'
    inputs and outputs lapse once the plant has finished, until they are stopped); the
    state-to-actuation latency measured by the plant, from the publication of each state to the
    arrival of the wheel command computed from it, p50 / p99 / max [ms] (its last
    /diagnostics); and the machine's stalls: the wake-ups of an idle thread sleeping 1 ms that
    came more than 10 ms (one state period) late, with the longest [ms]: a 100 Hz publisher that
    lost no time of its own would miss its 20 ms deadline once per such stall. The thread runs
    under SCHED_FIFO 99 when permitted, so that it sees the stalls of the machine (a VM whose
    host deschedules it), not the load of other processes. With ``fifo`` the nodes run under
    SCHED_FIFO (:data:`~arc_tvc_sim.graph.RT_PRIORITIES`, as :func:`node_parameters` sets
    them), without it under the default scheduler (priority 0), for comparison. With ``live``
    the live view runs beside the graph (``arc_tvc_live`` in the CPU figures) with a client
    reading all it subscribed to: ``'layout'`` the channels the Foxglove layout shows
    (:func:`arc_tvc_sim.live_layout.layout_topics`), ``'all'`` every channel
    (``live_client``: the messages and bytes it received, per topic).
    """
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        x = np.arange(-50.0, 60.0 / 3.6 * duration + 200.0, 1.0)
        y = 1.5 * np.sin(x / 80.0) * (x > 0.0)
        (tmp / 'weave.csv').write_text('x,y\n' + ''.join(f'{a},{b}\n' for a, b in zip(x, y)))
        (tmp / 'weave.yaml').write_text(
            f'name: weave\ndescription: realtime figures\nspeed_kmh: 60.0\nmu: 0.85\n'
            f'duration: {duration}\npath: {{type: polyline, file: {tmp / "weave.csv"}}}\n')
        scenario = load_scenario(tmp / 'weave.yaml')
        bag = tmp / 'run' / 'bag'
        peak, cpu0, cpu1 = {}, {}, {}
        stalls, probe_scheduler = [], ['default']
        stop = threading.Event()
        params = node_parameters(scenario, config, 'realtime', bag)
        for name in RT_PRIORITIES if not fifo else ():
            params[name]['ros__parameters']['sched_priority'] = 0
        client = None
        if live:
            params.update(live_parameters(scenario, 'realtime', 0))
        with Graph(params, tmp / 'run') as graph:
            graph.wait_ready()
            if live:
                shown = layout_topics()
                client = LiveClient(live_url(tmp / 'run'), keep=False,
                                    wanted=None if live == 'all' else shown.__contains__).start()
            procs = {n: psutil.Process(c.proc.pid) for n, c in graph.children.items()}

            def cpu(p: psutil.Process) -> float:
                t = p.cpu_times()
                return t.user + t.system

            def sample() -> None:
                while not stop.wait(sample_period):
                    for name, p in procs.items():
                        try:
                            peak[name] = max(peak.get(name, 0), p.memory_info().rss)
                            cpu1[name] = cpu(p)
                        except psutil.Error:
                            pass

            def probe() -> None:
                try:
                    os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(99))
                    probe_scheduler[0] = 'fifo'
                except OSError:
                    pass   # the default scheduler: other processes' load counts as stalls
                last = time.monotonic()
                while not stop.is_set():
                    time.sleep(0.001)
                    now = time.monotonic()
                    if now - last > 0.011:
                        stalls.append(now - last - 0.001)
                    last = now

            for name, p in procs.items():
                cpu0[name] = cpu(p)
            threads = [threading.Thread(target=f, daemon=True) for f in (sample, probe)]
            t0 = time.monotonic()
            for thread in threads:
                thread.start()
            wall = graph.run()
            stop.set()
            for thread in threads:
                thread.join()
            wall = time.monotonic() - t0
            if client is not None:
                time.sleep(0.5)
                client.stop()
        # The plant's last state ends the run: after it the controllers' state inputs and their
        # outputs lapse until they are stopped, which their deadlines count too.
        state_times = [t for _, t, _ in read_messages(bag, ['/vehicle/state'])]
        t_start, t_end = min(state_times), max(state_times)
        misses, total, latency, reported = {}, {}, {}, {}
        for _, t, msg in read_messages(bag, ['/diagnostics']):
            for status in msg.status:
                if t <= t_end:
                    reported[status.name] = t
                for kv in status.values:
                    if kv.key.startswith('deadline_misses/'):
                        key = f'{status.name}:{kv.key[16:]}'
                        total[key] = int(kv.value)
                        if t <= t_end:
                            misses[key] = int(kv.value)
                    elif kv.key.startswith('latency_'):
                        latency[kv.key[8:].removesuffix('_s')] = float(kv.value)
    out = {
        'duration_s': duration, 'wall_s': wall,
        'latency_ms': {'p50': 1e3 * latency['p50'], 'p99': 1e3 * latency['p99'],
                       'max': 1e3 * latency['max'], 'n': int(latency['n'])},
        'deadline_misses': misses,
        'deadline_misses_window_s': min(reported.values(), default=t_start) * 1e-9
        - t_start * 1e-9,
        'deadline_misses_with_stop': total,
        'cpu_pct': {n: 100.0 * (cpu1.get(n, cpu0[n]) - cpu0[n]) / wall for n in cpu0},
        'peak_rss_mb': {n: v / 2 ** 20 for n, v in peak.items()},
        'stalls': {'over_10ms': len(stalls), 'over_20ms': sum(s > 0.02 for s in stalls),
                   'max_ms': 1e3 * max(stalls, default=0.0), 'scheduler': probe_scheduler[0]},
    }
    if client is not None:
        out['live_client'] = {'messages': sum(client.counts.values()), 'bytes': client.bytes,
                              'per_topic': dict(client.counts), 'error': repr(client.error)
                              if client.error else ''}
    return out


def lockstep_live(scenario_name: str, config: str, reps: int = 3, live: str = 'all') -> dict:
    """Lockstep wall time [s] of a run alone and with the live view and a client reading.

    The client, in this process, reads every channel (``live`` ``'all'``) or those the
    Foxglove layout shows (``'layout'``).

    The runs alternate (alone, live, alone, ...) so that the machine's load falls on both;
    medians of ``reps`` each, start-up excluded. Returns per case ``wall_s``, all walls and
    the real-time factor, and for the live runs the messages the client received.
    """
    scenario = load_scenario(scenario_name)
    walls: dict[str, list[float]] = {'alone': [], 'live': []}
    received = []
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(reps):
            for case in ('alone', 'live'):
                out = Path(tmp) / f'{case}{i}'
                params = node_parameters(scenario, config, 'lockstep', out / 'bag')
                if case == 'live':
                    params.update(live_parameters(scenario, 'lockstep', 0))
                with Graph(params, out) as graph:
                    graph.wait_ready()
                    wanted = None if live == 'all' else layout_topics().__contains__
                    client = (LiveClient(live_url(out), wanted=wanted, keep=False).start()
                              if case == 'live' else None)
                    walls[case].append(graph.run())
                    if client is not None:
                        time.sleep(0.5)
                        client.stop()
                        received.append(sum(client.counts.values()))
    return {case: {'wall_s': statistics.median(w), 'walls_s': w,
                   'real_time_factor': scenario.duration / statistics.median(w)}
            for case, w in walls.items()} | {'client_messages': received}
