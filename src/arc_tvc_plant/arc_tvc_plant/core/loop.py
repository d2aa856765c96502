"""The plant node's tick protocol in both modes, without ROS (docs/sil.md).

``lockstep``: the state of tick k is published, the loop waits until every command tick k
needs carries ``t_k`` (:class:`~arc_tvc_core.schedule.PlantInputs`), integrates one tick and
repeats; while it waits it asks for the state to be published again every ``republish`` s, and
after ``timeout`` s without the commands the run fails. ``realtime``: the car is held at its
initial state (time stands still) until every channel has had a valid command, at most
``timeout`` s; then each tick integrates the latest commands under the fallback policy.

Times are seconds of a monotonic wall clock, passed in by the caller, so the protocol is
unit-tested without a clock or a graph.
"""

from __future__ import annotations

import enum

import numpy as np

from arc_tvc_core.schedule import FallbackPolicy, PlantInputs, Rates, Schedule
from arc_tvc_plant.core.plant import Plant


class Wait(enum.Enum):
    """Lockstep: what the waiting plant does at a wall-time check."""

    KEEP = 'keep waiting'
    REPUBLISH = 'publish the state of the tick again'
    TIME_OUT = 'fail the run'


class PlantLoop:
    """The plant, its input bookkeeping and its tick counter.

    Parameters
    ----------
    plant : Plant
    rates : Rates
    policy : FallbackPolicy
        Realtime fallbacks of stale commands.
    duration : float
        Run length [s]; 0: endless.
    lockstep : bool
    timeout : float
        Wall time [s]: lockstep, for the commands of each tick; realtime, for every channel's
        first valid command while the car is held.
    republish : float
        Lockstep: publish a tick's state again after this long without its commands [s]; 0:
        never.
    """

    def __init__(self, plant: Plant, rates: Rates, policy: FallbackPolicy, duration: float,
                 lockstep: bool, timeout: float, republish: float) -> None:
        self.plant = plant
        self.schedule = Schedule(rates)
        self.inputs = PlantInputs(self.schedule, policy)
        self.n_ticks = rates.n_ticks(duration)
        self.lockstep = lockstep
        self.timeout = timeout
        self.republish = republish
        self.k = 0
        self.holding = not lockstep
        """Realtime: the car is held at its initial state until every input is live."""
        self._wait_since: float | None = None
        self._sent_since = 0.0

    @property
    def stamp_ns(self) -> int:
        """Stamp of the current tick [ns]."""
        return self.schedule.stamp(self.k)

    @property
    def finished(self) -> bool:
        """Whether the run's last tick has been integrated (never, endless)."""
        return bool(self.n_ticks) and self.k >= self.n_ticks

    def progress(self) -> float | None:
        """The run's fraction done about every 10 % of its ticks, else None."""
        n = self.n_ticks
        if n and self.k % max(1, n // 10) == 0:
            return self.k / n
        return None

    def integrate(self, u: np.ndarray) -> None:
        """Integrate one tick with input ``u``, shape (6,) (see ``PlantInputs.input``)."""
        for _ in range(self.schedule.rates.steps_per_tick):
            self.plant.step(u)
        self.k += 1

    # -- lockstep ----------------------------------------------------------------------------

    def published(self, now: float) -> None:
        """Lockstep: the state of the current tick was published at ``now``; its wait starts."""
        self._wait_since = self._sent_since = now

    def ready_input(self) -> np.ndarray | None:
        """Lockstep: the input of the current tick once every command it needs is in."""
        if self.finished or not self.inputs.complete(self.k):
            return None
        return self.inputs.input()

    def check_wait(self, now: float) -> Wait:
        """Lockstep: what to do at ``now`` while waiting for the current tick's commands."""
        if self._wait_since is not None and now - self._wait_since >= self.timeout:
            return Wait.TIME_OUT
        if self.republish and now - self._sent_since >= self.republish:
            self._sent_since = now
            return Wait.REPUBLISH
        return Wait.KEEP

    def missing(self) -> list[str]:
        """Lockstep: the channels the current tick still waits for."""
        return self.inputs.missing(self.k)

    # -- realtime ----------------------------------------------------------------------------

    def silent(self) -> list[str]:
        """Realtime: the channels without a valid command yet; the hold ends when none is."""
        silent = [c for c, entry in self.inputs.latest.items() if entry is None]
        self.holding = bool(silent)
        return silent

    def hold_expired(self, now: float) -> bool:
        """Realtime: whether the car has been held ``timeout`` s (the first call starts it)."""
        if self._wait_since is None:
            self._wait_since = now
        return now - self._wait_since >= self.timeout
