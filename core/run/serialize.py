"""The solution as the JSON object of §8 and §9 (keys may be added, never renamed)."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any, SupportsFloat

import numpy as np

from core.base.vocab import Frame, Interior

if TYPE_CHECKING:
    from core.photo.interior import InteriorResult
    from core.solve.points import ImagePoints
    from core.solve.solver import ImageResult, Solution


def _num(v: SupportsFloat | None) -> float | None:
    if v is None:
        return None
    v = float(v)
    return v if math.isfinite(v) else None


def _floats(values: np.ndarray | None, n: int) -> np.ndarray:
    """A column as a float array, NaN where the result lacks it (``_column`` writes ``null``)."""
    return np.full(n, np.nan) if values is None else np.asarray(values, dtype=float)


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


def _names(point: np.ndarray) -> list[str]:
    return [str(v) for v in point.tolist()]


_POINT_KEYS = ("x", "z", "x0", "z0", "v_x", "v_z", "r_x", "r_z", "w_x", "w_z")
_DIRECTION_KEYS = ("v_lambda_arcsec", "v_beta_arcsec", "r_lambda", "r_beta", "w_lambda",
                   "w_beta")
_PX_KEYS = ("u0", "v0", "sigma_u0", "sigma_v0")


def _points(p: ImagePoints, oriented: bool) -> list[dict]:
    """The §9 points of one image, each key in the order ``plate_point`` gives it; u, v only in
    the rows that have both."""
    n = len(p.point)
    keys: tuple[str, ...] = ("point", *_POINT_KEYS, "outlier", "used", "measured")
    cols: list = [_names(p.point), *(_floats(getattr(p, c), n) for c in _POINT_KEYS),
                  p.outlier.astype(bool), p.used.astype(bool), p.measured.astype(bool)]
    present = {}
    lone = p.one_image.astype(bool)
    if lone.any():  # only in the rows of a new point on this image only: the others unchanged
        keys += ("one_image",)
        cols.append(lone)
        present["one_image"] = lone
    u, v = _floats(p.u, n), _floats(p.v, n)
    both = np.isfinite(u) & np.isfinite(v)
    if both.any():
        keys += ("u", "v")
        cols += [u, v]
        if not both.all():
            present.update({"u": both, "v": both})
    if p.v_lambda_arcsec is not None:  # §14: the combined adjustment's directions
        keys += (*_DIRECTION_KEYS, "outlier_direction", "adjusted")
        cols += [*(_floats(getattr(p, c), n) for c in _DIRECTION_KEYS),
                 np.asarray(p.outlier_direction, dtype=bool), np.asarray(p.adjusted, dtype=bool)]
    keys += ("sigma_x0_mm", "sigma_z0_mm")
    cols += [_floats(p.sigma_x0, n), _floats(p.sigma_z0, n)]
    if oriented:
        ellipse = _rows(("a", "b", "angle_deg"), [
            _floats(p.ellipse_a_px, n), _floats(p.ellipse_b_px, n),
            _floats(p.ellipse_angle_deg, n)])
        keys += ("u0", "v0", "sigma_u0_px", "sigma_v0_px", "ellipse_px")
        cols += [*(_floats(getattr(p, c), n) for c in _PX_KEYS), ellipse]
    return _rows(keys, cols, present)


def _parallax(sol: Solution) -> list[dict]:
    """§8's parallaxes."""
    t = sol.parallax
    n = len(t.point)
    return _rows(("point", "p", "p0", "v_p", "used"),
                 [_names(t.point), _floats(t.p, n), _floats(t.p0, n), _floats(t.v_p, n),
                  t.used.astype(bool)])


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
