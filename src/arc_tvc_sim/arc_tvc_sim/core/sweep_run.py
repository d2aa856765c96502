"""Running a sweep: the backends (process pool, Ray), the phases, resume, interruption.

Both backends execute :func:`arc_tvc_sim.core.sweep.run_case` on :class:`~.sweep.Case` objects
and hand back its result dict unchanged, so a sweep's results are the same on either (every
column of the results table but :data:`~.sweep.TIMING_COLUMNS`).

- :class:`PoolBackend` (default): loky's process pool over N workers (joblib's, installed with
  the stack). A case that raises is a ``crashed`` result from inside the worker; a worker that
  dies (a segfault, the OOM killer) takes the cases in flight with it: those are run again one at
  a time, and the one that kills its worker alone is recorded as crashed.
- :class:`RayBackend` (``--ray``): Ray core tasks; the project is shipped to the workers with
  ``runtime_env`` (``working_dir``: the source tree, ``py_modules``: the packages). Without an
  address it starts a local instance (``address='local'``: a stale cluster file of a killed
  head is not followed); ``auto`` or ``HOST:PORT`` joins a cluster started with
  ``ray start --head``. Ray is an optional extra (``ARC_WITH=ray``, docs/envelope.md).

:func:`run_sweep` runs the phases (the grid, or the envelope's coarse grid, downward extension
and bisection rounds), writes each finished case to ``OUT/cases/<case_id>/`` as it arrives and
skips the cases already there (``--resume``). Ctrl-C or SIGTERM stops the workers; what
finished is kept.
"""

from __future__ import annotations

import collections
import json
import math
import os
import signal
import sys
import time
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import FIRST_COMPLETED, wait
from dataclasses import dataclass
from pathlib import Path
from typing import TextIO

from arc_tvc_sim.core.sweep import Case, Sweep, next_speeds, outcomes_of, result_row, run_case

ROOT = Path(__file__).resolve().parents[4]
PACKAGES = ('arc_tvc_core', 'arc_tvc_ros', 'arc_tvc_plant', 'arc_tvc_mpc', 'arc_tvc_allocator',
            'arc_tvc_sim')
RAY_EXCLUDES = ['/build/', '/install/', '/log/', '/ros_ws/', '/runs/', '/docs/figures/']
"""Not shipped to Ray workers: build trees, outputs, figures (the packages travel as
py_modules)."""


def worker_init() -> None:
    """Pool workers leave Ctrl-C to the driver, which stops them."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def crashed(case: Case, message: str) -> dict:
    """The result of a case whose worker died (no traceback of its own)."""
    return {'case_id': case.case_id, 'status': 'crashed', 'kpis': None, 'traceback': message,
            'wall_time_s': float('nan'), 'cpu_time_s': float('nan'),
            'worker': {'host': '', 'pid': -1, 'rss_mb': float('nan'),
                       'peak_rss_mb': float('nan')}}


class PoolBackend:
    """A loky process pool of ``workers`` processes."""

    name = 'process pool'

    def __init__(self, workers: int | None = None) -> None:
        self.workers = workers or os.cpu_count() or 1
        self._executor = None

    def _pool(self):
        from joblib.externals.loky.process_executor import ProcessPoolExecutor

        if self._executor is None:
            self._executor = ProcessPoolExecutor(max_workers=self.workers,
                                                 initializer=worker_init)
        return self._executor

    def run(self, cases: Iterable[Case]) -> Iterator[tuple[Case, dict]]:
        """Run ``cases``; yield (case, result) as each finishes."""
        from joblib.externals.loky.process_executor import TerminatedWorkerError

        pending = collections.deque(cases)
        suspects: collections.deque[Case] = collections.deque()
        inflight: dict = {}
        while pending or suspects or inflight:
            if suspects:
                if not inflight:
                    case = suspects.popleft()
                    inflight[self._pool().submit(run_case, case)] = (case, True)
            else:
                while pending and len(inflight) < 2 * self.workers:
                    case = pending.popleft()
                    inflight[self._pool().submit(run_case, case)] = (case, False)
            done, _ = wait(list(inflight), return_when=FIRST_COMPLETED)
            for future in done:
                case, alone = inflight.pop(future)
                try:
                    yield case, future.result()
                except TerminatedWorkerError as exc:
                    self._executor = None   # broken: the next submit starts a new pool
                    if alone:
                        yield case, crashed(case, f'the worker process died: {exc}')
                    else:
                        suspects.append(case)

    def close(self) -> None:
        """Stop the workers at once (whatever they run is lost)."""
        if self._executor is not None:
            self._executor.shutdown(wait=False, kill_workers=True)
            self._executor = None


def ray_runtime_env(root: Path = ROOT) -> dict:
    """The ``runtime_env`` that ships this source tree and its packages to Ray workers."""
    return {'working_dir': str(root), 'excludes': RAY_EXCLUDES,
            'py_modules': [str(root / 'src' / p / p) for p in PACKAGES],
            'env_vars': {'OPENBLAS_NUM_THREADS': '1', 'OMP_NUM_THREADS': '1'}}


class RayBackend:
    """Ray core tasks on a local instance or a cluster.

    Parameters
    ----------
    address : str, optional
        None or ``'local'``: start a local instance with ``workers`` CPUs; ``'auto'`` or
        ``HOST:PORT``: join a running cluster (its CPUs are the workers).
    workers : int, optional
        CPUs of a local instance (default: all cores).
    """

    name = 'Ray'

    def __init__(self, address: str | None = None, workers: int | None = None) -> None:
        import logging

        try:
            import ray
        except ImportError:
            raise RuntimeError('Ray is not installed: ARC_WITH=ray scripts/sweep ... installs '
                               'the pinned extra (requirements/extras/ray.txt)') from None
        self._ray = ray
        handler = signal.getsignal(signal.SIGTERM)
        kwargs = {'runtime_env': ray_runtime_env(), 'include_dashboard': False,
                  'logging_level': logging.WARNING, 'log_to_driver': False}
        if address in (None, 'local'):
            ray.init(address='local', num_cpus=workers or os.cpu_count() or 1, **kwargs)
        else:
            ray.init(address=address, **kwargs)
        # ray.init replaces the driver's SIGTERM handler; the sweep keeps its own.
        signal.signal(signal.SIGTERM, handler)
        self.address = address or 'local'
        self.workers = max(1, int(ray.cluster_resources().get('CPU', 1)))
        self._task = ray.remote(num_cpus=1, max_retries=0)(run_case)
        self._inflight: dict = {}

    def run(self, cases: Iterable[Case]) -> Iterator[tuple[Case, dict]]:
        """Run ``cases``; yield (case, result) as each finishes."""
        ray = self._ray
        pending = collections.deque(cases)
        inflight = self._inflight
        while pending or inflight:
            while pending and len(inflight) < 2 * self.workers:
                case = pending.popleft()
                inflight[self._task.remote(case)] = case
            done, _ = ray.wait(list(inflight), num_returns=1)
            for ref in done:
                case = inflight.pop(ref)
                try:
                    yield case, ray.get(ref)
                except (ray.exceptions.RayTaskError, ray.exceptions.WorkerCrashedError,
                        ray.exceptions.NodeDiedError) as exc:
                    yield case, crashed(case, f'the Ray task failed: {exc}')

    def close(self) -> None:
        """Cancel what runs and disconnect (a local instance is stopped)."""
        for ref in list(self._inflight):
            self._ray.cancel(ref, force=True)
        self._inflight.clear()
        self._ray.shutdown()


# -- progress ------------------------------------------------------------------------------------

class Progress:
    """A progress bar with rate and ETA on a terminal, a line every 10 % (or 30 s) elsewhere."""

    def __init__(self, stream: TextIO = sys.stderr, width: int = 30) -> None:
        self.stream = stream
        self.width = width
        self.tty = stream.isatty()

    def start(self, label: str, total: int, workers: int) -> None:
        self.label, self.total, self.workers = label, total, workers
        self.done = self.crashed = 0
        self.t0 = self._last = time.monotonic()
        self._shown = -1

    def update(self, crashed: bool) -> None:
        self.done += 1
        self.crashed += crashed
        now = time.monotonic()
        decile = 10 * self.done // max(1, self.total)
        if self.tty and (now - self._last >= 0.2 or self.done == self.total):
            self.stream.write('\r' + self.line(now))
            self._last = now
        elif not self.tty and (decile > self._shown or now - self._last >= 30.0):
            self.stream.write(self.line(now) + '\n')
            self._shown, self._last = decile, now
        self.stream.flush()

    def line(self, now: float) -> str:
        elapsed = now - self.t0
        rate = self.done / elapsed if elapsed > 0 else float('nan')
        left = (self.total - self.done) / rate if rate > 0 else float('nan')
        filled = int(self.width * self.done / max(1, self.total))
        bar = '#' * filled + '.' * (self.width - filled)
        crashed = f', {self.crashed} crashed' if self.crashed else ''
        return (f'{self.label:<8} [{bar}] {self.done}/{self.total} {rate:5.2f} cases/s '
                f'ETA {_clock(left)}{crashed}')

    def finish(self) -> None:
        if self.tty:
            self.stream.write('\n')
            self.stream.flush()


def _clock(seconds: float) -> str:
    if not math.isfinite(seconds):
        return '--:--'
    m, s = divmod(int(round(seconds)), 60)
    return f'{m // 60}:{m % 60:02d}:{s:02d}' if m >= 60 else f'{m}:{s:02d}'


# -- the driver --------------------------------------------------------------------------------

class TerminatedError(Exception):
    """SIGTERM during a sweep (Ctrl-C is KeyboardInterrupt)."""


@dataclass
class SweepRun:
    """What :func:`run_sweep` did: every case, its row, the counts and the wall time."""

    cases: dict[str, Case]
    rows: dict[str, dict]
    ran: int
    reused: int
    wall_time_s: float
    interrupted: str = ''        # '', 'SIGINT' or 'SIGTERM'
    backend: str = ''
    workers: int = 0
    phases: list[dict] | None = None


def _write_json(path: Path, data) -> None:
    tmp = path.with_name(path.name + '.tmp')
    tmp.write_text(json.dumps(data, indent=2, default=_jsonable) + '\n')
    os.replace(tmp, path)


def _jsonable(value):
    if hasattr(value, 'item'):
        return value.item()
    if isinstance(value, (set, tuple)):
        return list(value)
    return str(value)


def save_case(case_dir: Path, case: Case, result: dict) -> None:
    """``case.json``, ``kpis.json`` (completed) or ``traceback.txt`` (crashed), ``result.json``.

    ``result.json`` is written last and atomically: a case directory without it is not
    finished (an interrupted write) and is run again on resume.
    """
    case_dir.mkdir(parents=True, exist_ok=True)
    _write_json(case_dir / 'case.json', {'case_id': case.case_id, 'config': case.config,
                                         'sample': case.sample, 'phase': case.phase,
                                         'params': case.params})
    if result['kpis'] is not None:
        _write_json(case_dir / 'kpis.json', result['kpis'])
    if result['traceback']:
        (case_dir / 'traceback.txt').write_text(result['traceback'])
    _write_json(case_dir / 'result.json', result)


def load_result(case_dir: Path) -> dict | None:
    """A finished case's result, or None."""
    try:
        return json.loads((case_dir / 'result.json').read_text())
    except (OSError, json.JSONDecodeError):
        return None


def run_sweep(sweep: Sweep, out: Path, make_backend: Callable[[], object], *,
              progress: Progress | None = None, log: Callable[[str], None] = print) -> SweepRun:
    """Run every phase of ``sweep`` into ``out``; cases already in ``out/cases`` are reused.

    ``make_backend()`` is called once, when the first case must run (a sweep resumed to its
    end starts no workers). Returns on completion or interruption (Ctrl-C, SIGTERM: the
    workers are stopped, finished cases kept, ``interrupted`` set).
    """
    progress = progress or Progress()
    cases_dir = out / 'cases'
    cases_dir.mkdir(parents=True, exist_ok=True)
    cases: dict[str, Case] = {}
    rows: dict[str, dict] = {}
    points: dict[tuple, Case] = {}
    backend = None
    ran = reused = 0
    phases = []
    start = time.perf_counter()
    criteria = sweep.spec.criteria
    previous = signal.signal(signal.SIGTERM, _raise_stop)
    interrupted = ''
    try:
        batch = sweep.first_cases()
        phase = batch[0].phase
        round_ = 0
        while batch:
            todo = []
            for case in batch:
                if case.case_id in cases:
                    continue
                cases[case.case_id] = case
                points.setdefault(case.group, case)
                stored = load_result(cases_dir / case.case_id)
                if stored is not None:
                    rows[case.case_id] = result_row(case, stored, criteria)
                    reused += 1
                else:
                    todo.append(case)
            t_phase = time.perf_counter()
            if todo:
                if backend is None:
                    backend = make_backend()
                    log(f'{backend.name}: {backend.workers} workers')
                label = phase if phase != 'bisect' else f'bisect{round_}'
                progress.start(label, len(todo), backend.workers)
                for case, result in backend.run(todo):
                    save_case(cases_dir / case.case_id, case, result)
                    rows[case.case_id] = result_row(case, result, criteria)
                    ran += 1
                    progress.update(result['status'] == 'crashed')
                progress.finish()
            phases.append({'phase': phase, 'round': round_, 'cases': len(batch),
                           'ran': len(todo), 'wall_time_s': time.perf_counter() - t_phase})
            env = sweep.spec.envelope
            if env is None:
                break
            phase, wanted = next_speeds(env, outcomes_of(cases.values(), rows),
                                        sweep.spec.configs)
            round_ = round_ + 1 if phase == 'bisect' else 0
            batch = [sweep.make_case(points[g].config, points[g].point, points[g].sample,
                                     phase, v) for g, vs in wanted.items() for v in vs]
    except KeyboardInterrupt:
        interrupted = 'SIGINT'
    except TerminatedError:
        interrupted = 'SIGTERM'
    finally:
        signal.signal(signal.SIGTERM, previous)
        if backend is not None:
            if interrupted:
                progress.finish()
            backend.close()
    return SweepRun(cases, rows, ran, reused, time.perf_counter() - start, interrupted,
                    getattr(backend, 'name', ''), getattr(backend, 'workers', 0), phases)


def _raise_stop(signum, frame) -> None:
    raise TerminatedError()
