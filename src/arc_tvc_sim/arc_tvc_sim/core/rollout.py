"""Compiled open-loop rollouts of the plant with the closed loop's speed controller in the loop.

Used by :mod:`arc_tvc_sim.core.optimal`. A rollout applies given steer, camber and torque
commands per lockstep tick, and adds the drive of the MPC's speed controller: every MPC period
its PI (:func:`arc_tvc_mpc.core.speed.speed_law`, compiled here, the same function) turns the
measured speed into F_xd, which goes to the four wheels as the allocator's equal split
(F_x = F_xd / (2 cos delta + 2) on each wheel, T = F_x r_w), F_xd held to the next MPC
period. The plant steps are :func:`arc_tvc_plant.core.kernels.rk4_into`, bit for bit
:meth:`Plant.step` on a uniform road without faults.

Not cached on disk (``cache=True``): numba's cache would not notice a change of the plant
kernels these functions inline; compiling takes a few seconds once per process.
"""

from __future__ import annotations

import numba
import numpy as np

from arc_tvc_core.aot import jit_twin
from arc_tvc_mpc.core.speed import speed_law
from arc_tvc_plant.core.kernels import IX_DELTA, IX_VX, IX_X, N_AUX, NX

_speed_law = numba.njit(speed_law)
# numba's dispatcher of the plant step (jitted code cannot call the ahead-of-time build).
rk4_into = jit_twin('arc_tvc_plant.core.kernels').rk4_into

# Layout of the drive vector: the speed controller and what the equal split needs.
(D_KP, D_KI, D_AX_MAX, D_INTEGRAL_MAX, D_MASS, D_TS, D_TICKS_PER_MPC, D_RW) = range(8)
N_DRIVE = 8


@numba.njit
def _drive(k: int, x: np.ndarray, drive: np.ndarray, v_ref_x: np.ndarray, v_ref_v: np.ndarray,
           state: np.ndarray) -> float:
    """Drive torque per wheel [N*m] at tick k; updates the state [integral, F_xd] on MPC ticks.

    The speed controller steps on the MPC's ticks, its F_xd is held; the split follows the
    measured steer of every tick, as the allocator's does.
    """
    if k % int(drive[D_TICKS_PER_MPC]) == 0:
        v_ref = np.interp(x[IX_X], v_ref_x, v_ref_v)
        state[1], state[0] = _speed_law(drive[D_KP], drive[D_KI], drive[D_AX_MAX],
                                        drive[D_INTEGRAL_MAX], drive[D_MASS], drive[D_TS],
                                        state[0], v_ref, x[IX_VX])
    # The allocator's equal split: the same wheel-frame F_x on the four wheels.
    return state[1] / (2.0 * np.cos(x[IX_DELTA]) + 2.0) * drive[D_RW]


@numba.njit
def simulate(x0: np.ndarray, U: np.ndarray, steps: int, P: np.ndarray, TP: np.ndarray,
             mu: np.ndarray, env: np.ndarray, dt: float, drive: np.ndarray,
             v_ref_x: np.ndarray, v_ref_v: np.ndarray
             ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Run the plant from ``x0`` with U[k] plus the speed controller's drive over tick k.

    Parameters
    ----------
    x0 : ndarray, shape (NX,)
        State at tick 0.
    U : ndarray, shape (n, 6)
        Commands of each tick, ``[delta_cmd, gamma_cmd, T_fl..T_rr]``, the drive excluded.
    steps : int
        Plant steps of ``dt`` [s] per tick.
    P, TP, mu
        Packed chassis, packed tires (4, N_PACK), friction per wheel (4,).
    env : ndarray, shape (N_ENV,)
        Environment vector of the kernels, held over the run (a flat, windless road: zeros).
    dt : float
        Plant step [s].
    drive : ndarray, shape (N_DRIVE,)
        Speed controller and split data (layout ``D_*``).
    v_ref_x, v_ref_v : ndarray, shape (m,)
        Reference speed [m/s] against x [m] (increasing).

    Returns
    -------
    X : ndarray, shape (n + 1, NX)
        State at every tick boundary.
    U_applied : ndarray, shape (n, 6)
        The plant input of every tick (drive included).
    D : ndarray, shape (n + 1, 2)
        Speed controller state [integral, F_xd] at every tick boundary (before the tick's own
        update).
    """
    n = U.shape[0]
    X = np.empty((n + 1, NX))
    Ua = np.empty_like(U)
    D = np.zeros((n + 1, 2))
    x = x0.copy()
    X[0] = x
    state = np.zeros(2)
    u = np.empty(U.shape[1])
    ws = np.empty((5, NX))
    aux = np.empty((N_AUX, 4))
    for k in range(n):
        D[k] = state
        t_drive = _drive(k, x, drive, v_ref_x, v_ref_v, state)
        for i in range(U.shape[1]):
            u[i] = U[k, i]
        for i in range(4):
            u[2 + i] += t_drive
        Ua[k] = u
        for _ in range(steps):
            rk4_into(x, u, P, TP, mu, env, dt, ws, aux)
        X[k + 1] = x
    D[n] = state
    return X, Ua, D


@numba.njit
def simulate_perturbed(X: np.ndarray, D: np.ndarray, U: np.ndarray, steps: int,
                       P: np.ndarray, TP: np.ndarray, mu: np.ndarray, env: np.ndarray,
                       dt: float, drive: np.ndarray, v_ref_x: np.ndarray, v_ref_v: np.ndarray,
                       start: np.ndarray, weights: np.ndarray, values: np.ndarray,
                       length: np.ndarray, k_end: int, out_ix: np.ndarray) -> np.ndarray:
    """Batch of runs, each ``U`` plus one local perturbation, continued from the base run.

    Run j equals the base run (:func:`simulate`: states ``X``, controller states ``D``) up to
    tick ``start[j]``; from there the commands are ``U[k] + values[j, k - start[j]] *
    weights[j]`` for ``k - start[j] < length[j]`` and ``U[k]`` after (drive added), up to tick
    ``k_end``. Starting each run where its perturbation starts, from the stored states, is
    what makes a finite-difference Jacobian over the knots of a command profile cheap: on
    average half a run each.

    Parameters
    ----------
    X, D : ndarray
        Base run's states and controller states (:func:`simulate`).
    U : ndarray, shape (n, 6)
        Base run's commands (drive excluded).
    steps, P, TP, mu, env, dt, drive, v_ref_x, v_ref_v
        As :func:`simulate`.
    start : ndarray of int64, shape (m,)
        First perturbed tick of each run.
    weights : ndarray, shape (m, 6)
        Command direction of each perturbation.
    values : ndarray, shape (m, L)
        Perturbation amplitude per tick from ``start``.
    length : ndarray of int64, shape (m,)
        Perturbed ticks of each run (<= L).
    k_end : int
        Last tick boundary computed.
    out_ix : ndarray of int64, shape (c,)
        State components returned.

    Returns
    -------
    ndarray, shape (m, k_end + 1, c)
        ``out_ix`` components of every run's state at the tick boundaries 0..k_end.
    """
    m = start.size
    c = out_ix.size
    out = np.empty((m, k_end + 1, c))
    u = np.empty(U.shape[1])
    ws = np.empty((5, NX))
    aux = np.empty((N_AUX, 4))
    state = np.zeros(2)
    x = np.empty(NX)
    for j in range(m):
        s0 = min(start[j], k_end)
        for k in range(s0 + 1):
            for i in range(c):
                out[j, k, i] = X[k, out_ix[i]]
        x[:] = X[s0]
        state[:] = D[s0]
        for k in range(s0, k_end):
            t_drive = _drive(k, x, drive, v_ref_x, v_ref_v, state)
            i_p = k - s0
            for i in range(U.shape[1]):
                u[i] = U[k, i]
                if i_p < length[j]:
                    u[i] += values[j, i_p] * weights[j, i]
            for i in range(4):
                u[2 + i] += t_drive
            for _ in range(steps):
                rk4_into(x, u, P, TP, mu, env, dt, ws, aux)
            for i in range(c):
                out[j, k + 1, i] = x[out_ix[i]]
    return out
