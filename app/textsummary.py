"""The readable text summary that ``phototheo solve`` prints by default."""

from __future__ import annotations

import math

import numpy as np

from core import __version__
from core.base.angles import format_angle, format_dms
from core.base.errors import printable
from core.base.vocab import AngleUnit, Frame, Interior, Model

_NAMES = {"L": "left", "R": "right"}
_SYMBOLS = (("alpha", "α"), ("omega", "ω"), ("kappa", "κ"))


def _um(v: float, width: int = 9) -> str:
    return f"{'—':>{width}}" if not math.isfinite(v) else f"{v * 1000:{width}.1f}"


def _w(v: float) -> str:
    return f"{'—':>7}" if not math.isfinite(v) else f"{v:7.2f}"


def _mm(v: float) -> str:
    return f"{'—':>10}" if not math.isfinite(v) else f"{v:10.4f}"


def _table(names, columns, flags) -> list[str]:
    """Rows of the point table, one ``%`` per row (100 000 rows: 1.9 million ``format`` calls
    were most of the summary's time). ``columns`` are (values, one-cell formatter, scale,
    spec); a row with a missing value falls back to the formatters, which print "—"."""
    raw = np.column_stack([np.asarray(v, dtype=float) for v, *_ in columns])
    scaled = raw * np.array([scale for _, _, scale, _ in columns])
    finite = np.isfinite(raw).all(axis=1).tolist()
    fmt = "  %8s " + " ".join(spec for *_, spec in columns) + "%s"
    out = []
    for i, (name, row, ok, flag) in enumerate(zip(names, scaled.tolist(), finite, flags,
                                                  strict=True)):
        if ok:
            out.append(fmt % (name, *row, flag))
        else:  # the unscaled values only here: a second tolist() of all rows cost 0.4 s
            cells = [one(v) for v, (_, one, _, _) in zip(raw[i].tolist(), columns, strict=True)]
            out.append(f"  {name:>8} " + " ".join(cells) + flag)
    return out


def _sigma(v) -> str:
    return "fixed by the model" if v is None else ("—" if not math.isfinite(v) else f"± {v:.1f}″")


def _worst(r):
    """The used point with the largest |w|: the one to look at first when there are outliers."""
    p = r.points
    w = np.fmax(np.abs(p.w_x), np.abs(p.w_z))
    if not np.isfinite(w).any():
        return None
    i = int(np.nanargmax(w))
    col = "w_x" if abs(p.w_x[i]) >= abs(np.nan_to_num(p.w_z[i])) else "w_z"
    return str(p.point[i]), col, float(getattr(p, col)[i])


def image_summary(r, unit: str = "dms", apriori_stated: bool = True) -> list[str]:
    lines = [f"Image {r.station} ({_NAMES.get(r.station, r.station)}), f = {r.f:.3f} mm: "
             f"{r.message}"]
    if not math.isfinite(r.alpha_deg):
        return lines
    for key, sym in _SYMBOLS:
        val = getattr(r, f"{key}_deg")
        shown = format_dms(val) if unit == AngleUnit.DMS else format_angle(val, unit)
        lines.append(f"  {sym} = {shown:>16}  {_sigma(r.sigma_arcsec.get(key))}")
    default = "" if apriori_stated else ", the default: the file states none"
    lines.append(f"  σ0 = {r.sigma0_mm * 1000:.1f} µm (a priori {r.sigma_apriori_mm * 1000:.1f} µm"
                 f"{default}), dof {r.dof}, condition {r.cond:.3g}")
    if r.chi2 is not None:
        c = r.chi2
        lines.append(f"  global χ² test: {c.verdict} (T = {c.statistic:.2f}, "
                     f"{1 - c.level:.0%} range {c.lower:.2f} … {c.upper:.2f})")
    free = [(k, s) for k, s in _SYMBOLS if r.sigma_arcsec.get(k) is not None]
    if len(free) > 1:
        lines.append("  correlation " + "  ".join(f"{s:>6}" for _, s in free))
        for i, (_, s) in enumerate(free):
            lines.append(f"  {s:>11} " + "  ".join(f"{v:6.3f}" for v in r.corr[i]))
    lines.append(f"  {'point':>8} {'x mm':>10} {'z mm':>10} {'x° mm':>10} {'z° mm':>10} "
                 f"{'v_x µm':>9} {'v_z µm':>9} {'w_x':>7} {'w_z':>7}")
    p = r.points
    flags = ["  (not measured: predicted)" if not m else "  (on one image only)" if one else
             "  OUTLIER" if o else ("" if u else "  (not used)")
             for o, u, m, one in zip(p.outlier.tolist(), p.used.tolist(), p.measured.tolist(),
                                     p.one_image.tolist(), strict=True)]
    lines += _table([str(v) for v in p.point.tolist()],
                    [*((c, _mm, 1.0, "%10.4f") for c in (p.x, p.z, p.x0, p.z0)),
                     *((c, _um, 1000.0, "%9.1f") for c in (p.v_x, p.v_z)),
                     *((c, _w, 1.0, "%7.2f") for c in (p.w_x, p.w_z))], flags)
    lines += direction_summary(r)
    out = r.outliers
    lines.append(f"  outliers (|w| > 3.29): {', '.join(out) if out else 'none'}")
    lines += plate_summary(r)
    worst = _worst(r) if out else None
    if worst:
        lines.append(f"  largest: point {worst[0]} ({worst[1]} = {worst[2]:.2f}); one blunder "
                     f"spreads into the other residuals, so exclude it alone and solve again")
    return lines


def direction_summary(r) -> list[str]:
    """§14: the residuals of the directions λ, β at the image's station (combined only)."""
    p = r.points
    if p.v_lambda_arcsec is None or p.v_beta_arcsec is None or p.w_lambda is None \
            or p.w_beta is None or p.outlier_direction is None:
        return []
    has = np.isfinite(p.v_lambda_arcsec)
    if not has.any():
        return []
    lines = [f"  directions at {r.station} (combined adjustment):",
             f"  {'point':>8} {'v_λ ″':>7} {'v_β ″':>7} {'w_λ':>7} {'w_β':>7}"]
    names = [str(v) for v, h in zip(p.point.tolist(), has, strict=True) if h]
    flags = ["  OUTLIER" if o else "" for o, h in
             zip(p.outlier_direction.tolist(), has, strict=True) if h]
    cols = [(c[has], _w, 1.0, "%7.2f") for c in
            (p.v_lambda_arcsec, p.v_beta_arcsec, p.w_lambda, p.w_beta)]
    lines += _table(names, cols, flags)
    return lines


def combined_summary(sol) -> list[str]:
    """§14: σ0, the redundancy and the variance factor of each group of observations."""
    info = getattr(sol, "combined", None)
    if info is None:
        return []
    f = info.fit
    lines = [f"combined adjustment of both images: σ0 = {f.sigma0:.3f} (unit weight), dof "
             f"{f.dof}, {f.iterations} iterations"
             + (", variance components estimated" if info.variance_components else "")]
    for name, g in info.groups().items():
        if g["observations"]:
            vf = g["variance_factor"]
            lines.append(f"  {name:>10}: {g['observations']} observations, redundancy "
                         f"{g['redundancy']:.1f}, variance factor "
                         + ("—" if vf is None else f"{vf:.3f}"))
    for m in info.left_out:
        lines.append(f"  not adjusted: {m}")
    return lines


def interior_summary(ior) -> list[str]:
    """The interior orientation of a scanned plate: model, σ0, residuals at the marks (µm)."""
    s0 = "—" if not math.isfinite(ior.sigma0_um) else f"{ior.sigma0_um:.1f} µm"
    lines = [f"  interior orientation: {ior.model}, {ior.n_marks} marks, σ0 = {s0}, "
             f"dof {ior.dof}"]
    if ior.model == Interior.AFFINE:
        ref = "the pixel pitch" if ior.scale_reference == "pixel_mm" else "their mean"
        lines.append(f"    scale change x {ior.scale_x_ppm:+.0f} ppm, z {ior.scale_z_ppm:+.0f} "
                     f"ppm (against {ref}), non-orthogonality "
                     f"{ior.non_orthogonality_deg * 3600:+.1f}″")
    if ior.n_marks:
        lines.append(f"    {'mark':>8} {'v_x µm':>9} {'v_z µm':>9}")
        for name, (vx, vz) in zip(ior.names, ior.residuals_um, strict=True):
            lines.append(f"    {name:>8} {vx:9.1f} {vz:9.1f}")
    return lines


def plate_summary(r) -> list[str]:
    """The plate's interior orientation and the predicted positions of unmeasured points."""
    lines = interior_summary(r.interior) if r.interior is not None else []
    p = r.points
    if p.measured.all():
        return lines
    px = r.interior is not None and p.u0 is not None
    head = f"  {'point':>8} {'x° mm':>10} {'z° mm':>10} {'σx° µm':>8} {'σz° µm':>8}"
    if px:
        head += f" {'u° px':>9} {'v° px':>9} {'1σ ellipse a, b px, angle':>26}"
    lines += ["  predicted positions of the points not measured (1σ from the orientation):", head]
    for row in p.take(~p.measured).records():
        line = (f"  {str(row['point']):>8} {_mm(row['x0'])} {_mm(row['z0'])} "
                f"{_um(row['sigma_x0'], 8)} {_um(row['sigma_z0'], 8)}")
        if px:
            line += (f" {row['u0']:9.1f} {row['v0']:9.1f}   {row['ellipse_a_px']:7.2f}, "
                     f"{row['ellipse_b_px']:6.2f}, {row['ellipse_angle_deg']:6.1f}°")
        lines.append(line)
    return lines


def summary(fb, sol, source: str = "") -> str:
    unit = fb.settings.angle_unit
    frame = sol.frame + (f" (base azimuth {format_dms(sol.base_azimuth)})"
                         if sol.frame == Frame.BASE else "")
    lines = [f"PhotoTheo {__version__} — {printable(source or fb.meta.get('name', ''))}",
             f"model: {sol.model}, frame: {frame}, adjustment: "
             f"{'combined' if getattr(sol, 'combined', None) is not None else 'separate'}"]
    lines += combined_summary(sol)
    if fb.meta.get("name") and source:
        lines.append(f"project: {printable(fb.meta['name'])}")
    if sol.model == Model.UNIFORM and len(sol.images) == 1:
        lines.append("one image only: the uniformly deviated case is the convergent one")
    for p in sol.skipped:
        lines.append(f"skipped: {p}")
    lone = getattr(sol, "one_image", [])
    if lone:
        lines.append("on one image only (not intersected): "
                     + ", ".join(f"{printable(p)} ({st})" for st, p in lone))
    stated = "sigma_xz_um" in fb.stated
    for r in sol.images.values():
        lines.append("")
        lines.extend(image_summary(r, unit, stated))
    t = sol.parallax
    if len(t):
        lines += ["", "Longitudinal parallaxes p = x_L − x_R, v_p = p° − p",
                  f"  {'point':>8} {'p mm':>10} {'p° mm':>10} {'v_p µm':>9}"]
        flags = ["" if u else "  (not used on both images)" for u in t.used.tolist()]
        lines += _table([str(v) for v in t.point.tolist()],
                        [(t.p, _mm, 1.0, "%10.4f"), (t.p0, _mm, 1.0, "%10.4f"),
                         (t.v_p, _um, 1000.0, "%9.1f")], flags)
    if getattr(sol, "objects", None) is not None:
        from app.objects_summary import objects_summary

        lines += ["", *objects_summary(sol.objects)]
    return "\n".join(lines)
