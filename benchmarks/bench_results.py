"""The results' tables of a big solution on the GUI thread: their reset, a sort, a selection.

    QT_QPA_PLATFORM=offscreen .venv/bin/python benchmarks/bench_results.py [ROWS] [--repeats N]
        [--sort]

Solves a synthetic pair of ROWS / 2 points per image (ROWS rows in the points' table, 1 000 000
unless given), makes on this thread what the solve's worker makes (``results_frames.prepare``,
timed apart), then times on the GUI thread ``ResultsView.set_solution`` with the events it posts
(the reset of the points' and the parallaxes' models and their views), the same again for a
solution of as many points (an edit), the selection of a point and, with ``--sort``, a sort of
the points by v_x. Wall and CPU time of the thread, the median of the repeats. It reads only what
every version of the window has (``ResultsView``, ``results_frames.prepare``), so run it in two
checkouts (``cd`` there) in the same minutes to compare them.
"""

from __future__ import annotations

import dataclasses
import math
import os
import statistics
import sys
import time

import numpy as np

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")


def pair(n: int, seed: int = 1):
    """A solved pair of ``n`` points per image, 1 in 50 of them off by 40 µm."""
    from core.book.fieldbook import Observations
    from core.photo import geometry as g
    from core.solve.solver import solve

    rng = np.random.default_rng(seed)
    f, obs = 190.0, {}
    for st, alpha in (("L", 95.0), ("R", 85.0)):
        lam = rng.uniform(alpha - 20, alpha + 20, n)
        beta = rng.uniform(-12, 12, n)
        x, z, _ = g.project(np.radians([alpha + 0.3, 0.2, -0.1]), np.radians(lam),
                            np.radians(beta), f)
        x = x + rng.normal(0, 0.005, n) + (np.arange(n) % 50 == 7) * 0.04
        names = np.array([str(i) for i in range(n)], dtype=object)
        obs[st] = Observations(st, names, lam, beta, x, z + rng.normal(0, 0.005, n),
                               np.ones(n, bool), f)
    return solve(obs)


def timed(act) -> tuple[float, float]:
    from PySide6.QtWidgets import QApplication

    w, c = time.perf_counter(), time.thread_time()
    act()
    QApplication.processEvents()
    return time.perf_counter() - w, time.thread_time() - c


def main() -> None:
    argv = sys.argv[1:]
    repeats = 3
    if "--repeats" in argv:
        at = argv.index("--repeats")
        repeats = int(argv[at + 1])
        del argv[at:at + 2]
    sort = "--sort" in argv
    rows = int(next((a for a in argv if not a.startswith("--")), 1_000_000))
    n = rows // 2
    from PySide6.QtCore import Qt
    from PySide6.QtWidgets import QApplication

    from app.gui.orientation.results_frames import prepare
    from app.gui.orientation.results_view import ResultsView

    app = QApplication.instance() or QApplication([])
    t0 = time.perf_counter()
    base = pair(n)
    print(f"{n:,} points per image, solved in {time.perf_counter() - t0:.1f} s")
    view = ResultsView()
    view.resize(1200, 700)
    view.show()
    app.processEvents()
    times: dict[str, list[tuple[float, float]]] = {"worker": [], "first": [], "again": [],
                                                   "select": [], "sort": []}
    for i in range(repeats):
        view.set_solution(pair(10, seed=i + 2), "dms")  # a small book shown between repeats
        app.processEvents()
        first, again = dataclasses.replace(base), dataclasses.replace(base)  # nothing reused
        for sol in (first, again):
            w, c = time.perf_counter(), time.thread_time()
            prepare(sol)
            times["worker"].append((time.perf_counter() - w, time.thread_time() - c))
        times["first"].append(timed(lambda s=first: view.set_solution(s, "dms")))
        times["again"].append(timed(lambda s=again: view.set_solution(s, "dms")))
        times["select"].append(timed(lambda k=i: view.select_point("R", str(1000 + k))))
        if sort:
            order = Qt.SortOrder.DescendingOrder if i % 2 else Qt.SortOrder.AscendingOrder
            times["sort"].append(timed(lambda o=order: view.points_view.sortByColumn(5, o)))
            view.points_view.sortByColumn(-1, Qt.SortOrder.AscendingOrder)
            app.processEvents()
    print(f"{rows:,} rows in the points' table: first = a bigger book shown, again = a new "
          "solution of as many points")
    for name, got in times.items():
        if not got:
            continue
        wall = statistics.median(g[0] for g in got)
        cpu = statistics.median(g[1] for g in got)
        print(f"{name:>7}: {wall * 1000:7.0f} ms wall, {cpu * 1000:7.0f} ms CPU  "
              f"(each: {', '.join(f'{g[0] * 1000:.0f}' for g in got)} ms)")
    assert math.isfinite(base.images["L"].alpha_deg)


if __name__ == "__main__":
    main()
