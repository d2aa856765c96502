"""Magic Formula 6.1 steady-state tire forces and aligning moment, ISO 8855 signs.

Pure and combined slip, with camber.
Equations: Pacejka & Besselink, *Tire and Vehicle Dynamics*, 3rd ed. (2012), sec. 4.3.2
(MF-Tyre 6.1 without turn slip, pressure terms and speed-dependent friction); coefficients from
Pacejka (2006), Table A3.1 (``data/tire_205_60R15_mf61.yaml``). Signs are ISO: positive slip
angle alpha = atan(v_y / v_x) of the contact point in the wheel frame gives negative F_y and a
positive aligning moment M_z, positive slip ratio kappa = (omega r - v_x) / |v_x| gives positive
F_x, and a positive inclination angle gamma (wheel top toward -y) gives a camber thrust toward -y.

The aligning moment is M_z = -t F'_y + M_zr + s F_x (4.E71): pneumatic trail t (QBZ*, QCZ1,
QDZ1-4, QEZ*, QHZ*) at the equivalent slip alpha_t,eq, the side force F'_y without camber
(4.E74), the residual moment M_zr (QBZ9, QBZ10, QDZ6-11: camber torque) at alpha_r,eq and the
moment arm s of F_x (SSZ*), with the file's unloaded radius R0. The digressive friction factor
A_mu of eq. 4.E8 is the file's ``A_mu`` (docs/plant.md says which and why).

Road friction enters through the friction scaling factors: the MF factors used are
``mu * LMUX / PDX1`` and ``mu * LMUY / |PDY1|``, where the file's LMUX, LMUY calibrate each axle's
tire so that its peak |F/F_z| equals ``mu`` at that axle's static wheel load (Table 1); the tire
keeps its own load sensitivity around it (lighter wheels grip a little more, heavier less).
With LMUX = LMUY = 1, ``mu`` would be the peak |F/F_z| at FNOMIN. Cornering and longitudinal
stiffness do not depend on mu (MF 6.1).

The tire is calibrated per axle (scaling factors ``scaling_front`` / ``scaling_rear`` of the
data file), because one set of Table A3.1 coefficients cannot meet both Table 1 axle cornering
stiffnesses: the front/rear stiffness ratio of the paper's car (1.41) is higher than this tire's
(1.32) at the Table 1 loads. See docs/plant.md.

The tire model is one numba-compiled scalar function, ``kernels.mf61_forces`` (re-exported
here), used by the plant derivative and, through :func:`tire_forces` and
:func:`aligning_moment`, from plain Python on numpy arrays.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from importlib import resources
from pathlib import Path
from typing import Literal

import numpy as np

from arc_tvc_core.config import from_mapping, read_yaml, require
from arc_tvc_plant.core.kernels import (
    PACK_ORDER,
    _forces_flat,
    mf61_forces,  # noqa: F401 - the scalar kernel
)


@dataclass(frozen=True)
class MF61Coefficients:
    """Magic Formula 6.1 coefficients (standard names) of one tire; units SI, angles rad."""

    FNOMIN: float
    UNLOADED_RADIUS: float
    WIDTH: float
    LONGVL: float
    NOMPRES: float
    PCX1: float
    PDX1: float
    PDX2: float
    PEX1: float
    PEX2: float
    PEX3: float
    PEX4: float
    PKX1: float
    PKX2: float
    PKX3: float
    PHX1: float
    PHX2: float
    PVX1: float
    PVX2: float
    RBX1: float
    RBX2: float
    RBX3: float
    RCX1: float
    RHX1: float
    PCY1: float
    PDY1: float
    PDY2: float
    PDY3: float
    PEY1: float
    PEY2: float
    PEY3: float
    PEY4: float
    PKY1: float
    PKY2: float
    PKY3: float
    PKY4: float
    PKY5: float
    PKY6: float
    PKY7: float
    PHY1: float
    PHY2: float
    PVY1: float
    PVY2: float
    PVY3: float
    PVY4: float
    RBY1: float
    RBY2: float
    RBY3: float
    RBY4: float
    RCY1: float
    RHY1: float
    RVY1: float
    RVY2: float
    RVY3: float
    RVY4: float
    RVY5: float
    RVY6: float
    # Aligning moment (the QBZ4 of later MF versions is not in Table A3.1) and rolling
    # resistance (QSY1 is the plant's rolling-resistance coefficient).
    QBZ1: float
    QBZ2: float
    QBZ3: float
    QBZ5: float
    QBZ6: float
    QBZ9: float
    QBZ10: float
    QCZ1: float
    QDZ1: float
    QDZ2: float
    QDZ3: float
    QDZ4: float
    QDZ6: float
    QDZ7: float
    QDZ8: float
    QDZ9: float
    QDZ10: float
    QDZ11: float
    QEZ1: float
    QEZ2: float
    QEZ3: float
    QEZ4: float
    QEZ5: float
    QHZ1: float
    QHZ2: float
    QHZ3: float
    QHZ4: float
    SSZ1: float
    SSZ2: float
    SSZ3: float
    SSZ4: float
    QSY1: float

    def validate(self) -> None:
        for name in ('FNOMIN', 'UNLOADED_RADIUS', 'PCX1', 'PDX1', 'PKX1', 'PCY1', 'QCZ1'):
            require(getattr(self, name) > 0.0, name, 'must be positive')
        require(self.PDY1 < 0.0, 'PDY1', 'must be negative (ISO sign convention)')
        require(self.PKY1 < 0.0, 'PKY1', 'must be negative (ISO sign convention)')
        require(self.QSY1 >= 0.0, 'QSY1', 'must not be negative')


@dataclass(frozen=True)
class MF61Scaling:
    """MF 6.1 scaling factors (standard names); LMUX, LMUY are multiplied by the road mu.

    Shift factors (LHX, LVX, LHY, LVY, LVYKA) and the aligning-moment factors (LTR, LRES, LS,
    LKZC) may be 0 to switch a term off.
    """

    LFZO: float = 1.0    # nominal load
    LMUX: float = 1.0    # longitudinal friction (times mu / PDX1 at run time)
    LMUY: float = 1.0    # lateral friction (times mu / |PDY1| at run time)
    LCX: float = 1.0     # Fx shape
    LKX: float = 1.0     # longitudinal slip stiffness
    LEX: float = 1.0     # Fx curvature
    LHX: float = 1.0     # Fx horizontal shift
    LVX: float = 1.0     # Fx vertical shift
    LCY: float = 1.0     # Fy shape
    LKY: float = 1.0     # cornering stiffness
    LKYC: float = 1.0    # camber stiffness (and camber vertical shift)
    LEY: float = 1.0     # Fy curvature
    LHY: float = 1.0     # Fy horizontal shift (ply steer / conicity)
    LVY: float = 1.0     # Fy vertical shift (ply steer / conicity)
    LXAL: float = 1.0    # alpha influence on Fx (combined slip)
    LYKA: float = 1.0    # kappa influence on Fy (combined slip)
    LVYKA: float = 1.0   # kappa-induced side force
    LTR: float = 1.0     # pneumatic trail
    LRES: float = 1.0    # residual aligning moment (no camber)
    LS: float = 1.0      # moment arm of Fx on Mz
    LKZC: float = 1.0    # camber torque stiffness

    def validate(self) -> None:
        for name in ('LFZO', 'LMUX', 'LMUY', 'LCX', 'LKX', 'LEX', 'LCY', 'LKY', 'LKYC', 'LEY',
                     'LXAL', 'LYKA'):
            require(getattr(self, name) > 0.0, name, 'must be positive')
        for name in ('LHX', 'LVX', 'LHY', 'LVY', 'LVYKA', 'LTR', 'LRES', 'LS', 'LKZC'):
            require(getattr(self, name) >= 0.0, name, 'must not be negative')


@dataclass(frozen=True)
class TireFile:
    """Contents of a tire data file: coefficients plus the per-axle calibration.

    ``A_mu`` is the digressive friction factor of eq. 4.E8, the friction scaling of the vertical
    shifts: lambda'_mu = A_mu lambda*_mu / (1 + (A_mu - 1) lambda*_mu) (1: proportional).
    """

    source: str
    A_mu: float
    coefficients: MF61Coefficients
    scaling_front: MF61Scaling
    scaling_rear: MF61Scaling

    def validate(self) -> None:
        require(self.A_mu >= 1.0, 'A_mu', 'must be at least 1 (1: no digression)')


@dataclass(frozen=True)
class TireParams:
    """One calibrated tire: MF 6.1 coefficients, the scaling factors of its axle and A_mu."""

    coefficients: MF61Coefficients
    scaling: MF61Scaling
    axle: Literal['front', 'rear']
    source: str = ''
    A_mu: float = 1.0

    def packed(self) -> np.ndarray:
        """Coefficients and scaling factors as the float64 vector :func:`mf61_forces` reads."""
        return pack_tire(self)


def pack_tire(tire: TireParams) -> np.ndarray:
    """Pack ``tire`` into the float64 vector of shape (N_PACK,) in :data:`PACK_ORDER`."""
    values = {f.name: getattr(tire.coefficients, f.name) for f in fields(tire.coefficients)}
    values.update({f.name: getattr(tire.scaling, f.name) for f in fields(tire.scaling)})
    values['A_MU'] = tire.A_mu
    return np.array([values[name] for name in PACK_ORDER], dtype=np.float64)


def default_tire_file() -> Path:
    """Path of the tire data file shipped with the package."""
    return Path(str(resources.files('arc_tvc_plant') / 'data' / 'tire_205_60R15_mf61.yaml'))


def load_tire_file(path: str | Path | None = None) -> TireFile:
    """Load a tire data file strictly (default: the shipped 205/60R15 file)."""
    path = Path(path or default_tire_file())
    return from_mapping(TireFile, read_yaml(path), str(path))


def load_tire(path: str | Path | None = None, *,
              axle: Literal['front', 'rear']) -> TireParams:
    """Load the tire of one axle, calibrated with that axle's scaling factors.

    Parameters
    ----------
    path : str or Path, optional
        Tire data file (default: the shipped file).
    axle : {'front', 'rear'}
        Which axle's calibration to apply (required: the two differ, see module docstring).
    """
    if axle not in ('front', 'rear'):
        raise ValueError(f"axle: expected 'front' or 'rear', got {axle!r}")
    data = load_tire_file(path)
    scaling = data.scaling_front if axle == 'front' else data.scaling_rear
    return TireParams(data.coefficients, scaling, axle, data.source, data.A_mu)


def _evaluate(tire: TireParams, fz, kappa, alpha, gamma, mu) -> tuple[np.ndarray, ...]:
    arrays = np.broadcast_arrays(*(np.asarray(v, dtype=np.float64)
                                   for v in (fz, kappa, alpha, gamma, mu)))
    shape = arrays[0].shape
    fz_, kappa_, alpha_, gamma_, mu_ = (np.ascontiguousarray(a).ravel() for a in arrays)
    out = np.empty((3, fz_.size))
    _forces_flat(tire.packed(), fz_, kappa_, np.tan(alpha_), gamma_, mu_, out[0], out[1], out[2])
    return tuple(o.reshape(shape) for o in out)


def tire_forces(tire: TireParams, fz, kappa, alpha, gamma, mu) -> tuple[np.ndarray, np.ndarray]:
    """Steady-state MF 6.1 forces of ``tire`` on numpy arrays (broadcast to one shape).

    Parameters
    ----------
    tire : TireParams
        Calibrated tire of one axle (:func:`load_tire`).
    fz : array_like
        Vertical load [N].
    kappa : array_like
        Slip ratio [-], ISO: (omega r - v_x) / |v_x|.
    alpha : array_like
        Slip angle [rad], ISO: atan(v_y / v_x) in the wheel frame (F_y ~ -C_alpha alpha).
    gamma : array_like
        Inclination angle [rad], positive with the wheel top toward -y.
    mu : array_like
        Road friction coefficient (peak |F/F_z| at the axle's static load).

    Returns
    -------
    fx, fy : ndarray
        Forces in the wheel frame [N], with the broadcast shape of the inputs.
    """
    fx, fy, _ = _evaluate(tire, fz, kappa, alpha, gamma, mu)
    return fx, fy


def aligning_moment(tire: TireParams, fz, kappa, alpha, gamma, mu) -> np.ndarray:
    """Steady-state MF 6.1 aligning moment M_z [N*m] of ``tire`` on numpy arrays.

    Inputs as :func:`tire_forces` (the same evaluation); M_z is about the road normal through
    the contact centre, ISO sign (positive counter-clockwise seen from above).
    """
    return _evaluate(tire, fz, kappa, alpha, gamma, mu)[2]
