"""The shapes of fiducial marks as signed distances, and their pictures (§12).

A mark is drawn in its own frame (px, centred on the mark's point, rotated by θ): a ``cross``
(two bars of half-length L and width w), a ``dot`` (a disc of radius L), a ``ring`` (a circle of
radius L, line width w) or a ``corner`` (two bars of width w from the point along +x and +y of
the frame, turned by a quarter turn per ``quadrant``; its point is where the bars' centre lines
meet). The signed distance (negative inside) gives both an anti-aliased picture of a blurred mark,
Φ(−d/s) (the coarse search's templates and the corner's least-squares model), and a sharp one
for the synthetic truth (its coverage of each pixel, sampled 8× finer per axis).
"""

from __future__ import annotations

import math

import numpy as np
from scipy.special import ndtr

TYPES = ("cross", "dot", "ring", "corner")
#: which shapes are symmetric about their point (a half turn leaves them unchanged)
SYMMETRIC = {"cross": True, "dot": True, "ring": True, "corner": False}
#: line width of a template relative to the mark's size (its full extent 2L)
WIDTH_RATIO = 0.08
LONG = 1e5  # a bar that runs out of any window


def _box(x: np.ndarray, y: np.ndarray, cx: float, cy: float, hx: float,
         hy: float) -> np.ndarray:
    """Signed distance to the axis-aligned box centred at (cx, cy) with half-sizes hx, hy."""
    dx, dy = np.abs(x - cx) - hx, np.abs(y - cy) - hy
    outside = np.hypot(np.maximum(dx, 0.0), np.maximum(dy, 0.0))
    return outside + np.minimum(np.maximum(dx, dy), 0.0)


def signed_distance(kind: str, x: np.ndarray, y: np.ndarray, half: float, width: float,
                    theta: float = 0.0, quadrant: int = 0) -> np.ndarray:
    """Signed distance (px, negative inside) of points (x, y) from the mark centred at 0.

    ``half`` is L (a cross's half-length, a dot's or a ring's radius, a corner's arm length),
    ``width`` the line width, ``theta`` the frame's turn (rad, as u turns towards v)."""
    a = theta + quadrant * math.pi / 2
    c, s = math.cos(a), math.sin(a)
    xr, yr = c * x + s * y, -s * x + c * y
    hw = width / 2
    if kind == "cross":
        return np.minimum(_box(xr, yr, 0, 0, half, hw), _box(xr, yr, 0, 0, hw, half))
    if kind == "dot":
        return np.hypot(xr, yr) - half
    if kind == "ring":
        return np.abs(np.hypot(xr, yr) - half) - hw
    if kind == "corner":
        mid = (half - hw) / 2  # each bar runs from −w/2 to L along its own axis
        return np.minimum(_box(xr, yr, mid, 0, (half + hw) / 2, hw),
                          _box(xr, yr, 0, mid, hw, (half + hw) / 2))
    raise ValueError(kind)


def blurred(kind: str, x: np.ndarray, y: np.ndarray, half: float, width: float,
            blur: float, theta: float = 0.0, quadrant: int = 0) -> np.ndarray:
    """The mark's ink, 0…1, as a Gaussian blur of σ ``blur`` px sees it. Crosses and corners
    are two bars less their common square, and a blurred bar is a product of two edges, so
    theirs is exact; a dot's or a ring's edge is the error function of the distance."""
    s = max(blur, 0.3)
    if kind in ("cross", "corner"):
        a = theta + quadrant * math.pi / 2
        c, sn = math.cos(a), math.sin(a)
        xr, yr = c * x + sn * y, -sn * x + c * y
        hw = width / 2
        lo = -half if kind == "cross" else -hw

        def bar(t: np.ndarray, t0: float, t1: float) -> np.ndarray:
            return ndtr((t - t0) / s) - ndtr((t - t1) / s)

        ax, ay = bar(xr, lo, half), bar(yr, lo, half)
        sx, sy = bar(xr, -hw, hw), bar(yr, -hw, hw)
        return ax * sy + sx * ay - sx * sy
    d = signed_distance(kind, x, y, half, width, theta, quadrant)
    return ndtr(-d / s)


def template(kind: str, half: float, width: float, quadrant: int = 0,
             blur: float = 0.7) -> np.ndarray:
    """A square picture of the mark (ink 1 on 0), its point at the centre pixel, zero mean
    (for normalised correlation)."""
    r = math.ceil(half * 1.5) + 2  # one size for every shape: one correlator serves them all
    y, x = np.mgrid[-r:r + 1, -r:r + 1].astype(float)
    t = blurred(kind, x, y, half, width, blur, 0.0, quadrant)
    return t - t.mean()


def ink(kind: str, x0: float, y0: float, shape: tuple[int, int], half: float, width: float,
        theta: float = 0.0, quadrant: int = 0, ss: int = 8) -> np.ndarray:
    """The sharp mark centred at (x0, y0) (px of a picture of ``shape``), each pixel's inked
    fraction from ``ss``×``ss`` samples: the anti-aliased truth the synthetic scans are made of."""
    h, w = shape
    off = (np.arange(ss) + 0.5) / ss - 0.5
    ys = (np.arange(h)[:, None] + off[None, :]).ravel() - y0
    xs = (np.arange(w)[:, None] + off[None, :]).ravel() - x0
    d = signed_distance(kind, xs[None, :], ys[:, None], half, width, theta, quadrant)
    # each sample's own share of an edge through it (exact for a straight edge along an axis):
    # plain in-or-out samples would move an edge by up to 1/(2·ss) px
    inside = np.clip(0.5 - d * ss, 0.0, 1.0)
    return inside.reshape(h, ss, w, ss).mean(axis=(1, 3))


def corner_with_derivatives(x: np.ndarray, y: np.ndarray, half: float, width: float,
                            blur: float, theta: float, quadrant: int
                            ) -> tuple[np.ndarray, np.ndarray]:
    """A blurred corner mark (``blurred("corner", …)``) at the points (x, y), and its
    derivatives by its point (u, v), turn θ, arm length, width and blur, shape (6, *x.shape):
    the least-squares fit's Jacobian in one evaluation instead of eleven by differences."""
    s = max(blur, 0.3)
    a = theta + quadrant * math.pi / 2
    c, sn = math.cos(a), math.sin(a)
    xr, yr = c * x + sn * y, -sn * x + c * y
    hw = width / 2

    def edges(t: np.ndarray) -> tuple[np.ndarray, ...]:
        # Φ and φ/s of the three edges a bar of this axis has: −w/2, +w/2 and the arm's end L
        z = (t[None] - np.array([-hw, hw, half]).reshape(3, *([1] * t.ndim))) / s
        return ndtr(z), np.exp(-0.5 * z * z) / (s * math.sqrt(2 * math.pi)), z

    (px, fx, zx), (py, fy, zy) = edges(xr), edges(yr)
    ax, sx = px[0] - px[2], px[0] - px[1]  # the arm along x, its square at the vertex
    ay, sy = py[0] - py[2], py[0] - py[1]
    ink = ax * sy + sx * ay - sx * sy
    # ∂ink/∂(ax, sx, ay, sy)
    k_ax, k_sx, k_ay, k_sy = sy, ay - sy, sx, ax - sx
    # by the rotated coordinate: ∂Φ_e/∂t = φ_e / s
    gx = k_ax * (fx[0] - fx[2]) + k_sx * (fx[0] - fx[1])
    gy = k_ay * (fy[0] - fy[2]) + k_sy * (fy[0] - fy[1])
    d = np.empty((6, *np.shape(x)))
    d[0] = -(gx * c - gy * sn)  # x − u: u moves the mark the other way
    d[1] = -(gx * sn + gy * c)
    d[2] = gx * yr - gy * xr  # ∂xr/∂θ = yr, ∂yr/∂θ = −xr
    d[3] = k_ax * fx[2] + k_ay * fy[2]  # ∂Φ_e/∂e = −φ_e / s, and L enters with −
    # w/2 moves the edge −w/2 down and +w/2 up: ∂/∂w = ½ ∂/∂(w/2)
    d[4] = 0.5 * ((k_ax + k_sx) * fx[0] + k_sx * fx[1] + (k_ay + k_sy) * fy[0] + k_sy * fy[1])
    if blur > 0.3:  # ∂Φ_e/∂s = −φ_e·z_e / s … times s/s: φ/s·z
        bx = -(fx * zx)
        by = -(fy * zy)
        d[5] = (k_ax * (bx[0] - bx[2]) + k_sx * (bx[0] - bx[1])
                + k_ay * (by[0] - by[2]) + k_sy * (by[0] - by[1]))
    else:
        d[5] = 0.0
    return ink, d
