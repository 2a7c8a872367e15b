"""A file's packed bytes to decode from, without holding them in the process.

libjpeg and LZW through imagecodecs decode from a buffer. Read into memory, the buffer is the
packed file (73 MB of a 192-Mpx JPEG, three bands) or a strip that can be the whole image. A
private copy beside the cache, mapped read-only, puts those pages in the kernel's page cache
instead; the copy has no name, so nothing can cut it short while it is read (a mapped file
truncated under a reader is SIGBUS, not an error).
"""

from __future__ import annotations

import contextlib
import errno
import logging
import mmap
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path

import numpy as np

_LOG = logging.getLogger("phototheo.scan")


def beside(out: np.ndarray) -> Path | None:
    """The folder of the mapped file ``out`` writes into (the cache), if it is one."""
    name = getattr(out, "filename", None)
    return Path(name).parent if name else None


@contextlib.contextmanager
def packed(path: Path, folder: Path | None, offset: int = 0,
           count: int | None = None) -> Iterator[mmap.mmap | bytes]:
    """``count`` bytes of ``path`` from ``offset`` (all of it by default) as a map of an unnamed
    copy in ``folder``; where no copy can be made there (no folder, a full disk) the bytes read
    into memory. Fewer bytes than asked when the file is shorter."""
    with open(path, "rb") as src:
        if count is None:
            count = max(0, os.fstat(src.fileno()).st_size - offset)
        size = 0
        try:
            copy = tempfile.TemporaryFile(dir=folder) if folder is not None else None
        except OSError:
            copy = None
        with copy if copy is not None else contextlib.nullcontext():
            if copy is not None:
                try:
                    size = _copy(src, copy, offset, count)
                except OSError as exc:  # the disk is full: read the bytes instead
                    _LOG.debug("%s: %r", path, exc)
                    size = 0
            if size == 0:
                src.seek(offset)
                yield src.read(count)
                return
            assert copy is not None  # size > 0 only after a copy
            with mmap.mmap(copy.fileno(), size, access=mmap.ACCESS_READ) as mapped:
                yield mapped


def _copy(src, dst, offset: int, count: int) -> int:
    """In the kernel where it can (no bytes through the process), else by 1-MB blocks; the
    number of bytes copied."""
    done = 0
    try:
        while done < count:
            n = os.sendfile(dst.fileno(), src.fileno(), offset + done, count - done)
            if n == 0:
                break
            done += n
    except OSError as exc:
        if exc.errno not in (errno.EINVAL, errno.ENOSYS, errno.EOPNOTSUPP):  # no sendfile
            raise
        dst.seek(0)
        dst.truncate()
        src.seek(offset)
        done = 0
        while done < count:
            block = src.read(min(1 << 20, count - done))
            if not block:
                break
            dst.write(block)
            done += len(block)
    dst.flush()
    return done
