"""Limits shared by every layer: friction range, stability envelope, plausible magnitudes.

One definition each, used by the plant's parameters, the MPC's envelope, the allocator's
stability index (eq. 27), input validation and the config loaders.
"""

from __future__ import annotations

import math

from arc_tvc_core.vehicle import G

MU_RANGE = (0.05, 1.5)
"""Road friction coefficients the stack accepts [-] (road, estimate, fault scenarios)."""

BETA_MAX_COEFF = 0.02
"""Eq. 27: beta_max = atan(0.02 mu g) [s^2/m]."""

BETA_EQ26_COEFF = 0.025
"""Eq. 26 as printed: beta_max = atan(0.025 mu g / v_x^2) [-]."""

POSITION_MAX = 1.0e6
"""Largest plausible ground coordinate [m] (a map of 1000 km): states and paths."""

RATE_MAX_HZ = 10000.0
"""Highest loop rate any scenario or node may ask for [Hz] (plant 1 kHz by default)."""

DURATION_MAX_S = 3600.0
"""Longest run a scenario may ask for [s] (the in-process log holds every tick)."""

STATE_RANGES: dict[str, tuple[float, str]] = {
    'x': (POSITION_MAX, 'm'), 'y': (POSITION_MAX, 'm'),
    'psi': (1.0e3, 'rad'),                   # the heading may be unwrapped, but not unbounded
    'vx': (100.0, 'm/s'),                    # 360 km/h, far above any scenario (140 km/h)
    'vy': (50.0, 'm/s'),                     # a car sliding fully sideways at 180 km/h
    'r': (10.0, 'rad/s'),                    # a spinning car reaches ~3
    'ax': (50.0, 'm/s^2'), 'ay': (50.0, 'm/s^2'),   # 5 g, beyond any tire (mu <= 1.5)
    'omega': (1000.0, 'rad/s'),              # 325 m/s at the rim, a free-spinning wheel too
}
"""Physically plausible magnitudes of the measured quantities (|value| <= bound); delta_f and
gamma_r are bounded by the actuator limits, mu_estimate by :data:`MU_RANGE`."""


def beta_max(mu: float) -> float:
    """Sideslip bound of the stable envelope [rad], eq. 27: ``atan(0.02 mu g)``."""
    return math.atan(BETA_MAX_COEFF * mu * G)


def beta_max_eq26(mu: float, vx: float) -> float:
    """Sideslip bound of eq. 26 as printed [rad]: ``atan(0.025 mu g / vx^2)`` (near zero)."""
    return math.atan(BETA_EQ26_COEFF * mu * G / (vx * vx))


def yaw_rate_max(mu: float, vx: float, v_min: float) -> float:
    """Yaw-rate bound of the stable envelope [rad/s], eq. 27: ``mu g / max(vx, v_min)``.

    In steady cornering ``a_y = v_x r``, so this is ``|a_y| <= mu g``.
    """
    return mu * G / max(vx, v_min)


def stability_index(vx: float, vy: float, r: float, mu: float, v_min: float) -> float:
    """Phase-plane stability index of eq. 27 [-].

    ``sqrt((r / r_max)^2 + (beta / beta_max)^2)`` with ``beta = atan2(vy, vx)`` and the bounds
    of :func:`yaw_rate_max` and :func:`beta_max`.
    """
    return math.hypot(r / yaw_rate_max(mu, vx, v_min), math.atan2(vy, vx) / beta_max(mu))


def mu_in_range(mu: float) -> bool:
    """Whether ``mu`` lies in :data:`MU_RANGE`."""
    return MU_RANGE[0] <= mu <= MU_RANGE[1]
