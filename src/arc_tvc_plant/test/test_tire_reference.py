"""The MF 6.1 kernel against an independent evaluation of the same equations.

``_reference`` below is written from the equations of Pacejka & Besselink (2012), sec. 4.3.2
(4.E1-4.E78 without turn slip, pressure and speed-dependent friction), vectorized in numpy and
structured apart from ``kernels.mf61_forces``: it takes the slip angle itself (alpha* = tan),
cos(alpha) directly, and the dictionaries of the tire's coefficients. It is evaluated on random
points over the whole input range (loads, combined slip of both signs, camber, friction) for
the shipped calibration and for the raw Table A3.1 set (every scaling factor 1, so that the
shifts, the residual moment and the SSZ1 arm are exercised too), with A_mu = 1 and 10.
"""

import dataclasses

import numpy as np
import pytest

from arc_tvc_plant.core.tire import aligning_moment, load_tire, tire_forces

N_POINTS = 40_000


def _sgn(x):
    return np.where(x >= 0.0, 1.0, -1.0)


def _reference(c, s, a_mu, fz, kappa, alpha, gamma, mu):
    """F_x, F_y [N] and M_z [N*m] (ISO, forward running) from the book's equations."""
    fz0 = c['FNOMIN'] * s['LFZO']                                  # 4.E1
    dfz = (fz - fz0) / fz0                                         # 4.E2a
    a_s, g_s = np.tan(alpha), np.sin(gamma)                        # 4.E3, 4.E4
    lmux, lmuy = mu * s['LMUX'] / c['PDX1'], mu * s['LMUY'] / abs(c['PDY1'])
    lmux_p, lmuy_p = (a_mu * lm / (1.0 + (a_mu - 1.0) * lm) for lm in (lmux, lmuy))   # 4.E8

    # F_x0 (4.E9-4.E18)
    k_x = kappa + (c['PHX1'] + c['PHX2'] * dfz) * s['LHX']
    C_x = c['PCX1'] * s['LCX']
    D_x = (c['PDX1'] + c['PDX2'] * dfz) * lmux * fz
    E_x = np.minimum((c['PEX1'] + c['PEX2'] * dfz + c['PEX3'] * dfz ** 2)
                     * (1.0 - c['PEX4'] * _sgn(k_x)) * s['LEX'], 1.0)
    K_xk = fz * (c['PKX1'] + c['PKX2'] * dfz) * np.exp(c['PKX3'] * dfz) * s['LKX']
    B_x = K_xk / (C_x * D_x)
    S_Vx = fz * (c['PVX1'] + c['PVX2'] * dfz) * s['LVX'] * lmux_p
    F_x0 = D_x * np.sin(C_x * np.arctan(B_x * k_x - E_x * (B_x * k_x - np.arctan(B_x * k_x)))) \
        + S_Vx

    def pure_lateral(g):
        """F_y0 (4.E19-4.E30) at gamma* = g, with its K_ya, S_Hy, S_Vy, B_y, C_y, mu_y."""
        K_ya = (c['PKY1'] * fz0 * np.sin(c['PKY4'] * np.arctan(
            fz / ((c['PKY2'] + c['PKY5'] * g ** 2) * fz0))) * (1.0 - c['PKY3'] * np.abs(g))
            * s['LKY'])
        S_Vyg = fz * (c['PVY3'] + c['PVY4'] * dfz) * g * s['LKYC'] * lmuy_p
        K_yg0 = fz * (c['PKY6'] + c['PKY7'] * dfz) * s['LKYC']
        S_Hy = (c['PHY1'] + c['PHY2'] * dfz) * s['LHY'] + (K_yg0 * g - S_Vyg) / K_ya
        S_Vy = fz * (c['PVY1'] + c['PVY2'] * dfz) * s['LVY'] * lmuy_p + S_Vyg
        a_y = a_s + S_Hy
        C_y = c['PCY1'] * s['LCY']
        mu_y = (c['PDY1'] + c['PDY2'] * dfz) * (1.0 - c['PDY3'] * g ** 2) * lmuy
        D_y = mu_y * fz
        E_y = np.minimum((c['PEY1'] + c['PEY2'] * dfz)
                         * (1.0 - (c['PEY3'] + c['PEY4'] * g) * _sgn(a_y)) * s['LEY'], 1.0)
        B_y = K_ya / (C_y * D_y)
        x = B_y * a_y
        F_y0 = D_y * np.sin(C_y * np.arctan(x - E_y * (x - np.arctan(x)))) + S_Vy
        return F_y0, K_ya, S_Hy, S_Vy, B_y, C_y, mu_y

    F_y0, K_ya, S_Hy, S_Vy, B_y, C_y, mu_y = pure_lateral(g_s)

    # Combined slip forces (4.E50-4.E67)
    B_xa = (c['RBX1'] + c['RBX3'] * g_s ** 2) * np.cos(np.arctan(c['RBX2'] * kappa)) * s['LXAL']
    G_xa = (np.cos(c['RCX1'] * np.arctan(B_xa * (a_s + c['RHX1'])))
            / np.cos(c['RCX1'] * np.arctan(B_xa * c['RHX1'])))
    F_x = G_xa * F_x0
    B_yk = ((c['RBY1'] + c['RBY4'] * g_s ** 2) * np.cos(np.arctan(c['RBY2'] * (a_s - c['RBY3'])))
            * s['LYKA'])
    G_yk = (np.cos(c['RCY1'] * np.arctan(B_yk * (kappa + c['RHY1'])))
            / np.cos(c['RCY1'] * np.arctan(B_yk * c['RHY1'])))
    D_Vyk = mu_y * fz * (c['RVY1'] + c['RVY2'] * dfz + c['RVY3'] * g_s) \
        * np.cos(np.arctan(c['RVY4'] * a_s))
    S_Vyk = D_Vyk * np.sin(c['RVY5'] * np.arctan(c['RVY6'] * kappa)) * s['LVYKA']
    F_y = G_yk * F_y0 + S_Vyk

    # Aligning moment, pure slip parameters (4.E34-4.E47), cos'(alpha) = cos(alpha)
    R_0 = c['UNLOADED_RADIUS']
    alpha_t = a_s + c['QHZ1'] + c['QHZ2'] * dfz + (c['QHZ3'] + c['QHZ4'] * dfz) * g_s
    alpha_r = a_s + S_Hy + S_Vy / K_ya
    B_t = ((c['QBZ1'] + c['QBZ2'] * dfz + c['QBZ3'] * dfz ** 2)
           * (1.0 + c['QBZ5'] * np.abs(g_s) + c['QBZ6'] * g_s ** 2) * s['LKY'] / lmuy)
    C_t = c['QCZ1']
    D_t = (fz * (R_0 / fz0) * (c['QDZ1'] + c['QDZ2'] * dfz) * s['LTR']
           * (1.0 + c['QDZ3'] * np.abs(g_s) + c['QDZ4'] * g_s ** 2))
    E_t = np.minimum((c['QEZ1'] + c['QEZ2'] * dfz + c['QEZ3'] * dfz ** 2)
                     * (1.0 + (c['QEZ4'] + c['QEZ5'] * g_s) * (2.0 / np.pi)
                        * np.arctan(B_t * C_t * alpha_t)), 1.0)
    B_r = c['QBZ9'] * s['LKY'] / lmuy + c['QBZ10'] * B_y * C_y
    D_r = (fz * R_0 * ((c['QDZ6'] + c['QDZ7'] * dfz) * s['LRES']
                       + ((c['QDZ8'] + c['QDZ9'] * dfz) + (c['QDZ10'] + c['QDZ11'] * dfz)
                          * np.abs(g_s)) * g_s * s['LKZC']) * lmuy * np.cos(alpha))
    # Combined slip (4.E71-4.E78)
    ratio = (K_xk / K_ya) ** 2 * kappa ** 2
    alpha_t_eq = np.sqrt(alpha_t ** 2 + ratio) * _sgn(alpha_t)
    alpha_r_eq = np.sqrt(alpha_r ** 2 + ratio) * _sgn(alpha_r)
    b = B_t * alpha_t_eq
    t = D_t * np.cos(C_t * np.arctan(b - E_t * (b - np.arctan(b)))) * np.cos(alpha)
    M_zr = D_r * np.cos(np.arctan(B_r * alpha_r_eq))
    F_y_prime = G_yk * pure_lateral(0.0)[0]
    s_arm = R_0 * (c['SSZ1'] + c['SSZ2'] * F_y / fz0 + (c['SSZ3'] + c['SSZ4'] * dfz) * g_s) \
        * s['LS']
    M_z = -t * F_y_prime + M_zr + s_arm * F_x
    return F_x, F_y, M_z


def _table_a31(tire, a_mu):
    """``tire`` with the raw Table A3.1 set: every scaling factor 1, SSZ1 as published."""
    scaling = type(tire.scaling)()
    coefficients = dataclasses.replace(tire.coefficients, SSZ1=0.043)
    return dataclasses.replace(tire, coefficients=coefficients, scaling=scaling, A_mu=a_mu)


def _points(seed):
    rng = np.random.default_rng(seed)
    n = N_POINTS
    fz = rng.uniform(200.0, 8000.0, n)
    # Half the points at small slip (where the trail and the shifts matter), half anywhere.
    kappa = np.where(rng.random(n) < 0.5, rng.uniform(-0.05, 0.05, n), rng.uniform(-1.0, 1.0, n))
    alpha = np.where(rng.random(n) < 0.5, rng.uniform(-0.05, 0.05, n),
                     rng.uniform(-0.5, 0.5, n))
    gamma = rng.uniform(-0.14, 0.14, n)
    mu = rng.uniform(0.2, 1.2, n)
    return fz, kappa, alpha, gamma, mu


VARIANTS = ('shipped', 'table_a31_amu1', 'table_a31_amu10')


@pytest.mark.parametrize('variant', VARIANTS)
@pytest.mark.parametrize('axle', ['front', 'rear'])
def test_forces_and_aligning_moment_equal_an_independent_evaluation(axle, variant):
    tire = load_tire(axle=axle)
    if variant != 'shipped':
        tire = _table_a31(tire, 1.0 if variant.endswith('amu1') else 10.0)
    points = _points(seed=10 * ('front', 'rear').index(axle) + VARIANTS.index(variant))
    fx, fy = tire_forces(tire, *points)
    mz = aligning_moment(tire, *points)
    ref = _reference(dataclasses.asdict(tire.coefficients), dataclasses.asdict(tire.scaling),
                     tire.A_mu, *points)
    fz = points[0]
    # To rounding: relative to the load (forces) and to load x radius (moment).
    np.testing.assert_allclose(fx, ref[0], rtol=0.0, atol=1e-11 * fz.max())
    np.testing.assert_allclose(fy, ref[1], rtol=0.0, atol=1e-11 * fz.max())
    np.testing.assert_allclose(mz, ref[2], rtol=0.0, atol=1e-11 * fz.max() * 0.313)
    # The moment is not trivially small on these points (a test that could not fail).
    assert np.percentile(np.abs(mz), 90) > 10.0


def test_aligning_moment_is_zero_without_load():
    tire = load_tire(axle='front')
    np.testing.assert_array_equal(aligning_moment(tire, [0.0, -5.0], 0.1, 0.1, 0.05, 0.85), 0.0)
