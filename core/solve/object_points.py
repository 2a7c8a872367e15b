"""The object points of a pair as typed columns (§10, §14): one field per column, each an array
of shape (n,), a row per point seen on both images (and, combined, per adjusted point).

``ObjectResult.points`` is an ``ObjectPoints``; ``to_frame()`` gives its DataFrame.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

import numpy as np

from core.base.columns import Columns
from core.base.vocab import POINT_OK


class PointStatus(StrEnum):
    """How a point's intersection ended (equal to the text the JSON and the files give)."""

    OK = POINT_OK
    NOT_CONVERGED = "not converged"
    BEHIND = "behind"
    PARALLEL = "parallel"
    NOT_FINITE = "not finite"
    NOT_ORIENTED = "not oriented"  # an image of the pair has no solution


class PointKind(StrEnum):
    """A control point (coordinates or λ, β given) or a new one (image coordinates only)."""

    CONTROL = "control"
    NEW = "new"


@dataclass(eq=False, kw_only=True)
class ObjectPoints(Columns):
    """Per object point; every field an array of shape (n,). Lengths in m unless named.

    Attributes
    ----------
    point : ndarray of object (str)
        The point's name.
    kind : ndarray of object (PointKind)
    status : ndarray of object (PointStatus)
    message : ndarray of object (str or ``core.base.messages.Msg``)
        Why a point has no coordinates ("" for the intersected ones).
    E, N, H : ndarray of float64
        Coordinates (H with the curvature and refraction correction c(D)).
    sigma_E, sigma_N, sigma_H : ndarray of float64
        Their 1σ from the image coordinates and the orientations together.
    sigma_image_E, sigma_image_N, sigma_image_H : ndarray of float64
        Their 1σ from the image coordinates alone.
    ellipse_a, ellipse_b, ellipse_azimuth_deg : ndarray of float64
        The 1σ error ellipse in plan: semi-axes a ≥ b and a's azimuth, °.
    v_xL_um, v_zL_um, v_xR_um, v_zR_um : ndarray of float64
        Image residuals of the intersection, µm.
    gamma_deg : ndarray of float64
        The angle of intersection of the two rays, °.
    theo_E, theo_N, theo_H, theo_d_m : ndarray of float64
        The point from the theodolite's directions alone and its distance to the
        photogrammetric one (NaN without λ, β on both stations).
    known_d_m : ndarray of float64
        Distance to the coordinates the book gives (NaN without).
    lam_L, lam_R : ndarray of float64
        The control directions λ at each station, object frame, ° (NaN for a new point).
    v_E, v_N, v_H, r_E, r_N, r_H, w_E, w_N, w_H : ndarray of float64 or None
        §14, combined only: residuals of the given coordinates, their redundancy numbers and
        standardized residuals.
    adjustment : ndarray of object (str) or None
        §14: "adjusted", "fixed", or "" for a point that was no unknown.
    outlier : ndarray of bool or None
        §14: max(|w_E|, |w_N|, |w_H|) above the bound.
    """

    point: np.ndarray
    kind: np.ndarray
    status: np.ndarray
    message: np.ndarray
    E: np.ndarray
    N: np.ndarray
    H: np.ndarray
    sigma_E: np.ndarray
    sigma_N: np.ndarray
    sigma_H: np.ndarray
    sigma_image_E: np.ndarray
    sigma_image_N: np.ndarray
    sigma_image_H: np.ndarray
    ellipse_a: np.ndarray
    ellipse_b: np.ndarray
    ellipse_azimuth_deg: np.ndarray
    v_xL_um: np.ndarray
    v_zL_um: np.ndarray
    v_xR_um: np.ndarray
    v_zR_um: np.ndarray
    gamma_deg: np.ndarray
    theo_E: np.ndarray
    theo_N: np.ndarray
    theo_H: np.ndarray
    theo_d_m: np.ndarray
    known_d_m: np.ndarray
    lam_L: np.ndarray
    lam_R: np.ndarray
    v_E: np.ndarray | None = None
    v_N: np.ndarray | None = None
    v_H: np.ndarray | None = None
    r_E: np.ndarray | None = None
    r_N: np.ndarray | None = None
    r_H: np.ndarray | None = None
    w_E: np.ndarray | None = None
    w_N: np.ndarray | None = None
    w_H: np.ndarray | None = None
    adjustment: np.ndarray | None = None
    outlier: np.ndarray | None = None

    @classmethod
    def blank(cls, names: list[str]) -> ObjectPoints:
        """Rows for ``names`` with every number NaN, kind control, status and message empty
        (the intersection fills them in)."""
        n = len(names)
        texts = {k: np.full(n, "", dtype=object) for k in ("status", "message")}
        return cls(point=np.array(names, dtype=object),
                   kind=np.full(n, PointKind.CONTROL, dtype=object), **texts,
                   **{k: np.full(n, np.nan) for k in NUMBERS})

    @property
    def ok(self) -> np.ndarray:
        """Intersected (status OK): bool, shape (n,)."""
        return self.status == PointStatus.OK


#: the number fields every object point has, in the fields' order
NUMBERS = ("E", "N", "H", "sigma_E", "sigma_N", "sigma_H", "sigma_image_E", "sigma_image_N",
           "sigma_image_H", "ellipse_a", "ellipse_b", "ellipse_azimuth_deg", "v_xL_um",
           "v_zL_um", "v_xR_um", "v_zR_um", "gamma_deg", "theo_E", "theo_N", "theo_H",
           "theo_d_m", "known_d_m", "lam_L", "lam_R")
