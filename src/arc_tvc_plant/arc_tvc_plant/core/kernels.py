"""Numba kernels of the plant: the MF 6.1 tire and the vehicle derivative, in one module.

All compiled code lives here on purpose: numba's on-disk cache (``cache=True``) is invalidated
only when the file of the cached function changes, not when a module it reads globals from does.
Keeping the packed-array layouts (``PACK_ORDER``/``_K_*``, ``P_*``, ``IX_*``) and every jitted
function in this one file means any edit of a layout recompiles everything that depends on it.
Python-facing wrappers: :mod:`arc_tvc_plant.core.tire`, :mod:`arc_tvc_plant.core.dynamics`.
"""

from __future__ import annotations

import numba
import numpy as np

G = 9.81
"""Gravitational acceleration [m/s^2] (equal to vehicle.G; a test checks they agree)."""

# Order of the packed tire vector read by mf61_forces (indices _K_<name> below).
PACK_ORDER = (
    'FNOMIN', 'PCX1', 'PDX1', 'PDX2', 'PEX1', 'PEX2', 'PEX3', 'PEX4', 'PKX1', 'PKX2', 'PKX3',
    'PHX1', 'PHX2', 'PVX1', 'PVX2', 'RBX1', 'RBX2', 'RBX3', 'RCX1', 'RHX1',
    'PCY1', 'PDY1', 'PDY2', 'PDY3', 'PEY1', 'PEY2', 'PEY3', 'PEY4', 'PKY1', 'PKY2', 'PKY3',
    'PKY4', 'PKY5', 'PKY6', 'PKY7', 'PHY1', 'PHY2', 'PVY1', 'PVY2', 'PVY3', 'PVY4',
    'RBY1', 'RBY2', 'RBY3', 'RBY4', 'RCY1', 'RHY1', 'RVY1', 'RVY2', 'RVY3', 'RVY4', 'RVY5',
    'RVY6',
    'LFZO', 'LMUX', 'LMUY', 'LCX', 'LKX', 'LEX', 'LHX', 'LVX', 'LCY', 'LKY', 'LKYC', 'LEY',
    'LHY', 'LVY', 'LXAL', 'LYKA', 'LVYKA',
)
(_K_FNOMIN, _K_PCX1, _K_PDX1, _K_PDX2, _K_PEX1, _K_PEX2, _K_PEX3, _K_PEX4, _K_PKX1, _K_PKX2,
 _K_PKX3, _K_PHX1, _K_PHX2, _K_PVX1, _K_PVX2, _K_RBX1, _K_RBX2, _K_RBX3, _K_RCX1, _K_RHX1,
 _K_PCY1, _K_PDY1, _K_PDY2, _K_PDY3, _K_PEY1, _K_PEY2, _K_PEY3, _K_PEY4, _K_PKY1, _K_PKY2,
 _K_PKY3, _K_PKY4, _K_PKY5, _K_PKY6, _K_PKY7, _K_PHY1, _K_PHY2, _K_PVY1, _K_PVY2, _K_PVY3,
 _K_PVY4, _K_RBY1, _K_RBY2, _K_RBY3, _K_RBY4, _K_RCY1, _K_RHY1, _K_RVY1, _K_RVY2, _K_RVY3,
 _K_RVY4, _K_RVY5, _K_RVY6,
 _K_LFZO, _K_LMUX, _K_LMUY, _K_LCX, _K_LKX, _K_LEX, _K_LHX, _K_LVX, _K_LCY, _K_LKY, _K_LKYC,
 _K_LEY, _K_LHY, _K_LVY, _K_LXAL, _K_LYKA, _K_LVYKA) = range(len(PACK_ORDER))
N_PACK = len(PACK_ORDER)

# Layout of the packed chassis vector P (filled by params.pack_plant).
(P_M, P_MS, P_A, P_B, P_TW, P_HCG, P_HS, P_RW, P_IZ, P_IPHI, P_KPHI_F, P_KPHI_R, P_CPHI_F,
 P_CPHI_R, P_MU_F, P_MU_R, P_IW, P_AERO, P_FRR, P_RC_F, P_RC_R, P_SIG_A, P_SIG_K, P_TAU_LOAD,
 P_TAU_D, P_TAU_G, P_TAU_M, P_DMAX, P_DRATE, P_GMAX, P_GRATE, P_TMAX, P_WBASE) = range(33)
N_P = 33

IX_X, IX_Y, IX_PSI, IX_VX, IX_VY, IX_R, IX_PHI, IX_PHI_DOT = range(8)
IX_OMEGA = 8
IX_TALPHA = 12
IX_KAPPA = 16
IX_DELTA = 20
IX_GAMMA = 21
IX_TORQUE = 22
IX_AX_LOAD = 26
IX_AY_LOAD = 27
NX = 28
NU = 6

# Rows of the auxiliary output of evaluate(), shape (N_AUX, 4).
(AUX_FX, AUX_FY, AUX_FZ, AUX_ALPHA, AUX_KAPPA, AUX_CAMBER, AUX_TORQUE, AUX_TLIM,
 AUX_MISC) = range(9)
N_AUX = 9
# Columns of the AUX_MISC row.
MISC_DELTA_CMD, MISC_GAMMA_CMD, MISC_AX, MISC_AY = range(4)

V_RR = 0.5
"""Speed [m/s] over which rolling resistance fades in (tanh), so it never pushes backward."""


A_MU = 10.0
"""MF 6.1 digressive friction factor A_mu used in LMUY' (vertical shifts)."""


@numba.njit(cache=True, inline='always')
def _sgn(x: float) -> float:
    return 1.0 if x >= 0.0 else -1.0


@numba.njit(cache=True)
def mf61_forces(p: np.ndarray, fz: float, kappa: float, tan_alpha: float, gamma: float,
                mu: float) -> tuple[float, float]:
    """Steady-state MF 6.1 tire forces, combined slip, ISO signs (the one implementation).

    Parameters
    ----------
    p : ndarray, shape (N_PACK,)
        Packed tire (:func:`pack_tire`).
    fz : float
        Vertical load [N]; no force for ``fz <= 0`` (wheel off the ground).
    kappa : float
        Longitudinal slip ratio [-].
    tan_alpha : float
        Tangent of the slip angle [-] (MF 6.1 uses alpha* = tan(alpha)).
    gamma : float
        Inclination angle [rad], positive with the wheel top toward -y.
    mu : float
        Road friction: peak |F/F_z| at the axle's static load (module docstring).

    Returns
    -------
    fx, fy : float
        Longitudinal and lateral force in the wheel frame [N].
    """
    if fz <= 0.0:
        return 0.0, 0.0
    fz0 = p[_K_FNOMIN] * p[_K_LFZO]
    dfz = (fz - fz0) / fz0
    sg = np.sin(gamma)
    lmux = mu * p[_K_LMUX] / p[_K_PDX1]
    lmuy = mu * p[_K_LMUY] / abs(p[_K_PDY1])
    lmuy_p = A_MU * lmuy / (1.0 + (A_MU - 1.0) * lmuy)
    lmux_p = A_MU * lmux / (1.0 + (A_MU - 1.0) * lmux)

    # Longitudinal, pure slip.
    shx = (p[_K_PHX1] + p[_K_PHX2] * dfz) * p[_K_LHX]
    kx = kappa + shx
    cx = p[_K_PCX1] * p[_K_LCX]
    dx = (p[_K_PDX1] + p[_K_PDX2] * dfz) * lmux * fz
    ex = (p[_K_PEX1] + p[_K_PEX2] * dfz + p[_K_PEX3] * dfz * dfz) \
        * (1.0 - p[_K_PEX4] * _sgn(kx)) * p[_K_LEX]
    ex = min(ex, 1.0)
    kxk = fz * (p[_K_PKX1] + p[_K_PKX2] * dfz) * np.exp(p[_K_PKX3] * dfz) * p[_K_LKX]
    bx = kxk / (cx * dx)
    svx = fz * (p[_K_PVX1] + p[_K_PVX2] * dfz) * p[_K_LVX] * lmux_p
    bk = bx * kx
    fx0 = dx * np.sin(cx * np.arctan(bk - ex * (bk - np.arctan(bk)))) + svx

    # Lateral, pure slip (camber through Kyg0, SVyg, mu_y(gamma) and Kya(gamma)).
    kya = (p[_K_PKY1] * fz0
           * np.sin(p[_K_PKY4] * np.arctan(fz / ((p[_K_PKY2] + p[_K_PKY5] * sg * sg) * fz0)))
           * (1.0 - p[_K_PKY3] * abs(sg)) * p[_K_LKY])
    kyg0 = fz * (p[_K_PKY6] + p[_K_PKY7] * dfz) * p[_K_LKYC]
    svyg = fz * (p[_K_PVY3] + p[_K_PVY4] * dfz) * sg * p[_K_LKYC] * lmuy_p
    svy = fz * (p[_K_PVY1] + p[_K_PVY2] * dfz) * p[_K_LVY] * lmuy_p + svyg
    shy = (p[_K_PHY1] + p[_K_PHY2] * dfz) * p[_K_LHY] + (kyg0 * sg - svyg) / kya
    ay = tan_alpha + shy
    cy = p[_K_PCY1] * p[_K_LCY]
    muy = (p[_K_PDY1] + p[_K_PDY2] * dfz) * (1.0 - p[_K_PDY3] * sg * sg) * lmuy
    dy = muy * fz
    ey = (p[_K_PEY1] + p[_K_PEY2] * dfz) * (1.0 - (p[_K_PEY3] + p[_K_PEY4] * sg) * _sgn(ay)) \
        * p[_K_LEY]
    ey = min(ey, 1.0)
    by = kya / (cy * dy)
    ba = by * ay
    fy0 = dy * np.sin(cy * np.arctan(ba - ey * (ba - np.arctan(ba)))) + svy

    # Combined slip: weighting functions G_xa (alpha on Fx) and G_yk (kappa on Fy).
    bxa = (p[_K_RBX1] + p[_K_RBX3] * sg * sg) * np.cos(np.arctan(p[_K_RBX2] * kappa)) \
        * p[_K_LXAL]
    cxa = p[_K_RCX1]
    shxa = p[_K_RHX1]
    gxa = np.cos(cxa * np.arctan(bxa * (tan_alpha + shxa))) / np.cos(cxa * np.arctan(bxa * shxa))
    byk = (p[_K_RBY1] + p[_K_RBY4] * sg * sg) \
        * np.cos(np.arctan(p[_K_RBY2] * (tan_alpha - p[_K_RBY3]))) * p[_K_LYKA]
    cyk = p[_K_RCY1]
    shyk = p[_K_RHY1]
    gyk = np.cos(cyk * np.arctan(byk * (kappa + shyk))) / np.cos(cyk * np.arctan(byk * shyk))
    dvyk = muy * fz * (p[_K_RVY1] + p[_K_RVY2] * dfz + p[_K_RVY3] * sg) \
        * np.cos(np.arctan(p[_K_RVY4] * tan_alpha))
    svyk = dvyk * np.sin(p[_K_RVY5] * np.arctan(p[_K_RVY6] * kappa)) * p[_K_LVYKA]
    return gxa * fx0, gyk * fy0 + svyk


@numba.njit(cache=True)
def _forces_flat(p, fz, kappa, tan_alpha, gamma, mu, fx, fy):
    for i in range(fz.size):
        fx[i], fy[i] = mf61_forces(p, fz[i], kappa[i], tan_alpha[i], gamma[i], mu[i])


@numba.njit(cache=True, inline='always')
def _clip(v: float, lo: float, hi: float) -> float:
    return min(max(v, lo), hi)


@numba.njit(cache=True)
def evaluate(x: np.ndarray, u: np.ndarray, P: np.ndarray, TP: np.ndarray, mu: np.ndarray,
             dx: np.ndarray, aux: np.ndarray) -> None:
    """Write the state derivative into ``dx`` (NX,) and per-wheel outputs into ``aux``.

    ``aux`` has shape (N_AUX, 4): tire forces fx, fy in the wheel frame [N], loads fz [N],
    slip angle [rad], slip ratio, inclination angle [rad], applied motor torque and motor
    torque limit [N*m] per wheel, and (row AUX_MISC) the clipped steer and camber commands
    and the body accelerations a_x, a_y of the CG as an IMU reads them [m/s^2].
    """
    m, ms, a, b = P[P_M], P[P_MS], P[P_A], P[P_B]
    tw, hcg, hs, rw = P[P_TW], P[P_HCG], P[P_HS], P[P_RW]
    l_wb = a + b
    vx, vy, r = x[IX_VX], x[IX_VY], x[IX_R]
    phi, phid = x[IX_PHI], x[IX_PHI_DOT]
    delta, gam = x[IX_DELTA], x[IX_GAMMA]
    ax_l, ay_l = x[IX_AX_LOAD], x[IX_AY_LOAD]

    # Actuators: amplitude clip of the commands, then rate-limited first-order lags.
    d_cmd = _clip(u[0], -P[P_DMAX], P[P_DMAX])
    g_cmd = _clip(u[1], -P[P_GMAX], P[P_GMAX])
    dx[IX_DELTA] = _clip((d_cmd - delta) / P[P_TAU_D], -P[P_DRATE], P[P_DRATE])
    dx[IX_GAMMA] = _clip((g_cmd - gam) / P[P_TAU_G], -P[P_GRATE], P[P_GRATE])
    aux[AUX_MISC, MISC_DELTA_CMD] = d_cmd
    aux[AUX_MISC, MISC_GAMMA_CMD] = g_cmd

    # Vertical loads: static + pitch (eq. 10, lagged a_x) + roll moment split by roll stiffness
    # + unsprung-mass transfer (lagged a_y). Positive roll (left turn) loads the right wheels.
    fz_f0 = m * G * b / l_wb / 2.0
    fz_r0 = m * G * a / l_wb / 2.0
    dfz_x = m * hcg * ax_l / l_wb / 2.0
    dfz_f = (P[P_KPHI_F] * phi + P[P_CPHI_F] * phid + P[P_MU_F] * rw * ay_l) / tw
    dfz_r = (P[P_KPHI_R] * phi + P[P_CPHI_R] * phid + P[P_MU_R] * rw * ay_l) / tw

    sum_fx = 0.0
    sum_fy = 0.0
    mz = 0.0
    for i in range(4):
        front = i < 2
        left = i % 2 == 0
        xi = a if front else -b
        yi = 0.5 * tw if left else -0.5 * tw
        if front:
            fz = fz_f0 - dfz_x + (-dfz_f if left else dfz_f)
            di = delta
            gi = P[P_RC_F] * phi
        else:
            fz = fz_r0 + dfz_x + (-dfz_r if left else dfz_r)
            di = 0.0
            gi = gam + P[P_RC_R] * phi
        fz = max(fz, 0.0)
        cd, sd = np.cos(di), np.sin(di)
        vcx = vx - r * yi
        vcy = vy + r * xi
        vwx = cd * vcx + sd * vcy
        vwy = -sd * vcx + cd * vcy
        omega = x[IX_OMEGA + i]
        ta = x[IX_TALPHA + i]
        kap = x[IX_KAPPA + i]
        # Transient slip: sigma * d(slip)/dt + |v_x| * slip = slip velocity (no 1/v_x).
        dx[IX_TALPHA + i] = (vwy - abs(vwx) * ta) / P[P_SIG_A]
        dx[IX_KAPPA + i] = (omega * rw - vwx - abs(vwx) * kap) / P[P_SIG_K]

        fx, fy = mf61_forces(TP[i], fz, kap, ta, gi, mu[i])
        # Rolling resistance acts at the contact patch on the body (the wheel sees only fx).
        fxw = fx - P[P_FRR] * fz * np.tanh(vwx / V_RR)
        fxb = cd * fxw - sd * fy
        fyb = sd * fxw + cd * fy
        sum_fx += fxb
        sum_fy += fyb
        mz += xi * fyb - yi * fxb

        # In-wheel motor: envelope clip of command and actual torque, first-order lag.
        tlim = P[P_TMAX] * P[P_WBASE] / max(abs(omega), P[P_WBASE])
        t_act = _clip(x[IX_TORQUE + i], -tlim, tlim)
        dx[IX_TORQUE + i] = (_clip(u[2 + i], -tlim, tlim) - x[IX_TORQUE + i]) / P[P_TAU_M]
        dx[IX_OMEGA + i] = (t_act - rw * fx) / P[P_IW]

        aux[AUX_FX, i] = fx
        aux[AUX_FY, i] = fy
        aux[AUX_FZ, i] = fz
        aux[AUX_ALPHA, i] = np.arctan(ta)
        aux[AUX_KAPPA, i] = kap
        aux[AUX_CAMBER, i] = gi
        aux[AUX_TORQUE, i] = t_act
        aux[AUX_TLIM, i] = tlim

    sum_fx -= P[P_AERO] * vx * abs(vx)

    # Body: longitudinal; lateral coupled with roll (sprung mass on a roll axis at the ground):
    #   m dvy - ms hs ddphi = Fy - m vx r
    #   -ms hs dvy + I_phi ddphi = ms hs vx r + ms g hs sin(phi) - K phi - C dphi
    dvx = sum_fx / m + vy * r
    k_phi = P[P_KPHI_F] + P[P_KPHI_R]
    c_phi = P[P_CPHI_F] + P[P_CPHI_R]
    i_phi = P[P_IPHI]
    c = ms * hs
    rhs1 = sum_fy - m * vx * r
    rhs2 = c * vx * r + c * G * np.sin(phi) - k_phi * phi - c_phi * phid
    det = m * i_phi - c * c
    dvy = (i_phi * rhs1 + c * rhs2) / det
    ddphi = (c * rhs1 + m * rhs2) / det

    cpsi, spsi = np.cos(x[IX_PSI]), np.sin(x[IX_PSI])
    dx[IX_X] = vx * cpsi - vy * spsi
    dx[IX_Y] = vx * spsi + vy * cpsi
    dx[IX_PSI] = r
    dx[IX_VX] = dvx
    dx[IX_VY] = dvy
    dx[IX_R] = mz / P[P_IZ]
    dx[IX_PHI] = phid
    dx[IX_PHI_DOT] = ddphi
    ax = dvx - vy * r
    ay = dvy + vx * r
    dx[IX_AX_LOAD] = (ax - ax_l) / P[P_TAU_LOAD]
    dx[IX_AY_LOAD] = (ay - ay_l) / P[P_TAU_LOAD]
    aux[AUX_MISC, MISC_AX] = ax
    aux[AUX_MISC, MISC_AY] = ay


# Layout of the packed road friction vector read by contact_mu (filled by road.RoadFriction).
R_MU, R_STEP_X, R_STEP_MU, R_SPLIT_X0, R_SPLIT_X1, R_MU_LEFT, R_MU_RIGHT = range(7)
N_ROAD = 7


@numba.njit(cache=True)
def contact_mu(x: np.ndarray, P: np.ndarray, road: np.ndarray, line_x: np.ndarray,
               line_y: np.ndarray, mu: np.ndarray) -> None:
    """Road friction under each wheel's contact point, written into ``mu`` (4,).

    The contact points are the wheel positions of the chassis (a, -b, +-tw/2) at the pose of
    ``x``. Base friction ``road[R_MU]``; from ground X >= ``road[R_STEP_X]`` on the step's value;
    inside ``road[R_SPLIT_X0] <= X <= road[R_SPLIT_X1]`` the split section's value left or right
    of the line ``Y = interp(X, line_x, line_y)`` (on the line: left). The split section wins
    over the step where both apply. Absent parts carry +inf / -inf bounds and never match.
    """
    a, b, tw = P[P_A], P[P_B], P[P_TW]
    cpsi, spsi = np.cos(x[IX_PSI]), np.sin(x[IX_PSI])
    for i in range(4):
        xi = a if i < 2 else -b
        yi = 0.5 * tw if i % 2 == 0 else -0.5 * tw
        gx = x[IX_X] + xi * cpsi - yi * spsi
        gy = x[IX_Y] + xi * spsi + yi * cpsi
        m = road[R_STEP_MU] if gx >= road[R_STEP_X] else road[R_MU]
        if road[R_SPLIT_X0] <= gx <= road[R_SPLIT_X1]:
            m = road[R_MU_LEFT] if gy >= np.interp(gx, line_x, line_y) else road[R_MU_RIGHT]
        mu[i] = m


@numba.njit(cache=True)
def deriv(x: np.ndarray, u: np.ndarray, P: np.ndarray, TP: np.ndarray,
          mu: np.ndarray) -> np.ndarray:
    """State derivative dx/dt, shape (NX,)."""
    dx = np.empty(NX)
    aux = np.empty((N_AUX, 4))
    evaluate(x, u, P, TP, mu, dx, aux)
    return dx


@numba.njit(cache=True)
def rk4_step(x: np.ndarray, u: np.ndarray, P: np.ndarray, TP: np.ndarray, mu: np.ndarray,
             dt: float) -> np.ndarray:
    """One classical Runge-Kutta 4 step of length ``dt`` [s] with ``u`` held; returns x(t+dt)."""
    aux = np.empty((N_AUX, 4))
    k1 = np.empty(NX)
    k2 = np.empty(NX)
    k3 = np.empty(NX)
    k4 = np.empty(NX)
    evaluate(x, u, P, TP, mu, k1, aux)
    evaluate(x + 0.5 * dt * k1, u, P, TP, mu, k2, aux)
    evaluate(x + 0.5 * dt * k2, u, P, TP, mu, k3, aux)
    evaluate(x + dt * k3, u, P, TP, mu, k4, aux)
    return x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


@numba.njit(cache=True)
def simulate(x0: np.ndarray, U: np.ndarray, P: np.ndarray, TP: np.ndarray, mu: np.ndarray,
             dt: float) -> np.ndarray:
    """Integrate from ``x0`` with input U[k] held over step k; returns X, shape (n + 1, NX)."""
    n = U.shape[0]
    X = np.empty((n + 1, NX))
    X[0] = x0
    for k in range(n):
        X[k + 1] = rk4_step(X[k], U[k], P, TP, mu, dt)
    return X


@numba.njit(cache=True)
def rk4_into(x: np.ndarray, u: np.ndarray, P: np.ndarray, TP: np.ndarray, mu: np.ndarray,
             dt: float, ws: np.ndarray, aux: np.ndarray) -> None:
    """:func:`rk4_step` in place (``x`` becomes x(t+dt)), without its temporary arrays.

    The same operations element by element, so the result is bit for bit rk4_step's (tested);
    ``ws`` (5, NX) and ``aux`` (N_AUX, 4) are scratch space. For loops over many steps (the
    optimal-tracking rollouts, arc_tvc_sim.core.rollout).
    """
    k1, k2, k3, k4, xs = ws[0], ws[1], ws[2], ws[3], ws[4]
    h = 0.5 * dt
    evaluate(x, u, P, TP, mu, k1, aux)
    for i in range(NX):
        xs[i] = x[i] + h * k1[i]
    evaluate(xs, u, P, TP, mu, k2, aux)
    for i in range(NX):
        xs[i] = x[i] + h * k2[i]
    evaluate(xs, u, P, TP, mu, k3, aux)
    for i in range(NX):
        xs[i] = x[i] + dt * k3[i]
    evaluate(xs, u, P, TP, mu, k4, aux)
    c = dt / 6.0
    for i in range(NX):
        x[i] = x[i] + c * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])

