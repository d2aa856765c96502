"""One validated input topic of a node: value, frame and stamp rules, rejections counted.

Every subscription callback of the plant, the MPC and the allocator goes through
:meth:`Input.accept` before it uses a message (docs/sil.md, "Bad input"): values first (the
caller's reason), then the frame, then the stamp. A rejected message is counted on the node's
``/diagnostics`` and never applied; an accepted one refreshes the input's wall time.
"""

from __future__ import annotations

from collections.abc import Callable

from arc_tvc_core.measurement import Measurement
from arc_tvc_core.validate import (
    STATE_FRAME,
    Reason,
    StampGuard,
    frame_reason,
    measurement_reason,
    schedule_reason,
)
from arc_tvc_ros.convert import measurement, stamp_ns
from arc_tvc_ros.monitor import StepMonitor, wall
from arc_tvc_ros.topics import STATE


class Input:
    """The rules of one input topic.

    Parameters
    ----------
    monitor : StepMonitor
        Counts the rejections (per topic, field and kind).
    topic : str
        The topic (as the node subscribes it).
    frame : str
        The ``header.frame_id`` its messages must carry.
    slack_ns : int
        How far ahead of the node's clock a stamp may be (one period of the topic) [ns].
    now : callable
        The node's clock [ns] for the stamp rule (None: no clock yet, only the order).
    grid_ns : int, optional
        Lockstep: the period [ns] the stamps must be whole multiples of (0: any stamp).
    max_age_ns : int, optional
        Realtime: the oldest a message may be [ns] by its stamp against the node's clock (0: no
        limit).
    """

    def __init__(self, monitor: StepMonitor, topic: str, frame: str, slack_ns: int,
                 now: Callable[[], int | None], grid_ns: int = 0, max_age_ns: int = 0) -> None:
        self.grid_ns = grid_ns
        self.max_age_ns = max_age_ns
        self.monitor = monitor
        self.topic = topic
        self.frame = frame
        self.guard = StampGuard(slack_ns, max_age_ns)
        self.now = now
        self.wall: float | None = None
        """Wall time [s] of the last accepted message (None: none yet)."""
        self._told_clock = False

    def accept(self, msg, value_reason: Reason | None) -> int | None:
        """The stamp [ns] of ``msg`` if it passes, else None (the rejection is counted).

        ``value_reason`` is the caller's verdict on the message's values (None: valid).
        """
        stamp = stamp_ns(msg.header)
        reason = (value_reason or frame_reason(msg.header.frame_id, self.frame)
                  or self.guard.reason(stamp, self.now())
                  or (schedule_reason(stamp, self.grid_ns) if self.grid_ns else None))
        if reason:
            self.monitor.reject(self.topic, reason)
            if reason.kind == 'wrong_clock' and not self._told_clock:
                # Every message of such a publisher is rejected: say why once, loudly.
                self._told_clock = True
                self.monitor.log_error(f'{self.topic}: messages from '
                                       f'{self.monitor.source(self.topic)} rejected: {reason}')
            return None
        self.guard.accept(stamp)
        self.wall = wall()
        self.monitor.fed(self.topic)
        return stamp


class StateInput(Input):
    """The ``vehicle/state`` input of a controller: a valid message becomes a Measurement.

    The measured actuator angles are checked against the vehicle's limits; the stamp rule
    uses the node's clock (the simulation clock ``/clock``, docs/interfaces.md "Time").

    Parameters
    ----------
    node : Node
        The controller node.
    monitor : StepMonitor
    tick_ns : int
        The state period [ns] (the slack of the stamp rule).
    vehicle : VehicleParams
        Actuator limits of the measured steer and camber angles.
    max_age_ns : int, optional
        Realtime: the oldest state the controller steps on [ns] (:class:`Input`).
    """

    def __init__(self, node, monitor: StepMonitor, tick_ns: int, vehicle,
                 max_age_ns: int = 0) -> None:
        super().__init__(monitor, STATE, STATE_FRAME, tick_ns, lambda: sim_now(node),
                         max_age_ns=max_age_ns)
        self.vehicle = vehicle

    def accept(self, msg) -> tuple[int, Measurement] | None:  # noqa: D102 (see the class)
        m = measurement(msg)
        stamp = super().accept(msg, measurement_reason(m, self.vehicle.delta_max,
                                                      self.vehicle.gamma_max))
        if stamp is None:
            return None
        return stamp, m


def sim_now(node) -> int | None:
    """The node's clock [ns], None while it is on simulation time and no /clock came yet."""
    clock = node.get_clock()
    now = clock.now().nanoseconds
    return None if now == 0 and clock.ros_time_is_active else now
