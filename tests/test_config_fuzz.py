"""Malformed configuration files never start anything: one line naming the file and the key.

The files are generated from the shipped ones (tests/config_fuzz.py, seeded): scenarios, the
parameter files of the four node scripts, tire files and path CSVs, each broken one way. Every
one goes through the loader the commands use, in process; a subset of every kind (at least 50
files) goes through the public commands as a user runs them: exit 2, exactly one line on
stderr naming the file and the key (or line:column), nothing on stdout for a node (it never
started) and nothing written (no run directory, no bag, no ROS log).
"""

import importlib.machinery
import importlib.util
import os
import re
import subprocess
import sys
from collections import Counter
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest
from config_fuzz import Case, all_cases

from arc_tvc_core.config import ConfigError
from arc_tvc_core.path import read_path_csv
from arc_tvc_ros.params import check_params_file
from arc_tvc_sim.core.harness import check_scenario
from arc_tvc_sim.core.scenario import load_scenario
from arc_tvc_sim.recorder import RecorderParams

pytestmark = pytest.mark.ros

ROOT = Path(__file__).resolve().parents[1]
SCRIPTS = {'arc_tvc_plant': 'run_plant', 'arc_tvc_mpc': 'run_mpc',
           'arc_tvc_allocator': 'run_allocator', 'arc_tvc_recorder': 'record'}
PER_KIND = {'scenario': 24, 'params': 20, 'tire': 8, 'path': 8}
"""Files of each kind that go through the commands (the rest in process only)."""


def _script(name: str):
    """A node script as a module (its parameter class and the files it loads)."""
    if str(ROOT / 'scripts') not in sys.path:
        sys.path.append(str(ROOT / 'scripts'))   # its _paths
    loader = importlib.machinery.SourceFileLoader(name, str(ROOT / 'scripts' / name))
    spec = importlib.util.spec_from_loader(name, loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module


@pytest.fixture(scope='module')
def cases(tmp_path_factory) -> list[Case]:
    return all_cases(tmp_path_factory.mktemp('fuzz'))


def _node_check(node: str):
    """(parameter class, file loaders, overrides) the script of ``node`` checks with."""
    if node == 'arc_tvc_recorder':
        return RecorderParams, None, {'bag': '/nonexistent/bag'}
    module = _script(SCRIPTS[node])
    cls = next(getattr(module, n) for n in dir(module) if n.endswith('NodeParams'))
    return cls, module.FILES, None


def load_in_process(case: Case, params_file: Path) -> None:
    """What the command does with the file before anything runs."""
    if case.kind == 'scenario':
        check_scenario(load_scenario(case.file))
    elif case.kind == 'params':
        cls, files, overrides = _node_check(case.node)
        check_params_file(case.file, case.node, cls, overrides, files)
    elif case.kind == 'tire':
        cls, files, _ = _node_check('arc_tvc_plant')
        check_params_file(params_file, 'arc_tvc_plant', cls, None, files)
    else:
        read_path_csv(case.file, 10.0)


def misnamed(case: Case, line: str) -> str:
    """'' if ``line`` is one line naming the file and what ``case`` expects, else why not."""
    if '\n' in line.strip():
        return f'{case.kind}/{case.name}: more than one line: {line!r}'
    if not re.search(re.escape(str(case.file)) + case.expect, line):
        return f'{case.kind}/{case.name}: {line!r} does not match {case.expect!r}'
    return ''


def tire_params(case: Case) -> Path:
    """The plant's parameters file that names the tire file of ``case``."""
    file = case.file.with_suffix('.params.yaml')
    file.write_text(f'arc_tvc_plant:\n  ros__parameters:\n    tire_file: {case.file}\n')
    return file


def test_every_malformed_file_is_one_error_line_naming_the_file_and_the_key(cases):
    counts = Counter(c.kind for c in cases)
    print(f'{len(cases)} malformed files: {dict(counts)}')
    assert len(cases) >= 150 and set(counts) == set(PER_KIND)
    wrong = []
    for case in cases:
        params = tire_params(case) if case.kind == 'tire' else case.file
        try:
            load_in_process(case, params)
            wrong.append(f'{case.kind}/{case.name}: accepted')
        except ConfigError as exc:
            wrong.append(misnamed(case, str(exc)))
    wrong = [w for w in wrong if w]
    assert not wrong, '\n'.join(wrong)


def _command(case: Case, i: int, tmp: Path) -> tuple[list[str], list[Path]]:
    """The command a user runs with the file, and what it must not create."""
    out = tmp / f'out_{i}'
    if case.kind == 'scenario':
        script = ('run_sil', 'simulate', 'compare')[i % 3]
        return [script, '--scenario', str(case.file), '--out', str(out)], [out]
    if case.kind == 'params' or case.kind == 'tire':
        node = case.node or 'arc_tvc_plant'
        params = tire_params(case) if case.kind == 'tire' else case.file
        first = [str(out / 'bag')] if node == 'arc_tvc_recorder' else []
        return [SCRIPTS[node], *first, '--params', str(params)], [out]
    if i % 2:
        params = case.file.with_suffix('.params.yaml')
        params.write_text(f'arc_tvc_mpc:\n  ros__parameters:\n    path: {case.file}\n')
        return ['run_mpc', '--params', str(params)], [out]
    scenario = case.file.parent / f'poly_{i}' / f'poly_{i}.yaml'
    scenario.parent.mkdir(exist_ok=True)
    scenario.write_text(f'name: poly_{i}\nspeed_kmh: 60.0\nmu: 0.8\nduration: 5.0\n'
                        f'path: {{type: polyline, file: {case.file}}}\n')
    return ['simulate', '--scenario', str(scenario), '--out', str(out)], [out]


def chosen(cases: list[Case]) -> list[Case]:
    """The cases of each kind that go through the commands: every kind of breakage first."""
    out = []
    for kind, n in PER_KIND.items():
        of_kind = [c for c in cases if c.kind == kind]
        first = {}
        for c in of_kind:
            first.setdefault((c.name.split('_')[0], c.node), c)
        # Round robin over the nodes, each kind of breakage first.
        ordered = sorted(first.values(), key=lambda c: list(first.values()).index(c)
                         % max(1, len(SCRIPTS)) if kind == 'params' else 0)
        picked = ordered[:n]
        picked += [c for c in of_kind if c not in picked][:n - len(picked)]
        out += picked
    return out


def test_malformed_files_stop_the_public_commands_with_exit_2_and_write_nothing(
        cases, tmp_path):
    runs = chosen(cases)
    assert len(runs) >= 50
    logs = tmp_path / 'ros_log'
    env = {**os.environ, 'ROS_LOG_DIR': str(logs)}

    def run(item):
        i, case = item
        cmd, outputs = _command(case, i, tmp_path)
        proc = subprocess.run([sys.executable, str(ROOT / 'scripts' / cmd[0]), *cmd[1:]],
                              capture_output=True, text=True, timeout=120, env=env,
                              cwd=tmp_path)
        return case, cmd, outputs, proc

    # Two at a time: each is a short process, mostly Python's start-up.
    with ThreadPoolExecutor(2) as pool:
        results = list(pool.map(run, enumerate(runs)))
    wrong = []
    for case, cmd, outputs, proc in results:
        what = f'{case.kind}/{case.name} through {cmd[0]}'
        lines = proc.stderr.strip().splitlines()
        if proc.returncode != 2:
            wrong.append(f'{what}: exit {proc.returncode}: {proc.stderr[-500:]}')
        elif len(lines) != 1 or not lines[0].startswith(f'{cmd[0]}: '):
            wrong.append(f'{what}: {proc.stderr[-500:]!r}')
        elif misnamed(case, lines[0]):
            wrong.append(f'{what}: {misnamed(case, lines[0])}')
        elif cmd[0] in SCRIPTS.values() and proc.stdout:
            wrong.append(f'{what}: the node started: {proc.stdout[-200:]}')
        elif any(path.exists() for path in outputs):
            wrong.append(f'{what}: wrote {[p for p in outputs if p.exists()]}')
    print(f'{len(results)} malformed files through the commands '
          f'({dict(Counter(c[1][0] for c in results))}): {len(results) - len(wrong)} behaved')
    assert not wrong, '\n'.join(wrong)
    assert not logs.exists() or not any(logs.iterdir())
