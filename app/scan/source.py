"""What every reader of a scan shares: its description, the checks made from the header before a
pixel is decoded, and level 0 read in place (``GuardedSource``)."""

from __future__ import annotations

import logging
import os
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .errors import ScanError
from .filearray import FileArray

#: the decoder's own words behind "truncated or damaged" (PHOTOTHEO_LOG=debug shows them)
_LOG = logging.getLogger("phototheo.scan")

MAX_PIXELS = 1_000_000_000  # 1 Gpx: a 16-bit RGB at that size is already 6 GB decoded
#: Rows of level 0 that bound the memory of opening a scan: at most 1.5 × this many rows' bytes
#: are allocated at once, whatever the size of the image (``ScanInfo.band_nbytes``).
BAND = 512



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

    @property
    def band_nbytes(self) -> int:
        """The bytes of BAND rows decoded: what opening the scan may allocate is bounded by it."""
        return BAND * self.width * self.channels * np.dtype(self.dtype).itemsize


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


class ScanSource:
    info: ScanInfo
    #: the level of the pyramid that ``preview`` gives exactly, from the decoder's own reduced
    #: decode (a JPEG's draft at 1/8 is level 3); 0 when it gives none
    reduced_level = 0
    #: whether the quick picture is made alongside the full decode, on the other core
    preview_alongside = False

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
