"""Fault scenarios in the closed loop: the stack survives, controllers are told, KPIs say so."""

import json
import math

import numpy as np
import pytest

from arc_tvc_core.config import ConfigError
from arc_tvc_core.vehicle import load_vehicle
from arc_tvc_sim.core.compare import run_configs, run_nominal_twins, write_report
from arc_tvc_sim.core.harness import run_closed_loop
from arc_tvc_sim.core.kpis import compute_kpis, fallbacks
from arc_tvc_sim.core.scenario import load_scenario

FULL = 'afs_tvc_ac'


@pytest.fixture(scope='module')
def motor_fail():
    scenario = load_scenario('dlc_60_wet_rl_motor_fail')
    result = run_closed_loop(scenario, FULL)
    kpis = compute_kpis(result.log, scenario, FULL, result.path,
                        scenario.vehicle(load_vehicle()))
    return scenario, result.log, kpis


def test_dlc_60_wet_with_a_failed_rear_motor_is_completed_without_spin_out(motor_fail):
    scenario, log, kpis = motor_fail
    assert scenario.faults.motor_failures[0].wheel == 'rl'
    assert not kpis['spin_out']
    assert kpis['cones_hit'] == 0 and kpis['gates_passed'] == 3
    assert kpis['beta_max_deg'] < 10.0


def test_the_failed_motor_is_at_zero_and_the_others_take_up_the_yaw_moment(motor_fail):
    scenario, log, _ = motor_fail
    t_fail = scenario.faults.motor_failures[0].t
    before, after = log['t'] < t_fail, log['t'] >= t_fail
    # The plant's motor gives exactly nothing; the allocator, told, asks nothing of it.
    assert np.all(log['motor_torque'][after, 2] == 0.0)
    assert np.all(log['torque_cmd'][after, 2] == 0.0)
    assert np.max(np.abs(log['motor_torque'][before, 2][-100:])) > 5.0   # it was working
    # The yaw moment is now made by the three others: in modes I and II it is an equality
    # of the QP, met to solver precision; in mode III a weighted objective, met to 1 %.
    miss = np.abs(log['mz_achieved'] - log['delta_mz'])
    equality = after & (log['mode'] < 3) & ~log['equality_relaxed']
    assert equality.sum() > 100
    assert np.max(miss[equality]) < 1e-6
    assert np.max(miss[after]) < 0.01 * np.max(np.abs(log['delta_mz'][after]))
    assert np.max(np.abs(log['delta_mz'][after])) > 100.0     # a real demand, not ~0
    # The rear-left's share moved to the front-left: left-side torque from one motor.
    assert np.max(log['motor_torque'][after, 0]) > 1.2 * np.max(log['motor_torque'][before, 0])


def test_a_stuck_camber_holds_in_the_plant_and_in_the_mpc_output():
    scenario = load_scenario('dlc_140_dry_camber_stuck')
    log = run_closed_loop(scenario, FULL).log
    t_f = scenario.faults.camber_stuck.t
    after = log['t'] >= t_f - 1e-9
    held = log['gamma_r'][after][0]
    assert abs(held) > math.radians(1.0)    # stuck well away from zero
    assert np.all(log['gamma_r'][after] == held)
    assert np.all(log['gamma_r_cmd'][after] == held)      # the MPC froze its channel there
    assert np.ptp(log['gamma_r'][~after]) > math.radians(1.0)
    assert not np.any(log['mpc_fallback'])


def test_configurations_without_camber_accept_a_stuck_camber():
    scenario = load_scenario('dlc_60_wet_camber_stuck')
    log = run_closed_loop(scenario, 'afs_tvc').log
    assert np.all(log['gamma_r'] == 0.0) and np.all(log['gamma_r_cmd'] == 0.0)


def test_fault_options_in_a_scenario_file_are_strict_naming_file_and_key(tmp_path):
    path = tmp_path / 'case.yaml'
    path.write_text('name: case\nspeed_kmh: 60.0\nmu: 0.5\nduration: 2.0\n'
                    'faults:\n  motor_failures: [{wheel: rl, t: 5.0}]\n')
    with pytest.raises(ConfigError) as err:
        load_scenario(path)
    assert err.value.key == 'faults.motor_failures[0].t' and str(path) in str(err.value)
    path.write_text('name: case\nspeed_kmh: 60.0\nmu: 0.5\nduration: 2.0\n'
                    'faults:\n  split_mu: {x: [10.0, 50.0], mu_left: 0.8, mu_rigth: 0.3}\n')
    with pytest.raises(ConfigError) as err:
        load_scenario(path)
    assert err.value.key == 'faults.split_mu.mu_rigth' and str(path) in str(err.value)


ALL_FAULTS = """name: all_faults
speed_kmh: 60.0
mu: 0.85
duration: 4.0
kpi_window_x: [0.0, 60.0]
faults:
  motor_failures: [{wheel: fr, t: 1.0}]
  camber_stuck: {t: 2.0}
  mu_step: {x: 30.0, mu: 0.6}
  split_mu: {x: [45.0, 55.0], mu_left: 0.85, mu_right: 0.4}
"""


def test_kpis_and_report_carry_faults_fallbacks_and_the_nominal_comparison(tmp_path):
    path = tmp_path / 'all_faults.yaml'
    path.write_text(ALL_FAULTS)
    scenario = load_scenario(path)
    kpis, logs = run_configs(scenario, (FULL,), tmp_path / 'out', progress=lambda _: None)
    results = {scenario.name: (scenario, kpis, logs)}
    nominal = run_nominal_twins(results, tmp_path / 'out', progress=lambda _: None)
    report = write_report(tmp_path / 'out', results, nominal=nominal).read_text()

    saved = json.loads((tmp_path / 'out' / 'all_faults' / FULL / 'kpis.json').read_text())
    events = {e['type']: e for e in saved['faults']}
    assert set(events) == {'motor_failure', 'camber_stuck', 'mu_step', 'split_mu'}
    assert events['motor_failure']['wheel'] == 'fr' and events['motor_failure']['t_s'] == 1.0
    # Friction changes: when the front axle got there (about x / v after the start).
    assert events['mu_step']['t_s'] == pytest.approx((30.0 - 1.11) / (60 / 3.6), abs=0.05)
    assert events['split_mu']['t_end_s'] > events['split_mu']['t_s']
    assert not events['mu_step']['told_controllers'] and events['camber_stuck']['told_controllers']
    numbers = [v for e in saved['faults'] for v in e.values()
               if isinstance(v, float)] + [events['camber_stuck']['angle_rad']]
    assert all(math.isfinite(v) for v in numbers)
    assert saved['rejected_inputs'] == {}
    assert set(saved['fallbacks']) == {'mpc', 'allocator'}
    for level in saved['fallbacks'].values():
        assert level['count'] >= 0 and math.isfinite(level['time_s'])
    assert set(saved['solver_failures']) == {'mpc', 'allocator'}
    nominal_kpis = json.loads(
        (tmp_path / 'out' / 'all_faults' / 'nominal' / FULL / 'kpis.json').read_text())
    assert nominal_kpis['faults'] == []
    assert '### Fault run against the nominal run' in report
    assert 'FR in-wheel motor fails (zero torque): t = 1.00 s' in report
    assert (tmp_path / 'out' / 'figures' / f'all_faults_{FULL}_vs_nominal_faults.png').is_file()


def test_fallbacks_count_entries_and_total_time():
    log = {'mpc_fallback': np.array([False, True, True, False, True]),
           'alloc_fallback': np.array([True, False, False, False, False])}
    assert fallbacks(log, 0.01) == {'mpc': {'count': 2, 'time_s': pytest.approx(0.03)},
                                    'allocator': {'count': 1, 'time_s': pytest.approx(0.01)}}
