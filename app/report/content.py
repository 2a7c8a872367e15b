"""What the report says, as a language-resolved but format-neutral list of blocks.

PDF, HTML and XLSX all render the same ``Report``, so the three never disagree. Table cells keep
their raw values (numbers stay numbers for XLSX); each column knows how to show a value as text.
Nothing here escapes: user text (point names, project fields) is escaped by each renderer.
"""

from __future__ import annotations

import datetime as _dt
import io
import math
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import matplotlib
from matplotlib.figure import Figure as MplFigure

import core
from app import plots
from app.messages import localize
from core.angles import format_angle, format_dms
from core.vocab import STATIONS

from .strings import METHOD, strings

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
    s: dict = field(default_factory=dict)  # the strings of the language


def num(decimals: int) -> Callable[[Any], str]:
    def fmt(v) -> str:
        if v is None or (isinstance(v, float) and not math.isfinite(v)):
            return "—"
        return f"{v:.{decimals}f}"
    return fmt


def _angle_fmt(unit: str) -> Callable[[Any], str]:
    return lambda v: "—" if v is None else format_angle(float(v), unit)


def _yes_no(s):
    return lambda v: s["yes"] if v else s["no"]


def figure_svg(draw, solution, lang, **kw) -> bytes:
    """A plot as SVG with its text as text (DejaVu Sans first, as matplotlib drew it)."""
    fig = MplFigure(figsize=FIG_SIZE)
    draw(fig, solution, lang=lang, **kw)
    fig.subplots_adjust(**MARGINS.get(draw.__name__, {}))
    buf = io.BytesIO()
    with matplotlib.rc_context({"svg.fonttype": SVG_FONTTYPE, "svg.hashsalt": "phototheo"}):
        fig.savefig(buf, format="svg", metadata={"Date": None})
    return _drop_empty_glyphs(buf.getvalue())


_EMPTY_GLYPH = re.compile(rb'<path id="([^"]+)" transform="[^"]*"/>\n?')


def _drop_empty_glyphs(svg: bytes) -> bytes:
    """Remove the space glyph, which has no path: QtSvg complains on stderr at every use of it."""
    for gid in set(_EMPTY_GLYPH.findall(svg)):
        svg = re.sub(rb'<use xlink:href="#' + re.escape(gid) + rb'"[^>]*/>\n?', b"", svg)
    return _EMPTY_GLYPH.sub(b"", svg)


def _header(fb, solution, s) -> KeyValues:
    rows: list[tuple[str, str, Any]]  # label, text, raw value (KeyValues)
    st = fb.settings
    meta = fb.meta or {}
    rows = [(s["project"], str(meta.get("name", "")), None),
            (s["operator"], str(meta.get("operator", "")), None),
            (s["date"], str(meta.get("date", "")), None),
            (s["camera"], str(meta.get("camera", "")), None)]
    for key in STATIONS:
        if key in fb.focal:
            f = fb.focal[key]
            text = num(3)(f) if isinstance(f, (int, float)) else str(f)
            rows.append((s["focal"].format(st=key), text, f))
    rows += [(s["model"], s.get(f"model_{solution.model}", solution.model), solution.model),
             (s["frame"], s.get(f"frame_{solution.frame}", solution.frame), solution.frame)]
    if solution.frame == "base":
        rows.append((s["base_azimuth"], format_dms(solution.base_azimuth), solution.base_azimuth))
    rows += [(s["units"], s["units_text"].format(unit=s[f"unit_{st.angle_unit}"]), None),
             (s["sigma_apriori"], f"{st.sigma_xz_um:g} {s['um']}, {st.sigma_dir_arcsec:g}″", None),
             (s["version"], f"PhotoTheo {core.__version__}", core.__version__),
             (s["generated"], _dt.datetime.now().strftime("%Y-%m-%d %H:%M"), None)]
    return KeyValues(rows)


def _orientation(r, unit, s, st) -> list:
    """α, ω, κ with σ, then σ0, χ², iterations, convergence and the correlations."""
    columns = [Column(s["angle"], "text"), Column(s["value_dms"], "angle", format_dms)]
    if unit != "dms":
        columns.append(Column(s["value_unit"].format(unit=s[f"unit_{unit}"]), "angle",
                              _angle_fmt(unit)))
    columns.append(Column(s["sigma"], "num", num(2)))
    rows = []
    for key, value in (("alpha", r.alpha_deg), ("omega", r.omega_deg), ("kappa", r.kappa_deg)):
        sigma = r.sigma_arcsec.get(key)
        row = [s[key], value] + ([value] if unit != "dms" else [])
        rows.append(row + [sigma if sigma is not None else s["fixed"]])
    columns[-1].fmt = lambda v: v if isinstance(v, str) else num(2)(v)
    blocks: list = [Table(f"{s['orientation']}, {st}", columns, rows, role="orientation",
                          station=r.station)]
    if r.chi2 is not None:
        chi = s["chi2_text"].format(t=r.chi2.statistic, lo=r.chi2.lower, hi=r.chi2.upper,
                                    verdict=s.get(r.chi2.verdict, r.chi2.verdict))
    else:
        chi = s["chi2_none"]
    outl = ", ".join(r.outliers) or s["none"]
    blocks.append(KeyValues([
        (s["status"], s["converged"] if r.converged else s["not_converged"], r.converged),
        (s["iterations"], str(r.iterations), r.iterations),
        (s["sigma0"], f"{r.sigma0_mm * 1000:.2f} {s['um']} ({r.dof})", r.sigma0_mm * 1000),
        (s["chi2"], chi, r.chi2.statistic if r.chi2 else None),
        (s["cond"], f"{r.cond:.3g}", r.cond),
        (s["outliers"], outl, None)], sheet_prefix=r.station))
    names = [s[k] for k in ("alpha", "omega", "kappa") if r.sigma_arcsec.get(k) is not None]
    if r.corr.size and len(names) == r.corr.shape[0]:
        corr_cols = [Column("", "text")] + [Column(n, "num", num(3)) for n in names]
        corr_rows = [[n] + [float(v) for v in row] for n, row in zip(names, r.corr, strict=True)]
        blocks.append(Table(f"{s['corr']}, {st}", corr_cols, corr_rows, role="corr",
                            station=r.station))
    return blocks


def _points(obs, r, st_name, s, unit) -> Table:
    o = obs.get(r.station)
    lam = dict(zip(o.point, o.lam, strict=True)) if o is not None else {}
    beta = dict(zip(o.point, o.beta, strict=True)) if o is not None else {}
    ang = _angle_fmt(unit)
    cols = [Column(s["c_point"], "text"), Column(s["c_lam"], "angle", ang),
            Column(s["c_beta"], "angle", ang), Column(s["c_x"], "num", num(4)),
            Column(s["c_z"], "num", num(4)), Column(s["c_x0"], "num", num(4)),
            Column(s["c_z0"], "num", num(4)), Column(s["c_vx"], "num", num(1)),
            Column(s["c_vz"], "num", num(1)), Column(s["c_wx"], "num", num(2)),
            Column(s["c_wz"], "num", num(2)), Column(s["c_outlier"], "bool", _yes_no(s)),
            Column(s["c_used"], "bool", _yes_no(s))]
    rows, marks = [], []
    p = r.points
    for rec in p.itertuples(index=False):
        name = str(rec.point)
        rows.append([name, lam.get(name, math.nan), beta.get(name, math.nan), rec.x, rec.z,
                     rec.x0, rec.z0, rec.v_x * 1000, rec.v_z * 1000, rec.w_x, rec.w_z,
                     bool(rec.outlier), bool(rec.used)])
        marks.append("excluded" if not rec.used else "outlier" if rec.outlier else "")
    return Table(s["points"].format(image=st_name), cols, rows,
                 sheet=s["sheet_points"].format(st=r.station), marks=marks)


def _parallax(solution, s) -> Table:
    cols = [Column(s["c_point"], "text"), Column(s["c_p"], "num", num(4)),
            Column(s["c_p0"], "num", num(4)), Column(s["c_vp"], "num", num(1)),
            Column(s["c_used"], "bool", _yes_no(s))]
    rows, marks = [], []
    for rec in solution.parallax.itertuples(index=False):
        rows.append([str(rec.point), rec.p, rec.p0, rec.v_p * 1000, bool(rec.used)])
        marks.append("" if rec.used else "excluded")
    return Table(s["parallax"], cols, rows, sheet=s["sheet_parallax"], marks=marks)


def _skipped(problems, s, lang) -> Table:
    cols = [Column(s["c_station"], "text"), Column(s["c_row"], "text"),
            Column(s["c_point"], "text"), Column(s["c_column"], "text"),
            Column(s["c_message"], "text")]
    rows = [[p.station, str(p.row + 1) if p.row >= 0 else "", p.point, p.column,
             localize(p.message, lang)] for p in problems]
    return Table(s["skipped"], cols, rows, sheet=s["sheet_skipped"])


def build(fieldbook, solution, lang: str = "en", figures: bool = True) -> Report:
    """The whole report; ``figures=False`` skips the plots (the workbook has no use for them)."""
    s = strings(lang)
    lang = "ru" if lang == "ru" else "en"
    unit = fieldbook.settings.angle_unit
    obs, _problems = fieldbook.observations()
    rep = Report(s["title"], lang, s=s)
    rep.blocks += [Heading(s["title"], 1), _header(fieldbook, solution, s)]
    if solution.skipped:
        rep.blocks.append(_skipped(solution.skipped, s, lang))
    for st, r in solution.images.items():
        rep.blocks.append(Heading(s[st]))
        if not r.success:
            rep.blocks.append(Para(s["failed"].format(message=localize(r.message, lang)),
                                   "warning"))
            if r.status != 0:  # not converged still has numbers worth showing; others do not
                continue
        rep.blocks += _orientation(r, unit, s, s[st])
        rep.blocks += plate_blocks(r, s[st], s)  # a scanned plate: interior, predictions
    for st, r in solution.images.items():
        if not r.points.empty:
            rep.blocks.append(_points(obs, r, s[st], s, unit))
    if not solution.parallax.empty:
        rep.blocks.append(_parallax(solution, s))
    from .objects import blocks as object_blocks  # §10, when the book gives both stations

    rep.blocks += object_blocks(solution, lang, figures)
    if figures and solution.images:
        rep.blocks.append(Heading(s["figures"]))
        shown = plots.plot_sample(solution)  # a large book: an even sample, and the plots say so
        rep.blocks += [Figure(s["fig_vectors"],
                              figure_svg(plots.draw_residual_vectors, shown, lang,
                                         plate=fieldbook.settings.plate)),
                       Figure(s["fig_residuals"],
                              figure_svg(plots.draw_residuals_per_point, shown, lang)),
                       Figure(s["fig_angles"], figure_svg(plots.draw_angles, shown, lang,
                                                          unit=unit))]
        if not solution.parallax.empty:
            rep.blocks.append(Figure(s["fig_parallax"],
                                     figure_svg(plots.draw_parallax, shown, lang)))
    rep.blocks.append(Heading(s["method"]))
    for text in METHOD[lang]:
        if text.startswith("FORMULA:"):
            rep.blocks.append(Para(text[len("FORMULA:"):], "formula"))
        else:
            rep.blocks.append(Para(text))
    return rep


from .plate import plate_blocks  # noqa: E402 — it builds on the classes above
