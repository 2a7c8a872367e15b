"""Known errors: each names what is wrong so a person can fix it."""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass

from core.base.messages import Msg, message_of, msg, render
from core.base.vocab import COLUMN_NAMES

# Control characters (C0, DEL, C1: a terminal takes ESC [ … and CSI for commands), line and
# paragraph separators, the bidirectional overrides that make text read backwards, and lone
# surrogates (valid JSON as "\ud800", but no UTF-8 encoder writes them: every output fails).
_UNPRINTABLE = re.compile("[\x00-\x1f\x7f-\x9f\u2028\u2029\u202a-\u202e\u2066-\u2069"
                          "\ud800-\udfff]")
_SURROGATE = re.compile("[\ud800-\udfff]")


def _escape(m: re.Match) -> str:
    c = ord(m.group())
    return f"\\x{c:02x}" if c < 0x100 else f"\\u{c:04x}"


def printable(text: object) -> str:
    """``text`` with every control character and line break shown as an escape (\\x1b,
    \\u2028): a message stays one line and never sends a terminal an escape sequence."""
    return _UNPRINTABLE.sub(_escape, str(text))


def has_unprintable(text: str) -> bool:
    return _UNPRINTABLE.search(text) is not None


def has_surrogate(text: str) -> bool:
    return _SURROGATE.search(text) is not None


def elide(text: str, limit: int = 40) -> str:
    """``text`` cut to ``limit`` characters with "…" where it was longer (a name in a message,
    a label on a plot: the full name is in the tables)."""
    return text if len(text) <= limit else text[:limit - 1] + "…"


def quote(text: object) -> str:
    """Typed text in a message, as typed: “330°51'60"” (repr would escape the quote marks);
    control characters and line breaks escaped."""
    return f"“{printable(text)}”"


class PhotoTheoError(Exception):
    """Base of all errors the program expects and explains."""

    #: what reading the book ignored (an unknown key or column): the likely cause, said
    #: beside the error on its one line by the command line
    notes: Sequence[object] = ()


class AngleError(PhotoTheoError, ValueError):
    """A text that is not an angle; the message quotes the text."""


class CellError(PhotoTheoError, ValueError):
    """A typed cell that is not a value of its column; the message quotes the text."""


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
        return self.render("en")

    def render(self, lang: str = "en") -> str:
        """Where the problem is and what, in ``lang`` (English: the command line's words)."""
        where: list[Msg] = []
        if self.line:  # as the file shows it: its line and its own column name
            col = COLUMN_NAMES.get(self.column, self.column)
            col = col if col in ("point", "") or not self.station \
                or col.startswith(("focal", "settings")) else f"{col}_{self.station}"
            where = [msg("problem.line", line=self.line)] \
                + ([msg("problem.point", point=elide(self.point))] if self.point else []) \
                + [msg("problem.column", column=col)]
        else:
            if self.station:
                where.append(msg("problem.station", station=self.station))
            if self.row >= 0:
                where.append(msg("problem.row", row=self.row + 1))
            if self.point:
                where.append(msg("problem.point", point=elide(self.point)))
            if self.column:
                where.append(msg("problem.column", column=self.column))
        return render(msg("problem.at", where=", ".join(render(w, lang) for w in where),
                          message=self.message), lang)


class FieldBookError(PhotoTheoError):
    """A field book that cannot be used; ``problems`` lists every invalid cell at once."""

    def __init__(self, message: str, problems: list[Problem] | None = None,
                 source: str = "") -> None:
        self.problems = list(problems or [])
        self.source = source
        super().__init__(message)

    def one_line(self, lang: str = "en") -> str:
        """The error on one line in ``lang``: the file, the first problem and how many more."""
        if self.problems:
            text = self.problems[0].render(lang)
            if len(self.problems) > 1:
                text = render(msg("problem.more", text=text, n=len(self.problems) - 1), lang)
        else:
            text = render(message_of(self), lang)
        if self.source:
            text = render(msg("problem.source", source=printable(self.source), text=text), lang)
        return printable(text)
