"""The report's tables as a workbook: one sheet per table, numbers as numbers, formulas never.

Text that a spreadsheet would take for a formula (=, +, -, @ first; also tab and CR, which some
programs strip before looking) is stored as a string with Excel's quote prefix, so a point named
``=HYPERLINK(...)`` stays a name. Angles are written in decimal degrees, which a spreadsheet can
compute with; the header says so.
"""

from __future__ import annotations

import io
import math
import re

from openpyxl import Workbook
from openpyxl.cell.cell import ILLEGAL_CHARACTERS_RE
from openpyxl.styles import Font, PatternFill
from openpyxl.utils import get_column_letter

from core.base import atomic
from core.base.errors import printable
from core.base.messages import text

from .blocks import Fixed, KeyValues, Report, Table

_FORMULA_START = ("=", "+", "-", "@", "\t", "\r")
_BAD_SHEET = re.compile(r"[\[\]:*?/\\]")
HEAD_FONT = Font(bold=True)
HEAD_FILL = PatternFill("solid", fgColor="E6E9F4")
OUTLIER_FONT = Font(color="C00000", bold=True)
EXCLUDED_FONT = Font(color="888888")


def put(ws, row: int, col: int, value):
    """Write one cell: numbers stay numbers, text stays text (never a formula)."""
    cell = ws.cell(row=row, column=col)
    if value is None or isinstance(value, bool):
        cell.value = value
    elif isinstance(value, (int, float)):
        cell.value = value if math.isfinite(value) else None  # NaN: an empty cell, not text
    else:
        text = str(value)
        if ILLEGAL_CHARACTERS_RE.search(text):  # openpyxl refuses them: show them escaped
            text = printable(text)
        cell.value = text
        cell.data_type = "s"  # openpyxl would take "=..." for a formula
        if text.startswith(_FORMULA_START):
            cell.quotePrefix = True  # and so does Excel when the cell is edited
    return cell


def _sheet_name(wb, name: str) -> str:
    base = _BAD_SHEET.sub("_", name)[:31] or "Sheet"
    candidate, i = base, 2
    while candidate in wb.sheetnames:
        suffix = f" {i}"
        candidate = base[:31 - len(suffix)] + suffix
        i += 1
    return candidate


def _widths(ws, columns: int) -> None:
    for c in range(1, columns + 1):
        longest = max((len(str(cell.value)) for cell in ws[get_column_letter(c)]
                       if cell.value is not None), default=6)
        ws.column_dimensions[get_column_letter(c)].width = min(max(8, longest + 2), 48)


def _table_sheet(wb, t: Table) -> None:
    ws = wb.create_sheet(_sheet_name(wb, t.sheet))
    for j, col in enumerate(t.columns, start=1):
        header = f"{col.header}, °" if col.kind == "angle" else col.header
        cell = put(ws, 1, j, header)
        cell.font, cell.fill = HEAD_FONT, HEAD_FILL
    for i, row in enumerate(t.rows, start=2):
        mark = t.marks[i - 2] if i - 2 < len(t.marks) else ""
        for j, (col, value) in enumerate(zip(t.columns, row, strict=True), start=1):
            cell = put(ws, i, j, value)
            if col.kind == "angle" and isinstance(value, float):
                cell.number_format = "0.000000"
            elif col.kind == "num" and isinstance(value, float):
                # image coordinates (mm, four decimals) keep their 0.1 µm; the rest shows two
                fine = isinstance(col.fmt, Fixed) and col.fmt.decimals >= 4
                cell.number_format = "0.0000" if fine else "0.00"
            if mark:
                cell.font = OUTLIER_FONT if mark == "outlier" else EXCLUDED_FONT
    ws.freeze_panes = "A2"
    _widths(ws, len(t.columns))


def _summary_sheet(wb, rep: Report) -> None:
    """Header and every image's orientation as (station, item, value, text) rows."""
    ws = wb.active
    ws.title = _sheet_name(wb, text("report.sheet_summary", rep.lang))
    heads = (text("report.c_station", rep.lang), text("report.c_item", rep.lang),
             text("report.c_value", rep.lang), "")
    for j, h in enumerate(heads, start=1):
        cell = put(ws, 1, j, h)
        cell.font, cell.fill = HEAD_FONT, HEAD_FILL
    row = 2
    for b in rep.blocks:
        if isinstance(b, KeyValues):
            for label, shown, raw in b.rows:
                put(ws, row, 1, b.sheet_prefix)
                put(ws, row, 2, label)
                value = raw if isinstance(raw, (int, float)) and not isinstance(raw, bool) \
                    else shown
                put(ws, row, 3, value)
                if value is not shown:
                    put(ws, row, 4, shown)
                row += 1
        elif isinstance(b, Table) and b.role == "orientation":
            station = b.station
            for r in b.rows:
                name, value, sigma = r[0], r[1], r[-1]
                put(ws, row, 1, station)
                put(ws, row, 2, f"{name}, °")
                put(ws, row, 3, value).number_format = "0.00000000"
                put(ws, row, 4, b.columns[1].fmt(value))
                row += 1
                put(ws, row, 1, station)
                put(ws, row, 2, f"σ {name}, ″")
                put(ws, row, 3, sigma)
                row += 1
    ws.freeze_panes = "A2"
    _widths(ws, 4)


def _corr_sheet(wb, rep: Report) -> None:
    tables = [b for b in rep.blocks if isinstance(b, Table) and b.role == "corr"]
    if not tables:
        return
    ws = wb.create_sheet(_sheet_name(wb, text("report.sheet_corr", rep.lang)))
    row = 1
    for t in tables:
        put(ws, row, 1, t.title).font = HEAD_FONT
        row += 1
        for j, c in enumerate(t.columns, start=1):
            put(ws, row, j, c.header).font = HEAD_FONT
        row += 1
        for r in t.rows:
            for j, v in enumerate(r, start=1):
                put(ws, row, j, v)
            row += 1
        row += 1
    _widths(ws, 4)


def write(path, rep: Report) -> None:
    wb = Workbook()
    _summary_sheet(wb, rep)
    for b in rep.blocks:
        if isinstance(b, Table) and b.sheet:
            _table_sheet(wb, b)
    _corr_sheet(wb, rep)
    buf = io.BytesIO()  # built in memory, then written all or nothing
    wb.save(buf)
    atomic.write_bytes(path, buf.getvalue())
