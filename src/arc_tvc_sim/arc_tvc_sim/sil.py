"""One SIL run through the ROS graph, and the KPIs / report of a recorded bag.

Used by ``scripts/run_sil`` (graph + bag + report) and ``scripts/report`` (bag only).
"""

from __future__ import annotations

import json
import os
import statistics
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

from arc_tvc_plant.core.vehicle import load_vehicle
from arc_tvc_sim.bag import bag_faults, bag_to_log, is_finished, read_metadata, recover
from arc_tvc_sim.core.compare import write_report
from arc_tvc_sim.core.harness import RunResult, reference_path
from arc_tvc_sim.core.kpis import compute_kpis
from arc_tvc_sim.core.report import write_json
from arc_tvc_sim.core.scenario import Scenario, check_config, load_scenario
from arc_tvc_sim.graph import RT_PRIORITIES, Graph, GraphError, node_parameters, run_graph

STATUS_FILE = 'status.json'
"""``run_sil`` marks its run directory: ``{"status": running | completed | failed |
interrupted, "reason": ..., "pid": ...}``; only a completed run is a result. ``pid`` is the
run_sil process: a run_sil killed by SIGKILL cannot mark its run, whose status stays running
with no live ``pid`` (:func:`run_state` says killed)."""


def mark_run(out_dir: Path, status: str, reason: str = '') -> None:
    """Write the run directory's :data:`STATUS_FILE` (creating the directory)."""
    out_dir.mkdir(parents=True, exist_ok=True)
    write_json(out_dir / STATUS_FILE, {'status': status, 'reason': reason, 'pid': os.getpid()})


def run_state(out_dir: Path) -> tuple[str, str]:
    """(status, reason) of a run directory's :data:`STATUS_FILE`, ``('', '')`` without one.

    ``running`` whose process is gone is reported as ``killed``: run_sil died without marking
    the run (SIGKILL); its nodes were stopped with it (graph.py) and the bag closed.
    """
    try:
        data = json.loads((out_dir / STATUS_FILE).read_text())
    except (OSError, ValueError):
        return '', ''
    status, reason, pid = data.get('status', ''), data.get('reason', ''), data.get('pid')
    if status == 'running' and pid is not None:
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            return 'killed', f'run_sil (pid {pid}) killed: the run directory says running'
        except PermissionError:   # alive, another user's
            pass
    return status, reason


def report_bag(bag_dir: Path, out_dir: Path, wall_time: float | None = None,
               failure: str = '') -> dict:
    """KPIs (``out_dir/kpis.json``), ``report.md`` and figures computed from a bag alone.

    ``failure`` (the reason a run failed) is written as ``run_status: failed`` and ``failure``
    into the KPIs and at the top of the report, whose figures then cover the recorded part of
    the run; a bag without a single commanded state gets the KPI file with these keys only.
    """
    meta = read_metadata(bag_dir).get('custom_data') or {}
    scenario = load_scenario(meta['scenario'])
    config = check_config(meta['config'])
    log = bag_to_log(bag_dir)
    status = {'run_status': 'failed' if failure else 'completed', 'failure': failure}
    out_dir.mkdir(parents=True, exist_ok=True)
    if not len(log['t']):
        kpis = {'scenario': scenario.name, 'config': config, **status}
        write_json(out_dir / 'kpis.json', kpis)
        (out_dir / 'report.md').write_text(f'# Run failed\n\n{failure}\n\nNo commanded state '
                                           'was recorded: no KPIs.\n')
        return kpis
    kpis = compute_kpis(log, scenario, config, reference_path(scenario),
                        scenario.vehicle(load_vehicle()))
    faults = bag_faults(bag_dir)
    kpis['rejected_inputs'] = faults['rejected_inputs']
    kpis['fallbacks'] = {**kpis.get('fallbacks', {}), **faults['fallbacks']}
    kpis['backend'] = 'ros'
    kpis['mode'] = meta.get('mode', '')
    kpis.update(status)
    if wall_time is not None:
        kpis['wall_time_s'] = wall_time
    write_json(out_dir / 'kpis.json', kpis)
    report = write_report(out_dir, {scenario.name: (scenario, {config: kpis}, {config: log})},
                          'ros')
    if failure:
        report.write_text(f'**Run failed: {failure}.** The tables and figures cover the '
                          f'recorded {log["t"][-1]:.2f} s only.\n\n' + report.read_text())
    return kpis


def run_sil(scenario_name: str, config: str, mode: str, out_dir: Path, record: bool = True,
            timeout: float = 10.0, show: Callable[[str], None] = print,
            env: dict[str, str] | None = None) -> dict:
    """Run the graph once; return timings (and the KPIs when recording).

    ``out_dir/status.json`` says running, then completed, failed or interrupted. A failed run
    (:class:`GraphError`, re-raised) still gets its KPIs and report from what the bag holds,
    marked failed with the reason; a bag left unfinished by a dead recorder is recovered first
    (:func:`arc_tvc_sim.bag.recover`). An interrupted run (KeyboardInterrupt, re-raised) keeps
    its bag, closed, and gets no KPIs.
    """
    scenario = load_scenario(scenario_name)
    check_config(config)
    bag = out_dir / 'bag' if record else None
    params = node_parameters(scenario, config, mode, bag, timeout)
    # The recorder stores the scenario as given (a name or a file path).
    if record:
        params['arc_tvc_recorder']['ros__parameters']['scenario'] = scenario_name
    last = [0.0]

    def progress(fraction: float) -> None:
        if fraction - last[0] >= 0.099 or fraction >= 1.0:
            last[0] = fraction
            show(f'  {fraction * 100:5.1f} % of {scenario.duration:g} s simulated')

    start = time.monotonic()
    mark_run(out_dir, 'running')
    ready = run = 0.0
    failure: GraphError | None = None
    try:
        try:
            with Graph(params, out_dir, progress=progress, env=env) as graph:
                ready = graph.wait_ready()
                show(f'graph ready: every endpoint matched after {ready:.2f} s')
                run = graph.run()
        except GraphError as exc:
            failure = exc
        reason = failure.reason if failure else ''
        out = {'startup_s': ready, 'run_wall_s': run, 'sim_s': scenario.duration,
               'total_wall_s': time.monotonic() - start}
        if record and (bag / 'metadata.yaml').is_file():
            if not is_finished(bag):
                kept = recover(bag)['messages']
                show(f'bag not closed by the recorder: recovered {kept} messages')
            out['kpis'] = report_bag(bag, out_dir, wall_time=run or None, failure=reason)
    except KeyboardInterrupt as exc:
        mark_run(out_dir, 'interrupted', str(exc) or 'SIGINT')
        raise
    mark_run(out_dir, 'failed' if failure else 'completed', reason)
    if failure is not None:
        raise failure
    return out


def run_ros(scenario: Scenario, config: str, out_dir: Path) -> RunResult:
    """The graph in lockstep as a backend of ``arc_tvc_sim.core.compare``.

    Same result type as ``run_closed_loop``: the log is read back from the bag written to
    ``out_dir/bag``; ``wall_time`` is the run without start-up.
    """
    params = node_parameters(scenario, config, 'lockstep', out_dir / 'bag')
    wall = run_graph(params, out_dir)
    return RunResult(scenario, config, bag_to_log(out_dir / 'bag'), wall,
                     reference_path(scenario))


def lockstep_rtf(scenario_name: str, config: str, record: bool, reps: int = 3) -> dict:
    """Wall time [s] (median of ``reps``, start-up excluded) and real-time factor in lockstep."""
    sim = load_scenario(scenario_name).duration
    with tempfile.TemporaryDirectory() as tmp:
        walls = [run_sil(scenario_name, config, 'lockstep', Path(tmp) / str(i), record,
                         show=lambda _: None)['run_wall_s'] for i in range(reps)]
    wall = statistics.median(walls)
    return {'wall_s': wall, 'min_s': min(walls), 'max_s': max(walls), 'sim_s': sim,
            'real_time_factor': sim / wall}


def realtime_figures(duration: float = 60.0, config: str = 'afs_tvc_ac',
                     sample_period: float = 0.5, fifo: bool = False) -> dict:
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
    them), without it under the default scheduler (priority 0), for comparison.
    """
    import threading

    import numpy as np
    import psutil

    from arc_tvc_sim.bag import read_messages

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
        with Graph(params, tmp / 'run') as graph:
            graph.wait_ready()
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
    return {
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
