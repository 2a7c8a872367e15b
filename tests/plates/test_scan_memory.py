"""Opening a scan allocates at most 1.5 × a band (``pyramid.BAND`` rows of level 0), not the
image. Measured in a child process: the peak of RssAnon (what the process allocated; the
cache's levels are files, whose pages the kernel may drop) sampled every 0.5 ms, and the exact
peak of numpy's allocations (tracemalloc), both above the level before the build. A build of a
small image of the same kind first warms the imports and the allocator."""

from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest
import tifffile
from PIL import Image

ROOT = next(p for p in Path(__file__).resolve().parents if (p / "pyproject.toml").is_file())

CHILD = textwrap.dedent("""
    import os, sys, threading, time, tracemalloc
    from app.scan import pyramid as pyr
    from app.scan.reader import open_scan

    def anon():
        with open("/proc/self/status") as fh:
            for line in fh:
                if line.startswith("RssAnon:"):
                    return int(line.split()[1]) * 1024

    small, path, cache = sys.argv[1:4]
    pyr.build(small, cache, preview=lambda _a: None)
    peak, stop = [0], threading.Event()

    def sample():
        while not stop.is_set():
            peak[0] = max(peak[0], anon())
            time.sleep(0.0005)

    sampler = threading.Thread(target=sample, daemon=True)
    base = anon()
    sampler.start()
    tracemalloc.start()
    source = open_scan(path)
    p = pyr.build(source, cache, preview=lambda _a: None)
    traced = tracemalloc.get_traced_memory()[1]
    stop.set()
    sampler.join()
    info = source.info
    print(512 * info.width * info.channels * info.dtype.itemsize, peak[0] - base, traced,
          info.nbytes)
""")


def _plate(h: int, w: int, seed: int = 0) -> np.ndarray:
    """Grey density with grain: it compresses a few times, like a scan (noise would not)."""
    rng = np.random.default_rng(seed)
    ramp = np.linspace(60, 180, w).astype(np.uint8)
    return (rng.integers(0, 40, (h, w), dtype=np.uint8) + ramp[None, :]).astype(np.uint8)


def _rgb(g: np.ndarray) -> np.ndarray:
    return np.stack([g, g[::-1], 255 - g], -1)


def _write(kind: str, path: Path, h: int, w: int) -> None:
    g = _plate(h, w)
    if kind == "jpeg":
        Image.fromarray(_rgb(g)).save(path, quality=90)
    elif kind == "jpeg-dense":  # noise at full quality: the packed file is bands long
        rgb = np.random.default_rng(1).integers(0, 256, (h, w, 3), dtype=np.uint8)
        Image.fromarray(rgb).save(path, quality=100)
    elif kind == "tiff-raw":
        tifffile.imwrite(path, _rgb(g), photometric="rgb")
    elif kind == "tiff-lzw":
        tifffile.imwrite(path, g, compression="lzw")
    elif kind == "tiff-deflate":
        tifffile.imwrite(path, _rgb(g), photometric="rgb", compression="zlib",
                         predictor=True)
    elif kind == "tiff-planar":
        tifffile.imwrite(path, np.moveaxis(_rgb(g), -1, 0), photometric="rgb",
                         planarconfig="separate", compression="zlib")
    elif kind == "tiff-deflate-one-strip":
        tifffile.imwrite(path, _rgb(g), photometric="rgb", compression="zlib", predictor=True,
                         rowsperstrip=h)
    elif kind == "tiff-lzw-one-strip":
        tifffile.imwrite(path, _rgb(g), photometric="rgb", compression="lzw", predictor=True,
                         rowsperstrip=h)
    elif kind == "png-grey":
        Image.fromarray(g).save(path, compress_level=1)
    elif kind == "png-rgb16":
        import imagecodecs  # Pillow writes no 16-bit colour PNG

        path.write_bytes(imagecodecs.png_encode(_rgb(g).astype(np.uint16) * 257, level=1))
    elif kind == "png-palette":
        Image.fromarray(_rgb(g)).quantize(64).save(path, compress_level=1)
    elif kind == "png-grey-alpha":
        Image.fromarray(np.stack([g, g // 2], -1), "LA").save(path, compress_level=1)
    elif kind == "png-rgba":
        Image.fromarray(np.concatenate([_rgb(g), g[..., None]], -1)).save(path,
                                                                          compress_level=1)
    else:
        raise ValueError(kind)


def _measure(tmp_path: Path, kind: str, h: int, w: int) -> tuple[int, int, int, int]:
    suffix = ".jpg" if kind.startswith("jpeg") else ".png" if kind.startswith("png") else ".tif"
    small, path = tmp_path / f"small{suffix}", tmp_path / f"scan{suffix}"
    _write(kind, small, 300, 500)
    _write(kind, path, h, w)
    run = subprocess.run([sys.executable, "-c", CHILD, str(small), str(path),
                          str(tmp_path / "cache")], cwd=ROOT, capture_output=True, text=True,
                         timeout=300)
    assert run.returncode == 0, run.stderr[-2000:]
    band, anon, traced, image = map(int, run.stdout.split())
    return band, anon, traced, image


@pytest.mark.parametrize("kind", ["jpeg", "tiff-raw", "tiff-lzw", "tiff-deflate", "tiff-planar",
                                  "tiff-deflate-one-strip", "tiff-lzw-one-strip",
                                  "png-grey", "png-rgb16", "png-palette", "png-grey-alpha",
                                  "png-rgba"])
def test_opening_a_scan_allocates_at_most_one_and_a_half_bands(tmp_path, kind):
    band, anon, traced, image = _measure(tmp_path, kind, 3000, 8000)
    assert image >= 5 * band  # the bound is then not the image's
    assert traced <= 1.5 * band, (kind, traced / band)
    assert anon <= 1.5 * band, (kind, anon / band)
    print(kind, f"{traced / band:.2f} {anon / band:.2f} bands")


def _one_strip(tmp_path, monkeypatch, dtype, kw, compression, seed):
    """A small TIFF of one strip of random samples, each strip larger than the (lowered) budget
    of packed bytes: the image and its path."""
    from app.scan import tiff

    monkeypatch.setattr(tiff, "MIN_PACKED", 1024)  # a quarter of this small image's band
    shape = (301, 413, 3) if kw.get("photometric") == "rgb" else (301, 413)
    a = np.random.default_rng(seed).integers(0, 256, shape).astype(dtype) * (
        257 if dtype == np.uint16 else 1)
    path = tmp_path / "one-strip.tif"
    tifffile.imwrite(path, a, compression=compression, rowsperstrip=301, **kw)
    return a, path


@pytest.mark.parametrize("dtype", [np.uint8, np.uint16])
@pytest.mark.parametrize("kw", [{"predictor": True, "photometric": "rgb"},
                                {"photometric": "miniswhite"}])
def test_a_deflate_strip_larger_than_a_band_reads_as_written(tmp_path, monkeypatch, dtype, kw):
    from app.scan.reader import open_scan

    a, path = _one_strip(tmp_path, monkeypatch, dtype, kw, "zlib", 3)
    source = open_scan(path)
    streamed = []
    real = source._stream_strip
    monkeypatch.setattr(source, "_stream_strip", lambda *x: streamed.append(x[1]) or real(*x))
    out = np.zeros(source.info.shape, source.info.dtype)
    source.decode_into(out)
    assert streamed == [0]
    assert np.array_equal(out, ~a if kw.get("photometric") == "miniswhite" else a)
    path.write_bytes(path.read_bytes()[:-20000])  # cut inside the strip
    with pytest.raises(Exception) as caught:
        open_scan(path)
    assert getattr(caught.value, "kind", None) == "truncated"


def test_a_jpeg_longer_than_its_bands_is_not_held_in_memory_while_decoded(tmp_path):
    """libjpeg decodes from memory: the packed file is mapped from a private copy beside the
    cache (page cache, which the kernel may drop), not read into the process."""
    band, anon, traced, image = _measure(tmp_path, "jpeg-dense", 3000, 8000)
    packed = (tmp_path / "scan.jpg").stat().st_size
    assert packed >= 2 * band  # held in memory, it alone would break the bound
    assert traced <= 1.5 * band, traced / band
    assert anon <= 1.5 * band, anon / band


def test_a_jpeg_opens_when_the_cache_has_no_room_for_its_copy(tmp_path, small_disk, caplog):
    """The private copy is a saving, not a need: on a disk that holds level 0 but not the
    packed file beside it, the bytes are read into memory instead, and the pixels are the same."""
    import logging
    import os

    from app.scan.reader import open_scan

    rgb = np.random.default_rng(2).integers(0, 256, (600, 800, 3), dtype=np.uint8)
    path = tmp_path / "dense.jpg"
    Image.fromarray(rgb).save(path, quality=100)
    disk = small_disk("1600k")  # level 0 (1.44 MB) fits, the packed file (> 0.5 MB) beside not
    assert path.stat().st_size > 1600 * 1024 - 600 * 800 * 3
    out = np.lib.format.open_memmap(disk / "level0.npy", "w+", np.uint8, (600, 800, 3))
    with open(disk / "level0.npy", "r+b") as fh:  # its blocks, as the cache reserves them
        os.posix_fallocate(fh.fileno(), 0, out.offset + out.nbytes)
    with caplog.at_level(logging.DEBUG, "phototheo.scan"):
        open_scan(path).decode_into(out)
    assert "No space left" in caplog.text
    with Image.open(path) as img:
        pillow = np.asarray(img)
    assert np.abs(out.astype(int) - pillow).max() <= 2  # libjpeg-turbo and Pillow's libjpeg
    assert not any(disk.iterdir()) or [p.name for p in disk.iterdir()] == ["level0.npy"]


@pytest.mark.parametrize("dtype", [np.uint8, np.uint16])
@pytest.mark.parametrize("kw", [{"predictor": True, "photometric": "rgb"},
                                {"photometric": "miniswhite"},
                                {"photometric": "minisblack", "byteorder": ">"}])
def test_an_lzw_strip_larger_than_a_band_reads_as_written(tmp_path, monkeypatch, dtype, kw):
    """Decoded into level 0's own rows when they hold the samples as stored, else as before;
    the pixels are the same either way, and a strip cut short is said to be truncated."""
    from app.scan import pyramid as pyr
    from app.scan.reader import open_scan

    a, path = _one_strip(tmp_path, monkeypatch, dtype, kw, "lzw", 4)
    p = pyr.build(open_scan(path), tmp_path / "cache", preview=lambda _a: None)
    want = ~a if kw.get("photometric") == "miniswhite" else a
    assert np.array_equal(np.asarray(p.levels[0][:, :]), want)
    path.write_bytes(path.read_bytes()[:len(path.read_bytes()) * 2 // 3])  # cut in the strip
    with pytest.raises(Exception) as caught:
        pyr.build(open_scan(path), tmp_path / "cache2", preview=lambda _a: None)
    assert getattr(caught.value, "kind", None) == "truncated"
