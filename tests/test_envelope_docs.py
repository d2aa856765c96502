"""scripts/envelope_docs: the envelope entries read off the pass/fail patterns, and the blocks."""

import pytest

from arc_tvc_tools.envelope_docs import (
    boundary_cell,
    course_gains,
    envelope_table,
    facts,
    replace_block,
)

SPEEDS = '40 50 60 70 80 90'


def row(pattern: str, config: str = 'afs', mu: str = '0.5', criterion: str = 'course_passed',
        speeds: str = SPEEDS) -> dict:
    """A row of envelope.csv as scripts/sweep writes it (strings)."""
    values = [float(v) for v in speeds.split()]
    ok = [c == 'P' for c in pattern]
    n = ok.index(False) if False in ok else len(ok)
    return {'config': config, 'sample': '-1', 'mu': mu, 'criterion': criterion,
            'pattern': pattern, 'speeds_kmh': speeds,
            'v_contiguous_kmh': f'{values[n - 1]}' if n else '',
            'monotonic': str(all(not c for c in ok[n:]))}


@pytest.mark.parametrize(('pattern', 'text'), [
    ('PPPPPP', 'every speed to 90'),
    ('PPPFFF', '60'),
    ('FFFFFF', 'none (fails from 40)'),
    ('PFFPFF', '40 (passes again at 70)'),
    ('PPFPPF', '50 (passes again at 70-80)'),
    ('PFPFPP', '40 (passes again at 60 and from 80)'),
    ('PPCFFF', '50'),
])
def test_an_entry_is_the_contiguous_speed_and_lists_the_passes_above_a_failure(pattern, text):
    assert boundary_cell(row(pattern)) == text


def test_the_table_has_one_row_per_friction_and_the_gain_is_a_difference_of_entries():
    env = [row('PPPFFF', 'afs', '0.5'), row('PPPPFF', 'afs_tvc_ac', '0.5'),
           row('PFFFFF', 'afs', '1.0'), row('FFFFFF', 'afs_tvc_ac', '1.0')]
    lines = envelope_table(env, 'course_passed', bounds=False).splitlines()
    assert lines[0] == '| mu | AFS | AFS+TVC+AC |'
    assert lines[2:] == ['| 0.5 | 60 | 70 |', '| 1 | 40 | none (fails from 40) |']
    # No entry at mu = 1.0 for AFS+TVC+AC: no difference there.
    assert course_gains(env) == '+10 at 0.5'


def test_the_facts_count_bent_boundaries_and_failures_from_the_rows():
    env = [row('PPPFFF', 'afs'), row('PFPFFF', 'afs_tvc_ac'),
           row('PPPPPP', 'afs', criterion='stable'), row('PPPPPP', 'afs_tvc_ac',
                                                         criterion='stable')]
    results = [{'reason': 'spin_out', 'reasons': 'spin_out;cones', 'status': 'completed'},
               {'reason': 'cones', 'reasons': 'solver_fallback;cones', 'status': 'completed'},
               {'reason': 'crashed', 'reasons': 'crashed', 'status': 'crashed'}]
    text = '\n'.join(facts(env, results))
    assert 'course 1 of 2, stable 0 of 2' in text
    assert 'of the 3 runs 1 spun out, 1 had a QP fallback and 1 crashed' in text


def test_a_block_is_replaced_between_its_markers_and_a_missing_one_is_an_error():
    text = ('a\n<!-- envelope_docs:x -->\nold\nlines\n<!-- /envelope_docs:x -->\nb\n'
            '<!-- envelope_docs:y -->\n<!-- /envelope_docs:y -->\n')
    out = replace_block(text, 'x', 'new\n')
    assert out == text.replace('old\nlines\n', 'new\n')
    assert replace_block(out, 'x', 'new') == out
    with pytest.raises(ValueError, match='block z'):
        replace_block(text, 'z', 'new')
    with pytest.raises(ValueError, match='block x'):
        replace_block(text + text, 'x', 'new')
