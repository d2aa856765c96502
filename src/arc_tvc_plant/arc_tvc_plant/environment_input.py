"""The plant node's ``environment`` input: ``arc_tvc_msgs/Environment`` into the plant loop.

Volatile and latched publishers alike (two readers; a message both deliver counts once). A
valid message stamped 0 that arrives before the car moves rebuilds the plant on it, so the run
starts on it exactly as on a scenario's environment; any other applies from its stamp on
(:class:`~arc_tvc_plant.core.environment.EnvironmentUpdates`). docs/plant.md, "Environment".
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable

from arc_tvc_core.limits import DURATION_MAX_S
from arc_tvc_core.validate import STATE_FRAME, Reason
from arc_tvc_msgs.msg import Environment
from arc_tvc_plant.core.environment import Environment as EnvironmentSpec
from arc_tvc_plant.core.environment import environment_update
from arc_tvc_plant.core.loop import PlantLoop
from arc_tvc_plant.core.plant import Plant
from arc_tvc_ros import convert, topics
from arc_tvc_ros.inputs import Input
from arc_tvc_ros.lifecycle import GraphNode


class EnvironmentInput:
    """Subscribes ``node`` to ``environment`` and hands each valid message to ``loop``.

    Parameters
    ----------
    node : GraphNode
        The plant node (its monitor counts the rejections).
    loop : PlantLoop
    duration : float
        Run length [s] (0: endless): how far ahead of the clock a stamp may be.
    rebuild : callable
        The plant of an environment, for one that applies before the car moves.
    """

    def __init__(self, node: GraphNode, loop: PlantLoop, duration: float,
                 rebuild: Callable[[EnvironmentSpec], Plant]) -> None:
        self.node, self.loop, self.rebuild = node, loop, rebuild
        self.check = Input(node.monitor, topics.ENVIRONMENT, STATE_FRAME,
                           round((duration or DURATION_MAX_S) * 1e9), lambda: loop.stamp_ns)
        self._seen: deque[Environment] = deque(maxlen=16)
        for latched in (False, True):
            node.input(Environment, topics.ENVIRONMENT, self._on_message, required=False,
                       latched=latched)

    def _on_message(self, msg: Environment) -> None:
        if msg in self._seen:       # the same one from the other reader
            return
        self._seen.append(msg)
        update = environment_update(*convert.environment_fields(msg))
        stamp = self.check.accept(msg, update if isinstance(update, Reason) else None)
        if stamp is None:
            return
        if stamp == 0 and self.loop.k == 0 and (not self.node.active or self.loop.holding):
            self.loop.plant = self.rebuild(update)
            when = 'the initial environment'
        else:
            self.loop.environments.add(stamp, update)
            when = f'applies from t = {stamp * 1e-9:.3f} s'
        self.node.get_logger().info(f'{topics.ENVIRONMENT}: {when}: {update.to_mapping()}')
