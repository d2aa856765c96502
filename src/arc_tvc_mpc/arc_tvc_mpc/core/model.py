"""Path-frame single-track model of the MPC (paper eqs. 14-21).

States ``x = [e_y, e_psi, beta, r]`` (lateral error [m], heading error [rad], sideslip [rad],
yaw rate [rad/s]); inputs ``U = [delta_f, gamma_r, delta_mz]`` ([rad], [rad], [N*m]); the path
curvature ``kappa`` [1/m] enters as a known disturbance. ISO 8855 axes throughout.

    e_y'   = u e_psi + u beta
    e_psi' = r - u kappa
    beta'  = eq. 14,   r' = eq. 15

with the paper's ``C_gamma`` replaced by the signed ISO gain ``vehicle.camber_force_gain``
(= -C_gamma). For ``kappa = 0`` this is exactly the A, B of eq. 17.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from arc_tvc_core.vehicle import VehicleParams

NX = 4
"""Number of model states [e_y, e_psi, beta, r]."""


def continuous_model(vehicle: VehicleParams, u: float) -> tuple[np.ndarray, np.ndarray,
                                                                  np.ndarray]:
    """Continuous-time matrices of eqs. 14-17 in path coordinates.

    Parameters
    ----------
    vehicle : VehicleParams
        Mass, geometry and axle stiffnesses (Table 1).
    u : float
        Longitudinal speed [m/s], > 0.

    Returns
    -------
    A : ndarray, shape (4, 4)
    B : ndarray, shape (4, 3)
        Columns delta_f [rad], gamma_r [rad], delta_mz [N*m].
    E : ndarray, shape (4,)
        Column of the path curvature kappa [1/m].
    """
    m, Iz, a, b = vehicle.m, vehicle.I_z, vehicle.a, vehicle.b
    Cf, Cr, Cg = vehicle.C_f, vehicle.C_r, vehicle.camber_force_gain
    A = np.array([
        [0.0, u, u, 0.0],
        [0.0, 0.0, 0.0, 1.0],
        [0.0, 0.0, -(Cf + Cr) / (m * u), -(a * Cf - b * Cr) / (m * u * u) - 1.0],
        [0.0, 0.0, -(a * Cf - b * Cr) / Iz, -(a * a * Cf + b * b * Cr) / (Iz * u)],
    ])
    B = np.array([
        [0.0, 0.0, 0.0],
        [0.0, 0.0, 0.0],
        [Cf / (m * u), Cg / (m * u), 0.0],
        [a * Cf / Iz, -b * Cg / Iz, 1.0 / Iz],
    ])
    E = np.array([0.0, -u, 0.0, 0.0])
    return A, B, E


# Pade(13) numerator coefficients and the 1-norm bound of its scaling step (Higham 2005).
_PADE13 = (64764752532480000.0, 32382376266240000.0, 7771770303897600.0, 1187353796428800.0,
           129060195264000.0, 10559470521600.0, 670442572800.0, 33522128640.0, 1323241920.0,
           40840800.0, 960960.0, 16380.0, 182.0, 1.0)
_THETA13 = 5.371920351148152


def expm(X: np.ndarray) -> np.ndarray:
    """Matrix exponential by scaling and squaring with the Pade(13) approximant.

    The algorithm of scipy.linalg.expm for the general case, in numpy only: scipy's LAPACK
    calls wake its OpenBLAS thread pool even for an 8 x 8 matrix, whose spinning threads then
    cost milliseconds to every controller step on a busy 2-core machine (docs/mpc.md).

    Parameters
    ----------
    X : ndarray, shape (n, n)
        Square matrix.

    Returns
    -------
    ndarray, shape (n, n)
        e^X (tested against scipy.linalg.expm to 1e-12 of its largest entry).
    """
    norm = float(np.abs(X).sum(axis=0).max())
    s = max(0, math.ceil(math.log2(norm / _THETA13))) if norm > _THETA13 else 0
    A = X / 2.0 ** s
    b = _PADE13
    ident = np.eye(X.shape[0])
    A2 = A @ A
    A4 = A2 @ A2
    A6 = A4 @ A2
    U = A @ (A6 @ (b[13] * A6 + b[11] * A4 + b[9] * A2)
             + b[7] * A6 + b[5] * A4 + b[3] * A2 + b[1] * ident)
    V = (A6 @ (b[12] * A6 + b[10] * A4 + b[8] * A2)
         + b[6] * A6 + b[4] * A4 + b[2] * A2 + b[0] * ident)
    R = np.linalg.solve(V - U, V + U)
    for _ in range(s):
        R = R @ R
    return R


def discretize(A: np.ndarray, B: np.ndarray, Ts: float) -> tuple[np.ndarray, np.ndarray]:
    """Exact zero-order-hold discretization by the augmented matrix exponential.

    ``expm([[A, B], [0, 0]] Ts) = [[A_d, B_d], [0, I]]`` with ``A_d = e^{A Ts}`` and
    ``B_d = int_0^Ts e^{A tau} dtau B``.

    Parameters
    ----------
    A : ndarray, shape (n, n)
        Continuous state matrix.
    B : ndarray, shape (n, k)
        Continuous input matrix (inputs held constant over a step).
    Ts : float
        Sample time [s].

    Returns
    -------
    A_d : ndarray, shape (n, n)
    B_d : ndarray, shape (n, k)
    """
    n, k = B.shape
    M = np.zeros((n + k, n + k))
    M[:n, :n] = A
    M[:n, n:] = B
    Phi = expm(M * Ts)
    return Phi[:n, :n], Phi[:n, n:]


def blocking_matrix(blocks: tuple[int, ...], Np: int, nu: int) -> np.ndarray:
    """Map the blocked moves to per-step input increments.

    Move ``j`` is the increment Delta u applied at every step of block ``j`` (the input ramps
    linearly inside a block); after ``Nc = sum(blocks)`` steps Delta u = 0.

    Parameters
    ----------
    blocks : tuple of int
        Block lengths in steps; ``sum(blocks) <= Np``.
    Np : int
        Prediction horizon [steps].
    nu : int
        Number of inputs.

    Returns
    -------
    T : ndarray, shape (Np * nu, len(blocks) * nu)
        ``dU = T z`` with ``dU`` stacked step by step and ``z`` block by block.
    """
    T = np.zeros((Np * nu, len(blocks) * nu))
    step = 0
    for j, length in enumerate(blocks):
        for i in range(step, step + length):
            T[i * nu:(i + 1) * nu, j * nu:(j + 1) * nu] = np.eye(nu)
        step += length
    return T


@functools.lru_cache(maxsize=16)
def _block_columns(Np: int, blocks: tuple[int, ...], k: int) -> tuple[np.ndarray, np.ndarray]:
    """Flat column indices into the running sums D of every (step, block, channel).

    They depend on the horizon and the blocking only; cached, they spare each
    re-linearization a fifth of :func:`state_prediction` (read-only arrays).
    """
    ends = np.cumsum(blocks)
    i = np.arange(1, Np + 1)[:, None]
    ja = (np.maximum(i - (ends - np.asarray(blocks)), 0)[:, :, None] * k + np.arange(k)).ravel()
    jb = (np.maximum(i - ends, 0)[:, :, None] * k + np.arange(k)).ravel()
    ja.flags.writeable = False
    jb.flags.writeable = False
    return ja, jb


def state_prediction(A_d: np.ndarray, B_d: np.ndarray, E_d: np.ndarray, Np: int,
                     blocks: tuple[int, ...]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """State rows of the condensed prediction (eq. 21) from the structure of eqs. 18-20.

    The condensed prediction of eq. 21, without a loop over the horizon: in the
    Delta-u augmented model a move at step t changes the state at step i > t by
    ``C_{i-t} B_d`` with ``C_n = sum_{m<n} A_d^m``, so the column of move j at step i is
    ``D_{i-s_j} - D_{max(i-e_j, 0)}`` with the running sums ``D_n = sum_{m=1..n} C_m B_d``
    (block j covers steps ``s_j <= t < e_j``; ``D`` of a negative index is 0). The powers of
    A_d come by doubling. The arrays are state-major: row ``[s, i-1]`` is state s at step k+i.

    Parameters
    ----------
    A_d : ndarray, shape (n, n)
        Discrete state matrix.
    B_d : ndarray, shape (n, k)
        Discrete input matrix.
    E_d : ndarray, shape (n,)
        Discrete disturbance column (path curvature).
    Np : int
        Prediction horizon [steps].
    blocks : tuple of int
        Move block lengths [steps] (see :func:`blocking_matrix`).

    Returns
    -------
    S_x : ndarray, shape (n, Np, n + k)
        ``x(k+i) = S_x[:, i-1] xi(k) + ...`` with ``xi = [x, u_prev]``: ``[A_d^i, C_i B_d]``.
    S_u : ndarray, shape (n, Np, len(blocks) * k)
        Response of ``x(k+i)`` to the blocked moves ``z`` (ordered block by block).
    h : ndarray, shape (n, Np)
        Impulse response ``A_d^m E_d``, m = 0..Np-1: ``x(k+i)`` gets
        ``sum_{t<i} h[:, i-1-t] kappa[t]``.
    """
    n, k = B_d.shape
    P = np.empty((Np + 1, n, n))
    P[0] = np.eye(n)
    P[1] = A_d
    m = 1
    while m < Np:
        c = min(m, Np - m)
        P[m + 1:m + 1 + c] = P[1:1 + c] @ P[m]
        m += c
    C = np.zeros((Np + 1, n, n))
    np.cumsum(P[:Np], axis=0, out=C[1:])
    CB = (C.reshape(-1, n) @ B_d).reshape(Np + 1, n, k)
    D = np.zeros((Np + 1, n, k))
    np.cumsum(CB[1:], axis=0, out=D[1:])
    D = D.transpose(1, 0, 2).reshape(n, (Np + 1) * k)
    ja, jb = _block_columns(Np, tuple(blocks), k)
    S_u = (np.take(D, ja, axis=1) - np.take(D, jb, axis=1)).reshape(n, Np, len(blocks) * k)
    S_x = np.concatenate([P[1:], CB[1:]], axis=2).transpose(1, 0, 2)
    return S_x, S_u, (P[:Np] @ E_d).T
