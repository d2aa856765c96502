"""Adaptive lateral tire-force estimate of the allocator (paper eq. 9).

Each wheel's lateral force is estimated from its slip angle and its eq. 10 load with a secant
cornering stiffness C_alpha = k(alpha) C_s F_z. C_s is the zero-slip slope of the normalized
curve F_y/F_z of the axle at its static load (Table 1: C_f / (2 F_zs,f), C_r / (2 F_zs,r)),
and k is the secant-slope correction fitted offline to the plant's tire by
``scripts/fit_tire_slope`` (coefficients in data/allocator.yaml, form and error in
docs/allocator.md).
"""

from __future__ import annotations

import numpy as np

from arc_tvc_core.vehicle import TireSlopeFit, VehicleParams


def slope_correction(x: np.ndarray, num: np.ndarray, den: np.ndarray) -> np.ndarray:
    """Secant-slope correction k of eq. 9, a rational function with k(0) = 1.

    ``k(x) = (1 + num[0] x + num[1] x^2 + ...) / (1 + den[0] x + den[1] x^2 + ...)``.

    Parameters
    ----------
    x : array_like, shape (n,)
        Friction-normalized slip-angle magnitude |alpha| / mu [rad].
    num, den : array_like, shape (d,) or (n, d)
        Coefficients of x, x^2, ... of numerator and denominator (one row per element of x,
        or one set for all).

    Returns
    -------
    ndarray, shape (n,)
        k(x) [-].
    """
    return _one_plus_poly(x, np.asarray(num, dtype=float)) / _one_plus_poly(
        x, np.asarray(den, dtype=float))


def _one_plus_poly(x: np.ndarray, c: np.ndarray) -> np.ndarray:
    """1 + c[..., 0] x + c[..., 1] x^2 + ... by Horner's rule."""
    acc = 0.0
    for j in range(c.shape[-1] - 1, -1, -1):
        acc = (acc + c[..., j]) * x
    return 1.0 + acc


def secant_force(x: np.ndarray, num: np.ndarray, den: np.ndarray,
                 x_max: float) -> np.ndarray:
    """Normalized lateral force magnitude |F_y| / (C_s mu F_z) = x_c k(x_c), x_c = min(x, x_max).

    Inside the fitted range this is eq. 9 (|F_y| = k C_s F_z |alpha|); beyond it the force is
    held at its value at x_max, the plateau of a saturated tire, instead of extrapolating the
    rational k.

    Parameters
    ----------
    x : array_like, shape (n,)
        |alpha| / mu [rad].
    num, den : array_like, shape (d,) or (n, d)
        Coefficients of :func:`slope_correction`.
    x_max : float
        Upper end of the fitted range [rad].
    """
    x_c = np.minimum(x, x_max)
    return x_c * slope_correction(x_c, num, den)


def _per_wheel(front: tuple[float, ...], rear: tuple[float, ...]) -> np.ndarray:
    """Coefficient rows (4, d) for FL, FR, RL, RR, zero-padded to a common degree."""
    d = max(len(front), len(rear))
    rows = [tuple(front) + (0.0,) * (d - len(front))] * 2 + [
        tuple(rear) + (0.0,) * (d - len(rear))] * 2
    return np.array(rows, dtype=float).reshape(4, d)


class TireEstimator:
    """Per-wheel slip angles and eq. 9 lateral forces, built once per vehicle.

    Parameters
    ----------
    vehicle : VehicleParams
        Geometry, Table 1 stiffnesses and the signed camber gain.
    fit : TireSlopeFit
        Fitted k(alpha) coefficients per axle.
    v_min : float
        Floor on the contact-point forward speed [m/s] used in the slip angles (slip angles
        are meaningless at standstill).
    """

    def __init__(self, vehicle: VehicleParams, fit: TireSlopeFit, v_min: float) -> None:
        positions = vehicle.wheel_positions()
        self.x = positions[:, 0].copy()
        self.y = positions[:, 1].copy()
        fz_static = vehicle.static_loads()
        # Zero-slip slope of the normalized curve per wheel [1/rad] (paper's C_s, Table 1).
        self.c_s = np.array([vehicle.C_f, vehicle.C_f, vehicle.C_r, vehicle.C_r]) / (
            2.0 * fz_static)
        self._num = _per_wheel(fit.front_num, fit.rear_num)
        self._den = _per_wheel(fit.front_den, fit.rear_den)
        self.x_max = fit.x_max
        self.v_min = v_min
        # ISO camber thrust per rear wheel per rad of gamma_r [N/rad].
        self.camber_gain = np.array([0.0, 0.0, 0.5, 0.5]) * vehicle.camber_force_gain

    def slip_angles(self, vx: float, vy: float, r: float, delta: float) -> np.ndarray:
        """ISO slip angles [rad], shape (4,): atan(v_contact_y / v_contact_x) - delta_wheel.

        Parameters
        ----------
        vx, vy : float
            Body velocity at the CG [m/s].
        r : float
            Yaw rate [rad/s], CCW positive.
        delta : float
            Front road-wheel angle [rad] (both front wheels; rear wheels are not steered).
        """
        u = np.maximum(vx - self.y * r, self.v_min)
        alpha = np.arctan2(vy + self.x * r, u)
        alpha[:2] -= delta
        return alpha

    def lateral_forces(self, alpha: np.ndarray, fz: np.ndarray, mu: float,
                       gamma_r: float = 0.0) -> np.ndarray:
        """Eq. 9 lateral forces [N] in each wheel's frame, shape (4,), ISO sign.

        Parameters
        ----------
        alpha : ndarray, shape (4,)
            Slip angles [rad].
        fz : ndarray, shape (4,)
            Vertical loads [N].
        mu : float
            Road friction estimate [-] (> 0); k is evaluated at |alpha| / mu (docs/allocator.md).
            Beyond the fitted range the force is held (:func:`secant_force`).
        gamma_r : float
            Rear camber actuator angle [rad]; adds the linear camber thrust of Table 1.

        Returns
        -------
        ndarray, shape (4,)
            F_y = -k(|alpha|/mu) C_s F_z alpha + camber thrust.
        """
        f = secant_force(np.abs(alpha) / mu, self._num, self._den, self.x_max)
        return -np.sign(alpha) * f * (mu * self.c_s * fz) + self.camber_gain * gamma_r
