"""Open a scan: TIFF through tifffile (+ imagecodecs), JPEG and PNG through Pillow.

Why these readers: tifffile reads 8/16-bit grey and RGB, strips or tiles, BigTIFF and every
compression imagecodecs knows, segment by segment (so the decode reports progress and can stop)
and memory-maps uncompressed files (a 200-Mpx scan is then never copied at all). Pillow reads
the JPEG and PNG headers and a JPEG's draft at 1/8 (the quick picture and level 3); libjpeg
(imagecodecs) decodes a JPEG straight into the cache, and a PNG's rows come a few at a time
(``pngrows``). Pillow's decompression-bomb limit (179 Mpx) is replaced by our own checks, made
from the header before a pixel is decoded. Qt's image reader is not used: it refuses images
over 256 MB.

Every refusal is a ``ScanError`` with a kind and the values its message names: the message code
``scan.<kind>`` of the catalogues, so the window says it in its own language.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from .direct import decode_direct
from .errors import Cancelled, ScanError
from .pngrows import Header, decode_rows
from .source import (
    _LOG,
    BAND,
    BOMB_FLOOR,
    MAX_PIXELS,
    GuardedSource,
    Progress,
    ScanInfo,
    ScanSource,
    _check_bomb,
    _check_size,
)
from .tiff import TiffSource

__all__ = ["BAND", "MAX_PIXELS", "Cancelled", "GuardedSource", "PillowSource", "Progress",
           "ScanError", "ScanInfo", "ScanSource", "TiffSource", "open_scan"]


def open_scan(path) -> ScanSource:
    """Read the header of ``path`` and check it; no pixel is decoded yet."""
    path = Path(path)
    if not path.is_file():
        raise ScanError("missing", path)
    with open(path, "rb") as fh:
        magic = fh.read(4)
    if magic in (b"II*\0", b"MM\0*", b"II+\0", b"MM\0+"):
        return TiffSource(path)
    return PillowSource(path)

def _png_size(path: Path) -> tuple[int, int] | None:
    """Width and height from a PNG's IHDR (Pillow refuses a 0×0 one as "not an image")."""
    with open(path, "rb") as fh:
        head = fh.read(24)
    if head[:8] == b"\x89PNG\r\n\x1a\n" and head[12:16] == b"IHDR":
        return int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")
    return None


def _pillow():
    from PIL import Image

    # Deliberately off: Pillow's decompression-bomb limit (179 Mpx) would refuse real scans and
    # name no size. Our _check_size, made from the header before any decode, replaces it.
    Image.MAX_IMAGE_PIXELS = None
    return Image


class PillowSource(ScanSource):
    def __init__(self, path: Path):
        from PIL import UnidentifiedImageError

        self.path = path
        try:
            with _pillow().open(path) as img:
                w, h, mode, fmt = img.width, img.height, img.mode, img.format
        except UnidentifiedImageError as exc:
            size = _png_size(path)
            if size is not None and 0 in size:
                raise ScanError("empty", path, width=size[0], height=size[1]) from exc
            raise ScanError("not_image", path) from exc
        except Exception as exc:  # a broken header: Pillow raises SyntaxError, OSError, …
            _LOG.debug("%s: %r", path, exc)
            raise ScanError("truncated", path) from exc
        if fmt not in ("JPEG", "PNG", "MPO"):
            raise ScanError("not_image", path)
        _check_size(path, w, h)
        if mode == "1":
            raise ScanError("bilevel", path)
        if mode == "CMYK":
            raise ScanError("cmyk", path)
        if mode == "F":
            raise ScanError("float", path, bits=32)
        self.mode = mode
        sixteen = mode.startswith("I")
        channels = 1 if mode in ("L", "LA") or sixteen else 3
        self.info = ScanInfo(str(path), w, h, channels,
                             np.dtype(np.uint16 if sixteen else np.uint8), "PNG" if fmt == "PNG"
                             else "JPEG")
        _check_bomb(self.info, os.path.getsize(path))
        if fmt != "PNG":
            # libjpeg's draft at 1/8 (its DCT scaled down) is level 3, and is made while the
            # full decode runs; PNG has no reduced decode
            self.reduced_level, self.preview_alongside = 3, True
        if fmt == "PNG" and Header(path).interlaced and self.info.nbytes > BOMB_FLOOR:
            # its rows come in seven passes over the whole image: only a whole decode reads it
            raise ScanError("interlaced", path, mpx=f"{w * h / 1e6:.0f}")

    def _open(self):
        return _pillow().open(self.path)

    def _array(self, img) -> np.ndarray:
        info = self.info
        if info.dtype == np.uint16:
            a = np.asarray(img)
            return a if a.dtype == np.uint16 else np.clip(a, 0, 65535).astype(np.uint16)
        want = "L" if info.channels == 1 else "RGB"
        return np.asarray(img if img.mode == want else img.convert(want))

    def preview(self, max_side: int = 1024) -> np.ndarray | None:
        if self.info.format != "JPEG":
            return None  # PNG has no reduced decode: the first level of the pyramid will do
        try:
            with self._open() as img:
                img.draft("L" if self.info.channels == 1 else "RGB",
                          (max(1, self.info.width // 8), max(1, self.info.height // 8)))
                return self._array(img)
        except MemoryError:
            raise ScanError("memory", self.path) from None
        except Exception as exc:
            _LOG.debug("%s: %r", self.path, exc)
            raise ScanError("truncated", self.path) from exc

    def decode_into(self, out, progress=None, cancelled=None) -> None:
        if progress is not None:
            progress(0.0)
        w, h = self.info.width, self.info.height
        try:
            if self.info.format == "PNG" and decode_rows(self.path, out, progress, cancelled):
                return
            if decode_direct(self.path, self.info.format, self.mode, out):
                return
            with self._open() as img:
                img.load()
                for y in range(0, h, 512):  # a band at a time: no second copy of the image
                    out[y:y + 512] = self._array(img.crop((0, y, w, min(y + 512, h))))
        except (Cancelled, ScanError):
            raise
        except MemoryError:
            raise ScanError("memory", self.path) from None
        except Exception as exc:  # truncated JPEG/PNG: OSError from the decoder
            _LOG.debug("%s: %r", self.path, exc)
            raise ScanError("truncated", self.path) from exc
