"""Rows of a station's table measured on the scan (u, v) or not yet measured (§9).

A layer around the field book's own parser of x, z rows (``fieldbook._station_observations``),
which stays as it is: u, v rows get their x, z from the plate's interior orientation, rows with
λ, β and no image coordinates become *unmeasured* (kept for their prediction, never used), and
the parser does the rest — names, angles, duplicates, the plate limit — as for any row. The typed
table is never changed; the parser reads a copy with the derived x, z.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from typing import TYPE_CHECKING

import numpy as np

from core.base.angles import AngleError
from core.base.errors import Problem
from core.base.messages import message_of, msg, term
from core.base.vocab import all_empty, all_filled
from core.base.vocab import is_blank as _blank
from core.book.plate import PlateSetup, fit_or_problem

if TYPE_CHECKING:
    from core.book.fieldbook import Observations, Settings
    from core.book.rows import BookRows

#: fieldbook._station_observations: (st, table, f, settings, lines) → (observations, problems)
Parser = Callable[[str, "BookRows", object, "Settings", "list[int] | None"],
                  "tuple[Observations | None, list[Problem]]"]


def plate_observations(st: str, table: BookRows, f: object, settings: Settings,
                       lines: list[int] | None, plate: PlateSetup | None,
                       base: Parser) -> tuple[Observations | None, list[Problem]]:
    """``base(st, table, f, settings, lines)`` with the plate's pixel and unmeasured rows:
    returns (Observations or None, problems) like it."""
    from core.book.cells import parse_cell

    interior, why = fit_or_problem(plate)
    head = [Problem(st, -1, "", "interior", plate.interior or "", why)] if why else []  # type: ignore[union-attr]  # why: a plate
    n = len(table)

    def col(c: str) -> list:
        return table.column(c) if c in table else [""] * n

    x, z, u, v = col("x"), col("z"), col("u"), col("v")
    # the plain book (no u, v; x or z on every row) is known at C speed: 100 000 rows
    plain = all_empty(u) and all_empty(v) and (all_filled(x) or all_filled(z))
    if not plain:
        pixel = np.array([not (_blank(a) and _blank(b)) for a, b in zip(u, v, strict=True)],
                         bool)
        mm = np.array([not (_blank(a) and _blank(b)) for a, b in zip(x, z, strict=True)], bool)
        plain = not pixel.any() and bool(mm.all())
    if plain:  # nothing for this layer to do
        obs, problems = base(st, table, f, settings, lines)
        if obs is not None:
            obs.interior = interior
        return obs, head + problems

    def line(i: int) -> int:
        return lines[i] if lines and i < len(lines) else 0

    own, drop = [], np.zeros(n, bool)
    uu, vv = np.full(n, np.nan), np.full(n, np.nan)
    xs, zs = list(x), list(z)
    point, lam, beta = col("point"), col("lam"), col("beta")
    # A row with nothing but image coordinates missing is unmeasured; a wholly empty row stays
    # empty for the parser (it is no mistake).
    empty = np.array([_blank(a) and _blank(b) and _blank(c)
                      for a, b, c in zip(point, lam, beta, strict=True)], bool)
    for i in np.flatnonzero(pixel | (~mm & ~empty)).tolist():
        name = "" if _blank(point[i]) else str(point[i]).strip()
        xs[i] = zs[i] = "0"  # for the parser; the real value (or NaN) is set below
        if not pixel[i]:
            continue  # unmeasured
        if mm[i]:
            drop[i] = True
            own.append(Problem(st, i, name, "u", str(u[i]), msg("plate.both"), line(i)))
            continue
        for c, texts, out in (("u", u, uu), ("v", v, vv)):
            try:
                out[i] = parse_cell(c, texts[i], settings)
            except (ValueError, AngleError) as exc:
                drop[i] = True
                why = (msg("cell.empty", column=term("column", c)) if _blank(texts[i])
                       else message_of(exc))
                own.append(Problem(st, i, name, c, "" if _blank(texts[i]) else str(texts[i]),
                                   why, line(i)))
        if drop[i]:
            continue
        if interior is None:
            drop[i] = True
            own.append(Problem(st, i, name, "u", str(u[i]),
                               msg("plate.needs_interior", station=st), line(i)))
            continue
        xi, zi = interior.to_mm(uu[i], vv[i])
        # to the picometre: exact for any use, and a message quoting it stays readable
        xs[i], zs[i] = repr(round(float(xi), 9)), repr(round(float(zi), 9))
    derived = table.copy()
    derived.set_column("x", xs)
    derived.set_column("z", zs)
    obs, problems = base(st, derived, f, settings, lines)
    # an x, z the parser refuses (off the plate) came from the u, v typed: name those cells
    problems = [replace(p, column="u" if p.column == "x" else "v",
                        text=str((u if p.column == "x" else v)[p.row]))
                if p.row >= 0 and pixel[p.row] and p.column in ("x", "z") else p
                for p in problems]
    # station-wide problems first, then row by row (the parser's before this layer's)
    problems = sorted(head + problems + own, key=lambda p: p.row)
    if obs is None:
        return None, problems
    keep = ~drop[obs.rows]
    if not keep.any():
        return None, problems
    rows = obs.rows[keep]
    measured = (pixel | mm)[rows]
    xo, zo = obs.x[keep].copy(), obs.z[keep].copy()
    xo[~measured] = zo[~measured] = np.nan
    cls = type(obs)
    result = cls(st, obs.point[keep], obs.lam[keep], obs.beta[keep], xo, zo, obs.use[keep],
                 obs.f, rows, uu[rows], vv[rows], measured, interior)
    return result, problems
