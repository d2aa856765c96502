"""Malformed configuration files generated from the shipped ones (seeded): test_config_fuzz.py.

Four kinds of file: scenarios, node parameter files (plant, MPC, allocator, recorder), tire
files and path CSVs. Each case is one file broken one way: a key deleted, duplicated or
unknown, a wrong type, a value out of range, a huge or non-finite number, a YAML syntax error,
the text truncated, invalid UTF-8, binary garbage. ``expect`` is what the one error line must
say right after the file's name (a regular expression): the key, or the line (and column).
"""

from __future__ import annotations

import copy
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from arc_tvc_plant.core.tire import default_tire_file
from arc_tvc_sim.core.scenario import load_scenario, scenario_dir
from arc_tvc_sim.graph import node_parameters

SEED = 20261218
HUGE_INT = '1' + '0' * 400            # beyond the float range
HUGER_INT = '7' * 5000                # beyond Python's 4300 digits of int()
AT_LINE = r':\d+: '                   # file:line: (not UTF-8)
AT_LINE_COL = r':\d+:\d+: invalid YAML: '


@dataclass(frozen=True)
class Case:
    """One malformed file and the regex its error must match after the file's name.

    ``kind``: 'scenario', 'params', 'tire' or 'path'; ``name``: what was broken.
    """

    kind: str
    name: str
    file: Path
    expect: str
    node: str = ''
    """params: the node the file is for (arc_tvc_plant, ...)."""


def _dump(data, flow: bool | None = None) -> str:
    return yaml.safe_dump(data, sort_keys=False, default_flow_style=flow, width=1000)


def _set(data: dict, dotted: str, value) -> dict:
    out = copy.deepcopy(data)
    *parents, last = dotted.split('.')
    d = out
    for k in parents:
        d = d.setdefault(k, {})
    d[last] = value
    return out


def _delete(data: dict, dotted: str) -> dict:
    out = copy.deepcopy(data)
    *parents, last = dotted.split('.')
    d = out
    for k in parents:
        d = d[k]
    del d[last]
    return out


def _text_mutations(text: str, rng: np.random.Generator, key_line: int
                    ) -> list[tuple[str, bytes, str]]:
    """Syntax-level breakages of a YAML text: (name, bytes, expect after the file name).

    ``key_line`` (0-based) is a ``key: value`` line, not the document's first entry (the text
    cut inside its key must still be a broken mapping, not a lone word).
    """
    lines = text.splitlines()
    line = lines[key_line]
    indent = len(line) - len(line.lstrip())
    key = line.split(':')[0].strip()
    start = sum(len(x) + 1 for x in lines[:key_line])
    cut_at = start + indent + int(rng.integers(1, max(2, len(key))))
    dup = '\n'.join(lines[:key_line + 1] + [line] + lines[key_line + 1:]) + '\n'
    encoded = text.encode()
    end = start + len(line)
    bad_utf8 = encoded[:end] + b' # \xff\xfe' + encoded[end:]
    with_colon = '\n'.join(lines[:key_line] + [line + ' extra: 1'] + lines[key_line + 1:])
    return [
        ('duplicate_key', dup.encode(),
         rf':{key_line + 2}:{indent + 1}: invalid YAML: duplicate key '
         rf"'{re.escape(key)}' \(first at line {key_line + 1}\)"),
        ('truncated_in_a_key', text[:cut_at].encode(), AT_LINE_COL),
        ('colon_in_a_value', with_colon.encode(), AT_LINE_COL),
        ('unclosed_flow', (text + 'broken: [1, 2\n').encode(), AT_LINE_COL),
        ('tab_indentation', (text + '\tmore: 1\n').encode(), AT_LINE_COL),
        ('unterminated_quote', (text + 'note: "no end\n').encode(), AT_LINE_COL),
        ('recursive_alias', (text + 'loop: &a [1, *a]\n').encode(), AT_LINE_COL + 'alias'),
        ('huge_int_literal', (text + f'big: {HUGER_INT}\n').encode(), AT_LINE_COL + 'cannot'),
        ('invalid_utf8', bad_utf8, rf':{key_line + 1}: not UTF-8'),
        ('binary_garbage', rng.bytes(300), r'(:\d+)+: '),
    ]


# --- scenarios --------------------------------------------------------------------------------

SCENARIO_VALUES = [
    # (what, dotted key, value, expect after the file name)
    ('unknown_key', 'speeed', 3.0, r': speeed: unknown key'),
    ('wrong_type', 'speed_kmh', 'fast', r': speed_kmh: expected a number'),
    ('wrong_type', 'mu', [0.5], r': mu: expected a number'),
    ('wrong_type', 'duration', True, r': duration: expected a number'),
    ('wrong_type', 'rates', 5, r': rates: expected a mapping'),
    ('wrong_type', 'initial', [1, 2], r': initial: expected a mapping'),
    ('wrong_type', 'kpi_window_x', 'all', r': kpi_window_x: expected a list'),
    ('wrong_type', 'path', 'dlc', r': path: expected a mapping'),
    ('out_of_range', 'speed_kmh', 1.0e6, r': speed_kmh: must be in'),
    ('out_of_range', 'mu', 7.0, r': mu: must be in'),
    ('out_of_range', 'mu_estimate', 0.0, r': mu_estimate: must be in'),
    ('out_of_range', 'duration', 1.0e12, r': duration: must be in \(0, 3600\] s'),
    ('out_of_range', 'duration', -1.0, r': duration: must be in'),
    ('out_of_range', 'rates.plant_hz', 1.0e9, r': rates.plant_hz: must be in \(0, 10000\] Hz'),
    ('out_of_range', 'rates.mpc_hz', 1.0e12, r': rates.mpc_hz: must be in'),
    ('out_of_range', 'rates.allocator_hz', 0.0, r': rates.allocator_hz: must be in'),
    ('inconsistent', 'rates.allocator_hz', 30.0, r': rates.allocator_hz: must divide'),
    ('out_of_range', 'initial.x', 1.0e300, r': initial.x: must be within'),
    ('out_of_range', 'initial.psi', 1.0e9, r': initial.psi: must be within'),
    ('inconsistent', 'kpi_window_x', [200.0, 50.0], r': kpi_window_x: must be'),
    ('out_of_range', 'limits.delta_max', -0.1, r': limits.delta_max: must be positive'),
    ('non_finite', 'mu', float('nan'), r': mu: expected a finite number'),
    ('non_finite', 'speed_kmh', float('inf'), r': speed_kmh: expected a finite number'),
    ('huge_int', 'duration', int(HUGE_INT), r': duration: expected a finite number'),
    ('out_of_range', 'faults', {'motor_failures': [{'wheel': 'rx', 't': 1.0}]},
     r': faults.motor_failures\[0\].wheel: expected one of'),
    ('out_of_range', 'faults', {'camber_stuck': {'t': -1.0}},
     r': faults.camber_stuck.t: must not be negative'),
    ('inconsistent', 'faults', {'motor_failures': [{'wheel': 'fl', 't': 1.0e5}]},
     r': faults.motor_failures\[0\].t: must be before the end'),
    ('wrong_value', 'name', 'another_name', r': name: must match the file name'),
]


def scenario_cases(root: Path, rng: np.random.Generator) -> list[Case]:
    """Malformed scenario files under ``root`` (one directory each: the name is the stem)."""
    bases = sorted(scenario_dir().glob('*.yaml'))
    cases = []

    def write(name: str, base: Path, content: bytes, expect: str) -> None:
        folder = root / f'scenario_{len(cases):03d}_{name}'
        folder.mkdir(parents=True)
        file = folder / base.name
        file.write_bytes(content)
        cases.append(Case('scenario', name, file, expect))

    for what, key, value, expect in SCENARIO_VALUES:
        base = bases[int(rng.integers(len(bases)))]
        data = yaml.safe_load(base.read_text())
        write(f'{what}_{key}', base, _dump(_set(data, key, value)).encode(), expect)
    for key in ('name', 'speed_kmh', 'mu', 'duration'):
        base = bases[int(rng.integers(len(bases)))]
        data = yaml.safe_load(base.read_text())
        write(f'missing_{key}', base, _dump(_delete(data, key)).encode(),
              rf': {key}: is required')
    base = bases[0]
    write('empty', base, b'', r': name: is required')
    write('not_a_mapping', base, b'- dlc_60_wet\n- dlc_140_dry\n', r': must hold a mapping')
    for _ in range(2):
        base = bases[int(rng.integers(len(bases)))]
        text = base.read_text()
        # A top-level key: value line of the shipped text (its comments kept).
        keys = [i for i, line in enumerate(text.splitlines())
                if re.match(r'^[a-z_]+: \S', line)][1:]
        for name, content, expect in _text_mutations(text, rng, keys[int(rng.integers(
                len(keys)))]):
            write(name, base, content, expect)
    return cases


# --- node parameter files ---------------------------------------------------------------------

PARAM_VALUES = {
    # node -> [(what, key, value, expect after '<file>: <node>.ros__parameters.')]
    'arc_tvc_plant': [
        ('out_of_range', 'plant_hz', 1.0e12, r'plant_hz: must be in \(0, 10000\] Hz'),
        ('out_of_range', 'duration', 1.0e12, r'duration: must be in'),
        ('out_of_range', 'mu', 7.0, r'mu: must be in'),
        ('wrong_type', 'x0', 'origin', r'x0: expected a number'),
        ('huge_int', 'speed', int(HUGE_INT), r'speed: expected a finite number'),
        ('out_of_range', 'fallback_hold', -1.0, r'fallback_hold: must not be negative'),
    ],
    'arc_tvc_mpc': [
        ('out_of_range', 'mpc_hz', 1.0e9, r'mpc_hz: must be in'),
        ('wrong_value', 'config', 'afs_everything', r'config: expected one of'),
        ('wrong_type', 'speed', [1.0], r'speed: expected a number'),
        ('out_of_range', 'sched_priority', 100, r'sched_priority: must be in \[0, 99\]'),
        ('wrong_value', 'faults', 'motor_failures: [{wheel: rx, t: 1.0}]',
         r'faults.motor_failures\[0\].wheel'),
    ],
    'arc_tvc_allocator': [
        ('out_of_range', 'allocator_hz', 1.0e9, r'allocator_hz: must be in'),
        ('wrong_type', 'torque_vectoring', 'yes', r'torque_vectoring: expected true or false'),
        ('wrong_value', 'wait_for', ['vehicle/state'], r'wait_for: expected "topic=node'),
        ('wrong_type', 'wait_for', 1.5, r'wait_for: expected a list'),
        ('out_of_range', 'stale_periods', 0.0, r'stale_periods: must be positive'),
        ('non_finite', 'deadline_factor', float('nan'), r'deadline_factor: expected a finite'),
    ],
    'arc_tvc_recorder': [
        ('out_of_range', 'chunk_size', 10, r'chunk_size: must be >= 1024'),
        ('out_of_range', 'flush_period', 0.0, r'flush_period: must be positive'),
        ('wrong_value', 'mode', 'sideways', r"mode: expected one of \['lockstep', 'realtime'\]"),
        ('wrong_value', 'executor', 'multi', r'executor: must be one of'),
    ],
}
COMMON_VALUES = [
    ('unknown_key', 'speeed', 3.0, r'speeed: unknown key'),
    ('wrong_type', 'mode', 3, r'mode: expected a string'),
]


def param_cases(root: Path, rng: np.random.Generator) -> list[Case]:
    """Malformed parameter files of the four node scripts, from the files run_sil writes."""
    scenario = load_scenario('dlc_60_wet')
    params = node_parameters(scenario, 'afs_tvc_ac', 'lockstep', root / 'no_bag')
    cases = []

    def write(node: str, name: str, content: bytes, expect: str) -> None:
        file = root / f'params_{len(cases):03d}_{node}_{name}.yaml'
        file.write_bytes(content)
        cases.append(Case('params', name, file, expect, node))

    for node, values in PARAM_VALUES.items():
        section = params[node]
        prefix = rf': {node}\.ros__parameters\.'
        for what, key, value, expect in values + COMMON_VALUES:
            data = {node: _set(section, f'ros__parameters.{key}', value)}
            write(node, f'{what}_{key}', _dump(data).encode(), prefix + expect)
        write(node, 'not_a_mapping', _dump({node: {'ros__parameters': [1, 2]}}).encode(),
              rf': {node}\.ros__parameters: expected a mapping')
        write(node, 'no_section', _dump({node + 'x': section}).encode(),
              rf': <file>: no section for node {node}')
        text = _dump({node: section}, flow=False)
        keys = [i for i, line in enumerate(text.splitlines())
                if re.match(r'^    [a-z_]+: ', line)][1:]
        for name, content, expect in _text_mutations(text, rng,
                                                     keys[int(rng.integers(len(keys)))]):
            write(node, name, content, expect)
    return cases


# --- tire files -------------------------------------------------------------------------------

TIRE_VALUES = [
    ('wrong_type', 'coefficients.PDX1', 'high', r': coefficients.PDX1: expected a number'),
    ('wrong_type', 'coefficients', 5, r': coefficients: expected a mapping'),
    ('wrong_type', 'source', 3, r': source: expected a string'),
    ('unknown_key', 'coefficients.PDX9', 1.0, r': coefficients.PDX9: unknown key'),
    ('out_of_range', 'scaling_front.LMUX', -1.0, r': scaling_front.LMUX: must be positive'),
    ('non_finite', 'coefficients.PKY1', float('inf'), r': coefficients.PKY1: expected a finite'),
    ('huge_int', 'coefficients.FNOMIN', int(HUGE_INT), r': coefficients.FNOMIN: expected a fin'),
]


def tire_cases(root: Path, rng: np.random.Generator) -> list[Case]:
    """Malformed tire files (the shipped MF 6.1 file broken)."""
    text = default_tire_file().read_text()
    data = yaml.safe_load(text)
    cases = []

    def write(name: str, content: bytes, expect: str) -> None:
        file = root / f'tire_{len(cases):03d}_{name}.yaml'
        file.write_bytes(content)
        cases.append(Case('tire', name, file, expect))

    for what, key, value, expect in TIRE_VALUES:
        write(f'{what}_{key}', _dump(_set(data, key, value)).encode(), expect)
    for key in ('coefficients.PDX1', 'coefficients.PCY1', 'scaling_rear'):
        write(f'missing_{key}', _dump(_delete(data, key)).encode(), rf': {key}: is required')
    write('not_a_mapping', b'[1, 2, 3]\n', r': must hold a mapping')
    keys = [i for i, line in enumerate(text.splitlines()) if re.match(r'^  [A-Z0-9_]+: ', line)]
    for name, content, expect in _text_mutations(text, rng, keys[int(rng.integers(1, len(keys)))]):
        write(name, content, expect)
    return cases


# --- path CSVs --------------------------------------------------------------------------------

def path_cases(root: Path, rng: np.random.Generator) -> list[Case]:
    """Malformed reference path CSVs (x, y[, v])."""
    x = np.arange(-50.0, 300.0, 0.5)
    y = 0.5 * np.sin(x / 30.0)

    def table(xs, ys, vs=None, header='x,y') -> str:
        rows = [header] + [f'{a:.3f},{b:.3f}' + (f',{c:.3f}' if vs is not None else '')
                           for a, b, c in zip(xs, ys, vs if vs is not None else xs)]
        return '\n'.join(rows) + '\n'

    k = int(rng.integers(10, len(x) - 10))   # a row to break (line k + 2 of the file)
    cases = []

    def write(name: str, content: str | bytes, expect: str) -> None:
        file = root / f'path_{len(cases):03d}_{name}.csv'
        file.write_bytes(content if isinstance(content, bytes) else content.encode())
        cases.append(Case('path', name, file, expect))

    good = table(x, y).splitlines()
    line = k + 2

    def with_row(row: str) -> str:
        return '\n'.join(good[:k + 1] + [row] + good[k + 2:]) + '\n'

    write('no_header', '\n'.join(good[1:]) + '\n', r':1: .*expected a header row')
    write('wrong_columns', table(x, y, header='x,z'), r':1: .*expected a header row')
    write('empty', '', r':1: .*expected a header row')
    write('header_only', 'x,y\n', r': .*points, need at least 2')
    write('one_point', 'x,y\n1.0,2.0\n', r': .*1 points, need at least 2')
    write('not_a_number', with_row(f'{x[k]:.3f},north'), rf':{line}: .*y: expected a number')
    write('nan', with_row(f'nan,{y[k]:.3f}'), rf':{line}: .*x, y: not finite')
    write('inf', with_row(f'{x[k]:.3f},inf'), rf':{line}: .*x, y: not finite')
    write('huge', with_row(f'{x[k]:.3f},1e300'), rf':{line}: .*beyond the 1e\+06 m')
    write('duplicate_point', with_row(good[k]), rf':{line}: .*within 0.001 m of the point')
    write('turns_back', with_row(f'{x[k] - 10.0:.3f},{y[k]:.3f}'), r':\d+: .*turns back')
    write('short_row', with_row(f'{x[k]:.3f}'), rf':{line}: .*1 columns, the header has 2')
    write('negative_speed', table(x, y, np.full(x.shape, -3.0), 'x,y,v'),
          r':2: .*v: -3 m/s outside')
    write('huge_speed', table(x, y, np.full(x.shape, 1.0e6), 'x,y,v'),
          r':2: .*v: 1e\+06 m/s outside')
    text = table(x, y).encode()
    write('invalid_utf8', text[:40] + b'\xff' + text[40:], r':\d+: .*not UTF-8')
    write('binary_garbage', rng.bytes(300), r'(:\d+)?: ')
    write('nul_bytes', b'x,y\n0,0\n1\x00,1\n', r': .*not a CSV file|:\d+: ')
    return cases


def all_cases(root: Path, seed: int = SEED) -> list[Case]:
    """Every case, written under ``root`` (created)."""
    rng = np.random.default_rng(seed)
    out = []
    for kind, make in (('scenario', scenario_cases), ('params', param_cases),
                       ('tire', tire_cases), ('path', path_cases)):
        folder = root / kind
        folder.mkdir(parents=True)
        out += make(folder, rng)
    return out
