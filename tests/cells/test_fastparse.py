"""The column reader gives, cell for cell, exactly what parse_cell gives: value and message."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from core.book.cells import parse_cell
from core.book.fastparse import parse_column
from core.book.fieldbook import COLUMNS, Settings

CELLS = ["12", "-12.5", "+3", ".5", "5.", "1e3", "1e999", "-0", "330°51'29.5\"", "-9°50'20.1\"",
         "12°60'00\"", "12°30'60.0\"", "12°30′15″", " 12 ", "12,5", "12 30 15", "abc", "", "nan",
         "inf", "100g", "95", "-95", "179", "0", "12°", "1.5°30'", "\u221212.5", None, math.nan,
         12.5, 7, True, "1\x1b[2J", "P 1", "  P2  ", "a\nb", "yes", "нет", "maybe", "1", "0"]
SETTINGS = [Settings(), Settings(angle_unit="gon"), Settings(vertical="zenith"),
            Settings(angle_unit="deg")]


def _reference(column, text, s):
    try:
        return parse_cell(column, text, s), None
    except ValueError as exc:
        return None, str(exc)


def _check(column, texts, s):
    values, errors = parse_column(column, texts, s)
    for i, text in enumerate(texts):
        value, message = _reference(column, text, s)
        if message is None:
            assert i not in errors and values[i] == value, (column, text)
            assert type(values[i]) is type(value)
        else:
            assert str(errors[i]) == message, (column, text)


@pytest.mark.parametrize("s", SETTINGS)
@pytest.mark.parametrize("column", COLUMNS)
def test_known_cells_read_as_parse_cell_reads_them(column, s):
    _check(column, CELLS, s)


@settings(max_examples=300, deadline=None)
@given(st.lists(st.one_of(
    st.text(alphabet="0123456789.,+-eE °'\"′″g", max_size=12),
    st.floats(-400, 400).map(repr),
    st.tuples(st.integers(-400, 400), st.integers(0, 70), st.floats(0, 70)).map(
        lambda t: f"{t[0]}°{t[1]:02d}'{t[2]:04.1f}\""),
), max_size=20), st.sampled_from(["lam", "beta", "x", "z"]), st.sampled_from(SETTINGS))
def test_any_cells_read_as_parse_cell_reads_them(texts, column, s):
    _check(column, texts, s)
