"""One SIL run through the ROS graph, and the KPIs / report of a recorded bag.

Used by ``scripts/run_sil`` (graph + bag + report) and ``scripts/report`` (bag only).
"""

from __future__ import annotations

import json
import os
import time
from collections.abc import Callable
from pathlib import Path

from arc_tvc_core.configs import check_config
from arc_tvc_core.vehicle import load_vehicle
from arc_tvc_ros import topics as tp
from arc_tvc_ros.topics import DISCOVERY_WAIT_S
from arc_tvc_sim.bag import (
    LOG_TOPICS,
    Recording,
    data_gaps,
    followed_path,
    is_finished,
    read_bag,
    read_metadata,
    recover,
    run_faults,
    run_log,
)
from arc_tvc_sim.core import gaps
from arc_tvc_sim.core.compare import write_report
from arc_tvc_sim.core.harness import RunResult, reference_path
from arc_tvc_sim.core.kpis import compute_kpis, merge_recorded
from arc_tvc_sim.core.report import write_json
from arc_tvc_sim.core.scenario import Scenario, load_scenario
from arc_tvc_sim.graph import Graph, GraphError, node_parameters, run_graph
from arc_tvc_sim.live import live_parameters

STATUS_FILE = 'status.json'
"""``run_sil`` marks its run directory: ``{"status": running | completed | failed |
interrupted, "reason": ..., "pid": ...}``, once the bag is read also ``data_gaps`` and
``undecodable_messages`` (as in ``kpis.json``); only a completed run is a result. ``pid`` is
the run_sil process: a run_sil killed by SIGKILL cannot mark its run, whose status stays
running with no live ``pid`` (:func:`run_state` says killed)."""


class RunFailedError(RuntimeError):
    """The graph ran to its end, but what was recorded is not a result; ``reason``: why.

    A log topic has a gap longer than :data:`arc_tvc_sim.core.gaps.MAX_GAP_S` (a hung
    recorder lost data).
    """

    def __init__(self, reason: str) -> None:
        super().__init__(reason)
        self.reason = reason


def mark_run(out_dir: Path, status: str, reason: str = '', **extra) -> None:
    """Write the run directory's :data:`STATUS_FILE` (creating the directory)."""
    out_dir.mkdir(parents=True, exist_ok=True)
    write_json(out_dir / STATUS_FILE, {'status': status, 'reason': reason, 'pid': os.getpid(),
                                       **extra})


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


def recorded_kpis(rec: Recording, scenario: Scenario, failure: str = '') -> dict:
    """What a bag adds to a run's KPIs, and whether the run is a result.

    ``rejected_inputs`` and the watchdogs' ``fallbacks`` (/diagnostics),
    ``undecodable_messages`` (per topic) and ``data_gaps`` (per topic,
    :func:`arc_tvc_sim.bag.data_gaps`; against the scenario's end unless the run failed);
    ``run_status`` failed with the ``failure`` given, or a gap over
    :data:`~arc_tvc_sim.core.gaps.MAX_GAP_S` in a log topic (:data:`~arc_tvc_sim.bag.LOG_TOPICS`)
    as reason; completed otherwise.
    """
    lockstep = rec.meta.get('mode', 'lockstep') == 'lockstep'
    found = data_gaps(rec, scenario.rates, lockstep, None if failure else scenario.duration)
    failure = failure or gaps.worst_over(found, LOG_TOPICS)
    return {**run_faults(rec), 'undecodable_messages': dict(rec.undecodable),
            'data_gaps': found, 'run_status': 'failed' if failure else 'completed',
            'failure': failure}


def report_bag(bag_dir: Path, out_dir: Path, wall_time: float | None = None,
               failure: str = '', scenario: Scenario | None = None) -> dict:
    """KPIs (``out_dir/kpis.json``), ``report.md`` and figures computed from a bag alone.

    ``failure`` (the reason a run failed) is written as ``run_status: failed`` and ``failure``
    into the KPIs and at the top of the report, whose figures then cover the recorded part of
    the run; so is a gap over :data:`~arc_tvc_sim.core.gaps.MAX_GAP_S` in the data the log is
    made of (:func:`recorded_kpis`). A bag without a single commanded state gets the KPI file
    with the keys of :func:`recorded_kpis` only. ``scenario``: the run's (default: loaded from
    the name or file the bag's metadata gives).
    """
    meta = read_metadata(bag_dir).get('custom_data') or {}
    scenario = scenario or load_scenario(meta['scenario'])
    config = check_config(meta['config'])
    rec = read_bag(bag_dir)
    log = run_log(rec)
    recorded = recorded_kpis(rec, scenario, failure)
    failure = recorded['failure']
    out_dir.mkdir(parents=True, exist_ok=True)
    if not len(log['t']):
        kpis = {'scenario': scenario.name, 'config': config, **recorded}
        write_json(out_dir / 'kpis.json', kpis)
        (out_dir / 'report.md').write_text(f'# Run failed\n\n{failure}\n\nNo commanded state '
                                           'was recorded: no KPIs.\n')
        return kpis
    path = reference_path(scenario)
    if meta.get('reference') == 'topic':
        # The outside planner's path; the course (cones, gates) stays the scenario's.
        path = followed_path(bag_dir, scenario.speed) or path
    kpis = merge_recorded(compute_kpis(log, scenario, config, path,
                                       scenario.vehicle(load_vehicle())), recorded)
    kpis['backend'] = 'ros'
    kpis['mode'] = meta.get('mode', '')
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
            env: dict[str, str] | None = None, external: tuple[str, ...] = (),
            path_topic: bool = False, ready_timeout: float = 60.0,
            live: int | None = None, discovery_wait: float = DISCOVERY_WAIT_S) -> dict:
    """Run the graph once; return timings (and the KPIs when recording).

    The run starts ``discovery_wait`` [s] after the nodes joined the domain at the earliest
    (:class:`~arc_tvc_sim.graph.Graph`): a listener started before them is matched first.

    With ``live`` (a port) the live view runs beside the graph (:mod:`arc_tvc_sim.live`).

    ``external`` command channels (:data:`arc_tvc_sim.graph.EXTERNAL`) come from outside
    publishers, and with ``path_topic`` the MPC follows an outside planner's path (its KPIs
    are computed against the last valid one recorded); the run waits ``ready_timeout`` [s] for
    them to appear.

    ``out_dir/status.json`` says running, then completed, failed or interrupted. A failed run
    (:class:`GraphError`, re-raised) still gets its KPIs and report from what the bag holds,
    marked failed with the reason; a bag left unfinished by a dead recorder is recovered first
    (:func:`arc_tvc_sim.bag.recover`). A run whose bag misses more than
    :data:`~arc_tvc_sim.core.gaps.MAX_GAP_S` of a log topic is failed too, naming the gap
    (:class:`RunFailedError`, raised). An interrupted run (KeyboardInterrupt, re-raised) keeps its
    bag, closed, and gets no KPIs. Any other exception (the report step's included) marks the
    run failed with it as reason and is re-raised.
    """
    scenario = load_scenario(scenario_name)
    check_config(config)
    bag = out_dir / 'bag' if record else None
    params = node_parameters(scenario, config, mode, bag, timeout, external=external,
                             path_topic=path_topic)
    if live is not None:
        params.update(live_parameters(scenario, mode, live))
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
    try:
        outside = [tp.CHANNELS[c] for c in external] + ([tp.PATH] if path_topic else [])
        if outside:
            show(f'waiting up to {ready_timeout:g} s for your publishers on '
                 + ', '.join(outside))
        out, failure, report_error = _run_and_report(scenario, params, out_dir, record, bag,
                                                     env, progress, show, ready_timeout,
                                                     discovery_wait)
    except KeyboardInterrupt as exc:
        mark_run(out_dir, 'interrupted', str(exc) or 'SIGINT')
        raise
    except BaseException as exc:
        # A run directory never stays 'running' behind a live process: whatever failed is
        # its reason; the exception goes on to the caller.
        mark_run(out_dir, 'failed', _one_line(exc))
        raise
    if report_error is not None:
        mark_run(out_dir, 'failed', (f'{failure.reason}; ' if failure else '')
                 + f'the report of the bag failed: {_one_line(report_error)}')
        raise report_error
    out['sim_s'] = scenario.duration
    out['total_wall_s'] = time.monotonic() - start
    kpis = out.get('kpis', {})
    recorded = {k: kpis[k] for k in ('data_gaps', 'undecodable_messages') if k in kpis}
    reason = failure.reason if failure else kpis.get('failure', '')
    mark_run(out_dir, 'failed' if reason else 'completed', reason, **recorded)
    if failure is not None:
        raise failure
    if reason:
        raise RunFailedError(reason)
    return out


def _one_line(exc: BaseException) -> str:
    text = str(exc).splitlines()
    return f'{type(exc).__name__}: {text[0]}' if text else type(exc).__name__


def _run_and_report(scenario: Scenario, params: dict, out_dir: Path, record: bool,
                    bag: Path | None, env: dict[str, str] | None,
                    progress: Callable[[float], None], show: Callable[[str], None],
                    ready_timeout: float = 60.0, discovery_wait: float = DISCOVERY_WAIT_S
                    ) -> tuple[dict, GraphError | None, Exception | None]:
    """Run the graph, then report its bag (when recording).

    Returns the timings and KPIs, the graph's failure and the report's exception (or None).
    """
    ready = run = 0.0
    failure: GraphError | None = None
    try:
        with Graph(params, out_dir, progress=progress, env=env,
                   discovery_wait=discovery_wait) as graph:
            ready = graph.wait_ready(ready_timeout)
            show(f'graph ready: every endpoint matched after {ready:.2f} s'
                 + (f'; the run starts {discovery_wait:g} s after the nodes joined the domain'
                    if discovery_wait else ''))
            run = graph.run()
    except GraphError as exc:
        failure = exc
    out = {'startup_s': ready, 'run_wall_s': run}
    if record and (bag / 'metadata.yaml').is_file():
        if not is_finished(bag):
            kept = recover(bag)['messages']
            show(f'bag not closed by the recorder: recovered {kept} messages')
        try:
            out['kpis'] = report_bag(bag, out_dir, wall_time=run or None,
                                     failure=failure.reason if failure else '',
                                     scenario=scenario)
        except Exception as exc:   # noqa: BLE001  (returned, marked and re-raised by run_sil)
            return out, failure, exc
        undecodable = out['kpis'].get('undecodable_messages')
        if undecodable:
            show('undecodable messages skipped: '
                 + ', '.join(f'{t} {n}' for t, n in undecodable.items()))
    return out, failure, None


def run_ros(scenario: Scenario, config: str, out_dir: Path) -> RunResult:
    """The graph in lockstep as a backend of ``arc_tvc_sim.core.compare``.

    Same result type as ``run_closed_loop``: the log is read back from the bag written to
    ``out_dir/bag``, with what the bag adds to the KPIs (:func:`recorded_kpis`); ``wall_time``
    is the run without start-up.
    """
    params = node_parameters(scenario, config, 'lockstep', out_dir / 'bag')
    wall = run_graph(params, out_dir)
    rec = read_bag(out_dir / 'bag')
    return RunResult(scenario, config, run_log(rec), wall, reference_path(scenario),
                     recorded_kpis(rec, scenario))
