"""The surface's picture (§15): the DEM's hillshade under its contours, the area both plates
see, the stations and the control points, on a matplotlib ``Figure``: the window's Surface
stage and the report draw the same one."""

from __future__ import annotations

import numpy as np
from matplotlib.colors import LightSource
from matplotlib.figure import Figure

from core.base.messages import text


def draw_surface(fig: Figure, result, lines, lang: str = "en") -> None:
    """``result`` a ``core.surface.SurfaceResult``, ``lines`` its ``contours``."""
    fig.clear()
    ax = fig.add_subplot()
    g = result.grid
    h = result.dem.height.astype(np.float64)
    ok = np.isfinite(h)
    extent = (g.e0, g.e0 + g.cols * g.cell, g.n0 - g.rows * g.cell, g.n0)
    if ok.any():
        filled = np.where(ok, h, np.nanmedian(h))
        shade = LightSource(azdeg=315, altdeg=45).hillshade(filled, dx=g.cell, dy=g.cell)
        ax.imshow(np.ma.masked_where(~ok, shade), cmap="gray", extent=extent, origin="upper",
                  interpolation="nearest", vmin=0, vmax=1)
        ax.imshow(np.ma.masked_where(~ok, h), cmap="terrain", alpha=0.35, extent=extent,
                  origin="upper", interpolation="nearest")
    for c in lines:
        ax.plot(c.en[:, 0], c.en[:, 1], color="#6b3a1f", lw=0.9 if c.index else 0.35)
    ce, cn = g.centres()
    if result.seen.any() and min(result.seen.shape) > 1:
        ax.contour(ce, cn, result.seen.astype(float), levels=[0.5], colors="tab:blue",
                   linewidths=1.0)
    ax.plot([], [], color="tab:blue", label=text("plot.surface.area", lang))
    st = result.stations
    ax.plot([st["L"][0], st["R"][0]], [st["L"][1], st["R"][1]], "k-", lw=1)
    ax.plot([st["L"][0], st["R"][0]], [st["L"][1], st["R"][1]], "k^", ms=8,
            label=text("plot.surface.stations", lang))
    for s in ("L", "R"):
        ax.annotate(s, (st[s][0], st[s][1]), xytext=(4, -12), textcoords="offset points")
    if result.control:
        pts = np.array(list(result.control.values()))
        ax.plot(pts[:, 0], pts[:, 1], "o", color="crimson", ms=4,
                label=text("plot.surface.control", lang))
    ax.set_aspect("equal", adjustable="datalim")  # the box fills the figure, the plan stays true
    ax.set_xlabel(text("plot.surface.e", lang))
    ax.set_ylabel(text("plot.surface.n", lang))
    ax.set_title(text("plot.surface.title", lang, cell=g.cell))
    ax.legend(loc="best", fontsize="small", framealpha=0.85)
