"""The package graph: the controllers run without the simulator, cores without ROS.

These are the promises of the README's layout table, checked from the code: what each package
imports (statically and by importing it with the forbidden packages made unimportable), and
that its package.xml says so.
"""

import ast
import subprocess
import sys
import textwrap
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ('arc_tvc_core', 'arc_tvc_ros', 'arc_tvc_plant', 'arc_tvc_mpc', 'arc_tvc_allocator',
            'arc_tvc_sim')

ROSDEP = {'numpy': 'python3-numpy', 'scipy': 'python3-scipy', 'yaml': 'python3-yaml',
          'numba': 'python3-numba', 'osqp': 'python3-osqp', 'daqp': 'python3-daqp',
          'matplotlib': 'python3-matplotlib', 'rosbags': 'python3-rosbags',
          'mcap': 'python3-mcap', 'clarabel': 'python3-clarabel'}
"""Third-party Python modules -> their rosdep keys (ROS packages keep their own names)."""

LOADED_BY_NAME = {'arc_tvc_sim': {'arc_tvc_msgs', 'nav_msgs', 'diagnostic_msgs'}}
"""Runtime dependencies no import statement names: the recorder and replay load the message
classes of every recorded topic by their type names."""


def imports(package: str) -> set[str]:
    """Top-level modules imported anywhere in a package's own modules (tests excluded)."""
    out = set()
    for file in (ROOT / 'src' / package / package).rglob('*.py'):
        for node in ast.walk(ast.parse(file.read_text())):
            if isinstance(node, ast.Import):
                out |= {alias.name.split('.')[0] for alias in node.names}
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                out.add(node.module.split('.')[0])
    return out - set(sys.stdlib_module_names) - {package, '__future__'}


def exec_depends(package: str) -> set[str]:
    tree = ET.parse(ROOT / 'src' / package / 'package.xml')
    return {e.text for e in tree.getroot() if e.tag in ('exec_depend', 'depend')}


@pytest.mark.parametrize('package', PACKAGES)
def test_every_package_xml_lists_exactly_what_the_package_imports(package):
    wanted = {ROSDEP.get(m, m) for m in imports(package)} | LOADED_BY_NAME.get(package, set())
    assert wanted == exec_depends(package)


def test_no_controller_package_depends_on_the_simulator():
    for package in ('arc_tvc_core', 'arc_tvc_ros', 'arc_tvc_mpc', 'arc_tvc_allocator'):
        assert not {'arc_tvc_plant', 'arc_tvc_sim'} & (imports(package) | exec_depends(package))
    assert not {'rclpy', 'arc_tvc_msgs', 'numba'} & imports('arc_tvc_core')


def test_no_core_module_imports_rclpy_or_messages():
    for core in [ROOT / 'src' / 'arc_tvc_core' / 'arc_tvc_core',
                 *(ROOT / 'src').glob('*/*/core')]:
        for file in core.rglob('*.py'):
            names = set()
            for node in ast.walk(ast.parse(file.read_text())):
                if isinstance(node, ast.Import):
                    names |= {a.name.split('.')[0] for a in node.names}
                elif isinstance(node, ast.ImportFrom) and node.module:
                    names.add(node.module.split('.')[0])
            bad = {n for n in names if n == 'rclpy' or n.endswith('_msgs') or n == 'arc_tvc_ros'}
            assert not bad, f'{file.relative_to(ROOT)} imports {bad}'


BLOCKER = """
import importlib.abc
import sys

class Blocked(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        if name.split('.')[0] in BLOCKED:
            raise ModuleNotFoundError(f'{name} is not installed here')

sys.meta_path.insert(0, Blocked())
"""


def run_without(blocked: set[str], code: str) -> subprocess.CompletedProcess:
    """Run ``code`` in a fresh interpreter in which the ``blocked`` packages cannot be imported."""
    program = f'BLOCKED = {sorted(blocked)!r}\n' + BLOCKER + textwrap.dedent(code)
    return subprocess.run([sys.executable, '-c', program], capture_output=True, text=True,
                          timeout=120)


STEP_BOTH = """
import numpy as np
from arc_tvc_allocator.core.allocator import Allocator
from arc_tvc_allocator.core.params import load_allocator_params
from arc_tvc_core.measurement import Measurement
from arc_tvc_core.path import dlc_path
from arc_tvc_core.vehicle import load_vehicle
from arc_tvc_mpc.core.mpc import LinearMpc
from arc_tvc_mpc.core.params import load_mpc_params

vehicle = load_vehicle()
m = Measurement(t=0.0, x=60.0, y=0.5, psi=0.05, vx=38.9, vy=0.1, r=0.05, ax=0.0, ay=1.9,
                omega=np.full(4, 38.9 / vehicle.r_w), delta_f=0.01, gamma_r=0.0,
                mu_estimate=0.85)
cmd = LinearMpc(load_mpc_params(), vehicle, 'afs_tvc_ac', dlc_path(speed=38.9)).step(m)
alloc = Allocator(load_allocator_params(), vehicle).step(cmd.delta_mz, cmd.fx_demand, m)
assert cmd.solved and not alloc.fallback, (cmd.status, alloc.status)
print('stepped', cmd.delta_f, alloc.torque.tolist())
"""


def test_the_controllers_cores_and_nodes_import_and_step_without_the_simulator():
    proc = run_without({'arc_tvc_plant', 'arc_tvc_sim', 'numba'}, STEP_BOTH + """
import arc_tvc_allocator.node
import arc_tvc_mpc.node
""")
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.startswith('stepped')


def test_the_contract_and_the_controllers_cores_need_no_ros():
    blocked = {'rclpy', 'arc_tvc_ros', 'arc_tvc_msgs', 'std_msgs', 'nav_msgs', 'rosidl_runtime_py',
               'arc_tvc_plant', 'arc_tvc_sim', 'numba'}
    modules = [f'arc_tvc_core.{f.stem}' for f in
               (ROOT / 'src' / 'arc_tvc_core' / 'arc_tvc_core').glob('*.py')]
    proc = run_without(blocked, ''.join(f'import {m}\n' for m in modules) + STEP_BOTH)
    assert proc.returncode == 0, proc.stderr


def definitions(package: str) -> dict[tuple[str, str], list[str]]:
    """Classes and module-level constants of a package -> the modules defining them.

    Keys: ('class', name) for a class, (name, the value's source) for an UPPER_CASE constant,
    so the same constant written twice (``G = 9.81`` in two modules) is one key, while two
    different constants that happen to share a name are two.
    """
    out: dict[tuple[str, str], list[str]] = {}
    for file in (ROOT / 'src' / package / package).rglob('*.py'):
        for node in ast.parse(file.read_text()).body:
            keys = []
            if isinstance(node, ast.ClassDef):
                keys = [('class', node.name)]
            elif isinstance(node, (ast.Assign, ast.AnnAssign)) and node.value is not None:
                targets = node.targets if isinstance(node, ast.Assign) else [node.target]
                keys = [(t.id, ast.dump(node.value)) for t in targets
                        if isinstance(t, ast.Name) and t.id.isupper()]
            for key in keys:
                out.setdefault(key, []).append(str(file.relative_to(ROOT)))
    return out


def test_no_constant_or_class_is_defined_twice_across_the_packages():
    seen: dict[tuple[str, str], list[str]] = {}
    for package in PACKAGES:
        for key, files in definitions(package).items():
            seen.setdefault(key, []).extend(files)
    twice = {key[0] if key[0] != 'class' else key[1]: files
             for key, files in seen.items() if len(files) > 1}
    assert not twice
