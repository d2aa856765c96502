"""The inverters' slip limiter: bounded slip, no backward spinning, the cut as specified."""

import dataclasses

import numpy as np
import pytest

from arc_tvc_core.config import ConfigError
from arc_tvc_plant.core import dynamics as dyn
from arc_tvc_plant.core.params import default_plant_file, load_plant_params, pack_plant
from arc_tvc_plant.core.plant import Plant


@pytest.fixture(scope='module')
def params():
    return load_plant_params()


def _limited(params, **kw):
    return dataclasses.replace(params, slip_limiter=dataclasses.replace(
        params.slip_limiter, enabled=True, **kw))


def _run(params, u, v0, mu, seconds):
    """Wheel slips (kinematic, the inverter's) and speeds over a run with ``u`` held."""
    plant = Plant(params, mu=mu)
    plant.reset(v0)
    rw = params.vehicle.r_w
    slip, omega = [], []
    for _ in range(round(seconds / plant.dt)):
        plant.step(np.asarray(u, dtype=float))
        m = plant.measure()
        omega.append(m.omega)
        slip.append((m.omega * rw - m.vx) / max(abs(m.vx), params.slip_limiter.v_min))
    return np.array(slip), np.array(omega), plant


def test_the_limiter_is_off_by_default(params):
    assert not params.slip_limiter.enabled


def test_full_brake_torque_on_wet_keeps_the_wheel_turning_forward_with_bounded_slip(params):
    u = [0.0, 0.0, 0.0, 0.0, -650.0, 0.0]   # rear left only, mu 0.5
    slip, omega, _ = _run(params, u, 20.0, 0.5, 4.0)
    assert omega[:, 2].min() < -100.0   # off: the motor locks the wheel and spins it backwards
    lim = _limited(params)
    slip, omega, plant = _run(lim, u, 20.0, 0.5, 4.0)
    bound = lim.slip_limiter.kappa_max + lim.slip_limiter.kappa_band
    assert plant.measure().vx > 15.0
    assert omega.min() > 0.0
    assert slip[:, 2].min() > -bound
    assert slip[:, 2].min() < -lim.slip_limiter.kappa_max   # it does act
    # Settled: the wheel brakes at a steady slip, and at about the tire's friction.
    assert np.ptp(slip[-1000:, 2]) < 1e-3
    truth = plant.truth()
    assert abs(truth.fx[2]) > 0.8 * 0.5 * truth.fz[2]


def test_full_drive_torque_on_wet_keeps_the_wheel_spin_bounded(params):
    u = [0.0, 0.0, 0.0, 0.0, 650.0, 0.0]
    slip, _, _ = _run(params, u, 10.0, 0.5, 3.0)
    assert slip[:, 2].max() > 1.0   # off: the wheel spins up
    lim = _limited(params)
    slip, _, _ = _run(lim, u, 10.0, 0.5, 3.0)
    assert slip[:, 2].max() < lim.slip_limiter.kappa_max + lim.slip_limiter.kappa_band
    assert slip[:, 2].max() > lim.slip_limiter.kappa_max


def test_below_the_threshold_the_limiter_changes_nothing(params):
    u = [0.01, 0.0, 100.0, 100.0, -100.0, -100.0]   # slips of a few per mille on dry
    runs = [_run(p, u, 25.0, 0.85, 2.0)[2].state for p in (params, _limited(params))]
    np.testing.assert_array_equal(runs[0], runs[1])


@pytest.mark.parametrize('excess', [0.25, 0.5, 0.75, 1.5])
def test_the_command_is_cut_linearly_over_the_band(params, excess):
    lim = _limited(params)
    sl = lim.slip_limiter
    P, TP = pack_plant(lim)
    speed = 20.0
    kappa = -(sl.kappa_max + excess * sl.kappa_band)   # braking slip of the rear left wheel
    x = np.zeros(dyn.NX)
    x[dyn.IX_VX] = speed
    x[dyn.IX_OMEGA:dyn.IX_OMEGA + 4] = speed / lim.vehicle.r_w
    x[dyn.IX_OMEGA + 2] = (1.0 + kappa) * speed / lim.vehicle.r_w
    u = np.array([0.0, 0.0, -300.0, -300.0, -300.0, 300.0])
    dx = dyn.deriv(x, u, P, TP, np.full(4, 0.85), np.zeros(dyn.N_ENV))
    tlim = lim.vehicle.T_max   # below base speed
    allowed = tlim * max(1.0 - excess, 0.0)
    # Torque state at 0: its rate is (command after the cut) / tau_motor.
    assert dx[dyn.IX_TORQUE + 2] * lim.actuators.tau_motor == pytest.approx(
        max(-300.0, -allowed), abs=1e-9)
    # Drive torque (the slip-reducing direction) on the same wheel is not cut.
    u[4] = 300.0
    dx = dyn.deriv(x, u, P, TP, np.full(4, 0.85), np.zeros(dyn.N_ENV))
    assert dx[dyn.IX_TORQUE + 2] * lim.actuators.tau_motor == pytest.approx(300.0)
    # The other wheels roll freely: untouched.
    assert dx[dyn.IX_TORQUE] * lim.actuators.tau_motor == pytest.approx(-300.0)


def test_limiter_settings_are_loaded_strictly(tmp_path):
    text = default_plant_file().read_text()
    bad = tmp_path / 'plant.yaml'
    bad.write_text(text.replace('  kappa_band: 0.10', '  kappa_band: 0.95'))
    with pytest.raises(ConfigError, match='slip_limiter.kappa_band'):
        load_plant_params(bad)
    bad.write_text(text.replace('  enabled: false', '  enabled: 1'))
    with pytest.raises(ConfigError, match='slip_limiter.enabled'):
        load_plant_params(bad)
    bad.write_text(text.replace('  v_min: 1.0', '  v_min: 0.0'))
    with pytest.raises(ConfigError, match='slip_limiter.v_min'):
        load_plant_params(bad)
