"""The document the window edits: a field book, where it lives, whether it is saved.

Pure Python (no Qt), so the undo commands and the recovery logic can be tested without a window.
The document says what changed through its events (``Document.events``, napari style): each
view subscribes to what it shows, and nothing has to know every view to keep them in step.
"""

from __future__ import annotations

import math
import os
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from app.events import EmitterGroup
from core.base.vocab import PROJECT_SUFFIX  # the window imports it from here too
from core.book.fieldbook import BOOK_COLUMNS, STATIONS, FieldBook, empty_table
from core.book.rows import BookRows

if TYPE_CHECKING:
    from app.recovery import Recovery
    from core.solve.solver import Solution

#: The one place for defaults of what the window remembers (QSettings keys).
DEFAULTS = {
    "angle_unit": "dms",
    "language": "en",
    "last_folder": "",
    "recent_files": [],
    "recent_max": 8,
    "autosave_seconds": 30,
    "debounce_ms": 150,
}



# -- undo commands: small objects that change a FieldBook and change it back -----------------


@dataclass
class SetCells:
    """Typed cells of one station: ``changes`` are (row, column, old, new)."""

    station: str
    changes: Sequence[tuple[int, str, object, object]]  # read only: a list or a tuple

    def do(self, fb: FieldBook) -> None:
        self._put(fb, 3)

    def undo(self, fb: FieldBook) -> None:
        self._put(fb, 2)

    def _put(self, fb, which):
        rows = fb.stations[self.station]
        for change in self.changes:
            rows.set(change[0], change[1], change[which])


@dataclass
class InsertRows:
    """Blank rows (or given ones) inserted before ``row``."""

    station: str
    row: int
    count: int
    rows: BookRows | None = None

    def do(self, fb: FieldBook) -> None:
        new = self.rows.copy() if self.rows is not None else empty_table(self.count)
        fb.stations[self.station].insert(self.row, new)

    def undo(self, fb: FieldBook) -> None:
        fb.stations[self.station].remove(self.row, self.count)


@dataclass
class RemoveRows:
    """``count`` rows from ``row``; keeps them to put them back."""

    station: str
    row: int
    count: int
    removed: BookRows | None = None

    def do(self, fb: FieldBook) -> None:
        self.removed = fb.stations[self.station].remove(self.row, self.count)

    def undo(self, fb: FieldBook) -> None:
        InsertRows(self.station, self.row, self.count, self.removed).do(fb)


@dataclass
class SetProject:
    """One project value: ``key`` is 'settings.<name>', 'focal.<station>', 'meta.<name>' or
    'objects.<station key>'."""

    key: str
    old: object
    new: object

    def do(self, fb: FieldBook) -> None:
        set_project_value(fb, self.key, self.new)

    def undo(self, fb: FieldBook) -> None:
        set_project_value(fb, self.key, self.old)


def project_value(fb: FieldBook, key: str):
    kind, name = key.split(".", 1)
    if kind == "settings":
        return getattr(fb.settings, name)
    if kind == "focal":
        return fb.focal.get(name, math.nan)
    if kind == "objects":  # stations as typed (§10)
        return fb.objects.keys.get(name, "")
    return fb.meta.get(name, "")


def set_project_value(fb: FieldBook, key: str, value) -> None:
    kind, name = key.split(".", 1)
    if kind == "settings":
        setattr(fb.settings, name, value)
    elif kind == "focal":
        fb.focal[name] = value
    elif kind == "objects":
        if str(value).strip():
            fb.objects.keys[name] = str(value)
        else:
            fb.objects.keys.pop(name, None)  # an emptied field is no key, not an empty one
    else:
        fb.meta[name] = value


# -- the document -------------------------------------------------------------------------


def _missing(v: object) -> bool:
    return v is None or (isinstance(v, float) and v != v)


def normalised(fb: FieldBook) -> FieldBook:
    """Both stations present, with every column, so the window always has two tables."""
    fb = fb.copy()
    for st in STATIONS:
        table = fb.stations.get(st)
        if table is None:
            table = empty_table(0)
        out = dict[str, list]()
        for c in BOOK_COLUMNS:
            if c == "use":  # as DataFrame.astype(bool) had it: any value is True or False
                out[c] = [bool(v) for v in table.cells(c)]
            else:  # a missing cell (None, NaN) is an empty one
                out[c] = ["" if _missing(v) else v for v in table.cells(c)]
        fb.stations[st] = BookRows(out)
    known = [f for f in fb.focal.values() if isinstance(f, (int, float))]
    for st in STATIONS:
        if st not in fb.focal and known:
            fb.focal[st] = known[0]  # an empty second table must not become a problem
    return fb


def example_fieldbook() -> FieldBook:
    """The bundled example project, or an empty book where the installation lacks it."""
    try:
        from importlib.resources import files

        from core.run import io

        sample = files("resources.samples") / f"example{PROJECT_SUFFIX}"
        if sample.is_file():
            return io.project_from_json(sample.read_text(encoding="utf-8"), str(sample))
    except (ImportError, AttributeError, OSError):
        pass
    return normalised(FieldBook())


def default_recovery_dir() -> Path:
    return Path(os.environ.get("PHOTOTHEO_RECOVERY_DIR", Path.home() / ".local/share/PhotoTheo"))


#: What a document tells its views (``Document.events``), each with its keywords:
#: ``book`` (station, rows: the rows changed, None for all, columns: those changed, None for
#: all) after cells or rows of a station's book changed; ``book_changing`` (station, row,
#: count, inserting) just before rows go in or out (a Qt model must say so first);
#: ``coordinates`` (command), ``project`` (key), ``plates`` (command) after those changed;
#: ``edited`` (command) after any edit done or undone; ``replaced`` after a new field book
#: (New, Open, a recovery); ``solution`` (solution, seconds); ``path`` (path); ``dirty``
#: (modified).
EVENTS = ("book", "book_changing", "coordinates", "project", "plates", "edited", "replaced",
          "solution", "path", "dirty")


class Document:
    """A field book being edited, which says what changes in it through ``events`` (EVENTS):
    the views subscribe instead of being refreshed one by one. ``recovery_dir`` is injectable
    so tests never touch $HOME."""

    def __init__(self, fieldbook: FieldBook | None = None, path: str | None = None,
                 modified: bool = False, recovery_dir: Path | str | None = None,
                 source: str | None = None) -> None:
        self.events = EmitterGroup(self, *EVENTS)
        self.fieldbook = normalised(fieldbook if fieldbook is not None else FieldBook())
        self._path, self._modified = path, modified
        self.recovery_dir = Path(recovery_dir if recovery_dir is not None
                                 else default_recovery_dir())
        #: the file the field book came from, a CSV or XLSX too: its scans are named relative
        #: to it
        self.source = source
        #: the last solution of the book and the seconds it took (None before the first)
        self.solution: Solution | None = None
        self.solve_seconds = 0.0

    @property
    def path(self) -> str | None:
        return self._path

    @path.setter
    def path(self, path: str | None) -> None:
        if path != self._path:
            self._path = path
            self.events.path(path=path)

    @property
    def modified(self) -> bool:
        return self._modified

    @modified.setter
    def modified(self, modified: bool) -> None:
        if modified != self._modified:
            self._modified = modified
            self.events.dirty(modified=modified)

    @property
    def title(self) -> str:
        return Path(self.path).name if self.path else self.fieldbook.meta.get("name") or "untitled"

    def replace(self, fb: FieldBook, path: str | None, source: str | None = None,
                ready: bool = False) -> None:
        """``ready``: ``fb`` is ``normalised`` already (done off the GUI thread)."""
        self.fieldbook = fb if ready else normalised(fb)
        self.path = path
        self.source = source or path
        self.modified = False
        self.events.replaced()

    def show_afresh(self) -> None:
        """Every view shows the book anew, as after Open (a window just built on it)."""
        self.events.replaced()

    def apply(self, command, undo: bool = False) -> None:
        """Do (or undo) ``command`` and tell the views what it changed."""
        rows = isinstance(command, (InsertRows, RemoveRows))
        if rows:
            self.events.book_changing(station=command.station, row=command.row,
                                      count=command.count,
                                      inserting=isinstance(command, InsertRows) != undo)
        (command.undo if undo else command.do)(self.fieldbook)
        self.modified = True
        if rows:
            self.events.book(station=command.station, rows=None, columns=None)
        elif isinstance(command, SetCells):
            self.events.book(station=command.station,
                             rows=tuple(sorted({c[0] for c in command.changes})),
                             columns=tuple(sorted({c[1] for c in command.changes})))
        elif isinstance(command, SetProject):
            self.events.project(key=command.key)
        else:  # the coordinates' commands say so; the others change a plate (its marks)
            getattr(self.events, getattr(command, "changes", "plates"))(command=command)
        self.events.edited(command=command)

    def set_solution(self, solution: Solution, seconds: float) -> None:
        self.solution, self.solve_seconds = solution, seconds
        self.events.solution(solution=solution, seconds=seconds)

    # -- files: the text is made here, the atomic write is the caller's (QSaveFile) ------------

    def project_text(self) -> str:
        from core.run import io

        return io.project_to_json(self.fieldbook)

    def saved(self, path: str) -> None:
        self.path = self.source = path
        self.modified = False
        self.discard_recovery()

    # -- recovery after a crash: this window's own copy (``app.recovery``) ------------------

    @property
    def recovery(self) -> Recovery:
        own: Recovery | None = getattr(self, "_recovery", None)
        if own is None or own.folder != self.recovery_dir:
            from app.recovery import Recovery

            own = self._recovery = Recovery(self.recovery_dir)
        return own

    @property
    def recovery_path(self) -> Path:
        return self.recovery.path

    def recovery_payload(self) -> tuple[str, dict]:
        """(project text, info) of this window's recovery copy."""
        info = {"path": self.path, "source": self.source, "time": time.time(),
                "pid": os.getpid()}
        return self.project_text(), info

    def write_recovery(self) -> None:
        self.recovery.write(*self.recovery_payload())

    def orphaned_recovery(self) -> list:
        """Copies left by windows whose process is gone, newest first, locked for us; a copy
        older than the saved file it belongs to is stale and removed."""
        found = []
        for copy in self.recovery.orphans():
            src = copy.source
            try:
                newer = not (src and os.path.exists(src)) or \
                    copy.path.stat().st_mtime > os.path.getmtime(src)
            except OSError:
                newer = False
            if newer:
                found.append(copy)
            else:
                copy.delete()
        return found

    def recovery_available(self) -> bool:
        copies = self.orphaned_recovery()
        for c in copies:
            c.release()
        return bool(copies)

    def restore_recovery(self, copy) -> None:
        from core.run import io

        fb = io.project_from_json(copy.read_text(), str(copy.path))
        self.fieldbook = normalised(fb)
        self.path = copy.source
        self.source = copy.origin  # a book read from a CSV finds its scans beside it again
        self.modified = True
        self.events.replaced()

    def discard_recovery(self) -> None:
        """Only this window's own copy: another window's is never touched."""
        self.recovery.discard()
