"""With its later terms switched off, the plant reproduces the earlier implementation bit for bit.

``data/plant_reference.npz`` holds the states (every 25 ms) of the three runs of
:func:`_runs`, computed by the plant of commit 9064e11 (its ``revision``), before the aligning
moment, the A_mu choice, the environment and the inverter slip limiter existed: random inputs
at 25 m/s, a rear wheel braked with -650 N*m on mu 0.5 (it locks and spins backwards), and a
steer/camber/torque weave at 30 m/s. With M_z scaled off (LTR = LRES = LS = LKZC = 0), the
book's A_mu = 10, a level road in still air and the slip limiter off (the shipped default),
today's kernel must give exactly those states.
"""

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from arc_tvc_plant.core.environment import Environment
from arc_tvc_plant.core.params import load_plant_params, without_aligning_moment
from arc_tvc_plant.core.plant import Plant

REFERENCE = Path(__file__).parent / 'data' / 'plant_reference.npz'
EVERY = 25


def _runs(params, environment=None):
    """States every EVERY steps of the three reference runs, keyed by name."""
    def run(plant, n, inputs):
        plant.set_environment(environment)
        states = [plant.state]
        for k in range(n):
            plant.step(inputs(k, plant))
            if (k + 1) % EVERY == 0:
                states.append(plant.state)
        return np.array(states)

    rng = np.random.default_rng(11)
    U = rng.uniform(-1.0, 1.0, (1500, 6)) * np.array([0.05, 0.05, 400, 400, 400, 400])
    out = {}
    plant = Plant(params, mu=0.85)
    plant.reset(25.0)
    out['random_inputs'] = run(plant, 1500, lambda k, p: U[k])
    plant = Plant(params, mu=0.5)
    plant.reset(20.0)
    out['rear_lock_wet'] = run(plant, 2000,
                               lambda k, p: np.array([0.01, 0.0, 0.0, 0.0, -650.0, 0.0]))

    def weave(k, p):
        t = k * p.dt
        drive = 300.0 * (30.0 - p.measure().vx)
        d = 100.0 * np.sin(2 * np.pi * 0.5 * t)
        return np.array([0.03 * np.sin(2 * np.pi * 0.5 * t), 0.05 * np.sin(2 * np.pi * t),
                         drive - d, drive + d, drive - d, drive + d])

    plant = Plant(params, mu=0.85)
    plant.reset(30.0)
    out['weave_dry'] = run(plant, 2000, weave)
    return out


def _earlier_physics(params):
    """``params`` with M_z scaled off and the book's A_mu = 10 on both axles."""
    params = without_aligning_moment(params)
    return dataclasses.replace(params,
                               tire_front=dataclasses.replace(params.tire_front, A_mu=10.0),
                               tire_rear=dataclasses.replace(params.tire_rear, A_mu=10.0))


@pytest.fixture(scope='module')
def reference():
    with np.load(REFERENCE) as data:
        return {name: data[name] for name in data.files}


def test_with_the_later_terms_off_the_states_equal_the_earlier_implementation(reference):
    params = _earlier_physics(load_plant_params())
    assert not params.slip_limiter.enabled   # the shipped default
    out = _runs(params)
    for name, states in out.items():
        np.testing.assert_array_equal(states, reference[name], err_msg=name)


def test_a_slip_limiter_that_is_off_changes_nothing_whatever_its_settings(reference):
    params = _earlier_physics(load_plant_params())
    params = dataclasses.replace(params, slip_limiter=dataclasses.replace(
        params.slip_limiter, enabled=False, kappa_max=0.01, kappa_band=0.01, v_min=20.0))
    out = _runs(params, Environment())
    for name, states in out.items():
        np.testing.assert_array_equal(states, reference[name], err_msg=name)


def test_the_aligning_moment_changes_the_trajectories(reference):
    """The reference is sensitive: the shipped physics (with M_z) does not reproduce it."""
    out = _runs(load_plant_params())
    for name, states in out.items():
        assert np.abs(states[:, 2] - reference[name][:, 2]).max() > 1e-3, name   # heading

