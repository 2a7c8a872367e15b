"""The report of a scanned pair (§9): interior orientation and predicted points."""

from __future__ import annotations

import re

import openpyxl
import pytest

from app.report import export
from app.report.content import Table, build
from core.run import io
from core.run.pipeline import solve_fieldbook
from resources import samples

SCANNED = io.Path(samples.__file__).parent / "scanned_pair.csv"


@pytest.fixture(scope="module")
def solved():
    fb = io.load(SCANNED)
    return fb, solve_fieldbook(fb)


@pytest.mark.parametrize("lang,title", [("en", "Interior orientation"),
                                        ("ru", "Внутреннее ориентирование")])
def test_report_holds_the_marks_and_the_predictions(solved, lang, title):
    fb, sol = solved
    rep = build(fb, sol, lang, figures=False)
    tables = [b for b in rep.blocks if isinstance(b, Table)]
    marks = [t for t in tables if t.title.startswith(title)]
    assert len(marks) == 2 and [r[0] for r in marks[0].rows] == [f"F{i}" for i in range(1, 9)]
    ior = sol.images["L"].interior
    assert marks[0].rows[0][1] == pytest.approx(ior.residuals_um[0, 0])
    predicted = [t for t in tables if t.sheet.startswith(("Predicted", "Предвычисленные"))]
    assert [[r[0] for r in t.rows] for t in predicted] == [["11", "12"], ["12"]]
    row = predicted[1].rows[0]
    p = sol.images["R"].points.to_frame().set_index("point").loc["12"]
    assert row[5] == pytest.approx(p["u0"]) and row[3] == pytest.approx(p["sigma_x0"] * 1000)


def test_html_report_of_a_scanned_pair(solved, tmp_path):
    fb, sol = solved
    export(tmp_path / "r.html", fb, sol, lang="en")
    text = (tmp_path / "r.html").read_text(encoding="utf-8")
    assert "residuals at the fiducial marks" in text and "Predicted positions" in text
    paths = re.findall(r"<path\b[^>]*>", text)
    assert paths and all(" d=" in p for p in paths)  # a path without data: QtSvg refuses it


def test_xlsx_has_the_fiducial_and_predicted_sheets(solved, tmp_path):
    fb, sol = solved
    export(tmp_path / "r.xlsx", fb, sol, lang="en")
    wb = openpyxl.load_workbook(tmp_path / "r.xlsx")
    assert {"Fiducials L", "Fiducials R", "Predicted L", "Predicted R"} <= set(wb.sheetnames)
    assert isinstance(wb["Fiducials L"].cell(2, 2).value, float)
