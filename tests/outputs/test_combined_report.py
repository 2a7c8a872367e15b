"""The report of a combined adjustment (§14): which adjustment, σ0, groups, the directions."""

from __future__ import annotations

import openpyxl
import pytest

from app.report import export
from core.run.pipeline import solve_fieldbook
from tests.synthetic.synth_objects import objects_pair


@pytest.fixture(scope="module")
def survey():
    fb, _ = objects_pair(2, n_new=8)
    fb.settings.adjustment = "combined"
    sol = solve_fieldbook(fb)
    assert sol.combined is not None
    return fb, sol


def test_html_names_the_adjustment_and_shows_the_directions(survey, tmp_path):
    fb, sol = survey
    out = tmp_path / "r.html"
    export(out, fb, sol)
    html = out.read_text(encoding="utf-8")
    assert "combined (both images" in html and "Combined adjustment" in html
    assert "Residuals of the directions at station L" in html and "v_λ, ″" in html
    c1 = sol.images["R"].points
    i = c1.point.tolist().index("C1")
    assert f"{float(c1.v_lambda_arcsec[i]):.2f}" in html
    assert f"{sol.combined.fit.sigma0:.3f}" in html


def test_separate_report_says_separate(tmp_path):
    fb, _ = objects_pair(2, n_new=2)
    out = tmp_path / "r.html"
    export(out, fb, solve_fieldbook(fb), lang="ru")
    html = out.read_text(encoding="utf-8")
    assert "раздельное" in html and "Совместное уравнивание" not in html


def test_xlsx_has_a_sheet_of_directions_per_station(survey, tmp_path):
    fb, sol = survey
    out = tmp_path / "r.xlsx"
    export(out, fb, sol)
    wb = openpyxl.load_workbook(out)
    assert {"Directions L", "Directions R"} <= set(wb.sheetnames)
    ws = wb["Directions L"]
    values = [c.value for c in next(ws.iter_rows(min_row=2, max_row=2))]
    assert isinstance(values[1], float)
