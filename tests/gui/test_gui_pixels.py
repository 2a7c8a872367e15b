"""u, v of a scanned plate in the field-book tables (§9): shown when a station has a plate
or pixels, editable and tinted like other cells; the x, z derived from them read-only."""

from __future__ import annotations

import pytest
from PySide6.QtCore import Qt

from app.gui.book.fieldbook_table import DERIVED, INVALID, MODEL_COLUMNS
from tests.synthetic.synth_plate import scanned_pair

U, V, X, Z = (MODEL_COLUMNS.index(c) for c in ("u", "v", "x", "z"))


@pytest.fixture
def scanned(make_window):
    fb, truth = scanned_pair()
    return make_window(fb), truth


def test_an_orientation_only_book_hides_u_v(window):
    view = window.table_views["L"]
    assert view.model().columnCount() == len(MODEL_COLUMNS)
    assert view.isColumnHidden(U) and view.isColumnHidden(V)
    assert not view.isColumnHidden(X)


def test_a_scanned_book_shows_u_v_and_the_derived_x_z(scanned):
    w, truth = scanned
    view, model = w.table_views["L"], w.table_models["L"]
    assert not view.isColumnHidden(U) and not view.isColumnHidden(V)
    assert model.headerData(U, Qt.Orientation.Horizontal) == "u (px)"
    table = w.document.fieldbook.stations["L"]
    row = next(i for i in range(len(table)) if str(table.get(i, "u")).strip())
    assert str(table.get(row, "x")) == ""  # the book keeps u, v only
    assert model.data(model.index(row, U)) == table.get(row, "u")
    x = model.data(model.index(row, X))
    assert x and model.data(model.index(row, X), Qt.ItemDataRole.ForegroundRole) == DERIVED
    assert model.data(model.index(row, Z), Qt.ItemDataRole.ToolTipRole) == \
        "from u, v through the interior orientation"
    assert not model.flags(model.index(row, X)) & Qt.ItemFlag.ItemIsEditable
    assert model.flags(model.index(row, U)) & Qt.ItemFlag.ItemIsEditable
    # the derived x, z are those of the point on the plate, to well under 0.01 mm
    # (the marks carry 0.3 px noise, the pixels 0.01 px)
    w.solve_now()
    pts = w.solution.images["L"].points
    i = list(pts.point).index(str(table.get(row, "point")))
    assert abs(float(x) - float(pts.x[i])) < 1e-3


def test_u_v_are_edited_in_one_undo_step_and_a_bad_one_is_tinted(scanned, qtbot):
    w, _ = scanned
    model = w.table_models["L"]
    table = w.document.fieldbook.stations["L"]
    row = next(i for i in range(len(table)) if str(table.get(i, "u")).strip())
    old = table.get(row, "u")
    steps = w.undo_stack.count()
    assert model.setData(model.index(row, U), "12a")
    assert table.get(row, "u") == "12a" and w.undo_stack.count() == steps + 1
    assert model.data(model.index(row, U), Qt.ItemDataRole.BackgroundRole) == INVALID
    assert model.data(model.index(row, X)) == ""  # nothing derived from a bad u
    assert model.flags(model.index(row, X)) & Qt.ItemFlag.ItemIsEditable
    w.undo_stack.undo()
    assert table.get(row, "u") == old
    assert model.data(model.index(row, X), Qt.ItemDataRole.ForegroundRole) == DERIVED


def test_typing_u_v_in_a_book_without_a_plate_shows_the_columns(window):
    view, model = window.table_views["R"], window.table_models["R"]
    assert view.isColumnHidden(U)
    table = window.document.fieldbook.stations["R"]
    from app.model import SetCells

    window.push(SetCells("R", [(0, "u", table.get(0, "u"), "100"), (0, "v", "", "200")]))
    assert not view.isColumnHidden(U)
    # without an interior orientation nothing is derived; x, z stay as typed
    assert model.data(model.index(0, X)) == str(table.get(0, "x"))
    window.undo_stack.undo()
    assert view.isColumnHidden(U)


def test_the_model_of_a_scanned_book_passes_modeltester(scanned, qtmodeltester):
    w, _ = scanned
    qtmodeltester.check(w.table_models["L"], force_py=True)
