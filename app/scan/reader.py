"""Open a scan: TIFF through tifffile (+ imagecodecs), JPEG and PNG through Pillow.

Why these readers: tifffile reads 8/16-bit grey and RGB, strips or tiles, BigTIFF and every
compression imagecodecs knows, segment by segment (so the decode reports progress and can stop)
and memory-maps uncompressed files (a 200-Mpx scan is then never copied at all). Pillow reads
JPEG (with a draft decode at 1/8 size in a few ms: the quick preview) and PNG; its own
decompression-bomb limit (179 Mpx) is replaced by our single size check, made from the header
before a pixel is decoded. Qt's image reader is not used: it refuses images over 256 MB.

Every refusal is a ``ScanError`` with a kind and the values its message names: the message code
``scan.<kind>`` of the catalogues, so the window says it in its own language.
"""

from __future__ import annotations

import logging
import math
import os
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .direct import decode_direct
from .errors import Cancelled, ScanError
from .filearray import FileArray

#: the decoder's own words behind "truncated or damaged" (PHOTOTHEO_LOG=debug shows them)
_LOG = logging.getLogger("phototheo.scan")

MAX_PIXELS = 1_000_000_000  # 1 Gpx: a 16-bit RGB at that size is already 6 GB decoded



Progress = Callable[[float], None]


@dataclass(frozen=True)
class ScanInfo:
    path: str
    width: int
    height: int
    channels: int  # 1 grey, 3 RGB (an alpha channel is dropped)
    dtype: np.dtype  # uint8 or uint16
    format: str  # "TIFF", "JPEG", "PNG"

    @property
    def shape(self) -> tuple[int, ...]:
        return (self.height, self.width) if self.channels == 1 else (self.height, self.width, 3)

    @property
    def nbytes(self) -> int:
        return self.width * self.height * self.channels * np.dtype(self.dtype).itemsize


def _check_size(path, width: int, height: int) -> None:
    if width <= 0 or height <= 0:
        raise ScanError("empty", path, width=width, height=height)
    if width * height > MAX_PIXELS:
        raise ScanError("too_big", path, width=width, height=height,
                        mpx=f"{width * height / 1e6:.0f}", limit=f"{MAX_PIXELS / 1e6:.0f}")


#: A scan compresses a few times (film grain is noise); a file that would unpack to more than
#: this many times its packed bytes, and to more than BOMB_FLOOR, is refused before decoding (an
#: 875 KB PNG of 30000² zeros took 3.6 GB and 1.2 GB of cache only to end as "truncated").
BOMB_RATIO = 256
BOMB_FLOOR = 64 * 2**20


def _check_bomb(info: ScanInfo, packed: int) -> None:
    if info.nbytes > BOMB_FLOOR and info.nbytes > BOMB_RATIO * max(packed, 1):
        raise ScanError("bomb", info.path, mpx=f"{info.width * info.height / 1e6:.0f}",
                        packed=f"{packed / 2**20:.1f} MiB" if packed >= 2**20 else f"{packed} B",
                        ratio=f"{info.nbytes / max(packed, 1):.0f}")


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


class ScanSource:
    info: ScanInfo

    def preview(self, max_side: int = 1024) -> np.ndarray | None:
        """A quick small picture (strided or draft decode), or None when there is no quick way."""
        return None

    @property
    def memmappable(self) -> bool:
        return False

    def memmap(self) -> GuardedSource:
        raise NotImplementedError

    def decode_into(self, out: np.ndarray, progress: Progress | None = None,
                    cancelled: Callable[[], bool] | None = None) -> None:
        raise NotImplementedError


def _normalize(a: np.ndarray, channels: int) -> np.ndarray:
    """Samples last, alpha dropped: (h, w) or (h, w, 3)."""
    if a.ndim == 3 and channels == 1:
        return a[..., 0]
    if a.ndim == 3 and a.shape[2] > 3:
        return a[..., :3]
    return a


class GuardedSource(FileArray):
    """Level 0 when it is the scan itself, read in place (an uncompressed TIFF is never
    copied). Reads go through ``pread`` (``FileArray``), so a file truncated under us is a
    ``ScanError("changed")``, never SIGBUS; a file replaced whole (a new inode, size or mtime)
    is one too, though its old bytes would still read."""

    kind = "changed"

    def __init__(self, path, offset: int, shape: tuple[int, ...], dtype, keep: int | None):
        super().__init__(path, offset, shape, dtype, keep)
        self._stamp = _stamp(self.path)

    @classmethod
    def of_tiff(cls, path, channels: int) -> GuardedSource:
        """The first page of an uncompressed, contiguous TIFF; tifffile finds where its pixels
        are (the map it makes for that is dropped unread)."""
        import tifffile

        m = tifffile.memmap(path, page=0, mode="r")
        offset, shape, dtype = m.offset, m.shape, m.dtype
        del m
        samples = shape[2] if len(shape) == 3 else 1
        keep = None if samples == channels else (0 if channels == 1 else 3)
        return cls(path, offset, shape, dtype, keep)

    def intact(self) -> bool:
        try:
            return _stamp(self.path) == self._stamp
        except OSError:
            return False

    def _check(self) -> None:
        if not self.intact():
            raise ScanError("changed", self.path)


def _stamp(path: str) -> tuple[int, int, int]:
    st = os.stat(path)
    return st.st_ino, st.st_size, st.st_mtime_ns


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
            if decode_direct(self.path, self.info.format, self.mode, out):
                return
            with self._open() as img:
                img.load()
                for y in range(0, h, 512):  # a band at a time: no second copy of the image
                    out[y:y + 512] = self._array(img.crop((0, y, w, min(y + 512, h))))
        except MemoryError:
            raise ScanError("memory", self.path) from None
        except Exception as exc:  # truncated JPEG/PNG: OSError from the decoder
            _LOG.debug("%s: %r", self.path, exc)
            raise ScanError("truncated", self.path) from exc
