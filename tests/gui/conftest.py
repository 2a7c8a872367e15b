"""Fixtures of the window tests: settings and recovery files in a tmp dir, no modal dialogs."""

from __future__ import annotations

import pytest
from PySide6.QtCore import QSettings, QStandardPaths
from PySide6.QtWidgets import QMessageBox

from app.model import Document, example_fieldbook


@pytest.fixture(autouse=True)
def _isolated(tmp_path, monkeypatch, qapp):
    """Nothing a test does reaches $HOME; every message box is recorded instead of shown."""
    QStandardPaths.setTestModeEnabled(True)
    for fmt in (QSettings.Format.NativeFormat, QSettings.Format.IniFormat):
        QSettings.setPath(fmt, QSettings.Scope.UserScope, str(tmp_path / "config"))
    shown = []

    def fake_exec(box):
        shown.append((box.windowTitle(), box.text(), box.detailedText()))
        return QMessageBox.StandardButton.Ok

    monkeypatch.setattr(QMessageBox, "exec", fake_exec)
    monkeypatch.setattr(QMessageBox, "about", lambda *a: shown.append(("about", "", "")))
    yield shown
    from app import i18n

    i18n.set_language("en")
    _settle()


def _settle() -> None:
    """The test's workers ended and its closed windows deleted, before the next test begins.

    pytest-qt closes a test's widgets and asks for their deletion, which Qt carries out in the
    next event loop that runs: another test's, with that test's workers under way. A window
    deleted while a worker held Python's lock in a call of Qt that takes a signal-slot mutex
    waited for ever (the GUI thread holds such a mutex in ~QObject and asks for Python's lock);
    so each test's deletions happen here, with no worker left."""
    from PySide6.QtCore import QEvent
    from PySide6.QtWidgets import QApplication

    from app.gui import background
    from app.gui.plates.plate_panel import stop_loaders

    stop_loaders()
    background.wait_all(60_000)
    QApplication.processEvents()  # the workers' last signals, while their windows still exist
    QApplication.sendPostedEvents(None, QEvent.Type.DeferredDelete)


@pytest.fixture
def messages(_isolated):
    return _isolated


@pytest.fixture
def settings(tmp_path):
    return QSettings(str(tmp_path / "phototheo.ini"), QSettings.Format.IniFormat)


@pytest.fixture
def make_window(qtbot, tmp_path, settings):
    from app.gui.main_window import MainWindow

    def make(fieldbook=None, recovery_dir=None):
        fb = example_fieldbook() if fieldbook is None else fieldbook
        doc = Document(fb, None, recovery_dir=recovery_dir or tmp_path / "recovery")
        window = MainWindow(doc, settings)
        window.files.ask_save = lambda: "discard"
        qtbot.addWidget(window)
        window.solve_now()
        return window

    return make


@pytest.fixture
def window(make_window):
    return make_window()
