"""Undoable edits of the control points' coordinates (fb.objects.table, §10), Qt-free.

Like ``app.model``'s commands: ``do(fb)`` and ``undo(fb)``; cells are typed text, never
converted. ``undo_text`` is what the Undo menu says (the window sets it, translated).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from core.base.table import Table, concat
from core.book.stations import COORDINATES, empty_coordinates

COORD_COLUMNS = ("point", *COORDINATES)


@dataclass
class SetCoordinate:
    """One typed cell of the coordinates table."""

    row: int
    column: str
    old: str
    new: str
    undo_text: str = field(default="", compare=False)

    def do(self, fb) -> None:
        fb.objects.table = _table(fb)
        fb.objects.table.at[self.row, self.column] = self.new

    def undo(self, fb) -> None:
        fb.objects.table = _table(fb)
        fb.objects.table.at[self.row, self.column] = self.old


@dataclass
class InsertCoordinateRows:
    row: int
    count: int = 1
    undo_text: str = field(default="", compare=False)

    def do(self, fb) -> None:
        t = _table(fb)
        fb.objects.table = concat([t.iloc[:self.row], empty_coordinates(self.count),
                                   t.iloc[self.row:]])
        fb.objects.lines = []  # rows moved: the file's line numbers no longer apply

    def undo(self, fb) -> None:
        t = _table(fb)
        fb.objects.table = t.without(range(self.row, self.row + self.count))


@dataclass
class RemoveCoordinateRows:
    row: int
    count: int = 1
    removed: Table | None = None
    undo_text: str = field(default="", compare=False)

    def do(self, fb) -> None:
        t = _table(fb)
        self.removed = t.iloc[self.row:self.row + self.count].copy()
        fb.objects.table = t.without(range(self.row, self.row + self.count))
        fb.objects.lines = []

    def undo(self, fb) -> None:
        t = _table(fb)
        fb.objects.table = concat([t.iloc[:self.row], Table(self.removed), t.iloc[self.row:]])


def _table(fb) -> Table:
    t = fb.objects.table
    for c in COORD_COLUMNS:  # a table read from an old project may lack a column
        if c not in t:
            t[c] = [""] * len(t)
    return t.select(COORD_COLUMNS)


COMMANDS = (SetCoordinate, InsertCoordinateRows, RemoveCoordinateRows)
