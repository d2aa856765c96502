"""Single-track vehicle with linear tires at constant speed: the MPC's own model as a plant.

Used by the tests and scripts/bench_mpc to run the MPC in closed loop without the nonlinear
plant. Sideslip and yaw rate follow eqs. 14-15 exactly (ZOH on the inputs); the pose is
integrated in the world frame with the full kinematics, so the path projection is exercised.
"""

from __future__ import annotations

import math

import numpy as np

from arc_tvc_core.measurement import Measurement
from arc_tvc_core.vehicle import VehicleParams
from arc_tvc_mpc.core.model import continuous_model, discretize


class LinearBicycle:
    """Constant-speed linear single-track model.

    Parameters
    ----------
    vehicle : VehicleParams
    u : float
        Constant longitudinal speed [m/s].
    dt : float
        Integration step [s].
    x, y, psi : float
        Initial pose [m], [m], [rad]; beta = r = 0.
    mu : float
        The friction estimate its measurements carry [-].
    """

    def __init__(self, vehicle: VehicleParams, u: float, dt: float = 0.002, x: float = 0.0,
                 y: float = 0.0, psi: float = 0.0, mu: float = 1.0) -> None:
        A, B, _ = continuous_model(vehicle, u)
        A_d, B_d = discretize(A[2:, 2:], B[2:], dt)
        self._A = A_d
        self._B = B_d
        self._A_c, self._B_c = A[2:, 2:], B[2:]
        self._inputs = np.zeros(3)      # [delta_f, gamma_r, delta_mz] held since the last advance
        self.u = u
        self.mu = mu
        self.omega = np.full(4, u / vehicle.r_w)
        self.t = 0.0
        self.dt = dt
        self.x, self.y, self.psi = x, y, psi
        self.lat = np.zeros(2)   # [beta, r]

    def state(self) -> Measurement:
        """The measurement the MPC gets.

        The model's lateral acceleration ``u (beta' + r)``; road-wheel angle and camber as
        commanded (actuators without lag).
        """
        r = float(self.lat[1])
        beta_dot = float(self._A_c[0] @ self.lat + self._B_c[0] @ self._inputs)
        return Measurement(t=self.t, x=self.x, y=self.y, psi=self.psi, vx=self.u,
                           vy=self.u * math.tan(self.lat[0]), r=r, ax=0.0,
                           ay=self.u * (beta_dot + r), omega=self.omega,
                           delta_f=float(self._inputs[0]), gamma_r=float(self._inputs[1]),
                           mu_estimate=self.mu)

    def advance(self, inputs: np.ndarray, duration: float) -> None:
        """Hold ``inputs`` = [delta_f, gamma_r, delta_mz] for ``duration`` [s]."""
        self._inputs = np.array(inputs, dtype=float)
        for _ in range(round(duration / self.dt)):
            beta0, r0 = self.lat
            self.lat = self._A @ self.lat + self._B @ inputs
            # Midpoint rule on the pose kinematics.
            beta = 0.5 * (beta0 + self.lat[0])
            psi_mid = self.psi + 0.5 * self.dt * r0
            v = self.u / math.cos(beta)
            self.x += self.dt * v * math.cos(psi_mid + beta)
            self.y += self.dt * v * math.sin(psi_mid + beta)
            self.psi += 0.5 * self.dt * (r0 + self.lat[1])
            self.t += self.dt
