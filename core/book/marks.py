"""The field book's side of finding marks: the hints it gives and the U V written back (§12).

``fiducial_mark_S: cross|dot|ring|corner`` and ``fiducial_size_S: MM`` (the mark's full size)
are optional header lines of a book, kept as typed in its plate setup and judged here, where the
command line and the window both find the marks. Writing back touches nothing but the
``fiducial_S`` lines of the marks found, which get (or replace) their U V; every other byte
stays as typed.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence

from core.base.messages import msg
from core.book.plate import PlateSetup
from core.photo.interior import Fiducial
from core.photo.marks.find import MarksError, PlateMarks, find_marks
from core.photo.marks.locate import Pixels
from core.photo.marks.shapes import TYPES

_MARK = re.compile(r"^(\s*#\s*fiducial_?([LR])\s*[:=]\s*)(\S+)(\s+)(\S+)(\s+)(\S+)(.*?)(\r?\n?)$",
                   re.IGNORECASE)
_BREAKS = re.compile(r"(?<=\n)")


def plate_hints(plate: PlateSetup, station: str) -> dict[str, str | float]:
    """The plate's hints as the finder takes them: {"kind": "cross", "size_mm": 1.2};
    ``MarksError`` for a hint that is not one."""
    out: dict[str, str | float] = {}
    kind = plate.hints.get("fiducial_mark")
    if kind is not None:
        if kind.lower() not in TYPES:
            raise MarksError(msg("marks.bad_hint", what="mark", station=station, value=kind,
                                 want=" | ".join(TYPES)))
        out["kind"] = kind.lower()
    size_text = plate.hints.get("fiducial_size")
    if size_text is not None:
        try:
            size = float(size_text.replace(",", "."))
        except ValueError:
            size = math.nan
        if not (math.isfinite(size) and size > 0):
            raise MarksError(msg("marks.bad_hint", what="size", station=station,
                                 value=size_text, want="a size in mm"))
        out["size_mm"] = size
    return out


def find_plate_marks(image: Pixels, plate: PlateSetup, station: str, pitch: float,
                     search_px: float | None = None) -> PlateMarks:
    """The marks of ``plate`` on ``image`` with the book's hints: what the command line and the
    window both run, so that one book gives one answer."""
    given = plate_hints(plate, station)
    return find_marks(image, plate.fiducials, pitch, kind=given.get("kind"),  # type: ignore[arg-type]
                      size_mm=given.get("size_mm"), search_px=search_px)  # type: ignore[arg-type]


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
