"""A TIFF scan through tifffile and imagecodecs."""

from __future__ import annotations

import math
import os
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

from .errors import Cancelled, ScanError
from .packed import beside, packed
from .pngrows import PIECE, Inflater
from .source import _LOG, GuardedSource, ScanInfo, ScanSource, _check_bomb, _check_size, _normalize

MIN_PACKED = 1 << 20  # packed bytes read at a time, at least (else a quarter of a band)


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
        self.tiled = bool(page.is_tiled)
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
        import tifffile

        with tifffile.TiffFile(self.path) as tif:
            page = tif.pages.first
            if not self.tiled and self.seg_h * w * page.samplesperpixel \
                    * self.info.dtype.itemsize > self._budget():
                return None  # strips larger than a band: no picture before the decode
            prefix = not self.tiled and _prefix_codec(page)
            if not prefix:
                coarse = self._coarse_step(step)
                if coarse is None:
                    return None
                step = coarse
            out = np.zeros((math.ceil(h / step), math.ceil(w / step))
                           + ((3,) if self.info.channels == 3 else ()), self.info.dtype)
            per_row = math.ceil(w / self.seg_w)
            wanted = [r * per_row + c for r in range(math.ceil(h / self.seg_h))
                      if (-(r * self.seg_h)) % step < min(self.seg_h, h - r * self.seg_h)
                      for c in range(per_row)]

            def one(item) -> None:
                i, data = item
                y0 = (i // per_row) * self.seg_h
                if prefix:  # decode a strip only as far as its last row in the picture
                    last = (min(self.seg_h, h - y0) - 1 - (-y0) % step) // step * step \
                        + (-y0) % step
                    self._place_strided(out, _strip_rows(page, data, last + 1), y0, 0, step)
                else:
                    seg, idx = _decoded(page, data, i)
                    self._place_strided(out, seg[0], idx[2], idx[3], step)

            self._each(page, wanted, one)
        return out

    def _coarse_step(self, step: int) -> int | None:
        """With short strips or tiles every row of segments would be wanted, so a coarser step,
        one that decodes at most a quarter of them; None when no step is cheaper than the full
        decode."""
        h = self.info.height
        seg_rows = math.ceil(h / self.seg_h)
        if self.seg_h * 4 > step and seg_rows >= 8:
            step = self.seg_h * max(4, math.ceil(step / self.seg_h))
        wanted = [r for r in range(seg_rows)
                  if (-(r * self.seg_h)) % step < min(self.seg_h, h - r * self.seg_h)]
        return None if len(wanted) * 4 > seg_rows + 4 else step

    def _budget(self) -> int:
        return max(MIN_PACKED, self.info.band_nbytes // 4)

    def _each(self, page, indices, func, progress=None, cancelled=None) -> None:
        """``func((index, packed bytes))`` for each segment on two threads; the packed bytes
        are read in file order, a quarter of a band at most at a time, so what is held is
        that and the two segments being decoded, not the file."""
        budget = self._budget()
        fh = page.parent.filehandle
        offsets, counts = page.dataoffsets, page.databytecounts
        done, total = 0, max(len(indices), 1)
        try:
            with ThreadPoolExecutor(max_workers=2) as pool:
                k = 0
                while k < len(indices):
                    if cancelled is not None and cancelled():
                        raise Cancelled
                    group: list[tuple[int, bytes]] = []
                    size = 0
                    while k < len(indices) and (not group or size + counts[indices[k]]
                                                <= budget):
                        i = indices[k]
                        fh.seek(offsets[i])
                        data = fh.read(counts[i])
                        if len(data) < counts[i] or counts[i] == 0:
                            raise ScanError("truncated", self.path)
                        group.append((i, data))
                        size += counts[i]
                        k += 1
                    list(pool.map(func, group))
                    del group
                    done += k - done
                    if progress is not None:
                        progress(done / total)
        except (Cancelled, ScanError):
            raise
        except MemoryError:
            raise ScanError("memory", self.path) from None
        except Exception as exc:
            _LOG.debug("%s: %r", self.path, exc)
            raise ScanError("truncated", self.path) from exc

    def _place_strided(self, out, seg, y0, x0, step) -> None:
        h, w = self.info.height, self.info.width
        seg = self._fix(seg)  # (rows, cols, samples)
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
        planar = not self.contig

        def place(item) -> None:  # in the decoding threads
            seg, idx = _decoded(page, item[1], item[0])
            y0, x0 = idx[2], idx[3]
            ny, nx = min(seg.shape[1], h - y0), min(seg.shape[2], w - x0)
            if not planar:
                out[y0:y0 + ny, x0:x0 + nx] = self._fix(seg[0])[:ny, :nx]
            elif idx[0] < (3 if out.ndim == 3 else 1):  # one sample's plane; alpha dropped
                plane = seg[0, :ny, :nx, 0]  # (depth, rows, cols, samples)
                target = out[y0:y0 + ny, x0:x0 + nx]
                if out.ndim == 3:
                    target[..., idx[0]] = ~plane if self.invert else plane
                else:
                    target[...] = ~plane if self.invert else plane

        with tifffile.TiffFile(self.path) as tif:
            page = tif.pages.first
            row = w * page.samplesperpixel * self.info.dtype.itemsize
            big = self.contig and not self.tiled and int(page.predictor) in (1, 2) \
                and page.fillorder == 1 and self.seg_h * row > self._budget()
            compression = int(page.compression)
            # a strip larger than a band: deflate inflated a few rows at a time, LZW decoded
            # straight into level 0 (it cannot be decoded by parts)
            strip = self._stream_strip if big and compression in (8, 32946) else \
                self._lzw_strip if big and compression == 5 and self._as_stored(page, out) \
                else None
            if strip is not None:
                for i in range(self.segments):
                    if cancelled is not None and cancelled():
                        raise Cancelled
                    strip(page, i, out)
                    if progress is not None:
                        progress((i + 1) / self.segments)
            else:
                self._each(page, list(range(self.segments)), place, progress, cancelled)

    def _as_stored(self, page, out) -> bool:
        """``out`` holds the strips' samples as they are stored (no alpha to drop, no byte
        order to swap), in one block of memory: a strip can be decoded straight into it."""
        samples = out.shape[2] if out.ndim == 3 else 1
        native = page.dtype.itemsize == 1 or page.parent.byteorder == (
            "<" if np.little_endian else ">")
        return (beside(out) is not None and out.flags.c_contiguous and native
                and page.samplesperpixel == samples and out.dtype == page.dtype)

    def _lzw_strip(self, page, i: int, out) -> None:
        """Strip ``i`` of an LZW TIFF decoded into ``out``'s own rows, from its packed bytes
        mapped: LZW cannot be decoded by parts with the libraries kept here, and one strip can
        be the whole image, which would otherwise be held in the process twice over."""
        import imagecodecs
        import tifffile

        y0 = i * self.seg_h
        rows = min(self.seg_h, self.info.height - y0)
        if rows <= 0:
            return
        target = _lzw_rows(out, y0, rows)
        count = int(page.databytecounts[i])
        try:
            with packed(self.path, beside(out), int(page.dataoffsets[i]), count) as data:
                if len(data) < count or count == 0:
                    raise ScanError("truncated", self.path)
                got = len(imagecodecs.lzw_decode(data, out=target.data))
        except (ScanError, MemoryError):
            raise
        except Exception as exc:  # the codec's words for a damaged stream
            _LOG.debug("%s: %r", self.path, exc)
            raise ScanError("truncated", self.path) from exc
        if got < target.size:
            raise ScanError("truncated", self.path)
        w, samples = self.info.width, page.samplesperpixel
        step = max(1, self._budget() // (w * samples * page.dtype.itemsize))
        for y in range(y0, y0 + rows, step):  # in place, a part of a band at a time
            a = out[y:min(y + step, y0 + rows)].reshape(-1, w, samples)
            if int(page.predictor) == 2:  # horizontal differencing, row by row
                tifffile.TIFF.UNPREDICTORS[2](a, axis=-2, out=a)
            if self.invert:
                np.invert(a, out=a)

    def _stream_strip(self, page, i: int, out) -> None:
        """Strip ``i`` of a deflate TIFF inflated into ``out`` a quarter of a band at a time,
        its packed bytes read PIECE at a time (one strip can be the whole image)."""
        import tifffile

        w, samples = self.info.width, page.samplesperpixel
        row = w * samples * page.dtype.itemsize
        y0 = i * self.seg_h
        rows = min(self.seg_h, self.info.height - y0)
        if rows <= 0:
            return
        step = max(1, self._budget() // row)
        inflate = Inflater(_pieces(page.parent.filehandle, page.dataoffsets[i],
                                   page.databytecounts[i]))
        try:
            for y in range(0, rows, step):
                n = min(step, rows - y)
                raw = inflate.take(n * row)
                if len(raw) < n * row:
                    raise ScanError("truncated", self.path)
                a = np.frombuffer(raw, page.parent.byteorder + page.dtype.char)
                a = a.astype(page.dtype.newbyteorder("=")).reshape(n, w, samples)
                if int(page.predictor) == 2:  # horizontal differencing, row by row
                    tifffile.TIFF.UNPREDICTORS[2](a, axis=-2, out=a)
                out[y0 + y:y0 + y + n] = self._fix(a)
        except (ScanError, MemoryError):
            raise
        except Exception as exc:  # zlib's words for a damaged stream
            _LOG.debug("%s: %r", self.path, exc)
            raise ScanError("truncated", self.path) from exc


def _lzw_rows(out, y0: int, rows: int) -> np.ndarray:
    """Rows ``y0 …`` of ``out`` as the bytes a strip decodes to (a view: no copy)."""
    return out[y0:y0 + rows].reshape(-1).view(np.uint8)


def _pieces(fh, offset: int, count: int):
    """The bytes of one segment, PIECE at a time."""
    fh.seek(offset)
    left = count
    while left > 0:
        data = fh.read(min(left, PIECE))
        if not data:
            return
        left -= len(data)
        yield data


def _decoded(page, data: bytes, index: int) -> tuple[np.ndarray, tuple]:
    seg, idx, _shape = page.decode(data, index, jpegtables=page.jpegtables)
    if seg is None:  # tifffile's word for a segment with no bytes
        raise ScanError("truncated", page.parent.filehandle.path)
    return seg, idx


#: compressions whose strip can be decoded only as far as the rows wanted: none, LZW, deflate
_PREFIX = (1, 5, 8, 32946)


def _prefix_codec(page) -> bool:
    return (int(page.compression) in _PREFIX and int(page.predictor) in (1, 2)
            and page.fillorder == 1)


def _strip_rows(page, data: bytes, rows: int) -> np.ndarray:
    """The first ``rows`` rows of a strip, (rows, width, samples), decoding no further: the
    quick picture wants one row in 16 of a 200-Mpx LZW scan (0.14 ms against 0.96 ms a strip)."""
    import zlib

    import tifffile

    width, samples = page.imagewidth, page.samplesperpixel
    itemsize = page.dtype.itemsize
    n = rows * width * samples * itemsize
    compression = int(page.compression)
    if compression == 1:
        raw = data[:n]
    elif compression == 5:
        raw = tifffile.TIFF.DECOMPRESSORS[5](data, out=n)
    else:
        raw = zlib.decompressobj().decompress(data, n)
    rows = len(raw) // (width * samples * itemsize)
    a = np.frombuffer(raw, page.parent.byteorder + page.dtype.char, rows * width * samples)
    a = a.astype(page.dtype.newbyteorder("=")).reshape(rows, width, samples)
    if int(page.predictor) == 2:  # horizontal differencing, row by row
        tifffile.TIFF.UNPREDICTORS[2](a, axis=-2, out=a)
    return a
