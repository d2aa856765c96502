"""The lockstep schedule, the plant's input bookkeeping and its realtime fallback policy."""

import numpy as np
import pytest

from arc_tvc_core.config import ConfigError, from_mapping
from arc_tvc_core.schedule import (
    CAMBER,
    PLANT_INPUTS,
    STEERING,
    WHEEL_COMMAND,
    FallbackPolicy,
    PlantInputs,
    Rates,
    Schedule,
)

TICK = 10_000_000     # ns, 100 Hz
MPC = 20_000_000      # ns, 50 Hz
TORQUE = np.array([10.0, 20.0, 30.0, 40.0])


def inputs(stale_periods: float = 3.0, hold: float = 0.5) -> PlantInputs:
    return PlantInputs(Schedule(Rates()), FallbackPolicy(stale_periods, hold))


def test_default_rates_give_ten_plant_steps_per_tick_and_two_ticks_per_mpc_step():
    r = Rates()
    assert (r.steps_per_tick, r.ticks_per_mpc, r.tick_ns, r.mpc_ns) == (10, 2, TICK, MPC)
    assert r.n_ticks(6.5) == 650 and r.dt == 1e-3


@pytest.mark.parametrize('data, key', [
    ({'plant_hz': 1000.0, 'allocator_hz': 300.0}, 'allocator_hz'),   # 3.33 plant steps
    ({'mpc_hz': 40.0}, 'mpc_hz'),                                    # 2.5 ticks per MPC step
    ({'mpc_hz': 200.0}, 'mpc_hz'),                                   # MPC faster than ticks
    ({'plant_hz': 1e9}, 'plant_hz'),                                 # beyond the rate bound
    ({'mpc_hz': -50.0}, 'mpc_hz')])
def test_rates_that_do_not_divide_or_exceed_the_bound_are_refused_naming_the_key(data, key):
    with pytest.raises(ConfigError, match=f'rates: {key}: '):
        from_mapping(Rates, data, 'rates')


def test_the_mpc_steps_on_every_second_tick_and_on_states_stamped_on_its_period():
    s = Schedule(Rates())
    assert [s.mpc_tick(k) for k in range(5)] == [True, False, True, False, True]
    assert [s.mpc_stamp(s.stamp(k)) for k in range(5)] == [True, False, True, False, True]
    assert s.plant_needs(0) == PLANT_INPUTS and s.plant_needs(1) == (WHEEL_COMMAND,)


def test_in_realtime_the_mpc_steps_once_per_period_whatever_the_state_jitter():
    s = Schedule(Rates())
    assert s.mpc_due(0, None)
    # States every 10 ms: the state one MPC period after the last step is due, not the next.
    assert not s.mpc_due(TICK, 0) and s.mpc_due(2 * TICK, 0)
    # A state that arrives half a tick early still counts (the rule allows tick / 2).
    assert s.mpc_due(MPC - TICK // 2, 0) and not s.mpc_due(MPC - TICK // 2 - 1, 0)


def test_the_allocator_waits_for_the_demand_of_an_mpc_tick_and_holds_it_between():
    s = Schedule(Rates())
    assert not s.demand_ready(0, None)
    assert not s.demand_ready(2 * TICK, 0)          # MPC tick: the demand of this state
    assert s.demand_ready(2 * TICK, 2 * TICK)
    assert s.demand_ready(3 * TICK, 2 * TICK)       # between MPC ticks: the held one


def test_lockstep_tick_is_complete_only_with_every_command_stamped_for_it():
    p = inputs()
    assert p.missing(0) == [STEERING, CAMBER, WHEEL_COMMAND] and not p.complete(0)
    p.accept(STEERING, 0, 0.1, 0.0)
    p.accept(CAMBER, 0, 0.01, 0.0)
    assert p.missing(0) == [WHEEL_COMMAND]
    p.accept(WHEEL_COMMAND, TICK, TORQUE, 0.0)      # a command for another tick does not count
    assert not p.complete(0)
    p.accept(WHEEL_COMMAND, 0, TORQUE, 0.0)
    assert p.complete(0)
    np.testing.assert_array_equal(p.input(), [0.1, 0.01, *TORQUE])
    # Tick 1 (no MPC step): only the wheel command; steer and camber are held.
    assert p.missing(1) == [WHEEL_COMMAND]
    p.accept(WHEEL_COMMAND, TICK, 2 * TORQUE, 0.01)
    assert p.complete(1)
    np.testing.assert_array_equal(p.input(), [0.1, 0.01, *(2 * TORQUE)])


def test_realtime_fresh_commands_are_applied_as_they_are():
    p = inputs()
    for channel, value in ((STEERING, 0.1), (CAMBER, 0.02), (WHEEL_COMMAND, TORQUE)):
        p.accept(channel, 0, value, 1.0)
    u, stale = p.realtime_input(1.02)
    np.testing.assert_array_equal(u, [0.1, 0.02, *TORQUE])
    assert not any(s for s, _ in stale.values())


def test_realtime_before_any_command_the_plant_goes_straight_and_coasts():
    u, stale = inputs().realtime_input(0.0)
    np.testing.assert_array_equal(u, np.zeros(6))
    assert all(s and age is None for s, age in stale.values())


def test_realtime_stale_steer_is_held_for_the_hold_time_then_straight_camber_and_torque_zero():
    p = inputs(stale_periods=3.0, hold=0.5)
    for channel, value in ((STEERING, 0.1), (CAMBER, 0.02), (WHEEL_COMMAND, TORQUE)):
        p.accept(channel, 0, value, 0.0)
    # Steer and camber stale after 3 x 20 ms, torque after 3 x 10 ms.
    u, stale = p.realtime_input(0.05)
    assert stale[WHEEL_COMMAND][0] and not stale[STEERING][0]
    np.testing.assert_array_equal(u, [0.1, 0.02, 0.0, 0.0, 0.0, 0.0])
    u, stale = p.realtime_input(0.07)             # steer stale from here: held
    assert stale[STEERING] == (True, pytest.approx(0.07))
    np.testing.assert_array_equal(u, [0.1, 0.0, 0.0, 0.0, 0.0, 0.0])
    u, _ = p.realtime_input(0.07 + 0.49)
    assert u[0] == 0.1
    u, _ = p.realtime_input(0.07 + 0.5)           # the hold is over: straight
    assert u[0] == 0.0
    # A fresh steer ends the fallback, and a new one starts its hold anew.
    p.accept(STEERING, 600_000_000, -0.05, 0.6)
    assert p.realtime_input(0.61)[0][0] == -0.05
    assert p.realtime_input(0.7)[0][0] == -0.05
    assert p.realtime_input(0.7 + 0.5)[0][0] == 0.0
