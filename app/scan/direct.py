"""Decode a PNG or JPEG straight into the level-0 file of the cache (imagecodecs).

Pillow decodes into an image of its own, which then has to be copied into the cache: the whole
scan in the process's memory once or twice (a 900-Mpx grey PNG: 0.9 GB, beside the cache's
pages). libpng and libjpeg-turbo through imagecodecs write into an array we give them, here the
memory-mapped (and reserved) level 0, from the packed file mapped (``packed``), so neither
the image nor the file is held in the process. Used where the file's samples
are exactly those kept (8- or 16-bit grey, 8-bit RGB, no palette, no alpha); Pillow reads the
rest.
"""

from __future__ import annotations

import logging
import mmap
from pathlib import Path

import numpy as np

from .errors import ScanError
from .packed import beside, packed

#: (bit depth, PNG colour type) → (sample type, channels) read straight
_PNG = {(8, 0): (np.uint8, 1), (16, 0): (np.uint16, 1), (8, 2): (np.uint8, 3)}


def decode_direct(path: Path, fmt: str, mode: str, out: np.ndarray) -> bool:
    """Decode ``path`` into ``out`` when it can be done without a copy; False when it cannot
    (nothing is written then). Raises ``ScanError`` for a file the decoder finds damaged."""
    try:
        import imagecodecs
    except ImportError:  # an install without it: Pillow reads everything
        return False
    channels = 1 if out.ndim == 2 else out.shape[2]
    if fmt == "PNG":
        with open(path, "rb") as fh:
            head = fh.read(29)
        if len(head) < 29 or head[12:16] != b"IHDR":
            return False
        if _PNG.get((head[24], head[25])) != (out.dtype.type, channels):
            return False
        decode = imagecodecs.png_decode
    elif fmt == "JPEG" and mode in ("L", "RGB") and out.dtype == np.uint8:
        decode = imagecodecs.jpeg8_decode
    else:
        return False
    with packed(path, beside(out)) as data:
        if fmt == "JPEG" and not bytes(data[-4096:]).rstrip(b"\0\r\n ").endswith(b"\xff\xd9"):
            return False  # cut short: libjpeg would fill it grey, Pillow says it is truncated
        return _decode(decode, data, out, path)


def _decode(decode, data: mmap.mmap | bytes, out: np.ndarray, path: Path) -> bool:
    try:
        decode(data, out=out)
    except MemoryError:
        raise
    except ImportError as exc:  # the codec's library is not there (a trimmed bundle): Pillow
        logging.getLogger("phototheo.scan").debug("%s: %r", path, exc)
        return False
    except Exception as exc:  # the codecs' own errors: a damaged or truncated stream
        logging.getLogger("phototheo.scan").debug("%s: %r", path, exc)
        raise ScanError("truncated", path) from exc
    return True
