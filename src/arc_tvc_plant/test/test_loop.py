"""The plant node's tick protocol (core.loop) without a graph: waits, time-outs, hold, end."""

import numpy as np

from arc_tvc_core.schedule import (
    CAMBER,
    PLANT_INPUTS,
    STEERING,
    WHEEL_COMMAND,
    FallbackPolicy,
    Rates,
)
from arc_tvc_plant.core.loop import PlantLoop, Wait

TICK = 10_000_000     # ns, 100 Hz
TORQUE = np.array([1.0, 2.0, 3.0, 4.0])


class CountingPlant:
    """Records every plant step's input (the loop only steps the plant)."""

    def __init__(self) -> None:
        self.inputs: list[np.ndarray] = []

    def step(self, u: np.ndarray) -> None:
        self.inputs.append(u.copy())


def loop(lockstep: bool = True, duration: float = 0.05, timeout: float = 10.0,
         republish: float = 1.0) -> PlantLoop:
    return PlantLoop(CountingPlant(), Rates(), FallbackPolicy(), duration, lockstep, timeout,
                     republish)


def send(lp: PlantLoop, channels, stamp_ns: int, wall: float = 0.0) -> None:
    values = {STEERING: 0.01, CAMBER: -0.02, WHEEL_COMMAND: TORQUE}
    for c in channels:
        lp.inputs.accept(c, stamp_ns, values[c], wall)


def test_a_lockstep_tick_integrates_only_once_every_command_it_needs_carries_its_stamp():
    lp = loop()
    send(lp, (STEERING, CAMBER), 0)
    assert lp.ready_input() is None and lp.missing() == [WHEEL_COMMAND]
    send(lp, (WHEEL_COMMAND,), TICK)          # the next tick's stamp does not count
    assert lp.ready_input() is None
    send(lp, (WHEEL_COMMAND,), 0)
    u = lp.ready_input()
    np.testing.assert_array_equal(u, [0.01, -0.02, *TORQUE])
    lp.integrate(u)
    # One tick is ten plant steps at the default rates, all with the tick's input.
    assert lp.k == 1 and lp.stamp_ns == TICK and len(lp.plant.inputs) == 10
    # Tick 1 is not an MPC tick: only its wheel command is needed, steer and camber held.
    assert lp.missing() == [WHEEL_COMMAND]


def test_a_lockstep_run_ends_after_its_ticks_and_takes_no_input_after():
    lp = loop(duration=0.02)
    for k in range(2):
        send(lp, PLANT_INPUTS, k * TICK)
        lp.integrate(lp.ready_input())
    assert lp.finished and lp.k == lp.n_ticks == 2
    send(lp, PLANT_INPUTS, 2 * TICK)
    assert lp.ready_input() is None


def test_a_waiting_tick_republishes_its_state_then_times_out():
    lp = loop(timeout=3.0, republish=1.0)
    lp.published(100.0)
    assert lp.check_wait(100.5) is Wait.KEEP
    assert lp.check_wait(101.0) is Wait.REPUBLISH
    assert lp.check_wait(101.5) is Wait.KEEP            # republish counts from the last one
    assert lp.check_wait(102.0) is Wait.REPUBLISH
    assert lp.check_wait(103.0) is Wait.TIME_OUT
    lp.published(103.0)                                 # a new tick starts its own wait
    assert lp.check_wait(104.0) is Wait.REPUBLISH


def test_without_republish_a_waiting_tick_only_times_out():
    lp = loop(timeout=2.0, republish=0.0)
    lp.published(0.0)
    assert [lp.check_wait(t) for t in (0.5, 1.0, 1.9, 2.0)] == [Wait.KEEP] * 3 + [Wait.TIME_OUT]


def test_realtime_holds_the_car_until_every_channel_had_a_valid_command():
    lp = loop(lockstep=False, timeout=5.0)
    assert lp.holding and lp.silent() == list(PLANT_INPUTS)
    assert not lp.hold_expired(10.0) and not lp.hold_expired(14.9)
    send(lp, (STEERING, WHEEL_COMMAND), 0)
    assert lp.silent() == [CAMBER] and lp.holding
    send(lp, (CAMBER,), 0)
    assert lp.silent() == [] and not lp.holding
    assert lp.k == 0 and lp.plant.inputs == []          # holding never integrated


def test_a_realtime_hold_fails_after_its_timeout():
    lp = loop(lockstep=False, timeout=5.0)
    assert not lp.hold_expired(10.0)
    assert lp.hold_expired(15.0)


def test_progress_is_reported_about_every_tenth_of_the_run_and_never_when_endless():
    lp = loop(duration=1.0)                             # 100 ticks
    seen = []
    for k in range(101):
        lp.k = k
        if (f := lp.progress()) is not None:
            seen.append(f)
    assert seen == [k / 10 for k in range(11)]
    endless = loop(duration=0.0)
    assert endless.progress() is None and not endless.finished
