"""Long work runs off the GUI thread; the export can be cancelled."""

from __future__ import annotations

import threading
from pathlib import Path

import pytest
from PySide6.QtCore import QTimer

import app.report


def test_the_report_is_written_off_the_gui_thread(window, tmp_path, monkeypatch):
    threads, ticks = [], []
    real = app.report.export

    def export(path, *args, **kw):
        threads.append(threading.current_thread())
        threading.Event().wait(0.3)  # long enough for the GUI thread to show it is not blocked
        real(path, *args, **kw)

    monkeypatch.setattr(app.report, "export", export)
    timer = QTimer()
    timer.timeout.connect(lambda: ticks.append(1))
    timer.start(20)
    path = tmp_path / "r.pdf"
    assert window.reports.export_report(str(path))
    timer.stop()
    assert threads and threads[0] is not threading.main_thread()
    assert len(ticks) >= 5  # the window kept handling events meanwhile
    assert path.read_bytes()[:5] == b"%PDF-"
    assert not [p for p in tmp_path.iterdir() if p.name != "r.pdf"]  # no scratch file left


def test_cancelling_the_export_leaves_no_file_and_the_old_one_intact(window, tmp_path,
                                                                     monkeypatch):
    release = threading.Event()
    real = app.report.export

    def slow(path, *args, **kw):
        release.wait(10)
        real(path, *args, **kw)

    monkeypatch.setattr(app.report, "export", slow)
    path = tmp_path / "r.html"
    path.write_text("old report")
    from PySide6.QtWidgets import QPushButton

    QTimer.singleShot(100, lambda: window.progress_dialog.findChild(QPushButton).click())
    assert not window.reports.export_report(str(path))
    assert path.read_text() == "old report"
    assert "cancelled" in window.status.text()
    release.set()
    from app.gui.background import pool

    pool().waitForDone(10_000)
    from PySide6.QtWidgets import QApplication

    QApplication.processEvents()
    assert [p.name for p in tmp_path.iterdir()] == ["r.html"]


def test_export_suggests_the_documents_folder_and_a_short_name(window):
    from app.gui.report.export import documents_folder

    window.document.fieldbook.meta["name"] = "Survey of the north façade (2026), block 7 " * 3
    suggested = Path(window.reports.suggested_report_path())
    assert str(suggested.parent) == documents_folder()
    assert suggested.suffix == ".pdf" and len(suggested.stem) <= 32
    assert " " not in suggested.name and "(" not in suggested.name


def test_first_start_follows_the_system_language(qtbot, tmp_path, monkeypatch):
    from PySide6.QtCore import QLocale, QSettings

    from app import i18n
    from app.gui.main_window import MainWindow
    from app.model import Document

    monkeypatch.setattr(i18n.QLocale, "system", staticmethod(lambda: QLocale("ru_RU")))
    fresh = QSettings(str(tmp_path / "fresh.ini"), QSettings.Format.IniFormat)
    window = MainWindow(Document(recovery_dir=tmp_path / "rec"), fresh)
    qtbot.addWidget(window)
    assert window.language == "ru"


@pytest.mark.parametrize("lang, words", [("ru", ("Решено", "Отменить", "вне", "правой"))])
def test_a_language_switch_retranslates_everything_at_once(window, lang, words):
    model = window.table_models["R"]
    model.setData(model.index(4, 3), "5690")  # an undo text and a cell problem, made in English
    window.solve_now()
    assert "Solved" in window.status.text()
    window.set_language(lang)
    tip = model.data(model.index(4, 3), 3)
    assert words[0] in window.status.text()
    undo = window.menu_actions["undo"].text()
    assert words[1] in undo and words[3] in undo
    assert "off the" not in tip


def test_stale_queued_solves_are_dropped(window, qtbot, monkeypatch):
    import app.gui.solve_runner as sr

    real, books = sr.solve_fieldbook, []

    def slow(fb):
        books.append(fb.stations["L"].get(0, "x"))
        threading.Event().wait(0.3)
        return real(fb)

    monkeypatch.setattr(sr, "solve_fieldbook", slow)
    runner, model = window.runner, window.table_models["L"]
    got = []
    runner.solved.connect(lambda sol, _s: got.append(sol))
    runner.start()
    for value in ("-56.1", "-56.2", "-56.3", "-56.4"):
        model.setData(model.index(0, 3), value)
        runner.start()
    qtbot.waitUntil(lambda: not runner.running and not runner.queued, timeout=10_000)
    assert runner.launched == 2 and books[-1] == "-56.4"  # the first, then the newest only
    assert len(got) == 1 and got[0].images["L"].points.x[0] == pytest.approx(-56.4)


def test_opening_a_file_reads_it_off_the_gui_thread(window, tmp_path, monkeypatch):
    from core.run import io

    path = tmp_path / "book.phototheo"
    path.write_text(window.document.project_text(), encoding="utf-8")
    threads, real = [], io.load
    monkeypatch.setattr(io, "load", lambda p: threads.append(threading.current_thread())
                        or real(p))
    assert window.files.open_file(str(path))
    assert threads and threads[0] is not threading.main_thread()
