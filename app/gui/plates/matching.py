"""Finding points on the other plate in the window (§13): "Find on the other plate" for the
selected row, "Find all on the other plate" in a worker thread with a progress bar, the epipolar
line of the selected point drawn on the other plate (the Plates stage shows both side by side).

Each find is one undo step that fills the u, v of the matched points (a new row where the other
table has none). A point found so is drawn with the "matched" marker until a person moves it or
accepts the matches (Solution → Accept matched points); a point already measured on the other
plate is replaced only after asking. The matching itself is ``core.run.match_book``.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from PySide6.QtCore import QCoreApplication, QThread, Signal
from PySide6.QtGui import QAction, QPainterPath, QPen
from PySide6.QtWidgets import QGraphicsPathItem, QMessageBox, QProgressDialog

from app.gui.plates.plate_items import COLOURS
from app.gui.plates.stage import px, scan_path
from app.model import InsertRows, SetCells
from core.base.messages import render
from core.base.vocab import is_blank, other
from core.book.fieldbook import empty_table

if TYPE_CHECKING:
    from core.run.match_book import Epipolar

translate = QCoreApplication.translate


def _other(st: str) -> str:
    return other(st)


class MatchWorker(QThread):
    """Reads both scans and matches ``points`` (None: every pending point) off the GUI thread."""

    progress = Signal(int, int)
    done = Signal(object)  # list of core.run.match_book.Match
    failed = Signal(str)

    def __init__(self, fb, scans: dict[str, str | None], points: set[str] | None, parent=None):
        super().__init__(parent)
        self.fb, self.scans, self.points = fb, scans, points

    def run(self) -> None:
        from app.cli_match import load_grey
        from app.scan.reader import ScanError
        from core.base.errors import PhotoTheoError
        from core.base.messages import msg
        from core.run.match_book import MatchError, match_book

        try:
            images = {}
            for st, path in self.scans.items():
                if path is None:
                    raise MatchError(msg("match.no_scan", station=st))
                images[st] = load_grey(Path(path))
            matches = match_book(self.fb, images, only=self.points,
                                 progress=lambda i, n: self.progress.emit(i, n))
        except (PhotoTheoError, ScanError, OSError, ValueError) as exc:
            self.failed.emit(str(exc))
            return
        self.done.emit(matches)


class Matching:
    """The window's matching: actions in the Solution menu, the matched markers, the line."""

    def __init__(self, window):
        self.window = window
        self.matched: dict[tuple[str, str], tuple[str, str]] = {}  # (plate, point) → u, v text
        self.worker: MatchWorker | None = None
        self.dialog: QProgressDialog | None = None
        self.lines: dict[str, QGraphicsPathItem] = {}
        self._epipolar: tuple[object, Epipolar] | None = None  # (solution, its lines)
        menu = window.menus["solve"]
        menu.addSeparator()
        self.actions: dict[str, QAction] = {}
        for key, slot, keys in (("find_other", self.find_selected, "Ctrl+M"),
                                ("find_all", self.find_all, "Ctrl+Shift+M"),
                                ("accept_matched", self.accept, None)):
            action = QAction(window)
            action.setObjectName(key)
            if keys:
                action.setShortcut(keys)
            action.triggered.connect(lambda checked=False, s=slot: s(checked))
            menu.addAction(action)
            self.actions[key] = action
        for st in ("L", "R"):
            window.table_views[st].selectionModel().currentRowChanged.connect(
                lambda cur, _prev, s=st: self.draw_line(s, cur.row()))
        self.retranslate()

    def retranslate(self) -> None:
        texts = {"find_other": translate("Matching", "Find on the other &plate"),
                 "find_all": translate("Matching", "Find &all on the other plate"),
                 "accept_matched": translate("Matching", "Accept matched points")}
        for key, text in texts.items():
            self.actions[key].setText(text)

    # -- finding ---------------------------------------------------------------------------

    def _lang(self) -> str:
        return getattr(self.window, "language", "en")

    def _note(self, st: str, text: str) -> None:
        self.window.plates.panels[st].note(text)

    def find_selected(self, _checked: bool = False) -> None:
        """The selected row's point, from the plate it is measured on to the other."""
        w = self.window
        st = w.gestures.last_station if getattr(w, "gestures", None) else "L"
        view = w.table_views[st]
        row = view.currentIndex().row()
        table = w.document.fieldbook.stations.get(st)
        if table is None or not 0 <= row < len(table):
            self._note(st, translate("Matching", "Select the row of a point measured on this "
                                     "plate first."))
            return
        name = str(table.get(row, "point")).strip()
        fb = w.document.fieldbook.copy()
        other = fb.stations.get(_other(st))
        if other is not None and name in [str(p).strip() for p in other.cells("point")]:
            j = [str(p).strip() for p in other.cells("point")].index(name)
            typed = [c for c in ("x", "z", "u", "v") if not is_blank(other.get(j, c))]
            if typed:
                buttons = QMessageBox.StandardButton
                box = QMessageBox(QMessageBox.Icon.Question, translate("Matching", "Replace?"),
                                  translate("Matching", "Point %1 is already measured on plate "
                                            "%2. Replace it by the match?").replace(
                                      "%1", name).replace("%2", _other(st)),
                                  buttons.Yes | buttons.No, w)
                if box.exec() != buttons.Yes:
                    return
                # matched as if not measured there (the document changes only on push): a row
                # with λ, β stays, unmeasured; one without goes, or it would be an empty row
                if all(is_blank(other.get(j, c)) for c in ("lam", "beta")):
                    other.remove(j, 1)
                else:
                    for c in typed:
                        other.set(j, c, "")
        self._start(fb, {name})

    def find_all(self, _checked: bool = False) -> None:
        self._start(self.window.document.fieldbook.copy(), None)

    def _start(self, fb, points: set[str] | None) -> None:
        if self.worker is not None and self.worker.isRunning():
            return
        doc = self.window.document
        scans = {st: scan_path(doc, st) for st in ("L", "R")}
        self.worker = MatchWorker(fb, scans, points, self.window)
        self.dialog = QProgressDialog(translate("Matching", "Matching…"),
                                      translate("Matching", "Hide"), 0, 0, self.window)
        self.dialog.setMinimumDuration(300)
        self.worker.progress.connect(self._progress)
        self.worker.done.connect(self._apply)
        self.worker.failed.connect(self._failed)
        self.worker.finished.connect(self._finished)
        self.worker.start()

    def _progress(self, i: int, n: int) -> None:
        if self.dialog is not None:
            self.dialog.setMaximum(n)
            self.dialog.setValue(i)

    def _finished(self) -> None:
        if self.dialog is not None:
            self.dialog.reset()
            self.dialog = None

    def wait(self, ms: int = 60000) -> None:
        """Until the worker is done and its result applied (tests, screenshots)."""
        if self.worker is not None:
            self.worker.wait(ms)
            QCoreApplication.processEvents()
            QCoreApplication.processEvents()

    def _failed(self, text: str) -> None:
        self.window.status.setText(text)

    def _apply(self, matches) -> None:
        """The matched points' u, v into the other tables: one undo step."""
        from core.run.match_book import MATCHED

        w = self.window
        fb = w.document.fieldbook
        commands: list[SetCells | InsertRows] = []
        found = []
        new_rows: dict[str, list] = {}
        for m in matches:
            if m.status != MATCHED:
                continue
            table = fb.stations.get(m.dst)
            if table is None or "u" not in table:
                continue
            u, v = px(m.u), px(m.v)
            names = [str(p).strip() for p in table.cells("point")]
            if m.point in names:
                i = names.index(m.point)
                changes = [(i, "u", table.get(i, "u"), u), (i, "v", table.get(i, "v"), v)]
                changes += [(i, c, table.get(i, c), "") for c in ("x", "z")
                            if not is_blank(table.get(i, c))]
                commands.append(SetCells(m.dst, changes))
            else:
                new_rows.setdefault(m.dst, []).append((m.point, u, v))
            found.append((m.dst, m.point, u, v))
        for st, rows in new_rows.items():
            t = empty_table(len(rows))
            t.set_column("point", [r[0] for r in rows])
            t.set_column("u", [r[1] for r in rows])
            t.set_column("v", [r[2] for r in rows])
            n = len(fb.stations[st])
            commands.append(InsertRows(st, n, len(rows), t))
        said = [render(m.message, self._lang()) for m in matches if m.status != MATCHED]
        text = translate("Matching", "%1 of %2 points found on the other plate.").replace(
            "%1", str(len(found))).replace("%2", str(len(matches)))
        w.status.setText(" ".join([text, *said]))
        if not commands:
            return
        n = len(found)
        w.push_group(lambda: translate("Matching", "%1 point(s) found on the other plate")
                     .replace("%1", str(n)), commands)
        for st, name, u, v in found:
            self.matched[(st, name)] = (u, v)
        w.plates.refresh()

    def accept(self, _checked: bool = False) -> None:
        """The matched points become measured ones (their markers as any other)."""
        self.matched.clear()
        self.window.plates.refresh()

    def mark_kinds(self, st: str, marks: list) -> list:
        """``marks`` of plate ``st`` with those still as matched drawn as "matched"."""
        from dataclasses import replace

        out = []
        for m in marks:
            kept = self.matched.get((st, m.name))
            if m.kind == "point" and kept is not None and _same(kept, m.u, m.v):
                m = replace(m, kind="matched")
            out.append(m)
        return out

    # -- the epipolar line and the side-by-side view ----------------------------------------

    def draw_line(self, st: str, row: int) -> None:
        """The epipolar line of the selected row's point on the other plate (or none)."""
        other = _other(st)
        panel = self.window.plates.panels[other]
        old = self.lines.pop(other, None)
        if old is not None and old.scene() is not None:
            old.scene().removeItem(old)
        sol = self.window.solution
        table = self.window.document.fieldbook.stations.get(st)
        if sol is None or table is None or not 0 <= row < len(table) or "u" not in table:
            return
        u, v = _number(table.get(row, "u")), _number(table.get(row, "v"))
        if not (math.isfinite(u) and math.isfinite(v)):
            return
        if panel.view.pyramid is None:  # no scan shown there: nothing to draw the line on
            return
        # here, not above: its import (scipy) took 1.3-8 s of the GUI thread at the first
        # row selected in a book with no scans
        from core.run.match_book import Epipolar

        if self._epipolar is None or self._epipolar[0] is not sol:  # once per solution
            self._epipolar = (sol, Epipolar(self.window.document.fieldbook, sol))
        verts = self._epipolar[1].line(st, u, v)
        if verts is None or len(verts) < 2:
            return
        path = QPainterPath()
        path.moveTo(float(verts[0, 0]), float(verts[0, 1]))
        for a, b in verts[1:: max(1, len(verts) // 400)]:
            path.lineTo(float(a), float(b))
        path.lineTo(float(verts[-1, 0]), float(verts[-1, 1]))
        item = QGraphicsPathItem(path)
        pen = QPen(COLOURS["matched"], 1.5)
        pen.setCosmetic(True)
        item.setPen(pen)
        item.setZValue(1.5)
        panel.view.scene().addItem(item)
        self.lines[other] = item


def _number(text) -> float:
    try:
        return float(str(text).strip().replace(",", "."))
    except ValueError:
        return math.nan


def _same(kept: tuple[str, str], u: float, v: float) -> bool:
    return bool(np.isclose(_number(kept[0]), u, atol=1e-6)
                and np.isclose(_number(kept[1]), v, atol=1e-6))


def install(window) -> Matching:
    return Matching(window)
