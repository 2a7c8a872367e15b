"""Results as typed columns: a dataclass whose fields are arrays of one length (n,), a field a
column, and its DataFrame at the boundary of spreadsheets and users' scripts.

The fields are the solver's own numpy arrays, read as they are by the text, the JSON, the
reports and the window's tables (no copy, no lookup by name on the way). A column that a result
does not have (the pixel columns of a plate without interior orientation, the directions of a
separate adjustment) is a field that is None, and no column of ``to_frame``. pandas loads in
``to_frame`` and nowhere else: the window opens without it.
"""

from __future__ import annotations

import dataclasses
from typing import TYPE_CHECKING, Any, Self

import numpy as np

if TYPE_CHECKING:
    import pandas as pd


class Columns:
    """What every per-row result dataclass can do (a base class for ``@dataclass(eq=False)``
    classes whose fields are arrays of shape (n,) or None)."""

    def __len__(self) -> int:
        """n, the number of rows."""
        return len(next(iter(self.arrays().values()), ()))

    def arrays(self) -> dict[str, np.ndarray]:
        """The columns present, by field name in the fields' order (the arrays themselves)."""
        return {f.name: v for f in dataclasses.fields(self)  # type: ignore[arg-type]
                if (v := getattr(self, f.name)) is not None}

    def take(self, rows: np.ndarray) -> Self:
        """A new result of those rows (a boolean mask of shape (n,) or row numbers)."""
        return dataclasses.replace(self, **{k: v[rows]  # type: ignore[type-var]
                                            for k, v in self.arrays().items()})

    def records(self) -> list[dict[str, Any]]:
        """Each row as a dict of plain Python values (for the writers that go row by row)."""
        cols = {k: v.tolist() for k, v in self.arrays().items()}
        return [dict(zip(cols, row, strict=True)) for row in zip(*cols.values(), strict=True)]

    def to_frame(self) -> pd.DataFrame:
        """The columns as a pandas DataFrame (a copy, index 0 … n − 1), for spreadsheets and
        users' scripts: ``solution.images["L"].points.to_frame()``."""
        import pandas as pd

        return pd.DataFrame(self.arrays(), index=pd.RangeIndex(len(self)))
