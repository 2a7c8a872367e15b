"""Edit → Add new point (Ctrl+Shift+N): the quick way to a new point (§10) — a row
with a fresh name at the end of both station tables in one undo step, the cursor on its x."""

from __future__ import annotations

import re

from PySide6.QtCore import QCoreApplication

from app.gui.book.fieldbook_columns import MODEL_COLUMNS
from app.model import InsertRows, SetCells
from core.book.fieldbook import STATIONS


def fresh_name(names, also_taken=()) -> str:
    """The next free point name: one past the largest plain number among ``names`` (points are
    mostly numbered), else the last numbered name's number plus one ("P7" → "P8"), else "N1";
    never one of ``also_taken`` (names that set no series, as the control coordinates')."""
    names = [str(n).strip() for n in names]
    taken = (set(names) | {str(n).strip() for n in also_taken}) - {""}
    numbers = [int(n) for n in taken if n.isdigit() and len(n) < 10]
    prefix, start = "N", 1
    if numbers:
        prefix, start = "", max(numbers) + 1
    else:
        for name in reversed(names):
            m = re.fullmatch(r"(.*?)(\d{1,9})", name)
            if m:
                prefix, start = m.group(1), int(m.group(2)) + 1
                break
    while f"{prefix}{start}" in taken:
        start += 1
    return f"{prefix}{start}"


def add_new_point(window) -> str:
    fb = window.document.fieldbook
    # the series of the field books' last point: a new point follows the points measured,
    # not the control points listed by coordinates
    names = [p for st in STATIONS for p in fb.stations[st].cells("point")]
    coordinates = fb.objects.table.cells("point")
    name = fresh_name(names, coordinates)
    commands = []
    for st in STATIONS:
        row = len(fb.stations[st])
        commands += [InsertRows(st, row, 1), SetCells(st, [(row, "point", "", name)])]
    window.push_group(lambda: QCoreApplication.translate("MainWindow", "new point %1")
                      .replace("%1", name), commands)
    st = window.gestures.focused_station()
    view, model = window.table_views[st], window.table_models[st]
    index = model.index(model.rowCount() - 1, MODEL_COLUMNS.index("x"))
    view.setCurrentIndex(index)
    view.scrollTo(index)
    view.setFocus()
    return name
