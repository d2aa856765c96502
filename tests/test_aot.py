"""The kernels compiled ahead of time (arc_tvc_core.aot): built, bit for bit numba's, numba-free.

Every comparison runs the same code once on the extensions and once on numba's JIT
(``ARC_NUMBA_JIT=1``), each in its own process.
"""

import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from arc_tvc_core.aot import FORCE_JIT, _array_args

CLOSED_LOOP = textwrap.dedent("""
    import sys
    import numpy as np
    from arc_tvc_sim.core.harness import build_stack, run_closed_loop
    from arc_tvc_sim.core.scenario import load_scenario
    from arc_tvc_mpc.core import ltv
    from arc_tvc_plant.core import kernels
    out = {'aot': np.array([kernels.AHEAD_OF_TIME, ltv.AHEAD_OF_TIME]),
           'numba_loaded': np.array('numba' in sys.modules)}
    for name, config in (('dlc_140_dry', 'afs_tvc_ac'), ('dlc_60_wet', 'afs_tvc'),
                         ('dlc_120_dry', 'afs_ac'), ('dlc_140_dry_mu_step', 'afs')):
        sc = load_scenario(name)
        log = run_closed_loop(sc, config, stack=build_stack(sc, config)).log
        for key, value in log.items():
            if 'time' not in key:      # compute times differ from run to run
                out[f'{name}/{config}/{key}'] = np.asarray(value)
    np.savez(sys.argv[1], **out)
""")


def _run(script: str, out, jit: bool) -> dict:
    env = {k: v for k, v in os.environ.items() if k != FORCE_JIT}
    if jit:
        env[FORCE_JIT] = '1'
    proc = subprocess.run([sys.executable, '-c', script, str(out)], env=env,
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-2000:]
    with np.load(out) as data:
        return dict(data)


def test_setup_built_every_kernel_module_from_its_current_source():
    from arc_tvc_mpc.core import ltv
    from arc_tvc_plant.core import kernels

    if os.environ.get(FORCE_JIT) == '1':
        pytest.skip(f'{FORCE_JIT}=1 asks for the JIT')
    assert kernels.AHEAD_OF_TIME and ltv.AHEAD_OF_TIME, 'run scripts/_setup.sh'


def test_closed_loop_runs_bit_for_bit_alike_on_the_extensions_and_on_numba(tmp_path):
    aot = _run(CLOSED_LOOP, tmp_path / 'aot.npz', jit=False)
    jit = _run(CLOSED_LOOP, tmp_path / 'jit.npz', jit=True)
    assert aot.pop('aot').all() and not jit.pop('aot').any()
    # The closed loop of plant, MPC and allocator never loads numba on the extensions.
    assert not aot.pop('numba_loaded') and jit.pop('numba_loaded')
    assert aot.keys() == jit.keys() and len(aot) > 100
    differ = [k for k in aot if not np.array_equal(aot[k], jit[k], equal_nan=True)]
    assert not differ


def test_arguments_the_extension_was_not_built_for_go_to_numbas_jit():
    from arc_tvc_plant.core import kernels
    from arc_tvc_plant.core.params import load_plant_params
    from arc_tvc_plant.core.plant import build_plant

    plant = build_plant(load_plant_params(), 1e-3, 0.85, 30.0)
    x = plant.state.copy()
    args = (np.zeros(6), plant._P, plant._TP, plant._mu, plant._env)
    dx = kernels.deriv(x, *args)
    strided = np.repeat(x, 2)[::2]           # the same values, not contiguous
    assert not strided.flags.c_contiguous
    np.testing.assert_array_equal(kernels.deriv(strided, *args), dx)
    row = kernels.deriv(np.asfortranarray(np.stack([x, x]))[0], *args)
    np.testing.assert_array_equal(row, dx)


def test_array_arguments_are_read_off_the_signatures():
    assert _array_args('UniTuple(float64, 2)(float64, float64[::1], int64[::1])') == (
        (1, 1, 'float64', 'C'), (2, 1, 'int64', 'C'))
    assert _array_args('Tuple((float64[:, ::1], float64[::1]))(float64[:, :, ::1], '
                       'float64[:, :], float64[::1, :], int64)') == (
        (0, 3, 'float64', 'C'), (1, 2, 'float64', 'A'), (2, 2, 'float64', 'F'))
