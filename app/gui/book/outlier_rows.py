"""The rows of the field book where a solution's outliers are, found on the solve's worker.

A solution flags points by name and the station's table tints every row of a flagged point;
saying which cells changed needs their rows, a pass over every name of the station (0.5-0.6 s
of the GUI thread at 1 000 000 rows). ``prepare`` makes that pass on the solve's worker, in the
book the solution was solved from: the book the window shows when the solution is published,
since a solution overtaken by an edit is never shown. The names looked for are the solution's
outliers and those the tables flag when the solve starts (``flagged``), whose tint goes.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence

from app.gui.solve_runner import outlier_flags
from core.base.vocab import STATIONS

_LAST: list = [None, {}]  # the solution last prepared; per station (its flags, {name: rows})


def find_rows(names: Sequence[object], wanted: Iterable[str]) -> dict[str, list[int]]:
    """Per wanted name the rows of ``names`` (a station's point column) that hold it."""
    found: dict[str, list[int]] = {n: [] for n in wanted}
    if found:
        for row, name in enumerate(names):
            rows = found.get(str(name).strip())
            if rows is not None:
                rows.append(row)
    return found


def prepare(solution, fieldbook, flagged: Mapping[str, Iterable[str]] | None) -> None:
    """On the solve's worker: the rows of the outliers of ``solution`` and of ``flagged``."""
    found = {}
    for st in STATIONS:
        table = fieldbook.stations.get(st)
        if table is None or not len(table):
            continue
        flags = outlier_flags(solution.images.get(st))
        wanted = set(flags) | set((flagged or {}).get(st, ()))
        found[st] = (flags, find_rows(table.cells("point"), wanted))
    _LAST[:] = [solution, found]


def findings_of(solution, station: str) -> tuple[dict, dict[str, list[int]] | None]:
    """The station's outlier flags (``outlier_flags``) and the rows ``prepare`` found for them;
    the rows are None, and the flags found here, for a solution not prepared on the worker
    (solved on this thread, or another solution prepared since)."""
    if _LAST[0] is solution and station in _LAST[1]:
        return _LAST[1][station]
    return outlier_flags(solution.images.get(station)), None
