"""Reference paths: polylines with Frenet projection, and the ISO 3888-1 DLC of eqs. 30-31.

The path is the contract between a planner and the controllers: the MPC follows it, the KPIs
measure against it, the conversion layer turns it into ``nav_msgs/Path`` and back.

Sign conventions (ISO 8855): ``e_y > 0`` when the vehicle is left of the path (seen in the
direction of travel), ``e_psi = psi - psi_path`` wrapped to (-pi, pi], curvature ``kappa > 0``
for a left (counter-clockwise) turn.
"""

from __future__ import annotations

import csv
import io
import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from arc_tvc_core.config import ConfigError
from arc_tvc_core.limits import STATE_RANGES
from arc_tvc_core.validate import path_reason

DLC_DX1 = 21.0
DLC_DX2 = 20.5
DLC_DY1 = 3.57
DLC_DY2 = 3.57
DLC_SHIFT1 = 70.0
DLC_SHIFT2 = 121.5


@dataclass(frozen=True)
class Projection:
    """A pose projected onto the path.

    Attributes
    ----------
    s : float
        Arc length of the foot point [m] (extrapolated beyond the ends).
    e_y : float
        Signed lateral error [m], positive = vehicle left of the path.
    e_psi : float
        Heading error psi - psi_path [rad] in (-pi, pi].
    index : int
        Segment of the foot point; pass it back as ``hint`` on the next call.
    """

    s: float
    e_y: float
    e_psi: float
    index: int


@dataclass(frozen=True)
class PathPreview:
    """Path quantities at given arc lengths, each an ndarray of the shape of ``s``.

    Attributes are x [m], y [m], psi [rad] (unwrapped), kappa [1/m], speed [m/s] (NaN when the
    path carries no speed).
    """

    x: np.ndarray
    y: np.ndarray
    psi: np.ndarray
    kappa: np.ndarray
    speed: np.ndarray


class ReferencePath:
    """Polyline path with arc length, heading, curvature and an optional speed profile.

    Heading and curvature come from second-order finite differences of the points, so a fine
    sampling (<= 0.5 m) is expected for curved paths. Beyond the ends the path continues as a
    straight line along the end tangents.

    Parameters
    ----------
    x, y : array_like, shape (n,)
        Points [m] in the world frame, n >= 2, consecutive points distinct.
    speed : array_like, shape (n,), optional
        Reference speed at the points [m/s], >= 0.
    """

    def __init__(self, x: np.ndarray, y: np.ndarray, speed: np.ndarray | None = None) -> None:
        x = np.asarray(x, dtype=float)
        y = np.asarray(y, dtype=float)
        if x.ndim != 1 or x.shape != y.shape or x.size < 2:
            raise ValueError('x, y: need two 1-D arrays of equal length >= 2')
        if not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
            raise ValueError('x, y: must be finite')
        d = np.hypot(np.diff(x), np.diff(y))
        if np.any(d <= 1e-9):
            raise ValueError('x, y: consecutive points must be distinct')
        if speed is not None:
            speed = np.asarray(speed, dtype=float)
            if speed.shape != x.shape or not np.all(np.isfinite(speed)) or np.any(speed < 0):
                raise ValueError('speed: need a finite, non-negative array shaped like x')
        self._x = x
        self._y = y
        self._s = np.concatenate([[0.0], np.cumsum(d)])
        self._seg_len = d
        self._tx = np.diff(x) / d
        self._ty = np.diff(y) / d
        if x.size >= 3:
            dx = np.gradient(x, self._s)
            dy = np.gradient(y, self._s)
        else:
            dx = np.full(2, self._tx[0])
            dy = np.full(2, self._ty[0])
        self._psi = np.unwrap(np.arctan2(dy, dx))
        self._kappa = np.gradient(self._psi, self._s) if x.size >= 3 else np.zeros(2)
        self._speed = speed

    @property
    def length(self) -> float:
        """Total arc length [m]."""
        return float(self._s[-1])

    @property
    def s(self) -> np.ndarray:
        """Arc length of the points [m], shape (n,)."""
        return self._s

    @property
    def has_speed(self) -> bool:
        """Whether the path carries a speed profile."""
        return self._speed is not None

    def project(self, x: float, y: float, psi: float, hint: int | None = None,
                window: float = 30.0) -> Projection:
        """Project a pose onto the path.

        Parameters
        ----------
        x, y : float
            Position [m].
        psi : float
            Yaw angle [rad].
        hint : int, optional
            Segment index of the previous projection; the search then looks only ``window``
            metres around it (needed for paths that come close to themselves), and falls back
            to the whole path when the nearest point lies on the window's edge.
        window : float
            Half-width of the local search [m].

        Returns
        -------
        Projection
        """
        n_seg = self._seg_len.size
        if hint is None:
            lo, hi = 0, n_seg
        else:
            hint = min(max(int(hint), 0), n_seg - 1)
            s0 = self._s[hint]
            lo = int(np.searchsorted(self._s, s0 - window, side='right')) - 1
            hi = int(np.searchsorted(self._s, s0 + window, side='left')) + 1
            lo, hi = max(lo, 0), min(hi, n_seg)
        i, t, dist = self._nearest(x, y, lo, hi)
        if hint is not None and ((i == lo and lo > 0) or (i == hi - 1 and hi < n_seg)):
            i, t, dist = self._nearest(x, y, 0, n_seg)
        px = self._x[i] + t * self._tx[i] * self._seg_len[i]
        py = self._y[i] + t * self._ty[i] * self._seg_len[i]
        e_y = self._tx[i] * (y - py) - self._ty[i] * (x - px)
        s = self._s[i] + t * self._seg_len[i]
        psi_path = float(np.interp(s, self._s, self._psi))
        e_psi = _wrap(psi - psi_path)
        return Projection(s=float(s), e_y=float(e_y), e_psi=e_psi, index=i)

    def lateral_errors(self, x: np.ndarray, y: np.ndarray, hint: np.ndarray,
                       halfwidth: int = 20) -> tuple[np.ndarray, np.ndarray]:
        """Signed lateral errors of many points, each searched near its own hint segment.

        The e_y of :meth:`project` for every point, vectorized: each point is compared with
        the ``2 halfwidth + 1`` segments around ``hint``; a point whose nearest segment lies on
        the edge of that range is projected again by :meth:`project` (its full search), so the
        result is :meth:`project`'s whenever the nearest segment is unique.

        Parameters
        ----------
        x, y : ndarray, shape (..., n)
            Positions [m].
        hint : ndarray of int, shape (n,) or the shape of ``x``
            Segment near each point (e.g. the projection of a nearby run).
        halfwidth : int
            Segments searched on each side of the hint.

        Returns
        -------
        e_y : ndarray, shape of ``x``
            Signed lateral error [m], positive left of the path.
        index : ndarray of int, shape of ``x``
            Segment of each foot point.
        """
        x = np.asarray(x, dtype=float)
        y = np.asarray(y, dtype=float)
        n_seg = self._seg_len.size
        hint = np.broadcast_to(np.asarray(hint, dtype=np.int64), x.shape)
        lo = np.clip(hint - halfwidth, 0, max(n_seg - 2 * halfwidth - 1, 0))
        idx = lo[..., None] + np.arange(min(2 * halfwidth + 1, n_seg))
        sx, sy, tx, ty, ln = (self._x[idx], self._y[idx], self._tx[idx], self._ty[idx],
                              self._seg_len[idx])
        rx = x[..., None] - sx
        ry = y[..., None] - sy
        t = (rx * tx + ry * ty) / ln
        # The end segments extend as straight lines beyond the path (as in _nearest).
        t = np.clip(t, np.where(idx == 0, -np.inf, 0.0), np.where(idx == n_seg - 1, np.inf, 1.0))
        ex = rx - t * tx * ln
        ey = ry - t * ty * ln
        k = np.argmin(ex * ex + ey * ey, axis=-1)[..., None]
        i = np.take_along_axis(idx, k, -1)[..., 0]
        t = np.take_along_axis(t, k, -1)[..., 0]
        px = self._x[i] + t * self._tx[i] * self._seg_len[i]
        py = self._y[i] + t * self._ty[i] * self._seg_len[i]
        e_y = self._tx[i] * (y - py) - self._ty[i] * (x - px)
        edge = ((i == lo) & (lo > 0)) | ((i == lo + idx.shape[-1] - 1) & (i < n_seg - 1))
        for j in zip(*np.nonzero(edge)):
            p = self.project(float(x[j]), float(y[j]), 0.0, int(hint[j]))
            e_y[j], i[j] = p.e_y, p.index
        return e_y, i

    def _nearest(self, x: float, y: float, lo: int, hi: int) -> tuple[int, float, float]:
        """Nearest segment in [lo, hi): index, foot parameter t (in segment lengths), distance."""
        n_seg = self._seg_len.size
        rx = x - self._x[lo:hi]
        ry = y - self._y[lo:hi]
        t = (rx * self._tx[lo:hi] + ry * self._ty[lo:hi]) / self._seg_len[lo:hi]
        # The end segments extend as straight lines beyond the path.
        t_min = np.zeros_like(t)
        t_max = np.ones_like(t)
        if lo == 0:
            t_min[0] = -np.inf
        if hi == n_seg:
            t_max[-1] = np.inf
        t = np.clip(t, t_min, t_max)
        ex = rx - t * self._tx[lo:hi] * self._seg_len[lo:hi]
        ey = ry - t * self._ty[lo:hi] * self._seg_len[lo:hi]
        d2 = ex * ex + ey * ey
        k = int(np.argmin(d2))
        return lo + k, float(t[k]), math.sqrt(float(d2[k]))

    def preview(self, s: np.ndarray | float) -> PathPreview:
        """Path quantities at arc lengths ``s`` [m] (any shape).

        Position is extrapolated along the end tangents; heading, curvature and speed are held
        at their end values beyond the ends.
        """
        s = np.asarray(s, dtype=float)
        px = np.interp(s, self._s, self._x)
        py = np.interp(s, self._s, self._y)
        before = np.minimum(s, 0.0)
        after = np.maximum(s - self._s[-1], 0.0)
        px = px + before * self._tx[0] + after * self._tx[-1]
        py = py + before * self._ty[0] + after * self._ty[-1]
        psi = np.interp(s, self._s, self._psi)
        kappa = np.interp(s, self._s, self._kappa)
        if self._speed is None:
            speed = np.full(s.shape, np.nan)
        else:
            speed = np.interp(s, self._s, self._speed)
        return PathPreview(x=px, y=py, psi=psi, kappa=kappa, speed=speed)


def _wrap(angle: float) -> float:
    """Wrap an angle to (-pi, pi]."""
    return float(math.pi - (math.pi - angle) % (2.0 * math.pi))


def dlc_lateral(X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Lateral position and heading of the ISO 3888-1 DLC (eqs. 30-31, corrected).

    ``Y = dy1/2 (1 + tanh z1) - dy2/2 (1 + tanh z2)``; its slope gives the heading of eq. 30,
    ``psi = atan(dy1 sech^2(z1) 1.2/dx1 - dy2 sech^2(z2) 1.2/dx2)``.

    Parameters
    ----------
    X : ndarray
        Longitudinal position [m].

    Returns
    -------
    Y : ndarray
        Lateral position [m], shape of ``X``.
    psi : ndarray
        Heading [rad], shape of ``X``.
    """
    X = np.asarray(X, dtype=float)
    z1 = 2.4 / DLC_DX1 * (X - DLC_SHIFT1) - 1.2
    z2 = 2.4 / DLC_DX2 * (X - DLC_SHIFT2) - 1.2
    Y = DLC_DY1 / 2.0 * (1.0 + np.tanh(z1)) - DLC_DY2 / 2.0 * (1.0 + np.tanh(z2))
    psi = np.arctan(DLC_DY1 / np.cosh(z1) ** 2 * (1.2 / DLC_DX1)
                    - DLC_DY2 / np.cosh(z2) ** 2 * (1.2 / DLC_DX2))
    return Y, psi


def dlc_path(speed: float | None = None, x_start: float = -50.0, x_end: float = 420.0,
             ds: float = 0.1) -> ReferencePath:
    """The ISO 3888-1 double lane change of eqs. 30-31 as a :class:`ReferencePath`.

    The tanh profile is sampled every ``ds`` over [0, 250] m and continued with exact straight
    lines (the profile's own asymptotes, Y = 0) back to ``x_start`` and on to ``x_end``. The
    default 470 m cover a 140 km/h run of 8 s (311 m) from X = 0 plus preview and margin.

    Parameters
    ----------
    speed : float, optional
        Constant reference speed [m/s] stored on the path.
    x_start, x_end : float
        Ends of the path in X [m]; ``x_start <= 0`` and ``x_end >= 250``.
    ds : float
        Sampling step in X [m].
    """
    if x_start > 0.0 or x_end < 250.0 or ds <= 0.0:
        raise ValueError('dlc_path: need x_start <= 0, x_end >= 250 and ds > 0')
    X = np.arange(0.0, 250.0 + 0.5 * ds, ds)
    Y, _ = dlc_lateral(X)
    # Far from the lane changes the profile is flat to 1e-7 m; pin the ends onto the lines.
    Y[0] = 0.0
    Y[-1] = 0.0
    pre = np.arange(x_start, 0.0, 1.0)
    post = np.arange(X[-1] + 1.0, x_end + 0.5, 1.0)
    X = np.concatenate([pre, X, post])
    Y = np.concatenate([np.zeros_like(pre), Y, np.zeros_like(post)])
    v = None if speed is None else np.full(X.shape, float(speed))
    return ReferencePath(X, Y, v)


def read_path_csv(file: str | Path, speed: float, key: str = 'path.file') -> ReferencePath:
    """A polyline path from a CSV file with a header row and columns ``x, y[, v]``.

    The points must make a path the controllers can follow, the rules of a path received on
    the topic (:func:`arc_tvc_core.validate.path_reason`: finite, within
    :data:`~arc_tvc_core.limits.POSITION_MAX`, segments of at least
    :data:`~arc_tvc_core.validate.MIN_SEGMENT`, none turning back), and ``v`` a speed the car
    can measure (finite, in [0, ``STATE_RANGES['vx']``]).

    Parameters
    ----------
    file : str or Path
        The CSV file (UTF-8): positions [m] in ``map``, optionally a reference speed ``v``
        [m/s].
    speed : float
        Reference speed [m/s] of every point when the file has no ``v`` column.
    key : str
        The configuration key named in the error.

    Raises
    ------
    ConfigError
        One line naming the file, ``key`` and the line of the file: it cannot be read, is not
        UTF-8 or CSV, lacks a column, holds something else than a number, or its points do
        not make a path.
    """
    def error(message: str, line: int | None = None) -> ConfigError:
        return ConfigError(str(file) if line is None else f'{file}:{line}', key, message)

    try:
        raw = Path(file).read_bytes()
    except OSError as exc:
        raise error(f'cannot be read ({exc.strerror})') from exc
    try:
        text = raw.decode('utf-8')
    except UnicodeDecodeError as exc:
        raise error(f'not UTF-8 text (byte 0x{raw[exc.start]:02x})',
                    raw[:exc.start].count(b'\n') + 1) from exc
    try:
        rows = list(csv.reader(io.StringIO(text, newline='')))
    except csv.Error as exc:
        raise error(f'not a CSV file ({exc})') from exc
    header = [name.strip() for name in rows[0]] if rows else []
    if 'x' not in header or 'y' not in header:
        raise error(f'expected a header row naming the columns x, y[, v], got {header[:5]}', 1)
    columns = [name for name in ('x', 'y', 'v') if name in header]
    values: dict[str, list[float]] = {name: [] for name in columns}
    lines = []
    for line, row in enumerate(rows[1:], start=2):
        if not row:
            continue
        if len(row) != len(header):
            raise error(f'{len(row)} columns, the header has {len(header)}', line)
        for name in columns:
            cell = row[header.index(name)].strip()
            try:
                values[name].append(float(cell))
            except ValueError:
                raise error(f'{name}: expected a number, got {cell[:20]!r}', line) from None
        lines.append(line)
    x, y = values['x'], values['y']
    reason = path_reason(x, y)
    if reason:
        found = re.match(r'poses\[(\d+)\]', reason.field)
        detail = str(reason).split(': ', 1)[1]
        if found is None:
            raise error(detail)
        raise error(f'x, y: {detail}', lines[int(found.group(1))])
    v = values.get('v')
    if v is None:
        v = [speed] * len(x)
    bad = [i for i, vi in enumerate(v) if not 0.0 <= vi <= STATE_RANGES['vx'][0]]
    if bad:
        raise error(f'v: {v[bad[0]]:g} m/s outside [0, {STATE_RANGES["vx"][0]:g}] m/s',
                    lines[bad[0]])
    return ReferencePath(np.array(x), np.array(y), np.array(v))
