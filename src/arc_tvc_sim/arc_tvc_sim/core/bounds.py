"""Point-mass bounds: what any car limited to a lateral acceleration can do at best.

:func:`tracking_bound`, the best lateral error on the DLC (docs/reproduction.md: which e_Y RMS
each configuration could reach at best at its own measured a_y max, ``scripts/tracking_bound``);
:func:`course_speed_bound`, the highest speed at which the ISO 3888-1 course can be passed, and
:func:`path_speed_limit`, the highest speed at which the path itself can be followed (the
envelope overlay of docs/envelope.md).
"""

from __future__ import annotations

import functools

import clarabel
import numpy as np
import scipy.sparse as sp

from arc_tvc_core.path import ReferencePath, dlc_lateral, dlc_path
from arc_tvc_core.vehicle import G
from arc_tvc_sim.core.iso3888 import Footprint, sections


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


def path_speed_limit(mu: float, path: ReferencePath | None = None,
                     s_range: tuple[float, float] = (0.0, 250.0)) -> float:
    """Highest speed [km/h] at which ``path`` can be followed exactly within the friction.

    ``sqrt(mu g / kappa_max)``: at constant speed the lateral acceleration of the path is
    ``v^2 kappa``; above this speed its sharpest curve asks for more than ``mu g``. Default
    path: the DLC of eqs. 30-31, its curvature over ``s_range`` [m] (sampled every 0.1 m).
    """
    path = path or dlc_path()
    kappa = np.abs(path.preview(np.arange(s_range[0], s_range[1], 0.1)).kappa).max()
    return float(np.sqrt(mu * G / kappa) * 3.6)


def course_margin(speed_kmh: float, a_max_g: float, footprint: Footprint | None = None,
                  ds: float = 0.5, length: float = 200.0) -> float:
    """Largest lane margin [m] a point mass at constant speed with ``|a_y| <= a_max`` keeps.

    The ISO 3888-1 course of :mod:`.iso3888`; the point mass starts straight on the centre
    line of section 1 at x = 0 (``y(0) = y(ds) = 0``) and its path ``y(x)`` has
    ``|y''| <= a_max / u^2``. The margin ``t`` is the smallest, over the gated sections'
    samples, of ``(lane - width) / 2 - |y - y_centre|`` (the body at zero heading: a heading
    only widens the swept band, so a negative margin means the real footprint cannot pass
    either). An LP (Clarabel): maximize ``t``. The course can be passed iff ``t >= 0``.
    """
    footprint = footprint or Footprint()
    u = speed_kmh / 3.6
    x = np.arange(0.0, length + ds / 2, ds)
    n = x.size
    D = sp.diags([np.ones(n - 2), -2.0 * np.ones(n - 2), np.ones(n - 2)], [0, 1, 2],
                 shape=(n - 2, n)) / ds ** 2
    idx, centre, half = [], [], []
    for x0, lane_length, yc, lane in sections(footprint.width):
        for i in np.flatnonzero((x >= x0) & (x <= x0 + lane_length)):
            idx.append(i)
            centre.append(yc)
            half.append((lane - footprint.width) / 2.0)
    m = len(idx)
    # Variables [y (n), t]; rows: y(0) = y(ds) = 0, |D y| <= a / u^2, |y_i - yc_i| + t <= h_i.
    sel = sp.csr_matrix((np.ones(m), (np.arange(m), idx)), shape=(m, n))
    t_col = sp.csr_matrix(np.ones((m, 1)))
    zeros = sp.csr_matrix((n - 2, 1))
    A = sp.vstack([
        sp.hstack([sp.csr_matrix(([1.0, 1.0], ([0, 1], [0, 1])), shape=(2, n)),
                   sp.csr_matrix((2, 1))]),
        sp.hstack([D, zeros]), sp.hstack([-D, zeros]),
        sp.hstack([sel, t_col]), sp.hstack([-sel, t_col])]).tocsc()
    curv = a_max_g * G / u ** 2
    b = np.concatenate([[0.0, 0.0], np.full(2 * (n - 2), curv),
                        np.asarray(half) + centre, np.asarray(half) - centre])
    q = np.zeros(n + 1)
    q[-1] = -1.0
    settings = clarabel.DefaultSettings()
    settings.verbose = False
    cones = [clarabel.ZeroConeT(2), clarabel.NonnegativeConeT(2 * (n - 2) + 2 * m)]
    sol = clarabel.DefaultSolver(sp.csc_matrix((n + 1, n + 1)), q, A, b, cones,
                                 settings).solve()
    if str(sol.status) not in ('Solved', 'AlmostSolved'):
        raise RuntimeError(f'course_margin: LP not solved ({sol.status})')
    return float(sol.x[-1])


@functools.lru_cache(maxsize=256)
def course_speed_bound(mu: float, footprint: Footprint | None = None,
                       resolution_kmh: float = 0.1) -> float:
    """Highest speed [km/h] at which any car with ``|a_y| <= mu g`` can pass the ISO course.

    Bisection of the sign of :func:`course_margin` (the feasible set only shrinks with speed)
    between 1 and 400 km/h. At constant speed, without yaw dynamics or lags: no car reaches it.
    """
    def passes(v: float) -> bool:
        return course_margin(v, mu, footprint) >= -1e-6

    lo, hi = 1.0, 400.0
    if not passes(lo):
        return float('nan')
    if passes(hi):
        return hi
    while hi - lo > resolution_kmh:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if passes(mid) else (lo, mid)
    return lo
