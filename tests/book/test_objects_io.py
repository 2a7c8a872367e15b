"""Stations and coordinates in field books and projects, the catalogue files, the command line
and every kind of bad input of §10."""

import csv
import json

import ezdxf
import numpy as np
import pytest

from app.cli import main
from core.run import io
from core.run.objects_io import write_points
from core.run.pipeline import solve_fieldbook
from tests.synthetic.synth_objects import objects_pair

HEAD = "point,lambda_L,beta_L,x_L,z_L,lambda_R,beta_R,x_R,z_R,E,N,H\n"


@pytest.fixture(scope="module")
def pair(tmp_path_factory):
    fb, truth = objects_pair(1)
    path = tmp_path_factory.mktemp("obj") / "survey.csv"
    io.write_csv(fb, path)
    return path, fb, truth


def test_csv_keeps_stations_and_coordinates(pair):
    path, fb, _ = pair
    back = io.read_csv(path)
    assert back.objects.keys == fb.objects.keys
    assert back.objects.table == fb.objects.table
    assert back.objects.lines  # messages can name the file's line


def test_project_keeps_stations_and_coordinates(pair, tmp_path):
    _, fb, _ = pair
    io.save_project(fb, tmp_path / "p.phototheo")
    back = io.read_project(tmp_path / "p.phototheo")
    assert back.objects.keys == fb.objects.keys
    assert back.objects.table == fb.objects.table
    assert solve_fieldbook(back).objects.points.to_frame().equals(
        solve_fieldbook(fb).objects.points.to_frame())


def test_computed_directions_are_used_to_orient_and_typed_cells_stay_blank(pair):
    _, fb, truth = pair
    obs, problems = fb.observations()
    assert problems == []
    assert "K1" in list(obs["L"].point) and "P1" not in list(obs["L"].point)
    row = fb.stations["L"].column("point").index("K1")
    assert fb.stations["L"].get(row, "lam") == ""  # nothing typed is changed


def test_json_has_stations_and_object_points(pair, capsys):
    path, _, truth = pair
    assert main(["solve", str(path), "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert set(doc["stations"]) == {"L", "R"}
    assert doc["stations"]["L"] == dict(zip("ENH", truth["stations"]["L"], strict=True))
    pts = {p["point"]: p for p in doc["object_points"]}
    assert set(pts) == set(truth["points"])
    keys = {"point", "kind", "E", "N", "H", "sigma_E", "sigma_N", "sigma_H", "sigma_image_E",
            "sigma_image_N", "sigma_image_H", "ellipse", "v_um", "theodolite"}
    for p in pts.values():
        assert keys <= set(p)
        assert p["kind"] == truth["kinds"][p["point"]]
        assert set(p["ellipse"]) == {"a", "b", "azimuth_deg"} and len(p["v_um"]) == 4
        assert p["sigma_E"] >= p["sigma_image_E"] > 0
    assert pts["C1"]["theodolite"] is not None and set(pts["C1"]["theodolite"]) == \
        {"E", "N", "H", "d_m"}
    assert pts["P1"]["theodolite"] is None
    # the theodolite-only intersection agrees with the images to well under a metre here
    assert pts["C1"]["theodolite"]["d_m"] < 2.0


def test_json_without_stations_has_no_object_keys(capsys):
    from importlib.resources import files

    sample = files("resources.samples") / "general_pair.csv"
    assert main(["solve", str(sample), "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert "stations" not in doc and "object_points" not in doc


def test_points_csv_round_trip(pair, tmp_path, capsys):
    path, fb, _ = pair
    out = tmp_path / "cat.csv"
    assert main(["solve", str(path), "--points", str(out)]) == 0
    rows = list(csv.DictReader(out.open(encoding="utf-8")))
    assert list(rows[0]) == ["point", "kind", "E", "N", "H", "sigma_E", "sigma_N", "sigma_H"]
    sol = solve_fieldbook(fb).objects.points.to_frame().set_index("point")
    assert len(rows) == len(sol)
    for r in rows:
        for c in ("E", "N", "H", "sigma_E", "sigma_N", "sigma_H"):
            assert float(r[c]) == pytest.approx(sol.loc[r["point"], c], abs=6e-5)
        assert r["kind"] == sol.loc[r["point"], "kind"]


def test_points_dxf_round_trip(pair, tmp_path):
    _, fb, truth = pair
    result = solve_fieldbook(fb).objects
    out = tmp_path / "cat.dxf"
    write_points(result, out)
    doc = ezdxf.readfile(out)
    msp = doc.modelspace()
    assert {"control", "new", "base"} <= {layer.dxf.name for layer in doc.layers}
    points = {}
    labels = {e.dxf.text: e.dxf.layer for e in msp.query("TEXT")}
    for e in msp.query("POINT"):
        points.setdefault(e.dxf.layer, []).append(tuple(e.dxf.location))
    assert len(points["control"]) == 11 and len(points["new"]) == 5 and len(points["base"]) == 2
    table = result.points.to_frame().set_index("point")
    for name, layer in labels.items():
        if name in ("L", "R"):
            assert layer == "base"
            continue
        assert layer == table.loc[name, "kind"]
    got = sorted(points["new"])
    want = sorted(tuple(table.loc[n, ["E", "N", "H"]]) for n in table.index
                  if table.loc[n, "kind"] == "new")
    assert np.allclose(got, want, atol=1e-9)
    assert len(msp.query("LINE[layer=='base']")) == 1
    assert list(tmp_path.iterdir()) == [out]  # no temporary file left behind


def test_points_without_stations_is_bad_input(tmp_path, capsys):
    from importlib.resources import files

    sample = files("resources.samples") / "general_pair.csv"
    assert main(["solve", str(sample), "--points", str(tmp_path / "x.csv")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "both stations" in err[0]
    assert main(["solve", str(sample), "--points", str(tmp_path / "x.txt")]) == 2


def _book(tmp_path, header, rows, pair=None):
    """A CSV book made of the synthetic pair's rows under other header lines."""
    path = tmp_path / "bad.csv"
    path.write_text(header + HEAD + rows, encoding="utf-8")
    return path


def _rows(n=None):
    fb, _ = objects_pair(1)
    table = io.wide_table(fb)
    cols = ["point", "lambda_L", "beta_L", "x_L", "z_L", "lambda_R", "beta_R", "x_R", "z_R",
            "E", "N", "H"]
    lines = [",".join(str(r[c]) for c in cols) for r in table.to_dict("records")]
    return "\n".join(lines[:n]) + "\n", fb


GOOD = "# base_azimuth: 63\n"


@pytest.mark.parametrize("header, words", [
    ("# station_L: 5200 7400\n# station_R: 5422.7516 7513.4976 316.5\n",
     ["station_L", "E N without H"]),
    ("# station_L: 5200 7400 312\n# station_L: 5200 7400 312\n", ["station_L", "twice"]),
    ("# station_L: 0 0 0\n# station_R: 10 10 0\n# base_length: 250\n",
     ["base_length", "station R is given twice"]),
    ("# base_length: 0\n", ["base_length", "positive"]),
    ("# station_L: 5200 7400 312\n# station_R: 5200 7400 312\n", ["same spot"]),
    ("# station_L: 5200 7400 312\n", ["station_R", "not given"]),
    ("", ["coordinates", "stations are not given"]),
    ("# station_L: 5200 7400 312\n# station_R: 5422.7516 7513.4976 316.5\n# curvature: maybe\n",
     ["curvature", "on or off"]),
])
def test_bad_stations_are_one_line_naming_the_key(tmp_path, capsys, header, words):
    rows, _ = _rows()
    path = _book(tmp_path, GOOD + header, rows)
    assert main(["solve", str(path), "--json"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err
    for w in words:
        assert w in err[0], err[0]
    assert "Traceback" not in err[0]


def test_base_length_without_azimuth_is_named(tmp_path, capsys):
    rows, _ = _rows()
    path = _book(tmp_path, "# base_length: 250\n", rows)
    assert main(["solve", str(path)]) == 2
    assert "base_azimuth" in capsys.readouterr().err


def test_half_coordinates_name_the_point_and_column(tmp_path, capsys):
    rows, fb = _rows()
    rows = rows.replace(fb.objects.table.get(0, "H"), "", 1)
    st = fb.objects.keys
    header = GOOD + f"# station_L: {st['station_L']}\n# station_R: {st['station_R']}\n"
    path = _book(tmp_path, header, rows)
    assert main(["solve", str(path)]) == 2
    err = capsys.readouterr().err
    assert "point 'K1'" in err and "'H'" in err and "E, N and H" in err


def test_nearly_parallel_rays_keep_their_row_without_coordinates(capsys):
    from core.photo.geometry import rotation
    from tests.synthetic.synth_objects import objects_pair as make

    fb, truth = make(2, n_new=2)
    # a new point far beyond: where the left ray's direction falls on the right image, but for a
    # hair (0.05 mm at f = 190 mm: 0.015°), so the rays are nearly parallel
    m = {s: rotation(*np.radians(list(truth["images"][s].values()))) for s in ("L", "R")}
    v = m["R"] @ (np.array([10.0, 190.0, 1.0]) @ m["L"])
    for st, x, z in (("L", 10.0, 1.0), ("R", 190 * v[0] / v[1] + 0.05, 190 * v[2] / v[1])):
        fb.stations[st].append({"point": "FAR", "x": f"{x:.4f}", "z": f"{z:.4f}", "use": True})
    sol = solve_fieldbook(fb)
    row = sol.objects.points.to_frame().set_index("point").loc["FAR"]  # as a library user
    assert row["status"] == "parallel" and "FAR" in row["message"]
    assert np.isnan(row["E"]) and np.isnan(row["sigma_E"])
    from core.run.serialize import solution_to_dict

    d = {p["point"]: p for p in solution_to_dict(sol)["object_points"]}
    assert d["FAR"]["E"] is None and d["FAR"]["ellipse"] is None
    assert json.dumps(solution_to_dict(sol), allow_nan=False)


def test_a_new_point_on_one_image_only_is_no_problem():
    fb, _ = objects_pair(2, n_new=1)
    fb.stations["L"].append({"point": "LONE", "x": "3.0", "z": "1.0", "use": True})
    obs, problems = fb.observations()
    assert not [p for p in problems if p.point == "LONE"]
    i = list(obs["L"].point).index("LONE")
    assert obs["L"].lone[i] and obs["L"].measured[i] and not obs["L"].use[i]
    assert obs["L"].x[i] == 3.0 and np.isnan(obs["L"].lam[i])


def test_a_point_behind_a_camera_is_named(capsys):
    fb, _ = objects_pair(2, n_new=1)
    for st, x in (("L", "-5.0"), ("R", "40.0")):  # rays that diverge: they meet behind
        fb.stations[st].append({"point": "BACK", "x": x, "z": "0.0", "use": True})
    row = solve_fieldbook(fb).objects.points.to_frame().set_index("point").loc["BACK"]
    assert row["status"] == "behind" and "behind a camera" in row["message"]


def test_an_unwritable_catalogue_is_one_line_naming_the_file(pair, tmp_path, capsys):
    path, _, _ = pair
    out = tmp_path / "no" / "such" / "folder" / "cat.dxf"
    assert main(["solve", str(path), "--points", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and str(out) in err[0] and err[0].count(str(out)) == 1


def test_xlsx_book_with_stations_and_coordinates(pair, tmp_path):
    import pandas as pd

    _, fb, _ = pair
    out = tmp_path / "survey.xlsx"
    with pd.ExcelWriter(out) as xw:
        io.wide_table(fb).to_excel(xw, sheet_name="book", index=False)
        pd.DataFrame(list(fb.objects.keys.items()) + [("base_azimuth", "63")]).to_excel(
            xw, sheet_name="project", index=False, header=False)
    back = io.read_xlsx(out)
    assert back.objects.keys == fb.objects.keys
    assert back.objects.table.column("point") == fb.objects.table.column("point")
    sol = solve_fieldbook(back)
    assert sol.objects is not None and len(sol.objects.points) == 16


def test_a_new_point_without_stations_is_named_not_dropped():
    fb, _ = objects_pair(2, n_new=1)
    fb.objects.keys = {}
    fb.objects.table = fb.objects.table.take([])
    for st in ("L", "R"):  # the coordinate points go: without stations they cannot orient
        t = fb.stations[st]
        fb.stations[st] = t.take([i for i, p in enumerate(t.cells("point"))
                                  if not p.startswith("K")])
    obs, problems = fb.observations()
    assert [p.point for p in problems] == ["P1", "P1"]
    assert "stations" in problems[0].message
    assert "P1" not in list(obs["L"].point)


def test_a_coordinate_point_seen_on_one_image_orients_that_image_only():
    fb, _ = objects_pair(3)
    t = fb.stations["R"]
    row = t.column("point").index("K1")
    t.set(row, "x", "")  # not measured on the right plate (§9)
    t.set(row, "z", "")
    sol = solve_fieldbook(fb)
    assert sol.success and not sol.skipped
    assert "K1" in list(sol.images["L"].points.point)
    assert "K1" not in list(sol.objects.points.point)  # not on both images: no intersection
    assert sol.objects.points.ok.all()
