"""The plates in the window: a tab per station beside the plots ("Plate L", "Plate R"), kept in
step with the document and the latest solution.

The field book names a station's scan (``scan_S``, relative to the file; ``FieldBook.plates``);
a click on the scan stores u, v in the selected row (x, z of that row are cleared: a row gives
one pair or the other), a dragged marker moves its point, a click with a fiducial chosen
measures that mark; each is one undo step. Measured points, fiducials, the predictions of the
unmeasured points with their 1σ ellipses and the residual vectors come from the document and the
solution. Everything about plates in the core is optional here (``getattr``): without it the
tabs still show a scan opened by hand.
"""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
from PySide6.QtCore import QCoreApplication, QEvent, QObject, QTimer
from PySide6.QtWidgets import QGroupBox, QVBoxLayout

from app.gui.plates.plate_commands import SetFiducial, plate_of
from app.gui.plates.plate_panel import PlatePanel
from app.model import SetCells
from app.scan.overlay import Mark, Prediction, Residual
from core.book.cells import parse_number
from core.book.fieldbook import STATIONS

translate = QCoreApplication.translate


def _number(text) -> float:
    try:
        return parse_number(text)
    except ValueError:
        return math.nan


def px(value: float) -> str:
    """A pixel coordinate as the table keeps it: 0.01 px is well below any measurement."""
    return f"{value:.2f}"


def scan_path(document, station: str) -> str | None:
    """The station's scan from the field book, resolved against the file it came from."""
    setup = plate_of(document.fieldbook, station)
    scan = getattr(setup, "scan", None)
    if not scan:
        return None
    path = Path(scan)
    if not path.is_absolute():
        base = document.source or document.path
        path = (Path(base).resolve().parent if base else Path.cwd()) / path
    return str(path)


def table_marks(table) -> list[Mark]:
    if "u" not in table or "v" not in table:
        return []
    marks = []
    us, vs, points = table.cells("u"), table.cells("v"), table.cells("point")
    # only rows with both cells typed are parsed, and they are found in numpy: a big book
    # measured on no scan had its 2 × 1 000 000 empty cells looked at in Python at every edit
    typed = np.flatnonzero(typed_cells(us) & typed_cells(vs))
    for i in typed.tolist():
        u, v, point = _number(us[i]), _number(vs[i]), str(points[i]).strip()
        if point and math.isfinite(u) and math.isfinite(v):
            marks.append(Mark(point, u, v))
    return marks


_NONE = np.array(None, dtype=object)  # compared with each cell, as numpy does with a 0-d array


def typed_cells(cells: list) -> np.ndarray:
    """Which cells of a text column hold anything but "" or None (compared in numpy)."""
    if cells.count("") == len(cells):
        # a book measured on no scan: its empty cells are all the one empty string, which a
        # list counts by identity in 5 ms where numpy compared 500 000 of them in 40 ms
        return np.zeros(len(cells), bool)
    a = np.empty(len(cells), dtype=object)
    a[:] = cells
    return (a != "") & (a != _NONE)


def fiducial_marks(setup) -> list[Mark]:
    return [Mark(f.name, f.u_px, f.v_px, "fiducial")
            for f in getattr(setup, "fiducials", None) or [] if f.measured]


def solution_overlays(result) -> tuple[list[Prediction], list[Residual]]:
    """Predictions for the unmeasured points and residual vectors (px) for the measured ones,
    from a solved image whose plate has an interior orientation (else nothing)."""
    if result is None or result.points.u0 is None:
        return [], []
    c = result.points.arrays()
    n = len(c["point"])
    measured = c["measured"]
    predictions, residuals = [], []
    for i in range(n):
        name, u0, v0 = str(c["point"][i]), float(c["u0"][i]), float(c["v0"][i])
        if not (math.isfinite(u0) and math.isfinite(v0)):
            continue
        if not measured[i]:
            a, b, angle = (float(c[k][i]) if k in c else 0.0 for k in
                           ("ellipse_a_px", "ellipse_b_px", "ellipse_angle_deg"))
            predictions.append(Prediction.from_ellipse(name, u0, v0, a, b, angle))
        elif "u" in c and math.isfinite(float(c["u"][i])):
            u, v = float(c["u"][i]), float(c["v"][i])
            residuals.append(Residual(name, u, v, u0 - u, v0 - v))
    return predictions, residuals


def exaggeration_for(residuals: list[Residual], width: int, height: int) -> float:
    """1, 2, 5 × 10^k so that the longest vector is drawn at most 1/20 of the scan's diagonal."""
    longest = max((math.hypot(r.du, r.dv) for r in residuals), default=0.0)
    if not longest > 0:
        return 1.0
    want = math.hypot(width, height) / 20 / longest
    k = math.floor(math.log10(want))
    return max(m * 10 ** k for m in (1, 2, 5) if m * 10 ** k <= want)


class _OnShow(QObject):
    """``shown()`` each time ``widget`` is shown (the Plates stage brought to the front)."""

    def __init__(self, widget, shown):
        super().__init__(widget)
        self.shown = shown
        widget.installEventFilter(self)

    def eventFilter(self, watched, event):  # noqa: N802 - Qt's name
        if event.type() == QEvent.Type.Show:
            self.shown()
        return False


class PlateTabs:
    """Owns the two panels and connects them to the window (``install`` makes it)."""

    def __init__(self, window):
        self.window = window
        self.panels: dict[str, PlatePanel] = {}
        self.from_book: dict[str, str | None] = {}
        self.boxes: dict[str, QGroupBox] = {}
        for st in STATIONS:
            panel = PlatePanel(st)
            box = QGroupBox()  # both plates side by side, each titled with its station
            lay = QVBoxLayout(box)
            lay.setContentsMargins(2, 2, 2, 2)
            lay.addWidget(panel)
            window.plates_split.addWidget(box)
            self.boxes[st] = box
            panel.view.clicked.connect(lambda u, v, s=st: self.measure(s, u, v))
            panel.view.moved.connect(lambda name, u, v, s=st: self.move_point(s, name, u, v))
            panel.view.fiducial_moved.connect(
                lambda name, u, v, s=st: self.move_fiducial(s, name, u, v))
            panel.loaded.connect(lambda s=st: self._loaded(s))
            panel.next_button.clicked.connect(lambda _c=False, s=st: self._went_next(s))
            panel.find_button.clicked.connect(lambda _c=False, s=st: self.find_marks(s))
            window.table_views[st].selectionModel().currentRowChanged.connect(
                lambda cur, _prev, s=st: self.row_selected(s, cur.row()))
            self.panels[st] = panel
        # after the event that changed the document has finished: a marker being dragged or
        # the scene's mouse handling must not lose items under it
        self._pending = QTimer(window)
        self._pending.setSingleShot(True)
        self._pending.setInterval(0)
        self._pending.timeout.connect(self.refresh)
        # the marks are drawn while the stage is shown, else when it is next shown: a big
        # book's 0.13-0.23 s at each edit and solve was spent on plates nobody saw
        self._stale: set[str] = set()
        self._on_show = _OnShow(window.plates_split, self._refresh_stale)
        window.runner.solved.connect(lambda *_a: self._pending.start())
        window.undo_stack.indexChanged.connect(lambda _i: self._pending.start())
        self.retranslate()

    def retranslate(self) -> None:
        for st, panel in self.panels.items():
            panel.retranslate()
            self.boxes[st].setTitle(translate("Plates", "Plate %1").replace("%1", st))

    # -- document → view -------------------------------------------------------------------

    def refresh(self) -> None:
        doc = self.window.document
        for st, panel in self.panels.items():
            path, old = scan_path(doc, st), self.from_book.get(st)
            if path != old:
                self.from_book[st] = path
                if path is not None or panel.path == old:  # keep a scan opened by hand
                    panel.open(path)  # read at once, so that it is there when looked at
            self._stale.add(st)
        if self.window.plates_split.isVisible():
            self._refresh_stale()

    def _refresh_stale(self) -> None:
        for st in sorted(self._stale):
            self.refresh_overlays(st)

    def _loaded(self, st: str) -> None:
        self.refresh_overlays(st)
        panel, path = self.panels[st], self.from_book.get(st)
        if path is None or panel.path != path or panel.view.pyramid is None:
            return
        base = self.window.document.source or self.window.document.path
        folder = Path(base).resolve().parent if base else None
        if folder is not None and not Path(path).resolve().is_relative_to(folder):
            panel.note(translate("Plates", "The scan %1 lies outside the folder of the field "
                                 "book: keep them together, or the path breaks when they move.")
                       .replace("%1", path))

    def refresh_overlays(self, st: str) -> None:
        self._stale.discard(st)
        panel, fb = self.panels[st], self.window.document.fieldbook
        table = fb.stations.get(st)
        setup = plate_of(fb, st)
        marks = (table_marks(table) if table is not None else []) + fiducial_marks(setup)
        matching = getattr(self.window, "matching", None)  # §13: found, not yet accepted
        if matching is not None:
            marks = matching.mark_kinds(st, marks)
        panel.view.set_marks(marks)
        panel.set_fiducials([f.name for f in getattr(setup, "fiducials", None) or []])
        sol = self.window.solution
        result = sol.images.get(st) if sol is not None else None
        predictions, residuals = solution_overlays(result)
        panel.view.set_predictions(predictions)
        info = panel.view.info
        e = exaggeration_for(residuals, info.width, info.height) if info else 1.0
        panel.view.set_residuals(residuals, e)
        if self.window.selected and self.window.selected[0] == st:
            panel.view.select(self.window.selected[1])

    # -- view → document -------------------------------------------------------------------

    def _say(self, st: str, text: str) -> None:
        self.panels[st].note(text)

    def measure(self, st: str, u: float, v: float) -> None:
        panel = self.panels[st]
        fiducial = panel.fiducial_target()
        if fiducial is not None:
            self.move_fiducial(st, fiducial, u, v)
            return
        table = self.window.document.fieldbook.stations.get(st)
        if table is None or "u" not in table.columns:
            self._say(st, translate("Plates", "u %1, v %2 px (this field book keeps no pixel "
                                    "coordinates)").replace("%1", px(u)).replace("%2", px(v)))
            return
        row = self.window.table_views[st].currentIndex().row()
        if not 0 <= row < len(table):
            self._say(st, translate("Plates", "Select the row of the point in the table first."))
            return
        self._set_uv(st, row, u, v)

    def _set_uv(self, st: str, row: int, u: float, v: float) -> None:
        table = self.window.document.fieldbook.stations[st]
        changes = [(row, "u", table.get(row, "u"), px(u)),
                   (row, "v", table.get(row, "v"), px(v))]
        for col in ("x", "z"):  # a row gives x, z or u, v: the scan's pair replaces typed ones
            if str(table.get(row, col)).strip():
                changes.append((row, col, table.get(row, col), ""))
        self.window.push(SetCells(st, changes))

    def move_point(self, st: str, name: str, u: float, v: float) -> None:
        model = self.window.table_models[st]
        row = model.row_of_point(name)
        if row >= 0 and "u" in model.table.columns:
            self._set_uv(st, row, u, v)

    def move_fiducial(self, st: str, name: str, u: float, v: float) -> None:
        setup = plate_of(self.window.document.fieldbook, st)
        marks = list(getattr(setup, "fiducials", None) or [])
        index = next((i for i, f in enumerate(marks) if f.name == name), -1)
        if index < 0:
            return
        old = marks[index]
        self.window.push(SetFiducial(st, index, old, replace(old, u_px=u, v_px=v)))
        self.panels[st].next_fiducial()

    def find_marks(self, st: str):
        from app.gui.plates.find_marks import find_on_plate

        return find_on_plate(self, st)

    def row_selected(self, st: str, row: int) -> None:
        table = self.window.document.fieldbook.stations.get(st)
        if table is not None and 0 <= row < len(table):
            self.panels[st].view.select(str(table.get(row, "point")).strip())
            self.panels[st].selected = str(table.get(row, "point")).strip()

    def _went_next(self, st: str) -> None:
        name = self.panels[st].selected
        if name:
            self.window.select_point(st, name)

    # -- screenshots -----------------------------------------------------------------------

    def show_plate(self, st: str) -> bool:
        """Bring the station's plate to the front, loaded and fitted; False if it has none."""
        self.refresh()  # the scan of the book is opened if nothing has yet
        panel = self.panels[st]
        self.window.stages.show_stage("plates")
        panel.wait_loaded()
        self.refresh_overlays(st)
        panel.view.fit()
        return panel.view.pyramid is not None


def install(window) -> PlateTabs:
    return PlateTabs(window)
