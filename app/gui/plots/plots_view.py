"""The plots of ``app.plots`` in tabs, each on its own canvas with a navigation toolbar."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from matplotlib.backends.backend_qtagg import FigureCanvasQTAgg, NavigationToolbar2QT
from matplotlib.figure import Figure
from matplotlib.text import Annotation
from PySide6.QtCore import Signal
from PySide6.QtWidgets import QTabWidget, QVBoxLayout, QWidget

from app import plots
from app.gui.plots.blit import Blitter
from core.base.vocab import DEFAULT_PLATE

# (key, drawing function, takes ``selected``)
# (the signatures differ: draw(figure, solution, [selected=...,] lang=..., **extra))
PLOTS: tuple[tuple[str, Callable[..., Any], bool], ...] = (
    ("vectors", plots.draw_residual_vectors, True),
    ("per_point", plots.draw_residuals_per_point, True),
    ("angles", plots.draw_angles, False),
    ("parallax", plots.draw_parallax, True),
)


PLOT_LIMIT = plots.PLOT_LIMIT
plot_sample = plots.plot_sample  # where the window's tests and benchmarks look for it


class _Toolbar(NavigationToolbar2QT):
    def __init__(self, canvas, parent, blitter):
        super().__init__(canvas, parent)
        self.blitter = blitter

    def save_figure(self, *args):
        with self.blitter.static():  # a saved file must hold the data, not only the frame
            return super().save_figure(*args)


class PlotPage(QWidget):
    def __init__(self, parent=None):
        super().__init__(parent)
        self.figure = Figure(figsize=(6, 4), layout="constrained")
        self.canvas = FigureCanvasQTAgg(self.figure)
        self.blitter = Blitter(self.canvas)
        self.toolbar = _Toolbar(self.canvas, self, self.blitter)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(self.toolbar)
        layout.addWidget(self.canvas, 1)
        self.dirty = True
        # Constrained layout costs more than the drawing itself. Its result is kept and reused
        # while the plot has the same axes and the canvas the same size (every edit, typically).
        self.layout_key = None
        self.positions = None
        self.suptitle_xy = None
        self.canvas.mpl_connect("draw_event", self._remember_layout)
        self.canvas.mpl_connect("resize_event", self._resized)

    def _key(self):
        # What moves the layout: a failed image's axes have no ticks or labels, and positions
        # remembered from one would push a solved image's labels off the canvas.
        axes = tuple((len(ax.texts) > 0, len(ax.get_xticks()) > 0, len(ax.get_yticks()) > 0,
                      ax.get_xlabel(), ax.get_ylabel(), ax.get_title()) for ax in self.figure.axes)
        supx = getattr(self.figure, "_supxlabel", None)
        return (axes, self.canvas.width(), self.canvas.height(), len(self.figure.axes),
                supx.get_text() if supx is not None else None)

    def prepare_layout(self) -> None:
        """After a plot function drew on the figure: reuse the remembered layout if it fits."""
        if self.positions is not None and self._key() == self.layout_key:
            self.figure.set_layout_engine("none")
            for ax, pos in zip(self.figure.axes, self.positions, strict=True):
                ax.set_position(pos, which="original")
            title = getattr(self.figure, "_suptitle", None)
            if title is not None and self.suptitle_xy is not None:
                title.set_position(self.suptitle_xy)  # constrained layout had moved it
        else:
            self.figure.set_layout_engine("constrained")
            self.positions = None

    def _remember_layout(self, _event) -> None:
        if self.positions is None and self.figure.axes:
            self.layout_key = self._key()
            self.positions = [ax.get_position(original=True) for ax in self.figure.axes]
            title = getattr(self.figure, "_suptitle", None)
            self.suptitle_xy = title.get_position() if title is not None else None
            # Later full draws of the same plot (the first paint's second draw, pan, zoom)
            # keep this layout instead of measuring every label again; a resize lays out anew.
            self.figure.set_layout_engine("none")

    def _resized(self, _event) -> None:
        if self.positions is not None:
            self.positions = None
            self.figure.set_layout_engine("constrained")


class PlotsView(QTabWidget):
    """Draws only the visible tab; the others are redrawn when they are shown (edits stay fast)."""

    point_picked = Signal(object, str)  # station ("L"/"R"/None), point

    def __init__(self, parent=None):
        super().__init__(parent)
        self.solution = None
        self.selected = None
        self.lang = "en"
        self.unit = "dms"  # angles as the project shows them
        self.plate = DEFAULT_PLATE
        self.pages = {}
        for key, _draw, _sel in PLOTS:
            page = PlotPage(self)
            page.canvas.mpl_connect("pick_event", self._picked)
            self.pages[key] = page
            self.addTab(page, key)
        self.currentChanged.connect(lambda _i: self.redraw_current())
        self.retranslate()

    def retranslate(self) -> None:
        titles = {"vectors": self.tr("Residual vectors"), "per_point": self.tr("v per point"),
                  "angles": self.tr("Angles α, ω, κ"), "parallax": self.tr("Parallax")}
        for i, (key, _d, _s) in enumerate(PLOTS):
            self.setTabText(i, titles[key])

    def set_solution(self, solution, lang: str | None = None, unit: str | None = None,
                     plate: str | None = None) -> None:
        self.solution = solution
        self.lang = lang or self.lang
        self.unit = unit or self.unit
        self.plate = plate or self.plate
        for page in self.pages.values():
            page.dirty = True
        self.redraw_current()

    def set_selected(self, selected) -> None:
        if selected == self.selected:
            return
        self.selected = selected
        for key, _d, takes in PLOTS:
            if takes:
                self.pages[key].dirty = True
        self.redraw_current()

    def showEvent(self, event):
        super().showEvent(event)
        self.redraw_current()

    def redraw_current(self) -> None:
        if not self.isVisible():
            return  # a hidden canvas has no size to lay out; drawn when shown
        index = self.currentIndex()
        if 0 <= index < len(PLOTS):  # tabs after the plots (the plates) draw themselves
            self.redraw(PLOTS[index][0])

    def redraw(self, key: str, force: bool = False) -> None:
        page = self.pages[key]
        if self.solution is None or not (page.dirty or force):
            return
        _key, draw, takes = next(p for p in PLOTS if p[0] == key)
        shown = plot_sample(self.solution, keep=self.selected)
        extra = {"vectors": {"plate": self.plate}, "angles": {"unit": self.unit}}.get(key, {})
        if takes:
            draw(page.figure, shown, selected=self.selected, lang=self.lang, **extra)
        else:
            draw(page.figure, shown, lang=self.lang, **extra)
        page.prepare_layout()
        for ax in page.figure.axes:  # point labels need not move the layout; measuring is slow
            for text in ax.texts:
                if isinstance(text, Annotation):
                    text.set_in_layout(False)
        page.blitter.show()
        page.dirty = False

    def redraw_all_now(self) -> None:
        """Every tab drawn at once (for screenshots)."""
        for key, _d, _s in PLOTS:
            self.redraw(key, force=True)
            self.pages[key].canvas.draw()

    def _picked(self, event) -> None:
        names = getattr(event.artist, "point_names", None)
        if not names or not len(event.ind):
            return
        self.point_picked.emit(getattr(event.artist, "station", None), str(names[event.ind[0]]))
