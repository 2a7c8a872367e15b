"""A read-only table over arrays of shape (n,), sorted by numpy: the results' tables.

The window's results reach a million rows. Their model keeps the arrays the solve's worker made
(``Rows``) and reads a cell where it is painted; a click on a header sorts them with one stable
numpy argsort and a permutation, where a QSortFilterProxyModel asked Python for two cells per
comparison (65 s for 400 000 rows) and built its own mapping of every row at each reset.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np
from PySide6.QtCore import QAbstractTableModel, QModelIndex, Qt

from app.gui.tints import OUTLIER, SKIPPED

ROOT = QModelIndex()
#: (key, header, decimals or None for text): a column as the table shows it
ColumnSpec = tuple[str, str, int | None]


@dataclass
class Rows:
    """What a results table shows, made on the solve's worker: a column per key (arrays of
    shape (n,)), the rows to tint and, per component, the outliers that tint only its cells."""

    columns: dict[str, np.ndarray]
    outlier: np.ndarray  # bool (n,): the row's name cells tinted
    unused: np.ndarray  # bool (n,): the row greyed
    flagged: dict[str, np.ndarray] = field(default_factory=dict)  # "x" / "z": bool (n,)
    #: key → the cells of that component (v_x_um, w_x: "x")
    components: dict[str, str] = field(default_factory=dict)

    def __len__(self) -> int:
        return len(self.outlier)

    @classmethod
    def empty(cls, keys: Sequence[str]) -> Rows:
        return cls({k: np.array([], dtype=object) for k in keys}, np.zeros(0, bool),
                   np.zeros(0, bool))


class ColumnsModel(QAbstractTableModel):
    """``set_rows(rows)`` shows a ``Rows``; ``columns`` are ``ColumnSpec``; ``texts`` maps a key
    to how its values read (a translation), applied per painted cell and when sorting."""

    def __init__(self, columns: Sequence[ColumnSpec], parent=None,
                 texts: dict[str, Callable[[object], str]] | None = None):
        super().__init__(parent)
        self.columns = list(columns)
        self.texts = dict(texts or {})
        self.rows = Rows.empty([c[0] for c in self.columns])
        self.order: np.ndarray | None = None  # view row → row of ``rows``; None: as given
        self._inverse: np.ndarray | None = None
        self.sorted_by: tuple[int, Qt.SortOrder] = (-1, Qt.SortOrder.AscendingOrder)

    # -- what the window asks ---------------------------------------------------------------
    def set_rows(self, rows: Rows) -> None:
        """Show ``rows``, sorted as the table was. As many rows as before (an edit of a cell):
        only what changed is said, the cells' values or, sorted, their order, and the view keeps
        its selection and scroll; else a reset."""
        if len(rows) != len(self.rows) or not len(rows):
            self.beginResetModel()
            self.rows = rows
            self._sort_rows()
            self.endResetModel()
        elif self.order is not None:
            self._reorder(lambda: setattr(self, "rows", rows))
        else:
            self.rows = rows
            self.dataChanged.emit(self.index(0, 0),
                                  self.index(len(rows) - 1, len(self.columns) - 1))

    def set_texts(self, texts: dict[str, Callable[[object], str]]) -> None:
        """New ways to read the text columns (a change of language): the cells repaint."""
        self.texts = dict(texts)
        if len(self.rows):
            self.dataChanged.emit(self.index(0, 0),
                                  self.index(len(self.rows) - 1, len(self.columns) - 1))

    def set_headers(self, headers: dict) -> None:
        self.columns = [(k, headers.get(k, h), d) for k, h, d in self.columns]
        self.headerDataChanged.emit(Qt.Orientation.Horizontal, 0, len(self.columns) - 1)

    def source_row(self, row: int) -> int:
        """The row of ``rows`` shown at view row ``row``."""
        return int(self.order[row]) if self.order is not None else row

    def view_row(self, source: int) -> int:
        """The view row that shows row ``source`` of ``rows``."""
        if self.order is None:
            return source
        if self._inverse is None:
            self._inverse = np.empty(len(self.order), dtype=np.int64)
            self._inverse[self.order] = np.arange(len(self.order))
        return int(self._inverse[source])

    def value(self, source: int, key: str) -> object:
        """The value of ``key`` in row ``source`` of ``rows`` (a Python value)."""
        v = self.rows.columns[key][source]
        return v.item() if isinstance(v, np.generic) else v

    # -- Qt's model --------------------------------------------------------------------------
    def rowCount(self, parent=ROOT):  # noqa: N802 - Qt's name
        return 0 if parent.isValid() else len(self.rows)

    def columnCount(self, parent=ROOT):  # noqa: N802 - Qt's name
        return 0 if parent.isValid() else len(self.columns)

    def headerData(self, section, orientation, role=Qt.ItemDataRole.DisplayRole):  # noqa: N802
        if role != Qt.ItemDataRole.DisplayRole:
            return None
        if orientation == Qt.Orientation.Horizontal:
            return self.columns[section][1] if 0 <= section < len(self.columns) else None
        return str(section + 1)

    def data(self, index, role=Qt.ItemDataRole.DisplayRole):
        if not index.isValid() or not (0 <= index.row() < len(self.rows)):
            return None
        key, _h, decimals = self.columns[index.column()]
        row = self.source_row(index.row())
        if role == Qt.ItemDataRole.DisplayRole:
            values = self.rows.columns.get(key)
            if values is None:
                return ""
            value = self.value(row, key)
            if key in self.texts:
                return self.texts[key](value)
            if isinstance(value, bool):
                return "✔" if value else ""
            if decimals is None or not isinstance(value, (int, float)):
                return str(value)
            return "—" if math.isnan(value) else f"{value:.{decimals}f}"
        if role == Qt.ItemDataRole.TextAlignmentRole and decimals is not None:
            return int(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)
        if role == Qt.ItemDataRole.BackgroundRole:
            comp = self.rows.components.get(key)
            if comp in self.rows.flagged:
                if self.rows.flagged[comp][row]:
                    return OUTLIER
            elif self.rows.outlier[row] and key in ("station", "point", "outlier"):
                return OUTLIER
            if self.rows.unused[row]:
                return SKIPPED
        return None

    def sort(self, column, order=Qt.SortOrder.AscendingOrder):
        """Qt's: the view calls it for a click on a header (column −1: the rows as given)."""
        if (column, order) == self.sorted_by:
            return  # sorted so already (QTableView.sortByColumn asks twice)
        self._reorder(lambda: setattr(self, "sorted_by", (column, order)))

    def _reorder(self, change: Callable[[], object]) -> None:
        """Rows sorted anew after ``change``, the selection following its rows."""
        self.layoutAboutToBeChanged.emit()
        before = [(p, self.source_row(p.row())) for p in self.persistentIndexList()]
        change()
        self._sort_rows()
        self.changePersistentIndexList(
            [p for p, _s in before],
            [self.index(self.view_row(s), p.column()) for p, s in before])
        self.layoutChanged.emit()

    def _sort_rows(self) -> None:
        column, order = self.sorted_by
        self._inverse = None
        if not (0 <= column < len(self.columns)) or self.columns[column][0] \
                not in self.rows.columns:
            self.order = None
            return
        self.order = stable_order(self._sort_key(self.columns[column][0]),
                                  order == Qt.SortOrder.DescendingOrder)

    def _sort_key(self, key: str) -> np.ndarray:
        """Numbers (NaN first, as −∞) or the cells' text, in the rows' order."""
        values = self.rows.columns[key]
        if key in self.texts:
            return np.array([self.texts[key](v) for v in values.tolist()], dtype=str)
        if values.dtype.kind in "biuf":
            numbers = values.astype(float)
            return np.where(np.isnan(numbers), -math.inf, numbers)
        return values.astype(str)


def stable_order(key: np.ndarray, descending: bool = False) -> np.ndarray:
    """The rows in the order of ``key`` (shape (n,)), equal keys in their own order, as Qt's
    stable sort has them, ascending or descending. Numbers: an unstable sort, then the rows of
    each run of equal keys put in order (numpy's stable sort of a million floats took 0.15 s,
    this a third to a half of it)."""
    n = len(key)
    if n < 2:
        return np.arange(n)
    # names are mostly in runs already, where numpy's merging sort is the quick one (and stable)
    if key.dtype.kind in "US":
        if not descending:
            return np.argsort(key, kind="stable")
        # the rows taken from the end, sorted stably and read backwards: keys descending, equal
        # keys in their own order (the fix-up below took 0.1-0.35 s for 1 000 000 names)
        return (n - 1 - np.argsort(key[::-1], kind="stable"))[::-1]
    first = np.argsort(key, kind="quicksort")
    ranked = key[first]
    run = np.zeros(n, dtype=np.int64)  # the number of the run of equal keys, position by position
    np.cumsum(ranked[1:] != ranked[:-1], out=run[1:])
    if descending:
        first, run = first[::-1].copy(), run[-1] - run[::-1]
    same = run[1:] == run[:-1]
    tied = np.zeros(n, bool)
    tied[1:] |= same
    tied[:-1] |= same
    at = np.flatnonzero(tied)
    if len(at):  # each run keeps its positions; within it, its rows ascending
        first[at] = np.sort(run[at] * n + first[at]) % n
    return first
