"""Allocator parameters: frozen dataclasses read strictly from data/allocator.yaml."""

from __future__ import annotations

from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Literal

from arc_tvc_core.config import load, require
from arc_tvc_core.qp import DaqpSettings, OsqpSettings
from arc_tvc_core.vehicle import TireSlopeFit


@dataclass(frozen=True)
class AllocatorParams:
    """Mode thresholds, weights and limits of the three-mode QP allocator (docs/allocator.md)."""

    si_mode2: float = 0.1             # SI at which Mode II starts (section 3.2.1)
    si_mode3: float = 0.3             # SI at which Mode III starts
    w_fd: float = 1.0                 # weight of the normalized longitudinal-force residual
    w_mz1_per_si: float = 0.01        # Mode I: W_Mz = w_mz1_per_si * SI
    w_mz2_per_si: float = 1.0         # Mode II: W_Mz = w_mz2_per_si * SI
    w_mz3_base: float = 1.0           # Mode III: W_Mz = w_mz3_base + w_mz3_per_si2 * SI^2
    w_mz3_per_si2: float = 100.0      # Mode III: coefficient of SI^2 in W_Mz
    w_workload: float = 1e-3          # weight of the tire workload sum (F_x / (mu F_z))^2
    saturation_utilization: float = 0.95  # |F_y| / (mu F_z) at which a tire counts saturated
    v_min: float = 1.0                # m/s, speed floor for slip angles and r_max
    mu_min: float = 0.05              # floor on the friction estimate
    fz_min: float = 50.0              # N, load floor in the workload normalization
    solver: Literal['osqp', 'daqp'] = 'daqp'   # QP backend (docs/allocator.md, "Speed")
    osqp: OsqpSettings = field(default_factory=lambda: OsqpSettings(
        eps_abs=1e-5, eps_rel=1e-5, max_iter=400, max_iter_cold=400, check_termination=1,
        polishing=True))
    daqp: DaqpSettings = field(default_factory=lambda: DaqpSettings(
        primal_tol=1e-9, iter_limit=100, iter_limit_cold=100))
    tire_slope: TireSlopeFit = field(default_factory=TireSlopeFit)

    def validate(self) -> None:
        require(0.0 < self.si_mode2 < self.si_mode3, 'si_mode2',
                'must be positive and below si_mode3')
        for name in ('w_fd', 'w_workload', 'v_min', 'mu_min', 'fz_min'):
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
