"""Results of a solution: angles with σ per image, the per-point and the parallax tables."""

from __future__ import annotations

import html
import math

import numpy as np
from PySide6.QtCore import QSignalBlocker, Qt, Signal
from PySide6.QtGui import QKeySequence
from PySide6.QtWidgets import (
    QAbstractItemView,
    QApplication,
    QHBoxLayout,
    QLabel,
    QMenu,
    QSplitter,
    QTableView,
    QVBoxLayout,
    QWidget,
)

from app.gui.columns_model import ROOT, ColumnsModel
from app.gui.headers import keep_headers_fitted
from app.gui.orientation.results_frames import (
    PARALLAX_COLUMNS,
    POINT_COLUMNS,
    fit_columns,
    parallax_rows,
    points_rows,
)
from app.i18n import current_language
from core.base.angles import format_angle
from core.base.messages import msg, render
from core.base.vocab import STATIONS, AngleUnit, Frame, Station

OUTLIERS_LISTED = 20  # names of outliers in an image's summary; the table lists them all
CC_ARCSEC = 0.324  # one centesimal second (1 gon = 10 000 cc) in arc-seconds


def sigma_text(arcsec: float, unit: str) -> str:
    """A σ of an angle in the unit's own sub-unit: cc with gon, arc-seconds otherwise."""
    if arcsec is None or not math.isfinite(arcsec):
        return "—"
    if unit == AngleUnit.GON:
        return f"± {arcsec / CC_ARCSEC:.1f} cc"
    return f"± {arcsec:.1f}″"
class ResultsTable(QTableView):
    """A read-only results table: Ctrl+C and the right-click menu copy the selected rows whole,
    as tab-separated text in the order shown; the points table can also (un)use a point."""

    use_requested = Signal(list, bool)  # [(station, point)], use or not

    def keyPressEvent(self, event):  # noqa: N802 - Qt's name
        if event.matches(QKeySequence.StandardKey.Copy):
            self.copy_rows()
            return
        super().keyPressEvent(event)

    def contextMenuEvent(self, event):  # noqa: N802 - Qt's name
        self.context_menu().exec(event.globalPos())

    def context_menu(self) -> QMenu:
        menu = QMenu(self)
        menu.addAction(self.tr("Copy"), self.copy_rows).setEnabled(bool(self.selected_rows()))
        model = self.model()
        # the points table: the rows name their image
        if isinstance(model, ColumnsModel) and "station" in model.rows.columns:
            points = [(str(model.value(r, "station")), str(model.value(r, "point")))
                      for r in self.selected_source_rows()]
            menu.addSeparator()
            menu.addAction(self.tr("Use"), lambda: self.use_requested.emit(points, True))
            menu.addAction(self.tr("Do not use"), lambda: self.use_requested.emit(points, False))
        return menu

    def selected_rows(self) -> list[int]:
        return sorted({i.row() for i in self.selectionModel().selectedIndexes()})

    def selected_source_rows(self) -> list[int]:
        """The selected rows as rows of the model's ``Rows`` (the table may be sorted)."""
        model = self.model()
        assert isinstance(model, ColumnsModel)  # a results table shows one
        return [model.source_row(r) for r in self.selected_rows()]

    def copy_rows(self) -> None:
        model = self.model()
        lines = ["\t".join(str(model.data(model.index(r, c)) or "")
                           for c in range(model.columnCount()))
                 for r in self.selected_rows()]
        if lines:
            QApplication.clipboard().setText("\n".join(lines))


def results_table(model: ColumnsModel) -> ResultsTable:
    """A read-only table of ``model``, sorted by a click on a header (``ColumnsModel.sort``)."""
    view = ResultsTable()
    view.setModel(model)
    keep_headers_fitted(view)
    view.horizontalHeader().setSortIndicator(-1, Qt.SortOrder.AscendingOrder)
    view.setSortingEnabled(True)
    view.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
    view.setSelectionMode(QAbstractItemView.SelectionMode.ExtendedSelection)
    view.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
    view.verticalHeader().setVisible(False)
    view.verticalHeader().setDefaultSectionSize(20)
    view.horizontalHeader().setStretchLastSection(True)
    view.horizontalHeader().setResizeContentsPrecision(200)  # sample rows, not all 20 000
    return view


class ResultsView(QWidget):
    """Summary of both images above, the point table and the parallax table below."""

    point_selected = Signal(object, str)  # station, point

    def __init__(self, parent=None):
        super().__init__(parent)
        self.unit = "dms"
        self.solution = None
        self._sized = False
        self.summary = {st: QLabel() for st in STATIONS}
        top = QHBoxLayout()
        for label in self.summary.values():
            label.setTextFormat(Qt.TextFormat.RichText)
            label.setAlignment(Qt.AlignmentFlag.AlignTop | Qt.AlignmentFlag.AlignLeft)
            label.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
            label.setWordWrap(True)
            top.addWidget(label, 1)
        self.skipped = QLabel()
        self.skipped.setWordWrap(True)
        self.skipped.setStyleSheet("color: #a00000")
        self.points_model = ColumnsModel(POINT_COLUMNS, self)
        self.points_view = results_table(self.points_model)
        self.parallax_model = ColumnsModel(PARALLAX_COLUMNS, self)
        self.parallax_view = results_table(self.parallax_model)
        split = QSplitter(Qt.Orientation.Horizontal)
        split.addWidget(self.points_view)
        split.addWidget(self.parallax_view)
        split.setSizes([720, 250])
        layout = QVBoxLayout(self)
        layout.setContentsMargins(2, 2, 2, 2)
        layout.addLayout(top)
        layout.addWidget(self.skipped)
        layout.addWidget(split, 1)
        self.points_view.selectionModel().selectionChanged.connect(self._row_selected)
        self.retranslate()

    def retranslate(self) -> None:
        um = self.tr("µm")
        self.points_model.set_headers({"station": self.tr("Image"), "point": self.tr("Point"),
                                       "used": self.tr("Used"), "outlier": self.tr("Outlier"),
                                       "v_x_um": f"v_x {um}", "v_z_um": f"v_z {um}"})
        self.parallax_model.set_headers({"point": self.tr("Point"), "used": self.tr("Used"),
                                         "v_p_um": f"v_p {um}"})
        if self.solution is not None:
            self._texts()

    def set_solution(self, solution, unit: str) -> None:
        same = solution is self.solution and unit == self.unit
        self.solution, self.unit = solution, unit
        self._texts()
        if same:
            return  # a change of language: the tables' numbers are what they were
        self.points_model.set_rows(points_rows(solution))
        self.parallax_model.set_rows(parallax_rows(solution))
        if not self._sized:  # once: measuring every cell on each edit cost ~100 ms
            for view in (self.points_view, self.parallax_view):
                fit_columns(view)
            self._sized = self.points_model.rowCount() > 0

    def _texts(self) -> None:
        """The summaries and the skipped rows, in the language of the moment."""
        solution = self.solution
        if solution is None:
            return
        for st in STATIONS:
            self.summary[st].setText(self._summary_html(st, solution.images.get(st)))
        skipped = [p for p in solution.skipped if p.row >= 0]
        if skipped:
            rows = sorted({(p.station, p.row + 1) for p in skipped})
            listed = ", ".join(f"{s}{r}" for s, r in rows[:20]) + (" …" if len(rows) > 20 else "")
            self.skipped.setText(self.tr("Rows skipped (invalid cells): %1").replace("%1", listed))
        else:
            other = [p.render(current_language()) for p in solution.skipped]
            self.skipped.setText("; ".join(other))

    def _summary_html(self, st, r) -> str:
        name = self.tr("Left image") if st == Station.L else self.tr("Right image")
        if r is None:
            none = self.tr("no points")
            return f"<b>{name}</b>: {none}"
        if not r.success:
            return (f"<b>{name}</b>: <span style='color:#b00000'>"
                    f"{html.escape(render(r.message, current_language()) or str(r.status))}"
                    "</span>")

        def angle(sym, value, key):
            s = r.sigma_arcsec.get(key)
            sig = self.tr("fixed") if s is None else sigma_text(s, self.unit)
            return (f"<tr><td>{sym}</td><td align=right><b>{format_angle(value, self.unit)}</b>"
                    f"</td><td>{sig}</td></tr>")

        chi = r.chi2
        if chi is None:
            verdict = self.tr("no redundancy")
        else:
            text = {"accepted": self.tr("accepted"), "sigma0 too small": self.tr("σ0 too small"),
                    "sigma0 too large": self.tr("σ0 too large")}.get(chi.verdict, chi.verdict)
            color = "#006000" if chi.passed else "#b00000"
            verdict = f"<span style='color:{color}'>{text}</span>"
        names = r.outliers  # a big book's thousands of names: a label too long to lay out
        outliers = ", ".join(names[:OUTLIERS_LISTED]) + (
            f" … (+{len(names) - OUTLIERS_LISTED})" if len(names) > OUTLIERS_LISTED else "") \
            if names else "—"
        head = render(msg("solve.converged", n=r.iterations), current_language())
        dof, test, out = self.tr("dof"), self.tr("global χ² test"), self.tr("Outliers")
        alpha = "α" if r.frame != Frame.BASE else self.tr("α from the base normal")
        return (f"<b>{name}</b> ({head})"
                f"<table cellspacing=2>{angle(alpha, r.alpha_deg, 'alpha')}"
                f"{angle('ω', r.omega_deg, 'omega')}{angle('κ', r.kappa_deg, 'kappa')}</table>"
                f"σ0 = {r.sigma0_mm * 1000:.1f} {self.tr('µm')}, {dof} = {r.dof}; "
                f"{test}: {verdict}<br>{out}: {outliers}")

    def select_point(self, station, point) -> None:
        """Highlight the row of (station, point) without echoing a selection signal back."""
        model = self.points_model
        values = model.rows.columns
        if not len(values["point"]):
            return
        # compared in numpy: a Python loop over 1 000 000 rows at every row selected
        hit = values["point"] == point
        if station:
            hit &= values["station"] == station
        first = np.flatnonzero(hit)
        if not len(first):
            return
        idx = model.index(model.view_row(int(first[0])), 0)
        if self.points_view.selectionModel().isRowSelected(idx.row(), ROOT):
            return  # already among the selected rows: keep a multi-row selection as it is
        with QSignalBlocker(self.points_view), \
                QSignalBlocker(self.points_view.selectionModel()):
            self.points_view.selectRow(idx.row())
            self.points_view.scrollTo(idx)

    def _row_selected(self, *_):
        rows = self.points_view.selectionModel().selectedRows()
        if not rows:
            return
        model = self.points_model
        src = model.source_row(rows[0].row())
        self.point_selected.emit(model.value(src, "station"), str(model.value(src, "point")))
