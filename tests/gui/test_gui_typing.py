"""A value still in the cell editor is part of the book for Save, Solve and closing; Enter on
the last row adds a row."""

from __future__ import annotations

import pytest
from PySide6.QtCore import Qt
from PySide6.QtTest import QTest
from PySide6.QtWidgets import QAbstractItemView

from core.run import io


def _type_without_enter(window, qtbot, row, col, text):
    view = window.table_views["L"]
    window.show()
    view.setFocus()
    index = window.table_models["L"].index(row, col)
    view.setCurrentIndex(index)
    view.edit(index)
    qtbot.waitUntil(lambda: view.state() == QAbstractItemView.State.EditingState, timeout=2000)
    editor = view.indexWidget(index)
    editor.selectAll()
    QTest.keyClicks(editor, text)
    assert window.document.fieldbook.stations["L"].get(row, "x") != text  # not committed yet
    return view


def test_save_commits_the_cell_being_typed(window, qtbot, tmp_path):
    path = tmp_path / "p.phototheo"
    _type_without_enter(window, qtbot, 0, 3, "-56.9999")
    assert window.files.save_as(str(path))
    assert io.load(path).stations["L"].get(0, "x") == "-56.9999"


def test_closing_asks_about_the_cell_being_typed(window, qtbot):
    asked = []
    window.files.ask_save = lambda: asked.append(1) or "cancel"
    _type_without_enter(window, qtbot, 0, 3, "-56.9999")
    assert not window.close()
    assert asked and window.document.fieldbook.stations["L"].get(0, "x") == "-56.9999"


def test_f5_solves_with_the_cell_being_typed(window, qtbot):
    before = window.solution.images["L"].alpha_deg
    _type_without_enter(window, qtbot, 0, 3, "-50.0")
    with qtbot.waitSignal(window.runner.solved, timeout=10_000):
        window.menu_actions["solve"].trigger()
    assert window.solution.images["L"].alpha_deg != before


def test_enter_on_the_last_row_appends_a_row(window, qtbot):
    view = window.table_views["L"]
    model = window.table_models["L"]
    n = model.rowCount()
    window.show()
    view.setFocus()
    view.setCurrentIndex(model.index(n - 1, 0))
    QTest.keyClick(view, Qt.Key.Key_Return)
    assert model.rowCount() == n + 1 and view.currentIndex().row() == n
    window.undo_stack.undo()
    assert model.rowCount() == n


@pytest.mark.parametrize("lang, words", [("en", ("Undo", "x in row 1 of the left table")),
                                         ("ru", ("Отменить", "x в строке 1 левой таблицы"))])
def test_undo_says_what_it_undoes_in_the_language(window, lang, words):
    window.set_language(lang)
    model = window.table_models["L"]
    model.setData(model.index(0, 3), "-56.8")
    text = window.menu_actions["undo"].text()
    assert all(w in text for w in words), text


def test_cell_problems_read_in_the_interface_language(window):
    model = window.table_models["L"]
    model.setData(model.index(0, 1), "12°6O'")
    tip = lambda: model.data(model.index(0, 1), Qt.ItemDataRole.ToolTipRole)  # noqa: E731
    assert "is not an angle" in tip()
    window.set_language("ru")
    assert "не угол" in tip() and "12°6O'" in tip()
