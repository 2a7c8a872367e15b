"""``phototheo surface`` (§15): its files read back with their own libraries, its JSON, and
every bad input as one line on stderr, exit 2 and no file left."""

from __future__ import annotations

import json

import numpy as np
import pytest
from PIL import Image

from app.cli import main
from core.run import io
from tests.surface_scene import apart_book, book, rendered
from tests.synthetic.synth_match import write_scene


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    sc = rendered()
    out = tmp_path_factory.mktemp("surface")
    write_scene(sc, book(sc), out)
    return out


def _run(argv, capsys):
    code = main(argv)
    cap = capsys.readouterr()
    return code, cap.out, cap.err


def test_writes_the_dem_the_cloud_and_the_contours(folder, capsys, tmp_path):
    import ezdxf
    import laspy
    import tifffile

    dem, las, dxf = tmp_path / "dem.tif", tmp_path / "cloud.las", tmp_path / "c.dxf"
    code, out, err = _run([ "surface", str(folder / "terrain.csv"), "--cell", "5", "-o",
                           str(dem), "--cloud", str(las), "--contours", "10",
                           "--contours-out", str(dxf), "--crs", "EPSG:32632", "--json"], capsys)
    assert code == 0, err
    doc = json.loads(out)["surface"]
    assert set(doc) == {"points", "cells", "coverage", "sigma_H_median_m", "files"}
    assert doc["files"] == {"dem": str(dem), "cloud": str(las), "contours": str(dxf)}
    assert doc["points"] > 10_000 and doc["cells"] > 500 and 0 < doc["coverage"] <= 1
    with tifffile.TiffFile(dem) as t:
        geo = t.geotiff_metadata
        data = t.asarray()
        page = t.pages[0]
        nodata = float(page.tags[42113].value)
    assert data.shape[0] == 2 and data.dtype == np.float32
    assert int(geo["ProjectedCSTypeGeoKey"]) == 32632
    assert list(geo["ModelPixelScale"][:2]) == [5.0, 5.0]
    heights = data[0][data[0] != nodata]
    assert len(heights) == doc["cells"]
    assert np.median(data[1][data[1] != nodata]) == pytest.approx(doc["sigma_H_median_m"],
                                                                  rel=1e-5)
    cloud = laspy.read(las)
    assert cloud.header.point_count == doc["points"]
    assert {"sigma_E", "sigma_N", "sigma_H"} <= set(cloud.point_format.extra_dimension_names)
    assert (np.asarray(cloud.sigma_H) > 0).all()
    assert cloud.header.parse_crs().to_epsg() == 32632
    drawing = ezdxf.readfile(dxf)
    lines = list(drawing.modelspace().query("POLYLINE"))
    assert {e.dxf.layer for e in lines} == {"contour_index", "contour_intermediate"}
    for e in lines[:50]:
        zs = {round(v.dxf.location.z, 6) for v in e.vertices}
        assert len(zs) == 1 and next(iter(zs)) % 10 == 0
        assert (e.dxf.layer == "contour_index") == (next(iter(zs)) % 50 == 0)


def test_ply_and_a_local_frame(folder, capsys, tmp_path):
    import tifffile

    ply, dem = tmp_path / "cloud.ply", tmp_path / "dem.tiff"
    code, out, err = _run(["surface", str(folder / "terrain.csv"), "--cell", "10", "--cloud",
                           str(ply), "-o", str(dem)], capsys)
    assert code == 0, err
    assert "points" in out
    raw = ply.read_bytes()
    head, body = raw.split(b"end_header\n", 1)
    n = int(head.split(b"element vertex ")[1].split(b"\n")[0])
    assert b"property float sigma_H" in head and len(body) == n * (3 * 8 + 3 * 4)
    rows = np.frombuffer(body, dtype=[("x", "<f8"), ("y", "<f8"), ("z", "<f8"),
                                      ("sE", "<f4"), ("sN", "<f4"), ("sH", "<f4")])
    assert np.isfinite(rows["z"]).all() and (rows["sH"] > 0).all()
    with tifffile.TiffFile(dem) as t:
        geo = t.geotiff_metadata
    assert int(geo["GTModelTypeGeoKey"]) == 32767  # user-defined: the local frame
    assert "local" in geo["GTCitationGeoKey"]


def _no_files(tmp_path):
    return sorted(p.name for p in tmp_path.iterdir())


@pytest.mark.parametrize("extra, words", [
    (["--cell", "0"], "above 0"),
    (["--cell", "10000"], "at most 1000"),
    (["--cell", "abc"], "--cell abc"),
    (["--cell", "5", "--crs", "EPSG:99999"], "EPSG:99999"),
    (["--cell", "5", "--crs", "EPSG:4326"], "geographic"),
    (["--cell", "5", "--contours", "5"], "--contours-out"),
    (["--cell", "5", "--contours", "-1", "--contours-out", "c.dxf"], "interval"),
    (["--cell", "5", "--cloud", "c.xyz"], ".ply or .las"),
    (["--cell", "5", "-o", "dem.png"], "GeoTIFF"),
    (["--cell", "1000"], "smaller cell"),
])
def test_bad_options(folder, capsys, tmp_path, monkeypatch, extra, words):
    monkeypatch.chdir(tmp_path)
    code, out, err = _run(["surface", str(folder / "terrain.csv"), "-o", "dem.tif"
                           if "-o" not in extra else "x.tif", *extra], capsys)
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and words in err and "Traceback" not in err
    assert _no_files(tmp_path) == []


def _book_with(folder, tmp_path, change):
    fb = io.load(folder / "terrain.csv")
    change(fb)
    for st in ("L", "R"):
        fb.plates[st].scan = str(folder / f"terrain_{st}.png")
    path = tmp_path / "book.csv"
    io.write_csv(fb, path)
    return path


def _fails(path, capsys, tmp_path, words):
    out_dir = tmp_path / "out"
    out_dir.mkdir()
    code, out, err = _run(["surface", str(path), "--cell", "5", "-o", str(out_dir / "d.tif"),
                           "--cloud", str(out_dir / "c.las")], capsys)
    assert code == 2 and out == "", err
    assert err.count("\n") == 1 and words in err and "Traceback" not in err
    assert _no_files(out_dir) == []


def test_no_stations(folder, capsys, tmp_path):
    path = _book_with(folder, tmp_path, lambda fb: setattr(fb.objects, "keys", {}))
    _fails(path, capsys, tmp_path, "both stations")


def test_unoriented_image(folder, capsys, tmp_path):
    def one_point(fb):
        t = fb.stations["R"]
        fb.stations["R"] = t.take([0])
    _fails(_book_with(folder, tmp_path, one_point), capsys, tmp_path, "not oriented")


def test_featureless_plate(folder, capsys, tmp_path):
    rng = np.random.default_rng(0)
    grey = np.clip(128 + rng.normal(0, 1.5, (348, 480)), 0, 255).astype(np.uint8)
    Image.fromarray(grey).save(tmp_path / "grey.png")

    def blank(fb):
        fb.plates["R"].scan = str(tmp_path / "grey.png")
    path = _book_with(folder, tmp_path, blank)
    fb = io.load(path)
    fb.plates["R"].scan = str(tmp_path / "grey.png")
    io.write_csv(fb, path)
    _fails(path, capsys, tmp_path, "featureless")


def test_plates_with_almost_no_overlap(folder, capsys, tmp_path):
    fb = apart_book()
    for st in ("L", "R"):
        fb.plates[st].scan = str(folder / f"terrain_{st}.png")
    path = tmp_path / "apart.csv"
    io.write_csv(fb, path)
    _fails(path, capsys, tmp_path, "almost nothing in common")


def test_a_scan_missing(folder, capsys, tmp_path):
    def no_scan(fb):
        fb.plates["L"].scan = None
    path = _book_with(folder, tmp_path, lambda fb: None)
    fb = io.load(path)
    fb.plates["L"].scan = None
    io.write_csv(fb, path)
    _fails(path, capsys, tmp_path, "no scan")


def test_an_output_folder_that_does_not_exist(folder, capsys, tmp_path):
    code, out, err = _run(["surface", str(folder / "terrain.csv"), "--cell", "5", "-o",
                           str(tmp_path / "no" / "dem.tif")], capsys)
    assert code == 2 and out == "" and err.count("\n") == 1
    assert "folder does not exist" in err and "Traceback" not in err


@pytest.mark.parametrize("which", ["dem", "cloud"])
def test_a_disk_that_fills_up_leaves_no_partial_file(folder, capsys, tmp_path, monkeypatch,
                                                     which):
    import errno

    import laspy
    import tifffile

    def full(target, *a, **kw):
        with open(target, "wb") as f:  # a part written, then the disk is full
            f.write(b"II*\x00" + bytes(1000))
        raise OSError(errno.ENOSPC, "No space left on device")

    if which == "dem":
        monkeypatch.setattr(tifffile, "imwrite", full)
    else:
        monkeypatch.setattr(laspy.LasData, "write", lambda self, target, *a, **kw: full(target))
    out_dir = tmp_path / "out"
    out_dir.mkdir()
    arg = ["-o", str(out_dir / "dem.tif")] if which == "dem" else \
        ["--cloud", str(out_dir / "c.las")]
    code, out, err = _run(["surface", str(folder / "terrain.csv"), "--cell", "10", *arg], capsys)
    assert code == 2 and out == "" and err.count("\n") == 1
    assert "no space left" in err
    assert _no_files(out_dir) == []
