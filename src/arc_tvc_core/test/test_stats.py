import math

import numpy as np
import pytest

from arc_tvc_core.stats import LogHistogram


@pytest.fixture
def samples():
    # Compute-time-like: around 0.2 ms with a heavy tail, plus a few stalls.
    rng = np.random.default_rng(7)
    x = rng.lognormal(mean=np.log(2e-4), sigma=0.6, size=20_000)
    x[rng.integers(0, x.size, 40)] = rng.uniform(0.01, 0.1, 40)
    return x


def test_quantiles_are_within_the_bin_resolution_of_the_exact_sample_quantiles(samples):
    hist = LogHistogram(ratio=1.02)
    for x in samples:
        hist.add(x)
    for q in (0.0, 0.01, 0.5, 0.9, 0.99, 0.999, 1.0):
        exact = np.quantile(samples, q, method='inverted_cdf')
        np.testing.assert_allclose(hist.quantile(q), exact, rtol=math.sqrt(1.02) - 1)


def test_count_mean_min_and_max_are_exact(samples):
    hist = LogHistogram()
    for x in samples:
        hist.add(x)
    assert hist.count == samples.size
    np.testing.assert_allclose(hist.mean, samples.mean(), rtol=1e-12)
    assert hist.min == samples.min() and hist.max == samples.max()
    assert hist.quantile(1.0) == samples.max() and hist.quantile(0.0) == samples.min()


def test_samples_outside_the_bins_are_counted_and_quantiles_stay_in_the_observed_range():
    hist = LogHistogram(lo=1e-3, hi=1.0)
    for x in (0.0, 1e-5, 5.0, 7.0):
        hist.add(x)
    assert hist.count == 4
    assert hist.quantile(0.25) == 0.0   # the underflow bin, clipped to the minimum
    assert hist.quantile(1.0) == 7.0
    assert 1.0 <= hist.quantile(0.75) <= 7.0


def test_empty_histogram_reports_nan_and_bad_input_is_refused():
    hist = LogHistogram()
    assert math.isnan(hist.quantile(0.5)) and math.isnan(hist.mean)
    with pytest.raises(ValueError, match='finite'):
        hist.add(float('nan'))
    with pytest.raises(ValueError, match='q must be in'):
        hist.quantile(1.5)
    with pytest.raises(ValueError, match='lo < hi'):
        LogHistogram(lo=1.0, hi=0.5)
