"""The timer's autosave serialises a copy of the book off the GUI thread and writes it through
the atomic writer; a copy taken before a save, New or a clean close is never written."""

from __future__ import annotations

import threading

from app.gui import autosave


def _edit(window, text="P-auto"):
    model = window.table_models["L"]
    model.setData(model.index(0, 0), text)


def test_the_timer_serialises_off_the_gui_thread(window, monkeypatch, qtbot):
    threads = []
    real = autosave._serialise
    monkeypatch.setattr(autosave, "_serialise",
                        lambda fb: threads.append(threading.current_thread()) or real(fb))
    _edit(window)
    window.files.autosave_timer.timeout.emit()  # what the timer does every 30 s
    qtbot.waitUntil(lambda: window.files.autosaver.written == 1, timeout=10000)
    assert threads and threads[0] is not threading.main_thread()
    assert "P-auto" in window.document.recovery_path.read_text(encoding="utf-8")


def test_an_edit_while_serialising_does_not_reach_the_worker(window, monkeypatch, qtbot):
    gate = threading.Event()
    real = autosave._serialise
    monkeypatch.setattr(autosave, "_serialise", lambda fb: gate.wait(10) and real(fb))
    _edit(window, "before")
    assert window.files.autosaver.start()
    assert not window.files.autosaver.start()  # one at a time
    _edit(window, "after")  # the worker has its own copy of the book
    gate.set()
    qtbot.waitUntil(lambda: window.files.autosaver.written == 1, timeout=10000)
    text = window.document.recovery_path.read_text(encoding="utf-8")
    assert "before" in text and "after" not in text


def test_a_copy_taken_before_a_save_is_not_written(window, monkeypatch, qtbot, tmp_path):
    gate = threading.Event()
    real = autosave._serialise
    monkeypatch.setattr(autosave, "_serialise", lambda fb: gate.wait(10) and real(fb))
    _edit(window)
    assert window.files.autosaver.start()
    assert window.files.save_to(str(tmp_path / "p.phototheo"))
    _edit(window, "edited after the save")  # unsaved changes again
    gate.set()
    qtbot.waitUntil(lambda: not window.files.autosaver.busy, timeout=10000)
    assert window.files.autosaver.written == 0
    assert not window.document.recovery_path.exists()


def test_a_clean_close_while_serialising_leaves_no_copy(window, monkeypatch, qtbot):
    gate = threading.Event()
    real = autosave._serialise
    monkeypatch.setattr(autosave, "_serialise", lambda fb: gate.wait(10) and real(fb))
    _edit(window)
    assert window.files.autosaver.start()
    threading.Timer(0.2, gate.set).start()
    window.files.ask_save = lambda: "discard"
    assert window.close()
    qtbot.wait(100)
    assert window.files.autosaver.written == 0
    assert not window.document.recovery_path.exists()
