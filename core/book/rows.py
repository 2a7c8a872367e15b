"""Rows of typed text cells: one station's field book, or the coordinates of the control points.

A cell holds what was typed (text; ``use`` a bool) and is never converted here. The class offers
only what the readers, the parsers and the window's undo commands do with a book — a cell read
or written, whole columns read, rows inserted or removed, a copy — and gives a DataFrame only at
the spreadsheet and library boundary (``to_frame``, ``of`` takes one), so pandas loads there
and nowhere else. Rows are numbered 0 … n − 1; a column always has a cell in every row.

``copy()`` shares the columns' lists until either of the two writes to one, which is copied
then: the window copies the book for every solve and autosave, and copying a 1 000 000-row
book's lists held its thread 0.1-0.6 s each time.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping, Sequence
from typing import TYPE_CHECKING, Any

from core.base.hints import Cell

if TYPE_CHECKING:
    import pandas as pd


def blank_cell(column: str) -> Cell:
    """What an empty cell of ``column`` holds: a row is used until said otherwise."""
    return True if column == "use" else ""


class BookRows:
    """Named columns of typed cells, all of one length; see the module's docstring."""

    __slots__ = ("_cols", "_n", "_shared")

    def __init__(self, columns: Mapping[str, Iterable[Cell]] | None = None) -> None:
        self._cols: dict[str, list[Cell]] = {}
        self._n = 0
        self._shared: set[str] = set()  # columns whose list another copy may hold too
        for i, (name, cells) in enumerate((columns or {}).items()):
            values = list(cells)
            if i == 0:
                self._n = len(values)
            elif len(values) != self._n:
                raise ValueError(f"column {name!r} has {len(values)} cells, "
                                 f"the rows are {self._n}")
            self._cols[str(name)] = values

    @classmethod
    def blank(cls, columns: Iterable[str], n: int = 0) -> BookRows:
        """``n`` empty rows of those columns."""
        return cls({c: [blank_cell(c)] * n for c in columns})

    @classmethod
    def of(cls, value: object, columns: Iterable[str] = ()) -> BookRows:
        """``value`` as rows: itself, or new rows from a mapping of columns or a DataFrame (a
        library user's); any of ``columns`` it lacks is added, empty."""
        if isinstance(value, BookRows):
            rows = value
        elif value is None:
            rows = cls()
        elif isinstance(value, Mapping):
            rows = cls(value)
        elif hasattr(value, "columns") and hasattr(value, "__getitem__"):
            # a DataFrame's column as Python values (numpy scalars are no typed text)
            rows = cls({str(c): _cells_of(value[c]) for c in value.columns})
        else:
            raise TypeError(f"rows of a field book from {type(value).__name__}")
        for c in columns:
            if c not in rows._cols:
                rows._cols[c] = [blank_cell(c)] * rows._n
        return rows

    # -- reading ----------------------------------------------------------------------------

    def __len__(self) -> int:
        return self._n

    def __contains__(self, column: object) -> bool:
        return column in self._cols

    @property
    def columns(self) -> tuple[str, ...]:
        return tuple(self._cols)

    def get(self, row: int, column: str) -> Cell:
        return self._cols[column][self._at(row)]

    def column(self, name: str) -> list[Cell]:
        """The cells of column ``name``, top to bottom (a new list: changing it changes no row)."""
        return list(self._cols[name])

    def cells(self, name: str) -> Sequence[Cell]:
        """Column ``name`` without a copy, to read only (a pass over 100 000 rows)."""
        return self._cols[name]

    def row(self, row: int) -> dict[str, Cell]:
        r = self._at(row)
        return {c: v[r] for c, v in self._cols.items()}

    def records(self) -> Iterator[dict[str, Cell]]:
        """Each row as {column: cell}, top to bottom."""
        names = list(self._cols)
        for cells in zip(*self._cols.values(), strict=True):
            yield dict(zip(names, cells, strict=True))

    # -- writing ----------------------------------------------------------------------------

    def set(self, row: int, column: str, value: Cell) -> None:
        if column not in self._cols:
            raise KeyError(f"no column {column!r} among {', '.join(self._cols)}")
        self._own(column)[self._at(row)] = value

    def set_column(self, name: str, cells: Iterable[Cell]) -> None:
        """Every cell of column ``name`` (a new column at the end)."""
        values = list(cells)
        if self._cols.keys() - {name} and len(values) != self._n:
            raise ValueError(f"column {name!r} has {len(values)} cells, the rows are {self._n}")
        self._n = len(values)
        self._cols[name] = values
        self._shared.discard(name)

    def insert(self, row: int, rows: BookRows) -> None:
        """The rows of ``rows`` before row ``row`` (``len(self)``: at the end); a column they
        lack is empty in them."""
        if not 0 <= row <= self._n:
            raise IndexError(f"row {row} of {self._n}")
        for c in self._cols:
            given = rows._cols.get(c)
            self._own(c)[row:row] = given if given is not None else [blank_cell(c)] * len(rows)
        self._n += len(rows)

    def remove(self, row: int, count: int) -> BookRows:
        """Rows ``row`` … ``row + count − 1`` taken out; returned, to be put back."""
        if count < 0 or not 0 <= row <= row + count <= self._n:
            raise IndexError(f"rows {row}…{row + count - 1} of {self._n}")
        out = BookRows({c: v[row:row + count] for c, v in self._cols.items()})
        for c in self._cols:
            del self._own(c)[row:row + count]
        self._n -= count
        return out

    def append(self, cells: Mapping[str, Cell]) -> None:
        """One row at the end, of these cells by column (the others empty)."""
        unknown = cells.keys() - self._cols.keys()
        if unknown:
            raise KeyError(f"no column {', '.join(map(repr, sorted(unknown)))} "
                           f"among {', '.join(self._cols)}")
        for c in self._cols:
            self._own(c).append(cells[c] if c in cells else blank_cell(c))
        self._n += 1

    def take(self, rows: Iterable[int]) -> BookRows:
        """New rows of these rows only, in the order given."""
        idx = [self._at(int(r)) for r in rows]
        out = BookRows({c: [v[i] for i in idx] for c, v in self._cols.items()})
        out._n = len(idx)
        return out

    def copy(self) -> BookRows:
        """The same rows; the columns' lists are shared until either copy writes to one."""
        out = BookRows()
        out._cols = dict(self._cols)
        out._n = self._n
        out._shared = set(self._cols)
        self._shared |= out._shared
        return out

    def _own(self, column: str) -> list[Cell]:
        """``column``'s list, copied first if another copy shares it (before every write)."""
        if column in self._shared:
            self._cols[column] = list(self._cols[column])
            self._shared.discard(column)
        return self._cols[column]

    # -- the boundary -----------------------------------------------------------------------

    def to_frame(self) -> pd.DataFrame:
        """The rows as a DataFrame (spreadsheets, a library user): pandas loads here."""
        import pandas as pd

        return pd.DataFrame({c: pd.Series(v, dtype=bool if c == "use" and all(
            type(x) is bool for x in v) else object) for c, v in self._cols.items()},
            index=pd.RangeIndex(self._n))

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, BookRows):
            return NotImplemented
        return self._cols == other._cols and self._n == other._n

    __hash__ = None  # type: ignore[assignment]

    def __repr__(self) -> str:
        return f"BookRows({self._n} rows: {', '.join(self._cols)})"

    def _at(self, row: int) -> int:
        # no counting from the end: row −1 of a book is a slip, not its last row
        if not 0 <= row < self._n:
            raise IndexError(f"row {row} of {self._n}")
        return row


def _cells_of(series: Any) -> list[Cell]:
    return series.tolist() if hasattr(series, "tolist") else list(series)
