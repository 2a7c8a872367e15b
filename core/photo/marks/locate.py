"""Sub-pixel location of one mark: its symmetric centre, or a least-squares corner model (§12).

A cross, a dot and a ring look the same after a half turn about their point, whatever their
size, line width, blur or polarity. Their point is therefore the c that minimises
Σ w(d)·(I(c + d) − I(c − d) − 2 g·d)² over the offsets d of a half-disc (each pixel pair once),
I the cubic spline of the scan and g a background ramp, which a half turn changes in sign: no
template, no threshold, and a window that cuts the arms cuts both ends alike, so no bias. The
integer start comes from the image's autoconvolution, whose peak is at twice the centre.

A corner mark has no such symmetry; it is matched by least squares against its anti-aliased
model (shapes.blurred: position, turn, arm length and width, blur, background and ramp, ink).

Either way σ of (u, v) is s0²·(JᵀJ)⁻¹ from the residuals, widened by the residuals' own
correlation (film grain and JPEG blocks are not white: Σ of the autocorrelation within 3 px).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np
from scipy import fft, ndimage, optimize

from core.photo.marks.shapes import LONG, corner_with_derivatives

SMOOTH = 1.0  # px, σ of the smoothing before interpolation
MIN_SIGNAL = 6.0  # the mark's contrast in units of the pixel noise, below which it is not there


class Pixels(Protocol):
    """A scan read by windows: a numpy array, a memory map, the reader's guarded map."""

    @property
    def shape(self) -> tuple[int, ...]: ...

    def __getitem__(self, key: Any) -> Any: ...


@dataclass
class Located:
    """A mark located on the scan: (u, v) px, their σ, and how much it looks like a mark:
    ``score`` 1 for a perfect match, near 0 for noise; ``signal`` its contrast / noise."""

    u: float
    v: float
    sigma_u: float
    sigma_v: float
    score: float
    signal: float


def grey_window(image: Pixels, u0: int, v0: int, u1: int, v1: int) -> np.ndarray:
    """Pixels [v0:v1, u0:u1] of ``image`` (array-like, grey or RGB) as float grey, clipped to it."""
    h, w = image.shape[:2]
    a = np.asarray(image[max(v0, 0):min(v1, h), max(u0, 0):min(u1, w)], dtype=np.float64)
    return a.mean(axis=2) if a.ndim == 3 else a


def _taper(rho: np.ndarray, radius: float) -> np.ndarray:
    """1 inside 0.7 R, a cosine to 0 at R: the window's edge moves smoothly with c."""
    t = np.clip((rho - 0.7 * radius) / (0.3 * radius), 0.0, 1.0)
    return 0.5 * (1.0 + np.cos(math.pi * t))


def _correlation_factor(res: np.ndarray) -> float:
    """Σ of the normalised autocorrelation of a residual picture within ±3 px (≥ 1)."""
    r = np.nan_to_num(res - np.nanmean(res))
    m = np.isfinite(res).astype(float)
    n = r.shape
    size = [fft.next_fast_len(2 * s) for s in n]
    ac = fft.irfft2(np.abs(fft.rfft2(r, size)) ** 2, size)
    cnt = fft.irfft2(np.abs(fft.rfft2(m, size)) ** 2, size)
    lags = [i for i in range(-3, 4)]
    acc = np.array([[ac[i, j] / max(cnt[i, j], 1.0) for j in lags] for i in lags])
    if not acc[3, 3] > 0:
        return 1.0
    return max(1.0, float((acc / acc[3, 3]).sum()))


def autoconvolution_peak(patch: np.ndarray, max_shift: float) -> tuple[float, float] | None:
    """The symmetric centre of ``patch`` to ½ px (patch coords, x then y) within ``max_shift``
    of its middle: the peak of Σ P(x)P(t − x) / Σ P(x)² over t = 2c."""
    p = patch - np.median(patch)
    h, w = p.shape
    size = [fft.next_fast_len(2 * h), fft.next_fast_len(2 * w)]
    a = fft.irfft2(fft.rfft2(p, size) ** 2, size)[:2 * h - 1, :2 * w - 1]
    e = fft.irfft2(fft.rfft2(p * p, size) * fft.rfft2(np.ones_like(p), size),
                   size)[:2 * h - 1, :2 * w - 1]
    ty, tx = np.mgrid[0:2 * h - 1, 0:2 * w - 1]
    near = np.hypot(tx / 2 - (w - 1) / 2, ty / 2 - (h - 1) / 2) <= max_shift
    good = near & (e > 1e-9 * max(float(e.max()), 1e-300))
    if not good.any():
        return None
    q = np.where(good, a / np.where(good, e, 1.0), -np.inf)
    iy, ix = np.unravel_index(int(np.argmax(q)), q.shape)
    return ix / 2, iy / 2


def symmetric_centre(image: Pixels, u: float, v: float, radius: float,
                     max_shift: float = 0.0) -> Located | None:
    """The symmetric centre of the mark near (u, v) px, from a window of ``radius`` px; a start
    up to ``max_shift`` px off is first brought to ½ px by the autoconvolution. None when the
    window holds nothing that is symmetric (flat, off the scan, or no minimum)."""
    r = max(float(radius), 3.0)
    pad = int(math.ceil(r + max_shift)) + 4
    iu, iv = int(round(u)), int(round(v))
    h, w = image.shape[:2]
    u0, v0 = iu - pad, iv - pad
    win = grey_window(image, u0, v0, iu + pad + 1, iv + pad + 1)
    if u0 < 0 or v0 < 0 or iu + pad + 1 > w or iv + pad + 1 > h or win.size == 0:
        return None  # too near the scan's edge for a whole window
    cu, cv = u - u0, v - v0
    if max_shift > 0:
        m = int(math.ceil(r + max_shift))
        c = autoconvolution_peak(win[pad - m:pad + m + 1, pad - m:pad + m + 1], max_shift)
        if c is None:
            return None
        cu, cv = c[0] + pad - m, c[1] + pad - m
    k = int(math.ceil(r))
    dy, dx = np.mgrid[0:k + 1, -k:k + 1]
    half = (dy > 0) | ((dy == 0) & (dx > 0))
    rho = np.hypot(dx, dy)
    keep = half & (rho <= r)
    dx, dy = dx[keep].astype(float), dy[keep].astype(float)
    sw = np.sqrt(_taper(rho[keep], r))
    # Interpolated white noise is weaker between pixels than on them, which would pull c to
    # half-pixel positions; smoothed first, noise is band-limited and even between them.
    coef = ndimage.spline_filter(ndimage.gaussian_filter(win, SMOOTH), order=3, mode="mirror")

    def sample(x: np.ndarray, y: np.ndarray) -> np.ndarray:
        return ndimage.map_coordinates(coef, [y, x], order=3, prefilter=False, mode="mirror")

    def resid(p: np.ndarray) -> np.ndarray:
        a, b = sample(p[0] + dx, p[1] + dy), sample(p[0] - dx, p[1] - dy)
        return sw * (a - b - 2.0 * (p[2] * dx + p[3] * dy))

    try:
        sol = optimize.least_squares(resid, [cu, cv, 0.0, 0.0], method="lm", x_scale=1.0,
                                     diff_step=1e-7, ftol=1e-15, xtol=1e-10, gtol=1e-15)
    except (ValueError, np.linalg.LinAlgError):
        return None
    x = sol.x
    if not (sol.success and np.all(np.isfinite(x))) or math.hypot(x[0] - cu, x[1] - cv) > r / 2:
        return None
    a, b = sample(x[0] + dx, x[1] + dy), sample(x[0] - dx, x[1] - dy)
    ramp = x[2] * dx + x[3] * dy
    mean = float((sw * sw * (a + b)).sum() / (2 * (sw * sw).sum()))
    aa, bb = a - mean - ramp, b - mean + ramp
    energy = float((sw * sw * (aa * aa + bb * bb)).sum())
    score = float(2 * (sw * sw * aa * bb).sum() / energy) if energy > 0 else 0.0
    n, dof = len(dx), len(dx) - 4
    s0 = math.sqrt(float((sol.fun ** 2).sum()) / max(dof, 1))
    try:
        cov = np.linalg.inv(sol.jac.T @ sol.jac)[:2, :2] * s0 * s0
    except np.linalg.LinAlgError:
        return None
    picture = np.full((k + 1, 2 * k + 1), np.nan)
    picture[np.nonzero(keep)] = sol.fun / np.maximum(sw, 1e-9) * (sw > 0.5)
    picture[np.nonzero(keep)] = np.where(sw > 0.5, picture[np.nonzero(keep)], np.nan)
    cov *= _correlation_factor(picture)
    noise = s0 / math.sqrt(2.0)  # a residual is the difference of two pixels
    contrast = float(np.percentile(np.concatenate([a, b]), 98)
                     - np.percentile(np.concatenate([a, b]), 2)) if n else 0.0
    signal = contrast / noise if noise > 0 else math.inf
    return Located(float(x[0] + u0), float(x[1] + v0), math.sqrt(max(cov[0, 0], 0.0)),
                   math.sqrt(max(cov[1, 1], 0.0)), score, signal)


def corner_fit(image: Pixels, u: float, v: float, half: float, width: float, quadrant: int,
               theta: float = 0.0) -> Located | None:
    """A corner mark near (u, v) matched by least squares against its model; None when the fit
    does not converge or runs off."""
    r = int(math.ceil(1.3 * half)) + 3
    iu, iv = int(round(u)), int(round(v))
    h, w = image.shape[:2]
    if iu - r < 0 or iv - r < 0 or iu + r + 1 > w or iv + r + 1 > h:
        return None
    win = grey_window(image, iu - r, iv - r, iu + r + 1, iv + r + 1)
    y, x = np.mgrid[-r:r + 1, -r:r + 1].astype(float)
    lo, hi = np.percentile(win, [2, 98])
    outer = np.concatenate([win[0], win[-1], win[:, 0], win[:, -1]])
    b0 = float(np.median(outer))
    c0 = (lo - b0) if abs(lo - b0) > abs(hi - b0) else (hi - b0)

    last: list = [None, None, None]  # the parameters last evaluated, the mark and its Jacobian

    def terms(p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        if last[0] is None or not np.array_equal(last[0], p):
            du, dv, th, hl, wd, bl = p[:6]
            last[:] = [p.copy(), *corner_with_derivatives(x - du, y - dv, hl, wd, bl, th,
                                                          quadrant)]
        return last[1], last[2]

    def model(p: np.ndarray) -> np.ndarray:
        return p[6] + p[8] * x + p[9] * y + p[7] * terms(p)[0]

    def resid(p: np.ndarray) -> np.ndarray:
        return (model(p) - win).ravel()

    def jac(p: np.ndarray) -> np.ndarray:
        mark, d = terms(p)
        return np.column_stack([*(p[7] * d).reshape(6, -1), np.ones(win.size), mark.ravel(),
                                x.ravel(), y.ravel()])

    p0 = np.array([u - iu, v - iv, theta, half, width, 1.0, b0, c0, 0.0, 0.0])
    lb = np.array([-r / 2, -r / 2, theta - 0.2, 0.3 * half, 0.8, 0.3] + [-np.inf] * 4)
    ub = np.array([r / 2, r / 2, theta + 0.2, LONG, max(0.6 * half, 1.0), 6.0] + [np.inf] * 4)
    sol = None
    for method in ("lm", "trf"):
        # Levenberg–Marquardt, unbounded, is 7× faster; where a line thinner than the blur
        # trades its width for its ink and runs off, the bounded trust region decides
        try:
            sol = optimize.least_squares(
                resid, p0 if method == "lm" else np.clip(p0, lb + 1e-6, ub - 1e-6),
                jac=jac, method=method, x_scale="jac", ftol=1e-12, xtol=1e-10, gtol=1e-15,
                **({} if method == "lm" else {"bounds": (lb, ub)}))
        except (ValueError, np.linalg.LinAlgError):
            return None
        if sol.success and np.all(np.isfinite(sol.x)) and np.all(
                (sol.x >= lb - 1e-9) & (sol.x <= ub + 1e-9)):
            break
    else:
        return None
    assert sol is not None
    dof = win.size - len(p0)
    s0 = math.sqrt(float((sol.fun ** 2).sum()) / dof)
    try:
        cov = np.linalg.inv(sol.jac.T @ sol.jac)[:2, :2] * s0 * s0
    except np.linalg.LinAlgError:
        return None
    cov *= _correlation_factor(sol.fun.reshape(win.shape))
    m = model(sol.x)
    mm, ww = m - m.mean(), win - win.mean()
    den = math.sqrt(float((mm * mm).sum() * (ww * ww).sum()))
    score = float((mm * ww).sum() / den) if den > 0 else 0.0
    signal = abs(float(sol.x[7])) / s0 if s0 > 0 else math.inf
    return Located(float(iu + sol.x[0]), float(iv + sol.x[1]), math.sqrt(max(cov[0, 0], 0.0)),
                   math.sqrt(max(cov[1, 1], 0.0)), score, signal)


def centre_on_click(image: Pixels, u: float, v: float, radius: float = 7.0) -> Located | None:
    """The mark a person clicked near (u, v): its symmetric centre, found from windows that grow
    until the mark's centre is in one (a click anywhere on a cross's arm reaches it); None when
    no window holds a symmetric mark with a clear signal."""
    r = max(float(radius), 4.0)
    while r <= 128:
        got = symmetric_centre(image, u, v, 2 * r, max_shift=r)
        if (got is not None and got.score > 0.5 and got.signal > MIN_SIGNAL
                and max(got.sigma_u, got.sigma_v) < 0.3
                and math.hypot(got.u - u, got.v - v) <= 2 * r):
            return got
        r *= 2
    return None
