"""Known errors: each names what is wrong so a person can fix it."""

from __future__ import annotations

import re
from dataclasses import dataclass

from .vocab import COLUMN_NAMES

# Control characters (C0, DEL, C1: a terminal takes ESC [ … and CSI for commands), line and
# paragraph separators, and the bidirectional overrides that make text read backwards.
_UNPRINTABLE = re.compile("[\x00-\x1f\x7f-\x9f\u2028\u2029\u202a-\u202e\u2066-\u2069]")


def _escape(m: re.Match) -> str:
    c = ord(m.group())
    return f"\\x{c:02x}" if c < 0x100 else f"\\u{c:04x}"


def printable(text: object) -> str:
    """``text`` with every control character and line break shown as an escape (\\x1b,
    \\u2028): a message stays one line and never sends a terminal an escape sequence."""
    return _UNPRINTABLE.sub(_escape, str(text))


def has_unprintable(text: str) -> bool:
    return _UNPRINTABLE.search(text) is not None


def quote(text: object) -> str:
    """Typed text in a message, as typed: “330°51'60"” (repr would escape the quote marks);
    control characters and line breaks escaped."""
    return f"“{printable(text)}”"


class PhotoTheoError(Exception):
    """Base of all errors the program expects and explains."""


class AngleError(PhotoTheoError, ValueError):
    """A text that is not an angle; the message quotes the text."""


@dataclass(frozen=True)
class Problem:
    """One invalid cell or row of a field book."""

    station: str  # "L" or "R" ("" for the whole book)
    row: int  # 0-based row in that station's table (-1: not a row)
    point: str
    column: str
    text: str
    message: str
    line: int = 0  # 1-based line (CSV) or row (XLSX) of the file it was read from; 0: none

    def __str__(self) -> str:
        if self.line:  # as the file shows it: its line and its own column name
            col = COLUMN_NAMES.get(self.column, self.column)
            col = col if col in ("point", "") or not self.station \
                or col.startswith(("focal", "settings")) else f"{col}_{self.station}"
            where = [f"line {self.line}"] + ([f"point {self.point!r}"] if self.point else [])
            return f"{', '.join(where + [f'column {col!r}'])}: {self.message}"
        where = []
        if self.station:
            where.append(f"station {self.station}")
        if self.row >= 0:
            where.append(f"row {self.row + 1}")
        if self.point:
            where.append(f"point {self.point!r}")
        if self.column:
            where.append(f"column {self.column!r}")
        return f"{', '.join(where)}: {self.message}"


class FieldBookError(PhotoTheoError):
    """A field book that cannot be used; ``problems`` lists every invalid cell at once."""

    def __init__(self, message: str, problems: list[Problem] | None = None,
                 source: str = "") -> None:
        self.problems = list(problems or [])
        self.source = source
        super().__init__(message)

    def one_line(self) -> str:
        head = f"{printable(self.source)}: " if self.source else ""
        if self.problems:
            more = f" (and {len(self.problems) - 1} more)" if len(self.problems) > 1 else ""
            return printable(f"{head}{self.problems[0]}{more}")
        return printable(f"{head}{self}")
