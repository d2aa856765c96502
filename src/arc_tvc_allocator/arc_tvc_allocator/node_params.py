"""The allocator node's ROS parameters (docs/parameters.md)."""

from __future__ import annotations

from dataclasses import dataclass

from arc_tvc_ros.params import LoopParams
from arc_tvc_ros.params import describe as d


@dataclass(frozen=True)
class AllocatorNodeParams(LoopParams):
    """ROS parameters of the allocator node (graph.py writes them from the scenario file)."""

    allocator_file: str = d('allocator.yaml (empty: the shipped one)', '')
    torque_vectoring: bool = d('false for configurations without TVC: equal-split drive', True)
