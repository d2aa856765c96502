"""Strict loading of YAML mappings into frozen dataclasses.

Every parameter set of the stack (vehicle, tire, actuators, controllers, scenarios, node
parameters) is a frozen dataclass filled by :func:`from_mapping`, so that a typo, a wrong type or
an out-of-range value is rejected with one line naming the file and the key, before anything
runs. YAML itself is read by :func:`read_yaml`: UTF-8 only, duplicate keys rejected, syntax
errors as one line ``file:line:column: what``.
"""

from __future__ import annotations

import dataclasses
import math
import types
import typing
from pathlib import Path
from typing import Any, TypeVar

import yaml

T = TypeVar('T')


class ConfigError(ValueError):
    """A parameter file or mapping is malformed; the message names the source and the key.

    ``str(error)`` is one line: ``'<source>: <key>: <message>'`` (``'<source>: <message>'``
    when ``key`` is empty, e.g. a source that is already ``file:line:column``).
    """

    def __init__(self, source: str, key: str, message: str) -> None:
        self.source = source
        self.key = key
        self.message = message
        super().__init__(f'{source}: {key}: {message}' if key else f'{source}: {message}')


class _StrictLoader(yaml.SafeLoader):
    """PyYAML's safe loader that refuses duplicate keys (PyYAML keeps the last silently).

    Every error it can meet carries the position of the node: a value PyYAML's constructors
    cannot make (an integer of more than 4300 digits, the 13th month of a date) and an alias
    to a node that contains it (a structure without end) are marked errors too.
    """

    def __init__(self, stream) -> None:
        super().__init__(stream)
        self._open_anchors: set[str] = set()

    def compose_node(self, parent, index):
        if self.check_event(yaml.AliasEvent):
            event = self.peek_event()
            if event.anchor in self._open_anchors:
                raise yaml.composer.ComposerError(
                    None, None, f'alias *{event.anchor} inside the node it names',
                    event.start_mark)
        return super().compose_node(parent, index)

    def compose_sequence_node(self, anchor):
        return self._composing(anchor, super().compose_sequence_node)

    def compose_mapping_node(self, anchor):
        return self._composing(anchor, super().compose_mapping_node)

    def _composing(self, anchor, compose):
        self._open_anchors.add(anchor)
        try:
            return compose(anchor)
        finally:
            self._open_anchors.discard(anchor)

    def construct_object(self, node, deep=False):
        try:
            return super().construct_object(node, deep)
        except (ValueError, TypeError, OverflowError) as exc:
            if isinstance(exc, yaml.YAMLError):
                raise
            raise yaml.constructor.ConstructorError(
                None, None, f'cannot read {node.value!r:.40}: {str(exc).splitlines()[0]}'
                if isinstance(node, yaml.ScalarNode) else str(exc).splitlines()[0],
                node.start_mark) from exc


def _construct_mapping(loader: _StrictLoader, node: yaml.MappingNode, deep: bool = False):
    loader.flatten_mapping(node)
    seen: dict[Any, yaml.Node] = {}
    for key_node, _ in node.value:
        key = loader.construct_object(key_node, deep=True)
        try:
            hash(key)
        except TypeError:
            raise yaml.constructor.ConstructorError(
                None, None, f'unhashable key {key!r}', key_node.start_mark) from None
        if key in seen:
            raise yaml.constructor.ConstructorError(
                None, None, f'duplicate key {key!r} (first at line '
                f'{seen[key].start_mark.line + 1})', key_node.start_mark)
        seen[key] = key_node
    return loader.construct_mapping(node, deep=deep)


_StrictLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)


def parse_yaml(text: str, source: str) -> Any:
    """Parse YAML ``text`` strictly; errors are one :class:`ConfigError` line.

    The error names ``source:line:column`` of the problem (1-based) and what is wrong, without
    PyYAML's multi-line context.
    """
    try:
        return yaml.load(text, Loader=_StrictLoader)  # noqa: S506 - a SafeLoader subclass
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        where = f'{source}:{mark.line + 1}:{mark.column + 1}' if mark else source
        what = exc.problem or exc.context or 'invalid YAML'
        raise ConfigError(where, '', f'invalid YAML: {what}') from exc
    except yaml.YAMLError as exc:
        raise ConfigError(source, '', f'invalid YAML: {exc}'.splitlines()[0]) from exc
    except RecursionError as exc:
        raise ConfigError(source, '', 'invalid YAML: nested too deeply') from exc


def read_yaml(path: str | Path) -> dict[str, Any]:
    """Read a YAML file (UTF-8) that must hold a mapping at its top level.

    Raises
    ------
    ConfigError
        The file cannot be read, is not UTF-8, is not valid YAML (with line and column), has a
        duplicate key, or does not hold a mapping.
    """
    path = Path(path)
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise ConfigError(str(path), '', f'cannot be read ({exc.strerror})') from exc
    try:
        text = raw.decode('utf-8')
    except UnicodeDecodeError as exc:
        line = raw[:exc.start].count(b'\n') + 1
        raise ConfigError(f'{path}:{line}', '', f'not UTF-8 text (byte 0x{raw[exc.start]:02x} '
                          f'at offset {exc.start})') from exc
    data = parse_yaml(text, str(path))
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise ConfigError(str(path), '', 'must hold a mapping of keys to values')
    return data


def _short(value: Any, limit: int = 60) -> str:
    """``repr(value)``, cut to ``limit`` characters (a 400-digit number, a long string)."""
    try:
        text = repr(value)
    except ValueError:   # an integer beyond Python's 4300 digits for str()
        return f'an integer of {value.bit_length()} bits'
    return text if len(text) <= limit else f'{text[:limit - 5]}...{text[-2:]}'


def _convert(value: Any, hint: Any, source: str, key: str) -> Any:
    origin = typing.get_origin(hint)
    if hint is Any:
        return value
    if origin in (typing.Union, types.UnionType):
        args = typing.get_args(hint)
        if value is None and type(None) in args:
            return None
        options = [arg for arg in args if arg is not type(None)]
        if len(options) == 1:
            # 'X | None': X's own error names the inner key (e.g. an unknown sub-key).
            return _convert(value, options[0], source, key)
        for arg in options:
            try:
                return _convert(value, arg, source, key)
            except ConfigError:
                pass
        raise ConfigError(source, key, f'expected {hint}, got {_short(value)}')
    if dataclasses.is_dataclass(hint):
        if not isinstance(value, dict):
            raise ConfigError(source, key, f'expected a mapping, got {_short(value)}')
        return from_mapping(hint, value, source, prefix=f'{key}.')
    if origin is tuple:
        args = typing.get_args(hint)
        if not isinstance(value, (list, tuple)):
            raise ConfigError(source, key, f'expected a list, got {_short(value)}')
        if len(args) == 2 and args[1] is Ellipsis:
            return tuple(_convert(v, args[0], source, f'{key}[{i}]') for i, v in enumerate(value))
        if len(value) != len(args):
            raise ConfigError(source, key, f'expected {len(args)} values, got {len(value)}')
        return tuple(_convert(v, a, source, f'{key}[{i}]') for i, (v, a) in
                     enumerate(zip(value, args)))
    if origin is typing.Literal:
        choices = typing.get_args(hint)
        if value not in choices:
            raise ConfigError(source, key, f'expected one of {list(choices)}, got {_short(value)}')
        return value
    if hint is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ConfigError(source, key, f'expected a number, got {_short(value)}')
        try:
            number = float(value)
        except OverflowError:   # an integer beyond the float range (1e308)
            number = math.inf
        if not math.isfinite(number):
            raise ConfigError(source, key, f'expected a finite number, got {_short(value)}')
        return number
    if hint is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(source, key, f'expected an integer, got {_short(value)}')
        return value
    if hint is bool:
        if not isinstance(value, bool):
            raise ConfigError(source, key, f'expected true or false, got {_short(value)}')
        return value
    if hint is str:
        if not isinstance(value, str):
            raise ConfigError(source, key, f'expected a string, got {_short(value)}')
        return value
    raise TypeError(f'unsupported field type {hint!r} for {key}')


def from_mapping(cls: type[T], data: dict[str, Any], source: str, prefix: str = '') -> T:
    """Build the frozen dataclass ``cls`` from ``data``, strictly.

    Unknown keys, wrong types and non-finite numbers raise :class:`ConfigError` naming
    ``source`` and the key. Missing keys take the dataclass defaults. After construction the
    dataclass's own ``validate()`` (if any) checks ranges and consistency.
    """
    fields = {f.name: f for f in dataclasses.fields(cls)}
    hints = typing.get_type_hints(cls)
    unknown = sorted(str(k) for k in set(data) - set(fields))
    if unknown:
        raise ConfigError(source, prefix + unknown[0],
                          f'unknown key (known keys: {", ".join(sorted(fields))})')
    kwargs = {}
    for name, value in data.items():
        kwargs[name] = _convert(value, hints[name], source, prefix + name)
    missing = [n for n, f in fields.items() if n not in kwargs and
               f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING]
    if missing:
        raise ConfigError(source, prefix + missing[0], 'is required')
    obj = cls(**kwargs)
    validate = getattr(obj, 'validate', None)
    if validate is not None:
        try:
            validate()
        except ConfigError:
            raise
        except ValueError as exc:
            # validate() raises ValueError('<field>: <message>'); re-raise with the source.
            key, _, message = str(exc).partition(': ')
            raise ConfigError(source, prefix + key, message or str(exc)) from exc
    return obj


def load(cls: type[T], path: str | Path) -> T:
    """Read ``path`` (YAML) into the frozen dataclass ``cls`` with :func:`from_mapping`."""
    return from_mapping(cls, read_yaml(path), str(path))


def require(condition: bool, field: str, message: str) -> None:
    """Raise ``ValueError('<field>: <message>')`` unless ``condition``; used by ``validate()``."""
    if not condition:
        raise ValueError(f'{field}: {message}')


def require_range(value: float, field: str, lo: float, hi: float, unit: str = '') -> None:
    """``validate()`` helper: ``lo <= value <= hi``, else ``'<field>: must be in [lo, hi]'``."""
    unit = f' {unit}' if unit else ''
    require(lo <= value <= hi, field, f'must be in [{lo:g}, {hi:g}]{unit}')
