"""Reading and writing field books: CSV and XLSX (the project file is ``core.run.project_file``,
re-exported here).

Every cell is read as text and kept as text: validation is ``FieldBook.observations()``'s job, so
a reader never drops or changes what the surveyor typed. Readers raise ``FieldBookError`` with the
file's name for what makes the file itself unusable (no ``point`` column, an unknown project
version, a file that is not a table).
"""

from __future__ import annotations

import csv
import io as _io
import itertools
import re
from dataclasses import fields
from pathlib import Path
from typing import TYPE_CHECKING

from core.base import atomic
from core.base.errors import FieldBookError, printable
from core.base.hints import StrPath
from core.base.limits import (
    MAX_COLUMNS,
    MAX_ROWS,
    check_workbook,
    read_limited,
    regular_file,
)
from core.base.messages import msg
from core.base.vocab import COLUMN_NAMES, PROJECT_SUFFIX
from core.book import stations as objects_keys
from core.book.csv_cells import csv_name
from core.book.fieldbook import (
    PIXEL_COLUMNS,
    TEXT_COLUMNS,
    FieldBook,
    Settings,
)
from core.book.plate import plate_key, plate_lines
from core.run.io_values import _cell_text
from core.run.project_file import (  # noqa: F401 — the project file is part of io's public face
    PROJECT_FORMAT,
    PROJECT_VERSION,
    READABLE_VERSIONS,
    project_from_json,
    project_to_json,
    read_project,
    save_project,
)
from core.run.raw_table import ROWS_AT_ONCE, RawTable, table_to_fieldbook

if TYPE_CHECKING:
    import pandas as pd
    from openpyxl.worksheet._read_only import ReadOnlyWorksheet

def _decode(data: bytes) -> str:
    for enc in ("utf-8-sig", "cp1251"):
        try:
            return data.decode(enc)
        except UnicodeDecodeError:
            continue
    return data.decode("latin-1")


_LINE_BREAK = re.compile(r"\r\n|\r|\n")


def read_csv_text(text: str, source: str = "") -> FieldBook:
    """A CSV field book from text: ``,``, ``;`` or tab separated, ``# key: value`` header lines.

    Only CR and LF end a line (``str.splitlines`` also splits at U+2028, U+0085, VT and FF, which
    may stand inside a cell); a quoted cell may hold a line break (the cell is then refused by
    its column, never split into rows)."""
    meta, pos, number, plates = {}, 0, 0, []
    key_lines: dict[str, int] = {}
    breaks = _LINE_BREAK.finditer(text)
    while pos < len(text):  # the header lines: '#' lines and blank lines above the table
        m = next(breaks, None)
        end = m.start() if m else len(text)
        s = text[pos:end].strip()
        if s and not s.startswith("#"):
            break
        number += 1
        h = re.match(r"^#\s*([\w ]+?)\s*[:=]\s*(.*)$", s)
        if h and plate_key(h.group(1)):  # fiducial_S repeats: one line per mark
            plates.append((h.group(1), h.group(2), number))
        elif h:
            station_key = objects_keys.canonical_key(h.group(1))
            if station_key in key_lines:  # a station given twice: which one is meant?
                raise FieldBookError(msg("read.key_twice", line=number, key=station_key,
                                         first=key_lines[station_key]), source=source)
            if station_key:
                key_lines[station_key] = number
            meta[h.group(1)] = h.group(2)
        pos = m.end() if m else len(text)
    body = text[pos:]
    if not body or body.isspace():  # stops at the first word; strip() copied 64 MB
        raise FieldBookError(msg("read.no_table"), source=source)
    first = _LINE_BREAK.split(body, maxsplit=1)[0]
    sep = max((";", "\t", ","), key=first.count)
    try:
        reader = csv.reader(_io.StringIO(body, newline=""), delimiter=sep)
        # in slices: one list() of a million rows keeps Python's lock for seconds, and a
        # window reading the book on a worker could not repaint meanwhile
        rows: list[list[str]] = []
        while len(rows) <= MAX_ROWS + 1 and (part := list(itertools.islice(
                reader, min(ROWS_AT_ONCE, MAX_ROWS + 2 - len(rows))))):
            rows += part
        if len(rows) > MAX_ROWS + 1:
            raise FieldBookError(msg("limit.rows", limit=MAX_ROWS), source=source)
        if reader.line_num == len(rows):  # a row a line: the usual case
            lines = list(range(number + 1, number + 1 + len(rows)))
        else:  # a quoted cell spans lines: read again, noting where each row starts
            reader = csv.reader(_io.StringIO(body, newline=""), delimiter=sep)
            lines, last = [], 0
            for _ in reader:
                lines.append(number + last + 1)
                last = reader.line_num
    except csv.Error as exc:
        raise FieldBookError(msg("read.not_csv", reason=str(exc)), source=source) from None
    if rows and len(rows[-1]) and "\n" in rows[-1][-1] and not body.rstrip().endswith('"'):
        raise FieldBookError(msg("read.unclosed", line=lines[-1]), source=source)
    head = [h.strip() for h in rows[0]]
    width = len(head)
    if width > MAX_COLUMNS:
        raise FieldBookError(msg("limit.columns", n=width, limit=MAX_COLUMNS), source=source)
    data, numbers = [], []
    for n, r in zip(lines[1:], rows[1:], strict=True):
        if not "".join(r).strip():
            continue
        if len(r) > width and any(c.strip() for c in r[width:]):
            raise FieldBookError(msg("read.row_width", line=n, n=len(r), width=width),
                                 source=source)
        data.append((r + [""] * (width - len(r)))[:width] if len(r) != width else r)
        numbers.append(n)
    return table_to_fieldbook(RawTable(head, data), meta, source, numbers, plates)


def read_csv(path: StrPath) -> FieldBook:
    return read_csv_text(_decode(read_limited(path)), str(path))


def _sheet_rows(ws: ReadOnlyWorksheet, path: Path) -> list[tuple[int, tuple]]:
    """(sheet row number, values) of the non-empty rows, at most MAX_COLUMNS wide. The sheet's
    own stated dimension is ignored: a 5 KB file that claims XFD1048576 would be padded to 17
    billion cells."""
    ws.reset_dimensions()
    out, blank = [], None
    for n, row in enumerate(ws.iter_rows(max_col=MAX_COLUMNS, values_only=True), start=1):
        if n > MAX_ROWS + 1:
            raise FieldBookError(msg("limit.sheet_rows", sheet=ws.title, limit=MAX_ROWS),
                                 source=str(path))
        if row is blank:  # openpyxl gives one tuple for every missing row: skip it at once
            continue
        if row.count(None) == len(row):
            blank = row
        elif any(v is not None and _cell_text(v).strip() for v in row):
            out.append((n, row))
    return out


def read_xlsx(path: StrPath) -> FieldBook:
    """The first sheet is the table; an optional sheet 'project' holds key/value rows."""
    path = Path(path)
    regular_file(path)
    check_workbook(path)
    from openpyxl import load_workbook

    try:
        wb = load_workbook(path, read_only=True, data_only=True)
    except Exception as exc:  # openpyxl raises many kinds for a broken file
        raise FieldBookError(msg("read.not_xlsx", kind=type(exc).__name__),
                             source=str(path)) from None
    try:
        names = wb.sheetnames
        table_name = next((n for n in names if n.lower() != "project"), None)
        if table_name is None:
            raise FieldBookError(msg("read.no_sheet"), source=str(path))
        try:
            rows = _sheet_rows(wb[table_name], path)
            meta_rows = [nr for n in names if n.lower() == "project"
                         for nr in _sheet_rows(wb[n], path)]
        except FieldBookError:
            raise
        except Exception as exc:  # a broken sheet inside a good zip
            raise FieldBookError(msg("read.not_xlsx", kind=type(exc).__name__),
                                 source=str(path)) from None
    finally:
        wb.close()
    if not rows:
        raise FieldBookError(msg("read.empty_sheet"), source=str(path))
    head_row = rows[0][1]
    width = max((j + 1 for j, v in enumerate(head_row) if _cell_text(v).strip()), default=0)
    head = [_cell_text(c).strip() for c in head_row[:width]]
    data = [list(r[:width]) for _, r in rows[1:]]
    raw = RawTable(head, data)
    meta, plates = {}, []
    for n, row in meta_rows:
        if len(row) >= 2 and _cell_text(row[0]):
            key, value = _cell_text(row[0]), _cell_text(row[1])
            if plate_key(key):
                plates.append((key, value, n))
            else:
                meta[key] = value
    return table_to_fieldbook(raw, meta, str(path), [n for n, _ in rows[1:]], plates)


def wide_table(fb: FieldBook) -> pd.DataFrame:
    """The field book as one table, a row per point name (the CSV layout)."""
    import pandas as pd

    order, rows = [], {}
    for st, t in fb.stations.items():
        # pixel columns only for a plate measured on its scan
        pixels = any(_cell_text(v).strip() for c in PIXEL_COLUMNS if c in t
                     for v in t.cells(c))
        for r in t.records():
            name = _cell_text(r["point"])
            if name not in rows:
                order.append(name)
                rows[name] = {"point": name}
            for c in TEXT_COLUMNS[1:]:
                rows[name][f"{COLUMN_NAMES.get(c, c)}_{st}"] = _cell_text(r[c])
            rows[name][f"use_{st}"] = "1" if r["use"] else "0"
            if pixels:
                for c in PIXEL_COLUMNS:
                    rows[name][f"{c}_{st}"] = _cell_text(r.get(c, ""))
    for r in fb.objects.table.records():  # control points by coordinates
        name = _cell_text(r["point"])
        if name not in rows:
            order.append(name)
            rows[name] = {"point": name}
        rows[name].update({c: _cell_text(r[c]) for c in objects_keys.COORDINATES})
    return pd.DataFrame([rows[n] for n in order]).fillna("")


def write_csv(fb: FieldBook, path: str | Path) -> None:
    """The field book as a wide CSV with ``# key: value`` lines above it (§3)."""
    buf = _io.StringIO()
    for st, f in fb.focal.items():
        buf.write(f"# focal_{st}: {f}\n")
    for k in (f.name for f in fields(Settings)):  # every setting: a new one is never lost
        buf.write(f"# {k}: {getattr(fb.settings, k)}\n")
    for k, v in fb.meta.items():
        if v:
            buf.write(f"# {k}: {v}\n")
    for k, v in plate_lines(fb.plates):
        buf.write(f"# {k}: {v}\n")
    for k, v in fb.objects.keys.items():
        if str(v).strip():
            buf.write(f"# {k}: {v}\n")
    table = wide_table(fb)  # names that a spreadsheet would run as formulas quoted
    if "point" in table.columns:
        table["point"] = [csv_name(v) if isinstance(v, str) else v for v in table["point"]]
    table.to_csv(buf, index=False, lineterminator="\n")
    atomic.write_text(path, buf.getvalue())


def load(path: StrPath) -> FieldBook:
    """Read a field book or a project by its suffix.

    Parameters
    ----------
    path : str or path-like
        A ``.csv`` or ``.xlsx`` field book, or a ``.phototheo`` project: a regular file (never
        a FIFO or a device) of at most ``MAX_INPUT_BYTES``.

    Returns
    -------
    FieldBook
        The cells as typed (text, never converted), the header's settings, plates and
        stations; ``ignored`` lists what reading did not know (an unknown key or column).

    Raises
    ------
    FieldBookError
        Naming the file, and the line, point and column where one is at fault.
    """
    p = Path(path)
    if not p.exists():
        raise FieldBookError(msg("read.no_file"), source=str(p))
    if p.is_dir():  # before the suffix: a folder has none, and "unknown kind" misleads
        raise FieldBookError(msg("read.folder"), source=str(p))
    suffix = p.suffix.lower()
    if suffix in (PROJECT_SUFFIX, ".json"):
        return read_project(p)
    if suffix in (".xlsx", ".xlsm"):
        return read_xlsx(p)
    if suffix in (".csv", ".txt", ".tsv"):
        return read_csv(p)
    raise FieldBookError(msg("read.suffix", suffix=printable(suffix), project=PROJECT_SUFFIX),
                         source=str(p))
