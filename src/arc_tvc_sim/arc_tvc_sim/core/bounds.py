"""Point-mass tracking bound: the best lateral error any car limited to a lateral acceleration has.

Used by docs/reproduction.md to explain which e_Y RMS each configuration could reach at best at
its own measured a_y max (``scripts/tracking_bound``).
"""

from __future__ import annotations

import clarabel
import numpy as np
import scipy.sparse as sp

from arc_tvc_core.path import dlc_lateral
from arc_tvc_core.vehicle import G


def tracking_bound(speed_kmh: float, a_max_g: float, window: tuple[float, float] = (50.0, 200.0),
                   length: float = 300.0, ds: float = 0.5,
                   y_ref=dlc_lateral) -> tuple[float, float]:
    """Smallest RMS and max of ``y - y_ref`` over ``window`` with ``|y''(x)| <= a_max / u^2``.

    A point mass at constant speed u, starting straight on the path at x = 0, that knows the
    whole path: the QP ``min sum_window (y - y_ref)^2`` over y sampled every ``ds``, curvature
    bounded by second differences. No yaw dynamics, lags or tire transients, so no car reaches
    it; it is the floor set by the usable lateral acceleration alone.

    Parameters
    ----------
    speed_kmh : float
        Speed [km/h].
    a_max_g : float
        Lateral acceleration limit [g].
    window : (float, float)
        x range [m] of the error, the KPI window.
    length : float
        Path length [m] the point mass drives (beyond the window, so its end is free).
    ds : float
        Sampling step [m].
    y_ref : callable
        ``y_ref(x) -> (y, psi)``, default the ISO 3888-1 DLC of eqs. 30-31.

    Returns
    -------
    rms, max : float
        [m] over the window.
    """
    if speed_kmh <= 0.0 or a_max_g <= 0.0:
        raise ValueError('speed_kmh and a_max_g must be positive')
    u = speed_kmh / 3.6
    x = np.arange(0.0, length + ds / 2, ds)
    n = x.size
    yref = y_ref(x)[0]
    w = ((x >= window[0]) & (x <= window[1])).astype(float)
    P = sp.diags(2.0 * w).tocsc()
    q = -2.0 * w * yref
    D = sp.diags([np.ones(n - 2), -2.0 * np.ones(n - 2), np.ones(n - 2)], [0, 1, 2],
                 shape=(n - 2, n))
    start = sp.csr_matrix(([1.0, 1.0], ([0, 1], [0, 1])), shape=(2, n))   # y(0) = y(ds) = 0
    c = a_max_g * G / u ** 2 * ds ** 2
    A = sp.vstack([start, D, -D]).tocsc()
    b = np.concatenate([[0.0, 0.0], np.full(2 * (n - 2), c)])
    settings = clarabel.DefaultSettings()
    settings.verbose = False
    cones = [clarabel.ZeroConeT(2), clarabel.NonnegativeConeT(2 * (n - 2))]
    sol = clarabel.DefaultSolver(P, q, A, b, cones, settings).solve()
    if str(sol.status) != 'Solved':
        raise RuntimeError(f'tracking_bound: QP not solved ({sol.status})')
    e = (np.asarray(sol.x) - yref)[w > 0]
    return float(np.sqrt(np.mean(e ** 2))), float(np.abs(e).max())
