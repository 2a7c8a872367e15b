"""The report's section on the object points (§10): stations, the coordinate catalogue,
the theodolite check and the plan view. Blocks of ``content``, so PDF, HTML and XLSX agree."""

from __future__ import annotations

import io
import math

import matplotlib
from matplotlib.figure import Figure as MplFigure

from app import plots_plan
from core.angles import format_dms
from core.messages import render
from core.vocab import STATIONS

from .content import SVG_FONTTYPE, Column, Figure, Heading, KeyValues, Para, Table, num
from .content import _drop_empty_glyphs as drop_empty_glyphs

PLAN_SIZE = (7.2, 6.2)  # inches: the text width, nearly square for a plan

STRINGS = {
    "en": {"heading": "Object points", "stations": "Stations (projection centres), m",
           "station": "Station {st}: E, N, H", "base": "Base length, m",
           "base_az": "Base azimuth L → R", "curvature": "Curvature and refraction",
           "curv_on": "on, k = {k:g}", "curv_off": "off (local frame)",
           "sigma_note": "σ with the orientation's covariance (total) and from the image "
                         "coordinates alone (image); ellipse: 1σ plan error ellipse, azimuth of "
                         "the major semi-axis; γ: intersection angle.",
           "catalogue": "Coordinate catalogue", "sheet_catalogue": "Catalogue",
           "precision": "Precision: σ from the image coordinates alone, plan error ellipse",
           "sheet_precision": "Precision",
           "theodolite": "Theodolite check: planar intersection of λ_L, λ_R, H from β",
           "sheet_theodolite": "Theodolite check", "plan": "Plan view",
           "c_point": "Point", "c_kind": "Kind", "control": "control", "new": "new",
           "c_E": "E, m", "c_N": "N, m", "c_H": "H, m", "c_sE": "σE, m", "c_sN": "σN, m",
           "c_sH": "σH, m", "c_siE": "σE image, m", "c_siN": "σN image, m",
           "c_siH": "σH image, m", "c_a": "a, m", "c_b": "b, m", "c_az": "az. a, °",
           "c_gamma": "γ, °", "c_note": "Note", "c_d": "distance, m",
           "c_tE": "E theod., m", "c_tN": "N theod., m", "c_tH": "H theod., m"},
    "ru": {"heading": "Точки объекта", "stations": "Станции (центры проекции), м",
           "station": "Станция {st}: E, N, H", "base": "Длина базиса, м",
           "base_az": "Дирекционный угол базиса L → R", "curvature": "Кривизна Земли и рефракция",
           "curv_on": "учитываются, k = {k:g}", "curv_off": "не учитываются (местная система)",
           "sigma_note": "σ с учётом ковариаций ориентирования (полная) и только от ошибок "
                         "координат снимков (снимки); эллипс: средний эллипс ошибок в плане, "
                         "дирекционный угол большой полуоси; γ: угол засечки.",
           "catalogue": "Каталог координат", "sheet_catalogue": "Каталог",
           "precision": "Точность: σ только от координат снимков, эллипс ошибок в плане",
           "sheet_precision": "Точность",
           "theodolite": "Контроль по теодолиту: прямая засечка по λ_L, λ_R, H по β",
           "sheet_theodolite": "Контроль по теодолиту", "plan": "План",
           "c_point": "Точка", "c_kind": "Тип", "control": "опорная", "new": "новая",
           "c_E": "E, м", "c_N": "N, м", "c_H": "H, м", "c_sE": "σE, м", "c_sN": "σN, м",
           "c_sH": "σH, м", "c_siE": "σE снимки, м", "c_siN": "σN снимки, м",
           "c_siH": "σH снимки, м", "c_a": "a, м", "c_b": "b, м", "c_az": "д. у. a, °",
           "c_gamma": "γ, °", "c_note": "Примечание", "c_d": "расхождение, м",
           "c_tE": "E теод., м", "c_tN": "N теод., м", "c_tH": "H теод., м"},
}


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
    s = STRINGS["ru" if lang == "ru" else "en"]
    st = result.stations
    out: list = [Heading(s["heading"])]
    rows = [(s["station"].format(st=k), " ".join(f"{v:.3f}" for v in st[k]), None)
            for k in STATIONS]
    rows += [(s["base"], f"{st.base:.3f}", st.base),
             (s["base_az"], format_dms(st.base_azimuth), st.base_azimuth),
             (s["curvature"], s["curv_on"].format(k=st.k) if st.curvature else s["curv_off"],
              None)]
    out.append(KeyValues(rows, sheet_prefix=s["heading"]))
    if result.message:
        out.append(Para(render(result.message, lang), "warning"))
    out.append(Para(s["sigma_note"]))
    m3, m1 = num(3), num(1)
    cols = [Column(s["c_point"], "text"), Column(s["c_kind"], "text"),
            Column(s["c_E"], "num", m3), Column(s["c_N"], "num", m3),
            Column(s["c_H"], "num", m3), Column(s["c_sE"], "num", m3),
            Column(s["c_sN"], "num", m3), Column(s["c_sH"], "num", m3),
            Column(s["c_gamma"], "num", num(2)), Column(s["c_note"], "text")]
    pcols = [Column(s["c_point"], "text"), Column(s["c_siE"], "num", m3),
             Column(s["c_siN"], "num", m3), Column(s["c_siH"], "num", m3),
             Column(s["c_a"], "num", m3), Column(s["c_b"], "num", m3),
             Column(s["c_az"], "num", m1)]
    cat, prec, marks, theo = [], [], [], []
    for r in result.points.to_dict("records"):
        name = str(r["point"])
        cat.append([name, s.get(r["kind"], r["kind"])]
                   + [float(r[c]) for c in ("E", "N", "H", "sigma_E", "sigma_N", "sigma_H",
                                            "gamma_deg")]
                   + [render(r["message"], lang)])
        prec.append([name] + [float(r[c]) for c in ("sigma_image_E", "sigma_image_N",
                                                    "sigma_image_H", "ellipse_a", "ellipse_b",
                                                    "ellipse_azimuth_deg")])
        marks.append("" if r["status"] == "ok" else "excluded")
        if _finite(float(r["theo_E"])):
            theo.append([name, float(r["theo_E"]), float(r["theo_N"]),
                         float(r["theo_H"]), float(r["theo_d_m"])])
    out.append(Table(s["catalogue"], cols, cat, sheet=s["sheet_catalogue"], marks=marks))
    out.append(Table(s["precision"], pcols, prec, sheet=s["sheet_precision"], marks=marks))
    if theo:
        tcols = [Column(s["c_point"], "text"), Column(s["c_tE"], "num", m3),
                 Column(s["c_tN"], "num", m3), Column(s["c_tH"], "num", m3),
                 Column(s["c_d"], "num", m3)]
        out.append(Table(s["theodolite"], tcols, theo, sheet=s["sheet_theodolite"]))
    if figures:
        out.append(Figure(s["plan"], plan_svg(solution, lang)))
    return out
