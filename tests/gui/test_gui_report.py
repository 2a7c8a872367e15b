"""File → Export report… writes the report of the book as it is now; the catalogue is complete."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("suffix, magic", [(".pdf", b"%PDF"), (".html", b"<!DOCTYPE"),
                                           (".xlsx", b"PK")])
def test_export_report_from_the_window(window, tmp_path, suffix, magic):
    model = window.table_models["L"]
    model.setData(model.index(0, 0), "Tower")  # an edit still waiting for its re-solve
    path = tmp_path / f"report{suffix}"
    assert window.export_report(str(path))
    data = path.read_bytes()
    assert data[:len(magic)].upper() == magic.upper()
    if suffix == ".html":
        assert "Tower" in data.decode("utf-8")
    assert str(path) in window.status.text()


def test_export_report_to_an_unknown_kind_is_a_titled_message(window, tmp_path, messages):
    assert not window.export_report(str(tmp_path / "report.docx"))
    assert messages and messages[-1][0] == "Cannot export the report"


def test_the_russian_catalogue_is_complete():
    ts = (ROOT / "resources" / "translations" / "phototheo_ru.ts").read_text(encoding="utf-8")
    assert 'type="unfinished"' not in ts
    assert not re.search(r"<translation>\s*</translation>", ts)
    # every one-literal text of a translate() call (texts split over lines are left to lupdate)
    sources = set(re.findall(r"translate\(\s*\"[^\"]+\",\s*\"([^\"]+)\"\s*[,)]", "\n".join(
        p.read_text(encoding="utf-8") for p in (ROOT / "app" / "gui").glob("*.py"))))
    assert len(sources) > 30
    missing = [s for s in sources if f"<source>{_xml(s)}</source>" not in ts]
    assert not missing, missing


def _xml(text: str) -> str:
    return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
