"""Mappings of str keys to typed values in parameter files (``dict[str, X]`` fields)."""

from dataclasses import dataclass, field

import pytest

from arc_tvc_core.config import ConfigError, from_mapping


@dataclass(frozen=True)
class Inner:
    lb: float = 0.0


@dataclass(frozen=True)
class Outer:
    weights: dict[str, float] = field(default_factory=dict)
    parts: dict[str, Inner] = field(default_factory=dict)


def test_each_value_of_a_mapping_is_converted_to_its_type():
    obj = from_mapping(Outer, {'weights': {'a': 1, 'b': 2.5}, 'parts': {'x': {'lb': 3}}}, 'f')
    assert obj.weights == {'a': 1.0, 'b': 2.5} and isinstance(obj.weights['a'], float)
    assert obj.parts == {'x': Inner(3.0)}


@pytest.mark.parametrize(('data', 'key', 'what'), [
    ({'weights': [1, 2]}, 'weights', 'expected a mapping'),
    ({'weights': {'a': 'heavy'}}, 'weights.a', 'expected a number'),
    ({'parts': {'x': {'ub': 1}}}, 'parts.x.ub', 'unknown key'),
    ({'weights': {1: 2.0}}, 'weights.1', 'expected a string'),
])
def test_a_malformed_mapping_names_the_entry(data, key, what):
    with pytest.raises(ConfigError) as err:
        from_mapping(Outer, data, 'f.yaml')
    assert str(err.value).startswith(f'f.yaml: {key}: {what}')
