"""Type aliases shared by core's signatures (names only: nothing here runs)."""

from __future__ import annotations

import os
from collections.abc import Sequence
from typing import Any, TypeAlias

import numpy as np

#: A file name as the readers and writers take it: text or a path object.
StrPath: TypeAlias = "str | os.PathLike[str]"

#: (α, ω, κ) in radians, as a tuple or a (3,) array.
Theta: TypeAlias = "Sequence[float] | np.ndarray"

#: A column of values, e.g. a table's points or angles: a list or a (n,) array.
Column: TypeAlias = "Sequence[Any] | np.ndarray"

#: A table cell as typed: text, a number, a bool, None or NaN (a float). The parsers of cells
#: take ``object`` instead: whatever a file held, each says what it makes of it.
Cell: TypeAlias = "str | float | int | bool | None"
