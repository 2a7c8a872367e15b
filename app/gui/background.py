"""Long work off the GUI thread, with a progress dialog that can be cancelled.

``run_long(parent, fn, *args, label=...)`` runs ``fn(*args)`` on a worker thread while the GUI
thread keeps handling events (the window repaints, the dialog's Cancel works), and returns its
result — or raises its exception here, on the GUI thread, so callers handle errors as before.
Cancel raises ``Cancelled`` at once; the worker's late result is given to ``discard``.
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any

from PySide6.QtCore import QCoreApplication, QEventLoop, QObject, QRunnable, Qt, QThreadPool, Signal
from PySide6.QtWidgets import QProgressDialog, QWidget

_POOLS: dict[str, QThreadPool] = {}
#: threads of each pool: what a person waits for (``work``: opening, saving, exporting, finding
#: marks, and the autosave beside them); the report's preview, of which only the newest counts;
#: the surface, minutes of matching on a big pair
POOL_THREADS = {"work": 2, "preview": 1, "surface": 1}
_LIVE: set[_Task] = set()  # tasks whose signals must outlive a cancelled wait


class Cancelled(Exception):
    """The person cancelled the long work."""


class _Signals(QObject):
    done = Signal(object)
    failed = Signal(object)


class _Task(QRunnable):
    def __init__(self, fn: Callable[..., Any], args: tuple[Any, ...]) -> None:
        super().__init__()
        self.setAutoDelete(False)
        self.fn, self.args = fn, args
        self.signals = _Signals()

    def run(self) -> None:
        try:
            with collector_paused():
                result = self.fn(*self.args)
        except BaseException as exc:  # noqa: BLE001 - handed to the GUI thread, raised there
            self.signals.failed.emit(exc)
            return
        self.signals.done.emit(result)


def pool(name: str = "work") -> QThreadPool:
    """Our own pools (the solver has its own), one per kind of work (``POOL_THREADS``): a long
    export never waits behind solves, and opening a book never waits behind the previews or
    the surface the window makes meanwhile (each on its own thread, so two previews never run
    at once)."""
    if name not in _POOLS:
        p = QThreadPool()
        p.setMaxThreadCount(POOL_THREADS[name])
        _POOLS[name] = p
    return _POOLS[name]


def wait_all(msecs: int) -> bool:
    """Drop the work not begun in every pool and wait for the work under way (at exit, and
    between tests): a worker still running when the interpreter ends may crash it."""
    done = True
    for p in _POOLS.values():
        p.clear()
        done = p.waitForDone(msecs) and done
    return done


def run_long(parent: QWidget | None, fn: Callable[..., Any], *args: Any, label: str = "",
             discard: Callable[[Any], object] | None = None, delay_ms: int = 400) -> Any:
    task = _Task(fn, args)
    outcome: dict[str, Any] = {}
    loop = QEventLoop()
    dialog = QProgressDialog(label, QCoreApplication.translate("MainWindow", "Cancel"), 0, 0,
                             parent)
    dialog.setWindowModality(Qt.WindowModality.WindowModal)  # no edits under a running export
    dialog.setMinimumDuration(delay_ms)  # quick work shows no dialog at all
    dialog.setAutoClose(False)
    dialog.setAutoReset(False)

    def finished(kind: str, value: Any) -> None:
        if outcome.get("kind") == "cancelled":
            _LIVE.discard(task)
            if kind == "done" and discard is not None:
                discard(value)
            return
        outcome.update(kind=kind, value=value)
        loop.quit()

    def cancelled() -> None:
        if "kind" not in outcome:
            outcome["kind"] = "cancelled"
            loop.quit()

    task.signals.done.connect(lambda value: finished("done", value))
    task.signals.failed.connect(lambda exc: finished("failed", exc))
    dialog.canceled.connect(cancelled)
    parent_dialog = getattr(parent, "progress_dialog", None)
    if parent is not None:
        # any parent widget: a plain attribute, so tests reach the dialog to press Cancel
        setattr(parent, "progress_dialog", dialog)  # noqa: B010
    _LIVE.add(task)
    pool().start(task)
    try:
        if "kind" not in outcome:
            loop.exec()
    finally:
        dialog.canceled.disconnect(cancelled)
        dialog.close()
        dialog.deleteLater()
        if parent is not None:
            setattr(parent, "progress_dialog", parent_dialog)  # noqa: B010
    kind = outcome["kind"]
    if kind == "cancelled":
        raise Cancelled()
    _LIVE.discard(task)
    if kind == "failed":
        raise outcome["value"]
    return outcome["value"]


def read_long(parent: QWidget | None, load: Callable[[str], Any], path: str) -> Any:
    """``load(path)`` off the GUI thread, the dialog naming the file (Open, Import)."""
    from pathlib import Path

    label = QCoreApplication.translate("MainWindow", "Reading %1…").replace("%1", Path(path).name)
    return run_long(parent, load, path, label=label)


#: seconds a worker's Python may run before the GUI thread gets the interpreter's lock back.
#: Every call of Qt into Python (a cell's data, a paint, a timer) waits for it, and a table's
#: repaint is hundreds of calls: at Python's own 5 ms a solve or an autosave on a worker made
#: each repaint of the window 0.1-0.3 s late.
SWITCH_INTERVAL = 0.0005
#: rows from which a book's cells are kept out of the garbage collector's full runs
BIG_BOOK_ROWS = 20_000


def share_the_interpreter() -> None:
    """The GUI thread gets the interpreter back soon from a worker (``SWITCH_INTERVAL``)."""
    import sys

    sys.setswitchinterval(min(sys.getswitchinterval(), SWITCH_INTERVAL))


_PAUSES = [0, True]  # workers running with the collector paused; was it on before them
_PAUSE_LOCK = threading.Lock()


@contextmanager
def collector_paused() -> Iterator[None]:
    """No garbage collection while a worker builds its many objects (a book read, a report's
    rows): a collection runs on whichever thread triggers it but stops every thread, and
    walking a growing 1 000 000-row book took 0.1-0.5 s each time, over and over. Memory held
    by reference cycles meanwhile waits for the end; everything else is freed as usual."""
    import gc

    with _PAUSE_LOCK:
        _PAUSES[0] += 1
        if _PAUSES[0] == 1:
            _PAUSES[1] = gc.isenabled()
            gc.disable()
    try:
        yield
    finally:
        with _PAUSE_LOCK:
            _PAUSES[0] -= 1
            if _PAUSES[0] == 0 and _PAUSES[1]:
                gc.enable()


def settle_big_book(rows: int) -> None:
    """A big book's millions of cells are long-lived and hold no reference cycles: frozen, so
    the collector's full runs no longer walk them (those took 0.3-5 s of every thread at
    1 000 000 rows). Small books are left alone: freezing keeps cyclic garbage forever."""
    if rows >= BIG_BOOK_ROWS:
        import gc

        gc.freeze()
