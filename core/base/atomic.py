"""The one way PhotoTheo writes a file: all of it, or nothing, and the old file untouched.

A full disk, a file-size limit or a dying USB stick must never leave a truncated project (or
report) where a good one was. So every write goes to a temporary file in the target's own
folder (a rename across file systems is not atomic), every byte is checked to have been written
(``os.write`` may write fewer bytes than asked), the data is flushed and fsynced, the temporary
file is renamed over the target with ``os.replace``, and the folder is fsynced so that the rename
itself survives a power cut. On any error the temporary file is removed, the previous file
stays whole and ``WriteError`` names the path and the reason.

``write_bytes``/``write_text`` write a whole payload; ``open_atomic`` gives a file object for
code that writes piece by piece (committed when the ``with`` block ends without an error).
"""

from __future__ import annotations

import errno
import os
import secrets
import stat
from collections.abc import Callable
from pathlib import Path
from types import TracebackType

from core.base.errors import PhotoTheoError
from core.base.hints import StrPath
from core.base.messages import Msg, msg


class WriteError(PhotoTheoError):
    """A file could not be written; the previous file (if any) is intact."""

    def __init__(self, path: StrPath, reason: str) -> None:
        self.path = os.fspath(path)
        self.reason = reason
        super().__init__(msg("write.failed", path=self.path, reason=reason))


def describe(exc: OSError) -> Msg | str:
    """The reason of an OSError in words a person can act on."""
    if exc.errno == errno.EFBIG:
        return msg("write.too_big")
    if exc.errno == errno.ENOSPC:
        return msg("write.no_space")
    return exc.strerror or str(exc)


def _target(path: StrPath) -> Path:
    """Where the data really goes: through symlinks, and never over a device, FIFO or folder
    (renaming over /dev/full would replace the device node)."""
    target = Path(os.path.realpath(os.fspath(path)))
    try:
        st = os.stat(target)
    except FileNotFoundError:
        return target
    except OSError as exc:
        raise WriteError(path, describe(exc)) from None
    if not stat.S_ISREG(st.st_mode):
        raise WriteError(path, msg("write.not_regular"))
    return target


def _write_all(fd: int, data: bytes | memoryview, path: StrPath) -> None:
    view = memoryview(data).cast("B")
    while view:
        n = os.write(fd, view)
        if n <= 0:  # nothing written and no error: the device is full
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), os.fspath(path))
        view = view[n:]


def _fsync_folder(folder: Path) -> None:
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return  # Windows cannot open a folder; its rename is durable enough
    try:
        os.fsync(fd)
    except OSError as exc:
        if exc.errno not in (errno.EINVAL, errno.ENOTSUP, errno.EBADF):
            raise
    finally:
        os.close(fd)


NAME_MAX = 255  # bytes of one file name on every file system in use (ext4, APFS, NTFS, FAT)


def _beside(target: Path, tail: str) -> Path:
    """A hidden temporary name beside ``target``: "." + its name + ``tail``, the name cut so
    the whole stays within NAME_MAX bytes (a valid 250-byte name made every writer fail)."""
    room = NAME_MAX - len(os.fsencode("." + tail))
    return target.with_name("." + os.fsdecode(os.fsencode(target.name)[:room]) + tail)


def _put_in_place(finished: StrPath, target: Path) -> None:
    """Rename the finished, fsynced file over ``target``, keeping the permissions it had."""
    try:
        os.chmod(finished, stat.S_IMODE(os.stat(target).st_mode))
    except FileNotFoundError:
        pass
    os.replace(finished, target)


def _sync_folder(target: Path, path: StrPath) -> None:
    try:
        _fsync_folder(target.parent)
    except OSError as exc:  # the file is there, but its rename may not survive a crash
        raise WriteError(path, msg("write.folder_sync", reason=describe(exc))) from None


class AtomicFile:
    """A temporary file that becomes ``path`` on ``commit()`` and vanishes on ``abort()``."""

    def __init__(self, path: StrPath, encoding: str | None = None) -> None:
        self.path = os.fspath(path)
        self.encoding = encoding
        self.target = _target(path)
        self.tmp = _beside(self.target, f".{secrets.token_hex(4)}.tmp")
        try:
            # 0o666 less the umask, like any new file (mkstemp would make it 0600)
            self.fd = os.open(self.tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL
                              | getattr(os, "O_BINARY", 0), 0o666)
        except OSError as exc:
            raise WriteError(self.path, describe(exc)) from None
        self.closed = False

    def write(self, data: bytes | str) -> int:
        if isinstance(data, str):
            data = data.encode(self.encoding or "utf-8")
        try:
            _write_all(self.fd, data, self.tmp)
        except OSError as exc:
            self.abort()
            raise WriteError(self.path, describe(exc)) from None
        return len(data)

    def commit(self) -> None:
        try:
            os.fsync(self.fd)
            os.close(self.fd)
            self.closed = True
            _put_in_place(self.tmp, self.target)
        except OSError as exc:
            self.abort()
            raise WriteError(self.path, describe(exc)) from None
        _sync_folder(self.target, self.path)

    def abort(self) -> None:
        if not self.closed:
            self.closed = True
            try:
                os.close(self.fd)
            except OSError:
                pass
        try:
            os.unlink(self.tmp)
        except OSError:
            pass

    def __enter__(self) -> AtomicFile:
        return self

    def __exit__(self, etype: type[BaseException] | None, value: BaseException | None,
                 tb: TracebackType | None) -> None:
        if etype is None:
            self.commit()
        else:
            self.abort()


def open_atomic(path: StrPath, encoding: str | None = None) -> AtomicFile:
    """``with open_atomic(p) as f: f.write(...)``: ``path`` is replaced when the block ends
    without an error; ``str`` is encoded with ``encoding`` (UTF-8)."""
    return AtomicFile(path, encoding)


def write_bytes(path: StrPath, data: bytes) -> None:
    with open_atomic(path) as f:
        f.write(data)


def write_text(path: StrPath, text: str, encoding: str = "utf-8") -> None:
    write_bytes(path, text.encode(encoding))


def scratch_beside(path: StrPath, suffix: str = "") -> Path:
    """A fresh hidden name in the real folder of ``path`` (through symlinks), for a file that a
    writer of its own (a report library) fills and ``replace_with`` then puts in place; raises
    ``WriteError`` at once when ``path`` is a device, FIFO or folder."""
    target = _target(path)
    return _beside(target.with_name(target.stem), f".{secrets.token_hex(4)}.part{suffix}")


def write_with(path: StrPath, make: Callable[[Path], object], suffix: str = "") -> None:
    """``make(scratch)`` writes the whole file (a library's writer that wants a file name), then
    it takes the place of ``path`` as ``replace_with`` puts it; on any error the scratch file
    is removed, an ``OSError`` said as ``WriteError``, and ``path`` stays as it was."""
    scratch = scratch_beside(path, suffix)
    try:
        make(scratch)
    except BaseException as exc:
        try:
            os.unlink(scratch)
        except OSError:
            pass
        if isinstance(exc, OSError):
            raise WriteError(path, describe(exc)) from None
        raise
    replace_with(path, scratch)


def replace_with(path: StrPath, finished: StrPath) -> None:
    """Put the finished, closed file ``finished`` (in the folder of ``path``, see
    ``scratch_beside``) in place of ``path`` as ``AtomicFile.commit`` does: its bytes fsynced,
    renamed over the target, the folder fsynced. Never over a device, FIFO or folder; on any
    error ``finished`` is removed and the previous file stays whole."""
    try:
        target = _target(path)
        fd = os.open(finished, os.O_RDONLY | getattr(os, "O_BINARY", 0))
        try:
            os.fsync(fd)
        finally:
            os.close(fd)
        _put_in_place(finished, target)
    except (OSError, WriteError) as exc:
        try:
            os.unlink(finished)
        except OSError:
            pass
        if isinstance(exc, WriteError):
            raise
        raise WriteError(path, describe(exc)) from None
    _sync_folder(target, path)
