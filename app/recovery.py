"""Recovery copies after a crash: each window owns its own, and only orphans are offered back.

One shared ``recovery.phototheo`` let a second window offer the first one's unsaved work and, on
No or on a clean close, delete it while the first window still lived. Now each window writes
``recovery-<pid>[-<n>].phototheo`` with a ``.json`` beside it (the file it belongs to, the time)
and holds an exclusive lock on ``.lock`` (holding its pid) for as long as it lives. A copy is an
orphan — its process is gone — exactly when its lock can be taken: the operating system drops a
dead process's locks, so a stale pid or a reused one can never fool it. Offering an orphan takes
its lock first, so two windows starting together never offer the same copy.

Pure Python (no Qt): tests can crash a real process that left a copy behind.
"""

from __future__ import annotations

import itertools
import json
import os
from dataclasses import dataclass, field
from pathlib import Path

from core.base import atomic
from core.base.vocab import PROJECT_SUFFIX, RECOVERY_PREFIX

try:
    import fcntl
except ImportError:  # Windows
    fcntl = None  # type: ignore[assignment]  # no such module here: msvcrt locks instead
    import msvcrt

PREFIX = RECOVERY_PREFIX
SUFFIX = PROJECT_SUFFIX
_serial = itertools.count(1)


def _lock(path: Path) -> int | None:
    """An exclusive lock on ``path`` (created if need be): its fd, or None if someone holds it."""
    fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o666)
    try:
        if fcntl is not None:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        else:
            msvcrt.locking(fd, msvcrt.LK_NBLCK, 1)
    except OSError:
        os.close(fd)
        return None
    return fd


def _unlock(fd: int | None) -> None:
    if fd is not None:
        try:
            os.close(fd)  # closing drops the lock
        except OSError:
            pass


def _remove(*paths: Path) -> None:
    for p in paths:
        try:
            p.unlink()
        except OSError:
            pass


@dataclass
class Copy:
    """A recovery copy in the folder: the project text's file, its info, its lock."""

    path: Path
    info: dict = field(default_factory=dict)
    lock_fd: int | None = None

    @property
    def info_path(self) -> Path:
        return self.path.with_suffix(".json")

    @property
    def lock_path(self) -> Path:
        return self.path.with_suffix(".lock")

    @property
    def source(self) -> str | None:
        """The project file the copy belongs to (None: a field book never saved)."""
        src = self.info.get("path")
        return str(src) if src else None

    @property
    def origin(self) -> str | None:
        """The file the field book was read from (a CSV or XLSX too): its scans are named
        relative to it. Copies written before this was kept fall back to ``source``."""
        src = self.info.get("source")
        return str(src) if isinstance(src, str) and src else self.source

    @property
    def time(self) -> float:
        t = self.info.get("time")
        if isinstance(t, (int, float)) and not isinstance(t, bool):
            return float(t)
        try:
            return self.path.stat().st_mtime
        except OSError:
            return 0.0

    def read_text(self) -> str:
        return self.path.read_text(encoding="utf-8")

    def release(self) -> None:
        _unlock(self.lock_fd)
        self.lock_fd = None

    def delete(self) -> None:
        """Remove the copy and its files (only ever called with its lock held)."""
        _remove(self.path, self.info_path, self.lock_path)
        self.release()


def _read_info(path: Path) -> dict:
    try:
        info = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError, RecursionError):
        return {}
    return info if isinstance(info, dict) else {}


class Recovery:
    """The recovery copy of one window (one Document) in ``folder``."""

    def __init__(self, folder: Path):
        self.folder = Path(folder)
        n = next(_serial)
        name = f"{PREFIX}-{os.getpid()}" + (f"-{n}" if n > 1 else "")
        self.own = Copy(self.folder / f"{name}{SUFFIX}")

    @property
    def path(self) -> Path:
        return self.own.path

    def write(self, project_text: str, info: dict) -> None:
        """Write this window's copy (all or nothing), holding its lock from the first write."""
        try:  # a full disk fails here first: the error names the file, not only its errno
            self.folder.mkdir(parents=True, exist_ok=True)
            if self.own.lock_fd is None:
                fd = _lock(self.own.lock_path)
                if fd is None:  # cannot happen for our own name unless the folder is shared
                    raise atomic.WriteError(self.own.lock_path, "locked by another process")
                try:
                    os.ftruncate(fd, 0)
                    os.write(fd, f"{os.getpid()}\n".encode())
                except OSError:
                    _unlock(fd)
                    raise
                self.own.lock_fd = fd
        except OSError as exc:
            raise atomic.WriteError(self.own.lock_path, atomic.describe(exc)) from None
        atomic.write_text(self.own.path, project_text)
        atomic.write_text(self.own.info_path, json.dumps(info))

    def discard(self) -> None:
        """This window's copy is no longer needed (saved, or a clean close)."""
        self.own.delete()

    def orphans(self) -> list[Copy]:
        """Copies whose process is gone, newest first, each with its lock now held by us
        (``Copy.release`` or ``Copy.delete`` it). A live window's copy is never listed."""
        try:
            candidates = sorted(self.folder.glob(f"{PREFIX}*{SUFFIX}"))
        except OSError:
            return []
        found = []
        for path in candidates:
            if path == self.own.path or not path.is_file():
                continue
            copy = Copy(path)
            try:
                copy.lock_fd = _lock(copy.lock_path)
            except OSError:
                continue  # a folder we cannot lock in: leave it alone
            if copy.lock_fd is None:
                continue  # its window is alive
            copy.info = _read_info(copy.info_path)
            found.append(copy)
        found.sort(key=lambda c: c.time, reverse=True)
        return found
