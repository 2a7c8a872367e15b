"""The orientation report: PDF text and pages, HTML with SVG, XLSX cells, hostile point names."""

from __future__ import annotations

import os
import re
import subprocess
import sys
import zipfile
from html.parser import HTMLParser
from pathlib import Path

import openpyxl
import pypdf
import pytest

from app.report import export
from core.base.angles import format_dms
from core.base.errors import PhotoTheoError
from core.run.pipeline import solve_fieldbook
from tests.synthetic.synth import synthetic_pair

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = "<script>alert(1)</script>"
FORMULA = '=HYPERLINK("http://evil.example","click")'


def _book(n=12, seed=3, model="general", names=None):
    fb, _ = synthetic_pair(seed, n=n, model=model)
    names = names or {}
    for table in fb.stations.values():
        table.set_column("point", [names.get(p, f"T{int(p):03d}") for p in table.cells("point")])
    fb.meta["name"] = "Quarry face, Кировск"
    return fb


@pytest.fixture(scope="module")
def solved():
    fb = _book()
    sol = solve_fieldbook(fb)
    assert sol.success
    return fb, sol


@pytest.fixture(scope="module")
def hostile():
    fb = _book(names={"2": SCRIPT, "4": FORMULA, "6": "+1-2", "7": "@SUM(A1)"})
    sol = solve_fieldbook(fb)
    assert sol.success
    return fb, sol


def _pdf_pages(path):
    # pypdf gives some spaces as tabs or newlines: compare words, not layout.
    return [re.sub(r"\s+", " ", p.extract_text()) for p in pypdf.PdfReader(str(path)).pages]


def test_pdf_holds_every_point_and_the_angles_in_dms(qapp, solved, tmp_path):
    fb, sol = solved
    out = tmp_path / "r.pdf"
    export(out, fb, sol)
    text = "\n".join(_pdf_pages(out))
    for table in fb.stations.values():
        for name in table.cells("point"):
            assert name in text
    for r in sol.images.values():
        for value in (r.alpha_deg, r.omega_deg, r.kappa_deg):
            assert format_dms(value) in text
        assert f"{r.sigma_arcsec['alpha']:.2f}" in text
    assert "Page 1 of" in text and "Quarry face, Кировск" in text
    assert "− f sin κ" in text  # the corrected misprint is stated


def test_pdf_embeds_its_fonts_and_is_russian_when_asked(qapp, solved, tmp_path):
    fb, sol = solved
    out = tmp_path / "r.pdf"
    export(out, fb, sol, lang="ru")
    reader = pypdf.PdfReader(str(out))
    text = " ".join(_pdf_pages(out))
    assert "Левый снимок" in text and "Элементы внешнего ориентирования" in text
    assert "Страница 1 из" in text
    fonts = []
    for page in reader.pages:
        for font in page["/Resources"].get("/Font", {}).values():
            font = font.get_object()
            for desc in font.get("/DescendantFonts", [font]):
                fd = desc.get_object().get("/FontDescriptor")
                if fd is not None:
                    fonts.append(fd.get_object())
    assert fonts and all("/FontFile2" in fd or "/FontFile3" in fd for fd in fonts)
    assert any("DejaVu" in str(fd["/FontName"]) for fd in fonts)


def test_a_200_point_book_spans_pages_with_repeated_table_headers(qapp, tmp_path):
    fb = _book(n=200, seed=5)
    sol = solve_fieldbook(fb)
    out = tmp_path / "big.pdf"
    export(out, fb, sol)
    pages = _pdf_pages(out)
    assert len(pages) >= 8
    point_pages = [t for t in pages if "T150" in t or "T050" in t or "T199" in t]
    assert point_pages
    plots = ("Residual vectors on the image frames", "Residuals v_x, v_z per point",
             "Parallax residuals")  # plot pages name the points too, in their labels
    with_rows = [t for t in pages if sum(f"T{i:03d}" in t for i in range(1, 201)) > 20
                 and not any(p in t for p in plots)]
    assert len(with_rows) >= 4
    for t in with_rows:  # every page of a long table starts with its header row again
        assert "x°, mm" in t or "p°, mm" in t
    assert f"Page {len(pages)} of {len(pages)}" in pages[-1]


class _Tags(HTMLParser):
    def __init__(self):
        super().__init__()
        self.tags, self.data, self.links = [], [], []

    def handle_starttag(self, tag, attrs):
        self.tags.append(tag)
        self.links += [v for k, v in attrs if k in ("src", "href", "xlink:href")]

    def handle_data(self, data):
        self.data.append(data)


def test_html_parses_is_self_contained_and_holds_svg(solved, tmp_path):
    fb, sol = solved
    out = tmp_path / "r.html"
    export(out, fb, sol)
    text = out.read_text(encoding="utf-8")
    parser = _Tags()
    parser.feed(text)
    assert parser.tags.count("svg") >= 4  # vectors, residuals, angles, parallax
    assert "<?xml" not in text and "<!DOCTYPE svg" not in text
    assert all(link.startswith("#") for link in parser.links)  # nothing fetched from elsewhere
    assert "<link" not in text
    data = "".join(parser.data)
    assert format_dms(sol.images["R"].alpha_deg) in data and "T012" in data


def test_hostile_names_stay_inert_in_html(hostile, tmp_path):
    fb, sol = hostile
    out = tmp_path / "h.htm"
    export(out, fb, sol)
    parser = _Tags()
    parser.feed(out.read_text(encoding="utf-8"))
    assert "script" not in parser.tags
    data = "".join(parser.data)
    assert SCRIPT in data and FORMULA in data  # shown as the text it is


def test_hostile_names_stay_inert_in_pdf(qapp, hostile, tmp_path):
    fb, sol = hostile
    out = tmp_path / "h.pdf"
    export(out, fb, sol)
    text = "".join(_pdf_pages(out))
    assert SCRIPT in text


def test_xlsx_sheets_numbers_and_neutralised_formulas(hostile, tmp_path):
    fb, sol = hostile
    out = tmp_path / "h.xlsx"
    export(out, fb, sol)
    wb = openpyxl.load_workbook(out)
    assert {"Summary", "Points L", "Points R", "Parallax", "Correlation"} <= set(wb.sheetnames)
    ws = wb["Points L"]
    header = [c.value for c in ws[1]]
    assert header[:3] == ["Point", "λ, °", "β, °"] and "v_x, µm" in header
    rows = {r[0].value: r for r in ws.iter_rows(min_row=2)}
    for name in (SCRIPT, FORMULA, "+1-2", "@SUM(A1)"):
        cell = rows[name][0]
        assert cell.data_type == "s" and cell.value == name
    for name in (FORMULA, "+1-2", "@SUM(A1)"):
        assert rows[name][0].quotePrefix
    first = next(iter(rows.values()))
    assert all(isinstance(c.value, float) for c in first[1:11])  # λ … w_z are numbers
    assert isinstance(first[12].value, bool)
    with zipfile.ZipFile(out) as z:  # no formula anywhere in the workbook
        for name in z.namelist():
            if name.startswith("xl/worksheets/"):
                assert b"<f>" not in z.read(name) and b"<f " not in z.read(name)
    summary = {(r[0].value, r[1].value): r[2].value for r in wb["Summary"].iter_rows(min_row=2)}
    assert summary[("L", "α, °")] == pytest.approx(sol.images["L"].alpha_deg, abs=1e-9)
    assert summary[("L", "σ α, ″")] == pytest.approx(sol.images["L"].sigma_arcsec["alpha"])


def test_unknown_suffix_is_a_one_line_error(solved, tmp_path):
    fb, sol = solved
    with pytest.raises(PhotoTheoError) as exc:
        export(tmp_path / "r.docx", fb, sol)
    assert "\n" not in str(exc.value) and ".docx" in str(exc.value)


def test_unwritable_path_is_a_photo_theo_error(solved, tmp_path):
    fb, sol = solved
    with pytest.raises(PhotoTheoError):
        export(tmp_path / "no" / "such" / "dir" / "r.html", fb, sol)


def test_failed_and_convergent_solutions_still_report(qapp, tmp_path):
    fb = _book()
    fb.stations["R"] = fb.stations["R"].take([0])
    sol = solve_fieldbook(fb)
    assert not sol.images["R"].success
    export(tmp_path / "f.pdf", fb, sol)
    export(tmp_path / "f.html", fb, sol)
    export(tmp_path / "f.xlsx", fb, sol)
    text = "".join(_pdf_pages(tmp_path / "f.pdf"))
    assert sol.images["R"].message[:30] in text.replace("\n", " ")
    fb = _book(model="convergent")
    sol = solve_fieldbook(fb)
    export(tmp_path / "c.html", fb, sol)
    assert "fixed (model)" in (tmp_path / "c.html").read_text(encoding="utf-8")


def test_pdf_from_a_headless_process_without_qt_platform(tmp_path):
    """The command line has no QApplication and maybe no QT_QPA_PLATFORM: export makes its own."""
    out = tmp_path / "cli.pdf"
    code = ("from tests.synthetic.synth import synthetic_pair;"
            "from core.run.pipeline import solve_fieldbook; from app.report import export;"
            "fb, _ = synthetic_pair(1, n=6);"
            f"export({str(out)!r}, fb, solve_fieldbook(fb))")
    env = {k: v for k, v in os.environ.items() if k not in ("QT_QPA_PLATFORM", "DISPLAY")}
    run = subprocess.run([sys.executable, "-c", code], cwd=ROOT, env=env, capture_output=True,
                         text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    assert "qt.svg" not in run.stderr  # the plots parse cleanly
    assert len(_pdf_pages(out)) >= 3


def test_the_report_refusals_are_coded_and_read_in_russian(tmp_path):
    from app.report import export
    from core.base.errors import PhotoTheoError
    from core.base.messages import message_of, render
    from core.book.fieldbook import FieldBook

    with pytest.raises(PhotoTheoError) as info:
        export(tmp_path / "r.docx", FieldBook(), None)
    m = message_of(info.value)
    assert m.code == "report.error.format"
    assert str(m) == (f"{tmp_path / 'r.docx'}: unknown report format '.docx'; "
                      "use .pdf, .html or .xlsx")
    assert "неизвестный формат" in render(m, "ru")
