"""The graph as part of a larger stack: determinism, replay, external nodes, realtime, failures."""

import contextlib
import select
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml
from procs import stop_process

from arc_tvc_ros import topics as tp
from arc_tvc_sim.bag import (
    TOPICS,
    WALL_TIME_TOPICS,
    compare_payloads,
    data_gaps,
    payloads,
    read_bag,
    read_messages,
)
from arc_tvc_sim.core.scenario import load_scenario, scenario_dir
from arc_tvc_sim.graph import GraphError, node_parameters, replay_parameters, run_graph, without

pytestmark = [pytest.mark.ros, pytest.mark.slow]

CONFIG = 'afs_tvc_ac'
DETERMINISTIC = [t for t in TOPICS
                 if t not in (*WALL_TIME_TOPICS, tp.ACKERMANN, tp.ENVIRONMENT)]
"""Every topic our graph publishes but the wall-clock ones (the Ackermann and environment
inputs are outside nodes')."""
EXTERNAL = Path(__file__).with_name('external_nodes.py')


def short_scenario(tmp_path: Path, duration: float, name: str = 'short_wet') -> Path:
    """dlc_60_wet cut to ``duration`` seconds, as a scenario file."""
    data = yaml.safe_load((scenario_dir() / 'dlc_60_wet.yaml').read_text())
    data.update(name=name, duration=duration)
    path = tmp_path / f'{name}.yaml'
    path.write_text(yaml.safe_dump(data))
    return path


@contextlib.contextmanager
def external(*args: str):
    """An external node process (tests/external_nodes.py) for the duration of the block."""
    proc = subprocess.Popen([sys.executable, str(EXTERNAL), *args], stdout=subprocess.PIPE,
                            text=True)
    try:
        yield proc
    finally:
        stop_process(proc)


def wait_external_ready(proc: subprocess.Popen, timeout: float = 60.0) -> None:
    """Block until the external node prints that its endpoints are matched."""
    deadline = time.monotonic() + timeout
    while True:
        left = deadline - time.monotonic()
        assert left > 0 and proc.poll() is None, 'the external node never got matched'
        if select.select([proc.stdout], [], [], min(left, 0.5))[0]:
            if proc.stdout.readline().startswith(tp.READY_LINE):
                return


@pytest.fixture(scope='module')
def recorded(tmp_path_factory):
    """Two lockstep runs of the same short scenario, and a lockstep replay of the first."""
    tmp = tmp_path_factory.mktemp('stack')
    scenario = load_scenario(short_scenario(tmp, 3.0))
    bags = []
    for i in range(2):
        out = tmp / f'run{i}'
        run_graph(node_parameters(scenario, CONFIG, bag=out / 'bag'), out)
        bags.append(out / 'bag')
    out = tmp / 'replay'
    run_graph(replay_parameters(scenario, CONFIG, bags[0], out / 'bag'), out)
    return bags[0], bags[1], out / 'bag'


def test_two_lockstep_runs_record_identical_payloads_in_the_same_order(recorded):
    first, second, _ = recorded
    a, b = payloads(first), payloads(second)
    assert compare_payloads(a, b, DETERMINISTIC) == {t: 'identical' for t in DETERMINISTIC}


def test_record_replay_rerecord_gives_the_same_payloads(recorded):
    first, _, replayed = recorded
    a, b = payloads(first), payloads(replayed)
    assert compare_payloads(a, b, DETERMINISTIC) == {t: 'identical' for t in DETERMINISTIC}


def test_mpc_follows_a_path_published_by_an_external_planner(tmp_path):
    scenario = load_scenario(short_scenario(tmp_path, 4.0))
    params = node_parameters(scenario, CONFIG, bag=tmp_path / 'bag')
    params['arc_tvc_mpc']['ros__parameters']['path'] = 'topic'
    with external('path', '1.5'):
        run_graph(params, tmp_path)
    y = np.array([m.y for _, _, m in read_messages(tmp_path / 'bag', ['/vehicle/state'])])
    assert y[0] == 0.0
    assert abs(y[-1] - 1.5) < 0.1   # the DLC reference is still at y = 0 there (x ~ 67 m)


def test_a_path_republished_by_a_replanner_changes_nothing(tmp_path):
    """The same path sent again every 50 ms: the MPC keeps its inputs and models (set_path).

    The planner never goes quiet, so the recorder's drain must end on its own (DRAIN_MAX):
    otherwise the graph kills it and the bag has no summary to read.
    """
    scenario = load_scenario(short_scenario(tmp_path, 3.0))
    bags = {}
    for name, args in (('once', ()), ('republished', ('0.05',))):
        params = node_parameters(scenario, CONFIG, bag=tmp_path / name / 'bag')
        params['arc_tvc_mpc']['ros__parameters']['path'] = 'topic'
        with external('path', '1.5', *args):
            run_graph(params, tmp_path / name)
        bags[name] = payloads(tmp_path / name / 'bag')
    assert len(bags['republished'][tp.PATH]) > 10 * len(bags['once'][tp.PATH])
    control = [tp.STATE, tp.STEERING, tp.CAMBER, tp.YAW_MOMENT, tp.WHEEL_COMMAND]
    assert compare_payloads(bags['once'], bags['republished'], control) == {
        t: 'identical' for t in control}


def test_10000_pose_paths_sent_every_half_second_never_stall_the_realtime_control_step(
        tmp_path):
    """The MPC reads and prepares each new path off its step.

    No input of the plant or the allocator goes stale, and the car follows the newest path.
    """
    scenario = load_scenario(short_scenario(tmp_path, 6.0))
    params = node_parameters(scenario, CONFIG, 'realtime', tmp_path / 'bag')
    params['arc_tvc_mpc']['ros__parameters']['path'] = 'topic'
    with external('path', '1.5', '0.5', '10000'):
        run_graph(params, tmp_path)
    bag = tmp_path / 'bag'
    paths = sum(1 for _ in read_messages(bag, [f'/{tp.PATH}']))
    diagnostics = {}
    for _, _, msg in read_messages(bag, ['/diagnostics']):
        # Not the last ones, sent after the plant had stopped at the end of the run.
        if msg.header.stamp.sec < scenario.duration - 0.5:
            for status in msg.status:
                diagnostics.setdefault(status.name, []).append(
                    {kv.key: kv.value for kv in status.values})
    last = {node: values[-1] for node, values in diagnostics.items()}
    print(f'{paths} paths of 10,000 poses; MPC step max '
          f'{float(last["arc_tvc_mpc"]["compute_max_s"]) * 1e3:.1f} ms')
    assert paths >= 10
    for node, inputs in (('arc_tvc_plant', (tp.STEERING, tp.CAMBER, tp.WHEEL_COMMAND)),
                         ('arc_tvc_allocator', (tp.YAW_MOMENT,))):
        for values in diagnostics[node][1:]:      # the first one may precede the first command
            for topic in inputs:
                assert values[f'stale/{topic}'] == 'false', (node, topic, values)
    assert 'rejected/' not in ' '.join(last['arc_tvc_mpc'])
    y = np.array([m.y for _, _, m in read_messages(bag, ['/vehicle/state'])])
    assert abs(y[-1] - 1.5) < 0.1


def test_plant_obeys_an_external_node_that_replaces_the_mpc(tmp_path):
    scenario = load_scenario(short_scenario(tmp_path, 2.0))
    params = without(node_parameters(scenario, CONFIG, bag=tmp_path / 'bag'), 'arc_tvc_mpc')
    with external('steer', '0.02'):
        run_graph(params, tmp_path)
    states = [m for _, _, m in read_messages(tmp_path / 'bag', ['/vehicle/state'])]
    assert len(states) == 200
    np.testing.assert_allclose(states[-1].delta_f, 0.02, atol=1e-4)
    assert states[-1].r > 0.1   # steered left: counter-clockwise


def test_lockstep_run_fails_naming_the_silent_node(tmp_path):
    scenario = load_scenario(short_scenario(tmp_path, 2.0))
    params = without(node_parameters(scenario, CONFIG, timeout=2.0), 'arc_tvc_mpc')
    with external('steer', '0.0', '5'), pytest.raises(GraphError) as err:
        run_graph(params, tmp_path)
    message = str(err.value)
    assert 'lockstep tick 10 (t = 0.100 s)' in message
    assert 'control/steering' in message and 'external_steering' in message


def test_realtime_run_reports_compute_time_and_deadlines_in_diagnostics_and_bag(tmp_path):
    scenario = load_scenario(short_scenario(tmp_path, 10.0))
    wall = run_graph(node_parameters(scenario, CONFIG, 'realtime', tmp_path / 'bag'), tmp_path)
    assert wall >= 10.0
    diagnostics, steps = {}, {}
    for topic, _, msg in read_messages(tmp_path / 'bag', ['/diagnostics', '/timing']):
        if topic == '/diagnostics':
            for status in msg.status:
                diagnostics[status.name] = {kv.key: kv.value for kv in status.values}
        else:
            steps[msg.node] = steps.get(msg.node, 0) + 1
    assert set(diagnostics) == {'arc_tvc_plant', 'arc_tvc_mpc', 'arc_tvc_allocator'}
    for values in diagnostics.values():
        assert {'compute_p50_s', 'compute_p99_s', 'compute_max_s',
                'deadline_misses'} <= set(values)
        assert float(values['compute_p50_s']) > 0.0
    assert any(key.startswith(f'deadline_misses/{tp.STATE}') for key in
               diagnostics['arc_tvc_mpc'])
    # The weave at 60 km/h stays inside the MPC's precomputed speed schedule.
    assert diagnostics['arc_tvc_mpc']['schedule_misses'] == '0'
    # The plant makes its 1000 ticks; the controllers' 100 / 50 Hz wall timers step while the
    # state is fresh: within 20 % of their rates over the run's wall time.
    assert steps['arc_tvc_plant'] == 1000
    assert 0.8 * 100 * wall <= steps['arc_tvc_allocator'] <= 1.2 * 100 * wall
    assert 0.8 * 50 * wall <= steps['arc_tvc_mpc'] <= 1.2 * 50 * wall
    # A clean realtime run loses nothing: no gap in any periodic topic or step counter.
    assert data_gaps(read_bag(tmp_path / 'bag'), scenario.rates, lockstep=False,
                     duration=scenario.duration) == {}
