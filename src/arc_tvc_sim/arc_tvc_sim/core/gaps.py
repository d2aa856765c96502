"""Gaps in the recorded data of a run: missing stamps of a periodic topic, missing step numbers.

Every periodic topic of the graph is stamped on the plant's tick grid (``k * tick``): the
plant's state, truth and odometry with the tick they belong to, the controllers' commands with
the state they stepped on. A gap is a stretch of that grid with no sample where one was due:

- lockstep: exactly, every ``period`` of the topic (the tick, or the MPC period);
- realtime: a spacing longer than ``period + tolerance``, where ``tolerance`` is one tick for
  the MPC's topics (it steps on the first state at least one period after its last one, which
  may be a tick late) and zero for the tick-rate ones (the plant stamps every tick).

A gap's length is the time with no sample beyond one period: the state of a 100 Hz topic lost
from 2.00 s to 2.89 s (last sample 1.99 s, next 2.90 s) is a gap of 0.90 s from 2.00 s. The
step counters of ``/timing`` (one per node, incremented every step) give the same by sequence.
No rclpy, no messages here: stamps in, gaps out.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

MAX_GAP_S = 0.1
"""A run whose log topics have a gap longer than this [s] is not a result (run_sil: failed)."""


@dataclass(frozen=True)
class Gap:
    """A stretch without samples: from the first missing stamp to the next sample [ns]."""

    start_ns: int
    end_ns: int
    missing: int
    """Samples missing [-]."""

    @property
    def length_s(self) -> float:
        return (self.end_ns - self.start_ns) * 1e-9


def stamp_gaps(stamps: Iterable[int], period_ns: int, tolerance_ns: int = 0,
               last_ns: int | None = None) -> list[Gap]:
    """Gaps of one periodic topic from the stamps of its samples [ns].

    Parameters
    ----------
    stamps : iterable of int
        Stamps of the recorded samples (duplicates allowed; only the grid's count).
    period_ns : int
        The topic's period [ns].
    tolerance_ns : int
        Extra spacing still not a gap (realtime jitter) [ns].
    last_ns : int, optional
        The stamp the topic's last sample was due at (a completed run: its end); samples
        after it are ignored and a shortfall before it is a gap. Default: its last sample.

    The first sample starts the topic (a node's start-up is not a gap).
    """
    times = sorted(set(stamps))
    if last_ns is not None:
        times = [t for t in times if t <= last_ns]
    if not times:
        return []
    # A missing tail: the samples due up to last_ns, ending where the next one would be.
    ends = times[1:] + ([last_ns + period_ns] if last_ns is not None and last_ns > times[-1]
                        else [])
    gaps = []
    for prev, nxt in zip(times, ends):
        spacing = nxt - prev
        if spacing > period_ns + tolerance_ns:
            gaps.append(Gap(prev + period_ns, nxt, round(spacing / period_ns) - 1))
    return gaps


def sequence_gaps(steps: Iterable[int], period_ns: int) -> list[Gap]:
    """Gaps in a step counter (one sample per step of ``period_ns``); times are ``step * period``.

    Only the steps between the first and the last recorded one are checked.
    """
    seq = sorted(set(steps))
    gaps = []
    for prev, nxt in zip(seq, seq[1:]):
        if nxt - prev > 1:
            gaps.append(Gap((prev + 1) * period_ns, nxt * period_ns, nxt - prev - 1))
    return gaps


def summary(gaps: list[Gap]) -> dict:
    """``{'count', 'missing', 'missing_s', 'longest_s', 'longest_from_s', 'longest_to_s'}``.

    ``missing`` samples in ``count`` gaps, ``missing_s`` their total time; the longest gap's
    length and where it is (first missing stamp, next sample) [s].
    """
    longest = max(gaps, key=lambda g: g.length_s)

    def s(ns: int) -> float:
        return round(ns * 1e-9, 9)
    return {'count': len(gaps), 'missing': sum(g.missing for g in gaps),
            'missing_s': s(sum(g.end_ns - g.start_ns for g in gaps)),
            'longest_s': s(longest.end_ns - longest.start_ns),
            'longest_from_s': s(longest.start_ns), 'longest_to_s': s(longest.end_ns)}


def describe(topic: str, entry: dict) -> str:
    """One line: ``'vehicle/state: 1 gap, longest 0.90 s from 2.00 s to 2.90 s (90 missing)'``."""
    n = entry['count']
    return (f'{topic}: {n} gap{"s" if n != 1 else ""}, longest {entry["longest_s"]:.2f} s from '
            f'{entry["longest_from_s"]:.2f} s to {entry["longest_to_s"]:.2f} s '
            f'({entry["missing"]} missing)')


def worst_over(data_gaps: dict[str, dict], topics: Iterable[str],
               limit_s: float = MAX_GAP_S) -> str:
    """The reason a run is not a result when one of ``topics`` has a gap over ``limit_s``, else ''.

    Names the topic with the longest gap, its length and where it is.
    """
    over = [(entry['longest_s'], topic) for topic, entry in data_gaps.items()
            if topic in topics and entry['longest_s'] > limit_s]
    if not over:
        return ''
    _, topic = max(over)
    return (f'data gap over {limit_s:g} s in the recorded {describe(topic, data_gaps[topic])}: '
            'the log misses what the run did there')
