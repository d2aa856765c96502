"""External influences on the car: road grade and bank along ground X, and a constant wind.

One frozen object, :class:`Environment`, read strictly from the ``environment:`` mapping of a
scenario (docs/plant.md, "Environment"). The plant applies it (:meth:`Plant.set_environment
<arc_tvc_plant.core.plant.Plant.set_environment>`); the controllers are not told of it (like
the road friction, it is what the car meets, not what it knows).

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
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from arc_tvc_core.config import ConfigError, from_mapping, parse_yaml, require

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
