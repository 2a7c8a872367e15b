"""The timer's autosave off the GUI thread: a copy of the book is serialised on a worker (a big
book's project text takes long enough to stall typing every 30 s), and the finished text is
written on the GUI thread through the one atomic writer (``Recovery.write``: ``core.base.atomic``).

The text is written only if it still stands for the window's book: the same document and field
book (not replaced by New, Open or a recovery), no save since the copy was taken (a copy older
than the saved file must never look newer than it) and still unsaved changes. ``autosave()``
of the window stays synchronous for the callers that need its answer at once.
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable
from typing import TYPE_CHECKING

from PySide6.QtCore import QCoreApplication

from app.gui.background import _Task, pool
from app.i18n import current_language
from core.base.messages import message_of, render
from core.book.fieldbook import FieldBook

if TYPE_CHECKING:
    from app.model import Document


def _serialise(fieldbook: FieldBook) -> str:
    from core.run import io

    return io.project_to_json(fieldbook)


class BackgroundAutosave:
    """``document()`` gives the window's document now; ``report(text)`` says a failure."""

    def __init__(self, document: Callable[[], Document], report: Callable[[str], None]) -> None:
        self.document = document
        self.report = report
        self.task: _Task | None = None  # the running serialisation, kept until it reports
        self.epoch = 0  # raised by every save: a copy taken before it is stale
        self.written = 0  # copies written (for the window's tests and status)

    @property
    def busy(self) -> bool:
        return self.task is not None

    def invalidate(self) -> None:
        """The book was saved: a serialisation under way no longer counts."""
        self.epoch += 1

    def start(self) -> bool:
        """The timer's slot: True if a serialisation was started."""
        doc = self.document()
        if self.task is not None or not doc.modified:
            return False
        fieldbook = doc.fieldbook
        stamp = (doc, fieldbook, self.epoch)
        task = _Task(_serialise, (fieldbook.copy(),))  # the worker never sees a table edited
        task.signals.done.connect(lambda text: self._done(text, stamp))
        task.signals.failed.connect(lambda exc: self._failed(exc))
        self.task = task
        pool().start(task)
        return True

    def _done(self, text: str, stamp: tuple[object, ...]) -> None:
        self.task = None
        doc = self.document()
        if stamp != (doc, doc.fieldbook, self.epoch) or not doc.modified:
            return
        try:
            doc.recovery.write(text, {"path": doc.path, "time": time.time(),
                                      "pid": os.getpid()})
        except Exception as exc:  # noqa: BLE001 - any failure is said, never raised in a slot
            self._failed(exc)
            return
        self.written += 1

    def _failed(self, exc: BaseException) -> None:
        self.task = None
        self.report(QCoreApplication.translate("MainWindow", "Autosave failed: %1").replace(
            "%1", render(message_of(exc), current_language())))

    def wait(self, msecs: int = 10000) -> None:
        """Let a serialisation under way finish (closing, tests)."""
        from PySide6.QtCore import QCoreApplication as App
        from PySide6.QtCore import QDeadlineTimer

        deadline = QDeadlineTimer(msecs)
        while self.task is not None and not deadline.hasExpired():
            pool().waitForDone(20)
            App.processEvents()
