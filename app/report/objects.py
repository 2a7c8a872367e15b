"""The report's section on the object points (§10): stations, the coordinate catalogue,
the theodolite check and the plan view. Blocks of ``content``, so PDF, HTML and XLSX agree."""

from __future__ import annotations

import io
import math

import matplotlib
from matplotlib.figure import Figure as MplFigure

from app import plots_plan
from core.base.angles import format_dms
from core.base.messages import render, text
from core.base.vocab import POINT_OK, STATIONS

from .blocks import (
    SVG_FONTTYPE,
    Figure,
    Heading,
    KeyValues,
    Para,
    Table,
    columns,
    drop_empty_glyphs,
    num,
)
from .strings import named

PLAN_SIZE = (7.2, 6.2)  # inches: the text width, nearly square for a plan

def plan_svg(solution, lang: str) -> bytes:
    fig = MplFigure(figsize=PLAN_SIZE)
    plots_plan.draw_plan(fig, solution, lang=lang)
    fig.subplots_adjust(left=0.1, right=0.98, top=0.92, bottom=0.08)
    buf = io.BytesIO()
    with matplotlib.rc_context({"svg.fonttype": SVG_FONTTYPE, "svg.hashsalt": "phototheo"}):
        fig.savefig(buf, format="svg", metadata={"Date": None})
    return drop_empty_glyphs(buf.getvalue())


def _finite(v) -> bool:
    return v is not None and isinstance(v, float) and math.isfinite(v)


def blocks(solution, lang: str = "en", figures: bool = True) -> list:
    """The section, or nothing when the book does not give both stations."""
    result = getattr(solution, "objects", None)
    if result is None:
        return []
    st = result.stations
    heading = text("report.objects.heading", lang)
    out: list = [Heading(heading)]
    rows = [(text("report.objects.station", lang, st=k), " ".join(f"{v:.3f}" for v in st[k]),
             None) for k in STATIONS]
    curvature = (text("report.objects.curv_on", lang, k=st.k) if st.curvature
                 else text("report.objects.curv_off", lang))
    rows += [(text("report.objects.base", lang), f"{st.base:.3f}", st.base),
             (text("report.objects.base_az", lang), format_dms(st.base_azimuth),
              st.base_azimuth),
             (text("report.objects.curvature", lang), curvature, None)]
    out.append(KeyValues(rows, sheet_prefix=heading))
    if result.message:
        out.append(Para(render(result.message, lang), "warning"))
    out.append(Para(text("report.objects.sigma_note", lang)))
    m3, m1 = num(3), num(1)
    cols = columns(lang, ("report.objects.c_point", "text"), ("report.objects.c_kind", "text"),
                   ("report.objects.c_E", "num", m3), ("report.objects.c_N", "num", m3),
                   ("report.objects.c_H", "num", m3), ("report.objects.c_sE", "num", m3),
                   ("report.objects.c_sN", "num", m3), ("report.objects.c_sH", "num", m3),
                   ("report.objects.c_gamma", "num", num(2)),
                   ("report.objects.c_note", "text"))
    pcols = columns(lang, ("report.objects.c_point", "text"),
                    ("report.objects.c_siE", "num", m3), ("report.objects.c_siN", "num", m3),
                    ("report.objects.c_siH", "num", m3), ("report.objects.c_a", "num", m3),
                    ("report.objects.c_b", "num", m3), ("report.objects.c_az", "num", m1))
    cat, prec, marks, theo = [], [], [], []
    for r in result.points.records():
        name = str(r["point"])
        cat.append([name, named("report.objects.kind", r["kind"], lang)]
                   + [float(r[c]) for c in ("E", "N", "H", "sigma_E", "sigma_N", "sigma_H",
                                            "gamma_deg")]
                   + [render(r["message"], lang)])
        prec.append([name] + [float(r[c]) for c in ("sigma_image_E", "sigma_image_N",
                                                    "sigma_image_H", "ellipse_a", "ellipse_b",
                                                    "ellipse_azimuth_deg")])
        marks.append("" if r["status"] == POINT_OK else "excluded")
        if _finite(float(r["theo_E"])):
            theo.append([name, float(r["theo_E"]), float(r["theo_N"]),
                         float(r["theo_H"]), float(r["theo_d_m"])])
    out.append(Table(text("report.objects.catalogue", lang), cols, cat,
                     sheet=text("report.objects.sheet_catalogue", lang), marks=marks))
    out.append(Table(text("report.objects.precision", lang), pcols, prec,
                     sheet=text("report.objects.sheet_precision", lang), marks=marks))
    if theo:
        tcols = columns(lang, ("report.objects.c_point", "text"),
                        ("report.objects.c_tE", "num", m3), ("report.objects.c_tN", "num", m3),
                        ("report.objects.c_tH", "num", m3), ("report.objects.c_d", "num", m3))
        out.append(Table(text("report.objects.theodolite", lang), tcols, theo,
                         sheet=text("report.objects.sheet_theodolite", lang)))
    if figures:
        out.append(Figure(text("report.objects.plan", lang), plan_svg(solution, lang)))
    return out
