"""The shared vocabulary: the names a setting can take and the constants every module uses.

Each value list and constant is written here once; the solver, the file readers, the window's
combo boxes and the command line's ``choices`` all take them from here. The enums are ``StrEnum``
(``IntEnum`` for the solve status), so a member equals its plain string (``Model.GENERAL ==
"general"``) and files, JSON and older callers that pass strings keep working.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable
from enum import IntEnum, StrEnum
from typing import Any


class Model(StrEnum):
    """How many orientation angles a station solves (§4)."""

    GENERAL = "general"
    CONVERGENT = "convergent"
    UNIFORM = "uniform"


class Frame(StrEnum):
    """What the horizontal directions are measured from: north (azimuths) or the base."""

    AZIMUTH = "azimuth"
    BASE = "base"


class AngleUnit(StrEnum):
    """How a bare number is read and angles are shown (DMS means decimal degrees too)."""

    DEG = "deg"
    DMS = "dms"
    GON = "gon"


class Vertical(StrEnum):
    """Vertical angles typed as elevation β or as zenith distance Z."""

    ELEVATION = "elevation"
    ZENITH = "zenith"


class Station(StrEnum):
    """The two ends of the base, left and right."""

    L = "L"
    R = "R"


class Interior(StrEnum):
    """The interior orientation of a scanned plate: how pixels become plate millimetres (§9)."""

    PITCH = "pitch"
    SIMILARITY = "similarity"
    AFFINE = "affine"
    PROJECTIVE = "projective"


class Adjustment(StrEnum):
    """Each image on its own (§7) or both images and all observations in one (§14)."""

    SEPARATE = "separate"
    COMBINED = "combined"


#: An object point's status when it was intersected (``core.solve.object_points.PointStatus.OK``).
POINT_OK = "ok"


def other(station: str) -> Station:
    """The station at the other end of the base."""
    return Station.R if station == Station.L else Station.L


class SolveStatus(IntEnum):
    """How a station's solution ended (the solver's ``status``, like scipy's)."""

    CONVERGED = 1
    NOT_CONVERGED = 0  # the iteration limit was reached
    TOO_FEW = -1  # fewer used points than the model's unknowns
    SINGULAR = -2  # the directions do not fix the angles
    BEHIND = -3  # a point is behind the camera
    NOT_FINITE = -4  # a number went infinite or NaN


MODELS: tuple[Model, ...] = tuple(Model)
FRAMES: tuple[Frame, ...] = tuple(Frame)
UNITS: tuple[AngleUnit, ...] = tuple(AngleUnit)
VERTICALS: tuple[Vertical, ...] = tuple(Vertical)
STATIONS: tuple[str, ...] = tuple(Station)  # dict keys everywhere: plain str type

#: The plate formats offered (sizes in cm, the longer side along x); the setting is free text, so
#: any "a x b" is accepted — it is no enum.
PLATES: tuple[str, ...] = ("13x18", "18x24", "9x12", "6x9")
DEFAULT_PLATE = PLATES[0]
PLATE_MM: tuple[float, float] = (180.0, 130.0)  # the default plate, x by z, mm

_PLATE = re.compile(r"^\s*(\d+(?:[.,]\d+)?)\s*[x×хХ*]\s*(\d+(?:[.,]\d+)?)\s*(?:cm|см)?\s*$",
                    re.IGNORECASE)

#: The ranges a number setting may take, inclusive; Settings.validate, its messages and the
#: window's fields all take them from here (a field narrower than the file would show a clamped,
#: wrong number).
SIGMA_XZ_UM: tuple[float, float] = (0.01, 10_000.0)
SIGMA_DIR_ARCSEC: tuple[float, float] = (0.0, 3600.0)
BASE_AZIMUTH_DEG: tuple[float, float] = (-360.0, 720.0)  # read as a direction: 400 is 40°
FOCAL_MM: tuple[float, float] = (0.001, 10_000.0)  # > 0; 1e308 made the solver overflow

RHO = 180.0 / math.pi * 3600.0  # arc-seconds per radian
DEFAULT_FOCAL = 190.0  # mm: Zeiss Photheo 19/1318, used when a table says nothing of its camera
PROJECT_SUFFIX = ".phototheo"
RECOVERY_PREFIX = "recovery"  # recovery-<pid>[-<n>].phototheo (app/recovery.py)
#: A column's name as files and messages spell it where it differs from the program's name.
COLUMN_NAMES = {"lam": "lambda"}


def plain(members: Iterable[object]) -> tuple[str, ...]:
    """The members as plain strings, as messages show a value list: ``('deg', 'dms', 'gon')``."""
    return tuple(str(m) for m in members)


def plate_mm(plate: str | None) -> tuple[float, float] | None:
    """The size (x, z) in mm of a plate named by its size in cm ("13x18", "18×24 см"; the longer
    side along x), or None for text that names no plate size."""
    m = _PLATE.match(plate or "")
    if not m:
        return None
    a, b = sorted(float(v.replace(",", ".")) * 10.0 for v in m.groups())
    return (b, a) if a > 0 else None


def coerce(kind: type[StrEnum], value: object) -> Any:
    """``value`` as a member of ``kind`` when it names one, else unchanged (for validation to
    report as typed)."""
    try:
        return kind(value)  # type: ignore[arg-type]  # anything: a non-name is the answer too
    except ValueError:
        return value


def is_blank(value: object) -> bool:
    """Whether a cell is empty: None, NaN, or nothing but spaces when written out."""
    if type(value) is str:  # nearly every cell (100 000-row books): the quick way first
        return not value.strip()
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return True
    return str(value).strip() == ""


def all_filled(values: Iterable[object]) -> bool:
    """Whether no cell of ``values`` is blank, decided at C speed when every cell is text; False
    when a cell is not text (the caller then looks cell by cell with ``is_blank``)."""
    try:
        return all(map(str.strip, values))  # type: ignore[arg-type]  # a non-str: TypeError
    except TypeError:
        return False


def all_empty(values: Iterable[object]) -> bool:
    """Whether every cell of ``values`` is blank text; False when a cell is not text."""
    try:
        return not any(map(str.strip, values))  # type: ignore[arg-type]  # as all_filled
    except TypeError:
        return False
