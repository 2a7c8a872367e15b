"""What the field-book tables' gestures do to the book — paste, clear, fill, (un)use, insert and
delete rows — each as one undo step handed to the window's ``push`` / ``push_group``.

A collaborator of the window: it is given the station models and views, the two ways onto the
undo stack and where the keyboard focus is; it remembers the table last used.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from typing import Any

from PySide6.QtCore import QCoreApplication
from PySide6.QtWidgets import QWidget

from app.gui.book import table_edits
from app.gui.book.commands import table_name
from app.gui.book.fieldbook_table import FieldBookTableModel
from app.gui.book.fieldbook_view import FieldBookView
from app.i18n import current_language
from app.model import InsertRows, RemoveRows, SetCells
from core.base.messages import text as words
from core.base.vocab import STATIONS

translate = QCoreApplication.translate


class TableGestures:
    def __init__(self, models: dict[str, FieldBookTableModel], views: dict[str, FieldBookView],
                 push: Callable[[Any], None],
                 push_group: Callable[[Callable[[], str], Sequence[Any]], None],
                 focus: Callable[[], QWidget | None]) -> None:
        self.models, self.views = models, views
        self.push, self.push_group, self.focus = push, push_group, focus
        self.last_station = STATIONS[0]  # the table last used: Insert and Delete rows act on it

    def connect(self, st: str) -> None:
        """The gestures of station ``st``'s view."""
        model, view = self.models[st], self.views[st]
        view.paste_requested.connect(lambda top, left, text: self.paste(st, top, left, text))
        view.clear_requested.connect(lambda cells: self.clear_cells(st, cells))
        view.append_requested.connect(lambda: self.push(InsertRows(st, len(model.table), 1)))
        view.focused.connect(lambda: setattr(self, "last_station", st))
        view.fill_requested.connect(lambda cells, text: self.fill_cells(st, cells, text))
        view.use_requested.connect(lambda rows, on: self.set_use(st, rows, on))
        view.insert_requested.connect(lambda: self._on_table(st, self.insert_row))
        view.delete_requested.connect(lambda: self._on_table(st, self.delete_rows))

    def focused_station(self) -> str:
        """The table that has focus (its cell editor too), else the one last used."""
        focus = self.focus()
        for st, view in self.views.items():
            if focus is not None and (focus is view or view.isAncestorOf(focus)):
                return st
        return self.last_station

    def _on_table(self, station: str, action: Callable[[str], None]) -> None:
        self.last_station = station
        action(station)

    def paste(self, station: str, top: int, left: int, text: str) -> None:
        model = self.models[station]
        cells, extra = model.paste_changes(top, left, text)
        if not cells.changes and not extra:
            return
        commands = [InsertRows(station, len(model.table), extra)] if extra else []
        self.push_group(lambda: translate("MainWindow", "paste into %1")
                        .replace("%1", table_name(station)), [*commands, cells])

    def clear_cells(self, station: str, cells: Iterable[tuple[int, int]]) -> None:
        changes = table_edits.clear_changes(self.models[station].table, cells)
        if changes:
            self.push(SetCells(station, changes))

    def fill_cells(self, station: str, cells: Iterable[tuple[int, int]], text: str) -> None:
        """One pasted value into every selected cell: one undo step."""
        changes = table_edits.fill_changes(self.models[station].table, cells, text)
        if changes:
            self.push(SetCells(station, changes))

    def set_use(self, station: str, rows: Iterable[int], use: bool) -> None:
        changes = table_edits.use_changes(self.models[station].table, rows, use)
        if changes:
            self.push(SetCells(station, changes))

    def use_points(self, points: Iterable[tuple[str, str]], use: bool) -> None:
        """(Un)use points named in the results, in their field books: one undo step."""
        points = list(points)
        commands = []
        for st in STATIONS:
            model = self.models[st]
            rows = [model.row_of_point(p) for s, p in points if s == st]
            changes = table_edits.use_changes(model.table, rows, use)
            if changes:
                commands.append(SetCells(st, changes))
        self.push_group(lambda: translate("MainWindow", "use of %1 point(s)").replace(
            "%1", str(sum(len(c.changes) for c in commands))), commands)

    def insert_row(self, station: str | None = None) -> None:
        st = station or self.focused_station()
        cur = self.views[st].currentIndex()
        row = cur.row() if cur.isValid() else len(self.models[st].table)
        self.push(InsertRows(st, row, 1))

    def delete_rows(self, station: str | None = None) -> None:
        st = station or self.focused_station()
        view = self.views[st]
        rows = {i.row() for i in view.selectedIndexes()} or (
            {view.currentIndex().row()} if view.currentIndex().isValid() else set())
        if not rows:
            return
        n = len(rows)
        self.push_group(
            lambda: words("count.rows_deleted", current_language(), n=n, table=table_name(st)),
            [RemoveRows(st, start, count) for start, count in table_edits.row_blocks(rows)])
