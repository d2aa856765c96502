"""docs/parameters.md is the generator's output from the code, and every parameter is described.

The tables are generated (scripts/param_docs) from the parameter dataclasses, their fields'
descriptions and the shipped files' comments; here the committed file is compared with a fresh
rendering, so a renamed field, a changed default or a new parameter fails until the file is
regenerated.
"""

from dataclasses import dataclass
from pathlib import Path

from arc_tvc_tools.param_docs import OUTPUT, field_comments, render, undocumented, yaml_comments

ROOT = Path(__file__).resolve().parents[1]


def test_the_committed_parameter_tables_equal_the_generators_output():
    committed = (ROOT / OUTPUT).read_text()
    assert committed == render(), f'{OUTPUT} is stale: run scripts/param_docs'


def test_every_node_parameter_and_file_key_has_a_description():
    assert undocumented() == []


@dataclass(frozen=True)
class _Example:
    # A standalone comment describes no field.
    plain: float = 1.0
    commented: float = 2.0      # m, the first line
                                # and its continuation
    after: int = 3              # own comment


def test_field_comments_are_the_inline_comments_with_their_continuation_lines():
    assert field_comments(_Example) == {'commented': 'm, the first line and its continuation',
                                        'after': 'own comment'}


def test_yaml_comments_are_read_per_key_path(tmp_path):
    file = tmp_path / 'p.yaml'
    file.write_text('# header\n'
                    'a: 1          # the a\n'
                    'b:            # the block\n'
                    '  c: [1, 2]   # in the block\n'
                    '              # continued\n'
                    '  d: x\n')
    assert yaml_comments(file) == {('a',): 'the a', ('b',): 'the block',
                                   ('b', 'c'): 'in the block continued'}
