"""Object points in the window: the point kind column (control / new) and
Edit → Add new point (Ctrl+Shift+N), one undo step over both station tables."""

from __future__ import annotations

from pathlib import Path

from PySide6.QtCore import Qt

from app.gui.book.fieldbook_table import MODEL_COLUMNS
from app.gui.book.new_point import fresh_name
from app.model import SetCells
from app.objects_model import SetCoordinate

KIND, X = MODEL_COLUMNS.index("kind"), MODEL_COLUMNS.index("x")


def test_fresh_names():
    assert fresh_name(["1", "2", "10", "A"]) == "11"
    assert fresh_name(["P7", "Q"]) == "P8"
    assert fresh_name(["P7", "P8", "P3"]) == "P4"
    assert fresh_name(["P1", "P2", "P3"]) == "P4"
    assert fresh_name(["A", "B"]) == "N1" and fresh_name([]) == "N1"


def test_an_orientation_only_book_hides_the_kind(window):
    assert window.table_views["L"].isColumnHidden(KIND)


def test_ctrl_shift_n_adds_a_new_point_to_both_tables_in_one_step(window, qtbot):
    window.show()
    fb = window.document.fieldbook
    n = {st: len(fb.stations[st]) for st in "LR"}
    names = set(fb.stations["L"].cells("point")) | set(fb.stations["R"].cells("point"))
    steps = window.undo_stack.count()
    view = window.table_views["R"]
    view.setFocus()
    qtbot.waitUntil(lambda: window.gestures.focused_station() == "R")
    action = window.menu_actions["add_new_point"]
    assert action.shortcut().toString() == "Ctrl+Shift+N"
    assert action in window.menus["edit"].actions()
    action.trigger()
    assert window.undo_stack.count() == steps + 1
    name = fb.stations["L"].column("point")[-1]
    assert name and name not in names and fb.stations["R"].column("point")[-1] == name
    assert {st: len(fb.stations[st]) for st in "LR"} == {st: n[st] + 1 for st in "LR"}
    assert view.currentIndex().row() == n["R"] and view.currentIndex().column() == X
    window.undo_stack.undo()
    assert {st: len(fb.stations[st]) for st in "LR"} == n


def test_the_kind_column_says_control_or_new(window):
    window.add_new_point()
    fb = window.document.fieldbook
    model, view = window.table_models["L"], window.table_views["L"]
    row = len(fb.stations["L"]) - 1
    for st in "LR":
        window.push(SetCells(st, [(row, "x", "", "12.5"), (row, "z", "", "-3.25")]))
    assert window.table_views["L"].isColumnHidden(KIND)  # nothing of coordinates yet
    # a control point by coordinates: the book now says something of the object frame
    _coordinate_row(window)
    assert not view.isColumnHidden(KIND)
    assert model.headerData(KIND, Qt.Orientation.Horizontal) == "Kind"
    assert model.data(model.index(row, KIND)) == "new"
    assert model.data(model.index(0, KIND)) == "control"  # λ, β measured
    assert not model.flags(model.index(row, KIND)) & Qt.ItemFlag.ItemIsEditable
    assert not model.setData(model.index(row, KIND), "control")


def _coordinate_row(window):
    """Coordinates of a point that has no λ, β in the book: computed, a control point."""
    from app.objects_model import InsertCoordinateRows

    window.push(InsertCoordinateRows(0))
    window.push(SetCoordinate(0, "point", "", "Q1"))


def test_a_new_point_follows_the_measured_series_not_the_coordinates():
    assert fresh_name(["C1", "K1", "P5", "P6"], ["K1", "K2", "K3"]) == "P7"
    assert fresh_name(["P1"], ["P2"]) == "P3"  # a name the coordinates hold is taken
    assert fresh_name(["1", "2"], ["3"]) == "4"


def test_add_new_point_in_the_survey_sample_proposes_p7(make_window):
    from app.model import normalised
    from core.run import io

    sample = Path(__file__).resolve().parents[2] / "resources" / "samples" / "survey_pair.csv"
    window = make_window(normalised(io.load(sample)))
    window.add_new_point()
    assert window.document.fieldbook.stations["L"].column("point")[-1] == "P7"
