"""A JSON writer for documents whose long lists of objects are held as columns.

``json.dumps`` of the §9 solution of a 100 000-point book spent 2.5 s in the encoder and 1.2 s
building the 300 000 point dicts it encodes. Here such a list is a ``Records`` (keys and one
column per key) and ``dumps`` writes it column by column — each column's cells made text at once
(floats as ``float.__repr__`` writes them, as the C encoder does; orjson makes most of that text,
see ``REPRS``), each row put together by one ``%``-template — and gives, byte for byte, what
``json.dumps(plain(doc), ensure_ascii=False, allow_nan=False)`` gives. Everything that is not a
``Records`` is left to ``json.dumps`` itself.
"""

from __future__ import annotations

import itertools
import json
from collections.abc import Iterator, Sequence
from json.encoder import encode_basestring
from typing import Any

import numpy as np

#: The command line's options (§8): UTF-8 text as is, never NaN or Infinity.
OPTIONS: dict[str, Any] = {"ensure_ascii": False, "allow_nan": False}
#: Rows made text at a time: each column's cell strings are held for this many rows only.
CHUNK = 8192


class Records:
    """A list of JSON objects held as columns: row ``i`` is ``{keys[j]: columns[j][i]}``.

    A column is a float array (a JSON number, ``null`` where not finite), a bool array, a
    nested ``Records`` of as many rows (an object per row), or a list of plain values (as
    ``json.dumps`` writes them; all-``str`` lists take a fast path). ``present`` names keys that a
    row may leave out, with a bool array that is True where the row has the key; the first key
    is in every row (a left-out key takes its separator with it, ", " before it)."""

    __slots__ = ("columns", "keys", "n", "present")

    def __init__(self, keys: Sequence[str], columns: Sequence[Any],
                 present: dict[str, np.ndarray] | None = None, n: int | None = None) -> None:
        self.keys = tuple(keys)
        self.columns = list(columns)
        if len(self.keys) != len(self.columns):
            raise ValueError(f"{len(self.keys)} keys for {len(self.columns)} columns")
        lengths = {len(c) for c in self.columns}
        if n is None:
            if not lengths:
                raise ValueError("Records without columns need n, the number of rows")
            n = next(iter(lengths))
        if lengths - {n}:
            raise ValueError(f"columns of {sorted(lengths)} rows, not {n}")
        self.n = n
        self.present = {k: np.asarray(m, dtype=bool) for k, m in (present or {}).items()}
        for k, m in self.present.items():
            if k not in self.keys or len(m) != n:
                raise ValueError(f"present[{k!r}] is not a key's mask of {n} rows")
        if self.keys and self.keys[0] in self.present:
            raise ValueError(f"the first key {self.keys[0]!r} must be in every row")

    def __len__(self) -> int:
        return self.n

    def to_list(self) -> list[dict]:
        """The rows as plain dicts (what ``json.loads`` of ``dumps`` would give back)."""
        cols = [_plain_column(c) for c in self.columns]
        if not self.keys:
            return [{} for _ in range(self.n)]
        rows = [dict(zip(self.keys, row, strict=True)) for row in zip(*cols, strict=True)]
        for k, m in self.present.items():  # a key left out of a row: the others keep their order
            for i in np.flatnonzero(~m).tolist():
                del rows[i][k]
        return rows


def _plain_column(c: Any) -> list:
    if isinstance(c, Records):
        return c.to_list()
    if isinstance(c, np.ndarray):
        out = c.tolist()
        if c.dtype.kind == "f":
            for i in np.flatnonzero(~np.isfinite(c)).tolist():
                out[i] = None
        return out
    return list(c)


def plain(doc: Any) -> Any:
    """``doc`` with every ``Records`` made a list of dicts (dicts, lists and tuples rebuilt)."""
    if isinstance(doc, Records):
        return doc.to_list()
    if isinstance(doc, dict):
        return {k: plain(v) for k, v in doc.items()}
    if isinstance(doc, list | tuple):
        return [plain(v) for v in doc]
    return doc


def _holds(doc: Any) -> bool:
    if isinstance(doc, Records):
        return True
    if isinstance(doc, dict):
        return any(_holds(v) for v in doc.values())
    if isinstance(doc, list | tuple):
        return any(_holds(v) for v in doc)
    return False


def _cell(v: Any) -> str:
    if type(v) is str:
        return encode_basestring(v)
    return json.dumps(v, **OPTIONS)


_BOOL = ("false", "true")


def _cells(c: Any, lo: int, hi: int) -> list[str]:
    """Rows ``lo:hi`` of one column as JSON text, one string per cell."""
    if isinstance(c, Records):
        return _rows(c, lo, hi)
    if isinstance(c, np.ndarray):
        part = c[lo:hi]
        if part.dtype.kind == "f":
            return _float_cells(part)
        if part.dtype.kind == "b":
            return list(map(_BOOL.__getitem__, part.tolist()))
        return [_cell(v) for v in part.tolist()]
    part = c[lo:hi]
    if all(type(v) is str for v in part):
        return list(map(encode_basestring, part))
    return [_cell(v) for v in part]


def _orjson_reprs() -> Any:
    """orjson's float text where it is ``float.__repr__``'s, or None.

    ``float.__repr__`` (David Gay's shortest digits) costs 0.6 µs a number, 1.6 s of the
    2.7 million in a 100 000-point solution; orjson (Ryu) writes the same shortest, correctly
    rounded digits ten times faster, in the same decimal form from 1e-4 to 1e16 (below it the
    forms differ: orjson 0.00001 and 1e-7, repr 1e-05 and 1e-07, so those go through repr). A
    version of orjson that writes any of the probes otherwise is not used."""
    try:
        import orjson
    except ImportError:
        return None
    option = orjson.OPT_SERIALIZE_NUMPY

    def reprs(a: np.ndarray) -> list[str]:
        text = orjson.dumps(np.ascontiguousarray(a, dtype=np.float64), option=option)
        return text[1:-1].decode().split(",") if len(a) else []

    probe = np.array([1e-4, 1.0000000000000002e-4, 0.00012, 0.1, 1 / 3, 2.0, -2.5, 100.0,
                      123456.789, 1e15, 9999999999999998.0, 0.0, -0.0, 5e-4,
                      190.12, 2 ** 52 + 0.5, 0.30000000000000004])
    return reprs if reprs(probe) == list(map(float.__repr__, probe.tolist())) else None


#: Cell texts of a float array fast, or None (then ``float.__repr__`` of every cell).
REPRS = _orjson_reprs()


def _float_cells(part: np.ndarray) -> list[str]:
    finite = np.isfinite(part)
    if REPRS is None:
        out = list(map(float.__repr__, part.tolist()))
    else:
        with np.errstate(invalid="ignore"):
            a = np.abs(part)
            other = finite & (a != 0) & ((a < 1e-4) | (a >= 1e16))
        if 2 * np.count_nonzero(other) > len(part):  # mostly outside it (σ in mm: ~1e-5)
            out = list(map(float.__repr__, part.tolist()))
        else:
            out = REPRS(part)
            _put(out, other, map(float.__repr__, part[other].tolist()))
    _put(out, ~finite, itertools.repeat("null"))
    return out


def _put(out: list[str], where: np.ndarray, texts: Iterator[str]) -> None:
    for i, text in zip(np.flatnonzero(where).tolist(), texts, strict=False):
        out[i] = text


def _template(rec: Records) -> str:
    """One row's ``%``-template: a key that may be left out has its ``, "key": `` in the cell."""
    out = []
    for j, k in enumerate(rec.keys):
        if k in rec.present:
            out.append("%s")
        else:
            out.append(("" if j == 0 else ", ") + _key(k).replace("%", "%%") + ": %s")
    return "{" + "".join(out) + "}"


def _rows(rec: Records, lo: int, hi: int) -> list[str]:
    """Rows ``lo:hi`` of ``rec`` as JSON objects, one string per row."""
    if not rec.keys:
        return ["{}"] * (hi - lo)
    cells = [_cells(c, lo, hi) for c in rec.columns]
    for j, k in enumerate(rec.keys):
        if k in rec.present:
            head = ", " + _key(k) + ": "
            col = cells[j]
            for i, has in enumerate(rec.present[k][lo:hi].tolist()):
                col[i] = head + col[i] if has else ""
    template = _template(rec)
    return [template % row for row in zip(*cells, strict=True)]


def _key(k: Any) -> str:
    if type(k) is str:
        return encode_basestring(k)
    return json.dumps({k: 0}, **OPTIONS)[1:-4]  # json's own text for an int, float, bool key


def _records(rec: Records) -> Iterator[str]:
    if not rec.n:
        yield "[]"
        return
    yield "["
    for lo in range(0, rec.n, CHUNK):
        if lo:
            yield ", "
        yield ", ".join(_rows(rec, lo, min(lo + CHUNK, rec.n)))
    yield "]"


def iterencode(doc: Any) -> Iterator[str]:
    """The JSON text of ``doc`` in pieces (``dumps`` is their join)."""
    if isinstance(doc, Records):
        yield from _records(doc)
    elif not _holds(doc):
        yield json.dumps(doc, **OPTIONS)
    elif isinstance(doc, dict):
        yield "{"
        for i, (k, v) in enumerate(doc.items()):
            yield ("" if i == 0 else ", ") + _key(k) + ": "
            yield from iterencode(v)
        yield "}"
    else:  # a list or tuple
        yield "["
        for i, v in enumerate(doc):
            if i:
                yield ", "
            yield from iterencode(v)
        yield "]"


def dumps(doc: Any) -> str:
    """``json.dumps(plain(doc), ensure_ascii=False, allow_nan=False)``, byte for byte."""
    return "".join(iterencode(doc))
