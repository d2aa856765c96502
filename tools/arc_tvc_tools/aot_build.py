"""Build the ahead-of-time extensions of the numba kernel modules (:mod:`arc_tvc_core.aot`).

    python -m arc_tvc_tools.aot_build [module ...]     # default: every one of KERNEL_MODULES

Run by ``scripts/_setup.sh``; builds only the stale ones (about half a minute each).
"""

from __future__ import annotations

import importlib
import importlib.util
import json
import os
import sys
from pathlib import Path

from arc_tvc_core.aot import FORCE_JIT, compiled, stamp, stamp_path

KERNEL_MODULES = ('arc_tvc_plant.core.kernels', 'arc_tvc_mpc.core.ltv')
"""The kernel modules compiled ahead of time."""


def build(module_name: str) -> Path:
    """Compile ``module_name``'s ``AOT_SIGNATURES`` into its extension; return the stamp file.

    Runs numba (imports the module under :data:`FORCE_JIT`); writes beside the module, where
    :func:`~arc_tvc_core.aot.compiled` looks. The stamp is written last, so an interrupted
    build leaves the module on the JIT.
    """
    os.environ[FORCE_JIT] = '1'
    from numba.pycc import CC

    module = importlib.import_module(module_name)
    source = Path(module.__file__)
    name, stamp_file = stamp_path(source)
    stamp_file.unlink(missing_ok=True)
    cc = CC(name)
    cc.output_dir = str(source.parent)
    cc.target_cpu = 'host'
    cc.verbose = False
    for func, signature in module.AOT_SIGNATURES.items():
        cc.export(func, signature)(getattr(module, func).py_func)
    cc.compile()
    stamp_file.write_text(json.dumps({**stamp(source),
                                      'signatures': dict(module.AOT_SIGNATURES)}))
    return stamp_file


def main(argv: list[str] | None = None) -> int:
    """Build the stale extensions of ``argv``'s modules (none: :data:`KERNEL_MODULES`)."""
    names = (argv if argv is not None else sys.argv[1:]) or list(KERNEL_MODULES)
    stale = []
    for module_name in names:
        spec = importlib.util.find_spec(module_name)
        if spec is None or spec.origin is None:
            print(f'aot: no module {module_name}', file=sys.stderr)
            return 1
        if compiled(spec.origin) is None:
            stale.append(module_name)
    for module_name in stale:       # after the checks: a build forces the JIT in this process
        print(f'aot: compiling {module_name} ahead of time', flush=True)
        build(module_name)
    return 0


if __name__ == '__main__':
    sys.exit(main())
