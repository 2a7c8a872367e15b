"""The first look at a big scan: a JPEG's levels from 1/8 on are libjpeg's own reduced decode
(the quick picture, made while the full decode runs); a strip-compressed TIFF's quick picture
decodes each strip only as far as it needs; the cache's pages are there before a decoder
writes into them."""

from __future__ import annotations

import resource

import numpy as np
import pytest
import tifffile
from PIL import Image

from app.scan import pyramid as pyr
from app.scan.halve import _half_numpy
from app.scan.reader import open_scan


def _plate(h, w, channels):
    rng = np.random.default_rng(7)
    y, x = np.mgrid[0:h, 0:w]
    g = (120 + 60 * np.sin(x / 97.0) * np.cos(y / 131.0) + rng.normal(0, 8, (h, w)))
    g = np.clip(g, 0, 255).astype(np.uint8)
    return g if channels == 1 else np.stack([g, g[::-1], 255 - g], -1)


@pytest.mark.parametrize("channels", [1, 3])
def test_a_jpegs_levels_from_an_eighth_on_are_libjpegs_reduced_decode(tmp_path, channels):
    path = tmp_path / "plate.jpg"
    Image.fromarray(_plate(2100, 2600, channels)).save(path, quality=92)
    shown = []
    p = pyr.build(open_scan(path), tmp_path / "cache", preview=shown.append)
    with Image.open(path) as img:
        img.draft("L" if channels == 1 else "RGB", (img.width // 8, img.height // 8))
        draft = np.asarray(img.convert("L" if channels == 1 else "RGB"))
    assert len(shown) == 1 and np.array_equal(shown[0], draft)
    assert np.array_equal(np.asarray(p.levels[3]), draft)  # not computed again from level 0
    assert p.levels[3].shape[:2] == (263, 325)  # ceil(h / 8) × ceil(w / 8): the level's shape
    # libjpeg's DCT scaling against the 2×2 means of level 2: the same picture
    finer = np.asarray(p.levels[2]).astype(np.int64)
    h, w = finer.shape[:2]
    means = (finer[0:h - 1:2, 0:w - 1:2] + finer[1::2, 0:w - 1:2] + finer[0:h - 1:2, 1::2]
             + finer[1::2, 1::2] + 2) // 4
    diff = np.abs(means - np.asarray(p.levels[3])[:means.shape[0], :means.shape[1]])
    assert diff.mean() < 2.0
    assert np.array_equal(np.asarray(p.levels[4]), _half_numpy(draft))  # and on from it


def test_a_level_of_the_cache_has_its_pages_before_a_decoder_writes(tmp_path):
    """One page fault a page was 140 000 faults for a 192-Mpx RGB level 0: 2–3 s here."""
    out = pyr._reserved(tmp_path / "level.npy", np.uint8, (4000, 8000))
    before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
    out[...] = 7
    faults = resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before
    assert faults < out.nbytes // 4096 // 100, faults  # 7812 pages


@pytest.mark.parametrize("compression", ["lzw", "zlib"])
def test_a_strip_compressed_tiffs_quick_picture_decodes_one_row_a_strip(tmp_path, monkeypatch,
                                                                      compression):
    from app.scan import tiff

    a = _plate(3000, 4000, 1)
    path = tmp_path / "plate.tif"
    tifffile.imwrite(path, a, compression=compression, rowsperstrip=16, predictor=True)
    decoded = []
    real = tiff._strip_rows
    monkeypatch.setattr(tiff, "_strip_rows", lambda page, data, rows: decoded.append(rows)
                        or real(page, data, rows))
    small = open_scan(path).preview(max_side=250)  # one row in 16, as of a 200-Mpx scan
    assert np.array_equal(small, a[::16, ::16])  # was a[::64, ::64]: a quarter of the strips,
    assert set(decoded) == {1} and len(decoded) == 3000 // 16 + 1  # each decoded whole
