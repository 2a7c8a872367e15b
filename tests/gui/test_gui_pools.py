"""What a person waits for never waits behind what the window makes on its own: a book opens
while the report's preview and the surface are still being made, and only the newest preview
waits to be made."""

from __future__ import annotations

import threading
from pathlib import Path

from PySide6.QtWidgets import QApplication

SAMPLES = Path(__file__).resolve().parents[2] / "resources" / "samples"


def _blocking(gate: threading.Event, running: list[str], name: str, calls: list | None = None):
    def work(*args):
        if calls is not None:
            calls.append(args)
        running.append(name)
        try:
            gate.wait(20)  # bounded: a pool that queues the open behind it still ends
        finally:
            running.remove(name)
        raise RuntimeError(name)  # nothing to show: the page says so

    return work


def test_a_book_opens_while_the_preview_and_the_surface_are_being_made(make_window, qtbot,
                                                                        monkeypatch):
    from app.gui.report import stage as report_stage
    from app.gui.surface import stage as surface_stage

    gate, running = threading.Event(), []
    monkeypatch.setattr(report_stage, "build_preview", _blocking(gate, running, "preview"))
    monkeypatch.setattr(surface_stage, "compute", _blocking(gate, running, "surface"))
    window = make_window()
    window.show()
    assert window.stages.show_stage("report")  # its preview starts
    window.surface_page.compute()
    qtbot.waitUntil(lambda: sorted(running) == ["preview", "surface"], timeout=10_000)
    try:
        assert window.files.open_file(str(SAMPLES / "survey_pair.csv"))
        assert sorted(running) == ["preview", "surface"]  # opened while both still ran
    finally:
        gate.set()
    assert window.report_page.wait_ready(20) and window.surface_page.wait_ready(20)


def test_only_the_newest_preview_waits_to_be_made(make_window, qtbot, monkeypatch):
    from app.gui.report import stage as report_stage

    real = report_stage.build_preview
    gate, running, calls = threading.Event(), [], []
    first = _blocking(gate, running, "preview", calls)

    def build(*args):
        return first(*args) if not calls else (calls.append(args), real(*args))[1]

    monkeypatch.setattr(report_stage, "build_preview", build)
    window = make_window()
    window.show()
    page = window.report_page
    assert window.stages.show_stage("report")
    qtbot.waitUntil(lambda: running == ["preview"], timeout=10_000)
    for lang in ("ru", "en"):  # two more previews asked for while the first is made
        window.set_language(lang)
        QApplication.processEvents()
    assert len(page._tasks) == 2  # the running one and the newest; the middle one dropped
    gate.set()
    assert page.wait_ready(30)
    assert len(calls) == 2 and calls[-1][2] == "en"
    assert "Orientation report" in "\n".join(page.preview.texts)


def test_closing_the_window_stops_the_surface_being_matched(make_window, qtbot, monkeypatch):
    from app.gui.surface import stage as surface_stage

    seen = {}

    def compute(fb, paths, cell, interval, stop, *rest):
        seen["stop"] = stop
        stop.wait(20)
        raise RuntimeError("stopped")

    monkeypatch.setattr(surface_stage, "compute", compute)
    window = make_window()
    window.show()
    window.surface_page.compute()
    qtbot.waitUntil(lambda: "stop" in seen, timeout=10_000)
    assert window.close()
    assert seen["stop"].is_set()


def test_wait_all_drops_the_work_not_begun_and_waits_for_the_rest():
    from app.gui.background import _Task, pool, wait_all

    gate, ran = threading.Event(), []
    first = _Task(lambda: (gate.wait(20), ran.append("first")), ())
    second = _Task(lambda: ran.append("second"), ())
    pool("preview").start(first)  # one thread: the second waits behind the first
    pool("preview").start(second)
    threading.Timer(0.2, gate.set).start()
    assert wait_all(10_000)
    assert ran == ["first"]
