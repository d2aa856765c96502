"""The point-mass tracking bound against cases with known answers."""

import numpy as np
import pytest

from arc_tvc_sim.core.bounds import tracking_bound


def test_bound_is_zero_when_the_path_needs_less_than_the_limit():
    # At 60 km/h the DLC needs about 0.48 g (docs/tuning.md): a 1 g point mass follows it.
    rms, err_max = tracking_bound(60.0, 1.0)
    assert rms < 1e-3 and err_max < 1e-3


def test_bound_of_a_step_equals_the_analytic_parabola_start():
    # y_ref = 1 from x = 0 on, point mass straight at y = 0: the best RMS over a window far away
    # is zero, and over the window from 0 it is positive.
    def step(x):
        return np.ones_like(x), np.zeros_like(x)

    far, _ = tracking_bound(36.0, 0.5, window=(200.0, 250.0), y_ref=step)
    near, near_max = tracking_bound(36.0, 0.5, window=(0.0, 50.0), y_ref=step)
    assert far < 1e-4
    # The error at x = 0 is the whole step whatever the limit.
    np.testing.assert_allclose(near_max, 1.0, atol=1e-6)
    assert near > 0.1


def test_bound_falls_as_the_usable_acceleration_rises():
    values = [tracking_bound(140.0, a)[0] for a in (0.6, 0.735, 0.85, 1.0)]
    assert all(a > b for a, b in zip(values, values[1:]))


def test_bound_rejects_a_nonpositive_limit():
    with pytest.raises(ValueError, match='a_max_g'):
        tracking_bound(140.0, 0.0)
