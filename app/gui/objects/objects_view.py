"""Object points in the window (§10): the coordinate catalogue and the plan view, in tabs.

Thin adapters: the catalogue is a ``ColumnsModel`` over the solution's object points (their
``ObjectPoints`` arrays, sorted in the model), the plan is ``app.plots_plan.draw_plan`` on its
own canvas. Both come with every solution from the worker, so they follow every edit with the
orientation.
"""

from __future__ import annotations

import numpy as np
from matplotlib.backends.backend_qtagg import FigureCanvasQTAgg, NavigationToolbar2QT
from matplotlib.figure import Figure
from PySide6.QtCore import Signal
from PySide6.QtWidgets import QLabel, QTabWidget, QVBoxLayout, QWidget

from app import plots_plan
from app.gui.columns_model import ColumnsModel, Rows
from app.gui.orientation.results_view import results_table
from core.base.messages import render
from core.book.stations import KEYS

CATALOGUE_COLUMNS = [
    ("point", "Point", None), ("kind_text", "Kind", None), ("E", "E, m", 3), ("N", "N, m", 3),
    ("H", "H, m", 3), ("sigma_E", "σE, m", 3), ("sigma_N", "σN, m", 3), ("sigma_H", "σH, m", 3),
    ("sigma_image_E", "σE image", 3), ("sigma_image_N", "σN image", 3),
    ("sigma_image_H", "σH image", 3), ("ellipse_a", "a, m", 3), ("ellipse_b", "b, m", 3),
    ("ellipse_azimuth_deg", "az. a, °", 1), ("gamma_deg", "γ, °", 2),
    ("theo_d_m", "theod. d, m", 3), ("message", "Note", None)]


class ObjectsView(QTabWidget):
    """``set_solution(solution, lang)``; ``point_picked(station, point)`` on a click or a row."""

    point_picked = Signal(object, str)

    def __init__(self, parent=None):
        super().__init__(parent)
        self.solution = None
        self.lang = "en"
        self.selected = None
        self.model = ColumnsModel(CATALOGUE_COLUMNS, self, self._texts())
        self.table = results_table(self.model)
        self.table.clicked.connect(self._row_clicked)
        self.note = QLabel()
        self.note.setWordWrap(True)
        page = QWidget()
        lay = QVBoxLayout(page)
        lay.setContentsMargins(2, 2, 2, 2)
        lay.addWidget(self.note)
        lay.addWidget(self.table)
        self.figure = Figure(figsize=(6, 5))
        self.canvas = FigureCanvasQTAgg(self.figure)
        self.canvas.mpl_connect("pick_event", self._picked)
        plan = QWidget()
        play = QVBoxLayout(plan)
        play.setContentsMargins(0, 0, 0, 0)
        play.addWidget(NavigationToolbar2QT(self.canvas, plan))
        play.addWidget(self.canvas)
        self.addTab(page, "")
        self.addTab(plan, "")
        self.plan_stale = False  # drawn when its tab is shown (a hidden plan cost each solve)
        self.currentChanged.connect(self._tab_changed)
        self.retranslate()

    def add_coordinates(self, view) -> None:
        """The editable E, N, H of the control points, as a third tab."""
        self.coordinates = view
        self.addTab(view, "")
        self.retranslate()

    def retranslate(self) -> None:
        self.setTabText(0, self.tr("Coordinate catalogue"))
        self.setTabText(1, self.tr("Plan view"))
        if self.count() > 2:
            self.setTabText(2, self.tr("Control coordinates"))
            self.coordinates.retranslate()
        headers = {"point": self.tr("Point"), "kind_text": self.tr("Kind"),
                   "sigma_image_E": self.tr("σE image"), "sigma_image_N": self.tr("σN image"),
                   "sigma_image_H": self.tr("σH image"), "ellipse_azimuth_deg": self.tr("az. a, °"),
                   "theo_d_m": self.tr("theod. d, m"), "message": self.tr("Note")}
        for key in ("E", "N", "H"):
            headers[key] = self.tr("%1, m").replace("%1", key)
            headers[f"sigma_{key}"] = self.tr("σ%1, m").replace("%1", key)
        headers["ellipse_a"], headers["ellipse_b"] = self.tr("a, m"), self.tr("b, m")
        self.model.set_headers(headers)
        self._show()

    def _kind(self, kind: str) -> str:
        return self.tr("control") if kind == "control" else self.tr("new")

    def _texts(self) -> dict:
        """How the text columns read in the language of the moment (each painted cell)."""
        return {"kind_text": self._kind, "message": lambda m: render(m, self.lang)}

    def set_solution(self, solution, lang: str = "en") -> None:
        self.solution, self.lang = solution, lang
        self._show()

    def _show(self) -> None:
        result = getattr(self.solution, "objects", None)
        if result is None:
            said = [p for p in getattr(self.solution, "skipped", [])
                    if not p.station and p.column in (*KEYS, "E", "N", "H")]
            if said:  # what is wrong with the stations, in the book's own words
                self.note.setText(self.tr("No object points: %1").replace(
                    "%1", said[0].render(self.lang)))
            else:
                self.note.setText(self.tr("No object points: give the stations (station_L and "
                                          "station_R, or base_length and base_azimuth) to "
                                          "intersect the points seen on both images."))
            self.model.set_texts(self._texts())
            self.model.set_rows(Rows.empty([c[0] for c in CATALOGUE_COLUMNS]))
        else:
            pts = result.points
            ok = pts.ok
            columns = {k: getattr(pts, k) for k, _h, _d in CATALOGUE_COLUMNS if k != "kind_text"}
            self.model.set_texts(self._texts())
            outlier = pts.outlier if pts.outlier is not None else np.zeros(len(ok), bool)
            self.model.set_rows(Rows({**columns, "kind_text": pts.kind}, outlier,
                                     ~ok))  # failed rows greyed
            n_ok = int(np.count_nonzero(ok))
            st = result.stations
            text = self.tr("%1 of %2 points intersected; base %3 m").replace(
                "%1", str(n_ok)).replace("%2", str(len(ok))).replace("%3", f"{st.base:.3f}")
            if result.message:
                text += "; " + render(result.message, self.lang)
            self.note.setText(text)
        if self.solution is not None:
            self.plan_stale = True
            if self.currentIndex() == 1:
                self._draw_plan()

    def _draw_plan(self) -> None:
        self.plan_stale = False
        plots_plan.draw_plan(self.figure, self.solution, self.selected, self.lang)
        self.canvas.draw_idle()

    def _tab_changed(self, index: int) -> None:
        if index == 1 and self.plan_stale and self.solution is not None:
            self._draw_plan()

    def select_point(self, point: str) -> None:
        self.selected = point
        for row in range(self.model.rowCount()):
            if self.model.index(row, 0).data() == point:
                self.table.selectRow(row)
                break
        if self.solution is not None and self.currentIndex() == 1:
            self._draw_plan()
        elif self.solution is not None:
            self.plan_stale = True

    def _row_clicked(self, index) -> None:
        point = self.model.index(index.row(), 0).data()
        if point:
            self.point_picked.emit(None, str(point))

    def _picked(self, event) -> None:
        names = getattr(event.artist, "point_names", None)
        if names and len(event.ind):
            self.point_picked.emit(None, names[event.ind[0]])
