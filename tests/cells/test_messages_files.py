"""Reading files, limits, the project file, writing, stations, object points and GSI speak in
codes: what they really say on bad input is a ``Msg`` of the catalogue, its English is the words
the command line has always printed, and in Russian it reads otherwise."""

import os
import zipfile

import pandas as pd
import pytest

from core.base import atomic, limits
from core.base.errors import FieldBookError, Problem
from core.base.messages import Msg, message_of, render
from core.book import book_points, stations
from core.book.fieldbook import FieldBook, Settings
from core.book.gsi import GsiError, average_faces, parse_gsi, station_directions
from core.photo import intersect
from core.run import io
from core.run.objects_io import ExportError, write_points
from core.run.project_file import project_from_json
from core.solve import objects
from core.solve.object_points import ObjectPoints
from resources.messages import ENGLISH
from tests.synthetic.gsi_write import point_word

HEAD = "point,lambda_L,beta_L,x_L,z_L,lambda_R,beta_R,x_R,z_R\n"
ROW = "1,10,1,1.5,2,350,1,-1.5,2\n"


def coded(m, code: str | None = None) -> Msg:
    """``m`` is a catalogue message (of ``code``) whose Russian is not its English."""
    assert isinstance(m, Msg), repr(m)
    assert m.code in ENGLISH
    if code is not None:
        assert m.code == code
    assert render(m, "ru") != str(m)
    return m


def refused(call, *args, **kwargs) -> Msg:
    with pytest.raises(FieldBookError) as info:
        call(*args, **kwargs)
    return message_of(info.value)


# -- core/base/limits.py -------------------------------------------------------------------------


def test_limits_refuse_in_codes(tmp_path):
    assert coded(refused(limits.read_limited, tmp_path / "none.csv"), "read.no_file") \
        == "no such file"
    coded(refused(limits.regular_file, tmp_path), "read.not_regular")
    big = tmp_path / "big.csv"
    big.write_bytes(b"x" * 3000)
    m = coded(refused(limits.read_limited, big, limit=1000), "limit.file_size")
    assert m == "the file has 3000 bytes, more than the 1000 bytes a field book may have"
    assert "байт" in render(m, "ru")  # the sizes inside are words of the language too
    fifo = tmp_path / "pipe.csv"
    os.mkfifo(fifo)
    coded(refused(limits.read_limited, fifo), "read.not_regular")
    coded(refused(limits.regular_file, fifo), "read.not_regular")
    notzip = tmp_path / "book.xlsx"
    notzip.write_bytes(b"not a zip")
    coded(refused(limits.check_workbook, notzip), "read.not_zip")


def test_a_zip_bomb_is_refused_in_codes(tmp_path, monkeypatch):
    path = tmp_path / "bomb.xlsx"
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("xl/a.xml", b"0" * 200_000)
    monkeypatch.setattr(limits, "MAX_XLSX_INFLATED", 100_000)
    m = coded(refused(limits.check_workbook, path), "limit.workbook")
    assert str(m).startswith("the workbook unpacks to 200000 bytes, more than the 100000 bytes")


# -- core/run/io.py, core/run/io_values.py ---------------------------------------------------------


@pytest.mark.parametrize("text, code", [
    ("# name: x\n", "read.no_table"),
    ("a,b\n1,2\n", "read.no_point_column"),
    ("point,x_L,X_L\n1,2,3\n", "read.columns_twice"),
    ("point,point\n1,2\n", "read.columns_twice"),
    ("point,E,e\n1,2,3\n", "read.columns_twice"),
    ("point,lambda_L,beta_L\n1,2,3\n", "read.station_columns"),
    ("point,foo\n1,2\n", "read.no_stations"),
    ("# focal: -5\n" + HEAD + ROW, "read.header_invalid"),
    ("# focal: abc\n" + HEAD + ROW, "read.header_value"),
    ("# station_L: 1 2 3\n# STATION_L: 1 2 3\n" + HEAD + ROW, "read.key_twice"),
    (HEAD + ROW + "2,1,1,1,1,1,1,1,1,5,6\n", "read.row_width"),
    (HEAD + '1,"10,1\n', "read.unclosed"),
    ("point,lambda_L,beta_L,x_L,z_L,use_L\n1,1,1,1,1,maybe\n", "read.use_column"),
])
def test_csv_refusals_are_coded(text, code):
    m = coded(refused(io.read_csv_text, text, "b.csv"), code)
    if code == "read.header_invalid":  # the focal length's own reason, quoted inside
        assert m.args["reason"].code == "read.focal"
        assert "фокусное" in render(m, "ru")
    if code == "read.columns_twice" and "point,point" in text:
        assert m == "columns 'point' and 'point' are both the point name: keep one"


def test_csv_and_sheet_limits_are_coded(monkeypatch):
    monkeypatch.setattr(io, "MAX_COLUMNS", 5)
    coded(refused(io.read_csv_text, HEAD + ROW), "limit.columns")
    monkeypatch.setattr(io, "MAX_ROWS", 1)
    coded(refused(io.read_csv_text, HEAD + ROW + ROW.replace("1,", "2,", 1) + ROW), "limit.rows")


def test_an_unknown_suffix_and_a_broken_workbook_are_coded(tmp_path):
    p = tmp_path / "book.doc"
    p.write_text("x")
    m = coded(refused(io.load, p), "read.suffix")
    assert m == "unknown kind of file '.doc' (use .csv, .xlsx or .phototheo)"
    coded(refused(io.load, tmp_path / "gone.csv"), "read.no_file")
    x = tmp_path / "broken.xlsx"
    with zipfile.ZipFile(x, "w") as z:
        z.writestr("hello.txt", "not a workbook")
    coded(refused(io.read_xlsx, x), "read.not_xlsx")


# -- core/run/project_file.py --------------------------------------------------------------------


@pytest.mark.parametrize("text, code", [
    ("{", "project.not_json"),
    ("[" * 100_000, "project.too_deep"),
    ('{"format": "x"}', "project.format"),
    ('{"format": "phototheo-project", "version": 99}', "project.version"),
    ('{"format": "phototheo-project", "version": 2, "settings": {"model": "foo"}}',
     "project.invalid"),
    ('{"format": "phototheo-project", "version": 2, "stations": {"Q": []}}', "project.broken"),
    ('{"format": "phototheo-project", "version": 2, "focal": {"L": 0}}', "project.invalid"),
])
def test_project_refusals_are_coded(text, code):
    coded(refused(project_from_json, text, "p.phototheo"), code)


def test_a_project_that_is_not_utf8_is_coded(tmp_path):
    p = tmp_path / "p.phototheo"
    p.write_bytes(b"\xff\xfe{")
    m = coded(refused(io.read_project, p), "read.not_utf8")
    assert str(m).startswith("cannot read: not UTF-8 text (invalid start byte at byte 0)")


# -- core/base/atomic.py, core/run/objects_io.py ---------------------------------------------------


def test_write_failures_are_coded(tmp_path):
    with pytest.raises(atomic.WriteError) as info:
        atomic.write_text(tmp_path, "x")  # a folder is not a regular file
    m = coded(message_of(info.value), "write.failed")
    assert m.args["reason"].code == "write.not_regular"
    assert m == f"{tmp_path}: cannot write (not a regular file); the previous file is intact"
    assert "прежний файл" in render(m, "ru") and "не обычный файл" in render(m, "ru")
    assert coded(atomic.describe(OSError(28, "No space left on device")), "write.no_space")
    assert coded(atomic.describe(OSError(27, "File too large")), "write.too_big")


def test_a_catalogue_that_cannot_be_written_is_coded(tmp_path):
    with pytest.raises(ExportError) as info:
        write_points(None, tmp_path / "points.txt")
    coded(message_of(info.value), "write.catalogue_suffix")
    (tmp_path / "points.csv").mkdir()
    result = objects.ObjectResult(None, ObjectPoints.blank([]))
    with pytest.raises(ExportError) as info:
        write_points(result, tmp_path / "points.csv")
    coded(message_of(info.value), "write.failed")


# -- core/book/stations.py ------------------------------------------------------------------------


@pytest.mark.parametrize("keys, azimuth, code", [
    ({"curvature": "maybe"}, None, "stations.curvature"),
    ({"refraction_k": "2"}, None, "stations.refraction"),
    ({"refraction_k": "x"}, None, "stations.not_number"),
    ({"refraction_k": "inf"}, None, "stations.not_number"),
    ({"refraction_k": "1e999"}, None, "stations.not_finite"),
    ({"station_L": "1 2"}, None, "stations.no_h"),
    ({"station_L": "1 2 3 4"}, None, "stations.three"),
    ({"station_R": "1 2 3", "base_length": "5"}, 0.0, "stations.r_twice"),
    ({"base_length": "-5"}, 0.0, "stations.base_positive"),
    ({"base_length": "5"}, None, "stations.needs_azimuth"),
    ({"base_dh": "1"}, None, "stations.dh_needs_length"),
    ({"station_L": "0 0 0"}, None, "stations.missing"),
    ({"station_L": "0 0 0", "station_R": "0 0 5"}, None, "stations.same_spot"),
])
def test_station_problems_are_coded(keys, azimuth, code):
    found, problems = stations.parse_stations(keys, azimuth)
    assert found is None or code == "stations.curvature"
    assert [p.message.code for p in problems][:1] == [code]
    coded(problems[0].message)
    assert Problem.render(problems[0], "ru") != str(problems[0])


def test_coordinate_problems_are_coded():
    table = pd.DataFrame({"point": ["", "A", "A", "B"], "E": ["1", "1", "1", "x"],
                          "N": ["1", "1", "1", "2"], "H": ["1", "", "1", "3"]}, dtype=object)
    _, problems = stations.parse_coordinates(table, [5, 6, 7, 8])
    assert [p.message.code for p in problems] == [
        "objects.no_name", "objects.coordinate_empty", "objects.coordinates_twice",
        "stations.not_number"]
    for p in problems:
        coded(p.message)
    assert str(problems[1]) == ("line 6, point 'A', column 'H': H is empty: a control point by "
                                "coordinates needs E, N and H (m), this one gives E N")
    assert problems[1].render("ru") == ("строка 6, точка 'A', столбец 'H': H не заполнено: "
                                        "опорной точке по координатам нужны E, N и H (м), у "
                                        "этой есть только E N")


# -- core/solve/objects.py -------------------------------------------------------------------------


def _book(keys: dict, rows: list[list[str]], coords: list[list[str]] | None = None) -> FieldBook:
    text = "".join(f"# {k}: {v}\n" for k, v in keys.items())
    head = HEAD.rstrip("\n") + (",E,N,H" if coords else "") + "\n"
    body = "".join(",".join(r + (coords[i] if coords else [])) + "\n"
                   for i, r in enumerate(rows))
    return io.read_csv_text(text + head + body)


def test_object_point_problems_are_coded():
    fb = _book({}, [["1", "10", "1", "1", "2", "350", "1", "-1", "2"]],
               [["100", "200", "30"]])
    prep = book_points.prepare(fb)
    assert [p.message.code for p in prep.problems] == ["objects.no_stations"]
    coded(prep.problems[0].message)
    fb = _book({}, [["1", "10", "1", "1", "2", "350", "1", "-1", "2"],
                    ["N1", "", "", "1", "2", "", "", "", ""],
                    ["N2", "", "", "1", "2", "", "", "-1", "2"]])
    codes = [p.message.code for p in book_points.prepare(fb).problems]
    # N1 on L only is listed, not a problem; N2 (on L and on R) needs the stations
    assert codes == ["objects.new_needs_stations", "objects.new_needs_stations"]


@pytest.mark.parametrize("status, code", [
    (intersect.PARALLEL, "objects.parallel"), (intersect.BEHIND, "objects.behind"),
    (intersect.NOT_FINITE, "objects.not_determined"),
    (intersect.NOT_CONVERGED, "objects.not_converged")])
def test_intersection_messages_are_coded(status, code):
    m = coded(objects._message("P7", status, 0.1234), code)
    if code == "objects.parallel":
        assert m == ("point 'P7': the rays are nearly parallel (intersection angle 0.12° < "
                     "0.5°): no coordinates")
    assert objects._message("P7", intersect.OK, 30.0) == ""


def test_an_unoriented_image_fills_the_message_column_with_msg():
    fb = _book({"station_L": "0 0 0", "station_R": "10 0 0"},
               [["1", "10", "1", "1", "2", "350", "1", "-1", "2"]])

    class Unsolved:
        images: dict = {}

    result = objects.object_points(fb, Unsolved())
    coded(result.message, "objects.not_oriented")
    assert all(isinstance(m, Msg) and m.code == "objects.not_oriented"
               for m in result.points.message)
    assert objects.to_dict(result)["object_points"][0]["message"] == \
        "image L is not oriented: no object points"


# -- core/book/gsi.py, core/gsi_write.py -----------------------------------------------------------

GOOD = "110001+0000000A 21.102+30000000 22.102+10000000\n"


@pytest.mark.parametrize("text, code", [
    ("", "gsi.empty"),
    ("\n", "gsi.empty"),
    (GOOD + "*110002+000000000000000B\n", "gsi.mixed_format"),
    ("110001+0000000A 21.1\n", "gsi.bad_word"),
    ("110001+0000000A 110001+0000000B 21.102+30000000 22.102+10000000\n", "gsi.twice"),
    ("110001+0000000A 22.102+10000000\n", "gsi.no_hz"),
    ("110001+0000000A 21.102+30000000\n", "gsi.no_v"),
    ("21.102+30000000 22.102+10000000\n", "gsi.no_point"),
    ("110001+0000000A 21.109+30000000 22.102+10000000\n", "gsi.unit"),
    (GOOD + "110002+0000000B 21.103+30000000 22.103+10000000\n", "gsi.mixed_units"),
    ("110001+0000000A 21.102+3000000x 22.102+10000000\n", "gsi.bad_angle"),
    ("110001+0000000A 21.104+30060000 22.104+10000000\n", "gsi.bad_angle"),
    ("110001+0000000A 21.102-30000000 22.102+10000000\n", "gsi.range"),
    ("110001+0000000A 21.102+30000000 22.102-10000000\n", "gsi.range_v"),
    ("110001+0000000A 21.102+30000000 22.102+20000000\n", "gsi.vertical"),
    ("410001+00000001\n", "gsi.no_sightings"),
])
def test_gsi_problems_are_coded(text, code):
    gsi = parse_gsi(text)
    assert gsi.problems[0].message.code == code
    coded(gsi.problems[0].message)
    if code == "gsi.bad_angle":  # the reason quoted inside is coded too
        assert gsi.problems[0].message.args["reason"].code in ("gsi.not_digits", "gsi.dms_60")
    if code == "gsi.mixed_units":
        assert "десятичные градусы" in gsi.problems[0].render("ru")
    if gsi.problems[0].line:
        assert gsi.problems[0].render("ru").startswith(f"строка {gsi.problems[0].line}")


def test_gsi_one_line_keeps_its_english_and_speaks_russian():
    gsi = parse_gsi("110001+0000000A 21.102+30000000 22.102+20000000\n" * 3)
    err = GsiError(gsi.problems[0], "t.gsi", len(gsi.problems))
    assert err.one_line() == ("t.gsi: line 1, word '22.102+20000000': V points to the zenith or "
                              "the nadir (and 2 more)")
    assert err.one_line("ru") == ("t.gsi: строка 1, слово '22.102+20000000': V направлен в зенит "
                                  "или надир (и ещё 2)")


def test_gsi_directions_refuse_in_codes():
    dirs = average_faces(parse_gsi(GOOD).readings)
    with pytest.raises(GsiError) as info:
        station_directions(dirs, "L", ref="Q")
    coded(info.value.problem.message, "gsi.no_ref")
    assert "the file's points: A" in str(info.value)
    with pytest.raises(ValueError) as bad:
        station_directions(dirs, "X")
    coded(message_of(bad.value), "gsi.station")
    with pytest.raises(ValueError) as bad:
        station_directions(dirs, "L", ref="A", ref_azimuth=float("nan"))
    coded(message_of(bad.value), "gsi.ref_azimuth")
    with pytest.raises(ValueError) as bad:
        point_word(1, "X" * 9)
    coded(message_of(bad.value), "gsi.name_long")


# -- core/base/errors.py: the framing --------------------------------------------------------------


def test_a_field_book_error_frames_in_the_language_and_keeps_its_english():
    fb = io.read_csv_text(HEAD + "1,10,1,zz,2,350,1,-1,2\n2,11,1,1,2,350,1,-1,oops\n" + ROW)
    _, problems = fb.observations()
    err = FieldBookError("invalid", problems, source="b.csv")
    more = len(problems) - 1
    assert more >= 1
    assert err.one_line() == f"b.csv: line 2, point '1', column 'x_L': {problems[0].message} " \
        f"(and {more} more)"
    ru = err.one_line("ru")
    assert ru.startswith("b.csv: строка 2, точка '1', столбец 'x_L': ")
    assert ru.endswith(f" (и ещё {more})")
    row = Problem("L", 2, "P", "x", "zz", "bad")  # not read from a file: station and row
    assert str(row) == "station L, row 3, point 'P', column 'x': bad"
    assert row.render("ru") == "станция L, строка 3, точка 'P', столбец 'x': bad"
    assert str(Problem("", -1, "", "", "", "whole")) == ": whole"


def test_a_read_error_without_problems_is_one_line_in_either_language(tmp_path):
    with pytest.raises(FieldBookError) as info:
        io.read_csv_text("a,b\n1,2\n", "b\x1b.csv")
    assert info.value.one_line() == "b\\x1b.csv: no 'point' column (columns are a, b)"
    assert info.value.one_line("ru") == "b\\x1b.csv: нет столбца 'point' (столбцы: a, b)"
    fb = FieldBook({}, {}, Settings(), {})
    assert fb.objects is not None
