"""A name in a CSV that a spreadsheet must not take for a formula.

Excel, LibreOffice and Google Sheets run a cell that starts with = + - @ (and some strip a tab
or CR first) as a formula: a point named ``=cmd|' /C calc'!A0`` opened from a catalogue would
run it. Every CSV this program writes gives such a name Excel's quote prefix, ``'=cmd…``, as
the XLSX writer does with its cell flag; a reader drops the prefix again, so a name goes
through a CSV unchanged. A name that itself starts with quotes before such a character gets
one quote more, so the mapping loses nothing.
"""

from __future__ import annotations

FORMULA_START = ("=", "+", "-", "@", "\t", "\r")


def _formula_like(text: str) -> bool:
    return text.lstrip("'").startswith(FORMULA_START)


def csv_name(name: str) -> str:
    """``name`` as a CSV cell: quote-prefixed where a spreadsheet would see a formula."""
    return "'" + name if _formula_like(name) else name


def name_from_csv(text: str) -> str:
    """The name a cell written by ``csv_name`` stands for."""
    return text[1:] if text.startswith("'") and _formula_like(text[1:]) else text
