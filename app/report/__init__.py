"""The orientation report: PDF (through Qt), self-contained HTML, and an XLSX workbook.

``export(path, fieldbook, solution, lang)`` is what the window (File → Export report…) and the
command line (``--report``, ``--xlsx``) call; the format follows the file's suffix.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import TYPE_CHECKING

from core.base.atomic import describe
from core.base.errors import PhotoTheoError
from core.base.messages import msg

if TYPE_CHECKING:
    from PySide6.QtGui import QGuiApplication

_APP: QGuiApplication | None = None  # made by _ensure_qt_app when a PDF needs one

FORMATS = {".pdf": "pdf", ".html": "html", ".htm": "html", ".xlsx": "xlsx"}


class _QtApp:
    """The QGuiApplication this module made for a PDF on the command line, kept here so it
    lives as long as the process; only ``_ensure_qt_app`` sets it."""

    app: object = None


def _ensure_qt_app() -> None:
    """A PDF needs a QGuiApplication (fonts, painter); the command line has none and no display."""
    from PySide6.QtCore import QCoreApplication
    from PySide6.QtGui import QGuiApplication

    from app.quiet import route_qt_messages

    route_qt_messages()  # before the app: its own start-up notes would go to stderr
    if QCoreApplication.instance() is None:  # offscreen: no display needed
        _QtApp.app = QGuiApplication(["phototheo", "-platform", "offscreen"])


def export(path: str | os.PathLike, fieldbook, solution, lang: str = "en") -> None:
    """Write the report of ``solution`` (of ``fieldbook``) to ``path``: .pdf, .html/.htm, .xlsx."""
    suffix = Path(os.fspath(path)).suffix.lower()
    fmt = FORMATS.get(suffix)
    if fmt is None:
        raise PhotoTheoError(msg("report.error.format", path=os.fspath(path),
                                 suffix=suffix or "(none)"))
    from . import content

    rep = content.build(fieldbook, solution, lang, figures=fmt != "xlsx")
    try:
        if fmt == "pdf":
            _ensure_qt_app()
            from . import pdf

            pdf.write(path, rep)
        elif fmt == "html":
            from . import html

            html.write(path, rep)
        else:
            from . import xlsx

            xlsx.write(path, rep)
    except OSError as exc:  # while making it (e.g. a library's temporary file): nothing written
        raise PhotoTheoError(msg("report.error.write", path=os.fspath(path),
                                 reason=describe(exc))) from None
