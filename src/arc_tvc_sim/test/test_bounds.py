"""Point-mass bounds (tracking error, course speed) and the path speed limit: known answers."""

import numpy as np
import pytest

from arc_tvc_core.path import dlc_lateral
from arc_tvc_core.vehicle import G
from arc_tvc_sim.core.bounds import (
    course_margin,
    course_speed_bound,
    path_speed_limit,
    tracking_bound,
)
from arc_tvc_sim.core.iso3888 import Footprint, sections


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


def test_the_path_speed_limit_is_the_friction_speed_of_the_sharpest_curve_of_eqs_30_31():
    # Independent curvature: y'' / (1 + y'^2)^1.5 of the DLC's lateral position, on a fine grid.
    x = np.arange(0.0, 250.0, 0.01)
    y, _ = dlc_lateral(x)
    dy, ddy = np.gradient(y, x), np.gradient(np.gradient(y, x), x)
    kappa = np.max(np.abs(ddy) / (1.0 + dy ** 2) ** 1.5)
    for mu in (0.3, 0.85):
        expected = np.sqrt(mu * G / kappa) * 3.6
        assert path_speed_limit(mu) == pytest.approx(expected, rel=5e-3)


def test_the_course_bound_scales_with_the_square_root_of_the_friction():
    # The point mass's constraint is mu g / u^2: four times the friction, twice the speed.
    low, high = course_speed_bound(0.2), course_speed_bound(0.8)
    assert high == pytest.approx(2.0 * low, abs=0.3)


def test_the_course_margin_changes_sign_at_the_bound():
    v = course_speed_bound(0.85)
    assert course_margin(v - 0.5, 0.85) > 0.0 > course_margin(v + 0.5, 0.85)
    # At a walking pace the whole lane is free: the margin is that of the narrowest lane.
    lanes = [(lane - Footprint().width) / 2.0 for *_, lane in sections(Footprint().width)]
    assert course_margin(10.0, 0.85) == pytest.approx(min(lanes), abs=1e-6)
