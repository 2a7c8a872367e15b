"""Reading and writing field books: CSV and XLSX (the project file is ``core.project_file``,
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
from collections.abc import Sequence
from dataclasses import fields
from pathlib import Path
from typing import TYPE_CHECKING

from . import atomic
from . import stations as objects_keys
from .csv_cells import csv_name
from .errors import FieldBookError, printable, quote
from .fieldbook import (
    PIXEL_COLUMNS,
    STATIONS,
    TEXT_COLUMNS,
    FieldBook,
    Settings,
    empty_table,
    parse_use,
)
from .hints import StrPath
from .io_values import _SETTING_KEYS, _cell_text, _Invalid, _setting_value, focal_value
from .limits import (
    MAX_COLUMNS,
    MAX_ROWS,
    check_workbook,
    read_limited,
    regular_file,
)
from .messages import Msg, message_of, msg
from .plate import PLATE_HINTS, PLATE_KEYS, apply_plate_lines, plate_key, plate_lines
from .project_file import (  # noqa: F401 — the project file is part of io's public face
    PROJECT_FORMAT,
    PROJECT_VERSION,
    READABLE_VERSIONS,
    project_from_json,
    project_to_json,
    read_project,
    save_project,
)
from .table import Table
from .vocab import COLUMN_NAMES, DEFAULT_FOCAL, PROJECT_SUFFIX

if TYPE_CHECKING:
    import pandas as pd
    from openpyxl.worksheet._read_only import ReadOnlyWorksheet

_ALIASES = {"lambda": "lam", "lam": "lam", "λ": "lam", "beta": "beta", "β": "beta",
            "x": "x", "z": "z", "use": "use", "used": "use", "u": "u", "v": "v"}
_META_KEYS = {"name", "operator", "date", "camera", "notes"}


def _column_key(name: str) -> tuple[str, str] | None:
    """'lambda_L' → ('lam', 'L'); 'point' → ('point', ''); anything else → None."""
    n = str(name).strip()
    if n.lower() in ("point", "pt", "точка", "name"):
        return "point", ""
    m = re.match(r"^(.+?)[_ ]?([LR])$", n)
    if m and m.group(1).lower() in _ALIASES:
        return _ALIASES[m.group(1).lower()], m.group(2)
    return None


def _kept(values: Sequence, keep: list[int] | None) -> Sequence:
    return values if keep is None else [values[i] for i in keep]


_USE = {"1": True, "0": False}  # how the program writes it; anything else via parse_use
_FIELD_NAMES = {c: COLUMN_NAMES.get(c, c) for c in ("lam", "beta", "x", "z", "u", "v", "use")}


def _transposed(rows: list, width: int) -> list[list]:
    """The columns of equally long rows, ``ROWS_AT_ONCE`` rows at a time: one zip of a million
    rows keeps Python's lock for seconds (a window reading on a worker cannot repaint)."""
    cols: list[list] = [[] for _ in range(width)]
    for start in range(0, len(rows), ROWS_AT_ONCE):
        for col, part in zip(cols, zip(*rows[start:start + ROWS_AT_ONCE], strict=True),
                             strict=True):
            col += part
    return cols


class RawTable:
    """A file's table as read, cells by column position: its names may repeat (a second column
    for one field is an error that names both) and a spreadsheet row may be short."""

    def __init__(self, head: list[str], rows: list) -> None:
        self.columns, self._rows = list(head), rows
        width = len(self.columns)
        self._cols = _transposed(rows, width) if all(len(r) == width for r in rows) else None

    def __len__(self) -> int:
        return len(self._rows)

    def column(self, j: int) -> Sequence:
        """Column ``j``'s cells (read only: the readers make their own lists of them)."""
        if self._cols is not None:
            return self._cols[j]
        return [r[j] if j < len(r) else None for r in self._rows]


def table_to_fieldbook(raw: RawTable, meta_lines: dict | None = None,
                       source: str = "", lines: list[int] | None = None,
                       plate_meta: list | None = None) -> FieldBook:
    """A wide table (point, lambda_L, beta_L, x_L, z_L, …) into a FieldBook; ``lines`` are the
    file's line numbers of the rows, so that messages can name them; ``plate_meta`` the
    (key, value, line) of the plate keys (§9), which may repeat."""
    names = [str(c) for c in raw.columns]
    where: dict[tuple, int] = {}  # column key → its position; a second column for one field
    for j, name in enumerate(names):  # is an error naming both (X_L beside x_L silently won)
        k = _column_key(name)
        if k is None:
            continue
        if k in where:
            what = msg("read.the_point_name") if k[0] == "point" else \
                msg("read.field_of_station", field=_FIELD_NAMES[k[0]], station=k[1])
            raise FieldBookError(msg("read.columns_twice", first=printable(names[where[k]]),
                                     second=printable(name), what=what), source=source)
        where[k] = j
    if ("point", "") not in where:
        shown = printable(", ".join(names))
        raise FieldBookError(msg("read.no_point_column", columns=shown), source=source)

    def column(j: int) -> Sequence:
        return raw.column(j)

    point = [_cell_text(v).strip() for v in column(where["point", ""])]
    by_coordinates = any(objects_keys.coordinate_column(name) for name in names)
    unknown = [n for n in names if n.strip() and _column_key(n) is None
               and objects_keys.coordinate_column(n) is None]
    stations, source_lines = {}, {}
    for st in STATIONS:
        cols = {k[0]: j for k, j in where.items() if k[1] == st}
        if not cols:
            continue
        missing = [c for c in ("lam", "beta", "x", "z") if c not in cols]
        if "u" in cols and "v" in cols and set(missing) <= {"x", "z", "lam", "beta"}:
            missing = [c for c in missing if c in ("lam", "beta")]  # u, v stand for x, z (§9)
        if by_coordinates and set(missing) <= {"lam", "beta"}:
            missing = []  # λ, β computed from E, N, H, or a new point (§10): the classic case
        if missing:
            names_ = ", ".join(f"{m if m != 'lam' else 'lambda'}_{st}" for m in missing)
            error = FieldBookError(msg("read.station_columns", station=st, columns=names_),
                                   source=source)
            error.notes = [_unknown_column(n) for n in unknown]  # the likely typo
            raise error
        texts = {c: [v if type(v) is str else _cell_text(v) for v in column(cols[c])]
                 for c in (*TEXT_COLUMNS[1:], *PIXEL_COLUMNS) if c in cols}
        # A point the other station saw but this one did not is an empty row here, not an error.
        keep = [i for i, cells in enumerate(zip(*texts.values(), strict=True))
                if "".join(cells).strip()]
        subset = keep if len(keep) < len(point) else None  # None: every row

        t = empty_table(len(keep))
        t["point"] = _kept(point, subset)  # Table's setter keeps a copy
        for c, values in texts.items():
            t[c] = _kept(values, subset)
        if "use" in cols:
            try:
                t["use"] = [_USE.get(v) if type(v) is str and v in _USE else parse_use(v)
                            for v in _kept(column(cols["use"]), subset)]
            except ValueError as exc:
                raise FieldBookError(msg("read.use_column", station=st, reason=message_of(exc)),
                                     source=source) from None
        stations[st] = t
        if lines is not None:
            source_lines[st] = [lines[i] for i in keep]
    coords = _coordinates(raw, point, lines)
    if not stations and not len(coords.table):
        raise FieldBookError(msg("read.no_stations"), source=source)
    fb = FieldBook(stations, {s: DEFAULT_FOCAL for s in stations}, Settings(), {},
                   source_lines=source_lines, objects=coords)
    fb.ignored.extend(_unknown_column(n) for n in unknown)
    _apply_meta(fb, meta_lines or {}, source)
    fb.plates = apply_plate_lines(plate_meta or [], source)
    return fb


def _coordinates(raw: RawTable, point: list,
                 lines: list[int] | None) -> objects_keys.ObjectBook:
    """Columns E, N, H (control points by coordinates, §10): the rows that give any."""
    cols: dict[str, int] = {}
    for j, name in enumerate(raw.columns):
        c = objects_keys.coordinate_column(name)
        if c is None:
            continue
        if c in cols:
            raise FieldBookError(msg("read.columns_twice", first=printable(raw.columns[cols[c]]),
                                     second=printable(name), what=c))
        cols[c] = j
    book = objects_keys.ObjectBook()
    if not cols:
        return book
    n = len(raw)
    data = {"point": list(point)}
    for c in objects_keys.COORDINATES:
        data[c] = ([_cell_text(v).strip() for v in raw.column(cols[c])] if c in cols
                   else [""] * n)
    keep = [i for i in range(n) if any(data[c][i] for c in objects_keys.COORDINATES)]
    book.table = Table({k: [v[i] for i in keep] for k, v in data.items()})
    book.lines = [lines[i] for i in keep] if lines is not None else []
    return book


def _apply_meta(fb: FieldBook, meta: dict, source: str) -> None:
    """``# key: value`` lines above a CSV table: focal lengths, settings and the project's name."""
    for key, value in meta.items():
        k = key.strip().lower()
        try:
            if k in ("focal", "f"):
                fb.focal = {s: focal_value(value) for s in fb.stations}
            elif k in ("focal_l", "focal_r"):
                fb.focal[k[-1].upper()] = focal_value(value)
            elif k in _SETTING_KEYS:
                setattr(fb.settings, k, _setting_value(k, value))
                fb.stated.add(k)
            elif k in _META_KEYS:
                fb.meta[k] = str(value).strip()
            elif (name := objects_keys.canonical_key(k)) is not None:  # §10, checked later
                fb.objects.keys[name] = str(value).strip()
            elif k in _HINT_KEYS:
                pass  # the fiducial finder's hints (§12): it reads them from the text
            elif re.fullmatch(r"[a-z_]\w*", k):  # a key, not a comment with a colon in it
                fb.ignored.append(_unknown_key(key))
        except _Invalid as exc:
            raise FieldBookError(msg("read.header_invalid", key=printable(key), value=quote(value),
                                     reason=message_of(exc)), source=source) from None
        except ValueError:
            raise FieldBookError(msg("read.header_value", key=printable(key), value=quote(value)),
                                 source=source) from None


_HINT_KEYS = {f"{h}_{s}".lower() for h in PLATE_HINTS for s in STATIONS}


def _unknown_key(key: str) -> Msg:
    """A header key the program does not know (a typo, or a newer program's setting): said,
    with the known key it most resembles."""
    known = ["focal", "focal_L", "focal_R", *sorted(_SETTING_KEYS), *sorted(_META_KEYS),
             *objects_keys.KEYS,
             *(f"{k}_{s}" for k in (*PLATE_KEYS, *PLATE_HINTS) for s in STATIONS)]
    return _unknown("read.unknown_key", key=key, known=known)


def _unknown_column(name: str) -> Msg:
    """A column the program does not read (a typo such as uu_L, or a note): said, with the
    column it most resembles among those a field book has."""
    known = ["point", *(f"{'lambda' if f == 'lam' else f}_{s}" for f in _FIELD_NAMES
                        for s in STATIONS), *objects_keys.COORDINATES]
    return _unknown("read.unknown_column", column=name, known=known)


def _unknown(code: str, known: list[str], **name: str) -> Msg:
    """``code`` naming the one thing not known, with ``code_like`` when it resembles one of
    ``known`` (a typo: 'modle' for 'model')."""
    import difflib

    ((arg, value),) = name.items()
    value = value.strip()
    like = difflib.get_close_matches(value, known, n=1, cutoff=0.75)
    if like:
        return msg(f"{code}_like", **{arg: printable(value)}, like=like[0])
    return msg(code, **{arg: printable(value)})


def _decode(data: bytes) -> str:
    for enc in ("utf-8-sig", "cp1251"):
        try:
            return data.decode(enc)
        except UnicodeDecodeError:
            continue
    return data.decode("latin-1")


_LINE_BREAK = re.compile(r"\r\n|\r|\n")
ROWS_AT_ONCE = 20_000  # rows of a CSV read by one call (about 10 ms)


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
        pixels = any(_cell_text(v).strip() for c in PIXEL_COLUMNS if c in t for v in t[c])
        for r in t.to_dict("records"):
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
    for r in fb.objects.table.to_dict("records"):  # control points by coordinates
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
    """Any field book or project by its suffix; only a regular file (never a FIFO or a device),
    and at most ``MAX_INPUT_BYTES``."""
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
