"""Bounds on what an input file may make the program do.

A hostile or broken file must fail with a message naming the limit, never hang (a FIFO, a
device), never exhaust memory (a zip bomb, a sheet that claims 17 billion cells) and never make
the solver overflow (a focal length of 1e308 mm).
"""

from __future__ import annotations

import os
import stat
import zipfile
from pathlib import Path
from typing import BinaryIO

from core.base.errors import FieldBookError
from core.base.messages import Msg, msg
from core.base.vocab import FOCAL_MM

#: Bounds on what a file may make the program do (hostile or broken files must not eat memory).
MAX_INPUT_BYTES = 64 * 1024 * 1024  # a CSV or project (100 000 points, two stations: 11 MB)
MAX_XLSX_INFLATED = 128 * 1024 * 1024  # all parts of a workbook together, unpacked
MAX_ROWS = 1_000_000
MAX_COLUMNS = 256
#: fiducial marks of one plate: a camera has 4 to 8, a réseau plate a few dozen to a hundred
#: or so; 300 000 took 62 s and 2.1 GB in the window
MAX_FIDUCIALS = 256
#: characters of a point name: a name is a label on a plate, a cell, a DXF TEXT (AutoCAD takes
#: 2049 bytes); a 100 000-character one took 61 s to draw
MAX_NAME = 100
FOCAL_MAX = FOCAL_MM[1]  # mm; 1e308 made the solver overflow (LinAlgError)

def open_limited(path: str | os.PathLike, limit: int | None = None) -> BinaryIO:
    """A regular file of at most ``limit`` bytes, opened for reading. A FIFO or a device is
    refused before it is read (reading /dev/zero or a pipe would never end)."""
    path = Path(path)
    limit = MAX_INPUT_BYTES if limit is None else limit
    try:
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_BINARY", 0))
    except FileNotFoundError:
        raise FieldBookError(msg("read.no_file"), source=str(path)) from None
    except OSError as exc:
        raise FieldBookError(msg("read.cannot", reason=str(exc.strerror or exc)),
                             source=str(path)) from None
    info = os.fstat(fd)
    if stat.S_ISDIR(info.st_mode):  # before fdopen, which refuses a folder with its own error
        os.close(fd)
        raise FieldBookError(msg("read.folder"), source=str(path))
    fh = os.fdopen(fd, "rb")
    if not stat.S_ISREG(info.st_mode):
        fh.close()
        raise FieldBookError(msg("read.not_regular"), source=str(path))
    if info.st_size > limit:
        fh.close()
        raise FieldBookError(msg("limit.file_size", size=mib(info.st_size), limit=mib(limit)),
                             source=str(path))
    return fh


def read_limited(path: str | os.PathLike, limit: int | None = None) -> bytes:
    """The bytes of a regular file of at most ``limit`` bytes (``open_limited``)."""
    limit = MAX_INPUT_BYTES if limit is None else limit
    with open_limited(path, limit) as fh:
        try:
            data = fh.read(limit + 1)
        except OSError as exc:
            raise FieldBookError(msg("read.cannot", reason=str(exc.strerror or exc)),
                                 source=str(path)) from None
    if len(data) > limit:
        raise FieldBookError(msg("limit.file_more", limit=mib(limit)),
                             source=str(path))
    return data


def mib(n: int) -> Msg:
    return msg("limit.mib", n=n / 1024 / 1024) if n >= 1024 * 1024 else msg("limit.bytes", n=n)


def check_workbook(path: Path) -> None:
    """Refuse a workbook whose parts would unpack beyond ``MAX_XLSX_INFLATED`` (a zip bomb), by
    the sizes its central directory declares — Python's zipfile never inflates a part beyond
    its declared size, so the check holds for what is read afterwards."""
    try:
        with zipfile.ZipFile(path) as z:
            parts = z.infolist()
    except (zipfile.BadZipFile, OSError, ValueError, EOFError):
        raise FieldBookError(msg("read.not_zip"), source=str(path)) from None
    total = sum(p.file_size for p in parts)
    if total > MAX_XLSX_INFLATED:
        raise FieldBookError(msg("limit.workbook", size=mib(total),
                                 limit=mib(MAX_XLSX_INFLATED)),
                             source=str(path))


def regular_file(path: Path) -> None:
    """A regular file of at most MAX_INPUT_BYTES (the workbook itself, still packed)."""
    try:
        info = os.stat(path)
    except FileNotFoundError:
        raise FieldBookError(msg("read.no_file"), source=str(path)) from None
    except OSError as exc:
        raise FieldBookError(msg("read.cannot", reason=str(exc.strerror or exc)),
                             source=str(path)) from None
    if not stat.S_ISREG(info.st_mode):
        raise FieldBookError(msg("read.not_regular"),
                             source=str(path))
    if info.st_size > MAX_INPUT_BYTES:
        raise FieldBookError(msg("limit.file_size", size=mib(info.st_size),
                                 limit=mib(MAX_INPUT_BYTES)),
                             source=str(path))


