"""Whole-run statistics of a stream of durations in constant memory and time.

The nodes report compute time and latency percentiles of the whole run on /diagnostics at 1 Hz.
Keeping every sample would grow without bound (360 000 per hour at 100 Hz) and make each report
slower than the last, on the executor that also runs the control steps; a histogram with
log-spaced bins keeps both constant at a stated relative resolution.
"""

import math

import numpy as np


class LogHistogram:
    """Count, mean, max and quantiles of non-negative samples, in log-spaced bins.

    Bins of relative width ``ratio`` cover [``lo``, ``hi``); samples below ``lo`` share one
    bin, samples from ``hi`` up another. A quantile is the geometric centre of the bin that holds
    the exact sample quantile (the smallest sample with at least a fraction ``q`` of the samples
    at or below it, numpy's ``'inverted_cdf'``), clipped to the observed [min, max]: within a
    relative ``sqrt(ratio) - 1`` of it (1 % by default) inside [``lo``, ``hi``). Count, mean,
    min and max are exact, and so are the quantiles that are the smallest or largest sample.

    Parameters
    ----------
    lo, hi : float
        Range of the log-spaced bins [s], ``0 < lo < hi``.
    ratio : float
        Ratio of a bin's upper to lower edge, > 1.
    """

    def __init__(self, lo: float = 1e-7, hi: float = 100.0, ratio: float = 1.02) -> None:
        if not 0.0 < lo < hi or not ratio > 1.0:
            raise ValueError(f'LogHistogram needs 0 < lo < hi and ratio > 1, got lo={lo}, '
                             f'hi={hi}, ratio={ratio}')
        self._lo = lo
        self._log_ratio = math.log(ratio)
        self._n_log = math.ceil(math.log(hi / lo) / self._log_ratio)
        # [0]: below lo; [1 .. n_log]: log bins; [n_log + 1]: from hi up.
        self._counts = np.zeros(self._n_log + 2, dtype=np.int64)
        edges = lo * np.exp(self._log_ratio * np.arange(self._n_log + 1))
        self._centres = np.concatenate(([lo], np.sqrt(edges[:-1] * edges[1:]), [edges[-1]]))
        self.count = 0
        self.total = 0.0
        self.min = math.inf
        self.max = -math.inf

    def add(self, x: float) -> None:
        """Add one sample ``x`` (finite, >= 0; a negative one counts as 0)."""
        x = float(x)
        if not math.isfinite(x):
            raise ValueError(f'LogHistogram sample must be finite, got {x}')
        x = max(x, 0.0)
        if x < self._lo:
            i = 0
        else:
            i = min(int(math.log(x / self._lo) / self._log_ratio) + 1, self._n_log + 1)
        self._counts[i] += 1
        self.count += 1
        self.total += x
        self.min = min(self.min, x)
        self.max = max(self.max, x)

    @property
    def mean(self) -> float:
        """Mean of the samples (nan when there are none)."""
        return self.total / self.count if self.count else math.nan

    def quantile(self, q: float) -> float:
        """The ``q``-quantile, ``0 <= q <= 1`` (nan when there are no samples)."""
        if not 0.0 <= q <= 1.0:
            raise ValueError(f'quantile q must be in [0, 1], got {q}')
        if not self.count:
            return math.nan
        rank = max(math.ceil(q * self.count), 1)
        if rank == 1 or rank == self.count:   # the extreme samples are known exactly
            return self.min if rank == 1 else self.max
        i = int(np.searchsorted(np.cumsum(self._counts), rank))
        return min(max(float(self._centres[i]), self.min), self.max)
