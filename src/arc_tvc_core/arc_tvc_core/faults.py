"""Actuator faults and road friction changes of a run: what is injected, where and when.

One frozen object, :class:`Faults`, read strictly from the ``faults:`` mapping of a scenario
(docs/faults.md). Three parties use it, each with a few lines:

- the plant applies the actuator faults physically (``arc_tvc_plant.core.plant.Plant.set_faults``)
  and the road friction under each wheel's contact point (``arc_tvc_plant.core.road``);
- the controllers are told of the actuator faults as a car's fault manager would tell them
  (:class:`FaultManager`: the failed motors for the allocator, the stuck camber angle for the
  MPC's ``freeze_channel``);
- road friction changes are never told to the controllers: they get the friction estimate of
  the scenario (``mu_estimate``, default its ``mu``), not the friction under the wheels.

Times are simulated time [s]; an event at ``t`` acts from the first plant step and the first
controller tick that start at or after ``t`` (:data:`T_TOL` absorbs float rounding of k * dt).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from arc_tvc_core.config import from_mapping, require
from arc_tvc_core.limits import MU_RANGE
from arc_tvc_core.vehicle import WHEELS

T_TOL = 1e-9
"""Tolerance [s] of the time comparisons: an event at t acts on a step starting at t - T_TOL."""

def check_mu(value: float, name: str) -> None:
    """``validate()`` helper: ``value`` in :data:`~arc_tvc_core.limits.MU_RANGE`."""
    require(MU_RANGE[0] <= value <= MU_RANGE[1], name,
            f'must be in [{MU_RANGE[0]}, {MU_RANGE[1]}]')


@dataclass(frozen=True)
class MotorFailure:
    """In-wheel motor ``wheel`` gives zero torque from time ``t`` [s] on (inverter off)."""

    wheel: Literal['fl', 'fr', 'rl', 'rr']   # the failed motor
    t: float                        # s, time of the failure

    def validate(self) -> None:
        require(self.t >= 0.0, 't', 'must not be negative')

    @property
    def index(self) -> int:
        """Position of the wheel in FL, FR, RL, RR order."""
        return WHEELS.index(self.wheel)


@dataclass(frozen=True)
class CamberStuck:
    """The rear camber actuator stops at its angle of time ``t`` [s] and holds it."""

    t: float                        # s, from this time on the actuator holds its angle

    def validate(self) -> None:
        require(self.t >= 0.0, 't', 'must not be negative')


@dataclass(frozen=True)
class MuStep:
    """Road friction ``mu`` from ground X >= ``x`` [m] on (under each wheel separately)."""

    x: float                        # m, ground X from which the friction changes
    mu: float                       # friction from x on [-]

    def validate(self) -> None:
        check_mu(self.mu, 'mu')


@dataclass(frozen=True)
class SplitMu:
    """Split friction over ground X in ``x`` = [start, end] [m].

    Wheels left of the reference path's centreline get ``mu_left``, right of it ``mu_right``.
    """

    x: tuple[float, float]          # m, ground X range [start, end] of the section
    mu_left: float                  # friction left of the path's centreline [-]
    mu_right: float                 # friction right of it [-]

    def validate(self) -> None:
        require(self.x[0] < self.x[1], 'x', 'must be [start, end] with start < end')
        check_mu(self.mu_left, 'mu_left')
        check_mu(self.mu_right, 'mu_right')


@dataclass(frozen=True)
class Faults:
    """What a scenario injects (every part optional; the default is a nominal run)."""

    motor_failures: tuple[MotorFailure, ...] = ()
    camber_stuck: CamberStuck | None = None
    mu_step: MuStep | None = None
    split_mu: SplitMu | None = None

    def validate(self) -> None:
        wheels = [f.wheel for f in self.motor_failures]
        require(len(set(wheels)) == len(wheels), 'motor_failures',
                'each wheel may fail once')

    @property
    def any(self) -> bool:
        """Whether anything is injected (False: a nominal run)."""
        return self != Faults()

    @property
    def road_changes(self) -> bool:
        """Whether the road friction is not uniform (a mu step or a split section)."""
        return self.mu_step is not None or self.split_mu is not None

    def failed_motors(self, t: float) -> np.ndarray:
        """Motors failed at time ``t`` [s], bool (4,), FL, FR, RL, RR."""
        out = np.zeros(4, dtype=bool)
        for f in self.motor_failures:
            out[f.index] = t >= f.t - T_TOL
        return out

    def camber_stuck_at(self, t: float) -> bool:
        """Whether the camber actuator is stuck at time ``t`` [s]."""
        return self.camber_stuck is not None and t >= self.camber_stuck.t - T_TOL

    def actuator_events(self) -> list[tuple[float, str, int]]:
        """Actuator faults in time order: (t [s], 'motor_failure' | 'camber_stuck', wheel).

        ``wheel`` is the motor's index in FL, FR, RL, RR order, -1 for the camber actuator.
        """
        events = [(f.t, 'motor_failure', f.index) for f in self.motor_failures]
        if self.camber_stuck is not None:
            events.append((self.camber_stuck.t, 'camber_stuck', -1))
        return sorted(events)

    def to_mapping(self) -> dict[str, Any]:
        """The ``faults:`` mapping that :func:`faults_from_mapping` reads back.

        Absent parts are left out. Through ``yaml.safe_dump`` it travels as one ROS string
        parameter (docs/faults.md).
        """
        out = {}
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            if value is None or value == ():
                continue
            if isinstance(value, tuple):
                out[f.name] = [dataclasses.asdict(v) for v in value]
            else:
                out[f.name] = {k: list(v) if isinstance(v, tuple) else v
                               for k, v in dataclasses.asdict(value).items()}
        return out


def faults_from_mapping(data: dict[str, Any], source: str) -> Faults:
    """Read a ``faults:`` mapping strictly (ConfigError naming ``source`` and ``faults.<key>``)."""
    return from_mapping(Faults, data, source, prefix='faults.')


class FaultManager:
    """What a car's fault manager tells the controllers, tick by tick.

    Parameters
    ----------
    faults : Faults
        The run's faults. Road friction is not reported (no estimator): see the module docstring.

    Examples
    --------
    Allocator, every tick: ``allocator.step(mz, fx, state, failed=fm.failed_motors(t))``.
    MPC, every tick before its step::

        hold = fm.camber_hold(t, measured_gamma)
        if hold is not None:
            mpc.freeze_channel(1, hold)
    """

    def __init__(self, faults: Faults) -> None:
        self.faults = faults
        self._camber_reported = False

    def failed_motors(self, t: float) -> np.ndarray:
        """Failed motors at ``t`` [s], bool (4,): the allocator bounds them to zero torque."""
        return self.faults.failed_motors(t)

    def camber_hold(self, t: float, gamma_measured: float) -> float | None:
        """The stuck camber angle [rad] once, at the first call at or after the fault; else None.

        ``gamma_measured`` is the actuator's encoder reading (the angle it stopped at).
        """
        if self._camber_reported or not self.faults.camber_stuck_at(t):
            return None
        self._camber_reported = True
        return float(gamma_measured)
