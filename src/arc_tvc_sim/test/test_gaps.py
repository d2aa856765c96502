"""Gaps in periodic stamps and step counters (arc_tvc_sim.core.gaps)."""

import pytest

from arc_tvc_sim.core.gaps import (
    MAX_GAP_S,
    Gap,
    describe,
    sequence_gaps,
    stamp_gaps,
    summary,
    worst_over,
)

MS = 1_000_000
TICK = 10 * MS


def ticks(*ranges: tuple[int, int]) -> list[int]:
    """Stamps of the ticks k in each half-open range [a, b)."""
    return [k * TICK for a, b in ranges for k in range(a, b)]


def test_an_unbroken_topic_has_no_gap_whatever_its_duplicates_and_order():
    stamps = ticks((0, 100))
    assert stamp_gaps(stamps[::-1] + stamps[:10], TICK) == []
    assert stamp_gaps(stamps, TICK, last_ns=99 * TICK) == []


def test_lost_ticks_are_one_gap_from_the_first_missing_stamp_to_the_next_sample():
    # 1.99 s then 2.90 s: the 90 ticks 2.00 ... 2.89 s are missing, 0.90 s.
    found = stamp_gaps(ticks((0, 200), (290, 400)), TICK)
    assert found == [Gap(200 * TICK, 290 * TICK, 90)]
    assert found[0].length_s == pytest.approx(0.90, abs=1e-12)


def test_one_missing_sample_is_a_gap_in_lockstep_but_within_a_realtime_tolerance():
    stamps = ticks((0, 10), (11, 20))
    assert stamp_gaps(stamps, TICK) == [Gap(10 * TICK, 11 * TICK, 1)]
    assert stamp_gaps(stamps, TICK, tolerance_ns=TICK) == []
    assert stamp_gaps(ticks((0, 10), (12, 20)), TICK, tolerance_ns=TICK) == [
        Gap(10 * TICK, 12 * TICK, 2)]


def test_a_missing_tail_is_a_gap_up_to_the_due_end_and_later_samples_are_ignored():
    assert stamp_gaps(ticks((0, 50)), TICK, last_ns=99 * TICK) == [
        Gap(50 * TICK, 100 * TICK, 50)]
    assert stamp_gaps(ticks((0, 120)), TICK, last_ns=99 * TICK) == []


def test_a_topic_starts_at_its_first_sample():
    assert stamp_gaps(ticks((7, 50)), TICK) == []
    assert stamp_gaps([], TICK, last_ns=99 * TICK) == []


def test_a_slower_topic_is_checked_at_its_own_period():
    mpc = 2 * TICK
    assert stamp_gaps(ticks((0, 100))[::2], mpc) == []
    assert stamp_gaps([k * mpc for k in (0, 1, 2, 5, 6)], mpc) == [Gap(3 * mpc, 5 * mpc, 2)]


def test_step_counters_with_holes_give_gaps_in_steps_times_the_period():
    assert sequence_gaps(range(1, 100), TICK) == []
    assert sequence_gaps([1, 2, 3, 7, 8, 9, 10, 12], TICK) == [
        Gap(4 * TICK, 7 * TICK, 3), Gap(11 * TICK, 12 * TICK, 1)]


def test_the_summary_names_count_missing_and_the_longest_gap_where_it_is():
    entry = summary([Gap(4 * TICK, 7 * TICK, 3), Gap(20 * TICK, 21 * TICK, 1)])
    assert entry == {'count': 2, 'missing': 4, 'missing_s': 0.04, 'longest_s': 0.03,
                     'longest_from_s': 0.04, 'longest_to_s': 0.07}
    assert describe('vehicle/state', entry) == (
        'vehicle/state: 2 gaps, longest 0.03 s from 0.04 s to 0.07 s (4 missing)')


def test_only_a_gap_over_the_limit_on_a_listed_topic_fails_a_run():
    short = summary([Gap(0, round(MAX_GAP_S * 1e9), 10)])
    long = summary([Gap(2 * 10 ** 9, 2 * 10 ** 9 + 900 * MS, 90)])
    assert worst_over({'vehicle/state': short}, ['vehicle/state']) == ''
    assert worst_over({'vehicle/odom': long}, ['vehicle/state']) == ''
    reason = worst_over({'vehicle/state': short, 'control/wheel_command': long},
                        ['vehicle/state', 'control/wheel_command'])
    assert reason.startswith('data gap over 0.1 s in the recorded control/wheel_command: 1 gap, '
                             'longest 0.90 s from 2.00 s to 2.90 s (90 missing)')
