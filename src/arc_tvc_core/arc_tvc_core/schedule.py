"""The loop rates and the one lockstep schedule of harness, plant, MPC and allocator.

One lockstep tick is one allocator period (the state rate). At tick k, ``t_k = k * tick``:

1. the plant's state of ``t_k`` is measured (published);
2. on MPC ticks (``k % ticks_per_mpc == 0``) the MPC steps on it;
3. the allocator steps on it with the MPC's demand of ``t_k`` on MPC ticks, the held one
   otherwise;
4. the plant integrates ``steps_per_tick`` plant steps with the commands stamped ``t_k`` (on
   MPC ticks steering, camber and wheel command; otherwise the wheel command, steer and camber
   held).

The in-process harness runs this loop directly; each node of the graph applies its part of it
through :class:`Schedule` and the plant's input bookkeeping :class:`PlantInputs`, so the two
are the same schedule by construction. Stamps are integer nanoseconds.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from arc_tvc_core.config import require
from arc_tvc_core.limits import RATE_MAX_HZ

STEERING = 'steering'
CAMBER = 'camber'
YAW_MOMENT = 'yaw_moment'
WHEEL_COMMAND = 'wheel_command'
PLANT_INPUTS = (STEERING, CAMBER, WHEEL_COMMAND)
COMMANDS = (STEERING, CAMBER, YAW_MOMENT, WHEEL_COMMAND)
"""Every command channel of the graph; any of them can come from an outside node."""
"""The plant's command channels, in the order of its input vector (steer, camber, 4 torques)."""


def _divides(a: float, b: float) -> bool:
    """Whether ``b / a`` is a whole number >= 1 (rates that divide into each other)."""
    ratio = b / a
    return abs(ratio - round(ratio)) < 1e-9 and round(ratio) >= 1


@dataclass(frozen=True)
class Rates:
    """Loop rates [Hz]: plant integration, MPC, allocator (= state rate = lockstep tick).

    The allocator period must be a whole number of plant steps and divide the MPC period.
    """

    plant_hz: float = 1000.0          # plant integration rate [Hz]
    mpc_hz: float = 50.0              # MPC rate [Hz] (the MPC's Ts is 1 / mpc_hz)
    allocator_hz: float = 100.0       # allocator rate = state rate = lockstep tick [Hz]

    def validate(self) -> None:
        # The nodes without a plant rate of their own use allocator_hz as plant_hz: checked
        # first, the error names the rate they were given.
        for name in ('allocator_hz', 'mpc_hz', 'plant_hz'):
            value = getattr(self, name)
            require(0.0 < value <= RATE_MAX_HZ, name, f'must be in (0, {RATE_MAX_HZ:g}] Hz')
        require(_divides(self.allocator_hz, self.plant_hz), 'allocator_hz',
                f'must divide plant_hz ({self.plant_hz:g} Hz) into whole plant steps')
        require(_divides(self.mpc_hz, self.allocator_hz), 'mpc_hz',
                f'must divide allocator_hz ({self.allocator_hz:g} Hz): the allocator period '
                'must divide the MPC period')

    @property
    def steps_per_tick(self) -> int:
        """Plant steps per lockstep tick (the allocator period)."""
        return round(self.plant_hz / self.allocator_hz)

    @property
    def ticks_per_mpc(self) -> int:
        """Allocator ticks per MPC period."""
        return round(self.allocator_hz / self.mpc_hz)

    @property
    def dt(self) -> float:
        """Plant step [s]."""
        return 1.0 / self.plant_hz

    @property
    def tick_ns(self) -> int:
        """Lockstep tick (allocator period) [ns]."""
        return period_ns(self.allocator_hz)

    @property
    def mpc_ns(self) -> int:
        """MPC period [ns]."""
        return period_ns(self.mpc_hz)

    def n_ticks(self, duration: float) -> int:
        """Ticks of a run of ``duration`` [s]."""
        return round(duration * self.allocator_hz)


def period_ns(rate_hz: float) -> int:
    """Period [ns] of a rate (the rates of a run divide 1 s into whole nanoseconds)."""
    return round(1e9 / rate_hz)


class Schedule:
    """Which step happens on which tick (see the module docstring).

    Parameters
    ----------
    rates : Rates
    """

    def __init__(self, rates: Rates) -> None:
        self.rates = rates
        self.tick_ns = rates.tick_ns
        self.mpc_ns = rates.mpc_ns
        self.ticks_per_mpc = rates.ticks_per_mpc

    def stamp(self, k: int) -> int:
        """Stamp of tick ``k`` [ns]."""
        return k * self.tick_ns

    def mpc_tick(self, k: int) -> bool:
        """Whether the MPC steps at tick ``k``."""
        return k % self.ticks_per_mpc == 0

    def mpc_stamp(self, stamp_ns: int) -> bool:
        """Whether a state stamped ``stamp_ns`` is one the MPC steps on (lockstep)."""
        return stamp_ns % self.mpc_ns == 0

    def mpc_due(self, stamp_ns: int, last_ns: int | None) -> bool:
        """Realtime: whether a state stamped ``stamp_ns`` is due an MPC step.

        The first state, then the first one at least one MPC period (less half a tick) after
        the state of the last step: with the plant's stamps, the states of the lockstep ticks.
        """
        return last_ns is None or stamp_ns - last_ns >= self.mpc_ns - self.tick_ns // 2

    def demand_ready(self, state_ns: int, demand_ns: int | None) -> bool:
        """Lockstep: whether the allocator may step on the state ``state_ns``.

        On MPC ticks it waits for the demand computed on that state; otherwise it takes the
        latest one (there must be one).
        """
        if demand_ns is None:
            return False
        return not self.mpc_stamp(state_ns) or demand_ns == state_ns

    def plant_needs(self, k: int) -> tuple[str, ...]:
        """The plant's channels that must carry the stamp of tick ``k`` before it integrates."""
        return PLANT_INPUTS if self.mpc_tick(k) else (WHEEL_COMMAND,)


@dataclass(frozen=True)
class FallbackPolicy:
    """What the plant applies in realtime when a command goes stale (docs/sil.md, "Realtime").

    A command older than ``stale_periods`` of its channel's period is stale: steer is held for
    ``fallback_hold`` [s], then commanded straight (0); camber goes to 0; torques to 0 (coast).
    """

    stale_periods: float = 3.0
    fallback_hold: float = 0.5


class PlantInputs:
    """The plant's latest valid command per channel, and how it turns them into its input.

    Lockstep: :meth:`complete` says when every channel tick k needs carries ``t_k``;
    :meth:`input` is then the plant input. Realtime: :meth:`realtime_input` applies the latest
    commands, or :class:`FallbackPolicy` for each stale one. Wall times are seconds of a
    monotonic clock.

    Parameters
    ----------
    schedule : Schedule
    policy : FallbackPolicy
    """

    def __init__(self, schedule: Schedule, policy: FallbackPolicy) -> None:
        self.schedule = schedule
        self.policy = policy
        r = schedule.rates
        self.periods = {STEERING: 1.0 / r.mpc_hz, CAMBER: 1.0 / r.mpc_hz,
                        WHEEL_COMMAND: 1.0 / r.allocator_hz}
        self.latest: dict[str, tuple[int, object, float] | None] = dict.fromkeys(PLANT_INPUTS)
        """Per channel: (stamp [ns], value, wall time received [s]) of the last valid one."""
        self._steer_stale_since: float | None = None

    def accept(self, channel: str, stamp_ns: int, value: float | np.ndarray,
               wall: float) -> None:
        """Record a valid command (validation is the caller's: a rejected one never gets here)."""
        self.latest[channel] = (stamp_ns, value, wall)

    def missing(self, k: int) -> list[str]:
        """Lockstep: the channels of tick ``k`` not yet stamped ``t_k``."""
        t_ns = self.schedule.stamp(k)
        return [c for c in self.schedule.plant_needs(k)
                if self.latest[c] is None or self.latest[c][0] != t_ns]

    def complete(self, k: int) -> bool:
        """Lockstep: whether every command tick ``k`` needs has arrived."""
        return not self.missing(k)

    def input(self) -> np.ndarray:
        """Plant input ``[delta_f, gamma_r, T_fl, T_fr, T_rl, T_rr]`` of the latest commands."""
        return _plant_input(self.latest[STEERING][1], self.latest[CAMBER][1],
                            self.latest[WHEEL_COMMAND][1])

    def stale(self, now: float) -> dict[str, tuple[bool, float | None]]:
        """Per channel: (stale, age [s] of its last command or None if never received)."""
        out = {}
        for channel, entry in self.latest.items():
            age = None if entry is None else now - entry[2]
            limit = self.policy.stale_periods * self.periods[channel]
            out[channel] = (age is None or age > limit, age)
        return out

    def realtime_input(self, now: float
                       ) -> tuple[np.ndarray, dict[str, tuple[bool, float | None]]]:
        """Realtime: the plant input at wall time ``now`` with the fallbacks, and :meth:`stale`."""
        stale = self.stale(now)
        steer = self.latest[STEERING]
        if stale[STEERING][0]:
            self._steer_stale_since = self._steer_stale_since or now
            keep = (steer is not None
                    and now - self._steer_stale_since < self.policy.fallback_hold)
            delta = steer[1] if keep else 0.0
        else:
            self._steer_stale_since = None
            delta = steer[1]
        gamma = 0.0 if stale[CAMBER][0] else self.latest[CAMBER][1]
        torque = np.zeros(4) if stale[WHEEL_COMMAND][0] else self.latest[WHEEL_COMMAND][1]
        return _plant_input(delta, gamma, torque), stale


def _plant_input(delta: float, gamma: float, torque: Sequence[float]) -> np.ndarray:
    return np.concatenate([[delta, gamma], torque])
