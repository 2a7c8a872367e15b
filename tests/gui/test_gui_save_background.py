"""Save / Save As make the project text and write it on a worker: the window keeps handling events,
an edit made during the save stays unsaved, a failed write leaves the previous file whole,
Cancel writes nothing, and closing waits for the save."""

from __future__ import annotations

import errno
import os
import threading

from PySide6.QtCore import QTimer
from PySide6.QtWidgets import QApplication, QPushButton

import core.base.atomic
import core.run.io
from app.gui.background import pool


def _edit(window, text):
    model = window.table_models["L"]
    model.setData(model.index(0, 0), text)


def _gated_serialiser(monkeypatch, gate, seen):
    """The project text waits for ``gate`` (set by the GUI thread) before it is made."""
    real = core.run.io.project_to_json

    def serialise(fb, *args, **kw):
        seen.append((threading.current_thread(), gate.wait(5)))
        return real(fb, *args, **kw)

    monkeypatch.setattr(core.run.io, "project_to_json", serialise)


def test_the_gui_thread_keeps_handling_events_while_the_text_is_made(window, tmp_path,
                                                                      monkeypatch):
    """The text is made only after the GUI thread's timer has ticked three times: made on the
    GUI thread, it would wait in vain (no tick can come) and the test fails."""
    gate, seen, ticks = threading.Event(), [], []
    _gated_serialiser(monkeypatch, gate, seen)
    timer = QTimer()
    timer.timeout.connect(lambda: ticks.append(1) if len(ticks) < 3 else gate.set())
    timer.start(10)
    _edit(window, "P-saved")
    path = tmp_path / "p.phototheo"
    assert window.files.save_to(str(path))
    timer.stop()
    assert seen and seen[0][0] is not threading.main_thread()
    assert seen[0][1], "the timer never ticked while the save ran"
    assert "P-saved" in path.read_text(encoding="utf-8")
    assert not window.document.modified and window.undo_stack.isClean()
    assert "Saved" in window.status.text()


def test_an_edit_during_the_save_leaves_the_document_modified(window, tmp_path, monkeypatch):
    gate, seen = threading.Event(), []
    _gated_serialiser(monkeypatch, gate, seen)
    _edit(window, "before")

    def edit_then_go_on():
        _edit(window, "during")  # typed while the worker makes the text
        gate.set()

    QTimer.singleShot(0, edit_then_go_on)
    path = tmp_path / "p.phototheo"
    assert window.files.save_to(str(path))
    text = path.read_text(encoding="utf-8")
    assert "before" in text and "during" not in text  # the book as it was when saved
    assert window.document.modified and not window.undo_stack.isClean()
    assert window.windowTitle().split(" — ")[0] == "p.phototheo *"
    assert window.document.path == str(path)
    window.undo_stack.undo()
    window.undo_stack.undo()  # back to the step saved before: the file holds "before" now
    assert window.document.modified and window.windowTitle().endswith("* — PhotoTheo")
    window.undo_stack.redo()
    window.undo_stack.redo()
    # saved again with nothing edited meanwhile: now it is clean
    gate.set()
    assert window.files.save()
    assert "during" in path.read_text(encoding="utf-8")
    assert not window.document.modified and window.undo_stack.isClean()


def test_a_failed_write_on_the_worker_leaves_the_old_file_whole(window, tmp_path, monkeypatch,
                                                                messages):
    path = tmp_path / "p.phototheo"
    assert window.files.save_to(str(path))
    before = path.read_bytes()
    _edit(window, "renamed")
    threads = []

    def half_then_full(fd, data, where):  # a disk that fills up halfway through
        threads.append(threading.current_thread())
        os.write(fd, bytes(memoryview(data)[: len(data) // 2]))
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), os.fspath(where))

    monkeypatch.setattr(core.base.atomic, "_write_all", half_then_full)
    assert not window.files.save()
    assert threads and threads[0] is not threading.main_thread()
    title, text, _ = messages[-1]
    assert title == "Cannot save" and "previous file is intact" in text
    assert "no space left" in text
    assert path.read_bytes() == before
    assert [p.name for p in tmp_path.iterdir() if p.name.endswith(".tmp")] == []
    assert window.document.modified and not window.undo_stack.isClean()


def test_cancelling_the_save_writes_nothing(window, tmp_path, monkeypatch):
    gate, seen = threading.Event(), []
    _gated_serialiser(monkeypatch, gate, seen)
    path = tmp_path / "p.phototheo"
    path.write_text("old project", encoding="utf-8")
    window.document.path = str(path)
    _edit(window, "not saved")
    QTimer.singleShot(100, lambda: window.progress_dialog.findChild(QPushButton).click())
    assert not window.files.save()
    assert "cancelled" in window.status.text()
    gate.set()
    pool().waitForDone(10_000)  # the worker finishes its text and then declines to write it
    QApplication.processEvents()
    assert path.read_text(encoding="utf-8") == "old project"
    assert window.document.modified


def test_cancel_while_the_file_is_written_reports_the_save_that_happened(window, tmp_path,
                                                                        monkeypatch):
    """Cancel pressed after the write began: the write completes, so the book is saved and
    the window says so (it said "not saved" over a file that held the edit)."""
    writing, gate = threading.Event(), threading.Event()
    real = core.base.atomic.write_text

    def slow_write(path, text, *a, **kw):
        writing.set()
        gate.wait(5)
        return real(path, text, *a, **kw)

    monkeypatch.setattr(core.base.atomic, "write_text", slow_write)
    path = tmp_path / "new.phototheo"
    _edit(window, "written")

    def cancel_while_writing():
        assert writing.wait(5)
        threading.Timer(0.3, gate.set).start()  # the write ends while the GUI thread waits
        window.progress_dialog.findChild(QPushButton).click()

    QTimer.singleShot(200, cancel_while_writing)
    assert window.files.save_as(str(path))
    assert "written" in path.read_text(encoding="utf-8")
    assert not window.document.modified and window.document.path == str(path)


def test_closing_while_a_save_runs_waits_for_it(window, tmp_path, monkeypatch, qtbot):
    gate, seen = threading.Event(), []
    _gated_serialiser(monkeypatch, gate, seen)
    window.show()
    _edit(window, "kept")
    window.files.ask_save = lambda: "cancel"  # were the save lost, closing would ask
    closed = []

    def close_then_go_on():
        closed.append(window.close())  # refused now: the save is still running
        gate.set()

    QTimer.singleShot(0, close_then_go_on)
    path = tmp_path / "p.phototheo"
    assert window.files.save_to(str(path))
    assert closed == [False]
    qtbot.waitUntil(lambda: not window.isVisible(), timeout=5000)  # closed once it was saved
    assert "kept" in path.read_text(encoding="utf-8")
    assert not window.document.recovery_path.exists()
