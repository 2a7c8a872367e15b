"""Row actions act on the table in use and say which."""

from __future__ import annotations

from PySide6.QtCore import Qt
from PySide6.QtTest import QTest


def test_ctrl_del_deletes_in_the_table_last_used_and_names_it(window, qtbot):
    window.show()
    left, right = window.table_models["L"], window.table_models["R"]
    nl, nr = left.rowCount(), right.rowCount()
    view = window.table_views["R"]
    view.setFocus()
    qtbot.waitUntil(view.hasFocus, timeout=2000)
    view.selectRow(2)
    window.project_panel.widgets["meta.name"].setFocus()  # then elsewhere: R was last used
    qtbot.waitUntil(lambda: not view.hasFocus(), timeout=2000)
    window.menu_actions["delete_rows"].trigger()
    assert (left.rowCount(), right.rowCount()) == (nl, nr - 1)
    assert "right table" in window.menu_actions["undo"].text()


def test_ctrl_del_with_focus_in_the_right_table(window, qtbot):
    window.show()
    right = window.table_models["R"]
    n = right.rowCount()
    view = window.table_views["R"]
    view.setFocus()
    qtbot.waitUntil(view.hasFocus, timeout=2000)
    view.selectRow(1)
    QTest.keyClick(view, Qt.Key.Key_Delete, Qt.KeyboardModifier.ControlModifier)
    assert right.rowCount() == n - 1 and window.table_models["L"].rowCount() == n
    window.set_language("ru")
    assert "правой таблицы" in window.menu_actions["undo"].text()
