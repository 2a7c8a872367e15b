"""A book's copy shares the columns' lists until one of the two writes: every way of writing
(a cell, a column, rows inserted, removed or appended) changes that copy only, whichever of the
two writes, and a second copy of a written book shares again."""

from __future__ import annotations

import pytest

from core.book.rows import BookRows


def _book():
    return BookRows({"point": ["1", "2", "3"], "x": ["1.5", "", "3.25"],
                     "use": [True, True, False]})


WRITES = {
    "set": lambda b: b.set(1, "x", "9"),
    "set_column": lambda b: b.set_column("x", ["a", "b", "c"]),
    "insert": lambda b: b.insert(1, BookRows({"point": ["new"]})),
    "remove": lambda b: b.remove(0, 2),
    "append": lambda b: b.append({"point": "4"}),
}


@pytest.mark.parametrize("how", list(WRITES))
@pytest.mark.parametrize("side", ["original", "copy"])
def test_a_write_to_either_copy_leaves_the_other_as_it_was(how, side):
    original = _book()
    copy = original.copy()
    assert copy == original
    written, other = (original, copy) if side == "original" else (copy, original)
    WRITES[how](written)
    assert other == _book()
    assert written != _book()
    written.set(0, "point", "again")  # its own lists now: written as often as need be
    assert other == _book() and written.get(0, "point") == "again"


def test_a_copy_of_a_copy_and_of_a_written_book_share_and_part_again():
    book = _book()
    first = book.copy()
    book.set(0, "x", "7")
    second = book.copy()
    third = second.copy()
    third.set(2, "x", "8")
    assert first.get(0, "x") == "1.5" and second.get(0, "x") == "7"
    assert book.get(2, "x") == second.get(2, "x") == "3.25" and third.get(2, "x") == "8"
    assert third.get(0, "x") == "7"


def test_a_column_read_from_a_copy_is_a_new_list_and_cells_are_the_same():
    book = _book()
    copy = book.copy()
    column = copy.column("x")
    column[0] = "changed"  # a new list: changes no row
    assert copy.get(0, "x") == book.get(0, "x") == "1.5"
    assert list(copy.cells("point")) == ["1", "2", "3"]
