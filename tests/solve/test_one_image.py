"""A new point measured on one plate only: listed, never intersected, and no
reason for ``solve`` to refuse the book."""

import json

import numpy as np

from app.cli import main
from core.run import io
from core.run.pipeline import solve_fieldbook
from tests.synthetic.synth_objects import objects_pair


def _book_with_lone(seed: int = 3):
    fb, _ = objects_pair(seed, n_new=2)
    fb.stations["R"].append({"point": "LONE", "x": "-4.5", "z": "2.25", "use": True})
    return fb


def test_the_solution_lists_it_on_its_image_and_does_not_intersect_it():
    fb = _book_with_lone()
    sol = solve_fieldbook(fb)
    assert sol.success and not sol.skipped
    assert sol.one_image == [("R", "LONE")]
    pts = sol.images["R"].points.to_frame().set_index("point")
    assert pts.loc["LONE", "measured"] and not pts.loc["LONE", "used"]
    assert pts.loc["LONE", "one_image"] and pts.loc["LONE", "x"] == -4.5
    assert "LONE" not in list(sol.images["L"].points.point)
    assert "LONE" not in list(sol.objects.points.point)
    assert "LONE" not in list(sol.parallax.point)
    assert sol.objects.points.ok.all()


def test_its_orientation_is_the_one_without_it():
    fb = _book_with_lone()
    ref, _ = objects_pair(3, n_new=2)
    a, b = solve_fieldbook(fb).images["R"], solve_fieldbook(ref).images["R"]
    assert (a.alpha_deg, a.omega_deg, a.kappa_deg) == (b.alpha_deg, b.omega_deg, b.kappa_deg)


def test_command_line_json_and_text(tmp_path, capsys):
    path = tmp_path / "lone.csv"
    io.write_csv(_book_with_lone(), path)
    assert main(["solve", str(path), "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    lone = [p for p in doc["images"]["R"]["points"] if p["point"] == "LONE"]
    assert len(lone) == 1 and lone[0]["measured"] and not lone[0]["used"]
    assert lone[0]["one_image"] and lone[0]["x0"] is None
    assert not any("one_image" in p for p in doc["images"]["L"]["points"])
    assert all(p["point"] != "LONE" for p in doc["object_points"])
    assert doc["one_image_only"] == [{"point": "LONE", "station": "R"}]
    assert main(["solve", str(path)]) == 0
    out = capsys.readouterr().out
    assert "on one image only (not intersected): LONE (R)" in out
    assert any("LONE" in line and "(on one image only)" in line for line in out.splitlines())


def test_with_lambda_beta_it_orients_its_image_as_before():
    fb, _ = objects_pair(4, n_new=1)
    t = fb.stations["L"]
    row = t.column("point").index("C1")
    t.set(row, "x", "")  # C1 now on R only, with its λ, β
    t.set(row, "z", "")
    sol = solve_fieldbook(fb)
    pts = sol.images["R"].points.to_frame().set_index("point")
    assert pts.loc["C1", "used"] and not pts.loc["C1", "one_image"]
    assert sol.one_image == []


def test_on_a_scan_by_u_v_it_keeps_its_pixels():
    from tests.synthetic.synth_plate import scanned_pair

    fb, _ = scanned_pair(11, 12)
    fb.stations["L"].append({"point": "LONE", "u": "812.5", "v": "640.25", "use": True})
    sol = solve_fieldbook(fb)
    pts = sol.images["L"].points.to_frame().set_index("point")
    assert pts.loc["LONE", "one_image"] and pts.loc["LONE", "u"] == 812.5
    x, z = sol.images["L"].interior.to_mm(812.5, 640.25)
    assert np.isclose(pts.loc["LONE", "x"], float(x)) and np.isclose(pts.loc["LONE", "z"],
                                                                     float(z))
