"""A TIFF scan through tifffile and imagecodecs."""

from __future__ import annotations

import math
import os
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

from .errors import Cancelled, ScanError
from .source import _LOG, GuardedSource, ScanInfo, ScanSource, _check_bomb, _check_size, _normalize


class TiffSource(ScanSource):
    def __init__(self, path: Path):
        import tifffile

        self.path = path
        try:
            with tifffile.TiffFile(path) as tif:
                page = tif.pages.first
                self._read_header(page, os.path.getsize(path))
        except ScanError:
            raise
        except Exception as exc:  # tifffile's errors are many kinds of "not a valid TIFF"
            _LOG.debug("%s: %r", path, exc)
            raise ScanError("truncated", path) from exc

    def _read_header(self, page, size: int) -> None:
        path = self.path
        bits, fmt, photometric = page.bitspersample, page.sampleformat, int(page.photometric)
        h, w = page.imagelength, page.imagewidth
        _check_size(path, w, h)
        if fmt == 3:
            raise ScanError("float", path, bits=bits)
        if bits == 1:
            raise ScanError("bilevel", path)
        if photometric == 5:
            raise ScanError("cmyk", path)
        if photometric == 3:
            raise ScanError("unsupported", path, detail="palette colour")
        if bits not in (8, 16) or fmt not in (1, 2):
            raise ScanError("unsupported", path, detail=f"{bits}-bit samples")
        if photometric not in (0, 1, 2, 6):  # WhiteIsZero, BlackIsZero, RGB, YCbCr (JPEG)
            raise ScanError("unsupported", path, detail=f"photometric {photometric}")
        ends = np.asarray(page.dataoffsets, np.int64) + np.asarray(page.databytecounts, np.int64)
        if ends.size == 0 or int(ends.max()) > size:
            raise ScanError("truncated", path)
        samples = page.samplesperpixel
        channels = 3 if photometric in (2, 6) and samples >= 3 else 1
        self.invert = photometric == 0
        self.contig = page.planarconfig == 1 or samples == 1
        self._memmappable = bool(page.is_memmappable) and self.contig and not self.invert
        self.segments = len(page.dataoffsets)
        self.tiled = page.is_tiled
        self.seg_h = page.tilelength if page.is_tiled else page.rowsperstrip
        self.seg_w = page.tilewidth if page.is_tiled else w
        self.info = ScanInfo(str(path), w, h, channels, np.dtype(np.uint16 if bits == 16
                                                                 else np.uint8), "TIFF")
        _check_bomb(self.info, int(np.asarray(page.databytecounts, np.int64).sum()))

    @property
    def memmappable(self) -> bool:
        return self._memmappable

    def memmap(self) -> GuardedSource:
        try:
            source = GuardedSource.of_tiff(self.path, self.info.channels)
        except (OSError, ValueError):  # shorter than its header says: cut since it was opened
            raise ScanError("truncated", self.path) from None
        if os.path.getsize(self.path) < source.nbytes_in_file:
            raise ScanError("truncated", self.path)
        return source

    def _fix(self, a: np.ndarray) -> np.ndarray:
        a = _normalize(a, self.info.channels)
        return ~a if self.invert else a  # WhiteIsZero: dark is high, as the film shows it

    def preview(self, max_side: int = 1024) -> np.ndarray | None:
        h, w = self.info.height, self.info.width
        step = max(1, math.ceil(max(h, w) / max_side))
        if self.memmappable:
            return np.ascontiguousarray(self.memmap()[::step, ::step])
        if not self.contig:
            return None
        # decode only the segments that hold a row of the strided picture; with short strips
        # or tiles every row of segments would be wanted, so take a coarser step then, one
        # that decodes at most a quarter of them
        per_row = math.ceil(w / self.seg_w)
        seg_rows = math.ceil(h / self.seg_h)
        if self.seg_h * 4 > step and seg_rows >= 8:
            step = self.seg_h * max(4, math.ceil(step / self.seg_h))
        wanted = [r for r in range(seg_rows)
                  if (-(r * self.seg_h)) % step < min(self.seg_h, h - r * self.seg_h)]
        if len(wanted) * 4 > seg_rows + 4:  # no cheaper than the full decode: wait for it
            return None
        import tifffile

        out = np.zeros((math.ceil(h / step), math.ceil(w / step))
                       + ((3,) if self.info.channels == 3 else ()), self.info.dtype)
        try:
            with tifffile.TiffFile(self.path) as tif:
                page, fh = tif.pages.first, tif.filehandle
                chunks = []  # read in file order, then decode on two threads
                for i in (r * per_row + c for r in wanted for c in range(per_row)):
                    fh.seek(page.dataoffsets[i])
                    chunks.append((fh.read(page.databytecounts[i]), i))

                def one(chunk) -> None:
                    seg, idx, _shape = page.decode(chunk[0], chunk[1],
                                                   jpegtables=page.jpegtables)
                    self._place_strided(out, seg, idx[2], idx[3], step)

                with ThreadPoolExecutor(max_workers=2) as pool:
                    list(pool.map(one, chunks))
        except MemoryError:
            raise ScanError("memory", self.path) from None
        except Exception as exc:
            _LOG.debug("%s: %r", self.path, exc)
            raise ScanError("truncated", self.path) from exc
        return out

    def _place_strided(self, out, seg, y0, x0, step) -> None:
        h, w = self.info.height, self.info.width
        seg = self._fix(seg[0])  # (rows, cols, samples)
        rows = seg[(-y0) % step::step]
        cols = rows[:, (-x0) % step::step]
        oy, ox = -(-y0 // step), -(-x0 // step)
        ny = min(cols.shape[0], out.shape[0] - oy, -(-(h - y0) // step))
        nx = min(cols.shape[1], out.shape[1] - ox, -(-(w - x0) // step))
        if ny > 0 and nx > 0:
            out[oy:oy + ny, ox:ox + nx] = cols[:ny, :nx]

    def decode_into(self, out, progress=None, cancelled=None) -> None:
        import tifffile

        h, w = self.info.height, self.info.width
        try:
            with tifffile.TiffFile(self.path) as tif:
                page = tif.pages.first
                if not self.contig:  # planar RGB: rare; one plain decode
                    out[...] = self._fix(np.moveaxis(page.asarray(), 0, -1))
                    return
                n = self.segments

                def place(result) -> None:  # in the decoding threads
                    seg, idx, _shape = result
                    if seg is None:
                        raise ScanError("truncated", self.path)
                    y0, x0 = idx[2], idx[3]
                    seg = self._fix(seg[0])
                    ny, nx = min(seg.shape[0], h - y0), min(seg.shape[1], w - x0)
                    out[y0:y0 + ny, x0:x0 + nx] = seg[:ny, :nx]

                # buffersize: the compressed bytes are read 16 MB at a time, not all at once
                for k, _ in enumerate(page.segments(maxworkers=2, func=place,
                                                    buffersize=16 << 20)):
                    if cancelled is not None and k % 16 == 0 and cancelled():
                        raise Cancelled
                    if progress is not None and k % 64 == 0:
                        progress(k / n)
        except (Cancelled, ScanError):
            raise
        except MemoryError:
            raise ScanError("memory", self.path) from None
        except Exception as exc:
            _LOG.debug("%s: %r", self.path, exc)
            raise ScanError("truncated", self.path) from exc
