"""The results' tables of a solution as the window shows them, made where it is cheap: the
points of both images joined in numpy and the parallaxes, as the ``Rows`` their models read (on
the solve's worker, ``prepare``), and the columns fitted from a sample of rows."""

from __future__ import annotations

import numpy as np
from PySide6.QtWidgets import QTableView

from app.gui.columns_model import Rows
from core.base.vocab import STATIONS
from core.photo.stats import OUTLIER_W

#: the columns of the points' table (key, header, decimals or None for text)
POINT_COLUMNS = [("station", "Image", None), ("point", "Point", None), ("used", "Used", None),
                 ("x0", "x°", 4), ("z0", "z°", 4), ("v_x_um", "v_x µm", 1), ("v_z_um", "v_z µm", 1),
                 ("w_x", "w_x", 2), ("w_z", "w_z", 2), ("outlier", "Outlier", None)]
PARALLAX_COLUMNS = [("point", "Point", None), ("p", "p", 4), ("p0", "p°", 4),
                    ("v_p_um", "v_p µm", 1), ("used", "Used", None)]
#: the cells an outlier in one component tints (not the other component's)
COMPONENTS = {"v_x_um": "x", "w_x": "x", "v_z_um": "z", "w_z": "z"}

_LAST: list = [None, None, None]  # the solution last shown, its points' and parallaxes' rows


def points_rows(solution) -> Rows:
    """Both images' points in one table for the results, joined in numpy from each image's
    ``ImagePoints``; the last solution's are kept, so that the solve's worker makes them
    (``prepare``) and the GUI thread only shows them."""
    _made(solution)
    return _LAST[1]


def parallax_rows(solution) -> Rows:
    """The parallaxes as the results show them (none of p°, v_p for a failed solution)."""
    _made(solution)
    return _LAST[2]


def prepare(solution) -> None:
    """On the solve's worker: what showing the solution needs that takes long for a big book
    (the results' tables, the plots' sample), made and kept for the GUI thread."""
    from app.plots_sample import plot_sample

    _made(solution)
    plot_sample(solution)


def _made(solution) -> None:
    if _LAST[0] is not solution:
        _LAST[:] = [solution, _points_rows(solution), _parallax_rows(solution)]


def _points_rows(solution) -> Rows:
    parts = []
    for st in STATIONS:
        r = solution.images.get(st)
        if r is None or not len(r.points):
            continue
        p, n = r.points, len(r.points)
        nan = np.full(n, np.nan)
        ok = r.success  # a failed state's numbers are no residuals of anything
        parts.append({"station": np.full(n, st), "point": p.point,
                      "used": p.used, "x0": p.x0 if ok else nan, "z0": p.z0 if ok else nan,
                      "v_x_um": p.v_x * 1000 if ok else nan,
                      "v_z_um": p.v_z * 1000 if ok else nan,
                      "w_x": p.w_x if ok else nan, "w_z": p.w_z if ok else nan,
                      "outlier": p.outlier if ok else np.zeros(n, bool)})
    if not parts:
        return Rows.empty([c[0] for c in POINT_COLUMNS])
    cols = {k: np.concatenate([part[k] for part in parts]) for k in parts[0]}
    outlier = cols["outlier"].astype(bool)
    # Per component: an outlier in x tints v_x and w_x, not the z cells of the same row.
    flagged = {c: outlier & (np.nan_to_num(np.abs(cols[f"w_{c}"]), nan=0.0) > OUTLIER_W)
               for c in ("x", "z")}
    return Rows(cols, outlier, ~cols["used"].astype(bool), flagged, COMPONENTS)


def _parallax_rows(solution) -> Rows:
    par = solution.parallax
    n = len(par)
    ok = solution.success
    cols = {"point": par.point, "p": par.p, "p0": par.p0 if ok else np.full(n, np.nan),
            "v_p_um": par.v_p * 1000 if ok else np.full(n, np.nan), "used": par.used}
    return Rows(cols, np.zeros(n, bool), ~par.used.astype(bool))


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
