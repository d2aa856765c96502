"""Magic Formula 6.1 tire: calibration to Table 1, slip, camber, mu, aligning moment, files.

The equations themselves against an independent evaluation: test_tire_reference.py.
"""

import math

import numpy as np
import pytest

from arc_tvc_core.config import ConfigError
from arc_tvc_core.vehicle import load_vehicle
from arc_tvc_plant.core import kernels
from arc_tvc_plant.core import tire as tire_mod
from arc_tvc_plant.core.tire import PACK_ORDER, aligning_moment, load_tire, tire_forces

MU = 0.85


@pytest.fixture(scope='module')
def vehicle():
    return load_vehicle()


@pytest.fixture(scope='module')
def tires():
    return {'front': load_tire(axle='front'), 'rear': load_tire(axle='rear')}


def _fy(tire, fz, alpha=0.0, gamma=0.0, kappa=0.0, mu=MU):
    return tire_forces(tire, fz, kappa, alpha, gamma, mu)[1]


def test_axle_cornering_stiffness_matches_table1_within_3_percent(vehicle, tires):
    fz = vehicle.static_loads()
    h = 1e-5
    for axle, fz_wheel, target in (('front', fz[0], vehicle.C_f), ('rear', fz[2], vehicle.C_r)):
        t = tires[axle]
        c_axle = -2.0 * (_fy(t, fz_wheel, h) - _fy(t, fz_wheel, -h)) / (2.0 * h)
        assert abs(c_axle / target - 1.0) < 0.03, (axle, c_axle, target)


def test_rear_axle_camber_stiffness_matches_table1_with_iso_sign(vehicle, tires):
    fz_rear = vehicle.static_loads()[2]
    h = 1e-5
    t = tires['rear']
    gain = 2.0 * (_fy(t, fz_rear, gamma=h) - _fy(t, fz_rear, gamma=-h)) / (2.0 * h)
    assert math.copysign(1.0, gain) == math.copysign(1.0, vehicle.camber_force_gain)
    assert abs(gain / vehicle.camber_force_gain - 1.0) < 0.05


def test_zero_slip_gives_zero_force(tires):
    for t in tires.values():
        fx, fy = tire_forces(t, np.array([2000.0, 4500.0, 7000.0]), 0.0, 0.0, 0.0, MU)
        np.testing.assert_allclose(fx, 0.0, atol=1e-9)
        np.testing.assert_allclose(fy, 0.0, atol=1e-9)


@pytest.mark.parametrize('fz', [2500.0, 4000.0, 6000.0])
def test_pure_lateral_peak_and_slope_follow_the_coefficients(tires, fz):
    t = tires['front']
    c, s = t.coefficients, t.scaling
    fz0 = c.FNOMIN * s.LFZO
    dfz = (fz - fz0) / fz0
    kya = -c.PKY1 * fz0 * math.sin(c.PKY4 * math.atan(fz / (c.PKY2 * fz0))) * s.LKY
    peak = MU * s.LMUY / abs(c.PDY1) * abs(c.PDY1 + c.PDY2 * dfz) * fz
    alpha = np.radians(np.linspace(0.0, 25.0, 5001))
    fy = _fy(t, fz, alpha)
    assert np.all(fy[1:] < 0.0)  # ISO: positive slip angle, negative side force
    np.testing.assert_allclose(-fy.min(), peak, rtol=1e-4)
    h = 1e-6
    np.testing.assert_allclose(-(_fy(t, fz, h) - _fy(t, fz, -h)) / (2 * h), kya, rtol=1e-5)


@pytest.mark.parametrize('fz', [2500.0, 4000.0, 6000.0])
def test_pure_longitudinal_peak_and_slope_follow_the_coefficients(tires, fz):
    t = tires['rear']
    c, s = t.coefficients, t.scaling
    dfz = (fz - c.FNOMIN) / c.FNOMIN
    kxk = fz * (c.PKX1 + c.PKX2 * dfz) * math.exp(c.PKX3 * dfz) * s.LKX
    peak = MU * s.LMUX / c.PDX1 * (c.PDX1 + c.PDX2 * dfz) * fz
    kappa = np.linspace(-0.6, 0.6, 12001)
    fx, _ = tire_forces(t, fz, kappa, 0.0, 0.0, MU)
    np.testing.assert_allclose(fx.max(), peak, rtol=1e-4)
    np.testing.assert_allclose(-fx.min(), peak, rtol=1e-4)
    h = 1e-7
    slope = (tire_forces(t, fz, h, 0.0, 0.0, MU)[0] - tire_forces(t, fz, -h, 0.0, 0.0, MU)[0]) / (
        2 * h)
    np.testing.assert_allclose(slope, kxk, rtol=1e-5)


@pytest.mark.parametrize('mu', [0.3, 0.5, 0.85, 1.0])
def test_road_mu_is_the_peak_force_ratio_at_the_static_axle_load(vehicle, tires, mu):
    alpha = np.radians(np.linspace(0.0, 30.0, 6001))
    kappa = np.linspace(0.0, 0.6, 6001)
    for axle, fz in (('front', vehicle.static_loads()[0]), ('rear', vehicle.static_loads()[2])):
        t = tires[axle]
        assert -_fy(t, fz, alpha, mu=mu).min() / fz == pytest.approx(mu, rel=1e-3)
        fx_peak = tire_forces(t, fz, kappa, 0.0, 0.0, mu)[0].max()
        assert fx_peak / fz == pytest.approx(mu, rel=1e-3)


def test_combined_slip_reduces_side_force_with_kappa_and_drive_force_with_alpha(tires):
    t = tires['front']
    fz = 4500.0
    kappa = np.linspace(0.0, 0.3, 31)
    for alpha in np.radians([2.0, 5.0, 10.0]):
        fy = np.abs(_fy(t, fz, alpha, kappa=kappa))
        assert np.all(np.diff(fy) < 0.0)
        assert fy[-1] < 0.8 * fy[0]
    alpha = np.radians(np.linspace(0.0, 15.0, 31))
    for kappa in (0.02, 0.05, 0.15):
        fx = tire_forces(t, fz, kappa, alpha, 0.0, MU)[0]
        assert np.all(np.diff(fx) < 0.0)
        assert fx[-1] < 0.8 * fx[0]


def test_camber_thrust_points_toward_the_wheel_lean_and_raises_grip(tires):
    t = tires['rear']
    fz = 3000.0
    gamma = np.radians(np.array([-4.0, -2.0, 0.0, 2.0, 4.0]))
    fy0 = _fy(t, fz, 0.0, gamma)
    assert np.all(np.diff(fy0) < 0.0)  # wheel top toward -y pushes toward -y
    # mu_y(gamma): the mean of the two peaks (the camber thrust shifts them apart) is D_y.
    alpha = np.radians(np.linspace(-25.0, 25.0, 5001))
    c, s = t.coefficients, t.scaling
    dfz = (fz - c.FNOMIN * s.LFZO) / (c.FNOMIN * s.LFZO)
    for g in np.radians([0.0, 4.0]):
        fy = _fy(t, fz, alpha, g)
        d_y = (MU * s.LMUY / abs(c.PDY1) * abs(c.PDY1 + c.PDY2 * dfz)
               * (1 - c.PDY3 * np.sin(g) ** 2) * fz)
        assert (fy.max() - fy.min()) / 2.0 == pytest.approx(d_y, rel=1e-4)


@pytest.mark.parametrize('axle', ['front', 'rear'])
def test_aligning_stiffness_is_the_trail_at_zero_slip_times_the_cornering_stiffness(tires, axle):
    """4.E48: dM_z/dalpha = t(alpha_t = S_Ht) K_ya at zero slip and camber (no residual)."""
    t = tires[axle]
    c, s = t.coefficients, t.scaling
    fz = 3800.0
    fz0 = c.FNOMIN * s.LFZO
    dfz = (fz - fz0) / fz0
    lmuy = MU * s.LMUY / abs(c.PDY1)
    b_t = (c.QBZ1 + c.QBZ2 * dfz + c.QBZ3 * dfz ** 2) * s.LKY / lmuy
    s_ht = c.QHZ1 + c.QHZ2 * dfz
    e_t = (c.QEZ1 + c.QEZ2 * dfz) * (1 + c.QEZ4 * 2 / math.pi * math.atan(b_t * c.QCZ1 * s_ht))
    x = b_t * s_ht
    trail = (fz * c.UNLOADED_RADIUS / fz0 * (c.QDZ1 + c.QDZ2 * dfz) * s.LTR
             * math.cos(c.QCZ1 * math.atan(x - e_t * (x - math.atan(x)))))
    h = 1e-6
    k_ya = -(_fy(t, fz, h) - _fy(t, fz, -h)) / (2 * h)
    c_ma = (aligning_moment(t, fz, 0.0, h, 0.0, MU) - aligning_moment(t, fz, 0.0, -h, 0.0, MU)) \
        / (2 * h)
    assert c_ma == pytest.approx(trail * k_ya, rel=1e-6)
    assert 0.015 < trail < 0.05   # m: a passenger-car pneumatic trail


def test_camber_torque_at_zero_slip_follows_qdz8(tires):
    t = tires['rear']
    c, s = t.coefficients, t.scaling
    fz = 3000.0
    dfz = (fz - c.FNOMIN) / c.FNOMIN
    expected = fz * c.UNLOADED_RADIUS * (c.QDZ8 + c.QDZ9 * dfz) * s.LKZC * MU * s.LMUY \
        / abs(c.PDY1)
    h = 1e-6
    slope = (aligning_moment(t, fz, 0.0, 0.0, h, MU) - aligning_moment(t, fz, 0.0, 0.0, -h, MU)) \
        / (2 * h)
    assert slope == pytest.approx(expected, rel=1e-6)
    assert slope < 0.0   # ISO: the wheel top toward -y turns the wheel toward -y


def test_aligning_moment_peaks_early_and_collapses_before_the_side_force_saturates(tires):
    t = tires['front']
    fz = 4500.0
    alpha = np.radians(np.linspace(0.0, 15.0, 1501))
    mz = aligning_moment(t, fz, 0.0, alpha, 0.0, MU)
    fy = -_fy(t, fz, alpha)
    assert np.all(mz[1:] > -0.2 * mz.max())
    alpha_mz, alpha_fy = alpha[mz.argmax()], alpha[fy.argmax()]
    assert math.radians(1.5) < alpha_mz < 0.6 * alpha_fy
    assert mz[-1] < 0.3 * mz.max()
    # Driving or braking slip lowers the moment at a given slip angle (alpha_eq grows).
    m0 = aligning_moment(t, fz, 0.0, math.radians(3.0), 0.0, MU)
    for kappa in (-0.1, 0.1):
        assert abs(aligning_moment(t, fz, kappa, math.radians(3.0), 0.0, MU)) < 0.5 * m0


def test_zero_slip_gives_no_aligning_moment_without_camber(tires):
    for t in tires.values():
        np.testing.assert_allclose(aligning_moment(t, np.array([2000.0, 4500.0, 7000.0]), 0.0,
                                                   0.0, 0.0, MU), 0.0, atol=1e-12)


def test_no_force_without_load(tires):
    fx, fy = tire_forces(tires['front'], np.array([0.0, -10.0]), 0.1, 0.1, 0.0, MU)
    np.testing.assert_array_equal(fx, 0.0)
    np.testing.assert_array_equal(fy, 0.0)


def test_tire_forces_broadcasts_and_keeps_shape(tires):
    fz = np.full((3, 4), 4000.0)
    fx, fy = tire_forces(tires['front'], fz, 0.05, np.radians(3.0), 0.0, np.array([0.5] * 4))
    assert fx.shape == fy.shape == (3, 4)
    assert np.all(fx > 0.0) and np.all(fy < 0.0)


def test_pack_order_matches_kernel_indices():
    for i, name in enumerate(PACK_ORDER):
        assert getattr(kernels, f'_K_{name}') == i


def test_load_tire_requires_an_axle_and_rejects_unknown_keys(tmp_path):
    with pytest.raises(TypeError):
        load_tire()  # the calibration differs per axle: no silent default
    with pytest.raises(ValueError, match='axle'):
        load_tire(axle='middle')
    text = tire_mod.default_tire_file().read_text().replace('  LKYC: 1.2011', '  LKYX: 1.2011')
    bad = tmp_path / 'tire.yaml'
    bad.write_text(text)
    with pytest.raises(ConfigError, match='scaling_rear.LKYX'):
        load_tire(bad, axle='rear')
