"""Area-based matching of one point between two plates (§13): normalised cross-correlation for
the candidates, least-squares matching (LSM) to sub-pixel.

Pixel coordinates as §9: u along the row, v down, (0, 0) the centre of the top-left pixel; an
image is a 2-D float array indexed ``[v, u]``. Nothing here knows about field books or cameras:
``core.run.match_book`` turns the orientation into a search region and calls these.

LSM (Grün 1985): the template g1 around the point on the source plate is modelled as
``r0 + r1·g2(t + A·(q − c))`` of the target plate g2, with q the template's pixels, c its centre,
t the target position of c, A (2 × 2) the local affine map and r0, r1 the linear radiometry;
eight unknowns by Gauss–Newton, σ0² = vᵀv / (n − 8), and the covariance σ0²(JᵀJ)⁻¹.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy import fft as sp_fft
from scipy import ndimage, signal

#: half the side of the matching window, px (a 25 × 25 template)
HALF = 12
MAX_ITER = 30
TOL_PX = 5e-3  # a step of t and of A·(half) below this ends the iteration (σ is ~0.02 px)
MAX_DRIFT_PX = 3.0  # LSM that walks further from its start than this found something else
#: LSM weighs the template's pixels by a Gaussian of this σ (in half-windows): the patch's edge,
#: where a surface that is not a plane departs most from the affine model, counts least
WEIGHT_SIGMA = 0.6
#: Immerkær's noise estimator: the Laplacian difference kernel, weight sqrt(π/2)/6
_NOISE_KERNEL = np.array([[1.0, -2.0, 1.0], [-2.0, 4.0, -2.0], [1.0, -2.0, 1.0]])


@dataclass
class LsmResult:
    """The target position of the source point, its σ, and how the adjustment went."""

    u: float
    v: float
    sigma_u: float  # px, 1σ from σ0²Q
    sigma_v: float
    rho: float  # correlation of the template and the fitted target patch
    converged: bool
    iterations: int
    affine: np.ndarray = field(default_factory=lambda: np.eye(2))  # A, (2, 2)
    cov: np.ndarray = field(default_factory=lambda: np.full((2, 2), np.nan))  # of (u, v), px²
    sigma0: float = math.nan  # grey values


def noise_sigma(image: np.ndarray, max_side: int = 1024) -> float:
    """Standard deviation of white noise in ``image`` (grey values), by Immerkær (1996) on a
    central crop of at most ``max_side`` px: a fast, texture-robust estimate."""
    h, w = image.shape
    v0, u0 = max(0, (h - max_side) // 2), max(0, (w - max_side) // 2)
    crop = np.asarray(image[v0:v0 + max_side, u0:u0 + max_side], dtype=float)
    if min(crop.shape) < 3:
        return 0.0
    conv = signal.convolve2d(crop, _NOISE_KERNEL, mode="valid")
    return float(math.sqrt(math.pi / 2.0) * np.abs(conv).mean() / 6.0)


def patch(image: np.ndarray, u: int, v: int, half: int) -> np.ndarray | None:
    """The (2·half + 1)² pixels around integer (u, v), or None where they leave the image."""
    h, w = image.shape
    if u - half < 0 or v - half < 0 or u + half >= w or v + half >= h:
        return None
    return np.asarray(image[v - half:v + half + 1, u - half:u + half + 1], dtype=float)


def ncc_map(region: np.ndarray, template: np.ndarray) -> np.ndarray:
    """Normalised cross-correlation of ``template`` at every position where it fits wholly in
    ``region`` ('valid' mode): element [i, j] is the NCC with the template's top-left pixel at
    [i, j]; NaN where the region is flat."""
    return ncc_maps(region, [template])[0]


def _box_sums(r: np.ndarray, kh: int, kw: int) -> np.ndarray:
    """Sums of ``r`` over every kh × kw window ('valid'), from an integral image."""
    c = np.zeros((r.shape[0] + 1, r.shape[1] + 1))
    c[1:, 1:] = r.cumsum(0).cumsum(1)
    return c[kh:, kw:] - c[:-kh, kw:] - c[kh:, :-kw] + c[:-kh, :-kw]


def ncc_maps(region: np.ndarray, templates: list[np.ndarray]) -> np.ndarray:
    """``ncc_map`` of several templates of one shape over one region, (k, H', W'): the
    region's transform and local sums are computed once (circular correlation of the padded
    region: exact on the valid part)."""
    r = np.asarray(region, dtype=float)
    kh, kw = templates[0].shape
    h, w = r.shape
    s1, s2 = _box_sums(r, kh, kw), _box_sums(r * r, kh, kw)
    var = np.maximum(s2 - s1 * s1 / (kh * kw), 0.0)
    flat = ~(var > 1e-9 * max(1.0, float(np.abs(s2).max())))
    root = np.sqrt(var)
    shape = (sp_fft.next_fast_len(h, real=True), sp_fft.next_fast_len(w, real=True))
    fr = sp_fft.rfft2(r, shape)
    out = np.empty((len(templates), *var.shape))
    for k, template in enumerate(templates):
        t = template - template.mean()
        tn = math.sqrt(float((t * t).sum()))
        num = sp_fft.irfft2(fr * sp_fft.rfft2(t[::-1, ::-1], shape), shape)
        with np.errstate(divide="ignore", invalid="ignore"):
            out[k] = num[kh - 1:h, kw - 1:w] / (tn * root)
        out[k][flat] = np.nan
    return np.clip(out, -1.0, 1.0)


def warped_templates(source: np.ndarray, u: int, v: int, half: int,
                     maps: list[np.ndarray]) -> list[np.ndarray] | None:
    """The source around integer (u, v) as the target would show it under each local affine
    map A (2, 2) of ``maps``: T(q) = source((u, v) + A⁻¹q), bicubic; None near the edge."""
    reach = int(math.ceil(half * max(float(np.abs(np.linalg.inv(a)).sum(1).max())
                                     for a in maps))) + 3
    piece = patch(source, u, v, reach)
    if piece is None:
        return None
    coef = ndimage.spline_filter(piece, order=3, mode="nearest")
    dv, du = np.mgrid[-half:half + 1, -half:half + 1].astype(float)
    out = []
    for a in maps:
        b = np.linalg.inv(a)
        su = b[0, 0] * du + b[0, 1] * dv + reach
        sv = b[1, 0] * du + b[1, 1] * dv + reach
        out.append(ndimage.map_coordinates(coef, [sv, su], order=3, mode="nearest",
                                           prefilter=False))
    return out


def parabola_peak(scores: np.ndarray, i: int, j: int) -> tuple[float, float]:
    """Sub-pixel peak of a 2-D score map at its integer maximum [i, j], a parabola through the
    neighbours along each axis (correlation alone, the baseline LSM is measured against)."""
    def one(a: float, b: float, c: float) -> float:
        den = a - 2.0 * b + c
        return 0.0 if not (math.isfinite(den) and den < 0) else float(np.clip(
            0.5 * (a - c) / den, -0.5, 0.5))
    h, w = scores.shape
    di = one(scores[i - 1, j], scores[i, j], scores[i + 1, j]) if 0 < i < h - 1 else 0.0
    dj = one(scores[i, j - 1], scores[i, j], scores[i, j + 1]) if 0 < j < w - 1 else 0.0
    return di, dj


def lsm(template: np.ndarray, target: np.ndarray, u0: float, v0: float,
        affine0: np.ndarray | None = None, offset: tuple[float, float] = (0.0, 0.0),
        max_iter: int = MAX_ITER) -> LsmResult:
    """Least-squares matching of ``template`` (square, odd side) on ``target``.

    Parameters
    ----------
    template : ndarray (n, n)
        The source plate's pixels around the point, centred on an integer pixel c.
    target : ndarray (H, W)
        The target plate (or a part of it; positions are in its pixels).
    u0, v0 : float
        Approximate target position of the template's centre c.
    affine0 : ndarray (2, 2), optional
        Approximate affine map A of template offsets (du, dv) onto the target (identity).
    offset : (float, float)
        The point's own offset from c on the source plate (px): the result is the target of
        c + offset, i.e. t + A·offset, with its covariance through t and A.
    max_iter : int
        Gauss–Newton iterations at most.

    Returns
    -------
    LsmResult
        Position, σ, the final correlation ρ and whether it converged (a fit that leaves the
        target, degenerates or walks more than ``MAX_DRIFT_PX`` is not converged).
    """
    n = template.shape[0]
    half = n // 2
    g1 = np.asarray(template, dtype=float).ravel()
    dv, du = np.mgrid[-half:half + 1, -half:half + 1].astype(float)
    du, dv = du.ravel(), dv.ravel()
    p = np.exp(-(du * du + dv * dv) / (2.0 * (WEIGHT_SIGMA * half) ** 2))
    sp = np.sqrt(p)
    a = np.eye(2) if affine0 is None else np.asarray(affine0, dtype=float).copy()
    t = np.array([u0, v0], dtype=float)
    # The target piece the fit can reach, its spline coefficients and its gradients, once.
    # (room for A to grow by half again: a shear the start underestimated)
    reach = int(math.ceil(half * (0.5 + max(1.0, float(np.abs(a).sum(1).max())))
                          + MAX_DRIFT_PX + 4))
    cu, cv = int(round(u0)), int(round(v0))
    h, w = target.shape
    lo_u, lo_v = max(0, cu - reach), max(0, cv - reach)
    piece = np.asarray(target[lo_v:min(h, cv + reach + 1), lo_u:min(w, cu + reach + 1)],
                       dtype=float)
    if min(piece.shape) < n:
        return LsmResult(math.nan, math.nan, math.nan, math.nan, math.nan, False, 0, a)
    gv, gu = np.gradient(piece)
    coef = [ndimage.spline_filter(x, order=3, mode="nearest") for x in (piece, gu, gv)]
    r0, r1 = 0.0, 1.0
    off = np.asarray(offset, dtype=float)
    ok, done, jac, res, g2 = False, 0, None, None, None
    while done < max_iter:
        done += 1
        pu = t[0] + a[0, 0] * du + a[0, 1] * dv - lo_u
        pv = t[1] + a[1, 0] * du + a[1, 1] * dv - lo_v
        if (pu.min() < 1 or pv.min() < 1 or pu.max() > piece.shape[1] - 2
                or pv.max() > piece.shape[0] - 2):
            break
        g2, gx, gy = (ndimage.map_coordinates(c, [pv, pu], order=3, mode="nearest",
                                              prefilter=False) for c in coef)
        if done == 1 and g2.std() > 0:  # start the radiometry from the patches' moments: a
            r1 = float(g1.std() / g2.std())  # plate scanned 256× brighter is no worse a start
            r0 = float(g1.mean() - r1 * g2.mean())
        res = g1 - (r0 + r1 * g2)
        ru, rv = r1 * gx, r1 * gy
        jac = np.column_stack([ru, rv, ru * du, ru * dv, rv * du, rv * dv, np.ones_like(g2), g2])
        step, *_ = np.linalg.lstsq(jac * sp[:, None], res * sp, rcond=None)
        t += step[:2]
        a += step[2:6].reshape(2, 2)
        r0 += step[6]
        r1 += step[7]
        det = float(np.linalg.det(a))
        if not (0.25 < det < 4.0) or r1 <= 0 or np.hypot(*(t - [u0, v0])) > MAX_DRIFT_PX:
            break
        if max(abs(step[0]), abs(step[1]), half * float(np.abs(step[2:6]).max())) < TOL_PX:
            ok = True
            break
    if jac is None or res is None or g2 is None:
        return LsmResult(math.nan, math.nan, math.nan, math.nan, math.nan, False, done, a)
    # Weighted least squares on white noise: the covariance is the sandwich
    # N⁻¹ (Jᵀ P² J) N⁻¹ σ², with σ² from vᵀPv, whose expectation is σ² (tr P − tr(N⁻¹ Jᵀ P² J)).
    jw = jac * p[:, None]
    try:
        ninv = np.linalg.inv(jac.T @ jw)
    except np.linalg.LinAlgError:
        ninv = np.full((8, 8), np.nan)
    meat = jw.T @ jw
    red = float(p.sum() - np.trace(ninv @ meat))
    s0 = math.sqrt(float(res @ (p * res)) / red) if red > 0 else math.nan
    q = ninv @ meat @ ninv
    # the point c + offset maps to t + A·offset: its Jacobian in (t, A)
    jp = np.zeros((2, 8))
    jp[0, 0] = jp[1, 1] = 1.0
    jp[0, 2], jp[0, 3], jp[1, 4], jp[1, 5] = off[0], off[1], off[0], off[1]
    cov = s0 * s0 * (jp @ q[:8, :8] @ jp.T)
    pos = t + a @ off
    rho = float(np.corrcoef(g1, g2)[0, 1]) if g2.std() > 0 and g1.std() > 0 else math.nan
    return LsmResult(float(pos[0]), float(pos[1]), float(math.sqrt(max(cov[0, 0], 0.0))),
                     float(math.sqrt(max(cov[1, 1], 0.0))), rho, ok, done, a, cov, s0)
