"""Files of the main window: open, save atomically, import, recent files, autosave, recovery.

Questions to the person go through ``ask_save`` and ``ask_recover`` (attributes holding callables)
so tests can answer them without a modal dialog.
"""

from __future__ import annotations

import os
from pathlib import Path

from PySide6.QtCore import QCoreApplication, QTimer
from PySide6.QtWidgets import QFileDialog, QMessageBox

from app.i18n import current_language
from app.model import DEFAULTS, PROJECT_SUFFIX, normalised
from core import atomic
from core.errors import PhotoTheoError
from core.fieldbook import FieldBook, Settings, empty_table
from core.messages import message_of, render

from .autosave import BackgroundAutosave
from .background import Cancelled, read_long
from .errors import known_error

NEW_ROWS = 20
REPORT_SUFFIXES = (".pdf", ".html", ".xlsx")


def write_atomic(path: str | os.PathLike, text: str) -> None:
    """All or nothing (``core.atomic``; QSaveFile ignored a short write on a full disk)."""
    atomic.write_text(path, text)


class FileActions:
    """Mixed into MainWindow; uses ``self.document``, ``self.settings``, ``self.load_document``."""

    def setup_files(self) -> None:
        self.ask_save = self._ask_save
        self.ask_recover = self._ask_recover
        self.autosave_timer = QTimer(self)
        seconds = int(self.settings.value("autosave_seconds", DEFAULTS["autosave_seconds"]))
        self.autosave_timer.setInterval(max(1, seconds) * 1000)
        # the timer's copy is serialised off the GUI thread (autosave.py); ``autosave()``
        # stays synchronous for the callers that need its answer
        self.autosaver = BackgroundAutosave(self)
        self.autosave_timer.timeout.connect(self.autosaver.start)
        self.autosave_timer.start()
        self.update_recent_menu()

    # -- questions (replaceable in tests) ---------------------------------------------------

    def _ask_save(self) -> str:
        B = QMessageBox.StandardButton
        answer = QMessageBox.question(
            self,
            QCoreApplication.translate("MainWindow", "Unsaved changes"),
            QCoreApplication.translate(
                "MainWindow", "The field book has changes that are not saved. Save them?"
            ),
            B.Save | B.Discard | B.Cancel,
            B.Save,
        )
        return {B.Save: "save", B.Discard: "discard"}.get(answer, "cancel")

    def _ask_recover(self, copy) -> bool:
        from PySide6.QtCore import QDateTime, QLocale

        B = QMessageBox.StandardButton
        when = QLocale().toString(
            QDateTime.fromSecsSinceEpoch(int(copy.time)), QLocale.FormatType.ShortFormat
        )
        what = copy.source or QCoreApplication.translate("MainWindow", "an unsaved field book")
        text = QCoreApplication.translate(
            "MainWindow",
            "A PhotoTheo window was not closed properly. Its recovery copy of %1, made at %2, "
            "is in %3. Restore the field book as it was then?",
        )
        text = text.replace("%1", what).replace("%2", when).replace("%3", str(copy.path))
        title = QCoreApplication.translate("MainWindow", "Recover unsaved work")
        return QMessageBox.question(self, title, text, B.Yes | B.No, B.Yes) == B.Yes

    def maybe_save(self) -> bool:
        """True when it is safe to drop the current field book."""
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
        unit = str(self.settings.value("angle_unit", DEFAULTS["angle_unit"]))
        fb = FieldBook(
            {st: empty_table(NEW_ROWS) for st in ("L", "R")},
            {"L": 190.0, "R": 190.0},
            Settings(angle_unit=unit),
            {"name": ""},
        )
        self.document.replace(fb, None)
        self.load_document()

    def open_file(self, path: str | None = None) -> bool:
        if path is None:
            if not self.maybe_save():
                return False
            path, _f = QFileDialog.getOpenFileName(
                self,
                QCoreApplication.translate("MainWindow", "Open"),
                self._folder(),
                QCoreApplication.translate(
                    "MainWindow",
                    "PhotoTheo projects and field books (*.phototheo *.csv *.xlsx);;All files (*)",
                ),
            )
            if not path:
                return False
        from core import io

        try:
            fb = read_long(self, io.load, path)  # a big book is read off the GUI thread
        except Cancelled:
            return False
        except PhotoTheoError as exc:
            known_error(self, exc, QCoreApplication.translate("MainWindow", "Cannot open the file"))
            return False
        except OSError as exc:
            known_error(
                self,
                PhotoTheoError(f"{path}: {exc.strerror or exc}"),
                QCoreApplication.translate("MainWindow", "Cannot open the file"),
            )
            return False
        is_project = Path(path).suffix.lower() == PROJECT_SUFFIX
        # A field book just read is what is on disk: not an unsaved change (Save asks for a
        # project name, as there is none yet).
        self.document.replace(fb, path if is_project else None, source=path)
        self.settings.setValue("last_folder", str(Path(path).parent))
        self.add_recent(path)
        self.load_document()
        return True

    def import_file(self) -> bool:
        if not self.maybe_save():
            return False
        path, _f = QFileDialog.getOpenFileName(
            self,
            QCoreApplication.translate("MainWindow", "Import a field book"),
            self._folder(),
            QCoreApplication.translate("MainWindow", "Field books (*.csv *.xlsx);;All files (*)"),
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
                self,
                QCoreApplication.translate("MainWindow", "Save project"),
                start,
                QCoreApplication.translate("MainWindow", "PhotoTheo projects (*.phototheo)"),
            )
            if not path:
                return False
        if not path.lower().endswith(PROJECT_SUFFIX):
            path += PROJECT_SUFFIX
        return self.save_to(path)

    def save_to(self, path: str) -> bool:
        self.commit_edits()
        try:
            write_atomic(path, self.document.project_text())
        except atomic.WriteError as exc:
            text = QCoreApplication.translate(
                "MainWindow",
                "Could not save %1: %2.\n\nThe previous file is intact; "
                "the changes are not saved yet.",
            )
            error = PhotoTheoError(text.replace("%1", exc.path).replace(
                "%2", render(exc.reason, current_language())))
            known_error(self, error, QCoreApplication.translate("MainWindow", "Cannot save"))
            return False
        except PhotoTheoError as exc:
            known_error(self, exc, QCoreApplication.translate("MainWindow", "Cannot save"))
            return False
        self.document.saved(path)
        self.autosaver.invalidate()  # a copy being serialised predates this save
        self.undo_stack.setClean()
        self.settings.setValue("last_folder", str(Path(path).parent))
        self.add_recent(path)
        self.update_title()
        self.status.setText(
            QCoreApplication.translate("MainWindow", "Saved %1").replace("%1", path)
        )
        return True

    # -- the report ---------------------------------------------------------------------------

    def export_report(self, path: str | None = None) -> bool:
        """File → Export report…: the solution of the book as it is now, as PDF, HTML or XLSX."""
        if path is None:
            stem = self.document.title.rsplit(".", 1)[0]
            path, chosen = QFileDialog.getSaveFileName(
                self,
                QCoreApplication.translate("MainWindow", "Export report"),
                str(Path(self._folder()) / f"{stem}.pdf"),
                QCoreApplication.translate(
                    "MainWindow",
                    "PDF report (*.pdf);;HTML report (*.html);;Excel workbook (*.xlsx)",
                ),
            )
            if not path:
                return False
            if Path(path).suffix.lower() not in REPORT_SUFFIXES:  # typed without one
                path += next((s for s in REPORT_SUFFIXES if s in chosen), ".pdf")
        from app.report import export

        solution = self.solve_now()  # a pending re-solve must not leave the report a step behind
        try:
            export(path, self.document.fieldbook, solution, lang=self.language)
        except PhotoTheoError as exc:
            title = QCoreApplication.translate("MainWindow", "Cannot export the report")
            known_error(self, exc, title)
            return False
        done = QCoreApplication.translate("MainWindow", "Report written to %1")
        self.status.setText(done.replace("%1", str(path)))
        return True

    # -- recent files -----------------------------------------------------------------------

    def recent_files(self) -> list[str]:
        value = self.settings.value("recent_files", [])
        if isinstance(value, str):
            value = [value]
        return [str(v) for v in (value or [])]

    def add_recent(self, path: str) -> None:
        path = str(Path(path).resolve())
        files = [path] + [p for p in self.recent_files() if p != path]
        self.settings.setValue("recent_files", files[: DEFAULTS["recent_max"]])
        self.update_recent_menu()

    def update_recent_menu(self) -> None:
        menu = self.recent_menu
        menu.clear()
        files = self.recent_files()
        for path in files:
            menu.addAction(path, lambda p=path: self.maybe_save() and self.open_file(p))
        menu.setEnabled(bool(files))

    # -- autosave and recovery --------------------------------------------------------------

    def autosave(self) -> bool:
        """Write this window's recovery copy if there is something unsaved; never asks."""
        if not self.document.modified:
            return False
        try:
            self.document.write_recovery()
        except (OSError, PhotoTheoError) as exc:
            self.status.setText(
                QCoreApplication.translate("MainWindow", "Autosave failed: %1").replace(
                    "%1", render(message_of(exc), current_language())
                )
            )
            return False
        return True

    def offer_recovery(self) -> bool:
        """At start: copies whose window crashed are offered one by one, newest first (each
        named with its file and time); True if one was restored. A declined copy is removed; a
        live window's copy is never seen here (``app.recovery``)."""
        copies = self.document.orphaned_recovery()
        restored = False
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
                    known_error(
                        self, error, QCoreApplication.translate("MainWindow", "Cannot recover")
                    )
                    copy.release()  # kept: perhaps a later version reads it
                    continue
                restored = True
                break
        finally:
            for c in copies:
                c.release()  # not asked about now: offered again next time
        if not restored:
            return False
        self.document.fieldbook = normalised(self.document.fieldbook)
        self.load_document()
        self.document.modified = True
        self.update_title()
        if self.autosave():  # it is this window's copy now; the orphan can go
            copy.delete()
        else:
            copy.release()
        return True

    # -- closing ----------------------------------------------------------------------------

    def restore_window(self) -> None:
        geometry = self.settings.value("geometry")
        if geometry is not None:
            self.restoreGeometry(geometry)
        state = self.settings.value("window_state")
        if state is not None:
            self.restoreState(state)

    def closeEvent(self, event):
        if not self.maybe_save():
            event.ignore()
            return
        self.settings.setValue("geometry", self.saveGeometry())
        self.settings.setValue("window_state", self.saveState())
        self.settings.setValue("angle_unit", self.document.fieldbook.settings.angle_unit)
        self.autosave_timer.stop()
        self.autosaver.invalidate()  # nothing may write a copy after the discard below
        # a small book's copy finishes; a huge one (20 s for 2 × 100 000 rows) is not waited
        # for long: invalidated, its text is dropped when it comes
        self.autosaver.wait(2000)
        self.runner.timer.stop()
        self.runner.wait(5000)
        self.document.discard_recovery()
        event.accept()
