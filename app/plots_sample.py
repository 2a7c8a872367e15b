"""The points of a large book that the plots draw: an even sample of the whole book and a
bounded number of its outliers (each drawn point may be labelled; 33 335 labelled outliers of
a 100 000-point book took 8 minutes on the window's thread). The tables keep every point."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

PLOT_LIMIT = 300  # points per image drawn; beyond this a plot is unreadable and slow to draw


def plot_sample(solution, limit: int = PLOT_LIMIT, keep=None):
    """The solution with at most about ``limit`` points per image for drawing: the selected
    point, points spread evenly over the whole book and the worst outliers, at most a third
    of ``limit`` of them (largest standardized residual first), the same names on both images
    so parallaxes still pair up. Each sampled image carries ``sample_of`` (its number of points)
    and ``outliers_hidden`` (its outliers not drawn), so the plots say what they leave out."""
    if all(len(r.points) <= limit for r in solution.images.values()):
        return solution
    images = {}
    for st, (point, even) in _sampled(solution, limit).items():
        r = solution.images[st]
        take = even | (point == str(keep[1])) if keep else even
        images[st] = replace(r, points=r.points.take(take))
        if take.sum() < len(point):
            images[st].sample_of = len(point)
            outlier = r.points.outlier
            images[st].outliers_hidden = int(np.count_nonzero(outlier & ~take))
    return replace(solution, images=images)


_LAST: list = [None, 0, {}]  # the solution last sampled, its limit, its names and rows


def _sampled(solution, limit: int) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Per image its names as text and the rows of the sample without a selected point; kept
    for the last solution: each redraw and each selection asked for them again, 0.1-1 s for a
    large book."""
    if _LAST[0] is solution and _LAST[1] == limit:
        return _LAST[2]
    names: set[str] = set()
    share = max(1, limit // max(1, len(solution.images)))
    points = {}
    for st, r in solution.images.items():
        point = points[st] = r.points.point.astype(str)
        even = np.unique(np.linspace(0, len(point) - 1, min(share, len(point))).round().astype(int))
        names |= set(point[even])
        names |= set(point[_worst_outliers(r.points, max(1, limit // 3))])
    out = {st: (point, np.isin(point, list(names))) for st, point in points.items()}
    _LAST[:] = [solution, limit, out]
    return out


def _worst_outliers(points, n: int) -> np.ndarray:
    """Indices of at most ``n`` outliers of an image's ``ImagePoints``, the largest |w| first
    (ties: book order)."""
    outlier = np.flatnonzero(points.outlier)
    if len(outlier) <= n:
        return outlier
    w = np.zeros(len(outlier))
    for a in (points.w_x, points.w_z):
        w = np.fmax(w, np.nan_to_num(np.abs(a[outlier]), nan=0.0))
    return outlier[np.argsort(-w, kind="stable")[:n]]
