"""Vehicle data shared by the plant and both controllers (paper Table 1).

One set of geometry, masses and motor limits serves the plant, the MPC model and the allocator,
so that no layer silently works with another car. Axes follow ISO 8855 (x forward, y left,
z up); angles in rad, lengths in m, forces in N, torques in N*m, speeds in rad/s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np

from arc_tvc_core.config import load, require

G = 9.81
"""Gravitational acceleration [m/s^2]."""

WHEELS = ('fl', 'fr', 'rl', 'rr')
"""Wheel order used by every array of shape (4,) in the stack."""


@dataclass(frozen=True)
class TireSlopeFit:
    """Coefficients of the secant-slope correction k of eq. 9 per axle.

    ``k(x) = (1 + num . [x, x^2, ...]) / (1 + den . [x, x^2, ...])`` with x = |alpha| / mu;
    written by ``scripts/fit_tire_slope --write`` into the allocator's and the MPC's parameter
    files (both controllers see one tire).
    """

    front_num: tuple[float, ...] = ()   # front axle: numerator coefficients of x, x^2, ...
    front_den: tuple[float, ...] = ()   # front axle: denominator coefficients of x, x^2, ...
    rear_num: tuple[float, ...] = ()    # rear axle: numerator coefficients
    rear_den: tuple[float, ...] = ()    # rear axle: denominator coefficients
    x_max: float = 0.25       # rad, upper end of the fitted range of |alpha| / mu
    source: str = ''          # command that produced the coefficients

    def validate(self) -> None:
        require(self.x_max > 0.0, 'x_max', 'must be positive')


@dataclass(frozen=True)
class VehicleParams:
    """Paper Table 1 plus the motor envelope; see docs/plant.md for every source."""

    m_sprung: float = 1370.0          # kg, Table 1
    m_unsprung: float = 160.0         # kg, Table 1 (2 x 80 kg)
    a: float = 1.11                   # m, CG to front axle, Table 1
    b: float = 1.67                   # m, CG to rear axle, Table 1
    track: float = 1.55               # m, Table 1 (front and rear)
    h_cg: float = 0.52                # m, Table 1
    r_w: float = 0.325                # m, wheel radius, Table 1
    I_z: float = 2315.0               # kg*m^2, Table 1
    C_f: float = 103920.0             # N/rad, front axle cornering stiffness, Table 1
    C_r: float = 73637.0              # N/rad, rear axle cornering stiffness, Table 1
    C_gamma: float = 6188.0           # N/rad, rear axle camber stiffness magnitude, Table 1
    T_max: float = 650.0              # N*m, continuous in-wheel-motor torque, Table 1
    omega_base_rpm: float = 800.0     # rpm, motor base speed, Table 1
    steer_ratio: float = 15.84        # steering wheel to road wheel, Table 1
    # Actuator limits shared by the plant actuators and the MPC constraints (docs/plant.md).
    delta_max: float = 0.524          # rad, road-wheel angle (30 deg)
    delta_rate_max: float = 1.0       # rad/s, road-wheel rate (~900 deg/s at the hand wheel)
    gamma_max: float = 0.0873         # rad, rear active camber (5 deg)
    gamma_rate_max: float = 0.35      # rad/s, rear active camber (20 deg/s)

    def validate(self) -> None:
        for name in ('m_sprung', 'a', 'b', 'track', 'h_cg', 'r_w', 'I_z', 'C_f', 'C_r',
                     'C_gamma', 'T_max', 'omega_base_rpm', 'steer_ratio', 'delta_max',
                     'delta_rate_max', 'gamma_max', 'gamma_rate_max'):
            require(getattr(self, name) > 0.0, name, 'must be positive')
        require(self.m_unsprung >= 0.0, 'm_unsprung', 'must not be negative')

    @property
    def m(self) -> float:
        """Total mass [kg]."""
        return self.m_sprung + self.m_unsprung

    @property
    def l(self) -> float:  # noqa: E743 - the paper's wheelbase symbol
        """Wheelbase [m]."""
        return self.a + self.b

    @property
    def omega_base(self) -> float:
        """Motor base speed [rad/s]."""
        return self.omega_base_rpm * math.pi / 30.0

    @property
    def mz_max(self) -> float:
        """Largest yaw moment [N*m] the four motors can make below base speed (+-T_max)."""
        return 2.0 * self.track * self.T_max / self.r_w

    @property
    def camber_force_gain(self) -> float:
        """Signed rear-axle camber stiffness dF_yr/dgamma_r [N/rad] in ISO axes.

        The paper's positive camber is a rotation of both rear wheels in the direction of
        positive roll (top of the wheel toward -y); camber thrust then points to -y, so in ISO
        axes eq. 11 reads F_yr_gamma = -C_gamma * gamma_r. The paper's own eq. 11 (+C_gamma)
        holds in SAE axes (y right). Every layer uses this one signed gain.
        """
        return -self.C_gamma

    def static_loads(self) -> np.ndarray:
        """Static vertical wheel loads [N], shape (4,), order FL, FR, RL, RR."""
        front = self.m * G * self.b / self.l / 2.0
        rear = self.m * G * self.a / self.l / 2.0
        return np.array([front, front, rear, rear])

    def wheel_positions(self) -> np.ndarray:
        """Wheel contact points relative to the CG [m], shape (4, 2): columns x, y."""
        half = self.track / 2.0
        return np.array([[self.a, half], [self.a, -half], [-self.b, half], [-self.b, -half]])


def motor_torque_limit(omega: np.ndarray | float, T_max: float,
                       omega_base: float) -> np.ndarray | float:
    """In-wheel-motor torque envelope [N*m].

    Parameters
    ----------
    omega : array_like, shape (n,) or scalar
        Wheel (= motor) speed [rad/s], any sign.
    T_max : float
        Continuous torque below base speed [N*m].
    omega_base : float
        Base speed [rad/s]; above it the motor runs at constant power T_max * omega_base.

    Returns
    -------
    ndarray or float
        Largest torque magnitude the motor can deliver at ``omega``.
    """
    w = np.abs(omega)
    return T_max * omega_base / np.maximum(w, omega_base)


def default_vehicle_file() -> Path:
    """Path of the vehicle data file shipped with the package."""
    return Path(str(resources.files('arc_tvc_core') / 'data' / 'vehicle.yaml'))


def load_vehicle(path: str | Path | None = None) -> VehicleParams:
    """Load :class:`VehicleParams` from YAML (default: the shipped Table 1 file)."""
    return load(VehicleParams, path or default_vehicle_file())
