"""A cell of the field book as typed, read: a point name, an angle, a length, a yes/no.

Each parser takes whatever a file or the window held (text, a number, a bool, None) and gives
the value, or raises ``CellError`` (an ``AngleError`` for an angle) with a message quoting the
text. The book's readers, the fast column parser and the window's editors all read a cell here.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from core.base.angles import parse_angle, zenith_to_elevation
from core.base.errors import CellError, quote
from core.base.messages import msg
from core.base.numbers import is_plain, typed
from core.base.vocab import Vertical
from core.book.csv_cells import point_name

if TYPE_CHECKING:
    from core.book.fieldbook import Settings

_TRUE = {"", "1", "true", "yes", "y", "+", "x", "да", "д", "used", "use"}
_FALSE = {"0", "false", "no", "n", "-", "нет", "н", "off", "unused"}


def parse_number(text: object) -> float:
    """A length as typed: decimal point or comma; raises ValueError quoting the text."""
    if isinstance(text, bool):
        raise CellError(msg("cell.not_number", text=quote(text)))
    if isinstance(text, (int, float)):
        value = float(text)
    else:
        t = typed(text).replace(" ", "")  # a thousands space: 12 345.6
        if not t:
            raise CellError(msg("cell.blank_number"))
        if not is_plain(t):
            raise CellError(msg("cell.not_number", text=quote(text)))
        value = float(t)
    if not math.isfinite(value):
        raise CellError(msg("cell.not_finite", text=quote(text)))
    return value


def parse_use(text: object) -> bool:
    if isinstance(text, (bool, np.bool_)):
        return bool(text)
    if isinstance(text, (int, float)) and not (isinstance(text, float) and math.isnan(text)):
        return bool(text)
    t = "" if text is None or (isinstance(text, float) and math.isnan(text)) else str(text)
    t = t.strip().lower()
    if t in _TRUE:
        return True
    if t in _FALSE:
        return False
    raise CellError(msg("cell.not_yes_no", text=quote(text)))


def parse_cell(column: str, text: object, settings: Settings) -> float | str | bool:
    """The value of one typed cell; raises ValueError/AngleError with a message for the person."""
    if column == "point":
        return point_name(text)
    if column == "lam":
        return parse_angle(text, settings.angle_unit)
    if column == "beta":
        value = parse_angle(text, settings.angle_unit)
        if settings.vertical == Vertical.ZENITH:
            if not 0.0 < value < 180.0:
                raise CellError(msg("cell.zenith", text=quote(text)))
            return zenith_to_elevation(value)
        if not -90.0 < value < 90.0:
            raise CellError(msg("cell.vertical", text=quote(text)))
        return value
    if column in ("x", "z", "u", "v"):
        return parse_number(text)
    if column == "use":
        return parse_use(text)
    raise KeyError(column)
