"""The fault schedule of a scenario and what the fault manager tells the controllers."""

import numpy as np
import pytest
import yaml

from arc_tvc_core.config import ConfigError
from arc_tvc_core.faults import (
    CamberStuck,
    FaultManager,
    Faults,
    MotorFailure,
    MuStep,
    SplitMu,
    faults_from_mapping,
)


def test_the_fault_manager_reports_failed_motors_and_the_stuck_angle_once():
    fm = FaultManager(Faults(motor_failures=(MotorFailure('rr', 1.0),),
                             camber_stuck=CamberStuck(2.0)))
    np.testing.assert_array_equal(fm.failed_motors(0.99), [False] * 4)
    np.testing.assert_array_equal(fm.failed_motors(1.0), [False, False, False, True])
    assert fm.camber_hold(1.98, 0.01) is None
    assert fm.camber_hold(2.0, 0.02) == 0.02
    assert fm.camber_hold(2.02, 0.03) is None


def test_faults_round_trip_through_a_yaml_string_as_a_ros_parameter_would_carry_them():
    faults = Faults(motor_failures=(MotorFailure('rl', 3.0), MotorFailure('fr', 4.0)),
                    camber_stuck=CamberStuck(5.0), mu_step=MuStep(110.0, 0.6),
                    split_mu=SplitMu((40.0, 220.0), 0.85, 0.3))
    text = yaml.safe_dump(faults.to_mapping())
    assert faults_from_mapping(yaml.safe_load(text), 'test') == faults
    assert faults_from_mapping({}, 'test') == Faults() and not Faults().any


@pytest.mark.parametrize('data, key', [
    ({'motor_failure': [{'wheel': 'rl', 't': 1.0}]}, 'faults.motor_failure'),
    ({'motor_failures': [{'wheel': 'rear_left', 't': 1.0}]}, 'faults.motor_failures[0].wheel'),
    ({'motor_failures': [{'wheel': 'rl'}]}, 'faults.motor_failures[0].t'),
    ({'motor_failures': [{'wheel': 'rl', 't': -1.0}]}, 'faults.motor_failures[0].t'),
    ({'motor_failures': [{'wheel': 'rl', 't': 1.0}, {'wheel': 'rl', 't': 2.0}]},
     'faults.motor_failures'),
    ({'camber_stuck': {'t': 1.0, 'angle': 0.1}}, 'faults.camber_stuck.angle'),
    ({'camber_stuck': {'t': 'soon'}}, 'faults.camber_stuck.t'),
    ({'mu_step': {'x': 100.0, 'mu': 2.0}}, 'faults.mu_step.mu'),
    ({'split_mu': {'x': [50.0, 10.0], 'mu_left': 0.8, 'mu_right': 0.3}}, 'faults.split_mu.x'),
    ({'split_mu': {'x': [10.0, 50.0], 'mu_left': 0.8}}, 'faults.split_mu.mu_right'),
])
def test_bad_fault_entries_are_rejected_naming_the_key(data, key):
    with pytest.raises(ConfigError) as err:
        faults_from_mapping(data, 'case.yaml')
    assert err.value.key == key
    assert err.value.source == 'case.yaml'
