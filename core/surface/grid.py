"""The intersected matches gridded into a DEM with a σ_H band (§15).

A cell's height is estimated at its centre: the plane H = a + b·ΔE + c·ΔN fitted by least
squares to the points in the cell (ΔE, ΔN from the centre), a its height. A plain mean is the
height at the points' centroid instead, which on a slope of 0.45 with four points a cell is off
by 0.26 m by itself. A cell with fewer than ``MIN_POINTS`` points, or whose points nearly lie on
a line, takes its plane from the 3 × 3 cells around it (its own points still required: no
height is extrapolated into an empty cell). Points farther from their cell's plane than
``REJECT_SIGMA`` times σ are dropped and the planes fitted again.

σ_d, the disparity's σ (px), and the number of pixels whose errors go together come from the
matching (``dense.Noise``). A point's σ across the surface is s_i = σ_d·|g·∂p_i/∂d|,
g = (−b, −c, 1). The cell's σ_H is the plane's own: the (0, 0) element of
N⁻¹(Σ s_i² x_i x_iᵀ)N⁻¹, x_i = (1, ΔE, ΔN), times n·A/(n + A − 1) for n points whose errors
are correlated over A of them (the variance of a mean of correlated values: 1/n of it for
n ≪ A is not earned); the orientation's part is added by the caller at the cell's centre.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from core.surface.points import Cloud

MIN_POINTS = 20  # fewer: the 3 × 3 cells around give the plane (a 0.24 m NMAD, not 0.31, at 4 Mpx)
REJECT_SIGMA = 4.0
NMAD = 1.4826


@dataclass
class Grid:
    """Cells of ``cell`` m, rows from north to south: the west edge e0, the north edge n0."""

    e0: float
    n0: float
    cell: float
    rows: int
    cols: int

    def centres(self) -> tuple[np.ndarray, np.ndarray]:
        """E, N of every cell's centre, (rows, cols) each."""
        e = self.e0 + (np.arange(self.cols) + 0.5) * self.cell
        n = self.n0 - (np.arange(self.rows) + 0.5) * self.cell
        return np.meshgrid(e, n)

    def index(self, e: np.ndarray, n: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return (np.floor((self.n0 - n) / self.cell).astype(np.int64),
                np.floor((e - self.e0) / self.cell).astype(np.int64))


def grid_over(enh: np.ndarray, cell: float) -> Grid:
    """The grid of cells of ``cell`` m covering the points (their 0.1 … 99.9 % in E and N),
    its edges on multiples of the cell."""
    lo = np.percentile(enh[:, :2], 0.1, axis=0)
    hi = np.percentile(enh[:, :2], 99.9, axis=0)
    e0 = math.floor(lo[0] / cell) * cell
    n0 = math.ceil(hi[1] / cell) * cell
    cols = max(1, int(math.ceil((hi[0] - e0) / cell)))
    rows = max(1, int(math.ceil((n0 - lo[1]) / cell)))
    return Grid(float(e0), float(n0), float(cell), rows, cols)


@dataclass
class Dem:
    """Heights and σ_H (rows, cols) float32, NaN where none; points a cell; σ_d (px);
    the plane's slopes b, c; and which points were kept."""

    grid: Grid
    height: np.ndarray
    sigma: np.ndarray
    count: np.ndarray
    sigma_d: float
    slope: np.ndarray
    kept: np.ndarray


def _sums(flat: np.ndarray, size: int, x: np.ndarray, y: np.ndarray, h: np.ndarray,
          w: np.ndarray) -> np.ndarray:
    """Σw·(1, x, y, x², xy, y², h, hx, hy) per cell: (9, size)."""
    out = np.empty((9, size))
    wh = w * h
    # one product at a time: nine of them at once were 9 × 8 bytes a point (96 MB at 1.3 M)
    for k, (a, b) in enumerate(((w, None), (w, x), (w, y), (w * x, x), (w * x, y), (w * y, y),
                                (wh, None), (wh, x), (wh, y))):
        out[k] = np.bincount(flat, a if b is None else a * b, size)
    return out


def _neighbourhood(s: np.ndarray, grid: Grid) -> np.ndarray:
    """The sums of the 3 × 3 cells around each cell, moved to that cell's centre."""
    k = s.reshape(9, grid.rows, grid.cols)
    out = np.zeros_like(k)
    m = grid.cell
    for di in (-1, 0, 1):
        for dj in (-1, 0, 1):
            src = np.zeros_like(k)
            r0, r1 = max(0, di), grid.rows + min(0, di)
            c0, c1 = max(0, dj), grid.cols + min(0, dj)
            src[:, r0 - di:r1 - di, c0 - dj:c1 - dj] = k[:, r0:r1, c0:c1]
            a, b = dj * m, -di * m  # the neighbour's centre from this one's
            w, x, y, xx, xy, yy, h, hx, hy = src
            out += np.stack([w, x + a * w, y + b * w, xx + 2 * a * x + a * a * w,
                             xy + a * y + b * x + a * b * w, yy + 2 * b * y + b * b * w,
                             h, hx + a * h, hy + b * h])
    return out.reshape(9, -1)


def _solve(s: np.ndarray, cell: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Planes (a, b, c) per column of sums, their normal matrices' inverses (k, 3, 3) and
    whether each is well determined."""
    w, x, y, xx, xy, yy, h, hx, hy = s
    nrm = np.stack([np.stack([w, x, y], -1), np.stack([x, xx, xy], -1),
                    np.stack([y, xy, yy], -1)], -2)
    scale = np.maximum(w, 1.0)[:, None, None]
    # well determined: the points spread over at least a tenth of the cell both ways
    det = np.linalg.det(nrm / scale)
    good = (w >= 3) & (det > (0.1 * cell) ** 4)
    inv = np.full_like(nrm, np.nan)
    inv[good] = np.linalg.inv(nrm[good])
    rhs = np.stack([h, hx, hy], -1)
    abc = np.einsum("kij,kj->ki", inv, rhs)
    return abc, inv, good


def fit(cloud: Cloud, grid: Grid, sigma_d: float, correlated: float) -> Dem:
    """The DEM of ``cloud`` on ``grid`` for a disparity σ of ``sigma_d`` px whose errors are
    correlated over ``correlated`` points (see the module's text)."""
    # per point float32, relative to the cell's centre and the median height: 4 bytes a
    # value, where float64 would make the fit the largest memory of the whole surface
    e, n = cloud.enh[:, 0], cloud.enh[:, 1]
    h0 = float(np.median(cloud.enh[:, 2]))
    h = (cloud.enh[:, 2] - h0).astype(np.float32)
    i, j = grid.index(e, n)
    kept = (i >= 0) & (j >= 0) & (i < grid.rows) & (j < grid.cols)
    size = grid.rows * grid.cols
    flat = np.where(kept, i * grid.cols + j, 0).astype(np.int32)
    del i, j
    ce, cn = grid.centres()
    x = (e - ce.ravel()[flat]).astype(np.float32)
    y = (n - cn.ravel()[flat]).astype(np.float32)
    dp = cloud.dp_dd
    for rnd in range(2):
        s = _sums(flat, size, x, y, h, kept.astype(np.float32))
        own, inv_own, good_own = _solve(s, grid.cell)
        near, inv_near, good_near = _solve(_neighbourhood(s, grid), grid.cell)
        use_own = good_own & (s[0] >= MIN_POINTS)
        filled = use_own | ((s[0] >= 1) & good_near)
        planes = np.where(use_own[:, None], own, near).astype(np.float32)
        inv = np.where(use_own[:, None, None], inv_own, inv_near)
        pa, pb, pc = planes[flat, 0], planes[flat, 1], planes[flat, 2]
        resid = h - (pa + pb * x + pc * y)
        across = -pb * dp[:, 0] - pc * dp[:, 1] + dp[:, 2]
        del pa, pb, pc
        if rnd == 1:
            break
        with np.errstate(divide="ignore", invalid="ignore"):
            far = np.abs(resid) > REJECT_SIGMA * sigma_d * np.abs(across)
        far &= kept & filled[flat]
        if not far.any():
            break
        kept &= ~far
    s2 = np.where(kept & np.isfinite(across), (sigma_d * across) ** 2, 0.0)
    m_own = _sums(flat, size, x, y, np.zeros_like(x), s2)
    m = np.where(use_own[None, :], m_own, _neighbourhood(m_own, grid))[:6]
    mm = np.stack([np.stack([m[0], m[1], m[2]], -1), np.stack([m[1], m[3], m[4]], -1),
                   np.stack([m[2], m[4], m[5]], -1)], -2)
    var = np.einsum("ki,kij,kj->k", inv[:, 0, :], mm, inv[:, 0, :])
    count = np.bincount(flat, kept.astype(np.float64), size)
    used = np.where(use_own, s[0], _neighbourhood(s, grid)[0])
    n_used, a_c = np.maximum(used, 1.0), max(correlated, 1.0)
    var = var * (n_used * a_c / (n_used + a_c - 1.0))
    height = np.where(filled, planes[:, 0].astype(np.float64) + h0, np.nan)
    var = np.where(filled, np.maximum(var, 0.0), np.nan)
    shape = (grid.rows, grid.cols)
    return Dem(grid, height.reshape(shape).astype(np.float32),
               np.sqrt(var).reshape(shape).astype(np.float32),
               count.reshape(shape).astype(np.int32), float(sigma_d),
               planes[:, 1:].reshape(*shape, 2).astype(np.float32), kept)
