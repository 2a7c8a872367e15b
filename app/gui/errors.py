"""Errors the person sees: known ones as a titled message, unexpected ones with the traceback."""

from __future__ import annotations

import sys
import traceback
from collections.abc import Callable
from types import TracebackType

from PySide6.QtCore import QCoreApplication
from PySide6.QtWidgets import QMessageBox, QWidget

from app.i18n import current_language
from core.base.errors import FieldBookError, PhotoTheoError
from core.base.messages import message_of, render

#: False in a run nobody watches (``--screenshot``): a box would wait for a click forever, so
#: what it would say goes to stderr as one line instead
INTERACTIVE = True


def set_interactive(interactive: bool) -> None:
    global INTERACTIVE
    INTERACTIVE = interactive


def _said_on_stderr(title: str, text: str) -> bool:
    if INTERACTIVE:
        return False
    from core.base.errors import printable

    print(f"phototheo: {printable(title)}: {printable(text)}", file=sys.stderr)
    return True


def known_error(parent: QWidget | None, exc: PhotoTheoError, title: str | None = None) -> None:
    """A PhotoTheoError as a warning box titled by what failed."""
    lang = current_language()  # the core's message in the window's language
    text = exc.one_line(lang) if isinstance(exc, FieldBookError) else render(message_of(exc), lang)
    if _said_on_stderr(title or "PhotoTheo", text):
        return
    box = QMessageBox(
        QMessageBox.Icon.Warning,
        title or QCoreApplication.translate("errors", "PhotoTheo"),
        text,
        QMessageBox.StandardButton.Ok,
        parent,
    )
    problems = getattr(exc, "problems", None)
    if problems:
        box.setDetailedText("\n".join(p.render(lang) if hasattr(p, "render") else str(p)
                                      for p in problems[:200]))
    box.exec()


def unexpected_error(parent: QWidget | None, text: str) -> None:
    if _said_on_stderr("unexpected error", text.strip().splitlines()[-1] if text.strip() else ""):
        return
    box = QMessageBox(
        QMessageBox.Icon.Critical,
        QCoreApplication.translate("errors", "Unexpected error"),
        QCoreApplication.translate(
            "errors",
            "Something went wrong inside PhotoTheo. Your data is kept; "
            "you can go on working and save. Please report the details below.",
        ),
        QMessageBox.StandardButton.Ok,
        parent,
    )
    box.setDetailedText(text)
    box.exec()


class ExceptHook:
    """sys.excepthook while the window lives: a dialog instead of a dead program."""

    def __init__(self, parent_getter: Callable[[], QWidget | None]) -> None:
        self.parent_getter = parent_getter
        self.previous = sys.excepthook
        self.showing = False
        self.seen: list[str] = []  # for tests and for the log

    def install(self) -> None:
        sys.excepthook = self

    def uninstall(self) -> None:
        if sys.excepthook is self:
            sys.excepthook = self.previous

    def __call__(self, etype: type[BaseException], value: BaseException,
                 tb: TracebackType | None) -> None:
        text = "".join(traceback.format_exception(etype, value, tb))
        self.seen.append(text)
        sys.stderr.write(text)
        if self.showing:
            return  # an error inside the error dialog must not recurse
        self.showing = True
        try:
            if isinstance(value, PhotoTheoError):
                known_error(self.parent_getter(), value)
            else:
                unexpected_error(self.parent_getter(), text)
        finally:
            self.showing = False
