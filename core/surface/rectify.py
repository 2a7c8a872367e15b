"""The pair resampled to epipolar geometry (§15), a pyramid level of each scan at a time.

Both rectified images share one rotation M_r: its first row is the base from L to R, its second
the mean of the two optical axes made normal to the base, its third their cross product (up).
Seen through M_r from its own station, every object point has the same depth and height
coordinates on both images, so it lies on the same rectified row, and its two columns differ by
the disparity d = f_r·B / depth (f_r the common focal length in px of the level). A rectified
pixel (column c, row r) of image k is the ray M_rᵀ·(c − cu_k, f_r, cv − r) from station k;
formula (1) of that ray with the plate's own M_k gives its x, z (mm) and the interior orientation
its pixel. The apparent rays of §10 are c(D) lower than straight lines, c(D_L) and c(D_R) for
the two stations: their difference moves a row by less than 0.1 px at 3 km with a 250 m base.

A level ℓ of a scan is its 2^ℓ × 2^ℓ block means, read strip by strip from the scan's own
pixels (uint8, uint16, float or a memory map) and stretched to uint8 (what StereoSGBM takes):
no float copy of a whole plate is made.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from core.solve.epipolar import View

STRIP_ROWS = 256  # level rows read at a time
EDGE_SAMPLES = 64  # points along each edge of a plate to bound its rectified image


def pixel_mm(view: View, shape: tuple[int, int]) -> float:
    """The plate's pixel size (mm) at its centre: √|det ∂(x, z)/∂(u, v)|."""
    h, w = shape
    j = view.interior.jacobian(np.array([(w - 1) / 2.0]), np.array([(h - 1) / 2.0]))[0]
    return math.sqrt(abs(float(np.linalg.det(j))))


def level_for(view: View, shape: tuple[int, int], footprint_m: float, far_m: float,
              max_px: int, min_side: int = 512) -> int:
    """The coarsest pyramid level whose pixel at ``far_m`` still covers at most
    ``footprint_m`` and whose shorter side keeps ``min_side`` px (a coarser one has too little
    to match), and no finer than one of at most ``max_px`` pixels."""
    size = pixel_mm(view, shape) / view.f * far_m  # metres a pixel covers at far_m
    level = 0
    while size * 2 ** (level + 1) <= footprint_m and min(shape) >> (level + 1) >= min_side:
        level += 1
    h, w = shape
    while (h >> level) * (w >> level) > max_px:
        level += 1
    return level


def stretch_of(scan: np.ndarray) -> tuple[float, float]:
    """Grey values (lo, hi) that map to 0 and 255: the 0.5 and 99.5 percentiles of a sparse
    sample of the scan (a few hundred thousand pixels, whatever its size)."""
    h, w = scan.shape[:2]
    step = max(1, int(math.sqrt(h * w / 250_000)))
    sample = np.asarray(scan[::step, ::step], dtype=np.float32)
    if sample.ndim == 3:
        sample = sample.mean(axis=-1)
    lo, hi = np.percentile(sample, [0.5, 99.5])
    return float(lo), float(max(hi, lo + 1e-6))


def read_level(scan: np.ndarray, level: int, stretch: tuple[float, float],
               cancelled: Callable[[], bool] | None = None) -> np.ndarray:
    """Level ``level`` of ``scan`` as uint8 (h >> level, w >> level): block means of the scan's
    own pixels, read ``STRIP_ROWS`` level rows at a time."""
    k = 2 ** level
    h, w = (int(scan.shape[0]) // k) * k, (int(scan.shape[1]) // k) * k
    out = np.empty((h // k, w // k), dtype=np.uint8)
    lo, hi = stretch
    gain = 255.0 / (hi - lo)
    for r0 in range(0, h // k, STRIP_ROWS):
        if cancelled is not None and cancelled():
            raise _Cancelled
        r1 = min(r0 + STRIP_ROWS, h // k)
        block = np.asarray(scan[r0 * k:r1 * k, :w], dtype=np.float32)
        if block.ndim == 3:
            block = block.mean(axis=-1, dtype=np.float32)
        if k > 1:
            block = block.reshape(r1 - r0, k, w // k, k).mean(axis=(1, 3), dtype=np.float32)
        np.clip((block - lo) * gain + 0.5, 0.0, 255.0, out=block)
        out[r0:r1] = block.astype(np.uint8)
    return out


class _Cancelled(Exception):
    """Raised inside the loops; the caller turns it into its own cancellation error."""


def rect_rotation(left: View, right: View) -> np.ndarray:
    """M_r (3, 3): rows the base direction, the mean optical axis normal to it, and up."""
    r0 = right.station - left.station
    r0 = r0 / np.linalg.norm(r0)
    axis = left.m[1] + right.m[1]
    r1 = axis - (axis @ r0) * r0
    r1 = r1 / np.linalg.norm(r1)
    return np.vstack([r0, r1, np.cross(r0, r1)])


@dataclass
class Rectified:
    """The rectified pair's geometry at one level: M_r, f_r (px), each image's column of the
    rectified principal point cu (L, R), the common row cv, and each image's size (h, w)."""

    m: np.ndarray
    f_px: float
    cu: tuple[float, float]
    cv: float
    width: tuple[int, int]
    height: int
    level: int
    views: tuple[View, View]
    shapes: tuple[tuple[int, int], tuple[int, int]]  # the full scans' (h, w)

    def plate_mm(self, k: int, col: np.ndarray, row: np.ndarray
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """x, z (mm) on plate k (0 L, 1 R) of rectified pixels (col, row), and whether the ray
        is in front of that plate."""
        view = self.views[k]
        d = np.stack([col - self.cu[k], np.full(np.shape(col), self.f_px), self.cv - row], -1)
        cam = d @ (view.m @ self.m.T).T
        with np.errstate(divide="ignore", invalid="ignore"):
            return view.f * cam[..., 0] / cam[..., 1], view.f * cam[..., 2] / cam[..., 1], \
                cam[..., 1] > 0

    def level_px(self, k: int, col: np.ndarray, row: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Pixels of the level image of plate k (float32 maps for cv2.remap; NaN behind)."""
        x, z, ahead = self.plate_mm(k, col, row)
        u, v = self.views[k].interior.to_px(x, z)
        s = 2.0 ** self.level
        u = np.where(ahead, (u + 0.5) / s - 0.5, np.nan)
        v = np.where(ahead, (v + 0.5) / s - 0.5, np.nan)
        return u.astype(np.float32), v.astype(np.float32)

    def disparity(self, depth_m: float) -> float:
        """Column of L less column of R of a point at ``depth_m`` along the mean axis."""
        base = float(np.linalg.norm(self.views[1].station - self.views[0].station))
        return self.f_px * base / depth_m + (self.cu[0] - self.cu[1])


def rectify_geometry(left: View, right: View, shapes: tuple[tuple[int, int], tuple[int, int]],
                     level: int, max_side: int) -> Rectified | None:
    """The rectified pair of two plates of ``shapes`` (full scans) at ``level``; None when no
    row is seen on both plates or a plate is seen edge-on (rectified side over ``max_side``)."""
    m_r = rect_rotation(left, right)
    views = (left, right)
    f_px = 0.5 * sum(v.f / (pixel_mm(v, s) * 2 ** level) for v, s in zip(views, shapes,
                                                                          strict=True))
    spans = []
    for view, (h, w) in zip(views, shapes, strict=True):
        t = np.linspace(0.0, 1.0, EDGE_SAMPLES)
        u = np.concatenate([t * (w - 1), np.full_like(t, w - 1), t * (w - 1), np.zeros_like(t)])
        v = np.concatenate([np.zeros_like(t), t * (h - 1), np.full_like(t, h - 1), t * (h - 1)])
        x, z = view.interior.to_mm(u, v)
        ray = np.column_stack([x, np.full(len(x), view.f), z]) @ view.m  # object frame
        c = ray @ m_r.T
        if not (c[:, 1] > 0).all():
            return None  # a plate's edge looks backwards: no rectified image holds it
        spans.append((f_px * c[:, 0] / c[:, 1], -f_px * c[:, 2] / c[:, 1]))
    top = max(float(s[1].min()) for s in spans)
    bottom = min(float(s[1].max()) for s in spans)
    widths = [float(s[0].max() - s[0].min()) for s in spans]
    if not bottom - top >= 1.0 or max(widths) > max_side or bottom - top > max_side:
        return None
    cu = (-float(spans[0][0].min()), -float(spans[1][0].min()))
    return Rectified(m_r, f_px, cu, -top, (int(widths[0]) + 1, int(widths[1]) + 1),
                     int(bottom - top) + 1, level, views, shapes)


def rectify_rows(rect: Rectified, k: int, image: np.ndarray, r0: int, r1: int
                 ) -> tuple[np.ndarray, np.ndarray]:
    """Rows [r0, r1) of rectified image k from its level ``image`` (uint8), and the mask of
    the pixels that fall on the plate."""
    import cv2

    cols = np.arange(rect.width[k], dtype=np.float64)
    col, row = np.meshgrid(cols, np.arange(r0, r1, dtype=np.float64))
    mu, mv = rect.level_px(k, col, row)
    h, w = image.shape
    inside = (mu >= 0) & (mv >= 0) & (mu <= w - 1) & (mv <= h - 1)
    mu[~inside] = -10.0
    mv[~inside] = -10.0
    out = cv2.remap(image, mu, mv, cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT,
                    borderValue=0)
    return out, inside
