"""Reference paths: the DLC of eqs. 30-31 and polyline projection."""

import math

import numpy as np
import pytest

from arc_tvc_core.path import ReferencePath, dlc_lateral, dlc_path


def test_dlc_follows_eq31_position_and_eq30_heading():
    path = dlc_path()
    s = np.linspace(5.0, 240.0, 400) + 50.0   # path starts at X = -50
    prev = path.preview(s)
    Y, psi = dlc_lateral(prev.x)
    np.testing.assert_allclose(prev.y, Y, atol=1e-4)   # chord error of 0.1 m sampling
    np.testing.assert_allclose(prev.psi, psi, atol=2e-4)
    # Lane offset dy1 = 3.57 m between the changes (tanh plateau), back to 0 after.
    assert 3.5 < dlc_lateral(np.array([101.0]))[0][0] < 3.57
    assert abs(dlc_lateral(np.array([200.0]))[0][0]) < 1e-3


def test_dlc_curvature_matches_analytic_second_derivative():
    path = dlc_path()
    X = np.linspace(60.0, 160.0, 300)
    h = 1e-3
    Y0, _ = dlc_lateral(X)
    Yp, _ = dlc_lateral(X + h)
    Ym, _ = dlc_lateral(X - h)
    d1 = (Yp - Ym) / (2 * h)
    d2 = (Yp - 2 * Y0 + Ym) / h ** 2
    kappa = d2 / (1 + d1 ** 2) ** 1.5
    proj_s = [path.project(x, y, 0.0).s for x, y in zip(X, Y0)]
    np.testing.assert_allclose(path.preview(np.array(proj_s)).kappa, kappa, atol=2e-4)


def test_dlc_covers_a_140_kmh_run_of_8_s_plus_preview():
    path = dlc_path()
    assert path.length >= 50.0 + 140 / 3.6 * 8.0 + 140 / 3.6 * 1.0


def test_projection_signs_left_positive_and_heading_error():
    path = ReferencePath(np.linspace(0.0, 100.0, 101), np.zeros(101))
    p = path.project(40.3, 0.5, 0.1)
    assert p.s == pytest.approx(40.3)
    assert p.e_y == pytest.approx(0.5)
    assert p.e_psi == pytest.approx(0.1)
    assert path.project(40.3, -0.5, -0.1).e_y == pytest.approx(-0.5)


def test_circle_curvature_and_projection():
    R = 50.0
    th = np.linspace(0.0, math.pi, 2000)
    path = ReferencePath(R * np.sin(th), R * (1 - np.cos(th)))    # left turn from the origin
    prev = path.preview(np.linspace(5.0, 150.0, 50))
    np.testing.assert_allclose(prev.kappa, 1.0 / R, rtol=1e-4)
    # A point inside the circle is left of a left-turning path.
    p = path.project(0.98 * R * math.sin(1.0), R - 0.98 * R * math.cos(1.0), 1.0 + 0.05)
    assert p.s == pytest.approx(R * 1.0, abs=0.05)
    assert p.e_y == pytest.approx(0.02 * R, rel=1e-2)
    assert p.e_psi == pytest.approx(0.05, abs=1e-3)


def test_projection_with_hint_agrees_with_global_search():
    rng = np.random.default_rng(3)
    path = dlc_path()
    hint = None
    for x in np.linspace(-20.0, 300.0, 200):
        y = float(dlc_lateral(np.array([x]))[0][0]) + rng.normal(scale=0.5)
        local = path.project(x, y, 0.0, hint)
        glob = path.project(x, y, 0.0)
        assert local.s == pytest.approx(glob.s, abs=1e-9)
        assert local.e_y == pytest.approx(glob.e_y, abs=1e-9)
        hint = local.index


def test_path_extends_straight_beyond_its_ends():
    path = ReferencePath(np.array([0.0, 10.0, 20.0]), np.zeros(3), np.array([5.0, 6.0, 7.0]))
    p = path.project(25.0, 1.0, 0.0)
    assert p.s == pytest.approx(25.0)
    assert p.e_y == pytest.approx(1.0)
    prev = path.preview(np.array([-5.0, 10.0, 30.0]))
    np.testing.assert_allclose(prev.x, [-5.0, 10.0, 30.0])
    np.testing.assert_allclose(prev.speed, [5.0, 6.0, 7.0])


def test_bad_polylines_are_rejected():
    with pytest.raises(ValueError, match='distinct'):
        ReferencePath(np.array([0.0, 0.0, 1.0]), np.zeros(3))
    with pytest.raises(ValueError, match='speed'):
        ReferencePath(np.array([0.0, 1.0]), np.zeros(2), np.array([1.0, -1.0]))


def test_vectorized_lateral_errors_equal_the_projection_of_each_point():
    path = dlc_path(speed=38.9)
    rng = np.random.default_rng(0)
    x = rng.uniform(-60.0, 430.0, 3000)
    ref = path.preview(path.s)
    y = np.interp(x, ref.x, ref.y) + rng.normal(0.0, 1.0, x.size)
    proj = [path.project(a, b, 0.0) for a, b in zip(x, y)]
    # Hints up to 1.5 m off (some land on the searched range's edge: the full search then).
    hint = np.clip(np.array([p.index for p in proj]) + rng.integers(-15, 16, x.size), 0, None)
    e_y, index = path.lateral_errors(np.stack([x, x]), np.stack([y, y]), hint, halfwidth=10)
    np.testing.assert_array_equal(e_y[0], [p.e_y for p in proj])
    np.testing.assert_array_equal(index[1], [p.index for p in proj])
