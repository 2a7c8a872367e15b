"""File → Export report… writes the report of the book as it is now; the catalogue is complete."""

from __future__ import annotations

import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("suffix, magic", [(".pdf", b"%PDF"), (".html", b"<!DOCTYPE"),
                                           (".xlsx", b"PK")])
def test_export_report_from_the_window(window, tmp_path, suffix, magic):
    model = window.table_models["L"]
    model.setData(model.index(0, 0), "Tower")  # an edit still waiting for its re-solve
    path = tmp_path / f"report{suffix}"
    assert window.reports.export_report(str(path))
    data = path.read_bytes()
    assert data[:len(magic)].upper() == magic.upper()
    if suffix == ".html":
        assert "Tower" in data.decode("utf-8")
    assert str(path) in window.status.text()


def test_export_report_to_an_unknown_kind_is_a_titled_message(window, tmp_path, messages):
    assert not window.reports.export_report(str(tmp_path / "report.docx"))
    assert messages and messages[-1][0] == "Cannot export the report"


def _lupdate() -> str:
    """PySide6's own lupdate (shipped in the wheel): a missing one is a broken install."""
    import PySide6

    here = Path(PySide6.__file__).parent
    found = [p for p in (here / "lupdate", here / "lupdate.exe",
                         Path(sys.executable).parent / "pyside6-lupdate") if p.exists()]
    assert found, "PySide6's lupdate is missing"
    return str(found[0])


def _messages(ts: Path) -> dict[tuple[str, str], ET.Element]:
    return {(ctx.findtext("name"), msg.findtext("source")): msg.find("translation")
            for ctx in ET.parse(ts).getroot().iter("context") for msg in ctx.iter("message")}


def test_the_russian_catalogue_is_complete(tmp_path):
    """Every text lupdate finds in the app today (``self.tr`` and ``translate`` alike, in every
    context) has a finished Russian translation in the shipped catalogue."""
    fresh = tmp_path / "fresh.ts"
    subprocess.run([_lupdate(), "-extensions", "py", str(ROOT / "app"), "-ts", str(fresh)],
                   check=True, capture_output=True)
    wanted = _messages(fresh)
    assert len(wanted) > 200
    shipped = _messages(ROOT / "resources" / "translations" / "phototheo_ru.ts")
    missing = [key for key in wanted if key not in shipped or shipped[key] is None
               or shipped[key].get("type") in ("unfinished", "vanished", "obsolete")
               or not (shipped[key].text or "").strip()]
    assert not missing, missing
    assert 'type="unfinished"' not in (ROOT / "resources" / "translations"
                                       / "phototheo_ru.ts").read_text(encoding="utf-8")
