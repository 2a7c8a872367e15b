"""One grammar of a plain number: every reader of a number cell takes the same texts."""

import pytest

from app.angle_unit import angle_unit_changes
from core.base.angles import parse_angle
from core.base.errors import AngleError, CellError
from core.base.numbers import is_plain, typed
from core.book.cells import parse_number
from core.book.fastparse import parse_column
from core.book.fieldbook import FieldBook, Settings, empty_table
from core.book.stations import parse_stations

PLAIN = ["0", "-56.83", "+1", ".5", "5.", "1e3", "-2.5E-3", "007", "1.e2"]
NOT_PLAIN = ["", "-", ".", "e3", "1e", "1..2", "1.2.3", "--1", "+-1", "0x10", "1_000", "inf",
             "nan", "١٢", "1e3.5", "½"]
TYPED = {" -56,83 ": -56.83, "\u22121.5": -1.5, "3,25": 3.25, " 7 ": 7.0}


def _station(text):
    """The E of station L as the header key reads it, or None with its problem."""
    st, problems = parse_stations({"station_L": f"{text} 0 0", "station_R": "1 2 3"}, 0.0)
    return (None, problems) if st is None else (float(st.L[0]), problems)


def _fast(column, text):
    values, errors = parse_column(column, [text], Settings())
    return values[0], errors


def _switched(text):
    """Whether switching the angle unit to gon converts the cell (a bare number) or keeps it."""
    table = empty_table(1)
    table.set(0, "lam", text)
    return bool(angle_unit_changes(FieldBook({"L": table}), "deg", "gon"))


@pytest.mark.parametrize("text", PLAIN)
def test_a_plain_number_is_read_by_every_reader(text):
    assert is_plain(text)
    value = float(text)
    assert parse_number(text) == value
    assert _station(text) == (value, [])
    assert _fast("x", text) == (value, {})
    assert parse_angle(text, "deg") == value
    assert _switched(text)


@pytest.mark.parametrize("text", NOT_PLAIN)
def test_what_is_not_a_plain_number_is_refused_by_every_reader(text):
    assert not is_plain(typed(text))
    with pytest.raises(CellError):
        parse_number(text)
    value, errors = _fast("x", text)
    assert value is None and list(errors) == [0]
    if text.strip():  # a blank E is a missing coordinate, said otherwise
        assert _station(text)[0] is None
    assert not _switched(text)


@pytest.mark.parametrize(("text", "value"), TYPED.items())
def test_what_a_person_types_is_brought_to_the_grammar(text, value):
    assert not is_plain(text) and is_plain(typed(text))
    assert parse_number(text) == value
    assert _switched(text)


def test_an_angle_takes_the_grammar_of_its_number():
    for text in NOT_PLAIN[1:6]:
        with pytest.raises(AngleError):
            parse_angle(text, "deg")


def test_a_field_book_cell_may_group_thousands_with_spaces():
    """Only a cell of its own: station coordinates are E N H separated by spaces."""
    assert parse_number("12 345.6") == 12345.6
    assert _station("12 345.6")[0] is None
