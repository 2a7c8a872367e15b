"""The field-book table model as the window uses it: its edits leave as a signal.

``FieldBookTableModel`` hands each edit command to an ``editor`` callable; here that callable is
the model's own ``edit_requested`` signal (applied at once while nothing listens), so the window
connects the signal to its undo stack instead of reaching into the model (issue 8, part 4).
"""

from __future__ import annotations

from PySide6.QtCore import SIGNAL, QObject, Signal

from app.model import Document

from .fieldbook_table import FieldBookTableModel


class BookTableModel(FieldBookTableModel):
    #: an edit of this station's table, as an undoable command (SetCells, InsertRows, …)
    edit_requested = Signal(object)

    def __init__(self, document: Document, station: str, parent: QObject | None = None) -> None:
        super().__init__(document, station, parent)
        # FieldBookTableModel declares ``editor = None`` untyped (fieldbook_table.py, not
        # annotated yet): mypy takes the attribute's type as None
        self.editor = self._submit  # type: ignore[assignment]

    def _submit(self, command: object) -> None:
        if self.receivers(SIGNAL("edit_requested(PyObject)")):
            self.edit_requested.emit(command)
        else:  # no undo stack listens: applied at once, as the plain model does
            self.run(command)
