"""Faults during a run: killed and hung nodes, a killed recorder, interrupts, parallel domains.

Each test starts the graph (most through ``scripts/run_sil``, as a user would), injects the
fault and checks what docs/sil.md promises: detection, fallback, /diagnostics naming the node,
the run marked failed with the reason, the bag closed (or recovered), and no process of the run
left.
"""

import json
import os
import re
import shutil
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import psutil
import pytest
from test_graph_stack import DETERMINISTIC, short_scenario

from arc_tvc_ros import topics as tp
from arc_tvc_ros.convert import stamp_ns
from arc_tvc_ros.qos import diagnostics_qos
from arc_tvc_sim.bag import (
    MPC_TOPICS,
    TRUNCATED_SUFFIX,
    compare_payloads,
    is_finished,
    payloads,
    read_messages,
    read_metadata,
)
from arc_tvc_sim.core.scenario import load_scenario
from arc_tvc_sim.graph import Graph, node_parameters, run_graph
from arc_tvc_sim.sil import run_state

pytestmark = [pytest.mark.ros, pytest.mark.slow]

ROOT = Path(__file__).resolve().parents[1]
CONFIG = 'afs_tvc_ac'
MODULES = {'arc_tvc_mpc': 'arc_tvc_mpc.node', 'arc_tvc_allocator': 'arc_tvc_allocator.node',
           'arc_tvc_plant': 'arc_tvc_plant.node', 'arc_tvc_recorder': 'arc_tvc_sim.recorder'}
ERROR = 2   # diagnostic_msgs/DiagnosticStatus.ERROR
STALE = re.compile(r'(\S+) stale \(([0-9.]+) s since the last from (\S+)\)')
"""The log line of a watchdog firing (arc_tvc_ros.monitor.StepMonitor.set_stale)."""


class SilRun:
    """``scripts/run_sil`` as a subprocess, its stdout followed line by line."""

    def __init__(self, out: Path, *args: str) -> None:
        self.out = out
        self.proc = subprocess.Popen([sys.executable, str(ROOT / 'scripts' / 'run_sil'),
                                      '--config', CONFIG, '--out', str(out), *args],
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        self.lines: list[str] = []
        self._err: list[str] = []
        self._new = threading.Condition()
        # Both pipes drained by their own readers (communicate() would race the stdout one).
        self._readers = [threading.Thread(target=self._read, daemon=True),
                         threading.Thread(target=lambda: self._err.extend(self.proc.stderr),
                                          daemon=True)]
        for reader in self._readers:
            reader.start()

    def _read(self) -> None:
        for line in self.proc.stdout:
            with self._new:
                self.lines.append(line)
                self._new.notify_all()

    def wait_for(self, text: str, timeout: float = 90.0) -> None:
        """Block until a line of stdout contains ``text``."""
        deadline = time.monotonic() + timeout
        with self._new:
            while not any(text in line for line in self.lines):
                left = deadline - time.monotonic()
                assert left > 0 and self.proc.poll() is None, \
                    f'no {text!r} in run_sil output:\n{"".join(self.lines)}'
                self._new.wait(min(left, 0.5))

    def pid(self, node: str) -> int:
        """Process id of one node of this run."""
        return next(p.pid for p in run_processes(self.out)
                    if MODULES[node] in p.info['cmdline'])

    def stop_for(self, node: str, seconds: float) -> None:
        """SIGSTOP one node of this run for ``seconds``, then SIGCONT it (a hang)."""
        pid = self.pid(node)
        os.kill(pid, signal.SIGSTOP)
        time.sleep(seconds)
        os.kill(pid, signal.SIGCONT)

    def finish(self, timeout: float = 60.0) -> tuple[int, str]:
        """Exit code and stderr of run_sil."""
        self.proc.wait(timeout=timeout)
        for reader in self._readers:
            reader.join(timeout=10.0)
        return self.proc.returncode, ''.join(self._err)


def run_processes(out: Path) -> list[psutil.Process]:
    """Every live process of the run in ``out`` (each node gets ``out/params.yaml``)."""
    params = str(out / 'params.yaml')
    return [p for p in psutil.process_iter(['cmdline', 'status'])
            if p.info['cmdline'] and params in p.info['cmdline']
            and p.info['status'] != psutil.STATUS_ZOMBIE]


def assert_no_process_left(out: Path) -> None:
    assert run_processes(out) == []


def diagnostics_after(bag: Path, t_ns: int) -> dict[str, list]:
    """The /diagnostics statuses logged after ``t_ns``, per node."""
    out: dict[str, list] = {}
    for _, t, msg in read_messages(bag, ['/diagnostics']):
        if t > t_ns:
            for status in msg.status:
                out.setdefault(status.name, []).append(status)
    return out


def stale_lines(out: Path, node: str) -> dict[str, tuple[float, str]]:
    """Per input, the age [s] at detection and the named publisher, from the node's log."""
    text = (out / 'logs' / f'{node}.log').read_text()
    return {topic: (float(age), source) for topic, age, source in STALE.findall(text)}


def assert_failed_run(out: Path, code: int, err: str, reason: str) -> dict:
    """Exit code 1, the reason on stderr, in status.json, kpis.json and the report."""
    assert code == 1, err
    assert reason in err
    status = json.loads((out / 'status.json').read_text())
    assert status['status'] == 'failed' and reason in status['reason']
    kpis = json.loads((out / 'kpis.json').read_text())
    assert kpis['run_status'] == 'failed' and reason in kpis['failure']
    assert (out / 'report.md').read_text().startswith(f'**Run failed: {status["reason"]}')
    return kpis


def assert_bag_closed_and_complete(bag: Path, t_kill: int) -> None:
    """The recorder closed the bag and its metadata counts every message.

    It runs past the kill: the fallback period is in it.
    """
    assert is_finished(bag)
    meta = read_metadata(bag)
    times = [t for _, t, _ in read_messages(bag)]
    assert meta['message_count'] == len(times)
    assert max(times) > t_kill + 1_000_000_000


def kill_mid_run(tmp_path: Path, node: str) -> tuple[Path, Path, int, dict]:
    """A 6 s realtime run of the short wet DLC with ``node`` SIGKILLed 2.4 s into it.

    (At the plant's progress line of 40 %: simulated time, which in realtime trails the wall.)
    Checks that the run failed naming the killed node and that no process of it is left;
    returns the run directory, its bag, the kill time [ns, wall] and the KPIs.
    """
    out = tmp_path / 'run'
    run = SilRun(out, '--scenario', str(short_scenario(tmp_path, 6.0)), '--mode', 'realtime')
    run.wait_for(' 40.0 % of')
    pid = run.pid(node)
    t_kill = time.time_ns()
    os.kill(pid, signal.SIGKILL)
    code, err = run.finish()
    kpis = assert_failed_run(out, code, err, f'{node} killed by SIGKILL')
    assert_no_process_left(out)
    return out, out / 'bag', t_kill, kpis


def test_sigkill_of_the_mpc_in_realtime_falls_back_reports_it_and_fails_the_run(tmp_path):
    out, bag, t_kill, kpis = kill_mid_run(tmp_path, 'arc_tvc_mpc')
    assert_bag_closed_and_complete(bag, t_kill)
    # Detected within 3 MPC periods (+ the watchdog's own period of 10 ms and scheduling).
    allocator, plant = stale_lines(out, 'arc_tvc_allocator'), stale_lines(out, 'arc_tvc_plant')
    print(f'detection age: allocator {allocator}, plant {plant}')
    for seen in (allocator['control/yaw_moment'], plant['control/steering'],
                 plant['control/camber']):
        assert seen[1] == 'arc_tvc_mpc'
        assert seen[0] <= 3 * 0.02 + 3 * 0.01
    diag = diagnostics_after(bag, t_kill)
    for node, topics in (('arc_tvc_allocator', ['control/yaw_moment']),
                         ('arc_tvc_plant', ['control/steering', 'control/camber'])):
        errors = [s.message for s in diag[node] if s.level == ERROR]
        assert errors, node
        for topic in topics:
            assert f'{topic} (from arc_tvc_mpc)' in errors[-1]
    # Fallbacks: the allocator coasts (no moment, no drive force); the plant held the steer
    # for 0.5 s, then steered straight, and zeroed the camber.
    # (From its report of the last change to stale: a loaded machine may add a short episode,
    # a late MPC step, before the kill.)
    stale = [(t, {kv.key: kv.value for kv in s.values}.get('stale/control/yaw_moment'))
             for _, t, msg in read_messages(bag, ['/diagnostics'])
             for s in msg.status if s.name == 'arc_tvc_allocator']
    last_fresh = max(t for t, value in stale if value == 'false')
    t_err = min(t for t, value in stale if value == 'true' and t > last_fresh)
    wheel = [m for _, t, m in read_messages(bag, ['/control/wheel_command']) if t > t_err]
    assert wheel and all(m.delta_mz == 0.0 and m.fx_demand == 0.0 for m in wheel)
    last = [m for _, _, m in read_messages(bag, ['/vehicle/state'])][-1]
    assert abs(last.delta_f) < 1e-3 and abs(last.gamma_r) < 1e-3
    # The last episode runs from the kill to the end; a loaded machine adds short ones (a late
    # MPC step) before it.
    for level in ('allocator:stale control/yaw_moment', 'plant:stale control/steering'):
        assert kpis['fallbacks'][level]['count'] >= 1
        assert kpis['fallbacks'][level]['time_s'] > 1.0


def test_sigkill_of_the_allocator_in_realtime_makes_the_plant_coast_and_fails_the_run(
        tmp_path):
    out, bag, t_kill, kpis = kill_mid_run(tmp_path, 'arc_tvc_allocator')
    assert_bag_closed_and_complete(bag, t_kill)
    plant = stale_lines(out, 'arc_tvc_plant')
    print(f'detection age: plant {plant}')
    age, source = plant['control/wheel_command']
    assert source == 'arc_tvc_allocator' and age <= 3 * 0.01 + 3 * 0.01
    errors = [s.message for s in diagnostics_after(bag, t_kill)['arc_tvc_plant']
              if s.level == ERROR]
    assert errors and 'control/wheel_command (from arc_tvc_allocator)' in errors[-1]
    # Coasting: zero motor torque; the MPC kept steering.
    last = [m for _, _, m in read_messages(bag, ['/vehicle/truth'])][-1]
    assert max(abs(t) for t in last.motor_torque) < 1.0
    steer_after = [t for _, t, _ in read_messages(bag, ['/control/steering']) if t > t_kill]
    assert len(steer_after) > 50


def test_sigkill_of_the_plant_in_realtime_stops_the_controllers_and_fails_the_run(tmp_path):
    out, bag, t_kill, kpis = kill_mid_run(tmp_path, 'arc_tvc_plant')
    assert is_finished(bag)
    diag = diagnostics_after(bag, t_kill)
    for node in ('arc_tvc_mpc', 'arc_tvc_allocator'):
        errors = [s.message for s in diag[node] if s.level == ERROR]
        assert errors and 'vehicle/state (from arc_tvc_plant)' in errors[-1], node
        # Detected 3 state periods (30 ms) after the last state, plus the timer's dispatch.
        age, source = stale_lines(out, node)['vehicle/state']
        print(f'{node}: dead plant detected {age * 1e3:.1f} ms after its last state')
        assert source == 'arc_tvc_plant' and 0.03 <= age < 0.045, node
    # No command computed on a stale state: none is stamped after the last state.
    last_state = max(m.header.stamp.sec * 10 ** 9 + m.header.stamp.nanosec
                     for _, _, m in read_messages(bag, ['/vehicle/state']))
    for _, _, m in read_messages(bag, ['/control/steering', '/control/wheel_command']):
        assert m.header.stamp.sec * 10 ** 9 + m.header.stamp.nanosec <= last_state


def test_a_hung_mpc_in_lockstep_fails_the_run_within_the_timeout_naming_it(tmp_path):
    out = tmp_path / 'run'
    run = SilRun(out, '--scenario', 'dlc_60_wet', '--timeout', '2')
    run.wait_for('20.0 % of')
    pid = run.pid('arc_tvc_mpc')
    stopped = time.time()
    os.kill(pid, signal.SIGSTOP)   # alive and matched, but silent
    code, err = run.finish()
    kpis = assert_failed_run(out, code, err, 'no control/steering (publishers: arc_tvc_mpc)')
    assert 'within 2 s' in kpis['failure']
    # When the plant gave up (its log line's wall stamp), not when run_sil had written the
    # report of the recorded part, which takes seconds more on a loaded machine.
    line = next(line for line in (out / 'logs' / 'arc_tvc_plant.log').read_text().splitlines()
                if line.startswith('[ERROR]') and 'lockstep tick' in line)
    elapsed = float(line.split('[')[2].rstrip('] ')) - stopped
    print(f'failed {elapsed:.2f} s after the MPC stopped (timeout 2 s)')
    assert 2.0 <= elapsed < 2.0 + 1.0
    assert_no_process_left(out)


def test_sigkill_of_the_recorder_loses_at_most_about_a_second_and_the_bag_is_recovered(
        tmp_path):
    out, bag, t_kill, kpis = kill_mid_run(tmp_path, 'arc_tvc_recorder')
    assert (bag / f'bag.mcap{TRUNCATED_SUFFIX}').is_file()
    assert is_finished(bag)
    meta = read_metadata(bag)
    states = [m for _, _, m in read_messages(bag, ['/vehicle/state'])]
    assert meta['message_count'] == sum(1 for _ in read_messages(bag))
    # Realtime log times are receive times: what was lost is the kill time minus the last.
    t_last = meta['starting_time']['nanoseconds_since_epoch'] + meta['duration']['nanoseconds']
    lost = (t_kill - t_last) * 1e-9
    last = states[-1].header.stamp
    print(f'recorder killed: {lost:.3f} s lost, {len(states)} states kept (the last at sim '
          f'time {last.sec + last.nanosec * 1e-9:.3f} s)')
    assert 0.0 <= lost <= 1.0 + 0.5
    assert len(states) > 100
    # scripts/recover_bag does the same on the truncated file by itself.
    again = tmp_path / 'again'
    again.mkdir()
    shutil.copy(bag / 'metadata.yaml', again)
    shutil.copy(bag / f'bag.mcap{TRUNCATED_SUFFIX}', again / 'bag.mcap')
    proc = subprocess.run([sys.executable, str(ROOT / 'scripts' / 'recover_bag'), str(again)],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert f'{meta["message_count"]} messages kept' in proc.stdout
    assert payloads(again) == payloads(bag)


def test_a_recorder_hung_for_2_s_loses_nothing_the_writers_keep_it(tmp_path):
    """SIGSTOP of the recorder for 2 s of a realtime run: nothing is lost.

    The writers' histories (1000 samples, 10 s of a 100 Hz topic) hold what it missed, and it
    records all of it once resumed: every step each node took (its /timing step counter) is
    in the bag with its outputs. A controller that itself passes over states while the
    resumed recorder takes its backlog (a realtime step skipped on a loaded machine, counted
    in its /diagnostics as ``skipped_backlog``) leaves a gap the recorder did not make.
    """
    out = tmp_path / 'run'
    run = SilRun(out, '--scenario', str(short_scenario(tmp_path, 6.0)), '--mode', 'realtime')
    run.wait_for(' 20.0 % of')
    run.stop_for('arc_tvc_recorder', 2.0)
    code, err = run.finish()
    assert code == 0, err
    status = json.loads((out / 'status.json').read_text())
    assert status['status'] == 'completed'
    gaps = status['data_gaps']
    assert not [key for key in gaps if key.startswith(tp.TIMING)], gaps
    bag = out / 'bag'
    steps = {}
    for _, _, m in read_messages(bag, ['/timing']):
        if stamp_ns(m.header) < 6 * 10 ** 9:     # the run's end: the last tick is not logged
            steps.setdefault(m.node, []).append(stamp_ns(m.header))
    recorded = {topic: {stamp_ns(m.header) for _, _, m in read_messages(bag, [f'/{topic}'])}
                for topic in (tp.STATE, tp.TRUTH, tp.ODOM, tp.MPC_STATUS, tp.WHEEL_COMMAND)}
    written = {tp.STATE: 'arc_tvc_plant', tp.TRUTH: 'arc_tvc_plant', tp.ODOM: 'arc_tvc_plant',
               tp.MPC_STATUS: 'arc_tvc_mpc', tp.WHEEL_COMMAND: 'arc_tvc_allocator'}
    diag = {node: {kv.key: kv.value for kv in statuses[-1].values}
            for node, statuses in diagnostics_after(bag, 0).items()}
    for topic, node in written.items():
        # A wheel command that would have left past its age limit is not sent (counted).
        withheld = int(diag[node].get('late_outputs', 0)) if topic == tp.WHEEL_COMMAND else 0
        lost = sorted(set(steps[node]) - recorded[topic])
        assert len(lost) <= withheld, f'{topic}: {len(lost)} steps of {node} not recorded'
    assert gaps.keys() <= set(MPC_TOPICS), gaps
    if gaps:
        print(f'the MPC passed over {diag["arc_tvc_mpc"].get("skipped_backlog")} states: {gaps}')
        assert 'skipped_backlog' in diag['arc_tvc_mpc']
    assert_no_process_left(out)


def test_a_recorder_hung_longer_than_the_writers_history_fails_the_run_naming_the_gap(
        tmp_path):
    """SIGSTOP of the recorder for 12 s of a realtime run: the run fails naming the gaps.

    Beyond the writers' 10 s of history the bag loses about 2 s of the 100 Hz topics; the gaps
    are in status.json, kpis.json and the report.
    """
    out = tmp_path / 'run'
    run = SilRun(out, '--scenario', str(short_scenario(tmp_path, 16.0)), '--mode', 'realtime')
    run.wait_for(' 10.0 % of')
    run.stop_for('arc_tvc_recorder', 12.0)
    code, err = run.finish()
    kpis = assert_failed_run(out, code, err, 'data gap over 0.1 s in the recorded ')
    gaps = kpis['data_gaps']
    print('gaps after a 12 s stop: ' + ', '.join(f'{t} {g["longest_s"]:.2f} s'
                                                    for t, g in gaps.items()))
    status = json.loads((out / 'status.json').read_text())
    assert status['data_gaps'] == gaps
    for topic in (tp.STATE, tp.TRUTH, tp.WHEEL_COMMAND):
        assert 0.5 < gaps[topic]['longest_s'] < 12.0, topic
        assert gaps[topic]['count'] >= 1
    report = (out / 'report.md').read_text()
    assert f'data gap: {tp.STATE}: ' in report
    assert_no_process_left(out)


def test_after_a_2_s_stall_the_mpc_skips_its_backlog_and_no_old_command_reaches_the_plant(
        tmp_path):
    """SIGSTOP of the MPC for 2 s of a realtime run, then SIGCONT.

    The states queued meanwhile are passed over: older than their maximum age (stale_periods x
    10 ms), or stamped ahead of the MPC's clock while its own /clock backlog is not taken yet.
    A command older than its maximum age (3 MPC periods) at the plant is refused there: one
    written just before the stop and delivered after it, or one the resumed MPC computed on a
    state the redelivery brought late. The plant's clock is never behind the newest state the
    recorder had, so every command that arrived older than that at the recorder counts among
    the plant's refusals.
    """
    out = tmp_path / 'run'
    run = SilRun(out, '--scenario', str(short_scenario(tmp_path, 6.0)), '--mode', 'realtime')
    run.wait_for(' 30.0 % of')
    run.stop_for('arc_tvc_mpc', 2.0)
    code, err = run.finish()
    newest, ages = 0, []
    for topic, _, msg in read_messages(out / 'bag', ['/vehicle/state', '/control/steering']):
        stamp = msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec
        if topic == '/vehicle/state':
            newest = max(newest, stamp)
        else:
            ages.append((newest - stamp) * 1e-9)
    old = [age for age in ages if age > 0.06 + 1e-9]
    kpis = json.loads((out / 'kpis.json').read_text())
    rejected = kpis['rejected_inputs']
    refused = rejected.get('plant', {}).get('control/steering.header.stamp:expired', 0)
    print(f'{len(ages)} steering commands, {len(old)} older than 60 ms at the recorder '
          f'({[round(a, 3) for a in old]}), {refused} refused by the plant as expired')
    assert len(old) <= refused, rejected
    skipped = sum(rejected['mpc'].get(f'vehicle/state.header.stamp:{kind}', 0)
                  for kind in ('expired', 'stamp_future'))
    assert skipped > 100, rejected
    # The MPC was silent for 2 s: the run is not a result, and says where.
    assert code == 1, err
    assert 'control/yaw_moment' in kpis['failure']
    assert_no_process_left(out)


@pytest.mark.parametrize('mode', ['lockstep', 'realtime'])
def test_a_second_run_on_the_same_domain_fails_naming_ros_domain_id_the_first_is_untouched(
        tmp_path, mode):
    """Two runs on one ROS_DOMAIN_ID: the one that joins fails at once naming it.

    Its nodes never got past configure (managed, silent), so the first run completes with the
    log of a run alone (lockstep: equal to the in-process harness).
    """
    # Long enough that the second one's nodes come up while it runs (lockstep: about 2x real
    # time; start-up: about 4 s).
    scenario = short_scenario(tmp_path, 20.0)
    first = SilRun(tmp_path / 'first', '--scenario', str(scenario), '--mode', mode)
    try:
        first.wait_for('graph ready')
        second = SilRun(tmp_path / 'second', '--scenario', str(scenario), '--mode', mode)
        code, err = second.finish()
    finally:
        first_code, first_err = first.finish(timeout=120.0)
    assert code == 1, err
    assert 'is shared: another arc-tvc run started earlier on it' in err
    assert 'give each run its own ROS_DOMAIN_ID' in err
    status = json.loads((tmp_path / 'second' / 'status.json').read_text())
    assert status['status'] == 'failed' and 'ROS_DOMAIN_ID' in status['reason']
    assert first_code == 0, first_err
    kpis = json.loads((tmp_path / 'first' / 'kpis.json').read_text())
    assert kpis['run_status'] == 'completed'
    assert kpis['rejected_inputs'] == {} and kpis['undecodable_messages'] == {}
    if mode == 'lockstep':
        from test_graph_lockstep import assert_log_equals

        from arc_tvc_sim.bag import bag_to_log
        from arc_tvc_sim.core.harness import run_closed_loop
        ref = run_closed_loop(load_scenario(scenario), CONFIG)
        assert_log_equals(bag_to_log(tmp_path / 'first' / 'bag'), ref.log)
    assert_no_process_left(tmp_path / 'first')
    assert_no_process_left(tmp_path / 'second')


def test_a_report_step_that_raises_leaves_the_run_failed_with_its_reason(tmp_path, monkeypatch):
    """status.json is final even when the report of the bag raises; the exception goes on."""
    from arc_tvc_sim import sil

    def broken(*args, **kwargs):
        raise RuntimeError('the report broke')

    monkeypatch.setattr(sil, 'report_bag', broken)
    out = tmp_path / 'run'
    with pytest.raises(RuntimeError, match='the report broke'):
        sil.run_sil(str(short_scenario(tmp_path, 1.0)), CONFIG, 'lockstep', out,
                    show=lambda _: None)
    status = json.loads((out / 'status.json').read_text())
    assert status['status'] == 'failed'
    assert status['reason'] == 'the report of the bag failed: RuntimeError: the report broke'
    assert is_finished(out / 'bag')


@pytest.mark.parametrize('sig', [signal.SIGINT, signal.SIGTERM])
def test_sigint_and_sigterm_of_run_sil_stop_every_node_and_close_the_bag(tmp_path, sig):
    out = tmp_path / 'run'
    run = SilRun(out, '--scenario', 'dlc_60_wet')
    run.wait_for('20.0 % of')
    run.proc.send_signal(sig)
    code, err = run.finish()
    assert code == 128 + sig, err
    assert 'interrupted' in err
    assert_no_process_left(out)
    status = json.loads((out / 'status.json').read_text())
    assert status == {'status': 'interrupted', 'reason': signal.Signals(sig).name,
                      'pid': run.proc.pid}
    assert not (out / 'kpis.json').exists() and not (out / 'report.md').exists()
    bag = out / 'bag'
    assert is_finished(bag)
    assert read_metadata(bag)['message_count'] == sum(1 for _ in read_messages(bag)) > 100


def test_sigkill_of_run_sil_stops_its_nodes_and_the_run_reads_as_killed(tmp_path):
    out = tmp_path / 'run'
    run = SilRun(out, '--scenario', 'dlc_60_wet')
    run.wait_for('20.0 % of')
    assert len(run_processes(out)) == 4
    run.proc.kill()
    run.finish()
    # The kernel sends each node SIGTERM when run_sil dies (PR_SET_PDEATHSIG): they stop as
    # on SIGINT, the recorder closing the bag.
    deadline = time.monotonic() + 20.0
    while run_processes(out) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert_no_process_left(out)
    print(f'nodes gone {20.0 - (deadline - time.monotonic()):.2f} s after the SIGKILL')
    bag = out / 'bag'
    assert is_finished(bag)
    assert read_metadata(bag)['message_count'] == sum(1 for _ in read_messages(bag)) > 100
    status = json.loads((out / 'status.json').read_text())
    assert status['status'] == 'running' and status['pid'] == run.proc.pid
    state, reason = run_state(out)
    assert state == 'killed' and f'pid {run.proc.pid}' in reason
    # scripts/report reads the bag as a failed run, naming why.
    proc = subprocess.run([sys.executable, str(ROOT / 'scripts' / 'report'), str(bag)],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert 'killed' in proc.stderr
    kpis = json.loads((out / 'kpis.json').read_text())
    assert kpis['run_status'] == 'failed' and kpis['failure'] == reason


def test_two_runs_on_different_domains_at_once_equal_a_run_alone(tmp_path):
    scenario = load_scenario(short_scenario(tmp_path, 2.0))
    base = 200 + 2 * (os.getpid() % 15)   # apart from the sessions' 100-199 (conftest.py)

    errors = []

    def run(name: str, domain: int) -> None:
        out = tmp_path / name
        try:
            run_graph(node_parameters(scenario, CONFIG, bag=out / 'bag'), out,
                      env={'ROS_DOMAIN_ID': str(domain)})
        except Exception as exc:   # noqa: BLE001  (re-raised by the test thread below)
            errors.append(exc)

    run('alone', base)
    threads = [threading.Thread(target=run, args=(f'parallel{i}', base + i)) for i in (0, 1)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert errors == []
    alone = payloads(tmp_path / 'alone' / 'bag')
    for i in (0, 1):
        together = payloads(tmp_path / f'parallel{i}' / 'bag')
        assert compare_payloads(alone, together, DETERMINISTIC) == {
            t: 'identical' for t in DETERMINISTIC}


def test_a_recorder_that_lags_at_the_end_still_gets_every_message(tmp_path):
    """The recorder stopped as a lockstep run ends, over the graph's drain.

    Its writers hold the samples it has not acknowledged (up to the plant's ``record_lead`` of
    ticks behind: the plant never runs further ahead); destroyed at the stop, they would take
    them along (the tail of the 100 Hz topics was lost so on a loaded machine). Every node
    waits for the acknowledgments first.
    """
    scenario = load_scenario(short_scenario(tmp_path, 2.0))
    paused = threading.Event()

    def progress(fraction: float) -> None:
        if fraction >= 1.0 and not paused.is_set():
            os.kill(graph.children['arc_tvc_recorder'].proc.pid, signal.SIGSTOP)
            paused.set()

    with Graph(node_parameters(scenario, CONFIG, bag=tmp_path / 'bag'), tmp_path,
               progress=progress) as graph:
        graph.wait_ready()
        graph.run()
        assert paused.is_set()
        # Resumed 0.5 s into the stop: after the graph's 0.3 s drain has SIGINTed the writers.
        threading.Timer(0.5, os.kill, (graph.children['arc_tvc_recorder'].proc.pid,
                                       signal.SIGCONT)).start()
    counts = {t: len(v) for t, v in payloads(tmp_path / 'bag').items()}
    assert counts[tp.STATE] == 200 and counts[tp.WHEEL_COMMAND] == 200
    assert counts[tp.STEERING] == 100 and counts[tp.MPC_STATUS] == 100


def test_bag_faults_count_rejections_per_field_and_kind_and_watchdog_episodes(
        tmp_path):
    """A bag written by hand with the /diagnostics a realtime plant publishes."""
    from rosbags.typesys import Stores, get_typestore

    from arc_tvc_sim.bag import BagWriter, bag_faults, qos_dict
    from arc_tvc_sim.recorder import message_definitions, type_hash

    kind = 'diagnostic_msgs/msg/DiagnosticArray'
    store = get_typestore(Stores.ROS2_JAZZY)
    types = store.types
    bag = BagWriter(tmp_path / 'bag', 1024, {})
    cid = bag.add_topic('/diagnostics', kind, message_definitions([kind])[kind],
                        [qos_dict(diagnostics_qos())], type_hash(kind))

    def diagnostics(t_s: float, stale: str, rejected: dict[str, int]) -> None:
        values = [('steps', '1'), (f'stale/{tp.STEERING}', stale)]
        values += [(f'rejected/{k}', str(v)) for k, v in rejected.items()]
        status = types['diagnostic_msgs/msg/DiagnosticStatus'](
            level=0, name='arc_tvc_plant', message='', hardware_id='arc_tvc',
            values=[types['diagnostic_msgs/msg/KeyValue'](key=k, value=v) for k, v in values])
        stamp = types['builtin_interfaces/msg/Time'](sec=0, nanosec=0)
        msg = types[kind](header=types['std_msgs/msg/Header'](stamp=stamp, frame_id=''),
                          status=[status])
        bag.write(cid, round(t_s * 1e9), bytes(store.serialize_cdr(msg, kind)))

    diagnostics(0.0, 'true', {})   # not yet received: start-up, no fallback
    diagnostics(1.0, 'false', {})
    kinds = {tp.STEERING: 3, f'{tp.STEERING}/delta_f:nonfinite': 1,
             f'{tp.STEERING}/delta_f:out_of_range': 1, f'{tp.STEERING}/header.stamp:stamp_old': 1}
    diagnostics(1.5, 'true', kinds)
    diagnostics(1.75, 'false', kinds)
    kinds = {**kinds, tp.STEERING: 4, f'{tp.STEERING}/delta_f:nonfinite': 2}
    diagnostics(3.0, 'true', kinds)
    diagnostics(4.0, 'true', kinds)
    bag.close()
    faults = bag_faults(tmp_path / 'bag')
    assert faults['rejected_inputs'] == {'plant': {
        'control/steering.delta_f:nonfinite': 2, 'control/steering.delta_f:out_of_range': 1,
        'control/steering.header.stamp:stamp_old': 1}}
    # 1.5 -> 1.75 s, and 3.0 s to the end of the bag (4.0 s).
    assert faults['fallbacks'] == {'plant:stale control/steering': {
        'count': 2, 'time_s': pytest.approx(0.25 + 1.0, abs=1e-12)}}
