"""A table of named columns: what the field book and the results need of a DataFrame, no more.

The window opens on the bundled example without pandas: its import was a seventh of a cold
start (0.14 s of about 1 s) and every cell the tables painted went through ``DataFrame.at``.
A ``Table`` keeps each column as a Python list (typed text, ``use`` as bools) or, for results,
as the solver's numpy array, without copying it. The part of the DataFrame interface the
program uses is kept with the same meaning — ``t[c]``, ``c in t``, ``len(t)``, ``t.at[r, c]``,
``t.iat[r, j]``, ``t.iloc[a:b]``, ``t.copy()``, ``to_dict`` — so that code reads as it did;
rows are always numbered 0 … n − 1. ``to_frame`` gives a DataFrame for what needs pandas
(spreadsheets, tests comparing frames); ``Table(frame)`` takes one.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    import pandas as pd


def _plain(v: object) -> object:
    return v.to_numpy() if isinstance(v, Column) else v


def _row(t: Table, r: int) -> int:
    """A row number as pandas' RangeIndex takes it: no negative counting from the end."""
    if not 0 <= r < t._n:
        raise KeyError(r)
    return r


def _values(v: Any, n: int | None) -> list | np.ndarray:
    """A column's storage: a numpy array kept as it is, anything else as a new list."""
    if isinstance(v, np.ndarray):
        out: list | np.ndarray = v
    elif isinstance(v, Column):
        out = list(v._v) if not isinstance(v._v, np.ndarray) else v._v.copy()
    elif isinstance(v, (str, bytes)) or not isinstance(v, Iterable):
        if n is None:
            raise ValueError("a single value needs a table with rows to fill")
        out = [v] * n
    elif hasattr(v, "to_numpy") and hasattr(v, "dtype"):  # a pandas Series or Index
        kind = v.dtype.kind
        out = v.to_numpy().tolist() if kind == "b" else \
            v.to_numpy(copy=True) if kind in "fiu" else list(v)
    else:
        out = list(v)
    if n is not None and len(out) != n:
        raise ValueError(f"a column of {len(out)} values for a table of {n} rows")
    return out


class _ColumnIndexer:
    __slots__ = ("_v",)

    def __init__(self, values: list | np.ndarray) -> None:
        self._v = values

    def __getitem__(self, i: int) -> Any:
        return self._v[i]

    def __setitem__(self, i: int, value: Any) -> None:
        self._v[i] = value


class Column(Sequence):
    """One column of a ``Table``, by position (``c[i]``, ``c.iat[i]``); writes go to the table."""

    __slots__ = ("_v", "name")

    def __init__(self, values: list | np.ndarray, name: str = "") -> None:
        self._v, self.name = values, name

    def __len__(self) -> int:
        return len(self._v)

    def __iter__(self) -> Iterator:
        return iter(self._v.tolist() if isinstance(self._v, np.ndarray) else self._v)

    def __getitem__(self, i: Any) -> Any:
        if isinstance(i, slice):
            return Column(self._v[i], self.name)
        return self._v[i]

    @property
    def iat(self) -> _ColumnIndexer:
        return _ColumnIndexer(self._v)

    iloc = iat

    def tolist(self) -> list:
        return self._v.tolist() if isinstance(self._v, np.ndarray) else list(self._v)

    def astype(self, dtype: Any) -> Column:
        """A new column of the values as ``dtype`` (``str``: each value's text)."""
        if dtype is str:
            return Column(np.array([str(v) for v in self], dtype=object), self.name)
        return Column(self.to_numpy().astype(dtype), self.name)

    def __invert__(self) -> np.ndarray:
        return ~self.to_numpy(bool)

    # As a pandas Series: a comparison is one per cell (a bare ``==`` giving one False for a
    # whole column would select nothing, silently).
    def __eq__(self, other: object) -> np.ndarray:  # type: ignore[override]
        return np.asarray(self.to_numpy() == _plain(other), dtype=bool)

    def __ne__(self, other: object) -> np.ndarray:  # type: ignore[override]
        return ~self.__eq__(other)

    __hash__ = None  # type: ignore[assignment]

    def all(self) -> bool:
        return bool(np.all(self.to_numpy(bool)))

    def any(self) -> bool:
        return bool(np.any(self.to_numpy(bool)))

    def to_numpy(self, dtype: Any = None) -> np.ndarray:
        if isinstance(self._v, np.ndarray):
            return self._v if dtype is None else self._v.astype(dtype, copy=False)
        if dtype is None:
            kinds = {type(v) for v in self._v}
            return np.array(self._v, dtype=bool if kinds == {bool} else object)
        return np.array(self._v, dtype=dtype)

    def __array__(self, dtype: Any = None, copy: bool | None = None) -> np.ndarray:
        return self.to_numpy(dtype)

    def __repr__(self) -> str:
        return f"Column({self.name!r}, {self.tolist()!r})"


class _Cells:
    """``t.at[row, column name]``, or with ``by_number`` ``t.iat[row, column number]``."""

    __slots__ = ("_by_number", "_t")

    def __init__(self, t: Table, by_number: bool) -> None:
        self._t, self._by_number = t, by_number

    def _where(self, key: tuple[int, Any]) -> tuple[str, int]:
        r, c = key
        return (self._t.columns[c] if self._by_number else c), _row(self._t, r)

    def __getitem__(self, key: tuple[int, Any]) -> Any:
        c, r = self._where(key)
        return self._t._cols[c][r]

    def __setitem__(self, key: tuple[int, Any], value: Any) -> None:
        c, r = self._where(key)
        if c not in self._t._cols:  # as pandas: a new column, empty text elsewhere
            self._t._cols[c] = [""] * self._t._n
        self._t._cols[c][r] = value


class _Iloc:
    """``t.iloc[a:b]`` (a new table of those rows) or ``t.iloc[i]`` (row i as a dict)."""

    __slots__ = ("_t",)

    def __init__(self, t: Table) -> None:
        self._t = t

    def __getitem__(self, key: int | slice | Sequence[int]) -> Any:
        if isinstance(key, (int, np.integer)):
            return self._t.row(int(key))
        return self._t.take(key)


class Table:
    """Named columns of equal length; see the module's docstring."""

    __slots__ = ("_cols", "_n")

    def __init__(self, data: Any = None,
                 columns: Iterable[str] | None = None) -> None:
        self._cols: dict[str, list | np.ndarray] = {}
        self._n = 0
        if data is not None and hasattr(data, "to_dict") and hasattr(data, "iloc"):
            data = {str(c): data[c] for c in data.columns}  # a DataFrame
        n: int | None = None  # the first column's length: every other must have it
        for c, v in (data or {}).items():
            self._cols[str(c)] = _values(v, n)
            n = len(self._cols[str(c)])
        self._n = n or 0
        for c in columns or ():
            self._cols.setdefault(str(c), [""] * self._n)

    # -- the DataFrame face ------------------------------------------------------------------
    def __len__(self) -> int:
        return self._n

    def __contains__(self, column: object) -> bool:
        return column in self._cols

    def __iter__(self) -> Iterator[str]:
        return iter(list(self._cols))

    def __getitem__(self, column: str | Any) -> Any:
        if isinstance(column, str):
            return Column(self._cols[column], column)
        mask = np.asarray(column)  # t[mask]: the rows where it is True, as pandas
        if mask.dtype != bool or mask.shape != (self._n,):
            raise KeyError(column)
        return self.take(np.flatnonzero(mask).tolist())

    def __setitem__(self, column: str, values: Any) -> None:
        n = self._n if self._cols or not isinstance(values, Iterable) \
            or isinstance(values, str) else None
        v = _values(values, n)
        if not self._cols:
            self._n = len(v)
        self._cols[column] = v

    def insert(self, loc: int, column: str, values: Any) -> None:
        """A new column at position ``loc`` (``DataFrame.insert``)."""
        v = _values(values, self._n)
        items = list(self._cols.items())
        items.insert(loc, (column, v))
        self._cols = dict(items)

    def __delitem__(self, column: str) -> None:
        del self._cols[column]

    @property
    def columns(self) -> list[str]:
        return list(self._cols)

    @property
    def index(self) -> range:
        return range(self._n)

    @property
    def shape(self) -> tuple[int, int]:
        return self._n, len(self._cols)

    @property
    def empty(self) -> bool:
        return self._n == 0 or not self._cols

    @property
    def at(self) -> _Cells:
        return _Cells(self, by_number=False)

    loc = at  # scalar access only: rows are their numbers

    @property
    def iat(self) -> _Cells:
        return _Cells(self, by_number=True)

    @property
    def iloc(self) -> _Iloc:
        return _Iloc(self)

    def take(self, rows: slice | Sequence[int]) -> Table:
        """A new table of those rows (a slice or row numbers), renumbered from 0."""
        out = Table()
        if isinstance(rows, slice):  # a list's slice is a new list: copied once, not twice
            out._cols = {c: v[rows] if isinstance(v, list) else v[rows].copy()
                         if isinstance(v, np.ndarray) else list(v[rows])
                         for c, v in self._cols.items()}
            out._n = len(range(self._n)[rows])
            return out
        idx = [int(i) for i in rows]
        picked = {c: v[idx] if isinstance(v, np.ndarray) else [v[i] for i in idx]
                  for c, v in self._cols.items()}
        out._n = len(idx)
        out._cols = {c: v.copy() if isinstance(v, np.ndarray) else list(v)
                     for c, v in picked.items()}
        return out

    def copy(self) -> Table:
        return self.take(slice(None))

    def append(self, row: Sequence | Mapping[str, Any]) -> None:
        """One more row: values in the columns' order, or by name (missing ones empty text)."""
        if isinstance(row, Mapping):
            values = [row.get(c, "") for c in self._cols]
        else:
            values = list(row)
            if len(values) != len(self._cols):
                raise ValueError(f"a row of {len(values)} values for {len(self._cols)} columns")
        for c, v in zip(list(self._cols), values, strict=True):
            col = self._cols[c]
            self._cols[c] = np.append(col, v) if isinstance(col, np.ndarray) else col + [v]
        self._n += 1

    def without(self, rows: range) -> Table:
        """A new table without those rows (``drop(index=…).reset_index(drop=True)``)."""
        return self.take([i for i in range(self._n) if i not in rows])

    def select(self, columns: Iterable[str]) -> Table:
        """A new table of those columns, in that order (``t[[…]].copy()``)."""
        out = Table()
        out._cols = {c: self._cols[c].copy() if isinstance(self._cols[c], np.ndarray)
                     else list(self._cols[c]) for c in columns}
        out._n = self._n
        return out

    def row(self, r: int) -> dict[str, Any]:
        return {c: v[r] for c, v in self._cols.items()}

    def to_dict(self, orient: str = "list") -> Any:
        """``"records"``: a dict per row; ``"list"``: a list per column (as pandas)."""
        lists = {c: v.tolist() if isinstance(v, np.ndarray) else list(v)
                 for c, v in self._cols.items()}
        if orient == "list":
            return lists
        if orient == "records":
            names = list(lists)
            if not names:
                return [{} for _ in range(self._n)]
            return [dict(zip(names, row, strict=True))
                    for row in zip(*lists.values(), strict=True)]
        raise ValueError(f"to_dict: orient {orient!r} is 'list' or 'records'")

    def equals(self, other: object) -> bool:
        if not isinstance(other, Table):
            return False
        return self.columns == other.columns and self._n == other._n and all(
            _same(self._cols[c], other._cols[c]) for c in self._cols)

    def to_frame(self) -> pd.DataFrame:  # pandas loads here, not before
        import pandas as pd

        return pd.DataFrame({c: pd.Series(v, dtype=_dtype(v)) for c, v in self._cols.items()},
                            index=pd.RangeIndex(self._n))

    def __repr__(self) -> str:
        return f"Table({self._n} rows: {', '.join(self._cols)})"


def _dtype(v: list | np.ndarray) -> Any:
    if isinstance(v, np.ndarray):
        return v.dtype
    return bool if v and all(type(x) is bool for x in v) else object


def _same(a: list | np.ndarray, b: list | np.ndarray) -> bool:
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        x, y = np.asarray(a), np.asarray(b)
        if x.dtype.kind == "f" and y.dtype.kind == "f":
            return x.shape == y.shape and bool(np.array_equal(x, y, equal_nan=True))
        return x.shape == y.shape and bool((x == y).all())
    return list(a) == list(b)


def concat(tables: Sequence[Table], columns: Iterable[str] | None = None) -> Table:
    """The rows of ``tables`` one after another (pandas' ``concat(..., ignore_index=True)``);
    a column missing from one table is empty text in its rows."""
    names: list[str] = list(columns or ())
    for t in tables:
        names += [c for c in t.columns if c not in names]
    out = Table()
    for c in names:
        given = [t._cols.get(c) for t in tables]
        arrays = [v for v in given if isinstance(v, np.ndarray)]
        present = [v for v in given if v is not None]
        if present and len(arrays) == len(present) and (
                len(present) == len(given) or all(v.dtype.kind == "f" for v in arrays)):
            # results stay numbers; a number column one table lacks is NaN there, as pandas
            out._cols[c] = np.concatenate([np.full(len(t), np.nan) if v is None else v
                                           for t, v in zip(tables, given, strict=True)])
            continue
        parts: list = []
        for t, v in zip(tables, given, strict=True):
            if v is None:
                parts.extend([""] * len(t))
            else:
                parts.extend(v.tolist() if isinstance(v, np.ndarray) else v)
        out._cols[c] = parts
    out._n = sum(len(t) for t in tables)
    return out
