"""The hand-written tables of the docs that carry values of the code say what the code says.

docs/parameters.md is generated (tests/test_parameter_docs.py); the tables here stay in their
documents beside their reasoning, and each is compared with the code or the shipped file it
quotes: the README's package graph with the package.xml files, the topics and the run log of
docs/interfaces.md, the plant's chassis and tire calibration, the allocator's fit and mode
weights, the faults of the shipped scenarios, the scenario table of docs/reproduction.md and
the allocator's usage example; and every module, function or class the docs name exists.
"""

import dataclasses
import importlib
import re
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
import yaml

from arc_tvc_allocator.core.allocator import mode_weights
from arc_tvc_allocator.core.params import default_allocator_file, load_allocator_params
from arc_tvc_core.config import read_yaml
from arc_tvc_core.faults import faults_from_mapping
from arc_tvc_plant.core.params import ActuatorParams, ChassisParams, default_plant_file
from arc_tvc_plant.core.tire import load_tire
from arc_tvc_ros.topics import FLOW_TYPES, TYPES, VIEWER_TYPES
from arc_tvc_sim.core.log import COLUMNS
from arc_tvc_sim.core.scenario import load_scenario
from arc_tvc_tools.param_docs import fmt

ROOT = Path(__file__).resolve().parents[1]


def read(name: str) -> str:
    return (ROOT / name).read_text()


def tables(text: str) -> list[list[dict[str, str]]]:
    r"""Every markdown table of ``text`` as rows of {header: cell} (``\|`` is no separator)."""
    out, block = [], []
    for line in [*text.splitlines(), '']:
        if line.startswith('|'):
            block.append([c.strip() for c in re.split(r'(?<!\\)\|', line)[1:-1]])
            continue
        if len(block) > 2:
            header = block[0]
            out.append([dict(zip(header, row)) for row in block[2:]])
        block = []
    return out


def table_with(text: str, *headers: str) -> list[dict[str, str]]:
    """The one table of ``text`` whose header has all of ``headers``."""
    found = [t for t in tables(text) if set(headers) <= set(t[0])]
    assert len(found) == 1, f'{len(found)} tables with the headers {headers}'
    return found[0]


def code(cell: str) -> str:
    """The text of a cell's first code span (the cell itself if it has none)."""
    match = re.search(r'`([^`]*)`', cell)
    return match.group(1) if match else cell


def number(cell: str) -> float:
    """The leading number of a cell such as ``110000 N m/rad``."""
    return float(re.match(r'\s*([-+0-9.e]+)', cell).group(1))


# -- names -------------------------------------------------------------------------------------

DOCS = ['README.md', 'DEVELOPERS.md', *sorted(str(p.relative_to(ROOT)) for p in
                                          (ROOT / 'docs').rglob('*.md'))]
DOTTED = re.compile(r'`(arc_tvc_\w+(?:\.\w+)+)`')


def resolve(name: str):
    """The object a dotted name denotes: the longest importable module, then attributes."""
    parts = name.split('.')
    for i in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module('.'.join(parts[:i]))
        except ModuleNotFoundError:
            continue
        for attr in parts[i:]:
            obj = getattr(obj, attr)
        return obj
    raise ModuleNotFoundError(name)


@pytest.mark.parametrize('doc', DOCS)
def test_every_module_and_function_a_document_names_exists(doc):
    missing = []
    for name in sorted(set(DOTTED.findall(read(doc)))):
        try:
            resolve(name)
        except (ModuleNotFoundError, AttributeError):
            missing.append(name)
    assert not missing


# -- README: the package graph -----------------------------------------------------------------

SHORT = {'core': 'arc_tvc_core', 'ros': 'arc_tvc_ros', 'msgs': 'arc_tvc_msgs',
         'plant': 'arc_tvc_plant', 'mpc': 'arc_tvc_mpc', 'allocator': 'arc_tvc_allocator',
         'sim': 'arc_tvc_sim'}


def package_depends(package: str) -> set[str]:
    tree = ET.parse(ROOT / 'src' / package / 'package.xml')
    return {e.text for e in tree.getroot()
            if e.tag in ('exec_depend', 'depend') and e.text.startswith('arc_tvc_')}


def closure(graph: dict[str, set[str]]) -> dict[str, set[str]]:
    out = {}
    for node in graph:
        seen, todo = set(), list(graph[node])
        while todo:
            dep = todo.pop()
            if dep not in seen:
                seen.add(dep)
                todo += graph.get(dep, set())
        out[node] = seen
    return out


def test_the_readme_layout_lists_each_package_with_what_its_package_xml_depends_on():
    rows = table_with(read('README.md'), 'path', 'depends on')
    listed = {}
    for row in rows:
        match = re.fullmatch(r'`src/(arc_tvc_\w+)/`', row['path'])
        if match:
            cell = row['depends on']
            listed[match.group(1)] = (set() if cell == '-' else
                                      {SHORT[name.strip()] for name in cell.split(',')})
    packages = {p.parent.name for p in (ROOT / 'src').glob('*/package.xml')}
    assert set(listed) == packages
    assert listed == {p: package_depends(p) for p in packages}


def test_the_readme_package_diagram_has_the_dependencies_of_the_package_xml_files():
    diagram = re.search(r'```mermaid\n(.*?)```', read('README.md'), re.S).group(1)
    names = dict(re.findall(r'(\w+)\[(arc_tvc_\w+)\]', diagram))
    edges: dict[str, set[str]] = {name: set() for name in names.values()}
    for a, b in re.findall(r'^\s*(\w+)(?:\[\w+\])? --> (\w+)', diagram, re.M):
        edges[names[a]].add(names[b])
    packages = {p.parent.name for p in (ROOT / 'src').glob('*/package.xml')}
    assert set(edges) == packages
    assert closure(edges) == closure({p: package_depends(p) for p in packages})


# -- docs/interfaces.md ------------------------------------------------------------------------

def test_the_topic_table_lists_every_topic_of_the_graph_with_its_type():
    rows = table_with(read('docs/interfaces.md'), 'topic', 'type')
    listed = {code(r['topic']): code(r['type']).replace('/', '/msg/') for r in rows}
    assert listed == {**TYPES, **VIEWER_TYPES, **FLOW_TYPES}
    assert not set(TYPES) & (set(VIEWER_TYPES) | set(FLOW_TYPES))
    for row in rows:   # the viewer's and flow control's are said not to be recorded, only they
        assert ('not recorded' in row['publisher']) == (
            code(row['topic']) in {**VIEWER_TYPES, **FLOW_TYPES})


def test_the_run_log_table_lists_every_column_with_its_shape_and_unit():
    rows = table_with(read('docs/interfaces.md'), 'column', 'per row', 'unit')
    listed = {}
    for row in rows:
        names = re.findall(r'`(\w+)`', row['column'])
        units = [u.strip() for u in row['unit'].replace('\\*', '*').split(',')]
        shape = () if row['per row'] == 'scalar' else tuple(
            int(n) for n in re.findall(r'\d+', row['per row']))
        units = units if len(units) == len(names) else units * len(names)
        for name, unit in zip(names, units):
            listed[name] = (shape, unit)
    expected = {name: (shape, unit) for name, (shape, unit) in COLUMNS.items()}
    assert listed == expected


# -- docs/plant.md -----------------------------------------------------------------------------

def test_the_chassis_table_quotes_the_shipped_plant_file_and_covers_every_key():
    rows = table_with(read('docs/plant.md'), 'key', 'value', 'reasoning')
    shipped = read_yaml(default_plant_file())
    listed = {}
    for row in rows:
        group, key = code(row['key']).split('.')
        listed[(group, key)] = number(row['value'])
    fields = {('chassis', f.name): f.default for f in dataclasses.fields(ChassisParams)}
    fields |= {('actuators', f.name): f.default for f in dataclasses.fields(ActuatorParams)}
    assert set(listed) == set(fields)
    for (group, key), value in listed.items():
        assert value == pytest.approx(shipped[group][key]), (group, key)


def test_the_tire_calibration_table_quotes_the_tire_file():
    rows = table_with(read('docs/plant.md'), 'factor', 'front', 'rear')
    tires = {'front': load_tire(axle='front'), 'rear': load_tire(axle='rear')}
    for row in rows:
        factors = [f.strip() for f in row['factor'].split(',')]
        for axle, tire in tires.items():
            values = [float(v) for v in row[axle].split(',')]
            values = values if len(values) == len(factors) else values * len(factors)
            for factor, value in zip(factors, values):
                assert getattr(tire.scaling, factor) == pytest.approx(value), (axle, factor)


# -- docs/allocator.md -------------------------------------------------------------------------

def test_the_tire_slope_fit_table_quotes_the_shipped_coefficients():
    rows = table_with(read('docs/allocator.md'), 'axle', 'p1, q1, q2')
    fit = read_yaml(default_allocator_file())['tire_slope']
    for row in rows:
        axle = row['axle']
        assert [float(v) for v in row['p1, q1, q2'].split(',')] == pytest.approx(
            fit[f'{axle}_num'] + fit[f'{axle}_den'])


@pytest.mark.parametrize('si', [0.0, 0.05, 0.2, 0.7, 3.0])
def test_the_mode_table_gives_the_weights_the_allocator_uses(si):
    rows = table_with(read('docs/allocator.md'), 'mode', 'W_Fd', 'W_Mz')
    params = load_allocator_params()
    for mode, row in enumerate(rows, start=1):
        assert row['mode'] == 'I' * mode
        formula = (row['W_Mz'].replace('SI²', 'SI**2').replace(' SI', ' * SI')
                   .replace('·', '*'))
        formula = re.sub(r'^SI', '1 * SI', formula)
        w_mz = eval(formula, {'SI': si})    # the document's own arithmetic
        assert (float(row['W_Fd']), w_mz) == pytest.approx(mode_weights(mode, si, params))


def test_the_allocator_usage_example_runs():
    example = re.search(r'```python\n(.*?)```', read('docs/allocator.md'), re.S).group(1)
    scope: dict = {}
    exec(example, scope)
    assert scope['res'].torque.shape == (4,)


# -- docs/faults.md, docs/reproduction.md ------------------------------------------------------

def test_the_faults_example_of_the_scenario_options_loads():
    block = re.search(r'```yaml\n(faults:.*?)```', read('docs/faults.md'), re.S).group(1)
    faults = faults_from_mapping(yaml.safe_load(block)['faults'], 'docs/faults.md')
    assert faults.motor_failures and faults.camber_stuck and faults.mu_step and faults.split_mu


def test_the_shipped_fault_scenarios_table_quotes_each_files_faults():
    rows = table_with(read('docs/faults.md'), 'name', '`faults`', 'why these values')
    fault_scenarios = {p.stem for p in (ROOT / 'src/arc_tvc_sim/arc_tvc_sim/data/scenarios')
                       .glob('*.yaml') if load_scenario(p.stem).faults.any}
    assert {code(r['name']) for r in rows} == fault_scenarios
    for row in rows:
        assert code(row['`faults`']) == fmt(load_scenario(code(row['name'])).faults.to_mapping())


def test_the_reproduction_scenario_table_quotes_the_scenario_files():
    rows = table_with(read('docs/reproduction.md'), 'name', 'speed', 'mu', 'duration')
    for row in rows:
        scenario = load_scenario(code(row['name']))
        assert (number(row['speed']), number(row['mu']), number(row['duration'])) == (
            scenario.speed_kmh, scenario.mu, scenario.duration)
