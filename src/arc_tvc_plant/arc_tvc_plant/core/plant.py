"""The simulator object: fixed-step RK4 at 1 kHz around the numba kernels of dynamics.py.

``Plant`` holds the state, the road friction per wheel and the last input; ``step(u)`` advances
exactly one ``dt`` with ``u`` held. ``measure()`` returns what a car's sensors give the
controllers (:class:`~arc_tvc_core.measurement.Measurement`), ``truth(u)`` the internal
quantities for logging and KPIs with the input ``u`` the plant takes next
(:class:`~arc_tvc_core.measurement.PlantTruth`). Optionally the friction follows the wheels
over a road map (``set_road``), actuator faults act at their times (``set_faults``;
docs/faults.md) and the road's grade and bank and a wind act on the car (``set_environment``;
docs/plant.md).
"""

from __future__ import annotations

import math

import numpy as np

from arc_tvc_core.faults import T_TOL, Faults
from arc_tvc_core.measurement import Measurement, PlantTruth
from arc_tvc_plant.core.dynamics import (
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
    IX_AX_LOAD,
    IX_AY_LOAD,
    IX_DELTA,
    IX_GAMMA,
    IX_OMEGA,
    IX_PHI,
    IX_PHI_DOT,
    IX_PSI,
    IX_R,
    IX_TORQUE,
    IX_VX,
    IX_VY,
    IX_X,
    IX_Y,
    MISC_AX,
    MISC_AY,
    N_AUX,
    N_ENV,
    NU,
    NX,
    as_mu,
    environment_tables,
    environment_vector,
    evaluate,
    rk4_step,
    road_slopes,
)
from arc_tvc_plant.core.environment import Environment
from arc_tvc_plant.core.params import PlantParams, pack_plant
from arc_tvc_plant.core.road import RoadFriction


class Plant:
    """Nonlinear double-track vehicle with MF 6.1 tires, integrated by RK4 at a fixed step.

    Parameters
    ----------
    params : PlantParams
        Plant parameters (:func:`~arc_tvc_plant.core.params.load_plant_params`).
    dt : float
        Integration step [s] (default 1 ms).
    mu : float or array_like, shape (4,)
        Road friction per wheel.
    """

    def __init__(self, params: PlantParams, dt: float = 1e-3,
                 mu: float | np.ndarray = 0.85) -> None:
        if not (math.isfinite(dt) and dt > 0.0):
            raise ValueError(f'dt: expected a positive step, got {dt!r}')
        self.params = params
        self.dt = float(dt)
        self._P, self._TP = pack_plant(params)
        self._mu = as_mu(mu)
        self._x = np.zeros(NX)
        self._u = np.zeros(NU)
        self._u_taken = np.zeros(NU)
        self._k = 0
        self._road: RoadFriction | None = None
        self._faults = Faults()
        self._environment = Environment()
        self._env = np.zeros(N_ENV)
        self._profiles: tuple[np.ndarray, ...] | None = None
        self.reset(0.0)

    def reset(self, vx0: float, x0: float = 0.0, y0: float = 0.0, psi0: float = 0.0) -> None:
        """Start straight running at ``vx0`` [m/s] from pose (x0, y0, psi0), time 0.

        Wheels spin at vx0 / r_w (zero slip), actuators at rest, zero input; the lagged
        acceleration driving the longitudinal load transfer is set to the coasting deceleration.
        """
        x = np.zeros(NX)
        x[IX_X], x[IX_Y], x[IX_PSI], x[IX_VX] = x0, y0, psi0, vx0
        x[IX_OMEGA:IX_OMEGA + 4] = vx0 / self.params.vehicle.r_w
        self._x = x
        self._u = np.zeros(NU)
        self._u_taken = np.zeros(NU)
        self._k = 0
        self._arm_faults()
        if self._road is not None:
            self._road.under_wheels(self._x, self._P, self._mu)
        if self._profiles is not None:
            road_slopes(self._x, *self._profiles, self._env)
        for _ in range(3):  # fixed point: loads consistent with the coasting deceleration
            aux = self._evaluate()[1]
            self._x[IX_AX_LOAD] = aux[AUX_MISC, MISC_AX]
            self._x[IX_AY_LOAD] = aux[AUX_MISC, MISC_AY]

    def set_mu(self, mu: float | np.ndarray) -> None:
        """Set the road friction: a scalar, or one coefficient per wheel (FL, FR, RL, RR)."""
        self._mu = as_mu(mu)

    def set_road(self, road: RoadFriction | None) -> None:
        """Friction from a road map, under each wheel's contact point (None: back to uniform).

        The coefficients are evaluated at the pose that starts every step and held over it
        (RK4 sees no discontinuity inside a step); :attr:`mu` shows the current ones.
        """
        self._road = road
        if road is not None:
            road.under_wheels(self._x, self._P, self._mu)

    def set_environment(self, environment: Environment | None) -> None:
        """Road grade and bank along ground X and a constant wind (None: level, still air).

        Grade and bank are evaluated under the CG at the pose that starts every step and held
        over it (as the road friction); the wind is constant. The controllers are not told.
        """
        environment = environment or Environment()
        self._environment = environment
        self._env = environment_vector(environment, self._x)
        self._profiles = environment_tables(environment) if environment.varying else None

    @property
    def environment(self) -> Environment:
        """The environment in effect (:meth:`set_environment`)."""
        return self._environment

    def set_faults(self, faults: Faults) -> None:
        """Actuator faults applied physically when the simulated time reaches them.

        A failed motor's torque is zero from then on (command ignored, actual torque set to 0);
        a stuck camber actuator holds the angle it has at the fault time. A fault acts at the
        first step boundary at or after its time, so the state at that time already shows it
        (and faults due at the current time act at once). Road friction changes are not read
        here (:meth:`set_road`). The schedule survives :meth:`reset` and restarts with it.
        """
        self._faults = faults
        self._arm_faults()

    def _arm_faults(self) -> None:
        self._pending = self._faults.actuator_events()
        self._failed_idx: list[int] = []
        self._gamma_hold: float | None = None
        self._faulty = False
        self._apply_due_faults()

    @property
    def mu(self) -> np.ndarray:
        """Road friction per wheel, shape (4,) (a copy)."""
        return self._mu.copy()

    @property
    def t(self) -> float:
        """Simulated time [s] since the last reset (step count times dt, no drift)."""
        return self._k * self.dt

    @property
    def state(self) -> np.ndarray:
        """Copy of the state vector, shape (NX,) (layout in dynamics.py)."""
        return self._x.copy()

    def step(self, u: np.ndarray) -> None:
        """Advance exactly one ``dt`` with ``u`` (shape (6,)) held."""
        u = np.asarray(u, dtype=np.float64)
        if u.shape != (NU,) or not np.all(np.isfinite(u)):
            raise ValueError(f'u: expected 6 finite values, got {u!r}')
        self._u_taken = u.copy()
        self._u = u.copy()
        if self._faulty:
            for i in self._failed_idx:
                self._u[2 + i] = 0.0
            if self._gamma_hold is not None:
                self._u[1] = self._gamma_hold
        self._x = rk4_step(self._x, self._u, self._P, self._TP, self._mu, self._env, self.dt)
        if self._faulty:
            # Pinned, not left to the lags: zero torque and the held angle stay exact.
            for i in self._failed_idx:
                self._x[IX_TORQUE + i] = 0.0
            if self._gamma_hold is not None:
                self._x[IX_GAMMA] = self._gamma_hold
        if self._road is not None:
            # For the next step, and so that measure()/truth() see the friction of this pose.
            self._road.under_wheels(self._x, self._P, self._mu)
        if self._profiles is not None:
            road_slopes(self._x, *self._profiles, self._env)
        self._k += 1
        if self._pending and self.t >= self._pending[0][0] - T_TOL:
            self._apply_due_faults()

    def _apply_due_faults(self) -> None:
        while self._pending and self.t >= self._pending[0][0] - T_TOL:
            _, kind, wheel = self._pending.pop(0)
            if kind == 'motor_failure':
                self._failed_idx.append(wheel)
                self._x[IX_TORQUE + wheel] = 0.0
            else:
                self._gamma_hold = float(self._x[IX_GAMMA])
            self._faulty = True

    @property
    def failed_motors(self) -> np.ndarray:
        """Motors failed so far, bool (4,)."""
        out = np.zeros(4, dtype=bool)
        out[self._failed_idx] = True
        return out

    @property
    def camber_hold(self) -> float | None:
        """Angle [rad] the stuck camber actuator holds, or None while it works."""
        return self._gamma_hold

    def _evaluate(self) -> tuple[np.ndarray, np.ndarray]:
        dx = np.empty(NX)
        aux = np.empty((N_AUX, 4))
        evaluate(self._x, self._u, self._P, self._TP, self._mu, self._env, dx, aux)
        return dx, aux

    def measure(self, mu_estimate: float | None = None) -> Measurement:
        """Sensor view of the current state (accelerations with the last input held).

        ``mu_estimate`` is the friction estimate the car's estimator gives with it: the plant
        does not estimate, the caller says which (a run: the scenario's, docs/interfaces.md);
        None gives the true friction under the car (the mean over its four wheels).
        """
        if mu_estimate is None:
            mu_estimate = float(self._mu.mean())
        x = self._x
        aux = self._evaluate()[1]
        return Measurement(
            t=self.t, x=float(x[IX_X]), y=float(x[IX_Y]), psi=float(x[IX_PSI]),
            vx=float(x[IX_VX]), vy=float(x[IX_VY]), r=float(x[IX_R]),
            ax=float(aux[AUX_MISC, MISC_AX]), ay=float(aux[AUX_MISC, MISC_AY]),
            omega=x[IX_OMEGA:IX_OMEGA + 4].copy(), delta_f=float(x[IX_DELTA]),
            gamma_r=float(x[IX_GAMMA]), mu_estimate=float(mu_estimate))

    def truth(self, u: np.ndarray | None = None) -> PlantTruth:
        """Plant internals at the current state, and the input over the step that starts here.

        Parameters
        ----------
        u : ndarray, shape (6,), optional
            The input the plant takes next (default: the last one it took), reported as
            ``delta_cmd``, ``gamma_cmd`` and ``torque_cmd`` as taken: before the plant's
            amplitude clip, motor envelope and actuator faults, whose effect shows in the
            actual angles and ``torque``. The internals do not depend on it (the actuators
            lag their commands).
        """
        taken = self._u_taken if u is None else np.asarray(u, dtype=np.float64)
        aux = self._evaluate()[1]
        return PlantTruth(
            fx=aux[AUX_FX].copy(), fy=aux[AUX_FY].copy(), mz=aux[AUX_MZ].copy(),
            fz=aux[AUX_FZ].copy(),
            alpha=aux[AUX_ALPHA].copy(), kappa=aux[AUX_KAPPA].copy(),
            camber=aux[AUX_CAMBER].copy(), roll=float(self._x[IX_PHI]),
            roll_rate=float(self._x[IX_PHI_DOT]), torque=aux[AUX_TORQUE].copy(),
            torque_limit=aux[AUX_TLIM].copy(), delta_cmd=float(taken[0]),
            gamma_cmd=float(taken[1]), torque_cmd=taken[2:].copy())


def build_plant(params: PlantParams, dt: float, mu: float, speed: float,
                pose: tuple[float, float, float] = (0.0, 0.0, 0.0),
                faults: Faults | None = None, road: RoadFriction | None = None,
                environment: Environment | None = None) -> Plant:
    """A plant ready to run: straight at ``speed`` [m/s] from ``pose`` (x, y, psi) [m, m, rad].

    ``mu`` is the uniform road friction, ``road`` (optional) the friction map over it,
    ``faults`` the actuator faults of the run (docs/faults.md; None: none), ``environment``
    the road's grade and bank and the wind (None: level road, still air). The harness and the
    plant node build their plant with this one function.
    """
    plant = Plant(params, dt=dt, mu=mu)
    if environment is not None:
        plant.set_environment(environment)
    plant.reset(speed, *pose)
    if road is not None:
        plant.set_road(road)
    plant.set_faults(faults or Faults())
    return plant
