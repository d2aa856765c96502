"""Successive linearization of the MPC's model along its predicted trajectory (LTV prediction).

The single-track model of :mod:`arc_tvc_mpc.core.model` with saturating axle forces instead of
``-C alpha``: each axle's lateral force is the paper's eq. 9, ``F_y = -k(|alpha| / mu) C
alpha`` with the secant-slope correction k fitted to the tire (``scripts/fit_tire_slope``, the
same k the allocator uses). Each tick the model is linearized at every step of the horizon
around the previous plan's predicted states and inputs (shifted by one step): the tangent
stiffness ``C_t = -dF_y/dalpha`` and the affine force offset ``F0 = F + C_t alpha`` enter A, B
and a drift term; each step is discretized (zero-order hold) and the steps are condensed onto
the blocked moves, all in one compiled pass (:func:`predict`). docs/mpc.md.
"""

from __future__ import annotations

import numpy as np

from arc_tvc_core.aot import kernel_decorator
from arc_tvc_mpc.core.model import NX


def _numba_jit(**options):
    try:
        import numba  # only without a current ahead-of-time build of this file
    except ImportError:     # a controller without numba runs the same code, ~100x slower
        return lambda f: f
    return numba.njit(cache=True, **options)


# The ahead-of-time build of this file where it is current, else numba's JIT (arc_tvc_core.aot).
kernel, AHEAD_OF_TIME = kernel_decorator(__file__, _numba_jit)
_jit = kernel()

NG = 5
"""Columns of G: delta_f, gamma_r, delta_mz, kappa, drift."""

# Layout of the vehicle vector of predict(): what the single-track model needs.
V_M, V_IZ, V_A, V_B, V_CF, V_CR, V_CG = range(7)


@_jit
def _poly(x: float, c: np.ndarray) -> tuple[float, float]:
    """1 + c[0] x + c[1] x^2 + ... and its derivative in x."""
    val, der, p = 1.0, 0.0, 1.0
    for j in range(c.size):
        der += (j + 1) * c[j] * p
        p *= x
        val += c[j] * p
    return val, der


@_jit
def axle(alpha: float, mu: float, C: float, num: np.ndarray, den: np.ndarray,
         x_max: float) -> tuple[float, float]:
    """Eq. 9 axle force [N] and its tangent stiffness ``-dF/dalpha`` [N/rad] at one slip.

    ``F = -sign(alpha) mu C g(|alpha| / mu)`` with ``g(x) = x k(x)``, ``k(x) = (1 + n . [x,
    x^2, ...]) / (1 + d . [x, x^2, ...])``, held beyond ``x_max`` (the saturated plateau): for
    small slip ``F = -C alpha`` (Table 1). The tangent is floored at 0: past the peak the plan
    never gains force by steering less into a saturated tire.

    Parameters
    ----------
    alpha : float
        Axle slip angle [rad].
    mu : float
        Friction coefficient of the model (> 0).
    C : float
        Linear axle cornering stiffness [N/rad].
    num, den : ndarray
        Coefficients of k.
    x_max : float
        End of the fitted range of |alpha| / mu [rad].
    """
    x = abs(alpha) / mu
    xc = min(x, x_max)
    n_, dn = _poly(xc, num)
    d_, dd = _poly(xc, den)
    k = n_ / d_
    g = xc * k
    dg = k + xc * (dn * d_ - n_ * dd) / (d_ * d_) if x < x_max else 0.0
    sign = 1.0 if alpha > 0.0 else (-1.0 if alpha < 0.0 else 0.0)
    return -sign * mu * C * g, C * max(dg, 0.0)


def axle_force(alpha: np.ndarray, mu: float, C: float, num: tuple[float, ...],
               den: tuple[float, ...], x_max: float) -> tuple[np.ndarray, np.ndarray]:
    """:func:`axle` for an array of slip angles: (F, C_t), each of the shape of ``alpha``."""
    a = np.asarray(alpha, dtype=float)
    F, C_t = np.empty(a.shape), np.empty(a.shape)
    n, d = np.asarray(num, dtype=float), np.asarray(den, dtype=float)
    for i, v in np.ndenumerate(a):
        F[i], C_t[i] = axle(float(v), mu, C, n, d, x_max)
    return F, C_t


@_jit
def continuous(veh: np.ndarray, u: float, C_f: float, C_r: float, F0_f: float, F0_r: float,
               A: np.ndarray, G: np.ndarray) -> None:
    """Continuous A (4, 4) and G (4, 5) = [B (delta_f, gamma_r, delta_mz), E, drift], in place.

    :func:`arc_tvc_mpc.core.model.continuous_model` with the stiffnesses ``C_f``, ``C_r`` of
    one step and the drift of the affine force offsets ``F0`` (``F = F0 - C_t alpha``).
    """
    m, Iz, a, b, Cg = veh[V_M], veh[V_IZ], veh[V_A], veh[V_B], veh[V_CG]
    A[:, :] = 0.0
    G[:, :] = 0.0
    A[0, 1] = u
    A[0, 2] = u
    A[1, 3] = 1.0
    A[2, 2] = -(C_f + C_r) / (m * u)
    A[2, 3] = -(a * C_f - b * C_r) / (m * u * u) - 1.0
    A[3, 2] = -(a * C_f - b * C_r) / Iz
    A[3, 3] = -(a * a * C_f + b * b * C_r) / (Iz * u)
    G[2, 0] = C_f / (m * u)
    G[2, 1] = Cg / (m * u)
    G[3, 0] = a * C_f / Iz
    G[3, 1] = -b * Cg / Iz
    G[3, 2] = 1.0 / Iz
    G[1, 3] = -u
    G[2, 4] = (F0_f + F0_r) / (m * u)
    G[3, 4] = (a * F0_f - b * F0_r) / Iz


@_jit
def _matmul(X: np.ndarray, Y: np.ndarray, out: np.ndarray) -> None:
    """Write X @ Y into out (the small matrices here, no allocation)."""
    for r in range(X.shape[0]):
        for c in range(Y.shape[1]):
            acc = 0.0
            for j in range(X.shape[1]):
                acc += X[r, j] * Y[j, c]
            out[r, c] = acc


@_jit
def zoh(A: np.ndarray, G: np.ndarray, Ts: float, Phi: np.ndarray, Gam: np.ndarray) -> None:
    """Zero-order hold in place: ``Phi = e^{A Ts}``, ``Gam = int_0^Ts e^{A t} dt G``.

    ``Psi = sum_j (A h)^j / (j + 1)!`` to order 5 by Horner's rule, ``Phi(h) = I + A h Psi``,
    ``Gam(h) = h Psi G``, after halving h until ``||A h||_1 <= 0.5``, then doubling back
    (``Phi(2h) = Phi(h)^2``, ``Gam(2h) = Gam(h) + Phi(h) Gam(h)``). Relative error below 1e-6
    (tested against :func:`arc_tvc_mpc.core.model.discretize`).
    """
    n, k = A.shape[0], G.shape[1]
    norm = 0.0
    for c in range(n):
        s = 0.0
        for r in range(n):
            s += abs(A[r, c])
        norm = max(norm, s)
    halvings = 0
    h = Ts
    while norm * h > 0.5:
        h *= 0.5
        halvings += 1
    Ah = A * h
    Psi = np.eye(n)
    tmp = np.empty((n, n))
    for j in range(6, 1, -1):            # Psi = I + Ah/2 (I + Ah/3 (... (I + Ah/6)))
        _matmul(Ah, Psi, tmp)
        for r in range(n):
            for c in range(n):
                Psi[r, c] = tmp[r, c] / j + (1.0 if r == c else 0.0)
    _matmul(Ah, Psi, Phi)
    for r in range(n):
        Phi[r, r] += 1.0
    _matmul(Psi, G, Gam)
    Gam *= h
    tg = np.empty((n, k))
    for _ in range(halvings):
        _matmul(Phi, Gam, tg)
        Gam += tg
        _matmul(Phi, Phi, tmp)
        Phi[:, :] = tmp


@_jit
def predict(xb: np.ndarray, ub: np.ndarray, x0: np.ndarray, u_prev: np.ndarray,
            kappa: np.ndarray, u: float, veh: np.ndarray, mu_f: float, mu_r: float,
            num_f: np.ndarray, den_f: np.ndarray, num_r: np.ndarray, den_r: np.ndarray,
            x_max: float, Ts: float, channels: np.ndarray, U_in: np.ndarray,
            stride: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The LTV model of one tick along (xb, ub) and its condensed prediction.

    ``x(k+i) = free[:, i-1] + S[:, i-1] z``, i = 1..Np, with the blocked moves z acting through
    ``u(k+i) = u_prev + U_in[i] z`` and ``x(k+i+1) = Phi_i x(k+i) + Gam_i [u(k+i), kappa_i,
    1]``, the model linearized at (xb[i], ub[i]) every ``stride`` steps and held in between.

    Parameters
    ----------
    xb : ndarray, shape (Np, 4)
        States to linearize at, step by step.
    ub : ndarray, shape (Np, 3)
        Inputs [delta_f, gamma_r, delta_mz] to linearize at.
    x0 : ndarray, shape (4,)
        Measured state.
    u_prev : ndarray, shape (nu,)
        Inputs applied last, in the configuration's channels.
    kappa : ndarray, shape (Np,)
        Previewed path curvature per step [1/m].
    u : float
        Speed [m/s] (held over the horizon).
    veh : ndarray, shape (7,)
        m, I_z, a, b, C_f, C_r, signed camber gain (layout ``V_*``).
    mu_f, mu_r : float
        Friction coefficients of the axles' eq. 9.
    num_f, den_f, num_r, den_r : ndarray
        Eq. 9 coefficients per axle.
    x_max : float
        End of their fitted range [rad].
    Ts : float
        Step [s].
    channels : ndarray of int64, shape (nu,)
        Input channels of the configuration (0 delta_f, 1 gamma_r, 2 delta_mz).
    U_in : ndarray, shape (Np, nu, nz)
        Inputs relative to u_prev per unit move.
    stride : int
        Steps between linearizations (>= 1).

    Returns
    -------
    Phi : ndarray, shape (Np, 4, 4)
    Gam : ndarray, shape (Np, 4, 5)
        Columns delta_f, gamma_r, delta_mz, kappa, drift.
    free : ndarray, shape (4, Np)
    S : ndarray, shape (4, Np, nz)
    """
    Np = xb.shape[0]
    nu, nz = U_in.shape[1], U_in.shape[2]
    a, b = veh[V_A], veh[V_B]
    Phi = np.empty((Np, NX, NX))
    Gam = np.empty((Np, NX, NG))
    free = np.empty((NX, Np))
    S = np.empty((NX, Np, nz))
    A = np.empty((NX, NX))
    G = np.empty((NX, NG))
    x = x0.copy()
    Sx = np.zeros((NX, nz))
    xn = np.empty(NX)
    Sn = np.empty((NX, nz))
    for i in range(Np):
        if i % stride == 0:
            alpha_f = xb[i, 2] + a * xb[i, 3] / u - ub[i, 0]
            alpha_r = xb[i, 2] - b * xb[i, 3] / u
            F_f, C_f = axle(alpha_f, mu_f, veh[V_CF], num_f, den_f, x_max)
            F_r, C_r = axle(alpha_r, mu_r, veh[V_CR], num_r, den_r, x_max)
            continuous(veh, u, C_f, C_r, F_f + C_f * alpha_f, F_r + C_r * alpha_r, A, G)
            zoh(A, G, Ts, Phi[i], Gam[i])
        else:
            Phi[i] = Phi[i - 1]
            Gam[i] = Gam[i - 1]
        for r in range(NX):
            acc = Gam[i, r, 3] * kappa[i] + Gam[i, r, 4]
            for c in range(nu):
                acc += Gam[i, r, channels[c]] * u_prev[c]
            for c in range(NX):
                acc += Phi[i, r, c] * x[c]
            xn[r] = acc
            # Rows of S: the inner loops run along the moves (contiguous).
            for j in range(nz):
                Sn[r, j] = 0.0
            for c in range(NX):
                coef = Phi[i, r, c]
                if coef != 0.0:
                    for j in range(nz):
                        Sn[r, j] += coef * Sx[c, j]
            for c in range(nu):
                coef = Gam[i, r, channels[c]]
                if coef != 0.0:
                    for j in range(nz):
                        Sn[r, j] += coef * U_in[i, c, j]
        x[:] = xn
        Sx[:, :] = Sn
        free[:, i] = x
        S[:, i, :] = Sx
    return Phi, Gam, free, S


@_jit
def roll_drift(Phi: np.ndarray, g: np.ndarray) -> np.ndarray:
    """States (4, Np) at k+1..k+Np of ``x(k+i+1) = Phi_i x(k+i) + g_i`` from ``x(k) = 0``.

    Phi (Np, 4, 4) the per-step transition, g (Np, 4) a per-step input of the states.
    """
    Np = Phi.shape[0]
    out = np.empty((NX, Np))
    x = np.zeros(NX)
    xn = np.empty(NX)
    for i in range(Np):
        for r in range(NX):
            acc = g[i, r]
            for c in range(NX):
                acc += Phi[i, r, c] * x[c]
            xn[r] = acc
        x[:] = xn
        out[:, i] = x
    return out


def vehicle_vector(vehicle) -> np.ndarray:
    """The ``veh`` argument of :func:`predict` from VehicleParams (Table 1)."""
    return np.array([vehicle.m, vehicle.I_z, vehicle.a, vehicle.b, vehicle.C_f, vehicle.C_r,
                     vehicle.camber_force_gain])



@_jit
def whiten(S_u: np.ndarray, sqrt_q: np.ndarray, H_in: np.ndarray, G_amp: np.ndarray,
           UQ_sum: np.ndarray, c_x: np.ndarray, env_of: np.ndarray, env_step: np.ndarray,
           env_up: np.ndarray, env_lo: np.ndarray, Se_in: np.ndarray,
           m: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Cost, whitening and constraint columns of a condensed prediction (LinearMpc's QP).

    ``H = W'W + H_in`` with W the e_y, e_psi rows of S_u weighted by ``sqrt_q``; ``2H = L L'``
    (Cholesky) and ``M = L^-T``, so that the QP in ``z = M w`` has the identity Hessian. A's
    columns on w: the rate rows M, the amplitude rows ``G_amp M`` and each envelope row
    ``(c_x[j] S_u[:, step] + Se_in) M`` in its upper and lower place; ``G_u = 2 M' UQ_sum``.
    The linear cost term of a free response f is ``q = 2 M' W' (sqrt_q f) + G_u u_prev``.
    Plain loops, no BLAS or LAPACK: their thread pools would wake (docs/mpc.md).

    Parameters
    ----------
    S_u : ndarray, shape (4, Np, nz)
        Condensed prediction of the states on the normalized moves.
    sqrt_q : ndarray, shape (2 Np,)
        Square roots of the e_y, e_psi weights per step.
    H_in : ndarray, shape (nz, nz)
        The inputs' part of the Hessian (constant).
    G_amp : ndarray, shape (nz, nz)
        Amplitude rows on z.
    UQ_sum : ndarray, shape (nz, nu)
        Input cost's linear term per u_prev.
    c_x : ndarray, shape (ns, 4)
        Envelope outputs on the states.
    env_of, env_step, env_up, env_lo : ndarray of int64, shape (n_env,)
        Per envelope row: its envelope, predicted step and upper and lower row of A.
    Se_in : ndarray, shape (n_env, nz)
        Envelope rows' input part (the steer held in alpha_f).
    m : int
        Rows of A.

    Returns
    -------
    M : ndarray, shape (nz, nz)
    W : ndarray, shape (2 Np, nz)
    G_u : ndarray, shape (nz, nu)
    A_z : ndarray, shape (m, nz)
    """
    nz = S_u.shape[2]
    Np = S_u.shape[1]
    nu = UQ_sum.shape[1]
    W = np.empty((2 * Np, nz))
    WT = np.empty((nz, 2 * Np))          # the same, transposed: contiguous inner loops
    for s in range(2):
        for i in range(Np):
            w = sqrt_q[s * Np + i]
            for j in range(nz):
                W[s * Np + i, j] = S_u[s, i, j] * w
                WT[j, s * Np + i] = W[s * Np + i, j]
    # A move acts from its block's first step on: the rows before are zero (block-lower
    # triangular), so each product of two columns starts at the later column's first row.
    first = np.full(nz, Np)
    for j in range(nz):
        for i in range(Np):
            if W[i, j] != 0.0 or W[Np + i, j] != 0.0:
                first[j] = i
                break
    H2 = np.empty((nz, nz))
    for a in range(nz):
        for b in range(a + 1):
            i0 = max(first[a], first[b])
            acc = 0.0
            for r in range(i0, Np):
                acc += WT[a, r] * WT[b, r]
            for r in range(Np + i0, 2 * Np):
                acc += WT[a, r] * WT[b, r]
            H2[a, b] = 2.0 * (acc + H_in[a, b])
    # Cholesky 2H = L L' (lower triangle of H2) and M = L^-T.
    L = np.zeros((nz, nz))
    for j in range(nz):
        acc = H2[j, j]
        for k in range(j):
            acc -= L[j, k] * L[j, k]
        L[j, j] = np.sqrt(acc)
        for i in range(j + 1, nz):
            acc = H2[i, j]
            for k in range(j):
                acc -= L[i, k] * L[j, k]
            L[i, j] = acc / L[j, j]
    M = np.zeros((nz, nz))              # M = (L^-1)', upper triangular
    for c in range(nz):
        for r in range(c, nz):
            acc = 1.0 if r == c else 0.0
            for k in range(c, r):
                acc -= L[r, k] * M[c, k]
            M[c, r] = acc / L[r, r]
    A_z = np.zeros((m, nz))
    E = np.empty(nz)
    for r in range(nz):
        for c in range(nz):
            A_z[r, c] = M[r, c]
        for k in range(nz):              # G_amp is sparse, M upper triangular
            g = G_amp[r, k]
            if g != 0.0:
                for c in range(k, nz):
                    A_z[nz + r, c] += g * M[k, c]
    for e in range(env_of.size):
        j, i = env_of[e], env_step[e]
        for k in range(nz):
            acc = Se_in[e, k]
            for s in range(4):
                acc += c_x[j, s] * S_u[s, i, k]
            E[k] = acc
        for c in range(nz):
            acc = 0.0
            for k in range(c + 1):       # M is upper triangular
                acc += E[k] * M[k, c]
            A_z[env_up[e], c] = acc
            A_z[env_lo[e], c] = acc
    G_u = np.zeros((nz, nu))
    for r in range(nz):
        for c in range(nu):
            acc = 0.0
            for k in range(r + 1):
                acc += M[k, r] * UQ_sum[k, c]
            G_u[r, c] = 2.0 * acc
    return M, W, G_u, A_z


_V, _M, _T, _I = 'float64[::1]', 'float64[:, ::1]', 'float64[:, :, ::1]', 'int64[::1]'
AOT_SIGNATURES = {
    'axle': f'UniTuple(float64, 2)(float64, float64, float64, {_V}, {_V}, float64)',
    'continuous': f'void({_V}, float64, float64, float64, float64, float64, {_M}, {_M})',
    'zoh': f'void({_M}, {_M}, float64, {_M}, {_M})',
    'predict': f'Tuple(({_T}, {_T}, {_M}, {_T}))({_M}, {_M}, {_V}, {_V}, {_V}, float64, {_V}, '
               f'float64, float64, {_V}, {_V}, {_V}, {_V}, float64, float64, {_I}, {_T}, int64)',
    'roll_drift': f'{_M}({_T}, {_M})',
    # UQ_sum: C or Fortran order, by configuration.
    'whiten': f'UniTuple({_M}, 4)({_T}, {_V}, {_M}, {_M}, float64[:, :], {_M}, {_I}, {_I}, {_I}, '
              f'{_I}, {_M}, int64)',
}
"""The functions Python calls, with their numba signatures: what :func:`arc_tvc_core.aot.build`
compiles ahead of time."""
