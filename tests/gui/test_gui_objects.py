"""The window's object points: catalogue, plan view, stations panel, live with the orientation."""

from __future__ import annotations

from PySide6.QtCore import Qt

from app.model import normalised
from tests.synthetic.synth_objects import objects_pair


def _survey_window(make_window):
    fb, truth = objects_pair(1)
    return make_window(normalised(fb)), truth


def test_catalogue_lists_every_point_and_passes_modeltester(make_window, qtmodeltester):
    window, truth = _survey_window(make_window)
    model = window.objects_view.model
    assert model.rowCount() == len(truth["points"])
    qtmodeltester.check(model, force_py=True)
    names = {model.index(r, 0).data() for r in range(model.rowCount())}
    assert names == set(truth["points"])
    kinds = {model.index(r, 0).data(): model.index(r, 1).data() for r in range(model.rowCount())}
    assert kinds["P1"] == "new" and kinds["K1"] == "control"
    assert "intersected" in window.objects_view.note.text()
    assert window.stages.is_stage_visible("objects")


def test_the_plan_is_drawn_when_its_tab_is_shown_not_at_each_solve(make_window):
    window, truth = _survey_window(make_window)
    ov = window.objects_view
    assert ov.currentIndex() == 0 and ov.plan_stale and not ov.figure.axes  # start: catalogue
    ov.setCurrentIndex(1)
    names = {n for ax in ov.figure.axes for c in ax.collections
             for n in getattr(c, "point_names", ())}
    assert not ov.plan_stale and names == set(truth["points"])
    window.solve_now()  # a solve while the plan is shown draws it again at once
    assert not ov.plan_stale and ov.figure.axes


def test_catalogue_sorts_by_a_column(make_window):
    window, _ = _survey_window(make_window)
    view, model = window.objects_view.table, window.objects_view.model
    view.sortByColumn(3, Qt.SortOrder.AscendingOrder)  # N
    values = [float(model.index(r, 3).data()) for r in range(model.rowCount())]
    assert values == sorted(values)
    view.sortByColumn(3, Qt.SortOrder.DescendingOrder)
    values = [float(model.index(r, 3).data()) for r in range(model.rowCount())]
    assert values == sorted(values, reverse=True)


def test_a_catalogue_row_selects_the_point_in_the_field_book(make_window, qtbot):
    window, _ = _survey_window(make_window)
    ov = window.objects_view
    row = next(r for r in range(ov.model.rowCount()) if ov.model.index(r, 0).data() == "C4")
    ov._row_clicked(ov.model.index(row, 2))
    st, point = window.selected
    assert point == "C4"
    view = window.table_views[st]
    assert window.table_models[st].table.get(view.currentIndex().row(), "point") == "C4"


def test_plan_pick_selects_the_point(make_window, qtbot):
    """A real mouse press at the point's pixel, through matplotlib's hit-testing."""
    from PySide6.QtCore import QPoint
    from PySide6.QtTest import QTest

    window, _ = _survey_window(make_window)
    window.resize(1400, 900)
    window.stages.show_stage("objects")
    window.show()
    qtbot.waitExposed(window)
    ov = window.objects_view
    ov.setCurrentIndex(1)  # the plan
    qtbot.waitUntil(ov.canvas.isVisible)
    ov.canvas.draw()
    scatter = next(c for ax in ov.figure.axes for c in ax.collections
                   if getattr(c, "point_names", None))
    x, y = scatter.get_offset_transform().transform(scatter.get_offsets()[0])
    ratio = ov.canvas.device_pixel_ratio
    pos = QPoint(round(x / ratio), round((ov.figure.bbox.height - y) / ratio))
    assert window.selected is None or window.selected[1] != scatter.point_names[0]
    QTest.mouseClick(ov.canvas, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, pos)
    assert window.selected is not None and window.selected[1] == scatter.point_names[0]


def test_stations_edit_is_undoable_and_resolves_live(make_window, qtbot):
    window, truth = _survey_window(make_window)
    edit = window.stations_panel.edits["station_R"]
    old = edit.text()
    edit.setText("5200 7400")  # half a station: named, nothing crashes, no catalogue
    edit.editingFinished.emit()
    sol = window.solve_now()
    assert sol.objects is None
    assert any(p.column == "station_R" for p in sol.skipped)
    assert window.document.fieldbook.objects.keys["station_R"] == "5200 7400"
    assert window.objects_view.model.rowCount() == 0
    assert "without H" in window.objects_view.note.text()
    window.undo_stack.undo()
    assert window.stations_panel.edits["station_R"].text() == old
    sol = window.solve_now()
    assert sol.objects is not None and window.objects_view.model.rowCount() == len(
        truth["points"])


def test_curvature_off_changes_the_heights(make_window):
    window, _ = _survey_window(make_window)
    h_on = window.solution.objects.points.to_frame().set_index("point")["H"]
    window.stations_panel.curvature.setChecked(False)
    assert window.document.fieldbook.objects.keys["curvature"] == "off"
    sol = window.solve_now()
    h_off = sol.objects.points.to_frame().set_index("point")["H"]
    assert ((h_on - h_off).abs() > 0.01).all()  # c(D) at 1–3 km is 7–60 cm


def test_a_book_without_stations_says_so(window):
    assert not window.stages.is_stage_visible("objects")  # nothing to show there yet
    assert not window.stages.show_stage("objects")
    assert window.objects_view.model.rowCount() == 0
    assert "station_L" in window.objects_view.note.text()


def test_russian_labels(make_window):
    window, _ = _survey_window(make_window)
    window.set_language("ru")
    assert window.objects_view.tabText(0) == "Каталог координат"
    assert window.objects_view.model.index(
        next(r for r in range(window.objects_view.model.rowCount())
             if window.objects_view.model.index(r, 0).data() == "P1"), 1).data() == "новая"


def test_coordinates_are_edited_as_typed_undoable_and_tinted(make_window, qtmodeltester):
    from app.gui.book.fieldbook_table import INVALID

    window, truth = _survey_window(make_window)
    model = window.coordinates_model
    qtmodeltester.check(model, force_py=True)
    assert model.rowCount() == 3
    row = [model.index(r, 0).data() for r in range(3)].index("K1")
    old = model.index(row, 3).data()
    model.setData(model.index(row, 3), "12,5x")  # H: not a number, kept as typed
    assert model.index(row, 3).data() == "12,5x"
    assert model.data(model.index(row, 3), Qt.ItemDataRole.BackgroundRole) == INVALID
    assert "not a number" in model.data(model.index(row, 3), Qt.ItemDataRole.ToolTipRole)
    assert "coordinates" in window.undo_stack.undoText()
    sol = window.solve_now()
    assert any(p.point == "K1" and p.column == "H" for p in sol.skipped)
    window.undo_stack.undo()
    assert model.index(row, 3).data() == old
    assert model.data(model.index(row, 3), Qt.ItemDataRole.BackgroundRole) is None


def test_a_control_point_added_by_coordinates_orients_and_is_intersected(make_window):
    window, truth = _survey_window(make_window)
    model = window.coordinates_model
    view = window.objects_view.coordinates
    view.add.click()
    assert model.rowCount() == 4
    e, n, h = truth["points"]["P2"]  # a new point becomes a control point by coordinates
    for col, text in enumerate(["P2", f"{e:.4f}", f"{n:.4f}", f"{h:.4f}"]):
        model.setData(model.index(3, col), text)
    sol = window.solve_now()
    assert sol.success and not sol.skipped
    pts = sol.objects.points.to_frame().set_index("point")
    assert pts.loc["P2", "kind"] == "control"
    assert pts.loc["P2", "known_d_m"] < 5 * pts.loc["P2", "sigma_N"]
    assert "P2" in list(sol.images["L"].points.point)  # its computed λ, β orient the image
    window.undo_stack.undo()  # H
    window.undo_stack.undo()  # N
    window.undo_stack.undo()  # E
    window.undo_stack.undo()  # name
    window.undo_stack.undo()  # the row
    assert model.rowCount() == 3


def test_directions_computed_from_coordinates_are_shown_read_only(make_window):
    from app.gui.book.fieldbook_table import COMPUTED

    window, _ = _survey_window(make_window)
    model = window.table_models["L"]
    row = model.row_of_point("K1")
    lam = model.index(row, 1)
    assert model.table.get(row, "lam") == ""  # nothing typed
    assert "°" in model.data(lam)  # shown in the book's unit
    assert model.data(lam, Qt.ItemDataRole.ForegroundRole) == COMPUTED
    assert "coordinates" in model.data(lam, Qt.ItemDataRole.ToolTipRole)
    assert not model.flags(lam) & Qt.ItemFlag.ItemIsEditable
    measured = model.index(model.row_of_point("C1"), 1)
    assert model.flags(measured) & Qt.ItemFlag.ItemIsEditable
    new = model.index(model.row_of_point("P1"), 1)
    assert model.data(new) == ""  # a new point has no directions at all


def test_new_points_blank_directions_are_not_tinted(make_window):
    from app.gui.book.fieldbook_table import INVALID

    window, _ = _survey_window(make_window)
    model = window.table_models["R"]
    cell = model.index(model.row_of_point("P3"), 1)
    assert model.data(cell, Qt.ItemDataRole.BackgroundRole) != INVALID
    assert "new point" in model.data(cell, Qt.ItemDataRole.ToolTipRole)
    assert model.flags(cell) & Qt.ItemFlag.ItemIsEditable  # typing λ makes it a control point
