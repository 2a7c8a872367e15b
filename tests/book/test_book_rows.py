"""A station's rows of typed cells (core.book.rows.BookRows): what the readers, the parsers and the
undo commands do with a field book, and DataFrames only at the boundary."""

import pandas as pd
import pytest

from core.book.fieldbook import BOOK_COLUMNS, FieldBook, empty_table
from core.book.rows import BookRows
from tests.synthetic.synth import synthetic_pair


def _rows():
    return BookRows({"point": ["1", "A 2", "Щ3"], "x": ["1.5", "-2,25", ""],
                     "use": [True, False, True]})


def test_cells_are_read_and_written_as_typed():
    t = _rows()
    assert len(t) == 3 and t.columns == ("point", "x", "use") and "x" in t and "E" not in t
    assert t.get(1, "x") == "-2,25" and t.get(1, "use") is False
    t.set(2, "x", 7)  # a spreadsheet's number stays a number: nothing is converted here
    assert t.column("x") == ["1.5", "-2,25", 7] and t.row(2) == {"point": "Щ3", "x": 7,
                                                                "use": True}
    assert list(t.records())[0] == {"point": "1", "x": "1.5", "use": True}


def test_a_column_read_is_a_copy_and_a_copy_is_deep():
    t = _rows()
    cells = t.column("point")
    cells[0] = "changed"
    c = t.copy()
    c.set(0, "point", "other")
    assert t.get(0, "point") == "1" and c != t and t.copy() == t


def test_rows_go_in_and_out_in_place_and_come_back():
    t = _rows()
    before = t.copy()
    t.insert(1, BookRows.blank(("point", "x"), 2))  # ``use`` it lacks: used, as a blank row
    assert t.column("point") == ["1", "", "", "A 2", "Щ3"]
    assert t.column("use") == [True, True, True, False, True]
    removed = t.remove(1, 2)
    assert t == before and len(removed) == 2 and removed.column("x") == ["", ""]
    t.insert(len(t), removed)
    t.append({"point": "P9"})
    assert len(t) == 6 and t.row(5) == {"point": "P9", "x": "", "use": True}
    assert t.take([5, 0]).column("point") == ["P9", "1"]


@pytest.mark.parametrize("call", [lambda t: t.get(3, "x"), lambda t: t.get(-1, "x"),
                                  lambda t: t.set(0, "E", "1"), lambda t: t.remove(2, 2),
                                  lambda t: t.insert(4, BookRows()),
                                  lambda t: t.append({"kind": "new"}),
                                  lambda t: t.set_column("x", ["1"])])
def test_a_slip_is_refused_not_guessed(call):
    """No counting from the end, no column made up by a typo, no short column."""
    t = _rows()
    with pytest.raises((IndexError, KeyError, ValueError)):
        call(t)
    assert t == _rows()


def test_dataframes_only_at_the_boundary():
    fb, _ = synthetic_pair(1, 5)
    frame = fb.stations["L"].to_frame()
    assert isinstance(frame, pd.DataFrame) and frame["use"].dtype == bool
    assert list(frame.columns) == list(BOOK_COLUMNS)
    other = FieldBook({"L": frame})  # a library user's DataFrame becomes rows
    assert isinstance(other.stations["L"], BookRows) and other.stations["L"] == fb.stations["L"]
    other.stations.update({"R": frame[["point", "lam", "beta", "x", "z"]]})
    assert other.stations["R"].columns == BOOK_COLUMNS  # every column a station's book has
    assert other.stations["R"].column("use") == [True] * 5
    other.objects.table = pd.DataFrame({"point": ["K"], "E": ["1"], "N": ["2"]})
    assert other.objects.table.get(0, "E") == "1" and other.objects.table.get(0, "H") == ""
    assert empty_table(2) == BookRows.blank(BOOK_COLUMNS, 2)
