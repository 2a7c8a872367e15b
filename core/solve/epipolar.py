"""Where a point measured on one plate can be on the other (§13): the epipolar line between the
depths the scene allows, or a control point's predicted 3σ ellipse.

A plate here is a ``View``: its station (m), its rotation M (formula (1), object frame), f (mm),
its interior orientation (px ↔ mm) and the covariance of (α, ω, κ) (rad²). The apparent ray of a
pixel is Mᵀ·(x, f, z) from the station; the point at horizontal distance D along it stands c(D)
higher (§10), and the other station sees it c(D') lower: so the "line" is the image of that
curve, sampled densely enough (≤ 0.5 px a step) to be treated as a polyline.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from core.book.stations import Stations
from core.photo.geometry import rotation
from core.photo.interior import InteriorResult

STEP_PX = 0.5  # the polyline's spacing
MAX_VERTICES = 40_000
DEPTH_MARGIN = 1.25  # the scene's depths widened by this factor each way
EPS_RAD = 1e-6  # for the numerical derivative of the line by the angles


@dataclass
class View:
    """One oriented plate: station (3,), angles (α, ω, κ) radians in the object frame, f (mm),
    interior orientation and the covariance of the angles (3, 3) rad²."""

    station: np.ndarray
    angles: tuple[float, float, float]
    f: float
    interior: InteriorResult
    cov: np.ndarray

    @property
    def m(self) -> np.ndarray:
        return rotation(*self.angles)

    def ray(self, u: float, v: float) -> np.ndarray:
        """Apparent object direction (3,) of pixel (u, v)."""
        x, z = self.interior.to_mm(u, v)
        return np.array([float(x), self.f, float(z)]) @ self.m

    def pixels(self, p: np.ndarray, st: Stations, m: np.ndarray | None = None
               ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(u, v) of true points p (n, 3) as this plate sees them (c(D) lower), and whether
        they are in front of it."""
        m = self.m if m is None else m
        rel = np.atleast_2d(p) - self.station
        rel = rel - np.column_stack([np.zeros((len(rel), 2)),
                                     st.c(np.hypot(rel[:, 0], rel[:, 1]))])
        cam = rel @ m.T
        ahead = cam[:, 1] > 0
        with np.errstate(divide="ignore", invalid="ignore"):
            x, z = self.f * cam[:, 0] / cam[:, 1], self.f * cam[:, 2] / cam[:, 1]
        u, v = self.interior.to_px(x, z)
        return np.asarray(u, float), np.asarray(v, float), ahead


def depth_range(distances: np.ndarray, base: float) -> tuple[float, float]:
    """The horizontal distances a point may have, from those of the scene's known points (m):
    their range widened by ``DEPTH_MARGIN``; without any, 2 to 200 bases."""
    d = np.asarray(distances, dtype=float)
    d = d[np.isfinite(d) & (d > 0)]
    if not len(d):
        return 2.0 * base, 200.0 * base
    return float(d.min() / DEPTH_MARGIN), float(d.max() * DEPTH_MARGIN)


def _curve(src: View, dst: View, st: Stations, ray: np.ndarray, depths: np.ndarray,
           m_dst: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    r = math.hypot(ray[0], ray[1])
    p = src.station + np.outer(depths / r, ray)
    p[:, 2] += st.c(depths)
    return dst.pixels(p, st, m_dst)


@dataclass
class Line:
    """The epipolar polyline on the target plate: vertices (n, 2) px and the depth (m) of each,
    and the 1σ of the line across itself from both orientations (px)."""

    vertices: np.ndarray
    depths: np.ndarray
    sigma_px: float

    def distance(self, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Distance (px) of pixels from the polyline (to a quarter of a step)."""
        tree = cKDTree(self.vertices)
        d, _ = tree.query(np.column_stack([np.ravel(u), np.ravel(v)]))
        return np.asarray(d).reshape(np.shape(u))

    def depth_at(self, u: float, v: float) -> float:
        i = int(np.argmin(np.hypot(self.vertices[:, 0] - u, self.vertices[:, 1] - v)))
        return float(self.depths[i])


def epipolar(src: View, dst: View, st: Stations, u: float, v: float,
             depths: tuple[float, float]) -> Line | None:
    """The epipolar line on ``dst`` of pixel (u, v) of ``src`` between ``depths`` (m); None when
    no part of it lies in front of ``dst``."""
    ray = src.ray(u, v)
    lo, hi = depths
    ends = _curve(src, dst, st, ray, np.array([lo, hi]))
    length = float(np.hypot(ends[0][1] - ends[0][0], ends[1][1] - ends[1][0]))
    n = int(min(MAX_VERTICES, max(2, math.ceil(length / STEP_PX) + 1))) \
        if math.isfinite(length) else MAX_VERTICES
    inv = np.linspace(1.0 / lo, 1.0 / hi, n)  # even steps on the plate: even in 1/D
    depth = 1.0 / inv
    uu, vv, ahead = _curve(src, dst, st, ray, depth)
    keep = ahead & np.isfinite(uu) & np.isfinite(vv)
    if not keep.any():
        return None
    verts = np.column_stack([uu[keep], vv[keep]])
    return Line(verts, depth[keep], _sigma_across(src, dst, st, u, v, verts, depth[keep]))


def _sigma_across(src: View, dst: View, st: Stations, u: float, v: float, verts: np.ndarray,
                  depth: np.ndarray) -> float:
    """1σ (px) of the line across itself, the largest of its two ends and its middle, from the
    covariance of both plates' angles (numerical derivatives)."""
    n = len(verts)
    return max(_sigma_at(src, dst, st, u, v, verts, depth, k) for k in {0, n // 2, n - 1})


def _sigma_at(src: View, dst: View, st: Stations, u: float, v: float, verts: np.ndarray,
              depth: np.ndarray, k: int) -> float:
    i, j = max(k - 1, 0), min(k + 1, len(verts) - 1)
    t = verts[j] - verts[i]
    if not np.hypot(*t) > 0:
        return 0.0
    normal = np.array([-t[1], t[0]]) / np.hypot(*t)
    d0 = np.array([depth[k]])
    base = np.array([c[0] for c in _curve(src, dst, st, src.ray(u, v), d0)[:2]])
    jac = np.zeros(6)
    for which, view in ((0, src), (1, dst)):
        for a in range(3):
            ang = list(view.angles)
            ang[a] += EPS_RAD
            if which == 0:
                moved = View(view.station, (ang[0], ang[1], ang[2]), view.f, view.interior,
                             view.cov)
                uu, vv, _ = _curve(moved, dst, st, moved.ray(u, v), d0)
            else:
                uu, vv, _ = _curve(src, dst, st, src.ray(u, v), d0, rotation(*ang))
            jac[3 * which + a] = float(normal @ (np.array([uu[0], vv[0]]) - base)) / EPS_RAD
    cov = np.zeros((6, 6))
    cov[:3, :3], cov[3:, 3:] = src.cov, dst.cov
    return math.sqrt(max(float(jac @ np.nan_to_num(cov) @ jac), 0.0))


def local_affine(src: View, dst: View, st: Stations | None, u: float, v: float,
                 depth: float | None) -> np.ndarray:
    """∂(u', v')/∂(u, v) (2, 2) of the map from ``src`` pixels to ``dst`` pixels for a surface
    at the constant horizontal distance ``depth`` (None: at infinity, the rotation alone)."""
    def image(uu: float, vv: float) -> np.ndarray:
        ray = src.ray(uu, vv)
        if depth is None:
            cam = dst.m @ ray
            x, z = dst.f * cam[0] / cam[1], dst.f * cam[2] / cam[1]
            pu, pv = dst.interior.to_px(x, z)
            return np.array([float(pu), float(pv)])
        assert st is not None  # a finite depth is only known with the stations
        pu, pv, _ = _curve(src, dst, st, ray, np.array([depth]))
        return np.array([pu[0], pv[0]])
    c = image(u, v)
    return np.column_stack([image(u + 1.0, v) - c, image(u, v + 1.0) - c])


def ellipse_pixels(u0: float, v0: float, cov: np.ndarray, widen_px: float = 1.0,
                   k: float = 3.0) -> tuple[np.ndarray, np.ndarray]:
    """Integer pixels (u, v) inside the ``k``σ ellipse of covariance ``cov`` (2, 2) px² around
    (u0, v0), its semi-axes lengthened by ``widen_px``."""
    w, vecs = np.linalg.eigh(np.nan_to_num(np.asarray(cov, float)))
    axes = k * np.sqrt(np.maximum(w, 0.0)) + widen_px
    r = int(math.ceil(float(axes.max()))) + 1
    vv, uu = np.mgrid[int(round(v0)) - r:int(round(v0)) + r + 1,
                      int(round(u0)) - r:int(round(u0)) + r + 1]
    d = np.column_stack([uu.ravel() - u0, vv.ravel() - v0]) @ vecs
    inside = ((d / axes) ** 2).sum(1) <= 1.0
    return uu.ravel()[inside], vv.ravel()[inside]
