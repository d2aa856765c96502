"""Shared fixtures of the arc_tvc_mpc tests."""

import pytest

from arc_tvc_core.vehicle import load_vehicle
from arc_tvc_mpc.core.params import load_mpc_params


@pytest.fixture(scope='session')
def vehicle():
    return load_vehicle()


@pytest.fixture(scope='session')
def params():
    return load_mpc_params()
