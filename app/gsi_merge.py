"""Merging directions read from a GSI file into a station's typed table (no Qt).

Points are matched by name. An empty λ or β cell is filled; a typed value that agrees with the
file to half its own last digit (0.05″ for 25.7″; at least 0.01″) is left as typed; one that
differs is a *conflict*, for the person to decide (overwrite or keep typed). Points new to the
book become rows with empty x, z. The result is a list of the document's undo commands, pushed
by the window as one undo step.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from core.base.angles import GON, format_dms, wrap180
from core.base.errors import AngleError
from core.base.vocab import AngleUnit, Vertical
from core.book.cells import parse_cell
from core.book.fieldbook import TEXT_COLUMNS, FieldBook, Settings, empty_table
from core.book.gsi import StationDirection
from core.book.rows import BookRows

from .model import InsertRows, SetCells

SAME_ARCSEC = 0.01  # the least tolerance: the display's rounding of seconds
_PARTS = re.compile(r"\d+(?:[.,](\d*))?")


def cell_text(value: float, column: str, settings: Settings) -> str:
    """An imported angle as the surveyor would type it in this project: DMS with 0.01″, or a
    bare number in degrees or gon; β as a zenith distance where the book keeps those."""
    if column == "beta" and settings.vertical == Vertical.ZENITH:
        value = 90.0 - value
    if settings.angle_unit == AngleUnit.GON:
        return f"{value / GON:.7f}"
    if settings.angle_unit == AngleUnit.DEG:
        return f"{value:.7f}"
    return format_dms(value, 2, ascii=True)


def _typed_value(text, column: str, settings: Settings) -> float | None:
    try:
        return float(parse_cell(column, text, settings))
    except (ValueError, AngleError):
        return None


def typed_step_arcsec(text: str, settings: Settings) -> float:
    """The last digit of a typed angle, in arc-seconds: 25.7″ → 0.1″, 12°30′ → 60″, 123.4567 →
    0.36″ (degrees) or 0.324″ (gon). A typed value agrees with the file within half of it."""
    parts = _PARTS.findall(str(text))
    if not parts:
        return 0.0
    decimals = len(parts[-1])
    unit = {1: 3600.0, 2: 60.0}.get(len(parts), 1.0)  # degrees, minutes, seconds
    gon = len(parts) == 1 and (settings.angle_unit == AngleUnit.GON or
                               str(text).strip().lower().endswith(("g", "gon", "ᵍ", "град")))
    return 10.0**-decimals * unit * (GON if gon else 1.0)


@dataclass(frozen=True)
class Conflict:
    row: int
    point: str
    column: str  # lam or beta
    typed: str
    imported: str


@dataclass
class MergePlan:
    station: str
    fills: list[tuple[int, str, object, object]] = field(default_factory=list)
    conflicts: list[Conflict] = field(default_factory=list)
    new_rows: list[StationDirection] = field(default_factory=list)
    new_table: BookRows | None = None
    unchanged: list[str] = field(default_factory=list)  # points whose typed λ, β agree
    insert_at: int = 0  # new points go below the rows typed in

    def commands(self, overwrite: bool) -> list:
        """The undo commands; ``overwrite``: the file's value replaces a differing typed one."""
        changes = list(self.fills)
        if overwrite:
            changes += [(c.row, c.column, c.typed, c.imported) for c in self.conflicts]
        out: list = []
        if self.new_table is not None and len(self.new_table):
            out.append(InsertRows(self.station, self.insert_at, len(self.new_table),
                                  self.new_table))
        if changes:
            out.append(SetCells(self.station, sorted(changes)))
        return out


def plan_merge(fb: FieldBook, station: str, rows: list[StationDirection]) -> MergePlan:
    """What importing ``rows`` into ``station``'s table would change."""
    settings = fb.settings
    table = fb.stations[station]
    names = [str(p).strip() for p in table.cells("point")]
    first: dict[str, int] = {}
    for row, n in enumerate(names):
        if n and n not in first:
            first[n] = row  # a name typed twice: the first row, as the window's selection does
    plan = MergePlan(station)
    # below the last row anything is typed in: a new book's blank rows stay below the points
    typed_rows = [row for row in range(len(table))
             if any(str(table.get(row, c)).strip() for c in TEXT_COLUMNS)]
    plan.insert_at = typed_rows[-1] + 1 if typed_rows else 0
    for r in rows:
        i = first.get(r.point)
        if i is None:
            plan.new_rows.append(r)
            continue
        same = True
        for column, value in (("lam", r.lam), ("beta", r.beta)):
            typed = table.get(i, column)
            text = cell_text(value, column, settings)
            if typed is None or str(typed).strip() == "":
                plan.fills.append((i, column, typed, text))
                same = False
                continue
            old = _typed_value(typed, column, settings)
            if old is not None and column == "lam":
                diff = abs(wrap180(old - value))
            else:
                diff = abs(old - value) if old is not None else float("inf")
            tolerance = max(SAME_ARCSEC, typed_step_arcsec(str(typed), settings) / 2 + 1e-6)
            if diff * 3600.0 > tolerance:
                plan.conflicts.append(Conflict(i, r.point, column, str(typed), text))
                same = False
        if same:
            plan.unchanged.append(r.point)
    if plan.new_rows:
        new = empty_table(len(plan.new_rows))
        new.set_column("point", [r.point for r in plan.new_rows])
        new.set_column("lam", [cell_text(r.lam, "lam", settings) for r in plan.new_rows])
        new.set_column("beta", [cell_text(r.beta, "beta", settings) for r in plan.new_rows])
        plan.new_table = new
    return plan
