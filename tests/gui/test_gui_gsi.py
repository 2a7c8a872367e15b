"""File → Import directions…: a GSI file into a station's table, one undo step, conflicts asked."""

from __future__ import annotations

import pytest
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QDialog, QDialogButtonBox, QMessageBox

from app.gsi_merge import cell_text, plan_merge
from app.gui.book import gsi_import
from app.gui.book.gsi_import import GsiImportDialog, merge_into
from app.model import example_fieldbook
from core.book.cells import parse_cell
from core.book.fieldbook import Settings
from tests.synthetic.gsi_write import synthetic_readings, write_gsi

AZIMUTH_R = 73.5  # the example's base azimuth: the direction angle of R from L


def _gsi_of(table, path):
    """The left table's directions as a theodolite records them: exact in 0.1″, no c and i."""
    s = Settings()
    names = [str(p) for p in table.cells("point")]
    lam = [parse_cell("lam", t, s) for t in table.cells("lam")]
    beta = [parse_cell("beta", t, s) for t in table.cells("beta")]
    sights = synthetic_readings(names, lam, beta, "L", AZIMUTH_R, 17.25, c_arcsec=0.0,
                                i_arcsec=0.0)
    path.write_text(write_gsi(sights, "dms", True), encoding="ascii")
    return path


@pytest.fixture
def book_and_file(tmp_path):
    fb = example_fieldbook()
    assert fb.settings.base_azimuth == AZIMUTH_R
    path = _gsi_of(fb.stations["L"], tmp_path / "left.gsi")
    t = fb.stations["L"].to_frame()
    t = t[~t["point"].isin(["11", "12"])].reset_index(drop=True)  # new to the book
    t.loc[0, "lam"] = ""  # point 1: λ not yet typed
    t.loc[1, "beta"] = "-9°50'21.0\""  # point 2: typed differently from the file
    fb.stations["L"] = t
    return fb, path


def _dialog(qtbot, window, path, azimuth="73.5"):
    dialog = GsiImportDialog(window.document.fieldbook, "L", str(path), window)
    qtbot.addWidget(dialog)
    dialog.azimuth_edit.setText(azimuth)
    return dialog


def _answer(monkeypatch, which):
    """Click ``which`` in the conflict question; record its text."""
    asked = []

    def fake_exec(box):
        asked.append(box.text())
        for b in box.buttons():
            if b.text() == which or (which == "Cancel" and
                                     box.standardButton(b) == QMessageBox.StandardButton.Cancel):
                b.click()
        return 0

    monkeypatch.setattr(QMessageBox, "exec", fake_exec)
    return asked


def test_preview_shows_what_the_file_gives_and_what_the_book_holds(qtbot, make_window,
                                                                   book_and_file, qtmodeltester):
    fb, path = book_and_file
    window = make_window(fb)
    dialog = _dialog(qtbot, window, path)
    assert dialog.ref == "R" and dialog.station == "L"
    qtmodeltester.check(dialog.model)
    model = dialog.model
    assert model.rowCount() == 12 and model.columnCount() == 7
    status = {model.index(r, 0).data(): model.index(r, 6).data() for r in range(12)}
    assert status["11"] == status["12"] == "new" and status["1"] == "to fill"
    assert status["2"] == "differs" and status["5"] == "same"
    assert model.index(0, 3).data() == "I+II"
    assert dialog.buttons.button(QDialogButtonBox.StandardButton.Ok).isEnabled()
    assert "12 points" in dialog.summary.text()
    dialog.azimuth_edit.setText("abc")  # invalid: tinted, nothing to import
    assert not dialog.buttons.button(QDialogButtonBox.StandardButton.Ok).isEnabled()
    assert "background" in dialog.azimuth_edit.styleSheet()


def test_bad_lines_are_listed_by_number_and_a_missing_reference_is_named(qtbot, make_window,
                                                                         tmp_path):
    window = make_window()
    path = tmp_path / "bad.gsi"
    path.write_text("110001+00000001 21.102+00000000 22.102+10000000\n"
                    "110002+00000002 21.107+00000000 22.102+10000000\n"
                    "110003+00000003 22.102+10000000\n", encoding="ascii")
    dialog = GsiImportDialog(window.document.fieldbook, "L", str(path), window)
    qtbot.addWidget(dialog)
    items = [dialog.problems.item(i).text() for i in range(dialog.problems.count())]
    assert items[0].startswith("line 2: ") and "21.107+00000000" in items[0]
    assert items[1].startswith("line 3: ") and "WI 21" in items[1]
    assert dialog.ref == ""  # no sighting of R: nothing guessed
    assert "R" in dialog.summary.text()
    assert not dialog.buttons.button(QDialogButtonBox.StandardButton.Ok).isEnabled()
    dialog.ref_combo.setCurrentIndex(0)
    dialog.azimuth_edit.setText("10")  # point 1 as the reference, with its direction angle
    assert dialog.model.rowCount() == 1 and dialog.buttons.button(
        QDialogButtonBox.StandardButton.Ok).isEnabled()


def test_import_is_one_undo_step_and_overwrite_asks(qtbot, make_window, book_and_file,
                                                    monkeypatch):
    fb, path = book_and_file
    window = make_window(fb)
    before = window.document.fieldbook.stations["L"].copy()
    steps = window.undo_stack.count()
    asked = _answer(monkeypatch, "Overwrite")
    dialog = _dialog(qtbot, window, path)
    assert merge_into(window, "L", dialog.directions)
    assert len(asked) == 1 and "2 β: -9°50'21.0\"" in asked[0] and "1 typed value" in asked[0]
    t = window.document.fieldbook.stations["L"]
    original = example_fieldbook().stations["L"].to_frame().set_index("point")
    assert t.column("point") == [str(i) for i in range(1, 13)]
    s = window.document.fieldbook.settings
    for p, lam, beta in zip(t.cells("point"), t.cells("lam"), t.cells("beta"), strict=True):
        assert abs(parse_cell("lam", lam, s) - parse_cell("lam", original.loc[p, "lam"], s)) \
            < 0.006 / 3600
        assert abs(parse_cell("beta", beta, s) - parse_cell("beta", original.loc[p, "beta"], s)) \
            < 0.006 / 3600
    assert t.column("x")[-2:] == ["", ""] and window.table_models["L"].rowCount() == 12
    assert window.undo_stack.count() == steps + 1
    window.undo_stack.undo()
    assert window.document.fieldbook.stations["L"] == before
    assert window.table_models["L"].rowCount() == 10
    window.undo_stack.redo()
    assert len(window.document.fieldbook.stations["L"]) == 12


@pytest.mark.parametrize("answer", ["Keep typed", "Cancel"])
def test_keep_typed_or_cancel(qtbot, make_window, book_and_file, monkeypatch, answer):
    fb, path = book_and_file
    window = make_window(fb)
    steps = window.undo_stack.count()
    _answer(monkeypatch, answer)
    dialog = _dialog(qtbot, window, path)
    done = merge_into(window, "L", dialog.directions)
    t = window.document.fieldbook.stations["L"]
    assert t.get(1, "beta") == "-9°50'21.0\""  # typed value kept either way
    if answer == "Cancel":
        assert not done and len(t) == 10 and t.get(0, "lam") == ""
        assert window.undo_stack.count() == steps
    else:
        assert done and len(t) == 12 and t.get(0, "lam") != ""


def test_the_file_menu_action_opens_the_import(qtbot, window, monkeypatch, tmp_path):
    action = window.menu_actions["import_gsi"]
    assert action in window.menus["file"].actions() and action.text() == "Import &directions…"
    path = _gsi_of(window.document.fieldbook.stations["L"], tmp_path / "l.gsi")
    window.document.fieldbook.stations["R"] = window.document.fieldbook.stations["R"].take([])
    window.table_models["R"].reset()
    seen = []

    def accept(dialog):
        seen.append(dialog)
        dialog.station_combo.setCurrentIndex(1)  # into the right table: all its points new
        dialog.ref_combo.setCurrentIndex(dialog.ref_combo.findText("R"))
        dialog.azimuth_edit.setText("10")
        return QDialog.DialogCode.Accepted

    monkeypatch.setattr(GsiImportDialog, "exec", accept)
    monkeypatch.setattr(QMessageBox, "exec", lambda box: pytest.fail("no conflict expected"))
    assert gsi_import.import_directions(window, str(path))
    assert seen and len(window.document.fieldbook.stations["R"]) == 12


def test_cells_are_written_in_the_projects_unit():
    assert cell_text(12.5, "lam", Settings(angle_unit="gon")) == "13.8888889"
    assert cell_text(-1.5, "beta", Settings()) == "-1°30'00.00\""
    assert cell_text(1.5, "beta", Settings(vertical="zenith", angle_unit="deg")) == "88.5000000"
    fb = example_fieldbook()
    fb.settings.vertical = "zenith"
    fb.stations["L"].set(0, "beta", "90")  # zenith 90°: β = 0 — typed as the book reads it
    from core.book.gsi import Direction, StationDirection
    d = Direction("1", 0.0, 90.0, 1, 1, None, None, 0.0, 0.0, (1,))
    plan = plan_merge(fb, "L", [StationDirection("1", parse_cell(
        "lam", fb.stations["L"].get(0, "lam"), fb.settings), 0.0, d)])
    assert plan.unchanged == ["1"] and not plan.conflicts and not plan.fills


def test_the_dialog_and_the_file_problems_speak_russian(qtbot, window, tmp_path):
    from app import i18n

    i18n.set_language("ru")
    path = tmp_path / "bad.gsi"
    path.write_text("110001+0000000R 21.102+00000000 22.102+10000000\n110002+0000001\n",
                    encoding="ascii")
    dialog = GsiImportDialog(window.document.fieldbook, "L", str(path), window)
    qtbot.addWidget(dialog)
    assert dialog.windowTitle() == "Импорт направлений из файла Leica GSI"
    assert dialog.problems.item(0).text().startswith("строка 2: «110002+0000001» — не слово")
    assert dialog.model.headerData(3, Qt.Orientation.Horizontal) == "Круги"


def test_a_typed_value_agrees_within_half_its_last_digit():
    from app.gsi_merge import typed_step_arcsec

    s = Settings()
    assert typed_step_arcsec("353°05'25.7\"", s) == pytest.approx(0.1)
    assert typed_step_arcsec("353 05 25", s) == pytest.approx(1.0)
    assert typed_step_arcsec("12°30'", s) == pytest.approx(60.0)
    assert typed_step_arcsec("123.4567", s) == pytest.approx(0.36)
    assert typed_step_arcsec("123.4567", Settings(angle_unit="gon")) == pytest.approx(0.324)
    fb = example_fieldbook()
    t = fb.stations["L"]
    typed = parse_cell("lam", t.get(0, "lam"), fb.settings)  # typed with 0.1″
    from core.book.gsi import Direction, StationDirection
    d = Direction("1", 0.0, 90.0, 1, 1, None, None, 0.0, 0.0, (1,))
    beta = parse_cell("beta", t.get(0, "beta"), fb.settings)
    near = plan_merge(fb, "L", [StationDirection("1", typed + 0.04 / 3600, beta, d)])
    far = plan_merge(fb, "L", [StationDirection("1", typed + 0.06 / 3600, beta, d)])
    assert near.unchanged == ["1"] and [c.column for c in far.conflicts] == ["lam"]


def test_the_base_frame_note_says_how_to_match_the_books_azimuths(qtbot, window, tmp_path):
    path = _gsi_of(window.document.fieldbook.stations["L"], tmp_path / "l.gsi")
    dialog = GsiImportDialog(window.document.fieldbook, "R", str(path), window)
    qtbot.addWidget(dialog)
    assert "enter 253°30′00.0″" in dialog.frame_label.text()  # θ_B + 180° from R
    dialog.azimuth_edit.setText("10")
    assert "enter" not in dialog.frame_label.text()


def test_imported_points_go_above_a_new_books_blank_rows():
    from app.gui.files import NEW_ROWS
    from core.book.fieldbook import FieldBook, empty_table
    from core.book.gsi import Direction, StationDirection

    fb = FieldBook({"L": empty_table(NEW_ROWS), "R": empty_table(NEW_ROWS)})
    d = Direction("1", 0.0, 90.0, 1, 1, None, None, 0.0, 0.0, (1,))
    plan = plan_merge(fb, "L", [StationDirection("1", 10.0, 1.0, d),
                                StationDirection("2", 20.0, 2.0, d)])
    assert plan.insert_at == 0
    fb.stations["L"].set(3, "point", "9")  # a name typed in the fourth row: below it
    assert plan_merge(fb, "L", [StationDirection("1", 10.0, 1.0, d)]).insert_at == 4
