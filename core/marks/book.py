"""The field book's side of finding marks: the hints it gives and the U V written back (§12).

``fiducial_mark_S: cross|dot|ring|corner`` and ``fiducial_size_S: MM`` (the mark's full size)
are optional header lines of a CSV book. Writing back touches nothing but the ``fiducial_S``
lines of the marks found, which get (or replace) their U V; every other byte stays as typed.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence

from ..interior import Fiducial
from ..messages import msg
from .find import MarksError
from .shapes import TYPES

_HINT = re.compile(r"^\s*#\s*fiducial_(mark|size)_?([LR])\s*[:=]\s*(.*?)\s*$", re.IGNORECASE)
_MARK = re.compile(r"^(\s*#\s*fiducial_?([LR])\s*[:=]\s*)(\S+)(\s+)(\S+)(\s+)(\S+)(.*?)(\r?\n?)$",
                   re.IGNORECASE)
_BREAKS = re.compile(r"(?<=\n)")


def hints(text: str) -> dict[str, dict[str, object]]:
    """Per station the hints of a CSV book's header: {"L": {"kind": "cross", "size_mm": 1.2}};
    ``MarksError`` for a hint that is not one."""
    out: dict[str, dict[str, object]] = {}
    for line in text.splitlines():
        s = line.strip()
        if s and not s.startswith("#"):
            break
        m = _HINT.match(line)
        if not m:
            continue
        what, st, value = m.group(1).lower(), m.group(2).upper(), m.group(3)
        if what == "mark":
            if value.lower() not in TYPES:
                raise MarksError(msg("marks.bad_hint", what=what, station=st, value=value,
                                     want=" | ".join(TYPES)))
            out.setdefault(st, {})["kind"] = value.lower()
        else:
            try:
                size = float(value.replace(",", "."))
            except ValueError:
                size = math.nan
            if not (math.isfinite(size) and size > 0):
                raise MarksError(msg("marks.bad_hint", what=what, station=st, value=value,
                                     want="a size in mm"))
            out.setdefault(st, {})["size_mm"] = size
    return out


def _g(value: float) -> str:
    return f"{value:.3f}"


def fill_csv(text: str, station: str, found: Sequence[Fiducial]) -> str:
    """``text`` of a CSV book with the U V of the ``found`` marks of ``station`` on their
    ``fiducial_S`` lines (an old U V replaced); nothing else changes."""
    by = {f.name: f for f in found if f.measured}
    out = []
    header = True
    for line in _BREAKS.split(text):
        s = line.strip()
        if header and s and not s.startswith("#"):
            header = False
        m = _MARK.match(line) if header else None
        if m and m.group(2).upper() == station and m.group(3) in by:
            f = by[m.group(3)]
            line = (f"{m.group(1)}{m.group(3)}{m.group(4)}{m.group(5)}{m.group(6)}{m.group(7)}"
                    f" {_g(f.u_px)} {_g(f.v_px)}{m.group(9)}")  # type: ignore[arg-type]
        out.append(line)
    return "".join(out)
