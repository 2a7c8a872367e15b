"""The rows of a solution's outliers are found on the solve's worker, never on the GUI thread,
and the tints they say changed are the right ones, coming and going."""

from __future__ import annotations

import threading

from PySide6.QtCore import Qt

from app.gui.book import outlier_rows
from app.gui.book.fieldbook_table import OUTLIER

BG = Qt.ItemDataRole.BackgroundRole


def _watch(model):
    """The (row, column) cells each dataChanged of ``model`` says changed."""
    said: list[tuple[int, int]] = []

    def changed(top, bottom, roles=()):
        said.extend((r, c) for r in range(top.row(), bottom.row() + 1)
                    for c in range(top.column(), bottom.column() + 1))

    model.dataChanged.connect(changed)
    return said


def _threads_of_find_rows(monkeypatch):
    threads: list[bool] = []  # True for each pass made on the GUI thread
    real = outlier_rows.find_rows

    def find_rows(names, wanted):
        threads.append(threading.current_thread() is threading.main_thread())
        return real(names, wanted)

    monkeypatch.setattr(outlier_rows, "find_rows", find_rows)
    return threads


def test_find_rows_reads_names_as_the_table_does():
    names = ["1", " 7 ", "7", "", 7, None, "17"]
    assert outlier_rows.find_rows(names, {"7", "9"}) == {"7": [1, 2, 4], "9": []}
    assert outlier_rows.find_rows(names, set()) == {}


def test_an_outlier_solved_on_the_worker_is_tinted_without_a_pass_on_the_gui_thread(
        make_window, qtbot, monkeypatch):
    window = make_window()
    model = window.table_models["L"]
    threads = _threads_of_find_rows(monkeypatch)
    said = _watch(model)
    x = float(window.document.fieldbook.stations["L"].get(6, "x"))
    with qtbot.waitSignal(window.runner.solved, timeout=20000):
        model.setData(model.index(6, 3), f"{x + 0.2:.4f}")  # point 7 becomes an outlier
    flagged = window.solution.images["L"].outliers
    assert "7" in flagged
    names = [str(n).strip() for n in window.document.fieldbook.stations["L"].cells("point")]
    _flags, rows = outlier_rows.findings_of(window.solution, "L")
    assert rows == {p: [r for r, n in enumerate(names) if n == p] for p in flagged}
    assert model.data(model.index(6, 3), BG) == OUTLIER
    assert {(r, c) for p in flagged for r in rows[p] for c in (0, 3, 4)} <= set(said)
    assert threads and not any(threads)  # every pass over the names ran on the worker

    said.clear()
    threads.clear()
    with qtbot.waitSignal(window.runner.solved, timeout=20000):
        window.undo_stack.undo()  # 7 is no outlier now: looked for as one flagged
    gone = set(flagged) - set(window.solution.images["L"].outliers)
    assert "7" in gone
    assert model.data(model.index(6, 3), BG) != OUTLIER
    assert {(names.index(p), c) for p in gone for c in (0, 3, 4)} <= set(said)
    assert threads and not any(threads)


def test_rows_of_another_book_are_not_trusted(window):
    """Rows that do not hold the names (a book changed since): the pass is made here."""
    model = window.table_models["L"]
    said = _watch(model)
    flags = {"7": {"x": 9.0}}
    model.set_findings({}, flags, {"7": [0]})  # row 0 holds point 1, not 7
    assert (6, 3) in said and (0, 3) not in said
    assert model.data(model.index(6, 3), BG) == OUTLIER
    said.clear()
    model.set_findings({}, {}, {"3": [2]})  # 7 is not among the names found: looked for here
    assert (6, 3) in said
    assert model.data(model.index(6, 3), BG) != OUTLIER


def test_many_changed_runs_are_one_range_that_leaves_the_open_editor_alone(window):
    """Thousands of outliers changing at once are said in a range per column, not a call per
    run, and the range leaves out the cell being typed in: its text stays as typed."""
    from PySide6.QtWidgets import QApplication

    from app.gui.book.fieldbook_columns import MODEL_COLUMNS
    from tests.synthetic.synth import synthetic_pair

    window.document.replace(synthetic_pair(3, 400)[0], None, ready=True)
    window.show()
    model, view = window.table_models["L"], window.table_views["L"]
    x = MODEL_COLUMNS.index("x")
    index = model.index(201, x)
    view.setCurrentIndex(index)
    view.edit(index)
    editor = view.indexWidget(index)
    editor.setText("12.5")  # typed, not committed
    said = _watch(model)
    calls = []
    model.dataChanged.connect(lambda *a: calls.append(1))
    names = [str(n).strip() for n in model.table.cells("point")]
    flagged = list(range(0, len(names), 2))  # every other row: about 200 runs per column
    model.set_findings({}, {names[r]: {"x": 9.0} for r in flagged})
    assert len(calls) <= 4  # point, x, z: a range each, the x column's in two
    assert (201, x) not in said
    assert {(flagged[0], x), (200, x), (202, x), (flagged[-1], x)} <= set(said)
    QApplication.processEvents()
    assert editor.text() == "12.5"
    assert model.data(model.index(0, x), BG) == OUTLIER
