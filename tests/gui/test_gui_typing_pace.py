"""Typing at a person's pace: a solve that lands while a cell is typed never touches it."""

from __future__ import annotations

from PySide6.QtCore import Qt
from PySide6.QtTest import QTest
from PySide6.QtWidgets import QAbstractItemView

from app.gui.book.fieldbook_columns import MODEL_COLUMNS


def _row_of(model, point):
    return next(i for i in range(model.rowCount())
                if str(model.table.get(i, "point")).strip() == point)


def _keys(qtbot, widget, text, pause_ms=30):
    for ch in text:
        QTest.keyClick(widget, ch)
        qtbot.wait(pause_ms)


def _editing(view):
    return view.state() == QAbstractItemView.State.EditingState


def test_a_solve_landing_while_z_is_typed_keeps_every_key(window, qtbot):
    view, model = window.table_views["L"], window.table_models["L"]
    window.show()
    row = _row_of(model, "6")
    x_col, z_col = MODEL_COLUMNS.index("x"), MODEL_COLUMNS.index("z")
    view.setFocus()
    view.setCurrentIndex(model.index(row, x_col))
    QTest.keyClick(view, Qt.Key.Key_F2)
    qtbot.waitUntil(lambda: _editing(view), timeout=2000)
    editor = view.indexWidget(model.index(row, x_col))
    editor.selectAll()
    with qtbot.waitSignal(window.runner.solved, timeout=10_000):
        _keys(qtbot, editor, "44.0658")
        QTest.keyClick(editor, Qt.Key.Key_Tab)
        qtbot.waitUntil(lambda: view.indexWidget(model.index(row, z_col)) is not None,
                        timeout=2000)
        z_editor = view.indexWidget(model.index(row, z_col))
        z_editor.selectAll()
        _keys(qtbot, z_editor, "17.7")  # the solve started by x lands meanwhile
    assert z_editor.text() == "17.7"
    _keys(qtbot, z_editor, "218")
    QTest.keyClick(z_editor, Qt.Key.Key_Return)
    qtbot.waitUntil(lambda: not _editing(view), timeout=2000)  # Enter commits queued
    table = window.document.fieldbook.stations["L"]
    assert table.get(row, "x") == "44.0658"
    assert table.get(row, "z") == "17.7218"


def test_results_tell_the_view_only_the_cells_that_changed(window, qtbot):
    model = window.table_models["L"]
    changed = []
    model.dataChanged.connect(lambda tl, br, roles=(): changed.append(
        (tl.row(), tl.column(), br.row(), br.column())))
    window.solve_now()
    qtbot.wait(50)
    assert changed == []  # the same book solved again: no cell looks different


def _survey(make_window):
    from pathlib import Path

    from app.model import normalised
    from core.run import io

    sample = Path(__file__).parents[2] / "resources" / "samples" / "survey_pair.csv"
    return make_window(normalised(io.load(sample)))


def test_coordinates_typed_with_tab_keep_the_cursor_and_the_names(make_window, qtbot):
    window = _survey(make_window)
    window.show()
    model = window.coordinates_model
    view = window.objects_view.coordinates.table
    row = [model.index(r, 0).data() for r in range(model.rowCount())].index("K1")
    names = [model.index(r, 0).data() for r in range(model.rowCount())]
    view.setFocus()
    view.setCurrentIndex(model.index(row, 1))
    QTest.keyClick(view, Qt.Key.Key_F2)
    qtbot.waitUntil(lambda: _editing(view), timeout=2000)
    editor = view.indexWidget(model.index(row, 1))
    editor.selectAll()
    _keys(qtbot, editor, "3792.0600")
    QTest.keyClick(editor, Qt.Key.Key_Tab)
    qtbot.wait(300)  # the pause: the edit is applied and the book solved meanwhile
    assert view.currentIndex().row() == row and view.currentIndex().column() == 2
    editor = view.indexWidget(model.index(row, 2))
    assert editor is not None
    editor.selectAll()
    _keys(qtbot, editor, "9493.0600")
    QTest.keyClick(editor, Qt.Key.Key_Return)
    qtbot.waitUntil(lambda: not _editing(view), timeout=2000)
    assert [model.index(r, 0).data() for r in range(model.rowCount())] == names
    assert model.index(row, 1).data() == "3792.0600"
    assert model.index(row, 2).data() == "9493.0600"


def test_a_coordinate_row_no_station_observes_is_flagged_on_its_name(make_window):
    from app.gui.book.fieldbook_table import INVALID

    window = _survey(make_window)
    model = window.coordinates_model
    row = [model.index(r, 0).data() for r in range(model.rowCount())].index("K1")
    assert model.data(model.index(row, 0), Qt.ItemDataRole.BackgroundRole) is None
    model.setData(model.index(row, 0), "K1x")
    assert model.data(model.index(row, 0), Qt.ItemDataRole.BackgroundRole) == INVALID
    assert "observes" in model.data(model.index(row, 0), Qt.ItemDataRole.ToolTipRole)
    window.undo_stack.undo()
    assert model.data(model.index(row, 0), Qt.ItemDataRole.BackgroundRole) is None


def test_clicking_the_current_cell_and_typing_at_once_keeps_the_first_key(window, qtbot):
    view, model = window.table_views["L"], window.table_models["L"]
    window.show()
    qtbot.waitExposed(window)
    index = model.index(0, MODEL_COLUMNS.index("x"))
    view.setFocus()
    view.setCurrentIndex(index)
    centre = view.visualRect(index).center()
    QTest.mouseClick(view.viewport(), Qt.MouseButton.LeftButton, pos=centre)
    QTest.keyClick(view, "4")  # at once, before the double-click interval is over
    qtbot.waitUntil(lambda: _editing(view), timeout=2000)
    editor = view.indexWidget(index)
    qtbot.wait(600)  # past the interval: a delayed edit would start now
    _keys(qtbot, view.indexWidget(index) or editor, "2.5")
    QTest.keyClick(view.indexWidget(index), Qt.Key.Key_Return)
    qtbot.waitUntil(lambda: not _editing(view), timeout=2000)
    assert window.document.fieldbook.stations["L"].get(0, "x") == "42.5"


def test_the_first_keys_in_an_empty_cell_survive_a_solve_landing(window, qtbot):
    view, model = window.table_views["L"], window.table_models["L"]
    window.show()
    window.add_new_point()  # an empty x under the cursor; its solve is on its way
    index = view.currentIndex()
    assert MODEL_COLUMNS[index.column()] == "x" and model.data(index) == ""
    with qtbot.waitSignal(window.runner.solved, timeout=10_000):
        for ch in "-56":  # as a keyboard does: the first opens the editor, which has the rest
            QTest.keyClick(view.indexWidget(index) or view, ch)
            qtbot.wait(30)
    editor = view.indexWidget(index)
    assert _editing(view) and editor.text() == "-56"
    _keys(qtbot, editor, ",8300")
    assert editor.text() == "-56,8300"
    QTest.keyClick(editor, Qt.Key.Key_Return)
    qtbot.waitUntil(lambda: not _editing(view), timeout=2000)
    assert window.document.fieldbook.stations["L"].get(index.row(), "x") == "-56,8300"
