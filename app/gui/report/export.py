"""File → Export report…, off the GUI thread (a 1000-point PDF took 13–25 s on it).

``ReportExport`` is a collaborator the window owns, given the document, the settings, a parent
widget for its dialogs, and callables for the solution now and the language. The report is
written to a scratch file beside the target by the report writers' public ``export``; only a
finished, not cancelled report is put in place, by the one atomic writer (``core.base.atomic``:
fsynced, renamed, the folder fsynced, never over a device), so Cancel leaves no file and an
existing report is untouched.
"""

from __future__ import annotations

import os
import re
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING

from PySide6.QtCore import QCoreApplication, QObject, QSettings, QStandardPaths, Signal
from PySide6.QtWidgets import QFileDialog, QWidget

from app.gui.background import Cancelled, run_long
from app.gui.errors import known_error
from core.base import atomic
from core.base.errors import PhotoTheoError
from core.base.vocab import PROJECT_SUFFIX

if TYPE_CHECKING:
    from app.model import Document
    from core.book.fieldbook import FieldBook
    from core.solve.solver import Solution

REPORT_SUFFIXES = (".pdf", ".html", ".xlsx")
SHORT_NAME = 32  # characters of a suggested file name, before the suffix


def short_name(title: str) -> str:
    """A short file name from a project's title: its words, no punctuation, at most 32 chars."""
    stem = title.rsplit(".", 1)[0] if title.endswith((PROJECT_SUFFIX, ".csv", ".xlsx")) else title
    words = re.findall(r"\w+", stem)
    name = "_".join(words)[:SHORT_NAME].rstrip("_")
    return name or "report"


def documents_folder() -> str:
    loc = QStandardPaths.StandardLocation.DocumentsLocation
    return QStandardPaths.writableLocation(loc) or str(Path.home())


def _write(path: str, fieldbook: FieldBook, solution: Solution, lang: str) -> str:
    """On the worker: the report into a scratch file next to ``path`` (same suffix, so the
    format is the same); returns the scratch file."""
    from app.report import export

    scratch = atomic.scratch_beside(path, Path(path).suffix)
    try:
        export(scratch, fieldbook, solution, lang=lang)
    except BaseException:
        _remove(scratch)
        raise
    return str(scratch)


def _remove(path: str | os.PathLike[str]) -> None:
    try:
        os.unlink(path)
    except OSError:
        pass


class ReportExport(QObject):
    """File → Export report… of one document; ``message`` is a line for the status bar."""

    message = Signal(str)

    def __init__(self, document: Document, settings: QSettings, parent: QWidget,
                 solve_now: Callable[[], Solution], language: Callable[[], str]) -> None:
        super().__init__(parent)
        self.document = document
        self.settings = settings
        self.parent_widget = parent
        self.solve_now = solve_now
        self.language = language

    def suggested_report_path(self) -> str:
        folder = str(self.settings.value("report_folder", "") or documents_folder())
        return str(Path(folder) / f"{short_name(self.document.title)}.pdf")

    def export_report(self, path: str | None = None) -> bool:
        """The solution of the book as it is now, as PDF, HTML or XLSX."""
        title = QCoreApplication.translate("MainWindow", "Cannot export the report")
        if path is None:
            path, chosen = QFileDialog.getSaveFileName(
                self.parent_widget,
                QCoreApplication.translate("MainWindow", "Export report"),
                self.suggested_report_path(),
                QCoreApplication.translate(
                    "MainWindow",
                    "PDF report (*.pdf);;HTML report (*.html);;Excel workbook (*.xlsx)",
                ),
            )
            if not path:
                return False
            if Path(path).suffix.lower() not in REPORT_SUFFIXES:  # typed without one
                path += next((s for s in REPORT_SUFFIXES if s in chosen), ".pdf")
        if Path(path).suffix.lower() not in (*REPORT_SUFFIXES, ".htm"):
            known_error(self.parent_widget, PhotoTheoError(
                f"{path}: unknown report format {Path(path).suffix or '(none)'!r}; "
                "use .pdf, .html or .xlsx"), title)
            return False
        solution = self.solve_now()  # a pending re-solve must not leave the report a step behind
        fieldbook = self.document.fieldbook.copy()  # the worker never sees a table being edited
        label = QCoreApplication.translate("MainWindow", "Writing the report %1…").replace(
            "%1", Path(path).name)
        try:
            scratch = run_long(self.parent_widget, _write, str(path), fieldbook, solution,
                               self.language(), label=label, discard=_remove)
            atomic.replace_with(path, scratch)
        except Cancelled:
            self.message.emit(QCoreApplication.translate("MainWindow", "Export cancelled"))
            return False
        except PhotoTheoError as exc:
            known_error(self.parent_widget, exc, title)
            return False
        except OSError as exc:
            error = PhotoTheoError(f"{path}: {exc.strerror or exc}")
            known_error(self.parent_widget, error, title)
            return False
        self.settings.setValue("report_folder", str(Path(path).parent))
        done = QCoreApplication.translate("MainWindow", "Report written to %1")
        self.message.emit(done.replace("%1", str(path)))
        return True
