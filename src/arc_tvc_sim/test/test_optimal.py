"""Optimal open-loop tracking (arc_tvc_sim.core.optimal): rollouts, optimizer, stored optima."""

import math

import numpy as np
import pytest

from arc_tvc_core.configs import CONFIGS
from arc_tvc_plant.core import kernels
from arc_tvc_plant.core.params import load_plant_params, pack_plant
from arc_tvc_plant.core.plant import Plant
from arc_tvc_sim.core import optimal
from arc_tvc_sim.core.harness import build_stack, run_closed_loop
from arc_tvc_sim.core.kpis import path_errors
from arc_tvc_sim.core.rollout import simulate
from arc_tvc_sim.core.scenario import load_scenario

GENTLE = """name: gentle
description: 0.5 m lane change at 40 km/h on a dry road (test)
speed_kmh: 40.0
mu: 0.85
duration: 7.0
path: {type: polyline, file: gentle.csv}
kpi_window_x: [15.0, 70.0]
"""


@pytest.fixture
def gentle(tmp_path):
    x = np.arange(-20.0, 200.0, 0.5)
    y = 0.25 * (1.0 + np.tanh((x - 40.0) / 8.0))
    np.savetxt(tmp_path / 'gentle.csv', np.column_stack([x, y]), delimiter=',', header='x,y',
               comments='')
    path = tmp_path / 'gentle.yaml'
    path.write_text(GENTLE.replace('gentle.csv', str(tmp_path / 'gentle.csv')))
    return load_scenario(path)


def test_rk4_into_is_bit_for_bit_rk4_step():
    params = load_plant_params()
    plant = Plant(params, mu=0.85)
    plant.reset(30.0)
    P, TP = pack_plant(params)
    x = plant.state
    x[kernels.IX_R] = 0.3           # a state with slip and yaw, not the trivial straight run
    x[kernels.IX_VY] = -0.8
    u = np.array([0.05, 0.02, 120.0, -40.0, 300.0, 10.0])
    mu = np.full(4, 0.85)
    env = np.array([0.01, -0.02, 3.0, -1.0])     # grade, bank and wind: every input used
    ws, aux = np.empty((5, kernels.NX)), np.empty((kernels.N_AUX, 4))
    a, b = x.copy(), x.copy()
    for _ in range(200):
        a = kernels.rk4_step(a, u, P, TP, mu, env, 1e-3)
        kernels.rk4_into(b, u, P, TP, mu, env, 1e-3, ws, aux)
    assert np.array_equal(a, b)


@pytest.mark.parametrize('config', ['afs', 'afs_tvc_ac'])
def test_a_rollout_of_the_closed_loops_commands_reproduces_the_closed_loop(config, gentle):
    # Steer, camber and the torques less the speed controller's equal split, with that split
    # computed again in the rollout: the closed loop's run to rounding.
    stack = build_stack(gentle, config)
    log = run_closed_loop(gentle, config, stack=stack).log
    pb = optimal._problem(gentle, config)
    U = optimal.plant_inputs(log)
    U[:, 2:] -= optimal.drive_torque(stack, log)[:, None]
    X, U_applied, _ = simulate(pb.x0, U, pb.steps, pb.P, pb.TP, pb.mu, pb.env, pb.dt, pb.drive,
                               pb.v_ref_x, pb.v_ref_v)
    np.testing.assert_allclose(U_applied[:, 2:], log['torque_cmd'], atol=1e-9)
    np.testing.assert_allclose(X[:-1, kernels.IX_Y], log['y'], atol=1e-9)
    np.testing.assert_allclose(X[:-1, kernels.IX_VX], log['vx'], atol=1e-9)


def test_the_jacobian_matches_central_differences_of_whole_runs(gentle):
    pb = optimal._problem(gentle, 'afs_tvc')
    log = run_closed_loop(gentle, 'afs_tvc').log
    U = optimal.plant_inputs(log)
    U[:, 2:] -= optimal.drive_torque(pb.stack, log)[:, None]
    settings = optimal.OptimalSettings()
    ev = optimal._evaluate(pb, U, settings)
    chans = optimal.channels('afs_tvc', pb.stack.plant.params.vehicle, 2)
    basis = optimal._basis(chans, pb.n, pb.tick, 8.0 / gentle.speed)
    J_e, _ = optimal._jacobian(pb, ev, basis)
    rng = np.random.default_rng(3)
    for j in rng.choice(basis.n_p, 4, replace=False):
        d = np.zeros(basis.n_p)
        d[j] = 1e-3
        plus = optimal._evaluate(pb, basis.inputs(U, d), settings, ev.index)
        minus = optimal._evaluate(pb, basis.inputs(U, -d), settings, ev.index)
        central = (plus.e_y[ev.span] - minus.e_y[ev.span]) / 2e-3
        np.testing.assert_allclose(J_e[:, j], central, atol=1e-3 * np.abs(central).max() + 1e-9)


def test_the_optimum_is_never_worse_than_its_start(gentle):
    result = optimal.optimize(gentle, 'afs', optimal.OptimalSettings(knot_spacing_m=(8.0,),
                                                                     max_iter=3),
                              progress=lambda line: None)
    merits = [h['merit'] for h in result.history]
    assert all(b <= a for a, b in zip(merits, merits[1:]))
    assert result.kpis['e_y_rms_m'] <= result.start_kpis['e_y_rms_m']
    # The start is the closed loop itself.
    closed = run_closed_loop(gentle, 'afs')
    e_y, _ = path_errors(closed.path, closed.log['x'], closed.log['y'], closed.log['psi'])
    lo, hi = gentle.kpi_window_x
    w = (closed.log['x'] >= lo) & (closed.log['x'] <= hi)
    assert result.start_kpis['e_y_rms_m'] == pytest.approx(math.sqrt(np.mean(e_y[w] ** 2)),
                                                           abs=1e-9)


def test_on_a_gentle_path_the_optimum_tracks_to_millimetres_from_straight_ahead(gentle):
    # From zero steer (the car drives straight on: e_Y RMS ~0.2 m), within limits it is far
    # from: the optimizer has to find the lane change itself.
    n = round(gentle.duration * gentle.rates.allocator_hz)
    result = optimal.optimize(gentle, 'afs', optimal.OptimalSettings(knot_spacing_m=(4.0, 2.0)),
                              start=np.zeros((n, 6)), progress=lambda line: None)
    assert result.start_kpis['e_y_rms_m'] > 0.15
    assert result.kpis['e_y_rms_m'] < 0.005
    assert result.kpis['e_y_max_m'] < 0.015
    assert not result.kpis['spin_out']
    delta = result.U[:, 0]
    assert np.all(np.abs(np.diff(delta[::2])) <= 1.0 * 0.02 + 1e-9)    # the MPC's rate limit


def test_commands_stay_inside_the_amplitude_rate_and_motor_limits():
    scenario = load_scenario('dlc_140_dry')
    U, _ = optimal.stored_inputs(scenario, 'afs_tvc_ac')
    vehicle = scenario.vehicle(load_plant_params().vehicle)
    for col, amp, rate in ((0, vehicle.delta_max, vehicle.delta_rate_max),
                           (1, vehicle.gamma_max, vehicle.gamma_rate_max)):
        u = U[::2, col]
        assert np.all(np.abs(u) <= amp + 1e-9)
        assert np.all(np.abs(np.diff(np.concatenate([[0.0], u]))) <= rate * 0.02 + 1e-9)
    assert np.all(np.abs(U[:, 2:]) <= vehicle.T_max + 1e-9)


def test_scenarios_with_faults_are_refused_naming_the_scenario():
    with pytest.raises(ValueError, match='dlc_60_wet_camber_stuck: optimal tracking needs'):
        optimal.optimize(load_scenario('dlc_60_wet_camber_stuck'), 'afs')


@pytest.mark.parametrize('name', ['dlc_140_dry', 'dlc_120_dry', 'dlc_60_wet'])
def test_the_stored_optima_are_current_and_replay_to_their_stored_kpis(name):
    # Cheap staleness check: the fingerprint of plant, path, scenario and speed controller, and
    # a replay of the stored plant inputs through the Plant object. Every configuration of the
    # paper's Table 2 scenario is stored; the others as far as they are.
    scenario = load_scenario(name)
    stored = optimal.read_references().get(name, {})
    if name == 'dlc_140_dry':
        assert set(stored) == set(CONFIGS)
    for config in stored:
        entry, why = optimal.reference(scenario, config)
        assert entry is not None, (name, config, why)
        U, _ = optimal.stored_inputs(scenario, config)
        stack = build_stack(scenario, config)
        kpis = optimal.score(stack, optimal.replay(stack, U))
        assert kpis['e_y_rms_m'] == pytest.approx(entry['e_y_rms_m'], abs=1e-9), (name, config)
        assert not kpis['spin_out']
