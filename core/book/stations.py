"""Stations and control points by coordinates (§10), as typed and as numbers.

A field book may say where its two stations stand (``station_L: E N H`` and ``station_R: E N H``,
or ``base_length`` with ``base_azimuth`` and optionally ``base_dh``, L then at 0, 0, 0) and give
control points by their coordinates (columns E, N, H). Like the station tables, all of it is kept
as typed text in an ``ObjectBook``; ``parse_stations`` and ``parse_coordinates`` turn it into
numbers and return every problem, each naming the key or the point and column.

Where a control point given by coordinates has no λ, β at a station, they are computed here:
λ = atan2(ΔE, ΔN), β = atan((ΔH − c(D)) / D) with c(D) = (1 − k)·D²/(2R) (earth curvature and
refraction; ``curvature: off`` for a local engineering frame).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike

from core.base.errors import Problem, quote
from core.base.hints import Cell
from core.base.messages import message_of, msg
from core.base.numbers import is_plain, typed
from core.base.vocab import STATIONS, Station
from core.book.rows import BookRows

EARTH_RADIUS = 6_371_000.0  # m
DEFAULT_K = 0.13  # coefficient of refraction
#: The header keys of this module, as a field book spells them.
KEYS = ("station_L", "station_R", "base_length", "base_dh", "refraction_k", "curvature")
COORDINATES = ("E", "N", "H")
_KEY_BY_LOWER = {k.lower(): k for k in KEYS}
_TRUE = {"on", "yes", "true", "1", "да", "вкл"}
_FALSE = {"off", "no", "false", "0", "нет", "выкл"}


def canonical_key(key: str) -> str | None:
    """'STATION_l' → 'station_L'; None for a key that is not one of ``KEYS``."""
    return _KEY_BY_LOWER.get(str(key).strip().lower())


def coordinate_column(name: str) -> str | None:
    """'E', 'n', 'H' → the column; anything else → None."""
    n = str(name).strip().upper()
    return n if n in COORDINATES else None


#: The columns of the coordinates' rows.
COORDINATE_COLUMNS = ("point", *COORDINATES)


def empty_coordinates(n: int = 0) -> BookRows:
    return BookRows.blank(COORDINATE_COLUMNS, n)


@dataclass
class ObjectBook:
    """What the field book says of the object frame, as typed: header keys and an E, N, H table."""

    keys: dict[str, str] = field(default_factory=dict)  # KEYS → typed text
    table: BookRows = field(default_factory=empty_coordinates)  # point, E, N, H (text)
    lines: list[int] = field(default_factory=list)  # the file's line of each table row

    def __setattr__(self, name: str, value: object) -> None:
        if name == "table":  # a DataFrame or a mapping of columns too (a library user)
            value = BookRows.of(value, COORDINATE_COLUMNS)
        super().__setattr__(name, value)

    def copy(self) -> ObjectBook:
        return ObjectBook(dict(self.keys), self.table.copy(), list(self.lines))

    def __bool__(self) -> bool:
        return bool(self.keys) or len(self.table) > 0

    def to_dict(self) -> dict:
        rows = [{c: _text(r.get(c, "")) for c in COORDINATE_COLUMNS}
                for r in self.table.records()]
        return {"keys": dict(self.keys), "points": rows}

    @classmethod
    def from_dict(cls, doc: object) -> ObjectBook:
        """From ``to_dict``'s shape; raises TypeError/ValueError for a broken one."""
        if not isinstance(doc, dict):
            raise TypeError("objects")
        keys = doc.get("keys", {})
        rows = doc.get("points", [])
        if not isinstance(keys, dict) or not isinstance(rows, list):
            raise TypeError("objects")
        known = {}
        for k, v in keys.items():
            name = canonical_key(k)
            if name is None:
                raise ValueError(k)
            known[name] = _text(v)
        table = BookRows({c: [_text(r.get(c, "")) for r in rows] for c in COORDINATE_COLUMNS})
        return cls(known, table)


def _text(v: Cell) -> str:
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return ""
    return repr(v) if isinstance(v, float) else str(v)


def _number(text: Cell) -> float:
    t = typed(text)
    if not is_plain(t):
        raise ValueError(msg("stations.not_number", text=quote(text)))
    value = float(t)
    if not math.isfinite(value):
        raise ValueError(msg("stations.not_finite", text=quote(text)))
    return value


@dataclass
class Stations:
    """The projection centres (m) and how heights bend over the distance."""

    L: np.ndarray
    R: np.ndarray
    curvature: bool = True
    k: float = DEFAULT_K

    def c(self, d: ArrayLike) -> np.ndarray:
        """c(D) = (1 − k)·D²/(2R): how much lower a point at distance D is seen (m); D (m) of any
        shape, the result of the same."""
        d = np.asarray(d, dtype=float)
        return (1.0 - self.k) * d * d / (2.0 * EARTH_RADIUS) if self.curvature else d * 0.0

    @property
    def base(self) -> float:
        return float(np.linalg.norm(self.R - self.L))

    @property
    def base_azimuth(self) -> float:
        """Direction angle from L to R, degrees [0, 360)."""
        d = self.R - self.L
        return math.degrees(math.atan2(d[0], d[1])) % 360.0

    def __getitem__(self, st: str) -> np.ndarray:
        return self.L if st == Station.L else self.R


def _key_problem(key: str, text: object, message: str) -> Problem:
    return Problem("", -1, "", key, str(text), message)


def parse_stations(keys: dict, base_azimuth: float | None) -> tuple[Stations | None, list]:
    """The stations from the header keys, or None with every problem.

    ``base_azimuth`` is the stated direction angle of the base (degrees) or None when the book
    does not state it. No station keys at all is not a problem: the book is orientation only.
    """
    problems = []
    given = {k: str(v).strip() for k, v in keys.items() if str(v).strip()}
    curvature, k = True, DEFAULT_K
    if "curvature" in given:
        t = given["curvature"].lower()
        if t in _TRUE or t in _FALSE:
            curvature = t in _TRUE
        else:
            text = given["curvature"]
            problems.append(_key_problem("curvature", text,
                                         msg("stations.curvature", text=quote(text))))
    if "refraction_k" in given:
        try:
            k = _number(given["refraction_k"])
            if not -1.0 <= k <= 1.0:
                raise ValueError(msg("stations.refraction", text=quote(given["refraction_k"])))
        except ValueError as exc:
            problems.append(_key_problem("refraction_k", given["refraction_k"],
                                            message_of(exc)))
    pos: dict[str, np.ndarray | None] = {}
    for st in STATIONS:
        key = f"station_{st}"
        if key not in given:
            continue
        parts = re.split(r"[\s;]+", given[key])
        try:
            if len(parts) == 2:
                raise ValueError(msg("stations.no_h", station=st, key=key))
            if len(parts) != 3:
                raise ValueError(msg("stations.three", station=st, text=quote(given[key])))
            pos[st] = np.array([_number(p) for p in parts])
        except ValueError as exc:
            problems.append(_key_problem(key, given[key], message_of(exc)))
            pos[st] = None
    if "base_length" in given:
        if "station_R" in given:
            problems.append(_key_problem("base_length", given["base_length"],
                                         msg("stations.r_twice")))
            return None, problems
        try:
            b = _number(given["base_length"])
            if not b > 0:
                raise ValueError(msg("stations.base_positive", text=quote(given["base_length"])))
        except ValueError as exc:
            problems.append(_key_problem("base_length", given["base_length"], message_of(exc)))
            return None, problems
        dh = 0.0
        if "base_dh" in given:
            try:
                dh = _number(given["base_dh"])
            except ValueError as exc:
                problems.append(_key_problem("base_dh", given["base_dh"], message_of(exc)))
                return None, problems
        if base_azimuth is None:
            problems.append(_key_problem("base_length", given["base_length"],
                                         msg("stations.needs_azimuth")))
            return None, problems
        left = pos.get("L", np.zeros(3))
        if left is None:
            return None, problems
        theta = math.radians(base_azimuth)
        pos["R"] = left + np.array([b * math.sin(theta), b * math.cos(theta), dh])
        pos["L"] = left
    elif "base_dh" in given:
        problems.append(_key_problem("base_dh", given["base_dh"],
                                     msg("stations.dh_needs_length")))
    if not pos:
        return None, problems
    for st, other in zip(STATIONS, STATIONS[::-1], strict=True):
        if st in pos and other not in pos:
            problems.append(_key_problem(f"station_{other}", "",
                                         msg("stations.missing", other=other, station=st)))
            return None, problems
    if pos["L"] is None or pos["R"] is None or problems:
        return None, problems
    if np.linalg.norm(pos["R"][:2] - pos["L"][:2]) < 1e-6:
        key = "station_R" if "station_R" in given else "base_length"
        problems.append(_key_problem(key, given.get(key, ""), msg("stations.same_spot")))
        return None, problems
    return Stations(pos["L"], pos["R"], curvature, k), problems


def parse_coordinates(table: BookRows, lines: list[int] | None = None
                      ) -> tuple[dict[str, np.ndarray], list[Problem]]:
    """{point: (E, N, H)} of the valid rows, each (3,) m, and a Problem for each invalid cell or
    row."""
    coords, problems, seen = {}, [], {}
    table = BookRows.of(table)  # a library user's DataFrame too

    def line(i: int) -> int:
        return lines[i] if lines and i < len(lines) else 0

    for i, r in enumerate(table.records()):
        texts = {c: _text(r.get(c, "")).strip() for c in ("point", *COORDINATES)}
        if not any(texts[c] for c in COORDINATES):
            continue
        name = texts["point"]
        if not name:
            problems.append(Problem("", i, "", "point", "", msg("objects.no_name"), line(i)))
            continue
        if name in seen:
            problems.append(Problem("", i, name, "point", name,
                                    msg("objects.coordinates_twice", point=name), line(i)))
            continue
        seen[name] = i
        values = []
        for c in COORDINATES:
            try:
                if not texts[c]:
                    given = " ".join(k for k in COORDINATES if texts[k])
                    raise ValueError(msg("objects.coordinate_empty", column=c, given=given))
                values.append(_number(texts[c]))
            except ValueError as exc:
                problems.append(Problem("", i, name, c, texts[c], message_of(exc), line(i)))
        if len(values) == 3:
            coords[name] = np.array(values)
    return coords, problems


def directions_from(st_pos: np.ndarray, points: np.ndarray,
                    stations: Stations) -> tuple[np.ndarray, np.ndarray]:
    """λ, β (degrees, each (n,)) of points (n, 3) seen from a station st_pos (3,), with c(D)
    (§10)."""
    rel = np.atleast_2d(points) - st_pos
    d = np.hypot(rel[:, 0], rel[:, 1])
    lam = np.degrees(np.arctan2(rel[:, 0], rel[:, 1])) % 360.0
    beta = np.degrees(np.arctan2(rel[:, 2] - stations.c(d), d))
    return lam, beta
