"""The changes behind the tables' edit gestures (clear, fill, use, delete), worked out from a
station's table; the window turns them into undoable commands. No Qt here."""

from __future__ import annotations

from collections.abc import Iterable

from core.book.cells import parse_use
from core.book.fieldbook import BOOK_COLUMNS
from core.book.rows import BookRows

Change = tuple[int, str, object, object]  # row, column, old value, new value


def clear_changes(table: BookRows, cells: Iterable[tuple[int, int]]) -> list[Change]:
    """Delete on selected cells: typed text goes, the Use tick and the kind stay."""
    return [(r, BOOK_COLUMNS[c], table.get(r, BOOK_COLUMNS[c]), "") for r, c in cells
            if c < len(BOOK_COLUMNS) and BOOK_COLUMNS[c] != "use"
            and table.get(r, BOOK_COLUMNS[c]) != ""]


def fill_changes(table: BookRows, cells: Iterable[tuple[int, int]],
                 text: str) -> list[Change]:
    """One pasted value into every selected cell (a Use cell takes it only if it reads as one)."""
    changes: list[Change] = []
    for r, c in cells:
        if c >= len(BOOK_COLUMNS):
            continue  # the kind is read off the row
        col = BOOK_COLUMNS[c]
        new: object
        if col == "use":
            try:
                new = parse_use(text)
            except ValueError:
                continue
        else:
            new = text.strip()
        if table.get(r, col) != new:
            changes.append((r, col, table.get(r, col), new))
    return changes


def use_changes(table: BookRows, rows: Iterable[int], use: bool) -> list[Change]:
    """Rows (un)used; rows already so, or not found (-1), are left out."""
    return [(r, "use", bool(table.get(r, "use")), use) for r in rows
            if r >= 0 and bool(table.get(r, "use")) != use]


def row_blocks(rows: Iterable[int]) -> list[tuple[int, int]]:
    """Sorted rows as contiguous (start, count) blocks, bottom block first, so deleting them
    in this order keeps the row numbers of the blocks still to go right."""
    blocks: list[list[int]] = []
    for r in sorted(set(rows)):
        if blocks and r == blocks[-1][0] + blocks[-1][1]:
            blocks[-1][1] += 1
        else:
            blocks.append([r, 1])
    return [(start, count) for start, count in reversed(blocks)]
