"""Input validation: every rejection reason names its field, valid inputs pass."""

import math

import numpy as np
import pytest

from arc_tvc_core.limits import POSITION_MAX, STATE_RANGES
from arc_tvc_core.measurement import Measurement
from arc_tvc_core.validate import (
    LIMIT_TOLERANCE,
    MIN_SEGMENT,
    Reason,
    Rejections,
    StampGuard,
    camber_reason,
    frame_reason,
    measurement_reason,
    path_reason,
    schedule_reason,
    steering_reason,
    torque_reason,
    yaw_moment_reason,
)
from arc_tvc_core.vehicle import VehicleParams

VEHICLE = VehicleParams()
NOT_FINITE = [math.nan, math.inf, -math.inf]


def valid_state() -> dict:
    return {'x': 10.0, 'y': -1.0, 'psi': 0.1, 'vx': 16.7, 'vy': -0.2, 'r': 0.3,
            'ax': 0.5, 'ay': 4.0, 'omega': [51.0, 51.5, 51.2, 51.3], 'delta_f': 0.02,
            'gamma_r': 0.01, 'mu_estimate': 0.5}


def state_reason(fields: dict, delta_max: float, gamma_max: float):
    return measurement_reason(Measurement(t=0.0, **fields), delta_max, gamma_max)


def test_valid_commands_pass_up_to_the_limit_tolerance():
    edge = 1.0 + 0.5 * LIMIT_TOLERANCE
    assert steering_reason(-VEHICLE.delta_max * edge, VEHICLE) is None
    assert camber_reason(VEHICLE.gamma_max * edge, VEHICLE) is None
    assert torque_reason([VEHICLE.T_max * edge, -VEHICLE.T_max, 0.0, 1.0], VEHICLE) is None
    assert yaw_moment_reason(-VEHICLE.mz_max, 4.0 * VEHICLE.T_max / VEHICLE.r_w,
                             VEHICLE) is None


@pytest.mark.parametrize('bad', NOT_FINITE)
def test_a_non_finite_command_is_rejected_naming_the_field(bad):
    assert steering_reason(bad, VEHICLE) == 'delta_f: not finite'
    assert camber_reason(bad, VEHICLE) == 'gamma_r: not finite'
    assert torque_reason([0.0, 0.0, bad, 0.0], VEHICLE) == 'torque[2]: not finite'
    assert yaw_moment_reason(bad, 0.0, VEHICLE) == 'delta_mz: not finite'
    assert yaw_moment_reason(0.0, bad, VEHICLE) == 'fx_demand: not finite'


def test_a_command_beyond_the_actuator_limit_is_rejected_with_value_and_limit():
    over = 1.0 + 2.0 * LIMIT_TOLERANCE
    assert (steering_reason(0.9, VEHICLE)
            == 'delta_f: 0.9 rad beyond the 0.524 rad actuator limit')
    assert camber_reason(-VEHICLE.gamma_max * over, VEHICLE).startswith(
        'gamma_r: -0.08905 rad beyond the 0.0873 rad actuator limit')
    assert (torque_reason([0.0, 0.0, 0.0, -900.0], VEHICLE)
            == 'torque[3]: -900 N*m beyond the 650 N*m motor limit')
    assert yaw_moment_reason(VEHICLE.mz_max * over, 0.0, VEHICLE).startswith('delta_mz: ')
    assert yaw_moment_reason(0.0, -1.0e5, VEHICLE).startswith('fx_demand: -1e+05 N beyond')


def test_a_torque_array_of_the_wrong_size_is_rejected():
    assert torque_reason([0.0, 0.0, 0.0], VEHICLE) == 'torque: 3 values, expected 4'


def test_frame_must_match():
    assert frame_reason('base_link', 'base_link') is None
    assert frame_reason('map', 'base_link') == 'header.frame_id: expected base_link, got map'
    assert frame_reason('', 'map') == 'header.frame_id: expected map, got (empty)'


def test_stamp_older_than_the_last_accepted_is_rejected_an_equal_one_passes():
    guard = StampGuard(slack_ns=10_000_000)
    assert guard.reason(100_000_000, now_ns=100_000_000) is None
    guard.accept(100_000_000)
    assert guard.reason(100_000_000, now_ns=100_000_000) is None
    assert (guard.reason(80_000_000, now_ns=100_000_000)
            == 'header.stamp: older than the last accepted (0.080 s < 0.100 s)')


def test_stamp_ahead_of_the_clock_by_more_than_the_slack_is_rejected():
    guard = StampGuard(slack_ns=10_000_000)
    assert guard.reason(110_000_000, now_ns=100_000_000) is None
    assert (guard.reason(110_000_001, now_ns=100_000_000)
            == 'header.stamp: in the future (0.110 s, node clock 0.100 s)')
    assert guard.reason(10**12, now_ns=None) is None   # no clock yet: order only


def test_a_stamp_on_another_clock_is_rejected_naming_the_offset_and_the_remedy():
    guard = StampGuard(slack_ns=10_000_000)
    wall = 1_734_567_890_123_000_000               # a publisher on wall time
    reason = guard.reason(wall, now_ns=2_500_000_000)
    assert reason.kind == 'wrong_clock' and reason.field == 'header.stamp'
    assert reason.startswith("header.stamp: 1734567887.623 s ahead of this node's clock "
                             '(2.500 s)')
    assert 'use_sim_time:=true' in reason
    # A node itself on wall time sees the simulation's stamps far behind it.
    assert 'behind' in guard.reason(2_500_000_000, now_ns=wall)
    # Within a minute it is the ordinary future rule, not another clock.
    assert guard.reason(50_000_000_000, now_ns=0).kind == 'stamp_future'


def test_valid_state_passes():
    assert state_reason(valid_state(), VEHICLE.delta_max, VEHICLE.gamma_max) is None


@pytest.mark.parametrize('name', list(STATE_RANGES) + ['delta_f', 'gamma_r', 'mu_estimate'])
def test_a_non_finite_state_field_is_rejected_naming_it(name):
    state = valid_state()
    if name == 'omega':
        state[name] = [51.0, math.nan, 51.0, 51.0]
        expected = 'omega[1]: not finite'
    else:
        state[name] = math.nan
        expected = f'{name}: not finite'
    assert state_reason(state, VEHICLE.delta_max, VEHICLE.gamma_max) == expected


@pytest.mark.parametrize('name', list(STATE_RANGES))
def test_an_implausible_state_field_is_rejected_naming_its_range(name):
    state = valid_state()
    bound, unit = STATE_RANGES[name]
    value = -2.0 * bound
    if name == 'omega':
        state[name] = [0.0, 0.0, 0.0, value]
        name = 'omega[3]'
    else:
        state[name] = value
    assert state_reason(state, VEHICLE.delta_max, VEHICLE.gamma_max) == (
        f'{name}: {value:.4g} {unit} beyond the {bound:.4g} {unit} plausible range')


def test_state_actuator_angles_and_friction_are_bounded():
    for name, value, text in (('delta_f', 0.7, 'delta_f: 0.7 rad beyond the 0.524 rad'),
                              ('gamma_r', -0.2, 'gamma_r: -0.2 rad beyond the 0.0873 rad'),
                              ('mu_estimate', 0.0, 'mu_estimate: 0 outside [0.05, 1.5]'),
                              ('mu_estimate', 2.0, 'mu_estimate: 2 outside [0.05, 1.5]')):
        state = valid_state()
        state[name] = value
        assert state_reason(state, VEHICLE.delta_max, VEHICLE.gamma_max).startswith(text)


def test_state_with_the_wrong_number_of_wheel_speeds_is_rejected():
    state = valid_state()
    state['omega'] = [50.0] * 5
    assert (state_reason(state, VEHICLE.delta_max, VEHICLE.gamma_max)
            == 'omega: 5 values, expected 4')


def test_a_path_that_can_be_projected_on_passes():
    s = np.linspace(0.0, 100.0, 201)
    assert path_reason(s, 2.0 * np.sin(0.05 * s)) is None
    assert path_reason([0.0, 1.0], [0.0, 0.0]) is None


def test_a_bad_path_is_rejected_naming_the_pose():
    assert path_reason([0.0], [0.0]) == 'poses: 1 points, need at least 2'
    assert (path_reason([0.0, 1.0, math.nan], [0.0, 0.0, 0.0])
            == 'poses[2].pose.position: not finite')
    assert (path_reason([0.0, 1.0, 1.0 + 0.5 * MIN_SEGMENT], [0.0, 0.0, 0.0])
            == 'poses[2].pose.position: within 0.001 m of the point before')
    assert (path_reason([0.0, 1.0, 2.0, 1.5], [0.0, 0.0, 0.0, 0.1])
            == 'poses[3].pose.position: the path turns back (>= 90 deg)')


def test_a_path_beyond_the_plausible_range_of_positions_is_rejected():
    # A valid path scaled by 1e290: finite, but no state could ever be near it.
    s = np.linspace(0.0, 100.0, 11)
    reason = path_reason(1e290 * s, 1e290 * np.sin(s))
    assert reason == f'poses[1].pose.position: beyond the {POSITION_MAX:g} m plausible range'
    assert reason.kind == 'out_of_range'


GUARD = StampGuard(slack_ns=10_000_000)
GUARD.accept(100_000_000)


@pytest.mark.parametrize('reason, field, kind', [
    (steering_reason(math.nan, VEHICLE), 'delta_f', 'nonfinite'),
    (steering_reason(0.9, VEHICLE), 'delta_f', 'out_of_range'),
    (torque_reason([0.0, 0.0, math.inf, 0.0], VEHICLE), 'torque[2]', 'nonfinite'),
    (torque_reason([0.0] * 3, VEHICLE), 'torque', 'wrong_size'),
    (yaw_moment_reason(0.0, -1.0e5, VEHICLE), 'fx_demand', 'out_of_range'),
    (frame_reason('map', 'base_link'), 'header.frame_id', 'wrong_frame'),
    (GUARD.reason(80_000_000, now_ns=100_000_000), 'header.stamp', 'stamp_old'),
    (GUARD.reason(200_000_000, now_ns=100_000_000), 'header.stamp', 'stamp_future'),
    (state_reason({**valid_state(), 'mu_estimate': 2.0}, VEHICLE.delta_max, VEHICLE.gamma_max),
     'mu_estimate', 'out_of_range'),
    (path_reason([0.0], [0.0]), 'poses', 'wrong_size'),
    (path_reason([0.0, 1.0, 1.0], [0.0, 0.0, 0.0]), 'poses[2].pose.position', 'short_segment'),
    (path_reason([0.0, 1.0, 0.5], [0.0, 0.0, 0.1]), 'poses[2].pose.position', 'turns_back'),
])
def test_every_reason_carries_its_field_and_kind(reason, field, kind):
    assert (reason.field, reason.kind) == (field, kind)
    assert reason.startswith(f'{field}: ')


def test_a_reason_of_an_unknown_kind_is_a_programming_error():
    with pytest.raises(ValueError, match='unknown rejection kind'):
        Reason('delta_f', 'odd', 'x')


def test_rejections_are_counted_per_topic_field_and_kind_with_the_last_reason():
    rejections = Rejections()
    rejections.add('control/steering', steering_reason(math.nan, VEHICLE))
    rejections.add('control/steering', steering_reason(math.inf, VEHICLE))
    rejections.add('control/steering', steering_reason(0.9, VEHICLE))
    rejections.add('control/steering', frame_reason('map', 'base_link'))
    rejections.add('vehicle/state', state_reason({**valid_state(), 'vx': math.nan},
                                                 VEHICLE.delta_max, VEHICLE.gamma_max))
    assert rejections.total == 5
    assert dict(rejections.values()) == {
        'rejected/control/steering': '4', 'rejected/vehicle/state': '1',
        'rejected/control/steering/delta_f:nonfinite': '2',
        'rejected/control/steering/delta_f:out_of_range': '1',
        'rejected/control/steering/header.frame_id:wrong_frame': '1',
        'rejected/vehicle/state/vx:nonfinite': '1',
        'last_rejected/control/steering': 'header.frame_id: expected base_link, got map',
        'last_rejected/vehicle/state': 'vx: not finite'}


def test_a_lockstep_command_between_the_ticks_of_its_channel_is_off_schedule():
    grid = 20_000_000
    assert schedule_reason(0, grid) is None
    assert schedule_reason(7 * grid, grid) is None
    reason = schedule_reason(7 * grid + 10_000_000, grid)
    assert (reason.field, reason.kind) == ('header.stamp', 'off_schedule')
    assert '0.1500 s is not a tick of this command (every 0.02 s' in reason
