"""Dense matching of the rectified pair: OpenCV's semi-global matching, coarse to fine.

A coarse pass (the rectified pair halved until it is at most ``COARSE_SIDE`` px wide) searches
the whole range of disparities the scene's depths allow; each strip of ``STRIP_ROWS`` rows of
the level is then matched over the disparities the coarse pass found in and around it (± two
coarse pixels), so the cost volume of a strip stays small whatever the scan's size and the
scene's depth. StereoSGBM gives 1/16-px disparities (its parabola through the aggregated costs),
refuses a minimum that is not ``uniquenessRatio`` % better than the second (uniqueness) and one
whose right-to-left disparity differs by more than ``disp12MaxDiff`` px (left–right check),
and removes speckles. Where the search would leave the right image the strip is matched
against a copy shifted by the strip's smallest disparity, left-padded so that OpenCV's invalid
left border falls on padding.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from dataclasses import dataclass

import numpy as np

from core.surface.rectify import Rectified, _Cancelled, rectify_rows

COARSE_SIDE = 900
STRIP_ROWS = 96
MAX_DISPARITIES = 1024  # a strip's search range at most (px of the level)
REFINE_ITERATIONS = 6
REFINE_SIGMA_PX = 2.0  # the refinement's Gaussian window
REFINE_MAX_PX = 1.5  # a correction larger than this: SGBM's minimum was not the match
REFINE_MIN_GRADIENT = 1.0  # grey²/px²: a window with less has nothing to refine on
NOISE_SIGMA_PX = 4.0
NOISE_CLIP_PX = 1.0


@dataclass(frozen=True)
class Params:
    """StereoSGBM's settings (OpenCV's names); P1, P2 scale with the window's area."""

    block: int = 5
    uniqueness: int = 10
    lr_max_diff: int = 1
    speckle_window: int = 100
    speckle_range: int = 2


def _ceil16(n: float) -> int:
    return max(16, int(math.ceil(n / 16.0)) * 16)


def sgbm(left: np.ndarray, right: np.ndarray, lo: float, hi: float, p: Params) -> np.ndarray:
    """Disparities (col_L − col_R, px, float32, NaN where refused) of uint8 rows ``left``
    (h, wL) against ``right`` (h, wR), searched over [lo, hi]."""
    import cv2

    shift = int(math.floor(lo)) - 1
    num = min(_ceil16(hi - shift + 2), MAX_DISPARITIES)
    h, wl = left.shape
    wr = right.shape[1]
    pad = num + p.block
    big_l = np.zeros((h, pad + wl), np.uint8)
    big_r = np.zeros((h, pad + wl), np.uint8)
    big_l[:, pad:] = left
    # big_r[:, pad + c] = right[:, c - shift] where that column exists
    c0, c1 = max(0, shift), min(wl, wr + shift)
    if c1 > c0:
        big_r[:, pad + c0:pad + c1] = right[:, c0 - shift:c1 - shift]
    create = getattr(cv2, "StereoSGBM_create")  # noqa: B009 (cv2 ships no stubs for it)
    m = create(minDisparity=0, numDisparities=num, blockSize=p.block,
               P1=8 * p.block * p.block, P2=32 * p.block * p.block,
               disp12MaxDiff=p.lr_max_diff, uniquenessRatio=p.uniqueness,
               speckleWindowSize=p.speckle_window, speckleRange=p.speckle_range,
               preFilterCap=63, mode=cv2.STEREO_SGBM_MODE_SGBM_3WAY)
    raw = m.compute(big_l, big_r)[:, pad:]
    d = raw.astype(np.float32) / 16.0
    d[raw < 0] = np.nan
    return d + np.float32(shift)


def refine(left: np.ndarray, right: np.ndarray, d: np.ndarray, p: Params) -> np.ndarray:
    """Disparities ``d`` refined by least squares along the rows (a dense 1-D Lucas–Kanade):
    each pixel's correction −Σw·g·r / Σw·g² over a Gaussian window, g the gradient of R warped
    by the current disparities and r the difference of the two windows less their means.
    SGBM's 1/16-px parabola locks towards whole pixels and, on a surface that recedes up the
    plate, its smoothing leans to fronto-parallel disparities: this removes both. A pixel whose
    correction exceeds ``REFINE_MAX_PX`` or whose window has no gradient is refused."""
    import cv2

    lf = left.astype(np.float32)
    rf = right.astype(np.float32)
    gx = cv2.Sobel(rf, cv2.CV_32F, 1, 0, ksize=3, scale=0.125)
    h, w = lf.shape
    ok = np.isfinite(d)
    weight = ok.astype(np.float32)
    d0 = np.where(ok, d, 0.0).astype(np.float32)
    cur = d0.copy()
    cols = np.arange(w, dtype=np.float32)[None, :]
    rows = np.repeat(np.arange(h, dtype=np.float32)[:, None], w, 1)
    ksize = (0, 0)

    def smooth(a: np.ndarray) -> np.ndarray:
        return cv2.GaussianBlur(a, ksize, REFINE_SIGMA_PX, borderType=cv2.BORDER_REPLICATE)
    norm = smooth(weight) + 1e-6
    mean_l = smooth(lf * weight) / norm
    for _ in range(REFINE_ITERATIONS):
        mx = cols - cur
        warped = cv2.remap(rf, mx, rows, cv2.INTER_CUBIC, borderMode=cv2.BORDER_REPLICATE)
        g = cv2.remap(gx, mx, rows, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
        mean_r = smooth(warped * weight) / norm
        r = (lf - mean_l) - (warped - mean_r)
        num = smooth(g * r * weight)
        den = smooth(g * g * weight)
        with np.errstate(divide="ignore", invalid="ignore"):
            step = np.where(den > 1e-3, -num / den, 0.0)
        cur = cur + np.clip(step, -0.5, 0.5).astype(np.float32)
    bad = ~ok | (np.abs(cur - d0) > REFINE_MAX_PX) | ~(den > REFINE_MIN_GRADIENT)
    cur[bad] = np.nan
    return cur


def _halve(img: np.ndarray, times: int) -> np.ndarray:
    import cv2

    for _ in range(times):
        img = cv2.resize(img, ((img.shape[1] + 1) // 2, (img.shape[0] + 1) // 2),
                         interpolation=cv2.INTER_AREA)
    return img


def _erode(mask: np.ndarray, r: int) -> np.ndarray:
    import cv2

    k = np.ones((2 * r + 1, 2 * r + 1), np.uint8)
    return cv2.erode(mask.astype(np.uint8), k, borderType=cv2.BORDER_CONSTANT,
                     borderValue=0).astype(bool)


class Noise:
    """σ_d and the correlation of the disparity errors, from the data: the refined disparities
    less their smooth part (a Gaussian of ``NOISE_SIGMA_PX``, NaN-aware), clipped at
    ``NOISE_CLIP_PX`` (beyond is a mismatch, not noise). σ_d is their NMAD; ``area`` is the
    number of pixels whose errors go together, (1 + 2Σρ_u)(1 + 2Σρ_v) over lags 1 … 8, which
    a cell's σ_H needs because the mean of n correlated points is not 1/√n as precise."""

    LAGS = 8

    def __init__(self) -> None:
        self.samples: list[np.ndarray] = []
        self.prod = np.zeros((2, self.LAGS))
        self.pairs = np.zeros((2, self.LAGS))
        self.sq = 0.0
        self.n = 0

    def add(self, d: np.ndarray) -> None:
        import cv2

        ok = np.isfinite(d)
        if ok.sum() < 64:
            return
        w = ok.astype(np.float32)
        z = np.where(ok, d, 0.0).astype(np.float32)
        k = (0, 0)
        smooth = cv2.GaussianBlur(z, k, NOISE_SIGMA_PX) / np.maximum(
            cv2.GaussianBlur(w, k, NOISE_SIGMA_PX), 1e-6)
        hp = np.clip(np.where(ok, z - smooth, 0.0), -NOISE_CLIP_PX, NOISE_CLIP_PX)
        self.samples.append(hp[ok][::7].astype(np.float32))
        self.sq += float((hp * hp).sum())
        self.n += int(ok.sum())
        for axis in (0, 1):
            for lag in range(1, self.LAGS + 1):
                if hp.shape[axis] <= lag:
                    continue
                a = hp[lag:] if axis == 0 else hp[:, lag:]
                b = hp[:-lag] if axis == 0 else hp[:, :-lag]
                self.prod[axis, lag - 1] += float((a * b).sum())

    @property
    def sigma_d(self) -> float:
        if not self.samples:
            return float("nan")
        x = np.concatenate(self.samples)
        return float(1.4826 * np.median(np.abs(x - np.median(x))))

    @property
    def area(self) -> float:
        if self.sq <= 0:
            return 1.0
        rho = np.clip(self.prod / self.sq, 0.0, 1.0)
        return float((1 + 2 * rho[0].sum()) * (1 + 2 * rho[1].sum()))


@dataclass
class Pair:
    """Both rectified images (uint8) at the level and the masks of their plate pixels."""

    left: np.ndarray
    right: np.ndarray
    mask_l: np.ndarray
    mask_r: np.ndarray


def rectified_pair(rect: Rectified, level_l: np.ndarray, level_r: np.ndarray,
                   block: int, cancelled: Callable[[], bool] | None = None) -> Pair:
    """Both rectified images, built strip by strip; the masks eroded by the matching window so
    that no disparity leans on the black outside a plate."""
    imgs, masks = [], []
    for k, level in ((0, level_l), (1, level_r)):
        img = np.zeros((rect.height, rect.width[k]), np.uint8)
        mask = np.zeros((rect.height, rect.width[k]), bool)
        for r0 in range(0, rect.height, STRIP_ROWS):
            if cancelled is not None and cancelled():
                raise _Cancelled
            r1 = min(rect.height, r0 + STRIP_ROWS)
            img[r0:r1], mask[r0:r1] = rectify_rows(rect, k, level, r0, r1)
        imgs.append(img)
        masks.append(_erode(mask, block // 2 + 1))
    return Pair(imgs[0], imgs[1], masks[0], masks[1])


def coarse(pair: Pair, lo: float, hi: float, p: Params) -> tuple[np.ndarray, int]:
    """Disparities of the whole pair at a coarse level (px of that level) and how many times
    it was halved."""
    times = max(0, int(math.ceil(math.log2(max(pair.left.shape[1], 1) / COARSE_SIDE))))
    s = 2.0 ** times
    d = sgbm(_halve(pair.left, times), _halve(pair.right, times), lo / s, hi / s, p)
    return d, times


def strips(pair: Pair, first: tuple[np.ndarray, int], lo: float, hi: float, p: Params,
           noise: Noise, cancelled: Callable[[], bool] | None = None,
           progress: Callable[[int, int], None] | None = None
           ) -> Iterator[tuple[int, np.ndarray]]:
    """(first row, disparities (rows, wL) float32 NaN where none) strip by strip, each valid
    only where both plates' masks hold; ``first`` is ``coarse(pair, lo, hi, p)``."""
    d_coarse, times = first
    s = 2 ** times
    h, wl = pair.left.shape
    wr = pair.right.shape[1]
    pad = 2 * p.block
    n = math.ceil(h / STRIP_ROWS)
    for i, r0 in enumerate(range(0, h, STRIP_ROWS)):
        if cancelled is not None and cancelled():
            raise _Cancelled
        r1 = min(h, r0 + STRIP_ROWS)
        c = d_coarse[max(0, r0 // s - 2):r1 // s + 3]
        c = c[np.isfinite(c)]
        if progress is not None:
            progress(i, n)
        if len(c) < 16:
            continue  # the coarse pass found nothing here: sky, water or the other plate's edge
        dlo, dhi = np.percentile(c, [0.5, 99.5]) * s
        dlo, dhi = max(float(dlo) - 2 * s - 2, lo), min(float(dhi) + 2 * s + 2, hi)
        if not dhi > dlo:
            continue
        a0, a1 = max(0, r0 - pad), min(h, r1 + pad)
        d = sgbm(pair.left[a0:a1], pair.right[a0:a1], dlo, dhi, p)
        d = refine(pair.left[a0:a1], pair.right[a0:a1], d, p)[r0 - a0:r1 - a0]
        ok = np.isfinite(d) & pair.mask_l[r0:r1]
        cr = np.rint(np.arange(wl)[None, :] - np.where(ok, d, 0.0)).astype(np.int64)
        inside = (cr >= 0) & (cr < wr)
        rows = np.arange(r0, r1)[:, None].repeat(wl, 1)
        ok &= inside
        ok[ok] = pair.mask_r[rows[ok], cr[ok]]
        d[~ok] = np.nan
        noise.add(d)
        yield r0, d
    if progress is not None:
        progress(n, n)
