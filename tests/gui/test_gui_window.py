"""The window as a whole: language, screenshot, error handling, a large book off the GUI thread."""

from __future__ import annotations

import sys
import time

from PySide6.QtCore import Qt, QTimer
from PySide6.QtGui import QImage

from app.gui import run
from app.gui.errors import ExceptHook


def test_switching_language_changes_menu_texts(window):
    assert window.menus["file"].title() == "&File"
    window.set_language("ru")
    assert window.menus["file"].title() == "&Файл"
    assert window.menu_actions["save"].text() == "&Сохранить"
    assert window.table_models["L"].headerData(0, Qt.Orientation.Horizontal) == "Точка"
    assert "Левая станция" in window.table_boxes["L"].title()
    assert window.settings.value("language") == "ru"
    assert window.plots.lang == "ru"
    window.set_language("en")
    assert window.menus["file"].title() == "&File"


def test_screenshot_writes_a_solved_window(tmp_path):
    out = tmp_path / "shot.png"
    assert run(None, str(out)) == 0
    image = QImage(str(out))
    assert image.width() >= 1280 and image.height() >= 800
    colours = {image.pixel(x, y) for x in range(0, image.width(), 37)
               for y in range(0, image.height(), 29)}
    assert len(colours) > 20  # not blank: tables, text and plots


def test_screenshot_of_a_missing_file_fails_cleanly(tmp_path, messages, capsys):
    """Nobody watches a screenshot run: the reason is one line on stderr, never a box."""
    assert run(str(tmp_path / "nope.csv"), str(tmp_path / "x.png")) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert not messages and len(err) == 1 and "nope.csv" in err[0]


def test_unexpected_exception_opens_a_dialog_and_the_window_goes_on(window, messages):
    hook = ExceptHook(lambda: window)
    try:
        raise RuntimeError("boom")
    except RuntimeError:
        hook(*sys.exc_info())
    title, _text, details = messages[-1]
    assert title == "Unexpected error" and "RuntimeError: boom" in details
    model = window.table_models["L"]
    model.setData(model.index(0, 0), "still works")
    assert window.solve_now().images["L"].success


def test_known_error_becomes_a_titled_message(window, messages):
    from core.base.errors import FieldBookError

    hook = ExceptHook(lambda: window)
    try:
        raise FieldBookError("point 7 is behind the camera")
    except FieldBookError:
        hook(*sys.exc_info())
    assert messages[-1][0] == "PhotoTheo" and "behind the camera" in messages[-1][1]


def test_a_failed_image_is_a_message_not_a_crash(window):
    """Two used points still orient an image in the general model (MIN_POINTS); with one left it
    fails, and the status bar says why in the core's own words, without a crash."""
    model = window.table_models["L"]
    for row in range(2, len(model.table)):
        model.setData(model.index(row, 5), 0, 10)  # CheckStateRole: leave 2 points only
    solution = window.solve_now()
    assert solution.images["L"].success and solution.images["L"].points.used.sum() == 2
    model.setData(model.index(1, 5), 0, 10)  # and now 1
    solution = window.solve_now()
    failed = solution.images["L"]
    assert not failed.success
    assert failed.message == "the general model needs at least 2 used points, this image has 1"
    assert failed.message in window.status.text()
    assert solution.images["R"].success


def test_large_book_solves_off_the_gui_thread(make_window, qtbot, monkeypatch):
    """The worker waits until the GUI thread has ticked three times before it solves: on the
    GUI thread that would never happen (the test would fail on the wait), and it does not hang
    on a busy machine the way a count of ticks during a 0.4 s solve could."""
    import threading

    from app.gui import solve_runner
    from tests.synthetic.synth import synthetic_pair

    threads, ticked, ticks = [], threading.Event(), []
    real = solve_runner.solve_fieldbook

    def gated(fb):
        threads.append(threading.get_ident())
        if threads[-1] != main:
            assert ticked.wait(30), "the GUI thread did not run while the worker waited"
        return real(fb)

    main = threading.get_ident()
    monkeypatch.setattr(solve_runner, "solve_fieldbook", gated)
    fb, _truth = synthetic_pair(3, n=10_000)
    window = make_window(fb)  # its first solve runs here, on this thread (solve_now)
    timer = QTimer()

    def tick():
        ticks.append(time.perf_counter())
        if len(ticks) >= 3:
            ticked.set()

    timer.timeout.connect(tick)
    timer.start(20)
    model = window.table_models["L"]
    with qtbot.waitSignal(window.runner.solved, timeout=60_000):
        model.setData(model.index(0, 3), "1,5")
        window.runner.start()
    timer.stop()
    assert threads[-1] != main  # the re-solve ran on a worker thread
    assert window.solution.images["L"].success
    assert len(window.solution.images["L"].points) == 10_000
    assert window.document.fieldbook.stations["L"].get(0, "x") == "1,5"
    gaps = [b - a for a, b in zip(ticks, ticks[1:], strict=False)]
    assert len(ticks) >= 3 and max(gaps) < 2.0  # the event loop kept running while solving
