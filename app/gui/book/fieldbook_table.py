"""One station's field book as a spreadsheet: the model over the typed rows (its view is
``fieldbook_view``). The model follows the document's events: whatever changed the book, an
undo step or a new file, the cells it shows are said to change."""

from __future__ import annotations

from PySide6.QtCore import SIGNAL, QAbstractTableModel, QModelIndex, Qt, Signal

from app.gui.book.fieldbook_columns import BOOK_COLUMNS, MODEL_COLUMNS, ExtraColumns
from app.gui.subscribe import subscribe
from app.gui.tints import (  # noqa: F401 - DERIVED, KIND: the window's tests read them here
    COMPUTED,
    DERIVED,
    INVALID,
    KIND,
    OUTLIER,
    SKIPPED,
)
from app.i18n import current_language
from app.model import SetCells
from core.base.errors import AngleError
from core.base.messages import message_of, render
from core.base.vocab import Vertical
from core.base.vocab import is_blank as _blank
from core.book.cells import parse_cell, parse_use
from core.book.fieldbook import PIXEL_COLUMNS, TEXT_COLUMNS

ROOT = QModelIndex()  # the parent of every cell of a flat table


class FieldBookTableModel(ExtraColumns, QAbstractTableModel):
    """The typed cells of station ``station``: shown and edited as text, never converted.

    Edits do not change the table directly: they leave as ``edit_requested(command)``
    (``SetCells``, ``InsertRows``, …) for the window to push on its undo stack, so every change
    can be undone. While nothing is connected they apply at once.
    """

    #: an edit of this station's table, as an undoable command
    edit_requested = Signal(object)

    def __init__(self, document, station: str, parent=None):
        super().__init__(parent)
        self.document = document
        self.station = station
        # From the last solution: why a row was skipped where parsing alone cannot tell (a
        # duplicate name, off the plate), as the core's message; and per outlier point the
        # flagged components with their w ({"7": {"x": 4.1}}).
        self.problems: dict[tuple[int, str], str] = {}
        self.outliers: dict[str, dict[str, float]] = {}
        #: row → (λ, β) computed from the point's coordinates (§10): shown, not editable
        self.computed: dict[int, tuple[float, float]] = {}
        self.new_rows: set[int] = set()  # x, z only: new points, their blank λ, β are no mistake
        self.init_extra()
        self.headers: dict[str, str] = {}
        self.retranslate(emit=False)
        self.refresh_pixels(notify=False)
        self._rows_moving: bool | None = None  # rows going in (True) or out between two events
        self._watch(document.events)

    columns_changed = Signal()  # u, v or the kind may be shown (or hidden) now

    @property
    def table(self):
        return self.document.fieldbook.stations[self.station]

    def retranslate(self, emit: bool = True) -> None:
        self.headers.update(point=self.tr("Point"), lam="λ", beta="β", x=self.tr("x (mm)"),
                            z=self.tr("z (mm)"), use=self.tr("Use"), u=self.tr("u (px)"),
                            v=self.tr("v (px)"), kind=self.tr("Kind"))
        if emit:
            self.headerDataChanged.emit(Qt.Orientation.Horizontal, 0, len(MODEL_COLUMNS) - 1)

    # -- the Qt model contract ----------------------------------------------------------------

    def rowCount(self, parent=ROOT):
        return 0 if parent.isValid() else len(self.table)

    def columnCount(self, parent=ROOT):
        return 0 if parent.isValid() else len(MODEL_COLUMNS)

    def headerData(self, section, orientation, role=Qt.ItemDataRole.DisplayRole):
        if role != Qt.ItemDataRole.DisplayRole:
            return None
        if orientation == Qt.Orientation.Horizontal:
            return (self.headers[MODEL_COLUMNS[section]] if 0 <= section < len(MODEL_COLUMNS)
                    else None)
        return str(section + 1)

    def flags(self, index):
        if not index.isValid():
            return Qt.ItemFlag.NoItemFlags
        base = Qt.ItemFlag.ItemIsEnabled | Qt.ItemFlag.ItemIsSelectable
        col = MODEL_COLUMNS[index.column()]
        if col == "use":
            return base | Qt.ItemFlag.ItemIsUserCheckable
        if col == "kind":
            return base  # read off the row
        if col in ("lam", "beta") and index.row() in self.computed:
            return base  # computed from E, N, H: change the coordinates instead
        if col in ("x", "z") and index.row() in self.derived:
            return base  # derived from u, v: change those (or clear them) instead
        return base | Qt.ItemFlag.ItemIsEditable

    def data(self, index, role=Qt.ItemDataRole.DisplayRole):
        if not index.isValid():
            return None
        row, col = index.row(), MODEL_COLUMNS[index.column()]
        if not (0 <= row < len(self.table)):
            return None
        if col == "kind":
            return self._kind_data(row, role)
        value = self.table.get(row, col)
        if col == "use":
            if role == Qt.ItemDataRole.CheckStateRole:
                return Qt.CheckState.Checked if value else Qt.CheckState.Unchecked
            if role == Qt.ItemDataRole.ToolTipRole:
                return self.tr("Use this point in the solution")
            return None
        if col in ("lam", "beta") and row in self.computed:
            return self._computed_data(row, col, role)
        if col in ("x", "z") and row in self.derived:
            return self._derived_data(row, col, role)
        if role in (Qt.ItemDataRole.DisplayRole, Qt.ItemDataRole.EditRole):
            return "" if value is None else str(value)
        if role == Qt.ItemDataRole.BackgroundRole:
            if self.cell_problem(row, col):
                return INVALID
            if not self.table.get(row, "use"):
                return SKIPPED
            if self._outlier(row, col) is not None:
                return OUTLIER
            return None
        if role == Qt.ItemDataRole.ToolTipRole:
            problem = self.cell_problem(row, col)
            if problem is None and col in ("lam", "beta") and row in self.new_rows:
                return self.tr("A new point: intersected from x, z on both images")
            if problem is None and (w := self._outlier(row, col)) is not None:
                return self.tr("outlier: |w| = %1 > 3.29").replace("%1", f"{abs(w):.2f}")
            return problem
        return None

    def _outlier(self, row: int, col: str):
        """The w of a flagged component in this cell (x or z; the point cell: the larger)."""
        if col not in ("point", "x", "z") or not self.outliers:
            return None
        flags = self.outliers.get(str(self.table.get(row, "point")).strip())
        if not flags:
            return None
        if col == "point":
            return max(flags.values(), key=abs)
        return flags.get(col)

    def _computed_data(self, row: int, col: str, role):
        """A λ or β the book does not give, computed from the point's coordinates."""
        from core.base.angles import format_angle

        settings = self.document.fieldbook.settings
        value = self.computed[row][0 if col == "lam" else 1]
        if col == "beta" and settings.vertical == Vertical.ZENITH:
            value = 90.0 - value
        if role == Qt.ItemDataRole.DisplayRole:
            return format_angle(value, settings.angle_unit)
        if role == Qt.ItemDataRole.ForegroundRole:
            return COMPUTED
        if role == Qt.ItemDataRole.ToolTipRole:
            return self.tr("Computed from the point's coordinates E, N, H")
        if role == Qt.ItemDataRole.EditRole:
            return ""
        return None

    def set_computed(self, computed: dict, new_rows=()) -> None:
        new_rows = set(new_rows)
        rows = {r for r in self.computed.keys() | computed.keys()
                if self.computed.get(r) != computed.get(r)} | (self.new_rows ^ new_rows)
        self.computed, self.new_rows = dict(computed), new_rows
        self.emit_cells((r, c) for r in rows for c in ("lam", "beta"))

    def setData(self, index, value, role=Qt.ItemDataRole.EditRole):
        if not index.isValid():
            return False
        row, col = index.row(), MODEL_COLUMNS[index.column()]
        new: bool | str
        if col == "use":
            if role != Qt.ItemDataRole.CheckStateRole:
                return False
            new = Qt.CheckState(value) == Qt.CheckState.Checked
        elif role == Qt.ItemDataRole.EditRole and col in BOOK_COLUMNS:
            new = "" if value is None else str(value)
        else:
            return False
        old = self.table.get(row, col)
        if old == new:
            return False
        self.submit_command(SetCells(self.station, [(row, col, old, new)]))
        return True

    # -- helpers for the window ------------------------------------------------------------

    def submit_command(self, command) -> None:
        if self.receivers(SIGNAL("edit_requested(PyObject)")):
            self.edit_requested.emit(command)
        else:  # no undo stack listens (a model on its own, in tests): applied at once
            self.document.apply(command)

    # -- what the document says changed -----------------------------------------------------

    def _watch(self, events) -> None:
        subscribe(self, events.book_changing, self._rows_changing)
        subscribe(self, events.book, self._book_changed)
        subscribe(self, events.plates, lambda _e: self.refresh_pixels())
        subscribe(self, events.coordinates, lambda _e: self.refresh_pixels())  # the kinds
        subscribe(self, events.project, self._project_changed)
        subscribe(self, events.replaced, lambda _e: self.reset())
        subscribe(self, events.solution, self._solution_changed)

    def _rows_changing(self, event) -> None:
        if event.station != self.station:
            return
        last = event.row + event.count - 1
        if event.inserting:
            self.beginInsertRows(ROOT, event.row, last)
        else:
            self.beginRemoveRows(ROOT, event.row, last)
        self._rows_moving = event.inserting

    def _book_changed(self, event) -> None:
        if event.station != self.station:
            return
        if self._rows_moving is not None:
            (self.endInsertRows if self._rows_moving else self.endRemoveRows)()
            self._rows_moving = None
            self.refresh_pixels()
            return
        rows = event.rows
        if rows:
            self.refresh_pixels(list(rows))
            # the whole rows: u, v change the x, z derived from them
            self.dataChanged.emit(self.index(rows[0], 0),
                                  self.index(rows[-1], len(MODEL_COLUMNS) - 1))

    def _project_changed(self, event) -> None:
        if event.key in ("settings.angle_unit", "settings.vertical"):
            self.refresh_all()  # the validity of every angle changed
        else:
            self.refresh_pixels()

    def _solution_changed(self, event) -> None:
        from app.gui.book.outlier_rows import findings_of
        from app.gui.book.solution_text import cell_problems
        from core.solve.objects import ObjectResult

        solution = event.solution
        objects = solution.objects if isinstance(solution.objects, ObjectResult) else None
        self.set_computed(objects.computed.get(self.station, {}) if objects else {},
                          objects.new_rows.get(self.station, ()) if objects else ())
        flags, rows = findings_of(solution, self.station)  # made on the solve's worker
        self.set_findings(cell_problems(solution, self.station), flags, rows)

    def reset(self) -> None:
        self.beginResetModel()
        self.problems = {}
        self.outliers = {}
        self.computed, self.new_rows = {}, set()
        self.refresh_pixels(notify=False)
        self.endResetModel()

    def set_findings(self, problems: dict, outliers: dict,
                     rows: dict[str, list[int]] | None = None) -> None:
        """The last solution's problems and outliers; only the cells whose tint or tip changes
        are said to change (an open editor and the rest of the table are left alone).
        ``rows``: the rows of flagged names, found on the solve's worker (outlier_rows)."""
        from app.gui.book.outlier_rows import find_rows

        cells = {k for k in self.problems.keys() | problems.keys()
                 if self.problems.get(k) != problems.get(k)}
        points = {p for p in self.outliers.keys() | outliers.keys()
                  if self.outliers.get(p) != outliers.get(p)}
        self.problems, self.outliers = problems, outliers
        if points:
            names = self.table.cells("point")
            if rows is None or not points <= rows.keys() or not all(
                    r < len(names) and str(names[r]).strip() == p
                    for p in points for r in rows[p]):
                rows = find_rows(names, points)  # solved here, or the book is not that one
            for p in points:
                cells.update((r, c) for r in rows[p] for c in ("point", "x", "z"))
        self.emit_cells(cells, [Qt.ItemDataRole.BackgroundRole, Qt.ItemDataRole.ToolTipRole])

    def refresh_all(self) -> None:
        """After a change of the angle unit or the vertical angle: λ, β read anew."""
        self.refresh_pixels()  # the plate's marks or setup may have changed
        self.emit_columns(("lam", "beta"))

    def cell_problem(self, row: int, col: str) -> str | None:
        """Why the cell cannot be used, or None; a wholly empty row is not a mistake."""
        table = self.table
        value = table.get(row, col)
        if col in PIXEL_COLUMNS:
            other = table.get(row, "v" if col == "u" else "u")
            if _blank(value) and _blank(other):
                return self._found(row, col)  # an x, z row: u, v are no concern of it
        if col in ("lam", "beta") and row in self.new_rows and _blank(value):
            return None  # a new point (§10): intersected, not used to orient
        if _blank(value) and all(_blank(table.get(row, c)) for c in TEXT_COLUMNS):
            return None
        if col in ("x", "z") and _blank(value):
            # Empty x, z are right for a point measured on the scan (u, v) or not yet measured
            # (§9); the field book's own check says when they are not.
            other = table.get(row, "z" if col == "x" else "x")
            pixels = any(not _blank(table.get(row, c)) for c in PIXEL_COLUMNS)
            if pixels or _blank(other):
                return self._found(row, col)
        try:
            parse_cell(col, value, self.document.fieldbook.settings)
        except (ValueError, AngleError) as exc:
            if _blank(value):
                return self.tr("this cell is empty")
            return render(message_of(exc), current_language())
        return self._found(row, col)

    def _found(self, row: int, col: str) -> str | None:
        """The last solution's reason for skipping the row at this cell, in today's language."""
        problem = self.problems.get((row, col))
        return None if problem is None else render(problem, current_language())

    def row_of_point(self, point: str) -> int:
        for i, name in enumerate(self.table.cells("point")):
            if str(name).strip() == point:
                return i
        return -1

    def paste_changes(self, top: int, left: int, text: str):
        """(SetCells, rows to append) for a block of tab-separated text pasted at (top, left)."""
        lines = text.replace("\r\n", "\n").replace("\r", "\n").split("\n")
        if lines and lines[-1] == "":
            lines.pop()
        block = [line.split("\t") for line in lines]
        n_rows = len(self.table)
        extra = max(0, top + len(block) - n_rows)
        changes = []
        for i, cells in enumerate(block):
            for j, cell in enumerate(cells):
                c = left + j
                if c >= len(MODEL_COLUMNS):
                    break
                col = MODEL_COLUMNS[c]
                row = top + i
                if col not in BOOK_COLUMNS:
                    continue  # the kind is read off the row
                old = self.table.get(row, col) if row < n_rows else (
                    "" if col != "use" else True)
                new: bool | str
                if col == "use":
                    try:
                        new = parse_use(cell)
                    except ValueError:
                        continue  # a bool column cannot keep junk text; the old value stays
                else:
                    new = cell.strip()
                if new != old:
                    changes.append((row, col, old, new))
        return SetCells(self.station, changes), extra
