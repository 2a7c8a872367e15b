"""The table models keep the Qt model contract and show typed text, tints and tooltips."""

from __future__ import annotations

import numpy as np
import pytest
from PySide6.QtCore import QPersistentModelIndex, Qt

from app.gui.book.fieldbook_table import INVALID, FieldBookTableModel
from app.gui.columns_model import ColumnsModel, Rows
from app.gui.orientation.results_frames import POINT_COLUMNS
from app.model import Document, example_fieldbook


def test_fieldbook_model_passes_modeltester(qtmodeltester, tmp_path):
    model = FieldBookTableModel(Document(example_fieldbook(), recovery_dir=tmp_path), "L")
    qtmodeltester.check(model, force_py=True)


def test_results_models_pass_modeltester(qtmodeltester, window):
    qtmodeltester.check(window.results.points_model, force_py=True)
    qtmodeltester.check(window.results.parallax_model, force_py=True)
    qtmodeltester.check(ColumnsModel(POINT_COLUMNS), force_py=True)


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


def _rows(values, names=None):
    n = len(values)
    names = names if names is not None else [f"p{i}" for i in range(n)]
    return Rows({"point": np.array(names, dtype=object), "v": np.array(values, dtype=float)},
                np.zeros(n, bool), np.zeros(n, bool))


def _column(model, c):
    return [model.data(model.index(r, c)) for r in range(model.rowCount())]


def test_the_results_model_sorts_stably_both_ways_nan_first(qapp):
    model = ColumnsModel([("point", "Point", None), ("v", "v", 1)])
    model.set_rows(_rows([2.0, np.nan, 1.0, 2.0, 1.0]))
    model.sort(1, Qt.SortOrder.AscendingOrder)
    assert _column(model, 0) == ["p1", "p2", "p4", "p0", "p3"]  # equal values keep their order
    model.sort(1, Qt.SortOrder.DescendingOrder)
    assert _column(model, 0) == ["p0", "p3", "p2", "p4", "p1"]
    model.sort(-1)
    assert _column(model, 0) == [f"p{i}" for i in range(5)]


def test_the_results_model_keeps_the_selection_on_its_row_when_sorted(qapp):
    model = ColumnsModel([("point", "Point", None), ("v", "v", 1)])
    model.set_rows(_rows([3.0, 1.0, 2.0]))
    kept = QPersistentModelIndex(model.index(0, 0))  # p0, as a view's selection keeps it
    model.sort(1, Qt.SortOrder.AscendingOrder)
    assert kept.row() == 2 and model.data(model.index(kept.row(), 0)) == "p0"


def test_a_solution_of_as_many_rows_changes_the_cells_without_a_reset(qapp):
    model = ColumnsModel([("point", "Point", None), ("v", "v", 1)],
                         texts={"point": str.upper})
    model.set_rows(_rows([1.0, 2.0]))
    resets, changes = [], []
    model.modelReset.connect(lambda: resets.append(1))
    model.dataChanged.connect(lambda *a: changes.append(1))
    model.set_rows(_rows([5.0, 6.0], ["a", "b"]))
    assert not resets and changes and _column(model, 0) == ["A", "B"]
    assert _column(model, 1) == ["5.0", "6.0"]
    model.set_rows(_rows([1.0]))
    assert resets == [1] and model.rowCount() == 1


@pytest.mark.parametrize("descending", [False, True])
@pytest.mark.parametrize("kind", ["text", "numbers"])
def test_stable_order_agrees_with_pythons_stable_sort(kind, descending):
    """Qt sorts stably both ways: equal keys keep their rows' order (Python's ``sorted`` with
    ``reverse=True`` does the same), for names with many ties and for numbers."""
    from app.gui.columns_model import stable_order

    rng = np.random.default_rng(7)
    for n in (0, 1, 2, 7, 500):
        numbers = rng.integers(0, max(1, n // 5), n).astype(float)
        key = np.array([f"P{int(v)}" for v in numbers]) if kind == "text" else numbers
        ref = sorted(range(n), key=lambda i: key[i], reverse=descending)
        assert list(stable_order(key, descending)) == ref
