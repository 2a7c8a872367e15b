"""A table as a file holds it (header names, rows of text) made a ``FieldBook``: the column
names and their aliases, the ``# key: value`` header lines, and the notices of what is not known.

The CSV and XLSX readers (``core.run.io``) each make a ``RawTable`` and leave the rest to this
module, so both read a book alike. Every cell stays text.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from typing import TYPE_CHECKING

from core.base.errors import FieldBookError, printable, quote
from core.base.messages import Msg, message_of, msg
from core.base.vocab import COLUMN_NAMES, DEFAULT_FOCAL
from core.book import stations as objects_keys
from core.book.cells import parse_use
from core.book.fieldbook import (
    PIXEL_COLUMNS,
    STATIONS,
    TEXT_COLUMNS,
    FieldBook,
    Settings,
    empty_table,
)
from core.book.plate import PLATE_HINTS, PLATE_KEYS, apply_plate_lines
from core.book.rows import BookRows
from core.run.io_values import _SETTING_KEYS, _cell_text, _Invalid, _setting_value, focal_value

if TYPE_CHECKING:
    pass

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


ROWS_AT_ONCE = 20_000  # rows of a CSV read or turned by one call (about 10 ms)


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
        t.set_column("point", _kept(point, subset))  # set_column keeps a copy
        for c, values in texts.items():
            t.set_column(c, _kept(values, subset))
        if "use" in cols:
            try:
                t.set_column("use", [_USE.get(v) if type(v) is str and v in _USE else parse_use(v)
                            for v in _kept(column(cols["use"]), subset)])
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
    book.table = BookRows({k: [v[i] for i in keep] for k, v in data.items()})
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
            elif re.fullmatch(r"[a-z_]\w*", k):  # a key, not a comment with a colon in it
                fb.ignored.append(_unknown_key(key))
        except _Invalid as exc:
            raise FieldBookError(msg("read.header_invalid", key=printable(key), value=quote(value),
                                     reason=message_of(exc)), source=source) from None
        except ValueError:
            raise FieldBookError(msg("read.header_value", key=printable(key), value=quote(value)),
                                 source=source) from None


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
