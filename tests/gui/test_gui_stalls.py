"""A big book never holds the GUI thread: opened, solved, every stage shown, a cell typed and
undone, no step of the window's own thread takes longer than the bound.

The steps are benchmarks/bench_gui.py's own (benchmarks/stall_watch.py: ``drive_big_book`` under
a ``StallWatch``, a 10 ms timer beating on the GUI thread, every late beat a stall), so the test
and the benchmark measure the same thing; benchmarks/README.md has the figures at 1 000 000 rows.

The bound is 100 ms on a quiet machine. The machine that runs the tests is shared, so the bound
is scaled by a calibration loop measured in the same run against the same loop on a quiet
machine (``QUIET_LOOP``): twice as slow a loop, twice the bound.

Four kinds of step are still over it, each with its own ceiling here (so that they do not grow
unseen) and its figures in benchmarks/README.md: the plots, which matplotlib draws on the GUI
thread; reading the book, whose worker keeps Python's lock in long calls; the report stage,
whose worker draws the figures' SVG in one call of Qt that keeps the lock; the Book stage
shown, whose two tables ask Python for every visible cell's text, tint and tip (80 ms for the
12-row example under the same load).
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
ROWS = 100_000  # both stations together: 50 000 points; 15 s quiet, 30 s under load
QUIET_LOOP = 0.010  # s: bench_gui.calibration_loop on the development machine, load below 1
BOUND = 0.100  # s: the longest a step of the GUI thread may take on that machine
#: steps still over the bound, by how their name starts, and the ceiling each is held to (s)
KNOWN = {"stage orientation": 2.5, "plot ": 2.5, "open": 0.5, "stage report": 0.5,
         "stage book": 0.25}


def _bench():
    spec = importlib.util.spec_from_file_location("stall_watch",
                                                  ROOT / "benchmarks" / "stall_watch.py")
    bench = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(bench)
    return bench


def test_no_step_of_a_big_book_holds_the_gui_thread(make_window, tmp_path, qtbot):
    from core.run import io
    from tests.synthetic.synth import synthetic_pair

    bench = _bench()
    path = tmp_path / "big.csv"
    io.write_csv(synthetic_pair(5, ROWS // 2)[0], path)
    window = make_window()
    window.resize(1440, 900)
    window.show()
    qtbot.waitExposed(window)
    scale = max(1.0, bench.calibration_loop() / QUIET_LOOP)
    with bench.StallWatch(bound=BOUND * scale) as watch:
        bench.drive_big_book(window, str(path), watch)
    scale = max(scale, bench.calibration_loop() / QUIET_LOOP)  # the load may have grown
    assert len(window.document.fieldbook.stations["L"]) == ROWS // 2
    assert window.solution is not None and window.solution.success
    over = []
    for step, ms, where in watch.stalls():
        ceiling = next((c for name, c in KNOWN.items() if step.startswith(name)), BOUND)
        if ms > ceiling * scale * 1000:
            over.append((step, round(ms), round(ceiling * scale * 1000), where))
    assert not over, f"(step, ms, bound ms, where), scale {scale:.2f}: {over}"
