"""A PNG decoded a few rows at a time gives Pillow's picture, for every colour type and depth;
an interlaced one, which cannot be read by rows, is decoded whole when small, refused when not."""

from __future__ import annotations

import imagecodecs
import numpy as np
import pytest
from PIL import Image

from app.scan import pngrows
from app.scan import pyramid as pyr
from app.scan.reader import ScanError, open_scan

H, W = 203, 131  # odd, and not a multiple of any number of rows decoded at a time


def _rng():
    return np.random.default_rng(5)


def _grey():
    return _rng().integers(0, 256, (H, W), dtype=np.uint8)


def _rgb():
    return _rng().integers(0, 256, (H, W, 3), dtype=np.uint8)


def _short_palette(path):
    im = Image.fromarray((_grey() % 20).astype(np.uint8), "P")
    im.putpalette(list(range(30)))  # ten entries; indices past them are black
    im.save(path)


def _codec(a):
    return lambda path: path.write_bytes(imagecodecs.png_encode(a))


MAKERS = {
    "grey": lambda p: Image.fromarray(_grey()).save(p),
    "grey-4-bit": lambda p: Image.fromarray(_grey() // 16 * 17).save(p, bits=4),
    "grey-transparent": lambda p: Image.fromarray(_grey()).save(p, transparency=7),
    "grey-alpha": lambda p: Image.fromarray(np.stack([_grey(), _grey()[::-1]], -1), "LA").save(p),
    "rgb": lambda p: Image.fromarray(_rgb()).save(p),
    "rgba": lambda p: Image.fromarray(np.concatenate([_rgb(), _grey()[..., None]], -1)).save(p),
    "palette": lambda p: Image.fromarray(_rgb()).quantize(200).save(p),
    "palette-4-bit": lambda p: Image.fromarray(_rgb()).quantize(16).save(p, bits=4),
    "palette-2-bit": lambda p: Image.fromarray(_rgb()).quantize(4).save(p, bits=2),
    "palette-short": _short_palette,
    "grey-16": _codec(_rng().integers(0, 65536, (H, W)).astype(np.uint16)),
    "grey-alpha-16": _codec(_rng().integers(0, 65536, (H, W, 2)).astype(np.uint16)),
    "rgb-16": _codec(_rng().integers(0, 65536, (H, W, 3)).astype(np.uint16)),
    "rgba-16": _codec(_rng().integers(0, 65536, (H, W, 4)).astype(np.uint16)),
}


@pytest.mark.parametrize("kind", sorted(MAKERS))
@pytest.mark.parametrize("rows", [1, 7, 64])
def test_a_png_read_by_rows_is_pillows_picture(tmp_path, monkeypatch, kind, rows):
    path = tmp_path / f"{kind}.png"
    MAKERS[kind](path)
    source = open_scan(path)
    with Image.open(path) as img:
        img.load()
        want = source._array(img)
    monkeypatch.setattr(pngrows, "ROWS", rows)
    got = np.zeros(source.info.shape, source.info.dtype)
    assert pngrows.decode_rows(path, got) is True
    assert got.shape == want.shape and np.array_equal(got, want)


def test_a_png_cut_inside_its_rows_is_truncated(tmp_path):
    path = tmp_path / "rgba.png"
    MAKERS["rgba"](path)
    data = path.read_bytes()
    path.write_bytes(data[:len(data) * 2 // 3])
    source = open_scan(path)
    with pytest.raises(ScanError) as caught:
        pngrows.decode_rows(path, np.zeros(source.info.shape, source.info.dtype))
    assert caught.value.kind == "truncated"


def test_an_interlaced_png_is_read_whole_when_small_and_refused_when_big(tmp_path, monkeypatch):
    a = _rgb()
    path = tmp_path / "adam7.png"
    import struct
    import zlib

    # an Adam7 file made here: Pillow writes none
    rows = []
    passes = [(0, 0, 8, 8), (0, 4, 8, 8), (4, 0, 8, 4), (0, 2, 4, 4), (2, 0, 4, 2),
              (0, 1, 2, 2), (1, 0, 2, 1)]
    for y0, x0, ys, xs in passes:
        sub = a[y0::ys, x0::xs]
        if sub.size:
            rows += [b"\0" + row.tobytes() for row in sub]
    idat = zlib.compress(b"".join(rows))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(
            ">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    path.write_bytes(pngrows.SIGNATURE + chunk(b"IHDR", struct.pack(">IIBBBBB", W, H, 8, 2, 0, 0,
                                                                    1))
                     + chunk(b"IDAT", idat) + chunk(b"IEND", b""))
    p = pyr.build(path, tmp_path / "cache")  # small: read whole
    assert np.array_equal(np.asarray(p.levels[0]), a)
    monkeypatch.setattr("app.scan.reader.BOMB_FLOOR", 1000)
    with pytest.raises(ScanError) as caught:
        open_scan(path)
    assert caught.value.kind == "interlaced" and "interlac" in str(caught.value)
