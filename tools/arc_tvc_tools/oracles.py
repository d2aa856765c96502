"""Test oracles of the MPC: the textbook forms its fast code is checked against.

The augmented model of eqs. 18-20 and the condensed prediction of eq. 21 built step by step,
as a textbook writes them; ``arc_tvc_mpc.core.model.state_prediction`` computes the same from
the structure of the augmented model, and the tests hold the two against each other.
"""

from __future__ import annotations

import numpy as np


def augment(A_d: np.ndarray, B_d: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Delta-u augmented model of eqs. 18-20, ``xi = [x, u_prev]``.

    Parameters
    ----------
    A_d : ndarray, shape (n, n)
        Discrete state matrix.
    B_d : ndarray, shape (n, k)
        Discrete input matrix.

    Returns
    -------
    A_aug : ndarray, shape (n + k, n + k)
        ``[[A_d, B_d], [0, I]]``.
    B_aug : ndarray, shape (n + k, k)
        ``[[B_d], [I]]``.
    """
    n, k = B_d.shape
    A_aug = np.zeros((n + k, n + k))
    A_aug[:n, :n] = A_d
    A_aug[:n, n:] = B_d
    A_aug[n:, n:] = np.eye(k)
    B_aug = np.vstack([B_d, np.eye(k)])
    return A_aug, B_aug


def prediction_matrices(A_aug: np.ndarray, B_aug: np.ndarray, E_aug: np.ndarray, Np: int,
                        T: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Condensed prediction of eq. 21 with move blocking and a previewed disturbance.

    ``Xi = S_x xi(k) + S_u z + S_d kappa`` where ``Xi`` stacks ``xi(k+1) ... xi(k+Np)`` and
    ``kappa[i]`` is held over step ``k+i -> k+i+1``.

    Parameters
    ----------
    A_aug : ndarray, shape (na, na)
        Augmented state matrix.
    B_aug : ndarray, shape (na, nu)
        Augmented matrix of the input increments.
    E_aug : ndarray, shape (na,)
        Disturbance column of the augmented model.
    Np : int
        Prediction horizon [steps].
    T : ndarray, shape (Np * nu, nz)
        Blocking matrix from :func:`blocking_matrix`.

    Returns
    -------
    S_x : ndarray, shape (Np * na, na)
    S_u : ndarray, shape (Np * na, nz)
    S_d : ndarray, shape (Np * na, Np)
    """
    na, nu = B_aug.shape
    nz = T.shape[1]
    S_x = np.empty((Np * na, na))
    S_u = np.empty((Np * na, nz))
    S_d = np.zeros((Np * na, Np))
    Phi = np.eye(na)
    Gu = np.zeros((na, nz))
    Gd = np.zeros((na, Np))
    for i in range(Np):
        Phi = A_aug @ Phi
        Gu = A_aug @ Gu + B_aug @ T[i * nu:(i + 1) * nu]
        Gd = A_aug @ Gd
        Gd[:, i] += E_aug
        S_x[i * na:(i + 1) * na] = Phi
        S_u[i * na:(i + 1) * na] = Gu
        S_d[i * na:(i + 1) * na] = Gd
    return S_x, S_u, S_d
