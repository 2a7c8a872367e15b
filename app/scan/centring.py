"""Sub-pixel centring of a mark (a fiducial cross or dot, a target) where a person clicked."""

from __future__ import annotations

import numpy as np


def refine_mark(image: np.ndarray, u: float, v: float,
                radius: int = 7) -> tuple[float, float] | None:
    """The centre of the mark near (u, v) px, or None when there is no mark there.

    The mark's symmetric centre (core.photo.marks.locate): the point about which a half turn leaves
    the picture unchanged, to sub-pixel, dark or bright, for crosses, dots, rings and targets
    alike. A window that cuts a cross's arms cuts both ends, so a click anywhere on the mark
    gives its centre (a thresholded centroid was pulled 0.9 px towards the click)."""
    from core.photo.marks.locate import centre_on_click  # scipy: loaded at the first click

    got = centre_on_click(image, u, v, radius)
    return None if got is None else (got.u, got.v)
