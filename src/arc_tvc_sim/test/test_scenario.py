"""Scenario files are strict: bad keys, types and rates are named with the file."""

import pytest

from arc_tvc_core.config import ConfigError
from arc_tvc_core.configs import check_config
from arc_tvc_plant.core.environment import Environment, RoadProfile
from arc_tvc_sim.core.harness import build_stack
from arc_tvc_sim.core.scenario import load_scenario, scenario_names

GOOD = """
name: {name}
speed_kmh: 60.0
mu: 0.5
duration: 2.0
"""


def test_the_three_paper_scenarios_ship_and_load():
    assert {'dlc_140_dry', 'dlc_60_wet', 'dlc_120_dry'} <= set(scenario_names())
    s = load_scenario('dlc_140_dry')
    assert (s.speed_kmh, s.mu) == (140.0, 0.85)
    assert (s.rates.steps_per_tick, s.rates.ticks_per_mpc) == (10, 2)


@pytest.mark.parametrize('extra, key', [
    ('speed: 3\n', 'speed'),
    ('rates: {plant_hz: 1000.0, mpc_hz: 30.0}\n', 'rates.mpc_hz'),
    ('rates: {plant_hz: 1000.0, allocator_hz: 100.0, mpc_hz: 40.0}\n', 'rates.mpc_hz'),
    ('limits: {gamma_max: -1.0}\n', 'limits.gamma_max'),
    ('initial: {x: zero}\n', 'initial.x'),
    ('environment: {grade: {x: [0.0, 10.0], angle: [0.1]}}\n', 'environment.grade.x'),
    ('environment: {wind: [0.0, 0.0, 1.0]}\n', 'environment.wind'),
    ('environment: {rain: 1.0}\n', 'environment.rain'),
])
def test_bad_scenario_entries_are_rejected_naming_file_and_key(tmp_path, extra, key):
    path = tmp_path / 'case.yaml'
    path.write_text(GOOD.format(name='case') + extra)
    with pytest.raises(ConfigError) as err:
        load_scenario(path)
    assert err.value.key == key
    assert str(path) in str(err.value)


def test_negative_friction_is_rejected(tmp_path):
    path = tmp_path / 'case.yaml'
    path.write_text(GOOD.format(name='case').replace('mu: 0.5', 'mu: -0.5'))
    with pytest.raises(ConfigError, match='mu'):
        load_scenario(path)


def test_file_name_and_scenario_name_must_agree(tmp_path):
    path = tmp_path / 'case.yaml'
    path.write_text(GOOD.format(name='other'))
    with pytest.raises(ConfigError, match='name'):
        load_scenario(path)


def test_unknown_scenario_and_configuration_are_named():
    with pytest.raises(ConfigError, match='unknown scenario'):
        load_scenario('dlc_999')
    with pytest.raises(ConfigError, match='afs_tvc_ac'):
        check_config('afs_full')


def test_an_environment_in_the_scenario_reaches_the_plant(tmp_path):
    path = tmp_path / 'case.yaml'
    path.write_text(GOOD.format(name='case') + 'environment:\n'
                    '  grade: {x: [0.0, 50.0], angle: [0.0, 0.04]}\n'
                    '  bank: {angle: [-0.02]}\n'
                    '  wind: [-8.0, 3.0]\n')
    scenario = load_scenario(path)
    expected = Environment(grade=RoadProfile(x=(0.0, 50.0), angle=(0.0, 0.04)),
                           bank=RoadProfile(angle=(-0.02,)), wind=(-8.0, 3.0))
    assert scenario.environment == expected
    assert build_stack(scenario, 'afs').plant.environment == expected
    # The paper's scenarios run on a level road in still air.
    assert not load_scenario('dlc_140_dry').environment.any
