"""What the program writes, from hostile names: no CSV cell a spreadsheet would run
as a formula, no DXF text AutoCAD refuses or reads as a control code, no writer that fails on a
long file name."""

from __future__ import annotations

import csv

import numpy as np
import pytest

from app.cli import main
from core.book.csv_cells import csv_name, name_from_csv
from core.run import io
from core.run.pipeline import solve_fieldbook
from tests.synthetic.synth_objects import objects_pair

FORMULAS = ["=cmd|' /C calc'!A0", "+SUM(1,1)", "@A1", "-2+3", "'=already quoted", "''@x"]


def _named(names):
    fb, _ = objects_pair(1)
    for t in fb.stations.values():
        points = t.column("point")
        for i, name in enumerate(names):
            points[i] = name
        t.set_column("point", points)
    return fb


@pytest.mark.parametrize("name", FORMULAS + ["plain", "A-1", "'quoted"])
def test_a_csv_name_reads_back_as_written(name):
    cell = csv_name(name)
    assert not cell.startswith(("=", "+", "-", "@")) and name_from_csv(cell) == name


def test_every_csv_written_quotes_a_formula_name_and_reads_it_back(tmp_path, capsys):
    fb = _named(FORMULAS)
    book = tmp_path / "book.csv"
    io.write_csv(fb, book)
    rows = [r for r in csv.reader(line for line in book.read_text(encoding="utf-8")
                                  .splitlines() if not line.startswith("#"))]
    assert all(not r[0].startswith(("=", "+", "-", "@")) for r in rows)
    back = io.read_csv(book)
    assert set(FORMULAS) <= set(solve_fieldbook(back).objects.points.point)
    points = tmp_path / "points.csv"
    assert main(["solve", str(book), "--points", str(points)]) in (0, 1)
    rows = list(csv.reader(points.read_text(encoding="utf-8").splitlines()))
    names = [r[0] for r in rows[1:]]
    assert all(not n.startswith(("=", "+", "-", "@")) for n in names)
    assert set(FORMULAS) <= {name_from_csv(n) for n in names}
    capsys.readouterr()


def test_the_gsi_table_quotes_a_formula_name(tmp_path):
    from core.book.gsi import Direction, StationDirection, table_csv

    d = Direction("=1+1", 10.0, 90.0, 1, 0, None, None, None, None, (1,))
    text = table_csv([StationDirection("=1+1", 10.0, 0.0, d)], "L")
    row = text.splitlines()[-1]
    assert row.startswith("'=1+1,")
    book = tmp_path / "g.csv"
    book.write_text(text, encoding="utf-8")
    obs, problems = io.read_csv(book).observations()
    assert not problems and obs["L"].point.tolist() == ["=1+1"]


def test_dxf_labels_show_percent_codes_as_typed_and_fit_autocads_limit(tmp_path):
    import ezdxf

    from core.run.objects_io import DXF_TEXT_BYTES, write_points

    fb = _named(["%%c%%d%%p%%u", "50%", "Ж" * 100])
    result = solve_fieldbook(fb).objects
    points = result.points.point.tolist()
    points[3] = "Щ" * 5000  # beyond any name read: built by a caller, still written
    result.points.point = np.array(points, dtype=object)
    path = tmp_path / "p.dxf"
    write_points(result, path)
    texts = [e for e in ezdxf.readfile(path).modelspace() if e.dxftype() == "TEXT"]
    shown = {t.plain_text() for t in texts}
    assert {"%%c%%d%%p%%u", "50%", "Ж" * 100} <= shown
    assert max(len(t.dxf.text.encode("utf-8")) for t in texts) <= DXF_TEXT_BYTES
    assert any(s.startswith("Щ" * 50) and s.endswith("…") for s in shown)


def _name_of_250_bytes(letter: str, suffix: str) -> str:
    room = 250 - len(suffix)
    width = len(letter.encode())
    return letter * (room // width) + "n" * (room % width) + suffix


@pytest.mark.parametrize("letter", ["n", "ж"])
def test_every_writer_takes_a_250_byte_file_name(tmp_path, capsys, letter):
    from pathlib import Path

    root = Path(__file__).resolve().parents[2]
    book = tmp_path / "book.csv"
    io.write_csv(objects_pair(1)[0], book)
    outs = {s: tmp_path / _name_of_250_bytes(letter, s)
            for s in (".xlsx", ".html", ".dxf", ".csv", ".phototheo")}
    assert {len(p.name.encode()) for p in outs.values()} == {250}
    assert main(["solve", str(book), "--xlsx", str(outs[".xlsx"]), "--report",
                 str(outs[".html"]), "--points", str(outs[".dxf"])]) in (0, 1), \
        capsys.readouterr().err
    assert main(["gsi", str(root / "resources" / "samples" / "general_pair_L.gsi"),
                 "--station", "L", "-o", str(outs[".csv"])]) == 0, capsys.readouterr().err
    io.save_project(io.read_csv(book), outs[".phototheo"])
    for path in outs.values():
        assert path.stat().st_size > 0
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []
