"""Numba kernels compiled ahead of time, so that a node process runs them without numba.

Importing numba and loading a kernel module's cached machine code takes about 1 s and 125 MB
per process (numba, llvmlite and the LLVM JIT); a node only needs the machine code. A kernel
module marks its functions with ``@kernel()`` (``@kernel(inline='always')`` for helpers) and
names the ones Python calls, with their numba signatures, in ``AOT_SIGNATURES``.
``arc_tvc_tools.aot_build`` compiles those into an extension module beside it (``numba.pycc``,
for this machine's CPU) with a stamp of the module's source and the numba version;
``scripts/_setup.sh`` runs it. While the extension is built from the module's current source,
``@kernel()`` returns its compiled functions and numba is not imported; otherwise (not built,
stale, or ``ARC_NUMBA_JIT=1``) it is the module's numba JIT as before. Both are the same LLVM
code of the same source: the results are bit for bit the same (tests/test_aot.py). This module
itself never imports numba.

Numba code that calls a kernel (a jitted caller elsewhere) needs numba's dispatcher, not the
compiled function: :func:`jit_twin` gives the module as numba compiles it.
"""

from __future__ import annotations

import hashlib
import importlib
import importlib.util
import json
import os
import sys
from collections.abc import Callable
from pathlib import Path
from types import ModuleType

FORCE_JIT = 'ARC_NUMBA_JIT'
"""Environment variable: ``1`` makes every kernel module use numba's JIT (the build does)."""

_TWINS: dict[str, ModuleType] = {}


def stamp_path(source: Path) -> tuple[str, Path]:
    """The extension's module name and its stamp file, beside ``source``."""
    name = f'_{source.stem}_aot'
    return name, source.with_name(f'{name}.json')


def stamp(source: Path) -> dict:
    """What a build of ``source`` must match: its SHA-256, numba's and Python's versions."""
    from importlib import metadata

    try:
        numba_version = metadata.version('numba')
    except metadata.PackageNotFoundError:
        numba_version = ''
    return {'sha256': hashlib.sha256(source.read_bytes()).hexdigest(), 'numba': numba_version,
            'python': sys.version.split()[0]}


def compiled(source: str | Path) -> ModuleType | None:
    """The extension built from ``source`` as it is now, or None (not built, stale, forced JIT).

    The check reads the stamp and hashes the source (tens of microseconds); the numba version
    is read from the installed package's metadata, without importing numba.
    """
    source = Path(source)
    if os.environ.get(FORCE_JIT) == '1':
        return None
    name, stamp_file = stamp_path(source)
    try:
        built = json.loads(stamp_file.read_text())
    except (OSError, ValueError):
        return None
    if {k: built.get(k) for k in ('sha256', 'numba', 'python')} != stamp(source):
        return None
    package = source.parent
    for path in package.glob(f'{name}.*.so'):
        spec = importlib.util.spec_from_file_location(name, path)
        if spec is None:
            continue
        module = importlib.util.module_from_spec(spec)
        try:
            spec.loader.exec_module(module)
        except ImportError:
            return None
        return module
    return None


def kernel_decorator(source: str | Path, jit: Callable[..., Callable[[Callable], Callable]]
                     ) -> tuple[Callable[..., Callable[[Callable], Callable]], bool]:
    """``(kernel, ahead_of_time)`` for the kernel module at ``source`` (its ``__file__``).

    ``kernel(**options)`` decorates a function: with the module's extension built from its
    current source, the extension's function of that name if it exports one (behind a check of
    its arguments), else the plain Python function (a helper only compiled code calls);
    otherwise ``jit(**options)``, the module's own numba decorator (which imports numba).
    """
    aot = compiled(source)
    if aot is None:
        return jit, False

    def kernel(**_options) -> Callable[[Callable], Callable]:
        def decorate(f: Callable) -> Callable:
            if not hasattr(aot, f.__name__):
                return f
            return _guarded(getattr(aot, f.__name__), f,
                            _array_args(aot_signatures(source)[f.__name__]))
        return decorate
    return kernel, True


def aot_signatures(source: str | Path) -> dict[str, str]:
    """The ``AOT_SIGNATURES`` of the extension built from ``source`` (from its stamp)."""
    return json.loads(stamp_path(Path(source))[1].read_text())['signatures']


def _array_args(signature: str) -> tuple[tuple[int, int, str, str], ...]:
    """(position, ndim, dtype, layout C / F / A) of each array argument of ``'ret(args)'``."""
    depth = 0
    for start in range(len(signature) - 1, -1, -1):     # the last top-level '(...)': the args
        depth += {')': 1, '(': -1}.get(signature[start], 0)
        if depth == 0:
            break
    inner = signature[start + 1:-1]
    args, depth, begin = [], 0, 0
    for i, ch in enumerate(inner + ','):
        depth += {'(': 1, '[': 1, ')': -1, ']': -1}.get(ch, 0)
        if ch == ',' and depth == 0:
            args.append(inner[begin:i].strip())
            begin = i + 1
    out = []
    for i, arg in enumerate(args):
        if '[' not in arg:
            continue
        dims = arg[arg.index('[') + 1:-1].replace(' ', '').split(',')
        layout = 'C' if dims[-1] == '::1' else 'F' if dims[0] == '::1' and len(dims) > 1 else 'A'
        out.append((i, len(dims), arg[:arg.index('[')], layout))
    return tuple(out)


def _guarded(compiled_f: Callable, python_f: Callable,
             arrays: tuple[tuple[int, int, str, str], ...]) -> Callable:
    """``compiled_f`` behind a check of its array arguments.

    The extension's functions convert their arguments without a check (a float32 or strided
    array would be misread); anything but the compiled types goes to numba's JIT of the same
    function, which compiles it for what it is given, as without the extension.
    """
    import numpy as np

    checks = tuple((i, ndim, np.dtype(dtype), layout) for i, ndim, dtype, layout in arrays)
    ndarray = np.ndarray
    jitted: list[Callable] = []

    def call(*args):
        for i, ndim, dtype, layout in checks:
            a = args[i]
            if (type(a) is not ndarray or a.dtype != dtype or a.ndim != ndim
                    or (layout == 'C' and not a.flags.c_contiguous)
                    or (layout == 'F' and not a.flags.f_contiguous)):
                if not jitted:
                    jitted.append(getattr(jit_twin(python_f.__module__), python_f.__name__))
                return jitted[0](*args)
        return compiled_f(*args)
    call.__name__, call.__doc__ = python_f.__name__, python_f.__doc__
    call.py_func = python_f
    return call


def jit_twin(module_name: str) -> ModuleType:
    """The kernel module ``module_name`` compiled by numba's JIT, for jitted callers.

    Loaded once per process from the same file under the name ``<module_name>_jit`` with
    :data:`FORCE_JIT` set while it loads (numba's on-disk cache still serves it). Where the
    module itself is not ahead-of-time compiled, the module itself.
    """
    module = importlib.import_module(module_name)
    if not getattr(module, 'AHEAD_OF_TIME', False):
        return module
    if module_name not in _TWINS:
        spec = importlib.util.spec_from_file_location(f'{module_name}_jit', module.__file__)
        twin = importlib.util.module_from_spec(spec)
        before = os.environ.get(FORCE_JIT)
        os.environ[FORCE_JIT] = '1'
        try:
            sys.modules[spec.name] = twin
            spec.loader.exec_module(twin)
        finally:
            if before is None:
                os.environ.pop(FORCE_JIT, None)
            else:
                os.environ[FORCE_JIT] = before
        _TWINS[module_name] = twin
    return _TWINS[module_name]
