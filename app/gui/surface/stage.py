"""The Surface stage (§15): the DEM of the pair as a hillshade under its contours, with the
stations, the control points and the area both plates see.

Everything heavy runs on a worker: reading the scans, matching, gridding, the contours, and
drawing the picture on a matplotlib ``Figure`` (the report's own, ``app.plots_surface``) into an
image; the GUI thread only shows that image. The worker reports progress by a signal and stops
at the next strip when Cancel sets its event.
"""

from __future__ import annotations

import threading
from pathlib import Path

from PySide6.QtCore import QCoreApplication, QObject, Qt, Signal
from PySide6.QtGui import QImage, QPixmap
from PySide6.QtWidgets import (
    QDoubleSpinBox,
    QHBoxLayout,
    QLabel,
    QProgressBar,
    QPushButton,
    QSizePolicy,
    QVBoxLayout,
    QWidget,
)

from app.gui.background import _Task, pool

translate = QCoreApplication.translate
PICTURE_DPI = 100


class _Progress(QObject):
    step = Signal(int, int)


def compute(fb, paths: dict, cell: float, interval: float, stop: threading.Event,
            progress, size: tuple[int, int], lang: str):
    """On a worker: the surface, its contours and its picture (a QImage of ``size`` px)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    from app.cli_match import load_grey
    from app.plots_surface import draw_surface
    from core.base.messages import msg
    from core.surface import SurfaceError, surface
    from core.surface.contours import contours

    images = {}
    for st in ("L", "R"):
        if not paths.get(st):
            raise SurfaceError(msg("surface.no_scan", station=st))
        images[st] = load_grey(Path(paths[st]))
    result = surface(fb, images, cell, progress=progress, cancelled=stop.is_set)
    lines = contours(result.dem, interval)
    w, h = size
    fig = Figure(figsize=(w / PICTURE_DPI, h / PICTURE_DPI), dpi=PICTURE_DPI,
                 layout="constrained")
    canvas = FigureCanvasAgg(fig)
    draw_surface(fig, result, lines, lang)
    canvas.draw()
    rgba = bytes(canvas.buffer_rgba())
    image = QImage(rgba, int(canvas.get_width_height()[0]), int(canvas.get_width_height()[1]),
                   QImage.Format.Format_RGBA8888).copy()
    return result, lines, image


class SurfacePage(QWidget):
    """Cell and contour interval, Compute and Cancel, the progress and the picture."""

    def __init__(self, window, parent=None):
        super().__init__(parent)
        self.window_ = window
        self.cell = QDoubleSpinBox()
        self.cell.setRange(0.1, 1000.0)
        self.cell.setValue(5.0)
        self.cell.setSuffix(" m")
        self.interval = QDoubleSpinBox()
        self.interval.setRange(0.1, 1000.0)
        self.interval.setValue(10.0)
        self.interval.setSuffix(" m")
        self.compute_button = QPushButton()
        self.compute_button.clicked.connect(self.compute)
        self.cancel_button = QPushButton()
        self.cancel_button.clicked.connect(self.cancel)
        self.cancel_button.setEnabled(False)
        self.bar = QProgressBar()
        self.bar.setRange(0, 1)
        self.cell_label, self.interval_label = QLabel(), QLabel()
        self.note = QLabel()
        self.note.setWordWrap(True)
        self.picture = QLabel()
        self.picture.setAlignment(Qt.AlignmentFlag.AlignCenter)
        self.picture.setSizePolicy(QSizePolicy.Policy.Ignored, QSizePolicy.Policy.Ignored)
        row = QHBoxLayout()
        for w in (self.cell_label, self.cell, self.interval_label, self.interval,
                  self.compute_button, self.cancel_button, self.bar):
            row.addWidget(w)
        lay = QVBoxLayout(self)
        lay.setContentsMargins(4, 4, 4, 4)
        lay.addLayout(row)
        lay.addWidget(self.note)
        lay.addWidget(self.picture, 1)
        self.progress = _Progress(self)
        self.progress.step.connect(self._step)
        self.task = None
        self.stop = threading.Event()
        self.result = None
        self.retranslate()

    def retranslate(self) -> None:
        self.cell_label.setText(translate("Stages", "Cell"))
        self.interval_label.setText(translate("Stages", "Contour interval"))
        self.compute_button.setText(translate("Stages", "Compute surface"))
        self.cancel_button.setText(translate("Stages", "Cancel"))
        if self.task is None and self.result is None:
            self.note.setText(translate("Stages", "Both plates scanned and oriented and both "
                                        "stations known: match them densely into a DEM"))

    def compute(self) -> None:
        from app.gui.plates.stage import scan_path

        if self.task is not None:
            return
        window = self.window_
        doc = window.document
        self.stop = threading.Event()
        paths = {st: scan_path(doc, st) for st in ("L", "R")}
        size = (max(400, self.picture.width()), max(300, self.picture.height()))
        task = _Task(compute, (doc.fieldbook.copy(), paths, self.cell.value(),
                               self.interval.value(), self.stop, self.progress.step.emit, size,
                               window.language))
        task.signals.done.connect(self._done)
        task.signals.failed.connect(self._failed)
        self.task = task
        self.compute_button.setEnabled(False)
        self.cancel_button.setEnabled(True)
        self.bar.setRange(0, 0)
        self.note.setText(translate("Stages", "Matching the pair…"))
        pool("surface").start(task)

    def cancel(self) -> None:
        self.stop.set()

    def wait_ready(self, seconds: float = 120.0) -> bool:
        """For a picture or a test: until the surface under way is shown."""
        import time

        from PySide6.QtWidgets import QApplication

        end = time.monotonic() + seconds
        while self.task is not None and time.monotonic() < end:
            QApplication.processEvents()
            time.sleep(0.01)
        return self.task is None

    def _step(self, done: int, total: int) -> None:
        self.bar.setRange(0, max(total, 1))
        self.bar.setValue(done)

    def _finish(self) -> None:
        self.task = None
        self.compute_button.setEnabled(True)
        self.cancel_button.setEnabled(False)
        self.bar.setRange(0, 1)
        self.bar.setValue(0)

    def _done(self, value) -> None:
        self._finish()
        self.bar.setValue(1)  # done: a full bar, not the 0 % of a surface never computed
        result, lines, image = value
        self.result = result
        solution = self.window_.solution
        if solution is not None:
            solution.surface = (result, lines)  # the report's page
            self.window_.report_page.invalidate()
        self.picture.setPixmap(QPixmap.fromImage(image))
        from core.base.messages import text

        self.note.setText(text("surface.summary", self.window_.language, points=len(result.enh),
                               cells=result.cells, cell=result.grid.cell,
                               coverage=result.coverage, sigma=result.sigma_h_median))

    def _failed(self, exc: BaseException) -> None:
        self._finish()
        from core.base.messages import message_of, render

        self.note.setText(render(message_of(exc), self.window_.language))
