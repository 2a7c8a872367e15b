"""How a value read from a file becomes a cell text, a setting or a focal length (shared by the
field-book readers in ``core.run.io`` and the project file in ``core.run.project_file``)."""

from __future__ import annotations

import math
from dataclasses import fields
from typing import Any

from core.base.hints import Cell
from core.base.limits import FOCAL_MAX
from core.base.messages import msg
from core.book.cells import parse_use
from core.book.fieldbook import Settings

_SETTING_KEYS = {f.name for f in fields(Settings)}


def _cell_text(v: Cell) -> str:
    if type(v) is str:  # nearly every cell: the quick way first
        return v
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return ""
    if isinstance(v, float):
        return repr(v)
    return str(v)


class _Invalid(ValueError):
    """A setting's value with the reason it is refused."""


def _setting_value(key: str, value: object) -> Any:
    """A setting from a file, as the type its default has and within its set (``model: foo``
    is refused here, by name, not found later as an unexpected error)."""
    default = getattr(Settings(), key)
    number: object
    if isinstance(default, bool):
        number = parse_use(value)
    elif isinstance(default, float):
        if isinstance(value, bool) or value is None:
            raise ValueError(value)
        number = float(str(value).replace(",", "."))
        if not math.isfinite(number):
            raise ValueError(value)
        number = number % 360.0 if key == "base_azimuth" else number
    elif not isinstance(value, str):
        raise ValueError(value)
    else:
        number = value.strip()
    trial = Settings()
    setattr(trial, key, number)
    errors = trial.validate()
    if errors:
        raise _Invalid(errors[0])
    return number


def focal_value(value: object) -> float:
    """A focal length from a file (mm): positive, finite and at most ``FOCAL_MAX``."""
    if isinstance(value, bool) or value is None:
        raise ValueError(value)
    f = float(str(value).strip().replace(",", "."))
    if not (math.isfinite(f) and 0 < f <= FOCAL_MAX):
        raise _Invalid(msg("read.focal", limit=FOCAL_MAX))
    return f
