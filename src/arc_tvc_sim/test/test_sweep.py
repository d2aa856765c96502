"""Sweep specs, keys, perturbations and the envelope search, without running the simulator.

The envelope search is checked against synthetic pass/fail oracles whose boundaries are known;
the spec loader against malformed specs (each one ConfigError naming the spec's key).
"""

import math
import textwrap

import numpy as np
import pytest

from arc_tvc_core.config import ConfigError
from arc_tvc_plant.core.params import load_plant_params
from arc_tvc_sim.core.kpis import verdict
from arc_tvc_sim.core.sweep import (
    CRITERIA,
    EnvelopeSearch,
    boundaries,
    key_target,
    load_spec,
    next_speeds,
    run_case,
)


def write_spec(tmp_path, body: str, name: str = 'spec'):
    path = tmp_path / f'{name}.yaml'
    path.write_text(f'name: {name}\n' + textwrap.dedent(body))
    return path


# -- the envelope search against oracles ---------------------------------------------------

def search(oracle, env: EnvelopeSearch, configs=('a',)):
    """Run the envelope search on ``oracle(config, speed) -> (stable, course)`` to its end."""
    outcomes = {(c, -1, ()): {} for c in configs}

    def run(group, v):
        stable, course = oracle(group[0], v)
        outcomes[group][v] = {'stable': stable, 'course_passed': course, 'crashed': False}

    for group in outcomes:
        for v in env.coarse():
            run(group, v)
    rounds = 0
    while True:
        _, wanted = next_speeds(env, outcomes, configs)
        if not wanted:
            break
        rounds += 1
        assert rounds < 50
        for group, speeds in wanted.items():
            for v in speeds:
                assert v not in outcomes[group], 'a speed is never run twice'
                run(group, v)
    return {(b['group'][0], b['criterion']): b for b in boundaries(outcomes)}, outcomes


ENV = EnvelopeSearch(speed_kmh=(40.0, 250.0), step_kmh=10.0, resolution_kmh=1.0,
                     min_speed_kmh=10.0)


def test_a_monotonic_boundary_is_found_to_the_resolution_with_its_bracket():
    b, outcomes = search(lambda c, v: (v <= 173.4, v <= 97.6), ENV)
    assert (b['a', 'stable']['v_max'], b['a', 'stable']['v_max_fail']) == (173.0, 174.0)
    assert (b['a', 'course_passed']['v_max'], b['a', 'course_passed']['v_max_fail']) == (
        97.0, 98.0)
    assert all(r['monotonic'] for r in b.values())
    # 22 coarse speeds, then about log2(10) bisection steps per boundary.
    assert len(outcomes['a', -1, ()]) <= 22 + 2 * 4


def test_a_non_monotonic_boundary_reports_both_the_highest_and_the_contiguous_speed():
    # Passes up to 73, fails 74..81, passes again 82..126.
    b, _ = search(lambda c, v: (v <= 73 or 82 <= v <= 126, True), ENV)
    s = b['a', 'stable']
    assert not s['monotonic']
    assert (s['v_max'], s['v_max_fail']) == (126.0, 127.0)
    assert (s['v_contiguous'], s['v_contiguous_fail']) == (73.0, 74.0)
    assert 'PF' in s['pattern'] and 'FP' in s['pattern']


def test_a_boundary_above_the_grid_is_open_and_one_below_it_extends_the_grid_down():
    b, outcomes = search(lambda c, v: (True, v <= 23.0), ENV)
    assert b['a', 'stable']['v_max'] == 250.0 and b['a', 'stable']['v_max_fail'] is None
    assert (b['a', 'course_passed']['v_max'], b['a', 'course_passed']['v_max_fail']) == (
        23.0, 24.0)
    assert min(outcomes['a', -1, ()]) == 20.0   # 40 -> 30 -> 20, where it passes


def test_the_grid_is_extended_until_every_configuration_passes_and_not_below_its_floor():
    # Configuration b never passes: the grid goes down to min_speed_kmh and stops.
    b, outcomes = search(lambda c, v: (True, c == 'a' and v < 200), ENV, configs=('a', 'b'))
    assert min(outcomes['b', -1, ()]) == ENV.min_speed_kmh
    assert min(outcomes['a', -1, ()]) == ENV.min_speed_kmh   # the same speeds for all
    assert b['b', 'course_passed']['v_max'] is None


def test_a_crashed_case_fails_both_criteria_and_shows_as_c():
    outcomes = {('a', -1, ()): {
        50.0: {'stable': True, 'course_passed': True, 'crashed': False},
        60.0: {'stable': False, 'course_passed': False, 'crashed': True}}}
    rows = boundaries(outcomes)
    assert {r['criterion'] for r in rows} == set(CRITERIA)
    assert all(r['pattern'] == 'PC' and r['v_max'] == 50.0 for r in rows)


def test_the_coarse_grid_includes_both_ends():
    assert EnvelopeSearch((40.0, 95.0), 20.0, 1.0, 10.0).coarse() == [40.0, 60.0, 80.0, 95.0]


# -- the verdict ---------------------------------------------------------------------------

def kpis(**over):
    base = {'spin_out': False, 'finite': True, 'beta_run_max_deg': 3.0, 'beta_bound_deg': 5.6,
            'solver_failures': {'mpc': 0, 'allocator': 0}, 'cones_hit': 0, 'gates_passed': 3}
    return {**base, **over}


@pytest.mark.parametrize(('over', 'stable', 'course', 'reason'), [
    ({}, True, True, ''),
    ({'spin_out': True, 'cones_hit': 4, 'gates_passed': 0}, False, False, 'spin_out'),
    ({'finite': False}, False, True, 'spin_out'),
    ({'beta_run_max_deg': 5.7}, False, True, 'sideslip'),
    ({'cones_hit': 1}, True, False, 'cones'),
    ({'gates_passed': 2}, True, False, 'gates'),
    ({'solver_failures': {'mpc': 1, 'allocator': 0}}, False, False, 'solver_fallback'),
    ({'cones_hit': None, 'gates_passed': None}, True, False, 'cones'),
])
def test_verdict_separates_stability_from_the_course(over, stable, course, reason):
    v = verdict(kpis(**over))
    assert (v['stable'], v['course_passed'], v['reason']) == (stable, course, reason)
    assert v['passed'] == (stable and course)


def test_verdict_thresholds_come_from_the_caller():
    assert verdict(kpis(beta_run_max_deg=7.0), sideslip_bound_deg=8.0)['stable']
    assert verdict(kpis(cones_hit=2), max_cones=2)['course_passed']
    assert verdict(kpis(solver_failures={'mpc': 3, 'allocator': 0}),
                   solver_fallback_fails=False)['passed']


# -- keys, grids, perturbations --------------------------------------------------------------

def test_keys_name_their_target():
    assert key_target('limits.delta_max') == ('scenario', ('limits', 'delta_max'))
    assert key_target('vehicle.T_max') == ('vehicle', ('T_max',))
    assert key_target('plant.vehicle.I_z') == ('plant_vehicle', ('I_z',))
    assert key_target('plant.actuators.tau_delta') == ('plant', ('actuators', 'tau_delta'))
    assert key_target('plant.tire.LMUY') == ('tire', ('LMUY',))
    assert key_target('mpc.Np') == ('mpc', ('Np',))
    for bad in ('plant.tire.LMUQ', 'plant.wheels.x', 'vehicle', 'a..b'):
        with pytest.raises(ValueError):
            key_target(bad)


def test_a_speed_drives_the_base_distance_and_factors_act_on_the_case_value(tmp_path):
    sweep = load_spec(write_spec(tmp_path, """
        base: dlc_140_dry
        configs: [afs]
        grid:
          speed_kmh: [70.0]
          mu: [0.5]
          mu_estimate: {factor: [0.8]}
          plant.vehicle.I_z: {factor: [1.1]}
          vehicle.T_max: [500.0]
          plant.tire.LMUY: {factor: [0.9]}
        """))
    (case,) = sweep.first_cases()
    i = case.inputs
    nominal = load_plant_params()
    assert i.scenario.duration == pytest.approx(6.5 * 140.0 / 70.0)
    assert i.scenario.controller_mu == pytest.approx(0.4)
    assert i.plant.vehicle.I_z == pytest.approx(1.1 * nominal.vehicle.I_z)
    assert i.controller_vehicle.I_z == nominal.vehicle.I_z   # the controllers do not know
    assert i.plant.vehicle.T_max == i.controller_vehicle.T_max == 500.0
    assert i.plant.tire_front.scaling.LMUY == pytest.approx(
        0.9 * nominal.tire_front.scaling.LMUY)
    assert i.plant.tire_rear.scaling.LMUY == pytest.approx(0.9 * nominal.tire_rear.scaling.LMUY)
    assert nominal.tire_front.scaling.LMUY != nominal.tire_rear.scaling.LMUY


def test_monte_carlo_draws_are_seeded_and_shared_by_configurations_and_grid_points(tmp_path):
    body = """
        base: dlc_60_wet
        configs: [afs, afs_tvc_ac]
        grid: {{mu: [0.4, 0.5]}}
        monte_carlo:
          samples: 3
          seed: {seed}
          perturb:
            plant.vehicle.m_sprung: {{factor: [0.9, 1.1]}}
            plant.actuators.tau_gamma: {{value: [0.05, 0.2]}}
        """
    a = load_spec(write_spec(tmp_path, body.format(seed=7), 'a')).first_cases()
    b = load_spec(write_spec(tmp_path, body.format(seed=7), 'b')).first_cases()
    c = load_spec(write_spec(tmp_path, body.format(seed=8), 'c')).first_cases()
    assert len(a) == 2 * 3 * 2
    draws = {(x.sample, x.inputs.plant.vehicle.m_sprung, x.inputs.plant.actuators.tau_gamma)
             for x in a}
    assert len(draws) == 3                       # one draw per sample, whatever else varies
    assert [x.values for x in a] == [x.values for x in b]
    assert [x.values for x in a] != [x.values for x in c]
    m = load_plant_params().vehicle.m_sprung
    rng = np.random.default_rng([7, 0])   # keys in sorted order: actuators, then vehicle
    first = next(x for x in a if x.sample == 0)
    assert first.inputs.plant.actuators.tau_gamma == pytest.approx(rng.uniform(0.05, 0.2))
    assert first.inputs.plant.vehicle.m_sprung == pytest.approx(m * rng.uniform(0.9, 1.1))
    assert len({x.case_id for x in a}) == len(a)


@pytest.mark.parametrize(('body', 'key', 'what'), [
    ('base: dlc_140_dry\nbogus: 1\n', 'bogus', 'unknown key'),
    ('base: dlc_140_dry\ngrid: {speeed_kmh: [60.0]}\n', 'grid.speeed_kmh', 'unknown key'),
    ('base: dlc_140_dry\ngrid: {mu: [2.0]}\n', 'grid.mu', 'must be in'),
    ('base: dlc_140_dry\ngrid: {mu: []}\n', 'grid.mu', 'non-empty list'),
    ('base: dlc_140_dry\ngrid: {mu: [0.5, 0.5]}\n', 'grid.mu', 'repeat'),
    ('base: dlc_140_dry\ngrid: {mu: {factor: [-1]}}\n', 'grid.mu', 'positive'),
    ('base: dlc_140_dry\ngrid: {plant.vehicle.I_zz: [1.0]}\n', 'grid.plant.vehicle.I_zz',
     'unknown key'),
    ('base: dlc_140_dry\ngrid: {plant.tire.LMUQ: [1.0]}\n', 'grid.plant.tire.LMUQ',
     'scaling factor'),
    ('base: dlc_140_dry\ngrid: {limits.delta_max: [-0.1]}\n', 'grid.limits.delta_max',
     'positive'),
    ('base: dlc_140_dry\ngrid: {mpc.Np: [1.5]}\n', 'grid.mpc.Np', 'integer'),
    ('base: dlc_140_dry\nconfigs: [afs, tvc]\n', 'configs[1]', 'unknown configuration'),
    ('base: nowhere\n', 'base', 'unknown scenario'),
    ('base: dlc_140_dry\nenvelope: {speed_kmh: [40.0, 300.0]}\n', 'envelope.speed_kmh',
     '<= 250'),
    ('base: dlc_140_dry\nenvelope: {min_speed_kmh: 0.01}\n', 'envelope.min_speed_kmh',
     'duration must be in'),
    ('base: dlc_140_dry\ngrid: {speed_kmh: [60.0]}\nenvelope: {}\n', 'grid.speed_kmh',
     'searched by envelope'),
    ('base: dlc_140_dry\nmonte_carlo: {samples: 3}\n', 'monte_carlo.perturb',
     'at least one'),
    ('base: dlc_140_dry\nmonte_carlo: {samples: 2, perturb: {mu: {factor: [1.2, 0.8]}}}\n',
     'monte_carlo.perturb.mu.factor', 'lb <= ub'),
    ('base: dlc_140_dry\nmonte_carlo: {samples: 2, perturb: {mu_estimate: {factor: [9, 10]}}}\n',
     'monte_carlo.perturb.mu_estimate', 'must be in'),
    ('base: dlc_140_dry\nmonte_carlo: {samples: 2, perturb: {mu: {factor: [1, 1], value: '
     '[1, 1]}}}\n', 'monte_carlo.perturb.mu.factor', 'exactly one'),
    ('base: dlc_140_dry\ncriteria: {max_cones: -1}\n', 'criteria.max_cones', 'negative'),
])
def test_a_malformed_spec_is_one_error_naming_its_key(tmp_path, body, key, what):
    path = write_spec(tmp_path, body)
    with pytest.raises(ConfigError) as err:
        load_spec(path)
    text = str(err.value)
    assert '\n' not in text
    assert f'{path}: {key}' in text, text
    assert what in text, text


def test_the_spec_must_be_named_for_its_file(tmp_path):
    path = tmp_path / 'mine.yaml'
    path.write_text('name: other\nbase: dlc_140_dry\n')
    with pytest.raises(ConfigError, match='mine.yaml: name: must match the file name'):
        load_spec(path)


# -- the case function ---------------------------------------------------------------------

def test_a_case_that_raises_returns_crashed_with_its_traceback(tmp_path):
    track = tmp_path / 'track.csv'
    x = np.arange(0.0, 301.0, 1.0)
    track.write_text('x,y\n' + ''.join(f'{a},0.0\n' for a in x))
    scenario = tmp_path / 'straight.yaml'
    scenario.write_text(f'name: straight\nspeed_kmh: 60.0\nmu: 0.8\nduration: 0.5\n'
                        f'path: {{type: polyline, file: {track}}}\n')
    (case,) = load_spec(write_spec(tmp_path, f'base: {scenario}\nconfigs: [afs]\n')).first_cases()
    track.unlink()   # the file is gone when the case runs: the worker's build raises
    result = run_case(case)
    assert result['status'] == 'crashed' and result['kpis'] is None
    assert 'track.csv' in result['traceback'] and 'Traceback' in result['traceback']
    assert math.isfinite(result['wall_time_s']) and result['worker']['pid'] > 0
