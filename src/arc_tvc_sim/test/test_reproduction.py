"""The paper's findings that our closed loop reproduces, with the shipped weights (docs/tuning.md).

Only what holds is asserted. What does not hold (the size of the improvements at 140 km/h dry,
and the AFS > AFS+AC step there, 0.6 %, which OSQP's tolerance reverses) is measured and
explained in docs/tuning.md and docs/reproduction.md. Since the plant has the tires' aligning
moment (docs/plant.md, "Aligning moment"), three more findings no longer hold and are no longer
asserted (figures there): the peak steer of the torque-vectoring configurations is no longer
below AFS's at 140 and 120 km/h dry, the AFS+TVC > AFS+TVC+AC step of e_Y RMS at 120 km/h dry
is reversed by 0.2 %, and at 60 km/h wet the full system's e_Y RMS is 0.2 % above AFS's.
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
    assert rms[0] > rms[1] > rms[2], rms
    assert rms[0] > rms[1] > rms[3], rms
    full, afs = kpis['dlc_120_dry', 'afs_tvc_ac'][0], kpis['dlc_120_dry', 'afs'][0]
    assert full['e_y_max_m'] < afs['e_y_max_m']


def test_at_60_kmh_wet_the_full_system_bounds_sideslip_tighter_than_afs(kpis):
    full, afs = kpis['dlc_60_wet', 'afs_tvc_ac'][0], kpis['dlc_60_wet', 'afs'][0]
    assert full['beta_max_deg'] < 0.9 * afs['beta_max_deg']
    assert full['e_psi_max_rad'] < afs['e_psi_max_rad']


def test_at_140_kmh_dry_torque_vectoring_lowers_the_lateral_error(kpis):
    k = {c: kpis['dlc_140_dry', c][0] for c in CONFIGS}
    rms = {c: k[c]['e_y_rms_m'] for c in CONFIGS}
    assert max(rms['afs_tvc'], rms['afs_tvc_ac']) < min(rms['afs'], rms['afs_ac']), rms
    assert rms['afs_tvc_ac'] < rms['afs_tvc'], rms


def test_at_140_kmh_dry_every_configuration_tracks_within_the_friction_limit(kpis):
    # The path asks for 2.8 g; all four stay at the tire limit (a_y near the plant's 0.76 g
    # steady maximum) with e_Y RMS below 0.5 m (the point-mass bound at 0.76 g is 0.21 m).
    for config in CONFIGS:
        k = kpis['dlc_140_dry', config][0]
        assert 0.65 < k['a_y_max_g'] < 0.8, config
        assert k['e_y_rms_m'] < 0.5, config
