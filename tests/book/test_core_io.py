"""Readers keep the text as typed and refuse unusable files with a message naming the file."""

import json

import pandas as pd
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from core.base.errors import FieldBookError
from core.run import io
from core.run.pipeline import solve_fieldbook
from resources import samples
from tests.synthetic.synth import synthetic_pair

SAMPLES = io.Path(samples.__file__).parent


def test_csv_round_trip(tmp_path):
    fb, _ = synthetic_pair(3, 6)
    io.write_csv(fb, tmp_path / "a.csv")
    back = io.load(tmp_path / "a.csv")
    for s in "LR":
        assert back.stations[s] == fb.stations[s]
    assert back.focal == fb.focal and back.settings == fb.settings


def test_russian_excel_csv_reads_like_the_utf8_one():
    ru = io.load(SAMPLES / "general_pair_ru.csv")
    en = io.load(SAMPLES / "general_pair.csv")
    assert ru.meta["operator"] == "И. И. Иванов"
    a, b = solve_fieldbook(ru), solve_fieldbook(en)
    for s in "LR":
        assert a.images[s].alpha_deg == pytest.approx(b.images[s].alpha_deg, abs=1e-12)


def test_one_station_alone_is_a_field_book(tmp_path):
    p = tmp_path / "one.csv"
    p.write_text("point,lambda_R,beta_R,x_R,z_R\n1,10,1,0.5,3\n2,20,2,33,6\n3,15,-1,16,-3\n")
    fb = io.load(p)
    assert list(fb.stations) == ["R"]


def test_points_seen_from_one_station_only(tmp_path):
    p = tmp_path / "b.csv"
    p.write_text("point;lambda_L;beta_L;x_L;z_L;lambda_R;beta_R;x_R;z_R\n"
                 "1;10;1;0,5;3;;;;\n2;;;;;20;2;33;6\n")
    fb = io.load(p)
    assert fb.stations["L"].column("point") == ["1"] and fb.stations["R"].column("point") == ["2"]
    assert fb.stations["L"].get(0, "x") == "0,5"


@pytest.mark.parametrize("text, msg", [
    ("a,b\n1,2\n", "no 'point' column"),
    ("point,lambda_L,beta_L,x_L\n1,2,3,4\n", "no column z_L"),
    ("point,foo\n1,2\n", "no station columns"),
    ("# only a comment\n", "no table"),
])
def test_unusable_csv(tmp_path, text, msg):
    p = tmp_path / "bad.csv"
    p.write_text(text)
    with pytest.raises(FieldBookError, match=msg) as err:
        io.load(p)
    assert str(p) in err.value.one_line()


def test_xlsx_round_trip(tmp_path):
    fb, _ = synthetic_pair(3, 5)
    path = tmp_path / "a.xlsx"
    with pd.ExcelWriter(path) as xw:
        io.wide_table(fb).to_excel(xw, sheet_name="fieldbook", index=False)
        pd.DataFrame({"key": ["focal_L", "focal_R", "name"],
                      "value": [190.5, 189.5, "Книга"]}).to_excel(xw, sheet_name="project",
                                                                  index=False, header=False)
    back = io.load(path)
    assert back.focal == {"L": 190.5, "R": 189.5} and back.meta["name"] == "Книга"
    assert solve_fieldbook(back).success


def test_xlsx_numbers_in_cells(tmp_path):
    path = tmp_path / "n.xlsx"
    pd.DataFrame({"point": [1, 2, 3], "lambda_L": [10.5, 20.25, 15.0], "beta_L": [1, 2, -1],
                  "x_L": [0.5, 33.1, 16.0], "z_L": [3.0, 6.0, -3.0]}).to_excel(path, index=False)
    fb = io.load(path)
    assert fb.stations["L"].column("point") == ["1", "2", "3"]
    obs, problems = fb.observations()
    assert not problems and obs["L"].lam[1] == 20.25


def test_broken_xlsx(tmp_path):
    p = tmp_path / "x.xlsx"
    p.write_bytes(b"PK not a workbook")
    with pytest.raises(FieldBookError, match="not an XLSX"):
        io.load(p)


def test_project_round_trip_keeps_invalid_text(tmp_path):
    fb, _ = synthetic_pair(3, 5)
    fb.stations["L"].set(2, "lam", "12°6O'")  # a letter O typed for a zero
    fb.stations["R"].set(1, "use", False)
    io.save_project(fb, tmp_path / "p.phototheo")
    back = io.load(tmp_path / "p.phototheo")
    assert back.stations["L"].get(2, "lam") == "12°6O'"
    assert not back.stations["R"].get(1, "use")
    assert back.settings == fb.settings and back.meta == fb.meta and back.focal == fb.focal


def test_project_versions(tmp_path):
    fb, _ = synthetic_pair(3, 3)
    doc = json.loads(io.project_to_json(fb))
    doc["version"] = 99
    p = tmp_path / "v.phototheo"
    p.write_text(json.dumps(doc))
    with pytest.raises(FieldBookError, match="version 99 is not known"):
        io.load(p)
    p.write_text('{"format": "something else"}')
    with pytest.raises(FieldBookError, match="not a project file"):
        io.load(p)
    p.write_text("{broken")
    with pytest.raises(FieldBookError, match="not a project file"):
        io.load(p)


def test_unknown_suffix_and_missing_file(tmp_path):
    with pytest.raises(FieldBookError, match="no such file"):
        io.load(tmp_path / "nope.csv")
    (tmp_path / "a.doc").write_text("x")
    with pytest.raises(FieldBookError, match="unknown kind"):
        io.load(tmp_path / "a.doc")


_cell = st.text(alphabet=st.sampled_from(list("0123456789.,;-°'\" \tabc\n")), max_size=8)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.lists(_cell, min_size=0, max_size=7), max_size=6), st.booleans())
def test_csv_reader_fuzz_only_known_errors(rows, header):
    head = "point;lambda_L;beta_L;x_L;z_L\n" if header else ""
    text = head + "\n".join(";".join(r) for r in rows)
    try:
        fb = io.read_csv_text(text, "fuzz.csv")
    except FieldBookError:
        return
    obs, problems = fb.observations()  # must not raise either
    for p in problems:
        assert str(p)
    solve_fieldbook(fb)


@pytest.mark.parametrize("patch, needle", [
    ({"settings": {"base_azimuth": "abc"}}, "settings.base_azimuth"),
    ({"settings": {"base_azimuth": None}}, "settings.base_azimuth"),
    ({"settings": {"weighted": "maybe"}}, "settings.weighted"),
    ({"settings": {"model": 5}}, "settings.model"),
    ({"meta": 5}, "meta"),
    ({"settings": []}, "settings"),
    ({"stations": {"Q": []}}, "stations.Q"),
    ({"focal": {"L": "long"}}, "focal"),
])
def test_project_values_of_the_wrong_type_are_refused(tmp_path, patch, needle):
    fb, _ = synthetic_pair(3, 3)
    doc = json.loads(io.project_to_json(fb))
    doc.update(patch)
    p = tmp_path / "t.phototheo"
    p.write_text(json.dumps(doc))
    with pytest.raises(FieldBookError, match=needle):
        io.load(p)


def test_project_words_for_yes_and_no_are_read_as_such(tmp_path):
    fb, _ = synthetic_pair(3, 3)
    doc = json.loads(io.project_to_json(fb))
    doc["settings"]["weighted"] = "no"
    doc["stations"]["L"][1]["use"] = "no"
    doc["settings"]["base_azimuth"] = 450.0
    p = tmp_path / "w.phototheo"
    p.write_text(json.dumps(doc))
    back = io.load(p)
    assert back.settings.weighted is False and not back.stations["L"].get(1, "use")
    assert back.settings.base_azimuth == 90.0


def test_absurd_settings_are_problems_not_crashes():
    fb, _ = synthetic_pair(3, 4)
    for key, value in (("sigma_xz_um", 1e200), ("sigma_xz_um", float("inf")),
                       ("sigma_xz_um", 1e-300), ("sigma_dir_arcsec", 1e300),
                       ("base_azimuth", 1e300), ("base_azimuth", float("nan"))):
        bad = fb.copy()
        setattr(bad.settings, key, value)
        _, problems = bad.observations()
        assert problems and problems[0].column == "settings", (key, value)
