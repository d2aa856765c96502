"""scripts/bench --quick produces every figure, all finite (values are for the benchmark)."""

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _numbers(value, path=''):
    if isinstance(value, dict):
        for k, v in value.items():
            yield from _numbers(v, f'{path}.{k}')
    elif isinstance(value, (int, float)) and not isinstance(value, bool):
        yield path, value


@pytest.mark.ros
def test_quick_benchmark_produces_every_figure_finite(tmp_path):
    out = tmp_path / 'bench.json'
    proc = subprocess.run([sys.executable, str(ROOT / 'scripts' / 'bench'), '--quick',
                           '--out', str(out)], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    data = json.loads(out.read_text())
    assert {'machine', 'mpc', 'closed_loop_steps', 'allocator', 'plant', 'closed_loop',
            'graph', 'realtime'} <= set(data)
    assert {f'{c}@daqp' for c in ('afs', 'afs_ac', 'afs_tvc', 'afs_tvc_ac')} | {
        'afs_tvc_ac@osqp'} <= set(data['closed_loop_steps'])
    assert data['realtime']['stalls']['scheduler'] in ('fifo', 'default')
    assert set(data['realtime']['cpu_pct']) == {'arc_tvc_plant', 'arc_tvc_mpc',
                                                'arc_tvc_allocator', 'arc_tvc_recorder'}
    assert data['realtime']['latency_ms']['n'] > 0
    rt = data['realtime']
    assert 0.0 < rt['deadline_misses_window_s'] <= rt['duration_s']
    assert all(rt['deadline_misses_with_stop'][k] >= v for k, v in rt['deadline_misses'].items())
    assert set(data['mpc']) == {f'{c}@{f}x' for c in ('afs', 'afs_ac', 'afs_tvc', 'afs_tvc_ac')
                                for f in (1, 2)}
    assert {'1', '2', '3', 'all'} <= set(data['allocator']['tuned'])
    for key in ('recording', 'no_recording'):
        assert data['graph'][key]['real_time_factor'] > 0.0
        assert data['graph'][key]['startup_s'] > 0.0
    # The physical references beside the figures: a hop's floor, the bare QP inside the step.
    floor = data['graph']['floor']
    assert 0.0 < floor['round_trip_p50_ms'] <= floor['round_trip_p99_ms']
    full = data['closed_loop_steps']['afs_tvc_ac@daqp']
    assert 0.0 < full['mpc_qp']['p50_ms'] < full['mpc']['p50_ms']
    figures = dict(_numbers({k: v for k, v in data.items() if k != 'machine'}))
    assert len(figures) > 100
    assert all(math.isfinite(v) for v in figures.values()), [
        k for k, v in figures.items() if not math.isfinite(v)]
