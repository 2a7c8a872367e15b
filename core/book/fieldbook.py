"""The field book: what the surveyor typed, and the numbers the solver gets from it.

A ``FieldBook`` keeps every cell exactly as typed (text), so that nothing typed is ever lost — not
in the window, not in a project file. ``FieldBook.observations()`` turns the text into numbers and
returns *every* problem at once, each naming station, row, point and column; rows with a problem
are left out of the solution, never silently changed.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from core.base.errors import FieldBookError, Problem
from core.base.hints import Column
from core.base.limits import FOCAL_MAX
from core.base.messages import Msg, message_of, msg, term
from core.base.vocab import (
    BASE_AZIMUTH_DEG,
    DEFAULT_PLATE,
    FRAMES,
    MODELS,
    SIGMA_DIR_ARCSEC,
    SIGMA_XZ_UM,
    STATIONS,
    UNITS,
    VERTICALS,
    Adjustment,
    AngleUnit,
    Frame,
    Model,
    Vertical,
    all_filled,
    coerce,
    plain,
    plate_mm,
)
from core.base.vocab import is_blank as _blank
from core.book.book_points import keep_problem, prepare, with_one_image  # §10: λ, β, new points
from core.book.csv_cells import name_from_csv
from core.book.fastparse import parse_column
from core.book.plate import PlateSetup
from core.book.plate_rows import plate_observations
from core.book.rows import BookRows
from core.book.stations import ObjectBook
from core.photo.interior import InteriorResult

#: Columns of one station's table. ``lam``/``beta`` are angles, ``x``/``z`` image coordinates (mm).
COLUMNS = ("point", "lam", "beta", "x", "z", "use")
TEXT_COLUMNS = ("point", "lam", "beta", "x", "z")
#: Pixel coordinates on the station's scan (§9), kept after ``use`` so that the positions of
#: ``COLUMNS`` in a table stay as they were; a row gives x, z or u, v.
PIXEL_COLUMNS = ("u", "v")
#: Every column of a station's rows, in the order a project file keeps them.
BOOK_COLUMNS = (*COLUMNS, *PIXEL_COLUMNS)



@dataclass
class Settings:
    """How to read and solve a field book (one dict of defaults: ``Settings()``)."""

    model: Model = Model.GENERAL
    frame: Frame = Frame.AZIMUTH
    base_azimuth: float = 90.0  # degrees, direction angle of the base from L to R
    angle_unit: AngleUnit = AngleUnit.DMS  # how bare numbers are shown / read (DMS = degrees)
    vertical: Vertical = Vertical.ELEVATION  # typed as elevation β or zenith distance Z
    sigma_xz_um: float = 10.0  # a-priori σ of image coordinates, µm
    sigma_dir_arcsec: float = 3.0  # a-priori σ of theodolite directions, ″
    weighted: bool = False  # propagate the direction σ into weights (§7)
    plate: str = DEFAULT_PLATE  # free text, a size in cm ("18x24"): no enum
    #: §14: ``separate`` (each image alone, the paper's method) or ``combined`` (one adjustment)
    adjustment: str = "separate"
    sigma_enh_m: float = 0.01  # a-priori σ of control coordinates in the combined one; 0: fixed
    variance_components: bool = False  # §14: estimate a variance factor per group

    def __setattr__(self, name: str, value: object) -> None:
        # A name read from a file or typed is kept as the enum member, so every later reader sees
        # one type; a value that names none stays as given for validate() to report.
        kind = _ENUM_FIELDS.get(name)
        super().__setattr__(name, value if kind is None else coerce(kind, value))

    def validate(self) -> list[str]:
        errors: list[str] = []
        if self.model not in MODELS:
            errors.append(msg("settings.model", choices=plain(MODELS), value=self.model))
        if self.frame not in FRAMES:
            errors.append(msg("settings.frame", choices=plain(FRAMES), value=self.frame))
        if self.angle_unit not in UNITS:
            errors.append(msg("settings.angle_unit", choices=plain(UNITS), value=self.angle_unit))
        if self.vertical not in VERTICALS:
            errors.append(msg("settings.vertical", choices=plain(VERTICALS), value=self.vertical))
        if not _number_in(self.sigma_xz_um, *SIGMA_XZ_UM):
            errors.append(msg("settings.sigma_xz", value=self.sigma_xz_um, lo=SIGMA_XZ_UM[0],
                              hi=SIGMA_XZ_UM[1]))
        if not _number_in(self.sigma_dir_arcsec, *SIGMA_DIR_ARCSEC):
            errors.append(msg("settings.sigma_dir", value=self.sigma_dir_arcsec,
                              lo=SIGMA_DIR_ARCSEC[0], hi=SIGMA_DIR_ARCSEC[1]))
        if not _number_in(self.base_azimuth, *BASE_AZIMUTH_DEG):
            errors.append(msg("settings.base_azimuth", value=self.base_azimuth))
        if not isinstance(self.weighted, bool):
            errors.append(msg("settings.weighted", value=self.weighted))
        if self.adjustment not in ADJUSTMENTS:
            errors.append(msg("settings.adjustment", choices=ADJUSTMENTS, value=self.adjustment))
        if not _number_in(self.sigma_enh_m, *SIGMA_ENH_M):
            errors.append(msg("settings.sigma_enh", value=self.sigma_enh_m, lo=SIGMA_ENH_M[0],
                              hi=SIGMA_ENH_M[1]))
        if not isinstance(self.variance_components, bool):
            errors.append(msg("settings.variance_components", value=self.variance_components))
        return errors


ADJUSTMENTS: tuple[Adjustment, ...] = tuple(Adjustment)
SIGMA_ENH_M: tuple[float, float] = (0.0, 10_000.0)
_ENUM_FIELDS: dict[str, type] = {"model": Model, "frame": Frame, "angle_unit": AngleUnit,
                                  "vertical": Vertical}


def _number_in(value: object, lo: float, hi: float) -> bool:
    return (isinstance(value, (int, float)) and not isinstance(value, bool)
            and math.isfinite(value) and lo <= value <= hi)


@dataclass
class Observations:
    """Numeric observations of one station, only the rows without problems."""

    station: str
    point: np.ndarray  # object array of names
    lam: np.ndarray  # degrees
    beta: np.ndarray  # degrees (elevation)
    x: np.ndarray  # mm
    z: np.ndarray  # mm
    use: np.ndarray  # bool
    f: float  # focal length, mm
    # rows, u, v, measured may be left out; __post_init__ makes each an array (n,)
    rows: np.ndarray = None  # type: ignore[assignment]  # row index in the typed table
    #: pixel coordinates where the point was measured on the scan (NaN elsewhere); x, z of those
    #: rows are derived through ``interior``
    u: np.ndarray = None  # type: ignore[assignment]
    v: np.ndarray = None  # type: ignore[assignment]
    #: False for a point with λ, β and no image coordinates: predicted, not used (§9)
    measured: np.ndarray = None  # type: ignore[assignment]
    interior: InteriorResult | None = None  # of the plate, when defined
    #: True for a new point measured on this image only (no λ, β): listed, never used
    lone: np.ndarray = None  # type: ignore[assignment]

    def __post_init__(self) -> None:
        n = len(self.point)
        self.lone = (np.zeros(n, dtype=bool) if self.lone is None
                     else np.asarray(self.lone, dtype=bool))
        if self.rows is None:
            self.rows = np.arange(n)
        for name in ("lam", "beta", "x", "z"):
            setattr(self, name, np.asarray(getattr(self, name), dtype=float))
        for name in ("u", "v"):
            value = getattr(self, name)
            setattr(self, name, np.full(n, np.nan) if value is None
                    else np.asarray(value, dtype=float))
        # Arrays given without it are all measured (a NaN among them is an error to name).
        self.measured = (np.ones(n, dtype=bool) if self.measured is None
                         else np.asarray(self.measured, dtype=bool))
        self.use = np.asarray(self.use, dtype=bool)
        self.point = np.asarray(self.point, dtype=object)

    def __len__(self) -> int:
        return len(self.point)


def empty_table(n: int = 0) -> BookRows:
    """``n`` empty rows of a station's book, every column there."""
    return BookRows.blank(BOOK_COLUMNS, n)


class StationTables(dict):
    """The rows per station; rows given as a DataFrame or a mapping of columns (a library user,
    a test) become ``BookRows`` as they are put in, with every column of a station's book."""

    def __init__(self, tables: object = (), /, **kw: object) -> None:
        super().__init__()
        self.update(tables, **kw)

    def __setitem__(self, station: str, table: object) -> None:
        super().__setitem__(station, BookRows.of(table, BOOK_COLUMNS))

    def update(self, other: Any = (), /, **kw: object) -> None:
        for k, v in dict(other, **kw).items():
            self[k] = v

    def setdefault(self, station: str, table: object = None) -> BookRows:
        if station not in self:
            self[station] = table
        return self[station]


@dataclass
class FieldBook:
    """Typed tables per base end, focal lengths, settings and the project's description."""

    stations: dict[str, BookRows] = field(default_factory=StationTables)
    focal: dict[str, float] = field(default_factory=dict)
    settings: Settings = field(default_factory=Settings)
    meta: dict[str, str] = field(default_factory=dict)  # name, operator, date, camera, notes
    #: settings the file itself stated (the others are defaults): the CLI refuses to guess those
    stated: set[str] = field(default_factory=set)
    #: per station, the line of the file each table row came from (messages name it)
    source_lines: dict[str, list[int]] = field(default_factory=dict)
    #: per station, its scanned plate: scan, interior orientation, fiducial marks (§9)
    plates: dict[str, PlateSetup] = field(default_factory=dict)
    #: stations and control points by coordinates, as typed (§10; core.book.stations)
    objects: ObjectBook = field(default_factory=ObjectBook)
    #: what reading the file ignored and says so (an unknown ``# key:``), as messages
    ignored: list[Msg] = field(default_factory=list)

    def __setattr__(self, name: str, value: object) -> None:
        if name == "stations" and not isinstance(value, StationTables):
            value = StationTables(value)
        super().__setattr__(name, value)

    def copy(self) -> FieldBook:
        return FieldBook(
            {k: v.copy() for k, v in self.stations.items()},
            dict(self.focal),
            Settings(**asdict(self.settings)),
            dict(self.meta),
            set(self.stated),
            {k: list(v) for k, v in self.source_lines.items()},
            {k: v.copy() for k, v in self.plates.items()},
            objects=self.objects.copy(),
            ignored=list(self.ignored),
        )

    def observations(self) -> tuple[dict[str, Observations], list[Problem]]:
        """Numbers for the solver, and every problem found (rows with problems are left out)."""
        problems = [Problem("", -1, "", "settings", "", m) for m in self.settings.validate()]
        prep = prepare(self)
        problems.extend(prep.problems)
        result: dict[str, Observations] = {}
        for st in STATIONS:
            if st not in self.stations:
                continue
            # the plate's pixel and unmeasured rows (§9) around the x, z parser, on the
            # table with the λ, β computed from coordinates (§10)
            obs, probs = plate_observations(st, prep.tables[st], self.focal.get(st),
                                            self.settings, self.source_lines.get(st),
                                            self.plates.get(st), _station_observations)
            problems.extend(p for p in probs if keep_problem(prep, st, p))
            obs = with_one_image(prep, st, obs, obs.interior if obs is not None else None)
            if obs is not None:
                result[st] = obs
        return result, problems

    def checked_observations(self, source: str = "") -> dict[str, Observations]:
        """Observations, or ``FieldBookError`` listing every problem (the command line's way)."""
        obs, problems = self.observations()
        if problems:
            raise FieldBookError(str(problems[0]), problems, source)
        if not obs:
            raise FieldBookError(msg("book.no_station"), [], source)
        return obs


PLATE_LIMIT = 3.0  # |x|, |z| beyond 3 f are 72° off the axis: no plate, a misread number


def plate_limit(settings: Settings, f: float) -> tuple[float, str]:
    """How far from the principal point a plate coordinate can be, and what says so: half the
    longer side of the plate (in cm, "13x18") with a quarter more, else 3·f."""
    size = plate_mm(settings.plate)
    if size is not None:
        return size[0] / 2 * 1.25, msg("book.plate_named", plate=settings.plate)
    return PLATE_LIMIT * f, msg("book.plate_any")


def _station_observations(st: str, table: BookRows, f: object, settings: Settings,
                          lines: list[int] | None = None
                          ) -> tuple[Observations | None, list[Problem]]:
    """The rows of one station's table without problems, and the problems; ``f`` is the focal
    length as the book gives it (None, or anything a file held: it is checked here)."""
    problems = []
    fv = float(f) if isinstance(f, (int, float)) and not isinstance(f, bool) else math.nan
    focal_ok = math.isfinite(fv) and fv > 0
    if not focal_ok:
        problems.append(Problem(st, -1, "", f"focal_{st}", str(f),
                                msg("book.focal_positive")))
    elif fv > FOCAL_MAX:
        focal_ok = False
        problems.append(Problem(st, -1, "", f"focal_{st}", str(f),
                                msg("book.focal_max", f=f, most=FOCAL_MAX)))
    n = len(table)
    cols: dict[str, list] = {c: table.column(c) if c in table else [""] * n for c in COLUMNS}
    if "use" not in table:
        cols["use"] = [True] * n
    limit, what = plate_limit(settings, fv) if focal_ok else (math.inf, "")

    def line(i: int) -> int:
        return lines[i] if lines and i < len(lines) else 0

    # Every column at once (core.book.fastparse); then only the rows with something to say are
    # looked at one by one, in order, so the problems come out as a row-by-row reading gives.
    parsed = {c: parse_column(c, cols[c], settings) for c in COLUMNS}
    blank = np.zeros(n, dtype=bool)  # an empty row is not a mistake
    if not all_filled(cols["point"]):  # every row named: none is empty (told at C speed)
        blank[:] = True
        for c in TEXT_COLUMNS:
            blank &= np.array([not v.strip() if type(v) is str else _blank(v) for v in cols[c]],
                              dtype=bool)
    bad = np.zeros(n, dtype=bool)
    for _, errors in parsed.values():
        bad[list(errors)] = True
    off = np.zeros(n, dtype=bool)
    if focal_ok:
        for c in ("x", "z"):
            v = np.array([np.nan if e is None else e for e in parsed[c][0]], dtype=float)
            with np.errstate(invalid="ignore"):
                off |= np.abs(v) > limit
    names = [name_from_csv(t.strip()) if type(t) is str else "" if _blank(t)
             else str(t).strip() for t in cols["point"]]
    seen: dict[str, int] = {}
    repeated = np.zeros(n, dtype=bool)
    for i in np.flatnonzero(~blank).tolist():
        point = names[i]
        if point and point in seen:
            repeated[i] = True
        elif point:
            seen[point] = i
    for i in np.flatnonzero(~blank & (bad | off | repeated)).tolist():
        point, texts = names[i], {c: cols[c][i] for c in COLUMNS}
        for c in COLUMNS:
            exc = parsed[c][1].get(i)
            if exc is not None:
                text = "" if _blank(texts[c]) else str(texts[c])
                why = message_of(exc) if text else msg("cell.empty", column=term("column", c))
                problems.append(Problem(st, i, point, c, text, why, line(i)))
        if focal_ok and not bad[i]:
            for c in ("x", "z"):
                if abs(parsed[c][0][i]) > limit:
                    problems.append(Problem(st, i, point, c, str(texts[c]),
                                            msg("book.off_plate", axis=c, value=texts[c],
                                                plate=what, limit=limit),
                                            line(i)))
        if repeated[i]:
            where = (msg("book.repeated_line", point=point, line=line(seen[point])) if lines
                     else msg("book.repeated_row", point=point, row=seen[point] + 1))
            problems.append(Problem(st, i, point, "point", point, where, line(i)))
    rows = np.flatnonzero(~(blank | bad | off | repeated))
    if not focal_ok or not len(rows):
        return None, problems
    keep = {c: [parsed[c][0][i] for i in rows.tolist()] for c in COLUMNS}
    # lists: Observations.__post_init__ makes them arrays
    obs = Observations(st, keep["point"], keep["lam"], keep["beta"], keep["x"], keep["z"],  # type: ignore[arg-type]
                       keep["use"], fv, rows.astype(int))  # type: ignore[arg-type]
    return obs, problems


def table_from_values(point: Column, lam: Column, beta: Column, x: Column, z: Column,
                      use: Column | None = None,
                      angle_fmt: Callable[[float], str] | None = None) -> BookRows:
    """A typed table from numbers (for synthetic books and imports): angles as text.

    point, lam, beta, x, z, use: (n,); lam, beta in degrees, x, z in mm."""
    fmt = angle_fmt or (lambda a: f"{a:.8f}")
    n = len(point)
    use = [True] * n if use is None else [bool(u) for u in use]
    return BookRows({
        "point": [str(p) for p in point],
        "lam": [fmt(a) for a in lam],
        "beta": [fmt(a) for a in beta],
        "x": [f"{v:.4f}" for v in x],
        "z": [f"{v:.4f}" for v in z],
        "use": use,
        **{c: [""] * n for c in PIXEL_COLUMNS},
    })
