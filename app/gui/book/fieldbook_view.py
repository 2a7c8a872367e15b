"""One station's field book as a spreadsheet view: Enter moves down, paste fills a block, the
u, v and kind columns show only where they say anything."""

from __future__ import annotations

from PySide6.QtCore import Qt, Signal
from PySide6.QtGui import QKeySequence
from PySide6.QtWidgets import QAbstractItemView, QApplication, QHeaderView, QMenu, QTableView

from app.gui.book.fieldbook_columns import MODEL_COLUMNS
from app.gui.book.fieldbook_table import FieldBookTableModel
from app.gui.book.typed_delegate import TypedDelegate
from app.gui.headers import keep_headers_fitted
from core.book.fieldbook import PIXEL_COLUMNS


class FieldBookView(QTableView):
    """A QTableView that behaves like a spreadsheet: Enter moves down, paste fills a block."""

    paste_requested = Signal(int, int, str)  # top, left, text
    clear_requested = Signal(list)  # [(row, col)]
    append_requested = Signal()  # Enter on the last row: a new row below, as in a spreadsheet
    focused = Signal()  # the table is the one Edit's row actions act on from now
    fill_requested = Signal(list, str)  # [(row, col)], one value for every selected cell
    insert_requested = Signal()
    delete_requested = Signal()
    use_requested = Signal(list, bool)  # rows, use them or not

    def contextMenuEvent(self, event):  # noqa: N802 - Qt's name
        self.context_menu().exec(event.globalPos())

    def context_menu(self) -> QMenu:
        """Copy, paste, insert, delete, use/unuse: what a right click offers (built anew, in
        the language of the moment)."""
        menu = QMenu(self)
        rows = self.selected_rows()
        menu.addAction(self.tr("Copy"), self.copy_selection).setEnabled(bool(rows))
        menu.addAction(self.tr("Paste"), self.paste_clipboard)
        menu.addSeparator()
        menu.addAction(self.tr("Insert row"), self.insert_requested.emit)
        menu.addAction(self.tr("Delete rows"), self.delete_requested.emit).setEnabled(bool(rows))
        menu.addSeparator()
        menu.addAction(self.tr("Use"), lambda: self.use_requested.emit(rows, True))
        menu.addAction(self.tr("Do not use"), lambda: self.use_requested.emit(rows, False))
        return menu

    def selected_rows(self) -> list[int]:
        rows = {i.row() for i in self.selectedIndexes()}
        if not rows and self.currentIndex().isValid():
            rows = {self.currentIndex().row()}
        return sorted(rows)

    def focusInEvent(self, event):  # noqa: N802 - Qt's name
        self.focused.emit()
        super().focusInEvent(event)

    def setModel(self, model):  # noqa: N802 - Qt's name
        super().setModel(model)
        if isinstance(model, FieldBookTableModel):
            model.columns_changed.connect(self.update_columns)
            model.open_editor = self._open_editor  # type: ignore[method-assign]
            self.update_columns()

    def _open_editor(self) -> tuple[int, int] | None:
        from shiboken6 import isValid

        if not isValid(self) or self.state() != QAbstractItemView.State.EditingState:
            return None  # a view deleted before its model, or nothing being typed
        index = self.currentIndex()
        return (index.row(), index.column()) if index.isValid() else None

    def update_columns(self) -> None:
        model = self.model()
        if not isinstance(model, FieldBookTableModel):
            return  # no station's table: no optional columns to show or hide
        for col in PIXEL_COLUMNS:
            self.setColumnHidden(MODEL_COLUMNS.index(col), not model.shows_pixels())
        self.setColumnHidden(MODEL_COLUMNS.index("kind"), not model.shows_kinds())

    def __init__(self, parent=None):
        super().__init__(parent)
        self.setSelectionMode(QAbstractItemView.SelectionMode.ExtendedSelection)
        # Typing, a double click or F2 edit, as in a spreadsheet. Not a click on the current
        # cell: Qt's edit on it waits the double-click interval and swallows a key typed
        # meanwhile, and the cell under the cursor must get every key.
        self.setEditTriggers(QAbstractItemView.EditTrigger.AllEditTriggers
                             & ~QAbstractItemView.EditTrigger.CurrentChanged
                             & ~QAbstractItemView.EditTrigger.SelectedClicked)
        self.setAlternatingRowColors(False)
        self.setItemDelegate(TypedDelegate(self))
        header = self.horizontalHeader()
        header.setSectionResizeMode(QHeaderView.ResizeMode.Interactive)
        header.setStretchLastSection(True)
        self.verticalHeader().setDefaultSectionSize(22)

    def set_column_widths(self) -> None:
        # Narrow enough that Point … Use are in view at 1024×700, both tables side by side.
        for c, w in enumerate((44, 92, 86, 66, 66, 34, 70, 70, 60)):
            self.setColumnWidth(c, w)
        keep_headers_fitted(self)  # "Исп." is wider than "Use"

    def keyPressEvent(self, event):
        if event.matches(QKeySequence.StandardKey.Paste):
            self.paste_clipboard()
            return
        if event.matches(QKeySequence.StandardKey.Copy):
            self.copy_selection()
            return
        if event.key() in (Qt.Key.Key_Delete, Qt.Key.Key_Backspace) and \
                self.state() != QAbstractItemView.State.EditingState:
            cells = [(i.row(), i.column()) for i in self.selectedIndexes()]
            if cells:
                self.clear_requested.emit(cells)
            return
        if event.key() in (Qt.Key.Key_Return, Qt.Key.Key_Enter) and \
                self.state() != QAbstractItemView.State.EditingState:
            self._move_down()
            return
        super().keyPressEvent(event)

    def _move_down(self) -> None:
        cur = self.currentIndex()
        if not cur.isValid():
            return
        if cur.row() + 1 >= self.model().rowCount():
            self.append_requested.emit()
        nxt = self.model().index(cur.row() + 1, cur.column())
        if nxt.isValid():
            self.setCurrentIndex(nxt)

    def commit_editor(self) -> None:
        """Commit the cell being typed in: Save, Solve, Export and closing must not lose it."""
        if self.state() != QAbstractItemView.State.EditingState:
            return
        editor = self.indexWidget(self.currentIndex())
        if editor is not None:
            from PySide6.QtWidgets import QAbstractItemDelegate

            self.commitData(editor)
            super().closeEditor(editor, QAbstractItemDelegate.EndEditHint.NoHint)

    def closeEditor(self, editor, hint):
        # Enter while typing commits and moves down, as in a spreadsheet.
        from PySide6.QtWidgets import QAbstractItemDelegate
        if hint == QAbstractItemDelegate.EndEditHint.SubmitModelCache:
            super().closeEditor(editor, QAbstractItemDelegate.EndEditHint.NoHint)
            self._move_down()
            return
        super().closeEditor(editor, hint)

    def paste_clipboard(self) -> None:
        text = QApplication.clipboard().text()
        if not text:
            return
        cur = self.currentIndex()
        sel = self.selectedIndexes()
        single = text.rstrip("\r\n")
        if len(sel) > 1 and "\t" not in single and "\n" not in single and "\r" not in single:
            # One value into a selection fills it, as in a spreadsheet.
            self.fill_requested.emit(sorted((i.row(), i.column()) for i in sel), single)
            return
        top = min((i.row() for i in sel), default=max(cur.row(), 0))
        left = min((i.column() for i in sel), default=max(cur.column(), 0))
        self.paste_requested.emit(top, left, text)

    def copy_selection(self) -> None:
        sel = self.selectedIndexes()
        if not sel:
            return
        rows = sorted({i.row() for i in sel})
        cols = sorted({i.column() for i in sel})
        model = self.model()
        lines = []
        for r in rows:
            cells = []
            for c in cols:
                idx = model.index(r, c)
                if MODEL_COLUMNS[c] == "use":
                    checked = model.data(idx, Qt.ItemDataRole.CheckStateRole)
                    cells.append("1" if checked == Qt.CheckState.Checked else "0")
                else:
                    cells.append(model.data(idx) or "")
            lines.append("\t".join(cells))
        QApplication.clipboard().setText("\n".join(lines))
