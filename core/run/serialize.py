"""The solution as the JSON object of §8 and §9 (keys may be added, never renamed)."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any, SupportsFloat, Union

import numpy as np

from core.base.vocab import Frame, Interior

if TYPE_CHECKING:
    import pandas as pd

    from core.base.table import Table
    from core.photo.interior import InteriorResult
    from core.solve.solver import ImageResult, Solution


def _num(v: SupportsFloat | None) -> float | None:
    if v is None:
        return None
    v = float(v)
    return v if math.isfinite(v) else None


Points = Union["pd.DataFrame", "Table"]  # an image's points: its DataFrame or its Table


def _floats(table: Points, name: str, required: bool = True) -> np.ndarray:
    """A column as a float array (None becomes NaN here, JSON's ``null`` in ``_column``)."""
    if not required and name not in table:
        return np.full(len(table), np.nan)
    return np.asarray(table[name], dtype=float)


def _bools(table: Points, name: str, default: bool | None = None) -> np.ndarray:
    if default is not None and name not in table:
        return np.full(len(table), default)
    return np.asarray(table[name], dtype=bool)


def _column(c: np.ndarray | list) -> list:
    """A column's cells as JSON values: a number, ``None`` where a float is not finite."""
    if not isinstance(c, np.ndarray):
        return list(c)
    out = c.tolist()
    if c.dtype.kind == "f":
        for i in np.flatnonzero(~np.isfinite(c)).tolist():
            out[i] = None
    return out


def _rows(keys: tuple[str, ...], cols: list, present: dict[str, np.ndarray] | None = None,
          ) -> list[dict]:
    """Row ``i`` is ``{keys[j]: cols[j][i]}``; a key in ``present`` only where its mask is True
    (the others keep their order)."""
    rows = [dict(zip(keys, row, strict=True)) for row in zip(*map(_column, cols), strict=True)]
    for k, m in (present or {}).items():
        for i in np.flatnonzero(~m).tolist():
            del rows[i][k]
    return rows


def _names(table: Points) -> list[str]:
    return [str(v) for v in table["point"].tolist()]


_POINT_KEYS = ("point", "x", "z", "x0", "z0", "v_x", "v_z", "r_x", "r_z", "w_x", "w_z")


def _table(r: ImageResult) -> Points:
    """The image's per point columns: its DataFrame if one was built (and maybe changed since),
    else its ``Table`` over the solver's arrays (building the DataFrame cost more than the rest)."""
    return r.points if "points" in vars(r) else r.table


def _points(p: Points, oriented: bool) -> list[dict]:
    """The §9 points of one image, each key in the order ``plate_point`` gives it; u, v only in
    the rows that have both."""
    keys: tuple[str, ...] = (*_POINT_KEYS, "outlier", "used", "measured")
    cols: list = [_names(p), *(_floats(p, c) for c in _POINT_KEYS[1:]),
                  _bools(p, "outlier"), _bools(p, "used"), _bools(p, "measured", True)]
    present = {}
    lone = _bools(p, "one_image", False)
    if lone.any():  # only in the rows of a new point on this image only: the others unchanged
        keys += ("one_image",)
        cols.append(lone)
        present["one_image"] = lone
    u, v = _floats(p, "u", False), _floats(p, "v", False)
    both = np.isfinite(u) & np.isfinite(v)
    if both.any():
        keys += ("u", "v")
        cols += [u, v]
        if not both.all():
            present.update({"u": both, "v": both})
    if "v_lambda_arcsec" in p:  # §14: the combined adjustment's directions
        directions = ("v_lambda_arcsec", "v_beta_arcsec", "r_lambda", "r_beta", "w_lambda",
                      "w_beta")
        keys += (*directions, "outlier_direction", "adjusted")
        cols += [*(_floats(p, c) for c in directions), _bools(p, "outlier_direction"),
                 _bools(p, "adjusted")]
    keys += ("sigma_x0_mm", "sigma_z0_mm")
    cols += [_floats(p, "sigma_x0", False), _floats(p, "sigma_z0", False)]
    if oriented:
        ellipse = _rows(("a", "b", "angle_deg"), [
            _floats(p, c, False) for c in ("ellipse_a_px", "ellipse_b_px", "ellipse_angle_deg")])
        keys += ("u0", "v0", "sigma_u0_px", "sigma_v0_px", "ellipse_px")
        cols += [*(_floats(p, c, False) for c in ("u0", "v0", "sigma_u0", "sigma_v0")), ellipse]
    return _rows(keys, cols, present)


_PARALLAX_KEYS = ("point", "p", "p0", "v_p", "used")


def _parallax(sol: Solution) -> list[dict]:
    """§8's parallaxes: the DataFrame if one was built, else ``Solution.parallax_table``."""
    t = sol.parallax if "parallax" in vars(sol) else sol.parallax_table
    return _rows(_PARALLAX_KEYS, [_names(t), *(_floats(t, c) for c in ("p", "p0", "v_p")),
                                  _bools(t, "used")])


def interior_to_dict(ior: InteriorResult) -> dict:
    """An ``InteriorResult`` as §9's ``"interior"`` object (residuals in µm)."""
    res = [{"name": n, "v_x_um": _num(vx), "v_z_um": _num(vz)}
           for n, (vx, vz) in zip(ior.names, ior.residuals_um, strict=True)]
    out = {"model": ior.model, "sigma0_um": _num(ior.sigma0_um), "dof": int(ior.dof),
           "marks": ior.n_marks, "residuals": res, "success": bool(ior.success),
           "message": ior.message, "pixel_mm": _num(ior.pixel_mm),
           "rotation_deg": _num(ior.rotation_deg),
           "matrix": [[_num(c) for c in row] for row in ior.H]}
    if ior.model == Interior.AFFINE:
        out.update({"scale_x_ppm": _num(ior.scale_x_ppm), "scale_z_ppm": _num(ior.scale_z_ppm),
                    "scale_reference": ior.scale_reference,
                    "non_orthogonality_deg": _num(ior.non_orthogonality_deg)})
    return out


def image_to_dict(r: ImageResult) -> dict:
    pts = _points(_table(r), r.interior is not None)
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
    """The §8–§10 JSON object as plain dicts and lists (``core.base.jsonout.dumps`` writes it)."""
    out: dict[str, Any] = {"model": sol.model, "frame": sol.frame}
    if source:
        out["file"] = source
    if sol.frame == Frame.BASE:
        out["base_azimuth_deg"] = _num(sol.base_azimuth)
    out["images"] = {st: image_to_dict(r) for st, r in sol.images.items()}
    out["parallax"] = _parallax(sol)
    out["skipped"] = [str(p) for p in sol.skipped]
    # new points measured on one image only: in their image's points, never intersected
    out["one_image_only"] = [{"point": p, "station": st} for st, p in sol.one_image]
    if sol.objects is not None:  # §10: whenever both stations are known
        from core.solve.objects import to_dict

        out.update(to_dict(sol.objects))
    if sol.combined is not None:  # §14
        from core.run.combined_result import json_additions

        json_additions(sol, out)
    return out
