"""Strict loading of data/mpc.yaml and the speed controller."""

import pytest

from arc_tvc_core.config import ConfigError
from arc_tvc_mpc.core.params import MpcParams, SpeedParams, load_mpc_params
from arc_tvc_mpc.core.speed import SpeedController


def test_shipped_file_matches_the_dataclass_defaults_except_the_fit():
    shipped = load_mpc_params()
    assert MpcParams(tire_slope=shipped.tire_slope) == shipped


def test_unknown_key_names_file_and_key(tmp_path):
    f = tmp_path / 'mpc.yaml'
    f.write_text('Ts: 0.02\nosqp:\n  eps_ab: 1.0e-4\n')
    with pytest.raises(ConfigError, match=r'mpc\.yaml: osqp\.eps_ab: unknown key'):
        load_mpc_params(f)


@pytest.mark.parametrize('text, key', [('Np: 40\n', 'Np'), ('blocks: [1000]\n', 'blocks'),
                                       ('r_du: [1.0, 0.0, 1.0]\n', 'r_du'),
                                       ('beta_bound: eq28\n', 'beta_bound'),
                                       ('mz_limit: motors\n', 'mz_limit'),
                                       ('slip_max_per_mu: 0.0\n', 'slip_max_per_mu'),
                                       ('yaw_rate_margin: -1.0\n', 'yaw_rate_margin'),
                                       ('envelope_stride: 0\n', 'envelope_stride'),
                                       ('envelope_start: 0\n', 'envelope_start'),
                                       ('prediction: exact\n', 'prediction'),
                                       ('front_capacity: 0.0\n', 'front_capacity'),
                                       ('ltv_stride: 0\n', 'ltv_stride'),
                                       ('disturbance: filtered\n', 'disturbance'),
                                       ('relin_speed_tol: 0.0\n', 'relin_speed_tol'),
                                       ('schedule_margin: -1.0\n', 'schedule_margin'),
                                       ('osqp:\n  adaptive_rho_interval: 0\n',
                                        'osqp.adaptive_rho_interval')])
def test_out_of_range_values_name_the_key(tmp_path, text, key):
    f = tmp_path / 'mpc.yaml'
    f.write_text(text)
    with pytest.raises(ConfigError, match=key.replace('.', r'\.')):
        load_mpc_params(f)


def test_speed_controller_holds_the_reference_against_drag():
    m, Ts, v, v_ref = 1530.0, 0.02, 30.0, 33.0
    ctrl = SpeedController(SpeedParams(), m, Ts)
    f_max = m * SpeedParams().ax_max
    for _ in range(3000):
        fx = ctrl.step(v_ref, v)
        assert abs(fx) <= f_max + 1e-9
        v += Ts * (fx - 0.4 * v * v - 200.0) / m
    assert v == pytest.approx(v_ref, abs=0.02)
