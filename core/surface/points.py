"""Every dense match intersected (§10) with what its precision needs.

A valid disparity d at rectified pixel (c, r) of L pairs that pixel with (c − d, r) of R; both
go back to x, z (mm) on their plates through the rectified rays, and the four image coordinates
are intersected by §10's rigorous least squares (``core.photo.intersect``), heights then raised by
(c(D_L) + c(D_R))/2. The matching error is a disparity error: the R point moves along its
epipolar line, e = ∂(x_R, z_R)/∂d, so the position moves by ∂p/∂d = G·(0, 0, e) with
G = (AᵀA)⁻¹Aᵀ, and Σ_image = σ_d²·(∂p/∂d)(∂p/∂d)ᵀ once σ_d is known (``grid``). The orientation's
part is §10's (GB) Σ_θ (GB)ᵀ, B = ∂(image coordinates)/∂(angles of both images).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from core.book.stations import Stations
from core.photo import intersect as ix
from core.surface.rectify import Rectified

CHUNK = 50_000  # matches intersected at a time: ~50 MB of designs and covariances


@dataclass
class Cloud:
    """The intersected matches: E, N, H (m, float64), ∂(E, N, H)/∂d (m per px of disparity)
    and the orientation's variances of E, N, H (m²), float32 (n, 3) each."""

    enh: np.ndarray
    dp_dd: np.ndarray
    var_theta: np.ndarray

    def __len__(self) -> int:
        return len(self.enh)

    @staticmethod
    def join(parts: list[Cloud]) -> Cloud:
        if not parts:
            return Cloud(np.zeros((0, 3)), np.zeros((0, 3), np.float32),
                         np.zeros((0, 3), np.float32))
        return Cloud(np.concatenate([p.enh for p in parts]),
                     np.concatenate([p.dp_dd for p in parts]),
                     np.concatenate([p.var_theta for p in parts]))

    def sigmas(self, sigma_d: float) -> np.ndarray:
        """σ_E, σ_N, σ_H (n, 3) m for a disparity σ of ``sigma_d`` px."""
        return np.sqrt(sigma_d ** 2 * self.dp_dd.astype(np.float64) ** 2
                       + self.var_theta).astype(np.float32)


def cov_theta(rect: Rectified) -> np.ndarray:
    """(6, 6) covariance of the angles of L then R (rad²), block-diagonal (§10)."""
    out = np.zeros((6, 6))
    out[:3, :3] = np.nan_to_num(rect.views[0].cov)
    out[3:, 3:] = np.nan_to_num(rect.views[1].cov)
    return out


def intersect_matches(rect: Rectified, stations: Stations, col: np.ndarray, row: np.ndarray,
                      d: np.ndarray) -> Cloud:
    """Intersect the matches (col, row) of L with (col − d, row) of R (rectified px)."""
    parts = [_chunk(rect, stations, col[i:i + CHUNK], row[i:i + CHUNK], d[i:i + CHUNK])
             for i in range(0, len(col), CHUNK)]
    return Cloud.join(parts)


def _chunk(rect: Rectified, st: Stations, col: np.ndarray, row: np.ndarray,
           d: np.ndarray) -> Cloud:
    vl, vr = rect.views
    col = col.astype(np.float64)
    row = row.astype(np.float64)
    cr = col - d.astype(np.float64)
    xl, zl, _ = rect.plate_mm(0, col, row)
    xr, zr, _ = rect.plate_mm(1, cr, row)
    xa, za, _ = rect.plate_mm(1, cr - 0.5, row)  # d grows: the R point moves to smaller c
    xb, zb, _ = rect.plate_mm(1, cr + 0.5, row)
    ml, mr = vl.m, vr.m
    res = ix.intersect(vl.station, ml, vl.f, vr.station, mr, vr.f,
                       np.column_stack([xl, zl, xr, zr]))
    ok = res.status == ix.OK
    p = res.p[ok]
    a = res.a[ok]
    at = np.swapaxes(a, 1, 2)
    g = ix._inverse(at @ a) @ at  # (n, 3, 4)
    e = np.column_stack([xa - xb, za - zb])[ok]
    dp_dd = g[:, :, 2] * e[:, None, 0] + g[:, :, 3] * e[:, None, 1]
    b = np.zeros((len(p), 4, 6))
    b[:, 0:2, 0:3] = ix.image_design(np.array(vl.angles), vl.f, vl.station, p)
    b[:, 2:4, 3:6] = ix.image_design(np.array(vr.angles), vr.f, vr.station, p)
    h = g @ b
    var = np.einsum("nij,jk,nik->ni", h, cov_theta(rect), h)
    enh = p.copy()
    d_l = np.hypot(*(p - st.L)[:, :2].T)
    d_r = np.hypot(*(p - st.R)[:, :2].T)
    enh[:, 2] += (st.c(d_l) + st.c(d_r)) / 2.0
    return Cloud(enh, dp_dd.astype(np.float32), np.maximum(var, 0.0).astype(np.float32))


def orientation_var(rect: Rectified, st: Stations, enh: np.ndarray, slope: np.ndarray
                    ) -> np.ndarray:
    """The orientation's variance (m²) of the surface's height at points ``enh`` (k, 3) whose
    surface has slopes ``slope`` (k, 2) (∂H/∂E, ∂H/∂N): g·(GB)Σ_θ(GB)ᵀ·gᵀ, g = (−b, −c, 1), at
    the point's four image coordinates (§10). Common to every point of a cell, so no averaging
    over them lowers it."""
    vl, vr = rect.views
    p = enh.astype(np.float64).copy()
    p[:, 2] -= (st.c(np.hypot(*(p - st.L)[:, :2].T)) + st.c(np.hypot(*(p - st.R)[:, :2].T))) / 2
    rows = []
    for v in (vl, vr):
        _, _, ax, az = ix._rows(v.m, v.f, v.station, p[:, 0], p[:, 1], p[:, 2])
        rows += [np.column_stack(ax), np.column_stack(az)]
    a = np.stack(rows, axis=1)
    at = np.swapaxes(a, 1, 2)
    g = ix._inverse(at @ a) @ at
    b = np.zeros((len(p), 4, 6))
    b[:, 0:2, 0:3] = ix.image_design(np.array(vl.angles), vl.f, vl.station, p)
    b[:, 2:4, 3:6] = ix.image_design(np.array(vr.angles), vr.f, vr.station, p)
    h = g @ b
    gv = np.column_stack([-slope[:, 0], -slope[:, 1], np.ones(len(p))])
    k = np.einsum("ni,nij->nj", gv, h)
    return np.maximum(np.einsum("ni,ij,nj->n", k, cov_theta(rect), k), 0.0)
