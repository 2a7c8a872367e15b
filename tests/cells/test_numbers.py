"""One grammar of a plain number: every reader of a number cell takes the same texts."""

import pytest

from app.model import _bare_number
from core import fastparse, stations
from core.angles import parse_angle
from core.cells import parse_number
from core.errors import AngleError, CellError
from core.numbers import is_plain, typed

PLAIN = ["0", "-56.83", "+1", ".5", "5.", "1e3", "-2.5E-3", "007", "1.e2"]
NOT_PLAIN = ["", "-", ".", "e3", "1e", "1..2", "1.2.3", "--1", "+-1", "0x10", "1_000", "inf",
             "nan", "١٢", "1e3.5", "½"]
TYPED = {" -56,83 ": -56.83, "\u22121.5": -1.5, "3,25": 3.25, " 7 ": 7.0}


@pytest.mark.parametrize("text", PLAIN)
def test_a_plain_number_is_read_by_every_reader(text):
    assert is_plain(text)
    value = float(text)
    assert parse_number(text) == value
    assert stations._number(text) == value
    assert fastparse._number(text) == value
    assert parse_angle(text, "deg") == value
    assert _bare_number(text)


@pytest.mark.parametrize("text", NOT_PLAIN)
def test_what_is_not_a_plain_number_is_refused_by_every_reader(text):
    assert not is_plain(typed(text))
    assert fastparse._number(text) is None  # the slow path then says what is wrong
    with pytest.raises(CellError):
        parse_number(text)
    with pytest.raises(ValueError):
        stations._number(text)
    assert not _bare_number(text)


@pytest.mark.parametrize(("text", "value"), TYPED.items())
def test_what_a_person_types_is_brought_to_the_grammar(text, value):
    assert not is_plain(text) and is_plain(typed(text))
    assert parse_number(text) == value == stations._number(text)
    assert _bare_number(text)


def test_an_angle_takes_the_grammar_of_its_number():
    for text in NOT_PLAIN[1:6]:
        with pytest.raises(AngleError):
            parse_angle(text, "deg")


def test_a_field_book_cell_may_group_thousands_with_spaces():
    """Only a cell of its own: station coordinates are E N H separated by spaces."""
    assert parse_number("12 345.6") == 12345.6
    with pytest.raises(ValueError):
        stations._number("12 345.6")
