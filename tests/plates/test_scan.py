"""Scan reading, the pyramid and its cache, centring (Qt-free)."""

from __future__ import annotations

import os
import struct
import zlib

import numpy as np
import pytest
import tifffile
from PIL import Image

from app.scan import pyramid as pyr
from app.scan import reader
from app.scan.centring import refine_mark
from app.scan.reader import ScanError, open_scan


def _reference_level(a: np.ndarray) -> np.ndarray:
    """2×2 rounded means, an odd edge paired with itself: written independently of downsample."""
    h, w = a.shape[:2]
    pad = ((0, h % 2), (0, w % 2)) + ((0, 0),) * (a.ndim - 2)
    b = np.pad(a.astype(np.int64), pad, mode="edge")
    s = b.reshape(b.shape[0] // 2, 2, b.shape[1] // 2, 2, *b.shape[2:]).sum(axis=(1, 3))
    return ((s + 2) // 4).astype(a.dtype)


def _noise(shape, dtype, seed=1):
    rng = np.random.default_rng(seed)
    top = 65535 if dtype == np.uint16 else 255
    return rng.integers(0, top + 1, size=shape).astype(dtype)


@pytest.mark.parametrize("shape, dtype, kw", [
    ((777, 1001), np.uint8, {}),  # uncompressed: memory-mapped in place
    ((600, 515), np.uint16, {"compression": "zlib", "tile": (128, 128)}),
    ((300, 413, 3), np.uint8, {"compression": "lzw", "rowsperstrip": 7}),
    ((257, 300, 3), np.uint16, {"compression": "zlib"}),
])
def test_levels_agree_with_a_direct_downsample(tmp_path, shape, dtype, kw):
    a = _noise(shape, dtype)
    path = tmp_path / "scan.tif"
    tifffile.imwrite(path, a, photometric="rgb" if len(shape) == 3 else "minisblack", **kw)
    p = pyr.build(path, tmp_path / "cache")
    assert np.array_equal(np.asarray(p.levels[0]), a)
    expected = a
    for level in p.levels[1:]:
        expected = _reference_level(expected)
        assert level.shape == expected.shape
        assert np.array_equal(np.asarray(level), expected)
    assert max(p.levels[-1].shape[:2]) <= pyr.TILE < max(p.levels[-2].shape[:2])
    # and the last level's pixel is the mean of its 2^k × 2^k block within k roundings
    k = len(p.levels) - 1
    block = a[:2 ** k, :2 ** k].astype(float).mean(axis=(0, 1))
    assert np.all(np.abs(np.asarray(p.levels[k][0, 0], float) - block) <= 0.5 * k)


def test_strided_preview_of_an_uncompressed_and_a_stripped_tiff(tmp_path):
    a = _noise((2000, 1500), np.uint8)
    tifffile.imwrite(tmp_path / "u.tif", a)
    tifffile.imwrite(tmp_path / "s.tif", a, compression="zlib", rowsperstrip=1)
    for name in ("u.tif", "s.tif"):
        small = open_scan(tmp_path / name).preview(max_side=500)
        assert np.array_equal(small, a[::4, ::4]), name


def test_a_jpeg_preview_is_a_draft_decode(tmp_path):
    a = np.tile(np.linspace(0, 255, 800, dtype=np.uint8), (640, 1))
    Image.fromarray(a).save(tmp_path / "g.jpg", quality=95)
    small = open_scan(tmp_path / "g.jpg").preview()
    assert small.shape == (80, 100)  # 1/8 in each direction, without decoding the whole
    assert abs(int(small[40, 50]) - int(a[320, 400])) < 6


def test_png_and_16_bit_png_read_as_their_samples(tmp_path):
    a8 = _noise((90, 70), np.uint8)
    Image.fromarray(a8).save(tmp_path / "a.png")
    a16 = _noise((50, 60), np.uint16)
    Image.fromarray(a16).save(tmp_path / "b.png")
    for name, a in (("a.png", a8), ("b.png", a16)):
        p = pyr.build(tmp_path / name, tmp_path / "cache")
        assert p.info.dtype == a.dtype
        assert np.array_equal(np.asarray(p.levels[0]), a)


def test_the_cache_is_reused_without_reading_the_source(tmp_path, monkeypatch):
    a = _noise((700, 900), np.uint16)
    tifffile.imwrite(tmp_path / "c.tif", a, compression="zlib", tile=(256, 256))
    Image.fromarray(_noise((300, 400), np.uint8)).save(tmp_path / "c.png")
    first = {n: pyr.open_pyramid(tmp_path / n, tmp_path / "cache") for n in ("c.tif", "c.png")}

    def no(*_a, **_k):
        raise AssertionError("the source was read")

    for cls in (reader.TiffSource, reader.PillowSource):
        monkeypatch.setattr(cls, "__init__", no)
        monkeypatch.setattr(cls, "decode_into", no)
        monkeypatch.setattr(cls, "preview", no)
    monkeypatch.setattr(tifffile, "TiffFile", no)
    monkeypatch.setattr(tifffile, "imread", no)
    for n, p in first.items():
        again = pyr.open_pyramid(tmp_path / n, tmp_path / "cache")
        assert again.folder == p.folder
        for x, y in zip(again.levels, p.levels, strict=True):
            assert np.array_equal(np.asarray(x), np.asarray(y))


def test_a_changed_file_is_not_served_from_the_old_cache(tmp_path):
    path = tmp_path / "s.tif"
    tifffile.imwrite(path, np.zeros((300, 300), np.uint8), compression="zlib")
    pyr.build(path, tmp_path / "cache")
    tifffile.imwrite(path, np.full((300, 310), 7, np.uint8), compression="zlib")
    assert pyr.load_cached(path, tmp_path / "cache") is None
    p = pyr.open_pyramid(path, tmp_path / "cache")
    assert p.width == 310 and int(p.levels[0][5, 5]) == 7


def test_a_cancelled_build_leaves_no_cache(tmp_path):
    path = tmp_path / "s.tif"
    tifffile.imwrite(path, _noise((2000, 600), np.uint8), compression="zlib", rowsperstrip=8)
    with pytest.raises(reader.Cancelled):
        pyr.build(path, tmp_path / "cache", cancelled=lambda: True)
    assert list((tmp_path / "cache").iterdir()) == []
    assert pyr.load_cached(path, tmp_path / "cache") is None


def test_display_range_stretches_by_percentiles(tmp_path):
    a = np.concatenate([np.full(980, 1000), np.arange(20) * 3000 + 2000]).astype(np.uint16)
    tifffile.imwrite(tmp_path / "h.tif", a.reshape(20, 50))
    p = pyr.build(tmp_path / "h.tif", tmp_path / "cache")
    assert p.display_range(0.0) == (1000, 59000)
    lo, hi = p.display_range(1.0)  # the top 1 % (10 values) clipped
    assert lo == 1000 and 29000 <= hi <= 32000
    lut = p.lut(1.0)
    assert lut[1000] == 0 and lut[hi] == 255 and lut[65535] == 255


def _png_header(w, h):
    def chunk(t, d):
        return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(b"")) + chunk(b"IEND", b""))


@pytest.fixture(scope="module")
def bad_files(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("bad")
    a = _noise((400, 300), np.uint8)
    tifffile.imwrite(tmp / "ok.tif", a)
    Image.fromarray(a).save(tmp / "ok.png")
    Image.fromarray(a).save(tmp / "ok.jpg")
    for name in ("ok.tif", "ok.png", "ok.jpg"):
        data = (tmp / name).read_bytes()
        (tmp / f"cut{name[2:]}").write_bytes(data[: len(data) // 2])
    (tmp / "text.tif").write_text("not a picture")
    (tmp / "text.png").write_text("not a picture")
    (tmp / "zero.png").write_bytes(_png_header(0, 0))
    (tmp / "huge.png").write_bytes(_png_header(50000, 40000))
    tifffile.imwrite(tmp / "huge.tif", shape=(40000, 50000), dtype="uint8")  # sparse: 2 Gpx
    tifffile.imwrite(tmp / "bits.tif", np.zeros((5, 5), bool))
    Image.new("1", (5, 5)).save(tmp / "bits.png")
    tifffile.imwrite(tmp / "cmyk.tif", np.zeros((5, 5, 4), np.uint8), photometric="separated")
    Image.new("CMYK", (5, 5)).save(tmp / "cmyk.jpg")
    tifffile.imwrite(tmp / "float.tif", np.zeros((5, 5), np.float32))
    return tmp


@pytest.mark.parametrize("name, kind, words", [
    ("gone.tif", "missing", "not there"),
    ("text.tif", "not_image", "not an image"),
    ("text.png", "not_image", "not an image"),
    ("cut.tif", "truncated", "truncated"),
    ("cut.png", "truncated", "truncated"),
    ("cut.jpg", "truncated", "truncated"),
    ("zero.png", "empty", "0 × 0"),
    ("huge.png", "too_big", "50000 × 40000 = 2000 Mpx"),
    ("huge.tif", "too_big", "50000 × 40000 = 2000 Mpx"),
    ("bits.tif", "bilevel", "1-bit"),
    ("bits.png", "bilevel", "1-bit"),
    ("cmyk.tif", "cmyk", "CMYK"),
    ("cmyk.jpg", "cmyk", "CMYK"),
    ("float.tif", "float", "32-bit"),
])
def test_bad_files_are_refused_in_words(bad_files, tmp_path, name, kind, words):
    with pytest.raises(ScanError) as info:
        pyr.build(bad_files / name, tmp_path / "cache")
    assert info.value.kind == kind
    assert str(info.value).startswith(str(bad_files / name)) and words in str(info.value)
    assert not any((tmp_path / "cache").glob("*/meta.json"))


@pytest.mark.parametrize("dark", [True, False])
def test_refine_mark_finds_a_blob_to_a_tenth_of_a_pixel(dark):
    yy, xx = np.mgrid[0:60, 0:80]
    for seed in range(10):
        rng = np.random.default_rng(seed)
        cu, cv = rng.uniform(35, 45), rng.uniform(25, 35)
        blob = np.exp(-((xx - cu) ** 2 + (yy - cv) ** 2) / (2 * 1.8 ** 2))
        image = 120 + (-80 if dark else 80) * blob + rng.normal(0, 2, blob.shape)
        u, v = refine_mark(np.clip(np.round(image), 0, 255).astype(np.uint8), cu + 1.6,
                           cv - 1.4)  # clicked 2 px off
        assert abs(u - cu) < 0.1 and abs(v - cv) < 0.1


def test_refine_mark_on_a_flat_patch_finds_nothing():
    assert refine_mark(np.full((40, 40), 90, np.uint8), 20, 20) is None


def test_planar_rgb_and_grey_with_alpha_read_as_rgb_and_grey(tmp_path):
    rgb = _noise((3, 300, 400), np.uint8)
    tifffile.imwrite(tmp_path / "p.tif", rgb, photometric="rgb", planarconfig="separate")
    p = pyr.build(tmp_path / "p.tif", tmp_path / "cache")
    assert np.array_equal(np.asarray(p.levels[0]), np.moveaxis(rgb, 0, -1))
    ga = _noise((300, 400, 2), np.uint8)
    tifffile.imwrite(tmp_path / "ga.tif", ga, photometric="minisblack", extrasamples=[2],
                     compression="zlib")
    p = pyr.build(tmp_path / "ga.tif", tmp_path / "cache")
    assert p.info.channels == 1 and np.array_equal(np.asarray(p.levels[0]), ga[..., 0])


def test_the_cache_keeps_to_its_budget_dropping_the_longest_unused_first(tmp_path):
    cache = tmp_path / "cache"
    keys = []
    for i in range(3):
        path = tmp_path / f"s{i}.tif"
        tifffile.imwrite(path, _noise((600, 700), np.uint8, seed=i), compression="zlib")
        pyr.build(path, cache)
        keys.append(pyr.cache_key(path))
        os.utime(cache / keys[-1] / "meta.json", (1000.0 + i, 1000.0 + i))  # s0 used longest ago
    sizes = {k: sum(f.stat().st_size for f in (cache / k).iterdir()) for k in keys}
    stale, fresh = cache / "x.part-1-2", cache / "y.part-3-4"
    stale.mkdir()
    fresh.mkdir()
    os.utime(stale, (0.0, 0.0))
    now = 10_000_000.0
    os.utime(fresh, (now, now))
    # room for two: the oldest (s0) goes, and the crashed build's leftover
    removed = pyr.prune(cache, budget=sizes[keys[1]] + sizes[keys[2]], now=now)
    assert sorted(removed) == sorted([keys[0], stale.name])
    assert fresh.is_dir() and not (cache / keys[0]).exists()
    # opening s1 makes it the latest used: with room for one, s2 goes, not s1
    assert pyr.load_cached(tmp_path / "s1.tif", cache) is not None
    assert pyr.prune(cache, budget=sizes[keys[1]], now=now) == [keys[2]]
    # what is in use is never dropped, even over the budget
    assert pyr.prune(cache, budget=0, keep={keys[1]}, now=now) == []
    assert (cache / keys[1]).is_dir()
