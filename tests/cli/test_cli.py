"""The command-line contract of §8: JSON shape, exit codes, one-line errors."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from app.cli import main
from core.run import io
from tests.synthetic.synth import synthetic_pair

ROOT = Path(__file__).resolve().parents[2]
SAMPLES = ROOT / "resources" / "samples"
SAMPLE_NAMES = ["general_pair", "convergent_pair", "uniform_pair"]


def run(*args):
    return subprocess.run([sys.executable, "-m", "app", *map(str, args)], cwd=ROOT,
                          capture_output=True, text=True, timeout=120)


@pytest.mark.parametrize("name", SAMPLE_NAMES)
def test_each_sample_json_matches_the_contract_and_the_truth(name):
    out = run("solve", SAMPLES / f"{name}.csv", "--json")
    assert out.returncode == 0, out.stderr
    doc = json.loads(out.stdout)
    truth = json.loads((SAMPLES / f"{name}.truth.json").read_text())
    assert doc["model"] == truth["model"] and doc["frame"] == "azimuth"
    assert set(doc["images"]) == {"L", "R"}
    for st, img in doc["images"].items():
        for key in ("alpha_deg", "omega_deg", "kappa_deg", "sigma_arcsec", "sigma0_mm", "dof",
                    "iterations", "converged", "points"):
            assert key in img
        assert set(img["sigma_arcsec"]) == {"alpha", "omega", "kappa"}
        assert img["converged"] is True
        err = abs((img["alpha_deg"] - truth["images"][st]["alpha_deg"] + 180) % 360 - 180)
        assert err * 3600 < 4 * img["sigma_arcsec"]["alpha"]
        p = img["points"][0]
        assert {"point", "x0", "z0", "v_x", "v_z", "w_x", "w_z", "outlier", "used"} <= set(p)
    assert {"point", "p", "p0", "v_p"} <= set(doc["parallax"][0])
    assert len(doc["parallax"]) == len(doc["images"]["L"]["points"])


def test_the_blunder_sample_flags_its_blunder():
    out = run("solve", SAMPLES / "blunder_pair.csv", "--json")
    doc = json.loads(out.stdout)
    left = {p["point"]: p for p in doc["images"]["L"]["points"]}
    worst = max(left.values(), key=lambda p: max(abs(p["w_x"]), abs(p["w_z"])))
    assert worst["point"] == "7" and worst["outlier"]
    assert not any(p["outlier"] for p in doc["images"]["R"]["points"])


def test_project_file_and_text_summary():
    out = run("solve", SAMPLES / "example.phototheo")
    assert out.returncode == 0
    assert "α =" in out.stdout and "″" in out.stdout and "outliers" in out.stdout


def test_several_files_give_an_array():
    out = run("solve", SAMPLES / "general_pair.csv", SAMPLES / "uniform_pair.csv", "--json")
    assert out.returncode == 0
    doc = json.loads(out.stdout)
    assert isinstance(doc, list) and [d["model"] for d in doc] == ["general", "uniform"]


def test_options_override_the_file():
    out = run("solve", SAMPLES / "general_pair.csv", "--json", "--model", "convergent",
              "--focal", "190")
    doc = json.loads(out.stdout)
    assert doc["model"] == "convergent"
    assert doc["images"]["L"]["omega_deg"] == 0.0 and doc["images"]["L"]["focal_mm"] == 190.0
    out = run("solve", SAMPLES / "general_pair.csv", "--json", "--frame", "base",
              "--base-azimuth", "73°30'00\"")
    doc = json.loads(out.stdout)
    assert doc["frame"] == "base" and -180 < doc["images"]["L"]["alpha_deg"] <= 180


def _one_line_error(out, *needles):
    assert out.returncode == 2, (out.stdout, out.stderr)
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1, out.stderr
    assert "Traceback" not in out.stderr
    for n in needles:
        assert n in lines[0], lines[0]


def test_bad_cell_names_file_point_and_column(tmp_path):
    fb, _ = synthetic_pair(1, 6)
    fb.stations["R"].set(3, "beta", "1°75'")
    path = tmp_path / "book.csv"
    io.write_csv(fb, path)
    line = next(i for i, t in enumerate(path.read_text().splitlines(), 1) if t.startswith("4,"))
    _one_line_error(run("solve", path), str(path), f"line {line},", "point '4'", "'beta_R'",
                    "1°75'")


def test_row_numbers_are_the_files_lines_when_a_station_skips_points(tmp_path):
    p = tmp_path / "gaps.csv"
    p.write_text("# focal: 190\n\npoint;lambda_L;beta_L;x_L;z_L;lambda_R;beta_R;x_R;z_R\n"
                 "1;10;1;0,5;3;9;1;0,4;3\n2;11;2;5;6;;;;\n\n3;12;1;9;3;11;1;8;zz\n")
    _one_line_error(run("solve", p), "line 7,", "point '3'", "'z_R'", "“zz”")


def test_misread_coordinate_is_named_not_a_neighbour(tmp_path):
    text = (SAMPLES / "general_pair.csv").read_text().replace(",18.6481,", ",186481,")
    p = tmp_path / "nodp.csv"
    p.write_text(text)
    _one_line_error(run("solve", p), "point '4'", "'x_L'", "186481", "plate")


@pytest.mark.parametrize("args, needle", [
    (["solve", "missing.csv"], "no such file"),
    (["solve", "x.csv", "--model", "affine"], "invalid choice"),
    (["solve", "x.csv", "--focal", "-3"], "must be positive"),
    (["solve", "x.csv", "--base-azimuth", "12°99'"], "minutes"),
    (["solve", "x.csv", "--report", "out.docx"], ".pdf or .html"),
    (["frobnicate"], "invalid choice"),
])
def test_usage_errors_are_one_line(args, needle):
    _one_line_error(run(*args), needle)


def test_frame_base_needs_azimuth(tmp_path):
    p = tmp_path / "plain.csv"
    p.write_text("point,lambda_L,beta_L,x_L,z_L\nA,10,1,0.5,3\nB,20,2,33,6\nC,15,-1,16,-3\n")
    _one_line_error(run("solve", p, "--frame", "base"), "--base-azimuth")
    # the sample states its base azimuth in its header, so the base frame needs nothing more
    assert run("solve", SAMPLES / "general_pair.csv", "--frame", "base").returncode == 0


def test_geometry_errors_are_bad_input(tmp_path):
    p = tmp_path / "behind.csv"
    p.write_text("point,lambda_L,beta_L,x_L,z_L\nA,10,1,0.5,3\nB,200,2,33,6\nC,15,-1,16,-3\n")
    _one_line_error(run("solve", p), str(p), "'B'", "behind")
    p.write_text("point,lambda_L,beta_L,x_L,z_L\nA,10,1,0.5,3\n")
    _one_line_error(run("solve", p), "at least 2")


def test_not_converging_exits_1(tmp_path, capsys):
    """Three directions that no rotation reconciles: Gauss–Newton wanders for all its
    iterations. Exit code 1, one line naming the image, and the JSON still printed."""
    p = tmp_path / "wandering.csv"
    p.write_text("point,lambda_L,beta_L,x_L,z_L\n1,20.6,11.1,-73.7,-52.5\n2,4.6,4.5,4.6,17\n"
                 "3,24.9,16.7,-6.5,42.3\n")
    code = main(["solve", str(p), "--json"])
    assert code == 1
    out, err = capsys.readouterr()
    assert err.strip() == f"phototheo: {p}: image L: did not converge in 50 iterations"
    data = json.loads(out)
    assert data["images"]["L"]["converged"] is False


def test_internal_errors_never_show_a_traceback(monkeypatch, capsys):
    import core.run.io

    def boom(path):
        raise RuntimeError("boom")

    monkeypatch.setattr(core.run.io, "load", boom)
    assert main(["solve", "whatever.csv"]) == 3
    err = capsys.readouterr().err
    assert "internal error" in err and "Traceback" not in err


@pytest.mark.parametrize("args, needle", [
    (["--sigma-xz", "1e200"], "sigma of image coordinates"),
    (["--sigma-xz", "inf"], "positive and finite"),
    (["--sigma-xz", "1e-300"], "sigma of image coordinates"),
    (["--sigma-dir", "1e300", "--weighted"], "sigma of directions"),
    (["--frame", "base", "--base-azimuth", "1e300"], "0 … 360"),
])
def test_absurd_options_are_bad_input(args, needle):
    _one_line_error(run("solve", SAMPLES / "general_pair.csv", *args), needle)


def test_base_azimuth_is_a_direction_angle():
    a = json.loads(run("solve", SAMPLES / "general_pair.csv", "--json", "--frame", "base",
                       "--base-azimuth", "73.5").stdout)
    b = json.loads(run("solve", SAMPLES / "general_pair.csv", "--json", "--frame", "base",
                       "--base-azimuth", "433.5").stdout)
    assert a["images"]["L"]["alpha_deg"] == pytest.approx(b["images"]["L"]["alpha_deg"],
                                                          abs=1e-9)


def test_a_screenshot_run_prints_nothing_but_its_own_lines_on_stderr(tmp_path):
    """Qt's offscreen plugin says 'does not support propagateSizeHints()' per window: that
    chatter goes to logging, so a script taking screenshots sees an empty stderr."""
    out = tmp_path / "shot.png"
    env = dict(os.environ, QT_QPA_PLATFORM="offscreen", PHOTOTHEO_LOG="")
    run = subprocess.run([sys.executable, "-m", "app", "gui", str(SAMPLES / "survey_pair.csv"),
                          "--screenshot", str(out)], cwd=ROOT, capture_output=True, text=True,
                         timeout=180, env=env)
    assert run.returncode == 0, run.stderr
    assert out.stat().st_size > 10_000
    assert run.stderr == ""
