"""The editor of a table cell belongs to the person typing in it.

Qt writes the model's value into every open editor a ``dataChanged`` covers, whatever the roles
(QAbstractItemViewPrivate::updateEditorData). A solve that lands while a cell is typed would
then reset the editor and the rest of the keys would be appended to the old text. This
delegate fills an editor once, when it opens, and never again.
"""

from __future__ import annotations

from PySide6.QtWidgets import QStyledItemDelegate

_FILLED = "phototheo_filled"


class TypedDelegate(QStyledItemDelegate):
    def setEditorData(self, editor, index):  # noqa: N802 - Qt's name
        if editor.property(_FILLED):
            return  # opened already: what is in it now was typed
        super().setEditorData(editor, index)
        editor.setProperty(_FILLED, True)
