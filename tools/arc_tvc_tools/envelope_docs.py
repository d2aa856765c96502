"""The envelope figures of docs/envelope.md and README.md, from finished sweeps.

Used by ``scripts/envelope_docs``: it runs the shipped sweeps ``envelope`` and the paper's three
operating points, then rewrites the blocks between ``<!-- envelope_docs:NAME -->`` and
``<!-- /envelope_docs:NAME -->`` from their ``envelope.csv``, ``results.csv`` and
``status.json``, and copies their figures. Everything here reads those files; nothing is typed
in by hand.
"""

from __future__ import annotations

import csv
import json
import re
from pathlib import Path

from arc_tvc_core.configs import CONFIG_LABELS, CONFIGS
from arc_tvc_sim.core.bounds import course_speed_bound, path_speed_limit

ENVELOPE = 'envelope'
PAPER = ('paper_dlc_60_wet', 'paper_dlc_120_dry', 'paper_dlc_140_dry')
SWEEPS = (ENVELOPE, *PAPER)
# (figure of a sweep's figures/, name under docs/figures/envelope/)
FIGURES = ((ENVELOPE, 'v_max.png', 'v_max.png'), (ENVELOPE, 'pass_map.png', 'pass_map.png'),
           ('paper_dlc_60_wet', 'robustness.png', 'robustness_dlc_60_wet.png'))
REASON_TEXT = {'spin_out': 'spin-out', 'sideslip': 'sideslip', 'solver_fallback': 'QP fallback',
               'cones': 'cones', 'gates': 'gates', 'crashed': 'crashed'}


def read_csv(path: Path) -> list[dict]:
    with path.open(newline='') as f:
        return list(csv.DictReader(f))


def _num(text: str) -> float | None:
    return float(text) if text not in ('', 'None') else None


def _kmh(v: float) -> str:
    return f'{v:g}'


def boundary_cell(row: dict) -> str:
    """One envelope entry: every tested speed passes up to the number; passing again above.

    ``row`` is a row of ``envelope.csv`` (strings). Examples: ``51``, ``47 (passes again at
    70 and from 160)``, ``every speed to 250``, ``none (fails from 40)``.
    """
    speeds = [float(v) for v in row['speeds_kmh'].split()]
    ok = [c == 'P' for c in row['pattern']]
    if all(ok):
        return f'every speed to {_kmh(speeds[-1])}'
    first_fail = ok.index(False)
    text = (f'none (fails from {_kmh(speeds[0])})' if first_fail == 0
            else _kmh(speeds[first_fail - 1]))
    runs: list[list[float]] = []   # the passing speeds above the first failure, in runs
    for i in range(first_fail, len(speeds)):
        if ok[i] and ok[i - 1]:
            runs[-1].append(speeds[i])
        elif ok[i]:
            runs.append([speeds[i]])
    if not runs:
        return text
    parts = [f'from {_kmh(r[0])}' if r[-1] == speeds[-1] and len(r) > 1
             else f'at {_kmh(r[0])}' if len(r) == 1 else f'at {_kmh(r[0])}-{_kmh(r[-1])}'
             for r in runs]
    listed = ', '.join(parts[:-1]) + ' and ' + parts[-1] if len(parts) > 1 else parts[0]
    return f'{text} (passes again {listed})'


def _by_mu(env: list[dict], criterion: str) -> dict[float, dict[str, dict]]:
    out: dict[float, dict[str, dict]] = {}
    for r in env:
        if r['criterion'] == criterion and int(r['sample']) < 0:
            out.setdefault(float(r['mu']), {})[r['config']] = r
    return dict(sorted(out.items()))


def envelope_table(env: list[dict], criterion: str, bounds: bool, digits: int = 1) -> str:
    """Markdown: rows friction, columns the configurations (and the two speed bounds)."""
    table = _by_mu(env, criterion)
    configs = [c for c in CONFIGS if any(c in cells for cells in table.values())]
    head = ['mu', *[CONFIG_LABELS[c] for c in configs]]
    if bounds:
        head += ['path friction limit', 'point-mass bound']
    lines = ['| ' + ' | '.join(head) + ' |', '|' + ' --- |' * len(head)]
    for mu, cells in table.items():
        row = [f'{mu:g}', *[boundary_cell(cells[c]) if c in cells else '-' for c in configs]]
        if bounds:
            row += [f'{path_speed_limit(mu):.{digits}f}', f'{course_speed_bound(mu):.{digits}f}']
        lines.append('| ' + ' | '.join(row) + ' |')
    return '\n'.join(lines)


def contiguous(row: dict) -> float | None:
    """The speed up to which every tested speed passes (None: the lowest fails)."""
    return _num(row['v_contiguous_kmh'])


def course_gains(env: list[dict], config: str = 'afs_tvc_ac', against: str = 'afs') -> str:
    """'+1 at mu 0.3, ...': course speed of ``config`` minus ``against`` per friction value."""
    parts = []
    for mu, cells in _by_mu(env, 'course_passed').items():
        a, b = contiguous(cells[config]), contiguous(cells[against])
        if a is not None and b is not None:
            parts.append(f'{a - b:+g} at {mu:g}')
    return ', '.join(parts)


def facts(env: list[dict], results: list[dict]) -> list[str]:
    """Counts that the reading of the tables rests on, each from the files."""
    course = [r for r in env if r['criterion'] == 'course_passed']
    stable = [r for r in env if r['criterion'] == 'stable']
    spun = sum(r['reason'] == 'spin_out' for r in results)
    fallback = sum('solver_fallback' in r['reasons'].split(';') for r in results)
    crashed = sum(r['status'] == 'crashed' for r in results)
    ratios = [contiguous(r) / course_speed_bound(float(r['mu'])) for r in course
              if contiguous(r) is not None]
    bent = {name: sum(r['monotonic'] != 'True' for r in rows)
            for name, rows in (('course', course), ('stable', stable))}
    out = [f'- course speed of AFS+TVC+AC against AFS [km/h] at each mu: '
           f'{course_gains(env)};',
           f'- boundaries not monotonic in speed: course {bent["course"]} of {len(course)}, '
           f'stable {bent["stable"]} of {len(stable)};',
           f'- of the {len(results)} runs {spun} spun out, {fallback} had a QP fallback and '
           f'{crashed} crashed;']
    if ratios:
        out.append(f'- the course boundaries reach {100 * min(ratios):.0f}-'
                   f'{100 * max(ratios):.0f} % of the point-mass bound.')
    return out


def sweep_line(name: str, status: dict, results: list[dict]) -> str:
    """Where the figures come from: command, revision, cases, time."""
    worker_s = sum(float(r['wall_time_s']) for r in results if r['wall_time_s'] not in ('',))
    return (f'`scripts/sweep {name}` at git revision `{status["git_revision"]}`: '
            f'{status["cases"]} cases, {status["crashed"]} crashed, {worker_s / 60:.0f} min of '
            'closed-loop runs in the workers')


def robustness_table(sweeps: dict[str, list[dict]]) -> str:
    """Markdown: per paper sweep and configuration, pass rates and the first failure reasons."""
    lines = ['| sweep | configuration | cases | stable | course passed | first failure reasons |',
             '| --- | --- | --- | --- | --- | --- |']
    for name, rows in sweeps.items():
        for config in CONFIGS:
            sub = [r for r in rows if r['config'] == config]
            if not sub:
                continue
            reasons: dict[str, int] = {}
            for r in sub:
                if r['reason']:
                    reasons[r['reason']] = reasons.get(r['reason'], 0) + 1
            text = ', '.join(f'{REASON_TEXT.get(k, k)} {n}' for k, n in
                             sorted(reasons.items(), key=lambda kv: -kv[1])) or '-'
            pct = {k: 100 * sum(r[k] == 'True' for r in sub) / len(sub)
                   for k in ('stable', 'course_passed')}
            lines.append(f'| {name} | {CONFIG_LABELS[config]} | {len(sub)} | '
                         f'{pct["stable"]:.0f} % | {pct["course_passed"]:.0f} % | {text} |')
    return '\n'.join(lines)


def replace_block(text: str, name: str, body: str) -> str:
    """``text`` with the block ``name`` replaced by ``body``; ValueError without its markers."""
    pattern = re.compile(rf'(<!-- envelope_docs:{name} -->\n).*?(<!-- /envelope_docs:{name} -->)',
                         re.DOTALL)
    if len(pattern.findall(text)) != 1:
        raise ValueError(f'block {name}: needs exactly one <!-- envelope_docs:{name} --> ... '
                         f'<!-- /envelope_docs:{name} --> pair')
    return pattern.sub(lambda m: m.group(1) + body.rstrip('\n') + '\n' + m.group(2), text)


def blocks(out: Path) -> dict[str, str]:
    """Every generated block from the sweeps under ``out`` (``out/<sweep>/``)."""
    env = read_csv(out / ENVELOPE / 'envelope.csv')
    results = read_csv(out / ENVELOPE / 'results.csv')
    status = json.loads((out / ENVELOPE / 'status.json').read_text())
    paper = {name: read_csv(out / name / 'results.csv') for name in PAPER}
    paper_status = {name: json.loads((out / name / 'status.json').read_text()) for name in PAPER}
    source = sweep_line(ENVELOPE, status, results)
    course_head = ('**Course passed** (no ISO 3888-1 cone touched, all three gates): every '
                   'tested speed passes up to the number [km/h], the next tested speed (one '
                   'above) fails; "passes again" lists passing speeds above a failure.')
    stable_head = ("**Stable** (no spin-out, |beta| over the whole run within eq. 27's "
                   'atan(0.02 mu g)): the same reading.')
    docs = '\n'.join([source + '.', '', course_head, '',
                      envelope_table(env, 'course_passed', bounds=True), '', stable_head, '',
                      envelope_table(env, 'stable', bounds=False), '', *facts(env, results)])
    readme = '\n'.join([source + ' (docs/envelope.md). Course passed, km/h (the failing '
                        'speed is one above):', '',
                        envelope_table(env, 'course_passed', bounds=True, digits=0), '',
                        *facts(env, results)])
    revs = sorted({s['git_revision'] for s in paper_status.values()})
    robust = '\n'.join([
        f'`scripts/sweep {" / ".join(PAPER)}` at git revision `{", ".join(revs)}`: the four '
        'configurations on the same 25 perturbed cars each:', '', robustness_table(paper)])
    return {'envelope_docs': docs, 'envelope_readme': readme, 'robustness': robust}
