"""Window benchmarks (not timed tests): edit → re-solve → redraw at 50 points, and cold start
to a solved window against a bare PySide6 + matplotlib window, measured in the same run.

    QT_QPA_PLATFORM=offscreen .venv/bin/python benchmarks/bench_gui.py [--cold] [--before DIR]
    QT_QPA_PLATFORM=offscreen .venv/bin/python benchmarks/bench_gui.py --stalls [ROWS ...]

``--cold`` measures the cold start only. CPU time is printed beside wall time: on a shared
machine it moves less with the load of others. ``--before DIR`` (another checkout, e.g. a git
worktree of an older commit) starts that checkout's window too, interleaved with the others.
``--stalls`` opens a book of ROWS rows (200 000 unless given; the limits accept 1 000 000),
solves it, shows every stage and plot, types a cell and undoes it, and lists every GUI-thread
step over 100 ms with where it was (``StallWatch``; the window's tests use it too). The books
are written to $PHOTOTHEO_BENCH_BOOKS when set (kept for the next run), else a temporary folder.
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(Path(__file__).resolve().parent))
from stall_watch import StallWatch, calibration_loop, drive_big_book  # noqa: E402

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

BARE = """
import time; t0 = time.perf_counter()
from PySide6.QtWidgets import QApplication, QMainWindow
from matplotlib.backends.backend_qtagg import FigureCanvasQTAgg
from matplotlib.figure import Figure
app = QApplication([])
w = QMainWindow()
fig = Figure(layout="constrained")
ax = fig.add_subplot()
ax.plot([0, 1], [0, 1], "o")
canvas = FigureCanvasQTAgg(fig)
w.setCentralWidget(canvas)
w.resize(1440, 900)
w.show()
app.processEvents()
canvas.draw()
print(time.perf_counter() - t0)
"""

OURS = """
import time; t0 = time.perf_counter()
import app.gui; app.gui.preload()  # what app.gui.run() does first
from pathlib import Path
from PySide6.QtCore import QSettings
from PySide6.QtWidgets import QApplication
from app.gui.main_window import MainWindow
from app.model import Document, example_fieldbook
app = QApplication([])
d = Path({tmp!r})
w = MainWindow(Document(example_fieldbook(), recovery_dir=d / "rec"),
               QSettings(str(d / "s.ini"), QSettings.Format.IniFormat))
w.resize(1440, 900)
w.show()
w.solve_now()
app.processEvents()
w.plots.pages["vectors"].canvas.draw()
print(time.perf_counter() - t0)
"""


def cold(code: str, root: Path = ROOT) -> tuple[float, float]:
    """Wall time and CPU time (user + system) of a fresh interpreter running ``code`` in
    ``root`` (``python -c`` puts the working folder first on sys.path)."""
    t0 = time.perf_counter()
    env = dict(os.environ, PYTHONPATH=str(root))
    proc = subprocess.Popen([sys.executable, "-c", code], cwd=root, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, env=env)
    _, status, usage = os.wait4(proc.pid, 0)
    if os.waitstatus_to_exitcode(status) != 0:
        raise SystemExit(f"the cold-start script failed:\n{code}")
    return time.perf_counter() - t0, usage.ru_utime + usage.ru_stime


def compile_program(root: Path = ROOT) -> None:
    """Byte-compile app/ and core/ first. An installed PhotoTheo (wheel, PyInstaller) starts
    from .pyc like the libraries it is compared with; a checkout run with
    PYTHONDONTWRITEBYTECODE=1 would otherwise compile its 60 modules on every start (0.1 s)."""
    import compileall

    for package in ("app", "core", "resources"):
        compileall.compile_dir(str(root / package), quiet=1)


def bench_cold_start(repeats: int = 7, before: Path | None = None) -> dict[str, float]:
    """Medians of wall and CPU seconds, and the median of the per-pair ratios."""
    compile_program()
    if before is not None:
        compile_program(before)
    tmp = tempfile.mkdtemp(prefix="phototheo-bench-")
    runs: dict[str, list] = {"bare": [], "ours": [], "before": []}
    for _ in range(repeats):  # interleaved, so load on the machine hits all alike
        runs["bare"].append(cold(BARE))
        runs["ours"].append(cold(OURS.format(tmp=tmp)))
        if before is not None:
            runs["before"].append(cold(OURS.format(tmp=tmp), before))
    out = {}
    for name in ("ours", "before") if before is not None else ("ours",):
        for i, what in enumerate(("wall", "cpu")):
            out[f"bare_{what}"] = statistics.median(b[i] for b in runs["bare"])
            out[f"{name}_{what}"] = statistics.median(o[i] for o in runs[name])
            out[f"ratio_{name}_{what}"] = statistics.median(
                o[i] / b[i] for b, o in zip(runs["bare"], runs[name], strict=True))
    return out


def bench_edit_cycle(n_points: int = 50, repeats: int = 30) -> dict:
    sys.path.insert(0, str(ROOT))
    from PySide6.QtCore import QSettings
    from PySide6.QtWidgets import QApplication

    from app.gui.main_window import MainWindow
    from app.model import Document
    from core.run.pipeline import solve_fieldbook
    from tests.synthetic.synth import synthetic_pair

    app = QApplication.instance() or QApplication([])
    tmp = Path(tempfile.mkdtemp(prefix="phototheo-bench-"))
    fb, _truth = synthetic_pair(1, n=n_points)
    w = MainWindow(Document(fb, recovery_dir=tmp / "rec"),
                   QSettings(str(tmp / "s.ini"), QSettings.Format.IniFormat))
    w.resize(1440, 900)
    w.show()
    w.solve_now()
    app.processEvents()
    canvas = w.plots.pages["vectors"].canvas
    draws = [0]
    canvas.mpl_connect("draw_event", lambda _e: draws.__setitem__(0, draws[0] + 1))
    model = w.table_models["L"]
    x = model.table.iat[0, 3]
    times = {"solve": [], "show": [], "paint": [], "total": []}
    for i in range(repeats):
        t0 = time.perf_counter()
        model.setData(model.index(0, 3), x if i % 2 else x + "1")  # one typed edit
        t1 = time.perf_counter()
        solution = solve_fieldbook(w.document.fieldbook)  # what the worker does
        t2 = time.perf_counter()
        w.show_solution(solution, t2 - t1)
        t3 = time.perf_counter()
        app.processEvents()  # the window's own repaint: a blit, or a full draw_idle
        t4 = time.perf_counter()
        times["solve"].append(t2 - t0)
        times["show"].append(t3 - t2)  # results, plot artists and the blit
        times["paint"].append(t4 - t3)
        times["total"].append(t4 - t0)
    w.runner.timer.stop()
    # The peer: a bare figure with two empty axes on a canvas of the same size, drawn the same way.
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    bare = Figure(figsize=(canvas.width() / 100, canvas.height() / 100), dpi=100)
    for ax in bare.subplots(1, 2):
        ax.set_title("title")
    bare_canvas = FigureCanvasAgg(bare)
    bare_canvas.draw()
    floor = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        bare_canvas.draw()
        floor.append(time.perf_counter() - t0)
    times["bare_draw"] = floor
    blits = w.plots.pages["vectors"].blitter.blits
    times["full_draws"] = [draws[0] / 1000]  # a count, scaled back by the ms conversion
    times["blits"] = [blits / 1000]
    w.document.modified = False
    w.close()
    return {k: statistics.median(v) * 1000 for k, v in times.items()}


def edit_cycle() -> None:
    edit = bench_edit_cycle()
    floor = edit.pop("bare_draw")
    counts = f"({edit.pop('blits'):.0f} blits, {edit.pop('full_draws'):.0f} full draws)"
    print("edit → re-solve → redraw at 50 points (median ms): "
          + ", ".join(f"{k} {v:.1f}" for k, v in edit.items()) + "  (target total ≤ 50 ms) "
          + counts)
    print(f"  peer: a bare two-axes figure of the same size draws in {floor:.1f} ms; "
          f"the whole edit cycle takes {edit['total'] / floor:.2f}x that")


def bench_stalls(rows: int, folder: Path) -> StallWatch:
    """A window opening a book of ``rows`` rows (both stations together), driven through
    ``drive_big_book`` under a ``StallWatch``."""
    sys.path.insert(0, str(ROOT))
    from PySide6.QtCore import QSettings
    from PySide6.QtWidgets import QApplication

    from app.gui.main_window import MainWindow
    from app.model import Document
    from core.run import io
    from tests.synthetic.synth import synthetic_pair

    app = QApplication.instance() or QApplication([])
    path = folder / f"book{rows}.csv"
    if not path.exists():
        io.write_csv(synthetic_pair(5, rows // 2)[0], path)
    w = MainWindow(Document(recovery_dir=folder / "rec"),
                   QSettings(str(folder / "s.ini"), QSettings.Format.IniFormat))
    w.files.ask_save = lambda: "discard"
    w.resize(1440, 900)
    w.show()
    w.stages.show_stage("book")  # as a first start, whatever the last run left
    app.processEvents()
    with StallWatch(verbose=True) as watch:
        drive_big_book(w, str(path), watch)
    w.document.modified = False
    w.close()
    return watch


def stalls(rows_list: list[int]) -> None:
    folder = Path(os.environ.get("PHOTOTHEO_BENCH_BOOKS") or tempfile.mkdtemp(prefix="phototheo-"))
    for rows in rows_list:
        calibration = calibration_loop()
        watch = bench_stalls(rows, folder)
        found = watch.stalls()
        print(f"{rows} rows: {len(found)} GUI-thread steps over 100 ms, longest "
              f"{watch.longest() * 1000:.0f} ms (calibration loop {calibration * 1000:.1f} ms)")
        for step, ms, where in found:
            print(f"  {step:<22} {ms:7.0f} ms  {where}")


def main() -> int:
    if "--stalls" in sys.argv:
        stalls([int(a) for a in sys.argv[sys.argv.index("--stalls") + 1:]] or [200_000])
        return 0
    if "--cold" not in sys.argv:
        edit_cycle()
    before = Path(sys.argv[sys.argv.index("--before") + 1]).resolve() \
        if "--before" in sys.argv else None
    c = bench_cold_start(before=before)
    print(f"cold start (median of 7, interleaved): bare PySide6 + matplotlib window "
          f"{c['bare_wall']:.2f} s wall / {c['bare_cpu']:.2f} s CPU, PhotoTheo solved window "
          f"{c['ours_wall']:.2f} s / {c['ours_cpu']:.2f} s; ratio {c['ratio_ours_wall']:.2f} "
          f"wall, {c['ratio_ours_cpu']:.2f} CPU (target ≤ 1.3)")
    if before is not None:
        print(f"  {before}: {c['before_wall']:.2f} s / {c['before_cpu']:.2f} s; ratio "
              f"{c['ratio_before_wall']:.2f} wall, {c['ratio_before_cpu']:.2f} CPU")
    return 0


if __name__ == "__main__":
    sys.exit(main())
