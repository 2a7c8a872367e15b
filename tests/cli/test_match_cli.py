"""``phototheo match`` (§13): exit codes, the JSON, -o filling empty cells only, and bad input
as one line on stderr."""

import csv
import json

import pytest

from app.cli import main
from tests.synthetic.synth_match import Scene, scene_book, write_scene


@pytest.fixture(scope="module")
def book(tmp_path_factory):
    sc = Scene(seed=4)
    sc.render(2)
    fb, truth = scene_book(sc, 10, 6, seed=4)
    return write_scene(sc, fb, tmp_path_factory.mktemp("match")), truth


def _one_line(capsys):
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "Traceback" not in err[0]
    return err[0]


def _rows(path):
    with open(path, newline="", encoding="utf-8") as fh:
        lines = [ln for ln in fh if not ln.startswith("#")]
    return {r["point"]: r for r in csv.DictReader(lines)}


def test_json_and_exit_code(book, capsys):
    path, truth = book
    code = main(["match", str(path), "--json"])
    doc = json.loads(capsys.readouterr().out)
    statuses = [m["status"] for m in doc["matches"]]
    assert code == (0 if set(statuses) == {"matched"} else 1)
    assert [m["point"] for m in doc["matches"]] == list(truth["points"])
    for m in doc["matches"]:
        assert list(m)[:10] == ["point", "from", "to", "u", "v", "sigma_u_px", "sigma_v_px",
                                "score", "status", "epipolar_px"]
        if m["status"] == "matched":
            tu, tv = truth["points"][m["point"]]
            assert abs(m["u"] - tu) < 1.0 and abs(m["v"] - tv) < 1.0


def test_text_summary(book, capsys):
    path, _ = book
    main(["match", str(path), "--to", "R"])
    out = capsys.readouterr().out
    assert "points matched" in out and "P1" in out


def test_output_fills_empty_cells_and_keeps_the_rest(book, tmp_path, capsys):
    path, _ = book
    out = tmp_path / "filled.csv"
    main(["match", str(path), "-o", str(out), "--json"])
    doc = json.loads(capsys.readouterr().out)
    before, after = _rows(path), _rows(out)
    for name, row in before.items():
        for col, text in row.items():
            if text != "":
                assert after[name][col] == text, (name, col)
    for m in doc["matches"]:
        r = after[m["point"]]
        if m["status"] == "matched":
            assert float(r["u_R"]) == pytest.approx(m["u"], abs=1e-3)
        else:
            assert r["u_R"] == "" and r["v_R"] == ""
    assert main(["solve", str(out)]) == 0  # the filled book solves, its new points intersected


def test_to_the_plate_they_came_from_is_nothing(book, capsys):
    path, _ = book
    assert main(["match", str(path), "--to", "L"]) == 0
    assert "nothing to match" in capsys.readouterr().out


@pytest.mark.parametrize("change, words", [
    (lambda t: t.replace("# scan_R: terrain_R.png\n", ""), "plate R has no scan"),
    (lambda t: t.replace("terrain_R.png", "missing.png"), "missing.png"),
    (lambda t: t.replace("# interior_R: pitch\n", ""), "interior orientation"),
])
def test_bad_books_are_one_line(book, tmp_path, capsys, change, words):
    path, _ = book
    bad = tmp_path / "bad.csv"
    bad.write_text(change(path.read_text(encoding="utf-8")), encoding="utf-8")
    for png in path.parent.glob("*.png"):
        (tmp_path / png.name).write_bytes(png.read_bytes())
    assert main(["match", str(bad)]) == 2
    assert words in _one_line(capsys)


def test_bad_output_and_missing_book_are_one_line(book, tmp_path, capsys):
    path, _ = book
    assert main(["match", str(path), "-o", str(tmp_path / "x.pdf")]) == 2
    assert ".csv" in _one_line(capsys)
    assert main(["match", str(tmp_path / "none.csv")]) == 2
    assert "none.csv" in _one_line(capsys)


def test_a_16_bit_rgb_tiff_is_read_as_grey_slices(book, tmp_path, capsys):
    import numpy as np
    import tifffile
    from PIL import Image

    from app.cli_match import GreyScan, load_grey

    path, _ = book
    grey = np.asarray(Image.open(path.parent / "terrain_R.png"), dtype=np.uint16) * 256
    rgb = np.stack([grey, grey, grey], axis=-1)
    tifffile.imwrite(tmp_path / "terrain_R.tif", rgb)  # uncompressed: memory-mapped
    img = load_grey(tmp_path / "terrain_R.tif")
    assert isinstance(img, GreyScan) and img.shape == grey.shape
    assert np.array_equal(img[10:20, 30:45], grey[10:20, 30:45].astype(np.float32))
    text = path.read_text(encoding="utf-8").replace("terrain_R.png", "terrain_R.tif")
    (tmp_path / "tif.csv").write_text(text, encoding="utf-8")
    (tmp_path / "terrain_L.png").write_bytes((path.parent / "terrain_L.png").read_bytes())
    main(["match", str(path), "--json"])
    png = json.loads(capsys.readouterr().out)["matches"]
    main(["match", str(tmp_path / "tif.csv"), "--json"])
    tif = json.loads(capsys.readouterr().out)["matches"]
    assert [m["status"] for m in tif] == [m["status"] for m in png]
    for a, b in zip(tif, png, strict=True):
        if a["status"] == "matched":  # the same picture, 256 times brighter: the same place
            assert abs(a["u"] - b["u"]) < 0.01 and abs(a["v"] - b["v"]) < 0.01
