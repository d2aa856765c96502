"""Bad files and output directories stop the commands before anything runs, naming the cause."""

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _run(script: str, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(ROOT / 'scripts' / script), *args],
                          capture_output=True, text=True, timeout=120)


@pytest.fixture
def bad_scenario(tmp_path):
    path = tmp_path / 'bad.yaml'
    path.write_text('name: bad\nspeed_kmh: 60\nmu: 0.5\nduration: 2\nspeeed: 3\n')
    return path


@pytest.mark.parametrize('script', ['run_sil', 'simulate'])
def test_unknown_scenario_key_exits_2_naming_file_and_key_without_a_run_dir(
        script, bad_scenario, tmp_path):
    out = tmp_path / 'run'
    proc = _run(script, '--scenario', str(bad_scenario), '--out', str(out))
    assert proc.returncode == 2
    assert f'{bad_scenario}: speeed: unknown key' in proc.stderr
    assert not out.exists()


def test_compare_with_an_unknown_scenario_name_exits_2_without_running():
    proc = _run('compare', '--scenario', 'dlc_999')
    assert proc.returncode == 2
    assert 'dlc_999' in proc.stderr


def test_run_sil_into_an_unwritable_directory_exits_2_naming_it(tmp_path):
    blocker = tmp_path / 'file'
    blocker.write_text('')
    proc = _run('run_sil', '--scenario', 'dlc_60_wet', '--out', str(blocker / 'run'))
    assert proc.returncode == 2
    assert f'output directory {blocker / "run"}' in proc.stderr


NODE_SCRIPTS = {'run_plant': 'arc_tvc_plant', 'run_mpc': 'arc_tvc_mpc',
                'run_allocator': 'arc_tvc_allocator', 'record': 'arc_tvc_recorder'}
BAD_PARAMS = {
    # what the file says -> (the key named, what the message says was expected)
    'unknown_key': ('speeed: 3.0', 'ros__parameters.speeed', 'unknown key'),
    'wrong_type': ('mode: 3', 'ros__parameters.mode', 'expected a string, got 3'),
    'out_of_range': ('mode: sideways', 'ros__parameters.mode',
                     "expected one of ['lockstep', 'realtime'], got 'sideways'"),
    'not_a_mapping': ('[1, 2]', 'ros__parameters', 'expected a mapping'),
}


def _node_script(script: str, tmp_path: Path, *args: str) -> subprocess.CompletedProcess:
    # record takes its bag directory first; it must not be created.
    first = [str(tmp_path / 'bag')] if script == 'record' else []
    return _run(script, *first, *args)


def _params_file(tmp_path: Path, node: str, body: str) -> Path:
    path = tmp_path / 'params.yaml'
    if body.startswith('['):
        path.write_text(f'{node}:\n  ros__parameters: {body}\n')
    else:
        path.write_text(f'{node}:\n  ros__parameters:\n    {body}\n')
    return path


@pytest.mark.parametrize('case', sorted(BAD_PARAMS))
@pytest.mark.parametrize('script', sorted(NODE_SCRIPTS))
def test_malformed_node_parameters_file_exits_2_in_one_line_naming_file_key_and_expectation(
        script, case, tmp_path):
    node = NODE_SCRIPTS[script]
    body, key, expected = BAD_PARAMS[case]
    params = _params_file(tmp_path, node, body)
    proc = _node_script(script, tmp_path, '--params', str(params))
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    assert lines[0].startswith(f'{script}: {params}: {node}.{key}')
    assert expected in lines[0]
    assert proc.stdout == ''   # the node never started (it would log its start-up)
    assert not (tmp_path / 'bag').exists()


@pytest.mark.parametrize('script', sorted(NODE_SCRIPTS))
def test_invalid_yaml_in_a_parameters_file_exits_2_naming_the_line(script, tmp_path):
    params = tmp_path / 'params.yaml'
    params.write_text(f'{NODE_SCRIPTS[script]}:\n  ros__parameters:\n    mu: [1\n')
    proc = _node_script(script, tmp_path, '--params', str(params))
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    assert lines[0].startswith(f'{script}: {params}:4:1: invalid YAML: expected')


@pytest.mark.parametrize('tire', ['missing', 'a_directory'])
def test_missing_or_unreadable_tire_file_exits_2_naming_file_and_key(tire, tmp_path):
    # (Tests run as root here, so a chmod 000 file would still be readable: a directory is not.)
    path = tmp_path / 'car.tir'
    if tire == 'a_directory':
        path.mkdir()
    params = _params_file(tmp_path, 'arc_tvc_plant', f'tire_file: {path}')
    proc = _run('run_plant', '--params', str(params))
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    assert lines[0].startswith(f'run_plant: {params}: arc_tvc_plant.ros__parameters.tire_file: '
                               f'{path}: expected a readable file')


def test_a_parameters_file_without_a_section_for_the_node_exits_2(tmp_path):
    params = _params_file(tmp_path, 'arc_tvc_plnt', 'mu: 0.5')
    proc = _run('run_plant', '--params', str(params))
    assert proc.returncode == 2
    assert f'{params}: <file>: no section for node arc_tvc_plant' in proc.stderr


@pytest.mark.parametrize('script', ['run_plant', 'run_mpc', 'run_allocator'])
def test_a_bad_fault_schedule_parameter_exits_2_naming_the_fault_key(script, tmp_path):
    node = NODE_SCRIPTS[script]
    params = _params_file(tmp_path, node,
                          'faults: "motor_failures: [{wheel: rx, t: 1.0}]"')
    proc = _run(script, '--params', str(params))
    assert proc.returncode == 2
    assert proc.stderr.strip() == (
        f"{script}: {params}: {node}.ros__parameters.faults.motor_failures[0].wheel: expected "
        "one of ['fl', 'fr', 'rl', 'rr'], got 'rx'")


def test_a_bad_environment_parameter_stops_the_plant_naming_the_key(tmp_path):
    params = _params_file(tmp_path, 'arc_tvc_plant',
                          'environment: "grade: {x: [0.0, 10.0], angle: [0.1]}"')
    proc = _run('run_plant', '--params', str(params))
    assert proc.returncode == 2
    assert proc.stderr.strip() == (
        f'run_plant: {params}: arc_tvc_plant.ros__parameters.environment.grade.x: must have as '
        'many points as angle (1), got 2')


def test_a_split_mu_fault_without_its_split_line_stops_the_plant(tmp_path):
    params = _params_file(tmp_path, 'arc_tvc_plant', 'faults: "split_mu: {x: [10.0, 20.0], '
                          'mu_left: 0.8, mu_right: 0.3}"')
    proc = _run('run_plant', '--params', str(params))
    assert proc.returncode == 2
    assert (f'{params}: arc_tvc_plant.ros__parameters.split_line_x: a split-mu section needs '
            'its split line') in proc.stderr
