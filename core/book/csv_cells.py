"""A point name as read (``point_name``), and in a CSV that a spreadsheet must not take for a
formula.

Excel, LibreOffice and Google Sheets run a cell that starts with = + - @ (and some strip a tab
or CR first) as a formula: a point named ``=cmd|' /C calc'!A0`` opened from a catalogue would
run it. Every CSV this program writes gives such a name Excel's quote prefix, ``'=cmd…``, as
the XLSX writer does with its cell flag; a reader drops the prefix again, so a name goes
through a CSV unchanged. A name that itself starts with quotes before such a character gets
one quote more, so the mapping loses nothing.
"""

from __future__ import annotations

from core.base.errors import CellError, has_surrogate, has_unprintable, quote
from core.base.limits import MAX_NAME
from core.base.messages import msg

FORMULA_START = ("=", "+", "-", "@", "\t", "\r")


def _formula_like(text: str) -> bool:
    return text.lstrip("'").startswith(FORMULA_START)


def csv_name(name: str) -> str:
    """``name`` as a CSV cell: quote-prefixed where a spreadsheet would see a formula."""
    return "'" + name if _formula_like(name) else name


def name_from_csv(text: str) -> str:
    """The name a cell written by ``csv_name`` stands for."""
    return text[1:] if text.startswith("'") and _formula_like(text[1:]) else text


def point_name(text: object) -> str:
    """The name a typed ``point`` cell gives; ``CellError`` saying why it is none."""
    name = "" if text is None else name_from_csv(str(text).strip())
    if not name:
        raise CellError(msg("cell.no_name"))
    if len(name) > MAX_NAME:  # quoted by its start: the message stays a line
        raise CellError(msg("cell.name_long", text=quote(name[:24] + "…"), n=len(name),
                            limit=MAX_NAME))
    if has_surrogate(name):  # half a character: no file or terminal can be given it
        raise CellError(msg("cell.surrogate", text=quote(name)))
    if has_unprintable(name):  # it would break a message, a CSV row or a terminal
        raise CellError(msg("cell.control", text=quote(name)))
    return name
