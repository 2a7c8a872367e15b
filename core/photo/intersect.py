"""Forward intersection of a stereo pair and its precision (§10), vectorised over points.

Given the two projection centres S_L, S_R (m), the rotations M_L, M_R (§2) and focal lengths,
every point measured on both images is intersected by rigorous least squares on its four image
coordinates (x_L, z_L, x_R, z_R) with E, N, H unknown: Gauss–Newton, started from the midpoint of
the shortest segment between the two rays (ray of an image point: Mᵀ·(x, f, z) from the station).
The geometry here is Cartesian; the caller adds the curvature correction of the heights.

Everything works on arrays of n points at once: no Python loop over points (10 000 points are
one batch of 3×3 solves per iteration).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from core.base.hints import Theta

OK, NOT_CONVERGED, BEHIND, PARALLEL, NOT_FINITE = 1, 0, -3, -5, -4
MIN_ANGLE_DEG = 0.5  # below it the rays are nearly parallel: no coordinates rather than absurd ones
TOL_M = 1e-9  # stop when every correction is below this (m)
MAX_ITER = 20


def rays(m: np.ndarray, f: float, x: np.ndarray, z: np.ndarray) -> np.ndarray:
    """Object-frame directions Mᵀ·(x, f, z) of image points, shape (n, 3)."""
    return np.column_stack([x, np.full(len(x), float(f)), z]) @ m


def project(m: np.ndarray, f: float, s: np.ndarray,
            p: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Image coordinates x, z (mm) of points p (n, 3) seen from s (3,) through the rotation m
    (3, 3), and the depth v1 (m): three arrays (n,)."""
    v = (p - s) @ m.T
    with np.errstate(divide="ignore", invalid="ignore"):
        return f * v[:, 0] / v[:, 1], f * v[:, 2] / v[:, 1], v[:, 1]


def midpoint(sl: np.ndarray, rl: np.ndarray, sr: np.ndarray,
             rr: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Midpoint of the shortest segment between the lines sl + s·rl and sr + t·rr, with s, t.

    sl, sr: (3,) stations; rl, rr: (n, 3) ray directions. Returns p (n, 3), s, t (n,)."""
    w0 = sl - sr
    a = (rl * rl).sum(1)
    b = (rl * rr).sum(1)
    c = (rr * rr).sum(1)
    d = rl @ w0
    e = rr @ w0
    den = a * c - b * b
    with np.errstate(divide="ignore", invalid="ignore"):
        s = (b * e - c * d) / den
        t = (a * e - b * d) / den
    p = (sl + s[:, None] * rl + sr + t[:, None] * rr) / 2.0
    return p, s, t


def intersection_angle(rl: np.ndarray, rr: np.ndarray) -> np.ndarray:
    """Angle between the two rays rl, rr (n, 3) at the point, degrees (n,)."""
    cross = np.linalg.norm(np.cross(rl, rr), axis=1)
    return np.degrees(np.arctan2(cross, (rl * rr).sum(1)))


@dataclass
class Intersection:
    """Per point: status, Cartesian position (m), design (n, 4, 3), residuals (mm), angle (°)."""

    status: np.ndarray
    p: np.ndarray
    a: np.ndarray
    resid: np.ndarray  # computed − measured: x_L, z_L, x_R, z_R
    gamma_deg: np.ndarray
    iterations: int


def intersect(sl: ArrayLike, ml: np.ndarray, fl: float, sr: ArrayLike, mr: np.ndarray, fr: float,
              obs: ArrayLike) -> Intersection:
    """Intersect the rays of n points measured on both images (§10), by least squares.

    Parameters
    ----------
    sl, sr : array_like, shape (3,)
        Projection centres of the left and right images (E, N, H), m.
    ml, mr : ndarray, shape (3, 3)
        Rotations of the images (image to object frame), from α, ω, κ.
    fl, fr : float
        Focal lengths, mm.
    obs : array_like, shape (n, 4)
        Measured x_L, z_L, x_R, z_R of each point, mm.

    Returns
    -------
    Intersection
        ``status`` (n,): OK, PARALLEL (rays closer than 0.5°), BEHIND (they meet behind a
        camera) or NOT_FINITE; ``p`` (n, 3) the points, m (NaN unless OK); ``a`` (n, 4, 3) the
        design matrices; ``resid`` (n, 4) computed − measured, mm; ``gamma_deg`` (n,) the
        intersection angles, degrees.
    """
    obs = np.asarray(obs, dtype=float).reshape(-1, 4)
    n = len(obs)
    sl, sr = np.asarray(sl, float), np.asarray(sr, float)
    status = np.full(n, OK)
    finite = np.isfinite(obs).all(1)
    status[~finite] = NOT_FINITE
    ob = np.where(finite[:, None], obs, 0.0)
    rl, rr = rays(ml, fl, ob[:, 0], ob[:, 1]), rays(mr, fr, ob[:, 2], ob[:, 3])
    gamma = intersection_angle(rl, rr)
    p, s, t = midpoint(sl, rl, sr, rr)
    parallel = finite & ~(gamma >= MIN_ANGLE_DEG)
    status[parallel] = PARALLEL
    status[(status == OK) & ~((s > 0) & (t > 0))] = BEHIND  # the rays meet behind a camera
    p[status != OK] = np.nan
    a = np.full((n, 4, 3), np.nan)
    resid = np.full((n, 4), np.nan)
    idx = np.flatnonzero(status == OK)
    # The loop works on columns (E, N, H each a contiguous vector): a few hundred vector
    # operations per iteration instead of n small matrix products.
    pe, pn, ph = (p[idx, j].copy() for j in range(3))
    meas = [ob[idx, j] for j in range(4)]
    it = 0
    while len(idx):
        rows, res = [], []
        for m, f, s, j in ((ml, fl, sl, 0), (mr, fr, sr, 2)):
            x, z, ax, az = _rows(m, f, s, pe, pn, ph)
            rows += [ax, az]
            res += [x - meas[j], z - meas[j + 1]]
        if it >= MAX_ITER:
            status[idx] = NOT_CONVERGED
            break
        de, dn, dh = _step(rows, res)
        with np.errstate(invalid="ignore"):
            step = np.fmax(np.fmax(np.abs(de), np.abs(dn)), np.abs(dh))
            step[~np.isfinite(de + dn + dh)] = 0.0  # undetermined: NOT_FINITE below, not a wait
        pe, pn, ph = pe + de, pn + dn, ph + dh
        it += 1
        if not (step < TOL_M).all():
            continue
        rows, res = [], []  # design and residuals at the position returned
        for m, f, s, j in ((ml, fl, sl, 0), (mr, fr, sr, 2)):
            x, z, ax, az = _rows(m, f, s, pe, pn, ph)
            rows += [ax, az]
            res += [x - meas[j], z - meas[j + 1]]
        break
    if len(idx):
        p[idx] = np.column_stack([pe, pn, ph])
        a[idx] = np.stack([np.column_stack(r) for r in rows], axis=1)
        resid[idx] = np.column_stack(res)
        bad = ~np.isfinite(p[idx]).all(1) & (status[idx] == OK)
        status[idx[bad]] = NOT_FINITE
    depth_l = ((p - sl) @ ml.T)[:, 1]
    depth_r = ((p - sr) @ mr.T)[:, 1]
    status[(status == OK) & ~((depth_l > 0) & (depth_r > 0))] = BEHIND
    p[status != OK] = np.nan
    return Intersection(status, p, a, resid, gamma, it)


def _rows(m: np.ndarray, f: float, s: np.ndarray, pe: np.ndarray, pn: np.ndarray, ph: np.ndarray
          ) -> tuple[np.ndarray, np.ndarray, list[np.ndarray], list[np.ndarray]]:
    """x, z and the rows ∂x/∂(E, N, H), ∂z/∂(E, N, H) as lists of three vectors."""
    de, dn, dh = pe - s[0], pn - s[1], ph - s[2]
    v0 = m[0, 0] * de + m[0, 1] * dn + m[0, 2] * dh
    v1 = m[1, 0] * de + m[1, 1] * dn + m[1, 2] * dh
    v2 = m[2, 0] * de + m[2, 1] * dn + m[2, 2] * dh
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = 1.0 / v1
    x, z = f * v0 * inv, f * v2 * inv
    ax = [(f * m[0, j] - x * m[1, j]) * inv for j in range(3)]
    az = [(f * m[2, j] - z * m[1, j]) * inv for j in range(3)]
    return x, z, ax, az


def _step(rows: list[list[np.ndarray]],
          res: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The Gauss–Newton correction −(AᵀA)⁻¹Aᵀr, the symmetric 3×3 solved by its cofactors."""
    n00, n01, n02, n11, n12, n22 = (sum(r[i] * r[j] for r in rows) for i, j in
                                    ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)))
    g0, g1, g2 = (sum(r[j] * e for r, e in zip(rows, res, strict=True)) for j in range(3))
    c00, c01, c02 = n11 * n22 - n12 * n12, n02 * n12 - n01 * n22, n01 * n12 - n02 * n11
    c11, c12, c22 = n00 * n22 - n02 * n02, n01 * n02 - n00 * n12, n00 * n11 - n01 * n01
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = -1.0 / (n00 * c00 + n01 * c01 + n02 * c02)
    return (np.asarray((c00 * g0 + c01 * g1 + c02 * g2) * inv),
            np.asarray((c01 * g0 + c11 * g1 + c12 * g2) * inv),
            np.asarray((c02 * g0 + c12 * g1 + c22 * g2) * inv))


def image_design(theta: Theta, f: float, s: np.ndarray, p: np.ndarray) -> np.ndarray:
    """∂(x, z)/∂(α, ω, κ) of points p (n, 3) seen from s (3,): (n, 2, 3). Uses the solver's own
    derivatives: x = f N1/N2 does not change when the direction d = P − S is scaled."""
    from core.photo.geometry import project_design

    _, _, _, a = project_design(theta, p - s, f)
    n = len(p)
    return np.stack([a[:n], a[n:]], axis=1)


def covariances(a: np.ndarray, sigma_xz: float, b: np.ndarray | None = None,
                cov_theta: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Σ_image = σ²(AᵀA)⁻¹ and Σ_total = G(σ² I + B Σ_θ Bᵀ)Gᵀ, G = (AᵀA)⁻¹Aᵀ (n, 3, 3) each.

    ``a`` (n, 4, 3) is the design by E, N, H; ``b`` (n, 4, 6) by the angles of both images and
    ``cov_theta`` (6, 6) their covariance. Without them Σ_total is Σ_image.
    """
    at = np.swapaxes(a, 1, 2)
    q = _inverse(at @ a)
    s2 = sigma_xz ** 2
    image = s2 * q
    if b is None or cov_theta is None:
        return image, image.copy()
    # G(σ²I + BΣ_θBᵀ)Gᵀ = σ²Q + (GB)Σ_θ(GB)ᵀ, since GGᵀ = Q: one (3, 6) product per point.
    h = q @ (at @ b)
    total = image + h @ cov_theta @ np.swapaxes(h, 1, 2)
    return image, total


def _inverse(nrm: np.ndarray) -> np.ndarray:
    """Inverses of symmetric 3×3 matrices (n, 3, 3) by cofactors; NaN where singular."""
    n00, n01, n02 = nrm[:, 0, 0], nrm[:, 0, 1], nrm[:, 0, 2]
    n11, n12, n22 = nrm[:, 1, 1], nrm[:, 1, 2], nrm[:, 2, 2]
    c = np.empty_like(nrm)
    c[:, 0, 0], c[:, 0, 1], c[:, 0, 2] = n11 * n22 - n12 * n12, n02 * n12 - n01 * n22, \
        n01 * n12 - n02 * n11
    c[:, 1, 1], c[:, 1, 2], c[:, 2, 2] = n00 * n22 - n02 * n02, n01 * n02 - n00 * n12, \
        n00 * n11 - n01 * n01
    c[:, 1, 0], c[:, 2, 0], c[:, 2, 1] = c[:, 0, 1], c[:, 0, 2], c[:, 1, 2]
    det = n00 * c[:, 0, 0] + n01 * c[:, 0, 1] + n02 * c[:, 0, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where((np.abs(det) > 0)[:, None, None], c / det[:, None, None], np.nan)


def ellipse(cov: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Plan error ellipse from Σ (n, 3, 3): semi-axes a ≥ b (m), the azimuth of a (°, [0, 180)),
    each (n,)."""
    ee, nn, en = cov[:, 0, 0], cov[:, 1, 1], cov[:, 0, 1]
    mean = (ee + nn) / 2.0
    rad = np.sqrt(((ee - nn) / 2.0) ** 2 + en ** 2)
    a = np.sqrt(mean + rad)
    b = np.sqrt(np.maximum(mean - rad, 0.0))
    phi = 0.5 * np.degrees(np.arctan2(2.0 * en, ee - nn))  # from E, counter-clockwise
    return a, b, (90.0 - phi) % 180.0


def planar_intersection(sl: Sequence[float] | np.ndarray, sr: Sequence[float] | np.ndarray,
                        lam_l: ArrayLike, lam_r: ArrayLike
                        ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """E, N of the intersection of the directions λ_L, λ_R (degrees) from the stations, and the
    horizontal distances D_L, D_R; NaN where the directions are nearly parallel or meet behind.

    sl, sr: stations (at least E, N); lam_l, lam_r: (n,) degrees. Returns en (n, 2) and D_L, D_R
    (n,)."""
    ul = np.column_stack([np.sin(np.radians(lam_l)), np.cos(np.radians(lam_l))])
    ur = np.column_stack([np.sin(np.radians(lam_r)), np.cos(np.radians(lam_r))])
    w = np.asarray(sr[:2], float) - np.asarray(sl[:2], float)
    den = ul[:, 0] * ur[:, 1] - ul[:, 1] * ur[:, 0]
    with np.errstate(divide="ignore", invalid="ignore"):
        dl = (w[0] * ur[:, 1] - w[1] * ur[:, 0]) / den
        dr = (w[0] * ul[:, 1] - w[1] * ul[:, 0]) / den
    bad = ~(np.abs(den) >= math.sin(math.radians(MIN_ANGLE_DEG))) | ~(dl > 0) | ~(dr > 0)
    en = np.asarray(sl[:2], float) + dl[:, None] * ul
    en[bad] = np.nan
    dl, dr = np.where(bad, np.nan, dl), np.where(bad, np.nan, dr)
    return en, dl, dr
