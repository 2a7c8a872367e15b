"""Save / Save As off the GUI thread: the project text of 2 × 100 000 rows took about 22 s to make.

The window hands over a copy of the book (``FieldBook.copy``: milliseconds, where the text takes
seconds); a worker makes the text and writes it through the one atomic writer
(``core.base.atomic``),
while the GUI thread keeps handling events and a progress dialog (``run_long``) offers Cancel.

Cancel is honoured until the write starts: the worker checks it, under a lock, just before
writing. Once a write is under way it completes (the file is then whole, either old or new), and
the lock makes a later save wait for it, so an older book never lands over a newer one. A Cancel
that comes while the file is being written waits for the write and reports what it did: the file
was saved (or the write failed), never "not saved" over a file that holds the book.
"""

from __future__ import annotations

import threading
from pathlib import Path

from PySide6.QtCore import QCoreApplication
from PySide6.QtWidgets import QWidget

from app.gui.background import Cancelled, run_long
from core.base import atomic
from core.book.fieldbook import FieldBook
from core.run import io as core_io

_WRITING = threading.Lock()  # one project write at a time, in the order the saves were asked


def _build_and_write(fieldbook: FieldBook, path: str, cancel: threading.Event,
                     wrote: dict[str, object]) -> str:
    """On the worker: the text of ``fieldbook`` (a copy nobody edits), then the atomic write;
    ``wrote`` tells the GUI thread whether the write began and how it ended."""
    text = core_io.project_to_json(fieldbook)
    with _WRITING:
        if cancel.is_set():
            raise Cancelled()
        wrote["started"] = True
        try:
            atomic.write_text(path, text)
        except BaseException as exc:
            wrote["error"] = exc
            raise
    return path


def save_in_background(parent: QWidget | None, fieldbook: FieldBook, path: str) -> None:
    """Write ``fieldbook`` to ``path``; raises what the worker raised (``atomic.WriteError``,
    ``PhotoTheoError``) or ``Cancelled``, here on the GUI thread."""
    cancel = threading.Event()
    wrote: dict[str, object] = {}
    label = QCoreApplication.translate("MainWindow", "Saving %1…").replace("%1", Path(path).name)
    try:
        run_long(parent, _build_and_write, fieldbook, path, cancel, wrote, label=label)
    except Cancelled:
        cancel.set()  # the worker stops before writing, if it has not started to
        with _WRITING:  # a write under way ends first (the text is made: it is the quick part)
            pass
        if not wrote.get("started"):
            raise
        error = wrote.get("error")
        if isinstance(error, BaseException):
            raise error from None
        # Cancel came too late: the file holds the book, and the caller counts it as saved
