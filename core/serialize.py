"""The solution as the JSON object of §8 and §9 (keys may be added, never renamed)."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any, SupportsFloat

import numpy as np

if TYPE_CHECKING:
    from .interior import InteriorResult
    from .solver import ImageResult, Solution


def _num(v: SupportsFloat | None) -> float | None:
    if v is None:
        return None
    v = float(v)
    return v if math.isfinite(v) else None


def plate_point(row: dict, oriented: bool) -> dict:
    """The §9 keys of one point: measured; u, v when measured on the scan; the prediction's σ;
    u°, v° and the 1σ ellipse in px with an interior orientation."""
    out: dict[str, Any] = {"measured": bool(row.get("measured", True))}
    u, v = _num(row.get("u")), _num(row.get("v"))
    if u is not None and v is not None:
        out["u"], out["v"] = u, v
    out["sigma_x0_mm"] = _num(row.get("sigma_x0"))
    out["sigma_z0_mm"] = _num(row.get("sigma_z0"))
    if oriented:
        out["u0"], out["v0"] = _num(row.get("u0")), _num(row.get("v0"))
        out["sigma_u0_px"] = _num(row.get("sigma_u0"))
        out["sigma_v0_px"] = _num(row.get("sigma_v0"))
        out["ellipse_px"] = {"a": _num(row.get("ellipse_a_px")),
                             "b": _num(row.get("ellipse_b_px")),
                             "angle_deg": _num(row.get("ellipse_angle_deg"))}
    return out


def interior_to_dict(ior: InteriorResult) -> dict:
    """An ``InteriorResult`` as §9's ``"interior"`` object (residuals in µm)."""
    res = [{"name": n, "v_x_um": _num(vx), "v_z_um": _num(vz)}
           for n, (vx, vz) in zip(ior.names, ior.residuals_um, strict=True)]
    out = {"model": ior.model, "sigma0_um": _num(ior.sigma0_um), "dof": int(ior.dof),
           "marks": ior.n_marks, "residuals": res, "success": bool(ior.success),
           "message": ior.message, "pixel_mm": _num(ior.pixel_mm),
           "rotation_deg": _num(ior.rotation_deg),
           "matrix": [[_num(c) for c in row] for row in ior.H]}
    if ior.model == "affine":
        out.update({"scale_x_ppm": _num(ior.scale_x_ppm), "scale_z_ppm": _num(ior.scale_z_ppm),
                    "scale_reference": ior.scale_reference,
                    "non_orthogonality_deg": _num(ior.non_orthogonality_deg)})
    return out


def image_to_dict(r: ImageResult) -> dict:
    pts = []
    for row in r.points.to_dict("records"):
        pts.append({"point": str(row["point"]), "x": _num(row["x"]), "z": _num(row["z"]),
                    "x0": _num(row["x0"]), "z0": _num(row["z0"]),
                    "v_x": _num(row["v_x"]), "v_z": _num(row["v_z"]),
                    "r_x": _num(row["r_x"]), "r_z": _num(row["r_z"]),
                    "w_x": _num(row["w_x"]), "w_z": _num(row["w_z"]),
                    "outlier": bool(row["outlier"]), "used": bool(row["used"]),
                    **plate_point(row, r.interior is not None)})
    chi2 = None
    if r.chi2 is not None:
        chi2 = {"statistic": r.chi2.statistic, "dof": r.chi2.dof, "lower": r.chi2.lower,
                "upper": r.chi2.upper, "level": r.chi2.level, "passed": r.chi2.passed}
    corr = np.asarray(r.corr, dtype=float)
    return {
        "alpha_deg": _num(r.alpha_deg), "omega_deg": _num(r.omega_deg),
        "kappa_deg": _num(r.kappa_deg),
        "sigma_arcsec": {k: _num(v) for k, v in r.sigma_arcsec.items()} or
        {"alpha": None, "omega": None, "kappa": None},
        "sigma0_mm": _num(r.sigma0_mm), "sigma_apriori_mm": _num(r.sigma_apriori_mm),
        "dof": int(r.dof), "iterations": int(r.iterations), "converged": bool(r.converged),
        "status": int(r.status), "message": r.message, "focal_mm": _num(r.f),
        "condition": _num(r.cond), "chi2_test": chi2,
        "correlation": [[_num(v) for v in row] for row in corr] if corr.size else None,
        "points": pts,
        **({"interior": interior_to_dict(r.interior)} if r.interior is not None else {}),
    }


def solution_to_dict(sol: Solution, source: str = "") -> dict:
    out: dict[str, Any] = {"model": sol.model, "frame": sol.frame}
    if source:
        out["file"] = source
    if sol.frame == "base":
        out["base_azimuth_deg"] = _num(sol.base_azimuth)
    out["images"] = {st: image_to_dict(r) for st, r in sol.images.items()}
    out["parallax"] = [{"point": str(row["point"]), "p": _num(row["p"]), "p0": _num(row["p0"]),
                        "v_p": _num(row["v_p"]), "used": bool(row["used"])}
                       for row in sol.parallax.to_dict("records")]
    out["skipped"] = [str(p) for p in sol.skipped]
    if sol.objects is not None:  # §10: whenever both stations are known
        from .objects import to_dict

        out.update(to_dict(sol.objects))
    return out
