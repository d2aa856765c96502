"""docs/parameters.md, generated from the parameter dataclasses and the shipped files.

Every parameter of the stack is a field of a frozen dataclass (arc_tvc_core.config). The
generator lists

- the node parameters (ROS): name, default and the description that ``ros2 param describe``
  shows (the field's ``description`` metadata, :func:`arc_tvc_ros.params.describe`);
- the file parameters: key, default (and the shipped file's value where it differs) and the
  description, which is the shipped YAML file's inline comment on that key, or else the inline
  comment on the dataclass field;
- the shipped scenarios.

``scripts/param_docs`` writes the file; tests/test_parameter_docs.py fails when the committed
file differs from :func:`render` or when a parameter has no description, so the tables cannot
go stale and a new parameter cannot go undocumented.
"""

from __future__ import annotations

import ast
import dataclasses
import importlib
import inspect
import io
import textwrap
import tokenize
import types
import typing
from collections.abc import Iterator
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

import yaml

from arc_tvc_core.config import read_yaml

OUTPUT = Path('docs') / 'parameters.md'
"""The generated file, relative to the repository root."""

MISSING = dataclasses.MISSING

NODES = (('arc_tvc_plant', 'arc_tvc_plant.node_params', 'PlantNodeParams'),
         ('arc_tvc_mpc', 'arc_tvc_mpc.node_params', 'MpcNodeParams'),
         ('arc_tvc_allocator', 'arc_tvc_allocator.node_params', 'AllocatorNodeParams'),
         ('arc_tvc_recorder', 'arc_tvc_sim.recorder', 'RecorderParams'),
         ('arc_tvc_replay', 'arc_tvc_sim.replay', 'ReplayParams'),
         ('arc_tvc_live', 'arc_tvc_sim.live', 'LiveParams'))
"""(node name, module, parameter dataclass) of every node."""


@dataclass(frozen=True)
class FileSpec:
    """One kind of parameter file: its dataclass and, where one ships, the shipped file."""

    title: str
    module: str
    cls: str
    shipped: str = ''
    """Module-level function of ``module`` returning the shipped file's path ('' if none)."""
    shipped_module: str = ''
    intro: str = ''


FILES = (
    FileSpec('Vehicle (paper Table 1)', 'arc_tvc_core.vehicle', 'VehicleParams',
             'default_vehicle_file',
             intro='Read by the plant and both controllers (`load_vehicle`). A run whose scenario '
                   'sets `limits:` gets its own copy with those limits, `DIR/vehicle.yaml`, '
                   'passed to every node as `vehicle_file`.'),
    FileSpec('Plant: chassis and actuators', 'arc_tvc_plant.core.params', 'PlantFile',
             'default_plant_file',
             intro='Values Table 1 does not give (`load_plant_params`); the reasoning for each '
                   'is in docs/plant.md. The tire coefficients are in '
                   '`arc_tvc_plant/data/tire_205_60R15_mf61.yaml` (docs/plant.md).'),
    FileSpec('MPC', 'arc_tvc_mpc.core.params', 'MpcParams', 'default_mpc_file',
             intro='`load_mpc_params`; the formulation and how each value was chosen: '
                   'docs/mpc.md, docs/tuning.md. `Ts` is replaced by `1 / mpc_hz` of the run.'),
    FileSpec('Allocator', 'arc_tvc_allocator.core.params', 'AllocatorParams',
             'default_allocator_file',
             intro='`load_allocator_params`; docs/allocator.md. The `tire_slope` block is '
                   'written by `scripts/fit_tire_slope --write`.'),
    FileSpec('Scenario files', 'arc_tvc_sim.core.scenario', 'Scenario',
             intro='One file per scenario (`load_scenario`), shipped under '
                   '`arc_tvc_sim/data/scenarios/` (below); `arc_tvc_sim.graph.node_parameters` '
                   'turns one into the node parameters of a graph run. Faults: '
                   'docs/faults.md.'),
    FileSpec('Sweep specs', 'arc_tvc_sim.core.sweep', 'SweepSpec',
             intro='Read by `scripts/sweep` (`load_spec`), shipped under '
                   '`arc_tvc_sim/data/sweeps/`; the keys of `grid` and '
                   '`monte_carlo.perturb` and the envelope search: docs/envelope.md.'),
)


@dataclass(frozen=True)
class Row:
    """One parameter: dotted key, default, shipped value (MISSING: none) and description."""

    key: str
    default: Any
    shipped: Any
    description: str


# -- descriptions ------------------------------------------------------------------------------

def field_comments(cls: type) -> dict[str, str]:
    """Inline comments of a dataclass's fields (``name: type = value  # comment``), by name.

    A comment continued on the following comment-only lines at the same column is joined.
    Base classes' fields included.
    """
    out: dict[str, str] = {}
    for klass in reversed(cls.__mro__):
        if not dataclasses.is_dataclass(klass):
            continue
        source = textwrap.dedent(inspect.getsource(klass))
        lines = source.splitlines()
        comments = {tok.start[0]: (tok.start[1], tok.string[1:].strip()) for tok in
                    tokenize.generate_tokens(io.StringIO(source).readline)
                    if tok.type == tokenize.COMMENT}
        body = ast.parse(source).body[0].body
        for node in body:
            if not (isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name)):
                continue
            hit = next((comments[n] for n in range(node.lineno, node.end_lineno + 1)
                        if n in comments and _code_before(lines[n - 1], comments[n][0])), None)
            if hit is None:
                continue
            col, text = hit
            n = node.end_lineno + 1
            while n in comments and comments[n][0] == col and not lines[n - 1][:col].strip():
                text += ' ' + comments[n][1]
                n += 1
            out[node.target.id] = text
    return out


def _code_before(line: str, col: int) -> bool:
    return bool(line[:col].strip())


def yaml_comments(path: Path) -> dict[tuple[str, ...], str]:
    """Inline comments of a YAML file's keys, by key path (continuation lines joined)."""
    text = path.read_text(encoding='utf-8')
    lines = text.splitlines()
    out: dict[tuple[str, ...], str] = {}

    def comment_after(line: int, col: int) -> str:
        rest = lines[line][col:].lstrip()
        rest = rest[1:].lstrip() if rest.startswith(':') else rest
        if not rest.startswith('#'):
            return ''
        hash_col = len(lines[line]) - len(rest)
        parts = [rest[1:].strip()]
        n = line + 1
        while n < len(lines) and lines[n].strip().startswith('#') and (
                len(lines[n]) - len(lines[n].lstrip()) == hash_col):
            parts.append(lines[n].strip()[1:].strip())
            n += 1
        return ' '.join(parts)

    def walk(node: yaml.Node, prefix: tuple[str, ...]) -> None:
        if not isinstance(node, yaml.MappingNode):
            return
        for key, value in node.value:
            name = prefix + (str(key.value),)
            same_line = value.end_mark.line == key.start_mark.line and not isinstance(
                value, yaml.MappingNode)
            comment = (comment_after(key.start_mark.line, value.end_mark.column) if same_line
                       else comment_after(key.start_mark.line, key.end_mark.column))
            if comment:
                out[name] = comment
            walk(value, name)

    walk(yaml.compose(text, Loader=yaml.SafeLoader), ())
    return out


def first_line(doc: str | None) -> str:
    """The first line of a docstring, as markdown."""
    return _clean(doc.strip().splitlines()[0]) if doc else ''


def _clean(text: str) -> str:
    """One line, single spaces, reST literals as markdown code."""
    return ' '.join(text.split()).replace('``', '`')


# -- rows --------------------------------------------------------------------------------------

def _nested(hint: Any) -> tuple[type | None, str]:
    """(dataclass, 'one' | 'optional' | 'many') of a field type, or (None, '')."""
    origin = typing.get_origin(hint)
    if dataclasses.is_dataclass(hint):
        return hint, 'one'
    if origin in (typing.Union, types.UnionType):
        args = [a for a in typing.get_args(hint) if a is not type(None)]
        if len(args) == 1 and dataclasses.is_dataclass(args[0]):
            return args[0], 'optional'
    if origin is tuple:
        args = typing.get_args(hint)
        if len(args) == 2 and args[1] is Ellipsis and dataclasses.is_dataclass(args[0]):
            return args[0], 'many'
    if origin is dict:
        args = typing.get_args(hint)
        if len(args) == 2 and dataclasses.is_dataclass(args[1]):
            return args[1], 'mapping'
    return None, ''


def _field_default(f: dataclasses.Field) -> Any:
    if f.default is not MISSING:
        return f.default
    if f.default_factory is not MISSING:
        return f.default_factory()
    return MISSING


def _lookup(data: Any, path: tuple[str, ...]) -> Any:
    for key in path:
        if not isinstance(data, dict) or key not in data:
            return MISSING
        data = data[key]
    return data


def dataclass_rows(cls: type, defaults: Any = MISSING, shipped: Any = MISSING,
                   comments: dict[tuple[str, ...], str] | None = None,
                   path: tuple[str, ...] = ()) -> Iterator[Row]:
    """Rows of every leaf field of ``cls`` (nested dataclasses flattened to dotted keys).

    ``defaults`` is the instance whose values are the defaults (MISSING: the fields' own),
    ``shipped`` the parsed shipped file and ``comments`` its :func:`yaml_comments`.
    """
    comments = comments or {}
    hints = typing.get_type_hints(cls)
    own = field_comments(cls)
    for f in dataclasses.fields(cls):
        key = path + (f.name,)
        default = (getattr(defaults, f.name) if defaults is not MISSING else
                   _field_default(f))
        description = _clean(comments.get(key) or own.get(f.name, ''))
        nested, kind = _nested(hints[f.name])
        if nested is None:
            yield Row('.'.join(key), default, _lookup(shipped, key), description)
            continue
        if kind in ('many', 'mapping'):
            yield Row('.'.join(key), default, _lookup(shipped, key),
                      description or first_line(nested.__doc__))
            inner = f'{f.name}[]' if kind == 'many' else f'{f.name}.<key>'
            yield from dataclass_rows(nested, MISSING, MISSING, comments, key[:-1] + (inner,))
        elif kind == 'optional':
            yield Row('.'.join(key), default, _lookup(shipped, key),
                      description or first_line(nested.__doc__))
            yield from dataclass_rows(nested, default if default not in (MISSING, None)
                                      else MISSING, shipped, comments, key)
        else:
            yield from dataclass_rows(nested, default, shipped, comments, key)


def node_rows(cls: type) -> Iterator[Row]:
    """Rows of a node parameter dataclass: defaults and the ROS parameter descriptions."""
    for f in dataclasses.fields(cls):
        yield Row(f.name, _field_default(f), MISSING, f.metadata.get('description', ''))


def file_rows(spec: FileSpec) -> tuple[list[Row], Path | None]:
    """Rows of a parameter file kind and the path of its shipped file (None: none)."""
    module = importlib.import_module(spec.module)
    cls = getattr(module, spec.cls)
    path = Path(getattr(module, spec.shipped)()) if spec.shipped else None
    shipped = read_yaml(path) if path else MISSING
    comments = yaml_comments(path) if path else {}
    return list(dataclass_rows(cls, MISSING, shipped, comments)), path


# -- formatting --------------------------------------------------------------------------------

def fmt(value: Any) -> str:
    """A value as YAML would spell it (floats to 6 significant digits)."""
    if value is MISSING:
        return 'required'
    if value is None:
        return 'null'
    if isinstance(value, bool):
        return 'true' if value else 'false'
    if isinstance(value, float):
        return f'{value:.6g}'
    if isinstance(value, str):
        return value if value else "''"
    if isinstance(value, (list, tuple)):
        return '[' + ', '.join(fmt(v) for v in value) + ']'
    if dataclasses.is_dataclass(value):
        return fmt(dataclasses.asdict(value))
    if isinstance(value, dict):
        return '{' + ', '.join(f'{k}: {fmt(v)}' for k, v in value.items()) + '}'
    return str(value)


def _same(a: Any, b: Any) -> bool:
    if isinstance(a, (list, tuple)) and isinstance(b, (list, tuple)):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    if dataclasses.is_dataclass(a) or a is None:
        return b is None or b == [] or b == {}
    return a == b


def cell(text: str) -> str:
    """Table cell text: ``|`` and ``*`` escaped (``N*m`` must not start emphasis)."""
    return text.replace('|', '\\|').replace('*', '\\*')


def table(rows: list[Row], first: str) -> list[str]:
    lines = [f'| {first} | default | description |', '| --- | --- | --- |']
    for row in rows:
        default = f'`{fmt(row.default)}`' if row.default is not MISSING else 'required'
        if row.shipped is not MISSING and not _same(row.default, row.shipped):
            default += f' (shipped: `{fmt(row.shipped)}`)'
        lines.append(f'| `{row.key}` | {default} | {cell(row.description)} |')
    return lines


def _package_path(module: str, path: Path) -> str:
    """``<package>/<path inside it>`` of a data file of ``module``'s package."""
    package = module.split('.')[0]
    root = Path(str(resources.files(package)))
    return f'{package}/{path.relative_to(root).as_posix()}'


def scenario_table() -> list[str]:
    from arc_tvc_sim.core.scenario import load_scenario, scenario_names

    lines = ['| name | speed_kmh | mu | mu_estimate | duration | faults | description |',
             '| --- | --- | --- | --- | --- | --- | --- |']
    for name in scenario_names():
        s = load_scenario(name)
        faults = fmt(s.faults.to_mapping()) if s.faults.any else '-'
        lines.append(f'| `{name}` | {fmt(s.speed_kmh)} | {fmt(s.mu)} | {fmt(s.mu_estimate)} | '
                     f'{fmt(s.duration)} | {cell(faults)} | {cell(s.description)} |')
    return lines


HEADER = """\
# Parameters

Generated by `scripts/param_docs` from the parameter dataclasses and the shipped files: do not
edit by hand. `tests/test_parameter_docs.py` fails when this file differs from the generator's
output or a parameter has no description.

Every parameter set is a frozen dataclass read strictly (`arc_tvc_core.config.from_mapping`):
an unknown key, a wrong type or a value out of range stops the command before anything runs,
with one line naming the file and the key (DEVELOPERS.md, "Configuration").
"""

NODES_INTRO = """\
## Node parameters (ROS)

Each node declares the fields of its parameter dataclass as read-only ROS parameters with these
descriptions (`ros2 param describe` shows them; `ros2 param set` on a running node is refused),
reads them once at start-up and exits with code 2 naming an invalid one. `scripts/run_sil`
writes them from the scenario (`arc_tvc_sim.graph.node_parameters`) into `DIR/params.yaml`;
the node scripts take the same file (`--params FILE`) and check it before rclpy starts
(`arc_tvc_ros.params.check_script_params`). `use_sim_time` (rclpy's own) is true in lockstep.
"""


def render() -> str:
    """The text of docs/parameters.md."""
    out = [HEADER, NODES_INTRO]
    for node, module, cls_name in NODES:
        cls = getattr(importlib.import_module(module), cls_name)
        out.append(f'### `{node}` (`{module}.{cls_name}`)\n')
        out += table(list(node_rows(cls)), 'parameter')
        out.append('')
    out.append('## Parameter files\n')
    out.append('Keys are dotted paths into the YAML file; `a[].b` is key `b` of each entry of '
               'the list `a`, `a.<key>.b` key `b` of each entry of the mapping `a`.\n')
    for spec in FILES:
        rows, path = file_rows(spec)
        where = f'`{_package_path(spec.module, path)}`, ' if path else ''
        out.append(f'### {spec.title} ({where}`{spec.module}.{spec.cls}`)\n')
        if spec.intro:
            out.append(textwrap.fill(spec.intro, 99) + '\n')
        out += table(rows, 'key')
        out.append('')
    out.append('### Shipped scenarios (`arc_tvc_sim/data/scenarios/*.yaml`)\n')
    out += scenario_table()
    out.append('')
    out.append('### Shipped sweep specs (`arc_tvc_sim/data/sweeps/*.yaml`)\n')
    out += sweep_table()
    out.append('')
    return '\n'.join(out)


def sweep_table() -> list[str]:
    from arc_tvc_core.config import from_mapping
    from arc_tvc_sim.core.sweep import SweepSpec, sweep_dir

    lines = ['| name | base | configs | grid | samples | envelope | description |',
             '| --- | --- | --- | --- | --- | --- | --- |']
    for path in sorted(sweep_dir().glob('*.yaml')):
        spec = from_mapping(SweepSpec, read_yaml(path), str(path))
        grid = ', '.join(f'{k} ({len(v) if isinstance(v, list) else len(v["factor"])})'
                         for k, v in spec.grid.items()) or '-'
        env = spec.envelope
        env = (f'{fmt(env.speed_kmh)} km/h every {fmt(env.step_kmh)}, to '
               f'{fmt(env.resolution_kmh)}' if env else '-')
        lines.append(f'| `{spec.name}` | `{spec.base}` | {len(spec.configs)} | {grid} | '
                     f'{spec.monte_carlo.samples} | {env} | {cell(spec.description)} |')
    return lines


def undocumented() -> list[str]:
    """Every parameter without a description (node parameters and file keys)."""
    missing = []
    for node, module, cls_name in NODES:
        cls = getattr(importlib.import_module(module), cls_name)
        missing += [f'{node}: {r.key}' for r in node_rows(cls) if not r.description]
    for spec in FILES:
        missing += [f'{spec.cls}: {r.key}' for r in file_rows(spec)[0] if not r.description]
    return missing
