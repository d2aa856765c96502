"""arc-tvc met from outside, as a new user's own ROS 2 nodes meet it.

Only the public interface: arc_tvc_msgs and standard message types, topic names as strings,
the documented commands (scripts/run_sil, run_plant, run_mpc, run_allocator, replay) as
subprocesses, the run directory (status.json, kpis.json, logs/, bag/) and bags read with
rosbags. The outside nodes (tests/outside_nodes.py, examples/*.py) are ordinary rclpy nodes with
the ROS default QoS and ``use_sim_time`` where the docs say so. What each test asserts is what
README.md ("Plug into your own AV stack", "What happens when..."), docs/interfaces.md and
docs/sil.md promise; nothing of arc-tvc's Python packages is imported.
"""

from __future__ import annotations

import fcntl
import json
import math
import os
import re
import signal
import subprocess
import sys
import tempfile
import time
from collections import Counter, defaultdict
from pathlib import Path

import numpy as np
import pytest
import yaml
from outside_nodes import BAD, camber, steer, value, wheel_torque, yaw_moment
from procs import stop_process
from rosbags.highlevel import AnyReader

pytestmark = [pytest.mark.ros, pytest.mark.slow]

ROOT = Path(__file__).resolve().parents[1]
SCRIPTS = ROOT / 'scripts'
EXAMPLES = ROOT / 'examples'
NODES = Path(__file__).with_name('outside_nodes.py')

TICK_NS = 10_000_000
"""Lockstep tick and state period (docs/sil.md, "Lockstep")."""
MPC_NS = 20_000_000
"""Steering, camber and yaw-moment ticks (README, "Plug into your own AV stack")."""
SPEED_KMH = 60.0
SPEED = SPEED_KMH / 3.6

# The test sessions of tests/conftest.py take domains 100-199; these tests take one each from
# the rest, skipping any whose DDS ports are bound (another run on this machine).
DOMAIN_CANDIDATES = (*range(200, 233), *range(1, 100))
PORTS_PER_DOMAIN = 250
"""RTPS port mapping: domain d uses ports 7400 + 250 d up to the next domain's."""


def _bound_udp_ports() -> set[int]:
    ports = set()
    for table in ('/proc/net/udp', '/proc/net/udp6'):
        try:
            lines = Path(table).read_text().splitlines()[1:]
        except OSError:
            continue
        for line in lines:
            ports.add(int(line.split()[1].rsplit(':', 1)[1], 16))
    return ports


@pytest.fixture
def env():
    """The environment of every process of one test: a DDS domain of its own."""
    lock_dir = Path(tempfile.gettempdir()) / 'arc_tvc_outside_domains'
    lock_dir.mkdir(exist_ok=True)
    bound = _bound_udp_ports()
    for domain in DOMAIN_CANDIDATES:
        base = 7400 + PORTS_PER_DOMAIN * domain
        if any(base <= port < base + PORTS_PER_DOMAIN for port in bound):
            continue
        lock = open(lock_dir / f'{domain}.lock', 'w')
        try:
            fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            lock.close()
            continue
        try:
            yield {**os.environ, 'ROS_DOMAIN_ID': str(domain)}
        finally:
            lock.close()
        return
    pytest.fail('no free DDS domain on this machine')


class Procs:
    """Processes of one test, each with its output in a file; all stopped at the end."""

    def __init__(self, tmp_path: Path, env: dict[str, str]) -> None:
        self.tmp_path, self.env = tmp_path, env
        self.procs: list[subprocess.Popen] = []

    def start(self, name: str, *argv: str) -> subprocess.Popen:
        out = open(self.tmp_path / f'{name}.out', 'w')
        proc = subprocess.Popen(list(argv), stdout=out, stderr=subprocess.STDOUT,
                                env=self.env, text=True, cwd=self.tmp_path)
        proc.output = self.tmp_path / f'{name}.out'
        self.procs.append(proc)
        return proc

    def node(self, name: str, *args: str) -> subprocess.Popen:
        """An outside node of tests/outside_nodes.py, recording to ``<name>.jsonl``."""
        return self.start(name, sys.executable, str(NODES), *args,
                          '--record', str(self.tmp_path / f'{name}.jsonl'))

    def stop_all(self) -> None:
        for proc in reversed(self.procs):
            if proc.poll() is None:
                stop_process(proc)


@pytest.fixture
def procs(tmp_path, env):
    p = Procs(tmp_path, env)
    yield p
    p.stop_all()


def output(proc: subprocess.Popen) -> str:
    return proc.output.read_text()


def wait_line(proc: subprocess.Popen, text: str, timeout: float = 90.0) -> None:
    """Block until ``proc`` has printed a line containing ``text``."""
    deadline = time.monotonic() + timeout
    while text not in output(proc):
        assert proc.poll() is None or text in output(proc), (
            f'{proc.args[:3]} exited ({proc.returncode}) before {text!r}:\n{output(proc)}')
        assert time.monotonic() < deadline, f'no {text!r} in {timeout} s:\n{output(proc)}'
        time.sleep(0.1)


def wait_exit(proc: subprocess.Popen, timeout: float = 240.0) -> int:
    try:
        return proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        pytest.fail(f'{proc.args[:3]} still running after {timeout} s:\n{output(proc)}')


def records(path: Path) -> list[dict]:
    """The JSON lines an outside node wrote."""
    if not path.exists():
        return []
    return [json.loads(line) for line in path.read_text().splitlines() if line]


def scenario(tmp_path: Path, name: str = 'outside', duration: float = 1.0, **keys) -> Path:
    """A scenario file (docs/parameters.md, "Scenario files"): 60 km/h, mu 0.5, the DLC."""
    data = {'name': name, 'speed_kmh': SPEED_KMH, 'mu': 0.5, 'duration': duration,
            'path': {'type': 'dlc'}, **keys}
    path = tmp_path / f'{name}.yaml'
    path.write_text(yaml.safe_dump(data))
    return path


def run_sil(procs: Procs, out: Path, *args: str, name: str = 'run_sil') -> subprocess.Popen:
    """``scripts/run_sil --out OUT ARGS`` in the background, as the README starts it (``&``)."""
    return procs.start(name, str(SCRIPTS / 'run_sil'), '--out', str(out), *args)


def status(out: Path) -> dict:
    return json.loads((out / 'status.json').read_text())


def kpis(out: Path) -> dict:
    return json.loads((out / 'kpis.json').read_text())


def assert_completed(proc: subprocess.Popen, out: Path) -> None:
    rc = wait_exit(proc)
    assert rc == 0, output(proc)
    assert status(out)['status'] == 'completed', status(out)


def ns(stamp) -> int:
    return stamp.sec * 1_000_000_000 + stamp.nanosec


def read_bag(bag: Path, *topics: str, undecodable: Counter | None = None) -> dict[str, list]:
    """Messages per topic (without the leading slash), in recorded order, read with rosbags.

    A payload that does not decode (another node's truncated message) is counted per topic in
    ``undecodable`` and skipped.
    """
    found = defaultdict(list)
    with AnyReader([bag]) as reader:
        connections = [c for c in reader.connections
                       if not topics or c.topic.lstrip('/') in topics]
        for connection, _, raw in reader.messages(connections=connections):
            topic = connection.topic.lstrip('/')
            try:
                found[topic].append(reader.deserialize(raw, connection.msgtype))
            except Exception:   # rosbags raises several types for a short payload
                if undecodable is None:
                    raise
                undecodable[topic] += 1
    return found


def log_times(bag: Path, topic: str) -> list[int]:
    """The log times [ns] of ``topic``'s messages in the bag."""
    with AnyReader([bag]) as reader:
        connections = [c for c in reader.connections if c.topic.lstrip('/') == topic]
        return [t for _, t, _ in reader.messages(connections=connections)]


def by_stamp(messages: list) -> dict[int, object]:
    """One message per stamp: the first recorded."""
    out: dict[int, object] = {}
    for m in messages:
        out.setdefault(ns(m.header.stamp), m)
    return out


def assert_bag_complete(out: Path, n: int) -> dict[str, list]:
    """Every topic has the count of its rate (docs/sil.md, "Tests") and no gap is reported."""
    bag = read_bag(out / 'bag')
    counts = {topic: len(bag[topic]) for topic in (
        'clock', 'vehicle/state', 'vehicle/truth', 'vehicle/odom', 'tf',
        'control/wheel_command', 'control/steering', 'control/camber', 'control/yaw_moment',
        'control/mpc_status', 'planning/path')}
    assert counts == {'clock': n + 1, 'vehicle/state': n, 'vehicle/truth': n,
                      'vehicle/odom': n, 'tf': n, 'control/wheel_command': n,
                      'control/steering': n // 2, 'control/camber': n // 2,
                      'control/yaw_moment': n // 2, 'control/mpc_status': n // 2,
                      'planning/path': 1}
    assert [ns(s.header.stamp) for s in bag['vehicle/state']] == [
        k * TICK_NS for k in range(n)]
    assert status(out)['data_gaps'] == {}
    return bag


def tick_of(t_ns: int, period_ns: int) -> float:
    """The time [s] of the channel tick whose command the plant holds at ``t_ns``."""
    return (t_ns - t_ns % period_ns) * 1e-9


# 1. An outside publisher in place of each of our command outputs, lockstep.

SENT = {
    # channel: (topic, the command values of a message), outside_nodes.value's order
    'steering': ('control/steering', lambda m: [m.delta_f]),
    'camber': ('control/camber', lambda m: [m.gamma_r]),
    'yaw_moment': ('control/yaw_moment', lambda m: [m.delta_mz, m.fx_demand]),
    'wheel_command': ('control/wheel_command', lambda m: list(m.torque)),
}


@pytest.mark.parametrize('channel', ['steering', 'camber', 'yaw_moment', 'wheel_command'])
def test_outside_publisher_replaces_a_channel(tmp_path, procs, channel):
    """``--external CHANNEL`` waits for a default-QoS publisher; the plant applies its values.

    The command answers each state on its channel's ticks, stamped like the state (README). The
    plant's truth says what it took (docs/interfaces.md, PlantTruth); for the yaw moment, which
    the allocator serves, the WheelCommand says the demand it served.
    """
    out, n = tmp_path / 'run', 100
    sil = run_sil(procs, out, '--scenario', str(scenario(tmp_path, duration=n / 100)),
                  '--external', channel)
    procs.node('outside', 'command', channel)
    assert_completed(sil, out)
    bag = read_bag(out / 'bag')
    truth = bag['vehicle/truth']
    assert [ns(m.header.stamp) for m in truth] == [k * TICK_NS for k in range(n)]
    # Our node no longer publishes the channel: every message on it is the outside node's.
    topic, values = SENT[channel]
    sent = bag[topic]
    assert len(sent) == (n if channel == 'wheel_command' else n // 2)
    assert [values(m) for m in sent] == [value(channel, ns(m.header.stamp) * 1e-9)
                                         for m in sent]
    if channel == 'steering':
        assert [m.delta_cmd for m in truth] == [
            steer(tick_of(ns(m.header.stamp), MPC_NS)) for m in truth]
    elif channel == 'camber':
        assert [m.gamma_cmd for m in truth] == [
            camber(tick_of(ns(m.header.stamp), MPC_NS)) for m in truth]
    elif channel == 'yaw_moment':
        served = bag['control/wheel_command']
        assert len(served) == n
        assert [(m.delta_mz, m.fx_demand) for m in served] == [
            yaw_moment(tick_of(ns(m.header.stamp), MPC_NS)) for m in served]
        # The plant applies the allocator's torques, which serve the outside demand.
        applied = by_stamp(served)
        assert [list(m.torque_cmd) for m in truth] == [
            list(applied[ns(m.header.stamp)].torque) for m in truth]
    else:
        assert [list(m.torque_cmd) for m in truth] == [
            wheel_torque(ns(m.header.stamp) * 1e-9) for m in truth]
        # README: with the wheel command left to you, no allocator runs.
        assert not (out / 'logs' / 'arc_tvc_allocator.log').exists()


def recorder_pid(out: Path) -> int:
    """The pid of the run's recorder (each node of a run reads ``out/params.yaml``)."""
    params = str(out / 'params.yaml')
    for proc in Path('/proc').glob('[0-9]*'):
        try:
            args = (proc / 'cmdline').read_bytes().split(b'\0')
        except OSError:     # gone meanwhile
            continue
        if params.encode() in args and b'arc_tvc_sim.recorder' in args:
            return int(proc.name)
    pytest.fail(f'no recorder process of {params}')


def test_a_stalled_recorder_loses_nothing_a_keep_last_10_publisher_sent(tmp_path, procs):
    """docs/interfaces.md: in lockstep the plant runs at most 8 ticks ahead of the recorder.

    The outside wheel command keeps the ROS default history of 10. The recorder is stopped
    (SIGSTOP) for 2 s mid-run, longer than the whole run takes otherwise: the run waits for it,
    and the bag still holds every command sent.
    """
    out, n = tmp_path / 'run', 1000
    sil = run_sil(procs, out, '--scenario', str(scenario(tmp_path, duration=n / 100)),
                  '--external', 'wheel_command')
    procs.node('outside', 'command', 'wheel_command')
    deadline = time.monotonic() + 120.0
    while len(records(tmp_path / 'outside.jsonl')) < 50:
        assert time.monotonic() < deadline and sil.poll() is None, output(sil)
        time.sleep(0.01)
    pid = recorder_pid(out)
    os.kill(pid, signal.SIGSTOP)
    try:
        time.sleep(1.0)
        # The plant stopped within 8 ticks of what the recorder had written.
        held = len(records(tmp_path / 'outside.jsonl'))
        time.sleep(1.0)
        assert len(records(tmp_path / 'outside.jsonl')) == held
        assert held < n, 'the run did not wait for the stopped recorder'
    finally:
        os.kill(pid, signal.SIGCONT)
    assert_completed(sil, out)
    bag = read_bag(out / 'bag', 'control/wheel_command')
    assert [ns(m.header.stamp) for m in bag['control/wheel_command']] == [
        k * TICK_NS for k in range(n)]
    assert len(records(tmp_path / 'outside.jsonl')) == n


def test_an_environment_from_a_topic_acts_as_the_same_one_from_the_scenario_file(
        tmp_path, procs):
    """docs/plant.md, "Environment": an environment from a topic equals one from the file.

    An ``arc_tvc_msgs/Environment`` published latched before the run (stamped 0) gives the run
    of a scenario file with that grade and wind; one with a NaN grade is refused naming the
    field, never applied, and both are in the bag.
    """
    n = 100
    keys = {'duration': n / 100, 'speed_kmh': 80.0}
    from_file = tmp_path / 'file'
    sil = run_sil(procs, from_file, '--scenario', str(scenario(
        tmp_path, 'graded', environment={'grade': {'angle': [0.05]}, 'wind': [-5.0, 0.0]},
        **keys)), name='file')
    assert_completed(sil, from_file)
    outside = procs.node('environment', 'environment', '--grade', '0.05', '--wind', '-5',
                         '--bad')
    wait_line(outside, 'outside: up')
    from_topic = tmp_path / 'topic'
    sil = run_sil(procs, from_topic, '--scenario', str(scenario(tmp_path, 'level', **keys)),
                  name='topic')
    assert_completed(sil, from_topic)
    truth = [read_bag(out / 'bag', 'vehicle/truth')['vehicle/truth']
             for out in (from_file, from_topic)]
    assert len(truth[0]) == len(truth[1]) == n
    assert [list(m.fx) for m in truth[1]] == [list(m.fx) for m in truth[0]]
    assert [list(m.fz) for m in truth[1]] == [list(m.fz) for m in truth[0]]
    assert kpis(from_topic)['rejected_inputs']['plant'] == {'environment.grade:nonfinite': 1}
    recorded = read_bag(from_topic / 'bag', 'environment')['environment']
    assert [math.isnan(m.grade[0]) for m in recorded] == [True, False]
    log = (from_topic / 'logs' / 'arc_tvc_plant.log').read_text()
    assert 'environment: message rejected' in log and 'grade: must be finite' in log, log


# 2. Commands on the simulation clock are applied; on wall time they are refused.

@pytest.mark.parametrize('mode', ['lockstep', 'realtime'])
def test_commands_stamped_with_sim_time_now_are_applied(tmp_path, procs, mode):
    """A ``use_sim_time`` node stamping ``get_clock().now()`` is on the plant's clock."""
    out, n = tmp_path / 'run', 100
    sil = run_sil(procs, out, '--scenario', str(scenario(tmp_path, duration=n / 100)),
                  '--mode', mode, '--external', 'steering')
    procs.node('outside', 'command', 'steering', '--stamp', 'now')
    assert_completed(sil, out)
    truth = read_bag(out / 'bag', 'vehicle/truth')['vehicle/truth']
    sent = records(tmp_path / 'outside.jsonl')
    if mode == 'lockstep':
        # now() is /clock, which the plant publishes before each state: the state's stamp.
        assert all(r['stamp_ns'] == r['state_ns'] for r in sent)
        assert [m.delta_cmd for m in truth] == [
            steer(tick_of(ns(m.header.stamp), MPC_NS)) for m in truth]
    else:
        # The plant takes the latest command at each tick: every value it took is one the
        # outside node sent, and most of those sent were taken (each value is its tick's own;
        # on a loaded machine a command can be overtaken by the next before a tick).
        assert len(truth) >= n
        published = {r['value'][0] for r in sent}
        applied = {m.delta_cmd for m in truth}
        assert applied <= published
        assert len(applied) >= 0.5 * len(published)
    assert kpis(out)['rejected_inputs'] == {}


def clock_mismatch_lines(log: str, reason: str) -> list[str]:
    """Lines saying that a message was on another clock, other than the run's failure."""
    failure = reason.split(': ', 1)[1]
    return [line for line in log.splitlines()
            if 'not on one clock' in line and failure not in line]


@pytest.mark.parametrize('mode', ['lockstep', 'realtime'])
def test_commands_stamped_on_wall_time_are_refused_loudly(tmp_path, procs, mode):
    """README, "What happens when...": refused, said once, the run fails naming node and cure."""
    out = tmp_path / 'run'
    sil = run_sil(procs, out, '--scenario', str(scenario(tmp_path)), '--mode', mode,
                  '--external', 'steering', '--timeout', '3')
    procs.node('outside', 'command', 'steering', '--stamp', 'wall')
    assert wait_exit(sil) == 1, output(sil)
    state = status(out)
    assert state['status'] == 'failed'
    reason = state['reason']
    for said in ('outside_steering', 'not on one clock', 'use_sim_time:=true'):
        assert said in reason, reason
    assert re.search(r'1\d{9}\.\d+ s ahead', reason), reason  # the offset: wall time
    log = (out / 'logs' / 'arc_tvc_plant.log').read_text()
    assert len(clock_mismatch_lines(log, reason)) == 1, log
    assert kpis(out)['rejected_inputs']['plant'][
        'control/steering.header.stamp:wrong_clock'] >= 1
    plant_diagnostics = [s for m in read_bag(out / 'bag', 'diagnostics')['diagnostics']
                         for s in m.status if s.name.endswith('arc_tvc_plant')]
    assert any('use_sim_time:=true' in s.message for s in plant_diagnostics)
    assert any(kv.key == 'rejected/control/steering/header.stamp:wrong_clock'
               for s in plant_diagnostics for kv in s.values)


def test_bad_outside_commands_are_refused_naming_the_field_and_kept_in_the_bag(
        tmp_path, procs):
    """README, "What happens when...": NaN, out of limit, wrong frame, a truncated payload.

    Each MPC tick a bad steering message precedes the good one, stamped alike: each is
    rejected with a line naming the field, never applied, counted per field and kind; the bag
    keeps every message, bad ones included, and every state.
    """
    out, n = tmp_path / 'run', 100
    sil = run_sil(procs, out, '--scenario', str(scenario(tmp_path, duration=n / 100)),
                  '--external', 'steering')
    procs.node('outside', 'command', 'steering', '--bad')
    assert_completed(sil, out)
    sent = Counter(r['bad'] for r in records(tmp_path / 'outside.jsonl') if 'bad' in r)
    ticks = n // 2
    assert sent == {'truncated': 1, **{kind: sum(BAD[k % len(BAD)] == kind for k in range(ticks))
                                        for kind in BAD if kind}}
    undecodable = Counter()
    bag = read_bag(out / 'bag', undecodable=undecodable)
    truth = bag['vehicle/truth']
    assert [ns(m.header.stamp) for m in truth] == [k * TICK_NS for k in range(n)]
    # Never applied: the plant took each tick's good command, the one sent after the bad.
    assert [m.delta_cmd for m in truth] == [
        steer(tick_of(ns(m.header.stamp), MPC_NS)) for m in truth]
    field = {'nonfinite': 'delta_f', 'out_of_range': 'delta_f', 'wrong_frame': 'header.frame_id'}
    assert kpis(out)['rejected_inputs'] == {'plant': {
        f'control/steering.{field[kind]}:{kind}': count
        for kind, count in sent.items() if kind != 'truncated'}}
    # Nothing lost: the bag has every message sent and every state; the truncated payload is
    # kept and skipped by its readers, counted in status.json.
    assert len(bag['control/steering']) == ticks + sum(
        c for kind, c in sent.items() if kind != 'truncated')
    assert undecodable == {'control/steering': 1}
    assert {t.lstrip('/'): c for t, c in status(out)['undecodable_messages'].items()} == {
        'control/steering': 1}
    assert [ns(m.header.stamp) for m in bag['vehicle/state']] == [
        k * TICK_NS for k in range(n)]
    assert len(bag['control/wheel_command']) == n and len(bag['control/camber']) == ticks
    assert status(out)['data_gaps'] == {}
    # Said in one line each, naming topic and field (throttled: not one a message).
    log = (out / 'logs' / 'arc_tvc_plant.log').read_text().splitlines()
    said = [line for line in log if 'control/steering: message rejected' in line]
    assert said, log
    for line in said:
        assert re.search(r'message rejected \((delta_f|header\.frame_id): [^()]+\)$', line), line


def test_run_without_the_outside_publisher_fails_naming_the_topic(tmp_path, procs):
    """docs/sil.md: a topic with no publisher keeps the node from starting; run_sil names it."""
    out = tmp_path / 'run'
    sil = run_sil(procs, out, '--scenario', str(scenario(tmp_path)), '--external', 'steering',
                  '--ready-timeout', '20')
    assert wait_exit(sil) == 1, output(sil)
    assert status(out)['status'] == 'failed'
    assert 'control/steering' in status(out)['reason'], status(out)


# 3. Steering as an Ackermann command.

def test_ackermann_command_replaces_the_steering(tmp_path, procs):
    """``ackermann_msgs/AckermannDriveStamped`` on ``control/ackermann``: its steering angle."""
    out, n = tmp_path / 'run', 100
    sil = run_sil(procs, out, '--scenario', str(scenario(tmp_path, duration=n / 100)),
                  '--external', 'steering')
    procs.node('outside', 'command', 'ackermann')
    assert_completed(sil, out)
    bag = read_bag(out / 'bag', 'vehicle/truth', 'control/ackermann', 'control/steering')
    truth = bag['vehicle/truth']
    assert len(truth) == n
    # steering_angle is a float32 field: the plant takes the value as it travelled.
    assert [m.delta_cmd for m in truth] == [
        float(np.float32(steer(tick_of(ns(m.header.stamp), MPC_NS)))) for m in truth]
    assert len(bag['control/ackermann']) == n // 2
    assert bag['control/steering'] == []


# 4. Listeners of your own.

def test_listeners_receive_every_state_of_every_lockstep_run(tmp_path, procs):
    """README: a listener matched before the first state, delaying and changing nothing.

    Two listeners of ours and examples/listener.py are up before the first of two runs, a third
    joins 1 s after ``run_sil`` started (README, "What happens when...": 2 s before and 1 s
    after); each receives every state of each run it was up for, and the runs are equal.
    """
    listener = procs.node('listener', 'listen', '--depth', '1000')
    mine = procs.start('example', sys.executable, str(EXAMPLES / 'listener.py'))
    wait_line(listener, 'outside: up')
    n, bags = 100, []
    for run in ('first', 'second'):
        out = tmp_path / run
        sil = run_sil(procs, out, '--scenario', str(scenario(tmp_path, duration=n / 100)),
                      name=f'run_sil_{run}')
        if run == 'first':
            time.sleep(1.0)
            late = procs.node('late', 'listen', '--depth', '1000')
        assert_completed(sil, out)
        bags.append(assert_bag_complete(out, n))
    for proc in (listener, late, mine):
        stop_process(proc)
    runs = [[(ns(m.header.stamp), m.x, m.y, m.vx) for m in bag['vehicle/state']]
            for bag in bags]
    assert runs[0] == runs[1]   # lockstep: the listeners changed nothing
    for name in ('listener', 'late'):
        heard = [(r['stamp_ns'], r['x'], r['y'], r['vx'])
                 for r in records(tmp_path / f'{name}.jsonl') if r['topic'] == 'vehicle/state']
        assert heard == runs[0] + runs[1], name
    said = output(mine)
    assert f'{2 * n} states received' in said, said
    assert said.count('t = 0 s: x     0.0 m') == 2, said


def test_listener_with_incompatible_qos_is_warned_about_and_not_waited_for(tmp_path, procs):
    """Transient local on ``vehicle/state``: one warning naming topic and policy, no wait."""
    listener = procs.node('listener', 'listen', '--durability', 'transient_local')
    wait_line(listener, 'outside: up')
    out, n = tmp_path / 'run', 100
    # A start gate waiting for the listener would fail the run after --ready-timeout.
    sil = run_sil(procs, out, '--scenario', str(scenario(tmp_path, duration=n / 100)),
                  '--ready-timeout', '30')
    assert_completed(sil, out)
    assert_bag_complete(out, n)
    warnings = [line for log in sorted((out / 'logs').glob('*.log'))
                for line in log.read_text().splitlines()
                if '/vehicle/state' in line and 'DURABILITY' in line]
    assert len(warnings) == 1, warnings
    assert 'incompatible' in warnings[0]
    assert records(tmp_path / 'listener.jsonl') == []


# 5. The nodes started by hand, realtime.

def node_params(tmp_path: Path, duration: float) -> dict[str, Path]:
    """Parameters files of the three nodes (docs/parameters.md), realtime."""
    sections = {
        'plant': ('arc_tvc_plant', {'mode': 'realtime', 'duration': duration, 'speed': SPEED,
                                    'mu': 0.5, 'mu_estimate': 0.5, 'timeout': 60.0}),
        'mpc': ('arc_tvc_mpc', {'mode': 'realtime', 'speed': SPEED}),
        'allocator': ('arc_tvc_allocator', {'mode': 'realtime'}),
    }
    files = {}
    for key, (node, params) in sections.items():
        files[key] = tmp_path / f'{key}.yaml'
        files[key].write_text(yaml.safe_dump({node: {'ros__parameters': params}}))
    return files


def assert_held_then_run(states: list[dict], duration: float) -> None:
    """States at the initial pose and the clock at 0, then the run to its end."""
    held = [s for s in states if s['stamp_ns'] == 0]
    assert held, 'no state of the held car'
    assert all((s['x'], s['y'], s['psi'], s['vx']) == (0.0, 0.0, 0.0, SPEED) for s in held)
    stamps = [s['stamp_ns'] for s in states]
    assert stamps == sorted(stamps)
    assert stamps[:len(held)] == [0] * len(held)
    run = [s for s in states if s['stamp_ns'] > 0]
    assert run[-1]['stamp_ns'] == round(duration * 1e9)
    assert run[-1]['x'] > 0.9 * SPEED * duration


def test_hand_started_plant_holds_the_car_until_every_input_is_live(tmp_path, procs):
    """Held at the initial state until every input is live, then the run (README).

    Plant, then MPC, then a wheel-command node of the user's that has not sent yet: the car is
    held; then our allocator: the run proceeds.
    """
    duration = 1.5
    files = node_params(tmp_path, duration)
    listener = procs.node('listener', 'listen', '--depth', '1000')
    plant = procs.start('plant', str(SCRIPTS / 'run_plant'), '--params', str(files['plant']))
    mpc = procs.start('mpc', str(SCRIPTS / 'run_mpc'), '--params', str(files['mpc']))
    wait_line(mpc, 'arc_tvc: ready arc_tvc_mpc')
    # Until a wheel-command publisher exists the plant does not start: nothing is published.
    assert records(tmp_path / 'listener.jsonl') == []
    procs.node('silent', 'command', 'wheel_command', '--stamp', 'silent')
    wait_line(plant, 'arc_tvc: ready arc_tvc_plant')
    deadline = time.monotonic() + 60.0
    while len(records(tmp_path / 'listener.jsonl')) < 100:  # a second of the held car
        assert time.monotonic() < deadline and plant.poll() is None, output(plant)
        time.sleep(0.1)
    held = records(tmp_path / 'listener.jsonl')
    assert {s['stamp_ns'] for s in held} == {0}, 'the clock moved without a wheel command'
    procs.start('allocator', str(SCRIPTS / 'run_allocator'), '--params',
                str(files['allocator']))
    assert wait_exit(plant, 60.0) == 0, output(plant)
    assert 'arc_tvc: done\n' in output(plant)
    stop_process(listener)
    assert_held_then_run(records(tmp_path / 'listener.jsonl'), duration)


def test_hand_started_nodes_in_another_order(tmp_path, procs):
    """Allocator, MPC, then the plant: each activates once its peers are there."""
    duration = 1.5
    files = node_params(tmp_path, duration)
    listener = procs.node('listener', 'listen', '--depth', '1000')
    procs.start('allocator', str(SCRIPTS / 'run_allocator'), '--params',
                str(files['allocator']))
    procs.start('mpc', str(SCRIPTS / 'run_mpc'), '--params', str(files['mpc']))
    plant = procs.start('plant', str(SCRIPTS / 'run_plant'), '--params', str(files['plant']))
    assert wait_exit(plant, 90.0) == 0, output(plant)
    assert 'arc_tvc: done\n' in output(plant)
    stop_process(listener)
    assert_held_then_run(records(tmp_path / 'listener.jsonl'), duration)


# 6. An outside path, with a speed profile or without.

def test_mpc_follows_a_default_qos_path_of_an_outside_planner(tmp_path, procs):
    """``--path topic``: ``nav_msgs/Path`` from a volatile keep-last-10 publisher at 2 Hz.

    The car converges to the path's line at the scenario's speed (a Path has no speeds); a
    trajectory with a speed profile: ``test_example_planner_lane_change_with_speed_profile``.
    """
    offset, duration = 1.0, 4.0
    out = tmp_path / 'run'
    sil = run_sil(procs, out, '--scenario',
                  str(scenario(tmp_path, duration=duration, mu=0.85, kpi_window_x=[35.0, 50.0])),
                  '--path', 'topic')
    procs.node('planner', 'path', '--offset', str(offset))
    assert_completed(sil, out)
    states = read_bag(out / 'bag', 'vehicle/state')['vehicle/state']
    last = [s for s in states if ns(s.header.stamp) >= (duration - 1.0) * 1e9]
    # Started 1 m off the line: within 5 cm of it after 3 s (0.017 m measured), the speed held
    # within 2 % (0.8 % measured: the MPC's speed loop, which the path leaves alone).
    assert max(abs(s.y - offset) for s in last) < 0.05
    assert all(abs(s.vx - SPEED) < 0.02 * SPEED for s in last)
    # The KPIs are computed against the outside path (README), not the scenario's DLC, whose
    # centre line is 1 m away in the KPI window (0.026 m measured).
    assert kpis(out)['e_y_rms_m'] < 0.05

# 7. Replay of a realtime run.

def test_replay_of_a_realtime_run(tmp_path, procs):
    """Record a realtime run; replay it plain, then with fresh controllers in realtime.

    ``scripts/replay BAG`` feeds a sim-time listener the states and /clock; ``--realtime``
    reports per command topic the stamps stepped on again and the identical commands.
    """
    out = tmp_path / 'run'
    sil = run_sil(procs, out, '--scenario', str(scenario(tmp_path, duration=1.5)),
                  '--mode', 'realtime')
    assert_completed(sil, out)
    recorded = read_bag(out / 'bag')
    recorded_log_ns = log_times(out / 'bag', 'vehicle/state')

    listener = procs.node('listener', 'listen', '--depth', '1000', '--clock')
    wait_line(listener, 'outside: up')
    # Named in wait_for (as for ros2 bag play one would wait with --delay): the replay starts
    # once the listener is matched, so it gets every recorded state and /clock, in order,
    # with the recorded values. Unnamed, it missed the first 0.11-0.76 s in 2 of 2 runs.
    replay = procs.start('replay', str(SCRIPTS / 'replay'), str(out / 'bag'), '--ros-args',
                         '-p', "wait_for:=['vehicle/state=outside_listener',"
                         "'/clock=outside_listener']")
    assert wait_exit(replay, 120.0) == 0, output(replay)
    stop_process(listener)
    heard = records(tmp_path / 'listener.jsonl')
    states = [r for r in heard if r['topic'] == 'vehicle/state']
    replayed = recorded['vehicle/state']
    assert [r['stamp_ns'] for r in states] == [ns(s.header.stamp) for s in replayed], (
        f'missed {len(recorded["vehicle/state"]) - len(states)} states')
    assert [r['x'] for r in states] == [s.x for s in replayed]
    clocks = [r['stamp_ns'] for r in heard if r['topic'] == '/clock']
    assert clocks == [ns(c.clock) for c in recorded['clock']][-len(clocks):]
    # On use_sim_time the listener's clock is the replayed /clock (not wall time, 1.7e9 s
    # away); a state may trail the /clock of later ticks when the machine stalls.
    lag = [abs(r['now_ns'] - r['stamp_ns']) for r in states]
    assert max(lag) < 500_000_000 and np.median(lag) <= TICK_NS, lag
    # With the recorded spacing: a realtime bag's log times are its receive times.
    span_ns = recorded_log_ns[-1] - recorded_log_ns[-len(states)]
    assert states[-1]['wall'] - states[0]['wall'] == pytest.approx(span_ns * 1e-9, abs=0.3)

    again = tmp_path / 'again'
    rerun = procs.start('replay_realtime', str(SCRIPTS / 'replay'), str(out / 'bag'),
                        '--realtime', str(again))
    assert wait_exit(rerun, 120.0) == 0, output(rerun)
    report = {m[1]: (int(m[2]), int(m[3]), int(m[4])) for m in re.finditer(
        r'^\s*(\S+)\s+(\d+) of (\d+) recorded stamps rerun, (\d+) of them identical$',
        output(rerun), re.MULTILINE)}
    assert set(report) == {'control/steering', 'control/camber', 'control/yaw_moment',
                           'control/wheel_command', 'control/mpc_status'}, output(rerun)
    replayed = read_bag(again / 'bag')
    for topic, (rerun_n, total, _) in report.items():
        # The report counts what the two bags hold.
        old, new = by_stamp(recorded[topic]), by_stamp(replayed[topic])
        assert (total, rerun_n) == (len(old), len(old.keys() & new.keys())), (topic, report)
    old, new = by_stamp(recorded['control/steering']), by_stamp(replayed['control/steering'])
    assert report['control/steering'][2] == sum(
        old[t].delta_f == new[t].delta_f for t in old.keys() & new.keys())
    # docs/sil.md, "Replay": the MPC steps on the same states with the same history, so its
    # commands are the recorded ones, as long as the recorded MPC did not pass over a state
    # (a stall of the loaded machine, 2 to 3 in 75 steps seen, which no replay repeats): over
    # the steps both runs took on the same stamps from the start, every command is identical.
    old_steps = [ns(m.header.stamp) for m in recorded['control/steering']]
    new_steps = [ns(m.header.stamp) for m in replayed['control/steering']]
    same = next((i for i, (a, b) in enumerate(zip(old_steps, new_steps)) if a != b),
                min(len(old_steps), len(new_steps)))
    assert same >= 5, (old_steps, new_steps)   # 100 ms: a start, not a stall, diverged
    for topic, values in (('control/steering', lambda m: m.delta_f),
                          ('control/camber', lambda m: m.gamma_r),
                          ('control/yaw_moment', lambda m: (m.delta_mz, m.fx_demand))):
        assert ([values(m) for m in recorded[topic][:same]]
                == [values(m) for m in replayed[topic][:same]]), topic
    for topic in ('control/steering', 'control/camber', 'control/yaw_moment',
                  'control/mpc_status'):
        assert report[topic][2] >= same, (topic, report[topic], same)
    # The allocator on those ticks: the demand of its state or the one 20 ms before (docs).
    end_ns = old_steps[same] if same < len(old_steps) else float('inf')
    old_wheel = {t: list(m.torque) for t, m in by_stamp(recorded['control/wheel_command']).items()
                 if t < end_ns}
    new_wheel = {t: list(m.torque)
                 for t, m in by_stamp(replayed['control/wheel_command']).items()}
    same_wheel = sum(new_wheel.get(t) == torque for t, torque in old_wheel.items())
    assert same_wheel >= len(old_wheel) // 2, (same_wheel, len(old_wheel))
    assert (again / 'bag' / 'metadata.yaml').exists()


# 8. The examples, as the README runs them.

def example(procs: Procs, name: str) -> subprocess.Popen:
    return procs.start(name, sys.executable, str(EXAMPLES / f'{name}.py'))


def test_example_pure_pursuit_passes_the_wet_course(tmp_path, procs):
    """README: ``run_sil --scenario dlc_60_wet --external steering`` + pure_pursuit.py."""
    out = tmp_path / 'run'
    sil = run_sil(procs, out, '--scenario', 'dlc_60_wet', '--external', 'steering')
    example(procs, 'pure_pursuit')
    assert_completed(sil, out)
    result = kpis(out)
    assert result['cones_hit'] == 0
    assert not result['spin_out']
    assert round(result['e_y_rms_m'], 3) == 0.081  # the figure the README quotes


def test_example_planner_lane_change_with_speed_profile(tmp_path, procs):
    """README: ``run_sil --scenario dlc_60_wet --path topic`` + planner.py: 3.5 m, 60 -> 45."""
    out = tmp_path / 'run'
    sil = run_sil(procs, out, '--scenario', 'dlc_60_wet', '--path', 'topic')
    example(procs, 'planner')
    assert_completed(sil, out)
    states = read_bag(out / 'bag', 'vehicle/state')['vehicle/state']
    after = [s for s in states if s.x > 160.0]  # 40 m past the end of the lane change
    assert after and max(abs(s.y - 3.5) for s in after) < 0.05
    assert states[0].vx == pytest.approx(60.0 / 3.6)
    assert abs(states[-1].vx - 45.0 / 3.6) < 0.1 * (15.0 / 3.6)
    assert kpis(out)['e_y_rms_m'] < 0.1  # against the planner's path


# The node scripts' own usage (their docstrings: ``scripts/run_plant [--params FILE] ...``).

@pytest.mark.parametrize('script', ['run_plant', 'run_mpc', 'run_allocator', 'record'])
def test_node_scripts_answer_help_with_their_usage(procs, script):
    """``--help`` prints the usage and exits 0 without starting a node, as run_sil's does."""
    proc = procs.start(script, str(SCRIPTS / script), '--help')
    try:
        rc = proc.wait(timeout=20.0)
    except subprocess.TimeoutExpired:
        stop_process(proc)
        pytest.fail(f'{script} --help still running after 20 s (a node started):\n'
                    f'{output(proc)}')
    said = output(proc)
    assert rc == 0, said
    assert f'scripts/{script}' in said and 'Traceback' not in said, said
