"""Long work off the GUI thread, with a progress dialog that can be cancelled.

``run_long(parent, fn, *args, label=...)`` runs ``fn(*args)`` on a worker thread while the GUI
thread keeps handling events (the window repaints, the dialog's Cancel works), and returns its
result — or raises its exception here, on the GUI thread, so callers handle errors as before.
Cancel raises ``Cancelled`` at once; the worker's late result is given to ``discard``.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from PySide6.QtCore import QCoreApplication, QEventLoop, QObject, QRunnable, Qt, QThreadPool, Signal
from PySide6.QtWidgets import QProgressDialog, QWidget

_POOL: list[QThreadPool] = []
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
            result = self.fn(*self.args)
        except BaseException as exc:  # noqa: BLE001 - handed to the GUI thread, raised there
            self.signals.failed.emit(exc)
            return
        self.signals.done.emit(result)


def pool() -> QThreadPool:
    """Our own pool (the solver has its own): a long export never waits behind solves."""
    if not _POOL:
        p = QThreadPool()
        p.setMaxThreadCount(2)
        _POOL.append(p)
    return _POOL[0]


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
