"""Allocator parameters: frozen dataclasses read strictly from data/allocator.yaml."""

from __future__ import annotations

from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Literal

from arc_tvc_plant.core.config import load, require


@dataclass(frozen=True)
class TireSlopeFit:
    """Coefficients of the secant-slope correction k of eq. 9 per axle.

    ``k(x) = (1 + num . [x, x^2, ...]) / (1 + den . [x, x^2, ...])`` with x = |alpha| / mu;
    written by ``scripts/fit_tire_slope --write``.
    """

    front_num: tuple[float, ...] = ()
    front_den: tuple[float, ...] = ()
    rear_num: tuple[float, ...] = ()
    rear_den: tuple[float, ...] = ()
    x_max: float = 0.25       # rad, upper end of the fitted range of |alpha| / mu
    source: str = ''          # command that produced the coefficients

    def validate(self) -> None:
        require(self.x_max > 0.0, 'x_max', 'must be positive')


@dataclass(frozen=True)
class OsqpSettings:
    """OSQP settings; adaptive rho on a fixed iteration interval keeps runs deterministic."""

    eps_abs: float = 1e-5
    eps_rel: float = 1e-5
    max_iter: int = 400
    rho: float = 0.1
    sigma: float = 1e-6
    alpha: float = 1.6
    adaptive_rho_interval: int = 25
    polishing: bool = True
    polish_refine_iter: int = 3
    scaling: int = 10

    def validate(self) -> None:
        for name in ('eps_abs', 'eps_rel', 'rho', 'sigma'):
            require(getattr(self, name) > 0.0, name, 'must be positive')
        require(0.0 < self.alpha < 2.0, 'alpha', 'must be in (0, 2)')
        require(self.max_iter > 0, 'max_iter', 'must be positive')
        require(self.adaptive_rho_interval > 0, 'adaptive_rho_interval',
                'must be positive (0 selects the time-based, non-deterministic interval)')
        require(self.polish_refine_iter >= 0, 'polish_refine_iter', 'must not be negative')
        require(self.scaling >= 0, 'scaling', 'must not be negative')


@dataclass(frozen=True)
class DaqpSettings:
    """DAQP settings (dual active set; deterministic by construction)."""

    primal_tol: float = 1e-9          # normalized units of the rows (equalities, bounds)
    iter_limit: int = 100             # active-set changes per tick (a 6-variable QP)

    def validate(self) -> None:
        require(self.primal_tol > 0.0, 'primal_tol', 'must be positive')
        require(self.iter_limit > 0, 'iter_limit', 'must be positive')


@dataclass(frozen=True)
class AllocatorParams:
    """Mode thresholds, weights and limits of the three-mode QP allocator (docs/allocator.md)."""

    si_mode2: float = 0.1             # SI at which Mode II starts (section 3.2.1)
    si_mode3: float = 0.3             # SI at which Mode III starts
    beta_max_coeff: float = 0.02      # s^2/m, beta_max = atan(beta_max_coeff * mu * g), eq. 27
    w_fd: float = 1.0                 # weight of the normalized longitudinal-force residual
    w_mz1_per_si: float = 0.01        # Mode I: W_Mz = w_mz1_per_si * SI
    w_mz2_per_si: float = 1.0         # Mode II: W_Mz = w_mz2_per_si * SI
    w_mz3_base: float = 1.0           # Mode III: W_Mz = w_mz3_base + w_mz3_per_si2 * SI^2
    w_mz3_per_si2: float = 100.0
    w_workload: float = 1e-3          # weight of the tire workload sum (F_x / (mu F_z))^2
    saturation_utilization: float = 0.95  # |F_y| / (mu F_z) at which a tire counts saturated
    v_min: float = 1.0                # m/s, speed floor for slip angles and r_max
    mu_min: float = 0.05              # floor on the friction estimate
    fz_min: float = 50.0              # N, load floor in the workload normalization
    solver: Literal['osqp', 'daqp'] = 'daqp'   # QP backend (docs/allocator.md, "Speed")
    osqp: OsqpSettings = field(default_factory=OsqpSettings)
    daqp: DaqpSettings = field(default_factory=DaqpSettings)
    tire_slope: TireSlopeFit = field(default_factory=TireSlopeFit)

    def validate(self) -> None:
        require(0.0 < self.si_mode2 < self.si_mode3, 'si_mode2',
                'must be positive and below si_mode3')
        for name in ('beta_max_coeff', 'w_fd', 'w_workload', 'v_min', 'mu_min', 'fz_min'):
            require(getattr(self, name) > 0.0, name, 'must be positive')
        for name in ('w_mz1_per_si', 'w_mz2_per_si', 'w_mz3_base', 'w_mz3_per_si2'):
            require(getattr(self, name) >= 0.0, name, 'must not be negative')
        require(0.0 < self.saturation_utilization <= 1.0, 'saturation_utilization',
                'must be in (0, 1]')


def default_allocator_file() -> Path:
    """Path of the allocator parameter file shipped with the package."""
    return Path(str(resources.files('arc_tvc_allocator') / 'data' / 'allocator.yaml'))


def load_allocator_params(path: str | Path | None = None) -> AllocatorParams:
    """Load :class:`AllocatorParams` from YAML (default: the shipped data/allocator.yaml)."""
    return load(AllocatorParams, path or default_allocator_file())
