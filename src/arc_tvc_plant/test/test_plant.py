"""Vehicle-level physics of the plant against analytic references (bicycle model, eq. 10)."""

import math

import numpy as np
import pytest

from arc_tvc_core.config import ConfigError
from arc_tvc_core.vehicle import G, motor_torque_limit
from arc_tvc_plant.core import dynamics as dyn
from arc_tvc_plant.core.params import default_plant_file, load_plant_params, pack_plant
from arc_tvc_plant.core.plant import Plant
from arc_tvc_plant.core.tire import aligning_moment


@pytest.fixture(scope='module')
def params():
    return load_plant_params()


@pytest.fixture(scope='module')
def plant(params):
    p = Plant(params, mu=0.85)
    p.reset(20.0)
    p.step(np.zeros(6))  # compile (or load from the numba cache) once per session
    return p


def _aligning_stiffness(params):
    """Axle aligning-moment derivatives of the tires at static load, alpha = gamma = 0 (ISO).

    Returns dM_z/dalpha front, rear [N*m/rad] (positive) and dM_z/dgamma rear [N*m/rad].
    """
    fz = params.vehicle.static_loads()
    h = 1e-6

    def slope(tire, load, **kw):
        args = {'kappa': 0.0, 'alpha': 0.0, 'gamma': 0.0}
        hi, lo = dict(args), dict(args)
        (name,) = kw
        hi[name], lo[name] = h, -h
        return 2.0 * (aligning_moment(tire, load, mu=0.85, **hi)
                      - aligning_moment(tire, load, mu=0.85, **lo)) / (2.0 * h)

    return (slope(params.tire_front, fz[0], alpha=1), slope(params.tire_rear, fz[2], alpha=1),
            slope(params.tire_rear, fz[2], gamma=1))


def _bicycle(params, u_speed):
    """Linear model of eqs. 14-15 with Table 1 data: A (2x2), B (2x3) for [delta, gamma, Mz].

    The yaw moment includes the tires' linear aligning moments (pneumatic trail and camber
    torque): the paper's model has none, the plant has them (docs/plant.md).
    """
    v = params.vehicle
    m, a, b, cf, cr, cg, iz = v.m, v.a, v.b, v.C_f, v.C_r, v.camber_force_gain, v.I_z
    cmf, cmr, cmg = _aligning_stiffness(params)
    # Yaw moment per slip angle (SAE slip angles of eqs. 14-15: M_z = -C_Malpha alpha_SAE).
    yf, yr = a * cf - cmf, b * cr + cmr
    A = np.array([[-(cf + cr) / (m * u_speed), -(a * cf - b * cr) / (m * u_speed ** 2) - 1.0],
                  [-(yf - yr) / iz, -(a * yf + b * yr) / (iz * u_speed)]])
    # ISO axes: the camber thrust is camber_force_gain * gamma (eqs. 14-15 hold in SAE axes).
    B = np.array([[cf / (m * u_speed), cg / (m * u_speed), 0.0],
                  [yf / iz, (-b * cg + cmg) / iz, 1.0 / iz]])
    return A, B


def _steady_bicycle_r(params, u_speed, inputs):
    A, B = _bicycle(params, u_speed)
    return np.linalg.solve(A, -B @ np.asarray(inputs))[1]


def _hold(plant, v_target, seconds, delta=0.0, gamma=0.0, dtorque=0.0, gain=300.0):
    """Drive with a speed P-controller on all four motors, plus +-dtorque right/left."""
    u = np.zeros(6)
    for _ in range(round(seconds / plant.dt)):
        t_drive = gain * (v_target - plant.measure().vx)
        u[:] = (delta, gamma, t_drive - dtorque, t_drive + dtorque, t_drive - dtorque,
                t_drive + dtorque)
        plant.step(u)
    return u


@pytest.mark.parametrize('kmh', [80.0, 120.0])
def test_iso4138_low_ay_yaw_rate_gain_matches_linear_bicycle_within_5_percent(
        params, plant, kmh):
    v_target = kmh / 3.6
    delta = 0.003  # road wheel; a_y <= 0.1 g at these speeds
    plant.reset(v_target)
    _hold(plant, v_target, 6.0, delta=delta)
    meas = plant.measure()
    assert meas.ay < 0.1 * G
    r_ref = _steady_bicycle_r(params, meas.vx, [delta, 0.0, 0.0])
    assert meas.r / r_ref == pytest.approx(1.0, abs=0.05)
    assert meas.ay == pytest.approx(meas.vx * meas.r, rel=1e-3)  # steady: dvy/dt = 0


def test_max_steady_lateral_acceleration_on_dry_road_is_between_075_and_095_g(plant):
    v_target = 80.0 / 3.6
    plant.reset(v_target)
    plant.set_mu(0.85)
    u = np.zeros(6)
    ay = []
    rate = math.radians(0.5)  # slow steer ramp (quasi-steady, ISO 4138 constant speed)
    for k in range(16000):
        meas = plant.measure()
        t_drive = 300.0 * (v_target - meas.vx)
        u[:] = (rate * k * plant.dt, 0.0, t_drive, t_drive, t_drive, t_drive)
        plant.step(u)
        ay.append(meas.ay)
    ay_smooth = np.convolve(ay, np.ones(200) / 200, mode='valid')
    assert 0.75 * G <= ay_smooth.max() <= 0.95 * G


def test_straight_coasting_stays_straight_and_decelerates_by_drag_and_rolling_resistance(
        params, plant):
    v0 = 100.0 / 3.6
    plant.reset(v0, x0=5.0, y0=-2.0, psi0=0.3)
    a0 = plant.measure().ax
    c, v = params.chassis, params.vehicle

    def resistance(speed):
        return 0.5 * c.rho_air * c.CdA * speed ** 2 + params.f_rr * v.m * G

    # At t = 0 the tires carry no force yet: the body alone decelerates.
    assert -a0 == pytest.approx(resistance(v0) / v.m, rel=1e-9)
    for _ in range(1000):
        plant.step(np.zeros(6))
    # Sustained: the tires also decelerate the spinning wheels, m + 4 I_w / r_w^2 (2.9 % more).
    meas = plant.measure()
    m_eff = v.m + 4.0 * c.I_w / v.r_w ** 2
    assert -meas.ax == pytest.approx(resistance(meas.vx) / m_eff, rel=1e-4)
    for _ in range(4000):
        plant.step(np.zeros(6))
    meas = plant.measure()
    assert abs(meas.r) < 1e-12 and abs(meas.vy) < 1e-12
    # On its initial heading: no lateral drift.
    lateral = -(meas.x - 5.0) * math.sin(0.3) + (meas.y + 2.0) * math.cos(0.3)
    assert abs(lateral) < 1e-9
    assert meas.vx < v0


def test_reset_is_an_equilibrium_of_wheels_and_loads(params, plant):
    plant.reset(30.0)
    meas = plant.measure()
    truth = plant.truth()
    np.testing.assert_allclose(meas.omega, 30.0 / params.vehicle.r_w)
    np.testing.assert_allclose(truth.fx, 0.0, atol=1e-9)
    np.testing.assert_allclose(truth.fz.sum(), params.vehicle.m * G, rtol=1e-12)
    # The only load transfer is the one of the coasting deceleration (eq. 10, second term).
    v = params.vehicle
    dfz = v.m * v.h_cg * meas.ax / v.l / 2.0
    np.testing.assert_allclose(truth.fz, v.static_loads() + np.array([-1, -1, 1, 1]) * dfz)
    assert meas.t == 0.0 and meas.beta == 0.0


def test_differential_torque_gives_yaw_moment_track_half_times_dfx(params, plant):
    v_target = 80.0 / 3.6
    dtorque = 60.0  # N*m per wheel, right wheels +, left wheels -
    plant.reset(v_target)
    _hold(plant, v_target, 6.0, dtorque=dtorque)
    truth = plant.truth()
    v = params.vehicle
    dfx = 4.0 * dtorque / v.r_w  # right minus left, both axles
    mz_fx = v.track / 2.0 * ((truth.fx[1] + truth.fx[3]) - (truth.fx[0] + truth.fx[2]))
    assert mz_fx == pytest.approx(v.track / 2.0 * dfx, rel=0.05)
    assert np.all(np.abs(truth.kappa) < 0.02)
    # The car answers that moment as the linear model with Delta M_z = (track/2) dFx does.
    meas = plant.measure()
    r_ref = _steady_bicycle_r(params, meas.vx, [0.0, 0.0, v.track / 2.0 * dfx])
    assert meas.r > 0.0
    assert meas.r / r_ref == pytest.approx(1.0, abs=0.05)


def test_positive_camber_command_gives_rear_force_of_the_camber_gain_sign(params, plant):
    gamma = 0.03
    v = params.vehicle
    # Command to actuator: the camber actuator settles on the command.
    plant.reset(80.0 / 3.6)
    for _ in range(800):
        plant.step(np.array([0.0, gamma, 0.0, 0.0, 0.0, 0.0]))
    assert plant.measure().gamma_r == pytest.approx(gamma, rel=1e-3)
    # Actuator to force: straight running, actuator settled, no slip -> rear thrust.
    P, TP = pack_plant(params)
    x = np.zeros(dyn.NX)
    x[dyn.IX_VX] = 80.0 / 3.6
    x[dyn.IX_OMEGA:dyn.IX_OMEGA + 4] = x[dyn.IX_VX] / v.r_w
    x[dyn.IX_GAMMA] = gamma
    u = np.array([0.0, gamma, 0.0, 0.0, 0.0, 0.0])
    dx, aux = np.empty(dyn.NX), np.empty((dyn.N_AUX, 4))
    dyn.evaluate(x, u, P, TP, np.full(4, 0.85), np.zeros(dyn.N_ENV), dx, aux)
    assert dx[dyn.IX_GAMMA] == 0.0
    fy_rear = aux[dyn.AUX_FY, 2:].sum()
    assert math.copysign(1.0, fy_rear) == math.copysign(1.0, v.camber_force_gain)
    assert fy_rear == pytest.approx(v.camber_force_gain * gamma, rel=0.05)
    # And the car turns as eqs. 14-15 say: the rear is pushed to -y, the car turns left.
    plant.reset(80.0 / 3.6)
    _hold(plant, 80.0 / 3.6, 6.0, gamma=gamma)
    meas = plant.measure()
    r_ref = _steady_bicycle_r(params, meas.vx, [0.0, gamma, 0.0])
    assert meas.r > 0.0
    assert meas.r / r_ref == pytest.approx(1.0, abs=0.1)


def test_torque_commands_beyond_the_motor_envelope_are_clipped(params, plant):
    v = params.vehicle
    speed = 150.0 / 3.6  # above base speed: constant-power region
    plant.reset(speed)
    u = np.array([0.0, 0.0, 2000.0, -2000.0, 100.0, -100.0])
    for _ in range(300):
        plant.step(u)
    truth = plant.truth()
    omega = plant.measure().omega
    limit = motor_torque_limit(omega, v.T_max, v.omega_base)
    np.testing.assert_allclose(truth.torque_limit, limit)
    assert np.all(limit < v.T_max)
    # Saturated motors sit on the envelope (lagging its slow drift with wheel speed), never
    # beyond it; the unsaturated ones follow their command.
    assert np.all(np.abs(truth.torque) <= limit * (1.0 + 1e-12))
    np.testing.assert_allclose(truth.torque[:2], [limit[0], -limit[1]], rtol=5e-3)
    np.testing.assert_allclose(truth.torque[2:], [100.0, -100.0], rtol=1e-4)


def test_steer_command_is_clipped_and_rate_limited(params, plant):
    v = params.vehicle
    plant.reset(20.0)
    deltas = []
    for _ in range(200):
        plant.step(np.array([1.0, -1.0, 0.0, 0.0, 0.0, 0.0]))
        deltas.append(plant.measure().delta_f)
    # The truth reports the commands as the plant took them; the clip acts on the actuators.
    truth = plant.truth()
    assert truth.delta_cmd == 1.0 and truth.gamma_cmd == -1.0
    assert max(deltas) <= v.delta_max * (1 + 1e-12)
    rates = np.diff(deltas) / plant.dt
    assert rates.max() <= v.delta_rate_max * (1 + 1e-9)
    assert plant.measure().gamma_r >= -v.gamma_max
    # Until it steps, the plant reports the input it is told it takes next.
    u = np.array([0.1, 0.0, 1.0, 2.0, 3.0, 4.0])
    assert plant.truth(u).delta_cmd == 0.1
    np.testing.assert_array_equal(plant.truth(u).torque_cmd, u[2:])


def test_iso7401_step_steer_settles_without_numerical_artefacts(params):
    speed = 80.0 / 3.6
    step = math.radians(1.5)  # road wheel: a_y ~ 0.4 g, linear range
    results = {}
    for dt in (1e-3, 5e-4):
        p = Plant(params, dt=dt)
        p.reset(speed)
        sub = round(1e-3 / dt)  # driver / speed control at 1 kHz for both step sizes
        r = []
        for k in range(4000):
            t_drive = 300.0 * (speed - p.measure().vx)
            u = np.array([step if k >= 200 else 0.0, 0.0] + [t_drive] * 4)
            for _ in range(sub):
                p.step(u)
            r.append(p.measure().r)
        results[dt] = np.array(r)
    r = results[1e-3]
    r_end = r[-1]
    # Converged in the step size: halving dt changes the response by < 1e-5 of its size.
    assert np.max(np.abs(r - results[5e-4])) < 1e-5 * abs(r_end)
    # Settles: the last second is steady; overshoot moderate; no chatter (the yaw
    # acceleration changes sign only a few times: a damped mode, not numerical noise).
    assert np.ptp(r[-1000:]) < 1e-3 * abs(r_end)
    assert r.max() < 1.3 * r_end
    dr = np.diff(r[250:])
    assert np.count_nonzero(np.diff(np.sign(dr[np.abs(dr) > 1e-9]))) <= 6


def test_tire_relaxation_time_constant_is_sigma_over_speed(params):
    P, TP = pack_plant(params)
    speed = 25.0
    x = np.zeros(dyn.NX)
    x[dyn.IX_VX] = speed
    x[dyn.IX_VY] = 0.5
    x[dyn.IX_OMEGA:dyn.IX_OMEGA + 4] = 1.02 * speed / params.vehicle.r_w
    mu = np.full(4, 0.85)
    env = np.zeros(dyn.N_ENV)
    dx0 = dyn.deriv(x, np.zeros(6), P, TP, mu, env)
    x1 = x.copy()
    x1[dyn.IX_TALPHA:dyn.IX_TALPHA + 4] += 0.01
    x1[dyn.IX_KAPPA:dyn.IX_KAPPA + 4] += 0.01
    dx1 = dyn.deriv(x1, np.zeros(6), P, TP, mu, env)
    # Rear wheels: no steer, r = 0, so the contact point moves at (vx, vy).
    ra = slice(dyn.IX_TALPHA + 2, dyn.IX_TALPHA + 4)
    rk = slice(dyn.IX_KAPPA + 2, dyn.IX_KAPPA + 4)
    tau_alpha = -0.01 / (dx1[ra] - dx0[ra])
    tau_kappa = -0.01 / (dx1[rk] - dx0[rk])
    np.testing.assert_allclose(tau_alpha, params.chassis.sigma_alpha / speed, rtol=1e-9)
    np.testing.assert_allclose(tau_kappa, params.chassis.sigma_kappa / speed, rtol=1e-9)
    # Steady state of the lag: the kinematic slip tan(alpha) = v_y / v_x, kappa = (w r - v) / v.
    x2 = x.copy()
    x2[dyn.IX_TALPHA:dyn.IX_TALPHA + 4] = 0.5 / speed
    x2[dyn.IX_KAPPA:dyn.IX_KAPPA + 4] = 0.02
    dx2 = dyn.deriv(x2, np.zeros(6), P, TP, mu, env)
    np.testing.assert_allclose(dx2[ra], 0.0, atol=1e-12)
    np.testing.assert_allclose(dx2[rk], 0.0, atol=1e-10)


def test_lateral_load_transfer_matches_the_roll_model_and_eq10(params, plant):
    v_target = 80.0 / 3.6
    plant.reset(v_target)
    _hold(plant, v_target, 6.0, delta=0.012)
    meas, truth = plant.measure(), plant.truth()
    v, c = params.vehicle, params.chassis
    phi = params.roll_gradient * meas.ay
    assert truth.roll == pytest.approx(phi, rel=0.01)
    dfz_f = (c.K_phi * c.roll_split_front * phi + v.m_unsprung / 2 * v.r_w * meas.ay) / v.track
    dfz_r = (c.K_phi * (1 - c.roll_split_front) * phi + v.m_unsprung / 2 * v.r_w * meas.ay) \
        / v.track
    assert (truth.fz[1] - truth.fz[0]) / 2 == pytest.approx(dfz_f, rel=0.01)
    assert (truth.fz[3] - truth.fz[2]) / 2 == pytest.approx(dfz_r, rel=0.01)
    # Eq. 10 (no roll displacement of the CG) gives the same transfer within 10 %.
    eq10 = v.static_loads() * 2 * meas.ay * v.h_cg / (G * v.track)
    assert dfz_f == pytest.approx(eq10[0], rel=0.1)
    assert dfz_r == pytest.approx(eq10[2], rel=0.1)


def test_split_mu_and_mu_steps_are_per_wheel(params, plant):
    plant.reset(20.0)
    plant.set_mu([0.85, 0.3, 0.85, 0.3])
    np.testing.assert_array_equal(plant.mu, [0.85, 0.3, 0.85, 0.3])
    # Braking hard on split mu: the low-mu (right) wheels saturate, the high-mu (left) side
    # brakes harder and the car yaws toward it (left, r > 0); the locked-up wheels stay finite.
    for _ in range(300):
        plant.step(np.array([0.0, 0.0, -600.0, -600.0, -600.0, -600.0]))
    truth = plant.truth()
    assert abs(truth.fx[1]) < abs(truth.fx[0])
    assert plant.measure().r > 0.0
    assert np.all(np.isfinite(plant.state))
    with pytest.raises(ValueError, match='mu'):
        plant.set_mu([0.85, -0.1, 0.85, 0.85])


def test_plant_is_deterministic(params):
    a, b = Plant(params), Plant(params)
    rng = np.random.default_rng(7)
    U = rng.uniform(-1.0, 1.0, (500, 6)) * np.array([0.05, 0.05, 300, 300, 300, 300])
    for p in (a, b):
        p.reset(25.0)
        for u in U:
            p.step(u)
    np.testing.assert_array_equal(a.state, b.state)
    assert a.t == pytest.approx(0.5)


def test_python_f_is_the_kernel_derivative(params):
    x = Plant(params).state
    x[dyn.IX_VX] = 10.0
    x[dyn.IX_OMEGA:dyn.IX_OMEGA + 4] = 10.0 / params.vehicle.r_w
    u = np.array([0.01, 0.0, 50.0, 50.0, 0.0, 0.0])
    P, TP = pack_plant(params)
    np.testing.assert_array_equal(dyn.f(0.0, x, u, params, 0.85),
                                  dyn.deriv(x, u, P, TP, np.full(4, 0.85), np.zeros(dyn.N_ENV)))


def test_plant_file_is_loaded_strictly(tmp_path):
    text = default_plant_file().read_text().replace('  I_w: 1.2', '  I_wheel: 1.2')
    bad = tmp_path / 'plant.yaml'
    bad.write_text(text)
    with pytest.raises(ConfigError, match='chassis.I_wheel'):
        load_plant_params(bad)
    text = default_plant_file().read_text().replace('  tau_motor: 0.02', '  tau_motor: 0.0')
    bad.write_text(text)
    with pytest.raises(ConfigError, match='actuators.tau_motor'):
        load_plant_params(bad)


def test_step_rejects_malformed_input(params):
    p = Plant(params)
    with pytest.raises(ValueError, match='u'):
        p.step(np.zeros(5))
    with pytest.raises(ValueError, match='u'):
        p.step(np.array([np.nan, 0, 0, 0, 0, 0]))
