"""Direction cosines (1), theoretical image coordinates and the exact partial derivatives (3).

Conventions are those of §2: object frame X east, Y north, Z up; the object direction to a
point is ``d = (sin λ, cos λ, tan β)``; the camera rows are ``M = R_y(κ)·R_x(ω)·R_z(α)``.
All angles here are radians, lengths millimetres; every function is vectorised over points.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from core.base.hints import Theta


def rotation(alpha: float, omega: float, kappa: float) -> np.ndarray:
    """Rows (a1 b1 c1), (a2 b2 c2), (a3 b3 c3) of (1): x axis, optical axis, z axis; (3, 3)."""
    sa, ca = math.sin(alpha), math.cos(alpha)
    so, co = math.sin(omega), math.cos(omega)
    sk, ck = math.sin(kappa), math.cos(kappa)
    return np.array([
        [ca * ck - sa * so * sk, -sa * ck - ca * so * sk, co * sk],
        [sa * co, ca * co, so],
        [-ca * sk - sa * so * ck, sa * sk - ca * so * ck, co * ck],
    ])


def angles_from_matrix(m: np.ndarray) -> tuple[float, float, float]:
    """α, ω, κ (radians) back from the matrix m (3, 3): ω = asin c2, α = atan2(a2, b2),
    κ = atan2(c1, c3)."""
    omega = math.asin(min(1.0, max(-1.0, float(m[1, 2]))))
    alpha = math.atan2(m[1, 0], m[1, 1])
    kappa = math.atan2(m[0, 2], m[2, 2])
    return alpha, omega, kappa


def directions(lam: np.ndarray, beta: np.ndarray) -> np.ndarray:
    """Object directions d = (sin λ, cos λ, tan β), shape (n, 3)."""
    return np.column_stack([np.sin(lam), np.cos(lam), np.tan(beta)])


def project(theta: Sequence[float], lam: np.ndarray, beta: np.ndarray,
            f: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Theoretical coordinates (1): x° = f N1/Y*, z° = f N3/Y*, with Y* = N2; ``theta`` is
    (α, ω, κ) in radians, ``lam``, ``beta`` (n,) radians; each result has shape (n,).

    Returns ``x0, z0, ystar``; the caller decides what Y* ≤ 0 (behind the camera) means.
    """
    n = directions(lam, beta) @ rotation(*theta).T
    ystar = n[:, 1]
    with np.errstate(divide="ignore", invalid="ignore"):
        return f * n[:, 0] / ystar, f * n[:, 2] / ystar, ystar


def rotation_derivatives(alpha: float, omega: float, kappa: float) -> np.ndarray:
    """M and its derivatives by α and ω stacked as nine rows (9, 3): r1 r2 r3, ∂r/∂α, ∂r/∂ω.

    ∂r_i/∂α = (b_i, −a_i, 0); ∂M/∂κ needs no rows of its own: it gives ∂x/∂κ = z, ∂z/∂κ = −x.
    """
    sa, ca = math.sin(alpha), math.cos(alpha)
    so, co = math.sin(omega), math.cos(omega)
    sk, ck = math.sin(kappa), math.cos(kappa)
    a1, b1, c1 = ca * ck - sa * so * sk, -sa * ck - ca * so * sk, co * sk
    a2, b2, c2 = sa * co, ca * co, so
    a3, b3, c3 = -ca * sk - sa * so * ck, sa * sk - ca * so * ck, co * ck
    return np.array([
        [a1, b1, c1], [a2, b2, c2], [a3, b3, c3],
        [b1, -a1, 0.0], [b2, -a2, 0.0], [b3, -a3, 0.0],
        [-sa * co * sk, -ca * co * sk, -so * sk], [-sa * so, -ca * so, co],
        [-sa * co * ck, -ca * co * ck, -so * ck],
    ])


def project_design(theta: Theta, d: np.ndarray,
                   f: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """x°, z°, Y* (each (n,)) and the (2n, 3) design (rows x of all points, then z) in one pass.

    ``d`` (n, 3) are the object directions (sin λ, cos λ, tg β). Each derivative is the
    quotient rule of (1), ∂x/∂θ = (f ∂N1 − x ∂N2)/Y*, which expands to the paper's (3) as
    corrected (the test suite holds the two equal); computed this way it costs one matrix
    product per iteration.
    """
    p = d @ rotation_derivatives(*theta).T
    ystar = p[:, 1]
    x0 = f * p[:, 0] / ystar  # Y* = 0 gives inf: callers check Y*
    z0 = f * p[:, 2] / ystar
    n = len(ystar)
    a = np.empty((2 * n, 3))
    a[:n, 0] = (f * p[:, 3] - x0 * p[:, 4]) / ystar
    a[n:, 0] = (f * p[:, 5] - z0 * p[:, 4]) / ystar
    a[:n, 1] = (f * p[:, 6] - x0 * p[:, 7]) / ystar
    a[n:, 1] = (f * p[:, 8] - z0 * p[:, 7]) / ystar
    a[:n, 2] = z0
    a[n:, 2] = -x0
    return x0, z0, ystar, a


def jacobian(theta: Sequence[float], lam: np.ndarray, beta: np.ndarray, f: float, x0: np.ndarray,
             z0: np.ndarray, ystar: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """∂(x°, z°)/∂(α, ω, κ) by (3) with the misprints corrected (§4, §6).

    Every array has shape (n,); ``x0, z0`` are the *computed* coordinates, which makes the
    derivatives exact. Returns ``jx, jz`` of shape (n, 3), columns α, ω, κ.
    """
    alpha, omega, kappa = theta
    (a1, b1, _c1), (a2, b2, c2), (a3, b3, _c3) = rotation(alpha, omega, kappa)
    sl, cl, tb = np.sin(lam), np.cos(lam), np.tan(beta)
    d2 = b2 * sl - a2 * cl
    dx_da = (f * (b1 * sl - a1 * cl) - x0 * d2) / ystar
    dz_da = (f * (b3 * sl - a3 * cl) - z0 * d2) / ystar
    g = (c2 * np.cos(lam - alpha) - math.cos(omega) * tb) / ystar
    dx_dw = x0 * g - f * math.sin(kappa)  # the paper prints − f sin α
    dz_dw = z0 * g - f * math.cos(kappa)  # the paper prints − f cos α
    return np.column_stack([dx_da, dx_dw, z0]), np.column_stack([dz_da, dz_dw, -x0])


def jacobian_observations(theta: Sequence[float], lam: np.ndarray, beta: np.ndarray, f: float,
                          x0: np.ndarray, z0: np.ndarray, ystar: np.ndarray
                          ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """∂(x°, z°)/∂(λ, β): how a theodolite error moves the theoretical point (for weights);
    arrays (n,) in, ``dx_dl, dx_db, dz_dl, dz_db`` (n,) out."""
    m = rotation(*theta)
    dl = np.column_stack([np.cos(lam), -np.sin(lam), np.zeros_like(lam)]) @ m.T
    sec2 = 1.0 / np.cos(beta) ** 2
    dx_dl = (f * dl[:, 0] - x0 * dl[:, 1]) / ystar
    dz_dl = (f * dl[:, 2] - z0 * dl[:, 1]) / ystar
    dx_db = (f * m[0, 2] - x0 * m[1, 2]) * sec2 / ystar
    dz_db = (f * m[2, 2] - z0 * m[1, 2]) * sec2 / ystar
    return dx_dl, dx_db, dz_dl, dz_db


# --- The simplified cases (4)-(7), with the misprints of (4)-(6) corrected -----------------------

def convergent_project(alpha: float, lam: np.ndarray, beta: np.ndarray,
                       f: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(4) with ω = κ = 0: x° = f tg(λ − α), z° = f tg β sec(λ − α); arrays (n,), and
    cos(λ − α) (n,) third."""
    u = lam - alpha
    c = np.cos(u)
    with np.errstate(divide="ignore", invalid="ignore"):
        return f * np.tan(u), f * np.tan(beta) / c, c


def convergent_jacobian(alpha: float, lam: np.ndarray, f: float, x0: np.ndarray,
                        z0: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(5): ∂x/∂α = −f sec²(λ − α), ∂z/∂α = −x z / f; arrays (n,)."""
    return -f / np.cos(lam - alpha) ** 2, -x0 * z0 / f


def quick_dalpha(alpha: float, lam: np.ndarray, f: float, x: np.ndarray, z: np.ndarray,
                 x0: np.ndarray, z0: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(6): the correction of the skew angle one point alone suggests, from x and from z
    (arrays (n,)).

    dα = (x° − x) cos²(λ − α) / f, and dα = f (z° − z) / (x z) (NaN where x z ≈ 0).
    """
    from_x = (x0 - x) * np.cos(lam - alpha) ** 2 / f
    xz = x * z
    with np.errstate(divide="ignore", invalid="ignore"):
        from_z = np.where(np.abs(xz) > 1e-9, f * (z0 - z) / xz, np.nan)
    return from_x, from_z


def convergent_parallax(lam_l: np.ndarray, alpha_l: float, lam_r: np.ndarray, alpha_r: float,
                        f: float) -> np.ndarray:
    """(4): p° = f sin(λL − λR − αL + αR) / (cos(λL − αL) cos(λR − αR)), equal focal lengths;
    ``lam_l``, ``lam_r`` (n,)."""
    return f * np.sin(lam_l - lam_r - alpha_l + alpha_r) / (
        np.cos(lam_l - alpha_l) * np.cos(lam_r - alpha_r))


def base_normal_parallax(lam_l: np.ndarray, lam_r: np.ndarray, f: float) -> np.ndarray:
    """(7): p° = f sin γ / (cos λL cos λR), γ = λL − λR, angles counted from the base normal;
    arrays (n,)."""
    return f * np.sin(lam_l - lam_r) / (np.cos(lam_l) * np.cos(lam_r))


def to_base_frame(lam_deg: np.ndarray, base_azimuth_deg: float) -> np.ndarray:
    """λ_base = λ − (θ_B − 90°): directions counted from the normal to the base (§5);
    ``lam_deg`` (n,) or a scalar."""
    return lam_deg - (base_azimuth_deg - 90.0)
