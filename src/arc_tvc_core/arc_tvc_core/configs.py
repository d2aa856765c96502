"""The paper's four actuator configurations and the MPC input channels each one has."""

from __future__ import annotations

from arc_tvc_core.config import ConfigError

CONFIGS = ('afs', 'afs_ac', 'afs_tvc', 'afs_tvc_ac')
"""Actuator configurations: AFS, AFS+AC, AFS+TVC, AFS+TVC+AC (paper section 4.1)."""

CONFIG_LABELS = {'afs': 'AFS', 'afs_ac': 'AFS+AC', 'afs_tvc': 'AFS+TVC',
                 'afs_tvc_ac': 'AFS+TVC+AC'}

INPUTS = ('delta_f', 'gamma_r', 'delta_mz')
"""The MPC's input channels (paper eq. 16), numbered 0, 1, 2."""

DELTA_F, GAMMA_R, DELTA_MZ = range(3)

CHANNELS = {'afs': (DELTA_F,), 'afs_ac': (DELTA_F, GAMMA_R), 'afs_tvc': (DELTA_F, DELTA_MZ),
            'afs_tvc_ac': (DELTA_F, GAMMA_R, DELTA_MZ)}
"""The MPC input channels of each configuration (the others are held at zero)."""


def torque_vectoring(config: str) -> bool:
    """Whether ``config`` has torque vectoring (the allocator distributes a yaw moment)."""
    return DELTA_MZ in CHANNELS[config]


def check_config(config: str, source: str = '<command line>') -> str:
    """Return ``config`` if it names an actuator configuration, else raise ConfigError."""
    if config not in CONFIGS:
        raise ConfigError(source, 'config',
                          f'unknown configuration {config!r} (known: {", ".join(CONFIGS)})')
    return config
