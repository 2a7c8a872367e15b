"""`phototheo solve` on scanned plates (§9): JSON keys, the text summary, bad plates."""

import json
import shutil

import numpy as np
import pytest

from app.cli import main
from core.run import io
from core.run.pipeline import solve_fieldbook
from core.run.serialize import solution_to_dict
from resources import samples
from tests.synthetic.synth_plate import true_interior

SAMPLES = io.Path(samples.__file__).parent
SCANNED = SAMPLES / "scanned_pair.csv"
TRUTH = json.loads((SAMPLES / "scanned_pair.truth.json").read_text())


def _json(capsys, *args):
    code = main(["solve", *map(str, args), "--json"])
    out = capsys.readouterr()
    return code, json.loads(out.out) if out.out else None, out.err


def test_json_of_the_scanned_sample_has_the_section_9_keys(capsys):
    code, doc, err = _json(capsys, SCANNED)
    assert code == 0, err
    for st, img in doc["images"].items():
        ior = img["interior"]
        assert ior["model"] == "affine" and ior["dof"] == 2 * 8 - 6
        assert [r["name"] for r in ior["residuals"]] == [f"F{i}" for i in range(1, 9)]
        assert all(set(r) == {"name", "v_x_um", "v_z_um"} for r in ior["residuals"])
        assert 2.0 < ior["sigma0_um"] < 15.0  # the marks were measured to 0.3 px = 6.4 µm
        for p in img["points"]:
            for key in ("measured", "x0", "z0", "sigma_x0_mm", "sigma_z0_mm", "u0", "v0"):
                assert key in p, (st, p["point"], key)
            on_scan = p["point"] not in ("1", "2") and p["measured"]
            assert ("u" in p and "v" in p) == on_scan
            if not p["measured"]:
                assert p["used"] is False and p["v_x"] is None and p["w_z"] is None
                assert p["x"] is None and p["sigma_x0_mm"] > 0
        unmeasured = [p["point"] for p in img["points"] if not p["measured"]]
        assert unmeasured == TRUTH["plates"][st]["unmeasured"]


def test_predicted_pixels_of_unmeasured_points_find_the_targets(capsys):
    _, doc, _ = _json(capsys, SCANNED)
    for st, img in doc["images"].items():
        drawn = TRUTH["plates"][st]["points_px"]
        for p in img["points"]:
            # The drawn target is where the exact point lies; the prediction is off by the
            # theodolite's 3″ (~0.15 px) and the interior orientation (~0.3 px marks).
            du, dv = p["u0"] - drawn[p["point"]][0], p["v0"] - drawn[p["point"]][1]
            assert np.hypot(du, dv) < 2.0, (st, p["point"], du, dv)


def test_the_interior_orientation_recovers_the_scan_distortion():
    fb = io.load(SCANNED)
    for st, plate in fb.plates.items():
        r = plate.fit()
        sx, sz = TRUTH["plates"][st]["distortion"][:2]
        assert abs(r.scale_x_ppm - sx) < 100 and abs(r.scale_z_ppm - sz) < 100
        h = np.array(TRUTH["plates"][st]["interior_matrix"])
        corners = np.array([[0, 0], [8786, 0], [0, 6424], [8786, 6424]], float)
        x, z = r.to_mm(*corners.T)
        xt, zt = h[0, 0] * corners[:, 0] + h[0, 1] * corners[:, 1] + h[0, 2], \
            h[1, 0] * corners[:, 0] + h[1, 1] * corners[:, 1] + h[1, 2]
        assert np.abs(x - xt).max() < 0.015 and np.abs(z - zt).max() < 0.015  # mm
        assert np.allclose(h, true_interior(st))


def test_section_8_keys_stay_as_they_were(capsys):
    _, doc, _ = _json(capsys, SAMPLES / "general_pair.csv")
    img = doc["images"]["L"]
    assert "interior" not in img
    p = img["points"][0]
    assert {"point", "x", "z", "x0", "z0", "v_x", "v_z", "r_x", "r_z", "w_x", "w_z", "outlier",
            "used"} <= set(p)
    assert p["measured"] is True and "u" not in p and "u0" not in p and p["sigma_x0_mm"] > 0


def test_solve_needs_no_scan_file(tmp_path, capsys):
    shutil.copy(SCANNED, tmp_path / "scanned_pair.csv")  # the PNGs stay behind
    code, doc, err = _json(capsys, tmp_path / "scanned_pair.csv")
    assert code == 0 and err == "" and doc["images"]["L"]["interior"]["model"] == "affine"


def test_text_summary_shows_the_interior_and_the_predictions(capsys):
    assert main(["solve", str(SCANNED)]) == 0
    out = capsys.readouterr().out
    assert "interior orientation: affine, 8 marks" in out and "ppm" in out
    assert "predicted positions of the points not measured" in out
    assert "(not measured: predicted)" in out


@pytest.mark.parametrize("edit,message", [
    (lambda t: t.replace("# fiducial_L: F1", "# fiducial_L: F2"), "'F2' is measured twice"),
    (lambda t: t.replace("interior_L: affine", "interior_L: projective").replace(
        "# fiducial_L: F5", "#").replace("# fiducial_L: F6", "#").replace("# fiducial_L: F7", "#")
        .replace("# fiducial_L: F8", "#").replace("# fiducial_L: F4", "#"),
     "at least 4 measured fiducial marks, there are 3"),
    (lambda t: t.replace("# interior_L: affine\n", ""), "u, v need the interior orientation"),
])
def test_bad_plates_exit_2_with_one_line(tmp_path, capsys, edit, message):
    text = SCANNED.read_text()
    p = tmp_path / "bad.csv"
    p.write_text(edit(text))
    code = main(["solve", str(p)])
    err = capsys.readouterr().err
    assert code == 2 and len(err.strip().splitlines()) == 1 and message in err, err


def test_serialized_solution_is_plain_json():
    sol = solve_fieldbook(io.load(SCANNED))
    text = json.dumps(solution_to_dict(sol), allow_nan=False)
    assert '"ellipse_px"' in text
