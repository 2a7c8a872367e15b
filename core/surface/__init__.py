"""The surface of the object from the oriented pair (§15): dense matching, a DEM with its σ_H,
contours. ``surface(fb, images, cell)`` is the one entry; the steps are its modules:
``rectify`` (epipolar resampling of a pyramid level), ``dense`` (StereoSGBM coarse to fine,
refined along the rows), ``points`` (§10's intersection of every match), ``grid`` (the DEM),
``contours`` and ``write`` (GeoTIFF, PLY/LAS, DXF).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from core.base.errors import PhotoTheoError
from core.base.messages import msg
from core.book.stations import Stations
from core.solve.epipolar import DEPTH_MARGIN, View
from core.surface.dense import Noise, Params, coarse, rectified_pair, strips
from core.surface.grid import Dem, Grid, fit, grid_over
from core.surface.points import Cloud, intersect_matches, orientation_var
from core.surface.rectify import (
    Rectified,
    _Cancelled,
    level_for,
    read_level,
    rectify_geometry,
    stretch_of,
)

if TYPE_CHECKING:
    from core.book.fieldbook import FieldBook

MAX_CELL_M = 1000.0
MAX_CELLS = 2_000_000  # the fit holds ~700 bytes a cell: 1.4 GB at most
MAX_LEVEL_PX = 25_000_000  # a level's pixels at most (a 100-Mpx scan is matched at level 1)
POINT_BUDGET = 4_000_000  # matches kept at most: a coarser stride beyond
MIN_OVERLAP = 0.05  # share of the left plate that can be on the right one
MIN_MATCHED = 0.005  # share of the common part that must be matched
TEXTURE_SHARE = 0.02  # a plate with less of its 16-px blocks above 3× noise is featureless
PIXELS_A_CELL = 4.0  # the level is the coarsest whose far pixels give ≥ 4 across a cell


class SurfaceError(PhotoTheoError):
    """A pair that cannot give a surface (what is missing or wrong, in words)."""


class SurfaceCancelled(SurfaceError):
    """``cancelled()`` said stop."""


@dataclass
class SurfaceResult:
    """A DEM, its cloud and what §15's JSON says of them.

    ``dem`` holds heights and σ_H (rows, cols) float32, NaN where no-data; ``seen`` the cells
    both plates see; ``enh`` (n, 3) the points (m) and ``sigma_enh`` (n, 3) their σ_E, σ_N,
    σ_H (m); ``sigma_d_px`` the matching's σ of a disparity at ``level``.
    """

    dem: Dem
    seen: np.ndarray
    enh: np.ndarray
    sigma_enh: np.ndarray
    sigma_d_px: float
    level: int
    stations: dict[str, np.ndarray]
    control: dict[str, tuple[float, float, float]] = field(default_factory=dict)

    @property
    def grid(self) -> Grid:
        return self.dem.grid

    @property
    def cells(self) -> int:
        return int(np.isfinite(self.dem.height).sum())

    @property
    def coverage(self) -> float:
        seen = int(self.seen.sum())
        return float((np.isfinite(self.dem.height) & self.seen).sum() / seen) if seen else 0.0

    @property
    def sigma_h_median(self) -> float:
        s = self.dem.sigma[np.isfinite(self.dem.sigma)]
        return float(np.median(s)) if len(s) else math.nan


def surface(fb: FieldBook, images: dict[str, np.ndarray], cell: float, *, source: str = "",
            progress: Callable[[int, int], None] | None = None,
            cancelled: Callable[[], bool] | None = None,
            params: Params | None = None) -> SurfaceResult:
    """The surface of the object seen on both oriented plates, gridded into a DEM.

    Parameters
    ----------
    fb : FieldBook
        The book: both images orientable (§7), both stations known (§10), both plates with an
        interior orientation (§9).
    images : dict
        ``"L"``, ``"R"`` → the scan as a 2-D (h, w) or RGB (h, w, 3) array of uint8, uint16 or
        float, or anything sliced like one (a memory map); only strips of it are read.
    cell : float
        The DEM's cell (m), 0 < cell ≤ 1000.
    source : str
        The book's file, for messages.
    progress : callable, optional
        ``progress(done, total)`` as the strips are matched.
    cancelled : callable, optional
        Polled between strips; True stops with ``SurfaceCancelled``.
    params : Params, optional
        StereoSGBM's settings.

    Returns
    -------
    SurfaceResult
        ``dem.height``, ``dem.sigma`` (rows, cols) float32 m, NaN outside the cells both
        plates see or without matches, rows from north to south on ``dem.grid`` (west edge
        ``e0``, north edge ``n0``, cell ``cell``); ``enh`` (n, 3) float64 and ``sigma_enh``
        (n, 3) float32 (m) of every intersected match; ``coverage``, ``cells``,
        ``sigma_h_median``.

    Raises
    ------
    SurfaceError
        No stations, a plate without a scan or not oriented, a cell out of range or too large
        or small for the area, plates with almost no overlap, a featureless plate, too few
        matches; ``SurfaceCancelled`` when ``cancelled()`` said so. ``FieldBookError`` for the
        book's own problems, as ``solve``.
    """
    if not (0.0 < cell <= MAX_CELL_M and math.isfinite(cell)):
        raise SurfaceError(msg("surface.cell", cell=f"{cell:g}", most=MAX_CELL_M))
    p = params or Params()
    views, stations, depths, control = _setup(fb, images, source)
    shapes = (images["L"].shape[:2], images["R"].shape[:2])
    lo, hi = depths
    level = level_for(views[0], shapes[0], cell / PIXELS_A_CELL, hi / DEPTH_MARGIN,
                      MAX_LEVEL_PX)
    try:
        levels = [read_level(images[s], level, stretch_of(images[s]), cancelled) for s in "LR"]
        for s, img in zip("LR", levels, strict=True):
            _texture(s, img)
        rect = rectify_geometry(views[0], views[1], shapes, level,
                                4 * max(max(s) for s in shapes) >> level)
        if rect is None:
            raise SurfaceError(msg("surface.no_overlap", share=0.0))
        d_lo, d_hi = rect.disparity(hi), rect.disparity(lo)
        share = _overlap(rect, d_lo, d_hi)
        if share < MIN_OVERLAP:
            raise SurfaceError(msg("surface.no_overlap", share=share))
        pair = rectified_pair(rect, levels[0], levels[1], p.block, cancelled)
        del levels
        common = float(pair.mask_l.sum()) * share
        first = coarse(pair, d_lo, d_hi, p)
        # the matches to expect: the coarse pass's, each 4^times pixels of the level
        expected = float(np.isfinite(first[0]).sum()) * 4.0 ** first[1]
        stride = max(1, int(math.ceil(math.sqrt(expected / POINT_BUDGET))))
        noise = Noise()
        parts = []
        for r0, d in strips(pair, first, d_lo, d_hi, p, noise, cancelled, progress):
            sub = d[::stride, ::stride]
            rr, cc = np.nonzero(np.isfinite(sub))
            if len(rr):
                parts.append(intersect_matches(rect, stations, cc * stride,
                                               rr * stride + r0, sub[rr, cc]))
    except _Cancelled:
        raise SurfaceCancelled(msg("surface.cancelled")) from None
    cloud = Cloud.join(parts)
    if len(cloud) * stride * stride < MIN_MATCHED * max(common, 1.0) or len(cloud) < 16:
        raise SurfaceError(msg("surface.too_few", n=len(cloud),
                               share=len(cloud) * stride * stride / max(common, 1.0)))
    return _grid(cloud, cell, noise, stride, rect, stations, control)


def _setup(fb: FieldBook, images: dict[str, np.ndarray], source: str
           ) -> tuple[tuple[View, View], Stations, tuple[float, float], dict]:
    """Both plates' views, the stations, the depths the scene allows and the control points."""
    from core.run.match_book import MatchError, _depths, _view
    from core.solve.objects import object_points, prepare
    from core.solve.solver import solve

    obs = fb.checked_observations(source)
    prep = prepare(fb)
    if prep.stations is None:
        raise SurfaceError(msg("surface.no_stations"))
    sol = solve(obs, fb.settings)
    for st in "LR":
        r = sol.images.get(st)
        if r is None or not r.success:
            why = r.message if r is not None else msg("match.no_points", station=st)
            raise SurfaceError(msg("surface.not_oriented", station=st, why=why))
    for st in "LR":
        if st not in images:
            raise SurfaceError(msg("surface.no_scan", station=st))
    try:
        views = (_view(fb, sol, obs, "L", prep.stations),
                 _view(fb, sol, obs, "R", prep.stations))
    except MatchError as exc:
        raise SurfaceError(str(exc)) from None
    objects = object_points(fb, sol, obs, prep)
    control = {}
    if objects is not None:
        for row in objects.points.records():
            if row["status"] == "ok" and row["kind"] == "control":
                control[str(row["point"])] = (float(row["E"]), float(row["N"]), float(row["H"]))
    depths = _depths(prep, objects, views[0])
    assert depths is not None  # the stations are known
    return views, prep.stations, depths, control


def _texture(station: str, img: np.ndarray) -> None:
    """A plate with (nearly) no 16-px block whose contrast stands above its noise is
    featureless: nothing a matcher could lock on."""
    from core.photo.matching import noise_sigma

    noise = max(noise_sigma(img), 0.5)
    h, w = (img.shape[0] // 16) * 16, (img.shape[1] // 16) * 16
    if h == 0 or w == 0:
        raise SurfaceError(msg("surface.featureless", station=station, share=0.0, noise=noise))
    blocks = img[:h, :w].reshape(h // 16, 16, w // 16, 16).astype(np.float32)
    sd = blocks.std(axis=(1, 3))
    share = float((sd > 3.0 * noise).mean())
    if share < TEXTURE_SHARE:
        raise SurfaceError(msg("surface.featureless", station=station, share=share,
                               noise=noise))


def _overlap(rect: Rectified, d_lo: float, d_hi: float) -> float:
    """Share of the left rectified columns whose match can be on the right image."""
    wl, wr = rect.width
    lo, hi = max(0.0, d_lo), min(float(wl), wr + d_hi)
    return max(0.0, hi - lo) / wl


def _grid(cloud: Cloud, cell: float, noise: Noise, stride: int, rect: Rectified,
          stations: Stations, control: dict) -> SurfaceResult:
    lo, hi = np.percentile(cloud.enh[:, :2], [0.1, 99.9], axis=0)
    width, height = float(hi[0] - lo[0]), float(hi[1] - lo[1])
    if cell > min(width, height) / 2.0:  # a DEM of one or two cells across is no surface
        raise SurfaceError(msg("surface.cell_too_large", cell=cell, width=width, height=height))
    grid = grid_over(cloud.enh, cell)
    if grid.rows * grid.cols > MAX_CELLS:
        raise SurfaceError(msg("surface.cell_too_small", cell=cell,
                               cells=grid.rows * grid.cols, most=MAX_CELLS))
    sigma_d = noise.sigma_d
    dem = fit(cloud, grid, sigma_d, noise.area / (stride * stride))
    seen = _seen(grid, cloud, rect, stations)
    dem.height[~seen] = np.nan
    ok = np.isfinite(dem.height)
    if ok.any():
        ce, cn = grid.centres()
        centre = np.column_stack([ce[ok], cn[ok], dem.height[ok]])
        var_o = orientation_var(rect, stations, centre, dem.slope[ok])
        dem.sigma[ok] = np.sqrt(dem.sigma[ok].astype(np.float64) ** 2 + var_o)
    dem.sigma[~ok] = np.nan
    st = {s: np.asarray(v.station, float) for s, v in zip("LR", rect.views, strict=True)}
    return SurfaceResult(dem, seen, cloud.enh[dem.kept], cloud.sigmas(sigma_d)[dem.kept],
                         sigma_d, rect.level, st, control)


def _seen(grid: Grid, cloud: Cloud, rect: Rectified, stations: Stations) -> np.ndarray:
    """Cells both plates see: the centre, at the points' median height, between the left and
    right edges of both plates, and as far from the base as the points go (their 0.5 …
    99.5 %)."""
    ce, cn = grid.centres()
    mid = 0.5 * (rect.views[0].station + rect.views[1].station)
    dist = np.hypot(cloud.enh[:, 0] - mid[0], cloud.enh[:, 1] - mid[1])
    d0, d1 = np.percentile(dist, [0.5, 99.5])
    dc = np.hypot(ce - mid[0], cn - mid[1])
    seen = (dc >= d0) & (dc <= d1)
    p = np.column_stack([ce.ravel(), cn.ravel(), np.full(ce.size, np.median(cloud.enh[:, 2]))])
    for view, k in zip(rect.views, (0, 1), strict=True):
        u, _, ahead = view.pixels(p, stations)
        w = rect.shapes[k][1]
        seen &= (ahead & (u >= 0) & (u <= w - 1)).reshape(ce.shape)
    return seen

