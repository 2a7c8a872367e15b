"""The plan view of the object points (§10), drawn on a given matplotlib ``Figure``.

The base and its stations, the rays from both stations to the control points (their measured or
computed λ), the intersected points with their plan error ellipses (1σ of Σ_total, exaggerated
by a round factor stated in the title), names on small books. Depth precision grows as Y²/(B f):
the ellipses stretch along the rays the farther a point is, which the picture shows at a glance.

The points' scatters are pickable (``picker=5``) with ``point_names`` and ``station = None``, as
in ``app.plots``: a click selects the point's row in the window.
"""

from __future__ import annotations

import numpy as np
from matplotlib.collections import EllipseCollection, LineCollection
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from app.plots_style import COLOR_SELECTED, LABEL_ALL, LABEL_CHARS, TITLE_Y, _axes, _message, _nice
from core.base.errors import elide
from core.base.messages import render, text
from core.base.vocab import STATIONS

COLOR_CONTROL = "#2a8a3a"
COLOR_NEW = "#c0392b"
COLOR_BASE = "#1f5fa8"
COLOR_RAY = "#b8b8b8"

def auto_exaggeration(points, extent: float) -> float:
    """A round factor that makes the largest ellipse about 4% of the drawing's extent."""
    a = np.asarray(points.ellipse_a, dtype=float)
    a = a[np.isfinite(a) & (a > 0)]
    if not a.size or not extent > 0:
        return 1.0
    return max(1.0, _nice(0.04 * extent / float(a.max())))


def draw_plan(fig: Figure, solution, selected=None, lang="en", exaggeration=None):
    """Draw the plan view of ``solution.objects``; ``selected`` is (station, point) or a name."""
    result = getattr(solution, "objects", None)
    if result is None:
        return _message(fig, text("plan.none", lang))
    (ax,) = _axes(fig, "plan", 1, 1)
    st = result.stations
    pts = result.points
    names = pts.point.astype(str).astype(object)
    e, n = pts.E.astype(float), pts.N.astype(float)
    ok = np.isfinite(e) & np.isfinite(n)
    xs = np.concatenate([[st.L[0], st.R[0]], e[ok]])
    ys = np.concatenate([[st.L[1], st.R[1]], n[ok]])
    extent = max(float(xs.max() - xs.min()), float(ys.max() - ys.min()), st.base)
    factor = exaggeration or auto_exaggeration(pts.take(ok), extent)
    ax.set_title(f"{text('plan.title', lang)}\n{text('plan.ellipses', lang, factor=f'{factor:g}')}",
                 fontsize=9, y=TITLE_Y)
    # Rays from each station along its λ, as far as the point (or the drawing) reaches.
    reach = extent * 1.05
    for s in STATIONS:
        lam = getattr(pts, f"lam_{s}").astype(float)
        has = np.isfinite(lam)
        if not has.any():
            continue
        dist = np.where(ok, np.hypot(e - st[s][0], n - st[s][1]) * 1.04, reach)[has]
        t = np.radians(lam[has])
        ends_e, ends_n = st[s][0] + dist * np.sin(t), st[s][1] + dist * np.cos(t)
        segs = np.stack([np.column_stack([np.full(len(t), st[s][0]), np.full(len(t), st[s][1])]),
                         np.column_stack([ends_e, ends_n])], axis=1)
        ax.add_collection(LineCollection(segs, colors=COLOR_RAY, linewidths=0.6, zorder=1))  # type: ignore[arg-type]  # (n, 2, 2): n segments
    ax.plot([st.L[0], st.R[0]], [st.L[1], st.R[1]], color=COLOR_BASE, linewidth=2.0, zorder=2)
    ax.scatter([st.L[0], st.R[0]], [st.L[1], st.R[1]], marker="^", s=70, c=COLOR_BASE, zorder=4)
    for s in STATIONS:
        ax.annotate(s, (st[s][0], st[s][1]), xytext=(4, -10), textcoords="offset points",
                    fontsize=9, color=COLOR_BASE, fontweight="bold")
    if not ok.any():
        ax.text(0.5, 0.9, render(result.message, lang) or text("plan.nothing", lang), ha="center",
                transform=ax.transAxes, color=COLOR_NEW, fontsize=9)
    a, b = pts.ellipse_a.astype(float), pts.ellipse_b.astype(float)
    az = pts.ellipse_azimuth_deg.astype(float)
    kinds = pts.kind.astype(object)
    drawn = ok & np.isfinite(a) & np.isfinite(b)
    if drawn.any():  # one collection: thousands of ellipse patches would take seconds
        colours = np.where(kinds[drawn] == "control", COLOR_CONTROL, COLOR_NEW)
        ell = EllipseCollection(2 * a[drawn] * factor, 2 * b[drawn] * factor,
                                90.0 - az[drawn],  # counter-clockwise from E; azimuth from N
                                units="xy", offsets=np.column_stack([e[drawn], n[drawn]]),
                                offset_transform=ax.transData, facecolors="none",
                                edgecolors=list(colours), linewidths=0.9, zorder=3)
        ell.point_names_drawn = [str(v) for v in names[drawn]]  # type: ignore[attr-defined]  # which point each ellipse is
        ax.add_collection(ell)
    for kind, colour, marker in (("control", COLOR_CONTROL, "s"), ("new", COLOR_NEW, "o")):
        sel = ok & (kinds == kind)
        if not sel.any():
            continue
        sc = ax.scatter(e[sel], n[sel], marker=marker, s=18, c=colour, picker=5, zorder=4,
                        label=text(f"plan.kind.{kind}", lang))
        sc.point_names = [str(v) for v in names[sel]]
        sc.station = None
    chosen = selected[1] if isinstance(selected, tuple) else selected
    label = np.ones(len(names), bool) if len(names) <= LABEL_ALL else names == str(chosen)
    for i in np.flatnonzero(label & ok):
        ax.annotate(elide(str(names[i]), LABEL_CHARS), (e[i], n[i]), xytext=(3, 3),
                    textcoords="offset points",
                    fontsize=7, color="#333333")
    hit: np.ndarray | list[int] = (np.flatnonzero(ok & (names == str(chosen)))
                                   if chosen is not None else [])
    if len(hit):
        ax.scatter([e[hit[0]]], [n[hit[0]]], s=220, facecolors="none", edgecolors=COLOR_SELECTED,
                   linewidths=2.0, zorder=5)
    handles = [Line2D([], [], color=COLOR_BASE, linewidth=2, marker="^",
                      label=text("plan.base", lang)),
               Line2D([], [], color=COLOR_RAY, linewidth=0.8, label=text("plan.ray", lang))]
    handles += [h for h in ax.collections if getattr(h, "point_names", None) is not None]
    handles.append(Line2D([], [], color="#555555", linewidth=0, marker="o", markersize=9,
                          markerfacecolor="none",
                          label=text("plan.ellipses", lang, factor=f"{factor:g}")))
    ax.legend(handles=handles, fontsize=7, loc="best")
    pad = extent * 0.06
    ax.set_xlim(xs.min() - pad, xs.max() + pad)
    ax.set_ylim(ys.min() - pad, ys.max() + pad)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel(text("plan.E", lang), fontsize=8)
    ax.set_ylabel(text("plan.N", lang), fontsize=8)
    ax.tick_params(labelsize=7)
    ax.ticklabel_format(useOffset=False, style="plain")
    ax.plan_exaggeration = factor  # what the title says, for the tests and the report
    return [ax]

