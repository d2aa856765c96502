"""QoS profiles of the graph's topics (docs/interfaces.md)."""

from __future__ import annotations

from rclpy.duration import Duration
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

DEPTH = 1000
"""History of the state, command, status, timing and clock writers: a reliable writer drops its
oldest unacknowledged sample when the history is full, so it must cover the lag of the slowest
reader (the recorder, when a lockstep run on a loaded machine outpaces it: 100 samples, 0.25 s
of wall time at 4x real time, were lost that way; 1000 is 10 s of a 100 Hz topic)."""


def reliable(depth: int, deadline_s: float = 0.0, latched: bool = False) -> QoSProfile:
    """Reliable keep-last profile, with a QoS deadline when ``deadline_s > 0``."""
    qos = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=depth,
                     reliability=ReliabilityPolicy.RELIABLE,
                     durability=(DurabilityPolicy.TRANSIENT_LOCAL if latched
                                 else DurabilityPolicy.VOLATILE))
    if deadline_s > 0.0:
        qos.deadline = Duration(nanoseconds=round(deadline_s * 1e9))
    return qos


def clock_qos() -> QoSProfile:
    return reliable(DEPTH)


def timing_qos() -> QoSProfile:
    return reliable(DEPTH)


def diagnostics_qos() -> QoSProfile:
    return reliable(10)


def path_qos() -> QoSProfile:
    return reliable(1, latched=True)
