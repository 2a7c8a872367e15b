"""Which pixel cells of a plate's columns are typed: the same answer whether the column is all
empty (a book measured on no scan, the quick way) or holds anything else."""

from __future__ import annotations

import numpy as np
import pytest

from app.gui.plates.stage import table_marks, typed_cells
from core.book.rows import BookRows


@pytest.mark.parametrize("cells, typed", [
    (["", "", ""], [False, False, False]),
    ([], []),
    (["", None, "12.5", " ", ""], [False, False, True, True, False]),
    ([None, None], [False, False]),
    (["".join([]), "a"[1:]], [False, False]),  # empty strings made at run time
    ([0.0, "", float("nan")], [True, False, True]),  # a number is a typed cell
])
def test_typed_cells(cells, typed):
    assert typed_cells(cells).tolist() == typed
    assert typed_cells(cells).dtype == np.bool_


def test_the_marks_of_a_big_book_with_no_pixels_and_with_a_few():
    n = 200_000
    table = BookRows({"point": [f"P{i}" for i in range(n)], "u": [""] * n, "v": [""] * n})
    assert table_marks(table) == []
    table.set(7, "u", "101.5")
    table.set(7, "v", "202.25")
    table.set(9, "u", "5")  # u without v: no mark
    marks = table_marks(table)
    assert [(m.name, m.u, m.v) for m in marks] == [("P7", 101.5, 202.25)]
