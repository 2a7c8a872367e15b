"""The columns of a station's table that nobody types in the book's own columns: u, v of a scan
(§9) with the x, z derived from them, and the point kind (control / new, §10).

A mixin of ``FieldBookTableModel`` (which declares the ``columns_changed`` signal): it keeps per
row what the model shows — the rows with u, v, their x, z through the plate's interior
orientation, the names with coordinates — so that ``data`` does no fitting or parsing.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import TYPE_CHECKING

import numpy as np
from PySide6.QtCore import QAbstractTableModel, QCoreApplication, Qt

from app.gui.tints import DERIVED, KIND, SKIPPED
from core.base.errors import AngleError
from core.base.vocab import is_blank as _blank
from core.book.cells import parse_cell
from core.book.fieldbook import BOOK_COLUMNS, PIXEL_COLUMNS, FieldBook

if TYPE_CHECKING:
    from PySide6.QtCore import SignalInstance

    from app.model import Document
    from core.book.rows import BookRows
    from core.photo.interior import InteriorResult

    _Model = QAbstractTableModel  # what the mixin is mixed into: its index() and dataChanged
else:
    _Model = object

#: The model's columns: the book's own (``BOOK_COLUMNS``: ``COLUMNS``, then u, v of a scan
#: (§9) after ``use``), then the point kind (control / new, §10), read off the rows.
#: The view hides u, v while a station has no plate nor pixels, the kind while the book says
#: nothing of coordinates: an orientation-only book looks as it always did.
MODEL_COLUMNS = (*BOOK_COLUMNS, "kind")


translate = QCoreApplication.translate  # the model's context, by name: lupdate finds these




class ExtraColumns(_Model):
    """u, v, the derived x, z and the kind; needs ``document``, ``station``, ``table``."""

    if TYPE_CHECKING:  # given by FieldBookTableModel
        document: Document
        station: str
        columns_changed: SignalInstance

        @property
        def table(self) -> BookRows: ...

    #: runs of changed rows in a column past which one range says them all: a dataChanged is a
    #: call through Qt each, and thousands of outliers changing at once took 0.1-0.3 s of the
    #: GUI thread at 1 000 000 rows; a view repaints what it shows of a range either way
    MANY_RUNS = 32

    def open_editor(self) -> tuple[int, int] | None:
        """The (row, column) of the cell being typed in, which no range may cover (a range
        rewrites the editors in it); the view answers it (FieldBookView.setModel)."""
        return None

    def init_extra(self) -> None:
        #: row → (x, z) mm derived from its u, v through the plate's interior orientation
        self.derived: dict[int, tuple[float, float]] = {}
        self.pixel_rows: set[int] = set()  # rows with any u or v typed
        self.control_names: set[str] = set()  # points with E, N, H in the coordinates table
        self._interior: InteriorResult | None = None

    def emit_cells(self, cells: Iterable[tuple[int, str]], roles: list | None = None) -> None:
        """``dataChanged`` for these (row, column name) cells only, as runs of rows per column:
        a range over the whole table would rewrite every open editor and repaint every cell."""
        by_col: dict[int, list[int]] = {}
        n = len(self.table)
        for row, col in cells:
            if 0 <= row < n:
                by_col.setdefault(MODEL_COLUMNS.index(col), []).append(row)
        editing = self.open_editor()
        for c, rows in by_col.items():
            rows.sort()
            runs, start, prev = [], rows[0], rows[0]
            for r in (*rows[1:], None):
                if r is not None and r <= prev + 1:
                    prev = r
                    continue
                runs.append((start, prev))
                if r is not None:
                    start = prev = r
            if len(runs) > self.MANY_RUNS:  # one range, less the cell being typed in
                first, last = runs[0][0], runs[-1][1]
                e = editing[0] if editing is not None and editing[1] == c else None
                runs = [(first, last)] if e is None or not first <= e <= last else \
                    [r for r in ((first, e - 1), (e + 1, last)) if r[0] <= r[1]]
            for top, bottom in runs:
                args = (self.index(top, c), self.index(bottom, c))
                self.dataChanged.emit(*args, roles) if roles else self.dataChanged.emit(*args)

    def emit_columns(self, cols: Iterable[str]) -> None:
        """``dataChanged`` for whole columns (a setting changed how every cell of them reads)."""
        n = len(self.table)
        for col in cols:
            c = MODEL_COLUMNS.index(col)
            if n:
                self.dataChanged.emit(self.index(0, c), self.index(n - 1, c))

    def shows_pixels(self) -> bool:
        """u, v are shown when the station has a plate setup or any u, v typed: an
        orientation-only book looks as it always did."""
        plates = getattr(self.document.fieldbook, "plates", None) or {}
        return plates.get(self.station) is not None or bool(self.pixel_rows)

    def refresh_pixels(self, rows: Iterable[int] | None = None, notify: bool = True) -> None:
        """Find the rows with u, v (all, or only ``rows``) and their x, z through the plate's
        interior orientation (fitted again when ``rows`` is None: its marks may have moved);
        ``notify=False`` inside a model reset, where no cell may be said to change."""
        table = self.table
        if rows is None:
            from core.book.plate import fit_or_problem

            old_derived = self.derived
            plates = getattr(self.document.fieldbook, "plates", None) or {}
            self._interior = fit_or_problem(plates.get(self.station))[0]
            self.pixel_rows, self.derived = set(), {}
            if "u" in table and "v" in table and len(table):
                from app.gui.plates.stage import typed_cells

                us, vs = table.column("u"), table.column("v")
                # candidates found in numpy (a Python loop over 1 000 000 rows took 0.8 s at
                # every refresh), then the few looked at in full
                candidates = np.flatnonzero(typed_cells(us) | typed_cells(vs)).tolist()
                rows = [i for i in candidates if str(us[i]).strip() or str(vs[i]).strip()]
            else:
                rows = []
            names = self.control_names
            self.control_names = _control_names(self.document.fieldbook)
            for row in rows:
                self._derive(row)
            if notify:  # x, z derived through new marks, kinds after new coordinates
                self.emit_cells((r, c) for r in old_derived.keys() | self.derived.keys()
                                if old_derived.get(r) != self.derived.get(r) for c in ("x", "z"))
                if names != self.control_names:
                    self.emit_columns(("kind",))
        else:
            for row in rows:
                self._derive(row)
        self.columns_changed.emit()

    def shows_kinds(self) -> bool:
        return bool(getattr(self.document.fieldbook, "objects", None))

    def kind(self, row: int) -> str:
        """"control", "new" or "" (no point, or nothing to tell) of a row, read off the row as
        the core does (§10): coordinates or λ, β make a control point, image coordinates
        alone a new point."""
        t = self.table
        name = str(t.get(row, "point")).strip()
        if not name:
            return ""
        if name in self.control_names or not (_blank(t.get(row, "lam"))
                                              and _blank(t.get(row, "beta"))):
            return "control"
        if any(not _blank(t.get(row, c)) for c in ("x", "z", *PIXEL_COLUMNS)):
            return "new"
        return ""

    def _kind_data(self, row: int, role):
        kind = self.kind(row)
        if role == Qt.ItemDataRole.DisplayRole:
            return {"control": translate("FieldBookTableModel", "control"),
                    "new": translate("FieldBookTableModel", "new")}.get(kind, "")
        if role == Qt.ItemDataRole.ForegroundRole:
            return KIND
        if role == Qt.ItemDataRole.ToolTipRole:
            return {"control": translate("FieldBookTableModel", "A control point: λ, β "
                                         "measured or computed from E, N, H"),
                    "new": translate("FieldBookTableModel", "A new point: intersected from "
                                     "its image coordinates")}.get(kind)
        if role == Qt.ItemDataRole.BackgroundRole:
            return None if self.table.get(row, "use") else SKIPPED
        return None

    def _derive(self, row: int) -> None:
        self.pixel_rows.discard(row)
        self.derived.pop(row, None)
        if not (0 <= row < len(self.table)) or "u" not in self.table:
            return
        u, v = self.table.get(row, "u"), self.table.get(row, "v")
        if _blank(u) and _blank(v):
            return
        self.pixel_rows.add(row)
        if self._interior is None or not (_blank(self.table.get(row, "x"))
                                          and _blank(self.table.get(row, "z"))):
            return  # no interior orientation, or x, z typed too (a problem named on u)
        settings = self.document.fieldbook.settings
        try:
            uu, vv = parse_cell("u", u, settings), parse_cell("v", v, settings)
        except (ValueError, AngleError):
            return
        x, z = self._interior.to_mm(uu, vv)
        self.derived[row] = (float(x), float(z))

    def _derived_data(self, row: int, col: str, role):
        """x or z of a row measured on the scan: derived, shown, not editable."""
        if role == Qt.ItemDataRole.DisplayRole:
            return f"{self.derived[row][0 if col == 'x' else 1]:.4f}"
        if role == Qt.ItemDataRole.ForegroundRole:
            return DERIVED
        if role == Qt.ItemDataRole.ToolTipRole:
            return translate("FieldBookTableModel", "from u, v through the interior orientation")
        if role == Qt.ItemDataRole.EditRole:
            return ""
        if role == Qt.ItemDataRole.BackgroundRole:
            return None if self.table.get(row, "use") else SKIPPED
        return None


def _control_names(fb: FieldBook) -> set[str]:
    """The points of the coordinates table that give any of E, N, H."""
    objects = getattr(fb, "objects", None)
    table = getattr(objects, "table", None)
    if table is None or not len(table):
        return set()
    coords = [table.cells(c) for c in ("E", "N", "H")]
    return {str(p).strip() for i, p in enumerate(table.cells("point"))
            if str(p).strip() and any(not _blank(c[i]) for c in coords)}
