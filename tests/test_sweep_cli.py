"""scripts/sweep end to end: spec errors, a crashing case, Ctrl-C and resume, pool against Ray.

Tiny sweeps (a handful of short cases at 140-160 km/h, 0.3-0.5 s each) on the shared 2-core
machine; the figures of the sweep are benchmarked by scripts/bench_sweep, not here.
"""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from arc_tvc_sim.core.sweep import TIMING_COLUMNS, load_spec
from arc_tvc_sim.core.sweep_report import read_results
from arc_tvc_sim.core.sweep_run import PoolBackend, Progress, run_sweep

ROOT = Path(__file__).resolve().parents[1]
SWEEP = ROOT / 'scripts' / 'sweep'

TINY = """\
name: tiny
base: dlc_140_dry
configs: [afs, afs_tvc_ac]
grid:
  mu: [0.85]
  speed_kmh: [140.0, 150.0, 160.0]
"""


def sweep(*args, timeout=600, **kwargs) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(SWEEP), *map(str, args)], capture_output=True,
                          text=True, timeout=timeout, **kwargs)


def same_results(a: Path, b: Path) -> None:
    """Every column but the timing ones equal, case by case."""
    ra = {r['case_id']: r for r in read_results(a / 'results.csv')}
    rb = {r['case_id']: r for r in read_results(b / 'results.csv')}
    assert ra.keys() == rb.keys()
    for case_id, row in ra.items():
        differ = {c for c in row if c not in TIMING_COLUMNS and row[c] != rb[case_id][c]}
        assert not differ, (case_id, {c: (row[c], rb[case_id][c]) for c in differ})


def test_a_malformed_spec_exits_2_with_one_line_and_runs_nothing(tmp_path):
    spec = tmp_path / 'bad.yaml'
    spec.write_text('name: bad\nbase: dlc_140_dry\ngrid: {mu: [0.5, 9.0]}\n')
    out = tmp_path / 'out'
    proc = sweep(spec, '--out', out, timeout=120)
    assert proc.returncode == 2
    assert proc.stderr.count('\n') == 1, proc.stderr
    assert f'{spec}: grid.mu: ' in proc.stderr and 'must be in' in proc.stderr
    assert not out.exists()


def test_a_crashing_case_is_recorded_with_its_traceback_and_the_sweep_goes_on(tmp_path):
    track = tmp_path / 'track.csv'
    track.write_text('x,y\n' + ''.join(f'{x:g},0.0\n' for x in np.arange(0.0, 301.0)))
    gone = tmp_path / 'gone.csv'
    gone.write_text(track.read_text())
    scenario = tmp_path / 'straight.yaml'
    scenario.write_text(f'name: straight\nspeed_kmh: 100.0\nmu: 0.8\nduration: 1.0\n'
                        f'path: {{type: polyline, file: {track}}}\n')
    spec = tmp_path / 'crash.yaml'
    spec.write_text(f'name: crash\nbase: {scenario}\nconfigs: [afs]\n'
                    f'grid: {{path.file: [{track}, {gone}]}}\n')
    loaded = load_spec(spec)
    gone.unlink()   # the spec was checked; a worker finds the file gone (e.g. another node)
    out = tmp_path / 'out'
    run = run_sweep(loaded, out, lambda: PoolBackend(1), log=lambda _: None,
                    progress=Progress(open(os.devnull, 'w')))
    status = {r['status'] for r in run.rows.values()}
    assert status == {'completed', 'crashed'} and run.ran == 2
    bad = next(r for r in run.rows.values() if r['status'] == 'crashed')
    assert bad['reason'] == 'crashed' and not bad['stable'] and not bad['course_passed']
    trace = (out / 'cases' / bad['case_id'] / 'traceback.txt').read_text()
    assert 'gone.csv' in trace and 'Traceback' in trace
    good = next(r for r in run.rows.values() if r['status'] == 'completed')
    kpis = json.loads((out / 'cases' / good['case_id'] / 'kpis.json').read_text())
    assert kpis['cones_hit'] is None and kpis['finite']   # a polyline has no ISO course


def wait_for_results(out: Path, n: int, proc: subprocess.Popen, timeout: float) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if len(list(out.glob('cases/*/result.json'))) >= n:
            return
        assert proc.poll() is None, proc.communicate()
        time.sleep(0.1)
    raise AssertionError(f'no {n} finished cases in {timeout} s')


def pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    return True


def ray_required() -> None:
    """scripts/test installs Ray (ARC_WITH=ray): there it must be importable."""
    if 'ray' in os.environ.get('ARC_WITH', '').split(','):
        import ray  # noqa: F401
    else:
        pytest.importorskip('ray', reason='the optional extra Ray (ARC_WITH=ray scripts/test)')


@pytest.mark.slow
def test_ctrl_c_keeps_what_finished_resume_completes_it_and_ray_gives_the_same(tmp_path):
    spec = tmp_path / 'tiny.yaml'
    spec.write_text(TINY)
    pool = tmp_path / 'pool'
    proc = subprocess.Popen([sys.executable, str(SWEEP), str(spec), '--out', str(pool),
                             '--workers', '1'], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True)
    wait_for_results(pool, 1, proc, timeout=300)
    proc.send_signal(signal.SIGINT)
    stdout, stderr = proc.communicate(timeout=120)
    assert proc.returncode == 130, stdout + stderr
    assert '--resume' in stderr
    status = json.loads((pool / 'status.json').read_text())
    assert status['state'] == 'interrupted' and status['signal'] == 'SIGINT'
    finished = read_results(pool / 'results.csv')
    assert 1 <= len(finished) < 6
    # The workers were stopped with the driver.
    assert not any(pid_alive(int(r['worker_pid'])) for r in finished)

    proc = sweep(spec, '--out', pool, '--resume', '--workers', '2')
    assert proc.returncode == 0, proc.stdout + proc.stderr
    status = json.loads((pool / 'status.json').read_text())
    assert status['state'] == 'completed' and status['cases'] == 6
    assert status['reused'] == len(finished) and status['ran'] == 6 - len(finished)
    rows = read_results(pool / 'results.csv')
    assert len(rows) == 6 and all(r['status'] == 'completed' for r in rows)
    assert all((pool / 'cases' / r['case_id'] / 'kpis.json').is_file() for r in rows)
    assert (pool / 'report.md').read_text().startswith('# Sweep `tiny`')
    assert (pool / 'figures' / 'pass_map.png').stat().st_size > 0

    # A finished sweep resumed runs nothing (and starts no workers).
    proc = sweep(spec, '--out', pool, '--resume')
    assert proc.returncode == 0 and '0 run, 6 reused' in proc.stdout, proc.stdout

    ray_required()
    on_ray = tmp_path / 'ray'
    proc = sweep(spec, '--out', on_ray, '--ray', '--workers', '2')
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert json.loads((on_ray / 'status.json').read_text())['backend'] == 'Ray'
    same_results(pool, on_ray)
    hosts = {r['worker_pid'] for r in read_results(on_ray / 'results.csv')}
    assert not hosts & {r['worker_pid'] for r in rows}   # other processes: Ray's workers
