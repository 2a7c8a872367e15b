"""The per-point results of an image and the parallaxes of a pair, as typed columns (§7–§9,
§14): one field per column, each an array of shape (n,) over the solver's own arrays.

``ImageResult.points`` is an ``ImagePoints``, ``Solution.parallax`` a ``Parallax``; both give a
DataFrame with ``to_frame()`` for spreadsheets and users' scripts (``core.base.columns``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from core.base.columns import Columns


@dataclass(eq=False, kw_only=True)
class ImagePoints(Columns):
    """Per point of one image, in the field book's order; every field an array of shape (n,).

    Attributes
    ----------
    point : ndarray of str
        The point's name.
    used : ndarray of bool
        In the adjustment (measured and not excluded).
    x, z : ndarray of float64
        Image coordinates as measured, mm (NaN where not measured).
    x0, z0 : ndarray of float64
        x°, z° computed from the solution, mm, used points and excluded alike (NaN behind the
        camera or without a solution).
    r_x, r_z : ndarray of float64
        Redundancy numbers of x and z (NaN for the points not used).
    w_x, w_z : ndarray of float64
        Standardized residuals (NaN for the points not used).
    v_x, v_z : ndarray of float64
        Residuals v = x° − x, z° − z, mm.
    outlier : ndarray of bool
        max(|w_x|, |w_z|) above ``core.photo.stats.OUTLIER_W``.
    dalpha_x_arcsec, dalpha_z_arcsec : ndarray of float64 or None
        The quick corrections of α from x and from z (6), arc-seconds; simplified models only.
    measured : ndarray of bool
        False for a point with λ, β and no image coordinates: predicted only (§9).
    u, v : ndarray of float64
        Where the point was measured on the scan, px (NaN elsewhere).
    sigma_x0, sigma_z0 : ndarray of float64
        1σ of x°, z° from the orientation's covariance, mm.
    cov_x0z0 : ndarray of float64
        Their covariance, mm².
    u0, v0, sigma_u0, sigma_v0 : ndarray of float64 or None
        x°, z° and their 1σ in pixels, with an interior orientation only.
    ellipse_a_px, ellipse_b_px, ellipse_angle_deg : ndarray of float64 or None
        The 1σ ellipse of (u°, v°): semi-axes a ≥ b, px, and a's angle from +u toward +v, °.
    one_image : ndarray of bool
        A new point measured on this image only: listed, never used or intersected.
    v_lambda_arcsec, v_beta_arcsec : ndarray of float64 or None
        §14, the combined adjustment only: residuals of λ, β at the station, arc-seconds.
    r_lambda, r_beta, w_lambda, w_beta : ndarray of float64 or None
        Their redundancy numbers and standardized residuals.
    adjusted : ndarray of bool or None
        The row is one of the combined adjustment's observations.
    outlier_direction : ndarray of bool or None
        max(|w_λ|, |w_β|) above the bound (``outlier`` includes it).
    """

    point: np.ndarray
    used: np.ndarray
    x: np.ndarray
    z: np.ndarray
    x0: np.ndarray
    z0: np.ndarray
    r_x: np.ndarray
    r_z: np.ndarray
    w_x: np.ndarray
    w_z: np.ndarray
    v_x: np.ndarray
    v_z: np.ndarray
    outlier: np.ndarray
    dalpha_x_arcsec: np.ndarray | None
    dalpha_z_arcsec: np.ndarray | None
    measured: np.ndarray
    u: np.ndarray
    v: np.ndarray
    sigma_x0: np.ndarray
    sigma_z0: np.ndarray
    cov_x0z0: np.ndarray
    u0: np.ndarray | None = None
    v0: np.ndarray | None = None
    sigma_u0: np.ndarray | None = None
    sigma_v0: np.ndarray | None = None
    ellipse_a_px: np.ndarray | None = None
    ellipse_b_px: np.ndarray | None = None
    ellipse_angle_deg: np.ndarray | None = None
    one_image: np.ndarray
    v_lambda_arcsec: np.ndarray | None = None
    v_beta_arcsec: np.ndarray | None = None
    r_lambda: np.ndarray | None = None
    r_beta: np.ndarray | None = None
    w_lambda: np.ndarray | None = None
    w_beta: np.ndarray | None = None
    adjusted: np.ndarray | None = None
    outlier_direction: np.ndarray | None = None


@dataclass(eq=False, kw_only=True)
class Parallax(Columns):
    """The longitudinal parallaxes of the points on both images (§8), in the left image's order.

    Attributes
    ----------
    point : ndarray of object (str)
        The point's name.
    p : ndarray of float64
        p = x_L − x_R as measured, mm.
    p0 : ndarray of float64
        p° = x°_L − x°_R from the solution, mm.
    v_p : ndarray of float64
        v_p = p° − p, mm.
    used : ndarray of bool
        Used on both images.
    """

    point: np.ndarray
    p: np.ndarray
    p0: np.ndarray
    v_p: np.ndarray
    used: np.ndarray

    @classmethod
    def empty(cls) -> Parallax:
        """No points on both images."""
        return cls(point=np.array([], dtype=object), p=np.array([]), p0=np.array([]),
                   v_p=np.array([]), used=np.array([], dtype=bool))
