"""External influences on the car: road grade and bank along ground X, and a wind.

One frozen object, :class:`Environment`, read strictly from the ``environment:`` mapping of a
scenario (docs/plant.md, "Environment"), or from an ``arc_tvc_msgs/Environment`` message during
a run (:func:`environment_update`, :class:`EnvironmentUpdates`). The plant applies it
(:meth:`Plant.set_environment <arc_tvc_plant.core.plant.Plant.set_environment>`); the
controllers are not told of it (like the road friction, it is what the car meets, not what it
knows).

Geometry: under the car the road is the plane through the contact patch whose slope along
ground +X is the grade angle and along ground +Y the bank angle, both taken at the CG's ground
X. Grade > 0: the road rises toward +X (uphill for a car driving toward +X). Bank > 0: the
road's +Y (left, for a car driving toward +X) side is higher (a right-hand rotation of the road
about the ground X axis). The wind is the air's velocity over the ground [m/s] in ground axes:
a car driving toward +X meets a headwind of 10 m/s with ``wind: [-10.0, 0.0]``.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from arc_tvc_core.config import ConfigError, from_mapping, parse_yaml, require
from arc_tvc_core.validate import Reason

ANGLE_MAX = 0.35
"""Largest grade or bank angle accepted [rad] (20 deg, a 36 % grade)."""

WIND_MAX = 60.0
"""Largest wind speed accepted [m/s]."""


@dataclass(frozen=True)
class RoadProfile:
    """An angle [rad] along ground X [m]: linear between the points, constant beyond the ends.

    One point is a constant angle (``{angle: [0.05]}``: ``x`` defaults to ``[0.0]``).
    """

    angle: tuple[float, ...] = (0.0,)   # angle at each point [rad]
    x: tuple[float, ...] = (0.0,)       # ground X of each point, increasing [m]

    def validate(self) -> None:
        require(len(self.angle) >= 1, 'angle', 'needs at least one point')
        require(len(self.x) == len(self.angle), 'x',
                f'must have as many points as angle ({len(self.angle)}), got {len(self.x)}')
        require(all(b > a for a, b in zip(self.x, self.x[1:])), 'x', 'must increase strictly')
        require(all(abs(v) <= ANGLE_MAX for v in self.angle), 'angle',
                f'must lie within +-{ANGLE_MAX} rad')

    @property
    def flat(self) -> bool:
        """Whether the angle is zero everywhere."""
        return all(v == 0.0 for v in self.angle)

    def at(self, x: np.ndarray | float) -> np.ndarray:
        """The angle [rad] at ground X ``x`` [m] (any shape)."""
        return np.interp(x, self.x, self.angle)


@dataclass(frozen=True)
class Environment:
    """Road grade and bank along ground X and a constant wind (module docstring).

    Attributes
    ----------
    grade : RoadProfile
        Road slope angle along ground +X [rad], positive uphill toward +X.
    bank : RoadProfile
        Road cross-slope angle along ground +Y [rad], positive with the +Y side higher.
    wind : tuple of 2 floats
        Air velocity over the ground in ground axes (X, Y) [m/s].
    """

    grade: RoadProfile = field(default_factory=RoadProfile)   # slope along +X, uphill positive
    bank: RoadProfile = field(default_factory=RoadProfile)    # cross-slope, +Y side up positive
    wind: tuple[float, float] = (0.0, 0.0)   # air velocity over the ground (X, Y) [m/s]

    def validate(self) -> None:
        require(math.hypot(*self.wind) <= WIND_MAX, 'wind', f'must not exceed {WIND_MAX} m/s')

    @property
    def any(self) -> bool:
        """Whether anything differs from a level road in still air."""
        return not (self.grade.flat and self.bank.flat and self.wind == (0.0, 0.0))

    @property
    def varying(self) -> bool:
        """Whether grade or bank change along X (else they are read once)."""
        return len(set(self.grade.angle)) > 1 or len(set(self.bank.angle)) > 1

    def to_mapping(self) -> dict[str, Any]:
        """The ``environment:`` mapping that :func:`environment_from_mapping` reads back.

        Through ``yaml.safe_dump`` it travels as one ROS string parameter.
        """
        out = dataclasses.asdict(self)
        out['wind'] = list(self.wind)
        for name in ('grade', 'bank'):
            out[name] = {k: list(v) for k, v in out[name].items()}
        return out


def environment_from_mapping(data: dict[str, Any], source: str) -> Environment:
    """Read an ``environment:`` mapping strictly (ConfigError naming ``source`` and the key)."""
    return from_mapping(Environment, data, source, prefix='environment.')


def environment_from_text(text: str) -> Environment:
    """The :class:`Environment` of a YAML text (the plant node's ``environment`` parameter).

    Empty text: level road, still air. Raises ``ValueError('environment...: <what>')``.
    """
    try:
        data = parse_yaml(text, 'environment') if text.strip() else {}
    except ConfigError as exc:
        raise ValueError(f'environment: {exc.message}') from exc
    if not isinstance(data, dict):
        raise ValueError(f'environment: expected a YAML mapping, got {text!r}')
    try:
        return environment_from_mapping(data, 'environment')
    except ConfigError as exc:
        raise ValueError(str(exc).removeprefix('environment: ')) from exc


_FIELDS = {'grade.angle': 'grade', 'grade.x': 'grade_x', 'bank.angle': 'bank',
           'bank.x': 'bank_x', 'wind': 'wind'}
"""The ``environment:`` mapping's keys -> the ``arc_tvc_msgs/Environment`` fields."""


def environment_update(grade_x: Sequence[float], grade: Sequence[float],
                       bank_x: Sequence[float], bank: Sequence[float],
                       wind: Sequence[float]) -> Environment | Reason:
    """The :class:`Environment` of an ``arc_tvc_msgs/Environment``'s fields, or why not.

    Parameters
    ----------
    grade_x, grade, bank_x, bank : sequence of float
        The road profiles' points: ground X [m] and angle [rad]; both empty: level.
    wind : sequence of 3 floats
        Air velocity over the ground in map axes [m/s]; z must be 0.

    Returns
    -------
    Environment or Reason
        The reason names the message's field (``grade_x: must increase strictly``).
    """
    fields = {'grade_x': grade_x, 'grade': grade, 'bank_x': bank_x, 'bank': bank, 'wind': wind}
    for name, values in fields.items():
        if not np.all(np.isfinite(np.asarray(values, dtype=float))):
            return Reason(name, 'nonfinite', 'must be finite')
    if wind[2] != 0.0:
        return Reason('wind.z', 'out_of_range', 'must be 0 (the wind is horizontal)')
    data: dict[str, Any] = {'wind': [float(wind[0]), float(wind[1])]}
    for name in ('grade', 'bank'):
        x, angle = fields[f'{name}_x'], fields[name]
        if not len(x) and not len(angle):
            continue
        # Sizes are the message's own rule (one kind); the profile's validation gives the rest.
        if not len(angle):
            return Reason(name, 'wrong_size', f'is empty while {name}_x has {len(x)} points')
        if len(x) != len(angle):
            return Reason(f'{name}_x', 'wrong_size',
                          f'must have as many points as {name} ({len(angle)}), got {len(x)}')
        data[name] = {'x': [float(v) for v in x], 'angle': [float(v) for v in angle]}
    try:
        return environment_from_mapping(data, 'environment')
    except ConfigError as exc:
        key = exc.key.removeprefix('environment.')
        return Reason(_FIELDS.get(key, key), 'out_of_range', exc.message)


class EnvironmentUpdates:
    """Environments that take effect from their stamps on (the plant's ``environment`` input).

    Stamps arrive increasing (the input's stamp rule). :meth:`due` gives the newest one whose
    stamp has been reached, so an environment applies from the first tick stamped at or after
    it, and one published ahead of the plant's clock applies exactly there.
    """

    def __init__(self) -> None:
        self._pending: list[tuple[int, Environment]] = []

    def add(self, stamp_ns: int, environment: Environment) -> None:
        """Queue ``environment`` to apply from ``stamp_ns`` [ns] on."""
        self._pending.append((stamp_ns, environment))

    def due(self, t_ns: int) -> Environment | None:
        """The newest queued environment stamped at or before ``t_ns``, if any (taken)."""
        taken = None
        while self._pending and self._pending[0][0] <= t_ns:
            taken = self._pending.pop(0)[1]
        return taken
