"""Vertical wheel loads from measured accelerations (paper eq. 10, physically correct form).

The paper prints eq. 10 with exponents (j+1, i) where signs (-1)^j, (-1)^i are meant. Written out
in ISO axes (x forward, y left), with a_x > 0 loading the rear axle and a_y > 0 (a left turn)
loading the right-hand wheels:

    F_z,FL = F_zs,f (1 - 2 a_y h / (g T)) - m a_x h / (2 l)
    F_z,FR = F_zs,f (1 + 2 a_y h / (g T)) - m a_x h / (2 l)
    F_z,RL = F_zs,r (1 - 2 a_y h / (g T)) + m a_x h / (2 l)
    F_z,RR = F_zs,r (1 + 2 a_y h / (g T)) + m a_x h / (2 l)

The lateral transfer of each axle is proportional to its static load, i.e. the roll moment
m a_y h is shared between the axles like the weight (the paper gives no roll-stiffness split).
The loads then sum to m g and balance the pitch and roll moments of the inertial force m a at
the CG height exactly (docs/allocator.md).
"""

from __future__ import annotations

import numpy as np

from arc_tvc_core.vehicle import G, VehicleParams

_LEFT_RIGHT = np.array([-1.0, 1.0, -1.0, 1.0])
_FRONT_REAR = np.array([-1.0, -1.0, 1.0, 1.0])


class WheelLoadModel:
    """Eq. 10 with its coefficients precomputed once (the allocator calls it every tick).

    Parameters
    ----------
    vehicle : VehicleParams
        Mass, geometry and CG height.
    """

    def __init__(self, vehicle: VehicleParams) -> None:
        self.fz_static = vehicle.static_loads()
        # dF_z / da_y and dF_z / da_x per wheel [N / (m/s^2)].
        self.d_ay = self.fz_static * _LEFT_RIGHT * 2.0 * vehicle.h_cg / (G * vehicle.track)
        self.d_ax = _FRONT_REAR * vehicle.m * vehicle.h_cg / (2.0 * vehicle.l)

    def loads(self, ax: float, ay: float) -> np.ndarray:
        """Vertical wheel loads [N], shape (4,), order FL, FR, RL, RR.

        Parameters
        ----------
        ax, ay : float
            Body-frame longitudinal and lateral acceleration at the CG [m/s^2] (ISO, gravity
            removed).

        Returns
        -------
        ndarray, shape (4,)
            Loads clipped at 0 N: a wheel the transfer would lift carries nothing (the loads then
            no longer sum to m g).
        """
        return np.maximum(self.fz_static + self.d_ay * ay + self.d_ax * ax, 0.0)
