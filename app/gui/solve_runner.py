"""Solving off the GUI thread, debounced, with stale results thrown away."""

from __future__ import annotations

import time
import traceback
from functools import partial

import numpy as np
from PySide6.QtCore import QObject, QRunnable, QThreadPool, QTimer, Signal


def solve_fieldbook(fb):
    # One name for the worker to call, which tests replace to watch the worker's thread.
    from core.run.pipeline import solve_fieldbook as solve

    return solve(fb)


def outlier_flags(result) -> dict[str, dict[str, float]]:
    """Per outlier point its flagged components and their w: {"7": {"x": 4.1}}. An image that
    did not converge flags nothing: its residuals belong to no solution."""
    if result is None or not result.success or not len(result.points):
        return {}
    from core.photo.stats import OUTLIER_W

    p = result.points
    flags: dict[str, dict[str, float]] = {}
    for comp, w in (("x", p.w_x), ("z", p.w_z)):
        for i in np.flatnonzero(np.nan_to_num(np.abs(w), nan=0.0) > OUTLIER_W):
            flags.setdefault(str(p.point[i]), {})[comp] = float(w[i])
    return flags


class _Signals(QObject):
    done = Signal(int, object, float)  # generation, (Solution, the book it solved), seconds
    failed = Signal(int, str)  # generation, traceback


class _Job(QRunnable):
    def __init__(self, generation, fieldbook, signals, prepare=None):
        super().__init__()
        self.generation = generation
        self.fieldbook = fieldbook
        self.signals = signals
        self.prepare = prepare

    def run(self):
        from app.gui.background import collector_paused

        t0 = time.perf_counter()
        try:
            with collector_paused():
                solution = solve_fieldbook(self.fieldbook)
                solution.parallax  # noqa: B018 - made here, not on the GUI thread
                if self.prepare is not None:
                    self.prepare(solution, self.fieldbook)
        except Exception:  # noqa: BLE001 - reported to the window, which keeps working
            self.signals.failed.emit(self.generation, traceback.format_exc())
            return
        self.signals.done.emit(self.generation, (solution, self.fieldbook),
                               time.perf_counter() - t0)


class SolveRunner(QObject):
    """``schedule()`` after every edit; ``solved`` comes with the newest solution only.

    Each request takes a copy of the field book on the GUI thread, so the worker never sees a
    table that is being edited; a generation counter drops results overtaken by newer edits.
    """

    solved = Signal(object, float)  # Solution, seconds
    failed = Signal(str)
    busy = Signal(bool)

    def __init__(self, get_fieldbook, delay_ms: int = 150, parent=None, prepare=None,
                 context=None):
        super().__init__(parent)
        self.get_fieldbook = get_fieldbook
        #: ``prepare(solution, fieldbook, context)`` on the worker, before the solution is
        #: published; ``context()`` is called on this thread when the solve starts
        self.prepare = prepare
        self.context = context
        self.generation = 0
        self.running = 0
        self.queued = False
        self.launched = 0  # solves started on the worker (tests count them)
        #: the copy of the book that the last published solution was solved from, while no
        #: other thread has it (the report's preview takes it instead of copying the book
        #: again: 0.13-0.21 s of the GUI thread at 1 000 000 rows); None after ``solve_now``
        self.solved_book = None
        self.pool = QThreadPool(self)
        self.pool.setMaxThreadCount(1)
        self.signals = _Signals()
        self.signals.done.connect(self._done)
        self.signals.failed.connect(self._failed)
        self.timer = QTimer(self)
        self.timer.setSingleShot(True)
        self.timer.setInterval(delay_ms)
        self.timer.timeout.connect(self.start)

    def schedule(self) -> None:
        self.generation += 1  # results of earlier requests are stale from now on
        self.timer.start()

    def start(self) -> None:
        self.timer.stop()
        self.generation += 1
        self.busy.emit(True)
        if self.running:
            # One solve at a time and at most one waiting, made from the book as it is when it
            # starts: requests made meanwhile are stale and are never solved.
            self.queued = True
            return
        self._launch()

    def _launch(self) -> None:
        self.queued = False
        self.running += 1
        self.launched += 1
        prepare = self.prepare
        if prepare is not None:
            prepare = partial(prepare, context=self.context() if self.context else None)
        self.pool.start(_Job(self.generation, self.get_fieldbook().copy(), self.signals,
                             prepare))

    def solve_now(self):
        """Solve on this thread (screenshots, tests, small books) and publish the result."""
        self.timer.stop()
        self.generation += 1
        t0 = time.perf_counter()
        solution = solve_fieldbook(self.get_fieldbook())
        self.solved_book = None  # solved from the document's own book, which edits change
        self.solved.emit(solution, time.perf_counter() - t0)
        return solution

    def wait(self, msecs: int = 30000) -> bool:
        """Until the running solve is done; a waiting one is dropped (closing the window)."""
        self.queued = False
        return self.pool.waitForDone(msecs)

    def _finish(self, generation) -> bool:
        self.running -= 1
        if self.queued:
            self._launch()
        elif self.running == 0:
            self.busy.emit(False)
        return generation == self.generation

    def _done(self, generation, solved, seconds):
        solution, book = solved
        if self._finish(generation):
            self.solved_book = book
            self.solved.emit(solution, seconds)

    def _failed(self, generation, text):
        if self._finish(generation):
            self.failed.emit(text)
