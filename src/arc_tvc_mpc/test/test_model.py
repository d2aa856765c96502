"""Model, discretization and condensed prediction of the MPC (eqs. 14-21)."""

import numpy as np
from scipy.integrate import quad_vec
from scipy.linalg import expm

from arc_tvc_mpc.core import model
from arc_tvc_mpc.core.model import (
    blocking_matrix,
    continuous_model,
    discretize,
    state_prediction,
)
from arc_tvc_tools.oracles import augment, prediction_matrices


def test_continuous_model_is_eq17_with_signed_camber_gain(vehicle):
    u = 25.0
    m, Iz, a, b = vehicle.m, vehicle.I_z, vehicle.a, vehicle.b
    Cf, Cr, Cg = vehicle.C_f, vehicle.C_r, vehicle.C_gamma
    A, B, E = continuous_model(vehicle, u)
    A17 = np.array([[0, u, u, 0], [0, 0, 0, 1],
                    [0, 0, -(Cf + Cr) / (m * u), -(a * Cf - b * Cr) / (m * u ** 2) - 1],
                    [0, 0, -(a * Cf - b * Cr) / Iz, -(a ** 2 * Cf + b ** 2 * Cr) / (Iz * u)]])
    # Eq. 17 with C_gamma -> -C_gamma (ISO axes): positive gamma_r pushes the rear to -y.
    B17 = np.array([[0, 0, 0], [0, 0, 0], [Cf / (m * u), -Cg / (m * u), 0],
                    [a * Cf / Iz, b * Cg / Iz, 1 / Iz]])
    np.testing.assert_allclose(A, A17, rtol=1e-14)
    np.testing.assert_allclose(B, B17, rtol=1e-14)
    np.testing.assert_allclose(E, [0, -u, 0, 0])
    assert B[2, 1] < 0.0 and B[3, 1] > 0.0


def test_discretization_matches_expm_and_integral_on_random_speeds(vehicle):
    rng = np.random.default_rng(4)
    Ts = 0.02
    for u in rng.uniform(3.0, 45.0, size=5):
        A, B, _ = continuous_model(vehicle, u)
        A_d, B_d = discretize(A, B, Ts)
        np.testing.assert_allclose(A_d, expm(A * Ts), rtol=1e-12, atol=1e-14)
        integral, _ = quad_vec(lambda t, A=A: expm(A * t), 0.0, Ts, epsabs=1e-15, epsrel=1e-13)
        np.testing.assert_allclose(B_d, integral @ B, rtol=1e-9, atol=1e-14)


def test_numpy_expm_matches_scipy_from_small_to_large_norms():
    rng = np.random.default_rng(3)
    for scale in (1e-4, 0.1, 1.0, 10.0, 50.0):      # 50: norm ~100, seven squarings
        for _ in range(10):
            X = rng.normal(scale=scale / 3.0, size=(8, 8))
            ref = expm(X)
            np.testing.assert_allclose(model.expm(X), ref, rtol=0, atol=1e-12 * np.abs(ref).max())


def test_condensed_prediction_matches_rolling_the_model_forward(vehicle):
    rng = np.random.default_rng(7)
    Np, nu, blocks = 30, 3, (1, 2, 3, 4)
    A, B, E = continuous_model(vehicle, 30.0)
    A_d, BE_d = discretize(A, np.column_stack([B, E]), 0.02)
    A_aug, B_aug = augment(A_d, BE_d[:, :3])
    E_aug = np.concatenate([BE_d[:, 3], np.zeros(nu)])
    T = blocking_matrix(blocks, Np, nu)
    S_x, S_u, S_d = prediction_matrices(A_aug, B_aug, E_aug, Np, T)
    xi0 = rng.normal(size=7)
    z = rng.normal(size=len(blocks) * nu)
    kappa = rng.normal(scale=0.01, size=Np)
    du = (T @ z).reshape(Np, nu)
    xi = xi0.copy()
    x, u_prev = xi0[:4].copy(), xi0[4:].copy()
    rolled, rolled_plain = [], []
    for i in range(Np):
        xi = A_aug @ xi + B_aug @ du[i] + E_aug * kappa[i]
        u_now = u_prev + du[i]
        x = A_d @ x + BE_d[:, :3] @ u_now + BE_d[:, 3] * kappa[i]
        u_prev = u_now
        rolled.append(xi)
        rolled_plain.append(np.concatenate([x, u_now]))
    pred = S_x @ xi0 + S_u @ z + S_d @ kappa
    np.testing.assert_allclose(pred, np.concatenate(rolled), rtol=1e-10, atol=1e-10)
    np.testing.assert_allclose(pred, np.concatenate(rolled_plain), rtol=1e-10, atol=1e-10)
    # Blocking: Delta u is constant inside a block and zero after Nc = 10 steps.
    np.testing.assert_array_equal(du[1], du[2])
    np.testing.assert_array_equal(du[10:], 0.0)


def test_structured_state_prediction_equals_the_step_by_step_condensing(vehicle):
    Np, nu, blocks = 40, 3, (1, 2, 3, 5, 9)
    A, B, E = continuous_model(vehicle, 27.0)
    A_d, BE_d = discretize(A, np.column_stack([B, E]), 0.02)
    A_aug, B_aug = augment(A_d, BE_d[:, :3])
    E_aug = np.concatenate([BE_d[:, 3], np.zeros(nu)])
    S_x, S_u, S_d = prediction_matrices(A_aug, B_aug, E_aug, Np, blocking_matrix(blocks, Np, nu))
    s_x, s_u, h = state_prediction(A_d, BE_d[:, :3], BE_d[:, 3], Np, blocks)
    na = 4 + nu
    # prediction_matrices rows are step-major [xi(k+1), xi(k+2), ...]; the states are 0..3.
    np.testing.assert_allclose(s_x, S_x.reshape(Np, na, na)[:, :4].transpose(1, 0, 2),
                               rtol=1e-12, atol=1e-12 * np.abs(S_x).max())
    np.testing.assert_allclose(s_u, S_u.reshape(Np, na, -1)[:, :4].transpose(1, 0, 2),
                               rtol=1e-12, atol=1e-12 * np.abs(S_u).max())
    # The curvature column of step t at step i is h[:, i-1-t] (Toeplitz), zero for t >= i.
    S_d4 = S_d.reshape(Np, na, Np)[:, :4]
    i, t = np.tril_indices(Np)
    np.testing.assert_allclose(S_d4[i, :, t], h[:, i - t].T, rtol=1e-12, atol=1e-15)
    np.testing.assert_array_equal(S_d4[np.triu_indices(Np, 1)[0], :, np.triu_indices(Np, 1)[1]],
                                  0.0)
