"""The solution as the JSON object of §8 and §9 (keys may be added, never renamed)."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any, SupportsFloat

import numpy as np

if TYPE_CHECKING:
    import pandas as pd

    from .interior import InteriorResult
    from .solver import ImageResult, Solution


def _num(v: SupportsFloat | None) -> float | None:
    if v is None:
        return None
    v = float(v)
    return v if math.isfinite(v) else None


def _floats(table: pd.DataFrame, name: str, required: bool = True) -> list:
    """A column as JSON numbers: Python floats, None where missing or not finite (``_num`` of
    every cell, column by column: 100 000 points made 3 million ``_num`` calls)."""
    if not required and name not in table:
        return [None] * len(table)
    a = np.asarray(table[name], dtype=float)  # None becomes NaN, which _num makes None too
    out = a.tolist()
    for i in np.flatnonzero(~np.isfinite(a)).tolist():
        out[i] = None
    return out


def _bools(table: pd.DataFrame, name: str, default: bool | None = None) -> list:
    if default is not None and name not in table:
        return [default] * len(table)
    return np.asarray(table[name], dtype=bool).tolist()


def _names(table: pd.DataFrame) -> list[str]:
    return [str(v) for v in table["point"].tolist()]


def _records(keys: tuple[str, ...], columns: list[list]) -> list[dict]:
    return [dict(zip(keys, row, strict=True)) for row in zip(*columns, strict=True)]


_POINT_KEYS = ("point", "x", "z", "x0", "z0", "v_x", "v_z", "r_x", "r_z", "w_x", "w_z")


def _points(p: pd.DataFrame, oriented: bool) -> list[dict]:
    """The §9 points of one image, each key in the order ``plate_point`` gives it."""
    head = [_names(p), *(_floats(p, c) for c in _POINT_KEYS[1:]),
            _bools(p, "outlier"), _bools(p, "used"), _bools(p, "measured", True)]
    head_keys = (*_POINT_KEYS, "outlier", "used", "measured")
    tail_keys: tuple[str, ...] = ("sigma_x0_mm", "sigma_z0_mm")
    tail = [_floats(p, "sigma_x0", False), _floats(p, "sigma_z0", False)]
    if oriented:
        a, b, angle = (_floats(p, c, False)
                       for c in ("ellipse_a_px", "ellipse_b_px", "ellipse_angle_deg"))
        tail += [*(_floats(p, c, False) for c in ("u0", "v0", "sigma_u0", "sigma_v0")),
                 [{"a": x, "b": y, "angle_deg": z} for x, y, z in zip(a, b, angle, strict=True)]]
        tail_keys += ("u0", "v0", "sigma_u0_px", "sigma_v0_px", "ellipse_px")
    u, v = _floats(p, "u", False), _floats(p, "v", False)
    if all(x is None or y is None for x, y in zip(u, v, strict=True)):
        return _records(head_keys + tail_keys, head + tail)
    with_uv = (*head_keys, "u", "v", *tail_keys)
    out = []
    for h, x, y, t in zip(zip(*head, strict=True), u, v, zip(*tail, strict=True), strict=True):
        if x is None or y is None:
            out.append(dict(zip(head_keys + tail_keys, h + t, strict=True)))
        else:
            out.append(dict(zip(with_uv, (*h, x, y, *t), strict=True)))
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
    pts = _points(r.points, r.interior is not None)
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
    t = sol.parallax
    out["parallax"] = _records(("point", "p", "p0", "v_p", "used"),
                               [_names(t), *(_floats(t, c) for c in ("p", "p0", "v_p")),
                                _bools(t, "used")])
    out["skipped"] = [str(p) for p in sol.skipped]
    if sol.objects is not None:  # §10: whenever both stations are known
        from .objects import to_dict

        out.update(to_dict(sol.objects))
    return out
