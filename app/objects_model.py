"""Undoable edits of the control points' coordinates (fb.objects.table, §10), Qt-free.

Like ``app.model``'s commands: ``do(fb)`` and ``undo(fb)``; cells are typed text, never
converted. ``undo_text`` is what the Undo menu says (the window sets it, translated).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import ClassVar

from core.book.rows import BookRows
from core.book.stations import COORDINATE_COLUMNS, empty_coordinates

COORD_COLUMNS = COORDINATE_COLUMNS  # the columns the coordinates table shows, in order


@dataclass
class SetCoordinate:
    """One typed cell of the coordinates table."""

    row: int
    column: str
    old: str
    new: str
    undo_text: str = field(default="", compare=False)
    changes: ClassVar[str] = "coordinates"  # the document's event after it

    def do(self, fb) -> None:
        fb.objects.table.set(self.row, self.column, self.new)

    def undo(self, fb) -> None:
        fb.objects.table.set(self.row, self.column, self.old)


@dataclass
class InsertCoordinateRows:
    row: int
    count: int = 1
    undo_text: str = field(default="", compare=False)
    changes: ClassVar[str] = "coordinates"

    def do(self, fb) -> None:
        fb.objects.table.insert(self.row, empty_coordinates(self.count))
        fb.objects.lines = []  # rows moved: the file's line numbers no longer apply

    def undo(self, fb) -> None:
        fb.objects.table.remove(self.row, self.count)


@dataclass
class RemoveCoordinateRows:
    row: int
    count: int = 1
    removed: BookRows | None = None
    undo_text: str = field(default="", compare=False)
    changes: ClassVar[str] = "coordinates"

    def do(self, fb) -> None:
        self.removed = fb.objects.table.remove(self.row, self.count)
        fb.objects.lines = []

    def undo(self, fb) -> None:
        assert self.removed is not None  # done before undone
        fb.objects.table.insert(self.row, self.removed.copy())


COMMANDS = (SetCoordinate, InsertCoordinateRows, RemoveCoordinateRows)
