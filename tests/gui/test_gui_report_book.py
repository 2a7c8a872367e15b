"""The report's preview is made from the book the solution was solved from: the pair agrees
even while a newer edit waits for its solve, and the GUI thread does not copy a big book again
for it (0.13-0.21 s at 1 000 000 rows)."""

from __future__ import annotations


def test_the_preview_takes_the_solved_copy_of_the_book_not_a_new_one(make_window, qtbot,
                                                                      monkeypatch):
    from core.book.fieldbook import FieldBook

    window = make_window()
    window.resize(1200, 800)
    window.show()
    model = window.table_models["L"]
    model.setData(model.index(0, 0), "Renamed1")  # solved on the worker
    qtbot.waitUntil(lambda: window.solution is not None and not window.runner.running
                    and not window.runner.timer.isActive() and any(
                        "Renamed1" in r.points.point for r in window.solution.images.values()),
                    timeout=20_000)
    copies = []
    original = FieldBook.copy
    monkeypatch.setattr(FieldBook, "copy", lambda fb: copies.append(fb) or original(fb))
    window.runner.timer.stop()
    assert window.stages.show_stage("report")
    assert window.report_page.wait_ready()
    assert copies == []  # the solve's own copy was taken
    text = "\n".join(window.report_page.preview.texts)
    assert "Renamed1" in text


def test_after_a_solve_on_this_thread_the_preview_copies_the_book(make_window, monkeypatch):
    from core.book.fieldbook import FieldBook

    window = make_window()  # solve_now: solved from the document's own book
    window.show()
    copies = []
    original = FieldBook.copy
    monkeypatch.setattr(FieldBook, "copy", lambda fb: copies.append(fb) or original(fb))
    assert window.stages.show_stage("report")
    assert window.report_page.wait_ready()
    assert copies == [window.document.fieldbook]
