"""The SIL graph in lockstep: plant, MPC, allocator and recorder as separate processes."""

import dataclasses
import json
import subprocess
import sys
from collections import Counter

import numpy as np
import pytest
import yaml
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
from rosbags.highlevel import AnyReader

from arc_tvc_core.vehicle import WHEELS, load_vehicle
from arc_tvc_plant.core.environment import Environment
from arc_tvc_sim.bag import bag_to_log, read_messages
from arc_tvc_sim.core.harness import run_closed_loop
from arc_tvc_sim.core.kpis import compute_kpis
from arc_tvc_sim.core.scenario import load_scenario, scenario_dir
from arc_tvc_sim.graph import node_parameters, run_graph
from arc_tvc_sim.sil import run_sil

pytestmark = [pytest.mark.ros, pytest.mark.slow]

CONFIG = 'afs_tvc_ac'
TIMING_COLUMNS = {'mpc_time', 'alloc_time'}   # wall-clock compute times: differ run to run
RUN_KEYS = {'git_revision', 'exec_time', 'backend', 'mode', 'wall_time_s', 'run_status',
            'failure'}   # not results


@pytest.fixture(scope='module', params=['dlc_60_wet', 'dlc_140_dry', 'dlc_60_wet_rl_motor_fail'])
def scenario(request):
    return request.param


@pytest.fixture(scope='module')
def run(tmp_path_factory, scenario):
    out = tmp_path_factory.mktemp(scenario)
    result = run_sil(scenario, CONFIG, 'lockstep', out, show=lambda _: None)
    return out, result


@pytest.fixture(scope='module')
def harness(scenario):
    return run_closed_loop(load_scenario(scenario), CONFIG)


def expected_counts(scenario) -> dict[str, int]:
    """Messages per topic of a complete lockstep run of ``scenario``."""
    n = round(scenario.duration * scenario.rates.allocator_hz)
    n_mpc = -(-n // scenario.rates.ticks_per_mpc)   # MPC ticks 0, tpm, 2 tpm, ... < n
    return {'/clock': n + 1, '/vehicle/state': n, '/vehicle/odom': n,
            '/control/wheel_command': n, '/control/steering': n_mpc,
            '/control/camber': n_mpc, '/control/yaw_moment': n_mpc,
            '/control/mpc_status': n_mpc, '/planning/path': 1,
            '/timing': n + n + n_mpc}


def test_lockstep_run_completes_with_bag_kpis_and_report(run, scenario):
    out, result = run
    assert (out / 'bag' / 'metadata.yaml').is_file()
    assert (out / 'kpis.json').is_file() and (out / 'report.md').is_file()
    assert result['kpis']['finite']
    assert result['kpis']['duration_s'] == pytest.approx(load_scenario(scenario).duration)
    # Nothing missing, nothing undecodable: the lockstep stamps are checked exactly.
    status = json.loads((out / 'status.json').read_text())
    assert status['status'] == 'completed'
    assert status['data_gaps'] == result['kpis']['data_gaps'] == {}
    assert status['undecodable_messages'] == result['kpis']['undecodable_messages'] == {}


def test_bag_opens_with_rosbags_with_the_expected_count_per_topic(run, scenario):
    out, _ = run
    with AnyReader([out / 'bag']) as reader:
        counts = Counter(conn.topic for conn, _, _ in reader.messages())
        decoded = {conn.topic: reader.deserialize(raw, conn.msgtype)
                   for conn, _, raw in reader.messages()}
    sc = load_scenario(scenario)
    expected = expected_counts(sc)
    assert {t: counts[t] for t in expected} == expected
    assert counts['/diagnostics'] >= 3   # one per node per wall second, at least one each
    last = decoded['/vehicle/state'].header.stamp
    assert last.sec + last.nanosec * 1e-9 == pytest.approx(sc.duration - 0.01)


def test_bag_opens_with_the_mcap_reader_and_decodes_every_message(run, scenario):
    out, _ = run
    counts = Counter()
    with (out / 'bag' / 'bag.mcap').open('rb') as stream:
        reader = make_reader(stream, decoder_factories=[DecoderFactory()])
        for _, channel, _, msg in reader.iter_decoded_messages():
            counts[channel.topic] += 1
            if channel.topic == '/control/wheel_command':
                assert len(msg.torque) == 4
    expected = expected_counts(load_scenario(scenario))
    assert {t: counts[t] for t in expected} == expected


def test_lockstep_log_equals_the_in_process_harness(run, harness):
    out, _ = run
    assert_log_equals(bag_to_log(out / 'bag'), harness.log)


def test_kpis_from_the_bag_equal_those_of_the_in_process_harness(run, harness, scenario):
    out, result = run
    sc = load_scenario(scenario)
    ref = compute_kpis(harness.log, sc, CONFIG, harness.path, sc.vehicle(load_vehicle()))
    kpis = json.loads((out / 'kpis.json').read_text())
    assert {k: v for k, v in kpis.items() if k not in RUN_KEYS} == {
        k: v for k, v in json.loads(json.dumps(ref)).items() if k not in RUN_KEYS}


def assert_log_equals(log, ref) -> None:
    assert log['t'].shape == ref['t'].shape
    for name, value in ref.items():
        if name in TIMING_COLUMNS:
            np.testing.assert_array_equal(np.isnan(log[name]), np.isnan(value), err_msg=name)
            continue
        np.testing.assert_allclose(np.asarray(log[name], dtype=float),
                                   np.asarray(value, dtype=float), rtol=0.0, atol=1e-9,
                                   err_msg=name)


def test_the_graph_applies_the_scenario_faults_and_its_kpis_list_them(run, scenario):
    out, result = run
    sc = load_scenario(scenario)
    kpis = result['kpis']
    assert not kpis['spin_out']
    assert [(f['type'], f['wheel'], f['t_s']) for f in kpis['faults']] == [
        ('motor_failure', f.wheel, f.t) for f in sc.faults.motor_failures]
    # The allocator marks the failed motor from its time on, the plant's motor gives nothing.
    failed = {f.wheel: f.t for f in sc.faults.motor_failures}
    commands = [(t * 1e-9, m) for _, t, m in read_messages(out / 'bag',
                                                           ['/control/wheel_command'])]
    for i, wheel in enumerate(WHEELS):
        t_fail = failed.get(wheel, np.inf)
        assert [m.failed[i] for _, m in commands] == [t >= t_fail - 1e-9 for t, _ in commands]
    log = bag_to_log(out / 'bag')
    for wheel, t_fail in failed.items():
        after = log['t'] >= t_fail - 1e-9
        assert after.sum() > 100
        assert np.all(log['torque_cmd'][after, WHEELS.index(wheel)] == 0.0)
        assert np.all(log['motor_torque'][after, WHEELS.index(wheel)] == 0.0)


def test_every_kind_of_fault_in_the_graph_equals_the_in_process_harness(tmp_path):
    """A motor failure, a stuck camber, a split-mu section and a mu step, in 3 s."""
    data = yaml.safe_load((scenario_dir() / 'dlc_60_wet.yaml').read_text())
    data.update(name='all_faults', duration=3.0, faults={
        'motor_failures': [{'wheel': 'fr', 't': 1.0}], 'camber_stuck': {'t': 1.5},
        'split_mu': {'x': [5.0, 25.0], 'mu_left': 0.5, 'mu_right': 0.3},
        'mu_step': {'x': 30.0, 'mu': 0.4}})
    path = tmp_path / 'all_faults.yaml'
    path.write_text(yaml.safe_dump(data))
    sc = load_scenario(path)
    run_graph(node_parameters(sc, CONFIG, bag=tmp_path / 'bag'), tmp_path)
    ref = run_closed_loop(sc, CONFIG).log
    # Each fault acts (in process): the camber is held, the FR motor off, and before either
    # the road alone makes the run differ from the nominal one.
    held, off = ref['t'] >= 1.5, ref['t'] >= 1.0
    assert np.ptp(ref['gamma_r'][~held]) > 0.0 and np.ptp(ref['gamma_r'][held]) == 0.0
    assert np.all(ref['motor_torque'][off, 1] == 0.0)
    nominal = run_closed_loop(sc.nominal(), CONFIG).log
    assert np.all(nominal['motor_torque'][off, 1] != 0.0)
    assert np.any(ref['fy'][~off] != nominal['fy'][~off])
    assert_log_equals(bag_to_log(tmp_path / 'bag'), ref)


def test_the_environment_in_the_graph_equals_the_in_process_harness(tmp_path):
    """Grade and bank along X and a wind reach the plant node as they reach the harness."""
    data = yaml.safe_load((scenario_dir() / 'dlc_60_wet.yaml').read_text())
    data.update(name='environment', duration=3.0, environment={
        'grade': {'x': [0.0, 20.0, 40.0], 'angle': [0.0, 0.05, -0.03]},
        'bank': {'x': [10.0, 30.0], 'angle': [0.0, 0.04]}, 'wind': [-6.0, 4.0]})
    path = tmp_path / 'environment.yaml'
    path.write_text(yaml.safe_dump(data))
    sc = load_scenario(path)
    params = node_parameters(sc, CONFIG, bag=tmp_path / 'bag')
    assert params['arc_tvc_plant']['ros__parameters']['environment']
    run_graph(params, tmp_path)
    ref = run_closed_loop(sc, CONFIG).log
    level = run_closed_loop(dataclasses.replace(sc, environment=Environment()), CONFIG).log
    assert np.max(np.abs(ref['vx'] - level['vx'])) > 0.05   # it acts
    assert_log_equals(bag_to_log(tmp_path / 'bag'), ref)


def test_invalid_parameter_stops_the_node_naming_it():
    proc = subprocess.run([sys.executable, '-m', 'arc_tvc_plant.node', '--ros-args', '-p',
                           'mu:=7.0'], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2
    assert 'mu: must be in [0.05, 1.5]' in proc.stderr


def test_the_single_threaded_executor_gives_the_same_results_as_the_default(tmp_path):
    """The ``executor`` parameter (default ``events``) changes the CPU cost, not the run."""
    data = yaml.safe_load((scenario_dir() / 'dlc_60_wet.yaml').read_text())
    data.update(name='short', duration=2.0)
    path = tmp_path / 'short.yaml'
    path.write_text(yaml.safe_dump(data))
    sc = load_scenario(path)
    params = node_parameters(sc, CONFIG, bag=tmp_path / 'bag')
    for node in params.values():
        node['ros__parameters']['executor'] = 'single'
    run_graph(params, tmp_path)
    assert_log_equals(bag_to_log(tmp_path / 'bag'), run_closed_loop(sc, CONFIG).log)


def test_an_unknown_executor_stops_the_node_naming_the_parameter():
    proc = subprocess.run([sys.executable, '-m', 'arc_tvc_plant.node', '--ros-args', '-p',
                           'executor:=multi'], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2
    assert 'executor: must be one of events, single' in proc.stderr
