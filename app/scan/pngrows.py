"""Decode a PNG a few rows at a time, so what is held is a few rows and not the image.

Neither Pillow nor imagecodecs decodes a PNG by parts: both make the whole image (a 200-Mpx
RGBA scan: 800 MB) and read the whole packed file first. The format allows it, though: its
pixels are one zlib stream of rows, each row filtered against the one above. So the standard
library's zlib inflates the stream a few rows at a time, and libpng (imagecodecs) undoes the
filters: the rows are handed to it as a small PNG of their own, whose first row is the last
row already decoded, stored unfiltered (the filters of the next row refer to it). libpng is
given a layout with the same bytes per pixel and per row (grey 8-bit for a palette or a 1, 2,
4-bit image, grey+alpha 8-bit for 16-bit grey, …), so it returns the raw bytes of each row,
whatever the colour type; the samples are then read from those bytes here.

An interlaced PNG stores its rows in seven passes over the whole image, so it cannot be read
by rows: it is decoded whole when small, refused when not.
"""

from __future__ import annotations

import struct
import zlib
from collections.abc import Callable, Iterator
from pathlib import Path

import numpy as np

from .errors import Cancelled, ScanError
from .source import BAND

SIGNATURE = b"\x89PNG\r\n\x1a\n"
#: rows inflated and unfiltered at a time, at most: their filtered bytes are at most 1/16 of a
#: band of the samples kept (a row of 16-bit RGBA holds eight bytes a pixel, of which three are)
ROWS = 64
PIECE = 1 << 16  # packed bytes read at a time (zlib copies what it leaves unread at each call)
#: bytes per pixel (the filters' unit) → (bit depth, colour type) of the layout libpng unfilters
_LAYOUT = {1: (8, 0), 2: (8, 4), 3: (8, 2), 4: (8, 6), 6: (16, 2), 8: (16, 6)}
_SAMPLES = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}  # samples per pixel of each colour type


class Header:
    def __init__(self, path: Path):
        with open(path, "rb") as fh:
            head = fh.read(33)
        if len(head) < 33 or head[:8] != SIGNATURE or head[12:16] != b"IHDR":
            raise ScanError("truncated", path)
        (self.width, self.height, self.bits, self.colour, _c, _f,
         self.interlaced) = struct.unpack(">IIBBBBB", head[16:29])
        if self.colour not in _SAMPLES or self.bits not in (1, 2, 4, 8, 16):
            raise ScanError("truncated", path)
        self.samples = _SAMPLES[self.colour]
        self.row_bytes = (self.width * self.samples * self.bits + 7) // 8
        self.pixel_bytes = max(1, self.samples * self.bits // 8)


def _chunks(path: Path, header: Header, palette: list) -> Iterator[bytes]:
    """The IDAT data, PIECE bytes at a time; the palette (PLTE) is put into ``palette``."""
    with open(path, "rb") as fh:
        fh.seek(33)
        while True:
            head = fh.read(8)
            if len(head) < 8:
                raise ScanError("truncated", path)
            size, kind = struct.unpack(">I4s", head)
            if kind == b"IDAT":
                left = size
                while left:
                    data = fh.read(min(left, PIECE))
                    if not data:
                        raise ScanError("truncated", path)
                    left -= len(data)
                    yield data
                fh.seek(4, 1)  # the CRC
            elif kind == b"PLTE" and size <= 768:
                palette.append(fh.read(size))
                fh.seek(4, 1)
            elif kind == b"IEND":
                return
            else:
                fh.seek(size + 4, 1)


class Inflater:
    def __init__(self, pieces: Iterator[bytes]):
        self._z = zlib.decompressobj()
        self._pieces = pieces
        self._tail = b""

    def take(self, n: int) -> bytes:
        """The next ``n`` bytes of the stream, fewer only at its end."""
        parts, got = [], 0
        while got < n and not self._z.eof:
            if not self._tail:
                self._tail = next(self._pieces, b"")
                if not self._tail:
                    break
            part = self._z.decompress(self._tail, n - got)
            self._tail = self._z.unconsumed_tail
            parts.append(part)
            got += len(part)
        return b"".join(parts)


def _chunk(kind: bytes, data: bytes) -> list[bytes]:
    return [struct.pack(">I", len(data)), kind, data,
            struct.pack(">I", zlib.crc32(data, zlib.crc32(kind)) & 0xFFFFFFFF)]


def _unfilter(header: Header, filtered: bytes, rows: int, above: bytes | None) -> np.ndarray:
    """The raw bytes (rows, row_bytes) of ``rows`` filtered rows, ``above`` the raw row before
    them (None for the first row of the image)."""
    import imagecodecs

    bits, colour = _LAYOUT[header.pixel_bytes]
    width = header.row_bytes // header.pixel_bytes
    n = rows + (above is not None)
    z = zlib.compressobj(0)  # stored: libpng only has to copy it
    idat = (z.compress(b"\0" + above) if above is not None else b"") + z.compress(filtered) \
        + z.flush()
    del filtered
    png = b"".join([SIGNATURE, *_chunk(b"IHDR", struct.pack(">IIBBBBB", width, n, bits, colour,
                                                            0, 0, 0)),
                    *_chunk(b"IDAT", idat), *_chunk(b"IEND", b"")])
    del idat
    a = imagecodecs.png_decode(png)
    del png
    if bits == 16:
        a = a.astype(">u2")
    raw = a.view(np.uint8).reshape(n, header.row_bytes)
    return raw[1:] if above is not None else raw


def _samples(header: Header, raw: np.ndarray, palette: np.ndarray | None,
             out_dtype, channels: int) -> np.ndarray:
    """Rows of raw bytes → the samples kept, as Pillow gives them: grey, or RGB (a palette
    looked up), alpha dropped, 16-bit colour cut to its high byte, 1-, 2- and 4-bit grey scaled
    to 0…255."""
    w, bits = header.width, header.bits
    if bits == 16:
        s = raw.view(">u2").reshape(raw.shape[0], w, header.samples)
        s = s.astype(np.uint16) if out_dtype == np.uint16 else (s >> 8).astype(np.uint8)
    elif bits == 8:
        s = raw.reshape(raw.shape[0], w, header.samples)
    else:  # 1, 2 or 4 bits a sample, one sample a pixel (grey or palette)
        shifts = np.arange(8 - bits, -1, -bits, dtype=np.uint8)
        s = ((raw[:, :, None] >> shifts) & ((1 << bits) - 1)).reshape(raw.shape[0], -1)[:, :w]
        if header.colour == 0:
            s = s * np.uint8(255 // ((1 << bits) - 1))
        s = s[:, :, None]
    if header.colour == 3:
        assert palette is not None
        words = np.take(palette, s[..., 0])
        return _drop_fourth(words.view(np.uint8).reshape(words.shape + (4,)))
    if channels == 1:
        return s[..., 0]
    if header.colour in (0, 4):  # Pillow opens 16-bit grey+alpha as RGBA
        return np.repeat(s[..., :1], 3, axis=-1)
    return _drop_fourth(s) if s.shape[2] == 4 else s[..., :3]


def _drop_fourth(a: np.ndarray) -> np.ndarray:
    """RGB of (rows, w, 4) samples, contiguous: OpenCV's conversion is several times faster
    than numpy's copy of a strided view (the copy into the cache is then a plain one)."""
    try:
        import cv2
    except ImportError:
        return a[..., :3]
    return cv2.cvtColor(np.ascontiguousarray(a), cv2.COLOR_RGBA2RGB)


def palette_lut(plte: bytes) -> np.ndarray:
    """256 RGB entries (the file's, then black: what Pillow gives for an index past them), each
    packed with a pad byte into one 4-byte word: one look-up a pixel instead of three (a
    64 × 16 336 band: 5.6 ms against 58 ms)."""
    lut = np.zeros((256, 4), np.uint8)
    entries = np.frombuffer(plte[:len(plte) // 3 * 3], np.uint8).reshape(-1, 3)
    lut[:len(entries), :3] = entries
    return lut.view(np.uint32).ravel()


def decode_rows(path: Path, out: np.ndarray, progress: Callable[[float], None] | None = None,
                cancelled: Callable[[], bool] | None = None) -> bool:
    """Decode the PNG ``path`` into ``out`` ROWS rows at a time; False when it must be read
    whole instead (interlaced, or libpng missing from the install: then ``out`` is to be
    written again whole)."""

    header = Header(path)
    if header.interlaced or header.pixel_bytes not in _LAYOUT:
        return False
    plte: list[bytes] = []
    inflate = Inflater(_chunks(path, header, plte))
    channels = 1 if out.ndim == 2 else out.shape[2]
    line = header.row_bytes + 1
    step = max(1, min(ROWS, BAND * out[:1].nbytes // 16 // line))
    above, lut = None, None
    for y in range(0, header.height, step):
        if cancelled is not None and cancelled():
            raise Cancelled
        rows = min(step, header.height - y)
        try:
            filtered = inflate.take(rows * line)
            if len(filtered) < rows * line:
                raise ScanError("truncated", path)
            if header.colour == 3 and lut is None:
                if not plte:  # a palette image without its palette
                    raise ScanError("truncated", path)
                lut = palette_lut(plte[0])
            raw = _unfilter(header, filtered, rows, above)
        except ImportError:  # a trimmed bundle without imagecodecs' PNG codec
            return False
        except (ScanError, MemoryError):
            raise
        except Exception as exc:  # zlib's or libpng's words for a damaged stream
            if "memory" in str(exc).lower():
                raise MemoryError from exc
            raise ScanError("truncated", path) from exc
        out[y:y + rows] = _samples(header, raw, lut, out.dtype, channels)
        above = raw[-1].tobytes()
        if progress is not None:
            progress((y + rows) / header.height)
    return True
