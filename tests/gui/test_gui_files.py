"""Files: open/save round trip, atomic saves, unsaved-changes question, crash recovery."""

from __future__ import annotations

import os
import subprocess
import sys
import time
from importlib.resources import files
from pathlib import Path

import pytest
from PySide6.QtCore import QDateTime, QLocale
from PySide6.QtWidgets import QMessageBox

from app.model import Document, example_fieldbook


def test_save_and_open_round_trip(window, tmp_path, make_window):
    model = window.table_models["L"]
    model.setData(model.index(0, 1), "12,5")  # typed text with a decimal comma
    model.setData(model.index(1, 3), "not a number")  # invalid text is saved as typed too
    path = tmp_path / "pair"
    assert window.files.save_as(str(path))
    saved = tmp_path / "pair.phototheo"
    assert saved.is_file() and not window.document.modified
    assert window.document.path == str(saved)
    assert not window.windowTitle().split(" — ")[0].endswith("*")
    other = make_window()
    assert other.files.open_file(str(saved))
    table = other.document.fieldbook.stations["L"]
    assert table.get(0, "lam") == "12,5" and table.get(1, "x") == "not a number"
    assert other.document.path == str(saved) and not other.document.modified
    assert str(saved.resolve()) in other.files.recent_files()


@pytest.mark.parametrize("kind", ["csv", "xlsx"])
def test_opening_a_field_book_is_not_an_unsaved_change(window, qtbot, tmp_path, kind):
    """Opening a CSV leaves the book unmodified: nothing to save on close."""
    from core.run import io

    sample = files("resources.samples") / "general_pair.csv"
    path = str(sample)
    if kind == "xlsx":
        from openpyxl import Workbook

        table = io.wide_table(io.load(sample))
        wb = Workbook()
        wb.active.append(list(table.columns))
        for row in table.itertuples(index=False):
            wb.active.append(list(row))
        path = str(tmp_path / "book.xlsx")
        wb.save(path)
    assert window.files.open_file(path)
    qtbot.wait(50)  # the fields and the solve that follow the load change nothing
    assert window.document.path is None and not window.document.modified
    assert not window.windowTitle().split(" — ")[0].endswith("*")
    assert window.solve_now().images["L"].success
    window.files.ask_save = lambda: pytest.fail("asked to save a book that was only opened")
    assert window.close()


def test_opening_a_broken_file_shows_a_titled_message(window, tmp_path, messages):
    bad = tmp_path / "bad.phototheo"
    bad.write_text("{ not json", encoding="utf-8")
    before = window.document.fieldbook
    assert not window.files.open_file(str(bad))
    assert messages and messages[-1][0] == "Cannot open the file"
    assert "bad.phototheo" in messages[-1][1]
    assert window.document.fieldbook is before  # nothing was lost


def test_unsaved_changes_are_asked_about_before_closing(window):
    model = window.table_models["L"]
    model.setData(model.index(0, 0), "P1")
    asked = []
    window.files.ask_save = lambda: asked.append(1) or "cancel"
    assert not window.close()
    assert asked
    window.files.ask_save = lambda: "discard"
    assert window.close()


def test_new_asks_and_gives_an_empty_book(window):
    model = window.table_models["L"]
    model.setData(model.index(0, 0), "P1")
    window.files.ask_save = lambda: "cancel"
    window.files.new_file()
    assert model.table.get(0, "point") == "P1"
    window.files.ask_save = lambda: "discard"
    window.files.new_file()
    assert all(p == "" for p in model.table.cells("point")) and not window.document.modified


ROOT = Path(__file__).resolve().parents[2]
_OTHER_WINDOW = """
import os, sys
from pathlib import Path
from app.model import Document, example_fieldbook
doc = Document(example_fieldbook(), sys.argv[2] or None, recovery_dir=Path(sys.argv[1]))
doc.fieldbook.stations["R"].set(0, "point", sys.argv[3])
doc.modified = True
doc.write_recovery()
if sys.argv[4] == "crash":
    os._exit(1)  # no cleanup at all, as a crash
print("ready", flush=True)
sys.stdin.read()  # alive until the test closes its stdin
"""


def _other_process(rec, point, how, source=""):
    """Another PhotoTheo process that wrote its recovery copy and then crashed or lives on."""
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    proc = subprocess.Popen([sys.executable, "-c", _OTHER_WINDOW, str(rec), source, point, how],
                            stdin=subprocess.PIPE, stdout=subprocess.PIPE, env=env, text=True)
    if how == "crash":
        assert proc.wait(timeout=120) == 1
    else:
        assert proc.stdout.readline().strip() == "ready"
    return proc


def test_recovery_after_a_real_crash_names_the_file_and_the_time(make_window, tmp_path,
                                                                 monkeypatch):
    rec = tmp_path / "rec"
    source = str(tmp_path / "quarry.phototheo")
    _other_process(rec, "crash-point", "crash", source)
    window = make_window(recovery_dir=rec)
    asked = []
    monkeypatch.setattr(QMessageBox, "question",
                        lambda *a: asked.append(a[2]) or QMessageBox.StandardButton.Yes)
    before = time.time()
    assert window.files.offer_recovery()  # through the real question, answered Yes
    assert len(asked) == 1 and source in asked[0] and "rec" in asked[0]
    stamp = QLocale().toString(QDateTime.fromSecsSinceEpoch(int(before)),
                               QLocale.FormatType.ShortFormat)
    assert stamp.split()[0] in asked[0]  # the date of the copy
    assert window.document.fieldbook.stations["R"].get(0, "point") == "crash-point"
    assert window.document.modified and window.document.path == source
    # The orphan became this window's own copy: nothing is offered twice.
    assert window.document.recovery_path.is_file()
    assert [p.name for p in rec.glob("*.phototheo")] == [window.document.recovery_path.name]


def test_a_live_window_s_copy_is_never_offered_deleted_or_overwritten(make_window, tmp_path):
    rec = tmp_path / "rec"
    other = _other_process(rec, "other-window", "live")
    try:
        first = make_window(recovery_dir=rec)
        model = first.table_models["L"]
        model.setData(model.index(0, 0), "first-window")
        assert first.files.autosave()
        second = make_window(recovery_dir=rec)
        second.files.ask_recover = lambda copy: pytest.fail(
            f"offered a live window's copy {copy.path}")
        assert not second.files.offer_recovery()
        model = second.table_models["L"]
        model.setData(model.index(0, 0), "second-window")
        assert second.files.autosave()
        copies = {p.name: p.read_text(encoding="utf-8") for p in rec.glob("*.phototheo")}
        assert len(copies) == 3
        assert sum("other-window" in t for t in copies.values()) == 1
        assert sum("first-window" in t for t in copies.values()) == 1
        assert sum("second-window" in t for t in copies.values()) == 1
        second.files.ask_save = lambda: "discard"
        assert second.close()  # a clean close removes its own copy only
        left = {p.name for p in rec.glob("*.phototheo")}
        assert first.document.recovery_path.name in left and len(left) == 2
    finally:
        other.stdin.close()
        other.wait(timeout=60)
    # The other process ended without cleaning up: now it is an orphan and is offered.
    third = make_window(recovery_dir=rec)
    seen = []
    third.files.ask_recover = lambda copy: seen.append(copy.read_text()) or False
    assert not third.files.offer_recovery()
    assert len(seen) == 1 and "other-window" in seen[0]
    assert first.document.recovery_path.is_file()  # the first window still lives


def test_declined_recovery_is_discarded(make_window, tmp_path):
    rec = tmp_path / "rec2"
    _other_process(rec, "crash-point", "crash")
    window = make_window(recovery_dir=rec)
    window.files.ask_recover = lambda copy: False
    assert not window.files.offer_recovery()
    assert list(rec.glob("*.phototheo")) == [] and list(rec.glob("*.json")) == []


def test_no_recovery_offered_when_the_save_is_newer(tmp_path):
    rec = tmp_path / "rec3"
    saved = tmp_path / "p.phototheo"
    saved.write_text("{}", encoding="utf-8")
    _other_process(rec, "crash-point", "crash", str(saved))
    later = time.time() + 10
    os.utime(saved, (later, later))
    doc = Document(example_fieldbook(), str(saved), recovery_dir=rec)
    assert not doc.recovery_available()


def test_a_clean_close_leaves_no_recovery_copy(window):
    model = window.table_models["L"]
    model.setData(model.index(0, 0), "P1")
    assert window.files.autosave()
    window.files.ask_save = lambda: "discard"
    assert window.close()
    assert not window.document.recovery_path.exists()


def test_a_save_on_a_full_disk_says_so_and_keeps_the_previous_file(window, tiny_disk, messages):
    """QSaveFile can write fewer bytes with no error: never "Saved" over a truncated file."""
    target = tiny_disk / "p.phototheo"
    assert window.files.save_to(str(target))
    before = target.read_bytes()
    (tiny_disk / "filler").write_bytes(b"\0" * (64 * 1024 - len(before) - 4096))
    model = window.table_models["L"]
    model.setData(model.index(0, 0), "renamed " + "x" * 8000)  # the new text does not fit
    assert window.document.modified
    assert not window.files.save()
    title, text, _ = messages[-1]
    assert title == "Cannot save"
    assert str(target) in text and "no space left" in text and "previous file is intact" in text
    assert window.document.modified and window.windowTitle().split(" — ")[0].endswith("*")
    assert target.read_bytes() == before
    assert {p.name for p in tiny_disk.iterdir()} == {"p.phototheo", "filler"}  # no temporary


@pytest.mark.parametrize("info, said", [
    ({"path": None, "source": "/survey/pair.csv"}, "the field book read from /survey/pair.csv"),
    ({"path": "/survey/pair.phototheo", "source": "/survey/pair.phototheo"},
     "of /survey/pair.phototheo,"),
    ({"path": None, "source": None}, "an unsaved field book")])
def test_the_recovery_question_names_where_the_book_came_from(window, monkeypatch, tmp_path,
                                                              info, said):
    from PySide6.QtWidgets import QMessageBox

    from app.recovery import Copy as RecoveryCopy

    asked = []
    monkeypatch.setattr(QMessageBox, "question", lambda parent, title, text, *a: asked.append(
        text) or QMessageBox.StandardButton.No)
    copy = RecoveryCopy(tmp_path / "copy.phototheo", dict(info, time=0))
    assert not window.files._ask_recover(copy)
    assert said in asked[0]
