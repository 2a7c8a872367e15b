"""The blocks a report is made of (headings, paragraphs, key–value lists, tables, figures) and
the helpers that make them: a format-neutral list that PDF, HTML and XLSX each render.

Table cells keep their raw values (numbers stay numbers for XLSX); each column knows how to
show a value as text. Nothing here escapes: user text is escaped by each renderer.
"""

from __future__ import annotations

import io
import math
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import matplotlib
from matplotlib.figure import Figure as MplFigure

from core.base.angles import format_angle
from core.base.messages import text

FIG_SIZE = (7.2, 3.9)  # inches: the text width of an A4 page with 15 mm margins
# Real text, not glyph paths: a sixth of the PDF's size, and the plots' labels stay searchable.
SVG_FONTTYPE = "none"
# Fixed margins per plot: constrained layout would cost a third of the report's time.
MARGINS = {
    "draw_residual_vectors": dict(left=0.07, right=0.99, top=0.86, bottom=0.12, wspace=0.18),
    # the legend stands right of the axes, never over the residuals
    "draw_residuals_per_point": dict(left=0.08, right=0.84, top=0.93, bottom=0.1, hspace=0.55),
    "draw_angles": dict(left=0.16, right=0.99, top=0.86, bottom=0.12, wspace=0.45),
    "draw_parallax": dict(left=0.08, right=0.99, top=0.92, bottom=0.12),
}


@dataclass
class Column:
    header: str
    kind: str = "num"  # num | angle (degrees, shown in the chosen unit) | text | bool
    fmt: Callable[[Any], str] = str


@dataclass
class Table:
    title: str
    columns: list[Column]
    rows: list[list[Any]]
    sheet: str = ""  # XLSX sheet name; "" keeps the table out of the workbook
    marks: list[str] = field(default_factory=list)  # per row: "", "outlier" or "excluded"
    role: str = ""  # "orientation" or "corr": the workbook gathers these on their own sheets
    station: str = ""


@dataclass
class Heading:
    text: str
    level: int = 2


@dataclass
class Para:
    text: str
    kind: str = "text"  # text | formula | warning


@dataclass
class KeyValues:
    rows: list[tuple[str, str, Any]]  # label, text, raw value (for XLSX)
    sheet_prefix: str = ""  # e.g. the station, when the summary sheet collects several


@dataclass
class Figure:
    title: str
    svg: bytes


@dataclass
class Report:
    title: str
    lang: str
    blocks: list = field(default_factory=list)


@dataclass(frozen=True)
class Fixed:
    """A number shown with ``decimals`` decimals, "—" for none or not finite; the workbook's
    number format follows ``decimals`` too, whatever the language of the header."""

    decimals: int

    def __call__(self, v: Any) -> str:
        if v is None or (isinstance(v, float) and not math.isfinite(v)):
            return "—"
        return f"{v:.{self.decimals}f}"


def num(decimals: int) -> Fixed:
    return Fixed(decimals)


def angle_fmt(unit: str) -> Callable[[Any], str]:
    return lambda v: "—" if v is None else format_angle(float(v), unit)


def yes_no(lang):
    yes, no = text("report.yes", lang), text("report.no", lang)
    return lambda v: yes if v else no


def columns(lang: str, *specs: tuple) -> list[Column]:
    """``Column``s from (code of the header, kind, format) specs: the header in ``lang``."""
    return [Column(text(code, lang), *rest) for code, *rest in specs]


def figure_svg(draw, solution, lang, **kw) -> bytes:
    """A plot as SVG with its text as text (DejaVu Sans first, as matplotlib drew it)."""
    fig = MplFigure(figsize=FIG_SIZE)
    draw(fig, solution, lang=lang, **kw)
    fig.subplots_adjust(**MARGINS.get(draw.__name__, {}))
    buf = io.BytesIO()
    with matplotlib.rc_context({"svg.fonttype": SVG_FONTTYPE, "svg.hashsalt": "phototheo"}):
        fig.savefig(buf, format="svg", metadata={"Date": None})
    return drop_empty_glyphs(buf.getvalue())


_EMPTY_GLYPH = re.compile(rb'<path id="([^"]+)" transform="[^"]*"/>\n?')


def drop_empty_glyphs(svg: bytes) -> bytes:
    """Remove the space glyph, which has no path: QtSvg complains on stderr at every use of it."""
    for gid in set(_EMPTY_GLYPH.findall(svg)):
        svg = re.sub(rb'<use xlink:href="#' + re.escape(gid) + rb'"[^>]*/>\n?', b"", svg)
    return _EMPTY_GLYPH.sub(b"", svg)
