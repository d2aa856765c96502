"""Speed controller: the longitudinal force demand F_xd that holds the reference speed."""

from __future__ import annotations

from arc_tvc_mpc.core.params import SpeedParams


class SpeedController:
    """PI on speed, scaled by the mass: ``F_xd = m (kp e_v + ki int e_v)``, ``e_v = v_ref - v``.

    The integral takes up rolling resistance, drag and grade; it is clamped to
    ``integral_max`` and frozen while the output saturates at ``m ax_max`` (anti-windup).

    Parameters
    ----------
    params : SpeedParams
    mass : float
        Vehicle mass [kg].
    Ts : float
        Control period [s].
    """

    def __init__(self, params: SpeedParams, mass: float, Ts: float) -> None:
        self._p = params
        self._m = mass
        self._Ts = Ts
        self._integral = 0.0

    def reset(self) -> None:
        """Clear the integral state."""
        self._integral = 0.0

    def step(self, v_ref: float, v: float) -> float:
        """Force demand [N] for reference speed ``v_ref`` and measured speed ``v`` [m/s]."""
        p = self._p
        fx, self._integral = speed_law(p.kp, p.ki, p.ax_max, p.integral_max, self._m, self._Ts,
                                       self._integral, v_ref, v)
        return fx


def speed_law(kp: float, ki: float, ax_max: float, integral_max: float, mass: float,
              Ts: float, integral: float, v_ref: float, v: float) -> tuple[float, float]:
    """One step of :class:`SpeedController` on plain floats: (F_xd [N], new integral [m]).

    Plain arithmetic on purpose: the optimal-tracking rollouts compile this very function with
    numba (arc_tvc_sim.core.rollout), so that they hold the speed exactly as the closed loop.
    """
    e = v_ref - v
    f_max = mass * ax_max
    new = min(max(integral + e * Ts, -integral_max), integral_max)
    fx = mass * (kp * e + ki * new)
    if abs(fx) <= f_max or (fx > 0.0) != (e > 0.0):
        integral = new
    else:
        fx = mass * (kp * e + ki * integral)
    return min(max(fx, -f_max), f_max), integral
