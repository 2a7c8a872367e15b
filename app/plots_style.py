"""What every plot of a solution shares: colours, the plate's size, the figure's axes kept from
one drawing to the next, the pickable scatters of points and their ring, titles that fit.

``app.plots`` (the orientation's plots) and ``app.plots_plan`` (the plan view) draw with these;
like them, nothing here touches pyplot.
"""

from __future__ import annotations

import math
import textwrap

import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import AutoLocator, ScalarFormatter

from core.base.messages import render, text
from core.base.vocab import PLATE_MM, STATIONS, plate_mm

PLATE_X, PLATE_Z = PLATE_MM[0] / 2, PLATE_MM[1] / 2  # half sizes of the default plate, mm
CC_ARCSEC = 0.324  # one centesimal second in arc-seconds (gon: σ in cc)
MU = 1000.0  # µm per mm

COLOR_USED = "#1f5fa8"
COLOR_OUTLIER = "#d62728"
COLOR_EXCLUDED = "#9a9a9a"
COLOR_SELECTED = "#ff9900"

def is_plate(plate: str) -> bool:
    """Whether ``plate`` names a plate size in cm ("13x18", "18×24")."""
    return plate_mm(plate) is not None


def plate_half(plate: str | None) -> tuple[float, float]:
    """Half sizes (x, z) in mm of a plate named like "18x24" (cm; the longer side along x);
    13×18 for a name that is no plate size."""
    size = plate_mm(plate)
    return (size[0] / 2, size[1] / 2) if size is not None else (PLATE_X, PLATE_Z)


def _sample_note(r, lang) -> str:
    """'' or a second title line saying the plot shows a sample of the image's points, and how
    many of its outliers are not drawn."""
    total = getattr(r, "sample_of", None)
    if not total:
        return ""
    hidden = getattr(r, "outliers_hidden", 0)
    if hidden:
        return "\n" + text("plot.sample_outliers", lang, shown=len(r.points),
                           total=total, hidden=hidden)
    return "\n" + text("plot.sample", lang, shown=len(r.points), total=total)


def _fit(fig, text: str, fontsize: float, share: float = 1.0) -> str:
    """``text`` wrapped to lines that fit 1/``share`` of the figure's width (a narrow window
    would otherwise cut a title at both ends); each line of the text is wrapped by itself."""
    chars = max(12, int(fig.get_figwidth() * 72 / share / (fontsize * 0.7)))
    return "\n".join(textwrap.fill(line, chars) for line in text.split("\n"))


def _stations(solution) -> list[str]:
    return [s for s in STATIONS if s in solution.images]


def _nice(value: float) -> float:
    """1, 2 or 5 × 10^k nearest below ``value`` (a factor or a bar length people can read)."""
    if not (value > 0 and math.isfinite(value)):
        return 1.0
    exp = math.floor(math.log10(value))
    base = value / 10 ** exp
    step = 5 if base >= 5 else 2 if base >= 2 else 1
    return step * 10.0 ** exp


def _fmt_factor(factor: float) -> str:
    return f"{factor:.0f}" if factor >= 1 else f"{factor:g}"


def _failed(ax, result, lang="en") -> None:
    """The image's message in place of the data, so a failure is read, not hidden."""
    text = "\n".join(textwrap.wrap(render(result.message, lang) or "failed", 42)) or "?"
    ax.text(0.5, 0.5, text, ha="center", va="center", transform=ax.transAxes,
            color=COLOR_OUTLIER, fontsize=10, wrap=True)
    ax.set_xticks([])
    ax.set_yticks([])


def _axes(fig: Figure, kind: str, nrows: int, ncols: int, **kw) -> list:
    """The figure's axes for plot ``kind``: when the same plot is drawn again (every edit in the
    window) the axes it has, emptied; otherwise new ones. New axes and their ticks are half the
    time of a redraw, and the drawing code below is the same either way."""
    key = (kind, nrows, ncols)
    if getattr(fig, "_phototheo_axes", None) == key and len(fig.axes) == nrows * ncols:
        for ax in fig.axes:
            _empty(ax)
        return list(fig.axes)
    fig.clear()
    axes = list(fig.subplots(nrows, ncols, squeeze=False, **kw).ravel())
    fig._phototheo_axes = key  # type: ignore[attr-defined]  # our mark on a matplotlib Figure
    return axes


def _empty(ax) -> None:
    for artist in (*ax.collections, *ax.patches, *ax.texts, *ax.lines, *ax.images):
        artist.remove()
    if ax.get_legend() is not None:
        ax.get_legend().remove()
    for axis in (ax.xaxis, ax.yaxis):  # a failed image left them without ticks
        axis.set_major_locator(AutoLocator())
        axis.set_major_formatter(ScalarFormatter())
    ax.set_axis_on()
    ax.set_xlabel("")  # a failed image sets none; the last solution's must not stay
    ax.set_ylabel("")
    ax.relim()
    ax.set_autoscale_on(True)
    ax.set_aspect("auto")


def _message(fig, text: str):
    fig.clear()
    fig._phototheo_axes = None
    ax = fig.add_subplot(1, 1, 1)
    ax.text(0.5, 0.5, text, ha="center", va="center", transform=ax.transAxes, color="#555555")
    ax.set_axis_off()
    return [ax]


def _kinds(points, component: str | None = None) -> np.ndarray:
    """'used', 'outlier' or 'excluded' per row of a points table; with ``component`` ("x" or
    "z") a point is an outlier only where that component's |w| is flagged."""
    used = points.used.astype(bool)
    out = points.outlier.astype(bool)
    if component is not None:
        from core.photo.stats import OUTLIER_W

        w = np.nan_to_num(np.abs(getattr(points, f"w_{component}").astype(float)), nan=0.0)
        out = out & (w > OUTLIER_W)
    return np.where(~used, "excluded", np.where(out, "outlier", "used"))


_STYLE = {
    "used": dict(s=22, c=COLOR_USED, zorder=3),
    "outlier": dict(s=60, c=COLOR_OUTLIER, zorder=4),
    "excluded": dict(s=26, facecolors="none", edgecolors=COLOR_EXCLUDED, linewidths=1.2, zorder=2),
}


def _scatter_points(ax, x, y, names, station, kinds, marker="o", label_prefix=None, lang="en"):
    """One pickable scatter per kind, each carrying its own ``point_names``; returns them."""
    artists = []
    for kind in ("used", "outlier", "excluded"):
        sel = kinds == kind
        ok = sel & np.isfinite(x) & np.isfinite(y)
        if not ok.any():
            continue
        label = text(f"plot.kind.{kind}", lang)
        label = label if label_prefix is None else f"{label_prefix} ({label})"
        sc = ax.scatter(x[ok], y[ok], marker=marker, picker=5, label=label, **_STYLE[kind])
        sc.point_names = [str(n) for n in np.asarray(names)[ok]]
        sc.station = station
        artists.append(sc)
    return artists


def _ring(ax, x, y, names, station, selected) -> None:
    if not selected or selected[0] != station:
        return
    hit = [i for i, n in enumerate(names) if str(n) == str(selected[1])]
    if hit and math.isfinite(x[hit[0]]) and math.isfinite(y[hit[0]]):
        ax.scatter([x[hit[0]]], [y[hit[0]]], s=240, facecolors="none",
                   edgecolors=COLOR_SELECTED, linewidths=2.2, zorder=5)


# A fixed title height: matplotlib's automatic one measures every tick label at each draw, a
# quarter of a redraw's time, to avoid a top axis these plots never have.
TITLE_Y = 1.01
LABEL_ALL = 30  # points per image that are all named on the plate
LABEL_CHARS = 20  # a name longer than this is cut with "…" on a plot (the tables show it all)
