"""The report's object-point section: catalogue, theodolite check and plan in PDF, HTML, XLSX."""

from __future__ import annotations

import re

import openpyxl
import pypdf
import pytest

from app.report import export
from core.run.pipeline import solve_fieldbook
from tests.synthetic.synth_objects import objects_pair


@pytest.fixture(scope="module")
def survey():
    fb, _ = objects_pair(1)
    sol = solve_fieldbook(fb)
    assert sol.objects is not None
    return fb, sol


def test_html_has_catalogue_theodolite_check_and_plan(survey, tmp_path):
    fb, sol = survey
    out = tmp_path / "r.html"
    export(out, fb, sol)
    html = out.read_text(encoding="utf-8")
    assert "Coordinate catalogue" in html and "Theodolite check" in html and "Plan view" in html
    pts = sol.objects.points.to_frame().set_index("point")
    for name in pts.index:
        assert f">{name}<" in html
    assert f"{pts.loc['P3', 'E']:.3f}" in html and f"{pts.loc['C2', 'sigma_N']:.3f}" in html
    assert html.count("<svg") == 5  # four orientation plots and the plan


def test_xlsx_catalogue_keeps_numbers(survey, tmp_path):
    fb, sol = survey
    out = tmp_path / "r.xlsx"
    export(out, fb, sol, lang="ru")
    wb = openpyxl.load_workbook(out)
    assert "Каталог" in wb.sheetnames and "Контроль по теодолиту" in wb.sheetnames
    ws = wb["Каталог"]
    header = [c.value for c in ws[1]]
    assert header[:5] == ["Точка", "Тип", "E, м", "N, м", "H, м"]
    rows = {r[0]: r for r in ws.iter_rows(min_row=2, values_only=True)}
    pts = sol.objects.points.to_frame().set_index("point")
    assert rows["P1"][1] == "новая" and rows["C1"][1] == "опорная"
    assert rows["P1"][2] == pytest.approx(pts.loc["P1", "E"], abs=1e-9)


def test_pdf_has_the_section(qapp, survey, tmp_path):
    fb, sol = survey
    out = tmp_path / "r.pdf"
    export(out, fb, sol)
    text = " ".join(re.sub(r"\s+", " ", p.extract_text()) for p in
                    pypdf.PdfReader(str(out)).pages)
    assert "Object points" in text and "Coordinate catalogue" in text
    assert "P5" in text
