"""Measuring on the scan in the window, with the core's plates (§9): the bundled scanned
sample, a click into the selected row, one undo step, dragging, fiducials, predictions."""

from __future__ import annotations

from importlib.resources import files

import pytest
from PySide6.QtCore import QPoint, QPointF, Qt
from PySide6.QtTest import QTest

SAMPLE = files("resources.samples") / "scanned_pair.csv"


@pytest.fixture
def scanned(make_window, qtbot, tmp_path):
    from core.run import io

    fb = io.load(str(SAMPLE))
    w = make_window(fb)
    w.document.source = str(SAMPLE)  # as if opened from the file: the scans are beside it
    for panel in w.plates.panels.values():
        panel.cache_root = tmp_path / "cache"
    w.show()
    w.solve_now()
    w.plates.refresh()
    for panel in w.plates.panels.values():
        panel.wait_loaded()
    return w


def _click(view, u: float, v: float) -> None:
    at = view.viewportTransform().map(QPointF(u, v))
    QTest.mouseClick(view.viewport(), Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier,
                     QPoint(int(at.x()), int(at.y())))


def test_the_scan_of_the_field_book_opens_with_its_marks(scanned):
    panel = scanned.plates.panels["L"]
    assert panel.view.pyramid is not None, panel.message.text()
    kinds = {k for k, _n in panel.view.markers}
    assert kinds == {"point", "fiducial"}
    assert panel.view.predictions  # the sample leaves points unmeasured
    assert panel.target.count() == 1 + len(scanned.document.fieldbook.plates["L"].fiducials)


def test_a_click_measures_the_selected_row_in_one_undo_step(scanned, qtbot):
    view = scanned.plates.panels["L"].view
    p = view.predictions[0]
    model = scanned.table_models["L"]
    row = model.row_of_point(p.name)
    scanned.table_views["L"].setCurrentIndex(model.index(row, 0))
    scanned.stages.show_stage("plates")
    view.centre_on(p.u, p.v, scale=4.0)
    count = scanned.undo_stack.count()
    _click(view, p.u, p.v)
    table = scanned.document.fieldbook.stations["L"]
    assert float(table.get(row, "u")) == pytest.approx(p.u, abs=0.2)
    assert float(table.get(row, "v")) == pytest.approx(p.v, abs=0.2)
    assert scanned.undo_stack.count() == count + 1
    qtbot.waitUntil(lambda: ("point", p.name) in view.markers)
    scanned.undo_stack.undo()
    assert str(table.get(row, "u")).strip() == ""
    qtbot.waitUntil(lambda: ("point", p.name) not in view.markers)


def test_dragging_a_marker_moves_its_point(scanned, qtbot):
    view = scanned.plates.panels["L"].view
    (_k, name), item = next((k, i) for k, i in view.markers.items() if k[0] == "point")
    row = scanned.table_models["L"].row_of_point(name)
    view.moved.emit(name, item.pos().x() + 3.0, item.pos().y() - 2.0)
    table = scanned.document.fieldbook.stations["L"]
    assert float(table.get(row, "u")) == pytest.approx(item.pos().x() + 3.0, abs=0.01)


def test_a_fiducial_is_measured_by_a_click(scanned, qtbot):
    panel = scanned.plates.panels["L"]
    fb = scanned.document.fieldbook
    first = fb.plates["L"].fiducials[0]
    panel.target.setCurrentIndex(1)
    assert panel.fiducial_target() == first.name
    panel.view.centre_on(first.u_px, first.v_px, scale=2.0)
    _click(panel.view, first.u_px + 1.0, first.v_px + 1.0)
    moved = fb.plates["L"].fiducials[0]
    assert moved.u_px == pytest.approx(first.u_px + 1.0, abs=0.3)
    assert panel.target.currentIndex() == 2  # on to the next mark
    assert scanned.undo_stack.undoText() == f"fiducial {first.name} of plate L"
    scanned.undo_stack.undo()
    assert fb.plates["L"].fiducials[0] == first


def _plate_of_book(make_window, tmp_path, text: str, station: str):
    """The plate panel of ``station`` in a window on ``text`` saved as tmp_path/book.csv."""
    from core.run import io

    book = tmp_path / "book.csv"
    book.write_text(text, encoding="utf-8")
    w = make_window(io.load(str(book)))
    w.document.source = str(book)
    panel = w.plates.panels[station]
    panel.cache_root = tmp_path / "cache"
    w.plates.refresh()
    panel.wait_loaded()
    return panel


def test_a_scan_outside_the_field_books_folder_is_named(make_window, tmp_path):
    text = SAMPLE.read_text(encoding="utf-8")
    outside = str(SAMPLE.parent / "scanned_pair_L.png")
    panel = _plate_of_book(make_window, tmp_path,
                           text.replace("scan_L: scanned_pair_L.png", f"scan_L: {outside}"), "L")
    assert panel.view.pyramid is not None
    assert "outside the folder" in panel.message.text() and outside in panel.message.text()


def test_a_missing_scan_of_the_field_book_is_named(make_window, tmp_path):
    # the book is copied, the PNGs stay behind
    panel = _plate_of_book(make_window, tmp_path, SAMPLE.read_text(encoding="utf-8"), "R")
    assert panel.view.pyramid is None
    assert panel.message.text() == f"{tmp_path / 'scanned_pair_R.png'}: the scan is not there"


def test_the_marks_follow_an_edit_when_the_plates_are_shown_not_before(scanned, monkeypatch):
    """An edit in the Book stage draws nothing on plates nobody sees (a big book spent
    0.13-0.23 s on it at each edit and solve); the stage brought to the front is current."""
    from PySide6.QtWidgets import QApplication

    from app.gui.book.fieldbook_columns import MODEL_COLUMNS
    from app.gui.plates import stage as plates_stage

    w = scanned
    assert w.stages.show_stage("book")
    drawn = []
    real = plates_stage.table_marks
    monkeypatch.setattr(plates_stage, "table_marks", lambda t: drawn.append(1) or real(t))
    t, model = w.document.fieldbook.stations["L"], w.table_models["L"]
    row = next(i for i in range(len(t)) if str(t.get(i, "u")).strip())
    name, u = str(t.get(row, "point")).strip(), float(t.get(row, "u")) + 5.0
    model.setData(model.index(row, MODEL_COLUMNS.index("u")), f"{u:.2f}")
    w.solve_now()
    QApplication.processEvents()
    assert drawn == []
    assert w.stages.show_stage("plates")
    QApplication.processEvents()
    assert drawn
    marker = next(m for (kind, n), m in w.plates.panels["L"].view.markers.items() if n == name)
    assert marker.pos().x() == pytest.approx(u, abs=0.01)
