"""Plots of a solution, drawn on a given matplotlib ``Figure``.

The window, the report and the tests share these functions, so none of them touches pyplot (no
global state, safe in a worker thread and headless): each one clears the figure and draws on it.

Scatters that stand for points are pickable (``picker=5``) and carry ``point_names`` (list[str])
and ``station`` ("L", "R" or None) as attributes: a ``pick_event`` handler reads
``event.artist.point_names[event.ind[0]]``, and the window's worker hands their positions to the
GUI thread to pick from (``app.gui.plots.plot_render``). The pieces every plot shares are in
``app.plots_style``. ``selected`` is a
``(station, point)`` tuple to ring. Images that failed show their message instead of data.
"""

from __future__ import annotations

import math

import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch, Rectangle

# the sample of a large book: the window, the report and tests find it here
from app.plots_sample import PLOT_LIMIT, plot_sample  # noqa: F401

# the shared pieces that callers (the window, the tests) find here
from app.plots_style import (  # noqa: F401
    _STYLE,
    CC_ARCSEC,
    COLOR_EXCLUDED,
    COLOR_OUTLIER,
    COLOR_SELECTED,
    COLOR_USED,
    LABEL_ALL,
    LABEL_CHARS,
    MU,
    PLATE_X,
    PLATE_Z,
    TITLE_Y,
    _axes,
    _failed,
    _fit,
    _fmt_factor,
    _kinds,
    _message,
    _nice,
    _ring,
    _sample_note,
    _scatter_points,
    _stations,
    is_plate,
    plate_half,
)
from core.base.angles import format_angle, format_dms  # noqa: F401 - format_dms for callers
from core.base.errors import elide
from core.base.messages import text
from core.base.vocab import DEFAULT_PLATE, AngleUnit, Frame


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
