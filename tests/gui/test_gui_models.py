"""The table models keep the Qt model contract and show typed text, tints and tooltips."""

from __future__ import annotations

from PySide6.QtCore import Qt

from app.gui.fieldbook_table import INVALID, FieldBookTableModel
from app.gui.results_view import POINT_COLUMNS, FrameTableModel
from app.model import Document, example_fieldbook


def test_fieldbook_model_passes_modeltester(qtmodeltester, tmp_path):
    model = FieldBookTableModel(Document(example_fieldbook(), recovery_dir=tmp_path), "L")
    qtmodeltester.check(model, force_py=True)


def test_results_models_pass_modeltester(qtmodeltester, window):
    qtmodeltester.check(window.results.points_model, force_py=True)
    qtmodeltester.check(window.results.parallax_model, force_py=True)
    qtmodeltester.check(FrameTableModel(POINT_COLUMNS), force_py=True)


def test_cells_are_shown_as_typed(window):
    model = window.table_models["L"]
    typed = model.table.get(0, "lam")
    assert model.data(model.index(0, 1)) == typed
    assert model.data(model.index(0, 5), Qt.ItemDataRole.CheckStateRole) == Qt.CheckState.Checked
    assert model.data(model.index(0, 1), Qt.ItemDataRole.BackgroundRole) is None


def test_invalid_cell_is_tinted_with_a_tooltip(window):
    model = window.table_models["L"]
    model.setData(model.index(2, 1), "12°75'00\"")
    assert model.data(model.index(2, 1)) == "12°75'00\""  # kept as typed
    assert model.data(model.index(2, 1), Qt.ItemDataRole.BackgroundRole) == INVALID
    assert "minutes" in model.data(model.index(2, 1), Qt.ItemDataRole.ToolTipRole)
    model.setData(model.index(3, 3), "")
    assert model.data(model.index(3, 3), Qt.ItemDataRole.BackgroundRole) == INVALID
    solution = window.solve_now()
    assert solution.images["L"].success  # the other rows still solve
    assert {(p.station, p.row) for p in solution.skipped} == {("L", 2), ("L", 3)}
    assert "L3" in window.results.skipped.text() and "L4" in window.results.skipped.text()
    assert "skipped" in window.status.text()


def test_duplicate_point_name_is_tinted(window):
    model = window.table_models["R"]
    first = model.table.get(0, "point")
    model.setData(model.index(1, 0), first)
    window.solve_now()
    assert model.data(model.index(1, 0), Qt.ItemDataRole.BackgroundRole) == INVALID
    assert "already" in model.data(model.index(1, 0), Qt.ItemDataRole.ToolTipRole)


def test_a_change_made_on_the_document_reaches_every_view(window, qtbot):
    """The table models and the coordinates follow the document's events: an edit applied to
    the document itself, not through the window, is shown the same."""
    from app.model import InsertRows, SetCells

    model, doc = window.table_models["L"], window.document
    changed = []
    model.dataChanged.connect(lambda tl, br, roles=(): changed.append((tl.row(), br.row())))
    doc.apply(SetCells("L", [(2, "x", doc.fieldbook.stations["L"].get(2, "x"), "abc")]))
    assert changed and changed[0] == (2, 2)
    assert model.data(model.index(2, 3), Qt.ItemDataRole.BackgroundRole) == INVALID
    n = model.rowCount()
    with qtbot.waitSignal(model.rowsInserted):
        doc.apply(InsertRows("L", 0, 2))
    assert model.rowCount() == n + 2 and model.data(model.index(0, 0)) == ""
    assert "*" in window.windowTitle()  # the title follows the document's dirty flag
