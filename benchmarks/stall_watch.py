"""Stalls of the window's GUI thread: a timer's late beats, named by where the thread was.

``StallWatch`` beats a 10 ms timer on the GUI thread; a watchdog thread samples the GUI thread's
stack whenever a beat is late, and the garbage collector's runs are timed, so each gap over the
bound is listed with the step under way, the code it was in and the collector's share.
``drive_big_book`` is what a person does with a book. benchmarks/bench_gui.py ``--stalls`` and
tests/gui/test_gui_stalls.py both use them, so the test and the benchmark measure alike.
"""

from __future__ import annotations

import collections
import math
import sys
import time
from collections.abc import Callable
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


class StallWatch:
    """Every gap over ``bound`` seconds between the beats of a 10 ms timer on the GUI thread,
    with the step under way and where the GUI thread was during it.

    A watchdog thread samples the GUI thread's Python stack whenever a beat is late, so a stall
    is named by the code of ours it was in (``app/``, ``core/``), innermost last."""

    def __init__(self, bound: float = 0.1, period_ms: int = 10, verbose: bool = False):
        import threading

        from PySide6.QtCore import QTimer

        self.bound, self.step_name, self.verbose = bound, "start", verbose
        self.beats: list[tuple[float, str]] = []
        self.collections: list[tuple[float, float, int]] = []  # the garbage collector's runs
        self.samples: list[tuple[float, str]] = []
        self._main = threading.main_thread().ident
        self._stop = threading.Event()
        self.timer = QTimer()
        self.timer.setInterval(period_ms)
        self.timer.timeout.connect(self._beat)
        self._watchdog = threading.Thread(target=self._watch, daemon=True)

    def __enter__(self) -> StallWatch:
        import gc

        gc.callbacks.append(self._collected)
        self._beat()
        self.timer.start()
        self._watchdog.start()
        return self

    def __exit__(self, *_exc: object) -> None:
        import gc

        gc.callbacks.remove(self._collected)
        self._beat()
        self.timer.stop()
        self._stop.set()
        self._watchdog.join()

    def step(self, name: str) -> None:
        """The step the driver starts now (the beat closes the gap before it)."""
        self._beat()
        self.step_name = name
        if self.verbose:
            print(f"  … {name}", file=sys.stderr, flush=True)

    def _collected(self, phase: str, info: dict) -> None:
        if phase == "start":
            self._gc_start = time.perf_counter()
        else:
            self.collections.append((self._gc_start, time.perf_counter(), info["generation"]))

    def _beat(self) -> None:
        self.beats.append((time.perf_counter(), self.step_name))

    def _watch(self) -> None:
        while not self._stop.wait(0.02):
            now = time.perf_counter()
            if self.beats and now - self.beats[-1][0] > self.bound / 2:
                frame = sys._current_frames().get(self._main)
                if frame is not None:
                    self.samples.append((now, _where(frame)))

    def stalls(self) -> list[tuple[str, float, str]]:
        """(step, ms, where) of every gap over the bound, in order."""
        out = []
        for (a, _s), (b, step) in zip(self.beats[:-1], self.beats[1:], strict=True):
            if b - a > self.bound:
                seen = collections.Counter(w for t, w in self.samples if a < t < b)
                # no sample: Qt's C++ held the interpreter's lock all along
                where = seen.most_common(1)[0][0] if seen else "Qt's C++ (no sample)"
                gc_ms = sum(min(e, b) - max(s, a) for s, e, _g in self.collections
                            if s < b and e > a) * 1000
                if gc_ms >= 20:
                    where += f" [garbage collector {gc_ms:.0f} ms]"
                out.append((step, (b - a) * 1000, where))
        return out

    def longest(self) -> float:
        return max((b[0] - a[0] for a, b in zip(self.beats[:-1], self.beats[1:], strict=True)),
                   default=0.0)


def _where(frame) -> str:
    """The functions of ours on a stack, outermost first (the driver's own left out); with
    none of ours, the innermost library function (matplotlib drawing from a paint event)."""
    names, inner = [], None
    while frame is not None:
        path = Path(frame.f_code.co_filename)
        ours = path.is_relative_to(ROOT) and path.parts[len(ROOT.parts)] in ("app", "core")
        if ours:
            names.append(f"{path.stem}.{frame.f_code.co_name}")
        elif inner is None and path.parent != Path(__file__).parent:
            inner = f"{path.parent.name}/{path.stem}.{frame.f_code.co_name}"
        frame = frame.f_back
    names.reverse()
    if len(names) > 4:
        names = [*names[:2], "…", *names[-2:]]
    return " › ".join(names) or inner or "the event loop (Qt's C++)"


def calibration_loop(repeats: int = 5) -> float:
    """Seconds of a fixed piece of Python work (best of ``repeats``): how fast this machine
    runs at this moment, to scale a bound on a shared, loaded machine."""
    best = math.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        sum(i * i for i in range(200_000))
        best = min(best, time.perf_counter() - t0)
    return best


def wait_until(done: Callable[[], bool], seconds: float = 300.0) -> None:
    """Run the event loop until ``done()`` (the way a person waits: nothing else happens)."""
    from PySide6.QtCore import QEventLoop, QTimer

    loop = QEventLoop()
    poll = QTimer()
    poll.timeout.connect(lambda: loop.quit() if done() else None)
    poll.start(10)
    end = time.perf_counter() + seconds
    while not done() and time.perf_counter() < end:
        QTimer.singleShot(200, loop.quit)
        loop.exec()
    poll.stop()
    if not done():
        raise TimeoutError("the window did not get there in time")


def drive_big_book(window, path: str, watch: StallWatch) -> None:
    """What a person does with a big book: open it, let it solve, look at every stage and every
    plot, type a cell, undo it; each step waits for the window to settle (solved, drawn)."""
    from PySide6.QtWidgets import QApplication

    from app.gui import STAGES

    solutions = [0]
    window.runner.solved.connect(lambda *_a: solutions.__setitem__(0, solutions[0] + 1))

    def settle(step: str, act: Callable[[], object], solves: int = 0) -> None:
        watch.step(step)
        before = solutions[0]
        act()
        wait_until(lambda: solutions[0] >= before + solves and not window.runner.running
                   and not window.runner.timer.isActive())
        wait_until(lambda: not window.report_page.busy())
        QApplication.processEvents()

    settle("open", lambda: window.files.open_file(path), solves=1)
    for stage in (*STAGES, STAGES[0]):
        settle(f"stage {stage}", lambda s=stage: window.stages.show_stage(s))
    window.stages.show_stage("orientation")
    from app.gui.plots.plots_view import PLOTS

    for i in range(len(PLOTS)):
        settle(f"plot {window.plots.tabText(i)}", lambda i=i: window.plots.setCurrentIndex(i))
    window.stages.show_stage("book")
    view, model = window.table_views["L"], window.table_models["L"]
    index = model.index(0, 3)  # x of the first row

    def type_cell() -> None:
        view.setCurrentIndex(index)
        view.edit(index)
        editor = view.indexWidget(index)
        editor.setText(editor.text() + "1")
        view.commit_editor()

    settle("type a cell", type_cell, solves=1)
    settle("undo", window.undo_stack.undo, solves=1)
    settle("stage orientation", lambda: window.stages.show_stage("orientation"))
