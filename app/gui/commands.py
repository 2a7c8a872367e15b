"""QUndoCommands that only wrap the pure commands of ``app.model``."""

from __future__ import annotations

from PySide6.QtGui import QUndoCommand

from app.model import InsertRows, RemoveRows, SetCells, SetProject


def describe(command) -> str:
    if isinstance(command, SetCells):
        n = len(command.changes)
        if n == 1:
            row, col = command.changes[0][:2]
            return f"edit {command.station} row {row + 1} {col}"
        return f"edit {n} cells of {command.station}"
    if isinstance(command, InsertRows):
        return f"insert {command.count} row(s) into {command.station}"
    if isinstance(command, RemoveRows):
        return f"delete {command.count} row(s) of {command.station}"
    if isinstance(command, SetProject):
        return f"set {command.key}"
    return type(command).__name__


class DocumentCommand(QUndoCommand):
    """Runs ``command`` through the table model of its station (for the view signals), or on the
    document for project values; ``changed`` is called after every do and undo."""

    def __init__(self, command, window, parent=None):
        super().__init__(describe(command), parent)
        self.command = command
        self.window = window

    def _run(self, undo: bool) -> None:
        station = getattr(self.command, "station", None)
        if station is not None:
            self.window.table_models[station].run(self.command, undo)
        else:
            self.window.document.apply(self.command, undo)
        self.window.document_changed(self.command)

    def redo(self):
        self._run(False)

    def undo(self):
        self._run(True)
