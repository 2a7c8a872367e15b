"""`phototheo fiducials` (§12): verdicts, JSON keys, -o, batch lines, bad input (one line)."""

import json
import math

import numpy as np
import pytest
import tifffile
from PIL import Image

from app.cli import main
from core.run import io
from tests.synthetic.marks_synth import as_uint8, as_uint16, render

LAYOUT = {"A": (-25.0, 0.0), "B": (25.0, 0.0), "C": (0.0, 18.0), "D": (0.0, -18.0),
          "E": (-24.0, 17.0), "F": (24.0, -17.0)}
PITCH = 0.04


def _plate(seed=1, **kw):
    args = dict(pitch=PITCH, half_mm=0.6, size_mm=(60.0, 46.0), layout=LAYOUT,
                shift=(40.0, -25.0), turn_deg=2.0, noise=2.0, grain=0.02)
    args.update(kw)
    return render(seed, **args)


def _book(tmp_path, name="book.csv", *, pixel_mm=True, hints=True, covered_r=("C",),
          jpeg_dpi=True, pitch_l=PITCH):
    """A book with station L on a 16-bit TIFF (pixel_mm_L) and R on a JPEG whose pitch is its
    dpi tag; R's mark C covered. Returns the book's path and the truth per station."""
    pl, pr = _plate(1), _plate(2, kind="cross", covered=covered_r, dark=False)
    tifffile.imwrite(tmp_path / f"{name}_L.tif", as_uint16(pl.image))
    dpi = (25.4 / PITCH, 25.4 / PITCH) if jpeg_dpi else None
    img = Image.fromarray(as_uint8(pr.image))
    img.save(tmp_path / f"{name}_R.jpg", quality=90, **({"dpi": dpi} if dpi else {}))
    lines = [f"# scan_L: {name}_L.tif", "# interior_L: affine", f"# scan_R: {name}_R.jpg",
             "# interior_R: similarity"]
    if pixel_mm:
        lines.append(f"# pixel_mm_L: {pitch_l}")
    if hints:
        lines += ["# fiducial_mark_L: cross", "# fiducial_size_L: 1.2"]
    for st in "LR":
        lines += [f"# fiducial_{st}: {n} {x:g} {z:g}" for n, (x, z) in LAYOUT.items()]
    lines += ["point,lambda_L,beta_L,x_L,z_L,lambda_R,beta_R,x_R,z_R", "1,10,1,2,3,12,1,3,4"]
    path = tmp_path / name
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path, {"L": pl.truth, "R": pr.truth}


def _run(capsys, *args):
    code = main(["fiducials", *map(str, args)])
    out = capsys.readouterr()
    return code, out.out, out.err


def test_json_has_the_section_12_keys_and_the_truth(tmp_path, capsys):
    path, truth = _book(tmp_path)
    code, out, err = _run(capsys, path, "--json")
    assert code == 1, err  # R's mark C is covered
    doc = json.loads(out)
    assert set(doc["stations"]) == {"L", "R"}
    for st, s in doc["stations"].items():
        assert s["scan"] == f"book.csv_{st}.jpg".replace(".jpg", ".tif" if st == "L" else ".jpg")
        for m in s["marks"]:
            assert set(m) >= {"name", "u", "v", "sigma_u_px", "sigma_v_px", "score", "status",
                              "message"}
            if m["status"] == "found":
                tu, tv = truth[st][m["name"]]
                assert math.hypot(m["u"] - tu, m["v"] - tv) < 0.3  # JPEG, 8 bits
                assert 0 < m["sigma_u_px"] < 0.1
            else:
                assert (st, m["name"], m["status"]) == ("R", "C", "not found")
                assert m["u"] is None and m["message"]
        ior = s["interior"]
        assert ior["model"] == ("affine" if st == "L" else "similarity")
        assert {"model", "sigma0_um", "dof", "residuals"} <= set(ior)
    assert doc["stations"]["R"]["pixel_mm"] == pytest.approx(PITCH, rel=2e-3)  # the dpi tag


def test_o_fills_u_v_of_the_found_marks_and_keeps_the_rest(tmp_path, capsys):
    path, truth = _book(tmp_path)
    before = path.read_text(encoding="utf-8")
    out = tmp_path / "out.csv"
    code, text, err = _run(capsys, path, "-o", out)
    assert code == 1 and path.read_text(encoding="utf-8") == before  # the book untouched
    written = out.read_text(encoding="utf-8").splitlines()
    for old, new in zip(before.splitlines(), written, strict=True):
        if old.startswith("# fiducial_R: C") or not old.startswith(("# fiducial_L:",
                                                                      "# fiducial_R:")):
            assert old == new  # the covered mark keeps its line, everything else as typed
        else:
            assert new.startswith(old + " ")
    fb = io.load(out)
    for st, plate in fb.plates.items():
        for f in plate.fiducials:
            if f.measured:
                assert math.hypot(f.u_px - truth[st][f.name][0],
                                  f.v_px - truth[st][f.name][1]) < 0.3
    assert [f.measured for f in fb.plates["R"].fiducials].count(False) == 1
    assert "R: 5 of 6 marks found" in text and "C (not found" in text


def test_batch_prints_one_line_per_plate(tmp_path, capsys):
    a, _ = _book(tmp_path, "a.csv", covered_r=())
    b, _ = _book(tmp_path, "b.csv")
    code, out, err = _run(capsys, a, b, "--station", "R")
    lines = out.strip().splitlines()
    assert code == 1 and err == "" and len(lines) == 2
    assert lines[0].startswith(f"{a} R: all 6 marks found, σ0 ")
    assert "µm (similarity)" in lines[0]
    assert lines[1].startswith(f"{b} R: 5 of 6 marks found") and "look at: C" in lines[1]


def test_every_mark_found_is_exit_0(tmp_path, capsys):
    path, _ = _book(tmp_path)
    code, out, err = _run(capsys, path, "--station", "L")
    assert code == 0, err
    assert "L: all 6 marks found" in out


def _one_line(err):
    assert err.count("\n") == 1 and err.startswith("phototheo: ") and "Traceback" not in err


@pytest.mark.parametrize("case, words", [
    ("no pitch", "no pitch for the scan of station R"),
    ("pitch 2x", "the pitch or the scan is not what the field book says"),
    ("no scan file", "the scan is not there"),
    ("bad hint", "fiducial_mark_L: 'star' is not"),
])
def test_bad_input_is_exit_2_with_one_line(tmp_path, capsys, case, words):
    path, _ = _book(tmp_path, jpeg_dpi=case != "no pitch", pitch_l=2 * PITCH if case == "pitch 2x"
                    else PITCH)
    if case == "no scan file":
        (tmp_path / "book.csv_L.tif").unlink()
    if case == "bad hint":
        path.write_text(path.read_text().replace("mark_L: cross", "mark_L: star"))
    station = "R" if case == "no pitch" else "L"
    out = tmp_path / "out.csv"
    code, text, err = _run(capsys, path, "--station", station, "-o", out)
    assert code == 2 and text == "" and not out.exists()
    _one_line(err)
    assert words in err, err


def test_nothing_found_writes_nothing(tmp_path, capsys):
    path, _ = _book(tmp_path, covered_r=tuple(LAYOUT))
    out = tmp_path / "out.csv"
    code, text, err = _run(capsys, path, "--station", "R", "-o", out)
    assert code == 1 and not out.exists()
    assert "R: no marks found" in text


def test_a_scan_without_marks_is_a_verdict_not_an_error(tmp_path, capsys):
    path, _ = _book(tmp_path)
    tifffile.imwrite(tmp_path / "book.csv_L.tif",
                     np.full((1150, 1500), 30000, np.uint16))
    code, text, err = _run(capsys, path, "--station", "L")
    assert code == 1 and "no marks found" in text and err == ""


def test_an_rgb_tiff_read_in_place_and_a_project_written_whole(tmp_path, capsys):
    """An uncompressed RGB TIFF is memory-mapped (only the windows are read); a project file's
    -o is the project with the marks measured."""
    from core.book.plate import PlateSetup
    from core.photo.interior import Fiducial
    from core.run.project_file import save_project

    pl = _plate(4)
    grey = as_uint8(pl.image)
    tifffile.imwrite(tmp_path / "rgb.tif", np.dstack([grey, grey, grey]), photometric="rgb")
    fb = io.load(str(_book(tmp_path)[0]))
    fb.plates = {"L": PlateSetup("rgb.tif", "affine", PITCH, None,
                                 [Fiducial(n, x, z) for n, (x, z) in LAYOUT.items()])}
    project = tmp_path / "p.phototheo"
    save_project(fb, project)
    out = tmp_path / "out.phototheo"
    code, text, err = _run(capsys, project, "-o", out)
    assert code == 0, err
    for f in io.load(str(out)).plates["L"].fiducials:
        assert math.hypot(f.u_px - pl.truth[f.name][0], f.v_px - pl.truth[f.name][1]) < 0.2


def test_json_of_several_books_is_an_array(tmp_path, capsys):
    a, _ = _book(tmp_path, "a.csv")
    b, _ = _book(tmp_path, "b.csv")
    code, out, err = _run(capsys, a, b, "--station", "L", "--json")
    docs = json.loads(out)
    assert code == 0 and [d["book"] for d in docs] == [str(a), str(b)]


def _shifted_book(tmp_path, shift):
    """Station L only, on a 2250 × 2000 px scan whose plate lies ``shift`` px off its centre."""
    pl = render(4, pitch=PITCH, half_mm=0.6, size_mm=(90.0, 80.0), layout=LAYOUT, shift=shift,
                turn_deg=1.5, noise=2.0)
    tifffile.imwrite(tmp_path / "far.tif", as_uint16(pl.image))
    lines = ["# scan_L: far.tif", "# interior_L: affine", f"# pixel_mm_L: {PITCH}",
             "# fiducial_mark_L: cross", "# fiducial_size_L: 1.2"]
    lines += [f"# fiducial_L: {n} {x:g} {z:g}" for n, (x, z) in LAYOUT.items()]
    lines += ["point,lambda_L,beta_L,x_L,z_L", "1,10,1,2,3"]
    path = tmp_path / "far.csv"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path, pl.truth


def test_search_px_finds_a_plate_600_px_off_the_scan_s_centre(tmp_path, capsys):
    path, truth = _shifted_book(tmp_path, (430.0, 420.0))  # 601 px off
    code, out, _ = _run(capsys, path, "--json")
    assert code == 1 and not any(m["status"] == "found"
                                 for m in json.loads(out)["stations"]["L"]["marks"])
    code, out, err = _run(capsys, path, "--json", "--search-px", "650")
    assert code == 0, err
    for m in json.loads(out)["stations"]["L"]["marks"]:
        tu, tv = truth[m["name"]]
        assert math.hypot(m["u"] - tu, m["v"] - tv) < 0.1


@pytest.mark.parametrize("value", ["0", "-40", "abc", "nan", "inf", "1e9"])
def test_a_bad_search_px_is_exit_2_with_one_line(tmp_path, capsys, value):
    path, _ = _shifted_book(tmp_path, (0.0, 0.0))
    code, out, err = _run(capsys, path, f"--search-px={value}")
    assert code == 2 and out == "" and len(err.strip().splitlines()) == 1, err
    assert "search" in err
