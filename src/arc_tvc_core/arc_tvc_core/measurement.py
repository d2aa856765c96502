"""What the car measures, and the simulator's truth beside it.

:class:`Measurement` is the one input type of both controllers (the MPC and the allocator),
made by the plant core in process and by the conversion layer from ``VehicleState`` in the
graph. :class:`PlantTruth` holds what only a simulator knows (tire forces, loads, slips); it is
for logging and analysis, never a controller's input. Axes ISO 8855, SI units, wheel arrays of
shape (4,) in the order FL, FR, RL, RR.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True, eq=False)
class Measurement:
    """The sensors' view (INS/GNSS pose, IMU, wheel speeds, actuator encoders, friction estimate).

    Attributes
    ----------
    t : float
        Time of the sample [s].
    x, y, psi : float
        CG position [m] and heading [rad] in the ground frame ``map``.
    vx, vy : float
        Body-frame velocity of the CG [m/s].
    r : float
        Yaw rate [rad/s], counter-clockwise positive.
    ax, ay : float
        Body-frame specific force at the CG, what an accelerometer reads [m/s^2]: the
        acceleration ``dvx/dt - vy r``, ``dvy/dt + vx r`` minus the gravity component in the
        road plane (on a level road, the acceleration itself).
    omega : ndarray, shape (4,)
        Wheel spin speeds [rad/s].
    delta_f : float
        Actual front road-wheel angle [rad], positive = turned left.
    gamma_r : float
        Actual rear camber actuator angle [rad] (the paper's sign, docs/interfaces.md).
    mu_estimate : float
        The car's road friction estimate [-] (its source: docs/interfaces.md, "Friction
        estimate").
    """

    t: float
    x: float
    y: float
    psi: float
    vx: float
    vy: float
    r: float
    ax: float
    ay: float
    omega: np.ndarray
    delta_f: float
    gamma_r: float
    mu_estimate: float

    @property
    def beta(self) -> float:
        """Sideslip angle of the CG, ``atan2(vy, vx)`` [rad]."""
        return math.atan2(self.vy, self.vx)


@dataclass(frozen=True, eq=False)
class PlantTruth:
    """Simulator internals at one instant (arrays of shape (4,), order FL, FR, RL, RR).

    Attributes
    ----------
    fx, fy : ndarray
        Tire forces in each wheel's frame [N] (rolling resistance not included).
    mz : ndarray
        Tire aligning moments about the road normal [N*m] (part of the body's yaw moment).
    fz : ndarray
        Vertical loads [N].
    alpha : ndarray
        Lagged (force-producing) slip angles [rad], ISO sign.
    kappa : ndarray
        Lagged slip ratios [-].
    camber : ndarray
        Inclination angle to the road [rad] (actuator + roll camber), ISO sign.
    roll, roll_rate : float
        Sprung-mass roll angle [rad] and rate [rad/s], positive = right side down.
    torque : ndarray
        Motor torques delivered [N*m].
    torque_limit : ndarray
        Motor envelope at the current wheel speeds [N*m].
    delta_cmd, gamma_cmd : float
        Steer and camber commands [rad] the plant applies over the step (lockstep: tick) that
        starts at this instant, as it took them: the accepted commands (in realtime with its
        stale-command fallbacks), before its amplitude clip and faults, whose effect shows in
        the actual angles.
    torque_cmd : ndarray
        Motor torque commands [N*m] taken likewise, before the motor envelope and faults (the
        delivered torque is ``torque``).
    """

    fx: np.ndarray
    fy: np.ndarray
    mz: np.ndarray
    fz: np.ndarray
    alpha: np.ndarray
    kappa: np.ndarray
    camber: np.ndarray
    roll: float
    roll_rate: float
    torque: np.ndarray
    torque_limit: np.ndarray
    delta_cmd: float
    gamma_cmd: float
    torque_cmd: np.ndarray
