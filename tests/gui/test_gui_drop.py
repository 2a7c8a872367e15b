"""A file dropped on the window opens like File → Open; Help → About names versions and folders."""

from __future__ import annotations

import shutil
from importlib.resources import files
from pathlib import Path

from PySide6.QtCore import QMimeData, QPointF, Qt, QUrl
from PySide6.QtGui import QDragEnterEvent, QDropEvent, QGuiApplication
from PySide6.QtWidgets import QApplication, QPushButton

SAMPLES = Path(str(files("resources.samples")))


def _mime(*paths, text=None) -> QMimeData:
    mime = QMimeData()
    if paths:
        mime.setUrls([QUrl.fromLocalFile(str(p)) for p in paths])
    if text is not None:
        mime.setText(text)
    return mime


def _target(window):
    """Where a drop usually lands: on a field-book table. Qt passes it up to the window."""
    return window.table_views["L"].viewport()


def _enter(window, mime) -> QDragEnterEvent:
    event = QDragEnterEvent(QPointF(20, 20), Qt.DropAction.CopyAction, mime,
                            Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier)
    QApplication.sendEvent(_target(window), event)
    return event


def _drop(window, mime) -> QDropEvent:
    """As a drag ends: the enter first (Qt delivers a drop only after an accepted enter)."""
    _enter(window, mime)
    event = QDropEvent(QPointF(20, 20), Qt.DropAction.CopyAction, mime,
                       Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier)
    QApplication.sendEvent(_target(window), event)
    return event


def test_window_accepts_files_not_text(window):
    assert window.acceptDrops()
    assert _enter(window, _mime(SAMPLES / "general_pair.csv")).isAccepted()
    assert not _enter(window, _mime(text="just words")).isAccepted()
    assert not _enter(window, _mime()).isAccepted()
    web = QMimeData()
    web.setUrls([QUrl("https://example.org/book.csv")])
    assert not _enter(window, web).isAccepted()


def test_dropped_project_opens(window, qtbot, tmp_path):
    project = tmp_path / "Карьер 2" / "base one.phototheo"
    project.parent.mkdir()
    shutil.copy(SAMPLES / "example.phototheo", project)
    window.files.new_file()
    assert window.document.path is None
    assert _drop(window, _mime(project)).isAccepted()
    qtbot.waitUntil(lambda: window.document.path == str(project), timeout=3000)
    assert not window.document.modified
    assert window.table_models["L"].rowCount() == 12
    assert "base one" in window.windowTitle()


def test_dropped_field_book_opens_with_no_project_name_and_no_unsaved_change(window, qtbot):
    window.files.new_file()
    _drop(window, _mime(SAMPLES / "convergent_pair.csv"))
    qtbot.waitUntil(lambda: window.table_models["L"].rowCount() == 10, timeout=3000)
    # as File → Open: a field book just read is what is on disk
    assert window.document.path is None and not window.document.modified


def test_drop_asks_about_unsaved_changes_and_cancel_keeps_the_book(window, qtbot, tmp_path):
    window.files.new_file()
    window.document.modified = True
    asked = []
    window.files.ask_save = lambda: asked.append(1) or "cancel"
    _drop(window, _mime(SAMPLES / "example.phototheo"))
    qtbot.waitUntil(lambda: asked == [1], timeout=3000)
    QApplication.processEvents()
    assert window.document.path is None and window.document.modified
    window.files.ask_save = lambda: asked.append(2) or "discard"
    _drop(window, _mime(SAMPLES / "example.phototheo"))
    qtbot.waitUntil(lambda: window.document.path is not None, timeout=3000)
    assert asked == [1, 2]


def test_dropped_file_that_cannot_be_read_is_reported(window, qtbot, messages, tmp_path):
    bad = tmp_path / "scan.pdf"
    bad.write_bytes(b"%PDF-1.4")
    before = window.document.fieldbook
    _drop(window, _mime(bad))
    qtbot.waitUntil(lambda: len(messages) > 0, timeout=3000)
    assert "Cannot open" in messages[0][0] and ".pdf" in messages[0][1] + messages[0][2]
    assert window.document.fieldbook is before


def test_about_dialog_shows_versions_and_data_folders(window):
    from PySide6.QtCore import qVersion

    window.menu_actions["about"].trigger()
    dialog = window.about_dialog
    text = dialog.details.toPlainText()
    assert qVersion() in text and "numpy" in text and "matplotlib" in text
    for key in ("settings", "recovery", "scan cache"):
        assert key in text
    copy = next(b for b in dialog.findChildren(QPushButton) if b.text() == "Copy")
    copy.click()
    assert QGuiApplication.clipboard().text() == text
    dialog.close()


def test_window_says_where_the_data_goes_when_home_was_missing(window, monkeypatch):
    from app import paths
    from app.gui.about_dialog import show_home_note

    monkeypatch.setattr(paths, "_chosen", [None])
    show_home_note(window)
    assert window.statusBar().currentMessage() == ""
    monkeypatch.setattr(paths, "_chosen", ["/tmp/phototheo-1000"])
    show_home_note(window)
    assert "/tmp/phototheo-1000" in window.statusBar().currentMessage()
