"""Hostile and odd files: exit 2 with one clean line, never 3, never a hang."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from app.cli import main
from core.base.errors import FieldBookError
from core.run import io

ROOT = Path(__file__).resolve().parents[2]
SAMPLE = ROOT / "resources" / "samples" / "general_pair.csv"
PROJECT = ROOT / "resources" / "samples" / "example.phototheo"
TEXT = SAMPLE.read_text(encoding="utf-8")


def _one_clean_line(capsys, argv) -> str:
    code = main([str(a) for a in argv])
    err = capsys.readouterr().err
    assert code == 2, err
    assert err.endswith("\n") and err.count("\n") == 1, repr(err)
    assert "\x1b" not in err and "\u2028" not in err and "Traceback" not in err
    return err


def _book(tmp_path, name, text) -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


@pytest.mark.parametrize("line,new,says", [
    ("# model: general", "# model: foo", "model must be one of"),
    ("# sigma_xz_um: 5.7", "# sigma_xz_um: 0", "sigma of image coordinates must be"),
    ("# angle_unit: dms", "# angle_unit: rad", "angle unit must be one of"),
    ("# focal_L: 190.12", "# focal_L: 1e308", "at most 10000"),
])
def test_settings_out_of_their_sets_are_named(tmp_path, capsys, line, new, says):
    path = _book(tmp_path, "b.csv", TEXT.replace(line, new))
    err = _one_clean_line(capsys, ["solve", path])
    assert says in err and new.split(":")[0][2:] in err


def test_a_focal_length_too_large_on_the_command_line(capsys):
    err = _one_clean_line(capsys, ["solve", SAMPLE, "--focal", "1e308"])
    assert "focal" in err and "10000" in err


def test_json_nested_1000_deep_and_integers_of_5000_digits(tmp_path, capsys):
    deep = _book(tmp_path, "deep.phototheo", '{"format": "phototheo-project", "version": 1, '
                 '"meta": ' + "[" * 5000 + "]" * 5000 + "}")
    assert "nested too deeply" in _one_clean_line(capsys, ["solve", deep])
    doc = json.loads(PROJECT.read_text(encoding="utf-8"))
    text = json.dumps(doc).replace('"focal": {', '"focal": {"L": ' + "9" * 5000 + ", ", 1)
    big = _book(tmp_path, "big.phototheo", text)
    assert "5000 digits" in _one_clean_line(capsys, ["solve", big])
    doc["focal"]["L"] = 1e308
    assert "at most 10000" in _one_clean_line(
        capsys, ["solve", _book(tmp_path, "f.phototheo", json.dumps(doc))])


def test_a_fifo_or_a_device_is_refused_not_read(tmp_path):
    fifo = tmp_path / "pipe.csv"
    os.mkfifo(fifo)
    dev = tmp_path / "zero.csv"
    dev.symlink_to("/dev/zero")
    for path in (fifo, dev):
        run = subprocess.run([sys.executable, "-m", "app", "solve", str(path)], cwd=ROOT,
                             capture_output=True, text=True, timeout=60)  # a hang fails here
        assert run.returncode == 2 and run.stderr.count("\n") == 1, run.stderr
        assert "not a regular file" in run.stderr


def test_a_second_column_for_the_same_field_names_both(tmp_path, capsys):
    text = TEXT.replace("point,lambda_L,beta_L,x_L,z_L,use_L,", "point,lambda_L,beta_L,x_L,z_L,"
                        "use_L,X_L,").replace('\n1,"330', '\n1,"330', 1)
    lines = text.split("\n")
    head = next(i for i, s in enumerate(lines) if s.startswith("point,"))
    lines = lines[:head + 1] + [s.replace(",1,", ",1,0.5,", 1) if s else s
                                for s in lines[head + 1:]]
    err = _one_clean_line(capsys, ["solve", _book(tmp_path, "dup.csv", "\n".join(lines))])
    assert "'x_L'" in err and "'X_L'" in err and "both" in err


def test_control_characters_in_a_name_are_named_escaped_and_xlsx_does_not_crash(tmp_path,
                                                                               capsys):
    text = TEXT.replace("\n1,", "\n1\x07\x1b[31m,", 1)
    path = _book(tmp_path, "ctrl.csv", text)
    err = _one_clean_line(capsys, ["solve", path, "--xlsx", tmp_path / "o.xlsx"])
    assert "\\x1b[31m" in err and "control character" in err


def test_a_newline_in_a_cell_or_a_file_name_keeps_the_message_one_line(tmp_path, capsys):
    text = TEXT.replace("\n2,", '\n"2\nX",', 1)
    err = _one_clean_line(capsys, ["solve", _book(tmp_path, "nl.csv", text)])
    assert "line 17" in err and "2\\x0aX" in err
    odd = _book(tmp_path, "bad\nname\x1b]0;pwned\x07.csv", TEXT.replace("\n3,", "\nx3,", 1)
                .replace("-65.7278", "abc", 1))
    err = _one_clean_line(capsys, ["solve", odd])
    assert "bad\\x0aname\\x1b]0;pwned\\x07.csv" in err and "“abc”" in err


@pytest.mark.parametrize("char", ["\u2028", "\x85", "\x0b", "\x0c"])
def test_unicode_line_separators_inside_a_cell_never_split_a_row(tmp_path, char):
    text = TEXT.replace("\n3,", f"\n3{char}A,", 1)
    fb = io.read_csv_text(text, "s.csv")
    left = fb.stations["L"]
    assert len(left) == 12 and left.get(2, "point") == f"3{char}A"
    assert fb.source_lines["L"][3] == 19  # the rows below keep their lines
    problems = fb.observations()[1]
    assert [p.point for p in problems] == [f"3{char}A"] * 2
    assert "\n" not in str(problems[0]) and char not in str(problems[0])


def test_an_unclosed_quote_is_named(tmp_path):
    with pytest.raises(FieldBookError, match="not closed"):
        io.read_csv_text(TEXT.rstrip() + '\n13,"330°,1,2,3\n', "q.csv")


def test_a_quoted_line_break_keeps_the_line_numbers_below(tmp_path):
    fb = io.read_csv_text(TEXT.replace("\n2,", '\n"2\nX",', 1), "nl.csv")
    assert fb.source_lines["L"][:3] == [16, 17, 19]


@pytest.mark.parametrize("extra", [[], ["--json"], ["--xlsx", "o.xlsx"], ["--report", "o.html"]])
def test_a_lone_surrogate_in_a_project_name_is_named(tmp_path, capsys, extra):
    text = PROJECT.read_text(encoding="utf-8").replace('"point": "1"', '"point": "1\\ud800"', 1)
    path = _book(tmp_path, "s.phototheo", text)
    err = _one_clean_line(capsys, ["solve", path, *[tmp_path / a if "." in a else a
                                                    for a in extra]])
    assert "1\\ud800" in err and "lone surrogate" in err


@pytest.mark.parametrize("name,body", [
    ("blank.gsi", b"\n" * 60_000_000),  # 60 million blank lines: 3.8 GB as a list of lines
    ("line.gsi", b"x " * 24_000_000),  # one 48 MB line of bad words: 3.6 GB of problems
    ("lines.gsi", b"x\n" * 2_000_000),  # a problem on every line: only the first are kept
])
def test_a_hostile_gsi_file_is_read_in_bounded_memory(tmp_path, name, body):
    path = tmp_path / name
    path.write_bytes(body)
    # 1 GB of address space: the program itself takes ~0.7 GB of it, the file must not add
    run = subprocess.run(["prlimit", "--as=1000000000", sys.executable, "-m", "app", "gsi",
                          str(path), "--station", "L"], cwd=ROOT, capture_output=True,
                         text=True, timeout=300)
    assert run.returncode == 2 and run.stderr.count("\n") == 1, run.stderr[-1500:]
    assert name in run.stderr and "Traceback" not in run.stderr


def test_gsi_problems_beyond_the_first_thousand_are_counted():
    from core.book.gsi import MAX_PROBLEMS, parse_gsi

    gsi = parse_gsi("x\n" * 5000 + "y " * 100)  # the last: 64 bad words, then too many
    assert len(gsi.problems) == MAX_PROBLEMS and gsi.problem_count == 5000 + 64 + 1
    assert gsi.problems[0].line == 1 and gsi.problems[-1].line == MAX_PROBLEMS


def test_a_plate_with_300000_fiducial_marks_is_refused(tmp_path, capsys):
    doc = json.loads(PROJECT.read_text(encoding="utf-8"))
    doc["plates"] = {"L": {"interior": "affine", "fiducials": [
        {"name": f"F{i}", "x_mm": i % 7, "z_mm": i % 5, "u_px": i, "v_px": 2 * i}
        for i in range(300_000)]}}
    path = _book(tmp_path, "marks.phototheo", json.dumps(doc))
    assert "at most 256 fiducial marks" in _one_clean_line(capsys, ["solve", path])
    marks = "".join(f"# fiducial_L: F{i} {i % 7} {i % 5} {i} {2 * i}\n" for i in range(300))
    book = _book(tmp_path, "marks.csv", "# interior_L: affine\n" + marks + TEXT)
    err = _one_clean_line(capsys, ["solve", book])
    assert "line 258" in err and "at most 256 fiducial marks" in err


def test_a_100000_character_name_is_refused_and_a_long_one_elided_on_plots(tmp_path, capsys):
    lines = TEXT.split("\n")
    row = next(i for i, line in enumerate(lines) if line.startswith("1,"))
    lines[row] = "N" * 100_000 + lines[row][1:]
    err = _one_clean_line(capsys, ["solve", _book(tmp_path, "long.csv", "\n".join(lines))])
    assert "100000 characters" in err and "100 a name may have" in err and len(err) < 400

    from matplotlib.figure import Figure

    from app import plots
    from core.run.pipeline import solve_fieldbook

    lines[row] = "M" * 100 + lines[row][100_000:]
    fb = io.read_csv(_book(tmp_path, "ok.csv", "\n".join(lines)))
    sol = solve_fieldbook(fb)
    assert "M" * 100 in list(sol.images["L"].points.point)  # the tables keep it whole
    for draw in (plots.draw_residual_vectors, plots.draw_residuals_per_point):
        fig = Figure(figsize=(8, 5))
        draw(fig, sol)
        labels = [t.get_text() for ax in fig.axes for t in ax.texts + ax.get_xticklabels()]
        assert "M" * 19 + "…" in labels and max(map(len, labels)) < 60


@pytest.mark.parametrize("char", ["\x1b", "\x07", "\x00"])
def test_a_gsi_point_number_with_a_control_character_is_named_not_written(tmp_path, capsys,
                                                                           char):
    gsi = (ROOT / "resources" / "samples" / "general_pair_L.gsi").read_text(encoding="ascii")
    bad = gsi.replace("110003+00000001", f"110003+0000{char}001", 1)
    path = tmp_path / "bad.gsi"
    path.write_text(bad, encoding="latin-1")
    out = tmp_path / "out.csv"
    err = _one_clean_line(capsys, ["gsi", path, "--station", "L", "-o", out])
    assert "line 3" in err and "control character" in err and char not in err
    assert not out.exists()
    assert main(["gsi", str(path), "--station", "L"]) == 2
    assert char not in capsys.readouterr().out


def test_a_control_character_in_a_scan_path_is_named_escaped(tmp_path, capsys):
    book = _book(tmp_path, "scan.csv", "# scan_L: sc\x00an\x1b[31m.tif\n" + TEXT)
    err = _one_clean_line(capsys, ["solve", book])
    assert "\\x00" in err and "\\x1b[31m" in err and "control character" in err
    doc = json.loads(PROJECT.read_text(encoding="utf-8"))
    doc["plates"] = {"L": {"scan": "a\x00b.tif"}}
    err = _one_clean_line(capsys, ["solve", _book(tmp_path, "s.phototheo", json.dumps(doc))])
    assert "plates.L" in err
    from app.scan.reader import ScanError, open_scan

    with pytest.raises(ScanError) as caught:
        open_scan(tmp_path / "gone\x1b[2J.tif")
    assert "\x1b" not in str(caught.value) and "\\x1b[2J" in str(caught.value)


def test_an_autosave_on_a_full_disk_names_the_file(tiny_disk):
    from app.recovery import Recovery
    from core.base.atomic import WriteError

    full = tiny_disk
    with open(full / "filler", "wb") as fh:  # the disk is full before the first copy
        try:
            fh.write(b"\0" * (1 << 20))
        except OSError:
            pass
    recovery = Recovery(full / "recovery")
    with pytest.raises(WriteError) as caught:
        recovery.write(PROJECT.read_text(encoding="utf-8"), {"path": None})
    said = str(caught.value)
    assert str(full / "recovery") in said and "no space left" in said, said
    assert "Errno" not in said


def test_a_reference_sighted_again_12_degrees_off_is_named_not_averaged(tmp_path, capsys):
    gsi = (ROOT / "resources" / "samples" / "general_pair_L.gsi").read_text(encoding="ascii")
    lines = gsi.splitlines(keepends=True)
    again = "110002+0000000R 21.102+07583703 22.102+10021975 \n"  # Hz + 13.33333 gon = 12°
    path = tmp_path / "twice.gsi"
    path.write_text("".join(lines[:5] + [again] + lines[5:]), encoding="ascii")
    err = _one_clean_line(capsys, ["gsi", path, "--station", "L"])
    assert "point 'R'" not in err and "point R" in err and "12°00′00″" in err
    assert "lines 2, 6" in err and "60″" in err
    assert main(["gsi", str(ROOT / "resources" / "samples" / "general_pair_L.gsi"),
                 "--station", "L"]) == 0
    head = capsys.readouterr().out.splitlines()[0]
    assert "reference R: faces I+II" in head and "24.0″ in Hz" in head  # its own spread shown
