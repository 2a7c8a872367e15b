"""Plots of a solution, drawn on a given matplotlib ``Figure``.

The window, the report and the tests share these functions, so none of them touches pyplot (no
global state, safe in a worker thread and headless): each one clears the figure and draws on it.

Scatters that stand for points are pickable (``picker=5``) and carry ``point_names`` (list[str])
and ``station`` ("L", "R" or None) as attributes, so the window can do
``event.artist.point_names[event.ind[0]]`` in its ``pick_event`` handler. ``selected`` is a
``(station, point)`` tuple to ring. Images that failed show their message instead of data.
"""

from __future__ import annotations

import math
import textwrap

import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch, Rectangle
from matplotlib.ticker import AutoLocator, ScalarFormatter

# the sample of a large book: the window, the report and tests find it here
from app.plots_sample import PLOT_LIMIT, plot_sample  # noqa: F401
from core.base.angles import format_angle, format_dms  # noqa: F401 - format_dms for callers
from core.base.errors import elide
from core.base.messages import render, text
from core.base.vocab import DEFAULT_PLATE, PLATE_MM, STATIONS, AngleUnit, Frame, plate_mm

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


def auto_exaggeration(solution, half_x: float = PLATE_X) -> float:
    """Scale so that the largest residual vector of used points is ~10% of the plate width."""
    longest = 0.0
    for r in solution.images.values():
        if not r.success or not len(r.points):
            continue
        p = r.points
        length = np.hypot(p.v_x, p.v_z)[p.used]
        length = length[np.isfinite(length)]
        if length.size:
            longest = max(longest, float(length.max()))
    if longest <= 0:
        return 1.0
    return _nice(0.1 * 2 * half_x / longest)


# A fixed title height: matplotlib's automatic one measures every tick label at each draw, a
# quarter of a redraw's time, to avoid a top axis these plots never have.
TITLE_Y = 1.01
LABEL_ALL = 30  # points per image that are all named on the plate
LABEL_CHARS = 20  # a name longer than this is cut with "…" on a plot (the tables show it all)


def _labelled(names, kinds, station, selected) -> np.ndarray:
    """Which points get their name on the plate: all of a small book; of a larger one only the
    outliers, the excluded and the selected point. Fifty labels are unreadable on a plate and
    cost a redraw 80 ms; a click on any point names it in the tables anyway."""
    if len(names) <= LABEL_ALL:
        return np.ones(len(names), bool)
    pick = np.asarray(kinds) != "used"
    if selected and selected[0] in (station, None):
        pick |= np.asarray(names, dtype=object) == str(selected[1])
    return pick


def draw_residual_vectors(fig: Figure, solution, selected=None, lang="en", exaggeration=None,
                          plate: str = DEFAULT_PLATE):
    """One axes per image: plate frame (of ``plate``, e.g. "18x24"), points, residual vectors
    (v_x, v_z) exaggerated."""
    stations = _stations(solution)
    if not stations:
        return _message(fig, text("plot.no_images", lang))
    px, pz = plate_half(plate)
    factor = exaggeration or auto_exaggeration(solution, px)
    axes = _axes(fig, "vectors", 1, len(stations))
    fig.suptitle(_fit(fig, text("plot.vectors_title", lang), 9), fontsize=9)
    for ax, st in zip(axes, stations, strict=False):
        r = solution.images[st]
        # Short titles under one figure title: two plates side by side in a narrow window
        # must not run their titles into each other.
        ax.set_title(_fit(fig, f"{text(f'plot.image.{st}', lang)}, ×{_fmt_factor(factor)}"
                          + _sample_note(r, lang), 8, 1.4 * len(stations)), fontsize=8,
                     y=TITLE_Y)
        if not r.success:
            _failed(ax, r, lang)
            continue
        p = r.points
        x, z = p.x.astype(float), p.z.astype(float)
        vx, vz = p.v_x.astype(float), p.v_z.astype(float)
        names = p.point.astype(str).tolist()
        kinds = _kinds(p)
        # The plate, or the points' extent if they fall outside it (a wrong plate or a typo).
        finite = np.isfinite(x) & np.isfinite(z)
        hx = max(px, float(np.abs(x[finite]).max(initial=0)) * 1.05)
        hz = max(pz, float(np.abs(z[finite]).max(initial=0)) * 1.05)
        ax.add_patch(Rectangle((-px, -pz), 2 * px, 2 * pz, facecolor="#f6f6ef",
                               edgecolor="#444444", linewidth=1.0, zorder=0))
        ax.axhline(0, color="#cccccc", linewidth=0.6, zorder=0)
        ax.axvline(0, color="#cccccc", linewidth=0.6, zorder=0)
        for kind, color in (("used", COLOR_USED), ("outlier", COLOR_OUTLIER),
                            ("excluded", COLOR_EXCLUDED)):
            sel = (kinds == kind) & finite & np.isfinite(vx) & np.isfinite(vz)
            if sel.any():
                ax.quiver(x[sel], z[sel], vx[sel] * factor, vz[sel] * factor, angles="xy",
                          scale_units="xy", scale=1, color=color, width=0.004, zorder=3)
        _scatter_points(ax, x, z, names, st, kinds, lang=lang)
        for i in np.flatnonzero(_labelled(names, kinds, st, selected) & finite):
            ax.annotate(elide(names[i], LABEL_CHARS), (x[i], z[i]), xytext=(3, 3),
                        textcoords="offset points",
                        fontsize=7, color="#333333")
        _ring(ax, x, z, names, st, selected)
        _scale_bar(ax, factor, hx, hz, text("plot.um", lang))
        ax.set_xlim(-hx * 1.04, hx * 1.04)
        ax.set_ylim(-hz * 1.04, hz * 1.04)
        ax.set_aspect("equal")
        ax.set_xlabel(text("plot.plate_x", lang), fontsize=8)
        ax.set_ylabel(text("plot.plate_z", lang), fontsize=8)
        ax.tick_params(labelsize=7)
    return axes


def _scale_bar(ax, factor, hx, hz, unit) -> None:
    """A bar of a round number of µm at the bottom left, in the exaggerated scale."""
    length_um = _nice(0.2 * hx / factor * MU)
    length = length_um / MU * factor
    x0, z0 = -hx * 0.95, -hz * 0.92
    ax.plot([x0, x0 + length], [z0, z0], color="black", linewidth=2.5, solid_capstyle="butt")
    ax.text(x0 + length / 2, z0 + hz * 0.03, f"{length_um:g} {unit}", ha="center", va="bottom",
            fontsize=7)


def _point_axis(ax, names, lang) -> None:
    n = len(names)
    step = max(1, math.ceil(n / 40))  # at most ~40 names under the axis
    ax.set_xticks(range(0, n, step))
    ax.set_xticklabels([elide(str(v), LABEL_CHARS) for v in names[::step]],
                       rotation=90 if n > 12 else 0, fontsize=6 if n > 40 else 7)
    ax.set_xlim(-0.7, n - 0.3)
    ax.set_xlabel(text("plot.point", lang), fontsize=8)


def draw_residuals_per_point(fig: Figure, solution, selected=None, lang="en"):
    """v_x and v_z (µm) per point for each image, with the ±3σ0 band; outliers red."""
    stations = _stations(solution)
    if not stations:
        return _message(fig, text("plot.no_images", lang))
    axes = _axes(fig, "per_point", len(stations), 1)
    for ax, st in zip(axes, stations, strict=False):
        r = solution.images[st]
        ax.set_title(_fit(fig, text("plot.per_point", lang, image=text(f"plot.image.{st}", lang))
                          + _sample_note(r, lang), 9, 1.25), fontsize=9, y=TITLE_Y)
        if not r.success:
            _failed(ax, r, lang)
            continue
        p = r.points
        names = p.point.astype(str).tolist()
        idx = np.arange(len(names), dtype=float)
        band = 3 * r.sigma0_mm * MU
        if math.isfinite(band):
            ax.axhspan(-band, band, color="#2ca02c", alpha=0.12, label=text("plot.band", lang))
        ax.axhline(0, color="#888888", linewidth=0.7)
        vx, vz = p.v_x.astype(float) * MU, p.v_z.astype(float) * MU
        # Only finite stems: a point not measured (§9) has no residual, and a NaN stem
        # becomes an SVG path without data, which QtSvg refuses.
        fx, fz = np.isfinite(vx), np.isfinite(vz)
        ax.vlines((idx - 0.12)[fx], 0, vx[fx], color="#bbbbbb", linewidth=0.8)
        ax.vlines((idx + 0.12)[fz], 0, vz[fz], color="#bbbbbb", linewidth=0.8)
        _scatter_points(ax, idx - 0.12, vx, names, st, _kinds(p, "x"), "o", text("plot.v_x", lang),
                        lang)
        _scatter_points(ax, idx + 0.12, vz, names, st, _kinds(p, "z"), "s", text("plot.v_z", lang),
                        lang)
        if selected and selected[0] == st and str(selected[1]) in names:
            i = names.index(str(selected[1]))  # both markers of the point: a column, not a ring
            ax.axvspan(i - 0.4, i + 0.4, color=COLOR_SELECTED, alpha=0.25, zorder=0)
        _point_axis(ax, names, lang)
        ax.set_ylabel(text("plot.resid_um", lang), fontsize=8)
        ax.tick_params(axis="y", labelsize=7)
        # Beside the axes, never over the data: the layout (constrained in the window, the
        # report's margins) leaves the room.
        ax.legend(handles=_legend_handles(lang, math.isfinite(band)), fontsize=6,
                  loc="upper left", bbox_to_anchor=(1.005, 1.0), borderaxespad=0.0, ncol=1,
                  framealpha=0.8)
    return axes


def _legend_handles(lang, band):
    """One entry per meaning (v_x, v_z, outlier, excluded, band), not per scatter."""
    def mark(marker, markersize=5, **kw):
        return Line2D([], [], linestyle="none", marker=marker, markersize=markersize, **kw)
    handles = [mark("o", color=COLOR_USED, label=text("plot.v_x", lang)),
               mark("s", color=COLOR_USED, label=text("plot.v_z", lang)),
               mark("o", color=COLOR_OUTLIER, markersize=7, label=text("plot.kind.outlier", lang)),
               mark("o", markerfacecolor="none", markeredgecolor=COLOR_EXCLUDED,
                    label=text("plot.kind.excluded", lang))]
    if band:
        handles.append(Patch(color="#2ca02c", alpha=0.12, label=text("plot.band", lang)))
    return handles


def draw_angles(fig: Figure, solution, lang="en", unit: str = "dms"):
    """α, ω, κ of each image with ±σ and ±3σ bars around their own values.

    The angles of L and R differ by tens of degrees while σ is seconds, so a common value axis
    would hide σ entirely: each angle is its own row, the value is written in DMS, the bars are in
    arc-seconds from the estimate, with the same x range for both images so σ compares.
    """
    stations = _stations(solution)
    if not stations:
        return _message(fig, text("plot.no_images", lang))
    axes = _axes(fig, "angles", 1, len(stations), sharex=True)
    fig.suptitle(_fit(fig, text("plot.angles", lang), 9), fontsize=9)  # one title over both images
    # One axis label under both: the axes are narrow beside the DMS values, and a label each
    # ran into the other's.
    deviation = text("plot.deviation_cc" if unit == AngleUnit.GON else "plot.deviation", lang)
    fig.supxlabel(_fit(fig, deviation, 8), fontsize=8)
    scale = 1 / CC_ARCSEC if unit == AngleUnit.GON else 1.0  # σ in the unit's sub-unit: ″ or cc
    mark = "cc" if unit == AngleUnit.GON else "″"
    widest = max((3 * s * scale for r in solution.images.values() if r.success
                  for s in r.sigma_arcsec.values() if s is not None and math.isfinite(s)),
                 default=1.0)
    for ax, st in zip(axes, stations, strict=False):
        r = solution.images[st]
        # Right-aligned: the axes are narrow beside their long DMS tick labels, and a centred
        # title would stick out of the figure on the right.
        ax.set_title(text(f"plot.image.{st}", lang), fontsize=9, y=TITLE_Y, loc="right")
        if not r.success:
            _failed(ax, r, lang)
            continue
        alpha = text("plot.alpha_base", lang) if getattr(r, "frame", "") == Frame.BASE else "α"
        rows = [(alpha, r.alpha_deg, r.sigma_arcsec.get("alpha")),
                ("ω", r.omega_deg, r.sigma_arcsec.get("omega")),
                ("κ", r.kappa_deg, r.sigma_arcsec.get("kappa"))]
        labels = []
        for i, (sym, value, sigma) in enumerate(rows):
            y = len(rows) - 1 - i
            sigma = None if sigma is None else sigma * scale
            labels.append(f"{sym} = {format_angle(value, unit)}")
            if sigma is None or not math.isfinite(sigma):
                ax.scatter([0], [y], marker="o", s=30, facecolors="none",
                           edgecolors=COLOR_EXCLUDED)
                ax.text(widest * 0.05, y + 0.12, text("plot.fixed", lang), fontsize=7,
                        color=COLOR_EXCLUDED)
                continue
            ax.errorbar([0], [y], xerr=[[3 * sigma], [3 * sigma]], fmt="none",
                        ecolor="#9ecae1", elinewidth=6, capsize=0)
            ax.errorbar([0], [y], xerr=[[sigma], [sigma]], fmt="o", color=COLOR_USED,
                        ecolor=COLOR_USED, elinewidth=2, capsize=4, markersize=5)
            ax.text(0, y + 0.18, f"σ = {sigma:.2f}{mark}", ha="center", va="bottom", fontsize=7)
        ax.set_yticks(range(len(rows) - 1, -1, -1))
        ax.set_yticklabels(labels, fontsize=8)
        ax.set_ylim(-0.6, len(rows) - 0.4)
        ax.set_xlim(-widest * 1.15, widest * 1.15)
        ax.axvline(0, color="#cccccc", linewidth=0.7, zorder=0)
        ax.tick_params(axis="x", labelsize=7)
    return axes


def draw_parallax(fig: Figure, solution, selected=None, lang="en"):
    """v_p = p° − p per point on both images (µm); points not used on both are hollow."""
    ax = _axes(fig, "parallax", 1, 1)[0]
    ax.set_title(_fit(fig, text("plot.parallax", lang), 9, 1.25), fontsize=9, y=TITLE_Y)
    par = solution.parallax
    if par is None or not len(par):
        ax.text(0.5, 0.5, text("plot.no_parallax", lang), ha="center", va="center",
                transform=ax.transAxes, color="#555555")
        ax.set_xticks([])
        ax.set_yticks([])
        return [ax]
    failed = [r for r in solution.images.values() if not r.success]
    if failed:
        _failed(ax, failed[0], lang)
        return [ax]
    names = par.point.astype(str).tolist()
    vp = par.v_p.astype(float) * MU
    used = par.used.astype(bool)
    flagged = set()  # a point that is an outlier on either image is suspect in its parallax too
    for r in solution.images.values():
        flagged.update(r.outliers)
    out = np.array([n in flagged for n in names], dtype=bool)
    kinds = np.where(~used, "excluded", np.where(out, "outlier", "used"))
    idx = np.arange(len(names), dtype=float)
    ax.axhline(0, color="#888888", linewidth=0.7)
    fin = np.isfinite(vp)  # not measured on one plate: no parallax, no stem (see above)
    ax.vlines(idx[fin], 0, vp[fin], color="#bbbbbb", linewidth=0.8)
    _scatter_points(ax, idx, vp, names, None, kinds, lang=lang)
    if selected:
        _ring(ax, idx, vp, names, None, (None, selected[1]))
    _point_axis(ax, names, lang)
    ax.set_ylabel(text("plot.v_p_um", lang), fontsize=8)
    ax.tick_params(axis="y", labelsize=7)
    return [ax]
