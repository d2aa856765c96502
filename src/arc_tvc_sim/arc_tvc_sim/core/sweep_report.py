"""A sweep's outputs: the results table, the envelope table, report.md and its figures.

- ``results.csv`` (and ``results.parquet`` where pyarrow is installed): one row per case with
  its parameters, KPIs, pass flags, failure reason and wall time (``arc_tvc_sim.core.sweep``);
- ``envelope.csv``: per configuration and grid point, the highest stable and the highest
  course-passing speed with their brackets (:func:`arc_tvc_sim.core.sweep.boundaries`);
- ``report.md`` with a header that makes the sweep reproducible (command, git revision,
  versions, the spec verbatim) and the figures: a speed x friction pass/fail map per
  configuration coloured by failure reason, the v_max(mu) overlay of all configurations with
  the path's friction limit and the point-mass bound of the course, and robustness plots (pass
  rate against each perturbation).
"""

from __future__ import annotations

import csv
import math
import platform
from collections import Counter
from importlib import metadata
from pathlib import Path

import matplotlib

matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from arc_tvc_core.configs import CONFIG_LABELS, CONFIGS  # noqa: E402
from arc_tvc_sim.core.bounds import course_speed_bound, path_speed_limit  # noqa: E402
from arc_tvc_sim.core.sweep import (  # noqa: E402
    CRITERIA,
    SPEED_KEY,
    Case,
    Sweep,
    boundaries,
    outcomes_of,
)

REASON_COLOURS = {'': ('passed', '#2ca02c'), 'spin_out': ('spin-out', '#d62728'),
                  'sideslip': ('sideslip over its bound', '#ff7f0e'),
                  'solver_fallback': ('solver fallback', '#9467bd'),
                  'cones': ('cones', '#1f77b4'), 'gates': ('gates', '#17becf'),
                  'crashed': ('crashed', '#000000')}
"""Failure reason (``verdict``'s first, or ``crashed``) -> legend label and colour."""
CRITERION_LABELS = {'stable': 'stable', 'course_passed': 'course passed'}
VERSIONS = ('numpy', 'scipy', 'numba', 'osqp', 'daqp', 'clarabel', 'matplotlib', 'joblib',
            'ray')


def versions() -> dict[str, str]:
    """Python and the versions of the packages a sweep's numbers depend on."""
    out = {'python': platform.python_version()}
    for dist in VERSIONS:
        try:
            out[dist] = metadata.version(dist)
        except metadata.PackageNotFoundError:
            out[dist] = 'absent'
    return out


# -- tables --------------------------------------------------------------------------------------

def columns(rows: list[dict]) -> list[str]:
    """Every column of the rows, in first-seen order."""
    out: dict[str, None] = {}
    for row in rows:
        out.update(dict.fromkeys(row))
    return list(out)


def write_results(rows: list[dict], out: Path) -> list[Path]:
    """``results.csv``, and ``results.parquet`` if pyarrow is installed; the paths written."""
    cols = columns(rows)
    path = out / 'results.csv'
    with path.open('w', newline='') as f:
        writer = csv.DictWriter(f, fieldnames=cols, restval='')
        writer.writeheader()
        writer.writerows(rows)
    written = [path]
    try:
        import pyarrow as pa
        import pyarrow.parquet as pq
    except ImportError:
        return written
    table = pa.Table.from_pylist([{c: _plain(r.get(c)) for c in cols} for r in rows])
    pq.write_table(table, out / 'results.parquet')
    return [*written, out / 'results.parquet']


def _plain(value):
    if isinstance(value, (list, tuple, dict)):
        return str(value)
    return value


def read_results(path: Path) -> list[dict]:
    """``results.csv`` back as dicts of strings (for tests and comparisons)."""
    with path.open(newline='') as f:
        return list(csv.DictReader(f))


def representative(cases: dict[str, Case]) -> dict[tuple, Case]:
    """One case per envelope group."""
    out: dict[tuple, Case] = {}
    for case in cases.values():
        out.setdefault(case.group, case)
    return out


def envelope_rows(sweep: Sweep, cases: dict[str, Case], rows: dict[str, dict]) -> list[dict]:
    """The envelope table: one row per group and criterion, with the group's parameters."""
    reps = representative(cases)
    out = []
    for b in boundaries(outcomes_of(cases.values(), rows)):
        case = reps[b['group']]
        params = {k: v for k, v in case.params.items() if k != SPEED_KEY}
        out.append({'config': case.config, 'sample': case.sample, **params,
                    'criterion': b['criterion'], 'v_max_kmh': b['v_max'],
                    'v_max_fail_kmh': b['v_max_fail'], 'v_contiguous_kmh': b['v_contiguous'],
                    'v_contiguous_fail_kmh': b['v_contiguous_fail'],
                    'monotonic': b['monotonic'], 'pattern': b['pattern'],
                    'speeds_kmh': ' '.join(f'{v:g}' for v in b['speeds'])})
    return out


def envelope_cell(row: dict) -> str:
    """One envelope entry as text: the highest passing speed with its bracket."""
    v, fail = row['v_max_kmh'], row['v_max_fail_kmh']
    if v is None:
        return f'none (fails from {fail:g})'
    text = f'>= {v:g} (top of the grid)' if fail is None else f'{v:g} (fails {fail:g})'
    if not row['monotonic']:
        c, cf = row['v_contiguous_kmh'], row['v_contiguous_fail_kmh']
        below = f'fails at {cf:g}' if c is None else f'every speed up to {c:g}, fails {cf:g}'
        text += f'; **not monotonic**: {below}'
    return text


def envelope_markdown(env: list[dict]) -> str:
    """Markdown table per criterion: rows friction (and other grid values), columns configs."""
    configs = [c for c in CONFIGS if any(r['config'] == c for r in env)]
    lines = []
    for criterion in CRITERIA:
        sub = [r for r in env if r['criterion'] == criterion]
        if not sub:
            continue
        keys = [k for k in sub[0] if k not in ('config', 'criterion', 'v_max_kmh',
                                                'v_max_fail_kmh', 'v_contiguous_kmh',
                                                'v_contiguous_fail_kmh', 'monotonic',
                                                'pattern', 'speeds_kmh', 'sample')
                and len({_fmt(r.get(k)) for r in sub}) > 1
                and not (k == 'mu_estimate' and all(r[k] == r['mu'] for r in sub))] or ['mu']
        if any(r['sample'] >= 0 for r in sub):
            keys = ['sample', *keys]
        lines += [f'**{CRITERION_LABELS[criterion]}**: highest speed [km/h] that passes, with '
                  'the failing speed above it', '',
                  '| ' + ' | '.join(keys + [CONFIG_LABELS[c] for c in configs]) + ' |',
                  '|' + ' --- |' * (len(keys) + len(configs))]
        points: dict[tuple, dict[str, dict]] = {}
        for r in sub:
            points.setdefault(tuple(_fmt(r.get(k)) for k in keys), {})[r['config']] = r
        for point in sorted(points, key=_sort_key):
            cells = [envelope_cell(points[point][c]) if c in points[point] else '-'
                     for c in configs]
            lines.append('| ' + ' | '.join([*point, *cells]) + ' |')
        lines.append('')
    return '\n'.join(lines)


def _fmt(value) -> str:
    return f'{value:g}' if isinstance(value, float) else str(value)


def _sort_key(point: tuple) -> tuple:
    out = []
    for v in point:
        try:
            out.append((0, float(v), ''))
        except ValueError:
            out.append((1, 0.0, v))
    return tuple(out)


# -- figures ---------------------------------------------------------------------------------

def figure_pass_map(rows: list[dict], path: Path, title: str) -> Path | None:
    """Speed x friction map per configuration, each case coloured by its failure reason."""
    nominal = [r for r in rows if r['sample'] == min(x['sample'] for x in rows)]
    speeds = {r[SPEED_KEY] for r in nominal}
    mus = {r['mu'] for r in nominal}
    if len(speeds) < 2 and len(mus) < 2:
        return None
    configs = [c for c in CONFIGS if any(r['config'] == c for r in nominal)]
    ncol = 2 if len(configs) == 4 else len(configs)
    nrow = math.ceil(len(configs) / ncol)
    fig, axes = plt.subplots(nrow, ncol, figsize=(6.0 * ncol, 3.2 * nrow + 0.8), sharey=True,
                             sharex=True, squeeze=False)
    axes = [ax for row in axes for ax in row]
    mu_sorted = sorted(mus)
    dmu = min(np.diff(mu_sorted)) if len(mu_sorted) > 1 else 0.1
    for ax, config in zip(axes, configs):
        sub = [r for r in nominal if r['config'] == config]
        for reason, (label, colour) in REASON_COLOURS.items():
            pts = [r for r in sub if (r['reason'] or '') == reason]
            if pts:
                ax.scatter([r[SPEED_KEY] for r in pts], [r['mu'] for r in pts], s=40,
                           marker='s', color=colour, label=label, edgecolors='none')
        ax.set_title(CONFIG_LABELS[config])
        ax.set_ylim(mu_sorted[0] - dmu / 2, mu_sorted[-1] + dmu / 2)
        ax.grid(alpha=0.3)
    for ax in axes[-ncol:]:
        ax.set_xlabel('speed [km/h]')
    for ax in axes[::ncol]:
        ax.set_ylabel('road friction mu [-]')
    handles = {}
    for ax in axes:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            handles.setdefault(lab, h)
    fig.legend(handles.values(), handles.keys(), loc='lower center', ncol=len(handles),
               frameon=False)
    fig.suptitle(f'{title}: first failure reason per case (passed: stable and course passed)')
    fig.tight_layout(rect=(0, 0.06, 1, 0.96))
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _speeds(rows: list[dict], key: str, top: float) -> np.ndarray:
    """A boundary per row [km/h]: None (never passed) as NaN, open at the top as ``top``."""
    return np.array([np.nan if r[key] is None else r[key] for r in rows], dtype=float)


def figure_overlay(env: list[dict], path: Path, title: str) -> Path | None:
    """v_max(mu) of every configuration, stable and course passed, with the computed bounds.

    Solid lines: the speed up to which every tested speed passed, with an error bar to the
    failing speed above it. Where a criterion passes again above its first failure (not
    monotonic in speed) the highest passing speed is drawn as a hollow marker on a dotted line.
    Triangles: passed up to the top of the grid. The path's friction limit
    (:func:`~.bounds.path_speed_limit`) and the point-mass bound of the course
    (:func:`~.bounds.course_speed_bound`) are computed at each friction value.
    """
    nominal = [r for r in env if r['sample'] == min(x['sample'] for x in env)]
    mus = sorted({r['mu'] for r in nominal})
    if len(mus) < 2:
        return None
    configs = [c for c in CONFIGS if any(r['config'] == c for r in nominal)]
    fig, axes = plt.subplots(1, 2, figsize=(12, 5.2), sharey=True)
    mu_fine = np.linspace(mus[0], mus[-1], 25)
    limit = [path_speed_limit(m) for m in mu_fine]
    bound = [course_speed_bound(m) for m in mu_fine]
    top = max(max(r['speeds_kmh'].split(), key=float) for r in nominal)
    top = float(top)
    for ax, criterion in zip(axes, CRITERIA):
        ax.plot(mu_fine, limit, 'k--', lw=1.2,
                label='path friction limit sqrt(mu g / kappa_max)')
        ax.plot(mu_fine, bound, 'k:', lw=1.6, label='point-mass bound of the course')
        for i, config in enumerate(configs):
            sub = sorted((r for r in nominal if r['config'] == config
                          and r['criterion'] == criterion), key=lambda r: r['mu'])
            x = np.array([r['mu'] for r in sub]) + (i - 1.5) * 0.005
            c = _speeds(sub, 'v_contiguous_kmh', top)
            fail = _speeds(sub, 'v_contiguous_fail_kmh', top)
            line = ax.errorbar(x, c, yerr=[np.zeros_like(c), np.nan_to_num(fail - c)],
                               marker='o', ms=4, capsize=3, label=CONFIG_LABELS[config])
            colour = line[0].get_color()
            opened = np.isnan(fail) & ~np.isnan(c)
            if opened.any():
                ax.scatter(x[opened], c[opened], marker='^', s=60, color=colour, zorder=5)
            broken = np.array([not r['monotonic'] for r in sub])
            if broken.any():
                v = _speeds(sub, 'v_max_kmh', top)
                ax.plot(x[broken], v[broken], linestyle='none', marker='o', ms=8,
                        markerfacecolor='none', color=colour)
                for xi, ci, vi in zip(x[broken], c[broken], v[broken]):
                    ax.plot([xi, xi], [ci, vi], ':', color=colour, lw=1)
        ax.set_title(f'{CRITERION_LABELS[criterion]}')
        ax.set_xlabel('road friction mu [-]')
        ax.set_ylim(0, max(top, max(bound)) * 1.08)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel('speed [km/h]')
    axes[1].legend(fontsize=8, loc='upper left')
    fig.suptitle(f'{title}: every tested speed passes up to the line (bar: to the failing '
                 'speed); hollow: highest speed passing again above a failure; triangle: top '
                 'of the grid', fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def figure_robustness(rows: list[dict], keys: list[str], path: Path, title: str,
                      bins: int = 5) -> Path | None:
    """Pass rate against each perturbed key, per configuration: course (solid), stable (dashed).

    The cases are binned by quantile of the key's drawn value; ``plant.tire.*`` keys show the
    front axle's value.
    """
    keys = [k for k in keys if any(r.get(k) is not None for r in rows)]
    if not keys:
        return None
    configs = [c for c in CONFIGS if any(r['config'] == c for r in rows)]
    ncol = min(4, len(keys))
    nrow = math.ceil(len(keys) / ncol)
    fig, axes = plt.subplots(nrow, ncol, figsize=(3.8 * ncol, 3.0 * nrow + 0.9), squeeze=False,
                             sharey=True)
    axes = [ax for row in axes for ax in row]
    colours = plt.rcParams['axes.prop_cycle'].by_key()['color']
    for ax, key in zip(axes, keys):
        values = np.array([float(r[key]) for r in rows if r.get(key) is not None])
        edges = np.unique(np.quantile(values, np.linspace(0, 1, bins + 1)))
        if edges.size < 2:
            edges = np.array([values.min() - 0.5, values.max() + 0.5])
        for n, config in enumerate(configs):
            sub = [r for r in rows if r['config'] == config and r.get(key) is not None]
            x = np.array([float(r[key]) for r in sub])
            which = np.clip(np.searchsorted(edges, x, side='right') - 1, 0, edges.size - 2)
            for criterion, style in (('course_passed', '-'), ('stable', '--')):
                ok = np.array([bool(r[criterion]) for r in sub])
                centres = [x[which == b].mean() for b in range(edges.size - 1)
                           if (which == b).any()]
                rates = [100.0 * ok[which == b].mean() for b in range(edges.size - 1)
                         if (which == b).any()]
                ax.plot(centres, rates, style, marker='o', ms=3, color=colours[n % 10],
                        label=CONFIG_LABELS[config] if style == '-' else None)
        ax.set_ylim(-5, 105)
        ax.grid(alpha=0.3)
        name = key.lstrip('~')
        ax.set_xlabel(name + (' (front axle)' if name.startswith('plant.tire.') else ''))
    for ax in axes[len(keys):]:
        ax.set_visible(False)
    for ax in axes[::ncol]:
        ax.set_ylabel('pass rate [% of cases]')
    axes[0].legend(fontsize=7)
    fig.suptitle(f'{title}: pass rate against each perturbation (binned by quantile); solid: '
                 'course passed, dashed: stable', fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def kpi_spread(rows: list[dict]) -> list[str]:
    """Markdown table: per configuration, median and 5-95 % range of the main KPIs."""
    keys = (('e_y_rms_m', 'e_Y RMS [m]', '{:.3f}'), ('e_y_max_m', 'e_Y max [m]', '{:.3f}'),
            ('beta_run_max_deg', 'beta max, run [deg]', '{:.2f}'),
            ('a_y_max_g', 'a_y max [g]', '{:.3f}'), ('cones_hit', 'cones hit', '{:.0f}'))
    configs = [c for c in CONFIGS if any(r['config'] == c for r in rows)]
    lines = ['| KPI: median [5 %, 95 %] | ' + ' | '.join(CONFIG_LABELS[c] for c in configs)
             + ' |', '|' + ' --- |' * (len(configs) + 1)]
    for key, label, fmt in keys:
        cells = []
        for config in configs:
            v = np.array([float(r[key]) for r in rows if r['config'] == config
                          and r[key] is not None], dtype=float)
            if not v.size:
                cells.append('-')
                continue
            lo, mid, hi = np.percentile(v, [5, 50, 95])
            cells.append(f'{fmt.format(mid)} [{fmt.format(lo)}, {fmt.format(hi)}]')
        lines.append(f'| {label} | ' + ' | '.join(cells) + ' |')
    return lines


# -- report ----------------------------------------------------------------------------------

def pass_rates(rows: list[dict]) -> list[str]:
    """Markdown table: cases, stable, course passed and passed [%] per configuration."""
    lines = ['| configuration | cases | stable | course passed | both | crashed |',
             '| --- | --- | --- | --- | --- | --- |']
    for config in (c for c in CONFIGS if any(r['config'] == c for r in rows)):
        sub = [r for r in rows if r['config'] == config]
        n = len(sub)

        def pct(key, sub=sub, n=n):
            return f'{100.0 * sum(bool(r[key]) for r in sub) / n:.0f} %'

        crashed = sum(r['status'] == 'crashed' for r in sub)
        lines.append(f'| {CONFIG_LABELS[config]} | {n} | {pct("stable")} | '
                     f'{pct("course_passed")} | {pct("passed")} | {crashed} |')
    return lines


def reason_counts(rows: list[dict]) -> list[str]:
    """One line per failure reason: how many cases of each configuration it stopped."""
    counts = Counter((r['config'], r['reason'] or '') for r in rows)
    out = []
    for reason, (label, _) in REASON_COLOURS.items():
        per = [f'{CONFIG_LABELS[c]} {counts[(c, reason)]}' for c in CONFIGS
               if counts[(c, reason)]]
        if per:
            out.append(f'- {label}: ' + ', '.join(per))
    return out


def write_report(out: Path, sweep: Sweep, run, command: str, revision: str) -> Path:
    """Tables, figures and ``report.md`` of a finished (or interrupted) sweep."""
    fig_dir = out / 'figures'
    fig_dir.mkdir(parents=True, exist_ok=True)
    rows = [run.rows[i] for i in run.cases if i in run.rows]
    rows.sort(key=lambda r: (CONFIGS.index(r['config']), r['sample'], r['mu'], r[SPEED_KEY]))
    tables = write_results(rows, out)
    spec = sweep.spec
    crashed = [r for r in rows if r['status'] == 'crashed']
    state = (f'**interrupted ({run.interrupted})**: {len(rows)} of the cases so far finished; '
             '`--resume` completes it' if run.interrupted else 'completed')
    v = versions()
    case_time = sum(r['wall_time_s'] for r in rows if math.isfinite(r['wall_time_s']))
    lines = [f'# Sweep `{spec.name}`' + (f': {spec.description}' if spec.description else ''),
             '',
             f'- command: `{command}`',
             f'- git revision: `{revision}`; {platform.node()}, {platform.platform()}',
             '- versions: ' + ', '.join(f'{k} {val}' for k, val in v.items()),
             f'- backend: {run.backend or "none (every case reused)"}'
             + (f', {run.workers} workers' if run.workers else ''),
             f'- {state}: {len(rows)} cases ({run.ran} run now, {run.reused} reused from '
             f'earlier runs in this directory), {len(crashed)} crashed; wall time of this run '
             f'{run.wall_time_s:.1f} s; the cases took {case_time:.0f} s in their workers '
             '(all runs)',
             f'- base scenario `{spec.base}`; the spec is at the end of this report and in '
             '`spec.yaml`; every case in `results.csv` and `cases/<case_id>/`', '']
    if crashed:
        lines += ['## Crashed cases', ''] + [
            f'- `{r["case_id"]}` ({CONFIG_LABELS[r["config"]]}, {r[SPEED_KEY]:g} km/h, mu '
            f'{r["mu"]:g}): `cases/{r["case_id"]}/traceback.txt`' for r in crashed[:20]]
        lines += [f'- ... and {len(crashed) - 20} more' if len(crashed) > 20 else '', '']
    lines += ['## Pass criteria', '',
              'From `arc_tvc_sim.core.kpis.verdict`: **stable** = no spin-out (|beta| > '
              '15 deg or |e_psi| > 45 deg, or a non-finite state) and |beta| over the whole run '
              'within ' + (f'{spec.criteria.sideslip_bound_deg:g} deg'
                           if spec.criteria.sideslip_bound_deg is not None else
                           "eq. 27's bound atan(0.02 mu g) at the road's friction")
              + f'; **course passed** = at most {spec.criteria.max_cones} ISO 3888-1 cones '
              'touched and all three gates passed. '
              + ('A run whose MPC or allocator QP failed (fallback used) passes neither.'
                 if spec.criteria.solver_fallback_fails else
                 'Solver fallbacks are counted but do not fail a run.'), '',
              '## Pass rates', ''] + pass_rates(rows) + ['', 'First failure reason per case:',
                                                         ''] + reason_counts(rows) + ['']
    env = []
    if spec.envelope is not None:
        env = envelope_rows(sweep, run.cases, run.rows)
        write_csv(out / 'envelope.csv', env)
        e = spec.envelope
        lines += ['## Envelope', '',
                  f'Coarse grid {e.speed_kmh[0]:g}-{e.speed_kmh[1]:g} km/h every '
                  f'{e.step_kmh:g} km/h, extended downwards until every configuration passes '
                  f'(not below {e.min_speed_kmh:g} km/h), then bisection of every bracket '
                  f'between a passing and a failing speed to {e.resolution_kmh:g} km/h. Each '
                  'entry: the highest speed that passed and the failing speed above it. Where '
                  'the results are not monotonic in speed (a failure below a pass), the entry '
                  'also gives the speed up to which every tested speed passed; bisection finds '
                  'one transition inside a bracket, so a failure band narrower than the coarse '
                  'step between two passing speeds can be missed. `envelope.csv` has every '
                  'pass/fail pattern.', '', envelope_markdown(env)]
        broken = [r for r in env if not r['monotonic']]
        if broken:
            lines += [f'{len(broken)} of {len(env)} boundaries are not monotonic in speed:', '']
            lines += [f'- {CONFIG_LABELS[r["config"]]}, mu {r["mu"]:g}, '
                      f'{CRITERION_LABELS[r["criterion"]]}: '
                      + ' '.join(f'{s}{p}' for s, p in zip(r['speeds_kmh'].split(),
                                                            r['pattern']))
                      for r in broken] + ['']
        mus = sorted({r['mu'] for r in env})
        lines += ['Computed bounds at each friction value (`arc_tvc_sim.core.bounds`): '
                  'the path friction limit, above which the DLC reference asks for more than '
                  'mu g (`path_speed_limit`), and the point-mass bound, the highest speed at '
                  'which any car with |a_y| <= mu g at constant speed can keep its CG inside '
                  'the gates narrowed by half its width (`course_speed_bound`):', '',
                  '| mu | ' + ' | '.join(f'{m:g}' for m in mus) + ' |',
                  '|' + ' --- |' * (len(mus) + 1),
                  '| path friction limit [km/h] | '
                  + ' | '.join(f'{path_speed_limit(m):.1f}' for m in mus) + ' |',
                  '| point-mass bound of the course [km/h] | '
                  + ' | '.join(f'{course_speed_bound(m):.1f}' for m in mus) + ' |', '']
    lines += ['## Figures', '']
    fig = figure_pass_map(rows, fig_dir / 'pass_map.png', spec.name)
    if fig:
        lines += [f'![pass/fail map](figures/{fig.name})', '']
    if env:
        fig = figure_overlay(env, fig_dir / 'v_max.png', spec.name)
        if fig:
            lines += [f'![v_max against friction](figures/{fig.name})', '']
    perturbed = [f'~{k}' for k in sorted(spec.monte_carlo.perturb)]
    fig = figure_robustness(rows, perturbed, fig_dir / 'robustness.png', spec.name)
    if fig:
        lines += [f'![pass rate against the perturbations](figures/{fig.name})', '',
                  f'KPIs over the {spec.monte_carlo.samples} perturbed samples of every grid '
                  'point:', ''] + kpi_spread(rows) + ['']
    lines += ['## The spec', '', '```yaml', sweep.text.rstrip(), '```', '',
              'Tables: ' + ', '.join(f'`{p.name}`' for p in tables)
              + (', `envelope.csv`' if env else ''), '']
    report = out / 'report.md'
    report.write_text('\n'.join(lines))
    return report


def write_csv(path: Path, rows: list[dict]) -> None:
    """Rows as CSV (columns in first-seen order)."""
    with path.open('w', newline='') as f:
        writer = csv.DictWriter(f, fieldnames=columns(rows), restval='')
        writer.writeheader()
        writer.writerows(rows)

