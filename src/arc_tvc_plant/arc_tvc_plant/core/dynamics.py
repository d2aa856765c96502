"""Double-track vehicle model with roll, wheel spin, transient slip and actuator lags.

State vector ``x`` (shape (NX,), SI units, ISO 8855 axes; wheel arrays in FL, FR, RL, RR order):

=================  ===========================================================================
``IX_X, IX_Y``     CG position in the ground frame [m]
``IX_PSI``         heading [rad]
``IX_VX, IX_VY``   body-frame velocity of the CG [m/s]
``IX_R``           yaw rate [rad/s]
``IX_PHI``         sprung-mass roll angle [rad] (positive: body top toward -y, as in a left turn)
``IX_PHI_DOT``     roll rate [rad/s]
``IX_OMEGA``       4 wheel spin speeds [rad/s] (``x[IX_OMEGA:IX_OMEGA + 4]``)
``IX_TALPHA``      4 lagged slip angles, as tan(alpha) [-] (first-order, length sigma_alpha)
``IX_KAPPA``       4 lagged slip ratios [-] (first-order, length sigma_kappa)
``IX_DELTA``       actual road-wheel steer angle [rad]
``IX_GAMMA``       actual rear camber actuator angle [rad] (paper's sign)
``IX_TORQUE``      4 actual motor torques [N*m]
``IX_AX_LOAD``     lagged longitudinal acceleration driving the pitch load transfer [m/s^2]
``IX_AY_LOAD``     lagged lateral acceleration driving the unsprung load transfer [m/s^2]
=================  ===========================================================================

Input ``u`` (shape (6,)): ``[delta_cmd, gamma_cmd, T_fl, T_fr, T_rl, T_rr]`` (road-wheel angle
[rad], rear camber [rad], motor torques [N*m]); held over a step. Commands are clipped to the
actuator limits (steer and camber amplitude, motor envelope at the current wheel speed).
Road friction ``mu`` (shape (4,)) is an explicit argument: one coefficient per wheel; so is
the environment ``env`` (shape (N_ENV,)): the road gradient under the car and the wind
(:func:`environment_vector`).

All physics lives in the numba kernel ``kernels.evaluate`` (re-exported here with ``deriv``,
``rk4_step``, ``simulate`` and the layout constants); the Python :func:`f` calls it.
See docs/plant.md for the equations.
"""

from __future__ import annotations

import numpy as np

from arc_tvc_plant.core.environment import Environment
from arc_tvc_plant.core.kernels import (  # noqa: F401 - re-exported: the state/aux layout
    AUX_ALPHA,
    AUX_CAMBER,
    AUX_FX,
    AUX_FY,
    AUX_FZ,
    AUX_KAPPA,
    AUX_MISC,
    AUX_MZ,
    AUX_TLIM,
    AUX_TORQUE,
    ENV_SLOPE_X,
    ENV_SLOPE_Y,
    ENV_WIND_X,
    ENV_WIND_Y,
    IX_AX_LOAD,
    IX_AY_LOAD,
    IX_DELTA,
    IX_GAMMA,
    IX_KAPPA,
    IX_OMEGA,
    IX_PHI,
    IX_PHI_DOT,
    IX_PSI,
    IX_R,
    IX_TALPHA,
    IX_TORQUE,
    IX_VX,
    IX_VY,
    IX_X,
    IX_Y,
    MISC_AX,
    MISC_AY,
    MISC_DELTA_CMD,
    MISC_GAMMA_CMD,
    N_AUX,
    N_ENV,
    NU,
    NX,
    V_RR,
    deriv,
    evaluate,
    rk4_step,
    road_slopes,
    simulate,
)
from arc_tvc_plant.core.params import PlantParams, pack_plant


def as_mu(mu: float | np.ndarray) -> np.ndarray:
    """Road friction as a float64 array of shape (4,) (scalar: the same on every wheel)."""
    arr = np.broadcast_to(np.asarray(mu, dtype=np.float64), (4,)).copy()
    if not np.all(np.isfinite(arr)) or np.any(arr <= 0.0):
        raise ValueError(f'mu: expected positive finite friction coefficients, got {mu!r}')
    return arr


def environment_tables(environment: Environment) -> tuple[np.ndarray, ...]:
    """Grade and bank profiles as the arrays :func:`road_slopes` reads (x, angle, x, angle)."""
    return tuple(np.array(v, dtype=np.float64) for v in (
        environment.grade.x, environment.grade.angle, environment.bank.x,
        environment.bank.angle))


def environment_vector(environment: Environment | None, x: np.ndarray) -> np.ndarray:
    """The kernels' environment vector, shape (N_ENV,), of ``environment`` at state ``x``."""
    env = np.zeros(N_ENV)
    if environment is not None:
        road_slopes(np.asarray(x, dtype=np.float64), *environment_tables(environment), env)
        env[ENV_WIND_X], env[ENV_WIND_Y] = environment.wind
    return env


def f(t: float, x: np.ndarray, u: np.ndarray, params: PlantParams,
      mu: float | np.ndarray = 0.85, environment: Environment | None = None) -> np.ndarray:
    """State derivative of the plant (time-invariant: ``t`` is accepted for ODE solvers).

    Parameters
    ----------
    t : float
        Time [s] (unused).
    x : ndarray, shape (NX,)
        State, layout in the module docstring.
    u : ndarray, shape (6,)
        ``[delta_cmd, gamma_cmd, T_fl, T_fr, T_rl, T_rr]`` [rad, rad, N*m x 4].
    params : PlantParams
        Plant parameters.
    mu : float or ndarray, shape (4,)
        Road friction per wheel.
    environment : Environment, optional
        Road grade, bank and wind (default: level road, still air).

    Returns
    -------
    ndarray, shape (NX,)
        dx/dt.
    """
    P, TP = pack_plant(params)
    x = np.asarray(x, dtype=np.float64)
    return deriv(x, np.asarray(u, dtype=np.float64), P, TP, as_mu(mu),
                 environment_vector(environment, x))
