"""The results' tables of a solution as the window shows them, made where it is cheap: the
points of both images joined in numpy (on the solve's worker, ``prepare``) and the columns fitted
from a sample of rows."""

from __future__ import annotations

import numpy as np
from PySide6.QtWidgets import QTableView

from core.base.table import Table
from core.base.vocab import STATIONS

#: the columns of the points' table (key, header, decimals or None for text)
POINT_COLUMNS = [("station", "Image", None), ("point", "Point", None), ("used", "Used", None),
                 ("x0", "x°", 4), ("z0", "z°", 4), ("v_x_um", "v_x µm", 1), ("v_z_um", "v_z µm", 1),
                 ("w_x", "w_x", 2), ("w_z", "w_z", 2), ("outlier", "Outlier", None)]

FAILED_KEYS = ("x0", "z0", "v_x", "v_z", "r_x", "r_z", "w_x", "w_z")


_LAST: list = [None, None]  # the solution whose points_frame was made last, and that frame


def points_frame(solution) -> Table:
    """Both images' points in one table for the results, its columns joined in numpy (the
    Table copies and joins of a 100 000-point book took 0.3-0.6 s of the GUI thread); the
    last one is kept, so that the solve's worker makes it (``prepare``)."""
    if _LAST[0] is not solution:
        _LAST[:] = [solution, _points_frame(solution)]
    return _LAST[1]


def prepare(solution) -> None:
    """On the solve's worker: what showing the solution needs that takes long for a big book
    (the results' table, the plots' sample), made and kept for the GUI thread."""
    from app.plots_sample import plot_sample

    points_frame(solution)
    plot_sample(solution)


def _points_frame(solution) -> Table:
    parts = []
    for st in STATIONS:
        r = solution.images.get(st)
        if r is None or not len(r.points):
            continue
        n = len(r.points)
        part = {"station": np.full(n, st, dtype=object)}
        part.update(r.points.arrays())
        if not r.success:  # a failed state's numbers are no residuals of anything
            part.update((k, np.full(n, np.nan)) for k in FAILED_KEYS)
            part["outlier"] = np.zeros(n, bool)
        part["v_x_um"] = np.asarray(part["v_x"], dtype=float) * 1000
        part["v_z_um"] = np.asarray(part["v_z"], dtype=float) * 1000
        parts.append(part)
    if not parts:
        return Table(columns=[c[0] for c in POINT_COLUMNS])
    keys = [k for k in parts[0] if all(k in p for p in parts)]
    return Table({k: np.concatenate([p[k] for p in parts]) for k in keys})


def fit_columns(view: QTableView, sample: int = 30) -> None:
    """Each column as wide as its header and its widest text among ``sample`` rows spread over
    the table: Qt's resizeColumnsToContents asked 24 000 cells of a 100 000-point book (2 s)."""
    model = view.model()
    n = model.rowCount()
    rows = sorted({round(i * (n - 1) / max(1, sample - 1)) for i in range(min(n, sample))})
    metrics = view.fontMetrics()
    header = view.horizontalHeader()
    pad = 2 * view.style().pixelMetric(view.style().PixelMetric.PM_FocusFrameHMargin, None,
                                         view) + 8
    for c in range(model.columnCount()):
        texts = (str(model.data(model.index(r, c)) or "") for r in rows)
        widest = max((metrics.horizontalAdvance(t) for t in texts), default=0)
        view.setColumnWidth(c, max(header.sectionSizeHint(c), widest + pad))
