"""Road friction over the ground plane under each wheel: the mu step and split-mu section.

The scenario's ``faults:`` describe the changes (:mod:`arc_tvc_core.faults`); this module
evaluates them with the plant's numba kernels.
"""

from __future__ import annotations

import math

import numpy as np

from arc_tvc_core.faults import Faults, check_mu
from arc_tvc_plant.core.kernels import (
    IX_PSI,
    IX_X,
    IX_Y,
    N_ROAD,
    NX,
    R_MU,
    R_MU_LEFT,
    R_MU_RIGHT,
    R_SPLIT_X0,
    R_SPLIT_X1,
    R_STEP_MU,
    R_STEP_X,
    contact_mu,
)


class RoadFriction:
    """Road friction over the ground plane, evaluated under each wheel's contact point.

    Parameters
    ----------
    mu : float
        Base friction [-] (the scenario's ``mu``).
    faults : Faults
        Its ``mu_step`` and ``split_mu`` (either may be None).
    line_x, line_y : ndarray, shape (n,), optional
        Split line of ``split_mu`` in the ground frame [m], X increasing: the reference path's
        centreline over (at least) the split section. Required with ``split_mu``.
    """

    def __init__(self, mu: float, faults: Faults, line_x: np.ndarray | None = None,
                 line_y: np.ndarray | None = None) -> None:
        check_mu(mu, 'mu')
        road = np.empty(N_ROAD)
        road[R_MU] = mu
        road[R_STEP_X], road[R_STEP_MU] = math.inf, mu
        road[R_SPLIT_X0], road[R_SPLIT_X1] = math.inf, -math.inf
        road[R_MU_LEFT] = road[R_MU_RIGHT] = mu
        if faults.mu_step is not None:
            road[R_STEP_X], road[R_STEP_MU] = faults.mu_step.x, faults.mu_step.mu
        split = faults.split_mu
        if split is not None:
            if line_x is None or line_y is None:
                raise ValueError('line_x, line_y: a split-mu section needs its split line')
            line_x = np.ascontiguousarray(line_x, dtype=np.float64)
            line_y = np.ascontiguousarray(line_y, dtype=np.float64)
            if (line_x.ndim != 1 or line_x.shape != line_y.shape or line_x.size < 2
                    or np.any(np.diff(line_x) <= 0.0) or line_x[0] > split.x[0]
                    or line_x[-1] < split.x[1]):
                raise ValueError('line_x, line_y: the split line must have X increasing over '
                                 f'the whole section {list(split.x)}')
            road[R_SPLIT_X0], road[R_SPLIT_X1] = split.x
            road[R_MU_LEFT], road[R_MU_RIGHT] = split.mu_left, split.mu_right
        else:
            line_x, line_y = np.zeros(2), np.zeros(2)
        self.packed = road
        self.line_x = line_x
        self.line_y = line_y

    def under_wheels(self, state: np.ndarray, P: np.ndarray, out: np.ndarray) -> np.ndarray:
        """Friction under the four contact points of plant state ``state`` into ``out`` (4,).

        ``P`` is the packed chassis (:func:`~arc_tvc_plant.core.params.pack_plant`).
        """
        contact_mu(state, P, self.packed, self.line_x, self.line_y, out)
        return out

    def along(self, x: np.ndarray, y: np.ndarray, psi: np.ndarray,
              P: np.ndarray) -> np.ndarray:
        """Friction under the wheels along logged poses (n,) each [m, m, rad]: shape (n, 4)."""
        state = np.zeros(NX)
        out = np.empty((len(x), 4))
        for i in range(len(x)):
            state[IX_X], state[IX_Y], state[IX_PSI] = x[i], y[i], psi[i]
            self.under_wheels(state, P, out[i])
        return out
