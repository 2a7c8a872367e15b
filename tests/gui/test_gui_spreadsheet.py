"""Spreadsheet habits on every table."""

from __future__ import annotations

from PySide6.QtCore import Qt
from PySide6.QtTest import QTest
from PySide6.QtWidgets import QApplication


def _actions(menu):
    return {a.text(): a for a in menu.actions() if a.text()}


def test_ctrl_c_copies_whole_selected_rows_of_the_field_book(window, qtbot):
    window.show()
    view = window.table_views["L"]
    view.setFocus()
    view.selectRow(1)
    QTest.keyClick(view, Qt.Key.Key_C, Qt.KeyboardModifier.ControlModifier)
    table = window.document.fieldbook.stations["L"]
    cells = QApplication.clipboard().text().split("\t")
    assert cells[:5] == [str(v) for v in list(table.row(1).values())[:5]] and cells[5] == "1"


def test_ctrl_c_copies_whole_rows_of_the_results(window, qtbot):
    window.show()
    view = window.results.points_view
    view.setFocus()
    view.selectRow(0)
    view.selectionModel().select(view.model().index(2, 0),
                                 view.selectionModel().SelectionFlag.Select
                                 | view.selectionModel().SelectionFlag.Rows)
    QTest.keyClick(view, Qt.Key.Key_C, Qt.KeyboardModifier.ControlModifier)
    lines = QApplication.clipboard().text().split("\n")
    assert len(lines) == 2
    cols = lines[0].split("\t")
    assert len(cols) == view.model().columnCount() and cols[0] == "L"
    left = window.solution.images["L"].points
    assert cols[1] == str(left.point[0]) and cols[3] == f"{left.x0[0]:.4f}"


def test_pasting_one_value_into_a_selection_fills_it_in_one_step(window):
    view, model = window.table_views["L"], window.table_models["L"]
    sel = view.selectionModel()
    for r in (0, 1, 2):
        sel.select(model.index(r, 4), sel.SelectionFlag.Select)
    QApplication.clipboard().setText("1,5\n")
    steps = window.undo_stack.count()
    view.paste_clipboard()
    table = window.document.fieldbook.stations["L"]
    assert table.column("z")[0:3] == ["1,5"] * 3
    assert window.undo_stack.count() == steps + 1
    window.undo_stack.undo()
    assert "1,5" not in table.column("z")[0:3]


def test_every_table_has_a_right_click_menu(window):
    view, model = window.table_views["R"], window.table_models["R"]
    n = model.rowCount()
    view.selectRow(3)
    menu = _actions(view.context_menu())
    assert {"Copy", "Paste", "Insert row", "Delete rows", "Use", "Do not use"} <= set(menu)
    menu["Do not use"].trigger()
    assert not window.document.fieldbook.stations["R"].get(3, "use")
    view.selectRow(3)
    _actions(view.context_menu())["Delete rows"].trigger()
    assert model.rowCount() == n - 1 and "right table" in window.menu_actions["undo"].text()
    _actions(view.context_menu())["Insert row"].trigger()
    assert model.rowCount() == n
    results = window.results.points_view
    results.selectRow(0)
    menu = _actions(results.context_menu())
    assert {"Copy", "Use", "Do not use"} <= set(menu)
    point = str(window.solution.images["L"].points.point[0])
    menu["Do not use"].trigger()
    row = window.table_models["L"].row_of_point(point)
    assert not window.document.fieldbook.stations["L"].get(row, "use")
    assert "Copy" in _actions(window.results.parallax_view.context_menu())
