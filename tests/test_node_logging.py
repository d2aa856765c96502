"""A node's first log line in a step does not scan the loaded modules (runtime.warm_logging)."""

import subprocess
import sys

import pytest

pytestmark = pytest.mark.ros

# Counts the module files inspect resolves during one log call, after an optional warm-up.
PROBE = """
import inspect, sys
import rclpy
import arc_tvc_plant.node  # noqa: F401  (the plant's imports: numba, scipy, the cores)
from arc_tvc_ros.runtime import warm_logging
rclpy.init()
node = rclpy.create_node('arc_tvc_log_probe')
if sys.argv[1] == 'warm':
    warm_logging()
calls = 0
getabsfile = inspect.getabsfile
def counting(*args, **kwargs):
    global calls
    calls += 1
    return getabsfile(*args, **kwargs)
inspect.getabsfile = counting
node.get_logger().error('control/steering stale: safe fallback applied')
print(calls, len(sys.modules))
"""


def resolved_files(mode: str) -> tuple[int, int]:
    out = subprocess.run([sys.executable, '-c', PROBE, mode], capture_output=True, text=True,
                         timeout=120, check=True)
    calls, modules = out.stdout.split()[-2:]
    return int(calls), int(modules)


def test_after_warm_logging_a_log_call_resolves_only_its_own_file():
    cold, modules = resolved_files('cold')
    warm, _ = resolved_files('warm')
    assert cold > modules / 2   # without it: every loaded module, hundreds
    assert warm <= 10   # the calling file and its few lookups
