"""The object points of a field book before anything is solved (§10): its stations, the control
points by coordinates and the λ, β computed for them, and which rows are new points measured
on the images only (on both, or on one: those are listed, never intersected).

``FieldBook.observations()`` asks ``prepare(fb)`` before it reads the station tables;
``core.solve.objects`` intersects once the images are oriented.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from core.base.errors import Problem
from core.base.messages import msg
from core.base.vocab import Vertical, all_filled, other
from core.base.vocab import is_blank as _blank
from core.book.cells import parse_number
from core.book.rows import BookRows
from core.book.stations import Stations, directions_from, parse_coordinates, parse_stations
from core.photo.interior import InteriorError

if TYPE_CHECKING:

    from core.book.fieldbook import FieldBook, Observations
    from core.photo.interior import InteriorResult

@dataclass
class Prepared:
    stations: Stations | None
    coords: dict  # point → (E, N, H)
    tables: dict  # station → table to read (computed λ, β filled where they were blank)
    computed: dict  # station → {row: (λ, β)} (degrees, β elevation) computed from coordinates
    new_rows: dict  # station → rows that are new points (image coordinates only)
    problems: list = field(default_factory=list)
    #: station → rows of new points on that image only: listed, never intersected (§13
    #: finds them on the other plate)
    one_image: dict = field(default_factory=dict)


def prepare(fb: FieldBook) -> Prepared:
    """What the stations and coordinates add to reading the station tables (never raises)."""
    objects = getattr(fb, "objects", None)
    keys = dict(objects.keys) if objects is not None else {}
    stated = "base_azimuth" in fb.stated
    stations, problems = parse_stations(keys, fb.settings.base_azimuth if stated else None)
    coords, cprobs = ({}, []) if objects is None else parse_coordinates(objects.table,
                                                                        objects.lines)
    problems += cprobs
    if coords and stations is None and not problems:
        first = next(iter(coords))
        problems.append(Problem("", -1, first, "E", "",
                                msg("objects.no_stations", n=len(coords), first=first)))
    tables: dict[str, BookRows] = {}
    computed: dict[str, dict[int, tuple[float, float]]] = {}
    new_rows: dict[str, set[int]] = {}
    one_image: dict[str, set[int]] = {}
    names_of: dict[str, set[str]] = {}  # a station's point names, made only when asked

    def names(st: str) -> set[str]:
        if st not in names_of:
            t = fb.stations.get(st)
            names_of[st] = set(str(p).strip() for p in t.cells("point")) \
                if t is not None and "point" in t else set()
        return names_of[st]
    zenith = fb.settings.vertical == Vertical.ZENITH
    key_trouble = bool(problems)  # a bad station key is said already; no echo on every row
    for st, table in fb.stations.items():
        computed[st], new_rows[st], one_image[st] = {}, set(), set()
        lam = table.cells("lam") if "lam" in table else [""] * len(table)
        beta = table.cells("beta") if "beta" in table else [""] * len(table)
        fill = {}
        # a row acts here only when both its λ and β are blank: none does in a book whose
        # every λ (or β) is typed, told at C speed (100 000 rows)
        points = [] if all_filled(lam) or all_filled(beta) else \
            [str(p).strip() for p in table.cells("point")] if "point" in table else []
        for i, name in enumerate(points):
            if not (_blank(lam[i]) and _blank(beta[i])):
                continue
            if name in coords and stations is not None:
                fill[i] = name
            elif name in coords:
                continue  # the missing stations are the problem, already said
            elif name and any(not _blank(table.get(i, c)) for c in ("x", "z", "u", "v")
                              if c in table):
                new_rows[st].add(i)
                if name not in names(other(st)):
                    one_image[st].add(i)
                elif stations is None and not key_trouble:
                    problems.append(Problem(st, i, name, "lam", "",
                                            msg("objects.new_needs_stations", point=name)))
        if fill and stations is not None:  # (fill is only made with stations)
            table = table.copy()
            rows = list(fill)
            pts = np.array([coords[fill[i]] for i in rows])
            lam_c, beta_c = directions_from(stations[st], pts, stations)
            for i, lv, bv in zip(rows, lam_c, beta_c, strict=True):
                # Text that parses to the same number in every angle unit (° marks degrees).
                table.set(i, "lam", f"{lv:.12f}°")
                table.set(i, "beta", f"{(90.0 - bv) if zenith else bv:.12f}°")
            computed[st] = {i: (float(lv), float(bv))
                            for i, lv, bv in zip(rows, lam_c, beta_c, strict=True)}
        tables[st] = table
    return Prepared(stations, coords, tables, computed, new_rows, problems, one_image)


def with_one_image(prep: Prepared, station: str, obs: Observations | None,
                   interior: InteriorResult | None) -> Observations | None:
    """``obs`` with the new points measured on this image only appended, in row order: measured,
    never used, λ, β NaN, ``lone`` True (the solution lists them; nothing intersects them).

    Parameters
    ----------
    prep : Prepared
        ``prepare(fb)`` of the book.
    station : str
        ``"L"`` or ``"R"``.
    obs : Observations or None
        The station's observations without them (None: nothing valid to append to).
    interior : InteriorResult or None
        The plate's interior orientation, for a point given by u, v.

    Returns
    -------
    Observations or None
        The observations with the points appended (``obs`` itself when there are none).
    """
    rows = sorted(prep.one_image.get(station, ()))
    if obs is None or not rows:
        return obs
    table = prep.tables[station]
    add: list[tuple[int, str, float, float, float, float]] = []
    for i in rows:
        try:
            x, z = new_point_xz(table, i, interior)
        except (ValueError, InteriorError):
            continue  # the parser named the bad x, z or u, v already
        u = v = math.nan
        if _blank(table.get(i, "x") if "x" in table else "") and "u" in table:
            u, v = parse_number(table.get(i, "u")), parse_number(table.get(i, "v"))
        add.append((i, str(table.get(i, "point")).strip(), x, z, u, v))
    if not add:
        return obs
    k = len(add)
    cat = np.concatenate
    order = np.argsort(cat([obs.rows, [a[0] for a in add]]), kind="stable")
    nan = np.full(k, np.nan)
    cls = type(obs)
    out = cls(station, cat([obs.point, np.array([a[1] for a in add], dtype=object)])[order],
              cat([obs.lam, nan])[order], cat([obs.beta, nan])[order],
              cat([obs.x, [a[2] for a in add]])[order], cat([obs.z, [a[3] for a in add]])[order],
              cat([obs.use, np.zeros(k, bool)])[order], obs.f,
              cat([obs.rows, [a[0] for a in add]]).astype(int)[order],
              cat([obs.u, [a[4] for a in add]])[order], cat([obs.v, [a[5] for a in add]])[order],
              cat([obs.measured, np.ones(k, bool)])[order], obs.interior)
    out.lone = cat([obs.lone, np.ones(k, bool)])[order]
    return out


def keep_problem(prep: Prepared, station: str, p: Problem) -> bool:
    """A new point's empty λ, β are not a mistake: it is intersected, not used to orient."""
    return not (p.row in prep.new_rows.get(station, ()) and p.column in ("lam", "beta")
                and p.text == "")


def new_point_xz(table: BookRows, i: int,
                  interior: InteriorResult | None) -> tuple[float, float]:
    """A new point's x, z in mm: as typed, or from its u, v through the plate's interior
    orientation (§9) — a point measured on the scans only."""
    def cell(c: str) -> object:
        return table.get(i, c) if c in table else ""

    if _blank(cell("x")) and _blank(cell("z")) and interior is not None:
        x, z = interior.to_mm(parse_number(cell("u")), parse_number(cell("v")))
        return float(x), float(z)
    return parse_number(cell("x")), parse_number(cell("z"))
