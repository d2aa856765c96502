"""docs/equations.md names, for every equation of the paper, code that exists.

Every dotted name the document gives (``module.function``, ``module.Class.method``,
``module.Class.attribute``) must import, and the equation tables must list each of the paper's
32 equations exactly once.
"""

import importlib
import re
from pathlib import Path

import pytest

DOC = Path(__file__).resolve().parents[1] / 'docs' / 'equations.md'
NAME = re.compile(r'`(arc_tvc_\w+(?:\.\w+)+)`')


def table_rows(text: str) -> list[list[str]]:
    r"""Cells of every markdown table row (``\|`` inside a cell is not a separator)."""
    rows = []
    for line in text.splitlines():
        if line.startswith('|') and not set(line) <= set('|- '):
            rows.append([c.strip() for c in re.split(r'(?<!\\)\|', line)[1:-1]])
    return rows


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


def test_every_paper_equation_is_listed_once_with_what_implements_it():
    numbered = [row for row in table_rows(DOC.read_text()) if row[0].isdigit()]
    assert sorted(int(row[0]) for row in numbered) == list(range(1, 33))
    for row in numbered:
        assert NAME.search(row[2]) or row[2].lower().startswith('none'), row


@pytest.mark.parametrize('name', sorted(set(NAME.findall(DOC.read_text()))))
def test_every_named_function_exists(name):
    assert resolve(name) is not None


def test_a_misspelt_name_is_not_found():
    with pytest.raises(AttributeError):
        resolve('arc_tvc_core.limits.stability_indexx')
