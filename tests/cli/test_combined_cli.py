"""`phototheo solve` with `# adjustment: combined` (§14): the JSON keys, the text, bad input."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from app.cli import main
from core.photo.geometry import rotation
from core.run import io
from tests.synthetic.synth import synthetic_pair
from tests.synthetic.synth_objects import objects_pair


def _book(**settings):
    fb, truth = objects_pair(seed=5, n_dir=6, n_coord=2, n_new=10, sigma_xz_um=5.0,
                             sigma_dir_arcsec=3.0)
    fb.settings.sigma_xz_um = 5.0
    fb.settings.adjustment = "combined"
    for k, v in settings.items():
        setattr(fb.settings, k, v)
    return fb, truth


def _run(capsys, fb, tmp_path, *extra):
    path = tmp_path / "book.csv"
    io.write_csv(fb, path)
    code = main(["solve", str(path), *extra])
    out = capsys.readouterr()
    return code, out.out, out.err


def _drop(fb, st, name):
    t = fb.stations[st]
    i = t.column("point").index(name)
    t.remove(i, 1)


def test_json_has_the_keys_of_section_14(capsys, tmp_path):
    fb, truth = _book()
    code, out, err = _run(capsys, fb, tmp_path, "--json")
    assert code == 0, err
    doc = json.loads(out)
    assert doc["adjustment"] == "combined"
    assert 0.5 < doc["sigma0"] < 1.5
    assert set(doc["groups"]) == {"image", "direction", "coordinate"}
    for g in doc["groups"].values():
        assert "variance_factor" in g
    for st in "LR":
        pts = {p["point"]: p for p in doc["images"][st]["points"]}
        c1 = pts["C1"]
        for key in ("v_lambda_arcsec", "v_beta_arcsec", "w_lambda", "w_beta"):
            assert math.isfinite(c1[key])
        assert pts["K1"]["v_lambda_arcsec"] is None  # computed from coordinates: no observation
    cat = {p["point"]: p for p in doc["object_points"]}
    for name, (e, n, h) in truth["points"].items():
        p = cat[name]
        assert abs(p["E"] - e) < 5 * p["sigma_E"] + 1e-9
        assert abs(p["N"] - n) < 5 * p["sigma_N"] + 1e-9
        assert abs(p["H"] - h) < 5 * p["sigma_H"] + 1e-9
    assert cat["K1"]["w_E"] is not None and cat["C1"]["w_E"] is None
    assert 0 < cat["K1"]["r_E"] < 1
    cov = np.array(doc["covariance_angles_arcsec2"])
    assert cov.shape == (6, 6) and np.allclose(cov, cov.T)
    assert math.sqrt(cov[1, 1]) == pytest.approx(doc["images"]["L"]["sigma_arcsec"]["omega"])
    p = cat["P1"]
    assert math.sqrt(p["covariance_m2"][2][2]) == pytest.approx(p["sigma_H"])


def test_separate_json_is_unchanged(capsys, tmp_path):
    fb, _ = _book(adjustment="separate")
    code, out, _ = _run(capsys, fb, tmp_path, "--json")
    assert code == 0
    doc = json.loads(out)
    assert not {"adjustment", "sigma0", "groups"} & set(doc)
    assert "v_lambda_arcsec" not in doc["images"]["L"]["points"][0]
    assert "w_E" not in doc["object_points"][0]


def test_text_says_which_adjustment_and_shows_the_directions(capsys, tmp_path):
    fb, _ = _book()
    code, out, _ = _run(capsys, fb, tmp_path)
    assert code == 0
    assert "adjustment: combined" in out
    assert "directions at L (combined adjustment):" in out and "v_λ ″" in out
    fb.settings.adjustment = "separate"
    code, out, _ = _run(capsys, fb, tmp_path)
    assert "adjustment: separate" in out and "directions at L" not in out


def test_combined_without_stations_is_one_line_exit_2(capsys, tmp_path):
    fb, _ = synthetic_pair(seed=1, n=8)
    fb.settings.adjustment = "combined"
    code, out, err = _run(capsys, fb, tmp_path)
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and "needs both stations" in err and "Traceback" not in err


def test_point_on_one_image_only_is_listed_not_adjusted(capsys, tmp_path):
    fb, _ = _book()
    _drop(fb, "R", "P2")
    code, out, err = _run(capsys, fb, tmp_path, "--json")
    assert code == 0, err
    doc = json.loads(out)
    assert any("'P2'" in m and "image L only" in m for m in doc["not_adjusted"])
    assert "P2" not in {p["point"] for p in doc["object_points"]}


def test_fixed_coordinates_that_contradict_the_directions_are_flagged(capsys, tmp_path):
    """C2's coordinates 3 m off (about 100σ of a 3″ direction at 2 km), held fixed: its
    directions are flagged as outliers, nothing is hidden."""
    fb, truth = _book(sigma_enh_m=0.0)
    e, n, h = truth["points"]["C2"]
    fb.objects.table.append({"point": "C2", "E": f"{e + 3.0:.4f}", "N": f"{n - 1.0:.4f}",
                             "H": f"{h:.4f}"})
    code, out, err = _run(capsys, fb, tmp_path, "--json")
    assert code == 0, err
    doc = json.loads(out)
    flagged = {st: {p["point"] for p in doc["images"][st]["points"] if p["outlier_direction"]}
               for st in "LR"}
    assert "C2" in flagged["L"] | flagged["R"]
    c2 = next(p for p in doc["images"]["L"]["points"] if p["point"] == "C2")
    assert max(abs(c2["w_lambda"]), abs(c2["v_lambda_arcsec"]) / 3) > 10
    cat = {p["point"]: p for p in doc["object_points"]}
    assert cat["C2"]["adjustment"] == "fixed" and cat["C2"]["sigma_E"] == 0.0
    code, text, _ = _run(capsys, fb, tmp_path)
    assert "OUTLIER" in text


def test_singular_geometry_is_named(capsys, tmp_path):
    """P4's ray on R made parallel to its ray on L: no intersection, the point is named."""
    fb, truth = _book()
    ang = truth["images"]
    m = {s: rotation(*np.radians([ang[s]["alpha_deg"], ang[s]["omega_deg"],
                                  ang[s]["kappa_deg"]])) for s in "LR"}
    t = fb.stations["L"]
    i = t.column("point").index("P4")
    ray = np.array([float(t.get(i, "x")), 190.0, float(t.get(i, "z"))]) @ m["L"]
    q = m["R"] @ ray
    r = fb.stations["R"]
    j = r.column("point").index("P4")
    r.set(j, "x", f"{190.0 * q[0] / q[1]:.4f}")
    r.set(j, "z", f"{190.0 * q[2] / q[1]:.4f}")
    code, out, err = _run(capsys, fb, tmp_path)
    assert code == 2 and err.count("\n") == 1
    assert "P4" in err and "Traceback" not in err


def test_zero_sigma_of_directions_is_refused(capsys, tmp_path):
    fb, _ = _book(sigma_dir_arcsec=0.0)
    code, _, err = _run(capsys, fb, tmp_path)
    assert code == 2 and "sigma_dir_arcsec" in err and err.count("\n") == 1


@pytest.mark.parametrize("line, reason", [("# adjustment: both", "adjustment must be one of"),
                                          ("# sigma_enh_m: -1", "sigma_enh_m"),
                                          ("# variance_components: maybe", "variance_components")])
def test_bad_settings_name_the_key(capsys, tmp_path, line, reason):
    fb, _ = _book()
    path = tmp_path / "book.csv"
    io.write_csv(fb, path)
    text = path.read_text().splitlines()
    key = line.split(":")[0]
    text = [line if t.startswith(key + ":") else t for t in text]
    path.write_text("\n".join(text) + "\n")
    code = main(["solve", str(path)])
    err = capsys.readouterr().err
    assert code == 2 and reason in err and err.count("\n") == 1


def test_points_catalogue_has_the_combined_coordinates_and_sigma(capsys, tmp_path):
    fb, _ = _book()
    code, out, err = _run(capsys, fb, tmp_path, "--json", "--points", str(tmp_path / "c.csv"))
    assert code == 0, err
    cat = {p["point"]: p for p in json.loads(out)["object_points"]}
    rows = (tmp_path / "c.csv").read_text().splitlines()
    assert rows[0] == "point,kind,E,N,H,sigma_E,sigma_N,sigma_H"
    assert len(rows) == 1 + len(cat)
    for row in rows[1:]:
        name, _kind, e, *_rest, s_h = row.split(",")
        assert float(e) == pytest.approx(cat[name]["E"], abs=1e-4)
        assert float(s_h) == pytest.approx(cat[name]["sigma_H"], abs=1e-4)
