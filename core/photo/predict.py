"""Predicted positions: where a point with λ, β must lie on an oriented image (§9).

Formula (1) as the paper means it: once an image is oriented, x°, z° of *every* point with
control directions follow, measured on the plate or not, so that the points still to be measured
are found at once. Their 1σ comes from the orientation's covariance Σ_θ = σ0²Q (rad²):
Σ_xz = J Σ_θ Jᵀ with J = ∂(x°, z°)/∂(α, ω, κ) (``geometry.jacobian``, exact at the computed
coordinates), and in pixels through the interior orientation, Σ_uv = K Σ_xz Kᵀ with
K = ∂(u, v)/∂(x, z). The theodolite's own error in λ, β and the uncertainty of the interior
orientation are not part of it: the prediction answers "where does the solution put this point".
Everything is vectorised over points.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from core.base.messages import msg
from core.base.vocab import Frame
from core.photo import geometry as g

if TYPE_CHECKING:  # the solver imports this module: its result types only for the checker
    from core.book.fieldbook import Observations
    from core.photo.interior import InteriorResult
    from core.solve.solver import ImageResult


@dataclass
class Prediction:
    """Per point (arrays of shape (n,)): x°, z° (mm) with their covariance (n, 2, 2) and 1σ, and
    with an interior orientation u°, v° (px), their covariance and the 1σ ellipse in px: semi-axes
    ``ellipse_a`` ≥ ``ellipse_b`` and ``ellipse_angle_deg``, the major axis' angle from +u toward
    +v (clockwise as the scan is shown, v running down), in (−90°, 90°]. NaN where the point lies
    behind the camera (``ahead`` False)."""

    x0: np.ndarray
    z0: np.ndarray
    cov: np.ndarray
    sigma_x0: np.ndarray
    sigma_z0: np.ndarray
    ahead: np.ndarray
    u0: np.ndarray | None = None
    v0: np.ndarray | None = None
    cov_px: np.ndarray | None = None
    sigma_u0: np.ndarray | None = None
    sigma_v0: np.ndarray | None = None
    ellipse_a: np.ndarray | None = None
    ellipse_b: np.ndarray | None = None
    ellipse_angle_deg: np.ndarray | None = None


def error_ellipse(cov: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Semi-axes a ≥ b and the angle (degrees, of a from the first axis toward the second, in
    (−90°, 90°]) of the 1σ ellipses of 2×2 covariances, shape (n, 2, 2); each result (n,)."""
    sxx, syy, sxy = cov[:, 0, 0], cov[:, 1, 1], cov[:, 0, 1]
    mean = (sxx + syy) / 2.0
    root = np.sqrt(((sxx - syy) / 2.0) ** 2 + sxy ** 2)
    a = np.sqrt(mean + root)
    b = np.sqrt(np.maximum(mean - root, 0.0))
    angle = np.degrees(0.5 * np.arctan2(2.0 * sxy, sxx - syy))
    angle = np.where(angle <= -90.0, angle + 180.0, angle)
    return a, b, angle


def predict(angles: Sequence[float], lam: ArrayLike, beta: ArrayLike, f: float,
            cov_theta: ArrayLike, interior: InteriorResult | None = None) -> Prediction:
    """Predictions for directions ``lam``, ``beta`` (radians, in the frame of ``angles`` = (α, ω,
    κ), radians; arrays (n,)) on an image of focal length ``f`` (mm), with ``cov_theta`` the 3×3
    covariance of (α, ω, κ) in rad² (zeros for angles a model fixes) and optionally the plate's
    ``InteriorResult``."""
    lam = np.atleast_1d(np.asarray(lam, dtype=float))
    beta = np.atleast_1d(np.asarray(beta, dtype=float))
    cov_theta = np.asarray(cov_theta, dtype=float)
    if cov_theta.shape != (3, 3):
        raise ValueError(msg("solve.cov_shape", shape=cov_theta.shape))
    with np.errstate(divide="ignore", invalid="ignore"):
        x0, z0, ystar = g.project(angles, lam, beta, f)
        ahead = ystar > 0
        x0 = np.where(ahead, x0, np.nan)
        z0 = np.where(ahead, z0, np.nan)
        jx, jz = g.jacobian(angles, lam, beta, f, x0, z0, ystar)
    # Σ = J Σ_θ Jᵀ per point, written out: batched 2×3 matrix products cost several times more.
    jxc, jzc = jx @ cov_theta, jz @ cov_theta
    cov = np.empty((len(lam), 2, 2))
    cov[:, 0, 0] = (jxc * jx).sum(1)
    cov[:, 1, 1] = (jzc * jz).sum(1)
    cov[:, 0, 1] = cov[:, 1, 0] = (jxc * jz).sum(1)
    out = Prediction(x0, z0, cov, np.sqrt(cov[:, 0, 0]), np.sqrt(cov[:, 1, 1]), ahead)
    if interior is not None:
        _in_pixels(out, interior)
    return out


def _in_pixels(p: Prediction, interior: InteriorResult) -> None:
    with np.errstate(divide="ignore", invalid="ignore"):
        p.u0, p.v0 = interior.to_px(p.x0, p.z0)
        k = interior.jacobian_px(p.x0, p.z0)
        p.cov_px = k @ p.cov @ k.transpose(0, 2, 1)
        p.sigma_u0 = np.sqrt(p.cov_px[:, 0, 0])
        p.sigma_v0 = np.sqrt(p.cov_px[:, 1, 1])
        p.ellipse_a, p.ellipse_b, p.ellipse_angle_deg = error_ellipse(p.cov_px)


def angles_rad(result: ImageResult, base_azimuth: float = 90.0) -> tuple[float, float, float]:
    """(α, ω, κ) of an ``ImageResult`` in radians, in the azimuth frame."""
    alpha = result.alpha_deg + (base_azimuth - 90.0 if result.frame == Frame.BASE else 0.0)
    return (math.radians(alpha), math.radians(result.omega_deg), math.radians(result.kappa_deg))


def predict_image(result: ImageResult, lam_deg: ArrayLike, beta_deg: ArrayLike, *,
                  base_azimuth: float = 90.0, interior: InteriorResult | None = None
                  ) -> Prediction:
    """Predictions on a solved image (``ImageResult``) for directions in degrees as the field
    book gives them ((n,), azimuth frame; ``base_azimuth`` is the book's, for a base-frame
    result). ``interior`` defaults to the image's own."""
    interior = result.interior if interior is None else interior
    if result.cov is None:
        raise ValueError(msg("solve.no_solution", station=result.station))
    return predict(angles_rad(result, base_azimuth), np.radians(lam_deg), np.radians(beta_deg),
                   result.f, result.cov, interior)


PX_COLUMNS = ("u0", "v0", "sigma_u0", "sigma_v0", "ellipse_a_px", "ellipse_b_px",
              "ellipse_angle_deg")


def annotate(result: ImageResult, lam: np.ndarray, beta: np.ndarray,
             obs: Observations) -> ImageResult:
    """The solved ``result`` with its points' prediction fields (the solver's last step).

    Parameters
    ----------
    result : ImageResult
        An image as the adjustment left it, its points in the order of ``obs``.
    lam, beta : ndarray, shape (n,)
        The points' directions, radians, in the solution's frame.
    obs : Observations
        The image's rows: ``measured``, ``u``, ``v`` and the plate's interior orientation.

    Returns
    -------
    ImageResult
        A copy with ``interior`` and the points' ``measured``, ``u``, ``v``, ``sigma_x0``,
        ``sigma_z0`` (mm), ``cov_x0z0`` (mm²) and, with an interior orientation, the pixel fields
        ``u0`` … ``ellipse_angle_deg``; NaN without a solution.
    """
    n = len(obs)
    nan = np.full(n, np.nan)
    cols: dict[str, Any] = {"measured": np.asarray(obs.measured, dtype=bool).copy(),
                                   "u": obs.u.copy(), "v": obs.v.copy()}
    if not np.isfinite(result.alpha_deg) or result.cov is None:
        cols.update((c, nan.copy()) for c in ("sigma_x0", "sigma_z0", "cov_x0z0"))
        if obs.interior is not None:
            cols.update((c, nan.copy()) for c in PX_COLUMNS)
        return replace(result, interior=obs.interior, points=replace(result.points, **cols))
    angles = (math.radians(result.alpha_deg), math.radians(result.omega_deg),
              math.radians(result.kappa_deg))
    p = predict(angles, lam, beta, result.f, result.cov, obs.interior)
    cols["sigma_x0"], cols["sigma_z0"] = p.sigma_x0, p.sigma_z0
    cols["cov_x0z0"] = p.cov[:, 0, 1]
    if obs.interior is not None:
        # u°, v° of the solution's own x°, z° (the model's formulas), so that they agree exactly.
        u0, v0 = obs.interior.to_px(result.points.x0, result.points.z0)
        for c, value in zip(PX_COLUMNS, (u0, v0, p.sigma_u0, p.sigma_v0, p.ellipse_a,
                                         p.ellipse_b, p.ellipse_angle_deg), strict=True):
            cols[c] = value
    return replace(result, interior=obs.interior, points=replace(result.points, **cols))
