"""Editing the field book: typing, pasting, rows, undo/redo and Use all change the solution."""

from __future__ import annotations

import math

from PySide6.QtCore import Qt
from PySide6.QtWidgets import QApplication, QLineEdit


def alpha(window, st="L"):
    return window.solution.images[st].alpha_deg


def test_typing_a_dms_value_changes_the_solution(window, qtbot):
    before = alpha(window)
    view, model = window.table_views["L"], window.table_models["L"]
    window.show()
    qtbot.waitExposed(window)
    view.setFocus()
    view.setCurrentIndex(model.index(0, 1))
    qtbot.keyClick(view, Qt.Key.Key_F2)
    editor = view.viewport().findChild(QLineEdit)
    assert editor is not None
    editor.selectAll()
    qtbot.keyClicks(editor, "331°01'00\"")
    qtbot.keyClick(editor, Qt.Key.Key_Return)
    # the delegate commits through a queued call
    qtbot.waitUntil(lambda: view.state() == view.State.NoState, timeout=2000)
    assert model.table.get(0, "lam") == "331°01'00\""
    assert view.currentIndex().row() == 1  # Enter moves down, as in a spreadsheet
    with qtbot.waitSignal(window.runner.solved, timeout=5000):
        pass  # the debounced solve, off the GUI thread
    assert window.solution.images["L"].success
    assert abs(alpha(window) - before) > 1e-4
    assert window.document.modified and window.windowTitle().split(" — ")[0].endswith("*")


def test_paste_a_block_with_decimal_commas_is_one_undo_step(window):
    model = window.table_models["R"]
    n = len(model.table)
    rows_before = model.table.copy()
    block = "A1\t350°10'00\"\t1 30 00\t12,5\t-3,25\r\nA2\t351.5\t-2,25\t-20,125\t8,5\r\n"
    window.gestures.paste("R", n - 1, 0, block)  # the last row and one past it
    assert len(model.table) == n + 1
    assert list(model.table.row(n - 1).values())[:5] == ["A1", "350°10'00\"", "1 30 00", "12,5",
                                                     "-3,25"]
    assert model.table.get(n, "point") == "A2" and model.table.get(n, "x") == "-20,125"
    solution = window.solve_now()
    assert not solution.skipped  # commas and DMS all parse
    assert "A2" in set(solution.images["R"].points.point)
    window.undo_stack.undo()
    assert model.table == rows_before
    window.undo_stack.redo()
    assert model.table.get(n, "point") == "A2"


def test_view_paste_from_clipboard(window):
    view, model = window.table_views["L"], window.table_models["L"]
    QApplication.clipboard().setText("7,125\t-1,5\n8,25\t2,75")
    view.setCurrentIndex(model.index(0, 3))
    view.paste_clipboard()
    assert [[model.table.get(r, c) for c in ("x", "z")] for r in (0, 1)] == [["7,125", "-1,5"],
                                                                        ["8,25", "2,75"]]
    view.selectionModel().clearSelection()
    view.setCurrentIndex(model.index(0, 3))
    view.selectRow(0)
    view.copy_selection()
    assert QApplication.clipboard().text().split("\t")[3:5] == ["7,125", "-1,5"]


def test_undo_redo_of_a_typed_cell(window):
    model = window.table_models["L"]
    old = model.table.get(1, "x")
    before = alpha(window)
    model.setData(model.index(1, 3), "0,5")
    window.solve_now()
    changed = alpha(window)
    assert changed != before
    window.undo_stack.undo()
    assert model.table.get(1, "x") == old
    assert math.isclose(window.solve_now().images["L"].alpha_deg, before, abs_tol=1e-12)
    window.undo_stack.redo()
    assert model.table.get(1, "x") == "0,5"
    assert math.isclose(window.solve_now().images["L"].alpha_deg, changed, abs_tol=1e-12)


def test_toggling_use_changes_the_solution(window):
    model = window.table_models["L"]
    before = window.solution.images["L"]
    model.setData(model.index(0, 5), Qt.CheckState.Unchecked.value,
                  Qt.ItemDataRole.CheckStateRole)
    assert not model.table.get(0, "use")
    after = window.solve_now().images["L"]
    assert after.dof == before.dof - 2
    assert after.alpha_deg != before.alpha_deg
    assert not bool(after.points.used[0])


def test_insert_and_delete_rows_with_undo(window):
    view, model = window.table_views["L"], window.table_models["L"]
    n = len(model.table)
    first = model.table.get(0, "point")
    view.setFocus()
    view.setCurrentIndex(model.index(0, 0))
    window.gestures.insert_row()
    assert len(model.table) == n + 1 and model.table.get(0, "point") == ""
    assert window.solve_now().images["L"].success  # a blank row is not a mistake
    view.selectRow(1)
    window.gestures.delete_rows()
    assert len(model.table) == n and model.table.get(1, "point") != first
    window.undo_stack.undo()
    window.undo_stack.undo()
    assert len(model.table) == n and model.table.get(0, "point") == first


def test_project_settings_are_undoable_and_resolve(window):
    panel = window.project_panel
    box = panel.widgets["settings.model"]
    box.setCurrentIndex(box.findData("convergent"))
    assert window.document.fieldbook.settings.model == "convergent"
    solution = window.solve_now()
    assert solution.model == "convergent" and solution.images["L"].sigma_arcsec["omega"] is None
    window.undo_stack.undo()
    assert window.document.fieldbook.settings.model == "general"
    assert box.currentData() == "general"


def test_clicking_a_plot_point_selects_its_row(window):
    window.select_point("R", window.table_models["R"].table.get(3, "point"))
    assert window.table_views["R"].currentIndex().row() == 3
    assert window.results.points_view.selectionModel().selectedRows()
    assert window.selected[0] == "R"


def test_selecting_a_row_highlights_the_point(window, qtbot):
    model = window.table_models["L"]
    window.table_views["L"].setCurrentIndex(model.index(4, 1))
    assert window.plots.selected == ("L", model.table.get(4, "point"))


def test_a_click_on_a_plot_point_selects_its_row(window, qtbot):
    """A real mouse press at the point's pixel: matplotlib's own hit-testing (the artist's
    picker radius) must find the point, and the window selects its row."""
    from PySide6.QtCore import QPoint
    from PySide6.QtTest import QTest

    window.resize(1400, 900)
    window.show()
    qtbot.waitExposed(window)
    plots = window.plots
    plots.setCurrentIndex(list(plots.pages).index("vectors"))
    page = plots.pages["vectors"]
    plots.redraw("vectors", force=True)
    page.canvas.draw()
    artists = [a for ax in page.figure.axes for a in ax.collections
               if getattr(a, "point_names", None) and a.station == "R"]
    assert artists, "the plot has pickable points"
    artist = artists[0]
    x, y = artist.get_offset_transform().transform(artist.get_offsets()[2])
    ratio = page.canvas.device_pixel_ratio
    pos = QPoint(round(x / ratio), round((page.figure.bbox.height - y) / ratio))
    got = []
    plots.point_picked.connect(lambda st, p: got.append((st, p)))
    QTest.mouseClick(page.canvas, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, pos)
    assert got == [("R", artist.point_names[2])]
    row = window.table_models["R"].row_of_point(artist.point_names[2])
    assert window.table_views["R"].currentIndex().row() == row
    # and a click far from every point picks nothing
    QTest.mouseClick(page.canvas, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier,
                     QPoint(2, 2))
    assert len(got) == 1


def test_changing_the_angle_unit_re_reads_the_angles(window):
    """A bare number is converted (its meaning kept); a DMS text stays as typed but is shown and
    checked in the new unit, so every angle cell of every table must be told to repaint — the
    rewritten cells alone do not cover the DMS ones."""
    model = window.table_models["L"]
    model.setData(model.index(0, 1), "45")  # a bare number: degrees in dms
    model.setData(model.index(1, 1), "12°30'00\"")  # says its unit
    lam, beta = 1, 2
    repainted = {st: set() for st in window.table_models}
    for st, m in window.table_models.items():
        m.dataChanged.connect(lambda tl, br, *_, st=st: repainted[st].update(
            (r, c) for r in range(tl.row(), br.row() + 1)
            for c in range(tl.column(), br.column() + 1)))
    box = window.project_panel.widgets["settings.angle_unit"]
    box.setCurrentIndex(box.findData("gon"))
    assert window.document.fieldbook.settings.angle_unit == "gon"
    assert model.table.get(0, "lam") == "50" and model.table.get(1, "lam") == "12°30'00\""
    for st, m in window.table_models.items():
        cells = {(r, c) for r in range(m.rowCount()) for c in (lam, beta)}
        assert cells <= repainted[st], st
    assert window.solve_now().model == "general"
