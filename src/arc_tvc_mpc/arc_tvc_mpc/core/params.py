"""MPC parameters (data/mpc.yaml) as frozen dataclasses, loaded strictly.

See docs/mpc.md for the meaning and the choice of every value.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Literal

from arc_tvc_core.config import load, require
from arc_tvc_core.qp import DaqpSettings, OsqpSettings
from arc_tvc_core.vehicle import TireSlopeFit


@dataclass(frozen=True)
class SpeedParams:
    """PI speed controller producing the longitudinal force demand F_xd."""

    kp: float = 1.0             # 1/s, F_xd = m (kp e_v + ki int e_v)
    ki: float = 0.2             # 1/s^2
    ax_max: float = 4.0         # m/s^2, |F_xd| <= m ax_max
    integral_max: float = 5.0   # m/s, clamp of int e_v (anti-windup)

    def validate(self) -> None:
        require(self.kp >= 0.0, 'kp', 'must not be negative')
        require(self.ki >= 0.0, 'ki', 'must not be negative')
        require(self.ax_max > 0.0, 'ax_max', 'must be positive')
        require(self.integral_max >= 0.0, 'integral_max', 'must not be negative')


@dataclass(frozen=True)
class MpcParams:
    """Horizons, weights, constraints and solver settings of the linear MPC.

    Input-indexed tuples are ordered (delta_f, gamma_r, delta_mz). Increment weights ``r_du``
    act on Delta u normalized by the largest move per step (rate limit * Ts), amplitude weights
    ``r_u`` on u normalized by its amplitude limit. Soft envelope: ``|alpha_f|, |alpha_r| <=
    slip_max_per_mu * mu`` [rad], ``|r| <= yaw_rate_margin * mu g / u`` and the sideslip bound.
    ``mz_limit``: ``'envelope'`` bounds delta_mz by what the motors and the tires can deliver now
    (:func:`arc_tvc_mpc.core.mpc.mz_bound`), ``'constant'`` by ``vehicle.mz_max``.
    ``disturbance``: ``'measured'`` adds to the LTV prediction the lateral force and yaw moment
    the model misses at the measured state (:meth:`arc_tvc_mpc.core.mpc.LinearMpc.disturbance`),
    held over the horizon; ``'none'`` predicts with the model alone.
    """

    Ts: float = 0.02
    Np: int = 150
    blocks: tuple[int, ...] = (1, 1, 2, 3, 5, 8, 10, 15, 20, 25, 30)
    q_ey: float = 3.0
    q_epsi: float = 3.0
    r_du: tuple[float, float, float] = (1.0, 0.3, 1.0)
    r_u: tuple[float, float, float] = (0.0, 0.01, 0.01)
    slack_l1: float = 10.0
    slack_l2: float = 1.0e5
    beta_bound: Literal['eq27', 'eq26'] = 'eq27'
    beta_stride: int = 8
    slip_max_per_mu: float = 0.15
    yaw_rate_margin: float = 1.3
    envelope_stride: int = 8
    envelope_start: int = 20
    mz_rate_max: float = 40000.0
    mz_limit: Literal['envelope', 'constant'] = 'envelope'
    u_min: float = 2.0
    relin_speed_tol: float = 0.2
    schedule_margin: float = 5.0
    project_window: float = 30.0
    solver: Literal['osqp', 'daqp'] = 'daqp'
    prediction: Literal['linear', 'ltv'] = 'ltv'
    front_capacity: float = 0.894
    ltv_stride: int = 4
    disturbance: Literal['none', 'measured'] = 'none'
    osqp: OsqpSettings = field(default_factory=OsqpSettings)
    daqp: DaqpSettings = field(default_factory=DaqpSettings)
    speed: SpeedParams = field(default_factory=SpeedParams)
    tire_slope: TireSlopeFit = field(default_factory=TireSlopeFit)

    @property
    def Nc(self) -> int:
        """Control horizon [steps]: the moves are free over the first Nc steps."""
        return sum(self.blocks)

    def validate(self) -> None:
        require(self.Ts > 0.0, 'Ts', 'must be positive')
        require(self.Np >= 1, 'Np', 'must be >= 1')
        require(self.Np * self.Ts >= 1.0 - 1e-9, 'Np', 'must preview at least 1.0 s (Np * Ts)')
        require(len(self.blocks) >= 1 and all(b >= 1 for b in self.blocks), 'blocks',
                'need at least one block, each >= 1 step')
        require(sum(self.blocks) <= self.Np, 'blocks', 'sum (the control horizon) must be <= Np')
        require(self.q_ey > 0.0, 'q_ey', 'must be positive')
        require(self.q_epsi >= 0.0, 'q_epsi', 'must not be negative')
        require(all(w > 0.0 for w in self.r_du), 'r_du', 'must be positive (H > 0)')
        require(all(w >= 0.0 for w in self.r_u), 'r_u', 'must not be negative')
        require(self.slack_l1 > 0.0, 'slack_l1', 'must be positive')
        require(self.slack_l2 > 0.0, 'slack_l2', 'must be positive')
        require(1 <= self.beta_stride <= self.Np, 'beta_stride', 'must be in [1, Np]')
        require(self.slip_max_per_mu > 0.0, 'slip_max_per_mu', 'must be positive')
        require(self.yaw_rate_margin > 0.0, 'yaw_rate_margin', 'must be positive')
        require(1 <= self.envelope_stride <= self.Np, 'envelope_stride', 'must be in [1, Np]')
        require(1 <= self.envelope_start <= self.Np, 'envelope_start', 'must be in [1, Np]')
        require(self.mz_rate_max > 0.0, 'mz_rate_max', 'must be positive')
        require(self.u_min > 0.0, 'u_min', 'must be positive')
        require(self.relin_speed_tol > 0.0, 'relin_speed_tol',
                'must be positive (the spacing of the speed schedule)')
        require(self.schedule_margin >= 0.0, 'schedule_margin', 'must not be negative')
        require(self.project_window > 0.0, 'project_window', 'must be positive')
        require(self.front_capacity > 0.0, 'front_capacity', 'must be positive')
        require(self.ltv_stride >= 1, 'ltv_stride', 'must be >= 1')


def default_mpc_file() -> Path:
    """Path of the MPC parameter file shipped with the package."""
    return Path(str(resources.files('arc_tvc_mpc') / 'data' / 'mpc.yaml'))


def load_mpc_params(path: str | Path | None = None) -> MpcParams:
    """Load :class:`MpcParams` from YAML (default: the shipped data/mpc.yaml)."""
    return load(MpcParams, path or default_mpc_file())
