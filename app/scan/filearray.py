"""Pixels of a file read with ``pread``, never through a memory map.

Reading a page of a mapped file that another program has truncated (a scanner or an editor
saving over the scan, a clean-up of the cache) kills the process with SIGBUS, which Python
cannot catch, and no check made before the read closes the gap. A ``pread`` of the same bytes
returns short instead: ``FileArray`` raises ``ScanError("changed")`` then. A read copies the
rows asked for (a tile is 256 short reads, about 0.3 ms; a band of the pyramid one long read),
which is what the map did too when its pages came in.
"""

from __future__ import annotations

import os
import threading

import numpy as np

from .errors import ScanError

_SEEK_LOCK = threading.Lock()  # only where the system has no pread (Windows)
BAND_BYTES = 16 << 20  # rows read whole for a tile, at most (256 rows of 16 000 px RGB 16-bit)


def _pread(fd: int, n: int, offset: int) -> bytes:
    if hasattr(os, "pread"):
        return os.pread(fd, n, offset)
    with _SEEK_LOCK:
        os.lseek(fd, offset, os.SEEK_SET)
        return os.read(fd, n)


class FileArray:
    """A read-only (h, w) or (h, w, c) array stored row after row at ``offset`` in ``path``.

    ``samples`` per pixel are stored; ``keep`` picks the ones read out (0: the grey of a
    grey+alpha file, 3: the RGB of an RGBA one, None: all). Indexing takes row and column
    slices and returns a contiguous array in native byte order."""

    kind = "cache_changed"  # the message when the file is found shorter than it was

    def __init__(self, path, offset: int, shape: tuple[int, ...], dtype,
                 keep: int | None = None):
        self.path = str(path)
        self._fd = os.open(self.path, os.O_RDONLY | getattr(os, "O_BINARY", 0)
                           | getattr(os, "O_NONBLOCK", 0))
        self._offset = int(offset)
        self._file_dtype = np.dtype(dtype)
        self._h, self._w = int(shape[0]), int(shape[1])
        self._samples = int(shape[2]) if len(shape) > 2 else 1
        self._keep = keep
        self._row_bytes = self._w * self._samples * self._file_dtype.itemsize
        self.dtype = self._file_dtype.newbyteorder("=")
        tail: tuple[int, ...] = ()
        if keep is None and len(shape) > 2:
            tail = (self._samples,)
        elif keep == 3:
            tail = (3,)
        self.shape = (self._h, self._w) + tail
        self.ndim = len(self.shape)
        self._lock = threading.Lock()
        self._kept: tuple[tuple[int, int], np.ndarray] | None = None

    @property
    def nbytes_in_file(self) -> int:
        return self._offset + self._h * self._row_bytes

    def close(self) -> None:
        fd, self._fd = self._fd, -1
        if fd >= 0:
            os.close(fd)

    def __del__(self) -> None:
        try:
            self.close()
        except OSError:
            pass

    def _check(self) -> None:
        """Hook for a file that may be replaced whole (the scan read in place)."""

    def _read(self, offset: int, n: int) -> bytes:
        data = _pread(self._fd, n, offset)
        while len(data) < n:  # a regular file reads short only at its end; retry once to know
            more = _pread(self._fd, n - len(data), offset + len(data))
            if not more:
                raise ScanError(self.kind, self.path)
            data += more
        return data

    def __getitem__(self, key) -> np.ndarray:
        self._check()
        if not isinstance(key, tuple):
            key = (key,)
        if len(key) > 2:
            raise TypeError("a FileArray takes a row and a column (index or slice)")
        drop = tuple(i for i, k in enumerate(key) if not isinstance(k, slice))
        key = tuple(k if isinstance(k, slice) else self._one(k, (self._h, self._w)[i])
                    for i, k in enumerate(key))
        rows = range(*key[0].indices(self._h))
        r0, r1, rs = rows.start, rows.stop, rows.step
        c0, c1, cs = (key[1] if len(key) > 1 else slice(None)).indices(self._w)
        n_rows = len(rows)
        span = max(c1 - c0, 0) if cs > 0 else 0
        if cs < 0 or rs < 0:
            raise TypeError("a FileArray reads forward only")
        pixel = self._samples * self._file_dtype.itemsize
        if n_rows == 0 or span == 0:
            out = np.empty((n_rows, len(range(c0, c1, cs)), self._samples), self._file_dtype)
        elif rs == 1 and span * 2 >= self._w:  # most of each row: one long read
            data = self._read(self._offset + r0 * self._row_bytes, n_rows * self._row_bytes)
            out = np.frombuffer(data, self._file_dtype).reshape(
                n_rows, self._w, self._samples)[:, c0:c1:cs]
        elif rs == 1 and n_rows * self._row_bytes <= BAND_BYTES:
            out = self._band(r0, r1)[:, c0:c1:cs]  # a tile: its neighbours share the read
        else:
            buf = bytearray(n_rows * span * pixel)
            step = span * pixel
            for i, r in enumerate(range(r0, r1, rs)):
                buf[i * step:(i + 1) * step] = self._read(
                    self._offset + r * self._row_bytes + c0 * pixel, step)
            out = np.frombuffer(buf, self._file_dtype).reshape(
                n_rows, span, self._samples)[:, ::cs]
        if self._keep == 0 or (self._keep is None and self._samples == 1):
            out = out[..., 0]
        elif self._keep == 3:
            out = out[..., :3]
        out = np.ascontiguousarray(out, dtype=self.dtype)
        return out[tuple(0 if i in drop else slice(None) for i in range(out.ndim))] if drop \
            else out

    @staticmethod
    def _one(index, size: int) -> slice:
        i = int(index)  # an integer or a numpy one; anything else is a TypeError
        if not -size <= i < size:
            raise IndexError(f"index {i} is outside 0 … {size - 1}")
        i %= size
        return slice(i, i + 1)

    def _band(self, r0: int, r1: int) -> np.ndarray:
        """Rows r0…r1 whole, kept for the next tile of the same rows (a repaint asks for a row
        of tiles; 256 short reads a tile were 0.75 ms, most of a settled repaint)."""
        with self._lock:
            if self._kept is not None and self._kept[0] == (r0, r1):
                return self._kept[1]
        data = self._read(self._offset + r0 * self._row_bytes, (r1 - r0) * self._row_bytes)
        band = np.frombuffer(data, self._file_dtype).reshape(r1 - r0, self._w, self._samples)
        with self._lock:
            self._kept = ((r0, r1), band)
        return band

    def __array__(self, dtype=None, copy=None) -> np.ndarray:
        a = self[:, :]
        return a if dtype is None else a.astype(dtype)

    def __len__(self) -> int:
        return self._h


def open_npy(path) -> FileArray:
    """A level cached as ``.npy`` (C order), checked to hold all its bytes."""
    with open(path, "rb") as fh:
        version = np.lib.format.read_magic(fh)
        read = np.lib.format.read_array_header_1_0 if version == (1, 0) \
            else np.lib.format.read_array_header_2_0
        shape, fortran, dtype = read(fh)
        offset = fh.tell()
    if fortran or len(shape) not in (2, 3) or dtype.hasobject:
        raise ValueError(f"{path}: not a cached level")
    a = FileArray(path, offset, shape, dtype)
    if os.fstat(a._fd).st_size < a.nbytes_in_file:
        a.close()
        raise ValueError(f"{path}: shorter than its header says")
    return a
