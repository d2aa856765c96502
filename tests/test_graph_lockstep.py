"""The SIL graph in lockstep: plant, MPC, allocator and recorder as separate processes."""

import json
import subprocess
import sys
from collections import Counter

import numpy as np
import pytest
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
from rosbags.highlevel import AnyReader

from arc_tvc_plant.core.vehicle import load_vehicle
from arc_tvc_sim.bag import bag_to_log
from arc_tvc_sim.core.harness import run_closed_loop
from arc_tvc_sim.core.kpis import compute_kpis
from arc_tvc_sim.core.scenario import load_scenario
from arc_tvc_sim.sil import run_sil

pytestmark = [pytest.mark.ros, pytest.mark.slow]

CONFIG = 'afs_tvc_ac'
TIMING_COLUMNS = {'mpc_time', 'alloc_time'}   # wall-clock compute times: differ run to run
RUN_KEYS = {'git_revision', 'exec_time', 'backend', 'mode', 'wall_time_s', 'run_status',
            'failure'}   # not results


@pytest.fixture(scope='module', params=['dlc_60_wet', 'dlc_140_dry'])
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
    log = bag_to_log(out / 'bag')
    assert log['t'].shape == harness.log['t'].shape
    for name, ref in harness.log.items():
        if name in TIMING_COLUMNS:
            np.testing.assert_array_equal(np.isnan(log[name]), np.isnan(ref), err_msg=name)
            continue
        np.testing.assert_allclose(np.asarray(log[name], dtype=float),
                                   np.asarray(ref, dtype=float), rtol=0.0, atol=1e-9,
                                   err_msg=name)


def test_kpis_from_the_bag_equal_those_of_the_in_process_harness(run, harness, scenario):
    out, result = run
    sc = load_scenario(scenario)
    ref = compute_kpis(harness.log, sc, CONFIG, harness.path, sc.vehicle(load_vehicle()))
    kpis = json.loads((out / 'kpis.json').read_text())
    assert {k: v for k, v in kpis.items() if k not in RUN_KEYS} == {
        k: v for k, v in json.loads(json.dumps(ref)).items() if k not in RUN_KEYS}


def test_invalid_parameter_stops_the_node_naming_it():
    proc = subprocess.run([sys.executable, '-m', 'arc_tvc_plant.node', '--ros-args', '-p',
                           'mu:=7.0'], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2
    assert 'mu: must be in [0.05, 1.5]' in proc.stderr
