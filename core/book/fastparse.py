"""A whole column of typed cells at once: the values ``parse_cell`` would give, much faster.

A 100 000-point book spent 15 s in ``parse_cell``, cell by cell (normalising, five regular
expressions, exceptions). Nearly every cell of a real book is a plain number (``-56.8300``) or
DMS in the one form the program itself writes (``330°51'29.5"``); those are read here with one
regular expression each and the same arithmetic as ``core.base.angles``, so the value is the same to
the bit. Every other cell — odd spacing, gon, a typo — goes through ``parse_cell`` itself, so
its value and its message are exactly the ones a single cell gets.
"""

from __future__ import annotations

import re
from typing import TYPE_CHECKING, Any

from core.base.angles import GON
from core.base.errors import has_unprintable
from core.base.limits import MAX_NAME
from core.base.numbers import PLAIN_NUMBER
from core.base.vocab import AngleUnit, Vertical
from core.book.csv_cells import name_from_csv

if TYPE_CHECKING:
    from core.book.fieldbook import Settings

_PLAIN = PLAIN_NUMBER
_DMS = re.compile(r"(-?)(\d+)°(\d+)['′](\d+(?:\.\d*)?)[\"″]", re.ASCII)
_INF = float("inf")


def _angle(t: object) -> float | None:
    """Degrees of a plain number or canonical DMS, as ``parse_angle`` gives them; else None."""
    if type(t) is not str:
        return None
    if "°" not in t:
        if _PLAIN.fullmatch(t):
            v = float(t)
            return v if -_INF < v < _INF else None
        return None
    m = _DMS.fullmatch(t)
    if m is None:
        return None
    sign, d, mnt, s = m.groups()
    minutes, seconds = float(mnt), float(s)
    if minutes >= 60 or seconds >= 60:
        return None  # parse_cell says which
    value = float(d) + minutes / 60.0 + seconds / 3600.0
    return -value if sign == "-" else value


def _number(t: object) -> float | None:
    if type(t) is not str or not _PLAIN.fullmatch(t):
        return None
    v = float(t)
    return v if -_INF < v < _INF else None


def _name(t: object) -> str | None:
    if type(t) is not str:
        return None
    name = name_from_csv(t.strip())
    return name if name and len(name) <= MAX_NAME and not has_unprintable(name) else None


def _use(t: object) -> bool | None:
    return t if type(t) is bool else None


def parse_column(column: str, texts: list, settings: Settings
                 ) -> tuple[list, dict[int, Exception]]:
    """(values, errors): ``values[i]`` is what ``parse_cell(column, texts[i], settings)``
    returns (None where it raises), ``errors[i]`` the exception it raises."""
    from core.book.cells import parse_cell

    angles = column in ("lam", "beta")
    quick = _angle if angles else \
        {"x": _number, "z": _number, "point": _name, "use": _use}.get(column)
    values: list[Any] = [quick(t) for t in texts] if quick is not None else [None] * len(texts)
    if angles and settings.angle_unit == AngleUnit.GON:  # a bare number is gon; DMS is not
        values = [None if v is None or not _PLAIN.fullmatch(t) else v * GON
                  for v, t in zip(values, texts, strict=True)]
    if column == "beta":  # quick is _angle here: every value is a float or None
        if settings.vertical == Vertical.ZENITH:
            values = [90.0 - v if v is not None and 0.0 < v < 180.0 else None for v in values]
        else:
            values = [v if v is not None and -90.0 < v < 90.0 else None for v in values]
    errors: dict[int, Exception] = {}
    for i, v in enumerate(values):
        if v is None:  # the long way: parse_cell's own value or its own message
            try:
                values[i] = parse_cell(column, texts[i], settings)
            except ValueError as exc:  # AngleError is a ValueError
                errors[i] = exc
    return values, errors
