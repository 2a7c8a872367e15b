"""The angle unit of a field book: a unit of display and entry, not a new meaning for numbers
already typed (Qt-free, for the window's unit switch)."""

from __future__ import annotations

import math

from app.model import SetCells
from core.base.angles import GON
from core.base.numbers import is_plain, typed
from core.base.vocab import AngleUnit
from core.book.fieldbook import FieldBook


def _bare_number(value) -> bool:
    if isinstance(value, bool):
        return False
    if isinstance(value, (int, float)):
        return math.isfinite(value)
    return isinstance(value, str) and is_plain(typed(value))


def _number_text(value: float) -> str:
    text = f"{round(value, 10):.10f}".rstrip("0").rstrip(".")
    return "0" if text in ("", "-0") else text


def angle_unit_changes(fb: FieldBook, old: str, new: str) -> list[SetCells]:
    """The cells to rewrite so that switching the angle unit from ``old`` to ``new`` keeps what
    every typed angle means: a bare number is read in the unit (degrees for deg and dms, gon for
    gon), so between gon and the others each bare number is converted (12.6 gon ↔ 11.34). DMS
    text and numbers with a ``g`` suffix say their unit and stay as typed; so do invalid cells."""
    from core.base.angles import parse_angle

    if (old == AngleUnit.GON) == (new == AngleUnit.GON):
        return []  # deg and dms read a bare number alike
    commands = []
    for st, table in fb.stations.items():
        changes = []
        for col in ("lam", "beta"):
            if col not in table:
                continue
            for row, value in enumerate(table.cells(col)):
                if not _bare_number(value):
                    continue
                try:
                    degrees = parse_angle(value, old)
                except ValueError:
                    continue
                shown = degrees / GON if new == AngleUnit.GON else degrees
                changes.append((row, col, value, _number_text(shown)))
        if changes:
            commands.append(SetCells(st, changes))
    return commands


