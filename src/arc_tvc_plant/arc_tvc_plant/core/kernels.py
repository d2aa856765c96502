"""Numba kernels of the plant: the MF 6.1 tire and the vehicle derivative, in one module.

All compiled code lives here on purpose: numba's on-disk cache (``cache=True``) is invalidated
only when the file of the cached function changes, not when a module it reads globals from does.
Keeping the packed-array layouts (``PACK_ORDER``/``_K_*``, ``P_*``, ``IX_*``) and every jitted
function in this one file means any edit of a layout recompiles everything that depends on it.
Python-facing wrappers: :mod:`arc_tvc_plant.core.tire`, :mod:`arc_tvc_plant.core.dynamics`.
"""

from __future__ import annotations

import numpy as np

from arc_tvc_core.aot import kernel_decorator
from arc_tvc_core.vehicle import G  # numba freezes it into the kernels at compile time


def _numba_jit(**options):
    import numba  # only without a current ahead-of-time build of this file

    return numba.njit(cache=True, **options)


kernel, AHEAD_OF_TIME = kernel_decorator(__file__, _numba_jit)
"""``@kernel()``: the compiled function of the ahead-of-time build of this file, else numba's
JIT (:mod:`arc_tvc_core.aot`)."""

# Order of the packed tire vector read by mf61_forces (indices _K_<name> below): coefficients,
# scaling factors and the digressive friction factor A_MU of the tire file.
PACK_ORDER = (
    'FNOMIN', 'UNLOADED_RADIUS', 'PCX1', 'PDX1', 'PDX2', 'PEX1', 'PEX2', 'PEX3', 'PEX4', 'PKX1',
    'PKX2', 'PKX3', 'PHX1', 'PHX2', 'PVX1', 'PVX2', 'RBX1', 'RBX2', 'RBX3', 'RCX1', 'RHX1', 'PCY1',
    'PDY1', 'PDY2', 'PDY3', 'PEY1', 'PEY2', 'PEY3', 'PEY4', 'PKY1', 'PKY2', 'PKY3', 'PKY4', 'PKY5',
    'PKY6', 'PKY7', 'PHY1', 'PHY2', 'PVY1', 'PVY2', 'PVY3', 'PVY4', 'RBY1', 'RBY2', 'RBY3', 'RBY4',
    'RCY1', 'RHY1', 'RVY1', 'RVY2', 'RVY3', 'RVY4', 'RVY5', 'RVY6', 'QBZ1', 'QBZ2', 'QBZ3', 'QBZ5',
    'QBZ6', 'QBZ9', 'QBZ10', 'QCZ1', 'QDZ1', 'QDZ2', 'QDZ3', 'QDZ4', 'QDZ6', 'QDZ7', 'QDZ8',
    'QDZ9', 'QDZ10', 'QDZ11', 'QEZ1', 'QEZ2', 'QEZ3', 'QEZ4', 'QEZ5', 'QHZ1', 'QHZ2', 'QHZ3',
    'QHZ4', 'SSZ1', 'SSZ2', 'SSZ3', 'SSZ4', 'LFZO', 'LMUX', 'LMUY', 'LCX', 'LKX', 'LEX', 'LHX',
    'LVX', 'LCY', 'LKY', 'LKYC', 'LEY', 'LHY', 'LVY', 'LXAL', 'LYKA', 'LVYKA', 'LTR', 'LRES', 'LS',
    'LKZC', 'A_MU',
)
(_K_FNOMIN, _K_UNLOADED_RADIUS, _K_PCX1, _K_PDX1, _K_PDX2, _K_PEX1, _K_PEX2, _K_PEX3, _K_PEX4,
 _K_PKX1, _K_PKX2, _K_PKX3, _K_PHX1, _K_PHX2, _K_PVX1, _K_PVX2, _K_RBX1, _K_RBX2, _K_RBX3, _K_RCX1,
 _K_RHX1, _K_PCY1, _K_PDY1, _K_PDY2, _K_PDY3, _K_PEY1, _K_PEY2, _K_PEY3, _K_PEY4, _K_PKY1, _K_PKY2,
 _K_PKY3, _K_PKY4, _K_PKY5, _K_PKY6, _K_PKY7, _K_PHY1, _K_PHY2, _K_PVY1, _K_PVY2, _K_PVY3, _K_PVY4,
 _K_RBY1, _K_RBY2, _K_RBY3, _K_RBY4, _K_RCY1, _K_RHY1, _K_RVY1, _K_RVY2, _K_RVY3, _K_RVY4, _K_RVY5,
 _K_RVY6, _K_QBZ1, _K_QBZ2, _K_QBZ3, _K_QBZ5, _K_QBZ6, _K_QBZ9, _K_QBZ10, _K_QCZ1, _K_QDZ1,
 _K_QDZ2, _K_QDZ3, _K_QDZ4, _K_QDZ6, _K_QDZ7, _K_QDZ8, _K_QDZ9, _K_QDZ10, _K_QDZ11, _K_QEZ1,
 _K_QEZ2, _K_QEZ3, _K_QEZ4, _K_QEZ5, _K_QHZ1, _K_QHZ2, _K_QHZ3, _K_QHZ4, _K_SSZ1, _K_SSZ2, _K_SSZ3,
 _K_SSZ4, _K_LFZO, _K_LMUX, _K_LMUY, _K_LCX, _K_LKX, _K_LEX, _K_LHX, _K_LVX, _K_LCY, _K_LKY,
 _K_LKYC, _K_LEY, _K_LHY, _K_LVY, _K_LXAL, _K_LYKA, _K_LVYKA, _K_LTR, _K_LRES, _K_LS, _K_LKZC,
 _K_A_MU) = range(len(PACK_ORDER))
N_PACK = len(PACK_ORDER)

# Layout of the packed chassis vector P (filled by params.pack_plant).
(P_M, P_MS, P_A, P_B, P_TW, P_HCG, P_HS, P_RW, P_IZ, P_IPHI, P_KPHI_F, P_KPHI_R, P_CPHI_F,
 P_CPHI_R, P_MU_F, P_MU_R, P_IW, P_AERO, P_FRR, P_RC_F, P_RC_R, P_SIG_A, P_SIG_K, P_TAU_LOAD,
 P_TAU_D, P_TAU_G, P_TAU_M, P_DMAX, P_DRATE, P_GMAX, P_GRATE, P_TMAX, P_WBASE, P_SL_ON,
 P_SL_KAPPA, P_SL_BAND, P_SL_VMIN) = range(37)
N_P = 37

# Layout of the environment vector read by evaluate (filled by the Plant, environment.py):
# road gradient dz/dX, dz/dY under the car (held over a step) and the wind in the ground frame.
ENV_SLOPE_X, ENV_SLOPE_Y, ENV_WIND_X, ENV_WIND_Y = range(4)
N_ENV = 4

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
(AUX_FX, AUX_FY, AUX_MZ, AUX_FZ, AUX_ALPHA, AUX_KAPPA, AUX_CAMBER, AUX_TORQUE, AUX_TLIM,
 AUX_MISC) = range(10)
N_AUX = 10
# Columns of the AUX_MISC row.
MISC_DELTA_CMD, MISC_GAMMA_CMD, MISC_AX, MISC_AY = range(4)

V_RR = 0.5
"""Speed [m/s] over which rolling resistance fades in (tanh), so it never pushes backward."""


@kernel(inline='always')
def _sgn(x: float) -> float:
    return 1.0 if x >= 0.0 else -1.0


@kernel()
def mf61_forces(p: np.ndarray, fz: float, kappa: float, tan_alpha: float, gamma: float,
                mu: float) -> tuple[float, float, float]:
    """Steady-state MF 6.1 tire forces and aligning moment, combined slip, ISO signs.

    The one implementation (module docstring of :mod:`arc_tvc_plant.core.tire`). Forward
    running is assumed (V_cx > 0: sgn(V_cx) = 1, cos'(alpha) = cos(alpha)).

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
    mz : float
        Aligning moment about the road normal through the contact centre [N*m] (positive
        counter-clockwise seen from above: a positive slip angle gives a positive moment).
    """
    if fz <= 0.0:
        return 0.0, 0.0, 0.0
    fz0 = p[_K_FNOMIN] * p[_K_LFZO]
    dfz = (fz - fz0) / fz0
    sg = np.sin(gamma)
    a_mu = p[_K_A_MU]
    lmux = mu * p[_K_LMUX] / p[_K_PDX1]
    lmuy = mu * p[_K_LMUY] / abs(p[_K_PDY1])
    lmuy_p = a_mu * lmuy / (1.0 + (a_mu - 1.0) * lmuy)
    lmux_p = a_mu * lmux / (1.0 + (a_mu - 1.0) * lmux)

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
    fx = gxa * fx0
    fy = gyk * fy0 + svyk

    # Aligning moment (4.E31-4.E49 pure, 4.E71-4.E78 combined): M_z = -t F'_y + M_zr + s F_x.
    # F'_y is the side force without camber (4.E74): camber acts through M_zr and the trail.
    if p[_K_PKY5] == 0.0:
        kya_0 = kya / (1.0 - p[_K_PKY3] * abs(sg))   # the same K_ya without its camber terms
    else:
        kya_0 = (p[_K_PKY1] * fz0 * np.sin(p[_K_PKY4] * np.arctan(fz / (p[_K_PKY2] * fz0)))
                 * p[_K_LKY])
    ay_0 = tan_alpha + (p[_K_PHY1] + p[_K_PHY2] * dfz) * p[_K_LHY]
    dy_0 = (p[_K_PDY1] + p[_K_PDY2] * dfz) * lmuy * fz
    ey_0 = min((p[_K_PEY1] + p[_K_PEY2] * dfz) * (1.0 - p[_K_PEY3] * _sgn(ay_0)) * p[_K_LEY], 1.0)
    ba_0 = kya_0 / (cy * dy_0) * ay_0
    fy0_0 = dy_0 * np.sin(cy * np.arctan(ba_0 - ey_0 * (ba_0 - np.arctan(ba_0)))) \
        + fz * (p[_K_PVY1] + p[_K_PVY2] * dfz) * p[_K_LVY] * lmuy_p
    r0 = p[_K_UNLOADED_RADIUS]
    cos_a = 1.0 / np.sqrt(1.0 + tan_alpha * tan_alpha)
    at = tan_alpha + p[_K_QHZ1] + p[_K_QHZ2] * dfz + (p[_K_QHZ3] + p[_K_QHZ4] * dfz) * sg
    ar = tan_alpha + shy + svy / kya
    kk = (kxk / kya * kappa) ** 2
    at_eq = np.sqrt(at * at + kk) * _sgn(at)
    ar_eq = np.sqrt(ar * ar + kk)    # M_zr is even in alpha_r: its sign is not needed
    bt = (p[_K_QBZ1] + p[_K_QBZ2] * dfz + p[_K_QBZ3] * dfz * dfz) \
        * (1.0 + p[_K_QBZ5] * abs(sg) + p[_K_QBZ6] * sg * sg) * p[_K_LKY] / lmuy
    ct = p[_K_QCZ1]
    dt = fz * r0 / fz0 * (p[_K_QDZ1] + p[_K_QDZ2] * dfz) \
        * (1.0 + p[_K_QDZ3] * abs(sg) + p[_K_QDZ4] * sg * sg) * p[_K_LTR]
    et = (p[_K_QEZ1] + p[_K_QEZ2] * dfz + p[_K_QEZ3] * dfz * dfz) \
        * (1.0 + (p[_K_QEZ4] + p[_K_QEZ5] * sg) * (2.0 / np.pi) * np.arctan(bt * ct * at))
    et = min(et, 1.0)
    bta = bt * at_eq
    trail = dt * np.cos(ct * np.arctan(bta - et * (bta - np.arctan(bta)))) * cos_a
    br = p[_K_QBZ9] * p[_K_LKY] / lmuy + p[_K_QBZ10] * by * cy
    dr = fz * r0 * ((p[_K_QDZ6] + p[_K_QDZ7] * dfz) * p[_K_LRES]
                    + ((p[_K_QDZ8] + p[_K_QDZ9] * dfz) + (p[_K_QDZ10] + p[_K_QDZ11] * dfz)
                       * abs(sg)) * sg * p[_K_LKZC]) * lmuy * cos_a
    mzr = dr / np.sqrt(1.0 + (br * ar_eq) ** 2)   # D_r cos(C_r arctan(B_r alpha_r,eq)), C_r = 1
    s = r0 * (p[_K_SSZ1] + p[_K_SSZ2] * fy / fz0 + (p[_K_SSZ3] + p[_K_SSZ4] * dfz) * sg) \
        * p[_K_LS]
    mz = -trail * gyk * fy0_0 + mzr + s * fx
    return fx, fy, mz


@kernel()
def _forces_flat(p, fz, kappa, tan_alpha, gamma, mu, fx, fy, mz):
    for i in range(fz.size):
        fx[i], fy[i], mz[i] = mf61_forces(p, fz[i], kappa[i], tan_alpha[i], gamma[i], mu[i])


@kernel(inline='always')
def _clip(v: float, lo: float, hi: float) -> float:
    return min(max(v, lo), hi)


@kernel()
def evaluate(x: np.ndarray, u: np.ndarray, P: np.ndarray, TP: np.ndarray, mu: np.ndarray,
             env: np.ndarray, dx: np.ndarray, aux: np.ndarray) -> None:
    """Write the state derivative into ``dx`` (NX,) and per-wheel outputs into ``aux``.

    ``env`` (N_ENV,) is the road gradient under the car and the wind (``ENV_*`` layout).
    ``aux`` has shape (N_AUX, 4): tire forces fx, fy in the wheel frame [N], aligning moments
    mz [N*m], loads fz [N], slip angle [rad], slip ratio, inclination angle [rad], applied
    motor torque and motor torque limit [N*m] per wheel, and (row AUX_MISC) the clipped steer
    and camber commands and the specific force f_x, f_y at the CG in body axes as an
    accelerometer reads it [m/s^2] (kinematic acceleration minus gravity in the road plane).
    """
    m, ms, a, b = P[P_M], P[P_MS], P[P_A], P[P_B]
    tw, hcg, hs, rw = P[P_TW], P[P_HCG], P[P_HS], P[P_RW]
    l_wb = a + b
    vx, vy, r = x[IX_VX], x[IX_VY], x[IX_R]
    phi, phid = x[IX_PHI], x[IX_PHI_DOT]
    delta, gam = x[IX_DELTA], x[IX_GAMMA]
    ax_l, ay_l = x[IX_AX_LOAD], x[IX_AY_LOAD]
    cpsi, spsi = np.cos(x[IX_PSI]), np.sin(x[IX_PSI])

    # Gravity on the road plane of gradient (dz/dX, dz/dY) = (sx, sy) under the car, body axes:
    # g_x along the heading, g_y across it (both in the road plane), g_n along the road normal.
    sx, sy = env[ENV_SLOPE_X], env[ENV_SLOPE_Y]
    s_long = sx * cpsi + sy * spsi
    s_lat = sy * cpsi - sx * spsi
    n_long = np.sqrt(1.0 + s_long * s_long)
    n_road = np.sqrt(1.0 + sx * sx + sy * sy)
    g_x = -G * s_long / n_long
    g_y = -G * s_lat / (n_road * n_long)
    g_n = G / n_road

    # Actuators: amplitude clip of the commands, then rate-limited first-order lags.
    d_cmd = _clip(u[0], -P[P_DMAX], P[P_DMAX])
    g_cmd = _clip(u[1], -P[P_GMAX], P[P_GMAX])
    dx[IX_DELTA] = _clip((d_cmd - delta) / P[P_TAU_D], -P[P_DRATE], P[P_DRATE])
    dx[IX_GAMMA] = _clip((g_cmd - gam) / P[P_TAU_G], -P[P_GRATE], P[P_GRATE])
    aux[AUX_MISC, MISC_DELTA_CMD] = d_cmd
    aux[AUX_MISC, MISC_GAMMA_CMD] = g_cmd

    # Vertical loads: static (normal gravity) + pitch (eq. 10, lagged f_x) + roll moment split by
    # roll stiffness + unsprung-mass transfer (lagged f_y). Positive roll loads the right wheels.
    fz_f0 = m * g_n * b / l_wb / 2.0
    fz_r0 = m * g_n * a / l_wb / 2.0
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

        fx, fy, mzi = mf61_forces(TP[i], fz, kap, ta, gi, mu[i])
        # Rolling resistance acts at the contact patch on the body (the wheel sees only fx).
        fxw = fx - P[P_FRR] * fz * np.tanh(vwx / V_RR)
        fxb = cd * fxw - sd * fy
        fyb = sd * fxw + cd * fy
        sum_fx += fxb
        sum_fy += fyb
        # The aligning moment is about the road normal: the same in wheel and body axes.
        mz += xi * fyb - yi * fxb + mzi

        # In-wheel motor: envelope clip of command and actual torque, first-order lag; with the
        # inverter's slip limiter, the command is cut over kappa_max of the wheel's own slip.
        tlim = P[P_TMAX] * P[P_WBASE] / max(abs(omega), P[P_WBASE])
        lo, hi = -tlim, tlim
        if P[P_SL_ON] != 0.0:
            slip = (omega * rw - vwx) / max(abs(vwx), P[P_SL_VMIN])
            cut = (abs(slip) - P[P_SL_KAPPA]) / P[P_SL_BAND]
            if cut > 0.0:
                if slip > 0.0:
                    hi = tlim * max(1.0 - cut, 0.0)
                else:
                    lo = -tlim * max(1.0 - cut, 0.0)
        t_act = _clip(x[IX_TORQUE + i], -tlim, tlim)
        dx[IX_TORQUE + i] = (_clip(u[2 + i], lo, hi) - x[IX_TORQUE + i]) / P[P_TAU_M]
        dx[IX_OMEGA + i] = (t_act - rw * fx) / P[P_IW]

        aux[AUX_FX, i] = fx
        aux[AUX_FY, i] = fy
        aux[AUX_MZ, i] = mzi
        aux[AUX_FZ, i] = fz
        aux[AUX_ALPHA, i] = np.arctan(ta)
        aux[AUX_KAPPA, i] = kap
        aux[AUX_CAMBER, i] = gi
        aux[AUX_TORQUE, i] = t_act
        aux[AUX_TLIM, i] = tlim

    # Drag on the longitudinal air speed (relative to the wind); no aerodynamic side force.
    u_air = vx - (env[ENV_WIND_X] * cpsi + env[ENV_WIND_Y] * spsi)
    sum_fx -= P[P_AERO] * u_air * abs(u_air)
    sum_fx += m * g_x

    # Body: longitudinal; lateral coupled with roll (sprung mass on a roll axis at the ground):
    #   m dvy - ms hs ddphi = Fy - m vx r + m g_y
    #   -ms hs dvy + I_phi ddphi = ms hs (vx r - g_y) + ms g_n hs sin(phi) - K phi - C dphi
    dvx = sum_fx / m + vy * r
    k_phi = P[P_KPHI_F] + P[P_KPHI_R]
    c_phi = P[P_CPHI_F] + P[P_CPHI_R]
    i_phi = P[P_IPHI]
    c = ms * hs
    rhs1 = sum_fy - m * vx * r + m * g_y
    rhs2 = c * vx * r + c * g_n * np.sin(phi) - k_phi * phi - c_phi * phid - c * g_y
    det = m * i_phi - c * c
    dvy = (i_phi * rhs1 + c * rhs2) / det
    ddphi = (c * rhs1 + m * rhs2) / det

    dx[IX_X] = vx * cpsi - vy * spsi
    dx[IX_Y] = vx * spsi + vy * cpsi
    dx[IX_PSI] = r
    dx[IX_VX] = dvx
    dx[IX_VY] = dvy
    dx[IX_R] = mz / P[P_IZ]
    dx[IX_PHI] = phid
    dx[IX_PHI_DOT] = ddphi
    # Specific force (what loads the wheels and what an accelerometer reads).
    f_x = dvx - vy * r - g_x
    f_y = dvy + vx * r - g_y
    dx[IX_AX_LOAD] = (f_x - ax_l) / P[P_TAU_LOAD]
    dx[IX_AY_LOAD] = (f_y - ay_l) / P[P_TAU_LOAD]
    aux[AUX_MISC, MISC_AX] = f_x
    aux[AUX_MISC, MISC_AY] = f_y


# Layout of the packed road friction vector read by contact_mu (filled by road.RoadFriction).
R_MU, R_STEP_X, R_STEP_MU, R_SPLIT_X0, R_SPLIT_X1, R_MU_LEFT, R_MU_RIGHT = range(7)
N_ROAD = 7


@kernel()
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


@kernel()
def road_slopes(x: np.ndarray, grade_x: np.ndarray, grade: np.ndarray, bank_x: np.ndarray,
                bank: np.ndarray, env: np.ndarray) -> None:
    """Road gradient under the CG of ``x`` into ``env[ENV_SLOPE_X]``, ``env[ENV_SLOPE_Y]``.

    Grade and bank angles [rad] are linear in ground X between their points (``grade_x``,
    ``bank_x``, increasing) and constant beyond the ends; the gradient is their tangent.
    """
    env[ENV_SLOPE_X] = np.tan(np.interp(x[IX_X], grade_x, grade))
    env[ENV_SLOPE_Y] = np.tan(np.interp(x[IX_X], bank_x, bank))


@kernel()
def deriv(x: np.ndarray, u: np.ndarray, P: np.ndarray, TP: np.ndarray, mu: np.ndarray,
          env: np.ndarray) -> np.ndarray:
    """State derivative dx/dt, shape (NX,)."""
    dx = np.empty(NX)
    aux = np.empty((N_AUX, 4))
    evaluate(x, u, P, TP, mu, env, dx, aux)
    return dx


@kernel()
def rk4_step(x: np.ndarray, u: np.ndarray, P: np.ndarray, TP: np.ndarray, mu: np.ndarray,
             env: np.ndarray, dt: float) -> np.ndarray:
    """One classical Runge-Kutta 4 step of length ``dt`` [s] with ``u`` held; returns x(t+dt)."""
    aux = np.empty((N_AUX, 4))
    k1 = np.empty(NX)
    k2 = np.empty(NX)
    k3 = np.empty(NX)
    k4 = np.empty(NX)
    evaluate(x, u, P, TP, mu, env, k1, aux)
    evaluate(x + 0.5 * dt * k1, u, P, TP, mu, env, k2, aux)
    evaluate(x + 0.5 * dt * k2, u, P, TP, mu, env, k3, aux)
    evaluate(x + dt * k3, u, P, TP, mu, env, k4, aux)
    return x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


@kernel()
def simulate(x0: np.ndarray, U: np.ndarray, P: np.ndarray, TP: np.ndarray, mu: np.ndarray,
             env: np.ndarray, dt: float) -> np.ndarray:
    """Integrate from ``x0`` with input U[k] held over step k; returns X, shape (n + 1, NX).

    Friction ``mu`` and environment ``env`` are held over the whole run (no road map).
    """
    n = U.shape[0]
    X = np.empty((n + 1, NX))
    X[0] = x0
    for k in range(n):
        X[k + 1] = rk4_step(X[k], U[k], P, TP, mu, env, dt)
    return X


@kernel()
def rk4_into(x: np.ndarray, u: np.ndarray, P: np.ndarray, TP: np.ndarray, mu: np.ndarray,
             env: np.ndarray, dt: float, ws: np.ndarray, aux: np.ndarray) -> None:
    """:func:`rk4_step` in place (``x`` becomes x(t+dt)), without its temporary arrays.

    The same operations element by element, so the result is bit for bit rk4_step's (tested);
    ``ws`` (5, NX) and ``aux`` (N_AUX, 4) are scratch space. For loops over many steps (the
    optimal-tracking rollouts, arc_tvc_sim.core.rollout).
    """
    k1, k2, k3, k4, xs = ws[0], ws[1], ws[2], ws[3], ws[4]
    h = 0.5 * dt
    evaluate(x, u, P, TP, mu, env, k1, aux)
    for i in range(NX):
        xs[i] = x[i] + h * k1[i]
    evaluate(xs, u, P, TP, mu, env, k2, aux)
    for i in range(NX):
        xs[i] = x[i] + h * k2[i]
    evaluate(xs, u, P, TP, mu, env, k3, aux)
    for i in range(NX):
        xs[i] = x[i] + dt * k3[i]
    evaluate(xs, u, P, TP, mu, env, k4, aux)
    c = dt / 6.0
    for i in range(NX):
        x[i] = x[i] + c * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])



_V, _M = 'float64[::1]', 'float64[:, ::1]'
_STATE = f'{_V}, {_V}, {_V}, {_M}, {_V}, {_V}'      # x, u, P, TP, mu, env
AOT_SIGNATURES = {
    'mf61_forces': f'UniTuple(float64, 3)({_V}, float64, float64, float64, float64, float64)',
    '_forces_flat': f'void({", ".join([_V] * 9)})',
    'evaluate': f'void({_STATE}, {_V}, {_M})',
    'contact_mu': f'void({", ".join([_V] * 6)})',
    'road_slopes': f'void({", ".join([_V] * 6)})',
    'deriv': f'{_V}({_STATE})',
    'rk4_step': f'{_V}({_STATE}, float64)',
    'simulate': f'{_M}({_V}, {_M}, {_V}, {_M}, {_V}, {_V}, float64)',
    'rk4_into': f'void({_STATE}, float64, {_M}, {_M})',
}
"""The functions Python calls, with their numba signatures: what :func:`arc_tvc_core.aot.build`
compiles ahead of time (C-contiguous float64 arrays, as the plant allocates them)."""
