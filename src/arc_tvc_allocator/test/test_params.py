"""Strict loading of data/allocator.yaml."""

import pytest

from arc_tvc_allocator.core.params import AllocatorParams, load_allocator_params
from arc_tvc_core.config import ConfigError

SHIPPED = load_allocator_params()


def test_shipped_file_holds_the_paper_thresholds_and_a_fit():
    assert (SHIPPED.si_mode2, SHIPPED.si_mode3) == (0.1, 0.3)
    assert (SHIPPED.w_mz1_per_si, SHIPPED.w_mz2_per_si) == (0.01, 1.0)
    assert (SHIPPED.w_mz3_base, SHIPPED.w_mz3_per_si2) == (1.0, 100.0)
    assert len(SHIPPED.tire_slope.front_den) == 2 and 'fit_tire_slope' in \
        SHIPPED.tire_slope.source


def test_unknown_key_is_rejected_with_file_and_key(tmp_path):
    path = tmp_path / 'allocator.yaml'
    path.write_text('osqp:\n  eps_abss: 1.0e-6\n')
    with pytest.raises(ConfigError, match=r'allocator\.yaml: osqp\.eps_abss: unknown key'):
        load_allocator_params(path)


@pytest.mark.parametrize('text, key', [
    ('si_mode2: 0.4\n', 'si_mode2'),
    ('osqp:\n  adaptive_rho_interval: 0\n', 'osqp.adaptive_rho_interval'),
    ('saturation_utilization: 1.5\n', 'saturation_utilization'),
    ('w_workload: 0.0\n', 'w_workload'),
])
def test_out_of_range_values_name_the_field(tmp_path, text, key):
    path = tmp_path / 'allocator.yaml'
    path.write_text(text)
    with pytest.raises(ConfigError, match=key.replace('.', r'\.')):
        load_allocator_params(path)


def test_defaults_equal_the_shipped_settings_except_the_fit():
    assert AllocatorParams(tire_slope=SHIPPED.tire_slope) == SHIPPED
