"""Plant parameters: Table 1 vehicle, calibrated tires, chassis, actuator and inverter data.

Everything the simulator needs is one frozen :class:`PlantParams`, loaded strictly from the
shared vehicle file (``arc_tvc_core/data/vehicle.yaml``), ``data/tire_205_60R15_mf61.yaml`` and
``data/plant.yaml``. The numba
kernels read it as two float64 arrays (:func:`pack_plant`).
"""

from __future__ import annotations

import dataclasses
import functools
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

import numpy as np

from arc_tvc_core.config import from_mapping, read_yaml, require
from arc_tvc_core.vehicle import G, VehicleParams, load_vehicle
from arc_tvc_plant.core import kernels as k
from arc_tvc_plant.core.tire import TireParams, load_tire, pack_tire


@dataclass(frozen=True)
class ChassisParams:
    """Body, suspension and wheel data Table 1 lacks (sources in docs/plant.md)."""

    I_xx: float = 600.0               # kg*m^2, sprung roll inertia about the sprung CG
    K_phi: float = 110000.0           # N*m/rad, total roll stiffness
    roll_split_front: float = 0.60    # front share of roll stiffness and roll damping
    C_phi: float = 8000.0             # N*m*s/rad, total roll damping
    I_w: float = 1.2                  # kg*m^2, wheel spin inertia (incl. motor rotor)
    rho_air: float = 1.2              # kg/m^3
    CdA: float = 0.62                 # m^2
    roll_camber_front: float = 0.6    # rad/rad, d(inclination)/d(roll), front
    roll_camber_rear: float = 0.6     # rad/rad, d(inclination)/d(roll), rear
    sigma_alpha: float = 0.45         # m, lateral relaxation length
    sigma_kappa: float = 0.20         # m, longitudinal relaxation length
    tau_load: float = 0.08            # s, lag of a_x, a_y driving pitch/unsprung load transfer

    def validate(self) -> None:
        for name in ('I_xx', 'K_phi', 'C_phi', 'I_w', 'rho_air', 'sigma_alpha', 'sigma_kappa',
                     'tau_load'):
            require(getattr(self, name) > 0.0, name, 'must be positive')
        require(0.0 < self.roll_split_front < 1.0, 'roll_split_front', 'must lie in (0, 1)')
        for name in ('CdA', 'roll_camber_front', 'roll_camber_rear'):
            require(getattr(self, name) >= 0.0, name, 'must not be negative')


@dataclass(frozen=True)
class ActuatorParams:
    """First-order lags of the actuators (limits are in :class:`VehicleParams`)."""

    tau_delta: float = 0.04           # s, steering
    tau_gamma: float = 0.10           # s, rear active camber
    tau_motor: float = 0.02           # s, in-wheel-motor torque

    def validate(self) -> None:
        for name in ('tau_delta', 'tau_gamma', 'tau_motor'):
            require(getattr(self, name) > 0.0, name, 'must be positive')


@dataclass(frozen=True)
class SlipLimiterParams:
    """The in-wheel-motor inverter's slip limiter (traction and brake slip control).

    When ``enabled``, each inverter cuts its torque command in the direction that raises its
    wheel's slip ratio once ``|kappa| > kappa_max``: linearly to zero at
    ``kappa_max + kappa_band``; the torque follows the cut command with the motor lag. The slip
    is the wheel's own, (omega r_w - v_x) / max(|v_x|, v_min), with v_x the contact point's
    ground speed along the wheel (an inverter with a vehicle-speed reference).
    """

    enabled: bool = False
    kappa_max: float = 0.10           # -, slip at which the cut starts
    kappa_band: float = 0.10          # -, slip over kappa_max at which the torque is zero
    v_min: float = 1.0                # m/s, floor of the slip's speed denominator

    def validate(self) -> None:
        for name in ('kappa_max', 'kappa_band', 'v_min'):
            require(getattr(self, name) > 0.0, name, 'must be positive')
        require(self.kappa_max + self.kappa_band < 1.0, 'kappa_band',
                'kappa_max + kappa_band must stay below 1 (a locked wheel has |kappa| = 1)')


@dataclass(frozen=True)
class PlantFile:
    """Contents of ``plant.yaml``."""

    chassis: ChassisParams
    actuators: ActuatorParams
    slip_limiter: SlipLimiterParams = field(default_factory=SlipLimiterParams)


@dataclass(frozen=True)
class PlantParams:
    """Everything the plant needs: vehicle (Table 1), tires per axle, chassis, actuators."""

    vehicle: VehicleParams
    tire_front: TireParams
    tire_rear: TireParams
    chassis: ChassisParams
    actuators: ActuatorParams
    slip_limiter: SlipLimiterParams = field(default_factory=SlipLimiterParams)

    @property
    def h_s(self) -> float:
        """Sprung-mass CG height [m] such that the whole car's CG is at ``vehicle.h_cg``.

        The unsprung masses sit at wheel-centre height r_w.
        """
        v = self.vehicle
        return (v.m * v.h_cg - v.m_unsprung * v.r_w) / v.m_sprung

    @property
    def I_phi(self) -> float:
        """Sprung-mass roll inertia about the roll axis (at ground level) [kg*m^2]."""
        return self.chassis.I_xx + self.vehicle.m_sprung * self.h_s ** 2

    @property
    def f_rr(self) -> float:
        """Rolling-resistance coefficient [-] (the tire file's QSY1)."""
        return self.tire_front.coefficients.QSY1

    @property
    def roll_gradient(self) -> float:
        """Steady-state roll angle per lateral acceleration [rad/(m/s^2)]."""
        ms, hs = self.vehicle.m_sprung, self.h_s
        return ms * hs / (self.chassis.K_phi - ms * G * hs)


def default_plant_file() -> Path:
    """Path of the chassis/actuator file shipped with the package."""
    return Path(str(resources.files('arc_tvc_plant') / 'data' / 'plant.yaml'))


def load_plant_params(path: str | Path | None = None, *,
                      vehicle_path: str | Path | None = None,
                      tire_path: str | Path | None = None) -> PlantParams:
    """Load :class:`PlantParams` strictly (defaults: the files shipped with the package).

    Parameters
    ----------
    path : str or Path, optional
        ``plant.yaml`` (chassis and actuators).
    vehicle_path, tire_path : str or Path, optional
        Vehicle (Table 1) and tire data files.
    """
    path = Path(path or default_plant_file())
    data = from_mapping(PlantFile, read_yaml(path), str(path))
    vehicle = load_vehicle(vehicle_path)
    params = PlantParams(vehicle, load_tire(tire_path, axle='front'),
                         load_tire(tire_path, axle='rear'), data.chassis, data.actuators,
                         data.slip_limiter)
    require(params.chassis.K_phi > vehicle.m_sprung * G * params.h_s, 'chassis.K_phi',
            'must exceed m_s g h_s (roll would be unstable)')
    return params


def without_aligning_moment(params: PlantParams) -> PlantParams:
    """``params`` with the tires' aligning moment switched off (LTR = LRES = LS = LKZC = 0).

    For comparisons with a plant that has no M_z (the paper's linear model has none).
    """
    def off(tire: TireParams) -> TireParams:
        return dataclasses.replace(tire, scaling=dataclasses.replace(
            tire.scaling, LTR=0.0, LRES=0.0, LS=0.0, LKZC=0.0))

    return dataclasses.replace(params, tire_front=off(params.tire_front),
                               tire_rear=off(params.tire_rear))


@functools.lru_cache(maxsize=16)
def pack_plant(params: PlantParams) -> tuple[np.ndarray, np.ndarray]:
    """Pack ``params`` for the kernels.

    Returns
    -------
    P : ndarray, shape (kernels.N_P,)
        Chassis, vehicle and actuator values in the ``kernels.P_*`` layout (shared: do not modify).
    TP : ndarray, shape (4, kernels.N_PACK)
        Packed tire of each wheel, order FL, FR, RL, RR (shared: do not modify).
    """
    v, c, a = params.vehicle, params.chassis, params.actuators
    P = np.empty(k.N_P)
    P[k.P_M], P[k.P_MS], P[k.P_A], P[k.P_B] = v.m, v.m_sprung, v.a, v.b
    P[k.P_TW], P[k.P_HCG], P[k.P_HS], P[k.P_RW] = v.track, v.h_cg, params.h_s, v.r_w
    P[k.P_IZ], P[k.P_IPHI] = v.I_z, params.I_phi
    P[k.P_KPHI_F] = c.K_phi * c.roll_split_front
    P[k.P_KPHI_R] = c.K_phi * (1.0 - c.roll_split_front)
    P[k.P_CPHI_F] = c.C_phi * c.roll_split_front
    P[k.P_CPHI_R] = c.C_phi * (1.0 - c.roll_split_front)
    # Table 1 gives the unsprung mass as 2 x 80 kg: one 80 kg share per axle.
    P[k.P_MU_F] = P[k.P_MU_R] = v.m_unsprung / 2.0
    P[k.P_IW], P[k.P_AERO], P[k.P_FRR] = c.I_w, 0.5 * c.rho_air * c.CdA, params.f_rr
    P[k.P_RC_F], P[k.P_RC_R] = c.roll_camber_front, c.roll_camber_rear
    P[k.P_SIG_A], P[k.P_SIG_K], P[k.P_TAU_LOAD] = c.sigma_alpha, c.sigma_kappa, c.tau_load
    P[k.P_TAU_D], P[k.P_TAU_G], P[k.P_TAU_M] = a.tau_delta, a.tau_gamma, a.tau_motor
    P[k.P_DMAX], P[k.P_DRATE] = v.delta_max, v.delta_rate_max
    P[k.P_GMAX], P[k.P_GRATE] = v.gamma_max, v.gamma_rate_max
    P[k.P_TMAX], P[k.P_WBASE] = v.T_max, v.omega_base
    sl = params.slip_limiter
    P[k.P_SL_ON] = 1.0 if sl.enabled else 0.0
    P[k.P_SL_KAPPA], P[k.P_SL_BAND], P[k.P_SL_VMIN] = sl.kappa_max, sl.kappa_band, sl.v_min
    tf, tr = pack_tire(params.tire_front), pack_tire(params.tire_rear)
    TP = np.stack([tf, tf, tr, tr])
    return P, TP
