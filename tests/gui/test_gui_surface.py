"""The Surface stage (§15): computed on a worker with its progress, shown as a picture, given
to the report; Cancel stops it; a book without scans says so; the GUI thread stays free."""

from __future__ import annotations

import time

import pytest
from PySide6.QtWidgets import QApplication

from core.run import io
from tests.surface_scene import book, rendered
from tests.synthetic.synth_match import write_scene


@pytest.fixture(scope="module")
def terrain(tmp_path_factory):
    sc = rendered()
    return write_scene(sc, book(sc), tmp_path_factory.mktemp("gui_surface"))


@pytest.fixture
def w(make_window, terrain):
    win = make_window(io.load(terrain))
    win.document.source = str(terrain)
    win.show()
    win.solve_now()
    return win


def test_compute_shows_the_surface_and_gives_it_to_the_report(w, qtbot):
    page = w.surface_page
    assert w.stages.show_stage("surface")
    w.plots.redraw_all_now()  # the window's own first drawing is not the surface's
    qtbot.wait(200)
    steps = []
    page.progress.step.connect(lambda d, t: steps.append((d, t)))
    longest = 0.0
    page.compute_button.click()
    assert page.task is not None and page.cancel_button.isEnabled()
    while page.task is not None:  # no event is handled for long: the work is all on the worker
        t0 = time.perf_counter()
        QApplication.processEvents()
        longest = max(longest, time.perf_counter() - t0)
        time.sleep(0.005)
    assert longest < 0.1
    assert page.result is not None and page.result.cells > 500
    assert not page.picture.pixmap().isNull()
    assert "points" in page.note.text()
    assert steps and steps[-1][0] == steps[-1][1]
    assert page.bar.value() == page.bar.maximum() > page.bar.minimum()  # a full bar, not 0 %
    assert w.solution.surface[0] is page.result
    from app.report.content import Figure, Heading, build

    rep = build(w.document.fieldbook, w.solution, "en")
    titles = [b.text for b in rep.blocks if isinstance(b, Heading)]
    assert "Surface of the object" in titles
    assert any(isinstance(b, Figure) and b.svg.startswith(b"<?xml") for b in rep.blocks)


def test_cancel_stops_the_work(w, qtbot):
    page = w.surface_page
    w.stages.show_stage("surface")
    page.progress.step.connect(lambda d, t: page.cancel())
    page.compute_button.click()
    assert page.wait_ready()
    assert page.result is None
    assert "cancelled" in page.note.text()
    assert page.compute_button.isEnabled() and not page.cancel_button.isEnabled()


def test_a_book_without_scans_says_so(make_window):
    from tests.surface_scene import rendered as _r

    fb = book(_r())
    win = make_window(fb)
    win.stages.show_stage("surface")
    win.surface_page.compute()
    assert win.surface_page.wait_ready()
    assert "no scan" in win.surface_page.note.text()
