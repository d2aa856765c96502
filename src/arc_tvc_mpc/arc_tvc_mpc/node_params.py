"""The MPC node's ROS parameters (docs/parameters.md)."""

from __future__ import annotations

from dataclasses import dataclass

from arc_tvc_core.config import require
from arc_tvc_core.configs import CONFIGS
from arc_tvc_core.schedule import CAMBER, STEERING, YAW_MOMENT
from arc_tvc_ros.params import LoopParams
from arc_tvc_ros.params import describe as d

OUTPUTS = (STEERING, CAMBER, YAW_MOMENT)
"""The MPC's command channels."""


@dataclass(frozen=True)
class MpcNodeParams(LoopParams):
    """ROS parameters of the MPC node (graph.py writes them from the scenario file)."""

    config: str = d('actuator configuration: afs, afs_ac, afs_tvc or afs_tvc_ac', 'afs_tvc_ac')
    speed: float = d('reference speed [m/s] of a path without one (dlc, a nav_msgs/Path)',
                     140.0 / 3.6)
    path: str = d('reference: "dlc", "topic" (planning/trajectory or planning/path from a '
                  'planner) or a CSV file x,y[,v]', 'dlc')
    outputs: tuple[str, ...] = d('channels it publishes (steering, camber, yaw_moment); '
                                 'the others are left to outside nodes', OUTPUTS)
    mpc_file: str = d('mpc.yaml (empty: the shipped one)', '')

    def validate(self) -> None:
        super().validate()
        require(self.config in CONFIGS, 'config', f'expected one of {list(CONFIGS)}')
        require(self.speed > 0.0, 'speed', 'must be positive')
        unknown = sorted(set(self.outputs) - set(OUTPUTS))
        require(not unknown, 'outputs', f'unknown channel {unknown[:1]} (known: '
                f'{", ".join(OUTPUTS)})')
