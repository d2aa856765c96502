"""Bad input on a subscribed topic: rejected, counted, reported, never applied, never logged."""

import contextlib
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from external_nodes import BAD_ALL, BAD_STEER
from test_graph_lockstep import RUN_KEYS
from test_graph_stack import CONFIG, external, short_scenario, wait_external_ready

from arc_tvc_core.vehicle import load_vehicle
from arc_tvc_sim.bag import bag_faults, bag_to_log, read_messages
from arc_tvc_sim.core.harness import run_closed_loop
from arc_tvc_sim.core.kpis import compute_kpis
from arc_tvc_sim.core.scenario import load_scenario
from arc_tvc_sim.graph import Graph, node_parameters
from arc_tvc_sim.sil import run_sil

pytestmark = [pytest.mark.ros, pytest.mark.slow]

ROOT = Path(__file__).resolve().parents[1]
ROUNDS = 5   # each kind of bad command this many times, over the first 0.5 s
STATE_COLUMNS = ('x', 'y', 'psi', 'vx', 'vy', 'r', 'beta', 'ax', 'ay', 'omega', 'delta_f',
                 'gamma_r', 'torque_cmd')


def test_plant_rejects_bad_steering_beside_the_mpc_and_reports_it(tmp_path):
    scenario_file = short_scenario(tmp_path, 2.0)
    scenario = load_scenario(scenario_file)
    params = node_parameters(scenario, CONFIG, bag=tmp_path / 'bag')
    with (external('bad_steer', str(ROUNDS * len(BAD_STEER))) as bad,
          Graph(params, tmp_path) as graph):
        graph.wait_ready()
        # The graph's nodes do not wait for it (the MPC is the plant's steering publisher):
        # the run starts only once the test node hears the states and the plant hears it.
        wait_external_ready(bad)
        graph.run()

    plant = [status for _, _, msg in read_messages(tmp_path / 'bag', ['/diagnostics'])
             for status in msg.status if status.name == 'arc_tvc_plant']
    last = plant[-1]
    values = {kv.key: kv.value for kv in last.values}
    assert last.level == last.WARN
    assert 'rejected input: control/steering' in last.message
    # One reason per kind of bad command, each counted by field and kind.
    assert {k: v for k, v in values.items() if k.startswith('rejected/')} == {
        'rejected/control/steering': f'{ROUNDS * len(BAD_STEER)}',
        'rejected/control/steering/delta_f:nonfinite': f'{ROUNDS}',
        'rejected/control/steering/delta_f:out_of_range': f'{ROUNDS}',
        'rejected/control/steering/header.frame_id:wrong_frame': f'{ROUNDS}',
        'rejected/control/steering/header.stamp:stamp_future': f'{ROUNDS}',
        'rejected/control/steering/header.stamp:stamp_old': f'{ROUNDS}'}
    assert values['last_rejected/control/steering'].startswith(
        'header.stamp: older than the last accepted')
    # kpis.json's rejected_inputs: per node, per field and kind.
    assert bag_faults(tmp_path / 'bag')['rejected_inputs'] == {'plant': {
        f'control/steering.{reason}': ROUNDS for reason in (
            'delta_f:nonfinite', 'delta_f:out_of_range', 'header.frame_id:wrong_frame',
            'header.stamp:stamp_future', 'header.stamp:stamp_old')}}

    # Nothing bad was applied: every state (the steer angle included) is that of the clean
    # in-process run, as lockstep is deterministic; one applied bad steer would show here.
    log = bag_to_log(tmp_path / 'bag')
    ref = run_closed_loop(scenario, CONFIG).log
    assert log['t'].shape == ref['t'].shape
    for name in STATE_COLUMNS:
        np.testing.assert_allclose(np.asarray(log[name], dtype=float),
                                   np.asarray(ref[name], dtype=float), rtol=0.0, atol=1e-9,
                                   err_msg=name)


ROUNDS_ALL = 6   # a multiple of the number of kinds of every topic of BAD_ALL
BAG_KEYS = {'rejected_inputs', 'undecodable_messages'}   # what the injection adds to the KPIs


def _close(a, b) -> bool:
    """KPI values equal, floats to 1e-9 (nested dicts and lists alike)."""
    if isinstance(a, dict):
        return isinstance(b, dict) and a.keys() == b.keys() and all(
            _close(a[k], b[k]) for k in a)
    if isinstance(a, list):
        return isinstance(b, list) and len(a) == len(b) and all(map(_close, a, b))
    if isinstance(a, float) and isinstance(b, float):
        return abs(a - b) <= 1e-9
    return a == b


def test_rejected_and_undecodable_messages_on_every_log_topic_leave_the_kpis_unchanged(
        tmp_path):
    """Invalid and undecodable messages: the run completes with the clean run's KPIs.

    Another node publishes, stamped like the graph's own, one invalid message on each topic the
    log is made of per MPC tick (before or after the graph's own, as it happens), and once a
    truncated steering payload; every node rejects them or cannot decode them. The undecodable
    one is counted in status.json, kpis.json and the report.
    """
    scenario_file = short_scenario(tmp_path, 2.0)
    # KPIs over what 2 s at 60 km/h cover.
    data = yaml.safe_load(scenario_file.read_text())
    scenario_file.write_text(yaml.safe_dump({**data, 'kpi_window_x': [5.0, 30.0]}))
    scenario = load_scenario(scenario_file)
    out = tmp_path / 'run'
    with contextlib.ExitStack() as stack:
        def show(line: str) -> None:
            # The graph is matched and not started yet: the outside node joins now, so that
            # its state subscription cannot stand in for a graph node's in the plant's count.
            if line.startswith('graph ready'):
                wait_external_ready(stack.enter_context(external('bad_all', str(ROUNDS_ALL))))
        result = run_sil(str(scenario_file), CONFIG, 'lockstep', out, show=show)

    status = json.loads((out / 'status.json').read_text())
    assert status['status'] == 'completed'
    assert status['undecodable_messages'] == {'control/steering': 1}
    assert status['data_gaps'] == {}
    kpis = json.loads((out / 'kpis.json').read_text())
    assert kpis['run_status'] == result['kpis']['run_status'] == 'completed'
    assert kpis['undecodable_messages'] == {'control/steering': 1}
    assert 'undecodable messages skipped (no node used them): control/steering 1' in (
        out / 'report.md').read_text()
    # Every invalid message was rejected by the nodes that read its topic...
    n = {topic: ROUNDS_ALL // len(kinds) for topic, kinds in BAD_ALL.items()}
    states = {'vehicle/state.x:out_of_range': n['vehicle/state'],
              'vehicle/state.vx:nonfinite': n['vehicle/state'],
              'vehicle/state.header.frame_id:wrong_frame': n['vehicle/state']}
    assert kpis['rejected_inputs'] == {
        'plant': {'control/camber.gamma_r:out_of_range': n['control/camber'],
                  'control/camber.header.frame_id:wrong_frame': n['control/camber'],
                  'control/steering.delta_f:nonfinite': n['control/steering'],
                  'control/steering.header.frame_id:wrong_frame': n['control/steering'],
                  'control/wheel_command.torque[0]:nonfinite': n['control/wheel_command'],
                  'control/wheel_command.torque[3]:out_of_range': n['control/wheel_command'],
                  'control/wheel_command.header.frame_id:wrong_frame':
                      n['control/wheel_command']},
        'mpc': states,
        'allocator': {**states,
                      'control/yaw_moment.delta_mz:nonfinite': n['control/yaw_moment'],
                      'control/yaw_moment.fx_demand:nonfinite': n['control/yaw_moment']}}
    # ... so the results are those of the clean run (lockstep: the in-process harness).
    ref = run_closed_loop(scenario, CONFIG)
    clean = json.loads(json.dumps(compute_kpis(ref.log, scenario, CONFIG, ref.path,
                                               scenario.vehicle(load_vehicle()))))
    skip = RUN_KEYS | BAG_KEYS
    differ = [k for k in clean if k not in skip and not _close(kpis[k], clean[k])]
    assert not differ, {k: (kpis[k], clean[k]) for k in differ}

    # scripts/report reads the same bag the same way.
    proc = subprocess.run([sys.executable, str(ROOT / 'scripts' / 'report'), str(out / 'bag'),
                           '--out', str(tmp_path / 'again')], capture_output=True, text=True,
                          timeout=300)
    assert proc.returncode == 0, proc.stderr
    again = json.loads((tmp_path / 'again' / 'kpis.json').read_text())
    assert again['undecodable_messages'] == {'control/steering': 1}
    assert all(_close(again[k], kpis[k]) for k in clean if k not in RUN_KEYS)
