"""Files of the main window: open, save atomically off the GUI thread, import, recent files,
autosave, recovery.

``FileActions`` is a collaborator the window owns: it is given the document, the settings, a
parent widget for its dialogs and a callable that commits what is being typed; it tells the
window through signals (``replaced``, ``saved``, ``message``). Questions to the person go through
``ask_save`` and ``ask_recover`` (attributes holding callables) so tests can answer them without
a modal dialog.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING

from PySide6.QtCore import QCoreApplication, QObject, QSettings, QTimer, Signal
from PySide6.QtWidgets import QFileDialog, QMenu, QMessageBox, QWidget

from app.gui.autosave import BackgroundAutosave
from app.gui.background import Cancelled, read_long
from app.gui.errors import known_error
from app.gui.saving import save_in_background
from app.gui.subscribe import subscribe
from app.i18n import current_language
from app.model import DEFAULTS, Document, normalised
from core.base import atomic
from core.base.errors import PhotoTheoError
from core.base.messages import message_of, render
from core.base.vocab import DEFAULT_FOCAL, PROJECT_SUFFIX, STATIONS, AngleUnit
from core.book.fieldbook import FieldBook, Settings, empty_table

if TYPE_CHECKING:
    from app.recovery import Copy as RecoveryCopy

NEW_ROWS = 20
translate = QCoreApplication.translate  # lupdate reads translate("MainWindow", "…")


def write_atomic(path: str | os.PathLike[str], text: str) -> None:
    """All or nothing (``core.base.atomic``; QSaveFile ignored a short write on a full disk)."""
    atomic.write_text(path, text)


class FileActions(QObject):
    """New, Open, Import, Save, Save As, recent files, autosave and recovery of one document."""

    #: the document holds another book (New, Open, recovery): show it afresh
    replaced = Signal()
    #: written to the path; True if nothing was edited meanwhile (the window marks its undo
    #: stack clean), False if edits made during the save keep the document modified
    saved = Signal(str, bool)
    #: a line for the status bar
    message = Signal(str)

    def __init__(self, document: Document, settings: QSettings, parent: QWidget,
                 commit_edits: Callable[[], None]) -> None:
        super().__init__(parent)
        self.document = document
        self.settings = settings
        self.parent_widget = parent
        self.commit_edits = commit_edits
        self.ask_save: Callable[[], str] = self._ask_save
        self.ask_recover: Callable[[RecoveryCopy], bool] = self._ask_recover
        self.edits = 0  # raised by ``note_edit``: an edit while a save runs keeps it unsaved
        self.saving = False
        self.close_after_save = False  # the window was closed while a save ran
        self.recent_menu = QMenu(parent)
        self.autosave_timer = QTimer(self)
        seconds = int(str(self.settings.value("autosave_seconds",
                                              DEFAULTS["autosave_seconds"])))
        self.autosave_timer.setInterval(max(1, seconds) * 1000)
        # the timer's copy is serialised off the GUI thread (autosave.py); ``autosave()``
        # stays synchronous for the callers that need its answer
        self.autosaver = BackgroundAutosave(lambda: self.document, self.message.emit)
        self.autosave_timer.timeout.connect(self.autosaver.start)
        self.autosave_timer.start()
        self.update_recent_menu()
        subscribe(self, document.events.edited, lambda _e: self.note_edit())

    def note_edit(self) -> None:
        """After every do and undo of an edit (the document's ``edited``)."""
        self.edits += 1

    # -- questions (replaceable in tests) ---------------------------------------------------

    def _ask_save(self) -> str:
        B = QMessageBox.StandardButton
        answer = QMessageBox.question(
            self.parent_widget, translate("MainWindow", "Unsaved changes"),
            translate("MainWindow", "The field book has changes that are not saved. Save them?"),
            B.Save | B.Discard | B.Cancel, B.Save,
        )
        return {B.Save: "save", B.Discard: "discard"}.get(answer, "cancel")

    def _ask_recover(self, copy: RecoveryCopy) -> bool:
        from PySide6.QtCore import QDateTime, QLocale

        B = QMessageBox.StandardButton
        when = QLocale().toString(
            QDateTime.fromSecsSinceEpoch(int(copy.time)), QLocale.FormatType.ShortFormat
        )
        if copy.source:  # a project file
            what = copy.source
        elif copy.origin:  # a field book read from a CSV or XLSX, then edited
            what = translate("MainWindow", "the field book read from %1").replace("%1", copy.origin)
        else:
            what = translate("MainWindow", "an unsaved field book")
        text = translate("MainWindow",
            "A PhotoTheo window was not closed properly. Its recovery copy of %1, made at %2, "
            "is in %3. Restore the field book as it was then?",
        )
        text = text.replace("%1", what).replace("%2", when).replace("%3", str(copy.path))
        title = translate("MainWindow", "Recover unsaved work")
        return QMessageBox.question(self.parent_widget, title, text, B.Yes | B.No,
                                    B.Yes) == B.Yes

    def maybe_save(self) -> bool:
        """True when it is safe to drop the current field book."""
        if self.saving:  # e.g. a recent file chosen while the save's dialog is up
            self.message.emit(translate("MainWindow", "A save is under way"))
            return False
        self.commit_edits()
        if not self.document.modified:
            return True
        answer = self.ask_save()
        if answer == "save":
            return self.save()
        return answer == "discard"

    # -- files ------------------------------------------------------------------------------

    def _folder(self) -> str:
        return str(self.settings.value("last_folder", DEFAULTS["last_folder"]) or Path.home())

    def new_file(self) -> None:
        if not self.maybe_save():
            return
        try:
            unit = AngleUnit(str(self.settings.value("angle_unit", DEFAULTS["angle_unit"])))
        except ValueError:  # a settings file from elsewhere
            unit = AngleUnit(str(DEFAULTS["angle_unit"]))
        fb = FieldBook(
            {st: empty_table(NEW_ROWS) for st in STATIONS},
            dict.fromkeys(STATIONS, DEFAULT_FOCAL),
            Settings(angle_unit=unit),
            {"name": ""},
        )
        self.document.replace(fb, None)
        self.replaced.emit()

    def open_file(self, path: str | None = None) -> bool:
        if path is None:
            if not self.maybe_save():
                return False
            path, _f = QFileDialog.getOpenFileName(
                self.parent_widget, translate("MainWindow", "Open"), self._folder(),
                translate("MainWindow", "PhotoTheo projects and field books "
                          "(*.phototheo *.csv *.xlsx);;All files (*)"),
            )
            if not path:
                return False
        from core.run import io

        title = translate("MainWindow", "Cannot open the file")
        try:
            # read and given both tables off the GUI thread (normalising 1 000 000 rows
            # cell by cell stalled the window for seconds)
            fb = read_long(self.parent_widget, lambda p: normalised(io.load(p)), path)
        except Cancelled:
            return False
        except PhotoTheoError as exc:
            known_error(self.parent_widget, exc, title)
            return False
        except OSError as exc:
            known_error(self.parent_widget, PhotoTheoError(f"{path}: {exc.strerror or exc}"), title)
            return False
        is_project = Path(path).suffix.lower() == PROJECT_SUFFIX
        # A field book just read is what is on disk: not an unsaved change (Save asks for a
        # project name, as there is none yet).
        self.document.replace(fb, path if is_project else None, source=path, ready=True)
        self.settings.setValue("last_folder", str(Path(path).parent))
        self.add_recent(path)
        self.replaced.emit()
        return True

    def import_file(self) -> bool:
        if not self.maybe_save():
            return False
        path, _f = QFileDialog.getOpenFileName(
            self.parent_widget, translate("MainWindow", "Import a field book"), self._folder(),
            translate("MainWindow", "Field books (*.csv *.xlsx);;All files (*)"),
        )
        return self.open_file(path) if path else False

    def save(self) -> bool:
        if not self.document.path:
            return self.save_as()
        return self.save_to(self.document.path)

    def save_as(self, path: str | None = None) -> bool:
        if path is None:
            start = str(
                Path(self._folder()) / (self.document.title.rsplit(".", 1)[0] + PROJECT_SUFFIX)
            )
            path, _f = QFileDialog.getSaveFileName(
                self.parent_widget, translate("MainWindow", "Save project"), start,
                translate("MainWindow", "PhotoTheo projects (*.phototheo)"),
            )
            if not path:
                return False
        if not path.lower().endswith(PROJECT_SUFFIX):
            path += PROJECT_SUFFIX
        return self.save_to(path)

    def save_to(self, path: str) -> bool:
        """The text is made and written on a worker; the document counts as saved only when the
        write succeeded and it was neither edited nor replaced meanwhile."""
        if self.saving:
            self.message.emit(translate("MainWindow", "A save is under way"))
            return False
        self.commit_edits()
        doc = self.document
        book, edits = doc.fieldbook, self.edits  # what is saved, to tell later edits
        self.saving = True
        try:
            save_in_background(self.parent_widget, doc.fieldbook.copy(), path)
        except Cancelled:
            self.message.emit(translate("MainWindow",
                                        "Save cancelled; the changes are not saved yet"))
            return False
        except atomic.WriteError as exc:
            text = translate("MainWindow", "Could not save %1: %2.\n\nThe previous file is intact; "
                       "the changes are not saved yet.")
            error = PhotoTheoError(text.replace("%1", exc.path).replace(
                "%2", render(exc.reason, current_language())))
            known_error(self.parent_widget, error, translate("MainWindow", "Cannot save"))
            return False
        except PhotoTheoError as exc:
            known_error(self.parent_widget, exc, translate("MainWindow", "Cannot save"))
            return False
        finally:
            self.saving = False
            if self.close_after_save:  # the window waited for this save to close
                self.close_after_save = False
                QTimer.singleShot(0, self.parent_widget.close)
        self.autosaver.invalidate()  # a copy being serialised predates this save
        self.settings.setValue("last_folder", str(Path(path).parent))
        self.add_recent(path)
        if doc.fieldbook is not book:  # replaced meanwhile: the file is not this book's
            self.message.emit(translate("MainWindow", "Saved %1").replace("%1", path))
            return True
        if self.edits != edits:
            # edited while the text was made: the file holds the book as it was; the edits
            # after it stay unsaved (and in the recovery copy)
            doc.path = doc.source = path
            doc.modified = True
            self.saved.emit(path, False)
            self.message.emit(translate(
                "MainWindow", "Saved %1; changes made during the save are not saved yet")
                              .replace("%1", path))
            return True
        doc.saved(path)
        self.saved.emit(path, True)
        self.message.emit(translate("MainWindow", "Saved %1").replace("%1", path))
        return True

    # -- recent files -----------------------------------------------------------------------

    def recent_files(self) -> list[str]:
        value = self.settings.value("recent_files", [])
        if isinstance(value, str):  # QSettings gives a list of one as its one string
            value = [value]
        return [str(v) for v in value] if isinstance(value, (list, tuple)) else []

    def add_recent(self, path: str) -> None:
        path = str(Path(path).resolve())
        files = [path] + [p for p in self.recent_files() if p != path]
        self.settings.setValue("recent_files", files[: int(str(DEFAULTS["recent_max"]))])
        self.update_recent_menu()

    def update_recent_menu(self) -> None:
        menu = self.recent_menu
        menu.clear()
        files = self.recent_files()
        for path in files:
            menu.addAction(path, self._opener(path))
        menu.setEnabled(bool(files))

    def _opener(self, path: str) -> Callable[[], None]:
        def open_recent() -> None:
            if self.maybe_save():
                self.open_file(path)
        return open_recent

    # -- autosave and recovery --------------------------------------------------------------

    def autosave(self) -> bool:
        """Write this window's recovery copy if there is something unsaved; never asks."""
        if not self.document.modified:
            return False
        try:
            self.document.write_recovery()
        except (OSError, PhotoTheoError) as exc:
            text = translate("MainWindow", "Autosave failed: %1")
            self.message.emit(text.replace("%1", render(message_of(exc), current_language())))
            return False
        return True

    def offer_recovery(self) -> bool:
        """At start: copies whose window crashed are offered one by one, newest first (each
        named with its file and time); True if one was restored. A declined copy is removed; a
        live window's copy is never seen here (``app.recovery``)."""
        copies = self.document.orphaned_recovery()
        restored = None
        try:
            while copies:
                copy = copies.pop(0)
                if not self.ask_recover(copy):
                    copy.delete()
                    continue
                try:
                    self.document.restore_recovery(copy)
                except (OSError, PhotoTheoError) as exc:
                    error = exc if isinstance(exc, PhotoTheoError) else PhotoTheoError(
                        f"{copy.path}: {exc.strerror or exc}")
                    title = translate("MainWindow", "Cannot recover")
                    known_error(self.parent_widget, error, title)
                    copy.release()  # kept: perhaps a later version reads it
                    continue
                restored = copy
                break
        finally:
            for c in copies:
                c.release()  # not asked about now: offered again next time
        if restored is None:
            return False
        self.document.fieldbook = normalised(self.document.fieldbook)
        self.document.modified = True  # kept by the window's reload
        self.replaced.emit()
        if self.autosave():  # it is this window's copy now; the orphan can go
            restored.delete()
        else:
            restored.release()
        return True

    # -- closing ----------------------------------------------------------------------------

    def may_close(self) -> bool:
        """The window's closeEvent: False keeps it open (the person cancelled, or a save is
        under way, after which the window closes by itself)."""
        if self.saving:
            self.close_after_save = True
            self.message.emit(translate("MainWindow", "The window closes when the save is done"))
            return False
        return self.maybe_save()

    def closing(self) -> None:
        """The window is going: no copy may be written after the discard below."""
        self.autosave_timer.stop()
        self.autosaver.invalidate()
        # a small book's copy finishes; a huge one (20 s for 2 × 100 000 rows) is not waited
        # for long: invalidated, its text is dropped when it comes
        self.autosaver.wait(2000)
        self.document.discard_recovery()
