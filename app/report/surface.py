"""The report's page on the surface of the object (§15), when one was computed: what it holds
and its picture (the Surface stage's own, ``app.plots_surface``)."""

from __future__ import annotations

import io

import matplotlib
from matplotlib.figure import Figure as MplFigure

from app import plots_surface
from core.base.messages import text

from .blocks import SVG_FONTTYPE, Figure, Heading, KeyValues, drop_empty_glyphs

SIZE = (7.2, 6.2)  # inches: the text width


def surface_svg(result, lines, lang: str) -> bytes:
    fig = MplFigure(figsize=SIZE)
    plots_surface.draw_surface(fig, result, lines, lang)
    fig.subplots_adjust(left=0.12, right=0.98, top=0.93, bottom=0.08)
    buf = io.BytesIO()
    with matplotlib.rc_context({"svg.fonttype": SVG_FONTTYPE, "svg.hashsalt": "phototheo"}):
        fig.savefig(buf, format="svg", metadata={"Date": None})
    return drop_empty_glyphs(buf.getvalue())


def blocks(solution, lang: str = "en", figures: bool = True) -> list:
    """The page, or nothing when no surface was computed (``solution.surface``: the result and
    its contours)."""
    computed = getattr(solution, "surface", None)
    if computed is None:
        return []
    result, lines = computed
    heading = text("report.surface.heading", lang)
    sh = result.sigma_h_median
    rows = [(text("report.surface.cell", lang), f"{result.grid.cell:g}", result.grid.cell),
            (text("report.surface.points", lang), f"{len(result.enh):,}", len(result.enh)),
            (text("report.surface.cells", lang), f"{result.cells:,}", result.cells),
            (text("report.surface.coverage", lang), f"{result.coverage:.1%}", result.coverage),
            (text("report.surface.sigma_h", lang), f"{sh:.3f}", sh),
            (text("report.surface.sigma_d", lang), f"{result.sigma_d_px:.3f}",
             result.sigma_d_px)]
    out: list = [Heading(heading), KeyValues(rows, sheet_prefix=heading)]
    if figures:
        out.append(Figure(text("report.surface.figure", lang), surface_svg(result, lines, lang)))
    return out
