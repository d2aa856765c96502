"""The paper's findings that our closed loop reproduces, with the shipped weights (docs/tuning.md).

Only what holds is asserted. What does not hold is measured and explained in docs/tuning.md and
docs/reproduction.md: each configuration's e_Y RMS at 140 km/h dry is 1.11-1.23 times its
open-loop optimum (target 1.10), the full system is 10 % below AFS at 120 km/h (12 % asked),
and at 60 km/h wet its heading error peaks 1 % above AFS's.
"""

import numpy as np
import pytest

from arc_tvc_core.configs import CONFIGS
from arc_tvc_core.vehicle import load_vehicle
from arc_tvc_sim.core.harness import run_closed_loop
from arc_tvc_sim.core.kpis import compute_kpis
from arc_tvc_sim.core.scenario import load_scenario, scenario_names


@pytest.fixture(scope='module')
def kpis():
    vehicle = load_vehicle()
    out = {}
    for name in scenario_names():
        scenario = load_scenario(name)
        if scenario.faults.any:    # the paper's findings are about the nominal vehicle
            continue
        for config in CONFIGS:
            result = run_closed_loop(scenario, config)
            out[name, config] = (compute_kpis(result.log, scenario, config, result.path,
                                              scenario.vehicle(vehicle)), result.log)
    return out


def test_no_configuration_spins_out_in_any_scenario(kpis):
    for key, (k, log) in kpis.items():
        assert not k['spin_out'], key
        assert k['beta_max_deg'] < 10.0, key
        assert not np.any(log['mpc_fallback']), key


def test_at_120_kmh_dry_the_lateral_error_falls_with_camber_and_with_torque_vectoring(kpis):
    rms = [kpis['dlc_120_dry', c][0]['e_y_rms_m'] for c in CONFIGS]
    assert rms[0] > rms[1] > rms[2] > rms[3], rms
    full, afs = kpis['dlc_120_dry', 'afs_tvc_ac'][0], kpis['dlc_120_dry', 'afs'][0]
    assert full['e_y_max_m'] < afs['e_y_max_m']


def test_at_60_kmh_wet_the_full_system_bounds_sideslip_at_least_as_tight_as_afs(kpis):
    full, afs = kpis['dlc_60_wet', 'afs_tvc_ac'][0], kpis['dlc_60_wet', 'afs'][0]
    assert full['beta_max_deg'] <= afs['beta_max_deg']
    assert full['e_y_rms_m'] < afs['e_y_rms_m']


def test_at_140_kmh_dry_the_lateral_error_falls_with_each_added_actuator(kpis):
    # The paper's Table 2 ordering, and the full system at least 12 % below AFS.
    rms = [kpis['dlc_140_dry', c][0]['e_y_rms_m'] for c in CONFIGS]
    assert rms[0] > rms[1] > rms[2] > rms[3], rms
    assert rms[3] <= 0.88 * rms[0], rms


def test_at_140_kmh_dry_every_configuration_tracks_within_the_friction_limit(kpis):
    # The path asks for 2.8 g; all four work at the tire limit (a_y at or, in the transients of
    # the lane change, above the plant's 0.76 g steady maximum, below mu g) with e_Y RMS below
    # 0.5 m.
    for config in CONFIGS:
        k = kpis['dlc_140_dry', config][0]
        assert 0.7 < k['a_y_max_g'] < 0.85, config
        assert k['e_y_rms_m'] < 0.5, config
