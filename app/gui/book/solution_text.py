"""What the window says of a solution: problems per cell and per station field, and the status
line. Plain functions of the solution, so the window only puts them where they go."""

from __future__ import annotations

from PySide6.QtCore import QCoreApplication

from app.gui.book.fieldbook_columns import MODEL_COLUMNS
from core.base.messages import render
from core.base.messages import text as words
from core.solve.solver import Solution

translate = QCoreApplication.translate


def cell_problems(solution: Solution, station: str) -> dict[tuple[int, str], str]:
    """Why rows of ``station`` were skipped, by (row, column): the solution's own reasons
    (duplicate names, off the plate) — the table model finds parsing problems itself."""
    return {(p.row, p.column): p.message for p in solution.skipped
            if p.station == station and p.row >= 0 and p.column in MODEL_COLUMNS}


def focal_problems(solution: Solution, lang: str) -> dict[str, str]:
    """A station's own problem (its focal length) skips all its rows: said on its field."""
    return {f"focal.{p.station}": render(p.message, lang) for p in solution.skipped
            if p.row < 0 and p.column == f"focal_{p.station}"}


def solved_status(solution: Solution, seconds: float, lang: str) -> str:
    rows = {(p.station, p.row) for p in solution.skipped if p.row >= 0}
    text = translate("MainWindow", "Solved in %1 ms").replace("%1", f"{seconds * 1000:.0f}")
    if rows:
        text += "; " + words("count.rows_skipped", lang, n=len(rows))
    failed = [render(r.message, lang) for r in solution.images.values() if not r.success]
    if failed:
        text += "; " + "; ".join(failed)
    return text
