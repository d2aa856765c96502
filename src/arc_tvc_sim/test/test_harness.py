"""The in-process closed loop: completes everywhere, is deterministic, logs what it ran."""

import numpy as np
import pytest

from arc_tvc_core.configs import CONFIGS
from arc_tvc_core.vehicle import load_vehicle
from arc_tvc_sim.core.harness import run_closed_loop
from arc_tvc_sim.core.kpis import compute_kpis
from arc_tvc_sim.core.scenario import load_scenario, scenario_names

# Columns that hold wall-clock compute times, the only ones allowed to differ between runs.
TIMING = {'mpc_time', 'alloc_time'}


@pytest.fixture(scope='module')
def runs():
    return {(s, c): run_closed_loop(load_scenario(s), c)
            for s in scenario_names() for c in CONFIGS}


def test_every_scenario_and_configuration_completes_with_finite_kpis(runs):
    vehicle = load_vehicle()
    for (name, config), result in runs.items():
        log = result.log
        scenario = load_scenario(name)
        assert len(log['t']) == round(scenario.duration * scenario.rates.allocator_hz)
        for key, col in log.items():
            if key not in TIMING:
                assert np.all(np.isfinite(col)), (name, config, key)
        kpis = compute_kpis(log, scenario, config, result.path, scenario.vehicle(vehicle))
        for key in ('e_y_rms_m', 'e_y_max_m', 'e_psi_rms_rad', 'e_psi_max_rad', 'a_y_max_g',
                    'beta_max_deg', 'delta_f_max_deg', 'control_effort'):
            assert np.isfinite(kpis[key]), (name, config, key)


def test_each_configuration_moves_only_its_own_actuators(runs):
    for (name, config), result in runs.items():
        log = result.log
        if 'ac' not in config.split('_')[1:]:
            assert np.all(log['gamma_r_cmd'] == 0.0), (name, config)
        if 'tvc' not in config:
            assert np.all(log['delta_mz'] == 0.0), (name, config)


def test_the_mpc_runs_every_second_tick_and_the_allocator_every_tick(runs):
    log = runs[('dlc_60_wet', 'afs_tvc_ac')].log
    assert np.all(np.isfinite(log['mpc_time'][::2]))
    assert np.all(np.isnan(log['mpc_time'][1::2]))
    assert np.all(np.isfinite(log['alloc_time']))


def test_two_runs_of_one_scenario_give_identical_time_series(runs):
    again = run_closed_loop(load_scenario('dlc_140_dry'), 'afs_tvc_ac').log
    first = runs[('dlc_140_dry', 'afs_tvc_ac')].log
    for key in first:
        if key not in TIMING:
            np.testing.assert_array_equal(first[key], again[key], err_msg=key)
