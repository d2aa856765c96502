"""KPIs on synthetic signals with known answers."""

import math

import numpy as np
import pytest

from arc_tvc_core.path import ReferencePath
from arc_tvc_core.vehicle import G, load_vehicle
from arc_tvc_sim.core.iso3888 import Footprint, cones_hit, course, gates_passed
from arc_tvc_sim.core.kpis import abs_max, compute_kpis, control_effort, exec_time, rms
from arc_tvc_sim.core.log import empty_log
from arc_tvc_sim.core.scenario import load_scenario


def test_rms_of_a_sine_over_whole_periods_is_amplitude_over_root_two():
    t = np.linspace(0.0, 2.0, 2000, endpoint=False)
    np.testing.assert_allclose(rms(0.3 * np.sin(2 * math.pi * 3 * t)), 0.3 / math.sqrt(2),
                               rtol=1e-9)


def test_abs_max_takes_the_largest_magnitude_of_either_sign():
    assert abs_max(np.array([0.1, -0.7, 0.5])) == 0.7


def test_control_effort_of_constant_inputs_is_normalized_square_times_duration():
    n, dt = 250, 0.01
    delta = np.full(n, 0.1)
    gamma = np.full(n, 0.02)
    torque = np.tile([100.0, -100.0, 200.0, 0.0], (n, 1))
    expected = ((0.1 / 0.5) ** 2 + (0.02 / 0.08) ** 2
                + 0.25 * (1 + 1 + 4 + 0) * (100.0 / 650.0) ** 2) * n * dt
    np.testing.assert_allclose(control_effort(delta, gamma, torque, dt, 0.5, 0.08, 650.0),
                               expected, rtol=1e-12)


def test_exec_time_skips_ticks_without_a_solve_and_scales_to_the_period():
    times = np.array([np.nan, 1e-3, np.nan, 3e-3])
    out = exec_time(times, 0.02)
    np.testing.assert_allclose([out['mean_ms'], out['max_ms'], out['max_pct_of_period']],
                               [2.0, 3.0, 15.0])


def test_iso3888_offset_lane_sits_about_the_papers_lane_offset_left():
    cones, gate = course(1.80)
    mid = cones[gate == 1, 1]
    np.testing.assert_allclose((mid.max() + mid.min()) / 2.0, 3.515, atol=1e-9)
    np.testing.assert_allclose(mid.max() - mid.min(), 2.80, atol=1e-9)


def test_driving_the_lane_centres_passes_every_gate_without_touching_a_cone():
    fp = Footprint()
    x = np.arange(40.0, 170.0, 0.2)
    y = np.where((x > 90) & (x < 122), 3.515, 0.0)
    assert not cones_hit(x, y, np.zeros_like(x), fp).any()
    assert gates_passed(x, y, np.zeros_like(x), fp) == [True, True, True]


def test_driving_straight_misses_the_offset_gate_and_a_half_lane_shift_hits_cones():
    fp = Footprint()
    x = np.arange(40.0, 170.0, 0.2)
    zeros = np.zeros_like(x)
    assert gates_passed(x, zeros, zeros, fp) == [True, False, True]
    assert cones_hit(x, np.full_like(x, 1.2), zeros, fp).any()


def _straight_log(n: int, y_offset: float, speed: float = 20.0, dt: float = 0.01):
    log = empty_log(n)
    t = np.arange(n) * dt
    log['t'][:] = t
    log['x'][:] = speed * t
    log['y'][:] = y_offset
    for key in ('psi', 'vy', 'r', 'beta', 'ax', 'delta_f', 'gamma_r', 'delta_f_cmd', 'gamma_r_cmd',
                'delta_mz', 'mpc_slack', 'stability_index', 'roll'):
        log[key][:] = 0.0
    log['vx'][:] = speed
    log['ay'][:] = 0.5 * G
    log['torque_cmd'][:] = 0.0
    log['mode'][:] = 1
    log['mpc_time'][::2] = 1e-3
    log['alloc_time'][:] = 1e-4
    return log


def test_kpis_of_a_straight_offset_run_against_a_straight_path():
    scenario = load_scenario('dlc_60_wet')
    path = ReferencePath(np.array([-100.0, 1000.0]), np.array([0.0, 0.0]))
    log = _straight_log(1500, y_offset=0.25)
    k = compute_kpis(log, scenario, 'afs', path, load_vehicle())
    np.testing.assert_allclose([k['e_y_rms_m'], k['e_y_max_m'], k['e_psi_max_rad'],
                                k['a_y_max_g'], k['control_effort']],
                               [0.25, 0.25, 0.0, 0.5, 0.0], atol=1e-9)
    assert k['spin_out'] is False
    assert k['exec_time']['mpc']['max_ms'] == pytest.approx(1.0)


def test_spin_out_is_flagged_beyond_fifteen_degrees_of_sideslip():
    scenario = load_scenario('dlc_60_wet')
    path = ReferencePath(np.array([-100.0, 1000.0]), np.array([0.0, 0.0]))
    log = _straight_log(1500, y_offset=0.0)
    log['beta'][700] = math.radians(16.0)
    assert compute_kpis(log, scenario, 'afs', path, load_vehicle())['spin_out'] is True


def test_paths_other_than_the_dlc_report_no_cones(tmp_path):
    path_file = tmp_path / 'line.csv'
    path_file.write_text('x,y\n-100,0\n1000,0\n')
    scenario_file = tmp_path / 'line.yaml'
    scenario_file.write_text(f'name: line\nspeed_kmh: 72.0\nmu: 0.8\nduration: 15.0\n'
                             f'path: {{type: polyline, file: {path_file}}}\n')
    scenario = load_scenario(scenario_file)
    path = ReferencePath(np.array([-100.0, 1000.0]), np.array([0.0, 0.0]))
    k = compute_kpis(_straight_log(1500, y_offset=0.0), scenario, 'afs', path, load_vehicle())
    assert k['cones_hit'] is None and k['gates_passed'] is None
