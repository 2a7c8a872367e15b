"""Bounded resources: a file is refused by its declared size before it is
read, with a message naming the limit; a sheet's claimed dimension is never believed."""

from __future__ import annotations

import os
import re
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest
from openpyxl import Workbook

from core.base import limits
from core.base.errors import FieldBookError
from core.run import io

ROOT = Path(__file__).resolve().parents[2]
SAMPLE = ROOT / "resources" / "samples" / "general_pair.csv"


def _workbook(path: Path) -> Path:
    fb = io.load(SAMPLE)
    table = io.wide_table(fb)
    wb = Workbook()
    ws = wb.active
    ws.append(list(table.columns))
    for row in table.itertuples(index=False):
        ws.append(list(row))
    meta = wb.create_sheet("project")
    meta.append(["focal_L", "190.12"])
    meta.append(["focal_R", "189.87"])
    wb.save(path)
    return path


def _rewrite(src: Path, dst: Path, change) -> Path:
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dst, "w", zipfile.ZIP_DEFLATED) as zout:
        for item in zin.infolist():
            data = zin.read(item.filename)
            if item.filename == "xl/worksheets/sheet1.xml":
                data = change(data)
            zout.writestr(item.filename, data)
    return dst


def _run_bounded(path: Path):
    """The command line on ``path`` under a 3 GB address-space cap, so that a regression fails
    here instead of taking the machine's memory; returns (result, peak RSS in MB)."""
    # VmHWM, not ru_maxrss: Linux carries ru_maxrss across exec, so a child forked from a big
    # test process would report the parent's size.
    code = ("import re, sys; from app.cli import main; code = main(['solve', sys.argv[1]]);"
            "hwm = re.search(r'VmHWM:\\s*(\\d+)', open('/proc/self/status').read()).group(1);"
            "print(int(hwm) // 1024, file=sys.stderr);"
            "sys.exit(code)")

    def cap():
        import resource

        resource.setrlimit(resource.RLIMIT_AS, (3 << 30, 3 << 30))

    run = subprocess.run([sys.executable, "-c", code, str(path)], cwd=ROOT, capture_output=True,
                         text=True, timeout=120, preexec_fn=cap,
                         env=dict(os.environ, PYTHONPATH=str(ROOT)))
    *lines, peak = run.stderr.strip().splitlines()
    return run, lines, int(peak)


def test_a_sheet_claiming_xfd1048576_is_read_by_its_real_cells(tmp_path):
    """A 5 KB workbook whose dimension claims 17 billion cells used 12 GB."""
    good = _workbook(tmp_path / "good.xlsx")
    claim = b'<dimension ref="A1:XFD1048576"/>'
    lying = _rewrite(good, tmp_path / "lying.xlsx",
                     lambda d: re.sub(rb'<dimension ref="[^"]+"\s*/>', claim, d))
    with zipfile.ZipFile(lying) as z:
        assert claim in z.read("xl/worksheets/sheet1.xml")
    assert lying.stat().st_size < 20_000
    fb = io.read_xlsx(lying)
    assert len(fb.stations["L"]) == 12 and fb.focal["L"] == pytest.approx(190.12)
    run, lines, peak = _run_bounded(lying)
    assert run.returncode == 0, lines
    # With one cell out at XFD1048576 every row up to it was padded to 16 384 cells.
    far = _rewrite(lying, tmp_path / "far.xlsx", lambda d: d.replace(
        b"</sheetData>", b'<row r="1048576"><c r="XFD1048576" t="inlineStr"><is><t>x</t></is>'
                         b"</c></row></sheetData>"))
    assert far.stat().st_size < 20_000
    run, lines, peak = _run_bounded(far)
    assert run.returncode == 2 and len(lines) == 1, lines
    assert "more than 1000000 rows" in lines[0] and "far.xlsx" in lines[0]
    assert peak < 600, f"{peak} MB"


def test_a_cell_far_away_is_refused_by_the_row_cap(tmp_path, monkeypatch):
    good = _workbook(tmp_path / "good.xlsx")
    far = _rewrite(good, tmp_path / "far.xlsx", lambda d: d.replace(
        b"</sheetData>", b'<row r="1048576"><c r="A1048576" t="inlineStr"><is><t>x</t></is></c>'
                         b"</row></sheetData>"))
    monkeypatch.setattr(io, "MAX_ROWS", 1000)
    with pytest.raises(FieldBookError, match="more than 1000 rows"):
        io.read_xlsx(far)


def test_a_zip_bomb_is_refused_by_its_declared_size(tmp_path):
    """A workbook whose sheet inflates to more than the limit is refused before it is read."""
    good = _workbook(tmp_path / "good.xlsx")
    bomb = tmp_path / "bomb.xlsx"
    with zipfile.ZipFile(good) as zin, zipfile.ZipFile(bomb, "w", zipfile.ZIP_DEFLATED) as zout:
        for item in zin.infolist():
            if item.filename != "xl/worksheets/sheet1.xml":
                zout.writestr(item.filename, zin.read(item.filename))
        with zout.open("xl/worksheets/sheet1.xml", "w", force_zip64=True) as f:
            f.write(b'<?xml version="1.0"?><worksheet><!--')
            block = b" " * (1 << 20)
            for _ in range(limits.MAX_XLSX_INFLATED // len(block) + 8):
                f.write(block)
            f.write(b"--></worksheet>")
    assert bomb.stat().st_size < 2_000_000
    run, lines, peak = _run_bounded(bomb)
    assert run.returncode == 2 and len(lines) == 1
    assert "unpacks to" in lines[0] and "128 MiB" in lines[0]
    assert peak < 400, f"{peak} MB"


def test_an_input_larger_than_the_limit_is_refused_unread(tmp_path):
    big = tmp_path / "big.csv"
    with open(big, "wb") as f:  # sparse: costs no disk
        f.truncate(limits.MAX_INPUT_BYTES + 1)
    for suffix in (".csv", ".phototheo"):
        path = big.rename(big.with_suffix(suffix))
        with pytest.raises(FieldBookError) as exc:
            io.load(path)
        assert "64 MiB" in exc.value.one_line() and "field book may have" in str(exc.value)
        big = path
    sparse = tmp_path / "big.xlsx"
    with open(sparse, "wb") as f:
        f.truncate(limits.MAX_INPUT_BYTES + 1)
    with pytest.raises(FieldBookError, match="64 MiB"):
        io.load(sparse)


def test_too_many_columns_are_refused(tmp_path):
    text = "point," + ",".join(f"c{i}" for i in range(limits.MAX_COLUMNS + 1)) + "\n1\n"
    with pytest.raises(FieldBookError, match="columns, more than"):
        io.read_csv_text(text, "wide.csv")


def test_a_folder_named_like_a_field_book_is_said_to_be_a_folder(tmp_path):
    from core.base.limits import read_limited

    folder = tmp_path / "book.csv"
    folder.mkdir()
    with pytest.raises(FieldBookError) as info:
        read_limited(folder)
    assert info.value.args[0].code == "read.folder"
    assert info.value.one_line() == f"{folder}: this is a folder, not a file"
