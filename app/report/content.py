"""What the report says, as a language-resolved but format-neutral list of blocks
(``app.report.blocks``).

PDF, HTML and XLSX all render the same ``Report``, so the three never disagree. Nothing here
escapes: user text (point names, project fields) is escaped by each renderer.
"""

from __future__ import annotations

import datetime as _dt
import math
from typing import Any

import core
from app import plots
from core.base.angles import format_dms
from core.base.messages import render, text
from core.base.vocab import STATIONS, AngleUnit, Frame
from resources.messages import CATALOGUES

from .blocks import (
    Column,
    Figure,
    Heading,
    KeyValues,
    Para,
    Report,
    Table,
    angle_fmt,
    columns,
    figure_svg,
    num,
    yes_no,
)
from .plate import plate_blocks
from .strings import named


def _header(fb, solution, lang) -> KeyValues:
    rows: list[tuple[str, str, Any]]  # label, text, raw value (KeyValues)
    st = fb.settings
    meta = fb.meta or {}
    rows = [(text("report.project", lang), str(meta.get("name", "")), None),
            (text("report.operator", lang), str(meta.get("operator", "")), None),
            (text("report.date", lang), str(meta.get("date", "")), None),
            (text("report.camera", lang), str(meta.get("camera", "")), None)]
    for key in STATIONS:
        if key in fb.focal:
            f = fb.focal[key]
            shown = num(3)(f) if isinstance(f, (int, float)) else str(f)
            rows.append((text("report.focal", lang, st=key), shown, f))
    rows += [(text("report.model", lang), named("report.model", solution.model, lang),
              solution.model),
             (text("report.frame", lang), named("report.frame", solution.frame, lang),
              solution.frame)]
    from .combined import adjustment_row  # §14: which adjustment was made

    rows.append(adjustment_row(solution, lang))
    if solution.frame == Frame.BASE:
        rows.append((text("report.base_azimuth", lang), format_dms(solution.base_azimuth),
                     solution.base_azimuth))
    um = text("report.um", lang)
    rows += [(text("report.units", lang),
              text("report.units_text", lang, unit=text(f"report.unit.{st.angle_unit}", lang)),
              None),
             (text("report.sigma_apriori", lang),
              f"{st.sigma_xz_um:g} {um}, {st.sigma_dir_arcsec:g}″", None),
             (text("report.version", lang), f"PhotoTheo {core.__version__}", core.__version__),
             (text("report.generated", lang), _dt.datetime.now().strftime("%Y-%m-%d %H:%M"),
              None)]
    return KeyValues(rows)


def _orientation(r, unit, lang, st) -> list:
    """α, ω, κ with σ, then σ0, χ², iterations, convergence and the correlations."""
    columns_ = [Column(text("report.angle", lang), "text"),
                Column(text("report.value_dms", lang), "angle", format_dms)]
    if unit != AngleUnit.DMS:
        shown_in = text("report.value_unit", lang, unit=text(f"report.unit.{unit}", lang))
        columns_.append(Column(shown_in, "angle", angle_fmt(unit)))
    columns_.append(Column(text("report.sigma", lang), "num", num(2)))
    rows = []
    for key, value in (("alpha", r.alpha_deg), ("omega", r.omega_deg), ("kappa", r.kappa_deg)):
        sigma = r.sigma_arcsec.get(key)
        row = [text(f"report.angle.{key}", lang), value]
        row += [value] if unit != AngleUnit.DMS else []
        rows.append(row + [sigma if sigma is not None else text("report.fixed", lang)])
    columns_[-1].fmt = lambda v: v if isinstance(v, str) else num(2)(v)
    blocks: list = [Table(f"{text('report.orientation', lang)}, {st}", columns_, rows,
                          role="orientation", station=r.station)]
    if r.chi2 is not None:
        chi = text("report.chi2_text", lang, t=r.chi2.statistic, lo=r.chi2.lower,
                   hi=r.chi2.upper, verdict=named("report.verdict", r.chi2.verdict, lang))
    else:
        chi = text("report.chi2_none", lang)
    outl = ", ".join(r.outliers) or text("report.none", lang)
    um = text("report.um", lang)
    status = text("report.converged" if r.converged else "report.not_converged", lang)
    blocks.append(KeyValues([
        (text("report.status", lang), status, r.converged),
        (text("report.iterations", lang), str(r.iterations), r.iterations),
        (text("report.sigma0", lang), f"{r.sigma0_mm * 1000:.2f} {um} ({r.dof})",
         r.sigma0_mm * 1000),
        (text("report.chi2", lang), chi, r.chi2.statistic if r.chi2 else None),
        (text("report.cond", lang), f"{r.cond:.3g}", r.cond),
        (text("report.outliers", lang), outl, None)], sheet_prefix=r.station))
    names = [text(f"report.angle.{k}", lang) for k in ("alpha", "omega", "kappa")
             if r.sigma_arcsec.get(k) is not None]
    if r.corr.size and len(names) == r.corr.shape[0]:
        corr_cols = [Column("", "text")] + [Column(n, "num", num(3)) for n in names]
        corr_rows = [[n] + [float(v) for v in row] for n, row in zip(names, r.corr, strict=True)]
        blocks.append(Table(f"{text('report.corr', lang)}, {st}", corr_cols, corr_rows,
                            role="corr", station=r.station))
    return blocks


def _points(obs, r, st_name, lang, unit) -> Table:
    o = obs.get(r.station)
    lam = dict(zip(o.point, o.lam, strict=True)) if o is not None else {}
    beta = dict(zip(o.point, o.beta, strict=True)) if o is not None else {}
    ang = angle_fmt(unit)
    cols = columns(lang, ("report.c_point", "text"), ("report.c_lam", "angle", ang),
                   ("report.c_beta", "angle", ang), ("report.c_x", "num", num(4)),
                   ("report.c_z", "num", num(4)), ("report.c_x0", "num", num(4)),
                   ("report.c_z0", "num", num(4)), ("report.c_vx", "num", num(1)),
                   ("report.c_vz", "num", num(1)), ("report.c_wx", "num", num(2)),
                   ("report.c_wz", "num", num(2)), ("report.c_outlier", "bool", yes_no(lang)),
                   ("report.c_used", "bool", yes_no(lang)))
    rows, marks = [], []
    p = r.points
    for name, x, z, x0, z0, vx, vz, wx, wz, outlier, used in zip(*(a.tolist() for a in (
            p.point, p.x, p.z, p.x0, p.z0, p.v_x, p.v_z, p.w_x, p.w_z, p.outlier, p.used)),
            strict=True):
        name = str(name)
        rows.append([name, lam.get(name, math.nan), beta.get(name, math.nan), x, z, x0, z0,
                     vx * 1000, vz * 1000, wx, wz, bool(outlier), bool(used)])
        marks.append("excluded" if not used else "outlier" if outlier else "")
    return Table(text("report.points", lang, image=st_name), cols, rows,
                 sheet=text("report.sheet_points", lang, st=r.station), marks=marks)


def _parallax(solution, lang) -> Table:
    cols = columns(lang, ("report.c_point", "text"), ("report.c_p", "num", num(4)),
                   ("report.c_p0", "num", num(4)), ("report.c_vp", "num", num(1)),
                   ("report.c_used", "bool", yes_no(lang)))
    rows, marks = [], []
    t = solution.parallax
    for name, p, p0, v_p, used in zip(*(a.tolist() for a in (t.point, t.p, t.p0, t.v_p,
                                                               t.used)), strict=True):
        rows.append([str(name), p, p0, v_p * 1000, bool(used)])
        marks.append("" if used else "excluded")
    return Table(text("report.parallax", lang), cols, rows,
                 sheet=text("report.sheet_parallax", lang), marks=marks)


def _skipped(problems, lang) -> Table:
    cols = columns(lang, ("report.c_station", "text"), ("report.c_row", "text"),
                   ("report.c_point", "text"), ("report.c_column", "text"),
                   ("report.c_message", "text"))
    rows = [[p.station, str(p.row + 1) if p.row >= 0 else "", p.point, p.column,
             render(p.message, lang)] for p in problems]
    return Table(text("report.skipped", lang), cols, rows,
                 sheet=text("report.sheet_skipped", lang))


# The method in a few paragraphs; formulas are plain text so every format shows them alike.
METHOD = (("report.method.what", "text"), ("report.method.formulas", "formula"),
          ("report.method.start", "text"), ("report.method.misprints", "text"))


def build(fieldbook, solution, lang: str = "en", figures: bool = True) -> Report:
    """The whole report; ``figures=False`` skips the plots (the workbook has no use for them)."""
    lang = lang if lang in CATALOGUES else "en"
    unit = fieldbook.settings.angle_unit
    obs, _problems = fieldbook.observations()
    title = text("report.title", lang)
    rep = Report(title, lang)
    rep.blocks += [Heading(title, 1), _header(fieldbook, solution, lang)]
    if solution.skipped:
        rep.blocks.append(_skipped(solution.skipped, lang))
    for st, r in solution.images.items():
        image = text(f"report.image.{st}", lang)
        rep.blocks.append(Heading(image))
        if not r.success:
            rep.blocks.append(Para(text("report.failed", lang,
                                        message=render(r.message, lang)), "warning"))
            if r.status != 0:  # not converged still has numbers worth showing; others do not
                continue
        rep.blocks += _orientation(r, unit, lang, image)
        rep.blocks += plate_blocks(r, image, lang)  # a scanned plate: interior, predictions
    for st, r in solution.images.items():
        if len(r.points):
            rep.blocks.append(_points(obs, r, text(f"report.image.{st}", lang), lang, unit))
    if len(solution.parallax):
        rep.blocks.append(_parallax(solution, lang))
    from .objects import blocks as object_blocks  # §10, when the book gives both stations

    rep.blocks += object_blocks(solution, lang, figures)
    from .combined import blocks as combined_blocks  # §14, when adjusted together

    rep.blocks += combined_blocks(solution, lang)
    from .surface import blocks as surface_blocks  # §15, when a surface was computed

    rep.blocks += surface_blocks(solution, lang, figures)
    if figures and solution.images:
        rep.blocks.append(Heading(text("report.figures", lang)))
        shown = plots.plot_sample(solution)  # a large book: an even sample, and the plots say so
        rep.blocks += [Figure(text("report.fig_vectors", lang),
                              figure_svg(plots.draw_residual_vectors, shown, lang,
                                         plate=fieldbook.settings.plate)),
                       Figure(text("report.fig_residuals", lang),
                              figure_svg(plots.draw_residuals_per_point, shown, lang)),
                       Figure(text("report.fig_angles", lang),
                              figure_svg(plots.draw_angles, shown, lang, unit=unit))]
        if len(solution.parallax):
            rep.blocks.append(Figure(text("report.fig_parallax", lang),
                                     figure_svg(plots.draw_parallax, shown, lang)))
    rep.blocks.append(Heading(text("report.method", lang)))
    rep.blocks += [Para(text(code, lang), kind) for code, kind in METHOD]
    return rep


