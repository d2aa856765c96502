"""The ``sched_priority`` node parameter: 0-99, realtime only, rejected naming it."""

import pytest

from arc_tvc_allocator.node_params import AllocatorNodeParams
from arc_tvc_core.config import ConfigError, from_mapping
from arc_tvc_mpc.node_params import MpcNodeParams
from arc_tvc_plant.node_params import PlantNodeParams

PARAMS = [PlantNodeParams, MpcNodeParams, AllocatorNodeParams]


@pytest.mark.parametrize('cls', PARAMS)
def test_sched_priority_is_accepted_in_realtime_and_off_by_default(cls):
    assert from_mapping(cls, {'mode': 'realtime', 'sched_priority': 80}, 'p').sched_priority == 80
    assert from_mapping(cls, {}, 'p').sched_priority == 0


@pytest.mark.parametrize('cls', PARAMS)
@pytest.mark.parametrize('mode, priority, message', [
    ('lockstep', 80, 'realtime mode only'), ('realtime', 100, 'must be in [0, 99]'),
    ('realtime', -1, 'must be in [0, 99]')])
def test_sched_priority_out_of_range_or_in_lockstep_is_rejected_naming_it(cls, mode, priority,
                                                                          message):
    with pytest.raises(ConfigError) as err:
        from_mapping(cls, {'mode': mode, 'sched_priority': priority}, 'params of node /n')
    assert 'sched_priority' in str(err.value) and message in str(err.value)
