"""The report's preview lays out no QTextDocument on a worker: one laid out there holds Python's
lock while it takes one of Qt's signal-slot locks, and the GUI thread destroying a widget holds
such a lock and waits for Python's lock: both wait for ever (docs/dev/threads.md)."""

from __future__ import annotations

from PySide6.QtCore import QThread
from PySide6.QtWidgets import QApplication


def test_the_preview_lays_out_and_paints_on_the_gui_thread(make_window, monkeypatch):
    from app.gui.report import stage as report_stage

    threads = []

    def watched(cls):
        class Watched(cls):
            def __init__(self, *args):
                threads.append(QThread.currentThread() == QApplication.instance().thread())
                super().__init__(*args)
        return Watched

    monkeypatch.setattr(report_stage, "QTextDocument", watched(report_stage.QTextDocument))
    window = make_window()
    window.show()
    assert window.stages.show_stage("report")
    assert window.report_page.wait_ready()
    assert threads and all(threads)
    assert window.report_page.preview.texts
