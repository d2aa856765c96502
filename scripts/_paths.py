"""Start-up of the project's Python scripts: the right interpreter and the workspace packages.

``import _paths`` first thing in a script: run from any shell, the script re-executes itself
inside the project environment (scripts/_setup.sh: venv, ROS, built workspace), so
``scripts/<name>`` works on a fresh clone exactly like ``scripts/run_sil``.
"""

import os
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

if os.environ.get('ARC_ROOT') != str(ROOT) or 'VIRTUAL_ENV' not in os.environ:
    script = os.path.abspath(sys.argv[0])
    os.execvp('bash', ['bash', '-c',
                       f'set -euo pipefail; source "{ROOT}/scripts/_setup.sh"; '
                       'exec python "$0" "$@"', script, *sys.argv[1:]])

_dirs = [ROOT / 'src' / pkg for pkg in ('arc_tvc_core', 'arc_tvc_ros', 'arc_tvc_plant',
                                         'arc_tvc_mpc', 'arc_tvc_allocator', 'arc_tvc_sim')]
for _dir in [*_dirs, ROOT / 'tools']:
    if _dir.is_dir() and str(_dir) not in sys.path:
        sys.path.insert(0, str(_dir))
