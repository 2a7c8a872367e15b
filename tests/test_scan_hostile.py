"""Hostile scans and caches (issue 18): a named refusal or a picture, never a crash, a
traceback or a hang. Whatever could kill the process (SIGBUS) or take the machine's memory runs
in a child process, under a memory limit where memory is the point."""

from __future__ import annotations

import numpy as np
import pytest
import tifffile

from app.scan import pyramid as pyr


def _noise(shape, dtype=np.uint8, seed=1):
    return np.random.default_rng(seed).integers(0, 256, size=shape).astype(dtype)


@pytest.mark.parametrize("compression", [None, "zlib"])
@pytest.mark.parametrize("extra", [1, 2])  # associated (premultiplied) and unassociated alpha
def test_grey_with_alpha_builds_its_pyramid(tmp_path, compression, extra):
    ga = _noise((600, 800, 2))
    path = tmp_path / "ga.tif"
    tifffile.imwrite(path, ga, photometric="minisblack", extrasamples=[extra],
                     compression=compression)
    p = pyr.build(path, tmp_path / "cache")
    assert p.info.channels == 1 and np.array_equal(np.asarray(p.levels[0]), ga[..., 0])
    grey = ga[..., 0].astype(np.int64)
    assert np.array_equal(p.levels[1], ((grey[0::2, 0::2] + grey[1::2, 0::2] + grey[0::2, 1::2]
                                         + grey[1::2, 1::2] + 2) // 4).astype(np.uint8))


def _cached(tmp_path):
    path = tmp_path / "s.tif"
    a = _noise((700, 900))
    tifffile.imwrite(path, a, compression="zlib")
    pyr.build(path, tmp_path / "cache")
    return path, a, tmp_path / "cache" / pyr.cache_key(path)


@pytest.mark.parametrize("meta", [
    "[1, 2]", "null", "7", '"text"', "{}", "not json", b"\xff\xfe",
    '{"version": 1}',
    '{"version": 1, "width": "900", "height": 700, "channels": 1, "dtype": "uint8", '
    '"format": "TIFF", "levels": 3, "level0": "cache"}',
    '{"version": 1, "width": 900, "height": 700, "channels": 1, "dtype": "float64", '
    '"format": "TIFF", "levels": 3, "level0": "cache"}',
    '{"version": 1, "width": 900, "height": 700, "channels": 1, "dtype": "uint8", '
    '"format": "TIFF", "levels": 99, "level0": "cache"}',
    '{"version": 1, "width": 901, "height": 700, "channels": 1, "dtype": "uint8", '
    '"format": "TIFF", "levels": 3, "level0": "cache"}',
    '{"version": 1, "width": 900, "height": 700, "channels": [], "dtype": "uint8", '
    '"format": "TIFF", "levels": 3, "level0": "cache"}',
])
def test_a_damaged_meta_json_is_dropped_and_rebuilt(tmp_path, meta):
    path, a, folder = _cached(tmp_path)
    target = folder / "meta.json"
    target.write_bytes(meta if isinstance(meta, bytes) else meta.encode())
    assert pyr.load_cached(path, tmp_path / "cache") is None
    assert not folder.exists()
    p = pyr.open_pyramid(path, tmp_path / "cache")
    assert np.array_equal(np.asarray(p.levels[0]), a)
    assert pyr.load_cached(path, tmp_path / "cache") is not None


@pytest.mark.parametrize("name", ["level1.npy", "hist.npy", "meta.json"])
def test_a_fifo_in_the_cache_is_not_opened(tmp_path, name):
    import os
    import threading

    path, a, folder = _cached(tmp_path)
    (folder / name).unlink()
    os.mkfifo(folder / name)
    result = []
    worker = threading.Thread(target=lambda: result.append(
        pyr.load_cached(path, tmp_path / "cache")), daemon=True)
    worker.start()
    worker.join(20)
    if worker.is_alive():  # release the open() that waits for a writer
        with open(folder / name, "wb"):
            pass
        pytest.fail("load_cached waited on a FIFO")
    assert result == [None] and not folder.exists()


def test_a_level_of_the_wrong_shape_is_dropped(tmp_path):
    path, a, folder = _cached(tmp_path)
    np.save(folder / "level1.npy", np.zeros((3, 3), np.uint8))
    assert pyr.load_cached(path, tmp_path / "cache") is None and not folder.exists()
