"""The control points' coordinates E, N, H (§10) as an editable table: typed text, undoable,
invalid cells tinted with the problem as tooltip."""

from __future__ import annotations

from PySide6.QtCore import SIGNAL, QAbstractTableModel, QModelIndex, Qt, Signal
from PySide6.QtWidgets import QHBoxLayout, QPushButton, QTableView, QVBoxLayout, QWidget

from app.gui.book.typed_delegate import TypedDelegate
from app.gui.subscribe import subscribe
from app.gui.tints import INVALID
from app.objects_model import (
    COORD_COLUMNS,
    InsertCoordinateRows,
    RemoveCoordinateRows,
    SetCoordinate,
)
from core.base.messages import render
from core.book.stations import parse_coordinates

ROOT = QModelIndex()


class CoordinatesModel(QAbstractTableModel):
    """Edits are emitted as commands (``edit_requested``: the window pushes them on its undo
    stack); with nothing connected, they apply at once. It follows the document's events: its
    own rows changed, a field book's names changed (observed or not), a new book."""

    edit_requested = Signal(object)

    def __init__(self, document, parent=None):
        super().__init__(parent)
        self.document = document
        self.language = "en"
        self.problems: dict[tuple[int, str], str] = {}
        self._check()
        events = document.events
        subscribe(self, events.coordinates, lambda e: self.refresh(e.command))
        subscribe(self, events.book, lambda _e: self.recheck())
        subscribe(self, events.replaced, lambda _e: self.refresh())

    @property
    def table(self):
        return self.document.fieldbook.objects.table

    def _check(self) -> None:
        _, problems = parse_coordinates(self.table)
        self.problems = {(p.row, p.column): render(p.message, self.language) for p in problems}
        names = self.table.cells("point") if len(self.table) else ()
        # every station's names, only when there are coordinates to look up: a set of a
        # 1 000 000-row book's names took 2.4 s at every edit of a book with none
        observed = _observed_names(self.document.fieldbook) if names else set()
        for row, name in enumerate(names):
            name = str(name).strip()
            if name and name not in observed and (row, "point") not in self.problems:
                self.problems[(row, "point")] = self.tr(
                    "No station observes a point of this name: its coordinates are not used")

    def rowCount(self, parent=ROOT):
        return 0 if parent.isValid() else len(self.table)

    def columnCount(self, parent=ROOT):
        return 0 if parent.isValid() else len(COORD_COLUMNS)

    def headerData(self, section, orientation, role=Qt.ItemDataRole.DisplayRole):
        if role != Qt.ItemDataRole.DisplayRole:
            return None
        if orientation == Qt.Orientation.Horizontal:
            if not 0 <= section < len(COORD_COLUMNS):
                return None
            c = COORD_COLUMNS[section]
            return self.tr("Point") if c == "point" else self.tr("%1, m").replace("%1", c)
        return str(section + 1)

    def flags(self, index):
        if not index.isValid():
            return Qt.ItemFlag.NoItemFlags
        return Qt.ItemFlag.ItemIsEnabled | Qt.ItemFlag.ItemIsSelectable | \
            Qt.ItemFlag.ItemIsEditable

    def data(self, index, role=Qt.ItemDataRole.DisplayRole):
        if not index.isValid() or not 0 <= index.row() < len(self.table):
            return None
        col = COORD_COLUMNS[index.column()]
        value = self.table.get(index.row(), col)
        if role in (Qt.ItemDataRole.DisplayRole, Qt.ItemDataRole.EditRole):
            return "" if value is None else str(value)
        problem = self.problems.get((index.row(), col))
        if role == Qt.ItemDataRole.BackgroundRole:
            return INVALID if problem else None
        if role == Qt.ItemDataRole.ToolTipRole:
            return problem
        return None

    def setData(self, index, value, role=Qt.ItemDataRole.EditRole):
        if not index.isValid() or role != Qt.ItemDataRole.EditRole:
            return False
        col = COORD_COLUMNS[index.column()]
        old = str(self.table.get(index.row(), col))
        new = "" if value is None else str(value)
        if old == new:
            return False
        cmd = SetCoordinate(index.row(), col, old, new)
        cmd.undo_text = self.tr("%1 in row %2 of the coordinates").replace(
            "%1", col if col != "point" else self.tr("Point")).replace("%2", str(index.row() + 1))
        self._submit(cmd)
        return True

    def insert_row(self, row: int) -> None:
        cmd = InsertCoordinateRows(row)
        cmd.undo_text = self.tr("row inserted into the coordinates")
        self._submit(cmd)

    def remove_row(self, row: int) -> None:
        if 0 <= row < len(self.table):
            cmd = RemoveCoordinateRows(row)
            cmd.undo_text = self.tr("row deleted from the coordinates")
            self._submit(cmd)

    def _submit(self, cmd) -> None:
        if self.receivers(SIGNAL("edit_requested(PyObject)")):
            self.edit_requested.emit(cmd)
        else:
            self.document.apply(cmd)

    def refresh(self, command=None) -> None:
        """After a change of the table (a command done or undone, a new document). A typed cell
        changes that cell and the tints it affects: a reset would move the cursor to row 1 and
        hand the next typed value to another cell."""
        if isinstance(command, SetCoordinate) and 0 <= command.row < len(self.table):
            self.recheck({(command.row, command.column)})
            return
        self.beginResetModel()
        self._check()
        self.endResetModel()

    def recheck(self, cells: set[tuple[int, str]] | None = None) -> None:
        """Check the table again (the field books' names may have changed) and say which
        cells look different, and ``cells`` besides."""
        old = self.problems
        self._check()
        changed = {k for k in old.keys() | self.problems.keys()
                   if old.get(k) != self.problems.get(k)} | (cells or set())
        for row, col in sorted(changed):
            if 0 <= row < len(self.table) and col in COORD_COLUMNS:
                index = self.index(row, COORD_COLUMNS.index(col))
                self.dataChanged.emit(index, index)


class CoordinatesView(QWidget):
    def __init__(self, model: CoordinatesModel, parent=None):
        super().__init__(parent)
        self.model = model
        self.table = QTableView()
        self.table.setModel(model)
        self.table.setItemDelegate(TypedDelegate(self.table))
        self.table.verticalHeader().setDefaultSectionSize(20)
        self.table.horizontalHeader().setStretchLastSection(True)
        self.add = QPushButton()
        self.remove = QPushButton()
        self.add.clicked.connect(self._add)
        self.remove.clicked.connect(lambda: model.remove_row(self.table.currentIndex().row()))
        buttons = QHBoxLayout()
        buttons.addWidget(self.add)
        buttons.addWidget(self.remove)
        buttons.addStretch(1)
        lay = QVBoxLayout(self)
        lay.setContentsMargins(2, 2, 2, 2)
        lay.addLayout(buttons)
        lay.addWidget(self.table)
        self.retranslate()

    def _add(self) -> None:
        self.model.insert_row(len(self.model.table))
        self.table.setCurrentIndex(self.model.index(len(self.model.table) - 1, 0))

    def retranslate(self) -> None:
        self.add.setText(self.tr("Add control point"))
        self.remove.setText(self.tr("Delete row"))
        self.model.headerDataChanged.emit(Qt.Orientation.Horizontal, 0, len(COORD_COLUMNS) - 1)


def _observed_names(fb) -> set[str]:
    """The point names of every station's field book."""
    return {str(p).strip() for table in fb.stations.values() if "point" in table
            for p in table.cells("point")}
