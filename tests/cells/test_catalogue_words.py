"""The plots' and the report's words come from the message catalogues, and only from there.

tests/cells/test_catalogue.py checks the codes written in ``msg(…)``/``text(…)`` calls; the plots
and the report also write codes in column specs and build some from a value (``f"report.unit.{u}"``,
``named("report.model", model, lang)``). Here: every such literal code exists, every value a
built code can be made from has its code (so no family lacks a member), no code of these
sections is left unused, and a report in English and in Russian says the words of the paper.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from app.plots import _STYLE
from app.report.content import Heading, KeyValues, Para, Table, build
from app.report.strings import named
from core.base.messages import text
from core.base.vocab import FRAMES, MODELS, STATIONS, UNITS
from core.photo.interior import MODELS as INTERIOR_MODELS
from core.photo.stats import ChiSquareTest
from core.run.pipeline import solve_fieldbook
from resources.messages import CATALOGUES, ENGLISH
from tests.synthetic.synth import synthetic_pair

ROOT = Path(__file__).resolve().parents[2]
SECTIONS = ("plot", "plan", "report")
_LITERAL = re.compile(r"""(?<![\w{])["']((?:plot|plan|report)\.[\w.]+)["']""")
_BUILT = re.compile(r"""f["']((?:plot|plan|report)\.[\w.]*)\{""")
_NAMED = re.compile(r"""named\(\s*["']([\w.]+)["']""")


def _sources() -> str:
    return "\n".join(p.read_text(encoding="utf-8") for p in (ROOT / "app").rglob("*.py"))


def _codes_of_sections() -> set[str]:
    return {c for c in ENGLISH if c.split(".")[0] in SECTIONS}


def test_every_literal_code_of_the_plots_and_the_report_is_in_the_catalogue():
    src = _sources()
    found = set(_LITERAL.findall(src))
    assert len(found) > 150  # the scan does see the column specs, not only text(…) calls
    families = set(_NAMED.findall(src))  # named("report.model", …): a family, not a code
    assert sorted(found - set(ENGLISH) - families) == []


def test_no_code_of_the_plots_and_the_report_is_unused():
    src = _sources()
    used = set(_LITERAL.findall(src))
    families = set(_BUILT.findall(src)) | {f"{p}." for p in _NAMED.findall(src)}
    unused = [c for c in _codes_of_sections()
              if c not in used and not any(c.startswith(f) for f in families)]
    assert unused == []


def _verdicts() -> set[str]:
    lo, hi = 10.0, 30.0
    return {ChiSquareTest(t, 20, lo, hi).verdict for t in (5.0, 20.0, 40.0)}


# Each family of built codes and every value it is built from (from the vocabulary, not retyped).
FAMILIES = {
    "plot.image": STATIONS,
    "plot.kind": tuple(_STYLE),
    "plan.kind": ("control", "new"),  # core.solve.objects' kinds; see the solved survey below
    "report.image": STATIONS,
    "report.model": MODELS,
    "report.frame": FRAMES,
    "report.unit": UNITS,
    "report.angle": ("alpha", "omega", "kappa"),
    "report.verdict": tuple(sorted(_verdicts())),
    "report.interior": INTERIOR_MODELS,
    "report.objects.kind": ("control", "new"),
}


@pytest.mark.parametrize("family", sorted(FAMILIES))
def test_every_family_of_built_codes_is_complete(family):
    values = FAMILIES[family]
    assert values
    missing = [v for v in values if f"{family}.{str(v).replace(' ', '_')}" not in ENGLISH]
    assert missing == []
    for lang in set(CATALOGUES) - {"en"}:  # translated: words of its own, not the bare value
        assert [v for v in values if named(family, v, lang) == str(v)] == []


def test_the_families_cover_the_values_the_code_really_makes():
    assert len(_verdicts()) == 3  # accepted, σ₀ too small, σ₀ too large
    fb, _ = synthetic_pair(3, n=8)
    sol = solve_fieldbook(fb)
    assert set(sol.images) <= set(STATIONS)
    for r in sol.images.values():
        assert set(r.sigma_arcsec) <= set(FAMILIES["report.angle"])


def test_the_objects_kinds_are_a_family():
    from tests.synthetic.synth_objects import objects_pair

    fb, _ = objects_pair(1)
    kinds = set(solve_fieldbook(fb).objects.points.kind)
    assert kinds == set(FAMILIES["plan.kind"]) == set(FAMILIES["report.objects.kind"])


def test_a_value_the_catalogue_does_not_name_is_shown_as_given():
    assert named("report.model", "general", "ru") == "общий случай (α, ω, κ)"
    assert named("report.verdict", "sigma0 too small", "ru") == "σ₀ слишком мала"
    assert named("report.model", "helical", "ru") == "helical"
    assert text("plot.image.R", "xx") == "right image"  # an unknown language: English


def _words(rep) -> str:
    out = []
    for b in rep.blocks:
        if isinstance(b, (Heading, Para)):
            out.append(b.text)
        elif isinstance(b, KeyValues):
            out += [f"{label}: {shown}" for label, shown, _raw in b.rows]
        elif isinstance(b, Table):
            out += [b.title, b.sheet] + [c.header for c in b.columns]
            out += [c.fmt(v) for row in b.rows for c, v in zip(b.columns, row, strict=True)
                    if c.kind in ("bool", "text")]
    return "\n".join(out)


@pytest.fixture(scope="module")
def solved():
    fb, _ = synthetic_pair(3, n=12)
    fb.settings.angle_unit = "gon"
    return fb, solve_fieldbook(fb)


# Phrases of the report as it read before its words moved into the catalogues.
PHRASES = {
    "en": ["Orientation report", "Model: general (α, ω, κ)", "Frame: azimuth (λ, α from north)",
           "Units: angles gon; image coordinates mm; residuals µm; σ of angles ″",
           "Exterior orientation, Left image (L)", "Value (gon)", "Status: converged",
           "Points, Right image (R)", "Points R", "Longitudinal parallax", "v_p, µm",
           "Correlation matrix, Right image (R)", "N_i = a_i sin λ + b_i cos λ + c_i tg β",
           "Misprints of the paper, corrected here"],
    "ru": ["Отчёт об ориентировании снимков", "Модель: общий случай (α, ω, κ)",
           "Система координат: дирекционная (λ, α от севера)",
           "Единицы: углы — гоны; координаты на снимке — мм; поправки — мкм; σ углов — ″",
           "Элементы внешнего ориентирования, Левый снимок (L)", "Значение (гоны)",
           "Состояние: сошлось", "Точки, Правый снимок (R)", "Точки R", "Продольный параллакс",
           "v_p, мкм", "Корреляционная матрица, Правый снимок (R)",
           "N_i = a_i sin λ + b_i cos λ + c_i tg β", "Опечатки статьи, исправленные здесь"],
}


@pytest.mark.parametrize("lang", sorted(PHRASES))
def test_a_report_says_the_words_of_its_language(solved, lang):
    fb, sol = solved
    words = _words(build(fb, sol, lang, figures=False))
    assert [p for p in PHRASES[lang] if p not in words] == []
    other = "ru" if lang == "en" else "en"
    said_elsewhere = [p for p in PHRASES[other] if p in words and p not in PHRASES[lang]]
    assert said_elsewhere == []  # no word of the other language slipped in
    formula = [b for b in build(fb, sol, lang, figures=False).blocks
               if isinstance(b, Para) and b.kind == "formula"]
    assert len(formula) == 1 and formula[0].text.startswith("N_i = ")


def test_the_workbook_formats_numbers_alike_in_every_language(solved, tmp_path):
    import openpyxl

    from app.report import export

    fb, sol = solved
    formats = {}
    for lang in ("en", "ru"):
        export(tmp_path / f"{lang}.xlsx", fb, sol, lang)
        wb = openpyxl.load_workbook(tmp_path / f"{lang}.xlsx")
        formats[lang] = [[c.number_format for c in row] for ws in wb.worksheets
                         for row in ws.iter_rows()]
        points = wb.worksheets[[ws.title for ws in wb.worksheets].index(
            text("report.sheet_points", lang, st="L"))]
        heads = [c.value for c in points[1]]
        x = heads.index(text("report.c_x", lang)) + 1
        v = heads.index(text("report.c_vx", lang)) + 1
        assert points.cell(2, x).number_format == "0.0000"  # mm: 0.1 µm kept
        assert points.cell(2, v).number_format == "0.00"
    assert formats["en"] == formats["ru"]
