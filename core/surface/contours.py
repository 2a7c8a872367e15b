"""Contours of the DEM (§15): contourpy's lines through the grid's cell centres, every
``INDEX_EVERY``-th level an index contour, the others intermediate."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from core.surface.grid import Dem

INDEX_EVERY = 5
MAX_LEVELS = 10_000


@dataclass
class Contour:
    """One line at ``height`` m: its vertices (k, 2) E, N m; an index contour or not."""

    height: float
    index: bool
    en: np.ndarray


def levels(dem: Dem, interval: float) -> np.ndarray:
    """The multiples of ``interval`` within the DEM's heights (at most ``MAX_LEVELS``)."""
    h = dem.height[np.isfinite(dem.height)]
    if not len(h):
        return np.zeros(0)
    k0, k1 = math.ceil(float(h.min()) / interval), math.floor(float(h.max()) / interval)
    if k1 - k0 + 1 > MAX_LEVELS:
        step = math.ceil((k1 - k0 + 1) / MAX_LEVELS)
        return np.arange(k0, k1 + 1, step) * interval
    return np.arange(k0, k1 + 1) * interval


def contours(dem: Dem, interval: float) -> list[Contour]:
    """Every contour of the DEM at multiples of ``interval`` m; no-data cells bound them."""
    from contourpy import LineType, contour_generator

    ce, cn = dem.grid.centres()
    z = np.ma.masked_invalid(dem.height.astype(np.float64))
    gen = contour_generator(ce, cn, z, line_type=LineType.Separate)
    out = []
    for level in levels(dem, interval):
        k = int(round(level / interval))
        for line in gen.lines(float(level)):
            if len(line) >= 2:
                out.append(Contour(float(level), k % INDEX_EVERY == 0, np.asarray(line)))
    return out
