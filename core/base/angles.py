"""Angles as surveyors type them: decimal degrees, DMS, gon; zenith distance.

Everything inside the program is decimal degrees (elevation for vertical angles); these functions
are the only place where text becomes an angle and back.
"""

from __future__ import annotations

import math
import re
from typing import TypeVar

import numpy as np

from core.base.errors import AngleError, quote
from core.base.messages import msg
from core.base.numbers import UNSIGNED
from core.base.vocab import UNITS, AngleUnit, plain

_Angle = TypeVar("_Angle", float, np.ndarray)  # a scalar or an array (n,) of degrees

GON = 0.9  # degrees per gon

_NUM = UNSIGNED
_PLAIN = re.compile(rf"^([+-]?)({_NUM})(?:[eE]([+-]?\d+))?$", re.ASCII)
_GON = re.compile(rf"^([+-]?)({_NUM})\s*(?:g|gon|ᵍ|град)$", re.IGNORECASE | re.ASCII)
# 123°45'06.7"   123°45′06,7″   123°45'   123°   (prime/double-prime variants and '' for ")
_SYMBOLS = re.compile(
    rf"^([+-]?)\s*({_NUM})\s*[°º˚]\s*"
    rf"(?:({_NUM})\s*['′’´]\s*)?"
    rf"(?:({_NUM})\s*(?:[\"″”]|''|′′)?\s*)?$",  # the ″ after the seconds may be left off
    re.ASCII,
)
# 123 45 06.7   123-45-06.7   123:45:06.7   123 45
_SEPARATED = re.compile(rf"^([+-]?)(\d+)([ \-:])(\d+(?:\.\d*)?)(?:\3({_NUM}))?$", re.ASCII)


def _normalise(text: str) -> str:
    t = text.strip().replace("\u2212", "-").replace("\u2013", "-").replace("\xa0", " ")
    t = re.sub(r"\s+", " ", t)
    t = re.sub(r"^([+-]) ", r"\1", t)
    # A decimal comma: Russian field books write 12,5.
    return t.replace(",", ".")


def _dms_value(text: str, sign: str, d: str, m: str | None, s: str | None) -> float:
    parts = [d, m, s]
    present = [p for p in parts if p is not None]
    if any("." in p for p in present[:-1]):
        raise AngleError(msg("angle.decimals_last", text=quote(text)))
    deg = float(d)
    minutes = float(m) if m is not None else 0.0
    seconds = float(s) if s is not None else 0.0
    if minutes >= 60:
        raise AngleError(msg("angle.minutes", text=quote(text)))
    if seconds >= 60:
        raise AngleError(msg("angle.seconds", text=quote(text)))
    value = deg + minutes / 60.0 + seconds / 3600.0
    return -value if sign == "-" else value


def parse_angle(text: object, unit: str = "deg") -> float:
    """Return the angle in decimal degrees.

    ``unit`` says how a bare number is read: ``"deg"`` and ``"dms"`` as decimal degrees, ``"gon"``
    as gon. DMS text (with ° ′ ″ or separated by spaces, dashes or colons) and a number with a
    ``g``/``gon`` suffix are unambiguous and accepted in every unit. Raises ``AngleError`` quoting
    the text for empty, junk, non-finite values and minutes or seconds of 60 or more.
    """
    if unit not in UNITS:
        raise ValueError(msg("angle.unit", units=plain(UNITS), unit=unit))
    if isinstance(text, bool):
        raise AngleError(msg("angle.not_angle", text=quote(text)))
    if isinstance(text, (int, float)):
        value = float(text)
        if not math.isfinite(value):
            raise AngleError(msg("angle.not_finite", text=quote(text)))
        return value * GON if unit == AngleUnit.GON else value
    if not isinstance(text, str):
        raise AngleError(msg("angle.not_angle", text=quote(text)))
    t = _normalise(text)
    if not t:
        raise AngleError(msg("angle.empty"))
    if m := _PLAIN.match(t):
        sign, num, exp = m.groups()
        value = float(f"{num}e{exp}" if exp else num)
        if not math.isfinite(value):
            raise AngleError(msg("angle.not_finite", text=quote(text)))
        value = -value if sign == "-" else value
        return value * GON if unit == AngleUnit.GON else value
    if m := _GON.match(t):
        sign, num = m.groups()
        return (-1 if sign == "-" else 1) * float(num) * GON
    if m := _SYMBOLS.match(t):
        return _dms_value(text, *m.groups())
    if m := _SEPARATED.match(t):
        sign, d, _sep, mnt, s = m.groups()
        return _dms_value(text, sign, d, mnt, s)
    raise AngleError(msg("angle.not_angle_hint", text=quote(text)))


def zenith_to_elevation(zenith_deg: float) -> float:
    """Vertical angle β from a zenith distance Z: β = 90° − Z."""
    return 90.0 - zenith_deg


def to_dms(deg: float, decimals: int = 1) -> tuple[int, int, int, float]:
    """(sign, degrees, minutes, seconds) with the seconds rounded so that 59.96″ carries over."""
    sign = -1 if deg < 0 else 1
    total = round(abs(deg) * 3600.0, decimals)
    d = int(total // 3600)
    rest = total - d * 3600
    m = int(rest // 60)
    s = round(rest - m * 60, decimals)
    if s >= 60:  # float noise after the subtraction
        s -= 60
        m += 1
    if m >= 60:
        m -= 60
        d += 1
    if d == 360 and m == 0 and s == 0:  # 359°59′59.99″ rounds to the same direction as 0°
        d = 0
    return sign, d, m, s


def format_dms(deg: float, decimals: int = 1, ascii: bool = False) -> str:
    """123°45′06.7″ (or 123°45'06.7" with ``ascii``), zero-padded minutes and seconds."""
    if not math.isfinite(deg):
        return "—"
    sign, d, m, s = to_dms(deg, decimals)
    width = 2 + (decimals + 1 if decimals > 0 else 0)
    sec = f"{s:0{width}.{decimals}f}"
    prime, dprime = ("'", '"') if ascii else ("′", "″")
    neg = "-" if sign < 0 and (d or m or s) else ""
    return f"{neg}{d}°{m:02d}{prime}{sec}{dprime}"


def format_angle(deg: float, unit: str = "dms", decimals: int | None = None) -> str:
    """An angle for display in the chosen unit."""
    if not math.isfinite(deg):
        return "—"
    if unit == AngleUnit.DMS:
        return format_dms(deg, 1 if decimals is None else decimals)
    if unit == AngleUnit.GON:
        d = 5 if decimals is None else decimals
        return f"{_no_full_circle(deg / GON, 400.0, d):.{d}f} gon"
    if unit == AngleUnit.DEG:
        d = 6 if decimals is None else decimals
        return f"{_no_full_circle(deg, 360.0, d):.{d}f}°"
    raise ValueError(msg("angle.unit", units=plain(UNITS), unit=unit))


def _no_full_circle(value: float, circle: float, decimals: int) -> float:
    """A value that would be shown as the full circle is shown as zero: the same direction."""
    return 0.0 if round(abs(value), decimals) == circle else value


def wrap360(deg: _Angle) -> _Angle:
    """Direction angle in [0°, 360°) (a tiny negative angle would give exactly 360.0)."""
    r = deg % 360.0
    return r * (r < 360.0)  # float * bool is a float, so one expression serves both


def wrap180(deg: _Angle) -> _Angle:
    """Signed angle in (−180°, 180°]."""
    r = 180.0 - (180.0 - deg) % 360.0
    return r
