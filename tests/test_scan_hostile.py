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
